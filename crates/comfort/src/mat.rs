//! Pressure-mat models as configuration: grid, pitch and sensing range, and how a cell reads
//! a pressure (below the range → 0, above → saturated at the top of the range, or an "ideal"
//! mat without limits). Presets cover the mats of the thesis and of domain-facts §3.1; any
//! other mat is a small TOML file (see [`MatSpec::from_toml_str`]).

use serde::{Deserialize, Serialize};

/// What a cell reports for a pressure above its range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AboveRange {
    /// The cell reads the top of its range (real capacitive mats saturate).
    Saturate,
    /// The cell reads the true value (no upper limit).
    Pass,
}

/// A pressure mat: a `rows × cols` grid of square-or-rectangular cells.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MatSpec {
    /// Name shown in outputs (`"PX100:36.36.02"`).
    pub name: String,
    /// Cells along the mat's length.
    pub rows: usize,
    /// Cells across the mat.
    pub cols: usize,
    /// Pitch between row centres, mm.
    pub pitch_row_mm: f64,
    /// Pitch between column centres, mm.
    pub pitch_col_mm: f64,
    /// Lowest pressure the cells detect, kPa (below it a cell reads 0); 0 for an ideal mat.
    pub range_min_kpa: f64,
    /// Highest pressure of the range, kPa; `None` = unlimited.
    pub range_max_kpa: Option<f64>,
    /// What a cell reads above `range_max_kpa`.
    pub above_range: AboveRange,
    /// Accuracy as a fraction of full scale (informative), e.g. 0.10.
    pub accuracy_fs: Option<f64>,
}

/// A mat specification failed validation or parsing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MatError {
    /// The TOML text could not be parsed into a mat.
    #[error("mat file: {0}")]
    Parse(String),
    /// A field is out of its admissible range.
    #[error("mat '{name}': {what}")]
    Invalid {
        /// The mat's name.
        name: String,
        /// What is wrong.
        what: String,
    },
    /// No preset of that name.
    #[error(
        "unknown mat '{0}' (presets: px100, px100-48, lx100, conformat, ideal; or a .toml file)"
    )]
    Unknown(String),
}

impl MatSpec {
    /// XSENSOR PX100:36.36.02, the thesis' mat (thesis Table 3): 36 × 36 cells, 12.7 mm pitch
    /// (45.7 cm sensing area), range 0.14–2.7 N/cm² = 1.4–27 kPa, accuracy ±10 % FS.
    pub fn px100() -> Self {
        MatSpec {
            name: "PX100:36.36.02".into(),
            rows: 36,
            cols: 36,
            pitch_row_mm: 12.7,
            pitch_col_mm: 12.7,
            range_min_kpa: 1.4,
            range_max_kpa: Some(27.0),
            above_range: AboveRange::Saturate,
            accuracy_fs: Some(0.10),
        }
    }

    /// XSENSOR PX100:48.48.02 seat pad: 48 × 48 at 12.7 mm, ≈ 10–200 mmHg (1.3–26.7 kPa)
    /// (domain-facts §3.1, tagged unverified: range from the naming convention).
    pub fn px100_48() -> Self {
        MatSpec {
            name: "PX100:48.48.02".into(),
            rows: 48,
            cols: 48,
            range_min_kpa: 1.3,
            range_max_kpa: Some(26.7),
            ..Self::px100()
        }
    }

    /// XSENSOR LX100:36.36.02: 36 × 36 at 12.7 mm, export threshold 0.07 N/cm² = 0.7 kPa
    /// (domain-facts §3.1, pastebin pJLZuRQy); upper range taken as the PX100's 27 kPa [U].
    pub fn lx100() -> Self {
        MatSpec {
            name: "LX100:36.36.02".into(),
            range_min_kpa: 0.7,
            ..Self::px100()
        }
    }

    /// Tekscan CONFORMat 5330: 32 × 32 cells over ≈ 471 mm (14.7 mm pitch), up to ≈ 34 kPa
    /// (domain-facts §3.1, tagged unverified).
    pub fn conformat() -> Self {
        MatSpec {
            name: "Tekscan CONFORMat 5330".into(),
            rows: 32,
            cols: 32,
            pitch_row_mm: 471.0 / 32.0,
            pitch_col_mm: 471.0 / 32.0,
            range_min_kpa: 0.0,
            range_max_kpa: Some(34.0),
            above_range: AboveRange::Saturate,
            accuracy_fs: None,
        }
    }

