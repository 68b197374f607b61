//! Dense univariate polynomials over Z (malachite [`Integer`]s) and
//! multifactor Hensel lifting of a factorisation modulo a prime `p` to one
//! modulo `p^(2^j)` (quadratic lifting, von zur Gathen–Gerhard Alg. 15.10,
//! applied along a chain `f = g1 · (g2 ⋯ gr)`, then `g2 ⋯ gr = g2 · (g3 ⋯)`,
//! …).
//!
//! Canonical form: `Vec<Integer>` ascending in degree without trailing
//! zeros; residues modulo `m` are kept in `[0, m)`.

use super::zp::Zp;
use malachite_base::num::arithmetic::traits::{Mod, ModInverse};
use malachite_base::num::basic::traits::{One, Zero};
use malachite_nz::integer::Integer;
use malachite_nz::natural::Natural;

/// An integer polynomial, ascending, no trailing zeros.
pub(crate) type ZPoly = Vec<Integer>;

/// Drop trailing zeros.
pub(crate) fn trim(mut a: ZPoly) -> ZPoly {
    while a.last() == Some(&Integer::ZERO) {
        a.pop();
    }
    a
}

/// Reduce every coefficient into `[0, m)`.
pub(crate) fn reduce(a: &[Integer], m: &Integer) -> ZPoly {
    trim(a.iter().map(|c| c.mod_op(m)).collect())
}

/// The symmetric residues in `(-m/2, m/2]`.
pub(crate) fn symmetric(a: &[Integer], m: &Integer) -> ZPoly {
    let half: Integer = m >> 1u32;
    trim(
        a.iter()
            .map(|c| {
                let r = c.mod_op(m);
                if r > half {
                    r - m
                } else {
                    r
                }
            })
            .collect(),
    )
}

