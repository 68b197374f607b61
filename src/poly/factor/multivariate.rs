//! Factorisation of multivariate polynomials over Q into irreducibles.
//!
//! Method: the monomial factor is split off; the rest is proved
//! squarefree by squarefree images in each variable, or else decomposed
//! before any factor is lifted: over Z by Yun's algorithm with modular gcds
//! in one variable; in several, by Hensel lifting of the squarefree
//! decomposition of a univariate image and `i`-th roots
//! ([`squarefree_by_lifting`], modulo a word-size prime first, verified
//! exactly over Q, no multivariate gcd), falling back
//! to Yun's algorithm with multivariate gcds ([`super::squarefree`]) where
//! that does not apply. Then for each squarefree part `f`:
//!
//! 1. **Contents.** For each variable `v` of `f`, the content of `f` in
//!    `v` (a polynomial free of `v`) is split off and factored
//!    recursively; what remains is primitive in every variable, so each of
//!    its irreducible factors involves every variable of it.
//! 2. **One variable:** Zassenhaus ([`super::univariate`]).
//! 3. **Main variable and evaluation point.** A main variable `x`
//!    (preferring one whose leading coefficient `L` is a constant, then
//!    low degree) and integer values `a` for the other variables `y` with
//!    `L(a) != 0` and `f(x, a)` squarefree; of a few such points the one
//!    whose image has the fewest irreducible factors over Q is kept.
//! 4. **Hensel lifting** of the image factorisation in the ideal
//!    `I = (y − a)` by total degree, up to the total `y`-degree of the
//!    polynomial lifted: at degree `m` each coefficient `e_α(x)` of the
//!    error gives the Diophantine equation `δA·B₀ + δB·A₀ = e_α` with
//!    `deg δA < deg A₀`, `deg δB < deg B₀`, solved uniquely by the Bézout
//!    cofactors of the coprime images. Several factors are lifted along
//!    the chain `u₁ · (u₂ ⋯ u_r)`, `u₂ · (u₃ ⋯)`, … . A nonconstant leading
//!    coefficient `L` is imposed on every factor (the lifted polynomial is
//!    `L^(r−1) f`, each factor's leading coefficient is fixed to `L`), and
//!    primitive parts in `x` are taken afterwards.
//! 5. **Recombination** of subsets of the lifted factors in increasing
//!    size, each candidate tried by exact division, when the image splits
//!    further than `f`.
//!
//! **Irreducibility argument.** Let `f` be primitive in `x` and
//! squarefree, and `a` a point with `L(a) != 0` and `f(x, a)` squarefree.
//! Every irreducible factor `g` of `f` has positive degree in `x` (step 1)
//! and `deg_x g(x, a) = deg_x g`, so the factorisation of `f` maps to a
//! partition of the image's irreducible factors. By the uniqueness of
//! Hensel lifting (the image factors are pairwise coprime and their
//! leading coefficients are prescribed), the product of the lifted
//! factors of the part belonging to `g` is `g` times a factor free of `x`,
//! and it has total `y`-degree at most that of the lifted polynomial, so
//! the truncation loses nothing. Subsets are tried in increasing size,
//! disjoint from those already used: a dividing candidate of size `s`
//! cannot be a product of two irreducible factors, whose parts would both
//! be smaller and found first; and when fewer than `2s` image factors
//! remain, the cofactor is irreducible. An image with one irreducible
//! factor proves `f` irreducible directly.

use super::hensel::ZPoly;
use super::univariate::{factor_squarefree_z, from_integer, squarefree_mod_some_prime, to_integer};
use super::{squarefree, FactorBudget, Factorization, Meter};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::poly::dense;
use crate::poly::gcd::{content_in, primitive_part_in};
use crate::poly::mono::Mono;
use crate::poly::ring::{Poly, PolyRing};
use crate::rng::SplitMix64;
use std::collections::BTreeMap;

/// An evaluation point with the irreducible factors of its image, as
/// integer polynomials.
type PointImages<E, Z> = (Vec<E>, Vec<ZPoly<Z>>);

/// Squarefree parts with their multiplicities.
type Parts<E> = Vec<(Poly<E>, u32)>;

/// An evaluation point ranked by (squarefree degree of its image, zero
/// coordinates).
type RankedPoint<E> = ((usize, usize), Vec<E>);

/// The factorisation of `p` over Q into irreducibles, in the canonical
/// form of [`super`] (content with sign; factors primitive with positive
/// leading coefficient in the ring's order, sorted by multiplicity then
/// canonical text), with `irreducible: true`. The product is checked to
/// equal `p` ([`Error::FactorCheck`] otherwise); [`Error::DivisionByZero`]
/// for `p = 0`.
pub fn factor<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Result<Factorization<Q::Elem>> {
    factor_with(ring, p, &FactorBudget::default())
}

/// [`factor`] within a [`FactorBudget`]: [`Error::BudgetExceeded`] when a
/// limit is reached.
pub fn factor_with<Q: RationalField>(
    ring: &PolyRing<Q>,
    p: &Poly<Q::Elem>,
    budget: &FactorBudget,
) -> Result<Factorization<Q::Elem>> {
    if p.is_zero() {
        return Err(Error::DivisionByZero);
    }
    let mut meter = Meter::new(*budget);
    meter.degree(ring.degree(p).unwrap_or(0))?;
    meter.terms(p.nterms())?;
    let parts = squarefree_parts(ring, p, &meter)?;
    meter.time()?;
    let mut factors = Vec::new();
    for (f, e) in &parts {
        for g in irreducible_factors(ring, f, &mut meter)? {
            factors.push((g, *e));
        }
    }
    factors.sort_by_cached_key(|(f, e)| (*e, ring.fmt_elem(f)));
    let mut out = Factorization { content: ring.coeff().one(), factors, irreducible: true };
    let prod = out.expand(ring);
    out.content = ring.coeff().div(&ring.leading_coeff(p), &ring.leading_coeff(&prod))?;
    if ring.scale(&prod, &out.content) != *p {
        return Err(Error::FactorCheck { poly: ring.fmt_elem(p) });
    }
    Ok(out)
}

