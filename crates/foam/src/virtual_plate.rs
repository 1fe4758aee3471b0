//! The frictional rigid plate of the virtual ISO 3386-1 test (thesis: "a contact pair is
//! defined between the rigid plate … and a slave surface composed of the faces of the elements
//! in the contact region. The friction coefficient between the rigid plate and the foam is 0.8").
//!
//! The bonded model of [`crate::virtual_test`] is turned into the contact model: the top nodes
//! lose their prescribed motion, an R3D4 plate (larger than the block) is placed on the top face
//! as a rigid body with a reference node above it, and the reference node carries the plate
//! travel (x, y and rotations fixed). `*CONTACT PAIR`: slave `TOPFACE`, master `PLATE`, hard
//! contact with Coulomb friction μ. The plate force is the contact normal force `CFN@TOPFACE`.

use seatlab_model::{
    Boundary, ContactFormulation, ContactPair, Friction, Model, NormalBehavior, Op, RigidBody,
    RigidElement, SurfaceInteraction,
};

use crate::virtual_test::TOP;

/// Node set of the plate's reference node.
pub const PLATE_REF: &str = "PLATEREF";
/// Slave surface name; the contact history columns are `CFN@TOPFACE`, ….
pub const SLAVE: &str = "TOPFACE";

/// Replaces the bonded top of `m` by a rigid plate with friction `mu`, travel `travel` (mm).
pub fn add_rigid_plate(m: &mut Model, mu: f64, travel: f64) {
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for p in &m.nodes {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let (w, d, h) = (hi[0] - lo[0], hi[1] - lo[1], hi[2]);
    let base = m.nodes.len();
    for (x, y) in [(-0.2, -0.2), (1.2, -0.2), (1.2, 1.2), (-0.2, 1.2)] {
        // listed counter-clockwise seen from +z, then reversed below: the positive side of a
        // facet is the right-handed one, and it must face down, towards the foam
        m.nodes.push([lo[0] + x * w, lo[1] + y * d, h]);
    }
    m.nodes[base..base + 4].reverse();
    let r = m.nodes.len();
    m.nodes
        .push([lo[0] + 0.5 * w, lo[1] + 0.5 * d, h + 0.2 * (w + d) / 2.0]);
    m.node_labels = (1..=m.nodes.len() as i64).collect();
    m.node_sets.insert(PLATE_REF.into(), vec![r]);
    let ia = &mut m.interactions;
    ia.rigid_elements.push(RigidElement {
        label: m.elements.len() as i64 + 1,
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
        "ISO3386".into(),
        SurfaceInteraction {
            name: "ISO3386".into(),
            normal: NormalBehavior::Hard,
            friction: Some(Friction {
                mu,
                stick_slope: None,
            }),
            line: 0,
        },
    );
    ia.contact_pairs.push(ContactPair {
        interaction: "ISO3386".into(),
        slave: SLAVE.into(),
        master: "PLATE".into(),
        formulation: ContactFormulation::SurfaceToSurface,
        adjust: None,
        two_pass: false,
        line: 0,
    });
    let top = m.node_sets[TOP].clone();
    let bc = |first: u8, last: u8, value: f64| Boundary {
        nodes: vec![r],
        first,
        last,
        value,
        amplitude: None,
        op: Op::Mod,
    };
    for (i, s) in m.steps.iter_mut().enumerate() {
        s.boundaries.retain(|b| b.nodes != top);
        s.boundaries.extend([
            bc(1, 2, 0.0),
            bc(4, 6, 0.0),
            bc(3, 3, if i == 0 { -travel } else { 0.0 }),
        ]);
    }
}
