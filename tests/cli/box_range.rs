//! `tetrapair limit --box` and `tetrapair poses --box` (issue #12 §5): the
//! cube through `--box` agrees with the cube's own answer, a non-cube
//! box, the JSON keys, bad input (exit 2, a message, never a panic), and
//! without `--box` the output unchanged.

use super::{tetrapair, ROTATED};

fn json(args: &[&str]) -> (i32, serde_json::Value, String) {
    let (code, out, err) = tetrapair(args);
    let v = serde_json::from_str(&out).unwrap_or(serde_json::Value::Null);
    (code, v, err)
}

#[test]
fn limit_box_on_the_cube_agrees_with_the_closed_forms() {
    for axis in ["0, 0, 1", "1, 2, 0", "1, 1, 0", "1, 1, 1", "0, -1, 3"] {
        let (c1, cube, e1) = json(&["limit", "--axis", axis, "--format", "json"]);
        let (c2, boxed, e2) = json(&["limit", "--box", "2, 2, 2", "--axis", axis, "--format", "json"]);
        assert_eq!((c1, c2), (0, 0), "{axis}: {e1} {e2}");
        for key in ["tan_half", "theta_max_deg", "axis", "physical_just_inside", "not_physical_just_outside"] {
            assert_eq!(cube[key], boxed[key], "{axis}: {key}");
        }
        assert_eq!(cube["ends_at"]["coincident"], boxed["ends_at"]["coincident"], "{axis}");
        assert!(boxed["family"].as_str().unwrap().starts_with("type "), "{boxed}");
    }
}

