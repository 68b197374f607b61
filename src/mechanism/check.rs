//! `tetrapair check`: a researcher's own candidate motion, verified
//! exactly against the twelve derived constraints.
//!
//! The candidate is a rotation (an unnormalised quaternion, or a 3×3
//! matrix whose orthogonality and determinant are checked exactly first)
//! and a translation, each entry an expression in free parameters with
//! `sqrt(n)` allowed. The moved vertices are Q'ᵢ = R·Qᵢ + b; every
//! constraint is cleared of denominators, and its numerator must be the
//! zero polynomial ([`CheckOutcome::Identity`]); otherwise an exact
//! parameter point where the residual is nonzero is searched
//! ([`CheckOutcome::Fails`] with a witness). The front end (`cli::check`)
//! turns the outcome into the verdict `proved` or `refuted`.
//!
//! Budget: an input whose degree bound ([`Expr::degree_bound`]) exceeds
//! [`SAMPLE_FIRST`] is first evaluated exactly at a few sample points; a
//! nonzero residual there is a witness (the candidate fails). Otherwise it
//! is expanded when its bound is within [`DEGREE_BUDGET`], within
//! [`TERM_BUDGET`] and [`EXPAND_TIME_BUDGET`]; every exceeded limit is
//! [`Error::BudgetExceeded`] naming it.
//!
//! One square root per check: `sqrt(n)` for one squarefree n > 1 (powers
//! of squares fold, `sqrt(8) = 2*sqrt(2)`; a fraction is read as
//! √(p/q) = √(p·q)/q, `sqrt(1/2) = sqrt(2)/2`); the coefficients then lie in
//! Q(√n), a [`NumberField`] with an exact real embedding. A mechanism
//! whose coordinates lie in Q(√d) ([`check_for_field`]) fixes that field:
//! the candidate may use `sqrt(d)` and no other root.

use super::field_mechanism::FieldMechanism;
use super::linkage::Mechanism;
use super::rotation::quaternion_matrix;
use crate::error::BudgetKind;
use crate::error::{Error, Result};
use crate::field::biquad::square_split;
use crate::field::{Field, NumberField, QMal, QNum, Ring};
use crate::matrix::{det3, Matrix};
use crate::poly::parse::Expr;
use crate::poly::{Frac, Order, Poly, PolyRing};
use serde::Serialize;
use std::time::{Duration, Instant};

/// The largest sum of the entries' degree bounds (numerators plus
/// denominators, [`Expr::degree_bound`]) that `check` expands
/// symbolically; Chen's type I candidate has 20.
pub const DEGREE_BUDGET: u64 = 120;

/// How long the sampled evaluation may run before it gives up
/// ([`BudgetKind::Time`]).
pub const SAMPLE_TIME_BUDGET: Duration = Duration::from_secs(10);

/// Inputs whose degree bound is over this are first evaluated exactly at
/// sample points (cheap), and expanded only when no point refutes them.
pub const SAMPLE_FIRST: u64 = 24;

/// The most term products (terms of one factor times terms of the other)
/// one multiplication of the expansion may cost ([`BudgetKind::Terms`]).
pub const TERM_BUDGET: usize = 4_000_000;

/// How long the expansion may run, checked between its steps
/// ([`BudgetKind::Time`]).
pub const EXPAND_TIME_BUDGET: Duration = Duration::from_secs(20);

/// The rotation of a candidate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RotationInput {
    /// An unnormalised Euler–Rodrigues quaternion (w, x, y, z):
    /// R = M(q)/|q|².
    Quaternion([String; 4]),
    /// A rotation matrix, rows first (R11, R12, …, R33).
    Matrix([String; 9]),
}

/// A candidate motion q' = R q + b (Eq. (2)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckInput {
    /// The rotation.
    pub rotation: RotationInput,
    /// The translation b = (bx, by, bz).
    pub translation: [String; 3],
}

/// Which rational backend carries the coefficients: of `check` here, of
/// every proof family in `verify --backend` (see
/// [`crate::proof::registry`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Backend {
    /// malachite (the default).
    #[default]
    Malachite,
    /// num (the independent second backend).
    Num,
}

