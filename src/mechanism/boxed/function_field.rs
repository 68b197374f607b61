//! The box over the function field Q(a) of its half-sizes (issue #12
//! §1–2, claim B03): the case analysis of [`crate::mechanism::manifold::strata`]
//! computed with the half-sizes as parameters, never by specialisation.
//!
//! The ring is Q[w, x, y, z, a…] with the block order w..z ≫ a
//! ([`Params`]): the linear model of [`super::geometry::linear_rows`] with
//! the half-sizes as polynomials, the minors of [A|c] and of A, and at each
//! rank r = 3, 2, 1, 0 the minimal primes over Q(a) of L + I_{r+1}([A|c])
//! for the pieces L of the level above: the one case analysis of
//! [`by_rank`] run over the coefficient domain [`Params`] (Gröbner bases
//! over Q(a), factors over Q in all seven variables by Gauss's lemma). Every decomposition is proved complete over Q(a)
//! ([`Completeness`]): each prime contains the generators (normal forms
//! over Q(a) vanish) and every product of one generator from each prime
//! lies in the radical of the generators (Rabinowitsch with parameters,
//! [`radical_contains_params`]), so V(generators) is exactly the union of
//! the primes' zero sets.
//!
//! *Special cases, derived*: every polynomial of Q[a] the computation met
//! (leading coefficients of the bases over Q(a), contents dropped as
//! units, witnesses of unit ideals and of the radical memberships, contents
//! of nonzero remainders that decided a non-containment, determinants of
//! the quadratic forms among the primes' generators) is factored; off the
//! zero sets of those factors the whole computation specialises
//! (Gianni–Kalkbrener). Factors with all coefficients of one sign have no
//! zero with positive sizes and are set aside; each other factor is a
//! special case: a linear one (a1 = a2, a3 = 1/2, …) is substituted and
//! analysed the same way over the smaller function field (to depth
//! [`MAX_CASE_DEPTH`]); a nonlinear one is reported as not analysed.
//!
//! Canonical form: components in the order of the case analysis (rank
//! descending, then dimension descending, then text), bases as
//! reduced bases over Q(a) ([`CoefficientDomain::groebner`] on [`Params`],
//! unique), conditions sorted by text.

use super::geometry::linear_rows;
use super::spec::{BoxSpec, Size};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::Matrix;
use crate::mechanism::manifold::strata::{by_rank, RankCases, Step};
use crate::mechanism::memo;
use crate::poly::factor;
use crate::poly::groebner::decompose::{contains_all_over, CoefficientDomain, Params, Prime};
use crate::poly::groebner::ideal::radical_contains_params;
use crate::poly::groebner::Options;
use crate::poly::{Order, Poly, PolyRing};
use malachite_q::Rational;
use rayon::prelude::*;
use std::sync::Mutex;

/// The parameter names of a box on a rational curve of sizes: the
/// homogeneous coordinates (t : s) of the curve's parameter. The model is
/// homogeneous in the sizes (B03's obligation), so the box a(t) and the
/// box s^d·a(t/s) have the same analysis; in the homogeneous form the
/// Gröbner bases over Q(t, s) stay homogeneous in the parameters and
/// small (the quadric's box: 37 s, against more than 475 s over Q(t)).
pub const CURVE_NAMES: [&str; 2] = ["t", "s"];

/// How deep special cases of special cases are analysed.
pub const MAX_CASE_DEPTH: usize = 3;

/// Above this many generator products, the completeness proof checks the
/// generators of the intersection of the primes instead (the same radical;
/// at the special quartic's box a(t) one hole has 8 primes of 3
/// generators each, 3⁸ = 6561 products but an intersection of 11
/// generators).
pub const PRODUCTS_BY_INTERSECTION: usize = 8;

/// The powers f, f², …, f^k tried modulo the reduced basis before a
/// radical membership over Q(a) goes to Rabinowitsch ([`all_in_radical`]).
pub const RADICAL_POWERS: usize = 3;

/// Generators of P1 ∩ … ∩ Pk in Q[x, a] (the ideals of the bases), by
/// elimination: P ∩ Q = (t·P + (1 − t)·Q) ∩ Q[x, a]. Extension to Q(a)
/// commutes with finite intersections, so they generate the intersection
/// over Q(a) too.
pub fn intersection<Q: RationalField>(
    ring: &PolyRing<Q>,
    primes: &[Prime<Q::Elem>],
    opts: &Options,
) -> Result<Vec<Poly<Q::Elem>>> {
    let Some(first) = primes.first() else {
        return Ok(vec![ring.one()]);
    };
    let mut acc = first.basis.clone();
    let mut names: Vec<String> = vec!["intersection_t".into()];
    names.extend(ring.vars().iter().cloned());
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let big = PolyRing::new(ring.coeff().clone(), &refs, Order::Grevlex)?;
    let up: Vec<Poly<Q::Elem>> = (0..ring.nvars()).map(|i| big.gen(i + 1)).collect();
    let t = big.gen(0);
    let one_minus_t = big.sub(&big.one(), &t);
    for p in &primes[1..] {
        let mut gs = Vec::new();
        for g in &acc {
            gs.push(big.mul(&t, &ring.substitute(g, &big, &up)?));
        }
        for g in &p.basis {
            gs.push(big.mul(&one_minus_t, &ring.substitute(g, &big, &up)?));
        }
        if p.basis.is_empty() || acc.is_empty() {
            // The zero ideal: the intersection is zero.
            return Ok(Vec::new());
        }
        let ideal = crate::poly::groebner::eliminate(&big, &gs, &["intersection_t"], opts)?;
        let small = ideal.ring();
        let back: Vec<Poly<Q::Elem>> = (0..small.nvars()).map(|i| ring.gen(i)).collect();
        acc = ideal.basis().iter().map(|g| small.substitute(g, ring, &back)).collect::<Result<_>>()?;
    }
    Ok(acc)
}

/// Whether every polynomial of `fs` lies in the radical of `gens` over
/// Q(a). First the ideal itself (f ∈ I·Q(a)[x] implies f ∈ √(I·Q(a)[x])):
/// a normal form modulo `basis`, the reduced basis over Q(a) of the
/// generators (when not the unit ideal); Rabinowitsch
/// (one Gröbner basis each, with one more variable, its witness in Q[a]
/// pushed) only for those that do not reduce to zero.
fn all_in_radical<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    gens: &[Poly<Q::Elem>],
    basis: Option<&[Poly<Q::Elem>]>,
    fs: &[Poly<Q::Elem>],
    opts: &Options,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<bool> {
    // Each membership on rayon's pool (independent); read in the order of
    // `fs`, so the witnesses pushed and the answer are a sequential run's.
    let memberships: Vec<Result<Membership<Q::Elem>>> = fs
        .par_iter()
        .map(|f| {
            if let Some(b) = basis {
                if params.normal_form(ring, f, b)?.is_zero() {
                    return Ok(Membership::InIdeal);
                }
                // A power of f in the ideal over Q(a) (normal form zero
                // modulo the reduced basis, whose leading coefficients are
                // conditions already): f is in the radical, with no
                // Gröbner basis of ⟨gens, 1 − t·f⟩.
                let mut power = f.clone();
                for _ in 1..RADICAL_POWERS {
                    power = ring.mul(&power, f);
                    if params.normal_form(ring, &power, b)?.is_zero() {
                        return Ok(Membership::InIdeal);
                    }
                }
            }
            Ok(match radical_contains_params(ring, params.nx, gens, f, opts)? {
                Some(h) => Membership::InRadical(h),
                None => Membership::Outside,
            })
        })
        .collect();
    for m in memberships {
        match m? {
            Membership::InIdeal => {}
            Membership::InRadical(h) => conditions.push(h),
            Membership::Outside => return Ok(false),
        }
    }
    Ok(true)
}

/// How a polynomial lies in the radical of the generators over Q(a)
/// ([`all_in_radical`]).
enum Membership<E> {
    /// In the ideal itself (normal form zero).
    InIdeal,
    /// In the radical by Rabinowitsch, with its witness in Q[a].
    InRadical(Poly<E>),
    /// Not shown in the radical.
    Outside,
}

/// The generators made primitive over Q[a] (contents pushed to
/// `conditions`), without repeats, as the decomposition takes them.
fn primitive_gens<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    gens: &[Poly<Q::Elem>],
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Vec<Poly<Q::Elem>>> {
    let mut out: Vec<Poly<Q::Elem>> = Vec::new();
    for g in gens.iter().filter(|g| !g.is_zero()) {
        let (p, c) = params.primitive(ring, g)?;
        conditions.push(c);
        if !out.contains(&p) {
            out.push(p);
        }
    }
    Ok(out)
}

/// One term of a half-size polynomial: the exponents of the parameters
/// (one per name) and the coefficient.
pub type SizeTerm = (Vec<u32>, Rational);

/// A box whose half-sizes are polynomials in parameters: half-size i is
/// `Σ c·∏_j names[j]^e_j` over the terms `(e, c)` of `half[i]`. The case
/// analysis substitutes affine forms (a hyperplane a1 = a2) and, on a
/// rational curve of sizes, polynomials in one parameter t
/// ([`ParamBox::on_curve`]).
///
/// Canonical form: the terms of each half-size in the order of the
/// polynomial of [`ParamBox::ring`] (block order), zero terms dropped, so
/// equal boxes compare equal.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamBox {
    /// The parameter names (a1, a2, a3 for the sizes of positions 1, 2, 3;
    /// t on a curve).
    pub names: Vec<String>,
    /// The half-sizes as polynomials (terms in canonical order).
    pub half: [Vec<SizeTerm>; 3],
}

