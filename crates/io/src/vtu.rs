//! VTK XML `UnstructuredGrid` (`.vtu`) frames and `.pvd` collections for ParaView.
//!
//! A frame is points + cells + named point/cell fields. The API is generic so that every
//! module can export what it computes on its own cells: the solver's displacement and
//! stress on the volume mesh ([`volume_cells`]), contact pressure on surface facets
//! ([`face_cells`]), pressure-mat values on quads, and so on.
//!
//! Format: VTK file formats, "XML File Formats", UnstructuredGrid and Collection
//! (Kitware, VTK User's Guide 11th ed., 2010, ch. 19). Data arrays are written inline
//! as ASCII `Float64` (shortest round-trip decimal), connectivity/offsets as `Int64`,
//! cell types as `UInt8`. Node order of VTK_HEXAHEDRON (12), VTK_TETRA (10) and
//! VTK_QUADRATIC_TETRA (24) equals Abaqus C3D8, C3D4 and C3D10 order, so connectivity
//! is written as stored. Symmetric tensors go out with 6 components in ParaView's order
//! XX, YY, ZZ, XY, YZ, XZ ([`Field::tensors`]).

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use seatlab_model::{ElementKind, FaceRef, Model};

/// VTK cell type codes used here.
pub const VTK_TRIANGLE: u8 = 5;
pub const VTK_QUAD: u8 = 9;
pub const VTK_TETRA: u8 = 10;
pub const VTK_HEXAHEDRON: u8 = 12;
pub const VTK_QUADRATIC_TRIANGLE: u8 = 22;
pub const VTK_QUADRATIC_TETRA: u8 = 24;

/// One cell: VTK type code and point indices.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    pub vtk_type: u8,
    pub points: Vec<usize>,
}

/// A named field: `values.len() == count × components`, entity-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub name: String,
    pub components: usize,
    pub values: Vec<f64>,
}

impl Field {
    /// A field of 3-vectors (e.g. displacement `U`, reaction force `RF`).
    pub fn vectors(name: &str, v: &[[f64; 3]]) -> Self {
        Field {
            name: name.into(),
            components: 3,
            values: v.iter().flatten().copied().collect(),
        }
    }

    /// A scalar field.
    pub fn scalars(name: &str, v: &[f64]) -> Self {
        Field {
            name: name.into(),
            components: 1,
            values: v.to_vec(),
        }
    }

    /// Symmetric tensors in the order 11, 22, 33, 12, 23, 13 (that of `seatlab-fem` and
    /// of ParaView's XX, YY, ZZ, XY, YZ, XZ), tensor (not engineering) shear components.
    pub fn tensors(name: &str, v: &[[f64; 6]]) -> Self {
        Field {
            name: name.into(),
            components: 6,
            values: v.iter().flatten().copied().collect(),
        }
    }
}

/// A frame to write: points, cells and fields.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Frame {
    pub points: Vec<[f64; 3]>,
    pub cells: Vec<Cell>,
    pub point_data: Vec<Field>,
    pub cell_data: Vec<Field>,
}

/// Why a frame or collection could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(
        "field '{name}': {got} values, expected {expected} ({count} entities × {components} components)"
    )]
    FieldLength {
        name: String,
        got: usize,
        expected: usize,
        count: usize,
        components: usize,
    },
    #[error("cell {cell} refers to point {point}, but there are {count} points")]
    PointIndex {
        cell: usize,
        point: usize,
        count: usize,
    },
}

/// The VTK cell type of an element kind.
pub fn vtk_type(kind: ElementKind) -> u8 {
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => VTK_HEXAHEDRON,
        ElementKind::Tet4 => VTK_TETRA,
        ElementKind::Tet10 | ElementKind::Tet10M => VTK_QUADRATIC_TETRA,
    }
}

/// The model's elements as cells (points = model nodes).
pub fn volume_cells(model: &Model) -> Vec<Cell> {
    model
        .elements
        .iter()
        .map(|e| Cell {
            vtk_type: vtk_type(e.kind),
            points: e.nodes.clone(),
        })
        .collect()
}

/// Local node numbers (0-based) of an Abaqus face in the order the Abaqus Analysis User's
/// Guide lists them ("Three-dimensional solid element library": C3D8 face 1 = 1-2-3-4,
/// face 2 = 5-8-7-6, …; C3D4 face 1 = 1-2-3, face 2 = 1-4-2, …), corners first.
pub fn face_local_nodes(kind: ElementKind, face: u8) -> Option<&'static [usize]> {
    const HEX: [&[usize]; 6] = [
        &[0, 1, 2, 3],
        &[4, 7, 6, 5],
        &[0, 4, 5, 1],
        &[1, 5, 6, 2],
        &[2, 6, 7, 3],
        &[3, 7, 4, 0],
    ];
    const TET: [&[usize]; 4] = [&[0, 1, 2], &[0, 3, 1], &[1, 3, 2], &[2, 3, 0]];
    const TET10: [&[usize]; 4] = [
        &[0, 1, 2, 4, 5, 6],
        &[0, 3, 1, 7, 8, 4],
        &[1, 3, 2, 8, 9, 5],
        &[2, 3, 0, 9, 7, 6],
    ];
    let i = usize::from(face).checked_sub(1)?;
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => HEX.get(i).copied(),
        ElementKind::Tet4 => TET.get(i).copied(),
        ElementKind::Tet10 | ElementKind::Tet10M => TET10.get(i).copied(),
    }
}

