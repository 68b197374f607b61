//! The closed-form proofs in-process, timed for comparison with a FLINT
//! script in one run (issue 13, goal 3).
//!
//! Prints one line, `type_i=SECONDS type_3=SECONDS`: the best of `--repeat`
//! runs of (type I xy: derive b and prove the twelve residuals) and of
//! (type 3 in the directions (1,1,1) and (1,1,-1): derive b and prove).
//! Exit status 1 if a proof does not hold, 2 if the derivation fails.

use clap::Parser;
use std::process::ExitCode;
use std::time::Instant;
use tetrapair::field::QMal;
use tetrapair::mechanism::{constraints, motions};

/// Time the closed-form derivations and proofs.
#[derive(Parser, Debug)]
struct Args {
    /// Runs of each task; the best time is printed.
    #[arg(long, default_value_t = 20)]
    repeat: usize,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let sys = match constraints::derive(QMal) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("closed_forms: {e}");
            return ExitCode::from(2);
        }
    };
    let (mut best_i, mut best_3) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..args.repeat.max(1) {
        let t = Instant::now();
        let held = motions::type_i(&sys, tetrapair::mechanism::labels::Plane::Xy)
            .and_then(|(m, _)| motions::prove(&sys, &m))
            .map(|p| p.holds());
        best_i = best_i.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let mut held3 = Ok(true);
        for e in [[1, 1, 1], [1, 1, -1]] {
            let h = motions::type_3(&sys, e).and_then(|(m, _)| motions::prove(&sys, &m)).map(|p| p.holds());
            held3 = match (held3, h) {
                (Ok(a), Ok(b)) => Ok(a && b),
                (Err(e), _) | (_, Err(e)) => Err(e),
            };
        }
        best_3 = best_3.min(t.elapsed().as_secs_f64());
        match (held, held3) {
            (Ok(true), Ok(true)) => {}
            (Err(e), _) | (_, Err(e)) => {
                eprintln!("closed_forms: {e}");
                return ExitCode::from(2);
            }
            _ => {
                eprintln!("closed_forms: a closed-form proof does not hold");
                return ExitCode::from(1);
            }
        }
    }
    println!("type_i={best_i:.6} type_3={best_3:.6}");
    ExitCode::SUCCESS
}
