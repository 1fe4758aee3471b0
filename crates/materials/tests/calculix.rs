//! Cross-check against CalculiX ccx 2.20 (an independent implementation of the same Abaqus
//! laws): one C3D8 unit cube with symmetry planes, top face moved, lateral faces free, NLGEOM —
//! a homogeneous uniaxial-stress state. Decks and results are in `tests/ccx/`; regenerate the
//! results with `sh crates/materials/tests/ccx/run.sh`.
//!
//! Per increment: λ = 1 + u₃, λ_T = 1 + u₁ at the corner node and nominal stress T = ΣRF₃ / A₀
//! (A₀ = 1). The .dat file prints 7 significant digits; ccx stops each increment at its force
//! residual tolerance (0.5 % of the average force), which leaves up to ~10⁻⁵ in the lateral
//! stretch of the hyperfoam's first increment (later increments agree to < 10⁻⁷) — hence the
//! 2·10⁻⁵ tolerances.

mod common;

use common::*;
use seatlab_materials::homogeneous::uniaxial;
use seatlab_materials::{Hyperelastic, Hyperfoam, Law, NeoHooke, Ogden};
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/ccx")
}

/// Rows (time, u1, u2, u3, rf3) of a committed ccx result.
fn rows(name: &str) -> Vec<[f64; 5]> {
    let path = dir().join(format!("{name}.csv"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4]]
        })
        .collect()
}

/// The deck must state the parameters the test builds the law from.
fn assert_deck_has(name: &str, data_line: &str) {
    let deck = std::fs::read_to_string(dir().join(format!("{name}.inp"))).unwrap();
    assert!(
        deck.contains(data_line),
        "{name}.inp no longer has '{data_line}'"
    );
}

fn compare<L: Hyperelastic>(name: &str, law: &L) -> (f64, f64) {
    let rows = rows(name);
    assert_eq!(rows.len(), 50, "{name}: expected 50 increments");
    let t_max = rows.iter().map(|r| r[4].abs()).fold(0.0, f64::max);
    let (mut e_stress, mut e_lateral) = (0.0_f64, 0.0_f64);
    for r in &rows {
        let s = uniaxial(law, 1.0 + r[3]).unwrap();
        e_stress = e_stress.max((s.nominal[0] - r[4]).abs() / t_max);
        e_lateral = e_lateral.max((s.stretches[1] - (1.0 + r[1])).abs());
    }
    eprintln!(
        "{name}: stress error {e_stress:.2e} of max |T|, lateral stretch error {e_lateral:.2e}"
    );
    (e_stress, e_lateral)
}

#[test]
fn hyperfoam_uniaxial_compression_matches_calculix() {
    assert_deck_has("foam_uniaxial", "0.0025, 10.0, 0.002, -2.0, 0.1, 0.3");
    let law = Hyperfoam::new(&terms(&FOAM), &[0.1, 0.3]).unwrap();
    let (es, el) = compare("foam_uniaxial", &law);
    assert!(
        es < 2e-5 && el < 2e-5,
        "stress error {es:e}, lateral stretch error {el:e}"
    );
}

#[test]
fn ogden_uniaxial_tension_matches_calculix() {
    assert_deck_has(
        "ogden_uniaxial",
        "0.4095, 1.3, 0.003, 5.0, 0.01, -2.0, 0.05, 0.01\n0.02",
    );
    let t = terms(&[(0.4095, 1.3), (0.003, 5.0), (0.01, -2.0)]);
    let law = Law::Ogden(Ogden::new(&t, &[0.05, 0.01, 0.02]).unwrap());
    let (es, el) = compare("ogden_uniaxial", &law);
    assert!(
        es < 2e-5 && el < 2e-5,
        "stress error {es:e}, lateral stretch error {el:e}"
    );
}

#[test]
fn neo_hooke_uniaxial_compression_matches_calculix() {
    assert_deck_has("neohooke_uniaxial", "*HYPERELASTIC, NEO HOOKE\n0.5, 0.1");
    let law = NeoHooke::new(0.5, 0.1).unwrap();
    let (es, el) = compare("neohooke_uniaxial", &law);
    assert!(
        es < 2e-5 && el < 2e-5,
        "stress error {es:e}, lateral stretch error {el:e}"
    );
}
