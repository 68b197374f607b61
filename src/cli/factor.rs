//! The `factor` example's front end: polynomials from standard input, one
//! per line in the engine syntax with any variable names, each factored
//! into irreducibles over Q ([`crate::poly::factor`]) within a budget.
//!
//! Output: per line `c * (f1)^e1 * (f2)^e2 …` (exponent 1 omitted; factors
//! canonical and sorted), `0` for the zero polynomial, then
//! `seconds=<total>`. Malformed input (a parse error, a line that is not
//! UTF-8) and an exceeded budget: a message naming the line, status 2.

use super::{utf8_lines, Format, Output};
use crate::field::QMal;
use crate::poly::factor::{factor_with, FactorBudget};
use crate::poly::parse::Expr;
use crate::poly::{Order, PolyRing};
use std::time::Instant;

/// Factorisation over Q.
///
/// Reads polynomials from standard input, one per line, in the engine's
/// syntax (integers, decimals, fractions, + - * / by constants, ^ with a
/// non-negative integer exponent, parentheses; any variable names), and
/// prints the factorisation of each into irreducibles over Q as
/// `c * (f1)^e1 * (f2)^e2 ...`, then `seconds=<total>`. Exit status 0 on
/// success, 2 on malformed input or an exceeded budget.
///
/// Example:
///
///   printf 'x^4 - 1\n' | cargo run --release --example factor
#[derive(clap::Parser, Debug, Clone)]
#[command(name = "factor", verbatim_doc_comment)]
pub struct FactorArgs {
    /// The largest total degree of an input polynomial, checked on the
    /// parsed expression before it is expanded (`(x+1)^100000` is refused
    /// at once).
    #[arg(long, default_value_t = 2000)]
    pub max_degree: u64,
    /// The most terms of an input polynomial, bounded on the parsed
    /// expression before it is expanded.
    #[arg(long, default_value_t = 1_000_000)]
    pub max_terms: u64,
    /// The most wall-clock seconds per polynomial, its expansion included.
    #[arg(long, default_value_t = 30)]
    pub time_limit: u64,
}

/// Factor every line of `input`.
pub fn run(args: &FactorArgs, input: &[u8]) -> Output {
    let start = Instant::now();
    let mut out = String::new();
    let fail = |out: String, msg: String| {
        let mut o = Output::error("factor", &msg, Format::Text);
        o.stdout = out;
        o
    };
    let lines = match utf8_lines(input) {
        Ok(l) => l,
        Err(e) => return fail(out, e),
    };
    let budget = FactorBudget {
        degree: Some(args.max_degree),
        time_ms: Some(args.time_limit.saturating_mul(1000)),
        ..FactorBudget::default()
    };
    for (no, line) in lines.iter().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        // The time limit covers the expansion too, which checks no clock:
        // the line runs on a worker, abandoned when the time is up.
        let (text, b) = (line.to_string(), budget);
        let max_terms = args.max_terms;
        let answer =
            super::within_seconds(args.time_limit.saturating_add(1), move || factor_line_bounded(&text, &b, max_terms))
                .unwrap_or_else(|| {
                    Err(crate::Error::BudgetExceeded {
                        what: crate::error::BudgetKind::Time,
                        limit: args.time_limit.saturating_mul(1000),
                    })
                });
        match answer {
            Ok(text) => {
                out += &text;
                out.push('\n');
            }
            Err(e) => return fail(out, format!("line {}{}", no + 1, message(&e))),
        }
    }
    out += &format!("seconds={:.3}\n", start.elapsed().as_secs_f64());
    Output::new(out, 0)
}

/// The message after `line N` for an error; an exceeded budget names its
/// flag.
fn message(e: &crate::Error) -> String {
    use crate::error::BudgetKind;
    match e {
        crate::Error::Parse { at, expected } => format!(", column {at}: expected {expected}"),
        e @ crate::Error::BudgetExceeded { what, .. } => {
            let flag = match what {
                BudgetKind::Degree => " (--max-degree)",
                BudgetKind::Terms => " (--max-terms)",
                BudgetKind::Time => " (--time-limit, seconds)",
                _ => "",
            };
            format!(": {e}{flag}")
        }
        e => format!(": {e}"),
    }
}

/// [`factor_line`] with the degree (`budget.degree`) and `max_terms`
/// checked on the parsed expression before it is expanded.
pub fn factor_line_bounded(line: &str, budget: &FactorBudget, max_terms: u64) -> crate::Result<String> {
    use crate::error::BudgetKind;
    let e = Expr::parse(line)?;
    // A saturated bound is an exponent of 2^64 or more (or an overflowing
    // product of exponents): the evaluator refuses it by name, at once.
    if let Some(max) = budget.degree {
        let d = e.degree_bound().0;
        if d > max && d < u64::MAX {
            return Err(crate::Error::BudgetExceeded { what: BudgetKind::Degree, limit: max });
        }
    }
    if e.term_bound(e.names().len() as u64) > max_terms {
        return Err(crate::Error::BudgetExceeded { what: BudgetKind::Terms, limit: max_terms });
    }
    factor_expr(&e, budget)
}

/// The factorisation of one line, as text: the variables are the names
/// met, in order of first appearance.
pub fn factor_line(line: &str, budget: &FactorBudget) -> crate::Result<String> {
    factor_expr(&Expr::parse(line)?, budget)
}

/// The factorisation of a parsed line (so [`factor_line_bounded`] parses
/// once), as [`factor_line`] describes.
fn factor_expr(e: &Expr, budget: &FactorBudget) -> crate::Result<String> {
    let vars = e.names();
    if let Some(c) = e.calls().first() {
        return Err(crate::Error::Parse { at: c.at, expected: "a variable, a number or an operator".into() });
    }
    let names: Vec<&str> = vars.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(QMal, &names, Order::Grevlex)?;
    let p = e.eval_with(&ring, &|_, _| None)?;
    if p.is_zero() {
        return Ok("0".to_string());
    }
    Ok(factor_with(&ring, &p, budget)?.to_text(&ring))
}
