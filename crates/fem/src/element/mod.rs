//! Element kernels: shape functions and rules ([`shape`]), the total-Lagrangian solid
//! kernel with F-bar ([`solid`]), and face/body loads incl. the Tet10M lumping ([`surface`]).

pub mod shape;
pub mod solid;
pub mod surface;
