//! Test-file reader and cycle analysis against hand-computable cases, and the errors
//! malformed files must give (each naming its line).

use std::path::Path;

use seatlab_foam::FoamError;
use seatlab_foam::cycles::{select_cycle, split_cycles};
use seatlab_foam::testfile::{Specimen, TestData};

/// `n` cycles with loading σ = a ε and unloading σ = b ε up to ε_p (the stress drops from a ε_p
/// to b ε_p at the peak, two rows at the same strain).
fn linear_cycles(n: usize, a: f64, b: f64, peak: f64, steps: usize) -> String {
    let mut s = String::from("# synthetic\nstrain [-], stress [kPa]\n");
    for _ in 0..n {
        for i in 0..=steps {
            let e = peak * i as f64 / steps as f64;
            s += &format!("{e}, {}\n", a * e);
        }
        for i in (0..=steps).rev() {
            let e = peak * i as f64 / steps as f64;
            s += &format!("{e}, {}\n", b * e);
        }
    }
    s
}

fn parse(text: &str) -> Result<TestData, FoamError> {
    TestData::parse(text, Path::new("t.csv"), None)
}

fn line_of(e: FoamError) -> (usize, String) {
    match e {
        FoamError::Input { line, msg, .. } => (line, msg),
        other => panic!("expected an input error, got {other}"),
    }
}

#[test]
fn hysteresis_of_linear_branches_matches_closed_form() {
    // W_in = a εp²/2, W_ret = b εp²/2, loss = 1 − b/a; CV40 = 0.4 a.
    let t = parse(&linear_cycles(4, 10.0, 6.0, 0.7, 70)).unwrap();
    let cycles = split_cycles(&t).unwrap();
    assert_eq!(cycles.len(), 4);
    let s = select_cycle(&t, &cycles, 4).unwrap().summary();
    assert!((s.energy_in_kj_m3 - 10.0 * 0.49 / 2.0).abs() < 1e-12);
    assert!((s.energy_returned_kj_m3.unwrap() - 6.0 * 0.49 / 2.0).abs() < 1e-12);
    assert!((s.hysteresis_loss_percent.unwrap() - 40.0).abs() < 1e-9);
    assert!((s.cv40_kpa.unwrap() - 4.0).abs() < 1e-12);
    let avg = cycles[3].average_curve(11);
    assert!((avg.stress[5] - 8.0 * 0.35).abs() < 1e-12);
}

#[test]
fn force_displacement_with_specimen_gives_nominal_stress() {
    // 100 N on 100 x 100 mm = 10 kPa; 25 mm of 50 mm = 50 %; compression negative in the file.
    let text = "displacement [mm]; force [kN]\n0;0\n-10;-0.04\n-25;-0.1\n-10;-0.03\n0;0\n";
    let t = TestData::parse(
        text,
        Path::new("fd.csv"),
        Some("100x100x50".parse().unwrap()),
    )
    .unwrap();
    assert!(t.flipped);
    assert!((t.samples[2].strain - 0.5).abs() < 1e-15);
    assert!((t.samples[2].stress - 10.0).abs() < 1e-12);
    let e = TestData::parse(text, Path::new("fd.csv"), None).unwrap_err();
    assert_eq!(line_of(e).0, 1);
}

#[test]
fn percent_strain_mpa_stress_and_cycle_column() {
    let text = "time [s] strain [%] stress [MPa] cycle\n0 0 0 1\n1 20 0.002 1\n2 40 0.005 1\n3 20 0.0015 1\n4 0 0 1\n5 0 0 2\n6 40 0.004 2\n7 0 0 2\n";
    let t = parse(text).unwrap();
    let c = split_cycles(&t).unwrap();
    assert_eq!(c.len(), 2);
    assert_eq!(c[0].summary().cv40_kpa, Some(5.0));
    assert_eq!(c[1].summary().cv40_kpa, Some(4.0));
    assert_eq!(c[1].loading.first_line, 7);
}

#[test]
fn missing_columns_named_with_header_line() {
    let (line, msg) = line_of(parse("# c\ntime [s], stress [kPa]\n0,0\n1,1\n2,2\n").unwrap_err());
    assert_eq!(line, 2);
    assert!(msg.contains("strain"), "{msg}");
}

#[test]
fn missing_units_named() {
    let (line, msg) = line_of(parse("strain, stress [kPa]\n0,0\n1,1\n2,2\n").unwrap_err());
    assert_eq!(line, 1);
    assert!(msg.contains("no unit"), "{msg}");
    let (_, msg) = line_of(parse("strain [furlong], stress [kPa]\n0,0\n1,1\n2,2\n").unwrap_err());
    assert!(msg.contains("unknown unit"), "{msg}");
}

#[test]
fn bad_number_and_short_row_named() {
    let (line, _) = line_of(parse("strain [-], stress [kPa]\n0,0\n0.1,x\n0.2,2\n").unwrap_err());
    assert_eq!(line, 3);
    let (line, _) = line_of(parse("strain [-], stress [kPa]\n0,0\n0.1\n0.2,2\n").unwrap_err());
    assert_eq!(line, 3);
}

#[test]
fn non_monotonic_strain_within_branch_named() {
    // A 0.01 dip in a 0.7 range (below the 5 % branch threshold) on line 5.
    let text = "strain [-], stress [kPa]\n0,0\n0.2,2\n0.3,3\n0.29,2.9\n0.5,5\n0.7,7\n0.3,2\n0,0\n";
    let (line, msg) = line_of(split_cycles(&parse(text).unwrap()).unwrap_err());
    assert_eq!(line, 5);
    assert!(msg.contains("non-monotonic"), "{msg}");
}

#[test]
fn fourth_cycle_of_a_single_cycle_test_named() {
    let text = linear_cycles(1, 10.0, 6.0, 0.7, 10);
    let t = parse(&text).unwrap();
    let c = split_cycles(&t).unwrap();
    let (line, msg) = line_of(select_cycle(&t, &c, 4).unwrap_err());
    assert_eq!(line, text.lines().count());
    assert!(msg.contains("cycle 4"), "{msg}");
}

#[test]
fn specimen_parsing() {
    let s: Specimen = "100x100x50".parse().unwrap();
    assert_eq!(s, Specimen::ISO_3386);
    assert!("100x100".parse::<Specimen>().is_err());
    assert!("100x-1x50".parse::<Specimen>().is_err());
}
