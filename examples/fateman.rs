//! Fateman's benchmark: `p = (1 + x + y + z + t)^N`, time `p * (p + 1)`.
//!
//! Prints one line, `terms=<count> seconds=<time of the product alone>`;
//! the product has `C(2N + 4, 4)` terms.

use clap::{Parser, ValueEnum};
use std::time::Instant;
use tetrapair::field::{QMal, QNum, Ring};
use tetrapair::poly::{Order, PolyRing};

/// The bignum backend of the coefficients.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum Backend {
    Malachite,
    Num,
}

/// Time Fateman's product p * (p + 1) with p = (1 + x + y + z + t)^N.
#[derive(Parser, Debug)]
struct Args {
    /// The exponent N.
    n: u64,
    /// The bignum backend.
    #[arg(long, value_enum, default_value = "malachite")]
    backend: Backend,
}

fn run<R: Ring>(k: R, n: u64) -> (usize, f64) {
    let ring = PolyRing::new(k, &["x", "y", "z", "t"], Order::Lex).expect("four valid variables");
    let mut base = ring.one();
    for v in ["x", "y", "z", "t"] {
        base = ring.add(&base, &ring.var(v).expect("declared variable"));
    }
    let p = match ring.try_pow(&base, n) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("fateman: {e}");
            std::process::exit(2);
        }
    };
    let p1 = ring.add(&p, &ring.one());
    let start = Instant::now();
    let q = match ring.try_mul(&p, &p1) {
        Ok(q) => q,
        Err(e) => {
            eprintln!("fateman: {e}");
            std::process::exit(2);
        }
    };
    let secs = start.elapsed().as_secs_f64();
    (q.nterms(), secs)
}

fn main() {
    let args = Args::parse();
    let (terms, secs) = match args.backend {
        Backend::Malachite => run(QMal, args.n),
        Backend::Num => run(QNum, args.n),
    };
    println!("terms={terms} seconds={secs:.6}");
}
