//! report.html in a real browser: when `/usr/bin/chromium` exists, render
//! the page headless with every host name unresolvable, check that the DOM
//! keeps every figure (`<svg>`) and formula (`<math>`), and that the
//! screenshot is a full, non-blank page; and, through ChromeDriver
//! (`/usr/bin/chromedriver`, spoken to in the W3C WebDriver protocol over
//! plain HTTP), that the interactive view runs without errors, that moving
//! a slider changes the drawing, that a pose button shows its pose, and
//! that the rendered topology figure has no overlapping boxes or texts and
//! no edge through a node box; then, in the same browser, the box report's
//! view at 2 × 3 × 4. Without the tools a test prints a visible `SKIP` and
//! passes, except under `CI=true`, where it fails.

use crate::common::layout::{self, Bx};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use tetrapair::proof::{registry, verify};
use tetrapair::report::{bundle, svg};

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Whether `tool` exists; if not, fail under `CI=true` and print a visible
/// SKIP elsewhere.
fn present(tool: &str, what: &str) -> bool {
    if Path::new(tool).exists() {
        return true;
    }
    assert!(
        std::env::var("CI").as_deref() != Ok("true"),
        "CI=true but {tool} is missing: the browser test cannot be skipped in CI"
    );
    println!("SKIP: {tool} not installed; {what} was not checked in a browser");
    eprintln!("SKIP: {tool} not installed; {what} was not checked in a browser");
    false
}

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
    // CI installs chromium: there a missing browser fails the run.
    if !present(CHROMIUM, "report.html") {
        return;
    }
    let report = verify(&registry::families(), &mut |_| {}).unwrap();
    let dir = tmp("bundle");
    bundle::write(&report, &dir, false).unwrap();
    let page = dir.join("report.html");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(!html.contains("http://") && !html.contains("https://"), "no network URL in the page");
    let figures = svg::all_figures(&report).unwrap().len();
    let formulas = report.formulas.len();

    // The DOM after loading with every host unresolvable.
    let dom = chromium(&page, &["--dump-dom".to_string()]);
    assert_eq!(dom.matches("<svg").count(), figures, "every figure in the DOM");
    assert_eq!(dom.matches("<math display=\"block\"").count(), formulas, "every formula in the DOM");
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

/// A minimal blocking HTTP/1.1 client for the WebDriver wire protocol:
/// one request per connection, JSON in and out.
mod http {
    use std::io::{Read, Write};
    use std::net::TcpStream;
    use std::time::Duration;

    fn dechunk(body: &[u8]) -> Vec<u8> {
        let mut out = Vec::new();
        let mut rest = body;
        while let Some(nl) = rest.windows(2).position(|w| w == b"\r\n") {
            let size = usize::from_str_radix(std::str::from_utf8(&rest[..nl]).unwrap_or("0").trim(), 16).unwrap_or(0);
            if size == 0 || rest.len() < nl + 2 + size {
                break;
            }
            out.extend_from_slice(&rest[nl + 2..nl + 2 + size]);
            rest = &rest[(nl + 4 + size).min(rest.len())..];
        }
        out
    }

