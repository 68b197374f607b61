//! The box generalisation (issue #12): the cube through the box path
//! reproduces the rotational-manifold family's ten components; two
//! non-cube boxes have every component proved by the independent criterion
//! of `boxed::proofs` (the twelve residual numerators of a second
//! derivation, zero identically under a rational parameterisation or
//! modulo the prime by a Gröbner normal form) and, on rational components,
//! exactly at a sampled rational point; negative controls; the symbolic
//! translation formulas.

use tetrapair::field::{QMal, Ring};
use tetrapair::mechanism::boxed::proofs::{prove, residuals_on, Method};
use tetrapair::mechanism::boxed::{self, certify_kummer, symbolic, BoxSpec};
use tetrapair::mechanism::constraints;
use tetrapair::mechanism::labels::Plane;
use tetrapair::mechanism::manifold::components::{ComponentId, FamilyId};
use tetrapair::mechanism::manifold::strata::Reality;
use tetrapair::mechanism::manifold::{self, linear_model, ManifoldBudget};
use tetrapair::poly::{Order, PolyRing};

fn analyse(text: &str) -> boxed::BoxAnalysis<QMal> {
    boxed::analyse(&BoxSpec::parse(text).unwrap(), QMal, &ManifoldBudget::default()).unwrap()
}

#[test]
fn cube_components_are_the_rotational_manifold_families_ten() {
    let model = linear_model(QMal).unwrap();
    let sys = constraints::derive(QMal).unwrap();
    let c03 = manifold::analyse(&model, &sys, &ManifoldBudget::default()).unwrap();
    let an = analyse("2, 2, 2");
    assert_eq!(an.components.len(), 10);
    assert_eq!(an.components.len(), c03.components.len());
    for ((b, c), s) in an.components.iter().zip(&c03.components).zip(&c03.cases.components) {
        assert_eq!(b.name, c.name);
        assert_eq!(b.dimension, c.dimension);
        assert_eq!(b.rank, c.rank);
        let basis: Vec<String> = s.piece.prime.basis.iter().map(|g| model.ring.fmt_elem(g)).collect();
        assert_eq!(b.rotations, basis, "{}", b.name);
    }
    // Same minors, same case analysis: the box path is the cube's path.
    assert_eq!(an.analysis.minors, c03.minors);
    assert_eq!(an.analysis.cases, c03.cases);
    assert!(an.proved());
    // Seven rank-3 closed forms through BP, three CBP translation planes.
    assert_eq!(an.components.iter().filter(|c| c.through_bp).count(), 7);
    assert_eq!(an.components.iter().filter(|c| c.translation_dimension == 2 && c.rotation_dimension == 0).count(), 3);
}

fn check_box(text: &str, expected: &[(&str, usize, usize)]) {
    let an = analyse(text);
    let got: Vec<(&str, usize, usize)> =
        an.components.iter().map(|c| (c.name.as_str(), c.rotation_dimension, c.translation_dimension)).collect();
    assert_eq!(got, expected, "{text}");
    assert!(an.analysis.minors.certified());
    assert!(an.primes_certified().unwrap(), "{text}");
    for c in &an.components {
        assert!(c.proof.holds(), "{text}: {} not proved", c.name);
        assert!(c.proof.residuals.iter().all(|(_, p)| p.is_zero()));
        assert_eq!(c.proof.residuals.len(), 12);
        match c.proof.method {
            Method::Identity => {
                let (pt, ok) = c.sample.as_ref().expect("a rational component is sampled");
                assert!(ok, "{text}: {} fails at {pt}", c.name);
            }
            Method::NormalForm => assert!(c.rotations.len() >= 2),
        }
        // Negative control: the translation with a nonzero coordinate
        // doubled is rejected by the same criterion.
        let r = &c.proof.chart.ring;
        // For a family of translations (a CBP plane), the perturbation
        // leaves the family: the denominator added to a zero coordinate.
        let mut bad = c.proof.num.clone();
        match bad.iter().position(|p| p.is_zero()) {
            Some(i) if c.translation_dimension > 0 => bad[i] = c.proof.den.clone(),
            _ => {
                let i = bad.iter().position(|p| !p.is_zero()).expect("a nonzero coordinate");
                bad[i] = r.add(&bad[i], &bad[i]);
            }
        }
        let res = residuals_on(&c.proof.chart, &bad, &c.proof.den).unwrap();
        assert!(res.iter().any(|(_, p)| !p.is_zero()), "{text}: {} accepts a wrong translation", c.name);
    }
    assert!(an.proved());
}

