//! Reality decided exactly (issue #23, item 3): an exact real point q ≠ 0
//! of a homogeneous prime P of Q[w, x, y, z], or a certificate that its
//! only real point is q = 0.
//!
//! **Points.** The linear elements of P's reduced basis fix the *led*
//! coordinates; every real q ≠ 0 of V(P) has a free coordinate c ≠ 0, so
//! the charts x_c = 1 (one per free coordinate) cover the real points. On a
//! chart V(P) is a variety of dimension e = dim P − 1. For e = 0 its points
//! are read off the quotient algebra ([`fibre`]). For e = 1 (a curve of
//! any genus) a second free coordinate t is the projection: the chart's
//! ideal with u = Σ λᵢ·xᵢ is eliminated to a plane curve F(t, u) = 0, the
//! real roots of D(t) = lc_u(F)·Res_u(F, ∂F/∂u) are isolated exactly
//! (Sturm), and one rational t is taken in every cell between consecutive
//! roots and beyond the extreme ones. Over each cell the number of real
//! roots of F(t, ·) is constant, and the t-projection of a real branch of
//! the curve is an interval whose ends are roots of D (or ±∞): so every
//! real branch meets the fibre of some sample. That fibre (the ideal plus
//! t − t₀, zero-dimensional) is solved exactly by [`fibre`] and a real
//! point of it is lifted to Q or to a number field Q(α) (α a real root of
//! the fibre's eliminant, [`NumberField`]). For e ≥ 2 further free
//! coordinates are fixed at small rationals first (a search: when it
//! fails, reality is not decided). Isolated real points of a curve (real
//! points on no real branch) lie over roots of D and are not sought: a
//! prime whose real points are all isolated is left *not decided*.
//!
//! **Certificates.** A prime is set aside only with a [`Certificate`] that
//! [`Certificate::check`] recomputes: a quadratic form in the prime that is
//! definite on the linear subspace the prime's linear elements cut out
//! (then a real zero of P is q = 0). n2 in the prime is the special case
//! [`super::strata::Reality::OnlyOrigin`].

use super::strata::{point_in, point_rational, simplest_between, RealPoint};
use super::LinearModel;
use crate::error::{Error, Result};
use crate::field::{dense, real::real_roots, RationalField, Ring};
use crate::matrix::{det, rank, resultant, solve, Matrix, Solution};
use crate::poly::algebraic::{minimal_polynomial, to_number_field};
use crate::poly::groebner::decompose::linear_split;
use crate::poly::groebner::{eliminate, groebner_with, normal_form, Budget, Options};
use crate::poly::{Poly, PolyRing};
use std::cmp::Ordering;
use std::time::Duration;

/// A checkable proof that a homogeneous prime has no real point but q = 0.
#[derive(Clone, Debug, PartialEq)]
pub enum Certificate<E> {
    /// `form` (a quadratic form in q) lies in the prime and is definite on
    /// the subspace of the prime's linear elements: at a real zero q of the
    /// prime, form(q) = 0 forces q = 0.
    DefiniteForm {
        /// The quadratic form.
        form: Poly<E>,
    },
}

impl<E: Clone> Certificate<E> {
    /// The certificate as canonical text.
    pub fn text<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>) -> String {
        match self {
            Certificate::DefiniteForm { form } => {
                format!("the form {} lies in the prime and is definite on its linear subspace", ring.fmt_elem(form))
            }
        }
    }
}

impl<E> Certificate<E> {
    /// The kind of certificate, for the short text (`definite form`).
    pub fn kind(&self) -> &'static str {
        match self {
            Certificate::DefiniteForm { .. } => "definite form",
        }
    }
    /// Recompute the certificate against the prime with reduced Gröbner
    /// basis `basis`: the form reduces to 0 modulo the basis, and its
    /// restriction to the linear subspace is a definite quadratic form
    /// (every leading principal minor of its Gram matrix, or of minus it,
    /// is positive; exact). `false` for anything else.
    pub fn check<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>, basis: &[Poly<E>]) -> Result<bool> {
        match self {
            Certificate::DefiniteForm { form } => {
                if ring.degree(form) != Some(2) || !is_form(ring, form) {
                    return Ok(false);
                }
                if !normal_form(ring, form, basis)?.is_zero() {
                    return Ok(false);
                }
                definite_on_subspace(ring, form, basis)
            }
        }
    }
}

/// Whether every term of `f` has total degree 2.
fn is_form<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>) -> bool {
    f.terms().iter().all(|(m, _)| ring.exps(*m).iter().sum::<u32>() == 2)
}

