//! The boxes (√2, √2, 1), (1, √2, √2), (√2, 1, √2) by Galois descent to
//! Q (issue #12, claim B03's special box a1 = a2, a1² = 2·a3²): the
//! descent identity, its negative controls, perturbed boxes, both
//! backends, and the component list.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::descent::{
    analyse_descent, analyse_sqrt2_box, descend, descend_with, original_residuals, sample_check, sqrt2_half_sizes,
    Sqrt2Size,
};
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::poly::groebner::normal_form;
use tetrapair::poly::parse;

fn half<Q: RationalField>(k: &Q, v: [(i64, i64, i64); 3]) -> [Sqrt2Size<Q::Elem>; 3] {
    // (p_num, p_den, q): p + q·√2 with p = p_num/p_den.
    v.map(|(n, d, q)| [k.from_ratio(n, d).unwrap(), k.from_i64(q)])
}

/// The descent identity M′ = T·M holds for each axis, on both backends,
/// with det T ≠ 0.
#[test]
fn the_descent_identity_holds_for_each_axis() {
    for axis in 0..3 {
        let d = descend(QMal, &sqrt2_half_sizes(&QMal, axis), axis).unwrap();
        assert!(d.check.holds(), "axis {axis}: {}", d.check.text());
        assert_eq!(d.check.entries, 24);
        assert!(d.check.det_t_nonzero && d.check.failures.is_empty());
        let e = descend(QNum, &sqrt2_half_sizes(&QNum, axis), axis).unwrap();
        assert_eq!(d.check, e.check, "axis {axis}");
        // The descended model has rational rows and n2' = w^2 + 2X^2 + 2Y^2 + z^2 (scaled coordinates).
        let r = &d.model.ring;
        let n2 = r.fmt_elem(&d.model.n2);
        let expected = ["w^2 + x^2 + 2*Y^2 + 2*Z^2", "w^2 + 2*X^2 + y^2 + 2*Z^2", "w^2 + 2*X^2 + 2*Y^2 + z^2"];
        assert_eq!(n2, expected[axis]);
    }
}

/// Negative controls: a T with one sign flipped, and the box (√2, √2, 1)
/// descended along the wrong axis, are rejected with the failing entries
/// shown; nothing is then analysed and the verdict is not proved.
#[test]
fn a_wrong_descent_is_rejected() {
    let h = sqrt2_half_sizes(&QMal, 2);
    let flip = |r: &tetrapair::poly::PolyRing<QMal>, mut t: Vec<Vec<tetrapair::poly::Poly<_>>>| {
        t[2][2] = r.neg(&t[2][2]);
        t
    };
    let d = descend_with(QMal, &h, 2, Some(&flip)).unwrap();
    assert!(!d.check.holds());
    assert!(!d.check.failures.is_empty());
    assert!(d.check.failures.iter().all(|f| f.starts_with("row P1P4")), "{:?}", d.check.failures);
    assert!(d.check.text().contains("does not hold"), "{}", d.check.text());
    // The wrong axis: the rows keep a √2 part.
    for axis in [0, 1] {
        let d = descend(QMal, &h, axis).unwrap();
        assert!(!d.check.holds(), "axis {axis}");
        assert!(d.check.failures.iter().any(|f| f.contains("sqrt2")), "{:?}", d.check.failures);
        let a = analyse_descent(QMal, &h, axis, &ManifoldBudget::default()).unwrap();
        assert!(!a.proved() && a.components.is_empty() && a.cases.is_none());
        assert!(a.text().contains("not analysed"), "{}", a.text());
        let reasons = a.unproved_reasons();
        assert!(reasons.iter().any(|r| r.contains("does not hold")), "{reasons:?}");
    }
}

