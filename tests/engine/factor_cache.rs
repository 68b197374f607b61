//! Factorisation with known factors ([`FactorCache`], [`factor_with_hints`])
//! and the squarefree splitting of repeated factors: the same
//! factorisation as [`factor`] without hints (on the 15 uncancelled minors,
//! on known answers with repeated factors, on random products), on both
//! rational backends; a wrong base factorisation is rejected.

use crate::common::minors_cases;
use proptest::prelude::*;
use tetrapair::error::Error;
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::poly::factor::{factor, factor_with_hints, squarefree, FactorCache, Factorization};
use tetrapair::poly::{parse, Order, PolyRing};

fn ring<Q: RationalField>(k: Q) -> PolyRing<Q> {
    PolyRing::new(k, &["w", "x", "y", "z"], Order::Grevlex).unwrap()
}

/// Polynomials with repeated factors of several multiplicities, their
/// factorisation into irreducibles (canonical text).
const REPEATED: [(&str, &str); 5] = [
    (
        "(w^2 + x^2 + y^2 + z^2)^5*(x^2 - w*y + w*z - y*z)*(y + z)*x*y*z",
        "1 * (x) * (x^2 - w*y + w*z - y*z) * (y) * (y + z) * (z) * (w^2 + x^2 + y^2 + z^2)^5",
    ),
    ("-(x^2 + y^2 + 1)^3*(x - y)^2*(x + y + z)/4", "-1/4 * (x + y + z) * (x - y)^2 * (x^2 + y^2 + 1)^3"),
    ("(w*x - y*z + 2)^4*(w - 3)^4", "1 * (w - 3)^4 * (w*x - y*z + 2)^4"),
    ("(x*y - z)^2*(x*y + z)^2*(x^2 + 1)", "1 * (x^2 + 1) * (x*y + z)^2 * (x*y - z)^2"),
    ("(y*x^2 + x + y)^3*(z*x + 1)^2", "1 * (x*z + 1)^2 * (x^2*y + x + y)^3"),
];

#[test]
fn repeated_factors_are_split() {
    fn check<Q: RationalField>(k: Q) {
        let r = ring(k);
        for (s, want) in REPEATED {
            let p = parse(&r, s).unwrap();
            let f = factor(&r, &p).unwrap();
            assert!(f.irreducible);
            assert_eq!(f.expand(&r), p, "{s}");
            assert_eq!(f.to_text(&r), want, "{s}");
            // The squarefree decomposition groups the same factors by
            // multiplicity.
            let sq = squarefree(&r, &p).unwrap();
            for e in 1..=5 {
                let a = f.factors.iter().filter(|(_, m)| *m == e).fold(r.one(), |acc, (g, _)| r.mul(&acc, g));
                let b = sq.factors.iter().filter(|(_, m)| *m == e).fold(r.one(), |acc, (g, _)| r.mul(&acc, g));
                assert_eq!(r.primitive_part(&a), r.primitive_part(&b), "{s}, multiplicity {e}");
            }
        }
    }
    check(QMal);
    check(QNum);
}

#[test]
fn hints_give_the_same_factorisation() {
    let r = ring(QMal);
    let hints = ["w^2 + x^2 + y^2 + z^2", "(x^2 - w*y + w*z - y*z)*(x + 1)", "x*y", "3", "0", "w + x + y + z + 1"];
    let hints: Vec<_> = hints.iter().map(|h| parse(&r, h).unwrap()).collect();
    for (s, _) in REPEATED {
        let p = parse(&r, s).unwrap();
        let cold = factor(&r, &p).unwrap();
        assert_eq!(factor_with_hints(&r, &p, &hints).unwrap(), cold, "{s}");
        assert_eq!(factor_with_hints(&r, &p, &[]).unwrap(), cold, "{s}");
    }
}

#[test]
fn the_uncancelled_minors_with_one_cache() {
    fn check<Q: RationalField>(k: Q) {
        let (r, ms) = minors_cases::uncancelled_minors(k);
        let mut cache = FactorCache::new();
        for m in &ms {
            let warm = cache.factor(&r, m).unwrap();
            assert_eq!(warm, factor(&r, m).unwrap());
            assert!(warm.irreducible);
            assert_eq!(&warm.expand(&r), m);
        }
        // n2, x, y, z and the linear and quadratic factors are known.
        let n2 = parse(&r, "w^2 + x^2 + y^2 + z^2").unwrap();
        assert!(cache.known().contains(&n2));
        assert!(cache.known().len() >= 5);
    }
    check(QMal);
    check(QNum);
}

