//! B03's special conditions that are not linear in the sizes (issue #12):
//! polynomial half-sizes, rational parameterisations of the conditions
//! that are rational curves of sizes, the homogeneity of the model, and
//! the exact admissibility of real roots (Sturm).

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::function_field::{
    admissible_roots, admissible_text, model_is_homogeneous, rational_curve, ParamBox,
};
use tetrapair::mechanism::boxed::BoxSpec;
use tetrapair::poly::{parse, Order, PolyRing};

fn generic_ring<Q: RationalField>(k: Q) -> PolyRing<Q> {
    ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap()).ring(k).unwrap()
}

/// The four rational special conditions of the generic box are
/// parameterised, on the condition identically and birationally.
#[test]
fn rational_special_conditions_are_parameterised() {
    let ring = generic_ring(QMal);
    for text in [
        "2*a1^2 - 2*a2^2 + 3*a3^2",
        "a1^2*a2^2 + a1^2*a3^2 - a2^2*a3^2",
        "a1^2*a2^2 - a1^2*a3^2 + a2^2*a3^2",
        "a1^2*a2^2 - a1^2*a3^2 - a2^2*a3^2",
    ] {
        let f = parse(&ring, text).unwrap();
        let p = rational_curve(&ring, &f).unwrap().unwrap_or_else(|| panic!("{text} is rational"));
        assert!(p.on_condition && p.birational && p.rank3, "{text}: {:?}", p.texts());
        assert_eq!(p.inverse, text.contains("a1^2*a2^2"), "{text}");
        // A wrong parameterisation (a1 + 1) does not lie on it.
        let tr = &p.ring;
        let mut subs: Vec<_> = (0..4).map(|i| tr.gen(i)).collect();
        subs.extend(p.images.iter().cloned());
        subs[4] = tr.add(&subs[4], &tr.one());
        assert!(!ring.substitute(&f, tr, &subs).unwrap().is_zero(), "{text}");
    }
    // The inverse-size conic c2^2 + c3^2 = c1^2: sizes (2t^3 - 2t, 2t^3 + 2t, t^4 - 1), all positive for t > 1.
    let f = parse(&ring, "a1^2*a2^2 + a1^2*a3^2 - a2^2*a3^2").unwrap();
    let p = rational_curve(&ring, &f).unwrap().unwrap();
    assert_eq!(p.texts(), ["2*t^3 - 2*t", "2*t^3 + 2*t", "t^4 - 1"]);
    assert_eq!(admissible_text(&QMal, &p.dense()).unwrap(), "(1, +inf)");
}

/// Not rational curves: a binary form (two irrational planes), and a
/// conic without a rational point (x^2 + y^2 = 3 z^2).
#[test]
fn irrational_conditions_are_not_parameterised() {
    let ring = generic_ring(QMal);
    for text in ["a1^2 - 2*a3^2", "a1^2 + a2^2 - 3*a3^2", "a1^3 - a2*a3^2"] {
        let f = parse(&ring, text).unwrap();
        assert!(rational_curve(&ring, &f).unwrap().is_none(), "{text}");
    }
}

/// Scaling the sizes scales the model's rows by l^2 (A) and l^3 (c), on
/// both backends.
#[test]
fn the_linear_model_is_homogeneous_in_the_sizes() {
    assert!(model_is_homogeneous(QMal).unwrap());
    assert!(model_is_homogeneous(QNum).unwrap());
}

/// Exact admissibility: sizes (t, 1 - t, 1) are positive on (0, 1) only.
#[test]
fn admissible_roots_are_counted_exactly() {
    let k = QMal;
    let d = |c: &[i64]| c.iter().map(|v| k.from_i64(*v)).collect::<Vec<_>>();
    let sizes = vec![d(&[0, 1]), d(&[1, -1]), d(&[1])];
    assert_eq!(admissible_roots(&k, &sizes, &d(&[-1, 2])).unwrap().len(), 1);
    assert_eq!(admissible_roots(&k, &sizes, &d(&[-2, 1])).unwrap().len(), 0);
    // t^2 - 2: roots +-1.414, neither in (0, 1); 4t^2 - 2: one root 0.707.
    assert_eq!(admissible_roots(&k, &sizes, &d(&[-2, 0, 1])).unwrap().len(), 0);
    assert_eq!(admissible_roots(&k, &sizes, &d(&[-2, 0, 4])).unwrap().len(), 1);
    // A root where a size vanishes (t = 1) is not admissible.
    assert_eq!(admissible_roots(&k, &sizes, &d(&[-1, 1])).unwrap().len(), 0);
    assert_eq!(admissible_text(&k, &sizes).unwrap(), "(0, 1)");
}

/// Polynomial half-sizes: the generic box on the curve a = (t^2, t, 1),
/// then at t = 2, is the box with half-sizes (4, 2, 1).
#[test]
fn polynomial_half_sizes_substitute() {
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap());
    assert!(bx.is_affine());
    let tr = PolyRing::new(QMal, &["w", "x", "y", "z", "t"], Order::Block { first: 4 }).unwrap();
    let images = ["t^2", "t", "1"].map(|s| parse(&tr, s).unwrap());
    let curve = bx.on_curve(&tr, &images).unwrap();
    assert!(!curve.is_affine());
    assert_eq!(curve.half_texts(), ["t^2", "t", "1"]);
    let k = QMal;
    let point = curve.on_hyperplane(&[k.from_i64(-2), k.from_i64(1)]).unwrap();
    assert_eq!(point.half_texts(), ["4", "2", "1"]);
    assert!(point.names.is_empty());
}