#[test]
fn box_2_2_3_square_base_has_two_conic_components() {
    check_box(
        "2, 2, 3",
        &[
            ("type I yz", 2, 0),
            ("type I zx", 2, 0),
            ("type I xy", 2, 0),
            ("curve of rotations on x + y = 0 and a quadric, rank 3", 1, 0),
            ("curve of rotations on x - y = 0 and a quadric, rank 3", 1, 0),
            ("CBP z (half-turn about the z axis) with a 2-dimensional set of translations", 0, 2),
            ("CBP y (half-turn about the y axis) with a 2-dimensional set of translations", 0, 2),
            ("CBP x (half-turn about the x axis) with a 2-dimensional set of translations", 0, 2),
        ],
    );
    let an = analyse("2, 2, 3");
    let conic = &an.components[3];
    assert_eq!(conic.rotations, ["w^2 + 18/5*y^2 - 13/5*z^2", "x + y"]);
    assert!(!conic.through_bp);
    // A rational point (3, ∓2, 3) on the conic: a rational parameterisation.
    assert_eq!(conic.proof.method, Method::Identity);
}

#[test]
fn box_1_2_3_generic_has_three_planes_a_curve_on_two_quadrics_and_three_half_turns() {
    let cbp = |a: &str| format!("CBP {a} (half-turn about the {a} axis) with a 2-dimensional set of translations");
    let (z, y, x) = (cbp("z"), cbp("y"), cbp("x"));
    check_box(
        "1, 2, 3",
        &[
            ("type I yz", 2, 0),
            ("type I zx", 2, 0),
            ("type I xy", 2, 0),
            ("curve of rotations on two quadrics, rank 3", 1, 0),
            (&z, 0, 2),
            (&y, 0, 2),
            (&x, 0, 2),
        ],
    );
    // The curve of rotations on two quadrics (genus 1, not through BP) is
    // real: an exact point in a biquadratic field, where rank A = 3 =
    // rank [A|c]. Before, the case analysis discarded it as "no real point
    // found" (its sampler took one nonlinear element only).
    let an = analyse("1, 2, 3");
    let c = &an.components[3];
    assert_eq!(c.rotations.len(), 2, "{:?}", c.rotations);
    assert!(c.real && !c.through_bp);
    let piece = &an.analysis.cases.components[3].piece;
    match &piece.reality {
        Reality::Point(p) => {
            assert!(p.field.as_deref().is_some_and(|f| f.starts_with("Q(sqrt(")), "{:?}", p.field);
            assert_eq!((p.rank_a, p.rank_ac), (3, 3));
        }
        other => panic!("no exact real point: {other:?}"),
    }
}

#[test]
fn the_curve_is_found_in_a_narrow_band_at_a_box_on_the_special_quadric() {
    // Half-sizes 1, 5, 4 lie on 2·a1² − 2·a2² + 3·a3² = 0, which session 7's
    // analysis over Q(a) listed as special (a witness of a Rabinowitsch
    // proof; with memberships proved in the ideal itself it no longer arises).
    // The curve's real points need (z/y)² in [125/128, 416/425]: the float
    // scan of directions missed this band, the curve was discarded as "no
    // real point found" and the verdict was `open` with 6 components. The
    // exact band search (Sturm isolation of the discriminants' roots) finds it.
    let an = analyse("2, 10, 8");
    assert_eq!(an.components.len(), 7);
    let c = &an.components[3];
    assert_eq!(c.name, "curve of rotations on two quadrics, rank 3");
    assert_eq!(c.rotations, ["w^2 - 416/9*y^2 + 425/9*z^2", "x^2 + 125/3*y^2 - 128/3*z^2"]);
    assert!(c.real && c.proof.holds());
    assert!(an.analysis.cases.reality_unknown().is_empty());
    assert!(an.proved());
}

#[test]
fn a_box_on_the_special_quartic_has_four_more_components_lines_of_translations() {
    // Half-sizes 12, 20, 15: 1/a1² = 1/a2² + 1/a3² (1/144 = 1/400 + 1/225),
    // one of B03's special quartics a1²a2² + a1²a3² = a2²a3². The curve meets
    // the type I yz plane at four rotations (±5, 0, ±4, 3) where rank A =
    // rank [A|c] = 2: at each, a line of translations, a component of its own.
    let an = analyse("24, 40, 30");
    assert_eq!(an.components.len(), 11);
    let lines: Vec<&boxed::BoxComponent<QMal>> = an.components.iter().filter(|c| c.rank == 2).collect();
    assert_eq!(lines.len(), 4);
    for c in &lines {
        assert_eq!((c.rotation_dimension, c.translation_dimension), (0, 1), "{}", c.name);
        assert!(c.real && !c.through_bp && c.proof.holds(), "{}", c.name);
        assert!(c.rotations.iter().any(|g| g == "x"), "{:?}", c.rotations);
    }
    assert_eq!(lines[0].rotations, ["w + 5/3*z", "x", "y + 4/3*z"]);
    assert!(an.proved());
    // A generic box nearby has none of them.
    assert_eq!(analyse("24, 40, 31").components.iter().filter(|c| c.rank == 2).count(), 0);
}

#[test]
fn the_text_answer_says_why_a_box_is_open() {
    let mut an = analyse("2, 4, 6");
    assert!(tetrapair::cli::components::to_text(&an).contains("verdict: proved"));
    // A kept component whose reality is not decided: the list is open.
    an.analysis.cases.components[3].piece.reality = Reality::Undecided;
    let text = tetrapair::cli::components::to_text(&an);
    assert!(text.contains("verdict: open"), "{text}");
    assert!(text.contains("incomplete list: the reality of the component [w^2"), "{text}");
    let json = tetrapair::cli::components::to_json(&an);
    assert_eq!(json["reality_not_decided"].as_array().map(|a| a.len()), Some(1));
}

