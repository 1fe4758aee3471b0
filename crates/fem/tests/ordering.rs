//! The fill-reducing order of the symmetric factorisations (`cholesky::nested_dissection`)
//! in two respects:
//! - a dense vertex: a hub node coupled to the whole top face of a hex block, as a rigid
//!   body's reference node is coupled to the contact surface it presses. AMD's rule
//!   (Amestoy, Davis & Duff 2004) takes vertices of more than max(16, 10√n) neighbours out
//!   of the graph and numbers them last; eliminated last, the hub adds at most its own rows
//!   to the factor, however many of its couplings are declared;
//! - METIS's vertex weights (the equations of each node) against METIS's unweighted order,
//!   by the exact nnz(L) of faer's simplicial analysis.

use seatlab_fem::sparse;
use sparse::{PRESCRIBED, Pattern};

#[allow(dead_code)] // the test uses the ordering and the symbolic analysis only
#[path = "../src/cholesky.rs"]
mod cholesky;

use cholesky::{metis_node_nd, nested_dissection, symbolic_ref};
use faer::Side;
use faer::perm::PermRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymmetricOrdering, factorize_symbolic_cholesky,
};

/// The node lists of an nx × ny × nz block of 8-node hexes, node (i, j, k) = i + (nx+1)(j +
/// (ny+1)k).
fn hexes(nx: usize, ny: usize, nz: usize) -> Vec<Vec<usize>> {
    let node = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
    let corners = [
        (0, 0, 0),
        (1, 0, 0),
        (1, 1, 0),
        (0, 1, 0),
        (0, 0, 1),
        (1, 0, 1),
        (1, 1, 1),
        (0, 1, 1),
    ];
    let mut elems = Vec::with_capacity(nx * ny * nz);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                elems.push(
                    corners
                        .iter()
                        .map(|&(a, b, c)| node(i + a, j + b, k + c))
                        .collect(),
                );
            }
        }
    }
    elems
}

/// An nx × ny × nz block of 8-node hexes (3 equations per node, the face k = 0
/// prescribed) and one hub node (the last, 3 equations) coupled to the top-face nodes
/// `hub_to` selects (by their index on the face).
fn block_with_hub(nx: usize, ny: usize, nz: usize, hub_to: impl Fn(usize) -> bool) -> Pattern {
    let solid = (nx + 1) * (ny + 1) * (nz + 1);
    let face = (nx + 1) * (ny + 1);
    let mut eq = vec![PRESCRIBED; 3 * (solid + 1)];
    for (next, e) in eq.iter_mut().skip(3 * face).enumerate() {
        *e = next;
    }
    let mut groups = hexes(nx, ny, nz);
    groups.extend(
        (0..face)
            .filter(|&f| hub_to(f))
            .map(|f| vec![solid - face + f, solid]),
    );
    Pattern::build(
        &eq,
        |n| 3 * n..3 * n + 3,
        solid + 1,
        groups.iter().map(|g| &g[..]),
    )
}

/// Entries of L (exact: simplicial, no supernode padding) of `p` in the order `fwd`.
fn factor_entries(p: &Pattern, fwd: &[usize]) -> usize {
    let mut inv = vec![0; p.n];
    for (new, &old) in fwd.iter().enumerate() {
        inv[old] = new;
    }
    let params = CholeskySymbolicParams {
        supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
        ..Default::default()
    };
    let perm = PermRef::new_checked(fwd, &inv, p.n);
    factorize_symbolic_cholesky(
        symbolic_ref(p),
        Side::Lower,
        SymmetricOrdering::Custom(perm),
        params,
    )
    .expect("symbolic Cholesky")
    .len_val()
}

