//! The C03 certificates: the SymPy script is snapshotted; both scripts are
//! run where their system is installed (`python3 -c "import sympy"`,
//! `Singular`). A missing system is a visible `SKIP:` line on the
//! terminal (written past the test harness's capture), except under
//! `CI=true`, where CI installs both systems and a skip FAILS the run.

use std::io::Write;
use std::process::Command;
use tetrapair::mechanism::manifold::certificate::{certificate_text, System};

/// Whether this is a CI run (`CI=true`): there a skipped external test is a
/// failure, not a notice.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// A notice the harness does not capture: the print macros inside a
/// passing test are swallowed, a write to the stderr handle is not.
pub fn notice(msg: &str) {
    let _ = writeln!(std::io::stderr(), "{msg}");
}

/// Whether `cmd args` runs successfully, so that the external run can
/// happen. A missing system is a SKIP notice, or under `CI=true` a panic
/// naming it (CI runs the suite once, so nothing else may skip it).
fn available(cmd: &str, args: &[&str], what: &str) -> bool {
    if Command::new(cmd).args(args).output().map(|o| o.status.success()).unwrap_or(false) {
        return true;
    }
    let msg = format!("`{cmd} {}` failed, so {what} was not run", args.join(" "));
    assert!(!in_ci(), "CI=true and {msg}: CI installs SymPy and Singular, so a skip is a failure");
    notice(&format!("SKIP: {msg}"));
    false
}

#[test]
fn a_missing_system_skips_visibly_and_fails_under_ci() {
    // The rule itself, on a command that exists nowhere; run in a child
    // copy of this test binary so that `CI` can be set for it alone.
    if std::env::var_os("TETRAPAIR_PROBE_MISSING").is_some() {
        let _ = available("tetrapair-no-such-system", &["--version"], "the probe");
        return;
    }
    let exe = std::env::current_exe().expect("this test binary");
    // The test's name in the harness: its module path without the crate's name.
    let module = module_path!().split_once("::").map_or("", |(_, m)| m);
    let name = format!("{module}::a_missing_system_skips_visibly_and_fails_under_ci");
    for (ci, want_success) in [("true", false), ("", true)] {
        let out = Command::new(&exe)
            .args(["--exact", &name, "--nocapture"])
            .env("TETRAPAIR_PROBE_MISSING", "1")
            .env("CI", ci)
            .output()
            .expect("the test binary runs");
        let all = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        assert_eq!(out.status.success(), want_success, "CI={ci:?}:\n{all}");
        if want_success {
            assert!(all.contains("SKIP: `tetrapair-no-such-system --version` failed"), "{all}");
        } else {
            assert!(all.contains("CI=true and"), "{all}");
        }
    }
}

fn write(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("tetrapair-cert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn sympy_certificate_text() {
    let text = certificate_text(System::Sympy).unwrap();
    assert!(text.contains("TOOL_MINORS"));
    assert_snap!("certificate_sympy", text);
}

#[test]
fn sympy_certificate_passes() {
    if !available("python3", &["-c", "import sympy"], "the SymPy certificate") {
        return;
    }
    let path = write("c03.py", &certificate_text(System::Sympy).unwrap());
    let out = Command::new("python3").arg(&path).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.trim_end().ends_with("ALL OK"), "{stdout}");
    assert!(!stdout.contains("FAIL"), "{stdout}");
}

#[test]
fn singular_certificate_passes() {
    if !available("Singular", &["--version"], "the Singular certificate") {
        return;
    }
    let path = write("c03.sing", &certificate_text(System::Singular).unwrap());
    let out = Command::new("Singular").args(["-q"]).arg(&path).stdin(std::process::Stdio::null()).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    // Singular cannot set an exit status from a script: the verdict is the last line.
    assert!(stdout.trim_end().ends_with("ALL OK"), "{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(!stdout.contains("FAIL"), "{stdout}");
}

#[test]
fn a_wrong_embedded_result_fails_the_certificate() {
    // Negative control: corrupt one embedded factor; the script must fail.
    if !available("Singular", &["--version"], "the negative control of the Singular certificate") {
        return;
    }
    let text = certificate_text(System::Singular).unwrap();
    let bad = text.replacen("pr = (-24)", "pr = (24)", 1);
    assert_ne!(bad, text, "the corruption must apply");
    let path = write("c03_bad.sing", &bad);
    let out = Command::new("Singular").args(["-q"]).arg(&path).stdin(std::process::Stdio::null()).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("FAIL minor"), "{stdout}");
    assert!(stdout.trim_end().ends_with("CERTIFICATE FAILED"), "{stdout}");
}
