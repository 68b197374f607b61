//! The primality certificate of a double cover of a plane curve
//! (`poly::groebner::double_cover`): the right prism's curve of rotations
//! on a quadric and a quartic is proved prime; a cover whose g is a square
//! modulo f, a reducible f, and a g sharing a component with f are not.

use tetrapair::field::{QMal, QNum, RationalField};
use tetrapair::poly::factor::multivariate::factor;
use tetrapair::poly::groebner::double_cover::certify_double_cover;
use tetrapair::poly::{Order, PolyRing};

/// The quartic of the right prism u = (2, 0, 0), v = (0, 2, 0), t = (1, 0, 2).
const QUARTIC: &str =
    "x^4 + 1/29*x^2*y^2 - 109/58*x^3*z - 19/58*x*y^2*z - 23/29*x^2*z^2 - 3/29*y^2*z^2 + 56/29*x*z^3 + 24/29*z^4";

fn certified<Q: RationalField>(k: Q, basis: &[&str]) -> bool {
    let r = PolyRing::new(k, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    let b: Vec<_> = basis.iter().map(|s| tetrapair::poly::parse::parse(&r, s).unwrap()).collect();
    let f = |r: &PolyRing<Q>, p: &tetrapair::poly::Poly<Q::Elem>| factor(r, p);
    certify_double_cover(&r, &b, &f).unwrap()
}

#[test]
fn the_right_prism_curve_is_a_double_cover_proved_prime() {
    for ok in [
        certified(QMal, &[QUARTIC, "w^2 + 8*x^2 - 8*x*z - 7*z^2"]),
        certified(QNum, &[QUARTIC, "w^2 + 8*x^2 - 8*x*z - 7*z^2"]),
    ] {
        assert!(ok);
    }
    // The order of the two elements does not matter.
    assert!(certified(QMal, &["w^2 + 8*x^2 - 8*x*z - 7*z^2", QUARTIC]));
}

/// Two variables: f = 0 is a pair of points over L = Q(√19) (a hole of the
/// right prism's curve), and g(α, 1) has norm 153/25 = 9·17/25, not a
/// square. With the norm a square the cover is not proved; with g of odd
/// degree it is.
#[test]
fn a_cover_of_points_is_decided_by_a_norm() {
    let f = "y^2 + 4/5*y*z - 3/5*z^2";
    assert!(certified(QMal, &[f, "w^2 + 8/5*y*z - 11/5*z^2", "x + y"]));
    assert!(certified(QNum, &[f, "w^2 + 8/5*y*z - 11/5*z^2", "x + y"]));
    // g = z^2: a square in L(z).
    assert!(!certified(QMal, &[f, "w^2 - z^2", "x + y"]));
    // g = y^2 + 4/5*y*z - 3/5*z^2 + 4*z^2 = 4*z^2 modulo f: a square again.
    assert!(!certified(QMal, &[f, "w^2 - y^2 - 4/5*y*z - 17/5*z^2", "x + y"]));
}

#[test]
fn covers_that_are_not_prime_or_not_of_the_shape_are_not_certified() {
    // g = x^2 is a square: (w - x)(w + x) lies in the ideal.
    assert!(!certified(QMal, &[QUARTIC, "w^2 - x^2"]));
    // g = 4*(x + z)^2, a square: every factor of the resultant repeated.
    assert!(!certified(QMal, &[QUARTIC, "w^2 - 4*x^2 - 8*x*z - 4*z^2"]));
    // A reducible f: (x^2 - y^2)(x^2 + z^2).
    assert!(!certified(QMal, &["x^4 - x^2*y^2 + x^2*z^2 - y^2*z^2", "w^2 - x^2 - 3*z^2"]));
    // A coefficient of w that is not constant, or w in f: not the shape.
    assert!(!certified(QMal, &[QUARTIC, "x*w^2 + 8*x^3 - 7*z^3"]));
    assert!(!certified(QMal, &["w^4 + x^4 + y^4 + 2*z^4", "w^2 + x^2 - 3*z^2"]));
    // w occurs beside x (w*x), and y, the only other square, occurs in f.
    assert!(!certified(QMal, &[QUARTIC, "w^2 - 2*x^2 - y^2 - z^2 - w*x"]));
}
