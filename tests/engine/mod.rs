//! Engine tests: fields, polynomials, gcd, factorisation, Gröbner bases, matrices.
//!
//! A module of the one test crate (`tests/suite.rs`), a module per area;
//! shared support lives in `tests/common`.

mod backends;
mod biquad;
mod budget;
mod dense;
mod double_cover;
mod factor;
mod factor_cache;
mod factor_lifting;
mod factor_minors;
mod factor_real;
mod gcd;
mod groebner;
mod groebner_f4;
mod groebner_route;
mod hilbert;
mod matrix;
mod mono_order;
mod numfield;
mod parse;
mod poly_div;
mod poly_mul;
mod quadratic;
mod ratfun;
mod rng;
mod smoke;
mod zp;