    /// Send `method path` with an optional JSON body to 127.0.0.1:`port`;
    /// the status code and the parsed JSON answer.
    pub fn request(
        port: u16,
        method: &str,
        path: &str,
        body: Option<&serde_json::Value>,
    ) -> Result<(u16, serde_json::Value), String> {
        let mut s = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
        s.set_read_timeout(Some(Duration::from_secs(120))).map_err(|e| e.to_string())?;
        let text = body.map(|b| b.to_string()).unwrap_or_default();
        let req = format!(
            "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{text}",
            text.len()
        );
        s.write_all(req.as_bytes()).map_err(|e| e.to_string())?;
        // Read the header, then exactly Content-Length bytes (ChromeDriver
        // may keep the connection open after the answer).
        let mut raw = Vec::new();
        let mut buf = [0u8; 65536];
        let (split, head) = loop {
            if let Some(split) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
                break (split, String::from_utf8_lossy(&raw[..split]).to_string());
            }
            let n = s.read(&mut buf).map_err(|e| e.to_string())?;
            if n == 0 {
                return Err("connection closed before the header ended".into());
            }
            raw.extend_from_slice(&buf[..n]);
        };
        let length = head.lines().find_map(|l| {
            let (k, v) = l.split_once(':')?;
            k.trim().eq_ignore_ascii_case("content-length").then(|| v.trim().parse::<usize>().ok()).flatten()
        });
        loop {
            if length.is_some_and(|len| raw.len() >= split + 4 + len) {
                break;
            }
            let n = s.read(&mut buf).map_err(|e| e.to_string())?;
            if n == 0 {
                break;
            }
            raw.extend_from_slice(&buf[..n]);
        }
        if let Some(len) = length {
            raw.truncate(split + 4 + len);
        }
        let status: u16 = head.split_whitespace().nth(1).and_then(|c| c.parse().ok()).ok_or("no status")?;
        let mut body = raw[split + 4..].to_vec();
        if head.to_ascii_lowercase().contains("transfer-encoding: chunked") {
            body = dechunk(&body);
        }
        let v = serde_json::from_slice(&body).map_err(|e| format!("{e}: {}", String::from_utf8_lossy(&body)))?;
        Ok((status, v))
    }
}

/// A ChromeDriver process on a free port, and one session in it; both end
/// on drop.
struct Driver {
    child: std::process::Child,
    port: u16,
    session: String,
    profile: PathBuf,
}

impl Driver {
    fn start() -> Driver {
        let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let child = Command::new(CHROMEDRIVER)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("chromedriver starts");
        let start = Instant::now();
        loop {
            if let Ok((200, v)) = http::request(port, "GET", "/status", None) {
                if v["value"]["ready"] == true {
                    break;
                }
            }
            assert!(start.elapsed() < Duration::from_secs(30), "chromedriver not ready within 30 s");
            std::thread::sleep(Duration::from_millis(200));
        }
        let profile = tmp("webdriver-profile");
        let caps = serde_json::json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": CHROMIUM,
                "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                         "--disable-background-networking", "--disable-component-update", "--disable-sync",
                         "--host-resolver-rules=MAP * ~NOTFOUND", "--window-size=1400,1000",
                         format!("--user-data-dir={}", profile.display())]
            },
            "goog:loggingPrefs": {"browser": "ALL"}
        }}});
        let mut d = Driver { child, port, session: String::new(), profile };
        let (status, v) = http::request(port, "POST", "/session", Some(&caps)).expect("new session");
        assert_eq!(status, 200, "new session: {v}");
        d.session = v["value"]["sessionId"].as_str().expect("a session id").to_string();
        d
    }
    fn call(&self, method: &str, path: &str, body: serde_json::Value) -> serde_json::Value {
        let full = format!("/session/{}{path}", self.session);
        let body = if method == "GET" { None } else { Some(&body) };
        let (status, v) =
            http::request(self.port, method, &full, body).unwrap_or_else(|e| panic!("{method} {path}: {e}"));
        assert_eq!(status, 200, "{method} {path}: {v}");
        v["value"].clone()
    }
    fn script(&self, js: &str) -> serde_json::Value {
        self.call("POST", "/execute/sync", serde_json::json!({"script": js, "args": []}))
    }
    fn text(&self, id: &str) -> String {
        self.script(&format!("return document.getElementById('{id}').textContent;")).as_str().unwrap_or("").to_string()
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        if !self.session.is_empty() {
            let _ = http::request(self.port, "DELETE", &format!("/session/{}", self.session), None);
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.profile);
    }
}

/// An axis-aligned box (x0, y0, x1, y1) from a JSON `[x, y, w, h]`.
fn bx(v: &serde_json::Value) -> Bx {
    let n = |i: usize| v[i].as_f64().unwrap();
    (n(0), n(1), n(0) + n(2), n(1) + n(3))
}

