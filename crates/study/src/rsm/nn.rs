//! Feed-forward neural-network response surface: one hidden layer of `H` tanh neurons and
//! a linear output (a universal approximator, Cybenko 1989), on inputs scaled to
//! `[−1, 1]` and a standardised output. Each network minimises
//!
//! `L(w) = (1/2n) Σ_i (ŷ(x_i) − y_i)² + (λ/2) ‖W‖²`, `λ` = [`WEIGHT_DECAY`] (weights only,
//! not biases),
//!
//! by full-batch L-BFGS with the gradient from back-propagation (Rumelhart, Hinton &
//! Williams 1986), from Glorot-scaled normal initial weights. The surface is the mean of
//! [`ENSEMBLE`] networks from different initialisations, which averages out the
//! initialisation-dependent part of the error (Hansen & Salamon 1990).

use super::{Scaler, Surrogate};
use crate::error::{Result, StudyError};
use crate::optim::lbfgs;
use crate::rng::Rng;

/// L2 penalty on the weights of the standardised problem.
pub const WEIGHT_DECAY: f64 = 1e-4;
/// Networks averaged.
pub const ENSEMBLE: usize = 5;
/// L-BFGS iterations per network.
pub const MAX_ITER: usize = 3000;

/// A fitted network ensemble.
#[derive(Clone, Debug)]
pub struct NeuralNet {
    scaler: Scaler,
    d: usize,
    h: usize,
    nets: Vec<Vec<f64>>,
    y_mean: f64,
    y_std: f64,
}

/// `ŷ` of one network with packed parameters `[W1 (h×d), b1 (h), w2 (h), b2]`.
fn forward(p: &[f64], d: usize, h: usize, z: &[f64], act: &mut [f64]) -> f64 {
    let (w1, rest) = p.split_at(h * d);
    let (b1, rest) = rest.split_at(h);
    let (w2, b2) = rest.split_at(h);
    let mut out = b2[0];
    for k in 0..h {
        let s: f64 = b1[k]
            + w1[k * d..(k + 1) * d]
                .iter()
                .zip(z)
                .map(|(w, x)| w * x)
                .sum::<f64>();
        act[k] = s.tanh();
        out += w2[k] * act[k];
    }
    out
}

fn loss_grad(p: &[f64], g: &mut [f64], z: &[Vec<f64>], y: &[f64], d: usize, h: usize) -> f64 {
    g.iter_mut().for_each(|v| *v = 0.0);
    let n = z.len() as f64;
    let mut act = vec![0.0; h];
    let mut loss = 0.0;
    for (zi, &yi) in z.iter().zip(y) {
        let e = forward(p, d, h, zi, &mut act) - yi;
        loss += 0.5 * e * e / n;
        let e = e / n;
        for k in 0..h {
            let w2k = p[h * d + h + k];
            g[h * d + h + k] += e * act[k];
            let delta = e * w2k * (1.0 - act[k] * act[k]);
            g[h * d + k] += delta;
            for j in 0..d {
                g[k * d + j] += delta * zi[j];
            }
        }
        g[h * d + 2 * h] += e;
    }
    for i in (0..h * d).chain(h * d + h..h * d + 2 * h) {
        loss += 0.5 * WEIGHT_DECAY * p[i] * p[i];
        g[i] += WEIGHT_DECAY * p[i];
    }
    loss
}

impl NeuralNet {
    /// Trains an ensemble of networks with `hidden` neurons.
    pub fn fit(x: &[Vec<f64>], y: &[f64], hidden: usize, seed: u64) -> Result<Self> {
        if hidden == 0 {
            return Err(StudyError::Fit(
                "a neural network needs at least one hidden neuron".into(),
            ));
        }
        let (d, h, n) = (x[0].len(), hidden, x.len());
        let scaler = Scaler::new(x);
        let z: Vec<Vec<f64>> = x
            .iter()
            .map(|r| scaler.apply(r).iter().map(|v| 2.0 * v - 1.0).collect())
            .collect();
        let y_mean = y.iter().sum::<f64>() / n as f64;
        let y_std = (y.iter().map(|v| (v - y_mean).powi(2)).sum::<f64>() / n as f64)
            .sqrt()
            .max(1e-300);
        let ys: Vec<f64> = y.iter().map(|v| (v - y_mean) / y_std).collect();
        let mut rng = Rng::new(seed);
        let nets = (0..ENSEMBLE)
            .map(|_| {
                let mut p = vec![0.0; h * d + 2 * h + 1];
                let s1 = (2.0 / (d + h) as f64).sqrt();
                let s2 = (2.0 / (h + 1) as f64).sqrt();
                for (i, v) in p.iter_mut().enumerate() {
                    *v = if i < h * d {
                        s1 * rng.normal()
                    } else if (h * d + h..h * d + 2 * h).contains(&i) {
                        s2 * rng.normal()
                    } else {
                        0.0
                    };
                }
                lbfgs(
                    &mut |p, g| loss_grad(p, g, &z, &ys, d, h),
                    &mut p,
                    MAX_ITER,
                    1e-9,
                );
                p
            })
            .collect();
        Ok(NeuralNet {
            scaler,
            d,
            h,
            nets,
            y_mean,
            y_std,
        })
    }
}

impl Surrogate for NeuralNet {
    fn predict(&self, x: &[f64]) -> f64 {
        let z: Vec<f64> = self.scaler.apply(x).iter().map(|v| 2.0 * v - 1.0).collect();
        let mut act = vec![0.0; self.h];
        let mean = self
            .nets
            .iter()
            .map(|p| forward(p, self.d, self.h, &z, &mut act))
            .sum::<f64>()
            / self.nets.len() as f64;
        self.y_mean + self.y_std * mean
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_matches_finite_differences_and_fits_a_smooth_function() {
        let (d, h) = (2, 3);
        let mut rng = Rng::new(1);
        let z: Vec<Vec<f64>> = (0..7).map(|_| vec![rng.uniform(), rng.uniform()]).collect();
        let y: Vec<f64> = z.iter().map(|p| p[0] * p[1]).collect();
        let p: Vec<f64> = (0..h * d + 2 * h + 1).map(|_| rng.normal()).collect();
        let mut g = vec![0.0; p.len()];
        loss_grad(&p, &mut g, &z, &y, d, h);
        let mut scratch = vec![0.0; p.len()];
        for i in 0..p.len() {
            let (mut pp, mut pm) = (p.clone(), p.clone());
            pp[i] += 1e-6;
            pm[i] -= 1e-6;
            let fd = (loss_grad(&pp, &mut scratch, &z, &y, d, h)
                - loss_grad(&pm, &mut scratch, &z, &y, d, h))
                / 2e-6;
            assert!((fd - g[i]).abs() < 1e-7, "param {i}: {fd} vs {}", g[i]);
        }
        let pts = crate::doe::latin_hypercube(40, 2, 2, Some(2_000));
        let f = |p: &[f64]| (2.0 * p[0]).sin() + p[1] * p[1];
        let yv: Vec<f64> = pts.iter().map(|p| f(p)).collect();
        let net = NeuralNet::fit(&pts, &yv, 6, 3).unwrap();
        let test = crate::doe::monte_carlo(200, 2, 4);
        let rms = (test
            .iter()
            .map(|p| (net.predict(p) - f(p)).powi(2))
            .sum::<f64>()
            / 200.0)
            .sqrt();
        assert!(rms < 0.02, "rms {rms}");
    }
}
