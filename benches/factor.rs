//! Criterion benchmarks of factorisation over Q: a univariate product of
//! degree 40 of seeded random factors; computing and factoring the 15
//! maximal minors of the translation system `[A | c]` (together and each
//! part alone); factoring the
//! minors of the uncancelled system (degree 16, about 200 terms each).

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;
use tetrapair::field::{QMal, Ring};
use tetrapair::matrix::{minors, Matrix};
use tetrapair::mechanism::frames::{vertex, Frame};
use tetrapair::mechanism::{constraints, rotation, translation};
use tetrapair::poly::dense;
use tetrapair::poly::factor::{factor, factor_univariate};
use tetrapair::poly::{Poly, PolyRing};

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
    let sys = constraints::derive(QMal).expect("constraints");
    let (ring, _q, rot) = rotation::general(QMal).expect("rotation");
    let rows = translation::linear_system(&sys, &ring, &rot, None).expect("rows");
    let m = Matrix::from_fn(6, 4, |i, j| if j < 3 { rows[i].a[j].clone() } else { rows[i].c.clone() });
    let ms = minors(&ring, &m, 4).expect("minors");
    (ring, ms.into_iter().map(|mi| mi.value().clone()).collect())
}

/// The 15 minors of the system before `n2` and contents are cancelled
/// (raw residual differences, as in `tests/factor_minors.rs`).
fn uncancelled_minors() -> (PolyRing<QMal>, Vec<P>) {
    let sys = constraints::derive(QMal).expect("constraints");
    let (ring, _q, rot) = rotation::general(QMal).expect("rotation");
    let base: Vec<[P; 3]> = (1..=4)
        .map(|i| {
            let v = vertex(Frame::Q, i);
            std::array::from_fn(|r| {
                (0..3).fold(Poly::zero(), |acc, c| ring.add(&acc, &ring.mul(&rot.m[r][c], &ring.int(v[c]))))
            })
        })
        .collect();
    let with_b = |k: Option<usize>| {
        let pts: [[P; 3]; 4] = std::array::from_fn(|i| {
            let mut p = base[i].clone();
            if let Some(k) = k {
                p[k] = ring.add(&p[k], &rot.n2);
            }
            p
        });
        constraints::residuals_of(&sys, &sys.coplanarity, &ring, &pts, &rot.n2, None).expect("residuals")
    };
    let r0 = with_b(None);
    let rk = [with_b(Some(0)), with_b(Some(1)), with_b(Some(2))];
    let m = Matrix::from_fn(6, 4, |i, j| if j < 3 { ring.sub(&rk[j][i], &r0[i]) } else { ring.neg(&r0[i]) });
    let ms = minors(&ring, &m, 4).expect("minors");
    (ring, ms.into_iter().map(|mi| mi.value().clone()).collect())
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
    let (ring, big) = uncancelled_minors();
    let mut g = c.benchmark_group("uncancelled");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function("minors_factor", |b| {
        b.iter(|| big.iter().map(|m| factor(&ring, m).expect("factors").factors.len()).sum::<usize>())
    });
    g.finish();
}

criterion_group!(benches, bench_univariate, bench_minors);
criterion_main!(benches);
