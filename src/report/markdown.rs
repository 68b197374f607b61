//! `report.md`: the verdict table of claims C01–C21, each claim's statement
//! and finding, every derived formula in LaTeX (`$$…$$`), the errata table
//! and the figures.
//!
//! Canonical form: sections in the fixed order verdicts, claims, formulas,
//! errata, figures; claims in identifier order, formulas in family order;
//! table cells escaped (`|` → `\|`, line breaks folded). Without timings the
//! text is deterministic and fit for snapshots.

use super::errata::Entry;
use super::math::{markdown_inline as md, unicode};
use super::svg::Figure;
use crate::proof::{all_claims, Block, VerifyReport};
use std::fmt::Write;

/// Escape a Markdown table cell.
pub fn cell(s: &str) -> String {
    s.replace('\\', "\\\\").replace('|', "\\|").replace('\n', " ")
}

/// The summary line: counts of verdicts and obligations.
pub fn summary(r: &VerifyReport) -> String {
    use crate::proof::Verdict::*;
    let count = |v| r.claims.iter().filter(|c| c.verdict() == v).count();
    let (total, failed) = r.obligation_totals();
    format!(
        "{} proved, {} corrected, {} refuted, {} open; {total} obligations, {failed} failed",
        count(Proved),
        count(Corrected),
        count(Refuted),
        count(Open)
    )
}

/// The whole `report.md`. `timings` adds the seconds column.
pub fn render(r: &VerifyReport, errata: &[Entry], figures: &[Figure], timings: bool) -> String {
    let claims = all_claims();
    let mut o = String::new();
    o.push_str("# tetrapair: verification report\n\n");
    o.push_str(
        "Exact verification of P. J. Zsombor-Murray and A. Hyder, \"An equilateral tetrahedral mechanism\", \
         Robotics and Autonomous Systems 9 (1992) 227–236. Every verdict is computed; `open` means not yet decided.\n\n",
    );
    o.push_str("## Verdicts\n\n");
    if timings {
        o.push_str("| claim | verdict | method | exact/numeric | seconds |\n|---|---|---|---|---:|\n");
    } else {
        o.push_str("| claim | verdict | method | exact/numeric |\n|---|---|---|---|\n");
    }
    for c in &r.claims {
        let verdict = match c.readings_note() {
            Some(n) => format!("**{}** ({})", c.verdict(), cell(&md(&n))),
            None => format!("**{}**", c.verdict()),
        };
        let _ = write!(o, "| {} | {verdict} | {} | {} |", c.id(), cell(&md(c.method())), c.exactness());
        if timings {
            let _ = write!(o, " {:.4} |", c.seconds());
        }
        o.push('\n');
    }
    let _ = writeln!(o, "\n{}\n", summary(r));
    o.push_str("## Claims\n\n");
    for c in &r.claims {
        let claim = claims.iter().find(|x| x.id == c.id());
        let section = claim.map_or(String::new(), |x| format!(" [§{}]", x.section));
        let _ = writeln!(o, "### {}{section}: {}\n", c.id(), c.verdict());
        if let Some(x) = claim {
            let _ = writeln!(o, "> {}\n", x.statement);
        }
        let _ = writeln!(o, "**Finding.** {}\n", md(c.finding()));
        for rd in c.readings() {
            let head = if rd.headline() { ", the headline verdict" } else { "" };
            let _ = writeln!(o, "- **Reading {}: {}**{head}. {}", rd.name(), rd.verdict(), md(rd.finding()));
            if let Some(w) = rd.witness() {
                let point: Vec<String> = w.point.iter().map(|(n, v)| format!("{n} = {v}")).collect();
                let _ = writeln!(o, "  Witness: at {}, {} = {}.", md(&point.join(", ")), md(&w.what), md(&w.value));
            }
        }
        if !c.readings().is_empty() {
            o.push('\n');
        }
        for f in c.facts() {
            let _ = writeln!(o, "- Fact (not an obligation): {}: {}", md(f.statement()), md(f.value()));
        }
        if !c.facts().is_empty() {
            o.push('\n');
        }
        for b in c.details() {
            block(&mut o, b);
        }
        let checked = c.obligations().iter().filter(|x| x.checked()).count();
        let _ = writeln!(o, "Obligations: {checked} of {} checked ({}).\n", c.obligations().len(), md(c.method()));
        for ob in c.obligations().iter().filter(|x| !x.checked()) {
            let _ = writeln!(o, "- FAILED: {}", md(ob.statement()));
        }
    }
    o.push_str("## Derived formulas\n\n");
    for f in &r.formulas {
        let _ = writeln!(o, "**{}**\n\n$$\n{}\n$$\n", md(&f.name), f.latex);
    }
    o.push_str("## Errata\n\n");
    o.push_str(
        "Each equation of the paper as printed or read (EQUATIONS.md), beside what the toolkit derived and its \
         status: the verdict of the claim covering it, or the claim's verdict of this equation where it rules on \
         each equation by itself.\n\n",
    );
    o.push_str("| equation | reading | printed / read form | derived | claim | verdict |\n|---|---|---|---|---|---|\n");
    for e in errata {
        let labels: Vec<String> = e.labels.iter().map(|l| format!("({l})")).collect();
        let derived = if e.derived.is_empty() {
            "—".to_string()
        } else {
            e.derived.iter().map(|d| md(d)).collect::<Vec<_>>().join("; ")
        };
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} | {} |",
            labels.join(" "),
            e.reading.as_str(),
            cell(&e.printed),
            cell(&derived),
            e.claims.join(", "),
            cell(&format!("{} — {}", e.status_text(), md(&e.note)))
        );
    }
    if let Some(t) = r.data.topology() {
        topology_section(&mut o, t);
    }
    o.push_str("\n## Figures\n\n");
    for f in figures {
        let _ = writeln!(o, "![{}](figures/{})\n\n*{}*\n", f.name, f.name, md(&f.caption));
    }
    o
}

