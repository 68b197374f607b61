//! Polynomial division: known answers, the division identity and the
//! remainder condition, exact division, heap versus naive, malachite versus
//! num, under lex and grevlex.

use proptest::prelude::*;
use tetrapair::error::Error;
use tetrapair::field::{Field, QMal, QNum, Ring};
use tetrapair::poly::div::{div_rem, div_rem_list, div_rem_list_naive, divide_exact, exact_div_naive};
use tetrapair::poly::{Order, Poly, PolyRing};

const ORDERS: [Order; 2] = [Order::Lex, Order::Grevlex];

/// A term: exponents in three variables and a coefficient `n / d`.
type RawTerm = ([u32; 3], i64, i64);

fn ring<F: Field>(k: F, order: Order) -> PolyRing<F> {
    PolyRing::new(k, &["x", "y", "z"], order).expect("valid variables")
}

fn build<F: Field>(r: &PolyRing<F>, terms: &[RawTerm]) -> Poly<F::Elem> {
    let k = r.coeff();
    let ts = terms.iter().map(|(e, n, d)| (e.to_vec(), k.from_ratio(*n, *d).expect("d > 0"))).collect();
    r.from_terms(ts).expect("exponents in range")
}

fn raw_terms(
    max_exp: u32,
    len: std::ops::RangeInclusive<usize>,
    max_coeff: i64,
) -> impl Strategy<Value = Vec<RawTerm>> {
    proptest::collection::vec(([0..=max_exp, 0..=max_exp, 0..=max_exp], -max_coeff..=max_coeff, 1..=4i64), len)
}

/// A polynomial with at least one nonzero term of positive degree.
fn nonconstant(max_exp: u32, len: usize) -> impl Strategy<Value = Vec<RawTerm>> {
    (raw_terms(max_exp, 0..=len, 20), [1..=max_exp, 0..=max_exp, 0..=max_exp], 1..=9i64).prop_map(|(mut v, e, c)| {
        v.push((e, c, 1));
        v
    })
}

fn p<F: Field>(r: &PolyRing<F>, s: &[(&[u32], i64)]) -> Poly<F::Elem> {
    r.from_terms(s.iter().map(|(e, c)| (e.to_vec(), r.coeff().from_i64(*c))).collect()).unwrap()
}

#[test]
fn known_quotients() {
    for order in ORDERS {
        let r = ring(QMal, order);
        // (x^3 - 1) / (x - 1) = x^2 + x + 1.
        let f = p(&r, &[(&[3, 0, 0], 1), (&[0, 0, 0], -1)]);
        let g = p(&r, &[(&[1, 0, 0], 1), (&[0, 0, 0], -1)]);
        let (q, rem) = div_rem(&r, &f, &g).unwrap();
        assert_eq!(r.fmt_elem(&q), "x^2 + x + 1");
        assert!(rem.is_zero());
        // (x^2 + y) / (x + 1): quotient x - 1, remainder y + 1.
        let f = p(&r, &[(&[2, 0, 0], 1), (&[0, 1, 0], 1)]);
        let g = p(&r, &[(&[1, 0, 0], 1), (&[0, 0, 0], 1)]);
        let (q, rem) = div_rem(&r, &f, &g).unwrap();
        assert_eq!(r.fmt_elem(&q), "x - 1");
        assert_eq!(r.fmt_elem(&rem), "y + 1");
        // Division by 2x: coefficients 1/2.
        let g = p(&r, &[(&[1, 0, 0], 2)]);
        let (q, rem) = div_rem(&r, &f, &g).unwrap();
        assert_eq!(r.fmt_elem(&q), "1/2*x");
        assert_eq!(r.fmt_elem(&rem), "y");
    }
    // Cox–Little–O'Shea: x^2 y + x y^2 + y^2 by [xy - 1, y^2 - 1] in lex
    // gives quotients x + y, 1 and remainder x + y + 1.
    let r = ring(QMal, Order::Lex);
    let f = p(&r, &[(&[2, 1, 0], 1), (&[1, 2, 0], 1), (&[0, 2, 0], 1)]);
    let g1 = p(&r, &[(&[1, 1, 0], 1), (&[0, 0, 0], -1)]);
    let g2 = p(&r, &[(&[0, 2, 0], 1), (&[0, 0, 0], -1)]);
    let (qs, rem) = div_rem_list(&r, &f, &[g1, g2]).unwrap();
    assert_eq!(r.fmt_elem(&qs[0]), "x + y");
    assert_eq!(r.fmt_elem(&qs[1]), "1");
    assert_eq!(r.fmt_elem(&rem), "x + y + 1");
}

