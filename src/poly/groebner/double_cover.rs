//! A primality certificate over Q for a double cover of a plane curve
//! (issue #23 item 4: the right prism's curve of rotations on a quadric
//! and a quartic, which neither a single factorisation nor Kummer theory
//! decides).
//!
//! The reduced basis, besides elements of degree 1, has exactly two
//! elements: f, free of a variable u, and h = c·u² + r with c ∈ Q nonzero
//! and r free of u, where u occurs in no other element; f and g = −r/c are
//! homogeneous in the three (or two) variables W that occur in them. The quotient by the linear elements is a polynomial ring (a
//! reduced basis has no leading variable in any tail), so the ideal is
//! prime when A[u]/(u² − g) is a domain, A = Q[W]/(f) — a free A-module of
//! rank 2 inside Frac(A)[u]/(u² − g) — which holds when
//!
//! 1. f is irreducible over Q (by `factor`), so A is a domain; and
//! 2. g is not a square in Frac(A). It is not when some point P of the
//!    projective curve f = 0 (over Q̄) has intersection multiplicity
//!    I_P(f, g) = 1: then P is a smooth point of f, its local ring a
//!    discrete valuation ring, and g/ℓ² (ℓ a linear form with ℓ(P) ≠ 0)
//!    has valuation 1 there, which a square cannot have. (If f is not
//!    absolutely irreducible the argument runs on the component through P:
//!    A embeds in the coordinate ring of each of them.)
//! 3. Such a P is found by a resultant: for a variable v of W whose pure
//!    power has a nonzero coefficient in both f and g (the point e_v is on
//!    neither curve), the multiplicity of each root of the binary form
//!    Res_v(f, g) is the sum of I_P(f, g) over the points P on the line
//!    through e_v and that root. An irreducible factor of multiplicity 1
//!    over Q gives simple roots, so a single point with I_P = 1. g is a
//!    quadratic form (the conic of the cover), so the resultant is a norm
//!    from the quadratic extension of g ([`resultant_with_quadric`]).
//!
//! When f and g involve only two variables, f = 0 is a set of points
//! over a number field L and the test is a norm: see [`binary`].
//!
//! A zero resultant (f and g share a component) or a resultant with every
//! factor repeated is "not proved" (`false`), never "not prime".

use super::decompose::Factorer;
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::poly::{Poly, PolyRing};

/// Whether the reduced basis over Q is proved prime as a double cover of a
/// plane curve (see the module documentation). `false` means "not proved".
pub fn certify_double_cover<Q: RationalField>(
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    factor: Factorer<'_, Q>,
) -> Result<bool> {
    let nonlinear: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| ring.degree(g).unwrap_or(0) > 1).collect();
    let [a, b] = nonlinear.as_slice() else {
        return Ok(false);
    };
    for (h, f) in [(*a, *b), (*b, *a)] {
        if let Some(proved) = try_cover(ring, basis, h, f, factor)? {
            return Ok(proved);
        }
    }
    Ok(false)
}

/// `h` = c·u² + r (see the module documentation): `(u, g = −r/c)`, else
/// `None`.
fn cover_of<Q: RationalField>(ring: &PolyRing<Q>, h: &Poly<Q::Elem>) -> Result<Option<(usize, Poly<Q::Elem>)>> {
    let k = ring.coeff();
    for u in 0..ring.nvars() {
        if ring.degree_in(h, u) != Some(2) {
            continue;
        }
        let mut c = None;
        let mut rest = Vec::new();
        let mut ok = true;
        for (m, coef) in h.terms() {
            let e = ring.exps(*m);
            match e[u] {
                0 => rest.push((e, coef.clone())),
                2 if e.iter().enumerate().all(|(i, &x)| i == u || x == 0) => c = Some(coef.clone()),
                _ => ok = false,
            }
        }
        let Some(c) = c.filter(|_| ok) else { continue };
        let minus_inv = k.neg(&k.inv(&c)?);
        let g = ring.from_terms(rest.into_iter().map(|(e, x)| (e, k.mul(&x, &minus_inv))).collect())?;
        return Ok(Some((u, g)));
    }
    Ok(None)
}

/// The variables occurring in `p`.
fn vars_of<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Vec<usize> {
    (0..ring.nvars()).filter(|&i| ring.degree_in(p, i).unwrap_or(0) > 0).collect()
}

/// Whether every term of `p` has total degree `d`.
fn homogeneous<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, d: u64) -> bool {
    p.terms().iter().all(|(m, _)| ring.exps(*m).iter().map(|&x| u64::from(x)).sum::<u64>() == d)
}

/// The coefficient of v^d in `p` is nonzero (the point e_v is not on p = 0).
fn pure_power<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize, d: u64) -> bool {
    p.terms().iter().any(|(m, _)| {
        let e = ring.exps(*m);
        u64::from(e[v]) == d && e.iter().enumerate().all(|(i, &x)| i == v || x == 0)
    })
}

