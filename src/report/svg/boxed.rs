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

type Pts = [[f64; 3]; 4];

/// Isometric projection (display).
fn project(p: [f64; 3], scale: f64, origin: (f64, f64)) -> (f64, f64) {
    let c = std::f64::consts::FRAC_PI_6.cos();
    (origin.0 + scale * (p[0] - p[1]) * c, origin.1 + scale * ((p[0] + p[1]) * 0.5 - p[2]))
}

/// P (grey) and Q (red) as wireframes at `origin`, the colours of the
/// 3D view, with the vertex labels P1..P4 and Q1′..Q4′.
fn draw_pair(d: &mut Doc, p: &Pts, q: &Pts, scale: f64, origin: (f64, f64)) {
    for (verts, style) in
        [(p, "stroke=\"#555555\" stroke-width=\"1.5\""), (q, "stroke=\"#c0392b\" stroke-width=\"1.5\"")]
    {
        for i in 0..4 {
            for j in i + 1..4 {
                d.line(project(verts[i], scale, origin), project(verts[j], scale, origin), style);
            }
        }
    }
    for i in 0..4 {
        let a = project(p[i], scale, origin);
        d.text((a.0 + 3.0, a.1 - 3.0), &format!("P{}", i + 1), "font-size=\"9\" fill=\"#333333\"");
        let b = project(q[i], scale, origin);
        d.text((b.0 + 3.0, b.1 + 9.0), &format!("Q{}′", i + 1), "font-size=\"9\" fill=\"#c0392b\"");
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

/// The figures of the box `an` with its catalog `catalog`.
pub fn box_figures<Q: RationalField>(an: &BoxAnalysis<Q>, catalog: &BoxCatalog) -> Result<Vec<Figure>> {
    let k = an.system.ring.coeff();
    let m = &an.mechanism;
    let f = |r: &<QMal as Ring>::Elem| QMal.to_f64(r);
    let p: Pts = std::array::from_fn(|i| std::array::from_fn(|c| f(&m.p(i + 1)[c])));
    let q0: Pts = std::array::from_fn(|i| std::array::from_fn(|c| f(&m.q(i + 1)[c])));
    let half = m.box_half_sizes().ok_or_else(|| crate::error::Error::Unsupported {
        what: "the figures of a mechanism that is not a box".into(),
    })?;
    let h: [f64; 3] = std::array::from_fn(|c| f(&half[c]));
    let size = h.iter().fold(0.0f64, |a, &b| a.max(b)).max(1e-9);
    let dims = an.box_spec("the figures")?.texts().join(" × ");
    let mut d = Doc::new(320.0, 300.0);
    let scale = 80.0 / size;
    draw_box(&mut d, h, scale, (160.0, 150.0));
    draw_pair(&mut d, &p, &q0, scale, (160.0, 150.0));
    d.text((10.0, 290.0), &format!("box {dims} at BP: P grey, Q red"), "font-size=\"12\"");
    let mut out = vec![Figure {
        name: "box_bp.svg".into(),
        caption: format!(
            "The box {dims} at the basic position: P (grey) and Q (red) on its face diagonals. Isometric \
             projection, floating point (display)."
        ),
        svg: d.finish(&format!("The box {dims} at BP")),
    }];
    for (index, c) in an.components.iter().enumerate() {
        // The first range end on this component (alone or shared).
        let Some(pose) = catalog
            .poses
            .iter()
            .find(|p| p.class == "range end" && p.component.split(" = ").any(|n| n == c.name) && p.theta_deg.is_some())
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
            let mut q = [[0.0; 3]; 4];
            for (i, v) in motion.vertices.iter().enumerate() {
                for c in 0..3 {
                    q[i][c] = k.to_f64(&k.div(&dense::eval(k, &v[c], &tau), &den)?);
                }
            }
            let origin = (85.0 + 155.0 * s as f64, 105.0);
            draw_box(&mut d, h, scale, origin);
            draw_pair(&mut d, &p, &q, scale, origin);
            d.text((origin.0 - 55.0, 215.0), &format!("tau = {}", k.fmt_elem(&tau)), "font-size=\"11\"");
        }
        let name = format!("box_motion_{}.svg", out.len());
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