#[test]
fn errors_are_typed() {
    let r = ring(QMal, Order::Grevlex);
    let x = r.var("x").unwrap();
    assert!(matches!(div_rem(&r, &x, &r.zero()), Err(Error::DivisionByZero)));
    assert!(matches!(div_rem_list(&r, &x, &[r.one(), r.zero()]), Err(Error::DivisionByZero)));
    assert!(matches!(divide_exact(&r, &x, &r.zero()), Err(Error::DivisionByZero)));
    let y = r.var("y").unwrap();
    assert!(matches!(divide_exact(&r, &x, &y), Err(Error::NotDivisible)));
    assert_eq!(r.exact_div(&r.zero(), &r.zero()), Some(r.zero()));
    assert_eq!(r.exact_div(&x, &r.zero()), None);
    assert_eq!(divide_exact(&r, &r.zero(), &y).unwrap(), r.zero());
}

#[test]
fn exact_division_of_large_products() {
    for order in ORDERS {
        let r = PolyRing::new(QMal, &["x", "y", "z", "t"], order).unwrap();
        let mut base = r.one();
        for v in ["x", "y", "z", "t"] {
            base = r.add(&base, &r.var(v).unwrap());
        }
        let a = r.pow(&base, 6);
        let b = r.add(&a, &r.one());
        let ab = r.mul(&a, &b);
        assert_eq!(r.exact_div(&ab, &b), Some(a.clone()));
        assert_eq!(r.exact_div(&ab, &a), Some(b.clone()));
        assert_eq!(r.exact_div(&r.add(&ab, &r.one()), &a), None);
        // Hundreds of digits.
        let big = r.constant(QMal.from_decimal_str(&"31".repeat(150)).unwrap());
        let a2 = r.mul(&a, &big);
        let prod = r.mul(&a2, &b);
        assert_eq!(r.exact_div(&prod, &a2), Some(b.clone()));
        assert_eq!(exact_div_naive(&r, &prod, &a2), Some(b.clone()));
    }
}

#[test]
fn integer_fast_path_edges() {
    for order in ORDERS {
        let r = ring(QMal, order);
        let k = QMal;
        // Quotient coefficients near the i64 limits, leading coefficient -1.
        let a = r.from_terms((0..40).map(|i| (vec![i, i % 3, 0], k.from_i64(i64::MAX - i as i64))).collect()).unwrap();
        let b = r.from_terms(vec![(vec![1, 1, 1], k.from_i64(-1)), (vec![0, 0, 1], k.from_i64(i64::MIN + 1))]).unwrap();
        let ab = r.mul(&a, &b);
        assert_eq!(r.exact_div(&ab, &b), Some(a.clone()));
        assert_eq!(exact_div_naive(&r, &ab, &b), Some(a.clone()));
        assert_eq!(r.exact_div(&r.add(&ab, &r.one()), &b), None);
        // (x + 1) / (2x + 2) = 1/2: integer inputs, rational quotient.
        let f = p(&r, &[(&[1, 0, 0], 1), (&[0, 0, 0], 1)]);
        let g = p(&r, &[(&[1, 0, 0], 2), (&[0, 0, 0], 2)]);
        assert_eq!(r.exact_div(&f, &g), Some(r.constant(k.from_ratio(1, 2).unwrap())));
        // Integer quotient with a big coefficient: 2^70 (x + 1) / (x + 1).
        let big = r.constant(k.from_i128(1 << 70));
        let h = r.mul(&big, &f);
        assert_eq!(r.exact_div(&h, &f), Some(big));
    }
}