impl ParamBox {
    /// The box of a spec: each name becomes the half-size parameter `ai`
    /// of its first position i; numbers are constants (their halves).
    pub fn of_spec(spec: &BoxSpec) -> ParamBox {
        let names = spec.names();
        let first: Vec<usize> = names
            .iter()
            .map(|n| spec.sizes().iter().position(|s| matches!(s, Size::Name(m) if m == n)).expect("a name"))
            .collect();
        let ring = Self::names_ring(&first.iter().map(|p| format!("a{}", p + 1)).collect::<Vec<_>>());
        let half: [Poly<Rational>; 3] = std::array::from_fn(|i| match &spec.sizes()[i] {
            Size::Number(r) => ring.constant(r / Rational::from(2)),
            Size::Name(n) => ring.gen(4 + names.iter().position(|m| m == n).expect("a name")),
        });
        ParamBox::from_polys(&ring, &half)
    }
    /// The ring Q[w, x, y, z, names…] over malachite in which the
    /// half-sizes are kept (block order).
    fn names_ring(names: &[String]) -> PolyRing<crate::field::QMal> {
        let mut vars = vec!["w".to_string(), "x".into(), "y".into(), "z".into()];
        vars.extend(names.iter().cloned());
        let refs: Vec<&str> = vars.iter().map(|s| s.as_str()).collect();
        PolyRing::new(crate::field::QMal, &refs, Order::Block { first: 4 }).expect("valid names")
    }
    /// The box with half-sizes `half`, polynomials of `ring` = Q[w, x, y,
    /// z, names…] (from [`ParamBox::ring`]) free of w, x, y, z.
    pub fn from_polys(ring: &PolyRing<crate::field::QMal>, half: &[Poly<Rational>; 3]) -> ParamBox {
        let names: Vec<String> = ring.vars()[4..].to_vec();
        let half = std::array::from_fn(|i| {
            half[i].terms().iter().map(|(m, c)| (ring.exps(*m)[4..].to_vec(), c.clone())).collect()
        });
        ParamBox { names, half }
    }
    /// Whether this is a box on a rational curve of sizes, with the
    /// homogeneous parameters [`CURVE_NAMES`] (from [`CurveCase`]).
    pub fn is_curve(&self) -> bool {
        self.names == CURVE_NAMES
    }
    /// Whether every half-size is affine in the parameters (the boxes of a
    /// spec and their hyperplane sections).
    pub fn is_affine(&self) -> bool {
        self.half.iter().all(|h| h.iter().all(|(e, _)| e.iter().sum::<u32>() <= 1))
    }
    /// The ring Q[w, x, y, z, names…] with the block order (4 main variables).
    pub fn ring<Q: RationalField>(&self, coeff: Q) -> Result<PolyRing<Q>> {
        let mut vars = vec!["w".to_string(), "x".into(), "y".into(), "z".into()];
        vars.extend(self.names.iter().cloned());
        let refs: Vec<&str> = vars.iter().map(|s| s.as_str()).collect();
        PolyRing::new(coeff, &refs, Order::Block { first: 4 })
    }
    /// The half-sizes as polynomials of `ring` (from [`ParamBox::ring`]).
    pub fn half_polys<Q: RationalField>(&self, ring: &PolyRing<Q>) -> [Poly<Q::Elem>; 3] {
        let k = ring.coeff();
        std::array::from_fn(|i| {
            let terms = self.half[i]
                .iter()
                .map(|(e, c)| {
                    let mut full = vec![0; 4];
                    full.extend(e.iter().copied());
                    (full, k.from_rational(c))
                })
                .collect();
            ring.from_terms(terms).expect("exponents within the ring's bounds")
        })
    }
    /// The half-sizes as text (`a1`, `1/2`, `a1 + 1/2`).
    pub fn half_texts(&self) -> Vec<String> {
        let ring = self.ring(crate::field::QMal).expect("valid names");
        self.half_polys(&ring).iter().map(|p| ring.fmt_elem(p)).collect()
    }
    /// The box on the hyperplane `form` = 0 of the parameters (`form`
    /// affine, constant first): its last parameter with a nonzero
    /// coefficient is solved for and substituted. `None` for a constant
    /// form.
    pub fn on_hyperplane(&self, form: &[Rational]) -> Option<ParamBox> {
        self.on_hyperplane_with_images(form).map(|(b, _)| b)
    }
    /// [`ParamBox::on_hyperplane`] and the images of this box's parameters
    /// as affine forms in the new box's parameters (constant first).
    pub fn on_hyperplane_with_images(&self, form: &[Rational]) -> Option<(ParamBox, Vec<Vec<Rational>>)> {
        let j = (1..form.len()).rev().find(|&j| form[j] != 0)?;
        // a_j = −(form[0] + Σ_{i≠j} form[i]·a_i) / form[j].
        let sol: Vec<Rational> =
            (0..form.len()).map(|i| if i == j { Rational::from(0) } else { -(&form[i] / &form[j]) }).collect();
        let mut names = self.names.clone();
        names.remove(j - 1);
        let images: Vec<Vec<Rational>> = (1..form.len())
            .map(|i| {
                let mut v = vec![Rational::from(0); form.len()];
                if i == j {
                    v.clone_from(&sol);
                } else {
                    v[i] = Rational::from(1);
                }
                v.remove(j);
                v
            })
            .collect();
        let old = Self::names_ring(&self.names);
        let new = Self::names_ring(&names);
        let mut subs: Vec<Poly<Rational>> = (0..4).map(|i| new.gen(i)).collect();
        for form in &images {
            let mut p = new.constant(form[0].clone());
            for (i, c) in form[1..].iter().enumerate() {
                p = new.add(&p, &new.scale(&new.gen(4 + i), c));
            }
            subs.push(p);
        }
        let half: [Poly<Rational>; 3] = std::array::from_fn(|h| {
            old.substitute(&self.half_polys(&old)[h], &new, &subs).expect("the same coefficient field")
        });
        Some((ParamBox::from_polys(&new, &half), images))
    }
    /// The box on a curve a(t) (one parameter t) in homogeneous form: the
    /// parameters (t : s) of [`CURVE_NAMES`], each half-size s^d·a_i(t/s)
    /// with d the largest degree in t (the same analysis, the model being
    /// homogeneous in the sizes).
    pub fn homogenised(&self) -> Result<ParamBox> {
        if self.names.len() != 1 {
            return Err(Error::Unsupported { what: format!("homogenising a box with parameters {:?}", self.names) });
        }
        let d = self.half.iter().flat_map(|h| h.iter().map(|(e, _)| e[0])).max().unwrap_or(0);
        let half =
            std::array::from_fn(|i| self.half[i].iter().map(|(e, c)| (vec![e[0], d - e[0]], c.clone())).collect());
        let names = CURVE_NAMES.map(String::from).to_vec();
        // Canonical term order: through the ring of the new names.
        let raw = ParamBox { names, half };
        let ring = Self::names_ring(&raw.names);
        Ok(ParamBox::from_polys(&ring, &raw.half_polys(&ring)))
    }
    /// The box whose parameters are the polynomials `images` (one per
    /// parameter of this box) of `ring` = Q[w, x, y, z, t…] (free of w, x,
    /// y, z): the box on a parameterised curve (or surface) of sizes.
    pub fn on_curve(&self, ring: &PolyRing<crate::field::QMal>, images: &[Poly<Rational>]) -> Result<ParamBox> {
        let old = Self::names_ring(&self.names);
        let mut subs: Vec<Poly<Rational>> = (0..4).map(|i| ring.gen(i)).collect();
        subs.extend(images.iter().cloned());
        let half_old = self.half_polys(&old);
        let half: [Poly<Rational>; 3] = [
            old.substitute(&half_old[0], ring, &subs)?,
            old.substitute(&half_old[1], ring, &subs)?,
            old.substitute(&half_old[2], ring, &subs)?,
        ];
        Ok(ParamBox::from_polys(ring, &half))
    }
}

/// One decomposition over Q(a) and its completeness proof.
#[derive(Clone, Debug)]
pub struct Decomposed<E> {
    /// The rank level r (the generators are L + I_{r+1}([A|c]), or a hole's
    /// P + I_r(A)).
    pub level: usize,
    /// What was decomposed (`level` or `hole`).
    pub what: &'static str,
    /// The generators.
    pub gens: Vec<Poly<E>>,
    /// The minimal primes over Q(a).
    pub primes: Vec<Prime<E>>,
    /// The proof that V(gens) is the union of the primes' zero sets.
    pub completeness: Completeness,
    /// Wall-clock seconds of the decomposition and of its completeness
    /// proof (for the timing example; not part of any report).
    pub seconds: (f64, f64),
}

/// The completeness of one decomposition over Q(a).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Completeness {
    /// Every prime contains every generator (normal forms over Q(a) zero).
    pub contains: bool,
    /// Every product of one generator of each prime lies in the radical of
    /// the generators over Q(a) (so their product ideal does).
    pub radical: bool,
    /// How many products were checked.
    pub products: usize,
}

impl Completeness {
    /// Whether both halves hold.
    pub fn holds(&self) -> bool {
        self.contains && self.radical
    }
}

/// The completeness of a decomposition of V(gens) into the primes
/// `primes` over Q(a) (see [`Completeness`]); the Q[a] witnesses of the
/// radical memberships are pushed to `conditions`. Used by the analysis
/// and, with a prime dropped or perturbed, by its negative controls.
pub fn completeness<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    gens: &[Poly<Q::Elem>],
    primes: &[Prime<Q::Elem>],
    opts: &Options,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Completeness> {
    completeness_in(ring, &params, gens, primes, opts, conditions)
}

/// [`completeness`] with the reduced basis of the generators from
/// `domain` ([`Params`], or [`Remembering`] where the decomposition of
/// the same generators already computed it).
fn completeness_in<Q: RationalField, D: CoefficientDomain<Q> + HasParams>(
    ring: &PolyRing<Q>,
    domain: &D,
    gens: &[Poly<Q::Elem>],
    primes: &[Prime<Q::Elem>],
    opts: &Options,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Completeness> {
    let params = domain.params();
    // The reduced basis over Q(a) of the generators (its leading
    // coefficients pushed to the conditions, as the decomposition of these
    // generators pushed them): it generates the same ideal over Q(a) as
    // the generators, with far fewer and smaller elements, so "P contains
    // the generators" is checked on it, and the memberships below reduce
    // modulo it. `None`: the unit ideal over Q(a).
    let basis = domain.groebner(ring, &primitive_gens(ring, params, gens, conditions)?, opts, conditions)?;
    let mut contains = true;
    for p in primes {
        contains &= match &basis {
            Some(b) => contains_all_over(&params, ring, &p.basis, b, conditions)?,
            None => contains_all_over(&params, ring, &p.basis, gens, conditions)?,
        };
    }
    let total: usize = primes.iter().map(|p| p.basis.len().max(1)).fold(1, usize::saturating_mul);
    if total > PRODUCTS_BY_INTERSECTION {
        // The same radical: √(P1⋯Pk) = √(P1 ∩ … ∩ Pk); the intersection
        // has far fewer generators than the product.
        let gs = intersection(ring, primes, opts)?;
        let radical = all_in_radical(ring, params, gens, basis.as_deref(), &gs, opts, conditions)?;
        return Ok(Completeness { contains, radical, products: gs.len() });
    }
    let mut products = vec![ring.one()];
    for p in primes {
        let mut next = Vec::new();
        for a in &products {
            for g in &p.basis {
                next.push(ring.mul(a, g));
            }
            if p.basis.is_empty() {
                next.push(a.clone());
            }
        }
        products = next;
    }
    let radical = all_in_radical(ring, params, gens, basis.as_deref(), &products, opts, conditions)?;
    Ok(Completeness { contains, radical, products: products.len() })
}

/// A component over Q(a): generic rank r of A on it.
#[derive(Clone, Debug)]
pub struct FieldComponent<E> {
    /// The generic rank of A.
    pub rank: usize,
    /// Its prime over Q(a).
    pub prime: Prime<E>,
    /// Where the rank drops (components of P + I_r(A) with real points).
    pub holes: Vec<Prime<E>>,
    /// Whether its rotations contain the identity (every generator vanishes
    /// at q = (1, 0, 0, 0) identically in a).
    pub through_bp: bool,
    /// Real: `Some(true)` for a linear prime (a real subspace of dimension
    /// ≥ 1 for every real a); `None` when not decided over Q(a).
    pub real: Option<bool>,
}

impl<E> FieldComponent<E> {
    /// The dimension of its set of rotations (projective).
    pub fn rotation_dimension(&self) -> usize {
        self.prime.dimension.saturating_sub(1)
    }
}

/// A condition on the sizes and what happens there.
#[derive(Clone, Debug)]
pub struct FieldCase<Q: RationalField> {
    /// The irreducible polynomial of Q[a] (as text, `= 0`).
    pub condition: String,
    /// The analysis on its zero set, when it is linear (substituted).
    pub analysis: Option<Box<FieldAnalysis<Q>>>,
    /// The images of the parameters in the case's parameters (affine
    /// forms, constant first), when analysed.
    pub images: Vec<Vec<Rational>>,
    /// The parameter solved for (index into the box's names), when
    /// analysed.
    pub solved: Option<usize>,
    /// Why it was not substituted, when not.
    pub not_analysed: Option<String>,
    /// The analysis on a rational parameterisation of its zero set, when
    /// it is a rational curve of sizes ([`rational_curve`]).
    pub curve: Option<Box<CurveCase<Q>>>,
}

/// A special condition analysed on a rational parameterisation a(t) of
/// its zero set: the box s^d·a(t/s) over Q(t, s), recursively (its own
/// conditions are binary forms in (t, s): those with no admissible real
/// root are set aside by an exact root count, linear ones are single
/// boxes with sizes in Q analysed over Q, the others are special points,
/// [`FieldAnalysis::special_points`]), and the point t = ∞.
#[derive(Clone, Debug)]
pub struct CurveCase<Q: RationalField> {
    /// The parameterisation and its exact checks.
    pub param: CurveParam<Q>,
    /// The box s^d·a(t/s) (half-sizes binary forms in t, s).
    pub box_: ParamBox,
    /// The analysis of that box over Q(t, s), when run
    /// ([`analyse_with_curves`]).
    pub analysis: Option<FieldAnalysis<Q>>,
    /// The admissible intervals of t (all sizes of one sign), as text.
    pub admissible: String,
    /// Whether the sizes at t = ∞ are admissible.
    pub infinity_admissible: bool,
    /// The analysis over Q of the box at t = ∞, when admissible.
    pub at_infinity: Option<FieldAnalysis<Q>>,
}

impl<Q: RationalField> CurveCase<Q> {
    /// Whether the parameterisation is verified and the analyses on it are
    /// proved (recursively), t = ∞ included when admissible.
    pub fn proved(&self) -> bool {
        self.param.holds()
            && self.analysis.as_ref().is_some_and(|a| a.proved())
            && (!self.infinity_admissible || self.at_infinity.as_ref().is_some_and(|a| a.proved()))
    }
}

/// The analysis of a box over Q(a).
#[derive(Clone, Debug)]
pub struct FieldAnalysis<Q: RationalField> {
    /// The box.
    pub box_: ParamBox,
    /// The ring Q[w, x, y, z, a…] (block order).
    pub ring: PolyRing<Q>,
    /// The components with real rotations.
    pub components: Vec<FieldComponent<Q::Elem>>,
    /// Components whose only real point is q = 0 (n2 in the prime).
    pub discarded: Vec<(usize, Prime<Q::Elem>)>,
    /// Every decomposition made, with its completeness proof.
    pub decompositions: Vec<Decomposed<Q::Elem>>,
    /// The special conditions (irreducible, with possible positive zeros).
    pub conditions: Vec<Poly<Q::Elem>>,
    /// The conditions set aside: no zero with positive sizes (all
    /// coefficients of one sign).
    pub excluded: Vec<Poly<Q::Elem>>,
    /// On a curve box a(t : s): the conditions (binary forms) set aside
    /// because none of their real roots is admissible ([`admissible_roots`]).
    pub no_admissible_root: Vec<Poly<Q::Elem>>,
    /// Whether every kept prime and hole is certified prime over Q(a).
    pub certified: bool,
    /// Nonlinear prime generators whose specialisation is not controlled
    /// by the conditions (not quadratic forms).
    pub uncontrolled: Vec<String>,
    /// The special cases (one per condition).
    pub cases: Vec<FieldCase<Q>>,
}

/// The analysis that covers a size vector, with the values of its
/// parameters there ([`FieldAnalysis::covering`]).
pub type Covering<'a, Q> = (&'a FieldAnalysis<Q>, Vec<<Q as crate::field::Ring>::Elem>);

