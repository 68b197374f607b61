//! The parallelepiped claims P01–P06 (data/PARALLELEPIPED_CLAIMS.md, issue
//! #23 item 4): the family `parallelepiped` decides each on its inputs, and
//! every claim has a mutation test (a perturbed input turns its verdict or
//! fails an obligation, with the counterexample named). The case analyses
//! over Q (the rhombohedron, the right prism, the boxes) are computed once
//! and shared ([`OnceLock`]); the claims are decided on them by
//! `parallelepiped::p01` … with the input perturbed.

use std::sync::OnceLock;
use tetrapair::field::{QMal, QNum};
use tetrapair::mechanism::boxed::{self, BoxAnalysis};
use tetrapair::mechanism::manifold::ManifoldBudget;
use tetrapair::proof::families::parallelepiped::curve::{curve_at_bp, CurveAtBp};
use tetrapair::proof::families::parallelepiped::{self, first_order, Cone, Input, Shape};
use tetrapair::proof::verdict::ClaimResult;

fn analysis(shape: &Shape) -> BoxAnalysis<QMal> {
    boxed::analyse_mechanism(&shape.mechanism().unwrap(), QMal, &ManifoldBudget::default()).unwrap()
}

/// The rhombohedron's case analysis over Q (P01's input), once.
fn rhombohedron() -> &'static BoxAnalysis<QMal> {
    static A: OnceLock<BoxAnalysis<QMal>> = OnceLock::new();
    A.get_or_init(|| analysis(&Input::paper().rhombohedron))
}

/// The right prism's case analysis over Q (P02's input), once.
fn prism() -> &'static BoxAnalysis<QMal> {
    static A: OnceLock<BoxAnalysis<QMal>> = OnceLock::new();
    A.get_or_init(|| analysis(&Input::paper().prism))
}

/// The orthogonal parallelepiped's and the cube's analyses (P03), once.
fn boxes() -> &'static (BoxAnalysis<QMal>, BoxAnalysis<QMal>) {
    static A: OnceLock<(BoxAnalysis<QMal>, BoxAnalysis<QMal>)> = OnceLock::new();
    A.get_or_init(|| (analysis(&Input::paper().orthogonal), analysis(&Input::paper().cube)))
}

fn verdict(c: &ClaimResult) -> String {
    c.verdict().to_string()
}

/// The statements of the obligations that failed.
fn failed(c: &ClaimResult) -> Vec<String> {
    c.obligations().iter().filter(|o| !o.checked()).map(|o| o.statement().to_string()).collect()
}

/// P01 proved on its inputs; a wrong screw axis (1, 1, -1) refutes it
/// (the rotations are not about that axis and the translation is not
/// along it); the prism's analysis in place of the rhombohedron's (a
/// perturbed shape) refutes it too (its motion through BP is a plane).
#[test]
fn p01_screw_and_its_mutations() {
    let input = Input::paper();
    let c = parallelepiped::p01(rhombohedron(), &input, 0.0).unwrap();
    assert_eq!(verdict(&c), "proved", "{:?}", failed(&c));
    assert!(c.finding().contains("screw about its three-fold axis (1, 1, 1)"), "{}", c.finding());
    let wrong = Input { screw_axis: [1, 1, -1], ..Input::paper() };
    let c = parallelepiped::p01(rhombohedron(), &wrong, 0.0).unwrap();
    assert_eq!(verdict(&c), "refuted");
    let f = failed(&c);
    assert_eq!(f.len(), 2, "{f:?}");
    assert!(f[0].contains("exactly the rotations about (1, 1, -1)") && f[1].contains("is along (1, 1, -1)"), "{f:?}");
    let c = parallelepiped::p01(prism(), &input, 0.0).unwrap();
    assert_eq!(verdict(&c), "refuted");
    assert!(failed(&c).iter().any(|s| s.contains("[z] are exactly the rotations about (1, 1, 1)")), "{:?}", failed(&c));
}

/// P02 proved on its inputs; a wrong normal (u's direction (1, 0, 0)) of
/// the plane of axes refutes it (neither the plane nor the half-turn
/// matches); the rhombohedron in place of the prism (a perturbed shape, no
/// edge vector orthogonal to the other two) refutes it too.
#[test]
fn p02_right_prism_and_its_mutations() {
    let input = Input::paper();
    let c = parallelepiped::p02(prism(), &input, 0.0).unwrap();
    assert_eq!(verdict(&c), "proved", "{:?}", failed(&c));
    assert!(c.finding().contains("(t orthogonal to the other two edge vectors)"), "{}", c.finding());
    let wrong = Input { prism_normal: Some([1, 0, 0]), ..Input::paper() };
    let c = parallelepiped::p02(prism(), &wrong, 0.0).unwrap();
    assert_eq!(verdict(&c), "refuted");
    let f = failed(&c);
    assert!(f.iter().any(|s| s.contains("axes orthogonal to (1, 0, 0)")), "{f:?}");
    assert!(f.iter().any(|s| s.contains("half-turns about (1, 0, 0)") && s.contains("counted 0")), "{f:?}");
    let rh = Input { prism: Input::paper().rhombohedron, ..Input::paper() };
    let c = parallelepiped::p02(rhombohedron(), &rh, 0.0).unwrap();
    assert_eq!(verdict(&c), "refuted");
    assert!(failed(&c)[0].contains("orthogonal to the other two") && failed(&c)[0].contains("counted 0"));
}

