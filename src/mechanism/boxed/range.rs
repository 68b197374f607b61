//! The physical range of a motion from BP about an axis, for any
//! mechanism (issue #12 §4; the cube's case is claim C18 and
//! [`crate::mechanism::range`]). The motion is a component through BP
//! whose rotations contain q(τ) = (1, τ·a) (checked by exact substitution
//! into the component's rotation ideal generators), with its derived
//! translation b(q); along it everything is a rational function of τ over
//! Q: b(τ), the moved vertices Q'ᵢ(τ) = R(τ)·Qᵢ + b(τ), and for each
//! paired edge PrPs|Q'tQ'u the parameters (λ, μ) of the meeting point
//! Pr + λ(Ps − Pr) = Q't + μ(Q'u − Q't). BP bisects every edge
//! (λ = μ = 1/2), and the pose is physical while every λ and μ lies in
//! [0, 1]. The range ends at the first τ > 0 after which it is not:
//! a root of λ, λ − 1, μ, μ − 1, of a denominator (the edges turn
//! parallel), of a vertex coincidence Q'ᵢ = Pⱼ or of the translation's
//! denominator, all isolated exactly by [`real_roots`]; a rational point of
//! each gap between consecutive roots decides, exactly, whether the pose
//! there is physical.
//!
//! Canonical form: univariate polynomials dense and ascending
//! ([`crate::field::dense`]); a rational function of τ is a pair
//! (numerator, monic denominator) with gcd 1. tan(θ/2) = τ·|a| is the
//! canonical text of K = Q(√m, √n) ([`Biquad`]) when τ has degree at most
//! 2 over Q (so it lies there), else the exact description "t·sqrt(|a|²),
//! t the root of m(t) in [lo, hi]" with m the minimal polynomial of τ.

use super::BoxAnalysis;
use crate::error::{BudgetKind, Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::real::real_roots;
use crate::field::{dense, BigInteger, Field, RationalField, RealAlg, Ring};
use crate::mechanism::constraints::{self, ConstraintSystem};
use crate::mechanism::frames::EdgePair;
use crate::mechanism::range::{EndKind, Range, RangeEnd};
use crate::poly::algebraic::minimal_polynomial;
use crate::poly::{Order, Poly, PolyRing};
use serde::Serialize;
use std::cmp::Ordering;

/// A dense univariate polynomial in τ (ascending coefficients).
pub type UPoly<Q> = Vec<<Q as Ring>::Elem>;

/// A rational function of τ: (numerator, monic denominator), coprime.
pub type RatT<Q> = (UPoly<Q>, UPoly<Q>);

/// Why a candidate motion along an axis is not one (a typed rejection:
/// the negative controls expect these).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Rejection {
    /// A generator of the component's rotation ideal does not vanish on
    /// q(τ) = (1, τ·a).
    #[error("the axis is not on the component: {generator} is {residual} along q = (1, t*a)")]
    NotOnComponent {
        /// The generator (engine text).
        generator: String,
        /// Its value along the axis, a polynomial in t.
        residual: String,
    },
    /// The translation has free parameters (translation dimension > 0).
    #[error("the translation is not unique on the component (free parameter {parameter})")]
    FreeTranslation {
        /// The free parameter's name.
        parameter: String,
    },
    /// The translation's denominator vanishes identically along the axis.
    #[error("the translation's denominator vanishes identically along the axis")]
    DegenerateTranslation,
    /// A derived condition does not vanish identically along the motion.
    #[error("condition {condition} fails along the motion: its residual numerator is {residual}")]
    ConditionFails {
        /// The condition's name (`P1P2|Q3Q4`, `|Q1Q2|`).
        condition: String,
        /// The residual numerator, a polynomial in t.
        residual: String,
    },
    /// A paired edge stays parallel to its partner along the whole motion.
    #[error("the paired edges {pair} are parallel along the whole motion")]
    ParallelThroughout {
        /// The pair's name.
        pair: String,
    },
}

/// A derived translation b = num/den: the ring, the three numerators and
/// the denominator.
pub type Translation<'a, Q> = (&'a PolyRing<Q>, &'a [Poly<<Q as Ring>::Elem>; 3], &'a Poly<<Q as Ring>::Elem>);

/// A motion along an axis, proved: every derived condition (twelve for a box) vanishes
/// identically in τ at the moved vertices Q'ᵢ(τ) = vertices[i]/den.
#[derive(Clone, Debug)]
pub struct AxisMotion<Q: RationalField> {
    /// The axis a (rational).
    pub axis: [Q::Elem; 3],
    /// b(τ), each coordinate a reduced rational function.
    pub b: [RatT<Q>; 3],
    /// Numerators of the moved vertices Q'1..Q'm (over `den`), one per
    /// vertex of the mechanism's frame Q.
    pub vertices: Vec<[UPoly<Q>; 3]>,
    /// The common denominator (1 + τ²|a|²)·(denominator of b).
    pub den: UPoly<Q>,
}

