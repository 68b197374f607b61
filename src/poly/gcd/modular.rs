//! Brown's dense modular gcd of multivariate polynomials over Q.
//!
//! Object: `gcd(a, b)` for nonzero `a, b` in Q[x0, …, x(n-1)], returned
//! primitive over Z with a positive leading coefficient in the ring's
//! order (the canonical form of [`super::gcd`]).
//!
//! Method (Brown 1971; Geddes–Czapor–Labahn, Algorithms 7.1–7.2):
//! 1. Only the `m` variables occurring in `a` or `b` are kept, reordered by
//!    degree, in an internal lex ring; denominators and contents over Z are
//!    cleared (primitive parts), and `γ = gcd(lc a, lc b)` over Z (lex
//!    leading coefficients) normalizes the images.
//! 2. For word-size primes `p` not dividing `lc a · lc b`, the monic gcd of
//!    the images in Z/p[x0, …, x(m-1)] is computed by [`pgcd`]: contents
//!    and primitive parts with respect to x0…x(k-2) (coefficients in
//!    Z/p[x(k-1)]), `g = gcd(lc a, lc b)` in Z/p[x(k-1)], images at points
//!    `x(k-1) = α`, recursively down to Euclid in Z/p[x0], each image
//!    scaled to leading coefficient `g(α)`, and Newton interpolation in
//!    x(k-1). A point whose image has a smaller leading monomial than the
//!    current one proves all earlier points unlucky (restart); a larger
//!    one marks this point unlucky (skip). When a new point leaves the
//!    interpolant unchanged, its primitive part is tested by trial
//!    division mod p, which certifies it.
//! 3. The images `γ · gcd mod p` are combined by the Chinese remainder
//!    theorem in the symmetric representation, with the same unlucky-prime
//!    rule on leading monomials. When one more prime leaves the combination
//!    unchanged, its primitive part is tested by exact division of `a` and
//!    `b` over Q ([`crate::poly::div`]); passing that test proves it is the
//!    gcd (a common divisor whose leading monomial is at most that of the
//!    gcd is the gcd), so every answer is certified, whatever the luck.

use crate::field::{BigInteger, RationalField, Ring};
use crate::poly::mono::{Layout, Mono, Order};
use crate::poly::ring::{Poly, PolyRing};
use crate::poly::zp::{self, Zp};

/// Terms of an image mod p, strictly descending in the internal lex order.
type Terms = Vec<(Mono, u64)>;

/// Terms with integer coefficients, descending in the internal lex order.
type ZTerms<Z> = Vec<(Mono, Z)>;

/// The first prime tried: the primes are taken descending from 2^62.
const PRIME_START: u64 = 1 << 62;

/// The internal setting of one gcd: the lex ring of the used variables and
/// the map back to the caller's ring.
struct Setting {
    /// The caller's variable index of internal variable `i`.
    var_of: Vec<usize>,
    /// Packing of the internal monomials.
    lay: Layout,
    /// Variable names of the internal ring.
    names: Vec<String>,
}