/// `a * b` over Z.
pub(crate) fn mul(a: &[Integer], b: &[Integer]) -> ZPoly {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![Integer::ZERO; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        if *x == Integer::ZERO {
            continue;
        }
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    trim(out)
}

/// `a * b mod m`.
pub(crate) fn mul_mod(a: &[Integer], b: &[Integer], m: &Integer) -> ZPoly {
    reduce(&mul(a, b), m)
}

/// `a - b` over Z.
pub(crate) fn sub(a: &[Integer], b: &[Integer]) -> ZPoly {
    let n = a.len().max(b.len());
    trim(
        (0..n)
            .map(|i| a.get(i).cloned().unwrap_or(Integer::ZERO) - b.get(i).cloned().unwrap_or(Integer::ZERO))
            .collect(),
    )
}

/// `a + b` over Z.
pub(crate) fn add(a: &[Integer], b: &[Integer]) -> ZPoly {
    let n = a.len().max(b.len());
    trim(
        (0..n)
            .map(|i| a.get(i).cloned().unwrap_or(Integer::ZERO) + b.get(i).cloned().unwrap_or(Integer::ZERO))
            .collect(),
    )
}

/// Quotient and remainder of `a` by a polynomial `b` that is monic modulo
/// `m`, everything reduced modulo `m`.
pub(crate) fn divrem_monic_mod(a: &[Integer], b: &[Integer], m: &Integer) -> (ZPoly, ZPoly) {
    let db = b.len() - 1;
    let mut r = reduce(a, m);
    if r.len() < b.len() {
        return (Vec::new(), r);
    }
    let mut q = vec![Integer::ZERO; r.len() - db];
    for i in (db..r.len()).rev() {
        let c = r[i].clone().mod_op(m);
        if c == Integer::ZERO {
            continue;
        }
        for j in 0..=db {
            r[i - db + j] -= &c * &b[j];
        }
        q[i - db] = c;
    }
    r.truncate(db);
    (reduce(&q, m), reduce(&r, m))
}

/// `c^-1 mod m` for `c` a unit modulo `m`.
pub(crate) fn inv_mod(c: &Integer, m: &Integer) -> Integer {
    let mn = Natural::try_from(m.clone()).expect("positive modulus");
    let cn = Natural::try_from(c.mod_op(m)).expect("residue is nonnegative");
    Integer::from(cn.mod_inverse(mn).expect("a unit modulo m"))
}

/// The residues of `a` as an integer polynomial.
pub(crate) fn from_zp(a: &[u64]) -> ZPoly {
    a.iter().map(|&c| Integer::from(c)).collect()
}

/// The image of `a` in Z/p.
pub(crate) fn to_zp(z: &Zp, a: &[Integer]) -> Vec<u64> {
    let p = Integer::from(z.p);
    z.trim(a.iter().map(|c| u64::try_from(&c.mod_op(&p)).expect("residue below p")).collect())
}

/// One quadratic Hensel step (vzGG Alg. 15.10): from `f ≡ g h`,
/// `s g + t h ≡ 1 (mod m)` with `h` monic and `deg s < deg h`,
/// `deg t < deg g`, to the same relations modulo `m2 = m^2` (`f` is
/// known modulo `m2`).
fn step(f: &[Integer], g: &mut ZPoly, h: &mut ZPoly, s: &mut ZPoly, t: &mut ZPoly, m2: &Integer) {
    let e = reduce(&sub(f, &mul(g, h)), m2);
    let (q, r) = divrem_monic_mod(&mul(s, &e), h, m2);
    let g1 = reduce(&add(&add(g, &mul(t, &e)), &mul(&q, g)), m2);
    let h1 = reduce(&add(h, &r), m2);
    let b = reduce(&sub(&add(&mul(s, &g1), &mul(t, &h1)), &[Integer::ONE]), m2);
    let (c, d) = divrem_monic_mod(&mul(s, &b), &h1, m2);
    *s = reduce(&sub(s, &d), m2);
    *t = reduce(&sub(&sub(t, &mul(t, &b)), &mul(&c, &g1)), m2);
    *g = g1;
    *h = h1;
}

/// Lift `f ≡ lc(f) · Π facs (mod p)` (the `facs` monic, pairwise coprime
/// modulo `p`, `lc(f)` a unit mod p) to monic factors modulo `M = p^(2^j)`
/// with `M ≥ bound`; returns `(M, lifted factors)` in the input order.
pub(crate) fn lift(z: &Zp, f: &[Integer], facs: &[Vec<u64>], bound: &Integer) -> (Integer, Vec<ZPoly>) {
    let p = Integer::from(z.p);
    let mut big = p.clone();
    let mut steps = 0u32;
    while big < *bound {
        big = &big * &big;
        steps += 1;
    }
    let mut out = Vec::with_capacity(facs.len());
    let mut cur = reduce(f, &big);
    for (i, g0) in facs.iter().enumerate() {
        if i + 1 == facs.len() {
            // The last factor: cur ≡ lc · g (mod M); make it monic.
            let inv = inv_mod(cur.last().expect("nonzero"), &big);
            out.push(reduce(&cur.iter().map(|c| c * &inv).collect::<Vec<_>>(), &big));
            break;
        }
        let rest: Vec<u64> = facs[i + 1..].iter().fold(vec![1], |acc, h| z.mul(&acc, h));
        let lc = to_zp(z, &cur[cur.len() - 1..])[0];
        let gz = z.scale(g0, lc);
        let (one, sz, tz) = z.ext_gcd(&gz, &rest);
        debug_assert_eq!(one, vec![1]);
        let (mut g, mut h, mut s, mut t) = (from_zp(&gz), from_zp(&rest), from_zp(&sz), from_zp(&tz));
        let mut m = p.clone();
        for _ in 0..steps {
            m = &m * &m;
            step(&cur, &mut g, &mut h, &mut s, &mut t, &m);
        }
        let inv = inv_mod(g.last().expect("nonzero"), &big);
        out.push(reduce(&g.iter().map(|c| c * &inv).collect::<Vec<_>>(), &big));
        cur = h;
    }
    (big, out)
}
