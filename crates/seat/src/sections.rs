//! Cross-sections of the built seat for pictures and for measuring the shape: the grid planes on the
//! centre line (side view of cushion and backrest) and across the cushion at mid-length and the
//! backrest at the lumbar apex. Each is a node plane of the structured mesh, so what is drawn and
//! measured are the mesh's own nodes.

use crate::shape::{dot, sub};
use crate::{BlockGrid, SeatModel};

/// One block cut by a grid plane: the mesh lines in the plane and the section's outline (closed),
/// in the panel's 2-D coordinates (mm).
#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    pub lines: Vec<Vec<(f64, f64)>>,
    pub outline: Vec<(f64, f64)>,
}

/// A picture panel: title, axis labels and the cut blocks.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub patches: Vec<Patch>,
}

/// Cuts a block along a plane of grid nodes `node(u, v)`, u = 0..nu, v = 0..nv (v through the
/// thickness), mapped to 2-D by `map`.
fn patch(
    nu: usize,
    nv: usize,
    node: impl Fn(usize, usize) -> usize,
    map: impl Fn(usize) -> (f64, f64),
) -> Patch {
    let p = |u, v| map(node(u, v));
    let mut lines: Vec<Vec<(f64, f64)>> = (0..nv)
        .map(|v| (0..nu).map(|u| p(u, v)).collect())
        .collect();
    lines.extend((0..nu).map(|u| (0..nv).map(|v| p(u, v)).collect()));
    let mut outline: Vec<(f64, f64)> = (0..nu).map(|u| p(u, 0)).collect();
    outline.extend((1..nv).map(|v| p(nu - 1, v)));
    outline.extend((0..nu - 1).rev().map(|u| p(u, nv - 1)));
    outline.extend((0..nv - 1).rev().map(|v| p(0, v)));
    Patch { lines, outline }
}

/// Centre-line cut of a block (its middle column across), in global (x, z).
fn centre(seat: &SeatModel, g: &BlockGrid) -> Patch {
    let x = &seat.model.nodes;
    patch(
        g.ni,
        g.nk,
        |u, v| g.node(u, g.nj / 2, v),
        |n| (x[n][0], x[n][2]),
    )
}

/// The three panels: side view on the centre line, cushion across at mid-length (y, height above
/// the pan), backrest across at the lumbar apex (y, distance from the frame surface).
pub fn panels(seat: &SeatModel) -> Vec<Panel> {
    let x = &seat.model.nodes;
    let f = &seat.frame;
    let (c, b) = (&seat.cushion, &seat.backrest);
    let cushion_across = patch(
        c.nj,
        c.nk,
        |u, v| c.node(seat.cushion_mid_row, u, v),
        |n| (x[n][1], dot(x[n], f.cushion_normal)),
    );
    let backrest_across = patch(
        b.nj,
        b.nk,
        |u, v| b.node(seat.backrest_lumbar_row, u, v),
        |n| {
            (
                x[n][1],
                dot(sub(x[n], f.backrest_origin), f.backrest_normal),
            )
        },
    );
    let panel = |title: &str, xl: &str, yl: &str, patches| Panel {
        title: title.into(),
        x_label: xl.into(),
        y_label: yl.into(),
        patches,
    };
    vec![
        panel(
            "centre line (side view)",
            "x (mm)",
            "z (mm)",
            vec![centre(seat, c), centre(seat, b)],
        ),
        panel(
            "cushion across, mid-length",
            "y (mm)",
            "height above pan (mm)",
            vec![cushion_across],
        ),
        panel(
            "backrest across, lumbar apex",
            "y (mm)",
            "depth from frame (mm)",
            vec![backrest_across],
        ),
    ]
}
