//! The Gmsh `.msh` 4.1 reader on files built by hand from the format's documentation
//! (Gmsh Reference Manual §10.1): the same two-hex mesh in ASCII and in binary, a 10-node
//! tet whose mid-edge nodes must land in Abaqus order, and malformed files.

use std::path::Path;

use seatlab_io::msh::parse_msh;
use seatlab_model::{ElementKind, FaceRef, Surface};

/// Grid (i, j, k) ∈ 3×2×2 → node tag 1 + i + 3(j + 2k), coordinates (i, j, k).
fn grid() -> Vec<(i64, [f64; 3])> {
    let mut v = Vec::new();
    for k in 0..2 {
        for j in 0..2 {
            for i in 0..3 {
                v.push((1 + i + 3 * (j + 2 * k), [i as f64, j as f64, k as f64]));
            }
        }
    }
    v
}

const HEXES: [[i64; 8]; 2] = [[1, 2, 5, 4, 7, 8, 11, 10], [2, 3, 6, 5, 8, 9, 12, 11]];
const QUADS: [[i64; 4]; 2] = [[7, 8, 11, 10], [8, 9, 12, 11]];

fn ascii() -> String {
    let mut s = String::from(
        "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 20 \"Top\"\n3 10 \"Foam\"\n$EndPhysicalNames\n\
$Entities\n0 0 1 1\n2 0 0 1 2 1 1 1 20 0\n1 0 0 0 2 1 1 1 10 0\n$EndEntities\n$Nodes\n1 12 1 12\n3 1 0 12\n",
    );
    for (t, _) in grid() {
        s += &format!("{t}\n");
    }
    for (_, x) in grid() {
        s += &format!("{} {} {}\n", x[0], x[1], x[2]);
    }
    s += "$EndNodes\n$NodeData\n1\n\"ignored\"\n$EndNodeData\n$Elements\n2 4 1 4\n2 2 3 2\n";
    for (k, q) in QUADS.iter().enumerate() {
        s += &format!("{} {}\n", 3 + k, q.map(|n| n.to_string()).join(" "));
    }
    s += "3 1 5 2\n";
    for (k, h) in HEXES.iter().enumerate() {
        s += &format!("{} {}\n", 1 + k, h.map(|n| n.to_string()).join(" "));
    }
    s + "$EndElements\n"
}

fn binary() -> Vec<u8> {
    let mut b: Vec<u8> = b"$MeshFormat\n4.1 1 8\n".to_vec();
    let i = |b: &mut Vec<u8>, v: i32| b.extend(v.to_le_bytes());
    let z = |b: &mut Vec<u8>, v: u64| b.extend(v.to_le_bytes());
    let d = |b: &mut Vec<u8>, v: f64| b.extend(v.to_le_bytes());
    i(&mut b, 1);
    b.extend(b"\n$EndMeshFormat\n$PhysicalNames\n2\n2 20 \"Top\"\n3 10 \"Foam\"\n$EndPhysicalNames\n$Entities\n");
    for n in [0, 0, 1, 1] {
        z(&mut b, n);
    }
    for (tag, phys) in [(1, 20), (1, 10)] {
        i(&mut b, tag);
        for v in [0.0, 0.0, 0.0, 2.0, 1.0, 1.0] {
            d(&mut b, v);
        }
        z(&mut b, 1);
        i(&mut b, phys);
        z(&mut b, 0);
    }
    b.extend(b"\n$EndEntities\n$Nodes\n");
    for n in [1, 12, 1, 12] {
        z(&mut b, n);
    }
    for v in [3, 1, 0] {
        i(&mut b, v);
    }
    z(&mut b, 12);
    for (t, _) in grid() {
        z(&mut b, t as u64);
    }
    for (_, x) in grid() {
        x.iter().for_each(|&v| d(&mut b, v));
    }
    b.extend(b"\n$EndNodes\n$Elements\n");
    for n in [2, 4, 1, 4] {
        z(&mut b, n);
    }
    for v in [2, 1, 3] {
        i(&mut b, v);
    }
    z(&mut b, 2);
    for (k, q) in QUADS.iter().enumerate() {
        z(&mut b, 3 + k as u64);
        q.iter().for_each(|&n| z(&mut b, n as u64));
    }
    for v in [3, 1, 5] {
        i(&mut b, v);
    }
    z(&mut b, 2);
    for (k, h) in HEXES.iter().enumerate() {
        z(&mut b, 1 + k as u64);
        h.iter().for_each(|&n| z(&mut b, n as u64));
    }
    b.extend(b"\n$EndElements\n");
    b
}