impl<Q: RationalField> FieldAnalysis<Q> {
    /// Whether every decomposition is proved complete over Q(a).
    pub fn complete(&self) -> bool {
        self.decompositions.iter().all(|d| d.completeness.holds())
    }
    /// Whether the analysis is proved for every box off the conditions:
    /// complete, certified, nothing uncontrolled.
    pub fn generic_proved(&self) -> bool {
        self.complete() && self.certified && self.uncontrolled.is_empty()
    }
    /// Whether it is proved here and in every special case, recursively.
    pub fn proved(&self) -> bool {
        self.generic_proved()
            && self.cases.iter().all(|c| {
                c.analysis.as_ref().is_some_and(|a| a.proved()) || c.curve.as_ref().is_some_and(|cc| cc.proved())
            })
    }
    /// The conditions not analysed (text), recursively, with the box they
    /// arose in.
    pub fn missing(&self) -> Vec<String> {
        let mut out = Vec::new();
        for c in &self.cases {
            match (&c.analysis, &c.curve) {
                (Some(a), _) => out.extend(a.missing()),
                (None, Some(cc)) => {
                    if !cc.param.holds() {
                        out.push(format!("{}: the parameterisation is not verified", c.condition));
                    }
                    match &cc.analysis {
                        Some(a) => out.extend(a.missing()),
                        // The same words as an unparameterised condition
                        // (the symbolic report prints them); box-claims
                        // lists the parameterisation beside them.
                        None => out.push(format!(
                            "{} = 0 at half-sizes ({}): {}",
                            c.condition,
                            self.box_.half_texts().join(", "),
                            c.not_analysed.as_deref().unwrap_or("not analysed")
                        )),
                    }
                    if cc.infinity_admissible {
                        match &cc.at_infinity {
                            Some(a) => out.extend(a.missing()),
                            None => out.push(format!("{}: the box at t = oo not analysed", c.condition)),
                        }
                    }
                }
                (None, None) => out.push(format!(
                    "{} = 0 at half-sizes ({}): {}",
                    c.condition,
                    self.box_.half_texts().join(", "),
                    c.not_analysed.as_deref().unwrap_or("not analysed")
                )),
            }
        }
        if !self.complete() {
            out.push(format!("completeness at half-sizes ({}) not proved", self.box_.half_texts().join(", ")));
        }
        if !self.certified {
            out.push(format!("a prime at half-sizes ({}) not certified", self.box_.half_texts().join(", ")));
        }
        for u in &self.uncontrolled {
            out.push(format!("specialisation of {u} not controlled"));
        }
        out
    }
    /// The components as one canonical line: `rank r, rotation dimension
    /// d: [prime]` joined by `; ` (a fact of B03 and of its special cases).
    pub fn components_text(&self) -> String {
        self.components
            .iter()
            .map(|c| {
                format!(
                    "rank {}, rotation dimension {}: {}",
                    c.rank,
                    c.rotation_dimension(),
                    c.prime.to_text(&self.ring)
                )
            })
            .collect::<Vec<_>>()
            .join("; ")
    }
    /// A component as text: `rank r: [basis]`.
    pub fn prime_text(&self, c: &FieldComponent<Q::Elem>) -> String {
        format!("rank {}: {}", c.rank, c.prime.to_text(&self.ring))
    }
    /// The component's rotations as text.
    pub fn rotations(&self, c: &FieldComponent<Q::Elem>) -> Vec<String> {
        c.prime.basis.iter().map(|g| self.ring.fmt_elem(g)).collect()
    }
    /// The analysis that covers the numeric half-sizes `at` (one value per
    /// parameter): this one when no condition vanishes there, else the
    /// analysed case whose condition vanishes (recursively, with the solved
    /// parameter dropped). `None` when a vanishing condition was not
    /// analysed. Returns the analysis and the values of its parameters.
    pub fn covering(&self, at: &[Q::Elem]) -> Result<Option<Covering<'_, Q>>> {
        let k = self.ring.coeff();
        let mut pt = vec![k.zero(); 4];
        pt.extend(at.iter().cloned());
        for (c, p) in self.cases.iter().zip(&self.conditions) {
            if k.is_zero(&self.ring.eval(p, &pt)?) {
                let (Some(sub), Some(j)) = (&c.analysis, c.solved) else {
                    return Ok(None);
                };
                let mut rest = at.to_vec();
                rest.remove(j);
                return sub.covering(&rest);
            }
        }
        Ok(Some((self, at.to_vec())))
    }
    /// The cross-check at a numeric box: the components of this analysis
    /// (the one covering `at`) specialised at `at`, against the numeric
    /// primes `numeric` (rank and reduced basis in `target` = Q[w, x, y,
    /// z]): (every numeric prime is a specialisation, the components over
    /// Q(a) with no numeric counterpart, as text).
    pub fn cross_check(
        &self,
        target: &PolyRing<Q>,
        at: &[Q::Elem],
        numeric: &[(usize, Vec<Poly<Q::Elem>>)],
        opts: &Options,
    ) -> Result<(bool, Vec<String>)> {
        let mut seen = vec![false; numeric.len()];
        let mut extra = Vec::new();
        for c in &self.components {
            let b = specialise(&self.ring, target, &c.prime.basis, at, opts)?;
            match numeric.iter().position(|(r, n)| *r == c.rank && *n == b) {
                Some(j) => seen[j] = true,
                None => extra.push(format!(
                    "rank {}: {} (at the box: [{}])",
                    c.rank,
                    c.prime.to_text(&self.ring),
                    b.iter().map(|g| target.fmt_elem(g)).collect::<Vec<_>>().join(", ")
                )),
            }
        }
        Ok((seen.iter().all(|x| *x), extra))
    }
    /// The number of boxes analysed (this one and every special case).
    pub fn boxes(&self) -> usize {
        1 + self.cases.iter().filter_map(|c| c.analysis.as_ref()).map(|a| a.boxes()).sum::<usize>()
            + self
                .cases
                .iter()
                .filter_map(|c| c.curve.as_ref())
                .map(|cc| {
                    cc.analysis.as_ref().map_or(0, |a| a.boxes()) + cc.at_infinity.as_ref().map_or(0, |a| a.boxes())
                })
                .sum::<usize>()
    }
}

/// The linear model [A|c] over Q[w, x, y, z, a]: the rows of
/// [`linear_rows`], each divided by n2 while it divides all four entries
/// (as the numeric pipeline's model) and by its content over Q[a] (a
/// condition).
fn model<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    half: &[Poly<Q::Elem>; 3],
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Matrix<Poly<Q::Elem>>> {
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    let n2 = (0..4).fold(ring.zero(), |s, i| ring.add(&s, &ring.mul(&q[i], &q[i])));
    let mut rows = Vec::new();
    for (a, c) in linear_rows(ring, half, &q) {
        let mut row = vec![a[0].clone(), a[1].clone(), a[2].clone(), c];
        while row.iter().any(|p| !p.is_zero()) && row.iter().all(|p| ring.exact_div(p, &n2).is_some()) {
            row = row.iter().map(|p| ring.exact_div(p, &n2).expect("checked")).collect();
        }
        let cs: Vec<Poly<Q::Elem>> = row.iter().map(|p| params.content(ring, p)).collect::<Result<_>>()?;
        let g = crate::poly::gcd::gcd_list(ring, &cs);
        if !g.is_zero() && !ring.is_constant(&g) {
            conditions.push(g.clone());
            row = row.iter().map(|p| ring.exact_div(p, &g).ok_or(Error::NotDivisible)).collect::<Result<_>>()?;
        }
        rows.push(row);
    }
    Ok(Matrix::from_fn(rows.len(), 4, |i, j| rows[i][j].clone()))
}

/// The analysis over Q(a) of `bx` (see the module documentation),
/// special cases analysed to depth [`MAX_CASE_DEPTH`].
pub fn analyse<Q: RationalField>(bx: &ParamBox, coeff: Q, opts: &Options) -> Result<FieldAnalysis<Q>> {
    analyse_with_curves(bx, coeff, opts, MAX_CASE_DEPTH, false)
}

/// [`analyse`] with special cases analysed to depth `max_depth` only (0:
/// the generic box alone, its conditions listed, none analysed).
pub fn analyse_with<Q: RationalField>(
    bx: &ParamBox,
    coeff: Q,
    opts: &Options,
    max_depth: usize,
) -> Result<FieldAnalysis<Q>> {
    analyse_with_curves(bx, coeff, opts, max_depth, false)
}

/// [`analyse_with`], and when `curves` is set the special conditions that
/// are rational curves of sizes analysed on their parameterisations, in
/// homogeneous parameters (t : s) ([`CurveCase`], [`CURVE_NAMES`]).
/// Without it they are parameterised and the parameterisations verified,
/// but the box a(t) is not analysed (the three quartics of the generic
/// box cost about 3 s each, session 8).
pub fn analyse_with_curves<Q: RationalField>(
    bx: &ParamBox,
    coeff: Q,
    opts: &Options,
    max_depth: usize,
    curves: bool,
) -> Result<FieldAnalysis<Q>> {
    let key = MemoKey {
        field: std::any::TypeId::of::<Q>(),
        coeff: format!("{coeff:?}"),
        bx: bx.clone(),
        opts: opts.clone(),
        max_depth,
        curves,
    };
    ANALYSED.get_or_compute(key, || analyse_at_depth(bx, coeff, opts, 0, max_depth, curves, &Mutex::new(Vec::new())))
}

/// What an analysis over Q(a) is a function of: the coefficient field
/// (its type and value), the box, the Gröbner options, the depth of the
/// special cases and whether the curve cases are analysed.
#[derive(Clone, Debug, PartialEq)]
struct MemoKey {
    field: std::any::TypeId,
    coeff: String,
    bx: ParamBox,
    opts: Options,
    max_depth: usize,
    curves: bool,
}

/// The analyses over Q(a) this process has finished ([`memo::Memo`]).
static ANALYSED: memo::Memo<MemoKey> = memo::Memo::new();

/// A special condition left at a box with at most two parameters (a plane
/// of sizes such as (a1, a1, a3), a curve box a(t : s), or a line of
/// sizes such as (1, 1, a3)): its zero set is finitely many boxes up to
/// scale, one Galois orbit of size ratios,
/// described exactly by its ideal in Q[r1, r2] (r1 = a1/a3, r2 = a2/a3).
/// Two such points are the same boxes exactly when their ideals (reduced
/// Gröbner bases, canonical) are equal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpecialPoint {
    /// The condition, as text (`t^2 - 2*t*s - s^2`).
    pub condition: String,
    /// The half-sizes of the box it was found at, as text.
    pub at: Vec<String>,
    /// The reduced Gröbner basis of the orbit's ratios in Q[r1, r2]
    /// (grevlex), as text.
    pub ratios: Vec<String>,
}

/// The ideal in Q[r1, r2] (r1 = a1/a3, r2 = a2/a3) of the size ratios of
/// the boxes `bx` where `cond` vanishes (a polynomial of `bx`'s ring in its
/// parameters): ⟨cond, a3·r1 − a1, a3·r2 − a2, 1 − z·a3⟩ with z and the
/// parameters eliminated (the closure of the image; a3 ≠ 0 on a box).
pub fn orbit_ideal<Q: RationalField>(
    bx: &ParamBox,
    ring: &PolyRing<Q>,
    cond: &Poly<Q::Elem>,
    opts: &Options,
) -> Result<Vec<String>> {
    let np = bx.names.len();
    let mut names = vec!["orbit_z".to_string()];
    names.extend(bx.names.iter().cloned());
    names.extend(["r1".to_string(), "r2".to_string()]);
    let refs: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
    let big = PolyRing::new(ring.coeff().clone(), &refs, Order::Grevlex)?;
    let mut subs: Vec<Poly<Q::Elem>> = vec![big.zero(); 4];
    subs.extend((0..np).map(|i| big.gen(1 + i)));
    let up = |p: &Poly<Q::Elem>| ring.substitute(p, &big, &subs);
    let half = bx.half_polys(ring);
    let a: Vec<Poly<Q::Elem>> = half.iter().map(up).collect::<Result<_>>()?;
    let (r1, r2, z) = (big.gen(np + 1), big.gen(np + 2), big.gen(0));
    let gens = vec![
        up(cond)?,
        big.sub(&big.mul(&a[2], &r1), &a[0]),
        big.sub(&big.mul(&a[2], &r2), &a[1]),
        big.sub(&big.one(), &big.mul(&z, &a[2])),
    ];
    let elim: Vec<&str> = refs[..=np].to_vec();
    let ideal = crate::poly::groebner::eliminate(&big, &gens, &elim, opts)?;
    let small = ideal.ring();
    Ok(ideal.basis().iter().map(|g| small.fmt_elem(g)).collect())
}

