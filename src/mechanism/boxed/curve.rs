//! Proofs over the function field Q(a) on a component with no rational
//! chart (issue #12 §3): the derived translation and the twelve residual
//! numerators reduced to zero modulo the component's prime over Q(a) by a
//! Gröbner normal form (pseudo-division over Q[a]), the same standard of
//! proof as the numeric pipeline's normal-form charts
//! ([`super::proofs`]), for every box at once.
//!
//! The component is a prime P of Q(a)[w, x, y, z] given by its reduced
//! Gröbner basis over Q(a) in the ring Q[w, x, y, z, a…] with the block
//! order (w, x, y, z) ≫ a ([`Params`]), as
//! [`super::function_field::FieldComponent`] holds it; A has generic rank r
//! on it. The proof:
//!
//! 1. *Rank exact*: every (r+1)×(r+1) minor of A (the rows of
//!    [`linear_rows`], an independent derivation) reduces to zero modulo
//!    P, so the admissible translations form a (3 − r)-dimensional family.
//! 2. *The translation*: an r×r minor m of A (rows R, columns C) whose
//!    normal form modulo P is nonzero (so m ∉ P) is chosen; the 3 − r other
//!    coordinates of B = n2·b are free parameters s1, s2, … (main
//!    variables of an extended ring, after z), and Cramer's rule gives
//!    B_C = adj(A_RC)·(c_R − A_RF·s_F): b = num/den with den = m·n2
//!    (n2 = w² + x² + y² + z²), divided by the gcd of num and den in
//!    Q[w, x, y, z, s, a].
//! 3. *The conditions*: the twelve residual numerators of
//!    [`residuals`] (six coplanarities, six edge lengths, cleared of the
//!    denominator) reduce to zero modulo P over Q(a), and den does not.
//!
//! Then for every box off the zero sets of the leading coefficients of the
//! basis (the special conditions the analysis derives) every residual lies
//! in the specialised ideal, so the motion q ∈ V(P), b = num/den satisfies
//! all six coplanarity conditions and keeps the six edge lengths wherever
//! den ≠ 0 on the component. A pseudo-normal form is zero exactly when the
//! polynomial lies in P over Q(a) (P is a Gröbner basis there), so a
//! nonzero normal form is a counterexample: the residual does not vanish
//! on the component ([`FieldProof::counterexample`]).
//!
//! Canonical form: the minor is the first (rows, then columns, in
//! lexicographic order) with a nonzero normal form; num and den are
//! divided by their gcd, den has a positive leading coefficient.

use super::geometry::{linear_rows, residuals};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::{det, minors, Matrix};
use crate::mechanism::rotation::rotation;
use crate::mechanism::Vec3;
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::decompose::Params;
use crate::poly::print::to_latex;
use crate::poly::{Order, Poly, PolyRing};

/// The number of main variables of the component's ring (w, x, y, z).
const MAIN: usize = 4;

/// A component over Q(a) with no rational chart: its prime and the data
/// the proof needs (see the module documentation).
#[derive(Clone, Debug)]
pub struct FieldCurve<Q: RationalField> {
    /// The ring Q[w, x, y, z, a…] with the block order `Block { first: 4 }`.
    pub ring: PolyRing<Q>,
    /// The reduced Gröbner basis over Q(a) of the prime of its rotations.
    pub basis: Vec<Poly<Q::Elem>>,
    /// The half-sizes as polynomials of `ring` (in the parameters a).
    pub half: Vec3<Q::Elem>,
    /// The generic rank of A on it.
    pub rank: usize,
}

/// The derived translation on a [`FieldCurve`] and its proof by normal
/// forms over Q(a).
#[derive(Clone, Debug)]
pub struct FieldProof<Q: RationalField> {
    /// The ring of the proof: Q[w, x, y, z, s1…, a…], the free translation
    /// parameters s as main variables (block order, the main block first).
    pub ring: PolyRing<Q>,
    /// The number of main variables (4 + the free parameters).
    pub params: Params,
    /// The component's basis in `ring` (still a Gröbner basis over Q(a):
    /// the free parameters occur in none of its elements).
    pub basis: Vec<Poly<Q::Elem>>,
    /// The half-sizes in `ring`.
    pub half: Vec3<Q::Elem>,
    /// The free translation parameters (indices of variables of `ring`).
    pub free: Vec<usize>,
    /// The rows and columns of the minor m (nonzero modulo P).
    pub minor: (Vec<usize>, Vec<usize>),
    /// b = num/den.
    pub num: Vec3<Q::Elem>,
    /// The denominator m·n2 (divided by the gcd with num).
    pub den: Poly<Q::Elem>,
    /// The normal form of den modulo P (nonzero for the proof to hold).
    pub den_normal_form: Poly<Q::Elem>,
    /// The twelve residual numerators' normal forms modulo P over Q(a).
    pub residuals: Vec<(String, Poly<Q::Elem>)>,
    /// Whether every (r+1)×(r+1) minor of A reduces to zero modulo P.
    pub rank_exact: bool,
}

