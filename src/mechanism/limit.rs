//! The physical limit of the type I continuum around BP (claim C18,
//! Eq. (5)).
//!
//! In the quaternion form of a type I motion, q = (w, x, y, 0) in the xy
//! plane (likewise in the others), Eq. (5) as read,
//! tan(θij/2) = (θ/(4θiθj))·[√(θ² + 10θiθj) − θi − θj], becomes after
//! squaring (θi/θ = x/r, θj/θ = y/r, tan(θ/2) = r/w, r² = x² + y²) the conic
//! C = 2xy + w(x + y) − w² = 0 in the first quadrant; in the quadrant with
//! signs (σi, σj) the absolute values |x| = σi x, |y| = σj y take their
//! place. The toolkit proves the squaring identity exactly, then finds the
//! vertex pair Qk = Pl whose coincidence the conic is (every coordinate of
//! Qk − Pl divisible by C), and checks physical admissibility (every edge
//! pair meets inside both closed segments) exactly at rational points just
//! inside and just outside the conic along rays from BP.

use super::constraints::ConstraintSystem;
use super::frames::{edge_pairs, vertex, Frame};
use super::labels::Plane;
use super::motions::{self, Motion};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::poly::{Poly, PolyRing};
use std::cmp::Ordering;

/// The conic of Eq. (5) in the quadrant with signs `sigma` of (x, y), in
/// the family ring with variables (w, x, y).
pub fn eq5_conic<Q: RationalField>(ring: &PolyRing<Q>, sigma: (i64, i64)) -> Poly<Q::Elem> {
    let k = ring.coeff();
    let w = ring.gen(0);
    let x = ring.scale(&ring.gen(1), &k.from_i64(sigma.0));
    let y = ring.scale(&ring.gen(2), &k.from_i64(sigma.1));
    let xy2 = ring.scale(&ring.mul(&x, &y), &k.from_i64(2));
    ring.sub(&ring.add(&xy2, &ring.mul(&w, &ring.add(&x, &y))), &ring.mul(&w, &w))
}

/// The squaring of Eq. (5): w²(r² + 10xy) − (w(x + y) + 4xy)² = −8xy·C
/// (with r² = x² + y²), as an exact polynomial identity; `true` if it holds.
pub fn eq5_squared_is_conic<Q: RationalField>(ring: &PolyRing<Q>) -> bool {
    let k = ring.coeff();
    let (w, x, y) = (ring.gen(0), ring.gen(1), ring.gen(2));
    let c = |n: i64| ring.int(n);
    let xy = ring.mul(&x, &y);
    let lhs =
        ring.mul(&ring.mul(&w, &w), &ring.add(&ring.add(&ring.mul(&x, &x), &ring.mul(&y, &y)), &ring.mul(&c(10), &xy)));
    let inner = ring.add(&ring.mul(&w, &ring.add(&x, &y)), &ring.mul(&c(4), &xy));
    let diff = ring.sub(&lhs, &ring.mul(&inner, &inner));
    let rhs = ring.mul(&ring.scale(&xy, &k.from_i64(-8)), &eq5_conic(ring, (1, 1)));
    diff == rhs
}

/// The limit in one quadrant of one plane.
#[derive(Clone, Debug)]
pub struct QuadrantLimit<E> {
    /// The principal plane.
    pub plane: Plane,
    /// Signs of the two quaternion components (θi, θj).
    pub signs: (i64, i64),
    /// The conic of Eq. (5) there.
    pub conic: Poly<E>,
    /// The vertex coincidence Qk = Pl that happens exactly on the conic.
    pub coincidence: Option<(usize, usize)>,
    /// Rays (p, q) from BP checked: physical just inside, not just outside.
    pub rays_checked: Vec<((i64, i64), bool, bool)>,
}

/// Intersection parameters (λ along PrPs, μ along QtQu) of every edge
/// pair at exact rational vertex positions; `None` for a pair whose lines
/// are parallel there.
pub fn intersection_parameters<Q: RationalField>(k: &Q, q: &[[Q::Elem; 3]; 4]) -> Vec<Option<(Q::Elem, Q::Elem)>> {
    edge_pairs()
        .iter()
        .map(|pair| {
            let (pr, ps) = (vertex(Frame::P, pair.r), vertex(Frame::P, pair.s));
            let d1: Vec<Q::Elem> = (0..3).map(|c| k.from_i64(ps[c] - pr[c])).collect();
            let (qt, qu) = (&q[pair.t - 1], &q[pair.u - 1]);
            let d2: Vec<Q::Elem> = (0..3).map(|c| k.sub(&qu[c], &qt[c])).collect();
            let rhs: Vec<Q::Elem> = (0..3).map(|c| k.sub(&qt[c], &k.from_i64(pr[c]))).collect();
            // λ d1 − μ d2 = rhs, solved on the first pair of coordinates with
            // a nonzero determinant (the lines are coplanar).
            for (i, j) in [(0, 1), (0, 2), (1, 2)] {
                let det = k.sub(&k.mul(&d1[j], &d2[i]), &k.mul(&d1[i], &d2[j]));
                if k.is_zero(&det) {
                    continue;
                }
                let lam = k.sub(&k.mul(&rhs[j], &d2[i]), &k.mul(&rhs[i], &d2[j]));
                let mu = k.sub(&k.mul(&d1[i], &rhs[j]), &k.mul(&d1[j], &rhs[i]));
                let lam = k.div(&lam, &det).expect("nonzero");
                let mu = k.div(&mu, &det).expect("nonzero");
                return Some((lam, mu));
            }
            None
        })
        .collect()
}

