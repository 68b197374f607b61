//! The translation b of a rigid motion q' = R q + b (Eq. (2)), derived:
//! for a fixed rotation R = M/n2 the six coplanarity conditions are linear
//! in b = (b1, b2, b3), A·b = c with polynomial entries in the rotation
//! parameters. Cramer's rule on a 3×3 subsystem with nonzero determinant
//! gives b; the other three equations are then checked to vanish
//! identically.
//!
//! Canonical form of a [`Translation`]: b = (B1, B2, B3)/D with D primitive,
//! positive leading coefficient, and every common factor from the candidate
//! list (the ring's variables, n2; the full gcd in one variable) cancelled.

use super::constraints::{residuals_of, Condition, ConstraintSystem};
use super::rotation::Rotation;
use super::{det3, identity, mat_vec, scale3, Identity, Vec3};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::poly::{Mono, Poly, PolyRing};
use std::cmp::Ordering;

/// One row A·b = c of the linear system, reduced by n2 and content.
#[derive(Clone, Debug, PartialEq)]
pub struct Row<E> {
    /// The edge pair whose coplanarity gives this row.
    pub name: String,
    /// The coefficients of b1, b2, b3.
    pub a: Vec3<E>,
    /// The right-hand side.
    pub c: Poly<E>,
}

/// A derived translation b = num / den, with the evidence.
#[derive(Clone, Debug, PartialEq)]
pub struct Translation<E> {
    /// The numerators (B1, B2, B3).
    pub num: Vec3<E>,
    /// The common denominator D.
    pub den: Poly<E>,
    /// The six rows of the linear system.
    pub rows: Vec<Row<E>>,
    /// The rows of the 3×3 subsystem used by Cramer's rule.
    pub subsystem: [usize; 3],
    /// Its determinant (before cancellation).
    pub det: Poly<E>,
    /// A·B − c·D for each of the six rows: all must be zero.
    pub checks: Vec<Identity<E>>,
    /// Whether b is certainly in lowest terms: in one variable the gcd was
    /// cancelled; otherwise D is, up to a constant, a product of the
    /// candidates (the variables and n2, irreducible for every family here),
    /// none of which divides all numerators.
    pub lowest_terms: bool,
}

impl<E> Translation<E> {
    /// Whether every row of the system holds identically.
    pub fn consistent(&self) -> bool {
        self.checks.iter().all(|c| c.holds())
    }
}

/// The six coplanarity rows for the rotation `rot` (of the param ring
/// `ring`); with `scale` the frames are scaled by that polynomial.
pub fn linear_system<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    ring: &PolyRing<Q>,
    rot: &Rotation<Q::Elem>,
    scale: Option<&Poly<Q::Elem>>,
) -> Result<Vec<Row<Q::Elem>>> {
    let base: Vec<Vec3<Q::Elem>> = (1..=sys.mechanism.q_count())
        .map(|i| {
            // The vertices of Q at the start pose from the constraint
            // system's mechanism (the paper's cube by default; any
            // mechanism of issue #23).
            let v = sys.mechanism.q(i);
            let mut q: Vec3<Q::Elem> = std::array::from_fn(|c| ring.constant(ring.coeff().from_rational(&v[c])));
            if let Some(s) = scale {
                q = scale3(ring, s, &q);
            }
            mat_vec(ring, &rot.m, &q)
        })
        .collect();
    // The residual with b = n2·e_k minus the one with b = 0 is the residual
    // of the difference h_k(Q) = f(Q + e_k) − f(Q) (every Qi shifted by the
    // unit vector e_k), at the same points: den²·f(V/den + e_k) − den²·f(V/den)
    // = den²·h_k(V/den). The conditions have degree ≤ 2 in the coordinates,
    // so h_k has degree ≤ 1: its residual is a linear combination of the
    // points, and only f(V) itself needs products.
    let shifted = |k: usize| -> Vec<Condition<Q::Elem>> {
        sys.coplanarity
            .iter()
            .map(|c| Condition { poly: shift_difference(&sys.ring, &c.poly, k, sys.ncoords()), ..c.clone() })
            .collect()
    };
    let r0 = residuals_of(sys, &sys.coplanarity, ring, &base, &rot.n2, scale)?;
    let dk = [
        residuals_of(sys, &shifted(0), ring, &base, &rot.n2, scale)?,
        residuals_of(sys, &shifted(1), ring, &base, &rot.n2, scale)?,
        residuals_of(sys, &shifted(2), ring, &base, &rot.n2, scale)?,
    ];
    let mut rows = Vec::new();
    for (i, cond) in sys.coplanarity.iter().enumerate() {
        let mut polys = vec![dk[0][i].clone(), dk[1][i].clone(), dk[2][i].clone(), ring.neg(&r0[i])];
        cancel(ring, &mut polys, std::slice::from_ref(&rot.n2));
        let name = cond.pair.map(|p| p.name()).unwrap_or_default();
        rows.push(Row { name, a: [polys[0].clone(), polys[1].clone(), polys[2].clone()], c: polys[3].clone() });
    }
    Ok(rows)
}

