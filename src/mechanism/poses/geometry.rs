//! Exact geometry of one pose (R, b) over K = Q(√m, √n): the moved
//! vertices Q'ᵢ = R·Qᵢ + b, the twelve derived constraints evaluated
//! there, vertex coincidences, and the meeting of each paired edge.
//!
//! Canonical form: points are `[Elem; 3]` in canonical number-field form;
//! a paired edge meets its partner at Pr + λ(Ps − Pr) = Q't + μ(Q'u − Q't),
//! and (λ, μ) are exact field elements.

use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, RationalField, Ring};
use crate::mechanism::constraints::ConstraintSystem;
use crate::mechanism::frames::{edge_pairs, vertex, EdgePair, Frame};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::rotation::RotationModel;
use crate::mechanism::{cross3, dot3, mat_vec, sub3};
use std::cmp::Ordering;

/// A point (or vector) of K³.
pub type Point<Q> = [Elem<Q>; 3];

/// The meeting parameters (λ, μ).
pub type Params<Q> = (Elem<Q>, Elem<Q>);

/// How a pair of paired edges PrPs, Q'tQ'u lies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Meet {
    /// The lines meet with 0 < λ < 1 and 0 < μ < 1.
    Inside,
    /// They meet with λ, μ ∈ [0, 1], one of them at 0 or 1.
    Endpoint,
    /// They meet, but outside one of the closed segments.
    Outside,
    /// Distinct parallel lines (coplanar, no meeting point).
    Parallel,
    /// The two lines coincide; `overlap` says whether the segments share a point.
    Coincide {
        /// Whether the closed segments share a point.
        overlap: bool,
    },
    /// The lines are skew (the coplanarity condition fails).
    Skew,
}

impl Meet {
    /// Whether the two closed segments share a point (physical contact).
    pub fn touches(&self) -> bool {
        matches!(self, Meet::Inside | Meet::Endpoint | Meet::Coincide { overlap: true })
    }
    /// A short name (`inside`, `endpoint`, `outside`, `parallel`,
    /// `coincide`, `coincide-disjoint`, `skew`).
    pub fn name(&self) -> &'static str {
        match self {
            Meet::Inside => "inside",
            Meet::Endpoint => "endpoint",
            Meet::Outside => "outside",
            Meet::Parallel => "parallel",
            Meet::Coincide { overlap: true } => "coincide",
            Meet::Coincide { overlap: false } => "coincide-disjoint",
            Meet::Skew => "skew",
        }
    }
}

/// One paired edge at a pose.
#[derive(Clone, Debug, PartialEq)]
pub struct PairMeet<E> {
    /// The pair.
    pub pair: EdgePair,
    /// How the edges lie.
    pub meet: Meet,
    /// The parameters (λ on PrPs, μ on Q'tQ'u) of the meeting point, when the lines meet in one point.
    pub params: Option<(E, E)>,
}

/// Everything computed at one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis<E> {
    /// The value of each derived constraint (the twelve of a box: name, value), in system order.
    pub constraints: Vec<(String, E)>,
    /// The coincidences Q'i = Pj, as (i, j), sorted.
    pub coincident: Vec<(usize, usize)>,
    /// Whether two moved Q vertices coincide (never, for a rigid motion).
    pub qq_coincident: bool,
    /// The paired edges (the six of a box).
    pub pairs: Vec<PairMeet<E>>,
}

impl<E> Analysis<E> {
    /// Whether every constraint vanishes (given the values are canonical, zero is empty).
    pub fn satisfied(&self, is_zero: impl Fn(&E) -> bool) -> bool {
        self.constraints.iter().all(|(_, v)| is_zero(v))
    }
    /// Physical: every paired edge touches its partner inside both closed segments.
    pub fn physical(&self) -> bool {
        self.pairs.iter().all(|p| p.meet.touches())
    }
    /// The coincidences as text `Q2=P1`.
    pub fn coincident_names(&self) -> Vec<String> {
        self.coincident.iter().map(|(i, j)| format!("Q{i}=P{j}")).collect()
    }
}

