//! Mutation tests: every proof family, run on a perturbed input (a label of
//! the geometry, a sign of the rotation, a coefficient of a closed form, an
//! expected count), must fail at least one obligation and change at least
//! one verdict — so no family's checks are blind to its input. Each family
//! has at least one mutation of what it computes from, not only of an
//! expected number (the box family's: a vertex of the box moved). Plus a scan of `src/` for
//! obligations or decisions written with a literal `true`/`false`.

use std::collections::BTreeMap;
use tetrapair::mechanism::rotation::RotationModel;
use tetrapair::proof::families::{closed_forms, constraints, convexity, limit, manifold, mobility, poses, topology};
use tetrapair::proof::{FamilyOutcome, Verdict};

fn verdicts(o: &FamilyOutcome) -> BTreeMap<String, Verdict> {
    o.claims.iter().map(|c| (c.id().to_string(), c.verdict())).collect()
}

/// The paper's run checks everything; the perturbed run fails an
/// obligation and changes the verdict of `claim` (from `before` to `after`).
fn assert_mutation_caught(
    paper: FamilyOutcome,
    perturbed: FamilyOutcome,
    claim: &str,
    before: Verdict,
    after: Verdict,
) {
    assert!(paper.all_checked(), "{}: the paper's inputs check", paper.family);
    let (_, failed) = perturbed.obligation_counts();
    assert!(failed >= 1, "{}: the perturbation fails no obligation", perturbed.family);
    let (v0, v1) = (verdicts(&paper), verdicts(&perturbed));
    assert_eq!(v0[claim], before, "{claim} on the paper's inputs");
    assert_eq!(v1[claim], after, "{claim} on the perturbed inputs");
    let failing: Vec<&str> = perturbed
        .claims
        .iter()
        .filter(|c| c.id() == claim)
        .flat_map(|c| c.obligations())
        .filter(|o| !o.checked())
        .map(|o| o.statement())
        .collect();
    assert!(!failing.is_empty(), "{claim}: a failed obligation of the claim itself");
}

#[test]
fn constraints_catches_relabelled_geometry() {
    let paper = constraints::run_with(&constraints::Input::paper()).unwrap();
    // Q1 and Q2 exchanged at BP: a sign of the geometry.
    let input = constraints::Input { bp_labels: [2, 1, 3, 4], ..constraints::Input::paper() };
    let bad = constraints::run_with(&input).unwrap();
    assert_mutation_caught(paper, bad, "C02", Verdict::Proved, Verdict::Refuted);
}

#[test]
fn constraints_catches_a_wrong_equation_count() {
    let paper = constraints::run_with(&constraints::Input::paper()).unwrap();
    let bad = constraints::run_with(&constraints::Input { equations: 13, ..constraints::Input::paper() }).unwrap();
    assert_mutation_caught(paper, bad, "C02", Verdict::Proved, Verdict::Refuted);
}

#[test]
fn closed_forms_catches_a_wrong_coefficient() {
    let paper = closed_forms::run_with(&closed_forms::Input::paper()).unwrap();
    // The correction of Eq. (18) with 3/4 in place of 2/3.
    let bad = closed_forms::run_with(&closed_forms::Input { c11_coefficient: (3, 4), ..closed_forms::Input::paper() })
        .unwrap();
    assert_mutation_caught(paper, bad, "C11", Verdict::Corrected, Verdict::Refuted);
}

#[test]
fn rotational_manifold_catches_a_wrong_family_count() {
    let paper = manifold::run_with(&manifold::Input::paper()).unwrap();
    let bad = manifold::run_with(&manifold::Input { claimed_families: 8, ..manifold::Input::paper() }).unwrap();
    // The exact-description reading loses its correction; the headline
    // (as printed, the converse) does not rest on the count.
    let exact = |o: &FamilyOutcome| o.claims[0].readings().iter().find(|r| !r.headline()).unwrap().verdict();
    assert_eq!(exact(&paper), Verdict::Corrected);
    assert_eq!(exact(&bad), Verdict::Refuted);
    let (_, failed) = bad.obligation_counts();
    assert!(failed >= 1, "the wrong count fails an obligation");
    assert_eq!(bad.claims[0].verdict(), Verdict::Proved);
}