/// Res_v(f, g) for g = c2·v² + c1·v + c0 with c2 a nonzero rational (the
/// caller checks v² occurs in g, homogeneous of degree 2): with f ≡ A·v + B
/// modulo g (division in v by a constant leading coefficient) and d =
/// deg_v f, Res_v(f, g) = c2^d·∏_{g(β)=0} f(β) = c2^(d−1)·(A²·c0 − A·B·c1 +
/// B²·c2) (the sign (−1)^(2d) is 1). Written here, in `poly`, rather than
/// through the Sylvester determinant of `matrix`, which this layer does not
/// reach.
fn resultant_with_quadric<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    g: &Poly<Q::Elem>,
    v: usize,
) -> Result<Poly<Q::Elem>> {
    let k = ring.coeff();
    let dense = |p: &Poly<Q::Elem>| {
        let d = ring.degree_in(p, v).unwrap_or(0) as usize;
        let mut c = vec![Poly::zero(); d + 1];
        for (e, ce) in ring.coefficients_in(p, v) {
            c[e as usize] = ce;
        }
        c
    };
    let gc = dense(g);
    let c2 = match gc.get(2).map(|c| c.terms()) {
        Some([(_, c)]) if ring.is_constant(&gc[2]) => c.clone(),
        _ => return Err(crate::error::Error::NotDivisible),
    };
    let inv = k.inv(&c2)?;
    let mut fc = dense(f);
    let d = fc.len() - 1;
    for e in (2..fc.len()).rev() {
        let t = ring.scale(&fc[e], &inv);
        fc[e] = Poly::zero();
        fc[e - 1] = ring.sub(&fc[e - 1], &ring.mul(&t, &gc[1]));
        fc[e - 2] = ring.sub(&fc[e - 2], &ring.mul(&t, &gc[0]));
    }
    let (a, b) = (fc.get(1).cloned().unwrap_or_else(Poly::zero), fc[0].clone());
    let sum = ring.add(
        &ring.sub(&ring.mul(&ring.mul(&a, &a), &gc[0]), &ring.mul(&ring.mul(&a, &b), &gc[1])),
        &ring.scale(&ring.mul(&b, &b), &c2),
    );
    Ok(ring.scale(&sum, &k.pow(&c2, d.saturating_sub(1) as u64)))
}

/// f an irreducible binary form in W = (v, z) (either order): A = Q[v,
/// z]/(f) has fraction field L(z), L = Q(α) with f(α, 1) = 0 and v = α·z,
/// so g = g(α, 1)·z², a square iff g(α, 1) is one in L, which it is not
/// when its norm ∏ g(αᵢ, 1) = Res_v(f, g)(z = 1) / lc_v(f)² is not a square
/// in Q (N(γ²) = N(γ)²). v is a variable of W whose square occurs in g (an
/// irreducible f of degree ≥ 2 has both pure powers).
fn binary<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>, g: &Poly<Q::Elem>, w: &[usize]) -> Result<bool> {
    let k = ring.coeff();
    let df = ring.degree(f).unwrap_or(0);
    let Some(&v) = w.iter().find(|&&v| pure_power(ring, g, v, 2) && pure_power(ring, f, v, df)) else {
        return Ok(false);
    };
    let res = resultant_with_quadric(ring, f, g, v)?;
    let at_one = res.terms().iter().fold(k.zero(), |acc, (_, c)| k.add(&acc, c));
    let lc = f
        .terms()
        .iter()
        .find(|(m, _)| u64::from(ring.exps(*m)[v]) == df)
        .map(|(_, c)| c.clone())
        .ok_or(crate::error::Error::NotDivisible)?;
    let norm = k.div(&at_one, &k.mul(&lc, &lc))?;
    Ok(!k.is_zero(&norm) && !super::decompose::rational_square(k, &norm))
}

/// The certificate for one choice of (h, f): `None` when the shape does not
/// fit, else whether it is proved.
fn try_cover<Q: RationalField>(
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
    h: &Poly<Q::Elem>,
    f: &Poly<Q::Elem>,
    factor: Factorer<'_, Q>,
) -> Result<Option<bool>> {
    let Some((u, g)) = cover_of(ring, h)? else {
        return Ok(None);
    };
    // u occurs in h alone.
    if basis.iter().any(|p| !std::ptr::eq(p, h) && ring.degree_in(p, u).unwrap_or(0) > 0) {
        return Ok(None);
    }
    let mut w = vars_of(ring, f);
    for v in vars_of(ring, &g) {
        if !w.contains(&v) {
            w.push(v);
        }
    }
    w.sort_unstable();
    let (df, dg) = (ring.degree(f).unwrap_or(0), ring.degree(&g).unwrap_or(0));
    if !(2..=3).contains(&w.len()) || dg != 2 || !homogeneous(ring, f, df) || !homogeneous(ring, &g, dg) {
        return Ok(None);
    }
    let fz = factor(ring, f)?;
    if !(fz.irreducible && fz.factors.len() == 1 && fz.factors[0].1 == 1) {
        return Ok(Some(false));
    }
    if w.len() == 2 {
        return binary(ring, f, &g, &w).map(Some);
    }
    for &v in &w {
        if !pure_power(ring, f, v, df) || !pure_power(ring, &g, v, dg) {
            continue;
        }
        let res = resultant_with_quadric(ring, f, &g, v)?;
        if res.is_zero() {
            return Ok(Some(false));
        }
        let rz = factor(ring, &res)?;
        if rz.irreducible && rz.factors.iter().any(|(p, e)| *e == 1 && !ring.is_constant(p)) {
            return Ok(Some(true));
        }
    }
    Ok(Some(false))
}
