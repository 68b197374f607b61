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

pub mod curve;
pub mod function_field;
pub mod geometry;
pub mod least;
pub mod least_params;
pub mod over_field;
pub mod physical;
pub mod poses;
pub mod proofs;
pub mod range;
pub mod single;
pub mod spec;
pub mod symbolic;

use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::mechanism::constraints::{self, check_point, ConstraintSystem};
use crate::mechanism::manifold::components::{ComponentId, Shape};
use crate::mechanism::manifold::strata::{Reality, StratumComponent};
use crate::mechanism::manifold::{self, Analysis, LinearModel, ManifoldBudget};
use crate::mechanism::rotation::rotation;
use crate::mechanism::{mat_vec, Mechanism, Vec3};
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::decompose;
use crate::poly::{Order, Poly, PolyRing};
use crate::rng::SplitMix64;
use geometry::Frames;
use proofs::{prove, Chart, ComponentProof};
pub use spec::{BoxError, BoxSpec, Size};

/// One component of a box's configuration space {(R, b)}.
#[derive(Clone, Debug)]
pub struct BoxComponent<Q: RationalField> {
    /// Its typed identity (the known family, or the computed shape and
    /// ordinal).
    pub id: ComponentId,
    /// Its computed shape (dimensions and degrees of the rotation ideal).
    pub shape: Shape,
    /// Its name (the known family it is, or a name from its computed shape, [`crate::mechanism::manifold::components::shape_name`]).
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
    /// How its reality was decided, as text: `exact real point q = (…)
    /// [(field)], rank A = …, rank [A|c] = …`, or `not decided: …` (then
    /// the verdict is `open`).
    pub reality: String,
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
    /// On a conic component with a rational point: the translation as a
    /// short rational function of q, proved ([`short_translation`]).
    pub short: Option<least::LeastTranslation<Q>>,
    /// On a normal-form chart of rank 3: the translation of least degree
    /// modulo the component's prime, checked there ([`least`]); the
    /// derivation's Cramer quotient stays in [`BoxComponent::proof`].
    pub least: Option<least::LeastTranslation<Q>>,
    /// On a component that is a single rotation (a rational chart with one
    /// quaternion variable): its axis, angle and translations as point +
    /// span, checked on their own ([`single`]).
    pub single: Option<single::SingleRotation<Q>>,
}

impl<Q: RationalField> BoxComponent<Q> {
    /// The translation where it is unique (translation_dimension 0): the
    /// short formula in q on a conic, the least degree form modulo the
    /// prime on a normal-form chart, else the derived Cramer quotient.
    pub fn translation(&self) -> Option<String> {
        if let Some(s) = &self.short {
            return Some(s.text());
        }
        if let Some(l) = &self.least {
            return Some(l.text());
        }
        (self.translation_dimension == 0).then(|| self.proof.translation_text())
    }
    /// Whether the proof, the sampled check (if any) and the short
    /// translation's proof (if any) hold.
    pub fn proved(&self) -> bool {
        self.proof.holds()
            && self.sample.as_ref().is_none_or(|(_, ok)| *ok)
            && self.short.as_ref().is_none_or(|s| s.holds())
            && self.least.as_ref().is_none_or(|l| l.holds())
            && self.single.as_ref().is_none_or(|s| s.holds)
    }
}

