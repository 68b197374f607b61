//! Polynomial multiplication, the hot path of the engine.
//!
//! The product `a * b` of two canonical polynomials (terms strictly
//! descending, no zero coefficients) is returned in the same canonical form.
//!
//! Representation, chosen by benchmark (Fateman's `p * (p + 1)`):
//!
//! * **Coefficients.** When every coefficient of both factors is a machine
//!   integer ([`Ring::to_small_int`]) and the a-priori bound
//!   `max|a| * max|b| * min(#a, #b) < 2^127` holds, the products are
//!   accumulated exactly in `i128` and converted back once per output term
//!   with [`Ring::from_i128`]. Otherwise the coefficient ring's own
//!   `mul_add_assign` accumulates (the generic path).
//! * **Accumulation.** The variables split into *outer* ones (leading) and
//!   *inner* ones (trailing) such that the dense Kronecker box of the inner
//!   variables, `prod (deg_i a + deg_i b + 1)`, fits in cache. Terms are
//!   grouped by their outer monomial; for every outer monomial of the
//!   product, all pairs of groups that reach it are multiplied into one dense
//!   buffer indexed by the Kronecker substitution of the inner exponents,
//!   which is then scanned in descending order. Under lex this yields the
//!   terms already sorted; under grevlex one final sort follows. When the
//!   product is too sparse for dense buffers, a hash map accumulates.
//!
//! [`mul_naive`] stays as the reference for differential tests.

use super::mono::{Layout, Mono};
use super::ring::{Poly, PolyRing, ProductItem};
use crate::field::Ring;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Largest number of slots of the dense inner buffer (tuned on Fateman).
const INNER_BUDGET: u64 = 1 << 14;
/// Below this many term products the plain sort-and-combine path is used.
const SMALL_PRODUCTS: usize = 64;

/// `a * b` without the overflow check (the caller has run
/// [`PolyRing::check_mul`]).
pub(crate) fn mul_unchecked<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Poly<R::Elem> {
    if a.is_zero() || b.is_zero() {
        return Poly::zero();
    }
    // Make `a` the longer factor.
    let (a, b) = if a.nterms() >= b.nterms() { (a, b) } else { (b, a) };
    let k = ring.coeff();
    if b.nterms() == 1 {
        return mul_term(ring, a, b.terms[0].0, &b.terms[0].1);
    }
    let products = a.nterms().saturating_mul(b.nterms());
    if products <= SMALL_PRODUCTS {
        let mut terms = Vec::with_capacity(products);
        for (ma, ca) in a.terms() {
            for (mb, cb) in b.terms() {
                terms.push((Mono(ma.0 + mb.0), k.mul(ca, cb)));
            }
        }
        return ring.from_packed(terms);
    }
    if let (Some(ia), Some(ib)) = (small_ints(k, a), small_ints(k, b)) {
        if fits_i128(&ia, &ib) {
            let kern = IntKernel { ring: k };
            return multiply(ring, &kern, a, &ia, b, &ib);
        }
    }
    let ca: Vec<R::Elem> = a.terms.iter().map(|(_, c)| c.clone()).collect();
    let cb: Vec<R::Elem> = b.terms.iter().map(|(_, c)| c.clone()).collect();
    multiply(ring, &GenKernel { ring: k }, a, &ca, b, &cb)
}

/// `a * (m, c)`: multiplying by one term keeps the order (monomial orders
/// are compatible with multiplication).
fn mul_term<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, m: Mono, c: &R::Elem) -> Poly<R::Elem> {
    let k = ring.coeff();
    let one = k.is_one(c);
    let terms = a
        .terms
        .iter()
        .map(|(ma, ca)| (Mono(ma.0 + m.0), if one { ca.clone() } else { k.mul(ca, c) }))
        .filter(|(_, x)| !k.is_zero(x))
        .collect();
    Poly { terms }
}

