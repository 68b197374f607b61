//! The geometry of a mechanism over any polynomial ring (issues #12, #23):
//! [`Frames`], the vertices of P and Q at the start pose and the paired
//! edges, with coordinates given as polynomials — a box's Pi = (±a1, ±a2,
//! ±a3), Qi = −Pi with half-sizes constants for a numeric box or variables
//! a1, a2, a3 for a symbolic one ([`Frames::of_box`]), or the rational
//! vertices of any [`Mechanism`] ([`Frames::of_mechanism`]) —, the linear
//! model A·B = c of a rotation given as a quaternion, and the residual
//! numerators of a motion (twelve for a tetrahedral mechanism).
//!
//! This is a second derivation, independent of
//! [`crate::mechanism::constraints`] and [`crate::mechanism::translation`]:
//! the proofs on the components ([`super::proofs`]) substitute into these
//! residuals, so they do not reuse the model the components were found
//! with. Canonical form: rows in the order of the edge pairs of
//! [`Mechanism::edge_pairs`] (lexicographic in (r, s)), unreduced.

use crate::field::{RationalField, Ring};
use crate::mechanism::frames::EdgePair;
use crate::mechanism::rotation::rotation;
use crate::mechanism::{det_cols, dot3, mat_vec, scale3, sub3, Mechanism, Vec3};
use crate::poly::{Poly, PolyRing};

/// The sign pattern of P1..P4: P1 = (a1, −a2, −a3), P2 = (−a1, a2, −a3),
/// P3 = (−a1, −a2, a3), P4 = (a1, a2, a3).
pub const SIGNS: [[i64; 3]; 4] = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1], [1, 1, 1]];

/// The vertex Pi (1..=4) for half-sizes `h`.
pub fn p_vertex<Q: RationalField>(ring: &PolyRing<Q>, h: &Vec3<Q::Elem>, i: usize) -> Vec3<Q::Elem> {
    let k = ring.coeff();
    std::array::from_fn(|c| ring.scale(&h[c], &k.from_i64(SIGNS[i - 1][c])))
}

/// The vertex Qi = −Pi in BP.
pub fn q_vertex<Q: RationalField>(ring: &PolyRing<Q>, h: &Vec3<Q::Elem>, i: usize) -> Vec3<Q::Elem> {
    let p = p_vertex(ring, h, i);
    std::array::from_fn(|c| ring.neg(&p[c]))
}

/// One row of A·B = c (B = n2·b): the coefficients of B and c.
pub type LinearRow<E> = (Vec3<E>, Poly<E>);

/// The frames of a mechanism with polynomial coordinates: P1..Pn and
/// Q1..Qm at the start pose, and the paired edges.
#[derive(Clone, Debug, PartialEq)]
pub struct Frames<E> {
    /// P1..Pn.
    pub p: Vec<Vec3<E>>,
    /// Q1..Qm.
    pub q: Vec<Vec3<E>>,
    /// The paired edges (1-based indices), in the mechanism's order.
    pub pairs: Vec<EdgePair>,
}

impl<E: Clone> Frames<E> {
    /// The box's frames for half-sizes `h` (Pi of [`SIGNS`], Qi = −Pi, the
    /// complement pairing of [`Mechanism::boxed`]).
    pub fn of_box<Q: RationalField<Elem = E>>(ring: &PolyRing<Q>, h: &Vec3<E>) -> Frames<E> {
        Frames {
            p: (1..=4).map(|i| p_vertex(ring, h, i)).collect(),
            q: (1..=4).map(|i| q_vertex(ring, h, i)).collect(),
            pairs: Mechanism::cube().edge_pairs().to_vec(),
        }
    }
    /// The frames of any mechanism, its rational coordinates as constants
    /// of `ring`.
    pub fn of_mechanism<Q: RationalField<Elem = E>>(ring: &PolyRing<Q>, m: &Mechanism) -> Frames<E> {
        let k = ring.coeff();
        let c = |v: &crate::mechanism::linkage::RatPoint| -> Vec3<E> {
            std::array::from_fn(|i| ring.constant(k.from_rational(&v[i])))
        };
        Frames {
            p: (1..=m.p_count()).map(|i| c(m.p(i))).collect(),
            q: (1..=m.q_count()).map(|i| c(m.q(i))).collect(),
            pairs: m.edge_pairs().to_vec(),
        }
    }
    /// Every coordinate mapped by `f` (into another ring).
    pub fn map<F, T: Clone>(&self, f: F) -> crate::error::Result<Frames<T>>
    where
        F: Fn(&Poly<E>) -> crate::error::Result<Poly<T>>,
    {
        let pts = |v: &[Vec3<E>]| -> crate::error::Result<Vec<Vec3<T>>> {
            v.iter().map(|x| Ok([f(&x[0])?, f(&x[1])?, f(&x[2])?])).collect()
        };
        Ok(Frames { p: pts(&self.p)?, q: pts(&self.q)?, pairs: self.pairs.clone() })
    }
    /// The edges QtQu (t < u) of frame Q, for the length conditions.
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let m = self.q.len();
        (1..=m).flat_map(|t| (t + 1..=m).map(move |u| (t, u))).collect()
    }
}

