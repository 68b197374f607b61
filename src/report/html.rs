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
use super::math::html_inline as hi;
use super::mathml::to_mathml;
use super::svg::{escape, Figure};
use super::view::ViewData;
use crate::proof::{all_claims, Block, VerifyReport};
use std::fmt::Write;

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 6px;vertical-align:top;\
font-size:13px}th{background:#eee}.proved{color:#1a7f37;font-weight:bold}.corrected{color:#b35900;\
font-weight:bold}.refuted{color:#c0392b;font-weight:bold}.open{color:#777}blockquote{color:#555;\
border-left:3px solid #ccc;margin:0.5em 0;padding-left:1em}code{font-size:12px}figure{margin:1.5em 0}\
figcaption{font-style:italic;font-size:13px}.formula{margin:0.8em 0;max-width:100%;overflow-x:auto}\
p.detail{font-style:italic;margin-bottom:0}svg{max-width:100%;height:auto}.wide{overflow-x:auto;max-width:100%}\
.wide svg{max-width:none}\
math[display=inline]{math-style:normal}math[display=inline] mfrac>*{font-size:inherit}";

/// The style of the interactive view (the cube's and a box's page): the
/// readout keeps a fixed basis beside the canvas, so its text never moves
/// it below; long texts wrap inside it.
pub(crate) const VIEW_STYLE: &str = "canvas{border:1px solid #bbb;touch-action:none;cursor:grab;max-width:100%}\
.view{display:flex;gap:1em;flex-wrap:wrap;align-items:flex-start}\
.readout{flex:1 1 18em;min-width:0;margin:0;overflow-wrap:anywhere}\
.readout dt{font-weight:bold;font-size:12px}.readout dd{margin:0 0 0.5em 0;font-size:13px}\
.sliders input{width:260px}.sliders td{overflow-wrap:anywhere}.sliders td:nth-child(3){min-width:16em}button{margin:2px;font-size:12px}\
.pairs span{display:inline-block;margin:2px 6px 2px 0;padding:1px 6px;border-left:6px solid;font-size:12px;cursor:default}\
.pairs span.hl{background:#eee}";

/// The six colours of the paired edges in the view (pair i of the data's
/// `pairs` takes colour i), shared by the legend and view.js.
pub(crate) const PAIR_COLOURS: [&str; 6] = ["#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b"];

/// The whole page. `timings` adds the seconds column.
pub fn render(r: &VerifyReport, errata: &[Entry], figures: &[Figure], view: &ViewData, timings: bool) -> String {
    let claims = all_claims();
    let mut o = String::new();
    o.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    o.push_str("<title>tetrapair: verification report</title>\n");
    let _ = writeln!(o, "<style>{STYLE}{VIEW_STYLE}</style>");
    // Errors of any later script are recorded for the browser test.
    o.push_str(ERROR_HOOK);
    o.push_str("</head>\n<body>\n");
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
            hi(c.method()),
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
    view_section(&mut o, view);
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
        let _ = writeln!(o, "<p><strong>Finding.</strong> {}</p>", hi(c.finding()));
        if !c.readings().is_empty() {
            o.push_str("<ul class=\"readings\">\n");
            for rd in c.readings() {
                let head = if rd.headline() { ", the headline verdict" } else { "" };
                let _ = write!(
                    o,
                    "<li><strong>Reading {}: <span class=\"{v}\">{v}</span></strong>{head}. {}",
                    escape(rd.name()),
                    hi(rd.finding()),
                    v = rd.verdict()
                );
                if let Some(w) = rd.witness() {
                    let point: Vec<String> = w.point.iter().map(|(n, v)| format!("{n} = {v}")).collect();
                    let _ = write!(o, "<br>Witness: at {}, {} = {}.", hi(&point.join(", ")), hi(&w.what), hi(&w.value));
                }
                o.push_str("</li>\n");
            }
            o.push_str("</ul>\n");
        }
        if !c.facts().is_empty() {
            o.push_str("<ul class=\"facts\">\n");
            for f in c.facts() {
                let _ = writeln!(o, "<li>Fact (not an obligation): {}: {}</li>", hi(f.statement()), hi(f.value()));
            }
            o.push_str("</ul>\n");
        }
        for b in c.details() {
            block(&mut o, b);
        }
        let checked = c.obligations().iter().filter(|x| x.checked()).count();
        let _ = writeln!(o, "<p>Obligations: {checked} of {} checked ({}).</p>", c.obligations().len(), hi(c.method()));
        for ob in c.obligations().iter().filter(|x| !x.checked()) {
            let _ = writeln!(o, "<p class=\"refuted\">FAILED: {}</p>", hi(ob.statement()));
        }
    }
    o.push_str("<h2>Derived formulas</h2>\n");
    for f in &r.formulas {
        let _ = writeln!(o, "<div class=\"formula\"><strong>{}</strong>\n{}</div>", hi(&f.name), to_mathml(&f.latex));
    }
    o.push_str("<h2>Errata</h2>\n<p>Each equation of the paper as printed or read (EQUATIONS.md), beside what the toolkit derived and its status: the verdict of the claim covering it, or the claim's verdict of this equation where it rules on each equation by itself.</p>\n");
    o.push_str("<table>\n<tr><th>equation</th><th>reading</th><th>printed / read form</th><th>derived</th><th>claim</th><th>verdict</th></tr>\n");
    for e in errata {
        let labels: Vec<String> = e.labels.iter().map(|l| format!("({l})")).collect();
        let derived = if e.derived.is_empty() {
            "—".to_string()
        } else {
            e.derived.iter().map(|d| hi(d)).collect::<Vec<_>>().join("<br>")
        };
        let mut verdicts: Vec<String> = Vec::new();
        for v in &e.status {
            let span = format!("<span class=\"{v}\">{v}</span>");
            if !verdicts.contains(&span) {
                verdicts.push(span);
            }
        }
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{derived}</td><td>{}</td><td>{}<br>{}</td></tr>",
            escape(&labels.join(" ")),
            e.reading.as_str(),
            escape(&e.printed),
            escape(&e.claims.join(", ")),
            verdicts.join(", "),
            hi(&e.note)
        );
    }
    o.push_str("</table>\n<h2>Figures</h2>\n");
    for f in figures {
        // The topology figure is wider than the page: shown at a readable
        // scale (node labels 9 × 1.15 ≈ 10.4 px) in a box that scrolls
        // sideways on its own, so the page does not.
        let svg = if f.name == "topology.svg" {
            format!("<div class=\"wide\">{}</div>", at_scale(f.inline().trim_end(), TOPOLOGY_SCALE))
        } else {
            f.inline().trim_end().to_string()
        };
        let _ = writeln!(
            o,
            "<figure id=\"{}\">\n{svg}\n<figcaption>{}</figcaption>\n</figure>",
            escape(&f.name),
            hi(&f.caption)
        );
    }
    let json = serde_json::to_string(view).expect("view data serializes").replace('<', "\\u003c");
    let _ = writeln!(o, "<script type=\"application/json\" id=\"view-data\">{json}</script>");
    let _ = writeln!(o, "<script>\n{}</script>", VIEW_JS);
    o.push_str("</body>\n</html>\n");
    o
}

