//! Multivariate gcd over Q: known answers, the laws (divides both,
//! coprime cofactors, gcd(a·g, b·g) = g·gcd(a, b)), and agreement of the
//! two rational backends; rational functions reduced to lowest terms.

use proptest::prelude::*;
use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::poly::gcd::{gcd, gcd_cofactors, lcm};
use tetrapair::poly::{parse, parse_ratfun, Order, Poly, PolyRing, RatFuncField};

const VARS: [&str; 4] = ["w", "x", "y", "z"];

fn ring<Q: RationalField>(k: Q, n: usize, order: Order) -> PolyRing<Q> {
    PolyRing::new(k, &VARS[..n], order).unwrap()
}

fn p<Q: RationalField>(r: &PolyRing<Q>, s: &str) -> Poly<Q::Elem> {
    parse(r, s).unwrap_or_else(|e| panic!("{s}: {e}"))
}

fn g_text<Q: RationalField>(r: &PolyRing<Q>, a: &str, b: &str) -> String {
    r.fmt_elem(&gcd(r, &p(r, a), &p(r, b)))
}

#[test]
fn known_answers() {
    let r = ring(QMal, 4, Order::Lex);
    let cases = [
        ("x^2 - 1", "x^2 - 2*x + 1", "x - 1"),
        ("0", "0", "0"),
        ("0", "-2*x - 4", "x + 2"),
        ("6", "4", "1"),
        ("x*y", "x*z", "x"),
        ("(x + y)^3*(x - z)", "(x + y)^2*(x + z)", "x^2 + 2*x*y + y^2"),
        ("(w*x - y*z)*(x + 1/2)", "(w*x - y*z)*(y - 3)", "w*x - y*z"),
        (
            "(x^2 + y^2 + z^2 + w^2)*(x - y)^2",
            "(x^2 + y^2 + z^2 + w^2)*(x - y)*(x + y)",
            "w^2*x - w^2*y + x^3 - x^2*y + x*y^2 + x*z^2 - y^3 - y*z^2",
        ),
        ("x^4 - y^4", "x^6 - y^6", "x^2 - y^2"),
        ("3*x + 6", "x + 2", "x + 2"),
        ("2/3*x*y^2 + 4/3*y^2", "y^3", "y^2"),
    ];
    for (a, b, want) in cases {
        assert_eq!(g_text(&r, a, b), want, "gcd({a}, {b})");
        assert_eq!(g_text(&r, b, a), want, "gcd({b}, {a})");
    }
}

#[test]
fn cofactors_and_lcm() {
    let r = ring(QMal, 4, Order::Grevlex);
    let (a, b) = (p(&r, "(x + y)*(x - 2*z)"), p(&r, "(x + y)*(y + z)*3"));
    let (g, ca, cb) = gcd_cofactors(&r, &a, &b);
    assert_eq!(r.mul(&g, &ca), a);
    assert_eq!(r.mul(&g, &cb), b);
    assert_eq!(r.fmt_elem(&lcm(&r, &a, &b)), r.fmt_elem(&r.primitive_part(&p(&r, "(x + y)*(x - 2*z)*(y + z)"))));
}

#[test]
fn ratfun_lowest_terms() {
    let f = RatFuncField::new(ring(QMal, 4, Order::Lex));
    let a = f.lowest_terms(&parse_ratfun(f.ring(), "(x + 1)*(x + 2)/((x + 1)*(x + 3))").unwrap());
    assert_eq!(f.to_text(&a), "(x + 2)/(x + 3)");
    let b = f.lowest_terms(&parse_ratfun(f.ring(), "(x*y - z^2)*(x + y)/((x*y - z^2)*(2*x - 2*z))").unwrap());
    assert_eq!(f.to_text(&b), "(1/2*x + 1/2*y)/(x - z)");
    let c = parse_ratfun(f.ring(), "(x + 2)/(x + 3)").unwrap();
    assert!(f.equal(&a, &c));
    assert_eq!(a, c, "lowest terms make the normal form unique");
    assert!(f.is_valid(&a) && f.is_valid(&b));
    let s = f.add(&a, &f.neg(&c));
    assert!(f.is_zero(&s));
}

/// A polynomial in `n` variables from small random terms.
fn poly_strategy(n: usize, terms: usize, deg: u32) -> impl Strategy<Value = Vec<(Vec<u32>, i64)>> {
    proptest::collection::vec((proptest::collection::vec(0..=deg, n), -5i64..=5), 1..=terms)
}

