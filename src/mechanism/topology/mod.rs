//! The topology of the singular poses (issue #6 §3): a graph whose nodes
//! are the distinct poses of the exact catalog ([`crate::mechanism::poses`])
//! and whose edges are the one-degree-of-freedom motions between them,
//! each edge checked exactly — the closed-form motion family evaluated at
//! the edge's parameter in K = Q(√2, √3) has the target pose's labelled
//! vertices — and ([`full`]) the complete real type 1, 2 and 3 motions of
//! the line model, all angles, with their poles and real branches.
//!
//! Edges (Section 3): type 1 about a cube axis from BP to CP at ±90° and on
//! to the CBP at 180°; type 2 about a face diagonal from BP to TV (tan θ =
//! √2); type 3 about a body diagonal from BP to TF at 60° and on to RBP at
//! 120°; from each CBP the type 2 motions (type 1 about the CBP's own axis
//! is the same circle as from BP; type 1 about another axis and type 3
//! admit no translation there, see [`Graph::absent`]).
//!
//! Canonical form: nodes in catalog order; edges in the construction order
//! above; a motion's parameter point as canonical text of K; angles in
//! degrees as `f64` for display only (they decide nothing).

pub mod eval;
pub mod full;

use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, RationalField, Ring};
use crate::mechanism::constraints::ConstraintSystem;
use crate::mechanism::labels::{Axis, Plane, PoseId, Target, Turn};
use crate::mechanism::motions::{self, Motion, MotionKind};
use crate::mechanism::poses::catalog::{self, face_diagonals, vec_name, Catalog, Entry};
use crate::mechanism::poses::geometry::quat_mul;
use crate::mechanism::poses::geometry::Point;
use crate::mechanism::poses::PoseClass;
use crate::poly::Poly;
use serde::{Serialize, Serializer};

pub use crate::mechanism::labels::Origin;

/// A one-parameter closed-form motion: Q' = R(q)Q + b with q = (w, t·a)
/// (type 1, 2) or q = (1, s·a) (type 3), applied after the origin's
/// rotation, and b the derived translation.
#[derive(Clone, Debug)]
pub struct MotionFamily<Q: RationalField> {
    /// Type 1, 2 or 3.
    pub kind: MotionKind,
    /// The integer axis direction a (cube axis, face or body diagonal).
    pub axis: [i64; 3],
    /// BP or a CBP.
    pub origin: Origin,
    /// The family (parameters (w, t), or (s) for type 3 from BP).
    pub motion: Motion<Q>,
}

/// What an edge of the graph moves by: a closed-form rotation family of
/// one type, or a pure translation of a CBP. Its text (`Display` and
/// `Serialize`) is `type1`, `type2`, `type3` or `translation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum EdgeMotion {
    /// A closed-form motion family of this type.
    Rotation(MotionKind),
    /// A pure translation (at a CBP four paired edges are parallel).
    Translation,
}

impl EdgeMotion {
    /// The short name (`type2`, `translation`).
    pub fn name(self) -> &'static str {
        match self {
            EdgeMotion::Rotation(k) => k.name(),
            EdgeMotion::Translation => "translation",
        }
    }
}

