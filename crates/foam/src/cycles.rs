//! Load/unload cycles of a compression test: branches, their average curve, hysteresis and CV40.
//!
//! ISO 3386-1 evaluates the **4th** loading cycle (the first three condition the foam). For
//! each cycle we report the energy put in on loading, W_in = ∫ σ dε (loading branch), the
//! energy returned on unloading, W_ret = ∫ σ dε (unloading branch), and the hysteresis loss
//! 100 (W_in − W_ret)/W_in in % (thesis §"Hysteresis", Fig. 12). Energies are per unit
//! volume: kPa × strain = kJ/m³. CV40 is the compression stress value at 40 % compression
//! on the loading branch (ISO 3386-1), in kPa. The curve fitted by HYPERFOAM is the average of
//! loading and unloading at equal strain, as in the thesis ("the identification is carried
//! out on the average value between loading and unloading").

use crate::FoamError;
use crate::testfile::{Sample, TestData};

/// One monotonic branch: compression strain (fraction) and stress (kPa), file lines it spans.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch {
    pub strain: Vec<f64>,
    pub stress: Vec<f64>,
    pub first_line: usize,
    pub last_line: usize,
}

impl Branch {
    fn from(s: &[Sample]) -> Branch {
        Branch {
            strain: s.iter().map(|p| p.strain).collect(),
            stress: s.iter().map(|p| p.stress).collect(),
            first_line: s[0].line,
            last_line: s[s.len() - 1].line,
        }
    }

    /// |∫ σ dε| over the branch by the trapezoidal rule, kJ/m³ for kPa.
    pub fn energy(&self) -> f64 {
        let (e, s) = (&self.strain, &self.stress);
        (1..e.len())
            .map(|i| 0.5 * (s[i] + s[i - 1]) * (e[i] - e[i - 1]))
            .sum::<f64>()
            .abs()
    }

    /// Stress at strain `x` by linear interpolation; `None` outside the branch.
    pub fn stress_at(&self, x: f64) -> Option<f64> {
        interp(&self.strain, &self.stress, x)
    }
}

/// Linear interpolation on a monotonic (increasing or decreasing, ties allowed) abscissa.
fn interp(xs: &[f64], ys: &[f64], x: f64) -> Option<f64> {
    let rising = xs[xs.len() - 1] >= xs[0];
    (1..xs.len()).find_map(|i| {
        let (a, b) = if rising {
            (xs[i - 1], xs[i])
        } else {
            (xs[i], xs[i - 1])
        };
        let (ya, yb) = if rising {
            (ys[i - 1], ys[i])
        } else {
            (ys[i], ys[i - 1])
        };
        (a <= x && x <= b).then(|| {
            if b > a {
                ya + (yb - ya) * (x - a) / (b - a)
            } else {
                0.5 * (ya + yb)
            }
        })
    })
}

/// One load/unload cycle (the unloading branch is absent if the test stops at the peak).
#[derive(Clone, Debug, PartialEq)]
pub struct Cycle {
    /// 1-based cycle number.
    pub number: usize,
    pub loading: Branch,
    pub unloading: Option<Branch>,
}

/// What a cycle gives: hysteresis and hardness figures.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CycleSummary {
    pub cycle: usize,
    /// Largest compression strain of the cycle (fraction).
    pub peak_strain: f64,
    /// Stress at the peak, kPa.
    pub peak_stress_kpa: f64,
    /// Energy in on loading, kJ/m³.
    pub energy_in_kj_m3: f64,
    /// Energy returned on unloading, kJ/m³ (absent without an unloading branch).
    pub energy_returned_kj_m3: Option<f64>,
    /// Hysteresis loss 100 (W_in − W_ret)/W_in, %.
    pub hysteresis_loss_percent: Option<f64>,
    /// Compression stress value at 40 % strain on loading (ISO 3386-1), kPa.
    pub cv40_kpa: Option<f64>,
}

impl Cycle {
    /// Hysteresis and CV40 of the cycle.
    pub fn summary(&self) -> CycleSummary {
        let w_in = self.loading.energy();
        let w_ret = self.unloading.as_ref().map(Branch::energy);
        let i_peak = self.loading.strain.len() - 1;
        CycleSummary {
            cycle: self.number,
            peak_strain: self.loading.strain[i_peak],
            peak_stress_kpa: self.loading.stress[i_peak],
            energy_in_kj_m3: w_in,
            energy_returned_kj_m3: w_ret,
            hysteresis_loss_percent: w_ret.map(|r| 100.0 * (w_in - r) / w_in),
            cv40_kpa: self.loading.stress_at(0.40),
        }
    }

