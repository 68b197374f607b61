//! The data of the interactive 3D view of a box's report.html (issue #25
//! §2), in the shape of the cube's [`super::view::ViewData`], drawn by the
//! same script.
//!
//! - A slider per range from BP of the catalog ([`BoxCatalog`]): Q moved
//!   along the proved motion about the range's axis
//!   ([`crate::mechanism::boxed::range::AxisMotion`]), at τ = τ_end·i/N
//!   rounded to 10⁻⁶ (N = [`SAMPLES`]); the vertices are computed exactly
//!   at each such rational τ and only then rounded for display, and the
//!   coincidences Q′ᵢ = Pⱼ of a sample are exact. The last sample is the
//!   end rounded to 10⁻⁶: it carries the exact end's name and
//!   coincidences from the catalog.
//! - A slider per real branch of each curve of rotations not through BP:
//!   **floating point**, traced numerically ([`physical::trace`]) with the
//!   least-squares translation; display only, no coincidence claimed.
//! - A button per pose of the catalog: BP, the half-turns (exact q and b of
//!   the catalog) with their lines of translations (the single rotation's
//!   point + span, [`crate::mechanism::boxed::single`]) and the range ends
//!   (their slider's last sample).
//!
//! Canonical form: motions in the catalog's order, then the curves in the
//! analysis' order; poses in the catalog's order; coordinates rounded to
//! 1e-4 (as the cube's view).
//!
//! A mechanism that is not a box (issue #23 item 5) is drawn about P's
//! centroid (every coordinate shifted by it, display only), so that a
//! mechanism placed off the origin fills the canvas.

use super::view::{Drawn, Sample, ViewData, ViewMotion, ViewPose, SAMPLES};
use crate::error::Result;
use crate::field::{dense, QMal, RationalField, Ring};
use crate::mechanism::boxed::physical;
use crate::mechanism::boxed::poses::BoxCatalog;
use crate::mechanism::boxed::range::{component_motion, parse_rational_axis};
use crate::mechanism::boxed::BoxAnalysis;
use crate::mechanism::manifold::sampling::float_terms;

/// Starts of the numeric tracing of a curve, its seed, step (arc length
/// on the unit quaternions) and step bound.
const TRACE_STARTS: usize = 200;
const TRACE_SEED: u64 = 20261225;
const TRACE_STEP: f64 = 0.01;
const TRACE_MAX_STEPS: usize = 5000;