/// Squarefree, pairwise coprime, primitive parts `(fᵢ, eᵢ)` of `p` with
/// `p = c · Π fᵢ^eᵢ`: the monomial factor first (each variable with its
/// least exponent), then the rest. When the rest has, for every variable
/// `v` in it, an image `rest(v, a)` of full degree that is squarefree, it
/// is squarefree (a repeated factor involves some variable `v` and would
/// stay repeated in that image), and Yun's algorithm ([`squarefree`],
/// which needs multivariate gcds) is skipped.
fn squarefree_parts<Q: RationalField>(
    ring: &PolyRing<Q>,
    p: &Poly<Q::Elem>,
    meter: &Meter,
) -> Result<Vec<(Poly<Q::Elem>, u32)>> {
    let lay = ring.layout();
    let n = ring.nvars();
    let least: Vec<u32> = (0..n).map(|i| p.terms().iter().map(|(m, _)| lay.exp(*m, i)).min().unwrap_or(0)).collect();
    let mono = ring.mono(&least)?;
    let rest = ring.primitive_part(
        &ring.from_packed(p.terms().iter().map(|(m, c)| (lay.quotient(*m, mono), c.clone())).collect()),
    );
    let mut parts: Vec<(Poly<Q::Elem>, u32)> =
        (0..n).filter(|&i| least[i] > 0).map(|i| (ring.gen(i), least[i])).collect();
    if ring.is_constant(&rest) {
        return Ok(parts);
    }
    let k = ring.coeff();
    let mut rng = SplitMix64::new(0x5f5f);
    // The images are taken modulo a word-size prime: an image mod p of
    // full degree that is squarefree mod p proves the image over Q (and so
    // `rest`'s leading coefficient at the point) nonzero and squarefree.
    let zp_ = crate::poly::zp::Zp::new(IMAGE_PRIME);
    let rest_p = super::modlift::terms_mod(ring, &zp_, &rest);
    let degs: Vec<u32> = (0..n).map(|i| ring.degree_in(&rest, i).unwrap_or(0)).collect();
    let proved = (0..n).filter(|&v| degs[v] > 0).all(|v| {
        (0..4u64).any(|attempt| {
            let r = 2 + attempt as i64;
            let point: Vec<Q::Elem> =
                (0..n).map(|_| k.from_i64((rng.next_u64() % (2 * r as u64 + 1)) as i64 - r)).collect();
            if let Some(rp) = &rest_p {
                let pt: Option<Vec<u64>> = point.iter().map(|a| super::modlift::elem_mod(k, &zp_, a)).collect();
                if let Some(pt) = pt {
                    let img = super::modlift::image_mod(&ring.layout(), &zp_, rp, v, &pt, &degs);
                    return img.len() == degs[v] as usize + 1
                        && crate::poly::zp::gcd(&zp_, &img, &crate::poly::zp::derivative(&zp_, &img)).len() == 1;
                }
            }
            if ring.eval(&lc_in(ring, &rest, v), &point).map_or(true, |c| k.is_zero(&c)) {
                return false;
            }
            let img = image(ring, &rest, v, &point);
            let z: ZPoly<Q::Int> = dense::integer_form(k, &img).iter().map(|c| to_integer(k, c)).collect();
            squarefree_mod_some_prime(&z)
        })
    });
    let vars: Vec<usize> = (0..n).filter(|&v| ring.degree_in(&rest, v).unwrap_or(0) > 0).collect();
    if proved {
        parts.push((rest, 1));
    } else if vars.len() == 1 {
        // One variable: Yun over Z with modular gcds.
        let v = vars[0];
        for (a, e) in super::zgcd::yun_z(&dense_z(ring, &rest, v)?) {
            parts.push((ring.primitive_part(&from_dense_z(ring, &a, v)?), e));
        }
    } else {
        match squarefree_by_lifting(ring, &rest, meter)? {
            Some(ps) => parts.extend(ps),
            None => parts.extend(squarefree(ring, &rest)?.factors),
        }
    }
    Ok(parts)
}

