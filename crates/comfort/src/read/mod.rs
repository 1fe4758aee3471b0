//! Readers for pressure-mat exports: a plain CSV matrix, the XSENSOR X3 text/CSV export and
//! the Tekscan ASCII export (layouts: domain-facts §3.3). One frame or many; each frame may
//! hold several sensors (seat and backrest). Values are converted to kPa on reading.
//!
//! Readers never panic on bad input: a malformed file gives a [`ReadError`] carrying the
//! line and column (1-based) and what was expected there.

mod csv_matrix;
mod tekscan;
pub mod text;
mod xsensor;

use crate::map::PressureMap;
use crate::units::PressureUnit;
use serde::Serialize;

/// A malformed export: where (1-based line, column; 0 = whole file) and what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}:{column}: {message}")]
pub struct ReadError {
    /// The file name ("<input>" until [`ReadError::in_file`] sets it).
    pub file: String,
    /// 1-based line number (0 when the error concerns the whole file).
    pub line: usize,
    /// 1-based column (0 when the error concerns the whole line).
    pub column: usize,
    /// What was wrong and what was expected.
    pub message: String,
}

impl ReadError {
    /// An error at a line and column of the current input.
    pub fn at(line: usize, column: usize, message: impl Into<String>) -> Self {
        ReadError {
            file: "<input>".into(),
            line,
            column,
            message: message.into(),
        }
    }

    /// The same error, naming the file it was found in.
    pub fn in_file(mut self, file: &str) -> Self {
        self.file = file.to_string();
        self
    }
}

/// Which export layout a file follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    /// Rows of numbers, one mat row per line; blank lines separate frames.
    CsvMatrix,
    /// XSENSOR X3 export: `Frame:` blocks of `Sensor:` blocks with summary headers.
    XsensorX3,
    /// Tekscan ASCII export: `KEY value` header, then `Frame N` blocks.
    Tekscan,
}

/// The totals a vendor writes in a frame's sensor header, converted to kPa, cm², N.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct VendorTotals {
    /// "Average Pressure" (mean of loaded cells), kPa.
    pub mean_loaded_kpa: Option<f64>,
    /// "Peak Pressure", kPa.
    pub peak_kpa: Option<f64>,
    /// "Minimum Pressure" (lowest loaded cell), kPa.
    pub min_loaded_kpa: Option<f64>,
    /// "Contact Area", cm².
    pub contact_area_cm2: Option<f64>,
    /// "Est. Load", N.
    pub load_n: Option<f64>,
    /// "COP Row", 1-based cells.
    pub cop_row: Option<f64>,
    /// "COP Column", 1-based cells.
    pub cop_col: Option<f64>,
}

/// One sensor's map in one frame, with the vendor's header totals when the export has them.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorFrame {
    /// The sensor's name (`"PX100:36.36.02 S0240"`), or `"mat"` when the file names none.
    pub name: String,
    /// The pressure map (kPa).
    pub map: PressureMap,
    /// Totals written by the vendor in the frame header.
    pub vendor: Option<VendorTotals>,
}

/// One frame: its number as written in the file and its sensors in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Frame number (1-based, as in the export).
    pub number: usize,
    /// Sensors of this frame, in file order (XSENSOR: seat first, backrest second).
    pub sensors: Vec<SensorFrame>,
}

/// A whole export: format, the unit its values were written in, and its frames.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    /// The detected (or requested) layout.
    pub format: Format,
    /// The unit of the file's values (maps are held in kPa).
    pub unit: PressureUnit,
    /// The frames, in file order.
    pub frames: Vec<Frame>,
}

/// What a reader needs to know that a plain matrix does not say.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReadOptions {
    /// Unit of a file that does not name one (default kPa).
    pub unit: Option<PressureUnit>,
    /// Cell pitch (row, column) in mm for a file that does not give it (default 12.7 mm, PX100).
    pub pitch_mm: (f64, f64),
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            unit: None,
            pitch_mm: (12.7, 12.7),
        }
    }
}

/// Guesses the layout from the first lines: Tekscan keys (`ROW_SPACING`, `SENSEL_AREA`,
/// `DATA_TYPE`, `ASCII_DATA`, `SENSOR_TYPE`, `COLS`, `START_FRAME`, …), XSENSOR labels (`Sensels`,
/// `Sensor`), whichever comes first; else a matrix.
pub fn detect(text: &str) -> Format {
    for line in text.lines().take(200) {
        let l = line
            .trim_start_matches('\u{feff}')
            .trim()
            .trim_start_matches('"')
            .to_ascii_uppercase();
        let key = l
            .split(|c: char| c.is_whitespace() || matches!(c, ',' | ';' | ':' | '"'))
            .next()
            .unwrap_or("");
        if matches!(
            key,
            "ROW_SPACING"
                | "COL_SPACING"
                | "SENSEL_AREA"
                | "DATA_TYPE"
                | "ASCII_DATA"
                | "SENSOR_TYPE"
                | "COLS"
                | "START_FRAME"
                | "END_FRAME"
                | "NOISE_THRESHOLD"
                | "SECONDS_PER_FRAME"
                | "MAP_VERSION"
                | "HW_TYPE"
        ) {
            return Format::Tekscan;
        }
        if matches!(key, "SENSELS" | "SENSOR") {
            return Format::XsensorX3;
        }
    }
    Format::CsvMatrix
}

