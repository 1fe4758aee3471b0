//! Verification against a closed form: an analytic seated field (two Gaussian ischial peaks and
//! a thigh plateau, `synthetic::AnalyticField::cushion`) read by an ideal PX100-grid mat.
//! Zone loads must equal ∫ p dA over each zone rectangle (erf closed form) within the mat's
//! discretisation error, bounded a priori by the pressure oscillation in the cells the zone
//! boundary cuts; zone maxima within one cell's oscillation of the field's supremum on the
//! zone; and the alignment must put the ischial peaks in zones 10 and 11.

use seatlab_comfort::anthropometry::Occupant;
use seatlab_comfort::bodymap::{AlignOverride, BodyMap, Part};
use seatlab_comfort::mat::MatSpec;
use seatlab_comfort::metrics::{overlap, zone_metrics};
use seatlab_comfort::synthetic::AnalyticField;

/// max − min of p over a cell, sampled on an 11 × 11 grid (bounds |p − p̄| on the cell).
fn oscillation(f: &AnalyticField, x: [f64; 2], y: [f64; 2]) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=10 {
        for j in 0..=10 {
            let p = f.pressure(
                x[0] + (x[1] - x[0]) * i as f64 / 10.0,
                y[0] + (y[1] - y[0]) * j as f64 / 10.0,
            );
            lo = lo.min(p);
            hi = hi.max(p);
        }
    }
    hi - lo
}

#[test]
fn zone_loads_and_maxima_match_the_analytic_integrals() {
    let mat = MatSpec::ideal();
    let field = AnalyticField::cushion(&mat);
    let map = field.cell_average_map(&mat);
    let (len, wid) = mat.size_mm();

    // Whole mat: Σ p̄·A is the exact integral (kPa·mm² → N: 1e-3).
    let total_exact = field.integral([0.0, wid], [0.0, len]) * 1e-3;
    let t = map.totals();
    assert!(
        (t.load_n - total_exact).abs() < 1e-9 * total_exact,
        "{} vs {}",
        t.load_n,
        total_exact
    );

    let body = BodyMap::align(
        Part::Cushion,
        &map,
        &Occupant::m50().dimensions(),
        &AlignOverride::default(),
    )
    .unwrap();
    // Alignment: the peaks (independently known from the field) lie in 10 (left) and 11 (right).
    let p = &field.peaks;
    let inside = |id: u8, x: f64, y: f64| {
        let z = body.zone(id).unwrap();
        x > z.x_mm[0] && x < z.x_mm[1] && y > z.y_mm[0] && y < z.y_mm[1]
    };
    // forward = +y (thighs at larger y) → occupant's left is −x: the peak at smaller x is left.
    assert_eq!(body.placement.forward, 1.0);
    assert!(
        inside(10, p[0].x_mm, p[0].y_mm) && inside(11, p[1].x_mm, p[1].y_mm),
        "{body:#?}"
    );
    assert!((body.placement.midline_x_mm - wid / 2.0).abs() < 1e-9);

    let zones = zone_metrics(&map, &body);
    for (zm, z) in zones.iter().zip(&body.zones) {
        let zx = [z.x_mm[0].max(0.0), z.x_mm[1].min(wid)];
        let zy = [z.y_mm[0].max(0.0), z.y_mm[1].min(len)];
        let exact_n = if zx[1] > zx[0] && zy[1] > zy[0] {
            field.integral(zx, zy) * 1e-3
        } else {
            0.0
        };
        // a-priori bound: Σ over cut cells of w·A·osc
        let mut bound = 0.0;
        let mut sup = 0.0f64;
        let mut osc_at_sup = 0.0;
        for r in 0..map.rows {
            for c in 0..map.cols {
                let w = overlap(&map, r, c, z);
                let cx = [
                    c as f64 * map.pitch_col_mm,
                    (c + 1) as f64 * map.pitch_col_mm,
                ];
                let cy = [
                    r as f64 * map.pitch_row_mm,
                    (r + 1) as f64 * map.pitch_row_mm,
                ];
                if w > 0.0 && w < 1.0 {
                    bound += w * map.cell_area_mm2() * oscillation(&field, cx, cy) * 1e-3;
                }
                if w >= 0.5 {
                    let centre = field.pressure((cx[0] + cx[1]) / 2.0, (cy[0] + cy[1]) / 2.0);
                    if centre > sup {
                        sup = centre;
                        osc_at_sup = oscillation(&field, cx, cy);
                    }
                }
            }
        }
        let err = (zm.load_n - exact_n).abs();
        println!(
            "zone {:2}: load {:8.3} N exact {:8.3} N err {:.4} bound {:.4}; max {:.3} sup {:.3}",
            z.id, zm.load_n, exact_n, err, bound, zm.max_kpa, sup
        );
        assert!(
            err <= bound + 1e-9,
            "zone {}: |{} − {}| = {err} > {bound}",
            z.id,
            zm.load_n,
            exact_n
        );
        // and in practice within 1 % of the zone load (+0.05 N for the near-empty side zones)
        assert!(err <= 0.01 * exact_n + 0.05, "zone {}: err {err} N", z.id);
        assert!(
            (zm.max_kpa - sup).abs() <= osc_at_sup + 1e-9,
            "zone {} max {} vs {}",
            z.id,
            zm.max_kpa,
            sup
        );
        assert!((zm.load_pct - 100.0 * zm.load_n / t.load_n).abs() < 1e-9);
    }
    // The buttock zones hold the peaks: their maxima are near the analytic 18 kPa peak.
    for id in [10, 11] {
        let m = zones.iter().find(|m| m.zone == id).unwrap();
        assert!(m.max_kpa > 15.0 && m.max_kpa <= 18.0 + 1e-9, "{m:?}");
    }
}

