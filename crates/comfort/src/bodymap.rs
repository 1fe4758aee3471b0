//! The body map (Mergl 2006; Hartung 2006, thesis Fig. 29 and Table 4): rectangles over the
//! pressure map, scaled to the occupant and aligned on the pressure distribution.
//!
//! **Cushion** (thesis Table 4, sizes in % of thigh length V and hip width H): buttocks 10/11
//! (V 34, H 40), middle of thigh 13/14 (V 33, H 40), front of thigh 16/17 (V 33, H 40), sides
//! 12/15 (V 100, H 10). They tile a rectangle of one thigh length by one hip width; the even
//! zones of each pair (10, 13, 16) and 12 are on the occupant's left.
//!
//! **Backrest**: the thesis names the zones (1/2 shoulder, 4 upper back, 6 lower back,
//! 8 coccyx, 7/9 lateral iliac crest) but not their sizes; the layout below (in fractions of
//! sitting acromion height H and biacromial breadth, bottom = seat end) is seatlab's assumption
//! pending Hartung's figure [U]: 8 centre, 0–12 % of H; 7 / 6 / 9 at 12–35 % (the iliac crest
//! sits ≈ 230 mm above the seat for an m50, ≈ 0.38 H); 3 / 4 / 5 at 35–60 %; 1 / 2 (shoulder
//! blades) at 60–80 % — the acromion itself does not touch the backrest, and 0.8 H ≈ 480 mm
//! stays near the top of a 457 mm mat; centre column ±20 % of the width, sides out to ±50 %.
//!
//! Map frame: x along columns, y along rows (mm, from the mat corner), z toward the occupant.
//! The body's forward (cushion) or upward (backrest) direction is ±y; with (forward, left, up)
//! right-handed, the occupant's left is −x when forward is +y.

use crate::anthropometry::MapDimensions;
use crate::map::PressureMap;
use serde::Serialize;

/// Which mat a map comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Part {
    /// Seat cushion (zones 10–17).
    Cushion,
    /// Backrest (zones 1–9).
    Backrest,
}

/// A zone in body coordinates: lateral `u` in units of the map width from the midline
/// (negative = occupant's left), longitudinal `v` in units of the map length from the
/// rear (cushion) or bottom (backrest) edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZoneDef {
    /// Zone number of the body map.
    pub id: u8,
    /// Short name.
    pub name: &'static str,
    /// Lateral extent [u0, u1] (fractions of the width, midline = 0).
    pub u: [f64; 2],
    /// Longitudinal extent [v0, v1] (fractions of the length).
    pub v: [f64; 2],
}

const fn z(id: u8, name: &'static str, u0: f64, u1: f64, v0: f64, v1: f64) -> ZoneDef {
    ZoneDef {
        id,
        name,
        u: [u0, u1],
        v: [v0, v1],
    }
}

/// Cushion zones from thesis Table 4.
pub const CUSHION_ZONES: [ZoneDef; 8] = [
    z(10, "buttock L", -0.40, 0.0, 0.0, 0.34),
    z(11, "buttock R", 0.0, 0.40, 0.0, 0.34),
    z(12, "side L", -0.50, -0.40, 0.0, 1.0),
    z(13, "mid thigh L", -0.40, 0.0, 0.34, 0.67),
    z(14, "mid thigh R", 0.0, 0.40, 0.34, 0.67),
    z(15, "side R", 0.40, 0.50, 0.0, 1.0),
    z(16, "front thigh L", -0.40, 0.0, 0.67, 1.0),
    z(17, "front thigh R", 0.0, 0.40, 0.67, 1.0),
];

