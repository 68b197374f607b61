//! Shared test support: generic law suites written once, edge cases, and
//! proptest strategies. Each law suite takes a ring object and operands and
//! panics with the operands printed when a law fails.
#![allow(dead_code)]

pub mod gcd_cases;
pub mod laws;
pub mod layout;
pub mod minors_cases;
#[macro_use]
pub mod snap;
pub mod strategies;
