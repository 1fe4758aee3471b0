//! The fill-reducing order is a function of the graph alone, also when several threads of
//! one process order at the same time (tests run side by side, design points solved in
//! parallel): METIS 5 keeps its random-number state process-wide, so without
//! `cholesky::nested_dissection`'s lock concurrent orderings perturbed each other — the
//! source of the rare bitwise mismatches of `tests/loads.rs`'s serial/parallel test when
//! the other tests of its binary ran beside it (4 threads × 200 orderings of this mesh:
//! 538 of 800 differed from the first).

use seatlab_fem::sparse;

#[allow(dead_code)] // the test uses the ordering only
#[path = "../src/cholesky.rs"]
mod cholesky;
mod trisolve_mesh;

#[test]
fn concurrent_orderings_of_one_graph_are_identical() {
    let mesh = trisolve_mesh::hex(12, 12, 4, 0, 99, 7);
    let p = &mesh.pattern;
    let first = cholesky::nested_dissection(p).expect("ordering").0;
    let differing = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                for _ in 0..50 {
                    if cholesky::nested_dissection(p).expect("ordering").0 != first {
                        differing.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    }
                }
            });
        }
    });
    assert_eq!(differing.into_inner(), 0, "of 200 concurrent orderings");
}
