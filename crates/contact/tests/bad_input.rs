//! Bad contact input is an error naming the keyword and the deck line: undefined or empty
//! surfaces, a rigid master without a rigid body (no reference node), initial penetration
//! beyond the tolerance; `ADJUST=` accepts the same penetration.

mod common;
use common::*;
use seatlab_contact::{ContactError, build_pairs};
use seatlab_fem::bench::hex_block;
use seatlab_model::{ElementKind, MaterialLaw, Model, NormalBehavior, Surface};

fn plate_model(plate_z: f64) -> Model {
    let mut m = hex_block([2, 2, 1], [1.0, 1.0, 0.5], ElementKind::Hex8);
    with_material(&mut m, MaterialLaw::LinearElastic { e: 10.0, nu: 0.3 });
    let top = faces_where(&m, |x| (x[2] - 0.5).abs() < 1e-12);
    add_surface(&mut m, "STOP", top);
    add_rigid_plane(
        &mut m,
        "STOP",
        [0.0, 0.0, plate_z],
        [0.0, 0.0, -1.0],
        [0.5, 0.5, 1.0],
        NormalBehavior::Hard,
        None,
    );
    m.interactions.contact_pairs[0].line = 42;
    m
}

fn err(m: &Model) -> String {
    match build_pairs(m) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn undefined_and_empty_surfaces_name_the_keyword_and_line() {
    let mut m = plate_model(0.5);
    m.interactions.contact_pairs[0].slave = "NOPE".into();
    let e = err(&m);
    assert!(
        e.contains("*CONTACT PAIR (line 42)") && e.contains("slave surface 'NOPE' is not defined"),
        "{e}"
    );
    let mut m = plate_model(0.5);
    m.surfaces
        .insert("STOP".into(), Surface::Element(Vec::new()));
    let e = err(&m);
    assert!(e.contains("line 42") && e.contains("is empty"), "{e}");
    let mut m = plate_model(0.5);
    m.interactions.contact_pairs[0].master = "WALL".into();
    assert!(err(&m).contains("master surface 'WALL' is not defined"));
    let mut m = plate_model(0.5);
    m.interactions.contact_pairs[0].interaction = "GLUE".into();
    assert!(err(&m).contains("surface interaction 'GLUE' is not defined"));
    let mut m = plate_model(0.5);
    m.interactions.contact_pairs[0].two_pass = true;
    assert!(err(&m).contains("two-pass contact is not implemented"));
}

#[test]
fn rigid_master_without_reference_node_is_an_error() {
    let mut m = plate_model(0.5);
    m.interactions.rigid_bodies.clear();
    let e = err(&m);
    assert!(
        e.contains("line 42") && e.contains("not carried by any *RIGID BODY"),
        "{e}"
    );
}

#[test]
fn initial_penetration_beyond_tolerance_is_an_error_unless_adjusted() {
    let m = plate_model(0.45);
    match build_pairs(&m) {
        Err(ContactError::InitialPenetration { line, depth, .. }) => {
            assert_eq!(line, 42);
            assert!((depth - 0.05).abs() < 1e-12);
        }
        other => panic!("expected InitialPenetration, got {:?}", other.err()),
    }
    assert!(err(&m).contains("*CONTACT PAIR (line 42)"));
    let mut m = plate_model(0.45);
    m.interactions.contact_pairs[0].adjust = Some(0.1);
    assert!(build_pairs(&m).is_ok());
    // Within the tolerance (0.1 % of the facet size) is accepted as touching.
    assert!(build_pairs(&plate_model(0.4999999)).is_ok());
}
