//! Factorisation over Q: squarefree decomposition and full factorisation
//! into irreducibles. Known answers, certification by expansion, a second
//! irreducibility method for small factors, agreement of the two rational
//! backends, random products of known irreducibles, budgets.

use proptest::prelude::*;
use tetrapair::error::{BudgetKind, Error};
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::poly::dense::{self, Irreducibility};
use tetrapair::poly::factor::{factor, factor_univariate, factor_with, squarefree, FactorBudget};
use tetrapair::poly::{parse, Order, PolyRing};

fn sqf<Q: RationalField>(k: Q, s: &str) -> String {
    let r = PolyRing::new(k, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    let p = parse(&r, s).unwrap();
    let f = squarefree(&r, &p).unwrap();
    assert_eq!(f.expand(&r), p, "{s}");
    assert!(!f.irreducible);
    f.to_text(&r)
}

#[test]
fn squarefree_known_answers() {
    let cases = [
        ("6", "6"),
        ("2*x + 4", "2 * (x + 2)"),
        ("-(x + 1)^2*(x - 1)", "-1 * (x - 1) * (x + 1)^2"),
        ("x^2*y^3", "1 * (x)^2 * (y)^3"),
        ("(x*y - z)^3*(w + 1)^2*(x - y)/3", "1/3 * (x - y) * (w + 1)^2 * (x*y - z)^3"),
        ("(x^2 + y^2 - 1)^2*(x + y)^2", "1 * (x^3 + x^2*y + x*y^2 + y^3 - x - y)^2"),
    ];
    for (s, want) in cases {
        assert_eq!(sqf(QMal, s), want, "{s}");
        assert_eq!(sqf(QNum, s), want, "{s}");
    }
}

#[test]
fn zero_is_an_error() {
    let r = PolyRing::new(QMal, &["x"], Order::Lex).unwrap();
    let zero = parse(&r, "0").unwrap();
    assert!(squarefree(&r, &zero).is_err());
    assert_eq!(factor(&r, &zero), Err(Error::DivisionByZero));
    assert_eq!(factor_univariate(&QMal, &[]), Err(Error::DivisionByZero));
}

/// The full factorisation as text, checked: product, irreducible flag,
/// canonical factors, and a second irreducibility method (the exhaustive
/// test of `dense::irreducibility`) for every univariate factor of degree
/// at most 4.
fn fac<Q: RationalField>(k: Q, s: &str) -> String {
    let r = PolyRing::new(k.clone(), &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    let p = parse(&r, s).unwrap();
    let f = factor(&r, &p).unwrap();
    assert!(f.irreducible);
    assert_eq!(f.expand(&r), p, "{s}");
    for (g, _) in &f.factors {
        assert_eq!(&r.primitive_part(g), g, "canonical factor of {s}");
        let vars: Vec<usize> = (0..4).filter(|&i| r.degree_in(g, i).unwrap_or(0) > 0).collect();
        if vars.len() == 1 && r.degree_in(g, vars[0]).unwrap() <= 4 {
            let mut d = vec![k.zero(); r.degree_in(g, vars[0]).unwrap() as usize + 1];
            for (e, c) in r.coefficients_in(g, vars[0]) {
                d[e as usize] = r.as_constant(&c).unwrap();
            }
            assert_eq!(dense::irreducibility(&k, &d).unwrap(), Irreducibility::Irreducible, "{s}: {g:?}");
        }
    }
    f.to_text(&r)
}

#[test]
fn factor_known_answers() {
    let cases = [
        ("6", "6"),
        ("-3/4", "-3/4"),
        ("x^2*y^3", "1 * (x)^2 * (y)^3"),
        ("x^2 - 1", "1 * (x + 1) * (x - 1)"),
        ("-2*x^2 + 2", "-2 * (x + 1) * (x - 1)"),
        ("x^4 + 4", "1 * (x^2 + 2*x + 2) * (x^2 - 2*x + 2)"),
        ("x^8 - 1", "1 * (x + 1) * (x - 1) * (x^2 + 1) * (x^4 + 1)"),
        ("6*x^2 + 5*x + 1", "1 * (2*x + 1) * (3*x + 1)"),
        ("x^4 - 10*x^2 + 1", "1 * (x^4 - 10*x^2 + 1)"),
        ("x^8 - 40*x^6 + 352*x^4 - 960*x^2 + 576", "1 * (x^8 - 40*x^6 + 352*x^4 - 960*x^2 + 576)"),
        ("x^2 - y^2", "1 * (x + y) * (x - y)"),
        ("(x/2 + y/3)*(x - y)", "1/6 * (3*x + 2*y) * (x - y)"),
        ("-(x + y)*(x - y)^2", "-1 * (x + y) * (x - y)^2"),
        ("(x*y + z)*(x*z + y)*(y*z + x)", "1 * (x*y + z) * (x*z + y) * (y*z + x)"),
        ("(y*x^2 + 1)*(y^2*x + x + 3)", "1 * (x*y^2 + x + 3) * (x^2*y + 1)"),
        ("(w^2 + x^2 + y^2 + z^2)*(x^2 - w*y + w*z - y*z)", "1 * (w^2 + x^2 + y^2 + z^2) * (x^2 - w*y + w*z - y*z)"),
        ("x^4 - y^4", "1 * (x + y) * (x - y) * (x^2 + y^2)"),
        ("(x + y + z)^2*(x - y)^3*w", "1 * (w) * (x + y + z)^2 * (x - y)^3"),
        ("x^6 - y^6", "1 * (x + y) * (x - y) * (x^2 + x*y + y^2) * (x^2 - x*y + y^2)"),
    ];
    for (s, want) in cases {
        let a = fac(QMal, s);
        assert_eq!(a, fac(QNum, s), "backends differ on {s}");
        // Compare as multisets so the expected text need not guess the
        // canonical order.
        let split = |t: &str| {
            let mut v: Vec<String> = t.split(" * ").map(String::from).collect();
            v[1..].sort();
            v
        };
        assert_eq!(split(&a), split(want), "{s}");
    }
}

#[test]
fn swinnerton_dyer_negative_control() {
    // Irreducible though it splits modulo every prime ...
    assert_eq!(fac(QMal, "x^4 - 10*x^2 + 1"), "1 * (x^4 - 10*x^2 + 1)");
    // ... while a wrong constant term makes it split: the method does
    // find factors when there are some.
    assert_eq!(fac(QMal, "x^4 - 10*x^2 + 9"), "1 * (x + 1) * (x + 3) * (x - 1) * (x - 3)");
}

#[test]
fn univariate_api() {
    let q = QMal;
    // 2 (x - 1)(x^2 - 2)(x^2 - 3)^2, ascending coefficients.
    let p = [
        dense::from_i64s(&q, &[2]),
        dense::from_i64s(&q, &[-1, 1]),
        dense::from_i64s(&q, &[-2, 0, 1]),
        dense::from_i64s(&q, &[-3, 0, 1]),
        dense::from_i64s(&q, &[-3, 0, 1]),
    ]
    .iter()
    .fold(vec![q.one()], |acc, f| dense::mul(&q, &acc, f));
    let (c, fs) = factor_univariate(&q, &p).unwrap();
    assert_eq!(c, q.from_i64(2));
    let text: Vec<(String, u32)> = fs.iter().map(|(f, e)| (dense::to_text(&q, f, "t"), *e)).collect();
    let want = [("t - 1", 1), ("t^2 - 2", 1), ("t^2 - 3", 2)];
    assert_eq!(text, want.iter().map(|(s, e)| (s.to_string(), *e)).collect::<Vec<_>>());
}

#[test]
fn budgets_are_enforced() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let sd = parse(&r, "x^8 - 40*x^6 + 352*x^4 - 960*x^2 + 576").unwrap();
    let b = FactorBudget { subsets: Some(2), ..Default::default() };
    assert_eq!(factor_with(&r, &sd, &b), Err(Error::BudgetExceeded { what: BudgetKind::Subsets, limit: 2 }));
    let b = FactorBudget { degree: Some(7), ..Default::default() };
    assert_eq!(factor_with(&r, &sd, &b), Err(Error::BudgetExceeded { what: BudgetKind::Degree, limit: 7 }));
    let b = FactorBudget { terms: Some(4), ..Default::default() };
    assert_eq!(factor_with(&r, &sd, &b), Err(Error::BudgetExceeded { what: BudgetKind::Terms, limit: 4 }));
    let b = FactorBudget { time_ms: Some(0), ..Default::default() };
    let p = parse(&r, "(x^2 - y^2)*(x*y + 1)").unwrap();
    assert_eq!(factor_with(&r, &p, &b), Err(Error::BudgetExceeded { what: BudgetKind::Time, limit: 0 }));
    // A generous budget changes nothing.
    let b = FactorBudget { time_ms: Some(60_000), terms: Some(1000), degree: Some(100), subsets: Some(1000) };
    assert_eq!(factor_with(&r, &p, &b).unwrap(), factor(&r, &p).unwrap());
}

/// A random irreducible of the kinds the property test multiplies: a
/// nonconstant linear form, `v^2 + b v + c` with `b^2 < 4c`, or
/// `x^2 + y^2 + z^2 + c` with `c > 0` (a quadratic form of rank 3 plus a
/// constant cannot split into linear factors).
fn irreducible_text(kind: u8, a: [i64; 5]) -> String {
    let vars = ["w", "x", "y", "z"];
    match kind % 3 {
        0 => {
            let mut s = format!("{}", a[4]);
            for (i, v) in vars.iter().enumerate() {
                s.push_str(&format!(" + ({})*{v}", a[i]));
            }
            // Force a nonconstant form: the added coefficient is larger
            // than the one it joins, so the two never cancel.
            let i = (a[1].unsigned_abs() % 4) as usize;
            s.push_str(&format!(" + {}*{}", 1 + a[0].abs() + a[i].abs(), vars[i]));
            s
        }
        1 => {
            let v = vars[(a[0].unsigned_abs() % 4) as usize];
            let b = a[1];
            let c = b * b / 4 + 1 + a[2].abs();
            format!("{v}^2 + ({b})*{v} + {c}")
        }
        _ => format!("x^2 + y^2 + z^2 + {}", 1 + a[3].abs()),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn random_products_factor_back(
        parts in proptest::collection::vec((0u8..3, proptest::array::uniform5(-4i64..=4), 1u32..=2), 1..=4),
        c in 1i64..=30,
    ) {
        let r = PolyRing::new(QMal, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
        let k = r.coeff();
        let mut p = r.constant(k.from_ratio(c, 7).unwrap());
        let mut want: Vec<(String, u32)> = Vec::new();
        for (kind, a, e) in &parts {
            let g = r.primitive_part(&parse(&r, &irreducible_text(*kind, *a)).unwrap());
            p = r.mul(&p, &r.pow(&g, *e as u64));
            let t = r.fmt_elem(&g);
            match want.iter_mut().find(|(s, _)| *s == t) {
                Some((_, m)) => *m += e,
                None => want.push((t, *e)),
            }
        }
        let f = factor(&r, &p).unwrap();
        prop_assert_eq!(f.expand(&r), p.clone());
        let mut got: Vec<(String, u32)> = f.factors.iter().map(|(g, e)| (r.fmt_elem(g), *e)).collect();
        got.sort();
        want.sort();
        prop_assert_eq!(got, want);
        // Fast against naive: the irreducible factors grouped by
        // multiplicity multiply to the parts of Yun's decomposition with
        // multivariate gcds.
        let s = squarefree(&r, &p).unwrap();
        let max_e = f.factors.iter().map(|(_, e)| *e).max().unwrap_or(0);
        for e in 1..=max_e {
            let a = f.factors.iter().filter(|(_, m)| *m == e).fold(r.one(), |acc, (g, _)| r.mul(&acc, g));
            let b = s.factors.iter().filter(|(_, m)| *m == e).fold(r.one(), |acc, (g, _)| r.mul(&acc, g));
            prop_assert_eq!(r.primitive_part(&a), r.primitive_part(&b));
        }
        // The other backend prints the same factorisation.
        let rn = PolyRing::new(QNum, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
        let pn = parse(&rn, &r.fmt_elem(&p)).unwrap();
        prop_assert_eq!(factor(&rn, &pn).unwrap().to_text(&rn), f.to_text(&r));
    }

    #[test]
    fn linear_factors_are_the_rational_roots(
        roots in proptest::collection::vec((-20i64..=20, 1i64..=6), 1..=5),
        extra in proptest::collection::vec(-9i64..=9, 3..=7),
    ) {
        let q = QMal;
        let mut p = extra.iter().map(|&c| q.from_i64(c)).collect::<Vec<_>>();
        dense::trim(&q, &mut p);
        if p.is_empty() { p = vec![q.one()]; }
        for (n, d) in &roots {
            p = dense::mul(&q, &p, &[q.from_i64(-n), q.from_i64(*d)]);
        }
        let (c, fs) = factor_univariate(&q, &p).unwrap();
        let mut prod = vec![c];
        for (f, e) in &fs {
            for _ in 0..*e { prod = dense::mul(&q, &prod, f); }
        }
        prop_assert_eq!(&prod, &p);
        let mut from_factors: Vec<_> = fs
            .iter()
            .filter(|(f, _)| f.len() == 2)
            .map(|(f, _)| q.neg(&q.div(&f[0], &f[1]).unwrap()))
            .collect();
        from_factors.sort_by(|a, b| q.cmp(a, b));
        prop_assert_eq!(from_factors, dense::rational_roots(&q, &p));
        for (f, _) in &fs {
            if f.len() <= 5 {
                prop_assert_eq!(dense::irreducibility(&q, f).unwrap(), Irreducibility::Irreducible);
            }
        }
    }
}

#[test]
fn over_quadratic_fields() {
    use tetrapair::poly::factor::factor_over_quadratic;
    let cases: [(i64, &[i64], &str); 6] = [
        (2, &[-2, 0, 1], "1 * (x - sqrt(2)) * (x + sqrt(2))"),
        (2, &[1, 0, -10, 0, 1], "1 * (x^2 - 2*sqrt(2)*x - 1) * (x^2 + 2*sqrt(2)*x - 1)"),
        (3, &[1, 0, -10, 0, 1], "1 * (x^2 - 2*sqrt(3)*x + 1) * (x^2 + 2*sqrt(3)*x + 1)"),
        (2, &[1, 0, 0, 0, 1], "1 * (x^2 - sqrt(2)*x + 1) * (x^2 + sqrt(2)*x + 1)"),
        // Negative control: x^2 - 3 stays irreducible over Q(√2).
        (2, &[-3, 0, 1], "1 * (x^2 - 3)"),
        (5, &[-2, -4, 0, 2], "2 * (x + 1) * (x + (-1/2*sqrt(5) - 1/2)) * (x + (1/2*sqrt(5) - 1/2))"),
    ];
    for (d, p, want) in cases {
        let f = factor_over_quadratic(&QMal, d, &dense::from_i64s(&QMal, p)).unwrap();
        let g = factor_over_quadratic(&QNum, d, &dense::from_i64s(&QNum, p)).unwrap();
        assert_eq!(f.to_text("x"), g.to_text("x"));
        let mut got: Vec<&str> = f.to_text("x").leak().split(" * ").collect();
        let mut exp: Vec<&str> = want.split(" * ").collect();
        got.sort();
        exp.sort();
        assert_eq!(got, exp, "{p:?} over Q(sqrt({d}))");
    }
}

/// Yun's squarefree decomposition over Z (the univariate path of
/// [`factor_univariate`] for a non-squarefree input): a known answer with
/// three multiplicities.
#[test]
fn univariate_yun_known_answer() {
    let q = QMal;
    // (t + 1)^3 (t - 2)^2 t.
    let f = [[1, 1], [1, 1], [1, 1], [-2, 1], [-2, 1], [0, 1]]
        .iter()
        .fold(vec![q.one()], |acc, g| dense::mul(&q, &acc, &dense::from_i64s(&q, g)));
    let (c, fs) = factor_univariate(&q, &f).unwrap();
    assert_eq!(c, q.one());
    let text: Vec<(String, u32)> = fs.iter().map(|(g, e)| (dense::to_text(&q, g, "t"), *e)).collect();
    assert_eq!(text, [("t".to_string(), 1), ("t - 2".to_string(), 2), ("t + 1".to_string(), 3)]);
}

/// Yun's decomposition by Euclid's gcds over Q (the naive reference):
/// monic squarefree parts `aᵢ` with `f = c Π aᵢ^i`, the constant ones
/// included.
fn yun_over_q<Q: RationalField>(q: &Q, f: &[Q::Elem]) -> Vec<Vec<Q::Elem>> {
    let div = |a: &[Q::Elem], b: &[Q::Elem]| dense::exact_div(q, a, b).expect("a divisor");
    let df = dense::derivative(q, f);
    let g = dense::gcd(q, f, &df);
    let mut b = div(f, &g);
    let mut d = dense::sub(q, &div(&df, &g), &dense::derivative(q, &b));
    let mut out = Vec::new();
    while b.len() > 1 {
        let a = dense::gcd(q, &b, &d);
        b = div(&b, &a);
        d = dense::sub(q, &div(&d, &a), &dense::derivative(q, &b));
        out.push(dense::monic(q, &a));
    }
    out
}

/// The modular gcds over Z inside Yun's algorithm (fast) against Euclid's
/// gcds over Q (naive), on seeded random `g² a³ b`: the factors of each
/// multiplicity multiply to the naive part of that multiplicity, and the
/// num backend, on its own integers, factors the same.
#[test]
fn univariate_squarefree_parts_agree_with_euclid_over_q_on_both_backends() {
    use tetrapair::rng::SplitMix64;
    let q = QMal;
    let mut rng = SplitMix64::new(42);
    for _ in 0..30 {
        let mut rand = |n: usize| -> Vec<i64> {
            let mut v: Vec<i64> = (0..n).map(|_| (rng.next_u64() % 21) as i64 - 10).collect();
            v.push(1 + (rng.next_u64() % 3) as i64);
            v
        };
        let (g, a, b) = (rand(3), rand(4), rand(5));
        let pow =
            |p: &[i64], e: usize| (0..e).fold(vec![q.one()], |acc, _| dense::mul(&q, &acc, &dense::from_i64s(&q, p)));
        let f = dense::mul(&q, &dense::mul(&q, &pow(&g, 2), &pow(&a, 3)), &pow(&b, 1));
        let (_, fs) = factor_univariate(&q, &f).unwrap();
        let naive = yun_over_q(&q, &f);
        assert!(fs.iter().all(|(_, e)| (*e as usize) <= naive.len()), "{f:?}");
        for (i, want) in naive.iter().enumerate() {
            let got = fs
                .iter()
                .filter(|(_, e)| *e as usize == i + 1)
                .fold(vec![q.one()], |acc, (h, _)| dense::mul(&q, &acc, h));
            assert_eq!(dense::monic(&q, &got), *want, "multiplicity {} of {f:?}", i + 1);
        }
        let to_num = |p: &[<QMal as Ring>::Elem]| -> Vec<<QNum as Ring>::Elem> {
            p.iter().map(|c| QNum.from_rational(&q.to_rational(c))).collect()
        };
        let (_, fs_num) = factor_univariate(&QNum, &to_num(&f)).unwrap();
        let text = |v: Vec<String>| v.join(" * ");
        assert_eq!(
            text(fs_num.iter().map(|(h, e)| format!("({})^{e}", dense::to_text(&QNum, h, "t"))).collect()),
            text(fs.iter().map(|(h, e)| format!("({})^{e}", dense::to_text(&q, h, "t"))).collect())
        );
    }
}

/// The univariate factoriser works modulo a small odd prime:
/// distinct-degree then equal-degree (Cantor–Zassenhaus) splitting, then
/// Hensel lifting (extended Euclid modulo the prime) and recombination.
/// A product of irreducibles of degrees 1, 1, 2 and 3, distinct degrees in
/// one input, comes back as exactly those factors; a wrong modular split
/// would fail the lifting or the product check.
#[test]
fn univariate_factors_of_mixed_degrees_come_back() {
    let q = QMal;
    let parts: [&[i64]; 4] = [&[1, 1], &[2, 1], &[3, 0, 1], &[1, 1, 0, 1]];
    let f = parts.iter().fold(vec![q.one()], |acc, g| dense::mul(&q, &acc, &dense::from_i64s(&q, g)));
    let (c, fs) = factor_univariate(&q, &f).unwrap();
    assert_eq!(c, q.one());
    let text: Vec<(String, u32)> = fs.iter().map(|(g, e)| (dense::to_text(&q, g, "t"), *e)).collect();
    let want = [("t + 1", 1), ("t + 2", 1), ("t^2 + 3", 1), ("t^3 + t + 1", 1)];
    assert_eq!(text, want.iter().map(|(s, e)| (s.to_string(), *e)).collect::<Vec<_>>());
}
