//! The components of the configuration space {(R, b)} of the line model
//! (claim C03), named by the closed-form family each one is, with exact
//! parameterisations and the sets where they meet.
//!
//! A stratum component P of rank r ([`super::strata`]) gives a component of
//! {(R, b)} of dimension (dim V(P) − 1) + (3 − r): q is projective (q and
//! λq are one rotation) and b ranges over an affine space of dimension
//! 3 − r. It is identified with a family of [`crate::mechanism::motions`]
//! when the family's quaternion (homogeneous parameters) satisfies every
//! generator of P and has dim V(P) parameters (P prime, so V(P) is then the
//! family's closure). Canonical form: components in the order of the case
//! analysis; `meets` lists the other components' names with the
//! intersection primes, in that order.

use super::strata::{CaseAnalysis, Reality, StratumComponent};
use super::{with_factorer, LinearModel};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::matrix::{solve, Matrix, Solution};
use crate::mechanism::constraints::ConstraintSystem;
use crate::mechanism::labels::{Axis, Plane};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::motions::{self, MotionKind};
use crate::poly::groebner::decompose::minimal_primes;
use crate::poly::groebner::Options;
use crate::poly::{Poly, PolyRing};
use serde::Serialize;

/// A known family of rotations: a quaternion in homogeneous parameters.
#[derive(Clone, Debug)]
pub struct Family<Q: RationalField> {
    /// Name (`type I yz`, `type 3 e=(1,1,1)`, `CBP z`, …).
    pub name: String,
    /// The parameter ring.
    pub ring: PolyRing<Q>,
    /// The quaternion (w, x, y, z).
    pub q: [Poly<Q::Elem>; 4],
    /// The paper's classification, when the family is one of Chen's types.
    pub kind: Option<MotionKind>,
    /// Which family it is.
    pub id: FamilyId,
}

/// The identity of a known family of rotations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FamilyId {
    /// Type I: axes in a principal plane.
    TypeI(Plane),
    /// Type 3 about the body diagonal e (e₃ = 1).
    Type3([i64; 3]),
    /// Type 1 about a cube axis.
    Type1(Axis),
    /// The half-turn about a cube axis (a CBP).
    Cbp(Axis),
    /// The identity (BP).
    Bp,
}

/// The families the components are matched against: the three principal
/// planes (type I), four body-diagonal lines (type 3: e and −e give one
/// rotation set, so e₃ = 1), the three cube axes (type 1), the three
/// cube-axis half-turns (CBP) and the identity (BP).
pub fn known_families<Q: RationalField>(coeff: Q) -> Result<Vec<Family<Q>>> {
    known_families_for(&Mechanism::cube(), coeff)
}