/// The squarefree decomposition of `f` (primitive, nonconstant, in two or
/// more variables) by Hensel lifting, or `None` when this method does not
/// apply or does not verify (the caller then runs Yun's algorithm with
/// multivariate gcds).
///
/// Method: a main variable `x` in which `g = f / content_x(f)` has a
/// constant leading coefficient; the content is decomposed recursively.
/// At a few points `a` of the other variables the image `g(x, a)` (of full
/// degree, the leading coefficient being constant) is decomposed by Yun's
/// algorithm over Z, `g(x, a) = c Π aᵢ(x)^i`; the point whose image has
/// the largest squarefree part is kept. The coprime factorisation
/// `g(x, a) = c Π (aᵢ^i)` is lifted in `I = (y − a)` as in step 4 of the
/// module documentation (all leading coefficients constant), giving
/// `g = c Π Gᵢ` with `Gᵢ` monic in `x`, and `Hᵢ` is the `i`-th root of `Gᵢ`
/// ([`root_in`]). The lifting runs first modulo a word-size prime
/// ([`super::modlift`]: no big rationals in the inner loops), its
/// candidates read back as symmetric residues; when they fail the
/// verification below (coefficients too large for the prime), over Q.
///
/// **Verification** (so a bad point only costs time): `Π Hᵢ^i` is checked
/// to equal `g` up to a constant; the images `Hᵢ(x, a)` are squarefree and
/// pairwise coprime. Each `Hᵢ` is monic in `x` and free of factors without
/// `x` (it divides `g`, primitive in `x`), so every factor of `Hᵢ` keeps its
/// degree in the image: a repeated factor of `Hᵢ`, or a common factor of
/// `Hᵢ` and `Hⱼ`, would survive in the images. So the `Hᵢ` are squarefree
/// and pairwise coprime, coprime to the content (free of `x`), and
/// `f = c · content · Π Hᵢ^i` is the squarefree decomposition.
fn squarefree_by_lifting<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    meter: &Meter,
) -> Result<Option<Parts<Q::Elem>>> {
    let k = ring.coeff();
    let n = ring.nvars();
    let mut vars: Vec<usize> = (0..n).filter(|&v| ring.degree_in(f, v).unwrap_or(0) > 0).collect();
    vars.sort_by_key(|&v| (ring.degree_in(f, v), lc_in(ring, f, v).nterms()));
    // A main variable with a constant leading coefficient after the
    // content is split off (the content divides the leading coefficient).
    // No gcd is needed: when `c = pp(lc_v f)` divides `f`, it divides the
    // content, which divides `lc_v f`, so `c` is the content.
    let mut choice = None;
    for &v in &vars {
        let lc = lc_in(ring, f, v);
        if ring.is_constant(&lc) {
            choice = Some((v, ring.one(), f.clone()));
            break;
        }
        let c = ring.primitive_part(&lc);
        if let Some(q) = ring.exact_div(f, &c) {
            choice = Some((v, c, ring.primitive_part(&q)));
            break;
        }
    }
    let Some((x, content, g)) = choice else { return Ok(None) };
    let mut out = if ring.is_constant(&content) { Vec::new() } else { squarefree_parts(ring, &content, meter)? };
    let others: Vec<usize> = (0..n).filter(|&v| v != x && ring.degree_in(&g, v).unwrap_or(0) > 0).collect();
    if others.is_empty() {
        for (a, e) in super::zgcd::yun_z(&dense_z(ring, &g, x)?) {
            out.push((ring.primitive_part(&from_dense_z(ring, &a, x)?), e));
        }
        return Ok(Some(out));
    }
    // Points: zero coordinates keep the shifted polynomial sparse.
    let mut rng = SplitMix64::new(0x59f1_0b5e);
    // Ranked by the squarefree part's degree, then by zero coordinates.
    // The images for ranking are taken modulo the prime of
    // [`squarefree_degree_mod_p`] when their degree does not drop there
    // (the same score as the integer image's), over Q otherwise.
    let zp_ = crate::poly::zp::Zp::new(IMAGE_PRIME);
    let g_p = super::modlift::terms_mod(ring, &zp_, &g);
    let degs: Vec<u32> = (0..n).map(|i| ring.degree_in(&g, i).unwrap_or(0)).collect();
    let mut best: Option<RankedPoint<Q::Elem>> = None;
    for attempt in 0..8u64 {
        meter.time()?;
        let point: Vec<Q::Elem> = (0..n)
            .map(|i| {
                let r = rng.next_u64();
                if !others.contains(&i) || (attempt < 6 && r.is_multiple_of(2)) {
                    k.zero()
                } else {
                    let m = (r >> 1) % 3 + 1;
                    k.from_i64(if r & 8 == 0 { m as i64 } else { -(m as i64) })
                }
            })
            .collect();
        let pt: Option<Vec<u64>> = point.iter().map(|a| super::modlift::elem_mod(k, &zp_, a)).collect();
        let img_p = match (&g_p, pt) {
            (Some(gp), Some(pt)) => Some(super::modlift::image_mod(&ring.layout(), &zp_, gp, x, &pt, &degs)),
            _ => None,
        };
        let sq = match img_p {
            Some(a) if a.len() == degs[x] as usize + 1 => {
                let gd = crate::poly::zp::gcd(&zp_, &a, &crate::poly::zp::derivative(&zp_, &a));
                degs[x] as usize - (gd.len() - 1)
            }
            _ => {
                let img = image(ring, &g, x, &point);
                let z: ZPoly<Q::Int> = dense::integer_form(k, &img).iter().map(|c| to_integer(k, c)).collect();
                squarefree_degree_mod_p(&z)
            }
        };
        let score = (sq, others.iter().filter(|&&i| k.is_zero(&point[i])).count());
        if best.as_ref().is_none_or(|b| score > b.0) {
            best = Some((score, point));
        }
    }
    let (_, point) = best.expect("eight attempts");
    let img = image(ring, &g, x, &point);
    let z: ZPoly<Q::Int> = dense::integer_form(k, &img).iter().map(|c| to_integer(k, c)).collect();
    let parts = super::zgcd::yun_z(&z);
    if parts.iter().all(|(_, e)| *e == 1) {
        // A squarefree image of full degree: g is squarefree.
        out.push((g, 1));
        return Ok(Some(out));
    }
    let exps: Vec<u32> = parts.iter().map(|(_, e)| *e).collect();
    let roots = if parts.len() == 1 {
        roots_checked(ring, &g, x, &point, std::slice::from_ref(&g), &exps)
    } else {
        let imgs: Vec<Vec<Q::Elem>> = parts
            .iter()
            .map(|(a, e)| {
                let a: Vec<Q::Elem> = dense::monic(k, &a.iter().map(|c| from_integer(k, c)).collect::<Vec<_>>());
                (1..*e).fold(a.clone(), |acc, _| dense::mul(k, &acc, &a))
            })
            .collect();
        // First modulo a word-size prime (candidates, checked exactly);
        // over Q when the candidates do not check.
        let zp_ = crate::poly::zp::Zp::new(crate::poly::zp::primes_below(1 << 62).next().expect("a prime"));
        let fast = super::modlift::lift_coprime_mod(ring, &zp_, &g, x, &others, &point, &imgs)
            .and_then(|l| roots_checked(ring, &g, x, &point, &l, &exps));
        match fast {
            Some(r) => Some(r),
            None => match lift_coprime(ring, &g, x, &others, &point, &imgs, meter)? {
                Some(l) => roots_checked(ring, &g, x, &point, &l, &exps),
                None => None,
            },
        }
    };
    let Some(roots) = roots else { return Ok(None) };
    out.extend(roots.into_iter().filter(|(h, _)| !ring.is_constant(h)));
    Ok(Some(out))
}

