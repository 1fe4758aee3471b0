//! Reader of uniaxial compression-test files (CSV).
//!
//! A test file is a table with one header line naming the columns *with their units*,
//! then one row per sample, e.g.
//!
//! ```text
//! # ISO 3386-1, 4 cycles, 100 mm/min
//! strain [%], stress [kPa]
//! 0.0, 0.0
//! 1.0, 0.42
//! ```
//!
//! Recognised columns (the first word of the header, case-insensitive):
//! `strain` (units `-`, `1`, `mm/mm`, `%`) with `stress` (`Pa`, `kPa`, `MPa`, `N/mm2`), or
//! `displacement`/`deflection` (`mm`, `cm`, `m`) with `force`/`load` (`N`, `kN`) and the specimen
//! size (ISO 3386-1 nominal stress = F / A₀, nominal strain = u / h₀); optional `cycle` (integer
//! cycle number) and `time`. Other columns are ignored. Lines starting with `#` and blank lines
//! are skipped. Fields are separated by commas, semicolons, tabs or blanks.
//!
//! Compression is reported positive: if the file uses the opposite sign (negative strains) both
//! columns are negated. Internally strain is a fraction and stress is in kPa.

use std::path::{Path, PathBuf};

use crate::FoamError;

/// Size of a block specimen in mm (ISO 3386-1: 100 × 100 × 50 mm, loaded across the 50 mm).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Specimen {
    pub width: f64,
    pub depth: f64,
    pub height: f64,
}

impl Specimen {
    /// The ISO 3386-1 test piece, 100 × 100 × 50 mm.
    pub const ISO_3386: Specimen = Specimen {
        width: 100.0,
        depth: 100.0,
        height: 50.0,
    };

    /// Loaded area A₀ in mm².
    pub fn area(&self) -> f64 {
        self.width * self.depth
    }

    /// Volume in mm³.
    pub fn volume(&self) -> f64 {
        self.area() * self.height
    }
}

impl std::str::FromStr for Specimen {
    type Err = FoamError;
    /// Parses `WxDxH` in mm, e.g. `100x100x50`.
    fn from_str(s: &str) -> Result<Self, FoamError> {
        let v: Vec<f64> = s
            .split(['x', 'X', '×'])
            .map(|p| p.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad_specimen(s))?;
        match v[..] {
            [width, depth, height] if v.iter().all(|x| x.is_finite() && *x > 0.0) => Ok(Specimen {
                width,
                depth,
                height,
            }),
            _ => Err(bad_specimen(s)),
        }
    }
}

fn bad_specimen(s: &str) -> FoamError {
    FoamError::Param(format!(
        "specimen '{s}': expected width x depth x height in mm, three positive numbers, e.g. 100x100x50"
    ))
}

/// One sample of the test, in compression-positive nominal strain (fraction) and stress (kPa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub strain: f64,
    pub stress: f64,
    /// Cycle number from a `cycle` column, if the file has one.
    pub cycle: Option<usize>,
    /// 1-based line in the file, for error messages.
    pub line: usize,
}

/// A compression test as read from a file.
#[derive(Clone, Debug)]
pub struct TestData {
    pub file: PathBuf,
    pub samples: Vec<Sample>,
    /// The specimen, when the file gave force and displacement.
    pub specimen: Option<Specimen>,
    /// Whether the file's sign convention was compression-negative (and was flipped).
    pub flipped: bool,
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Strain,
    Stress,
    Disp,
    Force,
    Cycle,
}

struct Column {
    kind: Kind,
    index: usize,
    /// Factor to strain fraction, kPa, mm or N.
    scale: f64,
}

impl TestData {
    /// Reads a test file; `specimen` is required when the file gives force and displacement.
    pub fn read(path: &Path, specimen: Option<Specimen>) -> Result<TestData, FoamError> {
        let text = std::fs::read_to_string(path).map_err(|source| FoamError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path, specimen)
    }