impl std::fmt::Display for EdgeMotion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for EdgeMotion {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// The name of a catalog pose as a node of the graph (issue #11 §3 item
/// 11): the catalog name when the pose is of the class it was a candidate
/// for; otherwise the motion that reaches it, its axis and origin
/// (`type2 (1,1,0) @CBP x` for the pose at the TV angle tan θ = √2 of the
/// type 2 motion from CBP x, which has no vertex coincidence and so is no
/// TV, claim C15).
pub fn node_name<Q: RationalField>(e: &Entry<Q>) -> String {
    let found = e.singular_class();
    let motion = match e.pose.class {
        PoseClass::Cp => MotionKind::Type1,
        PoseClass::Tv => MotionKind::Type2,
        PoseClass::Tf => MotionKind::Type3,
        _ => return e.pose.name.to_string(),
    };
    if found == e.pose.class {
        return e.pose.name.to_string();
    }
    e.pose.name.reached_by(motion.name())
}

impl<Q: RationalField> MotionFamily<Q> {
    /// Type 1 about cube axis `c` from BP (the family of
    /// [`motions::type_1`], b = 0).
    pub fn type_1(sys: &ConstraintSystem<Q>, c: Axis) -> Result<Self> {
        let axis = c.unit();
        Ok(MotionFamily { kind: MotionKind::Type1, axis, origin: Origin::Bp, motion: motions::type_1(sys, c)?.0 })
    }
    /// Type 2 about the face diagonal `v` from BP: the family of
    /// [`motions::type_2`] in v's plane, whose parameter direction is v
    /// up to sign (the first nonzero component of v in the plane's order
    /// xy, yz, zx is +1).
    pub fn type_2(sys: &ConstraintSystem<Q>, v: [i64; 3]) -> Result<Self> {
        let (plane, first, second) = plane_of(v);
        let axis = direction(v, first);
        Ok(MotionFamily {
            kind: MotionKind::Type2,
            axis,
            origin: Origin::Bp,
            motion: motions::type_2(sys, plane, v[first] * v[second])?.0,
        })
    }
    /// Type 3 about the body diagonal `e` from BP ([`motions::type_3`],
    /// q = (1, s·e), tan(θ/2) = √3·s).
    pub fn type_3(sys: &ConstraintSystem<Q>, e: [i64; 3]) -> Result<Self> {
        Ok(MotionFamily { kind: MotionKind::Type3, axis: e, origin: Origin::Bp, motion: motions::type_3(sys, e)?.0 })
    }
    /// A motion about `a` from the CBP about cube axis `c`: total rotation
    /// (w, t·a) ⊗ e_c, translation derived from the coplanarity conditions
    /// ([`motions::from_quaternion`]). Errors when they do not determine it.
    pub fn from_cbp(sys: &ConstraintSystem<Q>, kind: MotionKind, a: [i64; 3], c: Axis) -> Result<Self> {
        let ring = motions::param_ring(sys.ring.coeff().clone(), &["w", "t"])?;
        let k = ring.coeff().clone();
        let t = ring.gen(1);
        let q: [Poly<Q::Elem>; 4] = [
            ring.gen(0),
            ring.scale(&t, &k.from_i64(a[0])),
            ring.scale(&t, &k.from_i64(a[1])),
            ring.scale(&t, &k.from_i64(a[2])),
        ];
        let mut e = [ring.zero(), ring.zero(), ring.zero(), ring.zero()];
        e[c.index() + 1] = ring.one();
        let total = quat_mul(&ring, &q, &e);
        let name = format!("{} about {} from CBP {c}", kind.name(), vec_name(&a));
        let motion = motions::from_quaternion(sys, name, kind, ring, total)?.0;
        // The derived translation comes from three of the six coplanarity
        // conditions; the family is a motion only if all twelve hold.
        let proof = motions::prove(sys, &motion)?;
        if let Some(bad) = proof.failures().next() {
            return Err(Error::Unsupported { what: format!("{}: {} fails identically", motion.name, bad.name) });
        }
        Ok(MotionFamily { kind, axis: a, origin: Origin::Cbp(c), motion })
    }
    /// The same circle about −a: every polynomial with t → −t (s → −s),
    /// so the family at (w, t) is this one at (w, −t); it satisfies the
    /// twelve constraints identically because this one does.
    pub fn mirror(&self) -> Result<Self> {
        let r = &self.motion.ring;
        let n = r.nvars();
        let flip = |p: &Poly<Q::Elem>| -> Result<Poly<Q::Elem>> {
            let terms = p
                .terms()
                .iter()
                .map(|(m, c)| {
                    let e = r.exps(*m);
                    let c = if e[n - 1] % 2 == 1 { r.coeff().neg(c) } else { c.clone() };
                    (e, c)
                })
                .collect();
            r.from_terms(terms)
        };
        let m = &self.motion;
        let f3 =
            |v: &[Poly<Q::Elem>; 3]| -> Result<[Poly<Q::Elem>; 3]> { Ok([flip(&v[0])?, flip(&v[1])?, flip(&v[2])?]) };
        let rot = crate::mechanism::rotation::Rotation {
            m: [f3(&m.rotation.m[0])?, f3(&m.rotation.m[1])?, f3(&m.rotation.m[2])?],
            n2: flip(&m.rotation.n2)?,
        };
        let quaternion = match &m.quaternion {
            Some(q) => Some([flip(&q[0])?, flip(&q[1])?, flip(&q[2])?, flip(&q[3])?]),
            None => None,
        };
        let axis = self.axis.map(|x| -x);
        let motion = Motion {
            name: format!("{} about {}", self.kind.name(), vec_name(&axis)),
            kind: m.kind,
            ring: r.clone(),
            quaternion,
            rotation: rot,
            b_num: f3(&m.b_num)?,
            b_den: flip(&m.b_den)?,
            scale: None,
        };
        Ok(MotionFamily { kind: self.kind, axis, origin: self.origin, motion })
    }
    /// |a|², the squared norm of the axis direction.
    pub fn axis_norm2(&self) -> i64 {
        self.axis.iter().map(|x| x * x).sum()
    }
    /// Whether the family has the two homogeneous parameters (w, t)
    /// (else the one parameter s with w = 1).
    pub fn homogeneous(&self) -> bool {
        self.motion.ring.nvars() == 2
    }
    /// The parameter point (w, t) — or (s) — of the motion's quaternion
    /// (w, τ·a) with τ = t/w: for (w, t) families `[w, t]`, for s families
    /// `[t/w]` (an error for w = 0: s = ∞ is no point of the chart).
    pub fn point(&self, f: &Biquad<Q>, w: &Elem<Q>, t: &Elem<Q>) -> Result<Vec<Elem<Q>>> {
        if self.homogeneous() {
            Ok(vec![w.clone(), t.clone()])
        } else {
            Ok(vec![f.div(t, w)?])
        }
    }
    /// The rotation angle in degrees at (w, t): 2·atan2(t·|a|, w) (display only).
    pub fn angle_deg(&self, f: &Biquad<Q>, w: &Elem<Q>, t: &Elem<Q>) -> f64 {
        let n = (self.axis_norm2() as f64).sqrt();
        2.0 * (f.to_f64(t) * n).atan2(f.to_f64(w)).to_degrees()
    }
    /// A short label: `type 2 about (1,1,0) from BP`.
    pub fn label(&self) -> String {
        format!("{} about {} from {}", self.kind.name(), vec_name(&self.axis), self.origin)
    }
}

/// The principal plane of a face diagonal and its two components in the
/// order of [`motions::PLANES`]' parameters: xy → (0, 1), yz → (1, 2), zx → (2, 0).
fn plane_of(v: [i64; 3]) -> (Plane, usize, usize) {
    let plane = match (v[0] != 0, v[1] != 0, v[2] != 0) {
        (true, true, _) => Plane::Xy,
        (_, true, true) => Plane::Yz,
        _ => Plane::Zx,
    };
    let (i, j) = plane.axes();
    (plane, i.index(), j.index())
}

/// v scaled so that its component `first` is +1.
fn direction(v: [i64; 3], first: usize) -> [i64; 3] {
    v.map(|x| x * v[first])
}

/// One node: a distinct catalog pose.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Node {
    /// The class as found (`BP`, `CBP`, `CP`, `TV`, `TF`, `RBP`, or `pose`).
    pub class: PoseClass,
    /// The node name ([`node_name`]: `CP x+90`, `type2 (1,1,0) @CBP x`, …).
    pub name: String,
}

