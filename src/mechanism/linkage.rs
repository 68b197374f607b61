//! The mechanism as a value (issue #12 groundwork): the two frames P and Q
//! as exact vertex lists in the basic position, their labels, and the
//! pairing of the edges PrPs ↔ QtQu. The paper's cube and the boxes of
//! Makai and Tarnai come from one constructor, [`Mechanism::boxed`]; the
//! constraint derivation ([`crate::mechanism::constraints::derive_for`])
//! reads the geometry from here, not from code.
//!
//! Canonical form: vertices indexed 1..=4 (stored 0-based), exact rational
//! coordinates; Qi = −Pi; edge pairs in lexicographic order of (r, s),
//! r < s, t < u, {t, u} the complement of {r, s} (the two diagonals of one
//! face of the box).

use super::frames::EdgePair;
use super::rotation::RotationModel;
use malachite_q::Rational;

/// A point with exact rational coordinates.
pub type RatPoint = [Rational; 3];

/// Two congruent tetrahedra on the face diagonals of a box: frames P
/// (fixed) and Q (movable) in BP, and the six paired edges.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mechanism {
    /// The box's half-sizes (a1, a2, a3).
    half: [Rational; 3],
    /// P1..P4 in BP.
    p: [RatPoint; 4],
    /// Q1..Q4 in BP (Qi = −Pi).
    q: [RatPoint; 4],
    /// The paired edges, in canonical order.
    pairs: Vec<EdgePair>,
    /// How a quaternion gives the rotation of Q (the Euler–Rodrigues
    /// matrix; a faulty model only in mutation tests).
    rotation: RotationModel,
}

impl Mechanism {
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
        let half = [a / &two, b / &two, c / &two];
        let signs: [[i64; 3]; 4] = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1], [1, 1, 1]];
        let p: [RatPoint; 4] = signs.map(|s| std::array::from_fn(|i| Rational::from(s[i]) * &half[i]));
        let q: [RatPoint; 4] = std::array::from_fn(|i| std::array::from_fn(|j| -p[i][j].clone()));
        let mut pairs = Vec::new();
        for r in 1..=4 {
            for s in r + 1..=4 {
                let rest: Vec<usize> = (1..=4).filter(|&i| i != r && i != s).collect();
                pairs.push(EdgePair { r, s, t: rest[0], u: rest[1] });
            }
        }
        Some(Mechanism { half, p, q, pairs, rotation: RotationModel::EULER_RODRIGUES })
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

    /// The same mechanism with the vertex P`index` (1..=4) moved by
    /// `delta` and Q`index` = −P`index` with it: a box with one vertex off
    /// its corner, no longer [valid](Self::is_valid). The mutation tests
    /// run the box pipeline on it. `None` unless `index` is in 1..=4.
    pub fn with_vertex_moved(self, index: usize, delta: [Rational; 3]) -> Option<Mechanism> {
        if !(1..=4).contains(&index) {
            return None;
        }
        let mut m = self;
        for (j, d) in delta.iter().enumerate() {
            m.p[index - 1][j] += d;
            m.q[index - 1][j] = -m.p[index - 1][j].clone();
        }
        Some(m)
    }

    /// The rotation model (how a quaternion gives the rotation of Q).
    pub fn rotation_model(&self) -> RotationModel {
        self.rotation
    }

    /// The half-sizes (a1, a2, a3).
    pub fn half_sizes(&self) -> &[Rational; 3] {
        &self.half
    }

    /// The vertex `index` (1..=4) of frame P in BP. Panics if `index` is
    /// not in 1..=4 (a caller bug).
    pub fn p(&self, index: usize) -> &RatPoint {
        assert!((1..=4).contains(&index), "vertex index {index} not in 1..=4");
        &self.p[index - 1]
    }

    /// The vertex `index` (1..=4) of frame Q in BP. Panics if `index` is
    /// not in 1..=4 (a caller bug).
    pub fn q(&self, index: usize) -> &RatPoint {
        assert!((1..=4).contains(&index), "vertex index {index} not in 1..=4");
        &self.q[index - 1]
    }

    /// The six paired edges PrPs|QtQu, in canonical order.
    pub fn edge_pairs(&self) -> &[EdgePair] {
        &self.pairs
    }

    /// The six edges QtQu (t < u) of the frame Q, for the edge-length
    /// conditions (1g)–(1l).
    pub fn edges(&self) -> Vec<(usize, usize)> {
        (1..=4).flat_map(|t| (t + 1..=4).map(move |u| (t, u))).collect()
    }

    /// |Qt − Qu|² in BP: the squared length the motion must keep.
    pub fn edge_length_squared(&self, t: usize, u: usize) -> Rational {
        let (a, b) = (self.q(t), self.q(u));
        (0..3).map(|i| (&a[i] - &b[i]) * (&a[i] - &b[i])).sum()
    }

    /// Whether the value is well formed: Qi = −Pi, the pairing is the
    /// complement rule, and paired edges are the two diagonals of one face
    /// of the box (they cross at the face centre: Pr + Ps = Qt + Qu).
    pub fn is_valid(&self) -> bool {
        let neg = (0..4).all(|i| (0..3).all(|j| self.q[i][j] == -self.p[i][j].clone()));
        let pairing = self.pairs.len() == 6
            && self.pairs.iter().all(|e| {
                let mut all = [e.r, e.s, e.t, e.u];
                all.sort_unstable();
                all == [1, 2, 3, 4] && e.r < e.s && e.t < e.u
            });
        let same_face = self.pairs.iter().all(|e| {
            let mid_p: Vec<Rational> = (0..3).map(|i| &self.p(e.r)[i] + &self.p(e.s)[i]).collect();
            let mid_q: Vec<Rational> = (0..3).map(|i| &self.q(e.t)[i] + &self.q(e.u)[i]).collect();
            mid_p == mid_q
        });
        neg && pairing && same_face
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanism::frames::{edge_pairs, vertex, Frame, EDGE_LENGTH_SQUARED};

    #[test]
    fn cube_is_the_paper_frames() {
        let m = Mechanism::cube();
        assert!(m.is_valid());
        for i in 1..=4 {
            let p = vertex(Frame::P, i).map(Rational::from);
            let q = vertex(Frame::Q, i).map(Rational::from);
            assert_eq!(m.p(i), &p, "P{i}");
            assert_eq!(m.q(i), &q, "Q{i}");
        }
        assert_eq!(m.edge_pairs(), edge_pairs().as_slice());
        for (t, u) in m.edges() {
            assert_eq!(m.edge_length_squared(t, u), Rational::from(EDGE_LENGTH_SQUARED));
        }
    }

    #[test]
    fn boxes_are_valid_and_bad_boxes_rejected() {
        let b = Mechanism::boxed(Rational::from(2), Rational::from(3), Rational::from(5)).unwrap();
        assert!(b.is_valid());
        assert_ne!(b, Mechanism::cube());
        assert_eq!(b.edge_length_squared(1, 2), Rational::from(4 + 9));
        assert!(Mechanism::boxed(Rational::from(0), Rational::from(1), Rational::from(1)).is_none());
        assert!(Mechanism::boxed(Rational::from(-1), Rational::from(1), Rational::from(1)).is_none());
    }
}
