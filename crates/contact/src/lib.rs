//! seatlab-contact: contact with friction, rigid bodies, couplings and springs.
//!
//! Layers (STYLE.md §4, §9): [`geom`] finds closest points and local coordinates;
//! [`law`] turns gaps and slips into tractions; [`kernel`] integrates the traction of one
//! contact point into residual and tangent terms by dual-number differentiation
//! ([`scalar`]); [`pair`] is a contact pair as a `seatlab_fem::Contribution` (search,
//! augmented Lagrangian, chatter control, stabilisation); [`results`] gives the pressure
//! field and totals; [`rotation`] carries finite rotations of rigid bodies.
//!
//! Use: `let p = seatlab_contact::prepare(&model)?;` then
//! `seatlab_fem::solve_with(&p.model, p.contributions, ..)`, keeping `p.pairs` (slave name,
//! results handle) to read the pressure fields afterwards. [`build_pairs`] alone serves
//! generated models that hold nothing but contact pairs; a caller that builds the terms
//! itself passes them through [`with_fixed_moments`] so that a `*CLOAD` on DOFs 4–6 of a
//! rotating node is defined (the FE core rejects it otherwise).

// Component loops `for d in 0..3` over several 3-vectors at once read as the index
// notation of the equations they implement; iterator zips would hide that.
#![allow(clippy::needless_range_loop)]

pub mod build;
mod candidates;
pub mod constraints;
pub mod coupling;
pub mod distributing;
pub mod error;
pub mod fixed_moment;
pub mod geom;
pub mod kernel;
pub mod law;
pub mod lower;
pub mod mass_props;
mod node_area;
pub mod pair;
pub mod prepare;
pub mod results;
pub mod rigid_weight;
pub mod rotation;
pub mod scalar;
pub mod spring;
pub mod surface;

pub use build::{BuiltPair, ContactOptions, build_pair, build_pairs, build_pairs_with};
pub use constraints::{ConstraintOptions, build_constraints, build_constraints_with};
pub use error::ContactError;
pub use fixed_moment::{FixedMoments, with_fixed_moments};
pub use lower::lower_rigid_bodies;
pub use mass_props::{BodyMassProperties, rigid_body_mass_properties};
pub use pair::{ContactPair, HISTORY_KEYS};
pub use prepare::{Prepared, prepare};
pub use results::{PairResults, PressureField, ResultsHandle};
pub use rigid_weight::{RigidWeight, rigid_weights};
