//! Material evaluation against closed forms: a ν = 0 hyperfoam with a softening term,
//! W separable in the stretches, is Drucker-unstable exactly where
//! D_aa = Σ 2μᵢ λ_a^αᵢ changes sign, in every test that stretches some direction past it.

mod common;

use common::*;
use seatlab_materials::evaluation::{Evaluation, MODES, curves};
use seatlab_materials::homogeneous::{Mode, uniaxial_nominal_stress};
use seatlab_materials::{Hyperelastic, Hyperfoam};

#[test]
fn softening_foam_is_unstable_at_the_closed_form_strain_in_every_test() {
    // (0.01, 2), (−0.004, 4), ν = 0: D_aa = 0.02 λ² − 0.008 λ⁴ < 0 for λ > √2.5
    let law = Hyperfoam::new(&terms(&[(0.01, 2.0), (-0.004, 4.0)]), &[0.0]).unwrap();
    let steps = 10_000;
    let ev = Evaluation::of(&law, steps).unwrap();
    let exact = 2.5_f64.sqrt() - 1.0;
    let resolution = Evaluation::TENSION / steps as f64;
    assert_eq!(ev.limits.len(), 4);
    for l in &ev.limits {
        let t = l
            .tension
            .unwrap_or_else(|| panic!("{:?}: no tension limit", l.mode));
        assert!(
            t >= exact && t - exact <= resolution,
            "{:?}: {t} vs {exact}",
            l.mode
        );
        assert_eq!(l.compression, None, "{:?}", l.mode);
    }
    assert!((ev.moduli.shear - 0.006).abs() < 1e-15);
}

#[test]
fn seat_foam_is_stable_over_the_abaqus_range() {
    let ev = Evaluation::of(&foam_n2_shared(), 200).unwrap();
    for l in &ev.limits {
        assert_eq!((l.tension, l.compression), (None, None), "{:?}", l.mode);
    }
}

#[test]
fn curves_match_the_homogeneous_solutions_and_the_volumetric_closed_form() {
    let law = foam_n2_shared();
    let (nu, strains) = (0.2, [-0.7, -0.3, 0.0, 0.5]);
    let beta = nu / (1.0 - 2.0 * nu);
    let rows = curves(&law, &strains).unwrap();
    assert_eq!(MODES[0], Mode::Uniaxial);
    assert_eq!(MODES[3], Mode::Volumetric);
    for (&e, row) in strains.iter().zip(&rows) {
        let t = uniaxial_nominal_stress(&law, e).unwrap();
        assert!((row[0] - t).abs() <= 1e-12 * t.abs().max(1e-12));
        // volumetric nominal stress T = λ²σ = (1/λ) Σ 2μᵢ/αᵢ (λ^αᵢ − J^(−αᵢβᵢ)), J = λ³
        let l = 1.0 + e;
        let v: f64 = FOAM
            .iter()
            .map(|&(mu, a)| 2.0 * mu / a * (l.powf(a) - l.powf(-3.0 * a * beta)) / l)
            .sum();
        assert!(
            (row[3] - v).abs() <= 1e-12 * v.abs().max(1e-12),
            "{e}: {} vs {v}",
            row[3]
        );
    }
    assert_eq!(rows[2], [0.0; 4]);
    assert!(law.initial_moduli().shear > 0.0);
}