/// Substitute dense polynomials in τ for the variables named w, x, y, z of
/// `ring`; another variable with a nonzero exponent is a free parameter
/// (its name is returned as the error).
fn subst<Q: RationalField>(
    ring: &PolyRing<Q>,
    p: &Poly<Q::Elem>,
    q: &[UPoly<Q>; 4],
) -> std::result::Result<UPoly<Q>, String> {
    let k = ring.coeff();
    let idx: Vec<Option<usize>> =
        ring.vars().iter().map(|v| ["w", "x", "y", "z"].iter().position(|n| n == v)).collect();
    let mut acc: UPoly<Q> = Vec::new();
    for (m, c) in p.terms() {
        let mut t: UPoly<Q> = vec![c.clone()];
        for (i, e) in ring.exps(*m).into_iter().enumerate() {
            if e == 0 {
                continue;
            }
            let Some(j) = idx[i] else { return Err(ring.vars()[i].clone()) };
            for _ in 0..e {
                t = dense::mul(k, &t, &q[j]);
            }
        }
        acc = dense::add(k, &acc, &t);
    }
    Ok(acc)
}

/// A reduced rational function n/d (d ≠ 0): divided by the gcd, the
/// denominator monic.
fn reduce<Q: RationalField>(k: &Q, n: &[Q::Elem], d: &[Q::Elem]) -> RatT<Q> {
    let g = dense::gcd(k, n, d);
    let (n, d) = if n.is_empty() {
        (Vec::new(), vec![k.one()])
    } else {
        (dense::exact_div(k, n, &g).expect("gcd divides"), dense::exact_div(k, d, &g).expect("gcd divides"))
    };
    let lc = k.inv(d.last().expect("a nonzero denominator")).expect("nonzero");
    (dense::scale(k, &n, &lc), dense::scale(k, &d, &lc))
}

fn upoly_text<Q: RationalField>(k: &Q, p: &[Q::Elem]) -> String {
    dense::to_text(k, p, "t")
}

/// The motion along `axis` on a component: `ideal` the generators of its
/// rotation ideal (in a ring whose variables are w, x, y, z), `b` = num/den
/// its derived translation (in a ring whose variables are some of w, x, y,
/// z). Checks that the axis is on the component (every generator vanishes
/// on q(τ) = (1, τ·a)), then builds Q'ᵢ(τ) and proves every derived
/// condition of `sys` identically in τ ([`constraints::residuals`]). A
/// failed check is a [`Rejection`]; `Err` is an engine error.
pub fn motion_along<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    ideal: (&PolyRing<Q>, &[Poly<Q::Elem>]),
    b: Translation<'_, Q>,
    axis: &[Q::Elem; 3],
) -> Result<std::result::Result<AxisMotion<Q>, Rejection>> {
    let k = sys.ring.coeff();
    let q: [UPoly<Q>; 4] = [
        vec![k.one()],
        dense::from_i64s(k, &[0, 1]).iter().map(|c| k.mul(c, &axis[0])).collect(),
        dense::from_i64s(k, &[0, 1]).iter().map(|c| k.mul(c, &axis[1])).collect(),
        dense::from_i64s(k, &[0, 1]).iter().map(|c| k.mul(c, &axis[2])).collect(),
    ];
    let q = q.map(|mut p| {
        dense::trim(k, &mut p);
        p
    });
    for g in ideal.1 {
        match subst(ideal.0, g, &q) {
            Ok(v) if v.is_empty() => {}
            Ok(v) => {
                return Ok(Err(Rejection::NotOnComponent {
                    generator: ideal.0.fmt_elem(g),
                    residual: upoly_text(k, &v),
                }))
            }
            Err(name) => return Ok(Err(Rejection::FreeTranslation { parameter: name })),
        }
    }
    let sub = |p: &Poly<Q::Elem>| subst(b.0, p, &q);
    let (bn, bd) = match (b.1.iter().map(sub).collect::<std::result::Result<Vec<_>, _>>(), sub(b.2)) {
        (Ok(n), Ok(d)) => (n, d),
        (Err(name), _) | (_, Err(name)) => return Ok(Err(Rejection::FreeTranslation { parameter: name })),
    };
    if bd.is_empty() {
        return Ok(Err(Rejection::DegenerateTranslation));
    }
    let b_red: [RatT<Q>; 3] = std::array::from_fn(|c| reduce(k, &bn[c], &bd));
    // Q'ᵢ = (M(q)·Qᵢ·bd + n2·bn) / (n2·bd).
    let (m, n2) = crate::mechanism::rotation::quaternion_matrix(&UniRing(k.clone()), &q);
    let den = dense::mul(k, &n2, &bd);
    let mech = &sys.mechanism;
    let vertices: Vec<[UPoly<Q>; 3]> = (1..=mech.q_count())
        .map(|i| {
            let qi: [Q::Elem; 3] = std::array::from_fn(|c| k.from_rational(&mech.q(i)[c]));
            std::array::from_fn(|r| {
                let mut acc = dense::mul(k, &n2, &bn[r]);
                for (c, qc) in qi.iter().enumerate() {
                    acc = dense::add(k, &acc, &dense::scale(k, &dense::mul(k, &m[r][c], &bd), qc));
                }
                acc
            })
        })
        .collect();
    // Every derived condition (the twelve of a box), identically in t.
    let ring = PolyRing::new(k.clone(), &["t"], Order::Grevlex)?;
    let to_poly = |p: &UPoly<Q>| -> Result<Poly<Q::Elem>> {
        ring.from_terms(p.iter().enumerate().map(|(i, c)| (vec![i as u32], c.clone())).collect())
    };
    let mut pts: Vec<[Poly<Q::Elem>; 3]> = Vec::with_capacity(vertices.len());
    for v in &vertices {
        pts.push([to_poly(&v[0])?, to_poly(&v[1])?, to_poly(&v[2])?]);
    }
    let res = constraints::residuals(sys, &ring, &pts, &to_poly(&den)?, None)?;
    if let Some((c, r)) = sys.all().zip(&res).find(|(_, r)| !r.is_zero()) {
        return Ok(Err(Rejection::ConditionFails { condition: c.name.clone(), residual: ring.fmt_elem(r) }));
    }
    Ok(Ok(AxisMotion { axis: axis.clone(), b: b_red, vertices, den }))
}

