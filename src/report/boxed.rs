//! The report of a box (`tetrapair report --box "A, B, C" --out DIR`,
//! issue #12 §5), and of any mechanism (`report --mechanism FILE`, issue
//! #23 item 5: the same sections but the comparison with the cube, and a
//! table of the frames' vertices): `report.md`, `report.json` and a self-contained
//! `report.html` with the box's components and their proofs, the derived
//! translations (text, and LaTeX rendered as MathML in the HTML), the
//! catalog of singular poses with the physical ranges from BP
//! ([`crate::mechanism::boxed::poses`]), and a comparison with the
//! paper's cube (the same pipeline on the box 2 × 2 × 2).
//!
//! Canonical form: every byte is a function of the box (no timings);
//! components in the analysis' order, poses in the catalog's order, the
//! comparison in the order of the box's catalog, then the cube's poses
//! the box lacks.

use super::math::{count_word, markdown_inline, unicode};
use super::mathml::to_mathml;
use super::svg::boxed::box_figures;
use super::svg::{escape, Figure};
use crate::error::Result;
use crate::field::RationalField;
use crate::mechanism::boxed::physical::{self, PhysicalSearch};
use crate::mechanism::boxed::poses::{box_catalog, BoxCatalog, BoxPose};
use crate::mechanism::boxed::proofs::Method;
use crate::mechanism::boxed::{BoxAnalysis, Size};
use crate::mechanism::manifold::sampling::float_terms;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One component of the box, for the report.
#[derive(Clone, Debug, Serialize)]
pub struct ComponentRow {
    /// Its name.
    pub name: String,
    /// Generators of its rotation prime.
    pub rotations: Vec<String>,
    /// Dimension of its rotations.
    pub rotation_dimension: usize,
    /// Dimension of the translations at a generic rotation.
    pub translation_dimension: usize,
    /// Generic rank of A.
    pub rank: usize,
    /// Whether it has a real point.
    pub real: bool,
    /// Whether it passes through BP.
    pub through_bp: bool,
    /// The quaternion of a rational chart (`q = (w, x, y, 0)`).
    pub quaternion: Option<String>,
    /// The translation, engine text (`b = (…) / (…)`): the least degree
    /// form modulo the prime where there is one ([`crate::mechanism::boxed::BoxComponent::least`]),
    /// else the derived one.
    pub translation: String,
    /// The same in LaTeX.
    pub translation_latex: String,
    /// Where `translation` is the least degree form: its degree.
    pub least_degree: Option<u32>,
    /// For a single rotation: its axis and angle, and its translations as
    /// point + span ([`crate::mechanism::boxed::single`]).
    pub single_rotation: Option<(String, String)>,
    /// Where `translation` is the least degree form: the derivation's
    /// Cramer quotient it replaces, engine text.
    pub cramer_translation: Option<String>,
    /// How it is proved: `identity` or `normal form`.
    pub method: &'static str,
    /// The number of conditions its proof reduces (twelve for six pairs).
    #[serde(skip)]
    pub residual_count: usize,
    /// The proof's verdict (computed by [`crate::proof::decide`]).
    pub verdict: String,
    /// For a component not through BP with a unique translation: the
    /// floating-point search for physical poses on it
    /// ([`physical::search`]; a search, never a proof).
    pub physical_search: Option<PhysicalSearch>,
}

/// One row of the comparison with the cube.
#[derive(Clone, Debug, Serialize)]
pub struct ComparisonRow {
    /// The pose: `BP`, a half-turn, or a range end's axis `(0,0,1)`.
    pub pose: String,
    /// On the box: θ and what meets, or `—`.
    #[serde(rename = "box")]
    pub box_: String,
    /// On the cube: θ and what meets, or `—`.
    pub cube: String,
}

/// The frames of a mechanism that is not a box, for its report (issue #23
/// item 5).
#[derive(Clone, Debug, Serialize)]
pub struct MechanismRow {
    /// Its name (the file's `name`, else its path; the flag's text).
    pub name: String,
    /// P's vertices P1…Pn (fixed), exact.
    pub p: Vec<[String; 3]>,
    /// Q's vertices Q1…Qm at the start pose, exact.
    pub q: Vec<[String; 3]>,
    /// The paired edges `PrPs|QtQu`.
    pub pairs: Vec<String>,
}