/// Serialize an angle rounded to 1e-6 degrees ([`round`]).
fn ser_round<S: Serializer>(x: &f64, s: S) -> std::result::Result<S::Ok, S::Error> {
    s.serialize_f64(round(*x))
}

/// One edge: a stretch of a closed-form motion between two poses. Its
/// JSON form carries every field but the mismatch, angles rounded.
#[derive(Clone, Debug, Serialize)]
pub struct Edge {
    /// The angle of the target along the motion, from the origin (display).
    #[serde(serialize_with = "ser_round")]
    pub angle_deg: f64,
    /// The axis direction (integers; for a translation its direction).
    pub axis: [i64; 3],
    /// The family at the source parameter has exactly the source's
    /// labelled vertices, and at the edge's parameter the target's (for a
    /// translation: the translated family satisfies all twelve constraints
    /// identically in the distance).
    pub checked: bool,
    /// The family's translation stays finite on the whole arc from source
    /// to target (no pole in between, decided exactly).
    pub continuous: bool,
    /// The source pose.
    pub from: String,
    /// The angle of the source along the motion, from the origin (display).
    #[serde(serialize_with = "ser_round")]
    pub from_angle_deg: f64,
    /// The motion: a type 1, 2 or 3 family, or a pure translation of a
    /// CBP (see [`Graph`]).
    pub motion: EdgeMotion,
    /// The family's origin (BP or a CBP).
    pub origin: Origin,
    /// tan(θ/2) of the target, exact (`inf` at 180°).
    pub tan_half: String,
    /// The target pose.
    pub to: String,
    /// When not checked: the first differing vertex (of the source or the
    /// target), its value on the motion and the pose's (canonical text).
    #[serde(skip)]
    pub mismatch: Option<(String, String, String)>,
}