#[test]
fn a_wrong_box_geometry_fails_the_proof() {
    // The 1 × 2 × 3 box's type I xy translation checked on the 1 × 2 × 4 box.
    let good = analyse("1, 2, 3");
    let other = analyse("1, 2, 4");
    let (g, o) = (&good.components[2].proof, &other.components[2].proof);
    assert_eq!(good.components[2].name, "type I xy");
    let res = residuals_on(&o.chart, &g.num, &g.den).unwrap();
    assert!(res.iter().any(|(_, p)| !p.is_zero()));
}

#[test]
fn kummer_certificate() {
    let r = PolyRing::new(QMal, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    let p = |s: &str| tetrapair::poly::parse::parse(&r, s).unwrap();
    // (w² − 11/7 z², y² − 2/7 z², x + y): Q(√77, √14) has degree 4.
    assert!(certify_kummer(&r, &[p("w^2 - 11/7*z^2"), p("y^2 - 2/7*z^2"), p("x + y")]).unwrap());
    // (w² − 2z², y² − 8z²): 2·8 = 16 is a square, so not a domain.
    assert!(!certify_kummer(&r, &[p("w^2 - 2*z^2"), p("y^2 - 8*z^2")]).unwrap());
    assert!(!certify_kummer(&r, &[p("w^2 - 4*z^2"), p("y^2 - 3*z^2")]).unwrap());
}

#[test]
fn symbolic_translation_formulas_in_the_half_sizes() {
    let spec = BoxSpec::parse("a, b, c").unwrap();
    let f = symbolic::formulas(&spec, &ManifoldBudget::default()).unwrap();
    let mut out = String::new();
    for (_, name, p) in &f {
        assert!(p.holds(), "{name}");
        assert_eq!(p.method, Method::Identity);
        out += &format!("{name}\n  {}\n  {}\n  {}\n", p.quaternion_text(), p.translation_text(), p.translation_latex());
    }
    assert_eq!(f.len(), 6);
    assert_snap!("box_translations_abc", out);
    // Specialised at the cube (a1 = a2 = a3 = 1) the xy formula is Chen's.
    let xy = &f.iter().find(|(id, _, _)| *id == ComponentId::Family(FamilyId::TypeI(Plane::Xy))).unwrap().2;
    let r = &xy.chart.ring;
    let cube = PolyRing::new(QMal, &["w", "x", "y"], Order::Grevlex).unwrap();
    let at_cube = [cube.gen(0), cube.gen(1), cube.gen(2), cube.one(), cube.one(), cube.one()];
    let num: Vec<String> = xy.num.iter().map(|p| cube.fmt_elem(&r.substitute(p, &cube, &at_cube).unwrap())).collect();
    assert_eq!(num, ["-4*x*y^2", "4*x^2*y", "-4*w*x*y"]);
    // A wrong formula (a1 and a3 swapped in the xy translation; a1 and a2
    // would be a symmetry of it) is rejected on a chart over the sizes.
    let ch = &xy.chart;
    let sw: Vec<_> = (0..r.nvars())
        .map(|i| match i {
            3 => r.gen(5),
            5 => r.gen(3),
            _ => r.gen(i),
        })
        .collect();
    let bad: [_; 3] = std::array::from_fn(|i| r.substitute(&xy.num[i], r, &sw).unwrap());
    let res = residuals_on(ch, &bad, &xy.den).unwrap();
    assert!(res.iter().any(|(_, p)| !p.is_zero()));
    let _ = prove(ch).unwrap();
}

#[test]
fn symbolic_box_special_cases() {
    let s = symbolic::analyse(&BoxSpec::parse("a, b, c").unwrap(), &ManifoldBudget::default()).unwrap();
    assert!(s.consistent);
    assert!(s.cross_check, "every numeric component is a specialisation of one over Q(a)");
    assert!(!s.failed());
    // Over Q(a): the six of the numeric lists and a seventh on two
    // quadrics, which the numeric pipeline discards (no real point found by
    // its sampler).
    assert_eq!(s.components.len(), 7);
    let extra: Vec<_> = s.components.iter().filter(|c| c.proof == symbolic::SymbolicProof::NormalForm).collect();
    assert_eq!(extra.len(), 1);
    // Its reality depends on the sizes: real at 1 × 2 × 3 (a float check),
    // no exact point found by the small search at the first seeded box.
    assert!(!extra[0].through_bp, "{:?}", extra[0]);
    assert_eq!((extra[0].rotation_dimension, extra[0].translation_dimension), (1, 0));
    // The old search of coincidences of sizes, now a cross-check.
    let conds: Vec<String> = s.special_cases.iter().map(|c| c.condition.join(", ")).collect();
    assert_eq!(conds, ["a1 = a2", "a1 = a3", "a2 = a3", "a1 = a2 = a3"]);
    assert_eq!(s.special_cases[0].components.len(), 2);
    assert_eq!(s.special_cases[3].components.len(), 4);
    assert!(s.special_cases[3].components.iter().all(|c| c.starts_with("type 3")));
    // Derived: the three equalities, analysed by substitution, and the three
    // quartics, not substituted (they are analysed on their
    // parameterisations over Q(t : s), and their special points are the
    // boxes (√2, √2, 1) …, analysed over Q(√2): see `special_points`).
    let derived: Vec<(String, bool)> = s.derived.iter().map(|c| (c.condition.join(", "), c.analysed)).collect();
    assert_eq!(
        &derived[..3],
        [("a1 - a2 = 0".to_string(), true), ("a1 - a3 = 0".into(), true), ("a2 - a3 = 0".into(), true)]
    );
    assert!(derived.len() >= 6, "{derived:?}");
    // The quartics are analysed on their rational parameterisations over
    // Q(t : s) (not "not substituted"), and every special case is proved
    // as the verdict counts it (issue #24 section 5: the report said
    // "proved: false" for all six while the verdict was proved).
    assert!(derived[3..].iter().all(|(_, a)| *a), "{derived:?}");
    assert!(s.derived.iter().all(|c| c.proved), "{:?}", s.derived.iter().map(|c| &c.decided).collect::<Vec<_>>());
    assert!(s.derived[..3].iter().all(|c| c.decided.starts_with("substituted (a linear condition)")));
    assert!(s.derived[3..].iter().all(|c| c.decided.starts_with("analysed on its rational parameterisation")));
    assert!(s.derived.iter().all(|c| c.decided.ends_with(": true")));
    // At a = b: the generic curve on two quadrics splits into the two
    // conics x = ±y of the square face; at a = b = c the four lines.
    let ab = &s.derived[0];
    assert_eq!(ab.components.len(), 2, "{ab:?}");
    assert!(ab.components.iter().all(|c| c.contains("x + y") || c.contains("x - y")), "{ab:?}");
    assert_eq!(ab.missing.len(), 1);
    let cube = ab.cases.iter().find(|c| c.condition == ["a1 - a2 = 0", "a1 - a3 = 0"]).expect("the cube below a = b");
    assert!(cube.analysed && cube.proved);
    assert_eq!(cube.components.len(), 4, "{cube:?}");
    let report = serde_json::to_value(s.report()).unwrap();
    assert_eq!(report["special_cases"][0]["condition"], serde_json::json!(["a1 - a2 = 0"]));
    assert_eq!(report["half_sizes"], serde_json::json!(["a1 = a/2", "a2 = b/2", "a3 = c/2"]));
    assert_eq!(report["completeness"]["complete"], serde_json::json!(true));
    assert_eq!(report["completeness"]["proved"], serde_json::json!(true));
    assert_eq!(report["completeness"]["missing"], serde_json::json!([]));
    let points = report["completeness"]["special_points"].as_array().unwrap();
    assert_eq!(points.len(), 6);
    assert!(points.iter().all(|p| p.as_str().unwrap().contains("every obligation holds: yes")), "{points:?}");
    assert!(s.proved());
    // Without the single boxes over Q(√2) the list is not proved for every box.
    let mut without = s.clone();
    without.special = None;
    assert!(!without.proved() && !without.field_proved());
    // A closed form proved only at the sampled boxes is no proof for every
    // box: it leaves the verdict open (issue #24 section 5).
    let mut sampled = s.clone();
    sampled.components[0].proof = symbolic::SymbolicProof::PerSpecialisation;
    assert!(!sampled.proved() && !sampled.failed());
    assert_eq!(symbolic::SymbolicProof::PerSpecialisation.holds(), None);
    assert_eq!(symbolic::SymbolicProof::NormalForm.holds(), Some(true));
}

/// The case analysis over Q(a1, a2, a3) of the generic box alone: seven
/// components, every decomposition complete; the conditions derived;
/// negative controls (a prime dropped, a prime perturbed) rejected.
#[test]
fn function_field_generic_box() {
    use tetrapair::mechanism::boxed::function_field::{analyse_with, completeness, ParamBox};
    use tetrapair::poly::groebner::decompose::Params;
    let opts = ManifoldBudget::default().groebner();
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap());
    let f = analyse_with(&bx, QMal, &opts, 0).unwrap();
    let r = &f.ring;
    let comps: Vec<(usize, String)> = f.components.iter().map(|c| (c.rank, c.prime.to_text(r))).collect();
    assert_eq!(comps.len(), 7, "{comps:?}");
    assert_eq!(&comps[..3], [(3, "[x]".to_string()), (3, "[y]".into()), (3, "[z]".into())]);
    assert_eq!(comps[4..], [(1, "[w, x, y]".to_string()), (1, "[w, x, z]".into()), (1, "[w, y, z]".into())]);
    assert!(f.complete());
    assert!(f.certified, "the two quadrics are certified by Kummer theory over Q(a)");
    let conds: Vec<String> = f.conditions.iter().map(|p| r.fmt_elem(p)).collect();
    assert_eq!(&conds[..3], ["a1 - a2", "a1 - a3", "a2 - a3"]);
    let excluded: Vec<String> = f.excluded.iter().map(|p| r.fmt_elem(p)).collect();
    assert!(excluded.contains(&"a1 + a2".to_string()) && excluded.contains(&"a3".to_string()), "{excluded:?}");
    // Not proved for every box: the special cases are not analysed here.
    assert!(!f.proved());
    // Negative controls.
    let d = &f.decompositions[0];
    assert!(d.completeness.holds());
    let params = Params { nx: 4 };
    let mut sink = Vec::new();
    let dropped = completeness(r, params, &d.gens, &d.primes[1..], &opts, &mut sink).unwrap();
    assert!(dropped.contains && !dropped.radical);
    let mut wrong = d.primes.clone();
    wrong[0].basis = vec![r.sub(&r.gen(1), &r.gen(2))];
    assert!(!completeness(r, params, &d.gens, &wrong, &opts, &mut sink).unwrap().contains);
}

