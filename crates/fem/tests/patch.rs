//! Patch tests: an irregular mesh of every element kind, boundary nodes moved by the affine
//! field u = (F − I) X, must reproduce that field at the interior nodes and the uniform
//! stress of the law at F — in small strain (linear step) and in finite strain (NLGEOM).

mod common;

use common::*;
use nalgebra::Matrix3;
use seatlab_fem::{Recorder, SolverParams, solve};
use seatlab_materials::{Hyperelastic, Law, cauchy_stress};
use seatlab_model::{ElementKind, MaterialLaw, Model};

const L: [f64; 3] = [1.0, 1.0, 1.0];

/// 2×2×2 block (split into tets for tet kinds) with its interior nodes moved off the grid.
/// Tet10 mid-side nodes stay at their edge midpoints: with curved edges the 4-point rule is
/// not exact and the quadratic tetrahedron does not pass the patch test (known property).
fn irregular(kind: ElementKind) -> Model {
    let mut m = block([2, 2, 2], L, kind);
    let bnd = boundary_nodes(&m, L);
    let corners = if matches!(kind, ElementKind::Tet10 | ElementKind::Tet10M) {
        27
    } else {
        m.nodes.len()
    };
    for n in 0..corners {
        if !bnd.contains(&n) {
            let s = n as f64;
            for d in 0..3 {
                m.nodes[n][d] += 0.08 * (s * (d as f64 + 1.3)).sin();
            }
        }
    }
    if corners < m.nodes.len() {
        for e in m.elements.clone() {
            for (k, (i, j)) in [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]
                .into_iter()
                .enumerate()
            {
                let (p, q) = (m.nodes[e.nodes[i]], m.nodes[e.nodes[j]]);
                m.nodes[e.nodes[4 + k]] = std::array::from_fn(|d| (p[d] + q[d]) / 2.0);
            }
        }
    }
    m
}

fn patch(kind: ElementKind, f: Matrix3<f64>, nlgeom: bool, law: MaterialLaw) -> (f64, f64) {
    let mut m = irregular(kind);
    with_material(&mut m, law.clone(), None);
    let bnd = boundary_nodes(&m, L);
    let mut bcs = Vec::new();
    for &n in &bnd {
        let x = m.nodes[n];
        for d in 0..3 {
            let v: f64 = (0..3)
                .map(|j| (f[(d, j)] - if d == j { 1.0 } else { 0.0 }) * x[j])
                .sum();
            bcs.push(bc(vec![n], d as u8 + 1, d as u8 + 1, v));
        }
    }
    m.steps
        .push(step(nlgeom, if nlgeom { 0.5 } else { 1.0 }, bcs));
    let mut rec = Recorder::default();
    solve(&m, &SolverParams::default(), &mut rec).unwrap();
    let fr = rec.frames.last().unwrap();
    let mut du = 0.0f64;
    for n in 0..m.nodes.len() {
        let x = m.nodes[n];
        for d in 0..3 {
            let exact: f64 = (0..3)
                .map(|j| (f[(d, j)] - if d == j { 1.0 } else { 0.0 }) * x[j])
                .sum();
            du = du.max((fr.u[3 * n + d] - exact).abs());
        }
    }
    let law = Law::from_model(&law, nlgeom).unwrap();
    let sigma = if nlgeom {
        cauchy_stress(&f, &law.stress(&f).unwrap().s).unwrap()
    } else {
        let eps = (f + f.transpose()) * 0.5 - Matrix3::identity();
        let c0 = law.evaluate(&Matrix3::identity()).unwrap().tangent;
        let e = nalgebra::Vector6::new(
            eps[(0, 0)],
            eps[(1, 1)],
            eps[(2, 2)],
            2.0 * eps[(0, 1)],
            2.0 * eps[(1, 2)],
            2.0 * eps[(0, 2)],
        );
        let s = c0 * e;
        Matrix3::new(s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2])
    };
    let exact = [
        sigma[(0, 0)],
        sigma[(1, 1)],
        sigma[(2, 2)],
        sigma[(0, 1)],
        sigma[(1, 2)],
        sigma[(0, 2)],
    ];
    let scale = exact.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let ds = fr
        .elements
        .iter()
        .flat_map(|e| e.stress.iter().zip(&exact).map(|(a, b)| (a - b).abs()))
        .fold(0.0f64, f64::max)
        / scale;
    (du, ds)
}

#[test]
fn small_strain_patch_every_element() {
    let f = Matrix3::new(
        1.001, 0.0004, -0.0002, 0.0003, 0.9985, 0.0005, 0.0001, -0.0003, 1.002,
    );
    for kind in ALL_KINDS {
        let (du, ds) = patch(
            kind,
            f,
            false,
            MaterialLaw::LinearElastic { e: 100.0, nu: 0.3 },
        );
        assert!(
            du < 1e-12 && ds < 1e-9,
            "{kind:?}: displacement error {du:e}, stress error {ds:e}"
        );
    }
}

#[test]
fn large_strain_patch_every_element() {
    let f = Matrix3::new(1.3, 0.2, -0.1, 0.05, 0.8, 0.15, 0.1, -0.05, 0.7);
    for kind in ALL_KINDS {
        for law in [
            hyperfoam(0.05, 6.0, 0.2),
            MaterialLaw::NeoHooke { c10: 0.5, d1: 0.2 },
        ] {
            let (du, ds) = patch(kind, f, true, law.clone());
            assert!(
                du < 1e-9 && ds < 1e-7,
                "{kind:?} {law:?}: displacement error {du:e}, stress error {ds:e}"
            );
        }
    }
}
