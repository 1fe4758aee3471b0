//! Analytic test functions, usable as evaluators by name (`function = "zdt1"` in a study
//! file) and by the benchmarks: the multi-objective problems ZDT1–3 (Zitzler, Deb & Thiele
//! 2000, Evol. Comput. 8, eqs. T1–T3), DTLZ2 (Deb, Thiele, Laumanns & Zitzler 2002, §6.2),
//! BNH (Binh & Korn 1997), TNK (Tanaka et al. 1995) and OSY (Osyczka & Kundu 1995), with
//! constraints as outputs `g_i ≤ 0`; and the response-surface benchmarks Borehole (Harper
//! & Gupta 1983; Surjanovic & Bingham, VLSE) and the light-aircraft wing weight (Forrester,
//! Sóbester & Keane 2008, eq. 1.1). All are dimensionless or in the units their sources use.

use std::f64::consts::PI;

use crate::error::EvalError;
use crate::evaluator::Evaluator;
use crate::variables::Variable;

/// A named analytic function with its standard domain.
#[derive(Clone, Debug)]
pub struct TestFunction {
    pub name: &'static str,
    pub variables: Vec<Variable>,
    pub outputs: Vec<String>,
    /// Number of leading outputs that are objectives (all minimised); the rest are
    /// constraints `g ≤ 0`.
    pub n_objectives: usize,
    f: fn(&[f64]) -> Vec<f64>,
}

/// Names accepted by [`TestFunction::by_name`].
pub const NAMES: &[&str] = &[
    "zdt1",
    "zdt2",
    "zdt3",
    "dtlz2",
    "bnh",
    "tnk",
    "osy",
    "borehole",
    "wing_weight",
];

/// The formula of a test function: outputs from variable values.
type Formula = fn(&[f64]) -> Vec<f64>;

fn unit_box(n: usize) -> Vec<Variable> {
    (1..=n)
        .map(|i| Variable::continuous(&format!("x{i}"), 0.0, 1.0))
        .collect()
}

fn named(v: &[(&str, f64, f64)]) -> Vec<Variable> {
    v.iter()
        .map(|&(n, lo, hi)| Variable::continuous(n, lo, hi))
        .collect()
}

fn outs(obj: usize, cons: usize) -> Vec<String> {
    (1..=obj)
        .map(|i| format!("f{i}"))
        .chain((1..=cons).map(|i| format!("g{i}")))
        .collect()
}

fn zdt_g(x: &[f64]) -> f64 {
    1.0 + 9.0 * x[1..].iter().sum::<f64>() / (x.len() - 1) as f64
}

fn zdt1(x: &[f64]) -> Vec<f64> {
    let g = zdt_g(x);
    vec![x[0], g * (1.0 - (x[0] / g).sqrt())]
}

fn zdt2(x: &[f64]) -> Vec<f64> {
    let g = zdt_g(x);
    vec![x[0], g * (1.0 - (x[0] / g).powi(2))]
}

fn zdt3(x: &[f64]) -> Vec<f64> {
    let g = zdt_g(x);
    let h = 1.0 - (x[0] / g).sqrt() - x[0] / g * (10.0 * PI * x[0]).sin();
    vec![x[0], g * h]
}

fn dtlz2(x: &[f64]) -> Vec<f64> {
    let g: f64 = x[2..].iter().map(|v| (v - 0.5).powi(2)).sum();
    let (a, b) = (x[0] * PI / 2.0, x[1] * PI / 2.0);
    vec![
        (1.0 + g) * a.cos() * b.cos(),
        (1.0 + g) * a.cos() * b.sin(),
        (1.0 + g) * a.sin(),
    ]
}

fn bnh(x: &[f64]) -> Vec<f64> {
    let (a, b) = (x[0], x[1]);
    vec![
        4.0 * a * a + 4.0 * b * b,
        (a - 5.0).powi(2) + (b - 5.0).powi(2),
        (a - 5.0).powi(2) + b * b - 25.0,
        7.7 - (a - 8.0).powi(2) - (b + 3.0).powi(2),
    ]
}

fn tnk(x: &[f64]) -> Vec<f64> {
    let (a, b) = (x[0], x[1]);
    vec![
        a,
        b,
        -(a * a) - b * b + 1.0 + 0.1 * (16.0 * a.atan2(b)).cos(),
        (a - 0.5).powi(2) + (b - 0.5).powi(2) - 0.5,
    ]
}

fn osy(x: &[f64]) -> Vec<f64> {
    let f1 = -(25.0 * (x[0] - 2.0).powi(2)
        + (x[1] - 2.0).powi(2)
        + (x[2] - 1.0).powi(2)
        + (x[3] - 4.0).powi(2)
        + (x[4] - 1.0).powi(2));
    let f2 = x.iter().map(|v| v * v).sum();
    vec![
        f1,
        f2,
        -(x[0] + x[1] - 2.0),
        -(6.0 - x[0] - x[1]),
        -(2.0 - x[1] + x[0]),
        -(2.0 - x[0] + 3.0 * x[1]),
        -(4.0 - (x[2] - 3.0).powi(2) - x[3]),
        -((x[4] - 3.0).powi(2) + x[5] - 4.0),
    ]
}

/// Borehole water flow (m³/yr): `2π T_u (H_u − H_l) / (ln(r/r_w) (1 + 2 L T_u /
/// (ln(r/r_w) r_w² K_w) + T_u/T_l))`.
fn borehole(x: &[f64]) -> Vec<f64> {
    let [rw, r, tu, hu, tl, hl, l, kw] = [x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]];
    let lr = (r / rw).ln();
    vec![2.0 * PI * tu * (hu - hl) / (lr * (1.0 + 2.0 * l * tu / (lr * rw * rw * kw) + tu / tl))]
}

