//! Homogeneous deformations with principal axes x, y, z: the responses a material is fitted to
//! and verified against (uniaxial, equibiaxial, planar and volumetric tests; Abaqus Analysis
//! User's Manual §22.5.1 "Hyperelastic behavior … test data"; Treloar 1944).
//!
//! For **F** = diag(λ₁, λ₂, λ₃) the principal stresses follow from S_a = (1/λ_a) ∂W/∂λ_a:
//! nominal (1st Piola–Kirchhoff) T_a = λ_a S_a, Kirchhoff τ_a = λ_a² S_a, Cauchy σ_a = τ_a/J,
//! J = λ₁λ₂λ₃ (Holzapfel 2000, eqs. 6.75–6.80). Free (traction-free) lateral stretches are solved
//! from zero lateral stress by a safeguarded Newton iteration (Newton steps inside a bracket,
//! geometric bisection or bracket expansion when a step leaves it), started from the small-strain guess
//! λ^(−ν₀)-type power law with ν₀ the initial Poisson's ratio. For a small-strain law all stress
//! measures coincide with σ and the strain is λ − 1.
//!
//! Units: stresses in the units of the law's parameters; stretches dimensionless.

use crate::tensor::check_stretch;
use crate::{Hyperelastic, Kinematics, MaterialError, PrincipalResponse};
use nalgebra::Matrix3;

/// A homogeneous state and its principal stresses (axes x, y, z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Principal stretches λ₁, λ₂, λ₃.
    pub stretches: [f64; 3],
    /// Volume ratio J = λ₁λ₂λ₃.
    pub j: f64,
    /// Strain energy density W per reference volume.
    pub w: f64,
    /// Nominal (1st Piola–Kirchhoff) principal stresses T_a = λ_a S_a: force per reference area.
    pub nominal: [f64; 3],
    /// Cauchy (true) principal stresses σ_a = λ_a² S_a / J.
    pub cauchy: [f64; 3],
    /// Kirchhoff principal stresses τ_a = λ_a² S_a.
    pub kirchhoff: [f64; 3],
}

/// Principal stresses at given principal stretches (no free directions).
pub fn principal_state<L: Hyperelastic + ?Sized>(
    law: &L,
    stretches: [f64; 3],
) -> Result<State, MaterialError> {
    for &l in &stretches {
        check_stretch(l)?;
    }
    let r = law.principal(stretches)?;
    Ok(state(law.kinematics(), stretches, &r))
}

fn state(kin: Kinematics, stretches: [f64; 3], r: &PrincipalResponse) -> State {
    let j = stretches[0] * stretches[1] * stretches[2];
    let (nominal, kirchhoff, cauchy) = match kin {
        Kinematics::Finite => (
            [0, 1, 2].map(|a| stretches[a] * r.s[a]),
            [0, 1, 2].map(|a| stretches[a] * stretches[a] * r.s[a]),
            [0, 1, 2].map(|a| stretches[a] * stretches[a] * r.s[a] / j),
        ),
        Kinematics::Small => (r.s, r.s, r.s),
    };
    State {
        stretches,
        j,
        w: r.w,
        nominal,
        cauchy,
        kirchhoff,
    }
}

/// Uniaxial stress: λ₁ = `stretch`, λ₂ = λ₃ free with σ₂ = σ₃ = 0.
pub fn uniaxial<L: Hyperelastic + ?Sized>(law: &L, stretch: f64) -> Result<State, MaterialError> {
    let nu = law.initial_moduli().poisson();
    uniaxial_from(law, stretch, check_stretch(stretch)?.powf(-nu))
}

fn uniaxial_from<L: Hyperelastic + ?Sized>(
    law: &L,
    stretch: f64,
    guess: f64,
) -> Result<State, MaterialError> {
    solve_free(
        law,
        "uniaxial",
        stretch,
        |x| [stretch, x, x],
        &[1, 2],
        guess,
    )
}

/// Nominal stress T₁ of uniaxial stress at nominal strain ε = λ − 1 (compression < 0).
pub fn uniaxial_nominal_stress<L: Hyperelastic + ?Sized>(
    law: &L,
    strain: f64,
) -> Result<f64, MaterialError> {
    Ok(uniaxial(law, 1.0 + strain)?.nominal[0])
}

