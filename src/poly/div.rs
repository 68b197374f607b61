//! Division with remainder: by one polynomial and by a list (the
//! multivariate division algorithm for the ring's order), and exact
//! division that reports "not divisible" instead of guessing.
//!
//! The remainder `r` of `f` by `[g1, …, gs]` satisfies
//! `f = q1 g1 + … + qs gs + r` with no term of `r` divisible by any leading
//! monomial `lm(gi)`; quotients and remainder are canonical polynomials
//! (terms strictly descending, no zero coefficients).
//!
//! Algorithm: the heap division of Johnson / Monagan–Pearce. The running
//! remainder `f - Σ qi gi` is never formed; instead a heap holds, for every
//! quotient term `t` of `qi`, the next not yet consumed product `t * gi[j]`,
//! keyed by its monomial. Each step takes the largest monomial among the
//! next term of `f` and the heap top, sums every contribution to it, and
//! either produces a quotient term or a remainder term. The work is
//! `O(#products · log #quotient terms)` instead of a full subtraction per
//! step. The simple versions stay as `*_naive` references.

use super::mono::{Layout, Mono, Order};
use super::ring::{Poly, PolyRing};
use crate::error::{Error, Result};
use crate::field::{Field, Ring};
use std::cmp::Ordering;

/// One pending product `q_s[qi] * g_s[gi]` with its monomial.
#[derive(Clone, Copy)]
struct Entry {
    mono: Mono,
    s: u32,
    qi: u32,
    gi: u32,
}

/// A binary max-heap of entries under a runtime monomial order.
struct MonoHeap {
    v: Vec<Entry>,
    lay: Layout,
    order: Order,
}

impl MonoHeap {
    #[inline]
    fn gt(&self, a: Mono, b: Mono) -> bool {
        match self.order {
            Order::Lex => a.0 > b.0,
            order => self.lay.cmp(order, a, b) == Ordering::Greater,
        }
    }
    fn top(&self) -> Option<Mono> {
        self.v.first().map(|e| e.mono)
    }
    fn push(&mut self, e: Entry) {
        self.v.push(e);
        let mut i = self.v.len() - 1;
        while i > 0 {
            let p = (i - 1) / 2;
            if self.gt(self.v[i].mono, self.v[p].mono) {
                self.v.swap(i, p);
                i = p;
            } else {
                break;
            }
        }
    }
    fn pop(&mut self) -> Option<Entry> {
        let last = self.v.pop()?;
        if self.v.is_empty() {
            return Some(last);
        }
        let top = std::mem::replace(&mut self.v[0], last);
        let n = self.v.len();
        let mut i = 0;
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut big = i;
            if l < n && self.gt(self.v[l].mono, self.v[big].mono) {
                big = l;
            }
            if r < n && self.gt(self.v[r].mono, self.v[big].mono) {
                big = r;
            }
            if big == i {
                break;
            }
            self.v.swap(i, big);
            i = big;
        }
        Some(top)
    }
}

/// What the division core does with a head term no leading monomial divides.
#[derive(Clone, Copy, PartialEq)]
enum Mode {
    /// Move it to the remainder (division with remainder).
    Remainder,
    /// Give up: the division is not exact.
    Exact,
}

type Terms<E> = Vec<(Mono, E)>;

/// Quotient term lists (one per divisor) and remainder terms.
type Division<E> = (Vec<Terms<E>>, Terms<E>);

/// Quotient and remainder by one divisor.
pub type DivRem<E> = (Poly<E>, Poly<E>);

/// Quotients (one per divisor) and remainder.
pub type QuotRem<E> = (Vec<Poly<E>>, Poly<E>);

/// Whether `qm · g` fits the packed exponents for every term of `g`
/// (`gdeg` the per-variable degrees of `g`); otherwise the index of the
/// overflowing variable and the degree it would reach.
fn overflow_at<R: Ring>(ring: &PolyRing<R>, qm: Mono, gdeg: &[u32]) -> Option<(usize, u64)> {
    let lay = ring.layout();
    gdeg.iter().enumerate().find_map(|(i, &d)| {
        let e = lay.exp(qm, i) as u64 + d as u64;
        (e > ring.max_exp()).then_some((i, e))
    })
}

/// Per-variable degrees of a nonzero polynomial.
fn degrees<R: Ring>(ring: &PolyRing<R>, g: &Poly<R::Elem>) -> Vec<u32> {
    (0..ring.nvars()).map(|i| ring.degree_in(g, i).unwrap_or(0)).collect()
}

