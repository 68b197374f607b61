//! Dense univariate polynomials over the prime field Z/p (`p` an odd prime
//! below 2^32, so a product of two residues fits in a `u64`), and their
//! factorisation into irreducibles by Cantor–Zassenhaus: distinct-degree
//! factorisation, then equal-degree splitting.
//!
//! Canonical form: a `Vec<u64>` of residues in `[0, p)`, **ascending** in
//! degree, no trailing zero (the zero polynomial is empty), as in
//! [`crate::poly::dense`].

/// The field Z/p for an odd prime `p < 2^32` (a caller guarantee: the
/// factoriser only builds it from its own prime table).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Zp {
    /// The prime.
    pub p: u64,
}

/// A deterministic splitmix64 generator: the random polynomials of the
/// equal-degree splitting, seeded so that runs are reproducible.
pub(crate) struct SplitMix(pub u64);

impl SplitMix {
    /// The next pseudo-random word.
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// Whether `n` is prime (trial division; `n` is small).
pub(crate) fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut d = 2;
    while d * d <= n {
        if n.is_multiple_of(d) {
            return false;
        }
        d += 1;
    }
    true
}

impl Zp {
    /// `a * b mod p`.
    #[inline]
    pub fn mulm(&self, a: u64, b: u64) -> u64 {
        a * b % self.p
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
    /// `a^e mod p`.
    pub fn powm(&self, mut a: u64, mut e: u64) -> u64 {
        let mut r = 1 % self.p;
        while e > 0 {
            if e & 1 == 1 {
                r = self.mulm(r, a);
            }
            a = self.mulm(a, a);
            e >>= 1;
        }
        r
    }
    /// `1 / a mod p` for `a != 0` (Fermat).
    pub fn invm(&self, a: u64) -> u64 {
        self.powm(a, self.p - 2)
    }
    /// Drop trailing zeros.
    pub fn trim(&self, mut a: Vec<u64>) -> Vec<u64> {
        while a.last() == Some(&0) {
            a.pop();
        }
        a
    }
    /// `a - b`.
    pub fn sub(&self, a: &[u64], b: &[u64]) -> Vec<u64> {
        let n = a.len().max(b.len());
        let v = (0..n).map(|i| self.subm(*a.get(i).unwrap_or(&0), *b.get(i).unwrap_or(&0))).collect();
        self.trim(v)
    }
    /// `a * b` (schoolbook).
    pub fn mul(&self, a: &[u64], b: &[u64]) -> Vec<u64> {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        let mut out = vec![0u64; a.len() + b.len() - 1];
        for (i, &x) in a.iter().enumerate() {
            if x == 0 {
                continue;
            }
            for (j, &y) in b.iter().enumerate() {
                out[i + j] = self.addm(out[i + j], self.mulm(x, y));
            }
        }
        self.trim(out)
    }
    /// `c * a`.
    pub fn scale(&self, a: &[u64], c: u64) -> Vec<u64> {
        self.trim(a.iter().map(|&x| self.mulm(x, c)).collect())
    }
    /// The monic associate of a nonzero `a` (zero stays zero).
    pub fn monic(&self, a: &[u64]) -> Vec<u64> {
        match a.last() {
            None => Vec::new(),
            Some(&l) => self.scale(a, self.invm(l)),
        }
    }
    /// Quotient and remainder of `a` by a nonzero `b`.
    pub fn divrem(&self, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>) {
        let db = b.len() - 1;
        if a.len() < b.len() {
            return (Vec::new(), a.to_vec());
        }
        let inv = self.invm(b[db]);
        let mut r = a.to_vec();
        let mut q = vec![0u64; a.len() - db];
        for i in (db..a.len()).rev() {
            let c = self.mulm(r[i], inv);
            if c == 0 {
                continue;
            }
            q[i - db] = c;
            for j in 0..=db {
                r[i - db + j] = self.subm(r[i - db + j], self.mulm(c, b[j]));
            }
        }
        r.truncate(db);
        (self.trim(q), self.trim(r))
    }
    /// `a mod b` for nonzero `b`.
    pub fn rem(&self, a: &[u64], b: &[u64]) -> Vec<u64> {
        self.divrem(a, b).1
    }
    /// The monic gcd (zero only for two zeros).
    pub fn gcd(&self, a: &[u64], b: &[u64]) -> Vec<u64> {
        let (mut a, mut b) = (a.to_vec(), b.to_vec());
        while !b.is_empty() {
            let r = self.rem(&a, &b);
            a = b;
            b = r;
        }
        self.monic(&a)
    }
    /// Extended Euclid: `(g, s, t)` with `s a + t b = g`, `g` monic.
    pub fn ext_gcd(&self, a: &[u64], b: &[u64]) -> (Vec<u64>, Vec<u64>, Vec<u64>) {
        let (mut r0, mut r1) = (a.to_vec(), b.to_vec());
        let (mut s0, mut s1) = (vec![1 % self.p], Vec::new());
        let (mut t0, mut t1) = (Vec::new(), vec![1 % self.p]);
        while !r1.is_empty() {
            let (q, r) = self.divrem(&r0, &r1);
            let s2 = self.sub(&s0, &self.mul(&q, &s1));
            let t2 = self.sub(&t0, &self.mul(&q, &t1));
            r0 = std::mem::replace(&mut r1, r);
            s0 = std::mem::replace(&mut s1, s2);
            t0 = std::mem::replace(&mut t1, t2);
        }
        let inv = self.invm(*r0.last().expect("not both zero"));
        (self.scale(&r0, inv), self.scale(&s0, inv), self.scale(&t0, inv))
    }
    /// The derivative.
    pub fn derivative(&self, a: &[u64]) -> Vec<u64> {
        self.trim(a.iter().enumerate().skip(1).map(|(i, &c)| self.mulm(c, i as u64 % self.p)).collect())
    }
    /// `a^e mod m` for a nonconstant `m`.
    pub fn powmod(&self, a: &[u64], mut e: u64, m: &[u64]) -> Vec<u64> {
        let mut base = self.rem(a, m);
        let mut r = self.rem(&[1], m);
        while e > 0 {
            if e & 1 == 1 {
                r = self.rem(&self.mul(&r, &base), m);
            }
            e >>= 1;
            if e > 0 {
                base = self.rem(&self.mul(&base, &base), m);
            }
        }
        r
    }

    /// Distinct-degree factorisation of a monic squarefree `f`: pairs
    /// `(g, d)` with `g` the product of all irreducible factors of degree
    /// `d` (the factors of `x^(p^d) - x`, Gauss).
    pub fn distinct_degree(&self, f: &[u64]) -> Vec<(Vec<u64>, usize)> {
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
            h = self.powmod(&h, self.p, &f);
            let g = self.gcd(&f, &self.sub(&h, &x));
            if g.len() > 1 {
                f = self.divrem(&f, &g).0;
                h = self.rem(&h, &f);
                out.push((g, d));
            }
        }
        out
    }

