//! The boxes with half-sizes (√2, √2, 1) and their permutations, analysed
//! exactly over Q although their sizes are irrational (issue #12, claim
//! B03's special box a1 = a2, a1² = 2·a3²): a Galois descent from
//! K = Q(√2) to Q, checked entry by entry, then the numeric pipeline of
//! [`crate::mechanism::manifold`] on the descended model.
//!
//! **The descent.** Let s = √2 and let `axis` be the coordinate whose
//! half-size is 1 (the other two are s). With D = diag(d₀, d₁, d₂),
//! d_j = s for j ≠ axis and d_axis = 1, put q = (w, d₀·X₀, d₁·X₁, d₂·X₂)
//! (the descended quaternion coordinates) and B = D·B′. In these
//! coordinates the box is D·{±1}³ and D⁻¹·M(q)·D has rational entries,
//! so every coplanarity row det[Ps − Pr, M·Qt + B − n2·Pr, M·Qu + B − n2·Pr]
//! is det D = 2 times a row with rational coefficients. That is not
//! assumed: the six rows of [A(q)·D | c(q)] are computed in
//! Q[w, x, y, z, s] reduced modulo s² − 2 (with s a polynomial variable,
//! over any [`RationalField`]), each is split as u + s·v, and the rational
//! matrix M′ (the u-parts, made primitive) is checked to
//! equal T·M for the explicit 6×6 matrix T over K (diagonal, the
//! inverse contents) with det T ≠ 0, entry by entry in Q[…, s]/(s² − 2)
//! ([`DescentCheck`]). Since det D ≠ 0 and det T ≠ 0, rank [A′|c′] =
//! rank [A|c] and rank A′ = rank A at every q, so the
//! rank strata of the descended model ([`LinearModel`] over Q in
//! (w, X, Y, z) for axis 2, n2′ = w² + 2X² + 2Y² + z², positive definite,
//! so "n2′ in a prime ⇒ no real rotation" still holds) are those of the
//! box. (In the original coordinates the conjugation s → −s only
//! relabels the box, P1 ↔ P2, P3 ↔ P4 for axis 2, at the same q — the
//! test `conjugation_relabels_the_box` checks it row by row — so the u/v
//! pairing of conjugate rows would descend there too, to another Q-form;
//! the twist σ(w, x, y, z) = (w, −x, −y, z) appears only in the scaled
//! coordinates, where the s-parts vanish and no pairing is needed.
//! Either way the check is the obligation.)
//!
//! **The components.** The case analysis ([`ManifoldBudget::cases`]) of
//! the descended model gives primes over Q in (w, X, Y, z). Every kept
//! component gets a chart ([`super::chart_of`]: a linear or conic
//! parameterisation, else the normal-form chart), a translation B′ derived
//! by Cramer on the descended rows, and two checks: the six descended
//! rows vanish (identically, or modulo the prime), and — the proof — the
//! twelve residual numerators of [`super::geometry::residuals`] in the
//! *original* coordinates (q = (w, d·X), b = D·b′, half-sizes with s)
//! reduce to zero in S\[s\] modulo the prime and s² − 2 (the prime's basis
//! and s² − 2 have coprime leading monomials, so together they are a
//! Gröbner basis and the normal form decides membership). On a rational
//! chart, also an exact check at a sampled point in the number field
//! Q(√2), independent of the polynomial residuals ([`sample_check`]).
//! The primes are primes over Q; each kept one is shown absolutely prime
//! by its shape (a linear space or a smooth conic, [`absolutely_prime`]),
//! so the components over Q(√2) are the same.
//!
//! Canonical form: components in the order of the case analysis (rank
//! descending, dimension descending, text); generators in the descended
//! ring's grevlex order.

use super::geometry::{linear_rows, residuals, LinearRow};
use super::proofs::{cancel_gcd, cramer, rank_and_minor, reduce, Chart};
use crate::error::{Error, Result};
use crate::field::{Field, RationalField, Ring};
use crate::matrix::{det, Matrix};
use crate::mechanism::manifold::minors::FactoredMinors;
use crate::mechanism::manifold::strata::{CaseAnalysis, Reality, StratumComponent};
use crate::mechanism::manifold::{components::shape_name, LinearModel, ManifoldBudget};
use crate::mechanism::translation::Row;
use crate::mechanism::{Mechanism, Vec3};
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::normal_form;
use crate::poly::{Order, Poly, PolyRing};
use std::cmp::Ordering;

/// A half-size p + q·√2 (p, q rational): `[p, q]`.
pub type Sqrt2Size<E> = [E; 2];

/// The name of the polynomial variable that stands for √2 (reduced
/// modulo its square minus 2) in every ring of this module.
pub const SQRT2: &str = "sqrt2";

/// The variable names of the descended ring for `axis`: the scaled
/// coordinates (divided by √2) in capitals, e.g. (w, X, Y, z) for axis 2.
pub fn descended_names(axis: usize) -> [&'static str; 4] {
    let lower = ["x", "y", "z"];
    let upper = ["X", "Y", "Z"];
    let mut out = ["w", "x", "y", "z"];
    for j in 0..3 {
        out[j + 1] = if j == axis { lower[j] } else { upper[j] };
    }
    out
}

/// The result of the descent check: M′ = T·M entry by entry in
/// Q[w, x, y, z, s]/(s² − 2), and det T ≠ 0, det D ≠ 0 there (M is
/// [A(q)·D | c(q)] at q = (w, D·X): the column change is in M).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DescentCheck {
    /// The axis whose half-size is not scaled.
    pub axis: usize,
    /// The number of entries compared (6 rows × 4 columns).
    pub entries: usize,
    /// Every failing entry: `row <name>, column <col>: M′ − T·M = <poly>`.
    pub failures: Vec<String>,
    /// det T in K, as text in s (s = √2).
    pub det_t: String,
    /// Whether det T ≠ 0 in K.
    pub det_t_nonzero: bool,
    /// det D of the column change B = D·B′ (and q = (w, D·X)), as text.
    pub det_d: String,
    /// Whether det D ≠ 0 in K.
    pub det_d_nonzero: bool,
}

impl DescentCheck {
    /// Whether the descent identity holds: every entry agrees and
    /// det T ≠ 0.
    pub fn holds(&self) -> bool {
        self.failures.is_empty() && self.det_t_nonzero && self.det_d_nonzero
    }
    /// One sentence.
    pub fn text(&self) -> String {
        if self.holds() {
            format!(
                "descent identity M' = T*M verified in Q[w, x, y, z, sqrt2]/(sqrt2^2 - 2) ({} entries, det T = {} != 0, det D = {} != 0)",
                self.entries, self.det_t, self.det_d
            )
        } else {
            let mut parts = self.failures.clone();
            if !self.det_t_nonzero {
                parts.push("det T = 0".into());
            }
            if !self.det_d_nonzero {
                parts.push("det D = 0".into());
            }
            format!("descent identity does not hold: {}", parts.join("; "))
        }
    }
}

