//! Text tables and figures of the foam commands (the CLI prints and writes what these return).

use std::fmt::Write as _;

use crate::FoamError;
use crate::characterise::Characterisation;
use crate::library::LibraryFoam;
use crate::params::FoamParams;
use crate::plot::{Panel, Series, Style};
use crate::virtual_run::TestCurve;

fn opt(v: Option<f64>, prec: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.prec$}"))
}

/// The per-cycle and per-order tables and the recommendation.
pub fn characterisation_text(c: &Characterisation) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{}: {} cycle(s); evaluated cycle {} (ISO 3386-1: the 4th)",
        c.file,
        c.cycles.len(),
        c.cycle_evaluated
    );
    let _ = writeln!(
        o,
        "\ncycle  peak strain  peak stress  energy in  returned  hysteresis  CV40"
    );
    let _ = writeln!(
        o,
        "                 [%]        [kPa]   [kJ/m3]   [kJ/m3]         [%]  [kPa]"
    );
    for s in &c.cycles {
        let _ = writeln!(
            o,
            "{:>5}  {:>11.1}  {:>11.3}  {:>9.4}  {:>8}  {:>10}  {:>5}",
            s.cycle,
            100.0 * s.peak_strain,
            s.peak_stress_kpa,
            s.energy_in_kj_m3,
            opt(s.energy_returned_kj_m3, 4),
            opt(s.hysteresis_loss_percent, 1),
            opt(s.cv40_kpa, 3)
        );
    }
    let _ = writeln!(
        o,
        "\nHYPERFOAM fits to the average of loading and unloading (mu in kPa):"
    );
    let _ = writeln!(
        o,
        "  N   RMS err [%]  max err [%]  Drucker (uni/equibi/planar/vol)  parameters"
    );
    for r in &c.fits {
        let verdict: Vec<String> = r
            .stability
            .modes
            .iter()
            .map(
                |m| match (m.unstable_in_compression_at, m.unstable_in_tension_at) {
                    (None, None) => "ok".to_string(),
                    (Some(e), _) => format!("x@{:.0}%", 100.0 * e),
                    (None, Some(e)) => format!("x@+{:.0}%", 100.0 * e),
                },
            )
            .collect();
        let _ = writeln!(
            o,
            "  {}   {:>11.3}  {:>11.3}  {:<31}  {}",
            r.fit.order,
            r.fit.rms_error_percent,
            r.fit.max_error_percent,
            verdict.join(" "),
            params_text(&r.fit.params)
        );
    }
    let r = &c.fits.first().map(|f| f.stability.range);
    if let Some(r) = r {
        let _ = writeln!(
            o,
            "  (stability checked from {:.0} % compression to {:.0} % tension)",
            100.0 * r.compression,
            100.0 * r.tension
        );
    }
    let _ = writeln!(o, "\nrecommended: {}", c.recommendation);
    o
}

/// `mu1=… alpha1=… … nu=…`.
pub fn params_text(p: &FoamParams) -> String {
    let mut s: Vec<String> = (0..p.order())
        .map(|i| format!("mu{0}={1:.5} alpha{0}={2:.4}", i + 1, p.mu[i], p.alpha[i]))
        .collect();
    match p.common_nu() {
        Some(nu) => s.push(format!("nu={nu:.4}")),
        None => s.push(format!("nu={:?}", p.nu)),
    }
    s.join(" ")
}

/// The library table.
pub fn library_text(lib: &[LibraryFoam]) -> String {
    let mut o = String::from(
        "id    application       CV40 [kPa]  density [kg/m3]  HYPERFOAM (mu in kPa)\n",
    );
    for f in lib {
        let _ = writeln!(
            o,
            "{:<5} {:<17} {:>10.2}  {:>15.1}  {}",
            f.id,
            f.application.label(),
            f.cv40_kpa,
            f.density_kg_m3,
            params_text(&f.card.params)
        );
    }
    o.push_str("\nAll entries are DERIVED (graded CV40 + one reference curve shape), not measured foams; see `seatlab foam show ID..`.\n");
    o
}

