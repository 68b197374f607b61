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
use crate::mechanism::manifold::strata::Reality;
use crate::mechanism::manifold::ManifoldBudget;

/// Arguments of `components`.
#[derive(clap::Args, Debug)]
pub struct ComponentsArgs {
    /// The box "A, B, C": positive rationals (3, 1/2, 0.25; each numerator
    /// and denominator below 2^32, exit 2 naming the budget past it) or
    /// names for symbolic sizes ("a, b, c", "1, 1, c"). Default: the cube
    /// 2, 2, 2.
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with = "mechanism")]
    pub box_: Option<String>,
    /// A mechanism file, JSON or TOML (by the extension `.json` or
    /// `.toml` in any case, else by the content: `{` first is JSON), at
    /// most 1 MiB: a table `vertices` with P1..P4, Q1..Q4, each a list of
    /// three coordinates (integers or strings of exact expressions, "1/2",
    /// "0.5"; no floats), and `pairs`, six strings "PrPs|QtQu"; for
    /// example data/mechanisms/cube.json and data/mechanisms/box_2_2_3.toml.
    /// The mechanism must be a box (Pi = (±a1, ±a2, ±a3), Qi = -Pi, the
    /// complement pairing).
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
            Ok(m) => {
                let spec = BoxSpec::numeric(m.sizes).expect("validated: positive sizes");
                if let Err(e) = spec.check_bits() {
                    return fail(format!("--mechanism {path}: {e}"));
                }
                spec
            }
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

/// One component as the JSON object of the issue.
pub fn component_json(c: &BoxComponent<QMal>) -> serde_json::Value {
    serde_json::json!({
        "name": c.name,
        "rotations": c.rotations,
        "rotation_dimension": c.rotation_dimension,
        "translation_dimension": c.translation_dimension,
        "dimension": c.dimension,
        "real": c.real,
        "reality": c.reality,
        "through_bp": c.through_bp,
        "translation": c.translation(),
    })
}

/// The JSON answer: `{"box": [..], "components": [..], "set_aside": [..]}`
/// (each component with `"reality"`, how it was decided; each prime set
/// aside with its generators and why it has no real point but q = 0), and
/// `"reality_not_decided"` (the generators of each kept component whose
/// real points were neither found nor proved absent) when there is one:
/// the reason the verdict is `open`.
pub fn to_json(an: &BoxAnalysis<QMal>) -> serde_json::Value {
    let mut v = serde_json::json!({
        "box": an.spec.texts(),
        "components": an.components.iter().map(component_json).collect::<Vec<_>>(),
        "set_aside": set_aside(an)
            .into_iter()
            .map(|(gens, why)| serde_json::json!({"rotations": gens, "no_real_point": why}))
            .collect::<Vec<_>>(),
    });
    let unknown = undecided(an);
    if !unknown.is_empty() {
        v["reality_not_decided"] = serde_json::json!(unknown);
    }
    v
}

/// The kept components whose reality is not decided, as generator texts.
fn undecided(an: &BoxAnalysis<QMal>) -> Vec<Vec<String>> {
    let r = &an.model.ring;
    an.analysis.cases.reality_unknown().iter().map(|p| p.prime.basis.iter().map(|g| r.fmt_elem(g)).collect()).collect()
}

/// The primes set aside as having no real point but q = 0, as generator
/// texts with the reason (`n2 in the prime`, or the certificate's text).
fn set_aside(an: &BoxAnalysis<QMal>) -> Vec<(Vec<String>, String)> {
    let r = &an.model.ring;
    an.analysis
        .cases
        .discarded
        .iter()
        .map(|(_, p)| {
            let why = match &p.reality {
                Reality::OnlyOrigin => "n2 = w^2 + x^2 + y^2 + z^2 lies in the prime".to_string(),
                Reality::Absent(c) => c.text(r),
                Reality::Point(_) | Reality::Undecided => "not proved (a defect)".to_string(),
            };
            (p.prime.basis.iter().map(|g| r.fmt_elem(g)).collect(), why)
        })
        .collect()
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
    out += &format!("  reality: {}\n", c.reality);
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
        "{} components (minors certified: {}, primes certified: {}); verdict: {}\n",
        an.components.len(),
        an.analysis.minors.certified(),
        an.primes_certified().unwrap_or(false),
        crate::proof::decide(an.proved().then_some(true), false).verdict()
    );
    let aside = set_aside(an);
    let n2 = aside.iter().filter(|(_, why)| why.starts_with("n2 =")).count();
    out += &format!("set aside as having no real rotation: {n2} primes containing n2 = w^2 + x^2 + y^2 + z^2\n");
    for (gens, why) in aside.iter().filter(|(_, why)| !why.starts_with("n2 =")) {
        out += &format!("set aside: [{}]: {why}\n", gens.join(", "));
    }
    for basis in undecided(an) {
        out += &format!(
            "incomplete list: the reality of the component [{}] is not decided (no exact real point found, none shown absent)\n",
            basis.join(", ")
        );
    }
    out += "\n";
    for c in &an.components {
        out += &component_text(c);
    }
    out
}

/// The JSON answer of a symbolic box, with `special_cases`.
pub fn symbolic_json(s: &SymbolicAnalysis) -> serde_json::Value {
    let mut v = serde_json::to_value(s.report()).expect("plain data serializes");
    render_proofs(&mut v);
    v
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
    let verdict = if s.failed() { Some(false) } else { s.proved().then_some(true) };
    s.text(&crate::proof::decide(verdict, false).verdict(), &verdict_of)
}
