//! F4 over a word-size prime field Z/p (Faugère 1999): the reduced Gröbner
//! basis of an ideal given by polynomials with residues in `0..p`.
//!
//! Each round selects every critical pair of the smallest lcm degree (the
//! normal strategy of F4), writes both halves `t·g` of each pair as rows of
//! one Macaulay matrix, adds by symbolic preprocessing a reducer row
//! `(m / lm(g))·g` for every monomial `m` of the matrix that a leading
//! monomial divides, and brings the rows without a pivot of their own into
//! row echelon form against all pivots (sparse pivot rows, one dense `u64`
//! accumulator with delayed reduction modulo `p²`). The nonzero rows left
//! are the new basis elements; pairs are updated with the Gebauer–Möller
//! criteria (Becker–Weispfenning `UPDATE`, as in [`super::super::buchberger`]).
//!
//! Canonical form of a result: the reduced basis, each element monic with
//! terms descending in the order, elements sorted by leading monomial
//! descending. Everything here is exact arithmetic modulo `p`; the caller
//! ([`super`]) lifts to Q and checks the lift there.

use super::super::Meter;
use crate::error::{Error, Result};
use crate::poly::mono::{Layout, Mono, Order};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Terms of a polynomial modulo `p`: (monomial, residue in `1..p`),
/// descending in the order.
pub(super) type Terms = Vec<(Mono, u64)>;

/// The prime field Z/p for a prime `p < 2^31`, so that a product of two
/// residues and the sum of two such products fit a `u64`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Zp {
    p: u64,
    p2: u64,
    /// `⌊(2^64 − 1) / p⌋`, for Barrett reduction of values below `p²`.
    magic: u64,
}

impl Zp {
    /// Z/p; a caller bug unless `p` is a prime below 2^31.
    pub(super) fn new(p: u64) -> Zp {
        debug_assert!(p < 1 << 31 && is_prime(p));
        Zp { p, p2: p * p, magic: u64::MAX / p }
    }
    /// `v mod p` for `v < p²` (below 2^62) by Barrett reduction: the
    /// quotient estimate `⌊v·magic / 2^64⌋` is `q` or `q − 1`, so one
    /// conditional subtraction corrects it (no division instruction in the
    /// elimination's inner loop).
    #[inline]
    pub(super) fn reduce(&self, v: u64) -> u64 {
        debug_assert!(v < self.p2);
        let q = ((v as u128 * self.magic as u128) >> 64) as u64;
        let r = v - q * self.p;
        if r >= self.p {
            r - self.p
        } else {
            r
        }
    }
    /// The modulus.
    pub(super) fn modulus(&self) -> u64 {
        self.p
    }
    #[inline]
    pub(super) fn mul(&self, a: u64, b: u64) -> u64 {
        a * b % self.p
    }
    /// `1 / a` for `a ≠ 0` (Fermat).
    pub(super) fn inv(&self, a: u64) -> u64 {
        let (mut base, mut e, mut acc) = (a % self.p, self.p - 2, 1u64);
        while e > 0 {
            if e & 1 == 1 {
                acc = self.mul(acc, base);
            }
            base = self.mul(base, base);
            e >>= 1;
        }
        acc
    }
}

/// Whether `n` is prime (trial division; `n < 2^32`).
pub(super) fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut d = 2u64;
    while d * d <= n {
        if n.is_multiple_of(d) {
            return false;
        }
        d += if d == 2 { 1 } else { 2 };
    }
    true
}

/// The primes below 2^31, descending (the moduli of the multi-modular
/// computation).
pub(super) fn primes() -> impl Iterator<Item = u64> {
    (3u64..(1 << 31)).rev().filter(|&n| n % 2 == 1 && is_prime(n))
}

/// Field-wise operations on packed monomials of one layout.
#[derive(Clone, Copy, Debug)]
pub(super) struct Monos {
    lay: Layout,
    order: Order,
    /// Bits of the divisibility mask per variable.
    mask_per_var: u32,
}

