//! The `.inp` reader against hand-written decks: what each keyword produces, and that
//! malformed or unsupported input is an error naming file, line and keyword.

use seatlab_io::{read_inp, read_inp_str};
use seatlab_model::{DLoad, ElementKind, FaceRef, MaterialLaw, Op, OutputKind, Surface};

/// Two C3D8 hexes stacked in z (12 nodes) with sets, a surface, two materials and two steps.
const DECK: &str = "\
*Heading
Two bricks, one line
** a comment
*node, nset=All
1, 0., 0., 0.
2, 1., 0., 0.
3, 1., 1., 0.
4, 0., 1., 0.
5, 0., 0., 1.
6, 1., 0., 1.
7, 1., 1., 1.
8, 0., 1., 1.
9, 0., 0., 2.
10, 1., 0., 2.
11, 1.D0, 1., 2.
12, 0., 1., 2.E0
*Element, TYPE=c3d8,
 ELSET=Foam
1, 1, 2, 3, 4, 5, 6, 7, 8
2, 5, 6, 7, 8,
   9, 10, 11, 12
*NSET, NSET=BOT, GENERATE
1, 4
*nset, nset=top
9, 10, 11, 12,
*NSET, NSET=BOTH
bot, TOP
*ELSET, ELSET=E2
2
*Surface, name=TopS, type=ELEMENT
E2, S2
*SURFACE, NAME=botn, TYPE=NODE
BOT
*SOLID SECTION, ELSET=FOAM, MATERIAL=pu
,
*MATERIAL, NAME=PU
*HYPERFOAM, N=2
0.0164, 8.88, 0.00139, -1.18, 0.0, 0.0
*DENSITY
5.e-11
*MATERIAL, NAME=skin
*HYPERELASTIC, OGDEN, N=1
0.01, 6., 2.
*AMPLITUDE, NAME=ramp2, TIME=TOTAL TIME
0., 0., 1., 1., 2., 0.
*BOUNDARY
BOT, 3
1, PINNED
*STEP, NLGEOM, INC=200, UNSYMM=YES
Press
*STATIC
.0015, 1.00, , .05
*BOUNDARY
TOP, 3, 3, -1.
*CLOAD, AMPLITUDE=RAMP2
10, 1, 0.5
11, 1, 0.5
*DLOAD
, GRAV, 9810., 0., 0., -2.
E2, P2, 0.01
*DSLOAD
TOPS, P, 0.02
*NODE PRINT, NSET=TOP, TOTALS=YES
U, RF
*OUTPUT, FIELD, FREQUENCY=4
*ELEMENT OUTPUT
S, E
*END STEP
*STEP
*STATIC
*BOUNDARY, OP=NEW
top, 3, 3, 0.
*END STEP
";

