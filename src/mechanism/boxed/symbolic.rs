//! A box with symbolic sizes (issue #12 §1, §4): `"a, b, c"`, `"1, 1, c"`.
//!
//! What is computed, and how (labelled in every output):
//!
//! - *The component list over Q(a1, a2, a3), computed*: the case analysis
//!   of [`super::function_field`] with the half-sizes as parameters
//!   (Gröbner bases in the block order (w, x, y, z) ≫ a, factors over Q in
//!   all variables, primes certified over Q(a)); every decomposition is
//!   proved complete over Q(a) (each prime contains its generators, the
//!   products of the primes' generators lie in the radical: Rabinowitsch
//!   with parameters). Never by specialisation.
//! - *Special cases, derived*: the irreducible factors in Q[a] of every
//!   leading coefficient, dropped content, unit-ideal and radical witness
//!   and deciding remainder of that computation that can vanish at
//!   positive sizes; each linear one is substituted and analysed the same
//!   way over the smaller function field (recursively), each nonlinear one
//!   is listed as not analysed.
//! - *Cross-check by specialisation*: the numeric pipeline
//!   ([`super::analyse`]) at [`SPECIALISATIONS`] seeded random boxes with
//!   pairwise distinct sizes; every numeric component must be the
//!   specialisation (reduced Gröbner basis) of a component over Q(a) of the
//!   same rank. The numeric components give the names and the closed
//!   forms; a component over Q(a) with no numeric counterpart is reported
//!   with an exact real point where one is found
//!   ([`super::function_field::real_point_by_squares`]). The old search of
//!   coincidences of sizes (two names equal, a name equal to a numeric
//!   entry, all equal) by specialisation is kept as a second cross-check
//!   (`cross_check`).
//! - *Closed forms proved for every box*: on each component with a
//!   size-independent linear rotation ideal, the chart of
//!   [`super::chart_of`] is rebuilt over Q[params, s, a1, a2, a3] (the
//!   half-sizes as variables) and [`super::proofs::prove`] checks that all
//!   twelve residual numerators are the zero polynomial there: the derived
//!   translation, a formula in the sizes, holds identically for every box.
//!   Every other component over Q(a) (no chart over the sizes: the generic
//!   box's curve on two quadrics, of genus 1; a conic whose rational point
//!   depends on the sizes), and every extra component of a derived special
//!   case, is proved by [`super::curve`]: the translation derived over
//!   Q(a)[q] and the twelve residual numerators reduced to zero modulo its
//!   prime over Q(a) (normal forms), for every box off the special
//!   conditions.
//!
//! Canonical form: names in order of appearance; the half-size variable of
//! the size at position i (1-based) of a name's first appearance is `ai`;
//! special cases in the order: pairs of names, names against numbers, all
//! equal.

use super::curve::{prove_on_field, FieldCurve};
use super::function_field::{self, FieldAnalysis, FieldComponent, ParamBox};
use super::geometry::Frames;
use super::proofs::{prove, Chart, ComponentProof, Method};
use super::{analyse as analyse_numeric, BoxAnalysis, BoxSpec, Size};
use crate::error::Result;
use crate::field::{QMal, RationalField, Ring};
use crate::mechanism::manifold::components::ComponentId;
use crate::mechanism::manifold::ManifoldBudget;
use crate::mechanism::memo::Memo;
use crate::poly::groebner::decompose::CoefficientDomain;
use crate::poly::{Order, PolyRing};
use crate::rng::SplitMix64;
use malachite_q::Rational;
use rayon::prelude::*;
use serde::Serialize;

/// How many random boxes the generic list is computed at.
pub const SPECIALISATIONS: usize = 3;

/// The seed of the specialisations (fixed: the run is reproducible).
pub const SEED: u64 = 0x5B0C_0012;

/// A component of the generic list.
#[derive(Clone, Debug, Serialize)]
pub struct SymbolicComponent {
    /// Its name.
    pub name: String,
    /// Its rotation ideal when the same at every specialisation, else
    /// `None` (see `rotations_at`).
    pub rotations: Option<Vec<String>>,
    /// The ideal at each specialisation, for a size-dependent component.
    pub rotations_at: Vec<Vec<String>>,
    /// Dimension of the rotations.
    pub rotation_dimension: usize,
    /// Dimension of the translations at a generic rotation.
    pub translation_dimension: usize,
    /// The total dimension.
    pub dimension: usize,
    /// Real at every specialisation.
    pub real: bool,
    /// Through BP at every specialisation.
    pub through_bp: bool,
    /// The translation in the sizes, where unique and proved for every box.
    pub translation: Option<String>,
    /// The same in LaTeX.
    #[serde(skip)]
    pub translation_latex: Option<String>,
    /// The quaternion of the proved closed form.
    #[serde(skip)]
    pub quaternion: Option<String>,
    /// How it is proved (serialized as `{"holds", "method"}`; the front
    /// end writes the sentence with the computed verdict).
    pub proof: SymbolicProof,
    /// For a component over Q(a) with no numeric counterpart: an exact real
    /// point at the first specialisation, when one is found.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub real_point: Option<String>,
    /// For a normal-form proof over Q(a): the minor of A the translation
    /// is derived from (`rows 1, 2, 3 and columns 1, 2, 3 of A`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub minor: Option<String>,
    /// For a failed proof: the first residual whose normal form is not
    /// zero, and that normal form (the counterexample).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub counterexample: Option<String>,
    /// For a normal-form proof over Q(a): the translation of least degree
    /// in q found and checked there ([`super::least_params`]); when its
    /// check holds, `translation` is this form.
    #[serde(rename = "least_degree_translation", skip_serializing_if = "Option::is_none")]
    pub least: Option<SymbolicLeast>,
    /// Where `least` is set: the derivation's Cramer quotient (the form
    /// `proof` proves) and the minor it came from.
    #[serde(rename = "cramer_translation", skip_serializing_if = "Option::is_none")]
    pub cramer: Option<CramerForm>,
}

/// The least degree form over Q(a) of a component's translation and its
/// check ([`super::least_params::FieldLeast`]), for the reports.
#[derive(Clone, Debug, Serialize)]
pub struct SymbolicLeast {
    /// `b = (N1, N2, N3) / (D)` in the half-sizes.
    pub text: String,
    /// The same in LaTeX.
    pub latex: String,
    /// The degree of N and D in q.
    pub degree: u32,
    /// The parameter point where its support was found (how it was found;
    /// the check below is what proves it).
    pub support_found_at: Vec<String>,
    /// Its check over Q(a) ([`SymbolicProof::LeastNormalForm`], or
    /// `Failed`: then `translation` stays the Cramer quotient).
    pub proof: SymbolicProof,
    /// For a rejected candidate: the first residual whose normal form is
    /// not zero, and that normal form.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub counterexample: Option<String>,
}

/// The translation as derived (Cramer's rule on a minor of A), kept next
/// to its least degree form.
#[derive(Clone, Debug, Serialize)]
pub struct CramerForm {
    /// `b = (N1, N2, N3) / (D)` in the half-sizes.
    pub text: String,
    /// The same in LaTeX.
    pub latex: String,
    /// The degree of the numerators in q.
    pub numerator_degree: u32,
    /// The degree of the denominator in q.
    pub denominator_degree: u32,
    /// The minor of A it is derived from.
    pub minor: String,
}

