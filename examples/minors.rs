//! The 15 uncancelled 4×4 minors of `[A | c]` (claim C03 before `n2` and
//! contents are cancelled; degree 16): printed one a line in tetrapair's
//! canonical text (the input of `examples/factor` and of the FLINT script
//! in `benches/peers/`), or, with `--time N`, factored in-process N times,
//! printing `minors=15 factor_seconds=<best> cold_seconds=<best>` (all 15,
//! one thread): `factor_seconds` factors them in turn with one
//! [`FactorCache`] (a fresh one each run, so the first minor is factored
//! cold and the others reuse its factors, as the manifold pipeline does),
//! `cold_seconds` factors each with [`factor`] alone. With `--profile`,
//! the time of each phase of a cold factorisation (squarefree
//! decomposition, then the irreducible factors of its parts).
//!
//! ```text
//! cargo run --release --example minors > /tmp/minors.txt
//! cargo run --release --example minors -- --time 5
//! cargo run --release --example minors -- --profile
//! ```

use clap::Parser;
use std::process::ExitCode;
use std::time::Instant;
use tetrapair::field::QMal;
use tetrapair::poly::factor::{factor, squarefree, FactorCache, Factorization};
use tetrapair::poly::print::to_text;
use tetrapair::poly::{Poly, PolyRing};

#[path = "../tests/common/minors_cases.rs"]
mod minors_cases;

type E = malachite_q::Rational;

/// Print or time the factorisation of the uncancelled minors.
#[derive(Parser, Debug)]
struct Args {
    /// Factor all 15 minors this many times and print the best times.
    #[arg(long)]
    time: Option<usize>,
    /// Print the time of each phase of a cold factorisation.
    #[arg(long)]
    profile: bool,
}

/// Whether every factorisation expands to its minor (checked outside the
/// timed part: FLINT's factor checks nothing).
fn all_expand(ring: &PolyRing<QMal>, fs: &[Factorization<E>], ms: &[Poly<E>]) -> bool {
    fs.len() == ms.len() && fs.iter().zip(ms).all(|(f, m)| f.irreducible && f.expand(ring) == *m)
}

/// Best time of `n` runs of `run` over all minors; `Err` with the exit code
/// when a run fails or a factorisation does not expand to its minor.
fn best_of(
    ring: &PolyRing<QMal>,
    ms: &[Poly<E>],
    n: usize,
    run: impl Fn() -> tetrapair::error::Result<Vec<Factorization<E>>>,
) -> Result<f64, u8> {
    let mut best = f64::INFINITY;
    for _ in 0..n.max(1) {
        let t = Instant::now();
        let fs = run();
        best = best.min(t.elapsed().as_secs_f64());
        match fs {
            Ok(fs) if all_expand(ring, &fs, ms) => {}
            Ok(_) => {
                eprintln!("minors: a factorisation does not expand to its minor");
                return Err(1);
            }
            Err(e) => {
                eprintln!("minors: {e}");
                return Err(2);
            }
        }
    }
    Ok(best)
}

/// The phases of a cold factorisation, timed over all minors.
fn profile(ring: &PolyRing<QMal>, ms: &[Poly<E>]) -> tetrapair::error::Result<()> {
    let t = Instant::now();
    let sq: Vec<Factorization<E>> = ms.iter().map(|m| squarefree(ring, m)).collect::<Result<_, _>>()?;
    let t_sq = t.elapsed().as_secs_f64();
    let t = Instant::now();
    for s in &sq {
        for (f, _) in &s.factors {
            factor(ring, f)?;
        }
    }
    let t_parts = t.elapsed().as_secs_f64();
    let t = Instant::now();
    for m in ms {
        factor(ring, m)?;
    }
    let t_all = t.elapsed().as_secs_f64();
    println!("squarefree_seconds={t_sq:.6} parts_seconds={t_parts:.6} cold_seconds={t_all:.6}");
    Ok(())
}

fn main() -> ExitCode {
    let args = Args::parse();
    let (ring, ms) = minors_cases::uncancelled_minors(QMal);
    if args.profile {
        if let Err(e) = profile(&ring, &ms) {
            eprintln!("minors: {e}");
            return ExitCode::from(2);
        }
    }
    let Some(n) = args.time else {
        if !args.profile {
            for m in &ms {
                println!("{}", to_text(&ring, m));
            }
        }
        return ExitCode::SUCCESS;
    };
    let cached = best_of(&ring, &ms, n, || {
        let mut cache = FactorCache::new();
        ms.iter().map(|m| cache.factor(&ring, m)).collect()
    });
    let cold = best_of(&ring, &ms, n, || ms.iter().map(|m| factor(&ring, m)).collect());
    match (cached, cold) {
        (Ok(a), Ok(b)) => {
            println!("minors={} factor_seconds={a:.6} cold_seconds={b:.6}", ms.len());
            ExitCode::SUCCESS
        }
        (Err(c), _) | (_, Err(c)) => ExitCode::from(c),
    }
}
