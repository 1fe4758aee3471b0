//! Random symmetric positive definite matrices on the pattern of a hexahedral mesh with 3
//! DOFs per node — the structure of the FE stiffness whose factor preconditions GMRES —
//! for the tests of the tree-parallel triangular solve (`tests/trisolve.rs`) and its timing
//! example (`examples/trisolve_time.rs`, which includes this file as a module). Run as a
//! test of its own, it checks that the matrices are what they claim to be.
#![allow(dead_code)] // each includer uses a subset

use seatlab_fem::sparse::{PRESCRIBED, Pattern};

/// A matrix (both triangles) on its pattern.
pub struct Mesh {
    pub pattern: Pattern,
    pub values: Vec<f64>,
    /// The mesh node of each vertex of the pattern's node graph.
    pub vertex_node: Vec<usize>,
}

/// An nx × ny × nz block of 8-node hexes (node (i, j, k) = i + (nx+1)(j + (ny+1) k), DOFs
/// 3n..3n+3). The DOFs of the face k = 0 are prescribed, and so is every DOF g with
/// hash(g) % `drop` == 0 (`drop` = 0: none), which gives nodes of 1–3 equations and so
/// irregular supernodes; the elements of the slab i = `gap` are left out (none if
/// `gap` ≥ nx), which splits the block into two unconnected parts (a forest).
/// Element matrices Σ_{q<6} v_q v_qᵀ + 0.05 I₂₄ with v_q uniform in [−1, 1]²⁴ (`seed`):
/// each is symmetric positive definite, so their assembly K is.
pub fn hex(nx: usize, ny: usize, nz: usize, drop: u64, gap: usize, seed: u64) -> Mesh {
    let node = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
    let nodes = (nx + 1) * (ny + 1) * (nz + 1);
    let mut eq = vec![PRESCRIBED; 3 * nodes];
    let mut next = 0;
    for (g, e) in eq.iter_mut().enumerate() {
        let bottom = g / 3 < (nx + 1) * (ny + 1);
        let hashed = drop > 0 && (g as u64).wrapping_mul(2654435761).is_multiple_of(drop);
        if !bottom && !hashed {
            *e = next;
            next += 1;
        }
    }
    let mut elems = Vec::new();
    for k in 0..nz {
        for j in 0..ny {
            for i in (0..nx).filter(|&i| i != gap) {
                elems.push(vec![
                    node(i, j, k),
                    node(i + 1, j, k),
                    node(i + 1, j + 1, k),
                    node(i, j + 1, k),
                    node(i, j, k + 1),
                    node(i + 1, j, k + 1),
                    node(i + 1, j + 1, k + 1),
                    node(i, j + 1, k + 1),
                ]);
            }
        }
    }
    let pattern = Pattern::build(
        &eq,
        |n| 3 * n..3 * n + 3,
        nodes,
        elems.iter().map(|e| &e[..]),
    );
    let mut values = vec![0.0; pattern.nnz()];
    let mut rnd = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    for e in &elems {
        let dofs: Vec<usize> = e.iter().flat_map(|&n| 3 * n..3 * n + 3).collect();
        let v: Vec<[f64; 24]> = (0..6)
            .map(|_| std::array::from_fn(|_| rnd.uniform()))
            .collect();
        for (a, &ga) in dofs.iter().enumerate() {
            for (b, &gb) in dofs.iter().enumerate() {
                let (r, c) = (eq[ga], eq[gb]);
                if r == PRESCRIBED || c == PRESCRIBED {
                    continue;
                }
                let mut k: f64 = v.iter().map(|q| q[a] * q[b]).sum();
                if a == b {
                    k += 0.05;
                }
                values[pattern.find(r, c).expect("in the pattern")] += k;
            }
        }
    }
    let vertex_node = (0..nodes)
        .filter(|&n| (3 * n..3 * n + 3).any(|g| eq[g] != PRESCRIBED))
        .collect();
    Mesh {
        pattern,
        values,
        vertex_node,
    }
}

/// xorshift64, uniform in [−1, 1).
pub struct Rng(pub u64);

impl Rng {
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// The matrices are symmetric entry by entry, some nodes have fewer than 3 equations, and
/// the gap splits the block: no node with i ≤ gap is coupled to one with i > gap.
#[test]
fn mesh_matrices_are_symmetric_and_the_gap_disconnects() {
    let (nx, gap) = (6, 2);
    let m = hex(nx, 4, 3, 7, gap, 1);
    let p = &m.pattern;
    for (q, &tq) in p.transpose_positions().iter().enumerate() {
        assert_eq!(m.values[q], m.values[tq]);
    }
    assert!(p.n > 100 && p.node_eqs.iter().any(|r| r.len() < 3));
    let left = |v: usize| m.vertex_node[v] % (nx + 1) <= gap;
    let mut across = 0;
    for v in 0..p.node_eqs.len() {
        for &u in &p.node_adjncy[p.node_xadj[v]..p.node_xadj[v + 1]] {
            across += usize::from(left(u) != left(v));
        }
    }
    assert_eq!(across, 0);
    assert!((0..p.node_eqs.len()).any(left) && !(0..p.node_eqs.len()).all(left));
}
