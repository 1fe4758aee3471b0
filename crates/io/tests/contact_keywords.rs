//! The contact and rigid-body keywords: a deck with a rigid R3D4 plate and an analytical
//! sphere reads into `model.interactions`; malformed input is an error naming line and keyword.

use seatlab_io::read_inp_str;
use seatlab_model::{AnalyticSurface, ContactFormulation, NormalBehavior};

const DECK: &str = "\
*NODE
1, 0., 0., 0.
2, 1., 0., 0.
3, 1., 1., 0.
4, 0., 1., 0.
5, 0., 0., 1.
6, 1., 0., 1.
7, 1., 1., 1.
8, 0., 1., 1.
100, 0.5, 0.5, 1.
101, 0.5, 0.5, 3.
11, -1., -1., 1.
12, 2., -1., 1.
13, 2., 2., 1.
14, -1., 2., 1.
*ELEMENT, TYPE=C3D8, ELSET=FOAM
1, 1, 2, 3, 4, 5, 6, 7, 8
*ELEMENT, TYPE=R3D4, ELSET=PLATE
10, 11, 14, 13, 12
*SURFACE, NAME=TOP
1, S2
*SURFACE INTERACTION, NAME=FRIC
*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR
1000.
*FRICTION
0.8
*SURFACE INTERACTION, NAME=SMOOTH
*RIGID SURFACE, NAME=BALL, TYPE=SPHERE
0.5, 0.5, 2.5, 1.0
*RIGID BODY, REF NODE=100, ELSET=PLATE
*RIGID BODY, REF NODE=101, ANALYTICAL SURFACE=BALL
*CONTACT PAIR, INTERACTION=FRIC, TYPE=NODE TO SURFACE
TOP, PLATE
*CONTACT PAIR, INTERACTION=SMOOTH, ADJUST=0.01
TOP, BALL
*CONTACT CONTROLS, STABILIZE=0.5
";

#[test]
fn contact_deck_reads_into_interactions() {
    let m = read_inp_str(DECK, "deck.inp").expect("reads");
    let ia = &m.interactions;
    assert_eq!(m.elements.len(), 1, "rigid facets are not solid elements");
    assert_eq!(ia.rigid_elements.len(), 1);
    assert_eq!(ia.rigid_sets["PLATE"], vec![0]);
    let fric = &ia.surface_interactions["FRIC"];
    assert_eq!(fric.normal, NormalBehavior::Linear { k: 1000.0 });
    assert_eq!(fric.friction.unwrap().mu, 0.8);
    assert_eq!(
        ia.surface_interactions["SMOOTH"].normal,
        NormalBehavior::Hard
    );
    assert!(
        matches!(ia.analytic_surfaces["BALL"], AnalyticSurface::Sphere { radius, .. } if radius == 1.0)
    );
    assert_eq!(ia.rigid_bodies.len(), 2);
    assert_eq!(ia.rigid_bodies[0].ref_node, 8);
    assert_eq!(
        ia.contact_pairs[0].formulation,
        ContactFormulation::NodeToSurface
    );
    assert_eq!(ia.contact_pairs[0].line, 33);
    assert_eq!(ia.contact_pairs[1].adjust, Some(0.01));
    assert_eq!(ia.contact_controls.stabilize, Some(0.5));
}

fn error_of(edit: (&str, &str)) -> String {
    let deck = DECK.replace(edit.0, edit.1);
    assert_ne!(deck, DECK, "the edit applies");
    read_inp_str(&deck, "deck.inp").unwrap_err().to_string()
}

#[test]
fn bad_contact_input_names_keyword_and_line() {
    let e = error_of((
        "*RIGID BODY, REF NODE=100, ELSET=PLATE",
        "*RIGID BODY, ELSET=PLATE",
    ));
    assert!(
        e.contains("deck.inp:30") && e.contains("*RIGID BODY") && e.contains("reference node"),
        "{e}"
    );
    let e = error_of(("*FRICTION\n0.8", "*FRICTION\n-0.8"));
    assert!(e.contains("deck.inp:26") && e.contains("*FRICTION"), "{e}");
    let e = error_of(("TOP, PLATE", "TOP"));
    assert!(
        e.contains("deck.inp:33") && e.contains("*CONTACT PAIR"),
        "{e}"
    );
    let e = error_of(("ANALYTICAL SURFACE=BALL", "ANALYTICAL SURFACE=BOWL"));
    assert!(e.contains("BOWL") && e.contains("not defined"), "{e}");
    let e = error_of(("*SURFACE INTERACTION, NAME=FRIC\n", ""));
    assert!(e.contains("must follow a *SURFACE INTERACTION"), "{e}");
}