/// [`known_families`] for any box (issue #12): the type 3 lines follow the
/// box's body diagonals (e₁a₁, e₂a₂, a₃) (for the cube, e itself); the
/// other families are the same rotation sets for every box. A mechanism
/// that is not a box (issue #23) has only the identity: Chen's families
/// are named by the box's axes, and its components are named by their
/// computed shape ([`shape_name`]).
pub fn known_families_for<Q: RationalField>(mechanism: &Mechanism, coeff: Q) -> Result<Vec<Family<Q>>> {
    let mut out = Vec::new();
    let Some(half) = mechanism.box_half_sizes() else {
        let ring = motions::param_ring(coeff, &["t"])?;
        let q = [ring.gen(0), ring.zero(), ring.zero(), ring.zero()];
        out.push(Family { name: "BP (identity)".into(), ring, q, kind: None, id: FamilyId::Bp });
        return Ok(out);
    };
    for plane in motions::PLANES {
        let ring = motions::param_ring(coeff.clone(), &["w", "s", "t"])?;
        let mut q = [ring.gen(0), ring.gen(1), ring.gen(2), ring.zero()];
        // v_k = 0; the other two vector components carry s, t.
        let k = plane.normal().index() + 1;
        let others: Vec<usize> = (1..=3).filter(|&i| i != k).collect();
        q[1..].iter_mut().for_each(|p| *p = ring.zero());
        q[others[0]] = ring.gen(1);
        q[others[1]] = ring.gen(2);
        let (name, kind, id) = (format!("type I {plane}"), Some(MotionKind::TypeI), FamilyId::TypeI(plane));
        out.push(Family { name, ring, q, kind, id });
    }
    for e in motions::body_diagonals().into_iter().filter(|e| e[2] == 1) {
        let ring = motions::param_ring(coeff.clone(), &["w", "t"])?;
        let t = ring.gen(1);
        let k = ring.coeff().clone();
        // The direction (e₁a₁, e₂a₂, a₃)/a₃ of the box's body diagonal.
        let dir = |i: usize| {
            let c = k.from_rational(&(malachite_q::Rational::from(e[i]) * &half[i] / &half[2]));
            ring.scale(&t, &c)
        };
        let q = [ring.gen(0), dir(0), dir(1), t.clone()];
        out.push(Family {
            name: format!("type 3 e=({},{},{})", e[0], e[1], e[2]),
            ring,
            q,
            kind: Some(MotionKind::Type3),
            id: FamilyId::Type3(e),
        });
    }
    for axis in Axis::ALL {
        let ring = motions::param_ring(coeff.clone(), &["w", "t"])?;
        let mut q = [ring.gen(0), ring.zero(), ring.zero(), ring.zero()];
        q[axis.index() + 1] = ring.gen(1);
        let (name, kind, id) = (format!("type 1 axis {axis}"), Some(MotionKind::Type1), FamilyId::Type1(axis));
        out.push(Family { name, ring, q, kind, id });
    }
    for axis in Axis::ALL {
        let ring = motions::param_ring(coeff.clone(), &["t"])?;
        let mut q = [ring.zero(), ring.zero(), ring.zero(), ring.zero()];
        q[axis.index() + 1] = ring.gen(0);
        let name = format!("CBP {axis} (half-turn about the {axis} axis)");
        out.push(Family { name, ring, q, kind: None, id: FamilyId::Cbp(axis) });
    }
    let ring = motions::param_ring(coeff, &["t"])?;
    let q = [ring.gen(0), ring.zero(), ring.zero(), ring.zero()];
    out.push(Family { name: "BP (identity)".into(), ring, q, kind: None, id: FamilyId::Bp });
    Ok(out)
}

/// The family whose closure is V(P), if any (see the module documentation).
pub fn identify<'a, Q: RationalField>(
    model: &LinearModel<Q>,
    basis: &[Poly<Q::Elem>],
    dimension: usize,
    families: &'a [Family<Q>],
) -> Result<Option<&'a Family<Q>>> {
    for f in families {
        if f.ring.nvars() != dimension {
            continue;
        }
        let mut all = true;
        for g in basis {
            let v = model.ring.substitute(g, &f.ring, &f.q)?;
            if !v.is_zero() {
                all = false;
                break;
            }
        }
        if all {
            return Ok(Some(f));
        }
    }
    Ok(None)
}

/// Where two components meet.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Meeting {
    /// The other component.
    pub with: String,
    /// The intersection of the two *rotation* sets (q-space, exact): its
    /// primes with real points, each as its basis and the family it is (if
    /// identified). Whether the closures of the two graphs {(R, b)} meet
    /// over it (where one family's b has a pole) is not computed.
    pub along: Vec<String>,
}

/// A name for a component no known family identifies, from its computed
/// properties: the dimension of its rotations (a point, curve or surface
/// of rotations, projectively), its linear generators spelled out, its
/// other generators counted by degree, and the generic rank of A:
/// `curve of rotations on two quadrics, rank 3`, `curve of rotations on
/// x + y = 0 and a quadric, rank 3` (the names of the symbolic box's
/// components over Q(a) read the same way).
pub fn shape_name<Q: RationalField>(r: &PolyRing<Q>, basis: &[Poly<Q::Elem>], dimension: usize, rank: usize) -> String {
    shape_name_by(r, basis, dimension, rank, |g| r.degree(g))
}

