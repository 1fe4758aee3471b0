//! XSENSOR X3 export (domain-facts §3.3, pastebin pJLZuRQy layout): a file header
//! (`File`, `Units`, `Threshold`), then per frame `Frame:`, `Date:`, `Time:` and one block per
//! sensor: `Sensor:`, `Rows:`, `Columns:`, summary lines (`COP Row`, `COP Column`,
//! `Sensel Width (cm)`, `Sensel Height (cm)`, `Average Pressure (N/cm2)`, `Peak Pressure`,
//! `Minimum Pressure`, `Contact Area (cm^2)`, `Est. Load (N)`, …) and `Sensels:` followed by
//! `Rows` lines of `Columns` values. Labels are matched case-insensitively, with or without
//! a colon, in text (`Label: value`) or CSV (`Label,value`) form; unknown labels are skipped.

use super::text::{self, Field, is_end_marker, key_values, normalise_label, parse_number};
use super::{
    Format, Frame, ReadError, ReadOptions, Recording, SensorFrame, VendorTotals, parse_row,
};
use crate::map::PressureMap;
use crate::units::PressureUnit;

/// A sensor block being read.
struct Block {
    name: String,
    rows: Option<usize>,
    cols: Option<usize>,
    width_mm: Option<f64>,
    height_mm: Option<f64>,
    vendor: VendorTotals,
}

pub(super) fn read(input: &str, opts: &ReadOptions) -> Result<Recording, ReadError> {
    let lines = text::lines(input);
    let mut unit: Option<PressureUnit> = None;
    let mut frames: Vec<Frame> = Vec::new();
    let mut block: Option<Block> = None;
    let mut i = 0;
    while i < lines.len() {
        let line = &lines[i];
        i += 1;
        if is_end_marker(&line.raw) {
            break;
        }
        let (label, vals) = key_values(line);
        if !label
            .trim_start_matches('"')
            .starts_with(|c: char| c.is_alphabetic())
        {
            return Err(ReadError::at(
                line.number,
                1,
                "unexpected data line; expected a label such as 'Sensels:' before the values",
            ));
        }
        let (key, label_unit) = normalise_label(&label);
        let num = |k: usize| -> Result<f64, ReadError> {
            let f = vals.get(k).ok_or_else(|| {
                ReadError::at(
                    line.number,
                    line.raw.len() + 1,
                    format!("expected a value after '{label}'"),
                )
            })?;
            parse_number(f, f_sep(f), line.number)
        };
        match key.as_str() {
            "units" => {
                let f = vals.first().ok_or_else(|| {
                    ReadError::at(line.number, 0, "expected a unit after 'Units'")
                })?;
                unit = Some(f.text.parse().map_err(|e: crate::units::UnknownUnit| {
                    ReadError::at(line.number, f.column, e.to_string())
                })?);
            }
            "frame" => {
                let n = num(0)?;
                frames.push(Frame {
                    number: n.max(0.0) as usize,
                    sensors: Vec::new(),
                });
            }
            "sensor" => {
                let name = vals
                    .iter()
                    .map(|f| f.text.as_str())
                    .collect::<Vec<_>>()
                    .join(" ");
                block = Some(Block {
                    name,
                    rows: None,
                    cols: None,
                    width_mm: None,
                    height_mm: None,
                    vendor: VendorTotals::default(),
                });
            }
            "rows" | "columns" | "cols" => {
                let n = num(0)?;
                if n < 1.0 || n.fract() != 0.0 || n > 10_000.0 {
                    return Err(ReadError::at(
                        line.number,
                        vals[0].column,
                        format!("expected a whole number of {key} (1..10000), found {n}"),
                    ));
                }
                let b = block.get_or_insert_with(anonymous_block);
                if key == "rows" {
                    b.rows = Some(n as usize)
                } else {
                    b.cols = Some(n as usize)
                }
            }
            "sensel width" | "sensel height" => {
                let mm = length_mm(num(0)?, label_unit.as_deref().unwrap_or("cm"), line.number)?;
                let b = block.get_or_insert_with(anonymous_block);
                if key == "sensel width" {
                    b.width_mm = Some(mm)
                } else {
                    b.height_mm = Some(mm)
                }
            }
            "average pressure" | "peak pressure" | "minimum pressure" => {
                let u = match label_unit.as_deref() {
                    Some(s) => s.parse().map_err(|e: crate::units::UnknownUnit| {
                        ReadError::at(line.number, 1, e.to_string())
                    })?,
                    None => unit.or(opts.unit).ok_or_else(|| {
                        ReadError::at(line.number, 1, "pressure given before any 'Units:' line")
                    })?,
                };
                let v = Some(u.to_kpa(num(0)?));
                let b = block.get_or_insert_with(anonymous_block);
                match key.as_str() {
                    "average pressure" => b.vendor.mean_loaded_kpa = v,
                    "peak pressure" => b.vendor.peak_kpa = v,
                    _ => b.vendor.min_loaded_kpa = v,
                }
            }
            "contact area" => {
                let cm2 = area_cm2(
                    num(0)?,
                    label_unit.as_deref().unwrap_or("cm^2"),
                    line.number,
                )?;
                block
                    .get_or_insert_with(anonymous_block)
                    .vendor
                    .contact_area_cm2 = Some(cm2);
            }
            "est. load" | "estimated load" | "est load" | "load" => {
                let n = force_n(num(0)?, label_unit.as_deref().unwrap_or("N"), line.number)?;
                block.get_or_insert_with(anonymous_block).vendor.load_n = Some(n);
            }
            "cop row" => block.get_or_insert_with(anonymous_block).vendor.cop_row = Some(num(0)?),
            "cop column" | "cop col" => {
                block.get_or_insert_with(anonymous_block).vendor.cop_col = Some(num(0)?)
            }
            "sensels" => {
                let b = block.take().ok_or_else(|| {
                    ReadError::at(line.number, 1, "'Sensels' without a 'Sensor' block")
                })?;
                let rows = b
                    .rows
                    .ok_or_else(|| ReadError::at(line.number, 1, "'Sensels' before 'Rows'"))?;
                let cols = b
                    .cols
                    .ok_or_else(|| ReadError::at(line.number, 1, "'Sensels' before 'Columns'"))?;
                let u = unit.or(opts.unit).ok_or_else(|| {
                    ReadError::at(line.number, 1, "no 'Units:' line before the sensels")
                })?;
                let mut kpa = Vec::new();
                for r in 0..rows {
                    let data =
                        lines
                            .get(i)
                            .filter(|l| !is_end_marker(&l.raw))
                            .ok_or_else(|| {
                                ReadError::at(
                                    line.number,
                                    0,
                                    format!(
                                        "expected {rows} rows of sensels after this line, found {r}"
                                    ),
                                )
                            })?;
                    parse_row(data, cols, u, &mut kpa)?;
                    i += 1;
                }
                let map = PressureMap {
                    rows,
                    cols,
                    pitch_row_mm: b.height_mm.unwrap_or(opts.pitch_mm.0),
                    pitch_col_mm: b.width_mm.unwrap_or(opts.pitch_mm.1),
                    kpa,
                };
                if frames.is_empty() {
                    frames.push(Frame {
                        number: 1,
                        sensors: Vec::new(),
                    });
                }
                let vendor = (b.vendor != VendorTotals::default()).then_some(b.vendor);
                if let Some(f) = frames.last_mut() {
                    f.sensors.push(SensorFrame {
                        name: b.name,
                        map,
                        vendor,
                    });
                }
            }
            _ => {} // File, Date, Time, Threshold, Std Dev, …: not needed for the maps
        }
    }
    frames.retain(|f| !f.sensors.is_empty());
    let unit = unit.or(opts.unit).unwrap_or(PressureUnit::NPerCm2);
    Ok(Recording {
        format: Format::XsensorX3,
        unit,
        frames,
    })
}