#[test]
fn reads_every_keyword_of_the_sample_deck() {
    let m = read_inp_str(DECK, "deck.inp").expect("deck reads");
    assert_eq!(m.heading, "Two bricks, one line");
    assert_eq!(m.nodes.len(), 12);
    assert_eq!(m.nodes[10], [1.0, 1.0, 2.0]);
    assert_eq!(m.elements.len(), 2);
    assert_eq!(m.elements[1].kind, ElementKind::Hex8);
    assert_eq!(m.elements[1].nodes, (4..12).collect::<Vec<_>>());
    assert_eq!(m.node_sets["BOT"], vec![0, 1, 2, 3]);
    assert_eq!(m.node_sets["BOTH"], vec![0, 1, 2, 3, 8, 9, 10, 11]);
    assert_eq!(m.node_sets["ALL"].len(), 12);
    assert_eq!(m.elem_sets["FOAM"], vec![0, 1]);
    assert_eq!(
        m.surfaces["TOPS"],
        Surface::Element(vec![FaceRef { elem: 1, face: 2 }])
    );
    assert_eq!(m.surfaces["BOTN"], Surface::Node(vec![0, 1, 2, 3]));
    assert_eq!(m.sections[0].material, "PU");
    match &m.materials["PU"].law {
        Some(MaterialLaw::Hyperfoam { terms, nu }) => {
            assert_eq!(terms.len(), 2);
            assert_eq!((terms[1].mu, terms[1].alpha), (0.00139, -1.18));
            assert_eq!(nu, &vec![0.0, 0.0]);
        }
        other => panic!("expected hyperfoam, got {other:?}"),
    }
    assert_eq!(m.materials["PU"].density, Some(5e-11));
    assert!(
        matches!(&m.materials["SKIN"].law, Some(MaterialLaw::Ogden { d, .. }) if d == &vec![2.0])
    );
    let a = &m.amplitudes["RAMP2"];
    assert!(a.total_time);
    assert_eq!(a.value(1.5), 0.5);

    assert_eq!(m.steps.len(), 2);
    let s = &m.steps[0];
    assert!(s.nlgeom);
    assert_eq!(s.max_increments, 200);
    assert_eq!(
        (s.static_params.initial, s.static_params.total),
        (0.0015, 1.0)
    );
    assert_eq!(
        (s.static_params.min, s.static_params.max),
        (0.0015f64.min(1e-5), 0.05)
    );
    // Model-data BCs come first: BOT dof 3, node 1 PINNED, then the step's own.
    assert_eq!(s.boundaries.len(), 3);
    assert_eq!((s.boundaries[0].first, s.boundaries[0].last), (3, 3));
    assert_eq!(
        (
            s.boundaries[1].first,
            s.boundaries[1].last,
            &s.boundaries[1].nodes
        ),
        (1, 3, &vec![0])
    );
    assert_eq!(s.boundaries[2].value, -1.0);
    // Two CLOAD lines with the same dof and value merge into one entry.
    assert_eq!(s.cloads.len(), 1);
    assert_eq!(s.cloads[0].nodes, vec![9, 10]);
    assert_eq!(s.cloads[0].amplitude.as_deref(), Some("RAMP2"));
    match &s.dloads[0] {
        DLoad::Gravity { elems, g, dir, .. } => {
            assert_eq!(elems, &vec![0, 1]);
            assert_eq!(*g, 9810.0);
            assert_eq!(dir, &[0.0, 0.0, -1.0]);
        }
        other => panic!("expected gravity, got {other:?}"),
    }
    assert!(
        matches!(&s.dloads[1], DLoad::Pressure { faces, p, .. } if faces == &vec![FaceRef { elem: 1, face: 2 }] && *p == 0.01)
    );
    assert!(matches!(&s.dloads[2], DLoad::Pressure { p, .. } if *p == 0.02));
    assert_eq!(s.outputs.len(), 2);
    assert_eq!(s.outputs[0].kind, OutputKind::Node);
    assert_eq!(s.outputs[0].set.as_deref(), Some("TOP"));
    assert_eq!(s.outputs[0].variables, vec!["U", "RF"]);
    assert_eq!(
        (s.outputs[1].kind, s.outputs[1].frequency),
        (OutputKind::Element, 4)
    );
    let s2 = &m.steps[1];
    assert_eq!(s2.name, "Step-2");
    assert_eq!(s2.static_params.total, 1.0);
    assert_eq!(s2.boundaries[0].op, Op::New);
    assert_eq!(m.element_materials().unwrap().len(), 2);
}