#[test]
fn rotational_manifold_catches_a_claim_without_the_body_diagonals() {
    // Without the body-diagonal lines among the claimed families, the type 3
    // components lie outside them: the printed (converse) reading fails.
    let paper = manifold::run_with(&manifold::Input::paper()).unwrap();
    let bad = manifold::run_with(&manifold::Input { body_diagonals: false, ..manifold::Input::paper() }).unwrap();
    assert_mutation_caught(paper, bad, "C03", Verdict::Proved, Verdict::Refuted);
}

#[test]
fn mobility_catches_a_wrong_mobility() {
    let paper = mobility::run_with(&mobility::Input::paper()).unwrap();
    let bad = mobility::run_with(&mobility::Input { on_lines: 4, ..mobility::Input::paper() }).unwrap();
    assert_mutation_caught(paper, bad, "C20", Verdict::Proved, Verdict::Refuted);
}

#[test]
fn limit_catches_a_wrong_special_value() {
    let paper = limit::run_with(&limit::Input::paper()).unwrap();
    let bad = limit::run_with(&limit::Input { diagonal_tan2: 3, ..limit::Input::paper() }).unwrap();
    assert_mutation_caught(paper, bad, "C18", Verdict::Open, Verdict::Refuted);
}

#[test]
fn singular_poses_catch_a_wrong_count() {
    for (input, claim) in [
        (poses::Input { cp_from_bp: 7, ..poses::Input::paper() }, "C13"),
        (poses::Input { tv_from_bp: 11, ..poses::Input::paper() }, "C15"),
        (poses::Input { tf_from_bp: 9, ..poses::Input::paper() }, "C16"),
    ] {
        let paper = poses::run_with(&poses::Input::paper()).unwrap();
        let bad = poses::run_with(&input).unwrap();
        assert_mutation_caught(paper, bad, claim, Verdict::Corrected, Verdict::Refuted);
    }
}

#[test]
fn topology_catches_a_wrong_tangent_dimension() {
    let paper = topology::run_with(&topology::Input::paper()).unwrap();
    let bad = topology::run_with(&topology::Input { tangent_dim: 4, ..topology::Input::paper() }).unwrap();
    assert_mutation_caught(paper, bad, "C21", Verdict::Proved, Verdict::Refuted);
}

/// The sign of the `w` term of R[3][2] flipped: a sign of the geometry
/// every family computes its motions and poses from (issue #24 section 6).
/// The rotational manifold's run on it is in `fault.rs` (the whole
/// `verify`).
fn flipped() -> RotationModel {
    RotationModel::flipped(2, 1).expect("off the diagonal")
}

#[test]
fn closed_forms_catch_a_flipped_rotation_sign() {
    let paper = closed_forms::run_with(&closed_forms::Input::paper()).unwrap();
    let bad = closed_forms::run_with(&closed_forms::Input::paper().with_rotation(flipped())).unwrap();
    assert_mutation_caught(paper, bad, "C08", Verdict::Proved, Verdict::Refuted);
}

#[test]
fn mobility_catches_a_flipped_rotation_sign() {
    let paper = mobility::run_with(&mobility::Input::paper()).unwrap();
    let bad = mobility::run_with(&mobility::Input::paper().with_rotation(flipped())).unwrap();
    assert_mutation_caught(paper, bad, "C20", Verdict::Proved, Verdict::Refuted);
}

