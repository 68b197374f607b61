//! Images and Hensel lifting of multivariate polynomials modulo a
//! word-size prime `p`: the fast path of the squarefree decomposition by
//! lifting ([`super::multivariate`]), where the same work over Q spends
//! nearly all of a cold factorisation in big-rational arithmetic.
//!
//! Canonical form: a polynomial mod `p` is a list of packed terms
//! `(Mono, residue)` in the ring's layout, residues in `1..p`, in no
//! particular order; a series is as in [`super::multivariate`] with
//! residues (`comps[m]` maps each `y`-monomial of total degree `m` to a
//! dense polynomial in `x`, ascending, no trailing zero).
//!
//! **Nothing here is trusted.** An image mod `p` of full degree that is
//! squarefree proves the image over Q squarefree (a repeated factor over Q
//! stays repeated mod `p` when the degree does not drop). A lifted factor
//! is only a candidate: its coefficients are read as the symmetric
//! residues, which is right when they are below `p/2` in absolute value,
//! and the caller checks the product of the candidates against the input
//! exactly over Q before using them.

use crate::field::{BigInteger, RationalField, Ring};
use crate::poly::mono::{Layout, Mono};
use crate::poly::ring::{Poly, PolyRing};
use crate::poly::zp::{self, Zp};
use std::collections::BTreeMap;

/// A polynomial modulo `p` as packed terms (see the module documentation).
pub(super) type TermsP = Vec<(Mono, u64)>;

/// A truncated power series modulo `p` (see the module documentation).
type SerP = Vec<BTreeMap<Mono, Vec<u64>>>;

/// The residue of the rational `c` modulo `p`, or `None` when `p` divides
/// its denominator.
pub(super) fn elem_mod<Q: RationalField>(k: &Q, zp: &Zp, c: &Q::Elem) -> Option<u64> {
    let p = zp.modulus();
    if let Some(z) = k.to_int(c) {
        return Some(z.mod_u64(p));
    }
    let (n, d) = k.numer_denom(c);
    let dm = k.to_int(&d)?.mod_u64(p);
    if dm == 0 {
        return None;
    }
    Some(zp.mulm(k.to_int(&n)?.mod_u64(p), zp.invm(dm)))
}

/// The terms of `f` modulo `p`, or `None` when `p` divides a denominator.
pub(super) fn terms_mod<Q: RationalField>(ring: &PolyRing<Q>, zp: &Zp, f: &Poly<Q::Elem>) -> Option<TermsP> {
    let k = ring.coeff();
    let mut out = Vec::with_capacity(f.nterms());
    for (m, c) in f.terms() {
        let r = elem_mod(k, zp, c)?;
        if r != 0 {
            out.push((*m, r));
        }
    }
    Some(out)
}

/// The image `f(x, a)` modulo `p` as a dense polynomial in `x` (`point[x]`
/// unused); `degs[i]` bounds the exponents of variable `i` in `f`.
pub(super) fn image_mod(lay: &Layout, zp: &Zp, f: &TermsP, x: usize, point: &[u64], degs: &[u32]) -> Vec<u64> {
    let pows: Vec<Vec<u64>> = point
        .iter()
        .enumerate()
        .map(|(i, &a)| {
            let d = if i == x { 0 } else { degs[i] as usize };
            std::iter::successors(Some(1u64), |&q| Some(zp.mulm(q, a))).take(d + 1).collect()
        })
        .collect();
    let mut out = vec![0u64; degs[x] as usize + 1];
    for &(m, c) in f {
        let mut t = c;
        for (i, pw) in pows.iter().enumerate() {
            if i != x {
                let e = lay.exp(m, i) as usize;
                if e > 0 {
                    t = zp.mulm(t, pw[e]);
                }
            }
        }
        let slot = &mut out[lay.exp(m, x) as usize];
        *slot = zp.addm(*slot, t);
    }
    zp::trimmed(out)
}