/// How a component of the symbolic box is proved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolicProof {
    /// The derived closed form is an identity in the half-sizes: it holds
    /// for every box.
    Identity,
    /// The derived translation's twelve residual numerators reduce to zero
    /// modulo the component's prime over Q(a) (pseudo-division normal
    /// forms, [`super::curve`]): it holds for every box off the special
    /// conditions, wherever the denominator does not vanish.
    NormalForm,
    /// The least degree form of a translation ([`SymbolicLeast`]): its
    /// twelve residual numerators reduce to zero modulo the component's
    /// prime over Q(a) and its denominator does not.
    LeastNormalForm,
    /// Proved at each specialisation only (normal form modulo the rotation
    /// ideal, or an identity per box).
    PerSpecialisation,
    /// No closed form attempted: a component over Q(a) the numeric
    /// pipeline does not list (no chart); not proved.
    NotProved,
    /// A proof failed.
    Failed,
}

impl SymbolicProof {
    /// Whether the component's proof holds for every box: `Some(true)`
    /// for a proof (an identity, or normal forms over Q(a)), `Some(false)`
    /// for a failed one, `None` where none was made for every box — no
    /// proof at all, or a proof at the sampled specialisations only (which
    /// is no proof for every box, issue #24 section 5). The front end turns
    /// this into the verdict word (`proof::decide`); this layer never
    /// writes one.
    pub fn holds(&self) -> Option<bool> {
        match self {
            SymbolicProof::Identity | SymbolicProof::NormalForm | SymbolicProof::LeastNormalForm => Some(true),
            SymbolicProof::Failed => Some(false),
            SymbolicProof::PerSpecialisation | SymbolicProof::NotProved => None,
        }
    }
    /// How, written after the verdict word (so it begins with its
    /// separator): `: identity in the half-sizes …`, ` over Q(a): …`.
    pub fn method(&self) -> &'static str {
        match self {
            SymbolicProof::Identity => ": identity in the half-sizes (all twelve residual numerators are the zero polynomial of Q[parameters, a]), for every box",
            SymbolicProof::NormalForm => " over Q(a): all twelve residual numerators reduce to zero modulo the component's prime over the function field (pseudo-division normal forms), for every box off the special conditions, wherever the denominator does not vanish",
            SymbolicProof::LeastNormalForm => " over Q(a): its twelve residual numerators reduce to zero modulo the component's prime over the function field and its denominator does not (pseudo-division normal forms), for every box off the special conditions, wherever the denominator does not vanish",
            SymbolicProof::PerSpecialisation => " at each specialisation (normal form modulo the rotation ideal); no proof for every box",
            SymbolicProof::NotProved => ": no chart over the function field and no normal-form proof",
            SymbolicProof::Failed => ": a residual numerator does not reduce to zero (counterexample below)",
        }
    }
    /// The sentence `{verdict}{method}`, the verdict word given by the
    /// caller's `verdict` from [`SymbolicProof::holds`].
    pub fn sentence(&self, verdict: &dyn Fn(Option<bool>) -> String) -> String {
        format!("{}{}", verdict(self.holds()), self.method())
    }
}

/// How the JSON carries a [`SymbolicProof`] until the front end renders
/// it (`{"holds": …, "method": …}`; the CLI replaces it by the sentence).
impl Serialize for SymbolicProof {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("SymbolicProof", 2)?;
        st.serialize_field("holds", &self.holds())?;
        st.serialize_field("method", self.method())?;
        st.end()
    }
}

/// A special case derived over Q(a): a condition on the sizes where the
/// computation may not specialise, and the analysis there.
#[derive(Clone, Debug, Serialize)]
pub struct DerivedCase {
    /// The full condition in the half-sizes, one equation an entry
    /// (`a1 - a2 = 0`; a nested case also lists its parents' equations
    /// first: `a1 - a2 = 0`, `a1 - a3 = 0`, that is a1 = a2 = a3), as
    /// every formula of the report: the legend [`half_size_legend`] at its
    /// top says how they map to the box's names.
    pub condition: Vec<String>,
    /// Whether it was analysed over its own function field.
    pub analysed: bool,
    /// Proved there (complete, certified, all its own cases analysed — its
    /// special points as the boxes over Q(√2) —, and each of its extra
    /// components proved by normal forms): what the verdict counts.
    pub proved: bool,
    /// How the case was decided, in words (substituted and analysed over
    /// its own function field, analysed on a rational parameterisation
    /// over Q(t : s), or why not analysed), ending with whether it is
    /// proved.
    pub decided: String,
    /// Why not analysed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// Components there that are not the specialisation of a generic one
    /// (rank, dimension, rotations over the smaller function field).
    pub components: Vec<String>,
    /// The proof of each of `components` over its own function field, in
    /// the same order (normal forms modulo its prime, [`super::curve`]).
    pub proofs: Vec<CaseProof>,
    /// Generic components that do not specialise to one there.
    pub missing: Vec<String>,
    /// Its own special cases.
    pub cases: Vec<DerivedCase>,
}

impl DerivedCase {
    /// Whether the proof of an extra component fails here or in one of its
    /// own cases (recursively).
    pub fn failed(&self) -> bool {
        self.proofs.iter().any(|p| p.proof == SymbolicProof::Failed) || self.cases.iter().any(DerivedCase::failed)
    }
}

/// The proof over the function field of a special case of a component
/// that is not the specialisation of a generic one.
#[derive(Clone, Debug, Serialize)]
pub struct CaseProof {
    /// How it is proved ([`SymbolicProof::NormalForm`] or `Failed`).
    pub proof: SymbolicProof,
    /// The derived translation (text), when proved and unique.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub translation: Option<String>,
    /// The same in LaTeX.
    #[serde(skip)]
    pub translation_latex: Option<String>,
    /// The minor of A it is derived from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub minor: Option<String>,
    /// For a failed proof: the first residual whose normal form is not
    /// zero, and that normal form.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub counterexample: Option<String>,
}

impl CaseProof {
    /// The proof of `p`: its translation where unique (rank 3), with the
    /// free parameters s1, s2 otherwise.
    fn of(p: &super::curve::FieldProof<QMal>) -> CaseProof {
        let holds = p.holds();
        CaseProof {
            proof: if holds { SymbolicProof::NormalForm } else { SymbolicProof::Failed },
            translation: holds.then(|| p.translation_text()),
            translation_latex: holds.then(|| p.translation_latex()),
            minor: holds.then(|| p.minor_text()),
            counterexample: p.counterexample().map(|(n, r)| format!("{n}: normal form {r}")),
        }
    }
}

/// The components that change on a coincidence of sizes, by
/// specialisation (the cross-check).
#[derive(Clone, Debug, Serialize)]
pub struct SpecialCase {
    /// The equalities in the half-sizes, as text (`a1 = a2`, `a3 = 1/2`).
    pub condition: Vec<String>,
    /// The box specialised (the sizes used).
    pub specialised_at: Vec<String>,
    /// Components there that are not in the generic list (name and
    /// rotations at that box).
    pub components: Vec<String>,
    /// Generic components missing there.
    pub missing: Vec<String>,
}

