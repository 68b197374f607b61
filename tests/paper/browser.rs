//! report.html in a real browser: when `/usr/bin/chromium` exists, render
//! the page headless with every host name unresolvable, check that the DOM
//! keeps every figure (`<svg>`) and formula (`<math>`), and that the
//! screenshot is a full, non-blank page. Without chromium the test prints a
//! visible `SKIP` and passes, except under `CI=true`, where it fails.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use tetrapair::proof::{registry, verify};
use tetrapair::report::{bundle, svg};

const CHROMIUM: &str = "/usr/bin/chromium";

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tetrapair-browser-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run chromium headless on `page` with extra arguments; return stdout.
/// Fails the test after 120 s.
fn chromium(page: &Path, extra: &[String]) -> String {
    let profile = tmp(&format!("profile-{}", extra.len()));
    let mut child = Command::new(CHROMIUM)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--host-resolver-rules=MAP * ~NOTFOUND",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(format!("file://{}", page.display()))
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut stdout, &mut s);
        s
    });
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("chromium did not finish within 120 s");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let _ = std::fs::remove_dir_all(&profile);
    reader.join().unwrap()
}

/// Width and height from a PNG's IHDR chunk.
fn png_size(png: &[u8]) -> Option<(u32, u32)> {
    if png.len() < 24 || &png[..8] != b"\x89PNG\r\n\x1a\n" || &png[12..16] != b"IHDR" {
        return None;
    }
    let be = |i: usize| u32::from_be_bytes([png[i], png[i + 1], png[i + 2], png[i + 3]]);
    Some((be(16), be(20)))
}

#[test]
fn png_header_decoding() {
    let mut h = b"\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR".to_vec();
    h.extend(1200u32.to_be_bytes());
    h.extend(3000u32.to_be_bytes());
    assert_eq!(png_size(&h), Some((1200, 3000)));
    assert_eq!(png_size(b"GIF89a"), None);
}

#[test]
fn report_html_renders_offline_in_chromium() {
    if !Path::new(CHROMIUM).exists() {
        // CI installs chromium: there a missing browser fails the run.
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI=true but {CHROMIUM} is missing: the browser test cannot be skipped in CI"
        );
        println!("SKIP: chromium not installed ({CHROMIUM}); report.html was not checked in a browser");
        eprintln!("SKIP: chromium not installed ({CHROMIUM}); report.html was not checked in a browser");
        return;
    }
    let report = verify(&registry::families(), &mut |_| {}).unwrap();
    let dir = tmp("bundle");
    bundle::write(&report, &dir, false).unwrap();
    let page = dir.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(!html.contains("http://") && !html.contains("https://"), "no network URL in the page");
    let figures = svg::all_figures().unwrap().len();
    let formulas = report.formulas.len();

    // The DOM after loading with every host unresolvable.
    let dom = chromium(&page, &["--dump-dom".to_string()]);
    assert_eq!(dom.matches("<svg").count(), figures, "every figure in the DOM");
    assert_eq!(dom.matches("<math").count(), formulas, "every formula in the DOM");
    assert!(dom.contains("C22"), "C22 is in the DOM");
    assert!(dom.contains("C21"), "the verdict table is in the DOM");

    // The screenshot: a full page, far larger than a blank one.
    let png_path = dir.join("report.png");
    chromium(&page, &[format!("--screenshot={}", png_path.display()), "--window-size=1200,3000".to_string()]);
    let png = std::fs::read(&png_path).unwrap();
    assert_eq!(png_size(&png), Some((1200, 3000)));
    assert!(png.len() > 100_000, "a blank 1200x3000 page is about 17 kB; got {} bytes", png.len());
    let _ = std::fs::remove_dir_all(&dir);
}
