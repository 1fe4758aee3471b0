//! For every law: S = 2∂W/∂C and ℂ = 2∂S/∂C = ∂S/∂E against central finite differences, at
//! random F, exactly and nearly equal stretches, pure rotations and strong compression (λ = 0.3);
//! objectivity; zero stress in the reference state; the principal fast path; inversion errors.

mod common;

use common::*;
use nalgebra::SymmetricEigen;
use seatlab_materials::{
    Hyperelastic, Kinematics, LinearElastic, MaterialError, Matrix3, Matrix6, StVenantKirchhoff,
    VOIGT, cauchy_stress, green_lagrange, to_voigt, to_voigt_strain,
};

/// The strain variable X (E for finite strain, ε for small strain) of F.
fn strain_of(kin: Kinematics, f: &Matrix3<f64>) -> Matrix3<f64> {
    match kin {
        Kinematics::Finite => green_lagrange(f),
        Kinematics::Small => 0.5 * (f + f.transpose()) - Matrix3::identity(),
    }
}

/// A deformation gradient with strain X: U = (I + 2X)^½ (finite) or I + X (small).
fn f_of(kin: Kinematics, x: &Matrix3<f64>) -> Matrix3<f64> {
    match kin {
        Kinematics::Finite => {
            let e = SymmetricEigen::new(Matrix3::identity() + 2.0 * x);
            let d = Matrix3::from_diagonal(&e.eigenvalues.map(f64::sqrt));
            e.eigenvectors * d * e.eigenvectors.transpose()
        }
        Kinematics::Small => Matrix3::identity() + x,
    }
}

/// Symmetric unit direction of Voigt component p: D : A = A_IJ for symmetric A.
fn direction(p: usize) -> Matrix3<f64> {
    let (i, j) = VOIGT[p];
    let mut d = Matrix3::zeros();
    d[(i, j)] += 0.5;
    d[(j, i)] += 0.5;
    d
}

/// Central differences of W and S in the strain X around F; returns the worst errors of
/// S and ℂ relative to the largest tangent entry.
fn fd_errors<L: Hyperelastic>(law: &L, f: &Matrix3<f64>) -> (f64, f64) {
    let kin = law.kinematics();
    let r = law.evaluate(f).unwrap();
    let x0 = strain_of(kin, f);
    let scale = max_abs(r.tangent.iter()).max(max_abs(r.s.iter()));
    let h = 1e-6;
    let (mut es, mut ec) = (0.0_f64, 0.0_f64);
    let mut fd_tangent = Matrix6::zeros();
    for (p, &(i, j)) in VOIGT.iter().enumerate() {
        let d = direction(p);
        let rp = law.evaluate(&f_of(kin, &(x0 + h * d))).unwrap();
        let rm = law.evaluate(&f_of(kin, &(x0 - h * d))).unwrap();
        es = es.max(((rp.w - rm.w) / (2.0 * h) - r.s[(i, j)]).abs());
        fd_tangent.set_column(p, &((to_voigt(&rp.s) - to_voigt(&rm.s)) / (2.0 * h)));
    }
    for (a, b) in fd_tangent.iter().zip(r.tangent.iter()) {
        ec = ec.max((a - b).abs());
    }
    (es / scale, ec / scale)
}

/// The deformation gradients every law is checked at.
fn points() -> Vec<(String, Matrix3<f64>)> {
    let mut rng = Rng::new(7);
    let mut out = Vec::new();
    for k in 0..6 {
        let f = Matrix3::identity() + 0.35 * rng.matrix();
        assert!(f.determinant() > 0.2);
        out.push((format!("random {k}"), f));
    }
    let diag = |a: f64, b: f64, c: f64| Matrix3::from_diagonal(&nalgebra::Vector3::new(a, b, c));
    let (r, q) = (rng.rotation(), rng.rotation());
    out.push(("reference".into(), Matrix3::identity()));
    out.push(("pure rotation".into(), r));
    out.push(("equal pair, exact".into(), diag(0.8, 0.8, 1.3)));
    out.push((
        "equibiaxial, rotated".into(),
        r * diag(1.2, 1.2, 0.9) * q.transpose(),
    ));
    out.push(("hydrostatic".into(), diag(0.7, 0.7, 0.7)));
    out.push(("hydrostatic rotated".into(), r * 1.1));
    let near = diag(0.8, 0.8 * (1.0 + 1e-7), 1.3);
    out.push(("nearly equal, rotated".into(), r * near * q.transpose()));
    let near3 = diag(0.9, 0.9 * (1.0 + 1e-9), 0.9 * (1.0 - 1e-9));
    out.push(("three nearly equal".into(), q * near3));
    out.push((
        "compression 0.3".into(),
        r * diag(0.3, 1.0, 1.0) * q.transpose(),
    ));
    out.push(("compression 0.3 uniaxial".into(), diag(0.3, 0.95, 0.95)));
    out.push(("triaxial 0.3".into(), q * diag(0.3, 0.3, 0.3)));
    out
}

fn check_derivatives<L: Hyperelastic>(law: &L, tol: f64) {
    for (name, f) in points() {
        let (es, ec) = fd_errors(law, &f);
        assert!(
            es < tol && ec < tol,
            "{name}: stress err {es:e}, tangent err {ec:e}"
        );
    }
}

fn check_reference_state<L: Hyperelastic>(law: &L) {
    let mut rng = Rng::new(3);
    let scale = law.initial_moduli().shear;
    for f in [Matrix3::identity(), rng.rotation(), rng.rotation()] {
        let r = law.evaluate(&f).unwrap();
        if law.kinematics() == Kinematics::Finite {
            assert!(max_abs(r.s.iter()) < 1e-13 * scale, "S = {}", r.s);
            assert!(r.w.abs() < 1e-13 * scale);
        }
    }
    let r = law.evaluate(&Matrix3::identity()).unwrap();
    assert!(max_abs(r.s.iter()) == 0.0 || max_abs(r.s.iter()) < 1e-14 * scale);
}

