//! One map through the whole chain: optional corrections, whole-map totals, body map
//! (scaled to the occupant, aligned), zone metrics, symmetry and the Mergl assessment.

use crate::anthropometry::Occupant;
use crate::bodymap::{AlignOverride, BodyMap, Part};
use crate::criteria::{Assessment, assess};
use crate::map::{MapTotals, PressureMap};
use crate::metrics::{Symmetry, ZoneMetrics, symmetry, zone_metrics};
use crate::process::{fill_lateral_gaps, symmetrise};
use serde::Serialize;

/// How to analyse a map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalysisOptions {
    /// Cushion or backrest.
    pub part: Part,
    /// The occupant the body map is scaled to.
    pub occupant: Occupant,
    /// Manual adjustments of the automatic alignment.
    pub align: AlignOverride,
    /// Symmetrise about the body midline before the zone analysis.
    pub symmetrise: bool,
    /// Fill lateral gaps of at most this many cells (backrest edge correction); 0 = off.
    pub lateral_gap_fill: usize,
}

impl AnalysisOptions {
    /// Defaults for a part: m50 occupant, automatic alignment, no corrections.
    pub fn new(part: Part) -> Self {
        AnalysisOptions {
            part,
            occupant: Occupant::m50(),
            align: AlignOverride::default(),
            symmetrise: false,
            lateral_gap_fill: 0,
        }
    }
}

/// Everything computed from one map.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Analysis {
    /// Cushion or backrest.
    pub part: Part,
    /// Whole-map totals of the analysed (corrected) map.
    pub totals: MapTotals,
    /// Cells filled by the lateral-edge correction.
    pub gap_cells_filled: usize,
    /// Fraction of the load the symmetrisation mirrored off the mat (0 when not applied).
    pub symmetrise_lost_fraction: f64,
    /// The placed body map (`None` for an unloaded map).
    pub body_map: Option<BodyMap>,
    /// Zone metrics (empty without a body map).
    pub zones: Vec<ZoneMetrics>,
    /// Left/right balance about the body midline (mat centre without a body map).
    pub symmetry: Symmetry,
    /// Mergl's criteria on the zones.
    pub assessment: Assessment,
    /// The analysed map (after corrections).
    #[serde(skip)]
    pub map: PressureMap,
}

/// Analyses one map: corrections, alignment, zone metrics, symmetry, criteria.
pub fn analyse(map: &PressureMap, opts: &AnalysisOptions) -> Analysis {
    let mut m = map.clone();
    let gap_cells_filled = if opts.lateral_gap_fill > 0 {
        fill_lateral_gaps(&mut m, opts.lateral_gap_fill)
    } else {
        0
    };
    let dims = opts.occupant.dimensions();
    let mut body = BodyMap::align(opts.part, &m, &dims, &opts.align);
    let mut lost = 0.0;
    if opts.symmetrise
        && let Some(b) = &body
    {
        let s = symmetrise(&m, b.placement.midline_x_mm);
        lost = s.lost_fraction;
        m = s.map;
        // the midline moved to the half-pitch grid: place the map there, keep the rest
        let mut p = b.placement;
        p.midline_x_mm = s.midline_x_mm;
        body = Some(BodyMap::place(opts.part, p, opts.align.swap_left_right));
    }
    let zones = body
        .as_ref()
        .map(|b| zone_metrics(&m, b))
        .unwrap_or_default();
    let mid = body
        .as_ref()
        .map_or(m.cols as f64 * m.pitch_col_mm / 2.0, |b| {
            b.placement.midline_x_mm
        });
    Analysis {
        part: opts.part,
        totals: m.totals(),
        gap_cells_filled,
        symmetrise_lost_fraction: lost,
        symmetry: symmetry(&m, mid),
        assessment: assess(&zones),
        body_map: body,
        zones,
        map: m,
    }
}
