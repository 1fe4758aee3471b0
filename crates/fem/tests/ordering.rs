//! The fill-reducing order of the symmetric factorisations (`cholesky::nested_dissection`)
//! with a dense vertex: a hub node coupled to the whole top face of a hex block, as a rigid
//! body's reference node is coupled to the contact surface it presses. AMD's rule (Amestoy,
//! Davis & Duff 2004) takes vertices of more than max(16, 10√n) neighbours out of the graph
//! and numbers them last; eliminated last, the hub adds at most its own rows to the factor,
//! however many of its couplings are declared.

use seatlab_fem::sparse;
use sparse::{PRESCRIBED, Pattern};

#[allow(dead_code)] // the test uses the ordering and the symbolic analysis only
#[path = "../src/cholesky.rs"]
mod cholesky;

use cholesky::{nested_dissection, symbolic_ref};
use faer::Side;
use faer::perm::PermRef;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, SymmetricOrdering, factorize_symbolic_cholesky,
};

/// An nx × ny × nz block of 8-node hexes (3 equations per node, the face k = 0
/// prescribed) and one hub node (the last, 3 equations) coupled to the top-face nodes
/// `hub_to` selects (by their index on the face).
fn block_with_hub(nx: usize, ny: usize, nz: usize, hub_to: impl Fn(usize) -> bool) -> Pattern {
    let node = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
    let solid = (nx + 1) * (ny + 1) * (nz + 1);
    let face = (nx + 1) * (ny + 1);
    let mut eq = vec![PRESCRIBED; 3 * (solid + 1)];
    for (next, e) in eq.iter_mut().skip(3 * face).enumerate() {
        *e = next;
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                groups.push(vec![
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
