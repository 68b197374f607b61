//! The command-line tests: every front end of `tetrapair` (run as the
//! built binary, `env!("CARGO_BIN_EXE_tetrapair")`) and the front ends of
//! the `factor` and `groebner` examples (as the library functions their
//! thin mains call), one module per command, plus the regressions of the
//! hostile-user defects of issue 11 §3 and the external C03 certificates.

mod backends;
mod box_range;
mod certificates;
mod check;
mod components;
mod factor;
mod groebner;
mod hostile;
mod topology;
mod trust;

/// The built `tetrapair` binary.
pub const TETRAPAIR: &str = env!("CARGO_BIN_EXE_tetrapair");

/// The paper's cube rotated by q = (2, 1, 2, 4) and moved off the origin:
/// the mechanism file the commands on any mechanism are checked on.
pub const ROTATED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/cube_rotated.json");

/// Run `tetrapair args`: (exit code, stdout, stderr).
pub fn tetrapair(args: &[&str]) -> (i32, String, String) {
    crate::common::run_binary(TETRAPAIR, args)
}
