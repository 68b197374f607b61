//! `tetrapair limit`: the physical angle range from BP about an axis
//! ([`crate::mechanism::range`], Eq. (5), claim C18), as text or JSON;
//! with `--box "A, B, C"` the range of that box's mechanism, computed by
//! the generic engine of [`crate::mechanism::boxed::range`] on the box's
//! components through BP, about the axis as a primitive integer vector
//! (`0, 0, 10^30` is `(0, 0, 1)`), whose components may have at most
//! [`MAX_AXIS_BITS`] bits.

use super::components::parse_box;
use super::{joined_or_none, json_text, list, Format, Output};
use crate::field::QMal;
use crate::mechanism::boxed::range::{box_axis, box_range, BoxRange, MAX_AXIS_BITS};
use crate::mechanism::boxed::{self, BoxSpec};
use crate::mechanism::manifold::ManifoldBudget;
use crate::mechanism::range::{range, Range, RangeEnd};

/// Arguments of `limit`.
#[derive(clap::Args, Debug)]
pub struct LimitArgs {
    /// The rotation axis "AX, AY, AZ": exact expressions (1, sqrt(2), 1/2,
    /// 10^30) or decimals (0.25, exact); rational with --box. A rational
    /// axis is printed as the primitive integer vector of its direction.
    /// With --box each component of that vector may have at most 768
    /// bits, about 10^231 (exit 2 naming the budget past it).
    #[arg(long, allow_hyphen_values = true)]
    pub axis: String,
    /// A box "A, B, C" (positive rationals, each numerator and
    /// denominator below 2^100): the range of that box's mechanism
    /// (default: the paper's cube by its closed forms).
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with_all = ["mechanism", "parallelepiped"])]
    pub box_: Option<String>,
    /// A mechanism file (see `components --mechanism`): the range about the
    /// axis of any two frames, on the components through the start pose
    /// (BP) found by its case analysis (a box's file gives the box's
    /// answer). The axis must lie on such a component with a unique
    /// translation, and the start pose must be physical (each paired edge
    /// meeting its partner inside both segments).
    #[arg(long, conflicts_with = "parallelepiped")]
    pub mechanism: Option<String>,
    /// The parallelepiped "u1,u2,u3; v1,v2,v3; t1,t2,t3" (see `components
    /// --parallelepiped`): its range about the axis, as for `--mechanism`.
    #[arg(long, allow_hyphen_values = true)]
    pub parallelepiped: Option<String>,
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
    let given = match super::mechanism_file::mechanism_arg(a.mechanism.as_deref(), a.parallelepiped.as_deref()) {
        Ok(g) => g,
        Err(e) => return fail(e),
    };
    let from_file = match &given {
        Some((_, m)) if m.is_box() => super::mechanism_file::box_text(m),
        Some((label, m)) => return mechanism_range(label, m, &axis, a.format),
        None => None,
    };
    if a.box_.is_some() || from_file.is_some() {
        let spec = match numeric_box(a.box_.as_deref().or(from_file.as_deref())) {
            Ok(s) => s,
            Err(e) => return fail(e),
        };
        // The axis first (cheap): a bad or oversized axis is refused before
        // the box's analysis runs.
        if let Err(e) = box_axis(&QMal, &axis) {
            return fail(axis_message(e));
        }
        let r = match boxed::analyse(&spec, QMal, &ManifoldBudget::default()).and_then(|an| box_range(&an, &axis)) {
            Ok(r) => r,
            Err(e) => return fail(axis_message(e)),
        };
        let text = match a.format {
            Format::Json => json_text(&box_json(&r)),
            Format::Text => box_text(&spec, &r),
        };
        return Output::new(text, 0);
    }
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

/// `limit` on a mechanism that is not a box: its case analysis over Q
/// ([`boxed::analyse_mechanism`]), then the range of [`box_range`] on its
/// components through the start pose.
fn mechanism_range(label: &str, m: &crate::mechanism::Mechanism, axis: &[String; 3], format: Format) -> Output {
    let fail = |msg: String| Output::error("tetrapair limit", &msg, format);
    if let Err(e) = box_axis(&QMal, axis) {
        return fail(axis_message(e));
    }
    let r = match boxed::analyse_mechanism(m, QMal, &ManifoldBudget::default()).and_then(|an| box_range(&an, axis)) {
        Ok(r) => r,
        Err(e) => return fail(format!("{label}: {}", axis_message(e))),
    };
    let text = match format {
        Format::Json => {
            let mut v = box_json(&r);
            v["mechanism"] = serde_json::json!(label);
            json_text(&v)
        }
        Format::Text => {
            format!("mechanism: {label}\n{}", ranges_text(&r))
        }
    };
    Output::new(text, 0)
}

