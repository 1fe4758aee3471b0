//! Gmsh `.msh` version 4.1 reader (ASCII and binary) → [`Model`] mesh and sets.
//!
//! Format: Gmsh Reference Manual, §10.1 "MSH file format" (version 4.1): sections
//! `$MeshFormat` (`4.1 file-type data-size`; binary files follow it with the integer 1 for
//! the byte order), `$PhysicalNames`, `$Entities`, `$Nodes`, `$Elements`; other sections
//! are skipped. In binary files integers are 4 bytes (`int`) and counts/tags `size_t`
//! (`data-size` bytes); `$PhysicalNames` stays ASCII.
//!
//! What becomes of the mesh:
//! - 3-D elements (type 4 = 4-node tet, 5 = 8-node hex, 11 = 10-node tet) become
//!   [`Element`]s with their Gmsh tags as labels (node order as Abaqus: Gmsh and Abaqus
//!   agree except the last two mid-edge nodes of the 10-node tet, which are swapped);
//!   lower-dimensional elements only define sets.
//! - A physical group of dimension 3 becomes an element set of its elements, and every
//!   physical group a node set of its elements' nodes, named by `$PhysicalNames`
//!   (upper case) or `PHYSICAL<dim>_<tag>` when unnamed.
//! - A physical group of dimension 2 also becomes an element-face [`Surface`] when each of
//!   its facets is a face of a 3-D element (for pressure loads and contact).

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use seatlab_model::{Element, ElementKind, FaceRef, Model, Surface};

use crate::vtu::face_local_nodes;

/// A malformed or unsupported `.msh` file: file, position (line in ASCII, byte offset in
/// binary data) and what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}: {at}: {message}", file.display())]
pub struct MshError {
    pub file: PathBuf,
    pub at: String,
    pub message: String,
}

/// Reads a `.msh` file.
pub fn read_msh(path: &Path) -> Result<Model, MshError> {
    let bytes = std::fs::read(path).map_err(|e| MshError {
        file: path.to_path_buf(),
        at: "file".into(),
        message: e.to_string(),
    })?;
    parse_msh(&bytes, path)
}

/// Byte cursor over the file: lines and whitespace tokens for ASCII, fixed-size values for binary.
struct Cursor<'a> {
    b: &'a [u8],
    pos: usize,
    file: &'a Path,
    binary: bool,
    size_t: usize,
    swap: bool,
}

impl<'a> Cursor<'a> {
    fn err(&self, message: impl Into<String>) -> MshError {
        let at = if self.binary {
            format!("byte {}", self.pos)
        } else {
            // Just after a line was read, `pos` is past its newline: count up to the byte before.
            let end = self.pos.saturating_sub(1).min(self.b.len());
            let line = self.b[..end].iter().filter(|&&c| c == b'\n').count() + 1;
            format!("line {line}")
        };
        MshError {
            file: self.file.to_path_buf(),
            at,
            message: message.into(),
        }
    }

