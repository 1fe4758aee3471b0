//! Tekscan ASCII export (domain-facts §3.3; keys as parsed by public readers such as
//! tassos/tekscan-analysis `readTekscan.m`): a header of `KEY value [unit]` lines (`ROWS`,
//! `COLS`, `ROW_SPACING 1.47 cm`, `COL_SPACING`, `SENSEL_AREA`, `UNITS`, `START_FRAME`,
//! `END_FRAME`, …; CSV variant `KEY,value`), ended by a line whose first cell ends in `@@`
//! (`ASCII_DATA @@`) or by the first frame; then `Frame N` lines each followed by `ROWS` lines
//! of `COLS` comma-separated values. Spacings without a unit are in cm (Tekscan's default).

use super::text::{self, is_end_marker, key_values, parse_number};
use super::{Format, Frame, ReadError, ReadOptions, Recording, SensorFrame, parse_row};
use crate::map::PressureMap;
use crate::units::PressureUnit;

pub(super) fn read(input: &str, opts: &ReadOptions) -> Result<Recording, ReadError> {
    let lines = text::lines(input);
    let (mut rows, mut cols) = (None::<usize>, None::<usize>);
    let (mut row_mm, mut col_mm) = (None::<f64>, None::<f64>);
    let mut unit = None::<PressureUnit>;
    let (mut start, mut end) = (None::<(f64, usize)>, None::<f64>);
    let mut frames: Vec<Frame> = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let line = &lines[i];
        i += 1;
        if is_end_marker(&line.raw) {
            if frames.is_empty() {
                continue; // a bare `@@` closing the header
            }
            break;
        }
        let (label, vals) = key_values(line);
        let key = label.trim().to_ascii_uppercase();
        let first_cell = line.fields.first().map_or("", |f| f.text.as_str());
        if first_cell.ends_with("@@") && frames.is_empty() {
            continue; // end of the metadata block
        }
        let num = |k: usize| -> Result<f64, ReadError> {
            let f = vals.get(k).ok_or_else(|| {
                ReadError::at(
                    line.number,
                    line.raw.len() + 1,
                    format!("expected a value after '{label}'"),
                )
            })?;
            parse_number(f, if f.quoted { Some(',') } else { None }, line.number)
        };
        let count = |k: usize| -> Result<usize, ReadError> {
            let n = num(k)?;
            if n < 1.0 || n.fract() != 0.0 || n > 10_000.0 {
                return Err(ReadError::at(
                    line.number,
                    vals[k].column,
                    format!("expected a whole number 1..10000 for {key}, found {n}"),
                ));
            }
            Ok(n as usize)
        };
        let spacing = |v: f64| -> Result<f64, ReadError> {
            let u = vals
                .get(1)
                .map_or("cm".to_string(), |f| f.text.to_ascii_lowercase());
            let k = match u.as_str() {
                "cm" => 10.0,
                "mm" => 1.0,
                "in" | "inch" | "inches" => 25.4,
                _ => {
                    return Err(ReadError::at(
                        line.number,
                        vals[1].column,
                        format!("unknown length unit '{u}' (expected cm, mm or in)"),
                    ));
                }
            };
            Ok(v * k)
        };
        let frame_word = key.split_whitespace().next().unwrap_or("");
        if frame_word == "FRAME" {
            let n = match key.split_whitespace().nth(1) {
                Some(t) => t.parse::<f64>().ok(),
                None => vals
                    .first()
                    .and_then(|f| f.text.split_whitespace().next())
                    .and_then(|t| t.parse::<f64>().ok()),
            }
            .ok_or_else(|| {
                ReadError::at(
                    line.number,
                    label.len() + 2,
                    "expected a frame number after 'Frame'",
                )
            })?;
            let r =
                rows.ok_or_else(|| ReadError::at(line.number, 1, "frame before the ROWS header"))?;
            let c =
                cols.ok_or_else(|| ReadError::at(line.number, 1, "frame before the COLS header"))?;
            let u = unit.or(opts.unit).ok_or_else(|| {
                ReadError::at(line.number, 1, "no UNITS header and no unit given")
            })?;
            let mut kpa = Vec::new();
            for k in 0..r {
                let data = lines
                    .get(i)
                    .filter(|l| !is_end_marker(&l.raw))
                    .ok_or_else(|| {
                        ReadError::at(
                            line.number,
                            0,
                            format!("expected {r} rows after this frame line, found {k}"),
                        )
                    })?;
                parse_row(data, c, u, &mut kpa)?;
                i += 1;
            }
            let map = PressureMap {
                rows: r,
                cols: c,
                pitch_row_mm: row_mm.unwrap_or(opts.pitch_mm.0),
                pitch_col_mm: col_mm.unwrap_or(opts.pitch_mm.1),
                kpa,
            };
            frames.push(Frame {
                number: n.max(0.0) as usize,
                sensors: vec![SensorFrame {
                    name: "mat".into(),
                    map,
                    vendor: None,
                }],
            });
            continue;
        }
        if !frames.is_empty() {
            return Err(ReadError::at(
                line.number,
                1,
                "unexpected line between frames; expected 'Frame N'",
            ));
        }
        match key.as_str() {
            "ROWS" => rows = Some(count(0)?),
            "COLS" | "COLUMNS" => cols = Some(count(0)?),
            "ROW_SPACING" => row_mm = Some(spacing(num(0)?)?),
            "COL_SPACING" => col_mm = Some(spacing(num(0)?)?),
            "UNITS" => {
                let f = vals
                    .first()
                    .ok_or_else(|| ReadError::at(line.number, 0, "expected a unit after UNITS"))?;
                unit = Some(f.text.parse().map_err(|e: crate::units::UnknownUnit| {
                    ReadError::at(line.number, f.column, e.to_string())
                })?);
            }
            "START_FRAME" => start = Some((num(0)?, line.number)),
            "END_FRAME" => end = Some(num(0)?),
            _ if key.starts_with(|c: char| c.is_ascii_alphabetic()) => {} // other header keys
            _ => {
                return Err(ReadError::at(
                    line.number,
                    1,
                    "unexpected data before the first 'Frame N' line",
                ));
            }
        }
    }
    if let (Some((s, l)), Some(e)) = (start, end) {
        let announced = (e - s + 1.0).max(0.0) as usize;
        if announced != frames.len() {
            return Err(ReadError::at(
                l,
                0,
                format!(
                    "header announces frames {s}..{e} ({announced}), the file holds {}",
                    frames.len()
                ),
            ));
        }
    }
    let unit = unit.or(opts.unit).unwrap_or(PressureUnit::KPa);
    Ok(Recording {
        format: Format::Tekscan,
        unit,
        frames,
    })
}
