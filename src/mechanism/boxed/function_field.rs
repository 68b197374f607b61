//! The box over the function field Q(a) of its half-sizes (issue #12
//! §1–2, claim B03): the case analysis of [`crate::mechanism::manifold::strata`]
//! computed with the half-sizes as parameters, never by specialisation.
//!
//! The ring is Q[w, x, y, z, a…] with the block order w..z ≫ a
//! ([`Params`]): the linear model of [`super::geometry::linear_rows`] with
//! the half-sizes as polynomials, the minors of [A|c] and of A, and at each
//! rank r = 3, 2, 1, 0 the minimal primes over Q(a) of L + I_{r+1}([A|c])
//! for the pieces L of the level above ([`param_minimal_primes`]: Gröbner
//! bases over Q(a), factors over Q in all seven variables by Gauss's
//! lemma). Every decomposition is proved complete over Q(a)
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
//! [`crate::poly::groebner::decompose::ParamBasis::Basis`] (unique), conditions sorted by text.

use super::geometry::linear_rows;
use super::spec::{BoxSpec, Size};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::{minors, Matrix};
use crate::poly::factor;
use crate::poly::groebner::decompose::{
    param_contains_all, param_minimal_primes, ParamPrime, Params,
};
use crate::poly::groebner::ideal::radical_contains_params;
use crate::poly::groebner::Options;
use crate::poly::{Order, Poly, PolyRing};
use malachite_q::Rational;

/// How deep special cases of special cases are analysed.
pub const MAX_CASE_DEPTH: usize = 3;

/// The largest number of generator products checked in one completeness
/// proof (beyond it the obligation is not proved).
pub const MAX_PRODUCTS: usize = 512;