#[test]
fn limit_box_non_cube_known_answer() {
    // About z in the 2 x 3 x 4 box: the rectangle 2 x 3 turns until Q3
    // reaches P2, tan(theta/2) = 2/3 (cos = 5/13, sin = 12/13).
    let (code, v, err) = json(&["limit", "--box", "2, 3, 4", "--axis", "0, 0, 1", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(v["tan_half"], "2/3");
    assert_eq!(v["family"], "type I yz = type I zx");
    assert_eq!(v["ends_at"]["kind"], "vertex coincidence");
    assert_eq!(v["ends_at"]["coincident"], serde_json::json!(["Q3=P2", "Q4=P1"]));
    let want = 2.0 * (2f64 / 3.0).atan().to_degrees();
    assert!((v["theta_max_deg"].as_f64().unwrap() - want).abs() < 1e-6);
    let (code, out, _) = tetrapair(&["limit", "--box", "2, 3, 4", "--axis", "0, 0, 1"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("box: 2 x 3 x 4\nfamily: type I yz = type I zx; axis: (0, 0, 1)\n"), "{out}");
    assert!(out.contains("tan(theta/2) = 2/3"), "{out}");
}

/// `limit --mechanism` on a mechanism that is not a box (issue #23 item
/// 5): the cube moved by the rotation R of q = (2, 1, 2, 4) (|q|² = 25) and
/// a translation has, about R·a, the cube's range about a, exactly: the
/// same tan(θ/2) and the same vertices meeting. R·(0, 4, 3) = (0, 0, 1)
/// (type I) and R·(1, 1, 1) ∝ (−11, 23, 35) (type 2, to TF).
#[test]
fn limit_on_any_mechanism_is_the_range_of_the_cube_in_another_placement() {
    let rotated = ROTATED;
    for (moved, cube_axis) in [("0, 0, 1", "0, 4, 3"), ("-11, 23, 35", "1, 1, 1")] {
        let (c1, m, e1) = json(&["limit", "--mechanism", rotated, "--axis", moved, "--format", "json"]);
        let (c2, cube, e2) = json(&["limit", "--box", "2, 2, 2", "--axis", cube_axis, "--format", "json"]);
        assert_eq!((c1, c2), (0, 0), "{moved}: {e1} {e2}");
        for key in ["tan_half", "theta_max_deg", "physical_just_inside", "not_physical_just_outside"] {
            assert_eq!(m[key], cube[key], "{moved}: {key}");
        }
        assert_eq!(m["ends_at"], cube["ends_at"], "{moved}");
        assert_eq!(m["mechanism"], "the cube rotated by q = (2, 1, 2, 4) and moved by (1, -2, 3/2)");
    }
    // Negative control: the cube's own axis (0, 4, 3) is on no component of
    // the moved cube through BP (its planes of axes moved with it).
    let (code, out, err) = tetrapair(&["limit", "--mechanism", rotated, "--axis", "0, 4, 3"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("no component through BP of the mechanism"), "{err}");
    // The rhombohedron's screw about its three-fold axis ends at TF, as
    // the cube's type 2 does, at 60 degrees.
    let (code, out, err) = tetrapair(&["limit", "--parallelepiped", "2,1,1; 1,2,1; 1,1,2", "--axis", "1, 1, 1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("mechanism: the parallelepiped u, v, t = 2,1,1; 1,2,1; 1,1,2\n"), "{out}");
    assert!(out.contains("tan(theta/2) = 1/3*sqrt(3)\nends at: TF (Q1=P3, Q2=P1, Q3=P2)"), "{out}");
}

/// `poses --mechanism` on a mechanism that is not a box (issue #23 item
/// 5): every range end of the cube's catalog about an axis a is in the
/// moved cube's catalog about R·a (R the rotation of q = (2, 1, 2, 4)),
/// with the same kind, tan(θ/2) and vertices meeting; the half-turns are
/// as many. A control: with Rᵀ for R some end is missed.
#[test]
fn poses_on_any_mechanism_are_the_cube_s_in_another_placement() {
    let rotated = ROTATED;
    let (c1, m, e1) = json(&["poses", "--mechanism", rotated, "--format", "json"]);
    let (c2, cube, e2) = json(&["poses", "--box", "2, 2, 2", "--format", "json"]);
    assert_eq!((c1, c2), (0, 0), "{e1} {e2}");
    assert!(m.get("box").is_none(), "a mechanism's catalog names no box");
    let poses = |v: &serde_json::Value| v["poses"].as_array().unwrap().clone();
    let class = |v: &serde_json::Value, c: &str| poses(v).iter().filter(|p| p["class"] == c).count();
    assert_eq!((class(&m, "BP"), class(&m, "half-turn")), (1, class(&cube, "half-turn")));
    let r: [[i64; 3]; 3] = [[-15, -12, 16], [20, -9, 12], [0, 20, 15]];
    let axis = |p: &serde_json::Value| -> Vec<i64> {
        p["axis"].as_array().unwrap().iter().map(|x| x.as_str().unwrap().parse().unwrap()).collect()
    };
    let misses = |r: [[i64; 3]; 3]| {
        let mut misses = 0;
        for p in poses(&cube).iter().filter(|p| p["class"] == "range end") {
            let a = axis(p);
            let ra: Vec<i64> = (0..3).map(|i| (0..3).map(|j| r[i][j] * a[j]).sum()).collect();
            let found = poses(&m).iter().any(|q| {
                q["class"] == "range end"
                    && {
                        let b = axis(q);
                        let cross =
                            [ra[1] * b[2] - ra[2] * b[1], ra[2] * b[0] - ra[0] * b[2], ra[0] * b[1] - ra[1] * b[0]];
                        cross == [0, 0, 0] && (0..3).map(|i| ra[i] * b[i]).sum::<i64>() > 0
                    }
                    && q["kind"] == p["kind"]
                    && q["tan_half"] == p["tan_half"]
                    && q["coincident"] == p["coincident"]
            });
            misses += usize::from(!found);
        }
        misses
    };
    assert_eq!(misses(r), 0);
    let rt: [[i64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| r[j][i]));
    assert!(misses(rt) > 0, "the control must miss");
}

#[test]
fn limit_box_axis_on_no_component_names_those_through_bp() {
    let (code, out, err) = tetrapair(&["limit", "--box", "2, 3, 4", "--axis", "1, 1, 1"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(err.contains("no component through BP") && err.contains("type I xy"), "{err}");
}

#[test]
fn limit_box_bad_input_is_exit_2() {
    let cases: [(&[&str], &str); 7] = [
        (&["--box", "0, 1, 1", "--axis", "0,0,1"], "positive"),
        (&["--box", "-2, 1, 1", "--axis", "0,0,1"], "positive"),
        (&["--box", "a, b, c", "--axis", "0,0,1"], "symbolic"),
        (&["--box", "1, 2", "--axis", "0,0,1"], "three"),
        (&["--box", "2, 3, 4", "--axis", "0,0,x"], "unknown variable"),
        (&["--box", "2, 3, 4", "--axis", "0,0,0"], "zero axis"),
        (&["--box", "2, 3, 4", "--axis", "0,sqrt(2),1"], "rational axis"),
    ];
    for (args, want) in cases {
        let mut all = vec!["limit"];
        all.extend_from_slice(args);
        let (code, _, err) = tetrapair(&all);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(want) && !err.contains("panicked"), "{args:?}: {err}");
        all.extend(["--format", "json"]);
        let (code, v, _) = json(&all);
        assert_eq!(code, 2);
        assert!(v["error"].as_str().unwrap().contains(want), "{v}");
    }
}

#[test]
fn poses_box_catalog() {
    let (code, v, err) = json(&["poses", "--box", "2, 2, 2", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(v["box"], serde_json::json!(["2", "2", "2"]));
    let poses = v["poses"].as_array().unwrap();
    assert_eq!(poses.len(), 30);
    let count = |kind: &str| poses.iter().filter(|p| p["kind"] == kind).count();
    assert_eq!((count("CP"), count("TF"), count("vertex coincidence")), (6, 8, 12));
    let tf = poses.iter().find(|p| p["name"] == "TF (1,1,1)").unwrap();
    assert_eq!(tf["quaternion"], serde_json::json!(["1", "1/3", "1/3", "1/3"]));
    assert_eq!(tf["b"], serde_json::json!(["-2/3", "-2/3", "-2/3"]));
    assert_eq!(tf["theta_deg"], 60.0);
    let (code, out, _) = tetrapair(&["poses", "--box", "2, 3, 4"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("box: 2 x 3 x 4; "), "{out}");
    assert!(out.contains("half-turn z") && out.contains("tan(theta/2) = 2/3"), "{out}");
}

#[test]
fn poses_box_bad_input_is_exit_2() {
    for (b, want) in [("0, 1, 1", "positive"), ("1, 1, -1/2", "positive"), ("1, 1, c", "symbolic"), ("1,,1", "")] {
        let (code, out, err) = tetrapair(&["poses", "--box", b]);
        assert_eq!(code, 2, "{b}");
        assert!(out.is_empty() && err.contains(want) && !err.contains("panicked"), "{b}: {err}");
    }
}

#[test]
fn without_box_the_cube_answers_are_unchanged() {
    // The box path is taken only with --box: the cube's own output.
    let (_, plain, _) = tetrapair(&["limit", "--axis", "1, 1, 0"]);
    assert!(plain.starts_with("family: type 2; axis: (1, 1, 0)\n"), "{plain}");
    assert!(plain.contains("ends at: TV (Q2=P1)"), "{plain}");
    let (_, plain, _) = tetrapair(&["poses"]);
    assert!(plain.starts_with("BP "), "{plain}");
    assert!(plain.contains("TV (1,1,0) @CBP x"), "{plain}");
}

#[test]
fn report_box_writes_the_bundle() {
    let dir = std::env::temp_dir().join(format!("tetrapair-box-report-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (code, out, err) = tetrapair(&["report", "--box", "2, 3, 4", "--out", d]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("box 2 x 3 x 4: verdict proved\n"), "{out}");
    for f in ["report.md", "report.json", "report.html"] {
        let text = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(text.contains("2 × 3 × 4") || text.contains("\"3\""), "{f}");
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("## Compared with the cube"), "{md}");
    // Figures: the box at BP and a motion per component through BP about
    // fixed axes (three type I planes for 2 x 3 x 4), each a well-formed
    // SVG, listed in the Markdown and inlined in the HTML.
    let figs: Vec<String> = std::fs::read_dir(dir.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(figs.contains(&"box_bp.svg".to_string()), "{figs:?}");
    assert_eq!(figs.iter().filter(|f| f.starts_with("box_motion_")).count(), 3, "{figs:?}");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    for f in &figs {
        let svg = std::fs::read_to_string(dir.join("figures").join(f)).unwrap();
        assert!(svg.starts_with("<?xml") && svg.trim_end().ends_with("</svg>"), "{f}");
        assert!(md.contains(&format!("(figures/{f})")), "{f} not in report.md");
    }
    assert_eq!(html.matches("<figure>").count(), figs.len(), "every figure inline");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `report --mechanism` on a mechanism that is not a box (issue #23 item
/// 5): the moved cube's report lists what `components` and `poses` list
/// for it, with no comparison with the cube and no box outline; figures
/// per component through BP. A vertex moved off its planes is refused
/// (exit 2, the defect named, nothing written), as is `--claim` beside it.
#[test]
fn report_mechanism_writes_the_bundle() {
    let dir = std::env::temp_dir().join(format!("tetrapair-mech-report-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (code, out, err) = tetrapair(&["report", "--mechanism", ROTATED, "--out", d]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("mechanism the cube rotated by q = (2, 1, 2, 4)"), "{out}");
    assert!(out.contains(": verdict proved\n"), "{out}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap();
    let (_, comps, _) = tetrapair(&["components", "--mechanism", ROTATED, "--format", "json"]);
    let comps: serde_json::Value = serde_json::from_str(&comps).unwrap();
    let (_, poses, _) = tetrapair(&["poses", "--mechanism", ROTATED, "--format", "json"]);
    let poses: serde_json::Value = serde_json::from_str(&poses).unwrap();
    // The same mechanism, the same ten components, the same catalog.
    assert_eq!(report["mechanism"], comps["mechanism"]);
    let rows = |v: &serde_json::Value, key: &str| -> Vec<serde_json::Value> {
        v[key].as_array().unwrap().iter().map(|c| serde_json::json!([c["name"], c["rotations"]])).collect()
    };
    assert_eq!(rows(&report, "components").len(), 10);
    assert_eq!(rows(&report, "components"), rows(&comps, "components"));
    let names = |v: &serde_json::Value| -> Vec<serde_json::Value> {
        v["poses"].as_array().unwrap().iter().map(|p| serde_json::json!([p["name"], p["coincident"]])).collect()
    };
    assert_eq!(names(&report["catalog"]), names(&poses));
    assert_eq!(report["verdict"], "proved");
    for key in ["box", "comparison", "components_only_on_cube"] {
        assert!(report.get(key).is_none(), "{key} in a mechanism's report");
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.starts_with("# tetrapair: the mechanism the cube rotated"), "{md}");
    assert!(!md.contains("## Compared with the cube"), "{md}");
    assert!(md.contains("| Q4 | 36/25 | -73/25 | 1/10 |"), "{md}");
    // A figure at BP and one per component through BP (the three planes
    // and four lines of the cube, moved).
    let figs: Vec<String> = std::fs::read_dir(dir.join("figures"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(figs.contains(&"mechanism_bp.svg".to_string()), "{figs:?}");
    assert_eq!(figs.iter().filter(|f| f.starts_with("mechanism_motion_")).count(), 7, "{figs:?}");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("\"no_outline\":true"), "the view draws no box outline");
    assert_eq!(html.matches("<figure>").count(), figs.len(), "every figure inline");
    std::fs::remove_dir_all(&dir).unwrap();
    // Refused: a vertex off its planes; --claim beside --mechanism.
    let text = std::fs::read_to_string(ROTATED).unwrap();
    let bad = text.replace(r#""6/25","#, r#""7/25","#);
    assert_ne!(bad, text);
    let path = std::env::temp_dir().join(format!("tetrapair-mech-report-bad-{}.json", std::process::id()));
    std::fs::write(&path, bad).unwrap();
    let (code, _, err) = tetrapair(&["report", "--mechanism", path.to_str().unwrap(), "--out", d]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not coplanar") && !err.contains("panicked"), "{err}");
    assert!(!dir.join("report.md").exists());
    let (code, _, err) = tetrapair(&["report", "--mechanism", ROTATED, "--claim", "C03", "--out", d]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--claim"), "{err}");
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn report_box_bad_input_is_exit_2() {
    let dir = std::env::temp_dir().join(format!("tetrapair-box-report-bad-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let cases: [(&[&str], &str); 4] = [
        (&["report", "--box", "0, 1, 1", "--out", d], "positive"),
        (&["report", "--box", "a, 1, 1", "--out", d], "symbolic"),
        (&["verify", "--box", "1, 2, 3"], "--box"),
        (&["report", "--box", "1, 2, 3", "--out", "/dev/null/x"], "cannot write"),
    ];
    for (args, want) in cases {
        let (code, _, err) = tetrapair(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(want) && !err.contains("panicked"), "{args:?}: {err}");
    }
    assert!(!dir.join("report.md").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