/// The six rows of the linear model of a box with half-sizes `h`
/// ([`frame_rows`] on [`Frames::of_box`]).
pub fn linear_rows<Q: RationalField>(
    ring: &PolyRing<Q>,
    h: &Vec3<Q::Elem>,
    q: &[Poly<Q::Elem>; 4],
) -> Vec<LinearRow<Q::Elem>> {
    frame_rows(ring, &Frames::of_box(ring, h), q)
}

/// The rows of the linear model for the quaternion `q` (polynomials of
/// `ring`), one per edge pair of `frames`: the coplanarity of PrPs and
/// R·QtQu + b, multiplied by n2², is affine in B = n2·b (the term quadratic
/// in B is a determinant with two equal columns); row = (f(e₁) − f(0),
/// f(e₂) − f(0), f(e₃) − f(0)), c = −f(0).
pub fn frame_rows<Q: RationalField>(
    ring: &PolyRing<Q>,
    frames: &Frames<Q::Elem>,
    q: &[Poly<Q::Elem>; 4],
) -> Vec<LinearRow<Q::Elem>> {
    let rot = rotation(ring, q);
    let mut out = Vec::new();
    for e in &frames.pairs {
        let pr = &frames.p[e.r - 1];
        let edge = sub3(ring, &frames.p[e.s - 1], pr);
        let base = |i: usize, bk: Option<usize>| -> Vec3<Q::Elem> {
            let mut v = mat_vec(ring, &rot.m, &frames.q[i - 1]);
            if let Some(k) = bk {
                v[k] = ring.add(&v[k], &ring.one());
            }
            sub3(ring, &v, &scale3(ring, &rot.n2, pr))
        };
        let f = |bk: Option<usize>| det_cols(ring, &edge, &base(e.t, bk), &base(e.u, bk));
        let f0 = f(None);
        let a: Vec3<Q::Elem> = std::array::from_fn(|k| ring.sub(&f(Some(k)), &f0));
        out.push((a, ring.neg(&f0)));
    }
    out
}

/// The twelve residual numerators of a box with half-sizes `h`
/// ([`frame_residuals`] on [`Frames::of_box`]).
pub fn residuals<Q: RationalField>(
    ring: &PolyRing<Q>,
    h: &Vec3<Q::Elem>,
    q: &[Poly<Q::Elem>; 4],
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Vec<(String, Poly<Q::Elem>)> {
    frame_residuals(ring, &Frames::of_box(ring, h), q, num, den)
}

/// The residual numerators (the coplanarity conditions in the order of the
/// pairs of `frames`, then the edge lengths of Q in the order of
/// [`Frames::edges`]) of the motion Q'i = R(q)·Qi + num/den: with
/// E = n2·den, Vi = den·M·Qi + n2·num = E·Q'i, the conditions
/// det[Ps − Pr, Vt − E·Pr, Vu − E·Pr] and |Vt − Vu|² − |Qt − Qu|²·E².
pub fn frame_residuals<Q: RationalField>(
    ring: &PolyRing<Q>,
    frames: &Frames<Q::Elem>,
    q: &[Poly<Q::Elem>; 4],
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Vec<(String, Poly<Q::Elem>)> {
    let rot = rotation(ring, q);
    let e = ring.mul(&rot.n2, den);
    let moved = |qi: &Vec3<Q::Elem>| -> Vec3<Q::Elem> {
        let mq = scale3(ring, den, &mat_vec(ring, &rot.m, qi));
        let b = scale3(ring, &rot.n2, num);
        std::array::from_fn(|c| ring.add(&mq[c], &b[c]))
    };
    let v: Vec<Vec3<Q::Elem>> = frames.q.iter().map(moved).collect();
    let mut out = Vec::new();
    for p in &frames.pairs {
        let pr = &frames.p[p.r - 1];
        let epr = scale3(ring, &e, pr);
        let edge = sub3(ring, &frames.p[p.s - 1], pr);
        let res = det_cols(ring, &edge, &sub3(ring, &v[p.t - 1], &epr), &sub3(ring, &v[p.u - 1], &epr));
        out.push((format!("{} coplanar", p.name()), res));
    }
    for (t, u) in frames.edges() {
        let d = sub3(ring, &v[t - 1], &v[u - 1]);
        let d0 = sub3(ring, &frames.q[t - 1], &frames.q[u - 1]);
        let len2 = ring.mul(&dot3(ring, &d0, &d0), &ring.mul(&e, &e));
        out.push((format!("Q{t}Q{u} length"), ring.sub(&dot3(ring, &d, &d), &len2)));
    }
    out
}