impl<Q: RationalField> FieldAnalysis<Q> {
    /// The special conditions left unanalysed at boxes with at most two
    /// parameters
    /// (recursively through the analysed cases, the curve boxes and t = ∞),
    /// each with its orbit of size ratios ([`orbit_ideal`]).
    pub fn special_points(&self, opts: &Options) -> Result<Vec<SpecialPoint>> {
        let mut out = Vec::new();
        for (c, f) in self.cases.iter().zip(&self.conditions) {
            if let Some(a) = &c.analysis {
                out.extend(a.special_points(opts)?);
                continue;
            }
            if let Some(cc) = &c.curve {
                for a in cc.analysis.iter().chain(cc.at_infinity.iter()) {
                    out.extend(a.special_points(opts)?);
                }
                if cc.analysis.is_some() {
                    continue;
                }
            }
            if self.box_.names.len() <= 2 {
                out.push(SpecialPoint {
                    condition: c.condition.clone(),
                    at: self.box_.half_texts(),
                    ratios: orbit_ideal(&self.box_, &self.ring, f, opts)?,
                });
            }
        }
        Ok(out)
    }
    /// Whether the analysis is proved except at its special points: every
    /// decomposition complete and certified here and in every case, every
    /// case analysed (a hyperplane, a rational curve of sizes, t = ∞ when
    /// admissible) except the conditions at boxes with at most two
    /// parameters, which are finitely many boxes up to scale ([`Self::special_points`]:
    /// those are to be analysed on their own).
    pub fn proved_except_points(&self) -> bool {
        self.generic_proved()
            && self.cases.iter().all(|c| match (&c.analysis, &c.curve) {
                (Some(a), _) => a.proved_except_points(),
                (None, Some(cc)) => {
                    cc.param.holds()
                        && cc.analysis.as_ref().is_some_and(|a| a.proved_except_points())
                        && (!cc.infinity_admissible
                            || cc.at_infinity.as_ref().is_some_and(|a| a.proved_except_points()))
                }
                (None, None) => self.box_.names.len() <= 2,
            })
    }
}

/// The names of the three single boxes with irrational sizes that the
/// analysis over Q(a) leaves as special points, by the axis whose
/// half-size is 1 ([`sqrt_box`]).
pub const SQRT2_BOXES: [&str; 3] = ["(1, sqrt2, sqrt2)", "(sqrt2, 1, sqrt2)", "(sqrt2, sqrt2, 1)"];

/// The box with half-size 1 on `axis` and √d on the other two, as a
/// mechanism over K = Q(√d), analysed over K within `budget`
/// ([`super::over_field::analyse_field_box`]: the case analysis by rank
/// over K, every kept component with its translation over K proved).
pub fn sqrt_box<Q: RationalField>(
    coeff: Q,
    axis: usize,
    d: i64,
    budget: &crate::mechanism::manifold::ManifoldBudget,
) -> Result<super::over_field::OverFieldAnalysis<Q>> {
    if axis > 2 {
        return Err(crate::error::Error::Unsupported { what: format!("axis {axis} (the axis is 0, 1 or 2)") });
    }
    let half =
        std::array::from_fn(|j| if j == axis { [coeff.one(), coeff.zero()] } else { [coeff.zero(), coeff.one()] });
    super::over_field::analyse_field_box(coeff, crate::poly::groebner::quadratic::Quadratic::new(d)?, &half, budget)
}

/// The special points of an analysis ([`FieldAnalysis::special_points`])
/// matched against the single boxes of [`SQRT2_BOXES`], and those boxes
/// analysed over Q(√2) as mechanisms over the number field ([`sqrt_box`]).
#[derive(Clone, Debug)]
pub struct SpecialBoxes<Q: RationalField> {
    /// Each special point and the index (into `boxes`) of the box it is up
    /// to scale (equal ideals of size ratios), if any.
    pub points: Vec<(SpecialPoint, Option<usize>)>,
    /// The three boxes: their ideals of size ratios and their analyses.
    pub boxes: Vec<(Vec<String>, super::over_field::OverFieldAnalysis<Q>)>,
    /// Negative control: the ratios of the box (√3, √3, 1), equal to no
    /// special point's.
    pub control: Vec<String>,
}

impl<Q: RationalField> SpecialBoxes<Q> {
    /// Whether every special point is one of the boxes and every box is
    /// proved ([`super::over_field::OverFieldAnalysis::proved`]: primes
    /// certified over K, reality decided, every component proved).
    pub fn covered(&self) -> bool {
        self.points.iter().all(|(_, b)| b.is_some()) && self.boxes.iter().all(|(_, a)| a.proved().unwrap_or(false))
    }
    /// Whether the negative control holds: (√3, √3, 1) is no special point.
    pub fn control_holds(&self) -> bool {
        self.points.iter().all(|(p, _)| p.ratios != self.control)
    }
}

/// The ideal of size ratios of the box with half-size 1 at `axis` and
/// √d at the two others ([`orbit_ideal`] of s² − d).
pub fn sqrt_box_ratios<Q: RationalField>(coeff: Q, axis: usize, d: i64, opts: &Options) -> Result<Vec<String>> {
    let ring = ParamBox::names_ring(&["s".to_string()]);
    let half: [Poly<Rational>; 3] = std::array::from_fn(|i| if i == axis { ring.one() } else { ring.gen(4) });
    let bx = ParamBox::from_polys(&ring, &half);
    let r = bx.ring(coeff)?;
    let s = r.gen(4);
    let cond = r.sub(&r.mul(&s, &s), &r.int(d));
    orbit_ideal(&bx, &r, &cond, opts)
}

/// The special points of `field`, matched by their ideals of size ratios
/// with the boxes of [`SQRT2_BOXES`], each box analysed over Q(√2) within
/// `budget` ([`sqrt_box`]; see [`SpecialBoxes`]).
pub fn special_boxes<Q: RationalField>(
    field: &FieldAnalysis<Q>,
    coeff: Q,
    budget: &crate::mechanism::manifold::ManifoldBudget,
) -> Result<SpecialBoxes<Q>> {
    let opts = budget.groebner();
    let mut boxes = Vec::new();
    for axis in 0..3 {
        let ratios = sqrt_box_ratios(coeff.clone(), axis, 2, &opts)?;
        boxes.push((ratios, sqrt_box(coeff.clone(), axis, 2, budget)?));
    }
    let points = field
        .special_points(&opts)?
        .into_iter()
        .map(|p| {
            let hit = boxes.iter().position(|(r, _)| *r == p.ratios);
            (p, hit)
        })
        .collect();
    let control = sqrt_box_ratios(coeff, 2, 3, &opts)?;
    Ok(SpecialBoxes { points, boxes, control })
}

/// A coefficient domain that is Q(a) by [`Params`] ([`completeness_in`]).
trait HasParams {
    /// The parameters' split of the ring.
    fn params(&self) -> Params;
}

impl HasParams for Params {
    fn params(&self) -> Params {
        *self
    }
}

/// One reduced basis over Q(a) remembered: the generators, the basis
/// (`None`: the unit ideal) and the polynomials of Q[a] its computation
/// pushed to the conditions.
type Remembered<E> = (Vec<Poly<E>>, Option<Vec<Poly<E>>>, Vec<Poly<E>>);

/// Q(a) by [`Params`], with every reduced basis it computes remembered for
/// one analysis (one ring, one set of options): the completeness proof of
/// a decomposition starts from the reduced basis of the same generators
/// that the decomposition computed first, and the case analysis meets the
/// same ideals more than once. A basis is a function of the generators (in
/// the one ring and order), and a hit pushes to the conditions what the
/// computation pushed, so every result is that of [`Params`] itself; only
/// the time differs. Local to the analysis (never global: no result can
/// depend on what ran before).
struct Remembering<E> {
    params: Params,
    bases: Mutex<Vec<Remembered<E>>>,
}

impl<E> Remembering<E> {
    fn new(params: Params) -> Remembering<E> {
        Remembering { params, bases: Mutex::new(Vec::new()) }
    }
}

impl<E> HasParams for Remembering<E> {
    fn params(&self) -> Params {
        self.params
    }
}

impl<Q: RationalField> CoefficientDomain<Q> for Remembering<Q::Elem> {
    fn main_vars(&self, ring: &PolyRing<Q>) -> usize {
        CoefficientDomain::<Q>::main_vars(&self.params, ring)
    }
    fn main_degree(&self, ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> u64 {
        self.params.main_degree(ring, p)
    }
    fn make_primitive(
        &self,
        ring: &PolyRing<Q>,
        p: &Poly<Q::Elem>,
        conditions: &mut Vec<Poly<Q::Elem>>,
    ) -> Result<Poly<Q::Elem>> {
        self.params.make_primitive(ring, p, conditions)
    }
    fn prepare(
        &self,
        ring: &PolyRing<Q>,
        gens: &[Poly<Q::Elem>],
        conditions: &mut Vec<Poly<Q::Elem>>,
    ) -> Result<Option<Vec<Poly<Q::Elem>>>> {
        self.params.prepare(ring, gens, conditions)
    }
    fn groebner(
        &self,
        ring: &PolyRing<Q>,
        gens: &[Poly<Q::Elem>],
        opts: &Options,
        conditions: &mut Vec<Poly<Q::Elem>>,
    ) -> Result<Option<Vec<Poly<Q::Elem>>>> {
        let hit = self.bases.lock().expect("no panic while held").iter().find(|(g, _, _)| g == gens).cloned();
        if let Some((_, basis, pushed)) = hit {
            conditions.extend(pushed);
            return Ok(basis);
        }
        let mut pushed = Vec::new();
        let basis = self.params.groebner(ring, gens, opts, &mut pushed)?;
        conditions.extend(pushed.iter().cloned());
        let mut bases = self.bases.lock().expect("no panic while held");
        if !bases.iter().any(|(g, _, _)| g == gens) {
            bases.push((gens.to_vec(), basis.clone(), pushed));
        }
        Ok(basis)
    }
    fn reduce(&self, ring: &PolyRing<Q>, f: &Poly<Q::Elem>, basis: &[Poly<Q::Elem>]) -> Result<Poly<Q::Elem>> {
        self.params.reduce(ring, f, basis)
    }
    fn note_remainder(&self, ring: &PolyRing<Q>, r: &Poly<Q::Elem>, conditions: &mut Vec<Poly<Q::Elem>>) -> Result<()> {
        self.params.note_remainder(ring, r, conditions)
    }
    fn main_factors(
        &self,
        ring: &PolyRing<Q>,
        f: crate::poly::factor::Factorization<Q::Elem>,
        conditions: &mut Vec<Poly<Q::Elem>>,
    ) -> Vec<(Poly<Q::Elem>, u32)> {
        self.params.main_factors(ring, f, conditions)
    }
    fn dimension_of(&self, ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>], opts: &Options) -> Result<usize> {
        self.params.dimension_of(ring, basis, opts)
    }
    fn irreducible(
        &self,
        ring: &PolyRing<Q>,
        f: &Poly<Q::Elem>,
        factor: crate::poly::groebner::decompose::Factorer<'_, Q>,
    ) -> Result<Option<bool>> {
        CoefficientDomain::<Q>::irreducible(&self.params, ring, f, factor)
    }
}

/// The case analysis by rank over Q(a) ([`by_rank`] on [`Params`]): a
/// prime is set aside when n2 lies in it (its only real point is q = 0;
/// the reality is that `bool`), and every decomposition is recorded, for
/// its completeness proof ([`completeness`]) once the case analysis is
/// done ([`FieldSteps::prove`]).
struct FieldSteps<'a, Q: RationalField> {
    ring: &'a PolyRing<Q>,
    domain: &'a Remembering<Q::Elem>,
    n2: Poly<Q::Elem>,
    steps: Vec<Step<Q::Elem>>,
}

/// A completeness proof, the Q[a] witnesses it met, and its seconds.
type ProvedStep<E> = (Completeness, Vec<Poly<E>>, f64);

impl<Q: RationalField> FieldSteps<'_, Q> {
    /// The completeness proof of every decomposition recorded, side by side
    /// on rayon's pool (they are independent: each reads its generators
    /// and primes only), in the order of the case analysis; the Q[a]
    /// witnesses each pushes go to `conditions` in that order too. The
    /// case analysis only pushes to `conditions` (it never reads them), and
    /// the special cases are derived from them as a set
    /// ([`conditions_of`]), so proving after the case analysis rather than
    /// between its decompositions changes nothing but the wall time.
    fn prove(self, opts: &Options, conditions: &mut Vec<Poly<Q::Elem>>) -> Result<Vec<Decomposed<Q::Elem>>> {
        let (ring, domain) = (self.ring, self.domain);
        let proofs: Vec<Result<ProvedStep<Q::Elem>>> = self
            .steps
            .par_iter()
            .map(|step| {
                let t = std::time::Instant::now();
                let mut met = Vec::new();
                let c = completeness_in(ring, domain, &step.gens, &step.primes, opts, &mut met)?;
                Ok((c, met, t.elapsed().as_secs_f64()))
            })
            .collect();
        let mut decompositions = Vec::with_capacity(proofs.len());
        for (step, proof) in self.steps.into_iter().zip(proofs) {
            let (completeness, met, proof_seconds) = proof?;
            conditions.extend(met);
            let Step { level, hole, gens, primes, seconds } = step;
            let what = if hole { "hole" } else { "level" };
            decompositions.push(Decomposed {
                level,
                what,
                gens,
                primes,
                completeness,
                seconds: (seconds, proof_seconds),
            });
        }
        Ok(decompositions)
    }
}

impl<Q: RationalField> RankCases<Q> for FieldSteps<'_, Q> {
    type Reality = bool;
    fn reality(&mut self, p: &Prime<Q::Elem>, conditions: &mut Vec<Poly<Q::Elem>>) -> Result<bool> {
        contains_all_over(self.domain, self.ring, &p.basis, std::slice::from_ref(&self.n2), conditions)
    }
    fn absent(&self, only_origin: &bool) -> bool {
        *only_origin
    }
    fn decomposed(&mut self, step: Step<Q::Elem>, _conditions: &mut Vec<Poly<Q::Elem>>) -> Result<()> {
        self.steps.push(step);
        Ok(())
    }
}

