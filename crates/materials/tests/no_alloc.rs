//! Performance sanity: evaluating a law allocates nothing on the heap (a counting global
//! allocator, per thread, around many evaluations). No timing is asserted.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use common::*;
use seatlab_materials::homogeneous::uniaxial;
use seatlab_materials::{Hyperelastic, Law, LinearElastic, Matrix3, StVenantKirchhoff};

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

struct Counting;

// SAFETY: forwards to the system allocator; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|a| a.get())
}

#[test]
fn evaluation_does_not_allocate() {
    let laws = [
        Law::Hyperfoam(foam_n3_mixed()),
        Law::Ogden(ogden_n3()),
        Law::NeoHooke(neo_hooke()),
        Law::StVenantKirchhoff(StVenantKirchhoff::new(1000.0, 0.3).unwrap()),
        Law::LinearElastic(LinearElastic::new(1000.0, 0.3).unwrap()),
    ];
    let mut rng = Rng::new(1);
    let fs: Vec<Matrix3<f64>> = (0..100)
        .map(|_| Matrix3::identity() + 0.3 * rng.matrix())
        .collect();
    let before = allocations();
    let mut sum = 0.0;
    for law in &laws {
        for f in &fs {
            let r = law.evaluate(f).unwrap();
            sum += r.w + r.tangent[(0, 0)] + law.stress(f).unwrap().s[(0, 0)];
        }
        sum += uniaxial(law, 0.4).unwrap().nominal[0];
    }
    let after = allocations();
    assert!(sum.is_finite());
    assert_eq!(
        after - before,
        0,
        "{} heap allocations in 1000 evaluations",
        after - before
    );
    // the counter works: a Vec allocates
    let v = std::hint::black_box(vec![1.0; 8]);
    assert!(allocations() > after && v.len() == 8);
}