impl Backend {
    /// The backend's name as the CLI spells it (`malachite`, `num`).
    pub fn name(self) -> &'static str {
        match self {
            Backend::Malachite => "malachite",
            Backend::Num => "num",
        }
    }
}

/// The outcome of one constraint.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ConstraintOutcome {
    /// `P1P2|Q3Q4` (coplanarity) or `|Q1Q2|` (edge length).
    pub name: String,
    /// Whether its residual vanishes identically (`None`: not expanded,
    /// see [`Method::Sampled`]).
    pub zero: Option<bool>,
    /// Whether its residual vanishes at the witness point (only when
    /// sampled).
    pub zero_at_witness: Option<bool>,
}

/// How the residuals were decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Expanded as polynomials: each residual is or is not the zero
    /// polynomial.
    Expanded,
    /// Not expanded: refuted by exact evaluation at a sample point (the
    /// degree bound is over [`SAMPLE_FIRST`]).
    Sampled {
        /// The input's degree bound.
        degree_bound: u64,
    },
}

/// What `check` found.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CheckOutcome {
    /// Every residual numerator is the zero polynomial: the candidate is a
    /// motion of the mechanism for every parameter value where it is
    /// defined.
    Identity,
    /// Some residual is nonzero at the exact point of the witness.
    Fails(CheckWitness),
}

/// An exact point where a constraint's residual is nonzero.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CheckWitness {
    /// Parameter → exact value, in the order the parameters first appear.
    pub point: Vec<(String, String)>,
    /// The constraint that fails there.
    pub constraint: String,
    /// The residual's exact value there (volume of the tetrahedron, or
    /// squared length minus 8).
    pub value: String,
}

/// The answer of `check`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CheckReport {
    /// Whether the residuals all vanish, or a witness where one does not.
    pub outcome: CheckOutcome,
    /// How that was decided.
    pub method: Method,
    /// The free parameters, in order of first appearance.
    pub parameters: Vec<String>,
    /// The coefficient field (`Q` or `Q(sqrt(n))`).
    pub field: String,
    /// The twelve constraints.
    pub constraints: Vec<ConstraintOutcome>,
}

impl CheckReport {
    /// The witness, when the candidate fails.
    pub fn witness(&self) -> Option<&CheckWitness> {
        match &self.outcome {
            CheckOutcome::Identity => None,
            CheckOutcome::Fails(w) => Some(w),
        }
    }
}

/// The entries of a candidate, named for error messages, each parsed
/// once into its syntax tree.
fn entries(input: &CheckInput) -> Result<Vec<(String, Expr)>> {
    let mut texts: Vec<(String, &str)> = Vec::new();
    match &input.rotation {
        RotationInput::Quaternion(q) => {
            for (n, t) in ["W", "X", "Y", "Z"].iter().zip(q) {
                texts.push((format!("quaternion {n}"), t.as_str()));
            }
        }
        RotationInput::Matrix(m) => {
            for (i, t) in m.iter().enumerate() {
                texts.push((format!("rotation R{}{}", i / 3 + 1, i % 3 + 1), t.as_str()));
            }
        }
    }
    for (n, t) in ["BX", "BY", "BZ"].iter().zip(&input.translation) {
        texts.push((format!("translation {n}"), t.as_str()));
    }
    texts
        .into_iter()
        .map(|(what, text)| {
            let e = Expr::parse(text).map_err(|e| Error::Entry { entry: what.clone(), error: Box::new(e) })?;
            Ok((what, e))
        })
        .collect()
}

/// Verify a candidate motion exactly. Bad input (a syntax error, an
/// unsupported construct, a division by zero at every point, an improper
/// rotation) is an `Err`, and so is an input over the budget on which no
/// sampled point shows a failure ([`Error::BudgetExceeded`]); a candidate
/// that fails is `Ok` with [`CheckOutcome::Fails`].
pub fn check(input: &CheckInput, backend: Backend) -> Result<CheckReport> {
    check_for(&Mechanism::cube(), input, backend)
}

