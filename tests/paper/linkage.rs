//! The mechanism as a value: the paper's cube, boxes and parallelepipeds
//! as constructors of one [`Mechanism`], and every defect of a bad
//! proposal listed at once.

use malachite_q::Rational;
use tetrapair::mechanism::frames::{edge_pairs, vertex, EdgePair, Frame, EDGE_LENGTH_SQUARED};
use tetrapair::mechanism::linkage::{Defect, Mechanism, RatPoint};

fn pt(v: [i64; 3]) -> RatPoint {
    v.map(Rational::from)
}

#[test]
fn cube_is_the_paper_frames() {
    let m = Mechanism::cube();
    assert!(m.is_valid());
    assert!(m.is_box());
    for i in 1..=4 {
        let p = vertex(Frame::P, i).map(Rational::from);
        let q = vertex(Frame::Q, i).map(Rational::from);
        assert_eq!(m.p(i), &p, "P{i}");
        assert_eq!(m.q(i), &q, "Q{i}");
    }
    assert_eq!(m.edge_pairs(), edge_pairs().as_slice());
    for (t, u) in m.edges() {
        assert_eq!(m.edge_length_squared(t, u), Rational::from(EDGE_LENGTH_SQUARED));
    }
}

#[test]
fn boxes_are_valid_and_bad_boxes_rejected() {
    let b = Mechanism::boxed(Rational::from(2), Rational::from(3), Rational::from(5)).unwrap();
    assert!(b.is_valid());
    assert_ne!(b, Mechanism::cube());
    assert_eq!(b.edge_length_squared(1, 2), Rational::from(4 + 9));
    assert!(Mechanism::boxed(Rational::from(0), Rational::from(1), Rational::from(1)).is_none());
    assert!(Mechanism::boxed(Rational::from(-1), Rational::from(1), Rational::from(1)).is_none());
}

#[test]
fn an_orthogonal_parallelepiped_is_the_box() {
    let m = Mechanism::parallelepiped(&pt([2, 0, 0]), &pt([0, 3, 0]), &pt([0, 0, 5])).unwrap();
    assert_eq!(m, Mechanism::boxed(Rational::from(2), Rational::from(3), Rational::from(5)).unwrap());
    let s = Mechanism::parallelepiped(&pt([2, 0, 0]), &pt([0, 2, 0]), &pt([1, 0, 2])).unwrap();
    assert!(!s.is_box() && s.is_valid());
    assert_eq!(
        Mechanism::parallelepiped(&pt([1, 0, 0]), &pt([0, 1, 0]), &pt([1, 1, 0])),
        Err(vec![Defect::FlatParallelepiped])
    );
}

#[test]
fn every_defect_is_listed() {
    let c = Mechanism::cube();
    let p: Vec<RatPoint> = (1..=4).map(|i| c.p(i).clone()).collect();
    let mut q: Vec<RatPoint> = (1..=4).map(|i| c.q(i).clone()).collect();
    q[1] = q[0].clone();
    let pairs = vec![
        EdgePair { r: 1, s: 2, t: 3, u: 4 },
        EdgePair { r: 1, s: 2, t: 3, u: 4 },
        EdgePair { r: 1, s: 3, t: 1, u: 2 },
        EdgePair { r: 1, s: 5, t: 1, u: 3 },
        EdgePair { r: 1, s: 2, t: 1, u: 4 },
    ];
    let err = Mechanism::new(p, q, pairs).unwrap_err();
    assert_eq!(err.len(), 4, "{err:?}");
    assert!(matches!(err[0], Defect::DuplicatePair { .. }));
    assert!(err.iter().any(|d| matches!(d, Defect::DegenerateEdge { frame: Frame::Q, .. })));
    assert!(err.iter().any(|d| matches!(d, Defect::NoSuchVertex { index: 5, .. })));
    assert!(err.iter().any(|d| matches!(d, Defect::NotCoplanar { .. })));
    assert_eq!(Mechanism::new(vec![], vec![], vec![]).unwrap_err().len(), 3);
}
