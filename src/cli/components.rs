//! `tetrapair components [--box "A, B, C"]`: every component of the
//! configuration space of the box's mechanism (issue #12), with the
//! derived translation and its proof on each, as text or JSON. The default
//! box is the paper's cube 2 × 2 × 2. A box with names (`"a, b, c"`,
//! `"1, 1, c"`) is analysed by [`crate::mechanism::boxed::symbolic`]: over
//! the function field of its sizes, with derived special cases. Any
//! mechanism of two rigid frames (`--mechanism FILE`, `--parallelepiped
//! "u; v; t"`, issue #23) goes through the same case analysis over Q; a
//! file that is a box prints exactly what `--box` prints.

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
    /// and denominator below 2^100, exit 2 naming the budget past it) or
    /// names for symbolic sizes ("a, b, c", "1, 1, c"). Default: the cube
    /// 2, 2, 2.
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with_all = ["mechanism", "parallelepiped"])]
    pub box_: Option<String>,
    /// A mechanism file, JSON or TOML (by the extension `.json` or
    /// `.toml` in any case, else by the content: `{` first is JSON), at
    /// most 1 MiB: a table `vertices` with P1..Pn, Q1..Qm, each a list of
    /// three coordinates (integers or strings of exact expressions, "1/2",
    /// "0.5"; no floats; or in one field Q(sqrt(d)), "sqrt(2)", "1 +
    /// sqrt(2)", analysed over that field, e.g.
    /// data/mechanisms/box_sqrt2_sqrt2_1.json), and `pairs`, strings "PrPs|QtQu" (or a table
    /// `parallelepiped` of the edge vectors u, v, t); for example
    /// data/mechanisms/cube.json, cube_rotated.json, box_2_2_3.toml.
    /// Every defect is listed at once (exit 2).
    #[arg(long, conflicts_with = "parallelepiped")]
    pub mechanism: Option<String>,
    /// The parallelepiped mechanism of the edge vectors
    /// "u1,u2,u3; v1,v2,v3; t1,t2,t3" (exact rationals): P its corners
    /// (u − v − t)/2, (−u + v − t)/2, (−u − v + t)/2, (u + v + t)/2, Q = −P,
    /// each pair the two diagonals of one face.
    #[arg(long, allow_hyphen_values = true)]
    pub parallelepiped: Option<String>,
    /// A one-parameter family: "s = 0, 1/2, 1, 2" analyses the
    /// parallelepiped (whose coordinates use the name, "2,0,0; 0,2,0;
    /// s,0,2") exactly at each value, side by side, and says where the
    /// kinds of its components change. A sweep at those values, not a
    /// proof over Q(s).
    #[arg(long, requires = "parallelepiped", value_name = "NAME = VALUES")]
    pub sweep: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Threads for the independent analyses of a symbolic box (default:
    /// `RAYON_NUM_THREADS`, else one per core); the output is the same
    /// for any number.
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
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
    if let Some(n) = a.threads {
        if let Err(e) = crate::proof::family::use_threads(usize::from(n)) {
            return fail(format!("--threads: {e}"));
        }
    }
    if let (Some(sweep), Some(family)) = (&a.sweep, &a.parallelepiped) {
        return super::sweep::run(family, sweep, a.format);
    }
    if let Some(path) = &a.mechanism {
        let over = super::mechanism_file::read_datum(path)
            .and_then(|d| crate::mechanism::file::validate_over_field(&d))
            .map_err(|e| format!("--mechanism {path}: {e}"));
        match over {
            Ok(Some(f)) => return run_over_field(path, &f, a.format),
            Ok(None) => {}
            Err(e) => return fail(e),
        }
    }
    let given = match super::mechanism_file::mechanism_arg(a.mechanism.as_deref(), a.parallelepiped.as_deref()) {
        Ok(g) => g,
        Err(e) => return fail(e),
    };
    let spec = match given {
        // A box given as a file or a parallelepiped: the box's answer.
        Some((label, m)) if m.is_box() => {
            let two = malachite_q::Rational::from(2);
            let h = m.box_half_sizes().expect("a box");
            let spec =
                BoxSpec::numeric(std::array::from_fn(|i| &h[i] * &two)).expect("a recognised box has positive sizes");
            if let Err(e) = spec.check_bits() {
                return fail(format!("{label}: {e}"));
            }
            spec
        }
        Some((label, m)) => return run_mechanism(&label, &m, a.format),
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

/// `components` on a mechanism that is not a box (issue #23 item 5): the
/// case analysis over Q of [`boxed::analyse_mechanism`], each component
/// with its derived translation and proof.
fn run_mechanism(label: &str, m: &crate::mechanism::Mechanism, format: Format) -> Output {
    let an = match boxed::analyse_mechanism(m, QMal, &ManifoldBudget::default()) {
        Ok(an) => an,
        Err(e) => return Output::error("tetrapair components", &e.to_string(), format),
    };
    let code = if an.failed() { 1 } else { 0 };
    let text = match format {
        Format::Json => json_text(&mechanism_json(label, &an)),
        Format::Text => mechanism_text(label, &an),
    };
    Output::new(text, code)
}

/// A mechanism's vertices and pairs as JSON (as in its report).
fn mechanism_value(label: &str, m: &crate::mechanism::Mechanism) -> serde_json::Value {
    serde_json::to_value(crate::report::boxed::MechanismRow::of(label, m)).expect("plain data serializes")
}

/// The overall verdict word of an analysis, computed by `proof::decide`.
fn analysis_verdict(an: &BoxAnalysis<QMal>) -> String {
    crate::proof::decide(an.proved().then_some(true), false).verdict().to_string()
}

/// The JSON answer for a mechanism that is not a box: its vertices and
/// pairs, the verdict and certifications, the components (the keys of
/// [`component_json`], with each component's `kind`:
/// rotation and translation dimensions, linear generators, degrees), and
/// `set_aside` and `reality_not_decided` as for a box.
pub fn mechanism_json(label: &str, an: &BoxAnalysis<QMal>) -> serde_json::Value {
    let comps: Vec<serde_json::Value> = an
        .components
        .iter()
        .map(|c| {
            let mut v = component_json(c);
            v["kind"] = serde_json::to_value(&c.shape).expect("plain data serializes");
            v
        })
        .collect();
    let mut v = serde_json::json!({
        "mechanism": mechanism_value(label, &an.mechanism),
        "verdict": analysis_verdict(an),
        "minors_certified": an.analysis.minors.certified(),
        "primes_certified": an.primes_certified().unwrap_or(false),
        "components": comps,
    });
    v["set_aside"] = set_aside_json(an);
    let unknown = undecided(an);
    if !unknown.is_empty() {
        v["reality_not_decided"] = serde_json::json!(unknown);
    }
    v
}

/// The text answer for a mechanism that is not a box.
pub fn mechanism_text(label: &str, an: &BoxAnalysis<QMal>) -> String {
    let m = &an.mechanism;
    let mut out = format!("mechanism: {label}\n");
    let pt = |v: &crate::mechanism::linkage::RatPoint| v.iter().map(|c| c.to_string()).collect::<Vec<_>>().join(", ");
    let frame = |name: &str, n: usize, f: &dyn Fn(usize) -> String| -> String {
        (1..=n).map(|i| format!("{name}{i} = ({})", f(i))).collect::<Vec<_>>().join(", ")
    };
    out += &format!("  P: {}\n", frame("P", m.p_count(), &|i| pt(m.p(i))));
    out += &format!("  Q: {}\n", frame("Q", m.q_count(), &|i| pt(m.q(i))));
    out += &format!(
        "  {} pairs: {}\n",
        m.edge_pairs().len(),
        m.edge_pairs().iter().map(|e| e.name()).collect::<Vec<_>>().join(", ")
    );
    out += &summary(an);
    out
}

/// The verdict line, the unproved discards and the components (shared by
/// the box's and any mechanism's text).
fn summary(an: &BoxAnalysis<QMal>) -> String {
    let mut out = format!(
        "{} components (minors certified: {}, primes certified: {}); verdict: {}\n",
        an.components.len(),
        an.analysis.minors.certified(),
        an.primes_certified().unwrap_or(false),
        analysis_verdict(an)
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

/// One component as the JSON object of the issue, carrying everything
/// [`component_text`] says: dimensions, rank, the translation (with its
/// free parameters for a line of translations or a half-turn family), the
/// rational parameterisation and short translation of a conic, the proof
/// (verdict computed by `proof::decide`, and how) and the sampled check.
pub fn component_json(c: &BoxComponent<QMal>) -> serde_json::Value {
    let p = &c.proof;
    let free: Vec<&str> = p.chart.free.iter().map(|&i| p.chart.ring.vars()[i].as_str()).collect();
    let n = crate::report::math::count_word(p.residuals.len());
    let how = match p.method {
        boxed::proofs::Method::Identity => format!("all {n} residual numerators are the zero polynomial"),
        boxed::proofs::Method::NormalForm => {
            format!("all {n} residual numerators reduce to zero modulo the rotation ideal")
        }
    };
    let mut v = serde_json::json!({
        "name": c.name,
        "rotations": c.rotations,
        "rotation_dimension": c.rotation_dimension,
        "translation_dimension": c.translation_dimension,
        "dimension": c.dimension,
        "rank": c.rank,
        "real": c.real,
        "reality": c.reality,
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
            "verdict": crate::proof::decide(Some(sh.holds()), false).verdict().to_string(),
        });
    }
    if let Some(l) = &c.least {
        let one_based = |v: &[usize]| v.iter().map(|i| i + 1).collect::<Vec<_>>();
        v["least_degree_translation"] = serde_json::json!({
            "text": l.text(),
            "latex": l.latex(),
            "degree": l.degree,
            "verdict": crate::proof::decide(Some(l.holds()), false).verdict().to_string(),
            "check": format!("all {n} residual numerators reduce to zero modulo the rotation ideal, the denominator does not"),
        });
        v["cramer_translation"] = serde_json::json!({
            "text": p.translation_text(),
            "latex": p.translation_latex(),
            "degree": l.cramer_degree,
            "minor_rows": one_based(&p.minor.0),
            "minor_columns": one_based(&p.minor.1),
        });
    }
    if let Some(s) = &c.single {
        let k = &s.coeff;
        let vec = |v: &[<QMal as Ring>::Elem]| v.iter().map(|x| k.fmt_elem(x)).collect::<Vec<_>>();
        v["single_rotation"] = serde_json::json!({
            "quaternion": vec(&s.quaternion),
            "axis": vec(&s.axis),
            "cos_theta": s.cos_text(),
            "tan_half_theta": s.tan_half.as_ref().map(|_| s.tan_half_text()),
            "theta_degrees": s.degrees,
            "text": s.rotation_text(),
            "translation_point": vec(&s.point),
            "translation_span": s.span.iter().map(|d| vec(d)).collect::<Vec<_>>(),
            "translations": s.translation_text(),
            "along_axis": s.along_axis(),
            "verdict": crate::proof::decide(Some(s.holds), false).verdict().to_string(),
        });
    }
    if let Some((pt, ok)) = &c.sample {
        v["sampled_point"] = serde_json::json!({ "point": pt, "conditions_vanish": ok });
    }
    v
}

/// The JSON answer: `{"box": [..], "components": [..], "set_aside": [..]}`
/// (each component with `"reality"`, how it was decided; each prime set
/// aside with its generators and why it has no real point but q = 0), and
/// `"reality_not_decided"` (the generators of each kept component whose
/// real points were neither found nor proved absent) when there is one:
/// the reason the verdict is `open`.
pub fn to_json(an: &BoxAnalysis<QMal>) -> serde_json::Value {
    let mut v = serde_json::json!({
        "box": an.spec.as_ref().map(|s| s.texts()),
        "verdict": crate::proof::decide(an.proved().then_some(true), false).verdict().to_string(),
        "minors_certified": an.analysis.minors.certified(),
        "primes_certified": an.primes_certified().unwrap_or(false),
        "components": an.components.iter().map(component_json).collect::<Vec<_>>(),
        "set_aside": set_aside_json(an),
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

/// [`set_aside`] as JSON: each prime's generators and the reason.
fn set_aside_json(an: &BoxAnalysis<QMal>) -> serde_json::Value {
    set_aside(an).into_iter().map(|(gens, why)| serde_json::json!({"rotations": gens, "no_real_point": why})).collect()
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
    // The number of conditions in words ("twelve" for a tetrahedral
    // mechanism with six pairs).
    let n = crate::report::math::count_word(p.residuals.len());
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
                            "  short translation: {}: its {n} residual numerators at q(t) are the zero polynomial\n",
                            crate::proof::decide(Some(s.holds()), false).verdict()
                        );
                    }
                    None => out += &format!("  {}{free}\n", p.translation_text()),
                }
            } else {
                out += &format!("  {}, {}{free}\n", p.quaternion_text(), p.translation_text());
                if let Some(s) = &c.single {
                    out += &format!("  single rotation: {}\n", s.rotation_text());
                    out += &format!(
                        "  translations: {}{}: {}: its {n} residual numerators are the zero polynomial in the span's parameters\n",
                        s.translation_text(),
                        if s.along_axis() { " (a line along the axis)" } else { "" },
                        crate::proof::decide(Some(s.holds), false).verdict()
                    );
                }
            }
        }
        boxed::proofs::Method::NormalForm => match &c.least {
            Some(l) => {
                out += &format!(
                    "  {} modulo the rotation ideal (least degree {} in q; the derived Cramer quotient, degree {}, is in --format json)\n",
                    l.text(),
                    l.degree,
                    l.cramer_degree
                );
                out += &format!(
                    "  least degree translation: {}: its {n} residual numerators reduce to zero modulo the rotation ideal and its denominator does not\n",
                    crate::proof::decide(Some(l.holds()), false).verdict()
                );
            }
            None => out += &format!("  {} modulo the rotation ideal{free}\n", p.translation_text()),
        },
    }
    let how = match p.method {
        boxed::proofs::Method::Identity => format!("all {n} residual numerators are the zero polynomial"),
        boxed::proofs::Method::NormalForm => {
            format!("all {n} residual numerators reduce to zero modulo the rotation ideal")
        }
    };
    out += &format!("  proof: {}: {how}\n", crate::proof::decide(Some(p.holds()), false).verdict());
    if let Some((pt, ok)) = &c.sample {
        out += &format!(
            "  sampled point {pt}: the {n} derived conditions {}\n",
            if *ok { "vanish exactly" } else { "DO NOT vanish" }
        );
    }
    out
}