/// Perturbed boxes change the verdict: (3/2, 3/2, 1) does not descend
/// along the same path; (√2, √2, 2) descends (a square face, but off the
/// quartic 1/a3² = 1/a1² + 1/a2²) and has the square face's 8
/// components, not 12: no isolated rotations.
#[test]
fn perturbed_boxes_change_the_verdict() {
    let b = ManifoldBudget::default();
    let rational = half(&QMal, [(3, 2, 0), (3, 2, 0), (1, 1, 0)]);
    let a = analyse_descent(QMal, &rational, 2, &b).unwrap();
    assert!(!a.descent_holds() && !a.proved());
    let off = half(&QMal, [(0, 1, 1), (0, 1, 1), (2, 1, 0)]);
    let a = analyse_descent(QMal, &off, 2, &b).unwrap();
    assert!(a.proved(), "{}", a.text());
    assert_eq!(a.components.len(), 8, "{}", a.text());
    assert!(a.components.iter().all(|c| c.rank != 2), "{}", a.text());
    let on = analyse_sqrt2_box(2, QMal, &b).unwrap();
    assert!(on.unproved_reasons().is_empty(), "{:?}", on.unproved_reasons());
    assert_eq!(on.components.iter().filter(|c| c.rank == 2).count(), 4);
}

/// A component's translation with one sign flipped (unique
/// translations), or shifted by a unit vector (every component: some
/// direction leaves the admissible family), is rejected by the twelve
/// original residuals.
#[test]
fn a_wrong_translation_is_rejected() {
    let h = sqrt2_half_sizes(&QMal, 2);
    let a = analyse_sqrt2_box(2, QMal, &ManifoldBudget::default()).unwrap();
    assert!(a.proved());
    for c in &a.components {
        let p = &c.proof;
        let r = &p.chart.ring;
        let fails = |num: &[tetrapair::poly::Poly<_>; 3]| {
            original_residuals(&p.chart, &h, 2, num, &p.den).unwrap().iter().any(|(_, q)| !q.is_zero())
        };
        assert!(!fails(&p.num), "{}", c.name);
        if c.rank == 3 {
            let j = (0..3).find(|&j| !p.num[j].is_zero()).unwrap();
            let mut num = p.num.clone();
            num[j] = r.neg(&num[j]);
            assert!(fails(&num), "{}: a flipped sign passed", c.name);
        }
        let shifted: Vec<bool> = (0..3)
            .map(|j| {
                let mut num = p.num.clone();
                num[j] = r.add(&num[j], &p.den);
                fails(&num)
            })
            .collect();
        // At most 3 − rank unit directions lie in the admissible family.
        assert!(shifted.iter().filter(|f| !**f).count() <= 3 - c.rank, "{}: {shifted:?}", c.name);
        assert!(shifted.iter().any(|f| *f), "{}", c.name);
        // The exact sampled check in Q(sqrt(2)) rejects the shifted translation too.
        if let Some((_, ok)) = &c.sample {
            assert!(ok, "{}", c.name);
            let j = shifted.iter().position(|f| *f).unwrap();
            let mut wrong = p.clone();
            wrong.num[j] = r.add(&wrong.num[j], &wrong.den);
            let (pt, ok) = sample_check(&wrong, &h, 2, 7).unwrap().unwrap();
            assert!(!ok, "{}: a wrong translation passed the sampled check at {pt}", c.name);
        }
    }
}

/// The four isolated rotations (rank 2, the quartic's components) are
/// quarter-turns, cos(theta) = 0, i.e. w^2 = x^2 + y^2 + z^2 (in the
/// descended coordinates w^2 = 2X^2 + 2Y^2 + z^2), about axes in the xy
/// plane; the other components are not.
#[test]
fn the_isolated_rotations_are_quarter_turns() {
    let a = analyse_sqrt2_box(2, QMal, &ManifoldBudget::default()).unwrap();
    let r = &a.descent.model.ring;
    let quarter = parse(r, "w^2 - 2*X^2 - 2*Y^2 - z^2").unwrap();
    let z = parse(r, "z").unwrap();
    for (c, sc) in a.components.iter().zip(&a.cases.as_ref().unwrap().components) {
        let basis = &sc.piece.prime.basis;
        let is_quarter = normal_form(r, &quarter, basis).unwrap().is_zero();
        assert_eq!(is_quarter, c.rank == 2, "{}", c.name);
        if c.rank == 2 {
            assert!(normal_form(r, &z, basis).unwrap().is_zero(), "{}", c.name);
        }
    }
}

/// Bad input is an error, never a panic or a pass.
#[test]
fn bad_input_is_an_error() {
    let b = ManifoldBudget::default();
    assert!(analyse_sqrt2_box(3, QMal, &b).is_err());
    let zero = half(&QMal, [(0, 1, 0), (0, 1, 1), (1, 1, 0)]);
    assert!(descend(QMal, &zero, 2).is_err());
    // 1 - sqrt(2) < 0.
    let negative = half(&QMal, [(1, 1, -1), (0, 1, 1), (1, 1, 0)]);
    assert!(descend(QMal, &negative, 2).is_err());
    // 2 - sqrt(2) > 0 is accepted.
    let positive = half(&QMal, [(2, 1, -1), (0, 1, 1), (1, 1, 0)]);
    assert!(descend(QMal, &positive, 2).is_ok());
}

