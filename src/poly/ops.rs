//! Calculus and structure of polynomials: partial derivatives, evaluation,
//! substitution, coefficients with respect to one variable, content and
//! primitive part.

use super::mono::Mono;
use super::ring::{Poly, PolyRing};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use std::collections::HashMap;

impl<R: Ring> PolyRing<R> {
    /// ∂p/∂x_i.
    pub fn derivative(&self, p: &Poly<R::Elem>, i: usize) -> Poly<R::Elem> {
        let k = self.coeff();
        let lay = self.layout();
        let terms = p
            .terms()
            .iter()
            .filter_map(|(m, c)| {
                let e = lay.exp(*m, i);
                if e == 0 {
                    return None;
                }
                let c2 = k.mul(c, &k.from_i64(e as i64));
                (!k.is_zero(&c2)).then(|| (lay.with_exp(*m, i, e - 1), c2))
            })
            .collect();
        // Lowering one exponent keeps lex order; grevlex may reorder.
        self.from_packed(terms)
    }

    /// The value of `p` at the point `x = point` (one value per variable).
    pub fn eval(&self, p: &Poly<R::Elem>, point: &[R::Elem]) -> Result<R::Elem> {
        if point.len() != self.nvars() {
            return Err(Error::Dimension {
                op: "eval",
                expected: format!("{} values", self.nvars()),
                got: format!("{}", point.len()),
            });
        }
        let k = self.coeff();
        // Powers of each coordinate, computed once per needed exponent.
        let mut powers: Vec<HashMap<u32, R::Elem>> = vec![HashMap::new(); self.nvars()];
        let mut acc = k.zero();
        for (m, c) in p.terms() {
            let mut t = c.clone();
            for (i, pw) in powers.iter_mut().enumerate() {
                let e = self.exp(*m, i);
                if e > 0 {
                    let v = pw.entry(e).or_insert_with(|| k.pow(&point[i], e as u64));
                    t = k.mul(&t, v);
                }
            }
            k.add_assign(&mut acc, &t);
        }
        Ok(acc)
    }

    /// Substitute `images[i]` (polynomials of `target`) for variable `i` of
    /// this ring: a ring homomorphism into `target`.
    pub fn substitute(
        &self,
        p: &Poly<R::Elem>,
        target: &PolyRing<R>,
        images: &[Poly<R::Elem>],
    ) -> Result<Poly<R::Elem>> {
        if images.len() != self.nvars() {
            return Err(Error::Dimension {
                op: "substitute",
                expected: format!("{} images", self.nvars()),
                got: format!("{}", images.len()),
            });
        }
        let terms: Vec<(Mono, &R::Elem)> = p.terms().iter().map(|(m, c)| (*m, c)).collect();
        self.horner(terms, 0, target, images)
    }

    /// Horner's scheme for [`PolyRing::substitute`]: the terms split by
    /// their first variable `x_i` (index `>= from`) present,
    /// `p = c + Σ_i x_i·p_i`, and each `p_i` (free of the variables before
    /// `x_i`) is substituted recursively before one product by the image of
    /// `x_i`. A quadratic form in twelve coordinates takes at most twelve
    /// products this way (one per term, and a power per variable, before).
    fn horner(
        &self,
        terms: Vec<(Mono, &R::Elem)>,
        from: usize,
        target: &PolyRing<R>,
        images: &[Poly<R::Elem>],
    ) -> Result<Poly<R::Elem>> {
        let lay = self.layout();
        let n = self.nvars();
        let mut constant = None;
        let mut groups: Vec<Vec<(Mono, &R::Elem)>> = vec![Vec::new(); n - from];
        for (m, c) in terms {
            match (from..n).find(|&i| lay.exp(m, i) > 0) {
                // Distinct monomials stay distinct after dividing by the
                // same variable, so there is at most one constant term.
                None => constant = Some(c),
                Some(i) => groups[i - from].push((Mono(m.0 - (1u128 << lay.shift(i))), c)),
            }
        }
        let mut acc = match constant {
            Some(c) => target.constant(c.clone()),
            None => Poly::zero(),
        };
        for (j, g) in groups.into_iter().enumerate() {
            let i = from + j;
            if g.is_empty() || images[i].is_zero() {
                continue;
            }
            let inner = self.horner(g, i, target, images)?;
            if inner.is_zero() {
                continue;
            }
            let prod = target.try_mul(&images[i], &inner)?;
            acc = target.add(&acc, &prod);
        }
        Ok(acc)
    }

    /// Coefficients of `p` with respect to variable `i`: pairs `(e, c_e)`
    /// with `p = Σ c_e x_i^e`, each `c_e` a polynomial of this ring free of
    /// `x_i`, ascending in `e`, zero coefficients omitted.
    pub fn coefficients_in(&self, p: &Poly<R::Elem>, i: usize) -> Vec<(u32, Poly<R::Elem>)> {
        let lay = self.layout();
        let mut by_e: std::collections::BTreeMap<u32, Vec<(Mono, R::Elem)>> = Default::default();
        for (m, c) in p.terms() {
            by_e.entry(lay.exp(*m, i)).or_default().push((lay.with_exp(*m, i, 0), c.clone()));
        }
        by_e.into_iter().map(|(e, t)| (e, self.from_packed(t))).collect()
    }
}

impl<R: RationalField> PolyRing<R> {
    /// The content of `p` over Q: the positive rational `c` such that
    /// `p / c` has coprime integer coefficients; zero for `p = 0`.
    pub fn content(&self, p: &Poly<R::Elem>) -> R::Elem {
        let k = self.coeff();
        let mut g = k.zero();
        let mut l = k.one();
        for (_, c) in p.terms() {
            let (n, d) = k.numer_denom(c);
            g = k.gcd_int(&g, &n);
            l = k.lcm_int(&l, &d);
        }
        if k.is_zero(&g) {
            return g;
        }
        k.div(&g, &l).expect("lcm of denominators is positive")
    }

    /// The primitive part: `p / content(p)`, with a positive leading
    /// coefficient (so associates have one primitive part).
    pub fn primitive_part(&self, p: &Poly<R::Elem>) -> Poly<R::Elem> {
        if p.is_zero() {
            return Poly::zero();
        }
        let k = self.coeff();
        let mut c = self.content(p);
        if k.sign(&p.terms()[0].1) == std::cmp::Ordering::Less {
            c = k.neg(&c);
        }
        let inv = k.inv(&c).expect("content of a nonzero polynomial");
        self.scale(p, &inv)
    }
}
