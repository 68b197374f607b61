//! Issue #25 §1: the translation of least degree modulo the prime of a
//! box's genus-1 curve ([`boxed::least`]): the known answer at 2 × 4 × 6
//! (degree 4 over 4, D = 6(2y − 3z)(2y + 3z)(41y² − 31z²)), the same
//! function as the derivation's Cramer quotient there, the same bytes on
//! both backends, and negative controls (a wrong coefficient, a
//! denominator in the prime) that the check rejects.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::geometry::Frames;
use tetrapair::mechanism::boxed::least::{check, least_translation, LeastTranslation};
use tetrapair::mechanism::boxed::proofs::{prove, Chart};
use tetrapair::mechanism::boxed::{self, BoxSpec};
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::poly::groebner::normal_form;
use tetrapair::poly::parse::parse;
use tetrapair::poly::{Order, PolyRing};

fn curve<Q: RationalField>(text: &str, q: Q) -> boxed::BoxComponent<Q> {
    let an = boxed::analyse(&BoxSpec::parse(text).unwrap(), q, &ManifoldBudget::default()).unwrap();
    an.components.into_iter().find(|c| c.name.starts_with("curve of rotations on two quadrics")).expect("the curve")
}

fn least<Q: RationalField>(c: &boxed::BoxComponent<Q>) -> &LeastTranslation<Q> {
    c.least.as_ref().expect("a least degree translation")
}

#[test]
fn box_2_4_6_curve_translation_has_degree_4_over_4() {
    let c = curve("2, 4, 6", QMal);
    let l = least(&c);
    assert!(l.holds());
    assert_eq!((l.degree, l.cramer_degree), (4, 6));
    let r = &l.ring;
    let expected = parse(r, "6*(2*y - 3*z)*(2*y + 3*z)*(41*y^2 - 31*z^2)").unwrap();
    assert_eq!(l.den, expected);
    assert_eq!(
        l.text(),
        "b = (-1025*w*x*y^2 - 13015*y^3*z + 775*w*x*z^2 + 11215*y*z^3, \
         6560*w*y^3 + 5750*x*y^2*z - 4960*w*y*z^2 - 6200*x*z^3, \
         9225*x*y^3 - 5535*w*y^2*z - 9425*x*y*z^2 + 4185*w*z^3) / \
         (984*y^4 - 2958*y^2*z^2 + 1674*z^4)"
    );
    assert_eq!(c.translation(), Some(l.text()));
    assert!(c.proved());
    // The same function on the curve as the Cramer quotient num/den:
    // D·num_i − N_i·den lies in the prime.
    let p = &c.proof;
    for i in 0..3 {
        let diff = r.sub(&r.mul(&l.den, &p.num[i]), &r.mul(&l.num[i], &p.den));
        assert!(normal_form(r, &diff, &p.chart.ideal).unwrap().is_zero(), "coordinate {i}");
    }
    assert!(p.translation_text().len() > 2 * l.text().len(), "the least degree form is the short one");
}

#[test]
fn a_perturbed_least_degree_translation_is_rejected() {
    let c = curve("2, 4, 6", QMal);
    let l = least(&c);
    let r = &l.ring;
    let chart = &c.proof.chart;
    // One coefficient of N1 changed (-1025 -> -1024 on w*x*y^2).
    let mut bad = l.num.clone();
    bad[0] = r.add(&bad[0], &parse(r, "w*x*y^2").unwrap());
    let (res, den_nf) = check(chart, &bad, &l.den).unwrap();
    assert!(!den_nf.is_zero());
    assert!(res.iter().any(|(_, p)| !p.is_zero()), "a wrong coefficient of N1 passed");
    // One coefficient of D changed.
    let bad_den = r.add(&l.den, &parse(r, "y^2*z^2").unwrap());
    let (res, _) = check(chart, &l.num, &bad_den).unwrap();
    assert!(res.iter().any(|(_, p)| !p.is_zero()), "a wrong coefficient of D passed");
    // A denominator in the prime (N and D times an element of it) is
    // rejected by the denominator's normal form, whatever the residuals.
    let g = &chart.ideal[0];
    let mut worse = l.clone();
    worse.num = l.num.clone().map(|p| r.mul(&p, g));
    worse.den = r.mul(&l.den, g);
    (worse.residuals, worse.den_normal_form) = check(chart, &worse.num, &worse.den).unwrap();
    assert!(worse.den_normal_form.is_zero());
    assert!(!worse.holds());
}

/// The chart of the curve of `c` rebuilt over another backend from its
/// text (the prime's basis): the same generic code, run on num.
fn chart_on_num(c: &boxed::BoxComponent<QMal>, m: &tetrapair::mechanism::Mechanism) -> Chart<QNum> {
    let ring = PolyRing::new(QNum, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    let ideal = c.rotations.iter().map(|g| parse(&ring, g).unwrap()).collect();
    Chart {
        q: std::array::from_fn(|i| ring.gen(i)),
        frames: Frames::of_mechanism(&ring, m),
        ring,
        ideal,
        free: Vec::new(),
        rank: 3,
        conic: None,
    }
}

#[test]
fn least_degree_translation_is_the_same_on_both_backends() {
    let an = boxed::analyse(&BoxSpec::parse("2, 4, 6").unwrap(), QMal, &ManifoldBudget::default()).unwrap();
    let m = an.components.iter().find(|c| c.name.starts_with("curve of rotations on two quadrics")).unwrap();
    let p = prove(&chart_on_num(m, &an.mechanism)).unwrap();
    assert!(p.holds());
    let n = least_translation(&p).unwrap().expect("a least degree form on num");
    assert!(n.holds());
    assert_eq!(least(m).text(), n.text());
    assert_eq!(least(m).latex(), n.latex());
    assert_eq!(m.proof.translation_text(), p.translation_text());
}

#[test]
fn least_degree_translation_of_other_boxes() {
    // 6 x 8 x 24: degree 4 as well; 24 x 40 x 30 (whose curve meets the
    // point components): degree 3.
    for (b, d) in [("6, 8, 24", 4), ("24, 40, 30", 3)] {
        let c = curve(b, QMal);
        let l = least(&c);
        assert!(l.holds(), "{b}");
        assert_eq!(l.degree, d, "{b}");
    }
}
