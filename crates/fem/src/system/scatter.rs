//! Scatter into the Newton system: element vectors and blocks into the residual and the
//! value array (through the block map, no search), and the contributions' entries by global
//! DOF ([`Target`]). A K entry (row, col) is dropped on a prescribed row and moved to the
//! right-hand side as −K_fp Δu_p on a prescribed column (first iteration only).

use super::System;
use super::element_part::Undo;
use crate::element::solid::MAX_DOF;
use crate::sparse::{Hint, NO_BLOCK, PRESCRIBED, Pattern, SharedMut};

/// The arrays the element workers write: f_int and f_ext by global DOF, the right-hand side
/// by equation and the values of the pattern.
pub(super) struct ElementTargets {
    pub fint: SharedMut,
    pub fext: SharedMut,
    pub rhs: SharedMut,
    pub values: SharedMut,
}

impl System<'_> {
    /// Adds element e's internal force `fe`, pressure load `fp` and tangent `ke` (row-major
    /// nd × nd) to `t`.
    ///
    /// # Safety
    /// No other thread may write the rows of e's DOFs or e's matrix entries meanwhile.
    #[allow(clippy::too_many_arguments)] // the scatter sources of one element
    pub(super) unsafe fn scatter(
        &self,
        e: usize,
        nd: usize,
        fe: &[f64],
        fp: &[f64],
        ke: Option<&[f64]>,
        dup: Option<&[f64]>,
        t: &ElementTargets,
    ) {
        let nodes = &self.model.elements[e].nodes;
        let nn = nd / 3;
        // The element's global DOFs, their equations and each node's first free row.
        let mut eqs = [PRESCRIBED; MAX_DOF];
        let mut r0 = [PRESCRIBED; MAX_DOF / 3];
        for (a, &n) in nodes.iter().enumerate() {
            let g = self.dofs.node(n).start;
            for i in 0..3 {
                // SAFETY (all `add`s): exclusive by the caller's contract.
                unsafe {
                    t.fint.add(g + i, fe[3 * a + i]);
                    t.fext.add(g + i, fp[3 * a + i]);
                }
                eqs[3 * a + i] = self.eq[g + i];
            }
            r0[a] = self.first[n];
        }
        let Some(ke) = ke else { return };
        let offs = self.blocks.element(e);
        for b in 0..nn {
            for k in 0..3 {
                let col = 3 * b + k;
                let ec = eqs[col];
                if ec == PRESCRIBED {
                    // Prescribed column: −K_fp Δu_p into the right-hand side.
                    let gc = self.dofs.node(nodes[b]).start + k;
                    if let Some(d) = dup.filter(|d| d[gc] != 0.0) {
                        for (i, &er) in eqs[..nd].iter().enumerate() {
                            if er != PRESCRIBED {
                                unsafe { t.rhs.add(er, -ke[i * nd + col] * d[gc]) };
                            }
                        }
                    }
                    continue;
                }
                let start = self.pattern.colptr[ec];
                for a in 0..nn {
                    // Node a's free rows start at `off` in every free column of node b.
                    let off = offs[b * nn + a];
                    if off == NO_BLOCK {
                        continue;
                    }
                    let base = start + off as usize;
                    for i in 3 * a..3 * a + 3 {
                        if eqs[i] != PRESCRIBED {
                            let p = base + (eqs[i] - r0[a]);
                            unsafe { t.values.add(p, ke[i * nd + col]) };
                        }
                    }
                }
            }
        }
    }
}

/// The matrix side of the system for entries given by global DOF: the contributions' tangent
/// (through [`crate::contribution::Sink`]) and the moment load stiffness.
pub(crate) struct Target<'a> {
    eq: &'a [usize],
    pattern: &'a Pattern,
    dup: Option<&'a [f64]>,
    rhs: &'a mut [f64],
    values: &'a mut [f64],
    hint: Hint,
    /// A block's free rows (equation, index in the block), sorted by equation.
    rows: Vec<(usize, usize)>,
    /// Where each entry's value is logged before its first addition, so that the element
    /// loop's values can be restored ([`super::element_part`]).
    log: &'a mut Undo,
}

impl<'a> Target<'a> {
    pub(super) fn new(
        eq: &'a [usize],
        pattern: &'a Pattern,
        dup: Option<&'a [f64]>,
        rhs: &'a mut [f64],
        values: &'a mut [f64],
        log: &'a mut Undo,
    ) -> Self {
        Target {
            eq,
            pattern,
            dup,
            rhs,
            values,
            hint: Hint::default(),
            rows: Vec::new(),
            log,
        }
    }

    /// values[p] += v, logged.
    fn add_at(&mut self, p: usize, v: f64) {
        self.log.log(p, self.values);
        self.values[p] += v;
    }

    /// K[row, col] += v (global DOFs); false if the entry is outside the pattern. Searched
    /// from the last entry found (a node's rows are consecutive).
    pub fn add(&mut self, row: usize, col: usize, v: f64) -> bool {
        let (er, ec) = (self.eq[row], self.eq[col]);
        if er == PRESCRIBED {
            return true;
        }
        if ec == PRESCRIBED {
            if let Some(d) = self.dup {
                self.rhs[er] -= v * d[col];
            }
            return true;
        }
        match self.pattern.find_near(er, ec, &mut self.hint) {
            Some(p) => {
                self.add_at(p, v);
                true
            }
            None => false,
        }
    }

