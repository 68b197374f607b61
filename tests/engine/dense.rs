//! Dense univariate polynomials and real roots: known answers, laws
//! (proptest), and malachite-vs-num agreement.

use proptest::prelude::*;
use std::cmp::Ordering;
use tetrapair::field::real::{real_roots, RealAlg};
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::poly::dense::{self, Irreducibility};
use tetrapair::Error;

fn p<Q: RationalField>(q: &Q, c: &[i64]) -> Vec<Q::Elem> {
    dense::from_i64s(q, c)
}

fn txt<Q: RationalField>(q: &Q, a: &[Q::Elem]) -> String {
    dense::to_text(q, a, "t")
}

fn rat<Q: RationalField>(q: &Q, n: i64, d: i64) -> Q::Elem {
    q.from_ratio(n, d).unwrap()
}

#[test]
fn text_known_answers() {
    let q = QMal;
    assert_eq!(txt(&q, &p(&q, &[1, 0, -10, 0, 1])), "t^4 - 10*t^2 + 1");
    assert_eq!(txt(&q, &p(&q, &[])), "0");
    assert_eq!(txt(&q, &p(&q, &[-5])), "-5");
    assert_eq!(txt(&q, &[rat(&q, 1, 2), rat(&q, -3, 2)]), "-3/2*t + 1/2");
    assert_eq!(txt(&q, &p(&q, &[0, -1, 1])), "t^2 - t");
    assert_eq!(dense::to_text(&q, &p(&q, &[2, 1]), "x"), "x + 2");
    assert!(dense::is_valid(&q, &p(&q, &[1, 0, 0])));
}

#[test]
fn arithmetic_known_answers() {
    let q = QMal;
    let a = p(&q, &[1, 1]); // t + 1
    let b = p(&q, &[-1, 1]); // t - 1
    assert_eq!(txt(&q, &dense::mul(&q, &a, &b)), "t^2 - 1");
    assert_eq!(txt(&q, &dense::add(&q, &a, &b)), "2*t");
    assert_eq!(txt(&q, &dense::sub(&q, &a, &a)), "0");
    let (quo, rem) = dense::div_rem(&q, &p(&q, &[1, 0, 0, 1]), &p(&q, &[0, 2])).unwrap();
    assert_eq!((txt(&q, &quo), txt(&q, &rem)), ("1/2*t^2".to_string(), "1".to_string()));
    assert_eq!(dense::div_rem(&q, &a, &[]), Err(Error::DivisionByZero));
    assert_eq!(dense::exact_div(&q, &p(&q, &[-1, 0, 1]), &a), Some(b.clone()));
    assert_eq!(dense::exact_div(&q, &p(&q, &[1, 0, 1]), &a), None);
    let g = dense::gcd(&q, &p(&q, &[-2, 0, 2]), &p(&q, &[3, 6, 3]));
    assert_eq!(txt(&q, &g), "t + 1");
    assert_eq!(txt(&q, &dense::derivative(&q, &p(&q, &[7, 1, 0, 4]))), "12*t^2 + 1");
    assert_eq!(q.to_small_int(&dense::eval(&q, &p(&q, &[1, 0, -10, 0, 1]), &q.from_i64(3))), Some(-8));
    // (t - 1)^2 (t + 2)^3 has squarefree part t^2 + t - 2.
    let f = dense::mul(&q, &dense::mul(&q, &b, &b), &dense::mul(&q, &p(&q, &[2, 1]), &p(&q, &[4, 4, 1])));
    assert_eq!(txt(&q, &dense::squarefree_part(&q, &f)), "t^2 + t - 2");
    assert_eq!(txt(&q, &dense::shift(&q, &p(&q, &[0, 0, 1]), &q.from_i64(1))), "t^2 + 2*t + 1");
}

#[test]
fn ext_gcd_bezout() {
    let q = QMal;
    let a = p(&q, &[1, 2, 3, 4]);
    let b = p(&q, &[-2, 0, 1]);
    let (g, s, t) = dense::ext_gcd(&q, &a, &b);
    assert_eq!(txt(&q, &g), "1");
    assert_eq!(dense::add(&q, &dense::mul(&q, &s, &a), &dense::mul(&q, &t, &b)), g);
}