/// [`check`] against the constraints of any mechanism (a box of
/// [`Mechanism::boxed`], issue #12): the candidate moves that mechanism's
/// frame Q, and the twelve conditions are its coplanarities and edge
/// lengths. Errors as [`check`], and [`Error::Unsupported`] when a vertex
/// coordinate's numerator or denominator does not fit in 64 bits.
pub fn check_for(mechanism: &Mechanism, input: &CheckInput, backend: Backend) -> Result<CheckReport> {
    check_geometry(&Geometry::of(mechanism)?, input, backend)
}

/// [`check_for`] against a mechanism over Q(√d) (issue #23 item 5: a file
/// with `sqrt(…)` coordinates, [`FieldMechanism`]): the residuals are
/// computed in Q(√d)[parameters], so the candidate may use `sqrt(d)` (the
/// same d) and no other square root ([`Error::Unsupported`] names both).
pub fn check_for_field(mechanism: &FieldMechanism, input: &CheckInput, backend: Backend) -> Result<CheckReport> {
    check_geometry(&Geometry::of_field(mechanism)?, input, backend)
}

/// The check of `input` against the mechanism `geometry` (see [`check`]).
fn check_geometry(geometry: &Geometry, input: &CheckInput, backend: Backend) -> Result<CheckReport> {
    let ents = entries(input)?;
    let mut params: Vec<String> = Vec::new();
    let mut radicands: Vec<u64> = geometry.radicand.into_iter().collect();
    let mut bound = 0u64;
    for (what, e) in &ents {
        for n in e.names() {
            if !params.contains(&n) {
                params.push(n);
            }
        }
        let ns = e.sqrt_radicands().map_err(|err| Error::Entry { entry: what.clone(), error: Box::new(err) })?;
        for n in ns {
            let (_, k) = square_split(n);
            if k > 1 && !radicands.contains(&k) {
                radicands.push(k);
            }
        }
        let (dn, dd) = e.degree_bound();
        bound = bound.saturating_add(dn).saturating_add(dd);
    }
    if radicands.len() > 1 {
        return Err(Error::Unsupported {
            what: match geometry.radicand {
                Some(d) => format!(
                    "the mechanism's coordinates lie in Q(sqrt({d})) and the candidate uses sqrt({}); one squarefree radicand per check",
                    radicands[1]
                ),
                None => format!(
                    "more than one square root in one check (sqrt({}) and sqrt({})); one squarefree radicand per check",
                    radicands[0], radicands[1]
                ),
            },
        });
    }
    let names: Vec<&str> = params.iter().map(|s| s.as_str()).collect();
    let job = Job { names: &names, ents: &ents, input, bound, geometry };
    match (radicands.first(), backend) {
        (None, Backend::Malachite) => job.run(QMal, "Q".into(), None),
        (None, Backend::Num) => job.run(QNum, "Q".into(), None),
        (Some(&k), Backend::Malachite) => {
            let f = NumberField::sqrt(QMal, k as i64)?;
            let g = f.gen();
            job.run(f, format!("Q(sqrt({k}))"), Some((k, g)))
        }
        (Some(&k), Backend::Num) => {
            let f = NumberField::sqrt(QNum, k as i64)?;
            let g = f.gen();
            job.run(f, format!("Q(sqrt({k}))"), Some((k, g)))
        }
    }
}

/// Numerators over one common denominator.
type Common<E> = (Vec<Poly<E>>, Poly<E>);

/// The residuals of the twelve constraints (named), the denominators of
/// the entries, and the common denominator `den` (a residual's value is
/// its numerator over `den²`).
struct Residuals<E> {
    residuals: Vec<(String, Poly<E>)>,
    dens: Vec<Poly<E>>,
    den: Poly<E>,
}

/// One check: the parsed entries and how to decide them.
struct Job<'a> {
    names: &'a [&'a str],
    ents: &'a [(String, Expr)],
    input: &'a CheckInput,
    /// The sum of the entries' degree bounds.
    bound: u64,
    /// The mechanism's vertices and edge lengths.
    geometry: &'a Geometry,
}

