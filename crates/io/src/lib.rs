//! Model and result I/O for seatlab, at the edge of the physics: decks and meshes in,
//! results out.
//!
//! - [`inp`]: Abaqus `.inp` reader ([`read_inp`]) and writer ([`write_inp`]).

pub mod inp;

pub use inp::{InpError, WriteError, read_inp, read_inp_str, write_inp};
