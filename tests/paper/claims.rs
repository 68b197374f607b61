//! The claim list and the verify driver.

use tetrapair::proof::{all_claims, claim, Verdict, VerifyReport};

#[test]
fn claims_md_lists_c01_to_c22_in_order() {
    let ids: Vec<String> = all_claims().into_iter().map(|c| c.id).collect();
    let want: Vec<String> = (1..=22).map(|i| format!("C{i:02}")).collect();
    assert_eq!(ids, want);
    assert!(all_claims().iter().all(|c| !c.statement.is_empty() && !c.section.is_empty()));
}

#[test]
fn claims_copy_matches_shared_paper_when_present() {
    let shared = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/paper/CLAIMS.md");
    match std::fs::read_to_string(shared) {
        Ok(text) => assert_eq!(text, tetrapair::proof::claims::CLAIMS_MD, "data/CLAIMS.md is stale"),
        Err(_) => eprintln!("notice: {shared} not present; copy check skipped"),
    }
}

#[test]
fn unknown_claim_is_a_typed_error() {
    assert!(matches!(claim("C99"), Err(tetrapair::Error::UnknownClaim { .. })));
    assert!(matches!(claim("X1"), Err(tetrapair::Error::UnknownClaim { .. })));
    assert_eq!(claim("c5").unwrap().id, "C05");
}

#[test]
fn an_empty_run_lists_every_claim_open() {
    let r = VerifyReport::assemble(&[]).expect("no outcomes, no duplicate key");
    assert_eq!(r.claims.len(), 22);
    assert!(r.claims.iter().all(|c| c.verdict() == Verdict::Open));
    assert_eq!(r.exit_code(false), 0);
    assert_eq!(r.exit_code(true), 1, "--strict fails while claims are open");
}
