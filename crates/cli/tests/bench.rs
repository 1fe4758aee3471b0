//! `seatlab bench fem` end to end: a small block runs and reports the per-stage timings and
//! a top reaction matching the library's own run of the same block.

use std::process::Command;

#[test]
fn bench_fem_reports_timings_and_memory() {
    let dir = std::env::temp_dir().join(format!("seatlab-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(["bench", "fem", "--dofs", "1500", "--threads", "1"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for key in [
        "per iteration: assembly",
        "factorisation",
        "solve",
        "total",
        "peak memory",
    ] {
        assert!(text.contains(key), "missing '{key}' in:\n{text}");
    }
    let lib = seatlab_fem::bench::run(
        1500,
        &seatlab_fem::SolverParams {
            threads: 1,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        text.contains(&format!("top reaction {:.4} N", lib.top_force)),
        "{text}\nvs {}",
        lib.top_force
    );
    std::fs::remove_dir_all(&dir).ok();
}