#[test]
fn sturm_counts_known_answers() {
    let q = QMal;
    let f = p(&q, &[1, 0, -10, 0, 1]); // roots ±0.3178, ±3.1462
    let (m4, z, one, four) = (q.from_i64(-4), q.zero(), q.one(), q.from_i64(4));
    assert_eq!(dense::count_real_roots(&q, &f, &m4, &four), 4);
    assert_eq!(dense::count_real_roots(&q, &f, &z, &four), 2);
    assert_eq!(dense::count_real_roots(&q, &f, &z, &one), 1);
    assert_eq!(dense::count_real_roots(&q, &f, &four, &m4), 0);
    // Half-open: (t - 1)(t - 2) on (1, 2] counts only 2.
    let g = p(&q, &[2, -3, 1]);
    assert_eq!(dense::count_real_roots(&q, &g, &one, &q.from_i64(2)), 1);
    assert_eq!(dense::count_real_roots(&q, &g, &z, &one), 1);
    assert_eq!(dense::count_real_roots(&q, &p(&q, &[1, 0, 1]), &m4, &four), 0);
    let b = dense::cauchy_bound(&q, &f);
    assert_eq!(q.fmt_elem(&b), "11");
}

#[test]
fn rational_roots_known_answers() {
    let q = QMal;
    // 6 t^3 - 5 t^2 - 2 t + 1 = (t - 1)(2t + 1)(3t - 1).
    let roots: Vec<String> = dense::rational_roots(&q, &p(&q, &[1, -2, -5, 6])).iter().map(|r| q.fmt_elem(r)).collect();
    assert_eq!(roots, ["-1/2", "1/3", "1"]);
    assert!(dense::rational_roots(&q, &p(&q, &[-2, 0, 1])).is_empty());
    let roots: Vec<String> = dense::rational_roots(&q, &p(&q, &[0, 0, 1])).iter().map(|r| q.fmt_elem(r)).collect();
    assert_eq!(roots, ["0"]);
    // A root with a 60-digit numerator: t - 10^60/7 times t^2 + 1.
    let big = q.from_decimal_str(&format!("1{}", "0".repeat(60))).unwrap();
    let r = q.div(&big, &q.from_i64(7)).unwrap();
    let f = dense::mul(&q, &[q.neg(&r), q.one()], &p(&q, &[1, 0, 1]));
    assert_eq!(dense::rational_roots(&q, &f), vec![r.clone()]);
    assert_eq!(dense::rational_sqrt(&q, &q.mul(&r, &r)), Some(r));
    assert_eq!(dense::rational_sqrt(&q, &q.from_i64(2)), None);
    assert_eq!(dense::rational_sqrt(&q, &rat(&q, 9, 4)), Some(rat(&q, 3, 2)));
}

fn factor_text<Q: RationalField>(q: &Q, f: &[i64]) -> Option<String> {
    match dense::irreducibility(q, &p(q, f)).unwrap() {
        Irreducibility::Irreducible => None,
        Irreducibility::Factor(g) => {
            assert!(dense::exact_div(q, &p(q, f), &g).is_some(), "factor must divide");
            let d = dense::degree(&g).unwrap();
            assert!(d >= 1 && d < f.len() - 1, "factor must be proper");
            Some(txt(q, &g))
        }
    }
}

#[test]
fn irreducibility_known_answers() {
    let q = QMal;
    assert_eq!(factor_text(&q, &[5, 3]), None);
    assert_eq!(factor_text(&q, &[-2, 0, 1]), None);
    assert_eq!(factor_text(&q, &[-4, 0, 1]).unwrap(), "t + 2");
    assert_eq!(factor_text(&q, &[-2, 0, 0, 1]), None);
    assert!(factor_text(&q, &[-8, 0, 0, 1]).is_some());
    assert_eq!(factor_text(&q, &[1, 0, -10, 0, 1]), None);
    // t^4 + 4 = (t^2 + 2t + 2)(t^2 - 2t + 2): no rational root.
    let g = factor_text(&q, &[4, 0, 0, 0, 1]).unwrap();
    assert!(g == "t^2 + 2*t + 2" || g == "t^2 - 2*t + 2", "{g}");
    assert!(factor_text(&q, &[9, 0, -10, 0, 1]).is_some());
    // (t^2 - 2)(t^2 - 3), (t^2 + 1)^2, (t^2 + t + 1)(t^2 - 3t + 5).
    assert!(factor_text(&q, &[6, 0, -5, 0, 1]).is_some());
    assert!(factor_text(&q, &[1, 0, 2, 0, 1]).is_some());
    assert!(factor_text(&q, &[5, 2, 3, -2, 1]).is_some());
    // Irreducible quartics: t^4 + 1, t^4 - 2, t^4 + t + 1, x^4 - 2x^2 - 2.
    for f in [[1, 0, 0, 0, 1], [-2, 0, 0, 0, 1], [1, 1, 0, 0, 1], [-2, 0, -2, 0, 1]] {
        assert_eq!(factor_text(&q, &f), None, "{f:?}");
    }
    // Non-monic with a shift: (2t^2 + 1)(3t^2 + t - 1).
    assert!(factor_text(&q, &[-1, 1, 1, 2, 6]).is_some());
    assert!(matches!(dense::irreducibility(&q, &p(&q, &[1, 0, 0, 0, 0, 1])), Err(Error::Unsupported { .. })));
    assert!(matches!(dense::irreducibility(&q, &p(&q, &[3])), Err(Error::Unsupported { .. })));
}

