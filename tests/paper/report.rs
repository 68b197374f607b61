//! The report bundle: snapshots of report.md and report.json without
//! timings, every SVG well-formed XML, byte-determinism, a self-contained
//! HTML page (no network URL), the errata table covering every equation,
//! and the `report` CLI.

use crate::common::layout::{self, Bx};
use std::sync::OnceLock;
use tetrapair::proof::{registry, verify, Verdict, VerifyReport};
use tetrapair::report::{bundle, errata, math, mathml, svg};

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
    let a = svg::all_figures(report()).unwrap();
    let b = svg::all_figures(report()).unwrap();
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
    assert!(
        m.svg.contains("Eq. (5) as read (|θi|, |θj|); C18 open: a vertex of Q meets a vertex of P on it (proved)")
            && !m.svg.contains("not yet verified"),
        "the legend states C18's verdict"
    );
    assert!(!m.caption.contains("not yet verified"));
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
    for bad in ["http://", "https://", "src=\"//", "href=\"//", "<link", "@import", "url(", "<img", "<iframe"] {
        assert!(!html.contains(bad), "report.html contains `{bad}`");
    }
    // Scripts are inline only: no `src`, and nothing in them reaches the
    // network.
    let scripts: Vec<&str> =
        html.match_indices("<script").map(|(i, _)| &html[i..i + html[i..].find('>').unwrap()]).collect();
    assert!(scripts.len() >= 2, "the error hook and the view script");
    for tag in &scripts {
        assert!(!tag.contains("src"), "an external script: {tag}");
    }
    for bad in ["fetch(", "XMLHttpRequest", "WebSocket", "import(", "navigator.sendBeacon", "EventSource"] {
        assert!(!html.contains(bad), "report.html contains `{bad}`");
    }
    assert_eq!(html.matches("<script").count(), html.matches("</script>").count());
    let r = report();
    assert_eq!(html.matches("<math display=\"block\"").count(), r.formulas.len(), "one display formula per formula");
    assert_eq!(html.matches("<svg ").count(), svg::all_figures(report()).unwrap().len(), "every figure inline");
    assert!(html.contains("<th>seconds</th>"));
    // Inline fractions (C10, the errata table) at the text size (issue #25
    // §3): inline math in display style, its fraction parts not shrunk.
    assert!(html.contains("math[display=inline]{math-style:normal}"));
    assert!(html.contains("math[display=inline] mfrac>*{font-size:inherit}"));
    assert!(html.contains("<mfrac>") && html.contains("<math display=\"inline\">"));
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

