//! Generic law suites: ring and field axioms for any [`Ring`].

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
    assert_eq!(
        r.mul(a, &r.add(b, c)),
        r.add(&r.mul(a, b), &r.mul(a, c)),
        "distributivity; {}",
        ctx()
    );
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