/// [`shape_name`] with the degree of a generator given by `degree`: over
/// a number field K = Q(√d) held in Q[w, x, y, z, s] the degree in the
/// quaternion coordinates only (s is a constant of K), the relation
/// s² − d left out of `basis` by the caller.
pub fn shape_name_by<Q: RationalField>(
    r: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    dimension: usize,
    rank: usize,
    degree: impl Fn(&Poly<Q::Elem>) -> Option<u64>,
) -> String {
    let kind = match dimension.saturating_sub(1) {
        0 => "point of rotations".to_string(),
        1 => "curve of rotations".into(),
        2 => "surface of rotations".into(),
        d => format!("{d}-fold of rotations"),
    };
    let mut parts: Vec<String> =
        basis.iter().filter(|g| degree(g) == Some(1)).map(|g| format!("{} = 0", r.fmt_elem(g))).collect();
    let mut degrees: Vec<u64> = basis.iter().filter_map(&degree).filter(|d| *d > 1).collect();
    degrees.sort_unstable();
    let mut i = 0;
    while i < degrees.len() {
        let d = degrees[i];
        let n = degrees[i..].iter().take_while(|e| **e == d).count();
        let base = match d {
            2 => "quadric",
            3 => "cubic",
            4 => "quartic",
            _ => "hypersurface",
        };
        let count = ["", "a", "two", "three", "four"].get(n).map_or_else(|| n.to_string(), |s| s.to_string());
        parts.push(if n == 1 { format!("{count} {base}") } else { format!("{count} {base}s") });
        i += n;
    }
    let on = if parts.is_empty() { "every rotation".to_string() } else { parts.join(" and ") };
    format!("{kind} on {on}, rank {rank}")
}

/// The computed shape of a component, the same for a mechanism and for
/// any rigid placement of it (a rotation of the frames acts linearly on
/// the rotation ideals, keeping degrees and dimensions): what the tests
/// compare, never a name.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub struct Shape {
    /// The dimension of its set of rotations (projective).
    pub rotation_dimension: usize,
    /// The dimension of its translations at a generic rotation (3 − rank A).
    pub translation_dimension: usize,
    /// The number of linear generators of the rotation ideal's basis.
    pub linear: usize,
    /// The degrees of the other generators, ascending.
    pub degrees: Vec<u64>,
}

impl Shape {
    /// The shape of the stratum component with reduced basis `basis`, affine
    /// dimension `dimension` and generic rank `rank`.
    pub fn of<Q: RationalField>(r: &PolyRing<Q>, basis: &[Poly<Q::Elem>], dimension: usize, rank: usize) -> Shape {
        let mut degrees: Vec<u64> = basis.iter().filter_map(|g| r.degree(g)).filter(|d| *d > 1).collect();
        degrees.sort_unstable();
        Shape {
            rotation_dimension: dimension.saturating_sub(1),
            translation_dimension: 3 - rank,
            linear: basis.iter().filter(|g| r.degree(g) == Some(1)).count(),
            degrees,
        }
    }
}

/// The typed identity of a component: the known family it is, or its
/// computed shape with its place among the components of that shape (in
/// the order of the case analysis).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum ComponentId {
    /// One of the known families ([`known_families_for`]).
    Family(FamilyId),
    /// A component no family identifies: its shape and its 1-based
    /// ordinal among the unidentified components.
    Computed {
        /// The shape.
        shape: Shape,
        /// The ordinal.
        ordinal: usize,
    },
}

/// One component of {(R, b)}.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Component {
    /// Its typed identity.
    #[serde(skip)]
    pub id: ComponentId,
    /// Its computed shape.
    #[serde(skip)]
    pub shape: Shape,
    /// Its name (the identified family, or a name from its computed shape, [`crate::mechanism::manifold::components::shape_name`]).
    pub name: String,
    /// Its dimension in (R, b).
    pub dimension: usize,
    /// What it is, in one sentence.
    pub description: String,
    /// The rotation ideal, the quaternion and the translation (derived).
    pub parameterization: String,
    /// The other components it meets.
    pub meets: Vec<Meeting>,
    /// Whether it is one of Chen's closed-form families.
    pub closed_form: bool,
    /// The generic rank of A on it.
    pub rank: usize,
    /// The rotation-set holes (rank drops; exact sample point, ranks), as text.
    pub holes: Vec<String>,
}

