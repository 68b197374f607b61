//! Timing of the Gröbner engines on the classic systems, for BENCHMARKS.md.
//!
//! `cargo run --release --example groebner_timing -- cyclic 6 [--buchberger] [--repeat N]`
//! prints `system=cyclic-6 order=grevlex elements=<count> f4_seconds=<best>`
//! and, with `--buchberger`, `buchberger_seconds=<time>` and whether both
//! bases are the same. Systems: `cyclic N` (x0..x(N-1)) and `katsura N`
//! (u0..uN), grevlex over Q (malachite).

use clap::{Parser, ValueEnum};
use std::process::ExitCode;
use std::time::Instant;
use tetrapair::field::QMal;
use tetrapair::poly::groebner::{buchberger, groebner_f4, systems};
use tetrapair::poly::Order;

/// The benchmark families.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum System {
    /// Cyclic-n.
    Cyclic,
    /// Katsura-n.
    Katsura,
}

/// Time F4 (and optionally Buchberger) on cyclic-n or katsura-n, grevlex.
#[derive(Parser, Debug)]
struct Args {
    /// The family.
    system: System,
    /// Its size.
    n: usize,
    /// Also run Buchberger and compare the bases.
    #[arg(long)]
    buchberger: bool,
    /// Runs of F4; the best time is printed.
    #[arg(long, default_value_t = 1)]
    repeat: usize,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let (name, built) = match args.system {
        System::Cyclic => ("cyclic", systems::cyclic(QMal, args.n, Order::Grevlex)),
        System::Katsura => ("katsura", systems::katsura(QMal, args.n, Order::Grevlex)),
    };
    let (ring, gens) = match built {
        Ok(s) => s,
        Err(e) => {
            eprintln!("groebner_timing: {e}");
            return ExitCode::from(2);
        }
    };
    let mut best = f64::INFINITY;
    let mut basis = Vec::new();
    for _ in 0..args.repeat.max(1) {
        let t = Instant::now();
        basis = match groebner_f4(&ring, &gens) {
            Ok(b) => b,
            Err(e) => {
                eprintln!("groebner_timing: {e}");
                return ExitCode::from(2);
            }
        };
        best = best.min(t.elapsed().as_secs_f64());
    }
    print!("system={name}-{} order=grevlex elements={} f4_seconds={best:.6}", args.n, basis.len());
    if args.buchberger {
        let t = Instant::now();
        let b = match buchberger(&ring, &gens) {
            Ok(b) => b,
            Err(e) => {
                eprintln!("groebner_timing: {e}");
                return ExitCode::from(2);
            }
        };
        print!(" buchberger_seconds={:.6} same={}", t.elapsed().as_secs_f64(), b == basis);
        if b != basis {
            println!();
            return ExitCode::from(1);
        }
    }
    println!();
    ExitCode::SUCCESS
}
