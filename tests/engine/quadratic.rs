//! The quadratic number field Q(√d) as a coefficient domain of the one
//! decomposition procedure ([`Quadratic`], issue #23 item 2): known
//! decompositions that differ from Q's, a negative control (a wrong
//! radicand, a wrong component), and malachite against num.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::poly::groebner::decompose::{certify_prime_over, minimal_primes, minimal_primes_over, Decomposition};
use tetrapair::poly::groebner::quadratic::Quadratic;
use tetrapair::poly::groebner::Options;
use tetrapair::poly::parse::parse;
use tetrapair::poly::PolyRing;

/// The ring Q[x, y, z, s] (s = √d last) and a polynomial parsed in it.
fn ring<Q: RationalField>(q: Q, d: i64) -> (Quadratic, PolyRing<Q>) {
    let k = Quadratic::new(d).unwrap();
    let r = k.ring(q, &["x", "y", "z"], "s").unwrap();
    (k, r)
}

/// The minimal primes over Q(√d) of the ideal of `gens`, as texts.
fn primes_over<Q: RationalField>(q: Q, d: i64, gens: &[&str]) -> (Vec<String>, bool) {
    let (k, r) = ring(q, d);
    let gens: Vec<_> = gens.iter().map(|g| parse(&r, g).unwrap()).collect();
    let dec: Decomposition<Q::Elem> = tetrapair::mechanism::manifold::with_factorer(|f| {
        minimal_primes_over(&k, &r, &gens, f, &Options::default(), &mut Vec::new())
    })
    .unwrap();
    (dec.primes.iter().map(|p| format!("{} dim {}", p.to_text(&r), p.dimension)).collect(), dec.certified())
}

/// x² − 2y² is prime over Q but splits over Q(√2) into x ∓ √2·y; over
/// Q(√3) it stays prime.
#[test]
fn x2_minus_2y2_splits_over_q_sqrt2_only() {
    let (primes, certified) = primes_over(QMal, 2, &["x^2 - 2*y^2"]);
    assert_eq!(primes, ["[x + y*s, s^2 - 2] dim 2", "[x - y*s, s^2 - 2] dim 2"], "{primes:?}");
    assert!(certified);
    let (primes, certified) = primes_over(QMal, 3, &["x^2 - 2*y^2"]);
    assert_eq!(primes, ["[x^2 - 2*y^2, s^2 - 3] dim 2"], "{primes:?}");
    assert!(certified, "x^2 - 2y^2 is irreducible over Q(sqrt3), by its norm");
    // Over Q, one prime.
    let r = PolyRing::new(QMal, &["x", "y"], tetrapair::poly::Order::Grevlex).unwrap();
    let g = parse(&r, "x^2 - 2*y^2").unwrap();
    let dec =
        tetrapair::mechanism::manifold::with_factorer(|f| minimal_primes(&r, &[g], f, &Options::default())).unwrap();
    assert_eq!(dec.primes.len(), 1);
}

/// x² + y² stays prime over Q(√2) (it splits only over Q(i)), and so does
/// the conic x² + y² − 2z²... which is x² + y² − (√2·z)²: irreducible (rank 3).
#[test]
fn sums_of_squares_stay_prime_over_q_sqrt2() {
    let (primes, certified) = primes_over(QMal, 2, &["x^2 + y^2"]);
    assert_eq!(primes, ["[x^2 + y^2, s^2 - 2] dim 2"], "{primes:?}");
    assert!(certified);
    let (primes, _) = primes_over(QMal, -1, &["x^2 + y^2"]);
    assert_eq!(primes.len(), 2, "x^2 + y^2 = (x - i*y)(x + i*y) over Q(i): {primes:?}");
    let (primes, certified) = primes_over(QMal, 2, &["x^2 + y^2 - 2*z^2"]);
    assert_eq!(primes.len(), 1, "{primes:?}");
    assert!(certified);
}

/// A system: two quadrics whose intersection splits over Q(√2) but not
/// over Q (x² = 2y², z = x): the lines y = ±z/√2, x = z.
#[test]
fn a_system_splits_over_the_field() {
    let (primes, certified) = primes_over(QMal, 2, &["x^2 - 2*y^2", "z - x"]);
    assert_eq!(primes, ["[x - z, y + 1/2*z*s, s^2 - 2] dim 1", "[x - z, y - 1/2*z*s, s^2 - 2] dim 1"], "{primes:?}");
    assert!(certified);
}

/// Negative controls: a radicand that is not squarefree (or 0, 1) is
/// refused; a product of two conjugate lines is not certified prime over
/// Q(√2) (the check fails), though it is over Q.
#[test]
fn negative_controls_are_rejected() {
    for d in [0, 1, 4, 8, -9] {
        assert!(Quadratic::new(d).is_err(), "d = {d} accepted");
    }
    let (k, r) = ring(QMal, 2);
    let wrong = [parse(&r, "x^2 - 2*y^2").unwrap(), k.relation(&r)];
    let ok = tetrapair::mechanism::manifold::with_factorer(|f| certify_prime_over(&k, &r, &wrong, f)).unwrap();
    assert!(!ok, "the ideal (x^2 - 2y^2) is not prime over Q(sqrt2) and must not be certified");
    // Two quadrics c·u² − f with a square product over K: not certified.
    let two = [parse(&r, "x^2 - y^2 - z^2").unwrap(), parse(&r, "y^2 - 2*z^2").unwrap(), k.relation(&r)];
    let basis = tetrapair::poly::groebner::groebner(&r, &two).unwrap();
    let ok = tetrapair::mechanism::manifold::with_factorer(|f| certify_prime_over(&k, &r, &basis, f)).unwrap();
    assert!(
        !ok,
        "y^2 - 2z^2 splits over Q(sqrt2): {}",
        basis.iter().map(|g| r.fmt_elem(g)).collect::<Vec<_>>().join(", ")
    );
}

/// malachite and num give the same decompositions, to the byte.
#[test]
fn backends_agree_over_q_sqrt2() {
    for gens in [&["x^2 - 2*y^2"][..], &["x^2 - 2*y^2", "z - x"], &["x^2 + y^2 - 2*z^2", "x*y - z^2"]] {
        assert_eq!(primes_over(QMal, 2, gens), primes_over(QNum, 2, gens), "{gens:?}");
    }
}
