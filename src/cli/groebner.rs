//! The `groebner` example's front end: a reduced Gröbner basis over Q of
//! the polynomials on standard input, within a budget
//! ([`crate::poly::groebner::Options`]).
//!
//! Output: one monic polynomial per line, sorted by leading monomial in
//! the chosen order, descending; then `seconds=<total>`. Malformed input
//! (with line and column), an unknown variable, a line that is not UTF-8,
//! a bad option and an exceeded budget (named) exit with status 2.

use super::{utf8_lines, Format, Output};
use crate::error::{BudgetKind, Error};
use crate::field::{Field, QMal};
use crate::poly::groebner::{groebner_with, Algorithm, Budget, Options};
use crate::poly::parse::Expr;
use crate::poly::print::to_text;
use crate::poly::{Order, PolyRing};
use std::time::{Duration, Instant};

/// The monomial orders the example offers.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum OrderArg {
    /// Graded reverse lexicographic (total degree first, ties broken by the
    /// smallest exponent of the last variable); usually the fastest.
    Grevlex,
    /// Lexicographic with the variables in the order of `--vars`
    /// (first > second > …); an elimination order, slower.
    Lex,
}

/// The algorithms the example offers (the basis is the same with each).
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum AlgorithmArg {
    /// F4 modulo primes with the lifted basis proved over Q, Buchberger
    /// when F4 cannot finish.
    Auto,
    /// F4 only.
    F4,
    /// Buchberger's algorithm only.
    Buchberger,
}

/// Reduced Gröbner bases over Q.
///
/// Reads the generators from standard input, one polynomial per line, in
/// the engine's syntax: integers, decimals and fractions, `+ - * /`
/// (division by constants only), `^` with a non-negative integer exponent,
/// parentheses, and the variables named in --vars. Example generator lines:
///
///   x0 + x1 + x2 + x3
///
///   (x - 1)^2 * y - 1/2
///
/// The basis is computed by F4 modulo primes, lifted and proved over Q,
/// with Buchberger's algorithm when F4 cannot finish (--algorithm auto,
/// the default); --algorithm f4 or buchberger runs one alone. The reduced
/// basis is unique, so the output is the same with each.
///
/// Prints the reduced basis (monic, one element per line, sorted by leading
/// monomial, descending), then `seconds=<total>`. Exit status 0 on success,
/// 2 on malformed input, an unknown variable, a bad option or an exceeded
/// budget (--max-degree, --max-terms, --time-limit).
///
/// Example (the basis of a circle met by a line):
///
///   printf 'x^2 + y^2 - 1\nx - y\n' |
///     cargo run --release --example groebner -- --order lex --vars x,y
///
/// prints `x - y`, `y^2 - 1/2` and the seconds line.
#[derive(clap::Parser, Debug, Clone)]
#[command(name = "groebner", verbatim_doc_comment)]
pub struct GroebnerArgs {
    /// The monomial order.
    #[arg(long, value_enum, default_value = "grevlex")]
    pub order: OrderArg,
    /// The variables, comma separated, largest first (for example
    /// `x,y,z`); every name used on standard input must be listed.
    #[arg(long, value_delimiter = ',', required = true)]
    pub vars: Vec<String>,
    /// The largest total degree of an input polynomial, checked on the
    /// parsed expression before it is expanded.
    #[arg(long, default_value_t = 1000)]
    pub max_degree: u64,
    /// The most terms of any intermediate polynomial (and of an input
    /// polynomial, bounded before it is expanded).
    #[arg(long, default_value_t = 1_000_000)]
    pub max_terms: u64,
    /// The most wall-clock seconds for the basis.
    #[arg(long, default_value_t = 30)]
    pub time_limit: u64,
    /// The algorithm: F4 with a Buchberger fallback (auto), F4 alone, or
    /// Buchberger alone.
    #[arg(long, value_enum, default_value = "auto")]
    pub algorithm: AlgorithmArg,
}