/// Dense univariate polynomials as a [`Ring`] (for the Euler–Rodrigues
/// matrix of q(τ)).
#[derive(Clone, Debug)]
struct UniRing<Q>(Q);

impl<Q: RationalField> Ring for UniRing<Q> {
    type Elem = UPoly<Q>;
    fn zero(&self) -> Self::Elem {
        Vec::new()
    }
    fn one(&self) -> Self::Elem {
        vec![self.0.one()]
    }
    fn from_i64(&self, n: i64) -> Self::Elem {
        dense::from_i64s(&self.0, &[n])
    }
    fn is_zero(&self, a: &Self::Elem) -> bool {
        a.is_empty()
    }
    fn add(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem {
        dense::add(&self.0, a, b)
    }
    fn sub(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem {
        dense::sub(&self.0, a, b)
    }
    fn neg(&self, a: &Self::Elem) -> Self::Elem {
        dense::neg(&self.0, a)
    }
    fn mul(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem {
        dense::mul(&self.0, a, b)
    }
    fn exact_div(&self, a: &Self::Elem, b: &Self::Elem) -> Option<Self::Elem> {
        if b.is_empty() {
            return None;
        }
        dense::exact_div(&self.0, a, b)
    }
    fn fmt_elem(&self, a: &Self::Elem) -> String {
        upoly_text(&self.0, a)
    }
    fn fmt_latex(&self, a: &Self::Elem) -> String {
        upoly_text(&self.0, a)
    }
}

/// One paired edge along the motion: λ on PrPs, μ on Q'tQ'u.
#[derive(Clone, Debug)]
pub struct Contact<Q: RationalField> {
    /// The pair.
    pub pair: EdgePair,
    /// λ(τ).
    pub lambda: RatT<Q>,
    /// μ(τ).
    pub mu: RatT<Q>,
}

/// What ends the range, exactly.
#[derive(Clone, Debug)]
pub struct ExactEnd<Q: RationalField> {
    /// τ at the end, a real algebraic number.
    pub tau: RealAlg<Q>,
    /// Its minimal polynomial over Q (monic, ascending).
    pub minimal_polynomial: UPoly<Q>,
    /// The vertex coincidences Q'ᵢ = Pⱼ there, as (i, j), sorted.
    pub coincident: Vec<(usize, usize)>,
    /// The number of vertices of the frame Q (four for a tetrahedron): an
    /// end where every one of them meets a vertex of P is a `CP`.
    pub q_vertices: usize,
    /// The contacts at a segment end there (`P1P3|Q2Q4: lambda = 0`).
    pub at_endpoint: Vec<String>,
    /// The pairs whose edges are parallel (or on one line) there.
    pub parallel: Vec<String>,
    /// A rational τ in the last gap before the end, and whether the pose
    /// there is physical (exact).
    pub before: (Q::Elem, bool),
    /// A rational τ in the first gap after the end, and whether the pose
    /// there is physical (exact).
    pub after: (Q::Elem, bool),
}

/// The range along one motion.
#[derive(Clone, Debug)]
pub struct AxisRange<Q: RationalField> {
    /// The six contacts, in the mechanism's pair order.
    pub contacts: Vec<Contact<Q>>,
    /// The end; `None` when the pose stays physical for every τ > 0 (up to
    /// the half-turn).
    pub end: Option<ExactEnd<Q>>,
}

fn cross<Q: RationalField>(k: &Q, a: &[UPoly<Q>; 3], b: &[UPoly<Q>; 3]) -> [UPoly<Q>; 3] {
    let m = |x: &UPoly<Q>, y: &UPoly<Q>| dense::mul(k, x, y);
    [
        dense::sub(k, &m(&a[1], &b[2]), &m(&a[2], &b[1])),
        dense::sub(k, &m(&a[2], &b[0]), &m(&a[0], &b[2])),
        dense::sub(k, &m(&a[0], &b[1]), &m(&a[1], &b[0])),
    ]
}

fn dot<Q: RationalField>(k: &Q, a: &[UPoly<Q>; 3], b: &[UPoly<Q>; 3]) -> UPoly<Q> {
    (0..3).fold(Vec::new(), |acc, i| dense::add(k, &acc, &dense::mul(k, &a[i], &b[i])))
}

/// The contacts along a motion: with d1 = Ps − Pr, W = Nt − Pr·D,
/// V = Nu − Nt and n = d1 × V (Q'ᵢ = Nᵢ/D), λ = ((W × V)·n)/(D·n·n) and
/// μ = ((W × d1)·n)/(n·n). Errors with a [`Rejection`] when a pair stays
/// parallel.
pub fn contacts<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    m: &AxisMotion<Q>,
) -> std::result::Result<Vec<Contact<Q>>, Rejection> {
    let k = sys.ring.coeff();
    let mech = &sys.mechanism;
    let pt = |i: usize| -> [UPoly<Q>; 3] {
        std::array::from_fn(|c| {
            let mut v = vec![k.from_rational(&mech.p(i)[c])];
            dense::trim(k, &mut v);
            v
        })
    };
    let mut out = Vec::new();
    for pair in mech.edge_pairs() {
        let (pr, ps) = (pt(pair.r), pt(pair.s));
        let d1: [UPoly<Q>; 3] = std::array::from_fn(|c| dense::sub(k, &ps[c], &pr[c]));
        let nt = &m.vertices[pair.t - 1];
        let nu = &m.vertices[pair.u - 1];
        let w: [UPoly<Q>; 3] = std::array::from_fn(|c| dense::sub(k, &nt[c], &dense::mul(k, &pr[c], &m.den)));
        let v: [UPoly<Q>; 3] = std::array::from_fn(|c| dense::sub(k, &nu[c], &nt[c]));
        let n = cross(k, &d1, &v);
        let nn = dot(k, &n, &n);
        if nn.is_empty() {
            return Err(Rejection::ParallelThroughout { pair: pair.name() });
        }
        let lambda = reduce(k, &dot(k, &cross(k, &w, &v), &n), &dense::mul(k, &m.den, &nn));
        let mu = reduce(k, &dot(k, &cross(k, &w, &d1), &n), &nn);
        out.push(Contact { pair: *pair, lambda, mu });
    }
    Ok(out)
}

fn value_at<Q: RationalField>(k: &Q, f: &RatT<Q>, t: &Q::Elem) -> Option<Q::Elem> {
    let d = dense::eval(k, &f.1, t);
    if k.is_zero(&d) {
        return None;
    }
    k.div(&dense::eval(k, &f.0, t), &d).ok()
}

/// Whether the pose at a rational τ is physical: every contact defined and
/// λ, μ ∈ [0, 1] (exact).
fn physical_at<Q: RationalField>(k: &Q, cs: &[Contact<Q>], t: &Q::Elem) -> bool {
    let unit = |x: Option<Q::Elem>| {
        x.is_some_and(|x| k.sign(&x) != Ordering::Less && k.cmp(&x, &k.one()) != Ordering::Greater)
    };
    cs.iter().all(|c| unit(value_at(k, &c.lambda, t)) && unit(value_at(k, &c.mu, t)))
}

/// A rational strictly between `a` and `b` (a < b; `a = None` is 0, `b =
/// None` is +∞).
fn between<Q: RationalField>(k: &Q, a: Option<&RealAlg<Q>>, b: Option<&RealAlg<Q>>) -> Q::Elem {
    let two = k.from_i64(2);
    let mut a = a.cloned();
    let mut b = b.cloned();
    loop {
        let ahi = a.as_ref().map_or_else(|| k.zero(), |x| x.interval().1.clone());
        match &b {
            None => return k.add(&ahi, &k.one()),
            Some(bb) => {
                let blo = bb.interval().0.clone();
                if k.cmp(&ahi, &blo) == Ordering::Less {
                    return k.div(&k.add(&ahi, &blo), &two).expect("2 is nonzero");
                }
                // Narrow the wider interval (a point cannot narrow).
                let wa = a.as_ref().map_or_else(|| k.zero(), |x| x.width());
                if k.cmp(&wa, &bb.width()) == Ordering::Greater {
                    a.as_mut().expect("a nonzero width").bisect();
                } else {
                    b.as_mut().expect("b").bisect();
                }
            }
        }
    }
}

/// The physical range along a motion (see the module documentation).
pub fn range_along<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    m: &AxisMotion<Q>,
) -> Result<std::result::Result<AxisRange<Q>, Rejection>> {
    let k = sys.ring.coeff();
    let cs = match contacts(sys, m) {
        Ok(c) => c,
        Err(r) => return Ok(Err(r)),
    };
    // Every polynomial whose positive roots may end the range.
    let mut events: Vec<UPoly<Q>> = Vec::new();
    for c in &cs {
        for f in [&c.lambda, &c.mu] {
            events.push(f.0.clone());
            events.push(dense::sub(k, &f.0, &f.1));
            events.push(f.1.clone());
        }
    }
    let coin = coincidence_polys(sys, m);
    events.extend(coin.iter().map(|(_, g)| g.clone()));
    events.push(m.den.clone());
    let mut roots: Vec<RealAlg<Q>> = Vec::new();
    for e in events.iter().filter(|e| dense::degree(e).is_some_and(|d| d > 0)) {
        for r in real_roots(k, e)? {
            if r.cmp_rational(&k.zero()) == Ordering::Greater && !roots.iter().any(|x| x.equals(&r)) {
                roots.push(r);
            }
        }
    }
    roots.sort();
    let mut prev: (Q::Elem, bool) = {
        let s = between(k, None, roots.first());
        let ok = physical_at(k, &cs, &s);
        (s, ok)
    };
    if !prev.1 {
        return Err(Error::Unsupported { what: "the pose just after BP is not physical".into() });
    }
    for (i, r) in roots.iter().enumerate() {
        let s = between(k, Some(r), roots.get(i + 1));
        let ok = physical_at(k, &cs, &s);
        if !ok {
            let end = end_at(k, &cs, &coin, sys.mechanism.q_count(), r.clone(), prev, (s, ok))?;
            return Ok(Ok(AxisRange { contacts: cs, end: Some(end) }));
        }
        prev = (s, ok);
    }
    Ok(Ok(AxisRange { contacts: cs, end: None }))
}

/// For each (i, j): the gcd of the three coordinates of Q'ᵢ − Pⱼ
/// (numerators over the motion's denominator): its roots are the τ where
/// Q'ᵢ = Pⱼ.
fn coincidence_polys<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    m: &AxisMotion<Q>,
) -> Vec<((usize, usize), UPoly<Q>)> {
    let k = sys.ring.coeff();
    let mut out = Vec::new();
    for i in 1..=sys.mechanism.q_count() {
        for j in 1..=sys.mechanism.p_count() {
            let p = sys.mechanism.p(j);
            let g = (0..3).fold(Vec::new(), |g, c| {
                let d = dense::sub(k, &m.vertices[i - 1][c], &dense::scale(k, &m.den, &k.from_rational(&p[c])));
                dense::gcd(k, &g, &d)
            });
            out.push(((i, j), g));
        }
    }
    out
}

