//! `report.html`: one self-contained page (no network at view time: no
//! external CSS, scripts, fonts or images) with the verdict table, the
//! claims, the derived formulas as MathML, the errata table and the figures
//! inline as SVG.
//!
//! Canonical form: the same sections and order as [`super::markdown`];
//! every text escaped; figures inlined without their XML declaration and
//! namespace attribute, so the page contains no URL at all.

use super::errata::Entry;
use super::markdown::summary;
use super::mathml::to_mathml;
use super::svg::{escape, Figure};
use crate::proof::{all_claims, VerifyReport};
use std::fmt::Write;

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 6px;vertical-align:top;\
font-size:13px}th{background:#eee}.proved{color:#1a7f37;font-weight:bold}.corrected{color:#b35900;\
font-weight:bold}.refuted{color:#c0392b;font-weight:bold}.open{color:#777}blockquote{color:#555;\
border-left:3px solid #ccc;margin:0.5em 0;padding-left:1em}code{font-size:12px}figure{margin:1.5em 0}\
figcaption{font-style:italic;font-size:13px}.formula{margin:0.8em 0}";

/// The whole page. `timings` adds the seconds column.
pub fn render(r: &VerifyReport, errata: &[Entry], figures: &[Figure], timings: bool) -> String {
    let claims = all_claims();
    let mut o = String::new();
    o.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    o.push_str("<title>tetrapair: verification report</title>\n");
    let _ = writeln!(o, "<style>{STYLE}</style>\n</head>\n<body>");
    o.push_str("<h1>tetrapair: verification report</h1>\n");
    o.push_str(
        "<p>Exact verification of P. J. Zsombor-Murray and A. Hyder, “An equilateral tetrahedral mechanism”, \
         Robotics and Autonomous Systems 9 (1992) 227–236. Every verdict is computed; <em>open</em> means not \
         yet decided.</p>\n",
    );
    o.push_str("<h2 id=\"verdicts\">Verdicts</h2>\n<table>\n<tr><th>claim</th><th>verdict</th><th>method</th><th>exact/numeric</th>");
    if timings {
        o.push_str("<th>seconds</th>");
    }
    o.push_str("</tr>\n");
    for c in &r.claims {
        let _ = write!(
            o,
            "<tr><td><a href=\"#{id}\">{id}</a></td><td class=\"{v}\">{v}</td><td>{}</td><td>{}</td>",
            escape(c.method()),
            c.exactness(),
            id = escape(c.id()),
            v = c.verdict()
        );
        if timings {
            let _ = write!(o, "<td>{:.4}</td>", c.seconds());
        }
        o.push_str("</tr>\n");
    }
    let _ = writeln!(o, "</table>\n<p>{}</p>", escape(&summary(r)));
    o.push_str("<h2>Claims</h2>\n");
    for c in &r.claims {
        let claim = claims.iter().find(|x| x.id == c.id());
        let section = claim.map_or(String::new(), |x| format!(" [§{}]", escape(&x.section)));
        let _ = writeln!(
            o,
            "<h3 id=\"{id}\">{id}{section}: <span class=\"{v}\">{v}</span></h3>",
            id = escape(c.id()),
            v = c.verdict()
        );
        if let Some(x) = claim {
            let _ = writeln!(o, "<blockquote>{}</blockquote>", escape(&x.statement));
        }
        let _ = writeln!(o, "<p><strong>Finding.</strong> {}</p>", escape(c.finding()));
        let checked = c.obligations().iter().filter(|x| x.checked()).count();
        let _ =
            writeln!(o, "<p>Obligations: {checked} of {} checked ({}).</p>", c.obligations().len(), escape(c.method()));
        for ob in c.obligations().iter().filter(|x| !x.checked()) {
            let _ = writeln!(o, "<p class=\"refuted\">FAILED: {}</p>", escape(ob.statement()));
        }
    }
    o.push_str("<h2>Derived formulas</h2>\n");
    for f in &r.formulas {
        let _ = writeln!(
            o,
            "<div class=\"formula\"><strong>{}</strong>\n{}\n<code>{}</code></div>",
            escape(&f.name),
            to_mathml(&f.latex),
            escape(&f.text)
        );
    }
    o.push_str("<h2>Errata</h2>\n<p>Each equation of the paper as printed or read (EQUATIONS.md), beside what the toolkit derived and the verdict of the claim covering it.</p>\n");
    o.push_str("<table>\n<tr><th>equation</th><th>reading</th><th>printed / read form</th><th>derived</th><th>claim</th><th>verdict</th></tr>\n");
    for e in errata {
        let labels: Vec<String> = e.labels.iter().map(|l| format!("({l})")).collect();
        let derived = if e.derived.is_empty() {
            "—".to_string()
        } else {
            e.derived.iter().map(|d| format!("<code>{}</code>", escape(d))).collect::<Vec<_>>().join("<br>")
        };
        let verdicts: Vec<String> = e.verdicts.iter().map(|v| format!("<span class=\"{v}\">{v}</span>")).collect();
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{derived}</td><td>{}</td><td>{}<br>{}</td></tr>",
            escape(&labels.join(" ")),
            e.reading.as_str(),
            escape(&e.printed),
            escape(&e.claims.join(", ")),
            verdicts.join(", "),
            escape(&e.note)
        );
    }
    o.push_str("</table>\n<h2>Figures</h2>\n");
    for f in figures {
        let _ = writeln!(
            o,
            "<figure id=\"{}\">\n{}\n<figcaption>{}</figcaption>\n</figure>",
            escape(&f.name),
            f.inline().trim_end(),
            escape(&f.caption)
        );
    }
    o.push_str("</body>\n</html>\n");
    o
}
