//! Material definitions as the deck states them (parameters only; the laws live in
//! `seatlab-materials`).

/// One term of an Ogden-type series: shear-like modulus `mu` and exponent `alpha`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OgdenTerm {
    pub mu: f64,
    pub alpha: f64,
}

/// A constitutive law with its parameters, in the deck's units.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum MaterialLaw {
    /// `*ELASTIC` without NLGEOM: small-strain isotropic linear elasticity.
    /// Under NLGEOM the solver uses it as St Venant–Kirchhoff (as CalculiX does).
    LinearElastic { e: f64, nu: f64 },
    /// St Venant–Kirchhoff: S = λ tr(E) I + 2μ E.
    StVenantKirchhoff { e: f64, nu: f64 },
    /// `*HYPERELASTIC, NEO HOOKE`: W = C10 (Ī₁ − 3) + (J − 1)²/D1.
    NeoHooke { c10: f64, d1: f64 },
    /// `*HYPERELASTIC, OGDEN, N=n`: W = Σ 2μᵢ/αᵢ² (λ̄₁^αᵢ + λ̄₂^αᵢ + λ̄₃^αᵢ − 3) + Σ (J − 1)^(2i)/Dᵢ.
    Ogden { terms: Vec<OgdenTerm>, d: Vec<f64> },
    /// `*HYPERFOAM, N=n`: W = Σ 2μᵢ/αᵢ² [λ₁^αᵢ + λ₂^αᵢ + λ₃^αᵢ − 3 + (J^(−αᵢβᵢ) − 1)/βᵢ],
    /// βᵢ = νᵢ/(1 − 2νᵢ).
    Hyperfoam { terms: Vec<OgdenTerm>, nu: Vec<f64> },
}

/// `*MATERIAL, NAME=…` with its law and optional `*DENSITY`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Material {
    pub name: String,
    pub law: Option<MaterialLaw>,
    pub density: Option<f64>,
}
