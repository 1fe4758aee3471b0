//! Small-strain behaviour against closed forms: the tangent at F = I of every law is the
//! isotropic λ I⊗I + 2μ 𝕀 with the published initial moduli (hyperfoam μ₀ = Σμᵢ,
//! K₀ = Σ 2μᵢ(1/3 + βᵢ); Ogden μ₀ = Σμᵢ, K₀ = 2/D₁; Neo-Hooke μ = 2C₁₀, K = 2/D₁ — Abaqus
//! Theory Manual §4.6.1), every hyperelastic law agrees with linear elasticity to first order
//! in the strain, and Ogden with N = 1, α = 2 is Neo-Hooke (two independent implementations).

mod common;

use common::*;
use seatlab_materials::{
    Hyperelastic, Hyperfoam, LinearElastic, Matrix3, Moduli, NeoHooke, Ogden, StVenantKirchhoff,
};

/// λ I⊗I + 2μ 𝕀 in the crate's Voigt convention, from shear and bulk moduli.
fn isotropic(m: Moduli) -> nalgebra::Matrix6<f64> {
    let lam = m.bulk - 2.0 / 3.0 * m.shear;
    nalgebra::Matrix6::from_fn(|p, q| match (p < 3, q < 3) {
        (true, true) => lam + if p == q { 2.0 * m.shear } else { 0.0 },
        (false, false) if p == q => m.shear,
        _ => 0.0,
    })
}

fn check_reference_tangent<L: Hyperelastic>(law: &L, expected: Moduli) {
    let got = law.initial_moduli();
    let scale = expected.shear + expected.bulk;
    assert!(
        (got.shear - expected.shear).abs() <= 1e-14 * scale,
        "{got:?} vs {expected:?}"
    );
    assert!(
        (got.bulk - expected.bulk).abs() <= 1e-14 * scale,
        "{got:?} vs {expected:?}"
    );
    let c = law.evaluate(&Matrix3::identity()).unwrap().tangent;
    let diff = c - isotropic(expected);
    assert!(max_abs(diff.iter()) <= 1e-13 * scale, "tangent at I:\n{c}");
}

#[test]
fn initial_moduli_match_closed_forms() {
    // hyperfoam with per-term ν: K₀ = Σ 2μᵢ(1/3 + βᵢ)
    let (t, nu) = (
        [(0.01, 12.0), (0.005, -3.5), (-0.001, 2.0)],
        [0.1, 0.25, -0.1],
    );
    let (mu0, k0) = t.iter().zip(nu).fold((0.0, 0.0), |(m, k), (&(mu, _), nu)| {
        (m + mu, k + 2.0 * mu * (1.0 / 3.0 + nu / (1.0 - 2.0 * nu)))
    });
    let expected = Moduli {
        shear: mu0,
        bulk: k0,
    };
    check_reference_tangent(&foam_n3_mixed(), expected);
    // ν = 0 foam: K₀ = 2μ₀/3, E₀ = 2μ₀
    let foam = foam_n2_nu0();
    let mu0 = FOAM[0].0 + FOAM[1].0;
    check_reference_tangent(
        &foam,
        Moduli {
            shear: mu0,
            bulk: 2.0 * mu0 / 3.0,
        },
    );
    assert!((foam.initial_moduli().young() - 2.0 * mu0).abs() <= 1e-15);
    check_reference_tangent(
        &ogden_n3(),
        Moduli {
            shear: 0.4225,
            bulk: 2.0 / 0.05,
        },
    );
    check_reference_tangent(
        &neo_hooke(),
        Moduli {
            shear: 1.0,
            bulk: 20.0,
        },
    );
    // E = 1000, ν = 0.3: μ = E/2(1+ν), K = E/3(1−2ν)
    let m = Moduli {
        shear: 1000.0 / 2.6,
        bulk: 1000.0 / 1.2,
    };
    check_reference_tangent(&StVenantKirchhoff::new(1000.0, 0.3).unwrap(), m);
    check_reference_tangent(&LinearElastic::new(1000.0, 0.3).unwrap(), m);
}

#[test]
fn hyperelastic_laws_agree_with_linear_elasticity_at_small_strain() {
    let laws: Vec<Box<dyn Hyperelastic>> = vec![
        Box::new(foam_n2_nu0()),
        Box::new(foam_n2_shared()),
        Box::new(foam_n3_mixed()),
        Box::new(ogden_n3()),
        Box::new(neo_hooke()),
        Box::new(StVenantKirchhoff::new(1000.0, 0.3).unwrap()),
    ];
    let mut rng = Rng::new(5);
    let h = rng.matrix();
    for law in &laws {
        let m = law.initial_moduli();
        let lin = LinearElastic::new(m.young(), m.poisson()).unwrap();
        // the relative error is O(δ): it must fall tenfold with δ
        let err = |d: f64| {
            let f = Matrix3::identity() + d * h;
            let (s, sl) = (law.evaluate(&f).unwrap().s, lin.evaluate(&f).unwrap().s);
            max_abs((s - sl).iter()) / max_abs(sl.iter())
        };
        let (e1, e2) = (err(1e-4), err(1e-5));
        assert!(e1 < 1e-2 && e2 < 1e-3, "errors {e1:e}, {e2:e}");
        assert!(
            e1 / e2 > 7.0 && e1 / e2 < 13.0,
            "not first order: {e1:e}, {e2:e}"
        );
    }
}

#[test]
fn ogden_with_alpha_2_is_neo_hooke() {
    let (c10, d1) = (0.7, 0.03);
    let nh = NeoHooke::new(c10, d1).unwrap();
    let og = Ogden::new(&terms(&[(2.0 * c10, 2.0)]), &[d1]).unwrap();
    let mut rng = Rng::new(9);
    for _ in 0..20 {
        let f = Matrix3::identity() + 0.4 * rng.matrix();
        let (a, b) = (nh.evaluate(&f).unwrap(), og.evaluate(&f).unwrap());
        let scale = max_abs(a.tangent.iter());
        assert!((a.w - b.w).abs() <= 1e-13 * scale);
        assert!(max_abs((a.s - b.s).iter()) <= 1e-12 * scale);
        assert!(max_abs((a.tangent - b.tangent).iter()) <= 1e-12 * scale);
    }
}

#[test]
fn hyperfoam_with_nu_0_and_tiny_nu_agree() {
    // the β → 0 branch −α ln J is the limit of (J^(−αβ) − 1)/β
    let a = Hyperfoam::new(&terms(&FOAM), &[0.0]).unwrap();
    let b = Hyperfoam::new(&terms(&FOAM), &[1e-9]).unwrap();
    let f = Matrix3::from_diagonal(&nalgebra::Vector3::new(0.4, 0.9, 1.1));
    let (ra, rb) = (a.evaluate(&f).unwrap(), b.evaluate(&f).unwrap());
    assert!((ra.w - rb.w).abs() <= 1e-8 * ra.w.abs());
    assert!(max_abs((ra.s - rb.s).iter()) <= 1e-8 * max_abs(ra.s.iter()));
}