/// A ratio n/d of 64-bit integers (every field embeds it with
/// [`Field::from_ratio`]).
type Ratio = (i64, i64);

/// A coordinate p + r·√d of the checked mechanism: `(p, r)`, r = (0, 1)
/// for a rational mechanism.
type Coord = (Ratio, Ratio);

/// The geometry of the checked mechanism as small ratios, its coordinates
/// in Q or in Q(√d) (`radicand` = Some(d)).
struct Geometry {
    /// Pi and Qi (1-based in `p[i - 1]`).
    p: Vec<[Coord; 3]>,
    q: Vec<[Coord; 3]>,
    /// The paired edges of the mechanism.
    pairs: Vec<crate::mechanism::frames::EdgePair>,
    /// The edges of Q ([`Mechanism::edges`]).
    edges: Vec<(usize, usize)>,
    /// The squarefree d of the field of the coordinates, `None` for Q.
    radicand: Option<u64>,
}

/// A rational as a 64-bit ratio, or [`Error::Unsupported`].
fn ratio(r: &malachite_q::Rational) -> Result<Ratio> {
    let n = i64::try_from(r.numerator_ref()).ok().map(|n| if *r < 0 { -n } else { n });
    let d = i64::try_from(r.denominator_ref()).ok();
    match (n, d) {
        (Some(n), Some(d)) => Ok((n, d)),
        _ => Err(Error::Unsupported {
            what: format!("a vertex coordinate {r} beyond 64-bit numerators and denominators"),
        }),
    }
}

impl Geometry {
    fn of(m: &Mechanism) -> Result<Geometry> {
        let point = |v: &crate::mechanism::linkage::RatPoint| -> Result<[Coord; 3]> {
            Ok([(ratio(&v[0])?, (0, 1)), (ratio(&v[1])?, (0, 1)), (ratio(&v[2])?, (0, 1))])
        };
        let p = (1..=m.p_count()).map(|i| point(m.p(i))).collect::<Result<_>>()?;
        let q = (1..=m.q_count()).map(|i| point(m.q(i))).collect::<Result<_>>()?;
        Ok(Geometry { p, q, pairs: m.edge_pairs().to_vec(), edges: m.edges(), radicand: None })
    }

    fn of_field(m: &FieldMechanism) -> Result<Geometry> {
        let point = |v: &crate::mechanism::field_mechanism::FieldPoint| -> Result<[Coord; 3]> {
            let c = |i: usize| -> Result<Coord> { Ok((ratio(&v[i][0])?, ratio(&v[i][1])?)) };
            Ok([c(0)?, c(1)?, c(2)?])
        };
        let p = (1..=m.p_count()).map(|i| point(m.p(i))).collect::<Result<_>>()?;
        let q = (1..=m.q_count()).map(|i| point(m.q(i))).collect::<Result<_>>()?;
        let edges = (1..=m.q_count()).flat_map(|t| (t + 1..=m.q_count()).map(move |u| (t, u))).collect();
        let d = u64::try_from(m.field().d())
            .map_err(|_| Error::Unsupported { what: format!("a mechanism over Q(sqrt({}))", m.field().d()) })?;
        Ok(Geometry { p, q, pairs: m.edge_pairs().to_vec(), edges, radicand: Some(d) })
    }
}

/// The coordinate (p, r) as p + r·g in `k` (g = √d, the field's root;
/// [`Error::Unsupported`] when r ≠ 0 and the field has no root).
fn embed<F: Field>(k: &F, root: &Option<(u64, F::Elem)>, &((pn, pd), (rn, rd)): &Coord) -> Result<F::Elem> {
    let p = k.from_ratio(pn, pd)?;
    if rn == 0 {
        return Ok(p);
    }
    let Some((_, g)) = root else {
        return Err(Error::Unsupported { what: "a coordinate with a square root over Q".into() });
    };
    Ok(k.add(&p, &k.mul(&k.from_ratio(rn, rd)?, g)))
}

