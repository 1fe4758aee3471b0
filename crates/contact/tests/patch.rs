//! Contact patch test (Taylor & Papadopoulos 1991, *IJNME* 31:1349; Crisfield 2000): two
//! elastic blocks with non-matching meshes (3×3 below, 5×5 above, offset) pressed together
//! transmit a uniform contact pressure σ = E δ/H_total (same material, uniaxial stress,
//! frictionless) — here within 2 % at every slave node.

mod common;
use common::*;
use seatlab_fem::bench::hex_block;
use seatlab_model::{ElementKind, MaterialLaw, NormalBehavior};

#[test]
fn non_matching_meshes_transmit_uniform_pressure() {
    let e = 100.0;
    let mut m = hex_block([3, 3, 2], [1.0, 1.0, 0.5], ElementKind::Hex8);
    let mut upper = hex_block([5, 5, 2], [1.0, 1.0, 0.5], ElementKind::Hex8);
    for x in &mut upper.nodes {
        x[2] += 0.5;
    }
    merge(&mut m, &upper, "U");
    with_material(&mut m, MaterialLaw::LinearElastic { e, nu: 0.0 });
    let lower_top = faces_where(&m, |x| (x[2] - 0.5).abs() < 1e-12);
    // Faces at z = 0.5 belong to both blocks: split them by element (lower block first).
    let n_lower = 3 * 3 * 2;
    let (master, slave): (Vec<_>, Vec<_>) = lower_top.into_iter().partition(|f| f.elem < n_lower);
    add_surface(&mut m, "LTOP", master);
    add_surface(&mut m, "UBOT", slave);
    add_pair(&mut m, "UBOT", "LTOP", NormalBehavior::Hard, None);
    let delta = 0.01;
    let s = m.node_sets.clone();
    m.steps = vec![step(
        false,
        1.0,
        vec![
            bc(s["BOTTOM"].clone(), 1, 3, 0.0),
            bc(s["UTOP"].clone(), 1, 2, 0.0),
            bc(s["UTOP"].clone(), 3, 3, -delta),
        ],
    )];
    let (rec, _, handles) = solve(&m);
    let last = rec.frames.last().unwrap();
    let sigma = e * delta / 1.0;
    let cfn = hist(last, "CFN@UBOT");
    assert!((cfn - sigma).abs() < 1e-3 * sigma, "CFN {cfn} vs {sigma}");
    let f = handles[0].latest().unwrap().field;
    assert_eq!(f.pressures.len(), 36);
    let worst = f
        .pressures
        .iter()
        .fold(0.0f64, |w, p| w.max((p / sigma - 1.0).abs()));
    println!(
        "patch test: CFN {cfn:.6} (σA = {sigma}), worst nodal pressure deviation {:.3} %",
        100.0 * worst
    );
    for (p, x) in f.pressures.iter().zip(&f.points) {
        assert!(
            (p - sigma).abs() < 0.02 * sigma,
            "p {p} at {x:?} vs {sigma}"
        );
    }
}
