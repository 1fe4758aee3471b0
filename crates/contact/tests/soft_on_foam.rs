//! Deformable–deformable contact under gravity: a soft Neo-Hookean cube (soft tissue) rests
//! on a hyperfoam block (friction 0.2); at equilibrium the vertical contact force equals
//! the cube's weight ρ g V (statics of the free cube) — within 0.5 %. Quarter model with symmetry planes;
//! the cube starts touching with the gap just closed and contact stabilisation
//! (`*CONTACT CONTROLS, STABILIZE`) holds its rigid-body mode until contact carries it.

mod common;
use common::*;
use seatlab_fem::bench::hex_block;
use seatlab_model::{
    DLoad, ElementKind, Material, MaterialLaw, NormalBehavior, OgdenTerm, SolidSection,
};

#[test]
fn soft_cube_on_foam_block_contact_force_equals_weight() {
    // mm, N, MPa, tonne/mm³.
    let mut m = hex_block([3, 3, 2], [30.0, 30.0, 20.0], ElementKind::Hex8);
    let n_foam = m.elements.len();
    let mut cube = hex_block([2, 2, 2], [12.0, 12.0, 12.0], ElementKind::Hex8);
    for x in &mut cube.nodes {
        x[2] += 20.0;
    }
    merge(&mut m, &cube, "C");
    let all = m.elements.len();
    m.elem_sets.insert("FOAM".into(), (0..n_foam).collect());
    m.elem_sets.insert("BODY".into(), (n_foam..all).collect());
    let rho = 1.0e-8;
    m.materials.insert(
        "FOAM".into(),
        Material {
            name: "FOAM".into(),
            law: Some(MaterialLaw::Hyperfoam {
                terms: vec![OgdenTerm {
                    mu: 0.01,
                    alpha: 8.0,
                }],
                nu: vec![0.0],
            }),
            density: None,
        },
    );
    m.materials.insert(
        "TISSUE".into(),
        Material {
            name: "TISSUE".into(),
            law: Some(MaterialLaw::NeoHooke {
                c10: 0.005,
                d1: 4.0,
            }),
            density: Some(rho),
        },
    );
    m.sections = vec![
        SolidSection {
            elset: "FOAM".into(),
            material: "FOAM".into(),
        },
        SolidSection {
            elset: "BODY".into(),
            material: "TISSUE".into(),
        },
    ];
    let at_20 = faces_where(&m, |x| (x[2] - 20.0).abs() < 1e-9);
    let (foam_top, body_bottom): (Vec<_>, Vec<_>) =
        at_20.into_iter().partition(|f| f.elem < n_foam);
    add_surface(&mut m, "FOAMTOP", foam_top);
    add_surface(&mut m, "BODYBOT", body_bottom);
    add_pair(
        &mut m,
        "BODYBOT",
        "FOAMTOP",
        NormalBehavior::Hard,
        Some(0.2),
    );
    m.interactions.contact_controls.stabilize = Some(1.0);
    let s = m.node_sets.clone();
    let g = 9810.0;
    let mut st = step(
        true,
        0.25,
        vec![
            bc(s["BOTTOM"].clone(), 1, 3, 0.0),
            bc(s["X0"].clone(), 1, 1, 0.0),
            bc(s["Y0"].clone(), 2, 2, 0.0),
            bc(s["CX0"].clone(), 1, 1, 0.0),
            bc(s["CY0"].clone(), 2, 2, 0.0),
        ],
    );
    st.dloads.push(DLoad::Gravity {
        elems: (n_foam..all).collect(),
        g,
        dir: [0.0, 0.0, -1.0],
        amplitude: None,
        op: Default::default(),
    });
    m.steps = vec![st];
    let (rec, _, handles) = solve(&m);
    let last = rec.frames.last().unwrap();
    assert!((last.step_time - 1.0).abs() < 1e-12);
    let weight = rho * g * 12.0 * 12.0 * 12.0;
    let cfn = hist(last, "CFN@BODYBOT");
    let r = handles[0].latest().unwrap();
    // The vertical resultant of pressure and friction carries the weight; the quarter
    // model's horizontal resultant is balanced by the symmetry planes, and the normal-force
    // magnitude CFN exceeds it slightly where the foam surface dishes.
    let fz = r.force[2];
    println!(
        "soft cube on foam: Fz {fz:.6e} N vs weight {weight:.6e} N ({:+.3} %), CFN {cfn:.6e} N",
        100.0 * (fz / weight - 1.0)
    );
    assert!((fz / weight - 1.0).abs() < 5e-3);
    assert!(r.area > 0.9 * 144.0, "contact area {}", r.area);
}