#[test]
fn alignment_follows_a_reversed_and_shifted_map() {
    // The same field with rows reversed (thighs toward row 0) and shifted 2 cells laterally.
    let mat = MatSpec::ideal();
    let mut field = AnalyticField::cushion(&mat);
    let (len, _) = mat.size_mm();
    for pk in &mut field.peaks {
        pk.y_mm = len - pk.y_mm;
        pk.x_mm += 2.0 * mat.pitch_col_mm;
    }
    for pl in &mut field.plateaus {
        pl.y_mm = [len - pl.y_mm[1], len - pl.y_mm[0]];
        pl.x_mm = [
            pl.x_mm[0] + 2.0 * mat.pitch_col_mm,
            pl.x_mm[1] + 2.0 * mat.pitch_col_mm,
        ];
    }
    let map = field.cell_average_map(&mat);
    let body = BodyMap::align(
        Part::Cushion,
        &map,
        &Occupant::m50().dimensions(),
        &AlignOverride::default(),
    )
    .unwrap();
    assert_eq!(body.placement.forward, -1.0);
    // forward = −y → occupant's left is +x: the peak at larger x is in zone 10.
    let z10 = body.zone(10).unwrap();
    let left = field
        .peaks
        .iter()
        .max_by(|a, b| a.x_mm.total_cmp(&b.x_mm))
        .unwrap();
    assert!(
        left.x_mm > z10.x_mm[0]
            && left.x_mm < z10.x_mm[1]
            && left.y_mm > z10.y_mm[0]
            && left.y_mm < z10.y_mm[1]
    );
    // manual override shifts the grid by exactly the requested amount
    let ov = AlignOverride {
        shift_x_mm: 10.0,
        shift_forward_mm: 5.0,
        ..Default::default()
    };
    let b2 = BodyMap::align(Part::Cushion, &map, &Occupant::m50().dimensions(), &ov).unwrap();
    assert!((b2.placement.midline_x_mm - body.placement.midline_x_mm - 10.0).abs() < 1e-12);
    assert!((b2.placement.origin_y_mm - (body.placement.origin_y_mm - 5.0)).abs() < 1e-12);
}

/// Zone-load error of the fitted grid falls as the pitch is refined (12.7 → 6.35 → 3.175 mm),
/// with the grid fixed in mm: the metric converges to the analytic integral.
#[test]
fn zone_load_error_converges_with_pitch() {
    let base = MatSpec::ideal();
    let field = AnalyticField::cushion(&base);
    let body = {
        let map = field.cell_average_map(&base);
        BodyMap::align(
            Part::Cushion,
            &map,
            &Occupant::m50().dimensions(),
            &AlignOverride::default(),
        )
        .unwrap()
    };
    let (len, wid) = base.size_mm();
    let mut errs = Vec::new();
    for k in [1usize, 2, 4] {
        let mat = MatSpec {
            rows: base.rows * k,
            cols: base.cols * k,
            pitch_row_mm: base.pitch_row_mm / k as f64,
            pitch_col_mm: base.pitch_col_mm / k as f64,
            ..base.clone()
        };
        let map = field.cell_average_map(&mat);
        let zones = zone_metrics(&map, &body);
        let e: f64 = zones
            .iter()
            .zip(&body.zones)
            .map(|(zm, z)| {
                let zx = [z.x_mm[0].max(0.0), z.x_mm[1].min(wid)];
                let zy = [z.y_mm[0].max(0.0), z.y_mm[1].min(len)];
                (zm.load_n - field.integral(zx, zy) * 1e-3).abs()
            })
            .sum();
        errs.push(e);
    }
    println!("sum of zone-load errors by pitch: {errs:?}");
    assert!(
        errs[1] < 0.6 * errs[0] && errs[2] < 0.6 * errs[1],
        "{errs:?}"
    );
}