/// The error for a quotient term whose product with a divisor overflows.
fn overflow_error<R: Ring>(ring: &PolyRing<R>, (i, degree): (usize, u64)) -> Error {
    Error::ExponentOverflow { var: ring.vars()[i].clone(), degree, max: ring.max_exp() }
}

/// The heap division of `f` by `gs` (all nonzero). `lead_quot(s, c)` is the
/// quotient coefficient for head coefficient `c` and divisor `s`, or `None`
/// when it does not exist (then the division fails). Returns `None` exactly
/// when `Mode::Exact` meets a nonzero remainder term or `lead_quot` fails,
/// or when a quotient term times a divisor would overflow the packed
/// exponents (in exact mode that proves non-divisibility, since degrees add;
/// in remainder mode it is an [`Error::ExponentOverflow`]).
fn heap_divide<R: Ring>(
    ring: &PolyRing<R>,
    f: &Poly<R::Elem>,
    gs: &[Poly<R::Elem>],
    mode: Mode,
    mut lead_quot: impl FnMut(usize, &R::Elem) -> Option<R::Elem>,
) -> Result<Option<Division<R::Elem>>> {
    let gdegs: Vec<Vec<u32>> = gs.iter().map(|g| degrees(ring, g)).collect();
    let k = ring.coeff();
    let lay = ring.layout();
    let mut heap = MonoHeap { v: Vec::new(), lay, order: ring.order() };
    let mut qs: Vec<Terms<R::Elem>> = vec![Vec::new(); gs.len()];
    let mut rem = Vec::new();
    let mut fi = 0;
    loop {
        let fm = f.terms.get(fi).map(|t| t.0);
        let m = match (fm, heap.top()) {
            (None, None) => break,
            (Some(a), None) => a,
            (None, Some(b)) => b,
            (Some(a), Some(b)) => {
                if heap.gt(b, a) {
                    b
                } else {
                    a
                }
            }
        };
        let mut c = if fm == Some(m) {
            fi += 1;
            f.terms[fi - 1].1.clone()
        } else {
            k.zero()
        };
        if heap.top() == Some(m) {
            let mut acc = k.zero();
            while heap.top() == Some(m) {
                let e = heap.pop().expect("nonempty heap");
                let (s, qi, gi) = (e.s as usize, e.qi as usize, e.gi as usize);
                k.mul_add_assign(&mut acc, &qs[s][qi].1, &gs[s].terms[gi].1);
                if let Some((gm, _)) = gs[s].terms.get(gi + 1) {
                    heap.push(Entry { mono: Mono(qs[s][qi].0 .0 + gm.0), s: e.s, qi: e.qi, gi: e.gi + 1 });
                }
            }
            c = k.sub(&c, &acc);
        }
        if k.is_zero(&c) {
            continue;
        }
        match gs.iter().position(|g| lay.divides(g.terms[0].0, m)) {
            Some(s) => {
                let Some(qc) = lead_quot(s, &c) else { return Ok(None) };
                let qm = lay.quotient(m, gs[s].terms[0].0);
                if let Some(at) = overflow_at(ring, qm, &gdegs[s]) {
                    return match mode {
                        Mode::Exact => Ok(None),
                        Mode::Remainder => Err(overflow_error(ring, at)),
                    };
                }
                if let Some((gm, _)) = gs[s].terms.get(1) {
                    heap.push(Entry { mono: Mono(qm.0 + gm.0), s: s as u32, qi: qs[s].len() as u32, gi: 1 });
                }
                qs[s].push((qm, qc));
            }
            None => {
                if mode == Mode::Exact {
                    return Ok(None);
                }
                rem.push((m, c));
            }
        }
    }
    Ok(Some((qs, rem)))
}

/// Quotients and remainder of `f` by the list `gs`, over a field: the
/// multivariate division algorithm (each head term goes to the first `gi`
/// whose leading monomial divides it, else to the remainder).
/// [`Error::DivisionByZero`] when some `gi` is zero.
pub fn div_rem_list<F: Field>(ring: &PolyRing<F>, f: &Poly<F::Elem>, gs: &[Poly<F::Elem>]) -> Result<QuotRem<F::Elem>> {
    if gs.iter().any(|g| g.is_zero()) {
        return Err(Error::DivisionByZero);
    }
    let k = ring.coeff();
    let invs = gs.iter().map(|g| k.inv(&g.terms[0].1)).collect::<Result<Vec<_>>>()?;
    let (qs, rem) = heap_divide(ring, f, gs, Mode::Remainder, |s, c| Some(k.mul(c, &invs[s])))?
        .expect("division with remainder always succeeds over a field");
    Ok((qs.into_iter().map(|terms| Poly { terms }).collect(), Poly { terms: rem }))
}

