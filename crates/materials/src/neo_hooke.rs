//! Abaqus `*HYPERELASTIC, NEO HOOKE` in invariant form (Abaqus Theory Manual §4.6.1):
//!
//! W = C₁₀ (Ī₁ − 3) + (J − 1)²/D₁,  Ī₁ = J^(−2/3) tr **C**.
//!
//! Stress and tangent (Holzapfel 2000, eqs. 6.89, 6.168 with p = 2(J − 1)/D₁, p̃ = p + J dp/dJ):
//!
//! **S** = 2C₁₀ J^(−2/3) (**I** − ⅓ I₁ **C**⁻¹) + J p **C**⁻¹,
//! ℂ = ⁴⁄₃ C₁₀ J^(−2/3) [I₁ 𝕀_{C⁻¹} + ⅓ I₁ **C**⁻¹⊗**C**⁻¹ − **I**⊗**C**⁻¹ − **C**⁻¹⊗**I**]
//!   + J p̃ **C**⁻¹⊗**C**⁻¹ − 2J p 𝕀_{C⁻¹},
//!
//! with (𝕀_{C⁻¹})_IJKL = ½(C⁻¹_IK C⁻¹_JL + C⁻¹_IL C⁻¹_JK). Small-strain moduli μ₀ = 2C₁₀,
//! K₀ = 2/D₁. Units: C₁₀ stress, D₁ 1/stress. This is written independently of the spectral
//! Ogden law (Ogden with N = 1, α = 2, μ = 2C₁₀ is the same energy — a cross-check in the tests).

use crate::tensor::{sym_product, to_voigt};
use crate::{Hyperelastic, MaterialError, Matrix3, Moduli, Response, jacobian};

const LAW: &str = "NEO HOOKE";

/// Compressible Neo-Hooke (validated: C₁₀ > 0, D₁ > 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NeoHooke {
    c10: f64,
    d1: f64,
}

impl NeoHooke {
    /// Builds the law from C₁₀ and D₁.
    pub fn new(c10: f64, d1: f64) -> Result<Self, MaterialError> {
        for (param, value) in [("C10", c10), ("D1", d1)] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(MaterialError::InvalidParameter {
                    law: LAW,
                    param: param.into(),
                    value,
                    expected: "a finite value > 0",
                });
            }
        }
        Ok(NeoHooke { c10, d1 })
    }
}

impl Hyperelastic for NeoHooke {
    fn evaluate(&self, f: &Matrix3<f64>) -> Result<Response, MaterialError> {
        let j = jacobian(f)?;
        let c = f.transpose() * f;
        let ci = c
            .try_inverse()
            .ok_or(MaterialError::NonPositiveJacobian { j })?;
        let ci = 0.5 * (ci + ci.transpose());
        let i1 = c.trace();
        let j23 = j.powf(-2.0 / 3.0);
        let p = 2.0 * (j - 1.0) / self.d1;
        let p_tilde = p + j * 2.0 / self.d1;
        let w = self.c10 * (j23 * i1 - 3.0) + (j - 1.0).powi(2) / self.d1;
        let s = 2.0 * self.c10 * j23 * (Matrix3::identity() - i1 / 3.0 * ci) + j * p * ci;
        let (iv, cv) = (to_voigt(&Matrix3::identity()), to_voigt(&ci));
        let ii = sym_product(&ci);
        let iso = 4.0 / 3.0
            * self.c10
            * j23
            * (i1 * ii + i1 / 3.0 * cv * cv.transpose()
                - iv * cv.transpose()
                - cv * iv.transpose());
        let tangent = iso + j * p_tilde * cv * cv.transpose() - 2.0 * j * p * ii;
        Ok(Response { w, s, tangent })
    }

    fn initial_moduli(&self) -> Moduli {
        Moduli {
            shear: 2.0 * self.c10,
            bulk: 2.0 / self.d1,
        }
    }
}
