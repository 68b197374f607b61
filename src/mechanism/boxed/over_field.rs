//! A box whose half-sizes lie in a quadratic number field K = Q(√d)
//! (issue #23 item 2: "a box with √2 sizes is a mechanism over Q(√2)"):
//! its linear model over K ([`crate::mechanism::manifold::number_field`])
//! from the box's frames with half-sizes p + r·s (s = √d), and the one case
//! analysis by rank over K, in the original coordinates (w, x, y, z) —
//! no descent, no scaling.
//!
//! **The proofs.** On every kept component a normal-form chart over K
//! ([`chart_over`]: S = Q[w, x, y, z, t…, s], q = (w, x, y, z), the ideal
//! the component's prime, which holds s² − d): the translation derived by
//! Cramer's rule on the frames' rows over K ([`super::proofs::prove`],
//! the box pipeline's one proof), reduced modulo the prime, and the twelve
//! residual numerators of [`super::geometry::frame_residuals`] (the
//! frames with coordinates p + r·s) reduced to zero modulo the prime's
//! basis; every (rank + 1)-minor of A reduces to zero there and the
//! chosen rank-minor (in the denominator) does not. The prime is a Gröbner basis of the ideal over K, so
//! its normal form decides membership: a residual that reduces to zero is
//! zero on the component over K, at s = +√d in particular. A wrong frame
//! (a wrong half-size) leaves a nonzero residual, named
//! ([`FieldComponent::proof_text`]).
//!
//! Canonical form: the components in the order of the case analysis
//! (rank descending, dimension descending, text); each prime printed as
//! its reduced basis in Q[w, x, y, z, s] (block order, s = +√d, s² − d
//! last).

use super::geometry::{frame_rows, Frames};
use super::proofs::{prove, Chart, ComponentProof};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::mechanism::field_mechanism::FieldMechanism;
use crate::mechanism::manifold::components::shape_name_by;
use crate::mechanism::manifold::number_field::{case_analysis_over, model_over};
use crate::mechanism::manifold::strata::{CaseAnalysis, Reality, StratumComponent};
use crate::mechanism::manifold::{LinearModel, ManifoldBudget};
use crate::mechanism::Vec3;
use crate::poly::factor;
use crate::poly::groebner::decompose::Params;
use crate::poly::groebner::quadratic::Quadratic;
use crate::poly::{Poly, PolyRing};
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
    /// The frames (P, Q and the pairs) with coordinates p + r·s in the
    /// model's ring: what the proofs substitute into.
    pub frames: Frames<Q::Elem>,
    /// The kept components of `cases`, in its order, each with its
    /// translation over K and its proof ([`OverFieldAnalysis::prove_on`]
    /// on `frames`).
    pub components: Vec<FieldComponent<Q>>,
}

/// One kept component of an analysis over K: its computed shape, the
/// dimension split, the rank, whether it passes through BP, and the
/// translation derived over K with its proof (see the module
/// documentation).
#[derive(Clone, Debug)]
pub struct FieldComponent<Q: RationalField> {
    /// A name from its computed shape ([`shape_name_by`], degrees in
    /// w, x, y, z; s a constant of K, s² − d left out).
    pub name: String,
    /// The dimension of its set of rotations (projective).
    pub rotation_dimension: usize,
    /// The dimension of the translations at a generic rotation (3 − rank).
    pub translation_dimension: usize,
    /// rotation_dimension + translation_dimension.
    pub dimension: usize,
    /// The generic rank of A.
    pub rank: usize,
    /// Whether its rotations contain the identity q = (1, 0, 0, 0) at
    /// s = +√d (BP): every generator vanishes there, exactly in K.
    pub through_bp: bool,
    /// The translation over K and the twelve residuals modulo the prime.
    pub proof: ComponentProof<Q>,
}

impl<Q: RationalField> FieldComponent<Q> {
    /// Whether the proof holds: rank exact, the denominator nonzero and
    /// all twelve residuals zero modulo the prime.
    pub fn proved(&self) -> bool {
        self.proof.holds()
    }
    /// One sentence on the proof: that it holds, or what fails (the
    /// nonzero residuals by name: the counterexample).
    pub fn proof_text(&self) -> String {
        let p = &self.proof;
        if p.holds() {
            return "the twelve residuals of b reduce to zero modulo the prime (rank exact, denominator nonzero modulo the prime)".into();
        }
        let bad: Vec<String> = p
            .residuals
            .iter()
            .filter(|(_, r)| !r.is_zero())
            .map(|(n, r)| format!("{n}: {}", p.chart.ring.fmt_elem(r)))
            .collect();
        format!(
            "the proof does not hold (rank exact: {}, denominator nonzero: {}, nonzero residuals modulo the prime: [{}])",
            p.rank_exact,
            !p.den.is_zero(),
            bad.join("; ")
        )
    }
}

/// The names of the free translation coordinates of a chart over K
/// (s is the root's).
const FREE_NAMES: [&str; 3] = ["t1", "t2", "t3"];