impl<Q: RationalField> FieldProof<Q> {
    /// Whether the proof holds: every residual's normal form zero, den's
    /// nonzero, and the rank exact.
    pub fn holds(&self) -> bool {
        self.residuals.iter().all(|(_, p)| p.is_zero()) && !self.den_normal_form.is_zero() && self.rank_exact
    }
    /// The first residual whose normal form is nonzero, with that normal
    /// form as text: the counterexample of a failed proof.
    pub fn counterexample(&self) -> Option<(String, String)> {
        self.residuals.iter().find(|(_, p)| !p.is_zero()).map(|(n, p)| (n.clone(), self.ring.fmt_elem(p)))
    }
    /// The translation as text `b = (N1, N2, N3) / (D)`.
    pub fn translation_text(&self) -> String {
        let r = &self.ring;
        format!(
            "b = ({}, {}, {}) / ({})",
            r.fmt_elem(&self.num[0]),
            r.fmt_elem(&self.num[1]),
            r.fmt_elem(&self.num[2]),
            r.fmt_elem(&self.den)
        )
    }
    /// The translation in LaTeX: `b = \frac{1}{D}(N1, N2, N3)`.
    pub fn translation_latex(&self) -> String {
        let r = &self.ring;
        format!(
            "b = \\frac{{1}}{{{}}}\\left({}, {}, {}\\right)",
            to_latex(r, &self.den),
            to_latex(r, &self.num[0]),
            to_latex(r, &self.num[1]),
            to_latex(r, &self.num[2])
        )
    }
    /// The minor used, as text (`rows 1, 2, 4 of A`, 1-based).
    pub fn minor_text(&self) -> String {
        let rows: Vec<String> = self.minor.0.iter().map(|i| (i + 1).to_string()).collect();
        let cols: Vec<String> = self.minor.1.iter().map(|i| (i + 1).to_string()).collect();
        format!("rows {} and columns {} of A", rows.join(", "), cols.join(", "))
    }
    /// The normal forms modulo P of the twelve residual numerators of a
    /// candidate translation b = num/den (polynomials of `ring`): all zero
    /// iff the candidate satisfies every condition on the component (the
    /// check [`prove_on_field`] makes; for the negative controls).
    pub fn residuals_of(&self, num: &Vec3<Q::Elem>, den: &Poly<Q::Elem>) -> Result<Vec<(String, Poly<Q::Elem>)>> {
        residual_normal_forms(&self.ring, self.params, &self.basis, &self.half, num, den)
    }
}

/// The normal forms modulo `basis` over Q(a) of the twelve residual
/// numerators of b = num/den (q = the first four variables).
fn residual_normal_forms<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    basis: &[Poly<Q::Elem>],
    half: &Vec3<Q::Elem>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Vec<(String, Poly<Q::Elem>)>> {
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    residuals(ring, half, &q, num, den)
        .into_iter()
        .map(|(n, p)| Ok((n, params.normal_form(ring, &p, basis)?)))
        .collect()
}