/// Reads an export, detecting its layout.
pub fn read_str(text: &str, opts: &ReadOptions) -> Result<Recording, ReadError> {
    read_as(detect(text), text, opts)
}

/// Reads an export in a given layout.
pub fn read_as(format: Format, text: &str, opts: &ReadOptions) -> Result<Recording, ReadError> {
    let rec = match format {
        Format::CsvMatrix => csv_matrix::read(text, opts)?,
        Format::XsensorX3 => xsensor::read(text, opts)?,
        Format::Tekscan => tekscan::read(text, opts)?,
    };
    if rec.frames.is_empty() {
        return Err(ReadError::at(0, 0, "no frame found in the file"));
    }
    Ok(rec)
}

/// Reads bytes (e.g. a file's content): rejects non-UTF-8 text with the line of the first bad byte.
pub fn read_bytes(bytes: &[u8], opts: &ReadOptions) -> Result<Recording, ReadError> {
    match std::str::from_utf8(bytes) {
        Ok(t) => read_str(t, opts),
        Err(e) => {
            let good = &bytes[..e.valid_up_to()];
            let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
            let column = good.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
            Err(ReadError::at(line, column, "the file is not UTF-8 text"))
        }
    }
}

/// Reads a file, naming it in any error.
pub fn read_file(path: &std::path::Path, opts: &ReadOptions) -> Result<Recording, ReadError> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path)
        .map_err(|e| ReadError::at(0, 0, format!("cannot read: {e}")).in_file(&name))?;
    read_bytes(&bytes, opts).map_err(|e| e.in_file(&name))
}

/// Largest cell value accepted, in the file's unit (1e6 psi ≈ 7 GPa): keeps totals finite.
const MAX_VALUE: f64 = 1e6;

/// A cell value checked for a pressure: finite, not negative, not absurdly large.
pub(crate) fn check_pressure(v: f64, line: usize, column: usize) -> Result<f64, ReadError> {
    if v < 0.0 {
        return Err(ReadError::at(
            line,
            column,
            format!("negative pressure {v}; expected a value >= 0"),
        ));
    }
    if v > MAX_VALUE {
        return Err(ReadError::at(
            line,
            column,
            format!("pressure {v} is implausibly large; expected at most {MAX_VALUE:e}"),
        ));
    }
    Ok(v)
}

/// Parses one row of `cols` cells (converted to kPa with `unit`); blanks become `NaN`.
pub(crate) fn parse_row(
    line: &text::Line,
    cols: usize,
    unit: PressureUnit,
    out: &mut Vec<f64>,
) -> Result<(), ReadError> {
    // one empty field past the last column is a trailing separator, not a cell
    let n = match line.fields.len() {
        k if k == cols + 1 && line.fields[cols].text.is_empty() && !line.fields[cols].quoted => {
            cols
        }
        k => k,
    };
    if n != cols {
        return Err(ReadError::at(
            line.number,
            line.fields
                .get(cols)
                .map_or(line.raw.chars().count() + 1, |f| f.column),
            format!(
                "expected {cols} values in this row, found {}",
                line.fields.len()
            ),
        ));
    }
    for f in &line.fields[..cols] {
        match text::parse_cell(f, line.sep, line.number)? {
            Some(v) => out.push(unit.to_kpa(check_pressure(v, line.number, f.column)?)),
            None => out.push(f64::NAN),
        }
    }
    Ok(())
}

impl Recording {
    /// The mean map of each sensor over frames `first..=last` (1-based positions in the file;
    /// `None` = all frames), in sensor order. Error if the window is empty or out of range, or
    /// if a sensor changes size between frames.
    pub fn window_mean(
        &self,
        window: Option<(usize, usize)>,
    ) -> Result<Vec<(String, PressureMap)>, ReadError> {
        let (a, b) = window.unwrap_or((1, self.frames.len()));
        if a == 0 || a > b || b > self.frames.len() {
            return Err(ReadError::at(
                0,
                0,
                format!(
                    "frame window {a}..{b} is outside the file's 1..{}",
                    self.frames.len()
                ),
            ));
        }
        let frames = &self.frames[a - 1..b];
        let n = frames.iter().map(|f| f.sensors.len()).min().unwrap_or(0);
        (0..n)
            .map(|s| {
                let maps: Vec<&PressureMap> = frames.iter().map(|f| &f.sensors[s].map).collect();
                let mean = PressureMap::mean_of(&maps).ok_or_else(|| {
                    ReadError::at(
                        0,
                        0,
                        format!("sensor {} changes size between frames", s + 1),
                    )
                })?;
                Ok((frames[0].sensors[s].name.clone(), mean))
            })
            .collect()
    }
}

/// How far our totals are from the vendor's header totals: the largest absolute difference
/// over the quantities the header gives, each in the header's own rounding unit (kPa for
/// pressures, cm², N, cells); `None` when the header has no totals.
pub fn vendor_difference(t: &crate::map::MapTotals, v: &VendorTotals) -> Option<f64> {
    let pairs = [
        (v.mean_loaded_kpa, t.mean_loaded_kpa),
        (v.peak_kpa, t.peak_kpa),
        (v.min_loaded_kpa, t.min_loaded_kpa),
        (v.contact_area_cm2, t.contact_area_cm2),
        (v.load_n, t.load_n),
        (v.cop_row, t.cop_row),
        (v.cop_col, t.cop_col),
    ];
    pairs
        .iter()
        .filter_map(|(a, b)| a.map(|a| (a - b).abs()))
        .reduce(f64::max)
}
