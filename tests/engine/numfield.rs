//! Number fields Q(α) with a real embedding: field laws (proptest) on
//! Q(√2), Q(√3), Q(√6), Q(√2 + √3) over both rational backends; known
//! answers; exact signs against f64; errors; malachite-vs-num agreement;
//! polynomials over Q(√2).

use crate::common::laws::{backends_agree, field_axioms, field_laws_on, ordered_field_laws};
use crate::common::strategies::{edge_rationals, small_coords4};
use proptest::prelude::*;
use std::cmp::Ordering;
use tetrapair::error::NumberFieldProblem;
use tetrapair::field::{Field, NumberField, QMal, QNum, RationalField, Ring};
use tetrapair::poly::dense;
use tetrapair::poly::{Order, PolyRing};
use tetrapair::Error;

fn ints<Q: RationalField>(q: &Q, c: &[i64]) -> Vec<Q::Elem> {
    dense::from_i64s(q, c)
}

/// Q(√2 + √3): f = t^4 - 10 t^2 + 1, α ≈ 3.1462 in [3, 4].
fn quartic<Q: RationalField>(q: Q) -> NumberField<Q> {
    let f = ints(&q, &[1, 0, -10, 0, 1]);
    NumberField::new(q.clone(), &f, "a", q.from_i64(3), q.from_i64(4)).unwrap()
}

/// The four fields of the law suite.
fn fields<Q: RationalField>(q: Q) -> Vec<NumberField<Q>> {
    vec![
        NumberField::sqrt(q.clone(), 2).unwrap(),
        NumberField::sqrt(q.clone(), 3).unwrap(),
        NumberField::sqrt(q.clone(), 6).unwrap(),
        quartic(q),
    ]
}

/// The element with rational coefficients `n/d` (ascending powers of α).
fn elem<Q: RationalField>(k: &NumberField<Q>, c: &[(i64, i64)]) -> Vec<Q::Elem> {
    let q = k.base();
    let coeffs: Vec<Q::Elem> = c.iter().map(|&(n, d)| q.from_ratio(n, d).unwrap()).collect();
    k.from_coeffs(&coeffs)
}

/// Edge elements: 0, ±1, ±1/2 and coefficients with hundreds of digits,
/// as constants, as multiples of α and mixed.
fn edge_elems<Q: RationalField>(k: &NumberField<Q>) -> Vec<Vec<Q::Elem>> {
    let q = k.base();
    let rats = edge_rationals(q);
    let mut out = Vec::new();
    for (i, r) in rats.iter().enumerate() {
        out.push(k.from_base(r.clone()));
        out.push(k.from_coeffs(&[q.zero(), r.clone()]));
        let s = &rats[(i + 3) % rats.len()];
        out.push(k.from_coeffs(&[s.clone(), r.clone(), s.clone(), r.clone()]));
    }
    out
}

fn run_laws<Q: RationalField>(q: Q, a: &[(i64, i64)], b: &[(i64, i64)], c: &[(i64, i64)]) {
    field_laws_on(&fields(q), elem, |k, e| k.is_valid(e), (a, b, c));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn field_laws_malachite(a in small_coords4(), b in small_coords4(), c in small_coords4()) {
        run_laws(QMal, &a, &b, &c);
    }

    #[test]
    fn field_laws_num(a in small_coords4(), b in small_coords4(), c in small_coords4()) {
        run_laws(QNum, &a, &b, &c);
    }

    #[test]
    fn signs_agree_with_f64(a in small_coords4(), b in small_coords4()) {
        for k in fields(QMal) {
            let alpha = k.to_f64(&k.gen());
            let approx = |c: &[(i64, i64)]| -> f64 {
                c.iter().enumerate().map(|(i, &(n, d))| n as f64 / d as f64 * alpha.powi(i as i32)).sum()
            };
            let (x, y) = (elem(&k, &a), elem(&k, &b));
            ordered_field_laws(&k, |e| k.sign(e), |e| k.to_f64(e), (&x, approx(&a)), (&y, approx(&b)));
            prop_assert_eq!(k.cmp(&x, &y), k.sign(&k.sub(&x, &y)));
        }
    }

    #[test]
    fn backends_print_identically(a in small_coords4(), b in small_coords4()) {
        for (m, n) in fields(QMal).iter().zip(&fields(QNum)) {
            backends_agree(
                (m, &elem(m, &a), &elem(m, &b), &|e| m.sign(e)),
                (n, &elem(n, &a), &elem(n, &b), &|e| n.sign(e)),
            );
        }
    }
}