    /// Parses test-file text; `file` is used in error messages only.
    pub fn parse(
        text: &str,
        file: &Path,
        specimen: Option<Specimen>,
    ) -> Result<TestData, FoamError> {
        let err = |line: usize, msg: String| FoamError::Input {
            file: file.to_path_buf(),
            line,
            msg,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hline, header) = lines.next().ok_or_else(|| {
            err(
                1,
                "empty file: expected a header line such as 'strain [%], stress [kPa]'".into(),
            )
        })?;
        let cols = parse_header(header).map_err(|m| err(hline, m))?;
        let find = |k: Kind| cols.iter().find(|c| c.kind == k);
        let (x, y, by_force) = match (
            find(Kind::Strain),
            find(Kind::Stress),
            find(Kind::Disp),
            find(Kind::Force),
        ) {
            (Some(x), Some(y), _, _) => (x, y, false),
            (_, _, Some(x), Some(y)) => (x, y, true),
            _ => {
                return Err(err(
                    hline,
                    format!(
                        "header '{header}' lacks the columns: expected 'strain [..]' and 'stress [..]', or 'displacement [..]' and 'force [..]'"
                    ),
                ));
            }
        };
        let spec = match (by_force, specimen) {
            (true, Some(s)) => Some(s),
            (true, None) => {
                return Err(err(
                    hline,
                    "the file gives force and displacement: the specimen size is needed (e.g. --specimen 100x100x50)".into(),
                ))
            }
            (false, _) => None,
        };
        let cyc = find(Kind::Cycle);
        let ncols = cols.iter().map(|c| c.index).max().unwrap_or(0) + 1;
        let mut samples = Vec::new();
        for (ln, l) in lines {
            let f: Vec<&str> = split_fields(l);
            if f.len() < ncols {
                return Err(err(
                    ln,
                    format!(
                        "{} fields, expected at least {ncols} as in the header",
                        f.len()
                    ),
                ));
            }
            let num = |c: &Column| -> Result<f64, FoamError> {
                f[c.index]
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .map(|v| v * c.scale)
                    .ok_or_else(|| {
                        err(
                            ln,
                            format!(
                                "field {} is '{}', expected a number",
                                c.index + 1,
                                f[c.index]
                            ),
                        )
                    })
            };
            let (mut e, mut s) = (num(x)?, num(y)?);
            if let Some(sp) = spec {
                e /= sp.height;
                s = s / sp.area() * 1e3; // N/mm² = MPa → kPa
            }
            let cycle = match cyc {
                Some(c) => {
                    let v = num(c)?;
                    if v < 1.0 || v.fract() != 0.0 {
                        return Err(err(
                            ln,
                            format!("cycle '{}' is not a positive integer", f[c.index]),
                        ));
                    }
                    Some(v as usize)
                }
                None => None,
            };
            samples.push(Sample {
                strain: e,
                stress: s,
                cycle,
                line: ln,
            });
        }
        if samples.len() < 3 {
            return Err(err(
                hline,
                format!(
                    "only {} data rows after the header; a test needs many",
                    samples.len()
                ),
            ));
        }
        let (lo, hi) = samples.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
            (lo.min(p.strain), hi.max(p.strain))
        });
        let flipped = -lo > hi;
        if flipped {
            for p in &mut samples {
                p.strain = -p.strain;
                p.stress = -p.stress;
            }
        }
        Ok(TestData {
            file: file.to_path_buf(),
            samples,
            specimen: spec,
            flipped,
        })
    }
}

fn split_fields(l: &str) -> Vec<&str> {
    let sep: &[char] = if l.contains([',', ';', '\t']) {
        &[',', ';', '\t']
    } else {
        &[' ']
    };
    l.split(sep)
        .map(str::trim)
        .filter(|s| !s.is_empty() || sep[0] != ' ')
        .collect()
}