fn build<Q: RationalField>(r: &PolyRing<Q>, t: &[(Vec<u32>, i64)]) -> Poly<Q::Elem> {
    let k = r.coeff();
    r.from_terms(t.iter().map(|(e, c)| (e.clone(), k.from_i64(*c))).collect()).unwrap()
}

fn same_up_to_unit<Q: RationalField>(r: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> bool {
    r.primitive_part(a) == r.primitive_part(b)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn gcd_laws(n in 2usize..=4, ta in poly_strategy(4, 4, 2), tb in poly_strategy(4, 4, 2), tg in poly_strategy(4, 3, 2)) {
        let r = ring(QMal, n, Order::Grevlex);
        let cut = |t: &[(Vec<u32>, i64)]| t.iter().map(|(e, c)| (e[..n].to_vec(), *c)).collect::<Vec<_>>();
        let (a, b, g) = (build(&r, &cut(&ta)), build(&r, &cut(&tb)), build(&r, &cut(&tg)));
        prop_assume!(!g.is_zero());
        let d = gcd(&r, &a, &b);
        // Divides both, canonical, cofactors coprime.
        if !d.is_zero() {
            let ca = r.exact_div(&a, &d).expect("gcd divides a");
            let cb = r.exact_div(&b, &d).expect("gcd divides b");
            prop_assert_eq!(r.fmt_elem(&gcd(&r, &ca, &cb)), if ca.is_zero() || cb.is_zero() {
                r.fmt_elem(&r.primitive_part(if ca.is_zero() { &cb } else { &ca }))
            } else { "1".to_string() });
            prop_assert!(r.is_valid(&d));
            prop_assert_eq!(r.content(&d), r.coeff().one());
        }
        // gcd(a g, b g) = g gcd(a, b) up to a unit.
        let ag = r.mul(&a, &g);
        let bg = r.mul(&b, &g);
        let lhs = gcd(&r, &ag, &bg);
        prop_assert!(same_up_to_unit(&r, &lhs, &r.mul(&g, &d)), "gcd(ag, bg) = {}", r.fmt_elem(&lhs));
        // Symmetric.
        prop_assert_eq!(gcd(&r, &b, &a), d.clone());
        // Both backends print the same.
        let rn = ring(QNum, n, Order::Grevlex);
        let dn = gcd(&rn, &build(&rn, &cut(&ta)), &build(&rn, &cut(&tb)));
        prop_assert_eq!(rn.fmt_elem(&dn), r.fmt_elem(&d));
    }
}

#[test]
fn lex_and_grevlex_agree_up_to_order() {
    let rl = ring(QMal, 4, Order::Lex);
    let rg = ring(QMal, 4, Order::Grevlex);
    let a = "(w + x*y - z^2)*(x - w)^2*(y + 2)";
    let b = "(w + x*y - z^2)*(x - w)*(y - 2)";
    let gl = gcd(&rl, &p(&rl, a), &p(&rl, b));
    let gg = gcd(&rg, &p(&rg, a), &p(&rg, b));
    assert!(same_up_to_unit(&rl, &gl, &rl.convert(&gg)));
}

#[test]
fn resultant_known_answers() {
    use tetrapair::poly::resultant::resultant;
    let r = ring(QMal, 4, Order::Lex);
    let x = 1;
    let res = |a: &str, b: &str| r.fmt_elem(&resultant(&r, &p(&r, a), &p(&r, b), x).unwrap());
    assert_eq!(res("x^2 - y", "x - z"), r.fmt_elem(&p(&r, "z^2 - y")));
    assert_eq!(res("x^2 + 1", "x^2 - 2"), "9");
    assert_eq!(res("(x - y)*(x + 1)", "(x - y)*(x - 3)"), "0");
    assert_eq!(res("y", "z"), "1");
    assert_eq!(res("x^3 + y", "0"), "0");
    // Both backends agree.
    let rn = ring(QNum, 4, Order::Lex);
    let a = "w*x^3 - 2*x*y + z";
    let b = "x^2*y - w";
    let rm = r.fmt_elem(&resultant(&r, &p(&r, a), &p(&r, b), x).unwrap());
    assert_eq!(rn.fmt_elem(&resultant(&rn, &p(&rn, a), &p(&rn, b), x).unwrap()), rm);
    assert!(resultant(&r, &p(&r, a), &p(&r, b), 9).is_err());
}