fn check_objectivity<L: Hyperelastic>(law: &L) {
    if law.kinematics() == Kinematics::Small {
        return; // small-strain elasticity is not objective under finite rotations
    }
    let mut rng = Rng::new(11);
    for (name, f) in points() {
        let q = rng.rotation();
        let (a, b) = (law.evaluate(&f).unwrap(), law.evaluate(&(q * f)).unwrap());
        let scale = max_abs(a.tangent.iter()).max(max_abs(a.s.iter()));
        assert!((a.w - b.w).abs() <= 1e-12 * scale.max(a.w.abs()), "{name}");
        assert!(
            max_abs((a.s - b.s).iter()) <= 1e-11 * scale,
            "{name}: S not invariant"
        );
        assert!(
            max_abs((a.tangent - b.tangent).iter()) <= 1e-11 * scale,
            "{name}: C"
        );
        let (sa, sb) = (
            cauchy_stress(&f, &a.s).unwrap(),
            cauchy_stress(&(q * f), &b.s).unwrap(),
        );
        let rotated = q * sa * q.transpose();
        assert!(
            max_abs((rotated - sb).iter()) <= 1e-11 * scale,
            "{name}: Cauchy not rotated"
        );
    }
}

fn check_principal_path<L: Hyperelastic>(law: &L) {
    for l in [
        [1.0, 1.0, 1.0],
        [0.3, 0.95, 0.95],
        [1.4, 0.8, 1.1],
        [0.6, 0.6, 0.6],
    ] {
        let p = law.principal(l).unwrap();
        let f = Matrix3::from_diagonal(&l.into());
        let r = law.evaluate(&f).unwrap();
        let scale = max_abs(r.tangent.iter()).max(1e-300);
        for a in 0..3 {
            assert!((p.s[a] - r.s[(a, a)]).abs() <= 1e-12 * scale, "{l:?}");
            for b in 0..3 {
                assert!((p.ds_de[(a, b)] - r.tangent[(a, b)]).abs() <= 1e-12 * scale);
            }
        }
    }
}

fn check_stress_path<L: Hyperelastic>(law: &L) {
    for (name, f) in points() {
        let (a, b) = (law.evaluate(&f).unwrap(), law.stress(&f).unwrap());
        assert!(
            a.w == b.w && a.s == b.s,
            "{name}: stress() differs from evaluate()"
        );
    }
}

fn check_inversion<L: Hyperelastic>(law: &L) {
    if law.kinematics() == Kinematics::Small {
        return; // linear kinematics: no inversion
    }
    let bad = Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, 1.0, -0.5));
    assert!(matches!(
        law.evaluate(&bad),
        Err(MaterialError::NonPositiveJacobian { .. })
    ));
    assert!(matches!(
        law.stress(&Matrix3::zeros()),
        Err(MaterialError::NonPositiveJacobian { .. })
    ));
}

/// One line per law: all the checks above as separate tests.
macro_rules! law_checks {
    ($name:ident, $law:expr, $tol:expr) => {
        mod $name {
            use super::*;
            #[test]
            fn stress_and_tangent_match_finite_differences() {
                check_derivatives(&$law, $tol);
            }
            #[test]
            fn reference_state_is_stress_free() {
                check_reference_state(&$law);
            }
            #[test]
            fn objective() {
                check_objectivity(&$law);
            }
            #[test]
            fn principal_fast_path_matches_full_evaluation() {
                check_principal_path(&$law);
            }
            #[test]
            fn stress_only_path_matches_full_evaluation() {
                check_stress_path(&$law);
            }
            #[test]
            fn inversion_is_an_error() {
                check_inversion(&$law);
            }
        }
    };
}

law_checks!(hyperfoam_n2_nu0, foam_n2_nu0(), 1e-7);
law_checks!(hyperfoam_n2_shared_nu, foam_n2_shared(), 1e-7);
law_checks!(hyperfoam_n3_mixed_nu, foam_n3_mixed(), 1e-7);
law_checks!(ogden_n3, ogden_n3(), 1e-7);
law_checks!(neo_hooke, neo_hooke(), 1e-7);
law_checks!(
    st_venant_kirchhoff,
    StVenantKirchhoff::new(1000.0, 0.3).unwrap(),
    1e-7
);
law_checks!(
    linear_elastic,
    LinearElastic::new(1000.0, 0.3).unwrap(),
    1e-7
);

/// The documented Voigt convention end to end, as an element kernel uses it:
/// S(F + dF) − S(F) = ℂ · to_voigt_strain(E(F + dF) − E(F)) + O(|dF|²).
#[test]
fn tangent_acts_on_engineering_shear_strain_vector() {
    let mut rng = Rng::new(21);
    let law = foam_n3_mixed();
    let f = Matrix3::identity() + 0.3 * rng.matrix();
    let df = rng.matrix();
    let r = law.evaluate(&f).unwrap();
    let err = |h: f64| {
        let g = f + h * df;
        let ds = to_voigt(&(law.evaluate(&g).unwrap().s - r.s));
        let de = to_voigt_strain(&(green_lagrange(&g) - green_lagrange(&f)));
        max_abs((ds - r.tangent * de).iter()) / max_abs((r.tangent * de).iter())
    };
    let (e1, e2) = (err(1e-3), err(1e-4));
    assert!(
        e1 < 1e-2 && e1 / e2 > 7.0,
        "not second order: {e1:e}, {e2:e}"
    );
}