    /// Split a monic `g`, the product of irreducibles all of degree `d`,
    /// into those irreducibles (Cantor–Zassenhaus: for random `a`,
    /// `gcd(g, a^((p^d - 1)/2) - 1)` is a proper factor with probability
    /// about 1/2).
    pub fn equal_degree(&self, g: &[u64], d: usize, rng: &mut SplitMix, out: &mut Vec<Vec<u64>>) {
        let n = g.len() - 1;
        if n == d {
            out.push(g.to_vec());
            return;
        }
        loop {
            let a: Vec<u64> = self.trim((0..n).map(|_| rng.next() % self.p).collect());
            if a.len() < 2 {
                continue;
            }
            // b = a^(1 + p + … + p^(d-1)), then c = b^((p-1)/2).
            let mut frob = self.rem(&a, g);
            let mut b = frob.clone();
            for _ in 1..d {
                frob = self.powmod(&frob, self.p, g);
                b = self.rem(&self.mul(&b, &frob), g);
            }
            let c = self.powmod(&b, (self.p - 1) / 2, g);
            let h = self.gcd(g, &self.sub(&c, &[1]));
            if h.len() > 1 && h.len() < g.len() {
                let other = self.divrem(g, &h).0;
                self.equal_degree(&h, d, rng, out);
                self.equal_degree(&other, d, rng, out);
                return;
            }
        }
    }

    /// The monic irreducible factors of a monic squarefree `f`, sorted
    /// (by degree, then coefficients) so the result is deterministic.
    pub fn factor_squarefree(&self, f: &[u64]) -> Vec<Vec<u64>> {
        let mut rng = SplitMix(0x7e7a_9a12 ^ self.p);
        let mut out = Vec::new();
        for (g, d) in self.distinct_degree(f) {
            self.equal_degree(&g, d, &mut rng, &mut out);
        }
        out.sort_by(|a, b| a.len().cmp(&b.len()).then_with(|| a.iter().rev().cmp(b.iter().rev())));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_multiply_back() {
        let z = Zp { p: 101 };
        // (x+1)(x+2)(x^2+3)(x^3+x+1) mod 101, built by multiplication.
        let parts: Vec<Vec<u64>> = vec![vec![1, 1], vec![2, 1], vec![3, 0, 1], vec![1, 1, 0, 1]];
        let f = parts.iter().fold(vec![1], |acc, g| z.mul(&acc, g));
        let fs = z.factor_squarefree(&f);
        assert_eq!(fs.iter().fold(vec![1], |acc, g| z.mul(&acc, g)), f);
        for g in &fs {
            let dd = z.distinct_degree(g);
            assert_eq!(dd.len(), 1);
            assert_eq!(dd[0].1, g.len() - 1, "{g:?} irreducible");
        }
    }
}
