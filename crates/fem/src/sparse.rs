//! Sparsity pattern of the Newton system and race-free parallel scatter.
//!
//! Unknowns are the *free* equations: the DOFs not prescribed by a boundary condition,
//! numbered node-major so that the equations of one node are contiguous. The pattern is the
//! full (both triangles) compressed-column structure of K_ff with sorted row indices, built
//! once per topology (elements, contribution connectivity, set of prescribed DOFs). The
//! value positions of the element blocks are found once per pattern ([`BlockMap`]).
//!
//! Parallel assembly colours the elements greedily so that no two elements of one colour
//! share a node (Farhat & Crivelli 1989, element-by-element colouring): the elements of a
//! colour write disjoint residual rows and disjoint matrix entries, so they are scattered
//! concurrently without locks or atomics.

use rayon::prelude::*;
use std::ops::Range;

/// Equation number of a prescribed DOF.
pub const PRESCRIBED: usize = usize::MAX;

/// Stored entries from which [`Pattern::mul`] runs in two halves (below it a
/// `rayon::join` costs about as much as it saves; 1 ms of work at ~10 ns per entry).
pub const MUL_SPLIT_FROM: usize = 100_000;

/// Compressed-column pattern of K_ff plus the node graph used for the ordering.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    /// Number of equations.
    pub n: usize,
    pub colptr: Vec<usize>,
    pub rowidx: Vec<usize>,
    /// Equations of each graph vertex (a node with at least one free equation).
    pub node_eqs: Vec<Range<usize>>,
    /// Node graph in CSR form over the vertices (no self loops), for METIS.
    pub node_xadj: Vec<usize>,
    pub node_adjncy: Vec<usize>,
}

impl Pattern {
    /// Builds the pattern. `eq[g]` is the equation of global DOF `g` (or [`PRESCRIBED`]),
    /// `node_dofs(n)` the global DOFs of node `n`, `groups` lists of mutually coupled nodes.
    pub fn build<'a>(
        eq: &[usize],
        node_dofs: impl Fn(usize) -> Range<usize>,
        num_nodes: usize,
        groups: impl Iterator<Item = &'a [usize]>,
    ) -> Pattern {
        let node_eq = |nd: usize| -> Range<usize> {
            let mut r = node_dofs(nd).filter_map(|g| (eq[g] != PRESCRIBED).then_some(eq[g]));
            match r.next() {
                Some(first) => first..r.next_back().unwrap_or(first) + 1,
                None => 0..0,
            }
        };
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); num_nodes];
        for g in groups {
            for &a in g {
                adj[a].extend_from_slice(g);
            }
        }
        let mut vertex = vec![usize::MAX; num_nodes];
        let mut node_eqs = Vec::new();
        for (nd, v) in vertex.iter_mut().enumerate() {
            let r = node_eq(nd);
            if !r.is_empty() {
                *v = node_eqs.len();
                node_eqs.push(r);
            }
        }
        let n = node_eqs.last().map_or(0, |r| r.end);
        let (mut colptr, mut rowidx) = (vec![0usize], Vec::new());
        let (mut node_xadj, mut node_adjncy) = (vec![0usize], Vec::new());
        for (nd, list) in adj.iter_mut().enumerate() {
            list.sort_unstable();
            list.dedup();
            list.retain(|&m| vertex[m] != usize::MAX);
            if vertex[nd] == usize::MAX {
                continue;
            }
            // Free-only nodes coupled to nothing still need their diagonal.
            if list.binary_search(&nd).is_err() {
                let at = list.partition_point(|&m| m < nd);
                list.insert(at, nd);
            }
            let rows: usize = list.iter().map(|&m| node_eqs[vertex[m]].len()).sum();
            for _ in node_eqs[vertex[nd]].clone() {
                for &m in list.iter() {
                    rowidx.extend(node_eqs[vertex[m]].clone());
                }
                colptr.push(colptr.last().unwrap() + rows);
            }
            node_adjncy.extend(list.iter().filter(|&&m| m != nd).map(|&m| vertex[m]));
            node_xadj.push(node_adjncy.len());
        }
        Pattern {
            n,
            colptr,
            rowidx,
            node_eqs,
            node_xadj,
            node_adjncy,
        }
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.rowidx.len()
    }

    /// For every stored entry (i, j), the position of (j, i): the pattern is structurally
    /// symmetric by construction. One sweep over the columns in order: the entries (j, i)
    /// of column i are met in increasing j, i.e. in their stored order, so a cursor per
    /// column finds each (O(nnz) instead of a search per entry).
    pub fn transpose_positions(&self) -> Vec<usize> {
        let mut next = self.colptr[..self.n].to_vec();
        let mut t = vec![0; self.nnz()];
        for col in 0..self.n {
            let cols = self.colptr[col]..self.colptr[col + 1];
            for (tp, &row) in t[cols.clone()].iter_mut().zip(&self.rowidx[cols]) {
                let q = next[row];
                assert!(
                    q < self.colptr[row + 1] && self.rowidx[q] == col,
                    "pattern not structurally symmetric at ({row}, {col})"
                );
                *tp = q;
                next[row] += 1;
            }
        }
        t
    }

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

    /// Position of entry (row, col) in the value array, if it is in the pattern.
    pub fn find(&self, row: usize, col: usize) -> Option<usize> {
        let r = &self.rowidx[self.colptr[col]..self.colptr[col + 1]];
        r.binary_search(&row).ok().map(|i| self.colptr[col] + i)
    }

    /// [`Pattern::find`] starting from the last entry found in the same column: the next
    /// stored row is tried first (a node's rows are consecutive), otherwise the binary search
    /// runs over the part of the column on the side of `row`. `hint` is updated on success.
    pub fn find_near(&self, row: usize, col: usize, hint: &mut Hint) -> Option<usize> {
        let (start, end) = (self.colptr[col], self.colptr[col + 1]);
        let (lo, hi) = match *hint {
            Hint { col: c, pos } if c == col && row > self.rowidx[pos] => (pos + 1, end),
            Hint { col: c, pos } if c == col => (start, pos + 1),
            _ => (start, end),
        };
        let p = if lo < hi && self.rowidx[lo] == row {
            lo
        } else {
            lo + self.rowidx[lo..hi].binary_search(&row).ok()?
        };
        *hint = Hint { col, pos: p };
        Some(p)
    }
}