/// The coefficients of `p` as machine integers, if they all are.
fn small_ints<R: Ring>(k: &R, p: &Poly<R::Elem>) -> Option<Vec<i64>> {
    p.terms.iter().map(|(_, c)| k.to_small_int(c)).collect()
}

/// Whether every partial sum of products of coefficients of `a` and `b`
/// is below `2^127` in absolute value: `max|a| * max|b| * min(#a, #b)`.
/// Each output coefficient is a sum of at most `min(#a, #b)` products.
fn fits_i128(a: &[i64], b: &[i64]) -> bool {
    let bits = |v: &[i64]| 64 - v.iter().map(|x| x.unsigned_abs()).max().unwrap_or(0).leading_zeros();
    let len = a.len().min(b.len()) as u64;
    let len_bits = 64 - len.leading_zeros();
    bits(a) + bits(b) + len_bits <= 127
}

/// The coefficient arithmetic of one product: how an accumulator slot is
/// zeroed, fed and turned back into a ring element.
trait Kernel<R: Ring> {
    /// Input coefficient.
    type C: Sync + Clone;
    /// Accumulator slot.
    type S: Clone;
    fn zero(&self) -> Self::S;
    fn fma(&self, s: &mut Self::S, a: &Self::C, b: &Self::C);
    fn is_zero(&self, s: &Self::S) -> bool;
    /// The element in `s`, leaving `s` zero.
    fn take(&self, s: &mut Self::S) -> R::Elem;
    /// The product of two runs of consecutive inner offsets, added into
    /// `dst` (of length `a.len() + b.len() - 1`): `dst[i + j] += a[i]·b[j]`,
    /// row by row (contiguous slices: no offset table, no index check per
    /// product, and the updates of a row independent of one another).
    #[inline]
    fn convolve(&self, dst: &mut [Self::S], a: &[Self::C], b: &[Self::C]) {
        for (i, c) in a.iter().enumerate() {
            for (s, d) in dst[i..].iter_mut().zip(b) {
                self.fma(s, c, d);
            }
        }
    }
}

/// Exact `i128` accumulation of products of `i64` coefficients.
struct IntKernel<'a, R> {
    ring: &'a R,
}

impl<R: Ring> Kernel<R> for IntKernel<'_, R> {
    type C = i64;
    type S = i128;
    #[inline]
    fn zero(&self) -> i128 {
        0
    }
    #[inline(always)]
    fn fma(&self, s: &mut i128, a: &i64, b: &i64) {
        *s += *a as i128 * *b as i128;
    }
    #[inline]
    fn is_zero(&self, s: &i128) -> bool {
        *s == 0
    }
    fn take(&self, s: &mut i128) -> R::Elem {
        let v = std::mem::take(s);
        self.ring.from_i128(v)
    }
}

/// Accumulation in the coefficient ring itself.
struct GenKernel<'a, R> {
    ring: &'a R,
}

impl<R: Ring> Kernel<R> for GenKernel<'_, R> {
    type C = R::Elem;
    type S = R::Elem;
    fn zero(&self) -> R::Elem {
        self.ring.zero()
    }
    #[inline]
    fn fma(&self, s: &mut R::Elem, a: &R::Elem, b: &R::Elem) {
        self.ring.mul_add_assign(s, a, b);
    }
    fn is_zero(&self, s: &R::Elem) -> bool {
        self.ring.is_zero(s)
    }
    fn take(&self, s: &mut R::Elem) -> R::Elem {
        std::mem::replace(s, self.ring.zero())
    }
}

/// A group of terms sharing one outer monomial: inner Kronecker offsets and
/// the coefficients, side by side (contiguous, so that the inner loop of the
/// dense kernel reads two arrays in step and no index table).
struct Group<C> {
    outer: u128,
    /// Inner offsets, ascending.
    offs: Vec<u32>,
    coefs: Vec<C>,
    min: u32,
    max: u32,
    /// Maximal runs of consecutive offsets: (first index, length).
    runs: Vec<(u32, u32)>,
}

