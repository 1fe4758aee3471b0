//! VTU/PVD frames parsed back with an independent XML parser (roxmltree), and the
//! history CSV's layout and values.

use seatlab_io::ccx::Table;
use seatlab_io::history::{History, history_columns};
use seatlab_io::read_inp_str;
use seatlab_io::vtu::{
    Field, Frame, OutputError, Pvd, face_cells, volume_cells, vtu_string, write_vtu,
};
use seatlab_model::FaceRef;

const DECK: &str = "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n8,0,1,1\n9,2,0,0\n\
*ELEMENT, TYPE=C3D8, ELSET=E\n1, 1,2,3,4,5,6,7,8\n*ELEMENT, TYPE=C3D4, ELSET=E\n2, 2,9,3,6\n\
*NSET, NSET=TOP\n5,6,7,8\n*NSET, NSET=BOT\n1,2,3,4\n\
*STEP\n*STATIC\n*NODE PRINT, NSET=TOP\nU\n*NODE PRINT, NSET=BOT\nRF, U\n*END STEP\n\
*STEP\n*STATIC\n*NODE PRINT, NSET=TOP\nU, RF\n*END STEP\n";

fn numbers(node: roxmltree::Node) -> Vec<f64> {
    node.text()
        .unwrap_or("")
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect()
}

