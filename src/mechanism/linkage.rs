//! The mechanism as a value (issue #23 item 1): two rigid frames, P (fixed)
//! and Q (moving by an unnormalised quaternion q and a translation b), each
//! a list of named vertices P1…Pn, Q1…Qm with exact coordinates in the
//! start pose (q = (1, 0, 0, 0), b = 0), and k ≥ 1 edge pairs PiPj|QkQl
//! whose lines must stay coplanar in every placement. The paper's cube,
//! the boxes of Makai and Tarnai and the parallelepipeds of issue #23 item
//! 4 are constructors of this one value; the constraint derivation
//! ([`crate::mechanism::constraints::derive_for`]) and the linear model
//! A(q)·B = c(q) of the manifold pipeline read the vertices and the pairs
//! from here, not from code.
//!
//! Coordinates are rationals (the field Q, the one the pipeline decides
//! over today); the coordinate type is named [`Coord`] so that number-field
//! or parameter coordinates can replace it without changing the shape of
//! the value.
//!
//! Canonical form: vertices indexed from 1 (stored 0-based); edge pairs
//! sorted by (r, s, t, u), r < s, t < u, no pair twice; every pair coplanar
//! and no paired edge degenerate at the start pose (checked by
//! [`Mechanism::new`], every defect listed at once). A mechanism whose
//! vertices and pairs are those of [`Mechanism::boxed`] is recognised as
//! that box ([`Mechanism::box_half_sizes`]), whichever constructor made it.

use super::frames::EdgePair;
use super::rotation::RotationModel;
use malachite_q::Rational;

/// The type of one vertex coordinate: an exact rational.
pub type Coord = Rational;

/// A point with exact coordinates.
pub type RatPoint = [Coord; 3];

use super::frames::Frame;

/// What is wrong with a proposed mechanism at its start pose. Every defect
/// is reported ([`Mechanism::new`] returns the whole list).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Defect {
    /// A frame with fewer than two vertices has no edge.
    #[error("frame {frame:?} has {count} vertices; each frame needs at least 2")]
    TooFewVertices {
        /// The frame.
        frame: Frame,
        /// How many vertices it has.
        count: usize,
    },
    /// No edge pair at all.
    #[error("no edge pair: a mechanism needs at least one pair PiPj|QkQl")]
    NoPairs,
    /// A pair names a vertex the frame does not have.
    #[error("{pair}: the frame {frame:?} has no vertex {index} (it has {count})")]
    NoSuchVertex {
        /// The pair `PrPs|QtQu`.
        pair: String,
        /// The frame.
        frame: Frame,
        /// The index given.
        index: usize,
        /// The frame's number of vertices.
        count: usize,
    },
    /// A paired edge whose two end points coincide (or are the same vertex).
    #[error("{pair}: the edge of frame {frame:?} is degenerate (its two end points coincide)")]
    DegenerateEdge {
        /// The pair `PrPs|QtQu`.
        pair: String,
        /// The frame of the degenerate edge.
        frame: Frame,
    },
    /// The same pair listed twice.
    #[error("{pair} is listed twice")]
    DuplicatePair {
        /// The pair `PrPs|QtQu`.
        pair: String,
    },
    /// Paired edges that are not coplanar at the start pose.
    #[error("{pair}: the paired edges are not coplanar at the start pose (det = {det})")]
    NotCoplanar {
        /// The pair `PrPs|QtQu`.
        pair: String,
        /// det[Ps − Pr, Qt − Pr, Qu − Pr].
        det: String,
    },
    /// The edge vectors u, v, t of a parallelepiped are linearly dependent.
    #[error("the edge vectors u, v, t are linearly dependent (det[u, v, t] = 0): the parallelepiped is flat")]
    FlatParallelepiped,
    /// Coordinates that do not lie in one real quadratic field Q(√d).
    #[error("{what}")]
    Field {
        /// What is wrong.
        what: String,
    },
    /// A box with a size that is not positive.
    #[error("the box size {size} is not positive")]
    NonPositiveSize {
        /// The size as text.
        size: String,
    },
}

/// A list of defects as one message, one per line after the first.
pub fn defects_text(defects: &[Defect]) -> String {
    let n = defects.len();
    let list: Vec<String> = defects.iter().map(|d| format!("  - {d}")).collect();
    format!("{n} defect{}:\n{}", if n == 1 { "" } else { "s" }, list.join("\n"))
}

