//! Actuation (claim C21, Section 3 and Fig. 8): the twelve linear
//! ("tractive ball") actuators sit at the six edge-pair intersection
//! points, one on each edge: on the P edge PrPs the parameter λ of the
//! meeting point (P = Pr + λ(Ps − Pr)), on the Q edge Q'tQ'u the parameter
//! μ (Q = Q't + μ(Q'u − Q't)). An actuator is *locked* along a motion when
//! its parameter stays constant, *driven* when it moves.
//!
//! At moved vertices Nᵢ/den (polynomial or rational entries), with
//! d1 = Ps − Pr, W = Nt − den·Pr, D2 = Nu − Nt, N = d1 × D2:
//! λ = ((W × D2)·N) / (den·(N·N)) and μ = ((W × d1)·N) / (N·N) — exact
//! when the paired lines meet in one point. First-order rates along a
//! twist (ω, v) (δNᵢ = ω × Nᵢ + den·v, as in [`super::mobility`]) come
//! from the same formulas on dual numbers: the rate of A/B is
//! (A'B − AB')/B², and the rate matrix keeps the numerator A'B − AB'
//! (rows scaled by B² ≠ 0, which changes no rank and no zero pattern).
//!
//! Canonical order of the actuators: the six P edges in edge-pair order,
//! then the six Q edges in the same order.

use super::frames::{edge_pairs, vertex, EdgePair, Frame};
use super::{cross3, sub3};
use crate::error::Result;
use crate::field::Ring;
use crate::matrix::Matrix;

/// One actuator: the ball on one edge of one frame, at its pair's meeting point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Actuator {
    /// The edge pair whose meeting point it drives.
    pub pair: EdgePair,
    /// The frame of its edge (P: the edge PrPs, parameter λ; Q: Q'tQ'u, parameter μ).
    pub frame: Frame,
}

impl Actuator {
    /// The edge's name: `P1P2` or `Q3Q4`.
    pub fn name(&self) -> String {
        match self.frame {
            Frame::P => format!("P{}P{}", self.pair.r, self.pair.s),
            Frame::Q => format!("Q{}Q{}", self.pair.t, self.pair.u),
        }
    }
    /// The edge's two vertex indices in its frame.
    pub fn ends(&self) -> (usize, usize) {
        match self.frame {
            Frame::P => (self.pair.r, self.pair.s),
            Frame::Q => (self.pair.t, self.pair.u),
        }
    }
}

/// The twelve actuators in canonical order.
pub fn actuators() -> Vec<Actuator> {
    let pairs = edge_pairs();
    let p = pairs.iter().map(|&pair| Actuator { pair, frame: Frame::P });
    let q = pairs.iter().map(|&pair| Actuator { pair, frame: Frame::Q });
    p.chain(q).collect()
}

/// A dual number (value, first-order part) over a ring.
type Dual<E> = (E, E);

/// A parameter A/B as (numerator, denominator) of dual numbers.
type DualRatio<E> = (Dual<E>, Dual<E>);

fn dmul<R: Ring>(r: &R, a: &Dual<R::Elem>, b: &Dual<R::Elem>) -> Dual<R::Elem> {
    (r.mul(&a.0, &b.0), r.add(&r.mul(&a.1, &b.0), &r.mul(&a.0, &b.1)))
}

fn dsub<R: Ring>(r: &R, a: &Dual<R::Elem>, b: &Dual<R::Elem>) -> Dual<R::Elem> {
    (r.sub(&a.0, &b.0), r.sub(&a.1, &b.1))
}

fn dcross<R: Ring>(r: &R, a: &[Dual<R::Elem>; 3], b: &[Dual<R::Elem>; 3]) -> [Dual<R::Elem>; 3] {
    let c = |i: usize, j: usize| dsub(r, &dmul(r, &a[i], &b[j]), &dmul(r, &a[j], &b[i]));
    [c(1, 2), c(2, 0), c(0, 1)]
}

fn ddot<R: Ring>(r: &R, a: &[Dual<R::Elem>; 3], b: &[Dual<R::Elem>; 3]) -> Dual<R::Elem> {
    let t = [dmul(r, &a[0], &b[0]), dmul(r, &a[1], &b[1]), dmul(r, &a[2], &b[2])];
    (r.add(&r.add(&t[0].0, &t[1].0), &t[2].0), r.add(&r.add(&t[0].1, &t[1].1), &t[2].1))
}

