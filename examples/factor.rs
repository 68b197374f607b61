//! Factorisation over Q from the command line: a thin main over
//! [`tetrapair::cli::factor`] (one polynomial per line on standard input;
//! see `--help`).

use clap::Parser;
use std::io::Read;
use std::process::ExitCode;
use tetrapair::cli::{factor, Format, Output};

fn main() -> ExitCode {
    let args = factor::FactorArgs::parse();
    let mut input = Vec::new();
    let out = match std::io::stdin().read_to_end(&mut input) {
        Ok(_) => factor::run(&args, &input),
        Err(e) => Output::error("factor", &format!("cannot read standard input: {e}"), Format::Text),
    };
    ExitCode::from(out.emit())
}