/// `f(Q + e_k) − f(Q)` for a polynomial `f` of the coordinate ring
/// `x1, y1, z1, …, xm, ym, zm` (its first `n` = 3m variables, then `sc`):
/// every coordinate with component `k` shifted by 1, by the binomial
/// expansion of each term.
fn shift_difference<Q: RationalField>(sr: &PolyRing<Q>, f: &Poly<Q::Elem>, k: usize, n: usize) -> Poly<Q::Elem> {
    let kf = sr.coeff();
    let lay = sr.layout();
    let mut out: Vec<(Mono, Q::Elem)> = Vec::with_capacity(4 * f.nterms());
    for (m, c) in f.terms() {
        // A term free of the shifted coordinates cancels in the difference.
        if !(k..n).step_by(3).any(|v| lay.exp(*m, v) > 0) {
            continue;
        }
        let mut expanded: Vec<(Mono, Q::Elem)> = vec![(*m, c.clone())];
        for v in (k..n).step_by(3) {
            let ev = lay.exp(*m, v);
            if ev == 0 {
                continue;
            }
            let unit = 1u128 << lay.shift(v);
            let mut next = Vec::with_capacity(expanded.len() * (ev as usize + 1));
            for (mm, cc) in &expanded {
                // (x_v + 1)^ev = Σ_j binom(ev, j)·x_v^j, x_v^ev in mm.
                let mut binom = 1i64;
                for j in 0..=ev {
                    let m2 = Mono(mm.0 - (ev - j) as u128 * unit);
                    next.push((m2, if binom == 1 { cc.clone() } else { kf.mul(cc, &kf.from_i64(binom)) }));
                    binom = binom * (ev - j) as i64 / (j + 1) as i64;
                }
            }
            expanded = next;
        }
        // The expansion holds the term itself once (every x_v kept), which
        // the difference removes.
        out.extend(expanded.into_iter().filter(|(mm, _)| mm != m));
    }
    sr.from_packed(out)
}

/// Divide all of `polys` by each candidate as often as it divides all of
/// them, then by their joint content; in one variable, by their gcd.
fn cancel<Q: RationalField>(ring: &PolyRing<Q>, polys: &mut [Poly<Q::Elem>], candidates: &[Poly<Q::Elem>]) {
    for c in candidates {
        if ring.is_constant(c) {
            continue;
        }
        while polys.iter().any(|p| !p.is_zero()) {
            let q: Option<Vec<_>> = polys.iter().map(|p| ring.exact_div(p, c)).collect();
            match q {
                Some(q) => polys.clone_from_slice(&q),
                None => break,
            }
        }
    }
    if ring.nvars() == 1 {
        let g = monic(ring, crate::poly::gcd::gcd_list(ring, polys));
        if !ring.is_constant(&g) {
            for p in polys.iter_mut() {
                *p = ring.exact_div(p, &g).expect("gcd divides");
            }
        }
    }
    let k = ring.coeff();
    let mut g = k.zero();
    let mut l = k.one();
    for p in polys.iter() {
        for (_, c) in p.terms() {
            let (n, d) = k.numer_denom(c);
            g = k.gcd_int(&g, &n);
            l = k.lcm_int(&l, &d);
        }
    }
    if !k.is_zero(&g) {
        let inv = k.div(&l, &g).expect("nonzero gcd");
        for p in polys.iter_mut() {
            *p = ring.scale(p, &inv);
        }
    }
}

/// `a` scaled to leading coefficient 1 (zero stays zero).
fn monic<Q: RationalField>(ring: &PolyRing<Q>, a: Poly<Q::Elem>) -> Poly<Q::Elem> {
    if a.is_zero() {
        return a;
    }
    let lc = ring.leading_coeff(&a);
    ring.scale(&a, &ring.coeff().inv(&lc).expect("nonzero"))
}

/// Whether `p` is a constant times a product of the candidates.
fn decomposes<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, candidates: &[Poly<Q::Elem>]) -> bool {
    let mut p = p.clone();
    for c in candidates {
        if ring.is_constant(c) {
            continue;
        }
        while let Some(q) = ring.exact_div(&p, c) {
            p = q;
        }
    }
    ring.is_constant(&p) && !p.is_zero()
}

