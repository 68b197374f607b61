//! `tetrapair limit` and `tetrapair topology`: exact answers from the built
//! binary, exit status 2 with a message on bad input, and snapshots of the
//! topology JSON, the DOT output and the text graph.

use super::tetrapair as run;
use std::process::Command;

const TOPOLOGY: &str = env!("CARGO_BIN_EXE_topology");

fn limit(axis: &str) -> (i32, serde_json::Value, String) {
    let (code, out, err) = run(&["limit", "--axis", axis, "--format", "json"]);
    (code, serde_json::from_str(&out).unwrap_or(serde_json::Value::Null), err)
}

#[test]
fn limit_exact_answers() {
    let cases = [
        ("1, 0, 0", "type 1", "1", "CP", vec!["Q1=P3", "Q2=P1", "Q3=P4", "Q4=P2"]),
        ("1, 1, 0", "type 2", "1/2*sqrt(6) - 1/2*sqrt(2)", "TV", vec!["Q2=P1"]),
        ("0, 1, 2", "type I", "1/4*sqrt(5)", "vertex coincidence", vec!["Q3=P2"]),
        ("1, 1, 1", "type 3", "1/3*sqrt(3)", "TF", vec!["Q1=P3", "Q2=P1", "Q3=P2"]),
    ];
    for (axis, family, tan_half, kind, coincident) in cases {
        let (code, v, err) = limit(axis);
        assert_eq!(code, 0, "{axis}: {err}");
        assert_eq!(v["family"], family, "{axis}");
        assert_eq!(v["tan_half"], tan_half, "{axis}");
        assert_eq!(v["ends_at"]["kind"], kind, "{axis}");
        assert_eq!(v["ends_at"]["coincident"], serde_json::json!(coincident), "{axis}");
        assert_eq!(v["physical_just_inside"], true, "{axis}");
        assert_eq!(v["not_physical_just_outside"], true, "{axis}");
        let theta = v["theta_max_deg"].as_f64().unwrap();
        let want = 2.0 * tan_value(axis).atan().to_degrees();
        assert!((theta - want).abs() < 1e-5, "{axis}: {theta} vs {want}");
    }
}

/// tan(θ/2) of the cases above, in floating point (a cross-check only).
fn tan_value(axis: &str) -> f64 {
    match axis {
        "1, 0, 0" => 1.0,
        "1, 1, 0" => (6f64.sqrt() - 2f64.sqrt()) / 2.0,
        "0, 1, 2" => 5f64.sqrt() / 4.0,
        _ => 3f64.sqrt() / 3.0,
    }
}

#[test]
fn limit_rejects_bad_axes_with_exit_2() {
    let (code, v, err) = limit("1,2,3");
    assert_eq!(code, 2);
    assert!(err.contains("nearest") && v["error"].as_str().unwrap().contains("nearest"), "{err}");
    for bad in ["abc", "0,0,0", "1,x,0", "1,1"] {
        let (code, v, err) = limit(bad);
        assert_eq!(code, 2, "{bad}");
        assert!(v["error"].is_string() && !err.is_empty(), "{bad}");
        assert!(!err.contains("panicked"), "{bad}: {err}");
    }
}

#[test]
fn topology_json_is_the_checked_graph() {
    let (code, out, err) = run(&["topology", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let edges = v["edges"].as_array().unwrap();
    assert!(edges.iter().all(|e| e["checked"] == true));
    assert_eq!(v["components"].as_array().unwrap().len(), 1);
    assert_eq!(v["real_components"].as_array().unwrap().len(), 5);
    assert_snap!("topology_json", out);
}

#[test]
fn topology_dot_is_a_labelled_graph() {
    let (code, out, _) = run(&["topology", "--format", "dot"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.first(), Some(&"graph topology {"));
    assert_eq!(lines.last(), Some(&"}"));
    let edges = lines.iter().filter(|l| l.contains(" -- ")).count();
    assert_eq!(edges, 79);
    assert!(lines.iter().filter(|l| l.contains(" -- ")).all(|l| l.contains("[label=\"")));
    // Balanced quotes on every line (graphviz IDs).
    assert!(lines.iter().all(|l| l.matches('"').count() % 2 == 0));
    assert_snap!("topology_dot", out);
}

#[test]
fn topology_text_and_proof_binary() {
    let (code, out, _) = run(&["topology"]);
    assert_eq!(code, 0);
    assert!(!out.contains("FAILED"));
    assert_snap!("topology_graph", out);
    let out = Command::new(TOPOLOGY).args(["--format", "json", "--no-timings"]).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
}