    /// The next line (without the newline), `None` at the end.
    fn line(&mut self) -> Option<&'a str> {
        if self.pos >= self.b.len() {
            return None;
        }
        let rest = &self.b[self.pos..];
        let n = rest.iter().position(|&c| c == b'\n').unwrap_or(rest.len());
        self.pos += (n + 1).min(rest.len());
        Some(std::str::from_utf8(&rest[..n]).unwrap_or("\u{fffd}").trim())
    }

    fn token(&mut self) -> Result<&'a str, MshError> {
        while self.pos < self.b.len() && self.b[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        let start = self.pos;
        while self.pos < self.b.len() && !self.b[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        if start == self.pos {
            return Err(self.err("unexpected end of file"));
        }
        std::str::from_utf8(&self.b[start..self.pos]).map_err(|_| self.err("not ASCII text"))
    }

    fn bytes(&mut self, n: usize) -> Result<Vec<u8>, MshError> {
        if self.b.len() - self.pos.min(self.b.len()) < n {
            return Err(self.err("unexpected end of binary data"));
        }
        let mut v = self.b[self.pos..self.pos + n].to_vec();
        if self.swap {
            v.reverse();
        }
        self.pos += n;
        Ok(v)
    }

    /// An integer: `int` (4 bytes) or, with `wide`, `size_t` in binary files.
    fn int(&mut self, wide: bool, what: &str) -> Result<i64, MshError> {
        if !self.binary {
            let t = self.token()?;
            return t
                .parse()
                .map_err(|_| self.err(format!("expected {what} (an integer), found '{t}'")));
        }
        let n = if wide { self.size_t } else { 4 };
        let v = self.bytes(n)?;
        Ok(match n {
            4 => i64::from(i32::from_le_bytes(v[..4].try_into().expect("4 bytes"))),
            _ => i64::from_le_bytes(v[..8].try_into().expect("8 bytes")),
        })
    }

    fn count(&mut self, what: &str) -> Result<usize, MshError> {
        let v = self.int(true, what)?;
        let max = self.b.len();
        usize::try_from(v)
            .ok()
            .filter(|&c| c <= max)
            .ok_or_else(|| self.err(format!("{what} = {v} is not a plausible count")))
    }

    fn real(&mut self, what: &str) -> Result<f64, MshError> {
        if !self.binary {
            let t = self.token()?;
            return t
                .parse()
                .map_err(|_| self.err(format!("expected {what} (a number), found '{t}'")));
        }
        let v = self.bytes(8)?;
        Ok(f64::from_le_bytes(v[..8].try_into().expect("8 bytes")))
    }

    /// Moves to just after the line `$End<name>`; with `skip` (sections not read) or in
    /// binary data anything before it is passed over, otherwise only blank lines may be.
    fn end(&mut self, name: &str, skip: bool) -> Result<(), MshError> {
        let marker = format!("$End{name}");
        while let Some(l) = self.line() {
            if l == marker {
                return Ok(());
            }
            if !l.is_empty() && !self.binary && !skip {
                return Err(self.err(format!("expected {marker}, found '{l}'")));
            }
        }
        Err(self.err(format!("missing {marker}")))
    }
}

/// Gmsh element type → (nodes per element, 3-D kind if any).
fn gmsh_type(t: i64) -> Option<(usize, Option<ElementKind>)> {
    Some(match t {
        1 => (2, None),
        2 => (3, None),
        3 => (4, None),
        4 => (4, Some(ElementKind::Tet4)),
        5 => (8, Some(ElementKind::Hex8)),
        8 => (3, None),
        9 => (6, None),
        11 => (10, Some(ElementKind::Tet10)),
        15 => (1, None),
        16 => (8, None),
        _ => return None,
    })
}

#[derive(Default)]
struct Raw {
    names: HashMap<(i64, i64), String>,
    /// (dim, entity tag) → physical tags.
    entity_phys: HashMap<(i64, i64), Vec<i64>>,
    /// (dim, entity tag, gmsh type, tag, node tags).
    elems: Vec<(i64, i64, i64, i64, Vec<i64>)>,
}

