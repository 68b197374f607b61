//! The exact check of a lifted candidate basis, in integer arithmetic.
//!
//! The object: a candidate `G = {g1, …, gr}` over Q (reduced, monic) and the
//! inputs `f1, …, fs`. `G` is accepted when every input and every critical
//! pair of `G` surviving the Gebauer–Möller criteria top-reduces to zero by
//! `G` (Buchberger's criterion, Becker–Weispfenning §5.5). This is the same
//! predicate as reducing over Q, decided without a single rational
//! operation:
//!
//! - each `g` is replaced by its primitive integer multiple `G = D·g`
//!   (`D > 0` clears the denominators and is the leading coefficient);
//!   scaling by a nonzero constant changes no reduction to zero;
//! - the S-polynomial of `gi, gj` becomes
//!   `(Dj/h)·ti·Gi − (Di/h)·tj·Gj` with `h = gcd(Di, Dj)`;
//! - a reduction step on a polynomial `p` with leading coefficient `a` at a
//!   monomial `m = t·lm(G)` is fraction-free:
//!   `p ← (D/h)·p − (a/h)·t·G`, `h = gcd(a, D)`, a nonzero multiple of the
//!   rational step `p − (a/D)·t·G`; the content of `p` is divided out from
//!   time to time to keep the integers short.
//!
//! The work is laid out as in F4: the items (inputs and pairs) are grouped
//! by degree; per group, symbolic preprocessing collects every monomial a
//! reduction can reach and fixes one reducer row `t·G` per reducible
//! monomial (a triangular set with distinct leading columns); each item is
//! then reduced in a dense accumulator of integers, column by column in
//! descending order. Reaching a nonzero entry in a column without a
//! reducer is a nonzero remainder: the candidate is rejected. The items are
//! independent and are checked on every core; the verdict is the
//! conjunction, the same whatever the schedule.

use super::modp::{MonoMap, Monos};
use super::Coef;
use crate::error::Result;
use crate::field::{BigInteger, RationalField};
use crate::poly::groebner::{is_reduced, Meter};
use crate::poly::mono::Mono;
use crate::poly::ring::{Poly, PolyRing};
use rayon::prelude::*;

/// A basis element as a primitive integer polynomial: terms descending,
/// the leading coefficient positive.
struct ZElem<I> {
    lm: Mono,
    mask: u64,
    terms: Vec<(Mono, I)>,
    /// The coefficients of `terms` as accumulator integers.
    coefs: Vec<Z<I>>,
}

/// One polynomial to reduce: a sum of shifted integer polynomials
/// `mult · t · src`, where `src` indexes the basis (`Basis`) or the inputs.
enum Item {
    /// The input with this index.
    Input(usize),
    /// The S-polynomial of the basis elements `i < j`.
    Pair(usize, usize),
}

/// The primitive integer multiple of `terms` (numerators and denominators
/// given), with a positive leading coefficient.
fn primitive<I: BigInteger>(terms: &[Coef<I>]) -> Vec<(Mono, I)> {
    let mut l = I::one();
    for c in terms {
        let g = l.gcd(&c.den);
        l = l.mul(&c.den.div_exact(&g));
    }
    let mut out: Vec<(Mono, I)> = terms.iter().map(|c| (c.mono, c.num.mul(&l.div_exact(&c.den)))).collect();
    let mut g = I::zero();
    for (_, v) in &out {
        g = g.gcd(v);
        if g == I::one() {
            break;
        }
    }
    if out.first().is_some_and(|(_, v)| v.is_negative()) {
        g = g.neg();
    }
    if g != I::one() && !g.is_zero() {
        for (_, v) in out.iter_mut() {
            *v = v.div_exact(&g);
        }
    }
    out
}

