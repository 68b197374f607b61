//! A quadratic number field K = Q(√d) as a coefficient domain of the
//! decomposition ([`Quadratic`], issue #23 item 2): one splitting
//! procedure, [`super::decompose::minimal_primes_over`], for Q, Q(a) and K.
//!
//! The object: an ideal I of K[x] = K[x0, …, x(n−1)], held as the ideal
//! J = I + (s² − d) of Q[x, s] on a ring whose **last variable is s** (any
//! name; it stands for √d) with the block order x ≫ s
//! ([`crate::poly::Order::Block`] `{ first: n }`). Since s² − d is
//! irreducible over Q (d squarefree, d ≠ 0, 1), Q[x, s]/(s² − d) ≅ K[x]:
//! the ideals of K[x] are the ideals of Q[x, s] that contain s² − d, with
//! the same primes, the same dimensions (s is algebraic) and the same
//! membership (f ∈ I·K[x] iff f ∈ J). So the Gröbner bases, normal forms
//! and dimensions are those of Q on the ring with s, and only the
//! irreducibility tests differ: a polynomial irreducible over Q may split
//! over K (x² − 2y² = (x − s·y)(x + s·y) at d = 2). They are decided by
//! norms (Trager): for g ∈ K[x] and a K-linear change of coordinates φ
//! (x_j ↦ x_j + c·s), N(φg) = φg·conj(φg) ∈ Q[x] (conj: s ↦ −s); if N(φg)
//! is irreducible over Q, g is irreducible over K; if it is squarefree
//! with factors h1…hk, the factors of φg over K are gcd(φg, hi), so
//! V(g) = ∪ V(g, φ⁻¹hi) is a split (sound in any case: g divides
//! φ⁻¹N(φg)).
//!
//! Canonical form: a prime over K is the reduced Gröbner basis over Q of
//! J in the block order, so its elements are s² − d and the monic reduced
//! basis over K with each coefficient a + b·s written out (leading
//! monomials free of s, every element of degree ≤ 1 in s). The real
//! embedding is s ↦ +√d (d > 0); a point with s = −√d is a point of the
//! conjugate ideal, not of this one.

use super::decompose::{
    kummer_with, rational_square, split_by_elimination, split_by_factors, Basis, CoefficientDomain, Factorer, Gens,
    Params, Splits, P,
};
use super::{groebner_with, normal_form, Ideal, Options};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::poly::{Order, PolyRing};

/// The number field Q(√d) as a coefficient domain: the last variable of
/// the ring is s = √d (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadratic {
    d: i64,
}

/// The shifts tried by the norm tests: x_j ↦ x_j + c·s for these c
/// (0 first: no change of coordinates).
const SHIFTS: [i64; 4] = [0, 1, 2, 3];

