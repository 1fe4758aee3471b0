//! The virtual ISO 3386-1 compression test as a finite-element model.
//!
//! A block specimen (ISO 3386-1: 100 × 100 × 50 mm) meshed with 8-node hexahedra lies on a
//! rigid base and is compressed by a rigid plate to 70 % of its height, then returned (thesis
//! §"Material properties" and Appendix 1: two NLGEOM static steps, punch down 35 mm and back).
//! The response is the nominal stress F/A₀ against the nominal strain u/h₀ of the plate.
//!
//! Plates: [`Plates::Bonded`] prescribes the plate motion on the top nodes and fixes them
//! laterally (a fully bonded plate — friction coefficient ∞); the thesis' plate has friction
//! 0.8, which this model does not represent. For a foam with ν = 0 the difference vanishes (no
//! lateral expansion, so no friction is mobilised); for ν > 0 bonding stiffens the block a little.
//!
//! Units: mm, N, MPa (the card's μᵢ in MPa), tonne/mm³.

use seatlab_model::{
    Boundary, Element, ElementKind, FaceRef, Material, MaterialLaw, Model, Op, OutputKind,
    OutputRequest, SolidSection, StaticParams, Step, Surface,
};

use crate::testfile::Specimen;

/// How the plates hold the specimen.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub enum Plates {
    /// Plate motion applied to the top nodes, top and bottom fixed laterally (infinite friction).
    Bonded,
    /// A rigid R3D4 top plate driven by its reference node, Coulomb friction `mu` against the
    /// block's top face (hard contact, seatlab-contact); the base stays bonded.
    Frictional { mu: f64 },
}

impl Plates {
    /// A sentence for reports and plot legends.
    pub fn describe(self) -> String {
        match self {
            Plates::Bonded => {
                "plates bonded to the block (infinite friction; the ISO test has friction 0.8)"
                    .into()
            }
            Plates::Frictional { mu } => {
                format!(
                    "rigid top plate with contact and Coulomb friction {mu} (seatlab-contact), base bonded"
                )
            }
        }
    }

    /// A few words for plot titles.
    pub fn short(self) -> String {
        match self {
            Plates::Bonded => "bonded plates".into(),
            Plates::Frictional { mu } => format!("rigid plate, friction {mu}"),
        }
    }
}

/// Settings of the virtual test.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct VirtualTest {
    pub specimen: Specimen,
    /// Elements along width, depth and height.
    pub mesh: [usize; 3],
    /// Peak compression as a fraction of the height (ISO 3386-1: 0.70).
    pub compression: f64,
    pub plates: Plates,
    /// Fixed increment of each step as a fraction of the step (e.g. 0.05 → 20 increments).
    pub increment: f64,
}

impl Default for VirtualTest {
    fn default() -> Self {
        VirtualTest {
            specimen: Specimen::ISO_3386,
            mesh: [4, 4, 4],
            compression: 0.70,
            plates: Plates::Bonded,
            increment: 0.05,
        }
    }
}

/// Node set of the plate-side nodes (reaction force RF3 summed over it gives the plate force).
pub const TOP: &str = "TOP";
/// Node set of the base nodes.
pub const BOTTOM: &str = "BOTTOM";
/// Element set and material name of the foam.
pub const FOAM: &str = "FOAM";

