//! Throughput of the pointwise laws: nanoseconds per `evaluate` (W, S, ℂ), per `stress`
//! (W, S) at random deformation gradients, and per point of a 71-point uniaxial nominal
//! stress curve (what a foam fit calls). A benchmark, not a test.
//!
//! Run: `cargo run --release -p seatlab-materials --example throughput`

use seatlab_materials::homogeneous::uniaxial_nominal_curve;
use seatlab_materials::{
    Hyperelastic, Hyperfoam, Law, LinearElastic, Matrix3, NeoHooke, Ogden, StVenantKirchhoff,
};
use seatlab_model::OgdenTerm;
use std::hint::black_box;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let t = |v: &[(f64, f64)]| -> Vec<OgdenTerm> {
        v.iter()
            .map(|&(mu, alpha)| OgdenTerm { mu, alpha })
            .collect()
    };
    let foam = t(&[(0.0025, 10.0), (0.002, -2.0)]);
    let laws = [
        (
            "hyperfoam N=2",
            Law::Hyperfoam(Hyperfoam::new(&foam, &[0.1, 0.3])?),
        ),
        (
            "ogden N=3",
            Law::Ogden(Ogden::new(
                &t(&[(0.41, 1.3), (0.003, 5.0), (0.01, -2.0)]),
                &[0.05],
            )?),
        ),
        ("neo-hooke", Law::NeoHooke(NeoHooke::new(0.5, 0.1)?)),
        (
            "st venant-kirchhoff",
            Law::StVenantKirchhoff(StVenantKirchhoff::new(1e3, 0.3)?),
        ),
        (
            "linear elastic",
            Law::LinearElastic(LinearElastic::new(1e3, 0.3)?),
        ),
    ];
    // deterministic pseudo-random F = I + 0.3 A, A ∈ [−1, 1)³ˣ³
    let mut x = 0x2545_F491_4F6C_DD1D_u64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    let fs: Vec<Matrix3<f64>> = (0..1000)
        .map(|_| Matrix3::identity() + 0.3 * Matrix3::from_fn(|_, _| next()))
        .filter(|f| f.determinant() > 0.1)
        .collect();
    let strains: Vec<f64> = (0..=70).map(|k| -0.01 * k as f64).collect();
    println!(
        "{:<22}{:>14}{:>14}{:>18}",
        "law", "evaluate ns", "stress ns", "uniaxial pt ns"
    );
    for (name, law) in &laws {
        let reps = 200;
        let time = |f: &dyn Fn()| {
            let t0 = Instant::now();
            for _ in 0..reps {
                f();
            }
            t0.elapsed().as_nanos() as f64 / reps as f64
        };
        let ev = time(&|| {
            for f in &fs {
                black_box(law.evaluate(black_box(f)).ok());
            }
        }) / fs.len() as f64;
        let st = time(&|| {
            for f in &fs {
                black_box(law.stress(black_box(f)).ok());
            }
        }) / fs.len() as f64;
        let un = time(&|| {
            black_box(uniaxial_nominal_curve(law, black_box(&strains)).ok());
        }) / strains.len() as f64;
        println!("{name:<22}{ev:>14.0}{st:>14.0}{un:>18.0}");
    }
    Ok(())
}