impl<C> Group<C> {
    /// Sort the terms by offset and find the runs of consecutive offsets.
    fn finish(&mut self) {
        if !self.offs.windows(2).all(|w| w[0] < w[1]) {
            let mut both: Vec<(u32, C)> = self.offs.drain(..).zip(self.coefs.drain(..)).collect();
            both.sort_unstable_by_key(|x| x.0);
            (self.offs, self.coefs) = both.into_iter().unzip();
        }
        self.runs.clear();
        let mut start = 0;
        for j in 1..=self.offs.len() {
            if j == self.offs.len() || self.offs[j] != self.offs[j - 1] + 1 {
                self.runs.push((start as u32, (j - start) as u32));
                start = j;
            }
        }
    }
}

/// The split of the variables into outer and inner ones, and the Kronecker
/// strides of the inner box.
struct Split {
    lay: Layout,
    /// First inner variable.
    s: usize,
    strides: Vec<u64>,
    dims: Vec<u64>,
    boxsize: u64,
    outer_mask: u128,
}

impl Split {
    fn new(lay: Layout, deg_a: &[u32], deg_b: &[u32]) -> Split {
        let n = lay.n;
        let dims: Vec<u64> = (0..n).map(|i| deg_a[i] as u64 + deg_b[i] as u64 + 1).collect();
        // Smallest s with prod_{i >= s} dims[i] <= budget.
        let mut s = n;
        let mut boxsize = 1u64;
        while s > 0 && boxsize.saturating_mul(dims[s - 1]) <= INNER_BUDGET {
            s -= 1;
            boxsize *= dims[s];
        }
        let mut strides = vec![0u64; n];
        let mut st = 1u64;
        for i in (s..n).rev() {
            strides[i] = st;
            st *= dims[i];
        }
        let used = lay.bits as usize * s;
        let outer_mask = if used == 0 { 0 } else { !0u128 << (128 - used.min(128)) };
        Split { lay, s, strides, dims, boxsize, outer_mask }
    }
    /// Every variable inner, with the given box dimensions (for
    /// [`sum_of_products_unchecked`]).
    fn full(lay: Layout, dims: &[u64]) -> Split {
        let mut strides = vec![0u64; lay.n];
        let mut st = 1u64;
        for i in (0..lay.n).rev() {
            strides[i] = st;
            st *= dims[i];
        }
        Split { lay, s: 0, strides, dims: dims.to_vec(), boxsize: st, outer_mask: 0 }
    }
    #[inline]
    fn offset(&self, m: Mono) -> u32 {
        (self.s..self.lay.n).map(|i| self.lay.exp(m, i) as u64 * self.strides[i]).sum::<u64>() as u32
    }
    /// The inner monomial of the box slot `idx` (decoded when a slot is
    /// emitted: most boxes of small products are sparsely filled, and a
    /// table of every slot cost more than the product).
    #[inline]
    fn inner_mono(&self, idx: u32) -> u128 {
        let mut r = idx as u64;
        let mut w = 0u128;
        for i in (self.s..self.lay.n).rev() {
            let d = self.dims[i];
            w |= ((r % d) as u128) << self.lay.shift(i);
            r /= d;
        }
        w
    }
    fn groups<E, C: Clone>(&self, p: &Poly<E>, cs: &[C]) -> Vec<Group<C>> {
        let mut keyed: Vec<(u128, u32, u32)> =
            p.terms.iter().enumerate().map(|(j, (m, _))| (m.0 & self.outer_mask, self.offset(*m), j as u32)).collect();
        // Terms are descending, so the outer parts already come in runs
        // descending under lex; sort only when they do not.
        if !keyed.windows(2).all(|w| w[0].0 >= w[1].0) {
            keyed.sort_unstable_by(|x, y| y.0.cmp(&x.0).then(x.1.cmp(&y.1)));
        }
        let mut groups: Vec<Group<C>> = Vec::new();
        for (outer, off, j) in keyed {
            let c = cs[j as usize].clone();
            match groups.last_mut() {
                Some(g) if g.outer == outer => {
                    g.offs.push(off);
                    g.coefs.push(c);
                    g.min = g.min.min(off);
                    g.max = g.max.max(off);
                }
                _ => {
                    groups.push(Group { outer, offs: vec![off], coefs: vec![c], min: off, max: off, runs: Vec::new() })
                }
            }
        }
        for g in &mut groups {
            g.finish();
        }
        groups
    }
}

