//! Analytic seated-pressure fields with closed-form integrals, for verification and figures:
//! Gaussian peaks (ischial tuberosities, shoulder blades) plus constant plateaus (thighs,
//! lumbar support), p(x, y) = Σ_k P_k·exp(−((x−x_k)² + (y−y_k)²) / (2σ_k²)) + Σ_j q_j·χ_j(x, y)
//! in kPa on the map frame (mm). A mat cell then reads its exact area average, so zone loads
//! and maxima of the body map can be checked against ∫ p dA over the zones.

use crate::map::PressureMap;
use crate::mat::MatSpec;

/// A round Gaussian bump: peak `peak_kpa` at (`x_mm`, `y_mm`), standard deviation `sigma_mm`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussianPeak {
    /// Centre x, mm.
    pub x_mm: f64,
    /// Centre y, mm.
    pub y_mm: f64,
    /// Standard deviation, mm.
    pub sigma_mm: f64,
    /// Peak pressure, kPa.
    pub peak_kpa: f64,
}

/// A rectangle of constant pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plateau {
    /// x range, mm.
    pub x_mm: [f64; 2],
    /// y range, mm.
    pub y_mm: [f64; 2],
    /// Pressure, kPa.
    pub kpa: f64,
}

/// A sum of peaks and plateaus.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalyticField {
    /// Gaussian peaks.
    pub peaks: Vec<GaussianPeak>,
    /// Plateaus.
    pub plateaus: Vec<Plateau>,
}

/// erf(x) by Abramowitz & Stegun (1964) eq. 7.1.26, |error| ≤ 1.5e-7.
pub fn erf(x: f64) -> f64 {
    let s = x.signum();
    let x = x.abs();
    let t = 1.0 / (1.0 + 0.327_591_1 * x);
    let y = 1.0
        - (((((1.061_405_429 * t - 1.453_152_027) * t) + 1.421_413_741) * t - 0.284_496_736) * t
            + 0.254_829_592)
            * t
            * (-x * x).exp();
    s * y
}

impl AnalyticField {
    /// A seated occupant on a cushion mat: ischial peaks 18 kPa (σ = 22 mm) 120 mm apart at
    /// 110 mm from the rear edge (row 0), thigh plateaus of 3 kPa from 200 to 430 mm, 20–140 mm
    /// either side of the mat's centre line. Magnitudes follow the range of domain-facts §2.1.
    pub fn cushion(mat: &MatSpec) -> Self {
        let cx = mat.size_mm().1 / 2.0;
        let pk = |x| GaussianPeak {
            x_mm: x,
            y_mm: 110.0,
            sigma_mm: 22.0,
            peak_kpa: 18.0,
        };
        let pl = |a: f64, b: f64| Plateau {
            x_mm: [a, b],
            y_mm: [200.0, 430.0],
            kpa: 3.0,
        };
        AnalyticField {
            peaks: vec![pk(cx - 60.0), pk(cx + 60.0)],
            plateaus: vec![pl(cx - 140.0, cx - 20.0), pl(cx + 20.0, cx + 140.0)],
        }
    }

    /// A backrest: pelvis band of 1.5 kPa from 0 to 60 mm above the seat end (row 0), lumbar
    /// plateau of 2.5 kPa from 60 to 220 mm, shoulder blades of 5 kPa (σ = 30 mm) 80 mm either
    /// side of the centre line, 60 mm below the mat's top edge.
    pub fn backrest(mat: &MatSpec) -> Self {
        let cx = mat.size_mm().1 / 2.0;
        let top = mat.size_mm().0;
        let pk = |x| GaussianPeak {
            x_mm: x,
            y_mm: top - 60.0,
            sigma_mm: 30.0,
            peak_kpa: 5.0,
        };
        AnalyticField {
            peaks: vec![pk(cx - 80.0), pk(cx + 80.0)],
            plateaus: vec![
                Plateau {
                    x_mm: [cx - 150.0, cx + 150.0],
                    y_mm: [60.0, 220.0],
                    kpa: 2.5,
                },
                Plateau {
                    x_mm: [cx - 120.0, cx + 120.0],
                    y_mm: [0.0, 60.0],
                    kpa: 1.5,
                },
            ],
        }
    }

    /// The same field scaled by `k` in pressure (a heavier or lighter subject).
    pub fn scaled(&self, k: f64) -> Self {
        let mut f = self.clone();
        f.peaks.iter_mut().for_each(|p| p.peak_kpa *= k);
        f.plateaus.iter_mut().for_each(|p| p.kpa *= k);
        f
    }