/// A square face (a, a, c) over Q(a1, a3): the two conics are the proved
/// formula of `symbolic::square_face_conics` (up to sign); the cube over
/// Q(a1) has the ten components of C03, and both backends agree.
#[test]
fn function_field_square_face_and_cube() {
    use tetrapair::mechanism::boxed::function_field::{analyse_with, ParamBox};
    let opts = ManifoldBudget::default().groebner();
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, a, c").unwrap());
    let f = analyse_with(&bx, QMal, &opts, 0).unwrap();
    let r = &f.ring;
    let formula = tetrapair::poly::parse::parse(r, "(a3^2 - a1^2)*w^2 + 2*a3^2*y^2 - (a3^2 + a1^2)*z^2").unwrap();
    let conics: Vec<_> = f.components.iter().filter(|c| c.prime.basis.len() == 2).collect();
    assert_eq!(conics.len(), 2);
    for c in &conics {
        assert!(c.prime.basis.iter().any(|g| *g == formula || *g == r.neg(&formula)), "{}", c.prime.to_text(r));
        assert!(c.prime.certified && !c.through_bp);
    }
    assert!(f.complete() && f.certified);
    let cube = ParamBox::of_spec(&BoxSpec::parse("a, a, a").unwrap());
    let m = analyse_with(&cube, QMal, &opts, 0).unwrap();
    let n = analyse_with(&cube, tetrapair::field::QNum, &opts, 0).unwrap();
    assert_eq!(m.components.len(), 10);
    assert!(m.proved(), "{:?}", m.missing());
    let text = |v: Vec<String>| v.join("; ");
    assert_eq!(
        text(m.components.iter().map(|c| m.prime_text(c)).collect()),
        text(n.components.iter().map(|c| n.prime_text(c)).collect())
    );
}

