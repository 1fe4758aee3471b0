//! The seat's shape as a map from grid indices to points: the morphing that turns the design
//! variables into node coordinates.
//!
//! Cushion and backrest are structured blocks. A block's node (i, j, k) has a station along the
//! block (thigh direction or backrest height), a station across (y) and a layer through the
//! thickness. The stations across are fixed by the bolster geometry: insert, bolster flank and
//! bolster top each carry a fixed number of columns, so the flank kink is always a grid line and a
//! bolster angle is measured exactly between two nodes. Along the block a node always sits at the
//! profile apex. Through the thickness the layers are: suspension (k = 0..1), foam layers (evenly
//! spaced), cover (last layer, constant thickness along the thickness direction). The topology
//! depends on the mesh density only, never on the design: every design of a study has the same
//! nodes and elements, moved.

use crate::mesh::Counts;
use crate::spec::{BackrestSpec, CushionSpec, SeatSpec};

/// Smooth unit bump on ξ ∈ [0, 1] with its apex f = 1 at ξ = ξp and f = 0 with zero slope at both
/// ends: f = sin²(π/2 · ξ/ξp) for ξ ≤ ξp, cos²(π/2 · (ξ − ξp)/(1 − ξp)) beyond (C¹ everywhere).
pub fn bump(xi: f64, xi_peak: f64) -> f64 {
    use std::f64::consts::FRAC_PI_2;
    if xi <= xi_peak {
        (FRAC_PI_2 * xi / xi_peak).sin().powi(2)
    } else {
        (FRAC_PI_2 * (xi - xi_peak) / (1.0 - xi_peak)).cos().powi(2)
    }
}

/// The cross-section across a cushion or backrest: insert of width `wi` with a cos² profile of
/// amplitude `a_across`, and bolsters whose flank rises at `angle_deg` to `height`, then flat.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    pub width: f64,
    pub insert_width: f64,
    pub bolster_height: f64,
    pub bolster_angle_deg: f64,
    pub profile_across: f64,
}

impl Section {
    /// Width of one bolster (mm).
    pub fn bolster_width(&self) -> f64 {
        0.5 * (self.width - self.insert_width)
    }

    /// Width of the flank, from the insert edge to the kink at the bolster top (mm):
    /// h / tan β.
    pub fn flank_width(&self) -> f64 {
        self.bolster_height / self.bolster_angle_deg.to_radians().tan()
    }

    /// Rise of the surface above the nominal insert surface at lateral position y (mm):
    /// a·cos²(πy/wᵢ) on the insert, min(d·tan β, h) on a bolster (d = |y| − wᵢ/2).
    pub fn rise(&self, y: f64) -> f64 {
        let d = y.abs() - 0.5 * self.insert_width;
        if d <= 0.0 {
            self.profile_across * (std::f64::consts::PI * y / self.insert_width).cos().powi(2)
        } else {
            (d * self.bolster_angle_deg.to_radians().tan()).min(self.bolster_height)
        }
    }

    /// Node stations across, from −W/2 to +W/2, and for each element column whether it is insert.
    pub fn stations(&self, c: &Counts) -> (Vec<f64>, Vec<bool>) {
        let (half_i, wf, wb) = (
            0.5 * self.insert_width,
            self.flank_width(),
            self.bolster_width(),
        );
        let mut right = Vec::new(); // from the centre line outwards, y ≥ 0
        let half_n = c.insert / 2;
        right.extend((0..=half_n).map(|m| half_i * m as f64 / half_n as f64));
        right.extend((1..=c.flank).map(|m| half_i + wf * m as f64 / c.flank as f64));
        right.extend(
            (1..=c.bolster_top).map(|m| half_i + wf + (wb - wf) * m as f64 / c.bolster_top as f64),
        );
        let mut ys: Vec<f64> = right.iter().skip(1).rev().map(|y| -y).collect();
        ys.extend(&right);
        let lateral = c.flank + c.bolster_top;
        let insert: Vec<bool> = (0..ys.len() - 1)
            .map(|col| col >= lateral && col < lateral + c.insert)
            .collect();
        (ys, insert)
    }
}

/// Unit vectors of a plane rotated by `deg` about the y axis: (cos, 0, sin) and (−sin, 0, cos).
fn axes(deg: f64) -> ([f64; 3], [f64; 3]) {
    let (s, c) = deg.to_radians().sin_cos();
    ([c, 0.0, s], [-s, 0.0, c])
}

/// The seat's placement: cushion and backrest axes and the backrest origin, all in mm.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct SeatFrame {
    /// Cushion direction along the thigh (forward, tilted up by the pan angle).
    pub cushion_along: [f64; 3],
    /// Cushion thickness direction (towards the occupant).
    pub cushion_normal: [f64; 3],
    /// Backrest direction up along its plane (tilted back by the recline).
    pub backrest_up: [f64; 3],
    /// Backrest thickness direction (towards the occupant).
    pub backrest_normal: [f64; 3],
    /// Bottom of the backrest frame surface on the centre line (backrest local origin).
    pub backrest_origin: [f64; 3],
}

/// Clearance between the backrest's foremost bottom point and the cushion's rear plane (mm).
pub const BACKREST_CLEARANCE: f64 = 5.0;

