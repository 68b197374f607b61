//! Minimal associated primes of an ideal, by splitting, over a coefficient
//! domain: Q, or the function field Q(a) of the last variables of the
//! ring ([`CoefficientDomain`], implemented by [`Rationals`] and
//! [`Params`]; one procedure, [`minimal_primes_over`], for both).
//!
//! The object is the radical decomposition √I = P1 ∩ … ∩ Pk, equivalently
//! V(I) = V(P1) ∪ … ∪ V(Pk) with no V(Pi) inside another. Method: if the
//! generators share a factor g, V(I) = V(g) ∪ V(I/g); otherwise compute the
//! reduced Gröbner basis over the domain and, if one of its elements
//! factors as f1·…·fm (or is a power), V(I) = ∪ V(I + fi); recurse. Over
//! Q, when two or more basis elements are nonlinear, the elimination
//! ideals onto sets of its free variables are factored too (a reduced
//! basis need not show the reducible elements of its ideal). An ideal that
//! none of these splits is a *candidate*; it is certified prime by
//! [`certify_prime_over`] when its basis is some linear elements plus at
//! most one irreducible polynomial in the other variables (or quadrics
//! that Kummer theory separates). Redundant candidates (containing
//! another) are discarded by normal forms. Over Q(a), every polynomial of
//! Q[a] met on the way is a *condition* (see [`Params`]).
//!
//! Canonical form: a [`Prime`] holds the reduced Gröbner basis over the
//! domain in the ring's order; the list of a [`Decomposition`] is sorted
//! by dimension descending, then by the canonical text of the basis.

use super::{eliminate, groebner_with, normal_form, Ideal, Options};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::poly::dense::{irreducibility, Irreducibility};
use crate::poly::factor::{squarefree, Factorization};
use crate::poly::gcd::gcd_list;
use crate::poly::{Poly, PolyRing};

/// A factorisation routine: any factorisation is sound for splitting;
/// `irreducible = true` on the result is used to certify primes.
pub type Factorer<'a, Q> =
    &'a dyn Fn(&PolyRing<Q>, &Poly<<Q as Ring>::Elem>) -> Result<Factorization<<Q as Ring>::Elem>>;

/// One component: an ideal whose basis no factorisation splits, with the
/// evidence that it is prime (over Q, or over Q(a) by its basis there).
#[derive(Clone, Debug, PartialEq)]
pub struct Prime<E> {
    /// The reduced Gröbner basis.
    pub basis: Vec<Poly<E>>,
    /// The Krull dimension of the quotient over the domain (the dimension
    /// of V(P)).
    pub dimension: usize,
    /// Whether primality is proved ([`certify_prime_over`]); `false` means only
    /// that no factorisation of a basis element was found.
    pub certified: bool,
}

impl<E: Clone> Prime<E> {
    /// The basis as text `[g1, g2, …]`.
    pub fn to_text<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>) -> String {
        let gens: Vec<String> = self.basis.iter().map(|g| ring.fmt_elem(g)).collect();
        format!("[{}]", gens.join(", "))
    }
}

/// The minimal associated primes of an ideal.
#[derive(Clone, Debug, PartialEq)]
pub struct Decomposition<E> {
    /// The components, sorted (see the module documentation).
    pub primes: Vec<Prime<E>>,
}

impl<E: Clone> Decomposition<E> {
    /// Whether every component is certified prime.
    pub fn certified(&self) -> bool {
        self.primes.iter().all(|p| p.certified)
    }
}

/// Depth guard: splits nest at most this deep.
const MAX_DEPTH: usize = 64;

