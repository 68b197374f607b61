//! `tetrapair verify` and `tetrapair report`: run the proof families,
//! print the verdict table (or JSON), and optionally write the report
//! bundle. Output paths are validated before any proof runs; `--claim`
//! runs only the families deciding the named claims, the other claims are
//! `not run`, and `--strict` judges only the claims that ran.

use super::{check_writable_dir, warn, Format, Output};
use crate::proof::family::NOT_RUN;
use crate::proof::{registry, verify, Verdict, VerifyReport};
use crate::report::{json, table};

/// Arguments of `verify` and `report`.
#[derive(clap::Args, Debug, Default)]
pub struct VerifyArgs {
    /// Output format: a text table with findings, or one JSON object.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// No progress lines.
    #[arg(long)]
    pub quiet: bool,
    /// Also fail (exit 1) when a claim that ran is still open.
    #[arg(long)]
    pub strict: bool,
    /// Omit timings (deterministic output).
    #[arg(long)]
    pub no_timings: bool,
    /// Only the families deciding these claims (e.g. `--claim C05`); the
    /// other claims are reported as not run.
    #[arg(long = "claim", value_name = "ID")]
    pub claims: Vec<String>,
    /// Also write the report bundle (report.md, report.json, report.html,
    /// figures/) into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<std::path::PathBuf>,
}

/// The exit status of a report: 0 when every obligation checked and (with
/// `strict`) no claim that ran is open, else 1.
pub fn exit_code(report: &VerifyReport, strict: bool) -> u8 {
    let open_ran = report.claims.iter().filter(|c| c.verdict() == Verdict::Open && c.finding() != NOT_RUN).count();
    u8::from(!(report.all_checked() && (!strict || open_ran == 0)))
}

/// Run `verify` (or `report`, which sets `out`; `cmd` names the command
/// in messages).
pub fn run(cmd: &str, a: &VerifyArgs) -> Output {
    let fail = |msg: String| Output::error(cmd, &msg, a.format);
    if let Some(dir) = &a.out {
        if let Err(e) = check_writable_dir(dir) {
            return fail(e);
        }
    }
    let mut families = registry::families();
    if !a.claims.is_empty() {
        let mut ids = Vec::new();
        for c in &a.claims {
            match crate::proof::claim(c) {
                Ok(cl) => ids.push(cl.id),
                Err(e) => return fail(e.to_string()),
            }
        }
        families.retain(|f| f.claims.iter().any(|c| ids.iter().any(|i| i == c)));
    }
    let mut progress = |o: &crate::proof::FamilyOutcome| {
        if !a.quiet {
            // Progress goes to stderr so that JSON on stdout stays clean.
            warn(&table::family_line(o));
        }
    };
    let report = match verify(&families, &mut progress) {
        Ok(r) => r,
        // A family broke the report's invariants (a duplicate data key):
        // the run failed, which is exit 1, not bad input.
        Err(e) => {
            let mut out = Output::error(cmd, &e.to_string(), a.format);
            out.code = 1;
            return out;
        }
    };
    let mut text = match a.format {
        Format::Json if a.no_timings => json::to_json_untimed(&report),
        Format::Json => json::to_json(&report),
        Format::Text => format!("{}\n{}", table::verdict_table(&report, !a.no_timings), table::findings(&report)),
    };
    text.push('\n');
    let code = exit_code(&report, a.strict);
    if code != 0 && a.format == Format::Text {
        let reason = if report.all_checked() { "claims still open (--strict)" } else { "obligations failed" };
        text += &format!("verify: FAILED: {reason}\n");
    }
    if let Some(dir) = &a.out {
        match crate::report::bundle::write(&report, dir, !a.no_timings) {
            Ok(paths) => warn(&format!("wrote {} files under {}", paths.len(), dir.display())),
            Err(e) => {
                let mut out = Output::error(cmd, &e.to_string(), Format::Text);
                out.stdout = text;
                return out;
            }
        }
    }
    Output::new(text, code)
}
