//! A rigid analytical plate (plane carried by a reference node) compresses an elastic block:
//! frictionless, the block is in uniaxial stress and the plate force is F = E·(δ/H)·A
//! (small strain, linear elasticity — closed form) within 0.5 % (the augmented-Lagrangian
//! gap tolerance, 0.1 % of the facet size); the contact pressure is uniform and
//! the contact area is the current (laterally expanded) face area.

mod common;
use common::*;
use seatlab_fem::bench::hex_block;
use seatlab_model::{ElementKind, MaterialLaw, NormalBehavior};

#[test]
fn frictionless_plate_gives_uniaxial_stress() {
    let (l, h) = (1.0, 0.5);
    let mut m = hex_block([3, 3, 2], [l, l, h], ElementKind::Hex8);
    let e = 10.0;
    with_material(&mut m, MaterialLaw::LinearElastic { e, nu: 0.3 });
    let top = faces_where(&m, |x| (x[2] - h).abs() < 1e-12);
    add_surface(&mut m, "STOP", top);
    let r = add_rigid_plane(
        &mut m,
        "STOP",
        [0.0, 0.0, h],
        [0.0, 0.0, -1.0],
        [0.5, 0.5, h],
        NormalBehavior::Hard,
        None,
    );
    let delta = 0.2 * h;
    let s = &m.node_sets;
    let bcs = vec![
        bc(s["BOTTOM"].clone(), 3, 3, 0.0),
        bc(s["ORIGIN"].clone(), 1, 2, 0.0),
        bc(s["XLINE"].clone(), 2, 2, 0.0),
        bc(vec![r], 1, 2, 0.0),
        bc(vec![r], 3, 3, -delta),
        bc(vec![r], 4, 6, 0.0),
    ];
    m.steps = vec![step(false, 0.5, bcs)];
    let (rec, _info, handles) = solve(&m);
    let last = rec.frames.last().unwrap();
    let exact = e * delta / h * l * l;
    let cfn = hist(last, "CFN@STOP");
    assert!((cfn - exact).abs() < 5e-3 * exact, "CFN {cfn} vs {exact}");
    let res = handles[0].latest().unwrap();
    // Contact area in the current configuration: the lateral strain −ν ε_z widens the face
    // to (1 + ν δ/H)² (linear kinematics: x = X + u exactly).
    let a_cur = (1.0 + 0.3 * delta / h).powi(2);
    assert!(
        (res.area - a_cur).abs() < 5e-4 * a_cur,
        "area {} vs {a_cur}",
        res.area
    );
    // The transmitted force over the current area.
    let sigma = exact / a_cur;
    for (p, a) in res.field.pressures.iter().zip(&res.field.areas) {
        assert!(*a > 0.0);
        assert!((p - sigma).abs() < 5e-3 * sigma, "pressure {p} vs {sigma}");
    }
}
