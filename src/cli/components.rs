//! `tetrapair components [--box "A, B, C"]`: every component of the
//! configuration space of the box's mechanism (issue #12), with the
//! derived translation and its proof on each, as text or JSON. The default
//! box is the paper's cube 2 × 2 × 2. A box with names (`"a, b, c"`,
//! `"1, 1, c"`) is analysed by [`crate::mechanism::boxed::symbolic`]: over
//! the function field of its sizes, with derived special cases.

use super::{json_text, Format, Output};
use crate::field::{QMal, Ring};
use crate::mechanism::boxed::symbolic::{self, SymbolicAnalysis};
use crate::mechanism::boxed::{self, BoxAnalysis, BoxComponent, BoxSpec};
use crate::mechanism::manifold::ManifoldBudget;

/// Arguments of `components`.
#[derive(clap::Args, Debug)]
pub struct ComponentsArgs {
    /// The box "A, B, C": positive rationals (3, 1/2, 0.25) or names for
    /// symbolic sizes ("a, b, c", "1, 1, c"). Default: the cube 2, 2, 2.
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with = "mechanism")]
    pub box_: Option<String>,
    /// A mechanism file (JSON, or TOML by the extension `.toml`): the
    /// vertices P1..P4, Q1..Q4 as exact expressions and the six pairs
    /// "PrPs|QtQu" (see `mechanism::file`).
    #[arg(long)]
    pub mechanism: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Parse `--box` (the cube when absent); the error is the message of exit
/// status 2.
pub fn parse_box(text: Option<&str>) -> Result<BoxSpec, String> {
    match text {
        None => Ok(BoxSpec::cube()),
        Some(t) => BoxSpec::parse(t).map_err(|e| format!("--box: {e}")),
    }
}

/// Run `components`.
pub fn run(a: &ComponentsArgs) -> Output {
    let fail = |msg: String| Output::error("tetrapair components", &msg, a.format);
    let spec = match &a.mechanism {
        Some(path) => match super::mechanism_file::load(path) {
            Ok(m) => BoxSpec::numeric(m.sizes).expect("validated: positive sizes"),
            Err(e) => return fail(format!("--mechanism {path}: {e}")),
        },
        None => match parse_box(a.box_.as_deref()) {
            Ok(s) => s,
            Err(e) => return fail(e),
        },
    };
    if !spec.is_numeric() {
        let s = match symbolic::analyse(&spec, &ManifoldBudget::default()) {
            Ok(s) => s,
            Err(e) => return fail(e.to_string()),
        };
        let code = if s.failed() { 1 } else { 0 };
        let text = match a.format {
            Format::Json => json_text(&symbolic_json(&s)),
            Format::Text => symbolic_text(&s),
        };
        return Output::new(text, code);
    }
    let an = match boxed::analyse(&spec, QMal, &ManifoldBudget::default()) {
        Ok(an) => an,
        Err(e) => return fail(e.to_string()),
    };
    let code = if an.failed() { 1 } else { 0 };
    let text = match a.format {
        Format::Json => json_text(&to_json(&an)),
        Format::Text => to_text(&an),
    };
    Output::new(text, code)
}

