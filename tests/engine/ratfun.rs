//! Rational functions: known answers of the normal form, field laws up to
//! `equal`, evaluation and substitution, the parse/print round trip, and
//! agreement of the two rational backends.

use proptest::prelude::*;
use tetrapair::error::Error;
use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::poly::{parse, parse_ratfun, Order, Poly, PolyRing, RatFunc, RatFuncField};

fn field<F: RationalField>(k: F, order: Order) -> RatFuncField<F> {
    RatFuncField::new(PolyRing::new(k, &["x", "y"], order).unwrap())
}

fn qf() -> RatFuncField<QMal> {
    field(QMal, Order::Lex)
}

fn rf<F: RationalField>(f: &RatFuncField<F>, s: &str) -> RatFunc<F::Elem> {
    let a = parse_ratfun(f.ring(), s).unwrap_or_else(|e| panic!("{s}: {e}"));
    assert!(f.is_valid(&a), "{s} gives an invalid normal form");
    a
}

fn t(f: &RatFuncField<QMal>, s: &str) -> String {
    f.to_text(&rf(f, s))
}

#[test]
fn normal_form_known_answers() {
    let f = qf();
    assert_eq!(t(&f, "(x^2 - 1)/(x - 1)"), "x + 1");
    assert_eq!(t(&f, "(x - 1)/(x^2 - 1)"), "1/(x + 1)");
    assert_eq!(t(&f, "(2*x + 2)/(4*y + 6)"), "(x + 1)/(2*y + 3)");
    assert_eq!(t(&f, "(x + 1)/(-2*y - 3)"), "(-x - 1)/(2*y + 3)");
    assert_eq!(t(&f, "x^2*y/(x*y^2)"), "x/y");
    assert_eq!(t(&f, "-x/(-2*y)"), "1/2*x/y");
    assert_eq!(t(&f, "(x*y + x)/(x^2*y)"), "(y + 1)/(x*y)");
    assert_eq!(t(&f, "3/x^2"), "3/x^2");
    assert_eq!(t(&f, "1/(x/2 + 1/3)"), "6/(3*x + 2)");
    assert_eq!(t(&f, "x/3"), "1/3*x");
    assert_eq!(t(&f, "0/(x + 1)"), "0");
    assert_eq!(t(&f, "1/x + 1/y"), "(x + y)/(x*y)");
    assert_eq!(t(&f, "(1/x)^0 + (x/y)^3"), "(x^3 + y^3)/y^3");
    assert_eq!(t(&f, "(x + y)/(x - y) - (x + y)/(x - y)"), "0");
    // Reduced by the gcd in every constructor: equal rational functions
    // are structurally equal.
    let a = rf(&f, "(x + 1)*(x + 2)/((x + 1)*(x + 3))");
    let b = rf(&f, "(x + 2)/(x + 3)");
    assert_eq!(a, b);
    assert_eq!(t(&f, "(x^2 - y^2)/(x^2 + 2*x*y + y^2)"), "(x - y)/(x + y)");
    assert!(f.equal(&a, &b));
    assert!(!f.equal(&a, &rf(&f, "(x + 3)/(x + 2)")));
}

#[test]
fn latex_and_accessors() {
    let f = qf();
    let a = rf(&f, "(x^2 + 1)/(2*y - 1)");
    assert_eq!(f.to_latex(&a), "\\frac{x^{2} + 1}{2 y - 1}");
    assert_eq!(f.to_latex(&rf(&f, "x/2")), "\\frac{1}{2} x");
    let r = f.ring();
    assert_eq!(a.numerator(), &parse(r, "x^2 + 1").unwrap());
    assert_eq!(a.denominator(), &parse(r, "2*y - 1").unwrap());
    assert_eq!(f.as_poly(&rf(&f, "(x^2 - y^2)/(x + y)")), Some(parse(r, "x - y").unwrap()));
    assert_eq!(f.as_poly(&a), None);
}

