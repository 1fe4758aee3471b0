//! Reading real-format exports built from the vendors' documented layouts (domain-facts §3.3)
//! by `tests/data/make_fixtures.py`, which also writes the vendor header totals and the exact
//! totals (`expected.json`) in independent Python. The reader's per-frame totals must agree
//! with the exact ones to rounding and with the vendor's (2-decimal) header totals.

use seatlab_comfort::read::{Format, ReadOptions, read_file, read_str};
use serde_json::Value;
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn expected() -> Value {
    serde_json::from_str(&std::fs::read_to_string(data("expected.json")).unwrap()).unwrap()
}

/// Checks every frame/sensor of `file` against expected.json (exact totals, in file units).
fn check_against_expected(file: &str, format: Format, sensors: &[usize]) {
    let rec = read_file(&data(file), &ReadOptions::default()).unwrap();
    assert_eq!(rec.format, format, "{file}");
    let exp = &expected()[file];
    let k = exp["kpa_per_unit"].as_f64().unwrap();
    assert!(
        (rec.unit.kpa_per_unit() - k).abs() < 1e-12 * k,
        "{file}: unit {}",
        rec.unit
    );
    let frames = exp["frames"].as_array().unwrap();
    assert_eq!(rec.frames.len(), frames.len(), "{file}");
    for (f, ef) in rec.frames.iter().zip(frames) {
        assert_eq!(f.sensors.len(), sensors[0], "{file}");
        for (s, es) in f.sensors.iter().zip(ef.as_array().unwrap()) {
            let t = s.map.totals();
            let g = |key: &str| es[key].as_f64().unwrap();
            let close = |a: f64, b: f64, what: &str| {
                assert!(
                    (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                    "{file} frame {} {what}: {a} vs {b}",
                    f.number
                )
            };
            close(t.mean_loaded_kpa, g("mean") * k, "mean");
            close(t.peak_kpa, g("peak") * k, "peak");
            close(t.min_loaded_kpa, g("min") * k, "min");
            close(t.contact_area_cm2, g("area_cm2"), "area");
            close(t.load_n, g("load_n"), "load");
            close(t.cop_row, g("cop_row"), "cop row");
            close(t.cop_col, g("cop_col"), "cop col");
            // the vendor header (2 decimals in the file unit) agrees to its rounding
            if let Some(v) = &s.vendor {
                let half = 0.005 + 1e-9;
                let pairs = [
                    (v.mean_loaded_kpa.map(|x| x / k), t.mean_loaded_kpa / k),
                    (v.peak_kpa.map(|x| x / k), t.peak_kpa / k),
                    (v.min_loaded_kpa.map(|x| x / k), t.min_loaded_kpa / k),
                    (v.contact_area_cm2, t.contact_area_cm2),
                    (v.load_n, t.load_n),
                    (v.cop_row, t.cop_row),
                    (v.cop_col, t.cop_col),
                ];
                for (i, (vendor, ours)) in pairs.into_iter().enumerate() {
                    if let Some(x) = vendor {
                        assert!(
                            (x - ours).abs() <= half,
                            "{file} frame {} sensor {} total #{i}: vendor {x} vs {ours}",
                            f.number,
                            s.name
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn xsensor_text_with_two_sensors_bom_crlf_mixed_labels_end_marker() {
    check_against_expected("xsensor_two_sensors.txt", Format::XsensorX3, &[2]);
    let rec = read_file(&data("xsensor_two_sensors.txt"), &ReadOptions::default()).unwrap();
    let f = &rec.frames[1];
    assert_eq!(f.number, 2);
    assert_eq!(f.sensors[0].name, "LX100:36.36.02 S0240");
    assert_eq!(f.sensors[1].name, "LX100:36.36.02 S0241");
    assert_eq!((f.sensors[0].map.rows, f.sensors[0].map.cols), (36, 36));
    assert!((f.sensors[0].map.pitch_col_mm - 12.7).abs() < 1e-12);
    assert!(f.sensors.iter().all(|s| s.vendor.is_some()));
}

#[test]
fn xsensor_csv_with_quoted_decimal_commas_and_blanked_sensels() {
    check_against_expected("xsensor_decimal_comma.csv", Format::XsensorX3, &[1]);
    let rec = read_file(&data("xsensor_decimal_comma.csv"), &ReadOptions::default()).unwrap();
    let m = &rec.frames[0].sensors[0].map;
    let blanks = m.kpa.iter().filter(|v| v.is_nan()).count();
    assert_eq!(blanks, 5);
    assert!(m.at(0, 0).is_nan() && m.at(0, 9).is_nan() && m.at(5, 0).is_nan());
}

#[test]
fn tekscan_ascii_many_frames_in_psi() {
    check_against_expected("tekscan.asf", Format::Tekscan, &[1]);
    let rec = read_file(&data("tekscan.asf"), &ReadOptions::default()).unwrap();
    assert!((rec.frames[0].sensors[0].map.pitch_row_mm - 14.7).abs() < 1e-12);
}

#[test]
fn plain_matrix_with_semicolons_and_decimal_commas() {
    let opts = ReadOptions {
        unit: Some("g/cm2".parse().unwrap()),
        pitch_mm: (12.7, 12.7),
    };
    let rec = seatlab_comfort::read::read_file(&data("matrix_semicolon.csv"), &opts).unwrap();
    assert_eq!(rec.format, Format::CsvMatrix);
    assert_eq!(rec.frames.len(), 2);
    check_matrix(&rec);
}

fn check_matrix(rec: &seatlab_comfort::read::Recording) {
    let exp = &expected()["matrix_semicolon.csv"];
    for (f, ef) in rec.frames.iter().zip(exp["frames"].as_array().unwrap()) {
        let t = f.sensors[0].map.totals();
        let l = ef[0]["load_n"].as_f64().unwrap();
        assert!((t.load_n - l).abs() < 1e-9 * l, "{} vs {l}", t.load_n);
    }
}

/// Malformed inputs: each gives an error naming the line and column, never a panic.
#[test]
fn malformed_files_report_line_and_column() {
    let o = ReadOptions::default();
    let cases: [(&str, usize, usize, &str); 8] = [
        ("1,2,3\n4,5,6\n7,8\n", 3, 4, "expected 3 values"),
        ("1,2,3\n4,x,6\n", 2, 3, "expected a number"),
        ("1 2 3\n4 -5 6\n", 2, 3, "negative pressure"),
        (
            "Units: bar\nSensor: \"A\"\nRows: 1\nColumns: 1\nSensels:\n1\n",
            1,
            8,
            "unknown pressure unit",
        ),
        (
            "Units: kPa\nSensor: A\nRows: 2\nColumns: 2\nSensels:\n1 2\n",
            5,
            0,
            "expected 2 rows",
        ),
        (
            "Units: kPa\nSensor: A\nRows: two\n",
            3,
            7,
            "expected a number",
        ),
        (
            "ROWS 1\nCOLS 2\nUNITS furlong\nFrame 1\n1,2\n",
            3,
            7,
            "unknown pressure unit",
        ),
        (
            "ROWS 1\nCOLS 2\nUNITS kPa\nSTART_FRAME 1\nEND_FRAME 2\nROW_SPACING 1 cm\nFrame 1\n1,2\n",
            4,
            0,
            "announces",
        ),
    ];
    for (text, line, col, msg) in cases {
        let e = read_str(text, &o).unwrap_err();
        assert_eq!((e.line, e.column), (line, col), "{text:?}: {e}");
        assert!(e.message.contains(msg), "{text:?}: {e}");
    }
    let e = read_file(&data("no-such-file.csv"), &o).unwrap_err();
    assert!(e.to_string().contains("no-such-file.csv"), "{e}");
}
