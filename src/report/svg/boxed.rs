//! Figures of a box's report (`tetrapair report --box`, issue #12 §5): the
//! box at BP, and for each component through BP about fixed axes, the motion
//! from BP to its first range end in [`crate::mechanism::boxed::poses`].
//!
//! The poses are exact: the moved vertices Q'ᵢ(τ) of the proved motion
//! ([`crate::mechanism::boxed::range::AxisMotion`]) are evaluated exactly
//! at rational τ (the end's τ rounded to thousandths, then ⅓, ⅔ and 1 of
//! it), and only then converted to floating point for the isometric
//! projection, which is numeric (display).
//!
//! Canonical form: as [`super`] (two decimals, fixed order); one motion
//! figure per component, in the analysis's order.

use super::{Doc, Figure};
use crate::error::Result;
use crate::field::{dense, QMal, RationalField, Ring};
use crate::mechanism::boxed::poses::BoxCatalog;
use crate::mechanism::boxed::range::{component_motion, parse_rational_axis};
use crate::mechanism::boxed::BoxAnalysis;

type Pts = [[f64; 3]];

/// Isometric projection (display).
fn project(p: [f64; 3], scale: f64, origin: (f64, f64)) -> (f64, f64) {
    let c = std::f64::consts::FRAC_PI_6.cos();
    (origin.0 + scale * (p[0] - p[1]) * c, origin.1 + scale * ((p[0] + p[1]) * 0.5 - p[2]))
}

/// P (grey) and Q (red) as wireframes at `origin` (every two vertices of
/// a frame joined), the colours of the 3D view, with the vertex labels
/// P1..Pn and Q1′..Qm′.
fn draw_pair(d: &mut Doc, p: &Pts, q: &Pts, scale: f64, origin: (f64, f64)) {
    for (verts, style) in
        [(p, "stroke=\"#555555\" stroke-width=\"1.5\""), (q, "stroke=\"#c0392b\" stroke-width=\"1.5\"")]
    {
        for i in 0..verts.len() {
            for j in i + 1..verts.len() {
                d.line(project(verts[i], scale, origin), project(verts[j], scale, origin), style);
            }
        }
    }
    for i in 0..p.len().max(q.len()) {
        if let Some(v) = p.get(i) {
            let a = project(*v, scale, origin);
            d.text((a.0 + 3.0, a.1 - 3.0), &format!("P{}", i + 1), "font-size=\"9\" fill=\"#333333\"");
        }
        if let Some(v) = q.get(i) {
            let b = project(*v, scale, origin);
            d.text((b.0 + 3.0, b.1 + 9.0), &format!("Q{}′", i + 1), "font-size=\"9\" fill=\"#c0392b\"");
        }
    }
}

/// The box's twelve edges (grey).
fn draw_box(d: &mut Doc, h: [f64; 3], scale: f64, origin: (f64, f64)) {
    let corner = |k: usize| -> [f64; 3] { std::array::from_fn(|c| if k >> c & 1 == 1 { h[c] } else { -h[c] }) };
    for a in 0..8usize {
        for b in a + 1..8 {
            if (a ^ b).count_ones() == 1 {
                d.line(
                    project(corner(a), scale, origin),
                    project(corner(b), scale, origin),
                    "stroke=\"#bbbbbb\" stroke-width=\"1\"",
                );
            }
        }
    }
}

