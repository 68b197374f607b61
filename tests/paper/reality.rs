//! Reality decided exactly (issue #23, item 3): the generic boxes whose
//! genus-1 curve the searches missed list 7 components, proved; a prime
//! is set aside only with a certificate that a recheck accepts (a tampered
//! one is rejected); a prime whose reality is not decided stays listed and
//! the verdict is `open`.

use tetrapair::field::{QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::{self, BoxSpec};
use tetrapair::mechanism::manifold::reality::{certificate, exact_point, Certificate};
use tetrapair::mechanism::manifold::strata::{reality, Reality};
use tetrapair::mechanism::manifold::{linear_model, linear_model_for, LinearModel, ManifoldBudget};
use tetrapair::poly::groebner::decompose::Prime;
use tetrapair::poly::groebner::groebner;
use tetrapair::poly::Poly;

/// The six boxes of issue #23 whose curve was dropped before.
const BOXES: [&str; 6] = ["1/50, 2, 3", "2, 1/100, 3", "10^6, 2, 3", "2^64, 3, 4", "1, 100, 99", "24, 40, 30.002"];

fn analyse(text: &str) -> boxed::BoxAnalysis<QMal> {
    boxed::analyse(&BoxSpec::parse(text).unwrap(), QMal, &ManifoldBudget::default()).unwrap()
}

/// The prime of `gens` (its reduced Gröbner basis) of dimension `dim`.
fn prime<Q: RationalField>(model: &LinearModel<Q>, gens: &[Poly<Q::Elem>], dim: usize) -> Prime<Q::Elem> {
    Prime { basis: groebner(&model.ring, gens).unwrap(), dimension: dim, certified: false }
}

/// The box's linear model and the prime of its genus-1 curve, from the
/// formula over Q(a1, a2, a3) of `data/BOX_CLAIMS.md` at the half-sizes.
fn curve_of<Q: RationalField>(text: &str, q: Q) -> (LinearModel<Q>, Prime<Q::Elem>) {
    let mechanism = BoxSpec::parse(text).unwrap().mechanism().unwrap();
    let model = linear_model_for(&mechanism, q).unwrap();
    let r = &model.ring;
    let k = r.coeff();
    let a: Vec<Q::Elem> = mechanism
        .box_half_sizes()
        .expect("a box")
        .iter()
        .map(|h| k.mul(&k.from_rational(h), &k.from_rational(h)))
        .collect();
    let (a1, a2, a3) = (&a[0], &a[1], &a[2]);
    let sq = |i: usize, c: Q::Elem| r.scale(&r.mul(&r.gen(i), &r.gen(i)), &c);
    let sum = |ps: [Poly<Q::Elem>; 3]| ps.iter().fold(r.zero(), |s, p| r.add(&s, p));
    let f1 = sum([
        sq(0, k.mul(a1, &k.sub(a2, a3))),
        sq(2, k.neg(&k.mul(a3, &k.add(a1, a2)))),
        sq(3, k.mul(a2, &k.add(a1, a3))),
    ]);
    let f2 = sum([
        sq(1, k.mul(a1, &k.sub(a2, a3))),
        sq(2, k.neg(&k.mul(a2, &k.sub(a1, a3)))),
        sq(3, k.mul(a3, &k.sub(a1, a2))),
    ]);
    let p = prime(&model, &[f1, f2], 2);
    (model, p)
}

#[test]
fn two_of_the_six_boxes_list_seven_components_proved() {
    // End to end for two of them (the others take 2 s to 70 s each, most
    // of it in the searches that run before the exact procedure; their
    // reality step is tested below).
    for text in ["1/50, 2, 3", "1, 100, 99"] {
        let an = analyse(text);
        assert_eq!(an.components.len(), 7, "{text}: {}", tetrapair::cli::components::to_text(&an));
        let c = &an.components[3];
        assert_eq!(c.name, "curve of rotations on two quadrics, rank 3", "{text}");
        assert!(c.real && c.reality.starts_with("exact real point"), "{text}: {}", c.reality);
        assert!(an.analysis.cases.reality_unknown().is_empty(), "{text}");
        assert!(an.proved(), "{text}");
        let out = tetrapair::cli::components::to_text(&an);
        assert!(out.contains("7 components") && out.contains("verdict: proved"), "{out}");
    }
}

#[test]
fn the_curve_of_every_box_has_an_exact_real_point_of_rank_three() {
    // The exact procedure (the cell decomposition of reality::exact_point,
    // which `reality` runs where the searches find nothing) on the curve.
    for text in BOXES {
        let (model, p) = curve_of(text, QMal);
        let pt = exact_point(&model, &p.basis, p.dimension).unwrap().unwrap_or_else(|| panic!("{text}: no point"));
        assert_eq!((pt.rank_a, pt.rank_ac), (3, 3), "{text}: {pt:?}");
        assert!(pt.approx.iter().any(|v| *v != 0.0), "{text}: q = 0");
    }
    // Both backends print the same point.
    let (model, p) = curve_of("24, 40, 30.002", QMal);
    let a = exact_point(&model, &p.basis, p.dimension).unwrap().expect("a point");
    let (model_n, p_n) = curve_of("24, 40, 30.002", QNum);
    let b = exact_point(&model_n, &p_n.basis, p_n.dimension).unwrap().expect("a point");
    assert_eq!((a.coords, a.field, a.rank_a), (b.coords, b.field, b.rank_a));
}

#[test]
fn a_prime_with_a_definite_form_is_set_aside_only_with_its_certificate() {
    let model = linear_model(QMal).unwrap();
    let r = &model.ring;
    let k = r.coeff();
    let sq = |i: usize, c: i64| r.scale(&r.mul(&r.gen(i), &r.gen(i)), &k.from_i64(c));
    // w² + 2x² + 3y² + z²: positive definite, but n2 is not in the prime.
    let definite = [sq(0, 1), sq(1, 2), sq(2, 3), sq(3, 1)].iter().fold(r.zero(), |s, p| r.add(&s, p));
    let p = prime(&model, std::slice::from_ref(&definite), 3);
    let re = reality(&model, &p).unwrap();
    let Reality::Absent(cert) = &re else { panic!("{re:?}") };
    assert!(cert.check(r, &p.basis).unwrap());
    // Tampered: a coefficient changed (not in the prime) is rejected.
    let wrong = r.add(&definite, &sq(3, 1));
    assert!(!Certificate::DefiniteForm { form: wrong }.check(r, &p.basis).unwrap());
    // Tampered: an indefinite form in its own prime is rejected.
    let indefinite = [sq(0, 1), sq(1, 2), sq(2, -3), sq(3, 1)].iter().fold(r.zero(), |s, p| r.add(&s, p));
    let pi = prime(&model, std::slice::from_ref(&indefinite), 3);
    assert!(!Certificate::DefiniteForm { form: indefinite.clone() }.check(r, &pi.basis).unwrap());
    assert_eq!(certificate(r, &pi.basis).unwrap(), None);
    assert!(matches!(reality(&model, &pi).unwrap(), Reality::Point(_)));
    // Definite only on the subspace of the linear elements: x² + 2y² is
    // semi-definite in (w, x, y, z) but definite on w = z = 0, where the
    // prime (w, z, x² + 2y²) lives (n2 is not in it).
    let form = r.add(&sq(1, 1), &sq(2, 2));
    let p3 = prime(&model, &[form, r.gen(0), r.gen(3)], 1);
    let re3 = reality(&model, &p3).unwrap();
    let Reality::Absent(c3) = &re3 else { panic!("{re3:?}") };
    assert!(c3.check(r, &p3.basis).unwrap());
    // The same form is no certificate without the linear elements.
    let quadric: Vec<_> = p3.basis.iter().filter(|g| r.degree(g) == Some(2)).cloned().collect();
    assert_eq!(quadric.len(), 1, "{:?}", p3.basis);
    assert!(!c3.check(r, &quadric).unwrap());
    // In a case analysis a set-aside piece is rechecked: the genuine
    // certificate passes, a tampered one fails `reality_decided`.
    let ca = tetrapair::mechanism::manifold::ManifoldBudget::default().cases(&model).unwrap();
    let mut with = ca.clone();
    let piece = tetrapair::mechanism::manifold::strata::Piece { prime: p.clone(), reality: re.clone() };
    with.discarded.push((3, piece.clone()));
    assert!(with.reality_decided(&model).unwrap());
    let mut bad = piece;
    bad.reality = Reality::Absent(Certificate::DefiniteForm { form: r.add(&definite, &sq(0, 1)) });
    with.discarded.push((3, bad));
    assert!(!with.reality_decided(&model).unwrap());
}

#[test]
fn a_prime_whose_reality_is_not_decided_stays_listed_and_the_verdict_is_open() {
    // The Fermat quartic w⁴ + x⁴ + y⁴ + z⁴ = 0 has no real point but
    // q = 0, but no quadratic form is in its prime (no certificate of the
    // kinds implemented) and no search or cell decomposition can find a
    // point: its reality is not decided, honestly.
    let model = linear_model(QMal).unwrap();
    let r = &model.ring;
    let f = (0..4).fold(r.zero(), |s, i| r.add(&s, &r.pow(&r.gen(i), 4)));
    let p = prime(&model, &[f], 3);
    assert_eq!(reality(&model, &p).unwrap(), Reality::Undecided);
    // Such a piece is kept in the list, and the box's verdict is open.
    let mut an = analyse("2, 4, 6");
    assert!(an.proved());
    an.analysis.cases.components[3].piece.reality = Reality::Undecided;
    assert!(!an.proved());
    let out = tetrapair::cli::components::to_text(&an);
    assert!(out.contains("verdict: open") && out.contains("is not decided"), "{out}");
}
