//! The sparsity pattern of a contact pair with a rigid master: every slave point's coupling
//! block (its nodes and the reference node) is the same whichever facet it will touch, so
//! the pair declares all of them as candidates from the start and the contact can spread
//! over the whole surface on one pattern and one symbolic analysis (the reference node,
//! coupled to the whole surface, is numbered last by the ordering: `seatlab-fem`'s
//! `tests/ordering.rs`). A deformable master keeps its rings of candidates around the
//! couples met so far (`candidates.rs`'s unit test). The GMRES preconditioner keeps of each
//! block only the node with the reference node: a node slave's area ring is left out.

mod common;
use common::two_facet_deck;
use seatlab_contact::{ContactPair, build_pairs, prepare};
use seatlab_fem::{Contribution, DofMap, State};
use seatlab_io::read_inp_str;

/// The two-facet deck, the block's top 1 mm below the form.
fn deck() -> String {
    two_facet_deck(|_| 8.0, |y| 10.0 + 0.1 * (y - 5.0).abs())
        + "*SURFACE INTERACTION, NAME=SI\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n0.1\n\
*CONTACT PAIR, INTERACTION=SI, TYPE=NODE TO SURFACE\nTOP, FORM\n\
*BOUNDARY\nBOT, 1, 3, 0.\n*STEP, NLGEOM\n*STATIC\n1.0, 1.0\n*END STEP\n"
}

/// Before any search the candidates are every slave node (the 6 of the block's top) with
/// the reference node, where rings around the (no) couples met so far would be none.
#[test]
fn a_rigid_master_declares_every_slave_node_before_any_contact() {
    let parsed = read_inp_str(&deck(), "rigid_candidates.inp").expect("reads");
    let m = prepare(&parsed).expect("prepares").model;
    let mut pair: ContactPair = build_pairs(&m).expect("pair builds").remove(0).pair;
    let index = |label: i64| m.node_labels.iter().position(|&l| l == label).unwrap();
    let mut count = vec![3u8; m.nodes.len()];
    count[index(200)] = 6;
    let dofs = DofMap::new(count);
    let zero = vec![0.0; dofs.len()];
    let st = State::unit_step(&m, &dofs, &zero, &zero);
    pair.begin_increment(&st);
    // Before the first search (when the solver builds its first pattern) nothing is paired.
    let mut paired = Vec::new();
    pair.connectivity(&dofs, &mut paired);
    assert!(paired.is_empty(), "paired before the search: {paired:?}");

    let mut candidates = Vec::new();
    pair.candidate_connectivity(&dofs, &mut candidates);
    let reference: Vec<usize> = dofs.node(index(200)).collect();
    let top: Vec<usize> = (7..=12).map(index).collect();
    assert_eq!(candidates.len(), top.len());
    for &n in &top {
        let own: Vec<usize> = dofs.node(n).collect();
        assert!(
            candidates
                .iter()
                .any(|g| own.iter().chain(&reference).all(|d| g.contains(d))),
            "slave node {n} is not coupled to the reference node"
        );
    }

    // The preconditioner keeps each node's block with the reference node, not its
    // area ring (the other top nodes of its faces).
    let mut core = Vec::new();
    assert!(pair.preconditioner_connectivity(&dofs, &mut core));
    assert_eq!(core.len(), top.len());
    for (&n, g) in top.iter().zip(&core) {
        let own: Vec<usize> = dofs.node(n).chain(reference.iter().copied()).collect();
        assert_eq!(g, &own, "slave node {n}");
    }
}