impl Job<'_> {
    /// The whole check over one coefficient field `F` (Q or Q(√k) whose
    /// generator is `root.1`).
    fn run<F: Field>(&self, field: F, field_name: String, root: Option<(u64, F::Elem)>) -> Result<CheckReport> {
        let parameters: Vec<String> = self.names.iter().map(|s| s.to_string()).collect();
        let sampled = |field: F, root: Option<(u64, F::Elem)>| -> Result<Option<CheckReport>> {
            Ok(self.sampled(field, root)?.map(|(outcome, constraints)| CheckReport {
                outcome,
                method: Method::Sampled { degree_bound: self.bound },
                parameters: parameters.clone(),
                field: field_name.clone(),
                constraints,
            }))
        };
        let sample_first = self.bound > SAMPLE_FIRST;
        if sample_first {
            match sampled(field.clone(), root.clone())? {
                Some(r) => return Ok(r),
                None if self.bound > DEGREE_BUDGET => {
                    return Err(Error::BudgetExceeded { what: BudgetKind::Degree, limit: DEGREE_BUDGET })
                }
                None => {}
            }
        }
        match self.expanded(field.clone(), &root, parameters.clone(), field_name.clone()) {
            // Over a budget of the expansion: a sampled point may still refute.
            Err(e @ Error::BudgetExceeded { .. }) if !sample_first => sampled(field, root)?.ok_or(e),
            r => r,
        }
    }

    /// The expansion: every residual as a polynomial.
    fn expanded<F: Field>(
        &self,
        field: F,
        root: &Option<(u64, F::Elem)>,
        parameters: Vec<String>,
        field_name: String,
    ) -> Result<CheckReport> {
        let ring = PolyRing::new(field, self.names, Order::Grevlex)?;
        let none = |_: &str| None;
        let r = residuals(&ring, self.ents, self.input, self.geometry, root, &none)?;
        let constraints: Vec<ConstraintOutcome> = r
            .residuals
            .iter()
            .map(|(n, p)| ConstraintOutcome { name: n.clone(), zero: Some(p.is_zero()), zero_at_witness: None })
            .collect();
        let outcome = if constraints.iter().all(|c| c.zero == Some(true)) {
            CheckOutcome::Identity
        } else {
            let dens: Vec<&Poly<F::Elem>> = r.dens.iter().chain([&r.den]).collect();
            CheckOutcome::Fails(find_witness(&ring, self.names, &r.residuals, &dens, &r.den)?)
        };
        Ok(CheckReport { outcome, method: Method::Expanded, parameters, field: field_name, constraints })
    }

    /// Exact evaluation at the sample points, without expanding: the first
    /// point where every entry is defined and some residual is nonzero
    /// (`None` when there is none).
    fn sampled<F: Field>(
        &self,
        field: F,
        root: Option<(u64, F::Elem)>,
    ) -> Result<Option<(CheckOutcome, Vec<ConstraintOutcome>)>> {
        let ring = PolyRing::new(field, &[], Order::Grevlex)?;
        let k = ring.coeff().clone();
        let vals: Vec<F::Elem> = SAMPLE.iter().map(|&(a, b)| k.from_ratio(a, b)).collect::<Result<_>>()?;
        let n = self.names.len();
        let start = Instant::now();
        let total = (vals.len() as u64).checked_pow(n as u32).unwrap_or(u64::MAX).min(SAMPLED_POINTS);
        for mut idx in 0..total {
            if start.elapsed() > SAMPLE_TIME_BUDGET {
                return Err(Error::BudgetExceeded {
                    what: BudgetKind::Time,
                    limit: SAMPLE_TIME_BUDGET.as_millis() as u64,
                });
            }
            let point: Vec<F::Elem> = (0..n)
                .map(|_| {
                    let v = vals[(idx % vals.len() as u64) as usize].clone();
                    idx /= vals.len() as u64;
                    v
                })
                .collect();
            let at = |name: &str| self.names.iter().position(|m| *m == name).map(|i| point[i].clone());
            let r = match residuals(&ring, self.ents, self.input, self.geometry, &root, &at) {
                Ok(r) => r,
                // Undefined at this point (a denominator or the quaternion
                // vanishes), or a constant too large to form: next point.
                Err(Error::Entry { error, .. })
                    if matches!(*error, Error::DivisionByZero | Error::Unsupported { .. }) =>
                {
                    continue
                }
                Err(Error::DivisionByZero) => continue,
                Err(Error::ImproperRotation { .. }) if matches!(self.input.rotation, RotationInput::Quaternion(_)) => {
                    continue
                }
                Err(e) => return Err(e),
            };
            if r.dens.iter().chain([&r.den]).any(|d| d.is_zero()) {
                continue;
            }
            let Some((name, v)) = r.residuals.iter().find(|(_, v)| !v.is_zero()) else { continue };
            let value = |p: &Poly<F::Elem>| ring.as_constant(p).expect("a constant of the ring without variables");
            let dv = value(&r.den);
            let w = CheckWitness {
                point: self.names.iter().zip(&point).map(|(n, p)| (n.to_string(), k.fmt_elem(p))).collect(),
                constraint: name.clone(),
                value: k.fmt_elem(&k.div(&value(v), &k.mul(&dv, &dv))?),
            };
            let constraints = r
                .residuals
                .iter()
                .map(|(n, p)| ConstraintOutcome { name: n.clone(), zero: None, zero_at_witness: Some(p.is_zero()) })
                .collect();
            return Ok(Some((CheckOutcome::Fails(w), constraints)));
        }
        Ok(None)
    }
}