/// A list or table of a finding, in HTML.
fn block(o: &mut String, b: &Block) {
    match b {
        Block::List { title, items } => {
            let _ = writeln!(o, "<p class=\"detail\">{}:</p>\n<ul>", hi(title));
            for i in items {
                let _ = writeln!(o, "<li>{}</li>", hi(i));
            }
            o.push_str("</ul>\n");
        }
        Block::Table { title, head, rows } => {
            let _ = writeln!(o, "<p class=\"detail\">{}:</p>\n<table class=\"detail\">", hi(title));
            let hs: Vec<String> = head.iter().map(|h| format!("<th>{}</th>", hi(h))).collect();
            let _ = writeln!(o, "<tr>{}</tr>", hs.concat());
            for r in rows {
                let cs: Vec<String> = r.iter().map(|c| format!("<td>{}</td>", hi(c))).collect();
                let _ = writeln!(o, "<tr>{}</tr>", cs.concat());
            }
            o.push_str("</table>\n");
        }
    }
}

/// The scale of the topology figure on the page (its node labels are 9
/// units high; at 1.15 they are above 10 px at 100 %).
pub const TOPOLOGY_SCALE: f64 = 1.15;

/// `svg` (an inline `<svg width="W" height="H" …>`) with its displayed
/// width and height multiplied by `scale` (the viewBox unchanged).
fn at_scale(svg: &str, scale: f64) -> String {
    let end = svg.find('>').unwrap_or(svg.len());
    let (head, rest) = svg.split_at(end);
    let mut head = head.to_string();
    for attr in ["width", "height"] {
        let key = format!(" {attr}=\"");
        if let Some(i) = head.find(&key) {
            let from = i + key.len();
            if let Some(len) = head[from..].find('"') {
                if let Ok(v) = head[from..from + len].parse::<f64>() {
                    head.replace_range(from..from + len, &super::svg::num(v * scale));
                }
            }
        }
    }
    head + rest
}

