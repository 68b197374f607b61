//! `tetrapair components --parallelepiped "2,0,0; 0,2,0; s,0,2" --sweep
//! "s = 0, 1/2, 1, 2, -3"`: a one-parameter family of parallelepipeds
//! analysed exactly at each listed rational value (issue #23 item 4: where
//! the analysis over Q(s) does not finish, an exact sweep maps where the
//! component list changes). **A sweep, not a proof over Q(s)**: it says
//! nothing between the values; the output says so on every line.
//!
//! Each value gets the case analysis over Q of `components
//! --parallelepiped` ([`crate::mechanism::boxed::analyse_mechanism`]); the
//! values run side by side on the rayon pool (`--threads`), the results in
//! the order given. A component is compared across values by its kind
//! (dimensions of rotations and translations, rank of A, real, through BP),
//! not by its equations, which move with s; the list of kinds changes
//! where the family's motions change. A value where the edge vectors are
//! dependent (a flat parallelepiped) or where the analysis stops (a step
//! budget) is a row saying so, and the sweep's verdict is then `open`.

use super::{json_text, Format, Output};
use crate::field::QMal;
use crate::mechanism::boxed::{self, BoxAnalysis};
use crate::mechanism::manifold::ManifoldBudget;
use crate::proof::Verdict;
use rayon::prelude::*;

/// The most values one sweep takes (each is a full case analysis).
const MAX_VALUES: usize = 64;

/// How one value's analysis ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    /// Not analysed (flat, a step budget).
    NotAnalysed,
    /// A component's proof failed.
    Failed,
    /// Decided by [`crate::proof::decide`] on the analysis.
    Decided(Verdict),
}

impl Outcome {
    /// The word of the row: the verdict, `failed` or `not analysed`.
    fn word(self) -> String {
        match self {
            Outcome::NotAnalysed => "not analysed".into(),
            Outcome::Failed => "failed".into(),
            Outcome::Decided(v) => v.to_string(),
        }
    }
}

/// What one value of the sweep gave.
#[derive(Clone, Debug, serde::Serialize)]
struct Row {
    /// The value, as given.
    value: String,
    /// The edge vectors there, as text.
    #[serde(skip_serializing_if = "Option::is_none")]
    shape: Option<String>,
    /// [`Outcome::word`]: `proved`, `open`, `failed` (a component's proof
    /// failed), or `not analysed`.
    verdict: String,
    /// The same, typed.
    #[serde(skip)]
    outcome: Outcome,
    /// Why not analysed (flat, a step budget).
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<String>,
    /// The kinds of its components, in the analysis' order.
    kinds: Vec<String>,
    /// Their names (with the equations at this value).
    components: Vec<String>,
}

/// The kind of a component: its dimensions, rank, reality and BP.
fn kind(c: &boxed::BoxComponent<QMal>) -> String {
    format!(
        "{} + {} (rotations + translations), rank {}{}{}",
        c.rotation_dimension,
        c.translation_dimension,
        c.rank,
        if c.real { "" } else { ", no real point" },
        if c.through_bp { ", through BP" } else { "" }
    )
}

/// The kinds sorted, for comparing two values (the analysis' order may
/// differ between values).
fn signature(r: &Row) -> Option<Vec<String>> {
    (r.outcome != Outcome::NotAnalysed).then(|| {
        let mut k = r.kinds.clone();
        k.sort();
        k
    })
}

/// Parse `NAME = v1, v2, …`: the parameter's name and the exact values
/// (text, value); the error is the message of exit status 2.
fn parse_sweep(text: &str) -> Result<(String, Vec<(String, malachite_q::Rational)>), String> {
    let (name, values) = text
        .split_once('=')
        .ok_or_else(|| format!("--sweep `{text}`: expected \"NAME = v1, v2, ...\" (for example \"s = 0, 1/2, 1\")"))?;
    let name = name.trim();
    let ident = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !ident {
        return Err(format!("--sweep: `{name}` is not a parameter name (a letter, then letters, digits or _)"));
    }
    let mut out = Vec::new();
    for v in values.split(',') {
        let v = v.trim();
        let x = crate::mechanism::file::exact_rational(v).map_err(|e| format!("--sweep: the value `{v}`: {e}"))?;
        if out.iter().any(|(_, y)| *y == x) {
            return Err(format!("--sweep: the value `{v}` is listed twice"));
        }
        out.push((v.to_string(), x));
    }
    if out.is_empty() || out.len() > MAX_VALUES {
        return Err(format!("--sweep: between 1 and {MAX_VALUES} values, found {}", out.len()));
    }
    Ok((name.to_string(), out))
}