/// The analysis of one mechanism over Q: a numeric box, or any mechanism
/// of two rigid frames (issue #23, [`analyse_mechanism`]).
#[derive(Clone, Debug)]
pub struct BoxAnalysis<Q: RationalField> {
    /// The box, when the mechanism is one ([`Mechanism::box_half_sizes`]);
    /// `None` for any other mechanism.
    pub spec: Option<BoxSpec>,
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
    /// The box, for the commands that need one (the catalog of poses, the
    /// range, the report): [`crate::error::Error::Unsupported`] naming
    /// `what` for a mechanism that is not a box.
    pub fn box_spec(&self, what: &str) -> Result<&BoxSpec> {
        self.spec.as_ref().ok_or_else(|| crate::error::Error::Unsupported {
            what: format!("{what} of a mechanism that is not a box (only the box of Makai and Tarnai has one so far)"),
        })
    }
    /// Whether every kept component and hole is certified prime by the
    /// pipeline's [`decompose::certify_prime`] (which includes the Kummer
    /// test of [`certify_kummer`]).
    pub fn primes_certified(&self) -> Result<bool> {
        Ok(self
            .analysis
            .cases
            .components
            .iter()
            .all(|c| c.piece.prime.certified && c.holes.iter().all(|h| h.prime.certified)))
    }
    /// Whether some component's proof or sampled check fails (a refuted
    /// closed form; exit status 1). An uncertified prime is not a failure:
    /// the verdict is then `open`.
    pub fn failed(&self) -> bool {
        self.components.iter().any(|c| !c.proved())
    }
    /// Whether every component is proved, every factorisation and prime
    /// certified, every discarded piece proved to have no rotation (n2 in
    /// it, or a certificate rechecked) and every kept component real (an
    /// exact point; a component whose reality is not decided leaves the
    /// list unproved).
    pub fn proved(&self) -> bool {
        self.analysis.minors.certified()
            && self.primes_certified().unwrap_or(false)
            && self.analysis.cases.reality_decided(&self.model).unwrap_or(false)
            && self.components.iter().all(|c| c.proved())
    }
}

