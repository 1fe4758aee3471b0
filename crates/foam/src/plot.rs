//! Figures: panels of x–y series drawn with plotters, written as PNG and SVG from the same
//! drawing code.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::FoamError;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    Line,
    /// A thin line for measured data.
    Thin,
    /// Markers only (e.g. FE increments).
    Markers,
}

/// One curve of a panel.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
    /// Index into the palette.
    pub color: usize,
}

/// One chart.
#[derive(Clone, Debug)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
}

const PALETTE: [RGBColor; 7] = [
    RGBColor(0x33, 0x33, 0x33),
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0xaa, 0xaa, 0xaa),
];

/// Writes the panels side by side to `stem.png` and `stem.svg` (each panel 640 × 480 px).
pub fn render(panels: &[Panel], stem: &Path) -> Result<(), FoamError> {
    let size = (640 * panels.len() as u32, 480);
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        draw(&root, panels)?;
        root.present()
            .map_err(|e| FoamError::Plot(format!("{}: {e}", png.display())))?;
    }
    let root = SVGBackend::new(&svg, size).into_drawing_area();
    draw(&root, panels)?;
    root.present()
        .map_err(|e| FoamError::Plot(format!("{}: {e}", svg.display())))?;
    Ok(())
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    panels: &[Panel],
) -> Result<(), FoamError> {
    let perr = |e: &dyn std::fmt::Display| FoamError::Plot(e.to_string());
    root.fill(&WHITE).map_err(|e| perr(&e))?;
    let areas = root.split_evenly((1, panels.len()));
    for (area, p) in areas.iter().zip(panels) {
        let pts = p.series.iter().flat_map(|s| s.points.iter());
        let (mut x1, mut y1) = pts.fold((0.0f64, 0.0f64), |(x, y), &(a, b)| (x.max(a), y.max(b)));
        let (x0, y0) = p
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .fold((0.0f64, 0.0f64), |(x, y), &(a, b)| (x.min(a), y.min(b)));
        x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
        y1 = if y1 > y0 { y1 * 1.05 } else { y0 + 1.0 };
        let mut chart = ChartBuilder::on(area)
            .caption(&p.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| perr(&e))?;
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| perr(&e))?;
        for s in &p.series {
            let c = PALETTE[s.color % PALETTE.len()];
            let drawn =
                match s.style {
                    Style::Line => chart
                        .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(2))),
                    Style::Thin => chart
                        .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(1))),
                    Style::Markers => {
                        chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 3, c.filled())))
                    }
                }
                .map_err(|e| perr(&e))?;
            drawn.label(&s.label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
            });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(|e| perr(&e))?;
    }
    Ok(())
}