/// Parse the generators and compute the basis: the output lines. The
/// whole run (the expansion of the input included, which checks no clock)
/// is bounded by `--time-limit`.
pub fn run(args: &GroebnerArgs, input: &[u8]) -> Output {
    let start = Instant::now();
    let (a, data) = (args.clone(), input.to_vec());
    let answer = super::within_seconds(args.time_limit.saturating_add(1), move || basis(QMal, &a, &data))
        .unwrap_or_else(|| {
            let e = Error::BudgetExceeded { what: BudgetKind::Time, limit: args.time_limit.saturating_mul(1000) };
            Err(format!("{e} (--time-limit, seconds)"))
        });
    match answer {
        Ok(lines) => {
            let mut out: String = lines.iter().map(|l| format!("{l}\n")).collect();
            out += &format!("seconds={:.6}\n", start.elapsed().as_secs_f64());
            Output::new(out, 0)
        }
        Err(msg) => Output::error("groebner", &msg, Format::Text),
    }
}

/// The reduced, monic, sorted basis as text lines, or the message of what
/// went wrong.
pub fn basis<F: Field>(k: F, args: &GroebnerArgs, input: &[u8]) -> Result<Vec<String>, String> {
    let order = match args.order {
        OrderArg::Grevlex => Order::Grevlex,
        OrderArg::Lex => Order::Lex,
    };
    let names: Vec<&str> = args.vars.iter().map(|s| s.trim()).collect();
    let ring = PolyRing::new(k, &names, order).map_err(|e| format!("bad --vars: {e}"))?;
    let mut gens = Vec::new();
    for (i, line) in utf8_lines(input)?.iter().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let line_no = i + 1;
        let msg = |e: Error| match e {
            Error::Parse { at, expected } => format!("line {line_no}, column {at}: expected {expected}"),
            Error::UnknownVariable { name } => format!("line {line_no}: unknown variable `{name}` (not in --vars)"),
            e => format!("line {line_no}: {e}"),
        };
        // The degree and the terms are bounded on the parsed expression,
        // before it is expanded: `(x+y)^100000` is refused at once.
        let expr = Expr::parse(line).map_err(msg)?;
        // A saturated bound (an exponent of 2^64 or more) is left to the
        // evaluator, which refuses it by name, at once.
        let d = expr.degree_bound().0;
        if d > args.max_degree && d < u64::MAX {
            let e = Error::BudgetExceeded { what: BudgetKind::Degree, limit: args.max_degree };
            return Err(format!("line {line_no}: {e} (--max-degree)"));
        }
        if expr.term_bound(names.len() as u64) > args.max_terms {
            let e = Error::BudgetExceeded { what: BudgetKind::Terms, limit: args.max_terms };
            return Err(format!("line {line_no}: {e} (--max-terms)"));
        }
        let g = expr.eval_with(&ring, &|_, _| None).map_err(msg)?;
        if ring.degree(&g).unwrap_or(0) > args.max_degree {
            let e = Error::BudgetExceeded { what: BudgetKind::Degree, limit: args.max_degree };
            return Err(format!("line {line_no}: {e} (--max-degree)"));
        }
        gens.push(g);
    }
    let budget =
        Budget::unlimited().with_max_terms(args.max_terms).with_time_limit(Duration::from_secs(args.time_limit));
    let hint = |e: &Error| match e {
        Error::BudgetExceeded { what: BudgetKind::Terms, .. } => " (--max-terms)",
        Error::BudgetExceeded { what: BudgetKind::Time, .. } => " (--time-limit, seconds)",
        _ => "",
    };
    let algorithm = match args.algorithm {
        AlgorithmArg::Auto => Algorithm::Auto,
        AlgorithmArg::F4 => Algorithm::F4,
        AlgorithmArg::Buchberger => Algorithm::Buchberger,
    };
    let mut basis = groebner_with(&ring, &gens, &Options::with_budget(budget).with_algorithm(algorithm))
        .map_err(|e| format!("Gröbner basis: {e}{}", hint(&e)))?;
    // The basis is already reduced; make the output contract explicit.
    let kf = ring.coeff();
    for g in basis.iter_mut() {
        let lc = ring.leading_coeff(g);
        *g = ring.scale(g, &kf.inv(&lc).map_err(|e| format!("Gröbner basis: {e}"))?);
    }
    basis.sort_by(|a, b| ring.cmp_mono(b.terms()[0].0, a.terms()[0].0));
    Ok(basis.iter().map(|g| to_text(&ring, g)).collect())
}