impl MechanismRow {
    /// The row of the mechanism `m` named `name`.
    pub fn of(name: &str, m: &crate::mechanism::Mechanism) -> MechanismRow {
        let pt = |v: &crate::mechanism::linkage::RatPoint| -> [String; 3] { std::array::from_fn(|c| v[c].to_string()) };
        MechanismRow {
            name: name.to_string(),
            p: (1..=m.p_count()).map(|i| pt(m.p(i))).collect(),
            q: (1..=m.q_count()).map(|i| pt(m.q(i))).collect(),
            pairs: m.edge_pairs().iter().map(|e| e.name()).collect(),
        }
    }
}

/// Everything the box report shows (and the report of any mechanism:
/// `box` empty and `mechanism` set, no comparison with the cube).
#[derive(Clone, Debug, Serialize)]
pub struct BoxReport {
    /// The box's edge lengths (empty for a mechanism that is not a box).
    #[serde(rename = "box", skip_serializing_if = "Vec::is_empty")]
    pub box_: Vec<String>,
    /// The mechanism, when it is not a box.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mechanism: Option<MechanismRow>,
    /// The verdict on the whole box (every component proved, minors and
    /// primes certified).
    pub verdict: String,
    /// Whether the factorisations of the minors are certified.
    pub minors_certified: bool,
    /// Whether every prime is certified.
    pub primes_certified: bool,
    /// The components.
    pub components: Vec<ComponentRow>,
    /// The catalog of singular poses with the ranges from BP.
    pub catalog: BoxCatalog,
    /// Components of the cube the box lacks (a box only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub components_only_on_cube: Option<Vec<String>>,
    /// The box's components the cube lacks (a box only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub components_only_on_box: Option<Vec<String>>,
    /// The singular poses compared with the cube's (a box only: the
    /// comparison is by axis, which a mechanism in another placement does
    /// not share).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub comparison: Option<Vec<ComparisonRow>>,
    /// The figures (in the JSON as file names and captions).
    #[serde(skip)]
    pub figures: Vec<Figure>,
    /// The data of the interactive 3D view of report.html
    /// ([`super::box_view`]; rounded, display only).
    #[serde(skip)]
    pub view: super::view::ViewData,
}

/// Starts of the physical-pose search on each component not through BP.
const PHYSICAL_STARTS: usize = 2000;
/// Its seed.
const PHYSICAL_SEED: u64 = 20261217;

/// The floating-point search for physical poses on `c` (the component of
/// the case analysis `piece`), for a component not through BP with a
/// unique translation.
fn physical_of<Q: RationalField>(
    an: &BoxAnalysis<Q>,
    c: &crate::mechanism::boxed::BoxComponent<Q>,
    piece: &crate::mechanism::manifold::strata::StratumComponent<Q::Elem>,
) -> Option<PhysicalSearch> {
    if c.through_bp || c.translation_dimension != 0 {
        return None;
    }
    let r = &an.model.ring;
    let k = r.coeff();
    let gens: Vec<physical::FloatPoly> = piece.piece.prime.basis.iter().map(|g| float_terms(r, g)).collect();
    // A numeric box (a symbolic one has no report), or any mechanism.
    let frames = match an.spec.as_ref() {
        Some(spec) => {
            let half: Vec<f64> = spec
                .sizes()
                .iter()
                .map(|s| match s {
                    Size::Number(x) => Some(k.to_f64(&k.from_rational(x)) / 2.0),
                    Size::Name(_) => None,
                })
                .collect::<Option<_>>()?;
            physical::FloatFrames::of_box([half[0], half[1], half[2]])
        }
        None => physical::FloatFrames::of_mechanism(&an.mechanism),
    };
    Some(physical::search(&frames, &gens, PHYSICAL_STARTS, PHYSICAL_SEED))
}

