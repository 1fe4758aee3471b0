//! Which DOFs a pair's points couple: the slave point owners, their nodes, and the DOF groups
//! each owner and master facet add to the system's sparsity pattern and to the
//! preconditioner's.

use super::{ContactPair, MasterSide, SlaveSide};
use seatlab_fem::DofMap;

impl ContactPair {
    /// Number of slave point owners (facets, or nodes of a node slave).
    pub(crate) fn owners(&self) -> usize {
        match &self.slave {
            SlaveSide::Facets(f) => f.len(),
            SlaveSide::Nodes(n) => n.len(),
        }
    }

    /// The slave nodes of point owner `owner` (a facet's nodes, or the node itself).
    pub(crate) fn slave_nodes(&self, owner: usize) -> &[usize] {
        match &self.slave {
            SlaveSide::Facets(f) => f[owner].nodes(),
            SlaveSide::Nodes(n) => std::slice::from_ref(&n[owner]),
        }
    }

    /// The DOFs slave owner `sf` and master facet `mf` (0 for a rigid master) couple.
    pub(crate) fn coupling_group(&self, dofs: &DofMap, sf: usize, mf: usize) -> Vec<usize> {
        let mut g: Vec<usize> = Vec::new();
        for n in self.coupled_nodes(sf) {
            g.extend(dofs.node(n));
        }
        match &self.master {
            MasterSide::Facets(f) => f[mf].nodes().iter().for_each(|&n| g.extend(dofs.node(n))),
            MasterSide::Rigid { ref_node, .. } => g.extend(dofs.node(*ref_node)),
        }
        g
    }

    /// The preconditioner's part of [`ContactPair::coupling_group`]: the owner's own slave
    /// nodes with the master side, without the other nodes of a node slave's area ring
    /// (the area derivative's couplings, ∂A/∂x: weak, and on a surface they couple each
    /// node to its 5 × 5 neighbourhood — a quarter of the 50 k indenter's factor).
    pub(crate) fn core_group(&self, dofs: &DofMap, sf: usize, mf: usize) -> Vec<usize> {
        let mut g: Vec<usize> = Vec::new();
        for &n in self.slave_nodes(sf) {
            g.extend(dofs.node(n));
        }
        match &self.master {
            MasterSide::Facets(f) => f[mf].nodes().iter().for_each(|&n| g.extend(dofs.node(n))),
            MasterSide::Rigid { ref_node, .. } => g.extend(dofs.node(*ref_node)),
        }
        g
    }

    /// Slave nodes coupled to point owner `owner`: its own, and for a node slave with
    /// current areas the nodes of its facets.
    pub(crate) fn coupled_nodes(&self, owner: usize) -> Vec<usize> {
        match (&self.slave, &self.node_areas) {
            (SlaveSide::Nodes(_), Some(a)) => a.nodes_of(owner).to_vec(),
            _ => self.slave_nodes(owner).to_vec(),
        }
    }
}