/// Backrest zones (seatlab's assumed layout, see the module doc).
pub const BACKREST_ZONES: [ZoneDef; 9] = [
    z(1, "shoulder L", -0.50, 0.0, 0.60, 0.80),
    z(2, "shoulder R", 0.0, 0.50, 0.60, 0.80),
    z(3, "upper back side L", -0.50, -0.20, 0.35, 0.60),
    z(4, "upper back", -0.20, 0.20, 0.35, 0.60),
    z(5, "upper back side R", 0.20, 0.50, 0.35, 0.60),
    z(6, "lower back", -0.20, 0.20, 0.12, 0.35),
    z(7, "iliac crest L", -0.50, -0.20, 0.12, 0.35),
    z(8, "coccyx", -0.20, 0.20, 0.0, 0.12),
    z(9, "iliac crest R", 0.20, 0.50, 0.12, 0.35),
];

/// Where the map lies on the pressure map (mm, map frame).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Placement {
    /// x of the body midline, mm.
    pub midline_x_mm: f64,
    /// y of the rear (cushion) / bottom (backrest) edge of the map, mm.
    pub origin_y_mm: f64,
    /// +1 when the body's forward/upward direction is +y, −1 when it is −y.
    pub forward: f64,
    /// Map length (thigh length or back height), mm.
    pub length_mm: f64,
    /// Map width (hip width or shoulder width), mm.
    pub width_mm: f64,
}

/// A zone placed on the pressure map: an axis-aligned rectangle in mm.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Zone {
    /// Zone number.
    pub id: u8,
    /// Short name.
    pub name: &'static str,
    /// x range [x0, x1], mm.
    pub x_mm: [f64; 2],
    /// y range [y0, y1], mm.
    pub y_mm: [f64; 2],
}

/// A body map placed on a pressure map.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BodyMap {
    /// Cushion or backrest.
    pub part: Part,
    /// The placement used.
    pub placement: Placement,
    /// The zones, in mm on the pressure map.
    pub zones: Vec<Zone>,
}

/// Manual override of the automatic alignment: shifts added to it, or a full placement.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AlignOverride {
    /// Added to the midline x, mm.
    pub shift_x_mm: f64,
    /// Added to the origin y along the body's forward direction, mm.
    pub shift_forward_mm: f64,
    /// Reverse the detected forward direction.
    pub flip: bool,
    /// Swap the occupant's left and right (mirror of the lateral convention).
    pub swap_left_right: bool,
}

impl BodyMap {
    /// Places the zones of `part` with a given placement; `swap_lr` mirrors left and right.
    pub fn place(part: Part, p: Placement, swap_lr: bool) -> BodyMap {
        let defs: &[ZoneDef] = match part {
            Part::Cushion => &CUSHION_ZONES,
            Part::Backrest => &BACKREST_ZONES,
        };
        // occupant's left is −x when forward = +y (module doc)
        let left_sign = if swap_lr { p.forward } else { -p.forward };
        let zones = defs
            .iter()
            .map(|d| {
                let xa = p.midline_x_mm - left_sign * d.u[0] * p.width_mm;
                let xb = p.midline_x_mm - left_sign * d.u[1] * p.width_mm;
                let ya = p.origin_y_mm + p.forward * d.v[0] * p.length_mm;
                let yb = p.origin_y_mm + p.forward * d.v[1] * p.length_mm;
                Zone {
                    id: d.id,
                    name: d.name,
                    x_mm: [xa.min(xb), xa.max(xb)],
                    y_mm: [ya.min(yb), ya.max(yb)],
                }
            })
            .collect();
        BodyMap {
            part,
            placement: p,
            zones,
        }
    }