/// Whether the ideal with reduced Gröbner basis `basis` (linear forms and
/// k ≥ 2 quadrics uᵢ² − fᵢ in distinct variables uᵢ, such as the binomials
/// uᵢ² − cᵢ·t² of a box's conics) is proved prime by Kummer theory: the
/// shared test [`decompose::certify_kummer`] with no parameters,
/// which [`decompose::certify_prime`] also runs. `false` means "not
/// proved".
pub fn certify_kummer<Q: RationalField>(ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Result<bool> {
    let factor = |r: &PolyRing<Q>, f: &Poly<Q::Elem>| crate::poly::factor::multivariate::factor(r, f);
    decompose::certify_kummer(ring, decompose::Params { nx: ring.nvars() }, basis, &factor)
}

/// Names of the free translation parameters.
const S_NAMES: [&str; 3] = ["s1", "s2", "s3"];

/// The largest |coordinate| of the integer points tried on a conic
/// ([`conic_point`]).
pub const CONIC_SEARCH_HEIGHT: i64 = 16;

/// The leading variable of a linear element of a reduced basis.
fn lead_var<Q: RationalField>(r: &PolyRing<Q>, g: &Poly<Q::Elem>) -> usize {
    (0..r.nvars()).find(|&i| r.exp(g.terms()[0].0, i) == 1).expect("a linear form")
}

/// q in the ring `ring` from the linear elements of a reduced basis: the
/// free coordinates `free` are given by `images`, each leading coordinate
/// of a linear element g = lc·x_l + Σ c_j·x_j by −Σ (c_j/lc)·x_j.
fn q_from_linear<Q: RationalField>(
    r: &PolyRing<Q>,
    linear: &[&Poly<Q::Elem>],
    free: &[usize],
    ring: &PolyRing<Q>,
    images: &[Poly<Q::Elem>],
) -> Result<[Poly<Q::Elem>; 4]> {
    let k = r.coeff();
    let mut q: [Poly<Q::Elem>; 4] = std::array::from_fn(|_| ring.zero());
    for (j, &i) in free.iter().enumerate() {
        q[i] = images[j].clone();
    }
    for g in linear {
        let l = lead_var(r, g);
        let lc = g.terms()[0].1.clone();
        let mut v = ring.zero();
        for (m, cf) in g.terms().iter().skip(1) {
            let i = (0..4).find(|&i| r.exp(*m, i) == 1).expect("a linear term");
            let j = free.iter().position(|&f| f == i).expect("reduced: a free variable");
            v = ring.sub(&v, &ring.scale(&images[j], &k.div(cf, &lc)?));
        }
        q[l] = v;
    }
    Ok(q)
}

/// A rational point of the conic f = 0 (f a quadratic form in the three
/// coordinates `free` of the quaternion ring, the others absent): the first
/// primitive integer point, by height max |uᵢ| = 1, 2, … up to
/// [`CONIC_SEARCH_HEIGHT`], in lexicographic order, first nonzero
/// coordinate positive. `None` means none was found at these heights (not
/// that the conic has no rational point).
pub fn conic_point<Q: RationalField>(r: &PolyRing<Q>, f: &Poly<Q::Elem>, free: &[usize]) -> Result<Option<[i64; 3]>> {
    let k = r.coeff();
    let gcd = |a: i64, b: i64| -> i64 {
        let (mut a, mut b) = (a.abs(), b.abs());
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    for h in 1..=CONIC_SEARCH_HEIGHT {
        for u0 in -h..=h {
            for u1 in -h..=h {
                for u2 in -h..=h {
                    let u = [u0, u1, u2];
                    if u.iter().map(|c| c.abs()).max() != Some(h) || gcd(gcd(u0, u1), u2) != 1 {
                        continue;
                    }
                    if u.iter().find(|&&c| c != 0).is_some_and(|&c| c < 0) {
                        continue;
                    }
                    let mut pt = vec![k.zero(); r.nvars()];
                    for (j, &i) in free.iter().enumerate() {
                        pt[i] = k.from_i64(u[j]);
                    }
                    if k.is_zero(&r.eval(f, &pt)?) {
                        return Ok(Some(u));
                    }
                }
            }
        }
    }
    Ok(None)
}

/// The rational parameterisation of the conic f = 0 through its rational
/// point p (coordinates `free`), in the first variable t of `ring`: the
/// line through p in the direction d(t) (in the plane u_j = 0 of the first
/// nonzero coordinate j of p: d = (t, 1) in the other two) meets the conic
/// again at u(t) = B(p, d)·d − F(d)·p, B the polar form (F(p) = 0), so
/// F(u(t)) = 0 identically; divided by the gcd of its coordinates.
pub fn conic_parameterisation<Q: RationalField>(
    r: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    free: &[usize],
    p: &[i64; 3],
    ring: &PolyRing<Q>,
) -> Result<Vec<Poly<Q::Elem>>> {
    let k = r.coeff();
    let j = p.iter().position(|&c| c != 0).expect("a nonzero point");
    let others: Vec<usize> = (0..3).filter(|&i| i != j).collect();
    let mut d: Vec<Poly<Q::Elem>> = vec![ring.zero(); 3];
    d[others[0]] = ring.gen(0);
    d[others[1]] = ring.one();
    let pc: Vec<Poly<Q::Elem>> = p.iter().map(|&c| ring.constant(k.from_i64(c))).collect();
    let eval_f = |u: &[Poly<Q::Elem>]| -> Result<Poly<Q::Elem>> {
        let mut images = vec![ring.zero(); r.nvars()];
        for (jj, &i) in free.iter().enumerate() {
            images[i] = u[jj].clone();
        }
        r.substitute(f, ring, &images)
    };
    let fd = eval_f(&d)?;
    let sum: Vec<Poly<Q::Elem>> = (0..3).map(|i| ring.add(&pc[i], &d[i])).collect();
    let b = ring.sub(&eval_f(&sum)?, &fd);
    let mut u: Vec<Poly<Q::Elem>> = (0..3).map(|i| ring.sub(&ring.mul(&b, &d[i]), &ring.mul(&fd, &pc[i]))).collect();
    let g = gcd_list(ring, &u);
    if !g.is_zero() {
        for c in u.iter_mut() {
            *c = ring.exact_div(c, &g).expect("the gcd divides");
        }
    }
    // Integer coefficients, positive leading coefficient of the first
    // nonzero coordinate.
    let mut l = k.one();
    for c in &u {
        for (_, e) in c.terms() {
            l = k.lcm_int(&l, &k.numer_denom(e).1);
        }
    }
    let first = u.iter().find(|c| !c.is_zero()).map(|c| ring.leading_coeff(c));
    if first.is_some_and(|c| k.sign(&c) == std::cmp::Ordering::Less) {
        l = k.neg(&l);
    }
    Ok(u.iter().map(|c| ring.scale(c, &l)).collect())
}

/// The chart of a stratum component: a rational parameterisation when its
/// prime is generated by linear forms, or by linear forms and a quadric in
/// the three other coordinates with a rational point ([`conic_point`],
/// [`conic_parameterisation`]); else the normal-form chart.
pub fn chart_of<Q: RationalField>(
    model: &LinearModel<Q>,
    mechanism: &Mechanism,
    c: &StratumComponent<Q::Elem>,
) -> Result<Chart<Q>> {
    let r = &model.ring;
    let k = r.coeff().clone();
    let basis = &c.piece.prime.basis;
    let nfree = 3 - c.rank;
    let frames_in = |ring: &PolyRing<Q>| Frames::of_mechanism(ring, mechanism);
    let linear: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| r.degree(g) == Some(1)).collect();
    let nonlinear: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| r.degree(g) != Some(1)).collect();
    let lead: Vec<usize> = linear.iter().map(|g| lead_var(r, g)).collect();
    let free: Vec<usize> = (0..4).filter(|i| !lead.contains(i)).collect();
    if nonlinear.is_empty() {
        let mut names: Vec<&str> = free.iter().map(|&i| ["w", "x", "y", "z"][i]).collect();
        names.extend(&S_NAMES[..nfree]);
        let ring = PolyRing::new(k.clone(), &names, Order::Grevlex)?;
        let images: Vec<Poly<Q::Elem>> = (0..free.len()).map(|j| ring.gen(j)).collect();
        let q = q_from_linear(r, &linear, &free, &ring, &images)?;
        let frames = frames_in(&ring);
        let free_s = (free.len()..free.len() + nfree).collect();
        return Ok(Chart { ring, q, frames, ideal: Vec::new(), free: free_s, rank: c.rank, conic: None });
    }
    if let [f] = nonlinear.as_slice() {
        let homogeneous = f.terms().iter().all(|(m, _)| ring_degree(r, *m) == 2);
        if free.len() == 3 && r.degree(f) == Some(2) && homogeneous {
            if let Some(p) = conic_point(r, f, &free)? {
                let mut names = vec!["t"];
                names.extend(&S_NAMES[..nfree]);
                let ring = PolyRing::new(k.clone(), &names, Order::Grevlex)?;
                let u = conic_parameterisation(r, f, &free, &p, &ring)?;
                let q = q_from_linear(r, &linear, &free, &ring, &u)?;
                let pnames: Vec<String> =
                    free.iter().zip(&p).map(|(&i, c)| format!("{} = {c}", ["w", "x", "y", "z"][i])).collect();
                let text = format!(
                    "the conic {} = 0 through the rational point ({}), by the lines through it",
                    r.fmt_elem(f),
                    pnames.join(", ")
                );
                let frames = frames_in(&ring);
                return Ok(Chart {
                    ring,
                    q,
                    frames,
                    ideal: Vec::new(),
                    free: (1..1 + nfree).collect(),
                    rank: c.rank,
                    conic: Some(text),
                });
            }
        }
    }
    let mut names = vec!["w", "x", "y", "z"];
    names.extend(&S_NAMES[..nfree]);
    let ring = PolyRing::new(k.clone(), &names, Order::Grevlex)?;
    let gens: Vec<Poly<Q::Elem>> = (0..4).map(|i| ring.gen(i)).collect();
    let ideal = basis.iter().map(|g| r.substitute(g, &ring, &gens)).collect::<Result<Vec<_>>>()?;
    let q = std::array::from_fn(|i| ring.gen(i));
    let frames = frames_in(&ring);
    Ok(Chart { ring, q, frames, ideal, free: (4..4 + nfree).collect(), rank: c.rank, conic: None })
}

