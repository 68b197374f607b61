//! The constraint system of Section 4.2, derived from the geometry: in
//! Q[x1, y1, z1, …, x4, y4, z4] (the coordinates of the moved Q), six
//! coplanarity conditions det[Ps − Pr, Qt − Pr, Qu − Pr] = 0 and six
//! edge-length conditions |Qt − Qu|² − 8 = 0 (Tarnai's twelve equations).
//! For any mechanism ([`derive_for`], issue #23) the ring has the 3m
//! coordinates of the m vertices of Q, one coplanarity condition per edge
//! pair and one length condition per edge of Q.
//!
//! Canonical form: each condition is a [`Poly`] in canonical form, named
//! after its edge pair or edge; nothing is typed in, every coefficient comes
//! from the determinant of the frame coordinates of a [`Mechanism`] (the
//! paper's cube by default, [`derive`]; any box by [`derive_for`]). A
//! scaled variant carries one more variable `sc` (the frame scale
//! s = a/(2√2) of Eq. (4)).

use super::frames::EdgePair;
use super::linkage::Mechanism;
use super::{det_cols, sub3, Identity};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::poly::{Order, Poly, PolyRing, ProductItem};

/// The names of the twelve coordinates of the moved Q, in ring order.
pub const Q_VARS: [&str; 12] = ["x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "x4", "y4", "z4"];

/// The name of the scale variable of the scaled system (Eq. (4), claim C12).
pub const SCALE_VAR: &str = "sc";

/// One named condition of the system.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition<E> {
    /// `PrPs|QtQu coplanar` or `QtQu length`.
    pub name: String,
    /// The edge pair, for a coplanarity condition.
    pub pair: Option<EdgePair>,
    /// The polynomial that must vanish.
    pub poly: Poly<E>,
}

/// The names of the 3m coordinates of the moved Q1..Qm: x1, y1, z1, …, xm,
/// ym, zm ([`Q_VARS`] for m = 4).
pub fn q_var_names(m: usize) -> Vec<String> {
    (1..=m).flat_map(|i| ["x", "y", "z"].map(|c| format!("{c}{i}"))).collect()
}

/// The derived conditions (twelve for a tetrahedral mechanism) and the ring they live in.
#[derive(Clone, Debug)]
pub struct ConstraintSystem<Q: RationalField> {
    /// Q[x1, …, zm] (and `sc` for the scaled system, as the last variable).
    pub ring: PolyRing<Q>,
    /// The coplanarity conditions, in the order of [`Mechanism::edge_pairs`].
    pub coplanarity: Vec<Condition<Q::Elem>>,
    /// The edge-length conditions, in the order of [`Mechanism::edges`].
    pub lengths: Vec<Condition<Q::Elem>>,
    /// Whether the frames carry the symbolic scale `sc`.
    pub scaled: bool,
    /// The mechanism the conditions are derived from.
    pub mechanism: Mechanism,
}

impl<Q: RationalField> ConstraintSystem<Q> {
    /// All twelve conditions, coplanarity first.
    pub fn all(&self) -> impl Iterator<Item = &Condition<Q::Elem>> {
        self.coplanarity.iter().chain(self.lengths.iter())
    }
    /// The number of coordinates of the moved Q (3m), the variables before
    /// `sc`.
    pub fn ncoords(&self) -> usize {
        3 * self.mechanism.q_count()
    }
    /// The coordinates of Qi (1..=m) as variables of the ring.
    pub fn q_point(&self, i: usize) -> [Poly<Q::Elem>; 3] {
        std::array::from_fn(|c| self.ring.gen(3 * (i - 1) + c))
    }
    /// The coordinates of the fixed Pi (scaled by `sc` in the scaled system).
    pub fn p_point(&self, i: usize) -> [Poly<Q::Elem>; 3] {
        let v = self.mechanism.p(i);
        let k = self.ring.coeff();
        std::array::from_fn(|c| {
            let n = self.ring.constant(k.from_rational(&v[c]));
            if self.scaled {
                self.ring.mul(&n, &self.ring.gen(self.ncoords()))
            } else {
                n
            }
        })
    }
}

/// Derive the twelve conditions for the normalised cube (p = 2,
/// [`Mechanism::cube`]).
pub fn derive<Q: RationalField>(coeff: Q) -> Result<ConstraintSystem<Q>> {
    build(&Mechanism::cube(), coeff, false)
}

