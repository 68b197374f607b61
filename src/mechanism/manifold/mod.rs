//! The rotational manifold (claim C03, Section 4.4): for which rotations R
//! of Q does a translation b exist with all six paired edges coplanar (the
//! line model), and what is the set {(R, b)}?
//!
//! The object is the linear model A(q)·B = c(q) of [`translation::linear_system`]
//! for the general quaternion q = (w, x, y, z) (B = n2·b): six rows, a 6×3
//! matrix A and the augmented 6×4 matrix [A|c], entries polynomials of
//! Q[w, x, y, z] (grevlex). A translation exists iff rank [A|c] = rank A;
//! the case analysis in [`strata`] stratifies q-space by that rank.
//! Canonical form: rows in the order of the constraint system (edge pairs
//! lexicographic), each divided by n2 and its content as
//! [`translation::linear_system`] leaves it.
//!
//! Submodules: [`minors`] (the 15 factored 4×4 minors), [`strata`] (the case
//! analysis by rank), [`reality`] (exact real points and certificates of
//! their absence), [`components`] (the components of {(R, b)} and where
//! they meet), [`sampling`] (a numeric cross-check), [`certificate`]
//! (SymPy and Singular scripts that recheck everything independently).

pub mod certificate;
pub mod components;
pub mod minors;
pub mod number_field;
pub mod reality;
pub mod sampling;
pub mod strata;

use super::constraints;
use super::linkage::Mechanism;
use super::rotation;
use super::translation::{self, Row};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::Matrix;
use crate::poly::factor::{self, FactorBudget, Factorization};
use crate::poly::groebner::decompose::{trial_factor, Factorer};
use crate::poly::groebner::{Budget, Options};
use crate::poly::{Poly, PolyRing};
use std::time::Duration;

/// The linear model A(q)·B = c(q) over Q[w, x, y, z].
#[derive(Clone, Debug)]
pub struct LinearModel<Q: RationalField> {
    /// The ring Q[w, x, y, z] (grevlex).
    pub ring: PolyRing<Q>,
    /// The six rows (edge pair names, A row, c).
    pub rows: Vec<Row<Q::Elem>>,
    /// n2 = w² + x² + y² + z².
    pub n2: Poly<Q::Elem>,
}

impl<Q: RationalField> LinearModel<Q> {
    /// The 6×3 matrix A.
    pub fn a(&self) -> Matrix<Poly<Q::Elem>> {
        Matrix::from_fn(self.rows.len(), 3, |i, j| self.rows[i].a[j].clone())
    }
    /// The 6×4 augmented matrix [A|c].
    pub fn ac(&self) -> Matrix<Poly<Q::Elem>> {
        Matrix::from_fn(
            self.rows.len(),
            4,
            |i, j| if j < 3 { self.rows[i].a[j].clone() } else { self.rows[i].c.clone() },
        )
    }
    /// The same model with the sign of c flipped in row `row` — the
    /// negative control of C03 (a deliberately wrong right-hand side).
    /// Panics if `row` is out of range (a caller bug).
    pub fn with_flipped_c(&self, row: usize) -> Self {
        let mut m = self.clone();
        m.rows[row].c = self.ring.neg(&self.rows[row].c);
        m.rows[row].name = format!("{} (c flipped)", self.rows[row].name);
        m
    }
}

/// The linear model derived from the geometry of the paper's cube:
/// [`linear_model_for`] on [`Mechanism::cube`].
pub fn linear_model<Q: RationalField>(coeff: Q) -> Result<LinearModel<Q>> {
    linear_model_for(&Mechanism::cube(), coeff)
}

/// The linear model of any mechanism (a box of [`Mechanism::boxed`],
/// issue #12): [`constraints::derive_for`], the general quaternion rotation,
/// [`translation::linear_system`]. The cube gives exactly the model of
/// [`linear_model`].
pub fn linear_model_for<Q: RationalField>(mechanism: &Mechanism, coeff: Q) -> Result<LinearModel<Q>> {
    let sys = constraints::derive_for(mechanism, coeff.clone())?;
    let (ring, _, rot) = rotation::general_in(coeff, mechanism.rotation_model())?;
    linear_model_of(&sys, ring, &rot)
}

/// The whole analysis of a mechanism within `budget`: its constraint
/// system, its linear model and [`analyse`] on them (the manifold pipeline
/// for any box; the cube gives the analysis of claim C03).
pub fn analyse_mechanism<Q: RationalField>(
    mechanism: &Mechanism,
    coeff: Q,
    budget: &ManifoldBudget,
) -> Result<(constraints::ConstraintSystem<Q>, LinearModel<Q>, Analysis<Q>)> {
    let sys = constraints::derive_for(mechanism, coeff.clone())?;
    let model = linear_model_for(mechanism, coeff)?;
    let analysis = analyse(&model, &sys, budget)?;
    Ok((sys, model, analysis))
}

/// The linear model of a constraint system (any [`crate::mechanism::Mechanism`])
/// and a rotation given as a value, R = M/n2 over `ring` (the general
/// quaternion rotation of [`rotation::general`] for the paper; a perturbed
/// one for the fault-injection tests of issue #11 §3 item 12).
pub fn linear_model_of<Q: RationalField>(
    sys: &constraints::ConstraintSystem<Q>,
    ring: PolyRing<Q>,
    rot: &rotation::Rotation<Q::Elem>,
) -> Result<LinearModel<Q>> {
    let rows = translation::linear_system(sys, &ring, rot, None)?;
    Ok(LinearModel { ring, rows, n2: rot.n2.clone() })
}

