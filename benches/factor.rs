//! Criterion benchmarks of factorisation over Q: a univariate product of
//! degree 40 of seeded random factors; computing and factoring the 15
//! maximal minors of the translation system `[A | c]` (together and each
//! part alone); factoring the
//! minors of the uncancelled system (degree 16, about 200 terms each):
//! each cold, all 15 with one `FactorCache` (the later minors reuse the
//! factors of the first), each with the hint `n2`, and the first minor
//! alone (cold).

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;
use tetrapair::field::{QMal, Ring};
use tetrapair::poly::dense;
use tetrapair::poly::factor::{factor, factor_univariate, factor_with_hints, FactorCache};
use tetrapair::poly::parse;
use tetrapair::poly::{Poly, PolyRing};

#[path = "../tests/common/minors_cases.rs"]
mod minors_cases;

type P = Poly<malachite_q::Rational>;

/// Eight seeded random monic quintics with coefficients in [-9, 9],
/// multiplied: degree 40.
fn degree_40() -> Vec<malachite_q::Rational> {
    let q = QMal;
    let mut seed: u64 = 0x1234_5678;
    let mut next = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 33) % 19) as i64 - 9
    };
    let mut p = vec![q.one()];
    for _ in 0..8 {
        let mut f: Vec<i64> = (0..5).map(|_| next()).collect();
        f.push(1);
        p = dense::mul(&q, &p, &dense::from_i64s(&q, &f));
    }
    p
}

/// The 15 minors of `[A | c]`, computed by the engine.
fn engine_minors() -> (PolyRing<QMal>, Vec<P>) {
    minors_cases::engine_minors(QMal)
}

fn bench_univariate(c: &mut Criterion) {
    let p = degree_40();
    c.bench_function("factor_univariate_degree_40", |b| b.iter(|| factor_univariate(&QMal, &p).expect("factors")));
}

fn bench_minors(c: &mut Criterion) {
    c.bench_function("minors_compute_and_factor", |b| {
        b.iter(|| {
            let (ring, ms) = engine_minors();
            ms.iter().map(|m| factor(&ring, m).expect("factors").factors.len()).sum::<usize>()
        })
    });
    let (ring, ms) = engine_minors();
    c.bench_function("minors_factor_only", |b| {
        b.iter(|| ms.iter().map(|m| factor(&ring, m).expect("factors").factors.len()).sum::<usize>())
    });
    c.bench_function("minors_compute_only", |b| b.iter(|| engine_minors().1.len()));
    let (ring, big) = minors_cases::uncancelled_minors(QMal);
    let mut g = c.benchmark_group("uncancelled");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function("minors_factor", |b| {
        b.iter(|| big.iter().map(|m| factor(&ring, m).expect("factors").factors.len()).sum::<usize>())
    });
    g.bench_function("minors_factor_cached", |b| {
        b.iter(|| {
            let mut cache = FactorCache::new();
            big.iter().map(|m| cache.factor(&ring, m).expect("factors").factors.len()).sum::<usize>()
        })
    });
    let n2 = parse(&ring, "w^2 + x^2 + y^2 + z^2").expect("n2");
    let hints = [n2];
    g.bench_function("minors_factor_hint_n2", |b| {
        b.iter(|| {
            big.iter().map(|m| factor_with_hints(&ring, m, &hints).expect("factors").factors.len()).sum::<usize>()
        })
    });
    g.bench_function("first_minor_cold", |b| b.iter(|| factor(&ring, &big[0]).expect("factors").factors.len()));
    g.finish();
}

criterion_group!(benches, bench_univariate, bench_minors);
criterion_main!(benches);