fn component_rows<Q: RationalField>(an: &BoxAnalysis<Q>) -> Vec<ComponentRow> {
    an.components
        .iter()
        .zip(&an.analysis.cases.components)
        .map(|(c, piece)| ComponentRow {
            name: c.name.clone(),
            rotations: c.rotations.clone(),
            rotation_dimension: c.rotation_dimension,
            translation_dimension: c.translation_dimension,
            rank: c.rank,
            real: c.real,
            through_bp: c.through_bp,
            quaternion: (c.proof.method == Method::Identity).then(|| c.proof.quaternion_text()),
            translation: c.least.as_ref().map_or_else(|| c.proof.translation_text(), |l| l.text()),
            translation_latex: c.least.as_ref().map_or_else(|| c.proof.translation_latex(), |l| l.latex()),
            least_degree: c.least.as_ref().map(|l| l.degree),
            cramer_translation: c.least.as_ref().map(|_| c.proof.translation_text()),
            single_rotation: c.single.as_ref().map(|s| (s.rotation_text(), s.translation_text())),
            method: match c.proof.method {
                Method::Identity => "identity",
                Method::NormalForm => "normal form",
            },
            residual_count: c.proof.residuals.len(),
            verdict: crate::proof::decide(Some(c.proved()), false).verdict().to_string(),
            physical_search: physical_of(an, c, piece),
        })
        .collect()
}

/// The comparison key of a pose: its axis for a range end, else its name.
fn key(p: &BoxPose) -> String {
    match &p.axis {
        Some(a) if p.class == "range end" => format!("({})", a.join(",")),
        _ => p.name.clone(),
    }
}

fn pose_summary(p: &BoxPose) -> String {
    let meets = if p.coincident.is_empty() { String::new() } else { format!(" ({})", p.coincident.join(", ")) };
    match (p.class, p.theta_deg) {
        ("range end", Some(t)) => format!("θ = {t:.6}°, {}{meets}", p.kind),
        _ => format!(
            "{}{meets}",
            match p.physical {
                Some(true) => "physical",
                Some(false) => "not physical",
                None => "not built exactly",
            }
        ),
    }
}

/// Build the report of the box `an`, compared with `cube` (the same
/// pipeline on the box 2 × 2 × 2).
pub fn build<Q: RationalField>(an: &BoxAnalysis<Q>, cube: &BoxAnalysis<Q>) -> Result<BoxReport> {
    let catalog = box_catalog(an)?;
    let cube_catalog = box_catalog(cube)?;
    let names = |a: &BoxAnalysis<Q>| a.components.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
    let (mine, theirs) = (names(an), names(cube));
    let mut comparison = Vec::new();
    for p in &catalog.poses {
        let k = key(p);
        let other = cube_catalog.poses.iter().find(|c| key(c) == k).map_or("—".to_string(), pose_summary);
        comparison.push(ComparisonRow { pose: k, box_: pose_summary(p), cube: other });
    }
    for c in &cube_catalog.poses {
        let k = key(c);
        if !catalog.poses.iter().any(|p| key(p) == k) {
            comparison.push(ComparisonRow { pose: k, box_: "—".into(), cube: pose_summary(c) });
        }
    }
    let mut r = assemble(an, catalog)?;
    r.box_ = an.box_spec("the report")?.texts();
    r.components_only_on_cube = Some(theirs.iter().filter(|n| !mine.contains(n)).cloned().collect());
    r.components_only_on_box = Some(mine.iter().filter(|n| !theirs.contains(n)).cloned().collect());
    r.comparison = Some(comparison);
    Ok(r)
}

/// Build the report of the mechanism `an` (any two frames, issue #23
/// item 5; [`crate::mechanism::boxed::analyse_mechanism`]) named `name`:
/// its components and proofs, derived translations, the catalog of
/// singular poses with the ranges from BP, figures and the 3D view; no
/// comparison with the cube.
pub fn build_mechanism<Q: RationalField>(an: &BoxAnalysis<Q>, name: &str) -> Result<BoxReport> {
    let catalog = box_catalog(an)?;
    let mut r = assemble(an, catalog)?;
    r.mechanism = Some(MechanismRow::of(name, &an.mechanism));
    Ok(r)
}

