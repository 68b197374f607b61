//! The generic physical range (issue #12 §4, `mechanism::boxed::range`):
//! on the cube it agrees with the cube's closed-form range
//! (`mechanism::range`, claim C18) on coordinate, in-plane, face-diagonal
//! and body-diagonal axes, on both rational backends; negative controls (a
//! wrong translation is rejected, an axis off the component is rejected);
//! a non-cube box.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::range::{box_range, motion_along, range_along, Rejection};
use tetrapair::mechanism::boxed::{self, BoxSpec};
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::mechanism::range::range;

fn analyse<Q: RationalField>(text: &str, q: Q) -> boxed::BoxAnalysis<Q> {
    boxed::analyse(&BoxSpec::parse(text).unwrap(), q, &ManifoldBudget::default()).unwrap()
}

fn axis(a: &str) -> [String; 3] {
    let v: Vec<String> = a.split(',').map(|s| s.trim().to_string()).collect();
    v.try_into().unwrap()
}

const AXES: [&str; 9] =
    ["0, 0, 1", "1, 0, 0", "0, -2, 0", "1, 2, 0", "0, 1, 3", "-3, 0, 1", "1, 1, 0", "1, 1, 1", "1, -1, 1"];

/// The cube's kinds that the generic engine names by what meets: TV is the
/// type 2 name of a single vertex coincidence.
fn generic_kind(kind: &str) -> &str {
    match kind {
        "TV" => "vertex coincidence",
        k => k,
    }
}

fn agrees_on_cube<Q: RationalField>(q: Q) {
    let an = analyse("2, 2, 2", q.clone());
    let sys = constraints::derive(q).unwrap();
    for a in AXES {
        let cube = range(&sys, &axis(a)).unwrap();
        let generic = box_range(&an, &axis(a)).unwrap();
        assert_eq!(generic.tan_half, cube.tan_half, "{a}");
        assert_eq!(generic.ends_at.coincident, cube.ends_at.coincident, "{a}");
        assert_eq!(generic.ends_at.kind, generic_kind(cube.ends_at.kind), "{a}");
        assert!((generic.theta_max_deg - cube.theta_max_deg).abs() < 1e-9, "{a}");
        assert_eq!(generic.physical_just_inside, Some(true), "{a}");
        assert_eq!(generic.not_physical_just_outside, Some(true), "{a}");
        assert!(generic.end_pose_exact, "{a}");
        assert!(generic.alternatives.is_empty(), "{a}");
    }
}

#[test]
fn cube_range_agrees_with_the_closed_forms_malachite() {
    agrees_on_cube(QMal);
}

#[test]
fn cube_range_agrees_with_the_closed_forms_num() {
    agrees_on_cube(QNum);
}

#[test]
fn cube_families_are_the_components() {
    let an = analyse("2, 2, 2", QMal);
    let f = |a: &str| box_range(&an, &axis(a)).unwrap().family;
    assert_eq!(f("0, 0, 1"), "type I yz = type I zx");
    assert_eq!(f("1, 2, 0"), "type I xy");
    assert_eq!(f("1, 1, 1"), "type 3 e=(1,1,1)");
}

#[test]
fn wrong_translation_is_rejected_and_moves_the_end() {
    let an = analyse("2, 2, 2", QMal);
    let k = QMal;
    let i = an.components.iter().position(|c| c.name == "type I xy").unwrap();
    let prime = &an.analysis.cases.components[i].piece.prime;
    let p = &an.components[i].proof;
    let a = [k.from_i64(1), k.from_i64(2), k.from_i64(0)];
    // The derived translation is a motion, and ends where the cube's does.
    let good =
        motion_along(&an.system, (&an.model.ring, &prime.basis), (&p.chart.ring, &p.num, &p.den), &a).unwrap().unwrap();
    let end = range_along(&an.system, &good).unwrap().unwrap().end.unwrap();
    assert_eq!(end.coincident, vec![(2, 1)]);
    // Twice the translation: rejected, a coplanarity condition fails.
    let r = &p.chart.ring;
    let doubled = p.num.clone().map(|n| r.scale(&n, &k.from_i64(2)));
    let bad = motion_along(&an.system, (&an.model.ring, &prime.basis), (r, &doubled, &p.den), &a).unwrap();
    match bad {
        Err(Rejection::ConditionFails { condition, residual }) => {
            assert!(condition.contains('|'), "{condition}");
            assert_ne!(residual, "0");
        }
        other => panic!("a doubled translation must be rejected, got {other:?}"),
    }
    // The zero translation with the same rotations: rejected too.
    let zero = p.num.clone().map(|_| tetrapair::poly::Poly::zero());
    let bad = motion_along(&an.system, (&an.model.ring, &prime.basis), (r, &zero, &p.den), &a).unwrap();
    assert!(matches!(bad, Err(Rejection::ConditionFails { .. })), "{bad:?}");
    // An axis off the plane z = 0 is not on the component.
    let off = [k.from_i64(1), k.from_i64(2), k.from_i64(1)];
    let bad = motion_along(&an.system, (&an.model.ring, &prime.basis), (r, &p.num, &p.den), &off).unwrap();
    assert!(matches!(bad, Err(Rejection::NotOnComponent { .. })), "{bad:?}");
}

#[test]
fn non_cube_box_ranges() {
    let an = analyse("2, 3, 4", QMal);
    for a in ["0, 0, 1", "1, 0, 0", "1, 2, 0", "0, 1, 1", "1, 1, 0"] {
        let r = box_range(&an, &axis(a)).unwrap();
        assert!(r.theta_max_deg > 0.0 && r.theta_max_deg <= 180.0, "{a}: {r:?}");
        assert_eq!(r.physical_just_inside, Some(true), "{a}");
        assert_eq!(r.not_physical_just_outside, Some(true), "{a}");
    }
    // The body diagonal is on no component through BP of this box.
    let e = box_range(&an, &axis("1, 1, 1")).unwrap_err().to_string();
    assert!(e.contains("type I yz") && e.contains("no component through BP"), "{e}");
}