/// A 6×6 matrix over K as constants of Q[w, x, y, z, s].
pub type TMatrix<E> = Vec<Vec<Poly<E>>>;

/// A replacement of the computed T (the negative controls of [`descend_with`]).
pub type TOverride<'a, Q> = &'a dyn Fn(&PolyRing<Q>, TMatrix<<Q as Ring>::Elem>) -> TMatrix<<Q as Ring>::Elem>;

/// The chart ring S\[s\], the images of S's variables in it, and the
/// chart's ideal with s² − 2.
type ChartS<Q> = (PolyRing<Q>, Vec<Poly<<Q as Ring>::Elem>>, Vec<Poly<<Q as Ring>::Elem>>);

/// The descended model and the evidence of its descent.
#[derive(Clone, Debug)]
pub struct Descent<Q: RationalField> {
    /// The ring Q[w, x, y, z, s] (grevlex) of the computation over K.
    pub ring_s: PolyRing<Q>,
    /// The half-sizes in `ring_s`.
    pub half: Vec3<Q::Elem>,
    /// The axis whose coordinate is not scaled.
    pub axis: usize,
    /// M: the six rows of [A(q)·D | c(q)] in `ring_s`, reduced mod s² − 2.
    pub m: Vec<[Poly<Q::Elem>; 4]>,
    /// T: the 6×6 matrix over K (constants of `ring_s`).
    pub t: TMatrix<Q::Elem>,
    /// The descended model over Q (rows M′).
    pub model: LinearModel<Q>,
    /// The check of M′ = T·M.
    pub check: DescentCheck,
}

/// s² − 2 in `ring_s` (s its last variable).
fn s_relation<Q: RationalField>(ring_s: &PolyRing<Q>) -> Poly<Q::Elem> {
    let s = ring_s.gen(ring_s.nvars() - 1);
    ring_s.sub(&ring_s.mul(&s, &s), &ring_s.int(2))
}

/// Validate the inputs: axis in 0..3, every half-size p + q√2 positive.
fn validate<Q: RationalField>(k: &Q, half: &[Sqrt2Size<Q::Elem>; 3], axis: usize) -> Result<()> {
    if axis > 2 {
        return Err(Error::Unsupported { what: format!("axis {axis} (the axis is 0, 1 or 2)") });
    }
    for (i, [p, q]) in half.iter().enumerate() {
        // p + q·√2 > 0: compare p² with 2q² when the signs differ.
        let (sp, sq) = (k.sign(p), k.sign(q));
        let two_q2 = k.mul(&k.from_i64(2), &k.mul(q, q));
        let p2 = k.mul(p, p);
        let positive = match (sp, sq) {
            (Ordering::Greater, Ordering::Less) => k.cmp(&p2, &two_q2) == Ordering::Greater,
            (Ordering::Less, Ordering::Greater) => k.cmp(&two_q2, &p2) == Ordering::Greater,
            (Ordering::Less, _) | (_, Ordering::Less) | (Ordering::Equal, Ordering::Equal) => false,
            _ => true,
        };
        if !positive {
            return Err(Error::Unsupported {
                what: format!("half-size a{} = {} + {}*sqrt(2) is not positive", i + 1, k.fmt_elem(p), k.fmt_elem(q)),
            });
        }
    }
    Ok(())
}

/// The half-sizes of the box (√2, √2, 1) permuted so that `axis` has
/// half-size 1.
pub fn sqrt2_half_sizes<Q: RationalField>(k: &Q, axis: usize) -> [Sqrt2Size<Q::Elem>; 3] {
    std::array::from_fn(|j| if j == axis { [k.one(), k.zero()] } else { [k.zero(), k.one()] })
}

/// The scaling D as polynomials of `ring_s`: s off the axis, 1 on it.
fn scaling<Q: RationalField>(ring_s: &PolyRing<Q>, axis: usize) -> Vec3<Q::Elem> {
    let s = ring_s.gen(ring_s.nvars() - 1);
    std::array::from_fn(|j| if j == axis { ring_s.one() } else { s.clone() })
}

