//! `seatlab solve` end to end: the real binary on small decks in a temp dir — results
//! against the closed form, the files it writes, a failure that keeps earlier frames, and
//! a malformed deck.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatlab-solve-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn solve(dir: &Path, deck: &str) -> Output {
    std::fs::write(dir.join("deck.inp"), deck).unwrap();
    Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(["solve", "deck.inp", "-o", "out", "--threads", "1"])
        .current_dir(dir)
        .output()
        .unwrap()
}

/// Columns of a CSV file by header.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let head = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (head, rows)
}

/// A unit cube (one C3D8) of linear elastic material, E = 100, ν = 0.3, bottom held in z
/// (with the minimum lateral constraints), top pulled by 0.01 in z over two increments.
fn cube(extra_step: &str) -> String {
    format!(
        "*HEADING\nunit cube in tension\n*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n8,0,1,1\n\
*ELEMENT, TYPE=C3D8, ELSET=E\n1, 1,2,3,4,5,6,7,8\n*NSET, NSET=BOT\n1,2,3,4\n*NSET, NSET=TOP\n5,6,7,8\n\
*MATERIAL, NAME=M\n*ELASTIC\n100., 0.3\n*SOLID SECTION, ELSET=E, MATERIAL=M\n\
*STEP, NLGEOM, INC=20\n*STATIC, DIRECT\n0.5, 1.0\n*BOUNDARY\nBOT, 3, 3, 0.\n1, 1, 2, 0.\n2, 2, 2, 0.\nTOP, 3, 3, 0.01\n\
*NODE PRINT, NSET=TOP\nU, RF\n*NODE PRINT, NSET=BOT\nRF\n*END STEP\n{extra_step}"
    )
}

#[test]
fn solves_a_cube_and_writes_history_frames_and_collection() {
    let dir = temp("cube");
    let out = solve(&dir, &cube(""));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("step 1 increment 2"),
        "progress per increment: {stderr}"
    );
    let (head, rows) = csv(&dir.join("out/history.csv"));
    assert_eq!(
        head[..6],
        ["step", "increment", "time", "U1@TOP", "U2@TOP", "U3@TOP"]
    );
    assert_eq!(
        head[6..],
        [
            "RF1@TOP", "RF2@TOP", "RF3@TOP", "RF1@BOT", "RF2@BOT", "RF3@BOT"
        ]
    );
    assert_eq!(rows.len(), 2);
    let last = &rows[1];
    assert_eq!(last[..3], [1.0, 2.0, 1.0]);
    assert!((last[5] - 0.01).abs() < 1e-12);
    // *ELASTIC under NLGEOM is St Venant–Kirchhoff: in uniaxial stress S11 = E·E11 with
    // E11 = (λ² − 1)/2, and the force on the unit reference area is P11 = λ·S11
    // (homogeneous, so one Hex8 is exact): λ = 1.01 → F = 1.01 · 100 · 0.01005 = 1.01505.
    let rf_top = last[8];
    let exact = 1.01 * 100.0 * (1.01f64.powi(2) - 1.0) / 2.0;
    assert!(
        (rf_top - exact).abs() < 1e-6 * exact,
        "RF3@TOP = {rf_top}, closed form {exact}"
    );
    assert!(
        (last[11] + rf_top).abs() < 1e-9 * rf_top.abs(),
        "equilibrium: RF3@BOT = {}",
        last[11]
    );
    let pvd = std::fs::read_to_string(dir.join("out/results.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet").count(), 2);
    let vtu = std::fs::read_to_string(dir.join("out/frame_0002.vtu")).unwrap();
    for name in ["\"U\"", "\"RF\"", "\"S\"", "\"LE\"", "\"STATUS\""] {
        assert!(vtu.contains(name), "frame lacks {name}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_failure_in_a_later_step_keeps_the_earlier_frames_and_exits_non_zero() {
    let dir = temp("fail");
    // Step 2 crushes the cube through itself: the top goes 3 units down in one fixed increment.
    let crush =
        "*STEP, NLGEOM, INC=1\n*STATIC, DIRECT\n1.0, 1.0\n*BOUNDARY\nTOP, 3, 3, -3.0\n*END STEP\n";
    let out = solve(&dir, &cube(crush));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "should fail: {stderr}");
    assert!(stderr.contains("step 2"), "names the step: {stderr}");
    assert!(
        stderr.contains("frames written before the failure are kept"),
        "{stderr}"
    );
    let pvd = std::fs::read_to_string(dir.join("out/results.pvd")).unwrap();
    assert_eq!(pvd.matches("<DataSet").count(), 2, "{pvd}");
    assert!(dir.join("out/frame_0002.vtu").exists());
    assert_eq!(csv(&dir.join("out/history.csv")).1.len(), 2);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_malformed_deck_is_reported_with_file_line_and_keyword() {
    let dir = temp("bad");
    let out = solve(&dir, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D8\n1, 1, 2\n");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("deck.inp:4: *ELEMENT:"), "{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}
