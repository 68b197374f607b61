//! Chen's closed-form motions as exact rational families, and their proofs:
//! the motion Q'i = R·Qi + b substituted into all twelve derived
//! conditions, denominators cleared (R = M/n2, b = B/D), every residual
//! numerator checked to be the zero polynomial.
//!
//! Families (quaternion (w, x, y, z), Section 4.4): type I in the xy plane
//! is z = 0 with (w, x, y) free; type 1 has one nonzero vector component
//! (axis along a cube axis); type 2 has |x| = |y| (face diagonal); type 3 is
//! (1, s·e) with e ∈ {±1}³ and tan(θ/2) = √3·s. Canonical form: a
//! [`Motion`] holds M, n2, B and D as polynomials of its parameter ring.

use super::constraints::{residuals, ConstraintSystem};
use super::frames::{vertex, Frame};
use super::labels::{Axis, Plane};
use super::rotation::{int_matrix, t_matrix, Rotation};
use super::translation::{self, Translation};
use super::{add3, identity, mat_mul, mat_vec, scale3, transpose, Identity, Vec3};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::poly::{Order, Poly, PolyRing};

/// The classification of Section 4.4.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MotionKind {
    /// Two degrees of freedom: axis in a principal plane.
    TypeI,
    /// Axis perpendicular to a cube face (along a cube axis).
    Type1,
    /// Axis parallel to a face diagonal.
    Type2,
    /// Axis parallel to a body diagonal.
    Type3,
}

impl MotionKind {
    /// The short name used in JSON and graph labels: `typeI`, `type1`,
    /// `type2`, `type3` (also its `Serialize` form).
    pub fn name(self) -> &'static str {
        match self {
            MotionKind::TypeI => "typeI",
            MotionKind::Type1 => "type1",
            MotionKind::Type2 => "type2",
            MotionKind::Type3 => "type3",
        }
    }
}

impl MotionKind {
    /// The paper's name, `type I`, `type 1`, `type 2`, `type 3` (also its
    /// `Display`; `tetrapair limit` and `pose` print and serialize it).
    pub fn paper_name(self) -> &'static str {
        match self {
            MotionKind::TypeI => "type I",
            MotionKind::Type1 => "type 1",
            MotionKind::Type2 => "type 2",
            MotionKind::Type3 => "type 3",
        }
    }
}

impl std::fmt::Display for MotionKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.paper_name())
    }
}

/// Serialize a [`MotionKind`] by its paper name (`serialize_with`).
pub fn serialize_paper_name<S: serde::Serializer>(k: &MotionKind, s: S) -> std::result::Result<S::Ok, S::Error> {
    s.collect_str(k)
}

impl serde::Serialize for MotionKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// A rigid motion q' = (M/n2)·q + B/D of the frame Q, over a parameter ring.
#[derive(Clone, Debug)]
pub struct Motion<Q: RationalField> {
    /// A name such as `type I xy` or `type 3 e=(1,1,-1)`.
    pub name: String,
    /// The classification.
    pub kind: MotionKind,
    /// The parameter ring (for example Q[w, x, y]).
    pub ring: PolyRing<Q>,
    /// The quaternion, when the rotation was built from one.
    pub quaternion: Option<[Poly<Q::Elem>; 4]>,
    /// R = M/n2.
    pub rotation: Rotation<Q::Elem>,
    /// The translation numerators B.
    pub b_num: Vec3<Q::Elem>,
    /// The translation denominator D (nonzero).
    pub b_den: Poly<Q::Elem>,
    /// The frame scale (both frames and b scaled by it), for claim C12.
    pub scale: Option<Poly<Q::Elem>>,
}

/// The twelve residuals of one motion.
#[derive(Clone, Debug)]
pub struct MotionProof<E> {
    /// The motion's name.
    pub motion: String,
    /// One identity per condition, in the order of the constraint system.
    pub checks: Vec<Identity<E>>,
    /// The denominator cleared (the common denominator of R and b).
    pub den: Poly<E>,
}

impl<E> MotionProof<E> {
    /// Whether all twelve residuals vanish identically.
    pub fn holds(&self) -> bool {
        self.checks.iter().all(|c| c.holds())
    }
    /// The failing checks.
    pub fn failures(&self) -> impl Iterator<Item = &Identity<E>> {
        self.checks.iter().filter(|c| !c.holds())
    }
}