/// The roots `Hᵢ` of the lifted factors `Gᵢ = Hᵢ^eᵢ` (primitive), when
/// they pass the verification of [`squarefree_by_lifting`]: `Π Hᵢ^eᵢ`
/// equals `g` up to a constant, and the images `Hᵢ(x, a)` are squarefree
/// and pairwise coprime; `None` otherwise.
fn roots_checked<Q: RationalField>(
    ring: &PolyRing<Q>,
    g: &Poly<Q::Elem>,
    x: usize,
    point: &[Q::Elem],
    lifted: &[Poly<Q::Elem>],
    exps: &[u32],
) -> Option<Parts<Q::Elem>> {
    let k = ring.coeff();
    let mut roots = Vec::with_capacity(exps.len());
    for (gi, e) in lifted.iter().zip(exps) {
        let h = root_in(ring, gi, *e, x)?;
        roots.push((ring.primitive_part(&h), *e));
    }
    let prod = roots.iter().fold(ring.one(), |acc, (h, e)| ring.mul(&acc, &ring.pow(h, *e as u64)));
    if ring.primitive_part(&prod) != *g {
        return None;
    }
    let imgs: Vec<Vec<Q::Elem>> = roots.iter().map(|(h, _)| image(ring, h, x, point)).collect();
    for (i, a) in imgs.iter().enumerate() {
        if dense::gcd(k, a, &dense::derivative(k, a)).len() != 1 {
            return None;
        }
        if imgs[i + 1..].iter().any(|b| dense::gcd(k, a, b).len() != 1) {
            return None;
        }
    }
    Some(roots)
}

/// The prime of the images taken modulo a prime in [`squarefree_parts`]
/// and [`squarefree_by_lifting`]: the first prime below 2^31, as in
/// [`squarefree_degree_mod_p`].
const IMAGE_PRIME: u64 = 2_147_483_647;

/// A lower bound for the degree of the squarefree part of the primitive
/// integer polynomial `z` (degree ≥ 1): `deg z − deg gcd(z, z')` modulo a
/// word-size prime not dividing the leading coefficient (the modular gcd
/// has at least the true gcd's degree). Used only to rank evaluation
/// points: the point with the largest squarefree part is the one kept.
fn squarefree_degree_mod_p<Z: crate::field::BigInteger>(z: &[Z]) -> usize {
    let n = z.len() - 1;
    for p in crate::poly::zp::primes_below(1 << 31).take(8) {
        let zp_ = crate::poly::zp::Zp::new(p);
        let fz = super::hensel::to_zp(&zp_, z);
        if fz.len() == z.len() {
            let g = crate::poly::zp::gcd(&zp_, &fz, &crate::poly::zp::derivative(&zp_, &fz));
            return n - (g.len() - 1);
        }
    }
    0
}

/// Lift the factorisation `g(x, a) = c Π imgs` (the `imgs` monic and
/// pairwise coprime, `g` with a constant leading coefficient in `x`) to
/// `g = c Π Gᵢ` with `Gᵢ` monic in `x` and `Gᵢ(x, a) = imgsᵢ`, as in step 4
/// of the module documentation; `None` when a lifted factor does not
/// come out as a polynomial of the right degree (the product is checked by
/// the caller).
fn lift_coprime<Q: RationalField>(
    ring: &PolyRing<Q>,
    g: &Poly<Q::Elem>,
    x: usize,
    others: &[usize],
    point: &[Q::Elem],
    imgs: &[Vec<Q::Elem>],
    meter: &Meter,
) -> Result<Option<Vec<Poly<Q::Elem>>>> {
    let k = ring.coeff();
    let shifted = shift_vars(ring, g, others, point, false)?;
    let c = ring.as_constant(&lc_in(ring, &shifted, x)).ok_or(Error::NotDivisible)?;
    let big_f = ring.scale(&shifted, &k.inv(&c)?);
    let lay = ring.layout();
    let d = big_f.terms().iter().map(|(m, _)| lay.degree(lay.with_exp(*m, x, 0))).max().unwrap_or(0) as usize;
    let one = to_ser(ring, &ring.one(), x, d);
    let mut lifted: Vec<Ser<Q::Elem>> = Vec::with_capacity(imgs.len());
    let mut cur = to_ser(ring, &big_f, x, d);
    for i in 0..imgs.len() - 1 {
        let b0 = imgs[i + 1..].iter().fold(vec![k.one()], |acc, u| dense::mul(k, &acc, u));
        let [a, b] = lift_two(k, &cur, &imgs[i], &b0, &one, &one, d, meter)?;
        lifted.push(a);
        cur = b;
    }
    lifted.push(cur);
    let mut out = Vec::with_capacity(imgs.len());
    for (s, img) in lifted.iter().zip(imgs) {
        let h = shift_vars(ring, &from_ser(ring, s, x), others, point, true)?;
        if ring.degree_in(&h, x) != Some(img.len() as u32 - 1) {
            return Ok(None);
        }
        out.push(h);
    }
    Ok(Some(out))
}

