//! Paper tests: the mechanism, the proof families, the claims, the reports and the certificates.
//!
//! One test crate (one link of the library) with a module per area; shared
//! support lives in `tests/common`.

#[macro_use]
#[path = "../common/mod.rs"]
mod common;

mod box_range;
mod boxed;
mod boxed_curve;
mod boxed_descent;
mod boxed_least;
mod boxed_single;
mod boxed_special;
mod browser;
mod claims;
mod convexity;
mod fault;
mod files;
mod layering;
mod manifold;
mod mechanism;
mod mutation;
mod poses;
mod proofs;
mod reality;
mod report;
mod texts;
mod topology;
