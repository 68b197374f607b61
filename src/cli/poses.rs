//! `tetrapair poses`: the exact catalog of singular poses
//! ([`crate::mechanism::poses::catalog`]), as text or JSON.

use super::{json_text, Format, Output};
use crate::mechanism::poses::axis::{catalog_view, CatalogView};
use crate::mechanism::poses::catalog::catalog;

/// Arguments of `poses`.
#[derive(clap::Args, Debug)]
pub struct PosesArgs {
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