#[test]
fn real_root_isolation_known_answers() {
    let q = QMal;
    let roots = real_roots(&q, &p(&q, &[1, 0, -10, 0, 1])).unwrap();
    let approx: Vec<f64> = roots.iter().map(|r| r.to_f64()).collect();
    let want =
        [-(2f64.sqrt() + 3f64.sqrt()), 2f64.sqrt() - 3f64.sqrt(), 3f64.sqrt() - 2f64.sqrt(), 2f64.sqrt() + 3f64.sqrt()];
    for (a, b) in approx.iter().zip(want) {
        assert!((a - b).abs() < 1e-14, "{a} vs {b}");
    }
    assert!(roots.iter().all(|r| r.is_valid()));
    assert!(real_roots(&q, &p(&q, &[1, 0, 1])).unwrap().is_empty());
    assert_eq!(real_roots(&q, &[]).unwrap_err(), Error::DivisionByZero);
    // Rational roots at the first midpoint (0) and elsewhere.
    let roots = real_roots(&q, &p(&q, &[0, -1, 0, 1])).unwrap();
    assert_eq!(roots.len(), 3);
    assert!(roots[1].cmp_rational(&q.zero()) == Ordering::Equal);
    assert!(roots.windows(2).all(|w| w[0].cmp(&w[1]) == Ordering::Less));
}

#[test]
fn real_alg_construction_and_signs() {
    let q = QMal;
    let f = p(&q, &[-3, 0, 1]);
    let s3 = RealAlg::new(q, &f, q.from_i64(1), q.from_i64(2)).unwrap();
    assert!(s3.is_valid());
    assert_eq!(s3.cmp_rational(&rat(&q, 17320508, 10000000)), Ordering::Greater);
    assert_eq!(s3.cmp_rational(&rat(&q, 17320509, 10000000)), Ordering::Less);
    // sign of t^2 - 3 at √3 is zero; of t - 1 positive; of (t^2-3)(t+5) zero.
    assert_eq!(s3.sign_of(&f), Ordering::Equal);
    assert_eq!(s3.sign_of(&p(&q, &[-1, 1])), Ordering::Greater);
    assert_eq!(s3.sign_of(&dense::mul(&q, &f, &p(&q, &[5, 1]))), Ordering::Equal);
    // t^4 - 10 t^2 + 1 shares no root with t^2 - 3.
    assert_eq!(s3.sign_of(&p(&q, &[1, 0, -10, 0, 1])), Ordering::Less);
    let mut r = s3.clone();
    r.refine(&rat(&q, 1, 1 << 30)).unwrap();
    assert!(r.is_valid() && q.cmp(&r.width(), &rat(&q, 1, 1 << 30)) != Ordering::Greater);
    assert!(r.equals(&s3) && r.cmp(&s3) == Ordering::Equal);
    assert!(r.refine(&q.zero()).is_err());
    // Errors.
    let nf = |e: Error| matches!(e, Error::InvalidNumberField { .. });
    assert!(nf(RealAlg::new(q, &f, q.from_i64(2), q.from_i64(3)).unwrap_err()));
    assert!(nf(RealAlg::new(q, &f, q.from_i64(-2), q.from_i64(2)).unwrap_err()));
    assert!(nf(RealAlg::new(q, &f, q.from_i64(2), q.from_i64(1)).unwrap_err()));
    assert!(nf(RealAlg::new(q, &p(&q, &[4]), q.from_i64(1), q.from_i64(2)).unwrap_err()));
    // Endpoint roots become points.
    let g = p(&q, &[-2, 1]);
    let two = RealAlg::new(q, &g, q.from_i64(1), q.from_i64(2)).unwrap();
    assert_eq!(two.as_point(), Some(&q.from_i64(2)));
    // Comparison with a different defining polynomial: √2 < √3, √3 = root of t^4 - 9.
    let s2 = RealAlg::new(q, &p(&q, &[-2, 0, 1]), q.from_i64(1), q.from_i64(2)).unwrap();
    assert_eq!(s2.cmp(&s3), Ordering::Less);
    assert_eq!(s3.cmp(&s2), Ordering::Greater);
    let s3b = RealAlg::new(q, &p(&q, &[-9, 0, 0, 0, 1]), q.from_i64(0), q.from_i64(5)).unwrap();
    assert_eq!(s3b.cmp(&s3), Ordering::Equal);
    assert_eq!(RealAlg::from_rational(q, q.from_i64(2)).cmp(&s3), Ordering::Greater);
    assert!((s3.to_f64() - 3f64.sqrt()).abs() == 0.0);
}

