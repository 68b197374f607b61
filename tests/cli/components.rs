//! `tetrapair components` (issue #12): the cube by default, numeric and
//! symbolic boxes, the JSON shape, and bad `--box` input (exit 2).

use super::{tetrapair, ROTATED};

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
            "reality",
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
    let cube = special.iter().find(|s| s["condition"] == serde_json::json!(["2*a3 - 1 = 0"])).expect("c = 1");
    assert_eq!(cube["analysed"], serde_json::json!(true));
    assert_eq!(v["completeness"]["complete"], serde_json::json!(true));
    // The coincidences of sizes by specialisation, as the cross-check.
    let cross = v["cross_check"].as_array().unwrap();
    assert!(cross.iter().any(|s| s["condition"] == serde_json::json!(["a3 = 1/2"])), "{cross:?}");
    // Every condition in the half-sizes, the legend once at the top.
    assert_eq!(v["half_sizes"], serde_json::json!(["a1 = 1/2", "a2 = 1/2", "a3 = c/2"]));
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
            "not coplanar at the start pose",
        ),
        ("name.json", cube.replace(r#""P1": ["1", "-1", "-1"]"#, r#""P1": ["a", "-1", "-1"]"#), "the name `a`"),
        ("float.json", cube.replace(r#""P1": ["1", "-1", "-1"]"#, r#""P1": [0.5, "-1", "-1"]"#), "inexact"),
        (
            "gap.json",
            cube.replace(r#""Q4": ["-1", "-1", "-1"]"#, r#""Q5": ["-1", "-1", "-1"]"#),
            "vertex Q4 is missing",
        ),
        (
            "unknown.json",
            cube.replace(r#""Q4": ["-1", "-1", "-1"]"#, r#""R4": ["-1", "-1", "-1"]"#),
            "unknown vertex `R4`",
        ),
        (
            "moved.json",
            cube.replace(r#""Q1": ["-1", "1", "1"]"#, r#""Q1": ["-1", "1", "2"]"#),
            "P3P4|Q1Q2: the paired edges are not coplanar",
        ),
        (
            "degenerate.json",
            cube.replace(r#""P4": ["1", "1", "1"]"#, r#""P4": ["1", "-1", "-1"]"#),
            "P1P4|Q2Q3: the edge of frame P is degenerate",
        ),
        (
            "noncoplanar.json",
            cube.replace(r#""P1P2|Q3Q4", "P1P3|Q2Q4""#, r#""P1P2|Q2Q4", "P1P3|Q3Q4""#),
            "not coplanar",
        ),
        ("twice.json", cube.replace(r#""P1P3|Q2Q4""#, r#""P1P2|Q3Q4""#), "P1P2|Q3Q4 is listed twice"),
        ("nopairs.json", cube.replace(r#""pairs": ["#, r#""pairs": [], "old": ["#), "unknown key `old`"),
        ("badpair.json", cube.replace(r#""P3P4|Q1Q2""#, r#""P3P3|Q1Q2""#), "the edge of frame P is degenerate"),
        ("badtext.json", cube.replace(r#""P3P4|Q1Q2""#, r#""P3P4-Q1Q2""#), "not of the form"),
        ("novertex.json", cube.replace(r#""P3P4|Q1Q2""#, r#""P3P9|Q1Q2""#), "the frame P has no vertex 9"),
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
fn every_defect_of_a_file_is_listed_at_once() {
    use tetrapair::cli::mechanism_file::parse_json;
    use tetrapair::mechanism::file::FileDefect;
    use tetrapair::mechanism::linkage::Defect;
    let cube = std::fs::read_to_string(CUBE_FILE).unwrap();
    // Four defects in one file: a bad coordinate, an unknown vertex, a pair
    // of the wrong form, and (after them) nothing hides the others.
    let bad = cube
        .replace(r#""P1": ["1", "-1", "-1"]"#, r#""P1": ["sqrt(2)", "-1", "x"]"#)
        .replace(r#""Q4": ["-1", "-1", "-1"]"#, r#""Q4": ["-1", "-1", "-1"], "X1": [0, 0, 0]"#)
        .replace(r#""P3P4|Q1Q2""#, r#""P3P4Q1Q2""#);
    let err = parse_json(&bad).unwrap_err();
    let d = err.defects();
    assert_eq!(d.len(), 4, "{err}");
    assert!(matches!(d[0], FileDefect::Coordinate { index: 1, .. }), "{err}");
    assert!(matches!(d[1], FileDefect::Coordinate { index: 3, .. }), "{err}");
    assert!(d.iter().any(|x| matches!(x, FileDefect::UnknownVertex { .. })), "{err}");
    assert!(d.iter().any(|x| matches!(x, FileDefect::PairText { .. })), "{err}");
    assert!(err.to_string().starts_with("4 defects:"), "{err}");
    // Geometric defects together: Q1 moved off the plane of P3P4|Q1Q2 (it
    // stays in the planes x = -1 and y = 1 of its two other pairs), and a
    // pair listed twice.
    let bad = cube
        .replace(r#""Q1": ["-1", "1", "1"]"#, r#""Q1": ["-1", "1", "2"]"#)
        .replace(r#""P1P3|Q2Q4""#, r#""P1P2|Q3Q4""#);
    let err = parse_json(&bad).unwrap_err();
    let geo: Vec<&Defect> = err
        .defects()
        .iter()
        .map(|x| match x {
            FileDefect::Mechanism(d) => d,
            other => panic!("not a geometric defect: {other}"),
        })
        .collect();
    assert_eq!(geo.iter().filter(|d| matches!(d, Defect::DuplicatePair { .. })).count(), 1, "{err}");
    assert_eq!(geo.len(), 2, "{err}");
    assert!(matches!(geo[1], Defect::NotCoplanar { pair, .. } if pair == "P3P4|Q1Q2"), "{err}");
    // The text lists them all.
    let path = temp_file("defects.json", &bad);
    let (code, _, msg) = tetrapair(&["components", "--mechanism", &path]);
    assert_eq!(code, 2);
    assert!(msg.contains("2 defects:") && msg.contains("listed twice"), "{msg}");
}

#[test]
fn a_moved_cube_is_a_mechanism_not_a_box() {
    use tetrapair::cli::mechanism_file::parse_json;
    // The cube translated by (1, 0, 0): every pair still coplanar, so a
    // valid mechanism, but not the box value (the box is centred).
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(CUBE_FILE).unwrap()).unwrap();
    let mut moved = v.clone();
    for (_, p) in moved["vertices"].as_object_mut().unwrap() {
        let x: i64 = p[0].as_str().unwrap().parse().unwrap();
        p[0] = serde_json::Value::String((x + 1).to_string());
    }
    let m = parse_json(&moved.to_string()).unwrap().mechanism();
    assert!(m.is_valid() && !m.is_box());
    let ok = parse_json(&v.to_string()).unwrap();
    assert_eq!(ok.mechanism(), tetrapair::mechanism::Mechanism::cube());
}

/// The kinds (computed shapes) of the components in a `components` JSON
/// answer: (rotation dimension, translation dimension, through BP), sorted.
fn kinds(v: &serde_json::Value) -> Vec<(u64, u64, bool)> {
    let mut k: Vec<(u64, u64, bool)> = v["components"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["rotation_dimension"].as_u64().unwrap(),
                c["translation_dimension"].as_u64().unwrap(),
                c["through_bp"].as_bool().unwrap(),
            )
        })
        .collect();
    k.sort();
    k
}

#[test]
fn the_rotated_cube_has_the_cube_s_ten_components() {
    let (code, out, err) = tetrapair(&["components", "--mechanism", ROTATED, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "proved", "{out}");
    let (_, cube, _) = tetrapair(&["components", "--format", "json"]);
    let cube: serde_json::Value = serde_json::from_str(&cube).unwrap();
    // 3 planes, 4 lines through BP; 3 half-turns with a plane of translations.
    assert_eq!(kinds(&v), kinds(&cube));
    let k = kinds(&v);
    assert_eq!(k.iter().filter(|c| **c == (2, 0, true)).count(), 3);
    assert_eq!(k.iter().filter(|c| **c == (1, 0, true)).count(), 4);
    assert_eq!(k.iter().filter(|c| **c == (0, 2, false)).count(), 3);
    let comps = v["components"].as_array().unwrap();
    for c in comps {
        assert_eq!(c["proof"]["verdict"], "proved", "{c}");
    }
    // The rotation acts on the ideals: the cube's plane x = 0 (rotations
    // about axes ⟂ e1) becomes the plane of axes ⟂ S·e1, S the rotation of
    // q = (2, 1, 2, 4): S·e1 = (-15, 20, 0)/25, the ideal x - 4/3*y.
    let rot: Vec<&serde_json::Value> = comps.iter().map(|c| &c["rotations"]).collect();
    assert!(rot.contains(&&serde_json::json!(["x - 4/3*y"])), "{rot:?}");
    assert!(!rot.contains(&&serde_json::json!(["x"])), "{rot:?}");
    // The text carries the same.
    let (code, text, _) = tetrapair(&["components", "--mechanism", ROTATED]);
    assert_eq!(code, 0);
    assert!(text.contains("10 components (minors certified: true, primes certified: true); verdict: proved"), "{text}");
    assert!(text.contains("rotations: [x - 4/3*y]"), "{text}");
}

#[test]
fn five_pairs_and_a_perturbed_vertex_change_the_result() {
    let five = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/cube_five_pairs.json");
    let (code, out, err) = tetrapair(&["components", "--mechanism", five, "--format", "json"]);
    assert!(code == 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["mechanism"]["pairs"].as_array().unwrap().len(), 5);
    let (_, cube, _) = tetrapair(&["components", "--format", "json"]);
    let cube: serde_json::Value = serde_json::from_str(&cube).unwrap();
    // A finding: the sixth pair is implied by the other five, the
    // configuration space is the cube's (the same ten components, proved
    // with the eleven conditions left).
    assert_eq!(v["verdict"], "proved", "{out}");
    assert_eq!(v["components"].as_array().unwrap().len(), 10);
    let rot = |x: &serde_json::Value| -> Vec<serde_json::Value> {
        x["components"].as_array().unwrap().iter().map(|c| c["rotations"].clone()).collect()
    };
    assert_eq!(rot(&v), rot(&cube));
    let (_, text, _) = tetrapair(&["components", "--mechanism", five]);
    assert!(text.contains("all eleven residual numerators are the zero polynomial"), "{text}");
    // Perturbed vertices: the cube's edge vector t = (0, 0, 2) moved to
    // (1, 0, 2) (every vertex moves: a right prism) changes the components
    // (the cube's ten become four). (Moving Q1 of the five-pair cube along
    // the line of its two planes, to (-1, 1, 2), exceeds the 20 s step
    // budget of the case analysis on the shared machine.)
    let (code, out2, err) = tetrapair(&["components", "--parallelepiped", "2,0,0; 0,2,0; 1,0,2", "--format", "json"]);
    assert!(code == 0, "{err}");
    let v2: serde_json::Value = serde_json::from_str(&out2).unwrap();
    assert_eq!(v2["components"].as_array().unwrap().len(), 4, "{out2}");
    assert_ne!(kinds(&v2), kinds(&cube));
    // Its curve on a quadric and a quartic (and the curve's holes over
    // Q(√19)) are proved prime as double covers of plane curves
    // (poly::groebner::double_cover): the list is proved.
    assert_eq!((&v2["primes_certified"], &v2["verdict"]), (&serde_json::json!(true), &serde_json::json!("proved")));
    // Moved off its planes, the vertex is refused (every pair through it
    // listed).
    let text = std::fs::read_to_string(ROTATED).unwrap();
    let bad = text.replace(r#""6/25","#, r#""7/25","#);
    assert_ne!(bad, text);
    let path = temp_file("rotated_perturbed.json", &bad);
    let (code, _, msg) = tetrapair(&["components", "--mechanism", &path]);
    assert_eq!(code, 2, "{msg}");
    assert!(msg.contains("not coplanar"), "{msg}");
}

#[test]
fn symbolic_box_curve_proved_over_the_function_field() {
    // The generic box: the seventh component (rotations on two quadrics, no
    // rational parameterisation) proved by normal forms over Q(a1, a2, a3),
    // with its derived translation; named from its computed properties.
    // In process: the front end the binary calls (`cli::components::run`,
    // all but clap's parsing and the printing), so the analysis is the one
    // the paper tests of this binary compute (remembered per process). The
    // binary's own path (clap, `Output::emit`) is run end to end on the
    // other boxes above.
    use tetrapair::cli::components::{run, ComponentsArgs};
    let args = ComponentsArgs {
        box_: Some("a, b, c".into()),
        mechanism: None,
        parallelepiped: None,
        sweep: None,
        format: tetrapair::cli::Format::Json,
        threads: None,
    };
    let tetrapair::cli::Output { stdout: out, stderr: err, code } = run(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let comps = v["components"].as_array().unwrap();
    assert_eq!(comps.len(), 7);
    let curve = comps.iter().find(|c| c["rotations"].as_array().unwrap().len() == 2).expect("the curve");
    assert_eq!(curve["name"], "curve of rotations on two quadrics, rank 3");
    assert!(curve["proof"].as_str().unwrap().starts_with("proved over Q(a)"), "{curve}");
    assert!(curve["translation"].as_str().unwrap().starts_with("b = ("), "{curve}");
    assert_eq!(curve["minor"], "rows 1, 2, 3 and columns 1, 2, 3 of A");
    // The translation is the least degree form (issue #25), checked over
    // Q(a); the derivation's Cramer quotient and its minor stay in the JSON.
    let least = &curve["least_degree_translation"];
    assert_eq!(least["degree"], 4, "{curve}");
    assert!(least["proof"].as_str().unwrap().starts_with("proved over Q(a)"), "{curve}");
    assert_eq!(curve["translation"], least["text"]);
    let cramer = &curve["cramer_translation"];
    assert_eq!(cramer["minor"], "rows 1, 2, 3 and columns 1, 2, 3 of A");
    assert_eq!(
        (&cramer["numerator_degree"], &cramer["denominator_degree"]),
        (&serde_json::json!(6), &serde_json::json!(6))
    );
    assert!(cramer["text"].as_str().unwrap().len() > 4 * curve["translation"].as_str().unwrap().len(), "{curve}");
    assert!(curve.get("counterexample").is_none());
    // No component is left unproved, and no proof fails.
    assert!(comps.iter().all(|c| c["proof"].as_str().unwrap().starts_with("proved")), "{out}");
    // The square face a = b: its two conics, proved over Q(a1, a3).
    let ab = &v["special_cases"][0];
    assert_eq!(ab["condition"], serde_json::json!(["a1 - a2 = 0"]));
    // A nested case carries its full condition: under a1 = a2, a1 = a3
    // is a1 = a2 = a3.
    assert_eq!(ab["cases"][0]["condition"], serde_json::json!(["a1 - a2 = 0", "a1 - a3 = 0"]));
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
}

/// `verify --threads` (issue #26 goal 5): the families run side by side;
/// the JSON is the same bytes on one thread and on two, and 0 is refused.
#[test]
fn verify_same_on_one_and_two_threads() {
    let one = tetrapair(&["verify", "--format", "json", "--no-timings", "--threads", "1"]);
    let two = tetrapair(&["verify", "--format", "json", "--no-timings", "--threads", "2"]);
    assert_eq!(one.0, 0, "{}", one.2);
    assert_eq!(one.1, two.1);
    let (code, _, err) = tetrapair(&["verify", "--threads", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--threads"), "{err}");
}

/// `--threads` (issue #26 goal 5): the numeric analyses, the analysis over
/// Q(a) and its special cases and completeness proofs run side by side,
/// and the report is byte-identical on one thread and on two (the box
/// 1 × 1 × c: the generic box takes far longer; its reports are compared
/// with those of the sequential code by hand, BENCHMARKS.md). A thread
/// count of 0 is refused (exit 2).
#[test]
fn symbolic_box_same_on_one_and_two_threads() {
    let one = tetrapair(&["components", "--box", "1, 1, c", "--format", "json", "--threads", "1"]);
    let two = tetrapair(&["components", "--box", "1, 1, c", "--format", "json", "--threads", "2"]);
    assert_eq!(one.0, 0, "{}", one.2);
    assert_eq!(one, two);
    let (code, _, err) = tetrapair(&["components", "--box", "1, 1, c", "--threads", "0"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--threads"), "{err}");
}

/// The text form of the same analysis as the test above, in process like
/// it (the binary's `main` prints this `Output` as it is), so that the
/// generic box is analysed once in the suite, not again in a child process.
#[test]
fn symbolic_box_curve_in_the_text_report() {
    use tetrapair::cli::components::{run, ComponentsArgs};
    let args = ComponentsArgs {
        box_: Some("a, b, c".into()),
        mechanism: None,
        parallelepiped: None,
        sweep: None,
        format: tetrapair::cli::Format::Text,
        threads: None,
    };
    let tetrapair::cli::Output { stdout: text, stderr: err, code } = run(&args);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("verdict: proved ("), "{text}");
    assert!(!text.contains("closed form holding: false"), "{text}");
    assert!(!text.contains("not linear in the sizes: not substituted"), "{text}");
    assert!(text.contains("curve of rotations on two quadrics, rank 3\n"));
    assert!(text.contains(
        "  derived from the minor of rows 1, 2, 3 and columns 1, 2, 3 of A: the derivation's Cramer quotient has degree 6/6 in q (it is in --format json)\n"
    ));
    assert!(text.contains("  least degree translation (degree 4 in q, support found at a1 = 7/3, a2 = 11/5, a3 = 17/7): proved over Q(a): "));
    assert!(text.contains("  LaTeX: b = \\frac{1}{"));
    // The curve's block of the text report (its rotations, translation,
    // LaTeX, the least form's check, the minor and proof).
    let block: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("curve of rotations"))
        .take_while(|l| l.starts_with("curve of rotations") || l.starts_with("  "))
        .collect();
    assert_eq!(block.len(), 8, "{block:?}");
    assert_snap!("components_symbolic_curve_abc", block.join("\n"));
    // One set of names (issue #25): the legend says once how the
    // half-sizes map to the sizes a, b, c; every condition after it is in
    // the half-sizes (no `a - b = 0 (a1 - a2 = 0)`, no `a = b`).
    let conditions: Vec<String> = text
        .lines()
        .filter(|l| l.starts_with("half-sizes:") || l.contains(" = 0: ") || l.contains("(at the box "))
        .map(|l| if l.starts_with("half-sizes:") { l } else { l.split(": ").next().unwrap_or(l) }.to_string())
        .collect();
    assert!(!text.contains("= 0 (a") && !text.contains("a = b"), "{conditions:?}");
    assert_snap!("components_symbolic_conditions_abc", conditions.join("\n"));
}

#[test]
fn every_command_takes_a_mechanism_or_says_it_cannot() {
    // check: any mechanism. The rotated cube's start pose is a motion (the
    // identity), a half-turn about the z axis is not.
    let (code, out, err) =
        tetrapair(&["check", "--mechanism", ROTATED, "--quaternion", "1, 0, 0, 0", "--translation", "0, 0, 0"]);
    assert_eq!(code, 0, "{out}{err}");
    let (code, _, _) =
        tetrapair(&["check", "--mechanism", ROTATED, "--quaternion", "0, 0, 0, 1", "--translation", "0, 0, 0"]);
    assert_eq!(code, 1);
    // A box given as a file runs the box's commands (the report of any
    // other mechanism: cli::box_range::report_mechanism_writes_the_bundle).
    let toml = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/box_2_2_3.toml");
    let (code, from_file, _) = tetrapair(&["poses", "--mechanism", toml, "--format", "json"]);
    assert_eq!(code, 0);
    let (_, boxed, _) = tetrapair(&["poses", "--box", "2, 2, 3", "--format", "json"]);
    assert_eq!(from_file, boxed);
    // Fewer than four pairs: the case analysis says it cannot.
    let three = std::fs::read_to_string(CUBE_FILE)
        .unwrap()
        .replace(r#", "P2P4|Q1Q3", "P3P4|Q1Q2""#, "")
        .replace(r#", "P2P3|Q1Q4""#, "");
    let path = temp_file("three_pairs.json", &three);
    let (code, _, err) = tetrapair(&["components", "--mechanism", &path]);
    assert_eq!(code, 2);
    assert!(err.contains("3 edge pairs"), "{err}");
}

#[test]
fn parallelepipeds_by_flag_and_file() {
    // An orthogonal parallelepiped is the box.
    let (code, flag, _) = tetrapair(&["components", "--parallelepiped", "1,0,0; 0,2,0; 0,0,3", "--format", "json"]);
    assert_eq!(code, 0);
    let (_, boxed, _) = tetrapair(&["components", "--box", "1, 2, 3", "--format", "json"]);
    assert_eq!(flag, boxed);
    // The rhombohedron: a screw about its three-fold axis through BP, proved.
    let rh = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/parallelepiped_rhombohedron.json");
    let (code, out, err) = tetrapair(&["components", "--mechanism", rh, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "proved");
    let through: Vec<&serde_json::Value> =
        v["components"].as_array().unwrap().iter().filter(|c| c["through_bp"] == true).collect();
    assert_eq!(through.len(), 1, "{out}");
    assert_eq!(through[0]["rotations"], serde_json::json!(["x - z", "y - z"]));
    assert_eq!(through[0]["translation"], "b = (-8*z^2, -8*z^2, -8*z^2) / (w^2 - 3*z^2)");
    // The flag gives what the file gives.
    let (code, flag, _) = tetrapair(&["components", "--parallelepiped", "2,1,1; 1,2,1; 1,1,2", "--format", "json"]);
    assert_eq!(code, 0);
    let f: serde_json::Value = serde_json::from_str(&flag).unwrap();
    assert_eq!(f["components"], v["components"]);
    // Bad flags: every defect listed, exit 2.
    let (code, _, err) = tetrapair(&["components", "--parallelepiped", "1,0,x; 0,1; 1,1,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("2 defects:") && err.contains("the name `x`") && err.contains("has 2 coordinates"), "{err}");
    let (code, _, err) = tetrapair(&["components", "--parallelepiped", "1,0,0; 0,1,0; 1,1,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("flat"), "{err}");
}

/// `components --parallelepiped "…s…" --sweep "s = …"` (issue #23 item 4):
/// the box family 2 × s × 2 analysed exactly at each value, labelled a
/// sweep; the kinds change between the cube (s = 2, ten components) and
/// the square-faced box (s = 3, eight); a flat value is a row saying so,
/// and the verdict is then open; bad input exits 2.
#[test]
fn parallelepiped_family_sweep() {
    let (code, out, err) = tetrapair(&[
        "components",
        "--parallelepiped",
        "2,0,0; 0,s,0; 0,0,2",
        "--sweep",
        "s = 2, 3, 0, 4",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["label"], "sweep at s = 2, 3, 0, 4, not a proof over Q(s)");
    let counts: Vec<usize> =
        v["rows"].as_array().unwrap().iter().map(|r| r["kinds"].as_array().unwrap().len()).collect();
    assert_eq!(counts, [10, 8, 0, 8]);
    assert_eq!(v["rows"][2]["verdict"], "not analysed");
    assert!(v["rows"][2]["reason"].as_str().unwrap().contains("flat"), "{}", v["rows"][2]);
    assert_eq!(v["changes"], serde_json::json!(["between s = 2 (10 components) and s = 3 (8 components)"]));
    assert_eq!(v["verdict"], "open");
    // Each row is the analysis of that member alone.
    let (_, alone, _) = tetrapair(&["components", "--parallelepiped", "2,0,0; 0,3,0; 0,0,2", "--format", "json"]);
    let alone: serde_json::Value = serde_json::from_str(&alone).unwrap();
    let names: Vec<&serde_json::Value> = alone["components"].as_array().unwrap().iter().map(|c| &c["name"]).collect();
    let swept: Vec<&serde_json::Value> = v["rows"][1]["components"].as_array().unwrap().iter().collect();
    assert_eq!(names, swept);
    for (sweep, want) in [
        ("s = 1, x", "the name `x`"),
        ("s 1, 2", "NAME = v1"),
        ("s = 1, 1", "twice"),
        ("2s = 1", "not a parameter name"),
        ("r = 1", "does not use the parameter `r`"),
    ] {
        let (code, _, err) = tetrapair(&["components", "--parallelepiped", "2,0,0; 0,s,0; 0,0,2", "--sweep", sweep]);
        assert_eq!(code, 2, "{sweep}");
        assert!(err.contains(want) && !err.contains("panicked"), "{sweep}: {err}");
    }
    let (code, _, _) = tetrapair(&["components", "--sweep", "s = 1"]);
    assert_eq!(code, 2, "--sweep needs --parallelepiped");
}

const SQRT2_BOX: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/box_sqrt2_sqrt2_1.json");

/// The box (√2, √2, 1) as a file over Q(√2) (issue #23 item 2): twelve
/// components with their ideals over K in the file's coordinates, the
/// JSON carrying what the text says; `1/2*sqrt(8)` and `sqrt(4) - 1` are
/// the same numbers as `sqrt(2)` and 1.
#[test]
fn a_sqrt2_box_file_is_a_mechanism_over_q_sqrt2() {
    let (code, text, err) = tetrapair(&["components", "--mechanism", SQRT2_BOX]);
    assert_eq!(code, 0, "{err}");
    assert!(text.contains("12 components:"), "{text}");
    assert!(text.contains("[w^2 - 2*y^2 + 3*z^2, x + y, s^2 - 2]"), "{text}");
    assert!(text.contains("[w + y*s, x + y, z, s^2 - 2]"), "{text}");
    assert!(text.contains("verdict: proved"), "{text}");
    let (code, json, _) = tetrapair(&["components", "--mechanism", SQRT2_BOX, "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["field"], "Q(sqrt(2))");
    assert_eq!(v["verdict"], "proved");
    assert_eq!(v["proved"], true);
    let comps = v["components"].as_array().unwrap();
    assert_eq!(comps.len(), 12);
    for c in comps {
        assert_eq!(c["proved"], true, "{c}");
        assert!(text.contains(c["translation"].as_str().unwrap()), "{c}");
        let ideal: Vec<&str> = c["ideal"].as_array().unwrap().iter().map(|g| g.as_str().unwrap()).collect();
        assert!(text.contains(&format!("[{}]", ideal.join(", "))), "{ideal:?} not in the text");
        assert_eq!(c["certified"], true);
    }
    let same = std::fs::read_to_string(SQRT2_BOX)
        .unwrap()
        .replace(r#""P4": ["sqrt(2)", "sqrt(2)", "1"]"#, r#""P4": ["1/2*sqrt(8)", "sqrt(2)", "sqrt(4) - 1"]"#);
    let path = temp_file("sqrt2_same.json", &same);
    let (code, again, _) = tetrapair(&["components", "--mechanism", &path]);
    assert_eq!(code, 0);
    assert_eq!(again.lines().skip(1).collect::<Vec<_>>(), text.lines().skip(1).collect::<Vec<_>>());
}

/// Files over Q(√d) with defects exit 2 with every defect: a wrong
/// coordinate (a pair not coplanar at the start pose, exact in K), two
/// different square roots, sqrt(-1), sqrt(0), sqrt(1/0).
#[test]
fn bad_sqrt_files_exit_2() {
    let good = std::fs::read_to_string(SQRT2_BOX).unwrap();
    let p4 = r#""P4": ["sqrt(2)", "sqrt(2)", "1"]"#;
    let cases = [
        (
            "sqrt_wrong.json",
            r#""P4": ["sqrt(2)", "sqrt(2)", "2"]"#,
            vec!["P3P4|Q1Q2: the paired edges are not coplanar"],
        ),
        ("sqrt_two.json", r#""P4": ["sqrt(3)", "sqrt(2)", "1"]"#, vec!["square roots of two fields in one file"]),
        (
            "sqrt_bad.json",
            r#""P4": ["sqrt(-1)", "sqrt(0)", "sqrt(1/0)"]"#,
            vec!["P4 coordinate 1 (`sqrt(-1)`)", "P4 coordinate 2 (`sqrt(0)`)", "P4 coordinate 3 (`sqrt(1/0)`)"],
        ),
    ];
    for (name, p4_new, msgs) in cases {
        let path = temp_file(name, &good.replace(p4, p4_new));
        let (code, out, err) = tetrapair(&["components", "--mechanism", &path]);
        assert_eq!(code, 2, "{name}: {out}");
        for m in msgs {
            assert!(err.contains(m), "{name}: {err}");
        }
        let (code, out, _) = tetrapair(&["components", "--mechanism", &path, "--format", "json"]);
        assert_eq!(code, 2);
        assert!(out.contains("\"error\""), "{name}");
    }
}