impl Monos {
    pub(super) fn new(lay: Layout, order: Order) -> Monos {
        let mask_per_var = if lay.n == 0 { 0 } else { (64 / lay.n as u32).clamp(1, 8) };
        Monos { lay, order, mask_per_var }
    }
    #[inline]
    fn field(&self, m: Mono, i: usize) -> u64 {
        self.lay.exp(m, i) as u64
    }
    #[inline]
    fn shift(&self, i: usize) -> u32 {
        128 - self.lay.bits * (i as u32 + 1)
    }
    /// Least common multiple.
    pub(super) fn lcm(&self, a: Mono, b: Mono) -> Mono {
        let mut w = 0u128;
        for i in 0..self.lay.n {
            w |= (self.field(a, i).max(self.field(b, i)) as u128) << self.shift(i);
        }
        Mono(w)
    }
    /// Whether no variable occurs in both.
    pub(super) fn coprime(&self, a: Mono, b: Mono) -> bool {
        (0..self.lay.n).all(|i| self.field(a, i) == 0 || self.field(b, i) == 0)
    }
    /// Whether `a` divides `b`.
    #[inline]
    pub(super) fn divides(&self, a: Mono, b: Mono) -> bool {
        self.lay.divides(a, b)
    }
    /// Total degree.
    #[inline]
    pub(super) fn degree(&self, m: Mono) -> u64 {
        self.lay.degree(m)
    }
    /// A divisibility mask: bit `(i, t)` says that exponent `i` exceeds `t`.
    /// If `mask(a) & !mask(b) != 0` then `a` does not divide `b`.
    #[inline]
    pub(super) fn mask(&self, m: Mono) -> u64 {
        let k = self.mask_per_var;
        let mut out = 0u64;
        for i in 0..self.lay.n.min(64) {
            let e = self.field(m, i).min(k as u64) as u32;
            if e > 0 {
                out |= ((1u64 << e) - 1) << (i as u32 * k);
            }
        }
        out
    }
    /// Compare in the order.
    #[inline]
    pub(super) fn cmp(&self, a: Mono, b: Mono) -> std::cmp::Ordering {
        self.lay.cmp(self.order, a, b)
    }
    /// Sort monomials descending in the order.
    pub(super) fn sort_desc(&self, v: &mut [(Mono, u32)]) {
        match self.order {
            Order::Lex => v.sort_unstable_by_key(|x| std::cmp::Reverse(x.0)),
            Order::Grevlex => {
                // Key: (degree, then the exponents from the last variable on,
                // complemented, so that a smaller last exponent is larger).
                let max = self.lay.max_exp();
                let key = |m: Mono| {
                    let mut w = 0u128;
                    for i in 0..self.lay.n {
                        let e = self.field(m, self.lay.n - 1 - i);
                        w |= ((max - e) as u128) << self.shift(i);
                    }
                    (self.degree(m), w)
                };
                let mut keyed: Vec<((u64, u128), (Mono, u32))> = v.iter().map(|&x| (key(x.0), x)).collect();
                keyed.sort_unstable_by_key(|x| std::cmp::Reverse(x.0));
                for (slot, (_, x)) in v.iter_mut().zip(keyed) {
                    *slot = x;
                }
            }
            Order::Block { .. } => v.sort_unstable_by(|x, y| self.cmp(y.0, x.0)),
        }
    }
}

/// FxHash-style hasher for packed monomials.
#[derive(Default)]
pub(super) struct MonoHasher(u64);

impl Hasher for MonoHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_u128(&mut self, i: u128) {
        self.write_u64(i as u64);
        self.write_u64((i >> 64) as u64);
    }
}

pub(super) type MonoMap = HashMap<u128, u32, BuildHasherDefault<MonoHasher>>;

/// A basis element: monic terms, its leading monomial, mask and degree.
#[derive(Clone, Debug)]
struct Elem {
    lm: Mono,
    mask: u64,
    /// Largest total degree of a term.
    top: u64,
    /// Largest exponent of each variable.
    max_exps: Vec<u32>,
    terms: Terms,
    /// The residues of `terms`, contiguous (the coefficients of every
    /// matrix row made from this element, borrowed, not copied).
    coefs: Vec<u64>,
}