/// The naive reference for [`div_rem_list`]: one full subtraction per step.
/// Same results; kept for differential tests.
pub fn div_rem_list_naive<F: Field>(
    ring: &PolyRing<F>,
    f: &Poly<F::Elem>,
    gs: &[Poly<F::Elem>],
) -> Result<QuotRem<F::Elem>> {
    if gs.iter().any(|g| g.is_zero()) {
        return Err(Error::DivisionByZero);
    }
    let k = ring.coeff();
    let lay = ring.layout();
    let leads = gs.iter().map(|g| Ok((g.terms[0].0, k.inv(&g.terms[0].1)?))).collect::<Result<Vec<_>>>()?;
    let mut qs: Vec<Vec<_>> = vec![Vec::new(); gs.len()];
    let mut rem = Vec::new();
    let mut p = f.clone();
    while let Some((m, c)) = p.terms.first().cloned() {
        match leads.iter().position(|(lm, _)| lay.divides(*lm, m)) {
            Some(i) => {
                let qm = lay.quotient(m, leads[i].0);
                if let Some(at) = overflow_at(ring, qm, &degrees(ring, &gs[i])) {
                    return Err(overflow_error(ring, at));
                }
                let qc = k.mul(&c, &leads[i].1);
                let t = Poly { terms: vec![(qm, qc.clone())] };
                let prod = super::mul::mul_naive(ring, &t, &gs[i]);
                p = ring.sub(&p, &prod);
                qs[i].push((qm, qc));
            }
            None => {
                rem.push((m, c));
                p.terms.remove(0);
            }
        }
    }
    Ok((qs.into_iter().map(|terms| Poly { terms }).collect(), Poly { terms: rem }))
}

/// Quotient and remainder of `f` by one polynomial `g`, over a field.
pub fn div_rem<F: Field>(ring: &PolyRing<F>, f: &Poly<F::Elem>, g: &Poly<F::Elem>) -> Result<DivRem<F::Elem>> {
    let (mut qs, r) = div_rem_list(ring, f, std::slice::from_ref(g))?;
    Ok((qs.pop().expect("one quotient"), r))
}

/// Exact quotient `a / b` over any integral domain: `Some(q)` with
/// `q * b == a`, `None` when `b` does not divide `a` (or `b` is zero and
/// `a` is not).
pub(crate) fn exact_div<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Option<Poly<R::Elem>> {
    if b.is_zero() {
        return if a.is_zero() { Some(Poly::zero()) } else { None };
    }
    let k = ring.coeff();
    let lc = &b.terms[0].1;
    if b.nterms() == 1 {
        // Division by a term: divide every term (order is preserved).
        let lay = ring.layout();
        let lm = b.terms[0].0;
        let terms = a
            .terms
            .iter()
            .map(|(m, c)| if lay.divides(lm, *m) { Some((lay.quotient(*m, lm), k.exact_div(c, lc)?)) } else { None })
            .collect::<Option<Vec<_>>>()?;
        return Some(Poly { terms });
    }
    let small = |p: &Poly<R::Elem>| p.terms.iter().map(|(_, c)| k.to_small_int(c)).collect::<Option<Vec<i64>>>();
    if let (Some(ia), Some(ib)) = (small(a), small(b)) {
        match exact_div_int(ring, a, &ia, b, &ib) {
            IntDiv::Done(q) => return q,
            IntDiv::Fallback => {}
        }
    }
    let (mut qs, _) = heap_divide(ring, a, std::slice::from_ref(b), Mode::Exact, |_, c| k.exact_div(c, lc)).ok()??;
    Some(Poly { terms: qs.pop().expect("one quotient") })
}

/// Outcome of the integer fast path of exact division.
enum IntDiv<E> {
    /// A definitive answer.
    Done(Option<Poly<E>>),
    /// The integers left `i64`/`i128` or a quotient coefficient is not an
    /// integer: use the generic path.
    Fallback,
}