#[test]
fn boxed_family_decides_b01_to_b04() {
    use tetrapair::proof::families::boxed::{run, run_on, Input};
    use tetrapair::proof::Backend;
    let out = run().unwrap();
    let v: Vec<(String, String)> = out.claims.iter().map(|c| (c.id().to_string(), c.verdict().to_string())).collect();
    assert_eq!(
        v,
        [
            ("B01".to_string(), "proved".to_string()),
            ("B02".into(), "proved".into()),
            ("B03".into(), "proved".into()),
            ("B04".into(), "open".into())
        ]
    );
    // Mutation: without the special curves of sizes analysed over Q(t),
    // B03 is no longer proved (the quartics and their points are open).
    let mut bad = Input::paper();
    bad.curves = false;
    bad.only = vec!["B03".into()];
    let out = run_on(Backend::Malachite, &bad).unwrap();
    assert_eq!(out.claims[0].verdict().to_string(), "open");
    // Mutation: claiming 7 cube components turns B02 against the count.
    let mut bad = Input::paper();
    bad.cube_components = 7;
    bad.only = vec!["B02".into()];
    let out = run_on(Backend::Num, &bad).unwrap();
    assert_eq!(out.claims.len(), 1);
    assert_eq!(out.claims[0].id(), "B02");
    assert_ne!(out.claims[0].verdict().to_string(), "proved");
}

