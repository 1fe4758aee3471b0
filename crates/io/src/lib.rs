//! Model and result I/O for seatlab, at the edge of the physics: decks and meshes in,
//! results out.
//!
//! - [`inp`]: Abaqus `.inp` reader ([`read_inp`]) and writer ([`write_inp`]).
//! - [`msh`]: Gmsh `.msh` 4.1 reader (ASCII and binary), physical groups as sets.
//! - [`vtu`]: VTU frames and `.pvd` collections for ParaView (generic point/cell fields).
//! - [`history`]: `history.csv`, one row per converged increment (layout in its docs).
//! - [`ccx`]: CalculiX `.dat` tables and reference CSV tables for cross-checks.

pub mod ccx;
pub mod history;
pub mod inp;
pub mod msh;
pub mod vtu;

pub use inp::{InpError, WriteError, read_inp, read_inp_str, write_inp};