/// The translation set at a rational point of a rank-deficient component,
/// solved exactly: `particular + span(kernel)` as text.
fn translation_set<Q: RationalField>(model: &LinearModel<Q>, pt: &[Q::Elem]) -> Result<String> {
    let r = &model.ring;
    let k = r.coeff();
    let a = model.a();
    let am = Matrix::from_rows(
        a.rows()
            .map(|row| row.iter().map(|p| r.eval(p, pt)).collect::<Result<Vec<_>>>())
            .collect::<Result<Vec<_>>>()?,
    )?;
    let c: Vec<Q::Elem> = model.rows.iter().map(|row| r.eval(&row.c, pt)).collect::<Result<_>>()?;
    let v = |x: &[Q::Elem]| format!("({})", x.iter().map(|e| k.fmt_elem(e)).collect::<Vec<_>>().join(", "));
    Ok(match solve(k, &am, &c)? {
        Solution::Unique(x) => format!("B = {}", v(&x)),
        Solution::Inconsistent => "no translation".into(),
        Solution::Underdetermined { particular, kernel, .. } => {
            let ks: Vec<String> = kernel.iter().map(|x| v(x)).collect();
            format!("B = {} + span{{{}}}", v(&particular), ks.join(", "))
        }
    })
}

/// The derived translation of a closed-form family (for the
/// parameterisation text): b = (B1, B2, B3)/D from [`motions`].
fn closed_form_b<Q: RationalField>(sys: &ConstraintSystem<Q>, id: Option<FamilyId>) -> Result<Option<String>> {
    let m = match id {
        Some(FamilyId::TypeI(plane)) => Some(motions::type_i(sys, plane)?),
        Some(FamilyId::Type3(e)) if sys.mechanism == Mechanism::cube() => Some(motions::type_3(sys, e)?),
        // A box's body diagonal (e₁a₁, e₂a₂, a₃): the family's own quaternion.
        Some(FamilyId::Type3(e)) => {
            let fam = known_families_for(&sys.mechanism, sys.ring.coeff().clone())?
                .into_iter()
                .find(|f| f.id == FamilyId::Type3(e))
                .expect("every body diagonal is a known family");
            Some(motions::from_quaternion(sys, fam.name, MotionKind::Type3, fam.ring, fam.q)?)
        }
        _ => None,
    };
    Ok(m.map(|(m, t)| {
        let r = &m.ring;
        format!(
            "{} with b = ({}, {}, {}) / ({}) (derived, {})",
            quaternion_text(&m.ring, m.quaternion.as_ref()),
            r.fmt_elem(&t.num[0]),
            r.fmt_elem(&t.num[1]),
            r.fmt_elem(&t.num[2]),
            r.fmt_elem(&t.den),
            m.name
        )
    }))
}

/// The components of {(R, b)} from the case analysis, identified and with
/// their meetings computed exactly.
pub fn components<Q: RationalField>(
    model: &LinearModel<Q>,
    sys: &ConstraintSystem<Q>,
    analysis: &CaseAnalysis<Q::Elem>,
) -> Result<Vec<Component>> {
    components_with(model, sys, analysis, &Options::default())
}

