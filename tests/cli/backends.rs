//! `verify --backend malachite|num` (issue 11 §2): every proof family runs
//! on either bignum library, and the mathematical report — the JSON under
//! `--no-timings` — is the same bytes on both. Each backend decides every
//! claim with no failed obligation.

use super::{tetrapair, TETRAPAIR};
use std::process::{Command, Stdio};

/// Start `tetrapair verify --format json --no-timings --quiet --backend b`.
fn spawn_verify(backend: &str) -> std::process::Child {
    Command::new(TETRAPAIR)
        .args(["verify", "--format", "json", "--no-timings", "--quiet", "--backend", backend])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("tetrapair runs")
}

/// Wait for a run: (exit code, stdout, stderr).
fn finish(child: std::process::Child) -> (i32, String, String) {
    let out = child.wait_with_output().expect("tetrapair ends");
    let s = |b: Vec<u8>| String::from_utf8(b).expect("UTF-8 output");
    (out.status.code().unwrap_or(-1), s(out.stdout), s(out.stderr))
}

/// The claims that stay `open`: C18, whose interior is checked at exact
/// points on rays only (issue #24 section 5). Any other open claim fails.
const OPEN: [&str; 1] = ["C18"];

/// Every claim but those of [`OPEN`] decided, those still open, and no
/// family failed an obligation.
fn assert_all_decided(backend: &str, json: &str) {
    let v: serde_json::Value = serde_json::from_str(json).expect("valid JSON");
    let claims = v["claims"].as_array().expect("claims");
    assert_eq!(claims.len(), 22, "{backend}");
    for c in claims {
        let open = OPEN.contains(&c["id"].as_str().unwrap_or(""));
        assert_eq!(c["verdict"] == "open", open, "{backend}: {} is {}: {}", c["id"], c["verdict"], c["finding"]);
    }
    let families = v["families"].as_array().expect("families");
    assert_eq!(families.len(), 8, "{backend}: every family ran");
    for f in families {
        assert_eq!(f["failed"], 0, "{backend}: family {} failed obligations", f["name"]);
        assert!(f["obligations"].as_u64().unwrap() > 0, "{backend}: family {} checked nothing", f["name"]);
    }
    assert!(
        v["checks"].as_array().expect("checks").iter().all(|o| o["checked"] == true),
        "{backend}: a family-level check failed"
    );
}

#[test]
fn num_and_malachite_reports_are_byte_identical() {
    // Both runs at once (each is independent of the other).
    let (mal, num) = (spawn_verify("malachite"), spawn_verify("num"));
    let ((mc, mout, merr), (nc, nout, nerr)) = (finish(mal), finish(num));
    assert_eq!(mc, 0, "malachite: {merr}");
    assert_eq!(nc, 0, "num: {nerr}");
    assert_all_decided("malachite", &mout);
    assert_all_decided("num", &nout);
    if mout != nout {
        let line = mout.lines().zip(nout.lines()).position(|(a, b)| a != b).unwrap_or(0);
        panic!(
            "the reports differ from line {}:\nmalachite: {}\nnum:       {}",
            line + 1,
            mout.lines().nth(line).unwrap_or(""),
            nout.lines().nth(line).unwrap_or("")
        );
    }
    assert!(!merr.contains("[FAILED]") && !nerr.contains("[FAILED]"));
}

