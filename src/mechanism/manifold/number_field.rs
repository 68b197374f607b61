//! The case analysis of claim C03 over a quadratic number field
//! K = Q(√d) (issue #23 item 2): a mechanism whose coordinates are
//! p + r·√d (p, r rational) is a mechanism over K, and its linear model
//! A(q)·B = c(q) has entries in K[w, x, y, z] = Q[w, x, y, z, s]/(s² − d).
//!
//! The object: a [`LinearModel`] over the ring Q[w, x, y, z, s] of
//! [`Quadratic::ring`] (block order q ≫ s, s = √d last), every entry
//! reduced modulo s² − d, n2 = w² + x² + y² + z². The one case analysis
//! by rank ([`by_rank`]) runs on it over the domain [`Quadratic`], so its
//! primes are primes over K (each with s² − d in its basis). Real points:
//! the mechanism is the one at the real embedding s = +√d; the exact real
//! point searches of [`strata::reality`] run on the ring with s (a point
//! of V(P) ⊂ R⁵ has s = ±√d), and a point found with s < 0 is a point of
//! the conjugate mechanism, not of this one: such a prime is kept with
//! its reality not decided ([`Reality::Undecided`]). A certificate of
//! absence of real points of V(P) ⊂ R⁵ holds at s = +√d a fortiori; n2
//! in the prime leaves only q = 0.
//!
//! Canonical form: as [`CaseAnalysis`]; each prime's text is its reduced
//! basis over Q in the block order, s² − d last, the root printed by its
//! variable name (`s`, standing for +√d).

use super::strata::{self, by_rank, CaseAnalysis, RankCases, RealPoint, Reality};
use super::{eval_in, LinearModel};
use crate::error::Result;
use crate::field::NumberField;
use crate::field::{RationalField, Ring};
use crate::mechanism::translation::Row;
use crate::mechanism::Vec3;
use crate::poly::groebner::decompose::Params;
use crate::poly::groebner::decompose::{CoefficientDomain, Factorer, Prime};
use crate::poly::groebner::normal_form;
use crate::poly::groebner::quadratic::Quadratic;
use crate::poly::groebner::Options;
use crate::poly::{Poly, PolyRing};

/// One row before normalisation: the edge pair's name, the A row, c.
pub type NamedRow<E> = (String, Vec3<E>, Poly<E>);

/// The linear model over K of rows (name, A row, c) computed in a ring of
/// [`Quadratic::ring`] over (w, x, y, z): each entry reduced modulo
/// s² − d, the row divided by n2 while n2 divides all four entries (as
/// the model over Q), then by its rational content.
pub fn model_over<Q: RationalField>(
    field: &Quadratic,
    ring: PolyRing<Q>,
    rows: Vec<NamedRow<Q::Elem>>,
) -> Result<LinearModel<Q>> {
    let q: [Poly<Q::Elem>; 4] = std::array::from_fn(|i| ring.gen(i));
    let n2 = (0..4).fold(ring.zero(), |s, i| ring.add(&s, &ring.mul(&q[i], &q[i])));
    let mut out = Vec::new();
    for (name, a, c) in rows {
        let mut row: Vec<Poly<Q::Elem>> =
            [&a[0], &a[1], &a[2], &c].iter().map(|p| field.reduce_s(&ring, p)).collect::<Result<_>>()?;
        while row.iter().any(|p| !p.is_zero()) && row.iter().all(|p| ring.exact_div(p, &n2).is_some()) {
            row = row.iter().map(|p| ring.exact_div(p, &n2).expect("checked")).collect();
        }
        let content = row.iter().filter(|p| !p.is_zero()).fold(None, |acc: Option<Q::Elem>, p| {
            let c = ring.content(p);
            Some(match acc {
                None => c,
                Some(a) => ring.coeff().gcd_int(&a, &c),
            })
        });
        if let Some(c) = content.filter(|c| !ring.coeff().is_zero(c)) {
            let inv = ring.coeff().inv(&c)?;
            row = row.iter().map(|p| ring.scale(p, &inv)).collect();
        }
        let [b1, b2, b3, c]: [Poly<Q::Elem>; 4] = row.try_into().expect("four entries");
        out.push(Row { name, a: [b1, b2, b3], c });
    }
    Ok(LinearModel { ring, rows: out, n2 })
}

/// The real points over Q of the model's primes at the embedding
/// s = +√d (see the module documentation).
pub struct EmbeddedPoints<'a, Q: RationalField> {
    /// The field.
    pub field: &'a Quadratic,
    /// The model over K.
    pub model: &'a LinearModel<Q>,
}

/// Values tried for the free coordinates of a linear space over K.
const TRIES: [[i64; 4]; 4] = [[1, 2, 3, 5], [2, 1, 5, 3], [3, 5, 1, 2], [1, 1, 1, 1]];

