//! Figures from analytic maps: the whole comfort chain without an FE run.
//!
//! Builds the analytic cushion and backrest fields (`synthetic::AnalyticField`), reads the
//! "simulation" through a virtual PX100 laid on curved surfaces (R = 400 mm cushion, 1500 mm backrest), makes
//! six "subjects" by scaling the fields with the thesis' Table 2 masses (and a lateral lean of
//! ±1 cell), then writes the pressure maps with the zone grid and the spider charts of the
//! subject envelope against the simulation, with the correlation and Mergl tables as JSON.
//!
//! Run:  cargo run --release -p seatlab-comfort --example analytic_figures -- DIR
//! (DIR defaults to `target/comfort-figures`.)

use seatlab_comfort::bodymap::Part;
use seatlab_comfort::correlate::correlate;
use seatlab_comfort::mat::MatSpec;
use seatlab_comfort::plot::{MapPanel, from_correlation, pressure_map, spider};
use seatlab_comfort::surface::SurfacePressure;
use seatlab_comfort::synthetic::AnalyticField;
use seatlab_comfort::virtual_mat::{Anchor, MatPlacement, virtual_map};
use seatlab_comfort::{AnalysisOptions, PressureMap, analyse};
use std::path::PathBuf;

/// The field sampled on a cylinder of radius `r` (arc length along y), 6 × 6 samples per cell.
fn curved_surface(field: &AnalyticField, r: f64) -> SurfacePressure {
    let h = 12.7 / 6.0;
    let n = (540.0 / h) as usize;
    let mut s = SurfacePressure::default();
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (-40.0 + (i as f64 + 0.5) * h, -40.0 + (j as f64 + 0.5) * h);
            let a = (y - 228.6) / r;
            s.points.push([x, 228.6 + r * a.sin(), r * (1.0 - a.cos())]);
            s.normals.push([0.0, -a.sin(), a.cos()]);
            s.pressures_mpa.push(field.pressure(x, y) / 1000.0);
            s.areas_mm2.push(h * h);
        }
    }
    s
}

/// A subject: the field scaled by mass/76.5 kg and shifted `lean` cells laterally.
fn subject(field: &AnalyticField, mass_kg: f64, lean: f64, mat: &MatSpec) -> PressureMap {
    let mut f = field.scaled(mass_kg / 76.5);
    let dx = lean * mat.pitch_col_mm;
    f.peaks.iter_mut().for_each(|p| p.x_mm += dx);
    f.plateaus
        .iter_mut()
        .for_each(|p| p.x_mm = [p.x_mm[0] + dx, p.x_mm[1] + dx]);
    f.cell_average_map(mat)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/comfort-figures".into()),
    );
    std::fs::create_dir_all(&dir)?;
    let mat = MatSpec::px100();
    // Thesis Table 2: subjects' masses (kg); leaning alternates left/right.
    let masses = [71.0, 74.0, 84.0, 74.0, 74.0, 88.0];
    let mut summary = serde_json::Map::new();
    for (part, field, name) in [
        (Part::Cushion, AnalyticField::cushion(&mat), "cushion"),
        (Part::Backrest, AnalyticField::backrest(&mat), "backrest"),
    ] {
        let opts = AnalysisOptions {
            symmetrise: true,
            ..AnalysisOptions::new(part)
        };
        // the "simulation": a virtual PX100 laid on a curved surface carrying the field
        let radius = if part == Part::Cushion { 400.0 } else { 1500.0 };
        let pl = MatPlacement {
            origin: [228.6, 228.6, 0.0],
            row_dir: [0.0, 1.0, 0.0],
            anchor: Anchor::Centre,
            gap_tolerance_mm: 10.0,
        };
        let sim_map = virtual_map(&curved_surface(&field, radius), &mat, &pl)?;
        let sim = analyse(&sim_map, &opts);
        let subjects: Vec<_> = masses
            .iter()
            .enumerate()
            .map(|(i, &m)| {
                analyse(
                    &subject(&field, m, if i % 2 == 0 { 1.0 } else { -1.0 }, &mat),
                    &opts,
                )
            })
            .collect();
        let corr = correlate(
            &subjects.iter().map(|a| a.zones.clone()).collect::<Vec<_>>(),
            &sim.zones,
        )
        .ok_or("no subjects")?;
        for ext in ["png", "svg"] {
            let panels = [
                MapPanel {
                    title: &format!("{name}: simulation (virtual PX100)"),
                    map: &sim.map,
                    body: sim.body_map.as_ref(),
                },
                MapPanel {
                    title: &format!("{name}: subject 3 (84 kg)"),
                    map: &subjects[2].map,
                    body: subjects[2].body_map.as_ref(),
                },
            ];
            pressure_map(&dir.join(format!("{name}_maps.{ext}")), &panels, None)?;
            spider(
                &dir.join(format!("{name}_spider.{ext}")),
                &from_correlation(&corr, name),
            )?;
        }
        println!(
            "{name}: {} of {} parameters correlated ({:.0} %), discomfort score {:.3}",
            corr.correlated,
            corr.parameters.len(),
            corr.percent,
            sim.assessment.discomfort_score
        );
        summary.insert(
            name.into(),
            serde_json::json!({ "simulation": sim, "correlation": corr }),
        );
    }
    std::fs::write(
        dir.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    println!("wrote {}", dir.display());
    Ok(())
}