#[test]
fn the_timed_table_names_the_backend() {
    // One quick family (C18) on num: the text names the backend, the
    // progress lines too; the untimed text does not.
    let (code, out, err) = tetrapair(&["verify", "--claim", "C18", "--backend", "num"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.ends_with("backend: num\n"), "{out}");
    assert!(err.starts_with("backend: num\n"), "{err}");
    assert!(err.contains("[ok] limit"), "{err}");
    let (code, out, _) = tetrapair(&["verify", "--claim", "C18", "--backend", "num", "--no-timings", "--quiet"]);
    assert_eq!(code, 0);
    assert!(!out.contains("backend"), "{out}");
}

#[test]
fn an_unknown_backend_is_exit_2_with_the_choices() {
    for bad in ["gmp", "Num ", ""] {
        let (code, out, err) = tetrapair(&["verify", "--backend", bad]);
        assert_eq!(code, 2, "--backend {bad:?}: {out}{err}");
        assert!(out.is_empty(), "{out}");
        assert!(err.contains("--backend"), "{err}");
        assert!(err.contains("malachite") && err.contains("num"), "the message lists the backends: {err}");
    }
}

#[test]
fn a_proof_binary_runs_on_num_with_the_same_report() {
    let bin = env!("CARGO_BIN_EXE_limit");
    let run = |backend: &str| {
        let out = Command::new(bin).args(["--no-timings", "--quiet", "--backend", backend]).output().unwrap();
        (out.status.code(), String::from_utf8(out.stdout).unwrap())
    };
    let (mal, num) = (run("malachite"), run("num"));
    assert_eq!(mal.0, Some(0), "{}", mal.1);
    assert_eq!(mal, num);
    let out = Command::new(bin).args(["--backend", "rug"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// `--threads N` on a proof binary (issue #26 goal 5): the manifold
/// family (C03, whose sampling and F4 check run on the pool) gives the same
/// report on one and two threads; 0 is refused with exit 2.
#[test]
fn a_proof_binary_is_the_same_on_one_and_two_threads() {
    let bin = env!("CARGO_BIN_EXE_rotational-manifold");
    let run = |threads: &str| {
        let out = Command::new(bin)
            .args(["--no-timings", "--quiet", "--format", "json", "--threads", threads])
            .output()
            .unwrap();
        (out.status.code(), String::from_utf8(out.stdout).unwrap())
    };
    let (one, two) = (run("1"), run("2"));
    assert_eq!(one.0, Some(0), "{}", one.1);
    assert_eq!(one, two);
    let out = Command::new(bin).args(["--threads", "0"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr).unwrap().contains("--threads"));
}

/// The mechanics behind `tetrapair limit` and `tetrapair pose` are generic
/// too (the front ends pick malachite): on num they give the same answer.
#[test]
fn limit_and_pose_mechanics_agree_on_both_backends() {
    use tetrapair::field::{QMal, QNum, RationalField};
    use tetrapair::mechanism::constraints::derive;
    use tetrapair::mechanism::poses::axis::{pose_for_in, pose_view, AngleInput};
    use tetrapair::mechanism::range::range;
    let ax = |a: [&str; 3]| a.map(String::from);
    fn limit_json<Q: RationalField>(q: Q, axis: &[String; 3]) -> String {
        match derive(q).and_then(|sys| range(&sys, axis)) {
            Ok(r) => serde_json::to_string(&r).unwrap(),
            Err(e) => format!("error: {e}"),
        }
    }
    fn pose_json<Q: RationalField>(q: Q, axis: &[String; 3], angle: &AngleInput) -> String {
        match pose_for_in(q, axis, angle).and_then(|(f, p, fam)| pose_view(&f, &p, fam)) {
            Ok(v) => serde_json::to_string(&v).unwrap(),
            Err(e) => format!("error: {e}"),
        }
    }
    for a in [
        ["1", "0", "0"],
        ["1", "1", "0"],
        ["0", "1", "2"],
        ["1", "-1", "1"],
        ["0.5", "0.5", "0"],
        ["0", "1", "10^17"],
        ["1", "2", "3"],
        ["1/3", "2/7", "5"],
    ] {
        let axis = ax(a);
        let (m, n) = (limit_json(QMal, &axis), limit_json(QNum, &axis));
        assert_eq!(m, n, "limit {a:?}");
        for angle in
            [AngleInput::Degrees("60".into()), AngleInput::Degrees("180".into()), AngleInput::TanHalf("1/2".into())]
        {
            assert_eq!(pose_json(QMal, &axis, &angle), pose_json(QNum, &axis, &angle), "pose {a:?} {angle:?}");
        }
    }
    // An off-family axis names the nearest family on both.
    assert!(limit_json(QNum, &ax(["1", "2", "3"])).contains("nearest"), "{}", limit_json(QNum, &ax(["1", "2", "3"])));
}
