//! Gröbner bases of polynomial ideals over a field, and what they decide.
//!
//! The object is an ideal `I = (f1, …, fs)` of `F[x0, …, x(n-1)]` with the
//! ring's monomial order. Canonical form: the **reduced Gröbner basis** —
//! every element monic, no term of any element divisible by the leading
//! monomial of another, sorted by leading monomial **descending** in the
//! ring's order (the same convention as the terms of a [`Poly`]). The reduced
//! basis is unique for the ideal and the order, so two bases compare with
//! `==` and print to the same bytes whatever the strategy that found them.
//!
//! Procedures: [`groebner`], the entry point, which picks the algorithm
//! ([`Algorithm`], in [`route`]): over Q ([`QMal`](crate::field::QMal),
//! [`QNum`](crate::field::QNum)) in grevlex and lex F4 modulo primes with
//! the lifted basis proved over Q ([`f4`]), elsewhere — block orders,
//! number fields, function fields, Z/p — and as a fallback Buchberger's
//! algorithm with the Gebauer–Möller
//! criteria and the sugar strategy ([`buchberger`]). Both give the same
//! reduced basis. Then [`normal_form`], [`s_polynomial`], the checks [`is_groebner`] and
//! [`is_reduced`]; ideal membership, radical membership, elimination and
//! dimension live in [`ideal`]; the saturation by a variable (Bayer) in
//! [`saturate`]; the Hilbert series, dimension and degree of a homogeneous
//! ideal in [`hilbert`]; the benchmark systems cyclic-n and
//! katsura-n in [`systems`]. Every computation takes a [`Budget`] so that
//! a hopeless input returns [`Error::BudgetExceeded`] instead of running for
//! hours.

pub mod buchberger;
pub mod decompose;
pub mod double_cover;
pub mod f4;
pub mod hilbert;
pub mod ideal;
pub mod quadratic;
pub mod route;
pub mod saturate;
pub mod systems;

pub use buchberger::{buchberger, buchberger_with};
pub use f4::{groebner_f4, groebner_f4_with};
pub use ideal::{eliminate, radical_contains, Ideal};
pub use route::{groebner, groebner_with};

use super::budget::Limits;
pub(crate) use super::budget::Meter;
use super::mono::{Layout, Mono};
use super::ring::{Poly, PolyRing};
use crate::error::{Error, Result};
use crate::field::{Field, Ring};
use std::cmp::Ordering;
use std::time::Duration;

/// Limits on a Gröbner computation. `None` means unlimited; the default is
/// unlimited in every resource.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Budget {
    /// Most critical pairs to reduce (pairs discarded by a criterion do not
    /// count).
    pub max_pairs: Option<u64>,
    /// Most polynomials in the basis under construction.
    pub max_basis: Option<u64>,
    /// Most terms of any intermediate polynomial.
    pub max_terms: Option<u64>,
    /// Most wall-clock time from the start of the computation.
    pub time_limit: Option<Duration>,
}

impl Budget {
    /// No limits at all.
    pub fn unlimited() -> Budget {
        Budget::default()
    }
    /// This budget with at most `n` critical pairs reduced.
    pub fn with_max_pairs(self, n: u64) -> Budget {
        Budget { max_pairs: Some(n), ..self }
    }
    /// This budget with at most `n` polynomials in the basis.
    pub fn with_max_basis(self, n: u64) -> Budget {
        Budget { max_basis: Some(n), ..self }
    }
    /// This budget with at most `n` terms in any intermediate polynomial.
    pub fn with_max_terms(self, n: u64) -> Budget {
        Budget { max_terms: Some(n), ..self }
    }
    /// This budget with a wall-clock limit.
    pub fn with_time_limit(self, d: Duration) -> Budget {
        Budget { time_limit: Some(d), ..self }
    }
}

impl From<&Budget> for Limits {
    fn from(b: &Budget) -> Limits {
        Limits { time: b.time_limit, terms: b.max_terms, pairs: b.max_pairs, basis: b.max_basis, ..Limits::default() }
    }
}

