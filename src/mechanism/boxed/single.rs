//! A component that is a single rotation (issue #25 §1): its rotation as
//! an exact axis and angle, its translations as a point plus a span.
//!
//! The component's rotations are one point of P³ (rotation dimension 0)
//! on a rational chart: q = (w, x, y, z) with integer coordinates of
//! content 1, w ≥ 0 (and, at a half-turn w = 0, the first nonzero of
//! v = (x, y, z) positive). It is the right-handed rotation by θ ∈ [0°, 180°]
//! about v ([`crate::mechanism::rotation`]): the axis is v made primitive,
//! cos θ = (w² − |v|²)/(w² + |v|²) (rational), tan(θ/2) = |v|/w, exact as
//! a·√r/c (r free of the square factors p² with p < [`TRIAL_PRIMES`]; a
//! larger square factor stays under the root, still exact), θ in degrees
//! rounded to 6 places (floating point, for reading only).
//!
//! The translations: the derived b(s) = num/den of the component's proof
//! at q is affine in the free parameters s, so b = p + Σ s_j·d_j; the
//! point p is b at s = 0, each direction d_j is made a primitive integer
//! vector (first nonzero coordinate positive). The form is checked on its
//! own: with b = p + Σ t_j·d_j in Q[t] and the constant quaternion, all
//! twelve residual numerators ([`super::geometry::frame_residuals`]) are
//! the zero polynomial of Q[t] ([`SingleRotation::holds`]).

use super::geometry::{frame_residuals, Frames};
use super::proofs::ComponentProof;
use crate::error::Result;
use crate::field::{BigInteger, RationalField, Ring};
use crate::mechanism::{Mechanism, Vec3};
use crate::poly::{Order, Poly, PolyRing};
use std::cmp::Ordering;

/// The bound of the trial division that takes square factors out of the
/// root of tan(θ/2).
pub const TRIAL_PRIMES: u64 = 10_000;

/// A single rotation with its translations (see the module documentation).
#[derive(Clone, Debug)]
pub struct SingleRotation<Q: RationalField> {
    /// The rational field.
    pub coeff: Q,
    /// The quaternion (w, x, y, z): integers of content 1, canonical sign.
    pub quaternion: [Q::Elem; 4],
    /// The axis: (x, y, z) made primitive.
    pub axis: [Q::Elem; 3],
    /// cos θ.
    pub cos: Q::Elem,
    /// tan(θ/2) = a·√r / c as (a, r, c), r ≥ 1; `None` at a half-turn.
    pub tan_half: Option<(Q::Elem, Q::Elem, Q::Elem)>,
    /// θ in degrees, rounded to 6 places.
    pub degrees: String,
    /// The point p of the translations.
    pub point: [Q::Elem; 3],
    /// The directions d_j (primitive integer vectors), one per free
    /// translation parameter.
    pub span: Vec<[Q::Elem; 3]>,
    /// Whether every residual numerator of b = p + Σ t_j·d_j is the zero
    /// polynomial of Q[t].
    pub holds: bool,
}