/// The whole symbolic analysis.
#[derive(Clone, Debug)]
pub struct SymbolicAnalysis {
    /// The box.
    pub spec: BoxSpec,
    /// The specialisations computed (generic boxes).
    pub generic_at: Vec<BoxSpec>,
    /// The generic components.
    pub components: Vec<SymbolicComponent>,
    /// Whether the specialisations agree in the list's shape.
    pub consistent: bool,
    /// The special cases.
    pub special_cases: Vec<SpecialCase>,
    /// Whether every numeric analysis behind it proved all its components.
    pub numeric_proved: bool,
    /// Whether some proof at some numeric box failed.
    pub numeric_failed: bool,
    /// How many special shapes were analysed.
    pub special_cases_tried: usize,
    /// The analysis over Q(a).
    pub field: FieldAnalysis<QMal>,
    /// Its special points (single boxes up to scale), matched with the
    /// boxes analysed over Q(√2), when the rest is proved.
    pub special: Option<function_field::SpecialBoxes<QMal>>,
    /// The special cases derived over Q(a).
    pub derived: Vec<DerivedCase>,
    /// Whether every numeric component at every specialisation is the
    /// specialisation of a component over Q(a) of the same rank.
    pub cross_check: bool,
}

/// The completeness over Q(a), for the JSON report.
#[derive(Clone, Debug, Serialize)]
pub struct CompletenessReport {
    /// Complete and certified for the generic box, every special case
    /// analysed and proved (recursively).
    pub proved: bool,
    /// Every decomposition of the generic box proved complete over Q(a).
    pub complete: bool,
    /// Every kept prime and hole of the generic box certified over Q(a).
    pub certified: bool,
    /// Boxes analysed over their function fields (generic and cases).
    pub boxes_analysed: usize,
    /// Decompositions of the generic box (each proved complete or not).
    pub decompositions: usize,
    /// What stands in the way of `proved`.
    pub missing: Vec<String>,
    /// The special points (single boxes up to scale, irrational sizes) and
    /// how each is analysed.
    pub special_points: Vec<String>,
    /// Factors set aside: no zero with positive sizes.
    pub no_positive_zero: Vec<String>,
}

/// The JSON report of a symbolic box.
#[derive(Clone, Debug, Serialize)]
pub struct SymbolicReport {
    /// The box as given.
    #[serde(rename = "box")]
    pub box_: Vec<String>,
    /// How the half-sizes a1, a2, a3 map to the box's names
    /// ([`half_size_legend`]): every condition, generator and translation
    /// of the report is in the half-sizes.
    pub half_sizes: Vec<String>,
    /// The generic components.
    pub components: Vec<SymbolicComponent>,
    /// The special shapes, derived over Q(a).
    pub special_cases: Vec<DerivedCase>,
    /// Completeness over Q(a).
    pub completeness: CompletenessReport,
    /// The coincidences of sizes by specialisation (a cross-check).
    pub cross_check: Vec<SpecialCase>,
    /// How the list was obtained (see the module doc).
    pub method: String,
}