/// How many sample points the sampled evaluation tries at most.
const SAMPLED_POINTS: u64 = 50;

/// The residuals of a candidate in `ring`: names that are not variables
/// of the ring are resolved by `at` (a sample point), `sqrt(n)` in Q(√k).
fn residuals<F: Field>(
    ring: &PolyRing<F>,
    ents: &[(String, Expr)],
    input: &CheckInput,
    geometry: &Geometry,
    root: &Option<(u64, F::Elem)>,
    at: &dyn Fn(&str) -> Option<F::Elem>,
) -> Result<Residuals<F::Elem>> {
    let k = ring.coeff().clone();
    let start = Instant::now();
    // The cost of multiplying polynomials with `a` and `b` terms, and the
    // time so far, against the budgets (the expansion only).
    let afford = |a: usize, b: usize| -> Result<()> {
        if ring.nvars() == 0 {
            return Ok(());
        }
        if a.saturating_mul(b) > TERM_BUDGET {
            return Err(Error::BudgetExceeded { what: BudgetKind::Terms, limit: TERM_BUDGET as u64 });
        }
        if start.elapsed() > EXPAND_TIME_BUDGET {
            return Err(Error::BudgetExceeded { what: BudgetKind::Time, limit: EXPAND_TIME_BUDGET.as_millis() as u64 });
        }
        Ok(())
    };
    let most = |ps: &[Poly<F::Elem>]| ps.iter().map(|p| p.nterms()).max().unwrap_or(0);
    let hook = |name: &str, arg: Option<&str>| -> Option<Result<F::Elem>> {
        let Some(arg) = arg else { return at(name).map(Ok) };
        if name != "sqrt" {
            return None;
        }
        // The radicands were checked by `Expr::sqrt_radicands`:
        // sqrt(p/q) = m·√sq / q with p·q = m²·sq.
        let (p, q) = crate::poly::parse::sqrt_argument(arg)?;
        let (m, sq) = square_split(p * q);
        let m = match k.from_ratio(m as i64, q as i64) {
            Ok(m) => m,
            Err(e) => return Some(Err(e)),
        };
        Some(match (root, sq) {
            (_, 1) => Ok(m),
            (Some((r, g)), s) if *r == s => Ok(k.mul(&m, g)),
            _ => Err(Error::Unsupported { what: format!("sqrt({}) outside the field", arg.trim()) }),
        })
    };
    let mut fr: Vec<Frac<F::Elem>> = Vec::new();
    for (what, e) in ents {
        let f = e
            .eval_fraction_with(ring, &hook)
            .map_err(|err| Error::Entry { entry: what.clone(), error: Box::new(err) })?;
        fr.push(f);
    }
    let (rot, trans) = fr.split_at(fr.len() - 3);
    // The rotation as N / d with N a polynomial matrix.
    let (rn, rd) = match &input.rotation {
        RotationInput::Quaternion(_) => {
            let (q, _) = common(ring, rot)?;
            let q: [Poly<F::Elem>; 4] = q.try_into().expect("four entries");
            let (m, n2) = quaternion_matrix(ring, &q);
            if n2.is_zero() {
                return Err(Error::ImproperRotation { what: "the quaternion vanishes identically".into() });
            }
            (m, n2)
        }
        RotationInput::Matrix(_) => {
            let (nums, d) = common(ring, rot)?;
            let m: [[Poly<F::Elem>; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| nums[3 * i + j].clone()));
            check_orthogonal(ring, &m, &d)?;
            (m, d)
        }
    };
    let (bn, bd) = common(ring, trans)?;
    let rmost = rn.iter().map(|r| most(r)).max().unwrap_or(0).max(rd.nterms());
    afford(rmost, most(&bn).max(bd.nterms()))?;
    let den = ring.try_mul(&rd, &bd)?;
    // Moved vertices N_i / den with N_i = rn·Q_i·bd + rd·bn.
    let moved: Vec<[Poly<F::Elem>; 3]> = (1..=geometry.q.len())
        .map(|i| {
            let v = geometry.q[i - 1];
            let mut out = Vec::with_capacity(3);
            for r in 0..3 {
                let mut acc = Poly::zero();
                for (c, x) in v.iter().enumerate() {
                    acc = ring.add(&acc, &ring.scale(&rn[r][c], &embed(&k, root, x)?));
                }
                out.push(ring.add(&ring.try_mul(&acc, &bd)?, &ring.try_mul(&rd, &bn[r])?));
            }
            Ok(out.try_into().expect("three coordinates"))
        })
        .collect::<Result<_>>()?;
    let mut residuals: Vec<(String, Poly<F::Elem>)> = Vec::new();
    for pair in &geometry.pairs {
        let k = ring.coeff();
        let (pr, ps) = (geometry.p[pair.r - 1], geometry.p[pair.s - 1]);
        let prk: Vec<F::Elem> = pr.iter().map(|x| embed(k, root, x)).collect::<Result<_>>()?;
        let psk: Vec<F::Elem> = ps.iter().map(|x| embed(k, root, x)).collect::<Result<_>>()?;
        let col = |q: &[Poly<F::Elem>; 3]| -> Vec<Poly<F::Elem>> {
            (0..3).map(|c| ring.sub(&q[c], &ring.scale(&den, &prk[c]))).collect()
        };
        let a: Vec<Poly<F::Elem>> = (0..3).map(|c| ring.constant(k.sub(&psk[c], &prk[c]))).collect();
        let (t, u) = (col(&moved[pair.t - 1]), col(&moved[pair.u - 1]));
        afford(most(&t), most(&u))?;
        let m = Matrix::from_fn(3, 3, |r, c| [&a, &t, &u][c][r].clone());
        residuals.push((pair.name(), det3(ring, &m)?));
    }
    for &(t, u) in &geometry.edges {
        afford(most(&moved[t - 1]).max(den.nterms()), most(&moved[u - 1]).max(den.nterms()))?;
        // |Qt − Qu|² at the start pose, in the field.
        let mut length = k.zero();
        for (a, b) in geometry.q[t - 1].iter().zip(&geometry.q[u - 1]) {
            let e = k.sub(&embed(&k, root, a)?, &embed(&k, root, b)?);
            length = k.add(&length, &k.mul(&e, &e));
        }
        let mut acc = ring.neg(&ring.scale(&ring.try_mul(&den, &den)?, &length));
        for (a, b) in moved[t - 1].iter().zip(&moved[u - 1]) {
            let d = ring.sub(a, b);
            acc = ring.add(&acc, &ring.try_mul(&d, &d)?);
        }
        residuals.push((format!("|Q{t}Q{u}|"), acc));
    }
    Ok(Residuals { residuals, dens: fr.into_iter().map(|f| f.den).collect(), den })
}

