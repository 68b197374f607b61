//! The errata table: every equation of the paper, as printed or read in
//! `data/EQUATIONS.md` (a copy of `../shared/paper/EQUATIONS.md`, embedded),
//! beside what the toolkit derived and its status: the verdict of the claim
//! covering it, or the claim's own verdict of that equation where the claim
//! rules on its equations one by one ([`crate::proof::EquationVerdict`]).
//!
//! Canonical form: one [`Entry`] per *defining block* of EQUATIONS.md (a
//! bullet or paragraph that introduces one or more equation labels such as
//! `(1a)` or `(6)`), in file order; labels listed in the order they appear,
//! ranges `(1g)–(1l)` expanded. A label is defined by the block that begins
//! with it when there is one (a later bullet `- (1e) …` wins over an earlier
//! mention), else by the first block that names it.
//!
//! **Invariant:** every label `(1a)`–`(1l)`, `(2)`–`(19)` is defined by
//! exactly one entry, and every entry names the claims covering its labels.

use crate::proof::{Verdict, VerifyReport};
use serde::Serialize;

/// EQUATIONS.md, embedded.
pub const EQUATIONS_MD: &str = include_str!("../../data/EQUATIONS.md");

/// Which claim covers an equation label (the lead's mapping of the paper's
/// equations onto the claims of CLAIMS.md), or `None` for an unknown label.
pub fn claim_of(label: &str) -> Option<&'static str> {
    let (num, letter) = split_label(label)?;
    Some(match (num, letter) {
        (1, Some('a'..='f')) => "C01",
        (1, Some('g'..='l')) => "C02",
        (2..=4, None) => "C12",
        (5, None) => "C18",
        (6..=9 | 12, None) => "C09",
        (10 | 11, None) => "C08",
        (13..=15, None) => "C10",
        (16..=19, None) => "C11",
        _ => return None,
    })
}

/// Every equation label of the paper, in order: `1a` … `1l`, `2` … `19`.
pub fn all_labels() -> Vec<String> {
    let mut v: Vec<String> = ('a'..='l').map(|c| format!("1{c}")).collect();
    v.extend((2..=19).map(|n| n.to_string()));
    v
}

fn split_label(label: &str) -> Option<(u32, Option<char>)> {
    let digits: String = label.chars().take_while(|c| c.is_ascii_digit()).collect();
    let rest: Vec<char> = label[digits.len()..].chars().collect();
    let num = digits.parse().ok()?;
    match rest.as_slice() {
        [] => Some((num, None)),
        [c] if c.is_ascii_lowercase() => Some((num, Some(*c))),
        _ => None,
    }
}

/// One block of EQUATIONS.md: its section heading and folded text (bold
/// markers removed, code lines joined with ` ; `).
#[derive(Clone, Debug, PartialEq, Eq)]
struct Block {
    section: String,
    text: String,
}

fn blocks(md: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut section = String::new();
    let mut cur: Option<Block> = None;
    for line in md.lines() {
        let t = line.trim();
        let is_bullet = t.starts_with("- ") && line.len() - line.trim_start().len() <= 2;
        if let Some(h) = t.strip_prefix("## ") {
            out.extend(cur.take());
            section = h.trim().to_string();
        } else if t.is_empty() || t.starts_with('#') {
            // A blank line ends a paragraph but not a bullet (bullets may
            // carry indented code blocks after a blank line).
            if cur.as_ref().is_some_and(|b| !b.text.starts_with("- ")) {
                out.extend(cur.take());
            }
        } else if is_bullet {
            out.extend(cur.take());
            cur = Some(Block { section: section.clone(), text: t.to_string() });
        } else if let Some(b) = cur.as_mut().filter(|_| line.starts_with(' ')) {
            if line.starts_with("      ") {
                // A code line (matrix row) inside a bullet.
                b.text.push_str(if b.text.ends_with(':') { " " } else { " ; " });
                b.text.push_str(&t.split_whitespace().collect::<Vec<_>>().join(" "));
            } else {
                b.text.push(' ');
                b.text.push_str(t);
            }
        } else {
            // An unindented line: continues a paragraph, else starts one.
            match cur.as_mut().filter(|b| !b.text.starts_with("- ")) {
                Some(b) => {
                    b.text.push(' ');
                    b.text.push_str(t);
                }
                None => {
                    out.extend(cur.take());
                    cur = Some(Block { section: section.clone(), text: t.to_string() });
                }
            }
        }
    }
    out.extend(cur);
    for b in &mut out {
        b.text = b.text.replace("**", "");
    }
    out
}