/// The s-free part u and the s-part v of p = u + s·v (p reduced modulo
/// s² − 2, so of degree ≤ 1 in s, the last variable).
fn split_s<Q: RationalField>(ring_s: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Result<[Poly<Q::Elem>; 2]> {
    let n = ring_s.nvars();
    let (mut u, mut v) = (Vec::new(), Vec::new());
    for (m, c) in p.terms() {
        let mut e = ring_s.exps(*m);
        match e[n - 1] {
            0 => u.push((e, c.clone())),
            1 => {
                e[n - 1] = 0;
                v.push((e, c.clone()));
            }
            _ => return Err(Error::Unsupported { what: "a polynomial not reduced modulo s^2 - 2".into() }),
        }
    }
    Ok([ring_s.from_terms(u)?, ring_s.from_terms(v)?])
}

/// The descent of the box with half-sizes `half` (each p + q√2) along
/// `axis` (see the module documentation), with T built from the
/// contents of the rational parts; `t_override` replaces T (for the
/// negative controls: a wrong T is rejected with its failing entries).
pub fn descend_with<Q: RationalField>(
    coeff: Q,
    half: &[Sqrt2Size<Q::Elem>; 3],
    axis: usize,
    t_override: Option<TOverride<'_, Q>>,
) -> Result<Descent<Q>> {
    validate(&coeff, half, axis)?;
    let k = coeff.clone();
    let ring_s = PolyRing::new(coeff.clone(), &["w", "x", "y", "z", SQRT2], Order::Grevlex)?;
    let rel = [s_relation(&ring_s)];
    let red = |p: &Poly<Q::Elem>| normal_form(&ring_s, p, &rel);
    let s = ring_s.gen(4);
    let h: Vec3<Q::Elem> =
        std::array::from_fn(|j| ring_s.add(&ring_s.constant(half[j][0].clone()), &ring_s.scale(&s, &half[j][1])));
    let d = scaling(&ring_s, axis);
    let q: [Poly<Q::Elem>; 4] =
        std::array::from_fn(|i| if i == 0 { ring_s.gen(0) } else { ring_s.mul(&d[i - 1], &ring_s.gen(i)) });
    let rows = linear_rows(&ring_s, &h, &q);
    let mut m = Vec::new();
    for (a, c) in &rows {
        m.push([
            red(&ring_s.mul(&a[0], &d[0]))?,
            red(&ring_s.mul(&a[1], &d[1]))?,
            red(&ring_s.mul(&a[2], &d[2]))?,
            red(c)?,
        ]);
    }
    let n2 = red(&(0..4).fold(ring_s.zero(), |acc, i| ring_s.add(&acc, &ring_s.mul(&q[i], &q[i]))))?;
    let m_rows = &m;
    // M′: the rational parts, primitive; T = diag(1/content).
    let mut mp: Vec<[Poly<Q::Elem>; 4]> = Vec::new();
    let mut t = vec![vec![ring_s.zero(); 6]; 6];
    for (i, row) in m_rows.iter().enumerate() {
        let u: Vec<Poly<Q::Elem>> = row.iter().map(|p| split_s(&ring_s, p).map(|[u, _]| u)).collect::<Result<_>>()?;
        let nonzero: Vec<&Poly<Q::Elem>> = u.iter().filter(|p| !p.is_zero()).collect();
        let content = match nonzero.first() {
            None => k.one(),
            Some(_) => {
                // The content of the row: the gcd of the entries' contents,
                // sign of the first nonzero entry's leading coefficient.
                let g = gcd_list(&ring_s, &u);
                let c = ring_s.content(&g);
                let lead = ring_s.leading_coeff(nonzero[0]);
                if k.sign(&lead) == Ordering::Less {
                    k.neg(&c)
                } else {
                    c
                }
            }
        };
        let inv = k.inv(&content)?;
        mp.push(std::array::from_fn(|j| ring_s.scale(&u[j], &inv)));
        t[i][i] = ring_s.constant(inv);
    }
    if let Some(f) = t_override {
        t = f(&ring_s, t);
    }
    // The identity M′ = T·M, entry by entry, modulo s² − 2.
    let names: Vec<String> = Mechanism::cube().edge_pairs().iter().map(|p| p.name()).collect();
    let cols = ["b1", "b2", "b3", "c"];
    let mut failures = Vec::new();
    for i in 0..6 {
        for j in 0..4 {
            let mut tm = ring_s.zero();
            for (l, row) in m_rows.iter().enumerate() {
                tm = ring_s.add(&tm, &ring_s.mul(&t[i][l], &row[j]));
            }
            let diff = red(&ring_s.sub(&mp[i][j], &tm))?;
            if !diff.is_zero() {
                failures.push(format!("row {}, column {}: M' - T*M = {}", names[i], cols[j], ring_s.fmt_elem(&diff)));
            }
        }
    }
    let tmat = Matrix::from_fn(6, 6, |i, j| t[i][j].clone());
    let det_t = red(&det(&ring_s, &tmat)?)?;
    let det_d = red(&d.iter().fold(ring_s.one(), |acc, p| ring_s.mul(&acc, p)))?;
    let check = DescentCheck {
        axis,
        entries: 24,
        failures,
        det_t: ring_s.fmt_elem(&det_t),
        det_t_nonzero: !det_t.is_zero(),
        det_d: ring_s.fmt_elem(&det_d),
        det_d_nonzero: !det_d.is_zero(),
    };
    // The descended model over Q in (w, X, Y, z): s ↦ 0 (M′ is s-free).
    let ring = PolyRing::new(coeff, &descended_names(axis), Order::Grevlex)?;
    let mut images: Vec<Poly<Q::Elem>> = (0..4).map(|i| ring.gen(i)).collect();
    images.push(ring.zero());
    let down = |p: &Poly<Q::Elem>| ring_s.substitute(p, &ring, &images);
    let mut model_rows = Vec::new();
    for (i, row) in mp.iter().enumerate() {
        model_rows.push(Row {
            name: names[i].clone(),
            a: [down(&row[0])?, down(&row[1])?, down(&row[2])?],
            c: down(&row[3])?,
        });
    }
    let model = LinearModel { n2: down(&n2)?, ring, rows: model_rows };
    Ok(Descent { ring_s, half: h, axis, m, t, model, check })
}

/// [`descend_with`] with the computed T.
pub fn descend<Q: RationalField>(coeff: Q, half: &[Sqrt2Size<Q::Elem>; 3], axis: usize) -> Result<Descent<Q>> {
    descend_with(coeff, half, axis, None)
}

/// The proof on one component of the descended model (see the module
/// documentation).
#[derive(Clone, Debug)]
pub struct DescentProof<Q: RationalField> {
    /// The chart, in the descended coordinates.
    pub chart: Chart<Q>,
    /// The ring S\[s\] of the check in the original coordinates.
    pub ring_s: PolyRing<Q>,
    /// The ideal of the chart with s² − 2 (a Gröbner basis of S\[s\]).
    pub ideal_s: Vec<Poly<Q::Elem>>,
    /// The descended translation b′ = num/den (b = D·b′).
    pub num: Vec3<Q::Elem>,
    /// Its denominator (nonzero modulo the prime).
    pub den: Poly<Q::Elem>,
    /// Whether every (r+1)×(r+1) minor of A′ vanishes modulo the prime.
    pub rank_exact: bool,
    /// Whether the six descended rows vanish at b′ modulo the prime.
    pub rows_vanish: bool,
    /// The twelve residual numerators in the original coordinates,
    /// reduced modulo the prime and s² − 2.
    pub residuals: Vec<(String, Poly<Q::Elem>)>,
}

impl<Q: RationalField> DescentProof<Q> {
    /// Whether the proof holds: rank exact, denominator nonzero, the
    /// descended rows and all twelve original residuals zero.
    pub fn holds(&self) -> bool {
        self.rank_exact && !self.den.is_zero() && self.rows_vanish && self.residuals.iter().all(|(_, p)| p.is_zero())
    }
}

/// The chart ring with s appended, the embedding of the chart ring, and
/// the ideal with s² − 2.
fn chart_s<Q: RationalField>(chart: &Chart<Q>) -> Result<ChartS<Q>> {
    let r = &chart.ring;
    let mut names: Vec<&str> = r.vars().iter().map(|s| s.as_str()).collect();
    names.push(SQRT2);
    let rs = PolyRing::new(r.coeff().clone(), &names, Order::Grevlex)?;
    let gens: Vec<Poly<Q::Elem>> = (0..r.nvars()).map(|i| rs.gen(i)).collect();
    let mut ideal = chart.ideal.iter().map(|g| r.substitute(g, &rs, &gens)).collect::<Result<Vec<_>>>()?;
    ideal.push(s_relation(&rs));
    Ok((rs, gens, ideal))
}

/// The twelve residual numerators of the candidate b′ = num/den (in the
/// chart ring) in the original coordinates, reduced modulo the chart's
/// ideal and s² − 2: all zero iff the candidate is a motion of the box
/// on the component (the proof's check; a wrong candidate is rejected).
pub fn original_residuals<Q: RationalField>(
    chart: &Chart<Q>,
    half: &[Sqrt2Size<Q::Elem>; 3],
    axis: usize,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Vec<(String, Poly<Q::Elem>)>> {
    let (rs, gens, ideal) = chart_s(chart)?;
    let r = &chart.ring;
    let up = |p: &Poly<Q::Elem>| r.substitute(p, &rs, &gens);
    let d = scaling(&rs, axis);
    let s = rs.gen(rs.nvars() - 1);
    let h: Vec3<Q::Elem> =
        std::array::from_fn(|j| rs.add(&rs.constant(half[j][0].clone()), &rs.scale(&s, &half[j][1])));
    let mut q: [Poly<Q::Elem>; 4] = std::array::from_fn(|_| rs.zero());
    q[0] = up(&chart.q[0])?;
    for j in 0..3 {
        q[j + 1] = rs.mul(&d[j], &up(&chart.q[j + 1])?);
    }
    let mut b: Vec3<Q::Elem> = std::array::from_fn(|_| rs.zero());
    for j in 0..3 {
        b[j] = rs.mul(&d[j], &up(&num[j])?);
    }
    residuals(&rs, &h, &q, &b, &up(den)?).into_iter().map(|(n, p)| Ok((n, normal_form(&rs, &p, &ideal)?))).collect()
}

/// Derive the descended translation on `chart` by Cramer's rule on the
/// descended rows and prove it (see [`DescentProof`]).
pub fn prove_descended<Q: RationalField>(
    model: &LinearModel<Q>,
    chart: &Chart<Q>,
    half: &[Sqrt2Size<Q::Elem>; 3],
    axis: usize,
) -> Result<DescentProof<Q>> {
    let r = &chart.ring;
    let k = r.coeff();
    let g = &chart.ideal;
    let on = |p: &Poly<Q::Elem>| model.ring.substitute(p, r, &chart.q);
    let rows: Vec<LinearRow<Q::Elem>> = model
        .rows
        .iter()
        .map(|row| Ok(([on(&row.a[0])?, on(&row.a[1])?, on(&row.a[2])?], on(&row.c)?)))
        .collect::<Result<_>>()?;
    let n2 = on(&model.n2)?;
    let rk = chart.rank;
    let (rank_exact, choice) = rank_and_minor(r, &rows, rk, g)?;
    let (rs_ring, _, ideal_s) = chart_s(chart)?;
    let Some((rsub, csub, m)) = choice else {
        return Ok(DescentProof {
            chart: chart.clone(),
            ring_s: rs_ring,
            ideal_s,
            num: std::array::from_fn(|_| r.zero()),
            den: r.zero(),
            rank_exact,
            rows_vanish: false,
            residuals: Vec::new(),
        });
    };
    let bnum = cramer(r, &rows, (&rsub, &csub, &m), &chart.free)?;
    let mut num = bnum;
    let mut den = r.mul(&m, &n2);
    if g.is_empty() {
        cancel_gcd(r, &mut num, &mut den)?;
        // Integer coefficients with content 1, positive leading coefficient of den.
        let mut l = k.one();
        for p in num.iter().chain(std::iter::once(&den)) {
            for (_, c) in p.terms() {
                l = k.lcm_int(&l, &k.numer_denom(c).1);
            }
        }
        let ints: Vec<Poly<Q::Elem>> = num.iter().chain(std::iter::once(&den)).map(|p| r.scale(p, &l)).collect();
        let mut c = ints.iter().fold(k.zero(), |acc, p| k.gcd_int(&acc, &r.content(p)));
        if k.sign(&r.leading_coeff(&ints[3])) == Ordering::Less {
            c = k.neg(&c);
        }
        if !k.is_zero(&c) {
            let inv = k.inv(&c)?;
            num = std::array::from_fn(|i| r.scale(&ints[i], &inv));
            den = r.scale(&ints[3], &inv);
        }
    } else {
        for p in num.iter_mut() {
            *p = normal_form(r, p, g)?;
        }
        den = normal_form(r, &den, g)?;
    }
    // The descended rows: A′·(n2·num) − c′·den ≡ 0.
    let mut rows_vanish = true;
    for (ai, ci) in &rows {
        let mut lhs = r.zero();
        for j in 0..3 {
            lhs = r.add(&lhs, &r.mul(&ai[j], &num[j]));
        }
        let e = r.sub(&r.mul(&lhs, &n2), &r.mul(ci, &den));
        rows_vanish &= reduce(r, &e, g)?.is_zero();
    }
    let residuals = original_residuals(chart, half, axis, &num, &den)?;
    Ok(DescentProof { chart: chart.clone(), ring_s: rs_ring, ideal_s, num, den, rank_exact, rows_vanish, residuals })
}

/// One component of the configuration space of a √2 box.
#[derive(Clone, Debug)]
pub struct DescentComponent<Q: RationalField> {
    /// Its name, from its computed shape in the descended coordinates
    /// ([`shape_name`]).
    pub name: String,
    /// Generators of its prime over Q in the descended coordinates.
    pub rotations: Vec<String>,
    /// The same generators in the original coordinates (w, x, y, z), with
    /// s = √2 (each scaled coordinate X replaced by x/√2 = s·x/2, then
    /// made integral).
    pub rotations_original: Vec<String>,
    /// The dimension of its set of rotations (projective).
    pub rotation_dimension: usize,
    /// The dimension of the translations at a generic rotation (3 − rank).
    pub translation_dimension: usize,
    /// rotation_dimension + translation_dimension.
    pub dimension: usize,
    /// The generic rank of A.
    pub rank: usize,
    /// Whether it has an exact real point with q ≠ 0 (ranks checked there).
    pub real: bool,
    /// The real point and the ranks there, as text (descended coordinates).
    pub real_point: String,
    /// Whether its rotations contain the identity (BP).
    pub through_bp: bool,
    /// Whether its prime and its holes' primes are certified prime over Q.
    pub certified: bool,
    /// How many holes (where rank A drops) the case analysis found.
    pub holes: usize,
    /// Whether its prime is absolutely prime by its shape
    /// ([`absolutely_prime`]), so one component over Q(√2) as well.
    pub absolutely_prime: Option<bool>,
    /// The kind of chart: `linear parameterisation`, `conic
    /// parameterisation` or `normal form modulo the prime`.
    pub chart: String,
    /// The derived translation and its proof.
    pub proof: DescentProof<Q>,
    /// The descent's axis (the unscaled coordinate).
    pub axis: usize,
    /// On a rational chart: an exact check in Q(√2) at a sampled point
    /// ([`sample_check`]), the point and whether all twelve hold.
    pub sample: Option<(String, bool)>,
}

impl<Q: RationalField> DescentComponent<Q> {
    /// Whether the proof holds, the primes are certified over Q and the
    /// prime is absolutely prime (so the component is one over Q(√2)).
    pub fn proved(&self) -> bool {
        self.certified
            && self.absolutely_prime == Some(true)
            && self.proof.holds()
            && self.sample.as_ref().is_none_or(|(_, ok)| *ok)
    }
    /// The descended translation `b' = (N1, N2, N3) / (D)` (b = D·b′).
    pub fn translation_text(&self) -> String {
        let t = super::proofs::translation_text(&self.proof.chart.ring, &self.proof.num, &self.proof.den);
        t.replacen("b = ", "b' = ", 1)
    }
    /// The translation in the original coordinates, b = D·b′ with each
    /// scaled coordinate X = x/√2 (= s·x/2) substituted, reduced modulo
    /// s² − 2: `b = (N1, N2, N3) / (D)` in (w, x, y, z, s…), s = √2.
    pub fn translation_original_text(&self) -> Result<String> {
        let chart = &self.proof.chart;
        let r = &chart.ring;
        let k = r.coeff();
        let axis = self.axis;
        let scaled = |v: &str| ["X", "Y", "Z"].iter().position(|n| *n == v).filter(|&j| j != axis);
        let lower: Vec<String> = r
            .vars()
            .iter()
            .map(|v| match scaled(v) {
                Some(j) => ["x", "y", "z"][j].to_string(),
                None => v.clone(),
            })
            .collect();
        let mut names: Vec<&str> = lower.iter().map(|v| v.as_str()).collect();
        names.push(SQRT2);
        let ro = PolyRing::new(k.clone(), &names, Order::Grevlex)?;
        let s = ro.gen(ro.nvars() - 1);
        let half_s = ro.scale(&s, &k.from_ratio(1, 2)?);
        let images: Vec<Poly<Q::Elem>> = r
            .vars()
            .iter()
            .enumerate()
            .map(|(i, v)| if scaled(v).is_some() { ro.mul(&half_s, &ro.gen(i)) } else { ro.gen(i) })
            .collect();
        let rel = [s_relation(&ro)];
        let d = scaling(&ro, axis);
        let mut num: Vec3<Q::Elem> = std::array::from_fn(|_| ro.zero());
        for j in 0..3 {
            let p = ro.mul(&d[j], &r.substitute(&self.proof.num[j], &ro, &images)?);
            num[j] = normal_form(&ro, &p, &rel)?;
        }
        let den = normal_form(&ro, &r.substitute(&self.proof.den, &ro, &images)?, &rel)?;
        Ok(super::proofs::translation_text(&ro, &num, &den))
    }
    /// The component as canonical text (several lines).
    pub fn text(&self) -> String {
        let mut out = format!(
            "{}\n  rotations (descended): [{}]\n  rotations (original): [{}]\n  dimension {} + {} = {}, rank {}, real: {}, through BP: {}, holes: {}\n  real point (descended): {}\n  chart: {}: q' = ({})\n  {}\n  original: {}\n  proof: {}",
            self.name,
            self.rotations.join(", "),
            self.rotations_original.join(", "),
            self.rotation_dimension,
            self.translation_dimension,
            self.dimension,
            self.rank,
            if self.real { "yes" } else { "not shown" },
            if self.through_bp { "yes" } else { "no" },
            self.holes,
            self.real_point,
            self.chart,
            self.proof.chart.q.iter().map(|p| self.proof.chart.ring.fmt_elem(p)).collect::<Vec<_>>().join(", "),
            self.translation_text(),
            self.translation_original_text().unwrap_or_else(|e| format!("b: {e}")),
            self.proof_text(),
        );
        out.push_str(match self.absolutely_prime {
            Some(true) => "\n  absolutely prime (a linear space or a smooth conic): one component over Q(sqrt(2)) too",
            Some(false) => "\n  NOT absolutely prime (a singular conic)",
            None => "\n  absolute primality not decided (shape not handled)",
        });
        if let Some((pt, ok)) = &self.sample {
            let what = if *ok {
                "the twelve conditions hold exactly in Q(sqrt(2))"
            } else {
                "some of the twelve conditions do not hold in Q(sqrt(2))"
            };
            out.push_str(&format!("\n  sampled point {pt}: {what}"));
        }
        if !self.certified {
            out.push_str("\n  prime not certified");
        }
        out
    }
    /// One sentence on the proof.
    pub fn proof_text(&self) -> String {
        let p = &self.proof;
        let how = if p.chart.ideal.is_empty() { "identically" } else { "modulo the prime and sqrt2^2 - 2" };
        let bad: Vec<&str> = p.residuals.iter().filter(|(_, r)| !r.is_zero()).map(|(n, _)| n.as_str()).collect();
        if p.holds() {
            format!("the six descended rows and all twelve original residuals vanish {how} (b = D*b')")
        } else {
            format!(
                "the proof does not hold (rank exact: {}, rows vanish: {}, nonzero residuals: [{}])",
                p.rank_exact,
                p.rows_vanish,
                bad.join(", ")
            )
        }
    }
}

/// The analysis of one box with half-sizes in Q(√2) by descent.
#[derive(Clone, Debug)]
pub struct DescentAnalysis<Q: RationalField> {
    /// The half-sizes, each p + q·√2.
    pub half: [Sqrt2Size<Q::Elem>; 3],
    /// The descent (model over Q, the check).
    pub descent: Descent<Q>,
    /// The factored minors of the descended model (`None` when the
    /// descent fails: nothing is analysed then).
    pub minors: Option<FactoredMinors<Q::Elem>>,
    /// The case analysis of the descended model.
    pub cases: Option<CaseAnalysis<Q::Elem>>,
    /// The components with their proofs.
    pub components: Vec<DescentComponent<Q>>,
}

impl<Q: RationalField> DescentAnalysis<Q> {
    /// Whether the descent identity holds.
    pub fn descent_holds(&self) -> bool {
        self.descent.check.holds()
    }
    /// Whether everything is proved: the descent identity (det T ≠ 0,
    /// det D ≠ 0), the minors' factorisations certified, every kept prime
    /// and hole certified, every discarded piece only-origin (n2′ in it, or
    /// a certificate rechecked), every kept one with an exact real point,
    /// every component proved ([`DescentComponent::proved`]: its proof,
    /// its sampled check, its absolute primality).
    pub fn proved(&self) -> bool {
        let (Some(minors), Some(cases)) = (&self.minors, &self.cases) else { return false };
        self.descent_holds()
            && minors.certified()
            && cases.certified
            && cases.reality_decided(&self.descent.model).unwrap_or(false)
            && self.components.iter().all(|c| c.proved())
    }
    /// Why [`Self::proved`] fails, one reason a line (empty when proved):
    /// for a family's finding or an `open` verdict's explanation.
    pub fn unproved_reasons(&self) -> Vec<String> {
        let mut out = Vec::new();
        if !self.descent_holds() {
            out.push(self.descent.check.text());
        }
        let (Some(minors), Some(cases)) = (&self.minors, &self.cases) else {
            out.push("not analysed".into());
            return out;
        };
        if !minors.certified() {
            out.push("a factorisation of the minors is not certified".into());
        }
        if !cases.certified {
            out.push("a kept prime or hole is not certified prime".into());
        }
        let r = &self.descent.model.ring;
        for p in cases.reality_unknown() {
            out.push(format!("reality not decided (no real point found, none shown absent): {}", p.prime.to_text(r)));
        }
        for c in self.components.iter().filter(|c| !c.proved()) {
            out.push(format!("{}: {}", c.name, c.proof_text()));
        }
        out
    }
    /// The box as text: `(p + q*sqrt(2), …)`.
    pub fn box_text(&self) -> String {
        let k = self.descent.model.ring.coeff();
        let one = |[p, q]: &Sqrt2Size<Q::Elem>| -> String {
            match (k.is_zero(p), k.is_zero(q)) {
                (_, true) => k.fmt_elem(p),
                (true, false) if k.is_one(q) => "sqrt(2)".into(),
                (true, false) => format!("{}*sqrt(2)", k.fmt_elem(q)),
                (false, false) => format!("{} + {}*sqrt(2)", k.fmt_elem(p), k.fmt_elem(q)),
            }
        };
        format!("({})", self.half.iter().map(one).collect::<Vec<_>>().join(", "))
    }
    /// One line for a family's finding: the box, the count of components
    /// grouped by (rotation + translation dimension, rank, through BP) in
    /// the order of the case analysis, and whether everything is proved.
    pub fn summary(&self) -> String {
        let mut groups: Vec<((usize, usize, usize, bool), usize)> = Vec::new();
        for c in &self.components {
            let key = (c.rotation_dimension, c.translation_dimension, c.rank, c.through_bp);
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, n)) => *n += 1,
                None => groups.push((key, 1)),
            }
        }
        let parts: Vec<String> = groups
            .iter()
            .map(|((r, t, rank, bp), n)| {
                format!("{n} of dimension {r} + {t}, rank {rank}{}", if *bp { ", through BP" } else { "" })
            })
            .collect();
        if self.cases.is_none() {
            return format!("box {}: the descent does not hold", self.box_text());
        }
        format!(
            "box {} (descended to Q): {} components ({}); every obligation holds: {}",
            self.box_text(),
            self.components.len(),
            parts.join("; "),
            self.proved()
        )
    }
    /// The finding as canonical text: the box, the descent, the
    /// components, the discarded pieces, the verdict.
    pub fn text(&self) -> String {
        let names = descended_names(self.descent.axis);
        let scaled: Vec<String> = (0..3)
            .filter(|&j| j != self.descent.axis)
            .map(|j| format!("{} = {}/sqrt(2)", names[j + 1], ["x", "y", "z"][j]))
            .collect();
        let mut out = format!(
            "box with half-sizes {} over Q(sqrt(2)), descended to Q in ({}) with {}, translations b = D*b'\n{}\n",
            self.box_text(),
            names.join(", "),
            scaled.join(", "),
            self.descent.check.text()
        );
        match &self.cases {
            None => out.push_str("not analysed (the descent does not hold)\n"),
            Some(cases) => {
                out.push_str(&format!("{} components:\n", self.components.len()));
                for (i, c) in self.components.iter().enumerate() {
                    out.push_str(&format!("{}. {}\n", i + 1, c.text()));
                }
                let r = &self.descent.model.ring;
                let only: usize = cases.discarded.iter().filter(|(_, p)| p.reality == Reality::OnlyOrigin).count();
                out.push_str(&format!("discarded: {} pieces with n2' in the prime (no real rotation)", only));
                let certified: Vec<String> = cases
                    .discarded
                    .iter()
                    .filter_map(|(_, p)| match &p.reality {
                        Reality::Absent(c) => Some(format!("{} ({})", p.prime.to_text(r), c.text(r))),
                        _ => None,
                    })
                    .collect();
                if !certified.is_empty() {
                    out.push_str(&format!("; no real point but q = 0 by a certificate on {}", certified.join(", ")));
                }
                let unknown: Vec<String> = cases.reality_unknown().iter().map(|p| p.prime.to_text(r)).collect();
                if !unknown.is_empty() {
                    out.push_str(&format!("; reality not decided on {}", unknown.join(", ")));
                }
                out.push('\n');
                if let Some(m) = &self.minors {
                    out.push_str(&format!("minors certified: {}\n", m.certified()));
                }
            }
        }
        out.push_str(&format!("every obligation holds: {}\n", self.proved()));
        out
    }
}

