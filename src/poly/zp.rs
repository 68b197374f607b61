//! The prime field Z/p for word-size primes `p < 2^62`, as a ring object
//! ([`Zp`]), with dense univariate polynomials over it, their
//! factorisation by Cantor–Zassenhaus, and the prime sources of the
//! modular algorithms. One module serves the modular gcd
//! ([`crate::poly::gcd`]: primes just below 2^62) and the factoriser
//! ([`crate::poly::factor`]: small odd primes).
//!
//! Canonical form of an element: the residue in `0..p`. Canonical form of
//! a dense univariate polynomial: a `Vec<u64>` of residues, coefficients
//! **ascending** in degree, no trailing zero (the zero polynomial is
//! empty), as in [`crate::poly::dense`]. These images never leave the
//! modular algorithms.
//!
//! Speed: for `p < 2^32` a product of two residues fits a `u64` and is
//! reduced by one word division; larger primes go through `u128`. Primes
//! are tested by deterministic Miller–Rabin, never by trial division (a
//! trial division up to √p for p near 2^62 would take seconds per prime).

use crate::field::Ring;
use crate::rng::SplitMix64;

/// The ring Z/p for a prime `p < 2^62` (so a sum of two residues fits a
/// `u64` and a product fits a `u128`). Not a [`crate::field::Field`]:
/// tetrapair's fields have characteristic zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Zp {
    p: u64,
    /// Barrett's constant for `p ≥ 2^32`: ⌊2^(2k) / p⌋ with `k` the bit
    /// length of `p` (0 for smaller primes, which reduce in a `u64`).
    mu: u64,
}