impl SymbolicAnalysis {
    /// Whether something failed: a proof at some box, a symbolic identity,
    /// the agreement of the specialisations, the cross-check with the
    /// list over Q(a), or a completeness proof over Q(a) (exit status 1).
    pub fn failed(&self) -> bool {
        self.numeric_failed
            || !self.consistent
            || !self.cross_check
            || !self.field.complete()
            || self.components.iter().any(|c| c.proof == SymbolicProof::Failed)
            || self.derived.iter().any(DerivedCase::failed)
    }
    /// Whether everything is proved: the list over Q(a) complete and
    /// certified with every special case analysed ([`FieldAnalysis::proved`]),
    /// every component's closed form proved for every box (an identity or
    /// normal forms over Q(a); a proof at the sampled specialisations only
    /// is not one), and the cross-checks agree.
    pub fn proved(&self) -> bool {
        !self.failed()
            && self.numeric_proved
            && self.field_proved()
            && self.components.iter().all(|c| c.proof.holds() == Some(true))
    }
    /// The method line.
    pub fn method(&self) -> String {
        format!(
            "over Q({}): case analysis by rank with Groebner bases in the block order (w, x, y, z) >> ({}), factors over Q in all variables (Gauss's lemma), every decomposition proved complete over Q({}) (normal forms; Rabinowitsch with parameters); special cases derived from the polynomials of Q[{}] met; cross-checked by the numeric pipeline at {} seeded random boxes ({}), which names the components; closed forms with a linear rotation ideal proved as identities in the half-sizes, the components over Q({}) with no chart by normal forms modulo their primes over Q({})",
            self.field.box_.names.join(", "),
            self.field.box_.names.join(", "),
            self.field.box_.names.join(", "),
            self.field.box_.names.join(", "),
            self.generic_at.len(),
            self.generic_at.iter().map(|s| s.texts().join(" x ")).collect::<Vec<_>>().join("; "),
            self.field.box_.names.join(", "),
            self.field.box_.names.join(", "),
        )
    }
    /// The completeness summary.
    pub fn completeness(&self) -> CompletenessReport {
        let f = &self.field;
        let covered = self.covered_points();
        CompletenessReport {
            proved: self.field_proved(),
            complete: f.complete(),
            certified: f.certified,
            boxes_analysed: f.boxes(),
            decompositions: f.decompositions.len(),
            missing: f.missing().into_iter().filter(|m| !covered.iter().any(|c| m.starts_with(c.as_str()))).collect(),
            special_points: self.special_point_lines(),
            no_positive_zero: f.excluded.iter().map(|p| f.ring.fmt_elem(p)).collect(),
        }
    }
    /// Whether the list over Q(a) is proved for every box: proved with
    /// every special case analysed, or proved except at special points
    /// that are all single boxes proved over Q(√2).
    pub fn field_proved(&self) -> bool {
        self.field.proved() || (self.field.proved_except_points() && self.special.as_ref().is_some_and(|s| s.covered()))
    }
    /// The special points that are analysed single boxes, each as the
    /// beginning of its entry in [`FieldAnalysis::missing`].
    fn covered_points(&self) -> Vec<String> {
        let Some(sb) = &self.special else { return Vec::new() };
        sb.points
            .iter()
            .filter(|(_, hit)| hit.is_some_and(|i| sb.boxes[i].1.proved().unwrap_or(false)))
            .map(|(p, _)| format!("{} = 0 at half-sizes ({})", p.condition, p.at.join(", ")))
            .collect()
    }
    /// One line per special point: where, its size ratios, and the box it
    /// is with that box's components over Q(√2).
    pub fn special_point_lines(&self) -> Vec<String> {
        let Some(sb) = &self.special else { return Vec::new() };
        sb.points
            .iter()
            .map(|(p, hit)| {
                let what = match hit {
                    Some(i) => {
                        let an = &sb.boxes[*i].1;
                        format!(
                            "the box {} up to scale, analysed over Q(sqrt2): {} components, every obligation holds: {}",
                            function_field::SQRT2_BOXES[*i],
                            an.components.len(),
                            yes(an.proved().unwrap_or(false))
                        )
                    }
                    None => "not a box analysed over Q(sqrt2)".to_string(),
                };
                format!(
                    "{} = 0 at half-sizes ({}): size ratios [{}]: {what}",
                    p.condition,
                    p.at.join(", "),
                    p.ratios.join(", ")
                )
            })
            .collect()
    }
    /// The JSON report.
    pub fn report(&self) -> SymbolicReport {
        SymbolicReport {
            box_: self.spec.texts(),
            half_sizes: half_size_legend(&self.spec),
            components: self.components.clone(),
            special_cases: self.derived.clone(),
            completeness: self.completeness(),
            cross_check: self.special_cases.clone(),
            method: self.method(),
        }
    }
    /// Why the verdict is what it is (the words after it in the text
    /// report).
    pub fn verdict_note(&self) -> &'static str {
        if self.failed() {
            "a proof, a completeness proof or a cross-check fails"
        } else if self.proved() {
            "complete over the function field, every special case analysed, every closed form proved"
        } else if self.field.complete() {
            "complete over the function field for the generic box; some prime, special case or closed form not proved (see completeness)"
        } else {
            "completeness over the function field not proved"
        }
    }
    /// The text report; `verdict` is decided by the caller (the front end,
    /// through `proof::decide`).
    pub fn text(&self, verdict: &dyn std::fmt::Display, verdict_of: &dyn Fn(Option<bool>) -> String) -> String {
        let mut out = format!("box: {} (symbolic)\n", self.spec.texts().join(" x "));
        out += &format!(
            "half-sizes: {} (every condition, generator and translation below is in the half-sizes)\n",
            half_size_legend(&self.spec).join(", ")
        );
        out += &format!("method: {}\n", self.method());
        out += &format!("verdict: {verdict} ({})\n", self.verdict_note());
        out += &format!(
            "{} generic components over Q({}); specialisations consistent: {}; every numeric component a specialisation of one over Q(a): {}\n\n",
            self.components.len(),
            self.field.box_.names.join(", "),
            if self.consistent { "yes" } else { "NO" },
            if self.cross_check { "yes" } else { "NO" }
        );
        for c in &self.components {
            out += &format!("{}\n", c.name);
            match &c.rotations {
                Some(r) => out += &format!("  rotations: [{}]\n", r.join(", ")),
                None => {
                    for (s, r) in self.generic_at.iter().zip(&c.rotations_at) {
                        out += &format!("  rotations at {}: [{}]\n", s.texts().join(" x "), r.join(", "));
                    }
                }
            }
            out += &format!(
                "  dimension {} = {} + {}; real: {}; through BP: {}\n",
                c.dimension,
                c.rotation_dimension,
                c.translation_dimension,
                if c.real { "yes" } else { "no" },
                if c.through_bp { "yes" } else { "no" }
            );
            match (&c.quaternion, &c.translation) {
                (Some(q), Some(t)) => out += &format!("  {q}, {t}\n"),
                (None, Some(t)) => out += &format!("  q on the component (its rotations above), {t}\n"),
                _ => {}
            }
            match (&c.least, &c.cramer) {
                (Some(l), Some(cf)) => {
                    if let Some(t) = &c.translation_latex {
                        out += &format!("  LaTeX: {t}\n");
                    }
                    let role = if l.proof == SymbolicProof::LeastNormalForm {
                        "least degree translation"
                    } else {
                        "least degree candidate (rejected: the translation above is the derivation's Cramer quotient)"
                    };
                    out += &format!(
                        "  {role} (degree {} in q, support found at {}): {}\n",
                        l.degree,
                        l.support_found_at.join(", "),
                        l.proof.sentence(verdict_of)
                    );
                    if let Some(e) = &l.counterexample {
                        out += &format!("    counterexample: {e}\n");
                    }
                    out += &format!(
                        "  derived from the minor of {}: the derivation's Cramer quotient has degree {}/{} in q (it is in --format json)\n",
                        cf.minor, cf.numerator_degree, cf.denominator_degree
                    );
                }
                _ => {
                    if let Some(m) = &c.minor {
                        out += &format!("  derived from the minor of {m}\n");
                    }
                    if let Some(l) = &c.translation_latex {
                        out += &format!("  LaTeX: {l}\n");
                    }
                }
            }
            out += &format!("  proof: {}\n", c.proof.sentence(verdict_of));
            if let Some(e) = &c.counterexample {
                out += &format!("  counterexample: {e}\n");
            }
        }
        if let Some(p) = self.components.iter().find_map(|c| c.real_point.as_ref().map(|p| (c, p))) {
            out += &format!("  ({}: real point at {}: {})\n", p.0.name, self.generic_at[0].texts().join(" x "), p.1);
        }
        let cr = self.completeness();
        out += &format!(
            "\ncompleteness over Q({}): {} decompositions of the generic box, complete: {}, primes certified: {}; {} boxes analysed; proved: {}\n",
            self.field.box_.names.join(", "),
            cr.decompositions,
            yes(cr.complete),
            yes(cr.certified),
            cr.boxes_analysed,
            yes(cr.proved)
        );
        for m in &cr.missing {
            out += &format!("  missing: {m}\n");
        }
        out += &format!("  no zero at positive sizes: {}\n", cr.no_positive_zero.join("; "));
        out += "\nspecial cases (derived over the function field):\n";
        if self.derived.is_empty() {
            out += "  none\n";
        }
        fn case_text(c: &DerivedCase, indent: &str, out: &mut String, verdict_of: &dyn Fn(Option<bool>) -> String) {
            *out += &format!("{indent}{}: {}\n", c.condition.join(" and "), c.decided);
            for (i, e) in c.components.iter().enumerate() {
                *out += &format!("{indent}  extra: {e}\n");
                if let Some(p) = c.proofs.get(i) {
                    if let Some(t) = &p.translation {
                        *out += &format!("{indent}    {t}\n");
                    }
                    *out += &format!("{indent}    proof: {}\n", p.proof.sentence(verdict_of));
                    if let Some(e) = &p.counterexample {
                        *out += &format!("{indent}    counterexample: {e}\n");
                    }
                }
            }
            for m in &c.missing {
                *out += &format!("{indent}  missing: {m}\n");
            }
            for d in &c.cases {
                case_text(d, &format!("{indent}  "), out, verdict_of);
            }
        }
        for c in &self.derived {
            case_text(c, "  ", &mut out, verdict_of);
        }
        let lines = self.special_point_lines();
        if !lines.is_empty() {
            out += "\nspecial points (single boxes up to scale, irrational sizes):\n";
            for l in &lines {
                out += &format!("  {l}\n");
            }
        }
        out += "\ncross-check, coincidences of sizes by specialisation:\n";
        if self.special_cases.is_empty() {
            out += "  none among the coincidences of sizes\n";
        }
        for s in &self.special_cases {
            out += &format!("  {} (at the box {}):\n", s.condition.join(", "), s.specialised_at.join(" x "));
            for c in &s.components {
                out += &format!("    extra: {c}\n");
            }
            for c in &s.missing {
                out += &format!("    missing: {c}\n");
            }
        }
        out
    }
}

/// `yes` or `no`.
fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// `a1 = a/2`, … for the names of the box; numbers as `a1 = 1/2`.
pub fn half_size_legend(spec: &BoxSpec) -> Vec<String> {
    spec.sizes()
        .iter()
        .enumerate()
        .map(|(i, s)| match s {
            Size::Number(r) => format!("a{} = {}", i + 1, r / Rational::from(2)),
            Size::Name(n) => format!("a{} = {n}/2", i + 1),
        })
        .collect()
}

/// The shape of a component for comparisons: name and dimensions.
fn shape(c: &super::BoxComponent<QMal>) -> (String, usize, usize, bool) {
    (c.name.clone(), c.rotation_dimension, c.translation_dimension, c.through_bp)
}

