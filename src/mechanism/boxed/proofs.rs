//! Proofs on one component of a box's configuration space (issue #12 §3):
//! the translation derived on the component and substituted, with the
//! component's rotation, into all twelve conditions of
//! [`super::geometry::residuals`].
//!
//! A component is given on a *chart*: a ring S, the quaternion q(S), the
//! frames with coordinates in S (a box's half-sizes h(S), or any
//! mechanism's vertices) and an ideal basis G (a Gröbner basis in S). Two kinds:
//!
//! - a rational parameterisation (G empty): the rotation ideal is linear,
//!   q is the linear parameterisation by its free coordinates, and every
//!   residual numerator must be the zero polynomial of S;
//! - a conic's rational parameterisation (G empty): the rotation ideal is
//!   linear forms and one irreducible quadric in the three remaining
//!   coordinates with a rational point p; q(t) is quadratic in one
//!   parameter t (the lines through p), and again every residual
//!   numerator must be the zero polynomial of S (the residuals are
//!   polynomial in t, so vanishing at every t is vanishing on the whole
//!   conic, p included by continuity);
//! - a normal-form chart (S = Q[w, x, y, z, s…], q = (w, x, y, z), G the
//!   component's prime): every residual numerator must reduce to zero
//!   modulo G (a Gröbner normal form), and the denominator must not.
//!
//! The translation: rank A = r generically on the component; an r×r minor
//! m of A (rows R, columns C) nonzero modulo G is chosen; the 3 − r other
//! coordinates of B = n2·b are free parameters s (the last variables of S
//! named in `free`), and Cramer's rule gives B_C; so b = num/den with
//! den = m·n2. Every (r+1)×(r+1) minor of A is checked to vanish modulo G
//! (so the translations form exactly a (3 − r)-dimensional family).

use super::geometry::{frame_residuals as residuals, frame_rows, Frames, LinearRow};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::matrix::{det, minors, Matrix};
use crate::mechanism::rotation::rotation;
use crate::mechanism::Vec3;
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::normal_form;
use crate::poly::print::to_latex;
use crate::poly::{Poly, PolyRing};

/// A component on a chart (see the module documentation).
#[derive(Clone, Debug)]
pub struct Chart<Q: RationalField> {
    /// The ring S.
    pub ring: PolyRing<Q>,
    /// q(S).
    pub q: [Poly<Q::Elem>; 4],
    /// The mechanism's frames with coordinates in S (a box's from its
    /// half-sizes, [`Frames::of_box`]; any mechanism's from its vertices).
    pub frames: Frames<Q::Elem>,
    /// The ideal basis G (empty for a rational parameterisation).
    pub ideal: Vec<Poly<Q::Elem>>,
    /// The variables of S that are the free translation parameters s.
    pub free: Vec<usize>,
    /// The generic rank of A on the component.
    pub rank: usize,
    /// For a conic's rational parameterisation (G empty, q quadratic in
    /// the parameter t): the conic and its rational point, as text;
    /// `None` for a linear parameterisation or a normal-form chart.
    pub conic: Option<String>,
}

/// How a component was proved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Method {
    /// Residual numerators identically zero under a rational
    /// parameterisation.
    Identity,
    /// Residual numerators reduced to zero modulo the prime (Gröbner
    /// normal form).
    NormalForm,
}

/// A translation b = num/den as text `b = (N1, N2, N3) / (D)` (the
/// canonical text of every derived translation of the box).
pub fn translation_text<Q: RationalField>(r: &PolyRing<Q>, num: &Vec3<Q::Elem>, den: &Poly<Q::Elem>) -> String {
    format!("b = ({}, {}, {}) / ({})", r.fmt_elem(&num[0]), r.fmt_elem(&num[1]), r.fmt_elem(&num[2]), r.fmt_elem(den))
}

/// The same translation in LaTeX: `b = \frac{1}{D}(N1, N2, N3)`.
pub fn translation_latex<Q: RationalField>(r: &PolyRing<Q>, num: &Vec3<Q::Elem>, den: &Poly<Q::Elem>) -> String {
    format!(
        "b = \\frac{{1}}{{{}}}\\left({}, {}, {}\\right)",
        to_latex(r, den),
        to_latex(r, &num[0]),
        to_latex(r, &num[1]),
        to_latex(r, &num[2])
    )
}

/// The derived translation and the proof on one chart.
#[derive(Clone, Debug)]
pub struct ComponentProof<Q: RationalField> {
    /// The chart.
    pub chart: Chart<Q>,
    /// The proof method.
    pub method: Method,
    /// b = num/den (reduced modulo G, and by the common gcd when G is
    /// empty).
    pub num: Vec3<Q::Elem>,
    /// The denominator (nonzero modulo G).
    pub den: Poly<Q::Elem>,
    /// The rows and columns of the minor used.
    pub minor: (Vec<usize>, Vec<usize>),
    /// The twelve residuals after reduction (all must be zero).
    pub residuals: Vec<(String, Poly<Q::Elem>)>,
    /// Whether every (r+1)×(r+1) minor of A vanishes modulo G.
    pub rank_exact: bool,
}