/// Both backends give the same texts for the three boxes; the three
/// boxes are permutations of one another (the same shapes, dimensions,
/// ranks), each proved with 12 components.
#[test]
fn the_backends_agree_and_the_permutations_match() {
    let b = ManifoldBudget::default();
    let mut shapes = Vec::new();
    for axis in 0..3 {
        let m = analyse_sqrt2_box(axis, QMal, &b).unwrap();
        let n = analyse_sqrt2_box(axis, QNum, &b).unwrap();
        assert_eq!(m.text(), n.text(), "axis {axis}");
        assert!(m.proved(), "axis {axis}: {}", m.text());
        assert_eq!(m.components.len(), 12);
        let mut s: Vec<(usize, usize, usize, bool)> = m
            .components
            .iter()
            .map(|c| (c.rotation_dimension, c.translation_dimension, c.rank, c.through_bp))
            .collect();
        s.sort_unstable();
        shapes.push(s);
    }
    assert_eq!(shapes[0], shapes[1]);
    assert_eq!(shapes[1], shapes[2]);
}

/// The component list of the box (√2, √2, 1).
#[test]
fn the_components_of_the_sqrt2_box() {
    let a = analyse_sqrt2_box(2, QMal, &ManifoldBudget::default()).unwrap();
    assert_snap!("box_descent_sqrt2_sqrt2_1", a.text());
}

/// In the original coordinates the conjugation sqrt2 -> -sqrt2 only
/// relabels the box (P1 <-> P2, P3 <-> P4: the half-turn about z maps the
/// vertex set to itself, so no twist of q is needed): each row of
/// [A | c] of the box (sqrt2, sqrt2, 1) at the general q = (w, x, y, z)
/// goes to plus or minus the row of the relabelled edge pair, at the same
/// q. (In the scaled coordinates of the descent the rows are rational
/// outright.) A wrong relabelling (the identity) is rejected.
#[test]
fn conjugation_relabels_the_box() {
    use tetrapair::mechanism::boxed::descent::SQRT2;
    use tetrapair::mechanism::boxed::geometry::linear_rows;
    use tetrapair::poly::{Order, PolyRing};
    let rs = PolyRing::new(QMal, &["w", "x", "y", "z", SQRT2], Order::Grevlex).unwrap();
    let s = rs.gen(4);
    let rel = [rs.sub(&rs.mul(&s, &s), &rs.int(2))];
    let h = [s.clone(), s.clone(), rs.one()];
    let q = [rs.gen(0), rs.gen(1), rs.gen(2), rs.gen(3)];
    let red = |p: &tetrapair::poly::Poly<_>| normal_form(&rs, p, &rel).unwrap();
    let rows: Vec<_> =
        linear_rows(&rs, &h, &q).iter().map(|(a, c)| ([red(&a[0]), red(&a[1]), red(&a[2])], red(c))).collect();
    let conj_images = [rs.gen(0), rs.gen(1), rs.gen(2), rs.gen(3), rs.neg(&s)];
    let entries = |(a, c): &(tetrapair::mechanism::Vec3<_>, tetrapair::poly::Poly<_>)| {
        [a[0].clone(), a[1].clone(), a[2].clone(), c.clone()]
    };
    // Edge pairs in order 12, 13, 14, 23, 24, 34; the relabelling maps them to 12, 24, 23, 14, 13, 34.
    let matches = |perm: [usize; 6]| {
        (0..6).all(|i| {
            let conj: Vec<_> =
                entries(&rows[i]).iter().map(|p| red(&rs.substitute(p, &rs, &conj_images).unwrap())).collect();
            let target: Vec<_> = entries(&rows[perm[i]]).to_vec();
            let neg: Vec<_> = target.iter().map(|p| rs.neg(p)).collect();
            conj == target || conj == neg
        })
    };
    assert!(matches([0, 4, 3, 2, 1, 5]));
    assert!(!matches([0, 1, 2, 3, 4, 5]));
}