impl<Q: RationalField> Motion<Q> {
    /// The moved vertices Q'i = Vi/den (i = 1..4) with one common
    /// denominator: den = D when n2 divides D, else n2·D.
    pub fn moved(&self) -> ([Vec3<Q::Elem>; 4], Poly<Q::Elem>) {
        let r = &self.ring;
        let (mfac, bfac, den) = match r.exact_div(&self.b_den, &self.rotation.n2) {
            Some(q) => (q, r.one(), self.b_den.clone()),
            None => (self.b_den.clone(), self.rotation.n2.clone(), r.mul(&self.rotation.n2, &self.b_den)),
        };
        let b = scale3(r, &bfac, &self.b_num);
        let b = match &self.scale {
            Some(s) => scale3(r, s, &b),
            None => b,
        };
        let pts = std::array::from_fn(|i| {
            let v = vertex(Frame::Q, i + 1);
            let mut q: Vec3<Q::Elem> = std::array::from_fn(|c| r.int(v[c]));
            if let Some(s) = &self.scale {
                q = scale3(r, s, &q);
            }
            let mq = mat_vec(r, &self.rotation.m, &q);
            add3(r, &scale3(r, &mfac, &mq), &b)
        });
        (pts, den)
    }

    /// The same rotation with another translation (for variants).
    pub fn with_translation(&self, name: impl Into<String>, b_num: Vec3<Q::Elem>, b_den: Poly<Q::Elem>) -> Self {
        Motion { name: name.into(), b_num, b_den, ..self.clone() }
    }
}

/// Substitute the motion into all twelve conditions (claims C10, C11).
pub fn prove<Q: RationalField>(sys: &ConstraintSystem<Q>, motion: &Motion<Q>) -> Result<MotionProof<Q::Elem>> {
    let (pts, den) = motion.moved();
    let res = residuals(sys, &motion.ring, &pts, &den, motion.scale.as_ref())?;
    let checks = sys.all().zip(res).map(|(c, r)| identity(&motion.ring, c.name.clone(), r, &den)).collect();
    Ok(MotionProof { motion: motion.name.clone(), checks, den })
}

/// A parameter ring for a family, with grevlex order.
pub fn param_ring<Q: RationalField>(coeff: Q, vars: &[&str]) -> Result<PolyRing<Q>> {
    PolyRing::new(coeff, vars, Order::Grevlex)
}

/// Build a motion from a quaternion, its translation derived from the
/// coplanarity conditions ([`translation::derive`]).
pub fn from_quaternion<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    name: impl Into<String>,
    kind: MotionKind,
    ring: PolyRing<Q>,
    q: [Poly<Q::Elem>; 4],
) -> Result<(Motion<Q>, Translation<Q::Elem>)> {
    let rot = sys.mechanism.rotation_model().rotation(&ring, &q);
    let t = translation::derive(sys, &ring, &rot, None)?;
    let m = Motion {
        name: name.into(),
        kind,
        ring,
        quaternion: Some(q),
        rotation: rot,
        b_num: t.num.clone(),
        b_den: t.den.clone(),
        scale: None,
    };
    Ok((m, t))
}

/// The principal planes ij(k) of Section 4.5, in the order xy, yz, zx.
pub const PLANES: [Plane; 3] = Plane::ALL;

/// The quaternion vector part in plane ij with parameters (a, b): the
/// components i and j carry a and b, component k is zero.
fn plane_vector<E: Clone>(plane: Plane, zero: &Poly<E>, a: &Poly<E>, b: &Poly<E>) -> [Poly<E>; 3] {
    let (i, j) = plane.axes();
    let mut v = [zero.clone(), zero.clone(), zero.clone()];
    v[i.index()] = a.clone();
    v[j.index()] = b.clone();
    v
}

/// Type I in plane ij ∈ {xy, yz, zx}: quaternion (w, v) with v_i = x,
/// v_j = y, v_k = 0, parameters (w, x, y).
pub fn type_i<Q: RationalField>(sys: &ConstraintSystem<Q>, plane: Plane) -> Result<(Motion<Q>, Translation<Q::Elem>)> {
    let ring = param_ring(sys.ring.coeff().clone(), &["w", "x", "y"])?;
    let v = plane_vector(plane, &ring.zero(), &ring.gen(1), &ring.gen(2));
    let q = [ring.gen(0), v[0].clone(), v[1].clone(), v[2].clone()];
    from_quaternion(sys, format!("type I {plane}"), MotionKind::TypeI, ring, q)
}