/// Derive the conditions of any mechanism (issue #23: two rigid frames
/// and k edge pairs, read from the value): coplanarity of each paired edge,
/// and every edge of Q keeping its length from the start pose.
pub fn derive_for<Q: RationalField>(mechanism: &Mechanism, coeff: Q) -> Result<ConstraintSystem<Q>> {
    build(mechanism, coeff, false)
}

/// Derive the twelve conditions for frames scaled by the variable `sc`:
/// Pi → sc·Pi, edge length² 8·sc² (Eq. (4)).
pub fn derive_scaled<Q: RationalField>(coeff: Q) -> Result<ConstraintSystem<Q>> {
    build(&Mechanism::cube(), coeff, true)
}

/// [`derive_scaled`] for `mechanism` (the cube with another rotation model
/// in the mutation tests).
pub fn derive_scaled_for<Q: RationalField>(mechanism: &Mechanism, coeff: Q) -> Result<ConstraintSystem<Q>> {
    build(mechanism, coeff, true)
}

fn build<Q: RationalField>(mechanism: &Mechanism, coeff: Q, scaled: bool) -> Result<ConstraintSystem<Q>> {
    let mut names: Vec<String> = q_var_names(mechanism.q_count());
    if scaled {
        names.push(SCALE_VAR.into());
    }
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let ring = PolyRing::new(coeff, &names, Order::Grevlex)?;
    let mut sys =
        ConstraintSystem { ring, coplanarity: Vec::new(), lengths: Vec::new(), scaled, mechanism: mechanism.clone() };
    let r = &sys.ring;
    let mut cop = Vec::new();
    for &pair in mechanism.edge_pairs() {
        let pr = sys.p_point(pair.r);
        let edge = sub3(r, &sys.p_point(pair.s), &pr);
        let qt = sub3(r, &sys.q_point(pair.t), &pr);
        let qu = sub3(r, &sys.q_point(pair.u), &pr);
        cop.push(Condition {
            name: format!("{} coplanar", pair.name()),
            pair: Some(pair),
            poly: det_cols(r, &edge, &qt, &qu),
        });
    }
    let mut lens = Vec::new();
    for (t, u) in mechanism.edges() {
        let l2 = r.constant(r.coeff().from_rational(&mechanism.edge_length_squared(t, u)));
        let len2 = if scaled { r.mul(&l2, &r.pow(&r.gen(sys.ncoords()), 2)) } else { l2 };
        let d = sub3(r, &sys.q_point(t), &sys.q_point(u));
        let sq = super::dot3(r, &d, &d);
        lens.push(Condition { name: format!("Q{t}Q{u} length"), pair: None, poly: r.sub(&sq, &len2) });
    }
    sys.coplanarity = cop;
    sys.lengths = lens;
    Ok(sys)
}

/// The outcome of comparing a derived condition with its printed twin.
#[derive(Clone, Debug, PartialEq)]
pub enum Comparison<E> {
    /// `derived = factor · printed` with a nonzero rational factor.
    Proportional {
        /// The factor.
        factor: E,
    },
    /// Not proportional: `derived − c·printed` for the `c` that matches
    /// the leading coefficients (the whole `derived` when `printed` is 0).
    Differs {
        /// The difference.
        difference: Poly<E>,
    },
}

/// Whether `derived = c · printed` for a nonzero rational `c`; returns `c`.
pub fn compare_up_to_constant<Q: RationalField>(
    ring: &PolyRing<Q>,
    derived: &Poly<Q::Elem>,
    printed: &Poly<Q::Elem>,
) -> Option<Q::Elem> {
    match compare(ring, derived, printed) {
        Comparison::Proportional { factor } => Some(factor),
        Comparison::Differs { .. } => None,
    }
}

/// Compare `derived` with `printed` up to a nonzero rational factor, with
/// the difference when they are not proportional.
pub fn compare<Q: RationalField>(
    ring: &PolyRing<Q>,
    derived: &Poly<Q::Elem>,
    printed: &Poly<Q::Elem>,
) -> Comparison<Q::Elem> {
    let k = ring.coeff();
    let (Some((_, ld)), Some((_, lp))) = (ring.leading_term(derived), ring.leading_term(printed)) else {
        return Comparison::Differs { difference: ring.sub(derived, printed) };
    };
    let c = k.div(ld, lp).expect("leading coefficient is nonzero");
    let difference = ring.sub(derived, &ring.scale(printed, &c));
    if difference.is_zero() {
        Comparison::Proportional { factor: c }
    } else {
        Comparison::Differs { difference }
    }
}

