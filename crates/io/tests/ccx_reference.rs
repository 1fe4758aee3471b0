//! The CalculiX references of `verification/ccx/`: the decks read, the committed
//! reference of the foam deck agrees with the hyperfoam closed form, and a live `ccx`
//! run on the foam deck — as committed and as rewritten by our `.inp` writer — gives the
//! committed reference again when its `.dat` is parsed by [`seatlab_io::ccx`] (the
//! references were extracted by the independent `dat_to_csv.py`).
//! CI installs ccx (`.ci/run`), so the live test fails rather than skips without it.

use std::path::{Path, PathBuf};
use std::process::Command;

use seatlab_io::ccx::{Table, dat_table, parse_dat};
use seatlab_io::{read_inp, read_inp_str, write_inp};
use seatlab_model::MaterialLaw;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../verification/ccx")
}

#[test]
fn every_cross_check_deck_reads_and_round_trips_through_the_writer() {
    for (deck, nodes, elems, steps) in [
        ("foam_iso3386", 75, 32, 1),
        ("cantilever_nh", 189, 80, 1),
        ("block_grav_p", 112, 54, 2),
    ] {
        let m = read_inp(&dir().join(format!("{deck}.inp"))).unwrap();
        assert_eq!(
            (m.nodes.len(), m.elements.len(), m.steps.len()),
            (nodes, elems, steps),
            "{deck}"
        );
        assert_eq!(m.element_materials().unwrap().len(), elems);
        let text = write_inp(&m).unwrap();
        assert_eq!(read_inp_str(&text, "written.inp").unwrap(), m, "{deck}");
    }
}

/// Nominal uniaxial stress of a hyperfoam with ν = 0 (β = 0, so the lateral stretches
/// stay 1 and J = λ): P(λ) = Σ 2μᵢ/αᵢ (λ^(αᵢ−1) − 1/λ) (from U of Abaqus Theory Manual
/// 4.6.1 with β → 0, where (J^(−αβ) − 1)/β → −α ln J), in MPa.
fn hyperfoam_nominal_stress(terms: &[(f64, f64)], lambda: f64) -> f64 {
    terms
        .iter()
        .map(|&(mu, a)| 2.0 * mu / a * (lambda.powf(a - 1.0) - 1.0 / lambda))
        .sum()
}

#[test]
fn foam_reference_is_the_homogeneous_hyperfoam_closed_form() {
    let m = read_inp(&dir().join("foam_iso3386.inp")).unwrap();
    let Some(MaterialLaw::Hyperfoam { terms, nu }) = &m.materials["PU"].law else {
        panic!()
    };
    assert!(nu.iter().all(|&v| v == 0.0));
    let terms: Vec<(f64, f64)> = terms.iter().map(|t| (t.mu, t.alpha)).collect();
    let r = Table::read_csv(&dir().join("foam_iso3386.ref.csv")).unwrap();
    let (t, rf) = (r.column("time").unwrap(), r.column("RF3@TOP").unwrap());
    assert_eq!(t.len(), 20);
    for (t, rf) in t.iter().zip(&rf) {
        let lambda = 1.0 - 35.0 * t / 50.0;
        let exact = 100.0 * 100.0 * hyperfoam_nominal_stress(&terms, lambda);
        assert!(
            (rf - exact).abs() <= 1e-5 * exact.abs(),
            "t = {t}: ccx {rf} vs closed form {exact}"
        );
    }
}

/// Runs `ccx -i job` in `work` on `text`; the parsed `.dat` as a table.
fn run_ccx(work: &Path, text: &str) -> Table {
    std::fs::create_dir_all(work).unwrap();
    std::fs::write(work.join("job.inp"), text).unwrap();
    let out = Command::new("ccx")
        .args(["-i", "job"])
        .current_dir(work)
        .env("OMP_NUM_THREADS", "1")
        .output()
        .expect("ccx must be installed (CI installs Debian's calculix-ccx)");
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && !log.contains("*ERROR"),
        "ccx failed:\n{log}"
    );
    let dat = std::fs::read_to_string(work.join("job.dat")).unwrap();
    dat_table(&parse_dat(&dat, &work.join("job.dat")).unwrap())
}

fn assert_same(a: &Table, b: &Table, cols: &[&str]) {
    assert_eq!(a.column("time"), b.column("time"));
    for c in cols {
        let (x, y) = (a.column(c).unwrap(), b.column(c).unwrap());
        for (x, y) in x.iter().zip(&y) {
            assert!((x - y).abs() <= 1e-6 * y.abs().max(1e-9), "{c}: {x} vs {y}");
        }
    }
}

#[test]
fn live_ccx_run_reproduces_the_committed_foam_reference() {
    let deck = std::fs::read_to_string(dir().join("foam_iso3386.inp")).unwrap();
    let reference = Table::read_csv(&dir().join("foam_iso3386.ref.csv")).unwrap();
    let work = std::env::temp_dir().join(format!("seatlab-io-ccx-{}", std::process::id()));
    let live = run_ccx(&work.join("as_committed"), &deck);
    assert_same(&live, &reference, &["RF3@TOP", "RF3@BOT"]);
    // The same model written by our writer: ccx reads it and answers the same.
    let written = write_inp(&read_inp_str(&deck, "foam.inp").unwrap()).unwrap();
    let live = run_ccx(&work.join("rewritten"), &written);
    assert_same(&live, &reference, &["RF3@TOP", "RF3@BOT"]);
    std::fs::remove_dir_all(&work).unwrap();
}