/// Subsets of size k of 0..n, in lexicographic order.
fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    fn go(start: usize, n: usize, k: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == k {
            out.push(cur.clone());
            return;
        }
        for i in start..n {
            cur.push(i);
            go(i + 1, n, k, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    go(0, n, k, &mut Vec::new(), &mut out);
    out
}

/// The ring of the proof: the component's ring with the free translation
/// parameters s1…s_f inserted after z in the main block, and the images
/// of the component ring's variables there.
fn extended<Q: RationalField>(ring: &PolyRing<Q>, f: usize) -> Result<(PolyRing<Q>, Vec<Poly<Q::Elem>>)> {
    let mut vars: Vec<String> = ring.vars()[..MAIN].to_vec();
    vars.extend((1..=f).map(|i| format!("s{i}")));
    vars.extend(ring.vars()[MAIN..].iter().cloned());
    let refs: Vec<&str> = vars.iter().map(|s| s.as_str()).collect();
    let big = PolyRing::new(ring.coeff().clone(), &refs, Order::Block { first: (MAIN + f) as u8 })?;
    let images = (0..ring.nvars()).map(|i| big.gen(if i < MAIN { i } else { i + f })).collect();
    Ok((big, images))
}

/// Derive the translation on `curve` and prove the twelve conditions
/// modulo its prime over Q(a) (see the module documentation). Errors: a
/// ring that is not Q[w, x, y, z, a…] with the block order of
/// [`super::function_field`] (`Error::Unsupported`), a rank above 3, or
/// the arithmetic (an exponent overflow). A component on which no r×r
/// minor of A is nonzero gives a proof that does not hold (zero
/// denominator).
pub fn prove_on_field<Q: RationalField>(curve: &FieldCurve<Q>) -> Result<FieldProof<Q>> {
    let ring0 = &curve.ring;
    if ring0.nvars() < MAIN || ring0.order() != (Order::Block { first: MAIN as u8 }) || curve.rank > 3 {
        return Err(Error::Unsupported {
            what: "a component over Q(a) not in Q[w, x, y, z, a...] with the block order, or of rank above 3".into(),
        });
    }
    let k = curve.rank;
    let f = 3 - k;
    let (r, images) = extended(ring0, f)?;
    let params = Params { nx: MAIN + f };
    let map = |p: &Poly<Q::Elem>| ring0.substitute(p, &r, &images);
    let basis: Vec<Poly<Q::Elem>> = curve.basis.iter().map(map).collect::<Result<_>>()?;
    let half: Vec3<Q::Elem> = [map(&curve.half[0])?, map(&curve.half[1])?, map(&curve.half[2])?];
    let free: Vec<usize> = (MAIN..MAIN + f).collect();
    let nf = |p: &Poly<Q::Elem>| params.normal_form(&r, p, &basis);
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| r.gen(i));
    let rows = linear_rows(&r, &half, &q);
    let a = Matrix::from_fn(rows.len(), 3, |i, j| rows[i].0[j].clone());
    let mut rank_exact = true;
    if k < 3 {
        for m in minors(&r, &a, k + 1)? {
            if !nf(m.value())?.is_zero() {
                rank_exact = false;
                break;
            }
        }
    }
    let mut choice = None;
    'search: for rs in subsets(rows.len(), k) {
        for cs in subsets(3, k) {
            let sub = Matrix::from_fn(k, k, |i, j| rows[rs[i]].0[cs[j]].clone());
            let m = if k == 0 { r.one() } else { det(&r, &sub)? };
            if !nf(&m)?.is_zero() {
                choice = Some((rs, cs, m));
                break 'search;
            }
        }
    }
    let Some((rs, cs, m)) = choice else {
        let zero: Vec3<Q::Elem> = std::array::from_fn(|_| r.zero());
        let res = residual_normal_forms(&r, params, &basis, &half, &zero, &r.zero())?;
        return Ok(FieldProof {
            ring: r.clone(),
            params,
            basis,
            half,
            free,
            minor: (Vec::new(), Vec::new()),
            num: zero,
            den: r.zero(),
            den_normal_form: r.zero(),
            residuals: res,
            rank_exact,
        });
    };
    let fcols: Vec<usize> = (0..3).filter(|c| !cs.contains(c)).collect();
    // B_F = m·s_F; B_C by Cramer with rhs = c_R − A_{R,F}·s_F.
    let mut num: Vec3<Q::Elem> = std::array::from_fn(|_| r.zero());
    for (j, &fc) in fcols.iter().enumerate() {
        num[fc] = r.mul(&m, &r.gen(free[j]));
    }
    let rhs: Vec<Poly<Q::Elem>> = rs
        .iter()
        .map(|&i| {
            let mut v = rows[i].1.clone();
            for (j, &fc) in fcols.iter().enumerate() {
                v = r.sub(&v, &r.mul(&rows[i].0[fc], &r.gen(free[j])));
            }
            v
        })
        .collect();
    for (jj, &cj) in cs.iter().enumerate() {
        let sub = Matrix::from_fn(k, k, |i, j| if j == jj { rhs[i].clone() } else { rows[rs[i]].0[cs[j]].clone() });
        num[cj] = det(&r, &sub)?;
    }
    let mut den = r.mul(&m, &rotation(&r, &q).n2);
    let mut all: Vec<Poly<Q::Elem>> = num.to_vec();
    all.push(den.clone());
    let g = gcd_list(&r, &all);
    if !g.is_zero() && !r.is_constant(&g) {
        for p in num.iter_mut() {
            *p = r.exact_div(p, &g).ok_or(Error::NotDivisible)?;
        }
        den = r.exact_div(&den, &g).ok_or(Error::NotDivisible)?;
    }
    // Normalise: den primitive with a positive leading coefficient.
    let kf = r.coeff();
    let lc = r.leading_coeff(&den);
    let scale = kf.div(&r.leading_coeff(&r.primitive_part(&den)), &lc)?;
    den = r.scale(&den, &scale);
    for p in num.iter_mut() {
        *p = r.scale(p, &scale);
    }
    let den_normal_form = nf(&den)?;
    let res = residual_normal_forms(&r, params, &basis, &half, &num, &den)?;
    Ok(FieldProof {
        ring: r,
        params,
        basis,
        half,
        free,
        minor: (rs, cs),
        num,
        den,
        den_normal_form,
        residuals: res,
        rank_exact,
    })
}
