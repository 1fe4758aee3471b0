//! Homogeneous responses against closed forms: hyperfoam uniaxial compression to 70 %
//! (T = (2/λ) Σ μᵢ/αᵢ (λ^αᵢ − J^(−αᵢβᵢ)), J = λ^(1−2ν), λ_T = λ^(−ν)), equibiaxial, planar and
//! volumetric hyperfoam, St Venant–Kirchhoff and linear-elastic uniaxial stress, the work
//! identity T₁ = dW/dλ along the traction-free path, and the Drucker tangent.

mod common;

use common::*;
use seatlab_materials::homogeneous::{
    Mode, drucker_limit, equibiaxial, is_drucker_stable, log_tangent, planar, principal_state,
    uniaxial, uniaxial_nominal_curve, uniaxial_nominal_stress, volumetric,
};
use seatlab_materials::{Hyperelastic, Hyperfoam, LinearElastic, StVenantKirchhoff, lame};

/// Closed-form uniaxial nominal stress of a hyperfoam with one ν shared by all terms
/// (Abaqus Theory Manual §4.6.1): lateral stretch λ^(−ν), J = λ^(1−2ν).
fn foam_uniaxial_closed_form(terms: &[(f64, f64)], nu: f64, l: f64) -> f64 {
    let j = l.powf(1.0 - 2.0 * nu);
    let beta = nu / (1.0 - 2.0 * nu);
    2.0 / l
        * terms
            .iter()
            .map(|&(mu, a)| mu / a * (l.powf(a) - j.powf(-a * beta)))
            .sum::<f64>()
}

#[test]
fn hyperfoam_uniaxial_compression_to_70_percent_matches_closed_form() {
    for nu in [0.0, 0.2, -0.1, 0.45] {
        let law = Hyperfoam::new(&terms(&FOAM), &[nu]).unwrap();
        let strains: Vec<f64> = (0..=70).map(|k| -0.01 * k as f64).collect();
        let curve = uniaxial_nominal_curve(&law, &strains).unwrap();
        for (&e, &t) in strains.iter().zip(&curve) {
            let l = 1.0 + e;
            let exact = foam_uniaxial_closed_form(&FOAM, nu, l);
            assert!(
                (t - exact).abs() <= 1e-10 * exact.abs().max(1e-6),
                "nu {nu} e {e}"
            );
            let s = uniaxial(&law, l).unwrap();
            assert!(
                (s.stretches[1] - l.powf(-nu)).abs() <= 1e-12,
                "lateral stretch"
            );
            assert!((s.j - l.powf(1.0 - 2.0 * nu)).abs() <= 1e-12);
            assert!((uniaxial_nominal_stress(&law, e).unwrap() - t).abs() <= 1e-10 * t.abs());
        }
        // a non-trivial comparison: tens of kPa at 70 % compression
        assert!(curve[70] < -0.02, "T(70 %) = {} MPa", curve[70]);
    }
}

