//! Quality indicators of an approximation set `A` of a Pareto front (minimisation):
//!
//! - Hypervolume `HV(A, r)`: the Lebesgue measure of the region dominated by `A` and
//!   bounded by the reference point `r` (Zitzler & Thiele 1998), computed exactly by
//!   slicing along the last objective (the HSO scheme of While, Bradstreet & Barone 2006)
//!   down to the two-objective sweep.
//! - Inverted generational distance `IGD(A, P) = (1/|P|) Σ_{p∈P} min_{a∈A} ‖p − a‖₂`
//!   over a dense sample `P` of the true front (Coello & Reyes Sierra 2004; the definition
//!   pymoo uses), in objective units.
//! - [`reference_front`]: samples of the known Pareto fronts of the benchmark problems.

use std::f64::consts::PI;

/// Hypervolume of `points` with respect to `reference`; points not strictly dominating
/// the reference point contribute nothing.
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> f64 {
    let pts: Vec<Vec<f64>> = points
        .iter()
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .cloned()
        .collect();
    hv_rec(pts, reference)
}

fn hv_rec(mut pts: Vec<Vec<f64>>, r: &[f64]) -> f64 {
    let m = r.len();
    if pts.is_empty() {
        return 0.0;
    }
    if m == 1 {
        return r[0] - pts.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    }
    if m == 2 {
        pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
        let mut hv = 0.0;
        let mut best2 = r[1];
        for p in &pts {
            if p[1] < best2 {
                hv += (r[0] - p[0]) * (best2 - p[1]);
                best2 = p[1];
            }
        }
        return hv;
    }
    pts.sort_by(|a, b| a[m - 1].total_cmp(&b[m - 1]));
    let mut hv = 0.0;
    for i in 0..pts.len() {
        let top = if i + 1 < pts.len() {
            pts[i + 1][m - 1]
        } else {
            r[m - 1]
        };
        let depth = top - pts[i][m - 1];
        if depth > 0.0 {
            let slice: Vec<Vec<f64>> = pts[..=i].iter().map(|p| p[..m - 1].to_vec()).collect();
            hv += depth * hv_rec(slice, &r[..m - 1]);
        }
    }
    hv
}

/// Inverted generational distance of `approx` to the reference sample `front`.
pub fn igd(approx: &[Vec<f64>], front: &[Vec<f64>]) -> f64 {
    if approx.is_empty() {
        return f64::INFINITY;
    }
    front
        .iter()
        .map(|p| {
            approx
                .iter()
                .map(|a| a.iter().zip(p).map(|(x, y)| (x - y).powi(2)).sum::<f64>())
                .fold(f64::INFINITY, f64::min)
                .sqrt()
        })
        .sum::<f64>()
        / front.len() as f64
}

/// Non-dominated subset of a point set (minimisation).
pub fn non_dominated(points: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let zero = vec![0.0; points.len()];
    let first = super::pareto::non_dominated_sort(&points, &zero);
    first.first().map_or(Vec::new(), |f| {
        f.iter().map(|&i| points[i].clone()).collect()
    })
}

