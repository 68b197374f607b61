//! The biquadratic field K = Q(√m, √n) of the singular poses
//! ([`Biquad`]), as a field of the engine: the generic law suite
//! (proptest and edge cases) on Q(√2, √3), Q(√2, √5) and Q(√3, √5) over
//! both rational backends; exact signs and comparisons against the real
//! embedding √m, √n > 0 (checked in f64 away from zero); known answers for
//! text and LaTeX; errors; malachite-vs-num agreement.

use crate::common::laws::{backends_agree, field_axioms, field_laws_on, ordered_field_laws};
use crate::common::strategies::{edge_rationals, small_coords4};
use proptest::prelude::*;
use std::cmp::Ordering;
use tetrapair::field::biquad::Elem;
use tetrapair::field::{Biquad, Field, QMal, QNum, RationalField, Ring};
use tetrapair::poly::{Order, PolyRing};

/// The three fields of the suite.
fn fields<Q: RationalField>(q: Q) -> Vec<Biquad<Q>> {
    [(2, 3), (2, 5), (3, 5)].iter().map(|&(m, n)| Biquad::new(q.clone(), m, n).unwrap()).collect()
}

/// `a + b√m + c√n + d√(mn)` from rational coordinates `(num, den)`
/// (missing ones are zero).
fn elem<Q: RationalField>(k: &Biquad<Q>, c: &[(i64, i64)]) -> Elem<Q> {
    let (m, n) = k.radicands();
    let basis =
        [k.one(), k.sqrt_int(m as u64).unwrap(), k.sqrt_int(n as u64).unwrap(), k.sqrt_int((m * n) as u64).unwrap()];
    let mut acc = k.zero();
    for (&(num, den), b) in c.iter().zip(&basis) {
        acc = k.add(&acc, &k.mul(&k.ratio(num, den), b));
    }
    acc
}

/// The same value in f64, from the coordinates.
fn approx(m: i64, n: i64, c: &[(i64, i64)]) -> f64 {
    let basis = [1.0, (m as f64).sqrt(), (n as f64).sqrt(), ((m * n) as f64).sqrt()];
    c.iter().zip(basis).map(|(&(a, b), r)| a as f64 / b as f64 * r).sum()
}

/// Edge elements: 0, ±1, ±1/2 and coordinates with hundreds of digits.
fn edge_elems<Q: RationalField>(k: &Biquad<Q>) -> Vec<Elem<Q>> {
    let q = k.q();
    let rats = edge_rationals(q);
    let (m, n) = k.radicands();
    let (sm, sn) = (k.sqrt_int(m as u64).unwrap(), k.sqrt_int(n as u64).unwrap());
    let mut out = Vec::new();
    for (i, r) in rats.iter().enumerate() {
        let r = k.from_base(r.clone());
        let s = k.from_base(rats[(i + 3) % rats.len()].clone());
        out.push(r.clone());
        out.push(k.mul(&r, &sm));
        out.push(k.add(&k.mul(&r, &k.mul(&sm, &sn)), &k.add(&s, &k.mul(&s, &sn))));
    }
    out
}

fn run_laws<Q: RationalField>(q: Q, a: &[(i64, i64)], b: &[(i64, i64)], c: &[(i64, i64)]) {
    field_laws_on(&fields(q), elem, |k, e| k.is_valid(e), (a, b, c));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn field_laws_malachite(a in small_coords4(), b in small_coords4(), c in small_coords4()) {
        run_laws(QMal, &a, &b, &c);
    }

    #[test]
    fn field_laws_num(a in small_coords4(), b in small_coords4(), c in small_coords4()) {
        run_laws(QNum, &a, &b, &c);
    }

    #[test]
    fn signs_follow_the_real_embedding(a in small_coords4(), b in small_coords4()) {
        for k in fields(QMal) {
            let (m, n) = k.radicands();
            let (x, y) = (elem(&k, &a), elem(&k, &b));
            ordered_field_laws(&k, |e| k.sign(e), |e| k.to_f64(e), (&x, approx(m, n, &a)), (&y, approx(m, n, &b)));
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
                field_axioms(&k, a, &es[(i + 1) % es.len()], &es[(i + 5) % es.len()]);
            }
        }
    }
    run(QMal);
    run(QNum);
}