/// Solve the rows by Cramer's rule on the 3×3 subsystem whose determinant
/// is nonzero and simplest (decomposing into candidates first, then fewest
/// terms); cancel, normalise, and check all six rows.
#[allow(clippy::needless_range_loop)]
pub fn solve<Q: RationalField>(
    ring: &PolyRing<Q>,
    rows: Vec<Row<Q::Elem>>,
    candidates: &[Poly<Q::Elem>],
) -> Result<Translation<Q::Elem>> {
    let n = rows.len();
    let k = ring.coeff();
    let (one, minus_one) = (k.one(), k.from_i64(-1));
    // The 2×2 minors of every pair of rows (columns (1,2), (0,2), (0,1)),
    // each computed once; a 3×3 determinant is then the expansion along its
    // first row, as in det3, summed in one accumulator.
    type Minors<E> = Vec<Vec<Option<[Poly<E>; 3]>>>;
    let mut minors: Minors<Q::Elem> = vec![vec![None; n]; n];
    for j in 0..n {
        for l in j + 1..n {
            let (x, y) = (&rows[j].a, &rows[l].a);
            let minor = |p: usize, q: usize| {
                ring.try_sum_of_products(&[(one.clone(), &x[p], &y[q]), (minus_one.clone(), &x[q], &y[p])])
            };
            minors[j][l] = Some([minor(1, 2)?, minor(0, 2)?, minor(0, 1)?]);
        }
    }
    // The nonzero determinants in the order (i, j, l); the chosen one is
    // the first that decomposes into candidates among the fewest terms,
    // else the first with fewest terms.
    let mut dets: Vec<([usize; 3], Poly<Q::Elem>)> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for l in j + 1..n {
                let m = minors[j][l].as_ref().expect("minor of j < l");
                let r = &rows[i].a;
                let d = ring.try_sum_of_products(&[
                    (one.clone(), &r[0], &m[0]),
                    (minus_one.clone(), &r[1], &m[1]),
                    (one.clone(), &r[2], &m[2]),
                ])?;
                if !d.is_zero() {
                    dets.push(([i, j, l], d));
                }
            }
        }
    }
    dets.sort_by_key(|(_, d)| d.nterms());
    let best = match dets.iter().position(|(_, d)| decomposes(ring, d, candidates)) {
        Some(p) => Some(dets.swap_remove(p)),
        None if dets.is_empty() => None,
        None => Some(dets.swap_remove(0)),
    };
    let Some((idx, det)) = best else {
        return Err(Error::SingularSystem { equations: n, unknowns: 3 });
    };
    let a = [&rows[idx[0]], &rows[idx[1]], &rows[idx[2]]];
    let mut polys = Vec::new();
    for k in 0..3 {
        let m: [Vec3<Q::Elem>; 3] = std::array::from_fn(|r| {
            let mut row = a[r].a.clone();
            row[k] = a[r].c.clone();
            row
        });
        polys.push(det3(ring, &m));
    }
    polys.push(det.clone());
    cancel(ring, &mut polys, candidates);
    if k.sign(&ring.leading_coeff(&polys[3])) == Ordering::Less {
        for p in polys.iter_mut() {
            *p = ring.neg(p);
        }
    }
    let den = polys[3].clone();
    let num: Vec3<Q::Elem> = [polys[0].clone(), polys[1].clone(), polys[2].clone()];
    let checks = rows
        .iter()
        .map(|row| {
            let ab = super::dot3(ring, &row.a, &num);
            let res = ring.sub(&ab, &ring.mul(&row.c, &den));
            identity(ring, format!("{} linear in b", row.name), res, &den)
        })
        .collect();
    // In one variable the full gcd was cancelled.
    let lowest_terms = ring.nvars() == 1 || decomposes(ring, &den, candidates);
    Ok(Translation { num, den, rows, subsystem: idx, det, checks, lowest_terms })
}

/// The cancellation candidates of a parameter ring: n2, then every linear
/// form Σ cᵢ·vᵢ with cᵢ ∈ {−1, 0, 1}, first nonzero cᵢ = 1 (the variables
/// among them). All are irreducible; for the families of this crate they
/// hold every factor of the Cramer determinants.
pub fn candidates<Q: RationalField>(ring: &PolyRing<Q>, n2: &Poly<Q::Elem>) -> Vec<Poly<Q::Elem>> {
    // Variables first after n2, then forms by number of terms (the order
    // of the engine's [`linear_forms`]).
    let mut out = vec![n2.clone()];
    out.extend(crate::poly::groebner::decompose::linear_forms(ring));
    out
}

/// Derive the translation for a rotation: the linear system (rows reduced
/// by the [`candidates`]), then [`solve`] with the same candidates.
pub fn derive<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    ring: &PolyRing<Q>,
    rot: &Rotation<Q::Elem>,
    scale: Option<&Poly<Q::Elem>>,
) -> Result<Translation<Q::Elem>> {
    let cands = candidates(ring, &rot.n2);
    let rows = linear_system(sys, ring, rot, scale)?
        .into_iter()
        .map(|row| {
            let mut polys = vec![row.a[0].clone(), row.a[1].clone(), row.a[2].clone(), row.c.clone()];
            cancel(ring, &mut polys, &cands);
            Row { name: row.name, a: [polys[0].clone(), polys[1].clone(), polys[2].clone()], c: polys[3].clone() }
        })
        .collect();
    solve(ring, rows, &cands)
}