/// Whether every edge pair meets inside both closed segments.
pub fn physical<Q: RationalField>(k: &Q, q: &[[Q::Elem; 3]; 4]) -> bool {
    let inside = |t: &Q::Elem| k.sign(t) != Ordering::Less && k.cmp(t, &k.one()) != Ordering::Greater;
    intersection_parameters(k, q).iter().all(|p| p.as_ref().is_some_and(|(l, m)| inside(l) && inside(m)))
}

/// The moved vertices of a motion at a rational parameter point.
pub fn vertices_at<Q: RationalField>(m: &Motion<Q>, point: &[Q::Elem]) -> Result<Option<[[Q::Elem; 3]; 4]>> {
    let (pts, den) = m.moved();
    let r = &m.ring;
    let k = r.coeff();
    let d = r.eval(&den, point)?;
    if k.is_zero(&d) {
        return Ok(None);
    }
    let mut out: Vec<[Q::Elem; 3]> = Vec::with_capacity(4);
    for v in &pts {
        let mut c: Vec<Q::Elem> = Vec::with_capacity(3);
        for p in v {
            c.push(k.div(&r.eval(p, point)?, &d)?);
        }
        out.push(c.try_into().expect("three coordinates"));
    }
    Ok(Some(out.try_into().expect("four vertices")))
}

/// The limit of the type I continuum in one quadrant of one plane.
pub fn quadrant_limit<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    plane: Plane,
    signs: (i64, i64),
) -> Result<QuadrantLimit<Q::Elem>> {
    let (m, _) = motions::type_i(sys, plane)?;
    let r = &m.ring;
    let k = r.coeff();
    let conic = eq5_conic(r, signs);
    let (pts, den) = m.moved();
    let mut coincidence = None;
    'outer: for (qi, p) in pts.iter().enumerate() {
        for pj in 1..=4 {
            let v = vertex(Frame::P, pj);
            let all = (0..3).all(|c| {
                let d = r.sub(&p[c], &r.scale(&den, &k.from_i64(v[c])));
                !d.is_zero() && r.exact_div(&d, &conic).is_some() || d.is_zero()
            });
            if all {
                coincidence = Some((qi + 1, pj));
                break 'outer;
            }
        }
    }
    // Rays (x, y) = ρ(σi p, σj q), w = 1: C = 2pq ρ² + (p + q) ρ − 1.
    let mut rays_checked = Vec::new();
    for (p, q) in [(1, 1), (1, 2), (2, 1), (1, 3), (3, 1), (2, 3)] {
        let c_at = |rho: &Q::Elem| {
            let pq = k.from_i64(2 * p * q);
            k.sub(&k.add(&k.mul(&pq, &k.mul(rho, rho)), &k.mul(&k.from_i64(p + q), rho)), &k.one())
        };
        // Bisect for the root in (0, 1): C(0) = −1 < 0, C(1) > 0.
        let (mut lo, mut hi) = (k.zero(), k.one());
        for _ in 0..12 {
            let mid = k.div(&k.add(&lo, &hi), &k.from_i64(2))?;
            if k.sign(&c_at(&mid)) == Ordering::Less {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let at = |rho: &Q::Elem| -> Result<bool> {
            let pt = [k.one(), k.mul(rho, &k.from_i64(signs.0 * p)), k.mul(rho, &k.from_i64(signs.1 * q))];
            Ok(vertices_at(&m, &pt)?.is_some_and(|v| physical(k, &v)))
        };
        // C increases with ρ > 0 and C(hi) ≥ 0, so hi + (hi − lo) is strictly
        // outside (hi itself may lie on the conic, which is still physical).
        let out = k.sub(&k.add(&hi, &hi), &lo);
        rays_checked.push(((p, q), at(&lo)?, at(&out)?));
    }
    Ok(QuadrantLimit { plane, signs, conic, coincidence, rays_checked })
}
