//! Plain CSV matrix: one mat row per line, values separated by commas, semicolons, tabs or
//! spaces (decimal commas allowed where unambiguous, see [`super::text`]); lines starting
//! with `#` are comments; one or more blank lines end a frame, so a file may hold several
//! frames of the same size. Unit and pitch come from [`ReadOptions`] (the file says neither).

use super::text::{self, is_end_marker};
use super::{Format, Frame, ReadError, ReadOptions, Recording, SensorFrame, parse_row};
use crate::map::PressureMap;
use crate::units::PressureUnit;

pub(super) fn read(input: &str, opts: &ReadOptions) -> Result<Recording, ReadError> {
    let unit = opts.unit.unwrap_or(PressureUnit::KPa);
    let mut frames: Vec<Frame> = Vec::new();
    let mut block: Vec<text::Line> = Vec::new();
    let mut shape: Option<(usize, usize, usize)> = None; // rows, cols, first line
    let mut prev_line = 0usize;
    let all = text::lines(input);
    let mut flush = |block: &mut Vec<text::Line>,
                     frames: &mut Vec<Frame>|
     -> Result<(), ReadError> {
        if block.is_empty() {
            return Ok(());
        }
        let cols = block[0].fields.len();
        let rows = block.len();
        if let Some((r0, c0, l0)) = shape {
            if (rows, cols) != (r0, c0) {
                return Err(ReadError::at(
                    block[0].number,
                    0,
                    format!(
                        "frame of {rows}×{cols} cells; the first frame (line {l0}) has {r0}×{c0}"
                    ),
                ));
            }
        } else {
            shape = Some((rows, cols, block[0].number));
        }
        let mut kpa = Vec::new();
        for l in block.iter() {
            parse_row(l, cols, unit, &mut kpa)?;
        }
        let map = PressureMap {
            rows,
            cols,
            pitch_row_mm: opts.pitch_mm.0,
            pitch_col_mm: opts.pitch_mm.1,
            kpa,
        };
        frames.push(Frame {
            number: frames.len() + 1,
            sensors: vec![SensorFrame {
                name: "mat".into(),
                map,
                vendor: None,
            }],
        });
        block.clear();
        Ok(())
    };
    for line in all {
        if line.raw.trim_start().starts_with('#') {
            continue;
        }
        if is_end_marker(&line.raw) {
            break;
        }
        if !block.is_empty() && line.number > prev_line + 1 {
            flush(&mut block, &mut frames)?;
        }
        prev_line = line.number;
        block.push(line);
    }
    flush(&mut block, &mut frames)?;
    Ok(Recording {
        format: Format::CsvMatrix,
        unit,
        frames,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_split_on_blank_lines() {
        let r = read("1,2\n3,4\n\n\n5,6\n7,8\nEND\n", &ReadOptions::default()).unwrap();
        assert_eq!(r.frames.len(), 2);
        assert_eq!(r.frames[1].sensors[0].map.kpa, vec![5.0, 6.0, 7.0, 8.0]);
    }

    #[test]
    fn ragged_row_reports_line() {
        let e = read("1,2,3\n4,5\n", &ReadOptions::default()).unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.message.contains("expected 3 values"), "{e}");
        let e = read("1;2;3\n4;-5;6\n", &ReadOptions::default()).unwrap_err();
        assert_eq!((e.line, e.column), (2, 3));
    }
}
