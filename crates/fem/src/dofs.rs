//! The degree-of-freedom map: which global unknowns belong to which node.
//!
//! Every node used by a solid element carries the three translations (Abaqus DOFs 1–3).
//! A [`Contribution`](crate::Contribution) may ask for more on a node (e.g. the three
//! rotations 4–6 of a rigid-body reference node) or for DOFs on a node that no element uses.
//! Nodes nobody uses carry no DOF. The global DOF vector is node-major: the DOFs of node `n`
//! are `first(n) .. first(n) + count(n)`, in Abaqus order (1, 2, 3[, 4, 5, 6]).

use std::ops::Range;

/// Node → global DOF numbering (built once per analysis).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DofMap {
    first: Vec<usize>,
    count: Vec<u8>,
    total: usize,
}

impl DofMap {
    /// Numbers the DOFs from the per-node counts (0, 3 or 6).
    pub fn new(count: Vec<u8>) -> Self {
        let mut first = Vec::with_capacity(count.len());
        let mut total = 0;
        for &c in &count {
            first.push(total);
            total += c as usize;
        }
        DofMap {
            first,
            count,
            total,
        }
    }

    /// Total number of DOFs.
    pub fn len(&self) -> usize {
        self.total
    }

    /// True if no node carries a DOF.
    pub fn is_empty(&self) -> bool {
        self.total == 0
    }

    /// Number of nodes in the map (= nodes of the model).
    pub fn num_nodes(&self) -> usize {
        self.count.len()
    }

    /// Number of DOFs of node `n` (0, 3 or 6).
    pub fn count(&self, n: usize) -> usize {
        self.count[n] as usize
    }

    /// Global DOFs of node `n`.
    pub fn node(&self, n: usize) -> Range<usize> {
        self.first[n]..self.first[n] + self.count[n] as usize
    }

    /// Global index of Abaqus DOF `dof` (1-based, 1..=6) of node `n`, if the node has it.
    pub fn dof(&self, n: usize, dof: u8) -> Option<usize> {
        let d = (dof as usize).checked_sub(1)?;
        (d < self.count(n)).then(|| self.first[n] + d)
    }

    /// The node owning global DOF `g` and its Abaqus number (1-based).
    pub fn owner(&self, g: usize) -> (usize, u8) {
        let n = self.first.partition_point(|&f| f <= g) - 1;
        // Nodes with zero DOFs share `first` with the next node: step forward to the owner.
        let n = (n..self.count.len())
            .find(|&m| self.node(m).contains(&g))
            .unwrap_or(n);
        (n, (g - self.first[n] + 1) as u8)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbering_with_unused_and_six_dof_nodes() {
        let m = DofMap::new(vec![3, 0, 6, 3]);
        assert_eq!(m.len(), 12);
        assert_eq!(m.node(2), 3..9);
        assert_eq!(m.dof(2, 4), Some(6));
        assert_eq!(m.dof(0, 4), None);
        assert_eq!(m.dof(1, 1), None);
        assert_eq!(m.owner(6), (2, 4));
        assert_eq!(m.owner(3), (2, 1));
        assert_eq!(m.owner(11), (3, 3));
    }
}