    /// p(x, y), kPa.
    pub fn pressure(&self, x: f64, y: f64) -> f64 {
        let g: f64 = self
            .peaks
            .iter()
            .map(|p| {
                p.peak_kpa
                    * (-((x - p.x_mm).powi(2) + (y - p.y_mm).powi(2)) / (2.0 * p.sigma_mm.powi(2)))
                        .exp()
            })
            .sum();
        let q: f64 = self
            .plateaus
            .iter()
            .filter(|q| x >= q.x_mm[0] && x < q.x_mm[1] && y >= q.y_mm[0] && y < q.y_mm[1])
            .map(|q| q.kpa)
            .sum();
        g + q
    }

    /// ∫∫ p dx dy over [x0, x1] × [y0, y1], kPa·mm² (closed form: a Gaussian's integral over a
    /// rectangle is P·2πσ²·¼·[erf]ₓ·[erf]ᵧ; a plateau's is q·overlap area).
    pub fn integral(&self, x: [f64; 2], y: [f64; 2]) -> f64 {
        let g: f64 = self
            .peaks
            .iter()
            .map(|p| {
                let s = p.sigma_mm * std::f64::consts::SQRT_2;
                let ex = erf((x[1] - p.x_mm) / s) - erf((x[0] - p.x_mm) / s);
                let ey = erf((y[1] - p.y_mm) / s) - erf((y[0] - p.y_mm) / s);
                p.peak_kpa * 2.0 * std::f64::consts::PI * p.sigma_mm.powi(2) * 0.25 * ex * ey
            })
            .sum();
        let q: f64 = self
            .plateaus
            .iter()
            .map(|q| {
                let ox = (x[1].min(q.x_mm[1]) - x[0].max(q.x_mm[0])).max(0.0);
                let oy = (y[1].min(q.y_mm[1]) - y[0].max(q.y_mm[0])).max(0.0);
                q.kpa * ox * oy
            })
            .sum();
        g + q
    }

    /// The map an ideal mat of `mat`'s grid reads: every cell its exact area average, passed
    /// through the mat's range ([`MatSpec::read_cell`]).
    pub fn cell_average_map(&self, mat: &MatSpec) -> PressureMap {
        let mut m = PressureMap::zeros(mat.rows, mat.cols, mat.pitch_row_mm, mat.pitch_col_mm);
        for r in 0..mat.rows {
            for c in 0..mat.cols {
                let x = [
                    c as f64 * mat.pitch_col_mm,
                    (c + 1) as f64 * mat.pitch_col_mm,
                ];
                let y = [
                    r as f64 * mat.pitch_row_mm,
                    (r + 1) as f64 * mat.pitch_row_mm,
                ];
                *m.at_mut(r, c) = mat.read_cell(self.integral(x, y) / m.cell_area_mm2());
            }
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erf_reference_values() {
        // erf(0.5) = 0.520 499 877 8, erf(1) = 0.842 700 792 9, erf(2) = 0.995 322 265 0 (A&S Table 7.1)
        for (x, e) in [
            (0.5, 0.520_499_877_8),
            (1.0, 0.842_700_792_9),
            (2.0, 0.995_322_265_0),
            (-1.0, -0.842_700_792_9),
        ] {
            assert!((erf(x) - e).abs() < 2e-7, "{x}");
        }
    }

    #[test]
    fn closed_form_integral_matches_midpoint_quadrature() {
        let f = AnalyticField::cushion(&MatSpec::px100());
        // the rectangle's edges and the 1200-step grid align with the plateau's edges
        // (x 88.6–208.6, y from 200), so the midpoint rule is O(h²) accurate
        let cx = MatSpec::px100().size_mm().1 / 2.0;
        let (x, y) = ([cx - 140.0, cx - 20.0], [60.0, 300.0]);
        let n = 1200;
        let (hx, hy) = ((x[1] - x[0]) / n as f64, (y[1] - y[0]) / n as f64);
        let mut s = 0.0;
        for i in 0..n {
            for j in 0..n {
                s += f.pressure(x[0] + (i as f64 + 0.5) * hx, y[0] + (j as f64 + 0.5) * hy);
            }
        }
        s *= hx * hy;
        let exact = f.integral(x, y);
        assert!((s - exact).abs() / exact < 1e-6, "{s} vs {exact}");
    }
}
