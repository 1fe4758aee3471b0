//! seatlab-contact: contact with friction, rigid bodies, couplings and springs.
//!
//! Layers (STYLE.md §4, §9): [`geom`] finds closest points and local coordinates;
//! [`law`] turns gaps and slips into tractions; the kernels integrate tractions over
//! contact points into residual and tangent terms through dual-number differentiation
//! ([`scalar`]); [`rotation`] carries finite rotations of rigid bodies.

pub mod geom;
pub mod kernel;
pub mod law;
pub mod rotation;
pub mod scalar;
pub mod surface;