/// The `e`-th root of `g` when `g` has a constant leading coefficient in
/// `x`, or `None` when no polynomial root of the right degree comes out.
/// With `t = 1/x`, `g = x^n P(t)`, `P = 1 + p₁ t + …` after scaling, and the
/// root `x^m A(t)`, `A = 1 + a₁ t + …`, `m = n/e`: from `A P' = e A' P`
/// (J. C. P. Miller's recurrence for powers of a power series),
/// `aₖ = 1/(e k) Σ_{j<k} ((k − j) − e j) aⱼ p_{k−j}`. The root is not
/// checked here (the caller checks the product).
fn root_in<Q: RationalField>(ring: &PolyRing<Q>, g: &Poly<Q::Elem>, e: u32, x: usize) -> Option<Poly<Q::Elem>> {
    let k = ring.coeff();
    let n = ring.degree_in(g, x)?;
    if e == 1 {
        return Some(g.clone());
    }
    if n % e != 0 {
        return None;
    }
    let m = (n / e) as usize;
    let mut p = vec![Poly::zero(); n as usize + 1];
    for (ex, c) in ring.coefficients_in(g, x) {
        p[(n - ex) as usize] = c;
    }
    let p0 = ring.as_constant(&p[0])?;
    let inv = k.inv(&p0).ok()?;
    let p: Vec<Poly<Q::Elem>> = p.iter().map(|c| ring.scale(c, &inv)).collect();
    let ei = e as i64;
    let mut a: Vec<Poly<Q::Elem>> = vec![ring.one()];
    for kk in 1..=m {
        let mut acc = Poly::zero();
        for (j, aj) in a.iter().enumerate() {
            let w = (kk - j) as i64 - ei * j as i64;
            if w != 0 && !p[kk - j].is_zero() {
                acc = ring.add(&acc, &ring.scale(&ring.mul(aj, &p[kk - j]), &k.from_i64(w)));
            }
        }
        a.push(ring.scale(&acc, &k.inv(&k.from_i64(ei * kk as i64)).ok()?));
    }
    let xg = ring.gen(x);
    Some(
        a.iter()
            .enumerate()
            .fold(Poly::zero(), |acc, (j, aj)| ring.add(&acc, &ring.mul(aj, &ring.pow(&xg, (m - j) as u64)))),
    )
}

/// The coefficient of the highest power of variable `x` in `f`.
/// Only the terms of the top degree in `x` are read (the ring's order is
/// compatible with dividing every term by the same power of `x`).
fn lc_in<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>, x: usize) -> Poly<Q::Elem> {
    let lay = ring.layout();
    let Some(top) = f.terms().iter().map(|(m, _)| lay.exp(*m, x)).max() else { return Poly::zero() };
    ring.from_packed(
        f.terms()
            .iter()
            .filter(|(m, _)| lay.exp(*m, x) == top)
            .map(|(m, c)| (lay.with_exp(*m, x, 0), c.clone()))
            .collect(),
    )
}

/// The irreducible factors (primitive, positive leading coefficient) of a
/// primitive squarefree `f`.
fn irreducible_factors<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    meter: &mut Meter,
) -> Result<Vec<Poly<Q::Elem>>> {
    meter.time()?;
    let occurring: Vec<usize> = (0..ring.nvars()).filter(|&i| ring.degree_in(f, i).unwrap_or(0) > 0).collect();
    match occurring.len() {
        0 => return Ok(Vec::new()),
        1 => return univariate_in(ring, f, occurring[0], meter),
        _ => {}
    }
    for &v in &occurring {
        if content_is_trivial(ring, f, v) {
            continue;
        }
        let c = content_in(ring, f, v);
        if !ring.is_constant(&c) {
            let rest = ring.exact_div(f, &c).ok_or(Error::NotDivisible)?;
            let mut out = irreducible_factors(ring, &ring.primitive_part(&c), meter)?;
            out.extend(irreducible_factors(ring, &ring.primitive_part(&rest), meter)?);
            return Ok(out);
        }
    }
    let x = *occurring
        .iter()
        .min_by_key(|&&v| {
            let lc = lc_in(ring, f, v);
            (!ring.is_constant(&lc), ring.degree_in(f, v), lc.nterms())
        })
        .expect("two or more variables");
    let others: Vec<usize> = occurring.iter().copied().filter(|&v| v != x).collect();
    lift_and_recombine(ring, f, x, &others, meter)
}

/// A cheap proof that the content of `f` in `v` is a constant (`false`
/// proves nothing). The content `c` divides every coefficient `c_k` of
/// `f` in `v`. It is free of a variable `u` if some `c_k` is free of `u`,
/// or if at a point `b` of the remaining variables where some
/// `lc_u(c_k)(b) != 0` (so `lc_u(c)(b) != 0`, a divisor of it, and
/// `deg_u c(u, b) = deg_u c`) the images `c_k(u, b)` have a constant gcd.
/// Free of every variable means constant.
fn content_is_trivial<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>, v: usize) -> bool {
    let k = ring.coeff();
    let coeffs: Vec<Poly<Q::Elem>> = ring.coefficients_in(f, v).into_iter().map(|(_, c)| c).collect();
    if coeffs.iter().any(|c| ring.is_constant(c)) {
        return true;
    }
    let mut rng = SplitMix64::new(0xc0de ^ v as u64);
    (0..ring.nvars()).filter(|&u| u != v).all(|u| {
        if coeffs.iter().any(|c| ring.degree_in(c, u).unwrap_or(0) == 0) {
            return true;
        }
        (0..3u64).any(|attempt| {
            let r = 3 + attempt;
            let point: Vec<Q::Elem> =
                (0..ring.nvars()).map(|_| k.from_i64((rng.next_u64() % (2 * r + 1)) as i64 - r as i64)).collect();
            let imgs: Vec<Vec<Q::Elem>> = coeffs.iter().map(|c| image(ring, c, u, &point)).collect();
            let full = coeffs.iter().zip(&imgs).any(|(c, g)| g.len() == ring.degree_in(c, u).unwrap_or(0) as usize + 1);
            full && imgs.iter().fold(Vec::new(), |g, h| dense::gcd(k, &g, h)).len() == 1
        })
    })
}

