//! The box's components with no rational chart, proved over the function
//! field Q(a) (issue #12 §3, [`tetrapair::mechanism::boxed::curve`]): the
//! curve of rotations on two quadrics of the generic box (genus 1, no
//! rational parameterisation), its derived translation b(q) (snapshot),
//! negative controls (a perturbed quadric, a perturbed translation, each
//! rejected with a nonzero normal form), and the specialisation of b at
//! the numeric box 1 × 2 × 3, where it must be the translation the
//! numeric pipeline derives (the same rational function on the curve);
//! its least degree form over Q(a) (snapshot), checked there, with a
//! perturbed coefficient rejected.

use tetrapair::field::{Field, QMal, QNum, RationalField, Ring};
use tetrapair::mechanism::boxed::curve::{normal_form, prove_on_field, FieldCurve, FieldProof};
use tetrapair::mechanism::boxed::function_field::{analyse_with, ParamBox};
use tetrapair::mechanism::boxed::least_params::{check_on_field, least_on_field, FieldLeast};
use tetrapair::mechanism::boxed::{self, BoxSpec};
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::poly::groebner::normal_form as groebner_nf;

/// The generic box's curve on two quadrics, over Q(a1, a2, a3) (the
/// analysis alone, no special cases), on the field `k`.
fn generic_curve<Q: RationalField>(k: Q) -> FieldCurve<Q> {
    let opts = ManifoldBudget::default().groebner();
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap());
    let f = analyse_with(&bx, k, &opts, 0).unwrap();
    let c = f.components.iter().find(|c| c.rank == 3 && c.prime.basis.len() == 2).expect("the curve");
    assert_eq!(c.rotation_dimension(), 1);
    FieldCurve { ring: f.ring.clone(), basis: c.prime.basis.clone(), half: bx.half_polys(&f.ring), rank: c.rank }
}

#[test]
fn generic_curve_proved_over_the_function_field() {
    let curve = generic_curve(QMal);
    let r = &curve.ring;
    let quadrics: Vec<String> = curve.basis.iter().map(|g| r.fmt_elem(g)).collect();
    let p = prove_on_field(&curve).unwrap();
    assert!(p.holds(), "{:?}", p.counterexample());
    assert!(p.rank_exact && p.free.is_empty() && !p.den_normal_form.is_zero());
    assert_eq!(p.residuals.len(), 12);
    let out = format!(
        "rotations: [{}]\n{}\n{}\n{}\n",
        quadrics.join(", "),
        p.minor_text(),
        p.translation_text(),
        p.translation_latex()
    );
    assert_snap!("symbolic_curve_translation_abc", out);
    // The Cramer quotient in lowest terms is shorter here than its normal
    // form modulo the prime (whose coefficients grow in a).
    assert!(!p.modulo);
    lazy_normal_form_agrees(&p);
    negative_controls(&curve, &p);
    specialises_to_the_numeric_translation(&p);
    least_degree_form(&p);
}

/// The translation of least degree over Q(a) (issue #25 §1): degree 4
/// in q against the Cramer quotient's 6, checked over Q(a) (snapshot), in
/// canonical form; one coefficient changed, the check rejects it with a
/// named residual; at 1 × 2 × 3 it is the same function on the curve as
/// the numeric pipeline's least degree form.
fn least_degree_form(p: &FieldProof<QMal>) {
    let l = least_on_field(p).unwrap().expect("a form of lower degree");
    assert!(l.holds(), "{:?}", l.counterexample());
    assert_eq!((l.degree, l.cramer_degree), (4, 6));
    assert_eq!(l.residuals.len(), 12);
    let out = format!("found at: {}\ndegree {}\n{}\n{}\n", l.found_at.join(", "), l.degree, l.text(), l.latex());
    assert_snap!("symbolic_curve_least_abc", out);
    canonical(&l);
    // One coefficient of N1 changed (doubled): rejected, a residual named.
    let r = &l.ring;
    let k = r.coeff();
    let mut num = l.num.clone();
    let mut terms: Vec<(Vec<u32>, _)> = num[0].terms().iter().map(|(m, c)| (r.exps(*m), c.clone())).collect();
    terms[0].1 = k.add(&terms[0].1, &terms[0].1);
    num[0] = r.from_terms(terms).unwrap();
    let (res, den_nf) = check_on_field(p, &num, &l.den).unwrap();
    assert!(!den_nf.is_zero());
    let (name, nf) = res.iter().find(|(_, f)| !f.is_zero()).expect("the perturbed form is rejected");
    assert!(name.contains('|'), "a named residual: {name}");
    assert!(!nf.is_zero());
    // The unperturbed form passes the same check.
    let (res, _) = check_on_field(p, &l.num, &l.den).unwrap();
    assert!(res.iter().all(|(_, f)| f.is_zero()));
    // A denominator in the prime is rejected: D times the first quadric.
    let (_, den_nf) = check_on_field(p, &l.num, &r.mul(&l.den, &p.basis[0])).unwrap();
    assert!(den_nf.is_zero());
    // At 1 x 2 x 3: the numeric least form is the same function.
    let an = boxed::analyse(&BoxSpec::parse("1, 2, 3").unwrap(), QMal, &ManifoldBudget::default()).unwrap();
    let c = an.components.iter().find(|c| c.rank == 3 && c.rotations.len() == 2).expect("the curve at 1 x 2 x 3");
    let nl = c.least.as_ref().expect("the numeric least form");
    assert_eq!(nl.degree, l.degree);
    let t = &nl.ring;
    let half = |n: i64, d: i64| t.constant(k.div(&k.from_i64(n), &k.from_i64(d)).unwrap());
    let mut images: Vec<_> = (0..4).map(|i| t.gen(i)).collect();
    images.extend([half(1, 2), half(1, 1), half(3, 2)]);
    let at = |f: &tetrapair::poly::Poly<_>| r.substitute(f, t, &images).unwrap();
    let den = at(&l.den);
    let ideal = &c.proof.chart.ideal;
    assert!(!groebner_nf(t, &den, ideal).unwrap().is_zero());
    for (i, (n, m)) in l.num.iter().map(at).zip(&nl.num).enumerate() {
        let cross = t.sub(&t.mul(&n, &nl.den), &t.mul(m, &den));
        assert!(groebner_nf(t, &cross, ideal).unwrap().is_zero(), "coordinate {i}");
    }
}