/// The integer fast path of exact division refuses whenever the machine
/// integers would not hold the computation, and the bignum path then gives
/// the exact answer: (1) a product of factors with coefficients near 2^62
/// and 2^70 (coefficients near 2^132, beyond `i64`, so the fast path is
/// never entered); (2) small dividend and divisor whose partial quotient
/// coefficients grow past `i64` (1 / (x - 2^62) has no polynomial quotient:
/// the third quotient coefficient would be 2^124); (3) an exact quotient
/// with coefficients up to 3^38, inside `i64`, which the fast path keeps.
#[test]
fn integer_fast_path_refuses_on_overflow() {
    let k = QMal;
    for order in ORDERS {
        let r = ring(QMal, order);
        let big = |e: u32, d: i64| k.add(&k.from_i128(1i128 << e), &k.from_i64(d));
        let f = r
            .from_terms(vec![
                (vec![2, 1, 0], big(62, 3)),
                (vec![1, 0, 1], k.neg(&big(62, -5))),
                (vec![0, 0, 0], big(62, 11)),
            ])
            .unwrap();
        let g = r
            .from_terms(vec![
                (vec![1, 1, 1], big(70, 1)),
                (vec![0, 2, 0], k.neg(&big(70, 7))),
                (vec![0, 0, 1], big(70, -2)),
            ])
            .unwrap();
        let fg = r.mul(&f, &g);
        assert_eq!(r.exact_div(&fg, &f), Some(g.clone()));
        assert_eq!(r.exact_div(&fg, &g), Some(f.clone()));
        assert_eq!(exact_div_naive(&r, &fg, &g), Some(f.clone()));
        assert_eq!(r.exact_div(&r.add(&fg, &r.one()), &g), None);
        // Small operands, quotient coefficients beyond i64.
        let x3 = p(&r, &[(&[3, 0, 0], 1)]);
        let b = r.from_terms(vec![(vec![1, 0, 0], k.one()), (vec![0, 0, 0], k.neg(&k.from_i128(1 << 62)))]).unwrap();
        assert_eq!(r.exact_div(&x3, &b), None);
        assert_eq!(exact_div_naive(&r, &x3, &b), None);
        let x3b = r.mul(&x3, &b);
        assert_eq!(r.exact_div(&x3b, &b), Some(x3.clone()));
        // x^39 - 3^39 = (x - 3)(x^38 + 3 x^37 + … + 3^38).
        let a = p(&r, &[(&[39, 0, 0], 1), (&[0, 0, 0], -(3i64.pow(39)))]);
        let b3 = p(&r, &[(&[1, 0, 0], 1), (&[0, 0, 0], -3)]);
        let q: Vec<(Vec<u32>, _)> = (0..39).map(|i| (vec![38 - i, 0, 0], k.from_i64(3i64.pow(i)))).collect();
        assert_eq!(r.exact_div(&a, &b3), Some(r.from_terms(q).unwrap()));
    }
}