/// The largest degree tried for a short translation ([`short_translation`]).
pub const SHORT_MAX_DEGREE: u32 = 4;

/// The short translation of a component whose chart is a conic's rational
/// parameterisation and whose translation is unique: N(q)/D(q),
/// homogeneous of one degree d ≤ [`SHORT_MAX_DEGREE`] in the quaternion's
/// free coordinates (standard monomials modulo the rotation ideal), the
/// least d with N(q(t))·den(t) − num_i(t)·D(q(t)) = 0 for the derived
/// b = num/den, the first vector of the canonical kernel
/// ([`least::on_parameterisation`], the one search of [`least`]), proved
/// by substituting q(t) into all twelve residual numerators. `None` for
/// other charts or when no degree up to the bound works.
pub fn short_translation<Q: RationalField>(
    model: &LinearModel<Q>,
    c: &StratumComponent<Q::Elem>,
    proof: &ComponentProof<Q>,
) -> Result<Option<least::LeastTranslation<Q>>> {
    let chart = &proof.chart;
    if chart.conic.is_none() || c.rank != 3 || !proof.holds() {
        return Ok(None);
    }
    let r = &model.ring;
    let basis = &c.piece.prime.basis;
    if !basis.iter().any(|g| r.degree(g) != Some(1)) {
        return Ok(None);
    }
    let lead: Vec<usize> = basis.iter().filter(|g| r.degree(g) == Some(1)).map(|g| lead_var(r, g)).collect();
    let free: Vec<usize> = (0..4).filter(|i| !lead.contains(i)).collect();
    let Some(found) = least::on_parameterisation(r, &free, basis, chart, &proof.num, &proof.den, SHORT_MAX_DEGREE)?
    else {
        return Ok(None);
    };
    least::from_found(r, &found, |num, den| least::check_on_parameterisation(r, chart, num, den)).map(Some)
}