/// A generator of the descended ring in the original coordinates: each
/// scaled coordinate X ↦ s·x/2 (x/√2), reduced modulo s² − 2, integral and
/// primitive with a positive leading coefficient.
fn to_original<Q: RationalField>(model: &LinearModel<Q>, axis: usize, g: &Poly<Q::Elem>) -> Result<String> {
    let k = model.ring.coeff();
    let ro = PolyRing::new(k.clone(), &["w", "x", "y", "z", SQRT2], Order::Grevlex)?;
    let s = ro.gen(4);
    let half_s = ro.scale(&s, &k.from_ratio(1, 2)?);
    let images: Vec<Poly<Q::Elem>> =
        (0..4).map(|i| if i == 0 || i - 1 == axis { ro.gen(i) } else { ro.mul(&half_s, &ro.gen(i)) }).collect();
    let rel = [s_relation(&ro)];
    let mut p = normal_form(&ro, &model.ring.substitute(g, &ro, &images)?, &rel)?;
    // A multiple of s (every term has s): divide by s, a unit of K (times s/2).
    if p.terms().iter().all(|(m, _)| ro.exp(*m, 4) > 0) {
        p = normal_form(&ro, &ro.mul(&p, &half_s), &rel)?;
    }
    let mut l = k.one();
    for (_, c) in p.terms() {
        l = k.lcm_int(&l, &k.numer_denom(c).1);
    }
    let p = ro.scale(&p, &l);
    let mut c = ro.content(&p);
    if k.sign(&ro.leading_coeff(&p)) == Ordering::Less {
        c = k.neg(&c);
    }
    let p = if k.is_zero(&c) { p } else { ro.scale(&p, &k.inv(&c)?) };
    Ok(ro.fmt_elem(&p))
}