    /// Scales the map to the occupant and aligns it on `map` (thesis §4, "Correlation"):
    /// cushion — the ischial maximum inside 10/11 (at the middle of their length) and the grid
    /// centred laterally on the centre of pressure; the forward direction points from the
    /// ischial peaks toward the centre of pressure (the thighs lie in front). Backrest — bottom
    /// edge on the first loaded row from the seat end (row 0 unless flipped), centred on the
    /// lateral centre of pressure. Returns `None` for an unloaded map.
    pub fn align(
        part: Part,
        map: &PressureMap,
        dims: &MapDimensions,
        ov: &AlignOverride,
    ) -> Option<BodyMap> {
        let (cx, cy) = centre_of_pressure_mm(map)?;
        let (length_mm, width_mm) = match part {
            Part::Cushion => (dims.thigh_length_mm, dims.hip_width_mm),
            Part::Backrest => (dims.back_height_mm, dims.shoulder_width_mm),
        };
        let (mut forward, origin) = match part {
            Part::Cushion => {
                let it_y = ischial_peak_y(map, cx);
                let f = if cy >= it_y { 1.0 } else { -1.0 };
                let f = if ov.flip { -f } else { f };
                (f, it_y - f * 0.5 * CUSHION_ZONES[0].v[1] * length_mm)
            }
            Part::Backrest => {
                let f = if ov.flip { -1.0 } else { 1.0 };
                (f, first_loaded_edge_y(map, f))
            }
        };
        if forward == 0.0 {
            forward = 1.0;
        }
        let p = Placement {
            midline_x_mm: cx + ov.shift_x_mm,
            origin_y_mm: origin + forward * ov.shift_forward_mm,
            forward,
            length_mm,
            width_mm,
        };
        Some(BodyMap::place(part, p, ov.swap_left_right))
    }

    /// The zone with a given number.
    pub fn zone(&self, id: u8) -> Option<&Zone> {
        self.zones.iter().find(|z| z.id == id)
    }
}

/// Centre of pressure (x, y) in mm; `None` if the map carries no load.
pub fn centre_of_pressure_mm(map: &PressureMap) -> Option<(f64, f64)> {
    let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for r in 0..map.rows {
        for c in 0..map.cols {
            let p = map.load_value(r, c);
            s += p;
            sx += p * (c as f64 + 0.5) * map.pitch_col_mm;
            sy += p * (r as f64 + 0.5) * map.pitch_row_mm;
        }
    }
    (s > 0.0).then(|| (sx / s, sy / s))
}

/// y (mm) of the ischial peaks: the maxima of the 3×3-smoothed map left and right of `cx`,
/// averaged (smoothing keeps a single noisy cell from taking the role).
fn ischial_peak_y(map: &PressureMap, cx: f64) -> f64 {
    let smooth = |r: usize, c: usize| {
        let mut s = 0.0;
        for rr in r.saturating_sub(1)..=(r + 1).min(map.rows - 1) {
            for cc in c.saturating_sub(1)..=(c + 1).min(map.cols - 1) {
                s += map.load_value(rr, cc);
            }
        }
        s
    };
    let mut best = [(f64::MIN, 0usize); 2];
    for r in 0..map.rows {
        for c in 0..map.cols {
            let x = (c as f64 + 0.5) * map.pitch_col_mm;
            let side = usize::from(x >= cx);
            let s = smooth(r, c);
            if s > best[side].0 {
                best[side] = (s, r);
            }
        }
    }
    let rows: Vec<usize> = best.iter().filter(|b| b.0 > 0.0).map(|b| b.1).collect();
    let mean_row = rows.iter().sum::<usize>() as f64 / rows.len().max(1) as f64;
    (mean_row + 0.5) * map.pitch_row_mm
}

/// y (mm) of the outer edge of the first loaded row seen from the seat end (`forward` = +1:
/// from row 0 upward; −1: from the last row downward).
fn first_loaded_edge_y(map: &PressureMap, forward: f64) -> f64 {
    let loaded = |r: usize| (0..map.cols).any(|c| map.load_value(r, c) > 0.0);
    if forward > 0.0 {
        let r = (0..map.rows).find(|&r| loaded(r)).unwrap_or(0);
        r as f64 * map.pitch_row_mm
    } else {
        let r = (0..map.rows)
            .rev()
            .find(|&r| loaded(r))
            .unwrap_or(map.rows - 1);
        (r + 1) as f64 * map.pitch_row_mm
    }
}