/// The canonical form of a least degree form over Q(a): integer
/// coefficients of content 1 over all four polynomials, the leading
/// coefficient of D positive.
fn canonical<Q: RationalField>(l: &FieldLeast<Q>) {
    let r = &l.ring;
    let k = r.coeff();
    let all: Vec<Q::Elem> =
        l.num.iter().chain(std::iter::once(&l.den)).flat_map(|p| p.terms().iter().map(|(_, c)| c.clone())).collect();
    assert!(all.iter().all(|c| k.is_integer(c)));
    let g = all.iter().fold(k.zero(), |acc, c| k.gcd_int(&acc, c));
    assert!(k.is_one(&g), "content {}", k.fmt_elem(&g));
    assert_eq!(k.sign(&r.leading_coeff(&l.den)), std::cmp::Ordering::Greater);
}

/// The lazy-denominator normal form of `curve` is the pseudo-division
/// normal form of `Params::normal_form` up to a factor in Q[a]: the same
/// primitive part over Q[a] (differential test on a few polynomials).
fn lazy_normal_form_agrees(p: &FieldProof<QMal>) {
    let r = &p.ring;
    let parse = |t: &str| tetrapair::poly::parse::parse(r, t).unwrap();
    let mut fs = vec![parse("w^3*y*a1 + x^4*z - w^2*x^2*a2"), parse("w^2*x^2*y^2 + a3*z^6"), p.num[0].clone()];
    fs.push(r.mul(&p.basis[0], &parse("w*x + a1*y^3")));
    for f in &fs {
        let (_, lazy) = normal_form(r, p.params, &p.basis, f).unwrap();
        let pseudo = p.params.normal_form(r, f, &p.basis).unwrap();
        assert_eq!(lazy.is_zero(), pseudo.is_zero(), "{}", r.fmt_elem(f));
        if !lazy.is_zero() {
            let (a, _) = p.params.primitive(r, &lazy).unwrap();
            let (b, _) = p.params.primitive(r, &pseudo).unwrap();
            assert!(a == b || a == r.neg(&b), "{}", r.fmt_elem(f));
        }
    }
    assert!(normal_form(r, p.params, &p.basis, &fs[3]).unwrap().1.is_zero());
}

/// A perturbed quadric and a perturbed translation are rejected, each
/// with a nonzero normal form shown.
fn negative_controls(curve: &FieldCurve<QMal>, p: &FieldProof<QMal>) {
    let r = &curve.ring;
    let k = r.coeff();
    // The sign of one coefficient of the first quadric flipped: the two
    // quadrics still form a Gröbner basis over Q(a) (coprime leading
    // monomials), but not the component's: the derived b fails.
    let g = &curve.basis[0];
    let mut terms: Vec<(Vec<u32>, _)> = g.terms().iter().map(|(m, c)| (r.exps(*m), c.clone())).collect();
    let last = terms.len() - 1;
    terms[last].1 = k.neg(&terms[last].1);
    let mut wrong = curve.clone();
    wrong.basis[0] = r.from_terms(terms).unwrap();
    let bad = prove_on_field(&wrong).unwrap();
    assert!(!bad.holds());
    let (name, nf) = bad.counterexample().expect("a nonzero normal form");
    assert!(!nf.is_empty() && nf != "0", "{name}: {nf}");
    // One term of b's first coordinate with its sign flipped.
    let pr = &p.ring;
    let mut num = p.num.clone();
    let mut terms: Vec<(Vec<u32>, _)> = num[0].terms().iter().map(|(m, c)| (pr.exps(*m), c.clone())).collect();
    terms[0].1 = k.neg(&terms[0].1);
    num[0] = pr.from_terms(terms).unwrap();
    let res = p.residuals_of(&num, &p.den).unwrap();
    let (name, nf) = res.iter().find(|(_, f)| !f.is_zero()).expect("rejected");
    assert!(!nf.is_zero(), "{name}");
    // The derived b itself passes the same check.
    assert!(p.residuals_of(&p.num, &p.den).unwrap().iter().all(|(_, f)| f.is_zero()));
}

