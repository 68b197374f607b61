//! Issue 24 §§2, 3, 4, 8 run as a user would: every command answers within
//! a budget (exit 2 naming it), no wrong answer with exit 0 (the box's
//! range about a huge axis), nothing written half (a full tmpfs, where one
//! can be mounted), and messages that say what is wrong.

use super::tetrapair;

fn json(args: &[&str]) -> (i32, serde_json::Value, String) {
    let (code, out, err) = tetrapair(args);
    (code, serde_json::from_str(&out).unwrap_or(serde_json::Value::Null), err)
}

/// The range about z in the 2 x 3 x 4 box: tan(theta/2) = 2/3 (the known
/// answer of `tests/cli/box_range.rs`), the limit of (0, 1, N) as N grows.
fn about_z() -> f64 {
    2.0 * (2f64 / 3.0).atan().to_degrees()
}

#[test]
fn limit_box_about_a_huge_axis_is_right_not_180_or_nan() {
    // 10^200 printed 180 deg (tau underflowed while |a| did not), 10^100
    // was right; the evaluation is now free of cancellation and overflow.
    for axis in ["0, 1, 10^100", "0, 1, 10^200"] {
        let (code, v, err) = json(&["limit", "--box", "2, 3, 4", "--axis", axis, "--format", "json"]);
        assert_eq!(code, 0, "{axis}: {err}");
        let theta = v["theta_max_deg"].as_f64().unwrap_or(f64::NAN);
        assert!((theta - about_z()).abs() < 1e-3, "{axis}: theta {theta}, {v}");
    }
}

#[test]
fn limit_box_axis_is_printed_as_its_primitive_integer_vector() {
    // (0, 0, 10^1000) printed NaN, (0, 0, 10^30) `sqrt(10^60)*t, ...`:
    // both are the axis (0, 0, 1).
    let (_, want, _) = tetrapair(&["limit", "--box", "2, 3, 4", "--axis", "0, 0, 1"]);
    for axis in ["0, 0, 10^30", "0, 0, 10^1000", "0, 0, 1/2"] {
        let (code, out, err) = tetrapair(&["limit", "--box", "2, 3, 4", "--axis", axis]);
        assert_eq!(code, 0, "{axis}: {err}");
        assert_eq!(out, want, "{axis}");
    }
    assert!(want.contains("axis: (0, 0, 1)\n") && want.contains("tan(theta/2) = 2/3"), "{want}");
    // The cube too: a rational axis is its primitive direction.
    let (_, cube, _) = tetrapair(&["limit", "--axis", "0, 1/2, 10^30"]);
    let (_, prim, _) = tetrapair(&["limit", "--axis", "0, 1, 2000000000000000000000000000000"]);
    assert_eq!(cube, prim);
}

#[test]
fn limit_box_past_the_axis_budget_is_exit_2_naming_it() {
    // These ran for a minute (0, 1/10^1000, 1 then printed 180 deg).
    for axis in ["0, 1, 10^1000", "0, 1, 10^100000", "0, 1/10^1000, 1"] {
        let (code, out, err) = tetrapair(&["limit", "--box", "2, 3, 4", "--axis", axis]);
        assert_eq!(code, 2, "{axis}: {out}");
        assert!(out.is_empty(), "{out}");
        assert!(err.contains("--axis") && err.contains("budget exceeded") && err.contains("768 bits"), "{err}");
    }
}