/// The (numerator, denominator) pairs of the twelve actuator parameters,
/// with their first-order parts along the displacement `delta` of the
/// moved vertex numerators (den is a parameter, so it has none).
fn dual_parameters<R: Ring>(
    r: &R,
    pts: &[[R::Elem; 3]; 4],
    delta: &[[R::Elem; 3]; 4],
    den: &R::Elem,
) -> Vec<DualRatio<R::Elem>> {
    let d = |p: &[R::Elem; 3], q: &[R::Elem; 3]| -> [Dual<R::Elem>; 3] {
        std::array::from_fn(|c| (p[c].clone(), q[c].clone()))
    };
    let zero3: [R::Elem; 3] = std::array::from_fn(|_| r.zero());
    let pairs = edge_pairs();
    let mut lam = Vec::with_capacity(6);
    let mut mu = Vec::with_capacity(6);
    for pair in &pairs {
        let (pr, ps) = (vertex(Frame::P, pair.r), vertex(Frame::P, pair.s));
        let d1_int: [R::Elem; 3] = std::array::from_fn(|c| r.from_i64(ps[c] - pr[c]));
        let d1 = d(&d1_int, &zero3);
        let den_pr: [R::Elem; 3] = std::array::from_fn(|c| r.mul(den, &r.from_i64(pr[c])));
        let w = d(&sub3(r, &pts[pair.t - 1], &den_pr), &delta[pair.t - 1]);
        let d2 = d(&sub3(r, &pts[pair.u - 1], &pts[pair.t - 1]), &sub3(r, &delta[pair.u - 1], &delta[pair.t - 1]));
        let n = dcross(r, &d1, &d2);
        let nn = ddot(r, &n, &n);
        let a = ddot(r, &dcross(r, &w, &d2), &n);
        let b = dmul(r, &(den.clone(), r.zero()), &nn);
        let c = ddot(r, &dcross(r, &w, &d1), &n);
        lam.push((a, b));
        mu.push((c, nn));
    }
    lam.into_iter().chain(mu).collect()
}

/// The twelve actuator parameters as (numerator, denominator) at moved
/// vertices Nᵢ/den, in canonical order. A denominator is zero exactly when
/// the pair's lines are parallel there.
pub fn parameters<R: Ring>(r: &R, pts: &[[R::Elem; 3]; 4], den: &R::Elem) -> Vec<(R::Elem, R::Elem)> {
    let zero: [[R::Elem; 3]; 4] = std::array::from_fn(|_| std::array::from_fn(|_| r.zero()));
    dual_parameters(r, pts, &zero, den).into_iter().map(|(a, b)| (a.0, b.0)).collect()
}

/// The displacement of the vertex numerators along the unit twist `k`
/// (0–2: ω = e_k, δN = e_k × N; 3–5: v = e_(k−3), δN = den·v).
fn twist<R: Ring>(r: &R, pts: &[[R::Elem; 3]; 4], den: &R::Elem, k: usize) -> [[R::Elem; 3]; 4] {
    std::array::from_fn(|i| {
        if k < 3 {
            let mut e: [R::Elem; 3] = std::array::from_fn(|_| r.zero());
            e[k] = r.one();
            cross3(r, &e, &pts[i])
        } else {
            std::array::from_fn(|c| if c == k - 3 { den.clone() } else { r.zero() })
        }
    })
}

/// The 12 × 6 rate matrix: row a (actuator, canonical order), column k
/// (twist ω1, ω2, ω3, v1, v2, v3): A'B − AB' for the parameter A/B of
/// actuator a, differentiated along twist k (the rate times B²).
pub fn rate_matrix<R: Ring>(r: &R, pts: &[[R::Elem; 3]; 4], den: &R::Elem) -> Result<Matrix<R::Elem>> {
    let cols: Vec<Vec<R::Elem>> = (0..6)
        .map(|k| {
            let delta = twist(r, pts, den, k);
            dual_parameters(r, pts, &delta, den)
                .into_iter()
                .map(|(a, b)| r.sub(&r.mul(&a.1, &b.0), &r.mul(&a.0, &b.1)))
                .collect()
        })
        .collect();
    Ok(Matrix::from_fn(12, 6, |i, j| cols[j][i].clone()))
}

/// Whether the edges of two actuators share a point at BP (both edges as
/// closed segments at their BP positions, exact integer geometry): edges
/// of one frame meet iff they share a vertex; a P edge and a Q edge meet
/// iff they are paired (at their common midpoint, a cube face centre).
pub fn edges_meet_at_bp(a: &Actuator, b: &Actuator) -> bool {
    if a.frame == b.frame {
        let (x, y) = (a.ends(), b.ends());
        x.0 == y.0 || x.0 == y.1 || x.1 == y.0 || x.1 == y.1
    } else {
        a.pair == b.pair
    }
}

/// The direction of an actuator's edge at BP (integer vector).
pub fn edge_direction(a: &Actuator) -> [i64; 3] {
    let (i, j) = a.ends();
    let (p, q) = (vertex(a.frame, i), vertex(a.frame, j));
    [q[0] - p[0], q[1] - p[1], q[2] - p[2]]
}

/// Whether two integer vectors are parallel (cross product zero).
pub fn parallel(a: [i64; 3], b: [i64; 3]) -> bool {
    a[1] * b[2] - a[2] * b[1] == 0 && a[2] * b[0] - a[0] * b[2] == 0 && a[0] * b[1] - a[1] * b[0] == 0
}