/// P03 proved on its inputs; compared with the box 2 × 4 × 5 instead of
/// 2 × 4 × 6 (a perturbed shape) it is refuted: the same seven component
/// names, but other rotation ideals.
#[test]
fn p03_box_and_its_mutation() {
    let (orth, cube) = boxes();
    let c = parallelepiped::p03(orth, cube, &Input::paper(), 0.0).unwrap();
    assert_eq!(verdict(&c), "proved", "{:?}", failed(&c));
    let wrong = Input { box_sizes: "2, 4, 5".into(), ..Input::paper() };
    let c = parallelepiped::p03(orth, cube, &wrong, 0.0).unwrap();
    assert_eq!(verdict(&c), "refuted");
    assert_eq!(failed(&c).len(), 1);
    assert!(failed(&c)[0].contains("the components of the box 2, 4, 5"), "{:?}", failed(&c));
}

/// P04 proved; with a flipped sign in the formula's second term it is
/// refuted, the counterexample named (the generic shape, whose cone is the
/// line (2, 2, 1) and not the wrong formula's axis).
#[test]
fn p04_tangent_formula_and_its_mutation() {
    let input = Input { seeded: 6, ..Input::paper() };
    let c = parallelepiped::p04(QMal, &input).unwrap();
    assert_eq!(verdict(&c), "proved", "{:?}", failed(&c));
    let wrong = Input { formula: [1, -1, 1], ..input };
    let c = parallelepiped::p04(QMal, &wrong).unwrap();
    assert_eq!(verdict(&c), "refuted");
    let f = failed(&c);
    assert!(
        f.iter().any(|s| s.starts_with("2,0,0; 1,3,0; 1,1,4: ") && s.contains("the line of the axis (2, 2, 1)")),
        "{f:?}"
    );
    assert!(f.iter().any(|s| s.contains("seeded shapes") && s.contains("counterexample")), "{f:?}");
}

/// The curve argument of P05 at the generic shape (its own model), once.
fn generic_curve() -> &'static CurveAtBp {
    static C: OnceLock<CurveAtBp> = OnceLock::new();
    C.get_or_init(|| curve_at_bp(QMal, &Input::paper().generic).unwrap())
}

/// P05 proved: the curve through BP exists (the saturation vanishes at
/// BP) and its degree bounds meet at 13 (the Hilbert polynomials and the
/// eliminant's factors as Singular finds them: 22s − 54, 19s − 42, 13 · 6).
/// Mutations: a claimed degree 12 is corrected to 13 (the finding names
/// it); the wrong formula fails the tangent obligation (refuted); the
/// model with c flipped in its first row fails the existence obligation
/// (BP isolated: the saturation's Hilbert polynomial is 3s + 40, its basis
/// not zero at BP) and is refuted.
#[test]
fn p05_curve_and_its_mutations() {
    let c = generic_curve();
    assert_eq!(c.saturation.polynomial_text().as_deref(), Some("22s − 54"));
    assert_eq!(c.curve.polynomial_text().as_deref(), Some("19s − 42"));
    assert_eq!(c.factors_text(), "13 (at π(BP)), 6");
    assert_eq!((c.degree_bounds(), c.degree()), (Some((13, 13)), Some(13)));
    let r = parallelepiped::p05_with(QMal, &Input::paper(), c, 0.0).unwrap();
    assert_eq!(verdict(&r), "proved", "{:?}", failed(&r));
    assert!(r.finding().contains("of degree 13"), "{}", r.finding());
    let wrong = Input { curve_degree: 12, ..Input::paper() };
    let r = parallelepiped::p05_with(QMal, &wrong, c, 0.0).unwrap();
    assert_eq!(verdict(&r), "corrected");
    assert!(r.all_checked() && r.finding().starts_with("Corrected: the degree is 13, not 12."), "{}", r.finding());
    let r = parallelepiped::p05_with(QMal, &Input { formula: [1, 1, -1], ..Input::paper() }, c, 0.0).unwrap();
    assert_eq!(verdict(&r), "refuted");
    assert_eq!(failed(&r).len(), 1);
    assert!(failed(&r)[0].contains("smooth curve germ"));
    let r = parallelepiped::p05(QMal, &Input { generic_flipped_c: Some(0), ..Input::paper() }).unwrap();
    assert_eq!(verdict(&r), "refuted");
    let f = failed(&r);
    assert!(f[0].contains("J : x^∞") && f[0].contains("Hilbert polynomial 3s + 40"), "{f:?}");
}

