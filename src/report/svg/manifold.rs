//! The rotational manifold in three orthogonal planes (after Figs. 6–7 of
//! the paper): in each principal plane θi θj of the ball θ ≤ π, the type 1
//! directions (the axes), the type 2 directions (the diagonals), the
//! projection of the type 3 directions (body diagonals projected onto the
//! plane), and the singular endpoints: CP at θ = π/2 on the axes, TV at
//! θ = atan √2 on the diagonals, TF at θ = π/3 on the body diagonals
//! (projected), BP at the origin. The curve of Eq. (5) is drawn as read,
//! where it is well-defined, and labelled with the verdict of claim C18
//! (computed in the same run; "not decided" when C18 did not run).
//!
//! All positions are floating point (drawing only).

use super::{Doc, Figure};
use crate::proof::{ClaimResult, Verdict};
use std::f64::consts::PI;

const PANEL: f64 = 320.0;
const RADIUS: f64 = 130.0;
const TOP: f64 = 30.0;

/// Eq. (5) as read: tan(θij/2) = (θ/(4θiθj))·[√(θ² + 10θiθj) − θi − θj],
/// with the absolute values |θi|, |θj| (signs are not distinguished in
/// print) and θ = 1 (the right side is homogeneous of degree 0). At θi = 0
/// or θj = 0 the text's limit π/2. `None` where the reading is not a real
/// angle.
pub fn eq5_as_read(ti: f64, tj: f64) -> Option<f64> {
    let (a, b) = (ti.abs(), tj.abs());
    let n = (a * a + b * b).sqrt();
    if n == 0.0 {
        return None;
    }
    let (a, b) = (a / n, b / n);
    if a * b < 1e-12 {
        return Some(PI / 2.0);
    }
    let rad = 1.0 + 10.0 * a * b;
    if rad < 0.0 {
        return None;
    }
    let t = (rad.sqrt() - a - b) / (4.0 * a * b);
    let th = 2.0 * t.atan();
    (th.is_finite() && th > 0.0).then_some(th)
}

/// What the figure says about Eq. (5): from the verdict of C18.
fn eq5_status(c18: Option<&ClaimResult>) -> String {
    match c18.map(ClaimResult::verdict) {
        Some(Verdict::Proved) => {
            "C18 proved: the boundary of the physical region, where a vertex of Q meets a vertex of P".into()
        }
        Some(Verdict::Open) => {
            "C18 open: a vertex of Q meets a vertex of P on it (proved); that it bounds the physical region is checked on rays only".into()
        }
        None => "C18 not decided in this run".into(),
        Some(v) => format!("C18 {v}: see its finding"),
    }
}