#[test]
fn division_by_zero_and_errors() {
    let f = qf();
    let r = f.ring();
    assert_eq!(parse_ratfun(r, "1/(x - x)"), Err(Error::DivisionByZero));
    assert_eq!(parse_ratfun(r, "x/0"), Err(Error::DivisionByZero));
    assert_eq!(
        parse_ratfun(r, "x^-1"),
        Err(Error::Parse { at: 3, expected: "a non-negative integer exponent".into() })
    );
    assert_eq!(f.frac(r.one(), Poly::zero()), Err(Error::DivisionByZero));
    assert_eq!(f.inv(&f.zero()), Err(Error::DivisionByZero));
    assert_eq!(f.div(&f.one(), &f.zero()), Err(Error::DivisionByZero));
    assert_eq!(f.pow(&f.zero(), -2), Err(Error::DivisionByZero));
    assert_eq!(f.pow(&f.zero(), 0), Ok(f.one()));
    let max = r.max_exp();
    assert!(matches!(f.pow(&rf(&f, "1/x"), max as i64 + 1), Err(Error::ExponentOverflow { .. })));
    assert!(matches!(f.pow(&rf(&f, "1/x"), i64::MIN), Err(Error::ExponentOverflow { .. })));
    let big = rf(&f, &format!("1/x^{max}"));
    assert!(matches!(f.try_mul(&big, &big), Err(Error::ExponentOverflow { .. })));
    assert!(matches!(f.try_add(&big, &rf(&f, "1/(x + 1)")), Err(Error::ExponentOverflow { .. })));
}

#[test]
fn pow_eval_substitute() {
    let f = qf();
    let a = rf(&f, "(x + 1)/(y - 2)");
    assert_eq!(f.to_text(&f.pow(&a, 2).unwrap()), "(x^2 + 2*x + 1)/(y^2 - 4*y + 4)");
    assert_eq!(f.to_text(&f.pow(&a, -1).unwrap()), "(y - 2)/(x + 1)");
    assert!(f.equal(&f.mul(&f.pow(&a, -3).unwrap(), &f.pow(&a, 3).unwrap()), &f.one()));
    let q = |n, d| QMal.from_ratio(n, d).unwrap();
    assert_eq!(f.eval(&a, &[q(1, 2), q(3, 1)]), Ok(q(3, 2)));
    assert_eq!(f.eval(&a, &[q(1, 2), q(2, 1)]), Err(Error::DivisionByZero));
    assert!(matches!(f.eval(&a, &[q(1, 2)]), Err(Error::Dimension { .. })));
    // x -> y + 1, y -> x: (y + 2)/(x - 2).
    let r = f.ring();
    let img = [parse(r, "y + 1").unwrap(), parse(r, "x").unwrap()];
    assert_eq!(f.to_text(&f.substitute(&a, &f, &img).unwrap()), "(y + 2)/(x - 2)");
    let to_zero = [parse(r, "x").unwrap(), parse(r, "2").unwrap()];
    assert_eq!(f.substitute(&a, &f, &to_zero), Err(Error::DivisionByZero));
    // Into a ring of one variable t: x -> t^2, y -> t + 2 gives (t^2 + 1)/t.
    let ft = RatFuncField::new(PolyRing::new(QMal, &["t"], Order::Lex).unwrap());
    let img = [parse(ft.ring(), "t^2").unwrap(), parse(ft.ring(), "t + 2").unwrap()];
    assert_eq!(ft.to_text(&f.substitute(&a, &ft, &img).unwrap()), "(t^2 + 1)/t");
}

/// The field laws, with equality [`RatFuncField::equal`]; every result is
/// also checked to be in normal form.
fn field_laws<F: RationalField>(f: &RatFuncField<F>, a: &RatFunc<F::Elem>, b: &RatFunc<F::Elem>, c: &RatFunc<F::Elem>) {
    let ctx = || format!("a = {}, b = {}, c = {}", f.to_text(a), f.to_text(b), f.to_text(c));
    let eq = |x: &RatFunc<F::Elem>, y: &RatFunc<F::Elem>, law: &str| {
        assert!(f.is_valid(x) && f.is_valid(y), "{law}: normal form; {}", ctx());
        assert!(f.equal(x, y), "{law}: {} != {}; {}", f.to_text(x), f.to_text(y), ctx());
    };
    eq(&f.add(a, b), &f.add(b, a), "a + b = b + a");
    eq(&f.mul(a, b), &f.mul(b, a), "ab = ba");
    eq(&f.add(&f.add(a, b), c), &f.add(a, &f.add(b, c)), "associativity of +");
    eq(&f.mul(&f.mul(a, b), c), &f.mul(a, &f.mul(b, c)), "associativity of *");
    eq(&f.mul(a, &f.add(b, c)), &f.add(&f.mul(a, b), &f.mul(a, c)), "distributivity");
    eq(&f.add(a, &f.zero()), a, "a + 0 = a");
    eq(&f.mul(a, &f.one()), a, "a * 1 = a");
    assert!(f.is_zero(&f.add(a, &f.neg(a))), "a + (-a) = 0; {}", ctx());
    assert!(f.is_zero(&f.sub(a, a)), "a - a = 0; {}", ctx());
    eq(&f.sub(a, b), &f.add(a, &f.neg(b)), "a - b = a + (-b)");
    eq(&f.pow(a, 3).unwrap(), &f.mul(a, &f.mul(a, a)), "a^3");
    if f.is_zero(a) {
        assert_eq!(f.inv(a), Err(Error::DivisionByZero), "1/0; {}", ctx());
    } else {
        let ia = f.inv(a).unwrap();
        eq(&f.mul(a, &ia), &f.one(), "a * (1/a) = 1");
        eq(&f.div(b, a).unwrap(), &f.mul(b, &ia), "b / a = b * (1/a)");
        eq(&f.pow(a, -2).unwrap(), &f.mul(&ia, &ia), "a^-2");
    }
    assert_eq!(f.div(a, &f.zero()), Err(Error::DivisionByZero));
    // equal is an equivalence that sees through cross multiplication.
    let scaled =
        f.frac(f.ring().mul(a.numerator(), c.denominator()), f.ring().mul(a.denominator(), c.denominator())).unwrap();
    eq(&scaled, a, "a*d/(b*d) = a/b");
}

