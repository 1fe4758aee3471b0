//! `seatlab bench ccx` end to end on a tiny hyperfoam block (324 DOFs): the real binary
//! writes the deck, solves it, runs CalculiX `ccx` on the same file (ccx must be installed,
//! as in CI: Debian `calculix-ccx`) and prints both summed top reactions; they agree within
//! 1 %, both solvers do the same fixed increments, and the report carries the per-stage split
//! and the wall-time ratio.

use std::process::Command;

/// The number after `key` in `text` (up to the next space).
fn number_after(text: &str, key: &str) -> f64 {
    let i = text
        .find(key)
        .unwrap_or_else(|| panic!("missing '{key}' in:\n{text}"));
    let rest = text[i + key.len()..].trim_start();
    rest.split_whitespace()
        .next()
        .and_then(|s| s.trim_end_matches(',').parse().ok())
        .unwrap_or_else(|| panic!("no number after '{key}' in:\n{text}"))
}

#[test]
fn tiny_block_matches_ccx_within_one_percent() {
    let dir = std::env::temp_dir().join(format!("seatlab-bench-ccx-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(["bench", "ccx", "--dofs", "300", "--threads", "1", "--keep"])
        .arg(&dir)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{text}");
    for key in [
        "seatlab per iteration: assembly",
        "factorisation",
        "ratio seatlab/ccx wall time",
        "fixed increments",
    ] {
        assert!(text.contains(key), "missing '{key}' in:\n{text}");
    }
    let ours = number_after(&text, "RF3: seatlab");
    let theirs = number_after(&text, "N, ccx");
    assert!(
        ours < 0.0 && (ours - theirs).abs() <= 0.01 * theirs.abs(),
        "seatlab {ours} N vs ccx {theirs} N\n{text}"
    );
    assert!(number_after(&text, "relative difference") < 1.0, "{text}");
    // Same fixed increments (Δt = 0.25 → 4) in both solvers.
    for who in ["seatlab:", "ccx:"] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(who))
            .unwrap_or_else(|| panic!("no '{who}' line in:\n{text}"));
        assert!(line.contains(" 4 increments"), "{line}");
    }
    assert!(dir.join("dofs-300/block.inp").exists());
    std::fs::remove_dir_all(&dir).ok();
}