/// An exact real point of a prime over K that is a linear space (every
/// element but s² − d of degree 1 in q, each monic in its leading
/// variable): the free coordinates take the small values of [`TRIES`],
/// the led ones are solved in K = Q(√d) at s = +√d
/// ([`NumberField::sqrt`]), and the ranks of A and [A|c] are computed
/// there exactly. `None` for another shape, or when every try gives
/// q = 0.
fn linear_point<Q: RationalField>(
    field: &Quadratic,
    model: &LinearModel<Q>,
    basis: &[Poly<Q::Elem>],
) -> Result<Option<RealPoint<Q::Elem>>> {
    let r = &model.ring;
    let n = r.nvars();
    let rel = field.relation(r);
    let main = |g: &Poly<Q::Elem>| Params { nx: n - 1 }.x_degree(r, g);
    let linear: Vec<&Poly<Q::Elem>> = basis.iter().filter(|g| **g != rel).collect();
    if linear.iter().any(|g| main(g) != 1) || basis.len() == linear.len() {
        return Ok(None);
    }
    let k = r.coeff();
    let kf = NumberField::sqrt(k.clone(), field.d())?;
    let mut led = Vec::new();
    for g in &linear {
        let (m, c) = &g.terms()[0];
        let Some(v) = (0..n - 1).find(|&i| r.exp(*m, i) == 1) else { return Ok(None) };
        if !k.is_zero(&k.sub(c, &k.one())) || r.exp(*m, n - 1) != 0 {
            return Ok(None);
        }
        led.push(v);
    }
    let free: Vec<usize> = (0..n - 1).filter(|i| !led.contains(i)).collect();
    let lift = |c: &Q::Elem| kf.from_base(c.clone());
    for tries in TRIES {
        let mut pt: Vec<Vec<Q::Elem>> = vec![kf.zero(); n];
        pt[n - 1] = kf.gen();
        for (j, &i) in free.iter().enumerate() {
            pt[i] = kf.from_base(k.from_i64(tries[j % 4]));
        }
        // g = x_lead + rest, rest free of every led variable (reduced).
        for (g, &v) in linear.iter().zip(&led) {
            pt[v] = kf.neg(&eval_in(r, &kf, lift, g, &pt));
        }
        if (0..n - 1).all(|i| kf.is_zero(&pt[i])) {
            continue;
        }
        let name = format!("Q(sqrt({}))", field.d());
        return Ok(Some(strata::point_in(model, &kf, lift, |v| kf.to_f64(v), &pt, name)?));
    }
    Ok(None)
}

impl<Q: RationalField> RankCases<Q> for EmbeddedPoints<'_, Q> {
    type Reality = Reality<Q::Elem>;
    fn reality(&mut self, p: &Prime<Q::Elem>, _conditions: &mut Vec<Poly<Q::Elem>>) -> Result<Reality<Q::Elem>> {
        if normal_form(&self.model.ring, &self.model.n2, &p.basis)?.is_zero() {
            return Ok(Reality::OnlyOrigin);
        }
        if let Some(pt) = linear_point(self.field, self.model, &p.basis)? {
            return Ok(Reality::Point(pt));
        }
        let found = strata::reality(self.model, p)?;
        Ok(match found {
            // s² = d holds at the point (it lies on the prime, which holds
            // s² − d), so |s| = √d ≥ 1 and the sign of its float value is
            // its exact sign.
            Reality::Point(pt) if pt.approx.last().is_some_and(|s| *s < 0.0) => Reality::Undecided,
            other => other,
        })
    }
    fn absent(&self, r: &Reality<Q::Elem>) -> bool {
        r.absent()
    }
}

/// Run the case analysis by rank over K = Q(√d) (`field`) of a model of
/// [`model_over`] (see the module documentation).
pub fn case_analysis_over<Q: RationalField>(
    field: &Quadratic,
    model: &LinearModel<Q>,
    factor: Factorer<'_, Q>,
    opts: &Options,
) -> Result<CaseAnalysis<Q::Elem>> {
    let (a, ac) = (model.a(), model.ac());
    by_rank(field, &model.ring, (&a, &ac), factor, opts, &mut EmbeddedPoints { field, model }, &mut Vec::new())
}

/// Whether the basis of a prime over K holds s² − d (a prime of
/// [`case_analysis_over`] always does: the check of a tampered one).
pub fn holds_relation<Q: RationalField>(
    field: &Quadratic,
    ring: &PolyRing<Q>,
    basis: &[Poly<Q::Elem>],
) -> Result<bool> {
    let rel = field.relation(ring);
    Ok(CoefficientDomain::<Q>::reduce(field, ring, &rel, basis)?.is_zero())
}
