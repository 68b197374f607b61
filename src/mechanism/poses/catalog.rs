//! The catalog of singular poses, built from the paper's definitions
//! (Section 3): BP; CBP = type 1 by 180° from BP; CP = type 1 by ±90°
//! about each cube axis, from BP and from each CBP; TV = type 2 to
//! tan θ = √2 (quaternion (2, (√3 − 1)·v), v a face diagonal), from BP and
//! from each CBP; TF = type 3 to ±60° (s = 1/3), from BP and from each CBP;
//! RBP = type 3 continued to 2π/3 (s = 1).
//!
//! A pose reached "from CBP c" has the total rotation q_motion ⊗ q_CBP(c)
//! and the translation solved from the coplanarity conditions; a pose from
//! BP uses the derived closed-form translation, cross-checked against the
//! solved one. Canonical order: the order of construction below; a
//! candidate whose labelled vertices equal an earlier one is a duplicate.

use super::geometry::{quat_mul, solve_translation, Analysis, Point};
use super::{BSource, Pose, PoseClass};
use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, RationalField, Ring};
use crate::mechanism::constraints::ConstraintSystem;
use crate::mechanism::labels::{Axis, Origin, OriginKind, PoseId, Target, Turn};
use crate::mechanism::rotation::RotationModel;

/// The twelve face-diagonal directions (one zero component, the others
/// ±1), in a fixed order: plane xy, yz, zx; signs (+,+), (+,−), (−,+), (−,−).
pub fn face_diagonals() -> Vec<[i64; 3]> {
    let mut out = Vec::new();
    for (i, j) in [(0, 1), (1, 2), (2, 0)] {
        for (a, b) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let mut v = [0; 3];
            v[i] = a;
            v[j] = b;
            out.push(v);
        }
    }
    out
}

/// The eight body-diagonal directions e ∈ {±1}³ (the order of
/// [`crate::mechanism::motions::body_diagonals`]).
pub fn body_diagonals() -> Vec<[i64; 3]> {
    crate::mechanism::motions::body_diagonals()
}

/// `(a,b,c)` as text.
pub fn vec_name(v: &[i64; 3]) -> String {
    format!("({},{},{})", v[0], v[1], v[2])
}

/// The quaternion (w, t·v) with integer v.
fn quat<Q: RationalField>(f: &Biquad<Q>, w: Elem<Q>, t: &Elem<Q>, v: [i64; 3]) -> [Elem<Q>; 4] {
    let k = f.k();
    let [a, b, c] = v.map(|x| k.mul(t, &f.int(x)));
    [w, a, b, c]
}

/// The half-turn about cube axis `c`: quaternion e_c, w = 0 (claim C14).
pub fn q_cbp<Q: RationalField>(f: &Biquad<Q>, c: Axis) -> [Elem<Q>; 4] {
    quat(f, f.int(0), &f.int(1), c.unit())
}

/// Type 1 about cube axis `c` by the angle with tan(θ/2) = `t`: (1, t·e_c).
pub fn q_type1<Q: RationalField>(f: &Biquad<Q>, c: Axis, t: &Elem<Q>) -> [Elem<Q>; 4] {
    quat(f, f.int(1), t, c.unit())
}

/// The type 2 endpoint scale: with q = (2, λ(√3 − 1)·v), v a face
/// diagonal (|v| = √2), tan(θ/2) = λ(√3 − 1)/√2; at λ = 1,
/// tan²(θ/2) = 2 − √3 and tan θ = √2 (claim C15).
pub fn tv_scale<Q: RationalField>(f: &Biquad<Q>) -> Elem<Q> {
    let k = f.k();
    k.sub(&f.sqrt_int(3).expect("sqrt(3) is in the catalog field"), &f.int(1))
}

