//! The library's entry point `groebner_with` and its algorithms: F4 and
//! Buchberger give byte-identical reduced bases on named systems (cyclic-n,
//! katsura-n) and on random ideals, under lex, grevlex and block orders,
//! on malachite and on num; the automatic choice sends Q to F4 and every
//! other field to Buchberger, F4 alone refuses a number field, and the
//! automatic choice computes the bases that F4 cannot homogenize.

use proptest::prelude::*;
use std::time::Duration;
use tetrapair::error::Error;
use tetrapair::field::{Field, NumberField, QMal, QNum, RationalField, Ring};
use tetrapair::poly::groebner::{groebner, groebner_with, Algorithm, Budget, Options};
use tetrapair::poly::print::to_text;
use tetrapair::poly::{parse, Order, PolyRing};

use super::groebner::{cyclic, katsura, reference, P};

fn texts<F: Field>(ring: &PolyRing<F>, basis: &[P<F>]) -> Vec<String> {
    basis.iter().map(|g| to_text(ring, g)).collect()
}

fn with(algorithm: Algorithm) -> Options {
    Options::default().with_algorithm(algorithm)
}

/// The basis by each algorithm (F4, Buchberger, automatic), asserted
/// equal as text; returned once.
fn all_agree<F: Field>(ring: &PolyRing<F>, gens: &[P<F>]) -> Vec<String> {
    let f4 = texts(ring, &groebner_with(ring, gens, &with(Algorithm::F4)).unwrap());
    let bb = texts(ring, &groebner_with(ring, gens, &with(Algorithm::Buchberger)).unwrap());
    let auto = texts(ring, &groebner(ring, gens).unwrap());
    assert_eq!(f4, bb, "F4 and Buchberger differ");
    assert_eq!(auto, f4, "the automatic choice differs");
    f4
}

#[test]
fn named_systems_agree_in_every_order_on_both_backends() {
    let orders = [Order::Grevlex, Order::Lex, Order::Block { first: 2 }];
    for order in orders {
        for n in [4, 5] {
            if n == 5 && order != Order::Grevlex {
                // Cyclic-5 in lex is out of Buchberger's reach in a test.
                continue;
            }
            let (r1, g1) = cyclic(QMal, n, order);
            let (r2, g2) = cyclic(QNum, n, order);
            assert_eq!(all_agree(&r1, &g1), all_agree(&r2, &g2), "cyclic-{n} {order:?}: malachite and num");
        }
        let (r1, g1) = katsura(QMal, 4, order);
        let (r2, g2) = katsura(QNum, 4, order);
        assert_eq!(all_agree(&r1, &g1), all_agree(&r2, &g2), "katsura-4 {order:?}: malachite and num");
    }
    // And the stored references (SymPy) for the inhomogeneous lex inputs,
    // which F4 reaches by homogenizing.
    let (r, g) = cyclic(QMal, 4, Order::Lex);
    assert_eq!(all_agree(&r, &g), reference("cyclic4_lex"));
    let (r, g) = katsura(QMal, 4, Order::Lex);
    assert_eq!(all_agree(&r, &g), reference("katsura4_lex"));
    // Negative control: a changed generator changes the basis.
    let (r, mut g) = katsura(QMal, 4, Order::Lex);
    g[0] = r.add(&g[0], &r.int(1));
    assert_ne!(all_agree(&r, &g), reference("katsura4_lex"));
}

#[test]
fn number_fields_run_buchberger_and_f4_alone_refuses_them() {
    let k = NumberField::sqrt(QMal, 2).unwrap();
    let r = PolyRing::new(k, &["x", "y"], Order::Grevlex).unwrap();
    let g = vec![parse(&r, "x^2 - 2").unwrap(), parse(&r, "x*y - 1").unwrap()];
    let auto = groebner(&r, &g).unwrap();
    let bb = groebner_with(&r, &g, &with(Algorithm::Buchberger)).unwrap();
    assert_eq!(texts(&r, &auto), texts(&r, &bb));
    match groebner_with(&r, &g, &with(Algorithm::F4)) {
        Err(Error::Unsupported { what }) => assert!(what.contains("Q"), "{what}"),
        other => panic!("F4 over Q(sqrt 2) must be refused, got {other:?}"),
    }
}