/// Claim C02: the size of the system and its value at a point.
#[derive(Clone, Debug)]
pub struct PointCheck<E> {
    /// Number of equations (12 for a tetrahedral mechanism).
    pub equations: usize,
    /// Number of unknowns (3m: 12 for a tetrahedral mechanism).
    pub unknowns: usize,
    /// The value of each condition at the point, as a constant residual.
    pub checks: Vec<Identity<E>>,
}

impl<E> PointCheck<E> {
    /// Whether every condition vanishes at the point.
    pub fn holds(&self) -> bool {
        self.checks.iter().all(|c| c.holds())
    }
}

/// Claim C02: the number of equations and unknowns, and the value of each
/// condition at BP (Qi = −Pi, scale 1): all must be zero.
pub fn check_basic_position<Q: RationalField>(sys: &ConstraintSystem<Q>) -> Result<PointCheck<Q::Elem>> {
    let k = sys.ring.coeff();
    let m = &sys.mechanism;
    let mut point: Vec<Q::Elem> = (1..=m.q_count()).flat_map(|i| m.q(i).iter().map(|c| k.from_rational(c))).collect();
    if sys.scaled {
        point.push(k.one());
    }
    check_point(sys, &point)
}

/// The value of every condition at a point (3m coordinates, and the scale
/// for the scaled system).
pub fn check_point<Q: RationalField>(sys: &ConstraintSystem<Q>, point: &[Q::Elem]) -> Result<PointCheck<Q::Elem>> {
    let mut checks = Vec::new();
    for c in sys.all() {
        let v = sys.ring.eval(&c.poly, point)?;
        checks.push(Identity {
            name: format!("{} at the point", c.name),
            residual: sys.ring.constant(v),
            witness: None,
        });
    }
    Ok(PointCheck { equations: sys.coplanarity.len() + sys.lengths.len(), unknowns: sys.ncoords(), checks })
}

/// The numerators of all twelve conditions at moved points Qi = Vi/den
/// (Vi polynomials of `target`), with `scale` the image of `sc` for the
/// scaled system: each condition f has degree ≤ 2 in the coordinates, so
/// den²·f(V/den) = Σ_d den^(2−d)·f_d(V) with f_d its part of degree d.
/// Returned in the order of [`ConstraintSystem::all`].
pub fn residuals<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    target: &PolyRing<Q>,
    points: &[[Poly<Q::Elem>; 3]],
    den: &Poly<Q::Elem>,
    scale: Option<&Poly<Q::Elem>>,
) -> Result<Vec<Poly<Q::Elem>>> {
    residuals_of(sys, sys.all(), target, points, den, scale)
}

