//! A floating-point search for physical poses on a component of a box
//! (or of any mechanism, [`FloatFrames`]) that does not pass through BP (issue #12 §4: "which components pass
//! through BP at all", and whether the others can be reached by the bar
//! structure). **Floating point (nalgebra, f64): a search, never a
//! proof.** It decides no verdict; the report prints it labelled as such.
//!
//! A pose (R, b) is *physical* when each of the six paired edges PrPs and
//! Q'tQ'u = R·QtQu + b meet inside both segments: the meeting point
//! Pr + λ(Ps − Pr) = Q't + μ(Q'u − Q't) has λ, μ ∈ [0, 1] (as in C18 and
//! [`super::range`]). Seeded random quaternions are projected onto the
//! component (its prime's generators and |q| = 1) by Gauss–Newton; at each
//! converged rotation the translation is the least-squares solution of
//! the six coplanarity rows (checked to satisfy them), and the pose's
//! *margin* is min over the six pairs of min(λ, 1 − λ, μ, 1 − μ): ≥ 0 for
//! a physical pose. The best margin found is reported.
//!
//! Canonical form of a [`PhysicalSearch`]: counts, the seed, and the best
//! margin rounded to 6 decimals (so reports are byte-stable).

use crate::rng::SplitMix64;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use serde::Serialize;

/// A generator as f64 terms: (exponents of w, x, y, z; coefficient).
pub type FloatPoly = Vec<([u32; 4], f64)>;

/// What the search found on one component.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PhysicalSearch {
    /// Random start quaternions tried.
    pub tried: usize,
    /// Starts that converged to a rotation of the component with a
    /// translation satisfying the six coplanarity rows.
    pub on_component: usize,
    /// Of those, the physical poses (margin ≥ −1e-9).
    pub physical: usize,
    /// The largest margin met (≥ 0: physical), rounded to 6 decimals;
    /// `None` when no start converged.
    pub best_margin: Option<f64>,
    /// The seed of the start quaternions.
    pub seed: u64,
}

impl PhysicalSearch {
    /// One line: `floating point search: 0 physical of 1987 poses on the
    /// component (2000 starts, seed 7), best margin -0.1234`.
    pub fn text(&self) -> String {
        format!(
            "floating-point search (not a proof): {} physical of {} poses on the component ({} starts, seed {}), best margin {}",
            self.physical,
            self.on_component,
            self.tried,
            self.seed,
            self.best_margin.map_or("—".to_string(), |m| format!("{m:.6}"))
        )
    }
}

fn eval(g: &FloatPoly, q: &[f64; 4]) -> f64 {
    g.iter().map(|(e, c)| c * (0..4).map(|i| q[i].powi(e[i] as i32)).product::<f64>()).sum()
}

