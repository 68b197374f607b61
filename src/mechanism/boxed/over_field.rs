//! A box whose half-sizes lie in a quadratic number field K = Q(√d)
//! (issue #23 item 2: "a box with √2 sizes is a mechanism over Q(√2)"):
//! its linear model over K ([`crate::mechanism::manifold::number_field`])
//! from the box's frames with half-sizes p + r·s (s = √d), and the one case
//! analysis by rank over K, in the original coordinates (w, x, y, z) —
//! no descent, no scaling.
//!
//! Canonical form: the components in the order of the case analysis
//! (rank descending, dimension descending, text); each prime printed as
//! its reduced basis in Q[w, x, y, z, s] (block order, s = +√d, s² − d
//! last).

use super::geometry::{frame_rows, Frames};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::mechanism::field_mechanism::FieldMechanism;
use crate::mechanism::manifold::number_field::{case_analysis_over, model_over};
use crate::mechanism::manifold::strata::{CaseAnalysis, Reality};
use crate::mechanism::manifold::{LinearModel, ManifoldBudget};
use crate::mechanism::Vec3;
use crate::poly::factor;
use crate::poly::groebner::quadratic::Quadratic;
use crate::poly::Poly;
use std::cmp::Ordering;

/// A half-size p + r·√d (p, r rational): `[p, r]`.
pub type FieldSize<E> = [E; 2];

/// The analysis over K of a mechanism with coordinates in K (a box with
/// half-sizes in K, or any [`FieldMechanism`]).
#[derive(Clone, Debug)]
pub struct OverFieldAnalysis<Q: RationalField> {
    /// The field Q(√d).
    pub field: Quadratic,
    /// What was analysed, as text (`box with half-sizes (…)`, or a file's
    /// label).
    pub label: String,
    /// The linear model over K, in (w, x, y, z, s).
    pub model: LinearModel<Q>,
    /// The case analysis by rank over K.
    pub cases: CaseAnalysis<Q::Elem>,
}

/// Whether p + r·√d > 0 (d > 0): compare p² with d·r² when the signs differ.
fn positive<Q: RationalField>(k: &Q, d: i64, [p, r]: &FieldSize<Q::Elem>) -> bool {
    let (sp, sr) = (k.sign(p), k.sign(r));
    let dr2 = k.mul(&k.from_i64(d), &k.mul(r, r));
    let p2 = k.mul(p, p);
    match (sp, sr) {
        (Ordering::Greater, Ordering::Less) => k.cmp(&p2, &dr2) == Ordering::Greater,
        (Ordering::Less, Ordering::Greater) => k.cmp(&dr2, &p2) == Ordering::Greater,
        (Ordering::Less, _) | (_, Ordering::Less) | (Ordering::Equal, Ordering::Equal) => false,
        _ => true,
    }
}

/// The text of p + r·√d: `p`, `r*sqrt(d)`, `p + r*sqrt(d)`.
pub fn size_text<Q: RationalField>(k: &Q, d: i64, [p, r]: &FieldSize<Q::Elem>) -> String {
    let root = format!("sqrt({d})");
    let rt = if k.is_zero(&k.sub(r, &k.one())) { root.clone() } else { format!("{}*{root}", k.fmt_elem(r)) };
    match (k.is_zero(p), k.is_zero(r)) {
        (_, true) => k.fmt_elem(p),
        (true, false) => rt,
        (false, false) => format!("{} + {rt}", k.fmt_elem(p)),
    }
}

/// The box with half-sizes `half` (each p + r·√d, positive) analysed over
/// K = Q(√d) within `budget` (see the module documentation). d must be
/// positive (a real box).
pub fn analyse_field_box<Q: RationalField>(
    coeff: Q,
    field: Quadratic,
    half: &[FieldSize<Q::Elem>; 3],
    budget: &ManifoldBudget,
) -> Result<OverFieldAnalysis<Q>> {
    let k = coeff.clone();
    if field.d() < 0 {
        return Err(Error::Unsupported { what: format!("a box over Q(sqrt({})): not a real field", field.d()) });
    }
    for (i, h) in half.iter().enumerate() {
        if !positive(&k, field.d(), h) {
            return Err(Error::Unsupported {
                what: format!("half-size a{} = {} is not positive", i + 1, size_text(&k, field.d(), h)),
            });
        }
    }
    let label = format!(
        "box with half-sizes ({})",
        half.iter().map(|h| size_text(&k, field.d(), h)).collect::<Vec<_>>().join(", ")
    );
    analyse_frames(coeff, field, label, budget, |ring| {
        let s = ring.gen(4);
        let h: Vec3<Q::Elem> =
            std::array::from_fn(|j| ring.add(&ring.constant(half[j][0].clone()), &ring.scale(&s, &half[j][1])));
        Frames::of_box(ring, &h)
    })
}