/// [`residuals`] for a chosen subset of the conditions (for example the
/// six coplanarity conditions, which alone involve the translation).
pub fn residuals_of<'a, Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    conditions: impl IntoIterator<Item = &'a Condition<Q::Elem>>,
    target: &PolyRing<Q>,
    points: &[[Poly<Q::Elem>; 3]],
    den: &Poly<Q::Elem>,
    scale: Option<&Poly<Q::Elem>>,
) -> Result<Vec<Poly<Q::Elem>>>
where
    Q::Elem: 'a,
{
    let nc = sys.ncoords();
    assert_eq!(points.len() * 3, nc, "one point per vertex of Q");
    let mut images: Vec<Poly<Q::Elem>> = points.iter().flat_map(|p| p.iter().cloned()).collect();
    if sys.scaled {
        images.push(scale.cloned().unwrap_or_else(|| target.one()));
    }
    let den2 = target.mul(den, den);
    let one = target.one();
    let den_pows = [&den2, den, &one];
    let mut out = Vec::new();
    for c in conditions {
        // Each term c·x_u·x_v (or c·x_u, or c) of a condition free of `sc`
        // is one product den^(2−d)·c·V_u·V_v of the sum, accumulated at once.
        let mut items: Vec<ProductItem<'_, Q::Elem>> = Vec::with_capacity(c.poly.nterms());
        let mut plain = true;
        for (m, coef) in c.poly.terms() {
            let mut factors: Vec<&Poly<Q::Elem>> = Vec::with_capacity(2);
            for (v, image) in images.iter().enumerate() {
                let e = sys.ring.exp(*m, v);
                if e > 0 && v >= nc {
                    plain = false;
                }
                for _ in 0..e {
                    factors.push(image);
                }
            }
            assert!(factors.len() <= 2 || !plain, "conditions have degree at most 2 in the coordinates");
            if !plain {
                break;
            }
            let item = match factors.as_slice() {
                [] => (coef.clone(), &den2, &one),
                [u] => (coef.clone(), *u, den),
                [u, v] => (coef.clone(), *u, *v),
                _ => unreachable!("checked above"),
            };
            items.push(item);
        }
        if plain {
            out.push(target.try_sum_of_products(&items)?);
            continue;
        }
        let mut parts: [Vec<(Vec<u32>, Q::Elem)>; 3] = Default::default();
        for (m, coef) in c.poly.terms() {
            let e = sys.ring.exps(*m);
            let d: u32 = e[..nc].iter().sum();
            assert!(d <= 2, "conditions have degree at most 2 in the coordinates");
            parts[d as usize].push((e, coef.clone()));
        }
        let mut acc = Poly::zero();
        for (d, terms) in parts.into_iter().enumerate() {
            if terms.is_empty() {
                continue;
            }
            let f = sys.ring.from_terms(terms)?;
            let v = sys.ring.substitute(&f, target, &images)?;
            acc = target.add(&acc, &target.try_mul(&v, den_pows[d])?);
        }
        out.push(acc);
    }
    Ok(out)
}

/// One printed coplanarity equation matched with its derived twin.
#[derive(Clone, Debug, PartialEq)]
pub struct PrintedMatch<E> {
    /// The printed label, for example `1a`.
    pub label: String,
    /// The derived condition with the same Q vertices (by variable support),
    /// if there is one.
    pub derived: Option<String>,
    /// The comparison (`Differs` with the printed polynomial itself when no
    /// derived condition matches).
    pub comparison: Comparison<E>,
}

/// The Q vertices (1..=m) whose coordinates occur in `p`.
fn q_support<Q: RationalField>(sys: &ConstraintSystem<Q>, p: &Poly<Q::Elem>) -> Vec<usize> {
    let mut used = vec![false; sys.mechanism.q_count()];
    for (m, _) in p.terms() {
        for (v, u) in used.iter_mut().enumerate() {
            if (0..3).any(|c| sys.ring.exp(*m, 3 * v + c) > 0) {
                *u = true;
            }
        }
    }
    (0..used.len()).filter(|&i| used[i]).map(|i| i + 1).collect()
}

/// Claim C01: match each printed equation with the derived coplanarity
/// condition on the same pair of Q vertices and compare them up to a
/// nonzero constant factor.
pub fn match_printed<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    printed: &[(String, Poly<Q::Elem>)],
) -> Vec<PrintedMatch<Q::Elem>> {
    printed
        .iter()
        .map(|(label, p)| {
            let support = q_support(sys, p);
            let twin = sys.coplanarity.iter().find(|c| c.pair.is_some_and(|e| support == vec![e.t, e.u]));
            match twin {
                Some(c) => PrintedMatch {
                    label: label.clone(),
                    derived: Some(c.name.clone()),
                    comparison: compare(&sys.ring, &c.poly, p),
                },
                None => PrintedMatch {
                    label: label.clone(),
                    derived: None,
                    comparison: Comparison::Differs { difference: p.clone() },
                },
            }
        })
        .collect()
}

/// The system derived with the Q labels permuted: vertex Qi sits at the BP
/// corner of Q`perm[i-1]` (a negative variant: swapped labels).
pub fn derive_with_q_labels<Q: RationalField>(
    coeff: Q,
    perm: [usize; 4],
) -> Result<(ConstraintSystem<Q>, Vec<Q::Elem>)> {
    let sys = derive(coeff)?;
    let k = sys.ring.coeff();
    let m = &sys.mechanism;
    let point = perm.iter().flat_map(|&j| m.q(j).iter().map(|c| k.from_rational(c))).collect();
    Ok((sys, point))
}