/// Parses the header into the recognised columns with their unit factors.
fn parse_header(header: &str) -> Result<Vec<Column>, String> {
    let mut cols = Vec::new();
    for (index, field) in split_header(header).into_iter().enumerate() {
        let (name, unit) = match field.find(['[', '(']) {
            Some(i) => {
                let close = if field.as_bytes()[i] == b'[' {
                    ']'
                } else {
                    ')'
                };
                let u = field[i + 1..].trim_end_matches(close).trim();
                (field[..i].trim(), Some(u))
            }
            None => (field.trim(), None),
        };
        let word = name
            .split([' ', '_'])
            .next()
            .unwrap_or("")
            .to_ascii_lowercase();
        let kind = match word.as_str() {
            "strain" => Kind::Strain,
            "stress" => Kind::Stress,
            "displacement" | "deflection" | "disp" => Kind::Disp,
            "force" | "load" => Kind::Force,
            "cycle" => Kind::Cycle,
            _ => continue,
        };
        let scale = match (kind, unit) {
            (Kind::Cycle, _) => 1.0,
            (_, None) | (_, Some("")) => {
                return Err(format!(
                    "column '{name}' has no unit: write it in brackets, e.g. '{name} [{}]'",
                    example_unit(kind)
                ));
            }
            (_, Some(u)) => unit_scale(kind, u).ok_or_else(|| {
                format!(
                    "column '{name}': unknown unit '{u}', expected one of {}",
                    known_units(kind)
                )
            })?,
        };
        if cols.iter().any(|c: &Column| c.kind == kind) {
            return Err(format!("column '{name}' appears twice"));
        }
        cols.push(Column { kind, index, scale });
    }
    Ok(cols)
}

fn split_header(h: &str) -> Vec<&str> {
    if h.contains([',', ';', '\t']) {
        h.split([',', ';', '\t']).map(str::trim).collect()
    } else {
        // blank-separated: keep "name [unit]" together
        let mut out = Vec::new();
        let mut start = None;
        let mut depth = 0;
        for (i, c) in h.char_indices() {
            match c {
                '[' | '(' => depth += 1,
                ']' | ')' => depth -= 1,
                _ => {}
            }
            if c == ' ' && depth == 0 {
                let next_is_unit = h[i..].trim_start().starts_with(['[', '(']);
                if let (Some(s), false) = (start, next_is_unit) {
                    out.push(h[s..i].trim());
                    start = None;
                }
            } else if start.is_none() {
                start = Some(i);
            }
        }
        if let Some(s) = start {
            out.push(h[s..].trim());
        }
        out
    }
}

fn unit_scale(kind: Kind, u: &str) -> Option<f64> {
    let u = u.replace(['²', '^'], "2").to_ascii_lowercase();
    match (kind, u.as_str()) {
        (Kind::Strain, "-" | "1" | "mm/mm" | "m/m") => Some(1.0),
        (Kind::Strain, "%") => Some(0.01),
        (Kind::Stress, "pa") => Some(1e-3),
        (Kind::Stress, "kpa") => Some(1.0),
        (Kind::Stress, "mpa" | "n/mm2") => Some(1e3),
        (Kind::Disp, "mm") => Some(1.0),
        (Kind::Disp, "cm") => Some(10.0),
        (Kind::Disp, "m") => Some(1e3),
        (Kind::Force, "n") => Some(1.0),
        (Kind::Force, "kn") => Some(1e3),
        _ => None,
    }
}

fn known_units(kind: Kind) -> &'static str {
    match kind {
        Kind::Strain => "-, 1, mm/mm, %",
        Kind::Stress => "Pa, kPa, MPa, N/mm2",
        Kind::Disp => "mm, cm, m",
        Kind::Force => "N, kN",
        Kind::Cycle => "none",
    }
}

fn example_unit(kind: Kind) -> &'static str {
    match kind {
        Kind::Strain => "%",
        Kind::Stress => "kPa",
        Kind::Disp => "mm",
        Kind::Force => "N",
        Kind::Cycle => "",
    }
}