/// Issue #25 §3: each equation's row carries its own status. C11 is
/// corrected as a whole, but its finding says Eq. (17) is right and only
/// Eq. (18) needs the correction: (17) is proved, (18) corrected, and a row
/// of a claim that rules only as a whole keeps the claim's verdict.
#[test]
fn errata_rows_carry_each_equations_own_status() {
    let e = errata::errata(report());
    let row = |l: &str| e.iter().find(|x| x.labels == [l]).unwrap();
    let c11 = report().claims.iter().find(|x| x.id() == "C11").unwrap();
    assert_eq!(c11.verdict(), Verdict::Corrected);
    assert_eq!(row("17").status, [Verdict::Proved]);
    assert_eq!(row("17").verdicts, [Verdict::Corrected], "the claim's verdict is kept beside");
    assert!(row("17").note.starts_with("(17) proved: "), "{}", row("17").note);
    assert_eq!(row("18").status, [Verdict::Corrected]);
    assert!(row("18").note.contains("fails (wrong sign) for 4"), "{}", row("18").note);
    for l in ["16", "19"] {
        assert_eq!(row(l).status, [Verdict::Proved], "({l})");
    }
    // Every status is the claim's own verdict of the equation, else the
    // claim's verdict.
    for r in &e {
        for (l, s) in r.labels.iter().zip(&r.status) {
            let c = report().claims.iter().find(|x| x.id() == errata::claim_of(l).unwrap()).unwrap();
            assert_eq!(*s, c.equation(l).map_or(c.verdict(), |q| q.verdict()), "({l})");
        }
    }
    let md = tetrapair::report::markdown::render(report(), &e, &[], false);
    let line = md.lines().find(|x| x.starts_with("| (17) |")).unwrap();
    assert!(line.contains("| proved — (17) proved"), "{line}");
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
fn mathml_known_answers() {
    assert_eq!(
        mathml::to_mathml("\\frac{1}{w^{3}}"),
        "<math display=\"block\"><mrow><mfrac><mrow><mn>1</mn></mrow><mrow><msup><mi>w</mi><mrow><mn>3</mn></mrow></msup></mrow></mfrac></mrow></math>"
    );
    assert_eq!(
        mathml::to_mathml("2 z_{3} - x"),
        "<math display=\"block\"><mrow><mn>2</mn><msub><mi>z</mi><mrow><mn>3</mn></mrow></msub><mo>−</mo><mi>x</mi></mrow></math>"
    );
    assert!(mathml::to_mathml("\\sqrt{2} < \\evil")
        .contains("<msqrt><mrow><mn>2</mn></mrow></msqrt><mo>&lt;</mo><mtext>\\evil</mtext>"));
    // Unbalanced input still gives a closed element.
    assert!(mathml::to_mathml("\\frac{1").ends_with("</mfrac></mrow></math>"));
    assert!(mathml::to_mathml("}^").starts_with("<math"));
}

/// The labels of the errata rows: a range "(1g)–(1l)" in EQUATIONS.md is
/// the six labels it spans (one row, the edge lengths), a parenthesis that
/// is not an equation label ("(1 + c)", "(1m)", "(20)") is none, and every
/// label belongs to its claim.
#[test]
fn errata_labels_ranges_and_claims() {
    assert_eq!(errata::claim_of("1m"), None);
    assert_eq!(errata::claim_of("20"), None);
    assert_eq!(errata::claim_of("12"), Some("C09"));
    assert_eq!(errata::claim_of("1g"), Some("C02"));
    assert_eq!(errata::claim_of("1a"), Some("C01"));
    let e = errata::errata(report());
    let row = e.iter().find(|x| x.labels.contains(&"1g".to_string())).expect("a row of (1g)");
    assert_eq!(row.labels, ["1g", "1h", "1i", "1j", "1k", "1l"]);
    assert!(row.printed.contains("(1g)–(1l)"), "{}", row.printed);
    let all = errata::all_labels();
    for r in &e {
        assert!(!r.labels.is_empty());
        assert!(r.labels.iter().all(|l| all.contains(l)), "{:?}", r.labels);
    }
}

/// The frames figure's type 1 motion at its last parameter, t = 1, is the
/// quarter turn about z with b = 0 (the pose CP): Q1 = (−1, 1, 1) goes to
/// (−1, −1, 1), exactly; and the figures print coordinates with two
/// decimals, never "-0.00".
#[test]
fn frames_type1_at_cp_is_a_quarter_turn() {
    use tetrapair::field::{Field, QMal, Ring};
    use tetrapair::mechanism::{constraints::derive, labels::Axis, motions::type_1};
    let sys = derive(QMal).unwrap();
    let (m, _) = type_1(&sys, Axis::Z).unwrap();
    let (pts, den) = m.moved();
    let at = [QMal.one(), QMal.one()];
    let d = m.ring.eval(&den, &at).unwrap();
    let q1: Vec<_> = (0..3).map(|c| QMal.div(&m.ring.eval(&pts[0][c], &at).unwrap(), &d).unwrap()).collect();
    assert_eq!(q1, [-1, -1, 1].map(|c| QMal.from_i64(c)));
    assert_eq!(svg::num(-0.0001), "0.00");
    assert!(svg::frames::frame_figures().unwrap().iter().any(|f| f.name == "frames.svg"));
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
    for f in svg::all_figures(report()).unwrap() {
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

/// The value of attribute `name` in the tag text `tag` (`<rect x="1" …`).
fn attr(tag: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    tag[start..].split('"').next()?.parse().ok()
}

/// Decode the five XML entities the writer emits; count characters.
fn text_chars(s: &str) -> usize {
    s.replace("&amp;", "&")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .chars()
        .count()
}

/// The figures' own coordinates: overlaps and crossings count exactly.
fn overlap(a: Bx, b: Bx) -> bool {
    layout::overlap(a, b, 0.0)
}

fn crosses(p: (f64, f64), q: (f64, f64), b: Bx) -> bool {
    layout::crosses(p, q, b, 1e-9)
}

/// The boxes of an SVG's `<rect>`s (but the background, the first), its
/// `<text>`s (width from font size × characters × 0.6, as the figure
/// estimates it; height the font size) and its `<line>` segments.
#[allow(clippy::type_complexity)]
fn svg_geometry(svg: &str) -> (Vec<Bx>, Vec<(Bx, String)>, Vec<((f64, f64), (f64, f64))>) {
    let (mut rects, mut texts, mut lines) = (Vec::new(), Vec::new(), Vec::new());
    let default_size = 12.0;
    for (i, _) in svg.match_indices('<') {
        let end = i + svg[i..].find('>').unwrap();
        let tag = &svg[i..end];
        if tag.starts_with("<rect ") {
            let (x, y, w, h) = (
                attr(tag, "x").unwrap(),
                attr(tag, "y").unwrap(),
                attr(tag, "width").unwrap(),
                attr(tag, "height").unwrap(),
            );
            rects.push((x, y, x + w, y + h));
        } else if tag.starts_with("<line ") {
            lines.push((
                (attr(tag, "x1").unwrap(), attr(tag, "y1").unwrap()),
                (attr(tag, "x2").unwrap(), attr(tag, "y2").unwrap()),
            ));
        } else if tag.starts_with("<text ") {
            let close = end + svg[end..].find("</text>").unwrap();
            let content = &svg[end + 1..close];
            let size = attr(tag, "font-size").unwrap_or(default_size);
            let w = text_chars(content) as f64 * size * svg::topology::CHAR_W;
            let (x, y) = (attr(tag, "x").unwrap(), attr(tag, "y").unwrap());
            let x0 = if tag.contains("text-anchor=\"middle\"") { x - w / 2.0 } else { x };
            texts.push(((x0, y - 0.8 * size, x0 + w, y + 0.2 * size), content.to_string()));
        }
    }
    rects.remove(0);
    (rects, texts, lines)
}

#[test]
fn topology_figure_has_no_overlaps_and_no_edge_through_a_box() {
    let figs = svg::all_figures(report()).unwrap();
    let t = figs.iter().find(|f| f.name == "topology.svg").expect("a topology figure");
    let (rects, texts, lines) = svg_geometry(&t.svg);
    assert_eq!(rects.len(), 74, "one box per node");
    let inside = |a: Bx, b: Bx| a.0 >= b.0 - 1e-6 && a.2 <= b.2 + 1e-6 && a.1 >= b.1 - 1e-6 && a.3 <= b.3 + 1e-6;
    let mut bad = Vec::new();
    for i in 0..rects.len() {
        for j in i + 1..rects.len() {
            if overlap(rects[i], rects[j]) {
                bad.push(format!("boxes {:?} and {:?}", rects[i], rects[j]));
            }
        }
    }
    for i in 0..texts.len() {
        for j in i + 1..texts.len() {
            if overlap(texts[i].0, texts[j].0) {
                bad.push(format!("texts `{}` and `{}`", texts[i].1, texts[j].1));
            }
        }
        // A text lies inside its own box or outside every box.
        let own = rects.iter().filter(|r| inside(texts[i].0, **r)).count();
        for r in &rects {
            if overlap(texts[i].0, *r) && !inside(texts[i].0, *r) {
                bad.push(format!("text `{}` sticks out of or into box {r:?}", texts[i].1));
            }
        }
        assert!(own <= 1, "`{}` in {own} boxes", texts[i].1);
    }
    let contains = |b: Bx, p: (f64, f64)| p.0 >= b.0 && p.0 <= b.2 && p.1 >= b.1 && p.1 <= b.3;
    for &(p, q) in &lines {
        for r in &rects {
            if !contains(*r, p) && !contains(*r, q) && crosses(p, q, *r) {
                bad.push(format!("edge {p:?}–{q:?} through box {r:?}"));
            }
        }
        for (b, s) in &texts {
            if !rects.iter().any(|r| inside(*b, *r)) && crosses(p, q, *b) {
                bad.push(format!("edge {p:?}–{q:?} through text `{s}`"));
            }
        }
    }
    assert!(bad.is_empty(), "{} problems:\n{}", bad.len(), bad.join("\n"));
    assert_snap!("topology_svg", &t.svg);
    // The checker sees a crossing and an overlap when there is one.
    assert!(crosses((0.0, 5.0), (20.0, 5.0), (5.0, 0.0, 10.0, 10.0)));
    assert!(!crosses((0.0, 20.0), (20.0, 20.0), (5.0, 0.0, 10.0, 10.0)));
    assert!(
        overlap((0.0, 0.0, 2.0, 2.0), (1.0, 1.0, 3.0, 3.0)) && !overlap((0.0, 0.0, 1.0, 1.0), (1.0, 0.0, 2.0, 1.0))
    );
}

#[test]
fn math_unicode_known_answers() {
    assert_eq!(math::unicode("w^2 - 3*z^2"), "w² − 3z²");
    assert_eq!(
        math::unicode("(-4*x*y^2, 4*x^2*y, -4*w*x*y) / (w^3 + w*x^2 + w*y^2)"),
        "(−4xy², 4x²y, −4wxy)/(w³ + wx² + wy²)"
    );
    assert_eq!(math::unicode("2/3*sqrt(3)"), "2/3·√3");
    assert_eq!(math::unicode("x + z"), "x + z");
    assert_eq!(math::unicode("a <"), "a <");
}

#[test]
fn math_inline_mathml_known_answers() {
    assert_eq!(
        math::inline_mathml("w^2 - 3*z^2"),
        "<math display=\"inline\"><mrow><mrow><msup><mi>w</mi><mn>2</mn></msup><mo>−</mo><mrow><mn>3</mn><mo>&#x2062;</mo><msup><mi>z</mi><mn>2</mn></msup></mrow></mrow></mrow></math>"
    );
    assert_eq!(math::unicode("2*z1*x2 - x3"), "2z₁x₂ − x₃");
    assert!(math::inline_mathml("x3*y").contains("<msub><mi>x</mi><mn>3</mn></msub>"));
    assert!(math::inline_mathml("1/(w+1)").contains("<mfrac>"));
    assert!(math::inline_mathml("<b>").contains("<mtext>&lt;b&gt;</mtext>"));
}

#[test]
fn math_prose_known_answers() {
    assert_eq!(math::prose("tan theta = sqrt(2) at +-90 deg"), "tan θ = √2 at ±90°");
    assert_eq!(math::prose("tan^2(theta/2) = 2 - sqrt(3)"), "tan²(θ/2) = 2 − √3");
    assert_eq!(math::prose("Q1->Q2, i != j, 2pi/3, 2 x P3P4|Q1Q2"), "Q1→Q2, i ≠ j, 2π/3, 2 × P3P4|Q1Q2");
    assert_eq!(math::prose("p*sqrt(3)/3 and sqrt(3 - x)"), "p·√3/3 and √(3 − x)");
    assert_eq!(math::prose("sc·b*(θ)"), "sc·b*(θ)");
    assert_eq!(math::prose("pipe, mutable, epic"), "pipe, mutable, epic");
}

/// The text of a page without its `<script>` elements (data and code).
fn without_scripts(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("<script") {
        out.push_str(&rest[..i]);
        let end = rest[i..].find("</script>").map_or(rest.len(), |e| i + e + "</script>".len());
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

#[test]
fn findings_read_as_mathematics() {
    let files = bundle::render(report(), false).unwrap();
    let md = file(&files, "report.md");
    let html = without_scripts(file(&files, "report.html"));
    // No debug formatting of vectors or strings, no ASCII formulas.
    for bad in ["[\"", "\"]", "[[1", "[w, ", "sqrt(", "^2", "+-", " deg ", " deg)", " deg,", "->", "2*z3", "`2*"] {
        assert!(!md.contains(bad), "report.md contains `{bad}`");
        assert!(!html.contains(bad), "report.html contains `{bad}`");
    }
    assert!(!html.contains("<code>"), "formulas in report.html are MathML, not code");
    // Per-plane and per-motion results are tables; formulas in findings are MathML.
    assert!(md.contains("| plane | quadrant | coincidence |"), "C18's table");
    assert!(md.contains("| motion | bisected pairs |"), "C05's table");
    assert!(html.contains("<p class=\"detail\">The vertices that meet on the Eq. (5) conic"));
    assert!(html.contains("<table class=\"detail\">"));
    assert!(md.contains("w² − 3z²"), "C03's prime ideals in Unicode");
    assert!(html.contains("<math display=\"inline\">"), "inline formulas as MathML");
    for m in html
        .match_indices("<math display=\"inline\">")
        .map(|(i, _)| &html[i..i + html[i..].find("</math>").unwrap() + 7])
    {
        well_formed(m).unwrap_or_else(|e| panic!("{e}: {m}"));
    }
    // Captions follow the verdicts: C18 is decided.
    assert!(!md.contains("not yet verified") && !html.contains("not yet verified"));
}

#[test]
fn view_data_covers_every_motion_and_pose() {
    let v = tetrapair::report::view::view_data().unwrap();
    let ids: Vec<&str> = v.motions.iter().map(|m| m.id.as_str()).collect();
    for id in ["typeI-xy", "typeI-yz", "typeI-zx", "type1-z", "type2-110", "type3-111", "type1-cbp-z", "type2-cbp-x"] {
        assert!(ids.contains(&id), "{id} in {ids:?}");
    }
    for m in &v.motions {
        assert_eq!(m.samples.len(), tetrapair::report::view::SAMPLES + 1, "{}", m.id);
        let (first, last) = (&m.samples[0], m.samples.last().unwrap());
        assert!(first.pose.name.is_some(), "{} starts at a named pose", m.id);
        // Every motion ends where two frames meet: a named pose or a vertex coincidence.
        assert!(last.pose.name.is_some() || !last.pose.coincident.is_empty(), "{} ends at a singular pose", m.id);
    }
    let end = |id: &str| v.motions.iter().find(|m| m.id == id).unwrap().samples.last().unwrap().pose.clone();
    assert_eq!(end("type1-z").name.as_deref(), Some("CP z+90"));
    assert_eq!(end("type2-110").name.as_deref(), Some("TV (1,1,0)"));
    assert_eq!(end("type3-111").name.as_deref(), Some("TF (1,1,1)"));
    assert_eq!(end("type1-cbp-z").name.as_deref(), Some("CP z+90"));
    assert_eq!(end("typeI-xy").coincident.len(), 1, "type I ends where one vertex pair meets (Eq. (5))");
    assert_eq!(
        v.motions.iter().find(|m| m.id == "type1-cbp-z").unwrap().samples[0].pose.name.as_deref(),
        Some("CBP z")
    );
    assert_eq!(v.poses.len(), report().data.topology().unwrap().nodes.len(), "a button per node of the topology");
}
