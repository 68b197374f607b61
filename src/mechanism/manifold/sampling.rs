//! Numeric cross-check of the component list (floating point, labelled
//! `numeric`; it never decides a verdict): seeded random poses (R, b) are
//! projected onto the six coplanarity equations of the line model by
//! Levenberg–Marquardt in f64, and each converged pose is classified into
//! one of the exact components by evaluating the component's prime
//! generators at its unit quaternion.
//!
//! Canonical form of a [`SamplingReport`]: counts per component in a
//! `BTreeMap` (sorted by name), the seed and the tolerance recorded.

use crate::field::RationalField;
use crate::mechanism::frames::{edge_pairs, vertex, Frame};
use crate::poly::{Poly, PolyRing};
use nalgebra::{Matrix3, Matrix6, Rotation3, UnitQuaternion, Vector3, Vector6};
use serde::Serialize;
use std::collections::BTreeMap;

/// The seeded generator of the start poses (the crate's one splitmix64),
/// re-exported where the sampling's callers have always found it.
pub use crate::rng::SplitMix64;

/// A polynomial in the quaternion (w, x, y, z) as floating-point terms
/// (exponents, coefficient): the form the numeric sampling, the physical
/// search and the reports' plots evaluate (floating point, for display and
/// search only; nothing proved rests on it).
pub fn float_terms<Q: RationalField>(r: &PolyRing<Q>, g: &Poly<Q::Elem>) -> Vec<([u32; 4], f64)> {
    let k = r.coeff();
    g.terms().iter().map(|(m, c)| (std::array::from_fn(|i| r.exp(*m, i)), k.to_f64(c))).collect()
}

/// A component to classify into: its name and its prime's generators as
/// f64 polynomials in (w, x, y, z) (exponent vector, coefficient).
#[derive(Clone, Debug)]
pub struct Target {
    /// The component's name.
    pub name: String,
    /// The generators.
    pub generators: Vec<Vec<([u32; 4], f64)>>,
}

impl Target {
    /// The largest |g(q)| over the generators, each scaled by the sum of
    /// its |coefficients| (q is a unit quaternion).
    pub fn distance(&self, q: &[f64; 4]) -> f64 {
        self.generators
            .iter()
            .map(|g| {
                let norm: f64 = g.iter().map(|(_, c)| c.abs()).sum();
                let v: f64 = g.iter().map(|(e, c)| c * (0..4).map(|i| q[i].powi(e[i] as i32)).product::<f64>()).sum();
                v.abs() / norm.max(1.0)
            })
            .fold(0.0, f64::max)
    }
}

/// The outcome of the sampling run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SamplingReport {
    /// Poses tried.
    pub tried: usize,
    /// Poses whose residual fell below 1e-12.
    pub converged: usize,
    /// Converged poses within `tolerance` of a component.
    pub classified: usize,
    /// Converged poses near no component.
    pub unclassified: usize,
    /// Count per component name.
    pub per_component: BTreeMap<String, usize>,
    /// The PRNG seed.
    pub seed: u64,
    /// The classification tolerance.
    pub tolerance: f64,
    /// Always `numeric`.
    pub exactness: &'static str,
    /// Up to five unclassified unit quaternions, for diagnosis.
    pub unclassified_examples: Vec<[f64; 4]>,
}

/// The frames and edge pairs in f64, computed once per run.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// For each edge pair: Pr, Ps − Pr, Qt, Qu (BP coordinates of Q).
    pairs: Vec<[Vector3<f64>; 4]>,
    /// The rotations by [`STEP`] about the three coordinate axes, the
    /// finite-difference steps of the Jacobian (the same for every pose
    /// and iteration, so computed once).
    nudges: [Matrix3<f64>; 3],
}

/// The finite-difference step of the Jacobian in [`project`].
const STEP: f64 = 1e-7;

impl Geometry {
    /// From [`edge_pairs`] and [`vertex`].
    pub fn new() -> Self {
        let v = |f: Frame, i: usize| {
            let c = vertex(f, i);
            Vector3::new(c[0] as f64, c[1] as f64, c[2] as f64)
        };
        let pairs = edge_pairs()
            .iter()
            .map(|e| [v(Frame::P, e.r), v(Frame::P, e.s) - v(Frame::P, e.r), v(Frame::Q, e.t), v(Frame::Q, e.u)])
            .collect();
        let nudges = std::array::from_fn(|k| {
            let mut w = Vector3::zeros();
            w[k] = STEP;
            *Rotation3::new(w).matrix()
        });
        Geometry { pairs, nudges }
    }

    /// The six coplanarity residuals det[Ps − Pr, Q't − Pr, Q'u − Pr] / 8 at
    /// the pose Q' = R·Q + b (line model).
    pub fn residuals(&self, r: &Matrix3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
        let mut out = Vector6::zeros();
        for (k, [pr, d, qt, qu]) in self.pairs.iter().enumerate() {
            let t = r * qt + b - pr;
            let u = r * qu + b - pr;
            out[k] = d.dot(&t.cross(&u)) / 8.0;
        }
        out
    }
}

impl Default for Geometry {
    fn default() -> Self {
        Self::new()
    }
}