    /// K[rows[i], cols[j]] += k[i·n + j] for the dense row-major block `k`, n = `cols.len()`;
    /// returns the first entry outside the pattern, if any. The same sums as [`Target::add`]
    /// entry by entry, column by column: the block's free rows are sorted by equation once,
    /// and each column's positions are then found in one forward sweep of its rows
    /// ([`seek`]).
    pub fn add_block(
        &mut self,
        rows: &[usize],
        cols: &[usize],
        k: &[f64],
    ) -> Option<(usize, usize)> {
        let n = cols.len();
        self.rows.clear();
        self.rows.extend(
            rows.iter()
                .enumerate()
                .filter_map(|(i, &d)| (self.eq[d] != PRESCRIBED).then_some((self.eq[d], i))),
        );
        // Stable: equal rows keep their order in the block, hence their order of summation.
        self.rows.sort_by_key(|&(er, _)| er);
        let mut missed = None;
        for (j, &dj) in cols.iter().enumerate() {
            let ec = self.eq[dj];
            if ec == PRESCRIBED {
                if let Some(d) = self.dup {
                    for &(er, i) in &self.rows {
                        self.rhs[er] -= k[i * n + j] * d[dj];
                    }
                }
                continue;
            }
            let (start, end) = (self.pattern.colptr[ec], self.pattern.colptr[ec + 1]);
            let col = &self.pattern.rowidx[start..end];
            let mut at = 0;
            for &(er, i) in &self.rows {
                at = seek(col, at, er);
                if col.get(at) == Some(&er) {
                    let p = start + at;
                    self.log.log(p, self.values);
                    self.values[p] += k[i * n + j];
                } else if missed.is_none() {
                    missed = Some((rows[i], dj));
                }
            }
        }
        missed
    }
}

/// The first index i ≥ `from` with `col[i]` ≥ `row` (`col.len()` if none), for sorted `col`
/// whose entries before `from` are < `row`: an exponential (galloping) search forward from
/// `from`, then a binary search inside the last step (Bentley & Yao 1976), so that a row
/// close to the previous one costs a few probes of the cache lines already loaded.
fn seek(col: &[usize], mut from: usize, row: usize) -> usize {
    let (mut hi, mut step) = (from, 1);
    while hi < col.len() && col[hi] < row {
        from = hi + 1;
        hi += step;
        step *= 2;
    }
    from + col[from..hi.min(col.len())].partition_point(|&r| r < row)
}

#[cfg(test)]
mod tests {
    use super::{Target, Undo, seek};
    use crate::sparse::{PRESCRIBED, Pattern};

    /// A rectangular block (rows of one node over the columns of four, one DOF prescribed)
    /// gives the bits of the same block padded with zero rows to a square one, and of the
    /// entries added one by one (on values that start non-zero, with a Δu_p).
    #[test]
    fn rectangular_block_matches_padded_block_and_entries() {
        let eq: Vec<usize> = (0..12)
            .scan(0, |k, g| {
                Some(if g == 4 {
                    PRESCRIBED
                } else {
                    *k += 1;
                    *k - 1
                })
            })
            .collect();
        let nodes = [0, 1, 2, 3];
        let pattern = Pattern::build(&eq, |n| 3 * n..3 * n + 3, 4, std::iter::once(&nodes[..]));
        let dup: Vec<f64> = (0..12).map(|g| if g == 4 { 0.3 } else { 0.0 }).collect();
        // Rows: node 2's DOFs; columns: all DOFs in a scrambled order.
        let rows = [6, 7, 8];
        let cols = [9, 3, 0, 6, 1, 7, 4, 8, 2, 10, 5, 11];
        let k: Vec<f64> = (0..36).map(|i| (i as f64 * 0.37).sin() / 3.0).collect();
        let start: Vec<f64> = (0..pattern.nnz()).map(|p| 1.0 / (p as f64 + 7.0)).collect();
        let run = |f: &dyn Fn(&mut Target)| {
            let (mut rhs, mut values, mut log) = (vec![0.1; 11], start.clone(), Undo::default());
            let mut t = Target::new(&eq, &pattern, Some(&dup), &mut rhs, &mut values, &mut log);
            f(&mut t);
            (rhs, values)
        };
        let rect = run(&|t| assert_eq!(t.add_block(&rows, &cols, &k), None));
        let padded = run(&|t| {
            let mut kp = vec![0.0; 144];
            for (i, &r) in rows.iter().enumerate() {
                let pos = cols.iter().position(|&c| c == r).unwrap();
                kp[pos * 12..pos * 12 + 12].copy_from_slice(&k[i * 12..i * 12 + 12]);
            }
            assert_eq!(t.add_block(&cols, &cols, &kp), None);
        });
        let entries = run(&|t| {
            for (j, &c) in cols.iter().enumerate() {
                for (i, &r) in rows.iter().enumerate() {
                    assert!(t.add(r, c, k[i * 12 + j]));
                }
            }
        });
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for other in [&padded, &entries] {
            assert_eq!(bits(&rect.0), bits(&other.0));
            assert_eq!(bits(&rect.1), bits(&other.1));
        }
        assert_ne!(bits(&rect.1), bits(&start));
    }

    /// Galloping finds what a binary search over the whole tail finds, from any start.
    #[test]
    fn seek_matches_partition_point() {
        let col: Vec<usize> = (0..200).map(|i| 3 * i + i % 3).collect();
        for row in 0..650 {
            let want = col.partition_point(|&r| r < row);
            for from in 0..=want {
                assert_eq!(seek(&col, from, row), want, "row {row} from {from}");
            }
        }
    }
}
