//! Dense univariate polynomials over Z (the backend's
//! [`BigInteger`]s) and multifactor Hensel lifting of a factorisation
//! modulo a prime `p` to one modulo `p^(2^j)` (quadratic lifting, von zur
//! Gathen–Gerhard Alg. 15.10, applied along a chain `f = g1 · (g2 ⋯ gr)`,
//! then `g2 ⋯ gr = g2 · (g3 ⋯)`, …).
//!
//! Canonical form: `Vec<Z>` ascending in degree without trailing zeros;
//! residues modulo `m` are kept in `[0, m)`.

use crate::field::BigInteger;
use crate::poly::zp::{self, Zp};

/// An integer polynomial, ascending, no trailing zeros.
pub(crate) type ZPoly<Z> = Vec<Z>;

/// Drop trailing zeros.
pub(crate) fn trim<Z: BigInteger>(mut a: ZPoly<Z>) -> ZPoly<Z> {
    while a.last().is_some_and(|c| c.is_zero()) {
        a.pop();
    }
    a
}

/// Reduce every coefficient into `[0, m)`.
pub(crate) fn reduce<Z: BigInteger>(a: &[Z], m: &Z) -> ZPoly<Z> {
    trim(a.iter().map(|c| c.modulo(m)).collect())
}

/// The symmetric residues in `(-m/2, m/2]`.
pub(crate) fn symmetric<Z: BigInteger>(a: &[Z], m: &Z) -> ZPoly<Z> {
    let half = m.shr(1);
    trim(
        a.iter()
            .map(|c| {
                let r = c.modulo(m);
                if r > half {
                    r.sub(m)
                } else {
                    r
                }
            })
            .collect(),
    )
}

/// `a * b` over Z.
pub(crate) fn mul<Z: BigInteger>(a: &[Z], b: &[Z]) -> ZPoly<Z> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Z::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        if x.is_zero() {
            continue;
        }
        for (j, y) in b.iter().enumerate() {
            out[i + j].add_mul_assign(x, y);
        }
    }
    trim(out)
}

/// `a * b mod m`.
pub(crate) fn mul_mod<Z: BigInteger>(a: &[Z], b: &[Z], m: &Z) -> ZPoly<Z> {
    reduce(&mul(a, b), m)
}

/// `a - b` over Z.
pub(crate) fn sub<Z: BigInteger>(a: &[Z], b: &[Z]) -> ZPoly<Z> {
    let n = a.len().max(b.len());
    let mut out: ZPoly<Z> = a.to_vec();
    out.resize(n, Z::zero());
    for (o, y) in out.iter_mut().zip(b) {
        o.sub_assign(y);
    }
    trim(out)
}

/// `a + b` over Z.
pub(crate) fn add<Z: BigInteger>(a: &[Z], b: &[Z]) -> ZPoly<Z> {
    let n = a.len().max(b.len());
    let mut out: ZPoly<Z> = a.to_vec();
    out.resize(n, Z::zero());
    for (o, y) in out.iter_mut().zip(b) {
        o.add_assign(y);
    }
    trim(out)
}

/// Quotient and remainder of `a` by a polynomial `b` that is monic modulo
/// `m`, everything reduced modulo `m`.
pub(crate) fn divrem_monic_mod<Z: BigInteger>(a: &[Z], b: &[Z], m: &Z) -> (ZPoly<Z>, ZPoly<Z>) {
    let db = b.len() - 1;
    let mut r = reduce(a, m);
    if r.len() < b.len() {
        return (Vec::new(), r);
    }
    let mut q = vec![Z::zero(); r.len() - db];
    for i in (db..r.len()).rev() {
        let c = r[i].modulo(m);
        if c.is_zero() {
            continue;
        }
        for j in 0..=db {
            r[i - db + j].sub_mul_assign(&c, &b[j]);
        }
        q[i - db] = c;
    }
    r.truncate(db);
    (reduce(&q, m), reduce(&r, m))
}

/// `c^-1 mod m` for `c` a unit modulo `m`.
pub(crate) fn inv_mod<Z: BigInteger>(c: &Z, m: &Z) -> Z {
    c.mod_inverse(m).expect("a unit modulo m")
}