/// The bug of session 4: at 1 × 1 × 2 the decomposition returned
/// [w² − 9/7·z², y² − 1/7·z², x ± y] as a prime. It is not: w² − 9·y² =
/// (w − 3y)(w + 3y) lies in it (9/49 is a square). The splitter now factors
/// the elimination ideals of such candidates.
#[test]
fn decomposition_splits_the_non_prime_of_the_box_112() {
    use tetrapair::mechanism::manifold::with_factorer;
    use tetrapair::poly::groebner::decompose::{certify_prime, minimal_primes};
    use tetrapair::poly::groebner::Options;
    let r = PolyRing::new(QMal, &["w", "x", "y", "z"], Order::Grevlex).unwrap();
    let p = |s: &str| tetrapair::poly::parse::parse(&r, s).unwrap();
    let old = [p("w^2 - 9/7*z^2"), p("y^2 - 1/7*z^2"), p("x - y")];
    // Negative control: the old ideal is rejected by both certificates,
    // and w² − 9y² is in it, a product of two factors outside it.
    let fz = tetrapair::mechanism::manifold::factorer::<QMal>();
    assert!(!certify_prime(&r, &old, &fz).unwrap());
    assert!(!certify_kummer(&r, &old).unwrap());
    let basis = tetrapair::poly::groebner::groebner(&r, &old).unwrap();
    let nf = |s: &str| tetrapair::poly::groebner::normal_form(&r, &p(s), &basis).unwrap();
    assert!(nf("w^2 - 9*y^2").is_zero());
    assert!(!nf("w - 3*y").is_zero() && !nf("w + 3*y").is_zero());
    // The decomposition: two primes, each certified.
    let dec = with_factorer(|f| minimal_primes(&r, &old, f, &Options::default())).unwrap();
    let texts: Vec<String> = dec.primes.iter().map(|q| q.to_text(&r)).collect();
    assert_eq!(texts, ["[y^2 - 1/7*z^2, w + 3*y, x - y]", "[y^2 - 1/7*z^2, w - 3*y, x - y]"]);
    assert!(dec.certified());
    // Positive control: a genuine Kummer prime (Q(√2, √3) has degree 4)
    // is not split, and is certified by the Kummer certificate.
    let good = [p("w^2 - 2*z^2"), p("y^2 - 3*z^2"), p("x - y")];
    let dec = with_factorer(|f| minimal_primes(&r, &good, f, &Options::default())).unwrap();
    assert_eq!(dec.primes.len(), 1);
    assert!(certify_kummer(&r, &dec.primes[0].basis).unwrap());
    // The box 1 × 1 × 2: every prime of every level certified (or by
    // Kummer), no level holds the old ideal, and the verdict is proved.
    let an = analyse("1, 1, 2");
    let mr = &an.model.ring;
    for (_, primes) in &an.analysis.cases.levels {
        for q in primes {
            let t = q.to_text(mr);
            assert!(!t.contains("w^2 - 9/7*z^2"), "{t}");
        }
    }
    assert!(an.primes_certified().unwrap());
    assert!(an.proved());
}

/// §3: the conics of a square-faced box get a rational parameterisation
/// through a rational point, the derived translation proved identically
/// in the parameter, and a short translation b(q) proved the same way;
/// negative controls reject a perturbed short translation and a
/// parameterisation of the wrong conic.
#[test]
fn conic_components_have_proved_rational_closed_forms() {
    use tetrapair::mechanism::boxed::short_translation_holds;
    let an = analyse("2, 2, 3");
    let conics: Vec<&boxed::BoxComponent<QMal>> =
        an.components.iter().filter(|c| c.proof.chart.conic.is_some()).collect();
    assert_eq!(conics.len(), 2);
    let mut out = String::new();
    for c in &conics {
        assert_eq!(c.proof.method, Method::Identity);
        assert!(c.proof.holds(), "{}", c.name);
        let (pt, ok) = c.sample.as_ref().expect("sampled");
        assert!(ok, "{pt}");
        let s = c.short.as_ref().expect("a short translation");
        assert!(s.holds());
        assert_eq!(c.translation(), Some(s.text()));
        out += &format!(
            "{}\n  rotations: [{}]\n  {}\n  {}\n  {}\n  {}\n",
            c.name,
            c.rotations.join(", "),
            c.proof.chart.conic.as_ref().unwrap(),
            c.proof.quaternion_text(),
            s.text(),
            s.latex()
        );
        // Negative control: one coefficient of N₁ changed.
        let r = &s.ring;
        let mut bad = s.num.clone();
        bad[0] = r.add(&bad[0], &tetrapair::poly::parse::parse(r, "y^2*z^2").unwrap());
        assert!(!short_translation_holds(&an.model, &c.proof.chart, &bad, &s.den).unwrap());
        // Negative control: the derived translation on the chart with the
        // conic's point moved (q(t) of the other sign of y) fails.
        let ch = &c.proof.chart;
        let cr = &ch.ring;
        let mut wrong = ch.clone();
        wrong.q[2] = cr.neg(&ch.q[2]);
        wrong.q[1] = cr.neg(&ch.q[1]);
        wrong.q[3] = cr.add(&ch.q[3], &cr.one());
        let res = residuals_on(&wrong, &c.proof.num, &c.proof.den).unwrap();
        assert!(res.iter().any(|(_, p)| !p.is_zero()));
    }
    assert_snap!("box_conics_223", out);
    // Every component of 1 × 1 × 2 (a square face of side 1) and 2 × 2 × 3
    // is proved, the conics by identities.
    for b in ["1, 1, 2", "2, 2, 3"] {
        let an = analyse(b);
        assert!(an.proved(), "{b}");
        assert!(an.components.iter().all(|c| c.proof.method == Method::Identity), "{b}");
    }
}