#[test]
fn known_answers_text_latex_and_signs() {
    let k = Biquad::standard(QMal).unwrap();
    let (s2, s3, s6) = (k.sqrt_int(2).unwrap(), k.sqrt_int(3).unwrap(), k.sqrt_int(6).unwrap());
    assert_eq!(k.mul(&s2, &s3), s6);
    assert_eq!(k.mul(&s6, &s6), k.from_i64(6));
    // √12 = 2√3, √8 = 2√2, √0 = 0; √5 is outside.
    assert_eq!(k.sqrt_int(12), Some(k.mul(&k.from_i64(2), &s3)));
    assert_eq!(k.sqrt_int(8), Some(k.mul(&k.from_i64(2), &s2)));
    assert_eq!(k.sqrt_int(0), Some(k.zero()));
    assert_eq!(k.sqrt_int(5), None);
    let e = k.add(&k.sub(&k.mul(&k.from_i64(2), &s6), &s3), &k.ratio(1, 2));
    assert_eq!(k.fmt_elem(&e), "2*sqrt(6) - sqrt(3) + 1/2");
    assert_eq!(k.fmt_elem(&e), k.text(&e));
    assert_eq!(k.fmt_latex(&e), "2 \\sqrt{6} - \\sqrt{3} + \\frac{1}{2}");
    assert_eq!(k.fmt_elem(&k.neg(&s2)), "-sqrt(2)");
    assert_eq!(k.fmt_elem(&k.ratio(-1, 3)), "-1/3");
    assert_eq!(k.fmt_elem(&k.zero()), "0");
    assert!(k.is_atomic(&k.neg(&s2)) && !k.is_atomic(&e) && k.is_atomic(&k.zero()));
    assert!(k.is_negative_display(&k.neg(&s2)) && !k.is_negative_display(&e));
    assert_eq!(k.as_rational(&k.from_i64(4)), Some(QMal.from_i64(4)));
    assert_eq!(k.as_rational(&s2), None);
    assert_eq!(k.to_small_int(&k.from_i64(-7)), Some(-7));
    assert_eq!(k.from_decimal_str("-12"), Some(k.from_i64(-12)));
    assert_eq!(k.exact_div(&k.one(), &k.zero()), None);
    // 1/(√2 + √3) = √3 − √2.
    assert_eq!(k.inv(&k.add(&s2, &s3)).unwrap(), k.sub(&s3, &s2));
    assert_eq!(k.inv(&k.zero()), Err(tetrapair::Error::DivisionByZero));
    // Exact signs where f64 cannot tell: √2 + √3 − √(5 + 2√6) = 0 and a
    // perturbation of 10⁻³⁰ either way.
    let tiny = k.ratio(1, 1_000_000_000_000_000);
    let tiny = k.mul(&tiny, &tiny);
    let sum = k.add(&s2, &s3);
    let sq = k.mul(&sum, &sum);
    assert_eq!(sq, k.add(&k.from_i64(5), &k.mul(&k.from_i64(2), &s6)));
    assert_eq!(k.sign(&k.add(&k.sub(&s3, &s2), &k.neg(&k.inv(&sum).unwrap()))), Ordering::Equal);
    assert_eq!(k.sign(&k.add(&k.sub(&s3, &s2), &k.sub(&tiny, &k.inv(&sum).unwrap()))), Ordering::Greater);
    assert_eq!(k.sign(&k.sub(&k.sub(&s3, &s2), &k.add(&tiny, &k.inv(&sum).unwrap()))), Ordering::Less);
    assert_eq!(k.cmp(&s2, &s3), Ordering::Less);
    // 3√2 < 2√5 < √21... in Q(√2, √5): 3√2 ≈ 4.243 < 2√5 ≈ 4.472.
    let k25 = Biquad::new(QMal, 2, 5).unwrap();
    let (a, b) =
        (k25.mul(&k25.from_i64(3), &k25.sqrt_int(2).unwrap()), k25.mul(&k25.from_i64(2), &k25.sqrt_int(5).unwrap()));
    assert_eq!(k25.cmp(&a, &b), Ordering::Less);
}

#[test]
fn radicands_choose_the_field_and_errors_name_the_problem() {
    let f = Biquad::for_radicands(QMal, &[8, 27]).unwrap();
    assert_eq!(f.radicands(), (2, 3));
    assert_eq!(Biquad::for_radicands(QMal, &[5]).unwrap().radicands(), (2, 5));
    assert_eq!(Biquad::for_radicands(QMal, &[4, 1]).unwrap().radicands(), (2, 3));
    // √6 lies in Q(√2, √3); √5 with √2 and √3 does not.
    assert!(Biquad::for_radicands(QMal, &[2, 3, 6]).is_ok());
    assert!(matches!(Biquad::for_radicands(QMal, &[2, 3, 5]), Err(tetrapair::Error::Unsupported { .. })));
    for (m, n) in [(2, 2), (4, 3), (1, 3), (2, -3)] {
        assert!(matches!(Biquad::new(QMal, m, n), Err(tetrapair::Error::Unsupported { .. })), "({m}, {n})");
    }
}

#[test]
fn polynomials_over_k_print_in_radicals() {
    let k = Biquad::standard(QMal).unwrap();
    let r = PolyRing::new(k.clone(), &["x"], Order::Grevlex).unwrap();
    let s2 = k.sqrt_int(2).unwrap();
    let p = r.add(&r.scale(&r.gen(0), &s2), &r.constant(k.add(&s2, &k.one())));
    let p2 = r.mul(&p, &p);
    // (√2 x + √2 + 1)² = 2x² + (4 + 2√2) x + 3 + 2√2.
    assert_eq!(r.fmt_elem(&p2), "2*x^2 + (2*sqrt(2) + 4)*x + (2*sqrt(2) + 3)");
}
