//! Files a study writes: CSV tables ([`tables`]) and PNG plots ([`plots`]).

pub mod plots;
pub mod tables;
