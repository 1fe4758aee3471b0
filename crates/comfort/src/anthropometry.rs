//! The occupant dimensions the body map is scaled by, estimated from stature and mass.
//!
//! Linear least-squares regressions `d = a + b·stature[mm] + c·mass[kg]` fitted on the public
//! ANSUR II survey (Gordon et al. 2014, NATICK/TR-15/007; 4 082 men, 1 986 women; shared
//! `reference/anthropometry/`), one per sex [D]. Residual standard deviations are 14–22 mm.
//! The fit is repeated from the CSV files by the test `regressions_match_ansur_ii` when the
//! shared folder is present.
//!
//! | dimension (ANSUR II variable) | role in the body map |
//! |---|---|
//! | buttock–popliteal length (`buttockpopliteallength`) | cushion "thigh length" (Table 4 V %) |
//! | hip breadth, sitting (`hipbreadthsitting`) | cushion "hip width" (Table 4 H %) |
//! | sitting acromion height = `sittingheight − stature + acromialheight` | backrest height |
//! | biacromial breadth (`biacromialbreadth`) | backrest width |

use serde::Serialize;

/// Sex of the regression used (the ANSUR II files are split by sex).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sex {
    /// ANSUR II male sample.
    Male,
    /// ANSUR II female sample.
    Female,
}

/// Regression coefficients (a [mm], b [mm/mm], c [mm/kg]) for male and female samples.
/// Order: thigh length, hip width, back height, shoulder width.
const COEF_MALE: [[f64; 3]; 4] = [
    [-11.39121, 0.28059, 0.25179],
    [261.42454, -0.02716, 1.93594],
    [124.88879, 0.24589, 0.53896],
    [204.58907, 0.09168, 0.58554],
];
const COEF_FEMALE: [[f64; 3]; 4] = [
    [11.30989, 0.26097, 0.72062],
    [305.5847, -0.0524, 2.63754],
    [141.18478, 0.24775, 0.27458],
    [131.98907, 0.12829, 0.36067],
];

/// An occupant: stature (mm), mass (kg), sex; and the body-map dimensions derived from them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Occupant {
    /// Stature, mm.
    pub stature_mm: f64,
    /// Body mass, kg.
    pub mass_kg: f64,
    /// Which regression applies.
    pub sex: Sex,
}

/// Body-map reference dimensions, mm.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MapDimensions {
    /// Cushion map length (buttock–popliteal length), mm.
    pub thigh_length_mm: f64,
    /// Cushion map width (hip breadth sitting), mm.
    pub hip_width_mm: f64,
    /// Backrest map height (sitting acromion height), mm.
    pub back_height_mm: f64,
    /// Backrest map width (biacromial breadth), mm.
    pub shoulder_width_mm: f64,
}

/// Stature or mass outside the range the regressions were fitted on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("occupant {what} = {value} is outside the admissible range {lo}..{hi}")]
pub struct OccupantError {
    /// Which quantity.
    pub what: &'static str,
    /// The value given.
    pub value: f64,
    /// Lowest admissible.
    pub lo: f64,
    /// Highest admissible.
    pub hi: f64,
}

impl Occupant {
    /// An occupant with stature in mm (1 300–2 200) and mass in kg (35–200).
    pub fn new(stature_mm: f64, mass_kg: f64, sex: Sex) -> Result<Self, OccupantError> {
        if !(1300.0..=2200.0).contains(&stature_mm) {
            return Err(OccupantError {
                what: "stature [mm]",
                value: stature_mm,
                lo: 1300.0,
                hi: 2200.0,
            });
        }
        if !(35.0..=200.0).contains(&mass_kg) {
            return Err(OccupantError {
                what: "mass [kg]",
                value: mass_kg,
                lo: 35.0,
                hi: 200.0,
            });
        }
        Ok(Occupant {
            stature_mm,
            mass_kg,
            sex,
        })
    }

    /// The ANSUR II male median, 1 755 mm and 84.6 kg (domain-facts §4.1), the default.
    pub fn m50() -> Self {
        Occupant {
            stature_mm: 1755.0,
            mass_kg: 84.6,
            sex: Sex::Male,
        }
    }

