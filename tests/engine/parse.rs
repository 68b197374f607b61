//! Parsing and printing of polynomials: known answers, error positions,
//! the round trip `parse(to_text(p)) == p` as a law, robustness on
//! arbitrary input, and agreement of the two rational backends.

use proptest::prelude::*;
use tetrapair::error::Error;
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::poly::print::{latex_var, to_latex, to_text};
use tetrapair::poly::{parse, parse_with, Order, Poly, PolyRing};

fn ring<F: Field>(k: F, vars: &[&str], order: Order) -> PolyRing<F> {
    PolyRing::new(k, vars, order).expect("valid ring")
}

fn xy() -> PolyRing<QMal> {
    ring(QMal, &["x", "y"], Order::Lex)
}

fn text(r: &PolyRing<QMal>, s: &str) -> String {
    to_text(r, &parse(r, s).unwrap_or_else(|e| panic!("{s}: {e}")))
}

fn perr(at: usize, expected: &str) -> Error {
    Error::Parse { at, expected: expected.to_string() }
}

#[test]
fn canonical_text_known_answers() {
    let r = xy();
    assert_eq!(text(&r, "x - 1 - 3/2*x^2*y"), "-3/2*x^2*y + x - 1");
    assert_eq!(text(&r, "-1 + x + y*x^2*(-3)/2"), "-3/2*x^2*y + x - 1");
    assert_eq!(text(&r, "(x + y)^2"), "x^2 + 2*x*y + y^2");
    assert_eq!(text(&r, "x - x"), "0");
    assert_eq!(text(&r, "-y + 0*x"), "-y");
    assert_eq!(text(&r, "  6 / 4 "), "3/2");
    // Decimals are exact literals of the lexer.
    assert_eq!(text(&r, "1.5*x - .25"), "3/2*x - 1/4");
    assert_eq!(text(&r, "0.00000000000000001"), "1/100000000000000000");
    let g = ring(QMal, &["x", "y"], Order::Grevlex);
    assert_eq!(to_text(&g, &parse(&g, "x + y^2").unwrap()), "y^2 + x");
}

#[test]
fn precedence_and_associativity() {
    let r = xy();
    assert_eq!(text(&r, "-x^2"), "-x^2");
    assert_eq!(text(&r, "(-x)^2"), "x^2");
    assert_eq!(text(&r, "-2^2"), "-4");
    assert_eq!(text(&r, "2*x^2/4"), "1/2*x^2");
    assert_eq!(text(&r, "2^3^2"), "512");
    assert_eq!(text(&r, "x^2^3"), "x^8");
    assert_eq!(text(&r, "12/2/3"), "2");
    assert_eq!(text(&r, "1 - 2 - 3"), "-4");
    assert_eq!(text(&r, "2*-x"), "-2*x");
    assert_eq!(text(&r, "x - -y"), "x + y");
    assert_eq!(text(&r, "--x"), "x");
    assert_eq!(text(&r, "+x"), "x");
    assert_eq!(text(&r, "x^0"), "1");
    assert_eq!(text(&r, "0^0"), "1");
    assert_eq!(text(&r, "x*y/2"), "1/2*x*y");
}

#[test]
fn large_round_trip() {
    let r = ring(QNum, &["x", "y", "z1"], Order::Grevlex);
    let p = parse(&r, "(x + 2*y - 3/7*z1 + 1)^12").unwrap();
    assert_eq!(p.nterms(), 455);
    let s = to_text(&r, &p);
    assert_eq!(parse(&r, &s).unwrap(), p);
    let m = ring(QMal, &["x", "y", "z1"], Order::Grevlex);
    assert_eq!(to_text(&m, &parse(&m, &s).unwrap()), s);
}

#[test]
fn long_integers() {
    let r = xy();
    let big = "123456789".repeat(30);
    assert_eq!(text(&r, &format!("{big}*x - {big}")), format!("{big}*x - {big}"));
    assert_eq!(text(&r, &format!("x/{big}")), format!("1/{big}*x"));
    assert_eq!(text(&r, "0007*x"), "7*x");
}

