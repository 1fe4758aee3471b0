//! Spatial search for contact: a uniform bucket grid over the facets' bounding boxes.
//!
//! Each facet's axis-aligned box, grown by the search radius, is registered in every cell
//! it overlaps; a query point returns the facets registered in its cell. The grid is
//! rebuilt from the current coordinates whenever the contact pairing is updated, so it
//! keeps working as surfaces slide, wrap and deform (no assumption on the topology or on
//! small motion). Cost: O(facets + queries) per rebuild for facets of similar size.
//! (Bucket search as in Benson & Hallquist 1990, *CMAME* 78:141, §3.)

use std::collections::HashMap;

/// A bucket grid over facet bounding boxes.
#[derive(Clone, Debug)]
pub struct BucketGrid {
    origin: [f64; 3],
    cell: f64,
    buckets: HashMap<[i64; 3], Vec<usize>>,
}

impl BucketGrid {
    /// Builds the grid; `boxes[k]` = (min, max) corners of facet k, `radius` the distance
    /// within which a point must find a facet. The cell size is the mean grown box size.
    pub fn new(boxes: &[([f64; 3], [f64; 3])], radius: f64) -> Self {
        let mut origin = [f64::INFINITY; 3];
        let mut size = 0.0;
        for (lo, hi) in boxes {
            for d in 0..3 {
                origin[d] = origin[d].min(lo[d] - radius);
            }
            size += (0..3)
                .map(|d| hi[d] - lo[d] + 2.0 * radius)
                .fold(0.0, f64::max);
        }
        let cell = if boxes.is_empty() {
            1.0
        } else {
            (size / boxes.len() as f64).max(1e-300)
        };
        let mut g = BucketGrid {
            origin: if boxes.is_empty() { [0.0; 3] } else { origin },
            cell,
            buckets: HashMap::new(),
        };
        for (k, (lo, hi)) in boxes.iter().enumerate() {
            let a = g.key(&[lo[0] - radius, lo[1] - radius, lo[2] - radius]);
            let b = g.key(&[hi[0] + radius, hi[1] + radius, hi[2] + radius]);
            for i in a[0]..=b[0] {
                for j in a[1]..=b[1] {
                    for l in a[2]..=b[2] {
                        g.buckets.entry([i, j, l]).or_default().push(k);
                    }
                }
            }
        }
        g
    }

    fn key(&self, p: &[f64; 3]) -> [i64; 3] {
        let f = |d: usize| ((p[d] - self.origin[d]) / self.cell).floor() as i64;
        [f(0), f(1), f(2)]
    }

    /// Facets whose grown box may contain `p` (a superset of those within the radius).
    pub fn candidates(&self, p: &[f64; 3]) -> &[usize] {
        self.buckets.get(&self.key(p)).map_or(&[], |v| v.as_slice())
    }
}

/// Axis-aligned bounding box of a set of points.
pub fn bounding_box(points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for d in 0..3 {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every facet within the radius of a query point is among its candidates: compared with
    /// brute force over a randomised cloud of boxes (a linear congruential generator keeps
    /// the test deterministic).
    #[test]
    fn grid_candidates_contain_all_boxes_within_radius() {
        let mut s = 12345u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let boxes: Vec<_> = (0..300)
            .map(|_| {
                let c = [rnd() * 10.0, rnd() * 10.0, rnd() * 2.0];
                let h = 0.2 + 0.3 * rnd();
                (
                    [c[0] - h, c[1] - h, c[2] - h],
                    [c[0] + h, c[1] + h, c[2] + h],
                )
            })
            .collect();
        let r = 0.25;
        let g = BucketGrid::new(&boxes, r);
        for _ in 0..2000 {
            let p = [rnd() * 11.0 - 0.5, rnd() * 11.0 - 0.5, rnd() * 3.0 - 0.5];
            let c = g.candidates(&p);
            for (k, (lo, hi)) in boxes.iter().enumerate() {
                let inside = (0..3).all(|d| p[d] >= lo[d] - r && p[d] <= hi[d] + r);
                if inside {
                    assert!(c.contains(&k), "box {k} missed for {p:?}");
                }
            }
        }
    }
}