/// Random integer polynomials of degree ≤ 6 with small coefficients.
fn small_poly() -> impl Strategy<Value = Vec<i64>> {
    proptest::collection::vec(-9i64..=9, 1..=7)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn isolated_roots_match_sturm_count(c in small_poly()) {
        let q = QMal;
        let f = p(&q, &c);
        prop_assume!(f.len() >= 2);
        let roots = real_roots(&q, &f).unwrap();
        let b = dense::cauchy_bound(&q, &f);
        prop_assert_eq!(roots.len(), dense::count_real_roots(&q, &f, &q.neg(&b), &b));
        for w in roots.windows(2) {
            prop_assert_eq!(w[0].cmp(&w[1]), Ordering::Less);
        }
        for r in &roots {
            prop_assert!(r.is_valid());
            prop_assert_eq!(r.sign_of(&f), Ordering::Equal);
        }
        // Every rational root is among the real roots.
        for x in dense::rational_roots(&q, &f) {
            prop_assert!(q.is_zero(&dense::eval(&q, &f, &x)));
            prop_assert_eq!(roots.iter().filter(|r| r.cmp_rational(&x) == Ordering::Equal).count(), 1);
        }
    }

    #[test]
    fn div_rem_law(a in small_poly(), b in small_poly()) {
        let q = QMal;
        let (a, b) = (p(&q, &a), p(&q, &b));
        prop_assume!(!b.is_empty());
        let (quo, rem) = dense::div_rem(&q, &a, &b).unwrap();
        prop_assert!(rem.len() < b.len());
        prop_assert_eq!(dense::add(&q, &dense::mul(&q, &quo, &b), &rem), a.clone());
        let g = dense::gcd(&q, &a, &b);
        prop_assert!(dense::exact_div(&q, &a, &g).is_some() && dense::exact_div(&q, &b, &g).is_some());
        prop_assert_eq!(dense::exact_div(&q, &dense::mul(&q, &a, &b), &b), Some(a));
    }

    #[test]
    fn product_of_two_is_reducible(a in proptest::collection::vec(-6i64..=6, 2..=3),
                                   b in proptest::collection::vec(-6i64..=6, 2..=3)) {
        let q = QMal;
        let (a, b) = (p(&q, &a), p(&q, &b));
        prop_assume!(a.len() >= 2 && b.len() >= 2);
        let f = dense::mul(&q, &a, &b);
        match dense::irreducibility(&q, &f).unwrap() {
            Irreducibility::Irreducible => prop_assert!(false, "{} reported irreducible", txt(&q, &f)),
            Irreducibility::Factor(g) => {
                prop_assert!(dense::exact_div(&q, &f, &g).is_some());
                prop_assert!(g.len() >= 2 && g.len() < f.len());
            }
        }
    }

    #[test]
    fn backends_agree(c in small_poly(), d in small_poly()) {
        let (m, n) = (QMal, QNum);
        let texts = |fm: String, fnum: String| (fm, fnum);
        let (a, b) = texts(txt(&m, &dense::gcd(&m, &p(&m, &c), &p(&m, &d))), txt(&n, &dense::gcd(&n, &p(&n, &c), &p(&n, &d))));
        prop_assert_eq!(a, b);
        let seq_m: Vec<String> = dense::sturm_sequence(&m, &p(&m, &c)).iter().map(|s| txt(&m, s)).collect();
        let seq_n: Vec<String> = dense::sturm_sequence(&n, &p(&n, &c)).iter().map(|s| txt(&n, s)).collect();
        prop_assert_eq!(seq_m, seq_n);
        let rm: Vec<String> = dense::rational_roots(&m, &p(&m, &c)).iter().map(|r| m.fmt_elem(r)).collect();
        let rn: Vec<String> = dense::rational_roots(&n, &p(&n, &c)).iter().map(|r| n.fmt_elem(r)).collect();
        prop_assert_eq!(rm, rn);
    }
}
