//! The report bundle: snapshots of report.md and report.json without
//! timings, every SVG well-formed XML, byte-determinism, a self-contained
//! HTML page (no network URL), the errata table covering every equation,
//! and the `report` CLI.

use std::sync::OnceLock;
use tetrapair::proof::{registry, verify, Verdict, VerifyReport};
use tetrapair::report::{bundle, errata, mathml, svg};

fn report() -> &'static VerifyReport {
    static R: OnceLock<VerifyReport> = OnceLock::new();
    R.get_or_init(|| verify(&registry::families(), &mut |_| {}).unwrap())
}

fn file<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
    &files.iter().find(|f| f.0 == name).unwrap_or_else(|| panic!("no {name}")).1
}

/// A small XML well-formedness checker: balanced, properly nested tags,
/// quoted attributes, known entities, one root element.
fn well_formed(xml: &str) -> Result<(), String> {
    let mut stack: Vec<String> = Vec::new();
    let mut roots = 0;
    let b = xml.as_bytes();
    let mut i = 0;
    let entity_ok = |s: &str| -> bool {
        let Some(end) = s.find(';') else { return false };
        let e = &s[1..end];
        matches!(e, "amp" | "lt" | "gt" | "quot" | "apos")
            || (e.starts_with("#x") && u32::from_str_radix(&e[2..], 16).is_ok())
            || (e.starts_with('#') && e[1..].parse::<u32>().is_ok())
    };
    while i < b.len() {
        match b[i] {
            b'<' => {
                let end = xml[i..].find('>').ok_or(format!("unclosed tag at {i}"))? + i;
                let tag = &xml[i + 1..end];
                if let Some(d) = tag.strip_prefix('?') {
                    if !d.ends_with('?') || i != 0 {
                        return Err(format!("bad declaration at {i}"));
                    }
                } else if let Some(name) = tag.strip_prefix('/') {
                    let open = stack.pop().ok_or(format!("close without open at {i}"))?;
                    if open != name.trim() {
                        return Err(format!("</{name}> closes <{open}> at {i}"));
                    }
                } else {
                    let selfclose = tag.ends_with('/');
                    let body = tag.trim_end_matches('/');
                    let name: String = body.chars().take_while(|c| !c.is_whitespace()).collect();
                    if name.is_empty() || !name.chars().all(|c| c.is_alphanumeric() || "-_:".contains(c)) {
                        return Err(format!("bad tag name `{name}` at {i}"));
                    }
                    // Attributes: name="value" pairs.
                    let mut rest = body[name.len()..].trim();
                    while !rest.is_empty() {
                        let (an, after) =
                            rest.split_once("=\"").ok_or(format!("unquoted attribute in <{name}> at {i}"))?;
                        if an.trim().is_empty() || an.trim().contains(char::is_whitespace) {
                            return Err(format!("bad attribute `{an}` at {i}"));
                        }
                        let (val, after) = after.split_once('"').ok_or(format!("unterminated value at {i}"))?;
                        if val.contains('<') {
                            return Err(format!("`<` in attribute at {i}"));
                        }
                        rest = after.trim();
                    }
                    if stack.is_empty() {
                        roots += 1;
                    }
                    if !selfclose {
                        stack.push(name);
                    }
                }
                i = end + 1;
            }
            b'&' => {
                if !entity_ok(&xml[i..]) {
                    return Err(format!("bad entity at {i}"));
                }
                i += 1;
            }
            _ => {
                if stack.is_empty() && !b[i].is_ascii_whitespace() {
                    return Err(format!("text outside the root at {i}"));
                }
                i += 1;
            }
        }
    }
    if !stack.is_empty() {
        return Err(format!("unclosed elements {stack:?}"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements"));
    }
    Ok(())
}

#[test]
fn checker_rejects_malformed_xml() {
    assert!(well_formed("<a><b/></a>").is_ok());
    assert!(well_formed("<a><b></a>").is_err());
    assert!(well_formed("<a x=1/>").is_err());
    assert!(well_formed("<a>&bogus;</a>").is_err());
    assert!(well_formed("<a/><b/>").is_err());
}

#[test]
fn markdown_and_json_snapshots() {
    let files = bundle::render(report(), false).unwrap();
    assert_snap!("report_md", file(&files, "report.md"));
    assert_snap!("report_json", file(&files, "report.json"));
    let v: serde_json::Value = serde_json::from_str(file(&files, "report.json")).unwrap();
    assert_eq!(v["schema"], "tetrapair-report");
    assert_eq!(v["version"], 1);
    assert!(v["claims"].as_array().unwrap().iter().all(|c| c["seconds"].is_null()));
}

#[test]
fn every_svg_is_well_formed_and_deterministic() {
    let a = svg::all_figures().unwrap();
    let b = svg::all_figures().unwrap();
    assert_eq!(a, b, "figures are deterministic to the byte");
    assert!(a.len() >= 6, "manifold, frames and four animations");
    for f in &a {
        well_formed(&f.svg).unwrap_or_else(|e| panic!("{}: {e}", f.name));
        well_formed(&f.inline()).unwrap_or_else(|e| panic!("{} inline: {e}", f.name));
        assert!(!f.inline().contains("http"), "{}", f.name);
    }
    let anims: Vec<_> = a.iter().filter(|f| f.name.starts_with("anim-")).collect();
    assert_eq!(anims.len(), 4);
    for f in anims {
        assert_eq!(f.svg.matches("<animate ").count(), 4, "one animation per face of Q in {}", f.name);
    }
    let m = &a[0];
    assert!(m.svg.contains("Eq. (5) as read, not yet verified"));
    for mark in [">CP<", ">TV<", ">TF<", ">BP<"] {
        assert!(m.svg.contains(mark), "{mark}");
    }
}

#[test]
fn bundle_is_byte_deterministic_without_timings() {
    let a = bundle::render(report(), false).unwrap();
    let b = bundle::render(report(), false).unwrap();
    assert_eq!(a, b);
    let names: Vec<&str> = a.iter().map(|f| f.0.as_str()).collect();
    assert!(names.contains(&"report.html") && names.contains(&"figures/manifold.svg"), "{names:?}");
}

#[test]
fn html_is_self_contained() {
    let files = bundle::render(report(), true).unwrap();
    let html = file(&files, "report.html");
    for bad in ["http://", "https://", "src=\"//", "href=\"//", "<script", "<link", "@import", "url(", "<img"] {
        assert!(!html.contains(bad), "report.html contains `{bad}`");
    }
    let r = report();
    assert_eq!(html.matches("<math ").count(), r.formulas.len(), "one <math> per formula");
    assert_eq!(html.matches("<svg ").count(), svg::all_figures().unwrap().len(), "every figure inline");
    assert!(html.contains("<th>seconds</th>"));
}

#[test]
fn errata_cover_every_equation_and_say_when_open() {
    let e = errata::errata(report());
    for l in errata::all_labels() {
        let rows: Vec<_> = e.iter().filter(|x| x.labels.contains(&l)).collect();
        assert_eq!(rows.len(), 1, "({l})");
        let c = errata::claim_of(&l).unwrap();
        assert!(rows[0].claims.iter().any(|x| x == c), "({l}) covered by {c}");
    }
    for row in &e {
        for (c, v) in row.claims.iter().zip(&row.verdicts) {
            let verdict = report().claims.iter().find(|x| x.id() == c.as_str()).unwrap().verdict();
            assert_eq!(*v, verdict);
            if *v == Verdict::Open {
                assert!(row.note.contains(&format!("{c} is open")), "{row:?}");
            }
        }
    }
    // The printed (1a) is matched to the derived condition of its pair.
    let a = e.iter().find(|x| x.labels == ["1a"]).unwrap();
    assert_eq!(a.derived.len(), 1);
    assert!(a.derived[0].starts_with("coplanarity P3P4|Q1Q2"), "{:?}", a.derived);
    assert_eq!(a.reading, errata::Reading::Reading);
}

#[test]
fn mathml_of_every_formula_is_well_formed() {
    for f in &report().formulas {
        let m = mathml::to_mathml(&f.latex);
        well_formed(&m).unwrap_or_else(|e| panic!("{}: {e}\n{m}", f.name));
    }
    let frac = mathml::to_mathml("\\frac{1}{3 s^{2} - 1}\\left(4 s^{2}\\right)");
    assert!(frac.contains("<mfrac>") && frac.contains("<msup>"));
}

#[test]
fn report_cli_writes_the_bundle() {
    let dir = std::env::temp_dir().join(format!("tetrapair-report-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tetrapair"))
        .args(["report", "--quiet", "--no-timings", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let files = bundle::render(report(), false).unwrap();
    assert_eq!(md, file(&files, "report.md"), "the CLI writes what the library renders");
    for f in svg::all_figures().unwrap() {
        assert!(dir.join("figures").join(&f.name).exists(), "{}", f.name);
    }
    // An unwritable target is a typed error and exit status 2.
    let bad = dir.join("report.md").join("sub");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tetrapair"))
        .args(["verify", "--quiet", "--claim", "C01", "--out"])
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot write"));
    let _ = std::fs::remove_dir_all(&dir);
}

mod laws {
    use super::well_formed;
    use proptest::prelude::*;
    use tetrapair::report::mathml::to_mathml;

    fn latexish() -> impl Strategy<Value = String> {
        let atom = prop_oneof![
            Just("\\frac".to_string()),
            Just("\\sqrt".to_string()),
            Just("\\left(".to_string()),
            Just("\\right)".to_string()),
            Just("\\;".to_string()),
            Just("\\theta".to_string()),
            Just("\\bogus".to_string()),
            Just("\\".to_string()),
            "[{}^_ a-z0-9+*/=<>&\"'()θ-]{1,3}",
        ];
        proptest::collection::vec(atom, 0..24).prop_map(|v| v.concat())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// The converter is total: any input gives one well-formed <math>
        /// element, with no raw markup from the input.
        #[test]
        fn mathml_is_always_well_formed(s in latexish()) {
            let m = to_mathml(&s);
            prop_assert!(well_formed(&m).is_ok(), "{s:?} -> {m} : {:?}", well_formed(&m));
            prop_assert!(m.starts_with("<math display=\"block\">") && m.ends_with("</math>"));
        }
    }
}

#[test]
fn equations_copy_matches_shared_paper_when_present() {
    let shared = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/paper/EQUATIONS.md");
    match std::fs::read_to_string(shared) {
        Ok(s) => assert_eq!(s, errata::EQUATIONS_MD, "data/EQUATIONS.md must be a copy of {shared}"),
        Err(_) => eprintln!("notice: {shared} not present; copy check skipped"),
    }
}
