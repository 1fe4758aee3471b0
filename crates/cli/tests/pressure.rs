//! End-to-end tests of `seatlab pressure`: the real binary on vendor-layout fixtures
//! (crates/comfort/tests/data, written with independent totals by make_fixtures.py) and on
//! maps written here, in a temporary directory.

use seatlab_comfort::mat::MatSpec;
use seatlab_comfort::synthetic::AnalyticField;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../comfort/tests/data")
        .join(name)
}

fn tmpdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatlab-cli-pressure-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn seatlab(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn analyze_xsensor_json_reports_frames_sensors_and_zones() {
    let f = data("xsensor_two_sensors.txt");
    let (ok, out, err) = seatlab(&[
        "pressure",
        "analyze",
        f.to_str().unwrap(),
        "--json",
        "--subject",
        "176,71",
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["format"], "xsensor_x3");
    assert_eq!(v["units"], "N/cm2");
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 2);
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(data("expected.json")).unwrap()).unwrap();
    for (k, fr) in frames.iter().enumerate() {
        let sensors = fr["sensors"].as_array().unwrap();
        assert_eq!(sensors.len(), 2);
        for (s, sv) in sensors.iter().enumerate() {
            assert_eq!(
                (sv["rows"].as_u64(), sv["cols"].as_u64()),
                (Some(36), Some(36))
            );
            assert!((sv["pitch_mm"][0].as_f64().unwrap() - 12.7).abs() < 1e-9);
            let load = sv["totals"]["load_n"].as_f64().unwrap();
            let exact = expected["xsensor_two_sensors.txt"]["frames"][k][s]["load_n"]
                .as_f64()
                .unwrap();
            assert!((load - exact).abs() < 1e-9 * exact, "{load} vs {exact}");
            // vendor header totals are written to 2 decimals (0.05 kPa for N/cm2 values)
            assert!(sv["vendor_max_abs_difference"].as_f64().unwrap() <= 0.05 + 1e-9);
        }
    }
    let parts = v["parts"].as_array().unwrap();
    assert_eq!(parts[0]["analysis"]["part"], "cushion");
    assert_eq!(parts[1]["analysis"]["part"], "backrest");
    assert_eq!(parts[0]["analysis"]["zones"].as_array().unwrap().len(), 8);
    assert_eq!(parts[1]["analysis"]["zones"].as_array().unwrap().len(), 9);
    let pct: f64 = parts[0]["analysis"]["zones"]
        .as_array()
        .unwrap()
        .iter()
        .map(|z| z["load_pct"].as_f64().unwrap())
        .sum();
    assert!(pct > 50.0 && pct <= 100.0 + 1e-9, "{pct}");
    assert!(
        parts[0]["analysis"]["assessment"]["discomfort_score"]
            .as_f64()
            .unwrap()
            >= 0.0
    );
}

#[test]
fn analyze_matrix_writes_csv_and_picture_and_prints_tables() {
    let d = tmpdir("analyze");
    let (csv, png) = (d.join("zones.csv"), d.join("map.png"));
    let f = data("matrix_semicolon.csv");
    let (ok, out, err) = seatlab(&[
        "pressure",
        "analyze",
        f.to_str().unwrap(),
        "--units",
        "g/cm2",
        "--frames",
        "2:2",
        "--symmetrise",
        "--csv",
        csv.to_str().unwrap(),
        "--picture",
        png.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(out.contains("Mergl criteria"), "{out}");
    let table = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(table.lines().count(), 9, "{table}");
    assert!(table.starts_with("part,zone,name,load_pct"));
    assert_eq!(&std::fs::read(&png).unwrap()[..4], b"\x89PNG");
}

#[test]
fn malformed_input_fails_with_file_line_and_column() {
    let d = tmpdir("bad");
    let bad = d.join("bad.csv");
    std::fs::write(&bad, "1,2,3\n4,five,6\n").unwrap();
    let (ok, _, err) = seatlab(&["pressure", "analyze", bad.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains("bad.csv:2:3") && err.contains("expected a number"),
        "{err}"
    );
    let (ok, _, err) = seatlab(&[
        "pressure",
        "analyze",
        bad.to_str().unwrap(),
        "--units",
        "bar",
    ]);
    assert!(!ok && err.contains("unknown pressure unit"), "{err}");
    let (ok, _, err) = seatlab(&[
        "pressure",
        "analyze",
        data("tekscan.asf").to_str().unwrap(),
        "--frames",
        "2:9",
    ]);
    assert!(!ok && err.contains("frame window"), "{err}");
}

/// Writes the analytic cushion field, scaled by `k`, as a plain CSV matrix in kPa.
fn write_map(path: &Path, k: f64) {
    let mat = MatSpec::ideal();
    let m = AnalyticField::cushion(&mat)
        .scaled(k)
        .cell_average_map(&mat);
    let text: String = (0..m.rows)
        .map(|r| {
            (0..m.cols)
                .map(|c| format!("{}", m.at(r, c)))
                .collect::<Vec<_>>()
                .join(",")
                + "\n"
        })
        .collect();
    std::fs::write(path, text).unwrap();
}

#[test]
fn compare_counts_correlated_parameters_and_draws_spiders() {
    let d = tmpdir("compare");
    let (a, b, sim_hot) = (d.join("a.csv"), d.join("b.csv"), d.join("hot.csv"));
    write_map(&a, 0.9);
    write_map(&b, 1.1);
    write_map(&sim_hot, 1.5);
    // the simulation equal to one subject: every parameter inside the envelope
    let (ok, out, err) = seatlab(&[
        "pressure",
        "compare",
        "--subjects",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--sim",
        a.to_str().unwrap(),
        "--json",
        "--plot-dir",
        d.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let c = &v["parts"][0]["correlation"];
    assert_eq!(c["parameters"].as_array().unwrap().len(), 24);
    assert_eq!(c["correlated"], 24);
    assert!(d.join("cushion_spider.png").exists() && d.join("cushion_spider.svg").exists());
    // 1.5 × the field: pressures above every subject's (1.1 ×) in all 8 zones → 16 max/mean
    // parameters uncorrelated; load % is scale-free
    let (ok, out, err) = seatlab(&[
        "pressure",
        "compare",
        "--subjects",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--sim",
        sim_hot.to_str().unwrap(),
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let ps = v["parts"][0]["correlation"]["parameters"]
        .as_array()
        .unwrap();
    for p in ps.iter().filter(|p| p["quantity"] != "load_pct") {
        assert_eq!(p["correlated"], false, "{p}");
    }
    assert!(v["parts"][0]["correlation"]["correlated"].as_u64().unwrap() <= 8);
}