/// Nominal stress T₁ of uniaxial stress at each nominal strain; each lateral solve starts from
/// the previous one, so an ordered curve costs a few stress evaluations per point.
pub fn uniaxial_nominal_curve<L: Hyperelastic + ?Sized>(
    law: &L,
    strains: &[f64],
) -> Result<Vec<f64>, MaterialError> {
    let nu = law.initial_moduli().poisson();
    let mut guess = None;
    strains
        .iter()
        .map(|&e| {
            let l = check_stretch(1.0 + e)?;
            let s = uniaxial_from(law, l, guess.unwrap_or(l.powf(-nu)))?;
            guess = Some(s.stretches[1]);
            Ok(s.nominal[0])
        })
        .collect()
}

/// Equibiaxial stress: λ₁ = λ₂ = `stretch`, λ₃ free with σ₃ = 0.
pub fn equibiaxial<L: Hyperelastic + ?Sized>(
    law: &L,
    stretch: f64,
) -> Result<State, MaterialError> {
    let nu = law.initial_moduli().poisson();
    let guess = check_stretch(stretch)?.powf(-2.0 * nu / (1.0 - nu));
    solve_free(
        law,
        "equibiaxial",
        stretch,
        |x| [stretch, stretch, x],
        &[2],
        guess,
    )
}

/// Planar (pure shear) test: λ₁ = `stretch`, λ₂ = 1, λ₃ free with σ₃ = 0.
pub fn planar<L: Hyperelastic + ?Sized>(law: &L, stretch: f64) -> Result<State, MaterialError> {
    let nu = law.initial_moduli().poisson();
    let guess = check_stretch(stretch)?.powf(-nu / (1.0 - nu));
    solve_free(law, "planar", stretch, |x| [stretch, 1.0, x], &[2], guess)
}

/// Volumetric (hydrostatic) deformation: λ₁ = λ₂ = λ₃ = `stretch`, J = λ³; the pressure is
/// −σ₁ of the returned state.
pub fn volumetric<L: Hyperelastic + ?Sized>(law: &L, stretch: f64) -> Result<State, MaterialError> {
    principal_state(law, [stretch; 3])
}

/// Tangent in principal log-strain space, D_ab = ∂τ_a/∂ ln λ_b = 2δ_ab τ_a + λ_a² λ_b² ∂S_a/∂E_b
/// (Abaqus Theory Manual §4.6.1, "stability"; symmetric for a hyperelastic law). For a
/// small-strain law D = ∂σ_a/∂ε_b.
pub fn log_tangent<L: Hyperelastic + ?Sized>(
    law: &L,
    stretches: [f64; 3],
) -> Result<Matrix3<f64>, MaterialError> {
    for &l in &stretches {
        check_stretch(l)?;
    }
    let r = law.principal(stretches)?;
    if law.kinematics() == Kinematics::Small {
        return Ok(r.ds_de);
    }
    let c = stretches.map(|l| l * l);
    Ok(Matrix3::from_fn(|a, b| {
        let tau = if a == b { 2.0 * c[a] * r.s[a] } else { 0.0 };
        tau + c[a] * c[b] * r.ds_de[(a, b)]
    }))
}

/// Drucker stability at the given stretches: dτ : d ln λ > 0 for every increment, i.e. the
/// symmetric part of [`log_tangent`] is positive definite (Abaqus Theory Manual §4.6.1).
pub fn is_drucker_stable<L: Hyperelastic + ?Sized>(
    law: &L,
    stretches: [f64; 3],
) -> Result<bool, MaterialError> {
    let d = log_tangent(law, stretches)?;
    Ok(nalgebra::Cholesky::new(0.5 * (d + d.transpose())).is_some())
}

/// A homogeneous test of [`response`]: the loaded stretch is the argument, the rest follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// [`uniaxial`]: λ₁ = λ, σ₂ = σ₃ = 0.
    Uniaxial,
    /// [`equibiaxial`]: λ₁ = λ₂ = λ, σ₃ = 0.
    Equibiaxial,
    /// [`planar`]: λ₁ = λ, λ₂ = 1, σ₃ = 0.
    Planar,
    /// [`volumetric`]: λ₁ = λ₂ = λ₃ = λ.
    Volumetric,
}