/// The coefficient domain of a decomposition: Q ([`Rationals`]) or the
/// function field Q(a) of the last variables of the ring ([`Params`]),
/// both on one [`PolyRing`] over a rational field. One splitting procedure
/// ([`minimal_primes_over`], [`contains_all_over`], [`certify_prime_over`])
/// runs on either; the domain supplies what differs: which polynomials are
/// units (nonzero constants; nonzero elements of Q[a]), the reduced
/// Gröbner basis and the normal form over the domain, the degree in the
/// main variables, and the irreducibility tests it can certify. Every
/// polynomial of Q[a] met on the way over Q(a) is pushed to `conditions`
/// (see [`Params`]); over Q nothing is pushed.
pub trait CoefficientDomain<Q: RationalField> {
    /// The number of main variables (the first ones of the ring; the rest
    /// are parameters).
    fn main_vars(&self, ring: &PolyRing<Q>) -> usize;
    /// The total degree of `p` in the main variables.
    fn main_degree(&self, ring: &PolyRing<Q>, p: &P<Q>) -> u64;
    /// `p` made primitive over the domain: its rational content dropped
    /// (positive leading coefficient); over Q(a) also its content over
    /// Q[a], a unit there, pushed to `conditions`.
    fn make_primitive(&self, ring: &PolyRing<Q>, p: &P<Q>, conditions: &mut Basis<Q>) -> Result<P<Q>>;
    /// The nonzero generators of `gens`, normalised for splitting, or
    /// `None` when one of them is a unit (the set is empty).
    fn prepare(&self, ring: &PolyRing<Q>, gens: &[P<Q>], conditions: &mut Basis<Q>) -> Gens<Q>;
    /// The reduced Gröbner basis over the domain of the ideal of `gens`,
    /// or `None` for the unit ideal.
    fn groebner(&self, ring: &PolyRing<Q>, gens: &[P<Q>], opts: &Options, conditions: &mut Basis<Q>) -> Gens<Q>;
    /// The normal form of `f` modulo the Gröbner basis `basis` over the
    /// domain (up to a unit): zero exactly when `f` lies in the ideal.
    fn reduce(&self, ring: &PolyRing<Q>, f: &P<Q>, basis: &[P<Q>]) -> Result<P<Q>>;
    /// Record the nonzero remainder `r` of a membership test (where its
    /// content over Q[a] vanishes, the answer may change).
    /// Over Q, nothing.
    fn note_remainder(&self, _ring: &PolyRing<Q>, _r: &P<Q>, _conditions: &mut Basis<Q>) -> Result<()> {
        Ok(())
    }
    /// The alternative generator sets of a split of V(basis) by its
    /// element `basis[i]`, or `None` when that element does not split:
    /// by default, the factors over the domain of its factorisation over
    /// Q in all variables ([`Self::main_factors`]), each replacing the
    /// element (sound: V(g) = ∪ V(fi) for g = ∏ fi^ei). A number field
    /// also splits elements irreducible over Q by their norms
    /// ([`super::quadratic::Quadratic`]).
    fn split_element(
        &self,
        ring: &PolyRing<Q>,
        basis: &[P<Q>],
        i: usize,
        factor: Factorer<'_, Q>,
        conditions: &mut Basis<Q>,
    ) -> Splits<Q> {
        split_by_factors(self, ring, basis, i, factor, conditions)
    }
    /// Whether a reduced basis with two or more nonlinear elements is
    /// proved prime over the domain: by default Kummer theory over Q(a)
    /// ([`certify_kummer`], the parameters as [`Params`]) and, over Q,
    /// a double cover of a plane curve ([`super::double_cover`]).
    fn certify_several(&self, ring: &PolyRing<Q>, basis: &[P<Q>], factor: Factorer<'_, Q>) -> Result<bool> {
        Ok(certify_kummer(ring, Params { nx: self.main_vars(ring) }, basis, factor)?
            || (self.main_vars(ring) == ring.nvars()
                && super::double_cover::certify_double_cover(ring, basis, factor)?))
    }
    /// The factors over the domain of a factorisation `f` over Q in all
    /// variables (over Q(a) its factors in Q[a] are units, pushed to
    /// `conditions`); over Q all of them.
    fn main_factors(&self, ring: &PolyRing<Q>, f: Factorization<Q::Elem>, conditions: &mut Basis<Q>) -> Factors<Q> {
        let _ = (ring, conditions);
        f.factors
    }
    /// A further split of a candidate none of whose basis elements
    /// factors, or `None`: over Q by the elimination ideals onto sets of
    /// free variables; over Q(a) none.
    fn split_further(&self, ring: &PolyRing<Q>, basis: &[P<Q>], factor: Factorer<'_, Q>, opts: &Options) -> Splits<Q> {
        let _ = (ring, basis, factor, opts);
        Ok(None)
    }
    /// The Krull dimension over the domain of the ideal with reduced
    /// basis `basis`.
    fn dimension_of(&self, ring: &PolyRing<Q>, basis: &[P<Q>], opts: &Options) -> Result<usize>;
    /// Whether `f` (the one nonlinear element of a reduced basis) is
    /// irreducible over the domain by the domain's own tests: `Some` when
    /// decided, `None` to ask the factorisation.
    fn irreducible(&self, ring: &PolyRing<Q>, f: &P<Q>, factor: Factorer<'_, Q>) -> Result<Option<bool>>;
}

/// The default split of [`CoefficientDomain::split_element`]: the factors
/// over the domain of `basis[i]`'s factorisation over Q in all variables
/// ([`CoefficientDomain::main_factors`]), each replacing the element, or
/// `None` when it does not factor. Q(√d) tries it before its norm split.
pub(super) fn split_by_factors<Q: RationalField, D: CoefficientDomain<Q> + ?Sized>(
    domain: &D,
    ring: &PolyRing<Q>,
    basis: &[P<Q>],
    i: usize,
    factor: Factorer<'_, Q>,
    conditions: &mut Basis<Q>,
) -> Splits<Q> {
    let fs = domain.main_factors(ring, factor(ring, &basis[i])?, conditions);
    Ok(replace_by_factors::<Q>(basis, i, &fs))
}

/// The generator sets of a split of V(basis) by the factors `fs` of its
/// element `basis[i]` (each factor replacing the element), or `None` when
/// `fs` is a single factor of multiplicity 1 (no split).
pub(super) fn replace_by_factors<Q: RationalField>(basis: &[P<Q>], i: usize, fs: &Factors<Q>) -> Option<Vec<Basis<Q>>> {
    if fs.len() < 2 && fs.iter().all(|(_, e)| *e == 1) {
        return None;
    }
    let parts = fs
        .iter()
        .map(|(fi, _)| {
            let mut next = basis.to_vec();
            next[i] = fi.clone();
            next
        })
        .collect();
    Some(parts)
}

/// The rationals as the coefficient domain: no parameters, every variable
/// a main variable; Gröbner bases are the reduced (monic) bases of
/// [`groebner_with`], candidates are split further by elimination.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rationals;

impl<Q: RationalField> CoefficientDomain<Q> for Rationals {
    fn main_vars(&self, ring: &PolyRing<Q>) -> usize {
        ring.nvars()
    }
    fn main_degree(&self, ring: &PolyRing<Q>, p: &P<Q>) -> u64 {
        ring.degree(p).unwrap_or(0)
    }
    fn make_primitive(&self, ring: &PolyRing<Q>, p: &P<Q>, _conditions: &mut Basis<Q>) -> Result<P<Q>> {
        Ok(ring.primitive_part(p))
    }
    fn prepare(&self, _ring: &PolyRing<Q>, gens: &[P<Q>], _conditions: &mut Basis<Q>) -> Gens<Q> {
        Ok(Some(gens.iter().filter(|g| !g.is_zero()).cloned().collect()))
    }
    fn groebner(&self, ring: &PolyRing<Q>, gens: &[P<Q>], opts: &Options, _conditions: &mut Basis<Q>) -> Gens<Q> {
        let basis = groebner_with(ring, gens, opts)?;
        Ok((!(basis.len() == 1 && ring.is_constant(&basis[0]))).then_some(basis))
    }
    fn reduce(&self, ring: &PolyRing<Q>, f: &P<Q>, basis: &[P<Q>]) -> Result<P<Q>> {
        normal_form(ring, f, basis)
    }
    fn split_further(&self, ring: &PolyRing<Q>, basis: &[P<Q>], factor: Factorer<'_, Q>, opts: &Options) -> Splits<Q> {
        split_by_elimination(ring, basis, factor, opts)
    }
    fn dimension_of(&self, ring: &PolyRing<Q>, basis: &[P<Q>], opts: &Options) -> Result<usize> {
        Ok(Ideal::with_options(ring, basis, opts)?.dimension().unwrap_or(0))
    }
    fn irreducible(&self, ring: &PolyRing<Q>, f: &P<Q>, _factor: Factorer<'_, Q>) -> Result<Option<bool>> {
        Ok(certify_irreducible(ring, f)?.then_some(true))
    }
}

/// The minimal associated primes over Q of the ideal generated by `gens`
/// ([`minimal_primes_over`] on [`Rationals`]). The unit ideal has none;
/// the zero ideal is its own single prime.
pub fn minimal_primes<Q: RationalField>(
    ring: &PolyRing<Q>,
    gens: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
    opts: &Options,
) -> Result<Decomposition<Q::Elem>> {
    minimal_primes_over(&Rationals, ring, gens, factor, opts, &mut Vec::new())
}

/// The minimal associated primes over `domain` of the ideal generated by
/// `gens`, split with `factor` (see the module documentation): the
/// candidates of the splitting, without repeats and without those that
/// contain another, each with its dimension and whether it is certified
/// prime ([`certify_prime_over`]). Over Q(a) the factors over Q in all
/// variables are the factors over Q(a) (Gauss's lemma; those in Q[a] are
/// units and become conditions).
pub fn minimal_primes_over<Q: RationalField, D: CoefficientDomain<Q>>(
    domain: &D,
    ring: &PolyRing<Q>,
    gens: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
    opts: &Options,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Decomposition<Q::Elem>> {
    let mut candidates = Vec::new();
    split(domain, ring, gens, factor, opts, 0, &mut candidates, conditions)?;
    // Deduplicate, then drop every candidate that contains another.
    let mut uniq: Vec<Basis<Q>> = Vec::new();
    for c in candidates {
        if !uniq.contains(&c) {
            uniq.push(c);
        }
    }
    let mut primes = Vec::new();
    for (i, c) in uniq.iter().enumerate() {
        let mut redundant = false;
        for (j, d) in uniq.iter().enumerate() {
            // Reduced bases are unique, so distinct entries are distinct ideals.
            if i != j && contains_all_over(domain, ring, c, d, conditions)? {
                redundant = true;
                break;
            }
        }
        if !redundant {
            let dimension = domain.dimension_of(ring, c, opts)?;
            let certified = certify_prime_over(domain, ring, c, factor)?;
            primes.push(Prime { basis: c.clone(), dimension, certified });
        }
    }
    primes.sort_by_cached_key(|p| (std::cmp::Reverse(p.dimension), p.to_text(ring)));
    Ok(Decomposition { primes })
}

/// Whether every element of `sub` lies in the ideal with reduced basis
/// `basis` over Q (so V(basis) ⊆ V(sub)).
pub fn contains_all<Q: RationalField>(
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    sub: &[Poly<Q::Elem>],
) -> Result<bool> {
    contains_all_over(&Rationals, ring, basis, sub, &mut Vec::new())
}

/// Whether every element of `sub` lies in the ideal of the Gröbner basis
/// `basis` over `domain`; over Q(a) the content of the first nonzero
/// remainder is pushed to `conditions` (where it vanishes, the answer may
/// change).
pub fn contains_all_over<Q: RationalField, D: CoefficientDomain<Q>>(
    domain: &D,
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    sub: &[Poly<Q::Elem>],
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<bool> {
    for g in sub {
        let r = domain.reduce(ring, g, basis)?;
        if !r.is_zero() {
            domain.note_remainder(ring, &r, conditions)?;
            return Ok(false);
        }
    }
    Ok(true)
}

/// Collect the candidate bases of V(gens) over `domain` into `out`.
#[allow(clippy::too_many_arguments)]
fn split<Q: RationalField, D: CoefficientDomain<Q>>(
    domain: &D,
    ring: &PolyRing<Q>,
    gens: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
    opts: &Options,
    depth: usize,
    out: &mut Vec<Basis<Q>>,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<()> {
    if depth > MAX_DEPTH {
        return Err(Error::Unsupported { what: format!("prime decomposition deeper than {MAX_DEPTH} splits") });
    }
    let Some(gens) = domain.prepare(ring, gens, conditions)? else {
        return Ok(());
    };
    if gens.is_empty() {
        out.push(Vec::new());
        return Ok(());
    }
    // A common factor: V(I) = V(g) ∪ V(I / g).
    let g = gcd_list(ring, &gens);
    if !ring.is_constant(&g) && gens.len() > 1 {
        let rest: Vec<Poly<Q::Elem>> =
            gens.iter().map(|p| ring.exact_div(p, &g).ok_or(Error::NotDivisible)).collect::<Result<_>>()?;
        split(domain, ring, &[g], factor, opts, depth + 1, out, conditions)?;
        return split(domain, ring, &rest, factor, opts, depth + 1, out, conditions);
    }
    let Some(basis) = domain.groebner(ring, &gens, opts, conditions)? else {
        return Ok(());
    };
    // Smallest elements first: they are the cheapest to factor.
    let mut order: Vec<usize> = (0..basis.len()).collect();
    order.sort_by_key(|&i| (domain.main_degree(ring, &basis[i]), basis[i].nterms()));
    for i in order {
        if let Some(parts) = domain.split_element(ring, &basis, i, factor, conditions)? {
            for next in parts {
                split(domain, ring, &next, factor, opts, depth + 1, out, conditions)?;
            }
            return Ok(());
        }
    }
    // No basis element factors; an elimination ideal still may (the
    // basis [w² − 9/7·z², y² − 1/7·z², x − y] has w² − 9·y² in it).
    if let Some(parts) = domain.split_further(ring, &basis, factor, opts)? {
        for next in parts {
            split(domain, ring, &next, factor, opts, depth + 1, out, conditions)?;
        }
        return Ok(());
    }
    out.push(basis);
    Ok(())
}

/// The variables that are not the leading variable of a linear element of
/// the reduced basis `basis` (the coordinates of V(basis) after the
/// linear elements are solved).
fn free_variables<Q: RationalField>(ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Vec<usize> {
    linear_split(ring, basis).1
}

/// The leading variables of the linear elements of a reduced basis, and
/// the free variables (led by none).
pub fn linear_split<Q: RationalField>(ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> (Vec<usize>, Vec<usize>) {
    let n = ring.nvars();
    let led: Vec<usize> = basis
        .iter()
        .filter(|g| ring.degree(g) == Some(1))
        .filter_map(|g| (0..n).find(|&i| ring.exp(g.terms()[0].0, i) > 0))
        .collect();
    let free = (0..n).filter(|i| !led.contains(i)).collect();
    (led, free)
}

/// The generators of one ideal (a basis, when reduced).
pub type Basis<Q> = Vec<P<Q>>;

/// The factors with their multiplicities.
pub type Factors<Q> = Vec<(P<Q>, u32)>;

/// Generators, or `None` for the unit ideal (over the domain).
pub type Gens<Q> = Result<Option<Basis<Q>>>;

/// The alternative generator sets of a split, if any.
pub type Splits<Q> = Result<Option<Vec<Basis<Q>>>>;

/// A polynomial over the rational field `Q`.
pub type P<Q> = Poly<<Q as Ring>::Elem>;

/// A split of a candidate whose reduced basis has two or more nonlinear
/// elements, none of which factors: for every set S of 2 to (m − 1) of its
/// m free variables, the elimination ideal I ∩ Q[S] is computed
/// ([`eliminate`]) and its elements factored; the first that splits as
/// f1^e1·…·fk^ek gives V(I) = ∪ V(I + fi) (each fi ∉ I, checked). `None`
/// when no elimination ideal splits (or the basis has at most one nonlinear
/// element, whose primality [`certify_prime`] decides directly).
///
/// Why it is needed: a reduced basis need not contain the reducible
/// elements of its ideal. At the box 1 × 1 × 2 the candidate
/// [w² − 9/7·z², y² − 1/7·z², x − y] contains w² − 9·y² = (w − 3y)(w + 3y)
/// (its elimination ideal onto {w, y}), so it is not prime.
pub(super) fn split_by_elimination<Q: RationalField>(
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
    opts: &Options,
) -> Result<Option<Vec<Basis<Q>>>> {
    let nonlinear = basis.iter().filter(|g| ring.degree(g).unwrap_or(0) > 1).count();
    if nonlinear < 2 {
        return Ok(None);
    }
    let free = free_variables(ring, basis);
    let n = ring.nvars();
    for size in 2..free.len() {
        for keep in subsets_of(&free, size) {
            let elim: Vec<&str> = (0..n).filter(|i| !keep.contains(i)).map(|i| ring.vars()[i].as_str()).collect();
            let ideal = eliminate(ring, basis, &elim, opts)?;
            let small = ideal.ring();
            // `eliminate` keeps the remaining variables in their order.
            let images: Vec<Poly<Q::Elem>> = keep.iter().map(|&i| ring.gen(i)).collect();
            for g in ideal.basis() {
                if small.degree(g).unwrap_or(0) < 2 {
                    continue;
                }
                let f = factor(small, g)?;
                let splits = f.factors.len() > 1 || f.factors.iter().any(|(_, e)| *e > 1);
                if !splits {
                    continue;
                }
                let mut parts = Vec::new();
                let mut proper = true;
                for (fi, _) in &f.factors {
                    let big = small.substitute(fi, ring, &images)?;
                    if normal_form(ring, &big, basis)?.is_zero() {
                        proper = false;
                        break;
                    }
                    let mut next = basis.to_vec();
                    next.push(big);
                    parts.push(next);
                }
                if proper {
                    return Ok(Some(parts));
                }
            }
        }
    }
    Ok(None)
}

/// The subsets of `items` of size `k`, in lexicographic order of positions.
fn subsets_of(items: &[usize], k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for (i, &first) in items.iter().enumerate() {
        for mut rest in subsets_of(&items[i + 1..], k - 1) {
            rest.insert(0, first);
            out.push(rest);
        }
    }
    out
}

/// Whether the ideal with reduced Gröbner basis `basis` over Q is proved
/// prime ([`certify_prime_over`] on [`Rationals`]).
pub fn certify_prime<Q: RationalField>(
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
) -> Result<bool> {
    certify_prime_over(&Rationals, ring, basis, factor)
}

/// Whether the ideal with reduced Gröbner basis `basis` over `domain` is
/// proved prime: the elements of degree 1 in the main variables eliminate
/// their leading variables (no other element involves them, the basis
/// being reduced), so the quotient is K[rest]/J with J generated by the
/// nonlinear elements; J = 0 is prime, and J = (f) is prime when f is
/// irreducible over the domain (by the domain's own test — over Q
/// [`certify_irreducible`]; over Q(a) a primitive quadric of rank ≥ 3 —
/// or by `factor`, over Q in all variables, so by Gauss's lemma over
/// Q(a)); several quadrics c_i·u_i² − f_i in distinct main variables u_i
/// by Kummer theory ([`certify_kummer`]); over Q two elements f and
/// c·u² − g, a double cover of the plane curve f = 0
/// ([`super::double_cover`]). Anything else is not certified (`false`
/// means "not proved").
pub fn certify_prime_over<Q: RationalField, D: CoefficientDomain<Q>>(
    domain: &D,
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
) -> Result<bool> {
    let nonlinear: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| domain.main_degree(ring, g) > 1).collect();
    match nonlinear.as_slice() {
        [] => Ok(true),
        [f] => {
            if let Some(decided) = domain.irreducible(ring, f, factor)? {
                return Ok(decided);
            }
            let fz = factor(ring, f)?;
            Ok(fz.irreducible && fz.factors.len() == 1 && fz.factors[0].1 == 1)
        }
        // Several quadrics c_i·u_i² − f_i (a box's genus-1 curve); over Q
        // also a double cover u² = g of an irreducible plane curve f = 0
        // (a right prism's curve on a quadric and a quartic).
        _ => domain.certify_several(ring, basis, factor),
    }
}

/// Whether `f` is proved irreducible over Q by elementary means: degree 1;
/// or f in one variable of degree ≤ 4, or homogeneous in two variables of
/// degree ≤ 4 whose dehomogenisation keeps the degree, decided by
/// [`irreducibility`]. `false` means "not proved", not "reducible".
pub fn certify_irreducible<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>) -> Result<bool> {
    let d = ring.degree(f).unwrap_or(0);
    if d == 0 {
        return Ok(false);
    }
    if d == 1 {
        return Ok(true);
    }
    if d > 4 {
        return Ok(false);
    }
    let Some((_, t, dense)) = dense_in_one(ring, f, d) else {
        return Ok(false);
    };
    let k = ring.coeff();
    // Homogeneous in (u, t) with deg_u = d: t ∤ f... unless t divides every
    // term, excluded since the term u^d occurs; the dehomogenised
    // polynomial must also keep a nonzero constant term (else t | f after
    // swapping roles, i.e. u | f).
    if t.is_some() && k.is_zero(&dense[0]) {
        return Ok(false);
    }
    Ok(matches!(irreducibility(k, &dense)?, Irreducibility::Irreducible))
}

/// `f`, of total degree `d`, as dense coefficients in one variable u (the
/// variable of f, or the first of two when f is homogeneous in them; the
/// other, t, set to 1) when f has degree d in u: `(u, t, coefficients)`;
/// `None` otherwise. The shape [`certify_irreducible`] and the splitting of
/// [`trial_factor`] decide by [`irreducibility`].
type DenseInOne<E> = (usize, Option<usize>, Vec<E>);

/// See [`DenseInOne`].
fn dense_in_one<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>, d: u64) -> Option<DenseInOne<Q::Elem>> {
    let vars: Vec<usize> = (0..ring.nvars()).filter(|&i| ring.degree_in(f, i).unwrap_or(0) > 0).collect();
    let homogeneous = f.terms().iter().all(|(m, _)| ring.exps(*m).iter().sum::<u32>() as u64 == d);
    let (u, t) = match vars.as_slice() {
        [u] => (*u, None),
        [u, t] if homogeneous => (*u, Some(*t)),
        _ => return None,
    };
    if ring.degree_in(f, u).unwrap_or(0) as u64 != d {
        return None;
    }
    let k = ring.coeff();
    let mut dense = vec![k.zero(); d as usize + 1];
    for (m, c) in f.terms() {
        let e = ring.exp(*m, u) as usize;
        dense[e] = k.add(&dense[e], c);
    }
    Some((u, t, dense))
}

/// A factorer by elementary means: the squarefree decomposition, each part
/// split further by trial division by the linear forms Σ cᵢ·xᵢ with
/// cᵢ ∈ {−1, 0, 1}. `irreducible` is set when every factor is certified by
/// [`certify_irreducible`]. Sound for splitting; incomplete (a product of
/// two irreducible quadratics stays unsplit).
pub fn trial_factor<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Result<Factorization<Q::Elem>> {
    let sq = squarefree(ring, p)?;
    let forms = linear_forms(ring);
    let mut factors: Vec<(Poly<Q::Elem>, u32)> = Vec::new();
    for (f, e) in &sq.factors {
        let mut rest = f.clone();
        for l in &forms {
            if ring.degree(&rest).unwrap_or(0) <= 1 {
                break;
            }
            while ring.degree(&rest).unwrap_or(0) > 1 {
                match ring.exact_div(&rest, l) {
                    Some(q) => {
                        factors.push((l.clone(), *e));
                        rest = q;
                    }
                    None => break,
                }
            }
        }
        if !ring.is_constant(&rest) {
            let mut stack = vec![rest];
            while let Some(f) = stack.pop() {
                match split_small(ring, &f)? {
                    Some((g, h)) => {
                        stack.push(g);
                        stack.push(h);
                    }
                    None => factors.push((f, *e)),
                }
            }
        }
    }
    // Normalise: primitive, positive leading coefficient; content fixed by
    // the product.
    let k = ring.coeff();
    let mut normal: Vec<(Poly<Q::Elem>, u32)> = Vec::new();
    for (f, e) in factors {
        let mut g = ring.primitive_part(&f);
        if k.sign(&ring.leading_coeff(&g)) == std::cmp::Ordering::Less {
            g = ring.neg(&g);
        }
        match normal.iter_mut().find(|(h, _)| *h == g) {
            Some((_, m)) => *m += e,
            None => normal.push((g, e)),
        }
    }
    normal.sort_by_cached_key(|(f, e)| (*e, ring.fmt_elem(f)));
    let mut prod = ring.one();
    for (f, e) in &normal {
        prod = ring.mul(&prod, &ring.pow(f, *e as u64));
    }
    let content = k.div(&ring.leading_coeff(p), &ring.leading_coeff(&prod))?;
    let mut irreducible = true;
    for (f, _) in &normal {
        irreducible &= certify_irreducible(ring, f)?;
    }
    let out = Factorization { content, factors: normal, irreducible };
    if out.expand(ring) != *p {
        return Err(Error::NotDivisible);
    }
    Ok(out)
}

/// A split f = g·h, if any.
type Split<E> = Option<(Poly<E>, Poly<E>)>;

/// A proper factorisation g·h of `f` when f is in one variable, or
/// homogeneous in two, of degree 2 to 4 (found by [`irreducibility`] on
/// the dehomogenisation and homogenised back); `None` otherwise.
fn split_small<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>) -> Result<Split<Q::Elem>> {
    let d = ring.degree(f).unwrap_or(0);
    if !(2..=4).contains(&d) {
        return Ok(None);
    }
    let Some((u, t, dense)) = dense_in_one(ring, f, d) else {
        return Ok(None);
    };
    let k = ring.coeff();
    let Irreducibility::Factor(g) = irreducibility(k, &dense)? else {
        return Ok(None);
    };
    // Homogenise g (degree dg in u) with t.
    let dg = g.len() - 1;
    let mut terms = Vec::new();
    for (i, c) in g.iter().enumerate() {
        if k.is_zero(c) {
            continue;
        }
        let mut e = vec![0u32; ring.nvars()];
        e[u] = i as u32;
        if let Some(t) = t {
            e[t] = (dg - i) as u32;
        }
        terms.push((e, c.clone()));
    }
    let gp = ring.from_terms(terms)?;
    Ok(ring.exact_div(f, &gp).map(|h| (gp, h)))
}

/// The linear forms Σ cᵢ·xᵢ, cᵢ ∈ {−1, 0, 1}, first nonzero cᵢ = 1, fewest
/// terms first.
pub fn linear_forms<Q: RationalField>(ring: &PolyRing<Q>) -> Vec<Poly<Q::Elem>> {
    let n = ring.nvars();
    let mut out = Vec::new();
    for code in 1..3usize.pow(n as u32) {
        let mut c = code;
        let coeffs: Vec<i64> = (0..n)
            .map(|_| {
                let d = (c % 3) as i64 - 1;
                c /= 3;
                d
            })
            .collect();
        if coeffs.iter().find(|&&d| d != 0) != Some(&1) {
            continue;
        }
        let form = coeffs
            .iter()
            .enumerate()
            .fold(Poly::zero(), |acc, (i, &d)| ring.add(&acc, &ring.scale(&ring.gen(i), &ring.coeff().from_i64(d))));
        out.push(form);
    }
    out.sort_by_key(|p| p.nterms());
    out
}

// ---------------------------------------------------------------------------
// Over the function field Q(a): the last variables of the ring are
// parameters.
// ---------------------------------------------------------------------------

/// The parameters of a decomposition over a function field (issue #12 §1):
/// a ring Q[x0, …, x(nx−1), a0, …] with the block order
/// [`crate::poly::Order::Block`] `{ first: nx }` (x ≫ a) stands for
/// Q(a)[x]. A Gröbner basis G of an ideal I of Q[x, a] in that order is a
/// Gröbner basis of the extended ideal I·Q(a)[x] (the leading coefficients,
/// in Q[a], are units there), and at every point a₀ where no leading
/// coefficient of G vanishes, G(a₀) is a Gröbner basis of I(a₀)
/// (Gianni–Kalkbrener). Every polynomial of Q[a] met on the way (a leading
/// coefficient, a content dropped as a unit, a witness of the unit ideal,
/// the content of a nonzero remainder) is collected as a *condition*: off
/// their zero sets the decomposition specialises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Params {
    /// The number of main variables (the first ones of the ring).
    pub nx: usize,
}

/// A polynomial over Q[a] by its x-monomials: (x-exponents, coefficient).
pub type XCoefficients<E> = Vec<(Vec<u32>, Poly<E>)>;

/// The terms of one x-monomial: (x-exponents, [(exponents, coefficient)]).
type Grouped<E> = (Vec<u32>, Vec<(Vec<u32>, E)>);

/// Two polynomials (a primitive part and its content).
pub type PolyPair<E> = (Poly<E>, Poly<E>);

/// A square matrix of polynomials, by rows (a Gram matrix over Q[a]).
pub type PolyMatrix<E> = Vec<Vec<Poly<E>>>;

/// The x-exponents of a monomial.
fn x_exps<Q: RationalField>(ring: &PolyRing<Q>, m: crate::poly::Mono, nx: usize) -> Vec<u32> {
    (0..nx).map(|i| ring.exp(m, i)).collect()
}

impl Params {
    /// Whether `p` is free of the main variables (an element of Q[a]).
    pub fn is_param_only<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> bool {
        p.terms().iter().all(|(m, _)| (0..self.nx).all(|i| ring.exp(*m, i) == 0))
    }
    /// The total degree of `p` in the main variables.
    pub fn x_degree<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> u32 {
        p.terms().iter().map(|(m, _)| (0..self.nx).map(|i| ring.exp(*m, i)).sum::<u32>()).max().unwrap_or(0)
    }
    /// `p` as a polynomial over Q[a]: (x-exponents, coefficient in Q[a]) in
    /// descending order of the x-monomials (the ring's order: x first).
    pub fn x_coefficients<Q: RationalField>(
        &self,
        ring: &PolyRing<Q>,
        p: &Poly<Q::Elem>,
    ) -> Result<XCoefficients<Q::Elem>> {
        let mut out: Vec<Grouped<Q::Elem>> = Vec::new();
        for (m, c) in p.terms() {
            let mut e = ring.exps(*m);
            let x: Vec<u32> = e[..self.nx].to_vec();
            for v in e.iter_mut().take(self.nx) {
                *v = 0;
            }
            match out.last_mut() {
                Some((lx, terms)) if *lx == x => terms.push((e, c.clone())),
                _ => out.push((x, vec![(e, c.clone())])),
            }
        }
        out.into_iter().map(|(x, t)| Ok((x, ring.from_terms(t)?))).collect()
    }
    /// The leading coefficient over Q(a): the coefficient in Q[a] of the
    /// leading x-monomial (zero for p = 0).
    pub fn leading_coefficient<Q: RationalField>(
        &self,
        ring: &PolyRing<Q>,
        p: &Poly<Q::Elem>,
    ) -> Result<Poly<Q::Elem>> {
        Ok(self.x_coefficients(ring, p)?.into_iter().next().map(|(_, c)| c).unwrap_or_else(Poly::zero))
    }
    /// The content over Q[a]: the gcd of the coefficients (primitive,
    /// positive leading coefficient); zero for p = 0.
    pub fn content<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Result<Poly<Q::Elem>> {
        let cs: Vec<Poly<Q::Elem>> = self.x_coefficients(ring, p)?.into_iter().map(|(_, c)| c).collect();
        Ok(gcd_list(ring, &cs))
    }
    /// The primitive part over Q[a] (p divided by its content over Q[a],
    /// then by its rational content, positive leading coefficient), and
    /// the content dropped.
    pub fn primitive<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Result<PolyPair<Q::Elem>> {
        if p.is_zero() {
            return Ok((Poly::zero(), ring.one()));
        }
        let c = self.content(ring, p)?;
        let q = if ring.is_constant(&c) { p.clone() } else { ring.exact_div(p, &c).ok_or(Error::NotDivisible)? };
        Ok((ring.primitive_part(&q), c))
    }
    /// The normal form of `f` modulo `basis` over Q(a), up to a factor in
    /// Q[a] \ {0}: pseudo-reduction (f ← lc(b)·f − c·m·b whenever the
    /// x-monomial of a term of f is divisible by the leading x-monomial of
    /// b), with the content over Q[a] removed at each step. Zero exactly
    /// when f lies in the ideal of `basis` over Q(a), when `basis` is a
    /// Gröbner basis there.
    pub fn normal_form<Q: RationalField>(
        &self,
        ring: &PolyRing<Q>,
        f: &Poly<Q::Elem>,
        basis: &[Poly<Q::Elem>],
    ) -> Result<Poly<Q::Elem>> {
        let heads: Vec<(Vec<u32>, Poly<Q::Elem>)> = basis
            .iter()
            .map(|b| {
                let lc = self.leading_coefficient(ring, b)?;
                Ok((x_exps(ring, b.terms()[0].0, self.nx), lc))
            })
            .collect::<Result<_>>()?;
        let mut f = f.clone();
        let mut rem = Poly::zero();
        while !f.is_zero() {
            let (lx, lc) = self.x_coefficients(ring, &f)?.into_iter().next().expect("nonzero");
            let div = heads.iter().position(|(h, _)| h.iter().zip(&lx).all(|(a, b)| a <= b));
            match div {
                Some(j) => {
                    let (h, hc) = &heads[j];
                    let mut e = vec![0u32; ring.nvars()];
                    for i in 0..self.nx {
                        e[i] = lx[i] - h[i];
                    }
                    let m = ring.from_terms(vec![(e, ring.coeff().one())])?;
                    let sub = ring.mul(&ring.mul(&lc, &m), &basis[j]);
                    f = ring.sub(&ring.mul(hc, &f), &sub);
                    rem = ring.mul(hc, &rem);
                }
                None => {
                    let mut e = vec![0u32; ring.nvars()];
                    e[..self.nx].copy_from_slice(&lx);
                    let m = ring.from_terms(vec![(e, ring.coeff().one())])?;
                    let t = ring.mul(&lc, &m);
                    rem = ring.add(&rem, &t);
                    f = ring.sub(&f, &t);
                }
            }
            // Keep the sizes down: divide both by their common content.
            let both = ring.add(&f, &rem);
            if !both.is_zero() {
                let c = self.content(ring, &both)?;
                if !ring.is_constant(&c) {
                    f = ring.exact_div(&f, &c).ok_or(Error::NotDivisible)?;
                    rem = ring.exact_div(&rem, &c).ok_or(Error::NotDivisible)?;
                }
            }
        }
        Ok(if rem.is_zero() { rem } else { ring.primitive_part(&rem) })
    }
    /// The Gram matrix (times 2, so entries in Q[a]) of `g` when it is a
    /// quadratic form in the main variables; `None` otherwise.
    pub fn gram<Q: RationalField>(&self, ring: &PolyRing<Q>, g: &Poly<Q::Elem>) -> Result<Option<PolyMatrix<Q::Elem>>> {
        let n = self.nx;
        let mut m: Vec<Vec<Poly<Q::Elem>>> = vec![vec![Poly::zero(); n]; n];
        for (x, c) in self.x_coefficients(ring, g)? {
            let vars: Vec<usize> = (0..n).flat_map(|i| std::iter::repeat_n(i, x[i] as usize)).collect();
            match vars.as_slice() {
                [i, j] if i == j => m[*i][*i] = ring.add(&m[*i][*i], &ring.mul(&ring.int(2), &c)),
                [i, j] => {
                    m[*i][*j] = ring.add(&m[*i][*j], &c);
                    m[*j][*i] = ring.add(&m[*j][*i], &c);
                }
                _ => return Ok(None),
            }
        }
        Ok(Some(m))
    }
    /// Whether `g` is a quadratic form in the main variables of rank ≥ 3
    /// over Q(a) (a nonzero 3 × 3 minor of its Gram matrix): then it is
    /// irreducible, even over the algebraic closure (a product of two
    /// linear forms has rank ≤ 2).
    pub fn quadric_rank_at_least_3<Q: RationalField>(&self, ring: &PolyRing<Q>, g: &Poly<Q::Elem>) -> Result<bool> {
        let Some(m) = self.gram(ring, g)? else {
            return Ok(false);
        };
        let n = self.nx;
        let triples: Vec<[usize; 3]> =
            (0..n).flat_map(|i| (i + 1..n).flat_map(move |j| (j + 1..n).map(move |k| [i, j, k]))).collect();
        let e = |r: usize, c: usize| &m[r][c];
        for rs in &triples {
            for cs in &triples {
                let t = |a: usize, b: usize, c: usize| {
                    ring.mul(e(rs[0], cs[a]), &ring.mul(e(rs[1], cs[b]), e(rs[2], cs[c])))
                };
                let plus = ring.add(&ring.add(&t(0, 1, 2), &t(1, 2, 0)), &t(2, 0, 1));
                let minus = ring.add(&ring.add(&t(2, 1, 0), &t(0, 2, 1)), &t(1, 0, 2));
                if !ring.sub(&plus, &minus).is_zero() {
                    return Ok(true);
                }
            }
        }
        Ok(false)
    }
    /// The dimension over Q(a) of the ideal with Gröbner basis `basis`
    /// (over Q(a)): the largest set of main variables no leading
    /// x-monomial is made of alone.
    pub fn dimension<Q: RationalField>(&self, ring: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> usize {
        let sup: Vec<u64> = basis
            .iter()
            .map(|g| (0..self.nx).filter(|&i| ring.exp(g.terms()[0].0, i) > 0).fold(0u64, |s, i| s | 1 << i))
            .collect();
        (0u64..1 << self.nx)
            .filter(|set| sup.iter().all(|s| s & !set != 0))
            .map(|s| s.count_ones() as usize)
            .max()
            .unwrap_or(0)
    }
}

/// The function field Q(a) as the coefficient domain (see [`Params`]):
/// Gröbner bases by the block order, each element pseudo-reduced and
/// primitive over Q[a]; every polynomial of Q[a] met is a condition.
impl<Q: RationalField> CoefficientDomain<Q> for Params {
    fn main_vars(&self, _ring: &PolyRing<Q>) -> usize {
        self.nx
    }
    fn main_degree(&self, ring: &PolyRing<Q>, p: &P<Q>) -> u64 {
        u64::from(self.x_degree(ring, p))
    }
    fn make_primitive(&self, ring: &PolyRing<Q>, p: &P<Q>, conditions: &mut Basis<Q>) -> Result<P<Q>> {
        let (q, c) = self.primitive(ring, p)?;
        conditions.push(c);
        Ok(q)
    }
    fn prepare(&self, ring: &PolyRing<Q>, gens: &[P<Q>], conditions: &mut Basis<Q>) -> Gens<Q> {
        let mut out: Basis<Q> = Vec::new();
        for g in gens.iter().filter(|g| !g.is_zero()) {
            if self.is_param_only(ring, g) {
                // A unit over Q(a): the set is empty off its zeros.
                conditions.push(g.clone());
                return Ok(None);
            }
            let (p, c) = self.primitive(ring, g)?;
            conditions.push(c);
            if !out.contains(&p) {
                out.push(p);
            }
        }
        Ok(Some(out))
    }
    /// The reduced Gröbner basis over Q(a) (see [`Params`]): the block
    /// basis of Q[x, a], its elements with minimal leading x-monomials,
    /// each pseudo-reduced by the others and made primitive over Q[a]
    /// (integer coefficients, positive leading coefficient), sorted by
    /// leading monomial descending. The leading coefficients of the result
    /// are pushed to `conditions`; for the unit ideal over Q(a), the
    /// shortest element of I ∩ Q[a] (the ideal may be proper where it
    /// vanishes).
    fn groebner(&self, ring: &PolyRing<Q>, gens: &[P<Q>], opts: &Options, conditions: &mut Basis<Q>) -> Gens<Q> {
        let g = groebner_with(ring, gens, opts)?;
        if let Some(h) = g.iter().filter(|p| self.is_param_only(ring, p)).min_by_key(|p| p.nterms()) {
            conditions.push(h.clone());
            return Ok(None);
        }
        let nx = self.nx;
        let lx: Vec<Vec<u32>> = g.iter().map(|p| x_exps(ring, p.terms()[0].0, nx)).collect();
        let divides = |a: &[u32], b: &[u32]| a.iter().zip(b).all(|(u, v)| u <= v);
        let mut minimal: Basis<Q> = Vec::new();
        for i in 0..g.len() {
            let dominated = (0..g.len()).any(|j| j != i && divides(&lx[j], &lx[i]) && (lx[j] != lx[i] || j < i));
            if !dominated {
                minimal.push(g[i].clone());
            }
        }
        let mut out = Vec::new();
        for i in 0..minimal.len() {
            let others: Basis<Q> =
                minimal.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, p)| p.clone()).collect();
            let r = self.normal_form(ring, &minimal[i], &others)?;
            let (p, _) = self.primitive(ring, &r)?;
            conditions.push(self.leading_coefficient(ring, &p)?);
            out.push(p);
        }
        out.sort_by(|a, b| ring.cmp_mono(b.terms()[0].0, a.terms()[0].0));
        Ok(Some(out))
    }
    fn reduce(&self, ring: &PolyRing<Q>, f: &P<Q>, basis: &[P<Q>]) -> Result<P<Q>> {
        self.normal_form(ring, f, basis)
    }
    fn note_remainder(&self, ring: &PolyRing<Q>, r: &P<Q>, conditions: &mut Basis<Q>) -> Result<()> {
        conditions.push(self.content(ring, r)?);
        Ok(())
    }
    fn main_factors(&self, ring: &PolyRing<Q>, f: Factorization<Q::Elem>, conditions: &mut Basis<Q>) -> Factors<Q> {
        let mut out = Vec::new();
        for (g, e) in f.factors {
            if self.is_param_only(ring, &g) {
                conditions.push(g);
            } else {
                out.push((g, e));
            }
        }
        out
    }
    fn dimension_of(&self, ring: &PolyRing<Q>, basis: &[P<Q>], _opts: &Options) -> Result<usize> {
        Ok(self.dimension(ring, basis))
    }
    /// A content over Q[a] makes `f` reducible over Q[a] (not proved
    /// prime); a quadratic form of rank ≥ 3 is irreducible.
    fn irreducible(&self, ring: &PolyRing<Q>, f: &P<Q>, _factor: Factorer<'_, Q>) -> Result<Option<bool>> {
        if !ring.is_constant(&self.content(ring, f)?) {
            return Ok(Some(false));
        }
        Ok(self.quadric_rank_at_least_3(ring, f)?.then_some(true))
    }
}

