//! `tetrapair verify` and `tetrapair report`: run the proof families,
//! print the verdict table (or JSON), and optionally write the report
//! bundle. Output paths are validated before any proof runs; `--claim`
//! runs only the families deciding the named claims, the other claims are
//! `not run`, and `--strict` judges only the claims that ran.

use super::{check_writable_dir, warn, Format, Output};
use crate::proof::{registry, Backend};
use crate::report::console::{self, VerifyOptions};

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
    /// Only the families deciding these claims (`--claim C05`, `--claim
    /// C05,C06` or the flag repeated); the other claims are reported as
    /// not run.
    #[arg(long = "claim", value_name = "ID", value_delimiter = ',')]
    pub claims: Vec<String>,
    /// Also write the report bundle (report.md, report.json, report.html,
    /// figures/) into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<std::path::PathBuf>,
    /// The rational backend every proof family computes on: malachite or
    /// num, two unrelated bignum libraries. The JSON report, and the text
    /// under `--no-timings`, are the same bytes on both; only the timed
    /// text table names the backend (a last line `backend: ...`), and the
    /// progress lines on stderr do.
    #[arg(long, value_enum, default_value_t = Backend::Malachite)]
    pub backend: Backend,
    /// Threads for the families, which run side by side (default:
    /// `RAYON_NUM_THREADS`, else one per core); the report is the same for
    /// any number (issue #26 goal 5).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub threads: Option<u16>,
}

/// Arguments of `report`: those of `verify` (with `--out` defaulting to
/// `report`) and `--box`.
#[derive(clap::Args, Debug, Default)]
pub struct ReportArgs {
    /// The arguments shared with `verify`.
    #[command(flatten)]
    pub verify: VerifyArgs,
    /// The report of the box "A, B, C" (positive rationals, each numerator
    /// and denominator below 2^100) instead of the paper's verification: its
    /// components,
    /// derived translations, singular poses and ranges, and a comparison
    /// with the cube.
    #[arg(long = "box", allow_hyphen_values = true, conflicts_with = "mechanism")]
    pub box_: Option<String>,
    /// The report of a mechanism file (see `components --mechanism`): a
    /// box gets the box's report; any other pair of frames its components,
    /// derived translations, singular poses and ranges, figures and 3D
    /// view, without the comparison with the cube.
    #[arg(long, conflicts_with = "parallelepiped")]
    pub mechanism: Option<String>,
    /// The report of the parallelepiped mechanism with edge vectors
    /// "u1,u2,u3; v1,v2,v3; t1,t2,t3" (see `components --parallelepiped`).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "box_")]
    pub parallelepiped: Option<String>,
}

/// Run `report` (the bundle under `--out`, default `report`; with `--box`
/// the report of that box).
pub fn run_report(a: &ReportArgs) -> Output {
    let cmd = "tetrapair report";
    let out = a.verify.out.clone().unwrap_or_else(|| "report".into());
    let given = match super::mechanism_file::mechanism_arg(a.mechanism.as_deref(), a.parallelepiped.as_deref()) {
        Ok(g) => g,
        Err(e) => return Output::error(cmd, &e, a.verify.format),
    };
    if (a.box_.is_some() || given.is_some()) && !a.verify.claims.is_empty() {
        let msg = "--claim selects claims of the paper; it does not apply with --box, --mechanism or --parallelepiped";
        return Output::error(cmd, msg, a.verify.format);
    }
    let from_file = match &given {
        Some((_, m)) if m.is_box() => super::mechanism_file::box_text(m),
        Some((label, m)) => return super::report_box::run_mechanism(cmd, label, m, &out, a.verify.format),
        None => None,
    };
    if let Some(b) = a.box_.as_ref().or(from_file.as_ref()) {
        return super::report_box::run(cmd, b, &out, a.verify.format);
    }
    let v = VerifyArgs { out: Some(out), claims: a.verify.claims.clone(), ..a.verify };
    run(cmd, &v)
}

/// Run `verify` (`cmd` names the command in messages; `report` runs it
/// with `out` set).
pub fn run(cmd: &str, a: &VerifyArgs) -> Output {
    let fail = |msg: String| Output::error(cmd, &msg, a.format);
    if let Some(n) = a.threads {
        if let Err(e) = crate::proof::family::use_threads(usize::from(n)) {
            return fail(format!("--threads: {e}"));
        }
    }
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
    let opts = VerifyOptions {
        format: match a.format {
            Format::Text => console::Format::Text,
            Format::Json => console::Format::Json,
        },
        quiet: a.quiet,
        strict: a.strict,
        no_timings: a.no_timings,
        backend: a.backend,
    };
    let console::Rendered { report, text, code } = match console::run_and_render(&families, &opts, &mut |l| warn(l)) {
        Ok(r) => r,
        // A family broke the report's invariants (a duplicate data key):
        // the run failed, which is exit 1, not bad input.
        Err(e) => {
            let mut out = Output::error(cmd, &e.to_string(), a.format);
            out.code = 1;
            return out;
        }
    };
    let code = u8::from(code != 0);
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