/// Das & Dennis (1998) simplex-lattice points `Σ w = 1`, `w_k = i_k/h`, on `m` objectives.
fn simplex_lattice(m: usize, h: usize) -> Vec<Vec<f64>> {
    fn rec(m: usize, left: usize, h: usize, cur: &mut Vec<f64>, out: &mut Vec<Vec<f64>>) {
        if m == 1 {
            cur.push(left as f64 / h as f64);
            out.push(cur.clone());
            cur.pop();
            return;
        }
        for i in 0..=left {
            cur.push(i as f64 / h as f64);
            rec(m - 1, left - i, h, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    rec(m, h, h, &mut Vec::new(), &mut out);
    out
}

/// A dense sample of the true Pareto front of a benchmark problem (see
/// [`crate::functions`]), or `None` for a problem without a known front.
pub fn reference_front(problem: &str) -> Option<Vec<Vec<f64>>> {
    let lin = |n: usize| (0..n).map(move |i| i as f64 / (n - 1) as f64);
    Some(match problem {
        // ZDT (Zitzler et al. 2000): g = 1 on the Pareto set.
        "zdt1" => lin(1000).map(|f| vec![f, 1.0 - f.sqrt()]).collect(),
        "zdt2" => lin(1000).map(|f| vec![f, 1.0 - f * f]).collect(),
        "zdt3" => non_dominated(
            lin(20_000)
                .map(|f| vec![f, 1.0 - f.sqrt() - f * (10.0 * PI * f).sin()])
                .collect(),
        ),
        // DTLZ2: the positive octant of the unit sphere, sampled along Das–Dennis
        // directions (15 partitions, 136 points, as pymoo).
        "dtlz2" => simplex_lattice(3, 15)
            .into_iter()
            .map(|w| {
                let n = w.iter().map(|v| v * v).sum::<f64>().sqrt();
                w.iter().map(|v| v / n).collect()
            })
            .collect(),
        // BNH (Deb 2001, §14.1.1): x1 = x2 ∈ [0, 3], then x1 ∈ [3, 5] with x2 = 3.
        "bnh" => lin(1000)
            .map(|t| {
                let x1 = 5.0 * t;
                let x2 = x1.min(3.0);
                vec![
                    4.0 * x1 * x1 + 4.0 * x2 * x2,
                    (x1 - 5.0).powi(2) + (x2 - 5.0).powi(2),
                ]
            })
            .collect(),
        // TNK: the boundary of g1, r² = 1 + 0.1 cos(16 φ) (φ the polar angle), where
        // g2 ≤ 0, non-dominated part.
        "tnk" => non_dominated(
            lin(20_000)
                .filter_map(|t| {
                    let phi = t * PI / 2.0;
                    let r = (1.0 + 0.1 * (16.0 * phi).cos()).sqrt();
                    let (a, b) = (r * phi.cos(), r * phi.sin());
                    ((a - 0.5).powi(2) + (b - 0.5).powi(2) <= 0.5).then(|| vec![a, b])
                })
                .collect(),
        ),
        // OSY: the five segments of Deb (2001, Table 14.3; Osyczka & Kundu 1995), with
        // x4 = 0 and x6 = 0 except where stated.
        "osy" => {
            let f = |x: [f64; 6]| {
                let f1 = -(25.0 * (x[0] - 2.0).powi(2)
                    + (x[1] - 2.0).powi(2)
                    + (x[2] - 1.0).powi(2)
                    + (x[3] - 4.0).powi(2)
                    + (x[4] - 1.0).powi(2));
                vec![f1, x.iter().map(|v| v * v).sum()]
            };
            let mut pts = Vec::new();
            for t in lin(400) {
                pts.push(f([5.0, 1.0, 1.0 + 4.0 * t, 0.0, 5.0, 0.0]));
                pts.push(f([5.0, 1.0, 1.0 + 4.0 * t, 0.0, 1.0, 0.0]));
                let x1 = 4.056 + (5.0 - 4.056) * t;
                pts.push(f([x1, (x1 - 2.0) / 3.0, 1.0, 0.0, 1.0, 0.0]));
                pts.push(f([0.0, 2.0, 1.0 + 2.732 * t, 0.0, 1.0, 0.0]));
                pts.push(f([t, 2.0 - t, 1.0, 0.0, 1.0, 0.0]));
            }
            non_dominated(pts)
        }
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hypervolume_closed_forms() {
        // One point: a box.
        assert!((hypervolume(&[vec![0.5, 0.25, 0.0]], &[1.0, 1.0, 1.0]) - 0.375).abs() < 1e-15);
        // Two points in 2-D: union of two boxes, 0.5·1 + 0.5·0.5 = 0.75 ... with overlap.
        let hv = hypervolume(&[vec![0.0, 0.5], vec![0.5, 0.0]], &[1.0, 1.0]);
        assert!((hv - 0.75).abs() < 1e-15);
        // The ZDT1 front: HV w.r.t. (1, 1) tends to 1 − ∫₀¹ (1 − √f) df = 2/3.
        let front = reference_front("zdt1").unwrap();
        assert!((hypervolume(&front, &[1.0, 1.0]) - 2.0 / 3.0).abs() < 2e-3);
        // The DTLZ2 front: HV w.r.t. (1,1,1) tends to 1 − π/6 (unit cube minus the octant).
        let mut sphere = Vec::new();
        for i in 0..=60 {
            for j in 0..=60 {
                let (a, b) = (i as f64 / 60.0 * PI / 2.0, j as f64 / 60.0 * PI / 2.0);
                sphere.push(vec![a.cos() * b.cos(), a.cos() * b.sin(), a.sin()]);
            }
        }
        let hv = hypervolume(&sphere, &[1.0, 1.0, 1.0]);
        assert!((hv - (1.0 - PI / 6.0)).abs() < 0.03, "{hv}");
        assert_eq!(igd(&front, &front), 0.0);
    }
}