    /// An ideal mat with the PX100 grid: no threshold, no saturation.
    pub fn ideal() -> Self {
        MatSpec {
            name: "ideal 36x36".into(),
            range_min_kpa: 0.0,
            range_max_kpa: None,
            above_range: AboveRange::Pass,
            accuracy_fs: None,
            ..Self::px100()
        }
    }

    /// A preset by name (case-insensitive): `px100`, `px100-48`, `lx100`, `conformat`, `ideal`.
    pub fn preset(name: &str) -> Result<Self, MatError> {
        match name.to_ascii_lowercase().as_str() {
            "px100" | "px100:36.36.02" => Ok(Self::px100()),
            "px100-48" | "px100:48.48.02" => Ok(Self::px100_48()),
            "lx100" | "lx100:36.36.02" => Ok(Self::lx100()),
            "conformat" | "conformat5330" | "tekscan" => Ok(Self::conformat()),
            "ideal" => Ok(Self::ideal()),
            _ => Err(MatError::Unknown(name.to_string())),
        }
    }

    /// A mat from TOML, with every field of [`MatSpec`] (e.g. `name = "X"`, `rows = 40`, …,
    /// `above_range = "saturate"`), validated.
    pub fn from_toml_str(text: &str) -> Result<Self, MatError> {
        let m: MatSpec = toml::from_str(text).map_err(|e| MatError::Parse(e.to_string()))?;
        m.validate()?;
        Ok(m)
    }

    /// Checks the admissible ranges: at least one cell, positive finite pitch, 0 ≤ min < max.
    pub fn validate(&self) -> Result<(), MatError> {
        let bad = |what: &str| {
            Err(MatError::Invalid {
                name: self.name.clone(),
                what: what.into(),
            })
        };
        if self.rows == 0 || self.cols == 0 || self.rows > 10_000 || self.cols > 10_000 {
            return bad("rows and cols must be 1..=10000");
        }
        if !(self.pitch_row_mm > 0.0
            && self.pitch_row_mm.is_finite()
            && self.pitch_col_mm > 0.0
            && self.pitch_col_mm.is_finite())
        {
            return bad("pitches must be positive (mm)");
        }
        if !(self.range_min_kpa >= 0.0 && self.range_min_kpa.is_finite()) {
            return bad("range_min_kpa must be >= 0");
        }
        if let Some(mx) = self.range_max_kpa
            && !(mx > self.range_min_kpa && mx.is_finite())
        {
            return bad("range_max_kpa must exceed range_min_kpa");
        }
        Ok(())
    }

    /// Length × width of the sensing area, mm.
    pub fn size_mm(&self) -> (f64, f64) {
        (
            self.rows as f64 * self.pitch_row_mm,
            self.cols as f64 * self.pitch_col_mm,
        )
    }

    /// What a cell reads for a true mean cell pressure `p` (kPa): 0 below the range,
    /// the top of the range above it (when saturating), else `p`.
    pub fn read_cell(&self, p: f64) -> f64 {
        if p < self.range_min_kpa || p <= 0.0 {
            return 0.0;
        }
        match (self.range_max_kpa, self.above_range) {
            (Some(mx), AboveRange::Saturate) if p > mx => mx,
            _ => p,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn px100_matches_thesis_table_3() {
        let m = MatSpec::px100();
        let (l, w) = m.size_mm();
        // "Sensing Area 45.7cm×45.7cm", "Spatial Resolution 12.7mm", 1296 points
        assert!((l - 457.2).abs() < 1e-9 && (w - 457.2).abs() < 1e-9);
        assert_eq!(m.rows * m.cols, 1296);
        assert_eq!(m.read_cell(1.0), 0.0);
        assert_eq!(m.read_cell(10.0), 10.0);
        assert_eq!(m.read_cell(40.0), 27.0);
        assert_eq!(MatSpec::ideal().read_cell(40.0), 40.0);
    }

    #[test]
    fn toml_round_trip_and_validation() {
        let m = MatSpec::conformat();
        let text = toml::to_string(&m).unwrap();
        assert_eq!(MatSpec::from_toml_str(&text).unwrap(), m);
        let bad = text.replace("rows = 32", "rows = 0");
        assert!(matches!(
            MatSpec::from_toml_str(&bad),
            Err(MatError::Invalid { .. })
        ));
        assert!(matches!(
            MatSpec::from_toml_str("name = 3"),
            Err(MatError::Parse(_))
        ));
        assert!(MatSpec::preset("nope").is_err());
    }
}