/// Whether b = num(q)/den(q) (polynomials of the quaternion ring) satisfies
/// all twelve conditions on the rational chart `chart`: q(t) substituted,
/// every residual numerator of [`proofs::residuals_on`] the zero
/// polynomial and den(q(t)) ≠ 0 ([`least::check_on_parameterisation`]).
/// The check of a short translation, and of its negative controls.
pub fn short_translation_holds<Q: RationalField>(
    model: &LinearModel<Q>,
    chart: &Chart<Q>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<bool> {
    let (residuals, den_image) = least::check_on_parameterisation(&model.ring, chart, num, den)?;
    Ok(!den_image.is_zero() && residuals.iter().all(|(_, p)| p.is_zero()))
}

/// The total degree of a monomial.
fn ring_degree<Q: RationalField>(r: &PolyRing<Q>, m: crate::poly::Mono) -> u32 {
    r.exps(m).iter().sum()
}

/// The seeded random points of a sampled check (this module's): 32 points of `n` rational coordinates u/d, u ∈ [−5, 5],
/// d ∈ [1, 4], from [`SplitMix64`] (the same points on every backend);
/// a check takes the first that avoids its zero denominators.
pub fn sample_points<Q: RationalField>(k: &Q, n: usize, seed: u64) -> impl Iterator<Item = Vec<Q::Elem>> + '_ {
    let mut rng = SplitMix64::new(seed);
    (0..32).map(move |_| {
        (0..n)
            .map(|_| {
                let u = (rng.next_u64() % 11) as i64 - 5;
                let d = (rng.next_u64() % 4) as i64 + 1;
                k.div(&k.from_i64(u), &k.from_i64(d)).expect("d > 0")
            })
            .collect()
    })
}

/// The [`sample_points`] of a rational chart (an empty ideal), in its
/// variables; `None` for a normal-form chart (no point to sample).
pub fn chart_points<Q: RationalField>(chart: &Chart<Q>, seed: u64) -> Option<impl Iterator<Item = Vec<Q::Elem>> + '_> {
    chart.ideal.is_empty().then(|| sample_points(chart.ring.coeff(), chart.ring.nvars(), seed))
}

/// A sample point as text `w = 1/2, x = -3, …` (the chart's variables).
pub fn point_text<Q: RationalField>(r: &PolyRing<Q>, pt: &[Q::Elem]) -> String {
    r.vars().iter().zip(pt).map(|(n, v)| format!("{n} = {}", r.coeff().fmt_elem(v))).collect::<Vec<_>>().join(", ")
}

/// An exact check at a seeded random rational point of a rational chart:
/// the moved vertices Q'i = R·Qi + b substituted into the derived
/// conditions of [`constraints::derive_for`] (the library's first
/// derivation; the proof used the second, [`geometry`]).
pub fn sample_check<Q: RationalField>(
    proof: &ComponentProof<Q>,
    system: &ConstraintSystem<Q>,
    seed: u64,
) -> Result<Option<(String, bool)>> {
    let chart = &proof.chart;
    let Some(points) = chart_points(chart, seed) else {
        return Ok(None);
    };
    let (r, k) = (&chart.ring, chart.ring.coeff());
    for pt in points {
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
        for i in 1..=system.mechanism.q_count() {
            let qv: [Q::Elem; 3] = std::array::from_fn(|c| k.from_rational(&system.mechanism.q(i)[c]));
            let mv = mat_vec(k, &m, &qv);
            for c in 0..3 {
                coords.push(k.add(&mv[c], &b[c]));
            }
        }
        let ok = check_point(system, &coords)?.holds();
        return Ok(Some((point_text(r, &pt), ok)));
    }
    Ok(None)
}