#[test]
fn field_laws_on_edge_cases() {
    fn run<Q: RationalField>(q: Q) {
        for k in fields(q) {
            let es = edge_elems(&k);
            for (i, a) in es.iter().enumerate() {
                let b = &es[(i + 1) % es.len()];
                let c = &es[(i + 5) % es.len()];
                field_axioms(&k, a, b, c);
            }
        }
    }
    run(QMal);
    run(QNum);
}

#[test]
fn known_answers_sqrt3_signs() {
    fn run<Q: RationalField>(q: Q) {
        let k = NumberField::sqrt(q.clone(), 3).unwrap();
        let lo = k.sub(&k.gen(), &k.from_base(q.from_ratio(17320508, 10000000).unwrap()));
        let hi = k.sub(&k.gen(), &k.from_base(q.from_ratio(17320509, 10000000).unwrap()));
        assert_eq!(k.sign(&lo), Ordering::Greater);
        assert_eq!(k.sign(&hi), Ordering::Less);
        assert_eq!(k.fmt_elem(&lo), "sqrt(3) - 4330127/2500000");
        // The same signs with a refined embedding.
        let r = k.refined(&q.from_ratio(1, 1_000_000_000).unwrap()).unwrap();
        assert_eq!((r.sign(&lo), r.sign(&hi)), (Ordering::Greater, Ordering::Less));
        assert!(r.embedding().is_valid());
        assert_eq!(k.to_f64(&k.gen()), 3f64.sqrt());
    }
    run(QMal);
    run(QNum);
}

#[test]
fn known_answers_quartic() {
    let k = quartic(QMal);
    let q = QMal;
    let a = k.gen();
    let half = k.from_base(q.from_ratio(1, 2).unwrap());
    // √6 = (α² − 5)/2, √2 = (α³ − 9α)/2, √3 = (11α − α³)/2.
    let five = k.from_i64(5);
    let s6 = k.mul(&half, &k.sub(&k.pow(&a, 2), &five));
    let s2 = k.mul(&half, &k.sub(&k.pow(&a, 3), &k.mul(&k.from_i64(9), &a)));
    let s3 = k.mul(&half, &k.sub(&k.mul(&k.from_i64(11), &a), &k.pow(&a, 3)));
    assert_eq!(k.fmt_elem(&s6), "1/2*a^2 - 5/2");
    assert_eq!(k.fmt_elem(&s2), "1/2*a^3 - 9/2*a");
    assert_eq!(k.mul(&s2, &s2), k.from_i64(2));
    assert_eq!(k.mul(&s3, &s3), k.from_i64(3));
    assert_eq!(k.mul(&s6, &s6), k.from_i64(6));
    assert_eq!(k.mul(&s2, &s3), s6);
    assert_eq!(k.add(&s2, &s3), a);
    // (√2 + √3)² = 5 + 2√6.
    assert_eq!(k.pow(&a, 2), k.add(&five, &k.mul(&k.from_i64(2), &s6)));
    for (e, v) in [(&s2, 2f64.sqrt()), (&s3, 3f64.sqrt()), (&s6, 6f64.sqrt())] {
        assert_eq!(k.sign(e), Ordering::Greater);
        assert!((k.to_f64(e) - v).abs() < 1e-15);
    }
    assert_eq!(k.cmp(&s2, &s3), Ordering::Less);
    assert_eq!(k.cmp(&k.add(&s2, &s3), &k.from_ratio(31462, 10000).unwrap()), Ordering::Greater);
    assert_eq!(k.cmp(&a, &k.from_ratio(31463, 10000).unwrap()), Ordering::Less);
    assert_eq!(k.degree(), 4);
    assert_eq!(dense::to_text(&q, k.minimal_polynomial(), "t"), "t^4 - 10*t^2 + 1");
    // The other real roots as embeddings: index 0 is −(√2+√3).
    let f = ints(&q, &[1, 0, -10, 0, 1]);
    let k0 = NumberField::real_root(q, &f, 0, "b").unwrap();
    assert_eq!(k0.sign(&k0.gen()), Ordering::Less);
    assert!((k0.to_f64(&k0.gen()) + 2f64.sqrt() + 3f64.sqrt()).abs() < 1e-15);
    let k3 = NumberField::real_root(q, &f, 3, "a").unwrap();
    assert!(k3.interval().0 <= &q.from_i64(4));
    assert_eq!(k3.sign(&k3.sub(&k3.gen(), &k3.from_i64(3))), Ordering::Greater);
}

