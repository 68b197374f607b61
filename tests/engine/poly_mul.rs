//! Polynomial multiplication and powering: known answers, ring laws,
//! fast versus naive, malachite versus num, and the edges of the `i128`
//! fast path.

use crate::common::laws::ring_axioms;
use proptest::prelude::*;
use tetrapair::field::{Field, QMal, QNum, Ring};
use tetrapair::poly::mul::mul_naive;
use tetrapair::poly::{Order, Poly, PolyRing, ProductItem};

const ORDERS: [Order; 2] = [Order::Lex, Order::Grevlex];

/// A term: exponents in three variables and a coefficient `n / d`.
type RawTerm = ([u32; 3], i64, i64);

fn build<F: Field>(r: &PolyRing<F>, terms: &[RawTerm]) -> Poly<F::Elem> {
    let k = r.coeff();
    let ts = terms.iter().map(|(e, n, d)| (e.to_vec(), k.from_ratio(*n, *d).expect("d > 0"))).collect();
    r.from_terms(ts).expect("exponents in range")
}

fn raw_terms(max_exp: u32, len: usize, max_coeff: i64, max_den: i64) -> impl Strategy<Value = Vec<RawTerm>> {
    proptest::collection::vec(([0..=max_exp, 0..=max_exp, 0..=max_exp], -max_coeff..=max_coeff, 1..=max_den), 0..=len)
}

fn ring<F: Field>(k: F, order: Order) -> PolyRing<F> {
    PolyRing::new(k, &["x", "y", "z"], order).expect("valid variables")
}

/// `(1 + x + y + z + t)^n`, over the given field, lex.
fn fateman_terms<F: Field>(k: F, n: u64) -> usize {
    let r = PolyRing::new(k, &["x", "y", "z", "t"], Order::Lex).unwrap();
    let mut base = r.one();
    for v in ["x", "y", "z", "t"] {
        base = r.add(&base, &r.var(v).unwrap());
    }
    let p = r.pow(&base, n);
    let q = r.mul(&p, &r.add(&p, &r.one()));
    assert!(r.is_valid(&q));
    assert_eq!(q, mul_naive(&r, &p, &r.add(&p, &r.one())));
    q.nterms()
}