/// How the next critical pair is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Selection {
    /// The sugar strategy (Giovini, Mora, Niesi, Robbiano, Traverso 1991):
    /// smallest sugar degree first, ties by the smaller lcm. The default.
    #[default]
    Sugar,
    /// The normal strategy: smallest lcm in the monomial order first.
    Normal,
}

/// Which algorithm [`groebner_with`] runs. Every choice gives the same
/// reduced basis (it is unique); they differ in speed and in the fields
/// they accept.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// F4 where its proof holds (coefficients in Q: [`f4`]) and it pays
    /// (grevlex and lex; block orders run Buchberger, measured faster
    /// there: [`route`]), Buchberger otherwise, and Buchberger again when
    /// F4 cannot finish (exponents too large for the homogenized ring, a
    /// pair or basis budget, no verified lift). The default.
    #[default]
    Auto,
    /// F4 only: over a field other than Q an
    /// [`Error::Unsupported`](crate::error::Error::Unsupported), and its
    /// own errors as they come.
    F4,
    /// Buchberger's algorithm only ([`buchberger`]), over any field.
    Buchberger,
}

/// Options of a Gröbner computation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// The algorithm.
    pub algorithm: Algorithm,
    /// Pair selection strategy (Buchberger's).
    pub selection: Selection,
    /// Whether to discard pairs by the Gebauer–Möller criteria (product,
    /// chain: B_k, M and F). Turning them off gives plain Buchberger, a
    /// slow reference for differential tests.
    pub criteria: bool,
    /// Resource limits.
    pub budget: Budget,
}

impl Default for Options {
    fn default() -> Self {
        Options { algorithm: Algorithm::Auto, selection: Selection::Sugar, criteria: true, budget: Budget::unlimited() }
    }
}

impl Options {
    /// The default options with the given budget.
    pub fn with_budget(budget: Budget) -> Options {
        Options { budget, ..Options::default() }
    }
    /// These options with the given algorithm.
    pub fn with_algorithm(self, algorithm: Algorithm) -> Options {
        Options { algorithm, ..self }
    }
}

/// Least common multiple of two monomials.
pub(crate) fn mono_lcm(lay: &Layout, a: Mono, b: Mono) -> Mono {
    let e: Vec<u32> = (0..lay.n).map(|i| lay.exp(a, i).max(lay.exp(b, i))).collect();
    lay.pack(&e)
}

/// Whether two monomials share no variable.
pub(crate) fn coprime(lay: &Layout, a: Mono, b: Mono) -> bool {
    (0..lay.n).all(|i| lay.exp(a, i) == 0 || lay.exp(b, i) == 0)
}

/// A basis polynomial prepared for reduction: monic, with its leading
/// monomial, total degree of the leading monomial and largest exponent of
/// each variable (for the overflow check of `t * g`).
#[derive(Clone, Debug)]
pub(crate) struct Reducer<E> {
    pub poly: Poly<E>,
    pub lm: Mono,
    pub lm_deg: u64,
    pub max_exp: Vec<u32>,
    pub sugar: u64,
}

impl<E: Clone> Reducer<E> {
    /// Prepare a monic nonzero polynomial with the given sugar.
    pub(crate) fn new<R: Ring<Elem = E>>(ring: &PolyRing<R>, poly: Poly<E>, sugar: u64) -> Reducer<E> {
        let lay = ring.layout();
        let lm = poly.terms[0].0;
        let max_exp = (0..lay.n).map(|i| ring.degree_in(&poly, i).unwrap_or(0)).collect();
        Reducer { lm, lm_deg: lay.degree(lm), max_exp, poly, sugar }
    }
}

/// `p` divided by its leading coefficient; zero stays zero.
pub(crate) fn monic<F: Field>(ring: &PolyRing<F>, p: &Poly<F::Elem>) -> Poly<F::Elem> {
    match p.terms.first() {
        None => Poly::zero(),
        Some((_, c)) if ring.coeff().is_one(c) => p.clone(),
        Some((_, c)) => {
            let inv = ring.coeff().inv(c).expect("leading coefficient of a canonical polynomial is nonzero");
            ring.scale(p, &inv)
        }
    }
}