/// Analyses already made in one run (the cube is reached from three
/// square faces): the box, and the analysis. Behind a lock, as the special
/// cases run side by side; the analysis of a box is a function of the box,
/// so whichever case stores it first, every reader gets the same value.
type Memo<Q> = Vec<(ParamBox, FieldAnalysis<Q>)>;

/// What the case analysis of one box computes before its special cases:
/// the components, the pieces set aside, every decomposition with its
/// completeness proof, whether every prime is certified, and the
/// polynomials of Q[a] met (the raw conditions, not yet factored).
struct Core<Q: RationalField> {
    components: Vec<FieldComponent<Q::Elem>>,
    discarded: Vec<(usize, Prime<Q::Elem>)>,
    decompositions: Vec<Decomposed<Q::Elem>>,
    certified: bool,
    raw: Vec<Poly<Q::Elem>>,
}

/// The case analysis by rank of the box `bx` over Q(a) and the
/// completeness proofs of its decompositions ([`Core`]).
fn core_of<Q: RationalField>(bx: &ParamBox, ring: &PolyRing<Q>, opts: &Options) -> Result<Core<Q>> {
    let params = Params { nx: 4 };
    let fac = |r: &PolyRing<Q>, p: &Poly<Q::Elem>| factor::factor(r, p);
    let mut raw: Vec<Poly<Q::Elem>> = Vec::new();
    let half = bx.half_polys(ring);
    let ac = model(ring, params, &half, &mut raw)?;
    let a = Matrix::from_fn(ac.nrows(), 3, |i, j| ac.get(i, j).expect("in range").clone());
    let domain = Remembering::new(params);
    let mut steps = FieldSteps { ring, domain: &domain, n2: n2_of(ring), steps: Vec::new() };
    let cases = by_rank(&domain, ring, (&a, &ac), &fac, opts, &mut steps, &mut raw)?;
    let decompositions = steps.prove(opts, &mut raw)?;
    let certified = cases.certified;
    let discarded: Vec<(usize, Prime<Q::Elem>)> = cases.discarded.into_iter().map(|(r, p)| (r, p.prime)).collect();
    let mut components = Vec::new();
    for c in cases.components {
        let holes = c.holes.into_iter().map(|h| h.prime).collect();
        components.push(field_component(ring, c.rank, c.piece.prime, holes)?);
    }
    Ok(Core { components, discarded, decompositions, certified, raw })
}

/// n2 = w² + x² + y² + z² in `ring`.
fn n2_of<Q: RationalField>(ring: &PolyRing<Q>) -> Poly<Q::Elem> {
    (0..4).fold(ring.zero(), |s, i| ring.add(&s, &ring.mul(&ring.gen(i), &ring.gen(i))))
}

/// The component of generic rank `rank` on the prime `p` with its holes:
/// whether it passes through BP (q = (1, 0, 0, 0)) and whether it is
/// linear (real), read off its basis.
fn field_component<Q: RationalField>(
    ring: &PolyRing<Q>,
    rank: usize,
    p: Prime<Q::Elem>,
    holes: Vec<Prime<Q::Elem>>,
) -> Result<FieldComponent<Q::Elem>> {
    let params = Params { nx: 4 };
    let mut bp: Vec<Poly<Q::Elem>> = (0..ring.nvars()).map(|i| ring.gen(i)).collect();
    bp[0] = ring.one();
    for v in bp.iter_mut().take(4).skip(1) {
        *v = ring.zero();
    }
    let mut through_bp = true;
    for g in &p.basis {
        through_bp &= ring.substitute(g, ring, &bp)?.is_zero();
    }
    let linear = p.basis.iter().all(|g| params.x_degree(ring, g) <= 1);
    Ok(FieldComponent { rank, real: linear.then_some(true), through_bp, holes, prime: p })
}

/// [`analyse`] with the depth of the special case.
fn analyse_at_depth<Q: RationalField>(
    bx: &ParamBox,
    coeff: Q,
    opts: &Options,
    depth: usize,
    max_depth: usize,
    curves: bool,
    memo: &Mutex<Memo<Q>>,
) -> Result<FieldAnalysis<Q>> {
    if let Some((_, a)) = memo.lock().expect("no panic while held").iter().find(|(b, _)| b == bx) {
        return Ok(a.clone());
    }
    let ring = bx.ring(coeff.clone())?;
    let core = core_of(bx, &ring, opts)?;
    finish(bx, ring, core, coeff, opts, (depth, max_depth, curves), memo)
}