fn binom(n: u64, k: u64) -> u64 {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

#[test]
fn fateman_term_counts() {
    for n in 1..=6 {
        assert_eq!(fateman_terms(QMal, n), binom(2 * n + 4, 4) as usize, "malachite n = {n}");
        assert_eq!(fateman_terms(QNum, n), binom(2 * n + 4, 4) as usize, "num n = {n}");
    }
}

#[test]
fn explicit_products() {
    for order in ORDERS {
        let r = ring(QMal, order);
        let (x, y, z) = (r.var("x").unwrap(), r.var("y").unwrap(), r.var("z").unwrap());
        let diff = r.mul(&r.add(&x, &y), &r.sub(&x, &y));
        assert_eq!(r.fmt_elem(&diff), "x^2 - y^2");
        let cube = r.pow(&r.add(&x, &r.int(1)), 5);
        assert_eq!(r.fmt_elem(&cube), "x^5 + 5*x^4 + 10*x^3 + 10*x^2 + 5*x + 1");
        assert_eq!(r.pow(&x, 0), r.one());
        assert_eq!(r.pow(&r.zero(), 3), r.zero());
        assert_eq!(r.pow(&r.zero(), 0), r.one());
        let half = r.constant(QMal.from_ratio(1, 2).unwrap());
        let sq = r.pow(&r.add(&r.mul(&half, &x), &z), 2);
        assert!(r.is_valid(&sq));
        let want = r.add(
            &r.add(&r.mul(&r.constant(QMal.from_ratio(1, 4).unwrap()), &r.mul(&x, &x)), &r.mul(&x, &z)),
            &r.mul(&z, &z),
        );
        assert_eq!(sq, want);
    }
    let lex = ring(QMal, Order::Lex);
    let grl = ring(QMal, Order::Grevlex);
    let (xl, yl, zl) = (lex.var("x").unwrap(), lex.var("y").unwrap(), lex.var("z").unwrap());
    let p = lex.mul(&lex.add(&xl, &lex.mul(&yl, &yl)), &lex.add(&zl, &lex.int(1)));
    assert_eq!(lex.fmt_elem(&p), "x*z + x + y^2*z + y^2");
    let (xg, yg, zg) = (grl.var("x").unwrap(), grl.var("y").unwrap(), grl.var("z").unwrap());
    let q = grl.mul(&grl.add(&xg, &grl.mul(&yg, &yg)), &grl.add(&zg, &grl.int(1)));
    // Grevlex: among degree 2, y^2 beats x*z (smaller power of the last variable).
    assert_eq!(grl.fmt_elem(&q), "y^2*z + y^2 + x*z + x");
}

#[test]
fn pow_matches_repeated_naive_products() {
    for order in ORDERS {
        let r = ring(QMal, order);
        let (x, y) = (r.var("x").unwrap(), r.var("y").unwrap());
        let b = r.sub(&r.add(&x, &r.constant(QMal.from_ratio(-2, 3).unwrap())), &y);
        for e in [1u64, 2, 3, 7, 70] {
            let mut want = r.one();
            for _ in 0..e {
                want = mul_naive(&r, &want, &b);
            }
            assert_eq!(r.pow(&b, e), want, "e = {e}");
        }
        let mono = r.mul(&r.int(-3), &r.mul(&x, &y));
        assert_eq!(r.fmt_elem(&r.pow(&mono, 3)), "-27*x^3*y^3");
    }
    let r = ring(QMal, Order::Lex);
    let x = r.var("x").unwrap();
    assert!(r.try_pow(&x, r.max_exp() + 1).is_err());
    assert!(r.try_mul(&r.pow(&x, r.max_exp()), &x).is_err());
}

/// A polynomial whose coefficients are `big` times small integers.
fn with_big_coeffs(r: &PolyRing<QMal>, digits: usize, terms: &[RawTerm]) -> Poly<<QMal as Ring>::Elem> {
    let big = QMal.from_decimal_str(&"9".repeat(digits)).unwrap();
    r.scale(&build(r, terms), &big)
}

#[test]
fn hundreds_of_digits() {
    let r = ring(QMal, Order::Grevlex);
    let terms: Vec<RawTerm> =
        (0..30).map(|i| ([i % 4, (i / 4) % 3, i % 5], i as i64 - 15, 1 + (i % 3) as i64)).collect();
    let a = with_big_coeffs(&r, 300, &terms);
    let b = with_big_coeffs(&r, 250, &terms[5..]);
    let p = r.mul(&a, &b);
    assert!(r.is_valid(&p));
    assert_eq!(p, mul_naive(&r, &a, &b));
}

/// Coefficients near the `i128` bound: the fast path must refuse or be
/// exact.
#[test]
fn i128_boundary() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Lex).unwrap();
    let k = QMal;
    let dense = |c: i128, len: u32| -> Poly<_> {
        let ts = (0..len).map(|i| (vec![i, 0], k.from_i128(c - i as i128))).collect();
        r.from_terms(ts).unwrap()
    };
    // One coefficient of the product is a sum of `len` products near 2^124:
    // far past i128 for len = 300.
    for (c, len) in [((1i128 << 62) - 1, 300u32), ((1 << 62) - 1, 7), ((1 << 62) - 1, 8), (i64::MAX as i128, 50)] {
        let a = dense(c, len);
        let b = dense(c, len);
        assert_eq!(r.mul(&a, &b), mul_naive(&r, &a, &b), "c = {c}, len = {len}");
        let neg = r.neg(&b);
        assert_eq!(r.mul(&a, &neg), mul_naive(&r, &a, &neg), "c = {c}, len = {len}, negated");
    }
    // i64::MIN, whose absolute value is not an i64.
    let a = r.from_terms((0..80).map(|i| (vec![i, i % 3], k.from_i64(i64::MIN))).collect()).unwrap();
    assert_eq!(r.mul(&a, &a), mul_naive(&r, &a, &a));
    // A product of coefficients of exactly 2^126 summed 2 times fits; check.
    let two63 = k.from_i128(1 << 63);
    let big = r.from_terms((0..70).map(|i| (vec![i, 0], two63.clone())).collect()).unwrap();
    assert_eq!(r.mul(&big, &big), mul_naive(&r, &big, &big));
}

#[test]
fn nested_polynomial_ring_coefficients() {
    let inner = PolyRing::new(QMal, &["a"], Order::Lex).unwrap();
    let outer = PolyRing::new(inner.clone(), &["x", "y"], Order::Grevlex).unwrap();
    let a = inner.add(&inner.var("a").unwrap(), &inner.int(2));
    let ca = outer.constant(a);
    let (x, y) = (outer.var("x").unwrap(), outer.var("y").unwrap());
    let f = outer.add(&outer.pow(&outer.add(&x, &ca), 6), &outer.pow(&outer.sub(&y, &x), 5));
    let g = outer.add(&outer.pow(&outer.add(&y, &ca), 7), &x);
    assert_eq!(outer.mul(&f, &g), mul_naive(&outer, &f, &g));
}

