//! The box generalisation (issue #12): two congruent tetrahedra on the
//! face diagonals of an A × B × C box (Makai and Tarnai, arXiv 1807.01548),
//! analysed by the same pipeline as the paper's cube (claim C03): the
//! linear model of [`Mechanism::boxed`], the factored minors, the rank
//! strata and minimal primes of [`crate::mechanism::manifold`], then on
//! every component the derived translation proved ([`proofs`]) against a
//! second derivation of the twelve conditions ([`geometry`]).
//!
//! Submodules: [`spec`] (the box as the user gives it), [`geometry`] (the
//! box over any polynomial ring), [`proofs`] (charts and proofs),
//! [`symbolic`] (a box with symbolic sizes, by specialisation, and the
//! translation formulas in a1, a2, a3 proved for every box).
//!
//! Canonical form of a [`BoxAnalysis`]: components in the order of the
//! case analysis (rank descending, then dimension descending, then text).

pub mod geometry;
pub mod poses;
pub mod proofs;
pub mod range;
pub mod spec;
pub mod symbolic;

use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::mechanism::constraints::{self, check_point, ConstraintSystem};
use crate::mechanism::manifold::strata::{Reality, StratumComponent};
use crate::mechanism::manifold::{self, Analysis, LinearModel, ManifoldBudget};
use crate::mechanism::rotation::rotation;
use crate::mechanism::{mat_vec, Mechanism, Vec3};
use crate::poly::{Order, Poly, PolyRing};
use crate::rng::SplitMix64;
use proofs::{prove, Chart, ComponentProof};
pub use spec::{BoxError, BoxSpec, Size};

/// One component of a box's configuration space {(R, b)}.
#[derive(Clone, Debug)]
pub struct BoxComponent<Q: RationalField> {
    /// Its name (the known family it is, or `new component k`).
    pub name: String,
    /// Generators of the prime ideal of its rotations, in w, x, y, z.
    pub rotations: Vec<String>,
    /// The dimension of its set of rotations (projective: q and λq are one
    /// rotation).
    pub rotation_dimension: usize,
    /// The dimension of the admissible translations at a generic rotation
    /// of the component (3 − rank A).
    pub translation_dimension: usize,
    /// rotation_dimension + translation_dimension.
    pub dimension: usize,
    /// Whether it has an exact real point with q ≠ 0 (ranks checked there).
    pub real: bool,
    /// Whether its rotations contain the identity (BP).
    pub through_bp: bool,
    /// The generic rank of A.
    pub rank: usize,
    /// The derived translation and its proof.
    pub proof: ComponentProof<Q>,
    /// An exact check at a sampled rational point of the component (for a
    /// rational parameterisation): the point as text and whether all
    /// twelve derived conditions of [`constraints::derive_for`] vanish.
    pub sample: Option<(String, bool)>,
}

impl<Q: RationalField> BoxComponent<Q> {
    /// The translation where it is unique (translation_dimension 0).
    pub fn translation(&self) -> Option<String> {
        (self.translation_dimension == 0).then(|| self.proof.translation_text())
    }
    /// Whether the proof and the sampled check (if any) hold.
    pub fn proved(&self) -> bool {
        self.proof.holds() && self.sample.as_ref().is_none_or(|(_, ok)| *ok)
    }
}

/// The analysis of one numeric box.
#[derive(Clone, Debug)]
pub struct BoxAnalysis<Q: RationalField> {
    /// The box.
    pub spec: BoxSpec,
    /// Its mechanism.
    pub mechanism: Mechanism,
    /// The derived constraint system.
    pub system: ConstraintSystem<Q>,
    /// The linear model.
    pub model: LinearModel<Q>,
    /// The manifold pipeline's analysis (minors, strata, components).
    pub analysis: Analysis<Q>,
    /// The components with their proofs.
    pub components: Vec<BoxComponent<Q>>,
}