/// The graph of catalog poses and checked motions.
///
/// Beyond the catalog: a type 2 family "from a CBP" (rotation (w, t·a) ⊗
/// e_c, translation derived) does not start at the CBP with b = 0 but at
/// the CBP translated by b(1, 0) ≠ 0; those starting poses are extra
/// nodes (class `CBP`, named `CBP x +(0,0,-4)`), joined to their CBP by a
/// pure translation edge (at a CBP four paired edges are parallel, so the
/// CBP slides), checked identically in the distance.
#[derive(Clone, Debug)]
pub struct Graph<Q: RationalField> {
    /// The distinct poses, in catalog order, then the translated CBPs.
    pub nodes: Vec<Node>,
    /// The edges, in construction order.
    pub edges: Vec<Edge>,
    /// Candidate motions of the paper that do not exist (the catalog's
    /// rejected candidates, and CBP families whose derived translation
    /// fails a constraint): name and reason.
    pub absent: Vec<(String, String)>,
    /// The nodes beyond the catalog (translated CBPs): name, quaternion, vertices.
    pub extra: Vec<Extra<Q>>,
}

/// What an edge claims: the family, the source's and the target's
/// parameters (w, t), and the target pose's name.
pub struct EdgeSpec<'a, Q: RationalField> {
    /// The motion family.
    pub family: &'a MotionFamily<Q>,
    /// The source pose.
    pub from: PoseId,
    /// The source parameter (w, t).
    pub from_param: (Elem<Q>, Elem<Q>),
    /// The target pose.
    pub to: PoseId,
    /// The target parameter (w, t).
    pub param: (Elem<Q>, Elem<Q>),
}

/// A pose beyond the catalog: identity, quaternion, labelled vertices.
pub type Extra<Q> = (PoseId, [Elem<Q>; 4], [Point<Q>; 4]);

/// The labelled vertices of the pose `name`: a catalog pose or one of
/// the `extra` ones.
fn vertices_of<'a, Q: RationalField>(
    cat: &'a Catalog<Q>,
    extra: &'a [Extra<Q>],
    name: &PoseId,
) -> Result<&'a [Point<Q>; 4]> {
    if let Some(e) = cat.get(name) {
        return Ok(&e.pose.vertices);
    }
    extra
        .iter()
        .find(|x| x.0 == *name)
        .map(|x| &x.2)
        .ok_or_else(|| Error::Unsupported { what: format!("no pose `{name}` in the catalog") })
}

/// Compare the family at a parameter with a pose: the first differing
/// vertex as (name, on the motion, of the pose), or a pole.
fn compare<Q: RationalField>(
    f: &Biquad<Q>,
    fam: &MotionFamily<Q>,
    param: &(Elem<Q>, Elem<Q>),
    pose: &[Point<Q>; 4],
) -> Result<Option<(String, String, String)>> {
    let at = eval::vertices_at(f, &fam.motion, &fam.point(f, &param.0, &param.1)?)?;
    let txt = |p: &Point<Q>| format!("({})", p.iter().map(|x| f.text(x)).collect::<Vec<_>>().join(", "));
    Ok(match at {
        None => Some(("den".into(), "0 (a pole of the family)".into(), "nonzero".into())),
        Some(v) => (0..4).find(|&i| v[i] != pose[i]).map(|i| (format!("Q{}'", i + 1), txt(&v[i]), txt(&pose[i]))),
    })
}

