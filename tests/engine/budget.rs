//! The engine's one budget meter, through the public budgets of the
//! factoriser ([`FactorBudget`]) and of the Gröbner bases ([`Budget`]):
//! a limit of `n` allows exactly `n` (terms, degree, basis elements,
//! critical pairs, recombination subsets) and trips at `n + 1`, with the
//! limit in the error. The inputs are chosen so that the counts are known.

use std::time::Duration;
use tetrapair::error::{BudgetKind, Error};
use tetrapair::field::QMal;
use tetrapair::poly::factor::{factor, factor_with, FactorBudget};
use tetrapair::poly::groebner::{groebner_with, Algorithm, Budget, Options};
use tetrapair::poly::{parse, Order, PolyRing};

fn exceeded(what: BudgetKind, limit: u64) -> Error {
    Error::BudgetExceeded { what, limit }
}

/// Terms and degree are checked on the input of [`factor_with`]: a
/// univariate input of three terms and degree 4 (whose factors need no
/// multivariate lifting, where more terms are counted) passes a limit of
/// 3 terms and degree 4, and trips at 2 and 3.
#[test]
fn factor_terms_and_degree_trip_just_past_their_values() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let p = parse(&r, "x^4 - 5*x^2 + 6").unwrap();
    let ok = factor(&r, &p).unwrap();
    let run = |b: FactorBudget| factor_with(&r, &p, &b);
    assert_eq!(run(FactorBudget { terms: Some(3), ..Default::default() }).unwrap(), ok);
    assert_eq!(run(FactorBudget { terms: Some(2), ..Default::default() }), Err(exceeded(BudgetKind::Terms, 2)));
    assert_eq!(run(FactorBudget { degree: Some(4), ..Default::default() }).unwrap(), ok);
    assert_eq!(run(FactorBudget { degree: Some(3), ..Default::default() }), Err(exceeded(BudgetKind::Degree, 3)));
    // A time limit of zero has passed before the first step; none is no limit.
    assert_eq!(run(FactorBudget { time_ms: Some(0), ..Default::default() }), Err(exceeded(BudgetKind::Time, 0)));
    assert_eq!(run(FactorBudget::default()).unwrap(), ok);
}

/// Recombination subsets: the least limit that lets the factorisation
/// through is some `n ≥ 1` (the input's image factors must be recombined),
/// and `n − 1` trips with its own value in the error.
#[test]
fn factor_subsets_trip_just_below_the_count_needed() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    // Irreducible, but reducible modulo every prime (Swinnerton-Dyer).
    let p = parse(&r, "x^4 - 10*x^2 + 1").unwrap();
    let run = |n: u64| factor_with(&r, &p, &FactorBudget { subsets: Some(n), ..Default::default() });
    let n = (0..64).find(|&n| run(n).is_ok()).expect("a limit below 64 suffices");
    assert!(n >= 1, "recombination tries at least one subset");
    assert_eq!(run(n).unwrap(), factor(&r, &p).unwrap());
    assert_eq!(run(n - 1), Err(exceeded(BudgetKind::Subsets, n - 1)));
}

/// Buchberger on inputs with known counts: x and y (coprime leading
/// monomials: their pair is discarded by the product criterion, no pair is
/// reduced) end in a basis of two; x² and xy have one pair, reduced to
/// zero. A limit of exactly the count passes, one less trips.
#[test]
fn groebner_basis_and_pairs_trip_just_past_their_values() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let run = |gens: &[&str], b: Budget| {
        let g: Vec<_> = gens.iter().map(|s| parse(&r, s).unwrap()).collect();
        groebner_with(&r, &g, &Options::with_budget(b).with_algorithm(Algorithm::Buchberger))
    };
    let xy = ["x", "y"];
    assert_eq!(run(&xy, Budget::unlimited().with_max_basis(2).with_max_pairs(0)).unwrap().len(), 2);
    assert_eq!(run(&xy, Budget::unlimited().with_max_basis(1)), Err(exceeded(BudgetKind::BasisSize, 1)));
    let monos = ["x^2", "x*y"];
    assert_eq!(run(&monos, Budget::unlimited().with_max_pairs(1).with_max_basis(2)).unwrap().len(), 2);
    assert_eq!(run(&monos, Budget::unlimited().with_max_pairs(0)), Err(exceeded(BudgetKind::Pairs, 0)));
    assert_eq!(run(&monos, Budget::unlimited().with_time_limit(Duration::ZERO)), Err(exceeded(BudgetKind::Time, 0)));
}
