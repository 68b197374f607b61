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
//!    (n2 = w² + x² + y² + z²), in lowest terms (divided by the gcd in
//!    Q[w, x, y, z, s, a]); or, when shorter, num and den reduced modulo P
//!    over Q(a) ([`normal_form`], brought to one unit factor of Q[a], so
//!    b is the same function on the component) in lowest terms.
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
//! lexicographic order) with a nonzero normal form; b is the shorter (in
//! terms) of the Cramer quotient and its normal form modulo P, in lowest
//! terms, den primitive with a positive leading coefficient.

use super::geometry::{linear_rows, residuals};
use super::proofs::subsets;
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::{det, minors, Matrix};
use crate::mechanism::rotation::rotation;
use crate::mechanism::Vec3;
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::decompose::Params;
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

impl<Q: RationalField> FieldCurve<Q> {
    /// The component `c` of the analysis over a function field `field`.
    pub fn of(
        field: &super::function_field::FieldAnalysis<Q>,
        c: &super::function_field::FieldComponent<Q::Elem>,
    ) -> Self {
        FieldCurve {
            ring: field.ring.clone(),
            basis: c.prime.basis.clone(),
            half: field.box_.half_polys(&field.ring),
            rank: c.rank,
        }
    }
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
    /// Whether num/den is the form reduced modulo P (chosen when it has
    /// fewer terms than the Cramer quotient in lowest terms).
    pub modulo: bool,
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
        super::proofs::translation_text(&self.ring, &self.num, &self.den)
    }
    /// The translation in LaTeX: `b = \frac{1}{D}(N1, N2, N3)`.
    pub fn translation_latex(&self) -> String {
        super::proofs::translation_latex(&self.ring, &self.num, &self.den)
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
        .map(|(n, p)| Ok((n, normal_form(ring, params, basis, &p)?.1)))
        .collect()
}

/// A translation b = num/den: the three numerators and the denominator.
pub type Fraction<E> = (Vec3<E>, Poly<E>);

/// A ring and the images of another ring's variables in it.
type Extension<Q> = (PolyRing<Q>, Vec<Poly<<Q as Ring>::Elem>>);

/// A power product ∏ l_j^{e_j} of the leading coefficients l_j ∈ Q[a] of
/// a basis over Q(a), by its exponents.
pub type LcPower = Vec<u32>;

/// One pending term of [`normal_form`]: the coefficient c ∈ Q[a] of an
/// x-monomial, standing for c / ∏ l_j^{e_j}.
struct Lazy<E> {
    mono: crate::poly::Mono,
    coeff: Poly<E>,
    power: LcPower,
}