/// [`components`] with the Gröbner options (and budget) of the meetings'
/// decompositions.
pub fn components_with<Q: RationalField>(
    model: &LinearModel<Q>,
    sys: &ConstraintSystem<Q>,
    analysis: &CaseAnalysis<Q::Elem>,
    opts: &Options,
) -> Result<Vec<Component>> {
    let r = &model.ring;
    let families = known_families_for(&sys.mechanism, r.coeff().clone())?;
    let mut out = Vec::new();
    let mut unknown = 0;
    let describe = |basis: &[Poly<Q::Elem>], dim: usize| -> Result<String> {
        let text = format!("[{}]", basis.iter().map(|g| r.fmt_elem(g)).collect::<Vec<_>>().join(", "));
        Ok(match identify(model, basis, dim, &families)? {
            Some(f) => format!("{text} = {}", f.name),
            None => text,
        })
    };
    for c in &analysis.components {
        let p = &c.piece.prime;
        let fam = identify(model, &p.basis, p.dimension, &families)?;
        let shape = Shape::of(r, &p.basis, p.dimension, c.rank);
        let id = match fam {
            Some(f) => ComponentId::Family(f.id),
            None => ComponentId::Computed { shape: shape.clone(), ordinal: unknown + 1 },
        };
        let name = match fam {
            Some(f) if c.rank == 3 => f.name.clone(),
            Some(f) => format!("{} with a {}-dimensional set of translations", f.name, 3 - c.rank),
            None => {
                unknown += 1;
                let mut name = shape_name(r, &p.basis, p.dimension, c.rank);
                if out.iter().any(|(_, o): &(_, Component)| o.name == name) {
                    name = format!("{name} ({unknown})");
                }
                name
            }
        };
        let dimension = p.dimension.saturating_sub(1) + (3 - c.rank);
        let basis_text = describe(&p.basis, p.dimension)?;
        let (description, parameterization) = match (c.rank, &c.piece.reality) {
            (3, _) => {
                let b = closed_form_b(sys, fam.map(|f| f.id))?.unwrap_or_else(|| "b unique (rank A = 3)".into());
                (format!("rotations {basis_text}, rank A = 3: a unique translation"), b)
            }
            (_, Reality::Point(pt)) if pt.rational.is_some() => {
                let set = translation_set(model, pt.rational.as_deref().unwrap_or_default())?;
                (
                    format!("rotations {basis_text}, rank A = {}: translations form a {}-dimensional affine space (B = n2·b)", c.rank, 3 - c.rank),
                    format!("q = ({}), {set}", pt.coords.join(", ")),
                )
            }
            _ => (format!("rotations {basis_text}, rank A = {}", c.rank), String::new()),
        };
        let holes = c.holes.iter().map(|h| hole_text(r, h)).collect();
        out.push((
            c,
            Component {
                id,
                shape,
                name,
                dimension,
                description,
                parameterization,
                meets: Vec::new(),
                closed_form: fam.and_then(|f| f.kind).is_some() && c.rank == 3,
                rank: c.rank,
                holes,
            },
        ));
    }
    // Meetings: the primes of P_i + P_j with real points.
    let n = out.len();
    let mut meets: Vec<Vec<Meeting>> = vec![Vec::new(); n];
    for i in 0..n {
        for j in i + 1..n {
            let mut g = out[i].0.piece.prime.basis.clone();
            g.extend(out[j].0.piece.prime.basis.iter().cloned());
            let dec = with_factorer(|f| minimal_primes(r, &g, f, opts))?;
            let mut along = Vec::new();
            for q in &dec.primes {
                if !super::strata::reality(model, q)?.absent() {
                    along.push(describe(&q.basis, q.dimension)?);
                }
            }
            if !along.is_empty() {
                meets[i].push(Meeting { with: out[j].1.name.clone(), along: along.clone() });
                meets[j].push(Meeting { with: out[i].1.name.clone(), along });
            }
        }
    }
    Ok(out
        .into_iter()
        .zip(meets)
        .map(|((_, mut c), m)| {
            c.meets = m;
            c
        })
        .collect())
}

/// A hole as text: basis, sample point, ranks.
fn hole_text<Q: RationalField>(r: &PolyRing<Q>, h: &super::strata::Piece<Q::Elem>) -> String {
    let basis = h.prime.to_text(r);
    match &h.reality {
        Reality::Point(pt) => format!(
            "{basis}: at q = ({}){} rank A = {}, rank [A|c] = {}{}",
            pt.coords.join(", "),
            pt.field.as_ref().map(|f| format!(" ({f})")).unwrap_or_default(),
            pt.rank_a,
            pt.rank_ac,
            if pt.admissible() { "" } else { ": no translation" }
        ),
        Reality::OnlyOrigin => format!("{basis}: no real rotation"),
        Reality::Absent(c) => format!("{basis}: no real rotation ({})", c.text(r)),
        Reality::Undecided => format!("{basis}: reality not decided"),
    }
}

/// Whether the stratum component is admissible at its sample point.
pub fn sample_admissible<E>(c: &StratumComponent<E>) -> bool {
    matches!(&c.piece.reality, Reality::Point(p) if p.admissible() && p.rank_a == c.rank)
}

/// The text `q = (w, x, y, z)` of a family's quaternion.
fn quaternion_text<Q: RationalField>(r: &PolyRing<Q>, q: Option<&[Poly<Q::Elem>; 4]>) -> String {
    match q {
        Some(q) => format!("q = ({})", q.iter().map(|p| r.fmt_elem(p)).collect::<Vec<_>>().join(", ")),
        None => "q: -".into(),
    }
}
