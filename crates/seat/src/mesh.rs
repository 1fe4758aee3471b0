//! Meshing: the structured cushion and backrest grids turned into a [`Model`] of Hex8 (C3D8)
//! elements with named sets, surfaces, materials, sections and the self-weight step.
//!
//! Names in the model (upper case, as Abaqus):
//! - element sets `CUSHION_INSERT`, `CUSHION_LATERAL`, `BACKREST_INSERT`, `BACKREST_LATERAL` (foam
//!   regions), `CUSHION_COVER`, `BACKREST_COVER`, `CUSHION_SUSPENSION`, `BACKREST_SUSPENSION`,
//!   and `CUSHION`, `BACKREST`, `SEAT` (everything);
//! - node set `RAILS`: the frame side of both suspension layers, fixed (see below);
//! - element-face surfaces `SEAT_TOP_CUSHION`, `SEAT_TOP_BACKREST`: the occupant-side faces of the
//!   cover (face S2 of the last layer), the contact surfaces for the occupant.
//!
//! The frame is rigid and the recliner locked, so both suspension layers are held at the frame, which
//! is held at the rails: all frame-side nodes form `RAILS`. The cover shares its nodes with the foam
//! (the thesis merges cover and foam nodes, a tie by construction that also transmits shear).

use seatlab_model::{
    Boundary, DLoad, Element, ElementKind, FaceRef, Model, Op, OutputKind, OutputRequest,
    SolidSection, StaticParams, Step, Surface,
};

use crate::shape::Grid;

/// Mesh density: the number of elements per segment of the fixed topology.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Density {
    Coarse,
    #[default]
    Default,
    Fine,
}

impl std::str::FromStr for Density {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "coarse" => Ok(Density::Coarse),
            "default" => Ok(Density::Default),
            "fine" => Ok(Density::Fine),
            _ => Err(format!(
                "unknown density '{s}' (expected coarse, default or fine)"
            )),
        }
    }
}

/// Elements per segment. The cushion is `along` long (even: a node at mid-length), each cross-section
/// has `insert` (even: a node on the centre line), `flank` and `bolster_top` columns per side, the
/// backrest has `height_below` rows below the lumbar apex and `height_above` above, and both have
/// `foam_layers` foam layers plus one cover and one suspension layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counts {
    pub along: usize,
    pub insert: usize,
    pub flank: usize,
    pub bolster_top: usize,
    pub height_below: usize,
    pub height_above: usize,
    pub foam_layers: usize,
}

impl Density {
    /// The counts of this density. Default: ≈ 18–25 mm elements in the plane for the default seat.
    pub fn counts(self) -> Counts {
        let (m, foam_layers) = match self {
            Density::Coarse => (1, 3),
            Density::Default => (2, 5),
            Density::Fine => (4, 10),
        };
        Counts {
            along: 12 * m,
            insert: 8 * m,
            flank: m,
            bolster_top: m,
            height_below: 4 * m,
            height_above: 8 * m,
            foam_layers,
        }
    }
}

/// The region element sets, each element in exactly one; the index is the `REGION` cell value of the
/// VTU output.
pub const REGIONS: [&str; 8] = [
    "CUSHION_INSERT",
    "CUSHION_LATERAL",
    "CUSHION_COVER",
    "CUSHION_SUSPENSION",
    "BACKREST_INSERT",
    "BACKREST_LATERAL",
    "BACKREST_COVER",
    "BACKREST_SUSPENSION",
];

/// Region index ([`REGIONS`]) of every element of a seat model (−1 outside them).
pub fn element_regions(model: &Model) -> Vec<f64> {
    let mut r = vec![-1.0; model.elements.len()];
    for (k, name) in REGIONS.iter().enumerate() {
        for &e in model.elem_sets.get(*name).into_iter().flatten() {
            r[e] = k as f64;
        }
    }
    r
}

/// Gravity (mm/s²) of the self-weight step.
pub const GRAVITY: f64 = 9810.0;

