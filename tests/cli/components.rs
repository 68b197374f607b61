//! `tetrapair components` (issue #12): the cube by default, numeric and
//! symbolic boxes, the JSON shape, and bad `--box` input (exit 2).

use super::tetrapair;
use crate::assert_snap;

#[test]
fn cube_by_default_ten_components() {
    let (code, out, _) = tetrapair(&["components", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["box"], serde_json::json!(["2", "2", "2"]));
    let comps = v["components"].as_array().unwrap();
    assert_eq!(comps.len(), 10);
    for c in comps {
        let keys: Vec<&str> = c.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        // The keys of the first version stay; the JSON carries what the
        // text says besides (issue #24 section 5).
        for key in [
            "dimension",
            "name",
            "real",
            "rotation_dimension",
            "rotations",
            "through_bp",
            "translation",
            "translation_dimension",
            "rank",
            "proof",
            "proved",
            "quaternion",
            "free_translation_parameters",
        ] {
            assert!(keys.contains(&key), "{key} in {keys:?}");
        }
        // Every component has its translation, with free parameters when
        // it is not unique (it was null for the lines and half-turns).
        assert!(c["translation"].is_string(), "{c}");
        let free = c["free_translation_parameters"].as_array().unwrap().len();
        assert_eq!(free == 0, c["translation_dimension"] == 0, "{c}");
    }
    assert_eq!(comps[0]["name"], "type I yz");
    assert_eq!(comps[0]["rotations"], serde_json::json!(["x"]));
}

#[test]
fn numeric_boxes() {
    let (code, out, _) = tetrapair(&["components", "--box", "1, 2, 3", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // Three type I planes, three half-turn planes and the curve of rotations
    // on two quadrics (real at 1 × 2 × 3), proved by normal forms.
    let comps = v["components"].as_array().unwrap();
    assert_eq!(comps.len(), 7, "{out}");
    assert_eq!(comps[3]["rotations"].as_array().unwrap().len(), 2, "{out}");
    assert_eq!((&comps[3]["real"], &comps[3]["through_bp"]), (&serde_json::json!(true), &serde_json::json!(false)));
    // The JSON carries what the text says (issue #24 section 5): the
    // verdict and certified flags, and per component the rank, the proof
    // and a translation (with its free parameters for the half-turns).
    assert_eq!(v["verdict"], "proved", "{out}");
    assert_eq!((&v["minors_certified"], &v["primes_certified"]), (&serde_json::json!(true), &serde_json::json!(true)));
    for c in comps {
        assert!(c["rank"].as_u64().is_some_and(|r| (1..=3).contains(&r)), "{c}");
        assert_eq!(c["proof"]["verdict"], "proved", "{c}");
        assert!(c["proof"]["method"].as_str().unwrap().starts_with("all twelve residual numerators"), "{c}");
        assert!(c["translation"].as_str().is_some_and(|t| !t.is_empty()), "no translation: {c}");
        let free = c["free_translation_parameters"].as_array().unwrap().len() as u64;
        assert_eq!(free, c["translation_dimension"].as_u64().unwrap(), "{c}");
    }
    assert!(comps.iter().any(|c| c["translation_dimension"] != 0), "a family of translations: {out}");
    let (_, text, _) = tetrapair(&["components", "--box", "1, 2, 3"]);
    for c in comps {
        assert!(text.contains(&format!("rank A = {}", c["rank"])), "{text}");
    }
    let (code, out, _) = tetrapair(&["components", "--box", "2, 2, 3"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("8 components"));
    assert!(out.contains("verdict: proved"));
    // The two conics through the rational point (3, ∓2, 3): proved as
    // identities in the parameter, with a short translation in q.
    assert!(out.contains("rational parameterisation of the conic"));
    assert!(out.contains("short translation: proved"));
    assert!(!out.contains("modulo the rotation ideal"));
    // 1 × 1 × 2: every prime certified (the non-prime of session 4 split).
    let (code, out, _) = tetrapair(&["components", "--box", "1, 1, 2"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("primes certified: true); verdict: proved"), "{out}");
}

#[test]
fn symbolic_box_has_special_cases() {
    let (code, out, _) = tetrapair(&["components", "--box", "1, 1, c", "--format", "json"]);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["box"], serde_json::json!(["1", "1", "c"]));
    assert!(v["method"].as_str().unwrap().starts_with("over Q(a3)"), "{}", v["method"]);
    // Derived over Q(a3): c = 1 (the cube) is a special case, analysed.
    let special = v["special_cases"].as_array().unwrap();
    let cube = special.iter().find(|s| s["condition"] == serde_json::json!(["c - 1 = 0"])).expect("c = 1");
    assert_eq!(cube["analysed"], serde_json::json!(true));
    assert_eq!(v["completeness"]["complete"], serde_json::json!(true));
    // The coincidences of sizes by specialisation, as the cross-check.
    let cross = v["cross_check"].as_array().unwrap();
    assert!(cross.iter().any(|s| s["condition"] == serde_json::json!(["c = 1"])), "{cross:?}");
}

#[test]
fn bad_boxes_exit_2() {
    for (b, msg) in [
        ("1,2", "three comma-separated"),
        ("0,1,1", "must be positive"),
        ("-1,1,1", "must be positive"),
        ("1,x+,1", "parse error"),
        ("1/0,1,1", "division by zero"),
        ("2*a,1,1", "neither a positive rational nor a single name"),
        // A size named like the analysis's own variables would print
        // ambiguous formulas ("a1 = a2/2, a2 = b/2").
        ("w,1,1", "`w`): the name is reserved"),
        ("a2,b,c", "`a2`): the name is reserved"),
        ("1,s1,1", "`s1`): the name is reserved"),
    ] {
        let (code, out, err) = tetrapair(&["components", "--box", b]);
        assert_eq!(code, 2, "{b}: {out}");
        assert!(err.contains(msg), "{b}: {err}");
        let (code, out, _) = tetrapair(&["components", "--box", b, "--format", "json"]);
        assert_eq!(code, 2);
        assert!(out.contains("\"error\""));
    }
}

#[test]
fn check_against_a_box() {
    // The type I xy motion of the 1 × 2 × 3 box (as `components` derives it).
    let box_b = "-15*x*y^2/(2*w*(w^2+x^2+y^2)), 15*x^2*y/(2*w*(w^2+x^2+y^2)), -15*x*y/(2*(w^2+x^2+y^2))";
    let (code, out, err) =
        tetrapair(&["check", "--box", "1, 2, 3", "--quaternion", "w, x, y, 0", "--translation", box_b]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("verdict: proved"));
    // The same motion against the cube is refuted, and the cube's motion
    // against the box.
    let (code, out, _) = tetrapair(&["check", "--quaternion", "w, x, y, 0", "--translation", box_b]);
    assert_eq!(code, 1, "{out}");
    let cube_b = "-4*x*y^2/(w*(w^2+x^2+y^2)), 4*x^2*y/(w*(w^2+x^2+y^2)), -4*x*y/(w^2+x^2+y^2)";
    let (code, out, _) =
        tetrapair(&["check", "--box", "1, 2, 3", "--quaternion", "w, x, y, 0", "--translation", cube_b]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("witness"));
    // --box "2, 2, 2" is the default.
    let (code, _, _) = tetrapair(&["check", "--box", "2,2,2", "--quaternion", "w, x, y, 0", "--translation", cube_b]);
    assert_eq!(code, 0);
    for b in ["1,2", "0,1,1", "a, b, c"] {
        let (code, _, err) = tetrapair(&["check", "--box", b, "--quaternion", "w, x, y, 0", "--translation", cube_b]);
        assert_eq!(code, 2, "{b}");
        assert!(err.contains("--box"), "{err}");
    }
}

fn temp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("tetrapair-mech-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

const CUBE_FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/cube.json");

#[test]
fn mechanism_files_reproduce_the_boxes() {
    // The cube as a file: the same JSON as `components` for the cube.
    let (code, from_file, err) = tetrapair(&["components", "--mechanism", CUBE_FILE, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let (_, cube, _) = tetrapair(&["components", "--format", "json"]);
    assert_eq!(from_file, cube);
    // The box 2 × 2 × 3 as TOML: the same as --box "2, 2, 3".
    let toml = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/box_2_2_3.toml");
    let (code, from_file, _) = tetrapair(&["components", "--mechanism", toml, "--format", "json"]);
    assert_eq!(code, 0);
    let (_, boxed, _) = tetrapair(&["components", "--box", "2, 2, 3", "--format", "json"]);
    assert_eq!(from_file, boxed);
    // --box and --mechanism together are refused.
    let (code, _, _) = tetrapair(&["components", "--mechanism", CUBE_FILE, "--box", "1,2,3"]);
    assert_eq!(code, 2);
}

#[test]
fn bad_mechanism_files_exit_2() {
    let cube = std::fs::read_to_string(CUBE_FILE).unwrap();
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "sqrt.json",
            cube.replace(r#""P1": ["1", "-1", "-1"]"#, r#""P1": ["sqrt(2)", "-1", "-1"]"#),
            "`sqrt(…)` is not supported",
        ),
        ("name.json", cube.replace(r#""P1": ["1", "-1", "-1"]"#, r#""P1": ["a", "-1", "-1"]"#), "the name `a`"),
        ("float.json", cube.replace(r#""P1": ["1", "-1", "-1"]"#, r#""P1": [0.5, "-1", "-1"]"#), "inexact"),
        (
            "missing.json",
            cube.replace(r#""Q4": ["-1", "-1", "-1"]"#, r#""Q5": ["-1", "-1", "-1"]"#),
            "unknown vertex `Q5`",
        ),
        ("noncongruent.json", cube.replace(r#""Q1": ["-1", "1", "1"]"#, r#""Q1": ["-1", "1", "2"]"#), "not congruent"),
        ("degenerate.json", cube.replace(r#""P4": ["1", "1", "1"]"#, r#""P4": ["-1", "-1", "-3"]"#), "degenerate"),
        (
            "noncoplanar.json",
            cube.replace(r#""P1P2|Q3Q4", "P1P3|Q2Q4""#, r#""P1P2|Q2Q4", "P1P3|Q3Q4""#),
            "not coplanar",
        ),
        ("twice.json", cube.replace(r#""P1P3|Q2Q4""#, r#""P1P2|Q2Q4""#), "paired twice"),
        ("five.json", cube.replace(r#", "P3P4|Q1Q2""#, ""), "5 pairs, not 6"),
        ("badpair.json", cube.replace(r#""P3P4|Q1Q2""#, r#""P3P3|Q1Q2""#), "not of the form"),
        ("syntax.json", "{\"vertices\": {".into(), "JSON syntax"),
        ("syntax.toml", "vertices = [".into(), "TOML syntax"),
    ];
    for (name, text, msg) in cases {
        let path = temp_file(name, &text);
        let (code, out, err) = tetrapair(&["components", "--mechanism", &path]);
        assert_eq!(code, 2, "{name}: {out}");
        assert!(err.contains(msg), "{name}: {err}");
        let (code, out, _) = tetrapair(&["components", "--mechanism", &path, "--format", "json"]);
        assert_eq!(code, 2);
        assert!(out.contains("\"error\""), "{name}");
    }
    let (code, _, err) = tetrapair(&["components", "--mechanism", "/nonexistent/mechanism.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read"));
}

#[test]
fn a_valid_mechanism_that_is_not_a_box_is_refused() {
    use tetrapair::cli::mechanism_file::parse_json;
    use tetrapair::mechanism::file::MechanismFileError;
    // The cube translated by (1, 0, 0): congruent, paired edges coplanar,
    // but not centred (not the box value of the pipeline).
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(CUBE_FILE).unwrap()).unwrap();
    let mut moved = v.clone();
    for (_, p) in moved["vertices"].as_object_mut().unwrap() {
        let x: i64 = p[0].as_str().unwrap().parse().unwrap();
        p[0] = serde_json::Value::String((x + 1).to_string());
    }
    let err = parse_json(&moved.to_string()).unwrap_err();
    assert!(matches!(err, MechanismFileError::NotABox { .. }), "{err}");
    let ok = parse_json(&v.to_string()).unwrap();
    assert_eq!(ok.mechanism(), tetrapair::mechanism::Mechanism::cube());
}

#[test]
fn symbolic_box_curve_proved_over_the_function_field() {
    // The generic box: the seventh component (rotations on two quadrics, no
    // rational parameterisation) proved by normal forms over Q(a1, a2, a3),
    // with its derived translation; named from its computed properties.
    let (code, out, err) = tetrapair(&["components", "--box", "a, b, c", "--format", "json"]);
    // Open, not failed: some special conditions are not analysed.
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let comps = v["components"].as_array().unwrap();
    assert_eq!(comps.len(), 7);
    let curve = comps.iter().find(|c| c["rotations"].as_array().unwrap().len() == 2).expect("the curve");
    assert_eq!(curve["name"], "curve of rotations on two quadrics, rank 3");
    assert!(curve["proof"].as_str().unwrap().starts_with("proved over Q(a)"), "{curve}");
    assert!(curve["translation"].as_str().unwrap().starts_with("b = ("), "{curve}");
    assert_eq!(curve["minor"], "rows 1, 2, 3 and columns 1, 2, 3 of A");
    assert!(curve.get("counterexample").is_none());
    // No component is left unproved, and no proof fails.
    assert!(comps.iter().all(|c| c["proof"].as_str().unwrap().starts_with("proved")), "{out}");
    // The square face a = b: its two conics, proved over Q(a1, a3).
    let ab = &v["special_cases"][0];
    assert_eq!(ab["condition"], serde_json::json!(["a - b = 0"]));
    let proofs = ab["proofs"].as_array().unwrap();
    assert_eq!(proofs.len(), 2);
    assert!(proofs.iter().all(|p| p["proof"].as_str().unwrap().starts_with("proved over Q(a)")), "{ab}");
    // What the text says above the components, and how each special case
    // was decided: all six proved, as the verdict counts them.
    assert_eq!(v["verdict"], "proved", "{out}");
    assert_eq!(
        (&v["specialisations_consistent"], &v["numeric_components_specialise"]),
        (&serde_json::json!(true), &serde_json::json!(true))
    );
    let special = v["special_cases"].as_array().unwrap();
    assert_eq!(special.len(), 6, "{out}");
    assert!(special.iter().all(|c| c["proved"] == true && c["analysed"] == true), "{out}");
    assert!(special.iter().all(|c| c["decided"].as_str().is_some_and(|d| d.ends_with(": true"))), "{out}");
    let (_, text, _) = tetrapair(&["components", "--box", "a, b, c"]);
    assert!(text.contains("verdict: proved ("), "{text}");
    assert!(!text.contains("closed form holding: false"), "{text}");
    assert!(!text.contains("not linear in the sizes: not substituted"), "{text}");
    assert!(text.contains("curve of rotations on two quadrics, rank 3\n"));
    assert!(text.contains("  derived from the minor of rows 1, 2, 3 and columns 1, 2, 3 of A\n"));
    assert!(text.contains("  LaTeX: b = \\frac{1}{"));
    // The curve's block of the text report (its rotations, translation,
    // LaTeX, minor and proof).
    let block: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("curve of rotations"))
        .take_while(|l| l.starts_with("curve of rotations") || l.starts_with("  "))
        .collect();
    assert_eq!(block.len(), 7, "{block:?}");
    assert_snap!("components_symbolic_curve_abc", block.join("\n"));
}