/// The rotation matrix R = M(q)/|q|² of a nonzero quaternion over K.
/// Errors: [`Error::DivisionByZero`] for the zero quaternion.
pub fn rotation_matrix<Q: RationalField>(f: &Biquad<Q>, q: &[Elem<Q>; 4]) -> Result<[Point<Q>; 3]> {
    rotation_matrix_in(RotationModel::EULER_RODRIGUES, f, q)
}

/// [`rotation_matrix`] under the rotation model `model`.
pub fn rotation_matrix_in<Q: RationalField>(
    model: RotationModel,
    f: &Biquad<Q>,
    q: &[Elem<Q>; 4],
) -> Result<[Point<Q>; 3]> {
    let (m, n2) = model.matrix(f, q);
    let inv = f.inv(&n2)?;
    Ok(m.map(|row| row.map(|e| f.mul(&e, &inv))))
}

/// The Hamilton product `a ⊗ b` (rotation by b first, then by a).
pub fn quat_mul<R: Ring>(k: &R, a: &[R::Elem; 4], b: &[R::Elem; 4]) -> [R::Elem; 4] {
    let [w1, x1, y1, z1] = a;
    let [w2, x2, y2, z2] = b;
    let s = |terms: [(&R::Elem, &R::Elem, i64); 4]| {
        let mut acc = k.zero();
        for (p, q, sg) in terms {
            let t = k.mul(p, q);
            acc = if sg > 0 { k.add(&acc, &t) } else { k.sub(&acc, &t) };
        }
        acc
    };
    [
        s([(w1, w2, 1), (x1, x2, -1), (y1, y2, -1), (z1, z2, -1)]),
        s([(w1, x2, 1), (x1, w2, 1), (y1, z2, 1), (z1, y2, -1)]),
        s([(w1, y2, 1), (x1, z2, -1), (y1, w2, 1), (z1, x2, 1)]),
        s([(w1, z2, 1), (x1, y2, 1), (y1, x2, -1), (z1, w2, 1)]),
    ]
}

/// The BP vertex of a frame as a point of K³.
pub fn corner<Q: RationalField>(f: &Biquad<Q>, frame: Frame, i: usize) -> Point<Q> {
    vertex(frame, i).map(|c| f.int(c))
}

/// The BP vertex `i` (1..4) of `frame` of any mechanism (a box, a
/// mechanism file) as a point of K³; [`corner`] is the paper's cube.
pub fn corner_of<Q: RationalField>(f: &Biquad<Q>, mech: &Mechanism, frame: Frame, i: usize) -> Point<Q> {
    let v = match frame {
        Frame::P => mech.p(i),
        Frame::Q => mech.q(i),
    };
    std::array::from_fn(|c| f.from_base(f.q().from_rational(&v[c])))
}

/// The moved vertices Q'ᵢ = R·Qᵢ + b, i = 1..m, of any mechanism (one per
/// vertex of its frame Q).
pub fn moved_of<Q: RationalField>(f: &Biquad<Q>, mech: &Mechanism, r: &[Point<Q>; 3], b: &Point<Q>) -> Vec<Point<Q>> {
    (1..=mech.q_count())
        .map(|i| {
            let rq = mat_vec(f, r, &corner_of(f, mech, Frame::Q, i));
            std::array::from_fn(|c| f.add(&rq[c], &b[c]))
        })
        .collect()
}

/// The moved vertices Q'ᵢ = R·Qᵢ + b, i = 1..4, of the paper's cube.
pub fn moved<Q: RationalField>(f: &Biquad<Q>, r: &[Point<Q>; 3], b: &Point<Q>) -> [Point<Q>; 4] {
    std::array::from_fn(|i| {
        let rq = mat_vec(f, r, &corner(f, Frame::Q, i + 1));
        std::array::from_fn(|c| f.add(&rq[c], &b[c]))
    })
}

