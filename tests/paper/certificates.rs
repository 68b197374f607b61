//! The C03 certificates: the SymPy script is snapshotted; both scripts are
//! run where their system is installed (`python3 -c "import sympy"`,
//! `Singular`), and otherwise a visible `SKIP:` notice is printed.

use std::process::Command;
use tetrapair::mechanism::manifold::certificate::{certificate_text, System};

/// Whether `cmd args` runs successfully. With `TETRAPAIR_CERTIFICATES_RAN`
/// set (by `.ci/run` for its second pass under `cargo insta test`, after
/// the first pass ran the external systems) the external runs are skipped
/// with a printed notice, so that the slow SymPy run happens once per CI.
fn available(cmd: &str, args: &[&str]) -> bool {
    if std::env::var_os("TETRAPAIR_CERTIFICATES_RAN").is_some() {
        eprintln!("SKIP: TETRAPAIR_CERTIFICATES_RAN is set: `{cmd}` already ran the certificates in this CI run");
        return false;
    }
    Command::new(cmd).args(args).output().map(|o| o.status.success()).unwrap_or(false)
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
    if !available("python3", &["-c", "import sympy"]) {
        eprintln!("SKIP: SymPy not available (python3 -c 'import sympy' failed); the SymPy certificate was not run");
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
    if !available("Singular", &["--version"]) {
        eprintln!("SKIP: Singular not installed; the Singular certificate was not run");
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
    if !available("Singular", &["--version"]) {
        eprintln!("SKIP: Singular not installed; the negative control of the certificate was not run");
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