/// C18 is open, not proved: the interior of the conic is checked at exact
/// points on rays only (issue #24 section 5); its finding says so.
#[test]
fn c18_says_what_was_shown() {
    let paper = limit::run_with(&limit::Input::paper()).unwrap();
    let c18 = &paper.claims[0];
    assert_eq!(c18.verdict(), Verdict::Open);
    assert!(c18.all_checked());
    assert!(c18.finding().starts_with("Open: what is proved exactly is the conic"), "{}", c18.finding());
    assert!(c18.method().contains("not proved for every point"), "{}", c18.method());
}

#[test]
fn limit_catches_a_flipped_rotation_sign() {
    let paper = limit::run_with(&limit::Input::paper()).unwrap();
    let bad = limit::run_with(&limit::Input::paper().with_rotation(flipped())).unwrap();
    assert_mutation_caught(paper, bad, "C18", Verdict::Open, Verdict::Refuted);
}

#[test]
fn singular_poses_catch_a_flipped_rotation_sign() {
    for claim in ["C13", "C15", "C16"] {
        let paper = poses::run_with(&poses::Input::paper()).unwrap();
        let bad = poses::run_with(&poses::Input::paper().with_rotation(flipped())).unwrap();
        assert_mutation_caught(paper, bad, claim, Verdict::Corrected, Verdict::Refuted);
    }
}

#[test]
fn topology_catches_a_flipped_rotation_sign() {
    let paper = topology::run_with(&topology::Input::paper()).unwrap();
    let bad = topology::run_with(&topology::Input::paper().with_rotation(flipped())).unwrap();
    assert!(bad.checks.iter().any(|o| !o.checked()), "an edge of the pose graph fails its exact check");
    assert_mutation_caught(paper, bad, "C21", Verdict::Proved, Verdict::Refuted);
}

#[test]
fn convexity_catches_a_flipped_rotation_sign() {
    let paper = convexity::run_with(&convexity::Input::paper()).unwrap();
    let bad = convexity::run_with(&convexity::Input::paper().with_rotation(flipped())).unwrap();
    assert_mutation_caught(paper, bad, "C22", Verdict::Corrected, Verdict::Refuted);
}

/// The box pipeline given the box 2 × 2 × 3 where B02 expects the cube
/// (the mechanism B02 computes from): it has 8 components, not C03's ten,
/// so B02 goes from proved to refuted. (Until 2026-12-24 this test moved
/// the vertex P1 by (1/2, 0, 0); that mechanism's case analysis ran into
/// its 20 s budget, so the test was caught by a timeout after about a
/// minute, not by a computed count.)
#[test]
fn boxed_catches_a_wrong_box_given_as_the_cube() {
    use malachite_q::Rational;
    use tetrapair::mechanism::linkage::Mechanism;
    use tetrapair::proof::{families::boxed, Backend};
    let only = vec!["B02".to_string()];
    let paper =
        boxed::run_on(Backend::Malachite, &boxed::Input { only: only.clone(), ..boxed::Input::paper() }).unwrap();
    let wrong = Mechanism::boxed(Rational::from(2), Rational::from(2), Rational::from(3)).expect("positive sizes");
    let bad = boxed::run_on(Backend::Malachite, &boxed::Input { cube: wrong, only, ..boxed::Input::paper() }).unwrap();
    let b02 = bad.claims.iter().find(|c| c.id() == "B02").expect("B02");
    assert!(
        b02.obligations().iter().any(|o| !o.checked() && o.statement().contains("components of the box 2 × 2 × 2")),
        "the count of components is what fails"
    );
    assert_mutation_caught(paper, bad, "B02", Verdict::Proved, Verdict::Refuted);
}