/// The chart with its quaternion coordinates named as in the descended
/// ring (x ↦ X for a scaled coordinate; [`super::chart_of`] names them
/// w, x, y, z).
fn renamed<Q: RationalField>(chart: Chart<Q>, axis: usize) -> Result<Chart<Q>> {
    let r = &chart.ring;
    let d = descended_names(axis);
    let names: Vec<&str> = r
        .vars()
        .iter()
        .map(|v| match ["w", "x", "y", "z"].iter().position(|n| n == v) {
            Some(i) => d[i],
            None => v.as_str(),
        })
        .collect();
    let ring = PolyRing::new(r.coeff().clone(), &names, r.order())?;
    let gens: Vec<Poly<Q::Elem>> = (0..r.nvars()).map(|i| ring.gen(i)).collect();
    let map = |p: &Poly<Q::Elem>| r.substitute(p, &ring, &gens);
    let q = [map(&chart.q[0])?, map(&chart.q[1])?, map(&chart.q[2])?, map(&chart.q[3])?];
    let ideal = chart.ideal.iter().map(map).collect::<Result<Vec<_>>>()?;
    let frames = chart.frames.map(map)?;
    Ok(Chart { ring, q, frames, ideal, free: chart.free, rank: chart.rank, conic: chart.conic })
}