/// Numerators and denominators of a polynomial over Q in the backend's
/// integers.
fn coefs<F: RationalField>(ring: &PolyRing<F>, p: &Poly<F::Elem>) -> Vec<Coef<F::Int>> {
    let k = ring.coeff();
    p.terms()
        .iter()
        .map(|(m, c)| {
            let (n, d) = k.numer_denom(c);
            let num = k.to_int(&n).expect("a numerator is an integer");
            let den = k.to_int(&d).expect("a denominator is an integer");
            Coef { mono: *m, num, den }
        })
        .collect()
}

/// The exact check of the candidate `basis` for the ideal of `gens` (see
/// the module documentation): whether `basis` is reduced, every input
/// reduces to zero and every critical pair surviving the Gebauer–Möller
/// criteria ([`super::critical_pairs`]) reduces to zero.
pub(super) fn verify<F: RationalField>(
    ring: &PolyRing<F>,
    mo: &Monos,
    gens: &[Poly<F::Elem>],
    basis: &[Poly<F::Elem>],
    meter: &Meter,
) -> Result<bool> {
    if !is_reduced(ring, basis) {
        return Ok(false);
    }
    let elems: Vec<ZElem<F::Int>> = basis
        .iter()
        .map(|g| {
            let terms = primitive(&coefs(ring, g));
            let coefs = terms.iter().map(|(_, c)| Z::of(c)).collect();
            ZElem { lm: terms[0].0, mask: mo.mask(terms[0].0), terms, coefs }
        })
        .collect();
    let inputs: Vec<Vec<(Mono, F::Int)>> = gens.iter().map(|f| primitive(&coefs(ring, f))).collect();
    let lms: Vec<Mono> = elems.iter().map(|e| e.lm).collect();
    let mut items: Vec<(u64, Item)> = (0..inputs.len()).map(|i| (mo.degree(inputs[i][0].0), Item::Input(i))).collect();
    for (i, j) in super::critical_pairs(mo, &lms) {
        let (i, j) = (i.min(j), i.max(j));
        items.push((mo.degree(mo.lcm(lms[i], lms[j])), Item::Pair(i, j)));
    }
    items.sort_by_key(|(d, _)| *d);
    let mut start = 0;
    while start < items.len() {
        meter.time()?;
        let d = items[start].0;
        let end = start + items[start..].iter().take_while(|(e, _)| *e == d).count();
        let group: Vec<Vec<(Mono, F::Int)>> =
            items[start..end].iter().map(|(_, it)| expand(mo, &elems, &inputs, it)).collect();
        if !Group::new(mo, &elems, &group).all_reduce_to_zero(meter)? {
            return Ok(false);
        }
        start = end;
    }
    Ok(true)
}

/// The integer polynomial of an item: an input, or the S-polynomial
/// `(Dj/h)·ti·Gi − (Di/h)·tj·Gj` (unordered terms, repeats allowed; the
/// accumulator sums them).
fn expand<I: BigInteger>(mo: &Monos, elems: &[ZElem<I>], inputs: &[Vec<(Mono, I)>], it: &Item) -> Vec<(Mono, I)> {
    match *it {
        Item::Input(i) => inputs[i].clone(),
        Item::Pair(i, j) => {
            let (gi, gj) = (&elems[i], &elems[j]);
            let l = mo.lcm(gi.lm, gj.lm);
            let (ti, tj) = (l.0 - gi.lm.0, l.0 - gj.lm.0);
            let (di, dj) = (&gi.terms[0].1, &gj.terms[0].1);
            let h = di.gcd(dj);
            let (mi, mj) = (dj.div_exact(&h), di.div_exact(&h).neg());
            let mut out = Vec::with_capacity(gi.terms.len() + gj.terms.len() - 2);
            out.extend(gi.terms[1..].iter().map(|(m, c)| (Mono(m.0 + ti), c.mul(&mi))));
            out.extend(gj.terms[1..].iter().map(|(m, c)| (Mono(m.0 + tj), c.mul(&mj))));
            out
        }
    }
}