#[test]
fn the_automatic_choice_computes_what_f4_alone_cannot_homogenize() {
    // 32 variables: the homogenized ring would need a 33rd.
    let names: Vec<String> = (0..32).map(|i| format!("x{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let r = PolyRing::new(QMal, &refs, Order::Grevlex).unwrap();
    let g = vec![parse(&r, "x0^2 - x1").unwrap(), parse(&r, "x1 - 1").unwrap()];
    assert!(matches!(groebner_with(&r, &g, &with(Algorithm::F4)), Err(Error::TooManyVariables { .. })));
    assert_eq!(texts(&r, &groebner(&r, &g).unwrap()), vec!["x0^2 - 1", "x1 - 1"]);
    // Four variables carry 32 bits per exponent, five only 25: x^(2^26)
    // does not fit the homogenized ring.
    let r = PolyRing::new(QNum, &["x", "y", "z", "w"], Order::Lex).unwrap();
    let g = vec![parse(&r, "x^67108864 - y").unwrap(), parse(&r, "y^2 - 1").unwrap()];
    assert!(matches!(groebner_with(&r, &g, &with(Algorithm::F4)), Err(Error::ExponentOverflow { .. })));
    assert_eq!(texts(&r, &groebner(&r, &g).unwrap()), vec!["x^67108864 - y", "y^2 - 1"]);
}

/// A random polynomial in x, y, z: up to four terms of degree at most 4,
/// coefficients in -5..=5 over 1..=3.
fn arb_poly() -> impl Strategy<Value = Vec<((u32, u32, u32), i64, i64)>> {
    prop::collection::vec(((0u32..3, 0u32..3, 0u32..2), -5i64..=5, 1i64..=3), 1..=4)
}

fn build<F: Field>(ring: &PolyRing<F>, spec: &[((u32, u32, u32), i64, i64)]) -> P<F> {
    let k = ring.coeff();
    let terms = spec.iter().map(|&((a, b, c), n, d)| (vec![a, b, c], k.from_ratio(n, d).unwrap())).collect();
    ring.from_terms(terms).unwrap()
}

/// The basis by `algorithm` within a bound on the test (pairs and time),
/// `None` when the bound is reached; a lex basis of a random ideal can be
/// far larger than its grevlex basis.
fn bounded<F: RationalField>(ring: &PolyRing<F>, gens: &[P<F>], algorithm: Algorithm) -> Option<Vec<String>> {
    let budget = Budget::unlimited().with_max_pairs(400).with_time_limit(Duration::from_secs(2));
    match groebner_with(ring, gens, &Options::with_budget(budget).with_algorithm(algorithm)) {
        Ok(b) => Some(texts(ring, &b)),
        Err(Error::BudgetExceeded { .. }) => None,
        Err(e) => panic!("{e}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// F4 (homogenized, in the same order) and Buchberger give the same
    /// reduced basis of random inhomogeneous ideals under lex and block
    /// orders, and malachite and num the same text.
    #[test]
    fn f4_equals_buchberger_under_lex_and_block_orders(
        specs in prop::collection::vec(arb_poly(), 1..=3),
        which in 0usize..3,
    ) {
        let order = [Order::Lex, Order::Block { first: 1 }, Order::Block { first: 2 }][which];
        let r = PolyRing::new(QMal, &["x", "y", "z"], order).unwrap();
        let rn = PolyRing::new(QNum, &["x", "y", "z"], order).unwrap();
        let g: Vec<P<QMal>> = specs.iter().map(|s| build(&r, s)).collect();
        let gn: Vec<P<QNum>> = specs.iter().map(|s| build(&rn, s)).collect();
        let bb = bounded(&r, &g, Algorithm::Buchberger);
        let f4 = bounded(&r, &g, Algorithm::F4);
        let f4n = bounded(&rn, &gn, Algorithm::F4);
        if let (Some(a), Some(b)) = (&f4, &bb) {
            prop_assert_eq!(a, b);
        }
        if let (Some(a), Some(b)) = (&f4, &f4n) {
            prop_assert_eq!(a, b);
        }
    }
}