/// Whether the prime (reduced basis `basis`) is absolutely prime by its
/// shape, so prime over Q(√2) too (its component over Q is one
/// component over K): generated by linear forms (a linear space), or by
/// linear forms and one quadratic form in the three other coordinates
/// whose Gram determinant is nonzero (a smooth conic). `None` for other
/// shapes (not decided here).
pub fn absolutely_prime<Q: RationalField>(r: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Result<Option<bool>> {
    let k = r.coeff();
    let nonlinear: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| r.degree(g) != Some(1)).collect();
    match nonlinear.as_slice() {
        [] => Ok(Some(true)),
        [f] => {
            let lead: Vec<usize> = basis
                .iter()
                .filter(|g| r.degree(g) == Some(1))
                .filter_map(|g| (0..r.nvars()).find(|&i| r.exp(g.terms()[0].0, i) == 1))
                .collect();
            let free: Vec<usize> = (0..r.nvars()).filter(|i| !lead.contains(i)).collect();
            let homogeneous = f.terms().iter().all(|(m, _)| r.exps(*m).iter().sum::<u32>() == 2);
            if free.len() != 3 || !homogeneous || free.iter().all(|&i| r.degree_in(f, i).unwrap_or(0) == 0) {
                return Ok(None);
            }
            // Gram matrix: ∂²f/∂u_i∂u_j (twice the form's matrix).
            let mut g = Vec::new();
            for &i in &free {
                let di = r.derivative(f, i);
                let mut row = Vec::new();
                for &j in &free {
                    let dij = r.derivative(&di, j);
                    row.push(r.as_constant(&dij).unwrap_or_else(|| k.zero()));
                }
                g.push(row);
            }
            let gm = Matrix::from_rows(g)?;
            Ok(Some(!k.is_zero(&det(k, &gm)?)))
        }
        _ => Ok(None),
    }
}

