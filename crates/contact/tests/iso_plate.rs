//! Virtual ISO 3386-1 compression with a rigid R3D4 plate and friction 0.8: a hyperfoam
//! block (ν = 0) pressed to 70 % and released, in two steps. With ν = 0 the foam does not
//! expand laterally, so the block stays homogeneous under any friction and the plate force
//! is the closed form F = A·2μ/α (λ^(α−1) − 1/λ), λ = 1 − δ/H (uniaxial strain of the
//! one-term hyperfoam with β = 0, Ogden 1972 / Storåkers 1986). On release the plate lifts
//! off and the force returns to zero.

mod common;
use common::*;
use seatlab_fem::bench::hex_block;
use seatlab_model::{
    ContactFormulation, ContactPair, ElementKind, Friction, MaterialLaw, NormalBehavior, OgdenTerm,
    RigidBody, RigidElement, SurfaceInteraction,
};

#[test]
fn rigid_r3d4_plate_compresses_foam_to_70_percent_and_back() {
    let (l, h) = (100.0, 50.0);
    let (mu, alpha) = (0.01, 8.0);
    let mut m = hex_block([2, 2, 2], [l, l, h], ElementKind::Hex8);
    with_material(
        &mut m,
        MaterialLaw::Hyperfoam {
            terms: vec![OgdenTerm { mu, alpha }],
            nu: vec![0.0],
        },
    );
    let top = faces_where(&m, |x| (x[2] - h).abs() < 1e-12);
    add_surface(&mut m, "FOAMTOP", top);
    // Plate nodes (no element DOFs: they move with the reference node), normal −z.
    let base = m.nodes.len();
    for p in [
        [-20.0, -20.0],
        [-20.0, 120.0],
        [120.0, 120.0],
        [120.0, -20.0],
    ] {
        m.nodes.push([p[0], p[1], h]);
        m.node_labels.push(m.nodes.len() as i64);
    }
    let r = m.nodes.len();
    m.nodes.push([50.0, 50.0, h + 10.0]);
    m.node_labels.push(m.nodes.len() as i64);
    let ia = &mut m.interactions;
    ia.rigid_elements.push(RigidElement {
        label: 1000,
        nodes: (base..base + 4).collect(),
    });
    ia.rigid_sets.insert("PLATE".into(), vec![0]);
    ia.rigid_bodies.push(RigidBody {
        ref_node: r,
        elset: Some("PLATE".into()),
        nset: None,
        analytic_surface: None,
        line: 0,
    });
    ia.surface_interactions.insert(
        "FRIC".into(),
        SurfaceInteraction {
            name: "FRIC".into(),
            normal: NormalBehavior::Hard,
            friction: Some(Friction {
                mu: 0.8,
                stick_slope: None,
            }),
            line: 0,
        },
    );
    ia.contact_pairs.push(ContactPair {
        interaction: "FRIC".into(),
        slave: "FOAMTOP".into(),
        master: "PLATE".into(),
        formulation: ContactFormulation::SurfaceToSurface,
        adjust: None,
        two_pass: false,
        line: 0,
    });
    let s = m.node_sets.clone();
    let fixed = vec![
        bc(s["BOTTOM"].clone(), 3, 3, 0.0),
        bc(s["ORIGIN"].clone(), 1, 2, 0.0),
        bc(s["XLINE"].clone(), 2, 2, 0.0),
        bc(vec![r], 1, 2, 0.0),
        bc(vec![r], 4, 6, 0.0),
    ];
    let mut down = fixed.clone();
    down.push(bc(vec![r], 3, 3, -0.7 * h));
    let mut s1 = step(true, 0.05, down);
    s1.static_params.max = 0.1;
    let mut up = fixed;
    up.push(bc(vec![r], 3, 3, 0.0));
    let mut s2 = s1.clone();
    s2.boundaries = up;
    m.steps = vec![s1, s2];
    let (rec, _, _) = solve(&m);
    let closed_form = |d: f64| {
        let lam = 1.0 - d / h;
        -(l * l) * 2.0 * mu / alpha * (lam.powf(alpha - 1.0) - 1.0 / lam)
    };
    let mut worst: f64 = 0.0;
    for f in &rec.frames {
        // Loading in step 1, unloading along the same (elastic) curve in step 2.
        let t = if f.step == 0 {
            f.step_time
        } else {
            1.0 - f.step_time
        };
        let d = 0.7 * h * t;
        let (cfn, exact) = (hist(f, "CFN@FOAMTOP"), closed_form(d));
        if exact > 5e-2 * closed_form(0.7 * h) {
            worst = worst.max((cfn / exact - 1.0).abs());
        }
    }
    let last1 = rec.frames.iter().rfind(|f| f.step == 0).unwrap();
    let (cfn, exact) = (hist(last1, "CFN@FOAMTOP"), closed_form(0.7 * h));
    println!(
        "ISO plate: at 70 %: CFN {cfn:.4} N vs closed form {exact:.4} N; worst over loading and unloading (force > 5 % of peak) {:.3} %",
        100.0 * worst
    );
    assert!(worst < 0.01, "worst relative force error {worst}");
    let end = rec.frames.last().unwrap();
    assert_eq!(end.step, 1);
    // Released: the plate is back at z = H where the recovered foam just touches it; what is
    // left is within the augmented-Lagrangian gap tolerance (0.1 % of the facet size).
    let residual = hist(end, "CFN@FOAMTOP");
    println!("ISO plate: after release CFN {residual:.3e} N");
    assert!(residual < 5e-3 * exact, "force after release {residual}");
}