impl<Q: RationalField> SingleRotation<Q> {
    fn vec_text(&self, v: &[Q::Elem]) -> String {
        let k = &self.coeff;
        format!("({})", v.iter().map(|c| k.fmt_elem(c)).collect::<Vec<_>>().join(", "))
    }
    /// The axis as text `(0, 4, -3)`.
    pub fn axis_text(&self) -> String {
        self.vec_text(&self.axis)
    }
    /// cos θ as text.
    pub fn cos_text(&self) -> String {
        self.coeff.fmt_elem(&self.cos)
    }
    /// tan(θ/2) as text (`1`, `sqrt(3)/3`, `2*sqrt(2)`), or `infinite`
    /// at a half-turn.
    pub fn tan_half_text(&self) -> String {
        let k = &self.coeff;
        let Some((a, r, c)) = &self.tan_half else {
            return "infinite (a half-turn)".into();
        };
        let root = if k.is_one(r) { None } else { Some(format!("sqrt({})", k.fmt_elem(r))) };
        let top = match (&root, k.is_one(a)) {
            (None, _) => k.fmt_elem(a),
            (Some(s), true) => s.clone(),
            (Some(s), false) => format!("{}*{s}", k.fmt_elem(a)),
        };
        if k.is_one(c) {
            top
        } else {
            format!("{top}/{}", k.fmt_elem(c))
        }
    }
    /// `a turn of θ = 90.000000° about (0, 4, -3): cos θ = 0, tan(θ/2) = 1`.
    pub fn rotation_text(&self) -> String {
        format!(
            "a turn of {}° about {} (right-handed): cos θ = {}, tan(θ/2) = {}",
            self.degrees,
            self.axis_text(),
            self.cos_text(),
            self.tan_half_text()
        )
    }
    /// The names of the span's parameters: `t`, or `t1`, `t2`, ….
    fn span_names(&self) -> Vec<String> {
        match self.span.len() {
            1 => vec!["t".into()],
            n => (1..=n).map(|i| format!("t{i}")).collect(),
        }
    }
    /// `b = (12, -20, 0) + t*(0, 4, -3)`.
    pub fn translation_text(&self) -> String {
        let mut s = format!("b = {}", self.vec_text(&self.point));
        for (name, d) in self.span_names().iter().zip(&self.span) {
            s += &format!(" + {name}*{}", self.vec_text(d));
        }
        s
    }
    /// Whether the span is one direction along the axis (a screw motion's
    /// translations).
    pub fn along_axis(&self) -> bool {
        let k = &self.coeff;
        match self.span.as_slice() {
            [d] => {
                let same = (0..3).all(|i| k.is_zero(&k.sub(&d[i], &self.axis[i])));
                let opposite = (0..3).all(|i| k.is_zero(&k.add(&d[i], &self.axis[i])));
                same || opposite
            }
            _ => false,
        }
    }
}

/// `v` scaled to integers of content 1 (unchanged when zero).
fn primitive<Q: RationalField>(k: &Q, v: &[Q::Elem]) -> Vec<Q::Elem> {
    let mut l = k.one();
    for c in v {
        l = k.lcm_int(&l, &k.numer_denom(c).1);
    }
    let ints: Vec<Q::Elem> = v.iter().map(|c| k.mul(c, &l)).collect();
    let g = ints.iter().fold(k.zero(), |acc, c| k.gcd_int(&acc, c));
    if k.is_zero(&g) {
        return ints;
    }
    ints.iter().map(|c| k.div(c, &g).expect("g is nonzero")).collect()
}

/// `v` with its first nonzero coordinate positive.
fn first_positive<Q: RationalField>(k: &Q, v: Vec<Q::Elem>) -> Vec<Q::Elem> {
    match v.iter().find(|c| !k.is_zero(c)) {
        Some(c) if k.sign(c) == Ordering::Less => v.iter().map(|c| k.neg(c)).collect(),
        _ => v,
    }
}

/// √n for a positive integer n as (a, r) with n = a²·r, the square
/// factors p² with p < [`TRIAL_PRIMES`] taken out (and r = 1 when n is a
/// square).
pub fn sqrt_int<Z: BigInteger>(n: &Z) -> (Z, Z) {
    let s = n.floor_sqrt();
    if &s.mul(&s) == n {
        return (s, Z::one());
    }
    let (mut a, mut r) = (Z::one(), n.clone());
    let mut p = 2u64;
    while p < TRIAL_PRIMES {
        let pz = Z::from_u64(p);
        let p2 = pz.mul(&pz);
        if p2 > r {
            break;
        }
        while r.divisible_by(&p2) {
            r = r.div_exact(&p2);
            a = a.mul(&pz);
        }
        p += if p == 2 { 1 } else { 2 };
    }
    let s = r.floor_sqrt();
    if s.mul(&s) == r {
        return (a.mul(&s), Z::one());
    }
    (a, r)
}

