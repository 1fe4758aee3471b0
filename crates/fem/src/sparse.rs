//! Sparsity pattern of the Newton system and race-free parallel scatter.
//!
//! Unknowns are the *free* equations: the DOFs not prescribed by a boundary condition,
//! numbered node-major so that the equations of one node are contiguous. The pattern is the
//! full (both triangles) compressed-column structure of K_ff with sorted row indices, built
//! once per topology (elements, contribution connectivity, set of prescribed DOFs). The
//! value positions of the element blocks are found once per pattern ([`BlockMap`]).
//!
//! The parts: this file builds the pattern and finds entries in it; `product` is the
//! parallel product y = A x on it ([`Pattern::mul`]); `colouring` is the element colouring
//! and the shared slice of the race-free parallel scatter ([`colour`], [`SharedMut`]).

mod colouring;
mod product;

pub use colouring::{SharedMut, colour};
pub use product::MUL_SPLIT_FROM;

use rayon::prelude::*;
use std::ops::Range;

/// Equation number of a prescribed DOF.
pub const PRESCRIBED: usize = usize::MAX;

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

/// A pattern whose entries are all entries of a larger one, with the position in the
/// larger one of each of its entries (`positions[k]` for entry k), so that values on the
/// larger pattern can be gathered onto it.
#[derive(Debug)]
pub struct SubPattern {
    pub pattern: Pattern,
    pub positions: Vec<usize>,
}

impl SubPattern {
    /// `sub` as a part of `full`, or `None` if it has an entry `full` lacks or is all of it.
    pub fn of(full: &Pattern, sub: Pattern) -> Option<SubPattern> {
        if sub.n != full.n || sub.nnz() >= full.nnz() {
            return None;
        }
        let mut positions = Vec::with_capacity(sub.nnz());
        for c in 0..sub.n {
            let mut hint = Hint::default();
            for &r in &sub.rowidx[sub.colptr[c]..sub.colptr[c + 1]] {
                positions.push(full.find_near(r, c, &mut hint)?);
            }
        }
        Some(SubPattern {
            pattern: sub,
            positions,
        })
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
}
