//! Criterion benchmarks of the modular gcd and of Buchberger's algorithm:
//! the 4-variable degree-10 gcd with a planted degree-6 factor, the
//! Fateman-style pair `(1+x+y+z)^8·(x+2)`, `(1+x+y+z)^8·(y+3)`, and the
//! reduced grevlex Gröbner basis of cyclic-5.

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;
use tetrapair::field::{Field, QMal};
use tetrapair::poly::gcd::gcd;
use tetrapair::poly::groebner::groebner;
use tetrapair::poly::{Order, Poly, PolyRing};

#[path = "../tests/common/gcd_cases.rs"]
mod gcd_cases;

/// Cyclic-n: the cyclic sums of degrees 1..n-1 and x0⋯x(n-1) - 1.
fn cyclic<F: Field>(k: F, n: usize, order: Order) -> (PolyRing<F>, Vec<Poly<F::Elem>>) {
    let names: Vec<String> = (0..n).map(|i| format!("x{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(k, &refs, order).expect("valid variables");
    let one = ring.coeff().one();
    let mut gens = Vec::new();
    for d in 1..n {
        let terms = (0..n)
            .map(|i| {
                let mut e = vec![0u32; n];
                for j in 0..d {
                    e[(i + j) % n] = 1;
                }
                (e, one.clone())
            })
            .collect();
        gens.push(ring.from_terms(terms).expect("small exponents"));
    }
    let last = vec![(vec![1; n], one.clone()), (vec![0; n], ring.coeff().from_i64(-1))];
    gens.push(ring.from_terms(last).expect("small exponents"));
    (ring, gens)
}

fn bench_gcd(c: &mut Criterion) {
    let mut g = c.benchmark_group("gcd");
    let (r, a, b, _) = gcd_cases::degree10(QMal);
    g.bench_function("degree10_4vars", |bn| bn.iter(|| gcd(&r, &a, &b)));
    let (r, a, b, _) = gcd_cases::fateman_pair(QMal);
    g.bench_function("fateman_pair_8", |bn| bn.iter(|| gcd(&r, &a, &b)));
    g.finish();
}

fn bench_groebner(c: &mut Criterion) {
    let mut g = c.benchmark_group("groebner");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let (r, gens) = cyclic(QMal, 5, Order::Grevlex);
    g.bench_function("cyclic5_grevlex", |bn| bn.iter(|| groebner(&r, &gens).expect("no overflow")));
    g.finish();
}

criterion_group!(benches, bench_gcd, bench_groebner);
criterion_main!(benches);