#[test]
fn limit_box_edge_contact_end_prints_no_empty_coincidences() {
    let (code, out, err) = tetrapair(&["limit", "--box", "2, 3, 4", "--axis", "1, 1, 0"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("ends at: edge contact at a segment end\n"), "{out}");
    assert!(!out.contains("(none)"), "{out}");
}

#[test]
fn box_sizes_past_the_bit_budget_are_exit_2_at_once() {
    // Each ran past 60 s (or without end) before.
    for size in ["10^1000, 2, 3", "1/10^1000, 2, 3", "(1+1)^100000, 3, 4", "(10^1000)^100000, 1, 1", "2^100, 1, 1"] {
        for cmd in ["components", "poses"] {
            let (code, out, err) = tetrapair(&[cmd, "--box", size]);
            assert_eq!(code, 2, "{cmd} {size}: {out}");
            assert!(err.contains("budget exceeded") && err.contains("below 2^100"), "{cmd} {size}: {err}");
        }
    }
    let (code, _, err) = tetrapair(&["limit", "--box", "10^1000, 2, 3", "--axis", "0, 0, 1"]);
    assert!(code == 2 && err.contains("below 2^100"), "{err}");
    // The largest size within the budget is accepted (parsed, not run).
    let (code, _, err) = tetrapair(&["limit", "--box", "4294967295, 2, 3", "--axis", "0, 1, 10^1000"]);
    assert!(code == 2 && err.contains("--axis") && !err.contains("edge length"), "{err}");
}

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("tetrapair-trust-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn mechanism_file_reads_are_capped() {
    // /dev/zero was read without end (8 GB in 10 s).
    let (code, _, err) = tetrapair(&["components", "--mechanism", "/dev/zero"]);
    assert_eq!(code, 2);
    assert!(err.contains("larger than 1048576 bytes") && err.contains("budget exceeded"), "{err}");
}

#[test]
fn mechanism_file_format_by_extension_in_any_case_or_by_content() {
    let toml = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/box_2_2_3.toml")).unwrap();
    let dir = scratch("formats");
    let (_, want, _) = tetrapair(&["components", "--box", "2, 2, 3"]);
    // `.TOML` was read as JSON; TOML in `box.txt` got a JSON error.
    for name in ["box.TOML", "box.txt"] {
        let p = dir.join(name);
        std::fs::write(&p, &toml).unwrap();
        let (code, out, err) = tetrapair(&["components", "--mechanism", p.to_str().unwrap()]);
        assert_eq!(code, 0, "{name}: {err}");
        assert_eq!(out, want, "{name}");
    }
    // A syntax error in a sniffed file says which format was assumed.
    let p = dir.join("broken.txt");
    std::fs::write(&p, "vertices = [").unwrap();
    let (code, _, err) = tetrapair(&["components", "--mechanism", p.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("TOML syntax") && err.contains("read as TOML"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_float_coordinate_is_answered_with_its_own_text() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/cube.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut v = v;
    v["vertices"]["P1"][0] = serde_json::json!(1.5);
    let dir = scratch("float");
    let p = dir.join("m.json");
    std::fs::write(&p, v.to_string()).unwrap();
    let (code, _, err) = tetrapair(&["components", "--mechanism", p.to_str().unwrap()]);
    assert_eq!(code, 2);
    // It said `write the number as a string ("1/2")` for 1.5.
    assert!(err.contains("\"1.5\"") && !err.contains("\"1/2\""), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn scientific_notation_is_named_with_what_to_write() {
    for args in [
        &["limit", "--axis", "0, 0, 1e30"][..],
        &["limit", "--box", "2, 3, 4", "--axis", "0, 0, 2.5E-3"][..],
        &["components", "--box", "1e3, 2, 3"][..],
    ] {
        let (code, _, err) = tetrapair(args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains("scientific notation") && err.contains("10^30"), "{args:?}: {err}");
    }
}

#[test]
fn verify_claim_takes_commas_and_marks_claims_not_run() {
    let (code, out, err) = tetrapair(&["verify", "--claim", "C20,C05", "--no-timings", "--quiet"]);
    assert_eq!(code, 0, "{err}");
    let row = |id: &str| out.lines().find(|l| l.starts_with(id)).unwrap_or("").to_string();
    assert!(row("C20").contains("proved") && row("C05").contains("proved"), "{out}");
    // The table showed `open` for claims not run while the summary said
    // `0 open`.
    assert!(row("C01").contains("not run") && !row("C01").contains("open"), "{out}");
    assert!(out.contains("0 open") && out.contains("not run (outside --claim)"), "{out}");
}

#[test]
fn help_texts_say_only_what_holds() {
    // `verify --box` always exited 2; it is an option of `report` only.
    let (code, _, err) = tetrapair(&["verify", "--box", "1, 2, 3"]);
    assert_eq!(code, 2);
    assert!(err.contains("--box"), "{err}");
    let (_, verify_help, _) = tetrapair(&["verify", "--help"]);
    assert!(!verify_help.contains("--box"), "{verify_help}");
    let (_, report_help, _) = tetrapair(&["report", "--help"]);
    assert!(report_help.contains("--box"), "{report_help}");
    let (_, check_help, _) = tetrapair(&["check", "--help"]);
    assert!(!check_help.contains("issue #12"), "{check_help}");
    let (_, components_help, _) = tetrapair(&["components", "--help"]);
    assert!(!components_help.contains("mechanism::file") && components_help.contains("pairs"), "{components_help}");
}

/// Mount a tmpfs of `kib` KiB at a fresh directory, if this process may
/// (root in a container that allows it); `None` otherwise, and the caller
/// prints a visible SKIP.
fn small_tmpfs(name: &str, kib: u32) -> Option<std::path::PathBuf> {
    let dir = scratch(name);
    let ok = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", &format!("size={kib}k"), "tmpfs", dir.to_str().unwrap()])
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if ok {
        Some(dir)
    } else {
        let _ = std::fs::remove_dir_all(&dir);
        None
    }
}

fn unmount(dir: &std::path::Path) {
    let _ = std::process::Command::new("umount").arg(dir).status();
    let _ = std::fs::remove_dir_all(dir);
}

fn files_under(dir: &std::path::Path) -> Vec<(String, u64)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push((p.display().to_string(), p.metadata().unwrap().len()));
            }
        }
    }
    out
}

#[test]
fn a_full_disk_leaves_no_truncated_report() {
    // The box report left 40 960 of 44 458 bytes of report.json on a full
    // disk. On a 32 KiB tmpfs the bundle cannot fit: exit 2, nothing left.
    let Some(mnt) = small_tmpfs("full", 32) else {
        eprintln!("SKIP: a_full_disk_leaves_no_truncated_report: cannot mount a tmpfs here (the writer's seam test in tests/paper/files.rs still runs)");
        return;
    };
    let out = mnt.join("report");
    let (code, _, err) = tetrapair(&["report", "--box", "2, 3, 4", "--out", out.to_str().unwrap()]);
    let left = files_under(&mnt);
    unmount(&mnt);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("cannot write"), "{err}");
    assert!(left.is_empty(), "files left on the full disk: {left:?}");
    // The certificate script (about 9 KB) on a 4 KiB tmpfs: it left a
    // 0-byte file.
    let Some(mnt) = small_tmpfs("cert", 4) else {
        panic!("a tmpfs mounted once but not twice");
    };
    let cert = mnt.join("cert.py");
    let (ccode, _, cerr) = tetrapair(&["certificate", "--system", "sympy", "--out", cert.to_str().unwrap()]);
    let cleft = files_under(&mnt);
    unmount(&mnt);
    assert_eq!(ccode, 2, "{cerr}");
    assert!(cerr.contains("cannot write"), "{cerr}");
    assert!(cleft.is_empty(), "files left on the full disk: {cleft:?}");
}
