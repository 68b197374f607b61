//! The box (√2, √2, 1) as a mechanism over K = Q(√2) (issue #23 item 2):
//! the one case analysis by rank over the number field, in the original
//! coordinates, against the twelve components the retired descent to Q
//! found (and an independent Singular recomputation agreed with); every
//! component's translation over K proved; both backends; negative
//! controls (a tampered prime, a tampered reality, a wrong coordinate at
//! the start pose, a wrong half-size, a flipped translation).

use malachite_q::Rational;
use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::over_field::{analyse_field_box, OverFieldAnalysis};
use tetrapair::mechanism::field_mechanism::FieldMechanism;
use tetrapair::mechanism::frames::EdgePair;
use tetrapair::mechanism::linkage::Defect;
use tetrapair::mechanism::manifold::number_field::holds_relation;
use tetrapair::mechanism::manifold::strata::Reality;
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::poly::groebner::quadratic::Quadratic;

/// The box with half-size 1 on `axis` and √2 on the other two, over Q(√2).
fn sqrt2_box<Q: RationalField>(k: Q, axis: usize) -> OverFieldAnalysis<Q> {
    let half = std::array::from_fn(|j| if j == axis { [k.one(), k.zero()] } else { [k.zero(), k.one()] });
    analyse_field_box(k, Quadratic::new(2).unwrap(), &half, &ManifoldBudget::default()).unwrap()
}

/// The primes of the kept components, as text.
fn primes<Q: RationalField>(an: &OverFieldAnalysis<Q>) -> Vec<String> {
    an.cases.components.iter().map(|c| format!("rank {}: {}", c.rank, c.piece.prime.to_text(&an.model.ring))).collect()
}

/// Every kept component of a box carries a translation over K, proved
/// (the twelve residuals zero modulo its prime), with the dimension split
/// and BP the descent to Q found before it was retired: three surfaces
/// through BP (2 + 0, rank 3), two curves (1 + 0, rank 3), four single
/// rotations with a line of translations (0 + 1, rank 2), three with a
/// plane (0 + 2, rank 1).
fn assert_proved_with_the_descents_split<Q: RationalField>(an: &OverFieldAnalysis<Q>, axis: usize) {
    let expected = [(3, (2, 0, 3, true)), (2, (1, 0, 3, false)), (4, (0, 1, 2, false)), (3, (0, 2, 1, false))];
    assert!(an.proved().unwrap(), "{}", an.text().unwrap());
    assert_eq!(an.components.len(), 12);
    let mut groups: Vec<(usize, (usize, usize, usize, bool))> = Vec::new();
    for c in &an.components {
        assert!(c.proved(), "axis {axis}: {}: {}", c.name, c.proof_text());
        assert_eq!(c.dimension, c.rotation_dimension + c.translation_dimension);
        let key = (c.rotation_dimension, c.translation_dimension, c.rank, c.through_bp);
        match groups.iter_mut().find(|(_, k)| *k == key) {
            Some((n, _)) => *n += 1,
            None => groups.push((1, key)),
        }
    }
    assert_eq!(groups, expected, "axis {axis}");
}

/// The twelve components of (√2, √2, 1), in the original coordinates: the
/// descent's list (its "rotations (original)", with y*sqrt2 = y*s), every
/// prime certified over K and every one with an exact real point at
/// s = +√2; decided; every component's translation over K proved, with
/// the descent's dimensions, ranks and BP, and named by its shape. The
/// other two axes have twelve as well, proved the same way.
#[test]
fn the_sqrt2_box_has_the_twelve_components_over_q_sqrt2() {
    let an = sqrt2_box(QMal, 2);
    assert_proved_with_the_descents_split(&an, 2);
    assert_eq!(an.components[0].name, "surface of rotations on x = 0, rank 3");
    assert_eq!(an.components[3].name, "curve of rotations on x + y = 0 and a quadric, rank 3");
    assert_eq!(an.components[5].name, "point of rotations on w + y*s = 0 and x + y = 0 and z = 0, rank 2");
    let expected = [
        "rank 3: [x, s^2 - 2]",
        "rank 3: [y, s^2 - 2]",
        "rank 3: [z, s^2 - 2]",
        "rank 3: [w^2 - 2*y^2 + 3*z^2, x + y, s^2 - 2]",
        "rank 3: [w^2 - 2*y^2 + 3*z^2, x - y, s^2 - 2]",
        "rank 2: [w + y*s, x + y, z, s^2 - 2]",
        "rank 2: [w + y*s, x - y, z, s^2 - 2]",
        "rank 2: [w - y*s, x + y, z, s^2 - 2]",
        "rank 2: [w - y*s, x - y, z, s^2 - 2]",
        "rank 1: [w, x, y, s^2 - 2]",
        "rank 1: [w, x, z, s^2 - 2]",
        "rank 1: [w, y, z, s^2 - 2]",
    ];
    assert_eq!(primes(&an), expected);
    assert!(an.decided().unwrap(), "{}", an.text().unwrap());
    for c in &an.cases.components {
        match &c.piece.reality {
            Reality::Point(p) => {
                assert!(p.admissible());
                assert!(p.approx[4] > 1.41 && p.approx[4] < 1.42, "s = +sqrt2 at the point: {:?}", p.approx);
            }
            other => panic!("no real point: {other:?}"),
        }
    }
    assert_eq!(an.cases.discarded.len(), 3);
    for axis in 0..2 {
        let other = sqrt2_box(QMal, axis);
        assert_eq!(other.cases.components.len(), 12, "axis {axis}");
        assert_proved_with_the_descents_split(&other, axis);
    }
}

/// malachite and num: the same text, byte for byte.
#[test]
fn backends_agree_on_the_sqrt2_box() {
    assert_eq!(sqrt2_box(QMal, 2).text().unwrap(), sqrt2_box(QNum, 2).text().unwrap());
}