/// Check one edge exactly: the family at the source parameter against the
/// source pose, and at the target parameter against the target pose.
/// Errors: an unknown pose name ([`Error::Unsupported`]).
pub fn check_edge<Q: RationalField>(cat: &Catalog<Q>, extra: &[Extra<Q>], spec: &EdgeSpec<'_, Q>) -> Result<Edge> {
    let f = &cat.field;
    let fam = spec.family;
    let source = vertices_of(cat, extra, &spec.from)?;
    let target = vertices_of(cat, extra, &spec.to)?;
    let (w, t) = &spec.param;
    let mismatch = match compare(f, fam, &spec.from_param, source)? {
        Some(m) => Some(m),
        None => compare(f, fam, &spec.param, target)?,
    };
    let continuous = full::arc_is_finite(f, fam, &spec.from_param, &spec.param)?;
    let tan_half = if f.is_zero(w) {
        "inf".to_string()
    } else {
        let n = f.sqrt_int(fam.axis_norm2() as u64).expect("norms 1, 2, 3 are in K");
        f.text(&f.mul(&f.div(t, w)?, &n))
    };
    Ok(Edge {
        from: spec.from.to_string(),
        to: spec.to.to_string(),
        motion: EdgeMotion::Rotation(fam.kind),
        axis: fam.axis,
        origin: fam.origin,
        from_angle_deg: fam.angle_deg(f, &spec.from_param.0, &spec.from_param.1),
        angle_deg: fam.angle_deg(f, w, t),
        tan_half,
        checked: mismatch.is_none(),
        continuous,
        mismatch,
    })
}

/// The pure translation of the CBP about axis `c` by `b` (rational), as a
/// family in the distance β (Q' = R_cbp·Q + β·b), proved against all
/// twelve constraints identically; returns the edge.
pub fn translation_edge<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    c: Axis,
    b: &[Q::Elem; 3],
    to: &PoseId,
) -> Result<Edge> {
    let ring = motions::param_ring(sys.ring.coeff().clone(), &["beta"])?;
    let k = ring.coeff().clone();
    let mut q = [ring.zero(), ring.zero(), ring.zero(), ring.zero()];
    q[c.index() + 1] = ring.one();
    let rot = sys.mechanism.rotation_model().rotation(&ring, &q);
    let beta = ring.gen(0);
    let b_num: [Poly<Q::Elem>; 3] = std::array::from_fn(|i| ring.scale(&beta, &b[i]));
    // A pure translation has no motion type of its own; the rotation is the
    // CBP's half-turn about a cube axis, so it is filed under type 1.
    let m = Motion {
        name: format!("translation of CBP {c}"),
        kind: MotionKind::Type1,
        ring: ring.clone(),
        quaternion: Some(q),
        b_den: rot.n2.clone(),
        b_num: std::array::from_fn(|i| ring.mul(&b_num[i], &rot.n2)),
        rotation: rot,
        scale: None,
    };
    let proof = motions::prove(sys, &m)?;
    let mismatch = proof.failures().next().map(|id| (id.name.clone(), "nonzero residual".to_string(), "0".to_string()));
    let axis = b.clone().map(|x| {
        let s = k.sign(&x);
        match s {
            std::cmp::Ordering::Less => -1,
            std::cmp::Ordering::Equal => 0,
            std::cmp::Ordering::Greater => 1,
        }
    });
    Ok(Edge {
        from: PoseId::from_bp(Target::Cbp(c)).to_string(),
        to: to.to_string(),
        motion: EdgeMotion::Translation,
        axis,
        origin: Origin::Cbp(c),
        from_angle_deg: 0.0,
        angle_deg: 0.0,
        tan_half: "0".into(),
        checked: proof.holds(),
        continuous: true,
        mismatch,
    })
}

/// The motion families of the graph: type 1 about x, y, z; type 2 about
/// the twelve face diagonals; type 3 about the eight body diagonals (all
/// from BP); type 2 from each CBP about the face diagonals whose candidate
/// the catalog kept.
pub struct Families<Q: RationalField> {
    /// Type 1 from BP, by cube axis.
    pub type1: Vec<MotionFamily<Q>>,
    /// Type 2 from BP, one per face diagonal of [`face_diagonals`].
    pub type2: Vec<MotionFamily<Q>>,
    /// Type 3 from BP, one per body diagonal of [`catalog::body_diagonals`].
    pub type3: Vec<MotionFamily<Q>>,
    /// Type 2 from a CBP: (CBP axis, face diagonal, family).
    pub type2_cbp: Vec<(Axis, [i64; 3], MotionFamily<Q>)>,
    /// CBP candidates whose derived translation fails a constraint: name, reason.
    pub failed: Vec<(String, String)>,
}

