//! Map corrections the thesis applies before the zone analysis (§4, "Experimental study"):
//! symmetrisation — the mean of the map and its mirror about the body's midline (as in
//! Mergl et al. 2006 and Siefert et al. 2008), to remove leaning and pedal-leg asymmetry —
//! and the backrest lateral-edge correction for edge cells whose pressure "suddenly reduced
//! to zero". The thesis does not say how it corrected; seatlab's definition is stated on
//! [`fill_lateral_gaps`].

use crate::map::PressureMap;

/// Result of [`symmetrise`]: the map, the midline actually used, and the load that the mirror
/// image put outside the mat (0 when the loaded area's mirror lies inside the mat).
#[derive(Clone, Debug, PartialEq)]
pub struct Symmetrised {
    /// ½ (p + mirror(p)), kPa.
    pub map: PressureMap,
    /// The midline used, mm: the requested one snapped to the nearest half pitch, so that the
    /// mirror maps cells onto cells exactly.
    pub midline_x_mm: f64,
    /// Fraction of the load lost off the mat edge by mirroring (0 … 1).
    pub lost_fraction: f64,
}

/// Symmetrises `map` about x = `midline_x_mm` (snapped to a multiple of half the column
/// pitch): p_s(c) = ½ (p(c) + p(c*)), with c* the mirror column. Blanked cells count as 0.
/// Σ p_s = Σ p exactly when every loaded cell's mirror is on the mat (`lost_fraction` = 0).
pub fn symmetrise(map: &PressureMap, midline_x_mm: f64) -> Symmetrised {
    let h = map.pitch_col_mm / 2.0;
    // 2·midline in units of the pitch (an integer k): mirror column of c is k − 1 − c.
    let k = ((2.0 * midline_x_mm / map.pitch_col_mm).round()) as i64;
    let mut out = map.clone();
    let (mut total, mut lost) = (0.0, 0.0);
    for r in 0..map.rows {
        for c in 0..map.cols {
            let p = map.load_value(r, c);
            total += p;
            let m = k - 1 - c as i64;
            let pm = if (0..map.cols as i64).contains(&m) {
                map.load_value(r, m as usize)
            } else {
                lost += p;
                0.0
            };
            *out.at_mut(r, c) = 0.5 * (p + pm);
        }
    }
    Symmetrised {
        map: out,
        midline_x_mm: k as f64 * h,
        lost_fraction: if total > 0.0 { lost / total } else { 0.0 },
    }
}

/// Backrest lateral-edge correction: in each row, a run of at most `max_gap` unloaded (or
/// blanked) cells lying between two loaded cells of that row is filled by linear interpolation
/// between them. Returns the number of cells filled. This repairs contact that "suddenly
/// reduces to zero" inside the lateral contact band (a sensor bridging over the bolster
/// seam) without touching the true edge of the contact (the row's outermost loaded cells).
pub fn fill_lateral_gaps(map: &mut PressureMap, max_gap: usize) -> usize {
    let mut filled = 0;
    for r in 0..map.rows {
        let mut last_loaded: Option<usize> = None;
        for c in 0..map.cols {
            let p = map.load_value(r, c);
            if p <= 0.0 {
                continue;
            }
            if let Some(a) = last_loaded {
                let gap = c - a - 1;
                if gap > 0 && gap <= max_gap {
                    let (pa, pb) = (map.at(r, a), p);
                    for g in 1..=gap {
                        let t = g as f64 / (gap + 1) as f64;
                        *map.at_mut(r, a + g) = pa + t * (pb - pa);
                        filled += 1;
                    }
                }
            }
            last_loaded = Some(c);
        }
    }
    filled
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gap_fill_interpolates_inner_zeros_only() {
        let mut m = PressureMap {
            rows: 1,
            cols: 7,
            pitch_row_mm: 1.0,
            pitch_col_mm: 1.0,
            kpa: vec![0.0, 2.0, 0.0, f64::NAN, 8.0, 0.0, 0.0],
        };
        assert_eq!(fill_lateral_gaps(&mut m, 2), 2);
        assert_eq!(m.kpa[..5], [0.0, 2.0, 4.0, 6.0, 8.0]);
        assert_eq!(m.kpa[5..], [0.0, 0.0]);
    }
}