/// The labels in a text, in order, with the byte offset of each: `(1a)`,
/// `(12)`, ranges `(1g)–(1l)` expanded.
fn labels_in(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'(' {
            if let Some(end) = text[i + 1..].find(')') {
                let inner = &text[i + 1..i + 1 + end];
                if claim_of(inner).is_some() {
                    let after = &text[i + 2 + end..];
                    // A range `(1g)–(1l)`.
                    if let Some(rest) = after.strip_prefix("–(") {
                        if let Some(e2) = rest.find(')') {
                            let hi = &rest[..e2];
                            if let (Some((n1, Some(a))), Some((n2, Some(b)))) = (split_label(inner), split_label(hi)) {
                                if n1 == n2 {
                                    for c in a..=b {
                                        out.push((i, format!("{n1}{c}")));
                                    }
                                    i += 2 + end + "–(".len() + e2 + 1;
                                    continue;
                                }
                            }
                        }
                    }
                    out.push((i, inner.to_string()));
                    i += end + 2;
                    continue;
                }
            }
        }
        i += 1;
    }
    out
}

/// How EQUATIONS.md marks the reading of an equation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Reading {
    /// The scan reads cleanly.
    Clear,
    /// The most plausible reading of damaged print.
    Reading,
    /// Lost in the scan.
    Lost,
    /// No marker in the block.
    Unmarked,
}

impl Reading {
    /// The marker's word: `clear`, `reading`, `lost`, `unmarked`.
    pub fn as_str(self) -> &'static str {
        match self {
            Reading::Clear => "clear",
            Reading::Reading => "reading",
            Reading::Lost => "lost",
            Reading::Unmarked => "unmarked",
        }
    }
}

/// One row of the errata table.
#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    /// The equation labels defined here (`1a`, `6`, …).
    pub labels: Vec<String>,
    /// The section heading of EQUATIONS.md.
    pub section: String,
    /// How the print was read.
    pub reading: Reading,
    /// The printed (or read) form, as transcribed.
    pub printed: String,
    /// The derived formulas that correspond (canonical text), if the run
    /// derived any.
    pub derived: Vec<String>,
    /// The claims covering the labels.
    pub claims: Vec<String>,
    /// The verdict of each covering claim, in the order of `claims`.
    pub verdicts: Vec<Verdict>,
    /// The status of each equation of `labels`, in their order: the
    /// covering claim's verdict of that equation where the claim rules on
    /// it by itself ([`crate::proof::ClaimResult::equation`]), else the
    /// claim's verdict.
    pub status: Vec<Verdict>,
    /// A sentence: what the verdicts say about this equation.
    pub note: String,
}

impl Entry {
    /// The status column: each distinct status of the row's equations.
    pub fn status_text(&self) -> String {
        let mut v: Vec<String> = Vec::new();
        for s in &self.status {
            if !v.contains(&s.to_string()) {
                v.push(s.to_string());
            }
        }
        v.join(", ")
    }
}

/// The defining blocks of EQUATIONS.md with their labels.
fn defining_blocks() -> Vec<(Block, Vec<String>)> {
    let bs: Vec<Block> = blocks(EQUATIONS_MD);
    let found: Vec<Vec<(usize, String)>> = bs.iter().map(|b| labels_in(&b.text)).collect();
    let starts = |b: &Block, l: &[(usize, String)], lab: &str| {
        l.iter().any(|(at, x)| x == lab && b.text[..*at].trim_start_matches("- ").trim().is_empty())
    };
    let mut owner: Vec<(String, usize)> = Vec::new();
    for lab in all_labels() {
        let leading = (0..bs.len()).find(|&i| starts(&bs[i], &found[i], &lab));
        let first = (0..bs.len()).find(|&i| found[i].iter().any(|(_, x)| *x == lab));
        if let Some(i) = leading.or(first) {
            owner.push((lab, i));
        }
    }
    let mut out = Vec::new();
    for (i, b) in bs.iter().enumerate() {
        let labs: Vec<String> = found[i]
            .iter()
            .filter(|(_, x)| owner.iter().any(|(l, o)| l == x && *o == i))
            .map(|(_, x)| x.clone())
            .fold(Vec::new(), |mut v, x| {
                if !v.contains(&x) {
                    v.push(x);
                }
                v
            });
        if !labs.is_empty() {
            out.push((b.clone(), labs));
        }
    }
    out
}