/// Check that `t * g` cannot overflow an exponent field.
pub(crate) fn check_shift<R: Ring>(ring: &PolyRing<R>, t: Mono, g: &Reducer<R::Elem>) -> Result<()> {
    let lay = ring.layout();
    for (i, &m) in g.max_exp.iter().enumerate() {
        let d = lay.exp(t, i) as u64 + m as u64;
        if d > lay.max_exp() {
            return Err(Error::ExponentOverflow { var: ring.vars()[i].clone(), degree: d, max: lay.max_exp() });
        }
    }
    Ok(())
}

/// `a - c * t * b` for descending term lists `a`, `b`, a monomial `t` and a
/// coefficient `c`. Multiplying by a monomial keeps the order (monomial
/// orders are multiplicative), so this is one merge.
pub(crate) fn sub_shifted<R: Ring>(
    ring: &PolyRing<R>,
    a: &[(Mono, R::Elem)],
    c: &R::Elem,
    t: Mono,
    b: &[(Mono, R::Elem)],
) -> Vec<(Mono, R::Elem)> {
    let k = ring.coeff();
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let mb = Mono(b[j].0 .0 + t.0);
        match ring.cmp_mono(a[i].0, mb) {
            Ordering::Greater => {
                out.push(a[i].clone());
                i += 1;
            }
            Ordering::Less => {
                out.push((mb, k.neg(&k.mul(c, &b[j].1))));
                j += 1;
            }
            Ordering::Equal => {
                let mut v = a[i].1.clone();
                let p = k.mul(c, &b[j].1);
                v = k.sub(&v, &p);
                if !k.is_zero(&v) {
                    out.push((mb, v));
                }
                i += 1;
                j += 1;
            }
        }
    }
    out.extend(a[i..].iter().cloned());
    for (m, bc) in &b[j..] {
        out.push((Mono(m.0 + t.0), k.neg(&k.mul(c, bc))));
    }
    out
}

/// Reduce `f` by `reducers` (monic). With `full`, every term is reduced
/// (the normal form); otherwise only the leading term, until it is not
/// divisible by any leading monomial. `sugar` is raised to the sugar of
/// every multiple subtracted.
pub(crate) fn reduce<F: Field>(
    ring: &PolyRing<F>,
    f: Vec<(Mono, F::Elem)>,
    reducers: &[&Reducer<F::Elem>],
    full: bool,
    sugar: &mut u64,
    meter: &Meter,
) -> Result<Poly<F::Elem>> {
    let lay = ring.layout();
    let mut p = f;
    let mut start = 0;
    let mut rem: Vec<(Mono, F::Elem)> = Vec::new();
    while start < p.len() {
        let m = p[start].0;
        let deg = lay.degree(m);
        let g = reducers.iter().find(|g| g.lm_deg <= deg && lay.divides(g.lm, m));
        match g {
            Some(g) => {
                let t = lay.quotient(m, g.lm);
                check_shift(ring, t, g)?;
                *sugar = (*sugar).max(lay.degree(t) + g.sugar);
                let c = p[start].1.clone();
                p = sub_shifted(ring, &p[start + 1..], &c, t, &g.poly.terms[1..]);
                start = 0;
                meter.terms(p.len() + rem.len())?;
                // The clock at every step: one step on grown coefficients
                // (lex) can take seconds, and a clock reading costs nothing
                // beside it.
                meter.time()?;
            }
            None if full => {
                rem.push(p[start].clone());
                start += 1;
            }
            None => {
                rem.extend(p.drain(start..));
                break;
            }
        }
    }
    Ok(Poly { terms: rem })
}

