//! The product y = A x on a [`Pattern`] (GMRES's matrix-vector product), split in two
//! column halves that run concurrently and give the same bits on any thread count.

use super::Pattern;
use std::ops::Range;

/// Stored entries from which [`Pattern::mul`] runs in two halves (below it a
/// `rayon::join` costs about as much as it saves; 1 ms of work at ~10 ns per entry).
pub const MUL_SPLIT_FROM: usize = 100_000;

impl Pattern {
    /// y = A x for the values `values` on this pattern.
    ///
    /// From [`MUL_SPLIT_FROM`] stored entries on, the columns are cut into two halves of
    /// equal entries, computed concurrently (`rayon::join`): the first half adds into the
    /// rows up to its last one, the second into the rows after those and into a private
    /// buffer for the rows both halves touch (a band, for a mesh numbered node by node),
    /// added after the join. Each y_i is then (Σ over the first half) + (Σ over the
    /// second), each in column order: the same bits whatever the number of threads.
    pub fn mul(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        y.fill(0.0);
        if self.nnz() < MUL_SPLIT_FROM {
            self.mul_columns(0..self.n, values, x, y, 0, &mut []);
            return;
        }
        let c = self
            .colptr
            .partition_point(|&p| p < self.nnz() / 2)
            .min(self.n);
        let last = |col: usize| self.rowidx[self.colptr[col + 1] - 1];
        let first = |col: usize| self.rowidx[self.colptr[col]];
        let nonempty = |col: &usize| self.colptr[*col] < self.colptr[*col + 1];
        let split = (0..c).filter(nonempty).map(last).max().map_or(0, |r| r + 1);
        let band = (c..self.n)
            .filter(nonempty)
            .map(first)
            .min()
            .unwrap_or(split)
            .min(split);
        let mut shared = vec![0.0; split - band];
        let (lo, hi) = y.split_at_mut(split);
        rayon::join(
            || self.mul_columns(0..c, values, x, lo, 0, &mut []),
            || self.mul_columns(c..self.n, values, x, hi, split, &mut shared),
        );
        for (yi, s) in lo[band..].iter_mut().zip(&shared) {
            *yi += s;
        }
    }

    /// Adds A[:, cols] x[cols] into `out` (rows from `from` on) and, for the rows below
    /// `from`, into the end of `below` (its last entry is row from − 1).
    fn mul_columns(
        &self,
        cols: Range<usize>,
        values: &[f64],
        x: &[f64],
        out: &mut [f64],
        from: usize,
        below: &mut [f64],
    ) {
        let base = from - below.len();
        for col in cols {
            let (s, e) = (self.colptr[col], self.colptr[col + 1]);
            let xc = x[col];
            let rows = &self.rowidx[s..e];
            let q = if rows.first().is_some_and(|&r| r >= from) {
                0
            } else {
                rows.partition_point(|&r| r < from)
            };
            for (&row, &v) in rows[..q].iter().zip(&values[s..s + q]) {
                below[row - base] += v * xc;
            }
            for (&row, &v) in rows[q..].iter().zip(&values[s + q..e]) {
                out[row - from] += v * xc;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The split product against a row-by-row sum through the transposed positions (an
    /// independent order) on a chain of 3000 nodes coupled in groups of 6 (≥ MUL_SPLIT_FROM
    /// entries, unsymmetric values), and the same bits on 1 and 2 threads.
    #[test]
    fn split_product_matches_row_sums_on_any_thread_count() {
        let nodes = 3000;
        let eq: Vec<usize> = (0..3 * nodes).collect();
        let groups: Vec<Vec<usize>> = (0..nodes - 5).map(|a| (a..a + 6).collect()).collect();
        let p = Pattern::build(
            &eq,
            |n| 3 * n..3 * n + 3,
            nodes,
            groups.iter().map(|g| &g[..]),
        );
        assert!(p.nnz() >= MUL_SPLIT_FROM, "{}", p.nnz());
        let f = |k: usize| ((k * 7919) % 1009) as f64 / 1009.0 - 0.5;
        let values: Vec<f64> = (0..p.nnz()).map(f).collect();
        let x: Vec<f64> = (0..p.n).map(|i| f(3 * i + 1)).collect();
        let t = p.transpose_positions();
        let reference: Vec<f64> = (0..p.n)
            .map(|i| {
                let cols = p.colptr[i]..p.colptr[i + 1];
                cols.map(|q| values[t[q]] * x[p.rowidx[q]]).sum()
            })
            .collect();
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut y = vec![f64::NAN; p.n];
            pool.install(|| p.mul(&values, &x, &mut y));
            y
        };
        let y = run(2);
        let scale = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (a, b) in y.iter().zip(&reference) {
            assert!((a - b).abs() <= 1e-13 * scale, "{a} vs {b}");
        }
        assert_eq!(y, run(1));
    }
}