/// 20 × 20 × 2 hexes: 1324 vertices, so a vertex is dense above 363 neighbours; the hub
/// coupled to all 441 top nodes is. It is numbered last; in that order its couplings add
/// exactly nothing but its own 3 rows to L (the same order without them fills the rest
/// alike), where numbered first it would fill its 441 neighbours into a clique; and
/// coupling it to 400 of the 441 nodes leaves the order of the rest as it is.
#[test]
fn a_dense_hub_is_numbered_last_and_adds_only_its_rows() {
    let (nx, ny, nz) = (20, 20, 2);
    let full = block_with_hub(nx, ny, nz, |_| true);
    let n = full.n;
    let (fwd, inv) = nested_dissection(&full).expect("ordering");
    assert_eq!(&fwd[n - 3..], &[n - 3, n - 2, n - 1]);
    assert!(inv.iter().enumerate().all(|(old, &new)| fwd[new] == old));

    let alone = block_with_hub(nx, ny, nz, |_| false);
    let (with_hub, without) = (factor_entries(&full, &fwd), factor_entries(&alone, &fwd));
    assert!(
        with_hub > without && with_hub <= without + 3 * (n - 3),
        "entries of L with the hub {with_hub}, without {without}"
    );
    let first: Vec<usize> = fwd[n - 3..].iter().chain(&fwd[..n - 3]).copied().collect();
    let hub_first = factor_entries(&full, &first);
    assert!(
        hub_first > with_hub + 441 * 440 * 9 / 2 - 3 * n,
        "hub first {hub_first}, last {with_hub}"
    );

    println!("entries of L: hub last {with_hub}, without it {without}, hub first {hub_first}");
    let most = block_with_hub(nx, ny, nz, |f| f % 11 != 0);
    let (fwd_most, _) = nested_dissection(&most).expect("ordering");
    assert_eq!(fwd_most, fwd);
}

/// METIS_NodeND's unweighted order of `p`'s node graph (no dense vertices in the tests
/// below), expanded to equations: the order before the vertex weights.
fn unweighted_order(p: &Pattern) -> Vec<usize> {
    let mut xadj: Vec<metis_sys::idx_t> = p.node_xadj.iter().map(|&x| x as _).collect();
    let mut adjncy: Vec<metis_sys::idx_t> = p.node_adjncy.iter().map(|&x| x as _).collect();
    metis_node_nd(&mut xadj, &mut adjncy, None)
        .expect("METIS")
        .iter()
        .flat_map(|&v| p.node_eqs[v as usize].clone())
        .collect()
}

/// An nx × ny × nz slab of 8-node hexes with the supports of the indenter decks
/// (`verification/ccx/contact/gen_decks.py`): u_z = 0 on the bottom face, u_x = 0 on the
/// face x = 0 and u_y = 0 on the face y = 0 (symmetry planes), so nodes have 1–3 free
/// equations.
fn slab(nx: usize, ny: usize, nz: usize) -> Pattern {
    let node = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
    let nodes = (nx + 1) * (ny + 1) * (nz + 1);
    let mut eq = vec![PRESCRIBED; 3 * nodes];
    let mut next = 0;
    for k in 0..=nz {
        for j in 0..=ny {
            for i in 0..=nx {
                let fixed = [i == 0, j == 0, k == 0];
                for (d, &f) in fixed.iter().enumerate() {
                    if !f {
                        eq[3 * node(i, j, k) + d] = next;
                        next += 1;
                    }
                }
            }
        }
    }
    let groups = hexes(nx, ny, nz);
    Pattern::build(
        &eq,
        |n| 3 * n..3 * n + 3,
        nodes,
        groups.iter().map(|g| &g[..]),
    )
}

/// On slabs with the supports of the indenter decks, the order weighted by equations
/// fills L less than METIS's unweighted order in total, by faer's exact (simplicial)
/// count, and never more than 0.2 % more on one slab (measured: 57 × 57 × 4, the 50 k
/// deck's slab, 15.515 M against 15.529 M; 40 × 40 × 3 −1.9 %; 24 × 24 × 6 +0.1 %).
#[test]
fn vertex_weights_reduce_the_fill() {
    let (mut weighted, mut unweighted) = (0, 0);
    for (nx, ny, nz) in [
        (57, 57, 4),
        (32, 32, 4),
        (40, 40, 3),
        (24, 24, 6),
        (30, 20, 4),
    ] {
        let p = &slab(nx, ny, nz);
        let (fwd, _) = nested_dissection(p).expect("ordering");
        let (w, u) = (
            factor_entries(p, &fwd),
            factor_entries(p, &unweighted_order(p)),
        );
        println!(
            "{nx}×{ny}×{nz}: n = {}, nnz(L) weighted {w}, unweighted {u}",
            p.n
        );
        assert!(
            w * 1000 <= u * 1002,
            "{nx}×{ny}×{nz}: weighted {w}, unweighted {u}"
        );
        weighted += w;
        unweighted += u;
    }
    assert!(
        weighted < unweighted,
        "weighted {weighted}, unweighted {unweighted}"
    );
}
