//! Small-strain isotropic linear elasticity (Abaqus `*ELASTIC` without NLGEOM):
//!
//! ε = ½(**F** + **F**ᵀ) − **I**,  σ = λ tr(ε) **I** + 2μ ε,  W = ½ σ : ε,  ℂ = λ **I**⊗**I** + 2μ 𝕀,
//!
//! λ = Eν/((1 + ν)(1 − 2ν)), μ = E/(2(1 + ν)) (e.g. Holzapfel 2000, eq. 6.148). The returned
//! stress is σ and the law reports [`Kinematics::Small`]; with linear kinematics there is no
//! inversion, so it never fails. Units: E stress, ν dimensionless.

use crate::tensor::lame;
use crate::{Hyperelastic, Kinematics, MaterialError, Matrix3, Matrix6, Moduli, Response};

/// Small-strain linear elasticity (validated: E > 0, −1 < ν < ½).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearElastic {
    lambda: f64,
    mu: f64,
}

impl LinearElastic {
    /// Builds the law from Young's modulus E and Poisson's ratio ν.
    pub fn new(e: f64, nu: f64) -> Result<Self, MaterialError> {
        let (lambda, mu) = validated_lame("ELASTIC", e, nu)?;
        Ok(LinearElastic { lambda, mu })
    }
}

impl Hyperelastic for LinearElastic {
    fn evaluate(&self, f: &Matrix3<f64>) -> Result<Response, MaterialError> {
        let eps = 0.5 * (f + f.transpose()) - Matrix3::identity();
        let s = isotropic_stress(self.lambda, self.mu, &eps);
        Ok(Response {
            w: 0.5 * s.dot(&eps),
            s,
            tangent: isotropic_tangent(self.lambda, self.mu),
        })
    }

    fn initial_moduli(&self) -> Moduli {
        Moduli {
            shear: self.mu,
            bulk: self.lambda + 2.0 / 3.0 * self.mu,
        }
    }

    fn kinematics(&self) -> Kinematics {
        Kinematics::Small
    }
}

/// Checks E > 0 and −1 < ν < ½ and returns the Lamé constants (λ, μ).
pub(crate) fn validated_lame(
    law: &'static str,
    e: f64,
    nu: f64,
) -> Result<(f64, f64), MaterialError> {
    if !(e > 0.0 && e.is_finite()) {
        return Err(MaterialError::InvalidParameter {
            law,
            param: "E".into(),
            value: e,
            expected: "a finite value > 0",
        });
    }
    if !(nu > -1.0 && nu < 0.5) {
        return Err(MaterialError::InvalidParameter {
            law,
            param: "NU".into(),
            value: nu,
            expected: "-1 < nu < 0.5",
        });
    }
    Ok(lame(e, nu))
}

/// λ tr(**A**) **I** + 2μ **A**.
pub(crate) fn isotropic_stress(lambda: f64, mu: f64, a: &Matrix3<f64>) -> Matrix3<f64> {
    lambda * a.trace() * Matrix3::identity() + 2.0 * mu * a
}

/// λ **I**⊗**I** + 2μ 𝕀 in Voigt form (shear entries μ, see the crate's shear convention).
pub(crate) fn isotropic_tangent(lambda: f64, mu: f64) -> Matrix6<f64> {
    let mut c = Matrix6::zeros();
    for a in 0..3 {
        for b in 0..3 {
            c[(a, b)] = lambda;
        }
        c[(a, a)] += 2.0 * mu;
        c[(a + 3, a + 3)] = mu;
    }
    c
}