fn end_at<Q: RationalField>(
    k: &Q,
    cs: &[Contact<Q>],
    coin: &[((usize, usize), UPoly<Q>)],
    q_vertices: usize,
    tau: RealAlg<Q>,
    before: (Q::Elem, bool),
    after: (Q::Elem, bool),
) -> Result<ExactEnd<Q>> {
    let zero_at = |p: &UPoly<Q>| tau.sign_of(p) == Ordering::Equal;
    let coincident: Vec<(usize, usize)> =
        coin.iter().filter(|(_, g)| !g.is_empty() && zero_at(g)).map(|(ij, _)| *ij).collect();
    let mut at_endpoint = Vec::new();
    let mut parallel = Vec::new();
    for c in cs {
        if zero_at(&c.lambda.1) || zero_at(&c.mu.1) {
            parallel.push(c.pair.name());
            continue;
        }
        let mut hits = Vec::new();
        for (name, f) in [("lambda", &c.lambda), ("mu", &c.mu)] {
            if zero_at(&f.0) {
                hits.push(format!("{name} = 0"));
            } else if zero_at(&dense::sub(k, &f.0, &f.1)) {
                hits.push(format!("{name} = 1"));
            }
        }
        if !hits.is_empty() {
            at_endpoint.push(format!("{}: {}", c.pair.name(), hits.join(", ")));
        }
    }
    let minimal_polynomial = minimal_polynomial(&tau)?;
    Ok(ExactEnd { tau, minimal_polynomial, coincident, q_vertices, at_endpoint, parallel, before, after })
}