#[test]
fn errors_with_positions() {
    let r = xy();
    let cases: Vec<(&str, Error)> = vec![
        ("", perr(1, "an operand")),
        ("   ", perr(4, "an operand")),
        ("x +", perr(4, "an operand")),
        ("2x", perr(2, "an operator or end of input")),
        ("x y", perr(3, "an operator or end of input")),
        ("x(y)", perr(2, "an operator or end of input")),
        ("(x", perr(3, "an operator or `)`")),
        ("(x y)", perr(4, "an operator or `)`")),
        ("x)", perr(2, "an operator or end of input")),
        ("*x", perr(1, "an operand")),
        ("x ^ -1", perr(5, "a non-negative integer exponent")),
        ("x^(2)", perr(3, "a non-negative integer exponent")),
        ("x^", perr(3, "a non-negative integer exponent")),
        ("1.5.", perr(4, "an operator or end of input")),
        ("x^1.5", perr(3, "a non-negative integer exponent")),
        ("x # y", perr(3, "an operator or end of input")),
        ("é + x", perr(1, "an operand")),
        ("x + é", perr(5, "an operand")),
        ("x/y", perr(3, "a constant divisor")),
        ("1 + x/(y + 1)", perr(7, "a constant divisor")),
        ("sqrt(2)", perr(1, "a variable of the ring or a known function")),
        ("x + f(", perr(7, "`)`")),
        ("z", Error::UnknownVariable { name: "z".into() }),
        ("x*z^2", Error::UnknownVariable { name: "z".into() }),
        ("1/0", Error::DivisionByZero),
        ("1/(x - x)", Error::DivisionByZero),
        ("x/(2 - 2)", Error::DivisionByZero),
        // LaTeX is for reading only.
        ("\\frac{3}{2} x", perr(1, "an operand")),
    ];
    for (s, want) in cases {
        assert_eq!(parse(&r, s), Err(want), "input {s:?}");
    }
}

#[test]
fn exponent_overflow_is_an_error() {
    let r = xy(); // 2 variables: 32 bits per exponent.
    let max = r.max_exp();
    assert_eq!(text(&r, &format!("x^{max}")), format!("x^{max}"));
    let over = Error::ExponentOverflow { var: "x".into(), degree: max + 1, max };
    assert_eq!(parse(&r, &format!("x^{}", max + 1)), Err(over.clone()));
    assert_eq!(parse(&r, &format!("x^{max}*x")), Err(over.clone()));
    assert_eq!(parse(&r, &format!("(x^{max} + 1)*(x + y)")), Err(over));
    let huge = "9".repeat(40);
    assert!(matches!(parse(&r, &format!("x^{huge}")), Err(Error::ExponentOverflow { .. })));
    assert!(matches!(parse(&r, "x^9^9^9^9"), Err(Error::ExponentOverflow { .. })));
    assert!(matches!(parse(&r, "(x + 1)^4294967296"), Err(Error::ExponentOverflow { .. })));
    let r32: Vec<String> = (0..32).map(|i| format!("v{i}")).collect();
    let names: Vec<&str> = r32.iter().map(|s| s.as_str()).collect();
    let small = ring(QMal, &names, Order::Grevlex); // 4 bits: degree at most 15.
    assert_eq!(to_text(&small, &parse(&small, "v0^15").unwrap()), "v0^15");
    assert_eq!(parse(&small, "v0^8*v0^8"), Err(Error::ExponentOverflow { var: "v0".into(), degree: 16, max: 15 }));
}

#[test]
fn powers_of_constants() {
    let r = xy();
    let huge = "9".repeat(40);
    assert_eq!(text(&r, &format!("1^{huge}")), "1");
    assert_eq!(text(&r, &format!("(-1)^{huge}")), "-1");
    assert_eq!(text(&r, &format!("(-1)^{huge}0")), "1");
    assert_eq!(text(&r, &format!("0^{huge}")), "0");
    assert_eq!(text(&r, "(-1)^2^100"), "1");
    assert_eq!(text(&r, "(-1)^3^100"), "-1");
    assert_eq!(text(&r, "5^0^100"), "1");
    assert_eq!(text(&r, "5^1^100"), "5");
    assert!(matches!(parse(&r, "2^9^9^9"), Err(Error::Unsupported { .. })));
    assert!(matches!(parse(&r, "2^1000000"), Err(Error::Unsupported { .. })));
    assert_eq!(text(&r, "2^100"), "1267650600228229401496703205376");
}