/// The normal form over Q(a) of `f` modulo `basis` (a Gröbner basis over
/// Q(a), [`Params`]), with lazy denominators: each x-monomial's
/// coefficient is kept as c / ∏ l_j^{e_j} (l_j the leading coefficient
/// in Q[a] of basis element j), so a reduction step touches only the
/// terms it changes, instead of multiplying all of f by l_j as
/// pseudo-division does; a numerator is divided by l_j whenever l_j
/// divides it. Returns (E, r) with ∏ l_j^{E_j}·f ≡ r modulo the basis
/// (r ∈ Q[x, a], no term of r divisible by a leading x-monomial): r is
/// zero exactly when f lies in the ideal over Q(a), and r is the normal
/// form over Q(a) times the unit ∏ l_j^{E_j}. (The same normal form as
/// [`Params::normal_form`] up to a factor in Q[a] \ {0}.)
pub fn normal_form<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    basis: &[Poly<Q::Elem>],
    f: &Poly<Q::Elem>,
) -> Result<(LcPower, Poly<Q::Elem>)> {
    let nx = params.nx;
    let nb = basis.len();
    let full = |x: &[u32]| -> Vec<u32> {
        let mut e = vec![0u32; ring.nvars()];
        e[..nx].copy_from_slice(x);
        e
    };
    // Each basis element: leading x-exponents, l_j, and its tail.
    let mut heads = Vec::with_capacity(nb);
    for b in basis {
        let mut cs = params.x_coefficients(ring, b)?.into_iter();
        let (hx, l) = cs.next().ok_or(Error::Unsupported { what: "a zero element in a basis over Q(a)".into() })?;
        heads.push((hx, l, cs.collect::<Vec<_>>()));
    }
    let mut powers: Vec<Vec<Poly<Q::Elem>>> = heads.iter().map(|_| vec![ring.one()]).collect();
    let mut pow = |j: usize, k: u32| -> Poly<Q::Elem> {
        while powers[j].len() <= k as usize {
            let next = ring.mul(powers[j].last().expect("l^0"), &heads[j].1);
            powers[j].push(next);
        }
        powers[j][k as usize].clone()
    };
    let mut pending: std::collections::HashMap<Vec<u32>, Lazy<Q::Elem>> = std::collections::HashMap::new();
    for (x, c) in params.x_coefficients(ring, f)? {
        let mono = ring.mono(&full(&x))?;
        pending.insert(x, Lazy { mono, coeff: c, power: vec![0; nb] });
    }
    let mut rem: Vec<(Vec<u32>, Lazy<Q::Elem>)> = Vec::new();
    while let Some(top) = pending.iter().max_by(|a, b| ring.cmp_mono(a.1.mono, b.1.mono)).map(|(x, _)| x.clone()) {
        let t = pending.remove(&top).expect("present");
        let Some(j) = heads.iter().position(|(h, _, _)| h.iter().zip(&top).all(|(a, b)| a <= b)) else {
            rem.push((top, t));
            continue;
        };
        // c/L·x^top ≡ −Σ (c·β)/(L·l_j)·x^(top − h + tx) over the tail (tx, β).
        let mut power = t.power.clone();
        power[j] += 1;
        let tail = heads[j].2.clone();
        for (tx, beta) in tail {
            let x: Vec<u32> = (0..nx).map(|i| top[i] - heads[j].0[i] + tx[i]).collect();
            let add = ring.neg(&ring.mul(&t.coeff, &beta));
            match pending.remove(&x) {
                None => {
                    let mono = ring.mono(&full(&x))?;
                    pending.insert(x, Lazy { mono, coeff: add, power: power.clone() });
                }
                Some(old) => {
                    let e: LcPower = (0..nb).map(|i| old.power[i].max(power[i])).collect();
                    let mut a = old.coeff;
                    let mut b = add;
                    for i in 0..nb {
                        if e[i] > old.power[i] {
                            a = ring.mul(&a, &pow(i, e[i] - old.power[i]));
                        }
                        if e[i] > power[i] {
                            b = ring.mul(&b, &pow(i, e[i] - power[i]));
                        }
                    }
                    let mut c = ring.add(&a, &b);
                    if c.is_zero() {
                        continue;
                    }
                    let mut e = e;
                    for i in 0..nb {
                        while e[i] > 0 && !ring.is_constant(&heads[i].1) {
                            match ring.exact_div(&c, &heads[i].1) {
                                Some(d) => {
                                    c = d;
                                    e[i] -= 1;
                                }
                                None => break,
                            }
                        }
                    }
                    pending.insert(x, Lazy { mono: old.mono, coeff: c, power: e });
                }
            }
        }
    }
    let top: LcPower = (0..nb).map(|i| rem.iter().map(|(_, t)| t.power[i]).max().unwrap_or(0)).collect();
    let mut r = Poly::zero();
    for (x, t) in rem {
        let mut c = t.coeff;
        for (i, (&hi, &lo)) in top.iter().zip(&t.power).enumerate() {
            if hi > lo {
                c = ring.mul(&c, &pow(i, hi - lo));
            }
        }
        let m = ring.from_terms(vec![(full(&x), ring.coeff().one())])?;
        r = ring.add(&r, &ring.mul(&c, &m));
    }
    Ok((top, r))
}