/// A random size: p/q with 1 ≤ q ≤ 7, p/q in (1/2, 6), avoiding `avoid`.
fn random_size(rng: &mut SplitMix64, avoid: &[Rational]) -> Rational {
    loop {
        let q = (rng.next_u64() % 7) as i64 + 1;
        let p = (rng.next_u64() % (6 * q as u64)) as i64 + 1;
        let v = Rational::from(p) / Rational::from(q);
        if v > Rational::from(1) / Rational::from(2) && !avoid.contains(&v) {
            return v;
        }
    }
}

/// Values for the names: fresh random sizes, except that the names in
/// each group of `equal` share one value, and `fixed` pins names to given
/// numbers.
fn values(spec: &BoxSpec, rng: &mut SplitMix64, equal: &[Vec<usize>], fixed: &[(usize, Rational)]) -> Vec<Rational> {
    let names = spec.names();
    let mut avoid: Vec<Rational> = spec
        .sizes()
        .iter()
        .filter_map(|s| match s {
            Size::Number(r) => Some(r.clone()),
            Size::Name(_) => None,
        })
        .collect();
    let mut out: Vec<Option<Rational>> = vec![None; names.len()];
    for (i, v) in fixed {
        out[*i] = Some(v.clone());
    }
    for g in equal {
        let v = random_size(rng, &avoid);
        avoid.push(v.clone());
        for &i in g {
            out[i] = Some(v.clone());
        }
    }
    for o in out.iter_mut() {
        if o.is_none() {
            let v = random_size(rng, &avoid);
            avoid.push(v.clone());
            *o = Some(v);
        }
    }
    out.into_iter().map(|v| v.expect("assigned")).collect()
}

/// The symbolic chart of a generic component: the numeric chart's
/// parameterisation with the half-sizes as variables a1, a2, a3 (one
/// variable per distinct name), when the rotation ideal is linear.
fn symbolic_chart(spec: &BoxSpec, numeric: &Chart<QMal>) -> Result<Option<Chart<QMal>>> {
    // A conic's parameterisation depends on the sizes (its rational point).
    if !numeric.ideal.is_empty() || numeric.conic.is_some() {
        return Ok(None);
    }
    let nr = &numeric.ring;
    let names = spec.names();
    let first_pos: Vec<usize> = names
        .iter()
        .map(|n| spec.sizes().iter().position(|s| matches!(s, Size::Name(m) if m == n)).expect("a name of the box"))
        .collect();
    let mut vars: Vec<String> = nr.vars().to_vec();
    let base = vars.len();
    vars.extend(first_pos.iter().map(|p| format!("a{}", p + 1)));
    let refs: Vec<&str> = vars.iter().map(|s| s.as_str()).collect();
    let ring = PolyRing::new(QMal, &refs, Order::Grevlex)?;
    let k = QMal;
    let gens: Vec<_> = (0..base).map(|i| ring.gen(i)).collect();
    let q = numeric.q.clone().map(|p| nr.substitute(&p, &ring, &gens).expect("same variables"));
    let half = std::array::from_fn(|i| match &spec.sizes()[i] {
        Size::Number(r) => ring.constant(k.from_rational(&(r / Rational::from(2)))),
        Size::Name(n) => ring.gen(base + names.iter().position(|m| m == n).expect("a name")),
    });
    let frames = Frames::of_box(&ring, &half);
    Ok(Some(Chart { ring, q, frames, ideal: Vec::new(), free: numeric.free.clone(), rank: numeric.rank, conic: None }))
}

/// A special shape: its text, the groups of names set equal, the names
/// pinned to numbers.
type Condition = (Vec<String>, Vec<Vec<usize>>, Vec<(usize, Rational)>);

/// The special shapes of `spec` (coincidences of sizes) to analyse
/// numerically: pairs of names set equal, names pinned to the box's
/// numbers, all three names equal, all names pinned to the first number.
fn conditions(spec: &BoxSpec, names: &[String]) -> Vec<Condition> {
    let numbers: Vec<(usize, Rational)> = spec
        .sizes()
        .iter()
        .filter_map(|s| match s {
            Size::Number(r) => Some(r.clone()),
            Size::Name(_) => None,
        })
        .enumerate()
        .collect();
    // Each name as its half-size (the first position it takes: `a1` for
    // the a of "a, a, c"), a number as its half.
    let half: Vec<String> = names
        .iter()
        .map(|n| {
            let i = spec.sizes().iter().position(|s| matches!(s, Size::Name(m) if m == n)).expect("a name of the box");
            format!("a{}", i + 1)
        })
        .collect();
    let halved = |v: &Rational| (v / Rational::from(2)).to_string();
    let mut conditions: Vec<Condition> = Vec::new();
    for i in 0..names.len() {
        for j in i + 1..names.len() {
            conditions.push((vec![format!("{} = {}", half[i], half[j])], vec![vec![i, j]], Vec::new()));
        }
    }
    let mut distinct_numbers: Vec<Rational> = Vec::new();
    for (_, v) in &numbers {
        if !distinct_numbers.contains(v) {
            distinct_numbers.push(v.clone());
        }
    }
    for (i, n) in half.iter().enumerate() {
        for v in &distinct_numbers {
            conditions.push((vec![format!("{n} = {}", halved(v))], Vec::new(), vec![(i, v.clone())]));
        }
    }
    if names.len() == 3 {
        conditions.push((vec![format!("{} = {} = {}", half[0], half[1], half[2])], vec![vec![0, 1, 2]], Vec::new()));
    }
    if names.len() >= 2 && !distinct_numbers.is_empty() {
        let fixed: Vec<(usize, Rational)> = (0..names.len()).map(|i| (i, distinct_numbers[0].clone())).collect();
        let cond = half.iter().map(|n| format!("{n} = {}", halved(&distinct_numbers[0]))).collect();
        conditions.push((cond, Vec::new(), fixed));
    }
    conditions
}

/// The symbolic analyses this process has finished, by box and budget
/// ([`Memo`]: a second request, as from two tests of one test binary, is
/// answered by a clone of the first).
static SYMBOLIC: Memo<(BoxSpec, ManifoldBudget)> = Memo::new();

/// The symbolic analysis of `spec` (see the module documentation).
/// Errors: a numeric box (use [`super::analyse`]), or a failure of the
/// numeric pipeline at a specialisation.
pub fn analyse(spec: &BoxSpec, budget: &ManifoldBudget) -> Result<SymbolicAnalysis> {
    SYMBOLIC.get_or_compute((spec.clone(), *budget), || analyse_afresh(spec, budget))
}

