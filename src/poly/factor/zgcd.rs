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
use super::zp::{is_prime, Zp};
use malachite_base::num::arithmetic::traits::{FloorSqrt, Gcd, UnsignedAbs};
use malachite_base::num::basic::traits::{One, Zero};
use malachite_nz::integer::Integer;

/// The gcd of two nonzero primitive integer polynomials (see the module).
pub(crate) fn gcd_z(a: &[Integer], b: &[Integer]) -> ZPoly {
    if a.len() < b.len() {
        return gcd_z(b, a);
    }
    if b.len() == 1 {
        return vec![Integer::ONE];
    }
    let c = Integer::from(a.last().expect("nonzero").unsigned_abs().gcd(b.last().expect("nonzero").unsigned_abs()));
    let norm2: Integer = b.iter().map(|x| x * x).sum();
    let norm = Integer::from(norm2.unsigned_abs().floor_sqrt()) + Integer::ONE;
    let bound = Integer::from(2u32) * &c * (Integer::ONE << (b.len() as u64 - 1)) * norm;
    let mut best_deg = usize::MAX;
    let mut acc: ZPoly = Vec::new();
    let mut modulus = Integer::ONE;
    let mut p = (1u64 << 31) - 1;
    loop {
        p -= 2;
        while !is_prime(p) {
            p -= 2;
        }
        let z = Zp { p };
        let cz = hensel::to_zp(&z, std::slice::from_ref(&c));
        if cz.is_empty() {
            continue;
        }
        let g = z.scale(&z.gcd(&hensel::to_zp(&z, a), &hensel::to_zp(&z, b)), cz[0]);
        let d = g.len() - 1;
        if d == 0 {
            return vec![Integer::ONE];
        }
        if d > best_deg {
            continue;
        }
        if d < best_deg {
            best_deg = d;
            acc = hensel::from_zp(&g);
            modulus = Integer::from(p);
        } else {
            acc = crt(&acc, &modulus, &g, &z);
            modulus *= Integer::from(p);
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
fn crt(acc: &[Integer], m: &Integer, g: &[u64], z: &Zp) -> ZPoly {
    let mp = hensel::to_zp(z, std::slice::from_ref(m))[0];
    let inv = z.invm(mp);
    let n = acc.len().max(g.len());
    let zero = Integer::ZERO;
    let out = (0..n)
        .map(|i| {
            let a = acc.get(i).unwrap_or(&zero);
            let ap = hensel::to_zp(z, std::slice::from_ref(a)).first().copied().unwrap_or(0);
            let t = z.mulm(z.subm(*g.get(i).unwrap_or(&0), ap), inv);
            a + m * Integer::from(t)
        })
        .collect();
    hensel::trim(out)
}

/// The derivative over Z.
fn derivative(a: &[Integer]) -> ZPoly {
    hensel::trim(a.iter().enumerate().skip(1).map(|(i, c)| c * Integer::from(i as u64)).collect())
}

/// Yun's squarefree decomposition of a primitive `f` of degree ≥ 1 with
/// positive leading coefficient: `f = Π aᵢ^i` with the `aᵢ` primitive,
/// squarefree, pairwise coprime and nonconstant (only those listed).
pub(crate) fn yun_z(f: &[Integer]) -> Vec<(ZPoly, u32)> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::QMal;
    use crate::poly::dense;
    use crate::poly::factor::zp::SplitMix;

    fn z(v: &[i64]) -> ZPoly {
        hensel::trim(v.iter().map(|&c| Integer::from(c)).collect())
    }

    /// Modular gcd (fast) against Euclid over Q (naive) on seeded random
    /// products with a known common factor.
    #[test]
    fn modular_gcd_agrees_with_euclid_over_q() {
        let q = QMal;
        let mut rng = SplitMix(42);
        for _ in 0..30 {
            let mut rand = |n: usize| -> ZPoly {
                let mut v: Vec<i64> = (0..n).map(|_| (rng.next() % 21) as i64 - 10).collect();
                v.push(1 + (rng.next() % 3) as i64);
                z(&v)
            };
            let (g, a, b) = (rand(3), rand(4), rand(5));
            let (fa, fb) = (primitive_z(&hensel::mul(&g, &a)), primitive_z(&hensel::mul(&g, &b)));
            let fast = gcd_z(&fa, &fb);
            let to_q = |p: &[Integer]| -> Vec<malachite_q::Rational> {
                p.iter().map(|c| malachite_q::Rational::from(c.clone())).collect()
            };
            let slow = dense::gcd(&q, &to_q(&fa), &to_q(&fb));
            assert_eq!(dense::monic(&q, &to_q(&fast)), slow);
        }
    }

    #[test]
    fn yun_known_answer() {
        // (x + 1)^3 (x - 2)^2 x.
        let f = [z(&[1, 1]), z(&[1, 1]), z(&[1, 1]), z(&[-2, 1]), z(&[-2, 1]), z(&[0, 1])]
            .iter()
            .fold(z(&[1]), |acc, g| hensel::mul(&acc, g));
        let parts = yun_z(&f);
        assert_eq!(parts, vec![(z(&[0, 1]), 1), (z(&[-2, 1]), 2), (z(&[1, 1]), 3)]);
    }
}