/// Project one pose onto the equations (Levenberg–Marquardt, at most 60
/// steps); the final pose and whether |F| < 1e-12.
pub fn project(geo: &Geometry, mut r: Matrix3<f64>, mut b: Vector3<f64>) -> (Matrix3<f64>, Vector3<f64>, bool) {
    let mut lambda = 1e-3;
    let mut f = geo.residuals(&r, &b);
    for _ in 0..60 {
        if f.norm() < 1e-12 {
            return (r, b, true);
        }
        let h = STEP;
        let mut j = Matrix6::zeros();
        for k in 0..6 {
            let (mut r2, mut b2) = (r, b);
            if k < 3 {
                r2 = geo.nudges[k] * r;
            } else {
                b2[k - 3] += h;
            }
            j.set_column(k, &((geo.residuals(&r2, &b2) - f) / h));
        }
        let jt = j.transpose();
        let g = jt * f;
        loop {
            let a = jt * j + Matrix6::identity() * lambda;
            let Some(step) = a.cholesky().map(|c| c.solve(&(-g))) else {
                lambda *= 10.0;
                continue;
            };
            let w = Vector3::new(step[0], step[1], step[2]);
            let r2 = Rotation3::new(w).matrix() * r;
            let b2 = b + Vector3::new(step[3], step[4], step[5]);
            let f2 = geo.residuals(&r2, &b2);
            if f2.norm() < f.norm() {
                r = r2;
                b = b2;
                f = f2;
                lambda = (lambda / 10.0).max(1e-15);
                break;
            }
            lambda *= 10.0;
            if lambda > 1e12 {
                return (r, b, f.norm() < 1e-12);
            }
        }
    }
    (r, b, f.norm() < 1e-12)
}

/// The unit quaternion (w ≥ 0) of a rotation matrix. (nalgebra's
/// `from_matrix` projects onto the rotations first; reading the matrix
/// directly is cheaper but moves poses near a half-turn between the
/// components they lie near, so the counts of the report would change.)
pub fn quaternion_of(r: &Matrix3<f64>) -> [f64; 4] {
    let q = UnitQuaternion::from_matrix(r);
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// The unit quaternions of the converged projections of `tried` seeded
/// random poses (`None` where the projection did not converge), in the
/// order of the starts: the numeric half of [`sample`], independent of the
/// targets, so a caller can run it beside the exact analysis that yields
/// them ([`classify`] finishes the run).
pub fn project_all(tried: usize, seed: u64) -> Projections {
    use rayon::prelude::*;
    // The seeded starting poses, drawn in order from one generator.
    let mut rng = SplitMix64::new(seed);
    let starts: Vec<(Matrix3<f64>, Vector3<f64>)> = (0..tried)
        .map(|_| {
            let q = [rng.signed_unit(), rng.signed_unit(), rng.signed_unit(), rng.signed_unit()];
            let n = q.iter().map(|v| v * v).sum::<f64>().sqrt().max(1e-9);
            let uq = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0] / n, q[1] / n, q[2] / n, q[3] / n));
            let r0 = *uq.to_rotation_matrix().matrix();
            let b0 = Vector3::new(2.0 * rng.signed_unit(), 2.0 * rng.signed_unit(), 2.0 * rng.signed_unit());
            (r0, b0)
        })
        .collect();
    // Each projection depends only on its start: run them on every core
    // and keep the results in the order of the starts, so the counts and
    // examples are those of a sequential run.
    let geo = Geometry::new();
    let quaternions = starts
        .par_iter()
        .map(|(r0, b0)| {
            let (r, _, ok) = project(&geo, *r0, *b0);
            ok.then(|| quaternion_of(&r))
        })
        .collect();
    Projections { tried, seed, quaternions }
}

/// The projected poses of one sampling run (see [`project_all`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Projections {
    /// Poses tried.
    pub tried: usize,
    /// The PRNG seed.
    pub seed: u64,
    /// Per start, the unit quaternion of the converged pose.
    pub quaternions: Vec<Option<[f64; 4]>>,
}

/// Sample `tried` seeded random poses, project them and classify each
/// converged one into the first target within `tolerance`.
pub fn sample(targets: &[Target], tried: usize, seed: u64, tolerance: f64) -> SamplingReport {
    classify(targets, &project_all(tried, seed), tolerance)
}

/// Classify each converged pose of `projected` into the first target
/// within `tolerance`.
pub fn classify(targets: &[Target], projected: &Projections, tolerance: f64) -> SamplingReport {
    let Projections { tried, seed, quaternions } = projected;
    let (tried, seed) = (*tried, *seed);
    let mut per: BTreeMap<String, usize> = targets.iter().map(|t| (t.name.clone(), 0)).collect();
    let (mut converged, mut classified) = (0, 0);
    let mut examples = Vec::new();
    for &q in quaternions.iter().flatten() {
        converged += 1;
        match targets.iter().find(|t| t.distance(&q) < tolerance) {
            Some(t) => {
                classified += 1;
                *per.entry(t.name.clone()).or_insert(0) += 1;
            }
            None => {
                if examples.len() < 5 {
                    examples.push(q);
                }
            }
        }
    }
    SamplingReport {
        tried,
        converged,
        classified,
        unclassified: converged - classified,
        per_component: per,
        seed,
        tolerance,
        exactness: "numeric",
        unclassified_examples: examples,
    }
}