fn round(x: f64) -> f64 {
    let r = (x * 1e4).round() / 1e4;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// `n / 10^6` as an exact decimal (`0.414214`, `-1.5`).
fn micro_text(n: i64) -> String {
    let (sign, a) = if n < 0 { ("-", -n) } else { ("", n) };
    let frac = format!("{:06}", a % 1_000_000);
    let frac = frac.trim_end_matches('0');
    if frac.is_empty() {
        format!("{sign}{}", a / 1_000_000)
    } else {
        format!("{sign}{}.{frac}", a / 1_000_000)
    }
}

/// `Q3=P2` as `[3, 2]`.
fn coincidence(text: &str) -> Option<[usize; 2]> {
    let (q, p) = text.split_once('=')?;
    Some([q.trim().strip_prefix('Q')?.parse().ok()?, p.trim().strip_prefix('P')?.parse().ok()?])
}

/// The rotation matrix of a quaternion divided by its squared norm
/// (Euler–Rodrigues, as [`crate::mechanism::rotation`]), floating point.
fn rotation(q: &[f64; 4]) -> [[f64; 3]; 3] {
    let [w, x, y, z] = *q;
    let n2 = w * w + x * x + y * y + z * z;
    [
        [(w * w + x * x - y * y - z * z) / n2, 2.0 * (x * y - w * z) / n2, 2.0 * (x * z + w * y) / n2],
        [2.0 * (x * y + w * z) / n2, (w * w - x * x + y * y - z * z) / n2, 2.0 * (y * z - w * x) / n2],
        [2.0 * (x * z - w * y) / n2, 2.0 * (y * z + w * x) / n2, (w * w - x * x - y * y + z * z) / n2],
    ]
}

/// Q′ᵢ = R·Qᵢ + b in floating point (display), about the display centre.
fn moved(q0: &[[f64; 3]], q: &[f64; 4], b: &[f64; 3], centre: &[f64; 3]) -> Vec<[f64; 3]> {
    let r = rotation(q);
    q0.iter()
        .map(|v| std::array::from_fn(|c| round((0..3).map(|k| r[c][k] * v[k]).sum::<f64>() + b[c] - centre[c])))
        .collect()
}

fn drawn(q: Vec<[f64; 3]>, coincident: Vec<[usize; 2]>, name: Option<String>) -> Drawn {
    Drawn { q, coincident, meets: Vec::new(), name, lines: Vec::new() }
}

/// The view data of the box or mechanism `an` with its catalog `catalog`
/// (a mechanism that is not a box, issue #23 item 5: its own vertices and
/// pairs, no outline).
pub fn box_view<Q: RationalField>(an: &BoxAnalysis<Q>, catalog: &BoxCatalog) -> Result<ViewData> {
    let k = an.system.ring.coeff();
    let m = &an.mechanism;
    let f = |r: &<QMal as Ring>::Elem| QMal.to_f64(r);
    let p: Vec<[f64; 3]> = (1..=m.p_count()).map(|i| std::array::from_fn(|c| f(&m.p(i)[c]))).collect();
    let q0: Vec<[f64; 3]> = (1..=m.q_count()).map(|i| std::array::from_fn(|c| f(&m.q(i)[c]))).collect();
    let pk: Vec<[Q::Elem; 3]> =
        (1..=m.p_count()).map(|i| std::array::from_fn(|c| k.from_rational(&m.p(i)[c]))).collect();
    let half: Option<[f64; 3]> = m.box_half_sizes().map(|h| std::array::from_fn(|c| f(&h[c])));
    // The display centre: the origin for a box, else P's centroid (a
    // mechanism in another placement is drawn about its own middle).
    let centre: [f64; 3] = match half {
        Some(_) => [0.0; 3],
        None => std::array::from_fn(|c| p.iter().map(|v| v[c]).sum::<f64>() / p.len() as f64),
    };
    let frames = match half {
        Some(h) => physical::FloatFrames::of_box(h),
        None => physical::FloatFrames::of_mechanism(m),
    };
    // The largest coordinate (a box's largest half-size): the reach of
    // the drawn lines of translations.
    let size = p.iter().chain(&q0).flatten().fold(0.0f64, |a, b| a.max(b.abs()));
    let mut motions = Vec::new();
    // The pose of the catalog each range motion ends at (its index there).
    let mut ends: Vec<(usize, String)> = Vec::new();
    for (pi, pose) in catalog.poses.iter().enumerate() {
        if pose.class != "range end" {
            continue;
        }
        let (Some(axis), Some(theta)) = (&pose.axis, pose.theta_deg) else { continue };
        let Some(&index) = pose.on.first() else {
            continue;
        };
        let Ok(axis3) = <[String; 3]>::try_from(axis.clone()) else { continue };
        let a = parse_rational_axis(k, &axis3)?;
        let Ok(motion) = component_motion(an, index, &a)? else { continue };
        let norm = a.iter().map(|x| k.to_f64(x).powi(2)).sum::<f64>().sqrt();
        let tau_end = (theta.to_radians() / 2.0).tan() / norm;
        let mut samples = Vec::new();
        for i in 0..=SAMPLES {
            let n = (tau_end * i as f64 / SAMPLES as f64 * 1e6).round() as i64;
            let tau = k.from_ratio(n, 1_000_000)?;
            let den = dense::eval(k, &motion.den, &tau);
            let mut exact: Vec<[Q::Elem; 3]> = Vec::new();
            for v in &motion.vertices {
                let mut pt: Vec<Q::Elem> = Vec::new();
                for c in v {
                    pt.push(k.div(&dense::eval(k, c, &tau), &den)?);
                }
                exact.push([pt[0].clone(), pt[1].clone(), pt[2].clone()]);
            }
            let q: Vec<[f64; 3]> =
                exact.iter().map(|v| std::array::from_fn(|c| round(k.to_f64(&v[c]) - centre[c]))).collect();
            let mut coincident = Vec::new();
            for (qi, qv) in exact.iter().enumerate() {
                for (pj, pv) in pk.iter().enumerate() {
                    if (0..3).all(|c| k.is_zero(&k.sub(&qv[c], &pv[c]))) {
                        coincident.push([qi + 1, pj + 1]);
                    }
                }
            }
            let mut name = (i == 0).then(|| "BP".to_string());
            if i == SAMPLES {
                name = Some(pose.name.clone());
                coincident = pose.coincident.iter().filter_map(|c| coincidence(c)).collect();
            }
            samples.push(Sample {
                p: micro_text(n),
                theta: round((2.0 * (n as f64 / 1e6 * norm).atan()).to_degrees()),
                pose: drawn(q, coincident, name),
            });
        }
        let id = format!("range-{pi}");
        ends.push((pi, id.clone()));
        motions.push(ViewMotion {
            id,
            label: format!("{} about ({}) from BP, to {}", an.components[index].name, axis.join(", "), pose.name),
            quaternion: format!(
                "q = (1, τ·({})), τ = τ_end·i/{SAMPLES} rounded to 10⁻⁶, exact vertices at each τ",
                axis.join(", ")
            ),
            param: "τ".into(),
            samples,
        });
    }
    // The real branches of the curves of rotations not through BP.
    let r = &an.model.ring;
    for (ci, c) in an.components.iter().enumerate() {
        if c.through_bp || c.rotation_dimension != 1 || c.translation_dimension != 0 || !c.real {
            continue;
        }
        let piece = &an.analysis.cases.components[ci];
        let gens: Vec<physical::FloatPoly> = piece.piece.prime.basis.iter().map(|g| float_terms(r, g)).collect();
        let branches = physical::trace(&frames, &gens, TRACE_STARTS, TRACE_SEED, TRACE_STEP, TRACE_MAX_STEPS);
        for (bi, branch) in branches.iter().enumerate() {
            let samples = (0..=SAMPLES)
                .map(|i| {
                    let j = (i * (branch.len() - 1)) / SAMPLES;
                    let (q, b) = &branch[j];
                    Sample {
                        p: format!("{i}/{SAMPLES} of the branch"),
                        theta: round((2.0 * q[0].abs().min(1.0).acos()).to_degrees()),
                        pose: drawn(moved(&q0, q, b, &centre), Vec::new(), None),
                    }
                })
                .collect();
            motions.push(ViewMotion {
                id: format!("curve-{ci}-{}", bi + 1),
                label: format!(
                    "{}, real branch {} of {} (floating point: traced numerically, display only)",
                    c.name,
                    bi + 1,
                    branches.len()
                ),
                quaternion: format!("q on [{}]", c.rotations.join(", ")),
                param: "s".into(),
                samples,
            });
        }
    }
    // The poses of the catalog.
    let parse = |v: &Option<Vec<String>>| -> Option<Vec<f64>> {
        v.as_ref()?
            .iter()
            .map(|t| t.parse::<malachite_q::Rational>().ok().map(|x| QMal.to_f64(&x)))
            .collect::<Option<Vec<f64>>>()
    };
    let mut poses = Vec::new();
    for (pi, pose) in catalog.poses.iter().enumerate() {
        if let Some((_, id)) = ends.iter().find(|(i, _)| *i == pi) {
            let mo = motions.iter().find(|mo| &mo.id == id).expect("a motion per end");
            poses.push(ViewPose {
                class: pose.class.to_string(),
                pose: mo.samples[SAMPLES].pose.clone(),
                at: Some((id.clone(), SAMPLES)),
            });
            continue;
        }
        let (Some(qv), Some(bv)) = (parse(&pose.quaternion), parse(&pose.b)) else { continue };
        let (q, b): ([f64; 4], [f64; 3]) = (std::array::from_fn(|i| qv[i]), std::array::from_fn(|i| bv[i]));
        let mut d = drawn(
            moved(&q0, &q, &b, &centre),
            pose.coincident.iter().filter_map(|c| coincidence(c)).collect(),
            Some(pose.name.clone()),
        );
        // The lines of translations of a single rotation: through its
        // point along each direction of its span.
        if let Some(s) = an.components.iter().find(|c| c.name == pose.component).and_then(|c| c.single.as_ref()) {
            let sk = &s.coeff;
            let point: [f64; 3] = std::array::from_fn(|c| sk.to_f64(&s.point[c]));
            let reach = 2.5 * size;
            for dir in &s.span {
                let d3: [f64; 3] = std::array::from_fn(|c| sk.to_f64(&dir[c]));
                let n = d3.iter().map(|x| x * x).sum::<f64>().sqrt();
                if n > 0.0 {
                    let end = |sg: f64| std::array::from_fn(|c| round(point[c] + sg * reach * d3[c] / n - centre[c]));
                    d.lines.push([end(-1.0), end(1.0)]);
                }
            }
        }
        // BP is every range's start: its button sets the first slider there.
        let at = if pose.class == "BP" { motions.first().map(|mo| (mo.id.clone(), 0)) } else { None };
        poses.push(ViewPose { class: pose.class.to_string(), pose: d, at });
    }
    let complete = |n: usize| -> Vec<[usize; 2]> { (1..=n).flat_map(|a| (a + 1..=n).map(move |b| [a, b])).collect() };
    Ok(ViewData {
        p: p.iter().map(|v| std::array::from_fn(|c| round(v[c] - centre[c]))).collect(),
        edges: complete(m.p_count()),
        q_edges: (m.q_count() != m.p_count()).then(|| complete(m.q_count())),
        pairs: m.edge_pairs().iter().map(|e| [e.r, e.s, e.t, e.u]).collect(),
        motions,
        poses,
        half,
        no_outline: half.is_none(),
    })
}