fn check_fast_vs_naive<F: Field>(k: F, order: Order, a: &[RawTerm], b: &[RawTerm]) {
    let r = ring(k, order);
    let (pa, pb) = (build(&r, a), build(&r, b));
    let fast = r.mul(&pa, &pb);
    assert!(r.is_valid(&fast));
    assert_eq!(fast, mul_naive(&r, &pa, &pb));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn ring_laws_small(a in raw_terms(3, 5, 9, 3), b in raw_terms(3, 5, 9, 3), c in raw_terms(3, 5, 9, 3)) {
        for order in ORDERS {
            let r = ring(QMal, order);
            ring_axioms(&r, &build(&r, &a), &build(&r, &b), &build(&r, &c));
            let r = ring(QNum, order);
            ring_axioms(&r, &build(&r, &a), &build(&r, &b), &build(&r, &c));
        }
    }

    #[test]
    fn fast_equals_naive_integers(a in raw_terms(6, 60, 1000, 1), b in raw_terms(6, 60, 1000, 1)) {
        for order in ORDERS {
            check_fast_vs_naive(QMal, order, &a, &b);
            check_fast_vs_naive(QNum, order, &a, &b);
        }
    }

    #[test]
    fn fast_equals_naive_rationals(a in raw_terms(5, 40, 50, 7), b in raw_terms(5, 40, 50, 7)) {
        for order in ORDERS {
            check_fast_vs_naive(QMal, order, &a, &b);
        }
    }

    #[test]
    fn fast_equals_naive_sparse(a in raw_terms(1000, 30, i64::MAX, 1), b in raw_terms(1000, 30, 5, 1)) {
        for order in ORDERS {
            check_fast_vs_naive(QMal, order, &a, &b);
        }
    }

    #[test]
    fn backends_agree(a in raw_terms(5, 40, 1 << 40, 5), b in raw_terms(5, 40, 1 << 40, 1)) {
        for order in ORDERS {
            let rm = ring(QMal, order);
            let rn = ring(QNum, order);
            let pm = rm.mul(&build(&rm, &a), &build(&rm, &b));
            let pn = rn.mul(&build(&rn, &a), &build(&rn, &b));
            prop_assert_eq!(rm.fmt_elem(&pm), rn.fmt_elem(&pn));
            let qm = rm.pow(&build(&rm, &b), 3);
            let qn = rn.pow(&build(&rn, &b), 3);
            prop_assert_eq!(rm.fmt_elem(&qm), rn.fmt_elem(&qn));
        }
    }
}

/// `try_sum_of_products` against the sum of naive products, `c·a·b` per
/// item, on one backend and order.
fn check_sum_of_products<F: Field>(k: F, order: Order, items: &[(i64, Vec<RawTerm>, Vec<RawTerm>)]) {
    let r = ring(k, order);
    let polys: Vec<_> = items.iter().map(|(c, a, b)| (r.coeff().from_i64(*c), build(&r, a), build(&r, b))).collect();
    let refs: Vec<ProductItem<'_, F::Elem>> = polys.iter().map(|(c, a, b)| (c.clone(), a, b)).collect();
    let fast = r.try_sum_of_products(&refs).expect("small exponents");
    let naive = polys.iter().fold(Poly::zero(), |acc, (c, a, b)| r.add(&acc, &r.scale(&mul_naive(&r, a, b), c)));
    assert!(r.is_valid(&fast), "not canonical: {}", r.fmt_elem(&fast));
    assert_eq!(fast, naive, "{order:?}: {} vs {}", r.fmt_elem(&fast), r.fmt_elem(&naive));
}

#[test]
fn sum_of_products_known_answers() {
    for order in ORDERS {
        // (x + y)·(x − y) + 1·y·y − x·x = 0: the sum cancels to zero.
        let xy = vec![([1, 0, 0], 1, 1), ([0, 1, 0], 1, 1)];
        let xmy = vec![([1, 0, 0], 1, 1), ([0, 1, 0], -1, 1)];
        let y = vec![([0, 1, 0], 1, 1)];
        let x = vec![([1, 0, 0], 1, 1)];
        let items = vec![(1, xy.clone(), xmy.clone()), (1, y.clone(), y.clone()), (-1, x.clone(), x.clone())];
        check_sum_of_products(QMal, order, &items);
        let r = ring(QMal, order);
        let polys: Vec<_> =
            items.iter().map(|(c, a, b)| (r.coeff().from_i64(*c), build(&r, a), build(&r, b))).collect();
        let refs: Vec<_> = polys.iter().map(|(c, a, b)| (c.clone(), a, b)).collect();
        assert!(r.try_sum_of_products(&refs).unwrap().is_zero());
        // Coefficients near i64::MAX leave the i128 path.
        let big = vec![([2, 0, 1], i64::MAX, 1), ([0, 0, 0], i64::MIN + 1, 1)];
        check_sum_of_products(QMal, order, &[(i64::MAX, big.clone(), big.clone()), (3, big, xy)]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn sum_of_products_equals_naive(
        items in proptest::collection::vec((-50i64..=50, raw_terms(6, 12, 1000, 1), raw_terms(6, 12, 1000, 1)), 0..6),
        rational in raw_terms(3, 6, 20, 5),
    ) {
        for order in ORDERS {
            check_sum_of_products(QMal, order, &items);
            check_sum_of_products(QNum, order, &items);
            // Rational coefficients take the generic path.
            let mut with_q = items.clone();
            with_q.push((7, rational.clone(), rational.clone()));
            check_sum_of_products(QMal, order, &with_q);
        }
    }
}
