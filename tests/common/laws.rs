//! Generic law suites: ring and field axioms for any [`Ring`].

use std::cmp::Ordering;
use tetrapair::field::{Field, Ring};

/// Print an element for a failure message.
fn show<R: Ring>(r: &R, a: &R::Elem) -> String {
    r.fmt_elem(a)
}

/// The commutative-ring axioms on three operands.
pub fn ring_axioms<R: Ring>(r: &R, a: &R::Elem, b: &R::Elem, c: &R::Elem) {
    let ctx = || format!("a = {}, b = {}, c = {}", show(r, a), show(r, b), show(r, c));
    assert_eq!(r.add(a, b), r.add(b, a), "a + b = b + a; {}", ctx());
    assert_eq!(r.mul(a, b), r.mul(b, a), "ab = ba; {}", ctx());
    assert_eq!(r.add(&r.add(a, b), c), r.add(a, &r.add(b, c)), "associativity of +; {}", ctx());
    assert_eq!(r.mul(&r.mul(a, b), c), r.mul(a, &r.mul(b, c)), "associativity of *; {}", ctx());
    assert_eq!(r.mul(a, &r.add(b, c)), r.add(&r.mul(a, b), &r.mul(a, c)), "distributivity; {}", ctx());
    assert_eq!(r.add(a, &r.zero()), *a, "a + 0 = a; {}", ctx());
    assert_eq!(r.mul(a, &r.one()), *a, "a * 1 = a; {}", ctx());
    assert!(r.is_zero(&r.mul(a, &r.zero())), "a * 0 = 0; {}", ctx());
    assert!(r.is_zero(&r.add(a, &r.neg(a))), "a + (-a) = 0; {}", ctx());
    assert_eq!(r.sub(a, b), r.add(a, &r.neg(b)), "a - b = a + (-b); {}", ctx());
    let mut acc = c.clone();
    r.mul_add_assign(&mut acc, a, b);
    assert_eq!(acc, r.add(c, &r.mul(a, b)), "mul_add_assign; {}", ctx());
    assert_eq!(r.pow(a, 3), r.mul(a, &r.mul(a, a)), "a^3; {}", ctx());
    if !r.is_zero(b) {
        let ab = r.mul(a, b);
        assert_eq!(r.exact_div(&ab, b), Some(a.clone()), "(ab)/b = a; {}", ctx());
    }
}

/// The field axioms beyond the ring ones: inverses and division by zero.
pub fn field_axioms<F: Field>(f: &F, a: &F::Elem, b: &F::Elem, c: &F::Elem) {
    ring_axioms(f, a, b, c);
    let ctx = || format!("a = {}, b = {}", show(f, a), show(f, b));
    if f.is_zero(a) {
        assert!(f.inv(a).is_err(), "1/0 must be an error; {}", ctx());
    } else {
        let ia = f.inv(a).expect("nonzero has an inverse");
        assert!(f.is_one(&f.mul(a, &ia)), "a * (1/a) = 1; {}", ctx());
        assert_eq!(f.div(b, a).expect("nonzero divisor"), f.mul(b, &ia), "b / a = b * (1/a); {}", ctx());
    }
    assert!(f.div(a, &f.zero()).is_err(), "a / 0 must be an error; {}", ctx());
}