/// The analysis of `bx` from its [`Core`]: the quadratic forms' determinants
/// added to the conditions, the conditions factored and sorted, and the
/// special cases analysed (side by side); the result remembered in `memo`.
fn finish<Q: RationalField>(
    bx: &ParamBox,
    ring: PolyRing<Q>,
    core: Core<Q>,
    coeff: Q,
    opts: &Options,
    (depth, max_depth, curves): (usize, usize, bool),
    memo: &Mutex<Memo<Q>>,
) -> Result<FieldAnalysis<Q>> {
    let params = Params { nx: 4 };
    let k = ring.coeff().clone();
    let half = bx.half_polys(&ring);
    let Core { components, discarded, decompositions, certified, mut raw } = core;
    // The quadratic forms among the primes' generators: where their
    // determinant vanishes they may split.
    let mut uncontrolled = Vec::new();
    for c in &components {
        for g in c.prime.basis.iter().chain(c.holes.iter().flat_map(|h| h.basis.iter())) {
            match params.x_degree(&ring, g) {
                0 | 1 => {}
                2 if is_form(&ring, g, 2) => raw.push(quadratic_form_det(&ring, g)?),
                _ => uncontrolled.push(ring.fmt_elem(g)),
            }
        }
    }
    let (conditions, excluded) = conditions_of(&ring, params, raw)?;
    // On a curve box a(t : s): only conditions with an admissible real root
    // (the sign test of `conditions_of` is for parameters that are sizes,
    // positive; t may be negative on an admissible interval, so on a curve
    // box every factor goes through the exact root count).
    let (conditions, excluded, no_admissible_root) = if bx.is_curve() {
        let sizes: Vec<Vec<Q::Elem>> = half.iter().map(|h| dense_in(&ring, h, 4)).collect();
        let mut keep = Vec::new();
        let mut aside = Vec::new();
        let mut all = conditions;
        all.extend(excluded);
        all.sort_by_cached_key(|f| (ring.degree(f), ring.fmt_elem(f)));
        for c in all {
            if admissible_roots(&k, &sizes, &dense_in(&ring, &c, 4))?.is_empty() {
                aside.push(c);
            } else {
                keep.push(c);
            }
        }
        (keep, Vec::new(), aside)
    } else {
        (conditions, excluded, Vec::new())
    };
    // The special cases side by side on rayon's pool (independent: each
    // analyses its own box; the memo only saves repeats), in the order of
    // the conditions; the first error in that order is the one returned.
    let one_case = |c: &Poly<Q::Elem>,
                    param: Option<CurveParam<Q>>,
                    from: Option<(&FieldAnalysis<Q>, &Transport)>|
     -> Result<FieldCase<Q>> {
        let text = ring.fmt_elem(c);
        if depth >= max_depth {
            return Ok(FieldCase {
                condition: text,
                analysis: None,
                images: Vec::new(),
                solved: None,
                not_analysed: Some("deeper than the case depth".into()),
                curve: None,
            });
        }
        match affine_form(&ring, c) {
            Some(form) if bx.is_curve() => {
                // α·t + β·s = 0: the single box at (t : s) = (−β : α), over Q.
                let mal0 = ParamBox::names_ring(&[]);
                let at = [-&form[2], form[1].clone()];
                let point: Vec<Poly<Rational>> = at.iter().map(|v| mal0.constant(v.clone())).collect();
                let single = bx.on_curve(&mal0, &point)?;
                let an = analyse_at_depth(&single, coeff.clone(), opts, depth + 1, max_depth, curves, memo)?;
                Ok(FieldCase {
                    condition: text,
                    analysis: Some(Box::new(an)),
                    images: Vec::new(),
                    solved: None,
                    not_analysed: None,
                    curve: None,
                })
            }
            Some(form) => {
                let (sub, images) = bx.on_hyperplane_with_images(&form).expect("a nonconstant form");
                let an = match from {
                    Some((source, tr)) => {
                        transported(source, tr, &sub, coeff.clone(), opts, (depth + 1, max_depth, curves), memo)?
                    }
                    None => analyse_at_depth(&sub, coeff.clone(), opts, depth + 1, max_depth, curves, memo)?,
                };
                let solved = (1..form.len()).rev().find(|&j| form[j] != 0).map(|j| j - 1);
                Ok(FieldCase {
                    condition: text,
                    analysis: Some(Box::new(an)),
                    images,
                    solved,
                    not_analysed: None,
                    curve: None,
                })
            }
            None => {
                let curve = match param {
                    Some(param) => {
                        Some(Box::new(curve_case(bx, param, &coeff, opts, (depth, max_depth, curves), memo, from)?))
                    }
                    None => None,
                };
                let note = if bx.is_curve() {
                    format!(
                        "an irrational point of the curve of sizes (an admissible real root of an irreducible polynomial of degree {} in t): not substituted",
                        ring.degree(c).unwrap_or(0)
                    )
                } else {
                    "not linear in the sizes: not substituted".to_string()
                };
                Ok(FieldCase {
                    condition: text,
                    analysis: None,
                    images: Vec::new(),
                    solved: None,
                    not_analysed: Some(note),
                    curve,
                })
            }
        }
    };
    // The rational parameterisations of the nonlinear conditions of a
    // generic box first, and their curve boxes: a curve case whose box is
    // the image of an earlier curve case's box under a transport checked
    // on the linear models ([`Transport::find`]) is transported from that
    // case's analysis once it is done ([`transported`]); the others are
    // analysed (side by side). Which case is the source is fixed by the
    // order of the conditions alone.
    let generic = bx.names.len() == 3 && bx.half.iter().all(|h| h.iter().all(|(e, _)| e.iter().sum::<u32>() == 1));
    let params_of = conditions
        .par_iter()
        .map(|c| {
            if depth < max_depth && generic && affine_form(&ring, c).is_none() {
                rational_curve(&ring, c)
            } else {
                Ok(None)
            }
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    let mut sources: Vec<Option<(usize, Transport)>> = vec![None; conditions.len()];
    if depth < max_depth {
        // The boxes of the cases: a hyperplane section (of a box that is
        // not a curve box), a curve box when curves are analysed.
        let boxes = conditions
            .iter()
            .zip(&params_of)
            .map(|(c, p)| match (affine_form(&ring, c), p) {
                (Some(form), _) if !bx.is_curve() => Ok(bx.on_hyperplane(&form)),
                (None, Some(p)) if curves => curve_box(bx, p).map(Some),
                _ => Ok(None),
            })
            .collect::<Result<Vec<_>>>()?;
        for i in 0..boxes.len() {
            let Some(target) = &boxes[i] else { continue };
            for j in 0..i {
                let Some(source) = boxes[j].as_ref().filter(|_| sources[j].is_none()) else { continue };
                if let Some(tr) = Transport::find(source, target, coeff.clone())? {
                    sources[i] = Some((j, tr));
                    break;
                }
            }
        }
    }
    let first = (0..conditions.len())
        .into_par_iter()
        .map(|i| match sources[i] {
            None => one_case(&conditions[i], params_of[i].clone(), None).map(Some),
            Some(_) => Ok(None),
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    let second = (0..conditions.len())
        .into_par_iter()
        .map(|i| match &sources[i] {
            Some((j, tr)) => {
                let source = first[*j].as_ref().and_then(|c| {
                    c.analysis.as_deref().or_else(|| c.curve.as_ref().and_then(|cc| cc.analysis.as_ref()))
                });
                one_case(&conditions[i], params_of[i].clone(), source.map(|a| (a, tr))).map(Some)
            }
            None => Ok(None),
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    let cases: Vec<FieldCase<Q>> =
        first.into_iter().zip(second).map(|(a, b)| a.or(b).expect("one of the two")).collect();
    let out = FieldAnalysis {
        box_: bx.clone(),
        ring,
        components,
        discarded,
        decompositions,
        conditions,
        excluded,
        no_admissible_root,
        certified,
        uncontrolled,
        cases,
    };
    let mut memo = memo.lock().expect("no panic while held");
    if !memo.iter().any(|(b, _)| b == bx) {
        memo.push((bx.clone(), out.clone()));
    }
    Ok(out)
}

/// The analysis of a special condition on its rational parameterisation
/// (see [`CurveCase`]).
fn curve_case<Q: RationalField>(
    bx: &ParamBox,
    param: CurveParam<Q>,
    coeff: &Q,
    opts: &Options,
    (depth, max_depth, curves): (usize, usize, bool),
    memo: &Mutex<Memo<Q>>,
    from: Option<(&FieldAnalysis<Q>, &Transport)>,
) -> Result<CurveCase<Q>> {
    let k = param.ring.coeff().clone();
    let sub = curve_box(bx, &param)?;
    let inf = param.at_infinity();
    let s: Vec<std::cmp::Ordering> = inf.iter().map(|v| k.sign(v)).collect();
    let infinity_admissible = s[0] != std::cmp::Ordering::Equal && s.iter().all(|x| *x == s[0]);
    // The box on the curve and the box at t = ∞ side by side (independent).
    let (analysis, at_infinity) = rayon::join(
        || -> Result<Option<FieldAnalysis<Q>>> {
            if !curves {
                return Ok(None);
            }
            if let Some((source, tr)) = from {
                return Ok(Some(transported(
                    source,
                    tr,
                    &sub,
                    coeff.clone(),
                    opts,
                    (depth + 1, max_depth, curves),
                    memo,
                )?));
            }
            Ok(Some(analyse_at_depth(&sub, coeff.clone(), opts, depth + 1, max_depth, curves, memo)?))
        },
        || -> Result<Option<FieldAnalysis<Q>>> {
            if !(infinity_admissible && curves) {
                return Ok(None);
            }
            let mal0 = ParamBox::names_ring(&[]);
            let consts: Vec<Poly<Rational>> = inf.iter().map(|v| mal0.constant(k.to_rational(v))).collect();
            let b = bx.on_curve(&mal0, &consts)?;
            Ok(Some(analyse_at_depth(&b, coeff.clone(), opts, depth + 1, max_depth, curves, memo)?))
        },
    );
    let analysis = analysis?;
    let dense = param.dense();
    let admissible = admissible_text(&k, &dense)?;
    let at_infinity = at_infinity?;
    Ok(CurveCase { param, box_: sub, analysis, admissible, infinity_admissible, at_infinity })
}

/// The box s^d·a(t/s) on the parameterisation `param` of a special
/// condition of `bx` (half-sizes binary forms in (t, s), [`CURVE_NAMES`]).
fn curve_box<Q: RationalField>(bx: &ParamBox, param: &CurveParam<Q>) -> Result<ParamBox> {
    let k = param.ring.coeff();
    let to_mal = |mal: &PolyRing<crate::field::QMal>, p: &Poly<Q::Elem>| {
        mal.from_terms(p.terms().iter().map(|(m, c)| (param.ring.exps(*m), k.to_rational(c))).collect())
    };
    let mal = ParamBox::names_ring(&["t".to_string()]);
    let images = param.images.iter().map(|p| to_mal(&mal, p)).collect::<Result<Vec<_>>>()?;
    bx.on_curve(&mal, &images)?.homogenised()
}

/// A ring automorphism σ of Q[w, x, y, z, t, s] (the ring of a curve box,
/// [`CURVE_NAMES`]) that fixes w, permutes x, y, z with signs and changes
/// the signs of t and s: it fixes n2 = w² + x² + y² + z² and the identity
/// q = (1, 0, 0, 0), and maps monomials to monomials up to sign.
///
/// Why: permuting the box's axes (with the sizes) permutes the rotation's
/// vector part, so the three quartic curves of sizes of the generic box
/// have boxes that are images of one another. When the linear model
/// [A|c] of a target box is U·σ([A|c] of a source box)·V with U a signed
/// permutation of the rows and V a signed permutation of A's three
/// columns with a sign on c ([`Transport::verify`], exact), every minor
/// ideal of the target is σ of the source's (I_r(U·M·V) = I_r(M) for
/// invertible U, V), and σ extends to Q(t, s): the whole case analysis of
/// the source (primes, completeness proofs, certificates, conditions)
/// maps by σ to a case analysis of the target ([`transported`]).
///
/// The same holds between two boxes of a spec's hyperplane sections with
/// as many parameters (the square faces a1 = a2, a1 = a3, a2 = a3): σ
/// then maps the source's parameters to the target's, permuted with signs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Transport {
    /// σ of x, y, z: the index (0, 1, 2 for x, y, z) of the image and
    /// whether it is negated.
    pub quat: [(usize, bool); 3],
    /// σ of the source's parameters (t, s on a curve box): the index of
    /// the target's parameter that is the image and whether it is negated.
    pub params: Vec<(usize, bool)>,
}

impl Transport {
    /// The images in `target` (the target box's ring) of the variables of
    /// the source box's ring under σ.
    fn images<Q: RationalField>(&self, target: &PolyRing<Q>) -> Vec<Poly<Q::Elem>> {
        let signed = |i: usize, neg: bool| if neg { target.neg(&target.gen(i)) } else { target.gen(i) };
        let mut out = vec![target.gen(0)];
        out.extend(self.quat.iter().map(|&(i, neg)| signed(1 + i, neg)));
        out.extend(self.params.iter().map(|&(i, neg)| signed(4 + i, neg)));
        out
    }
    /// σ(p), for `p` of the source box's ring `source`, in `target`.
    pub fn apply<Q: RationalField>(
        &self,
        source: &PolyRing<Q>,
        target: &PolyRing<Q>,
        p: &Poly<Q::Elem>,
    ) -> Result<Poly<Q::Elem>> {
        source.substitute(p, target, &self.images(target))
    }
    /// The candidates for `np` parameters: the 48 signed permutations of
    /// x, y, z times the signed permutations of the parameters, the
    /// parameters' identity first (at most 3 parameters).
    fn candidates(np: usize) -> Vec<Transport> {
        const PERMS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
        let mut param_perms: Vec<Vec<usize>> = Vec::new();
        for perm in PERMS {
            let p: Vec<usize> = perm.iter().copied().filter(|&i| i < np).collect();
            if p.len() == np && !param_perms.contains(&p) {
                param_perms.push(p);
            }
        }
        let mut out = Vec::new();
        for pp in &param_perms {
            for ps in 0..(1u32 << np) {
                for perm in PERMS {
                    for signs in 0..8u32 {
                        out.push(Transport {
                            quat: std::array::from_fn(|i| (perm[i], signs >> i & 1 == 1)),
                            params: pp.iter().enumerate().map(|(i, &j)| (j, ps >> i & 1 == 1)).collect(),
                        });
                    }
                }
            }
        }
        out
    }
    /// Whether σ carries the linear model of `source` to that of `target`
    /// (both curve boxes): [A|c] of the target equals U·σ([A|c] of the
    /// source)·V for a signed permutation U of the rows and V a signed
    /// permutation of the three columns of A with a sign on c, checked
    /// polynomial by polynomial (exact). The models are those the analysis
    /// decomposes ([`model`]: rows divided by n2 and by their contents).
    pub fn verify<Q: RationalField>(&self, source: &ParamBox, target: &ParamBox, coeff: Q) -> Result<bool> {
        match Models::of(source, target, coeff)? {
            Some(m) => m.carried_by(self),
            None => Ok(false),
        }
    }
    /// The first candidate σ (in the order of [`Transport::candidates`])
    /// that [`Transport::verify`] accepts from `source` to `target`;
    /// `None` when none does (or the boxes are not curve boxes).
    pub fn find<Q: RationalField>(source: &ParamBox, target: &ParamBox, coeff: Q) -> Result<Option<Transport>> {
        let Some(m) = Models::of(source, target, coeff)? else {
            return Ok(None);
        };
        for tr in Transport::candidates(source.names.len()) {
            if m.carried_by(&tr)? {
                return Ok(Some(tr));
            }
        }
        Ok(None)
    }
}

/// The linear models of two boxes in their rings (for
/// [`Transport::verify`]).
struct Models<Q: RationalField> {
    source_ring: PolyRing<Q>,
    ring: PolyRing<Q>,
    source: Matrix<Poly<Q::Elem>>,
    target: Matrix<Poly<Q::Elem>>,
}

impl<Q: RationalField> Models<Q> {
    /// The models of `source` and `target` ([`model`]); `None` unless both
    /// are curve boxes, or both are boxes with affine half-sizes, with as
    /// many parameters (1 to 3) and rows.
    fn of(source: &ParamBox, target: &ParamBox, coeff: Q) -> Result<Option<Models<Q>>> {
        let kind = |b: &ParamBox| if b.is_curve() { Some(true) } else { b.is_affine().then_some(false) };
        let np = source.names.len();
        if kind(source).is_none() || kind(source) != kind(target) || np != target.names.len() || !(1..=3).contains(&np)
        {
            return Ok(None);
        }
        let source_ring = source.ring(coeff.clone())?;
        let ring = target.ring(coeff)?;
        let params = Params { nx: 4 };
        let ms = model(&source_ring, params, &source.half_polys(&source_ring), &mut Vec::new())?;
        let mt = model(&ring, params, &target.half_polys(&ring), &mut Vec::new())?;
        if ms.nrows() != mt.nrows() {
            return Ok(None);
        }
        Ok(Some(Models { source_ring, ring, source: ms, target: mt }))
    }
    /// Whether the target's model is U·σ(source's model)·V (see
    /// [`Transport::verify`]).
    fn carried_by(&self, tr: &Transport) -> Result<bool> {
        let ring = &self.ring;
        let images = tr.images(ring);
        let image: Vec<Vec<Poly<Q::Elem>>> = self
            .source
            .rows()
            .map(|row| row.iter().map(|p| self.source_ring.substitute(p, ring, &images)).collect::<Result<Vec<_>>>())
            .collect::<Result<_>>()?;
        let target_rows: Vec<&[Poly<Q::Elem>]> = self.target.rows().collect();
        Ok(column_transforms().iter().any(|v| rows_match(ring, &image, &target_rows, v)))
    }
}

/// A column transform V of [A|c]: column j of M·V is `sign_j` times
/// column `from_j` of M (a permutation of A's columns 0, 1, 2; c stays
/// column 3).
type ColumnTransform = [(usize, bool); 4];

/// The 96 column transforms of [`Transport::verify`].
fn column_transforms() -> Vec<ColumnTransform> {
    const PERMS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
    let mut out = Vec::new();
    for perm in PERMS {
        for signs in 0..16u32 {
            out.push(std::array::from_fn(|j| (if j < 3 { perm[j] } else { 3 }, signs >> j & 1 == 1)));
        }
    }
    out
}

/// Whether the rows of `target` are, up to order and sign, the rows of
/// `image`·V (each row used once).
fn rows_match<Q: RationalField>(
    ring: &PolyRing<Q>,
    image: &[Vec<Poly<Q::Elem>>],
    target: &[&[Poly<Q::Elem>]],
    v: &ColumnTransform,
) -> bool {
    let moved: Vec<Vec<Poly<Q::Elem>>> = image
        .iter()
        .map(|row| v.iter().map(|&(j, neg)| if neg { ring.neg(&row[j]) } else { row[j].clone() }).collect())
        .collect();
    let mut used = vec![false; moved.len()];
    for row in target {
        let neg: Vec<Poly<Q::Elem>> = row.iter().map(|p| ring.neg(p)).collect();
        let hit = (0..moved.len()).find(|&i| !used[i] && (moved[i].as_slice() == *row || moved[i] == neg));
        match hit {
            Some(i) => used[i] = true,
            None => return false,
        }
    }
    true
}

/// A source prime's basis and its transported prime in canonical form
/// ([`transported`]).
type Canonical<E> = (Vec<Poly<E>>, Prime<E>);

/// The analysis of the box `target` (a curve box, or a hyperplane section
/// with affine half-sizes) transported from the analysis `source` of
/// another such box by σ = `tr` (checked again here by
/// [`Transport::verify`]; an error if it fails): every prime, hole and
/// piece set aside is σ of the source's, its basis recomputed as the
/// reduced basis over Q(t, s) of the image (the canonical form; the
/// leading coefficients pushed to the conditions), sorted as the case
/// analysis sorts them (rank descending, then dimension descending, then
/// text); every decomposition is σ of the source's with its completeness
/// proof (σ is an automorphism of Q[w, x, y, z, t, s] and of Q(t, s), so
/// V(σ(gens)) is the union of the V(σ(P)) exactly when V(gens) is the
/// union of the V(P)); the conditions are σ of the source's (factored and
/// sorted again, with the target's own admissibility), and the special
/// cases of the target are analysed as [`analyse_at_depth`] does.
fn transported<Q: RationalField>(
    source: &FieldAnalysis<Q>,
    tr: &Transport,
    target: &ParamBox,
    coeff: Q,
    opts: &Options,
    depths: (usize, usize, bool),
    memo: &Mutex<Memo<Q>>,
) -> Result<FieldAnalysis<Q>> {
    if let Some((_, a)) = memo.lock().expect("no panic while held").iter().find(|(b, _)| b == target) {
        return Ok(a.clone());
    }
    if !tr.verify(&source.box_, target, coeff.clone())? {
        return Err(Error::Unsupported {
            what: format!(
                "transporting the analysis of the box ({}) to ({}): the transport does not carry the linear model",
                source.box_.half_texts().join(", "),
                target.half_texts().join(", ")
            ),
        });
    }
    let ring = target.ring(coeff.clone())?;
    let params = Params { nx: 4 };
    let mut raw: Vec<Poly<Q::Elem>> = Vec::new();
    let mut done: Vec<Canonical<Q::Elem>> = Vec::new();
    let mut canon = |p: &Prime<Q::Elem>, raw: &mut Vec<Poly<Q::Elem>>| -> Result<Prime<Q::Elem>> {
        if let Some((_, q)) = done.iter().find(|(b, _)| *b == p.basis) {
            return Ok(q.clone());
        }
        let image = p.basis.iter().map(|g| tr.apply(&source.ring, &ring, g)).collect::<Result<Vec<_>>>()?;
        let basis = if image.is_empty() {
            image
        } else {
            CoefficientDomain::<Q>::groebner(&params, &ring, &image, opts, raw)?.ok_or_else(|| Error::Unsupported {
                what: "a transported prime is the unit ideal over Q(t, s)".into(),
            })?
        };
        let q = Prime { basis, dimension: p.dimension, certified: p.certified };
        done.push((p.basis.clone(), q.clone()));
        Ok(q)
    };
    let key =
        |rank: usize, p: &Prime<Q::Elem>| (std::cmp::Reverse(rank), std::cmp::Reverse(p.dimension), p.to_text(&ring));
    let mut components = Vec::new();
    for c in &source.components {
        let prime = canon(&c.prime, &mut raw)?;
        let mut holes = c.holes.iter().map(|h| canon(h, &mut raw)).collect::<Result<Vec<_>>>()?;
        holes.sort_by_cached_key(|h| key(0, h));
        components.push(field_component(&ring, c.rank, prime, holes)?);
    }
    components.sort_by_cached_key(|c| key(c.rank, &c.prime));
    let mut discarded =
        source.discarded.iter().map(|(r, p)| Ok((*r, canon(p, &mut raw)?))).collect::<Result<Vec<_>>>()?;
    discarded.sort_by_cached_key(|(r, p)| key(*r, p));
    let mut decompositions = Vec::new();
    for d in &source.decompositions {
        let gens = d.gens.iter().map(|g| tr.apply(&source.ring, &ring, g)).collect::<Result<Vec<_>>>()?;
        let mut primes = d.primes.iter().map(|p| canon(p, &mut raw)).collect::<Result<Vec<_>>>()?;
        primes.sort_by_cached_key(|p| key(0, p));
        decompositions.push(Decomposed {
            level: d.level,
            what: d.what,
            gens,
            primes,
            completeness: d.completeness.clone(),
            seconds: (0.0, 0.0),
        });
    }
    for c in source.conditions.iter().chain(&source.excluded).chain(&source.no_admissible_root) {
        raw.push(tr.apply(&source.ring, &ring, c)?);
    }
    let core = Core { components, discarded, decompositions, certified: source.certified, raw };
    finish(target, ring, core, coeff, opts, depths, memo)
}

/// Whether `g` is homogeneous of degree `d` in the main variables.
fn is_form<Q: RationalField>(ring: &PolyRing<Q>, g: &Poly<Q::Elem>, d: u32) -> bool {
    g.terms().iter().all(|(m, _)| (0..4).map(|i| ring.exp(*m, i)).sum::<u32>() == d)
}

/// The determinant (in Q[a]) of the symmetric matrix of a quadratic form
/// in the main variables w, x, y, z (times 2⁴, to stay integral).
fn quadratic_form_det<Q: RationalField>(ring: &PolyRing<Q>, g: &Poly<Q::Elem>) -> Result<Poly<Q::Elem>> {
    let params = Params { nx: 4 };
    let mut m: Vec<Vec<Poly<Q::Elem>>> = vec![vec![ring.zero(); 4]; 4];
    for (x, c) in params.x_coefficients(ring, g)? {
        let vars: Vec<usize> = (0..4).flat_map(|i| std::iter::repeat_n(i, x[i] as usize)).collect();
        match vars.as_slice() {
            [i, j] if i == j => m[*i][*i] = ring.add(&m[*i][*i], &ring.mul(&ring.int(2), &c)),
            [i, j] => {
                m[*i][*j] = ring.add(&m[*i][*j], &c);
                m[*j][*i] = ring.add(&m[*j][*i], &c);
            }
            _ => return Err(Error::Unsupported { what: "not a quadratic form".into() }),
        }
    }
    // Only the variables that occur: the form's own determinant.
    let occur: Vec<usize> = (0..4).filter(|&i| (0..4).any(|j| !m[i][j].is_zero())).collect();
    let sub = Matrix::from_fn(occur.len(), occur.len(), |i, j| m[occur[i]][occur[j]].clone());
    crate::matrix::det(ring, &sub)
}

/// The affine form (constant first, one coefficient per parameter) of a
/// polynomial of Q[a] of degree 1; `None` otherwise.
fn affine_form<Q: RationalField>(ring: &PolyRing<Q>, c: &Poly<Q::Elem>) -> Option<Vec<Rational>> {
    if ring.degree(c) != Some(1) {
        return None;
    }
    let k = ring.coeff();
    let np = ring.nvars() - 4;
    let mut form = vec![Rational::from(0); np + 1];
    for (m, cf) in c.terms() {
        match (4..ring.nvars()).find(|&i| ring.exp(*m, i) > 0) {
            Some(i) => form[i - 3] = k.to_rational(cf),
            None => form[0] = k.to_rational(cf),
        }
    }
    Some(form)
}

/// The irreducible factors of the collected polynomials of Q[a]
/// (primitive, positive leading coefficient, sorted by text, without
/// repeats), split into those that may vanish at positive sizes and those
/// with all coefficients of one sign (no positive zero).
type Conditions<E> = (Vec<Poly<E>>, Vec<Poly<E>>);

/// See [`Conditions`].
fn conditions_of<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    raw: Vec<Poly<Q::Elem>>,
) -> Result<Conditions<Q::Elem>> {
    let k = ring.coeff();
    let mut polys: Vec<Poly<Q::Elem>> = Vec::new();
    for p in raw {
        if p.is_zero() || ring.is_constant(&p) || !params.is_param_only(ring, &p) {
            continue;
        }
        let p = ring.primitive_part(&p);
        if !polys.contains(&p) {
            polys.push(p);
        }
    }
    let mut factors: Vec<Poly<Q::Elem>> = Vec::new();
    for p in &polys {
        for (f, _) in factor::factor(ring, p)?.factors {
            let f = ring.primitive_part(&f);
            if !ring.is_constant(&f) && !factors.contains(&f) {
                factors.push(f);
            }
        }
    }
    factors.sort_by_cached_key(|f| (ring.degree(f), ring.fmt_elem(f)));
    let one_sign = |f: &Poly<Q::Elem>| {
        let s: Vec<std::cmp::Ordering> = f.terms().iter().map(|(_, c)| k.sign(c)).collect();
        s.windows(2).all(|w| w[0] == w[1])
    };
    let (excluded, conditions) = factors.into_iter().partition(|f| one_sign(f));
    Ok((conditions, excluded))
}

/// The specialisation of a basis over Q(a) at the half-size values `at`
/// (one per parameter) as polynomials of `target` = Q[w, x, y, z]: its
/// reduced Gröbner basis there (what the numeric pipeline would hold, where
/// no condition vanishes). For the cross-check against the numeric
/// analyses and the names of the components.
pub fn specialise<Q: RationalField>(
    ring: &PolyRing<Q>,
    target: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    at: &[Q::Elem],
    opts: &Options,
) -> Result<Vec<Poly<Q::Elem>>> {
    let mut images: Vec<Poly<Q::Elem>> = (0..4).map(|i| target.gen(i)).collect();
    images.extend(at.iter().map(|v| target.constant(v.clone())));
    let gens = basis.iter().map(|g| ring.substitute(g, target, &images)).collect::<Result<Vec<_>>>()?;
    crate::poly::groebner::groebner_with(target, &gens, opts)
}

/// An exact real point, with q ≠ 0, of the ideal with reduced Gröbner
/// basis `basis` of Q[w, x, y, z] (a numeric box) when its nonlinear
/// elements are u_i² − f_i (distinct variables u_i, occurring nowhere
/// else) and its linear elements are solved for their leading variables:
/// small integer values v of the remaining variables (not all zero) with
/// every f_i(v) ≥ 0 give the real point u_i = √f_i(v). Returned as text
/// (`y = 1, z = 1, w^2 = 13/5, x^2 = 2/7`); `None` when the basis has
/// another shape or no values up to 3 work. The ranks of A and [A|c] are
/// not recomputed there (they are generic on the component).
pub fn real_point_by_squares<Q: RationalField>(ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Result<Option<String>> {
    let k = ring.coeff();
    let n = ring.nvars();
    let mut led = Vec::new();
    let mut squares: Vec<(usize, Poly<Q::Elem>)> = Vec::new();
    for g in basis {
        let e0 = ring.exps(g.terms()[0].0);
        match ring.degree(g) {
            Some(1) => led.push((0..n).find(|&i| e0[i] == 1).expect("linear")),
            Some(2) => {
                let Some(u) = (0..n).find(|&i| e0[i] == 2) else {
                    return Ok(None);
                };
                if !k.is_one(&g.terms()[0].1) || g.terms()[1..].iter().any(|(m, _)| ring.exp(*m, u) > 0) {
                    return Ok(None);
                }
                let f = ring.neg(&ring.sub(g, &ring.pow(&ring.gen(u), 2)));
                squares.push((u, f));
            }
            _ => return Ok(None),
        }
    }
    let us: Vec<usize> = squares.iter().map(|(u, _)| *u).collect();
    let rest: Vec<usize> = (0..n).filter(|i| !led.contains(i) && !us.contains(i)).collect();
    if squares.iter().any(|(_, f)| us.iter().chain(&led).any(|&v| ring.degree_in(f, v).unwrap_or(0) > 0)) {
        return Ok(None);
    }
    let m = rest.len() as u32;
    for code in 0..7u32.pow(m) {
        let vals: Vec<i64> = (0..m).map(|i| (code / 7u32.pow(i) % 7) as i64 - 3).collect();
        if vals.iter().all(|v| *v == 0) {
            continue;
        }
        let mut pt = vec![k.zero(); n];
        for (j, &i) in rest.iter().enumerate() {
            pt[i] = k.from_i64(vals[j]);
        }
        let fv: Vec<Q::Elem> = squares.iter().map(|(_, f)| ring.eval(f, &pt)).collect::<Result<_>>()?;
        if fv.iter().all(|v| k.sign(v) != std::cmp::Ordering::Less) {
            let mut parts: Vec<String> =
                rest.iter().zip(&vals).map(|(&i, v)| format!("{} = {v}", ring.vars()[i])).collect();
            for ((u, _), v) in squares.iter().zip(&fv) {
                parts.push(format!("{}^2 = {}", ring.vars()[*u], k.fmt_elem(v)));
            }
            return Ok(Some(parts.join(", ")));
        }
    }
    Ok(None)
}

/// A rational parameterisation t ↦ a(t) of a special condition f(a) = 0
/// of a box whose half-sizes are homogeneous linear forms in three
/// parameters (the generic box): a curve in the projective plane of sizes
/// (the analysis is homogeneous in the sizes, [`model_is_homogeneous`],
/// so a curve up to scale is one parameter).
///
/// Two shapes are parameterised: a quadric form Q(a) of rank 3, and a
/// condition that becomes one after a_i → 1/c_i (f(1/c)·∏c_i^{m_i} a
/// quadric form Q(c) of rank 3; then a = (c2·c3, c1·c3, c1·c2) up to
/// scale). Through a rational point P0 of the conic (found among the
/// integer vectors of height ≤ [`POINT_HEIGHT`]) every line with
/// direction v(t) = e_i + t·e_j meets it once more, at
/// c(t) = −Q(v)·P0 + 2·B(P0, v)·v (B the polar form): so every point of
/// the conic, P0 included (its tangent), is c(t) for one t ∈ R ∪ {∞}.
/// Checked exactly, not assumed: f(a(t)) is the zero polynomial
/// (`on_condition`), the inverse t = γ/β (the coordinates of c along
/// e_j and e_i in the basis P0, e_i, e_j) holds identically
/// (`birational`), and the conic has rank 3 (`rank3`).
#[derive(Clone, Debug)]
pub struct CurveParam<Q: RationalField> {
    /// The condition, as text (`… = 0`).
    pub condition: String,
    /// The ring Q[w, x, y, z, t] (block order) of the images.
    pub ring: PolyRing<Q>,
    /// Whether the conic is in the inverse sizes c_i = 1/a_i.
    pub inverse: bool,
    /// The rational point P0 of the conic (in a, or in c when inverse).
    pub point: Vec<Q::Elem>,
    /// The images a(t) of the box's three parameters (polynomials in t).
    pub images: Vec<Poly<Q::Elem>>,
    /// f(a(t)) is the zero polynomial.
    pub on_condition: bool,
    /// γ(c(a(t))) − t·β(c(a(t))) is zero and β(c(a(t))) is not: t ↦ a(t)
    /// is injective with a rational inverse (birational onto the curve).
    pub birational: bool,
    /// The conic's Gram determinant is nonzero (a smooth conic).
    pub rank3: bool,
}

/// The largest height of the integer points tried on a conic.
pub const POINT_HEIGHT: i64 = 6;

impl<Q: RationalField> CurveParam<Q> {
    /// The images as text (`a1 = …`).
    pub fn texts(&self) -> Vec<String> {
        self.images.iter().map(|p| self.ring.fmt_elem(p)).collect()
    }
    /// Whether every exact check holds.
    pub fn holds(&self) -> bool {
        self.on_condition && self.birational && self.rank3
    }
    /// The images in dense form (ascending coefficients in t).
    pub fn dense(&self) -> Vec<Vec<Q::Elem>> {
        self.images.iter().map(|p| dense_in(&self.ring, p, 4)).collect()
    }
    /// The value of the images at t = ∞ (the coefficients of t^D, D the
    /// largest degree): the point of the curve the affine t misses.
    pub fn at_infinity(&self) -> Vec<Q::Elem> {
        let k = self.ring.coeff();
        let d = self.dense();
        let top = d.iter().map(|p| p.len()).max().unwrap_or(0);
        d.iter().map(|p| if p.len() == top { p[top - 1].clone() } else { k.zero() }).collect()
    }
}

/// The coefficients of `p` (a polynomial in the single variable of index
/// `v` of `ring`) in ascending order of degree.
pub fn dense_in<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize) -> Vec<Q::Elem> {
    let k = ring.coeff();
    let d = ring.degree_in(p, v).unwrap_or(0) as usize;
    let mut out = vec![k.zero(); if p.is_zero() { 0 } else { d + 1 }];
    for (m, c) in p.terms() {
        let e = ring.exp(*m, v) as usize;
        out[e] = k.add(&out[e], c);
    }
    while out.last().is_some_and(|c| k.is_zero(c)) {
        out.pop();
    }
    out
}

/// The symmetric Gram matrix of a quadratic form in three variables given
/// by its terms (exponent triples, coefficients): Q(c) = cᵀ·G·c.
fn gram3<Q: RationalField>(k: &Q, terms: &[(Vec<u32>, Q::Elem)]) -> Option<[[Q::Elem; 3]; 3]> {
    let mut g: [[Q::Elem; 3]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| k.zero()));
    let half = k.inv(&k.from_i64(2)).expect("2 is nonzero");
    for (e, c) in terms {
        let vars: Vec<usize> = (0..3).flat_map(|i| std::iter::repeat_n(i, e[i] as usize)).collect();
        match vars.as_slice() {
            [i, j] if i == j => g[*i][*i] = k.add(&g[*i][*i], c),
            [i, j] => {
                let h = k.mul(c, &half);
                g[*i][*j] = k.add(&g[*i][*j], &h);
                g[*j][*i] = k.add(&g[*j][*i], &h);
            }
            _ => return None,
        }
    }
    Some(g)
}

/// The determinant of a 3 × 3 matrix.
fn det3<Q: RationalField>(k: &Q, g: &[[Q::Elem; 3]; 3]) -> Q::Elem {
    let m = |a: &Q::Elem, b: &Q::Elem| k.mul(a, b);
    let minor = |c1: usize, c2: usize| k.sub(&m(&g[1][c1], &g[2][c2]), &m(&g[1][c2], &g[2][c1]));
    k.add(&k.sub(&m(&g[0][0], &minor(1, 2)), &m(&g[0][1], &minor(0, 2))), &m(&g[0][2], &minor(0, 1)))
}

/// The rational parameterisation of the special condition `f` (a
/// polynomial of `ring` = Q[w, x, y, z, a1, a2, a3] in the parameters
/// alone) of a generic box, when it is one of the two shapes of
/// [`CurveParam`] with a rational point of height ≤ [`POINT_HEIGHT`];
/// `None` otherwise (another shape, a singular conic, no point found).
pub fn rational_curve<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>) -> Result<Option<CurveParam<Q>>> {
    if ring.nvars() != 7 {
        return Ok(None);
    }
    let k = ring.coeff().clone();
    let exps: Vec<(Vec<u32>, Q::Elem)> =
        f.terms().iter().map(|(m, c)| (ring.exps(*m)[4..].to_vec(), c.clone())).collect();
    let deg2 = |ts: &[(Vec<u32>, Q::Elem)]| ts.iter().all(|(e, _)| e.iter().sum::<u32>() == 2);
    let (inverse, qterms) = if deg2(&exps) {
        (false, exps)
    } else {
        let mx: Vec<u32> = (0..3).map(|i| exps.iter().map(|(e, _)| e[i]).max().unwrap_or(0)).collect();
        let inv: Vec<(Vec<u32>, Q::Elem)> =
            exps.iter().map(|(e, c)| ((0..3).map(|i| mx[i] - e[i]).collect(), c.clone())).collect();
        if !deg2(&inv) {
            return Ok(None);
        }
        (true, inv)
    };
    let Some(g) = gram3(&k, &qterms) else {
        return Ok(None);
    };
    let rank3 = !k.is_zero(&det3(&k, &g));
    if !rank3 {
        return Ok(None);
    }
    let qform = |v: &[Q::Elem; 3]| {
        let mut s = k.zero();
        for i in 0..3 {
            for j in 0..3 {
                s = k.add(&s, &k.mul(&g[i][j], &k.mul(&v[i], &v[j])));
            }
        }
        s
    };
    // The first integer point of height h = 1, 2, … (lexicographic).
    let mut point = None;
    'search: for h in 1..=POINT_HEIGHT {
        for a in -h..=h {
            for b in -h..=h {
                for c in -h..=h {
                    if a.abs().max(b.abs()).max(c.abs()) != h {
                        continue;
                    }
                    let v = [k.from_i64(a), k.from_i64(b), k.from_i64(c)];
                    if k.is_zero(&qform(&v)) {
                        point = Some(v);
                        break 'search;
                    }
                }
            }
        }
    }
    let Some(p0) = point else {
        return Ok(None);
    };
    let t_ring = PolyRing::new(k.clone(), &["w", "x", "y", "z", "t"], Order::Block { first: 4 })?;
    let t = t_ring.gen(4);
    // P0's last nonzero coordinate is kp; e_i, e_j the other two.
    let kp = (0..3).rev().find(|&i| !k.is_zero(&p0[i])).expect("a nonzero point");
    let (ei, ej) = match kp {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    let mut v: Vec<Poly<Q::Elem>> = vec![t_ring.zero(); 3];
    v[ei] = t_ring.one();
    v[ej] = t.clone();
    let mut qv = t_ring.zero();
    let mut bv = t_ring.zero();
    for i in 0..3 {
        for j in 0..3 {
            qv = t_ring.add(&qv, &t_ring.scale(&t_ring.mul(&v[i], &v[j]), &g[i][j]));
            bv = t_ring.add(&bv, &t_ring.scale(&v[j], &k.mul(&p0[i], &g[i][j])));
        }
    }
    let two_b = t_ring.scale(&bv, &k.from_i64(2));
    let mut c: Vec<Poly<Q::Elem>> =
        (0..3).map(|i| t_ring.sub(&t_ring.mul(&two_b, &v[i]), &t_ring.scale(&qv, &p0[i]))).collect();
    let divide = |ps: &mut Vec<Poly<Q::Elem>>| -> Result<()> {
        let gc = crate::poly::gcd::gcd_list(&t_ring, ps);
        if !gc.is_zero() && !t_ring.is_constant(&gc) {
            for p in ps.iter_mut() {
                *p = t_ring.exact_div(p, &gc).ok_or(Error::NotDivisible)?;
            }
        }
        Ok(())
    };
    divide(&mut c)?;
    let mut a = if inverse {
        vec![t_ring.mul(&c[1], &c[2]), t_ring.mul(&c[0], &c[2]), t_ring.mul(&c[0], &c[1])]
    } else {
        c.clone()
    };
    divide(&mut a)?;
    // f(a(t)) = 0 identically.
    let mut subs: Vec<Poly<Q::Elem>> = (0..4).map(|i| t_ring.gen(i)).collect();
    subs.extend(a.iter().cloned());
    let on_condition = ring.substitute(f, &t_ring, &subs)?.is_zero();
    // The inverse: c' = c up to scale from a; t = γ(c')/β(c').
    let cp = if inverse {
        vec![t_ring.mul(&a[1], &a[2]), t_ring.mul(&a[0], &a[2]), t_ring.mul(&a[0], &a[1])]
    } else {
        a.clone()
    };
    let alpha_num = &cp[kp];
    let coord = |i: usize| {
        // c'_i·P0_kp − c'_kp·P0_i = P0_kp·(c'_i − α·P0_i).
        t_ring.sub(&t_ring.scale(&cp[i], &p0[kp]), &t_ring.scale(alpha_num, &p0[i]))
    };
    let beta = coord(ei);
    let gamma = coord(ej);
    let birational = !beta.is_zero() && t_ring.sub(&gamma, &t_ring.mul(&t, &beta)).is_zero();
    Ok(Some(CurveParam {
        condition: format!("{} = 0", ring.fmt_elem(f)),
        ring: t_ring,
        inverse,
        point: p0.to_vec(),
        images: a,
        on_condition,
        birational,
        rank3,
    }))
}

/// Whether the linear model of [`linear_rows`] is homogeneous in the
/// half-sizes: at h = λ·a every row's A is λ² times, and its c λ³ times,
/// the row at h = a, identically in q, a and λ (computed over
/// Q[w, x, y, z, a1, a2, a3, λ]). Then [A(λa) | c(λa)] = λ²·[A(a) | λ·c(a)],
/// so for λ ≠ 0 the ranks of A and [A|c] at every rotation, and the
/// rotations of each stratum, are those of the box a, and the
/// translations scale by λ: the case analysis of a curve of sizes up to
/// scale needs one parameter.
pub fn model_is_homogeneous<Q: RationalField>(coeff: Q) -> Result<bool> {
    let ring = PolyRing::new(coeff, &["w", "x", "y", "z", "a1", "a2", "a3", "l"], Order::Grevlex)?;
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    let l = ring.gen(7);
    let h: [Poly<Q::Elem>; 3] = std::array::from_fn(|i| ring.gen(4 + i));
    let hl: [Poly<Q::Elem>; 3] = std::array::from_fn(|i| ring.mul(&l, &h[i]));
    let l2 = ring.mul(&l, &l);
    let l3 = ring.mul(&l2, &l);
    let base = linear_rows(&ring, &h, &q);
    let scaled = linear_rows(&ring, &hl, &q);
    Ok(base.len() == scaled.len()
        && base.iter().zip(&scaled).all(|((a, c), (al, cl))| {
            (0..3).all(|i| ring.sub(&al[i], &ring.mul(&l2, &a[i])).is_zero())
                && ring.sub(cl, &ring.mul(&l3, c)).is_zero()
        }))
}

/// Where the sizes of a curve box a(t) (dense polynomials in t) are
/// admissible: all nonzero and of one sign (a box up to scale, λ = −1
/// included by [`model_is_homogeneous`]). The admissible real roots of
/// `g` (dense), by exact real root isolation (Sturm) and exact signs of
/// the sizes at each root.
pub fn admissible_roots<Q: RationalField>(
    k: &Q,
    sizes: &[Vec<Q::Elem>],
    g: &[Q::Elem],
) -> Result<Vec<crate::field::RealAlg<Q>>> {
    let mut out = Vec::new();
    for r in crate::field::real::real_roots(k, g)? {
        let s: Vec<std::cmp::Ordering> = sizes.iter().map(|a| r.sign_of(a)).collect();
        if s[0] != std::cmp::Ordering::Equal && s.iter().all(|x| *x == s[0]) {
            out.push(r);
        }
    }
    Ok(out)
}

/// The admissible intervals of t for sizes a(t) (dense): the open
/// intervals between consecutive real roots of the sizes where all have
/// one sign, as text (endpoints exact when rational, else a decimal
/// approximation marked ≈, for display only).
pub fn admissible_text<Q: RationalField>(k: &Q, sizes: &[Vec<Q::Elem>]) -> Result<String> {
    let mut prod = vec![k.one()];
    for a in sizes {
        prod = crate::field::dense::mul(k, &prod, a);
    }
    let mut roots = crate::field::real::real_roots(k, &prod)?;
    for r in roots.iter_mut() {
        let w = k.inv(&k.from_i64(1 << 20))?;
        r.refine(&w)?;
    }
    let rational = crate::field::dense::rational_roots(k, &prod);
    let show = |r: &crate::field::RealAlg<Q>| {
        let (lo, hi) = r.interval();
        let exact = rational.iter().find(|x| k.cmp(lo, x).is_le() && k.cmp(x, hi).is_le());
        match exact {
            Some(p) => k.fmt_elem(p),
            None => format!("≈{:.6}", r.to_f64()),
        }
    };
    // A rational point strictly between consecutive roots (or beyond).
    let mut out = Vec::new();
    let n = roots.len();
    for i in 0..=n {
        let probe = match (i.checked_sub(1).map(|j| &roots[j]), roots.get(i)) {
            (None, None) => k.zero(),
            (None, Some(b)) => k.sub(b.interval().0, &k.one()),
            (Some(a), None) => k.add(a.interval().1, &k.one()),
            (Some(a), Some(b)) => k.div(&k.add(a.interval().1, b.interval().0), &k.from_i64(2))?,
        };
        let s: Vec<std::cmp::Ordering> =
            sizes.iter().map(|a| k.sign(&crate::field::dense::eval(k, a, &probe))).collect();
        if s[0] != std::cmp::Ordering::Equal && s.iter().all(|x| *x == s[0]) {
            let lo = i.checked_sub(1).map(|j| show(&roots[j])).unwrap_or_else(|| "-inf".into());
            let hi = roots.get(i).map(show).unwrap_or_else(|| "+inf".into());
            out.push(format!("({lo}, {hi})"));
        }
    }
    Ok(if out.is_empty() { "none".into() } else { out.join(" ∪ ") })
}
