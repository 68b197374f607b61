//! The paper's claims C01–C21, read from `data/CLAIMS.md` (a copy of
//! `../shared/paper/CLAIMS.md`, checked equal by a test) at compile time.
//!
//! Only identifiers, sections and statements come from the file: verdicts
//! never do.

use crate::error::{Error, Result};
use serde::Serialize;

/// The claims file, embedded.
pub const CLAIMS_MD: &str = include_str!("../../data/CLAIMS.md");

/// One claim of the paper.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Claim {
    /// Identifier, `C01` … `C21`.
    pub id: String,
    /// Section of the paper, as printed in brackets (`4.2`, `3, 4.4`).
    pub section: String,
    /// The statement, whitespace folded.
    pub statement: String,
}

/// Parse the claim list of a CLAIMS.md text: items `- Cnn [section] text`,
/// continued on indented lines.
pub fn parse_claims(md: &str) -> Vec<Claim> {
    let mut out: Vec<Claim> = Vec::new();
    let mut current: Option<Claim> = None;
    for line in md.lines() {
        let t = line.trim_start();
        let is_item = t.starts_with("- C") && t.len() > 5 && t[3..5].bytes().all(|b| b.is_ascii_digit());
        if is_item {
            if let Some(c) = current.take() {
                out.push(c);
            }
            let id = t[2..5].to_string();
            let rest = t[5..].trim_start();
            let (section, statement) = match rest.strip_prefix('[').and_then(|r| r.split_once(']')) {
                Some((s, st)) => (s.trim().to_string(), st.trim().to_string()),
                None => (String::new(), rest.to_string()),
            };
            current = Some(Claim { id, section, statement });
        } else if let Some(c) = current.as_mut() {
            if line.starts_with("  ") && !t.is_empty() {
                c.statement.push(' ');
                c.statement.push_str(t);
            } else {
                out.push(current.take().expect("some"));
            }
        }
    }
    out.extend(current);
    out
}

/// All claims of the paper, in identifier order.
pub fn all_claims() -> Vec<Claim> {
    parse_claims(CLAIMS_MD)
}

/// The claim with identifier `id` (case-insensitive, `c3` and `C03` both
/// accepted), or [`Error::UnknownClaim`].
pub fn claim(id: &str) -> Result<Claim> {
    let claims = all_claims();
    let unknown = || {
        let name = |c: Option<&Claim>| c.map_or_else(|| "none".to_string(), |c| c.id.clone());
        Error::UnknownClaim { id: id.to_string(), first: name(claims.first()), last: name(claims.last()) }
    };
    let norm = normalize_id(id).ok_or_else(unknown)?;
    claims.iter().find(|c| c.id == norm).cloned().ok_or_else(unknown)
}

/// `c3` → `C03`; `None` if not of the form `C<number>`.
pub fn normalize_id(id: &str) -> Option<String> {
    let rest = id.strip_prefix('C').or_else(|| id.strip_prefix('c'))?;
    let n: u32 = rest.parse().ok()?;
    Some(format!("C{n:02}"))
}
