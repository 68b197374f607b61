//! `tetrapair check`: a candidate motion of the user's, verified exactly
//! ([`crate::mechanism::check`]); this file maps its typed outcome to the
//! verdict `proved` or `refuted` and renders it.

use super::{joined_or_none, json_text, list, Format, Output};
use crate::error::{BudgetKind, Error};
use crate::mechanism::check::{
    check_for, check_for_field, Backend, CheckInput, CheckOutcome, CheckReport, Method, RotationInput, DEGREE_BUDGET,
};

/// Arguments of `check`.
#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("rotation_input").required(true).args(["quaternion", "rotation"])))]
pub struct CheckArgs {
    /// The rotation as an unnormalised quaternion "W, X, Y, Z" (or give
    /// --rotation).
    #[arg(long, allow_hyphen_values = true)]
    pub quaternion: Option<String>,
    /// The rotation as a matrix "R11, R12, R13, R21, ..., R33", rows first
    /// (or give --quaternion).
    #[arg(long, allow_hyphen_values = true)]
    pub rotation: Option<String>,
    /// The translation "BX, BY, BZ".
    #[arg(long, allow_hyphen_values = true)]
    pub translation: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// The box "A, B, C" whose mechanism the motion must satisfy (positive
    /// rationals, each numerator and denominator below 2^100; default: the
    /// paper's cube 2, 2, 2).
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with_all = ["mechanism", "parallelepiped"])]
    pub box_: Option<String>,
    /// A mechanism file (see `components --mechanism`): any two rigid
    /// frames with their edge pairs, coordinates rational or in one field
    /// Q(sqrt(d)) (then the residuals are computed in Q(sqrt(d)), and the
    /// candidate may use sqrt(d)); the motion moves its frame Q.
    #[arg(long, conflicts_with = "parallelepiped")]
    pub mechanism: Option<String>,
    /// The parallelepiped "u1,u2,u3; v1,v2,v3; t1,t2,t3" (see `components
    /// --parallelepiped`).
    #[arg(long, allow_hyphen_values = true)]
    pub parallelepiped: Option<String>,
    /// Rational backend for the arithmetic (the same choice as `verify
    /// --backend`).
    #[arg(long, value_enum, default_value_t = Backend::Malachite)]
    pub backend: Backend,
}

/// The verdict a check outcome earns, through the one decision rule
/// ([`crate::proof::decide`]): `proved` when every residual vanishes
/// identically, `refuted` when a witness shows one that does not (a user's
/// candidate has no derived correction).
pub fn verdict(report: &CheckReport) -> crate::proof::Verdict {
    let identity = matches!(report.outcome, CheckOutcome::Identity);
    crate::proof::decide(Some(identity), false).verdict()
}

/// Run `check`.
pub fn run(a: &CheckArgs) -> Output {
    let fail = |msg: String| Output::error("tetrapair check", &msg, a.format);
    let rotation = match (&a.quaternion, &a.rotation) {
        (Some(q), _) => match list::<4>("--quaternion", q) {
            Ok(v) => RotationInput::Quaternion(v),
            Err(e) => return fail(e),
        },
        (None, Some(r)) => match list::<9>("--rotation", r) {
            Ok(v) => RotationInput::Matrix(v),
            Err(e) => return fail(e),
        },
        (None, None) => {
            return fail("give the rotation: --quaternion \"W, X, Y, Z\" or --rotation \"R11, ..., R33\"".into())
        }
    };
    let translation = match list::<3>("--translation", &a.translation) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    let backend = a.backend;
    let over_field = match super::mechanism_file::field_mechanism_arg(a.mechanism.as_deref()) {
        Ok(f) => f,
        Err(e) => return fail(e),
    };
    let input = CheckInput { rotation, translation };
    if let Some((_, m)) = over_field {
        return answer(check_for_field(&m, &input, backend), a.format);
    }
    let given = match super::mechanism_file::mechanism_arg(a.mechanism.as_deref(), a.parallelepiped.as_deref()) {
        Ok(g) => g,
        Err(e) => return fail(e),
    };
    let mechanism = match given {
        Some((_, m)) => m,
        None => match super::components::parse_box(a.box_.as_deref()).and_then(|b| {
            b.mechanism()
                .ok_or_else(|| "--box: check needs a numeric box (positive rationals), not symbolic sizes".to_string())
        }) {
            Ok(m) => m,
            Err(e) => return fail(e),
        },
    };
    answer(check_for(&mechanism, &input, backend), a.format)
}

