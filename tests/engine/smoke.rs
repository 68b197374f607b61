use tetrapair::field::{QMal, QNum, Ring};
use tetrapair::poly::{Order, PolyRing};

#[test]
fn smoke() {
    let r = PolyRing::new(QMal, &["x", "y"], Order::Grevlex).unwrap();
    let x = r.var("x").unwrap();
    let y = r.var("y").unwrap();
    let p = r.add(&r.mul(&x, &x), &r.sub(&y, &r.int(3)));
    let q = r.mul(&p, &p);
    assert_eq!(r.fmt_elem(&q), "x^4 + 2*x^2*y - 6*x^2 + y^2 - 6*y + 9");
    assert_eq!(r.exact_div(&q, &p), Some(p.clone()));
    let rn = PolyRing::new(QNum, &["x", "y"], Order::Lex).unwrap();
    let xn = rn.var("x").unwrap();
    assert_eq!(rn.fmt_elem(&rn.pow(&rn.sub(&xn, &rn.int(1)), 3)), "x^3 - 3*x^2 + 3*x - 1");
}