/// A row to reduce: the terms of a basis element from index `from` on,
/// multiplied by `shift`.
#[derive(Clone, Copy, Debug)]
struct Todo {
    elem: u32,
    shift: Mono,
    from: usize,
}

/// A critical pair with the lcm of the leading monomials and its degree.
#[derive(Clone, Copy, Debug)]
struct Pair {
    i: u32,
    j: u32,
    lcm: Mono,
    deg: u64,
}

/// A sparse matrix row: column indices ascending (monomials descending)
/// and residues.
struct Row<'a> {
    cols: Vec<u32>,
    coefs: std::borrow::Cow<'a, [u64]>,
}

/// The state of one computation modulo `p`.
struct State<'a> {
    mo: Monos,
    zp: Zp,
    elems: Vec<Elem>,
    active: Vec<bool>,
    pairs: Vec<Pair>,
    meter: &'a mut Meter,
    vars: &'a [String],
}

/// The reduced Gröbner basis modulo `p` of the ideal generated by `gens`
/// (nonzero, terms descending in `mo`'s order, residues in `1..p`).
/// `[1]` for the unit ideal. Errors only when `meter` runs out.
/// `vars` names the variables for an exponent-overflow error.
pub(super) fn reduced_basis(
    mo: Monos,
    zp: Zp,
    gens: &[Terms],
    vars: &[String],
    meter: &mut Meter,
) -> Result<Vec<Terms>> {
    let mut st = State { mo, zp, elems: Vec::new(), active: Vec::new(), pairs: Vec::new(), meter, vars };
    let mut inputs: Vec<Terms> = gens.iter().filter(|g| !g.is_empty()).map(|g| st.monic(g.clone())).collect();
    inputs.sort_by(|a, b| mo.cmp(a[0].0, b[0].0));
    for g in inputs {
        if st.add(g) {
            return Ok(vec![vec![(Mono(0), 1)]]);
        }
    }
    while !st.pairs.is_empty() {
        st.meter.time()?;
        let d = st.pairs.iter().map(|p| p.deg).min().expect("pairs are not empty");
        let (sel, rest): (Vec<Pair>, Vec<Pair>) = st.pairs.iter().partition(|p| p.deg == d);
        st.pairs = rest;
        for _ in &sel {
            st.meter.pair()?;
        }
        let mut new = st.step(&sel)?;
        // Largest leading monomial first, so that a later element whose
        // leading monomial divides it retires it from the active basis.
        new.sort_by(|a, b| mo.cmp(b[0].0, a[0].0));
        for h in new {
            st.meter.terms(h.len())?;
            if st.add(h) {
                return Ok(vec![vec![(Mono(0), 1)]]);
            }
        }
        st.meter.basis(st.active.iter().filter(|a| **a).count())?;
    }
    st.finish()
}