/// One component as the JSON object of the issue, carrying everything
/// [`component_text`] says: dimensions, rank, the translation (with its
/// free parameters for a line of translations or a half-turn family), the
/// rational parameterisation and short translation of a conic, the proof
/// (verdict computed by `proof::decide`, and how) and the sampled check.
pub fn component_json(c: &BoxComponent<QMal>) -> serde_json::Value {
    let p = &c.proof;
    let free: Vec<&str> = p.chart.free.iter().map(|&i| p.chart.ring.vars()[i].as_str()).collect();
    let how = match p.method {
        boxed::proofs::Method::Identity => "all twelve residual numerators are the zero polynomial",
        boxed::proofs::Method::NormalForm => "all twelve residual numerators reduce to zero modulo the rotation ideal",
    };
    let mut v = serde_json::json!({
        "name": c.name,
        "rotations": c.rotations,
        "rotation_dimension": c.rotation_dimension,
        "translation_dimension": c.translation_dimension,
        "dimension": c.dimension,
        "rank": c.rank,
        "real": c.real,
        "through_bp": c.through_bp,
        "translation": c.translation().unwrap_or_else(|| p.translation_text()),
        "free_translation_parameters": free,
        "quaternion": p.quaternion_text(),
        "proof": {
            "verdict": crate::proof::decide(Some(p.holds()), false).verdict().to_string(),
            "method": how,
            "modulo_rotation_ideal": p.method == boxed::proofs::Method::NormalForm,
        },
        "proved": crate::proof::decide(Some(c.proved()), false).verdict().to_string(),
    });
    if let Some(conic) = &p.chart.conic {
        v["rational_parameterisation"] = serde_json::json!(conic);
    }
    if let Some(sh) = &c.short {
        v["short_translation"] = serde_json::json!({
            "text": sh.text(),
            "latex": sh.latex(),
            "degree": sh.degree,
            "verdict": crate::proof::decide(Some(sh.holds), false).verdict().to_string(),
        });
    }
    if let Some((pt, ok)) = &c.sample {
        v["sampled_point"] = serde_json::json!({ "point": pt, "conditions_vanish": ok });
    }
    v
}

/// The JSON answer: `{"box": [..], "components": [..]}` with what the text
/// says above the components (`verdict`, `minors_certified`,
/// `primes_certified`), and `"unproved_discards"` (the generators of each
/// discarded prime whose real points were neither found nor proved absent)
/// when there is one: the reason the verdict is `open`.
pub fn to_json(an: &BoxAnalysis<QMal>) -> serde_json::Value {
    let mut v = serde_json::json!({
        "box": an.spec.texts(),
        "verdict": crate::proof::decide(an.proved().then_some(true), false).verdict().to_string(),
        "minors_certified": an.analysis.minors.certified(),
        "primes_certified": an.primes_certified().unwrap_or(false),
        "components": an.components.iter().map(component_json).collect::<Vec<_>>(),
    });
    let unknown = unproved_discards(an);
    if !unknown.is_empty() {
        v["unproved_discards"] = serde_json::json!(unknown);
    }
    v
}

/// The discarded primes whose reality is unknown, as generator texts.
fn unproved_discards(an: &BoxAnalysis<QMal>) -> Vec<Vec<String>> {
    let r = &an.model.ring;
    an.analysis.cases.reality_unknown().iter().map(|p| p.prime.basis.iter().map(|g| r.fmt_elem(g)).collect()).collect()
}

/// One component as text: name, rotations, dimensions, translation, proof.
pub fn component_text(c: &BoxComponent<QMal>) -> String {
    let mut out = format!("{}\n", c.name);
    out += &format!("  rotations: [{}]\n", c.rotations.join(", "));
    out += &format!(
        "  dimension {} = {} (rotations) + {} (translations); rank A = {}; real: {}; through BP: {}\n",
        c.dimension,
        c.rotation_dimension,
        c.translation_dimension,
        c.rank,
        if c.real { "yes" } else { "no" },
        if c.through_bp { "yes" } else { "no" }
    );
    let p = &c.proof;
    let free = if c.translation_dimension > 0 {
        let names: Vec<&str> = p.chart.free.iter().map(|&i| p.chart.ring.vars()[i].as_str()).collect();
        format!(" (free translation parameters {})", names.join(", "))
    } else {
        String::new()
    };
    match p.method {
        boxed::proofs::Method::Identity => {
            if let Some(conic) = &p.chart.conic {
                out += &format!("  rational parameterisation of {conic}:\n");
                out += &format!("  {}\n", p.quaternion_text());
                match &c.short {
                    Some(s) => {
                        out += &format!("  {} (degree {} in q; on the component)\n", s.text(), s.degree);
                        out += &format!("  LaTeX: {}\n", s.latex());
                        out += &format!(
                            "  short translation: {}: its twelve residual numerators at q(t) are the zero polynomial\n",
                            crate::proof::decide(Some(s.holds), false).verdict()
                        );
                    }
                    None => out += &format!("  {}{free}\n", p.translation_text()),
                }
            } else {
                out += &format!("  {}, {}{free}\n", p.quaternion_text(), p.translation_text());
            }
        }
        boxed::proofs::Method::NormalForm => {
            out += &format!("  {} modulo the rotation ideal{free}\n", p.translation_text());
        }
    }
    let how = match p.method {
        boxed::proofs::Method::Identity => "all twelve residual numerators are the zero polynomial",
        boxed::proofs::Method::NormalForm => "all twelve residual numerators reduce to zero modulo the rotation ideal",
    };
    out += &format!("  proof: {}: {how}\n", crate::proof::decide(Some(p.holds()), false).verdict());
    if let Some((pt, ok)) = &c.sample {
        out += &format!(
            "  sampled point {pt}: the twelve derived conditions {}\n",
            if *ok { "vanish exactly" } else { "DO NOT vanish" }
        );
    }
    out
}

