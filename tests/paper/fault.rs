//! A faulty model must fail, not panic (issue #24 section 1): every proof
//! family run with one sign of the Euler–Rodrigues matrix flipped
//! (`RotationModel::flipped(2, 1)`, the entry `2(yz + wx)` made
//! `2(yz − wx)`) reports failed obligations that name what is missing,
//! every family is reported, verdicts change and the run exits with
//! status 1. The model is an input of the run (`verify_in`), so the mutant
//! needs no edit of the source.

use std::collections::BTreeMap;
use tetrapair::mechanism::rotation::RotationModel;
use tetrapair::proof::registry::{families, Backend};
use tetrapair::proof::{verify_in, Verdict, VerifyReport};

/// The verdicts of `verify` on the paper's model (`/work/baseline`, the
/// table of CLAIMS.md).
const PAPER: [(&str, Verdict); 22] = [
    ("C01", Verdict::Proved),
    ("C02", Verdict::Proved),
    ("C03", Verdict::Proved),
    ("C04", Verdict::Proved),
    ("C05", Verdict::Proved),
    ("C06", Verdict::Proved),
    ("C07", Verdict::Proved),
    ("C08", Verdict::Proved),
    ("C09", Verdict::Proved),
    ("C10", Verdict::Proved),
    ("C11", Verdict::Corrected),
    ("C12", Verdict::Proved),
    ("C13", Verdict::Corrected),
    ("C14", Verdict::Proved),
    ("C15", Verdict::Corrected),
    ("C16", Verdict::Corrected),
    ("C17", Verdict::Corrected),
    ("C18", Verdict::Open),
    ("C19", Verdict::Refuted),
    ("C20", Verdict::Proved),
    ("C21", Verdict::Proved),
    ("C22", Verdict::Corrected),
];

fn faulty() -> RotationModel {
    RotationModel::flipped(2, 1).expect("an off-diagonal entry")
}

fn run_faulty() -> VerifyReport {
    verify_in(&families(), Backend::Malachite, faulty(), &mut |_| {}).expect("no duplicate data key")
}

/// The whole `verify` run on the faulty model: every family is reported
/// (none panicked: a caught panic would be a failed obligation saying
/// "panicked"), every family that computes a rotation fails an obligation
/// of its own and changes a verdict, and the run's exit status is 1. (The
/// manifold family refuses the model at its first step, the orthogonality
/// identities, instead of running its case analysis into the budgets.)
#[test]
fn a_flipped_rotation_sign_fails_every_family_without_a_panic() {
    let r = run_faulty();
    let paper: BTreeMap<&str, Verdict> = PAPER.into_iter().collect();
    assert_eq!(r.claims.len(), 22, "every claim is reported");
    let names: Vec<&str> = r.families.iter().map(|f| f.name.as_str()).collect();
    let registered: Vec<&str> = families().iter().map(|f| f.name).collect();
    assert_eq!(names, registered, "every family is reported, in registry order");
    let statements: Vec<&str> =
        r.claims.iter().flat_map(|c| c.obligations()).chain(&r.checks).map(|o| o.statement()).collect();
    assert!(statements.iter().all(|s| !s.contains("panicked")), "a family panicked");
    assert_eq!(r.exit_code(false), 1, "a faulty model fails the run");
    assert_eq!(r.exit_code(true), 1);
    for f in families() {
        let summary = r.families.iter().find(|s| s.name == f.name).expect("reported");
        let changed: Vec<&str> = r
            .claims
            .iter()
            .filter(|c| f.claims.contains(&c.id()) && c.verdict() != paper[c.id()])
            .map(|c| c.id())
            .collect();
        if f.name == "constraints" {
            // Derived from the geometry alone: no rotation, nothing changes.
            assert_eq!(summary.failed, 0, "constraints computes no rotation");
            assert!(changed.is_empty(), "constraints: {changed:?}");
            continue;
        }
        assert!(summary.failed >= 1, "{}: the faulty model fails no obligation", f.name);
        assert!(!changed.is_empty(), "{}: the faulty model changes no verdict", f.name);
        // The failures are the claims' own, and each names what failed.
        for id in changed {
            let c = r.claims.iter().find(|c| c.id() == id).expect("listed");
            let failed: Vec<&str> = c.obligations().iter().filter(|o| !o.checked()).map(|o| o.statement()).collect();
            assert!(!failed.is_empty(), "{id}: a verdict changed with no failed obligation of its own");
            assert!(failed.iter().all(|s| !s.trim().is_empty()), "{id}: a failed obligation says what failed");
        }
    }
}

/// The singular poses on the faulty model: the TV from BP no longer have
/// one coincident vertex pair each (the list the family used to index
/// blindly, `coincident[0]`, is empty at some), and the family reports it
/// as failed obligations of C15 rather than panicking.
#[test]
fn singular_poses_report_a_tv_with_no_coincidence() {
    use tetrapair::proof::families::poses;
    let bad = poses::run_with(&poses::Input::paper().with_rotation(faulty())).expect("runs to completion");
    let c15 = bad.claims.iter().find(|c| c.id() == "C15").expect("C15");
    assert_eq!(c15.verdict(), Verdict::Refuted);
    let failed: Vec<&str> = c15.obligations().iter().filter(|o| !o.checked()).map(|o| o.statement()).collect();
    assert!(
        failed.iter().any(|s| s.contains("exactly one coincident vertex pair")),
        "the missing coincidence is named: {failed:?}"
    );
}

/// Only off-diagonal entries can be flipped; the paper's model flips none.
#[test]
fn rotation_models_are_checked() {
    assert!(RotationModel::flipped(1, 1).is_none());
    assert!(RotationModel::flipped(3, 0).is_none());
    assert!(RotationModel::EULER_RODRIGUES.is_euler_rodrigues());
    assert_eq!(faulty().flipped_entry(), Some((2, 1)));
    assert_eq!(RotationModel::default(), RotationModel::EULER_RODRIGUES);
}