impl Zp {
    /// The ring of residues modulo the prime `p` (a caller bug if `p` is
    /// not a prime below 2^62; the primes come from [`primes_below`] and
    /// [`odd_primes`]).
    pub fn new(p: u64) -> Zp {
        debug_assert!(p < 1 << 62 && is_prime(p));
        let mu = if p < 1 << 32 { 0 } else { ((1u128 << (2 * Self::bits(p))) / p as u128) as u64 };
        Zp { p, mu }
    }
    /// The bit length of `p`.
    #[inline]
    fn bits(p: u64) -> u32 {
        64 - p.leading_zeros()
    }
    /// `x mod p` for `x < 2^(2k)`, `k` the bit length of `p ≥ 2^32`, by
    /// Barrett's reduction (a `u128` division is a slow library call): the
    /// quotient estimate is at most two below the true one.
    #[inline]
    fn reduce_wide(&self, x: u128) -> u64 {
        let k = Self::bits(self.p);
        let q = (((x >> (k - 1)) as u64 as u128 * self.mu as u128) >> (k + 1)) as u64;
        // The true remainder is below 3p < 2^64, so the low words suffice.
        let mut r = (x as u64).wrapping_sub(q.wrapping_mul(self.p));
        while r >= self.p {
            r -= self.p;
        }
        r
    }
    /// The modulus.
    #[inline]
    pub fn modulus(&self) -> u64 {
        self.p
    }
    /// `a * b mod p`.
    #[inline]
    pub fn mulm(&self, a: u64, b: u64) -> u64 {
        if self.p < 1 << 32 {
            a * b % self.p
        } else {
            self.reduce_wide(a as u128 * b as u128)
        }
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
        // acc + a·b ≤ (p − 1) + (p − 1)² < 2^(2k).
        let x = *acc as u128 + *a as u128 * *b as u128;
        *acc = if self.p < 1 << 32 { (x as u64) % self.p } else { self.reduce_wide(x) };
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
pub fn is_prime(n: u64) -> bool {
    const BASES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    if n < 2 {
        return false;
    }
    for &b in &BASES {
        if n.is_multiple_of(b) {
            return n == b;
        }
    }
    if n < 41 * 41 {
        return true;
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
pub fn primes_below(start: u64) -> impl Iterator<Item = u64> {
    // The first primes below 2^62 (the modular gcd's start) are found
    // once per process: every gcd asks for them again, and each costs
    // Miller–Rabin tests of the composites above it.
    const CACHED: usize = 16;
    static TOP: std::sync::OnceLock<Vec<u64>> = std::sync::OnceLock::new();
    let cached: &'static [u64] = if start == 1 << 62 {
        TOP.get_or_init(|| (2..1u64 << 62).rev().filter(|&n| is_prime(n)).take(CACHED).collect())
    } else {
        &[]
    };
    let rest = cached.last().copied().unwrap_or(start);
    cached.iter().copied().chain((2..rest).rev().filter(|&n| is_prime(n)))
}

/// The odd primes in increasing order from 3 (the factoriser's primes:
/// Cantor–Zassenhaus needs `p` odd).
pub fn odd_primes() -> impl Iterator<Item = u64> {
    (3u64..1 << 62).step_by(2).filter(|&n| is_prime(n))
}

/// Remove trailing zeros (canonical form).
pub fn trim(a: &mut Vec<u64>) {
    while a.last() == Some(&0) {
        a.pop();
    }
}

/// `a` without trailing zeros.
pub fn trimmed(mut a: Vec<u64>) -> Vec<u64> {
    trim(&mut a);
    a
}

/// The value of `a` at `x`, by Horner's rule.
pub fn eval(k: &Zp, a: &[u64], x: u64) -> u64 {
    a.iter().rev().fold(0, |acc, &c| k.addm(k.mulm(acc, x), c))
}

/// `c * a`.
pub fn scale(k: &Zp, a: &[u64], c: u64) -> Vec<u64> {
    trimmed(a.iter().map(|&x| k.mulm(x, c)).collect())
}

/// `a` made monic (zero stays zero).
pub fn monic(k: &Zp, a: &[u64]) -> Vec<u64> {
    match a.last() {
        None | Some(1) => a.to_vec(),
        Some(&l) => scale(k, a, k.invm(l)),
    }
}

/// `a - b`.
pub fn sub(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let n = a.len().max(b.len());
    trimmed((0..n).map(|i| k.subm(*a.get(i).unwrap_or(&0), *b.get(i).unwrap_or(&0))).collect())
}

/// `a * b` (schoolbook).
pub fn mul(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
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
    trimmed(out)
}

/// The remainder of `a` by a nonzero `b`.
pub fn rem(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let mut a = a.to_vec();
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

/// Quotient and remainder of `a` by a nonzero `b`.
pub fn divrem(k: &Zp, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>) {
    let db = b.len() - 1;
    if a.len() < b.len() {
        return (Vec::new(), a.to_vec());
    }
    let inv = k.invm(b[db]);
    let mut r = a.to_vec();
    let mut q = vec![0u64; a.len() - db];
    for i in (db..a.len()).rev() {
        let c = k.mulm(r[i], inv);
        if c == 0 {
            continue;
        }
        q[i - db] = c;
        for j in 0..=db {
            r[i - db + j] = k.subm(r[i - db + j], k.mulm(c, b[j]));
        }
    }
    r.truncate(db);
    (trimmed(q), trimmed(r))
}

/// The quotient `a / b` for a nonzero `b` dividing `a` (the remainder is
/// dropped: callers divide by known divisors).
pub fn div_exact(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    divrem(k, a, b).0
}

/// The monic gcd of `a` and `b` (zero only when both are zero), by Euclid.
pub fn gcd(k: &Zp, a: &[u64], b: &[u64]) -> Vec<u64> {
    let (mut x, mut y) = (a.to_vec(), b.to_vec());
    if x.len() < y.len() {
        std::mem::swap(&mut x, &mut y);
    }
    while !y.is_empty() {
        if y.len() == 1 {
            return vec![1];
        }
        let r = rem(k, &x, &y);
        x = y;
        y = r;
    }
    monic(k, &x)
}

/// Extended Euclid: `(g, s, t)` with `s a + t b = g`, `g` monic (`a`, `b`
/// not both zero).
pub fn ext_gcd(k: &Zp, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>, Vec<u64>) {
    let (mut r0, mut r1) = (a.to_vec(), b.to_vec());
    let (mut s0, mut s1) = (vec![1], Vec::new());
    let (mut t0, mut t1) = (Vec::new(), vec![1]);
    while !r1.is_empty() {
        let (q, r) = divrem(k, &r0, &r1);
        let s2 = sub(k, &s0, &mul(k, &q, &s1));
        let t2 = sub(k, &t0, &mul(k, &q, &t1));
        r0 = std::mem::replace(&mut r1, r);
        s0 = std::mem::replace(&mut s1, s2);
        t0 = std::mem::replace(&mut t1, t2);
    }
    let inv = k.invm(*r0.last().expect("not both zero"));
    (scale(k, &r0, inv), scale(k, &s0, inv), scale(k, &t0, inv))
}

/// The derivative.
pub fn derivative(k: &Zp, a: &[u64]) -> Vec<u64> {
    trimmed(a.iter().enumerate().skip(1).map(|(i, &c)| k.mulm(c, i as u64 % k.p)).collect())
}

/// `a^e mod m` for a nonconstant `m`.
pub fn powmod(k: &Zp, a: &[u64], mut e: u64, m: &[u64]) -> Vec<u64> {
    let mut base = rem(k, a, m);
    let mut r = rem(k, &[1], m);
    while e > 0 {
        if e & 1 == 1 {
            r = rem(k, &mul(k, &r, &base), m);
        }
        e >>= 1;
        if e > 0 {
            base = rem(k, &mul(k, &base, &base), m);
        }
    }
    r
}

/// Distinct-degree factorisation of a monic squarefree `f`: pairs `(g, d)`
/// with `g` the product of all irreducible factors of degree `d` (the
/// factors of `x^(p^d) - x`, Gauss).
pub fn distinct_degree(k: &Zp, f: &[u64]) -> Vec<(Vec<u64>, usize)> {
    let mut out = Vec::new();
    let mut f = f.to_vec();
    let x = vec![0, 1];
    let mut h = x.clone();
    let mut d = 0;
    while f.len() > 1 {
        d += 1;
        if 2 * d > f.len() - 1 {
            out.push((f.clone(), f.len() - 1));
            break;
        }
        h = powmod(k, &h, k.p, &f);
        let g = gcd(k, &f, &sub(k, &h, &x));
        if g.len() > 1 {
            f = divrem(k, &f, &g).0;
            h = rem(k, &h, &f);
            out.push((g, d));
        }
    }
    out
}

/// Split a monic `g`, the product of irreducibles all of degree `d`, into
/// those irreducibles (Cantor–Zassenhaus, `p` odd: for random `a`,
/// `gcd(g, a^((p^d - 1)/2) - 1)` is a proper factor with probability about
/// 1/2).
fn equal_degree(k: &Zp, g: &[u64], d: usize, rng: &mut SplitMix64, out: &mut Vec<Vec<u64>>) {
    let n = g.len() - 1;
    if n == d {
        out.push(g.to_vec());
        return;
    }
    loop {
        let a: Vec<u64> = trimmed((0..n).map(|_| rng.next_u64() % k.p).collect());
        if a.len() < 2 {
            continue;
        }
        // b = a^(1 + p + … + p^(d-1)), then c = b^((p-1)/2).
        let mut frob = rem(k, &a, g);
        let mut b = frob.clone();
        for _ in 1..d {
            frob = powmod(k, &frob, k.p, g);
            b = rem(k, &mul(k, &b, &frob), g);
        }
        let c = powmod(k, &b, (k.p - 1) / 2, g);
        let h = gcd(k, g, &sub(k, &c, &[1]));
        if h.len() > 1 && h.len() < g.len() {
            let other = divrem(k, g, &h).0;
            equal_degree(k, &h, d, rng, out);
            equal_degree(k, &other, d, rng, out);
            return;
        }
    }
}

/// The monic irreducible factors of a monic squarefree `f` (`p` odd),
/// sorted by degree, then coefficients from the top, so the result is
/// deterministic.
pub fn factor_squarefree(k: &Zp, f: &[u64]) -> Vec<Vec<u64>> {
    let mut rng = SplitMix64::new(0x7e7a_9a12 ^ k.p);
    let mut out = Vec::new();
    for (g, d) in distinct_degree(k, f) {
        equal_degree(k, &g, d, &mut rng, &mut out);
    }
    out.sort_by(|a, b| a.len().cmp(&b.len()).then_with(|| a.iter().rev().cmp(b.iter().rev())));
    out
}