/// The top-level arguments of the call starting at `open` (the index of
/// its opening parenthesis), or `None` if unbalanced.
fn call_args(src: &str, open: usize) -> Option<Vec<String>> {
    let mut depth = 0usize;
    let mut args = Vec::new();
    let mut cur = String::new();
    let mut in_str = false;
    let mut prev = '\0';
    for ch in src[open..].chars() {
        if in_str {
            cur.push(ch);
            if ch == '"' && prev != '\\' {
                in_str = false;
            }
            prev = if prev == '\\' && ch == '\\' { '\0' } else { ch };
            continue;
        }
        match ch {
            '"' => {
                in_str = true;
                cur.push(ch);
            }
            '(' | '[' | '{' => {
                depth += 1;
                if depth > 1 {
                    cur.push(ch);
                }
            }
            ')' | ']' | '}' => {
                depth -= 1;
                if depth == 0 {
                    args.push(cur.trim().to_string());
                    return Some(args);
                }
                cur.push(ch);
            }
            ',' if depth == 1 => args.push(std::mem::take(&mut cur).trim().to_string()),
            _ => cur.push(ch),
        }
        prev = ch;
    }
    None
}

fn rust_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// No obligation is a literal: `Obligation::check(…, true)` (or `false`)
/// and `decide(Some(true), …)` would be checks that cannot fail.
#[test]
fn no_obligation_or_decision_is_a_literal() {
    let mut files = Vec::new();
    rust_files(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), &mut files);
    let literal = |a: &str| matches!(a, "true" | "false" | "Some(true)" | "Some(false)");
    let mut offences = Vec::new();
    let mut calls = 0;
    for f in &files {
        let src = std::fs::read_to_string(f).unwrap();
        for pat in ["Obligation::check(", "Obligation::new(", "decide("] {
            for (i, _) in src.match_indices(pat) {
                let line_start = src[..i].rfind('\n').map_or(0, |n| n + 1);
                let in_comment = src[line_start..i].trim_start().starts_with("//");
                if in_comment || (pat == "decide(" && src[..i].ends_with("fn ")) {
                    continue;
                }
                let Some(args) = call_args(&src, i + pat.len() - 1) else { continue };
                calls += 1;
                let bad = match pat {
                    "decide(" => args.first().is_some_and(|a| literal(a)) || args.get(1).is_some_and(|a| a == "true"),
                    _ => args.last().is_some_and(|a| literal(a)),
                };
                if bad {
                    offences.push(format!("{}: {pat}{})", f.display(), args.join(", ")));
                }
            }
        }
    }
    assert!(calls > 100, "the scan found the calls ({calls})");
    assert!(offences.is_empty(), "literal obligations or decisions:\n{}", offences.join("\n"));
}

/// The scanner itself sees a literal (a negative control).
#[test]
fn the_literal_scan_sees_a_literal() {
    let src = "x(Obligation::check(format!(\"a, b {}\", (1, 2)), true))";
    let i = src.find("Obligation::check(").unwrap() + "Obligation::check(".len() - 1;
    let args = call_args(src, i).unwrap();
    assert_eq!(args.len(), 2);
    assert_eq!(args[1], "true");
}

/// A data key produced twice is an error, not an overwrite: within one
/// family and across families in `VerifyReport::assemble`.
#[test]
fn duplicate_data_keys_are_errors() {
    let t = topology::run().unwrap();
    let mut data = t.data.clone();
    let again = data.set_topology(t.data.topology().unwrap().clone());
    assert!(matches!(again, Err(tetrapair::Error::DuplicateData { key: "topology" })));
    let twice = tetrapair::proof::VerifyReport::assemble(&[t.clone(), t.clone()]);
    assert!(matches!(twice, Err(tetrapair::Error::DuplicateData { key: "topology" })));
    let once = tetrapair::proof::VerifyReport::assemble(&[t]).unwrap();
    assert!(once.data.topology().is_some());
}

/// The topology data serializes with sorted keys, directly and inside the
/// verify report alike (the JSON bytes do not depend on field order).
#[test]
fn topology_data_keys_are_sorted() {
    let t = topology::run().unwrap();
    let d = t.data.topology().unwrap();
    let direct = serde_json::to_string(d).unwrap();
    let via_value = serde_json::to_string(&serde_json::to_value(d).unwrap()).unwrap();
    assert_eq!(direct, via_value);
}