/// The Taylor shift `f(y + a)` (or `f(y − a)` when `back`) modulo `p` in
/// the variables `others`, one variable `yᵢ` at a time: the terms are
/// grouped by their monomial without `yᵢ`, and each group, a dense
/// polynomial in `yᵢ`, is shifted by the binomial expansion (the groups'
/// results are distinct monomials, so nothing is merged or sorted after).
fn shift_mod(lay: &Layout, zp: &Zp, f: &TermsP, others: &[usize], point: &[u64], back: bool) -> TermsP {
    let mut terms = f.clone();
    for &i in others {
        if point[i] == 0 {
            continue;
        }
        let a = if back { zp.subm(0, point[i]) } else { point[i] };
        let deg = terms.iter().map(|(m, _)| lay.exp(*m, i)).max().unwrap_or(0) as usize;
        let apow: Vec<u64> = std::iter::successors(Some(1u64), |&q| Some(zp.mulm(q, a))).take(deg + 1).collect();
        // w[e][j] = binomial(e, j) · a^(e − j).
        let mut binom: Vec<Vec<u64>> = vec![vec![1]];
        for e in 1..=deg {
            let prev = &binom[e - 1];
            let row = (0..=e)
                .map(|j| {
                    let l = if j > 0 { prev[j - 1] } else { 0 };
                    zp.addm(l, prev.get(j).copied().unwrap_or(0))
                })
                .collect();
            binom.push(row);
        }
        let w: Vec<Vec<u64>> = binom
            .iter()
            .enumerate()
            .map(|(e, row)| row.iter().enumerate().map(|(j, &b)| zp.mulm(b, apow[e - j])).collect())
            .collect();
        terms.sort_unstable_by_key(|&(m, _)| lay.with_exp(m, i, 0));
        let mut out: TermsP = Vec::with_capacity(terms.len() * 2);
        let mut dense = vec![0u64; deg + 1];
        let mut start = 0;
        while start < terms.len() {
            let key = lay.with_exp(terms[start].0, i, 0);
            let mut end = start;
            let mut top = 0;
            while end < terms.len() && lay.with_exp(terms[end].0, i, 0) == key {
                let e = lay.exp(terms[end].0, i) as usize;
                dense[e] = zp.addm(dense[e], terms[end].1);
                top = top.max(e);
                end += 1;
            }
            for j in 0..=top {
                let s = dense[j..=top]
                    .iter()
                    .zip(&w[j..=top])
                    .filter(|(c, _)| **c != 0)
                    .fold(0u64, |s, (&c, row)| zp.addm(s, zp.mulm(c, row[j])));
                if s != 0 {
                    out.push((lay.with_exp(key, i, j as u32), s));
                }
            }
            dense[..=top].fill(0);
            start = end;
        }
        terms = out;
    }
    terms
}

/// The series of a polynomial mod `p` (all of it: `d` is at least its
/// total degree in the variables other than `x`).
fn to_ser(lay: &Layout, f: &TermsP, x: usize, d: usize) -> SerP {
    let mut out: SerP = vec![BTreeMap::new(); d + 1];
    for &(m, c) in f {
        let e = lay.exp(m, x) as usize;
        let my = lay.with_exp(m, x, 0);
        let v = out[lay.degree(my) as usize].entry(my).or_default();
        if v.len() <= e {
            v.resize(e + 1, 0);
        }
        v[e] = c;
    }
    out
}

/// The terms of a series.
fn from_ser(lay: &Layout, s: &SerP, x: usize) -> TermsP {
    let mut out = Vec::new();
    for comp in s {
        for (my, v) in comp {
            for (e, &c) in v.iter().enumerate() {
                if c != 0 {
                    out.push((lay.with_exp(*my, x, e as u32), c));
                }
            }
        }
    }
    out
}

/// `acc -= a · b` for dense `a`, `b` modulo `p`.
fn sub_mul_into(zp: &Zp, acc: &mut Vec<u64>, a: &[u64], b: &[u64]) {
    if a.is_empty() || b.is_empty() {
        return;
    }
    let n = a.len() + b.len() - 1;
    if acc.len() < n {
        acc.resize(n, 0);
    }
    for (i, &ai) in a.iter().enumerate() {
        if ai == 0 {
            continue;
        }
        let na = zp.subm(0, ai);
        for (j, &bj) in b.iter().enumerate() {
            zp.mul_add_assign(&mut acc[i + j], &na, &bj);
        }
    }
}