/// A list or table of a finding, in Markdown.
pub fn block(o: &mut String, b: &Block) {
    match b {
        Block::List { title, items } => {
            let _ = writeln!(o, "*{}:*\n", md(title));
            for i in items {
                let _ = writeln!(o, "- {}", md(i));
            }
        }
        Block::Table { title, head, rows } => {
            let _ = writeln!(o, "*{}:*\n", md(title));
            let _ = writeln!(o, "| {} |", head.iter().map(|h| cell(&md(h))).collect::<Vec<_>>().join(" | "));
            let _ = writeln!(o, "|{}", "---|".repeat(head.len()));
            for r in rows {
                let _ = writeln!(o, "| {} |", r.iter().map(|c| cell(&md(c))).collect::<Vec<_>>().join(" | "));
            }
        }
    }
    o.push('\n');
}

/// The topology section: nodes by class, the checked edges, the components
/// of the graph and of the complete real motions (from the topology data).
fn topology_section(o: &mut String, t: &crate::proof::TopologyData) {
    o.push_str("\n## Topology\n\n");
    o.push_str(
        "Nodes: the exact catalog of singular poses and the translated CBPs where the type 2 motions from a CBP \
         start. Edges: closed-form motions, each evaluated exactly at its source and target parameters in \
         Q(√2, √3) and compared with both poses' labelled vertices; `continuous` is false where the \
         translation has a pole on the way.\n\n",
    );
    let nodes = &t.nodes;
    let mut classes: Vec<(String, usize)> = Vec::new();
    for n in nodes {
        match classes.iter_mut().find(|x| x.0 == n.class.name()) {
            Some(x) => x.1 += 1,
            None => classes.push((n.class.to_string(), 1)),
        }
    }
    let counts: Vec<String> = classes.iter().map(|(c, n)| format!("{n} {c}")).collect();
    let _ = writeln!(o, "{} nodes: {}.\n", nodes.len(), counts.join(", "));
    o.push_str("| from | to | motion | axis | angle (deg) | tan(θ/2) | checked | continuous |\n|---|---|---|---|---:|---|---|---|\n");
    for e in &t.edges {
        let axis: Vec<String> = e.axis.iter().map(|x| x.to_string()).collect();
        let _ = writeln!(
            o,
            "| {} | {} | {} | ({}) | {} | {} | {} | {} |",
            cell(&e.from),
            cell(&e.to),
            e.motion,
            axis.join(","),
            serde_json::Value::from(crate::mechanism::topology::round(e.angle_deg)),
            cell(&if e.tan_half == "inf" { "∞".to_string() } else { unicode(&e.tan_half) }),
            e.checked,
            e.continuous
        );
    }
    let comps = |list: &[Vec<String>]| -> Vec<String> {
        list.iter()
            .map(|names| {
                if names.len() > 6 {
                    format!("{} poses ({}, …)", names.len(), names[..3].join(", "))
                } else {
                    names.join(", ")
                }
            })
            .collect()
    };
    let _ = writeln!(o, "\nComponents of the graph: {}.\n", comps(&t.components).join("; "));
    let _ = writeln!(
        o,
        "Components of the complete real type 1, 2, 3 motions (all angles, each motion cut at the poles of its translation): {}.\n",
        comps(&t.real_components).join("; ")
    );
    let absent = &t.absent;
    if !absent.is_empty() {
        let names: Vec<String> = absent.iter().map(|a| a.name.clone()).collect();
        let _ = writeln!(
            o,
            "No motion exists for {} candidates (no translation satisfies the coplanarity conditions): {}.\n",
            absent.len(),
            cell(&names.join(", "))
        );
    }
}