#[test]
fn ascii_and_binary_files_give_the_same_model_with_physical_groups_as_sets() {
    let a = parse_msh(ascii().as_bytes(), Path::new("a.msh")).unwrap();
    let b = parse_msh(&binary(), Path::new("b.msh")).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.nodes.len(), 12);
    assert_eq!(a.nodes[4], [1.0, 1.0, 0.0]);
    assert_eq!(a.elements.len(), 2);
    assert_eq!(a.elements[1].kind, ElementKind::Hex8);
    assert_eq!(a.elements[1].label, 2);
    let labels: Vec<i64> = a.elements[1]
        .nodes
        .iter()
        .map(|&n| a.node_labels[n])
        .collect();
    assert_eq!(labels, HEXES[1]);
    assert_eq!(a.elem_sets["FOAM"], vec![0, 1]);
    assert_eq!(a.node_sets["FOAM"].len(), 12);
    assert_eq!(a.node_sets["TOP"], vec![6, 7, 8, 9, 10, 11]);
    // The top quads are the Abaqus S2 faces (nodes 5-8) of both hexes.
    assert_eq!(
        a.surfaces["TOP"],
        Surface::Element(vec![
            FaceRef { elem: 0, face: 2 },
            FaceRef { elem: 1, face: 2 }
        ])
    );
}

#[test]
fn ten_node_tet_mid_edge_nodes_are_put_in_abaqus_order() {
    let corners = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    // Gmsh order of the mid-edge nodes: edges 0-1, 1-2, 2-0, 3-0, 3-2, 3-1.
    let edges = [(0, 1), (1, 2), (2, 0), (3, 0), (3, 2), (3, 1)];
    let mut s = String::from("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 10 1 10\n3 1 0 10\n");
    (1..=10).for_each(|t| s += &format!("{t}\n"));
    let mid = |a: [f64; 3], b: [f64; 3]| {
        [
            (a[0] + b[0]) / 2.0,
            (a[1] + b[1]) / 2.0,
            (a[2] + b[2]) / 2.0,
        ]
    };
    let mut pts = corners.to_vec();
    pts.extend(edges.iter().map(|&(a, b)| mid(corners[a], corners[b])));
    pts.iter()
        .for_each(|p| s += &format!("{} {} {}\n", p[0], p[1], p[2]));
    s += "$EndNodes\n$Elements\n1 1 1 1\n3 1 11 1\n1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n";
    let m = parse_msh(s.as_bytes(), Path::new("t.msh")).unwrap();
    assert_eq!(m.elements[0].kind, ElementKind::Tet10);
    // Abaqus C3D10: nodes 5..10 on edges 1-2, 2-3, 3-1, 1-4, 2-4, 3-4.
    let abaqus_edges = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)];
    for (k, &(a, b)) in abaqus_edges.iter().enumerate() {
        assert_eq!(
            m.nodes[m.elements[0].nodes[4 + k]],
            mid(corners[a], corners[b]),
            "mid-edge node {}",
            5 + k
        );
    }
}

#[test]
fn malformed_files_are_errors_with_position() {
    let e = parse_msh(
        b"$MeshFormat\n2.2 0 8\n$EndMeshFormat\n",
        Path::new("old.msh"),
    )
    .unwrap_err();
    assert!(
        e.to_string().starts_with("old.msh: line 2: expected '4.1"),
        "{e}"
    );
    let bad = ascii().replace("3 1 5 2\n", "3 1 17 2\n");
    let e = parse_msh(bad.as_bytes(), Path::new("a.msh")).unwrap_err();
    assert!(e.message.contains("element type 17"), "{e}");
    let bad = ascii().replace("12 11\n$EndElements", "12 99\n$EndElements");
    let e = parse_msh(bad.as_bytes(), Path::new("a.msh")).unwrap_err();
    assert!(e.message.contains("undefined node 99"), "{e}");
    let mut b = binary();
    b.truncate(b.len() - 40);
    let e = parse_msh(&b, Path::new("b.msh")).unwrap_err();
    assert!(e.at.starts_with("byte "), "{e}");
    assert!(parse_msh(b"hello", Path::new("x.msh")).is_err());
}