/// The message of a box range error; the bit budget of the axis is named
/// with the flag it concerns.
fn axis_message(e: crate::Error) -> String {
    match e {
        e @ crate::Error::BudgetExceeded { what: crate::error::BudgetKind::Bits, .. } => format!(
            "--axis: {e}: a component of the axis, as a primitive integer vector, may have at most {MAX_AXIS_BITS} bits (the exact range along it grows with them)"
        ),
        e => e.to_string(),
    }
}

/// Parse `--box` for a command that needs numeric sizes (exit 2 message
/// otherwise).
pub fn numeric_box(text: Option<&str>) -> Result<BoxSpec, String> {
    let spec = parse_box(text)?;
    if !spec.is_numeric() {
        return Err(format!(
            "--box: \"{}\" has symbolic sizes; this command needs positive rational sizes",
            spec.texts().join(", ")
        ));
    }
    Ok(spec)
}

/// The JSON answer; θ in degrees rounded to 6 decimals (display).
pub fn to_json<F: std::fmt::Display>(r: &Range<F>) -> serde_json::Value {
    let mut v = serde_json::to_value(r).expect("plain data serializes");
    v["theta_max_deg"] = serde_json::json!((r.theta_max_deg * 1e6).round() / 1e6);
    v
}

/// The JSON answer for a box: the keys of [`to_json`] and what else meets
/// at the end; θ rounded to 6 decimals (display), also in `alternatives`.
pub fn box_json(r: &BoxRange) -> serde_json::Value {
    let mut v = serde_json::to_value(r).expect("plain data serializes");
    v["theta_max_deg"] = to_json(&r.range)["theta_max_deg"].take();
    if !r.alternatives.is_empty() {
        v["alternatives"] = serde_json::Value::Array(r.alternatives.iter().map(box_json).collect());
    }
    v
}

/// The text answer.
pub fn to_text<F: std::fmt::Display>(r: &Range<F>) -> String {
    head(&r.family.to_string(), &r.axis, r.theta_max_deg, &r.tan_half, &r.ends_at)
}

/// The three lines every range answer starts with (the cube's and a box's);
/// the vertex coincidences at the end in parentheses, when there are any
/// (an end by an edge contact or parallel edges has none: the lines after
/// name what meets).
fn head(family: &str, axis: &[String], theta: f64, tan_half: &str, end: &RangeEnd) -> String {
    let coincident =
        if end.coincident.is_empty() { String::new() } else { format!(" ({})", end.coincident.join(", ")) };
    format!(
        "family: {family}; axis: ({})\ntheta_max = {theta:.6} deg, tan(theta/2) = {tan_half}\nends at: {}{coincident}\n",
        axis.join(", "),
        end.kind,
    )
}

/// The text answer for a box: the lines of [`to_text`], then the contacts
/// at a segment end and the exact checks either side of the end.
pub fn box_text(spec: &BoxSpec, r: &BoxRange) -> String {
    let mut out = format!("box: {}\n", spec.texts().join(" x "));
    out += &ranges_text(r);
    out
}

/// The range and every other motion about the same axis.
fn ranges_text(r: &BoxRange) -> String {
    let mut out = box_range_text(r);
    for alt in &r.alternatives {
        out += "another motion about this axis:\n";
        out += &box_range_text(alt);
    }
    out
}

fn box_range_text(r: &BoxRange) -> String {
    let mut out = to_text(&r.range);
    out += &format!("contacts at a segment end: {}\n", joined_or_none(&r.contacts_at_end));
    if !r.parallel_at_end.is_empty() {
        out += &format!("parallel edges at the end: {}\n", r.parallel_at_end.join(", "));
    }
    if let (Some(i), Some(o)) = (r.range.physical_just_inside, r.range.not_physical_just_outside) {
        let yn = |b: bool| if b { "yes" } else { "no" };
        out += &format!("physical just inside: {}; not physical just outside: {}\n", yn(i), yn(o));
    }
    out
}
