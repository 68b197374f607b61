//! The `tetrapair` command line: a thin clap dispatcher. Every command's
//! front end (argument checks, text and JSON rendering, exit status) is in
//! [`tetrapair::cli`]; `verify` is the default.

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use tetrapair::cli::{self, Output};

/// Exact verification of the equilateral tetrahedral mechanism
/// (Zsombor-Murray & Hyder, 1992).
///
/// Without a subcommand, runs `verify`: every proof family, then the
/// verdict table of every claim of CLAIMS.md (proved, corrected, refuted,
/// open).
/// Exit status: 0 when every obligation checked, 1 when one failed, 2 on
/// bad input, an exceeded budget or a failed write.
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
    /// table lists every claim of CLAIMS.md; with --claim, the claims of
    /// the families not run are `open` with the reason "not run", and
    /// --strict judges only the claims that ran.
    Verify(cli::verify::VerifyArgs),
    /// List the proof families and the claims each decides.
    Families,
    /// Print (or write with --out) the C03 certificate script for SymPy or
    /// Singular: it rebuilds the model independently and rechecks the
    /// minors, factorisations and case analysis, printing OK per step.
    Certificate(cli::certificate::CertificateArgs),
    /// Verify a candidate motion of your own, exactly.
    ///
    /// Give the rotation as an unnormalised quaternion (--quaternion "W, X,
    /// Y, Z", R = M(q)/|q|^2) or as a matrix (--rotation "R11, R12, ..., R33",
    /// checked first: R^T R = I and det R = 1 identically), and the
    /// translation b (--translation "BX, BY, BZ"). Entries are expressions
    /// in free parameters (any names) in the engine's syntax: + - * / ^,
    /// parentheses, integers, decimals (exact), and sqrt(n) for a positive
    /// integer n (one squarefree radicand per check). Example, Chen's type I
    /// motion in the xy plane:
    ///
    ///   tetrapair check --quaternion "w, x, y, 0"
    ///     --translation "-4*x*y^2/(w*(w^2+x^2+y^2)), 4*x^2*y/(w*(w^2+x^2+y^2)), -4*x*y/(w^2+x^2+y^2)"
    ///
    /// The answer is `proved` (all twelve residuals vanish identically) or
    /// `refuted` with an exact parameter point, the failing constraint and
    /// its exact value. An input of degree bound over 120 is not expanded:
    /// it is evaluated exactly at sample points, `refuted` when one shows a
    /// nonzero residual, else exit 2 naming the budget. Exit status: 0
    /// proved, 1 refuted, 2 bad input or budget exceeded.
    Check(cli::check::CheckArgs),
    /// Run every proof family, print the verdict table, and write the report
    /// bundle: report.md, report.json, report.html (self-contained, MathML
    /// formulas, inline SVG) and figures/*.svg under --out (default `report`).
    ///
    /// The output directory is checked first: exit 2 before any proof runs
    /// when it cannot be written. The files are written all or nothing
    /// (temporary names, renamed when every file is complete). With --box
    /// "A, B, C": the report of that box instead.
    Report(cli::verify::ReportArgs),
    /// Print the exact catalog of singular poses: BP, CBP, CP, TV, TF, RBP.
    ///
    /// Each distinct pose with its quaternion (unnormalised), translation b,
    /// coincident vertex pairs (Qi=Pj) and whether it is physical (every
    /// paired edge meets its partner inside both closed segments).
    Poses(cli::poses::PosesArgs),
    /// The exact pose for an axis and an angle (type 1, I, 2 or 3 by the axis).
    ///
    /// Example: tetrapair pose --axis "1, 1, 1" --angle 60 (a TF).
    /// Exit status: 0 on success, 2 on bad input (an axis in no principal
    /// plane and on no body diagonal is bad input).
    Pose(cli::pose::PoseArgs),
    /// The physical angle range from BP about an axis (Eq. (5), C18).
    ///
    /// Example: tetrapair limit --axis "0, 1, 2" (type I: tan(theta/2) =
    /// sqrt(5)/4). Components are exact expressions (1, sqrt(2), 1/2) or
    /// decimals. Exit status 2 on bad input (an axis on no family is bad input).
    Limit(cli::limit::LimitArgs),
    /// The topology graph of the singular poses: nodes, checked motion
    /// edges, components (`--format dot` for graphviz).
    Topology(cli::topology::TopologyArgs),
    /// Every component of the configuration space of a box's mechanism
    /// (default: the paper's cube), with derived translations and proofs.
    Components(cli::components::ComponentsArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let out: Output = match cli.cmd {
        None => cli::verify::run("tetrapair verify", &cli::verify::VerifyArgs::default()),
        Some(Cmd::Verify(a)) => cli::verify::run("tetrapair verify", &a),
        Some(Cmd::Report(a)) => cli::verify::run_report(&a),
        Some(Cmd::Check(a)) => cli::check::run(&a),
        Some(Cmd::Poses(a)) => cli::poses::run(&a),
        Some(Cmd::Pose(a)) => cli::pose::run(&a),
        Some(Cmd::Certificate(a)) => cli::certificate::run(&a),
        Some(Cmd::Limit(a)) => cli::limit::run(&a),
        Some(Cmd::Topology(a)) => cli::topology::run(&a),
        Some(Cmd::Families) => cli::families::run(),
        Some(Cmd::Components(a)) => cli::components::run(&a),
    };
    ExitCode::from(out.emit())
}
