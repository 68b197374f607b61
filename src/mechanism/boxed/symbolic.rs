//! A box with symbolic sizes (issue #12 §1, §4): `"a, b, c"`, `"1, 1, c"`.
//!
//! What is computed, and how (labelled in every output):
//!
//! - *The generic component list, by specialisation*: the numeric
//!   pipeline ([`super::analyse`]) at [`SPECIALISATIONS`] seeded random
//!   boxes with pairwise distinct sizes (distinct also from the numeric
//!   entries); the lists must agree in every name, dimension, rank and
//!   BP-incidence. A component whose rotation ideal is the same at every
//!   specialisation is reported with it; one whose ideal changes is
//!   reported as size-dependent, with its ideal at each specialisation.
//!   This is evidence, not a decomposition over Q(a, b, c).
//! - *Closed forms proved for every box*: on each component with a
//!   size-independent linear rotation ideal, the chart of
//!   [`super::chart_of`] is rebuilt over Q[params, s, a1, a2, a3] (the
//!   half-sizes as variables) and [`super::proofs::prove`] checks that all
//!   twelve residual numerators are the zero polynomial there: the derived
//!   translation, a formula in the sizes, holds identically for every box.
//! - *Special cases*: every coincidence of sizes (two names equal, a name
//!   equal to a numeric entry, all equal) specialised the same way; the
//!   components that appear or disappear against the generic list are
//!   listed under `special_cases`. Coincidences other than equalities of
//!   sizes are not searched.
//!
//! Canonical form: names in order of appearance; the half-size variable of
//! the size at position i (1-based) of a name's first appearance is `ai`;
//! special cases in the order: pairs of names, names against numbers, all
//! equal.

use super::proofs::{prove, Chart, ComponentProof, Method};
use super::{analyse as analyse_numeric, BoxAnalysis, BoxSpec, Size};
use crate::error::Result;
use crate::field::{QMal, RationalField, Ring};
use crate::mechanism::manifold::ManifoldBudget;
use crate::poly::{Order, PolyRing};
use crate::rng::SplitMix64;
use malachite_q::Rational;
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
    /// How it is proved (serialized as its sentence).
    pub proof: SymbolicProof,
}

/// How a component of the symbolic box is proved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolicProof {
    /// The derived closed form is an identity in the half-sizes: it holds
    /// for every box.
    Identity,
    /// Proved at each specialisation only (normal form modulo the rotation
    /// ideal, or an identity per box).
    PerSpecialisation,
    /// A proof failed.
    Failed,
}

impl std::fmt::Display for SymbolicProof {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SymbolicProof::Identity => "proved: identity in the half-sizes (all twelve residual numerators are the zero polynomial of Q[parameters, a]), for every box",
            SymbolicProof::PerSpecialisation => "proved at each specialisation (normal form modulo the rotation ideal); no proof for every box",
            SymbolicProof::Failed => "FAILED",
        })
    }
}