#[test]
fn hyperfoam_equibiaxial_planar_volumetric_match_closed_forms() {
    let nu = 0.2;
    let beta = nu / (1.0 - 2.0 * nu);
    let law = Hyperfoam::new(&terms(&FOAM), &[nu]).unwrap();
    for l in [0.3, 0.6, 0.9, 1.0, 1.2, 1.5] {
        // equibiaxial: σ₃ = 0 ⇔ λ₃ = J^(−β), J = λ²λ₃ ⇒ λ₃ = λ^(−2β/(1+β)) = λ^(−2ν/(1−ν))
        let s = equibiaxial(&law, l).unwrap();
        assert!(
            (s.stretches[2] - l.powf(-2.0 * nu / (1.0 - nu))).abs() <= 1e-12,
            "l {l}"
        );
        assert!(s.cauchy[2].abs() <= 1e-12 * s.cauchy[0].abs());
        // planar: λ₂ = 1, J = λλ₃ ⇒ λ₃ = λ^(−ν/(1−ν))
        let s = planar(&law, l).unwrap();
        assert!((s.stretches[2] - l.powf(-nu / (1.0 - nu))).abs() <= 1e-12);
        assert!(
            s.cauchy[2].abs() <= 1e-12 * s.cauchy[0].abs() && (l == 1.0 || s.nominal[1] != 0.0)
        );
        // volumetric: σ = (1/J) Σ 2μ/α (λ^α − J^(−αβ)), J = λ³
        let s = volumetric(&law, l).unwrap();
        let j = l * l * l;
        let exact: f64 = FOAM
            .iter()
            .map(|&(mu, a)| 2.0 * mu / a * (l.powf(a) - j.powf(-a * beta)) / j)
            .sum();
        for a in 0..3 {
            assert!((s.cauchy[a] - exact).abs() <= 1e-12 * exact.abs().max(1e-9));
        }
    }
    // small volume change: p = −K₀ (J − 1), K₀ = Σ 2μᵢ(1/3 + β)
    let k0: f64 = FOAM
        .iter()
        .map(|&(mu, _)| 2.0 * mu * (1.0 / 3.0 + beta))
        .sum();
    let l = 1.0 + 1e-7;
    let s = volumetric(&law, l).unwrap();
    assert!((s.cauchy[0] - k0 * (l * l * l - 1.0)).abs() <= 1e-5 * k0 * 3e-7);
}

#[test]
fn mixed_nu_uniaxial_is_traction_free_and_satisfies_work_identity() {
    // T₁ = d/dλ W(λ, λ_T(λ), λ_T(λ)) along the traction-free path (lateral T = 0).
    let laws: Vec<Box<dyn Hyperelastic>> = vec![
        Box::new(foam_n3_mixed()),
        Box::new(ogden_n3()),
        Box::new(neo_hooke()),
    ];
    for law in &laws {
        for l in [0.3, 0.5, 0.8, 1.0 + 1e-3, 1.3, 2.0] {
            let s = uniaxial(law.as_ref(), l).unwrap();
            let scale = s.nominal[0].abs();
            let m = law.initial_moduli();
            let lateral = s.nominal[1].abs().max(s.nominal[2].abs());
            assert!(
                lateral <= 1e-13 * (m.shear + m.bulk),
                "l {l}: lateral {lateral:e}"
            );
            let h = 1e-6 * l;
            let w = |x: f64| uniaxial(law.as_ref(), x).unwrap().w;
            let dw = (w(l + h) - w(l - h)) / (2.0 * h);
            assert!(
                (dw - s.nominal[0]).abs() <= 1e-6 * scale,
                "l {l}: {dw} vs {}",
                s.nominal[0]
            );
        }
    }
}

#[test]
fn st_venant_kirchhoff_and_linear_elastic_uniaxial_closed_forms() {
    let (e, nu) = (1000.0, 0.3);
    let svk = StVenantKirchhoff::new(e, nu).unwrap();
    for l in [0.8, 0.95, 1.1, 1.5] {
        // S₂₂ = 0 ⇒ E₂₂ = −ν E₁₁, S₁₁ = E E₁₁, T₁ = λ S₁₁
        let e11 = 0.5 * (l * l - 1.0);
        let s = uniaxial(&svk, l).unwrap();
        assert!((s.nominal[0] - l * e * e11).abs() <= 1e-10 * e);
        assert!((s.stretches[1] - (1.0 - 2.0 * nu * e11).sqrt()).abs() <= 1e-13);
    }
    let lin = LinearElastic::new(e, nu).unwrap();
    let s = uniaxial(&lin, 0.99).unwrap();
    assert!((s.nominal[0] + 0.01 * e).abs() <= 1e-10 * e);
    assert!((s.stretches[1] - (1.0 + 0.01 * nu)).abs() <= 1e-14);
}