/// A box whose half-sizes are affine in parameters: half-size i is
/// `half[i][0] + Σ_j half[i][j + 1]·names[j]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamBox {
    /// The parameter names (a1, a2, a3 for the sizes of positions 1, 2, 3).
    pub names: Vec<String>,
    /// The half-sizes as affine forms (constant first).
    pub half: [Vec<Rational>; 3],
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
        let half = std::array::from_fn(|i| {
            let mut v = vec![Rational::from(0); names.len() + 1];
            match &spec.sizes()[i] {
                Size::Number(r) => v[0] = r / Rational::from(2),
                Size::Name(n) => v[names.iter().position(|m| m == n).expect("a name") + 1] = Rational::from(1),
            }
            v
        });
        ParamBox { names: first.iter().map(|p| format!("a{}", p + 1)).collect(), half }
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
            let mut p = ring.constant(k.from_rational(&self.half[i][0]));
            for (j, c) in self.half[i][1..].iter().enumerate() {
                p = ring.add(&p, &ring.scale(&ring.gen(4 + j), &k.from_rational(c)));
            }
            p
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
        let j = (1..form.len()).rev().find(|&j| form[j] != 0)?;
        // a_j = −(form[0] + Σ_{i≠j} form[i]·a_i) / form[j].
        let sol: Vec<Rational> =
            (0..form.len()).map(|i| if i == j { Rational::from(0) } else { -(&form[i] / &form[j]) }).collect();
        let half = std::array::from_fn(|h| {
            let v = &self.half[h];
            let cj = v[j].clone();
            let mut out: Vec<Rational> = (0..v.len()).map(|i| &v[i] + &cj * &sol[i]).collect();
            out.remove(j);
            out
        });
        let mut names = self.names.clone();
        names.remove(j - 1);
        Some(ParamBox { names, half })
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
    pub primes: Vec<ParamPrime<E>>,
    /// The proof that V(gens) is the union of the primes' zero sets.
    pub completeness: Completeness,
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
    primes: &[ParamPrime<Q::Elem>],
    opts: &Options,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Completeness> {
    let mut contains = true;
    for p in primes {
        contains &= param_contains_all(ring, params, &p.basis, gens, conditions)?;
    }
    let total: usize = primes.iter().map(|p| p.basis.len().max(1)).product();
    if total > MAX_PRODUCTS {
        return Ok(Completeness { contains, radical: false, products: 0 });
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
    let mut radical = true;
    for f in &products {
        match radical_contains_params(ring, params.nx, gens, f, opts)? {
            Some(h) => conditions.push(h),
            None => {
                radical = false;
                break;
            }
        }
    }
    Ok(Completeness { contains, radical, products: products.len() })
}

/// A component over Q(a): generic rank r of A on it.
#[derive(Clone, Debug)]
pub struct FieldComponent<E> {
    /// The generic rank of A.
    pub rank: usize,
    /// Its prime over Q(a).
    pub prime: ParamPrime<E>,
    /// Where the rank drops (components of P + I_r(A) with real points).
    pub holes: Vec<ParamPrime<E>>,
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
    /// Why it was not analysed, when not.
    pub not_analysed: Option<String>,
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
    pub discarded: Vec<(usize, ParamPrime<Q::Elem>)>,
    /// Every decomposition made, with its completeness proof.
    pub decompositions: Vec<Decomposed<Q::Elem>>,
    /// The special conditions (irreducible, with possible positive zeros).
    pub conditions: Vec<Poly<Q::Elem>>,
    /// The conditions set aside: no zero with positive sizes (all
    /// coefficients of one sign).
    pub excluded: Vec<Poly<Q::Elem>>,
    /// Whether every kept prime and hole is certified prime over Q(a).
    pub certified: bool,
    /// Nonlinear prime generators whose specialisation is not controlled
    /// by the conditions (not quadratic forms).
    pub uncontrolled: Vec<String>,
    /// The special cases (one per condition).
    pub cases: Vec<FieldCase<Q>>,
}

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
        self.generic_proved() && self.cases.iter().all(|c| c.analysis.as_ref().is_some_and(|a| a.proved()))
    }
    /// The conditions not analysed (text), recursively, with the box they
    /// arose in.
    pub fn missing(&self) -> Vec<String> {
        let mut out = Vec::new();
        for c in &self.cases {
            match &c.analysis {
                Some(a) => out.extend(a.missing()),
                None => out.push(format!(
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
    /// The component's rotations as text.
    pub fn rotations(&self, c: &FieldComponent<Q::Elem>) -> Vec<String> {
        c.prime.basis.iter().map(|g| self.ring.fmt_elem(g)).collect()
    }
    /// The number of boxes analysed (this one and every special case).
    pub fn boxes(&self) -> usize {
        1 + self.cases.iter().filter_map(|c| c.analysis.as_ref()).map(|a| a.boxes()).sum::<usize>()
    }
}

/// The nonzero k×k minors of `m`, primitive over Q[a], without repeats
/// (the dropped contents are conditions); `[1]` for k = 0.
fn minor_ideal<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    m: &Matrix<Poly<Q::Elem>>,
    k: usize,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Vec<Poly<Q::Elem>>> {
    if k == 0 {
        return Ok(vec![ring.one()]);
    }
    let mut out: Vec<Poly<Q::Elem>> = Vec::new();
    for mi in minors(ring, m, k)? {
        if mi.value().is_zero() {
            continue;
        }
        let (v, c) = params.primitive(ring, mi.value())?;
        conditions.push(c);
        if !out.contains(&v) {
            out.push(v);
        }
    }
    Ok(out)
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
    analyse_at_depth(bx, coeff, opts, 0)
}

/// [`analyse`] with the depth of the special case.
fn analyse_at_depth<Q: RationalField>(
    bx: &ParamBox,
    coeff: Q,
    opts: &Options,
    depth: usize,
) -> Result<FieldAnalysis<Q>> {
    let ring = bx.ring(coeff.clone())?;
    let params = Params { nx: 4 };
    let k = ring.coeff().clone();
    let fac = |r: &PolyRing<Q>, p: &Poly<Q::Elem>| factor::factor(r, p);
    let mut raw: Vec<Poly<Q::Elem>> = Vec::new();
    let half = bx.half_polys(&ring);
    let ac = model(&ring, params, &half, &mut raw)?;
    let a = Matrix::from_fn(ac.nrows(), 3, |i, j| ac.get(i, j).expect("in range").clone());
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    let n2 = (0..4).fold(ring.zero(), |s, i| ring.add(&s, &ring.mul(&q[i], &q[i])));
    let mut bp: Vec<Poly<Q::Elem>> = (0..ring.nvars()).map(|i| ring.gen(i)).collect();
    bp[0] = ring.one();
    for v in bp.iter_mut().take(4).skip(1) {
        *v = ring.zero();
    }
    let mut components = Vec::new();
    let mut discarded = Vec::new();
    let mut decompositions = Vec::new();
    let mut certified = true;
    let mut low: Vec<Vec<Poly<Q::Elem>>> = vec![Vec::new()];
    for rank_r in (0..=3usize).rev() {
        let gens = minor_ideal(&ring, params, &ac, rank_r + 1, &mut raw)?;
        let ia = minor_ideal(&ring, params, &a, rank_r, &mut raw)?;
        let mut found: Vec<ParamPrime<Q::Elem>> = Vec::new();
        for l in &low {
            let mut g = l.clone();
            g.extend(gens.iter().cloned());
            let primes = param_minimal_primes(&ring, params, &g, &fac, opts, &mut raw)?;
            let completeness = completeness(&ring, params, &g, &primes, opts, &mut raw)?;
            for p in &primes {
                if !found.iter().any(|f| f.basis == p.basis) {
                    found.push(p.clone());
                }
            }
            decompositions.push(Decomposed { level: rank_r, what: "level", gens: g, primes, completeness });
        }
        let mut primes = Vec::new();
        for (i, p) in found.iter().enumerate() {
            let mut redundant = false;
            for (j, f) in found.iter().enumerate() {
                if i != j && param_contains_all(&ring, params, &p.basis, &f.basis, &mut raw)? {
                    redundant = true;
                }
            }
            if !redundant {
                primes.push(p.clone());
            }
        }
        primes.sort_by_cached_key(|p| (std::cmp::Reverse(p.dimension), p.to_text(&ring)));
        let mut next_low = Vec::new();
        for p in primes {
            let only_origin = param_contains_all(&ring, params, &p.basis, std::slice::from_ref(&n2), &mut raw)?;
            if rank_r > 0 && param_contains_all(&ring, params, &p.basis, &ia, &mut raw)? {
                if !only_origin {
                    next_low.push(p.basis.clone());
                }
                continue;
            }
            if only_origin {
                discarded.push((rank_r, p));
                continue;
            }
            let mut holes = Vec::new();
            if rank_r > 0 {
                let mut g = p.basis.clone();
                g.extend(ia.iter().cloned());
                let hs = param_minimal_primes(&ring, params, &g, &fac, opts, &mut raw)?;
                let completeness = completeness(&ring, params, &g, &hs, opts, &mut raw)?;
                for h in &hs {
                    if !param_contains_all(&ring, params, &h.basis, std::slice::from_ref(&n2), &mut raw)? {
                        certified &= h.certified;
                        next_low.push(h.basis.clone());
                        holes.push(h.clone());
                    }
                }
                decompositions.push(Decomposed { level: rank_r, what: "hole", gens: g, primes: hs, completeness });
            }
            certified &= p.certified;
            let mut through_bp = true;
            for g in &p.basis {
                through_bp &= ring.substitute(g, &ring, &bp)?.is_zero();
            }
            let linear = p.basis.iter().all(|g| params.x_degree(&ring, g) <= 1);
            components.push(FieldComponent {
                rank: rank_r,
                real: linear.then_some(true),
                through_bp,
                holes,
                prime: p,
            });
        }
        low = next_low;
    }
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
    let _ = k;
    let mut cases = Vec::new();
    for c in &conditions {
        let text = ring.fmt_elem(c);
        if depth >= MAX_CASE_DEPTH {
            cases.push(FieldCase { condition: text, analysis: None, not_analysed: Some("deeper than the case depth".into()) });
            continue;
        }
        match affine_form(&ring, c) {
            Some(form) => {
                let sub = bx.on_hyperplane(&form).expect("a nonconstant form");
                let an = analyse_at_depth(&sub, coeff.clone(), opts, depth + 1)?;
                cases.push(FieldCase { condition: text, analysis: Some(Box::new(an)), not_analysed: None });
            }
            None => cases.push(FieldCase {
                condition: text,
                analysis: None,
                not_analysed: Some("not linear in the sizes: not substituted".into()),
            }),
        }
    }
    Ok(FieldAnalysis {
        box_: bx.clone(),
        ring,
        components,
        discarded,
        decompositions,
        conditions,
        excluded,
        certified,
        uncontrolled,
        cases,
    })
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
