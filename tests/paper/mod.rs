//! Paper tests: the mechanism, the proof families, the claims, the reports and the certificates.
//!
//! A module of the one test crate (`tests/suite.rs`), a module per area;
//! shared support lives in `tests/common`.

mod box_range;
mod boxed;
mod boxed_curve;
mod boxed_least;
mod boxed_over_field;
mod boxed_single;
mod boxed_special;
mod browser;
mod claims;
mod convexity;
mod fault;
mod files;
mod labels;
mod layering;
mod linkage;
mod manifold;
mod mechanism;
mod memo;
mod mutation;
mod parallelepiped;
mod poses;
mod proofs;
mod reality;
mod report;
mod texts;
mod topology;
