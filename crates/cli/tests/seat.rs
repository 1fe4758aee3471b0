//! End-to-end: `seatlab seat build` on the real binary in a temp dir.

use std::path::PathBuf;
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatlab-cli-seat-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn seatlab(dir: &PathBuf, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_seatlab"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// Builds the default seat and a variant, compares them, and checks that every file is written and
/// that the deck reads back (seatlab-io reader) into the model the JSON summary describes.
#[test]
fn build_writes_deck_vtu_report_and_pictures() {
    let dir = tmp("build");
    std::fs::write(
        dir.join("variant.toml"),
        "[cushion]\nlength = 460\nprofile_along = 8\n[backrest]\nlumbar_profile = -10\n",
    )
    .unwrap();
    let out = seatlab(
        &dir,
        &[
            "seat",
            "build",
            "-o",
            "out",
            "--density",
            "coarse",
            "--compare",
            "variant.toml",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let o = dir.join("out");
    for f in [
        "seat.inp",
        "seat.vtu",
        "quality.txt",
        "seat.json",
        "sections.png",
        "sections.svg",
    ] {
        let len = std::fs::metadata(o.join(f)).map(|m| m.len()).unwrap_or(0);
        assert!(len > 500, "{f}: {len} bytes");
    }
    let png = std::fs::read(o.join("sections.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let model = seatlab_io::read_inp(&o.join("seat.inp")).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(o.join("seat.json")).unwrap()).unwrap();
    assert_eq!(json["nodes"].as_u64().unwrap() as usize, model.nodes.len());
    assert_eq!(
        json["elements"].as_u64().unwrap() as usize,
        model.elements.len()
    );
    assert!(model.surfaces.contains_key("SEAT_TOP_CUSHION"));
    assert!(model.node_sets["RAILS"].len() > 100);
    let q = std::fs::read_to_string(o.join("quality.txt")).unwrap();
    assert!(
        q.contains("min scaled J") && q.contains("CUSHION_INSERT"),
        "{q}"
    );

    // The variant alone: a different shape on the same topology.
    let out = seatlab(
        &dir,
        &[
            "seat",
            "build",
            "variant.toml",
            "-o",
            "v",
            "--density",
            "coarse",
        ],
    );
    assert!(out.status.success());
    let v = seatlab_io::read_inp(&dir.join("v/seat.inp")).unwrap();
    assert_eq!(v.nodes.len(), model.nodes.len());
    assert_ne!(v.nodes, model.nodes);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_seat_files_fail_with_file_line_and_field() {
    let dir = tmp("bad");
    std::fs::write(
        dir.join("a.toml"),
        "[cushion]\nlength = 450\nbolster_angle = 12\n",
    )
    .unwrap();
    let out = seatlab(&dir, &["seat", "build", "a.toml", "-o", "out"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("a.toml:3: cushion.bolster_angle = 12"),
        "{err}"
    );
    std::fs::write(dir.join("b.toml"), "[foams]\ncushion_insert = \"ID99\"\n").unwrap();
    let out = seatlab(&dir, &["seat", "build", "b.toml", "-o", "out"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("CUSHION_INSERT") && err.contains("ID99"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// `seat default` prints a TOML that builds the same seat as no file at all.
#[test]
fn default_seat_toml_round_trips() {
    let dir = tmp("default");
    let out = seatlab(&dir, &["seat", "default"]);
    assert!(out.status.success());
    std::fs::write(dir.join("d.toml"), &out.stdout).unwrap();
    assert!(
        seatlab(
            &dir,
            &["seat", "build", "d.toml", "-o", "a", "--density", "coarse"]
        )
        .status
        .success()
    );
    assert!(
        seatlab(&dir, &["seat", "build", "-o", "b", "--density", "coarse"])
            .status
            .success()
    );
    let a = std::fs::read_to_string(dir.join("a/seat.inp")).unwrap();
    let b = std::fs::read_to_string(dir.join("b/seat.inp")).unwrap();
    assert_eq!(a, b);
    std::fs::remove_dir_all(&dir).ok();
}

/// A user's .inp mesh with regions mapped to foams: deck, VTU, quality and summary are written, and
/// the deck reads back with the mapped materials.
#[test]
fn user_mesh_seat_builds() {
    let dir = tmp("user");
    let inp = "*NODE\n1,0,0,0\n2,20,0,0\n3,20,20,0\n4,0,20,0\n5,0,0,10\n6,20,0,10\n7,20,20,10\n8,0,20,10\n\
               *ELEMENT, TYPE=C3D8, ELSET=PAD\n1, 1,2,3,4,5,6,7,8\n*NSET, NSET=BASE\n1,2,3,4\n";
    std::fs::write(dir.join("pad.inp"), inp).unwrap();
    std::fs::write(
        dir.join("pad.toml"),
        "[user_mesh]\nfile = \"pad.inp\"\nrails = \"BASE\"\n[user_mesh.regions]\nPAD = \"ID08\"\n",
    )
    .unwrap();
    let out = seatlab(&dir, &["seat", "build", "pad.toml", "-o", "out"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in ["seat.inp", "seat.vtu", "quality.txt", "seat.json"] {
        assert!(dir.join("out").join(f).exists(), "{f}");
    }
    let m = seatlab_io::read_inp(&dir.join("out/seat.inp")).unwrap();
    assert_eq!(m.element_materials().unwrap()[0].name, "ID08");
    std::fs::remove_dir_all(&dir).ok();
}