/// The proof binary `box-claims`: exit 0, JSON with the claims asked for
/// (B01, B02 proved; B04 open), the text form, and exit 2 on a bad
/// argument. The binary is a thin main over `boxed::run_in`, whose four
/// verdicts on the paper's inputs (B03's analysis over Q(a) included) are
/// asserted in-process by `boxed_family_decides_b01_to_b04`; `.ci/run`
/// runs the binary on every claim as well.
#[test]
fn box_claims_binary() {
    let run = |args: &[&str]| crate::common::run_binary(env!("CARGO_BIN_EXE_box-claims"), args);
    let (code, out, _) = run(&["--no-timings", "--format", "json", "--claim", "B01,B02,B04"]);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let verdicts: Vec<(&str, &str)> = v["claims"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["id"].as_str().unwrap(), c["verdict"].as_str().unwrap()))
        .collect();
    assert_eq!(verdicts, [("B01", "proved"), ("B02", "proved"), ("B04", "open")]);
    // The text form on the same claims (they skip B03's analysis over Q(a)).
    let (code, out, _) = run(&["--no-timings", "--claim", "B01,b02", "--claim", "B04"]);
    assert_eq!(code, 0);
    assert!(out.contains("3 box claims: 2 proved, 0 corrected, 0 refuted, 1 open;"), "{out}");
    assert!(out.contains(", 0 failed"));
    assert!(out.contains("B01  proved") && !out.contains("B03"), "{out}");
    let (code, _, err) = run(&["--claim", "B9"]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown claim id `B9`") && err.contains("B01, B02, B03, B04"), "{err}");
    let (code, _, err) = run(&["--format", "yaml"]);
    assert_eq!(code, 2);
    assert!(err.contains("--format"));
    let (code, _, _) = run(&["--bogus"]);
    assert_eq!(code, 2);
    // --threads (issue #26 goal 5): a positive number of threads; the same
    // verdicts on one thread and on two.
    for bad in ["0", "two", "-1"] {
        let (code, _, err) = run(&["--threads", bad, "--claim", "B01"]);
        assert_eq!(code, 2, "{bad}");
        assert!(err.contains("--threads"), "{err}");
    }
    let one = run(&["--no-timings", "--format", "json", "--claim", "B01,B02,B04", "--threads", "1"]);
    let two = run(&["--no-timings", "--format", "json", "--claim", "B01,B02,B04", "--threads", "2"]);
    assert_eq!(one.0, 0, "{}", one.2);
    assert_eq!(one, two);
}

/// The conics of every square-faced box a1 = a2, as formulas in the
/// half-sizes, proved by normal forms over Q[w, x, y, z, a1, a3]; the
/// formula specialises to the conics computed at 2 × 2 × 3 and 1 × 1 × 2;
/// negative control: the wrong conic (a1 and a3 swapped) fails the proof.
#[test]
fn square_face_conics_for_every_square_faced_box() {
    use malachite_q::Rational;
    let f = symbolic::square_face_conics().unwrap();
    assert_eq!(f.len(), 2);
    for (ideal, p) in &f {
        assert!(p.holds(), "{ideal:?}");
        assert_eq!(p.method, Method::NormalForm);
    }
    for (b, a1, a3) in [("2, 2, 3", (1, 1), (3, 2)), ("1, 1, 2", (1, 2), (1, 1))] {
        let an = analyse(b);
        let q = |(n, d): (i64, i64)| Rational::from(n) / Rational::from(d);
        let conics: Vec<_> = an.components.iter().filter(|c| c.rotation_dimension == 1).collect();
        assert_eq!(conics.len(), 2);
        for c in conics {
            assert!(
                symbolic::matches_square_face_formula(&c.rotations, &q(a1), &q(a3)).unwrap(),
                "{b}: {:?}",
                c.rotations
            );
            // Negative control: a1 and a3 swapped does not match.
            assert!(!symbolic::matches_square_face_formula(&c.rotations, &q(a3), &q(a1)).unwrap());
        }
    }
    // Negative control for the proof: the conic with a1 and a3 swapped.
    let (_, p) = &f[0];
    let mut ch = p.chart.clone();
    let r = ch.ring.clone();
    ch.ideal[1] = tetrapair::poly::parse::parse(&r, "(a1^2 - a3^2)*w^2 + 2*a1^2*y^2 - (a1^2 + a3^2)*z^2").unwrap();
    let bad = prove(&ch).unwrap();
    assert!(!bad.holds());
}

