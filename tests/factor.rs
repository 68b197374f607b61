//! Squarefree decomposition over Q: known answers, certification by
//! expansion, and agreement of the two rational backends.

use tetrapair::field::{QMal, QNum, RationalField};
use tetrapair::poly::factor::squarefree;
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
fn known_answers() {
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
    assert!(squarefree(&r, &parse(&r, "0").unwrap()).is_err());
}