/// The derived formulas of `r` that correspond to an entry: for a
/// coplanarity equation (1a)–(1f), the derived volume condition of the pair
/// whose Q indices occur in the printed form; for (13), the derived type I
/// translations; for (18), the derived type 3 translations.
fn derived_for(labels: &[String], printed: &str, r: &VerifyReport) -> Vec<String> {
    let named = |prefix: &str| -> Vec<String> {
        r.formulas.iter().filter(|f| f.name.starts_with(prefix)).map(|f| format!("{}: ${}$", f.name, f.text)).collect()
    };
    let mut out = Vec::new();
    for l in labels {
        match split_label(l) {
            Some((1, Some('a'..='f'))) => {
                let eq = printed.split_once(')').map(|x| x.1).unwrap_or(printed);
                // Indices of the unknowns xi, yi, zi: digits that follow a letter.
                let mut qs: Vec<char> = eq
                    .char_indices()
                    .filter(|(i, c)| ('1'..='4').contains(c) && *i > 0 && eq[..*i].ends_with(['x', 'y', 'z']))
                    .map(|(_, c)| c)
                    .collect();
                qs.sort_unstable();
                qs.dedup();
                if let [t, u] = qs.as_slice() {
                    out.extend(named("coplanarity ").into_iter().filter(|f| f.contains(&format!("|Q{t}Q{u}:"))));
                }
            }
            Some((13, None)) => out.extend(named("b type I ")),
            Some((18, None)) => out.extend(named("b type 3 ")),
            _ => {}
        }
    }
    out
}

/// The errata table of a verify run.
///
/// A block without a marker inherits the marker of the paragraph that
/// introduces it in the same section ("Printed forms **[reading]**" for
/// (1a)–(1f)).
pub fn errata(r: &VerifyReport) -> Vec<Entry> {
    let all = blocks(EQUATIONS_MD);
    let marker = |text: &str| {
        if text.contains("[lost]") {
            Reading::Lost
        } else if text.contains("[reading]") {
            Reading::Reading
        } else if text.contains("[clear]") {
            Reading::Clear
        } else {
            Reading::Unmarked
        }
    };
    defining_blocks()
        .into_iter()
        .map(|(b, labels)| {
            let mut reading = marker(&b.text);
            if reading == Reading::Unmarked {
                let at = all.iter().position(|x| *x == b).unwrap_or(0);
                reading = all[..at]
                    .iter()
                    .rev()
                    .take_while(|x| x.section == b.section)
                    .map(|x| marker(&x.text))
                    .find(|m| *m != Reading::Unmarked)
                    .unwrap_or(Reading::Unmarked);
            }
            let printed = b.text.trim_start_matches("- ").to_string();
            let mut claims: Vec<String> = Vec::new();
            for l in &labels {
                let c = claim_of(l).expect("labels are known").to_string();
                if !claims.contains(&c) {
                    claims.push(c);
                }
            }
            let verdicts: Vec<Verdict> = claims
                .iter()
                .map(|c| r.claims.iter().find(|x| x.id() == c.as_str()).map_or(Verdict::Open, |x| x.verdict()))
                .collect();
            let note = claims
                .iter()
                .zip(&verdicts)
                .map(|(c, v)| match v {
                    Verdict::Open => format!("{c} is open: this equation is not yet checked."),
                    Verdict::Proved => format!("{c} proved: the equation holds as read."),
                    Verdict::Corrected => {
                        format!(
                            "{c} corrected: part of {c} holds only after a correction; its finding says which part."
                        )
                    }
                    Verdict::Refuted => format!("{c} refuted: the equation as read is false."),
                })
                .collect::<Vec<_>>()
                .join(" ");
            let own: Vec<Option<(Verdict, String)>> = labels
                .iter()
                .map(|l| {
                    let c = claim_of(l).expect("labels are known");
                    r.claims
                        .iter()
                        .find(|x| x.id() == c)
                        .and_then(|x| x.equation(l))
                        .map(|e| (e.verdict(), e.reason().to_string()))
                })
                .collect();
            let status: Vec<Verdict> = labels
                .iter()
                .zip(&own)
                .map(|(l, o)| match o {
                    Some((v, _)) => *v,
                    None => {
                        let c = claim_of(l).expect("labels are known");
                        claims.iter().zip(&verdicts).find(|(x, _)| x.as_str() == c).map_or(Verdict::Open, |(_, v)| *v)
                    }
                })
                .collect();
            let note = if own.iter().all(|o| o.is_some()) {
                let parts: Vec<String> = labels
                    .iter()
                    .zip(&own)
                    .map(|(l, o)| {
                        let (v, why) = o.as_ref().expect("all some");
                        format!("({l}) {v}: {why}.")
                    })
                    .collect();
                let whole: Vec<String> =
                    claims.iter().zip(&verdicts).map(|(c, v)| format!("{c} as a whole: {v}.")).collect();
                format!("{} {}", parts.join(" "), whole.join(" "))
            } else {
                note
            };
            let derived = derived_for(&labels, &printed, r);
            Entry { labels, section: b.section, reading, printed, derived, claims, verdicts, status, note }
        })
        .collect()
}