/// A sparse row over the columns of a group: column indices ascending
/// (monomials descending) and the basis element whose coefficients it
/// carries.
struct Row {
    cols: Vec<u32>,
    elem: u32,
}

/// The items of one degree, their columns and reducer rows.
struct Group<'a, I> {
    elems: &'a [ZElem<I>],
    ncols: usize,
    /// The reducer row of each column, if a leading monomial divides it.
    pivots: Vec<Option<Row>>,
    /// The items, as (column, coefficient) lists.
    items: Vec<Vec<(u32, I)>>,
}

impl<'a, I: BigInteger> Group<'a, I> {
    /// Symbolic preprocessing: every monomial reachable from the items by
    /// reduction, one reducer row (the shortest basis element whose leading
    /// monomial divides it) per reducible monomial, columns sorted
    /// descending.
    fn new(mo: &Monos, elems: &'a [ZElem<I>], items: &[Vec<(Mono, I)>]) -> Group<'a, I> {
        let mut col_of = MonoMap::default();
        let mut monos: Vec<Mono> = Vec::new();
        let mut queue: Vec<u32> = Vec::new();
        let mut id = |m: Mono, monos: &mut Vec<Mono>, queue: &mut Vec<u32>| -> u32 {
            *col_of.entry(m.0).or_insert_with(|| {
                let c = monos.len() as u32;
                monos.push(m);
                queue.push(c);
                c
            })
        };
        let item_cols: Vec<Vec<u32>> =
            items.iter().map(|it| it.iter().map(|(m, _)| id(*m, &mut monos, &mut queue)).collect()).collect();
        let mut specs: Vec<(u32, Row)> = Vec::new();
        while let Some(c) = queue.pop() {
            let m = monos[c as usize];
            let mm = mo.mask(m);
            let best = elems
                .iter()
                .enumerate()
                .filter(|(_, g)| g.mask & !mm == 0 && mo.divides(g.lm, m))
                .min_by_key(|(_, g)| g.terms.len())
                .map(|(k, _)| k);
            if let Some(k) = best {
                let g = &elems[k];
                let t = m.0 - g.lm.0;
                let mut cols = Vec::with_capacity(g.terms.len());
                cols.push(c);
                for (gm, _) in &g.terms[1..] {
                    cols.push(id(Mono(gm.0 + t), &mut monos, &mut queue));
                }
                specs.push((c, Row { cols, elem: k as u32 }));
            }
        }
        let ncols = monos.len();
        let mut sorted: Vec<(Mono, u32)> = monos.iter().enumerate().map(|(i, &m)| (m, i as u32)).collect();
        mo.sort_desc(&mut sorted);
        let mut new_of = vec![0u32; ncols];
        for (pos, &(_, old)) in sorted.iter().enumerate() {
            new_of[old as usize] = pos as u32;
        }
        let mut pivots: Vec<Option<Row>> = (0..ncols).map(|_| None).collect();
        for (c, mut row) in specs {
            for x in row.cols.iter_mut() {
                *x = new_of[*x as usize];
            }
            pivots[new_of[c as usize] as usize] = Some(row);
        }
        let items = items
            .iter()
            .zip(item_cols)
            .map(|(it, cols)| cols.iter().zip(it).map(|(&c, (_, v))| (new_of[c as usize], v.clone())).collect())
            .collect();
        Group { elems, ncols, pivots, items }
    }

    /// Whether every item reduces to zero (each on its own, in parallel
    /// when the group is large).
    fn all_reduce_to_zero(&self, meter: &Meter) -> Result<bool> {
        // A small group is not worth waking the pool for.
        if self.items.len() < 8 || self.items.len() * self.ncols < 1 << 14 {
            for it in &self.items {
                meter.time()?;
                if !self.reduces_to_zero(it) {
                    return Ok(false);
                }
            }
            return Ok(true);
        }
        let zero: Vec<bool> = self
            .items
            .par_iter()
            .map(|it| {
                meter.time()?;
                Ok(self.reduces_to_zero(it))
            })
            .collect::<Result<_>>()?;
        Ok(zero.into_iter().all(|z| z))
    }

    /// Fraction-free top reduction of one item in a dense accumulator.
    fn reduces_to_zero(&self, item: &[(u32, I)]) -> bool {
        let mut acc: Vec<Z<I>> = vec![Z::S(0); self.ncols];
        let mut hi = 0usize;
        let mut lo = self.ncols;
        for (c, v) in item {
            let c = *c as usize;
            acc[c].add_assign(&Z::of(v));
            hi = hi.max(c);
            lo = lo.min(c);
        }
        // Bits of scaling since the content was last divided out.
        let mut grown = 0u64;
        // `hi` grows as reducer rows reach lower monomials: the bound is
        // read at every step (a range fixed at the start skipped the
        // columns a reduction filled past the item's own last column, and
        // accepted nonzero remainders there).
        let mut c = lo;
        while c <= hi && c < self.ncols {
            c += 1;
            let c = c - 1;
            if acc[c].is_zero() {
                continue;
            }
            let Some(row) = &self.pivots[c] else {
                return false;
            };
            let g = &self.elems[row.elem as usize].coefs;
            let a = std::mem::replace(&mut acc[c], Z::S(0));
            let d = &g[0];
            let h = a.gcd(d);
            let (scale, mult) = if h.is_one() { (d.clone(), a) } else { (d.div_exact(&h), a.div_exact(&h)) };
            if !scale.is_one() {
                for x in acc[c + 1..=hi].iter_mut() {
                    if !x.is_zero() {
                        x.mul_assign(&scale);
                    }
                }
                grown += scale.bits();
            }
            let big_mult = mult.big();
            let big_row = &self.elems[row.elem as usize].terms;
            for ((&rc, rv), (_, rb)) in row.cols[1..].iter().zip(&g[1..]).zip(&big_row[1..]) {
                acc[rc as usize].sub_mul_assign(&mult, rv, &big_mult, rb);
            }
            hi = hi.max(row.cols.last().map_or(0, |&x| x as usize));
            if grown > 64 {
                grown = 0;
                divide_content(&mut acc[c + 1..=hi]);
            }
        }
        true
    }
}

/// An integer of the check's accumulator: a machine `i128` while the
/// value fits, the backend's big integer beyond. Every operation is exact
/// (checked machine arithmetic, the big integer on overflow), so the
/// reduction computes the same integers as with big integers throughout,
/// and most of the work of a small-coefficient basis never allocates.
#[derive(Clone, Debug)]
enum Z<I> {
    S(i128),
    B(I),
}

/// The big integer of a machine integer.
fn big_of<I: BigInteger>(x: i128) -> I {
    if let Ok(v) = i64::try_from(x) {
        return I::from_i64(v);
    }
    let a = x.unsigned_abs();
    let v = I::from_u64((a >> 64) as u64).shl(64).add(&I::from_u64(a as u64));
    if x < 0 {
        v.neg()
    } else {
        v
    }
}

/// The gcd of two machine integers, nonnegative.
fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl<I: BigInteger> Z<I> {
    /// The accumulator integer of `x` (machine-sized when it has at most
    /// 126 bits).
    fn of(x: &I) -> Z<I> {
        Z::small(x).unwrap_or_else(|| Z::B(x.clone()))
    }
    /// The machine integer of `x` if it has at most 126 bits.
    fn small(x: &I) -> Option<Z<I>> {
        if let Some(v) = x.to_i64() {
            return Some(Z::S(v as i128));
        }
        if x.bits() > 126 {
            return None;
        }
        let a = x.abs();
        let hi = a.shr(63).to_i64().expect("at most 63 bits above bit 63") as i128;
        let lo = a.mod_u64(1 << 63) as i128;
        let v = (hi << 63) | lo;
        Some(Z::S(if x.is_negative() { -v } else { v }))
    }
    /// A big integer result, machine-sized again when it fits.
    fn norm(x: I) -> Z<I> {
        Z::small(&x).unwrap_or(Z::B(x))
    }
    fn big(&self) -> std::borrow::Cow<'_, I> {
        match self {
            Z::S(v) => std::borrow::Cow::Owned(big_of(*v)),
            Z::B(b) => std::borrow::Cow::Borrowed(b),
        }
    }
    fn into_big(self) -> I {
        match self {
            Z::S(v) => big_of(v),
            Z::B(b) => b,
        }
    }
    #[inline]
    fn is_zero(&self) -> bool {
        match self {
            Z::S(v) => *v == 0,
            Z::B(b) => b.is_zero(),
        }
    }
    #[inline]
    fn is_one(&self) -> bool {
        match self {
            Z::S(v) => *v == 1,
            Z::B(b) => *b == I::one(),
        }
    }
    fn bits(&self) -> u64 {
        match self {
            Z::S(v) => 128 - v.unsigned_abs().leading_zeros() as u64,
            Z::B(b) => b.bits(),
        }
    }
    fn add_assign(&mut self, v: &Z<I>) {
        if let (Z::S(x), Z::S(y)) = (&*self, v) {
            if let Some(z) = x.checked_add(*y) {
                *self = Z::S(z);
                return;
            }
        }
        let mut x = std::mem::replace(self, Z::S(0)).into_big();
        x.add_assign(&v.big());
        *self = Z::B(x);
    }
    fn mul_assign(&mut self, v: &Z<I>) {
        if let (Z::S(x), Z::S(y)) = (&*self, v) {
            if let Some(z) = x.checked_mul(*y) {
                *self = Z::S(z);
                return;
            }
        }
        let mut x = std::mem::replace(self, Z::S(0)).into_big();
        x.mul_assign(&v.big());
        *self = Z::B(x);
    }
    /// `self -= m·r`, given also as big integers `mb`, `rb`.
    #[inline]
    fn sub_mul_assign(&mut self, m: &Z<I>, r: &Z<I>, mb: &I, rb: &I) {
        if let (Z::S(x), Z::S(a), Z::S(b)) = (&*self, m, r) {
            if let Some(z) = a.checked_mul(*b).and_then(|p| x.checked_sub(p)) {
                *self = Z::S(z);
                return;
            }
        }
        let mut x = std::mem::replace(self, Z::S(0)).into_big();
        x.sub_mul_assign(mb, rb);
        *self = Z::B(x);
    }
    /// The nonnegative gcd.
    fn gcd(&self, b: &Z<I>) -> Z<I> {
        match (self, b) {
            (Z::S(x), Z::S(y)) => {
                let g = gcd_u128(x.unsigned_abs(), y.unsigned_abs());
                match i128::try_from(g) {
                    Ok(g) => Z::S(g),
                    Err(_) => Z::B(big_of::<I>(i128::MIN).neg()),
                }
            }
            _ => Z::norm(self.big().gcd(&b.big())),
        }
    }
    /// `self / b` for a nonzero `b` dividing `self`.
    fn div_exact(&self, b: &Z<I>) -> Z<I> {
        match (self, b) {
            (Z::S(x), Z::S(y)) if *x != i128::MIN => Z::S(x / y),
            _ => Z::norm(self.big().div_exact(&b.big())),
        }
    }
}

/// Divide the entries by their gcd (nothing when it is 1 or all are zero).
fn divide_content<I: BigInteger>(v: &mut [Z<I>]) {
    let mut g = Z::S(0);
    for x in v.iter() {
        if !x.is_zero() {
            g = g.gcd(x);
            if g.is_one() {
                return;
            }
        }
    }
    if g.is_zero() {
        return;
    }
    for x in v.iter_mut() {
        if !x.is_zero() {
            *x = x.div_exact(&g);
        }
    }
}