/// At 1 × 2 × 3 (half-sizes 1/2, 1, 3/2) the derived b is the numeric
/// pipeline's translation on its curve: N·D' − N'·D reduces to zero
/// modulo the numeric rotation ideal, coordinate by coordinate, and D
/// does not.
fn specialises_to_the_numeric_translation(p: &FieldProof<QMal>) {
    let k = QMal;
    let an = boxed::analyse(&BoxSpec::parse("1, 2, 3").unwrap(), QMal, &ManifoldBudget::default()).unwrap();
    let c = an.components.iter().find(|c| c.rank == 3 && c.rotations.len() == 2).expect("the curve at 1 x 2 x 3");
    assert!(c.proved());
    let ch = &c.proof.chart;
    let t = &ch.ring;
    assert_eq!(t.vars()[..4], ["w", "x", "y", "z"]);
    let pr = &p.ring;
    let half = |n: i64, d: i64| t.constant(k.div(&k.from_i64(n), &k.from_i64(d)).unwrap());
    let mut images: Vec<_> = (0..4).map(|i| t.gen(i)).collect();
    images.extend([half(1, 2), half(1, 1), half(3, 2)]);
    assert_eq!(pr.nvars(), 7);
    let at = |f: &tetrapair::poly::Poly<_>| pr.substitute(f, t, &images).unwrap();
    let (num, den) = (p.num.clone().map(|f| at(&f)), at(&p.den));
    assert!(!groebner_nf(t, &den, &ch.ideal).unwrap().is_zero());
    for (i, (n, m)) in num.iter().zip(&c.proof.num).enumerate() {
        let cross = t.sub(&t.mul(n, &c.proof.den), &t.mul(m, &den));
        assert!(groebner_nf(t, &cross, &ch.ideal).unwrap().is_zero(), "coordinate {i}");
    }
    // A wrong specialisation (the sizes permuted) does not match.
    let mut swapped = images.clone();
    swapped.swap(4, 6);
    let bad: Vec<_> = p.num.iter().map(|f| pr.substitute(f, t, &swapped).unwrap()).collect();
    let bad_den = pr.substitute(&p.den, t, &swapped).unwrap();
    let cross = t.sub(&t.mul(&bad[0], &c.proof.den), &t.mul(&c.proof.num[0], &bad_den));
    assert!(!groebner_nf(t, &cross, &ch.ideal).unwrap().is_zero());
}

/// The same proof on the other backend (num's rationals).
#[test]
fn generic_curve_on_qnum() {
    let curve = generic_curve(QNum);
    let p = prove_on_field(&curve).unwrap();
    assert!(p.holds());
    // The same translation as malachite's, read from its reviewed snapshot
    // (recomputing it here would double the cost of this test).
    let snap = include_str!("../../snapshots/symbolic_curve_translation_abc.snap");
    assert!(snap.lines().any(|l| l == p.translation_text()), "{}", p.translation_text());
    assert!(snap.lines().any(|l| l == p.translation_latex()));
    // The least degree form: the same bytes as malachite's snapshot.
    let l = least_on_field(&p).unwrap().expect("a form of lower degree");
    assert!(l.holds());
    canonical(&l);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots/symbolic_curve_least_abc.snap");
    let snap = std::fs::read_to_string(path).expect("the reviewed snapshot");
    assert!(snap.lines().any(|x| x == l.text()), "{}", l.text());
    assert!(snap.lines().any(|x| x == l.latex()));
}

/// A component's proof carries whether it holds, never a verdict word: the
/// front end computes the word (`proof::decide`) and writes the sentence.
#[test]
fn symbolic_proof_verdict_is_computed_by_the_caller() {
    use tetrapair::mechanism::boxed::symbolic::SymbolicProof;
    let word = |h: Option<bool>| tetrapair::proof::decide(h, false).verdict().to_string();
    assert_eq!(SymbolicProof::NormalForm.holds(), Some(true));
    assert_eq!(SymbolicProof::LeastNormalForm.holds(), Some(true));
    assert!(SymbolicProof::LeastNormalForm.sentence(&word).starts_with("proved over Q(a): "));
    assert!(SymbolicProof::NormalForm.sentence(&word).starts_with("proved over Q(a): "));
    assert_eq!(SymbolicProof::Failed.holds(), Some(false));
    assert!(SymbolicProof::Failed.sentence(&word).starts_with("refuted: "));
    assert_eq!(SymbolicProof::NotProved.holds(), None);
    assert!(SymbolicProof::NotProved.sentence(&word).starts_with("open: "));
}
