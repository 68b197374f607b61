//! The prime field Z/p for word-size primes `p < 2^62`, as a ring object
//! ([`Zp`]), with dense univariate polynomials over it and a prime source.
//!
//! Canonical form of an element: the residue in `0..p`. Canonical form of
//! a dense univariate polynomial: coefficients ascending in degree, no
//! trailing zero (the zero polynomial is empty). These are the images that
//! the modular gcd ([`super::modular`]) computes with; they never leave the
//! gcd module.

use crate::field::Ring;

/// The ring Z/p for a prime `p < 2^62` (so a sum of two residues fits a
/// `u64` and a product fits a `u128`). Not a [`crate::field::Field`]:
/// tetrapair's fields have characteristic zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Zp {
    p: u64,
}

impl Zp {
    /// The ring of residues modulo the prime `p` (a caller bug if `p` is
    /// not a prime below 2^62; the primes come from [`primes_below`]).
    pub fn new(p: u64) -> Zp {
        debug_assert!(p < 1 << 62 && is_prime(p));
        Zp { p }
    }
    /// The modulus.
    pub fn modulus(&self) -> u64 {
        self.p
    }
    /// `a * b mod p`.
    #[inline]
    pub fn mulm(&self, a: u64, b: u64) -> u64 {
        ((a as u128 * b as u128) % self.p as u128) as u64
    }
    /// `a + b mod p`.
    #[inline]
    pub fn addm(&self, a: u64, b: u64) -> u64 {
        let s = a + b;
        if s >= self.p {
            s - self.p
        } else {
            s
        }
    }
    /// `a - b mod p`.
    #[inline]
    pub fn subm(&self, a: u64, b: u64) -> u64 {
        if a >= b {
            a - b
        } else {
            a + self.p - b
        }
    }
    /// `1 / a mod p` for `a ≠ 0`, by the extended Euclidean algorithm.
    pub fn invm(&self, a: u64) -> u64 {
        debug_assert!(a != 0);
        let (mut r0, mut r1) = (self.p as i128, a as i128);
        let (mut s0, mut s1) = (0i128, 1i128);
        while r1 != 0 {
            let q = r0 / r1;
            (r0, r1) = (r1, r0 - q * r1);
            (s0, s1) = (s1, s0 - q * s1);
        }
        s0.rem_euclid(self.p as i128) as u64
    }
}

impl Ring for Zp {
    type Elem = u64;
    fn zero(&self) -> u64 {
        0
    }
    fn one(&self) -> u64 {
        1
    }
    fn from_i64(&self, n: i64) -> u64 {
        (n as i128).rem_euclid(self.p as i128) as u64
    }
    fn from_i128(&self, n: i128) -> u64 {
        n.rem_euclid(self.p as i128) as u64
    }
    fn is_zero(&self, a: &u64) -> bool {
        *a == 0
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        self.addm(*a, *b)
    }
    fn sub(&self, a: &u64, b: &u64) -> u64 {
        self.subm(*a, *b)
    }
    fn neg(&self, a: &u64) -> u64 {
        self.subm(0, *a)
    }
    fn mul(&self, a: &u64, b: &u64) -> u64 {
        self.mulm(*a, *b)
    }
    fn mul_add_assign(&self, acc: &mut u64, a: &u64, b: &u64) {
        *acc = ((*acc as u128 + *a as u128 * *b as u128) % self.p as u128) as u64;
    }
    fn exact_div(&self, a: &u64, b: &u64) -> Option<u64> {
        match *b {
            0 => (*a == 0).then_some(0),
            1 => Some(*a),
            b => Some(self.mulm(*a, self.invm(b))),
        }
    }
    fn fmt_elem(&self, a: &u64) -> String {
        a.to_string()
    }
    fn fmt_latex(&self, a: &u64) -> String {
        a.to_string()
    }
}

/// `a^e mod n` for `n < 2^63`.
fn pow_mod(mut a: u64, mut e: u64, n: u64) -> u64 {
    let mut acc = 1u64 % n;
    a %= n;
    while e > 0 {
        if e & 1 == 1 {
            acc = (acc as u128 * a as u128 % n as u128) as u64;
        }
        a = (a as u128 * a as u128 % n as u128) as u64;
        e >>= 1;
    }
    acc
}

