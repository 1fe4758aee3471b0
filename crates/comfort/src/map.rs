//! A pressure map: one frame of one mat, as a grid of cell pressures in kPa, and the
//! whole-map totals every mat software reports (XSENSOR X3, Tekscan; domain-facts §3.2).
//!
//! Grid convention: `rows × cols` cells stored row-major; row `r`, column `c` has its centre
//! at `y = (r + ½)·pitch_row`, `x = (c + ½)·pitch_col` (mm) from the mat's corner. A cell whose
//! value is `NaN` was blanked in the export (masked sensel): it carries no load and is not
//! counted in means or areas. "Loaded" cells are those with p > 0.

use serde::Serialize;

/// One frame of one sensor: cell pressures in kPa on a regular grid.
#[derive(Clone, Debug, PartialEq)]
pub struct PressureMap {
    /// Number of rows (cells along the mat's length).
    pub rows: usize,
    /// Number of columns (cells across the mat).
    pub cols: usize,
    /// Cell pitch along the rows' direction (between row centres), mm.
    pub pitch_row_mm: f64,
    /// Cell pitch along the columns' direction (between column centres), mm.
    pub pitch_col_mm: f64,
    /// Cell pressures in kPa, row-major; `NaN` marks a blanked sensel.
    pub kpa: Vec<f64>,
}

/// Whole-map totals, in kPa, cm², N and cell units (XSENSOR's header quantities).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MapTotals {
    /// Mean pressure of loaded cells (p > 0), kPa ("Average Pressure").
    pub mean_loaded_kpa: f64,
    /// Highest cell pressure, kPa ("Peak Pressure").
    pub peak_kpa: f64,
    /// Lowest loaded cell pressure, kPa ("Minimum Pressure").
    pub min_loaded_kpa: f64,
    /// Number of loaded cells.
    pub loaded_cells: usize,
    /// Contact area = loaded cells × cell area, cm² ("Contact Area").
    pub contact_area_cm2: f64,
    /// Load F = Σ pᵢ·Aᵢ over all cells, N ("Est. Load"); kPa·mm² = 1e-3 N.
    pub load_n: f64,
    /// Centre of pressure, row coordinate in 1-based cell units (XSENSOR's "COP Row"):
    /// Σ pᵢ·(rᵢ + 1) / Σ pᵢ; `NaN` for an unloaded map.
    pub cop_row: f64,
    /// Centre of pressure, column coordinate in 1-based cell units ("COP Column").
    pub cop_col: f64,
}

impl PressureMap {
    /// A map of zeros.
    pub fn zeros(rows: usize, cols: usize, pitch_row_mm: f64, pitch_col_mm: f64) -> Self {
        PressureMap {
            rows,
            cols,
            pitch_row_mm,
            pitch_col_mm,
            kpa: vec![0.0; rows * cols],
        }
    }

    /// The pressure of cell (r, c) in kPa (`NaN` if blanked).
    pub fn at(&self, r: usize, c: usize) -> f64 {
        self.kpa[r * self.cols + c]
    }

    /// Mutable access to cell (r, c).
    pub fn at_mut(&mut self, r: usize, c: usize) -> &mut f64 {
        &mut self.kpa[r * self.cols + c]
    }

    /// Area of one cell, mm².
    pub fn cell_area_mm2(&self) -> f64 {
        self.pitch_row_mm * self.pitch_col_mm
    }

    /// The pressure of a cell with blanked cells read as 0 (for loads and plots).
    pub fn load_value(&self, r: usize, c: usize) -> f64 {
        let p = self.at(r, c);
        if p.is_nan() { 0.0 } else { p }
    }

