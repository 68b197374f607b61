//! `tetrapair pose`: the exact pose for an axis and an angle
//! ([`crate::mechanism::poses::axis::pose_for`]), as text or JSON.

use super::{joined_or_none, json_text, list, Format, Output};
use crate::mechanism::poses::axis::{pose_for, pose_view, AngleInput, PoseView};

/// Arguments of `pose`.
#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("angle_input").required(true).args(["angle", "tan_half"])))]
pub struct PoseArgs {
    /// The rotation axis "AX, AY, AZ" (rational).
    #[arg(long, allow_hyphen_values = true)]
    pub axis: String,
    /// The angle in whole degrees; exact for multiples of 30 and 45
    /// (0, 30, 45, 60, 90, 120, 135, 150, 180, negatives, and these plus
    /// multiples of 360).
    #[arg(long, allow_hyphen_values = true)]
    pub angle: Option<String>,
    /// tan(theta/2) as an exact expression, e.g. "sqrt(3)/3".
    #[arg(long, allow_hyphen_values = true)]
    pub tan_half: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// Run `pose`.
pub fn run(a: &PoseArgs) -> Output {
    let fail = |msg: String| Output::error("tetrapair pose", &msg, a.format);
    let axis = match list::<3>("--axis", &a.axis) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    let angle = match (&a.angle, &a.tan_half) {
        (Some(d), _) => AngleInput::Degrees(d.clone()),
        (None, Some(t)) => AngleInput::TanHalf(t.clone()),
        (None, None) => return fail("give --angle DEG or --tan-half EXPR".into()),
    };
    let view = match pose_for(&axis, &angle).and_then(|(f, p, fam)| pose_view(&f, &p, fam)) {
        Ok(v) => v,
        Err(e) => return fail(e.to_string()),
    };
    let text = match a.format {
        Format::Json => json_text(&view),
        Format::Text => to_text(&view),
    };
    Output::new(text, 0)
}

/// The text rendering of a pose.
pub fn to_text(v: &PoseView) -> String {
    let mut out = format!("family: {}; field: {}\n", v.family, v.field);
    out += &format!("quaternion: ({})\n", v.quaternion.join(", "));
    out += &format!("b: ({})\n", v.b.join(", "));
    for x in &v.vertices {
        out += &format!("{}' = ({})  ~ ({})\n", x.name, x.exact.join(", "), x.decimal.join(", "));
    }
    for p in &v.pairs {
        out += &format!(
            "  {:<12} {:<18} lambda = {}, mu = {}\n",
            p.pair,
            p.meet,
            p.lambda.as_deref().unwrap_or("-"),
            p.mu.as_deref().unwrap_or("-")
        );
    }
    out += &format!("coincident: {}\n", joined_or_none(&v.coincident));
    out += &format!("constraints satisfied: {}; physical: {}\n", v.constraints_satisfied, v.physical);
    if !v.failing_constraints.is_empty() {
        out += &format!("failing constraints: {}\n", v.failing_constraints.join(", "));
    }
    out
}