/// A small random rational function: num / den of random sparse
/// polynomials with small integer coefficients (den nonzero).
fn arb_ratfun_text() -> impl Strategy<Value = String> {
    let term = (-4i64..=4, 0u32..3, 0u32..3).prop_map(|(c, i, j)| format!("{c}*x^{i}*y^{j}"));
    let poly = proptest::collection::vec(term, 1..4).prop_map(|ts| ts.join(" + "));
    (poly.clone(), poly, 1i64..4).prop_map(|(n, d, k)| format!("({n})/({d} + {k}*x^3)"))
}

fn build<F: RationalField>(f: &RatFuncField<F>, s: &str) -> RatFunc<F::Elem> {
    rf(f, s)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]

    #[test]
    fn laws_up_to_equal(a in arb_ratfun_text(), b in arb_ratfun_text(), c in arb_ratfun_text()) {
        for order in [Order::Lex, Order::Grevlex] {
            let f = field(QMal, order);
            field_laws(&f, &build(&f, &a), &build(&f, &b), &build(&f, &c));
        }
        let g = field(QNum, Order::Grevlex);
        field_laws(&g, &build(&g, &a), &build(&g, &b), &build(&g, &c));
    }

    #[test]
    fn round_trip_and_backends_agree(a in arb_ratfun_text(), b in arb_ratfun_text()) {
        for order in [Order::Lex, Order::Grevlex] {
            let fm = field(QMal, order);
            let fnum = field(QNum, order);
            let (x, y) = (build(&fm, &a), build(&fm, &b));
            let (xn, yn) = (build(&fnum, &a), build(&fnum, &b));
            let zs = [f_text(&fm, &fm.add(&x, &y)), f_text(&fm, &fm.mul(&x, &y)), f_text(&fm, &fm.div(&x, &y).unwrap_or(fm.zero()))];
            let zn = [f_text(&fnum, &fnum.add(&xn, &yn)), f_text(&fnum, &fnum.mul(&xn, &yn)), f_text(&fnum, &fnum.div(&xn, &yn).unwrap_or(fnum.zero()))];
            prop_assert_eq!(&zs, &zn);
            for z in [x, y, fm.add(&build(&fm, &a), &build(&fm, &b))] {
                let s = fm.to_text(&z);
                let back = parse_ratfun(fm.ring(), &s).unwrap();
                prop_assert_eq!(&back, &z, "text {}", s);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn arbitrary_text_never_panics_and_backends_agree(s in "[xy0-9+*/^() -]{0,24}") {
        let fm = field(QMal, Order::Lex);
        let fnum = field(QNum, Order::Lex);
        let a = parse_ratfun(fm.ring(), &s).map(|z| fm.to_text(&z));
        let b = parse_ratfun(fnum.ring(), &s).map(|z| fnum.to_text(&z));
        prop_assert_eq!(&a, &b);
        if let Ok(t) = a {
            let z = parse_ratfun(fm.ring(), &t).unwrap();
            prop_assert!(fm.is_valid(&z));
            prop_assert_eq!(fm.to_text(&z), t);
        }
    }
}

fn f_text<F: RationalField>(f: &RatFuncField<F>, a: &RatFunc<F::Elem>) -> String {
    f.to_text(a)
}
