//! End-to-end: `seatlab material` on the real binary in a temp dir, against closed forms.

use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "seatlab-cli-material-{name}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn seatlab(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

const DECK: &str = "*HEADING
materials only
** seat foam, one nu for both terms
*MATERIAL, NAME=SEATFOAM
*HYPERFOAM, N=2
0.0025, 10.0, 0.002, -2.0, 0.2, 0.2
** nu = 0 and a softening term: unstable in tension beyond stretch sqrt(2.5)
*MATERIAL, NAME=SOFTENING
*HYPERFOAM, N=2
0.01, 2.0, -0.004, 4.0, 0.0, 0.0
";

/// Uniaxial nominal stress of a hyperfoam with one shared ν (Abaqus Theory Manual 4.6.1):
/// T = (2/λ) Σ μᵢ/αᵢ (λ^αᵢ − J^(−αᵢβ)), J = λ^(1−2ν).
fn closed_form(l: f64) -> f64 {
    let (nu, terms) = (0.2_f64, [(0.0025, 10.0), (0.002, -2.0)]);
    let (j, beta) = (l.powf(1.0 - 2.0 * nu), nu / (1.0 - 2.0 * nu));
    2.0 / l
        * terms
            .iter()
            .map(|&(mu, a): &(f64, f64)| mu / a * (l.powf(a) - j.powf(-a * beta)))
            .sum::<f64>()
}

#[test]
fn evaluates_moduli_stability_and_curves() {
    let dir = tmp("eval");
    std::fs::write(dir.join("foams.inp"), DECK).unwrap();
    let out = seatlab(
        &dir,
        &["material", "foams.inp", "-o", "curves", "--steps", "10000"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    // SOFTENING: every test first unstable at nominal strain √2.5 − 1 = 0.5811 (resolution 0.001)
    let block = text
        .split("material SOFTENING")
        .nth(1)
        .expect("SOFTENING block");
    for mode in ["uniaxial", "equibiaxial", "planar", "volumetric"] {
        let line = block
            .lines()
            .find(|l| l.trim_start().starts_with(mode))
            .unwrap();
        let limit: f64 = line.split_whitespace().nth(2).unwrap().parse().unwrap();
        assert!((limit - 0.5811).abs() <= 0.0011, "{line}");
        assert!(line.ends_with("stable"), "{line}");
    }
    // initial shear modulus μ₀ = Σμᵢ = 0.006
    assert!(block.contains("shear 6.000000e-3"), "{block}");
    let seat = text
        .split("material SEATFOAM")
        .nth(1)
        .unwrap()
        .split("material ")
        .next()
        .unwrap();
    let stable = seat.lines().filter(|l| {
        let w: Vec<&str> = l.split_whitespace().collect();
        w.len() == 5 && w[2] == "stable" && w[4] == "stable"
    });
    assert_eq!(stable.count(), 4, "{seat}");
    // the curve of the seat foam against the closed form, down to 90 % compression
    let csv = std::fs::read_to_string(dir.join("curves/SEATFOAM.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("nominal_strain,uniaxial,equibiaxial,planar,volumetric")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 191);
    for r in &rows {
        let exact = closed_form(1.0 + r[0]);
        assert!(
            (r[1] - exact).abs() <= 1e-9 * exact.abs().max(1e-9),
            "{r:?} vs {exact}"
        );
    }
}

#[test]
fn bad_input_is_a_clear_error() {
    let dir = tmp("bad");
    std::fs::write(dir.join("foams.inp"), DECK).unwrap();
    let out = seatlab(&dir, &["material", "foams.inp", "--material", "rubber"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no material named RUBBER"));
    // the reader's own range check, with file and line
    let bad = DECK.replace("0.2, 0.2", "0.2, 0.7");
    std::fs::write(dir.join("bad.inp"), bad).unwrap();
    let out = seatlab(&dir, &["material", "bad.inp"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("bad.inp:5"), "{err}");
    // the law's check (μ₀ = Σμᵢ ≤ 0), naming the material
    let bad = DECK.replace("0.0025, 10.0, 0.002", "-0.0025, 10.0, 0.002");
    std::fs::write(dir.join("bad2.inp"), bad).unwrap();
    let out = seatlab(&dir, &["material", "bad2.inp"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("material SEATFOAM"),
        "{err}"
    );
    assert!(err.contains("MU0 = sum MU_i = -0.0005"), "{err}");
}