impl Quadratic {
    /// The field Q(√d): `d` squarefree, not 0 or 1 (else
    /// [`Error::Unsupported`]; s² − d must be irreducible over Q).
    pub fn new(d: i64) -> Result<Quadratic> {
        let q = Quadratic { d };
        if q.is_valid() {
            Ok(q)
        } else {
            Err(Error::Unsupported {
                what: format!("Q(sqrt({d})): the radicand must be a squarefree integer other than 0 and 1"),
            })
        }
    }
    /// Whether d is squarefree and not 0 or 1.
    pub fn is_valid(&self) -> bool {
        let d = self.d.unsigned_abs();
        self.d != 0 && self.d != 1 && (2..).take_while(|p: &u64| p * p <= d).all(|p| !d.is_multiple_of(p * p))
    }
    /// The radicand d.
    pub fn d(&self) -> i64 {
        self.d
    }
    /// The ring Q[`names`, `s`] with the block order `names` ≫ s, for this
    /// domain (`s` the name of the root).
    pub fn ring<Q: RationalField>(&self, coeff: Q, names: &[&str], s: &str) -> Result<PolyRing<Q>> {
        let mut all = names.to_vec();
        all.push(s);
        let first = u8::try_from(names.len()).map_err(|_| Error::Unsupported { what: "over 255 variables".into() })?;
        PolyRing::new(coeff, &all, Order::Block { first })
    }
    /// The index of s in `ring` (its last variable).
    fn s(&self, ring: &PolyRing<impl RationalField>) -> usize {
        ring.nvars() - 1
    }
    /// s² − d in `ring`.
    pub fn relation<Q: RationalField>(&self, ring: &PolyRing<Q>) -> P<Q> {
        let s = ring.gen(self.s(ring));
        ring.sub(&ring.mul(&s, &s), &ring.int(self.d))
    }
    /// `p` reduced modulo s² − d (degree ≤ 1 in s): the canonical
    /// representative of its class in K[x].
    pub fn reduce_s<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &P<Q>) -> Result<P<Q>> {
        normal_form(ring, p, &[self.relation(ring)])
    }
    /// The conjugate of `p` (s ↦ −s), reduced.
    pub fn conjugate<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &P<Q>) -> Result<P<Q>> {
        let n = ring.nvars();
        let images: Vec<P<Q>> =
            (0..n).map(|i| if i == self.s(ring) { ring.neg(&ring.gen(i)) } else { ring.gen(i) }).collect();
        self.reduce_s(ring, &ring.substitute(p, ring, &images)?)
    }
    /// The norm N(p) = p·conj(p), in Q[x] (free of s).
    pub fn norm<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &P<Q>) -> Result<P<Q>> {
        let p = self.reduce_s(ring, p)?;
        self.reduce_s(ring, &ring.mul(&p, &self.conjugate(ring, &p)?))
    }
    /// The change of coordinates x_j ↦ x_j + c·s (and its inverse for −c).
    fn shift<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &P<Q>, j: usize, c: i64) -> Result<P<Q>> {
        let s = ring.gen(self.s(ring));
        let images: Vec<P<Q>> =
            (0..ring.nvars())
                .map(|i| {
                    if i == j {
                        ring.add(&ring.gen(i), &ring.scale(&s, &ring.coeff().from_i64(c)))
                    } else {
                        ring.gen(i)
                    }
                })
                .collect();
        self.reduce_s(ring, &ring.substitute(p, ring, &images)?)
    }
    /// The main variables of `p` (those other than s that occur).
    fn main_vars_of<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &P<Q>) -> Vec<usize> {
        (0..self.s(ring)).filter(|&i| ring.degree_in(p, i).unwrap_or(0) > 0).collect()
    }
    /// The norm factorisation of `g` (main degree ≥ 2) over K: the first
    /// shift φ (x_j ↦ x_j + c·s, c in [`SHIFTS`]) whose norm N(φg) is
    /// squarefree, and its irreducible factors over Q h1…hk mapped back
    /// (φ⁻¹hi, reduced); `None` when no shift gives a squarefree norm.
    /// One factor, certified irreducible, proves g irreducible over K.
    fn norm_factors<Q: RationalField>(
        &self,
        ring: &PolyRing<Q>,
        g: &P<Q>,
        factor: Factorer<'_, Q>,
    ) -> Result<Option<(Vec<P<Q>>, bool)>> {
        let vars = self.main_vars_of(ring, g);
        for c in SHIFTS {
            for &j in vars.iter().take(if c == 0 { 1 } else { vars.len() }) {
                let moved = if c == 0 { g.clone() } else { self.shift(ring, g, j, c)? };
                let n = self.norm(ring, &moved)?;
                let fz = factor(ring, &n)?;
                if fz.factors.iter().any(|(_, e)| *e > 1) {
                    continue;
                }
                let back: Vec<P<Q>> = fz
                    .factors
                    .iter()
                    .map(|(h, _)| if c == 0 { Ok(h.clone()) } else { self.shift(ring, h, j, -c) })
                    .collect::<Result<_>>()?;
                return Ok(Some((back, fz.irreducible)));
            }
        }
        Ok(None)
    }
    /// Whether `h` (an element of K[rest]) is proved not to be a square
    /// in K(rest): free of s, when neither h nor d·h is a square in
    /// Q(rest) ((a + b·s)² ∈ Q(rest) forces a·b = 0); with s, when its
    /// norm is not a square in Q(rest) (N(g²) = N(g)²).
    fn not_square<Q: RationalField>(&self, ring: &PolyRing<Q>, h: &P<Q>, factor: Factorer<'_, Q>) -> Result<bool> {
        let h = self.reduce_s(ring, h)?;
        let k = ring.coeff();
        let s_free = ring.degree_in(&h, self.s(ring)).unwrap_or(0) == 0;
        let target = if s_free { h } else { self.norm(ring, &h)? };
        let fz = factor(ring, &target)?;
        if fz.factors.iter().any(|(_, e)| e % 2 == 1) {
            return Ok(true);
        }
        let square = rational_square(k, &fz.content);
        let d_square = s_free && rational_square(k, &k.mul(&fz.content, &k.from_i64(self.d)));
        Ok(!square && !d_square)
    }
}

