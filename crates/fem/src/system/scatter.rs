//! Scatter into the Newton system: element vectors and blocks into the residual and the
//! value array (through the block map, no search), and the contributions' entries by global
//! DOF ([`Target`]). A K entry (row, col) is dropped on a prescribed row and moved to the
//! right-hand side as −K_fp Δu_p on a prescribed column (first iteration only).

use super::System;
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
        let gdof = |i: usize| self.dofs.node(nodes[i / 3]).start + i % 3;
        // SAFETY (all `add`s): exclusive by the caller's contract.
        for i in 0..nd {
            unsafe {
                t.fint.add(gdof(i), fe[i]);
                t.fext.add(gdof(i), fp[i]);
            }
        }
        let Some(ke) = ke else { return };
        let nn = nd / 3;
        let offs = self.blocks.element(e);
        for b in 0..nn {
            let gb = self.dofs.node(nodes[b]).start;
            // Prescribed columns: −K_fp Δu_p into the right-hand side.
            if let Some(d) = dup {
                for k in 0..3 {
                    if self.eq[gb + k] == PRESCRIBED && d[gb + k] != 0.0 {
                        for i in 0..nd {
                            let er = self.eq[gdof(i)];
                            if er != PRESCRIBED {
                                unsafe { t.rhs.add(er, -ke[i * nd + 3 * b + k] * d[gb + k]) };
                            }
                        }
                    }
                }
            }
            for a in 0..nn {
                // Node a's free rows start at `off` in every free column of node b.
                let off = offs[b * nn + a];
                if off == NO_BLOCK {
                    continue;
                }
                let ga = self.dofs.node(nodes[a]).start;
                let r0 = self.first[nodes[a]];
                for k in 0..3 {
                    let ec = self.eq[gb + k];
                    if ec == PRESCRIBED {
                        continue;
                    }
                    let base = self.pattern.colptr[ec] + off as usize;
                    for i in 0..3 {
                        let er = self.eq[ga + i];
                        if er != PRESCRIBED {
                            let v = ke[(3 * a + i) * nd + 3 * b + k];
                            unsafe { t.values.add(base + er - r0, v) };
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
}

impl<'a> Target<'a> {
    pub(super) fn new(
        eq: &'a [usize],
        pattern: &'a Pattern,
        dup: Option<&'a [f64]>,
        rhs: &'a mut [f64],
        values: &'a mut [f64],
    ) -> Self {
        Target {
            eq,
            pattern,
            dup,
            rhs,
            values,
            hint: Hint::default(),
            rows: Vec::new(),
        }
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
                self.values[p] += v;
                true
            }
            None => false,
        }
    }

    /// K[dofs[i], dofs[j]] += k[i·n + j] for the dense row-major block `k`, n = `dofs.len()`;
    /// returns the first entry outside the pattern, if any. The same sums as [`Target::add`]
    /// entry by entry, column by column: the block's free rows are sorted by equation once,
    /// and each column's positions are then found in one forward sweep of its rows.
    pub fn add_block(&mut self, dofs: &[usize], k: &[f64]) -> Option<(usize, usize)> {
        let n = dofs.len();
        self.rows.clear();
        self.rows.extend(
            dofs.iter()
                .enumerate()
                .filter_map(|(i, &d)| (self.eq[d] != PRESCRIBED).then_some((self.eq[d], i))),
        );
        // Stable: equal rows keep their order in the block, hence their order of summation.
        self.rows.sort_by_key(|&(er, _)| er);
        let mut missed = None;
        for (j, &dj) in dofs.iter().enumerate() {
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
                if col.get(at) != Some(&er) {
                    at += col[at..].partition_point(|&r| r < er);
                }
                if col.get(at) == Some(&er) {
                    self.values[start + at] += k[i * n + j];
                } else if missed.is_none() {
                    missed = Some((dofs[i], dj));
                }
            }
        }
        missed
    }
}