fn grad(g: &FloatPoly, q: &[f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (e, c) in g {
        for (k, o) in out.iter_mut().enumerate() {
            if e[k] == 0 {
                continue;
            }
            let mut t = c * e[k] as f64;
            for i in 0..4 {
                let p = if i == k { e[i] - 1 } else { e[i] };
                t *= q[i].powi(p as i32);
            }
            *o += t;
        }
    }
    out
}

/// The rotation matrix of a unit quaternion (the Euler–Rodrigues matrix
/// of [`crate::mechanism::rotation::quaternion_matrix`]).
fn rotation(q: &[f64; 4]) -> Matrix3<f64> {
    let [w, x, y, z] = *q;
    Matrix3::new(
        w * w + x * x - y * y - z * z,
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        w * w - x * x + y * y - z * z,
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        w * w - x * x - y * y + z * z,
    )
}

/// Gauss–Newton projection of `q` onto the generators and |q|² = 1.
fn project(gens: &[FloatPoly], mut q: [f64; 4]) -> Option<[f64; 4]> {
    for _ in 0..60 {
        let n = gens.len() + 1;
        let mut f = DVector::zeros(n);
        let mut j = DMatrix::zeros(n, 4);
        for (i, g) in gens.iter().enumerate() {
            let scale = g.iter().map(|(_, c)| c.abs()).sum::<f64>().max(1e-300);
            f[i] = eval(g, &q) / scale;
            let d = grad(g, &q);
            for k in 0..4 {
                j[(i, k)] = d[k] / scale;
            }
        }
        f[n - 1] = q.iter().map(|v| v * v).sum::<f64>() - 1.0;
        for k in 0..4 {
            j[(n - 1, k)] = 2.0 * q[k];
        }
        if f.norm() < 1e-13 {
            return Some(q);
        }
        let step = j.svd(true, true).solve(&f, 1e-12).ok()?;
        for k in 0..4 {
            q[k] -= step[k];
        }
        if q.iter().any(|v| !v.is_finite()) {
            return None;
        }
    }
    None
}

/// The two frames in floating point, for the search and the traced
/// curves (display): P's vertices, Q's at the start pose, the pairs
/// PaPb | QtQu (0-based) and the squared size that scales the residual
/// check of the least-squares translation. Built from a box's half-sizes
/// (Q = −P, the six pairs of complementary edges) or from any mechanism
/// (issue #23 item 5).
#[derive(Clone, Debug)]
pub struct FloatFrames {
    p: Vec<Vector3<f64>>,
    q: Vec<Vector3<f64>>,
    pairs: Vec<(usize, usize, usize, usize)>,
    scale: f64,
}

impl FloatFrames {
    /// The box with half-sizes `half`: P's corners (a1, −a2, −a3), …,
    /// (a1, a2, a3), Q = −P, PaPb paired with the complementary QtQu.
    pub fn of_box(half: [f64; 3]) -> FloatFrames {
        let signs = [[1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0], [1.0, 1.0, 1.0]];
        let p: Vec<Vector3<f64>> =
            signs.iter().map(|s| Vector3::new(s[0] * half[0], s[1] * half[1], s[2] * half[2])).collect();
        let q = p.iter().map(|v| -v).collect();
        let mut pairs = Vec::new();
        for a in 0..4 {
            for b in a + 1..4 {
                let rest: Vec<usize> = (0..4).filter(|i| *i != a && *i != b).collect();
                pairs.push((a, b, rest[0], rest[1]));
            }
        }
        let scale = half.iter().fold(0.0f64, |s, h| s.max(*h)).powi(2);
        FloatFrames { p, q, pairs, scale }
    }

    /// Any mechanism: its vertices and pairs rounded to f64; the scale is
    /// the largest coordinate's square (a box's largest half-size squared).
    pub fn of_mechanism(m: &crate::mechanism::Mechanism) -> FloatFrames {
        use crate::field::{QMal, RationalField};
        let pt = |v: &crate::mechanism::linkage::RatPoint| {
            Vector3::new(QMal.to_f64(&v[0]), QMal.to_f64(&v[1]), QMal.to_f64(&v[2]))
        };
        let p: Vec<Vector3<f64>> = (1..=m.p_count()).map(|i| pt(m.p(i))).collect();
        let q: Vec<Vector3<f64>> = (1..=m.q_count()).map(|i| pt(m.q(i))).collect();
        let pairs = m.edge_pairs().iter().map(|e| (e.r - 1, e.s - 1, e.t - 1, e.u - 1)).collect();
        let scale = p.iter().chain(&q).flat_map(|v| v.iter().map(|c| c.abs())).fold(0.0f64, f64::max).powi(2);
        FloatFrames { p, q, pairs, scale }
    }

    /// The rotated Q vertices R·Qᵢ at the rotation `q`.
    fn rotated(&self, q: &[f64; 4]) -> Vec<Vector3<f64>> {
        let r = rotation(q);
        self.q.iter().map(|v| r * v).collect()
    }
}

/// The least-squares translation of the coplanarity rows at the unit
/// rotation `q` of `frames`, when it satisfies them (to 1e-8 of the
/// frames' squared size).
pub fn translation(frames: &FloatFrames, q: &[f64; 4]) -> Option<[f64; 3]> {
    least_squares(frames, &frames.rotated(q)).map(|b| [b[0], b[1], b[2]])
}

fn least_squares(frames: &FloatFrames, q0: &[Vector3<f64>]) -> Option<Vector3<f64>> {
    let p = &frames.p;
    let n = frames.pairs.len();
    let mut m = DMatrix::zeros(n, 3);
    let mut c = DVector::zeros(n);
    for (i, &(a, b, t, u)) in frames.pairs.iter().enumerate() {
        let n = (p[b] - p[a]).cross(&(q0[u] - q0[t]));
        for k in 0..3 {
            m[(i, k)] = n[k];
        }
        c[i] = -(q0[t] - p[a]).dot(&n);
    }
    let bvec = m.clone().svd(true, true).solve(&c, 1e-10).ok()?;
    if (&m * &bvec - &c).amax() > 1e-8 * frames.scale {
        return None;
    }
    Some(Vector3::new(bvec[0], bvec[1], bvec[2]))
}

/// The real branches of a curve of rotations (a component whose rotations
/// have dimension 1, generators `gens`) of `frames`,
/// traced numerically: seeded starts projected onto the curve and |q| = 1,
/// then predictor–corrector steps of arc length `step` along the tangent
/// (orthogonal to the generators' gradients and to q) until the branch
/// closes, at most `max_steps` steps. Each branch is a list of unit
/// quaternions with their least-squares translations ([`translation`]);
/// a branch and its antipode −q are one set of rotations, traced once.
/// **Floating point: for display, never a proof.**
pub fn trace(
    frames: &FloatFrames,
    gens: &[FloatPoly],
    starts: usize,
    seed: u64,
    step: f64,
    max_steps: usize,
) -> Vec<Vec<([f64; 4], [f64; 3])>> {
    let mut rng = SplitMix64::new(seed);
    let mut branches: Vec<Vec<([f64; 4], [f64; 3])>> = Vec::new();
    let dist = |a: &[f64; 4], b: &[f64; 4]| {
        let d1: f64 = (0..4).map(|i| (a[i] - b[i]).powi(2)).sum();
        let d2: f64 = (0..4).map(|i| (a[i] + b[i]).powi(2)).sum();
        d1.min(d2).sqrt()
    };
    let on = |q: &[f64; 4]| gens.iter().all(|g| eval(g, q).abs() <= 1e-9 * g.iter().map(|(_, c)| c.abs()).sum::<f64>());
    for _ in 0..starts {
        let start = [rng.signed_unit(), rng.signed_unit(), rng.signed_unit(), rng.signed_unit()];
        let Some(q) = project(gens, start) else { continue };
        if !on(&q) || branches.iter().flatten().any(|(p, _)| dist(p, &q) < 2.0 * step) {
            continue;
        }
        let mut pts = vec![q];
        let mut dir: Option<[f64; 4]> = None;
        let mut cur = q;
        for n in 0..max_steps {
            let Some(mut t) = tangent(gens, &cur) else { break };
            if let Some(d) = dir {
                if (0..4).map(|i| t[i] * d[i]).sum::<f64>() < 0.0 {
                    t = t.map(|v| -v);
                }
            }
            let guess: [f64; 4] = std::array::from_fn(|i| cur[i] + step * t[i]);
            let Some(next) = project(gens, guess) else { break };
            if !on(&next) {
                break;
            }
            dir = Some(t);
            if n > 3 && dist(&next, &q) < 0.75 * step {
                break;
            }
            pts.push(next);
            cur = next;
        }
        if pts.len() < 4 {
            continue;
        }
        let traced: Vec<([f64; 4], [f64; 3])> =
            pts.into_iter().filter_map(|q| translation(frames, &q).map(|b| (q, b))).collect();
        if traced.len() >= 4 {
            branches.push(traced);
        }
    }
    branches
}

/// The unit tangent of the curve at `q`: orthogonal to the gradients of
/// the (first two independent) generators and to q itself (the 4D cross
/// product of three vectors), `None` where they are dependent.
fn tangent(gens: &[FloatPoly], q: &[f64; 4]) -> Option<[f64; 4]> {
    let mut rows: Vec<[f64; 4]> = vec![*q];
    for g in gens {
        let d = grad(g, q);
        let n = d.iter().map(|v| v * v).sum::<f64>().sqrt();
        if n > 0.0 {
            rows.push(d.map(|v| v / n));
        }
    }
    // The null direction of the rows: the smallest right singular vector.
    let m = DMatrix::from_fn(rows.len().max(4), 4, |i, j| if i < rows.len() { rows[i][j] } else { 0.0 });
    let svd = m.svd(false, true);
    let vt = svd.v_t?;
    let k = (0..svd.singular_values.len())
        .min_by(|&a, &b| {
            svd.singular_values[a].partial_cmp(&svd.singular_values[b]).unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    let mut sorted: Vec<f64> = svd.singular_values.iter().copied().collect();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    // A curve: exactly one direction left (the second smallest clearly
    // nonzero).
    if sorted.len() < 2 || sorted[1] < 1e-6 {
        return None;
    }
    let t: [f64; 4] = std::array::from_fn(|j| vt[(k, j)]);
    let n = t.iter().map(|v| v * v).sum::<f64>().sqrt();
    (n > 0.0).then(|| t.map(|v| v / n))
}

/// The margin of the pose at rotation `q` of `frames` (`None` when the
/// least-squares translation does not satisfy the coplanarity rows, or a pair of edges is parallel).
fn margin(frames: &FloatFrames, q: &[f64; 4]) -> Option<f64> {
    let (p, q0) = (&frames.p, frames.rotated(q));
    let b = least_squares(frames, &q0)?;
    let mut worst = f64::INFINITY;
    for &(a, bb, t, u) in &frames.pairs {
        let d1 = p[bb] - p[a];
        let d2 = q0[u] - q0[t];
        let cr = d1.cross(&d2);
        let n2 = cr.norm_squared();
        if n2 < 1e-18 * d1.norm_squared() * d2.norm_squared() {
            return None;
        }
        let w = q0[t] + b - p[a];
        let lambda = w.cross(&d2).dot(&cr) / n2;
        let mu = w.cross(&d1).dot(&cr) / n2;
        worst = worst.min(lambda).min(1.0 - lambda).min(mu).min(1.0 - mu);
    }
    Some(worst)
}

/// Search `tried` seeded starts for physical poses on the component with
/// rotation generators `gens` (a component with a unique translation) of
/// `frames`.
pub fn search(frames: &FloatFrames, gens: &[FloatPoly], tried: usize, seed: u64) -> PhysicalSearch {
    let mut rng = SplitMix64::new(seed);
    let (mut on, mut physical, mut best) = (0, 0, None::<f64>);
    for _ in 0..tried {
        let start = [rng.signed_unit(), rng.signed_unit(), rng.signed_unit(), rng.signed_unit()];
        let Some(q) = project(gens, start) else { continue };
        if gens.iter().any(|g| eval(g, &q).abs() > 1e-9 * g.iter().map(|(_, c)| c.abs()).sum::<f64>()) {
            continue;
        }
        let Some(m) = margin(frames, &q) else { continue };
        on += 1;
        if m >= -1e-9 {
            physical += 1;
        }
        best = Some(best.map_or(m, |b| b.max(m)));
    }
    PhysicalSearch { tried, on_component: on, physical, best_margin: best.map(|m| (m * 1e6).round() / 1e6), seed }
}