/// Degree of `p` in each variable.
fn degrees<E>(lay: Layout, p: &Poly<E>) -> Vec<u32> {
    let mut d = vec![0u32; lay.n];
    for (m, _) in p.terms() {
        for (i, di) in d.iter_mut().enumerate() {
            *di = (*di).max(lay.exp(*m, i));
        }
    }
    d
}

/// The product with the grouped dense kernel, or the hash kernel when the
/// product is too sparse for dense buffers.
fn multiply<R: Ring, K: Kernel<R>>(
    ring: &PolyRing<R>,
    kern: &K,
    a: &Poly<R::Elem>,
    ca: &[K::C],
    b: &Poly<R::Elem>,
    cb: &[K::C],
) -> Poly<R::Elem> {
    let lay = ring.layout();
    let split = Split::new(lay, &degrees(lay, a), &degrees(lay, b));
    let ga = split.groups(a, ca);
    let gb = split.groups(b, cb);
    let products = (a.nterms() * b.nterms()) as u64;
    let pairs = (ga.len() * gb.len()) as u64;
    // Dense pays when groups are substantial and buffers are well filled.
    let dense =
        pairs.saturating_mul(8) <= products && pairs.saturating_mul(split.boxsize) <= products.saturating_mul(64);
    let terms = if dense { dense_kernel(kern, &split, &ga, &gb) } else { hash_kernel(kern, a, ca, b, cb) };
    let mut poly = Poly { terms };
    if !(dense && ring.order() == super::mono::Order::Lex) {
        poly.terms.sort_unstable_by(|x, y| ring.cmp_mono(y.0, x.0));
    }
    poly
}

fn dense_kernel<R: Ring, K: Kernel<R>>(
    kern: &K,
    split: &Split,
    ga: &[Group<K::C>],
    gb: &[Group<K::C>],
) -> Vec<(Mono, R::Elem)> {
    // Pairs of groups by the outer monomial they reach, descending.
    let mut pairs: Vec<(u128, u32, u32)> = Vec::with_capacity(ga.len() * gb.len());
    for (i, x) in ga.iter().enumerate() {
        for (j, y) in gb.iter().enumerate() {
            pairs.push((x.outer + y.outer, i as u32, j as u32));
        }
    }
    pairs.sort_unstable_by_key(|x| std::cmp::Reverse(x.0));
    let mut buf: Vec<K::S> = vec![kern.zero(); split.boxsize as usize];
    let mut out = Vec::with_capacity(
        ga.iter().map(|g| g.offs.len()).sum::<usize>() + gb.iter().map(|g| g.offs.len()).sum::<usize>(),
    );
    // Runs pay when they are long on both sides (Fateman's groups are
    // triangles of the inner box: rows of consecutive offsets).
    let runs = |g: &[Group<K::C>]| {
        g.iter().map(|x| x.runs.len()).sum::<usize>() * 2 <= g.iter().map(|x| x.offs.len()).sum::<usize>()
    };
    let by_runs = runs(ga) && runs(gb);
    let mut start = 0;
    while start < pairs.len() {
        let key = pairs[start].0;
        let mut end = start;
        let (mut lo, mut hi) = (u32::MAX, 0u32);
        while end < pairs.len() && pairs[end].0 == key {
            let (x, jy) = (&ga[pairs[end].1 as usize], pairs[end].2 as usize);
            let y = &gb[jy];
            lo = lo.min(x.min + y.min);
            hi = hi.max(x.max + y.max);
            if by_runs {
                for &(ia, la) in &x.runs {
                    let (ia, la) = (ia as usize, la as usize);
                    let ca = &x.coefs[ia..ia + la];
                    for &(ib, lb) in &y.runs {
                        let (ib, lb) = (ib as usize, lb as usize);
                        let base = (x.offs[ia] + y.offs[ib]) as usize;
                        kern.convolve(&mut buf[base..base + la + lb - 1], ca, &y.coefs[ib..ib + lb]);
                    }
                }
            } else {
                for (&oa, c) in x.offs.iter().zip(&x.coefs) {
                    let row = &mut buf[oa as usize..];
                    for (&ob, d) in y.offs.iter().zip(&y.coefs) {
                        kern.fma(&mut row[ob as usize], c, d);
                    }
                }
            }
            end += 1;
        }
        for idx in (lo..=hi).rev() {
            let slot = &mut buf[idx as usize];
            if !kern.is_zero(slot) {
                let c = kern.take(slot);
                out.push((Mono(key + split.inner_mono(idx)), c));
            }
        }
        start = end;
    }
    out
}