/// Adds one block's nodes, elements, element sets, top surface and rail nodes to the model.
fn add_block(model: &mut Model, grid: &Grid, prefix: &str) {
    let base = model.nodes.len();
    for p in &grid.points {
        model.nodes.push(*p);
        model.node_labels.push(model.node_labels.len() as i64 + 1);
    }
    let n = |i, j, k| base + grid.at(i, j, k);
    let top = grid.nk - 2;
    let mut sets: [Vec<usize>; 4] = Default::default(); // insert, lateral, cover, suspension
    let mut faces = Vec::new();
    for k in 0..grid.nk - 1 {
        for j in 0..grid.nj - 1 {
            for i in 0..grid.ni - 1 {
                let e = model.elements.len();
                model.elements.push(Element {
                    label: e as i64 + 1,
                    kind: ElementKind::Hex8,
                    nodes: vec![
                        n(i, j, k),
                        n(i + 1, j, k),
                        n(i + 1, j + 1, k),
                        n(i, j + 1, k),
                        n(i, j, k + 1),
                        n(i + 1, j, k + 1),
                        n(i + 1, j + 1, k + 1),
                        n(i, j + 1, k + 1),
                    ],
                });
                let role = match k {
                    0 => 3,
                    k if k == top => 2,
                    _ if grid.insert_columns[j] => 0,
                    _ => 1,
                };
                sets[role].push(e);
                if k == top {
                    faces.push(FaceRef { elem: e, face: 2 });
                }
            }
        }
    }
    let mut all: Vec<usize> = sets.iter().flatten().copied().collect();
    all.sort_unstable();
    for (name, set) in ["INSERT", "LATERAL", "COVER", "SUSPENSION"]
        .iter()
        .zip(sets)
    {
        model.elem_sets.insert(format!("{prefix}_{name}"), set);
    }
    model.elem_sets.insert(prefix.to_string(), all);
    model
        .surfaces
        .insert(format!("SEAT_TOP_{prefix}"), Surface::Element(faces));
    let rails = model.node_sets.entry("RAILS".into()).or_default();
    for j in 0..grid.nj {
        for i in 0..grid.ni {
            rails.push(n(i, j, 0));
        }
    }
}

/// Builds the model's geometry and sets from the two grids (materials and step added by the caller).
pub fn assemble(cushion: &Grid, backrest: &Grid) -> Model {
    let mut model = Model {
        heading: "seatlab parametric car seat (mm, N, MPa, t/mm^3, s)".into(),
        ..Model::default()
    };
    add_block(&mut model, cushion, "CUSHION");
    add_block(&mut model, backrest, "BACKREST");
    model
        .elem_sets
        .insert("SEAT".into(), (0..model.elements.len()).collect());
    model
}

/// Assigns a material to each region (`(elset, material)` pairs); the materials must be in the model.
pub fn assign_sections(model: &mut Model, pairs: &[(&str, &str)]) {
    for (elset, material) in pairs {
        model.sections.push(SolidSection {
            elset: elset.to_string(),
            material: material.to_ascii_uppercase(),
        });
    }
}

/// The unoccupied seat under its own weight: `RAILS` fixed, gravity on the element sets that carry a
/// density, NLGEOM; outputs U everywhere and RF at the rails.
pub fn self_weight_step(model: &Model) -> Step {
    let mut elems: Vec<usize> = Vec::new();
    for sec in &model.sections {
        if model.materials[&sec.material].density.is_some() {
            elems.extend(&model.elem_sets[&sec.elset]);
        }
    }
    elems.sort_unstable();
    Step {
        name: "SELF_WEIGHT".into(),
        nlgeom: true,
        max_increments: 100,
        static_params: StaticParams {
            initial: 0.25,
            ..StaticParams::default()
        },
        boundaries: vec![Boundary {
            nodes: model.node_sets["RAILS"].clone(),
            first: 1,
            last: 3,
            value: 0.0,
            amplitude: None,
            op: Op::Mod,
        }],
        dloads: vec![DLoad::Gravity {
            elems,
            g: GRAVITY,
            dir: [0.0, 0.0, -1.0],
            amplitude: None,
            op: Op::Mod,
        }],
        outputs: vec![
            OutputRequest {
                kind: OutputKind::Node,
                set: Some("RAILS".into()),
                variables: vec!["RF".into()],
                frequency: 1,
            },
            OutputRequest {
                kind: OutputKind::Node,
                set: None,
                variables: vec!["U".into()],
                frequency: 1,
            },
        ],
        ..Step::default()
    }
}
