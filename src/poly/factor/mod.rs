//! Factorisation of polynomials over Q — so far the squarefree
//! decomposition only.
//!
//! Canonical form of a [`Factorization`]: `p = content · Π fᵢ^eᵢ` with
//! `content` a nonzero rational, each `fᵢ` primitive (coprime integer
//! coefficients) with a positive leading coefficient in the ring's order,
//! nonconstant, pairwise coprime, squarefree, the list sorted by
//! multiplicity and then by canonical text. **Invariant:** the product is
//! checked to equal the input exactly before a factorisation is returned.
//! The factors are *not* proved irreducible: [`Factorization::irreducible`]
//! is `false` to say so (full factorisation into irreducibles is not yet
//! implemented).

mod squarefree;

pub use squarefree::squarefree;

use super::ring::{Poly, PolyRing};
use crate::field::{RationalField, Ring};

/// A factorisation `content · Π fᵢ^eᵢ` (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Factorization<E> {
    /// The rational content (with the sign).
    pub content: E,
    /// The factors with their multiplicities, sorted canonically.
    pub factors: Vec<(Poly<E>, u32)>,
    /// Whether every factor is proved irreducible over Q. `false` means
    /// the factors are only squarefree and pairwise coprime.
    pub irreducible: bool,
}

impl<E: Clone> Factorization<E> {
    /// The text `c * (f1)^e1 * (f2)^e2 …` (exponent 1 omitted; just `c`
    /// for a constant).
    pub fn to_text<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>) -> String {
        let mut s = ring.coeff().fmt_elem(&self.content);
        for (f, e) in &self.factors {
            s.push_str(&format!(" * ({})", ring.fmt_elem(f)));
            if *e != 1 {
                s.push_str(&format!("^{e}"));
            }
        }
        s
    }
    /// The product `content · Π fᵢ^eᵢ`.
    pub fn expand<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>) -> Poly<E> {
        let mut p = ring.constant(self.content.clone());
        for (f, e) in &self.factors {
            p = ring.mul(&p, &ring.pow(f, *e as u64));
        }
        p
    }
}
