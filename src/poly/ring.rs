//! Sparse multivariate polynomials over a coefficient ring, and the
//! polynomial-ring object that carries their operations.
//!
//! Canonical form of a [`Poly`]: terms sorted strictly descending in the
//! ring's monomial order, no zero coefficients, no repeated monomial. So
//! structural equality is polynomial equality, and printing is
//! deterministic whatever the order of construction.

use super::mono::{Layout, Mono, Order, MAX_VARS};
use crate::error::{Error, Result};
use crate::field::Ring;
use std::collections::HashMap;
use std::sync::Arc;

/// One item `(c, a, b)` of [`PolyRing::try_sum_of_products`]: the product
/// `c·a·b`.
pub type ProductItem<'a, E> = (E, &'a Poly<E>, &'a Poly<E>);

/// A polynomial: plain data, meaningful with the [`PolyRing`] that made it.
///
/// **Invariant:** terms strictly descending in the ring's order, no zero
/// coefficient (checked by [`PolyRing::is_valid`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Poly<E> {
    pub(crate) terms: Vec<(Mono, E)>,
}

impl<E> Poly<E> {
    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly { terms: Vec::new() }
    }
    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// Number of terms.
    pub fn nterms(&self) -> usize {
        self.terms.len()
    }
    /// The terms, descending in the ring's order.
    pub fn terms(&self) -> &[(Mono, E)] {
        &self.terms
    }
}

/// A polynomial ring R[x0, …, x(n-1)] with named variables and a monomial
/// order. The ring object carries the operations; see [`Ring`].
#[derive(Clone, Debug)]
pub struct PolyRing<R: Ring> {
    coeff: R,
    vars: Arc<[String]>,
    order: Order,
    layout: Layout,
}

impl<R: Ring> PartialEq for PolyRing<R> {
    fn eq(&self, other: &Self) -> bool {
        self.vars == other.vars && self.order == other.order
    }
}

