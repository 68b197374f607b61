//! A mechanism over a real quadratic number field K = Q(√d) (issue #23
//! items 1 and 2): two rigid frames whose vertex coordinates are p + r·√d
//! (p, r rational, d ≥ 2 squarefree, √d the positive root), with edge
//! pairs as for [`Mechanism`]. A box with half-sizes (√2, √2, 1) is one.
//!
//! Validated at the start pose exactly in K ([`NumberField::sqrt`]) by the
//! checks of [`Mechanism::new`] ([`frame_defects`]): every pair coplanar,
//! no paired edge degenerate, no pair twice, every index a vertex; every
//! defect listed at once.
//!
//! Canonical form: vertices indexed from 1 (stored 0-based), each
//! coordinate `[p, r]` for p + r·√d; edge pairs sorted, no pair twice.

use super::frames::EdgePair;
use super::linkage::{frame_defects, Defect};
use crate::field::{NumberField, QMal, Ring};
use crate::poly::groebner::quadratic::Quadratic;
use malachite_q::Rational;

/// A coordinate p + r·√d: `[p, r]`.
pub type FieldCoord = [Rational; 2];

/// A point with coordinates in K.
pub type FieldPoint = [FieldCoord; 3];

/// A validated mechanism over Q(√d) (see the module documentation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldMechanism {
    field: Quadratic,
    p: Vec<FieldPoint>,
    q: Vec<FieldPoint>,
    pairs: Vec<EdgePair>,
}

/// p + r·√d in K.
fn lift(kf: &NumberField<QMal>, [p, r]: &FieldCoord) -> Vec<Rational> {
    kf.add(&kf.from_base(p.clone()), &kf.mul(&kf.from_base(r.clone()), &kf.gen()))
}

/// det[a, b, c] (columns) in K.
fn det(
    kf: &NumberField<QMal>,
    a: &[Vec<Rational>; 3],
    b: &[Vec<Rational>; 3],
    c: &[Vec<Rational>; 3],
) -> Vec<Rational> {
    let minor = |i: usize, j: usize| kf.sub(&kf.mul(&b[i], &c[j]), &kf.mul(&b[j], &c[i]));
    kf.add(&kf.sub(&kf.mul(&a[0], &minor(1, 2)), &kf.mul(&a[1], &minor(0, 2))), &kf.mul(&a[2], &minor(0, 1)))
}

impl FieldMechanism {
    /// The mechanism over Q(√d) of frames `p` and `q` with the pairs
    /// `pairs`, checked at the start pose exactly in K (see the module
    /// documentation). `Err` lists every defect; a radicand that is not a
    /// squarefree integer ≥ 2 is [`Defect::Field`].
    pub fn new(d: i64, p: Vec<FieldPoint>, q: Vec<FieldPoint>, pairs: Vec<EdgePair>) -> Result<Self, Vec<Defect>> {
        let field = match Quadratic::new(d) {
            Ok(f) if d >= 2 => f,
            _ => return Err(vec![Defect::Field { what: format!("sqrt({d}) does not give a real quadratic field") }]),
        };
        let kf = NumberField::sqrt(QMal, d).map_err(|e| vec![Defect::Field { what: e.to_string() }])?;
        let up = |v: &FieldPoint| -> [Vec<Rational>; 3] { std::array::from_fn(|i| lift(&kf, &v[i])) };
        let coplanarity = |pr: &FieldPoint, ps: &FieldPoint, qt: &FieldPoint, qu: &FieldPoint| {
            let (pr, ps, qt, qu) = (up(pr), up(ps), up(qt), up(qu));
            let sub = |a: &[Vec<Rational>; 3], b: &[Vec<Rational>; 3]| -> [Vec<Rational>; 3] {
                std::array::from_fn(|i| kf.sub(&a[i], &b[i]))
            };
            let v = det(&kf, &sub(&ps, &pr), &sub(&qt, &pr), &sub(&qu, &pr));
            (!kf.is_zero(&v)).then(|| kf.fmt_elem(&v))
        };
        let (pairs, defects) = frame_defects(&p, &q, &pairs, &coplanarity);
        if !defects.is_empty() {
            return Err(defects);
        }
        Ok(FieldMechanism { field, p, q, pairs })
    }
    /// The field Q(√d).
    pub fn field(&self) -> Quadratic {
        self.field
    }
    /// The number of vertices of P.
    pub fn p_count(&self) -> usize {
        self.p.len()
    }
    /// The number of vertices of Q.
    pub fn q_count(&self) -> usize {
        self.q.len()
    }
    /// Pi (1-based). Panics when out of range (a caller bug).
    pub fn p(&self, index: usize) -> &FieldPoint {
        &self.p[index - 1]
    }
    /// Qi (1-based). Panics when out of range (a caller bug).
    pub fn q(&self, index: usize) -> &FieldPoint {
        &self.q[index - 1]
    }
    /// The edge pairs, sorted.
    pub fn edge_pairs(&self) -> &[EdgePair] {
        &self.pairs
    }
    /// Whether the invariants hold (re-validating a copy).
    pub fn is_valid(&self) -> bool {
        FieldMechanism::new(self.field.d(), self.p.clone(), self.q.clone(), self.pairs.clone()).as_ref() == Ok(self)
    }
    /// A coordinate as text: `p`, `r*sqrt(d)`, `p + r*sqrt(d)` (the
    /// canonical form of K's elements, printed in
    /// [`NumberField::sqrt`]'s name).
    pub fn coord_text(&self, c: &FieldCoord) -> String {
        match NumberField::sqrt(QMal, self.field.d()) {
            Ok(kf) => kf.fmt_elem(&lift(&kf, c)),
            Err(_) => format!("{} + {}*sqrt({})", c[0], c[1], self.field.d()),
        }
    }
}
