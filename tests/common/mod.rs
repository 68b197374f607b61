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

/// Run the binary `bin` on `args`: (exit status, stdout, stderr); a status
/// killed by a signal is -1.
pub fn run_binary(bin: &str, args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(bin).args(args).output().expect("the binary runs");
    let s = |b: Vec<u8>| String::from_utf8(b).expect("UTF-8 output");
    (out.status.code().unwrap_or(-1), s(out.stdout), s(out.stderr))
}
