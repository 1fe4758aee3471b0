//! St Venant–Kirchhoff: the linear-elastic law written in **E** and **S**, for structural parts
//! under large rotations (Holzapfel 2000, eq. 6.151):
//!
//! W = ½λ (tr **E**)² + μ **E** : **E**,  **S** = λ tr(**E**) **I** + 2μ**E**,  ℂ = λ **I**⊗**I** + 2μ 𝕀.
//!
//! Units: E stress, ν dimensionless. J ≤ 0 is reported as an error (inverted element) although W
//! itself is defined there.

use crate::linear_elastic::{isotropic_stress, isotropic_tangent, validated_lame};
use crate::tensor::green_lagrange;
use crate::{Hyperelastic, MaterialError, Matrix3, Moduli, Response, jacobian};

/// St Venant–Kirchhoff (validated: E > 0, −1 < ν < ½).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StVenantKirchhoff {
    lambda: f64,
    mu: f64,
}

impl StVenantKirchhoff {
    /// Builds the law from Young's modulus E and Poisson's ratio ν.
    pub fn new(e: f64, nu: f64) -> Result<Self, MaterialError> {
        let (lambda, mu) = validated_lame("ST VENANT-KIRCHHOFF", e, nu)?;
        Ok(StVenantKirchhoff { lambda, mu })
    }
}

impl Hyperelastic for StVenantKirchhoff {
    fn evaluate(&self, f: &Matrix3<f64>) -> Result<Response, MaterialError> {
        jacobian(f)?;
        let e = green_lagrange(f);
        let s = isotropic_stress(self.lambda, self.mu, &e);
        Ok(Response {
            w: 0.5 * s.dot(&e),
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
}