/// Two rigid frames and their paired edges (see the module documentation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mechanism {
    /// P1..Pn at the start pose.
    p: Vec<RatPoint>,
    /// Q1..Qm at the start pose.
    q: Vec<RatPoint>,
    /// The paired edges, in canonical order.
    pairs: Vec<EdgePair>,
    /// The half-sizes (a1, a2, a3) when the value is the box of
    /// [`Mechanism::boxed`].
    half: Option<[Rational; 3]>,
    /// How a quaternion gives the rotation of Q (the Euler–Rodrigues
    /// matrix; a faulty model only in mutation tests).
    rotation: RotationModel,
}

fn sub(a: &RatPoint, b: &RatPoint) -> RatPoint {
    std::array::from_fn(|i| &a[i] - &b[i])
}

/// det[a, b, c] (columns).
fn det(a: &RatPoint, b: &RatPoint, c: &RatPoint) -> Rational {
    &a[0] * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
        + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0])
}

/// det[Ps − Pr, Qt − Pr, Qu − Pr] of (Pr, Ps, Qt, Qu) as text when it is
/// not zero ([`frame_defects`]).
pub type Coplanarity<'a, C> = dyn Fn(&[C; 3], &[C; 3], &[C; 3], &[C; 3]) -> Option<String> + 'a;

/// The checks of [`Mechanism::new`] on frames with coordinates of any
/// exact type `C` (rationals, or elements of a number field for
/// [`crate::mechanism::field_mechanism`]): each frame has at least two
/// vertices, there is at least one pair, every index names a vertex, no
/// paired edge is degenerate, no pair is listed twice, and every pair is
/// coplanar at the start pose (`coplanarity(Pr, Ps, Qt, Qu)` is the text
/// of det[Ps − Pr, Qt − Pr, Qu − Pr] when it is not zero). The pairs
/// sorted into canonical order without repeats, and every defect found.
pub fn frame_defects<C: PartialEq>(
    p: &[[C; 3]],
    q: &[[C; 3]],
    pairs: &[EdgePair],
    coplanarity: &Coplanarity<'_, C>,
) -> (Vec<EdgePair>, Vec<Defect>) {
    let mut defects = Vec::new();
    for (frame, count) in [(Frame::P, p.len()), (Frame::Q, q.len())] {
        if count < 2 {
            defects.push(Defect::TooFewVertices { frame, count });
        }
    }
    if pairs.is_empty() {
        defects.push(Defect::NoPairs);
    }
    let mut sorted: Vec<EdgePair> =
        pairs.iter().map(|e| EdgePair { r: e.r.min(e.s), s: e.r.max(e.s), t: e.t.min(e.u), u: e.t.max(e.u) }).collect();
    sorted.sort();
    for w in sorted.windows(2) {
        if w[0] == w[1] {
            defects.push(Defect::DuplicatePair { pair: w[0].name() });
        }
    }
    sorted.dedup();
    for e in &sorted {
        let mut ok = true;
        for (frame, count, idx) in [(Frame::P, p.len(), [e.r, e.s]), (Frame::Q, q.len(), [e.t, e.u])] {
            for index in idx {
                if index == 0 || index > count {
                    ok = false;
                    defects.push(Defect::NoSuchVertex { pair: e.name(), frame, index, count });
                }
            }
        }
        if !ok {
            continue;
        }
        let (pr, ps, qt, qu) = (&p[e.r - 1], &p[e.s - 1], &q[e.t - 1], &q[e.u - 1]);
        let mut degenerate = false;
        for (frame, a, b) in [(Frame::P, pr, ps), (Frame::Q, qt, qu)] {
            if a == b {
                degenerate = true;
                defects.push(Defect::DegenerateEdge { pair: e.name(), frame });
            }
        }
        if degenerate {
            continue;
        }
        if let Some(det) = coplanarity(pr, ps, qt, qu) {
            defects.push(Defect::NotCoplanar { pair: e.name(), det });
        }
    }
    (sorted, defects)
}

/// The complement pairing of four vertices: PrPs with QtQu, {t, u} =
/// {1, 2, 3, 4} ∖ {r, s}, in canonical order.
fn complement_pairs() -> Vec<EdgePair> {
    let mut pairs = Vec::new();
    for r in 1..=4 {
        for s in r + 1..=4 {
            let rest: Vec<usize> = (1..=4).filter(|&i| i != r && i != s).collect();
            pairs.push(EdgePair { r, s, t: rest[0], u: rest[1] });
        }
    }
    pairs
}

