//! Console front ends shared by the `tetrapair` CLI and the thin proof
//! binaries in `proofs/`: run families, print progress, the verdict table
//! and findings, or JSON; turn the outcome into an exit status CI can trust
//! (0 every obligation checked, 1 some obligation failed, 2 bad input).

use super::{json, table};
use crate::proof::registry;
use crate::proof::{verify, Family, VerifyReport};
use std::io::Write;

/// Output format.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Human-readable table and findings.
    #[default]
    Text,
    /// One JSON object (see [`super::json`]).
    Json,
}

/// Options of a verify run.
#[derive(Clone, Debug)]
pub struct VerifyOptions {
    /// Output format.
    pub format: Format,
    /// No progress lines.
    pub quiet: bool,
    /// Fail when a claim is still open.
    pub strict: bool,
    /// Omit timings (deterministic output).
    pub no_timings: bool,
}

/// The report could not be assembled (two families produced the same data
/// key): say so, and fail with an empty report.
fn assembly_failed(e: &crate::error::Error) -> (VerifyReport, i32) {
    eprintln!("verify: FAILED: {e}");
    (VerifyReport::assemble(&[]).expect("no outcomes, no duplicate key"), 1)
}

/// Run `families`, print as asked, and return the exit status.
pub fn run_and_print(families: &[Family], opts: &VerifyOptions) -> (VerifyReport, i32) {
    let mut progress = |o: &crate::proof::FamilyOutcome| {
        if !opts.quiet {
            // Progress goes to stderr so that JSON on stdout stays clean.
            eprintln!("{}", table::family_line(o));
        }
    };
    let report = match verify(families, &mut progress) {
        Ok(r) => r,
        Err(e) => return assembly_failed(&e),
    };
    let mut out = std::io::stdout().lock();
    let text = match opts.format {
        Format::Json if opts.no_timings => json::to_json_untimed(&report),
        Format::Json => json::to_json(&report),
        Format::Text => format!("{}\n{}", table::verdict_table(&report, !opts.no_timings), table::findings(&report)),
    };
    let _ = writeln!(out, "{text}");
    let code = report.exit_code(opts.strict);
    if code != 0 && opts.format == Format::Text {
        let reason = if report.all_checked() { "claims still open (--strict)" } else { "obligations failed" };
        let _ = writeln!(out, "verify: FAILED: {reason}");
    }
    (report, code)
}

#[derive(clap::Parser, Debug)]
#[command(about = "Run one proof family of tetrapair and print its verdicts.")]
struct FamilyArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// No progress line.
    #[arg(long)]
    quiet: bool,
    /// Print no timings (deterministic output, for snapshots).
    #[arg(long)]
    no_timings: bool,
}

/// The whole `main` of a proof binary: parse its flags, run the family
/// `name`, print, and return the exit status (0 all obligations checked,
/// 1 otherwise, 2 bad arguments).
pub fn family_main(name: &str) -> i32 {
    use clap::Parser;
    let args = match FamilyArgs::try_parse() {
        Ok(a) => a,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    let Some(f) = registry::family(name) else {
        eprintln!("no proof family called `{name}`");
        return 2;
    };
    let opts = VerifyOptions { format: args.format, quiet: args.quiet, strict: false, no_timings: args.no_timings };
    // A single family's binary reports only its own claims.
    let (report, code) = run_family_only(&f, &opts);
    drop(report);
    code
}

fn run_family_only(f: &Family, opts: &VerifyOptions) -> (VerifyReport, i32) {
    let o = crate::proof::run_family(f);
    if !opts.quiet {
        eprintln!("{}", table::family_line(&o));
    }
    let mut report = match VerifyReport::assemble(std::slice::from_ref(&o)) {
        Ok(r) => r,
        Err(e) => return assembly_failed(&e),
    };
    report.claims.retain(|c| f.claims.contains(&c.id()));
    let text = match opts.format {
        Format::Json if opts.no_timings => json::to_json_untimed(&report),
        Format::Json => json::to_json(&report),
        Format::Text => format!("{}\n{}", table::verdict_table(&report, !opts.no_timings), table::findings(&report)),
    };
    let _ = writeln!(std::io::stdout().lock(), "{text}");
    let code = if report.all_checked() && report.claims.len() == f.claims.len() { 0 } else { 1 };
    (report, code)
}
