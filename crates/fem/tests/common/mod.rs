//! Model builders shared by the verification tests.
#![allow(dead_code)] // each test binary uses a subset of the helpers

use seatlab_fem::bench::hex_block;
use seatlab_model::{
    Boundary, Element, ElementKind, Material, MaterialLaw, Model, OgdenTerm, SolidSection,
    StaticParams, Step,
};

pub fn hyperfoam(mu: f64, alpha: f64, nu: f64) -> MaterialLaw {
    MaterialLaw::Hyperfoam {
        terms: vec![OgdenTerm { mu, alpha }],
        nu: vec![nu],
    }
}

/// Assigns one material to every element.
pub fn with_material(m: &mut Model, law: MaterialLaw, density: Option<f64>) {
    m.elem_sets
        .insert("ALL".into(), (0..m.elements.len()).collect());
    m.materials.insert(
        "MAT".into(),
        Material {
            name: "MAT".into(),
            law: Some(law),
            density,
        },
    );
    m.sections = vec![SolidSection {
        elset: "ALL".into(),
        material: "MAT".into(),
    }];
}

pub fn bc(nodes: Vec<usize>, first: u8, last: u8, value: f64) -> Boundary {
    Boundary {
        nodes,
        first,
        last,
        value,
        amplitude: None,
        op: Default::default(),
    }
}

/// The nodes with coordinate `d` equal to `v` (to 1e-9).
pub fn on_plane(m: &Model, d: usize, v: f64) -> Vec<usize> {
    (0..m.nodes.len())
        .filter(|&n| (m.nodes[n][d] - v).abs() < 1e-9)
        .collect()
}

/// Symmetry conditions u_x = 0 on x = 0, u_y = 0 on y = 0, u_z = 0 on z = 0.
pub fn symmetry(m: &Model) -> Vec<Boundary> {
    vec![
        bc(on_plane(m, 0, 0.0), 1, 1, 0.0),
        bc(on_plane(m, 1, 0.0), 2, 2, 0.0),
        bc(on_plane(m, 2, 0.0), 3, 3, 0.0),
    ]
}

pub fn step(nlgeom: bool, initial: f64, boundaries: Vec<Boundary>) -> Step {
    Step {
        name: "S".into(),
        nlgeom,
        max_increments: 200,
        static_params: StaticParams {
            initial,
            total: 1.0,
            min: 1e-6,
            max: 1.0,
            direct: false,
        },
        boundaries,
        ..Default::default()
    }
}

/// Splits every Hex8 of `m` into 6 tetrahedra (Kuhn split along the 1–7 diagonal) — Tet4,
/// or Tet10/Tet10M with straight-edged mid-side nodes.
pub fn tetrahedralise(m: &Model, kind: ElementKind) -> Model {
    const KUHN: [[usize; 4]; 6] = [
        [0, 1, 2, 6],
        [0, 2, 3, 6],
        [0, 3, 7, 6],
        [0, 7, 4, 6],
        [0, 4, 5, 6],
        [0, 5, 1, 6],
    ];
    let mut out = m.clone();
    out.elements.clear();
    let mut mids: std::collections::BTreeMap<(usize, usize), usize> = Default::default();
    for e in &m.elements {
        for t in KUHN {
            let mut nodes: Vec<usize> = t.iter().map(|&i| e.nodes[i]).collect();
            // orient positively
            let x = |i: usize| m.nodes[nodes[i]];
            let d = |i: usize| [x(i)[0] - x(0)[0], x(i)[1] - x(0)[1], x(i)[2] - x(0)[2]];
            let (a, b, c) = (d(1), d(2), d(3));
            let vol = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]);
            if vol < 0.0 {
                nodes.swap(1, 2);
            }
            if kind != ElementKind::Tet4 {
                for (i, j) in [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)] {
                    let key = (nodes[i].min(nodes[j]), nodes[i].max(nodes[j]));
                    let id = *mids.entry(key).or_insert_with(|| {
                        let (p, q) = (out.nodes[key.0], out.nodes[key.1]);
                        out.nodes.push([
                            (p[0] + q[0]) / 2.0,
                            (p[1] + q[1]) / 2.0,
                            (p[2] + q[2]) / 2.0,
                        ]);
                        out.node_labels.push(out.nodes.len() as i64);
                        out.nodes.len() - 1
                    });
                    nodes.push(id);
                }
            }
            out.elements.push(Element {
                label: out.elements.len() as i64 + 1,
                kind,
                nodes,
            });
        }
    }
    out.elem_sets
        .insert("ALL".into(), (0..out.elements.len()).collect());
    out
}

/// A block mesh of any kind (tets from the Kuhn split of the hex block).
pub fn block(n: [usize; 3], l: [f64; 3], kind: ElementKind) -> Model {
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => hex_block(n, l, kind),
        _ => tetrahedralise(&hex_block(n, l, ElementKind::Hex8), kind),
    }
}

/// Nodes on the boundary of the box [0, l].
pub fn boundary_nodes(m: &Model, l: [f64; 3]) -> Vec<usize> {
    (0..m.nodes.len())
        .filter(|&n| {
            (0..3).any(|d| m.nodes[n][d].abs() < 1e-9 || (m.nodes[n][d] - l[d]).abs() < 1e-9)
        })
        .collect()
}

pub const ALL_KINDS: [ElementKind; 5] = [
    ElementKind::Hex8,
    ElementKind::Hex8FBar,
    ElementKind::Tet4,
    ElementKind::Tet10,
    ElementKind::Tet10M,
];
