//! Pressure-map pictures: one panel per map (cushion, backrest), cells coloured by pressure on a
//! common scale, the body-map zones outlined and numbered, one colour bar in kPa. Row 0 is drawn
//! at the bottom, columns left to right (the map frame of [`crate::map`], seen from the occupant).

use super::{PlotError, backend_err, colour, ensure_font, is_svg, nice_ceil};
use crate::bodymap::BodyMap;
use crate::map::PressureMap;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One map to draw, with its title and (optionally) its placed body map.
#[derive(Clone, Copy, Debug)]
pub struct MapPanel<'a> {
    /// Panel title.
    pub title: &'a str,
    /// The map (kPa).
    pub map: &'a PressureMap,
    /// Zones to outline.
    pub body: Option<&'a BodyMap>,
}

const PANEL_W: u32 = 560;
const BAR_W: u32 = 120;
const H: u32 = 640;

/// Writes the panels side by side to `path` (.png or .svg). The colour scale runs from 0 to
/// `vmax_kpa` (default: the largest cell rounded up to a nice number).
pub fn pressure_map(
    path: &Path,
    panels: &[MapPanel],
    vmax_kpa: Option<f64>,
) -> Result<(), PlotError> {
    if panels.is_empty() {
        return Err(PlotError::Empty("no map panel"));
    }
    ensure_font();
    let peak = panels
        .iter()
        .flat_map(|p| p.map.kpa.iter())
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let vmax = vmax_kpa.unwrap_or_else(|| nice_ceil(peak));
    let size = (PANEL_W * panels.len() as u32 + BAR_W, H);
    if is_svg(path)? {
        draw(
            SVGBackend::new(path, size).into_drawing_area(),
            panels,
            vmax,
        )
        .map_err(|e| backend_err(path, e))
    } else {
        draw(
            BitMapBackend::new(path, size).into_drawing_area(),
            panels,
            vmax,
        )
        .map_err(|e| backend_err(path, e))
    }
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    panels: &[MapPanel],
    vmax: f64,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (maps, bar) = root.split_horizontally(PANEL_W * panels.len() as u32);
    let areas = maps.split_evenly((1, panels.len()));
    for (area, p) in areas.iter().zip(panels) {
        let m = p.map;
        let (w, l) = (
            m.cols as f64 * m.pitch_col_mm,
            m.rows as f64 * m.pitch_row_mm,
        );
        let mut chart = ChartBuilder::on(area)
            .caption(p.title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(52)
            .build_cartesian_2d(0.0..w, 0.0..l)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("x (mm)")
            .y_desc("y (mm)")
            .label_style(("sans-serif", 14))
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(e)?;
        let cells = (0..m.rows)
            .flat_map(|r| (0..m.cols).map(move |c| (r, c)))
            .map(|(r, c)| {
                let v = m.at(r, c);
                let fill = if v.is_nan() {
                    RGBColor(200, 200, 200)
                } else if v <= 0.0 {
                    WHITE
                } else {
                    colour(v / vmax)
                };
                let (x0, y0) = (c as f64 * m.pitch_col_mm, r as f64 * m.pitch_row_mm);
                Rectangle::new(
                    [(x0, y0), (x0 + m.pitch_col_mm, y0 + m.pitch_row_mm)],
                    fill.filled(),
                )
            });
        chart.draw_series(cells).map_err(e)?;
        if let Some(b) = p.body {
            for z in &b.zones {
                let x = [z.x_mm[0].clamp(0.0, w), z.x_mm[1].clamp(0.0, w)];
                let y = [z.y_mm[0].clamp(0.0, l), z.y_mm[1].clamp(0.0, l)];
                if x[1] - x[0] < 1e-6 || y[1] - y[0] < 1e-6 {
                    continue;
                }
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x[0], y[0]), (x[1], y[1])],
                        BLACK.stroke_width(2),
                    )))
                    .map_err(e)?;
                // the number in the zone's top-left corner, clear of the pressure peaks
                let label = Text::new(
                    format!("{}", z.id),
                    (x[0] + 3.0, y[1] - 3.0),
                    ("sans-serif", 16).into_font().color(&BLACK),
                );
                chart.draw_series(std::iter::once(label)).map_err(e)?;
            }
        }
    }
    colour_bar(&bar, vmax).map_err(e)?;
    root.present().map_err(e)
}

fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    vmax: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (top, bottom, x0, x1) = (60i32, H as i32 - 60, 14i32, 40i32);
    let n = 120;
    for i in 0..n {
        let t = i as f64 / (n - 1) as f64;
        let y = bottom - ((bottom - top) as f64 * (i + 1) as f64 / n as f64) as i32;
        let y1 = bottom - ((bottom - top) as f64 * i as f64 / n as f64) as i32;
        area.draw(&Rectangle::new([(x0, y), (x1, y1)], colour(t).filled()))?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x1, bottom)],
        BLACK.stroke_width(1),
    ))?;
    let style = ("sans-serif", 15).into_font().color(&BLACK);
    for k in 0..=5 {
        let v = vmax * k as f64 / 5.0;
        let y = bottom - ((bottom - top) as f64 * k as f64 / 5.0) as i32;
        area.draw(&PathElement::new(vec![(x1, y), (x1 + 5, y)], BLACK))?;
        area.draw(&Text::new(
            format!("{v:.3}")
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string(),
            (x1 + 8, y - 7),
            style.clone(),
        ))?;
    }
    area.draw(&Text::new(
        "kPa",
        (x0, top - 30),
        ("sans-serif", 17).into_font().color(&BLACK),
    ))?;
    Ok(())
}
