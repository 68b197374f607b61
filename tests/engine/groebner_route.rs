//! The library's entry point `groebner_with` and its algorithms: F4 and
//! Buchberger give byte-identical reduced bases on named systems (cyclic-n,
//! katsura-n) and on random ideals, under lex, grevlex and block orders,
//! on malachite and on num; the automatic choice sends Q in grevlex and
//! lex to F4 and block orders and every other field to Buchberger, F4
//! alone refuses a number field, a time limit stops F4 with the typed
//! error, and the automatic choice computes the bases that F4 cannot
//! homogenize.

use crate::common::strategies::{xyz_build as build, xyz_poly as arb_poly, XyzSpec};
use proptest::prelude::*;
use std::time::Duration;
use tetrapair::error::{BudgetKind, Error};
use tetrapair::field::{Field, NumberField, QMal, QNum, RationalField, Ring};
use tetrapair::poly::groebner::{groebner, groebner_with, is_reduced, normal_form, Algorithm, Budget, Options};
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

/// The basis by F4 and by the automatic choice, asserted equal as text;
/// returned once (for katsura-4 in lex, where Buchberger's coefficients
/// grow past a test's reach and the stored reference stands in for it).
fn f4_auto_agree<F: Field>(ring: &PolyRing<F>, gens: &[P<F>]) -> Vec<String> {
    let f4 = texts(ring, &groebner_with(ring, gens, &with(Algorithm::F4)).unwrap());
    let auto = texts(ring, &groebner(ring, gens).unwrap());
    assert_eq!(auto, f4, "the automatic choice differs");
    f4
}

