//! Contact geometry, apart from contact mechanics (STYLE.md §9): facets and their
//! closest-point projection, analytical rigid surfaces, and the spatial search.

pub mod analytic;
pub mod facet;
pub mod search;
