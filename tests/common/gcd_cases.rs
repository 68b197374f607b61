//! Fixed gcd inputs shared by `tests/gcd.rs` and `benches/gcd.rs`: seeded
//! random polynomials (a small linear congruential generator, so the cases
//! are the same on every machine) and the large cases the modular gcd was
//! built for.
#![allow(dead_code)]

use tetrapair::field::{RationalField, Ring};
use tetrapair::poly::{parse, Order, Poly, PolyRing};

/// A gcd case: the ring, the two inputs and their planted common factor.
pub type Case<Q> = (PolyRing<Q>, Poly<<Q as Ring>::Elem>, Poly<<Q as Ring>::Elem>, Poly<<Q as Ring>::Elem>);

/// A deterministic generator (Knuth's MMIX LCG), for reproducible cases.
pub struct Lcg(pub u64);

impl Lcg {
    /// The next value in `0..n`.
    pub fn below(&mut self, n: u64) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 33) % n
    }
}

/// A random polynomial in the ring's variables: `terms` terms of total
/// degree at most `deg` (one of exactly `deg`), coefficients in
/// `-c..=c` without zero.
pub fn random_poly<Q: RationalField>(r: &PolyRing<Q>, g: &mut Lcg, terms: usize, deg: u32, c: i64) -> Poly<Q::Elem> {
    let n = r.nvars();
    let mut ts = Vec::new();
    for t in 0..terms {
        let mut e = vec![0u32; n];
        let total = if t == 0 { deg } else { g.below(deg as u64 + 1) as u32 };
        for _ in 0..total {
            e[g.below(n as u64) as usize] += 1;
        }
        let mut v = g.below(2 * c as u64) as i64 - c;
        if v >= 0 {
            v += 1;
        }
        ts.push((e, r.coeff().from_i64(v)));
    }
    r.from_terms(ts).expect("small exponents")
}

/// The 4-variable degree-10 case: `a = g·f1`, `b = g·f2` with `g` of
/// total degree 6 (30 terms) and `f1`, `f2` of degree 4 (12 terms), in
/// Q[w, x, y, z] with grevlex. Returns `(ring, a, b, g)`.
pub fn degree10<Q: RationalField>(k: Q) -> Case<Q> {
    let r = PolyRing::new(k, &["w", "x", "y", "z"], Order::Grevlex).expect("valid variables");
    let mut rng = Lcg(20261213);
    let g = random_poly(&r, &mut rng, 60, 6, 9);
    let f1 = random_poly(&r, &mut rng, 30, 4, 9);
    let f2 = random_poly(&r, &mut rng, 30, 4, 9);
    let a = r.mul(&g, &f1);
    let b = r.mul(&g, &f2);
    (r, a, b, g)
}

/// The Fateman-style pair `(1+x+y+z)^8·(x+2)` and `(1+x+y+z)^8·(y+3)` in
/// Q[x, y, z] (lex); the gcd is `(1+x+y+z)^8`. Returns `(ring, a, b, g)`.
pub fn fateman_pair<Q: RationalField>(k: Q) -> Case<Q> {
    let r = PolyRing::new(k, &["x", "y", "z"], Order::Lex).expect("valid variables");
    let p = |s: &str| parse(&r, s).expect("valid polynomial");
    let g = p("(1 + x + y + z)^8");
    let a = r.mul(&g, &p("x + 2"));
    let b = r.mul(&g, &p("y + 3"));
    (r, a, b, g)
}