/// The text answer.
pub fn to_text(an: &BoxAnalysis<QMal>) -> String {
    let texts = an.spec.as_ref().map(|s| s.texts().join(" x ")).unwrap_or_default();
    format!("box: {texts}\n{}", summary(an))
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

/// `components` on a mechanism over Q(√d) (a file with `sqrt(…)`
/// coordinates, issue #23 item 2): the case analysis by rank over K of
/// [`crate::mechanism::boxed::over_field`], in the file's coordinates.
/// Ideals are printed in Q[w, x, y, z, s] with s = +√d and s² − d in each
/// basis (the canonical form of a prime over K); each kept component
/// carries its translation over K and its proof (the twelve residuals
/// modulo its prime). The verdict is `proved` when the analysis is decided
/// and every proof holds, `refuted` (exit 1) when a proof fails, else
/// `open`; the JSON carries the same.
fn run_over_field(path: &str, f: &crate::mechanism::file::FieldMechanismFile, format: Format) -> Output {
    use crate::mechanism::boxed::over_field::analyse_field_mechanism;
    let label = f.name.clone().unwrap_or_else(|| path.to_string());
    let an = match analyse_field_mechanism(QMal, &f.mechanism, &label, &ManifoldBudget::default()) {
        Ok(an) => an,
        Err(e) => return Output::error("tetrapair components", &e.to_string(), format),
    };
    let decided = match an.decided() {
        Ok(d) => d,
        Err(e) => return Output::error("tetrapair components", &e.to_string(), format),
    };
    let proved = decided && an.components_proved();
    let code = if an.failed() { 1 } else { 0 };
    let m = &f.mechanism;
    let pt = |v: &crate::mechanism::field_mechanism::FieldPoint| v.iter().map(|c| m.coord_text(c)).collect::<Vec<_>>();
    let verdict = if an.failed() { Some(false) } else { proved.then_some(true) };
    let verdict = crate::proof::decide(verdict, false).verdict().to_string();
    match format {
        Format::Json => {
            let r = &an.model.ring;
            let comps: Vec<serde_json::Value> = an
                .cases
                .components
                .iter()
                .zip(&an.components)
                .map(|(c, fc)| {
                    let p = &c.piece.prime;
                    serde_json::json!({
                        "name": fc.name,
                        "rank": c.rank,
                        "ideal": p.basis.iter().map(|g| r.fmt_elem(g)).collect::<Vec<_>>(),
                        "dimension": fc.dimension,
                        "rotation_dimension": fc.rotation_dimension,
                        "translation_dimension": fc.translation_dimension,
                        "through_bp": fc.through_bp,
                        "certified": p.certified && c.holes.iter().all(|h| h.prime.certified),
                        "holes": c.holes.len(),
                        "real": c.piece.reality_text(),
                        "translation": fc.proof.translation_text(),
                        "proved": fc.proved(),
                        "proof": fc.proof_text(),
                    })
                })
                .collect();
            let v = serde_json::json!({
                "mechanism": {
                    "label": label,
                    "P": (1..=m.p_count()).map(|i| pt(m.p(i))).collect::<Vec<_>>(),
                    "Q": (1..=m.q_count()).map(|i| pt(m.q(i))).collect::<Vec<_>>(),
                    "pairs": m.edge_pairs().iter().map(|e| e.name()).collect::<Vec<_>>(),
                },
                "field": format!("Q(sqrt({}))", an.field.d()),
                "root": format!("s = +sqrt({})", an.field.d()),
                "verdict": verdict,
                "decided": decided,
                "proved": proved,
                "components": comps,
                "discarded": an.cases.discarded.len(),
            });
            Output::new(json_text(&v), code)
        }
        Format::Text => match an.text() {
            Ok(t) => {
                let mut out = format!("mechanism: {label}\n");
                let frame = |n: usize, name: &str, get: &dyn Fn(usize) -> Vec<String>| {
                    (1..=n).map(|i| format!("{name}{i} = ({})", get(i).join(", "))).collect::<Vec<_>>().join(", ")
                };
                out += &format!("  P: {}\n", frame(m.p_count(), "P", &|i| pt(m.p(i))));
                out += &format!("  Q: {}\n", frame(m.q_count(), "Q", &|i| pt(m.q(i))));
                out += &format!(
                    "  {} pairs: {}\n",
                    m.edge_pairs().len(),
                    m.edge_pairs().iter().map(|e| e.name()).collect::<Vec<_>>().join(", ")
                );
                out += &t;
                out += &format!("verdict: {verdict}\n");
                Output::new(out, code)
            }
            Err(e) => Output::error("tetrapair components", &e.to_string(), format),
        },
    }
}
