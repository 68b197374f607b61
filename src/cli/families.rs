//! `tetrapair families`: the proof families and the claims each decides,
//! as an aligned table.

use super::Output;
use crate::proof::registry;

/// Run `families`.
pub fn run() -> Output {
    let fams = registry::families();
    let rows: Vec<[String; 3]> =
        fams.iter().map(|f| [f.name.to_string(), f.claims.join(","), f.description.to_string()]).collect();
    let header = ["family".to_string(), "claims".to_string(), "what it proves".to_string()];
    let width = |c: usize| rows.iter().chain([&header]).map(|r| r[c].chars().count()).max().unwrap_or(0);
    let (w0, w1) = (width(0), width(1));
    let mut out = String::new();
    for r in [&header].into_iter().chain(&rows) {
        out += &format!("{:<w0$}  {:<w1$}  {}\n", r[0], r[1], r[2]);
    }
    Output::new(out, 0)
}