/// [`analyse`], computed.
fn analyse_afresh(spec: &BoxSpec, budget: &ManifoldBudget) -> Result<SymbolicAnalysis> {
    let names = spec.names();
    if names.is_empty() {
        return Err(crate::error::Error::Unsupported { what: "a numeric box in the symbolic analysis".into() });
    }
    let mut rng = SplitMix64::new(SEED);
    let generic_values: Vec<Vec<Rational>> = (0..SPECIALISATIONS).map(|_| values(spec, &mut rng, &[], &[])).collect();
    let conditions = conditions(spec, &names);
    let condition_values: Vec<Vec<Rational>> =
        conditions.iter().map(|(_, equal, fixed)| values(spec, &mut rng, equal, fixed)).collect();
    // The numeric analyses (the generic boxes, then the special shapes) and
    // the analysis over Q(a) side by side on rayon's pool: they are
    // independent, and each is a function of its box alone, so the results
    // (and which error comes first, taken below in the sequential order)
    // are those of a sequential run.
    let opts = budget.groebner();
    let bx = ParamBox::of_spec(spec);
    let (numeric, field) = rayon::join(
        || {
            generic_values
                .par_iter()
                .chain(condition_values.par_iter())
                .map(|vals| {
                    let s = spec.specialise(vals).expect("positive sizes");
                    analyse_numeric(&s, QMal, budget).map(|a| (s, a))
                })
                .collect::<Vec<_>>()
        },
        || function_field::analyse_with_curves(&bx, QMal, &opts, function_field::MAX_CASE_DEPTH, true),
    );
    let mut numeric = numeric.into_iter();
    let mut generic: Vec<BoxAnalysis<QMal>> = Vec::new();
    let mut generic_at = Vec::new();
    for r in numeric.by_ref().take(SPECIALISATIONS) {
        let (s, a) = r?;
        generic.push(a);
        generic_at.push(s);
    }
    let mut numeric_proved = generic.iter().all(|g| g.proved());
    let mut numeric_failed = generic.iter().any(|g| g.failed());
    let shapes: Vec<Vec<_>> = generic.iter().map(|g| g.components.iter().map(shape).collect()).collect();
    let consistent = shapes.windows(2).all(|w| w[0] == w[1]);
    let first = &generic[0];
    // The component of a specialisation with the first one's i-th typed
    // identity (the lists may differ in length: a component real at one
    // box only).
    fn same_component<'a>(
        first: &BoxAnalysis<QMal>,
        g: &'a BoxAnalysis<QMal>,
        i: usize,
    ) -> Option<&'a super::BoxComponent<QMal>> {
        let id = &first.components[i].id;
        g.components.iter().find(|d| &d.id == id)
    }
    let mut components = Vec::new();
    for (i, c) in first.components.iter().enumerate() {
        let at: Vec<Vec<String>> = generic
            .iter()
            .map(|g| same_component(first, g, i).map(|d| d.rotations.clone()).unwrap_or_default())
            .collect();
        let same = at.windows(2).all(|w| w[0] == w[1]);
        let mut proof: Option<ComponentProof<QMal>> = None;
        if same {
            if let Some(ch) = symbolic_chart(spec, &c.proof.chart)? {
                proof = Some(prove(&ch)?);
            }
        }
        let all_real = generic.iter().all(|g| same_component(first, g, i).is_some_and(|d| d.real));
        let (translation, latex, quaternion, proof_text) = match &proof {
            Some(p) if p.holds() && p.method == Method::Identity => (
                (c.translation_dimension == 0).then(|| p.translation_text()),
                (c.translation_dimension == 0).then(|| p.translation_latex()),
                Some(p.quaternion_text()),
                SymbolicProof::Identity,
            ),
            Some(_) => (None, None, None, SymbolicProof::Failed),
            None => (
                None,
                None,
                None,
                if generic.iter().all(|g| same_component(first, g, i).is_none_or(|d| d.proved())) {
                    SymbolicProof::PerSpecialisation
                } else {
                    SymbolicProof::Failed
                },
            ),
        };
        numeric_proved &= proof_text != SymbolicProof::Failed;
        components.push(SymbolicComponent {
            name: c.name.clone(),
            rotations: same.then(|| c.rotations.clone()),
            rotations_at: if same { Vec::new() } else { at },
            rotation_dimension: c.rotation_dimension,
            translation_dimension: c.translation_dimension,
            dimension: c.dimension,
            real: all_real,
            through_bp: c.through_bp,
            translation,
            translation_latex: latex,
            quaternion,
            proof: proof_text,
            real_point: None,
            minor: None,
            counterexample: None,
            least: None,
            cramer: None,
        });
    }
    let generic_shapes = &shapes[0];
    let mut special_cases = Vec::new();
    let special_cases_tried = conditions.len();
    for ((cond, _, _), r) in conditions.into_iter().zip(numeric) {
        let (s, an) = r?;
        numeric_proved &= an.proved();
        numeric_failed |= an.failed();
        let here: Vec<_> = an.components.iter().map(shape).collect();
        let extra: Vec<String> = an
            .components
            .iter()
            .filter(|c| !generic_shapes.contains(&shape(c)))
            .map(|c| format!("{} [{}]", c.name, c.rotations.join(", ")))
            .collect();
        let missing: Vec<String> =
            first.components.iter().filter(|c| !here.contains(&shape(c))).map(|c| c.name.clone()).collect();
        if !extra.is_empty() || !missing.is_empty() {
            special_cases.push(SpecialCase { condition: cond, specialised_at: s.texts(), components: extra, missing });
        }
    }
    // The list over Q(a), cross-checked against the numeric lists.
    let field = field?;
    // The single boxes left as special points, over Q(√2) as mechanisms
    // over the number field.
    let special = if !field.proved() && field.proved_except_points() {
        Some(function_field::special_boxes(&field, QMal, budget)?)
    } else {
        None
    };
    let target = PolyRing::new(QMal, &["w", "x", "y", "z"], Order::Grevlex)?;
    let mut cross_check = true;
    // matched[s][j]: the field component the numeric component j of
    // specialisation s is the specialisation of.
    let mut first_match: Vec<Option<usize>> = vec![None; field.components.len()];
    let mut first_basis: Vec<Vec<crate::poly::Poly<Rational>>> = Vec::new();
    for (si, (g, at_spec)) in generic.iter().zip(&generic_at).enumerate() {
        let at: Vec<Rational> = bx
            .names
            .iter()
            .map(|n| {
                let i: usize = n[1..].parse().expect("a half-size name ai");
                match &at_spec.sizes()[i - 1] {
                    Size::Number(r) => r / Rational::from(2),
                    Size::Name(_) => unreachable!("a specialisation is numeric"),
                }
            })
            .collect();
        let mut seen = vec![false; g.components.len()];
        for (fi, fc) in field.components.iter().enumerate() {
            let b = function_field::specialise(&field.ring, &target, &fc.prime.basis, &at, &opts)?;
            let hit = g.analysis.cases.components.iter().position(|c| c.rank == fc.rank && c.piece.prime.basis == b);
            if let Some(j) = hit {
                seen[j] = true;
                if si == 0 {
                    first_match[fi] = Some(j);
                }
            }
            if si == 0 {
                first_basis.push(b);
            }
        }
        cross_check &= seen.iter().all(|x| *x);
    }
    let mut listed: Vec<SymbolicComponent> = Vec::new();
    for (fi, fc) in field.components.iter().enumerate() {
        let rotations = Some(field.rotations(fc));
        match first_match[fi] {
            Some(j) => {
                let mut c = components[j].clone();
                c.rotations = rotations;
                c.rotations_at = Vec::new();
                c.through_bp = fc.through_bp;
                if c.proof == SymbolicProof::PerSpecialisation {
                    // No chart over the sizes (a conic's rational point
                    // depends on them): the normal-form proof over Q(a).
                    let p = prove_on_field(&FieldCurve::of(&field, fc))?;
                    if p.holds() {
                        c.proof = SymbolicProof::NormalForm;
                        c.translation = Some(p.translation_text());
                        c.translation_latex = Some(p.translation_latex());
                        c.minor = Some(p.minor_text());
                        least_form(&mut c, &p)?;
                    } else {
                        c.counterexample = p.counterexample().map(|(n, r)| format!("{n}: normal form {r}"));
                    }
                }
                listed.push(c);
            }
            None => {
                let real_point = function_field::real_point_by_squares(&target, &first_basis[fi])?;
                let p = prove_on_field(&FieldCurve::of(&field, fc))?;
                let holds = p.holds();
                let mut name = field_name(&field.ring, fc);
                let same = listed.iter().filter(|c: &&SymbolicComponent| c.name.starts_with(&name)).count();
                if same > 0 {
                    name = format!("{name} ({})", same + 1);
                }
                let mut c = SymbolicComponent {
                    name,
                    rotations,
                    rotations_at: Vec::new(),
                    rotation_dimension: fc.rotation_dimension(),
                    translation_dimension: 3 - fc.rank,
                    dimension: fc.rotation_dimension() + 3 - fc.rank,
                    real: real_point.is_some() || fc.real == Some(true),
                    through_bp: fc.through_bp,
                    translation: holds.then(|| p.translation_text()),
                    translation_latex: holds.then(|| p.translation_latex()),
                    quaternion: None,
                    proof: if holds { SymbolicProof::NormalForm } else { SymbolicProof::Failed },
                    real_point: real_point.map(|p| format!("{p} (at {})", generic_at[0].texts().join(" x "))),
                    minor: holds.then(|| p.minor_text()),
                    counterexample: p.counterexample().map(|(n, r)| format!("{n}: normal form {r}")),
                    least: None,
                    cramer: None,
                };
                if holds {
                    least_form(&mut c, &p)?;
                }
                listed.push(c);
            }
        }
    }
    let points_covered = special.as_ref().is_some_and(|sb| sb.covered());
    let derived = derived_cases(&field, &opts, points_covered, &[])?;
    Ok(SymbolicAnalysis {
        spec: spec.clone(),
        generic_at,
        components: listed,
        consistent,
        special_cases,
        numeric_proved,
        numeric_failed,
        special_cases_tried,
        field,
        special,
        derived,
        cross_check,
    })
}