/// A polynomial in one variable `v` of the ring: Zassenhaus.
fn univariate_in<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    v: usize,
    meter: &mut Meter,
) -> Result<Vec<Poly<Q::Elem>>> {
    let z = dense_z(ring, f, v)?;
    factor_squarefree_z(&z, meter)?.iter().map(|g| Ok(ring.primitive_part(&from_dense_z(ring, g, v)?))).collect()
}

/// The primitive integer form of a polynomial in the one variable `v`, as
/// a dense integer polynomial.
fn dense_z<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>, v: usize) -> Result<ZPoly<Q::Int>> {
    let k = ring.coeff();
    let deg = ring.degree_in(f, v).unwrap_or(0) as usize;
    let mut dense_f = vec![k.zero(); deg + 1];
    for (e, c) in ring.coefficients_in(f, v) {
        dense_f[e as usize] = ring.as_constant(&c).ok_or(Error::NotDivisible)?;
    }
    Ok(dense::integer_form(k, &dense_f).iter().map(|c| to_integer(k, c)).collect())
}

/// The integer polynomial `g` in variable `v` as a polynomial of the ring.
fn from_dense_z<Q: RationalField>(ring: &PolyRing<Q>, g: &[Q::Int], v: usize) -> Result<Poly<Q::Elem>> {
    let k = ring.coeff();
    let terms = g
        .iter()
        .enumerate()
        .map(|(e, c)| {
            let mut ex = vec![0u32; ring.nvars()];
            ex[v] = e as u32;
            (ex, from_integer(k, c))
        })
        .collect();
    ring.from_terms(terms)
}

/// The image `f(x, a)` as a dense polynomial in `x` (`point[x]` unused).
fn image<Q: RationalField>(ring: &PolyRing<Q>, f: &Poly<Q::Elem>, x: usize, point: &[Q::Elem]) -> Vec<Q::Elem> {
    let k = ring.coeff();
    let mut out = vec![k.zero(); ring.degree_in(f, x).unwrap_or(0) as usize + 1];
    // Powers of each coordinate up to its degree in f.
    let pows: Vec<Vec<Q::Elem>> = point
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let d = if i == x { 0 } else { ring.degree_in(f, i).unwrap_or(0) as usize };
            std::iter::successors(Some(k.one()), |p| Some(k.mul(p, a))).take(d + 1).collect()
        })
        .collect();
    'terms: for (m, c) in f.terms() {
        let mut t = c.clone();
        for (i, pw) in pows.iter().enumerate() {
            let e = ring.exp(*m, i) as usize;
            if i != x && e > 0 {
                if k.is_zero(&pw[1]) {
                    continue 'terms;
                }
                t = k.mul(&t, &pw[e]);
            }
        }
        k.add_assign(&mut out[ring.exp(*m, x) as usize], &t);
    }
    dense::trim(k, &mut out);
    out
}

/// A truncated power series in the shifted variables `y` with coefficients
/// dense polynomials in `x`: `comps[m]` maps each `y`-monomial of total
/// degree `m` (its `x`-exponent zero) to its coefficient.
type Ser<E> = Vec<BTreeMap<Mono, Vec<E>>>;

/// The series of a polynomial, truncated above total `y`-degree `d`.
fn to_ser<Q: RationalField>(ring: &PolyRing<Q>, g: &Poly<Q::Elem>, x: usize, d: usize) -> Ser<Q::Elem> {
    let k = ring.coeff();
    let lay = ring.layout();
    let mut out: Ser<Q::Elem> = vec![BTreeMap::new(); d + 1];
    for (m, c) in g.terms() {
        let e = lay.exp(*m, x) as usize;
        let my = lay.with_exp(*m, x, 0);
        let deg = lay.degree(my) as usize;
        if deg <= d {
            let v = out[deg].entry(my).or_default();
            if v.len() <= e {
                v.resize(e + 1, k.zero());
            }
            k.add_assign(&mut v[e], c);
        }
    }
    for comp in &mut out {
        for v in comp.values_mut() {
            dense::trim(k, v);
        }
        comp.retain(|_, v| !v.is_empty());
    }
    out
}

/// The polynomial of a series.
fn from_ser<Q: RationalField>(ring: &PolyRing<Q>, s: &Ser<Q::Elem>, x: usize) -> Poly<Q::Elem> {
    let lay = ring.layout();
    let mut terms = Vec::new();
    for comp in s {
        for (my, v) in comp {
            for (e, c) in v.iter().enumerate() {
                terms.push((lay.with_exp(*my, x, e as u32), c.clone()));
            }
        }
    }
    ring.from_packed(terms)
}

/// `acc[key] += a · b` for dense `a`, `b`.
fn add_prod<Q: RationalField>(
    k: &Q,
    acc: &mut BTreeMap<Mono, Vec<Q::Elem>>,
    key: Mono,
    a: &[Q::Elem],
    b: &[Q::Elem],
    sign: bool,
) {
    let p = dense::mul(k, a, b);
    let v = acc.entry(key).or_default();
    *v = if sign { dense::add(k, v, &p) } else { dense::sub(k, v, &p) };
}