/// The normal form of `f` modulo `basis`: the remainder of full reduction,
/// no term of which is divisible by a leading monomial of `basis`. When
/// `basis` is a Gröbner basis this is the unique representative of
/// `f + I`, zero exactly when `f ∈ I`. Zero elements of `basis` are
/// ignored. Errors only on exponent overflow.
pub fn normal_form<F: Field>(ring: &PolyRing<F>, f: &Poly<F::Elem>, basis: &[Poly<F::Elem>]) -> Result<Poly<F::Elem>> {
    let reducers: Vec<Reducer<F::Elem>> =
        basis.iter().filter(|g| !g.is_zero()).map(|g| Reducer::new(ring, monic(ring, g), 0)).collect();
    let refs: Vec<&Reducer<F::Elem>> = reducers.iter().collect();
    let mut sugar = 0;
    reduce(ring, f.terms.clone(), &refs, true, &mut sugar, &Meter::new(&Budget::unlimited()))
}

/// The S-polynomial `lcm/lt(f) * f - lcm/lt(g) * g` of two nonzero
/// polynomials, with `lcm` the lcm of their leading monomials; zero when
/// either is zero. Errors only on exponent overflow.
pub fn s_polynomial<F: Field>(ring: &PolyRing<F>, f: &Poly<F::Elem>, g: &Poly<F::Elem>) -> Result<Poly<F::Elem>> {
    if f.is_zero() || g.is_zero() {
        return Ok(Poly::zero());
    }
    let (rf, rg) = (Reducer::new(ring, monic(ring, f), 0), Reducer::new(ring, monic(ring, g), 0));
    Ok(Poly { terms: spoly_terms(ring, &rf, &rg)? })
}

/// Terms of the S-polynomial of two monic reducers.
pub(crate) fn spoly_terms<F: Field>(
    ring: &PolyRing<F>,
    f: &Reducer<F::Elem>,
    g: &Reducer<F::Elem>,
) -> Result<Vec<(Mono, F::Elem)>> {
    let lay = ring.layout();
    let l = mono_lcm(&lay, f.lm, g.lm);
    let (tf, tg) = (lay.quotient(l, f.lm), lay.quotient(l, g.lm));
    check_shift(ring, tf, f)?;
    check_shift(ring, tg, g)?;
    let k = ring.coeff();
    let shifted: Vec<_> = f.poly.terms[1..].iter().map(|(m, c)| (Mono(m.0 + tf.0), c.clone())).collect();
    Ok(sub_shifted(ring, &shifted, &k.one(), tg, &g.poly.terms[1..]))
}

/// Whether `basis` is a Gröbner basis of the ideal it generates: every
/// S-polynomial of two elements reduces to zero (Buchberger's criterion).
/// Zero elements are ignored. Errors only on exponent overflow.
pub fn is_groebner<F: Field>(ring: &PolyRing<F>, basis: &[Poly<F::Elem>]) -> Result<bool> {
    let nz: Vec<&Poly<F::Elem>> = basis.iter().filter(|g| !g.is_zero()).collect();
    let owned: Vec<Poly<F::Elem>> = nz.iter().map(|g| (*g).clone()).collect();
    for i in 0..nz.len() {
        for j in i + 1..nz.len() {
            let s = s_polynomial(ring, nz[i], nz[j])?;
            if !normal_form(ring, &s, &owned)?.is_zero() {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// Whether `basis` is in the canonical form of this module: no zero
/// element, every element monic, no term of any element divisible by the
/// leading monomial of another, sorted strictly descending by leading
/// monomial. (It says nothing about being a Gröbner basis; see
/// [`is_groebner`].)
pub fn is_reduced<F: Field>(ring: &PolyRing<F>, basis: &[Poly<F::Elem>]) -> bool {
    let lay = ring.layout();
    let k = ring.coeff();
    if basis.iter().any(|g| g.is_zero() || !k.is_one(&g.terms[0].1) || !ring.is_valid(g)) {
        return false;
    }
    let sorted = basis.windows(2).all(|w| ring.cmp_mono(w[0].terms[0].0, w[1].terms[0].0) == Ordering::Greater);
    let inter = basis.iter().enumerate().all(|(i, g)| {
        basis.iter().enumerate().all(|(j, h)| i == j || g.terms.iter().all(|(m, _)| !lay.divides(h.terms[0].0, *m)))
    });
    sorted && inter
}