impl<Q: RationalField> BoxAnalysis<Q> {
    /// Whether every kept component and hole is certified prime: by the
    /// pipeline's [`crate::poly::groebner::decompose::certify_prime`], or
    /// else by [`certify_kummer`].
    pub fn primes_certified(&self) -> Result<bool> {
        let r = &self.model.ring;
        for c in &self.analysis.cases.components {
            for p in std::iter::once(&c.piece.prime).chain(c.holes.iter().map(|h| &h.prime)) {
                if !p.certified && !certify_kummer(r, &p.basis)? {
                    return Ok(false);
                }
            }
        }
        Ok(true)
    }
    /// Whether some component's proof or sampled check fails (a refuted
    /// closed form; exit status 1). An uncertified prime is not a failure:
    /// the verdict is then `open`.
    pub fn failed(&self) -> bool {
        self.components.iter().any(|c| !c.proved())
    }
    /// Whether every component is proved and every factorisation and prime
    /// certified.
    pub fn proved(&self) -> bool {
        self.analysis.minors.certified()
            && self.primes_certified().unwrap_or(false)
            && self.components.iter().all(|c| c.proved())
    }
}

/// Whether a homogeneous ideal with reduced Gröbner basis `basis` is proved
/// prime by Kummer theory: the basis is linear forms (eliminating their
/// leading variables) and k ≥ 2 binomial quadrics uᵢ² − cᵢ·t² in distinct
/// variables uᵢ and one common variable t, none of them a leading variable
/// of a linear form. Then, after the linear forms, Q[u, t, rest]/(uᵢ² − cᵢt²)
/// is a domain iff Q(√c₁, …, √c_k) has degree 2^k, iff no product of a
/// nonempty subset of the cᵢ is a square in Q (every such product is
/// checked). `false` means "not proved". (The ideal is a complete
/// intersection, reduced where t ≠ 0; where t = 0 all uᵢ vanish, a set of
/// smaller dimension, so it is no component.)
pub fn certify_kummer<Q: RationalField>(ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Result<bool> {
    use malachite_base::num::arithmetic::traits::CheckedSqrt;
    let k = ring.coeff();
    let n = ring.nvars();
    let lead_of = |g: &Poly<Q::Elem>| (0..n).find(|&i| ring.exp(g.terms()[0].0, i) > 0);
    let linear_leads: Vec<usize> = basis.iter().filter(|g| ring.degree(g) == Some(1)).filter_map(lead_of).collect();
    let quadrics: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| ring.degree(g) != Some(1)).collect();
    if quadrics.len() < 2 {
        return Ok(false);
    }
    let mut us = Vec::new();
    let mut t_var = None;
    let mut cs: Vec<malachite_q::Rational> = Vec::new();
    for g in &quadrics {
        // Exactly u² − c·t²: two terms, u² with coefficient 1.
        if g.terms().len() != 2 || !k.is_one(&g.terms()[0].1) {
            return Ok(false);
        }
        let e0 = ring.exps(g.terms()[0].0);
        let e1 = ring.exps(g.terms()[1].0);
        let (Some(u), Some(t)) = ((0..n).find(|&i| e0[i] == 2), (0..n).find(|&i| e1[i] == 2)) else {
            return Ok(false);
        };
        if e0.iter().sum::<u32>() != 2 || e1.iter().sum::<u32>() != 2 || u == t {
            return Ok(false);
        }
        if t_var.is_some_and(|tv| tv != t) || us.contains(&u) || linear_leads.contains(&u) || linear_leads.contains(&t)
        {
            return Ok(false);
        }
        t_var = Some(t);
        us.push(u);
        cs.push(-k.to_rational(&g.terms()[1].1));
    }
    if t_var.is_some_and(|t| us.contains(&t)) {
        return Ok(false);
    }
    let is_square = |q: &malachite_q::Rational| -> bool {
        if *q < 0 {
            return false;
        }
        let (num, den) = (q.numerator_ref().clone(), q.denominator_ref().clone());
        num.checked_sqrt().is_some() && den.checked_sqrt().is_some()
    };
    let m = cs.len();
    for mask in 1u32..(1 << m) {
        let mut prod = malachite_q::Rational::from(1);
        for (i, c) in cs.iter().enumerate() {
            if mask & (1 << i) != 0 {
                prod *= c;
            }
        }
        if is_square(&prod) {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Names of the free translation parameters.
const S_NAMES: [&str; 3] = ["s1", "s2", "s3"];

/// The chart of a stratum component: a rational parameterisation when its
/// prime is generated by linear forms, else the normal-form chart.
pub fn chart_of<Q: RationalField>(
    model: &LinearModel<Q>,
    mechanism: &Mechanism,
    c: &StratumComponent<Q::Elem>,
) -> Result<Chart<Q>> {
    let r = &model.ring;
    let k = r.coeff().clone();
    let basis = &c.piece.prime.basis;
    let nfree = 3 - c.rank;
    let half_const = |ring: &PolyRing<Q>| -> Vec3<Q::Elem> {
        std::array::from_fn(|i| ring.constant(k.from_rational(&mechanism.half_sizes()[i])))
    };
    let linear = basis.iter().all(|g| r.degree(g) == Some(1));
    if linear {
        // Reduced basis of linear forms: each g = lc·x_lead + Σ c_j x_j over
        // non-leading x_j.
        let lead: Vec<usize> =
            basis.iter().map(|g| (0..4).find(|&i| r.exp(g.terms()[0].0, i) == 1).expect("a linear form")).collect();
        let free: Vec<usize> = (0..4).filter(|i| !lead.contains(i)).collect();
        let mut names: Vec<&str> = free.iter().map(|&i| ["w", "x", "y", "z"][i]).collect();
        names.extend(&S_NAMES[..nfree]);
        let ring = PolyRing::new(k.clone(), &names, Order::Grevlex)?;
        let mut q: [Poly<Q::Elem>; 4] = std::array::from_fn(|_| ring.zero());
        for (j, &i) in free.iter().enumerate() {
            q[i] = ring.gen(j);
        }
        for (g, &l) in basis.iter().zip(&lead) {
            let lc = g.terms()[0].1.clone();
            let mut v = ring.zero();
            for (m, cf) in g.terms().iter().skip(1) {
                let i = (0..4).find(|&i| r.exp(*m, i) == 1).expect("a linear term");
                let j = free.iter().position(|&f| f == i).expect("reduced: a free variable");
                v = ring.sub(&v, &ring.scale(&ring.gen(j), &k.div(cf, &lc)?));
            }
            q[l] = v;
        }
        let half = half_const(&ring);
        let free_s = (free.len()..free.len() + nfree).collect();
        return Ok(Chart { ring, q, half, ideal: Vec::new(), free: free_s, rank: c.rank });
    }
    let mut names = vec!["w", "x", "y", "z"];
    names.extend(&S_NAMES[..nfree]);
    let ring = PolyRing::new(k.clone(), &names, Order::Grevlex)?;
    let gens: Vec<Poly<Q::Elem>> = (0..4).map(|i| ring.gen(i)).collect();
    let ideal = basis.iter().map(|g| r.substitute(g, &ring, &gens)).collect::<Result<Vec<_>>>()?;
    let q = std::array::from_fn(|i| ring.gen(i));
    let half = half_const(&ring);
    Ok(Chart { ring, q, half, ideal, free: (4..4 + nfree).collect(), rank: c.rank })
}

/// An exact check at a seeded random rational point of a rational chart:
/// the moved vertices Q'i = R·Qi + b substituted into the twelve
/// conditions of [`constraints::derive_for`] (the library's first
/// derivation; the proof used the second, [`geometry`]).
pub fn sample_check<Q: RationalField>(
    proof: &ComponentProof<Q>,
    system: &ConstraintSystem<Q>,
    seed: u64,
) -> Result<Option<(String, bool)>> {
    let chart = &proof.chart;
    if !chart.ideal.is_empty() {
        return Ok(None);
    }
    let r = &chart.ring;
    let k = r.coeff();
    let mut rng = SplitMix64::new(seed);
    for _ in 0..32 {
        let pt: Vec<Q::Elem> = (0..r.nvars())
            .map(|_| {
                let n = (rng.next_u64() % 11) as i64 - 5;
                let d = (rng.next_u64() % 4) as i64 + 1;
                k.div(&k.from_i64(n), &k.from_i64(d)).expect("d > 0")
            })
            .collect();
        let den = r.eval(&proof.den, &pt)?;
        let rot = rotation(r, &chart.q);
        let n2 = r.eval(&rot.n2, &pt)?;
        if k.is_zero(&den) || k.is_zero(&n2) {
            continue;
        }
        let b: Vec<Q::Elem> = proof.num.iter().map(|p| k.div(&r.eval(p, &pt)?, &den)).collect::<Result<Vec<_>>>()?;
        let m: [[Q::Elem; 3]; 3] = {
            let mut out: [[Q::Elem; 3]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| k.zero()));
            for (i, row) in rot.m.iter().enumerate() {
                for (j, e) in row.iter().enumerate() {
                    out[i][j] = k.div(&r.eval(e, &pt)?, &n2)?;
                }
            }
            out
        };
        let mut coords = Vec::new();
        for i in 1..=4 {
            let qv: [Q::Elem; 3] = std::array::from_fn(|c| k.from_rational(&system.mechanism.q(i)[c]));
            let mv = mat_vec(k, &m, &qv);
            for c in 0..3 {
                coords.push(k.add(&mv[c], &b[c]));
            }
        }
        let ok = check_point(system, &coords)?.holds();
        let text = r.vars().iter().zip(&pt).map(|(n, v)| format!("{n} = {}", k.fmt_elem(v))).collect::<Vec<_>>();
        return Ok(Some((text.join(", "), ok)));
    }
    Ok(None)
}

/// The analysis of a numeric box: the manifold pipeline on its mechanism,
/// then a chart, a proof and (for a rational chart) a sampled exact check
/// on every component.
pub fn analyse<Q: RationalField>(spec: &BoxSpec, coeff: Q, budget: &ManifoldBudget) -> Result<BoxAnalysis<Q>> {
    let mechanism = spec.mechanism().ok_or_else(|| crate::error::Error::Unsupported {
        what: "a symbolic box in the numeric analysis (use boxed::symbolic)".into(),
    })?;
    let (system, model, analysis) = manifold::analyse_mechanism(&mechanism, coeff, budget)?;
    let r = &model.ring;
    let k = r.coeff();
    let bp = [k.one(), k.zero(), k.zero(), k.zero()];
    let mut components = Vec::new();
    for (i, (c, comp)) in analysis.cases.components.iter().zip(&analysis.components).enumerate() {
        let p = &c.piece.prime;
        let chart = chart_of(&model, &mechanism, c)?;
        let proof = prove(&chart)?;
        let sample = sample_check(&proof, &system, 0xB0C5_0000 + i as u64)?;
        let mut through_bp = true;
        for g in &p.basis {
            through_bp &= k.is_zero(&r.eval(g, &bp)?);
        }
        let rotation_dimension = p.dimension.saturating_sub(1);
        components.push(BoxComponent {
            name: comp.name.clone(),
            rotations: p.basis.iter().map(|g| r.fmt_elem(g)).collect(),
            rotation_dimension,
            translation_dimension: 3 - c.rank,
            dimension: rotation_dimension + 3 - c.rank,
            real: matches!(c.piece.reality, Reality::Point(_)),
            through_bp,
            rank: c.rank,
            proof,
            sample,
        });
    }
    Ok(BoxAnalysis { spec: spec.clone(), mechanism, system, model, analysis, components })
}

/// The constraint system of a box (re-exported for the front ends).
pub fn system_of<Q: RationalField>(mechanism: &Mechanism, coeff: Q) -> Result<ConstraintSystem<Q>> {
    constraints::derive_for(mechanism, coeff)
}