#[test]
fn vtu_parses_back_to_the_same_mesh_and_fields() {
    let m = read_inp_str(DECK, "d.inp").unwrap();
    let u: Vec<[f64; 3]> = (0..9).map(|i| [i as f64, 0.5, -1e-7 * i as f64]).collect();
    let s = vec![
        [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
    ];
    let frame = Frame {
        points: m.nodes.clone(),
        cells: volume_cells(&m),
        point_data: vec![Field::vectors("U", &u)],
        cell_data: vec![
            Field::tensors("S", &s),
            Field::scalars("status", &[1.0, 0.0]),
        ],
    };
    let text = vtu_string(&frame).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
    let piece = doc.descendants().find(|n| n.has_tag_name("Piece")).unwrap();
    assert_eq!(piece.attribute("NumberOfPoints"), Some("9"));
    assert_eq!(piece.attribute("NumberOfCells"), Some("2"));
    let arr = |name: &str| {
        doc.descendants()
            .find(|n| n.has_tag_name("DataArray") && n.attribute("Name") == Some(name))
            .unwrap_or_else(|| panic!("array {name}"))
    };
    assert_eq!(
        numbers(arr("connectivity")),
        vec![0., 1., 2., 3., 4., 5., 6., 7., 1., 8., 2., 5.]
    );
    assert_eq!(numbers(arr("offsets")), vec![8.0, 12.0]);
    assert_eq!(numbers(arr("types")), vec![12.0, 10.0]);
    assert_eq!(
        numbers(arr("U")),
        u.iter().flatten().copied().collect::<Vec<_>>()
    );
    assert_eq!(arr("S").attribute("NumberOfComponents"), Some("6"));
    // Order 11,22,33,12,23,13 = ParaView's XX,YY,ZZ,XY,YZ,XZ, written as given.
    assert_eq!(
        numbers(arr("S")),
        s.iter().flatten().copied().collect::<Vec<_>>()
    );
    let pts = doc
        .descendants()
        .find(|n| n.has_tag_name("Points"))
        .unwrap();
    let p = numbers(
        pts.children()
            .find(|n| n.has_tag_name("DataArray"))
            .unwrap(),
    );
    assert_eq!(p, m.nodes.iter().flatten().copied().collect::<Vec<_>>());
}

#[test]
fn surface_cells_follow_the_abaqus_face_numbering() {
    let m = read_inp_str(DECK, "d.inp").unwrap();
    let c = face_cells(
        &m,
        &[FaceRef { elem: 0, face: 2 }, FaceRef { elem: 1, face: 1 }],
    );
    assert_eq!((c[0].vtk_type, c[0].points.clone()), (9, vec![4, 7, 6, 5]));
    assert_eq!((c[1].vtk_type, c[1].points.clone()), (5, vec![1, 8, 2]));
}

#[test]
fn wrong_field_lengths_and_point_indices_are_errors() {
    let m = read_inp_str(DECK, "d.inp").unwrap();
    let mut f = Frame {
        points: m.nodes.clone(),
        cells: volume_cells(&m),
        ..Frame::default()
    };
    f.point_data.push(Field::scalars("T", &[1.0; 8]));
    let e = vtu_string(&f).unwrap_err();
    assert!(
        matches!(
            e,
            OutputError::FieldLength {
                got: 8,
                expected: 9,
                ..
            }
        ),
        "{e}"
    );
    f.point_data.clear();
    f.points.truncate(5);
    assert!(matches!(
        vtu_string(&f).unwrap_err(),
        OutputError::PointIndex { .. }
    ));
}

#[test]
fn pvd_lists_the_frames_written_so_far() {
    let dir = std::env::temp_dir().join(format!("seatlab-io-pvd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let m = read_inp_str(DECK, "d.inp").unwrap();
    let frame = Frame {
        points: m.nodes.clone(),
        cells: volume_cells(&m),
        ..Frame::default()
    };
    let mut pvd = Pvd::new(&dir.join("r.pvd"));
    for (k, t) in [0.5, 1.0].iter().enumerate() {
        write_vtu(&dir.join(format!("f{k}.vtu")), &frame).unwrap();
        pvd.add(*t, &format!("f{k}.vtu")).unwrap();
    }
    let text = std::fs::read_to_string(dir.join("r.pvd")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let ds: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("DataSet"))
        .collect();
    assert_eq!(ds.len(), 2);
    assert_eq!(
        (ds[1].attribute("timestep"), ds[1].attribute("file")),
        (Some("1.0"), Some("f1.vtu"))
    );
    assert!(
        roxmltree::Document::parse(&std::fs::read_to_string(dir.join("f1.vtu")).unwrap()).is_ok()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn history_csv_has_the_documented_columns_and_values() {
    let m = read_inp_str(DECK, "d.inp").unwrap();
    let cols = history_columns(&m);
    let heads: Vec<String> = cols.iter().map(|c| c.header()).collect();
    assert_eq!(
        heads,
        [
            "U1@TOP", "U2@TOP", "U3@TOP", "RF1@BOT", "RF2@BOT", "RF3@BOT", "U1@BOT", "U2@BOT",
            "U3@BOT", "RF1@TOP", "RF2@TOP", "RF3@TOP"
        ]
    );
    let path = std::env::temp_dir().join(format!("seatlab-io-hist-{}.csv", std::process::id()));
    let mut h = History::create(&path, cols).unwrap();
    let u: Vec<[f64; 3]> = (0..9).map(|i| [0.0, 0.0, -(i as f64)]).collect();
    let rf: Vec<[f64; 3]> = (0..9).map(|i| [0.0, 1.0, 10.0 * i as f64]).collect();
    h.row(1, 1, 0.25, &u, &rf).unwrap();
    h.row(2, 3, 1.5, &u, &rf).unwrap();
    drop(h);
    let t = Table::read_csv(&path).unwrap();
    assert_eq!(&t.columns[..3], ["step", "increment", "time"]);
    assert_eq!(t.column("time").unwrap(), vec![0.25, 1.5]);
    // TOP = nodes 4..8 (0-based): mean u3 = -(4+5+6+7)/4; BOT = 0..4: sum rf3 = 10·(0+1+2+3).
    assert_eq!(t.column("U3@TOP").unwrap()[0], -5.5);
    assert_eq!(t.column("RF3@BOT").unwrap()[1], 60.0);
    assert_eq!(t.column("RF2@TOP").unwrap()[0], 4.0);
    assert_eq!(t.rows[1][..2], [2.0, 3.0]);
    std::fs::remove_file(&path).unwrap();
}