/// The residues of `a` as an integer polynomial.
pub(crate) fn from_zp<Z: BigInteger>(a: &[u64]) -> ZPoly<Z> {
    a.iter().map(|&c| Z::from_u64(c)).collect()
}

/// The image of `a` in Z/p.
pub(crate) fn to_zp<Z: BigInteger>(z: &Zp, a: &[Z]) -> Vec<u64> {
    let p = z.modulus();
    zp::trimmed(a.iter().map(|c| c.mod_u64(p)).collect())
}

/// One quadratic Hensel step (vzGG Alg. 15.10): from `f ≡ g h`,
/// `s g + t h ≡ 1 (mod m)` with `h` monic and `deg s < deg h`,
/// `deg t < deg g`, to the same relations modulo `m2 = m^2` (`f` is
/// known modulo `m2`).
fn step<Z: BigInteger>(f: &[Z], g: &mut ZPoly<Z>, h: &mut ZPoly<Z>, s: &mut ZPoly<Z>, t: &mut ZPoly<Z>, m2: &Z) {
    let e = reduce(&sub(f, &mul(g, h)), m2);
    let (q, r) = divrem_monic_mod(&mul(s, &e), h, m2);
    let g1 = reduce(&add(&add(g, &mul(t, &e)), &mul(&q, g)), m2);
    let h1 = reduce(&add(h, &r), m2);
    let b = reduce(&sub(&add(&mul(s, &g1), &mul(t, &h1)), &[Z::one()]), m2);
    let (c, d) = divrem_monic_mod(&mul(s, &b), &h1, m2);
    *s = reduce(&sub(s, &d), m2);
    *t = reduce(&sub(&sub(t, &mul(t, &b)), &mul(&c, &g1)), m2);
    *g = g1;
    *h = h1;
}

/// `a` times the scalar `c`, reduced modulo `m`.
fn scale_mod<Z: BigInteger>(a: &[Z], c: &Z, m: &Z) -> ZPoly<Z> {
    reduce(&a.iter().map(|x| x.mul(c)).collect::<Vec<_>>(), m)
}

/// Lift `f ≡ lc(f) · Π facs (mod p)` (the `facs` monic, pairwise coprime
/// modulo `p`, `lc(f)` a unit mod p) to monic factors modulo `M = p^(2^j)`
/// with `M ≥ bound`; returns `(M, lifted factors)` in the input order.
pub(crate) fn lift<Z: BigInteger>(z: &Zp, f: &[Z], facs: &[Vec<u64>], bound: &Z) -> (Z, Vec<ZPoly<Z>>) {
    let p = Z::from_u64(z.modulus());
    let mut big = p.clone();
    let mut steps = 0u32;
    while big < *bound {
        big = big.mul(&big);
        steps += 1;
    }
    let mut out = Vec::with_capacity(facs.len());
    let mut cur = reduce(f, &big);
    for (i, g0) in facs.iter().enumerate() {
        if i + 1 == facs.len() {
            // The last factor: cur ≡ lc · g (mod M); make it monic.
            let inv = inv_mod(cur.last().expect("nonzero"), &big);
            out.push(scale_mod(&cur, &inv, &big));
            break;
        }
        let rest: Vec<u64> = facs[i + 1..].iter().fold(vec![1], |acc, h| zp::mul(z, &acc, h));
        let lc = to_zp(z, &cur[cur.len() - 1..])[0];
        let gz = zp::scale(z, g0, lc);
        let (one, sz, tz) = zp::ext_gcd(z, &gz, &rest);
        debug_assert_eq!(one, vec![1]);
        let (mut g, mut h, mut s, mut t) = (from_zp(&gz), from_zp(&rest), from_zp(&sz), from_zp(&tz));
        let mut m = p.clone();
        for _ in 0..steps {
            m = m.mul(&m);
            step(&cur, &mut g, &mut h, &mut s, &mut t, &m);
        }
        let inv = inv_mod(g.last().expect("nonzero"), &big);
        out.push(scale_mod(&g, &inv, &big));
        cur = h;
    }
    (big, out)
}