/// The product of two series, truncated above degree `d`.
fn mul_ser<Q: RationalField>(k: &Q, a: &Ser<Q::Elem>, b: &Ser<Q::Elem>, d: usize) -> Ser<Q::Elem> {
    let mut out: Ser<Q::Elem> = vec![BTreeMap::new(); d + 1];
    for (i, ca) in a.iter().enumerate() {
        for (j, cb) in b.iter().enumerate().take(d + 1 - i) {
            for (ma, va) in ca {
                for (mb, vb) in cb {
                    add_prod(k, &mut out[i + j], Mono(ma.0 + mb.0), va, vb, true);
                }
            }
        }
    }
    for comp in &mut out {
        comp.retain(|_, v| !v.is_empty());
    }
    out
}

/// Lift `F ≡ A₀ B₀ (mod I)` to `F ≡ A B (mod I^(d+1))` with the leading
/// coefficients in `x` of `A` and `B` prescribed as the series `la`, `lb`
/// (constant in `x`; their degree-0 parts are those of `A₀`, `B₀`).
#[allow(clippy::too_many_arguments)]
fn lift_two<Q: RationalField>(
    k: &Q,
    f: &Ser<Q::Elem>,
    a0: &[Q::Elem],
    b0: &[Q::Elem],
    la: &Ser<Q::Elem>,
    lb: &Ser<Q::Elem>,
    d: usize,
    meter: &Meter,
) -> Result<[Ser<Q::Elem>; 2]> {
    let (one, s, t) = dense::ext_gcd(k, a0, b0);
    if one.len() != 1 {
        return Err(Error::NotDivisible);
    }
    let (da, db) = (a0.len() - 1, b0.len() - 1);
    let key0 = Mono(0);
    let mut a: Ser<Q::Elem> = vec![BTreeMap::new(); d + 1];
    let mut b: Ser<Q::Elem> = vec![BTreeMap::new(); d + 1];
    a[0].insert(key0, a0.to_vec());
    b[0].insert(key0, b0.to_vec());
    let xpow = |c: &[Q::Elem], n: usize| {
        let mut v = vec![k.zero(); n];
        v.extend_from_slice(c);
        v
    };
    for m in 1..=d {
        meter.time()?;
        let mut e = f[m].clone();
        for (my, c) in la.get(m).into_iter().flatten() {
            a[m].insert(*my, xpow(c, da));
        }
        for (my, c) in lb.get(m).into_iter().flatten() {
            b[m].insert(*my, xpow(c, db));
        }
        for j in 0..=m {
            for (ma, va) in &a[j] {
                for (mb, vb) in &b[m - j] {
                    add_prod(k, &mut e, Mono(ma.0 + mb.0), va, vb, false);
                }
            }
        }
        for (my, ev) in e {
            if ev.is_empty() {
                continue;
            }
            let da_ = dense::rem(k, &dense::mul(k, &ev, &t), a0)?;
            let db_ = dense::rem(k, &dense::mul(k, &ev, &s), b0)?;
            let va = a[m].entry(my).or_default();
            *va = dense::add(k, va, &da_);
            let vb = b[m].entry(my).or_default();
            *vb = dense::add(k, vb, &db_);
        }
        a[m].retain(|_, v| !v.is_empty());
        b[m].retain(|_, v| !v.is_empty());
    }
    Ok([a, b])
}

/// Steps 3–5 of the module documentation for `f` primitive in every
/// variable, squarefree, in two or more variables.
fn lift_and_recombine<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    x: usize,
    others: &[usize],
    meter: &mut Meter,
) -> Result<Vec<Poly<Q::Elem>>> {
    let k = ring.coeff();
    let n = ring.nvars();
    let lc = lc_in(ring, f, x);
    // Evaluation point: a few good ones, keep the fewest image factors.
    let mut rng = SplitMix64::new(0x5eed_f00d);
    let mut best: Option<PointImages<Q::Elem, Q::Int>> = None;
    let mut good = 0;
    for attempt in 0..2000u64 {
        meter.time()?;
        let r = 1 + attempt / 16;
        let point: Vec<Q::Elem> = (0..n)
            .map(|i| {
                if others.contains(&i) {
                    k.from_i64((rng.next_u64() % (2 * r + 1)) as i64 - r as i64)
                } else {
                    k.zero()
                }
            })
            .collect();
        if k.is_zero(&ring.eval(&lc, &point)?) {
            continue;
        }
        let img = image(ring, f, x, &point);
        if dense::gcd(k, &img, &dense::derivative(k, &img)).len() != 1 {
            continue;
        }
        let z: ZPoly<Q::Int> = dense::integer_form(k, &img).iter().map(|c| to_integer(k, c)).collect();
        let fs = factor_squarefree_z(&z, meter)?;
        if fs.len() == 1 {
            return Ok(vec![f.clone()]);
        }
        if best.as_ref().is_none_or(|b| fs.len() < b.1.len()) {
            best = Some((point, fs));
        }
        good += 1;
        if good >= 3 {
            break;
        }
    }
    let (point, fs) = best.ok_or(Error::Unsupported { what: "no good evaluation point found".into() })?;
    lift_at(ring, f, x, others, &point, &fs, meter)
}

