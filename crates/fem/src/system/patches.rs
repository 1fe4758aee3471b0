//! Element patches for the parallel assembly: compact groups of neighbouring elements,
//! coloured so that no two patches of one colour share a node.
//!
//! Colouring single elements (Farhat & Crivelli 1989) makes the elements of one colour
//! pairwise node-disjoint, so consecutive elements of a colour never write the same matrix
//! columns: every element's scatter then misses the cache on all its ~200 lines of the
//! value array. Grouping the elements into patches first — grown breadth-first through shared
//! nodes, so that a patch is a compact blob whose interior nodes belong to up to 8 of its own
//! elements — and colouring the patches keeps the race-freedom (a worker runs its patch's
//! elements one after another) while the elements of a patch reuse each other's columns in
//! cache. On the 50 k indenter deck: 10 colours of 1–82 patches (8 colours of ~1600 single
//! elements before).

use crate::sparse::colour;
use std::collections::VecDeque;
use std::ops::Range;

/// Elements per patch: large enough that a patch's interior nodes are shared by its own
/// elements, small enough that a colour holds many patches for the workers to share.
pub(super) const PATCH_SIZE: usize = 32;

/// Patches of elements and their colours.
#[derive(Debug, Default)]
pub(super) struct Patches {
    /// The elements of patch p: `elems[ptr[p]..ptr[p + 1]]`, in breadth-first order.
    ptr: Vec<usize>,
    elems: Vec<usize>,
    /// The patches of each colour.
    pub colours: Vec<Vec<usize>>,
}

impl Patches {
    /// Grows patches of up to `size` elements breadth-first through shared nodes (seeds in
    /// element order) and colours them greedily by shared nodes.
    pub fn build(num_nodes: usize, elems: &[&[usize]], size: usize) -> Patches {
        let mut node_elems: Vec<Vec<usize>> = vec![Vec::new(); num_nodes];
        for (e, nodes) in elems.iter().enumerate() {
            for &n in nodes.iter() {
                node_elems[n].push(e);
            }
        }
        let (mut ptr, mut order) = (vec![0], Vec::with_capacity(elems.len()));
        let mut taken = vec![false; elems.len()];
        let mut queue = VecDeque::new();
        for seed in 0..elems.len() {
            if taken[seed] {
                continue;
            }
            let start = order.len();
            queue.clear();
            queue.push_back(seed);
            while let Some(e) = queue.pop_front() {
                if taken[e] {
                    continue;
                }
                taken[e] = true;
                order.push(e);
                if order.len() - start == size {
                    break;
                }
                for &n in elems[e].iter() {
                    queue.extend(node_elems[n].iter().filter(|&&o| !taken[o]));
                }
            }
            ptr.push(order.len());
        }
        let nodes: Vec<Vec<usize>> = ptr
            .windows(2)
            .map(|w| {
                let mut n: Vec<usize> = order[w[0]..w[1]]
                    .iter()
                    .flat_map(|&e| elems[e].iter().copied())
                    .collect();
                n.sort_unstable();
                n.dedup();
                n
            })
            .collect();
        let lists: Vec<&[usize]> = nodes.iter().map(|n| &n[..]).collect();
        Patches {
            colours: colour(num_nodes, &lists),
            ptr,
            elems: order,
        }
    }

    /// The elements of patch `p`.
    pub fn elements(&self, p: usize) -> &[usize] {
        &self.elems[self.range(p)]
    }

    fn range(&self, p: usize) -> Range<usize> {
        self.ptr[p]..self.ptr[p + 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hex-like elements of a structured nx × ny × nz grid (nodes (i, j, k) ↦ i + (nx+1)(j +
    /// (ny+1)k)).
    fn grid(nx: usize, ny: usize, nz: usize) -> (usize, Vec<Vec<usize>>) {
        let id = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
        let mut elems = Vec::new();
        for k in 0..nz {
            for j in 0..ny {
                for i in 0..nx {
                    let mut e = Vec::new();
                    for (di, dj, dk) in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)] {
                        e.push(id(i + di, j + dj, k + dk));
                    }
                    for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                        e.push(id(i + di, j + dj, k + 1));
                    }
                    elems.push(e);
                }
            }
        }
        ((nx + 1) * (ny + 1) * (nz + 1), elems)
    }

    /// Every element is in exactly one patch, patches hold at most `size` elements, and two
    /// patches of one colour share no node (so their scatters cannot race).
    #[test]
    fn patches_partition_and_colours_are_node_disjoint() {
        let (nn, elems) = grid(13, 11, 4);
        let lists: Vec<&[usize]> = elems.iter().map(|e| &e[..]).collect();
        let p = Patches::build(nn, &lists, 8);
        let mut seen = vec![0; elems.len()];
        for colour in &p.colours {
            let mut owner = vec![usize::MAX; nn];
            for &q in colour {
                assert!(p.elements(q).len() <= 8);
                for &e in p.elements(q) {
                    seen[e] += 1;
                    for &n in &elems[e] {
                        assert!(
                            owner[n] == usize::MAX || owner[n] == q,
                            "node {n} in two patches"
                        );
                        owner[n] = q;
                    }
                }
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
        // Breadth-first growth gives compact patches: far fewer colours than patches.
        let patches: usize = p.colours.iter().map(Vec::len).sum();
        assert!(p.colours.len() < 16 && patches > 4 * p.colours.len());
    }
}