#[test]
fn include_is_relative_to_the_including_file() {
    let dir = std::env::temp_dir().join(format!("seatlab-io-incl-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("mesh")).unwrap();
    let (head, rest) = DECK.split_at(DECK.find("*Element").unwrap());
    std::fs::write(
        dir.join("mesh/nodes.inp"),
        head.replace("*Heading\nTwo bricks, one line\n", ""),
    )
    .unwrap();
    std::fs::write(dir.join("mesh/mesh.inp"), "*INCLUDE, INPUT=nodes.inp\n").unwrap();
    std::fs::write(
        dir.join("main.inp"),
        format!("*HEADING\nTwo bricks, one line\n*include, input=mesh/mesh.inp\n{rest}"),
    )
    .unwrap();
    let m = read_inp(&dir.join("main.inp")).expect("reads with includes");
    assert_eq!(m, read_inp_str(DECK, "deck.inp").unwrap());
    // An error inside an included file names that file and its line.
    std::fs::write(dir.join("mesh/nodes.inp"), "*NODE\n1, 0, 0, zero\n").unwrap();
    let e = read_inp(&dir.join("main.inp")).unwrap_err();
    assert!(e.file.ends_with("mesh/nodes.inp"), "{e}");
    assert_eq!((e.line, e.keyword.as_str()), (2, "NODE"));
    // A file including itself stops with an error, not a stack overflow.
    std::fs::write(dir.join("self.inp"), "*INCLUDE, INPUT=self.inp\n").unwrap();
    let e = read_inp(&dir.join("self.inp")).unwrap_err();
    assert!(e.message.contains("nested"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn tetrahedra_and_named_boundaries() {
    let deck = "*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n4,0,0,1\n5,.5,0,0\n6,.5,.5,0\n7,0,.5,0\n8,0,0,.5\n9,.5,0,.5\n10,0,.5,.5\n\
*ELEMENT, TYPE=C3D10M, ELSET=T\n1, 1,2,3,4,5,6,7,8,9,10\n*ELEMENT, TYPE=C3D4, ELSET=T4\n2, 1,2,3,4\n\
*STEP\n*STATIC\n*BOUNDARY\n1, ENCASTRE\n2, XSYMM\n*DLOAD\n1, P4, 1.5\n*END STEP\n";
    let m = read_inp_str(deck, "t.inp").unwrap();
    assert_eq!(m.elements[0].kind, ElementKind::Tet10M);
    assert_eq!(m.elements[1].kind, ElementKind::Tet4);
    let b: Vec<_> = m.steps[0]
        .boundaries
        .iter()
        .map(|b| (b.nodes[0], b.first, b.last))
        .collect();
    assert_eq!(b, vec![(0, 1, 6), (1, 1, 1), (1, 5, 6)]);
}

/// `(deck, line, keyword, words the message must contain)`.
fn expect_error(deck: &str, line: usize, keyword: &str, words: &[&str]) {
    let e = read_inp_str(deck, "bad.inp").expect_err(deck);
    let text = e.to_string();
    assert_eq!((e.line, e.keyword.as_str()), (line, keyword), "{text}");
    assert!(text.starts_with(&format!("bad.inp:{line}: ")), "{text}");
    for w in words {
        assert!(text.contains(w), "'{text}' should contain '{w}'");
    }
}

const NODES: &str = "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n";

#[test]
fn malformed_and_unsupported_input_names_file_line_and_keyword() {
    expect_error("1, 2, 3\n", 1, "", &["before the first keyword"]);
    expect_error("*NODE\n1, 0, x\n", 2, "NODE", &["field 3", "number", "'x'"]);
    expect_error("*NODE\n1, 0\n1, 1\n", 3, "NODE", &["defined twice"]);
    expect_error(
        "*NODE, SYSTEM=C\n",
        1,
        "NODE",
        &["SYSTEM", "supported: NSET"],
    );
    expect_error(
        "*FOO, BAR\n",
        1,
        "FOO",
        &["unsupported keyword", "HYPERFOAM"],
    );
    expect_error(
        &format!("{NODES}*ELEMENT, TYPE=S4R\n1,1,2,3,4\n"),
        6,
        "ELEMENT",
        &["S4R", "C3D8"],
    );
    expect_error(
        &format!("{NODES}*ELEMENT, TYPE=C3D4\n1,1,2,3\n"),
        7,
        "ELEMENT",
        &["4 node labels", "found 4 fields"],
    );
    expect_error(
        &format!("{NODES}*ELEMENT, TYPE=C3D4\n1,1,2,3,9\n"),
        7,
        "ELEMENT",
        &["node 9 is not defined"],
    );
    expect_error(
        &format!("{NODES}*ELEMENT\n1,1,2,3,4\n"),
        6,
        "ELEMENT",
        &["TYPE="],
    );
    expect_error(
        &format!("{NODES}*NSET, NSET=A\n1, B\n"),
        7,
        "NSET",
        &["'B'", "node set"],
    );
    expect_error(
        &format!("{NODES}*NSET, NSET=A, GENERATE\n4, 1\n"),
        7,
        "NSET",
        &["GENERATE"],
    );
    expect_error(
        &format!("{NODES}*ELEMENT, TYPE=C3D4, ELSET=E\n1,1,2,3,4\n*SURFACE, NAME=S\nE, S5\n"),
        9,
        "SURFACE",
        &["only faces 1..4"],
    );
    expect_error(
        "*MATERIAL, NAME=M\n*HYPERFOAM, N=2\n1, 2, 3, 4, 0\n",
        2,
        "HYPERFOAM",
        &["expected 6 constants", "found 5"],
    );
    expect_error(
        "*MATERIAL, NAME=M\n*HYPERFOAM, N=1\n1, 2, 0.5\n",
        2,
        "HYPERFOAM",
        &["nu = 0.5"],
    );
    expect_error(
        "*MATERIAL, NAME=M\n*HYPERFOAM, TEST DATA INPUT\n",
        2,
        "HYPERFOAM",
        &["TEST DATA INPUT"],
    );
    expect_error(
        "*MATERIAL, NAME=M\n*HYPERELASTIC, MOONEY-RIVLIN\n1, 2, 3\n",
        2,
        "HYPERELASTIC",
        &["MOONEY-RIVLIN"],
    );
    expect_error("*ELASTIC\n1, 0.3\n", 1, "ELASTIC", &["outside a *MATERIAL"]);
    expect_error(
        "*MATERIAL, NAME=M\n*ELASTIC\n1, 0.3\n*ELASTIC\n2, 0.3\n",
        4,
        "ELASTIC",
        &["already has"],
    );
    expect_error(
        &format!(
            "{NODES}*ELEMENT, TYPE=C3D4, ELSET=E\n1,1,2,3,4\n*SOLID SECTION, ELSET=E, MATERIAL=STEEL\n"
        ),
        8,
        "SOLID SECTION",
        &["material 'STEEL' is not defined"],
    );
    expect_error(
        "*SOLID SECTION, ELSET=E, MATERIAL=M\n",
        1,
        "SOLID SECTION",
        &["element set 'E'"],
    );
    expect_error("*STEP\n*STATIC\n", 1, "STEP", &["END STEP"]);
    expect_error("*STEP\n*END STEP\n", 2, "END STEP", &["no procedure"]);
    expect_error(
        "*STEP\n*STATIC\n0.5, 0.1\n*END STEP\n",
        2,
        "STATIC",
        &["initial 0.5, total 0.1"],
    );
    expect_error("*STEP, AMPLITUDE=STEP\n", 1, "STEP", &["RAMP"]);
    expect_error(
        &format!("{NODES}*STEP\n*STATIC\n*BOUNDARY\n1, 7\n*END STEP\n"),
        9,
        "BOUNDARY",
        &["7", "1..6"],
    );
    expect_error(
        &format!("{NODES}*STEP\n*STATIC\n*BOUNDARY\n1, FIXED\n*END STEP\n"),
        9,
        "BOUNDARY",
        &["FIXED", "ENCASTRE"],
    );
    expect_error(
        &format!("{NODES}*STEP\n*STATIC\n*BOUNDARY, AMPLITUDE=A\n1, 1\n*END STEP\n"),
        8,
        "BOUNDARY",
        &["amplitude 'A' is not defined"],
    );
    expect_error(
        &format!("{NODES}*BOUNDARY\n1, 1, 1, 2.0\n*STEP\n*STATIC\n*END STEP\n"),
        7,
        "BOUNDARY",
        &["non-zero"],
    );
    expect_error(
        &format!("{NODES}*CLOAD\n1, 1, 2.0\n"),
        6,
        "CLOAD",
        &["inside *STEP"],
    );
    expect_error(
        &format!("{NODES}*STEP\n*STATIC\n*DLOAD\n1, BX, 2.0\n*END STEP\n"),
        9,
        "DLOAD",
        &["BX"],
    );
    expect_error(
        &format!("{NODES}*STEP\n*STATIC\n*NODE PRINT, NSET=NOPE\nU\n*END STEP\n"),
        8,
        "NODE PRINT",
        &["NOPE"],
    );
    expect_error(
        &format!("{NODES}*NSET,NSET=A\n1\n*STEP\n*STATIC\n*NODE PRINT, NSET=A\nNT\n*END STEP\n"),
        11,
        "NODE PRINT",
        &["'NT'", "U, RF"],
    );
    expect_error("*AMPLITUDE, NAME=A\n0, 0, 1\n", 1, "AMPLITUDE", &["pairs"]);
    expect_error(
        "*AMPLITUDE, NAME=A\n0, 0, 1, 1\n1, 2\n",
        3,
        "AMPLITUDE",
        &["increase"],
    );
    expect_error("*INCLUDE, INPUT=x.inp\n", 1, "INCLUDE", &["memory"]);
    expect_error("*NODE, NSET\n1,0,0,0\n", 1, "NODE", &["NSET needs a value"]);
}

#[test]
fn unreadable_file_is_an_error_with_the_path() {
    let e = read_inp(std::path::Path::new("/nonexistent/deck.inp")).unwrap_err();
    assert_eq!(e.line, 0);
    assert!(
        e.to_string()
            .starts_with("/nonexistent/deck.inp: cannot read"),
        "{e}"
    );
}

#[test]
fn the_sample_deck_round_trips_through_the_writer() {
    let m = read_inp_str(DECK, "deck.inp").unwrap();
    let text = seatlab_io::write_inp(&m).unwrap();
    assert_eq!(read_inp_str(&text, "written.inp").unwrap(), m, "{text}");
}

/// Regression (found by the keyword-soup property test): a GENERATE range spanning all of
/// i64 overflowed and aborted with "capacity overflow".
#[test]
fn generate_over_the_whole_label_range_is_an_error_not_an_overflow() {
    expect_error(
        &format!("{NODES}*NSET, NSET=A, GENERATE\n-9223372036854775808, 9223372036854775807, 1\n"),
        7,
        "NSET",
        &["18446744073709551616 labels", "only 4 are defined"],
    );
}