impl<Q: RationalField> CoefficientDomain<Q> for Quadratic {
    fn main_vars(&self, ring: &PolyRing<Q>) -> usize {
        ring.nvars() - 1
    }
    fn main_degree(&self, ring: &PolyRing<Q>, p: &P<Q>) -> u64 {
        u64::from(Params { nx: ring.nvars() - 1 }.x_degree(ring, p))
    }
    fn make_primitive(&self, ring: &PolyRing<Q>, p: &P<Q>, _conditions: &mut Basis<Q>) -> Result<P<Q>> {
        Ok(ring.primitive_part(&self.reduce_s(ring, p)?))
    }
    /// The generators reduced modulo s² − d, zeros dropped; `None` when one
    /// is a nonzero element of K (a unit).
    fn prepare(&self, ring: &PolyRing<Q>, gens: &[P<Q>], _conditions: &mut Basis<Q>) -> Gens<Q> {
        let mut out = Vec::new();
        for g in gens {
            let r = self.reduce_s(ring, g)?;
            if r.is_zero() {
                continue;
            }
            if self.main_vars_of(ring, &r).is_empty() {
                return Ok(None);
            }
            out.push(r);
        }
        Ok(Some(out))
    }
    /// The reduced Gröbner basis over Q of J = (gens, s² − d) in the block
    /// order (see the module documentation); `None` for the unit ideal.
    fn groebner(&self, ring: &PolyRing<Q>, gens: &[P<Q>], opts: &Options, _conditions: &mut Basis<Q>) -> Gens<Q> {
        let mut all = gens.to_vec();
        all.push(self.relation(ring));
        let basis = groebner_with(ring, &all, opts)?;
        Ok((!(basis.len() == 1 && ring.is_constant(&basis[0]))).then_some(basis))
    }
    fn reduce(&self, ring: &PolyRing<Q>, f: &P<Q>, basis: &[P<Q>]) -> Result<P<Q>> {
        normal_form(ring, f, basis)
    }
    /// A factorisation over Q in all variables (true factors, sound);
    /// else, for an element of main degree ≥ 2, the norm split of the
    /// module documentation: basis + φ⁻¹hi for each factor hi of a
    /// squarefree norm, when there are several and none lies in the ideal
    /// already.
    fn split_element(
        &self,
        ring: &PolyRing<Q>,
        basis: &[P<Q>],
        i: usize,
        factor: Factorer<'_, Q>,
        conditions: &mut Basis<Q>,
    ) -> Splits<Q> {
        if let Some(parts) = split_by_factors(self, ring, basis, i, factor, conditions)? {
            return Ok(Some(parts));
        }
        if CoefficientDomain::<Q>::main_degree(self, ring, &basis[i]) < 2 {
            return Ok(None);
        }
        let Some((hs, _)) = self.norm_factors(ring, &basis[i], factor)? else {
            return Ok(None);
        };
        if hs.len() < 2 {
            return Ok(None);
        }
        let mut parts = Vec::new();
        for h in hs {
            if normal_form(ring, &h, basis)?.is_zero() {
                return Ok(None);
            }
            let mut next = basis.to_vec();
            next.push(h);
            parts.push(next);
        }
        Ok(Some(parts))
    }
    /// The elimination ideals onto sets of free variables, as over Q
    /// (sound for J in Q[x, s]: a factor of an element of J ∩ Q[S] splits
    /// V(J)).
    fn split_further(&self, ring: &PolyRing<Q>, basis: &[P<Q>], factor: Factorer<'_, Q>, opts: &Options) -> Splits<Q> {
        split_by_elimination(ring, basis, factor, opts)
    }
    /// Kummer theory over K (the products tested by [`Quadratic::not_square`]);
    /// s² − d itself (main degree 0) is not one of the quadrics.
    fn certify_several(&self, ring: &PolyRing<Q>, basis: &[P<Q>], factor: Factorer<'_, Q>) -> Result<bool> {
        let may_be_square = |h: &P<Q>| -> Result<bool> { Ok(!self.not_square(ring, h, factor)?) };
        let main: Basis<Q> =
            basis.iter().filter(|g| CoefficientDomain::<Q>::main_degree(self, ring, g) > 0).cloned().collect();
        kummer_with(ring, Params { nx: ring.nvars() - 1 }, &main, &may_be_square)
    }
    fn dimension_of(&self, ring: &PolyRing<Q>, basis: &[P<Q>], opts: &Options) -> Result<usize> {
        Ok(Ideal::with_options(ring, basis, opts)?.dimension().unwrap_or(0))
    }
    /// Irreducible over K when the norm of a shift is irreducible over Q
    /// (certified); otherwise not proved (never the factorisation over Q,
    /// which says nothing over K).
    fn irreducible(&self, ring: &PolyRing<Q>, f: &P<Q>, factor: Factorer<'_, Q>) -> Result<Option<bool>> {
        if CoefficientDomain::<Q>::main_degree(self, ring, f) < 2 {
            return Ok(Some(true));
        }
        let proved = match self.norm_factors(ring, f, factor)? {
            Some((hs, certified)) => hs.len() == 1 && certified,
            None => false,
        };
        Ok(Some(proved))
    }
}