/// The integer n·d for a positive rational n/d (so √(n/d) = √(nd)/d).
fn radicand<Q: RationalField>(q: &Q, r: &Q::Elem) -> Option<u64> {
    let (num, den) = q.numer_denom(r);
    crate::mechanism::range::to_u64(q, &q.mul(&num, &den))
}

/// τ at the end as an element of a field K = Q(√m, √n) that also holds
/// √n2, when the minimal polynomial of τ has degree at most 2 (and the
/// radicands fit): (K, τ, √n2).
pub fn tau_in_field<Q: RationalField>(q: &Q, end: &ExactEnd<Q>, n2: &Q::Elem) -> Option<(Biquad<Q>, Elem<Q>, Elem<Q>)> {
    let mp = &end.minimal_polynomial;
    let rn = radicand(q, n2)?;
    let (_, den_n) = q.numer_denom(n2);
    match mp.len() {
        2 => {
            let f = Biquad::for_radicands(q.clone(), &[rn]).ok()?;
            let k = f.k();
            let sn = k.div(&f.sqrt_int(rn)?, &k.from_base(den_n)).ok()?;
            Some((f.clone(), f.from_base(q.neg(&mp[0])), sn))
        }
        3 => {
            // t² + c1·t + c0: τ = (−c1 ± √d)/2, d = c1² − 4c0.
            let d = q.sub(&q.mul(&mp[1], &mp[1]), &q.mul(&q.from_i64(4), &mp[0]));
            let rd = radicand(q, &d)?;
            let (_, den_d) = q.numer_denom(&d);
            let f = Biquad::for_radicands(q.clone(), &[rn, rd]).ok()?;
            let k = f.k();
            let sd = k.div(&f.sqrt_int(rd)?, &k.from_base(den_d)).ok()?;
            let sn = k.div(&f.sqrt_int(rn)?, &k.from_base(den_n)).ok()?;
            let (lo, hi) = end.tau.interval();
            let half = q.from_ratio(1, 2).ok()?;
            for sign in [1, -1] {
                let s = k.mul(&k.from_base(q.from_i64(sign)), &sd);
                let t = k.mul(&k.sub(&s, &k.from_base(mp[1].clone())), &k.from_base(half.clone()));
                let inside = f.cmp(&t, &f.from_base(lo.clone())) != Ordering::Less
                    && f.cmp(&t, &f.from_base(hi.clone())) != Ordering::Greater;
                if inside {
                    return Some((f.clone(), t, sn));
                }
            }
            None
        }
        _ => None,
    }
}