/// The page's own script: draws the view from the embedded data.
pub(crate) const VIEW_JS: &str = include_str!("view.js");

/// Records uncaught errors and `console.error` calls in `window.__errors`
/// (read by the browser test); first in `<head>`, so it sees every later
/// script.
pub(crate) const ERROR_HOOK: &str = "<script>window.__errors=[];window.addEventListener('error',function(e){window.__errors.push(String(e.message))});\
(function(){var o=console.error;console.error=function(){window.__errors.push(Array.prototype.join.call(arguments,' '));return o.apply(console,arguments)}})();</script>\n";

/// The interactive view: a canvas, the readout, a slider per motion and a
/// button per pose (the script attaches to them; without it the markup
/// still lists every motion and pose).
fn view_section(o: &mut String, view: &ViewData) {
    view_markup(
        o,
        view,
        "<p>P (grey, fixed) and Q (red) in 3D: drag to rotate (mouse or touch). Each slider moves Q along the exact \
         closed form of one motion from its origin to the end of its range; the poses were computed exactly (in \
         Q(√2, √3)) and rounded for display. Gold rings: coincident vertices Q′ᵢ = Pⱼ; black dots: the meeting points \
         of the six paired edges; each pair's two edges carry one colour in their middle (hover a pair below to \
         highlight it). A pose button sets its slider to the pose (the others to their start).</p>\n",
    );
}

/// The markup of an interactive view (the cube's or a box's): the title,
/// `intro`, the canvas with its readout, the legend of the paired edges,
/// a slider per motion and a button per pose.
pub(crate) fn view_markup(o: &mut String, view: &ViewData, intro: &str) {
    o.push_str("<h2 id=\"view\">The motions in 3D</h2>\n");
    o.push_str(intro);
    o.push_str("<div class=\"view\"><canvas id=\"view-canvas\" width=\"640\" height=\"480\" data-hash=\"\" data-pose=\"\"></canvas>\n");
    o.push_str("<dl class=\"readout\"><dt>motion</dt><dd id=\"view-motion\">—</dd><dt>parameter</dt><dd id=\"view-param\">—</dd>\
<dt>angle</dt><dd id=\"view-theta\">—</dd><dt>pose</dt><dd id=\"view-name\">—</dd><dt>coincident</dt><dd id=\"view-coincident\">—</dd></dl></div>\n");
    o.push_str("<p class=\"pairs\" id=\"view-pairs\">Paired edges: ");
    for (i, p) in view.pairs.iter().enumerate() {
        let _ = write!(
            o,
            "<span data-pair=\"{i}\" style=\"border-color:{}\">P{}P{} | Q{}′Q{}′</span>",
            PAIR_COLOURS[i % PAIR_COLOURS.len()],
            p[0],
            p[1],
            p[2],
            p[3]
        );
    }
    o.push_str("</p>\n<table class=\"sliders\">\n");
    for m in &view.motions {
        let last = m.samples.len().saturating_sub(1);
        let end = m.samples.last().and_then(|s| s.pose.name.clone()).unwrap_or_else(|| {
            let c: Vec<String> = m
                .samples
                .last()
                .map(|s| s.pose.coincident.iter().map(|c| format!("Q{}′ = P{}", c[0], c[1])).collect())
                .unwrap_or_default();
            if c.is_empty() {
                "—".to_string()
            } else {
                c.join(", ")
            }
        });
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td><input type=\"range\" id=\"slider-{id}\" data-motion=\"{id}\" min=\"0\" max=\"{last}\" step=\"1\" value=\"0\" aria-label=\"{}\"></td><td id=\"out-{id}\">{} = 0</td><td>end: {}</td></tr>",
            escape(&m.label),
            escape(&m.label),
            escape(&m.param),
            escape(&end),
            id = escape(&m.id),
        );
    }
    o.push_str("</table>\n<p class=\"poses\">Singular poses of the catalog:</p>\n<div class=\"poses\">");
    let mut class = "";
    for p in &view.poses {
        if p.class != class {
            if !class.is_empty() {
                o.push_str("<br>");
            }
            class = &p.class;
            let _ = write!(o, "<strong>{}</strong> ", escape(class));
        }
        let name = p.pose.name.as_deref().unwrap_or("");
        let _ = write!(o, "<button type=\"button\" data-pose=\"{n}\">{n}</button> ", n = escape(name));
    }
    o.push_str("</div>\n");
}