/// Exact division with machine-integer coefficients: the heap division with
/// checked `i128` arithmetic. Any overflow, a quotient coefficient outside
/// `i64`, or a non-integral quotient coefficient gives up (the generic path
/// then decides), so every definitive answer is exact.
fn exact_div_int<R: Ring>(
    ring: &PolyRing<R>,
    a: &Poly<R::Elem>,
    ia: &[i64],
    b: &Poly<R::Elem>,
    ib: &[i64],
) -> IntDiv<R::Elem> {
    let lay = ring.layout();
    let k = ring.coeff();
    let mut heap = MonoHeap { v: Vec::new(), lay, order: ring.order() };
    let (lm, lc) = (b.terms[0].0, ib[0] as i128);
    let bdeg = degrees(ring, b);
    let mut q: Vec<(Mono, i64)> = Vec::new();
    let mut fi = 0;
    loop {
        let fm = a.terms.get(fi).map(|t| t.0);
        let m = match (fm, heap.top()) {
            (None, None) => break,
            (Some(x), None) => x,
            (None, Some(y)) => y,
            (Some(x), Some(y)) => {
                if heap.gt(y, x) {
                    y
                } else {
                    x
                }
            }
        };
        let mut c: i128 = 0;
        if fm == Some(m) {
            c = ia[fi] as i128;
            fi += 1;
        }
        while heap.top() == Some(m) {
            let e = heap.pop().expect("nonempty heap");
            let (qi, gi) = (e.qi as usize, e.gi as usize);
            let prod = match (q[qi].1 as i128).checked_mul(ib[gi] as i128) {
                Some(p) => p,
                None => return IntDiv::Fallback,
            };
            c = match c.checked_sub(prod) {
                Some(v) => v,
                None => return IntDiv::Fallback,
            };
            if let Some((gm, _)) = b.terms.get(gi + 1) {
                heap.push(Entry { mono: Mono(q[qi].0 .0 + gm.0), s: 0, qi: e.qi, gi: e.gi + 1 });
            }
        }
        if c == 0 {
            continue;
        }
        if !lay.divides(lm, m) {
            return IntDiv::Done(None);
        }
        let qc = match (c.checked_rem(lc), c.checked_div(lc)) {
            (Some(0), Some(v)) => match i64::try_from(v) {
                Ok(v) => v,
                Err(_) => return IntDiv::Fallback,
            },
            _ => return IntDiv::Fallback,
        };
        let qm = lay.quotient(m, lm);
        // A quotient term whose product with b leaves the packed exponents
        // proves non-divisibility (degrees add), as in the generic path.
        if overflow_at(ring, qm, &bdeg).is_some() {
            return IntDiv::Done(None);
        }
        if let Some((gm, _)) = b.terms.get(1) {
            heap.push(Entry { mono: Mono(qm.0 + gm.0), s: 0, qi: q.len() as u32, gi: 1 });
        }
        q.push((qm, qc));
    }
    IntDiv::Done(Some(Poly { terms: q.into_iter().map(|(m, c)| (m, k.from_i64(c))).collect() }))
}

/// The naive reference for exact division (one full subtraction per step).
/// Same results as [`Ring::exact_div`] on a [`PolyRing`]; kept for
/// differential tests.
pub fn exact_div_naive<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Option<Poly<R::Elem>> {
    if b.is_zero() {
        return if a.is_zero() { Some(Poly::zero()) } else { None };
    }
    let k = ring.coeff();
    let lay = ring.layout();
    let (lm, lc) = (b.terms[0].0, &b.terms[0].1);
    let mut q = Vec::new();
    let mut p = a.clone();
    while let Some((m, c)) = p.terms.first().cloned() {
        if !lay.divides(lm, m) {
            return None;
        }
        let qc = k.exact_div(&c, lc)?;
        let qm = lay.quotient(m, lm);
        if overflow_at(ring, qm, &degrees(ring, b)).is_some() {
            return None;
        }
        let t = Poly { terms: vec![(qm, qc.clone())] };
        p = ring.sub(&p, &super::mul::mul_naive(ring, &t, b));
        q.push((qm, qc));
    }
    Some(Poly { terms: q })
}

/// Exact division as a typed result: [`Error::NotDivisible`] when `b`
/// does not divide `a`, [`Error::DivisionByZero`] when `b` is zero.
pub fn divide_exact<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Result<Poly<R::Elem>> {
    if b.is_zero() {
        return Err(Error::DivisionByZero);
    }
    exact_div(ring, a, b).ok_or(Error::NotDivisible)
}