/// tan(θ/2) = τ·√n2 at the end, exact: canonical text of Q(√m, √n) when
/// the minimal polynomial of τ has degree at most 2, else a description.
/// Returns (text, whether it is field text).
pub fn tan_half_text<Q: RationalField>(q: &Q, end: &ExactEnd<Q>, n2: &Q::Elem) -> (String, bool) {
    match tau_in_field(q, end, n2) {
        Some((f, t, sn)) => (f.text(&f.mul(&t, &sn)), true),
        None => {
            let (lo, hi) = end.tau.interval();
            let text = format!(
                "sqrt({})*t, t the root of {} in [{}, {}]",
                q.fmt_elem(n2),
                dense::to_text(q, &end.minimal_polynomial, "t"),
                q.fmt_elem(lo),
                q.fmt_elem(hi)
            );
            (text, false)
        }
    }
}

/// The answer of `tetrapair limit --box`: a [`Range`] whose `family` is
/// the box component's name (on several components that share the
/// motion, their names joined by ` = `), and what else meets at the end.
/// Serialised with the range's keys at the top level.
#[derive(Clone, Debug, Serialize)]
pub struct BoxRange {
    /// The range: `tan_half` exact (see [`tan_half_text`]; `infinity` when
    /// the pose stays physical up to the half-turn), `ends_at` one of `CP`
    /// (every vertex of Q on one of P), `TF` (three of a tetrahedron's
    /// four: a face of Q on a face of P), `vertex coincidence`, `edge contact at a segment
    /// end`, `parallel edges` or `half-turn`; `end_pose_exact` whether
    /// tan_half is canonical text of a field Q(√m, √n); the two checks
    /// either side of the end exact, at a rational τ.
    #[serde(flatten)]
    pub range: Range<String>,
    /// The contacts at a segment end at the end pose.
    pub contacts_at_end: Vec<String>,
    /// The pairs whose edges are parallel at the end pose.
    pub parallel_at_end: Vec<String>,
    /// The minimal polynomial of τ at the end (tan(θ/2) = τ·|a|).
    pub tau_minimal_polynomial: Option<String>,
    /// Other motions about the same axis (on components through BP whose
    /// translations differ along it).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub alternatives: Vec<BoxRange>,
}

/// The kind of an end from what meets there: `CP` when every vertex of Q
/// is on one of P, `TF` when three of a tetrahedron's four are (a face of
/// Q on a face of P), a vertex coincidence when fewer are.
pub fn end_kind<Q: RationalField>(end: &ExactEnd<Q>) -> EndKind {
    match end.coincident.len() {
        n if n > 0 && n == end.q_vertices => EndKind::Cp,
        3 if end.q_vertices == 4 => EndKind::Tf,
        n if n > 0 => EndKind::VertexCoincidence,
        _ if !end.parallel.is_empty() && end.at_endpoint.is_empty() => EndKind::ParallelEdges,
        _ => EndKind::EdgeContact,
    }
}

