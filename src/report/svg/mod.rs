//! SVG figures written by hand: the rotational manifold (Figs. 6–7 of the
//! paper) and motion frames (Figs. 9–12), still and animated.
//!
//! Canonical form: every coordinate printed with exactly two decimals
//! ([`num`]), `-0.00` folded to `0.00`, attributes in a fixed order, no
//! timestamps or random identifiers, so a figure is deterministic to the
//! byte. Floating point is used only for drawing; every figure's caption
//! says which of its numbers are numeric.

pub mod boxed;
pub mod frames;
pub mod manifold;
pub mod topology;

use std::fmt::Write;

/// A finished figure: a file name (`manifold.svg`), a caption, the SVG text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Figure {
    /// File name under `figures/`.
    pub name: String,
    /// The caption (plain text).
    pub caption: String,
    /// The SVG document (with XML declaration and namespace).
    pub svg: String,
}

impl Figure {
    /// The SVG element alone (no XML declaration, no namespace), for
    /// inlining into HTML.
    pub fn inline(&self) -> String {
        let body = self.svg.trim_start_matches(XML_DECL).trim_start();
        body.replacen(&format!(" xmlns=\"{SVG_NS}\""), "", 1)
    }
}

/// The SVG namespace.
pub const SVG_NS: &str = "http://www.w3.org/2000/svg";
const XML_DECL: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>";

/// A number with two decimals, `-0.00` printed as `0.00`; non-finite
/// values (a caller bug) print as `0.00`.
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return "0.00".to_string();
    }
    let s = format!("{x:.2}");
    if s == "-0.00" {
        "0.00".to_string()
    } else {
        s
    }
}

/// Escape text for XML character data and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// An SVG document under construction.
#[derive(Clone, Debug)]
pub struct Doc {
    width: f64,
    height: f64,
    body: String,
}

impl Doc {
    /// An empty document of the given size (user units = pixels).
    pub fn new(width: f64, height: f64) -> Self {
        Doc { width, height, body: String::new() }
    }
    /// Append raw, already well-formed markup.
    pub fn raw(&mut self, s: &str) {
        self.body.push_str(s);
        self.body.push('\n');
    }
    /// A line segment.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), style: &str) {
        let _ = writeln!(
            self.body,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {style}/>",
            num(a.0),
            num(a.1),
            num(b.0),
            num(b.1)
        );
    }
    /// A circle.
    pub fn circle(&mut self, c: (f64, f64), r: f64, style: &str) {
        let _ = writeln!(self.body, "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {style}/>", num(c.0), num(c.1), num(r));
    }
    /// Text at a point (escaped).
    pub fn text(&mut self, at: (f64, f64), s: &str, style: &str) {
        let _ = writeln!(self.body, "<text x=\"{}\" y=\"{}\" {style}>{}</text>", num(at.0), num(at.1), escape(s));
    }
    /// A polyline through points.
    pub fn polyline(&mut self, pts: &[(f64, f64)], style: &str) {
        let _ = writeln!(self.body, "<polyline points=\"{}\" {style}/>", points(pts));
    }
    /// The finished document.
    pub fn finish(self, title: &str) -> String {
        format!(
            "{XML_DECL}\n<svg xmlns=\"{SVG_NS}\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
             font-family=\"sans-serif\" font-size=\"12\">\n<title>{t}</title>\n\
             <rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n{b}</svg>\n",
            w = num(self.width),
            h = num(self.height),
            t = escape(title),
            b = self.body
        )
    }
}

/// The `points` attribute value of a polyline or polygon.
pub fn points(pts: &[(f64, f64)]) -> String {
    pts.iter().map(|p| format!("{},{}", num(p.0), num(p.1))).collect::<Vec<_>>().join(" ")
}

/// Every figure of the report, in a fixed order; captions that state a
/// verdict take it from `r`.
pub fn all_figures(r: &crate::proof::VerifyReport) -> crate::error::Result<Vec<Figure>> {
    let mut v = vec![manifold::manifold(r.claims.iter().find(|c| c.id() == "C18"))];
    v.extend(frames::frame_figures()?);
    v.extend(topology::figure()?);
    Ok(v)
}