impl Serialize for SymbolicProof {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// The components that change on a special shape.
#[derive(Clone, Debug, Serialize)]
pub struct SpecialCase {
    /// The equalities, as text (`a = b`).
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
}

/// The JSON report of a symbolic box.
#[derive(Clone, Debug, Serialize)]
pub struct SymbolicReport {
    /// The box as given.
    #[serde(rename = "box")]
    pub box_: Vec<String>,
    /// The generic components.
    pub components: Vec<SymbolicComponent>,
    /// The special shapes.
    pub special_cases: Vec<SpecialCase>,
    /// How the list was obtained (by specialisation; see the module doc).
    pub method: String,
}

impl SymbolicAnalysis {
    /// Whether something failed: a proof at some box, a symbolic identity,
    /// or the agreement of the specialisations (exit status 1).
    pub fn failed(&self) -> bool {
        self.numeric_failed || !self.consistent || self.components.iter().any(|c| c.proof == SymbolicProof::Failed)
    }
    /// Whether nothing failed: every proof at every box holds, every
    /// symbolic identity holds, the specialisations agree.
    pub fn proved(&self) -> bool {
        self.numeric_proved && self.consistent && self.components.iter().all(|c| c.proof != SymbolicProof::Failed)
    }
    /// The method line.
    pub fn method(&self) -> String {
        format!(
            "by specialisation at {} seeded random boxes ({}); closed forms with a linear rotation ideal proved as identities in the half-sizes a1, a2, a3; completeness over Q({}) not proved",
            self.generic_at.len(),
            self.generic_at.iter().map(|s| s.texts().join(" x ")).collect::<Vec<_>>().join("; "),
            self.spec.names().join(", ")
        )
    }
    /// The JSON report.
    pub fn report(&self) -> SymbolicReport {
        SymbolicReport {
            box_: self.spec.texts(),
            components: self.components.clone(),
            special_cases: self.special_cases.clone(),
            method: self.method(),
        }
    }
    /// Why the verdict is what it is (the words after it in the text
    /// report).
    pub fn verdict_note(&self) -> &'static str {
        if self.failed() {
            "a proof or the agreement of the specialisations fails"
        } else if self.numeric_proved {
            "every proof holds; completeness over the sizes is by specialisation only"
        } else {
            "every proof holds; some prime of a specialisation is not certified; completeness by specialisation only"
        }
    }
    /// The text report; `verdict` is decided by the caller (the front end,
    /// through `proof::decide`).
    pub fn text(&self, verdict: &dyn std::fmt::Display) -> String {
        let mut out = format!("box: {} (symbolic)\n", self.spec.texts().join(" x "));
        out += &format!("half-sizes: {}\n", half_size_legend(&self.spec).join(", "));
        out += &format!("method: {}\n", self.method());
        out += &format!("verdict: {verdict} ({})\n", self.verdict_note());
        out += &format!(
            "{} generic components; specialisations consistent: {}\n\n",
            self.components.len(),
            if self.consistent { "yes" } else { "NO" }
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
            if let (Some(q), Some(t)) = (&c.quaternion, &c.translation) {
                out += &format!("  {q}, {t}\n");
            }
            if let Some(l) = &c.translation_latex {
                out += &format!("  LaTeX: {l}\n");
            }
            out += &format!("  proof: {}\n", c.proof);
        }
        out += "\nspecial cases:\n";
        if self.special_cases.is_empty() {
            out += "  none among the coincidences of sizes\n";
        }
        for s in &self.special_cases {
            out += &format!("  {} (at {}):\n", s.condition.join(", "), s.specialised_at.join(" x "));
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
    Ok(Some(Chart { ring, q, half, ideal: Vec::new(), free: numeric.free.clone(), rank: numeric.rank, conic: None }))
}

/// A special shape: its text, the groups of names set equal, the names
/// pinned to numbers.
type Condition = (Vec<String>, Vec<Vec<usize>>, Vec<(usize, Rational)>);

/// The symbolic analysis of `spec` (see the module documentation).
/// Errors: a numeric box (use [`super::analyse`]), or a failure of the
/// numeric pipeline at a specialisation.
pub fn analyse(spec: &BoxSpec, budget: &ManifoldBudget) -> Result<SymbolicAnalysis> {
    let names = spec.names();
    if names.is_empty() {
        return Err(crate::error::Error::Unsupported { what: "a numeric box in the symbolic analysis".into() });
    }
    let mut rng = SplitMix64::new(SEED);
    let mut generic: Vec<BoxAnalysis<QMal>> = Vec::new();
    let mut generic_at = Vec::new();
    for _ in 0..SPECIALISATIONS {
        let vals = values(spec, &mut rng, &[], &[]);
        let s = spec.specialise(&vals).expect("positive sizes");
        generic.push(analyse_numeric(&s, QMal, budget)?);
        generic_at.push(s);
    }
    let mut numeric_proved = generic.iter().all(|g| g.proved());
    let mut numeric_failed = generic.iter().any(|g| g.failed());
    let shapes: Vec<Vec<_>> = generic.iter().map(|g| g.components.iter().map(shape).collect()).collect();
    let consistent = shapes.windows(2).all(|w| w[0] == w[1]);
    let first = &generic[0];
    let mut components = Vec::new();
    for (i, c) in first.components.iter().enumerate() {
        let at: Vec<Vec<String>> =
            generic.iter().map(|g| g.components.get(i).map(|d| d.rotations.clone()).unwrap_or_default()).collect();
        let same = at.windows(2).all(|w| w[0] == w[1]);
        let mut proof: Option<ComponentProof<QMal>> = None;
        if same {
            if let Some(ch) = symbolic_chart(spec, &c.proof.chart)? {
                proof = Some(prove(&ch)?);
            }
        }
        let all_real = generic.iter().all(|g| g.components.get(i).is_some_and(|d| d.real));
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
                if generic.iter().all(|g| g.components.get(i).is_some_and(|d| d.proved())) {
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
        });
    }
    // Special cases: coincidences of sizes.
    let numbers: Vec<(usize, Rational)> = spec
        .sizes()
        .iter()
        .filter_map(|s| match s {
            Size::Number(r) => Some(r.clone()),
            Size::Name(_) => None,
        })
        .enumerate()
        .collect();
    let mut conditions: Vec<Condition> = Vec::new();
    for i in 0..names.len() {
        for j in i + 1..names.len() {
            conditions.push((vec![format!("{} = {}", names[i], names[j])], vec![vec![i, j]], Vec::new()));
        }
    }
    let mut distinct_numbers: Vec<Rational> = Vec::new();
    for (_, v) in &numbers {
        if !distinct_numbers.contains(v) {
            distinct_numbers.push(v.clone());
        }
    }
    for (i, n) in names.iter().enumerate() {
        for v in &distinct_numbers {
            conditions.push((vec![format!("{n} = {v}")], Vec::new(), vec![(i, v.clone())]));
        }
    }
    if names.len() == 3 {
        conditions.push((vec![format!("{} = {} = {}", names[0], names[1], names[2])], vec![vec![0, 1, 2]], Vec::new()));
    }
    if names.len() >= 2 && !distinct_numbers.is_empty() {
        let fixed: Vec<(usize, Rational)> = (0..names.len()).map(|i| (i, distinct_numbers[0].clone())).collect();
        let cond = names.iter().map(|n| format!("{n} = {}", distinct_numbers[0])).collect();
        conditions.push((cond, Vec::new(), fixed));
    }
    let generic_shapes = &shapes[0];
    let mut special_cases = Vec::new();
    let special_cases_tried = conditions.len();
    for (cond, equal, fixed) in conditions {
        let vals = values(spec, &mut rng, &equal, &fixed);
        let s = spec.specialise(&vals).expect("positive sizes");
        let an = analyse_numeric(&s, QMal, budget)?;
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
    Ok(SymbolicAnalysis {
        spec: spec.clone(),
        generic_at,
        components,
        consistent,
        special_cases,
        numeric_proved,
        numeric_failed,
        special_cases_tried,
    })
}

/// The symbolic translation proofs alone (no specialisation of the special
/// cases): for the benches and the snapshot of the formulas.
pub fn formulas(spec: &BoxSpec, budget: &ManifoldBudget) -> Result<Vec<(String, ComponentProof<QMal>)>> {
    let mut rng = SplitMix64::new(SEED);
    let vals = values(spec, &mut rng, &[], &[]);
    let s = spec.specialise(&vals).expect("positive sizes");
    let an = analyse_numeric(&s, QMal, budget)?;
    let mut out = Vec::new();
    for c in &an.components {
        if let Some(ch) = symbolic_chart(spec, &c.proof.chart)? {
            out.push((c.name.clone(), prove(&ch)?));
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
            half: [ring.gen(4), ring.gen(4), ring.gen(5)],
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