#[test]
fn known_answers_sqrt2_text_and_inverse() {
    let k = NumberField::sqrt(QMal, 2).unwrap();
    let s = k.gen();
    let one_plus = k.add(&k.one(), &s);
    let inv = k.inv(&one_plus).unwrap();
    assert_eq!(k.fmt_elem(&inv), "sqrt(2) - 1");
    assert_eq!(inv, k.sub(&s, &k.one()));
    let e = k.sub(&k.mul(&k.from_ratio(3, 2).unwrap(), &s), &k.one());
    assert_eq!(k.fmt_elem(&e), "3/2*sqrt(2) - 1");
    assert_eq!(k.fmt_latex(&e), "\\frac{3}{2} \\sqrt{2} - 1");
    assert_eq!(k.fmt_elem(&k.neg(&s)), "-sqrt(2)");
    assert_eq!(k.fmt_elem(&k.from_ratio(-1, 3).unwrap()), "-1/3");
    assert_eq!(k.fmt_elem(&k.zero()), "0");
    assert!(k.is_atomic(&k.neg(&s)) && !k.is_atomic(&e) && k.is_atomic(&k.zero()));
    assert!(k.is_negative_display(&k.neg(&s)) && !k.is_negative_display(&e));
    assert_eq!(k.to_small_int(&k.from_i64(-7)), Some(-7));
    assert_eq!(k.to_small_int(&s), None);
    assert_eq!(k.from_decimal_str("-12"), Some(k.from_i64(-12)));
    assert_eq!(k.as_rational(&k.from_i64(4)), Some(QMal.from_i64(4)));
    assert_eq!(k.exact_div(&k.one(), &k.zero()), None);
    assert_eq!(k.exact_div(&k.zero(), &k.zero()), Some(k.zero()));
    let a = quartic(QMal);
    let e = a.from_coeffs(&ints(&QMal, &[5, 0, 2]));
    let e = a.sub(&e, &a.mul(&a.from_ratio(1, 3).unwrap(), &a.gen()));
    assert_eq!(a.fmt_elem(&e), "2*a^2 - 1/3*a + 5");
    assert_eq!(a.fmt_latex(&e), "2 a^{2} - \\frac{1}{3} a + 5");
}

