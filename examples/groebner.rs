//! A reduced Gröbner basis from the command line: a thin main over
//! [`tetrapair::cli::groebner`] (one generator per line on standard input;
//! see `--help`).
//!
//! ```text
//! printf 'x^2 + y^2 - 1\nx - y\n' | cargo run --release --example groebner -- --order lex --vars x,y
//! ```

use clap::Parser;
use std::io::Read;
use std::process::ExitCode;
use tetrapair::cli::{groebner, Format, Output};

fn main() -> ExitCode {
    let args = groebner::GroebnerArgs::parse();
    let mut input = Vec::new();
    let out = match std::io::stdin().read_to_end(&mut input) {
        Ok(_) => groebner::run(&args, &input),
        Err(e) => Output::error("groebner", &format!("cannot read standard input: {e}"), Format::Text),
    };
    ExitCode::from(out.emit())
}