/// Rendered boxes touch at their borders: overlaps and crossings count
/// beyond a hundredth of a pixel and a millionth of a segment.
fn overlap(a: Bx, b: Bx) -> bool {
    layout::overlap(a, b, 0.01)
}

fn crosses(p: (f64, f64), q: (f64, f64), b: Bx) -> bool {
    layout::crosses(p, q, b, 1e-6)
}

#[test]
fn interactive_view_and_topology_in_chromedriver() {
    if !present(CHROMIUM, "the interactive view") || !present(CHROMEDRIVER, "the interactive view") {
        return;
    }
    let report = verify(&registry::families(), &mut |_| {}).unwrap();
    let dir = tmp("webdriver-bundle");
    bundle::write(&report, &dir, false).unwrap();
    let page = dir.join("report.html");
    let d = Driver::start();
    d.call("POST", "/url", serde_json::json!({"url": format!("file://{}", page.display())}));

    // No errors: the page's own record, and the browser log where the
    // driver keeps one.
    let errors = d.script("return window.__errors;");
    assert_eq!(errors, serde_json::json!([]), "errors on the page: {errors}");
    if let Ok((200, v)) = http::request(
        d.port,
        "POST",
        &format!("/session/{}/se/log", d.session),
        Some(&serde_json::json!({"type": "browser"})),
    ) {
        let severe: Vec<&serde_json::Value> =
            v["value"].as_array().map(|a| a.iter().filter(|e| e["level"] == "SEVERE").collect()).unwrap_or_default();
        assert!(severe.is_empty(), "console errors: {severe:?}");
    }
    assert_eq!(d.text("view-name"), "BP", "the view opens at BP");

    // A slider moves Q: the drawing changes, and the exact end is named.
    let hash = |d: &Driver| d.script("return document.getElementById('view-canvas').getAttribute('data-hash');");
    let before = hash(&d);
    assert!(before.as_str().is_some_and(|h| !h.is_empty()), "the canvas is drawn: {before}");
    let slide = |d: &Driver, id: &str, v: usize| {
        d.script(&format!(
            "var e = document.getElementById('slider-{id}'); e.value = {v}; e.dispatchEvent(new Event('input')); return e.value;"
        ))
    };
    slide(&d, "type3-111", 30);
    let mid = hash(&d);
    assert_ne!(before, mid, "moving the type 3 slider changes the drawing");
    assert_eq!(d.text("view-param"), "s = 1/6");
    slide(&d, "type3-111", 60);
    assert_eq!(d.text("view-name"), "TF (1,1,1)", "the exact end of type 3 is TF");
    assert!(d.text("view-theta").starts_with("θ = 60.00"), "{}", d.text("view-theta"));
    assert_ne!(hash(&d), mid);
    slide(&d, "type1-z", 60);
    assert_eq!(d.text("view-name"), "CP z+90");
    assert_eq!(d.text("view-coincident").matches('=').count(), 4, "at CP all four vertex pairs coincide");

    // A pose button shows its pose.
    let el = d.call(
        "POST",
        "/element",
        serde_json::json!({"using": "css selector", "value": "button[data-pose=\"TV (1,1,0)\"]"}),
    );
    let id = el["element-6066-11e4-a52e-4f735466cecf"].as_str().expect("the TV (1,1,0) button").to_string();
    let before = hash(&d);
    d.call("POST", &format!("/element/{id}/click"), serde_json::json!({}));
    assert_eq!(d.text("view-name"), "TV (1,1,0)");
    assert_ne!(hash(&d), before, "the button redraws");
    // The button sets the sliders to the pose it shows: type 2's to its end
    // (TV), the others (type 3 and type 1, moved above) back to their start.
    let value = |d: &Driver, id: &str| {
        d.script(&format!("return document.getElementById('slider-{id}').value;")).as_str().unwrap_or("").to_string()
    };
    assert_eq!(
        (value(&d, "type2-110"), value(&d, "type3-111"), value(&d, "type1-z")),
        ("60".to_string(), "0".to_string(), "0".to_string())
    );
    // No page scrolls sideways at 1400 px.
    let wide = d.script("return [document.documentElement.scrollWidth, window.innerWidth];");
    assert!(wide[0].as_f64() <= wide[1].as_f64(), "the cube's page scrolls sideways: {wide}");
    let errors = d.script("return window.__errors;");
    assert_eq!(errors, serde_json::json!([]), "errors after interaction: {errors}");

    // The topology figure as rendered: node boxes and texts apart, no
    // edge through a node box.
    let geo = d.script(
        "var svg = document.getElementById('topology.svg').querySelector('svg');\
         svg.scrollIntoView();\
         var r = function (e) { var b = e.getBoundingClientRect(); return [b.x, b.y, b.width, b.height]; };\
         var rects = Array.prototype.map.call(svg.querySelectorAll('#topology-nodes rect'), r);\
         var texts = Array.prototype.map.call(svg.querySelectorAll('text'), function (t) { return [r(t), t.textContent]; });\
         var m = svg.getScreenCTM(); var pt = svg.createSVGPoint();\
         var tr = function (x, y) { pt.x = x; pt.y = y; var q = pt.matrixTransform(m); return [q.x, q.y]; };\
         var lines = Array.prototype.map.call(svg.querySelectorAll('#topology-edges line'), function (l) {\
           return [tr(l.x1.baseVal.value, l.y1.baseVal.value), tr(l.x2.baseVal.value, l.y2.baseVal.value)]; });\
         var legend = Array.prototype.map.call(svg.querySelectorAll(':scope > line'), function (l) { return l.getAttribute('stroke'); });\
         var nodeText = svg.querySelector('#topology-nodes text');\
         return {rects: rects, texts: texts, lines: lines, legend: legend, scale: m.a,\
                 node_px: nodeText.getBoundingClientRect().height};",
    );
    // Readable at 100 %: node labels (font size 9 in the figure's units)
    // at least 10 px; one colour per kind of edge in the legend.
    let scale = geo["scale"].as_f64().unwrap();
    assert!(9.0 * scale >= 10.0, "topology labels {:.1} px (scale {scale})", 9.0 * scale);
    let legend: Vec<&str> = geo["legend"].as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
    assert!(legend.len() >= 3, "{legend:?}");
    let mut distinct = legend.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), legend.len(), "legend colours shared: {legend:?}");
    let rects: Vec<_> = geo["rects"].as_array().unwrap().iter().map(bx).collect();
    let texts: Vec<(_, String)> =
        geo["texts"].as_array().unwrap().iter().map(|t| (bx(&t[0]), t[1].as_str().unwrap().to_string())).collect();
    assert_eq!(rects.len(), report.data.topology().unwrap().nodes.len(), "a box per node");
    let mut bad = Vec::new();
    for i in 0..rects.len() {
        for j in i + 1..rects.len() {
            if overlap(rects[i], rects[j]) {
                bad.push(format!("boxes {:?} and {:?}", rects[i], rects[j]));
            }
        }
    }
    for i in 0..texts.len() {
        for j in i + 1..texts.len() {
            if overlap(texts[i].0, texts[j].0) {
                bad.push(format!("texts `{}` and `{}`", texts[i].1, texts[j].1));
            }
        }
    }
    let inside = |p: (f64, f64), b: Bx| p.0 >= b.0 - 0.5 && p.0 <= b.2 + 0.5 && p.1 >= b.1 - 0.5 && p.1 <= b.3 + 0.5;
    for l in geo["lines"].as_array().unwrap() {
        let p = (l[0][0].as_f64().unwrap(), l[0][1].as_f64().unwrap());
        let q = (l[1][0].as_f64().unwrap(), l[1][1].as_f64().unwrap());
        for r in &rects {
            if !inside(p, *r) && !inside(q, *r) && crosses(p, q, *r) {
                bad.push(format!("edge {p:?}-{q:?} through box {r:?}"));
            }
        }
    }
    assert!(bad.is_empty(), "{} problems in the rendered topology figure:\n{}", bad.len(), bad.join("\n"));
    // The manifold figure: no label of a plane over another (BP and TF met).
    let planes = d.script(
        "var r = function (e) { var b = e.getBoundingClientRect(); return [b.x, b.y, b.width, b.height]; };\
         return [0, 1, 2].map(function (n) { var g = document.getElementById('plane-' + n);\
           return g ? Array.prototype.map.call(g.querySelectorAll('text'), function (t) { return [r(t), t.textContent]; }) : []; });",
    );
    for texts in planes.as_array().unwrap() {
        let texts: Vec<(Bx, String)> =
            texts.as_array().unwrap().iter().map(|t| (bx(&t[0]), t[1].as_str().unwrap().to_string())).collect();
        assert!(!texts.is_empty(), "the manifold figure's planes are drawn");
        for i in 0..texts.len() {
            for j in i + 1..texts.len() {
                assert!(
                    !overlap(texts[i].0, texts[j].0),
                    "manifold labels `{}` and `{}` overlap",
                    texts[i].1,
                    texts[j].1
                );
            }
        }
    }
    // The box report's view, and a mechanism's, in the same browser.
    box_report_view(&d);
    mechanism_report_view(&d);
    drop(d);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The box report's 3D view (issue #25 §4) at 2 × 3 × 4, in the driver's