/// Build the families (the CBP ones only for candidates the catalog kept).
pub fn families<Q: RationalField>(sys: &ConstraintSystem<Q>, cat: &Catalog<Q>) -> Result<Families<Q>> {
    let type1 = Axis::ALL.into_iter().map(|c| MotionFamily::type_1(sys, c)).collect::<Result<Vec<_>>>()?;
    // v and −v share a type 2 family from BP (its axis is normalised); a
    // type 3 family about −e is the mirror of the one about e.
    let mut type2: Vec<MotionFamily<Q>> = Vec::new();
    for v in face_diagonals() {
        let (_, first, _) = plane_of(v);
        let axis = direction(v, first);
        match type2.iter().find(|x| x.axis == axis) {
            Some(done) => type2.push(done.clone()),
            None => type2.push(MotionFamily::type_2(sys, v)?),
        }
    }
    let mut type3: Vec<MotionFamily<Q>> = Vec::new();
    for e in catalog::body_diagonals() {
        let neg = e.map(|x| -x);
        let fam = match type3.iter().find(|x| x.axis == neg) {
            Some(done) => done.mirror()?,
            None => MotionFamily::type_3(sys, e)?,
        };
        type3.push(fam);
    }
    let mut type2_cbp = Vec::new();
    let mut failed = Vec::new();
    for c in Axis::ALL {
        for v in face_diagonals() {
            let name = PoseId::new(Target::Tv(v), Origin::Cbp(c));
            if cat.get(&name).is_some() {
                let neg = v.map(|x| -x);
                if let Some(done) =
                    type2_cbp.iter().find(|x: &&(Axis, [i64; 3], MotionFamily<Q>)| x.0 == c && x.1 == neg)
                {
                    let fam = done.2.mirror()?;
                    type2_cbp.push((c, v, fam));
                    continue;
                }
                match MotionFamily::from_cbp(sys, MotionKind::Type2, v, c) {
                    Ok(fam) => type2_cbp.push((c, v, fam)),
                    Err(Error::Unsupported { what }) => failed.push((name.to_string(), what)),
                    Err(e) => return Err(e),
                }
            }
        }
    }
    Ok(Families { type1, type2, type3, type2_cbp, failed })
}

/// The edge specifications of the paper's adjacencies (see the module
/// documentation), with parameters by the paper's definitions;
/// `cbp_sources` names the start pose of each CBP family (in the order of
/// [`Families::type2_cbp`]).
pub fn edge_specs<'a, Q: RationalField>(
    f: &Biquad<Q>,
    fams: &'a Families<Q>,
    cbp_sources: &[PoseId],
) -> Vec<EdgeSpec<'a, Q>> {
    let (zero, one) = (f.int(0), f.int(1));
    let bp = (one.clone(), zero.clone());
    let mut out = Vec::new();
    for (c, fam) in Axis::ALL.into_iter().zip(&fams.type1) {
        let cbp = PoseId::from_bp(Target::Cbp(c));
        out.push(EdgeSpec {
            family: fam,
            from: PoseId::BP,
            from_param: bp.clone(),
            to: cbp.clone(),
            param: (zero.clone(), one.clone()),
        });
        for turn in Turn::ALL {
            let cp = PoseId::from_bp(Target::Cp(c, turn));
            let t = f.int(turn.sign());
            out.push(EdgeSpec {
                family: fam,
                from: PoseId::BP,
                from_param: bp.clone(),
                to: cp.clone(),
                param: (one.clone(), t.clone()),
            });
            out.push(EdgeSpec {
                family: fam,
                from: cp,
                from_param: (one.clone(), t.clone()),
                to: cbp.clone(),
                param: (zero.clone(), t),
            });
        }
    }
    let tv = catalog::tv_scale(f);
    for (v, fam) in face_diagonals().into_iter().zip(&fams.type2) {
        let (_, first, _) = plane_of(v);
        let t = f.mul(&tv, &f.int(v[first]));
        out.push(EdgeSpec {
            family: fam,
            from: PoseId::BP,
            from_param: bp.clone(),
            to: PoseId::from_bp(Target::Tv(v)),
            param: (f.int(2), t),
        });
    }
    let (third, s1) = (f.ratio(1, 3), f.int(1));
    for (e, fam) in catalog::body_diagonals().into_iter().zip(&fams.type3) {
        let tf = PoseId::from_bp(Target::Tf(e));
        out.push(EdgeSpec {
            family: fam,
            from: PoseId::BP,
            from_param: bp.clone(),
            to: tf.clone(),
            param: (one.clone(), third.clone()),
        });
        out.push(EdgeSpec {
            family: fam,
            from: tf,
            from_param: (one.clone(), third.clone()),
            to: PoseId::from_bp(Target::Rbp(e)),
            param: (one.clone(), s1.clone()),
        });
    }
    for ((c, v, fam), source) in fams.type2_cbp.iter().zip(cbp_sources) {
        let t = f.mul(&tv, &f.int(1));
        out.push(EdgeSpec {
            family: fam,
            from: source.clone(),
            from_param: bp.clone(),
            to: PoseId::new(Target::Tv(*v), Origin::Cbp(*c)),
            param: (f.int(2), t),
        });
    }
    out
}