#[test]
fn errors() {
    let q = QMal;
    let reducible =
        |c: &[i64], lo: i64, hi: i64| match NumberField::new(q, &ints(&q, c), "a", q.from_i64(lo), q.from_i64(hi)) {
            Err(Error::Reducible { poly, factor }) => (poly, factor),
            other => panic!("expected Reducible, got {other:?}"),
        };
    assert_eq!(reducible(&[-4, 0, 1], 1, 3), ("t^2 - 4".to_string(), "t + 2".to_string()));
    let (poly, factor) = reducible(&[4, 0, 0, 0, 1], 0, 1);
    assert_eq!(poly, "t^4 + 4");
    assert!(factor == "t^2 + 2*t + 2" || factor == "t^2 - 2*t + 2", "{factor}");
    let (_, factor) = reducible(&[9, 0, -10, 0, 1], 2, 4);
    assert!(["t + 3", "t + 1", "t - 1", "t - 3"].contains(&factor.as_str()), "{factor}");
    let (_, factor) = reducible(&[6, 0, -5, 0, 1], 1, 2);
    assert!(factor == "t^2 - 2" || factor == "t^2 - 3", "{factor}");
    let problem = |r: Result<NumberField<QMal>, Error>| match r {
        Err(Error::InvalidNumberField { reason }) => reason,
        other => panic!("expected InvalidNumberField, got {other:?}"),
    };
    let f = ints(&q, &[-2, 0, 1]);
    assert_eq!(
        problem(NumberField::new(q, &f, "a", q.from_i64(2), q.from_i64(3))),
        NumberFieldProblem::NoRootInInterval
    );
    assert_eq!(
        problem(NumberField::new(q, &f, "a", q.from_i64(-2), q.from_i64(3))),
        NumberFieldProblem::RootNotIsolated
    );
    assert_eq!(
        problem(NumberField::new(q, &ints(&q, &[5]), "a", q.from_i64(0), q.from_i64(1))),
        NumberFieldProblem::DegreeTooSmall
    );
    assert_eq!(
        problem(NumberField::new(q, &[], "a", q.from_i64(0), q.from_i64(1))),
        NumberFieldProblem::DegreeTooSmall
    );
    assert_eq!(problem(NumberField::sqrt(q, -2)), NumberFieldProblem::NoRealRoot);
    assert_eq!(problem(NumberField::real_root(q, &ints(&q, &[1, 0, 0, 0, 1]), 0, "a")), NumberFieldProblem::NoRealRoot);
    assert_eq!(problem(NumberField::real_root(q, &f, 2, "a")), NumberFieldProblem::RootIndex { index: 2, count: 2 });
    assert!(matches!(NumberField::sqrt(q, 4), Err(Error::Reducible { .. })));
    assert!(matches!(NumberField::sqrt(q, 0), Err(Error::Reducible { .. })));
    assert!(matches!(NumberField::sqrt(q, 1), Err(Error::Reducible { .. })));
    let quintic = ints(&q, &[-2, 0, 0, 0, 0, 1]);
    assert!(matches!(NumberField::new(q, &quintic, "a", q.from_i64(1), q.from_i64(2)), Err(Error::Unsupported { .. })));
    let k = NumberField::sqrt(q, 2).unwrap();
    assert_eq!(k.inv(&k.zero()), Err(Error::DivisionByZero));
    assert_eq!(k.div(&k.gen(), &k.zero()), Err(Error::DivisionByZero));
    assert!(k.refined(&q.zero()).is_err());
    // A huge perfect square: (10^100 + 7)^2.
    let big = q.add(&q.from_decimal_str(&format!("1{}", "0".repeat(100))).unwrap(), &q.from_i64(7));
    let f = vec![q.neg(&q.mul(&big, &big)), q.zero(), q.one()];
    assert!(matches!(NumberField::real_root(q, &f, 1, "a"), Err(Error::Reducible { .. })));
    let f = vec![q.neg(&q.add(&q.mul(&big, &big), &q.one())), q.zero(), q.one()];
    let k = NumberField::real_root(q, &f, 1, "a").unwrap();
    assert_eq!(k.cmp(&k.gen(), &k.from_base(big.clone())), Ordering::Greater);
    assert_eq!(k.cmp(&k.gen(), &k.from_base(q.add(&big, &q.from_ratio(1, 1000).unwrap()))), Ordering::Less);
}

#[test]
fn backends_agree_on_a_long_computation() {
    fn run<Q: RationalField>(q: Q) -> Vec<String> {
        let mut out = Vec::new();
        for k in fields(q) {
            let mut x = k.add(&k.gen(), &k.from_ratio(1, 3).unwrap());
            for i in 1..12 {
                let y = k.from_coeffs(&[k.base().from_i64(i), k.base().from_ratio(-1, i + 1).unwrap(), k.base().one()]);
                x = k.add(&k.mul(&x, &y), &k.inv(&y).unwrap());
                out.push(k.fmt_elem(&x));
                out.push(format!("{:?}", k.sign(&k.sub(&x, &y))));
            }
        }
        out
    }
    assert_eq!(run(QMal), run(QNum));
}

#[test]
fn polynomials_over_sqrt2() {
    let k = NumberField::sqrt(QMal, 2).unwrap();
    let r = PolyRing::new(k.clone(), &["x", "y"], Order::Grevlex).unwrap();
    let x = r.var("x").unwrap();
    let y = r.var("y").unwrap();
    let s = r.constant(k.gen());
    let p = r.mul(&r.add(&x, &s), &r.sub(&x, &s));
    assert_eq!(r.fmt_elem(&p), "x^2 - 2");
    let p = r.pow(&r.add(&x, &r.mul(&s, &y)), 2);
    assert_eq!(r.fmt_elem(&p), "x^2 + 2*sqrt(2)*x*y + 2*y^2");
    let p = r.pow(&r.add(&r.add(&x, &s), &r.int(1)), 2);
    assert_eq!(r.fmt_elem(&p), "x^2 + (2*sqrt(2) + 2)*x + (2*sqrt(2) + 3)");
    let m = r.mul(&r.constant(k.neg(&k.gen())), &x);
    assert_eq!(r.fmt_elem(&r.sub(&m, &y)), "-sqrt(2)*x - y");
    assert_eq!(r.exact_div(&r.mul(&p, &m), &m), Some(p));
}
