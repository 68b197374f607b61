//! The `groebner` example's front end ([`tetrapair::cli::groebner`], which
//! the example's thin `main` calls): cyclic-4 in grevlex against the stored
//! reference basis, a small lex basis, malformed input, an unknown
//! variable, a bad order, a line that is not UTF-8 and an exceeded budget
//! rejected with exit status 2; the same basis by each `--algorithm`. No `cargo build` from inside a test: the
//! library function is the example minus reading stdin and writing stdout,
//! and clap's parsing is checked with `try_parse_from`.

use clap::Parser;
use tetrapair::cli::groebner::{run as groebner, GroebnerArgs};

/// Run the front end with `args` (after the program name) and `stdin`:
/// (exit code, stdout, stderr), as the example's `main` would print them;
/// a clap error (or `--help`) is exit 2 (0) with clap's text.
fn run(args: &[&str], stdin: &str) -> (i32, String, String) {
    run_bytes(args, stdin.as_bytes())
}

fn run_bytes(args: &[&str], stdin: &[u8]) -> (i32, String, String) {
    let argv = std::iter::once("groebner").chain(args.iter().copied());
    match GroebnerArgs::try_parse_from(argv) {
        Ok(a) => {
            let out = groebner(&a, stdin);
            (i32::from(out.code), out.stdout, out.stderr)
        }
        Err(e) => (e.exit_code(), e.render().to_string(), e.render().to_string()),
    }
}

/// The lines of a reference file, without comments.
fn reference(name: &str) -> Vec<String> {
    let path = format!("{}/data/groebner/{name}.txt", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).expect("reference file");
    text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()).map(str::to_string).collect()
}

const CYCLIC4: &str = "x0 + x1 + x2 + x3
x0*x1 + x1*x2 + x2*x3 + x3*x0
x0*x1*x2 + x1*x2*x3 + x2*x3*x0 + x3*x0*x1

x0*x1*x2*x3 - 1
";

/// The output lines before `seconds=`, checking that line's form.
fn basis_lines(stdout: &str) -> Vec<String> {
    let mut lines: Vec<String> = stdout.lines().map(str::to_string).collect();
    let last = lines.pop().expect("a seconds line");
    let secs = last.strip_prefix("seconds=").expect("last line is seconds=<total>");
    assert!(secs.parse::<f64>().is_ok_and(|s| s >= 0.0), "{last}");
    lines
}

#[test]
fn cyclic4_grevlex_matches_reference() {
    let (code, out, err) = run(&["--order", "grevlex", "--vars", "x0,x1,x2,x3"], CYCLIC4);
    assert_eq!(code, 0, "{err}");
    assert_eq!(basis_lines(&out), reference("cyclic4_grevlex"));
    // Negative control: a wrong generator (flipped sign) gives another basis.
    let wrong = CYCLIC4.replace("x0*x1*x2*x3 - 1", "x0*x1*x2*x3 + 1");
    let (code, out, _) = run(&["--order", "grevlex", "--vars", "x0,x1,x2,x3"], &wrong);
    assert_eq!(code, 0);
    assert_ne!(basis_lines(&out), reference("cyclic4_grevlex"));
}