/// The normal-form chart over K of the kept component `c` of a model over
/// K: S = Q[w, x, y, z, t1…, s] ([`Quadratic::ring`], block order with s
/// last; t1… the 3 − rank free coordinates of B), q = (w, x, y, z), the
/// ideal the component's prime (its basis stays a Gröbner basis in S: no
/// element has a t, and the order restricted to the monomials without t
/// is the model's), `frames` mapped into S.
pub fn chart_over<Q: RationalField>(
    field: &Quadratic,
    model: &LinearModel<Q>,
    frames: &Frames<Q::Elem>,
    c: &StratumComponent<Q::Elem>,
) -> Result<Chart<Q>> {
    let r = &model.ring;
    let n = r.nvars();
    let nfree = 3 - c.rank;
    let mut names: Vec<&str> = r.vars()[..n - 1].iter().map(|v| v.as_str()).collect();
    names.extend(&FREE_NAMES[..nfree]);
    let ring = field.ring(r.coeff().clone(), &names, &r.vars()[n - 1])?;
    let m = ring.nvars();
    let images: Vec<Poly<Q::Elem>> = (0..n - 1).map(|i| ring.gen(i)).chain([ring.gen(m - 1)]).collect();
    let up = |p: &Poly<Q::Elem>| r.substitute(p, &ring, &images);
    let ideal = c.piece.prime.basis.iter().map(up).collect::<Result<Vec<_>>>()?;
    let frames = frames.map(up)?;
    let q = std::array::from_fn(|i| ring.gen(i));
    Ok(Chart { q, frames, ideal, free: (n - 1..n - 1 + nfree).collect(), rank: c.rank, conic: None, ring })
}

/// Whether the prime with basis `basis` (in Q[w, x, y, z, s]) holds BP at
/// s = +√d: every generator at q = (1, 0, 0, 0), reduced modulo s² − d,
/// is zero (a + b·s = 0 in K iff a = b = 0).
fn through_bp<Q: RationalField>(field: &Quadratic, r: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Result<bool> {
    let n = r.nvars();
    let images: Vec<Poly<Q::Elem>> = (0..n)
        .map(|i| {
            if i == 0 {
                r.one()
            } else if i == n - 1 {
                r.gen(i)
            } else {
                r.zero()
            }
        })
        .collect();
    for g in basis {
        if !field.reduce_s(r, &r.substitute(g, r, &images)?)?.is_zero() {
            return Ok(false);
        }
    }
    Ok(true)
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
    let mut an = OverFieldAnalysis { field, label, model, cases, frames, components: Vec::new() };
    an.components = an.prove_on(&an.frames)?;
    Ok(an)
}

impl<Q: RationalField> OverFieldAnalysis<Q> {
    /// Whether every kept component and hole is certified prime over K and
    /// reality is decided everywhere (an exact real point at s = +√d on
    /// every kept component, a checked certificate or n2 on every
    /// discarded one).
    pub fn decided(&self) -> Result<bool> {
        Ok(self.cases.certified && self.cases.reality_decided(&self.model)?)
    }
    /// The kept components of the case analysis with their translations
    /// over K, each proved against `frames` (the analysis's own, or — in
    /// the negative controls — wrong ones, which a proof rejects).
    pub fn prove_on(&self, frames: &Frames<Q::Elem>) -> Result<Vec<FieldComponent<Q>>> {
        let r = &self.model.ring;
        let nx = Params { nx: r.nvars() - 1 };
        let rel = self.field.relation(r);
        self.cases
            .components
            .iter()
            .map(|c| {
                let p = &c.piece.prime;
                let main: Vec<Poly<Q::Elem>> = p.basis.iter().filter(|g| **g != rel).cloned().collect();
                let name = shape_name_by(r, &main, p.dimension, c.rank, |g| Some(u64::from(nx.x_degree(r, g))));
                let rotation_dimension = p.dimension.saturating_sub(1);
                Ok(FieldComponent {
                    name,
                    rotation_dimension,
                    translation_dimension: 3 - c.rank,
                    dimension: rotation_dimension + 3 - c.rank,
                    rank: c.rank,
                    through_bp: through_bp(&self.field, r, &p.basis)?,
                    proof: prove(&chart_over(&self.field, &self.model, frames, c)?)?,
                })
            })
            .collect()
    }
    /// Whether every kept component's proof holds (one proof per kept
    /// component).
    pub fn components_proved(&self) -> bool {
        self.components.len() == self.cases.components.len() && self.components.iter().all(|c| c.proved())
    }
    /// Whether some component's proof fails (a refuted translation; the
    /// front ends exit 1).
    pub fn failed(&self) -> bool {
        self.components.iter().any(|c| !c.proved())
    }
    /// Whether everything is proved: [`Self::decided`] and
    /// [`Self::components_proved`].
    pub fn proved(&self) -> Result<bool> {
        Ok(self.decided()? && self.components_proved())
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
        for (i, (c, fc)) in self.cases.components.iter().zip(&self.components).enumerate() {
            let p = &c.piece.prime;
            out += &format!(
                "{}. {}: {} (dim {} = {} + {}, rank {}, through BP: {}, certified prime over K: {}, holes: {})\n   real: {}\n   translation over K (Cramer, modulo the prime): {}\n   proof: {}\n",
                i + 1,
                fc.name,
                p.to_text(r),
                fc.dimension,
                fc.rotation_dimension,
                fc.translation_dimension,
                fc.rank,
                if fc.through_bp { "yes" } else { "no" },
                p.certified && c.holes.iter().all(|h| h.prime.certified),
                c.holes.len(),
                c.piece.reality_text(),
                fc.proof.translation_text(),
                fc.proof_text()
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
        out += &format!(
            "every component proved (the twelve residuals zero modulo its prime): {}\n",
            self.components_proved()
        );
        Ok(out)
    }
}