/// The component of one stratum component of the descended model.
fn component<Q: RationalField>(
    model: &LinearModel<Q>,
    half: &[Sqrt2Size<Q::Elem>; 3],
    axis: usize,
    c: &StratumComponent<Q::Elem>,
    index: usize,
) -> Result<DescentComponent<Q>> {
    let r = &model.ring;
    let k = r.coeff();
    let p = &c.piece.prime;
    // The chart of the box pipeline: it depends only on the prime and the
    // rank (its half-sizes, those of the mechanism passed, are not used).
    let chart = renamed(super::chart_of(model, &Mechanism::cube(), c)?, axis)?;
    let kind = if !chart.ideal.is_empty() {
        "normal form modulo the prime".to_string()
    } else if chart.conic.is_some() {
        let f = p.basis.iter().find(|g| r.degree(g) != Some(1)).map(|g| r.fmt_elem(g)).unwrap_or_default();
        format!("conic parameterisation of {f} = 0 by the lines through a rational point")
    } else {
        "linear parameterisation".to_string()
    };
    let proof = prove_descended(model, &chart, half, axis)?;
    let bp = [k.one(), k.zero(), k.zero(), k.zero()];
    let mut through_bp = true;
    for g in &p.basis {
        through_bp &= k.is_zero(&r.eval(g, &bp)?);
    }
    let rotation_dimension = p.dimension.saturating_sub(1);
    Ok(DescentComponent {
        name: shape_name(r, &p.basis, p.dimension, c.rank),
        rotations: p.basis.iter().map(|g| r.fmt_elem(g)).collect(),
        rotations_original: p.basis.iter().map(|g| to_original(model, axis, g)).collect::<Result<_>>()?,
        rotation_dimension,
        translation_dimension: 3 - c.rank,
        dimension: rotation_dimension + 3 - c.rank,
        rank: c.rank,
        real: matches!(c.piece.reality, Reality::Point(_)),
        real_point: c.piece.reality_text(),
        through_bp,
        certified: p.certified && c.holes.iter().all(|h| h.prime.certified),
        holes: c.holes.len(),
        absolutely_prime: absolutely_prime(r, &p.basis)?,
        chart: kind,
        sample: sample_check(&proof, half, axis, 0xD5C3_0000 + index as u64)?,
        proof,
        axis,
    })
}

/// The analysis of the box with half-sizes `half` (each p + q·√2) by the
/// descent along `axis`: the descent checked ([`descend`]); where it
/// holds, the factored minors and the case analysis of the descended
/// model within `budget`, and a proof on every component. Where it fails
/// nothing further is computed and [`DescentAnalysis::proved`] is false.
pub fn analyse_descent<Q: RationalField>(
    coeff: Q,
    half: &[Sqrt2Size<Q::Elem>; 3],
    axis: usize,
    budget: &ManifoldBudget,
) -> Result<DescentAnalysis<Q>> {
    let descent = descend(coeff, half, axis)?;
    if !descent.check.holds() {
        return Ok(DescentAnalysis { half: half.clone(), descent, minors: None, cases: None, components: Vec::new() });
    }
    let model = &descent.model;
    let minors = budget.minors(model)?;
    let cases = budget.cases(model)?;
    let components = cases
        .components
        .iter()
        .enumerate()
        .map(|(i, c)| component(model, half, axis, c, i))
        .collect::<Result<Vec<_>>>()?;
    Ok(DescentAnalysis { half: half.clone(), descent, minors: Some(minors), cases: Some(cases), components })
}