fn check_division<F: Field>(k: F, order: Order, f: &[RawTerm], gs: &[Vec<RawTerm>]) {
    let r = ring(k, order);
    let lay_f = build(&r, f);
    let gs: Vec<_> = gs.iter().map(|g| build(&r, g)).filter(|g| !g.is_zero()).collect();
    let (qs, rem) = div_rem_list(&r, &lay_f, &gs).unwrap();
    assert!(qs.iter().all(|q| r.is_valid(q)) && r.is_valid(&rem));
    // f = Σ qi gi + r.
    let mut sum = rem.clone();
    for (q, g) in qs.iter().zip(&gs) {
        sum = r.add(&sum, &r.mul(q, g));
    }
    assert_eq!(sum, lay_f, "division identity");
    // No term of r is divisible by any lm(gi).
    for (m, _) in rem.terms() {
        for g in &gs {
            let lm = r.leading_term(g).unwrap().0;
            let (em, el) = (r.exps(*m), r.exps(lm));
            assert!(em.iter().zip(&el).any(|(a, b)| a < b), "remainder term divisible by a leading monomial");
        }
    }
    // Heap division equals the naive reference.
    assert_eq!(div_rem_list_naive(&r, &lay_f, &gs).unwrap(), (qs, rem));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn division_identity(f in raw_terms(5, 0..=30, 30), g1 in nonconstant(3, 4), g2 in nonconstant(3, 4)) {
        for order in ORDERS {
            check_division(QMal, order, &f, &[g1.clone(), g2.clone()]);
            check_division(QNum, order, &f, std::slice::from_ref(&g1));
        }
    }

    #[test]
    fn exact_div_of_products(a in raw_terms(4, 0..=25, 1000), b in nonconstant(3, 12)) {
        for order in ORDERS {
            let r = ring(QMal, order);
            let (pa, pb) = (build(&r, &a), build(&r, &b));
            let ab = r.mul(&pa, &pb);
            prop_assert_eq!(r.exact_div(&ab, &pb), Some(pa.clone()));
            prop_assert_eq!(exact_div_naive(&r, &ab, &pb), Some(pa.clone()));
            // b has positive degree, so it does not divide ab + 1.
            let off = r.add(&ab, &r.one());
            prop_assert_eq!(r.exact_div(&off, &pb), None);
            prop_assert_eq!(exact_div_naive(&r, &off, &pb), None);
            prop_assert!(matches!(divide_exact(&r, &off, &pb), Err(Error::NotDivisible)));
        }
    }

    #[test]
    fn backends_agree(f in raw_terms(5, 0..=30, 1 << 40), g in nonconstant(3, 5)) {
        for order in ORDERS {
            let rm = ring(QMal, order);
            let rn = ring(QNum, order);
            let (qm, remm) = div_rem(&rm, &build(&rm, &f), &build(&rm, &g)).unwrap();
            let (qn, remn) = div_rem(&rn, &build(&rn, &f), &build(&rn, &g)).unwrap();
            prop_assert_eq!(rm.fmt_elem(&qm), rn.fmt_elem(&qn));
            prop_assert_eq!(rm.fmt_elem(&remm), rn.fmt_elem(&remn));
        }
    }
}

/// A quotient term times the divisor that would overflow the packed
/// exponents is never formed: exact division says "not divisible", division
/// with remainder reports the overflow (the remainder here really needs
/// y^3000, beyond the 10-bit exponents of a 12-variable ring).
#[test]
fn division_near_the_exponent_limit_never_corrupts_monomials() {
    use tetrapair::field::{QMal, Ring};
    use tetrapair::poly::div::{div_rem, divide_exact, exact_div_naive};
    use tetrapair::poly::{Order, PolyRing};
    let names: Vec<String> = (0..12).map(|i| format!("v{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let r = PolyRing::new(QMal, &refs, Order::Lex).unwrap();
    assert_eq!(r.max_exp(), 1023);
    let x = r.gen(0);
    let y = r.gen(1);
    let f = r.pow(&x, 3);
    let g = r.sub(&x, &r.pow(&y, 1000));
    assert_eq!(r.exact_div(&f, &g), None);
    assert_eq!(exact_div_naive(&r, &f, &g), None);
    assert!(matches!(divide_exact(&r, &f, &g), Err(tetrapair::Error::NotDivisible)));
    assert!(matches!(div_rem(&r, &f, &g), Err(tetrapair::Error::ExponentOverflow { .. })));
    // Well inside the limit the same division works.
    let g_small = r.sub(&x, &r.pow(&y, 100));
    let (q, rem) = div_rem(&r, &f, &g_small).unwrap();
    assert_eq!(r.add(&r.mul(&q, &g_small), &rem), f);
    assert_eq!(rem, r.pow(&y, 300));
}