/// P06 proved (the sweeps at rational s); a flipped sign in the formula
/// fails the second sweep (its lines are the formula's), not the first
/// (there the formula vanishes).
#[test]
fn p06_sweeps_and_their_mutation() {
    let c = parallelepiped::p06(QMal, &Input::paper()).unwrap();
    assert_eq!(verdict(&c), "proved", "{:?}", failed(&c));
    let change = c.facts().iter().find(|f| f.statement().contains("t = (s, 0, 2): where")).unwrap();
    assert_eq!(change.value(), "between s = 0 (undecided) and s = 1/2 (plane)");
    let c = parallelepiped::p06(QMal, &Input { formula: [-1, 1, 1], ..Input::paper() }).unwrap();
    assert_eq!(verdict(&c), "refuted");
    let f = failed(&c);
    assert_eq!(f.len(), 1);
    assert!(f[0].contains("v = (s, 3, 0)"), "{f:?}");
}

/// The first-order cone at BP ([`first_order`]) on both backends: the
/// rhombohedron's line (1, 1, 1), the prism's plane z = 0 (formula zero),
/// the cube undecided at first order; and a shape where BP is isolated is
/// recognised as such, never as a line.
#[test]
fn first_order_cone_at_bp() {
    let rh = first_order(QMal, &Shape::new("2,1,1; 1,2,1; 1,1,2"), [1, 1, 1]).unwrap();
    assert!(matches!(&rh.cone, Cone::Line(_)) && rh.tangent_is_formula(&QMal) && rh.rank_a_at_bp == 3);
    let n = first_order(QNum, &Shape::new("2,1,1; 1,2,1; 1,1,2"), [1, 1, 1]).unwrap();
    assert_eq!(n.cone_text(&QNum), rh.cone_text(&QMal));
    let pr = first_order(QMal, &Shape::new("2,0,0; 1,2,0; 0,0,2"), [1, 1, 1]).unwrap();
    assert_eq!(pr.cone_text(&QMal), "the plane of axes orthogonal to (0, 0, 1)");
    assert!(pr.formula.iter().all(|c| tetrapair::field::Ring::is_zero(&QMal, c)));
    let cube = first_order(QMal, &Shape::new("2,0,0; 0,2,0; 0,0,2"), [1, 1, 1]).unwrap();
    assert_eq!(cube.cone_kind(), "undecided");
    assert!(first_order(QMal, &Shape::new("1,0,0; 2,0,0; 0,0,1"), [1, 1, 1]).is_err(), "a flat shape is refused");
}

/// The proof binary `parallelepiped-claims` on its cheap claims (P04–P06;
/// P01–P03 are decided in-process above on the shared analyses, and
/// `.ci/run` runs the binary on all): exit 0, the verdicts, the same JSON
/// on both backends and on one and two threads (P04 and P06: P05 takes
/// 0.6 s on malachite but 3.7 s on num, past what the comparison may add
/// to CI; its JSON was compared by hand, byte-identical), the text form,
/// and exit 2 on an unknown claim id, a bad format or thread count.
#[test]
fn parallelepiped_claims_binary() {
    let run = |args: &[&str]| crate::common::run_binary(env!("CARGO_BIN_EXE_parallelepiped-claims"), args);
    let all = run(&["--no-timings", "--format", "json", "--claim", "P04,P05,P06"]);
    assert_eq!(all.0, 0, "{}", all.2);
    let v: serde_json::Value = serde_json::from_str(&all.1).unwrap();
    assert_eq!(v["family"], "parallelepiped");
    let verdicts: Vec<(&str, &str)> = v["claims"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["id"].as_str().unwrap(), c["verdict"].as_str().unwrap()))
        .collect();
    assert_eq!(verdicts, [("P04", "proved"), ("P05", "proved"), ("P06", "proved")]);
    let args = ["--no-timings", "--format", "json", "--claim", "P04,P06"];
    let mal = run(&args);
    assert_eq!(mal.0, 0, "{}", mal.2);
    let num = run(&[&args[..], &["--backend", "num"]].concat());
    assert_eq!(mal, num, "the JSON differs between the backends");
    let two = run(&[&args[..], &["--threads", "2"]].concat());
    let one = run(&[&args[..], &["--threads", "1"]].concat());
    assert_eq!(one, two);
    assert_eq!(one, mal);
    let (code, out, _) = run(&["--no-timings", "--claim", "p04", "--claim", "P06"]);
    assert_eq!(code, 0);
    assert!(out.contains("2 parallelepiped claims: 2 proved, 0 corrected, 0 refuted, 0 open;"), "{out}");
    assert!(out.contains("P04  proved") && !out.contains("P01"), "{out}");
    let (code, _, err) = run(&["--claim", "P9"]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown claim id `P9`") && err.contains("P01, P02, P03, P04, P05, P06"), "{err}");
    let (code, _, err) = run(&["--format", "yaml"]);
    assert_eq!(code, 2);
    assert!(err.contains("--format"));
    let (code, _, err) = run(&["--threads", "0", "--claim", "P05"]);
    assert_eq!(code, 2);
    assert!(err.contains("--threads"), "{err}");
}