    /// Average of loading and unloading at equal strain on `n` evenly spaced strains over the
    /// range both branches cover; the loading branch alone if there is no unloading.
    pub fn average_curve(&self, n: usize) -> Curve {
        let l = &self.loading;
        let (lo, hi, un) = match &self.unloading {
            Some(u) => (
                l.strain[0].max(u.strain[u.strain.len() - 1]),
                l.strain[l.strain.len() - 1],
                Some(u),
            ),
            None => (l.strain[0], l.strain[l.strain.len() - 1], None),
        };
        let strain: Vec<f64> = (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect();
        let stress = strain
            .iter()
            .map(|&x| {
                let a = l.stress_at(x).unwrap_or(0.0);
                un.and_then(|u| u.stress_at(x)).map_or(a, |b| 0.5 * (a + b))
            })
            .collect();
        Curve { strain, stress }
    }
}

/// A nominal stress–strain curve, compression positive (strain fraction, stress kPa).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Curve {
    pub strain: Vec<f64>,
    pub stress: Vec<f64>,
}

/// Splits a test into cycles.
///
/// With a `cycle` column the rows of each cycle load up to their largest strain and unload
/// from there. Without it, turning points are the reversals of strain larger than 5 % of the
/// strain range of the whole test; a smaller reversal is an error (non-monotonic strain
/// within a branch), reported with its line.
pub fn split_cycles(t: &TestData) -> Result<Vec<Cycle>, FoamError> {
    let s = &t.samples;
    let groups: Vec<&[Sample]> = if s[0].cycle.is_some() {
        let mut g = Vec::new();
        let mut start = 0;
        for i in 1..=s.len() {
            if i == s.len() || s[i].cycle != s[start].cycle {
                if i < s.len() && s[i].cycle < s[start].cycle {
                    return Err(input(
                        t,
                        s[i].line,
                        format!(
                            "cycle {} after cycle {}: cycles must be in order",
                            s[i].cycle.unwrap_or(0),
                            s[start].cycle.unwrap_or(0)
                        ),
                    ));
                }
                g.push(&s[start..i]);
                start = i;
            }
        }
        g
    } else {
        auto_groups(s)
    };
    let mut cycles = Vec::new();
    for g in groups {
        let i_peak = (0..g.len()).fold(0, |b, i| if g[i].strain > g[b].strain { i } else { b });
        check_monotonic(t, &g[..=i_peak], true)?;
        check_monotonic(t, &g[i_peak..], false)?;
        if i_peak == 0 {
            continue; // an unloading-only start (test began at the peak)
        }
        cycles.push(Cycle {
            number: cycles.len() + 1,
            loading: Branch::from(&g[..=i_peak]),
            unloading: (i_peak + 1 < g.len()).then(|| Branch::from(&g[i_peak..])),
        });
    }
    Ok(cycles)
}

/// Groups samples into cycles at the strain minima between reversals larger than 5 % of the range.
fn auto_groups(s: &[Sample]) -> Vec<&[Sample]> {
    let (lo, hi) = s.iter().fold((f64::MAX, f64::MIN), |(a, b), p| {
        (a.min(p.strain), b.max(p.strain))
    });
    let tol = 0.05 * (hi - lo);
    let mut cuts = vec![0];
    let (mut rising, mut ext) = (true, 0usize);
    for i in 1..s.len() {
        if rising {
            if s[i].strain >= s[ext].strain {
                ext = i;
            } else if s[ext].strain - s[i].strain > tol {
                rising = false;
                ext = i;
            }
        } else if s[i].strain <= s[ext].strain {
            ext = i;
        } else if s[i].strain - s[ext].strain > tol {
            cuts.push(ext); // a minimum: the next cycle starts here
            rising = true;
            ext = i;
        }
    }
    cuts.push(s.len());
    cuts.windows(2)
        .map(|w| &s[w[0]..w[1].max(w[0] + 1)])
        .collect()
}

fn check_monotonic(t: &TestData, b: &[Sample], rising: bool) -> Result<(), FoamError> {
    for w in b.windows(2) {
        let bad = if rising {
            w[1].strain < w[0].strain
        } else {
            w[1].strain > w[0].strain
        };
        if bad {
            let what = if rising { "loading" } else { "unloading" };
            return Err(input(
                t,
                w[1].line,
                format!(
                    "non-monotonic strain within a {what} branch: {:.6} after {:.6} (line {})",
                    w[1].strain, w[0].strain, w[0].line
                ),
            ));
        }
    }
    Ok(())
}

fn input(t: &TestData, line: usize, msg: String) -> FoamError {
    FoamError::Input {
        file: t.file.clone(),
        line,
        msg,
    }
}

/// Picks cycle `n` (1-based); an error naming the last line if the test has fewer cycles.
pub fn select_cycle(t: &TestData, cycles: &[Cycle], n: usize) -> Result<Cycle, FoamError> {
    if n == 0 {
        return Err(FoamError::Param("cycle numbers start at 1".into()));
    }
    cycles.get(n - 1).cloned().ok_or_else(|| {
        input(
            t,
            t.samples.last().map_or(1, |p| p.line),
            format!(
                "cycle {n} was asked for (ISO 3386-1 evaluates the 4th), but the file ends after {} complete or partial cycle(s)",
                cycles.len()
            ),
        )
    })
}