impl<Q: RationalField> ComponentProof<Q> {
    /// Whether the proof holds: every residual zero, the denominator
    /// nonzero modulo G, and the rank exact.
    pub fn holds(&self) -> bool {
        self.residuals.iter().all(|(_, p)| p.is_zero()) && !self.den.is_zero() && self.rank_exact
    }
    /// The translation as text `b = (N1, N2, N3) / (D)`.
    pub fn translation_text(&self) -> String {
        translation_text(&self.chart.ring, &self.num, &self.den)
    }
    /// The translation in LaTeX: `b = \frac{1}{D}(N1, N2, N3)`.
    pub fn translation_latex(&self) -> String {
        translation_latex(&self.chart.ring, &self.num, &self.den)
    }
    /// The quaternion as text `q = (…)`.
    pub fn quaternion_text(&self) -> String {
        let r = &self.chart.ring;
        format!("q = ({})", self.chart.q.iter().map(|p| r.fmt_elem(p)).collect::<Vec<_>>().join(", "))
    }
}

/// `p` reduced modulo the Gröbner basis `g` (itself when `g` is empty).
pub(crate) fn reduce<Q: RationalField>(
    ring: &PolyRing<Q>,
    p: &Poly<Q::Elem>,
    g: &[Poly<Q::Elem>],
) -> Result<Poly<Q::Elem>> {
    if g.is_empty() {
        Ok(p.clone())
    } else {
        normal_form(ring, p, g)
    }
}

/// The rank `k` of A on a chart, checked, and the minor Cramer's rule
/// uses: whether every (k+1)-minor of A (from `rows`) reduces to zero
/// modulo `g`, and the first k×k minor (rows, columns, value) that does
/// not (`None`: every one vanishes there).
pub(crate) type MinorChoice<E> = Option<(Vec<usize>, Vec<usize>, Poly<E>)>;

/// The numerator of B = n2·b by Cramer's rule on the rows `rs` and the
/// columns `cs` of A with nonzero minor `m`: B_F = m·s_F on the free
/// columns F (the chart's free translation variables `free`, in order),
/// B_C the determinants with rhs = c_R − A_{R,F}·s_F; the denominator is m.
pub(crate) fn cramer<Q: RationalField>(
    r: &PolyRing<Q>,
    rows: &[LinearRow<Q::Elem>],
    (rs, cs, m): (&[usize], &[usize], &Poly<Q::Elem>),
    free: &[usize],
) -> Result<Vec3<Q::Elem>> {
    let k = rs.len();
    let fcols: Vec<usize> = (0..3).filter(|c| !cs.contains(c)).collect();
    let mut bnum: Vec3<Q::Elem> = std::array::from_fn(|_| r.zero());
    for (j, &f) in fcols.iter().enumerate() {
        bnum[f] = r.mul(m, &r.gen(free[j]));
    }
    let rhs: Vec<Poly<Q::Elem>> = rs
        .iter()
        .map(|&i| {
            let mut v = rows[i].1.clone();
            for (j, &f) in fcols.iter().enumerate() {
                v = r.sub(&v, &r.mul(&rows[i].0[f], &r.gen(free[j])));
            }
            v
        })
        .collect();
    for (jj, &cj) in cs.iter().enumerate() {
        let sub = Matrix::from_fn(k, k, |i, j| if j == jj { rhs[i].clone() } else { rows[rs[i]].0[cs[j]].clone() });
        bnum[cj] = det(r, &sub)?;
    }
    Ok(bnum)
}

/// Divide `num` and `den` by the gcd of all four as polynomials (on a
/// rational chart the translation is their quotient; on a normal-form
/// chart the gcd of the normal forms divides den, so it is nonzero where
/// den is nonzero on the component).
pub(crate) fn cancel_gcd<Q: RationalField>(
    r: &PolyRing<Q>,
    num: &mut Vec3<Q::Elem>,
    den: &mut Poly<Q::Elem>,
) -> Result<()> {
    let mut all: Vec<Poly<Q::Elem>> = num.to_vec();
    all.push(den.clone());
    let gcd = gcd_list(r, &all);
    if !r.is_constant(&gcd) && !gcd.is_zero() {
        for p in num.iter_mut() {
            *p = r.exact_div(p, &gcd).ok_or(crate::error::Error::NotDivisible)?;
        }
        *den = r.exact_div(den, &gcd).ok_or(crate::error::Error::NotDivisible)?;
    }
    Ok(())
}