/// Negative controls: a prime without s² − 2 is no prime over K; a
/// component whose real point is removed leaves reality undecided; a
/// wrong sign on one row of the model changes the list.
#[test]
fn tampered_analyses_are_rejected() {
    let an = sqrt2_box(QMal, 2);
    let field = Quadratic::new(2).unwrap();
    let r = &an.model.ring;
    let p = &an.cases.components[0].piece.prime;
    assert!(holds_relation(&field, r, &p.basis).unwrap());
    let dropped: Vec<_> = p.basis.iter().filter(|g| **g != field.relation(r)).cloned().collect();
    assert!(!holds_relation(&field, r, &dropped).unwrap(), "the basis [x] alone is accepted");
    let mut tampered = an.clone();
    tampered.cases.components[5].piece.reality = Reality::Undecided;
    assert!(!tampered.decided().unwrap(), "a component without a real point is accepted");
    let mut flipped = an.clone();
    flipped.model = an.model.with_flipped_c(0);
    let ff = tetrapair::mechanism::manifold::with_factorer(|f| {
        tetrapair::mechanism::manifold::number_field::case_analysis_over(
            &field,
            &flipped.model,
            f,
            &tetrapair::poly::groebner::Options::default(),
        )
    })
    .unwrap();
    let wrong: Vec<String> =
        ff.components.iter().map(|c| format!("rank {}: {}", c.rank, c.piece.prime.to_text(r))).collect();
    assert_ne!(wrong, primes(&an), "the flipped model gives the same list");
}

/// The box (√2, √2, 1) as frames over Q(√2) is accepted at its start
/// pose; with one coordinate wrong (P4 = (√2, √2, 2)) a pair is not
/// coplanar, and the defect names it with its determinant in K.
#[test]
fn a_wrong_coordinate_is_refused_at_the_start_pose() {
    let c = |p: i64, r: i64| [Rational::from(p), Rational::from(r)];
    let signs = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1], [1, 1, 1]];
    let half = [c(0, 1), c(0, 1), c(1, 0)];
    let p: Vec<_> = signs
        .iter()
        .map(|s| std::array::from_fn(|i| [&half[i][0] * Rational::from(s[i]), &half[i][1] * Rational::from(s[i])]))
        .collect();
    let q: Vec<_> = p.iter().map(|v: &[[Rational; 2]; 3]| v.clone().map(|[a, b]| [-a, -b])).collect();
    let mut pairs = Vec::new();
    for r in 1..=4 {
        for s in r + 1..=4 {
            let rest: Vec<usize> = (1..=4).filter(|&i| i != r && i != s).collect();
            pairs.push(EdgePair { r, s, t: rest[0], u: rest[1] });
        }
    }
    let m = FieldMechanism::new(2, p.clone(), q.clone(), pairs.clone()).unwrap();
    assert!(m.is_valid());
    assert_eq!(m.coord_text(&m.p(4)[0]), "sqrt(2)");
    let mut bad = p.clone();
    bad[3][2] = c(2, 0);
    let err = FieldMechanism::new(2, bad, q.clone(), pairs.clone()).unwrap_err();
    assert!(
        err.iter()
            .any(|d| matches!(d, Defect::NotCoplanar { pair, .. } if pair.starts_with("P1P4") || pair.contains("P4"))),
        "{err:?}"
    );
    assert!(FieldMechanism::new(4, p, q, pairs).is_err(), "sqrt(4) is no field");
}

/// Negative controls of the proofs: the components of (√2, √2, 1) proved
/// against the frames of (√2, √2, 2) (a wrong half-size) are not all
/// proved, and the failing ones name their nonzero residuals; a
/// unique translation (rank 3) with its first coordinate's sign flipped
/// leaves a nonzero residual on every component where that coordinate is
/// not zero (at rank < 3 a free coordinate may flip within the family).
#[test]
fn a_wrong_half_size_or_translation_is_rejected() {
    use tetrapair::mechanism::boxed::geometry::Frames;
    use tetrapair::mechanism::boxed::proofs::residuals_on;
    let an = sqrt2_box(QMal, 2);
    let r = &an.model.ring;
    let s = r.gen(4);
    let wrong = Frames::of_box(r, &[s.clone(), s.clone(), r.int(2)]);
    let proofs = an.prove_on(&wrong).unwrap();
    let failed: Vec<_> = proofs.iter().filter(|c| !c.proved()).collect();
    assert!(!failed.is_empty(), "every component is proved for the wrong box");
    for c in &failed {
        let t = c.proof_text();
        assert!(t.contains("does not hold"), "{t}");
        for (name, _) in c.proof.residuals.iter().filter(|(_, r)| !r.is_zero()) {
            assert!(t.contains(&format!("{name}: ")), "{name} not named in {t}");
        }
    }
    assert!(
        failed.iter().any(|c| c.proof.residuals.iter().any(|(_, r)| !r.is_zero())),
        "no nonzero residual (a counterexample) among the failures"
    );
    let mut tampered = an.clone();
    tampered.components = proofs;
    assert!(!tampered.proved().unwrap() && tampered.failed());
    let mut flipped = 0;
    for c in an.components.iter().filter(|c| c.translation_dimension == 0) {
        let p = &c.proof;
        if p.num[0].is_zero() {
            continue;
        }
        let mut num = p.num.clone();
        num[0] = p.chart.ring.neg(&num[0]);
        let res = residuals_on(&p.chart, &num, &p.den).unwrap();
        assert!(res.iter().any(|(_, r)| !r.is_zero()), "{}: a flipped b1 passes", c.name);
        flipped += 1;
    }
    assert!(flipped >= 3, "{flipped}");
}