/// The start pose (t = 0) of each CBP family: its identity (the CBP itself
/// when b(1, 0) = 0, else `CBP x +(bx,by,bz)`), vertices and translation.
type Start<Q> = (PoseId, [Point<Q>; 4], Axis, Vec<<Q as Ring>::Elem>);

fn cbp_starts<Q: RationalField>(f: &Biquad<Q>, fams: &Families<Q>) -> Result<Vec<Start<Q>>> {
    let mut out = Vec::new();
    for (c, _, fam) in &fams.type2_cbp {
        let v0 = eval::vertices_at(f, &fam.motion, &[f.int(1), f.int(0)])?
            .ok_or(Error::Unsupported { what: format!("{} has a pole at t = 0", fam.label()) })?;
        let q1 = crate::mechanism::frames::vertex(crate::mechanism::frames::Frame::Q, 1);
        let b: Vec<Elem<Q>> =
            (0..3).map(|i| f.sub(&v0[0][i], &f.int(if i == c.index() { q1[i] } else { -q1[i] }))).collect();
        let rational: Vec<Q::Elem> = b
            .iter()
            .map(|x| f.as_rational(x).ok_or(Error::Unsupported { what: "an irrational CBP translation".into() }))
            .collect::<Result<_>>()?;
        let name = if b.iter().all(|x| f.is_zero(x)) {
            PoseId::from_bp(Target::Cbp(*c))
        } else {
            let b = b.iter().map(|x| f.text(x)).collect::<Vec<_>>().join(",");
            PoseId::from_bp(Target::Translated(*c, b))
        };
        out.push((name, v0, *c, rational));
    }
    Ok(out)
}

/// Build and check the graph of the catalog.
pub fn graph<Q: RationalField>(sys: &ConstraintSystem<Q>, cat: &Catalog<Q>) -> Result<(Graph<Q>, Families<Q>)> {
    let fams = families(sys, cat)?;
    let f = &cat.field;
    let starts = cbp_starts(f, &fams)?;
    let mut extra: Vec<Extra<Q>> = Vec::new();
    let mut edges = Vec::new();
    let mut nodes: Vec<Node> = cat.distinct().map(|e| Node { name: node_name(e), class: e.singular_class() }).collect();
    for (name, v, c, b) in &starts {
        if cat.get(name).is_none() && !extra.iter().any(|x| &x.0 == name) {
            extra.push((name.clone(), catalog::q_cbp(f, *c), v.clone()));
            nodes.push(Node { name: name.to_string(), class: PoseClass::Cbp });
            let bb: [Q::Elem; 3] = std::array::from_fn(|i| b[i].clone());
            edges.push(translation_edge(sys, *c, &bb, name)?);
        }
    }
    let sources: Vec<PoseId> = starts.iter().map(|s| s.0.clone()).collect();
    for s in edge_specs(f, &fams, &sources) {
        let mut e = check_edge(cat, &extra, &s)?;
        // Edges name catalog poses; the graph names them by what they are.
        for (end, id) in [(&mut e.from, &s.from), (&mut e.to, &s.to)] {
            if let Some(entry) = cat.get(id) {
                *end = node_name(entry);
            }
        }
        edges.push(e);
    }
    let mut absent: Vec<(String, String)> =
        cat.rejected.iter().map(|r| (r.name.to_string(), r.reason.to_string())).collect();
    absent.extend(fams.failed.iter().cloned());
    Ok((Graph { nodes, edges, absent, extra }, fams))
}