/// The translation b that makes all six coplanarity conditions hold for
/// the rotation R (they are linear in b: det(E, A + b, B + b) =
/// det(E, A, B) + b·(E × (A − B))). Returns `Ok(None)` when the six
/// equations are inconsistent; errors with [`Error::SingularSystem`] when
/// they do not determine b (rank below 3).
pub fn solve_translation<Q: RationalField>(f: &Biquad<Q>, r: &[Point<Q>; 3]) -> Result<Option<Point<Q>>> {
    let zero: Point<Q> = std::array::from_fn(|_| f.zero());
    let base = moved(f, r, &zero);
    let mut rows: Vec<[Elem<Q>; 4]> = Vec::new();
    for pair in edge_pairs() {
        let pr = corner(f, Frame::P, pair.r);
        let e = sub3(f, &corner(f, Frame::P, pair.s), &pr);
        let a = sub3(f, &base[pair.t - 1], &pr);
        let bb = sub3(f, &base[pair.u - 1], &pr);
        let nrm = cross3(f, &e, &sub3(f, &a, &bb));
        let rhs = f.neg(&dot3(f, &cross3(f, &e, &a), &bb));
        rows.push([nrm[0].clone(), nrm[1].clone(), nrm[2].clone(), rhs]);
    }
    // Gauss–Jordan elimination on the 6×3 system.
    let mut piv_row = 0;
    let mut pivots = Vec::new();
    for col in 0..3 {
        let Some(p) = (piv_row..rows.len()).find(|&i| !f.is_zero(&rows[i][col])) else { continue };
        rows.swap(piv_row, p);
        let inv = f.inv(&rows[piv_row][col])?;
        rows[piv_row] = rows[piv_row].clone().map(|e| f.mul(&e, &inv));
        for i in 0..rows.len() {
            if i != piv_row && !f.is_zero(&rows[i][col]) {
                let c = rows[i][col].clone();
                let pivot = rows[piv_row].clone();
                for (x, pv) in rows[i].iter_mut().zip(&pivot) {
                    *x = f.sub(x, &f.mul(&c, pv));
                }
            }
        }
        pivots.push(col);
        piv_row += 1;
    }
    if rows[piv_row..].iter().any(|row| !f.is_zero(&row[3])) {
        return Ok(None);
    }
    if pivots.len() < 3 {
        return Err(Error::SingularSystem { equations: 6, unknowns: 3 });
    }
    Ok(Some(std::array::from_fn(|i| rows[i][3].clone())))
}

/// The value of a polynomial over Q (of the constraint ring) at a point of K¹².
fn eval_at<Q: RationalField>(
    f: &Biquad<Q>,
    sys: &ConstraintSystem<Q>,
    p: &crate::poly::Poly<Q::Elem>,
    point: &[Elem<Q>],
) -> Elem<Q> {
    let mut acc = f.zero();
    for (m, c) in p.terms() {
        let mut t = f.from_base(c.clone());
        for (i, e) in sys.ring.exps(*m).into_iter().enumerate() {
            if e > 0 {
                t = f.mul(&t, &f.pow(&point[i], e as u64));
            }
        }
        acc = f.add(&acc, &t);
    }
    acc
}

/// The derived constraints (the twelve of a box) at the moved vertices.
pub fn constraint_values<Q: RationalField>(
    f: &Biquad<Q>,
    sys: &ConstraintSystem<Q>,
    pts: &[Point<Q>],
) -> Vec<(String, Elem<Q>)> {
    let point: Vec<Elem<Q>> = pts.iter().flat_map(|p| p.iter().cloned()).collect();
    sys.all().map(|c| (c.name.clone(), eval_at(f, sys, &c.poly, &point))).collect()
}