/// tan(θ/2) = τ·|a| at the end as an `f64` (display only), free of
/// cancellation and of overflow for any size of the axis: with m the
/// largest |aᵢ|, τ·m is rounded correctly from its exact interval
/// ([`RealAlg::eval_f64`]) and |a|/m = √(Σ (aᵢ/m)²) lies in [1, √3], so no
/// factor is ever huge or tiny (τ alone is, for an axis such as
/// (0, 1, 10^200)). `None`-free: the zero axis has no range.
pub fn tan_half_f64<Q: RationalField>(q: &Q, axis: &[Q::Elem; 3], end: &ExactEnd<Q>) -> f64 {
    let abs = |x: &Q::Elem| if q.sign(x) == Ordering::Less { q.neg(x) } else { x.clone() };
    let m = axis.iter().map(abs).fold(q.zero(), |m, x| if q.cmp(&x, &m) == Ordering::Greater { x } else { m });
    let Ok(unit) = axis.iter().map(|x| q.div(x, &m)).collect::<Result<Vec<_>>>() else {
        return f64::NAN;
    };
    let n2 = unit.iter().fold(q.zero(), |acc, x| q.add(&acc, &q.mul(x, x)));
    end.tau.eval_f64(&[q.zero(), m]) * q.to_f64(&n2).sqrt()
}

/// The axis as the primitive integer vector of its direction (times the
/// lcm of its denominators, divided by the gcd of the integers; signs and
/// direction kept): `(0, 0, 10^30)` and `(0, 0, 1/2)` are `(0, 0, 1)`. A
/// motion from BP about an axis depends only on its direction, so the
/// range is computed and printed on this axis.
pub fn primitive_axis<Q: RationalField>(q: &Q, a: &[Q::Elem; 3]) -> [Q::Elem; 3] {
    let den = a.iter().fold(q.one(), |l, x| q.lcm_int(&l, &q.numer_denom(x).1));
    let ints: Vec<Q::Elem> = a.iter().map(|x| q.mul(x, &den)).collect();
    let g = ints.iter().fold(q.zero(), |g, x| q.gcd_int(&g, x));
    if q.is_zero(&g) {
        return a.clone();
    }
    let g = if q.sign(&g) == Ordering::Less { q.neg(&g) } else { g };
    std::array::from_fn(|i| q.div(&ints[i], &g).expect("a nonzero gcd"))
}

/// The most bits of a component of the (primitive integer) axis that
/// `tetrapair limit --box` takes: every polynomial along the motion has
/// coefficients of this size, and the exact root isolation grows with
/// them (about the cube of the bit length: at load 11 on two cores,
/// `0, 1, 10^200` took 8.8 s and `0, 1, 10^300` 23 s); past it the answer
/// is [`Error::BudgetExceeded`] naming the budget ([`BudgetKind::Bits`]),
/// at once.
pub const MAX_AXIS_BITS: u64 = 768;

/// The axis of `tetrapair limit --box`: rational components
/// ([`parse_rational_axis`]) as the primitive integer vector
/// ([`primitive_axis`]), each of at most [`MAX_AXIS_BITS`] bits
/// ([`Error::BudgetExceeded`] otherwise). Cheap: a front end calls it
/// before the box's analysis.
pub fn box_axis<Q: RationalField>(q: &Q, axis: &[String; 3]) -> Result<[Q::Elem; 3]> {
    let a = primitive_axis(q, &parse_rational_axis(q, axis)?);
    if a.iter().any(|x| int_bits(q, x) > MAX_AXIS_BITS) {
        return Err(Error::BudgetExceeded { what: BudgetKind::Bits, limit: MAX_AXIS_BITS });
    }
    Ok(a)
}

/// The bit length of the integer `z` (0 for 0).
fn int_bits<Q: RationalField>(q: &Q, z: &Q::Elem) -> u64 {
    q.to_int(z).map_or(0, |n| n.bits())
}

/// The presentation of a range along a motion (family = `name`).
pub fn present<Q: RationalField>(q: &Q, name: &str, axis: &[Q::Elem; 3], r: &AxisRange<Q>) -> BoxRange {
    let n2 = axis.iter().fold(q.zero(), |acc, x| q.add(&acc, &q.mul(x, x)));
    let axis_text = axis.iter().map(|x| q.fmt_elem(x)).collect();
    match &r.end {
        None => BoxRange {
            range: Range {
                family: name.to_string(),
                axis: axis_text,
                theta_max_deg: 180.0,
                tan_half: "infinity".into(),
                ends_at: RangeEnd { kind: EndKind::HalfTurn, coincident: Vec::new() },
                end_pose_exact: false,
                physical_just_inside: None,
                not_physical_just_outside: None,
            },
            contacts_at_end: Vec::new(),
            parallel_at_end: Vec::new(),
            tau_minimal_polynomial: None,
            alternatives: Vec::new(),
        },
        Some(e) => {
            let (tan_half, exact) = tan_half_text(q, e, &n2);
            let tan_f = tan_half_f64(q, axis, e);
            BoxRange {
                range: Range {
                    family: name.to_string(),
                    axis: axis_text,
                    theta_max_deg: 2.0 * tan_f.atan().to_degrees(),
                    tan_half,
                    ends_at: RangeEnd {
                        kind: end_kind(e),
                        coincident: e.coincident.iter().map(|(i, j)| format!("Q{i}=P{j}")).collect(),
                    },
                    end_pose_exact: exact,
                    physical_just_inside: Some(e.before.1),
                    not_physical_just_outside: Some(!e.after.1),
                },
                contacts_at_end: e.at_endpoint.clone(),
                parallel_at_end: e.parallel.clone(),
                tau_minimal_polynomial: Some(dense::to_text(q, &e.minimal_polynomial, "t")),
                alternatives: Vec::new(),
            }
        }
    }
}

