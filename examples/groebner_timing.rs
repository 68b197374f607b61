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
use tetrapair::field::{QMal, Ring};
use tetrapair::poly::groebner::{groebner, groebner_f4};
use tetrapair::poly::{Order, Poly, PolyRing};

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

type P = Poly<<QMal as Ring>::Elem>;

/// Cyclic-n: the cyclic sums of degrees 1..n-1 and x0⋯x(n-1) - 1.
fn cyclic(n: usize) -> (PolyRing<QMal>, Vec<P>) {
    let names: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(QMal, &refs, Order::Grevlex).expect("valid variables");
    let mut gens = Vec::new();
    for d in 1..n {
        let terms = (0..n)
            .map(|i| {
                let mut e = vec![0u32; n];
                for j in 0..d {
                    e[(i + j) % n] = 1;
                }
                (e, QMal.one())
            })
            .collect();
        gens.push(ring.from_terms(terms).expect("small exponents"));
    }
    gens.push(ring.from_terms(vec![(vec![1; n], QMal.one()), (vec![0; n], QMal.from_i64(-1))]).expect("small"));
    (ring, gens)
}

/// Katsura-n in u0..un.
fn katsura(n: usize) -> (PolyRing<QMal>, Vec<P>) {
    let names: Vec<String> = (0..=n).map(|i| format!("u{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(QMal, &refs, Order::Grevlex).expect("valid variables");
    let u = |m: i64| -> P {
        let m = m.unsigned_abs() as usize;
        if m <= n {
            ring.gen(m)
        } else {
            Poly::zero()
        }
    };
    let mut gens = Vec::new();
    for m in 0..n as i64 {
        let mut acc = ring.neg(&u(m));
        for l in -(n as i64)..=n as i64 {
            acc = ring.add(&acc, &ring.mul(&u(l), &u(m - l)));
        }
        gens.push(acc);
    }
    let mut lin = ring.sub(&u(0), &ring.int(1));
    for l in 1..=n as i64 {
        lin = ring.add(&lin, &ring.mul(&ring.int(2), &u(l)));
    }
    gens.push(lin);
    (ring, gens)
}

fn main() -> ExitCode {
    let args = Args::parse();
    let (name, (ring, gens)) = match args.system {
        System::Cyclic => ("cyclic", cyclic(args.n)),
        System::Katsura => ("katsura", katsura(args.n)),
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
        let b = match groebner(&ring, &gens) {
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