#[test]
fn named_systems_agree_in_every_order_on_both_backends() {
    // Grevlex (F4 under the automatic choice): F4 = Buchberger, on
    // malachite and num, and the stored references (SymPy).
    for (n, file) in [(4, "cyclic4_grevlex"), (5, "cyclic5_grevlex")] {
        let (r1, g1) = cyclic(QMal, n, Order::Grevlex);
        let (r2, g2) = cyclic(QNum, n, Order::Grevlex);
        let a = all_agree(&r1, &g1);
        assert_eq!(a, all_agree(&r2, &g2), "cyclic-{n} grevlex: malachite and num");
        assert_eq!(a, reference(file));
    }
    let (r1, g1) = katsura(QMal, 4, Order::Grevlex);
    let (r2, g2) = katsura(QNum, 4, Order::Grevlex);
    let a = all_agree(&r1, &g1);
    assert_eq!(a, all_agree(&r2, &g2), "katsura-4 grevlex: malachite and num");
    assert_eq!(a, reference("katsura4_grevlex"));
    // Lex (inhomogeneous: F4 homogenizes). Cyclic-4: all three agree.
    let (r1, g1) = cyclic(QMal, 4, Order::Lex);
    let (r2, g2) = cyclic(QNum, 4, Order::Lex);
    let a = all_agree(&r1, &g1);
    assert_eq!(a, all_agree(&r2, &g2), "cyclic-4 lex: malachite and num");
    assert_eq!(a, reference("cyclic4_lex"));
    // Katsura-4 in lex: F4 and the automatic choice against the reference
    // (Buchberger alone runs past a minute here).
    let (r1, g1) = katsura(QMal, 4, Order::Lex);
    let (r2, g2) = katsura(QNum, 4, Order::Lex);
    let a = f4_auto_agree(&r1, &g1);
    assert_eq!(a, f4_auto_agree(&r2, &g2), "katsura-4 lex: malachite and num");
    assert_eq!(a, reference("katsura4_lex"));
    // Block orders (Buchberger under the automatic choice): F4 agrees.
    for first in [1, 2] {
        let order = Order::Block { first };
        let (r1, g1) = cyclic(QMal, 4, order);
        let (r2, g2) = cyclic(QNum, 4, order);
        assert_eq!(all_agree(&r1, &g1), all_agree(&r2, &g2), "cyclic-4 {order:?}: malachite and num");
    }
    // Negative control: a changed generator changes the basis.
    let (r, mut g) = katsura(QMal, 4, Order::Lex);
    g[0] = r.add(&g[0], &r.int(1));
    assert_ne!(f4_auto_agree(&r, &g), reference("katsura4_lex"));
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

/// A ring and generators in it.
type Ideal<F> = (PolyRing<F>, Vec<P<F>>);

/// The generators of `specs` in Q[x, y, z] under the order `which` (lex,
/// block 1 | 2, block 2 | 1), on malachite and on num.
fn on_both_backends(specs: &[XyzSpec], which: usize) -> (Ideal<QMal>, Ideal<QNum>) {
    let order = [Order::Lex, Order::Block { first: 1 }, Order::Block { first: 2 }][which];
    let r = PolyRing::new(QMal, &["x", "y", "z"], order).unwrap();
    let rn = PolyRing::new(QNum, &["x", "y", "z"], order).unwrap();
    let g = specs.iter().map(|s| build(&r, s)).collect();
    let gn = specs.iter().map(|s| build(&rn, s)).collect();
    ((r, g), (rn, gn))
}

/// The basis by `algorithm` within a bound on the test (pairs and
/// terms: deterministic), `None` when the bound is reached; a lex basis of
/// a random ideal can be far larger than its grevlex basis.
fn bounded<F: RationalField>(ring: &PolyRing<F>, gens: &[P<F>], algorithm: Algorithm) -> Option<Vec<String>> {
    let budget = Budget::unlimited().with_max_pairs(200).with_max_terms(400);
    match groebner_with(ring, gens, &Options::with_budget(budget).with_algorithm(algorithm)) {
        Ok(b) => Some(texts(ring, &b)),
        Err(Error::BudgetExceeded { .. }) => None,
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn a_time_limit_stops_f4_with_the_typed_error() {
    // Cyclic-6 takes F4 far longer than a millisecond; with a limit of
    // zero the first clock reading stops it.
    let (r, g) = tetrapair::poly::groebner::systems::cyclic(QMal, 6, Order::Grevlex).unwrap();
    for algorithm in [Algorithm::F4, Algorithm::Auto, Algorithm::Buchberger] {
        let opts = Options::with_budget(Budget::unlimited().with_time_limit(Duration::ZERO)).with_algorithm(algorithm);
        match groebner_with(&r, &g, &opts) {
            Err(Error::BudgetExceeded { what: BudgetKind::Time, limit: 0 }) => {}
            other => panic!("{algorithm:?}: expected the time budget error, got {other:?}"),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// F4 (homogenized, in the same order), Buchberger and the automatic
    /// choice give the same reduced basis of random inhomogeneous ideals of
    /// two generators under lex and block orders, and malachite and num
    /// the same text. (Three generators in three variables often give
    /// Buchberger a lex basis whose coefficients take it minutes; F4 alone
    /// is compared on those below.)
    #[test]
    fn f4_equals_buchberger_under_lex_and_block_orders(
        specs in prop::collection::vec(arb_poly(), 1..=2),
        which in 0usize..3,
    ) {
        let ((r, g), (rn, gn)) = on_both_backends(&specs, which);
        let bb = bounded(&r, &g, Algorithm::Buchberger);
        let f4 = bounded(&r, &g, Algorithm::F4);
        let f4n = bounded(&rn, &gn, Algorithm::F4);
        let auto = bounded(&r, &g, Algorithm::Auto);
        if let (Some(a), Some(b)) = (&f4, &bb) {
            prop_assert_eq!(a, b);
        }
        if let (Some(a), Some(b)) = (&f4, &auto) {
            prop_assert_eq!(a, b);
        }
        if let (Some(a), Some(b)) = (&f4, &f4n) {
            prop_assert_eq!(a, b);
        }
    }

    /// F4 on three random generators under lex and block orders: a
    /// reduced basis containing the inputs, the same text on malachite and
    /// num.
    #[test]
    fn f4_on_three_generators_agrees_on_both_backends(
        specs in prop::collection::vec(arb_poly(), 3..=3),
        which in 0usize..3,
    ) {
        let ((r, g), (rn, gn)) = on_both_backends(&specs, which);
        let b = groebner_with(&r, &g, &with(Algorithm::F4)).unwrap();
        let bn = groebner_with(&rn, &gn, &with(Algorithm::F4)).unwrap();
        prop_assert!(is_reduced(&r, &b));
        for f in &g {
            prop_assert!(normal_form(&r, f, &b).unwrap().is_zero());
        }
        prop_assert_eq!(texts(&r, &b), texts(&rn, &bn));
    }
}
