//! The sparsity pattern of the system and its rebuilds: the elements' blocks, every node
//! group the contributions declared since the last [`System::constrain`] and their candidate
//! groups, so that a coupling met before keeps the pattern and its symbolic factorisation.

use super::System;
use crate::contribution::Contribution;
use crate::dofs::DofMap;
use crate::sparse::{BlockMap, PRESCRIBED, Pattern, SubPattern};

impl System<'_> {
    /// Called when a contribution's connectivity changed: rebuilds the sparsity pattern if
    /// the contributions now couple two nodes the pattern does not; returns whether it
    /// changed (an unchanged pattern keeps its symbolic factorisation).
    ///
    /// The pattern is kept a superset: the elements' blocks, every node group the
    /// contributions declared since the last [`System::constrain`] and their candidate
    /// groups ([`Contribution::candidate_connectivity`]). The entries no term fills are
    /// stored zeros, which cost only fill in the factor; a coupling that is already in the
    /// pattern needs no new pattern and no new analysis.
    pub fn rebuild_pattern(&mut self, contribs: &[Box<dyn Contribution>]) -> bool {
        let groups = self.node_groups(contribs, |c, d, g| c.connectivity(d, g));
        if groups.iter().all(|g| self.covers(g)) {
            return false;
        }
        self.build_pattern(groups, contribs, false)
    }

    /// The contributions' DOF groups (by `list`) as sorted node groups.
    pub(super) fn node_groups(
        &self,
        contribs: &[Box<dyn Contribution>],
        mut list: impl FnMut(&dyn Contribution, &DofMap, &mut Vec<Vec<usize>>),
    ) -> Vec<Vec<usize>> {
        let mut groups = Vec::new();
        for c in contribs {
            let mut dof_groups = Vec::new();
            list(c.as_ref(), &self.dofs, &mut dof_groups);
            for g in dof_groups {
                let mut nodes: Vec<usize> = g.iter().map(|&d| self.dofs.owner(d).0).collect();
                nodes.sort_unstable();
                nodes.dedup();
                groups.push(nodes);
            }
        }
        groups
    }

    /// True if the pattern holds the blocks of every node pair of `group`.
    fn covers(&self, group: &[usize]) -> bool {
        let first = |n: usize| {
            self.dofs
                .node(n)
                .map(|g| self.eq[g])
                .find(|&e| e != PRESCRIBED)
        };
        let free: Vec<usize> = group.iter().filter_map(|&n| first(n)).collect();
        free.iter()
            .all(|&c| free.iter().all(|&r| self.pattern.find(r, c).is_some()))
    }

    /// Adds the contributions' current node groups `now` to `coupled` and builds the pattern
    /// of the elements, `coupled` and the candidate groups; returns whether it changed. The
    /// block map follows a changed pattern (and new equations: `renumbered`).
    pub(super) fn build_pattern(
        &mut self,
        now: Vec<Vec<usize>>,
        contribs: &[Box<dyn Contribution>],
        renumbered: bool,
    ) -> bool {
        self.coupled.extend(now);
        self.coupled.sort_unstable();
        self.coupled.dedup();
        let candidates = self.node_groups(contribs, |c, d, g| c.candidate_connectivity(d, g));
        let elems = self.model.elements.iter().map(|e| &e.nodes[..]);
        let extra = self.coupled.iter().chain(&candidates).map(|g| &g[..]);
        let pattern = Pattern::build(
            &self.eq,
            |n| self.dofs.node(n),
            self.dofs.num_nodes(),
            elems.chain(extra),
        );
        let changed = pattern != self.pattern;
        if changed || renumbered {
            self.precond = self.preconditioner_pattern(&pattern, contribs);
            self.pattern = pattern;
            let lists: Vec<&[usize]> = self.model.elements.iter().map(|e| &e.nodes[..]).collect();
            self.blocks = BlockMap::build(&self.pattern, &self.first, &lists);
            self.generation += 1;
        }
        changed
    }

    /// The part of `pattern` the preconditioner keeps: the elements' blocks and each
    /// contribution's [`Contribution::preconditioner_connectivity`] (all its current and
    /// candidate couplings where it gives none); `None` if that is all of `pattern`.
    fn preconditioner_pattern(
        &self,
        pattern: &Pattern,
        contribs: &[Box<dyn Contribution>],
    ) -> Option<SubPattern> {
        let mut reduced = false;
        let groups = self.node_groups(contribs, |c, d, g| {
            if c.preconditioner_connectivity(d, g) {
                reduced = true;
            } else {
                c.connectivity(d, g);
                c.candidate_connectivity(d, g);
            }
        });
        if !reduced {
            return None;
        }
        let elems = self.model.elements.iter().map(|e| &e.nodes[..]);
        let sub = Pattern::build(
            &self.eq,
            |n| self.dofs.node(n),
            self.dofs.num_nodes(),
            elems.chain(groups.iter().map(|g| &g[..])),
        );
        SubPattern::of(pattern, sub)
    }
}
