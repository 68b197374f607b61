//! Regressions for the defects of issue 11 §3 found by trying the CLI as a
//! hostile user would (items 1, 2, 4, 5, 7, 8, 9, 10; items 3 and 6 are in
//! `factor`, the Gröbner part of 5 in `groebner`, 13 in `certificates`).
//! Every case runs the built binary.

use super::{tetrapair, TETRAPAIR};
use std::process::{Command, Stdio};

fn json(args: &[&str]) -> (i32, serde_json::Value, String) {
    let (code, out, err) = tetrapair(args);
    (code, serde_json::from_str(&out).unwrap_or(serde_json::Value::Null), err)
}

#[test]
fn item1_limit_theta_of_extreme_axes_is_not_zero() {
    for axis in ["0,1,10^17", "0,0.00000000000000001,1", "0, 1, 100000000000000000"] {
        let (code, v, err) = json(&["limit", "--axis", axis, "--format", "json"]);
        assert_eq!(code, 0, "{axis}: {err}");
        let theta = v["theta_max_deg"].as_f64().unwrap();
        // An axis this close to a cube axis ends near the type 1 limit, 90 deg.
        assert!((theta - 90.0).abs() < 1e-6, "{axis}: {theta}");
        assert_eq!(v["family"], "type I");
    }
    // Known answer at a moderate axis (tan(theta/2) = sqrt(5)/4), and decimals agree with fractions.
    let (_, v, _) = json(&["limit", "--axis", "0, 0.5, 1", "--format", "json"]);
    let want = 2.0 * (5f64.sqrt() / 4.0).atan().to_degrees();
    assert!((v["theta_max_deg"].as_f64().unwrap() - want).abs() < 1e-6, "{v}");
    // The axis is printed as the primitive integer vector of its direction.
    assert_eq!(v["axis"], serde_json::json!(["0", "1", "2"]));
    let (code, out, _) = tetrapair(&["limit", "--axis", "0,1,10^17"]);
    assert_eq!(code, 0);
    assert!(out.contains("theta_max = 90.000000 deg"), "{out}");
}

#[test]
fn item2_pose_at_any_angle_for_an_axis_outside_q_sqrt2_sqrt3() {
    for angle in ["0", "45", "60", "90", "-30", "135"] {
        let (code, v, err) = json(&["pose", "--axis", "0,1,2", "--angle", angle, "--format", "json"]);
        assert_eq!(code, 0, "{angle}: {err}");
        assert_eq!(v["family"], "type I");
        assert_eq!(v["constraints_satisfied"], true, "{angle}");
    }
    // --angle 0 and --tan-half 0 give the same pose.
    let (_, a, _) = json(&["pose", "--axis", "0,1,2", "--angle", "0", "--format", "json"]);
    let (_, b, _) = json(&["pose", "--axis", "0,1,2", "--tan-half", "0", "--format", "json"]);
    assert_eq!(a["quaternion"], b["quaternion"]);
    assert_eq!(a["b"], b["b"]);
}