/// Type 2 about the face diagonal `v` at `lambda` times the TV parameter.
pub fn q_type2<Q: RationalField>(f: &Biquad<Q>, v: [i64; 3], lambda: &Elem<Q>) -> [Elem<Q>; 4] {
    let t = f.k().mul(lambda, &tv_scale(f));
    quat(f, f.int(2), &t, v)
}

/// Type 3 about e/√3: (1, s·e), tan(θ/2) = √3·s; s = 1/3 is 60°, s = 1 is 120°.
pub fn q_type3<Q: RationalField>(f: &Biquad<Q>, e: [i64; 3], s: &Elem<Q>) -> [Elem<Q>; 4] {
    quat(f, f.int(1), s, e)
}

/// The derived type I translation in the xy plane, q = (w, x, y, 0):
/// b = (−4xy², 4x²y, −4wxy)/(w·n2), and its images in the planes yz and zx
/// under the cyclic symmetry S(x, y, z) = (z, x, y) of the labelled frames
/// (S maps P1 → P2 → P3 → P1 and the edge pairing to itself). A quaternion
/// with two zero vector components (type 1) gets b = 0. Errors: w = 0, or
/// no zero vector component ([`Error::Unsupported`]).
pub fn type_i_b<Q: RationalField>(f: &Biquad<Q>, q: &[Elem<Q>; 4]) -> Result<Point<Q>> {
    let k = f.k();
    let zeros: Vec<usize> = (1..4).filter(|&i| k.is_zero(&q[i])).collect();
    if zeros.len() >= 2 {
        return Ok(std::array::from_fn(|_| k.zero()));
    }
    let (x, y, shift) = match zeros.as_slice() {
        [3] => (&q[1], &q[2], 0),
        [1] => (&q[2], &q[3], 1),
        [2] => (&q[3], &q[1], 2),
        _ => {
            return Err(Error::Unsupported { what: "the type I closed form needs an axis in a principal plane".into() })
        }
    };
    let w = &q[0];
    let n2 = k.add(&k.mul(w, w), &k.add(&k.mul(x, x), &k.mul(y, y)));
    let den = k.inv(&k.mul(w, &n2))?;
    let four = f.int(4);
    let xy = k.mul(x, y);
    let bxy = [
        k.neg(&k.mul(&k.mul(&four, &k.mul(&xy, y)), &den)),
        k.mul(&k.mul(&four, &k.mul(&xy, x)), &den),
        k.neg(&k.mul(&k.mul(&four, &k.mul(&xy, w)), &den)),
    ];
    Ok(match shift {
        0 => bxy,
        // S(p1, p2, p3) = (p3, p1, p2); S²(p1, p2, p3) = (p2, p3, p1).
        1 => [bxy[2].clone(), bxy[0].clone(), bxy[1].clone()],
        _ => [bxy[1].clone(), bxy[2].clone(), bxy[0].clone()],
    })
}

/// The derived type 3 translation b = 4s²/(3s² − 1)·(ey ez, ez ex, ex ey).
/// Errors: [`Error::DivisionByZero`] at the pole 3s² = 1 (θ = π/2).
pub fn type_3_b<Q: RationalField>(f: &Biquad<Q>, e: [i64; 3], s: &Elem<Q>) -> Result<Point<Q>> {
    let k = f.k();
    let s2 = k.mul(s, s);
    let c = k.div(&k.mul(&f.int(4), &s2), &k.sub(&k.mul(&f.int(3), &s2), &f.int(1)))?;
    Ok([e[1] * e[2], e[2] * e[0], e[0] * e[1]].map(|p| k.mul(&c, &f.int(p))))
}

/// One catalog entry: the pose, its analysis, and bookkeeping.
#[derive(Clone, Debug)]
pub struct Entry<Q: RationalField> {
    /// The pose.
    pub pose: Pose<Q>,
    /// Its exact analysis.
    pub analysis: Analysis<Elem<Q>>,
    /// For a closed-form b: how the translation solved from the
    /// coplanarity conditions compares (`None` for a solved b).
    pub closed_form_check: Option<BCheck>,
    /// The index of an earlier entry with the same labelled vertices.
    pub duplicate_of: Option<usize>,
}