/// Bring fractions to one denominator: numerators nᵢ·(d/dᵢ) over the
/// product d of the distinct denominators.
fn common<F: Field>(ring: &PolyRing<F>, fr: &[Frac<F::Elem>]) -> Result<Common<F::Elem>> {
    let mut distinct: Vec<&Poly<F::Elem>> = Vec::new();
    for Frac { den: d, .. } in fr {
        if !ring.is_one(d) && !distinct.contains(&d) {
            distinct.push(d);
        }
    }
    let mut den = ring.one();
    for d in &distinct {
        den = ring.try_mul(&den, d)?;
    }
    let nums = fr
        .iter()
        .map(|Frac { num: n, den: d }| {
            let cof = ring.exact_div(&den, d).expect("d divides the product of the denominators");
            ring.try_mul(n, &cof)
        })
        .collect::<Result<_>>()?;
    Ok((nums, den))
}

/// A rotation matrix N/d must satisfy NᵀN = d²·I and det N = d³ exactly.
fn check_orthogonal<F: Field>(ring: &PolyRing<F>, m: &[[Poly<F::Elem>; 3]; 3], d: &Poly<F::Elem>) -> Result<()> {
    let d2 = ring.try_mul(d, d)?;
    for i in 0..3 {
        for j in i..3 {
            let mut acc = if i == j { ring.neg(&d2) } else { Poly::zero() };
            for r in m {
                acc = ring.add(&acc, &ring.try_mul(&r[i], &r[j])?);
            }
            if !acc.is_zero() {
                return Err(Error::ImproperRotation {
                    what: format!("(R^T R)[{}][{}] is not {} identically", i + 1, j + 1, if i == j { 1 } else { 0 }),
                });
            }
        }
    }
    let mat = Matrix::from_fn(3, 3, |i, j| m[i][j].clone());
    let det = det3(ring, &mat)?;
    if det != ring.try_mul(&d2, d)? {
        return Err(Error::ImproperRotation { what: "det R is not 1 identically (a reflection?)".into() });
    }
    Ok(())
}