impl State<'_> {
    fn monic(&self, mut g: Terms) -> Terms {
        let inv = self.zp.inv(g[0].1);
        if inv != 1 {
            for t in g.iter_mut() {
                t.1 = self.zp.mul(t.1, inv);
            }
        }
        g
    }

    /// Add a monic element; whether it is a constant (the unit ideal).
    fn add(&mut self, terms: Terms) -> bool {
        let lm = terms[0].0;
        if lm.0 == 0 {
            return true;
        }
        let lay = self.mo.lay;
        let top = terms.iter().map(|t| lay.degree(t.0)).max().unwrap_or(0);
        let max_exps = (0..lay.n).map(|i| terms.iter().map(|t| lay.exp(t.0, i)).max().unwrap_or(0)).collect();
        let coefs = terms.iter().map(|t| t.1).collect();
        let h = Elem { lm, mask: self.mo.mask(lm), top, max_exps, terms, coefs };
        self.update(h);
        false
    }

    /// Becker–Weispfenning UPDATE with the Gebauer–Möller criteria.
    fn update(&mut self, h: Elem) {
        let mo = self.mo;
        let t = self.elems.len() as u32;
        let lh = h.lm;
        let cands: Vec<(Pair, bool)> = (0..self.elems.len())
            .filter(|&i| self.active[i])
            .map(|i| {
                let g = &self.elems[i];
                let lcm = mo.lcm(g.lm, lh);
                (Pair { i: i as u32, j: t, lcm, deg: mo.degree(lcm) }, mo.coprime(g.lm, lh))
            })
            .collect();
        let mut kept: Vec<(Pair, bool)> = Vec::new();
        for (idx, &(p, cop)) in cands.iter().enumerate() {
            let dominated = cands[idx + 1..].iter().chain(kept.iter()).any(|(q, _)| mo.divides(q.lcm, p.lcm));
            if cop || !dominated {
                kept.push((p, cop));
            }
        }
        let elems = &self.elems;
        self.pairs.retain(|p| {
            !mo.divides(lh, p.lcm)
                || mo.lcm(elems[p.i as usize].lm, lh) == p.lcm
                || mo.lcm(elems[p.j as usize].lm, lh) == p.lcm
        });
        self.pairs.extend(kept.into_iter().filter(|(_, cop)| !cop).map(|(p, _)| p));
        for i in 0..self.elems.len() {
            if self.active[i] && (h.mask & !self.elems[i].mask) == 0 && mo.divides(lh, self.elems[i].lm) {
                self.active[i] = false;
            }
        }
        self.elems.push(h);
        self.active.push(true);
    }

    fn active_ids(&self) -> Vec<u32> {
        (0..self.elems.len() as u32).filter(|&i| self.active[i as usize]).collect()
    }

    /// One F4 round on the selected pairs: the new basis elements.
    /// Check that `t * g` keeps every exponent in its field.
    fn check(&self, g: &Elem, t: Mono) -> Result<()> {
        let lay = self.mo.lay;
        if lay.degree(t) + g.top <= lay.max_exp() {
            return Ok(());
        }
        for (i, &m) in g.max_exps.iter().enumerate() {
            let d = lay.exp(t, i) as u64 + m as u64;
            if d > lay.max_exp() {
                return Err(Error::ExponentOverflow { var: self.vars[i].clone(), degree: d, max: lay.max_exp() });
            }
        }
        Ok(())
    }

    fn step(&self, sel: &[Pair]) -> Result<Vec<Terms>> {
        let mut specs: Vec<(u32, u128)> = Vec::with_capacity(2 * sel.len());
        for p in sel {
            for e in [p.i, p.j] {
                specs.push((e, p.lcm.0 - self.elems[e as usize].lm.0));
            }
        }
        specs.sort_unstable();
        specs.dedup();
        // The first row reaching a leading monomial is its pivot; the
        // others are reduced.
        let mut leads: MonoMap = MonoMap::default();
        let mut initial = Vec::new();
        let mut todo = Vec::new();
        for &(e, t) in &specs {
            let lead = self.elems[e as usize].lm.0 + t;
            if let std::collections::hash_map::Entry::Vacant(v) = leads.entry(lead) {
                v.insert(0);
                initial.push((e, Mono(t)));
            } else {
                let g = &self.elems[e as usize];
                self.check(g, Mono(t))?;
                todo.push(Todo { elem: e, shift: Mono(t), from: 0 });
            }
        }
        self.reduce_rows(&self.active_ids(), initial, todo, true)
    }

    /// Reduce the rows `todo` by the pivots `initial` (basis element,
    /// multiplier) and by reducer rows of `reducers` found by symbolic
    /// preprocessing. With `echelon`, every nonzero reduced row is made
    /// monic and becomes a pivot for the rows after it; the nonzero rows are
    /// returned. Without, the fully reduced rows are returned as they are
    /// (one per input, possibly empty).
    fn reduce_rows(
        &self,
        reducers: &[u32],
        initial: Vec<(u32, Mono)>,
        todo: Vec<Todo>,
        echelon: bool,
    ) -> Result<Vec<Terms>> {
        let mo = self.mo;
        let mut col_of = MonoMap::default();
        let mut monos: Vec<Mono> = Vec::new();
        // Pivot row spec per column (index into `pivspecs`), NONE if none.
        const NONE: u32 = u32::MAX;
        let mut piv: Vec<u32> = Vec::new();
        let mut queue: Vec<u32> = Vec::new();
        let mut id = |m: Mono, monos: &mut Vec<Mono>, piv: &mut Vec<u32>, queue: &mut Vec<u32>| -> u32 {
            *col_of.entry(m.0).or_insert_with(|| {
                let c = monos.len() as u32;
                monos.push(m);
                piv.push(NONE);
                queue.push(c);
                c
            })
        };
        let mut pivspecs: Vec<(u32, Mono, Vec<u32>)> = Vec::new();
        for (e, t) in initial {
            let g = &self.elems[e as usize];
            self.check(g, t)?;
            let cols: Vec<u32> =
                g.terms.iter().map(|&(m, _)| id(Mono(m.0 + t.0), &mut monos, &mut piv, &mut queue)).collect();
            piv[cols[0] as usize] = pivspecs.len() as u32;
            pivspecs.push((e, t, cols));
        }
        let todo_cols: Vec<Vec<u32>> = todo
            .iter()
            .map(|r| {
                let g = &self.elems[r.elem as usize];
                g.terms[r.from..]
                    .iter()
                    .map(|&(m, _)| id(Mono(m.0 + r.shift.0), &mut monos, &mut piv, &mut queue))
                    .collect()
            })
            .collect();
        let masks: Vec<u64> = reducers.iter().map(|&r| self.elems[r as usize].mask).collect();
        let mut popped = 0u32;
        while let Some(c) = queue.pop() {
            // The clock is read every few thousand columns and rows: a
            // large matrix must not outlast the time limit.
            popped = popped.wrapping_add(1);
            if popped.is_multiple_of(4096) {
                self.meter.time()?;
            }
            if piv[c as usize] != NONE {
                continue;
            }
            let m = monos[c as usize];
            let mm = mo.mask(m);
            let mut best: Option<u32> = None;
            for (k, &r) in reducers.iter().enumerate() {
                if masks[k] & !mm != 0 {
                    continue;
                }
                let g = &self.elems[r as usize];
                if mo.divides(g.lm, m) && best.is_none_or(|b| g.terms.len() < self.elems[b as usize].terms.len()) {
                    best = Some(r);
                }
            }
            if let Some(r) = best {
                let g = &self.elems[r as usize];
                let t = Mono(m.0 - g.lm.0);
                self.check(g, t)?;
                let mut cols = Vec::with_capacity(g.terms.len());
                cols.push(c);
                for &(gm, _) in &g.terms[1..] {
                    cols.push(id(Mono(gm.0 + t.0), &mut monos, &mut piv, &mut queue));
                }
                piv[c as usize] = pivspecs.len() as u32;
                pivspecs.push((r, t, cols));
            }
        }
        // Columns descending in the order.
        let ncols = monos.len();
        let mut sorted: Vec<(Mono, u32)> = monos.iter().enumerate().map(|(i, &m)| (m, i as u32)).collect();
        mo.sort_desc(&mut sorted);
        let mut new_of = vec![0u32; ncols];
        for (pos, &(_, old)) in sorted.iter().enumerate() {
            new_of[old as usize] = pos as u32;
        }
        let mut pivots: Vec<Option<Row>> = (0..ncols).map(|_| None).collect();
        for (e, _, mut cols) in pivspecs {
            for c in cols.iter_mut() {
                *c = new_of[*c as usize];
            }
            let lead = cols[0] as usize;
            pivots[lead] = Some(Row { cols, coefs: std::borrow::Cow::Borrowed(&self.elems[e as usize].coefs) });
        }
        let mut rows: Vec<(usize, Row)> = todo
            .iter()
            .zip(todo_cols)
            .enumerate()
            .map(|(k, (r, mut cols))| {
                for c in cols.iter_mut() {
                    *c = new_of[*c as usize];
                }
                let coefs = std::borrow::Cow::Borrowed(&self.elems[r.elem as usize].coefs[r.from..]);
                (k, Row { cols, coefs })
            })
            .collect();
        if echelon {
            rows.sort_by_key(|(_, r)| r.cols.first().copied().unwrap_or(u32::MAX));
        }
        let (p, p2) = (self.zp.p, self.zp.p2);
        let mut acc = vec![0u64; ncols];
        let mut out: Vec<Terms> = if echelon { Vec::new() } else { vec![Vec::new(); rows.len()] };
        for (k, row) in rows {
            if k.is_multiple_of(64) {
                self.meter.time()?;
            }
            let Some(&first) = row.cols.first() else { continue };
            for (&c, &v) in row.cols.iter().zip(row.coefs.iter()) {
                acc[c as usize] = v;
            }
            let mut res_cols: Vec<u32> = Vec::new();
            let mut res_coefs: Vec<u64> = Vec::new();
            for c in first as usize..ncols {
                let v = acc[c];
                if v == 0 {
                    continue;
                }
                acc[c] = 0;
                let v = self.zp.reduce(v);
                if v == 0 {
                    continue;
                }
                match &pivots[c] {
                    Some(r) => {
                        let mult = p - v;
                        for (&rc, &rv) in r.cols[1..].iter().zip(&r.coefs[1..]) {
                            let x = &mut acc[rc as usize];
                            *x += mult * rv;
                            if *x >= p2 {
                                *x -= p2;
                            }
                        }
                    }
                    None => {
                        res_cols.push(c as u32);
                        res_coefs.push(v);
                    }
                }
            }
            if res_cols.is_empty() {
                continue;
            }
            if echelon {
                let inv = self.zp.inv(res_coefs[0]);
                for v in res_coefs.iter_mut() {
                    *v = self.zp.mul(*v, inv);
                }
                let terms: Terms = res_cols.iter().zip(&res_coefs).map(|(&c, &v)| (sorted[c as usize].0, v)).collect();
                let lead = res_cols[0] as usize;
                pivots[lead] = Some(Row { cols: res_cols, coefs: std::borrow::Cow::Owned(res_coefs) });
                out.push(terms);
            } else {
                out[k] = res_cols.iter().zip(&res_coefs).map(|(&c, &v)| (sorted[c as usize].0, v)).collect();
            }
        }
        Ok(out)
    }

    /// Minimalise and interreduce the active basis.
    fn finish(self) -> Result<Vec<Terms>> {
        let mo = self.mo;
        let mut all = self.active_ids();
        all.sort_by(|&a, &b| mo.cmp(self.elems[a as usize].lm, self.elems[b as usize].lm));
        let mut minimal: Vec<u32> = Vec::with_capacity(all.len());
        for g in all {
            let (lm, mask) = (self.elems[g as usize].lm, self.elems[g as usize].mask);
            if minimal.iter().all(|&k| {
                let e = &self.elems[k as usize];
                e.mask & !mask != 0 || !mo.divides(e.lm, lm)
            }) {
                minimal.push(g);
            }
        }
        let tails: Vec<Todo> = minimal.iter().map(|&g| Todo { elem: g, shift: Mono(0), from: 1 }).collect();
        let reduced = self.reduce_rows(&minimal, Vec::new(), tails, false)?;
        let mut out: Vec<Terms> = minimal
            .iter()
            .zip(reduced)
            .map(|(&g, tail)| {
                let mut t = Vec::with_capacity(tail.len() + 1);
                t.push((self.elems[g as usize].lm, 1));
                t.extend(tail);
                t
            })
            .collect();
        out.sort_by(|a, b| mo.cmp(b[0].0, a[0].0));
        Ok(out)
    }
}