/// FxHash-style hasher for packed monomials (plumbing: std's SipHash is
/// several times slower on `u128` keys).
#[derive(Default)]
struct MonoHasher(u64);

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

fn hash_kernel<R: Ring, K: Kernel<R>>(
    kern: &K,
    a: &Poly<R::Elem>,
    ca: &[K::C],
    b: &Poly<R::Elem>,
    cb: &[K::C],
) -> Vec<(Mono, R::Elem)> {
    let mut acc: HashMap<u128, K::S, BuildHasherDefault<MonoHasher>> = HashMap::default();
    for ((ma, _), x) in a.terms.iter().zip(ca) {
        for ((mb, _), y) in b.terms.iter().zip(cb) {
            let slot = acc.entry(ma.0 + mb.0).or_insert_with(|| kern.zero());
            kern.fma(slot, x, y);
        }
    }
    acc.into_iter().filter(|(_, s)| !kern.is_zero(s)).map(|(m, mut s)| (Mono(m), kern.take(&mut s))).collect()
}

/// `a^e` without the overflow check (the caller has checked degrees).
/// A single term is powered directly; otherwise repeated multiplication by
/// `a` (each step is a long-by-short product, faster than squaring for
/// sparse multivariate bases), with binary powering for large exponents.
pub(crate) fn pow_unchecked<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, e: u64) -> Poly<R::Elem> {
    let k = ring.coeff();
    if e == 0 {
        return ring.one();
    }
    if a.is_zero() {
        return Poly::zero();
    }
    if a.nterms() == 1 {
        let (m, c) = &a.terms[0];
        let c = k.pow(c, e);
        if k.is_zero(&c) {
            return Poly::zero();
        }
        return Poly { terms: vec![(Mono(m.0 * e as u128), c)] };
    }
    if e > 64 {
        let half = pow_unchecked(ring, a, e / 2);
        let sq = mul_unchecked(ring, &half, &half);
        return if e % 2 == 1 { mul_unchecked(ring, &sq, a) } else { sq };
    }
    let mut acc = a.clone();
    for _ in 1..e {
        acc = mul_unchecked(ring, &acc, a);
    }
    acc
}

/// The naive reference product: every pair of terms, hash accumulation.
pub fn mul_naive<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Poly<R::Elem> {
    if a.is_zero() || b.is_zero() {
        return Poly::zero();
    }
    let k = ring.coeff();
    let mut acc: HashMap<Mono, R::Elem> = HashMap::with_capacity(a.nterms() * b.nterms() / 2 + 1);
    for (ma, ca) in a.terms() {
        for (mb, cb) in b.terms() {
            let m = Mono(ma.0 + mb.0);
            match acc.get_mut(&m) {
                Some(c) => k.mul_add_assign(c, ca, cb),
                None => {
                    acc.insert(m, k.mul(ca, cb));
                }
            }
        }
    }
    ring.collect_hash(acc)
}

