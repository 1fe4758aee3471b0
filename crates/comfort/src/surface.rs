//! The simulated pressure field the virtual mat reads: plain data, independent of the solver.
//!
//! [`SurfacePressure`] is a cloud of surface samples — position, unit outward normal (pointing
//! from the seat toward the occupant), contact pressure and tributary area — in seatlab's model
//! units: mm, MPa (N/mm²), mm². The FE contact result converts to it (one sample per contact
//! node with its nodal area, or per facet via [`SurfacePressure::from_facets`]). The normal
//! force the samples carry is F = Σ pₖ·Aₖ (N).

/// A malformed surface field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SurfaceError {
    /// The per-sample arrays differ in length.
    #[error("surface field: {what} has {got} entries, expected {expected} (one per point)")]
    Length {
        /// Which array.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The number of points.
        expected: usize,
    },
    /// A sample is not finite, has a negative pressure or area, or a zero normal.
    #[error("surface field: sample {index}: {what}")]
    Sample {
        /// Index of the sample (or facet).
        index: usize,
        /// What is wrong.
        what: String,
    },
}

/// Contact pressure on a surface as samples (mm, MPa, mm²; see the module doc).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SurfacePressure {
    /// Sample positions, mm.
    pub points: Vec<[f64; 3]>,
    /// Unit outward normals (seat → occupant).
    pub normals: Vec<[f64; 3]>,
    /// Contact pressures, MPa (≥ 0).
    pub pressures_mpa: Vec<f64>,
    /// Tributary areas, mm² (≥ 0).
    pub areas_mm2: Vec<f64>,
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub(crate) fn scale(a: [f64; 3], k: f64) -> [f64; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
pub(crate) fn unit(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(a);
    (n > 1e-12 && n.is_finite()).then(|| scale(a, 1.0 / n))
}

impl SurfacePressure {
    /// Checks lengths, finiteness, p ≥ 0, A ≥ 0 and unit-able normals.
    pub fn validate(&self) -> Result<(), SurfaceError> {
        let n = self.points.len();
        for (what, got) in [
            ("normals", self.normals.len()),
            ("pressures_mpa", self.pressures_mpa.len()),
            ("areas_mm2", self.areas_mm2.len()),
        ] {
            if got != n {
                return Err(SurfaceError::Length {
                    what,
                    got,
                    expected: n,
                });
            }
        }
        for i in 0..n {
            let bad = |what: &str| {
                Err(SurfaceError::Sample {
                    index: i,
                    what: what.into(),
                })
            };
            if self.points[i].iter().any(|v| !v.is_finite()) {
                return bad("point is not finite");
            }
            if unit(self.normals[i]).is_none() {
                return bad("normal is zero or not finite");
            }
            if !(self.pressures_mpa[i] >= 0.0 && self.pressures_mpa[i].is_finite()) {
                return bad("pressure must be finite and >= 0 MPa");
            }
            if !(self.areas_mm2[i] >= 0.0 && self.areas_mm2[i].is_finite()) {
                return bad("area must be finite and >= 0 mm²");
            }
        }
        Ok(())
    }

    /// Total normal force F = Σ pₖ·Aₖ, N.
    pub fn total_force_n(&self) -> f64 {
        self.pressures_mpa
            .iter()
            .zip(&self.areas_mm2)
            .map(|(p, a)| p * a)
            .sum()
    }

    /// Samples from a triangulated surface with pressures at the vertices (MPa): each
    /// triangle (counter-clockwise seen from the occupant, so that (b−a)×(c−a) points outward)
    /// is split into m² similar sub-triangles, m = ⌈longest edge / `max_edge_mm`⌉, each giving
    /// one sample at its centroid with the linearly interpolated pressure and its area. The
    /// force of a linear pressure over a triangle is thereby integrated exactly.
    pub fn from_facets(
        vertices: &[[f64; 3]],
        triangles: &[[usize; 3]],
        vertex_mpa: &[f64],
        max_edge_mm: f64,
    ) -> Result<Self, SurfaceError> {
        if vertex_mpa.len() != vertices.len() {
            return Err(SurfaceError::Length {
                what: "vertex pressures",
                got: vertex_mpa.len(),
                expected: vertices.len(),
            });
        }
        if max_edge_mm.is_nan() || max_edge_mm <= 0.0 {
            return Err(SurfaceError::Sample {
                index: 0,
                what: "max_edge_mm must be > 0".into(),
            });
        }
        let mut s = SurfacePressure::default();
        for (ti, t) in triangles.iter().enumerate() {
            if t.iter().any(|&v| v >= vertices.len()) {
                return Err(SurfaceError::Sample {
                    index: ti,
                    what: format!("triangle refers to a vertex beyond {}", vertices.len()),
                });
            }
            let [a, b, c] = t.map(|v| vertices[v]);
            let [pa, pb, pc] = t.map(|v| vertex_mpa[v]);
            let nrm = cross(sub(b, a), sub(c, a));
            let Some(n) = unit(nrm) else { continue }; // degenerate facet carries no area
            let longest = norm(sub(b, a)).max(norm(sub(c, b))).max(norm(sub(a, c)));
            let m = ((longest / max_edge_mm).ceil() as usize).clamp(1, 4096);
            let area = 0.5 * norm(nrm) / (m * m) as f64;
            // barycentric lattice: upward (i, j) and downward sub-triangles
            let at = |u: f64, v: f64| -> ([f64; 3], f64) {
                let w = 1.0 - u - v;
                (
                    add(add(scale(a, w), scale(b, u)), scale(c, v)),
                    w * pa + u * pb + v * pc,
                )
            };
            let mf = m as f64;
            for i in 0..m {
                for j in 0..m - i {
                    let (x, p) = at((i as f64 + 1.0 / 3.0) / mf, (j as f64 + 1.0 / 3.0) / mf);
                    s.push(x, n, p, area);
                    if i + j + 1 < m {
                        let (x, p) = at((i as f64 + 2.0 / 3.0) / mf, (j as f64 + 2.0 / 3.0) / mf);
                        s.push(x, n, p, area);
                    }
                }
            }
        }
        s.validate()?;
        Ok(s)
    }

    fn push(&mut self, x: [f64; 3], n: [f64; 3], p: f64, a: f64) {
        self.points.push(x);
        self.normals.push(n);
        self.pressures_mpa.push(p);
        self.areas_mm2.push(a);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn facets_integrate_linear_pressure_exactly() {
        // unit right triangle scaled to 30 mm, p = x/30 MPa at the vertices → ∫p dA = area·mean
        let v = [[0.0, 0.0, 0.0], [30.0, 0.0, 0.0], [0.0, 30.0, 0.0]];
        let p = [0.0, 1.0, 0.0];
        let s = SurfacePressure::from_facets(&v, &[[0, 1, 2]], &p, 4.0).unwrap();
        assert_eq!(s.points.len(), 121); // longest edge 42.4 mm → m = 11 → 121 sub-triangles
        let exact = 0.5 * 30.0 * 30.0 * (1.0 / 3.0);
        assert!((s.total_force_n() - exact).abs() < 1e-9 * exact);
        assert!(s.normals.iter().all(|n| (n[2] - 1.0).abs() < 1e-12));
        assert!(SurfacePressure::from_facets(&v, &[[0, 1, 5]], &p, 4.0).is_err());
    }
}
