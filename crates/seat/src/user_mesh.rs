//! A user's own seat: a mesh from CAD (Abaqus `.inp` or Gmsh `.msh` 4.1, physical groups as sets) whose named element sets are mapped to foams.
//!
//! ```toml
//! [user_mesh]
//! file = "my_seat.inp"          # relative to the seat TOML
//! rails = "FIXED"               # node set held at the rails
//! [user_mesh.regions]           # element set = foam (library ID or a [materials] card)
//! CUSHION = "ID08"
//! BACK = "ID02"
//! ```
//!
//! The mesh keeps its nodes, elements, sets and surfaces; its own materials, sections and steps are
//! replaced: each mapped region gets its foam, every element must lie in exactly one region, and the
//! self-weight step (rails fixed, gravity) is added as for the parametric seat.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use seatlab_model::Model;

use crate::quality::{self, QualityReport};
use crate::spec::SeatSpec;
use crate::{SeatError, materials, mesh};

/// `[user_mesh]` of a seat TOML.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UserMeshSpec {
    /// Mesh file, relative to the seat TOML's directory.
    pub file: PathBuf,
    /// Node set of the nodes fixed at the rails.
    pub rails: String,
    /// Element set name → foam name.
    pub regions: BTreeMap<String, String>,
}

/// A user's seat ready for analysis.
#[derive(Clone, Debug)]
pub struct UserSeat {
    pub model: Model,
    pub quality: QualityReport,
}

fn bad(file: &Path, why: String) -> SeatError {
    SeatError::UserMesh {
        file: file.display().to_string(),
        why,
    }
}

/// Reads the user's mesh named in `spec.user_mesh` (paths relative to `base_dir`) and assigns the
/// foams of its regions.
pub fn build_user_mesh(spec: &SeatSpec, base_dir: &Path) -> Result<UserSeat, SeatError> {
    let um = spec.user_mesh.as_ref().ok_or_else(|| {
        bad(
            Path::new("<seat>"),
            "the seat has no [user_mesh] table".into(),
        )
    })?;
    let file = base_dir.join(&um.file);
    let ext = file.extension().and_then(|e| e.to_str()).unwrap_or("");
    let mut model = match ext.to_ascii_lowercase().as_str() {
        "inp" => seatlab_io::read_inp(&file).map_err(|e| bad(&file, e.to_string()))?,
        "msh" => seatlab_io::msh::read_msh(&file).map_err(|e| bad(&file, e.to_string()))?,
        _ => {
            return Err(bad(
                &file,
                format!("cannot read '.{ext}' meshes: give an Abaqus .inp or a Gmsh .msh (4.1)"),
            ));
        }
    };
    model.materials.clear();
    model.sections.clear();
    model.steps.clear();
    let rails = um.rails.to_ascii_uppercase();
    match model.node_sets.get(&rails) {
        Some(s) if !s.is_empty() => {}
        _ => {
            return Err(bad(
                &file,
                format!("rails: node set '{rails}' is missing or empty"),
            ));
        }
    }
    if rails != "RAILS" {
        let set = model.node_sets[&rails].clone();
        model.node_sets.insert("RAILS".into(), set);
    }
    let mut owner: Vec<Option<&str>> = vec![None; model.elements.len()];
    let mut pairs = Vec::new();
    for (region, foam) in &um.regions {
        let set_name = region.to_ascii_uppercase();
        let set = model.elem_sets.get(&set_name).ok_or_else(|| {
            bad(
                &file,
                format!("regions: element set '{set_name}' is not in the mesh"),
            )
        })?;
        for &e in set {
            if let Some(other) = owner[e].replace(region) {
                return Err(bad(
                    &file,
                    format!(
                        "element {} is in both regions {other} and {region}",
                        model.elements[e].label
                    ),
                ));
            }
        }
        let m = materials::foam_material(spec, region, foam)?;
        pairs.push((set_name, m.name.clone()));
        model.materials.insert(m.name.clone(), m);
    }
    if let Some(e) = owner.iter().position(Option::is_none) {
        return Err(bad(
            &file,
            format!(
                "element {} lies in no mapped region (add its element set to [user_mesh.regions])",
                model.elements[e].label
            ),
        ));
    }
    let pairs: Vec<(&str, &str)> = pairs
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    mesh::assign_sections(&mut model, &pairs);
    let step = mesh::self_weight_step(&model);
    model.steps.push(step);
    let quality = quality::report(&model);
    Ok(UserSeat { model, quality })
}