/// The laws of an ordered field (a real embedding), checked against `f64`
/// approximations `vx`, `vy` of `x`, `y` computed independently: away
/// from ties, `sign(x)` is the sign of `vx` and `x - y` has the sign of
/// `vx - vy`; always `x - x` has sign zero and `x²` is positive unless `x`
/// is zero; `to_f64(x)` is within 1e-9 (relative) of `vx`.
pub fn ordered_field_laws<F: Field>(
    f: &F,
    sign: impl Fn(&F::Elem) -> Ordering,
    to_f64: impl Fn(&F::Elem) -> f64,
    (x, vx): (&F::Elem, f64),
    (y, vy): (&F::Elem, f64),
) {
    let ctx = || format!("x = {} (~{vx}), y = {} (~{vy})", show(f, x), show(f, y));
    if vx.abs() > 1e-6 {
        let want = if vx > 0.0 { Ordering::Greater } else { Ordering::Less };
        assert_eq!(sign(x), want, "sign of x; {}", ctx());
        assert!((to_f64(x) - vx).abs() <= 1e-9 * vx.abs().max(1.0), "to_f64(x); {}", ctx());
    }
    if (vx - vy).abs() > 1e-6 {
        let want = if vx > vy { Ordering::Greater } else { Ordering::Less };
        assert_eq!(sign(&f.sub(x, y)), want, "sign of x - y; {}", ctx());
    }
    assert_eq!(sign(&f.sub(x, x)), Ordering::Equal, "x - x; {}", ctx());
    let sq = if f.is_zero(x) { Ordering::Equal } else { Ordering::Greater };
    assert_eq!(sign(&f.mul(x, x)), sq, "sign of x^2; {}", ctx());
}

/// One backend's side of [`backends_agree`]: the field, x, y, and its exact sign.
pub type Side<'a, F> =
    (&'a F, &'a <F as Ring>::Elem, &'a <F as Ring>::Elem, &'a dyn Fn(&<F as Ring>::Elem) -> Ordering);

/// The same field on two backends gives the same bytes: the text and
/// LaTeX of `x·y + x³`, the text of `x / y` (or the same error), and the
/// sign of `x·y + x³`. `(xa, ya)` and `(xb, yb)` are the same elements in
/// `a` and in `b`.
pub fn backends_agree<A: Field, B: Field>(a_side: Side<'_, A>, b_side: Side<'_, B>) {
    let (a, xa, ya, sign_a) = a_side;
    let (b, xb, yb, sign_b) = b_side;
    let pa = a.add(&a.mul(xa, ya), &a.pow(xa, 3));
    let pb = b.add(&b.mul(xb, yb), &b.pow(xb, 3));
    let ctx = || format!("x = {}, y = {}", show(a, xa), show(a, ya));
    assert_eq!(a.fmt_elem(&pa), b.fmt_elem(&pb), "text of xy + x^3; {}", ctx());
    assert_eq!(a.fmt_latex(&pa), b.fmt_latex(&pb), "LaTeX of xy + x^3; {}", ctx());
    match (a.div(xa, ya), b.div(xb, yb)) {
        (Ok(da), Ok(db)) => assert_eq!(a.fmt_elem(&da), b.fmt_elem(&db), "x / y; {}", ctx()),
        (Err(ea), Err(eb)) => assert_eq!(ea, eb, "the error of x / y; {}", ctx()),
        _ => panic!("backends disagree on whether x / y exists; {}", ctx()),
    }
    assert_eq!(sign_a(&pa), sign_b(&pb), "sign of xy + x^3; {}", ctx());
}

/// Rational coordinates `(num, den)` of a field element, in the basis its
/// suite chooses.
pub type Coords<'a> = &'a [(i64, i64)];

/// The field laws on every field of a suite, for the elements with
/// coordinates `a`, `b`, `c` (built by `elem`), with each operand and each
/// product and sum checked canonical by `valid`.
pub fn field_laws_on<F: Field>(
    fields: &[F],
    elem: impl Fn(&F, Coords<'_>) -> F::Elem,
    valid: impl Fn(&F, &F::Elem) -> bool,
    (a, b, c): (Coords<'_>, Coords<'_>, Coords<'_>),
) {
    for k in fields {
        let (x, y, z) = (elem(k, a), elem(k, b), elem(k, c));
        assert!(valid(k, &x) && valid(k, &y) && valid(k, &z));
        field_axioms(k, &x, &y, &z);
        assert!(valid(k, &k.mul(&x, &y)) && valid(k, &k.add(&x, &y)));
    }
}
