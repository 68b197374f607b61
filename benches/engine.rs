//! Criterion benchmarks of the engine: Fateman's product `p * (p + 1)` with
//! `p = (1 + x + y + z + t)^N` on both backends, and heap division.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::time::Duration;
use tetrapair::field::{Field, QMal, QNum, Ring};
use tetrapair::poly::div::div_rem;
use tetrapair::poly::{Order, Poly, PolyRing};

/// The ring Q[x, y, z, t] and `p = (1 + x + y + z + t)^n`.
fn fateman<F: Field>(k: F, n: u64) -> (PolyRing<F>, Poly<F::Elem>) {
    let r = PolyRing::new(k, &["x", "y", "z", "t"], Order::Lex).expect("valid variables");
    let mut base = r.one();
    for v in ["x", "y", "z", "t"] {
        base = r.add(&base, &r.var(v).expect("declared"));
    }
    let p = r.pow(&base, n);
    (r, p)
}

fn bench_fateman_on<F: Field>(c: &mut Criterion, k: F, name: &str) {
    for n in [8u64, 12, 16, 20] {
        let mut g = c.benchmark_group(format!("fateman_{name}"));
        if n >= 16 {
            g.sample_size(10).measurement_time(Duration::from_secs(if n >= 20 { 8 } else { 4 }));
        }
        let (r, p) = fateman(k.clone(), n);
        let p1 = r.add(&p, &r.one());
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| b.iter(|| r.mul(&p, &p1)));
        g.finish();
    }
}

fn bench_fateman(c: &mut Criterion) {
    bench_fateman_on(c, QMal, "malachite");
    bench_fateman_on(c, QNum, "num");
}

fn bench_division(c: &mut Criterion) {
    let mut g = c.benchmark_group("division");
    g.sample_size(10);
    for n in [6u64, 10] {
        let (r, p) = fateman(QMal, n);
        let p1 = r.add(&p, &r.one());
        let prod = r.mul(&p, &p1);
        g.bench_with_input(BenchmarkId::new("exact_div_malachite", n), &n, |b, _| b.iter(|| r.exact_div(&prod, &p1)));
        let off = r.add(&prod, &r.var("x").expect("declared"));
        g.bench_with_input(BenchmarkId::new("div_rem_malachite", n), &n, |b, _| b.iter(|| div_rem(&r, &off, &p)));
        let (rn, pn) = fateman(QNum, n);
        let pn1 = rn.add(&pn, &rn.one());
        let prodn = rn.mul(&pn, &pn1);
        g.bench_with_input(BenchmarkId::new("exact_div_num", n), &n, |b, _| b.iter(|| rn.exact_div(&prodn, &pn1)));
    }
    g.finish();
}

criterion_group!(benches, bench_fateman, bench_division);
criterion_main!(benches);
