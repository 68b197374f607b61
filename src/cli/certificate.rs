//! `tetrapair certificate`: the C03 certificate script for SymPy or
//! Singular. The script itself is generated in
//! [`crate::mechanism::manifold::certificate`] (still there; it moves out
//! of `mechanism` with that directory's owner); this file checks the
//! arguments, validates `--out` before the (slow) generation, and writes.

use super::{check_writable_file, Format, Output};
use crate::mechanism::manifold::certificate::{certificate_text, System};

/// Arguments of `certificate`.
#[derive(clap::Args, Debug)]
pub struct CertificateArgs {
    /// The target system.
    #[arg(long, value_enum)]
    pub system: SystemArg,
    /// Write the script to this file instead of standard output.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

/// The systems a certificate is written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SystemArg {
    /// A Python script for SymPy.
    Sympy,
    /// A script for Singular.
    Singular,
}

/// Run `certificate`: status 0 on success, 2 when the output path cannot
/// be written (checked first) or the script cannot be generated.
pub fn run(a: &CertificateArgs) -> Output {
    let system = match a.system {
        SystemArg::Sympy => System::Sympy,
        SystemArg::Singular => System::Singular,
    };
    let fail = |msg: String| Output::error("tetrapair certificate", &msg, Format::Text);
    if let Some(path) = &a.out {
        if let Err(e) = check_writable_file(path) {
            return fail(e);
        }
    }
    let text = match certificate_text(system) {
        Ok(t) => t,
        Err(e) => return fail(e.to_string()),
    };
    match &a.out {
        // All or nothing: a failed write leaves no partial file.
        Some(path) => match crate::report::files::write_one(path, &text) {
            Ok(()) => Output::new(String::new(), 0),
            Err(e) => fail(e.to_string()),
        },
        None => Output::new(format!("{text}\n"), 0),
    }
}