/// The last entry [`Pattern::find_near`] found.
#[derive(Clone, Copy, Debug)]
pub struct Hint {
    col: usize,
    pos: usize,
}

impl Default for Hint {
    fn default() -> Self {
        Hint {
            col: usize::MAX,
            pos: 0,
        }
    }
}

/// Marks a node pair of an element without a block in the pattern (a node without free
/// equations among its translations).
pub const NO_BLOCK: u32 = u32::MAX;

/// Where the element blocks go in the value array of one pattern, found once per pattern
/// instead of one binary search per node pair and evaluation: for element e with nn nodes
/// and its node pair (a, b) (row node a, column node b), entry `b·nn + a` of
/// [`BlockMap::element`] is the offset of node a's first free row inside every free column
/// of node b (all columns of a node share one row structure, and a node's free rows are
/// consecutive in it).
#[derive(Debug, Default)]
pub struct BlockMap {
    ptr: Vec<usize>,
    off: Vec<u32>,
}

impl BlockMap {
    /// The map of the elements `elems` (node lists) on `pattern`; `first[n]` is the first
    /// free equation among node n's translations ([`PRESCRIBED`] if none).
    pub fn build(pattern: &Pattern, first: &[usize], elems: &[&[usize]]) -> BlockMap {
        let mut ptr = Vec::with_capacity(elems.len() + 1);
        ptr.push(0);
        for nodes in elems {
            ptr.push(ptr.last().unwrap() + nodes.len() * nodes.len());
        }
        let off = elems
            .par_iter()
            .flat_map_iter(|nodes| {
                nodes.iter().flat_map(move |&b| {
                    nodes.iter().map(move |&a| {
                        let (r0, c0) = (first[a], first[b]);
                        if r0 == PRESCRIBED || c0 == PRESCRIBED {
                            return NO_BLOCK;
                        }
                        pattern.find(r0, c0).map_or(NO_BLOCK, |p| {
                            u32::try_from(p - pattern.colptr[c0]).expect("column of < 2³² rows")
                        })
                    })
                })
            })
            .collect();
        BlockMap { ptr, off }
    }

    /// The offsets of element e's node pairs (see the type's documentation).
    pub fn element(&self, e: usize) -> &[u32] {
        &self.off[self.ptr[e]..self.ptr[e + 1]]
    }
}

/// Greedy colouring of elements (given by their node lists) such that elements of one
/// colour share no node. Returns the element indices grouped by colour.
pub fn colour(num_nodes: usize, elems: &[&[usize]]) -> Vec<Vec<usize>> {
    let mut node_elems: Vec<Vec<usize>> = vec![Vec::new(); num_nodes];
    for (e, nodes) in elems.iter().enumerate() {
        for &n in nodes.iter() {
            node_elems[n].push(e);
        }
    }
    let mut colour_of = vec![usize::MAX; elems.len()];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut used: Vec<usize> = Vec::new(); // used[c] == e marks colour c taken for element e
    for (e, nodes) in elems.iter().enumerate() {
        for &n in nodes.iter() {
            for &o in &node_elems[n] {
                let c = colour_of[o];
                if c != usize::MAX {
                    used[c] = e;
                }
            }
        }
        let c = (0..groups.len())
            .find(|&c| used[c] != e)
            .unwrap_or_else(|| {
                groups.push(Vec::new());
                used.push(usize::MAX);
                groups.len() - 1
            });
        colour_of[e] = c;
        groups[c].push(e);
    }
    groups
}

