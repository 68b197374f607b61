//! `tetrapair poses`: the exact catalog of singular poses
//! ([`crate::mechanism::poses::catalog`]), as text or JSON; with `--box
//! "A, B, C"` the catalog of that box ([`crate::mechanism::boxed::poses`]:
//! BP, the half-turns, the ends of the range from BP along the principal
//! directions of every component through BP).

use super::limit::numeric_box;
use super::{joined_or_none, json_text, Format, Output};
use crate::field::QMal;
use crate::mechanism::boxed::poses::{box_catalog, BoxCatalog};
use crate::mechanism::manifold::ManifoldBudget;
use crate::mechanism::poses::axis::{catalog_view, CatalogView};
use crate::mechanism::poses::catalog::catalog;

/// Arguments of `poses`.
#[derive(clap::Args, Debug)]
pub struct PosesArgs {
    /// A box "A, B, C" (positive rationals): the catalog of that box
    /// (default: the paper's cube by its closed forms).
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with_all = ["mechanism", "parallelepiped"])]
    pub box_: Option<String>,
    /// A mechanism file (see `components --mechanism`): the catalog of any
    /// two frames (a box's file gives the box's): the start pose BP, the
    /// half-turns, and the ends of the range from BP along the directions
    /// {-1, 0, 1}^3, P's edges and the vertices of P and Q that lie on a
    /// component through BP about fixed axes.
    #[arg(long, conflicts_with = "parallelepiped")]
    pub mechanism: Option<String>,
    /// The parallelepiped "u1,u2,u3; v1,v2,v3; t1,t2,t3" (see `components
    /// --parallelepiped`): its catalog, as for `--mechanism`.
    #[arg(long, allow_hyphen_values = true)]
    pub parallelepiped: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Not an option of `poses` (hidden): accepted only to say that it
    /// belongs to `tetrapair pose`.
    #[arg(long, hide = true, allow_hyphen_values = true)]
    pub axis: Option<String>,
    /// Hidden, as `axis`.
    #[arg(long, hide = true, allow_hyphen_values = true)]
    pub angle: Option<String>,
    /// Hidden, as `axis`.
    #[arg(long, hide = true, allow_hyphen_values = true)]
    pub tan_half: Option<String>,
}

/// Run `poses`.
pub fn run(a: &PosesArgs) -> Output {
    if a.axis.is_some() || a.angle.is_some() || a.tan_half.is_some() {
        let msg = "--axis, --angle and --tan-half belong to `tetrapair pose` (one pose); `poses` prints the catalog";
        return Output::error("tetrapair poses", msg, a.format);
    }
    let given = match super::mechanism_file::mechanism_arg(a.mechanism.as_deref(), a.parallelepiped.as_deref()) {
        Ok(g) => g,
        Err(e) => return Output::error("tetrapair poses", &e, a.format),
    };
    let from_file = match &given {
        Some((_, m)) if m.is_box() => super::mechanism_file::box_text(m),
        Some((label, m)) => return mechanism_poses(label, m, a.format),
        None => None,
    };
    if a.box_.is_some() || from_file.is_some() {
        let fail = |msg: String| Output::error("tetrapair poses", &msg, a.format);
        let spec = match numeric_box(a.box_.as_deref().or(from_file.as_deref())) {
            Ok(s) => s,
            Err(e) => return fail(e),
        };
        let cat = match crate::mechanism::boxed::analyse(&spec, QMal, &ManifoldBudget::default())
            .and_then(|an| box_catalog(&an))
        {
            Ok(c) => c,
            Err(e) => return fail(e.to_string()),
        };
        let text = match a.format {
            Format::Json => json_text(&box_json(&cat)),
            Format::Text => box_text(&cat),
        };
        return Output::new(text, 0);
    }
    let view = match catalog(crate::field::QMal) {
        Ok(c) => catalog_view(&c),
        Err(e) => return Output::error("tetrapair poses", &e.to_string(), a.format),
    };
    let text = match a.format {
        Format::Json => json_text(&view),
        Format::Text => to_text(&view),
    };
    Output::new(text, 0)
}

/// `poses` on a mechanism that is not a box: its case analysis over Q
/// ([`crate::mechanism::boxed::analyse_mechanism`]), then the catalog of
/// [`box_catalog`].
fn mechanism_poses(label: &str, m: &crate::mechanism::Mechanism, format: Format) -> Output {
    let fail = |msg: String| Output::error("tetrapair poses", &format!("{label}: {msg}"), format);
    let cat = match crate::mechanism::boxed::analyse_mechanism(m, QMal, &ManifoldBudget::default())
        .and_then(|an| box_catalog(&an))
    {
        Ok(c) => c,
        Err(e) => return fail(e.to_string()),
    };
    let text = match format {
        Format::Json => {
            let mut v = box_json(&cat);
            v["mechanism"] = serde_json::json!(label);
            json_text(&v)
        }
        Format::Text => format!("mechanism: {label}\n{}", poses_text(&cat)),
    };
    Output::new(text, 0)
}

/// One line per distinct pose.
pub fn to_text(v: &CatalogView) -> String {
    let mut out = String::new();
    for p in &v.poses {
        let coincident =
            if p.coincident.is_empty() { "no coincident vertices".to_string() } else { p.coincident.join(", ") };
        out += &format!(
            "{:<22} {:<4} q = ({}); b = ({}); {}; physical: {}\n",
            p.name,
            p.class,
            p.quaternion.join(", "),
            p.b.join(", "),
            coincident,
            p.physical
        );
    }
    out
}

/// The JSON of a box's catalog; angles rounded to 6 decimals (display).
pub fn box_json(c: &BoxCatalog) -> serde_json::Value {
    let mut v = serde_json::to_value(c).expect("plain data serializes");
    for (p, pv) in c.poses.iter().zip(v["poses"].as_array_mut().expect("an array")) {
        if let Some(t) = p.theta_deg {
            pv["theta_deg"] = serde_json::json!((t * 1e6).round() / 1e6);
        }
    }
    v
}

/// The text of a box's catalog: one block per pose.
pub fn box_text(c: &BoxCatalog) -> String {
    format!("box: {}; {}", c.box_.join(" x "), poses_text(c))
}

/// The pose count and one block per pose (a box's or any mechanism's).
fn poses_text(c: &BoxCatalog) -> String {
    let mut out = format!("{} poses\n", c.poses.len());
    let opt = |b: Option<bool>| b.map_or("not built exactly".to_string(), |b| b.to_string());
    for p in &c.poses {
        out += &format!("{:<30} {:<10} on {}\n", p.name, p.class, p.component);
        if let (Some(t), Some(th)) = (&p.tan_half, p.theta_deg) {
            out += &format!("  theta = {th:.6} deg, tan(theta/2) = {t}\n");
        }
        match (&p.quaternion, &p.b) {
            (Some(q), Some(b)) => out += &format!("  q = ({}); b = ({})\n", q.join(", "), b.join(", ")),
            (Some(q), None) => out += &format!("  q = ({})\n", q.join(", ")),
            _ => {}
        }
        out += &format!(
            "  coincident: {}; at a segment end: {}; physical: {}\n",
            joined_or_none(&p.coincident),
            joined_or_none(&p.at_endpoint),
            opt(p.physical)
        );
        if p.translation_dimension > 0 {
            out += &format!("  (b = 0 of a {}-dimensional family of translations)\n", p.translation_dimension);
        }
    }
    if !c.not_fixed_axis.is_empty() {
        out += &format!("components through BP not about fixed axes: {}\n", c.not_fixed_axis.join(", "));
    }
    out
}