/// The limits of one run of the manifold computation: wall-clock time per
/// step for the factorisations and the Gröbner bases (a fault in the model
/// makes these explode; the run must end with an error, not hang).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ManifoldBudget {
    /// Milliseconds for each factorisation ([`FactorBudget::time_ms`]).
    pub factor_ms: u64,
    /// Milliseconds for each Gröbner computation of the decompositions.
    pub groebner_ms: u64,
}

impl Default for ManifoldBudget {
    /// Generous for the paper's cube (the whole analysis takes under a
    /// second), small against a runaway: 20 s per step.
    fn default() -> Self {
        ManifoldBudget { factor_ms: 20_000, groebner_ms: 20_000 }
    }
}

impl ManifoldBudget {
    /// The factorisation budget.
    pub fn factor(&self) -> FactorBudget {
        FactorBudget { time_ms: Some(self.factor_ms), ..FactorBudget::default() }
    }
    /// The Gröbner options with this budget.
    pub fn groebner(&self) -> Options {
        Options::with_budget(Budget::unlimited().with_time_limit(Duration::from_millis(self.groebner_ms)))
    }
    /// The factored minors of `model` within this budget; a failure is
    /// [`Error::Step`] `factored minors`.
    pub fn minors<Q: RationalField>(&self, model: &LinearModel<Q>) -> Result<minors::FactoredMinors<Q::Elem>> {
        let fb = self.factor();
        let f = |r: &PolyRing<Q>, p: &Poly<Q::Elem>| factor::factor_with(r, p, &fb);
        minors::factored_minors(model, &f).map_err(step("factored minors"))
    }
    /// The case analysis of `model` within this budget; a failure is
    /// [`Error::Step`] `case analysis`.
    pub fn cases<Q: RationalField>(&self, model: &LinearModel<Q>) -> Result<strata::CaseAnalysis<Q::Elem>> {
        let fb = self.factor();
        let f = |r: &PolyRing<Q>, p: &Poly<Q::Elem>| factor::factor_with(r, p, &fb);
        strata::case_analysis(model, &f, &self.groebner()).map_err(step("case analysis"))
    }
}

/// Wrap an error into [`Error::Step`] with the step's name.
fn step(step: &'static str) -> impl Fn(Error) -> Error {
    move |e| Error::Step { step, error: Box::new(e) }
}

/// The whole exact analysis of C03 for a model: the factored minors, the
/// case analysis by rank, the components (see [`analyse`]).
#[derive(Clone, Debug)]
pub struct Analysis<Q: RationalField> {
    /// The factored 4×4 minors of [A|c].
    pub minors: minors::FactoredMinors<Q::Elem>,
    /// The rank-stratified decomposition.
    pub cases: strata::CaseAnalysis<Q::Elem>,
    /// The components of {(R, b)}.
    pub components: Vec<components::Component>,
}

/// Run the manifold computation within `budget`: every factorisation and
/// every Gröbner computation it makes is limited, and a failure comes back
/// as [`Error::Step`] naming the step (`factored minors`, `case analysis`,
/// `components`).
pub fn analyse<Q: RationalField>(
    model: &LinearModel<Q>,
    sys: &constraints::ConstraintSystem<Q>,
    budget: &ManifoldBudget,
) -> Result<Analysis<Q>> {
    let minors = budget.minors(model)?;
    let cases = budget.cases(model)?;
    let components = components::components_with(model, sys, &cases, &budget.groebner()).map_err(step("components"))?;
    Ok(Analysis { minors, cases, components })
}

/// The factorer used by the case analysis: the certified multivariate
/// factorisation into irreducibles of [`crate::poly::factor::factor`].
pub fn factorer<Q: RationalField>() -> FactorFn<Q> {
    factor::factor::<Q>
}

/// A factorisation routine as a function pointer.
pub type FactorFn<Q> = fn(&PolyRing<Q>, &Poly<<Q as Ring>::Elem>) -> Result<Factorization<<Q as Ring>::Elem>>;

/// The elementary factorer [`trial_factor`] (squarefree decomposition and
/// trial division by {−1, 0, 1} linear forms): the fast path of the
/// differential tests against [`factorer`].
pub fn trial_factorer<Q: RationalField>() -> FactorFn<Q> {
    trial_factor::<Q>
}

/// Run `f` with the default factorer as a [`Factorer`].
pub fn with_factorer<Q: RationalField, T>(f: impl FnOnce(Factorer<'_, Q>) -> T) -> T {
    let fz = factorer::<Q>();
    f(&fz)
}

/// The exact value of `p` at a point of a field extending Q, given the
/// embedding `lift` of Q's elements (used for points with algebraic
/// coordinates).
pub fn eval_in<Q: RationalField, F: Ring>(
    ring: &PolyRing<Q>,
    field: &F,
    lift: impl Fn(&Q::Elem) -> F::Elem,
    p: &Poly<Q::Elem>,
    point: &[F::Elem],
) -> F::Elem {
    let mut acc = field.zero();
    for (m, c) in p.terms() {
        let mut t = lift(c);
        for (i, x) in point.iter().enumerate() {
            let e = ring.exp(*m, i);
            if e > 0 {
                t = field.mul(&t, &field.pow(x, e as u64));
            }
        }
        acc = field.add(&acc, &t);
    }
    acc
}