/// The analysis of a numeric box: [`analyse_mechanism`] on its mechanism.
pub fn analyse<Q: RationalField>(spec: &BoxSpec, coeff: Q, budget: &ManifoldBudget) -> Result<BoxAnalysis<Q>> {
    let mechanism = spec.mechanism().ok_or_else(|| crate::error::Error::Unsupported {
        what: "a symbolic box in the numeric analysis (use boxed::symbolic)".into(),
    })?;
    let mut an = analyse_mechanism(&mechanism, coeff, budget)?;
    an.spec = Some(spec.clone());
    Ok(an)
}

/// The analysis of any mechanism over Q (issue #23 item 5): the manifold
/// pipeline on its linear model (the case analysis by rank), then a chart,
/// a proof and (for a rational chart) a sampled exact check on every
/// component, each proof substituting into the residuals of the
/// mechanism's own frames ([`geometry::Frames::of_mechanism`]). A box is
/// recognised ([`BoxAnalysis::spec`]); the components of a box are named
/// by the known families, those of any other mechanism by their computed
/// shape.
pub fn analyse_mechanism<Q: RationalField>(
    mechanism: &Mechanism,
    coeff: Q,
    budget: &ManifoldBudget,
) -> Result<BoxAnalysis<Q>> {
    let mechanism = mechanism.clone();
    let k = mechanism.edge_pairs().len();
    if k < 4 {
        return Err(crate::error::Error::Unsupported {
            what: format!(
                "the case analysis of a mechanism with {k} edge pair{} (it decomposes the 4×4 minors of [A|c], which need at least 4 pairs)",
                if k == 1 { "" } else { "s" }
            ),
        });
    }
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
        let short = short_translation(&model, c, &proof)?;
        let least = least::least_translation(&proof)?;
        let single = single::single_rotation(&mechanism, &proof)?;
        let mut through_bp = true;
        for g in &p.basis {
            through_bp &= k.is_zero(&r.eval(g, &bp)?);
        }
        let rotation_dimension = p.dimension.saturating_sub(1);
        components.push(BoxComponent {
            id: comp.id.clone(),
            shape: comp.shape.clone(),
            name: comp.name.clone(),
            rotations: p.basis.iter().map(|g| r.fmt_elem(g)).collect(),
            rotation_dimension,
            translation_dimension: 3 - c.rank,
            dimension: rotation_dimension + 3 - c.rank,
            real: matches!(c.piece.reality, Reality::Point(_)),
            reality: reality_text(&c.piece.reality, c.piece.reality_text()),
            through_bp,
            rank: c.rank,
            proof,
            sample,
            short,
            least,
            single,
        });
    }
    let spec = mechanism.box_half_sizes().map(|h| {
        let two = malachite_q::Rational::from(2);
        BoxSpec::numeric(std::array::from_fn(|i| &h[i] * &two)).expect("a recognised box has positive sizes")
    });
    Ok(BoxAnalysis { spec, mechanism, system, model, analysis, components })
}

/// How a kept component's reality was decided, as the text of
/// [`BoxComponent::reality`] (`text` is [`manifold::strata::Piece::reality_text`]).
fn reality_text<E>(reality: &Reality<E>, text: String) -> String {
    match reality {
        Reality::Point(_) => format!("exact real point {text}"),
        Reality::Undecided => "not decided: no exact real point found and none shown absent".into(),
        Reality::OnlyOrigin | Reality::Absent(_) => format!("no real point but q = 0: {text}"),
    }
}

/// The constraint system of a box (re-exported for the front ends).
pub fn system_of<Q: RationalField>(mechanism: &Mechanism, coeff: Q) -> Result<ConstraintSystem<Q>> {
    constraints::derive_for(mechanism, coeff)
}
