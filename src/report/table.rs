//! The verdict table as plain text: one line per claim, columns claim,
//! verdict, method, exact/numeric, seconds. Deterministic; with timings off
//! it is fit for snapshots.

use super::math::plain;
use crate::proof::{Block, FamilyOutcome, VerifyReport};
use std::fmt::Write;

/// The progress line printed when a family finishes.
pub fn family_line(o: &FamilyOutcome) -> String {
    let (n, failed) = o.obligation_counts();
    let status = if failed == 0 { "ok" } else { "FAILED" };
    format!(
        "[{status}] {:<20} {:>3} claims, {:>4} obligations, {failed} failed, {:.3} s",
        o.family,
        o.claims.len(),
        n,
        o.seconds
    )
}

/// The verdict table. `timings` adds the seconds column.
pub fn verdict_table(r: &VerifyReport, timings: bool) -> String {
    let mut out = String::new();
    let method_w = r.claims.iter().map(|c| c.method().chars().count()).max().unwrap_or(6).clamp(6, 48);
    let _ = write!(out, "{:<5} {:<9} {:<method_w$} {:<7}", "claim", "verdict", "method", "exact");
    if timings {
        let _ = write!(out, " {:>9}", "seconds");
    }
    out.push('\n');
    // Claims outside `--claim` are listed as open with the reason
    // `NOT_RUN`; the table says `not run` for them, and the count line
    // names them apart, so that "open" counts only claims that ran and
    // stayed undecided.
    let not_run = |c: &&crate::proof::ClaimResult| c.finding() == crate::proof::family::NOT_RUN;
    for c in &r.claims {
        let method: String = c.method().chars().take(method_w).collect();
        let verdict = if not_run(&c) { "not run".to_string() } else { c.verdict().to_string() };
        let _ = write!(out, "{:<5} {:<9} {:<method_w$} {:<7}", c.id(), verdict, method, c.exactness().to_string());
        if timings {
            let _ = write!(out, " {:>9.4}", c.seconds());
        }
        out.push('\n');
    }
    let count = |v: crate::proof::Verdict| r.claims.iter().filter(|c| c.verdict() == v && !not_run(c)).count();
    use crate::proof::Verdict::*;
    let (total, failed) = r.obligation_totals();
    let skipped = r.claims.iter().filter(not_run).count();
    let _ = write!(
        out,
        "{} proved, {} corrected, {} refuted, {} open; {} obligations, {} failed",
        count(Proved),
        count(Corrected),
        count(Refuted),
        count(Open),
        total,
        failed
    );
    if skipped > 0 {
        let _ = write!(out, "; {skipped} not run (outside --claim)");
    }
    out.push('\n');
    for c in &r.claims {
        if let Some(n) = c.readings_note() {
            let _ = writeln!(out, "{}: {n}", c.id());
        }
    }
    out
}

/// The findings of each decided claim (and reasons of open ones), one
/// paragraph per claim.
pub fn findings(r: &VerifyReport) -> String {
    let mut out = String::new();
    for c in &r.claims {
        let _ = writeln!(out, "{} {}: {}", c.id(), c.verdict(), plain(c.finding()));
        for rd in c.readings() {
            let head = if rd.headline() { " (headline)" } else { "" };
            let _ = writeln!(out, "    reading {}{head}: {}: {}", rd.name(), rd.verdict(), plain(rd.finding()));
        }
        for b in c.details() {
            match b {
                Block::List { title, items } => {
                    let _ = writeln!(out, "    {title}:");
                    for i in items {
                        let _ = writeln!(out, "      - {}", plain(i));
                    }
                }
                Block::Table { title, head, rows } => {
                    let _ = writeln!(out, "    {title} ({}):", head.join(" | "));
                    for r in rows {
                        let cells: Vec<String> = r.iter().map(|x| plain(x)).collect();
                        let _ = writeln!(out, "      {}", cells.join(" | "));
                    }
                }
            }
        }
        for f in c.facts() {
            let _ = writeln!(out, "    fact: {}: {}", f.statement(), f.value());
        }
        for o in c.obligations().iter().filter(|o| !o.checked()) {
            let _ = writeln!(out, "    FAILED obligation: {}", o.statement());
        }
    }
    out
}