    /// Whole-map totals (see [`MapTotals`] for each definition).
    pub fn totals(&self) -> MapTotals {
        let a_mm2 = self.cell_area_mm2();
        let (mut n, mut sum, mut peak, mut min) = (0usize, 0.0, 0.0f64, f64::INFINITY);
        let (mut sr, mut sc) = (0.0, 0.0);
        for r in 0..self.rows {
            for c in 0..self.cols {
                let p = self.load_value(r, c);
                if p > 0.0 {
                    n += 1;
                    sum += p;
                    peak = peak.max(p);
                    min = min.min(p);
                    sr += p * (r + 1) as f64;
                    sc += p * (c + 1) as f64;
                }
            }
        }
        MapTotals {
            mean_loaded_kpa: if n > 0 { sum / n as f64 } else { 0.0 },
            peak_kpa: peak,
            min_loaded_kpa: if n > 0 { min } else { 0.0 },
            loaded_cells: n,
            contact_area_cm2: n as f64 * a_mm2 / 100.0,
            load_n: sum * a_mm2 * 1e-3,
            cop_row: if sum > 0.0 { sr / sum } else { f64::NAN },
            cop_col: if sum > 0.0 { sc / sum } else { f64::NAN },
        }
    }

    /// Element-wise mean of maps of the same grid (a time window of frames). A cell blanked in
    /// every frame stays blanked; otherwise blanked frames count as 0.
    pub fn mean_of(maps: &[&PressureMap]) -> Option<PressureMap> {
        let first = maps.first()?;
        if maps
            .iter()
            .any(|m| m.rows != first.rows || m.cols != first.cols)
        {
            return None;
        }
        let mut out = PressureMap::zeros(
            first.rows,
            first.cols,
            first.pitch_row_mm,
            first.pitch_col_mm,
        );
        for (i, v) in out.kpa.iter_mut().enumerate() {
            if maps.iter().all(|m| m.kpa[i].is_nan()) {
                *v = f64::NAN;
            } else {
                let s: f64 = maps
                    .iter()
                    .map(|m| if m.kpa[i].is_nan() { 0.0 } else { m.kpa[i] })
                    .sum();
                *v = s / maps.len() as f64;
            }
        }
        Some(out)
    }

    /// Mirror image about the mat's longitudinal centre line (column c ↔ cols − 1 − c).
    pub fn mirrored(&self) -> PressureMap {
        let mut out = self.clone();
        for r in 0..self.rows {
            for c in 0..self.cols {
                *out.at_mut(r, c) = self.at(r, self.cols - 1 - c);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn totals_of_a_hand_computed_map() {
        // 2×3 map, pitch 10 mm × 20 mm (cell 200 mm² = 2 cm²), one blanked cell.
        let m = PressureMap {
            rows: 2,
            cols: 3,
            pitch_row_mm: 10.0,
            pitch_col_mm: 20.0,
            kpa: vec![0.0, 2.0, 4.0, f64::NAN, 6.0, 0.0],
        };
        let t = m.totals();
        assert_eq!(t.loaded_cells, 3);
        assert_eq!(t.mean_loaded_kpa, 4.0);
        assert_eq!(t.peak_kpa, 6.0);
        assert_eq!(t.min_loaded_kpa, 2.0);
        assert_eq!(t.contact_area_cm2, 6.0);
        // 12 kPa · 200 mm² = 2400 kPa·mm² = 2.4 N
        assert!((t.load_n - 2.4).abs() < 1e-12);
        // COP row: (2·1 + 4·1 + 6·2)/12 = 1.5; column (2·2 + 4·3 + 6·2)/12 = 28/12
        assert!((t.cop_row - 1.5).abs() < 1e-12);
        assert!((t.cop_col - 28.0 / 12.0).abs() < 1e-12);
    }

    #[test]
    fn mean_of_frames_keeps_all_blank_cells_blank() {
        let a = PressureMap {
            rows: 1,
            cols: 2,
            pitch_row_mm: 1.0,
            pitch_col_mm: 1.0,
            kpa: vec![f64::NAN, 2.0],
        };
        let b = PressureMap {
            rows: 1,
            cols: 2,
            pitch_row_mm: 1.0,
            pitch_col_mm: 1.0,
            kpa: vec![f64::NAN, 4.0],
        };
        let m = PressureMap::mean_of(&[&a, &b]).unwrap();
        assert!(m.kpa[0].is_nan());
        assert_eq!(m.kpa[1], 3.0);
    }
}