/// A mechanism over Q(√d) (a validated [`FieldMechanism`], e.g. from a
/// file) analysed over K within `budget`; `label` names it.
pub fn analyse_field_mechanism<Q: RationalField>(
    coeff: Q,
    m: &FieldMechanism,
    label: &str,
    budget: &ManifoldBudget,
) -> Result<OverFieldAnalysis<Q>> {
    analyse_frames(coeff, m.field(), label.to_string(), budget, |ring| {
        let k = ring.coeff();
        let s = ring.gen(4);
        let c = |v: &crate::mechanism::field_mechanism::FieldPoint| -> Vec3<Q::Elem> {
            std::array::from_fn(|i| {
                ring.add(&ring.constant(k.from_rational(&v[i][0])), &ring.scale(&s, &k.from_rational(&v[i][1])))
            })
        };
        Frames {
            p: (1..=m.p_count()).map(|i| c(m.p(i))).collect(),
            q: (1..=m.q_count()).map(|i| c(m.q(i))).collect(),
            pairs: m.edge_pairs().to_vec(),
        }
    })
}

/// The one analysis over K of the frames `frames_in` builds in the ring
/// Q[w, x, y, z, s] of [`Quadratic::ring`]: their rows ([`frame_rows`]),
/// the model over K ([`model_over`]) and the case analysis by rank over K.
fn analyse_frames<Q: RationalField>(
    coeff: Q,
    field: Quadratic,
    label: String,
    budget: &ManifoldBudget,
    frames_in: impl FnOnce(&crate::poly::PolyRing<Q>) -> Frames<Q::Elem>,
) -> Result<OverFieldAnalysis<Q>> {
    let ring = field.ring(coeff, &["w", "x", "y", "z"], "s")?;
    let frames = frames_in(&ring);
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    let names: Vec<String> = frames.pairs.iter().map(|p| p.name()).collect();
    let rows = frame_rows(&ring, &frames, &q).into_iter().zip(names).map(|((a, c), n)| (n, a, c)).collect();
    let model = model_over(&field, ring, rows)?;
    let fb = budget.factor();
    let f = |r: &crate::poly::PolyRing<Q>, p: &Poly<Q::Elem>| factor::factor_with(r, p, &fb);
    let cases = case_analysis_over(&field, &model, &f, &budget.groebner())?;
    Ok(OverFieldAnalysis { field, label, model, cases })
}

impl<Q: RationalField> OverFieldAnalysis<Q> {
    /// Whether every kept component and hole is certified prime over K and
    /// reality is decided everywhere (an exact real point at s = +√d on
    /// every kept component, a checked certificate or n2 on every
    /// discarded one).
    pub fn decided(&self) -> Result<bool> {
        Ok(self.cases.certified && self.cases.reality_decided(&self.model)?)
    }
    /// The analysis as text: one line per component (shape, prime over K,
    /// dimension, rank, certification, real point, holes), then what was
    /// set aside.
    pub fn text(&self) -> Result<String> {
        let r = &self.model.ring;
        let mut out = format!(
            "{} over K = Q(sqrt({d})), s = +sqrt({d}), ideals in Q[w, x, y, z, s] with s^2 - {d}\n",
            self.label,
            d = self.field.d()
        );
        out += &format!("{} components:\n", self.cases.components.len());
        for (i, c) in self.cases.components.iter().enumerate() {
            let p = &c.piece.prime;
            out += &format!(
                "{}. {}: {} (dim {} = {} + {}, rank {}, certified prime over K: {}, holes: {})\n   real: {}\n",
                i + 1,
                kind(p.dimension),
                p.to_text(r),
                p.dimension.saturating_sub(1) + 3 - c.rank,
                p.dimension.saturating_sub(1),
                3 - c.rank,
                c.rank,
                p.certified && c.holes.iter().all(|h| h.prime.certified),
                c.holes.len(),
                c.piece.reality_text()
            );
        }
        let only = self.cases.discarded.iter().filter(|(_, p)| p.reality == Reality::OnlyOrigin).count();
        out += &format!("discarded: {only} pieces with n2 in the prime (no real rotation)");
        let cert = self.cases.discarded.len() - only;
        if cert > 0 {
            out += &format!(", {cert} by a certificate");
        }
        out += "\n";
        out += &format!("decided (primes certified over K, reality decided): {}\n", self.decided()?);
        Ok(out)
    }
}

/// The kind of a component by the dimension of its rotations: `curve of
/// rotations` (its ideal, printed beside it, says which).
fn kind(dimension: usize) -> String {
    match dimension.saturating_sub(1) {
        0 => "point of rotations".to_string(),
        1 => "curve of rotations".into(),
        2 => "surface of rotations".into(),
        d => format!("{d}-fold of rotations"),
    }
}
