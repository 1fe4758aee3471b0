//! seatlab-comfort: seat-comfort metrics from interface pressure.
//!
//! Comfort is judged from the interface pressure read the way a real pressure mat reads it
//! and cut into body zones (Mergl 2006; Hartung 2006; thesis ch. 4–5). This crate works on
//! simulated pressure (a [`virtual_mat`] laid on the FE contact surface) and on measured
//! exports ([`read`]) alike, so that both are compared in the same language.

pub mod map;
pub mod read;
pub mod units;

pub use map::{MapTotals, PressureMap};
pub use units::PressureUnit;
