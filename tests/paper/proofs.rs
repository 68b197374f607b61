//! The proof binaries and `tetrapair verify`, run as a user runs them:
//! exit codes, the verdict table and the derived formulas (snapshots).

use std::process::Command;

fn run(bin: &str, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(bin).args(args).output().expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("utf-8"),
        String::from_utf8(out.stderr).expect("utf-8"),
    )
}

const TETRAPAIR: &str = env!("CARGO_BIN_EXE_tetrapair");

#[test]
fn constraints_binary_checks_every_obligation() {
    let (code, out, _) = run(env!("CARGO_BIN_EXE_constraints"), &["--no-timings", "--quiet"]);
    assert_eq!(code, 0, "{out}");
    assert_snap!("proof_constraints", out);
}

#[test]
fn closed_forms_binary_checks_every_obligation() {
    let (code, out, _) = run(env!("CARGO_BIN_EXE_closed-forms"), &["--no-timings", "--quiet"]);
    assert_eq!(code, 0, "{out}");
    assert_snap!("proof_closed_forms", out);
}

#[test]
fn mobility_binary_checks_every_obligation() {
    let (code, out, _) = run(env!("CARGO_BIN_EXE_mobility"), &["--no-timings", "--quiet"]);
    assert_eq!(code, 0, "{out}");
    assert_snap!("proof_mobility", out);
}

#[test]
fn limit_binary_checks_every_obligation() {
    let (code, out, _) = run(env!("CARGO_BIN_EXE_limit"), &["--no-timings", "--quiet"]);
    assert_eq!(code, 0, "{out}");
    assert_snap!("proof_limit", out);
}

#[test]
fn proof_binaries_reject_bad_flags() {
    let (code, _, err) = run(env!("CARGO_BIN_EXE_constraints"), &["--frobnicate"]);
    assert_eq!(code, 2);
    assert!(err.contains("--frobnicate"), "{err}");
}

#[test]
fn verify_table_lists_every_claim() {
    let (code, out, err) = run(TETRAPAIR, &["verify", "--no-timings"]);
    assert_eq!(code, 0, "{out}");
    for family in ["constraints", "closed-forms", "mobility", "limit", "singular-poses"] {
        assert!(err.contains(&format!("[ok] {family}")), "progress lines: {err}");
    }
    // The table, its summary line and the readings note (up to the blank
    // line before the findings).
    let table: String = out.lines().take_while(|l| !l.is_empty()).collect::<Vec<_>>().join("\n");
    assert_snap!("verdict_table", table);
}

#[test]
fn verify_json_has_claims_formulas_and_schema() {
    let (code, out, _) = run(TETRAPAIR, &["verify", "--format", "json", "--quiet", "--no-timings"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
    assert_eq!(v["schema"], 1);
    let claims = v["claims"].as_array().expect("claims");
    assert_eq!(claims.len(), 22);
    for c in claims {
        for key in ["id", "verdict", "method", "seconds"] {
            assert!(c.get(key).is_some(), "claim lacks {key}: {c}");
        }
        // An open claim says why: not implemented, or (C18) what was shown
        // and what was not.
        if c["verdict"] == "open" {
            let finding = c["finding"].as_str().unwrap();
            assert!(finding == "not yet implemented" || finding.starts_with("Open: "), "{c}");
        }
    }
    let formulas = v["formulas"].as_array().expect("formulas");
    let mut text = String::new();
    for f in formulas {
        text.push_str(&format!(
            "{}\n  text:  {}\n  latex: {}\n",
            f["name"].as_str().unwrap(),
            f["text"].as_str().unwrap(),
            f["latex"].as_str().unwrap()
        ));
    }
    assert!(formulas.len() >= 6 + 3 + 8, "six coplanarity equations, three type I planes, eight type 3 directions");
    assert_snap!("derived_formulas", text);
}

#[test]
fn strict_fails_exactly_when_claims_are_open() {
    // The open count comes from the JSON report, so this test follows the
    // verdicts instead of pinning them: `--strict` must exit 1 while any
    // claim is open and 0 when none is (every obligation checks).
    let (_, json, _) = run(TETRAPAIR, &["verify", "--format", "json", "--no-timings"]);
    let v: serde_json::Value = serde_json::from_str(&json).expect("verify JSON");
    let open = v["claims"].as_array().expect("claims").iter().filter(|c| c["verdict"] == "open").count();
    let (code, out, _) = run(TETRAPAIR, &["verify", "--strict", "--quiet", "--no-timings"]);
    if open > 0 {
        assert_eq!(code, 1, "{out}");
        assert!(out.contains("claims still open"), "{out}");
    } else {
        assert_eq!(code, 0, "{out}");
        assert!(!out.contains("claims still open"), "{out}");
    }
}

#[test]
fn verify_one_claim_and_unknown_claim() {
    let (code, out, _) = run(TETRAPAIR, &["verify", "--claim", "c11", "--quiet", "--no-timings"]);
    assert_eq!(code, 0);
    assert!(out.contains("C11   corrected"), "{out}");
    assert!(out.contains("C01   not run"), "other families were not run: {out}");
    let (code, _, err) = run(TETRAPAIR, &["verify", "--claim", "C99"]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown claim `C99`"), "{err}");
    // The range named is CLAIMS.md's, not a number typed once (it said C21
    // after C22 was added).
    let claims = tetrapair::proof::claims::all_claims();
    let range = format!("(claims are {} to {})", claims[0].id, claims[claims.len() - 1].id);
    assert!(err.contains(&range), "{err}");
}