fn anonymous_block() -> Block {
    Block {
        name: "mat".into(),
        rows: None,
        cols: None,
        width_mm: None,
        height_mm: None,
        vendor: VendorTotals::default(),
    }
}

/// Values after a `Label:` colon are re-split; a quoted value may carry a decimal comma.
fn f_sep(f: &Field) -> Option<char> {
    if f.quoted { Some(',') } else { None }
}

fn length_mm(v: f64, unit: &str, line: usize) -> Result<f64, ReadError> {
    let k = match unit.trim().to_ascii_lowercase().as_str() {
        "cm" => 10.0,
        "mm" => 1.0,
        "in" | "inch" | "inches" => 25.4,
        other => {
            return Err(ReadError::at(
                line,
                1,
                format!("unknown length unit '{other}' (expected cm, mm or in)"),
            ));
        }
    };
    Ok(v * k)
}

fn area_cm2(v: f64, unit: &str, line: usize) -> Result<f64, ReadError> {
    let k = match unit
        .trim()
        .to_ascii_lowercase()
        .replace('²', "^2")
        .replace("^2", "2")
        .as_str()
    {
        "cm2" => 1.0,
        "mm2" => 0.01,
        "in2" => 6.4516,
        other => {
            return Err(ReadError::at(
                line,
                1,
                format!("unknown area unit '{other}' (expected cm^2, mm^2 or in^2)"),
            ));
        }
    };
    Ok(v * k)
}

fn force_n(v: f64, unit: &str, line: usize) -> Result<f64, ReadError> {
    let k = match unit.trim().to_ascii_lowercase().as_str() {
        "n" => 1.0,
        "kgf" | "kg" => crate::units::STANDARD_GRAVITY,
        // 1 lbf = 0.453 592 37 kg × 9.806 65 m/s²
        "lbf" | "lb" | "lbs" => 0.453_592_37 * crate::units::STANDARD_GRAVITY,
        other => {
            return Err(ReadError::at(
                line,
                1,
                format!("unknown force unit '{other}' (expected N, kgf or lbf)"),
            ));
        }
    };
    Ok(v * k)
}
