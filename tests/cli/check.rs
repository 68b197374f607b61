//! `tetrapair check`: the closed forms are proved, wrong variants refuted
//! with witnesses, bad input rejected with exit status 2.

use super::tetrapair;

fn check(args: &[&str]) -> (i32, serde_json::Value, String) {
    let mut all = vec!["check", "--format", "json"];
    all.extend_from_slice(args);
    let (code, stdout, stderr) = tetrapair(&all);
    let v = serde_json::from_str(&stdout).unwrap_or(serde_json::Value::Null);
    (code, v, stderr)
}

const TYPE_I_B: &str = "-4*x*y^2/(w*(w^2+x^2+y^2)), 4*x^2*y/(w*(w^2+x^2+y^2)), -4*x*y/(w^2+x^2+y^2)";

#[test]
fn type_i_closed_form_is_proved_on_both_backends() {
    for backend in ["malachite", "num"] {
        let (code, v, err) = check(&["--quaternion", "w, x, y, 0", "--translation", TYPE_I_B, "--backend", backend]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(v["verdict"], "proved");
        assert!(v.get("witness").is_none());
        let cs = v["constraints"].as_array().unwrap();
        assert_eq!(cs.len(), 12);
        assert!(cs.iter().all(|c| c["zero"] == true));
        assert_eq!(cs[0]["name"], "P1P2|Q3Q4");
    }
}

#[test]
fn flipped_sign_is_refuted_with_an_exact_witness() {
    let b = TYPE_I_B.replacen("-4*x*y^2", "4*x*y^2", 1);
    let (code, v, _) = check(&["--quaternion", "w, x, y, 0", "--translation", &b]);
    assert_eq!(code, 1);
    assert_eq!(v["verdict"], "refuted");
    let w = &v["witness"];
    assert!(w["point"]["w"].is_string() && w["point"]["x"].is_string());
    assert_ne!(w["value"], "0");
    let failing: Vec<_> =
        v["constraints"].as_array().unwrap().iter().filter(|c| c["zero"] == false).map(|c| c["name"].clone()).collect();
    assert!(failing.contains(&w["constraint"]));
}

#[test]
fn perturbed_coefficient_is_refuted() {
    let b = TYPE_I_B.replacen("-4*x*y/", "-5*x*y/", 1);
    let (code, v, _) = check(&["--quaternion", "w, x, y, 0", "--translation", &b]);
    assert_eq!(code, 1);
    assert_eq!(v["verdict"], "refuted");
}

#[test]
fn type_3_is_proved_in_q_sqrt3_and_eq18_literal_per_direction() {
    for e in [[1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1], [-1, -1, -1]] {
        let q = format!("sqrt(3), {}*t, {}*t, {}*t", e[0], e[1], e[2]);
        // Eq. (18) as read: b = 2 L e / (3 cos θ), with t = tan(θ/2).
        let b18: Vec<String> = e.iter().map(|c| format!("4*t^2*{c}/(3*(1 - t^2))")).collect();
        let (code, v, err) = check(&["--quaternion", &q, "--translation", &b18.join(", ")]);
        let literal_holds = e.iter().product::<i64>() == -1;
        assert_eq!(v["field"], "Q(sqrt(3))", "{err}");
        if literal_holds {
            assert_eq!((code, v["verdict"].as_str()), (0, Some("proved")), "{e:?}");
        } else {
            assert_eq!((code, v["verdict"].as_str()), (1, Some("refuted")), "{e:?}");
            assert!(v["witness"]["value"].is_string());
        }
        // The derived correction holds in every direction.
        let sign = -e.iter().product::<i64>();
        let bc: Vec<String> = e.iter().map(|c| format!("{sign}*4*t^2*{c}/(3*(1 - t^2))")).collect();
        let (code, v, _) = check(&["--quaternion", &q, "--translation", &bc.join(", ")]);
        assert_eq!((code, v["verdict"].as_str()), (0, Some("proved")), "{e:?}");
    }
}

#[test]
fn rotation_matrix_input_is_checked_first() {
    let (code, v, _) = check(&["--rotation", "0,-1,0, 1,0,0, 0,0,1", "--translation", "0,0,0"]);
    assert_eq!((code, v["verdict"].as_str()), (0, Some("proved")), "a quarter turn about z (type 1, CP)");
    let (code, _, err) = check(&["--rotation", "1,0,0, 0,1,0, 0,0,-1", "--translation", "0,0,0"]);
    assert_eq!(code, 2, "a reflection is an improper rotation");
    assert!(err.contains("improper rotation"), "{err}");
    let (code, _, err) = check(&["--rotation", "1,1,0, 0,1,0, 0,0,1", "--translation", "0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("R^T R"), "{err}");
}

#[test]
fn bad_input_is_exit_2_with_a_message() {
    let cases: &[(&[&str], &str)] = &[
        (&["--quaternion", "w, 2x, y, 0", "--translation", "0,0,0"], "column 2"),
        (&["--quaternion", "w, x, y", "--translation", "0,0,0"], "4 comma-separated entries"),
        (&["--quaternion", "0, 0, 0, 0", "--translation", "0,0,0"], "vanishes identically"),
        (&["--quaternion", "1, 0, 0, 0", "--translation", "0,0,1/(x-x)"], "division by zero"),
        (&["--quaternion", "sqrt(2), sqrt(3), 0, 0", "--translation", "0,0,0"], "one squarefree radicand"),
        (&["--quaternion", "foo(2), 0, 0, 0", "--translation", "0,0,0"], "parse error"),
        (&["--quaternion", "sqrt(-2), 0, 0, 0", "--translation", "0,0,0"], "positive integer"),
        // Over the degree budget and the identity at every sampled point.
        (&["--quaternion", "w^99999999999, 0, 0, 0", "--translation", "0,0,0"], "budget exceeded"),
        (&["--quaternion", "(w, x, y, 0", "--translation", "0,0,0"], "unbalanced `(` at column 1"),
    ];
    for (args, needle) in cases {
        let (code, v, err) = check(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(v["error"].is_string(), "JSON mode reports the error as JSON too");
    }
}

const SQRT2_BOX: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/box_sqrt2_sqrt2_1.json");

/// A mechanism file over Q(√2) (the box (√2, √2, 1) of claim B03): the
/// residuals are computed in Q(√2). The half-turn about z keeps a plane
/// of translations; the rotation q = (−√2, −1, 1, 0) of a component of
/// rank 2 keeps the line b = (−u − √2, u, 1), and its conjugate
/// b = (−u + √2, u, 1) is refuted with a witness; a candidate in another
/// field is refused, and so is the file by `limit`, `poses`, `report`.
#[test]
fn a_mechanism_over_q_sqrt2_is_checked_in_that_field() {
    for backend in ["malachite", "num"] {
        let (code, v, err) = check(&[
            "--mechanism",
            SQRT2_BOX,
            "--quaternion",
            "0,0,0,1",
            "--translation",
            "u,v,0",
            "--backend",
            backend,
        ]);
        assert_eq!(
            (code, v["verdict"].as_str(), v["field"].as_str()),
            (0, Some("proved"), Some("Q(sqrt(2))")),
            "{err}"
        );
        let line = ["--mechanism", SQRT2_BOX, "--quaternion", "-sqrt(2),-1,1,0", "--backend", backend];
        let (code, v, err) = check(&[&line[..], &["--translation", "-u - sqrt(2), u, 1"]].concat());
        assert_eq!((code, v["verdict"].as_str()), (0, Some("proved")), "{err}");
        assert!(v["constraints"].as_array().unwrap().iter().all(|c| c["zero"] == true));
        let (code, v, _) = check(&[&line[..], &["--translation", "-u + sqrt(2), u, 1"]].concat());
        assert_eq!((code, v["verdict"].as_str()), (1, Some("refuted")));
        assert!(v["witness"]["value"].is_string() && v["witness"]["value"] != "0");
    }
    let (code, _, err) = check(&["--mechanism", SQRT2_BOX, "--quaternion", "1,0,0,sqrt(3)", "--translation", "0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("Q(sqrt(2))") && err.contains("sqrt(3)"), "{err}");
    // The commands over Q only refuse the file with one message.
    for args in [&["limit", "--axis", "0,0,1"][..], &["poses"], &["report", "--out", "unused-dir"]] {
        let (code, out, err) = tetrapair(&[args, &["--mechanism", SQRT2_BOX]].concat());
        assert_eq!(code, 2, "{args:?}: {out}");
        assert_eq!(err.matches("lie in Q(sqrt(2))").count(), 1, "one message, not one per coordinate: {args:?}: {err}");
        assert!(err.contains("this command takes a mechanism over Q"), "{args:?}: {err}");
    }
}

/// `sqrt(p/q)` is read as √(p·q)/q everywhere (`sqrt(1/2)` = √2/2): in a
/// candidate, and in a mechanism file, where `2*sqrt(1/2)` is the same
/// coordinate as `sqrt(2)`; a wrong fraction (`sqrt(2/9)`, a third of
/// √2) is refuted.
#[test]
fn a_fraction_under_sqrt_is_its_root() {
    for t in ["1/2", "1"] {
        let a = check(&["--quaternion", "1, 2*sqrt(1/3), 0, 0", "--translation", &format!("{t}, 0, 0")]);
        let b = check(&["--quaternion", "1, 2/3*sqrt(3), 0, 0", "--translation", &format!("{t}, 0, 0")]);
        assert_eq!(a.1["field"], "Q(sqrt(3))", "{}", a.2);
        assert_eq!((a.0, &a.1), (b.0, &b.1), "the same candidate, the same answer");
    }
    let same = std::fs::read_to_string(SQRT2_BOX)
        .unwrap()
        .replace(r#""P4": ["sqrt(2)", "sqrt(2)", "1"]"#, r#""P4": ["2*sqrt(1/2)", "sqrt(8/4)", "1"]"#);
    let path = std::env::temp_dir().join(format!("tetrapair-check-{}-sqrt-fraction.json", std::process::id()));
    std::fs::write(&path, same).unwrap();
    let path = path.to_str().unwrap();
    let line = ["--mechanism", path, "--quaternion", "-sqrt(2),-1,1,0"];
    let (code, v, err) = check(&[&line[..], &["--translation", "-u - 2*sqrt(1/2), u, 1"]].concat());
    assert_eq!((code, v["verdict"].as_str()), (0, Some("proved")), "{err}");
    let (code, v, _) = check(&[&line[..], &["--translation", "-u - 3*sqrt(2/9), u, 1"]].concat());
    assert_eq!((code, v["verdict"].as_str()), (0, Some("proved")));
    let (code, v, _) = check(&[&line[..], &["--translation", "-u - sqrt(2/9), u, 1"]].concat());
    assert_eq!((code, v["verdict"].as_str()), (1, Some("refuted")));
    let (code, _, err) = check(&["--quaternion", "sqrt(1/0), 0, 0, 0", "--translation", "0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("positive integer"), "{err}");
}