/// Whether the quadratic form `f`, restricted to the subspace cut out by
/// the linear elements of `basis` (a reduced basis: each led variable a
/// combination of the free ones), is definite.
fn definite_on_subspace<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    basis: &[Poly<Q::Elem>],
) -> Result<bool> {
    let k = ring.coeff();
    let n = ring.nvars();
    let (_, free) = linear_split(ring, basis);
    if free.is_empty() {
        return Ok(false);
    }
    // Images: a free variable is itself, a led one −(rest)/lc.
    let mut images: Vec<Poly<Q::Elem>> = (0..n).map(|i| ring.gen(i)).collect();
    for g in basis.iter().filter(|g| ring.degree(g) == Some(1)) {
        let Some(lead) = (0..n).find(|&i| ring.exp(g.terms()[0].0, i) > 0) else { continue };
        let lc = g.terms()[0].1.clone();
        let rest = ring.sub(g, &ring.scale(&ring.gen(lead), &lc));
        if (0..n).any(|i| !free.contains(&i) && ring.degree_in(&rest, i).unwrap_or(0) > 0) {
            return Ok(false);
        }
        images[lead] = ring.scale(&rest, &k.neg(&k.inv(&lc)?));
    }
    let g = ring.substitute(f, ring, &images)?;
    if !is_form(ring, &g) {
        return Ok(false);
    }
    let m = free.len();
    let half = k.from_ratio(1, 2)?;
    let mut gram = vec![vec![k.zero(); m]; m];
    for (mono, c) in g.terms() {
        let e = ring.exps(*mono);
        let vars: Vec<usize> = free.iter().enumerate().filter(|(_, &v)| e[v] > 0).map(|(j, _)| j).collect();
        match vars.as_slice() {
            [i] => gram[*i][*i] = c.clone(),
            [i, j] => {
                let h = k.mul(c, &half);
                gram[*i][*j] = h.clone();
                gram[*j][*i] = h;
            }
            _ => return Ok(false),
        }
    }
    let minor = |s: usize, sign: &Q::Elem| -> Result<Ordering> {
        let sub = Matrix::from_fn(s, s, |i, j| k.mul(&gram[i][j], sign));
        Ok(k.sign(&det(k, &sub)?))
    };
    for sign in [k.one(), k.neg(&k.one())] {
        let mut all = true;
        for s in 1..=m {
            all &= minor(s, &sign)? == Ordering::Greater;
        }
        if all {
            return Ok(true);
        }
    }
    Ok(false)
}

/// Small multipliers tried for a definite combination g₁ + λ·g₂ of two
/// quadratic elements.
const PENCIL: [(i64, i64); 6] = [(1, 1), (-1, 1), (2, 1), (-2, 1), (1, 2), (-1, 2)];

/// A certificate that the prime with reduced basis `basis` has no real
/// point but q = 0, when one is found: a quadratic element, or a
/// combination g₁ + λ·g₂ of two (λ from [`PENCIL`]), definite on the
/// linear subspace. Each candidate is returned only if
/// [`Certificate::check`] accepts it. `None`: none found (not a proof of
/// a real point).
pub fn certificate<Q: RationalField>(
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
) -> Result<Option<Certificate<Q::Elem>>> {
    let k = ring.coeff();
    let quads: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| ring.degree(g) == Some(2) && is_form(ring, g)).collect();
    let mut candidates: Vec<Poly<Q::Elem>> = quads.iter().map(|g| (*g).clone()).collect();
    for (i, g1) in quads.iter().enumerate() {
        for g2 in &quads[i + 1..] {
            for (p, q) in PENCIL {
                candidates.push(ring.add(g1, &ring.scale(g2, &k.from_ratio(p, q)?)));
            }
        }
    }
    for form in candidates {
        let c = Certificate::DefiniteForm { form };
        if c.check(ring, basis)? {
            return Ok(Some(c));
        }
    }
    Ok(None)
}

/// The points of a zero-dimensional ideal: its quotient algebra A is
/// Q[u]/(μ) for u = Σ λᵢ·xᵢ, every coordinate xᵢ = hᵢ(u).
struct Fibre<E> {
    /// The minimal polynomial of u on A, squarefree, of degree dim A.
    mu: Vec<E>,
    /// hᵢ for every variable of the ring (ascending coefficients).
    coords: Vec<Vec<E>>,
}

/// Separating forms tried, as coefficient cycles.
const LAMBDAS: [[i64; 4]; 4] = [[1, 2, 3, 5], [1, -3, 7, 2], [3, 1, -2, 11], [1, 5, -4, 9]];