#[test]
fn item4_strict_judges_only_the_claims_that_ran() {
    let (code, out, err) = tetrapair(&["verify", "--claim", "C05", "--strict", "--quiet"]);
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(out.contains("C05 proved"), "{out}");
    assert!(out.contains("C01 open: not run") && !out.contains("not yet implemented"), "{out}");
    assert!(!out.contains("FAILED"), "{out}");
    // The count line counts the claims that ran (C04–C12, closed-forms) and
    // names the others apart instead of calling them open.
    assert!(out.contains(", 0 open; ") && out.contains("; 13 not run (outside --claim)"), "{out}");
    let (code, _, err) = tetrapair(&["verify", "--claim", "C99"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn item5_check_answers_within_the_budget() {
    // A cheap exact evaluation at a point already refutes it.
    let (code, v, err) =
        json(&["check", "--quaternion", "w,x,0,0", "--translation", "(x+1)^100000,0,0", "--format", "json"]);
    assert_eq!(code, 1, "{err}");
    assert_eq!(v["verdict"], "refuted");
    assert_eq!(v["method"]["sampled"]["degree_bound"], 100_002);
    assert!(v["witness"]["value"].as_str().is_some_and(|s| s != "0"));
    let nonzero = v["constraints"].as_array().unwrap().iter().filter(|c| c["zero_at_witness"] == false).count();
    assert!(nonzero > 0);
    // Over the budget and fine at every sampled point: exit 2 naming the budget.
    let (code, _, err) = tetrapair(&["check", "--quaternion", "(w^2+x^2)^100, 0, 0, 0", "--translation", "0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("budget exceeded") && err.contains("120"), "{err}");
    // Within the degree budget but dense: the term budget is named.
    let (code, _, err) = tetrapair(&["check", "--quaternion", "(w+x+y+z)^30, 0, 0, 0", "--translation", "0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("budget exceeded") && err.contains("number of terms"), "{err}");
    // Dense and wrong: refuted at a sampled point, not expanded.
    let (code, v, err) =
        json(&["check", "--quaternion", "w,x,y,z", "--translation", "(w+x+y+z)^50/(w-x)^50, 0, 0", "--format", "json"]);
    assert_eq!(code, 1, "{err}");
    assert_eq!(v["verdict"], "refuted");
    // Negative control: the same identity rotation within the budget is proved.
    let (code, _, err) = tetrapair(&["check", "--quaternion", "(w^2+x^2)^10, 0, 0, 0", "--translation", "0,0,0"]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn item7_write_errors_are_exit_2_and_a_closed_pipe_is_quiet() {
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").expect("/dev/full");
    let out = Command::new(TETRAPAIR).arg("poses").stdout(full).output().expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cannot write to standard output"), "{err}");
    // A reader that goes away (`| head`): no panic, the command's own status.
    let mut child =
        Command::new(TETRAPAIR).arg("poses").stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("finishes");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(!err.contains("panicked") && err.is_empty(), "{err}");
}

#[test]
fn item8_an_unbalanced_parenthesis_is_named() {
    let cases = [
        ("(w,x,y,0", "unbalanced `(` at column 1"),
        ("w,x),y,0", "unbalanced `)` at column 4"),
        ("w,(x,(y),0", "unbalanced `(` at column 3"),
    ];
    for (q, needle) in cases {
        let (code, _, err) = tetrapair(&["check", "--quaternion", q, "--translation", "0,0,0"]);
        assert_eq!(code, 2, "{q}");
        assert!(err.contains(needle) && !err.contains("entries"), "{q}: {err}");
    }
}

#[test]
fn item9_output_paths_are_validated_first() {
    let (code, _, err) = tetrapair(&["certificate", "--system", "sympy", "--out", "/proc/x"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("/proc/x"), "{err}");
    let (code, out, err) = tetrapair(&["report", "--out", "/proc/x"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("tetrapair report") && err.contains("/proc/x"), "{err}");
    // No proof ran: no progress line, no table.
    assert!(!err.contains("closed-forms") && out.is_empty(), "{out}\n{err}");
    // Negative control: a writable path works.
    let dir = std::env::temp_dir().join(format!("tetrapair-cert-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("c03.sing");
    let (code, _, err) = tetrapair(&["certificate", "--system", "singular", "--out", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&path).unwrap().contains("ALL OK"));
}

#[test]
fn item10_help_has_no_rustdoc_links_and_lists_only_real_options() {
    for cmd in ["verify", "check", "pose", "poses", "limit", "topology", "certificate", "report", "families"] {
        let (code, out, _) = tetrapair(&[cmd, "--help"]);
        assert_eq!(code, 0, "{cmd}");
        assert!(!out.contains("[`") && !out.contains("super::"), "{cmd} --help:\n{out}");
    }
    let (_, out, _) = tetrapair(&["poses", "--help"]);
    for opt in ["--axis", "--angle", "--tan-half"] {
        assert!(!out.contains(opt), "poses --help lists {opt}:\n{out}");
    }
    let (code, _, err) = tetrapair(&["poses", "--angle", "3"]);
    assert_eq!(code, 2);
    assert!(err.contains("belong to `tetrapair pose`"), "{err}");
    // Leaving out the rotation names both ways to give it.
    let (code, _, err) = tetrapair(&["check", "--translation", "0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--quaternion") && err.contains("--rotation"), "{err}");
}

#[test]
fn item10_texts_have_no_empty_fields() {
    // No parameters: `parameters: none`, and a witness without `at`.
    let (code, out, _) = tetrapair(&["check", "--quaternion", "1,0,0,0", "--translation", "1,0,0"]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("parameters: none"), "{out}");
    assert!(out.contains("witness: the residual of") && !out.contains("at  the"), "{out}");
    let (_, out, _) = tetrapair(&["poses"]);
    assert!(!out.contains("; ;") && out.contains("no coincident vertices"), "{out}");
    let (_, out, _) = tetrapair(&["pose", "--axis", "1,0,0", "--angle", "30"]);
    assert!(out.contains("coincident: none") && !out.contains("coincident: \n"), "{out}");
}

#[test]
fn item10_sqrt_as_a_variable_and_full_turns() {
    // A parameter named `sqrt` does not break sqrt(2): a fixed rotation about x.
    let (code, v, err) =
        json(&["check", "--quaternion", "sqrt, sqrt(2)*sqrt, 0, 0", "--translation", "0,0,0", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(v["field"], "Q(sqrt(2))");
    assert_eq!(v["parameters"], serde_json::json!(["sqrt"]));
    // 360 deg is the identity, 390 deg is 30 deg.
    let (code, v, err) = json(&["pose", "--axis", "1,0,0", "--angle", "360", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let (_, zero, _) = json(&["pose", "--axis", "1,0,0", "--angle", "0", "--format", "json"]);
    assert_eq!(v["quaternion"], zero["quaternion"]);
    let (_, a, _) = json(&["pose", "--axis", "1,0,0", "--angle", "390", "--format", "json"]);
    let (_, b, _) = json(&["pose", "--axis", "1,0,0", "--angle", "30", "--format", "json"]);
    assert_eq!(a["quaternion"], b["quaternion"]);
    let (code, _, err) = tetrapair(&["pose", "--axis", "1,0,0", "--angle", "37"]);
    assert_eq!(code, 2);
    assert!(err.contains("multiples of 30 and 45") && err.contains("--tan-half"), "{err}");
}

#[test]
fn item10_families_table_is_aligned() {
    let (code, out, _) = tetrapair(&["families"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines.len() > 2);
    // The third column starts at the same character in every row.
    let start = |l: &str| {
        let first = l.find(' ').unwrap();
        let second = first + l[first..].find(|c: char| c != ' ').unwrap();
        let third = second + l[second..].find(' ').unwrap();
        third + l[third..].find(|c: char| c != ' ').unwrap()
    };
    let s0 = start(lines[0]);
    assert!(lines.iter().all(|l| start(l) == s0), "{out}");
}