/// Parses the bytes of a `.msh` 4.1 file (`name` for error messages).
pub fn parse_msh(bytes: &[u8], name: &Path) -> Result<Model, MshError> {
    let mut c = Cursor {
        b: bytes,
        pos: 0,
        file: name,
        binary: false,
        size_t: 8,
        swap: false,
    };
    let mut raw = Raw::default();
    let mut model = Model::default();
    let mut node_index: HashMap<i64, usize> = HashMap::new();
    let mut seen_format = false;
    while let Some(l) = c.line() {
        if l.is_empty() {
            continue;
        }
        let Some(section) = l.strip_prefix('$') else {
            return Err(c.err(format!(
                "expected a section header such as $Nodes, found '{l}'"
            )));
        };
        let section = section.to_string();
        if !seen_format && section != "MeshFormat" {
            return Err(c.err("expected $MeshFormat first"));
        }
        match section.as_str() {
            "MeshFormat" => {
                let head = c.line().unwrap_or("");
                let f: Vec<&str> = head.split_whitespace().collect();
                if f.len() != 3 || f[0] != "4.1" {
                    return Err(c.err(format!("expected '4.1 file-type data-size' (only version 4.1 is supported), found '{head}'")));
                }
                c.binary = f[1] == "1";
                c.size_t = match f[2] {
                    "8" => 8,
                    "4" => 4,
                    s => return Err(c.err(format!("data-size {s}: expected 4 or 8"))),
                };
                if c.binary {
                    let one = c.bytes(4)?;
                    match (
                        one.as_slice(),
                        u32::from_le_bytes(one[..4].try_into().expect("4")),
                    ) {
                        (_, 1) => {}
                        (_, 0x0100_0000) => c.swap = true,
                        _ => return Err(c.err("binary byte-order check: expected the integer 1")),
                    }
                }
                seen_format = true;
                c.end("MeshFormat", false)?;
            }
            "PhysicalNames" => {
                let binary = std::mem::replace(&mut c.binary, false);
                let head = c.line().unwrap_or("");
                let n: usize = head
                    .parse()
                    .map_err(|_| c.err(format!("expected numPhysicalNames, found '{head}'")))?;
                for _ in 0..n {
                    let line = c.line().unwrap_or("");
                    let (head, q) = line.split_once('"').ok_or_else(|| {
                        c.err(format!("expected 'dim tag \"name\"', found '{line}'"))
                    })?;
                    let ids: Vec<i64> = head
                        .split_whitespace()
                        .filter_map(|s| s.parse().ok())
                        .collect();
                    if ids.len() != 2 {
                        return Err(c.err(format!("expected 'dim tag \"name\"', found '{line}'")));
                    }
                    raw.names.insert(
                        (ids[0], ids[1]),
                        q.trim_end_matches('"').to_ascii_uppercase(),
                    );
                }
                c.binary = binary;
                c.end("PhysicalNames", false)?;
            }
            "Entities" => {
                let counts = [
                    c.count("numPoints")?,
                    c.count("numCurves")?,
                    c.count("numSurfaces")?,
                    c.count("numVolumes")?,
                ];
                for (dim, &n) in counts.iter().enumerate() {
                    for _ in 0..n {
                        let tag = c.int(false, "entity tag")?;
                        let coords = if dim == 0 { 3 } else { 6 };
                        for _ in 0..coords {
                            c.real("a bounding-box coordinate")?;
                        }
                        let np = c.count("numPhysicalTags")?;
                        let phys = (0..np)
                            .map(|_| c.int(false, "physical tag"))
                            .collect::<Result<Vec<_>, _>>()?;
                        if dim > 0 {
                            let nb = c.count("numBounding")?;
                            for _ in 0..nb {
                                c.int(false, "bounding entity tag")?;
                            }
                        }
                        raw.entity_phys.insert((dim as i64, tag), phys);
                    }
                }
                c.end("Entities", false)?;
            }
            "Nodes" => {
                let blocks = c.count("numEntityBlocks")?;
                for _ in 0..3 {
                    c.count("numNodes/minNodeTag/maxNodeTag")?;
                }
                for _ in 0..blocks {
                    c.int(false, "entityDim")?;
                    c.int(false, "entityTag")?;
                    let parametric = c.int(false, "parametric")?;
                    let n = c.count("numNodesInBlock")?;
                    let tags = (0..n)
                        .map(|_| c.int(true, "node tag"))
                        .collect::<Result<Vec<_>, _>>()?;
                    if parametric != 0 {
                        return Err(c.err("parametric nodes are not supported"));
                    }
                    for t in tags {
                        let x = [c.real("x")?, c.real("y")?, c.real("z")?];
                        if node_index.insert(t, model.nodes.len()).is_some() {
                            return Err(c.err(format!("node {t} is defined twice")));
                        }
                        model.nodes.push(x);
                        model.node_labels.push(t);
                    }
                }
                c.end("Nodes", false)?;
            }
            "Elements" => {
                let blocks = c.count("numEntityBlocks")?;
                for _ in 0..3 {
                    c.count("numElements/minElementTag/maxElementTag")?;
                }
                for _ in 0..blocks {
                    let dim = c.int(false, "entityDim")?;
                    let entity = c.int(false, "entityTag")?;
                    let ty = c.int(false, "elementType")?;
                    let (nn, _) = gmsh_type(ty).ok_or_else(|| c.err(format!("element type {ty} is not supported (supported: 1, 2, 3, 4, 5, 8, 9, 11, 15, 16)")))?;
                    let n = c.count("numElementsInBlock")?;
                    for _ in 0..n {
                        let tag = c.int(true, "element tag")?;
                        let nodes = (0..nn)
                            .map(|_| c.int(true, "node tag"))
                            .collect::<Result<Vec<_>, _>>()?;
                        raw.elems.push((dim, entity, ty, tag, nodes));
                    }
                }
                c.end("Elements", false)?;
            }
            other => {
                let other = other.to_string();
                c.end(&other, true)?;
            }
        }
    }
    if !seen_format {
        return Err(c.err("not a Gmsh file: no $MeshFormat"));
    }
    build(model, raw, &node_index, &c)
}