/// The output of a check's result: its report as text or JSON with exit
/// status 0 (proved) or 1 (refuted), or the message of exit status 2.
fn answer(result: crate::error::Result<CheckReport>, format: Format) -> Output {
    let fail = |msg: String| Output::error("tetrapair check", &msg, format);
    let report = match result {
        Ok(r) => r,
        Err(e @ Error::BudgetExceeded { what: BudgetKind::Degree, .. }) => {
            return fail(format!(
                "{e}: the input is not expanded (its degree bound is over {DEGREE_BUDGET}), and none of the sampled points shows a nonzero residual"
            ))
        }
        Err(e @ Error::BudgetExceeded { .. }) => {
            return fail(format!("{e}: expanding the residuals would exceed this budget, and none of the sampled points shows a nonzero residual"))
        }
        Err(e) => return fail(e.to_string()),
    };
    let code = match report.outcome {
        CheckOutcome::Identity => 0,
        CheckOutcome::Fails(_) => 1,
    };
    let text = match format {
        Format::Json => json_text(&to_json(&report)),
        Format::Text => to_text(&report),
    };
    Output::new(text, code)
}

/// The JSON answer: verdict, field, parameters, method, constraints and
/// (when refuted) the witness.
pub fn to_json(report: &CheckReport) -> serde_json::Value {
    let mut obj = serde_json::json!({
        "verdict": verdict(report),
        "field": report.field,
        "parameters": report.parameters,
        "method": report.method,
        "constraints": report.constraints,
    });
    if let Some(w) = report.witness() {
        let point: serde_json::Map<String, serde_json::Value> =
            w.point.iter().map(|(k, v)| (k.clone(), serde_json::Value::String(v.clone()))).collect();
        obj["witness"] = serde_json::json!({ "point": point, "constraint": w.constraint, "value": w.value });
    }
    obj
}

/// At most this many characters of a witness value in the text output
/// (the JSON carries it whole).
const SHOWN_DIGITS: usize = 120;

/// The text answer.
pub fn to_text(report: &CheckReport) -> String {
    let mut out = format!("verdict: {}\n", verdict(report));
    out += &format!("field: {}; parameters: {}\n", report.field, joined_or_none(&report.parameters));
    if let Method::Sampled { degree_bound } = report.method {
        out += &format!("not expanded (degree bound {degree_bound}): refuted by exact evaluation at a sample point\n");
    }
    for c in &report.constraints {
        let status = match (c.zero, c.zero_at_witness) {
            (Some(true), _) => "vanishes identically",
            (Some(false), _) => "NONZERO",
            (None, Some(true)) => "zero at the witness point",
            (None, _) => "NONZERO at the witness point",
        };
        out += &format!("  {:<12} {status}\n", c.name);
    }
    if let Some(w) = report.witness() {
        let value = if w.value.chars().count() > SHOWN_DIGITS {
            let head: String = w.value.chars().take(SHOWN_DIGITS).collect();
            format!("{head}... ({} characters; --format json gives it whole)", w.value.chars().count())
        } else {
            w.value.clone()
        };
        if w.point.is_empty() {
            out += &format!("witness: the residual of {} is {value}\n", w.constraint);
        } else {
            let pt: Vec<String> = w.point.iter().map(|(k, v)| format!("{k} = {v}")).collect();
            out += &format!("witness: at {} the residual of {} is {value}\n", pt.join(", "), w.constraint);
        }
    }
    out
}