/// The state of a homogeneous test at the loaded stretch λ.
pub fn response<L: Hyperelastic + ?Sized>(
    law: &L,
    mode: Mode,
    stretch: f64,
) -> Result<State, MaterialError> {
    match mode {
        Mode::Uniaxial => uniaxial(law, stretch),
        Mode::Equibiaxial => equibiaxial(law, stretch),
        Mode::Planar => planar(law, stretch),
        Mode::Volumetric => volumetric(law, stretch),
    }
}

/// First nominal strain ε = λ − 1 on the path 0 → `max_strain` (either sign), sampled at
/// `steps` equal intervals, at which the state of the test is not Drucker-stable
/// ([`is_drucker_stable`]); `None` if every sample is stable. This is the check Abaqus runs on
/// a fitted hyperelastic material (Abaqus Analysis User's Manual §22.5.1: tension up to
/// ε = 10, compression down to ε = −0.9 by default).
pub fn drucker_limit<L: Hyperelastic + ?Sized>(
    law: &L,
    mode: Mode,
    max_strain: f64,
    steps: usize,
) -> Result<Option<f64>, MaterialError> {
    for k in 1..=steps.max(1) {
        let e = max_strain * k as f64 / steps.max(1) as f64;
        let s = response(law, mode, check_stretch(1.0 + e)?)?;
        if !is_drucker_stable(law, s.stretches)? {
            return Ok(Some(e));
        }
    }
    Ok(None)
}

/// Solves for the free stretch x (entries `free` of `build(x)`) with zero stress there.
///
/// Residual R(x) = S_f (f = free\[0\]); Newton in y = ln x with
/// dR/dy = Σ_{b ∈ free} ∂S_f/∂E_b · x dE_b/dx, x dE/dx = x² (finite strain) or x (small strain),
/// the step limited to a factor e. R is increasing in x for a stable law; the iterate is kept
/// inside the bracket [lo, hi] of known signs (geometric bisection when a step leaves it).
fn solve_free<L: Hyperelastic + ?Sized>(
    law: &L,
    mode: &'static str,
    stretch: f64,
    build: impl Fn(f64) -> [f64; 3],
    free: &[usize],
    guess: f64,
) -> Result<State, MaterialError> {
    check_stretch(stretch)?;
    let kin = law.kinematics();
    let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
    let mut x = if guess > 0.0 && guess.is_finite() {
        guess
    } else {
        1.0
    };
    let mut residual = f64::NAN;
    for _ in 0..200 {
        if !(1e-8..=1e8).contains(&x) {
            break; // no root in any physical range: the law has no traction-free state here
        }
        let stretches = build(x);
        let r = law.principal(stretches)?;
        let f0 = free[0];
        residual = r.s[f0];
        if residual == 0.0 {
            return Ok(state(kin, stretches, &r));
        }
        if residual < 0.0 {
            lo = lo.max(x);
        } else {
            hi = hi.min(x);
        }
        // Newton in y = ln x (R is close to a power law in x), a step of at most a factor e.
        let de_dy = if kin == Kinematics::Finite { x * x } else { x };
        let slope: f64 = free.iter().map(|&b| r.ds_de[(f0, b)]).sum::<f64>() * de_dy;
        let dy = -residual / slope;
        if slope > 0.0 && dy.abs() <= 1e-13 {
            return Ok(state(kin, stretches, &r)); // the correction is at round-off level
        }
        let newton = x * dy.clamp(-1.0, 1.0).exp();
        let next = if slope > 0.0 && newton > lo && newton < hi {
            newton
        } else if hi.is_finite() && lo > 0.0 {
            (lo * hi).sqrt()
        } else if hi.is_finite() {
            0.5 * hi
        } else {
            2.0 * x
        };
        if hi - lo <= 1e-15 * x {
            let stretches = build(next);
            return Ok(state(kin, stretches, &law.principal(stretches)?));
        }
        x = next;
    }
    Err(MaterialError::NoConvergence {
        mode,
        stretch,
        residual,
    })
}