/// The closed-form translation against the solved one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BCheck {
    /// The six coplanarity conditions determine b, and it is the closed form.
    Agrees,
    /// They determine another b (the closed form is wrong here).
    Differs,
    /// They have no solution for this rotation.
    Inconsistent,
    /// They do not determine b (rank below 3): a singular pose.
    Undetermined,
}

impl<Q: RationalField> Entry<Q> {
    /// The class as found: a CP candidate needs four coincident vertex
    /// pairs, a TV one, a TF three; one that lacks them is
    /// [`PoseClass::General`]. BP, CBP and RBP are defined by their motion.
    pub fn singular_class(&self) -> PoseClass {
        let n = self.analysis.coincident.len();
        match self.pose.class {
            PoseClass::Cp if n != 4 => PoseClass::General,
            PoseClass::Tv if n != 1 => PoseClass::General,
            PoseClass::Tf if n != 3 => PoseClass::General,
            c => c,
        }
    }
}

/// A candidate that is no pose of the mechanism.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rejected {
    /// The candidate.
    pub name: PoseId,
    /// The class it was a candidate for.
    pub class: PoseClass,
    /// Why: `inconsistent` (no translation satisfies the six coplanarity
    /// conditions) or `undetermined` (the translation is not unique).
    pub reason: &'static str,
}

/// The catalog.
#[derive(Clone, Debug)]
pub struct Catalog<Q: RationalField> {
    /// The field, Q(√2, √3).
    pub field: Biquad<Q>,
    /// Every candidate that is a pose, in construction order (duplicates marked).
    pub entries: Vec<Entry<Q>>,
    /// Candidates that are not poses.
    pub rejected: Vec<Rejected>,
    /// The rotation model the poses were built with.
    pub model: RotationModel,
}

impl<Q: RationalField> Catalog<Q> {
    /// The distinct entries (no duplicates), in order.
    pub fn distinct(&self) -> impl Iterator<Item = &Entry<Q>> {
        self.entries.iter().filter(|e| e.duplicate_of.is_none())
    }
    /// The number of distinct poses of `class` reached from an origin of
    /// kind `origin` (BP, any CBP, or `None` for any), counting a pose once
    /// even when reached several ways.
    pub fn count(&self, class: PoseClass, origin: Option<OriginKind>) -> usize {
        let mut seen: Vec<usize> = Vec::new();
        for (i, e) in self.entries.iter().enumerate() {
            let from = e.pose.origin.kind();
            if e.pose.class != class || origin.is_some_and(|o| o != from) {
                continue;
            }
            let root = e.duplicate_of.unwrap_or(i);
            if !seen.contains(&root) {
                seen.push(root);
            }
        }
        seen.len()
    }
    /// The number of distinct poses of `class` reached both from BP and from a CBP.
    pub fn count_shared(&self, class: PoseClass) -> usize {
        self.count(class, Some(OriginKind::Bp)) + self.count(class, Some(OriginKind::Cbp)) - self.count(class, None)
    }
    /// The entry of the pose `id`.
    pub fn get(&self, id: &PoseId) -> Option<&Entry<Q>> {
        self.entries.iter().find(|e| e.pose.name == *id)
    }
    /// The entries of one class, duplicates included.
    pub fn of_class(&self, class: PoseClass) -> impl Iterator<Item = &Entry<Q>> {
        self.entries.iter().filter(move |e| e.pose.class == class)
    }
}

/// A candidate: name, class, origin, quaternion of the motion (applied
/// after the origin's rotation), closed-form b (for origin BP).
struct Candidate<Q: RationalField> {
    name: Target,
    class: PoseClass,
    motion: [Elem<Q>; 4],
    closed_b: Option<Point<Q>>,
}