impl VirtualTest {
    /// Builds the two-step model (compress, return) for a `*HYPERFOAM` law in MPa.
    pub fn model(&self, law: MaterialLaw, density: Option<f64>) -> Model {
        let [nx, ny, nz] = self.mesh;
        let Specimen {
            width,
            depth,
            height,
        } = self.specimen;
        let id = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
        let mut m = Model {
            heading: "virtual ISO 3386-1 compression test (seatlab foam test)".into(),
            ..Model::default()
        };
        for k in 0..=nz {
            for j in 0..=ny {
                for i in 0..=nx {
                    m.nodes.push([
                        width * i as f64 / nx as f64,
                        depth * j as f64 / ny as f64,
                        height * k as f64 / nz as f64,
                    ]);
                }
            }
        }
        m.node_labels = (1..=m.nodes.len() as i64).collect();
        let (mut top_faces, mut bottom_faces) = (Vec::new(), Vec::new());
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    let e = m.elements.len();
                    let nodes = vec![
                        id(i, j, k),
                        id(i + 1, j, k),
                        id(i + 1, j + 1, k),
                        id(i, j + 1, k),
                        id(i, j, k + 1),
                        id(i + 1, j, k + 1),
                        id(i + 1, j + 1, k + 1),
                        id(i, j + 1, k + 1),
                    ];
                    m.elements.push(Element {
                        label: e as i64 + 1,
                        kind: ElementKind::Hex8,
                        nodes,
                    });
                    if k == 0 {
                        bottom_faces.push(FaceRef { elem: e, face: 1 });
                    }
                    if k + 1 == nz {
                        top_faces.push(FaceRef { elem: e, face: 2 });
                    }
                }
            }
        }
        let layer = |k: usize| {
            (0..=ny)
                .flat_map(|j| (0..=nx).map(move |i| (i, j)))
                .map(|(i, j)| id(i, j, k))
                .collect::<Vec<_>>()
        };
        m.node_sets.insert(TOP.into(), layer(nz));
        m.node_sets.insert(BOTTOM.into(), layer(0));
        m.elem_sets
            .insert(FOAM.into(), (0..m.elements.len()).collect());
        m.surfaces
            .insert("TOPFACE".into(), Surface::Element(top_faces));
        m.surfaces
            .insert("BOTTOMFACE".into(), Surface::Element(bottom_faces));
        m.materials.insert(
            FOAM.into(),
            Material {
                name: FOAM.into(),
                law: Some(law),
                density,
            },
        );
        m.sections.push(SolidSection {
            elset: FOAM.into(),
            material: FOAM.into(),
        });
        let bc = |set: &str, first: u8, last: u8, value: f64, m: &Model| Boundary {
            nodes: m.node_sets[set].clone(),
            first,
            last,
            value,
            amplitude: None,
            op: Op::Mod,
        };
        let outputs = vec![OutputRequest {
            kind: OutputKind::Node,
            set: Some(TOP.into()),
            variables: vec!["U".into(), "RF".into()],
            frequency: 1,
        }];
        let sp = StaticParams {
            initial: self.increment,
            total: 1.0,
            min: self.increment * 1e-3,
            max: self.increment,
            direct: false,
        };
        let n_inc = (1.0 / self.increment).ceil() as usize * 20;
        let down = Step {
            name: format!(
                "Compress the block by {:.0} % ({} mm)",
                100.0 * self.compression,
                self.compression * height
            ),
            nlgeom: true,
            max_increments: n_inc,
            static_params: sp,
            boundaries: vec![
                bc(BOTTOM, 1, 3, 0.0, &m),
                bc(TOP, 1, 2, 0.0, &m),
                bc(TOP, 3, 3, -self.compression * height, &m),
            ],
            outputs: outputs.clone(),
            ..Step::default()
        };
        let up = Step {
            name: "Return the plate to its original position".into(),
            boundaries: vec![bc(TOP, 3, 3, 0.0, &m)],
            ..down.clone()
        };
        m.steps = vec![down, up];
        if let Plates::Frictional { mu } = self.plates {
            crate::virtual_plate::add_rigid_plate(&mut m, mu, self.compression * height);
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_mesh_is_consistent_and_positive() {
        let vt = VirtualTest {
            mesh: [2, 3, 4],
            ..VirtualTest::default()
        };
        let law = MaterialLaw::Hyperfoam {
            terms: vec![seatlab_model::OgdenTerm {
                mu: 0.01,
                alpha: 8.0,
            }],
            nu: vec![0.0],
        };
        let m = vt.model(law, None);
        m.check_topology().unwrap();
        assert_eq!(m.nodes.len(), 3 * 4 * 5);
        assert_eq!(m.elements.len(), 24);
        assert_eq!(m.node_sets[TOP].len(), 12);
        assert!(m.node_sets[TOP].iter().all(|&n| m.nodes[n][2] == 50.0));
        assert_eq!(m.element_materials().unwrap().len(), 24);
        // every hexahedron has positive volume with this node order: (x2−x1)·[(x4−x1)×(x5−x1)] > 0
        for e in &m.elements {
            let p = |i: usize| m.nodes[e.nodes[i]];
            let d = |a: [f64; 3], b: [f64; 3]| [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let (a, b, c) = (d(p(0), p(1)), d(p(0), p(3)), d(p(0), p(4)));
            let vol = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]);
            assert!(vol > 0.0);
        }
    }
}
