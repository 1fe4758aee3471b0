use seatlab_materials::Matrix3;
use std::hint::black_box;
use std::time::Instant;
fn main() {
    let mut x = 0x2545_F491_4F6C_DD1D_u64;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    let cs: Vec<Matrix3<f64>> = (0..1000)
        .map(|_| {
            let f = Matrix3::identity() + 0.3 * Matrix3::from_fn(|_, _| next());
            f.transpose() * f
        })
        .collect();
    let t0 = Instant::now();
    for _ in 0..200 {
        for c in &cs {
            black_box(nalgebra::SymmetricEigen::new(black_box(*c)));
        }
    }
    println!("eigen ns {}", t0.elapsed().as_nanos() as f64 / 200000.0);
    let t0 = Instant::now();
    let mut s = 0.0;
    for _ in 0..200 {
        for c in &cs {
            s += black_box(c[(0, 0)]).powf(black_box(2.5)) + black_box(c[(1, 1)]).ln_1p().exp_m1();
        }
    }
    println!(
        "powf+ln1p+expm1 ns {} {s}",
        t0.elapsed().as_nanos() as f64 / 200000.0
    );
}