/// The single rotation of a component on a rational chart with one
/// quaternion variable (see the module documentation); `None` for any
/// other chart or a failed proof. `mechanism` gives the frames of the
/// independent check.
pub fn single_rotation<Q: RationalField>(
    mechanism: &Mechanism,
    proof: &ComponentProof<Q>,
) -> Result<Option<SingleRotation<Q>>> {
    let chart = &proof.chart;
    let r = &chart.ring;
    let k = r.coeff().clone();
    let nq = r.nvars() - chart.free.len();
    if !chart.ideal.is_empty() || chart.conic.is_some() || nq != 1 || !proof.holds() || proof.den.is_zero() {
        return Ok(None);
    }
    // The chart at q-variable 1 and s = 0, and s = e_j.
    let at = |s: Option<usize>| -> Vec<Q::Elem> {
        (0..r.nvars())
            .map(|i| if i < nq || s.is_some_and(|j| chart.free[j] == i) { k.one() } else { k.zero() })
            .collect()
    };
    let base = at(None);
    let q: Vec<Q::Elem> = chart.q.iter().map(|p| r.eval(p, &base)).collect::<Result<_>>()?;
    let mut q = primitive(&k, &q);
    if k.sign(&q[0]) == Ordering::Less || (k.is_zero(&q[0]) && first_positive(&k, q[1..].to_vec()) != q[1..]) {
        q = q.iter().map(|c| k.neg(c)).collect();
    }
    let b_at = |pt: &[Q::Elem]| -> Result<Vec<Q::Elem>> {
        let d = r.eval(&proof.den, pt)?;
        proof.num.iter().map(|p| k.div(&r.eval(p, pt)?, &d)).collect()
    };
    let point = b_at(&base)?;
    let mut span = Vec::new();
    for j in 0..chart.free.len() {
        let b = b_at(&at(Some(j)))?;
        let d: Vec<Q::Elem> = (0..3).map(|i| k.sub(&b[i], &point[i])).collect();
        span.push(first_positive(&k, primitive(&k, &d)));
    }
    let sq = |c: &Q::Elem| k.mul(c, c);
    let (w2, v2) = (sq(&q[0]), k.add(&k.add(&sq(&q[1]), &sq(&q[2])), &sq(&q[3])));
    let cos = k.div(&k.sub(&w2, &v2), &k.add(&w2, &v2))?;
    let tan_half = if k.is_zero(&q[0]) {
        None
    } else {
        let n = k.to_int(&v2).expect("an integer quaternion");
        let (a, root) = sqrt_int(&n);
        let (a, c) = (k.from_int(&a), q[0].clone());
        let g = k.gcd_int(&a, &c);
        Some((k.div(&a, &g)?, k.from_int(&root), k.div(&c, &g)?))
    };
    let degrees = format!("{:.6}", 2.0 * k.to_f64(&v2).sqrt().atan2(k.to_f64(&q[0])).to_degrees());
    let axis = primitive(&k, &q[1..]);
    let holds = check(mechanism, &k, &q, &point, &span)?;
    Ok(Some(SingleRotation {
        coeff: k.clone(),
        quaternion: [q[0].clone(), q[1].clone(), q[2].clone(), q[3].clone()],
        axis: [axis[0].clone(), axis[1].clone(), axis[2].clone()],
        cos,
        tan_half,
        degrees,
        point: [point[0].clone(), point[1].clone(), point[2].clone()],
        span: span.into_iter().map(|d| [d[0].clone(), d[1].clone(), d[2].clone()]).collect(),
        holds,
    }))
}

/// The check of a single rotation: with b = `point` + Σ t_j·`span`_j in
/// Q[t1, …] and the constant quaternion `q`, whether all twelve residual
/// numerators of [`frame_residuals`] on the frames of `mechanism` are the
/// zero polynomial (what [`SingleRotation::holds`] records; for the
/// negative controls).
pub fn check<Q: RationalField, V: AsRef<[Q::Elem]>>(
    mechanism: &Mechanism,
    k: &Q,
    q: &[Q::Elem],
    point: &[Q::Elem],
    span: &[V],
) -> Result<bool> {
    let names: Vec<String> = (1..=span.len().max(1)).map(|i| format!("t{i}")).collect();
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(k.clone(), &refs, Order::Grevlex)?;
    let num: Vec3<Q::Elem> = std::array::from_fn(|i| {
        span.iter().enumerate().fold(ring.constant(point[i].clone()), |acc, (j, d)| {
            ring.add(&acc, &ring.scale(&ring.gen(j), &d.as_ref()[i]))
        })
    });
    let qc: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.constant(q[i].clone()));
    let frames = Frames::of_mechanism(&ring, mechanism);
    Ok(frame_residuals(&ring, &frames, &qc, &num, &ring.one()).iter().all(|(_, p)| p.is_zero()))
}
