//! Mesh quality of hexahedral meshes: scaled Jacobian and edge-length aspect ratio.
//!
//! Scaled Jacobian of a Hex8 (Knupp 2000, "Achieving finite element mesh quality via optimization of
//! the Jacobian matrix norm and associated quantities", Int. J. Numer. Meth. Eng. 48:1165; as in the
//! Verdict library, Stimpson et al. 2007): at each corner, the determinant of the three unit edge
//! vectors leaving it in the element's (ξ, η, ζ) order, det[ê₁ ê₂ ê₃]; the element value is the
//! minimum over the 8 corners. 1 for a rectangular box, ≤ 0 for an inverted or degenerate corner.
//! Aspect ratio here is the ratio of the longest to the shortest of the 12 edges (dimensionless).

use std::collections::BTreeMap;

use seatlab_model::{ElementKind, Model};

use crate::shape::sub;

/// For each corner of an Abaqus-ordered Hex8, its three edge neighbours in right-handed order
/// (Verdict `hex_scaled_jacobian`).
const CORNER_EDGES: [[usize; 4]; 8] = [
    [0, 1, 3, 4],
    [1, 2, 0, 5],
    [2, 3, 1, 6],
    [3, 0, 2, 7],
    [4, 7, 5, 0],
    [5, 4, 6, 1],
    [6, 5, 7, 2],
    [7, 6, 4, 3],
];

const EDGES: [[usize; 2]; 12] = [
    [0, 1],
    [1, 2],
    [2, 3],
    [3, 0],
    [4, 5],
    [5, 6],
    [6, 7],
    [7, 4],
    [0, 4],
    [1, 5],
    [2, 6],
    [3, 7],
];

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Minimum scaled Jacobian over the corners of a hexahedron with corner points `x` (Abaqus order).
pub fn hex_scaled_jacobian(x: &[[f64; 3]; 8]) -> f64 {
    CORNER_EDGES
        .iter()
        .map(|&[c, a, b, d]| {
            let (e1, e2, e3) = (sub(x[a], x[c]), sub(x[b], x[c]), sub(x[d], x[c]));
            let l = norm(e1) * norm(e2) * norm(e3);
            if l == 0.0 {
                return 0.0;
            }
            let det = e1[0] * (e2[1] * e3[2] - e2[2] * e3[1])
                - e1[1] * (e2[0] * e3[2] - e2[2] * e3[0])
                + e1[2] * (e2[0] * e3[1] - e2[1] * e3[0]);
            det / l
        })
        .fold(f64::INFINITY, f64::min)
}

/// Longest over shortest edge of a hexahedron (∞ if an edge has zero length).
pub fn hex_aspect_ratio(x: &[[f64; 3]; 8]) -> f64 {
    let (lo, hi) = EDGES
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), &[a, b]| {
            let l = norm(sub(x[a], x[b]));
            (lo.min(l), hi.max(l))
        });
    hi / lo
}

/// Quality of one element set: minimum scaled Jacobian (and where), maximum aspect ratio.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SetQuality {
    pub elements: usize,
    pub min_scaled_jacobian: f64,
    /// Label of the element with the minimum scaled Jacobian.
    pub worst_element: i64,
    pub max_aspect_ratio: f64,
}

/// The mesh-quality report: the whole mesh and each element set.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct QualityReport {
    pub nodes: usize,
    pub all: SetQuality,
    pub sets: BTreeMap<String, SetQuality>,
}

fn corners(model: &Model, e: usize) -> [[f64; 3]; 8] {
    std::array::from_fn(|c| model.nodes[model.elements[e].nodes[c]])
}

fn set_quality(model: &Model, elems: &[usize], sj: &[f64], ar: &[f64]) -> SetQuality {
    let worst = elems
        .iter()
        .copied()
        .min_by(|&a, &b| sj[a].total_cmp(&sj[b]))
        .unwrap_or(0);
    SetQuality {
        elements: elems.len(),
        min_scaled_jacobian: elems.iter().map(|&e| sj[e]).fold(f64::INFINITY, f64::min),
        worst_element: model.elements.get(worst).map_or(0, |e| e.label),
        max_aspect_ratio: elems.iter().map(|&e| ar[e]).fold(0.0, f64::max),
    }
}

/// `measure` of every Hex8 element of a model (1 for other element kinds, which are not assessed).
pub fn per_element(model: &Model, measure: fn(&[[f64; 3]; 8]) -> f64) -> Vec<f64> {
    (0..model.elements.len())
        .map(|e| match model.elements[e].kind {
            ElementKind::Hex8 | ElementKind::Hex8FBar => measure(&corners(model, e)),
            _ => 1.0,
        })
        .collect()
}

/// Quality report of a model's Hex8 elements (other element kinds are not assessed and count as 1).
pub fn report(model: &Model) -> QualityReport {
    let n = model.elements.len();
    let sj = per_element(model, hex_scaled_jacobian);
    let ar = per_element(model, hex_aspect_ratio);
    let all: Vec<usize> = (0..n).collect();
    QualityReport {
        nodes: model.nodes.len(),
        all: set_quality(model, &all, &sj, &ar),
        sets: model
            .elem_sets
            .iter()
            .map(|(k, v)| (k.clone(), set_quality(model, v, &sj, &ar)))
            .collect(),
    }
}

impl std::fmt::Display for QualityReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "mesh quality ({} nodes)", self.nodes)?;
        writeln!(
            f,
            "{:<22}{:>9}{:>14}{:>10}{:>12}",
            "set", "elements", "min scaled J", "at elem", "max aspect"
        )?;
        let rows = std::iter::once(("ALL", &self.all))
            .chain(self.sets.iter().map(|(k, v)| (k.as_str(), v)));
        for (name, q) in rows {
            writeln!(
                f,
                "{:<22}{:>9}{:>14.3}{:>10}{:>12.2}",
                name, q.elements, q.min_scaled_jacobian, q.worst_element, q.max_aspect_ratio
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_cube() -> [[f64; 3]; 8] {
        [
            [0., 0., 0.],
            [1., 0., 0.],
            [1., 1., 0.],
            [0., 1., 0.],
            [0., 0., 1.],
            [1., 0., 1.],
            [1., 1., 1.],
            [0., 1., 1.],
        ]
    }

    /// Closed forms: a box has SJ 1 and AR = longest/shortest side; a top face sheared by angle θ has
    /// SJ cos θ; mirroring inverts the element (SJ −1).
    #[test]
    fn scaled_jacobian_and_aspect_ratio_match_closed_forms() {
        let mut x = unit_cube();
        assert!((hex_scaled_jacobian(&x) - 1.0).abs() < 1e-14);
        for p in &mut x {
            p[0] *= 4.0;
        }
        assert!((hex_aspect_ratio(&x) - 4.0).abs() < 1e-14);
        let mut x = unit_cube();
        let t = 30f64.to_radians();
        for p in x.iter_mut().skip(4) {
            p[0] += t.tan();
        }
        assert!((hex_scaled_jacobian(&x) - t.cos()).abs() < 1e-12);
        let mut x = unit_cube();
        for p in &mut x {
            p[2] = -p[2];
        }
        assert!((hex_scaled_jacobian(&x) + 1.0).abs() < 1e-14);
    }
}