#[test]
fn lex_basis_is_monic_and_sorted() {
    let (code, out, err) = run(&["--order", "lex", "--vars", "x,y"], "2*x^2 + 2*y^2 - 2\nx - y\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(basis_lines(&out), ["x - y", "y^2 - 1/2"]);
    let (code, out, _) = run(&["--order", "lex", "--vars", "x,y"], "x + 1\nx\n");
    assert_eq!(code, 0);
    assert_eq!(basis_lines(&out), ["1"]);
}

#[test]
fn bad_input_exits_2_with_line_and_column() {
    let vars = ["--vars", "x,y,z"];
    let (code, out, err) = run(&vars, "x + y\nx*y + * 3\n");
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(err.contains("line 2, column 7"), "{err}");
    let (code, _, err) = run(&vars, "x + y\n\nx + q\n");
    assert_eq!(code, 2);
    assert!(err.contains("line 3") && err.contains("unknown variable `q`"), "{err}");
    let (code, _, err) = run(&["--order", "deglex", "--vars", "x"], "x\n");
    assert_eq!(code, 2);
    assert!(err.contains("deglex") && err.contains("grevlex"), "{err}");
    let (code, _, err) = run(&["--vars", "x,x"], "x\n");
    assert_eq!(code, 2);
    assert!(err.contains("--vars"), "{err}");
    let (code, _, _) = run(&[], "x\n");
    assert_eq!(code, 2);
}

#[test]
fn hostile_inputs_exit_2_naming_the_problem() {
    // §3 item 5: a short input that would run without bound.
    let (code, out, err) = run(&["--vars", "x,y"], "x^999999999 - y\nx - 1\n");
    assert_eq!(code, 2, "{out}");
    assert!(err.contains("budget exceeded") && err.contains("--max-degree"), "{err}");
    // The same ideal within the budget is fine (negative control of the limit).
    let (code, out, err) = run(&["--vars", "x,y", "--max-degree", "1000000000"], "x^5 - y\nx - 1\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(basis_lines(&out), ["x - 1", "y - 1"]);
    // The term budget is passed to the engine and named.
    let (code, _, err) = run(&["--vars", "x0,x1,x2,x3", "--max-terms", "3"], CYCLIC4);
    assert_eq!(code, 2);
    assert!(err.contains("the number of terms") && err.contains("--max-terms"), "{err}");
    // Invalid UTF-8 names the line, like groebner always did and factor now does.
    let (code, _, err) = run_bytes(&["--vars", "x"], b"x - 1\nx^2 - 1 \xe9\n");
    assert_eq!(code, 2);
    assert!(err.contains("line 2") && err.contains("UTF-8"), "{err}");
    // §3 item 10: an exponent tower beyond 2^64 is named as such, not as 18446744073709551615.
    let (code, _, err) = run(&["--vars", "x"], "x^9^9^9^9\n");
    assert_eq!(code, 2);
    assert!(err.contains("2^64 or more") && !err.contains("18446744073709551615"), "{err}");
    // Decimals are exact.
    let (code, out, err) = run(&["--vars", "x"], "0.5*x - 0.25\n");
    assert_eq!(code, 0, "{err}");
    assert_eq!(basis_lines(&out), ["x - 1/2"]);
}

#[test]
fn every_algorithm_gives_the_same_basis() {
    for alg in ["auto", "f4", "buchberger"] {
        let (code, out, err) = run(&["--algorithm", alg, "--vars", "x0,x1,x2,x3"], CYCLIC4);
        assert_eq!(code, 0, "{alg}: {err}");
        assert_eq!(basis_lines(&out), reference("cyclic4_grevlex"), "{alg}");
        let (code, out, err) =
            run(&["--algorithm", alg, "--order", "lex", "--vars", "x,y"], "2*x^2 + 2*y^2 - 2\nx - y\n");
        assert_eq!(code, 0, "{alg}: {err}");
        assert_eq!(basis_lines(&out), ["x - y", "y^2 - 1/2"], "{alg}");
        // The term budget binds every algorithm.
        let (code, _, err) = run(&["--algorithm", alg, "--vars", "x0,x1,x2,x3", "--max-terms", "3"], CYCLIC4);
        assert_eq!(code, 2, "{alg}");
        assert!(err.contains("--max-terms"), "{alg}: {err}");
    }
    let (code, _, err) = run(&["--algorithm", "magma", "--vars", "x"], "x\n");
    assert_eq!(code, 2);
    assert!(err.contains("magma") && err.contains("buchberger"), "{err}");
}

#[test]
fn help_teaches() {
    let (code, out, _) = run(&["--help"], "");
    assert_eq!(code, 0);
    for word in ["--order", "--vars", "--algorithm", "f4", "grevlex", "lex", "one polynomial per line", "seconds="] {
        assert!(out.contains(word), "help mentions {word}:\n{out}");
    }
}

#[test]
fn the_degree_and_terms_are_bounded_before_expansion() {
    // `(x+y)^100000` was expanded before its degree was checked.
    let (code, _, err) = run(&["--vars", "x,y"], "(x+y)^100000\n");
    assert_eq!(code, 2);
    assert!(err.contains("line 1") && err.contains("--max-degree"), "{err}");
    let (code, _, err) = run(&["--vars", "x,y,z,w"], "(x+y+z+w)^900\n");
    assert_eq!(code, 2);
    assert!(err.contains("the number of terms") && err.contains("--max-terms"), "{err}");
}
