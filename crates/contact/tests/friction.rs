//! Frictional sliding: an elastic block pressed onto a rigid plane and then pushed across
//! it. In gross slip the tangential/normal contact force ratio equals μ (Coulomb's law);
//! pushed less than the stick limit, it does not slip (only the elastic stick slip τ/ε_T).

mod common;
use common::*;
use seatlab_fem::bench::hex_block;
use seatlab_model::{ElementKind, MaterialLaw, Model, NormalBehavior};

const MU: f64 = 0.3;

/// Block [0,1]²×[0,0.5] on the plane z = 0; the top is pressed down by δ, then moved by `s` in x.
fn sliding_block(s: f64) -> (Model, usize) {
    scaled_sliding_block(s, 1.0, 1.0)
}

/// The same block in other units: lengths × `l`, stresses × `sigma` (forces × l²·sigma).
fn scaled_sliding_block(s: f64, l: f64, sigma: f64) -> (Model, usize) {
    let h = 0.5 * l;
    let mut m = hex_block([2, 2, 2], [l, l, h], ElementKind::Hex8);
    with_material(
        &mut m,
        MaterialLaw::LinearElastic {
            e: 10.0 * sigma,
            nu: 0.3,
        },
    );
    let bottom = faces_where(&m, |x| x[2].abs() < 1e-12);
    add_surface(&mut m, "SBOT", bottom);
    let r = add_rigid_plane(
        &mut m,
        "SBOT",
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.5 * l, 0.5 * l, -0.1 * l],
        NormalBehavior::Hard,
        Some(MU),
    );
    let top = m.node_sets["TOP"].clone();
    let delta = 0.02 * l;
    let press = vec![
        bc(top.clone(), 1, 2, 0.0),
        bc(top.clone(), 3, 3, -delta),
        bc(vec![r], 1, 6, 0.0),
    ];
    let mut s1 = step(true, 1.0, press.clone());
    s1.name = "PRESS".into();
    let mut push = press;
    push[0] = bc(top.clone(), 2, 2, 0.0);
    push.push(bc(top, 1, 1, s * l));
    let mut s2 = step(true, 0.25, push);
    s2.name = "PUSH".into();
    m.steps = vec![s1, s2];
    (m, r)
}

/// Mean x displacement of the bottom nodes at the last frame.
fn bottom_slip(m: &Model, u: &[f64]) -> f64 {
    let b = &m.node_sets["BOTTOM"];
    // Node-major DOFs, 3 per solid node; the reference node is last.
    b.iter().map(|&n| u[3 * n]).sum::<f64>() / b.len() as f64
}

#[test]
fn gross_slip_transmits_mu_times_the_normal_force() {
    let (m, _) = sliding_block(0.2);
    let (rec, _, _) = solve(&m);
    let last = rec.frames.last().unwrap();
    assert_eq!(last.step, 1);
    let (cfn, cfs) = (hist(last, "CFN@SBOT"), hist(last, "CFS@SBOT"));
    assert!(cfn > 0.0);
    assert!(
        (cfs / cfn - MU).abs() < 1e-3 * MU,
        "CFS/CFN = {} vs μ = {MU}",
        cfs / cfn
    );
    // The block slid: its bottom moved with the top (within its shear deformation).
    assert!(bottom_slip(&m, &last.u) > 0.15);
}

#[test]
fn below_the_stick_limit_the_block_does_not_slip() {
    let (m, _) = sliding_block(0.002);
    let (rec, _, _) = solve(&m);
    let last = rec.frames.last().unwrap();
    let (cfn, cfs) = (hist(last, "CFN@SBOT"), hist(last, "CFS@SBOT"));
    assert!(
        cfs < 0.9 * MU * cfn,
        "CFS/CFN = {} should be below μ",
        cfs / cfn
    );
    // Only the elastic stick slip of the penalty regularisation remains (τ/ε_T with
    // ε_T = 10 E/h = 400): a small fraction of the imposed top motion (0.2 % of the
    // gross-slip case's motion).
    let slip = bottom_slip(&m, &last.u).abs();
    assert!(slip < 0.1 * 0.002, "bottom slip {slip:e}");
}

/// Unit independence (the penalty is scaled from E/h): the sliding case in mm–N–MPa and in
/// m–N–Pa gives the same forces (N in both) and the same Newton iteration counts.
#[test]
fn mm_mpa_and_m_pa_give_the_same_answer_and_iterations() {
    let (mm, _) = scaled_sliding_block(0.2, 1.0, 1.0);
    let (m, _) = scaled_sliding_block(0.2, 1e-3, 1e6);
    let (a, ia, _) = solve(&mm);
    let (b, ib, _) = solve(&m);
    let its = |i: &seatlab_fem::SolveInfo| -> Vec<usize> {
        i.increments
            .iter()
            .filter(|r| r.converged)
            .map(|r| r.iterations.len())
            .collect()
    };
    assert_eq!(its(&ia), its(&ib));
    let (fa, fb) = (a.frames.last().unwrap(), b.frames.last().unwrap());
    for key in ["CFN@SBOT", "CFS@SBOT"] {
        let (x, y) = (hist(fa, key), hist(fb, key));
        // Forces: MPa·mm² = N = Pa·m², so the values must agree.
        assert!((x - y).abs() < 1e-6 * x.abs(), "{key}: {x} vs {y}");
    }
    println!(
        "iterations per increment (both unit systems): {:?}",
        its(&ia)
    );
}