/// Lift `F ≡ A₀ B₀ (mod I)` to `F ≡ A B (mod I^(d+1))` modulo `p`, with
/// `A₀`, `B₀` monic and coprime mod `p` and `A`, `B` monic in `x` (each
/// correction has lower degree in `x`); `None` when `A₀`, `B₀` are not
/// coprime mod `p`.
fn lift_two(zp: &Zp, f: &SerP, a0: &[u64], b0: &[u64], d: usize) -> Option<[SerP; 2]> {
    let (one, s, t) = zp::ext_gcd(zp, a0, b0);
    if one != [1] {
        return None;
    }
    let mut a: SerP = vec![BTreeMap::new(); d + 1];
    let mut b: SerP = vec![BTreeMap::new(); d + 1];
    a[0].insert(Mono(0), a0.to_vec());
    b[0].insert(Mono(0), b0.to_vec());
    for m in 1..=d {
        let mut e = f[m].clone();
        for j in 1..m {
            for (ma, va) in &a[j] {
                for (mb, vb) in &b[m - j] {
                    sub_mul_into(zp, e.entry(Mono(ma.0 + mb.0)).or_default(), va, vb);
                }
            }
        }
        // The degree-0 parts: A₀·δB + δA·B₀ is the correction itself.
        for (my, mut ev) in e {
            zp::trim(&mut ev);
            if ev.is_empty() {
                continue;
            }
            let da = zp::rem(zp, &zp::mul(zp, &ev, &t), a0);
            let db = zp::rem(zp, &zp::mul(zp, &ev, &s), b0);
            if !da.is_empty() {
                a[m].insert(my, da);
            }
            if !db.is_empty() {
                b[m].insert(my, db);
            }
        }
    }
    Some([a, b])
}

/// Candidates for `g = c Π Gᵢ` with `Gᵢ` monic in `x` and `Gᵢ(x, a) =
/// imgsᵢ` (the `imgs` monic, pairwise coprime, `g` with the constant
/// leading coefficient `c` in `x`), lifted modulo the prime `p` and read
/// back as the symmetric residues of `c·Gᵢ` (integral by Gauss's lemma
/// when `g` is primitive over Z). `None` when `p` divides a denominator
/// or `c`, or the images are not coprime mod `p`. The candidates are not
/// checked here (see the module documentation).
pub(super) fn lift_coprime_mod<Q: RationalField>(
    ring: &PolyRing<Q>,
    zp: &Zp,
    g: &Poly<Q::Elem>,
    x: usize,
    others: &[usize],
    point: &[Q::Elem],
    imgs: &[Vec<Q::Elem>],
) -> Option<Vec<Poly<Q::Elem>>> {
    let k = ring.coeff();
    let lay = ring.layout();
    let c = ring.coefficients_in(g, x).pop().and_then(|(_, c)| ring.as_constant(&c))?;
    let cp = elem_mod(k, zp, &c)?;
    if cp == 0 {
        return None;
    }
    let cinv = zp.invm(cp);
    let pt: Vec<u64> = point.iter().map(|a| elem_mod(k, zp, a)).collect::<Option<_>>()?;
    let gp = terms_mod(ring, zp, g)?;
    let shifted: TermsP =
        shift_mod(&lay, zp, &gp, others, &pt, false).into_iter().map(|(m, v)| (m, zp.mulm(v, cinv))).collect();
    let d = shifted.iter().map(|(m, _)| lay.degree(lay.with_exp(*m, x, 0))).max().unwrap_or(0) as usize;
    let imgs_p: Vec<Vec<u64>> = imgs
        .iter()
        .map(|u| u.iter().map(|c| elem_mod(k, zp, c)).collect::<Option<Vec<u64>>>().map(zp::trimmed))
        .collect::<Option<_>>()?;
    if imgs_p.iter().zip(imgs).any(|(a, b)| a.len() != b.len()) {
        return None;
    }
    let mut lifted: Vec<SerP> = Vec::with_capacity(imgs.len());
    let mut cur = to_ser(&lay, &shifted, x, d);
    for i in 0..imgs_p.len() - 1 {
        let b0 = imgs_p[i + 1..].iter().fold(vec![1u64], |acc, u| zp::mul(zp, &acc, u));
        let [a, b] = lift_two(zp, &cur, &imgs_p[i], &b0, d)?;
        lifted.push(a);
        cur = b;
    }
    lifted.push(cur);
    let p = zp.modulus();
    let half = p / 2;
    let cq = k.inv(&c).ok()?;
    let mut out = Vec::with_capacity(lifted.len());
    for s in &lifted {
        let back = shift_mod(&lay, zp, &from_ser(&lay, s, x), others, &pt, true);
        let terms: Vec<(Mono, Q::Elem)> = back
            .into_iter()
            .map(|(m, v)| {
                let v = zp.mulm(v, cp);
                let z = if v > half { v as i128 - p as i128 } else { v as i128 };
                (m, k.mul(&k.from_i128(z), &cq))
            })
            .collect();
        out.push(ring.from_packed(terms));
    }
    Some(out)
}