/// The box (√2, √2, 1) with the size 1 on `axis` (0, 1, 2; the other two
/// half-sizes √2), analysed by [`analyse_descent`]: B03's special box
/// a1 = a2, a1² = 2·a3² and its permutations.
pub fn analyse_sqrt2_box<Q: RationalField>(
    axis: usize,
    coeff: Q,
    budget: &ManifoldBudget,
) -> Result<DescentAnalysis<Q>> {
    if axis > 2 {
        return Err(Error::Unsupported { what: format!("axis {axis} (the axis is 0, 1 or 2)") });
    }
    let half = sqrt2_half_sizes(&coeff, axis);
    analyse_descent(coeff, &half, axis, budget)
}

/// An exact check at a seeded random rational point of a rational chart
/// (an empty ideal), independent of the polynomial residuals: in the
/// number field Q(√2) ([`crate::field::NumberField::sqrt`]), the rotation R(q) of the
/// original quaternion q = (w, D·X) by the Euler–Rodrigues formula written
/// out here, the translation b = D·b′, the moved vertices
/// Q′i = R·Qi + b, and then directly the six coplanarities
/// det[Ps − Pr, Q′t − Pr, Q′u − Pr] = 0 and the six edge lengths
/// |Q′t − Q′u| = |Qt − Qu|. The point as text and whether all twelve
/// hold; `None` for a normal-form chart (or when 32 tries all hit a
/// zero denominator).
pub fn sample_check<Q: RationalField>(
    proof: &DescentProof<Q>,
    half: &[Sqrt2Size<Q::Elem>; 3],
    axis: usize,
    seed: u64,
) -> Result<Option<(String, bool)>> {
    use crate::field::NumberField;
    let Some(points) = super::chart_points(&proof.chart, seed) else {
        return Ok(None);
    };
    let (r, k) = (&proof.chart.ring, proof.chart.ring.coeff());
    let kf = NumberField::sqrt(k.clone(), 2)?;
    let lift = |c: &Q::Elem| kf.from_base(c.clone());
    let s = kf.gen();
    let d: Vec<Vec<Q::Elem>> = (0..3).map(|j| if j == axis { kf.one() } else { s.clone() }).collect();
    let h: Vec<Vec<Q::Elem>> = half.iter().map(|[p, q]| kf.add(&lift(p), &kf.mul(&lift(q), &s))).collect();
    for pt in points {
        let den = r.eval(&proof.den, &pt)?;
        if k.is_zero(&den) {
            continue;
        }
        let qd: Vec<Q::Elem> = proof.chart.q.iter().map(|p| r.eval(p, &pt)).collect::<Result<_>>()?;
        let [w, x, y, z]: [Vec<Q::Elem>; 4] =
            std::array::from_fn(|i| if i == 0 { lift(&qd[0]) } else { kf.mul(&d[i - 1], &lift(&qd[i])) });
        let n2 = [&w, &x, &y, &z].iter().fold(kf.zero(), |acc, c| kf.add(&acc, &kf.mul(c, c)));
        if kf.is_zero(&n2) {
            continue;
        }
        let two = kf.from_base(k.from_i64(2));
        let sq = |a: &Vec<Q::Elem>| kf.mul(a, a);
        let p2 = |a: &Vec<Q::Elem>, b: &Vec<Q::Elem>| kf.mul(&two, &kf.mul(a, b));
        let m = [
            [
                kf.sub(&kf.add(&sq(&w), &sq(&x)), &kf.add(&sq(&y), &sq(&z))),
                kf.sub(&p2(&x, &y), &p2(&w, &z)),
                kf.add(&p2(&x, &z), &p2(&w, &y)),
            ],
            [
                kf.add(&p2(&x, &y), &p2(&w, &z)),
                kf.sub(&kf.add(&sq(&w), &sq(&y)), &kf.add(&sq(&x), &sq(&z))),
                kf.sub(&p2(&y, &z), &p2(&w, &x)),
            ],
            [
                kf.sub(&p2(&x, &z), &p2(&w, &y)),
                kf.add(&p2(&y, &z), &p2(&w, &x)),
                kf.sub(&kf.add(&sq(&w), &sq(&z)), &kf.add(&sq(&x), &sq(&y))),
            ],
        ];
        let b: Vec<Vec<Q::Elem>> = (0..3)
            .map(|j| Ok(kf.mul(&d[j], &lift(&k.div(&r.eval(&proof.num[j], &pt)?, &den)?))))
            .collect::<Result<_>>()?;
        let p_vertex = |i: usize| -> Vec<Vec<Q::Elem>> {
            (0..3).map(|c| kf.mul(&kf.from_base(k.from_i64(super::geometry::SIGNS[i - 1][c])), &h[c])).collect()
        };
        let q_vertex = |i: usize| -> Vec<Vec<Q::Elem>> { p_vertex(i).iter().map(|c| kf.neg(c)).collect() };
        let moved = |i: usize| -> Result<Vec<Vec<Q::Elem>>> {
            let qv = q_vertex(i);
            (0..3)
                .map(|row| {
                    let mut acc = kf.zero();
                    for c in 0..3 {
                        acc = kf.add(&acc, &kf.mul(&m[row][c], &qv[c]));
                    }
                    Ok(kf.add(&kf.div(&acc, &n2)?, &b[row]))
                })
                .collect()
        };
        let sub = |a: &[Vec<Q::Elem>], b: &[Vec<Q::Elem>]| -> Vec<Vec<Q::Elem>> {
            (0..3).map(|c| kf.sub(&a[c], &b[c])).collect()
        };
        let det3 = |a: &[Vec<Q::Elem>], b: &[Vec<Q::Elem>], c: &[Vec<Q::Elem>]| {
            let minor = |i: usize, j: usize| kf.sub(&kf.mul(&b[i], &c[j]), &kf.mul(&b[j], &c[i]));
            kf.add(&kf.sub(&kf.mul(&a[0], &minor(1, 2)), &kf.mul(&a[1], &minor(0, 2))), &kf.mul(&a[2], &minor(0, 1)))
        };
        let dot = |a: &[Vec<Q::Elem>], b: &[Vec<Q::Elem>]| {
            (0..3).fold(kf.zero(), |acc, c| kf.add(&acc, &kf.mul(&a[c], &b[c])))
        };
        let mech = Mechanism::cube();
        let mut ok = true;
        for e in mech.edge_pairs() {
            let pr = p_vertex(e.r);
            let edge = sub(&p_vertex(e.s), &pr);
            ok &= kf.is_zero(&det3(&edge, &sub(&moved(e.t)?, &pr), &sub(&moved(e.u)?, &pr)));
        }
        for (t, u) in mech.edges() {
            let dm = sub(&moved(t)?, &moved(u)?);
            let d0 = sub(&q_vertex(t), &q_vertex(u));
            ok &= kf.is_zero(&kf.sub(&dot(&dm, &dm), &dot(&d0, &d0)));
        }
        return Ok(Some((super::point_text(r, &pt), ok)));
    }
    Ok(None)
}
