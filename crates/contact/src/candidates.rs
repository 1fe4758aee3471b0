//! Candidate couplings of a contact pair, declared to the sparsity pattern ahead of contact
//! ([`seatlab_fem::Contribution::candidate_connectivity`]) so that the pattern (and its
//! symbolic factorisation) survives the contact front's advance:
//! - rigid master: every slave owner. Its block couples the owner's nodes to the reference
//!   node whichever facet it touches, so the whole surface costs the reference node's rows
//!   in L only (the ordering numbers so dense a node last: `seatlab_fem`'s
//!   `cholesky::nested_dissection`): one pattern for the step. On the 50 k indenter deck
//!   symbolic analyses 17 → 1, factor memory down, wall 44.2 → 39.7 s (session 8). Without
//!   the ordering's rule METIS eliminated the hub early and the extra fill cost more than the
//!   analyses saved (session 5).
//! - facet master: the couples (slave owner, master facet) within [`CANDIDATE_RINGS`] rings
//!   of slave neighbours around those paired so far; every possible couple would fill the
//!   factor with couplings between foam nodes that never come.

use crate::pair::{ContactPair, MasterSide};
use seatlab_fem::DofMap;
use std::collections::{BTreeSet, HashMap};

/// Rings of neighbouring slave owners declared around the paired ones (facet masters). On
/// the 50 k indenter deck before rigid masters declared every owner: 24 symbolic analyses
/// with none, 22 with one ring, 17 with two (ind32: 22, 17, 11; three rings 8), the same
/// increments, iterations and force.
pub(crate) const CANDIDATE_RINGS: usize = 2;

impl ContactPair {
    /// The candidate couples (slave owner, master facet; see the module documentation): a
    /// rigid master's block does not depend on the facet, so every owner with facet 0.
    pub(crate) fn candidate_couples(&self) -> Vec<(usize, usize)> {
        if let MasterSide::Rigid { .. } = self.master {
            return (0..self.owners()).map(|o| (o, 0)).collect();
        }
        rings(&self.pattern, &self.owner_neighbours(), CANDIDATE_RINGS)
            .into_iter()
            .collect()
    }

    /// The DOF groups of the candidate couples.
    pub(crate) fn candidate_groups(&self, dofs: &DofMap, groups: &mut Vec<Vec<usize>>) {
        groups.extend(
            self.candidate_couples()
                .into_iter()
                .map(|(o, mf)| self.coupling_group(dofs, o, mf)),
        );
    }

    /// For each slave owner, the other owners whose slave nodes it couples to (a node
    /// slave's area ring) or shares a node with (facet slaves).
    fn owner_neighbours(&self) -> Vec<Vec<usize>> {
        let mut of_node: HashMap<usize, Vec<usize>> = HashMap::new();
        for o in 0..self.owners() {
            for &n in self.slave_nodes(o) {
                of_node.entry(n).or_default().push(o);
            }
        }
        (0..self.owners())
            .map(|o| {
                let mut v: Vec<usize> = self
                    .coupled_nodes(o)
                    .iter()
                    .flat_map(|n| of_node.get(n).into_iter().flatten().copied())
                    .filter(|&m| m != o)
                    .collect();
                v.sort_unstable();
                v.dedup();
                v
            })
            .collect()
    }
}

/// The couples (owner, master facet) not in `paired` within `rings` steps of one in it along
/// `neighbours` (the same master facet).
fn rings(
    paired: &BTreeSet<(usize, usize)>,
    neighbours: &[Vec<usize>],
    rings: usize,
) -> BTreeSet<(usize, usize)> {
    let mut found = BTreeSet::new();
    let mut front: Vec<(usize, usize)> = paired.iter().copied().collect();
    for _ in 0..rings {
        let mut next = Vec::new();
        for &(owner, mf) in &front {
            for &o in &neighbours[owner] {
                let c = (o, mf);
                if !paired.contains(&c) && found.insert(c) {
                    next.push(c);
                }
            }
        }
        front = next;
    }
    found
}

#[cfg(test)]
mod tests {
    use super::rings;
    use std::collections::BTreeSet;

    /// Owners on an n × n grid of slave nodes, neighbours the 8 around (a node's area ring
    /// on a quad surface): around one paired interior owner, r rings hold (2r + 1)² − 1
    /// owners, each couple keeps its master facet, and paired owners are never candidates.
    #[test]
    fn rings_grow_by_square_shells() {
        let n = 9_i64;
        let id = |i: i64, j: i64| (i * n + j) as usize;
        let neighbours: Vec<Vec<usize>> = (0..n * n)
            .map(|k| {
                let (i, j) = (k / n, k % n);
                let mut v = Vec::new();
                for (di, dj) in (-1..=1).flat_map(|a| (-1..=1).map(move |b| (a, b))) {
                    let (p, q) = (i + di, j + dj);
                    if (di, dj) != (0, 0) && (0..n).contains(&p) && (0..n).contains(&q) {
                        v.push(id(p, q));
                    }
                }
                v
            })
            .collect();
        let centre = BTreeSet::from([(id(4, 4), 7)]);
        for r in 0..=3 {
            let found = rings(&centre, &neighbours, r);
            assert_eq!(found.len(), (2 * r + 1) * (2 * r + 1) - 1, "{r} rings");
            assert!(found.iter().all(|&(o, mf)| mf == 7 && o != id(4, 4)));
        }
        // Two paired neighbours: the candidates around both, not the paired ones.
        let two = BTreeSet::from([(id(4, 4), 0), (id(4, 5), 0)]);
        let found = rings(&two, &neighbours, 1);
        assert_eq!(found.len(), 3 * 4 - 2);
        assert!(!found.contains(&(id(4, 5), 0)));
    }
}
