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

/// A 4×4 determinant of polynomial entries of degree 2 in four variables
/// (deterministic pseudo-random coefficients).
fn bench_det(c: &mut Criterion) {
    use tetrapair::matrix::{det, det_bareiss, Matrix};
    let r = PolyRing::new(QMal, &["a", "b", "c", "d"], Order::Grevlex).unwrap();
    let mut seed = 7i64;
    let mut next = || {
        seed = (seed * 1103515245 + 12345) % 2147483648;
        seed % 19 - 9
    };
    let vars: Vec<_> = (0..4).map(|i| r.gen(i)).collect();
    let m = Matrix::from_fn(4, 4, |_, _| {
        let mut p = r.int(next());
        for i in 0..4 {
            p = r.add(&p, &r.scale(&vars[i], &r.coeff().from_i64(next())));
            for j in i..4 {
                p = r.add(&p, &r.scale(&r.mul(&vars[i], &vars[j]), &r.coeff().from_i64(next())));
            }
        }
        p
    });
    let mut g = c.benchmark_group("det4x4_deg2_4vars");
    g.bench_function("det (expansion)", |b| b.iter(|| det(&r, &m).unwrap()));
    g.bench_function("det_bareiss", |b| b.iter(|| det_bareiss(&r, &m).unwrap()));
    g.finish();
}

/// The proof families in-process: the closed-form identities of issue 4,
/// and every family warm (the process-wide pose catalog reused).
fn bench_proofs(c: &mut Criterion) {
    use tetrapair::mechanism::{constraints, motions};
    let mut g = c.benchmark_group("proofs");
    g.sample_size(20);
    let sys = constraints::derive(QMal).unwrap();
    g.bench_function("type I xy: derive b and prove all twelve residuals", |b| {
        b.iter(|| {
            let (m, _) = motions::type_i(&sys, tetrapair::mechanism::labels::Plane::Xy).unwrap();
            assert!(motions::prove(&sys, &m).unwrap().holds());
        })
    });
    g.bench_function("type 3, two directions: derive b and prove", |b| {
        b.iter(|| {
            for e in [[1, 1, 1], [1, 1, -1]] {
                let (m, _) = motions::type_3(&sys, e).unwrap();
                assert!(motions::prove(&sys, &m).unwrap().holds());
            }
        })
    });
    // Warm, and labelled so: the pose catalog is built once per process
    // (`cube_catalog_in`, a process-wide cache that cannot be cleared), so
    // every iteration after the first reuses it. A cold figure of a family
    // is one run of its binary (`time target/release/<family>`).
    for f in tetrapair::proof::registry::families() {
        g.bench_function(format!("family {} (warm: pose catalog reused)", f.name), |b| {
            b.iter(|| {
                (f.run)(
                    tetrapair::proof::Backend::Malachite,
                    tetrapair::mechanism::rotation::RotationModel::EULER_RODRIGUES,
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_fateman, bench_division, bench_det, bench_proofs);
criterion_main!(benches);
