//! Every shape variable moves the mesh surface by the requested amount, measured on the mesh nodes
//! with plain geometry (distances and angles between nodes), and nothing else moves.

use seatlab_seat::{BlockGrid, Density, SeatModel, SeatSpec, build};

fn seat(spec: &SeatSpec) -> SeatModel {
    build(spec, Density::Default).expect("design builds")
}

fn vary(path: &str, value: f64) -> (SeatModel, SeatModel) {
    let base = SeatSpec::default();
    let varied = base.with(path, value).expect("admissible value");
    (seat(&base), seat(&varied))
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    dot(sub(a, b), sub(a, b)).sqrt()
}

/// Largest node displacement between two builds over the nodes of a block.
fn max_move(a: &SeatModel, b: &SeatModel, g: &BlockGrid) -> f64 {
    let n = g.ni * g.nj * g.nk;
    (g.node_offset..g.node_offset + n)
        .map(|i| dist(a.model.nodes[i], b.model.nodes[i]))
        .fold(0.0, f64::max)
}

/// Unit normal of the cushion plane measured on the mesh: the pan's rear and front centre nodes give
/// the along direction; the normal is it turned by 90° about y.
fn cushion_axes(s: &SeatModel) -> ([f64; 3], [f64; 3]) {
    let g = &s.cushion;
    let x = &s.model.nodes;
    let d = sub(x[g.node(g.ni - 1, g.nj / 2, 1)], x[g.node(0, g.nj / 2, 1)]);
    let l = dot(d, d).sqrt();
    let e = [d[0] / l, 0.0, d[2] / l];
    (e, [-e[2], 0.0, e[0]])
}

/// Index across of the first flank column on the +y side.
fn flank_start(g: &BlockGrid, s: &SeatModel, half_insert: f64) -> usize {
    let x = &s.model.nodes;
    (0..g.nj)
        .find(|&j| {
            (x[g.node(0, j, 1)][1].abs() - half_insert).abs() < 1e-9 && x[g.node(0, j, 1)][1] > 0.0
        })
        .expect("a node column on the insert edge")
}