fn build(
    mut model: Model,
    raw: Raw,
    node_index: &HashMap<i64, usize>,
    c: &Cursor,
) -> Result<Model, MshError> {
    let group_name = |dim: i64, tag: i64| {
        raw.names
            .get(&(dim, tag))
            .cloned()
            .unwrap_or_else(|| format!("PHYSICAL{dim}_{tag}"))
    };
    let mut elem_index = HashMap::new();
    let mut groups: BTreeMap<(i64, i64), Vec<usize>> = BTreeMap::new(); // → indices into raw.elems
    for (k, (dim, entity, ty, tag, nodes)) in raw.elems.iter().enumerate() {
        let idx: Vec<usize> = nodes
            .iter()
            .map(|t| {
                node_index
                    .get(t)
                    .copied()
                    .ok_or_else(|| c.err(format!("element {tag} refers to undefined node {t}")))
            })
            .collect::<Result<_, _>>()?;
        if let Some((_, Some(kind))) = gmsh_type(*ty) {
            let mut idx = idx;
            if kind == ElementKind::Tet10 {
                idx.swap(8, 9);
            }
            if elem_index.insert(*tag, model.elements.len()).is_some() {
                return Err(c.err(format!("element {tag} is defined twice")));
            }
            model.elements.push(Element {
                label: *tag,
                kind,
                nodes: idx,
            });
        }
        for &p in raw
            .entity_phys
            .get(&(*dim, *entity))
            .map_or(&[][..], |v| v.as_slice())
        {
            groups.entry((*dim, p)).or_default().push(k);
        }
    }
    let mut faces: HashMap<Vec<usize>, FaceRef> = HashMap::new();
    for (e, el) in model.elements.iter().enumerate() {
        for face in 1..=if el.kind == ElementKind::Hex8 { 6 } else { 4 } {
            let local = face_local_nodes(el.kind, face).expect("face exists");
            let corners = if local.len() == 6 { 3 } else { local.len() };
            let mut key: Vec<usize> = local[..corners].iter().map(|&l| el.nodes[l]).collect();
            key.sort_unstable();
            faces.insert(key, FaceRef { elem: e, face });
        }
    }
    for ((dim, tag), members) in groups {
        let name = group_name(dim, tag);
        let mut nodes: Vec<usize> = members
            .iter()
            .flat_map(|&k| raw.elems[k].4.iter().map(|t| node_index[t]))
            .collect();
        nodes.sort_unstable();
        nodes.dedup();
        model.node_sets.insert(name.clone(), nodes);
        if dim == 3 {
            let mut es: Vec<usize> = members
                .iter()
                .filter_map(|&k| elem_index.get(&raw.elems[k].3).copied())
                .collect();
            es.sort_unstable();
            es.dedup();
            model.elem_sets.insert(name, es);
        } else if dim == 2 {
            let found: Option<Vec<FaceRef>> = members
                .iter()
                .map(|&k| {
                    let (_, _, ty, _, n) = &raw.elems[k];
                    let corners = if matches!(ty, 3 | 16) { 4 } else { 3 };
                    let mut key: Vec<usize> = n[..corners].iter().map(|t| node_index[t]).collect();
                    key.sort_unstable();
                    faces.get(&key).copied()
                })
                .collect();
            if let Some(f) = found.filter(|f| !f.is_empty()) {
                model.surfaces.insert(name, Surface::Element(f));
            }
        }
    }
    Ok(model)
}