impl<Q: RationalField> Graph<Q> {
    /// The connected components of the undirected graph, each sorted by
    /// node order, listed by their first node.
    pub fn components(&self) -> Vec<Vec<String>> {
        let pairs: Vec<(String, String)> = self.edges.iter().map(|e| (e.from.clone(), e.to.clone())).collect();
        full::components(&self.nodes.iter().map(|n| n.name.clone()).collect::<Vec<_>>(), &pairs)
    }
    /// Whether every edge checked.
    pub fn all_checked(&self) -> bool {
        self.edges.iter().all(|e| e.checked)
    }
    /// The graph with its complete real motions as one serializable value
    /// ([`TopologyData`]); `circles` from [`full::circles`].
    pub fn data(&self, circles: Vec<full::Circle>) -> TopologyData {
        let names: Vec<String> = self.nodes.iter().map(|n| n.name.clone()).collect();
        let real_components = full::real_components(&names, &circles);
        TopologyData {
            nodes: self.nodes.clone(),
            edges: self.edges.clone(),
            components: self.components(),
            absent: self
                .absent
                .iter()
                .map(|(name, reason)| Absent { name: name.clone(), reason: reason.clone() })
                .collect(),
            circles,
            real_components,
        }
    }
    /// Graphviz DOT: one node per pose (labelled with its name), one
    /// labelled undirected edge per motion (`type1 90`).
    pub fn to_dot(&self) -> String {
        let mut s = String::from("graph topology {\n  node [shape=box, fontname=\"Helvetica\"];\n");
        for n in &self.nodes {
            s.push_str(&format!("  \"{}\" [label=\"{}\\n{}\", class=\"{}\"];\n", n.name, n.name, n.class, n.class));
        }
        for e in &self.edges {
            let style = if e.continuous { "" } else { ", style=dashed" };
            s.push_str(&format!("  \"{}\" -- \"{}\" [label=\"{}\"{}];\n", e.from, e.to, edge_label(e), style));
        }
        s.push_str("}\n");
        s
    }
}

/// An edge's label: motion type, axis and angle (`type2 (1,1,0) 54.74`).
pub fn edge_label(e: &Edge) -> String {
    if e.motion == EdgeMotion::Translation {
        return format!("translation {}", vec_name(&e.axis));
    }
    format!("{} {} {:.2}", e.motion, vec_name(&e.axis), e.angle_deg)
}

/// A candidate motion that does not exist, and why.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Absent {
    /// The candidate's name.
    pub name: String,
    /// Why it is no motion.
    pub reason: String,
}

/// The graph, its components and the complete real motions: the value of
/// the `topology` family's data (key `topology` of `verify --format json`,
/// and `tetrapair topology --format json`). The fields of it and of the
/// types inside are declared in alphabetical order of their JSON keys, so
/// that serializing directly gives the same sorted keys as through an
/// ordered map.
#[derive(Clone, Debug, Serialize)]
pub struct TopologyData {
    /// Candidate motions that do not exist.
    pub absent: Vec<Absent>,
    /// The complete real motions ([`full::circles`]).
    pub circles: Vec<full::Circle>,
    /// The connected components of the graph ([`Graph::components`]).
    pub components: Vec<Vec<String>>,
    /// The checked edges, in construction order.
    pub edges: Vec<Edge>,
    /// The nodes, in graph order.
    pub nodes: Vec<Node>,
    /// The components of the union of the real branches ([`full::real_components`]).
    pub real_components: Vec<Vec<String>>,
}

/// An angle rounded to 1e-6 degrees (stable JSON across platforms).
pub fn round(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}
