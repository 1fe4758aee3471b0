//! Foam characterisation for seatlab: from a lab's uniaxial compression test to a validated
//! `*HYPERFOAM` material card.
//!
//! Pipeline: [`testfile`] reads the test (strain/stress or force/displacement with the specimen
//! size), [`cycles`] splits it into load/unload cycles and reports hysteresis and CV40 per cycle
//! (ISO 3386-1 practice: the 4th cycle), `fit` fits HYPERFOAM of order N = 1, 2, 3 to the
//! cycle's average curve by Levenberg–Marquardt, `stability` checks Drucker stability,
//! `card` writes `.inp` and TOML cards, `library` holds 12 graded seat foams, `ageing`
//! scales a foam for hardness loss with use and `virtual_test` builds the ISO 3386-1 block test
//! as an FE model.

pub mod ageing;
pub mod card;
pub mod characterise;
pub mod cycles;
mod error;
pub mod fit;
pub mod library;
pub mod lm;
pub mod params;
pub mod plot;
pub mod report;
pub mod stability;
pub mod testfile;
pub mod virtual_plate;
pub mod virtual_run;
pub mod virtual_test;

pub use error::FoamError;
