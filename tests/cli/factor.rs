//! The `factor` example's front end ([`tetrapair::cli::factor`], called by
//! the example's thin `main`): known factorisations, and the defects of
//! issue 11 §3 items 3 and 6 (invalid UTF-8, ignored flags, `0`).

use clap::Parser;
use tetrapair::cli::factor::{run as factor, FactorArgs};

/// Run the front end as the example would: (exit code, stdout, stderr);
/// clap's errors and `--help` as clap reports them.
fn run(args: &[&str], stdin: &[u8]) -> (i32, String, String) {
    let argv = std::iter::once("factor").chain(args.iter().copied());
    match FactorArgs::try_parse_from(argv) {
        Ok(a) => {
            let out = factor(&a, stdin);
            (i32::from(out.code), out.stdout, out.stderr)
        }
        Err(e) => (e.exit_code(), e.render().to_string(), e.render().to_string()),
    }
}

/// The lines before `seconds=`.
fn lines(out: &str) -> Vec<&str> {
    let mut l: Vec<&str> = out.lines().collect();
    assert!(l.pop().is_some_and(|s| s.starts_with("seconds=")), "{out}");
    l
}

#[test]
fn known_factorisations() {
    let (code, out, err) = run(&[], b"x^4 - 1\n\n2.5*x^2 - 10\nx*y - y\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(lines(&out), ["1 * (x + 1) * (x - 1) * (x^2 + 1)", "5/2 * (x + 2) * (x - 2)", "1 * (x - 1) * (y)"]);
    // Negative control: a different polynomial, a different answer.
    let (_, out, _) = run(&[], b"x^4 + 1\n");
    assert_eq!(lines(&out), ["1 * (x^4 + 1)"]);
}

#[test]
fn invalid_utf8_is_exit_2_naming_the_line() {
    let (code, out, err) = run(&[], b"x - 1\nx^2-1 \xe9\n");
    assert_eq!(code, 2, "{out}");
    assert!(err.contains("line 2") && err.contains("UTF-8"), "{err}");
}

#[test]
fn flags_are_checked_and_help_is_given() {
    let (code, _, err) = run(&["--bogus"], b"x\n");
    assert_eq!(code, 2);
    assert!(err.contains("--bogus"), "{err}");
    let (code, out, _) = run(&["--help"], b"");
    assert_eq!(code, 0);
    assert!(out.contains("one per line") && out.contains("--max-degree"), "{out}");
}

#[test]
fn zero_factors_as_zero_and_errors_name_line_and_column() {
    let (code, out, err) = run(&[], b"0\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(lines(&out), ["0"]);
    assert!(!err.contains("division by zero"), "{err}");
    let (code, _, err) = run(&[], b"x + 1\nx + * 2\n");
    assert_eq!(code, 2);
    assert!(err.contains("line 2, column 5"), "{err}");
    let (code, _, err) = run(&[], b"sqrt(2)*x\n");
    assert_eq!(code, 2);
    assert!(err.contains("line 1, column 1"), "{err}");
    let (code, _, err) = run(&["--max-degree", "10"], b"x^11 - 1\n");
    assert_eq!(code, 2);
    assert!(err.contains("budget exceeded"), "{err}");
}

#[test]
fn budgets_are_checked_before_expansion_and_named() {
    // `(x+1)^100000` ran 100 s under `--time-limit 5`, `(x+1)^8000` over
    // 30 s: the degree is bounded on the parsed expression, at once.
    for input in [&b"(x+1)^100000\n"[..], b"(x+1)^8000\n", b"((x+1)^100)^100\n"] {
        let (code, _, err) = run(&["--time-limit", "5"], input);
        assert_eq!(code, 2);
        assert!(err.contains("budget exceeded") && err.contains("--max-degree"), "{err}");
    }
    // Terms: (x+y+z+w)^500 has C(503, 3) > 10^6 terms, within the degree.
    let (code, _, err) = run(&[], b"(x+y+z+w)^500\n");
    assert_eq!(code, 2);
    assert!(err.contains("the number of terms") && err.contains("--max-terms"), "{err}");
    // Negative control: within both budgets it is factored.
    let (code, out, err) = run(&["--max-terms", "100"], b"(x+y)^3\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(lines(&out), ["1 * (x + y)^3"]);
}

#[test]
fn the_time_limit_covers_the_expansion() {
    // With the degree budget lifted, the expansion of (x+1)^6000 (seconds)
    // is bounded by --time-limit, which it did not check before.
    let (code, _, err) = run(&["--max-degree", "100000", "--time-limit", "1"], b"(x+1)^6000\n");
    assert_eq!(code, 2);
    assert!(err.contains("budget exceeded") && err.contains("--time-limit"), "{err}");
}