#[test]
fn deep_nesting_is_an_error_not_a_crash() {
    let r = xy();
    let ok = format!("{}x{}", "(".repeat(100), ")".repeat(100));
    assert_eq!(text(&r, &ok), "x");
    let deep = format!("{}x{}", "(".repeat(100_000), ")".repeat(100_000));
    assert_eq!(parse(&r, &deep), Err(perr(101, "at most 100 nested parentheses")));
    let signs = format!("{}x", "-".repeat(100_001));
    assert_eq!(text(&r, &signs), "-x");
    let long_sum = vec!["x"; 20_000].join(" + ");
    assert_eq!(text(&r, &long_sum), "20000*x");
}

#[test]
fn named_constants_hook() {
    let r = xy();
    let consts = |name: &str, arg: Option<&str>| -> Option<tetrapair::Result<_>> {
        match (name, arg) {
            ("half", None) => Some(QMal.from_ratio(1, 2)),
            ("sq", Some(a)) => Some(parse(&xy(), a).and_then(|p| {
                let c = xy().as_constant(&p).ok_or(Error::Parse { at: 1, expected: "a constant".into() })?;
                Ok(QMal.mul(&c, &c))
            })),
            _ => None,
        }
    };
    let go = |s: &str| parse_with(&r, s, &consts).map(|p| to_text(&r, &p));
    assert_eq!(go("half*x + sq(3)"), Ok("1/2*x + 9".to_string()));
    assert_eq!(go("sq( (1 + 2) * 2 )^2"), Ok("1296".to_string()));
    assert_eq!(go("x + sq(2 #)"), Err(perr(10, "an operator or end of input")));
    assert_eq!(go("x + sq(y)"), Err(perr(8, "a constant")));
    assert_eq!(go("cube(2)"), Err(perr(1, "a variable of the ring or a known function")));
    assert_eq!(go("third"), Err(Error::UnknownVariable { name: "third".into() }));
    // Variables of the ring win over the hook.
    let rh = ring(QMal, &["half"], Order::Lex);
    assert_eq!(parse_with(&rh, "2*half", &consts).map(|p| to_text(&rh, &p)), Ok("2*half".into()));
}

#[test]
fn latex_known_answers() {
    let r = xy();
    let p = parse(&r, "-3/2*x^2*y + x - 1").unwrap();
    assert_eq!(to_latex(&r, &p), "-\\frac{3}{2} x^{2} y + x - 1");
    let r1 = ring(QMal, &["x1", "theta", "phi2", "a_b", "x_10"], Order::Lex);
    let p = parse(&r1, "x1^2*theta - phi2 + a_b*x_10").unwrap();
    assert_eq!(to_latex(&r1, &p), "x_{1}^{2} \\theta - \\phi_{2} + a\\_b x_{10}");
    assert_eq!(latex_var("x12"), "x_{12}");
    assert_eq!(latex_var("theta"), "\\theta");
    assert_eq!(latex_var("thetas"), "thetas");
    assert_eq!(to_latex(&r, &Poly::zero()), "0");
}

/// Flatten a polynomial over `inner[outer]` into the ring with the outer
/// variables first, then the inner ones.
fn flatten(
    nested: &PolyRing<PolyRing<QMal>>,
    flat: &PolyRing<QMal>,
    p: &Poly<Poly<malachite_q::Rational>>,
) -> Poly<malachite_q::Rational> {
    let inner = nested.coeff();
    let mut terms = Vec::new();
    for (m, c) in p.terms() {
        for (m2, c2) in c.terms() {
            let mut e = nested.exps(*m);
            e.extend(inner.exps(*m2));
            terms.push((e, c2.clone()));
        }
    }
    flat.from_terms(terms).unwrap()
}