/// The motion along `axis` on component `index` of a box analysis (its
/// rotation prime and its derived translation).
pub fn component_motion<Q: RationalField>(
    an: &BoxAnalysis<Q>,
    index: usize,
    axis: &[Q::Elem; 3],
) -> Result<std::result::Result<AxisMotion<Q>, Rejection>> {
    let c = &an.components[index];
    let prime = &an.analysis.cases.components[index].piece.prime;
    let p = &c.proof;
    motion_along(&an.system, (&an.model.ring, &prime.basis), (&p.chart.ring, &p.num, &p.den), axis)
}

/// Parse an axis of rational components (exact expressions, decimals).
pub fn parse_rational_axis<Q: RationalField>(q: &Q, axis: &[String; 3]) -> Result<[Q::Elem; 3]> {
    let (f, a) = crate::mechanism::range::parse_axis(q, axis, &[])?;
    let mut out = Vec::new();
    for (i, x) in a.iter().enumerate() {
        match f.as_rational(x) {
            Some(r) => out.push(r),
            None => {
                return Err(Error::Unsupported {
                    what: format!(
                        "axis component {} ({}) is irrational; the box range needs a rational axis",
                        i + 1,
                        f.text(x)
                    ),
                })
            }
        }
    }
    if out.iter().all(|x| q.is_zero(x)) {
        return Err(Error::Unsupported { what: "the zero axis has no direction".into() });
    }
    Ok(out.try_into().expect("three components"))
}

/// The motions from BP about the rational axis `a` of a box, with their
/// ranges: one per distinct b(τ) among the components through BP (with a
/// unique translation) that contain the axis; the names of the
/// components sharing it. Empty when the axis is on no such component.
pub type Motions<Q> = Vec<(Vec<String>, AxisMotion<Q>, AxisRange<Q>)>;

/// See [`Motions`].
pub fn motions_about<Q: RationalField>(an: &BoxAnalysis<Q>, a: &[Q::Elem; 3]) -> Result<Motions<Q>> {
    let mut motions: Vec<(Vec<String>, AxisMotion<Q>)> = Vec::new();
    for (i, c) in an.components.iter().enumerate() {
        if !c.through_bp || c.translation_dimension > 0 {
            continue;
        }
        if let Ok(m) = component_motion(an, i, a)? {
            match motions.iter_mut().find(|(_, x)| x.b == m.b) {
                Some((names, _)) => names.push(c.name.clone()),
                None => motions.push((vec![c.name.clone()], m)),
            }
        }
    }
    let mut out = Vec::new();
    for (names, m) in motions {
        let r = match range_along(&an.system, &m)? {
            Ok(r) => r,
            Err(rej) => return Err(Error::Unsupported { what: format!("{}: {rej}", names.join(" = ")) }),
        };
        out.push((names, m, r));
    }
    Ok(out)
}

/// The physical range about `axis` of a box or of any mechanism
/// (`tetrapair limit --box`, `--mechanism`, `--parallelepiped`): the
/// motion on every component through BP (the start pose) containing the
/// axis; those with the same b(τ) are one motion (family: their names
/// joined by ` = `). Errors: an irrational or zero axis, an axis on no
/// component through BP (the message names the components through BP),
/// or a start pose after which the motion is not physical at once.
pub fn box_range<Q: RationalField>(an: &BoxAnalysis<Q>, axis: &[String; 3]) -> Result<BoxRange> {
    let q = an.system.ring.coeff();
    let a = box_axis(q, axis)?;
    let motions = motions_about(an, &a)?;
    if motions.is_empty() {
        let through: Vec<String> = an.components.iter().filter(|c| c.through_bp).map(|c| c.name.clone()).collect();
        return Err(Error::Unsupported {
            what: format!(
                "the axis ({}) lies on no component through BP of {} (components through BP: {})",
                a.iter().map(|x| q.fmt_elem(x)).collect::<Vec<_>>().join(", "),
                an.spec
                    .as_ref()
                    .map_or_else(|| "the mechanism".to_string(), |s| format!("the box {}", s.texts().join(" x "))),
                if through.is_empty() { "none".to_string() } else { through.join(", ") }
            ),
        });
    }
    let mut out: Vec<BoxRange> = motions.iter().map(|(names, _, r)| present(q, &names.join(" = "), &a, r)).collect();
    let mut first = out.remove(0);
    first.alternatives = out;
    Ok(first)
}
