//! `tetrapair limit`: the physical angle range from BP about an axis
//! ([`crate::mechanism::range`], Eq. (5), claim C18), as text or JSON.

use super::{joined_or_none, json_text, list, Format, Output};
use crate::mechanism::range::{range, Range};

/// Arguments of `limit`.
#[derive(clap::Args, Debug)]
pub struct LimitArgs {
    /// The rotation axis "AX, AY, AZ": exact expressions (1, sqrt(2), 1/2)
    /// or decimals (0.25, exact).
    #[arg(long, allow_hyphen_values = true)]
    pub axis: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Run `limit`.
pub fn run(a: &LimitArgs) -> Output {
    let fail = |msg: String| Output::error("tetrapair limit", &msg, a.format);
    let axis = match list::<3>("--axis", &a.axis) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    let r = match crate::mechanism::constraints::derive(crate::field::QMal).and_then(|sys| range(&sys, &axis)) {
        Ok(r) => r,
        Err(e) => return fail(e.to_string()),
    };
    let text = match a.format {
        Format::Json => json_text(&to_json(&r)),
        Format::Text => to_text(&r),
    };
    Output::new(text, 0)
}

/// The JSON answer; θ in degrees rounded to 6 decimals (display).
pub fn to_json(r: &Range) -> serde_json::Value {
    let mut v = serde_json::to_value(r).expect("plain data serializes");
    v["theta_max_deg"] = serde_json::json!((r.theta_max_deg * 1e6).round() / 1e6);
    v
}

/// The text answer.
pub fn to_text(r: &Range) -> String {
    format!(
        "family: {}; axis: ({})\ntheta_max = {:.6} deg, tan(theta/2) = {}\nends at: {} ({})\n",
        r.family,
        r.axis.join(", "),
        r.theta_max_deg,
        r.tan_half,
        r.ends_at.kind,
        joined_or_none(&r.ends_at.coincident)
    )
}