/// `Σ c_k · a_k · b_k` in one accumulator, without the overflow check (the
/// caller has run [`PolyRing::check_mul`] on every pair): no intermediate
/// product is sorted, merged or allocated. The residuals of the closed-form
/// proofs are such sums (one item per term of a quadratic condition).
///
/// When every scalar and coefficient is a machine integer and the sum of
/// the absolute values of all term products stays below `2^127`, the sum
/// is accumulated exactly in `i128` (in a dense Kronecker box when it is
/// not much larger than the number of term products, else a hash map);
/// otherwise in the coefficient ring itself.
pub(crate) fn sum_of_products_unchecked<R: Ring>(
    ring: &PolyRing<R>,
    items: &[ProductItem<'_, R::Elem>],
) -> Poly<R::Elem> {
    let k = ring.coeff();
    let items: Vec<&ProductItem<'_, R::Elem>> =
        items.iter().filter(|(c, a, b)| !k.is_zero(c) && !a.is_zero() && !b.is_zero()).collect();
    if items.is_empty() {
        return Poly::zero();
    }
    let lay = ring.layout();
    let products: u64 = items.iter().map(|(_, a, b)| (a.nterms() * b.nterms()) as u64).sum();
    let (polys, idx) = distinct(k, lay, &items);
    if let Some(ints) = sum_ints(k, &items, &polys, &idx) {
        let mut dims = vec![1u64; lay.n];
        for &(ia, ib) in &idx {
            let (da, db) = (&polys[ia].1, &polys[ib].1);
            for i in 0..lay.n {
                dims[i] = dims[i].max(da[i] as u64 + db[i] as u64 + 1);
            }
        }
        let boxsize = dims.iter().try_fold(1u64, |acc, &d| acc.checked_mul(d));
        let dense = boxsize.filter(|&s| s <= products.saturating_mul(4).max(64) && s <= 1 << 22);
        let mut terms: Vec<(Mono, R::Elem)> = match dense {
            Some(size) => {
                let split = Split::full(lay, &dims);
                let mut buf = vec![0i128; size as usize];
                // Kronecker offsets of every distinct polynomial, once.
                let offs: Vec<Vec<u32>> =
                    polys.iter().map(|(p, _, _)| p.terms.iter().map(|(m, _)| split.offset(*m)).collect()).collect();
                for (ca, &(ia, ib)) in ints.iter().zip(&idx) {
                    let cb = polys[ib].2.as_ref().expect("checked by sum_ints");
                    for (&oa, &x) in offs[ia].iter().zip(ca) {
                        let row = &mut buf[oa as usize..];
                        for (&o, &y) in offs[ib].iter().zip(cb) {
                            row[o as usize] += x * y as i128;
                        }
                    }
                }
                let mut out = Vec::new();
                for idx in (0..size as u32).rev() {
                    let v = buf[idx as usize];
                    if v != 0 {
                        out.push((Mono(split.inner_mono(idx)), k.from_i128(v)));
                    }
                }
                out
            }
            None => {
                let mut acc: HashMap<u128, i128, BuildHasherDefault<MonoHasher>> = HashMap::default();
                for ((ca, &(_, ib)), (_, a, b)) in ints.iter().zip(&idx).zip(&items) {
                    let cb = polys[ib].2.as_ref().expect("checked by sum_ints");
                    for ((ma, _), &x) in a.terms.iter().zip(ca) {
                        for ((mb, _), &y) in b.terms.iter().zip(cb) {
                            *acc.entry(ma.0 + mb.0).or_insert(0) += x * y as i128;
                        }
                    }
                }
                acc.into_iter().filter(|(_, v)| *v != 0).map(|(m, v)| (Mono(m), k.from_i128(v))).collect()
            }
        };
        // The dense scan descends in lex already.
        if !(dense.is_some() && ring.order() == super::mono::Order::Lex) {
            terms.sort_unstable_by(|x, y| ring.cmp_mono(y.0, x.0));
        }
        return Poly { terms };
    }
    let mut acc: HashMap<u128, R::Elem, BuildHasherDefault<MonoHasher>> = HashMap::default();
    for (c, a, b) in &items {
        for (ma, ca) in a.terms() {
            let x = k.mul(c, ca);
            for (mb, cb) in b.terms() {
                match acc.get_mut(&(ma.0 + mb.0)) {
                    Some(s) => k.mul_add_assign(s, &x, cb),
                    None => {
                        acc.insert(ma.0 + mb.0, k.mul(&x, cb));
                    }
                }
            }
        }
    }
    let mut terms: Vec<(Mono, R::Elem)> =
        acc.into_iter().filter(|(_, s)| !k.is_zero(s)).map(|(m, s)| (Mono(m), s)).collect();
    terms.sort_unstable_by(|x, y| ring.cmp_mono(y.0, x.0));
    Poly { terms }
}

/// For [`sum_of_products_unchecked`]: the distinct polynomials of the items
/// (by address: the residuals reuse each moved point in many items), with
/// their degrees and their coefficients as machine integers if they are, and
/// per item the indices of its two factors.
#[allow(clippy::type_complexity)]
fn distinct<'p, R: Ring>(
    k: &R,
    lay: Layout,
    items: &[&ProductItem<'p, R::Elem>],
) -> (Vec<(&'p Poly<R::Elem>, Vec<u32>, Option<Vec<i64>>)>, Vec<(usize, usize)>) {
    let mut polys: Vec<(&'p Poly<R::Elem>, Vec<u32>, Option<Vec<i64>>)> = Vec::new();
    let mut index = |p: &'p Poly<R::Elem>| match polys.iter().position(|(q, _, _)| std::ptr::eq(*q, p)) {
        Some(i) => i,
        None => {
            polys.push((p, degrees(lay, p), small_ints(k, p)));
            polys.len() - 1
        }
    };
    let idx = items.iter().map(|(_, a, b)| (index(a), index(b))).collect();
    (polys, idx)
}

/// For [`sum_of_products_unchecked`]: per item, the scalar times the
/// coefficients of `a` (as `i128`), when every scalar and coefficient is a
/// machine integer and `Σ |c|·max|a|·max|b|·min(#a, #b) < 2^127`.
#[allow(clippy::type_complexity)]
fn sum_ints<R: Ring>(
    k: &R,
    items: &[&ProductItem<'_, R::Elem>],
    polys: &[(&Poly<R::Elem>, Vec<u32>, Option<Vec<i64>>)],
    idx: &[(usize, usize)],
) -> Option<Vec<Vec<i128>>> {
    let mut total: u128 = 0;
    let mut out = Vec::with_capacity(items.len());
    let max = |v: &[i64]| v.iter().map(|x| x.unsigned_abs() as u128).max().unwrap_or(0);
    for ((c, a, b), &(ia, ib)) in items.iter().zip(idx) {
        let c = k.to_small_int(c)?;
        let ia = polys[ia].2.as_ref()?;
        let ib = polys[ib].2.as_ref()?;
        let len = a.nterms().min(b.nterms()) as u128;
        let bound = (c.unsigned_abs() as u128).checked_mul(max(ia))?.checked_mul(max(ib))?.checked_mul(len)?;
        total = total.checked_add(bound)?;
        if total >= 1u128 << 127 {
            return None;
        }
        out.push(ia.iter().map(|&x| x as i128 * c as i128).collect());
    }
    Some(out)
}