/// Wing weight (lb): `0.036 S_w^0.758 W_fw^0.0035 (A/cos²Λ)^0.6 q^0.006 λ^0.04
/// (100 t_c / cos Λ)^−0.3 (N_z W_dg)^0.49 + S_w W_p`, Λ in degrees.
fn wing_weight(x: &[f64]) -> Vec<f64> {
    let [sw, wfw, a, lam, q, taper, tc, nz, wdg, wp] =
        [x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9]];
    let c = lam.to_radians().cos();
    vec![
        0.036
            * sw.powf(0.758)
            * wfw.powf(0.0035)
            * (a / (c * c)).powf(0.6)
            * q.powf(0.006)
            * taper.powf(0.04)
            * (100.0 * tc / c).powf(-0.3)
            * (nz * wdg).powf(0.49)
            + sw * wp,
    ]
}

impl TestFunction {
    /// The function called `name` (one of [`NAMES`]).
    pub fn by_name(name: &str) -> Option<TestFunction> {
        let (variables, n_obj, n_con, f): (Vec<Variable>, usize, usize, Formula) = match name {
            "zdt1" => (unit_box(30), 2, 0, zdt1),
            "zdt2" => (unit_box(30), 2, 0, zdt2),
            "zdt3" => (unit_box(30), 2, 0, zdt3),
            "dtlz2" => (unit_box(12), 3, 0, dtlz2),
            "bnh" => (named(&[("x1", 0.0, 5.0), ("x2", 0.0, 3.0)]), 2, 2, bnh),
            "tnk" => (named(&[("x1", 0.0, PI), ("x2", 0.0, PI)]), 2, 2, tnk),
            "osy" => (
                named(&[
                    ("x1", 0.0, 10.0),
                    ("x2", 0.0, 10.0),
                    ("x3", 1.0, 5.0),
                    ("x4", 0.0, 6.0),
                    ("x5", 1.0, 5.0),
                    ("x6", 0.0, 10.0),
                ]),
                2,
                6,
                osy,
            ),
            "borehole" => (
                named(&[
                    ("rw", 0.05, 0.15),
                    ("r", 100.0, 50000.0),
                    ("Tu", 63070.0, 115600.0),
                    ("Hu", 990.0, 1110.0),
                    ("Tl", 63.1, 116.0),
                    ("Hl", 700.0, 820.0),
                    ("L", 1120.0, 1680.0),
                    ("Kw", 9855.0, 12045.0),
                ]),
                1,
                0,
                borehole,
            ),
            "wing_weight" => (
                named(&[
                    ("Sw", 150.0, 200.0),
                    ("Wfw", 220.0, 300.0),
                    ("A", 6.0, 10.0),
                    ("Lambda", -10.0, 10.0),
                    ("q", 16.0, 45.0),
                    ("lambda", 0.5, 1.0),
                    ("tc", 0.08, 0.18),
                    ("Nz", 2.5, 6.0),
                    ("Wdg", 1700.0, 2500.0),
                    ("Wp", 0.025, 0.08),
                ]),
                1,
                0,
                wing_weight,
            ),
            _ => return None,
        };
        let name = NAMES.iter().find(|n| **n == name).expect("listed");
        Some(TestFunction {
            name,
            variables,
            outputs: if n_obj == 1 && n_con == 0 {
                vec!["y".into()]
            } else {
                outs(n_obj, n_con)
            },
            n_objectives: n_obj,
            f,
        })
    }

    /// Outputs at `x` without checks.
    pub fn eval(&self, x: &[f64]) -> Vec<f64> {
        (self.f)(x)
    }
}

impl Evaluator for TestFunction {
    fn output_names(&self) -> Vec<String> {
        self.outputs.clone()
    }

    fn evaluate(&self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        if x.len() != self.variables.len() {
            return Err(EvalError::Domain(format!(
                "{} takes {} variables, got {}",
                self.name,
                self.variables.len(),
                x.len()
            )));
        }
        Ok((self.f)(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn published_values() {
        // Reference values from an independent Python transcription of the VLSE formulas
        // (Surjanovic & Bingham): Borehole at the centre of its domain, wing weight at the
        // baseline Cessna C172 point of Forrester et al. (2008, Table 1.1).
        let b = TestFunction::by_name("borehole").unwrap();
        let mid: Vec<f64> = b
            .variables
            .iter()
            .map(|v| 0.5 * (v.bounds().0 + v.bounds().1))
            .collect();
        assert!((b.eval(&mid)[0] - 70.872_912_636_818_94).abs() < 1e-9);
        let w = TestFunction::by_name("wing_weight").unwrap();
        let baseline = [
            174.0, 252.0, 7.52, 0.0, 34.0, 0.672, 0.12, 3.8, 2000.0, 0.064,
        ];
        assert!((w.eval(&baseline)[0] - 244.967_151_335_930_23).abs() < 1e-9);
        // ZDT1 on its Pareto set (x2.. = 0): f2 = 1 − √f1.
        let z = TestFunction::by_name("zdt1").unwrap();
        let mut x = vec![0.0; 30];
        x[0] = 0.36;
        let f = z.eval(&x);
        assert!((f[1] - 0.4).abs() < 1e-12);
        // DTLZ2 on its Pareto set lies on the unit sphere.
        let d = TestFunction::by_name("dtlz2").unwrap();
        let mut x = vec![0.5; 12];
        x[0] = 0.3;
        x[1] = 0.8;
        let f = d.eval(&x);
        assert!((f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(TestFunction::by_name("nope").is_none());
    }
}
