//! Read polynomials from stdin, one per line in the engine syntax with any
//! variable names, and print the factorisation of each into irreducibles
//! over Q as `c * (f1)^e1 * (f2)^e2 …` (exponent 1 omitted; factors
//! canonical and sorted, see `tetrapair::poly::factor`), then
//! `seconds=<total>`. Malformed input: a message naming the line and
//! column, exit status 2.

use std::io::BufRead;
use std::time::Instant;
use tetrapair::error::Error;
use tetrapair::field::QMal;
use tetrapair::poly::factor::factor;
use tetrapair::poly::{parse, Order, PolyRing};

fn main() {
    let start = Instant::now();
    for (no, line) in std::io::stdin().lock().lines().enumerate() {
        let line = line.unwrap_or_default();
        if line.trim().is_empty() {
            continue;
        }
        // Collect identifiers in order of first appearance.
        let mut vars: Vec<String> = Vec::new();
        let mut cur = String::new();
        for ch in line.chars().chain(std::iter::once(' ')) {
            if ch.is_ascii_alphanumeric() || ch == '_' {
                cur.push(ch);
            } else {
                if cur.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_') && !vars.contains(&cur) {
                    vars.push(cur.clone());
                }
                cur.clear();
            }
        }
        let names: Vec<&str> = vars.iter().map(|s| s.as_str()).collect();
        let result = PolyRing::new(QMal, &names, Order::Grevlex)
            .and_then(|r| parse(&r, &line).and_then(|p| factor(&r, &p)).map(|f| f.to_text(&r)));
        match result {
            Ok(text) => println!("{text}"),
            Err(Error::Parse { at, expected }) => {
                eprintln!("line {}, column {at}: expected {expected}", no + 1);
                std::process::exit(2);
            }
            Err(e) => {
                eprintln!("line {}: {e}", no + 1);
                std::process::exit(2);
            }
        }
    }
    println!("seconds={:.3}", start.elapsed().as_secs_f64());
}
