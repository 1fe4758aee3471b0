//! seatlab-comfort: seat-comfort metrics from interface pressure.
//!
//! Comfort is judged from the interface pressure read the way a real pressure mat reads it
//! and cut into body zones (Mergl 2006; Hartung 2006; thesis ch. 4–5). This crate works on
//! simulated pressure (a [`virtual_mat`] laid on the FE contact surface) and on measured
//! exports ([`read`]) alike, so that both are compared in the same language:
//!
//! 1. [`read`] or [`virtual_mat`] → [`PressureMap`] (kPa on a cell grid);
//! 2. [`process`]: symmetrisation, backrest lateral-edge correction;
//! 3. [`bodymap`]: zones scaled to the occupant ([`anthropometry`]) and aligned;
//! 4. [`metrics`] per zone and for the whole map; [`criteria`]: Mergl's guidelines;
//! 5. [`correlate`]: simulation against a subject group; [`plot`]: pictures.
//!
//! [`analysis::analyse`] runs steps 2–4 on one map.

pub mod analysis;
pub mod anthropometry;
pub mod bodymap;
pub mod correlate;
pub mod criteria;
pub mod map;
pub mod mat;
pub mod metrics;
pub mod plot;
pub mod process;
pub mod read;
pub mod surface;
pub mod synthetic;
pub mod units;
pub mod virtual_mat;

pub use analysis::{Analysis, AnalysisOptions, analyse};
pub use map::{MapTotals, PressureMap};
pub use units::PressureUnit;
