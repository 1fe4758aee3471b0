//! The fit recovers a known N = 2 parameter set from synthetic data made with the law of
//! seatlab-materials: noise-free (< 0.5 % curve error) and with 2 % noise (error near 2 %).

use seatlab_foam::cycles::Curve;
use seatlab_foam::fit::{FitOptions, Poisson, fit};
use seatlab_foam::params::FoamParams;

fn known() -> FoamParams {
    // A seat-foam-like N = 2 set (kPa), ν = 0: E₀ = 2Σμ = 27.6 kPa, CV40 ≈ 5.3 kPa.
    FoamParams {
        mu: vec![12.0, 1.8],
        alpha: vec![12.0, 2.0],
        nu: vec![0.0, 0.0],
    }
}

fn curve(p: &FoamParams, noise: f64) -> Curve {
    let strain: Vec<f64> = (0..=70).map(|i| i as f64 * 0.01).collect();
    let clean = p.compression_stress(&strain).unwrap();
    // deterministic pseudo-random noise, uniform with standard deviation `noise`
    let mut s = 12345u64;
    let stress = clean
        .iter()
        .map(|v| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            v * (1.0 + noise * u * 12f64.sqrt())
        })
        .collect();
    Curve { strain, stress }
}

/// Largest relative difference between two parameter sets' curves over 2..70 %.
fn curve_diff(a: &FoamParams, b: &FoamParams) -> f64 {
    let e: Vec<f64> = (2..=70).map(|i| i as f64 * 0.01).collect();
    let (x, y) = (
        a.compression_stress(&e).unwrap(),
        b.compression_stress(&e).unwrap(),
    );
    x.iter()
        .zip(&y)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn noise_free_n2_recovered() {
    let p = known();
    let f = fit(&curve(&p, 0.0), 2, &FitOptions::default()).unwrap();
    assert!(f.max_error_percent < 0.5, "{f:?}");
    assert!(curve_diff(&f.params, &p) < 0.005, "{f:?}");
}

#[test]
fn two_percent_noise_gives_error_near_noise_level() {
    let p = known();
    let f = fit(&curve(&p, 0.02), 2, &FitOptions::default()).unwrap();
    assert!(
        f.rms_error_percent > 1.5 && f.rms_error_percent < 2.5,
        "{f:?}"
    );
    // the fitted curve stays close to the noise-free truth
    assert!(
        curve_diff(&f.params, &p) < 0.02,
        "{}",
        curve_diff(&f.params, &p)
    );
}

#[test]
fn poisson_ratio_fitted() {
    let p = FoamParams {
        mu: vec![3.0, 0.4],
        alpha: vec![10.0, 3.0],
        nu: vec![0.2, 0.2],
    };
    let f = fit(
        &curve(&p, 0.0),
        2,
        &FitOptions {
            poisson: Poisson::Fitted,
            ..FitOptions::default()
        },
    )
    .unwrap();
    assert!(f.max_error_percent < 0.5, "{f:?}");
    let f0 = fit(&curve(&p, 0.0), 2, &FitOptions::default()).unwrap();
    assert!(
        f0.rms_error_percent > f.rms_error_percent,
        "fixing ν = 0 should fit worse: {f0:?}"
    );
}
