//! End-to-end tests of `seatlab foam` on the real binary in a temporary directory.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_seatlab"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatlab-foam-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../foam/tests/data")
        .join(name)
}

fn ok(o: &Output) -> String {
    assert!(
        o.status.success(),
        "exit {:?}\nstdout:\n{}\nstderr:\n{}",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The synthetic test's curve (make_synthetic_test.py): ν = 0 closed form, μ = (12, 1.8) kPa, α = (12, 2).
fn truth(e: f64) -> f64 {
    let l = 1.0 - e;
    [(12.0, 12.0), (1.8, 2.0)]
        .iter()
        .map(|&(m, a): &(f64, f64)| 2.0 * m / a * (1.0 / l - l.powf(a - 1.0)))
        .sum()
}

#[test]
fn fit_json_reports_cycles_fits_and_recommendation() {
    let out = tmp("fit");
    let o = bin()
        .args([
            "foam",
            "fit",
            data("synthetic_4cycles.csv").to_str().unwrap(),
            "--specimen",
            "100x100x50",
            "--json",
            "--name",
            "SYN",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    assert_eq!(v["cycles"].as_array().unwrap().len(), 4);
    assert_eq!(v["cycle_evaluated"], 4);
    // CV40 of cycle 4 = loading stress at 40 %: truth × (1 + 0.25 √(1 − 0.4/0.7)), 1 % noise
    let cv40 = v["cycles"][3]["cv40_kpa"].as_f64().unwrap();
    let want = truth(0.4) * (1.0 + 0.25 * (1.0f64 - 0.4 / 0.7).sqrt());
    assert!((cv40 / want - 1.0).abs() < 0.03, "CV40 {cv40} vs {want}");
    // hysteresis: W_in − W_ret = 2 ∫ σ h dε, W_in = ∫ σ (1 + h) dε (midpoint rule, independent of the reader)
    let (mut win, mut dw) = (0.0, 0.0);
    for i in 0..7000 {
        let e = (i as f64 + 0.5) * 0.7 / 7000.0;
        let h = 0.25 * (1.0 - e / 0.7).sqrt();
        win += truth(e) * (1.0 + h) * 0.7 / 7000.0;
        dw += 2.0 * truth(e) * h * 0.7 / 7000.0;
    }
    let loss = v["cycles"][3]["hysteresis_loss_percent"].as_f64().unwrap();
    assert!(
        (loss - 100.0 * dw / win).abs() < 1.0,
        "loss {loss} % vs {} %",
        100.0 * dw / win
    );
    assert_eq!(v["recommended_order"], 2, "{}", v["recommendation"]);
    let n2 = v["fits"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["order"] == 2)
        .unwrap();
    assert!(n2["rms_error_percent"].as_f64().unwrap() < 2.0);
    assert_eq!(n2["stability"]["stable"], true);
    let inp = std::fs::read_to_string(out.join("SYN.inp")).unwrap();
    assert!(inp.contains("*HYPERFOAM, N=2"), "{inp}");
    assert!(
        out.join("SYN.toml").is_file()
            && out.join("SYN_fit.png").is_file()
            && out.join("SYN_fit.svg").is_file()
    );
}

#[test]
fn malformed_files_name_the_line() {
    let out = tmp("bad");
    let f = data("synthetic_4cycles.csv");
    let o = bin()
        .args(["foam", "fit", f.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("synthetic_4cycles.csv:2") && err.contains("--specimen"),
        "{err}"
    );
    let bad = out.join("nounits.csv");
    std::fs::write(&bad, "strain, stress [kPa]\n0,0\n0.1,1\n0.2,2\n").unwrap();
    let o = bin()
        .args(["foam", "fit", bad.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("nounits.csv:1") && err.contains("no unit"),
        "{err}"
    );
    let one = out.join("one.csv");
    std::fs::write(
        &one,
        "strain [-], stress [kPa]\n0,0\n0.35,3\n0.7,9\n0.35,2\n0,0\n",
    )
    .unwrap();
    let o = bin()
        .args(["foam", "fit", one.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("one.csv:6") && err.contains("cycle 4"),
        "{err}"
    );
}

#[test]
fn library_list_and_show() {
    let s = ok(&bin().args(["foam", "list"]).output().unwrap());
    for i in 1..=12 {
        assert!(s.contains(&format!("ID{i:02}")), "{s}");
    }
    assert!(s.contains("DERIVED"));
    let out = tmp("show");
    let s = ok(&bin()
        .args(["foam", "show", "ID07", "--age", "lifetime", "--out"])
        .arg(&out)
        .output()
        .unwrap());
    assert!(s.contains("aged: hardness loss 10.0 %"), "{s}");
    assert!(out.join("ID07_AGED10_curve.png").is_file() && out.join("ID07_AGED10.inp").is_file());
}

#[test]
fn virtual_test_reproduces_the_card() {
    let out = tmp("vtest");
    let s = ok(&bin()
        .args(["foam", "test", "ID04", "--mesh", "2x2x2", "--out"])
        .arg(&out)
        .output()
        .unwrap());
    assert!(
        s.contains("NOTE: rigid top plate with contact and Coulomb friction 0.8"),
        "{s}"
    );
    let worst: f64 = s
        .lines()
        .find(|l| l.starts_with("largest"))
        .and_then(|l| l.split(':').nth(1))
        .and_then(|v| v.trim().trim_end_matches('%').trim().parse().ok())
        .unwrap();
    assert!(worst < 2.0, "{s}");
    assert!(out.join("ID04_iso3386.inp").is_file() && out.join("ID04_iso3386.png").is_file());
    let s = ok(&bin()
        .args([
            "foam", "test", "ID04", "--mesh", "2x2x2", "--bonded", "--out",
        ])
        .arg(&out)
        .output()
        .unwrap());
    assert!(
        s.contains("NOTE: plates bonded to the block (infinite friction"),
        "{s}"
    );
}