    /// The body-map dimensions from the regressions of the module doc.
    pub fn dimensions(&self) -> MapDimensions {
        let c = match self.sex {
            Sex::Male => &COEF_MALE,
            Sex::Female => &COEF_FEMALE,
        };
        let f = |k: usize| c[k][0] + c[k][1] * self.stature_mm + c[k][2] * self.mass_kg;
        MapDimensions {
            thigh_length_mm: f(0),
            hip_width_mm: f(1),
            back_height_mm: f(2),
            shoulder_width_mm: f(3),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Refits the regressions from the ANSUR II CSV files (shared reference data) by the normal
    /// equations and compares with the embedded coefficients; skipped when the files are absent.
    #[test]
    fn regressions_match_ansur_ii() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../../shared/reference/anthropometry");
        for (file, coef) in [
            ("ANSUR_II_MALE_Public.csv", &COEF_MALE),
            ("ANSUR_II_FEMALE_Public.csv", &COEF_FEMALE),
        ] {
            let Ok(bytes) = std::fs::read(dir.join(file)) else {
                eprintln!("skipping: {file} not found");
                return;
            };
            let text = String::from_utf8_lossy(&bytes);
            let mut it = text.lines();
            let head: Vec<&str> = it.next().unwrap().split(',').collect();
            let col = |n: &str| {
                head.iter()
                    .position(|h| h.trim_start_matches('\u{feff}') == n)
                    .unwrap()
            };
            let (s, w, bp, hb, sh, ah, ba) = (
                col("stature"),
                col("weightkg"),
                col("buttockpopliteallength"),
                col("hipbreadthsitting"),
                col("sittingheight"),
                col("acromialheight"),
                col("biacromialbreadth"),
            );
            let mut ata = [[0.0; 3]; 3];
            let mut aty = [[0.0; 3]; 4];
            for l in it {
                let v: Vec<&str> = l.split(',').collect();
                let g = |i: usize| v[i].parse::<f64>().unwrap();
                let x = [1.0, g(s), g(w) / 10.0];
                let ys = [g(bp), g(hb), g(sh) - g(s) + g(ah), g(ba)];
                for i in 0..3 {
                    for j in 0..3 {
                        ata[i][j] += x[i] * x[j];
                    }
                    for k in 0..4 {
                        aty[k][i] += x[i] * ys[k];
                    }
                }
            }
            for k in 0..4 {
                let sol = solve3(ata, aty[k]);
                // Compare predictions at m50-like inputs (coefficients were printed rounded).
                for (st, m) in [(1600.0, 60.0), (1755.0, 84.6), (1900.0, 110.0)] {
                    let p = |c: [f64; 3]| c[0] + c[1] * st + c[2] * m;
                    assert!(
                        (p(sol) - p(coef[k])).abs() < 0.05,
                        "{file} dim {k}: {:?} vs {:?}",
                        sol,
                        coef[k]
                    );
                }
            }
        }
    }

    // Gaussian elimination with partial pivoting reads clearest with explicit indices.
    #[allow(clippy::needless_range_loop)]
    fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> [f64; 3] {
        for i in 0..3 {
            let p = (i..3)
                .max_by(|&x, &y| a[x][i].abs().total_cmp(&a[y][i].abs()))
                .unwrap();
            a.swap(i, p);
            b.swap(i, p);
            for r in i + 1..3 {
                let f = a[r][i] / a[i][i];
                for c in i..3 {
                    a[r][c] -= f * a[i][c];
                }
                b[r] -= f * b[i];
            }
        }
        let mut x = [0.0; 3];
        for i in (0..3).rev() {
            x[i] = (b[i] - (i + 1..3).map(|c| a[i][c] * x[c]).sum::<f64>()) / a[i][i];
        }
        x
    }

    #[test]
    fn m50_dimensions_near_ansur_medians() {
        let d = Occupant::m50().dimensions();
        // ANSUR II male medians (domain-facts §4.1): buttock–popliteal 502, hip breadth sitting 378.
        assert!((d.thigh_length_mm - 502.0).abs() < 8.0, "{d:?}");
        assert!((d.hip_width_mm - 378.0).abs() < 8.0, "{d:?}");
        assert!(Occupant::new(1755.0, 20.0, Sex::Male).is_err());
    }
}