/// Whether the reduced basis over Q(a) is proved prime by Kummer theory
/// over K = Q(a): besides elements of degree 1 in the main variables, its
/// k ≥ 2 elements are c_i·u_i² − f_i with c_i ∈ Q[a], distinct main
/// variables u_i, and f_i ≠ 0 free of every u_j (the leading x-monomial of
/// element i is u_i²). Then K[rest][u]/(…) is a free K[rest]-module (basis
/// the u^e, e ∈ {0, 1}^k), so a domain iff K(rest)(√(f_i/c_i)) has degree
/// 2^k, iff no product of a nonempty subset of the f_i/c_i is a square in
/// K(rest); it is not when the product of the f_i·c_i has an irreducible
/// factor (with main variables or not) of odd multiplicity, or a rational
/// content that is not a square (checked by `factor`, over Q in all
/// variables: Q[rest, a] is a UFD). `false` means "not proved".
pub fn certify_kummer<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    basis: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
) -> Result<bool> {
    // ∏ f_i/c_i is a square in K(rest) iff ∏ f_i·c_i is (times the squares
    // c_i²): in the UFD Q[rest, a], iff every irreducible factor has an
    // even exponent and the rational content is a square.
    let may_be_square = |prod: &Poly<Q::Elem>| -> Result<bool> {
        let fz = factor(ring, prod)?;
        let odd = fz.factors.iter().any(|(_, e)| e % 2 == 1);
        Ok(!odd && rational_square(ring.coeff(), &fz.content))
    };
    kummer_with(ring, params, basis, &may_be_square)
}