impl Setting {
    /// The used variables of `a` and `b`, ordered by decreasing degree (the
    /// variable of largest degree is the univariate bottom of the
    /// recursion, the others are evaluated); `None` when both are constant.
    fn new<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Option<Setting> {
        let deg = |i| ring.degree_in(a, i).unwrap_or(0).max(ring.degree_in(b, i).unwrap_or(0));
        let mut var_of: Vec<usize> = (0..ring.nvars()).filter(|&i| deg(i) > 0).collect();
        if var_of.is_empty() {
            return None;
        }
        var_of.sort_by_key(|&i| (std::cmp::Reverse(deg(i)), i));
        let names = (0..var_of.len()).map(|i| format!("v{i}")).collect();
        Some(Setting { lay: Layout::new(var_of.len()), var_of, names })
    }
    /// The lex ring Z/p[v0, …] of the internal variables.
    fn ring(&self, k: Zp) -> PolyRing<Zp> {
        let names: Vec<&str> = self.names.iter().map(|s| s.as_str()).collect();
        let r = PolyRing::new(k, &names, Order::Lex).expect("at most as many variables as the caller's ring");
        debug_assert_eq!(r.layout(), self.lay);
        r
    }
    /// A primitive integer polynomial of the caller's ring as internal
    /// terms with integer coefficients, descending.
    fn import<Q: RationalField>(&self, ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Vec<(Mono, Q::Int)> {
        let k = ring.coeff();
        let mut out: Vec<(Mono, Q::Int)> = p
            .terms()
            .iter()
            .map(|(m, c)| {
                let e: Vec<u32> = self.var_of.iter().map(|&i| ring.exp(*m, i)).collect();
                let z = k.to_int(c).expect("primitive parts have integer coefficients");
                (self.lay.pack(&e), z)
            })
            .collect();
        out.sort_by_key(|t| std::cmp::Reverse(t.0));
        out
    }
    /// Internal integer terms back in the caller's ring.
    fn export<Q: RationalField>(&self, ring: &PolyRing<Q>, h: &[(Mono, Q::Int)]) -> Poly<Q::Elem> {
        let k = ring.coeff();
        let terms = h
            .iter()
            .map(|(m, c)| {
                let mut e = vec![0u32; ring.nvars()];
                for (j, &i) in self.var_of.iter().enumerate() {
                    e[i] = self.lay.exp(*m, j);
                }
                (e, k.from_int(c))
            })
            .collect();
        ring.from_terms(terms).expect("exponents of a divisor stay in range")
    }
}

/// The image of integer terms modulo `p`, zero terms dropped.
fn reduce<Z: BigInteger>(h: &[(Mono, Z)], p: u64) -> Terms {
    h.iter().map(|(m, c)| (*m, c.mod_u64(p))).filter(|(_, c)| *c != 0).collect()
}

/// The gcd of nonzero `a` and `b` over Q by Brown's modular algorithm,
/// primitive with a positive leading coefficient; `None` only when the
/// interpolation degrees would leave the packed exponents (degrees near
/// half the ring's exponent limit), where the caller uses the PRS.
pub(crate) fn gcd<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Option<Poly<Q::Elem>> {
    let Some(set) = Setting::new(ring, a, b) else { return Some(ring.one()) };
    let (pa, pb) = (ring.primitive_part(a), ring.primitive_part(b));
    let (za, zb) = (set.import(ring, &pa), set.import(ring, &pb));
    let (la, lb) = (za[0].1.clone(), zb[0].1.clone());
    let gamma = la.gcd(&lb);
    let m = set.var_of.len();
    // The combined image: terms, modulus, leading monomial.
    let mut h: Option<(ZTerms<Q::Int>, Q::Int)> = None;
    for p in zp::primes_below(PRIME_START) {
        let pz = Q::Int::from_u64(p);
        if la.mod_u64(p) == 0 || lb.mod_u64(p) == 0 {
            continue;
        }
        let k = Zp::new(p);
        let zr = set.ring(k);
        let mut c = pgcd(&zr, &reduce(&za, p), &reduce(&zb, p), m)?;
        if c[0].0 == Mono(0) {
            return Some(ring.one());
        }
        let gp = gamma.mod_u64(p);
        for t in c.iter_mut() {
            t.1 = k.mulm(t.1, gp);
        }
        let unchanged = match h.take() {
            Some((hh, mm)) if c[0].0 > hh[0].0 => {
                // Unlucky prime: its gcd image is too large.
                h = Some((hh, mm));
                continue;
            }
            Some((hh, mm)) if c[0].0 == hh[0].0 => {
                let (next, changed) = crt(&hh, &mm, &c, p);
                h = Some((next, mm.mul(&pz)));
                !changed
            }
            // First prime, or every earlier prime was unlucky.
            _ => {
                let half = Q::Int::from_u64(p / 2);
                let lift = c.iter().map(|(mo, v)| (*mo, symmetric(Q::Int::from_u64(*v), &pz, &half))).collect();
                h = Some((lift, pz));
                false
            }
        };
        if unchanged {
            let (hh, _) = h.as_ref().expect("set above");
            let cand = ring.primitive_part(&set.export(ring, hh));
            if ring.exact_div(&pa, &cand).is_some() && ring.exact_div(&pb, &cand).is_some() {
                return Some(cand);
            }
        }
    }
    unreachable!("the primes below 2^62 do not run out")
}

/// `x` reduced into the symmetric range `(-n/2, n/2]` (`half = ⌊n/2⌋`).
fn symmetric<Z: BigInteger>(x: Z, n: &Z, half: &Z) -> Z {
    if &x > half {
        x.sub(n)
    } else {
        x
    }
}

/// Combine `h mod mm` (symmetric) with `c mod p`: the symmetric residue
/// modulo `mm · p`, and whether anything changed.
fn crt<Z: BigInteger>(h: &[(Mono, Z)], mm: &Z, c: &Terms, p: u64) -> (Vec<(Mono, Z)>, bool) {
    let k = Zp::new(p);
    let minv = k.invm(mm.mod_u64(p));
    let n = mm.mul(&Z::from_u64(p));
    let half = n.abs().shr(1);
    let mut out = Vec::with_capacity(h.len().max(c.len()));
    let mut changed = false;
    let (mut i, mut j) = (0, 0);
    loop {
        let (mono, hv, cv) = match (h.get(i), c.get(j)) {
            (None, None) => break,
            (Some((mh, hv)), Some((mc, cv))) if mh == mc => {
                i += 1;
                j += 1;
                (*mh, hv.clone(), *cv)
            }
            (Some((mh, hv)), Some((mc, _))) if mh > mc => {
                i += 1;
                (*mh, hv.clone(), 0)
            }
            (Some((mh, hv)), None) => {
                i += 1;
                (*mh, hv.clone(), 0)
            }
            (_, Some((mc, cv))) => {
                j += 1;
                (*mc, Z::zero(), *cv)
            }
        };
        let t = k.mulm(k.subm(cv, hv.mod_u64(p)), minv);
        let v = if t == 0 {
            hv
        } else {
            let mut s = hv;
            s.add_mul_assign(mm, &Z::from_u64(t));
            symmetric(s, &n, &half)
        };
        changed |= t != 0;
        if !v.is_zero() {
            out.push((mono, v));
        }
    }
    (out, changed)
}

/// The monomial with exponent `e` in variable `v` and zero elsewhere.
fn unit(lay: &Layout, v: usize, e: u32) -> Mono {
    lay.with_exp(Mono(0), v, e)
}

/// Split terms in variables 0..=v into groups sharing the exponents of
/// 0..v (contiguous in lex order): (prefix monomial, dense coefficients in
/// x_v ascending).
fn groups(lay: &Layout, a: &[(Mono, u64)], v: usize) -> Vec<(Mono, Vec<u64>)> {
    let mut out: Vec<(Mono, Vec<u64>)> = Vec::new();
    for (m, c) in a {
        let e = lay.exp(*m, v) as usize;
        let pre = lay.with_exp(*m, v, 0);
        match out.last_mut() {
            Some((p, d)) if *p == pre => d[e] = *c,
            _ => {
                let mut d = vec![0; e + 1];
                d[e] = *c;
                out.push((pre, d));
            }
        }
    }
    out
}

/// Terms from groups (each dense part descending in x_v).
fn ungroup(lay: &Layout, gs: &[(Mono, Vec<u64>)], v: usize) -> Terms {
    let mut out = Vec::new();
    for (pre, d) in gs {
        for (e, &c) in d.iter().enumerate().rev() {
            if c != 0 {
                out.push((Mono(pre.0 | unit(lay, v, e as u32).0), c));
            }
        }
    }
    out
}

/// Content in Z/p[x_v] of `a` (as a polynomial in x0..x(v-1)), monic, and
/// the primitive part.
fn content_split(k: &Zp, lay: &Layout, a: &[(Mono, u64)], v: usize) -> (Vec<u64>, Terms) {
    let gs = groups(lay, a, v);
    let mut c: Vec<u64> = Vec::new();
    for (_, d) in &gs {
        c = zp::gcd(k, &c, d);
        if c.len() == 1 {
            return (c, a.to_vec());
        }
    }
    let gs: Vec<_> = gs.into_iter().map(|(p, d)| (p, zp::div_exact(k, &d, &c))).collect();
    (c, ungroup(lay, &gs, v))
}

/// `a` with x_v = α (terms in x0..x(v-1), descending).
fn eval_last(k: &Zp, lay: &Layout, a: &[(Mono, u64)], v: usize, alpha: u64) -> Terms {
    let mut pows = vec![1u64];
    let mut out: Terms = Vec::new();
    for (m, c) in a {
        let e = lay.exp(*m, v) as usize;
        while pows.len() <= e {
            let last = *pows.last().expect("nonempty");
            pows.push(k.mulm(last, alpha));
        }
        let t = k.mulm(*c, pows[e]);
        let pre = lay.with_exp(*m, v, 0);
        match out.last_mut() {
            Some((p, s)) if *p == pre => *s = k.addm(*s, t),
            _ => out.push((pre, t)),
        }
    }
    out.retain(|(_, c)| *c != 0);
    out
}

/// `a` scaled to be monic.
fn make_monic(k: &Zp, a: &mut Terms) {
    if let Some(&(_, l)) = a.first() {
        if l != 1 {
            let inv = k.invm(l);
            a.iter_mut().for_each(|t| t.1 = k.mulm(t.1, inv));
        }
    }
}

/// The monic gcd of nonzero `a`, `b` in Z/p[x0, …, x(nv-1)] (`nv ≥ 1`
/// variables in use), or `None` when the interpolation degrees would not
/// fit the packed exponents or the evaluation points ran out (more than
/// p points: never for word-size p).
fn pgcd(zr: &PolyRing<Zp>, a: &[(Mono, u64)], b: &[(Mono, u64)], nv: usize) -> Option<Terms> {
    let k = *zr.coeff();
    let lay = zr.layout();
    let v = nv - 1;
    if v == 0 {
        let (da, db) = (groups(&lay, a, 0), groups(&lay, b, 0));
        let g = zp::gcd(&k, &da[0].1, &db[0].1);
        return Some(ungroup(&lay, &[(Mono(0), g)], 0));
    }
    let (ca, a1) = content_split(&k, &lay, a, v);
    let (cb, b1) = content_split(&k, &lay, b, v);
    let c = zp::gcd(&k, &ca, &cb);
    let times_c = |t: &Terms| {
        let gs: Vec<_> = groups(&lay, t, v).into_iter().map(|(p, d)| (p, zp::mul(&k, &d, &c))).collect();
        let mut out = ungroup(&lay, &gs, v);
        make_monic(&k, &mut out);
        out
    };
    let one = vec![(Mono(0), 1u64)];
    // A primitive polynomial free of x0..x(v-1) is a constant.
    if lay.with_exp(a1[0].0, v, 0) == Mono(0) || lay.with_exp(b1[0].0, v, 0) == Mono(0) {
        return Some(times_c(&one));
    }
    let la = groups(&lay, &a1[..lead_len(&lay, &a1, v)], v).swap_remove(0).1;
    let lb = groups(&lay, &b1[..lead_len(&lay, &b1, v)], v).swap_remove(0).1;
    let g = zp::gcd(&k, &la, &lb);
    // deg_v of g · gcd / lc(gcd), the polynomial the images interpolate.
    let deg_v = |t: &Terms| t.iter().map(|(m, _)| lay.exp(*m, v) as usize).max().unwrap_or(0);
    let bound = g.len() - 1 + deg_v(&a1).min(deg_v(&b1));
    if bound as u64 + 3 > lay.max_exp() {
        return None;
    }
    // The interpolant, its leading monomial in x0..x(v-1), and Π (x_v - α).
    let mut h: Option<(Terms, Mono, Vec<u64>)> = None;
    for alpha in 1..k.modulus() {
        if zp::eval(&k, &la, alpha) == 0 || zp::eval(&k, &lb, alpha) == 0 {
            continue;
        }
        let mut ci = pgcd(zr, &eval_last(&k, &lay, &a1, v, alpha), &eval_last(&k, &lay, &b1, v, alpha), v)?;
        let lm = ci[0].0;
        if lm == Mono(0) {
            return Some(times_c(&one));
        }
        let ga = zp::eval(&k, &g, alpha);
        ci.iter_mut().for_each(|t| t.1 = k.mulm(t.1, ga));
        let lin = [k.neg(&alpha), 1];
        match h.take() {
            Some((hh, hlm, q)) if lm > hlm => h = Some((hh, hlm, q)),
            Some((hh, hlm, q)) if lm == hlm => {
                let hv = eval_last(&k, &lay, &hh, v, alpha);
                let d = sub(&k, &ci, &hv);
                let next = if d.is_empty() {
                    let cand = content_split(&k, &lay, &hh, v).1;
                    if divides(zr, &cand, &a1) && divides(zr, &cand, &b1) {
                        return Some(times_c(&cand));
                    }
                    hh
                } else {
                    let s = k.invm(zp::eval(&k, &q, alpha));
                    add_times(&k, &lay, &hh, &d, &q, s, v)
                };
                let q = zp::mul(&k, &q, &lin);
                // More points than the degree bound and still no certified
                // gcd: every point so far was unlucky alike; start afresh.
                if q.len() <= bound + 3 {
                    h = Some((next, hlm, q));
                }
            }
            _ => h = Some((ci, lm, lin.to_vec())),
        }
    }
    None
}

/// The number of leading terms sharing the first term's exponents in
/// x0..x(v-1) (the leading coefficient in Z/p[x_v]).
fn lead_len(lay: &Layout, a: &[(Mono, u64)], v: usize) -> usize {
    let pre = lay.with_exp(a[0].0, v, 0);
    a.iter().take_while(|(m, _)| lay.with_exp(*m, v, 0) == pre).count()
}

/// Whether `d` divides `a` in Z/p[…] (trial division).
fn divides(zr: &PolyRing<Zp>, d: &Terms, a: &Terms) -> bool {
    zr.exact_div(&Poly { terms: a.clone() }, &Poly { terms: d.clone() }).is_some()
}

/// `a - b` for descending term lists.
fn sub(k: &Zp, a: &Terms, b: &Terms) -> Terms {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        match (a.get(i), b.get(j)) {
            (Some(x), Some(y)) if x.0 == y.0 => {
                let c = k.subm(x.1, y.1);
                if c != 0 {
                    out.push((x.0, c));
                }
                i += 1;
                j += 1;
            }
            (Some(x), Some(y)) if x.0 > y.0 => {
                out.push(*x);
                i += 1;
            }
            (Some(x), None) => {
                out.push(*x);
                i += 1;
            }
            (_, Some(y)) => {
                out.push((y.0, k.neg(&y.1)));
                j += 1;
            }
            (None, None) => unreachable!("loop condition"),
        }
    }
    out
}

/// `h + s · q(x_v) · d` (Newton's interpolation step), descending.
fn add_times(k: &Zp, lay: &Layout, h: &Terms, d: &Terms, q: &[u64], s: u64, v: usize) -> Terms {
    let mut all: Terms = h.clone();
    for (m, c) in d {
        let cs = k.mulm(*c, s);
        for (e, &qe) in q.iter().enumerate() {
            if qe != 0 {
                all.push((Mono(m.0 + unit(lay, v, e as u32).0), k.mulm(cs, qe)));
            }
        }
    }
    all.sort_by_key(|t| std::cmp::Reverse(t.0));
    let mut out: Terms = Vec::with_capacity(all.len());
    for (m, c) in all {
        match out.last_mut() {
            Some((lm, lc)) if *lm == m => *lc = k.addm(*lc, c),
            _ => out.push((m, c)),
        }
    }
    out.retain(|(_, c)| *c != 0);
    out
}