/// Whether `n` is prime: Miller–Rabin with the first twelve prime bases,
/// which is deterministic for every `n < 3.3 · 10^24`, so for all `u64`.
pub(crate) fn is_prime(n: u64) -> bool {
    const BASES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    if n < 2 {
        return false;
    }
    for &b in &BASES {
        if n.is_multiple_of(b) {
            return n == b;
        }
    }
    let (mut d, mut s) = (n - 1, 0);
    while d.is_multiple_of(2) {
        d /= 2;
        s += 1;
    }
    'bases: for &b in &BASES {
        let mut x = pow_mod(b, d, n);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = (x as u128 * x as u128 % n as u128) as u64;
            if x == n - 1 {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// The primes below `start`, descending (an endless supply for the
/// Chinese remaindering: there are about 2^56 of them below 2^62).
pub(crate) fn primes_below(start: u64) -> impl Iterator<Item = u64> {
    (2..start).rev().filter(|&n| is_prime(n))
}

/// Remove trailing zeros (canonical form).
pub(crate) fn trim(a: &mut Vec<u64>) {
    while a.last() == Some(&0) {
        a.pop();
    }
}

/// The value of `a` at `x`, by Horner's rule.
pub(crate) fn eval(k: &Zp, a: &[u64], x: u64) -> u64 {
    a.iter().rev().fold(0, |acc, &c| k.addm(k.mulm(acc, x), c))
}

/// `a` made monic (zero stays zero).
pub(crate) fn monic(k: &Zp, a: &[u64]) -> Vec<u64> {
    match a.last() {
        None | Some(1) => a.to_vec(),
        Some(&l) => {
            let inv = k.invm(l);
            a.iter().map(|&c| k.mulm(c, inv)).collect()
        }
    }
}

/// The remainder of `a` by a nonzero `b`.
fn rem(k: &Zp, mut a: Vec<u64>, b: &[u64]) -> Vec<u64> {
    let db = b.len() - 1;
    let inv = k.invm(b[db]);
    while a.len() > db {
        let da = a.len() - 1;
        let q = k.mulm(a[da], inv);
        if q != 0 {
            for (i, &bi) in b.iter().enumerate() {
                let j = da - db + i;
                a[j] = k.subm(a[j], k.mulm(q, bi));
            }
        }
        a.pop();
        trim(&mut a);
    }
    a
}

/// The monic gcd of `a` and `b` (zero only when both are zero), by Euclid.
pub(crate) fn gcd(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let (mut x, mut y) = (a.to_vec(), b.to_vec());
    if x.len() < y.len() {
        std::mem::swap(&mut x, &mut y);
    }
    while !y.is_empty() {
        if y.len() == 1 {
            return vec![1];
        }
        let r = rem(k, x, &y);
        x = y;
        y = r;
    }
    monic(k, &x)
}

/// The quotient `a / b` for a nonzero `b` dividing `a` (the remainder is
/// dropped: callers divide by known divisors).
pub(crate) fn div_exact(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    if a.len() < b.len() {
        return Vec::new();
    }
    let db = b.len() - 1;
    let inv = k.invm(b[db]);
    let mut r = a.to_vec();
    let mut q = vec![0; a.len() - db];
    for i in (0..q.len()).rev() {
        let c = k.mulm(r[i + db], inv);
        q[i] = c;
        if c != 0 {
            for (j, &bj) in b.iter().enumerate() {
                r[i + j] = k.subm(r[i + j], k.mulm(c, bj));
            }
        }
    }
    q
}

/// `a * b`.
pub(crate) fn mul(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![0; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        if x == 0 {
            continue;
        }
        for (j, &y) in b.iter().enumerate() {
            out[i + j] = k.addm(out[i + j], k.mulm(x, y));
        }
    }
    trim(&mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes_known_answers() {
        let first: Vec<u64> = primes_below(1 << 62).take(3).collect();
        assert_eq!(first, [(1 << 62) - 57, (1 << 62) - 87, (1 << 62) - 117]);
        assert!(is_prime((1 << 61) - 1));
        // Carmichael numbers and a strong pseudoprime to base 2 are composite.
        for n in [561u64, 1105, 1729, 2047, 3215031751, (1 << 62) - 1] {
            assert!(!is_prime(n), "{n}");
        }
        let small: Vec<u64> = (0..30).filter(|&n| is_prime(n)).collect();
        assert_eq!(small, [2, 3, 5, 7, 11, 13, 17, 19, 23, 29]);
    }

    #[test]
    fn field_laws_and_univariate_known_answers() {
        let k = Zp::new((1 << 62) - 57);
        let p = k.modulus();
        for a in [1, 2, 3, p - 1, p / 2, 123456789] {
            assert_eq!(k.mulm(a, k.invm(a)), 1, "inverse of {a}");
            assert_eq!(k.addm(a, k.neg(&a)), 0);
        }
        assert_eq!(k.from_i64(-1), p - 1);
        // (t - 1)(t + 2) and (t - 1)(t + 3)(t - 3): gcd t - 1.
        let a = mul(&k, &[p - 1, 1], &[2, 1]);
        let b = mul(&k, &mul(&k, &[p - 1, 1], &[3, 1]), &[p - 3, 1]);
        assert_eq!(gcd(&k, &a, &b), vec![p - 1, 1]);
        assert_eq!(gcd(&k, &mul(&k, &a, &[7]), &[]), monic(&k, &a));
        assert_eq!(div_exact(&k, &a, &[p - 1, 1]), vec![2, 1]);
        assert_eq!(eval(&k, &a, 1), 0);
        assert_eq!(gcd(&k, &[5], &a), vec![1]);
    }
}
