//! Pictures of the seat's cross-sections (PNG and SVG, plotters): the three panels of
//! [`crate::sections::panels`], the mesh lines of the design in grey, its outline in blue, and the
//! outline of a second design in red dashes when comparing.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::SeatError;
use crate::sections::Panel;

type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

/// Data bounds of the panels, padded and widened so that 1 mm is as long on both axes in a plotting
/// area of `aspect` = width/height pixels.
fn bounds(panels: &[&Panel], aspect: f64) -> (f64, f64, f64, f64) {
    let pts = panels
        .iter()
        .flat_map(|p| &p.patches)
        .flat_map(|p| &p.outline);
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let (mut w, mut h) = (1.1 * (x1 - x0) + 10.0, 1.1 * (y1 - y0) + 10.0);
    if w / h > aspect {
        h = w / aspect;
    } else {
        w = h * aspect;
    }
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    (cx - 0.5 * w, cx + 0.5 * w, cy - 0.5 * h, cy + 0.5 * h)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    other: Option<&Panel>,
    labels: (&str, &str),
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let all: Vec<&Panel> = std::iter::once(panel).chain(other).collect();
    let (pw, ph) = area.dim_in_pixel();
    let aspect = (pw as f64 - 80.0) / (ph as f64 - 85.0);
    let (x0, x1, y0, y1) = bounds(&all, aspect);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .draw()?;
    for p in &panel.patches {
        for l in &p.lines {
            chart.draw_series(LineSeries::new(l.iter().copied(), RGBColor(190, 190, 190)))?;
        }
    }
    for (i, p) in panel.patches.iter().enumerate() {
        let closed: Vec<(f64, f64)> = p.outline.iter().chain(p.outline.first()).copied().collect();
        let s = chart.draw_series(LineSeries::new(closed, BLUE.stroke_width(2)))?;
        if i == 0 {
            s.label(labels.0)
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE));
        }
    }
    if let Some(o) = other {
        for (i, p) in o.patches.iter().enumerate() {
            let closed: Vec<(f64, f64)> =
                p.outline.iter().chain(p.outline.first()).copied().collect();
            let s = chart.draw_series(DashedLineSeries::new(closed, 6, 4, RED.stroke_width(2)))?;
            if i == 0 {
                s.label(labels.1)
                    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperMiddle)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    panels: &[Panel],
    other: Option<&[Panel]>,
    labels: (&str, &str),
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(480);
    let bottoms = bottom.split_evenly((1, 2));
    let areas = std::iter::once(&top).chain(bottoms.iter());
    for (k, area) in areas.enumerate() {
        draw_panel(area, &panels[k], other.map(|o| &o[k]), labels)?;
    }
    root.present()?;
    Ok(())
}

/// Writes `stem.png` and `stem.svg` (1200 × 900 px) of the section panels; with `other`, overlays
/// the second design's outlines. `labels` name the two designs in the legend.
pub fn write_sections(
    stem: &Path,
    panels: &[Panel],
    other: Option<&[Panel]>,
    labels: (&str, &str),
) -> Result<(), SeatError> {
    let err = |path: &Path, e: Box<dyn std::error::Error>| SeatError::Io {
        path: path.display().to_string(),
        source: std::io::Error::other(e.to_string()),
    };
    let png = stem.with_extension("png");
    draw(
        BitMapBackend::new(&png, (1200, 900)).into_drawing_area(),
        panels,
        other,
        labels,
    )
    .map_err(|e| err(&png, e))?;
    let svg = stem.with_extension("svg");
    draw(
        SVGBackend::new(&svg, (1200, 900)).into_drawing_area(),
        panels,
        other,
        labels,
    )
    .map_err(|e| err(&svg, e))?;
    Ok(())
}
