//! The proof binaries of the claims beside the paper's 22: `box-claims`
//! (B01–B04, `data/BOX_CLAIMS.md`) and `parallelepiped-claims` (P01–P06,
//! `data/PARALLELEPIPED_CLAIMS.md`). One command line (clap), one text and
//! JSON rendering and one exit status for both: 0 when every obligation
//! checked (open claims included), 1 when one failed, 2 on a bad argument
//! or an internal error.

use super::family::FamilyOutcome;
use super::verdict::{ClaimResult, Verdict};
use super::Backend;
use crate::error::Result;

/// What tells one family of side claims from another.
#[derive(Clone, Copy, Debug)]
pub struct SideClaims {
    /// The binary's name (`box-claims`).
    pub binary: &'static str,
    /// Its one-line description, for `--help`.
    pub about: &'static str,
    /// The first line of the text report.
    pub heading: &'static str,
    /// The family's name in the JSON (`boxed`).
    pub family: &'static str,
    /// The noun of the summary line (`box claims`).
    pub noun: &'static str,
    /// The claims' ids and statements, in order.
    pub statements: &'static [(&'static str, &'static str)],
    /// More on `--claim` for `--help` (which claims cost the most).
    pub claim_help: &'static str,
}

/// The output format of a side-claims binary.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
enum Format {
    /// One block per claim and a summary line.
    #[default]
    Text,
    /// One JSON object `{"family": …, "claims": […]}`.
    Json,
}

/// The flags of a side-claims binary.
#[derive(clap::Parser, Debug)]
struct Args {
    /// Decide only these claims (`--claim B01`, `--claim B01,B02` or the
    /// flag repeated); the ids are case-insensitive.
    #[arg(long = "claim", value_name = "ID", value_delimiter = ',')]
    claims: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// The rational backend: the same verdicts and JSON on both.
    #[arg(long, value_enum, default_value_t = Backend::Malachite)]
    backend: Backend,
    /// Omit the seconds (byte-stable output).
    #[arg(long)]
    no_timings: bool,
    /// Threads for the independent analyses (default: `RAYON_NUM_THREADS`,
    /// else one per core); the verdicts and JSON are the same for any
    /// number.
    #[arg(long, allow_hyphen_values = true, value_parser = clap::value_parser!(u16).range(1..))]
    threads: Option<u16>,
    /// Accepted for symmetry with the other proof binaries (no progress
    /// lines are printed).
    #[arg(long)]
    quiet: bool,
}

impl SideClaims {
    /// The ids, in order.
    fn ids(&self) -> Vec<&'static str> {
        self.statements.iter().map(|(id, _)| *id).collect()
    }

    /// The text report: one block per claim (verdict, method, finding,
    /// obligations, facts) and a summary line; wall times unless `timings`
    /// is false.
    pub fn text(&self, o: &FamilyOutcome, timings: bool) -> String {
        let mut out = format!("{}\n\n", self.heading);
        for c in &o.claims {
            let statement = self.statements.iter().find(|(id, _)| *id == c.id()).map(|(_, s)| *s).unwrap_or("");
            out += &format!("{}  {}: {statement}\n", c.id(), c.verdict());
            out += &format!("  method: {}", c.method());
            if timings {
                out += &format!(" ({:.2} s)", c.seconds());
            }
            out += &format!("\n  finding: {}\n", c.finding());
            for ob in c.obligations() {
                out += &format!("  [{}] {}\n", if ob.checked() { "ok" } else { "FAILED" }, ob.statement());
            }
            for f in c.facts() {
                out += &format!("  fact: {}: {}\n", f.statement(), f.value());
            }
            out += "\n";
        }
        let count = |v: Verdict| o.claims.iter().filter(|c| c.verdict() == v).count();
        let (n, failed) = o.obligation_counts();
        out += &format!(
            "{} {}: {} proved, {} corrected, {} refuted, {} open; {n} obligations, {failed} failed\n",
            o.claims.len(),
            self.noun,
            count(Verdict::Proved),
            count(Verdict::Corrected),
            count(Verdict::Refuted),
            count(Verdict::Open)
        );
        out
    }

    /// The JSON report `{"family": …, "claims": […]}`, untimed when
    /// `timings` is false.
    pub fn json(&self, o: &FamilyOutcome, timings: bool) -> serde_json::Value {
        let claims: Vec<ClaimResult> =
            o.claims.iter().map(|c| if timings { c.clone() } else { c.clone().untimed() }).collect();
        serde_json::json!({ "family": self.family, "claims": claims })
    }

    /// The whole `main` of the binary on its arguments (without the
    /// program name): parse them, run `run(backend, only)` (`only` the
    /// claims asked for, upper case, empty for all), print, and return the
    /// exit status.
    pub fn main(&self, args: &[String], run: &dyn Fn(Backend, Vec<String>) -> Result<FamilyOutcome>) -> i32 {
        use clap::{CommandFactory, FromArgMatches};
        let claim_help = format!(
            "Decide only these claims ({}; `--claim {}`, comma-separated or repeated). {}",
            self.ids().join(", "),
            self.ids().first().copied().unwrap_or(""),
            self.claim_help
        );
        let cmd = Args::command()
            .name(self.binary)
            .bin_name(self.binary)
            .about(self.about)
            .mut_arg("claims", |a| a.help(claim_help))
            .after_help(
                "Exit status: 0 every obligation checked (open claims included), 1 one failed, 2 bad input or internal error",
            );
        let argv = std::iter::once(self.binary.to_string()).chain(args.iter().cloned());
        let parsed = cmd.try_get_matches_from(argv).and_then(|m| Args::from_arg_matches(&m));
        let a = match parsed {
            Ok(a) => a,
            Err(e) => {
                let _ = e.print();
                return if e.use_stderr() { 2 } else { 0 };
            }
        };
        let mut only: Vec<String> = Vec::new();
        for id in a.claims.iter().map(|s| s.trim().to_ascii_uppercase()) {
            if !self.ids().contains(&id.as_str()) {
                return self.usage(&format!(
                    "--claim: unknown claim id `{id}`; the {} are {}",
                    self.noun,
                    self.ids().join(", ")
                ));
            }
            if !only.contains(&id) {
                only.push(id);
            }
        }
        if let Some(n) = a.threads {
            if let Err(e) = super::family::use_threads(usize::from(n)) {
                return self.usage(&format!("--threads: {e}"));
            }
        }
        let o = match run(a.backend, only) {
            Ok(o) => o,
            Err(e) => {
                eprintln!("{}: internal error: {e}", self.binary);
                return 2;
            }
        };
        if a.format == Format::Json {
            println!("{}", serde_json::to_string_pretty(&self.json(&o, !a.no_timings)).expect("plain data serializes"));
        } else {
            print!("{}", self.text(&o, !a.no_timings));
        }
        let (_, failed) = o.obligation_counts();
        i32::from(failed != 0)
    }

    fn usage(&self, msg: &str) -> i32 {
        eprintln!("{}: {msg}", self.binary);
        2
    }
}
