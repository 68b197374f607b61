//! A reduced Gröbner basis from the command line.
//!
//! Reads one polynomial per line from standard input (engine syntax, the
//! parser of `tetrapair::poly::parse`; blank lines are skipped), computes
//! the reduced Gröbner basis over Q of the ideal they generate, and prints
//! it: one monic polynomial per line, sorted by leading monomial in the
//! chosen order, descending; then a last line `seconds=<total>` (parsing
//! plus the basis, wall clock). Malformed input, an unknown variable and a
//! bad option exit with status 2 and a message naming what went wrong
//! (the line and column for a parse error).
//!
//! ```text
//! printf 'x^2 + y^2 - 1\nx - y\n' | cargo run --release --example groebner -- --order lex --vars x,y
//! ```

use clap::{Parser, ValueEnum};
use std::io::Read;
use std::process::ExitCode;
use std::time::Instant;
use tetrapair::error::Error;
use tetrapair::field::{Field, QMal};
use tetrapair::poly::groebner::groebner;
use tetrapair::poly::print::to_text;
use tetrapair::poly::{parse, Order, PolyRing};

/// The monomial orders the example offers.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum OrderArg {
    /// Graded reverse lexicographic (total degree first, ties broken by the
    /// smallest exponent of the last variable); usually the fastest.
    Grevlex,
    /// Lexicographic with the variables in the order of `--vars`
    /// (first > second > …); an elimination order, slower.
    Lex,
}

/// Reduced Gröbner bases over Q.
///
/// Reads the generators from standard input, one polynomial per line, in
/// the engine's syntax: integers and fractions, `+ - * /` (division by
/// constants only), `^` with a non-negative integer exponent, parentheses,
/// and the variables named in --vars. Example generator lines:
///
///   x0 + x1 + x2 + x3
///
///   (x - 1)^2 * y - 1/2
///
/// Prints the reduced basis (monic, one element per line, sorted by leading
/// monomial, descending), then `seconds=<total>`. Exit status 0 on success,
/// 2 on malformed input, an unknown variable or a bad option.
///
/// Example (the basis of a circle met by a line):
///
///   printf 'x^2 + y^2 - 1\nx - y\n' |
///     cargo run --release --example groebner -- --order lex --vars x,y
///
/// prints `x - y`, `y^2 - 1/2` and the seconds line.
#[derive(Parser, Debug)]
#[command(name = "groebner", verbatim_doc_comment)]
struct Args {
    /// The monomial order.
    #[arg(long, value_enum, default_value = "grevlex")]
    order: OrderArg,
    /// The variables, comma separated, largest first (for example
    /// `x,y,z`); every name used on standard input must be listed.
    #[arg(long, value_delimiter = ',', required = true)]
    vars: Vec<String>,
}

/// What can go wrong, with the data for the message.
enum Failure {
    /// The --vars list does not give a polynomial ring.
    Vars(Error),
    /// Standard input is not UTF-8 text.
    Input(std::io::Error),
    /// Line `line` (1-based) does not parse.
    Line { line: usize, error: Error },
    /// The basis computation failed (exponent overflow).
    Basis(Error),
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Vars(e) => write!(f, "bad --vars: {e}"),
            Failure::Input(e) => write!(f, "cannot read standard input: {e}"),
            Failure::Line { line, error: Error::Parse { at, expected } } => {
                write!(f, "line {line}, column {at}: expected {expected}")
            }
            Failure::Line { line, error: Error::UnknownVariable { name } } => {
                write!(f, "line {line}: unknown variable `{name}` (not in --vars)")
            }
            Failure::Line { line, error } => write!(f, "line {line}: {error}"),
            Failure::Basis(e) => write!(f, "Gröbner basis: {e}"),
        }
    }
}

/// Parse the generators and compute the basis; the printed lines.
fn run<F: Field>(k: F, args: &Args, input: &str) -> Result<Vec<String>, Failure> {
    let order = match args.order {
        OrderArg::Grevlex => Order::Grevlex,
        OrderArg::Lex => Order::Lex,
    };
    let names: Vec<&str> = args.vars.iter().map(|s| s.trim()).collect();
    let ring = PolyRing::new(k, &names, order).map_err(Failure::Vars)?;
    let mut gens = Vec::new();
    for (i, line) in input.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        gens.push(parse(&ring, line).map_err(|error| Failure::Line { line: i + 1, error })?);
    }
    let mut basis = groebner(&ring, &gens).map_err(Failure::Basis)?;
    // The basis is already reduced; make the output contract explicit.
    let kf = ring.coeff();
    for g in basis.iter_mut() {
        let lc = ring.leading_coeff(g);
        *g = ring.scale(g, &kf.inv(&lc).map_err(Failure::Basis)?);
    }
    basis.sort_by(|a, b| ring.cmp_mono(b.terms()[0].0, a.terms()[0].0));
    Ok(basis.iter().map(|g| to_text(&ring, g)).collect())
}

fn main() -> ExitCode {
    let start = Instant::now();
    let args = Args::parse();
    let mut input = String::new();
    let result = std::io::stdin().read_to_string(&mut input).map_err(Failure::Input);
    match result.and_then(|_| run(QMal, &args, &input)) {
        Ok(lines) => {
            for l in lines {
                println!("{l}");
            }
            println!("seconds={:.6}", start.elapsed().as_secs_f64());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("groebner: {e}");
            ExitCode::from(2)
        }
    }
}