/// Scale `num` and `den` by one rational so that den's leading
/// coefficient is positive and every coefficient an integer with the least
/// common denominator cleared (the printed translation's canonical form);
/// nothing when den is zero.
fn normalise<Q: RationalField>(r: &PolyRing<Q>, num: &mut Vec3<Q::Elem>, den: &mut Poly<Q::Elem>) -> Result<()> {
    let k = r.coeff();
    let lc = r.leading_coeff(den);
    if k.is_zero(&k.numer_denom(&lc).0) {
        return Ok(());
    }
    let inv = k.inv(&lc)?;
    *den = r.scale(den, &inv);
    for p in num.iter_mut() {
        *p = r.scale(p, &inv);
    }
    // Clear the denominators of the coefficients again.
    let mut l = k.one();
    for p in num.iter().chain(std::iter::once(&*den)) {
        for (_, c) in p.terms() {
            l = k.lcm_int(&l, &k.numer_denom(c).1);
        }
    }
    *den = r.scale(den, &l);
    for p in num.iter_mut() {
        *p = r.scale(p, &l);
    }
    Ok(())
}

/// See [`MinorChoice`].
pub(crate) fn rank_and_minor<Q: RationalField>(
    r: &PolyRing<Q>,
    rows: &[LinearRow<Q::Elem>],
    k: usize,
    g: &[Poly<Q::Elem>],
) -> Result<(bool, MinorChoice<Q::Elem>)> {
    let a = Matrix::from_fn(rows.len(), 3, |i, j| rows[i].0[j].clone());
    let mut rank_exact = true;
    if k < 3 {
        for m in minors(r, &a, k + 1)? {
            if !reduce(r, m.value(), g)?.is_zero() {
                rank_exact = false;
                break;
            }
        }
    }
    for rs in subsets(rows.len(), k) {
        for cs in subsets(3, k) {
            let sub = Matrix::from_fn(k, k, |i, j| rows[rs[i]].0[cs[j]].clone());
            let m = if k == 0 { r.one() } else { det(r, &sub)? };
            if !reduce(r, &m, g)?.is_zero() {
                return Ok((rank_exact, Some((rs, cs, m))));
            }
        }
    }
    Ok((rank_exact, None))
}

/// The twelve residuals of the candidate translation b = num/den on
/// `chart`, reduced modulo its ideal: all zero iff the candidate satisfies
/// every condition on the component (the same check [`prove`] makes; for
/// the negative controls: a wrong translation is rejected here).
pub fn residuals_on<Q: RationalField>(
    chart: &Chart<Q>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Vec<(String, Poly<Q::Elem>)>> {
    residuals(&chart.ring, &chart.frames, &chart.q, num, den)
        .into_iter()
        .map(|(n, p)| Ok((n, reduce(&chart.ring, &p, &chart.ideal)?)))
        .collect()
}

/// Subsets of size k of 0..n, in lexicographic order.
pub(crate) fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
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
    go(0, n, k, &mut cur, &mut out);
    out
}

/// Derive the translation on `chart` and prove the twelve conditions (see
/// the module documentation). An error only from the arithmetic (an
/// exponent overflow); a chart with no nonzero r×r minor gives a proof
/// that does not hold (zero denominator).
pub fn prove<Q: RationalField>(chart: &Chart<Q>) -> Result<ComponentProof<Q>> {
    let r = &chart.ring;
    let g = &chart.ideal;
    let rows = frame_rows(r, &chart.frames, &chart.q);
    let k = chart.rank;
    // rank exact: every (rank+1)-minor of A vanishes modulo G.
    let (rank_exact, choice) = rank_and_minor(r, &rows, k, g)?;
    let rot = rotation(r, &chart.q);
    let Some((rs, cs, m)) = choice else {
        let res = residuals(r, &chart.frames, &chart.q, &std::array::from_fn(|_| r.zero()), &r.zero());
        return Ok(ComponentProof {
            chart: chart.clone(),
            method: if g.is_empty() { Method::Identity } else { Method::NormalForm },
            num: std::array::from_fn(|_| r.zero()),
            den: r.zero(),
            minor: (Vec::new(), Vec::new()),
            residuals: res,
            rank_exact,
        });
    };
    let bnum = cramer(r, &rows, (&rs, &cs, &m), &chart.free)?;
    // b = B/n2 = bnum/(m·n2).
    let mut den = r.mul(&m, &rot.n2);
    let mut num = bnum;
    if !g.is_empty() {
        for p in num.iter_mut() {
            *p = normal_form(r, p, g)?;
        }
        den = normal_form(r, &den, g)?;
    }
    // The common factor of the four polynomials divides den, so where den
    // is nonzero on V(G) (checked below) so is the factor, and b keeps its
    // values there; the residuals below are those of the shorter b.
    cancel_gcd(r, &mut num, &mut den)?;
    normalise(r, &mut num, &mut den)?;
    let mut res = Vec::new();
    for (name, p) in residuals(r, &chart.frames, &chart.q, &num, &den) {
        res.push((name, reduce(r, &p, g)?));
    }
    Ok(ComponentProof {
        chart: chart.clone(),
        method: if g.is_empty() { Method::Identity } else { Method::NormalForm },
        num,
        den: reduce(r, &den, g)?,
        minor: (rs, cs),
        residuals: res,
        rank_exact,
    })
}
