//! The `groebner` example as a command: cyclic-4 in grevlex against the
//! stored reference basis, a small lex basis, and malformed input, an
//! unknown variable and a bad order rejected with exit status 2.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// The built example, (re)built with the profile of this test binary so
/// that it is never stale (examples live in `target/<profile>/examples/`).
fn example() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    let profile_dir = exe.parent().and_then(|d| d.parent()).expect("target/<profile>/deps").to_path_buf();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let mut build = Command::new(cargo);
    build.args(["build", "--quiet", "--example", "groebner"]).current_dir(env!("CARGO_MANIFEST_DIR"));
    if profile_dir.file_name().is_some_and(|n| n == "release") {
        build.arg("--release");
    }
    assert!(build.status().expect("cargo runs").success(), "building the example");
    profile_dir.join("examples").join("groebner")
}

/// Run the example with `args` and `stdin`: (exit code, stdout, stderr).
fn run(args: &[&str], stdin: &str) -> (i32, String, String) {
    let mut child = Command::new(example())
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the example runs");
    // The example may exit before reading (a bad flag): a closed pipe is
    // then expected, and the exit status below says what happened.
    let _ = child.stdin.take().expect("piped").write_all(stdin.as_bytes());
    let out = child.wait_with_output().expect("finishes");
    let s = |b: Vec<u8>| String::from_utf8(b).expect("utf-8");
    (out.status.code().unwrap_or(-1), s(out.stdout), s(out.stderr))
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
fn help_teaches() {
    let (code, out, _) = run(&["--help"], "");
    assert_eq!(code, 0);
    for word in ["--order", "--vars", "grevlex", "lex", "one polynomial per line", "seconds="] {
        assert!(out.contains(word), "help mentions {word}:\n{out}");
    }
}