/// Steps 4–5 of the module documentation at a good evaluation `point`
/// whose image factors (primitive integer polynomials in `x`) are `fs`.
fn lift_at<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    x: usize,
    others: &[usize],
    point: &[Q::Elem],
    fs: &[ZPoly<Q::Int>],
    meter: &mut Meter,
) -> Result<Vec<Poly<Q::Elem>>> {
    let k = ring.coeff();
    let lc = lc_in(ring, f, x);
    let r = fs.len();
    // Shift y -> y + a.
    let g = shift_vars(ring, f, others, point, false)?;
    let l = lc_in(ring, &g, x);
    let l_const = ring.is_constant(&l);
    let imgs_monic: Vec<Vec<Q::Elem>> =
        fs.iter().map(|u| dense::monic(k, &u.iter().map(|c| from_integer(k, c)).collect::<Vec<_>>())).collect();
    // The polynomial lifted, its images and prescribed leading coefficients.
    let (big_f, imgs, lcs) = if l_const {
        let c = ring.as_constant(&l).expect("constant");
        let inv = k.inv(&c)?;
        (ring.scale(&g, &inv), imgs_monic, vec![ring.one(); r])
    } else {
        let l0 = ring.eval(&lc, point)?;
        let big = ring.try_mul(&ring.try_pow(&l, r as u64 - 1)?, &g)?;
        let imgs: Vec<Vec<Q::Elem>> = imgs_monic.iter().map(|u| dense::scale(k, u, &l0)).collect();
        (big, imgs, vec![l.clone(); r])
    };
    meter.terms(big_f.nterms())?;
    let d = big_f.terms().iter().map(|(m, _)| ring.layout().degree(ring.layout().with_exp(*m, x, 0))).max().unwrap_or(0)
        as usize;
    // Lift along the chain u1 · (u2 ⋯ ur), u2 · (u3 ⋯), ….
    let mut lifted: Vec<Ser<Q::Elem>> = Vec::with_capacity(r);
    let mut cur = to_ser(ring, &big_f, x, d);
    for i in 0..r - 1 {
        let a0 = &imgs[i];
        let b0 = imgs[i + 1..].iter().fold(vec![k.one()], |acc, u| dense::mul(k, &acc, u));
        let la = to_ser(ring, &lcs[i], x, d);
        let lb_poly = lcs[i + 1..].iter().fold(ring.one(), |acc, c| ring.mul(&acc, c));
        let lb = to_ser(ring, &lb_poly, x, d);
        let [a, b] = lift_two(k, &cur, a0, &b0, &la, &lb, d, meter)?;
        lifted.push(a);
        cur = b;
    }
    lifted.push(cur);
    // Recombination, in the shifted coordinates.
    let mut rest: Vec<Ser<Q::Elem>> = lifted;
    let mut cofactor = ring.primitive_part(&g);
    let mut found: Vec<Poly<Q::Elem>> = Vec::new();
    let mut s = 1;
    while 2 * s <= rest.len() {
        let mut hit = None;
        let mut idx: Vec<usize> = (0..s).collect();
        'subsets: loop {
            meter.subset()?;
            let mut prod = rest[idx[0]].clone();
            for &i in &idx[1..] {
                prod = mul_ser(k, &prod, &rest[i], d);
            }
            let cand = from_ser(ring, &prod, x);
            meter.terms(cand.nterms())?;
            let cand = if l_const { ring.primitive_part(&cand) } else { primitive_part_in(ring, &cand, x) };
            if ring.degree_in(&cand, x).unwrap_or(0) > 0 {
                if let Some(q) = ring.exact_div(&cofactor, &cand) {
                    hit = Some((idx.clone(), cand, q));
                    break 'subsets;
                }
            }
            let len = rest.len();
            let mut j = s;
            loop {
                if j == 0 {
                    break 'subsets;
                }
                j -= 1;
                if idx[j] < len - s + j {
                    idx[j] += 1;
                    for l in j + 1..s {
                        idx[l] = idx[l - 1] + 1;
                    }
                    break;
                }
            }
        }
        match hit {
            Some((idx, cand, q)) => {
                found.push(cand);
                cofactor = q;
                for &i in idx.iter().rev() {
                    rest.remove(i);
                }
            }
            None => s += 1,
        }
    }
    if !ring.is_constant(&cofactor) {
        found.push(cofactor);
    }
    found.iter().map(|h| Ok(ring.primitive_part(&shift_vars(ring, h, others, point, true)?))).collect()
}

/// The Taylor shift `f(y + a)` (or `f(y − a)` when `back`) in the
/// variables `others`, by binomial expansion of each term, one variable at
/// a time (no polynomial multiplications).
fn shift_vars<Q: RationalField>(
    ring: &PolyRing<Q>,
    f: &Poly<Q::Elem>,
    others: &[usize],
    point: &[Q::Elem],
    back: bool,
) -> Result<Poly<Q::Elem>> {
    let k = ring.coeff();
    let lay = ring.layout();
    let mut terms: Vec<(Mono, Q::Elem)> = f.terms().to_vec();
    for &i in others {
        if k.is_zero(&point[i]) {
            continue;
        }
        let a = if back { k.neg(&point[i]) } else { point[i].clone() };
        let deg = terms.iter().map(|(m, _)| lay.exp(*m, i)).max().unwrap_or(0) as usize;
        let apow: Vec<Q::Elem> = std::iter::successors(Some(k.one()), |x| Some(k.mul(x, &a))).take(deg + 1).collect();
        // Rows of Pascal's triangle up to deg.
        let mut binom: Vec<Vec<Q::Elem>> = vec![vec![k.one()]];
        for e in 1..=deg {
            let prev = &binom[e - 1];
            let row = (0..=e)
                .map(|j| {
                    let l = if j > 0 { prev[j - 1].clone() } else { k.zero() };
                    let r = prev.get(j).cloned().unwrap_or_else(|| k.zero());
                    k.add(&l, &r)
                })
                .collect();
            binom.push(row);
        }
        let mut acc: BTreeMap<Mono, Q::Elem> = BTreeMap::new();
        for (m, c) in &terms {
            let e = lay.exp(*m, i) as usize;
            for j in 0..=e {
                let t = k.mul(c, &k.mul(&binom[e][j], &apow[e - j]));
                let slot = acc.entry(lay.with_exp(*m, i, j as u32)).or_insert_with(|| k.zero());
                k.add_assign(slot, &t);
            }
        }
        terms = acc.into_iter().filter(|(_, c)| !k.is_zero(c)).collect();
    }
    Ok(ring.from_packed(terms))
}
