//! Properties of each motion along its whole family (claims C04–C07):
//! which edge pairs stay bisected (the intersection point is the midpoint
//! of both edges) or orthogonal, whether the frame centroids stay
//! coincident (Q's centroid is b, P's is the origin), and whether b stays
//! parallel to the rotation axis.
//!
//! Canonical form: each property is an [`Identity`] in the motion's
//! parameter ring, with denominators cleared; a property that fails carries
//! an exact witness point.

use super::frames::{edge_pairs, vertex, EdgePair, Frame};
use super::motions::{axis_of, Motion};
use super::rotation::first_nonzero;
use super::{cross3, dot3, identity, scale3, sub3, Identity, Vec3};
use crate::field::{RationalField, Ring};
use crate::poly::Poly;

/// The properties of one edge pair along a motion.
#[derive(Clone, Debug)]
pub struct PairProperties<E> {
    /// The edge pair.
    pub pair: EdgePair,
    /// The midpoint of PrPs lies on the line Q'tQ'u (the P edge is bisected
    /// at the intersection).
    pub p_bisected: Identity<E>,
    /// The midpoint of Q'tQ'u lies on the line PrPs.
    pub q_bisected: Identity<E>,
    /// (Ps − Pr)·(Q'u − Q't) = 0.
    pub orthogonal: Identity<E>,
}

impl<E> PairProperties<E> {
    /// Both edges bisected: the intersection is the midpoint of both.
    pub fn bisected(&self) -> bool {
        self.p_bisected.holds() && self.q_bisected.holds()
    }
}

/// All properties of one motion.
#[derive(Clone, Debug)]
pub struct Properties<E> {
    /// The motion's name.
    pub motion: String,
    /// One entry per edge pair, in the order of [`edge_pairs`].
    pub pairs: Vec<PairProperties<E>>,
    /// b = 0 (first nonzero numerator component): centroids coincident.
    pub centroids_coincide: Identity<E>,
    /// b × axis = 0: Q's centroid moves parallel to the rotation axis.
    pub b_parallel_axis: Identity<E>,
}

impl<E> Properties<E> {
    /// Names of the pairs that stay bisected (both edges).
    pub fn bisected_pairs(&self) -> Vec<String> {
        self.pairs.iter().filter(|p| p.bisected()).map(|p| p.pair.name()).collect()
    }
    /// Names of the pairs whose P edge stays bisected.
    pub fn p_bisected_pairs(&self) -> Vec<String> {
        self.pairs.iter().filter(|p| p.p_bisected.holds()).map(|p| p.pair.name()).collect()
    }
    /// Names of the pairs whose Q edge stays bisected.
    pub fn q_bisected_pairs(&self) -> Vec<String> {
        self.pairs.iter().filter(|p| p.q_bisected.holds()).map(|p| p.pair.name()).collect()
    }
    /// Names of the pairs that stay orthogonal.
    pub fn orthogonal_pairs(&self) -> Vec<String> {
        self.pairs.iter().filter(|p| p.orthogonal.holds()).map(|p| p.pair.name()).collect()
    }
}

/// Decide every property of `motion` exactly.
pub fn properties<Q: RationalField>(motion: &Motion<Q>) -> Properties<Q::Elem> {
    let r = &motion.ring;
    let (pts, den) = motion.moved();
    let p: Vec<Vec3<Q::Elem>> = (1..=4)
        .map(|i| {
            let v = vertex(Frame::P, i);
            let v: Vec3<Q::Elem> = std::array::from_fn(|c| r.int(v[c]));
            match &motion.scale {
                Some(s) => scale3(r, s, &v),
                None => v,
            }
        })
        .collect();
    let mut pairs = Vec::new();
    for pair in edge_pairs() {
        let (pr, ps) = (&p[pair.r - 1], &p[pair.s - 1]);
        let (qt, qu) = (&pts[pair.t - 1], &pts[pair.u - 1]);
        let pdir = sub3(r, ps, pr);
        let qdir = sub3(r, qu, qt);
        // 2·den·(midpoint of P edge) − 2·Q't, against the Q direction.
        let mp = sub3(r, &scale3(r, &den, &super::add3(r, pr, ps)), &scale3(r, &r.int(2), qt));
        let p_bis = first_nonzero(cross3(r, &mp, &qdir));
        // 2·(midpoint of Q edge) − 2·den·Pr, against the P direction.
        let mq = sub3(r, &super::add3(r, qt, qu), &scale3(r, &r.mul(&r.int(2), &den), pr));
        let q_bis = first_nonzero(cross3(r, &mq, &pdir));
        let orth = dot3(r, &pdir, &qdir);
        let name = pair.name();
        pairs.push(PairProperties {
            pair,
            p_bisected: identity(r, format!("{name}: P edge bisected"), p_bis, &den),
            q_bisected: identity(r, format!("{name}: Q edge bisected"), q_bis, &den),
            orthogonal: identity(r, format!("{name}: orthogonal"), orth, &den),
        });
    }
    let b = motion.b_num.clone();
    let centroid = first_nonzero(b.clone());
    let axis = axis_of(r, &motion.rotation);
    let par = first_nonzero(cross3(r, &b, &axis));
    let one: Poly<Q::Elem> = r.one();
    Properties {
        motion: motion.name.clone(),
        pairs,
        centroids_coincide: identity(r, "centroids coincide (b = 0)", centroid, &motion.b_den),
        b_parallel_axis: identity(r, "b parallel to the axis (b x axis = 0)", par, &r.mul(&motion.b_den, &one)),
    }
}