/// The least degree form of the translation of `c`, proved over Q(a) by
/// `p` ([`super::least_params`]): when found, it and the derivation's
/// Cramer form are recorded, and where its check holds it becomes the
/// component's translation (otherwise the Cramer form stays, and the
/// rejected candidate is reported with its counterexample).
fn least_form(c: &mut SymbolicComponent, p: &super::curve::FieldProof<QMal>) -> Result<()> {
    let Some(l) = super::least_params::least_on_field(p)? else {
        return Ok(());
    };
    let r = &p.ring;
    let x_degree = |q: &crate::poly::Poly<Rational>| p.params.x_degree(r, q);
    c.cramer = Some(CramerForm {
        text: p.translation_text(),
        latex: p.translation_latex(),
        numerator_degree: p.num.iter().map(x_degree).max().unwrap_or(0),
        denominator_degree: x_degree(&p.den),
        minor: p.minor_text(),
    });
    let holds = l.holds();
    if holds {
        c.translation = Some(l.text());
        c.translation_latex = Some(l.latex());
    }
    c.least = Some(SymbolicLeast {
        text: l.text(),
        latex: l.latex(),
        degree: l.degree,
        support_found_at: l.found_at.clone(),
        proof: if holds { SymbolicProof::LeastNormalForm } else { SymbolicProof::Failed },
        counterexample: l.counterexample().map(|(n, r)| format!("{n}: normal form {r}")),
    });
    Ok(())
}

/// A name for a component over Q(a) the numeric pipeline does not name,
/// from its computed properties: the dimension of its rotations (a point,
/// curve or surface of rotations), the degrees of its prime's generators
/// in w, x, y, z (planes, quadrics, …) and the rank of A (`curve of
/// rotations on two quadrics, rank 3`).
pub fn field_name(ring: &PolyRing<QMal>, fc: &FieldComponent<Rational>) -> String {
    let params = crate::poly::groebner::decompose::Params { nx: 4 };
    let kind = match fc.rotation_dimension() {
        0 => "point of rotations".to_string(),
        1 => "curve of rotations".into(),
        2 => "surface of rotations".into(),
        d => format!("{d}-fold of rotations"),
    };
    let mut degrees: Vec<u32> = fc.prime.basis.iter().map(|g| params.x_degree(ring, g)).collect();
    degrees.sort_unstable();
    let word = |d: u32, n: usize| -> String {
        let base = match d {
            1 => "plane",
            2 => "quadric",
            3 => "cubic",
            4 => "quartic",
            _ => "surface",
        };
        let count = ["", "a", "two", "three", "four"].get(n).map(|s| s.to_string()).unwrap_or_else(|| n.to_string());
        let plural = if n == 1 { base.to_string() } else { format!("{base}s") };
        match (d, n) {
            (d, _) if d > 4 => format!("{count} surfaces of degree {d}"),
            _ => format!("{count} {plural}"),
        }
    };
    let mut parts = Vec::new();
    let mut i = 0;
    while i < degrees.len() {
        let n = degrees[i..].iter().take_while(|d| **d == degrees[i]).count();
        parts.push(word(degrees[i], n));
        i += n;
    }
    let on = if parts.is_empty() { "everything".to_string() } else { parts.join(" and ") };
    format!("{kind} on {on}, rank {}", fc.rank)
}