/// At most this many standard monomials in a fibre's quotient.
const MAX_FIBRE: usize = 48;

/// The points of the ideal generated by `gens`, if it is zero-dimensional
/// and radical with a separating u among [`LAMBDAS`]: by the Gröbner basis,
/// the standard monomials (a basis of A, dimension D), the Krylov vectors
/// 1, u, …, u^D in that basis. If 1, …, u^{D−1} are independent, the
/// relation of u^D is μ (the minimal polynomial of multiplication by u,
/// which is then its characteristic polynomial); μ squarefree means D
/// distinct eigenvalues, so D distinct points on which u takes distinct
/// values: A is reduced and A = Q[u]/(μ), and each xᵢ is solved in the
/// basis of powers. So the real points are exactly hᵢ(α) for the real
/// roots α of μ. `Some` with μ = 1 for the empty set; `None` otherwise
/// (positive dimension, too large, or no separating u found).
fn fibre<Q: RationalField>(s: &PolyRing<Q>, gens: &[Poly<Q::Elem>], opts: &Options) -> Result<Option<Fibre<Q::Elem>>> {
    let k = s.coeff();
    let n = s.nvars();
    let g = groebner_with(s, gens, opts)?;
    if g.iter().any(|p| s.is_constant(p) && !p.is_zero()) {
        return Ok(Some(Fibre { mu: vec![k.one()], coords: Vec::new() }));
    }
    let leads: Vec<Vec<u32>> = g.iter().filter(|p| !p.is_zero()).map(|p| s.exps(p.terms()[0].0)).collect();
    let mut bound = vec![0u32; n];
    for (i, b) in bound.iter_mut().enumerate() {
        let pure = leads.iter().filter(|l| l[i] > 0 && (0..n).all(|j| j == i || l[j] == 0)).map(|l| l[i]).min();
        match pure {
            Some(e) => *b = e,
            None => return Ok(None),
        }
    }
    let total: u64 = bound.iter().map(|&b| u64::from(b)).product();
    if total > 4096 {
        return Ok(None);
    }
    let mut standard: Vec<Vec<u32>> = Vec::new();
    for code in 0..total {
        let mut rest = code;
        let e: Vec<u32> = bound
            .iter()
            .map(|&b| {
                let v = (rest % u64::from(b)) as u32;
                rest /= u64::from(b);
                v
            })
            .collect();
        if !leads.iter().any(|l| l.iter().zip(&e).all(|(a, b)| a <= b)) {
            standard.push(e);
        }
    }
    let d = standard.len();
    if d == 0 || d > MAX_FIBRE {
        return Ok(None);
    }
    let monos = standard.iter().map(|e| s.mono(e)).collect::<Result<Vec<_>>>()?;
    let vector = |p: &Poly<Q::Elem>| -> Option<Vec<Q::Elem>> {
        let mut v = vec![k.zero(); d];
        for (m, c) in p.terms() {
            let i = monos.iter().position(|x| x == m)?;
            v[i] = c.clone();
        }
        Some(v)
    };
    for lambda in LAMBDAS {
        let mut u = s.zero();
        for i in 0..n {
            u = s.add(&u, &s.scale(&s.gen(i), &k.from_i64(lambda[i % 4])));
        }
        let mut powers = vec![normal_form(s, &s.one(), &g)?];
        for j in 0..d {
            let next = normal_form(s, &s.mul(&u, &powers[j]), &g)?;
            powers.push(next);
        }
        let Some(vs) = powers.iter().map(&vector).collect::<Option<Vec<_>>>() else { return Ok(None) };
        let m = Matrix::from_fn(d, d, |r, c| vs[c][r].clone());
        if rank(k, &m) < d {
            continue;
        }
        let Solution::Unique(rel) = solve(k, &m, &vs[d])? else { continue };
        let mut mu: Vec<Q::Elem> = rel.iter().map(|c| k.neg(c)).collect();
        mu.push(k.one());
        let dmu = dense::derivative(k, &mu);
        if dense::degree(&dense::gcd(k, &mu, &dmu)).unwrap_or(0) > 0 {
            continue;
        }
        let mut coords = Vec::with_capacity(n);
        for i in 0..n {
            let Some(xi) = vector(&normal_form(s, &s.gen(i), &g)?) else { return Ok(None) };
            let Solution::Unique(h) = solve(k, &m, &xi)? else { return Ok(None) };
            let mut h = h;
            dense::trim(k, &mut h);
            coords.push(h);
        }
        return Ok(Some(Fibre { mu, coords }));
    }
    Ok(None)
}

