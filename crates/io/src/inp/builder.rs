//! The state of a model under construction while the cards are read in order: the
//! [`Model`], label → index maps, the open material and step, and name references that
//! can only be checked once the whole deck is read.

use std::collections::HashMap;
use std::path::Path;

use seatlab_model::{Boundary, Model, Step};

use super::InpError;
use super::card::{Card, DataLine, Pos, parse_int};
use super::keywords;

/// A name used before its definition may legally appear (material of a section, amplitude).
pub struct NameRef {
    pub pos: Pos,
    pub keyword: String,
    pub what: &'static str,
    pub name: String,
}

#[derive(Default)]
pub struct Builder {
    pub model: Model,
    pub node_index: HashMap<i64, usize>,
    pub elem_index: HashMap<i64, usize>,
    /// Upper-case name of the last `*MATERIAL` (its properties follow it).
    pub material: Option<String>,
    /// The open `*STEP`, with the position of its keyword line.
    pub step: Option<(Step, Pos)>,
    /// `*BOUNDARY` given in model data: carried into the first step.
    pub initial_bcs: Vec<Boundary>,
    /// `FREQUENCY=` of the last `*OUTPUT` in the open step (inherited by `*NODE OUTPUT`).
    pub output_frequency: Option<usize>,
    /// The open step has its procedure (`*STATIC`).
    pub procedure: bool,
    pub refs: Vec<NameRef>,
    /// The last `*SURFACE INTERACTION` (its `*SURFACE BEHAVIOR` / `*FRICTION` follow it).
    pub interaction: Option<String>,
}

/// Runs every card through its keyword handler and checks the deferred references.
pub fn build(cards: &[Card], file: &Path) -> Result<Model, InpError> {
    let mut b = Builder::default();
    for card in cards {
        let handler = keywords::handler(&card.keyword).ok_or_else(|| {
            card.err(format!(
                "unsupported keyword (supported: {})",
                keywords::supported().join(", ")
            ))
        })?;
        if !keywords::is_material_property(&card.keyword) {
            b.material = None;
        }
        handler(&mut b, card)?;
    }
    if let Some((_, pos)) = &b.step {
        return Err(InpError::at(
            pos,
            "STEP",
            "*STEP without a closing *END STEP",
        ));
    }
    if !b.initial_bcs.is_empty() {
        return Err(InpError {
            file: file.to_path_buf(),
            line: 0,
            keyword: "BOUNDARY".into(),
            message: "boundary conditions in model data but no *STEP to apply them in".into(),
        });
    }
    for r in &b.refs {
        let defined = match r.what {
            "material" => b.model.materials.contains_key(&r.name),
            "amplitude" => b.model.amplitudes.contains_key(&r.name),
            _ => unreachable!("unknown reference kind {}", r.what),
        };
        if !defined {
            return Err(InpError::at(
                &r.pos,
                &r.keyword,
                format!("{} '{}' is not defined in the deck", r.what, r.name),
            ));
        }
    }
    Ok(b.model)
}

impl Builder {
    /// The open step, or an error saying the keyword belongs inside `*STEP … *END STEP`.
    pub fn step_mut(&mut self, card: &Card) -> Result<&mut Step, InpError> {
        match &mut self.step {
            Some((s, _)) => Ok(s),
            None => Err(card.err("only allowed inside *STEP ... *END STEP")),
        }
    }

    /// Nodes named by a data field: a node label or a node-set name.
    pub fn nodes_of(&self, card: &Card, line: &DataLine, i: usize) -> Result<Vec<usize>, InpError> {
        let f = line.field(i);
        if let Some(label) = parse_int(f) {
            return self
                .node_index
                .get(&label)
                .map(|&n| vec![n])
                .ok_or_else(|| card.err_at(line, format!("node {label} is not defined")));
        }
        self.model
            .node_sets
            .get(&f.to_ascii_uppercase())
            .cloned()
            .ok_or_else(|| {
                card.err_at(
                    line,
                    format!(
                        "field {}: '{f}' is neither a node label nor a defined node set",
                        i + 1
                    ),
                )
            })
    }

    /// Elements named by a data field: an element label or an element-set name.
    pub fn elems_of(&self, card: &Card, line: &DataLine, i: usize) -> Result<Vec<usize>, InpError> {
        let f = line.field(i);
        if let Some(label) = parse_int(f) {
            return self
                .elem_index
                .get(&label)
                .map(|&e| vec![e])
                .ok_or_else(|| card.err_at(line, format!("element {label} is not defined")));
        }
        self.model
            .elem_sets
            .get(&f.to_ascii_uppercase())
            .cloned()
            .ok_or_else(|| {
                card.err_at(
                    line,
                    format!(
                        "field {}: '{f}' is neither an element label nor a defined element set",
                        i + 1
                    ),
                )
            })
    }

    /// Remembers a material or amplitude name to check once the deck is read.
    pub fn refer(&mut self, card: &Card, what: &'static str, name: &str) {
        self.refs.push(NameRef {
            pos: card.pos.clone(),
            keyword: card.keyword.clone(),
            what,
            name: name.to_string(),
        });
    }
}

/// Adds members to a set (sets with the same name accumulate, as in Abaqus), sorted, unique.
pub fn add_to_set(set: &mut Vec<usize>, members: impl IntoIterator<Item = usize>) {
    set.extend(members);
    set.sort_unstable();
    set.dedup();
}