/// One value: the parallelepiped there and its analysis.
fn row(template: &str, name: &str, (text, x): &(String, malachite_q::Rational)) -> Row {
    let mut r = Row {
        value: text.clone(),
        shape: None,
        verdict: Outcome::NotAnalysed.word(),
        outcome: Outcome::NotAnalysed,
        reason: None,
        kinds: Vec::new(),
        components: Vec::new(),
    };
    let m = match crate::mechanism::file::parallelepiped_at(template, Some((name, x))) {
        Ok(m) => m,
        Err(e) => {
            r.reason = Some(e.to_string());
            return r;
        }
    };
    let vec_text = |i: usize| -> String {
        // Edge vectors from the corners: u = P1 + P4, v = P2 + P4, t = P3 + P4.
        let (a, b) = (m.p(i), m.p(4));
        (0..3).map(|c| (&a[c] + &b[c]).to_string()).collect::<Vec<_>>().join(",")
    };
    r.shape = Some(format!("{}; {}; {}", vec_text(1), vec_text(2), vec_text(3)));
    let an: BoxAnalysis<QMal> = match boxed::analyse_mechanism(&m, QMal, &ManifoldBudget::default()) {
        Ok(an) => an,
        Err(e) => {
            r.reason = Some(e.to_string());
            return r;
        }
    };
    r.outcome = if an.failed() {
        Outcome::Failed
    } else {
        Outcome::Decided(crate::proof::decide(an.proved().then_some(true), false).verdict())
    };
    r.verdict = r.outcome.word();
    r.kinds = an.components.iter().map(kind).collect();
    r.components = an.components.iter().map(|c| c.name.clone()).collect();
    r
}

/// Run the sweep of the parallelepiped family `template` over `sweep`.
/// Exit 0 when every analysed value is proved or open, 1 when a
/// component's proof failed, 2 on bad input.
pub fn run(template: &str, sweep: &str, format: Format) -> Output {
    let fail = |msg: String| Output::error("tetrapair components", &msg, format);
    let (name, values) = match parse_sweep(sweep) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    // The template must name the parameter (else every row is the same).
    let probe = crate::mechanism::file::parallelepiped_at(template, Some((&name, &malachite_q::Rational::from(1))));
    if let Err(crate::mechanism::file::MechanismFileError::Shape { what }) = &probe {
        return fail(format!("--parallelepiped: {what}"));
    }
    if !template.contains(name.as_str()) {
        return fail(format!("--sweep: the parallelepiped `{template}` does not use the parameter `{name}`"));
    }
    let rows: Vec<Row> = values.par_iter().map(|v| row(template, &name, v)).collect();
    // Where the list of kinds changes, between consecutive analysed values
    // in the order given.
    let mut changes = Vec::new();
    let analysed: Vec<&Row> = rows.iter().filter(|r| signature(r).is_some()).collect();
    for w in analysed.windows(2) {
        if signature(w[0]) != signature(w[1]) {
            changes.push(format!(
                "between {name} = {} ({} components) and {name} = {} ({} components)",
                w[0].value,
                w[0].kinds.len(),
                w[1].value,
                w[1].kinds.len()
            ));
        }
    }
    let failed = rows.iter().any(|r| r.outcome == Outcome::Failed);
    let all_proved = rows.iter().all(|r| r.outcome == Outcome::Decided(Verdict::Proved));
    let verdict = if failed {
        Outcome::Failed.word()
    } else if all_proved {
        format!("{} at every value swept", Verdict::Proved)
    } else {
        Verdict::Open.to_string()
    };
    let label = format!(
        "sweep at {name} = {}, not a proof over Q({name})",
        values.iter().map(|(t, _)| t.as_str()).collect::<Vec<_>>().join(", ")
    );
    let text = match format {
        Format::Json => json_text(&serde_json::json!({
            "family": template,
            "parameter": name,
            "label": label,
            "rows": rows,
            "changes": changes,
            "verdict": verdict,
        })),
        Format::Text => {
            let mut o = format!("the parallelepiped family {template}: {label}\n");
            for r in &rows {
                let at = r.shape.as_deref().map_or(String::new(), |s| format!(" ({s})"));
                match &r.reason {
                    Some(why) => o += &format!("{name} = {}{at}: not analysed: {why}\n", r.value),
                    None => {
                        o += &format!("{name} = {}{at}: {} components, {}\n", r.value, r.kinds.len(), r.verdict);
                        for (k, c) in r.kinds.iter().zip(&r.components) {
                            o += &format!("  {k}: {c}\n");
                        }
                    }
                }
            }
            if changes.is_empty() {
                o += "the kinds of the components are the same at every value analysed\n";
            } else {
                o += &format!("the kinds of the components change {}\n", changes.join("; "));
            }
            o += &format!("verdict: {verdict} ({label})\n");
            o
        }
    };
    Output::new(text, u8::from(failed))
}
