//! A user's own seat mesh (.inp or Gmsh .msh) with named regions mapped to foams.

use seatlab_seat::user_mesh::build_user_mesh;
use seatlab_seat::{Density, SeatSpec, build, load};

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("seatlab-seat-user-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A hand-written two-element block: regions map to foams, the quality of its brick elements is
/// the closed form (SJ 1, aspect 2), and the rail set carries the self-weight boundary.
#[test]
fn hand_written_block_maps_regions_to_foams() {
    let dir = tmp("block");
    let inp = "*NODE\n1,0,0,0\n2,20,0,0\n3,40,0,0\n4,0,20,0\n5,20,20,0\n6,40,20,0\n\
               7,0,0,10\n8,20,0,10\n9,40,0,10\n10,0,20,10\n11,20,20,10\n12,40,20,10\n\
               *ELEMENT, TYPE=C3D8\n1, 1,2,5,4,7,8,11,10\n2, 2,3,6,5,8,9,12,11\n\
               *ELSET, ELSET=SOFT\n1\n*ELSET, ELSET=HARD\n2\n*NSET, NSET=FLOOR\n1,2,3,4,5,6\n";
    std::fs::write(dir.join("block.inp"), inp).unwrap();
    let toml = "[user_mesh]\nfile = \"block.inp\"\nrails = \"floor\"\n\
                [user_mesh.regions]\nSOFT = \"MYFOAM\"\nHARD = \"ID11\"\n\
                [materials.MYFOAM]\nhyperfoam = { mu = [0.01, 0.001], alpha = [10, -2], nu = [0, 0] }\n";
    let spec = load::parse(toml, "u.toml").unwrap();
    let seat = build_user_mesh(&spec, &dir).unwrap();
    let m = &seat.model;
    assert_eq!(m.sections.len(), 2);
    assert_eq!(m.element_materials().unwrap()[0].name, "MYFOAM");
    assert_eq!(m.element_materials().unwrap()[1].name, "ID11");
    assert_eq!(m.node_sets["RAILS"], vec![0, 1, 2, 3, 4, 5]);
    assert!((seat.quality.all.min_scaled_jacobian - 1.0).abs() < 1e-12);
    assert!((seat.quality.all.max_aspect_ratio - 2.0).abs() < 1e-12);
    assert_eq!(m.steps[0].boundaries[0].nodes.len(), 6);

    // An element outside every region, and a missing set, are named.
    let partial = toml.replace("HARD = \"ID11\"\n", "");
    let e = build_user_mesh(&load::parse(&partial, "u.toml").unwrap(), &dir)
        .unwrap_err()
        .to_string();
    assert!(e.contains("element 2 lies in no mapped region"), "{e}");
    let wrong = toml.replace("HARD =", "HRAD =");
    let e = build_user_mesh(&load::parse(&wrong, "u.toml").unwrap(), &dir)
        .unwrap_err()
        .to_string();
    assert!(e.contains("element set 'HRAD' is not in the mesh"), "{e}");
    let stl = toml.replace("block.inp", "block.stl");
    let e = build_user_mesh(&load::parse(&stl, "u.toml").unwrap(), &dir)
        .unwrap_err()
        .to_string();
    assert!(e.contains("cannot read '.stl'"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The same block as a Gmsh 4.1 mesh (physical volumes SOFT and HARD, physical surface FLOOR
/// for the rails) gives the same regions, rails and quality.
#[test]
fn gmsh_block_maps_physical_groups_to_foams() {
    let dir = tmp("msh");
    let mut msh = String::from(
        "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n3 10 \"SOFT\"\n3 20 \"HARD\"\n\
         2 30 \"FLOOR\"\n$EndPhysicalNames\n$Entities\n0 0 1 2\n1 0 0 0 40 20 0 1 30 0\n\
         1 0 0 0 20 20 10 1 10 0\n2 20 0 0 40 20 10 1 20 0\n$EndEntities\n$Nodes\n1 12 1 12\n3 1 0 12\n",
    );
    let xyz = [
        [0, 0, 0],
        [20, 0, 0],
        [40, 0, 0],
        [0, 20, 0],
        [20, 20, 0],
        [40, 20, 0],
        [0, 0, 10],
        [20, 0, 10],
        [40, 0, 10],
        [0, 20, 10],
        [20, 20, 10],
        [40, 20, 10],
    ];
    (1..=12).for_each(|t| msh += &format!("{t}\n"));
    xyz.iter()
        .for_each(|p| msh += &format!("{} {} {}\n", p[0], p[1], p[2]));
    msh += "$EndNodes\n$Elements\n3 4 1 4\n2 1 3 2\n1 1 2 5 4\n2 2 3 6 5\n\
            3 1 5 1\n3 1 2 5 4 7 8 11 10\n3 2 5 1\n4 2 3 6 5 8 9 12 11\n$EndElements\n";
    std::fs::write(dir.join("block.msh"), msh).unwrap();
    let toml = "[user_mesh]\nfile = \"block.msh\"\nrails = \"floor\"\n\
                [user_mesh.regions]\nSOFT = \"ID02\"\nHARD = \"ID11\"\n";
    let seat = build_user_mesh(&load::parse(toml, "u.toml").unwrap(), &dir).unwrap();
    let m = &seat.model;
    assert_eq!(m.elements.len(), 2);
    let mats: Vec<_> = m
        .element_materials()
        .unwrap()
        .iter()
        .map(|x| x.name.clone())
        .collect();
    assert_eq!(mats, ["ID02", "ID11"]);
    assert_eq!(m.node_sets["RAILS"].len(), 6);
    assert!((seat.quality.all.min_scaled_jacobian - 1.0).abs() < 1e-12);
    assert!((seat.quality.all.max_aspect_ratio - 2.0).abs() < 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}

/// The parametric seat exported as .inp and read back as a user mesh gives the same mesh, the
/// same quality and the same materials per element.
#[test]
fn exported_parametric_seat_reads_back_as_user_mesh() {
    let dir = tmp("export");
    let seat = build(&SeatSpec::default(), Density::Coarse).unwrap();
    std::fs::write(
        dir.join("s.inp"),
        seatlab_io::write_inp(&seat.model).unwrap(),
    )
    .unwrap();
    let mut spec = SeatSpec::default();
    let regions = [
        ("CUSHION_INSERT", "ID08"),
        ("CUSHION_LATERAL", "ID11"),
        ("CUSHION_COVER", "ID11"),
        ("CUSHION_SUSPENSION", "ID11"),
        ("BACKREST_INSERT", "ID02"),
        ("BACKREST_LATERAL", "ID05"),
        ("BACKREST_COVER", "ID05"),
        ("BACKREST_SUSPENSION", "ID05"),
    ];
    spec.user_mesh = Some(seatlab_seat::user_mesh::UserMeshSpec {
        file: "s.inp".into(),
        rails: "RAILS".into(),
        regions: regions
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect(),
    });
    let user = build_user_mesh(&spec, &dir).unwrap();
    assert_eq!(user.model.nodes, seat.model.nodes);
    assert_eq!(user.quality.all, seat.quality.all);
    let mats = user.model.element_materials().unwrap();
    let e = seat.model.elem_sets["BACKREST_INSERT"][0];
    assert_eq!(mats[e].name, "ID02");
    std::fs::remove_dir_all(&dir).ok();
}