/// A slice shared between rayon workers that write provably disjoint entries.
#[derive(Clone, Copy)]
pub struct SharedMut {
    ptr: *mut f64,
    len: usize,
}

// SAFETY: used only within one colour, whose elements touch disjoint entries.
unsafe impl Send for SharedMut {}
unsafe impl Sync for SharedMut {}

impl SharedMut {
    pub fn new(s: &mut [f64]) -> Self {
        SharedMut {
            ptr: s.as_mut_ptr(),
            len: s.len(),
        }
    }

    /// Adds `v` at `i`.
    ///
    /// # Safety
    /// No other thread may access index `i` concurrently.
    #[inline]
    pub unsafe fn add(&self, i: usize, v: f64) {
        assert!(i < self.len);
        // SAFETY: bounds checked above; exclusivity guaranteed by the caller.
        unsafe { *self.ptr.add(i) += v }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GROUPS: [&[usize]; 3] = [&[0, 1, 2], &[1, 2, 3], &[4]];

    /// 5 nodes × 3 DOFs, node 3's second DOF prescribed; the pattern of [`GROUPS`].
    fn sample() -> (Vec<usize>, Pattern) {
        let mut eq = Vec::new();
        let mut k = 0;
        for g in 0..15 {
            if g == 10 {
                eq.push(PRESCRIBED);
            } else {
                eq.push(k);
                k += 1;
            }
        }
        let p = Pattern::build(&eq, |n| 3 * n..3 * n + 3, 5, GROUPS.iter().copied());
        (eq, p)
    }

    /// Two hex-like groups sharing nodes 1 and 2; node 3 prescribed in DOF 2.
    #[test]
    fn pattern_and_colouring() {
        let (_, p) = sample();
        let groups = GROUPS.to_vec();
        assert_eq!(p.n, 14);
        // column of equation 0 (node 0): rows of nodes 0, 1, 2.
        assert_eq!(
            &p.rowidx[p.colptr[0]..p.colptr[1]],
            &(0..9).collect::<Vec<_>>()[..]
        );
        assert!(p.find(9, 3).is_some() && p.find(9, 0).is_none());
        let t = p.transpose_positions();
        for c in 0..p.n {
            let cols = p.colptr[c]..p.colptr[c + 1];
            for (&tq, &r) in t[cols.clone()].iter().zip(&p.rowidx[cols]) {
                assert_eq!(p.rowidx[tq], c);
                assert_eq!(Some(tq), p.find(c, r));
            }
        }
        // the pattern is structurally symmetric
        for c in 0..p.n {
            for &r in &p.rowidx[p.colptr[c]..p.colptr[c + 1]] {
                assert!(p.find(c, r).is_some());
            }
        }
        let cols = colour(5, &groups);
        assert_eq!(cols, vec![vec![0, 2], vec![1]]);
    }

    /// The hinted search and the element block map locate what the plain search does, in
    /// any visiting order (rows up and down, entries outside the pattern, column jumps).
    #[test]
    fn find_near_and_block_map_agree_with_find() {
        let (eq, p) = sample();
        let mut hint = Hint::default();
        for c in (0..p.n).chain((0..p.n).rev()) {
            for r in (0..p.n).rev().chain(0..p.n).chain([5, 1, 9, 2, 13, 0]) {
                assert_eq!(p.find_near(r, c, &mut hint), p.find(r, c), "({r}, {c})");
            }
        }
        let first: Vec<usize> = (0..5)
            .map(|n| {
                (3 * n..3 * n + 3)
                    .map(|g| eq[g])
                    .find(|&e| e != PRESCRIBED)
                    .unwrap()
            })
            .collect();
        let map = BlockMap::build(&p, &first, &GROUPS);
        for (e, nodes) in GROUPS.iter().enumerate() {
            let offs = map.element(e);
            assert_eq!(offs.len(), nodes.len() * nodes.len());
            for (b, &nb) in nodes.iter().enumerate() {
                for (a, &na) in nodes.iter().enumerate() {
                    let (r0, c0) = (first[na], first[nb]);
                    let at = p.find(r0, c0).unwrap() - p.colptr[c0];
                    assert_eq!(offs[b * nodes.len() + a] as usize, at);
                }
            }
        }
    }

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