/// b = num/den reduced modulo the basis over Q(a): with ∏ l^{e_i}·num_i ≡
/// r_i and ∏ l^{e_D}·den ≡ r_D ([`normal_form`]) and E = max_i e_i,
/// b ≡ (r_i·l^{E − e_i + e_D}) / (r_D·l^E) wherever no l_j vanishes.
fn reduce_fraction<Q: RationalField>(
    ring: &PolyRing<Q>,
    params: Params,
    basis: &[Poly<Q::Elem>],
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Fraction<Q::Elem>> {
    let lcs: Vec<Poly<Q::Elem>> = basis.iter().map(|b| params.leading_coefficient(ring, b)).collect::<Result<_>>()?;
    let times = |p: &Poly<Q::Elem>, e: &[u32]| -> Poly<Q::Elem> {
        let mut p = p.clone();
        for (l, &k) in lcs.iter().zip(e) {
            for _ in 0..k {
                p = ring.mul(&p, l);
            }
        }
        p
    };
    let (ed, rd) = normal_form(ring, params, basis, den)?;
    let parts: Vec<(LcPower, Poly<Q::Elem>)> =
        num.iter().map(|p| normal_form(ring, params, basis, p)).collect::<Result<_>>()?;
    let top: LcPower = (0..lcs.len()).map(|i| parts.iter().map(|(e, _)| e[i]).max().unwrap_or(0)).collect();
    let out: Vec3<Q::Elem> = std::array::from_fn(|c| {
        let (e, r) = &parts[c];
        let k: Vec<u32> = (0..lcs.len()).map(|i| top[i] - e[i] + ed[i]).collect();
        times(r, &k)
    });
    Ok((out, times(&rd, &top)))
}

/// The ring of the proof: the component's ring with the free translation
/// parameters s1…s_f inserted after z in the main block, and the images
/// of the component ring's variables there.
fn extended<Q: RationalField>(ring: &PolyRing<Q>, f: usize) -> Result<Extension<Q>> {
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
    let nf = |p: &Poly<Q::Elem>| normal_form(&r, params, &basis, p).map(|(_, f)| f);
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
            modulo: false,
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
    let den = r.mul(&m, &rotation(&r, &q).n2);
    let plain = lowest_terms(&r, &num, &den)?;
    let (rnum, rden) = reduce_fraction(&r, params, &basis, &num, &den)?;
    let reduced = lowest_terms(&r, &rnum, &rden)?;
    let size = |(n, d): &Fraction<Q::Elem>| n.iter().map(|p| p.nterms()).sum::<usize>() + d.nterms();
    let modulo = size(&reduced) < size(&plain);
    let (num, den) = if modulo { reduced } else { plain };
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
        modulo,
    })
}

/// num/den divided by the gcd of its four polynomials, den primitive with
/// a positive leading coefficient.
fn lowest_terms<Q: RationalField>(
    r: &PolyRing<Q>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Fraction<Q::Elem>> {
    let (mut num, mut den) = (num.clone(), den.clone());
    let mut all: Vec<Poly<Q::Elem>> = num.to_vec();
    all.push(den.clone());
    let g = gcd_list(r, &all);
    if !g.is_zero() && !r.is_constant(&g) {
        for p in num.iter_mut() {
            *p = r.exact_div(p, &g).ok_or(Error::NotDivisible)?;
        }
        den = r.exact_div(&den, &g).ok_or(Error::NotDivisible)?;
    }
    if den.is_zero() {
        return Ok((num, den));
    }
    let kf = r.coeff();
    let scale = kf.div(&r.leading_coeff(&r.primitive_part(&den)), &r.leading_coeff(&den))?;
    Ok((num.map(|p| r.scale(&p, &scale)), r.scale(&den, &scale)))
}
