//! Large-deflection cantilever under a tip load of fixed direction, against the elliptic-
//! integral solution of the elastica (Mattiasson 1981, Int. J. Numer. Meth. Eng. 17:145–153,
//! Table I): for P L²/(E I) = 1 the tip moves w/L = 0.30172 across and u/L = 0.05643 along the
//! beam. Solid Tet10 model, L = 20, square 1 × 1 section, St Venant–Kirchhoff with ν = 0
//! (bending strains ≤ 2.5 %, so the beam is elastic-linear in its material), clamped end face.
//! Under refinement the tip displacement must converge (successive changes shrink) to within
//! 0.5 % of the elastica: the solid is slightly more flexible than the Euler–Bernoulli beam, by
//! its shear deformation 3EI/(κGAL²) ≈ 0.15 % here (κ = 5/6, G = E/2), so the limit sits a
//! little above the published value rather than on it.

mod common;

use common::*;
use seatlab_fem::element::shape::face_nodes;
use seatlab_fem::{Recorder, SolverParams, solve};
use seatlab_model::{CLoad, ElementKind, MaterialLaw, Op};

const L: f64 = 20.0;
const E: f64 = 1.0e4;

fn tip_deflection(n: [usize; 3]) -> (f64, f64) {
    let mut m = block(n, [L, 1.0, 1.0], ElementKind::Tet10);
    with_material(
        &mut m,
        MaterialLaw::StVenantKirchhoff { e: E, nu: 0.0 },
        None,
    );
    let clamp: Vec<usize> = (0..m.nodes.len())
        .filter(|&i| m.nodes[i][0] < 1e-9)
        .collect();
    let p = E / 12.0 / (L * L); // α = P L² / (E I) = 1 with I = 1/12
    // Consistent nodal weights of a uniform traction on the tip faces (6-node triangles:
    // corners 0, mid-sides A/3).
    let mut w = vec![0.0; m.nodes.len()];
    for e in &m.elements {
        for face in 1..=4u8 {
            let f = face_nodes(e.kind, face).unwrap();
            if f.iter().all(|&a| (m.nodes[e.nodes[a]][0] - L).abs() < 1e-9) {
                let x = |a: usize| m.nodes[e.nodes[f[a]]];
                let (d1, d2) = (
                    [0, 1, 2].map(|d| x(1)[d] - x(0)[d]),
                    [0, 1, 2].map(|d| x(2)[d] - x(0)[d]),
                );
                let area = 0.5 * (d1[1] * d2[2] - d1[2] * d2[1]).abs();
                for &a in &f[3..6] {
                    w[e.nodes[a]] += area / 3.0;
                }
            }
        }
    }
    let mut s = step(true, 0.2, vec![bc(clamp, 1, 3, 0.0)]);
    for (node, &wi) in w.iter().enumerate().filter(|(_, w)| **w > 0.0) {
        s.cloads.push(CLoad {
            nodes: vec![node],
            dof: 3,
            value: p * wi,
            amplitude: None,
            op: Op::Mod,
        });
    }
    m.steps.push(s);
    let mut rec = Recorder::default();
    solve(&m, &SolverParams::default(), &mut rec).unwrap();
    let fr = rec.frames.last().unwrap();
    let tip = (0..m.nodes.len())
        .min_by(|&a, &b| {
            let d = |i: usize| {
                (m.nodes[i][0] - L).powi(2)
                    + (m.nodes[i][1] - 0.5).powi(2)
                    + (m.nodes[i][2] - 0.5).powi(2)
            };
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    (-fr.u[3 * tip] / L, fr.u[3 * tip + 2] / L)
}

#[test]
fn cantilever_converges_to_the_elastica() {
    let (u_ref, w_ref) = (0.05643, 0.30172);
    let mut errs = Vec::new();
    for n in [[5, 1, 1], [10, 1, 1], [20, 2, 2]] {
        let (u, w) = tip_deflection(n);
        let e = ((w - w_ref) / w_ref).abs().max(((u - u_ref) / u_ref).abs());
        errs.push((n, u, w, e));
    }
    let change = |i: usize| (errs[i + 1].2 - errs[i].2).abs();
    assert!(
        change(1) < 0.5 * change(0),
        "no convergence under refinement: {errs:?}"
    );
    assert!(
        errs.last().unwrap().3 < 0.005,
        "finest mesh error: {errs:?}"
    );
    assert!(
        errs[0].3 > errs.last().unwrap().3,
        "coarse mesh should be worse: {errs:?}"
    );
}