/// The text answer.
pub fn to_text(an: &BoxAnalysis<QMal>) -> String {
    let mut out = format!("box: {}\n", an.spec.texts().join(" x "));
    out += &format!(
        "{} components (minors certified: {}, primes certified: {}); verdict: {}\n\n",
        an.components.len(),
        an.analysis.minors.certified(),
        an.primes_certified().unwrap_or(false),
        crate::proof::decide(an.proved().then_some(true), false).verdict()
    );
    for basis in unproved_discards(an) {
        out += &format!(
            "incomplete list: the prime [{}] was discarded with no real point found and none shown absent\n",
            basis.join(", ")
        );
    }
    if !an.analysis.cases.discarded_only_origin() {
        out += "\n";
    }
    for c in &an.components {
        out += &component_text(c);
    }
    out
}

/// The JSON answer of a symbolic box, with `special_cases` (each with how
/// it was decided) and what the text says above the components: the
/// verdict (computed by `proof::decide`, as the text's) and why, whether
/// the specialisations are consistent and whether every numeric component
/// is the specialisation of one over Q(a).
pub fn symbolic_json(s: &SymbolicAnalysis) -> serde_json::Value {
    let mut v = serde_json::to_value(s.report()).expect("plain data serializes");
    render_proofs(&mut v);
    v["verdict"] = serde_json::json!(symbolic_verdict(s).to_string());
    v["verdict_note"] = serde_json::json!(s.verdict_note());
    v["specialisations_consistent"] = serde_json::json!(s.consistent);
    v["numeric_components_specialise"] = serde_json::json!(s.cross_check);
    v
}

/// The verdict of a symbolic box: refuted when a proof fails, proved when
/// everything is proved for every box, open otherwise.
fn symbolic_verdict(s: &SymbolicAnalysis) -> crate::proof::Verdict {
    let verdict = if s.failed() { Some(false) } else { s.proved().then_some(true) };
    crate::proof::decide(verdict, false).verdict()
}

/// The verdict word of a component's proof, computed by `proof::decide`.
fn verdict_of(holds: Option<bool>) -> String {
    crate::proof::decide(holds, false).verdict().to_string()
}

/// Every `"proof": {"holds", "method"}` of the report becomes the sentence
/// `{verdict}{method}` (`proved over Q(a): …`), the verdict computed.
fn render_proofs(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            if let Some(p) = m.get_mut("proof") {
                if let (Some(h), Some(method)) = (p.get("holds"), p.get("method").and_then(|x| x.as_str())) {
                    *p = serde_json::Value::String(format!("{}{method}", verdict_of(h.as_bool())));
                }
            }
            m.values_mut().for_each(render_proofs);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(render_proofs),
        _ => {}
    }
}

/// The text answer of a symbolic box.
pub fn symbolic_text(s: &SymbolicAnalysis) -> String {
    s.text(&symbolic_verdict(s), &verdict_of)
}