/// Uniaxial compression curve of a card, 0–`max` strain in 1 % steps, as (strain %, kPa).
pub fn card_curve(p: &FoamParams, max: f64) -> Result<Vec<(f64, f64)>, FoamError> {
    let e: Vec<f64> = (0..=(max * 100.0).round() as usize)
        .map(|i| i as f64 * 0.01)
        .collect();
    let s = p.compression_stress(&e)?;
    Ok(e.iter().zip(s).map(|(e, s)| (100.0 * e, s)).collect())
}

fn pct(points: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    points.map(|(e, s)| (100.0 * e, s)).collect()
}

/// Figure of `seatlab foam fit`: hysteresis loops of all cycles, and the fits per order over
/// the evaluated cycle's branches and average curve.
pub fn fit_figure(c: &Characterisation) -> Result<Vec<Panel>, FoamError> {
    let mut loops = Vec::new();
    for cy in &c.all_cycles {
        let evaluated = cy.number == c.cycle_evaluated;
        let mut pts = pct(cy
            .loading
            .strain
            .iter()
            .copied()
            .zip(cy.loading.stress.iter().copied()));
        if let Some(u) = &cy.unloading {
            pts.extend(pct(u.strain.iter().copied().zip(u.stress.iter().copied())));
        }
        let s = c.cycles.iter().find(|s| s.cycle == cy.number);
        let label = format!(
            "cycle {}{}",
            cy.number,
            s.and_then(|s| s.hysteresis_loss_percent)
                .map_or(String::new(), |h| format!(": loss {h:.1} %"))
        );
        loops.push(Series {
            label,
            points: pts,
            style: if evaluated { Style::Line } else { Style::Thin },
            color: if evaluated { 2 } else { 6 },
        });
    }
    let mut fits = vec![Series {
        label: format!("cycle {} average (fitted)", c.cycle_evaluated),
        points: pct(c
            .curve
            .strain
            .iter()
            .copied()
            .zip(c.curve.stress.iter().copied())),
        style: Style::Markers,
        color: 0,
    }];
    let max = c.curve.strain.last().copied().unwrap_or(0.7);
    for r in &c.fits {
        fits.push(Series {
            label: format!(
                "N = {}: RMS {:.2} %{}",
                r.fit.order,
                r.fit.rms_error_percent,
                if r.stability.stable {
                    ""
                } else {
                    " (UNSTABLE)"
                }
            ),
            points: card_curve(&r.fit.params, max)?,
            style: Style::Line,
            color: r.fit.order,
        });
    }
    Ok(vec![
        Panel {
            title: "Compression test: hysteresis loops".into(),
            x_label: "nominal compression strain [%]".into(),
            y_label: "nominal stress [kPa]".into(),
            series: loops,
        },
        Panel {
            title: "HYPERFOAM fits per order".into(),
            x_label: "nominal compression strain [%]".into(),
            y_label: "nominal stress [kPa]".into(),
            series: fits,
        },
    ])
}

/// Figure of `seatlab foam test`: FE (compress and return) vs the card's homogeneous curve and,
/// if given, measured data.
pub fn test_figure(
    name: &str,
    fe: &TestCurve,
    card: &FoamParams,
    plates: &str,
    data: Option<&[(f64, f64)]>,
) -> Result<Vec<Panel>, FoamError> {
    let mut series = Vec::new();
    if let Some(d) = data {
        series.push(Series {
            label: "test data".into(),
            points: pct(d.iter().copied()),
            style: Style::Thin,
            color: 6,
        });
    }
    series.push(Series {
        label: format!("{name}: fitted curve (homogeneous)"),
        points: card_curve(card, 0.7)?,
        style: Style::Line,
        color: 1,
    });
    series.push(Series {
        label: "FE block, compress".into(),
        points: pct(fe.branch(0).into_iter()),
        style: Style::Markers,
        color: 2,
    });
    series.push(Series {
        label: "FE block, return".into(),
        points: pct(fe.branch(1).into_iter()),
        style: Style::Markers,
        color: 3,
    });
    Ok(vec![Panel {
        title: format!("Virtual ISO 3386-1 test, {plates}"),
        x_label: "nominal compression strain [%]".into(),
        y_label: "nominal stress [kPa]".into(),
        series,
    }])
}