/// Small rationals tried for each parameter, in order.
const SAMPLE: [(i64, i64); 10] = [(1, 1), (2, 1), (-1, 1), (1, 2), (3, 1), (-2, 1), (1, 3), (5, 1), (-1, 2), (7, 3)];

/// The first point of a fixed grid where no denominator vanishes and some
/// residual does not; the value reported is the residual numerator over
/// `den²`.
fn find_witness<F: Field>(
    ring: &PolyRing<F>,
    names: &[&str],
    residuals: &[(String, Poly<F::Elem>)],
    dens: &[&Poly<F::Elem>],
    den: &Poly<F::Elem>,
) -> Result<CheckWitness> {
    let k = ring.coeff();
    let vals: Vec<F::Elem> = SAMPLE.iter().map(|&(a, b)| k.from_ratio(a, b)).collect::<Result<_>>()?;
    let n = names.len();
    let total = (vals.len() as u64).checked_pow(n as u32).unwrap_or(u64::MAX).min(100_000);
    for mut idx in 0..total {
        let point: Vec<F::Elem> = (0..n)
            .map(|_| {
                let v = vals[(idx % vals.len() as u64) as usize].clone();
                idx /= vals.len() as u64;
                v
            })
            .collect();
        let mut ok = true;
        for d in dens {
            if k.is_zero(&ring.eval(d, &point)?) {
                ok = false;
                break;
            }
        }
        if !ok {
            continue;
        }
        for (name, r) in residuals {
            let v = ring.eval(r, &point)?;
            if !k.is_zero(&v) {
                let dv = ring.eval(den, &point)?;
                let value = k.div(&v, &k.mul(&dv, &dv))?;
                return Ok(CheckWitness {
                    point: names.iter().zip(&point).map(|(n, p)| (n.to_string(), k.fmt_elem(p))).collect(),
                    constraint: name.clone(),
                    value: k.fmt_elem(&value),
                });
            }
        }
    }
    Err(Error::NoWitness)
}