/// The figure `manifold.svg`; `c18` is the result of claim C18 (Eq. (5)),
/// whose verdict the legend and caption state.
pub fn manifold(c18: Option<&ClaimResult>) -> Figure {
    let status = eq5_status(c18);
    let planes = [("θx", "θy"), ("θy", "θz"), ("θz", "θx")];
    let mut d = Doc::new(3.0 * PANEL, PANEL + 180.0);
    let eq5: Option<Vec<(f64, f64)>> = (0..=360)
        .map(|k| k as f64 * PI / 180.0)
        .map(|p| eq5_as_read(p.cos(), p.sin()).map(|r| (r * p.cos(), r * p.sin())))
        .collect();
    for (n, (hi, vj)) in planes.iter().enumerate() {
        let cx = n as f64 * PANEL + PANEL / 2.0;
        let cy = TOP + PANEL / 2.0;
        let s = RADIUS / PI;
        let at = |u: f64, v: f64| (cx + s * u, cy - s * v);
        d.raw(&format!("<g id=\"plane-{n}\">"));
        d.text((cx, TOP - 8.0), &format!("plane {hi} {vj}"), "text-anchor=\"middle\" font-weight=\"bold\"");
        d.circle((cx, cy), RADIUS, "fill=\"none\" stroke=\"#999999\" stroke-width=\"1\"");
        // Type 1: the axes.
        d.line(at(-PI, 0.0), at(PI, 0.0), "stroke=\"#1f4e9e\" stroke-width=\"2\"");
        d.line(at(0.0, -PI), at(0.0, PI), "stroke=\"#1f4e9e\" stroke-width=\"2\"");
        d.text(at(PI, 0.0), hi, "dx=\"4\" dy=\"4\"");
        d.text(at(0.0, PI), vj, "dx=\"4\" dy=\"-4\"");
        // Type 2: the diagonals.
        let c = std::f64::consts::FRAC_1_SQRT_2;
        for (sx, sy) in [(1.0, 1.0), (1.0, -1.0)] {
            d.line(
                at(-PI * c * sx, -PI * c * sy),
                at(PI * c * sx, PI * c * sy),
                "stroke=\"#2e8b3e\" stroke-width=\"2\"",
            );
        }
        // Type 3 projected: length θ·√(2/3) along the diagonals.
        let p3 = (2.0f64 / 3.0).sqrt();
        for (sx, sy) in [(1.0, 1.0), (1.0, -1.0)] {
            d.line(
                at(-PI * p3 * c * sx, -PI * p3 * c * sy),
                at(PI * p3 * c * sx, PI * p3 * c * sy),
                "stroke=\"#d9822b\" stroke-width=\"4\" stroke-dasharray=\"4 4\" stroke-opacity=\"0.8\"",
            );
        }
        // Eq. (5) as read.
        if let Some(curve) = &eq5 {
            let pts: Vec<(f64, f64)> = curve.iter().map(|&(u, v)| at(u, v)).collect();
            d.polyline(&pts, "fill=\"none\" stroke=\"#8a2be2\" stroke-width=\"1.5\" stroke-dasharray=\"2 3\"");
        }
        // Singular endpoints.
        for (u, v) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
            let p = at(u * PI / 2.0, v * PI / 2.0);
            d.circle(p, 4.0, "fill=\"#1f4e9e\"");
            d.text(p, "CP", "dx=\"5\" dy=\"-5\" fill=\"#1f4e9e\"");
        }
        let tv = 2.0f64.sqrt().atan();
        let tf = PI / 3.0 * p3;
        for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            let p = at(tv * c * sx, tv * c * sy);
            d.circle(p, 4.0, "fill=\"#2e8b3e\"");
            d.text(p, "TV", "dx=\"5\" dy=\"12\" fill=\"#2e8b3e\"");
            let q = at(tf * c * sx, tf * c * sy);
            d.circle(q, 3.0, "fill=\"#d9822b\"");
            d.text(q, "TF", "dx=\"-18\" dy=\"-4\" fill=\"#d9822b\"");
        }
        // BP, the black dot at the origin, named once in the legend: a
        // label beside it met the TF and TV labels of the diagonals, a few
        // pixels away.
        d.circle(at(0.0, 0.0), 4.0, "fill=\"#000000\"");
        d.raw("</g>");
    }
    let ly = TOP + PANEL + 20.0;
    let eq5_label = format!("Eq. (5) as read (|θi|, |θj|); {status}");
    let legend: Vec<(&str, &str)> = {
        let mut v = vec![
            ("stroke=\"#1f4e9e\" stroke-width=\"2\"", "type 1 (axis perpendicular to a cube face); CP at θ = π/2"),
            ("stroke=\"#2e8b3e\" stroke-width=\"2\"", "type 2 (face diagonal); TV at θ = atan √2"),
            (
                "stroke=\"#d9822b\" stroke-width=\"4\" stroke-dasharray=\"4 4\"",
                "type 3 (body diagonal, projected onto the plane); TF at θ = π/3",
            ),
        ];
        if eq5.is_some() {
            v.push(("stroke=\"#8a2be2\" stroke-width=\"1.5\" stroke-dasharray=\"2 3\"", eq5_label.as_str()));
        }
        v
    };
    for (k, (style, label)) in legend.iter().enumerate() {
        let y = ly + 22.0 * k as f64;
        d.line((20.0, y), (60.0, y), style);
        d.text((70.0, y + 4.0), label, "");
    }
    // BP in the legend: its dot, its name, where it is.
    let by = ly + 22.0 * legend.len() as f64;
    d.circle((40.0, by), 4.0, "fill=\"#000000\"");
    d.text((70.0, by + 4.0), "BP", "");
    d.text((92.0, by + 4.0), "at the origin of each plane", "");
    d.text((20.0, by + 28.0), "Circle: θ = π (ball boundary).", "");
    Figure {
        name: "manifold.svg".into(),
        caption: format!(
            "The rotational manifold in the three principal planes (after Figs. 6–7): type 1, 2 and projected \
             type 3 directions with the singular endpoints CP, TV, TF and BP, and the curve of Eq. (5) as read \
             ({status}). Numeric drawing (floating point)."
        ),
        svg: d.finish("The rotational manifold in three orthogonal planes"),
    }
}