impl Mechanism {
    /// The mechanism of frames `p` (fixed) and `q` (moving) at the start
    /// pose with the edge pairs `pairs` (1-based indices; sorted into
    /// canonical order). Checked: each frame has at least two vertices,
    /// there is at least one pair, every index names a vertex, no paired
    /// edge is degenerate, no pair is listed twice, and every pair is
    /// coplanar at the start pose. `Err` lists every defect found.
    pub fn new(p: Vec<RatPoint>, q: Vec<RatPoint>, pairs: Vec<EdgePair>) -> Result<Mechanism, Vec<Defect>> {
        let coplanarity = |pr: &RatPoint, ps: &RatPoint, qt: &RatPoint, qu: &RatPoint| {
            let d = det(&sub(ps, pr), &sub(qt, pr), &sub(qu, pr));
            (d != 0).then(|| d.to_string())
        };
        let (sorted, defects) = frame_defects(&p, &q, &pairs, &coplanarity);
        if !defects.is_empty() {
            return Err(defects);
        }
        let mut m = Mechanism { p, q, pairs: sorted, half: None, rotation: RotationModel::EULER_RODRIGUES };
        m.half = m.recognise_box();
        Ok(m)
    }

    /// The half-sizes of the box this value is, if it is one: four
    /// vertices per frame, P4 with positive coordinates (a1, a2, a3), and
    /// vertices and pairs exactly those of [`Mechanism::boxed`].
    fn recognise_box(&self) -> Option<[Rational; 3]> {
        if self.p.len() != 4 || self.q.len() != 4 {
            return None;
        }
        let half = self.p[3].clone();
        if half.iter().any(|h| *h <= 0) {
            return None;
        }
        let b = Self::box_value(&half);
        (b.p == self.p && b.q == self.q && b.pairs == self.pairs).then_some(half)
    }

