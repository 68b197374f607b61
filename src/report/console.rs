//! Console front ends shared by the `tetrapair` CLI and the thin proof
//! binaries in `proofs/`: run families, print progress, the verdict table
//! and findings, or JSON; turn the outcome into an exit status CI can trust
//! (0 every obligation checked, 1 some obligation failed, 2 bad input).

use super::{json, table};
use crate::proof::registry;
use crate::proof::{verify_on, Backend, Family, VerifyReport};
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
#[derive(Clone, Debug, Default)]
pub struct VerifyOptions {
    /// Output format.
    pub format: Format,
    /// No progress lines.
    pub quiet: bool,
    /// Fail when a claim that ran is still open.
    pub strict: bool,
    /// Omit timings (deterministic output).
    pub no_timings: bool,
    /// The rational backend every family runs on.
    pub backend: Backend,
}

/// The report could not be assembled (two families produced the same data
/// key): say so, and fail with an empty report.
fn assembly_failed(e: &crate::error::Error) -> (VerifyReport, i32) {
    eprintln!("verify: FAILED: {e}");
    (VerifyReport::assemble(&[]).expect("no outcomes, no duplicate key"), 1)
}

/// A rendered run: the report, the text for standard output, the exit
/// status (0 every obligation checked, and with `strict` no claim that
/// ran open; 1 otherwise).
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The assembled report.
    pub report: VerifyReport,
    /// What goes to standard output, newline-terminated.
    pub text: String,
    /// The exit status, 0 or 1.
    pub code: i32,
}

/// The report as the front ends print it: the verdict table and findings
/// (text) or one JSON object, and in text a closing `verify: FAILED` line
/// when `code` is not 0.
///
/// **Invariant:** the JSON, and the text under `no_timings`, do not depend
/// on the backend (both rationals print canonically, every family computes
/// the same objects), so `verify --backend num --no-timings` is
/// byte-identical to the malachite run (`tests/cli/backends.rs`). Only the
/// timed text names the backend, in a last line `backend: <name>`.
pub fn render(report: &VerifyReport, opts: &VerifyOptions, code: i32) -> String {
    let mut text = match opts.format {
        Format::Json if opts.no_timings => json::to_json_untimed(report),
        Format::Json => json::to_json(report),
        Format::Text => format!("{}\n{}", table::verdict_table(report, !opts.no_timings), table::findings(report)),
    };
    text.push('\n');
    if opts.format == Format::Text {
        if !opts.no_timings {
            text += &format!("backend: {}\n", opts.backend.name());
        }
        if code != 0 {
            let reason = if report.all_checked() { "claims still open (--strict)" } else { "obligations failed" };
            text += &format!("verify: FAILED: {reason}\n");
        }
    }
    text
}

/// Run `families` over `opts.backend` (progress lines, unless `quiet`, go
/// to `progress`: stderr in the front ends, so that JSON on stdout stays
/// clean) and render the report. An `Err` when the report could not be
/// assembled (two families produced the same data key).
pub fn run_and_render(
    families: &[Family],
    opts: &VerifyOptions,
    progress: &mut dyn FnMut(&str),
) -> crate::error::Result<Rendered> {
    if !opts.quiet {
        progress(&format!("backend: {}", opts.backend.name()));
    }
    let mut each = |o: &crate::proof::FamilyOutcome| {
        if !opts.quiet {
            progress(&table::family_line(o));
        }
    };
    let report = verify_on(families, opts.backend, &mut each)?;
    let code = report.exit_code_of_run(opts.strict);
    let text = render(&report, opts, code);
    Ok(Rendered { report, text, code })
}

/// Run `families`, print as asked, and return the report and exit status
/// (1 with an empty report when it could not be assembled).
pub fn run_and_print(families: &[Family], opts: &VerifyOptions) -> (VerifyReport, i32) {
    match run_and_render(families, opts, &mut |line| eprintln!("{line}")) {
        Ok(r) => {
            let _ = write!(std::io::stdout().lock(), "{}", r.text);
            (r.report, r.code)
        }
        Err(e) => assembly_failed(&e),
    }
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
    /// The rational backend the family's arithmetic runs on (the output
    /// under `--no-timings` is the same on both).
    #[arg(long, value_enum, default_value_t = Backend::Malachite)]
    backend: Backend,
    /// Threads for the family's independent work (default:
    /// `RAYON_NUM_THREADS`, else one per core); the output is the same for
    /// any number (issue #26 goal 5).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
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
    if let Some(n) = args.threads {
        if let Err(e) = crate::proof::family::use_threads(usize::from(n)) {
            eprintln!("error: --threads: {e}");
            return 2;
        }
    }
    let opts = VerifyOptions {
        format: args.format,
        quiet: args.quiet,
        strict: false,
        no_timings: args.no_timings,
        backend: args.backend,
    };
    // A single family's binary reports only its own claims.
    let (report, code) = run_family_only(&f, &opts);
    drop(report);
    code
}

fn run_family_only(f: &Family, opts: &VerifyOptions) -> (VerifyReport, i32) {
    let o = crate::proof::run_family_on(f, opts.backend);
    if !opts.quiet {
        eprintln!("{}", table::family_line(&o));
    }
    let mut report = match VerifyReport::assemble(std::slice::from_ref(&o)) {
        Ok(r) => r,
        Err(e) => return assembly_failed(&e),
    };
    report.claims.retain(|c| f.claims.contains(&c.id()));
    let code = if report.all_checked() && report.claims.len() == f.claims.len() { 0 } else { 1 };
    // A family binary's verdict is its exit status: no FAILED line.
    let text = render(&report, opts, 0);
    let _ = write!(std::io::stdout().lock(), "{text}");
    (report, code)
}
