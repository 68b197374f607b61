//! Infinitesimal mobility (claim C20): the rank of the 6×6 Jacobian of the
//! six coplanarity conditions with respect to an infinitesimal rigid motion
//! (a twist (ω, v): δQᵢ = ω × Qᵢ + v) of the moved frame, exactly.
//!
//! Edge lengths are preserved by every twist, so the six coplanarity rows
//! are the whole first-order system; the infinitesimal mobility is
//! 6 − rank. Along a motion family the Jacobian has polynomial entries in
//! the family's parameters (rows scaled by den², which does not change the
//! rank); its rank over the fraction field is the rank at a generic point,
//! computed by fraction-free elimination.

use super::frames::{edge_pairs, vertex, Frame};
use super::motions::Motion;
use super::Vec3;
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::{det3, rank, rank_domain, Matrix};
use crate::poly::Poly;

/// The cross product ω × n for a unit ω = e_k.
fn cross_unit<R: Ring>(ring: &R, k: usize, n: &[R::Elem; 3]) -> [R::Elem; 3] {
    // e_k × (n0, n1, n2)
    let z = ring.zero();
    match k {
        0 => [z, ring.neg(&n[2]), n[1].clone()],
        1 => [n[2].clone(), z, ring.neg(&n[0])],
        _ => [ring.neg(&n[1]), n[0].clone(), z],
    }
}

/// The Jacobian (rows: the six edge pairs; columns: ω1, ω2, ω3, v1, v2, v3)
/// at moved vertices Nᵢ/den, each row multiplied by den².
pub fn jacobian<R: Ring>(ring: &R, points: &[[R::Elem; 3]; 4], den: &R::Elem) -> Result<Matrix<R::Elem>> {
    let mut rows = Vec::with_capacity(6);
    for pair in edge_pairs() {
        let (pr, ps) = (vertex(Frame::P, pair.r), vertex(Frame::P, pair.s));
        let a: [R::Elem; 3] = std::array::from_fn(|c| ring.from_i64(ps[c] - pr[c]));
        let rel = |n: &[R::Elem; 3]| -> [R::Elem; 3] {
            std::array::from_fn(|c| ring.sub(&n[c], &ring.mul(den, &ring.from_i64(pr[c]))))
        };
        let (nt, nu) = (&points[pair.t - 1], &points[pair.u - 1]);
        let (t, u) = (rel(nt), rel(nu));
        let mut row = Vec::with_capacity(6);
        for k in 0..6 {
            let delta = |n: &[R::Elem; 3]| -> [R::Elem; 3] {
                if k < 3 {
                    cross_unit(ring, k, n)
                } else {
                    std::array::from_fn(|c| if c == k - 3 { den.clone() } else { ring.zero() })
                }
            };
            let d1 = det3(ring, &Matrix::from_fn(3, 3, |r, c| [&a, &delta(nt), &u][c][r].clone()))?;
            let d2 = det3(ring, &Matrix::from_fn(3, 3, |r, c| [&a, &t, &delta(nu)][c][r].clone()))?;
            row.push(ring.add(&d1, &d2));
        }
        rows.push(row);
    }
    Matrix::from_rows(rows)
}

/// Infinitesimal mobility (6 − rank) at a generic point of a motion family:
/// the rank of the Jacobian over the field of rational functions in the
/// family's parameters.
pub fn generic_mobility<Q: RationalField>(motion: &Motion<Q>) -> Result<usize> {
    let (pts, den) = motion.moved();
    let j = jacobian(&motion.ring, &pts, &den)?;
    Ok(6 - rank_domain(&motion.ring, &j)?)
}

/// Infinitesimal mobility at one parameter point of a motion family; an
/// error when the family's denominator vanishes there.
pub fn mobility_at<Q: RationalField>(motion: &Motion<Q>, point: &[Q::Elem]) -> Result<usize> {
    let (pts, den) = motion.moved();
    let r = &motion.ring;
    let k = r.coeff();
    let d = r.eval(&den, point)?;
    if k.is_zero(&d) {
        return Err(Error::DivisionByZero);
    }
    let ev = |p: &Poly<Q::Elem>| r.eval(p, point);
    let pts: [[Q::Elem; 3]; 4] = pts
        .iter()
        .map(|v: &Vec3<Q::Elem>| Ok([ev(&v[0])?, ev(&v[1])?, ev(&v[2])?]))
        .collect::<Result<Vec<_>>>()?
        .try_into()
        .expect("four vertices");
    let j = jacobian(k, &pts, &d)?;
    Ok(6 - rank(k, &j))
}

/// Infinitesimal mobility of an arbitrary pose of Q given by exact vertex
/// coordinates (over Q), for negative controls (a pose off the manifold).
pub fn mobility_of_points<Q: RationalField>(k: &Q, points: &[[Q::Elem; 3]; 4]) -> Result<usize> {
    let j = jacobian(k, points, &k.one())?;
    Ok(6 - rank(k, &j))
}