/// The figures of the box `an` with its catalog `catalog`; for a
/// mechanism that is not a box (issue #23 item 5) the same figures
/// without the box's outline, drawn about P's centroid, named
/// `mechanism_bp.svg`, `mechanism_motion_N.svg`.
pub fn box_figures<Q: RationalField>(an: &BoxAnalysis<Q>, catalog: &BoxCatalog) -> Result<Vec<Figure>> {
    let k = an.system.ring.coeff();
    let m = &an.mechanism;
    let f = |r: &<QMal as Ring>::Elem| QMal.to_f64(r);
    let half: Option<[f64; 3]> = m.box_half_sizes().map(|h| std::array::from_fn(|c| f(&h[c])));
    // The display centre: the origin for a box, else P's centroid.
    let centre: [f64; 3] = match half {
        Some(_) => [0.0; 3],
        None => std::array::from_fn(|c| (1..=m.p_count()).map(|i| f(&m.p(i)[c])).sum::<f64>() / m.p_count() as f64),
    };
    let at = |v: [f64; 3]| -> [f64; 3] {
        match half {
            Some(_) => v,
            None => std::array::from_fn(|c| v[c] - centre[c]),
        }
    };
    let p: Vec<[f64; 3]> = (1..=m.p_count()).map(|i| at(std::array::from_fn(|c| f(&m.p(i)[c])))).collect();
    let q0: Vec<[f64; 3]> = (1..=m.q_count()).map(|i| at(std::array::from_fn(|c| f(&m.q(i)[c])))).collect();
    let size = match half {
        Some(h) => h.iter().fold(0.0f64, |a, &b| a.max(b)),
        None => p.iter().chain(&q0).flatten().fold(0.0f64, |a, b| a.max(b.abs())),
    }
    .max(1e-9);
    let (what, stem) = match half {
        Some(_) => (format!("box {}", an.box_spec("the figures")?.texts().join(" × ")), "box"),
        None => (
            format!("mechanism ({} + {} vertices, {} pairs)", m.p_count(), m.q_count(), m.edge_pairs().len()),
            "mechanism",
        ),
    };
    let mut d = Doc::new(320.0, 300.0);
    let scale = 80.0 / size;
    if let Some(h) = half {
        draw_box(&mut d, h, scale, (160.0, 150.0));
    }
    draw_pair(&mut d, &p, &q0, scale, (160.0, 150.0));
    d.text((10.0, 290.0), &format!("{what} at BP: P grey, Q red"), "font-size=\"12\"");
    let where_ = if half.is_some() { " on its face diagonals" } else { "" };
    let mut out = vec![Figure {
        name: format!("{stem}_bp.svg"),
        caption: format!(
            "The {what} at the basic position: P (grey) and Q (red){where_}. Isometric \
             projection, floating point (display)."
        ),
        svg: d.finish(&format!("The {what} at BP")),
    }];
    for (index, c) in an.components.iter().enumerate() {
        // The first range end on this component (alone or shared).
        let Some(pose) =
            catalog.poses.iter().find(|p| p.class == "range end" && p.on.contains(&index) && p.theta_deg.is_some())
        else {
            continue;
        };
        let (Some(axis), Some(theta)) = (&pose.axis, pose.theta_deg) else { continue };
        let Ok(axis3) = <[String; 3]>::try_from(axis.clone()) else { continue };
        let a = parse_rational_axis(k, &axis3)?;
        let Ok(motion) = component_motion(an, index, &a)? else { continue };
        let norm = a.iter().map(|x| k.to_f64(x).powi(2)).sum::<f64>().sqrt();
        let tau_end = (theta.to_radians() / 2.0).tan() / norm;
        let mut d = Doc::new(640.0, 230.0);
        let scale = 50.0 / size;
        for (s, frac) in [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0].iter().enumerate() {
            let tau = k.from_ratio((tau_end * frac * 1000.0).round() as i64, 1000)?;
            let den = dense::eval(k, &motion.den, &tau);
            let mut q = Vec::with_capacity(motion.vertices.len());
            for v in &motion.vertices {
                let mut x = [0.0; 3];
                for (xc, vc) in x.iter_mut().zip(v) {
                    *xc = k.to_f64(&k.div(&dense::eval(k, vc, &tau), &den)?);
                }
                q.push(at(x));
            }
            let origin = (85.0 + 155.0 * s as f64, 105.0);
            if let Some(h) = half {
                draw_box(&mut d, h, scale, origin);
            }
            draw_pair(&mut d, &p, &q, scale, origin);
            d.text((origin.0 - 55.0, 215.0), &format!("tau = {}", k.fmt_elem(&tau)), "font-size=\"11\"");
        }
        let name = format!("{stem}_motion_{}.svg", out.len());
        out.push(Figure {
            name,
            caption: format!(
                "{} about ({}), from BP to its range end ({}, θ = {:.2}°): Q at τ = 0, ⅓, ⅔ and 1 of the end, \
                 τ rounded to thousandths (tan(θ/2) = τ·|a|); the vertices exact at each τ, then projected \
                 (floating point, display).",
                c.name,
                axis.join(", "),
                pose.kind,
                theta
            ),
            svg: d.finish(&format!("{} about ({})", c.name, axis.join(", "))),
        });
    }
    Ok(out)
}
