//! Properties of the `.inp` reader and writer: the reader never panics on arbitrary bytes
//! or on random keyword soup (the same property the cargo-fuzz target `fuzz/` checks with
//! coverage guidance), and `read(write(m)) == m` for random models.

use proptest::prelude::*;
use seatlab_io::{read_inp_str, write_inp};
use seatlab_model::{
    Boundary, Element, ElementKind, Material, MaterialLaw, Model, OgdenTerm, Op, SolidSection, Step,
};

/// Pieces of real decks, recombined at random.
const WORDS: &[&str] = &[
    "*NODE",
    "*ELEMENT, TYPE=C3D8",
    "*ELEMENT, TYPE=C3D4, ELSET=E",
    "*ELEMENT, TYPE=C3D10",
    "*NSET, NSET=A",
    "*NSET, NSET=A, GENERATE",
    "*ELSET, ELSET=E",
    "*ELSET, ELSET=E, GENERATE",
    "*SURFACE, NAME=S",
    "*SURFACE, NAME=S, TYPE=NODE",
    "*SOLID SECTION, ELSET=E, MATERIAL=M",
    "*MATERIAL, NAME=M",
    "*HYPERFOAM, N=2",
    "*HYPERFOAM, N=1, POISSON=0.1",
    "*HYPERELASTIC, OGDEN, N=2",
    "*HYPERELASTIC, NEO HOOKE",
    "*ELASTIC",
    "*DENSITY",
    "*AMPLITUDE, NAME=AM",
    "*STEP, NLGEOM, INC=5",
    "*STATIC",
    "*STATIC, DIRECT",
    "*END STEP",
    "*BOUNDARY",
    "*BOUNDARY, OP=NEW, AMPLITUDE=AM",
    "*CLOAD",
    "*DLOAD",
    "*DSLOAD",
    "*NODE PRINT, NSET=A",
    "*EL PRINT, ELSET=E",
    "*OUTPUT, FIELD",
    "*NODE OUTPUT",
    "*INCLUDE, INPUT=x",
    "*HEADING",
    "** c",
    "1, 0, 0, 0",
    "2, 1., 0, 0",
    "3, 0, 1, 0",
    "4, 0, 0, 1",
    "1, 1, 2, 3, 4",
    "1, 1, 2, 3, 4,",
    "5, 6, 7, 8",
    "1, 4, 1",
    "1, 4",
    "A, 3",
    "A, 1, 3, 0.5",
    "A, ENCASTRE",
    "E, S1",
    "E, P2, 1.",
    "S, P, 1",
    ", GRAV, 9810, 0, 0, -1",
    "0.1, 1.0, 1e-5, 0.1",
    "1, 2, 3, 4, 5, 6",
    "0.5, 0.3",
    "U, RF",
    "S, E",
    "0, 0, 1, 1",
    "A",
    "E",
    "-1",
    "1e400",
    "nan",
    "18446744073709551617",
    "1, 9223372036854775807",
    "-9223372036854775808, 9223372036854775807, 1",
    ",",
    "",
    "*",
    "*,",
    "=,=",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn reader_never_panics_on_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = read_inp_str(&text, "fuzz.inp");
    }

    #[test]
    fn reader_never_panics_on_keyword_soup(idx in proptest::collection::vec(0..WORDS.len(), 0..60)) {
        let text: Vec<&str> = idx.iter().map(|&i| WORDS[i]).collect();
        let _ = read_inp_str(&text.join("\n"), "soup.inp");
    }
}

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
        -1e3..1e3f64,
        Just(0.0),
        Just(-0.0)
    ]
}

prop_compose! {
    fn model()(
        coords in proptest::collection::vec([finite(), finite(), finite()], 8..20),
        label0 in -1000i64..1000,
        gap in 1i64..5,
        mu in proptest::collection::vec((1e-6..1.0f64, prop_oneof![-10.0..-0.5f64, 0.5..25.0f64]), 1..4),
        nu in -0.9..0.49f64,
        value in finite(),
        nlgeom in any::<bool>(),
        heading in "[A-Za-z0-9 ,.]{0,30}",
    ) -> Model {
        let n = coords.len();
        let mut m = Model {
            heading: heading.trim().to_string(),
            nodes: coords,
            node_labels: (0..n as i64).map(|i| label0 + gap * i).collect(),
            ..Model::default()
        };
        m.elements = (0..n - 7)
            .map(|i| Element { label: 10 + i as i64, kind: ElementKind::Hex8, nodes: (i..i + 8).collect() })
            .collect();
        m.elem_sets.insert("ALL".into(), (0..m.elements.len()).collect());
        m.node_sets.insert("FIX".into(), vec![0, 2, n - 1]);
        let terms: Vec<OgdenTerm> = mu.iter().map(|&(mu, alpha)| OgdenTerm { mu, alpha }).collect();
        let k = terms.len();
        m.materials.insert("FOAM".into(), Material {
            name: "FOAM".into(),
            law: Some(MaterialLaw::Hyperfoam { terms, nu: vec![nu; k] }),
            density: Some(5e-11),
        });
        m.sections.push(SolidSection { elset: "ALL".into(), material: "FOAM".into() });
        m.steps.push(Step {
            name: "Step-1".into(),
            nlgeom,
            boundaries: vec![Boundary { nodes: vec![n - 1, 0, 2], first: 1, last: 3, value, amplitude: None, op: Op::New }],
            ..Step::default()
        });
        m
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_models_read_back_equal(m in model()) {
        let text = write_inp(&m).unwrap();
        let back = read_inp_str(&text, "w.inp").map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert_eq!(back, m);
    }
}