/// The motions of one origin, by class.
fn motions<Q: RationalField>(f: &Biquad<Q>, from_bp: bool) -> Result<Vec<Candidate<Q>>> {
    let mut out = Vec::new();
    let one = f.int(1);
    for ax in Axis::ALL {
        for turn in Turn::ALL {
            let q = q_type1(f, ax, &f.int(turn.sign()));
            let b = if from_bp { Some(type_i_b(f, &q)?) } else { None };
            out.push(Candidate { name: Target::Cp(ax, turn), class: PoseClass::Cp, motion: q, closed_b: b });
        }
    }
    for v in face_diagonals() {
        let q = q_type2(f, v, &one);
        let b = if from_bp { Some(type_i_b(f, &q)?) } else { None };
        out.push(Candidate { name: Target::Tv(v), class: PoseClass::Tv, motion: q, closed_b: b });
    }
    let third = f.ratio(1, 3);
    for e in body_diagonals() {
        let q = q_type3(f, e, &third);
        let b = if from_bp { Some(type_3_b(f, e, &third)?) } else { None };
        out.push(Candidate { name: Target::Tf(e), class: PoseClass::Tf, motion: q, closed_b: b });
    }
    if from_bp {
        for e in body_diagonals() {
            let q = q_type3(f, e, &one);
            let b = Some(type_3_b(f, e, &one)?);
            out.push(Candidate { name: Target::Rbp(e), class: PoseClass::Rbp, motion: q, closed_b: b });
        }
    }
    Ok(out)
}

/// Build the catalog over Q(√2, √3) on the rational backend `q`.
pub fn catalog<Q: RationalField>(q: Q) -> Result<Catalog<Q>> {
    catalog_in(q, RotationModel::EULER_RODRIGUES)
}

/// Build the catalog of the cube whose rotations follow `model` (a faulty
/// model only in the mutation tests: its candidates may then fail the
/// constraints, lose their coincidences or admit no translation, which the
/// families report as failed obligations).
pub fn catalog_in<Q: RationalField>(q: Q, model: RotationModel) -> Result<Catalog<Q>> {
    let f = Biquad::standard(q.clone())?;
    let sys = crate::mechanism::constraints::derive_for(
        &crate::mechanism::linkage::Mechanism::cube().with_rotation(model),
        q,
    )?;
    let k = f.k().clone();
    let zero: Point<Q> = std::array::from_fn(|_| k.zero());
    let mut cat = Catalog { field: f.clone(), entries: Vec::new(), rejected: Vec::new(), model };
    let identity = [f.int(1), k.zero(), k.zero(), k.zero()];
    push(
        &mut cat,
        &sys,
        Pose::new_in(model, &f, PoseId::BP, PoseClass::Bp, Origin::Bp, identity, zero.clone(), BSource::ClosedForm)?,
    )?;
    for ax in Axis::ALL {
        let q = q_cbp(&f, ax);
        let name = PoseId::from_bp(Target::Cbp(ax));
        push(
            &mut cat,
            &sys,
            Pose::new_in(model, &f, name, PoseClass::Cbp, Origin::Bp, q, zero.clone(), BSource::ClosedForm)?,
        )?;
    }
    for cand in motions(&f, true)? {
        let b = cand.closed_b.clone().expect("closed form from BP");
        push(
            &mut cat,
            &sys,
            Pose::new_in(
                model,
                &f,
                PoseId::from_bp(cand.name),
                cand.class,
                Origin::Bp,
                cand.motion,
                b,
                BSource::ClosedForm,
            )?,
        )?;
    }
    for ax in Axis::ALL {
        let origin = Origin::Cbp(ax);
        for cand in motions(&f, false)? {
            let q = quat_mul(&k, &cand.motion, &q_cbp(&f, ax));
            let name = PoseId::new(cand.name, origin);
            let rot = super::geometry::rotation_matrix_in(model, &f, &q)?;
            match solve_translation(&f, &rot) {
                Ok(Some(b)) => push(
                    &mut cat,
                    &sys,
                    Pose::new_in(model, &f, name.clone(), cand.class, origin, q, b, BSource::Solved)?,
                )?,
                Ok(None) => cat.rejected.push(Rejected { name, class: cand.class, reason: "inconsistent" }),
                Err(Error::SingularSystem { .. }) => {
                    cat.rejected.push(Rejected { name, class: cand.class, reason: "undetermined" })
                }
                Err(e) => return Err(e),
            }
        }
    }
    Ok(cat)
}