    /// The box value at half-sizes `half` (not checked).
    fn box_value(half: &[Rational; 3]) -> Mechanism {
        let signs: [[i64; 3]; 4] = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1], [1, 1, 1]];
        let p: Vec<RatPoint> = signs.iter().map(|s| std::array::from_fn(|i| Rational::from(s[i]) * &half[i])).collect();
        let q: Vec<RatPoint> = p.iter().map(|v| std::array::from_fn(|j| -v[j].clone())).collect();
        Mechanism {
            p,
            q,
            pairs: complement_pairs(),
            half: Some(half.clone()),
            rotation: RotationModel::EULER_RODRIGUES,
        }
    }

    /// The mechanism on the face diagonals of an A × B × C box centred at
    /// the origin, half-sizes aᵢ = (A/2, B/2, C/2): P1 = (a1, −a2, −a3),
    /// P2 = (−a1, a2, −a3), P3 = (−a1, −a2, a3), P4 = (a1, a2, a3),
    /// Qi = −Pi; PrPs is paired with QtQu, {t, u} = {1, 2, 3, 4} ∖ {r, s}.
    /// `None` unless A, B, C are positive.
    pub fn boxed(a: Rational, b: Rational, c: Rational) -> Option<Mechanism> {
        let zero = Rational::from(0);
        if a <= zero || b <= zero || c <= zero {
            return None;
        }
        let two = Rational::from(2);
        Some(Self::box_value(&[a / &two, b / &two, c / &two]))
    }

    /// The parallelepiped mechanism of issue #23 item 4, for edge vectors
    /// u, v, t: P = the corners (u − v − t)/2, (−u + v − t)/2,
    /// (−u − v + t)/2, (u + v + t)/2 of the parallelepiped centred at the
    /// origin, Q = −P, PrPs paired with the complementary QtQu (each pair
    /// the two diagonals of one face). A box is the case of orthogonal u, v,
    /// t along the axes (and is then recognised as [`Mechanism::boxed`]).
    /// `Err` when u, v, t are linearly dependent.
    pub fn parallelepiped(u: &RatPoint, v: &RatPoint, t: &RatPoint) -> Result<Mechanism, Vec<Defect>> {
        if det(u, v, t) == 0 {
            return Err(vec![Defect::FlatParallelepiped]);
        }
        let half = Rational::from_signeds(1, 2);
        let corner = |su: i64, sv: i64, st: i64| -> RatPoint {
            std::array::from_fn(|i| {
                (Rational::from(su) * &u[i] + Rational::from(sv) * &v[i] + Rational::from(st) * &t[i]) * &half
            })
        };
        let p = vec![corner(1, -1, -1), corner(-1, 1, -1), corner(-1, -1, 1), corner(1, 1, 1)];
        let q: Vec<RatPoint> = p.iter().map(|x| std::array::from_fn(|j| -x[j].clone())).collect();
        Mechanism::new(p, q, complement_pairs())
    }

    /// The paper's mechanism: the box 2 × 2 × 2 (the conceptual cube CC of
    /// edge p = 2, EQUATIONS.md "Frames"; the frames of
    /// [`crate::mechanism::frames`]).
    pub fn cube() -> Mechanism {
        Mechanism::boxed(Rational::from(2), Rational::from(2), Rational::from(2)).expect("2 > 0")
    }

    /// The same mechanism with the rotation model `model` (a faulty model
    /// is the seam through which the mutation tests run the proof families
    /// on a wrong model; issue #24 section 1).
    pub fn with_rotation(self, model: RotationModel) -> Mechanism {
        Mechanism { rotation: model, ..self }
    }

    /// The rotation model (how a quaternion gives the rotation of Q).
    pub fn rotation_model(&self) -> RotationModel {
        self.rotation
    }

    /// The half-sizes (a1, a2, a3) when this mechanism is the box of
    /// [`Mechanism::boxed`]; `None` for any other mechanism.
    pub fn box_half_sizes(&self) -> Option<&[Rational; 3]> {
        self.half.as_ref()
    }

    /// Whether this mechanism is a box of [`Mechanism::boxed`].
    pub fn is_box(&self) -> bool {
        self.half.is_some()
    }

    /// The number of vertices of frame P.
    pub fn p_count(&self) -> usize {
        self.p.len()
    }

    /// The number of vertices of frame Q.
    pub fn q_count(&self) -> usize {
        self.q.len()
    }

    /// The vertex `index` (1-based) of frame P at the start pose. Panics if
    /// `index` is not in 1..=n (a caller bug).
    pub fn p(&self, index: usize) -> &RatPoint {
        assert!((1..=self.p.len()).contains(&index), "vertex index {index} not in 1..={}", self.p.len());
        &self.p[index - 1]
    }

    /// The vertex `index` (1-based) of frame Q at the start pose. Panics if
    /// `index` is not in 1..=m (a caller bug).
    pub fn q(&self, index: usize) -> &RatPoint {
        assert!((1..=self.q.len()).contains(&index), "vertex index {index} not in 1..={}", self.q.len());
        &self.q[index - 1]
    }

    /// The paired edges PrPs|QtQu, in canonical order.
    pub fn edge_pairs(&self) -> &[EdgePair] {
        &self.pairs
    }

    /// Every edge QtQu (t < u) of the frame Q, for the edge-length
    /// conditions that keep Q rigid ((1g)–(1l) for the cube's six edges).
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let m = self.q.len();
        (1..=m).flat_map(|t| (t + 1..=m).map(move |u| (t, u))).collect()
    }

    /// |Qt − Qu|² at the start pose: the squared length the motion keeps.
    pub fn edge_length_squared(&self, t: usize, u: usize) -> Rational {
        let (a, b) = (self.q(t), self.q(u));
        (0..3).map(|i| (&a[i] - &b[i]) * (&a[i] - &b[i])).sum()
    }

    /// Whether the value is well formed: it passes the checks of
    /// [`Mechanism::new`] again, pairs in canonical order, and the box
    /// recognition agrees with the vertices.
    pub fn is_valid(&self) -> bool {
        match Mechanism::new(self.p.clone(), self.q.clone(), self.pairs.clone()) {
            Ok(m) => m.with_rotation(self.rotation) == *self,
            Err(_) => false,
        }
    }

    /// The mechanism with frame Q's vertex `index` (1-based) moved to
    /// `point` (for the perturbation tests: a perturbed vertex must change
    /// the result); checked like [`Mechanism::new`].
    pub fn with_q_vertex(&self, index: usize, point: RatPoint) -> Result<Mechanism, Vec<Defect>> {
        let mut q = self.q.clone();
        assert!((1..=q.len()).contains(&index), "vertex index {index} not in 1..={}", q.len());
        q[index - 1] = point;
        Mechanism::new(self.p.clone(), q, self.pairs.clone()).map(|m| m.with_rotation(self.rotation))
    }

    /// The same mechanism with the pairs `keep` only (indices into
    /// [`Mechanism::edge_pairs`]); checked like [`Mechanism::new`].
    pub fn with_pairs(&self, keep: &[usize]) -> Result<Mechanism, Vec<Defect>> {
        let pairs = keep.iter().filter_map(|&i| self.pairs.get(i).copied()).collect();
        Mechanism::new(self.p.clone(), self.q.clone(), pairs).map(|m| m.with_rotation(self.rotation))
    }
}