/// Negative controls: a base factorisation that does not multiply back is
/// rejected with the polynomial as the counterexample; one that is only
/// squarefree leaves the result uncertified and teaches the cache nothing.
#[test]
fn a_wrong_base_is_rejected() {
    let r = ring(QMal);
    let k = r.coeff();
    let p = parse(&r, "(x^2 - 1)^2*(x + 2)").unwrap();
    let wrong = |_: &PolyRing<QMal>, _: &tetrapair::poly::Poly<_>| {
        Ok(Factorization { content: k.one(), factors: vec![(parse(&r, "x + 3").unwrap(), 1)], irreducible: true })
    };
    let mut cache = FactorCache::new();
    match cache.factor_by(&r, &p, wrong) {
        Err(Error::FactorCheck { poly }) => assert_eq!(poly, r.fmt_elem(&p)),
        other => panic!("a wrong factorisation passed: {other:?}"),
    }
    assert_eq!(factor(&r, &parse(&r, "0").unwrap()), cache.factor(&r, &parse(&r, "0").unwrap()));
    let only_sqf = cache.factor_by(&r, &p, squarefree).unwrap();
    assert!(!only_sqf.irreducible);
    assert_eq!(only_sqf.expand(&r), p);
    assert!(cache.known().iter().all(|g| *g != parse(&r, "x^2 - 1").unwrap()));
    // The reducible x^2 - 1 was not learned: the cache still splits it.
    let f = cache.factor(&r, &p).unwrap();
    assert_eq!(f.to_text(&r), "1 * (x + 2) * (x + 1)^2 * (x - 1)^2");
}

/// An irreducible of a few kinds: a linear form, a quadratic in one
/// variable without real roots, `x^2 + y^2 + z^2 + c` (c > 0), or
/// `w x - y z + c` (a quadric of rank 4).
fn irreducible_text(kind: u8, a: [i64; 4]) -> String {
    let vars = ["w", "x", "y", "z"];
    match kind % 4 {
        0 => format!("{} + ({})*w + ({})*y + {}*x", a[0], a[1], a[2], 1 + a[3].abs()),
        1 => {
            let v = vars[(a[0].unsigned_abs() % 4) as usize];
            format!("{v}^2 + ({})*{v} + {}", a[1], a[1] * a[1] / 4 + 1 + a[2].abs())
        }
        2 => format!("x^2 + y^2 + z^2 + {}", 1 + a[3].abs()),
        _ => format!("w*x - y*z + ({})", a[0]),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Products of random irreducibles with multiplicities up to 4 factor
    /// back (cold and through one cache shared by the sequence, the same
    /// result) and multiply back.
    #[test]
    fn products_factor_back_with_and_without_the_cache(
        seq in proptest::collection::vec(
            proptest::collection::vec((0u8..4, proptest::array::uniform4(-3i64..=3), 1u32..=4), 1..=3), 1..=3),
        c in 1i64..=9,
    ) {
        let r = ring(QMal);
        let k = r.coeff();
        let mut cache = FactorCache::new();
        for parts in &seq {
            let mut p = r.constant(k.from_ratio(-c, 5).unwrap());
            for (kind, a, e) in parts {
                let g = parse(&r, &irreducible_text(*kind, *a)).unwrap();
                p = r.mul(&p, &r.pow(&g, *e as u64));
            }
            let cold = factor(&r, &p).unwrap();
            prop_assert_eq!(cold.expand(&r), p.clone());
            prop_assert!(cold.irreducible);
            let warm = cache.factor(&r, &p).unwrap();
            prop_assert_eq!(&warm, &cold);
            // Every factor generated divides p as often as generated.
            for (kind, a, _) in parts {
                let g = r.primitive_part(&parse(&r, &irreducible_text(*kind, *a)).unwrap());
                let want: u32 = parts.iter().filter(|(k2, a2, _)| {
                    r.primitive_part(&parse(&r, &irreducible_text(*k2, *a2)).unwrap()) == g
                }).map(|(_, _, e)| *e).sum();
                let got = cold.factors.iter().find(|(h, _)| *h == g).map(|(_, e)| *e);
                prop_assert_eq!(got, Some(want));
            }
        }
    }
}
