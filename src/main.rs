//! The `tetrapair` command line: `verify` (the default) runs every proof
//! family and prints the verdict table.

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use tetrapair::proof::registry;
use tetrapair::report::console::{run_and_print, Format, VerifyOptions};

/// Exact verification of the equilateral tetrahedral mechanism
/// (Zsombor-Murray & Hyder, 1992).
///
/// Without a subcommand, runs `verify`: every proof family, then the
/// verdict table of claims C01–C21 (proved, corrected, refuted, open).
/// Exit status: 0 when every obligation checked, 1 when one failed, 2 on
/// bad input.
#[derive(Parser, Debug)]
#[command(version, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    cmd: Option<Cmd>,
}

#[derive(Subcommand, Debug)]
enum Cmd {
    /// Run every proof family and print the verdict table.
    ///
    /// Each family prints one progress line on stderr as it finishes. The
    /// table lists every claim of CLAIMS.md; a claim no family decides yet
    /// is `open` with the reason "not yet implemented".
    Verify(VerifyArgs),
    /// List the proof families and the claims each decides.
    Families,
}

#[derive(clap::Args, Debug, Default)]
struct VerifyArgs {
    /// Output format: a text table with findings, or one JSON object.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// No progress lines.
    #[arg(long)]
    quiet: bool,
    /// Also fail (exit 1) when a claim is still open.
    #[arg(long)]
    strict: bool,
    /// Omit timings (deterministic output).
    #[arg(long)]
    no_timings: bool,
    /// Only the families deciding these claims (e.g. `--claim C05`).
    #[arg(long = "claim", value_name = "ID")]
    claims: Vec<String>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let code = match cli.cmd {
        None => verify(VerifyArgs::default()),
        Some(Cmd::Verify(a)) => verify(a),
        Some(Cmd::Families) => {
            for f in registry::families() {
                println!("{:<20} {:<24} {}", f.name, f.claims.join(","), f.description);
            }
            0
        }
    };
    ExitCode::from(code as u8)
}

fn verify(a: VerifyArgs) -> i32 {
    let mut families = registry::families();
    if !a.claims.is_empty() {
        let mut ids = Vec::new();
        for c in &a.claims {
            match tetrapair::proof::claim(c) {
                Ok(cl) => ids.push(cl.id),
                Err(e) => {
                    eprintln!("tetrapair: {e}");
                    return 2;
                }
            }
        }
        families.retain(|f| f.claims.iter().any(|c| ids.iter().any(|i| i == c)));
    }
    let opts = VerifyOptions { format: a.format, quiet: a.quiet, strict: a.strict, no_timings: a.no_timings };
    run_and_print(&families, &opts).1
}