#[test]
fn cushion_length_moves_the_front_edge_only() {
    let (a, b) = vary("cushion.length", 460.0);
    let g = &b.cushion;
    let x = &b.model.nodes;
    let top = g.nk - 1;
    let length = dist(
        x[g.node(g.ni - 1, g.nj / 2, top)],
        x[g.node(0, g.nj / 2, top)],
    );
    assert!((length - 460.0).abs() < 0.5, "measured length {length}");
    assert_eq!(
        max_move(&a, &b, &b.backrest),
        0.0,
        "the backrest must not move"
    );
    // Rear edge fixed, and no node leaves its line along the cushion.
    let (e, n) = cushion_axes(&a);
    for j in 0..g.nj {
        for k in 0..g.nk {
            assert_eq!(a.model.nodes[g.node(0, j, k)], x[g.node(0, j, k)]);
            for i in 0..g.ni {
                let d = sub(x[g.node(i, j, k)], a.model.nodes[g.node(i, j, k)]);
                assert!(
                    dot(d, n).abs() < 1e-9 && d[1].abs() < 1e-9,
                    "node moved off its line"
                );
                let expected = 20.0 * i as f64 / (g.ni - 1) as f64;
                assert!((dot(d, e) - expected).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn cushion_profile_along_rises_mid_length_by_its_amplitude() {
    let (a, b) = vary("cushion.profile_along", 10.0);
    let g = &b.cushion;
    let (_, n) = cushion_axes(&a);
    let top = g.nk - 1;
    let rise = |i, j, k| {
        dot(
            sub(
                b.model.nodes[g.node(i, j, k)],
                a.model.nodes[g.node(i, j, k)],
            ),
            n,
        )
    };
    for j in 0..g.nj {
        assert!(
            (rise(b.cushion_mid_row, j, top) - 10.0).abs() < 0.5,
            "apex rise at column {j}"
        );
        assert!(
            rise(0, j, top).abs() < 1e-9 && rise(g.ni - 1, j, top).abs() < 1e-9,
            "edges fixed"
        );
        assert!(
            rise(b.cushion_mid_row, j, 1).abs() < 1e-9,
            "the pan must not move"
        );
    }
    let peak = (0..g.ni)
        .map(|i| rise(i, g.nj / 2, top))
        .fold(f64::MIN, f64::max);
    assert!((peak - 10.0).abs() < 1e-9, "the apex is the highest point");
    assert_eq!(max_move(&a, &b, &b.backrest), 0.0);
}

#[test]
fn cushion_profile_across_moves_the_insert_only() {
    let (a, b) = vary("cushion.profile_across", -8.0);
    let g = &b.cushion;
    let (_, n) = cushion_axes(&a);
    let top = g.nk - 1;
    let edge = flank_start(g, &a, 170.0);
    for i in 0..g.ni {
        let p = |s: &SeatModel, j| s.model.nodes[g.node(i, j, top)];
        assert!(
            (dot(sub(p(&b, g.nj / 2), p(&a, g.nj / 2)), n) + 8.0).abs() < 0.5,
            "centre dip"
        );
        for j in (edge..g.nj).chain(0..=g.nj - 1 - edge) {
            assert!(
                dist(p(&b, j), p(&a, j)) < 1e-9,
                "insert edge and bolster nodes stay"
            );
        }
    }
    assert_eq!(max_move(&a, &b, &b.backrest), 0.0);
}

/// Flank angle measured in a cross-section row: the angle between the line from the insert-edge
/// node to the kink node and the cushion/backrest plane, from the mesh coordinates.
fn flank_angle(
    s: &SeatModel,
    g: &BlockGrid,
    row: usize,
    half_insert: f64,
    flank: usize,
    n: [f64; 3],
) -> f64 {
    let top = g.nk - 1;
    let j0 = flank_start(g, s, half_insert);
    let j1 = if s.model.nodes[g.node(0, j0 + 1, 1)][1] > s.model.nodes[g.node(0, j0, 1)][1] {
        j0 + flank
    } else {
        j0 - flank
    };
    let d = sub(
        s.model.nodes[g.node(row, j1, top)],
        s.model.nodes[g.node(row, j0, top)],
    );
    let up = dot(d, n);
    let across = d[1].abs();
    up.atan2(across).to_degrees()
}

#[test]
fn cushion_bolster_angle_is_measured_on_the_mesh() {
    let flank = Density::Default.counts().flank;
    for angle in [25.0, 35.0, 45.0] {
        let (a, b) = vary("cushion.bolster_angle", angle);
        let (_, n) = cushion_axes(&b);
        for row in [0, b.cushion_mid_row, b.cushion.ni - 1] {
            let m = flank_angle(&b, &b.cushion, row, 170.0, flank, n);
            assert!((m - angle).abs() < 0.2, "measured {m} for {angle}");
        }
        // The insert and the backrest do not move.
        let g = &b.cushion;
        let edge = flank_start(g, &a, 170.0);
        for j in g.nj - edge..=edge {
            for i in 0..g.ni {
                let k = g.nk - 1;
                assert!(
                    dist(
                        a.model.nodes[g.node(i, j, k)],
                        b.model.nodes[g.node(i, j, k)]
                    ) < 1e-9
                );
            }
        }
        assert_eq!(max_move(&a, &b, &b.backrest), 0.0);
    }
}

#[test]
fn backrest_lumbar_profile_and_bolster_angle() {
    let (a, b) = vary("backrest.lumbar_profile", 10.0);
    let g = &b.backrest;
    let front = g.nk - 1;
    let nc = b.frame.backrest_normal;
    let fwd = |i, j| {
        dot(
            sub(
                b.model.nodes[g.node(i, j, front)],
                a.model.nodes[g.node(i, j, front)],
            ),
            nc,
        )
    };
    for j in 0..g.nj {
        assert!((fwd(b.backrest_lumbar_row, j) - 10.0).abs() < 0.5);
        assert!(fwd(0, j).abs() < 1e-9 && fwd(g.ni - 1, j).abs() < 1e-9);
    }
    assert_eq!(
        max_move(&a, &b, &b.cushion),
        0.0,
        "the cushion must not move"
    );

    let flank = Density::Default.counts().flank;
    for angle in [25.0, 45.0] {
        let (a, b) = vary("backrest.bolster_angle", angle);
        let m = flank_angle(&b, &b.backrest, b.backrest_lumbar_row, 160.0, flank, nc);
        assert!((m - angle).abs() < 0.2, "measured {m} for {angle}");
        assert_eq!(max_move(&a, &b, &b.cushion), 0.0);
    }
}

#[test]
fn pan_angle_and_recline_are_the_mesh_plane_angles() {
    let spec = SeatSpec::default().with("cushion.pan_angle", 15.0).unwrap();
    let spec = spec.with("backrest.recline", 27.0).unwrap();
    let s = seat(&spec);
    let (e, _) = cushion_axes(&s);
    assert!((e[2].atan2(e[0]).to_degrees() - 15.0).abs() < 0.2);
    let g = &s.backrest;
    let x = &s.model.nodes;
    let d = sub(x[g.node(g.ni - 1, g.nj / 2, 1)], x[g.node(0, g.nj / 2, 1)]);
    assert!(((-d[0]).atan2(d[2]).to_degrees() - 27.0).abs() < 0.2);
}
