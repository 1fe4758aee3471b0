//! Times the Hex8 hyperfoam element kernel (internal force + tangent) in isolation.
//!
//! Run: `cargo run --release -p seatlab-fem --example kernel_time`

use nalgebra::Matrix3;
use seatlab_fem::element::solid::{SolidInput, internal};
use seatlab_materials::{Hyperelastic, Law};
use seatlab_model::{ElementKind, MaterialLaw, OgdenTerm};

fn main() {
    let law = Law::from_model(
        &MaterialLaw::Hyperfoam {
            terms: vec![OgdenTerm {
                mu: 0.03,
                alpha: 8.0,
            }],
            nu: vec![0.0],
        },
        true,
    )
    .expect("valid law");
    let c0 = law
        .evaluate(&Matrix3::identity())
        .expect("law at identity")
        .tangent;
    let x0 = [
        [0., 0., 0.],
        [1., 0., 0.],
        [1., 1., 0.],
        [0., 1., 0.],
        [0., 0., 1.],
        [1., 0., 1.],
        [1., 1., 1.],
        [0., 1., 1.],
    ];
    let u: Vec<[f64; 3]> = x0
        .iter()
        .map(|p| [0.01 * p[1], 0.02 * p[0], -0.2 * p[2]])
        .collect();
    let n = 20_000;
    let (mut f, mut k) = ([0.0; 30], [0.0; 900]);
    let t = std::time::Instant::now();
    for _ in 0..n {
        let inp = SolidInput {
            kind: ElementKind::Hex8,
            label: 1,
            x0: &x0,
            u: &u,
            law: &law,
            nlgeom: true,
            c0: &c0,
        };
        internal(&inp, &mut f, Some(&mut k)).expect("valid element");
    }
    let per = t.elapsed().as_secs_f64() / n as f64;
    let t = std::time::Instant::now();
    for _ in 0..n {
        law.evaluate(&Matrix3::new(1.0, 0.01, 0.0, 0.02, 1.0, 0.0, 0.0, 0.0, 0.8))
            .expect("law");
    }
    let per_law = t.elapsed().as_secs_f64() / n as f64;
    println!(
        "Hex8 kernel with tangent: {:.1} µs; one law evaluation: {:.2} µs",
        per * 1e6,
        per_law * 1e6
    );
}