impl SeatFrame {
    /// Places the backrest behind the cushion: its foremost bottom point (the bolster top at the
    /// bottom edge, c = D + h_b) lies `BACKREST_CLEARANCE` behind the cushion's rear plane, at the
    /// height of the cushion's insert surface; so every backrest point has a negative coordinate along
    /// the cushion (the two parts cannot overlap while the recline exceeds the pan angle).
    pub fn new(cu: &CushionSpec, br: &BackrestSpec) -> Self {
        let (es, n) = axes(cu.pan_angle);
        let (ec, ea) = axes(br.recline);
        let cos_rel = dot(ec, es);
        let back = BACKREST_CLEARANCE + br.bolster_height * cos_rel;
        let front_bottom = add(scale(n, cu.thickness), scale(es, -back));
        let origin = add(front_bottom, scale(ec, -br.thickness));
        SeatFrame {
            cushion_along: es,
            cushion_normal: n,
            backrest_up: ea,
            backrest_normal: ec,
            backrest_origin: origin,
        }
    }
}

/// Through-thickness coordinate of layer k given the local surface height h (mm): k = 0 is the
/// frame side of the suspension, k = 1 the foam bottom, k = 1..=nf+1 evenly through the foam up to
/// h − t_cover, the last layer the occupant surface h.
fn layer(k: usize, nf: usize, h: f64, t_cover: f64, t_susp: f64) -> f64 {
    match k {
        0 => -t_susp,
        k if k <= nf + 1 => (k - 1) as f64 / nf as f64 * (h - t_cover),
        _ => h,
    }
}

/// Node positions of the cushion grid, x fastest then y then the layer (i, j, k).
pub fn cushion_nodes(spec: &SeatSpec, c: &Counts, frame: &SeatFrame) -> Grid {
    let cu = &spec.cushion;
    let sec = cushion_section(cu);
    let (ys, insert) = sec.stations(c);
    let (es, n) = (frame.cushion_along, frame.cushion_normal);
    let ni = c.along + 1;
    let nk = c.foam_layers + 3;
    let mut pts = Vec::with_capacity(ni * ys.len() * nk);
    for k in 0..nk {
        for &y in &ys {
            for i in 0..ni {
                let xi = i as f64 / c.along as f64;
                let h = cu.thickness + cu.profile_along * bump(xi, 0.5) + sec.rise(y);
                let r = layer(
                    k,
                    c.foam_layers,
                    h,
                    spec.cover.thickness,
                    spec.suspension.layer_thickness,
                );
                let s = xi * cu.length;
                pts.push(add(scale(es, s), add([0.0, y, 0.0], scale(n, r))));
            }
        }
    }
    Grid {
        ni,
        nj: ys.len(),
        nk,
        points: pts,
        insert_columns: insert,
    }
}

/// Node positions of the backrest grid: i up the backrest (a node at the lumbar apex), j across
/// from +y to −y (so that (i, j, k) is right-handed with k towards the occupant), k the layer.
pub fn backrest_nodes(spec: &SeatSpec, c: &Counts, frame: &SeatFrame) -> Grid {
    let br = &spec.backrest;
    let sec = backrest_section(br);
    let (mut ys, mut insert) = sec.stations(c);
    ys.reverse();
    insert.reverse();
    let (below, above) = (c.height_below, c.height_above);
    let a_l = br.lumbar_height;
    let heights: Vec<f64> = (0..=below)
        .map(|m| a_l * m as f64 / below as f64)
        .chain((1..=above).map(|m| a_l + (br.height - a_l) * m as f64 / above as f64))
        .collect();
    let (ea, ec, o) = (
        frame.backrest_up,
        frame.backrest_normal,
        frame.backrest_origin,
    );
    let ni = heights.len();
    let nk = c.foam_layers + 3;
    let mut pts = Vec::with_capacity(ni * ys.len() * nk);
    for k in 0..nk {
        for &y in &ys {
            for &a in &heights {
                let bump_a = bump(a / br.height, a_l / br.height);
                let h = br.thickness + br.lumbar_profile * bump_a + sec.rise(y);
                let cc = layer(
                    k,
                    c.foam_layers,
                    h,
                    spec.cover.thickness,
                    spec.suspension.layer_thickness,
                );
                pts.push(add(o, add(scale(ea, a), add([0.0, y, 0.0], scale(ec, cc)))));
            }
        }
    }
    Grid {
        ni,
        nj: ys.len(),
        nk,
        points: pts,
        insert_columns: insert,
    }
}

/// The cushion's cross-section parameters.
pub fn cushion_section(cu: &CushionSpec) -> Section {
    Section {
        width: cu.width,
        insert_width: cu.insert_width,
        bolster_height: cu.bolster_height,
        bolster_angle_deg: cu.bolster_angle,
        profile_across: cu.profile_across,
    }
}

/// The backrest's cross-section parameters (no profile across: its profile is the lumbar one).
pub fn backrest_section(br: &BackrestSpec) -> Section {
    Section {
        width: br.width,
        insert_width: br.insert_width,
        bolster_height: br.bolster_height,
        bolster_angle_deg: br.bolster_angle,
        profile_across: 0.0,
    }
}

/// A structured grid of node positions: node (i, j, k) is `points[(k·nj + j)·ni + i]`.
#[derive(Clone, Debug)]
pub struct Grid {
    pub ni: usize,
    pub nj: usize,
    pub nk: usize,
    pub points: Vec<[f64; 3]>,
    /// For each element column across (nj − 1 of them): true if it belongs to the insert.
    pub insert_columns: Vec<bool>,
}

impl Grid {
    /// Local index of node (i, j, k).
    pub fn at(&self, i: usize, j: usize, k: usize) -> usize {
        (k * self.nj + j) * self.ni + i
    }
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