/// An exact real point of a fibre, if it has one: the real roots of μ by
/// Sturm isolation, the first of least degree over Q (at most 4, the
/// number fields' limit) lifted: a rational point, or q in Q(α).
fn lift<Q: RationalField>(model: &LinearModel<Q>, f: &Fibre<Q::Elem>) -> Result<Option<RealPoint<Q::Elem>>> {
    let k = model.ring.coeff();
    if dense::degree(&f.mu).unwrap_or(0) == 0 {
        return Ok(None);
    }
    let mut roots: Vec<(usize, crate::field::RealAlg<Q>, Vec<Q::Elem>)> = Vec::new();
    for alpha in real_roots(k, &f.mu)? {
        let m = minimal_polynomial(&alpha)?;
        roots.push((dense::degree(&m).unwrap_or(0), alpha, m));
    }
    roots.sort_by_key(|(d, _, _)| *d);
    let Some((deg, alpha, m)) = roots.into_iter().next() else { return Ok(None) };
    if deg == 1 {
        let a = k.neg(&m[0]);
        let pt: Vec<Q::Elem> = f.coords.iter().map(|h| dense::eval(k, h, &a)).collect();
        return Ok(Some(point_rational(model, &pt)?));
    }
    if deg > 4 {
        return Ok(None);
    }
    let (nf, _) = to_number_field(&alpha, "a")?;
    let pt: Vec<Vec<Q::Elem>> = f.coords.iter().map(|h| nf.from_coeffs(h)).collect();
    let poly = dense::to_text(k, nf.minimal_polynomial(), "t");
    let field = format!("a: {poly} = 0, a ≈ {:.6}", nf.to_f64(&nf.gen()));
    Ok(Some(point_in(model, &nf, |c| nf.from_base(c.clone()), |v| nf.to_f64(v), &pt, field)?))
}

/// Small values for the free coordinates fixed on a variety of dimension
/// ≥ 2 of a chart (a search, see the module documentation).
const FIXED: [i64; 5] = [0, 1, -1, 2, 3];

/// An exact real point q ≠ 0 of the prime `basis` (reduced, homogeneous,
/// of Krull dimension `dimension`), by the procedure of the module
/// documentation; `None` when none was found (not a proof of absence).
pub fn exact_point<Q: RationalField>(
    model: &LinearModel<Q>,
    basis: &[Poly<Q::Elem>],
    dimension: usize,
) -> Result<Option<RealPoint<Q::Elem>>> {
    let opts = Options::with_budget(Budget::unlimited().with_time_limit(Duration::from_millis(EXACT_MS)));
    match search_charts(model, basis, dimension, &opts) {
        Err(Error::BudgetExceeded { .. }) => Ok(None),
        other => other,
    }
}

/// The time limit of each Gröbner computation of [`exact_point`], in ms:
/// past it the point is not found (reality not decided), never an error.
pub const EXACT_MS: u64 = 20_000;

/// The charts of [`exact_point`].
fn search_charts<Q: RationalField>(
    model: &LinearModel<Q>,
    basis: &[Poly<Q::Elem>],
    dimension: usize,
    opts: &Options,
) -> Result<Option<RealPoint<Q::Elem>>> {
    let r = &model.ring;
    let k = r.coeff();
    let (_, free) = linear_split(r, basis);
    if dimension == 0 || free.is_empty() {
        return Ok(None);
    }
    let e = dimension - 1;
    let lin = |i: usize, v: &Q::Elem| r.sub(&r.gen(i), &r.constant(v.clone()));
    for &c in &free {
        let mut chart = basis.to_vec();
        chart.push(lin(c, &k.one()));
        if e == 0 {
            if let Some(f) = fibre(r, &chart, opts)? {
                if let Some(pt) = lift(model, &f)? {
                    return Ok(Some(pt));
                }
            }
            continue;
        }
        let others: Vec<usize> = free.iter().copied().filter(|&i| i != c).collect();
        if others.len() < e {
            continue;
        }
        // Fix e − 1 of the other free coordinates (the first ones) to small
        // values, leaving a curve; each remaining one is tried as t.
        let fixed: Vec<usize> = others[..e - 1].to_vec();
        let rest: Vec<usize> = others[e - 1..].to_vec();
        let codes = FIXED.len().pow(fixed.len() as u32);
        for code in 0..codes {
            let mut curve = chart.clone();
            let mut x = code;
            for &i in &fixed {
                curve.push(lin(i, &k.from_i64(FIXED[x % FIXED.len()])));
                x /= FIXED.len();
            }
            for &t in &rest {
                if let Some(pt) = curve_point(model, &curve, t, opts)? {
                    return Ok(Some(pt));
                }
            }
        }
    }
    Ok(None)
}

