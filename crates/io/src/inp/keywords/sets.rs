//! `*NSET`, `*ELSET`, `*SURFACE`: named groups of nodes, elements and element faces.

use seatlab_model::{ElementKind, FaceRef, Surface};

use crate::inp::InpError;
use crate::inp::builder::{Builder, add_to_set};
use crate::inp::card::{Card, DataLine};

/// The labels `first, first + incr, …, <= last` of a `GENERATE` data line, lazily. At most
/// `limit` labels (the number of defined nodes or elements: more cannot all exist).
fn generate(
    card: &Card,
    line: &DataLine,
    limit: usize,
) -> Result<impl Iterator<Item = i64>, InpError> {
    line.at_most(card, 3)?;
    let first = line.int(card, 0, "first label")?;
    let last = line.int(card, 1, "last label")?;
    let incr = if line.field(2).is_empty() {
        1
    } else {
        line.int(card, 2, "increment")?
    };
    let count = (i128::from(last) - i128::from(first)) / i128::from(incr.max(1)) + 1;
    if incr <= 0 || last < first {
        return Err(card.err_at(
            line,
            format!("GENERATE {first}, {last}, {incr}: expected first <= last and increment > 0"),
        ));
    }
    if count > limit as i128 {
        return Err(card.err_at(
            line,
            format!(
                "GENERATE {first}, {last}, {incr}: {count} labels, but only {limit} are defined"
            ),
        ));
    }
    Ok((0..count as i64).map(move |k| first + k * incr))
}

/// Resolves one data field to node or element indices ([`Builder::nodes_of`], [`Builder::elems_of`]).
type Resolve = fn(&Builder, &Card, &DataLine, usize) -> Result<Vec<usize>, InpError>;

/// Nodes or elements of a data line: labels or set names, or a `GENERATE` range.
fn members(b: &Builder, card: &Card, gen_: bool, of: Resolve) -> Result<Vec<usize>, InpError> {
    let mut out = Vec::new();
    for line in &card.data {
        if gen_ {
            let limit = b.model.nodes.len().max(b.model.elements.len());
            for label in generate(card, line, limit)? {
                let l = DataLine {
                    fields: vec![label.to_string()],
                    raw: String::new(),
                    continued: false,
                    pos: line.pos.clone(),
                };
                out.extend(of(b, card, &l, 0)?);
            }
        } else {
            for i in 0..line.fields.len() {
                if !line.field(i).is_empty() {
                    out.extend(of(b, card, line, i)?);
                }
            }
        }
    }
    Ok(out)
}

/// `*NSET, NSET=name[, GENERATE][, ELSET=name]`: node labels or node-set names
/// (16 per line by convention), a `first, last, incr` range with `GENERATE`, or all nodes
/// of the elements of `ELSET=`.
pub fn nset(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["NSET", "GENERATE", "ELSET", "INTERNAL"])?;
    let name = card.required_name("NSET")?;
    let mut nodes = members(b, card, card.has("GENERATE"), Builder::nodes_of)?;
    if let Some(es) = card.name("ELSET")? {
        let elems = b
            .model
            .elem_sets
            .get(&es)
            .ok_or_else(|| card.err(format!("element set '{es}' is not defined")))?;
        for &e in elems {
            nodes.extend(&b.model.elements[e].nodes);
        }
    }
    add_to_set(b.model.node_sets.entry(name).or_default(), nodes);
    Ok(())
}

/// `*ELSET, ELSET=name[, GENERATE]`: element labels or element-set names, or a range.
pub fn elset(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["ELSET", "GENERATE", "INTERNAL"])?;
    let name = card.required_name("ELSET")?;
    let elems = members(b, card, card.has("GENERATE"), Builder::elems_of)?;
    add_to_set(b.model.elem_sets.entry(name).or_default(), elems);
    Ok(())
}

/// Number of faces of an element kind (Abaqus face numbering S1..S6 / S1..S4).
pub fn num_faces(kind: ElementKind) -> u8 {
    match kind {
        ElementKind::Hex8 | ElementKind::Hex8FBar => 6,
        ElementKind::Tet4 | ElementKind::Tet10 | ElementKind::Tet10M => 4,
    }
}

/// Faces named by data fields `i` (element or element set) and `i+1` (`Sn`, or the
/// pressure label `Pn` when `prefix` is `'P'`).
pub fn faces_of(
    b: &Builder,
    card: &Card,
    line: &DataLine,
    i: usize,
    prefix: char,
) -> Result<Vec<FaceRef>, InpError> {
    let id = line.field(i + 1).to_ascii_uppercase();
    let face: u8 = id
        .strip_prefix(prefix)
        .and_then(|n| n.parse().ok())
        .filter(|&n| (1..=6).contains(&n))
        .ok_or_else(|| {
            card.err_at(
                line,
                format!(
                    "field {}: expected a face {prefix}1..{prefix}6, found '{id}'",
                    i + 2
                ),
            )
        })?;
    let mut out = Vec::new();
    for e in b.elems_of(card, line, i)? {
        let el = &b.model.elements[e];
        if face > num_faces(el.kind) {
            return Err(card.err_at(
                line,
                format!(
                    "element {} ({}) has only faces 1..{}, not {id}",
                    el.label,
                    el.kind.abaqus_name(),
                    num_faces(el.kind)
                ),
            ));
        }
        out.push(FaceRef { elem: e, face });
    }
    Ok(out)
}

/// `*SURFACE, NAME=name[, TYPE=ELEMENT|NODE]`: `element-or-elset, Sn` lines, or
/// `node-or-nset` lines for `TYPE=NODE`.
pub fn surface(b: &mut Builder, card: &Card) -> Result<(), InpError> {
    card.allow_params(&["NAME", "TYPE"])?;
    let name = card.required_name("NAME")?;
    if b.model.surfaces.contains_key(&name) {
        return Err(card.err(format!("surface '{name}' is defined twice")));
    }
    let ty = card.name("TYPE")?.unwrap_or_else(|| "ELEMENT".into());
    let surf = match ty.as_str() {
        "ELEMENT" => {
            let mut faces = Vec::new();
            for line in &card.data {
                line.at_most(card, 2)?;
                faces.extend(faces_of(b, card, line, 0, 'S')?);
            }
            Surface::Element(faces)
        }
        "NODE" => {
            let mut nodes = Vec::new();
            for line in &card.data {
                line.at_most(card, 1)?;
                nodes.extend(b.nodes_of(card, line, 0)?);
            }
            add_to_set(&mut nodes, []);
            Surface::Node(nodes)
        }
        _ => return Err(card.err(format!("TYPE={ty}: expected ELEMENT or NODE"))),
    };
    if card.data.is_empty() {
        return Err(card.err("a surface needs at least one data line"));
    }
    b.model.surfaces.insert(name, surf);
    Ok(())
}