/// Whether `0 ≤ x ≤ 1`, and whether x is 0 or 1.
fn unit<Q: RationalField>(f: &Biquad<Q>, x: &Elem<Q>) -> (bool, bool) {
    let lo = f.sign(x);
    let hi = f.cmp(x, &f.int(1));
    (lo != Ordering::Less && hi != Ordering::Greater, lo == Ordering::Equal || hi == Ordering::Equal)
}

/// How the segment P0P1 meets the segment Q0Q1 (see [`Meet`]).
pub fn meet<Q: RationalField>(
    f: &Biquad<Q>,
    p0: &Point<Q>,
    p1: &Point<Q>,
    q0: &Point<Q>,
    q1: &Point<Q>,
) -> (Meet, Option<Params<Q>>) {
    let d1 = sub3(f, p1, p0);
    let d2 = sub3(f, q1, q0);
    let w = sub3(f, q0, p0);
    let n = cross3(f, &d1, &d2);
    let nn = dot3(f, &n, &n);
    if f.is_zero(&nn) {
        let off = cross3(f, &w, &d1);
        if off.iter().any(|c| !f.is_zero(c)) {
            return (Meet::Parallel, None);
        }
        // Same line: the parameters of Q0, Q1 on P0P1.
        let d11 = dot3(f, &d1, &d1);
        let inv = f.inv(&d11).expect("an edge has positive length");
        let t0 = f.mul(&dot3(f, &w, &d1), &inv);
        let t1 = f.mul(&dot3(f, &sub3(f, q1, p0), &d1), &inv);
        let (lo, hi) = if f.cmp(&t0, &t1) == Ordering::Greater { (t1, t0) } else { (t0, t1) };
        let overlap = f.sign(&hi) != Ordering::Less && f.cmp(&lo, &f.int(1)) != Ordering::Greater;
        return (Meet::Coincide { overlap }, None);
    }
    if !f.is_zero(&dot3(f, &w, &n)) {
        return (Meet::Skew, None);
    }
    let inv = f.inv(&nn).expect("nonzero");
    let lambda = f.mul(&dot3(f, &cross3(f, &w, &d2), &n), &inv);
    let mu = f.mul(&dot3(f, &cross3(f, &w, &d1), &n), &inv);
    let (a_in, a_end) = unit(f, &lambda);
    let (b_in, b_end) = unit(f, &mu);
    let m = match (a_in && b_in, a_end || b_end) {
        (false, _) => Meet::Outside,
        (true, true) => Meet::Endpoint,
        (true, false) => Meet::Inside,
    };
    (m, Some((lambda, mu)))
}

/// The analysis of a pose with moved vertices `pts` (one per vertex of Q),
/// against the fixed frame and the pairing of the system's mechanism (the
/// paper's cube, a box, a mechanism file).
pub fn analyse<Q: RationalField>(f: &Biquad<Q>, sys: &ConstraintSystem<Q>, pts: &[Point<Q>]) -> Analysis<Elem<Q>> {
    let mech = &sys.mechanism;
    let p: Vec<Point<Q>> = (1..=mech.p_count()).map(|i| corner_of(f, mech, Frame::P, i)).collect();
    let mut coincident = Vec::new();
    for (i, qi) in pts.iter().enumerate() {
        for (j, pj) in p.iter().enumerate() {
            if qi == pj {
                coincident.push((i + 1, j + 1));
            }
        }
    }
    let n = pts.len();
    let qq_coincident = (0..n).any(|i| (i + 1..n).any(|j| pts[i] == pts[j]));
    let pairs = mech
        .edge_pairs()
        .iter()
        .copied()
        .map(|pair| {
            let (m, params) = meet(f, &p[pair.r - 1], &p[pair.s - 1], &pts[pair.t - 1], &pts[pair.u - 1]);
            PairMeet { pair, meet: m, params }
        })
        .collect();
    Analysis { constraints: constraint_values(f, sys, pts), coincident, qq_coincident, pairs }
}