/// session `d` (one browser for both pages): no errors, no sideways scroll
/// at 1400 px, a slider on the curve of rotations moves the frames, a
/// range slider ends at the pose the report names, a pose button sets the
/// sliders, a pair of the legend highlights.
fn box_report_view(d: &Driver) {
    use tetrapair::field::QMal;
    use tetrapair::mechanism::boxed::{self, BoxSpec};
    use tetrapair::mechanism::manifold::ManifoldBudget;
    let an = |t: &str| boxed::analyse(&BoxSpec::parse(t).unwrap(), QMal, &ManifoldBudget::default()).unwrap();
    let r = tetrapair::report::boxed::build(&an("2, 3, 4"), &an("2, 2, 2")).unwrap();
    let dir = tmp("webdriver-box");
    tetrapair::report::boxed::write(&r, &dir).unwrap();
    d.call("POST", "/url", serde_json::json!({"url": format!("file://{}", dir.join("report.html").display())}));
    let errors = d.script("return window.__errors;");
    assert_eq!(errors, serde_json::json!([]), "errors on the page: {errors}");
    let wide = d.script("return [document.documentElement.scrollWidth, window.innerWidth];");
    assert!(wide[0].as_f64() <= wide[1].as_f64(), "the box's page scrolls sideways: {wide}");
    assert_eq!(d.text("view-name"), "BP", "the view opens at BP");
    let hash = |d: &Driver| d.script("return document.getElementById('view-canvas').getAttribute('data-hash');");
    let slide = |d: &Driver, id: &str, v: usize| {
        d.script(&format!(
            "var e = document.getElementById('slider-{id}'); e.value = {v}; e.dispatchEvent(new Event('input')); return e.value;"
        ))
    };
    let value = |d: &Driver, id: &str| {
        d.script(&format!("return document.getElementById('slider-{id}').value;")).as_str().unwrap_or("").to_string()
    };
    // The curve of rotations on two quadrics (real at 2 × 3 × 4): a
    // slider per real branch, and moving it moves the frames.
    let curve = r.view.motions.iter().find(|m| m.id.starts_with("curve-")).expect("a real branch of the curve");
    slide(d, &curve.id, 0);
    let start = hash(d);
    slide(d, &curve.id, 20);
    assert_ne!(hash(d), start, "the curve's slider moves the frames");
    assert!(d.text("view-motion").contains("floating point"), "{}", d.text("view-motion"));
    // A range from BP ends at the pose the report names.
    let range = r.view.motions.iter().find(|m| m.id.starts_with("range-")).expect("a range from BP");
    let end = range.samples.last().unwrap().pose.name.clone().expect("the end is named");
    assert!(r.catalog.poses.iter().any(|p| p.name == end), "{end} is a pose of the catalog");
    slide(d, &range.id, range.samples.len() - 1);
    assert_eq!(d.text("view-name"), end);
    assert_eq!(value(d, &curve.id), "0", "moving one slider resets the others");
    // A pose button sets the sliders: the range end's slider to its end.
    let pose =
        r.view.poses.iter().find(|p| p.at.as_ref().is_some_and(|a| a.0 != range.id && a.1 > 0)).expect("another end");
    let (at, i) = pose.at.clone().unwrap();
    let name = pose.pose.name.clone().unwrap();
    d.script(&format!(
        "Array.prototype.filter.call(document.querySelectorAll('button[data-pose]'), function (b) {{ return b.getAttribute('data-pose') === {}; }})[0].click(); return 0;",
        serde_json::json!(name)
    ));
    assert_eq!(d.text("view-name"), name);
    assert_eq!((value(d, &at), value(d, &range.id)), (i.to_string(), "0".to_string()));
    // Hovering a pair highlights its two edges.
    let before = hash(d);
    d.script(
        "document.querySelector('#view-pairs [data-pair=\"0\"]').dispatchEvent(new Event('mouseenter')); return 0;",
    );
    assert_ne!(hash(d), before, "hovering a pair redraws it highlighted");
    let errors = d.script("return window.__errors;");
    assert_eq!(errors, serde_json::json!([]), "errors after interaction: {errors}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 3D view of a mechanism that is not a box (issue #23 item 5): the
/// moved cube, drawn from its own vertices with no outline; no errors, no
/// sideways scroll, a range slider ends at the pose the report names.
fn mechanism_report_view(d: &Driver) {
    use tetrapair::field::QMal;
    use tetrapair::mechanism::boxed;
    use tetrapair::mechanism::manifold::ManifoldBudget;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/mechanisms/cube_rotated.json");
    let file = tetrapair::cli::mechanism_file::load(path).unwrap();
    let an = boxed::analyse_mechanism(&file.mechanism, QMal, &ManifoldBudget::default()).unwrap();
    let r = tetrapair::report::boxed::build_mechanism(&an, "the moved cube").unwrap();
    assert!(r.view.no_outline && r.view.half.is_none());
    let dir = tmp("webdriver-mechanism");
    tetrapair::report::boxed::write(&r, &dir).unwrap();
    d.call("POST", "/url", serde_json::json!({"url": format!("file://{}", dir.join("report.html").display())}));
    let errors = d.script("return window.__errors;");
    assert_eq!(errors, serde_json::json!([]), "errors on the page: {errors}");
    let wide = d.script("return [document.documentElement.scrollWidth, window.innerWidth];");
    assert!(wide[0].as_f64() <= wide[1].as_f64(), "the mechanism's page scrolls sideways: {wide}");
    assert_eq!(d.text("view-name"), "BP", "the view opens at BP");
    let range = r.view.motions.iter().find(|m| m.id.starts_with("range-")).expect("a range from BP");
    let end = range.samples.last().unwrap().pose.name.clone().expect("the end is named");
    d.script(&format!(
        "var e = document.getElementById('slider-{}'); e.value = {}; e.dispatchEvent(new Event('input')); return 0;",
        range.id,
        range.samples.len() - 1
    ));
    assert_eq!(d.text("view-name"), end);
    let errors = d.script("return window.__errors;");
    assert_eq!(errors, serde_json::json!([]), "errors after interaction: {errors}");
    let _ = std::fs::remove_dir_all(&dir);
}
