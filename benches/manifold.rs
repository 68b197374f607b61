//! Benchmark: the whole C03 computation in-process — the linear model, the
//! 15 factored 4×4 minors, the rank-stratified case analysis and the
//! component list (no sampling).

use criterion::{criterion_group, criterion_main, Criterion};
use tetrapair::field::QMal;
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::manifold::{components, linear_model, minors, strata, with_factorer};
use tetrapair::poly::groebner::Options;

fn c03(c: &mut Criterion) {
    let sys = constraints::derive(QMal).expect("constraints");
    c.bench_function("C03 minors + case analysis + components", |b| {
        b.iter(|| {
            let model = linear_model(QMal).expect("model");
            let fm = with_factorer(|f| minors::factored_minors(&model, f)).expect("minors");
            let ca = with_factorer(|f| strata::case_analysis(&model, f, &Options::default())).expect("cases");
            let comps = components::components(&model, &sys, &ca).expect("components");
            (fm, comps)
        })
    });
    c.bench_function("C03 factored minors only", |b| {
        let model = linear_model(QMal).expect("model");
        b.iter(|| with_factorer(|f| minors::factored_minors(&model, f)).expect("minors"))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = c03
}
criterion_main!(benches);