/// The derived special cases of `field` (recursively), each compared
/// with the generic components specialised to it.
///
/// `parent`: the full condition of the case `field` is the analysis of
/// (empty for the generic box); each case's condition is that and its own
/// (its polynomial is in the case's parameters, a subset of the box's
/// half-sizes keeping their meaning, so the conjunction is the condition
/// in the half-sizes of the box: `a1 - a2 = 0 and a1 - a3 = 0`).
///
/// `points_covered`: whether the special points (single boxes up to scale)
/// are analysed and proved as the boxes over Q(√2); a case whose analysis
/// is proved but for such points is then proved, as the verdict counts it.
fn derived_cases(
    field: &FieldAnalysis<QMal>,
    opts: &crate::poly::groebner::Options,
    points_covered: bool,
    parent: &[String],
) -> Result<Vec<DerivedCase>> {
    let k = QMal;
    let mut out = Vec::new();
    let proved_with_points = |a: &FieldAnalysis<QMal>| a.proved() || (a.proved_except_points() && points_covered);
    for c in &field.cases {
        let mut condition = parent.to_vec();
        condition.push(format!("{} = 0", c.condition));
        let Some(sub) = &c.analysis else {
            // A condition that is a rational curve of sizes is analysed on
            // its parameterisation over Q(t : s), not substituted.
            let curve = c.curve.as_ref().filter(|cc| cc.analysis.is_some());
            // A condition of a box with at most two parameters is a special
            // point: finitely many boxes up to scale, the single boxes
            // analysed over Q(√2) (as `proved_except_points` counts it).
            let point = curve.is_none() && field.box_.names.len() <= 2;
            let proved = curve.is_some_and(|cc| {
                cc.param.holds()
                    && cc.analysis.as_ref().is_some_and(proved_with_points)
                    && (!cc.infinity_admissible || cc.at_infinity.as_ref().is_some_and(proved_with_points))
            }) || (point && points_covered);
            let decided = match curve {
                Some(cc) => format!(
                    "analysed on its rational parameterisation ({}) over Q(t : s), the parameterisation verified: {}; every decomposition complete, every prime certified and every closed form proved there{}: {}",
                    cc.param.texts().join(", "),
                    cc.param.holds(),
                    if points_covered { " (its special points: the boxes over Q(sqrt2))" } else { "" },
                    proved
                ),
                None if point => format!(
                    "a special point (single boxes up to scale): not substituted; analysed as the boxes over Q(sqrt2) (see the special points): {proved}"
                ),
                None => c.not_analysed.clone().unwrap_or_else(|| "not analysed".into()),
            };
            out.push(DerivedCase {
                condition,
                analysed: curve.is_some() || (point && points_covered),
                proved,
                decided,
                note: if curve.is_some() { None } else { c.not_analysed.clone() },
                components: Vec::new(),
                proofs: Vec::new(),
                missing: Vec::new(),
                cases: Vec::new(),
            });
            continue;
        };
        let sr = &sub.ring;
        let mut images: Vec<crate::poly::Poly<Rational>> = (0..4).map(|i| sr.gen(i)).collect();
        for form in &c.images {
            let mut p = sr.constant(k.from_rational(&form[0]));
            for (j, cf) in form[1..].iter().enumerate() {
                p = sr.add(&p, &sr.scale(&sr.gen(4 + j), &k.from_rational(cf)));
            }
            images.push(p);
        }
        let mut specialised = Vec::new();
        for fc in &field.components {
            let gens =
                fc.prime.basis.iter().map(|g| field.ring.substitute(g, sr, &images)).collect::<Result<Vec<_>>>()?;
            let mut conds = Vec::new();
            specialised.push(crate::poly::groebner::decompose::Params { nx: 4 }.groebner(sr, &gens, opts, &mut conds)?);
        }
        let describe = |rank: usize, dim: usize, text: String| {
            format!("rank {rank}, rotation dimension {}: {text}", dim.saturating_sub(1))
        };
        let new: Vec<_> = sub
            .components
            .iter()
            .filter(|sc| !specialised.iter().any(|b| b.as_ref() == Some(&sc.prime.basis)))
            .collect();
        let components = new.iter().map(|sc| describe(sc.rank, sc.prime.dimension, sc.prime.to_text(sr))).collect();
        let mut proofs = Vec::new();
        for sc in &new {
            proofs.push(CaseProof::of(&prove_on_field(&FieldCurve::of(sub, sc))?));
        }
        let all_hold = proofs.iter().all(|p| p.proof == SymbolicProof::NormalForm);
        let proved = proved_with_points(sub) && all_hold;
        let decided = format!(
            "substituted (a linear condition) and analysed over Q({}); every decomposition complete, every prime certified, every special case analysed and every extra component's closed form proved{}: {}",
            sub.box_.names.join(", "),
            if points_covered { " (special points: the boxes over Q(sqrt2))" } else { "" },
            proved
        );
        let missing = field
            .components
            .iter()
            .zip(&specialised)
            .filter(|(_, b)| !sub.components.iter().any(|sc| b.as_ref() == Some(&sc.prime.basis)))
            .map(|(fc, _)| describe(fc.rank, fc.prime.dimension, fc.prime.to_text(&field.ring)))
            .collect();
        let cases = derived_cases(sub, opts, points_covered, &condition)?;
        out.push(DerivedCase {
            condition,
            analysed: true,
            proved,
            decided,
            note: None,
            components,
            proofs,
            missing,
            cases,
        });
    }
    Ok(out)
}

/// One symbolic translation proof: the component's typed identity, its
/// name (for text) and the proof.
pub type FormulaProof = (ComponentId, String, ComponentProof<QMal>);

/// The symbolic translation proofs alone (no specialisation of the special
/// cases): for the benches and the snapshot of the formulas.
pub fn formulas(spec: &BoxSpec, budget: &ManifoldBudget) -> Result<Vec<FormulaProof>> {
    let mut rng = SplitMix64::new(SEED);
    let vals = values(spec, &mut rng, &[], &[]);
    let s = spec.specialise(&vals).expect("positive sizes");
    let an = analyse_numeric(&s, QMal, budget)?;
    let mut out = Vec::new();
    for c in &an.components {
        if let Some(ch) = symbolic_chart(spec, &c.proof.chart)? {
            out.push((c.id.clone(), c.name.clone(), prove(&ch)?));
        }
    }
    Ok(out)
}

/// The conics of a box with a square face a1 = a2 (`"a, a, c"`), as
/// formulas in the half-sizes: the rotations q with x = ±y on the conic
/// (a3² − a1²)·w² + 2·a3²·y² − (a3² + a1²)·z² = 0 (the form the
/// specialisations give, e.g. w² + 18/5·y² − 13/5·z² at 2 × 2 × 3; at the
/// cube a1 = a3 it degenerates to y² = z², the body-diagonal lines). Each
/// is proved for every such box by [`prove`] on the normal-form chart over
/// Q[w, x, y, z, a1, a3] with ideal G = (x ∓ y, the conic), a Gröbner
/// basis (coprime leading monomials x and a1²·w²): the derived
/// translation's twelve residual numerators reduce to zero modulo G, so
/// they vanish on the component of every square-faced box where the
/// denominator does not. Returns the ideal (as text) and the proof of each.
pub fn square_face_conics() -> Result<Vec<(Vec<String>, ComponentProof<QMal>)>> {
    let ring = PolyRing::new(QMal, &["w", "x", "y", "z", "a1", "a3"], Order::Grevlex)?;
    let conic = crate::poly::parse::parse(&ring, "(a3^2 - a1^2)*w^2 + 2*a3^2*y^2 - (a3^2 + a1^2)*z^2")?;
    let mut out = Vec::new();
    for sign in ["x + y", "x - y"] {
        let lin = crate::poly::parse::parse(&ring, sign)?;
        let ideal = vec![lin, conic.clone()];
        let chart = Chart {
            ring: ring.clone(),
            q: std::array::from_fn(|i| ring.gen(i)),
            frames: Frames::of_box(&ring, &[ring.gen(4), ring.gen(4), ring.gen(5)]),
            ideal: ideal.clone(),
            free: Vec::new(),
            rank: 3,
            conic: None,
        };
        let p = prove(&chart)?;
        out.push((ideal.iter().map(|g| ring.fmt_elem(g)).collect(), p));
    }
    Ok(out)
}

/// Whether the conic component `rotations` (text, at a numeric box with
/// half-sizes a1 = a2 ≠ a3) is the specialisation of the formula of
/// [`square_face_conics`]: the formula's conic at those sizes, made monic
/// in w², equals the component's quadric.
pub fn matches_square_face_formula(rotations: &[String], a1: &Rational, a3: &Rational) -> Result<bool> {
    let ring = PolyRing::new(QMal, &["w", "x", "y", "z"], Order::Grevlex)?;
    let (c1, c3) = (a1 * a1, a3 * a3);
    let lead = &c3 - &c1;
    if lead == 0 {
        return Ok(false);
    }
    let text = format!("w^2 + ({})*y^2 - ({})*z^2", Rational::from(2) * &c3 / &lead, (&c3 + &c1) / &lead);
    let f = crate::poly::parse::parse(&ring, &text)?;
    let parsed: Vec<_> = rotations.iter().map(|g| crate::poly::parse::parse(&ring, g)).collect::<Result<_>>()?;
    Ok(parsed.contains(&f))
}