/// An exact real point of the curve `gens` (of one chart, in the ring of
/// q) on a real branch, projected to the coordinate `t`: the cells of the
/// plane projection (t, u) and one fibre per cell (module documentation).
fn curve_point<Q: RationalField>(
    model: &LinearModel<Q>,
    gens: &[Poly<Q::Elem>],
    t: usize,
    opts: &Options,
) -> Result<Option<RealPoint<Q::Elem>>> {
    let r = &model.ring;
    let k = r.coeff();
    let n = r.nvars();
    let Some(crit) = critical_polynomial(r, gens, t, opts)? else { return Ok(None) };
    let roots = real_roots(k, &crit)?;
    let mut samples: Vec<Q::Elem> = Vec::new();
    match (roots.first(), roots.last()) {
        (Some(first), Some(last)) => {
            samples.push(k.sub(first.interval().0, &k.one()));
            for w in roots.windows(2) {
                samples.push(simplest_between(k, w[0].interval().1, w[1].interval().0));
            }
            samples.push(k.add(last.interval().1, &k.one()));
        }
        _ => samples.push(k.zero()),
    }
    samples.sort_by_cached_key(|v| k.fmt_elem(v).len());
    for t0 in samples {
        let mut g = gens.to_vec();
        g.push(r.sub(&r.gen(t), &r.constant(t0)));
        let Some(f) = fibre(r, &g, opts)? else { continue };
        debug_assert!(f.coords.is_empty() || f.coords.len() == n);
        if let Some(pt) = lift(model, &f)? {
            return Ok(Some(pt));
        }
    }
    Ok(None)
}

/// D(t) = lc_u(F)·Res_u(F, ∂F/∂u) for the plane curve F(t, u) = 0, the
/// elimination of the curve `gens` with u = Σ λᵢ·xᵢ (λ the first of
/// [`LAMBDAS`]) onto (t, u); `None` when the elimination ideal is not
/// principal or D vanishes identically (t constant on the curve).
fn critical_polynomial<Q: RationalField>(
    r: &PolyRing<Q>,
    gens: &[Poly<Q::Elem>],
    t: usize,
    opts: &Options,
) -> Result<Option<Vec<Q::Elem>>> {
    let k = r.coeff();
    let n = r.nvars();
    let uname = (0..).map(|i| format!("u{i}")).find(|v| !r.vars().iter().any(|x| x == v)).expect("a fresh name");
    let mut names: Vec<&str> = r.vars().iter().map(String::as_str).collect();
    names.push(&uname);
    let big = PolyRing::new(k.clone(), &names, r.order())?;
    let images: Vec<Poly<Q::Elem>> = (0..n).map(|i| big.gen(i)).collect();
    let mut g = gens.iter().map(|p| r.substitute(p, &big, &images)).collect::<Result<Vec<_>>>()?;
    let mut u = big.gen(n);
    for i in 0..n {
        u = big.sub(&u, &big.scale(&big.gen(i), &k.from_i64(LAMBDAS[0][i % 4])));
    }
    g.push(u);
    let elim: Vec<&str> = (0..n).filter(|&i| i != t).map(|i| names[i]).collect();
    let plane = eliminate(&big, &g, &elim, opts)?;
    let small = plane.ring();
    let with_u: Vec<&Poly<Q::Elem>> = plane.basis().iter().filter(|p| small.degree_in(p, 1).unwrap_or(0) > 0).collect();
    let [f] = with_u.as_slice() else { return Ok(None) };
    if plane.basis().len() != 1 {
        return Ok(None);
    }
    let du = small.degree_in(f, 1).unwrap_or(0);
    let lc = small.from_terms(
        f.terms()
            .iter()
            .filter(|(m, _)| small.exp(*m, 1) == du)
            .map(|(m, c)| (vec![small.exp(*m, 0), 0], c.clone()))
            .collect(),
    )?;
    let fu = small.derivative(f, 1);
    let res = if du == 1 { small.one() } else { resultant(small, f, &fu, 1)? };
    let d = small.mul(&lc, &res);
    if d.is_zero() {
        return Ok(None);
    }
    let deg = small.degree_in(&d, 0).unwrap_or(0) as usize;
    let mut dense_d = vec![k.zero(); deg + 1];
    for (m, c) in d.terms() {
        if small.exp(*m, 1) > 0 {
            return Ok(None);
        }
        dense_d[small.exp(*m, 0) as usize] = c.clone();
    }
    dense::trim(k, &mut dense_d);
    Ok(Some(dense_d))
}