/// B03's analysis with the special curves of sizes over Q(t : s): every
/// decomposition complete, everything proved except finitely many boxes up
/// to scale, and those special points are exactly three orbits of size
/// ratios, the boxes (√2, √2, 1), (√2, 1, √2), (1, √2, √2) (each reached
/// from a square face and from a quartic). A curve box is homogeneous.
#[test]
fn special_points_of_the_box_analysis_are_the_three_sqrt2_boxes() {
    use tetrapair::mechanism::boxed::function_field::{self, ParamBox, CURVE_NAMES};
    let opts = ManifoldBudget::default().groebner();
    let bx = ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap());
    let an = function_field::analyse_with_curves(&bx, QMal, &opts, function_field::MAX_CASE_DEPTH, true).unwrap();
    assert!(an.proved_except_points());
    assert!(!an.proved(), "the special points are not analysed over Q(a)");
    let quartics: Vec<_> = an.cases.iter().filter_map(|c| c.curve.as_ref()).collect();
    assert_eq!(quartics.len(), 3);
    for q in &quartics {
        assert!(q.box_.is_curve() && q.box_.names == CURVE_NAMES);
        let a = q.analysis.as_ref().unwrap();
        assert_eq!(a.components.len(), 11);
        assert_eq!(a.components.iter().filter(|c| c.rank == 2).count(), 4);
    }
    let pts = an.special_points(&opts).unwrap();
    let mut orbits: Vec<Vec<String>> = pts.iter().map(|p| p.ratios.clone()).collect();
    assert_eq!(orbits.len(), 6);
    orbits.sort();
    orbits.dedup();
    assert_eq!(orbits, [vec!["r1^2 - 1/2", "r2 - 1"], vec!["r2^2 - 1/2", "r1 - 1"], vec!["r2^2 - 2", "r1 - r2"]]);
    // Negative control: a box that is no special point has another orbit.
    let ring = PolyRing::new(QMal, &["w", "x", "y", "z", "s"], Order::Block { first: 4 }).unwrap();
    let s = ring.gen(4);
    let sq = ParamBox::from_polys(&ring, &[s.clone(), s.clone(), ring.one()]);
    let three = ring.sub(&ring.mul(&s, &s), &ring.int(3));
    assert_eq!(function_field::orbit_ideal(&sq, &ring, &three, &opts).unwrap(), ["r2^2 - 3", "r1 - r2"]);
}

/// The three quartic curves of sizes of the generic box: the boxes on
/// their parameterisations are images of one another under a signed
/// permutation of (x, y, z) ([`Transport`]), checked exactly on the linear
/// models, and so are two square faces; the transport is rejected for a
/// wrong permutation, for a perturbed box, between a curve box and the
/// generic box and between a square face and a box with a fixed size; on
/// both backends.
#[test]
fn transport_between_the_quartic_curve_boxes_is_checked() {
    use tetrapair::field::QNum;
    use tetrapair::mechanism::boxed::function_field::{ParamBox, Transport};
    let r = PolyRing::new(QMal, &["w", "x", "y", "z", "t", "s"], Order::Block { first: 4 }).unwrap();
    let curve_box = |half: [&str; 3]| {
        let h = half.map(|s| tetrapair::poly::parse::parse(&r, s).unwrap());
        ParamBox::from_polys(&r, &h)
    };
    let a = curve_box(["2*t^3*s - 2*t*s^3", "2*t^3*s + 2*t*s^3", "t^4 - s^4"]);
    let b = curve_box(["-2*t^3*s - 2*t*s^3", "-2*t^3*s + 2*t*s^3", "t^4 - s^4"]);
    let c = curve_box(["-2*t^3*s - 2*t*s^3", "t^4 - s^4", "-2*t^3*s + 2*t*s^3"]);
    let ab = Transport::find(&a, &b, QMal).unwrap().expect("a to b");
    let ac = Transport::find(&a, &c, QMal).unwrap().expect("a to c");
    assert_eq!(Transport::find(&a, &b, QNum).unwrap().as_ref(), Some(&ab));
    assert!(ab.verify(&a, &b, QMal).unwrap() && ac.verify(&a, &c, QMal).unwrap());
    // Negative controls: the other transport, the identity, a perturbed box.
    assert!(!ab.verify(&a, &c, QMal).unwrap());
    let identity = Transport { quat: [(0, false), (1, false), (2, false)], params: vec![(0, false), (1, false)] };
    assert!(!identity.verify(&a, &b, QMal).unwrap());
    assert!(identity.verify(&a, &a, QMal).unwrap());
    let perturbed = curve_box(["-2*t^3*s - 2*t*s^3", "-2*t^3*s + 2*t*s^3", "t^4 - s^4 + t*s^3"]);
    assert_eq!(Transport::find(&a, &perturbed, QMal).unwrap(), None);
    let generic = ParamBox::of_spec(&BoxSpec::parse("a, b, c").unwrap());
    assert_eq!(Transport::find(&generic, &a, QMal).unwrap(), None);
    // The square faces: (a1, a1, a3) to (a1, a2, a2), not to (1, a2, a3).
    let face = |t: &str| ParamBox::of_spec(&BoxSpec::parse(t).unwrap());
    assert!(Transport::find(&face("a, a, c"), &face("a, b, b"), QMal).unwrap().is_some());
    assert_eq!(Transport::find(&face("a, a, c"), &face("2, b, c"), QMal).unwrap(), None);
    // σ itself: x -> -y, y -> x, z -> z maps x^2 - y to y^2 - x.
    let p = tetrapair::poly::parse::parse(&r, "x^2 - y").unwrap();
    assert_eq!(
        r.fmt_elem(&ab.apply(&r, &r, &p).unwrap()),
        r.fmt_elem(&tetrapair::poly::parse::parse(&r, "y^2 - x").unwrap())
    );
}