/// The Kummer test of [`certify_kummer`] with the square test over the
/// domain given: `may_be_square(∏ f_i·c_i)` is `false` only when that
/// product is proved not a square in K(rest) (K = Q(a) for
/// [`certify_kummer`], a number field for
/// [`super::quadratic::Quadratic`]).
pub fn kummer_with<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    basis: &[Poly<Q::Elem>],
    may_be_square: &dyn Fn(&Poly<Q::Elem>) -> Result<bool>,
) -> Result<bool> {
    let nx = params.nx;
    let mut us = Vec::new();
    let mut fs = Vec::new();
    let mut cs = Vec::new();
    for g in basis.iter().filter(|g| params.x_degree(ring, g) > 1) {
        let lx = x_exps(ring, g.terms()[0].0, nx);
        let Some(u) = (0..nx).find(|&i| lx[i] == 2) else {
            return Ok(false);
        };
        if lx.iter().sum::<u32>() != 2 || us.contains(&u) {
            return Ok(false);
        }
        // f = c·u² − g: the terms of g without u, negated.
        let mut rest = Vec::new();
        for (m, c) in g.terms() {
            let e = ring.exps(*m);
            match e[u] {
                0 => rest.push((e, ring.coeff().neg(c))),
                2 if (0..nx).all(|i| i == u || e[i] == 0) => {}
                _ => return Ok(false),
            }
        }
        let f = ring.from_terms(rest)?;
        if f.is_zero() {
            return Ok(false);
        }
        // c: the coefficient of u² (in Q[a]).
        let c = ring.exact_div(&ring.sub(g, &ring.neg(&f)), &ring.pow(&ring.gen(u), 2)).ok_or(Error::NotDivisible)?;
        us.push(u);
        fs.push(f);
        cs.push(c);
    }
    if fs.len() < 2 || fs.len() > 4 {
        return Ok(false);
    }
    for f in &fs {
        if us.iter().any(|&u| ring.degree_in(f, u).unwrap_or(0) > 0) {
            return Ok(false);
        }
    }
    for mask in 1u32..(1 << fs.len()) {
        let mut prod = ring.one();
        for (i, (f, c)) in fs.iter().zip(&cs).enumerate() {
            if mask & (1 << i) != 0 {
                prod = ring.mul(&prod, &ring.mul(f, c));
            }
        }
        if may_be_square(&prod)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Whether a rational is the square of a rational: t² − c has a rational
/// root (on the backend's own arithmetic).
pub(crate) fn rational_square<Q: RationalField>(k: &Q, c: &Q::Elem) -> bool {
    k.is_zero(c) || !crate::field::dense::rational_roots(k, &[k.neg(c), k.zero(), k.one()]).is_empty()
}
