//! The one test crate of tetrapair: `engine` (fields, polynomials, gcd,
//! factorisation, Gröbner bases, matrices, both backends), `paper` (the
//! mechanism, the proof families, the claims, the reports, the browser and
//! layering checks) and `cli` (every command run as the built binary, the
//! hostile-input regressions, the external certificates).
//!
//! One crate, not three: the library's generic code (instantiated for
//! malachite and num) is compiled once for all the tests instead of once
//! per crate, and one test binary keeps both cores busy to the end of the
//! run (`cargo test` runs test binaries one after another). Run one area
//! with `cargo test --release --test suite -- paper::boxed`.

#[macro_use]
#[path = "common/mod.rs"]
mod common;

#[path = "cli/mod.rs"]
mod cli;
#[path = "engine/mod.rs"]
mod engine;
#[path = "paper/mod.rs"]
mod paper;
