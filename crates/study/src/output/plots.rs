//! PNG plots with plotters: Pareto fronts (all designs grey, the front red), the
//! correlation heatmap with |r| below a threshold masked (the thesis' Fig. 41: red direct,
//! blue inverse, masked below 0.3), and predicted-versus-true scatter plots of response
//! surfaces with the 45° line.

use std::path::Path;

use plotters::prelude::*;

use crate::error::{Result, StudyError};

fn out_err(path: &Path) -> impl Fn(String) -> StudyError + '_ {
    move |m| StudyError::Output {
        file: path.to_path_buf(),
        message: m,
    }
}

fn range(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let lo = v
        .clone()
        .filter(|x| x.is_finite())
        .fold(f64::INFINITY, f64::min);
    let hi = v
        .filter(|x| x.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5f64.max(0.05 * lo.abs())
    };
    (lo - pad, hi + pad)
}

/// Scatter of two objectives: `all` designs in grey, `front` in red, labelled axes.
pub fn pareto_plot(
    path: &Path,
    title: &str,
    labels: (&str, &str),
    all: &[(f64, f64)],
    front: &[(f64, f64)],
) -> Result<()> {
    let e = out_err(path);
    let root = BitMapBackend::new(path, (800, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let xs = all.iter().chain(front).map(|p| p.0);
    let ys = all.iter().chain(front).map(|p| p.1);
    let (x0, x1) = range(xs);
    let (y0, y1) = range(ys);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|x| e(x.to_string()))?;
    chart
        .configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    chart
        .draw_series(
            all.iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|&p| Circle::new(p, 2, RGBColor(170, 170, 170).filled())),
        )
        .map_err(|x| e(x.to_string()))?
        .label("evaluated designs")
        .legend(|(x, y)| Circle::new((x, y), 3, RGBColor(170, 170, 170).filled()));
    chart
        .draw_series(front.iter().map(|&p| Circle::new(p, 4, RED.filled())))
        .map_err(|x| e(x.to_string()))?
        .label("non-dominated")
        .legend(|(x, y)| Circle::new((x, y), 4, RED.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))
}

/// Correlation heatmap: cells with |r| < `threshold` are left white; red for r > 0,
/// blue for r < 0, the value printed in each shown cell.
pub fn heatmap(
    path: &Path,
    title: &str,
    names: &[String],
    r: &[Vec<f64>],
    threshold: f64,
) -> Result<()> {
    let e = out_err(path);
    let m = names.len();
    let cell = 60u32.min(900 / m.max(1) as u32).max(18);
    let label_w = 10 * names.iter().map(|n| n.chars().count()).max().unwrap_or(4) as u32 + 20;
    let size = (
        label_w + cell * m as u32 + 20,
        label_w + cell * m as u32 + 50,
    );
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let font = ("sans-serif", (cell as f64 * 0.3).clamp(9.0, 16.0)).into_font();
    root.draw(&Text::new(
        format!("{title} (|r| < {threshold} masked)"),
        (10, 10),
        ("sans-serif", 20).into_font(),
    ))
    .map_err(|x| e(x.to_string()))?;
    let (ox, oy) = (label_w as i32, label_w as i32 + 30);
    for (i, name) in names.iter().enumerate() {
        let c = cell as i32;
        root.draw(&Text::new(
            name.clone(),
            (5, oy + i as i32 * c + c / 2 - 6),
            font.clone(),
        ))
        .map_err(|x| e(x.to_string()))?;
        let rotated = font.clone().transform(FontTransform::Rotate270);
        root.draw(&Text::new(
            name.clone(),
            (ox + i as i32 * c + c / 2 - 6, oy - 5),
            rotated,
        ))
        .map_err(|x| e(x.to_string()))?;
        for (j, &v) in r[i].iter().enumerate() {
            let (x, y) = (ox + j as i32 * c, oy + i as i32 * c);
            let color = if v.abs() < threshold || !v.is_finite() {
                WHITE
            } else if v > 0.0 {
                RGBColor(255, (255.0 * (1.0 - v)) as u8, (255.0 * (1.0 - v)) as u8)
            } else {
                RGBColor((255.0 * (1.0 + v)) as u8, (255.0 * (1.0 + v)) as u8, 255)
            };
            root.draw(&Rectangle::new([(x, y), (x + c, y + c)], color.filled()))
                .map_err(|x| e(x.to_string()))?;
            root.draw(&Rectangle::new(
                [(x, y), (x + c, y + c)],
                RGBColor(200, 200, 200),
            ))
            .map_err(|x| e(x.to_string()))?;
            if v.abs() >= threshold && cell >= 30 {
                root.draw(&Text::new(
                    format!("{v:.2}"),
                    (x + 4, y + c / 2 - 6),
                    font.clone(),
                ))
                .map_err(|x| e(x.to_string()))?;
            }
        }
    }
    root.present().map_err(|x| e(x.to_string()))
}

/// Predicted against true values of one output with the line `ŷ = y`.
pub fn predicted_vs_true(path: &Path, title: &str, truth: &[f64], pred: &[f64]) -> Result<()> {
    let e = out_err(path);
    let root = BitMapBackend::new(path, (640, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let (lo, hi) = range(truth.iter().chain(pred).copied());
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(lo..hi, lo..hi)
        .map_err(|x| e(x.to_string()))?;
    chart
        .configure_mesh()
        .x_desc("true")
        .y_desc("predicted")
        .draw()
        .map_err(|x| e(x.to_string()))?;
    chart
        .draw_series(LineSeries::new([(lo, lo), (hi, hi)], BLACK))
        .map_err(|x| e(x.to_string()))?;
    chart
        .draw_series(
            truth
                .iter()
                .zip(pred)
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(&t, &p)| Circle::new((t, p), 3, BLUE.filled())),
        )
        .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))
}