/// The catalog of the paper's cube over malachite rationals, built once per
/// process and shared (see [`cube_catalog_in`]).
pub fn cube_catalog() -> Result<&'static Catalog<crate::field::QMal>> {
    cube_catalog_in(crate::field::QMal)
}

/// The catalog of the paper's cube with coefficients in `q`, built once per
/// process and per backend and shared (the singular-poses, topology and
/// convexity families and the topology figure all read it; issue #13 goal
/// 5). One cache entry per rational-field type, so the num backend never
/// reads a catalog computed with malachite. An error is returned, not
/// cached: a later call tries again.
pub fn cube_catalog_in<Q: RationalField + 'static>(q: Q) -> Result<&'static Catalog<Q>> {
    cube_catalog_model(q, RotationModel::EULER_RODRIGUES)
}

/// The catalog of the cube under the rotation model `model`, built once
/// per process, backend and model and shared (as [`cube_catalog_in`]; a
/// faulty model, in the mutation tests, never reads the paper's catalog).
pub fn cube_catalog_model<Q: RationalField + 'static>(q: Q, model: RotationModel) -> Result<&'static Catalog<Q>> {
    use std::any::{Any, TypeId};
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    type Cache = Mutex<HashMap<(TypeId, RotationModel), &'static (dyn Any + Send + Sync)>>;
    static CUBES: OnceLock<Cache> = OnceLock::new();
    let cache = CUBES.get_or_init(|| Mutex::new(HashMap::new()));
    let cached = |c: &Cache| {
        let map = c.lock().unwrap_or_else(|p| p.into_inner());
        map.get(&(TypeId::of::<Q>(), model)).map(|a| a.downcast_ref::<Catalog<Q>>().expect("keyed by its type"))
    };
    if let Some(c) = cached(cache) {
        return Ok(c);
    }
    // Built outside the lock (it takes a while); a racing builder's copy
    // is kept only if none was stored meanwhile.
    let built: &'static Catalog<Q> = Box::leak(Box::new(catalog_in(q, model)?));
    let mut map = cache.lock().unwrap_or_else(|p| p.into_inner());
    let entry = *map.entry((TypeId::of::<Q>(), model)).or_insert(built);
    Ok(entry.downcast_ref::<Catalog<Q>>().expect("keyed by its type"))
}

/// Analyse a pose and append it (marking duplicates).
fn push<Q: RationalField>(cat: &mut Catalog<Q>, sys: &ConstraintSystem<Q>, pose: Pose<Q>) -> Result<()> {
    let f = &cat.field;
    let analysis = pose.analyse(f, sys);
    let closed_form_check = match pose.b_source {
        BSource::ClosedForm => Some(match solve_translation(f, &pose.rotation) {
            Ok(Some(b)) if b == pose.b => BCheck::Agrees,
            Ok(Some(_)) => BCheck::Differs,
            Ok(None) => BCheck::Inconsistent,
            Err(Error::SingularSystem { .. }) => BCheck::Undetermined,
            Err(e) => return Err(e),
        }),
        BSource::Solved => None,
    };
    let duplicate_of = cat.entries.iter().position(|e| e.duplicate_of.is_none() && e.pose.vertices == pose.vertices);
    cat.entries.push(Entry { pose, analysis, closed_form_check, duplicate_of });
    Ok(())
}