/// Whether `name` is a valid variable name: a letter or `_`, then letters,
/// digits or `_`.
pub fn is_valid_var_name(name: &str) -> bool {
    let mut cs = name.chars();
    matches!(cs.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && cs.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl<R: Ring> PolyRing<R> {
    /// The ring `coeff[vars]` with the given order. Errors on more than
    /// [`MAX_VARS`] variables, a repeated name or an invalid name.
    pub fn new(coeff: R, vars: &[&str], order: Order) -> Result<Self> {
        if vars.len() > MAX_VARS {
            return Err(Error::TooManyVariables { requested: vars.len(), max: MAX_VARS });
        }
        for (i, v) in vars.iter().enumerate() {
            if !is_valid_var_name(v) {
                return Err(Error::Parse { at: 1, expected: format!("a variable name, not `{v}`") });
            }
            if vars[..i].contains(v) {
                return Err(Error::DuplicateVariable { name: v.to_string() });
            }
        }
        Ok(PolyRing {
            coeff,
            vars: vars.iter().map(|s| s.to_string()).collect(),
            order,
            layout: Layout::new(vars.len()),
        })
    }
    /// The coefficient ring.
    pub fn coeff(&self) -> &R {
        &self.coeff
    }
    /// The variable names, in order.
    pub fn vars(&self) -> &[String] {
        &self.vars
    }
    /// Number of variables.
    pub fn nvars(&self) -> usize {
        self.vars.len()
    }
    /// The monomial order.
    pub fn order(&self) -> Order {
        self.order
    }
    /// The same variables and coefficients under another order (the
    /// polynomials must be re-sorted with [`PolyRing::convert`]).
    pub fn with_order(&self, order: Order) -> Self {
        PolyRing { order, ..self.clone() }
    }
    pub(crate) fn layout(&self) -> Layout {
        self.layout
    }
    /// The largest exponent one variable may carry in this ring.
    pub fn max_exp(&self) -> u64 {
        self.layout.max_exp()
    }
    /// Index of the variable called `name`.
    pub fn var_index(&self, name: &str) -> Option<usize> {
        self.vars.iter().position(|v| v == name)
    }
    /// The variable called `name` as a polynomial.
    pub fn var(&self, name: &str) -> Result<Poly<R::Elem>> {
        let i = self.var_index(name).ok_or_else(|| Error::UnknownVariable { name: name.to_string() })?;
        Ok(self.gen(i))
    }
    /// The `i`-th variable as a polynomial. Panics if `i >= nvars()`
    /// (a caller bug).
    pub fn gen(&self, i: usize) -> Poly<R::Elem> {
        assert!(i < self.nvars(), "variable index {i} out of range");
        let mut e = vec![0; self.nvars()];
        e[i] = 1;
        Poly { terms: vec![(self.layout.pack(&e), self.coeff.one())] }
    }
    /// The constant polynomial `c`.
    pub fn constant(&self, c: R::Elem) -> Poly<R::Elem> {
        if self.coeff.is_zero(&c) {
            Poly::zero()
        } else {
            Poly { terms: vec![(Mono(0), c)] }
        }
    }
    /// The constant polynomial `n`.
    pub fn int(&self, n: i64) -> Poly<R::Elem> {
        self.constant(self.coeff.from_i64(n))
    }
    /// Pack an exponent vector, checking its length and each exponent.
    pub fn mono(&self, exps: &[u32]) -> Result<Mono> {
        if exps.len() != self.nvars() {
            return Err(Error::Dimension {
                op: "monomial",
                expected: format!("{} exponents", self.nvars()),
                got: format!("{}", exps.len()),
            });
        }
        for (i, &e) in exps.iter().enumerate() {
            if e as u64 > self.max_exp() {
                return Err(self.overflow(i, e as u64));
            }
        }
        Ok(self.layout.pack(exps))
    }
    fn overflow(&self, i: usize, degree: u64) -> Error {
        Error::ExponentOverflow { var: self.vars[i].clone(), degree, max: self.max_exp() }
    }
    /// The exponent vector of a monomial of this ring.
    pub fn exps(&self, m: Mono) -> Vec<u32> {
        self.layout.unpack(m)
    }
    /// Exponent of variable `i` in `m`.
    pub fn exp(&self, m: Mono, i: usize) -> u32 {
        self.layout.exp(m, i)
    }
    /// Compare two monomials in this ring's order.
    pub fn cmp_mono(&self, a: Mono, b: Mono) -> std::cmp::Ordering {
        self.layout.cmp(self.order, a, b)
    }
    /// Build a polynomial from arbitrary terms (any order, repeats and zero
    /// coefficients allowed): the canonical form of their sum.
    pub fn from_terms(&self, terms: Vec<(Vec<u32>, R::Elem)>) -> Result<Poly<R::Elem>> {
        let packed = terms.into_iter().map(|(e, c)| Ok((self.mono(&e)?, c))).collect::<Result<Vec<_>>>()?;
        Ok(self.from_packed(packed))
    }
    /// The canonical form of a sum of packed terms.
    pub(crate) fn from_packed(&self, mut terms: Vec<(Mono, R::Elem)>) -> Poly<R::Elem> {
        terms.sort_by(|a, b| self.cmp_mono(b.0, a.0));
        let mut out: Vec<(Mono, R::Elem)> = Vec::with_capacity(terms.len());
        for (m, c) in terms {
            match out.last_mut() {
                Some((lm, lc)) if *lm == m => self.coeff.add_assign(lc, &c),
                _ => out.push((m, c)),
            }
        }
        out.retain(|(_, c)| !self.coeff.is_zero(c));
        Poly { terms: out }
    }
    /// Whether `p` is in canonical form (the invariant of [`Poly`]).
    pub fn is_valid(&self, p: &Poly<R::Elem>) -> bool {
        p.terms.iter().all(|(m, c)| {
            !self.coeff.is_zero(c) && (0..self.nvars()).all(|i| self.layout.exp(*m, i) as u64 <= self.max_exp())
        }) && p.terms.windows(2).all(|w| self.cmp_mono(w[0].0, w[1].0) == std::cmp::Ordering::Greater)
            && p.terms.iter().all(|(m, _)| {
                // No bits outside the used fields.
                let used = self.layout.bits as usize * self.nvars();
                used >= 128 || m.0 & ((1u128 << (128 - used)) - 1) == 0
            })
    }
    /// Re-sort a polynomial of a ring with the same variables into this
    /// ring's order.
    pub fn convert(&self, p: &Poly<R::Elem>) -> Poly<R::Elem> {
        let mut terms = p.terms.clone();
        terms.sort_by(|a, b| self.cmp_mono(b.0, a.0));
        Poly { terms }
    }
    /// The leading term (monomial, coefficient) in this ring's order.
    pub fn leading_term<'a>(&self, p: &'a Poly<R::Elem>) -> Option<(Mono, &'a R::Elem)> {
        p.terms.first().map(|(m, c)| (*m, c))
    }
    /// The leading coefficient, or zero for the zero polynomial.
    pub fn leading_coeff(&self, p: &Poly<R::Elem>) -> R::Elem {
        p.terms.first().map(|(_, c)| c.clone()).unwrap_or_else(|| self.coeff.zero())
    }
    /// Total degree; `None` for the zero polynomial.
    pub fn degree(&self, p: &Poly<R::Elem>) -> Option<u64> {
        p.terms.iter().map(|(m, _)| self.layout.degree(*m)).max()
    }
    /// Degree in variable `i`; `None` for the zero polynomial.
    pub fn degree_in(&self, p: &Poly<R::Elem>, i: usize) -> Option<u32> {
        p.terms.iter().map(|(m, _)| self.layout.exp(*m, i)).max()
    }
    /// Whether `p` is a constant (including zero).
    pub fn is_constant(&self, p: &Poly<R::Elem>) -> bool {
        p.terms.iter().all(|(m, _)| m.0 == 0)
    }
    /// The constant value of a constant polynomial.
    pub fn as_constant(&self, p: &Poly<R::Elem>) -> Option<R::Elem> {
        match p.terms.as_slice() {
            [] => Some(self.coeff.zero()),
            [(m, c)] if m.0 == 0 => Some(c.clone()),
            _ => None,
        }
    }
    /// `c * p`.
    pub fn scale(&self, p: &Poly<R::Elem>, c: &R::Elem) -> Poly<R::Elem> {
        if self.coeff.is_zero(c) {
            return Poly::zero();
        }
        let terms =
            p.terms.iter().map(|(m, a)| (*m, self.coeff.mul(a, c))).filter(|(_, a)| !self.coeff.is_zero(a)).collect();
        Poly { terms }
    }
    /// Merge two canonical term lists, combining with `op` on common
    /// monomials and `neg_b` on terms only in `b`.
    fn merge(
        &self,
        a: &Poly<R::Elem>,
        b: &Poly<R::Elem>,
        op: impl Fn(&R::Elem, &R::Elem) -> R::Elem,
        only_b: impl Fn(&R::Elem) -> R::Elem,
    ) -> Poly<R::Elem> {
        use std::cmp::Ordering::*;
        let mut out = Vec::with_capacity(a.terms.len() + b.terms.len());
        let (mut i, mut j) = (0, 0);
        while i < a.terms.len() && j < b.terms.len() {
            let (ma, ca) = &a.terms[i];
            let (mb, cb) = &b.terms[j];
            match self.cmp_mono(*ma, *mb) {
                Greater => {
                    out.push((*ma, ca.clone()));
                    i += 1;
                }
                Less => {
                    out.push((*mb, only_b(cb)));
                    j += 1;
                }
                Equal => {
                    let c = op(ca, cb);
                    if !self.coeff.is_zero(&c) {
                        out.push((*ma, c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend(a.terms[i..].iter().cloned());
        out.extend(b.terms[j..].iter().map(|(m, c)| (*m, only_b(c))));
        Poly { terms: out }
    }
    /// Check that the product of monomials of `a` and `b` cannot overflow.
    pub fn check_mul(&self, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Result<()> {
        if a.is_zero() || b.is_zero() {
            return Ok(());
        }
        for i in 0..self.nvars() {
            let d = self.degree_in(a, i).unwrap_or(0) as u64 + self.degree_in(b, i).unwrap_or(0) as u64;
            if d > self.max_exp() {
                return Err(self.overflow(i, d));
            }
        }
        Ok(())
    }
    /// `a * b`, or an exponent-overflow error.
    pub fn try_mul(&self, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Result<Poly<R::Elem>> {
        self.check_mul(a, b)?;
        Ok(super::mul::mul_unchecked(self, a, b))
    }
    /// `Σ c_k · a_k · b_k` over the items `(c_k, a_k, b_k)`, accumulated at
    /// once (no intermediate product is sorted or merged), or an
    /// exponent-overflow error when some `a_k · b_k` would overflow.
    pub fn try_sum_of_products(&self, items: &[ProductItem<'_, R::Elem>]) -> Result<Poly<R::Elem>> {
        for (_, a, b) in items {
            self.check_mul(a, b)?;
        }
        Ok(super::mul::sum_of_products_unchecked(self, items))
    }
    /// `a^e`, or an exponent-overflow error.
    pub fn try_pow(&self, a: &Poly<R::Elem>, e: u64) -> Result<Poly<R::Elem>> {
        for i in 0..self.nvars() {
            let d = self.degree_in(a, i).unwrap_or(0) as u64 * e;
            if d > self.max_exp() {
                return Err(self.overflow(i, d));
            }
        }
        Ok(super::mul::pow_unchecked(self, a, e))
    }
    /// Collect terms given as (monomial, coefficient) in any order.
    pub(crate) fn collect_hash(&self, acc: HashMap<Mono, R::Elem>) -> Poly<R::Elem> {
        let mut terms: Vec<_> = acc.into_iter().filter(|(_, c)| !self.coeff.is_zero(c)).collect();
        terms.sort_by(|a, b| self.cmp_mono(b.0, a.0));
        Poly { terms }
    }
}

impl<R: Ring> Ring for PolyRing<R> {
    type Elem = Poly<R::Elem>;

    fn zero(&self) -> Self::Elem {
        Poly::zero()
    }
    fn one(&self) -> Self::Elem {
        self.int(1)
    }
    fn from_i64(&self, n: i64) -> Self::Elem {
        self.int(n)
    }
    fn from_i128(&self, n: i128) -> Self::Elem {
        self.constant(self.coeff.from_i128(n))
    }
    fn is_zero(&self, a: &Self::Elem) -> bool {
        a.is_zero()
    }
    fn add(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem {
        self.merge(a, b, |x, y| self.coeff.add(x, y), |y| y.clone())
    }
    fn sub(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem {
        self.merge(a, b, |x, y| self.coeff.sub(x, y), |y| self.coeff.neg(y))
    }
    fn neg(&self, a: &Self::Elem) -> Self::Elem {
        Poly { terms: a.terms.iter().map(|(m, c)| (*m, self.coeff.neg(c))).collect() }
    }
    /// The product. Panics on exponent overflow (a caller bug: callers with
    /// untrusted degrees use [`PolyRing::try_mul`]).
    fn mul(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem {
        match self.try_mul(a, b) {
            Ok(p) => p,
            Err(e) => panic!("polynomial multiplication: {e} (use try_mul for untrusted degrees)"),
        }
    }
    /// The power by [`PolyRing::try_pow`]. Panics on exponent overflow (a
    /// caller bug, as for [`Ring::mul`]).
    fn pow(&self, a: &Self::Elem, e: u64) -> Self::Elem {
        match self.try_pow(a, e) {
            Ok(p) => p,
            Err(err) => panic!("polynomial power: {err} (use try_pow for untrusted degrees)"),
        }
    }
    fn exact_div(&self, a: &Self::Elem, b: &Self::Elem) -> Option<Self::Elem> {
        super::div::exact_div(self, a, b)
    }
    fn to_small_int(&self, a: &Self::Elem) -> Option<i64> {
        self.as_constant(a).and_then(|c| self.coeff.to_small_int(&c))
    }
    fn fmt_elem(&self, a: &Self::Elem) -> String {
        super::print::to_text(self, a)
    }
    fn fmt_latex(&self, a: &Self::Elem) -> String {
        super::print::to_latex(self, a)
    }
    fn is_atomic(&self, a: &Self::Elem) -> bool {
        a.terms.len() <= 1 && self.is_constant(a) && a.terms.iter().all(|(_, c)| self.coeff.is_atomic(c))
    }
    fn is_negative_display(&self, a: &Self::Elem) -> bool {
        a.terms.first().is_some_and(|(_, c)| self.coeff.is_negative_display(c))
    }
}
