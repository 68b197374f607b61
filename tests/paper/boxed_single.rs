//! Issue #25 §1: a component that is a single rotation prints its axis
//! and angle and its translations as point + span
//! ([`boxed::single`]): the known answer at the box 24 × 40 × 30 (a
//! quarter-turn about (0, 4, −3)/5 with the translations
//! (12, −20, 0) + t·(0, 4, −3)), the axis and angle checked against the
//! rotation matrix (R·axis = axis, trace R = 1 + 2 cos θ), and negative
//! controls (a moved point, a wrong direction, a wrong angle) that the
//! check rejects.

use tetrapair::field::{QMal, Ring};
use tetrapair::mechanism::boxed::single::{check, sqrt_int};
use tetrapair::mechanism::boxed::{self, BoxSpec};
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::mechanism::rotation::rotation;
use tetrapair::poly::{Order, PolyRing};

#[test]
fn box_24_40_30_single_rotations_are_quarter_turns_with_a_line_of_translations() {
    let spec = BoxSpec::parse("24, 40, 30").unwrap();
    let an = boxed::analyse(&spec, QMal, &ManifoldBudget::default()).unwrap();
    let singles: Vec<_> = an.components.iter().filter_map(|c| c.single.as_ref().map(|s| (c, s))).collect();
    // Four point components (rank 2) and the three half-turns CBP.
    assert_eq!(singles.len(), 7);
    let (c, s) = singles[0];
    assert_eq!(c.rotations, ["w + 5/3*z", "x", "y + 4/3*z"]);
    assert!(s.holds && c.proved());
    assert_eq!(s.rotation_text(), "a turn of 90.000000° about (0, 4, -3) (right-handed): cos θ = 0, tan(θ/2) = 1");
    assert_eq!(s.translation_text(), "b = (12, -20, 0) + t*(0, 4, -3)");
    assert!(s.along_axis());
    let k = QMal;
    let ints = |v: &[malachite_q::Rational]| v.iter().map(|x| k.fmt_elem(x)).collect::<Vec<_>>().join(",");
    assert_eq!(ints(&s.quaternion), "5,0,4,-3");
    // The half-turns: θ = 180°, no tan(θ/2), a plane of translations.
    for (_, h) in &singles[4..] {
        assert_eq!(h.cos_text(), "-1");
        assert!(h.tan_half.is_none() && h.span.len() == 2 && h.holds);
    }
    // Every single rotation against its matrix: R·axis = n2·axis and
    // trace M = n2·(1 + 2 cos θ).
    let r = PolyRing::new(k, &["u"], Order::Grevlex).unwrap();
    for (_, s) in &singles {
        let q: [_; 4] = std::array::from_fn(|i| r.constant(s.quaternion[i].clone()));
        let rot = rotation(&r, &q);
        let n2 = r.as_constant(&rot.n2).unwrap();
        let at = |i: usize, j: usize| r.as_constant(&rot.m[i][j]).unwrap();
        for i in 0..3 {
            let ra = (0..3).fold(k.zero(), |acc, j| k.add(&acc, &k.mul(&at(i, j), &s.axis[j])));
            assert_eq!(ra, k.mul(&n2, &s.axis[i]), "R·axis = axis");
        }
        let trace = k.add(&k.add(&at(0, 0), &at(1, 1)), &at(2, 2));
        assert_eq!(trace, k.mul(&n2, &k.add(&k.one(), &k.mul(&k.from_i64(2), &s.cos))));
    }
}

#[test]
fn a_wrong_single_rotation_or_translation_line_is_rejected() {
    let spec = BoxSpec::parse("24, 40, 30").unwrap();
    let an = boxed::analyse(&spec, QMal, &ManifoldBudget::default()).unwrap();
    let s = an.components.iter().find_map(|c| c.single.as_ref()).expect("a single rotation");
    let (m, k) = (&an.mechanism, QMal);
    assert!(check(m, &k, &s.quaternion, &s.point, &s.span).unwrap());
    // The point moved by 1 in x.
    let mut p = s.point.clone();
    p[0] = k.add(&p[0], &k.one());
    assert!(!check(m, &k, &s.quaternion, &p, &s.span).unwrap());
    // A direction across the axis.
    let d = [[k.one(), k.zero(), k.zero()]];
    assert!(!check(m, &k, &s.quaternion, &s.point, &d).unwrap());
    // Another angle about the same axis (w = 4 instead of 5).
    let mut q = s.quaternion.clone();
    q[0] = k.from_i64(4);
    assert!(!check(m, &k, &q, &s.point, &s.span).unwrap());
}

#[test]
fn square_roots_of_tan_half_theta_are_simplified() {
    use malachite_nz::integer::Integer;
    let n = |x: i64| Integer::from(x);
    assert_eq!(sqrt_int(&n(49)), (n(7), n(1)));
    assert_eq!(sqrt_int(&n(12)), (n(2), n(3)));
    assert_eq!(sqrt_int(&n(50)), (n(5), n(2)));
    assert_eq!(sqrt_int(&n(3 * 121 * 49)), (n(77), n(3)));
    assert_eq!(sqrt_int(&n(7)), (n(1), n(7)));
}
