//! Element tangent = ∂(internal force)/∂u and pressure load stiffness = ∂(pressure force)/∂u,
//! checked by central finite differences on one distorted, deformed element of each kind.

mod common;

use nalgebra::Matrix3;
use seatlab_fem::element::solid::{SolidInput, internal};
use seatlab_fem::element::surface::pressure;
use seatlab_materials::{Hyperelastic, Law};
use seatlab_model::{ElementKind, MaterialLaw};

/// Reference nodes of a distorted element of `kind` and a finite deformation of it.
fn element(kind: ElementKind) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let base: Vec<[f64; 3]> = match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => vec![
            [0., 0., 0.],
            [1., 0., 0.],
            [1., 1., 0.],
            [0., 1., 0.],
            [0., 0., 1.],
            [1., 0., 1.],
            [1., 1., 1.],
            [0., 1., 1.],
        ],
        _ => {
            let c = [[0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]];
            let mut v = c.to_vec();
            if kind != ElementKind::Tet4 {
                for (i, j) in [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)] {
                    v.push(std::array::from_fn(|d| (c[i][d] + c[j][d]) / 2.0));
                }
            }
            v
        }
    };
    let x0: Vec<[f64; 3]> = base
        .iter()
        .enumerate()
        .map(|(a, p)| std::array::from_fn(|d| p[d] + 0.04 * ((a * 3 + d) as f64 * 1.7).sin()))
        .collect();
    let u: Vec<[f64; 3]> = x0
        .iter()
        .enumerate()
        .map(|(a, p)| {
            [
                -0.15 * p[2] + 0.05 * ((a as f64) * 0.9).cos(),
                0.1 * p[0] + 0.04 * ((a as f64) * 1.3).sin(),
                -0.25 * p[2] + 0.03 * ((a as f64) * 2.1).sin(),
            ]
        })
        .collect();
    (x0, u)
}

fn rel_err(k: &[f64], kfd: &[f64]) -> f64 {
    let scale = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    k.iter()
        .zip(kfd)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
        / scale
}

fn check_internal(kind: ElementKind, law: &Law, nlgeom: bool) -> f64 {
    let (x0, u) = element(kind);
    let nd = 3 * x0.len();
    let c0 = law.evaluate(&Matrix3::identity()).unwrap().tangent;
    let f_at = |u: &[[f64; 3]], k: Option<&mut [f64]>| {
        let inp = SolidInput {
            kind,
            label: 1,
            x0: &x0,
            u,
            law,
            nlgeom,
            c0: &c0,
        };
        let mut f = vec![0.0; nd];
        internal(&inp, &mut f, k).unwrap();
        f
    };
    let mut k = vec![0.0; nd * nd];
    f_at(&u, Some(&mut k));
    let h = 1e-6;
    let mut kfd = vec![0.0; nd * nd];
    for j in 0..nd {
        let (mut up, mut um) = (u.clone(), u.clone());
        up[j / 3][j % 3] += h;
        um[j / 3][j % 3] -= h;
        let (fp, fm) = (f_at(&up, None), f_at(&um, None));
        for i in 0..nd {
            kfd[i * nd + j] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let kt: Vec<f64> = (0..nd * nd).map(|i| k[(i % nd) * nd + i / nd]).collect();
    let asym = rel_err(&k, &kt);
    assert!(asym < 1e-10, "{kind:?}: tangent not symmetric ({asym:e})");
    rel_err(&k, &kfd)
}

fn laws() -> Vec<(&'static str, Law)> {
    vec![
        (
            "hyperfoam",
            Law::from_model(&common::hyperfoam(0.05, 6.0, 0.2), true).unwrap(),
        ),
        (
            "neo-hooke",
            Law::from_model(&MaterialLaw::NeoHooke { c10: 0.5, d1: 0.01 }, true).unwrap(),
        ),
        (
            "svk",
            Law::from_model(&MaterialLaw::StVenantKirchhoff { e: 3.0, nu: 0.3 }, true).unwrap(),
        ),
    ]
}

#[test]
fn internal_tangent_matches_finite_differences() {
    for kind in common::ALL_KINDS {
        for (name, law) in laws() {
            let e = check_internal(kind, &law, true);
            assert!(e < 1e-6, "{kind:?} {name}: relative tangent error {e:e}");
        }
        let lin = Law::from_model(&MaterialLaw::LinearElastic { e: 2.0, nu: 0.3 }, false).unwrap();
        let e = check_internal(kind, &lin, false);
        assert!(
            e < 1e-8,
            "{kind:?} small strain: relative tangent error {e:e}"
        );
    }
}

#[test]
fn pressure_load_stiffness_matches_finite_differences() {
    for kind in common::ALL_KINDS {
        let (x0, u) = element(kind);
        let nd = 3 * x0.len();
        let x = |u: &[[f64; 3]]| -> Vec<[f64; 3]> {
            x0.iter()
                .zip(u)
                .map(|(p, d)| std::array::from_fn(|i| p[i] + d[i]))
                .collect()
        };
        let faces = if matches!(kind, ElementKind::Hex8 | ElementKind::Hex8FBar) {
            6
        } else {
            4
        };
        for face in 1..=faces {
            let mut f = vec![0.0; nd];
            let mut k = vec![0.0; nd * nd];
            assert!(pressure(kind, &x(&u), face, 0.7, &mut f, Some(&mut k)));
            let h = 1e-6;
            let mut kfd = vec![0.0; nd * nd];
            for j in 0..nd {
                let (mut up, mut um) = (u.clone(), u.clone());
                up[j / 3][j % 3] += h;
                um[j / 3][j % 3] -= h;
                let (mut fp, mut fm) = (vec![0.0; nd], vec![0.0; nd]);
                pressure(kind, &x(&up), face, 0.7, &mut fp, None);
                pressure(kind, &x(&um), face, 0.7, &mut fm, None);
                for i in 0..nd {
                    kfd[i * nd + j] = (fp[i] - fm[i]) / (2.0 * h);
                }
            }
            let e = rel_err(&k, &kfd);
            assert!(e < 1e-7, "{kind:?} face {face}: load stiffness error {e:e}");
        }
    }
}

/// Pressure on every face of a closed element points inward and sums to zero force.
#[test]
fn pressure_on_closed_element_balances_and_points_inward() {
    for kind in common::ALL_KINDS {
        let (x0, _) = element(kind);
        let faces = if matches!(kind, ElementKind::Hex8 | ElementKind::Hex8FBar) {
            6
        } else {
            4
        };
        let mut total = vec![0.0; 3 * x0.len()];
        let c: [f64; 3] =
            std::array::from_fn(|d| x0.iter().map(|p| p[d]).sum::<f64>() / x0.len() as f64);
        for face in 1..=faces {
            let mut f = vec![0.0; 3 * x0.len()];
            pressure(kind, &x0, face, 1.0, &mut f, None);
            // work of the face force on the radial field x - c is negative (inward)
            let w: f64 = (0..x0.len())
                .map(|a| {
                    (0..3)
                        .map(|d| f[3 * a + d] * (x0[a][d] - c[d]))
                        .sum::<f64>()
                })
                .sum();
            assert!(w < 0.0, "{kind:?} face {face} pushes outward");
            for (t, v) in total.iter_mut().zip(&f) {
                *t += v;
            }
        }
        for d in 0..3 {
            let s: f64 = (0..x0.len()).map(|a| total[3 * a + d]).sum();
            assert!(s.abs() < 1e-12, "{kind:?}: net force {s:e}");
        }
    }
}