/// Element faces as surface cells (quads, triangles, 6-node triangles; points = model
/// nodes), e.g. to export contact pressure per facet. Faces that do not exist are skipped.
pub fn face_cells(model: &Model, faces: &[FaceRef]) -> Vec<Cell> {
    faces
        .iter()
        .filter_map(|f| {
            let e = model.elements.get(f.elem)?;
            let local = face_local_nodes(e.kind, f.face)?;
            let vtk_type = match local.len() {
                4 => VTK_QUAD,
                3 => VTK_TRIANGLE,
                _ => VTK_QUADRATIC_TRIANGLE,
            };
            Some(Cell {
                vtk_type,
                points: local.iter().map(|&l| e.nodes[l]).collect(),
            })
        })
        .collect()
}

fn check(fields: &[Field], count: usize) -> Result<(), OutputError> {
    for f in fields {
        let expected = count * f.components;
        if f.values.len() != expected || f.components == 0 {
            return Err(OutputError::FieldLength {
                name: f.name.clone(),
                got: f.values.len(),
                expected,
                count,
                components: f.components,
            });
        }
    }
    Ok(())
}

fn array(
    out: &mut String,
    ty: &str,
    name: Option<&str>,
    comps: usize,
    vals: impl Iterator<Item = String>,
) {
    let _ = write!(out, "        <DataArray type=\"{ty}\"");
    if let Some(n) = name {
        let _ = write!(out, " Name=\"{}\"", xml_escape(n));
    }
    let _ = writeln!(out, " NumberOfComponents=\"{comps}\" format=\"ascii\">");
    out.push_str("         ");
    for v in vals {
        out.push(' ');
        out.push_str(&v);
    }
    out.push_str("\n        </DataArray>\n");
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The frame as VTU text.
pub fn vtu_string(frame: &Frame) -> Result<String, OutputError> {
    let np = frame.points.len();
    check(&frame.point_data, np)?;
    check(&frame.cell_data, frame.cells.len())?;
    for (c, cell) in frame.cells.iter().enumerate() {
        if let Some(&p) = cell.points.iter().find(|&&p| p >= np) {
            return Err(OutputError::PointIndex {
                cell: c,
                point: p,
                count: np,
            });
        }
    }
    let mut o = String::new();
    o.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
    let _ = writeln!(
        o,
        "    <Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{}\">",
        frame.cells.len()
    );
    o.push_str("      <Points>\n");
    array(
        &mut o,
        "Float64",
        None,
        3,
        frame.points.iter().flatten().map(|v| format!("{v:?}")),
    );
    o.push_str("      </Points>\n      <Cells>\n");
    array(
        &mut o,
        "Int64",
        Some("connectivity"),
        1,
        frame
            .cells
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.to_string())),
    );
    let offsets = frame.cells.iter().scan(0usize, |s, c| {
        *s += c.points.len();
        Some(s.to_string())
    });
    array(&mut o, "Int64", Some("offsets"), 1, offsets);
    array(
        &mut o,
        "UInt8",
        Some("types"),
        1,
        frame.cells.iter().map(|c| c.vtk_type.to_string()),
    );
    o.push_str("      </Cells>\n");
    for (tag, fields) in [
        ("PointData", &frame.point_data),
        ("CellData", &frame.cell_data),
    ] {
        let _ = writeln!(o, "      <{tag}>");
        for f in fields {
            array(
                &mut o,
                "Float64",
                Some(&f.name),
                f.components,
                f.values.iter().map(|v| format!("{v:?}")),
            );
        }
        let _ = writeln!(o, "      </{tag}>");
    }
    o.push_str("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    Ok(o)
}

/// Writes a frame to `path` (written to a temporary file first, then renamed, so that a
/// crash never leaves a half-written frame).
pub fn write_vtu(path: &Path, frame: &Frame) -> Result<(), OutputError> {
    let text = vtu_string(frame)?;
    write_atomic(path, text.as_bytes())
}

fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let io = |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    };
    let tmp = path.with_extension("tmp");
    let mut f = std::fs::File::create(&tmp).map_err(io)?;
    f.write_all(bytes).map_err(io)?;
    f.sync_data().map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

/// A `.pvd` collection, rewritten after every [`Pvd::add`] so that it always lists exactly
/// the frames already on disk.
#[derive(Debug)]
pub struct Pvd {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

impl Pvd {
    /// A collection at `path` (e.g. `DIR/results.pvd`), empty until the first frame.
    pub fn new(path: &Path) -> Self {
        Pvd {
            path: path.to_path_buf(),
            entries: Vec::new(),
        }
    }

    /// Records frame `file` (relative to the .pvd's directory) at `time` and rewrites the file.
    pub fn add(&mut self, time: f64, file: &str) -> Result<(), OutputError> {
        self.entries.push((time, file.to_string()));
        let mut o = String::from(
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n",
        );
        for (t, f) in &self.entries {
            let _ = writeln!(
                o,
                "    <DataSet timestep=\"{t:?}\" group=\"\" part=\"0\" file=\"{}\"/>",
                xml_escape(f)
            );
        }
        o.push_str("  </Collection>\n</VTKFile>\n");
        write_atomic(&self.path, o.as_bytes())
    }
}
