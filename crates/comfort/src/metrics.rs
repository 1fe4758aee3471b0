//! Per-zone metrics (thesis §4 "Correlation", after Mergl 2006) and left/right symmetry.
//!
//! A cell belongs to a zone by the fraction `w` of its area inside the zone's rectangle, so that
//! zone loads sum to the load inside the map and converge to the integral of the pressure
//! over the zone as the pitch goes to zero:
//! - load F_z = Σ w·p·A (N; kPa·mm² = 1e-3 N); load % = 100·F_z / F_mat (whole mat);
//! - mean pressure = Σ w·p / Σ w over loaded cells (p > 0), kPa ("mean of loaded cells");
//! - contact area = Σ w·A over loaded cells, cm²;
//! - maximum pressure = max p over cells with w ≥ ½ (their centre inside), kPa.

use crate::bodymap::{BodyMap, Zone};
use crate::map::PressureMap;
use serde::Serialize;

/// Metrics of one zone.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ZoneMetrics {
    /// Zone number.
    pub zone: u8,
    /// Zone name.
    pub name: &'static str,
    /// Zone load / whole-mat load, %.
    pub load_pct: f64,
    /// Zone load, N.
    pub load_n: f64,
    /// Highest cell pressure, kPa.
    pub max_kpa: f64,
    /// Mean pressure of loaded cells, kPa.
    pub mean_kpa: f64,
    /// Loaded area, cm².
    pub contact_area_cm2: f64,
}

/// Left/right balance about a midline.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Symmetry {
    /// x of the midline used, mm.
    pub midline_x_mm: f64,
    /// Load on the −x side, N.
    pub load_minus_x_n: f64,
    /// Load on the +x side, N.
    pub load_plus_x_n: f64,
    /// Symmetry index SI = 100·(1 − |F₋ − F₊| / (F₋ + F₊)), % (100 = perfectly balanced).
    pub index_pct: f64,
}

/// Fraction of cell (r, c) inside the rectangle of `z`.
pub fn overlap(map: &PressureMap, r: usize, c: usize, z: &Zone) -> f64 {
    let (x0, x1) = (
        c as f64 * map.pitch_col_mm,
        (c + 1) as f64 * map.pitch_col_mm,
    );
    let (y0, y1) = (
        r as f64 * map.pitch_row_mm,
        (r + 1) as f64 * map.pitch_row_mm,
    );
    let ox = (x1.min(z.x_mm[1]) - x0.max(z.x_mm[0])).max(0.0);
    let oy = (y1.min(z.y_mm[1]) - y0.max(z.y_mm[0])).max(0.0);
    ox * oy / map.cell_area_mm2()
}

/// Metrics of every zone of `body` on `map` (definitions in the module doc).
pub fn zone_metrics(map: &PressureMap, body: &BodyMap) -> Vec<ZoneMetrics> {
    let total_n = map.totals().load_n;
    let a = map.cell_area_mm2();
    body.zones
        .iter()
        .map(|z| {
            let (mut f, mut wl, mut wp, mut mx) = (0.0, 0.0, 0.0, 0.0f64);
            let (c0, c1) = index_range(z.x_mm, map.pitch_col_mm, map.cols);
            let (r0, r1) = index_range(z.y_mm, map.pitch_row_mm, map.rows);
            for r in r0..r1 {
                for c in c0..c1 {
                    let w = overlap(map, r, c, z);
                    let p = map.load_value(r, c);
                    if w <= 0.0 || p <= 0.0 {
                        continue;
                    }
                    f += w * p * a * 1e-3;
                    wl += w;
                    wp += w * p;
                    if w >= 0.5 {
                        mx = mx.max(p);
                    }
                }
            }
            ZoneMetrics {
                zone: z.id,
                name: z.name,
                load_pct: if total_n > 0.0 {
                    100.0 * f / total_n
                } else {
                    0.0
                },
                load_n: f,
                max_kpa: mx,
                mean_kpa: if wl > 0.0 { wp / wl } else { 0.0 },
                contact_area_cm2: wl * a / 100.0,
            }
        })
        .collect()
}

/// Cells whose extent meets [lo, hi] (mm) along an axis of `n` cells of `pitch`.
fn index_range(lim: [f64; 2], pitch: f64, n: usize) -> (usize, usize) {
    let a = (lim[0] / pitch).floor().max(0.0) as usize;
    let b = ((lim[1] / pitch).ceil().max(0.0) as usize).min(n);
    (a.min(n), b)
}

/// Load on either side of the midline x = `mid` (a straddling column is split by area).
pub fn symmetry(map: &PressureMap, mid: f64) -> Symmetry {
    let a = map.cell_area_mm2();
    let (mut lm, mut lp) = (0.0, 0.0);
    for r in 0..map.rows {
        for c in 0..map.cols {
            let f = map.load_value(r, c) * a * 1e-3;
            let x0 = c as f64 * map.pitch_col_mm;
            let frac_minus = ((mid - x0) / map.pitch_col_mm).clamp(0.0, 1.0);
            lm += f * frac_minus;
            lp += f * (1.0 - frac_minus);
        }
    }
    let s = lm + lp;
    Symmetry {
        midline_x_mm: mid,
        load_minus_x_n: lm,
        load_plus_x_n: lp,
        index_pct: if s > 0.0 {
            100.0 * (1.0 - (lm - lp).abs() / s)
        } else {
            100.0
        },
    }
}
