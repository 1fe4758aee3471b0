//! Pareto machinery shared by the optimisers: constrained domination (feasibility first,
//! Deb 2000, "An efficient constraint handling method for genetic algorithms", CMAME 186),
//! fast non-dominated sorting and crowding distance (Deb, Pratap, Agarwal & Meyarivan
//! 2002, IEEE TEVC 6, §III.A–B), and rank-and-crowding truncation of a set to `n` members.
//! Objectives are in minimisation form; `cv` is the total constraint violation (0 when
//! feasible, ∞ for a failed evaluation).

/// Whether `(fa, cva)` constrained-dominates `(fb, cvb)`: feasible beats infeasible, of two
/// infeasible the smaller violation wins, of two feasible Pareto dominance decides.
pub fn dominates(fa: &[f64], cva: f64, fb: &[f64], cvb: f64) -> bool {
    if cva > 0.0 || cvb > 0.0 {
        return cva < cvb;
    }
    let mut strictly = false;
    for (a, b) in fa.iter().zip(fb) {
        if a > b {
            return false;
        }
        strictly |= a < b;
    }
    strictly
}

/// Non-dominated fronts (indices into `f`), best first.
pub fn non_dominated_sort(f: &[Vec<f64>], cv: &[f64]) -> Vec<Vec<usize>> {
    let n = f.len();
    let mut dominated_by = vec![0usize; n];
    let mut dominates_list: Vec<Vec<usize>> = vec![Vec::new(); n];
    for i in 0..n {
        for j in i + 1..n {
            if dominates(&f[i], cv[i], &f[j], cv[j]) {
                dominates_list[i].push(j);
                dominated_by[j] += 1;
            } else if dominates(&f[j], cv[j], &f[i], cv[i]) {
                dominates_list[j].push(i);
                dominated_by[i] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| dominated_by[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &i in &current {
            for &j in &dominates_list[i] {
                dominated_by[j] -= 1;
                if dominated_by[j] == 0 {
                    next.push(j);
                }
            }
        }
        fronts.push(current);
        current = next;
    }
    fronts
}

/// Crowding distance of the members `idx` of one front: the sum over objectives of the
/// normalised side lengths of the cuboid spanned by each member's neighbours; the extremes
/// of each objective get ∞.
pub fn crowding_distance(f: &[Vec<f64>], idx: &[usize]) -> Vec<f64> {
    let n = idx.len();
    let mut d = vec![0.0; n];
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = f[idx[0]].len();
    let mut order: Vec<usize> = (0..n).collect();
    #[allow(clippy::needless_range_loop)] // k indexes the objective inside each f[i]
    for k in 0..m {
        order.sort_by(|&a, &b| f[idx[a]][k].total_cmp(&f[idx[b]][k]));
        let (lo, hi) = (f[idx[order[0]]][k], f[idx[order[n - 1]]][k]);
        d[order[0]] = f64::INFINITY;
        d[order[n - 1]] = f64::INFINITY;
        let span = hi - lo;
        if span.is_nan() || span <= 0.0 || !span.is_finite() {
            continue;
        }
        for w in 1..n - 1 {
            d[order[w]] += (f[idx[order[w + 1]]][k] - f[idx[order[w - 1]]][k]) / span;
        }
    }
    d
}

/// Rank (0 = best front) and crowding distance of each member of a set.
#[derive(Clone, Debug)]
pub struct Fitness {
    pub rank: Vec<usize>,
    pub crowding: Vec<f64>,
}

impl Fitness {
    /// Whether member `a` is better than `b`: lower rank, then larger crowding distance
    /// (the crowded-comparison operator of Deb et al. 2002).
    pub fn better(&self, a: usize, b: usize) -> bool {
        self.rank[a] < self.rank[b]
            || (self.rank[a] == self.rank[b] && self.crowding[a] > self.crowding[b])
    }
}

/// Selects `n` members of a set by whole fronts and, in the last front that does not
/// fit, by decreasing crowding distance (Deb et al. 2002, Fig. 2). Returns the selected
/// indices and their fitness (in the order of the returned indices).
pub fn select(f: &[Vec<f64>], cv: &[f64], n: usize) -> (Vec<usize>, Fitness) {
    let fronts = non_dominated_sort(f, cv);
    let mut chosen = Vec::with_capacity(n);
    let mut rank = Vec::with_capacity(n);
    let mut crowd = Vec::with_capacity(n);
    for (r, front) in fronts.iter().enumerate() {
        if chosen.len() >= n {
            break;
        }
        let cd = crowding_distance(f, front);
        let mut order: Vec<usize> = (0..front.len()).collect();
        if chosen.len() + front.len() > n {
            order.sort_by(|&a, &b| cd[b].total_cmp(&cd[a]));
            order.truncate(n - chosen.len());
        }
        for o in order {
            chosen.push(front[o]);
            rank.push(r);
            crowd.push(cd[o]);
        }
    }
    (
        chosen,
        Fitness {
            rank,
            crowding: crowd,
        },
    )
}

/// Indices of the feasible non-dominated members of a set, by a direct O(n²) filter
/// (no per-pair storage, so it serves the archive of a whole run).
pub fn pareto_set(f: &[Vec<f64>], cv: &[f64]) -> Vec<usize> {
    let feasible: Vec<usize> = (0..f.len()).filter(|&i| cv[i] == 0.0).collect();
    feasible
        .iter()
        .copied()
        .filter(|&i| {
            !feasible
                .iter()
                .any(|&j| j != i && dominates(&f[j], 0.0, &f[i], 0.0))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorting_crowding_and_feasibility_first() {
        let f = vec![
            vec![0.0, 1.0],
            vec![1.0, 0.0],
            vec![0.5, 0.5],
            vec![1.0, 1.0],
            vec![-1.0, -1.0],
        ];
        // The last point dominates all but is infeasible, so it comes last.
        let cv = vec![0.0, 0.0, 0.0, 0.0, 0.3];
        let fronts = non_dominated_sort(&f, &cv);
        assert_eq!(fronts, vec![vec![0, 1, 2], vec![3], vec![4]]);
        let cd = crowding_distance(&f, &fronts[0]);
        assert!(cd[0].is_infinite() && cd[1].is_infinite() && (cd[2] - 2.0).abs() < 1e-12);
        let (sel, _) = select(&f, &cv, 2);
        assert_eq!(sel.len(), 2);
        assert!(sel.contains(&0) && sel.contains(&1));
        assert_eq!(pareto_set(&f, &cv), vec![0, 1, 2]);
    }
}