#[test]
fn log_tangent_matches_finite_differences_of_kirchhoff_stress() {
    let law = foam_n3_mixed();
    let l = [0.4, 0.9, 1.2];
    let d = log_tangent(&law, l).unwrap();
    let h = 1e-6_f64;
    for b in 0..3 {
        let (mut lp, mut lm) = (l, l);
        lp[b] *= h.exp();
        lm[b] *= (-h).exp();
        let (tp, tm) = (
            principal_state(&law, lp).unwrap(),
            principal_state(&law, lm).unwrap(),
        );
        for a in 0..3 {
            let fd = (tp.kirchhoff[a] - tm.kirchhoff[a]) / (2.0 * h);
            assert!((fd - d[(a, b)]).abs() <= 1e-6 * d.abs().max(), "D[{a}{b}]");
        }
    }
}

#[test]
fn drucker_stability_of_st_venant_kirchhoff_has_the_closed_form_limit() {
    // Uniaxial strain λ₁ with λ₂ = λ₃ = 1: D₁₁ = (λ + 2μ) c (2c − 1), D₁₂ = λ c, D₂₃ = λ,
    // D₂₂ = λ c + 2μ; D₁₁ < 0 (unstable) for λ₁ < 1/√2.
    let svk = StVenantKirchhoff::new(1000.0, 0.3).unwrap();
    let (lam, mu) = lame(1000.0, 0.3);
    for l in [0.69, 0.72, 0.95] {
        let c = l * l;
        let d = log_tangent(&svk, [l, 1.0, 1.0]).unwrap();
        assert!((d[(0, 0)] - (lam + 2.0 * mu) * c * (2.0 * c - 1.0)).abs() <= 1e-9 * lam);
        assert!((d[(0, 1)] - lam * c).abs() <= 1e-9 * lam);
        assert!((d[(1, 2)] - lam).abs() <= 1e-9 * lam);
        assert!((d[(1, 1)] - (lam * c + 2.0 * mu)).abs() <= 1e-9 * lam);
    }
    assert!(!is_drucker_stable(&svk, [0.69, 1.0, 1.0]).unwrap());
    assert!(is_drucker_stable(&svk, [0.95, 1.0, 1.0]).unwrap());
    // ν = 0 hyperfoam is separable in the stretches: D diagonal, D_aa = Σ 2μᵢ λ_a^αᵢ > 0
    let d = log_tangent(&foam_n2_nu0(), [0.3, 1.0, 1.0]).unwrap();
    let d11: f64 = FOAM.iter().map(|&(mu, a)| 2.0 * mu * 0.3_f64.powf(a)).sum();
    assert!((d[(0, 0)] - d11).abs() <= 1e-12 * d11 && d[(0, 1)].abs() <= 1e-15);
    assert!(is_drucker_stable(&foam_n2_nu0(), [0.3, 1.0, 1.0]).unwrap());
}

#[test]
fn drucker_limit_of_a_softening_foam_has_the_closed_form_value() {
    // ν = 0, terms (0.01, 2), (−0.004, 4): separable, λ_T = 1 in uniaxial stress, and
    // D₁₁ = Σ 2μᵢ λ^αᵢ = 0.02 λ² − 0.008 λ⁴ < 0 for λ > √2.5 (nominal strain 0.5811).
    let law = Hyperfoam::new(&terms(&[(0.01, 2.0), (-0.004, 4.0)]), &[0.0]).unwrap();
    let steps = 10_000;
    let limit = drucker_limit(&law, Mode::Uniaxial, 1.0, steps)
        .unwrap()
        .unwrap();
    let exact = 2.5_f64.sqrt() - 1.0;
    assert!(
        limit >= exact && limit - exact <= 1.0 / steps as f64,
        "{limit} vs {exact}"
    );
    // stable in compression down to −0.9, and the seat foam is stable everywhere
    assert_eq!(
        drucker_limit(&law, Mode::Uniaxial, -0.9, 100).unwrap(),
        None
    );
    for mode in [
        Mode::Uniaxial,
        Mode::Equibiaxial,
        Mode::Planar,
        Mode::Volumetric,
    ] {
        for max in [-0.9, 2.0] {
            assert_eq!(
                drucker_limit(&foam_n2_shared(), mode, max, 50).unwrap(),
                None,
                "{mode:?}"
            );
        }
    }
}