/// What the box's and the mechanism's reports share.
fn assemble<Q: RationalField>(an: &BoxAnalysis<Q>, catalog: BoxCatalog) -> Result<BoxReport> {
    let proved = an.proved();
    let figures = box_figures(an, &catalog)?;
    let view = super::box_view::box_view(an, &catalog)?;
    Ok(BoxReport {
        box_: Vec::new(),
        mechanism: None,
        verdict: crate::proof::decide(proved.then_some(true), false).verdict().to_string(),
        minors_certified: an.analysis.minors.certified(),
        primes_certified: an.primes_certified()?,
        components: component_rows(an),
        catalog,
        components_only_on_cube: None,
        components_only_on_box: None,
        comparison: None,
        figures,
        view,
    })
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// The formula part of `b = (…) / (…)` in Unicode.
fn formula(text: &str) -> String {
    match text.strip_prefix("b = ") {
        Some(rest) => format!("b = {}", unicode(rest)),
        None => unicode(text),
    }
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// The title: `the box 2 × 3 × 4` or `the mechanism NAME`.
fn title(r: &BoxReport) -> String {
    match &r.mechanism {
        Some(m) => format!("the mechanism {}", m.name),
        None => format!("the box {}", r.box_.join(" × ")),
    }
}

/// The number of pairs in words (`six` for a box).
fn pairs_word(r: &BoxReport) -> String {
    count_word(r.mechanism.as_ref().map_or(6, |m| m.pairs.len()))
}

/// The Markdown report.
pub fn markdown(r: &BoxReport) -> String {
    let mut o = String::new();
    let dims = r.box_.join(" × ");
    let _ = writeln!(o, "# tetrapair: {}\n", title(r));
    let summary = format!(
        "Verdict: **{}** ({} components; minors certified: {}, primes certified: {}).",
        r.verdict,
        r.components.len(),
        yes(r.minors_certified),
        yes(r.primes_certified)
    );
    match &r.mechanism {
        None => {
            let _ = writeln!(
                o,
                "Two congruent tetrahedra on the face diagonals of the box {dims} (the generalisation of Makai and \
                 Tarnai, arXiv 1807.01548; the paper's cube is 2 × 2 × 2). {summary}\n"
            );
        }
        Some(m) => {
            let _ = writeln!(
                o,
                "Two rigid frames: P ({} vertices, fixed) and Q ({} vertices, moved by a rotation and a translation), \
                 with {} pairs of edges kept coplanar ({}). The same case analysis over Q as the cube's and the \
                 box's; no comparison with the cube (a box's report pairs its poses with the cube's by rotation \
                 axis, which only a box in the cube's placement shares). {summary}\n",
                m.p.len(),
                m.q.len(),
                count_word(m.pairs.len()),
                m.pairs.join(", ")
            );
            o.push_str("| vertex | x | y | z |\n|---|---|---|---|\n");
            for (frame, pts) in [("P", &m.p), ("Q", &m.q)] {
                for (i, v) in pts.iter().enumerate() {
                    let _ = writeln!(o, "| {frame}{} | {} | {} | {} |", i + 1, v[0], v[1], v[2]);
                }
            }
            o.push('\n');
        }
    }
    o.push_str("## Components\n\n");
    o.push_str("| component | rotations | dim (rot + transl) | rank A | real | through BP | proof |\n");
    o.push_str("|---|---|---|---|---|---|---|\n");
    for c in &r.components {
        let rots: Vec<String> = c.rotations.iter().map(|g| unicode(g)).collect();
        let _ = writeln!(
            o,
            "| {} | {} | {} + {} | {} | {} | {} | {} ({}) |",
            cell(&c.name),
            cell(&rots.join(", ")),
            c.rotation_dimension,
            c.translation_dimension,
            c.rank,
            yes(c.real),
            yes(c.through_bp),
            c.verdict,
            c.method
        );
    }
    let off: Vec<&ComponentRow> = r.components.iter().filter(|c| c.physical_search.is_some()).collect();
    if !off.is_empty() {
        o.push_str("\n## Components not through BP: physical poses\n\n");
        let _ = writeln!(o, "A pose is physical when each pair of edges meets inside both segments (as in C18). **Floating point (nalgebra), a search, not a proof:** seeded rotations projected onto the component by Gauss–Newton, the translation by least squares; the margin is the smallest of λ, 1 − λ, μ, 1 − μ over the {} pairs (≥ 0: physical).\n", pairs_word(r));
        for c in off {
            let s = c.physical_search.as_ref().expect("filtered");
            let _ = writeln!(o, "- {}: {}", markdown_inline(&c.name), s.text());
        }
    }
    o.push_str("\n## Derived translations\n\n");
    for c in &r.components {
        let _ = writeln!(o, "**{}**", markdown_inline(&c.name));
        let n = count_word(c.residual_count);
        let how = match c.method {
            "identity" => format!("all {n} residual numerators are the zero polynomial"),
            _ => format!("all {n} residual numerators reduce to zero modulo the rotation ideal"),
        };
        match &c.quaternion {
            Some(q) => {
                let q = q.strip_prefix("q = ").unwrap_or(q);
                let _ = writeln!(o, "\nq = {}, {} ({how}).\n", unicode(q), formula(&c.translation));
            }
            None => match c.least_degree {
                Some(d) => {
                    let _ = writeln!(
                        o,
                        "\n{} modulo the rotation ideal: the form of least degree ({d} in q), found by linear algebra on the residues modulo the prime and checked there ({how}, the denominator does not; the derivation's Cramer quotient is in the JSON).\n",
                        formula(&c.translation)
                    );
                }
                None => {
                    let _ = writeln!(o, "\n{} modulo the rotation ideal ({how}).\n", formula(&c.translation));
                }
            },
        }
        let _ = writeln!(o, "$$\n{}\n$$\n", c.translation_latex);
        if let Some((rot, tr)) = &c.single_rotation {
            let _ = writeln!(o, "A single rotation: {}; translations {} (checked: the {n} residual numerators are the zero polynomial in the span's parameters).\n", unicode(rot), formula(tr));
        }
    }
    o.push_str("## Singular poses and ranges from BP\n\n");
    o.push_str("| pose | class | on | θ | tan(θ/2) | coincident | at a segment end | physical |\n");
    o.push_str("|---|---|---|---|---|---|---|---|\n");
    for p in &r.catalog.poses {
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            cell(&p.name),
            p.class,
            cell(&p.component),
            p.theta_deg.map_or("—".to_string(), |t| format!("{t:.6}°")),
            p.tan_half.as_deref().map_or("—".to_string(), |t| cell(&unicode(t))),
            if p.coincident.is_empty() { "none".to_string() } else { p.coincident.join(", ") },
            if p.at_endpoint.is_empty() { "none".to_string() } else { cell(&p.at_endpoint.join(", ")) },
            p.physical.map_or("—", yes)
        );
    }
    if !r.catalog.not_fixed_axis.is_empty() {
        let _ = writeln!(o, "\nComponents through BP not about fixed axes: {}.", r.catalog.not_fixed_axis.join(", "));
    }
    if let (Some(cube), Some(own), Some(comparison)) =
        (&r.components_only_on_cube, &r.components_only_on_box, &r.comparison)
    {
        o.push_str("\n## Compared with the cube\n\n");
        let list = |v: &[String]| if v.is_empty() { "none".to_string() } else { v.join(", ") };
        let _ = writeln!(o, "Components of the cube the box lacks: {}.\n", list(cube));
        let _ = writeln!(o, "Components of the box the cube lacks: {}.\n", list(own));
        let _ = writeln!(o, "| pose | box {dims} | cube 2 × 2 × 2 |\n|---|---|---|");
        for c in comparison {
            let _ = writeln!(o, "| {} | {} | {} |", cell(&c.pose), cell(&c.box_), cell(&c.cube));
        }
    }
    o.push_str("\n## Figures\n");
    for f in &r.figures {
        let _ = writeln!(o, "\n![{}](figures/{})\n\n*{}*", f.name, f.name, f.caption);
    }
    o
}

/// The JSON report.
pub fn json(r: &BoxReport) -> String {
    let mut v = serde_json::to_value(r).expect("plain data serializes");
    for p in v["catalog"]["poses"].as_array_mut().expect("an array") {
        if let Some(t) = p["theta_deg"].as_f64() {
            p["theta_deg"] = serde_json::json!((t * 1e6).round() / 1e6);
        }
    }
    v["figures"] = r
        .figures
        .iter()
        .map(|f| serde_json::json!({"file": format!("figures/{}", f.name), "caption": f.caption}))
        .collect();
    serde_json::to_string_pretty(&v).expect("a JSON value serializes") + "\n"
}

/// The page's style: long formulas scroll inside their own box and long
/// table cells wrap, so the page itself never scrolls sideways.
const STYLE: &str = "body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}\
table{border-collapse:collapse;max-width:100%}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left;\
overflow-wrap:anywhere}.formula{margin:.5em 0 1em;max-width:100%;overflow-x:auto}svg{max-width:100%;height:auto}";

/// The HTML report (self-contained; formulas as MathML).
pub fn html(r: &BoxReport) -> String {
    let mut o = String::new();
    let dims = r.box_.join(" × ");
    o.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    let _ = writeln!(
        o,
        "<title>tetrapair: {}</title>\n<style>{STYLE}{}</style>\n{}</head>\n<body>",
        escape(&title(r)),
        super::html::VIEW_STYLE,
        super::html::ERROR_HOOK.trim_end()
    );
    let _ = writeln!(o, "<h1>tetrapair: {}</h1>", escape(&title(r)));
    if let Some(m) = &r.mechanism {
        let _ = writeln!(
            o,
            "<p>Two rigid frames: P ({} vertices, fixed) and Q ({} vertices, moved), with {} pairs of edges kept coplanar ({}); no comparison with the cube.</p>",
            m.p.len(),
            m.q.len(),
            count_word(m.pairs.len()),
            escape(&m.pairs.join(", "))
        );
        o.push_str("<table>\n<tr><th>vertex</th><th>x</th><th>y</th><th>z</th></tr>\n");
        for (frame, pts) in [("P", &m.p), ("Q", &m.q)] {
            for (i, v) in pts.iter().enumerate() {
                let _ = writeln!(
                    o,
                    "<tr><td>{frame}{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                    i + 1,
                    escape(&v[0]),
                    escape(&v[1]),
                    escape(&v[2])
                );
            }
        }
        o.push_str("</table>\n");
    }
    let _ = writeln!(
        o,
        "<p>Verdict: <strong>{}</strong> ({} components; minors certified: {}, primes certified: {}).</p>",
        escape(&r.verdict),
        r.components.len(),
        yes(r.minors_certified),
        yes(r.primes_certified)
    );
    o.push_str("<h2>Components</h2>\n<table>\n<tr><th>component</th><th>rotations</th><th>dim</th><th>rank A</th><th>real</th><th>through BP</th><th>proof</th></tr>\n");
    for c in &r.components {
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{} + {}</td><td>{}</td><td>{}</td><td>{}</td><td>{} ({})</td></tr>",
            escape(&c.name),
            escape(&c.rotations.iter().map(|g| unicode(g)).collect::<Vec<_>>().join(", ")),
            c.rotation_dimension,
            c.translation_dimension,
            c.rank,
            yes(c.real),
            yes(c.through_bp),
            escape(&c.verdict),
            c.method
        );
    }
    o.push_str("</table>\n");
    let off: Vec<&ComponentRow> = r.components.iter().filter(|c| c.physical_search.is_some()).collect();
    if !off.is_empty() {
        o.push_str("<h2>Components not through BP: physical poses</h2>\n<p>A pose is physical when each pair of edges meets inside both segments (as in C18). <strong>Floating point (nalgebra), a search, not a proof.</strong></p>\n<ul>\n");
        for c in off {
            let s = c.physical_search.as_ref().expect("filtered");
            let _ = writeln!(o, "<li>{}: {}</li>", escape(&c.name), escape(&s.text()));
        }
        o.push_str("</ul>\n");
    }
    o.push_str("<h2>Derived translations</h2>\n");
    for c in &r.components {
        let _ = writeln!(
            o,
            "<div class=\"formula\"><strong>{}</strong>\n{}</div>",
            escape(&c.name),
            to_mathml(&c.translation_latex)
        );
        if let Some((rot, tr)) = &c.single_rotation {
            let _ = writeln!(o, "<p>A single rotation: {}; translations {}.</p>", escape(rot), escape(tr));
        }
    }
    o.push_str("<h2>Singular poses and ranges from BP</h2>\n<table>\n<tr><th>pose</th><th>class</th><th>on</th><th>θ</th><th>tan(θ/2)</th><th>coincident</th><th>physical</th></tr>\n");
    for p in &r.catalog.poses {
        let _ = writeln!(
            o,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&p.name),
            p.class,
            escape(&p.component),
            p.theta_deg.map_or("—".to_string(), |t| format!("{t:.6}°")),
            escape(&p.tan_half.as_deref().map_or("—".to_string(), unicode)),
            escape(&p.coincident.join(", ")),
            p.physical.map_or("—", yes)
        );
    }
    o.push_str("</table>\n");
    if let Some(comparison) = &r.comparison {
        o.push_str("<h2>Compared with the cube</h2>\n<table>\n");
        let _ = writeln!(o, "<tr><th>pose</th><th>box {}</th><th>cube 2 × 2 × 2</th></tr>", escape(&dims));
        for c in comparison {
            let _ = writeln!(
                o,
                "<tr><td>{}</td><td>{}</td><td>{}</td></tr>",
                escape(&c.pose),
                escape(&c.box_),
                escape(&c.cube)
            );
        }
        o.push_str("</table>\n");
    }
    super::html::view_markup(
        &mut o,
        &r.view,
        "<p>P (grey, fixed) and Q (red) in 3D: drag to rotate (mouse or touch). A slider per range from BP moves Q \
         along the proved motion about the range's axis, the vertices computed exactly at rational τ (τ_end·i/60 \
         rounded to 10⁻⁶) and rounded for display; its last sample is the end so rounded, named with the exact \
         end's coincidences. A slider per real branch of a curve of rotations not through BP is <strong>floating \
         point</strong> (traced numerically, display only). Gold rings: coincident vertices Q′ᵢ = Pⱼ; dashed purple: \
         the line of translations of a single rotation; each pair's two edges carry one colour in their middle \
         (hover a pair below to highlight it). A pose button sets its slider to the pose (the others to their \
         start).</p>\n",
    );
    o.push_str("<h2>Figures</h2>\n");
    for f in &r.figures {
        let _ = writeln!(o, "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>", f.inline(), escape(&f.caption));
    }
    let json = serde_json::to_string(&r.view).expect("view data serializes").replace('<', "\\u003c");
    let _ = writeln!(o, "<script type=\"application/json\" id=\"view-data\">{json}</script>");
    let _ = writeln!(o, "<script>\n{}</script>", super::html::VIEW_JS);
    o.push_str("</body>\n</html>\n");
    o
}

/// Every file of the box report: (relative path, contents).
pub fn render(r: &BoxReport) -> Vec<(String, String)> {
    let mut files = vec![
        ("report.md".to_string(), markdown(r)),
        ("report.json".to_string(), json(r)),
        ("report.html".to_string(), html(r)),
    ];
    files.extend(r.figures.iter().map(|f| (format!("figures/{}", f.name), f.svg.clone())));
    files
}

/// Write the box report under `dir` (created if missing), all or nothing
/// ([`super::files::write_all`]: no file is left half written); the paths
/// written.
pub fn write(r: &BoxReport, dir: &Path) -> Result<Vec<PathBuf>> {
    super::files::write_all(dir, &render(r))
}
