//! Greatest common divisors of univariate integer polynomials by the
//! small-primes modular method, and Yun's squarefree decomposition over Z
//! built on it.
//!
//! `gcd_z(a, b)` for primitive `a`, `b`: for word-size primes `p` not
//! dividing `c = gcd(lc a, lc b)`, the monic gcd modulo `p` times `c` is
//! the image of `c/lc(g) · g` for the true gcd `g`, unless `p` is unlucky
//! (then its degree is larger, and primes of the least degree seen are
//! kept). Images are combined by the Chinese remainder theorem until the
//! modulus exceeds twice the Landau–Mignotte bound `c · 2^n · ‖a‖₂`; the
//! primitive part of the symmetric residue is returned once it divides
//! both `a` and `b` — a common divisor of degree at least the gcd's is the
//! gcd, so the trial division is the proof.
//!
//! Canonical form: primitive with a positive leading coefficient, as in
//! [`super::hensel`].

use super::hensel::{self, ZPoly};
use super::univariate::{exact_div_z, primitive_z};
use crate::field::BigInteger;
use crate::poly::zp::{self, is_prime, Zp};

/// The Landau–Mignotte bound `2 c 2^n (⌊‖b‖₂⌋ + 1)` for the factors of `b`
/// (degree `n`) with leading coefficient dividing `c`.
pub(crate) fn mignotte_bound<Z: BigInteger>(b: &[Z], c: &Z) -> Z {
    let mut norm2 = Z::zero();
    for x in b {
        norm2.add_mul_assign(x, x);
    }
    let norm = norm2.floor_sqrt().add(&Z::one());
    Z::from_u64(2).mul(c).shl(b.len() as u64 - 1).mul(&norm)
}

/// The gcd of two nonzero primitive integer polynomials (see the module).
pub(crate) fn gcd_z<Z: BigInteger>(a: &[Z], b: &[Z]) -> ZPoly<Z> {
    if a.len() < b.len() {
        return gcd_z(b, a);
    }
    if b.len() == 1 {
        return vec![Z::one()];
    }
    let c = a.last().expect("nonzero").gcd(b.last().expect("nonzero"));
    let bound = mignotte_bound(b, &c);
    let mut best_deg = usize::MAX;
    let mut acc: ZPoly<Z> = Vec::new();
    let mut modulus = Z::one();
    let mut p = (1u64 << 31) - 1;
    loop {
        p -= 2;
        while !is_prime(p) {
            p -= 2;
        }
        let z = Zp::new(p);
        let cz = c.mod_u64(p);
        if cz == 0 {
            continue;
        }
        let g = zp::scale(&z, &zp::gcd(&z, &hensel::to_zp(&z, a), &hensel::to_zp(&z, b)), cz);
        let d = g.len() - 1;
        if d == 0 {
            return vec![Z::one()];
        }
        if d > best_deg {
            continue;
        }
        if d < best_deg {
            best_deg = d;
            acc = hensel::from_zp(&g);
            modulus = Z::from_u64(p);
        } else {
            acc = crt(&acc, &modulus, &g, &z);
            modulus.mul_assign(&Z::from_u64(p));
        }
        if modulus > bound {
            let cand = primitive_z(&hensel::symmetric(&acc, &modulus));
            if exact_div_z(a, &cand).is_some() && exact_div_z(b, &cand).is_some() {
                return cand;
            }
        }
    }
}

/// The residues `x ≡ acc (mod m)`, `x ≡ g (mod p)`, in `[0, m p)`.
fn crt<Z: BigInteger>(acc: &[Z], m: &Z, g: &[u64], z: &Zp) -> ZPoly<Z> {
    let p = z.modulus();
    let inv = z.invm(m.mod_u64(p));
    let n = acc.len().max(g.len());
    let zero = Z::zero();
    let out = (0..n)
        .map(|i| {
            let a = acc.get(i).unwrap_or(&zero);
            let t = z.mulm(z.subm(*g.get(i).unwrap_or(&0), a.mod_u64(p)), inv);
            let mut x = a.clone();
            x.add_mul_assign(m, &Z::from_u64(t));
            x
        })
        .collect();
    hensel::trim(out)
}

/// The derivative over Z.
fn derivative<Z: BigInteger>(a: &[Z]) -> ZPoly<Z> {
    hensel::trim(a.iter().enumerate().skip(1).map(|(i, c)| c.mul(&Z::from_u64(i as u64))).collect())
}

/// Yun's squarefree decomposition of a primitive `f` of degree ≥ 1 with
/// positive leading coefficient: `f = Π aᵢ^i` with the `aᵢ` primitive,
/// squarefree, pairwise coprime and nonconstant (only those listed).
pub(crate) fn yun_z<Z: BigInteger>(f: &[Z]) -> Vec<(ZPoly<Z>, u32)> {
    let mut out = Vec::new();
    let df = primitive_z(&derivative(f));
    let b = gcd_z(f, &df);
    let mut c = exact_div_z(f, &b).expect("the gcd divides f");
    let d0 = exact_div_z(&derivative(f), &b).expect("the gcd divides f'");
    let mut d = hensel::sub(&d0, &derivative(&c));
    let mut i = 1;
    while c.len() > 1 {
        let a = if d.is_empty() { c.clone() } else { gcd_z(&c, &primitive_z(&d)) };
        c = exact_div_z(&c, &a).expect("the gcd divides c");
        let da = exact_div_z(&d, &a).expect("the gcd divides d");
        d = hensel::sub(&da, &derivative(&c));
        if a.len() > 1 {
            out.push((primitive_z(&a), i));
        }
        i += 1;
    }
    out
}