#[test]
fn nested_coefficients_print_unambiguously() {
    let inner = ring(QMal, &["a", "b"], Order::Lex);
    let nested = PolyRing::new(inner.clone(), &["x", "y"], Order::Lex).unwrap();
    let flat = ring(QMal, &["x", "y", "a", "b"], Order::Lex);
    let c = |s: &str| parse(&inner, s).unwrap();
    let one = |s: &str| nested.constant(c(s));
    let (x, y) = (nested.var("x").unwrap(), nested.var("y").unwrap());
    // (2a + 1) x^2 - (a + b) x y + a y - 3/2 + (1 - a).
    let p = [
        nested.mul(&one("2*a + 1"), &nested.mul(&x, &x)),
        nested.neg(&nested.mul(&one("a + b"), &nested.mul(&x, &y))),
        nested.mul(&one("a"), &y),
        nested.mul(&one("-b"), &y),
        one("-3/2*a"),
        one("-a - 1"),
    ]
    .iter()
    .fold(nested.zero(), |acc, t| nested.add(&acc, t));
    let s = to_text(&nested, &p);
    assert_eq!(s, "(2*a + 1)*x^2 - (a + b)*x*y + (a - b)*y - (5/2*a + 1)");
    assert_eq!(parse(&flat, &s).unwrap(), flatten(&nested, &flat, &p));
    assert_eq!(
        to_latex(&nested, &p),
        "\\left(2 a + 1\\right) x^{2} - \\left(a + b\\right) x y + \\left(a - b\\right) y - \\left(\\frac{5}{2} a + 1\\right)"
    );
    // Monomial and signed coefficients: -x, -a*x, 3*x.
    let q = nested.add(&nested.mul(&one("-a"), &x), &nested.add(&nested.neg(&y), &nested.mul(&one("3"), &y)));
    assert_eq!(to_text(&nested, &q), "-(a)*x + 2*y");
    assert_eq!(parse(&flat, &to_text(&nested, &q)).unwrap(), flatten(&nested, &flat, &q));
}

/// A random polynomial in 3 variables with small rational coefficients and
/// occasionally long ones.
fn arb_terms() -> impl Strategy<Value = Vec<(Vec<u32>, String)>> {
    let coeff = prop_oneof![
        crate::common::strategies::small_ratio().prop_map(|(n, d)| format!("{n}/{d}")),
        crate::common::strategies::big_int_text(60),
    ];
    proptest::collection::vec((proptest::collection::vec(0u32..6, 3), coeff), 0..8)
}

fn build<F: Field>(r: &PolyRing<F>, terms: &[(Vec<u32>, String)]) -> Poly<F::Elem> {
    let k = r.coeff();
    let ts = terms
        .iter()
        .map(|(e, c)| {
            let v = match c.split_once('/') {
                Some((n, d)) => k.div(&k.from_decimal_str(n).unwrap(), &k.from_decimal_str(d).unwrap()).unwrap(),
                None => k.from_decimal_str(c).unwrap(),
            };
            (e.clone(), v)
        })
        .collect();
    r.from_terms(ts).unwrap()
}

fn round_trip<F: RationalField>(k: F, order: Order, terms: &[(Vec<u32>, String)]) -> String {
    let r = ring(k, &["x", "y", "z1"], order);
    let p = build(&r, terms);
    let s = to_text(&r, &p);
    let q = parse(&r, &s).unwrap_or_else(|e| panic!("{s}: {e}"));
    assert!(r.is_valid(&q));
    assert_eq!(q, p, "text {s}");
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn print_parse_round_trip(terms in arb_terms()) {
        let a = round_trip(QMal, Order::Lex, &terms);
        let b = round_trip(QNum, Order::Lex, &terms);
        prop_assert_eq!(&a, &b);
        let c = round_trip(QMal, Order::Grevlex, &terms);
        let d = round_trip(QNum, Order::Grevlex, &terms);
        prop_assert_eq!(&c, &d);
    }

    #[test]
    fn arbitrary_text_never_panics_and_backends_agree(s in "[xy0-9+*/^() -]{0,24}") {
        let rm = ring(QMal, &["x", "y"], Order::Grevlex);
        let rn = ring(QNum, &["x", "y"], Order::Grevlex);
        let a = parse(&rm, &s).map(|p| to_text(&rm, &p));
        let b = parse(&rn, &s).map(|p| to_text(&rn, &p));
        prop_assert_eq!(&a, &b);
        if let Ok(t) = a {
            // What parses prints to text that parses to the same.
            prop_assert_eq!(parse(&rm, &t).map(|p| to_text(&rm, &p)), Ok(t));
        }
    }

    #[test]
    fn arbitrary_unicode_never_panics(s in "\\PC{0,16}") {
        let r = xy();
        let _ = parse(&r, &s);
    }
}