/// Type 1 about the cube axis `axis`: quaternion (w, t·e_axis).
pub fn type_1<Q: RationalField>(sys: &ConstraintSystem<Q>, axis: Axis) -> Result<(Motion<Q>, Translation<Q::Elem>)> {
    let ring = param_ring(sys.ring.coeff().clone(), &["w", "t"])?;
    let mut q = [ring.gen(0), ring.zero(), ring.zero(), ring.zero()];
    q[axis.index() + 1] = ring.gen(1);
    from_quaternion(sys, format!("type 1 axis {axis}"), MotionKind::Type1, ring, q)
}

/// Type 2 in plane ij about (e_i ± e_j)/√2: quaternion (w, t, ±t) in the
/// plane's components.
pub fn type_2<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    plane: Plane,
    sign: i64,
) -> Result<(Motion<Q>, Translation<Q::Elem>)> {
    let ring = param_ring(sys.ring.coeff().clone(), &["w", "t"])?;
    let t = ring.gen(1);
    let st = ring.scale(&t, &ring.coeff().from_i64(sign));
    let v = plane_vector(plane, &ring.zero(), &t, &st);
    let q = [ring.gen(0), v[0].clone(), v[1].clone(), v[2].clone()];
    let sgn = if sign > 0 { "+" } else { "-" };
    from_quaternion(sys, format!("type 2 {plane} {sgn}"), MotionKind::Type2, ring, q)
}

/// The eight body diagonals e ∈ {±1}³, in a fixed order.
pub fn body_diagonals() -> Vec<[i64; 3]> {
    let mut out = Vec::new();
    for a in [1, -1] {
        for b in [1, -1] {
            for c in [1, -1] {
                out.push([a, b, c]);
            }
        }
    }
    out
}

/// Type 3 about e/√3: quaternion (1, s·e), parameter s (tan(θ/2) = √3·s).
pub fn type_3<Q: RationalField>(sys: &ConstraintSystem<Q>, e: [i64; 3]) -> Result<(Motion<Q>, Translation<Q::Elem>)> {
    let ring = param_ring(sys.ring.coeff().clone(), &["s"])?;
    let s = ring.gen(0);
    let k = ring.coeff();
    let q = [
        ring.one(),
        ring.scale(&s, &k.from_i64(e[0])),
        ring.scale(&s, &k.from_i64(e[1])),
        ring.scale(&s, &k.from_i64(e[2])),
    ];
    from_quaternion(sys, format!("type 3 e=({},{},{})", e[0], e[1], e[2]), MotionKind::Type3, ring, q)
}

/// Eqs. (7)–(9): the motion q ↦ T_k (R T_kᵀ q + b), i.e. rotation
/// T_k R T_kᵀ and translation T_k b.
pub fn conjugate<Q: RationalField>(motion: &Motion<Q>, k: usize) -> Motion<Q> {
    let r = &motion.ring;
    let t = int_matrix(r, &t_matrix(k));
    let m = mat_mul(r, &mat_mul(r, &t, &motion.rotation.m), &transpose(&t));
    Motion {
        name: format!("T{k}({})", motion.name),
        quaternion: None,
        rotation: Rotation { m, n2: motion.rotation.n2.clone() },
        b_num: mat_vec(r, &t, &motion.b_num),
        ..motion.clone()
    }
}

/// The axis direction of a rotation, from the antisymmetric part of M:
/// (M32 − M23, M13 − M31, M21 − M12) = 4w·v for a quaternion matrix.
pub fn axis_of<Q: RationalField>(ring: &PolyRing<Q>, rot: &Rotation<Q::Elem>) -> Vec3<Q::Elem> {
    let m = &rot.m;
    [ring.sub(&m[2][1], &m[1][2]), ring.sub(&m[0][2], &m[2][0]), ring.sub(&m[1][0], &m[0][1])]
}

/// The principal plane containing the axis of the rotation for all
/// parameters: the one whose normal component of the axis vanishes
/// identically, if exactly one does.
pub fn plane_of<Q: RationalField>(ring: &PolyRing<Q>, rot: &Rotation<Q::Elem>) -> Option<Plane> {
    let a = axis_of(ring, rot);
    let zero: Vec<usize> = (0..3).filter(|&i| a[i].is_zero()).collect();
    match zero.as_slice() {
        [k] => Some(Plane::with_normal(Axis::from_index(*k))),
        _ => None,
    }
}
