//! The curve of rotations through BP of a parallelepiped (claim P05),
//! decided exactly without the case analysis: its existence by a
//! saturation, its degree by a Hilbert polynomial and a projection.
//!
//! The object: `J`, the fifteen 4×4 minors of [A|c] in Q[w, x, y, z] with
//! their common factor `g` divided out (`g` = n2 = w² + x² + y² + z² at the
//! shapes met; harmless where `g(BP) ≠ 0`, which is checked: near BP,
//! V(minors) = V(J)). The argument, every step a computed predicate:
//!
//! 1. **Existence.** `S = J : x^∞` by Bayer's theorem
//!    ([`saturate_by_var`]). `V(S)` is the closure of `V(J) \ {x = 0}`, so
//!    BP = (1 : 0 : 0 : 0), which has x = 0, lies on `V(S)` exactly when a
//!    component of `V(J)` of positive dimension passes through BP. With the
//!    first-order result (two minors with independent linear initial forms
//!    at BP: near BP, `V(J)` lies in one smooth curve germ) that component
//!    is unique, a curve `C`, smooth at BP and real there (two real
//!    equations with independent differentials at a real point). Being the
//!    only component through the rational point BP, `C` is fixed by every
//!    automorphism of Q̄: defined over Q and absolutely irreducible.
//! 2. **Upper bound.** `S' = S : w^∞` (w(BP) = 1, so `C ⊆ V(S')`). The
//!    Hilbert polynomial of `S'` ([`HilbertSeries`]) gives its dimension
//!    (1: a curve) and its degree `D` = Σ mᵢ·deg Xᵢ over its components.
//! 3. **Projection.** From the point o = (0 : 0 : 1 : 0), checked off
//!    `V(S')`: the elimination ideal `S' ∩ Q[w, x, z]` is principal, `(f)`,
//!    and `V(f)` is the image of `V(S')` (the projection is finite there).
//!    `f` is factored into irreducibles over Q; exactly one factor `f₀`,
//!    of multiplicity 1, vanishes at π(BP) = (1 : 0 : 0). Then π(C) is a
//!    component of `V(f₀)`, fixed by Galois like `C`; the components of
//!    `V(f₀)` being conjugate (f₀ irreducible over Q), `V(f₀) = π(C)`, so
//!    `deg C ≥ deg π(C) = deg f₀`. The other factors' curves are covered by
//!    the images of the other components, so `deg C ≤ D − Σ deg fⱼ`.
//!    Where the two bounds meet, `deg C` is decided.
//!
//! Generic over the rational field; the same facts on both backends.

use crate::error::Result;
use crate::field::RationalField;
use crate::matrix::minors::minors;
use crate::mechanism::manifold::{self, LinearModel};
use crate::poly::div::divide_exact;
use crate::poly::factor::factor;
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::hilbert::HilbertSeries;
use crate::poly::groebner::saturate::saturate_by_var;
use crate::poly::groebner::{eliminate, Algorithm, Budget, Options};
use crate::poly::print::to_text;
use std::time::Duration;

use super::Shape;

/// One irreducible factor of the eliminant `f` ([`CurveAtBp::factors`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EliminantFactor {
    /// Its total degree.
    pub degree: u64,
    /// Its multiplicity in `f`.
    pub multiplicity: u32,
    /// Whether it vanishes at π(BP) = (1 : 0 : 0).
    pub at_bp: bool,
}

/// What [`curve_at_bp`] computed at one shape (see the module
/// documentation for what each item proves).
#[derive(Clone, Debug)]
pub struct CurveAtBp {
    /// The shape.
    pub shape: Shape,
    /// The common factor of the minors, as text (`w^2 + x^2 + y^2 + z^2`).
    pub common_factor: String,
    /// Whether the common factor is nonzero at BP (dividing it out does
    /// not change V(minors) near BP).
    pub common_factor_off_bp: bool,
    /// Whether every element of the basis of `S = J : x^∞` vanishes at BP
    /// (and `S` is not the unit ideal): a curve of rotations through BP.
    pub saturation_at_bp: bool,
    /// The Hilbert series of `S`.
    pub saturation: HilbertSeries,
    /// The Hilbert series of `S' = S : w^∞`.
    pub curve: HilbertSeries,
    /// Whether the centre of projection o = (0 : 0 : 1 : 0) is off V(S').
    pub centre_off: bool,
    /// The number of generators of the elimination ideal `S' ∩ Q[w, x, z]`
    /// (1: principal).
    pub eliminant_generators: usize,
    /// The total degree of the eliminant (0 when not principal).
    pub eliminant_degree: u64,
    /// Whether the factorisation of the eliminant is proved irreducible.
    pub factors_irreducible: bool,
    /// The irreducible factors of the eliminant.
    pub factors: Vec<EliminantFactor>,
}

impl CurveAtBp {
    /// The lower and upper bounds on the degree of the curve through BP,
    /// when the projection argument applies: the centre off V(S'), S' a
    /// curve, a principal eliminant factored into irreducibles with exactly
    /// one factor at π(BP), of multiplicity 1. `None` otherwise.
    pub fn degree_bounds(&self) -> Option<(u64, u64)> {
        let at: Vec<&EliminantFactor> = self.factors.iter().filter(|f| f.at_bp).collect();
        let ok = self.saturation_at_bp
            && self.centre_off
            && self.curve.projective_dimension() == Some(1)
            && self.eliminant_generators == 1
            && self.factors_irreducible
            && at.len() == 1
            && at[0].multiplicity == 1;
        if !ok {
            return None;
        }
        let d = u64::try_from(self.curve.degree()?).ok()?;
        let others: u64 = self.factors.iter().filter(|f| !f.at_bp).map(|f| f.degree).sum();
        Some((at[0].degree, d.checked_sub(others)?))
    }
    /// The degree of the curve through BP, where the bounds meet.
    pub fn degree(&self) -> Option<u64> {
        self.degree_bounds().and_then(|(lo, hi)| (lo == hi).then_some(lo))
    }
    /// The factors as text: `13 (at π(BP)), 6`.
    pub fn factors_text(&self) -> String {
        self.factors
            .iter()
            .map(|f| {
                format!(
                    "{}{}{}",
                    f.degree,
                    if f.multiplicity > 1 { format!("^{}", f.multiplicity) } else { String::new() },
                    if f.at_bp { " (at π(BP))" } else { "" }
                )
            })
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The limit on each Gröbner computation of [`curve_at_bp`] (the generic
/// shape needs 0.3 s on malachite, 1.1 s on num).
const STEP: Duration = Duration::from_secs(20);

/// The existence and degree argument of the module documentation at
/// `shape`, over `coeff`.
pub fn curve_at_bp<Q: RationalField>(coeff: Q, shape: &Shape) -> Result<CurveAtBp> {
    let model = manifold::linear_model_for(&shape.mechanism()?, coeff)?;
    curve_of_model(&model, shape)
}

/// [`curve_at_bp`] on a given linear model of `shape` (the shape's own, or
/// a deliberately wrong one for the mutation tests:
/// [`LinearModel::with_flipped_c`]).
pub fn curve_of_model<Q: RationalField>(model: &LinearModel<Q>, shape: &Shape) -> Result<CurveAtBp> {
    let r = &model.ring;
    let k = r.coeff().clone();
    let opts = Options::with_budget(Budget::default().with_time_limit(STEP));
    let point = |i: usize| -> Vec<Q::Elem> { (0..4).map(|j| if j == i { k.one() } else { k.zero() }).collect() };
    let (bp, centre) = (point(0), point(2));
    let vanish = |basis: &[crate::poly::Poly<Q::Elem>], at: &[Q::Elem]| -> Result<bool> {
        for p in basis {
            if !k.is_zero(&r.eval(p, at)?) {
                return Ok(false);
            }
        }
        Ok(true)
    };
    let ms: Vec<_> =
        minors(r, &model.ac(), 4)?.into_iter().map(|mi| mi.value().clone()).filter(|p| !p.is_zero()).collect();
    let g = gcd_list(r, &ms);
    let j = ms.iter().map(|p| divide_exact(r, p, &g)).collect::<Result<Vec<_>>>()?;
    let common_factor_off_bp = !k.is_zero(&r.eval(&g, &bp)?);
    // S = J : x^∞ (x is variable 1), then S' = S : w^∞ (w is variable 0).
    let s = saturate_by_var(r, &j, 1, &opts)?;
    let saturation_at_bp = !s.is_empty() && vanish(&s, &bp)?;
    let saturation = HilbertSeries::of_basis(r, &s)?;
    let s2 = saturate_by_var(r, &s, 0, &opts)?;
    let curve = HilbertSeries::of_basis(r, &s2)?;
    let centre_off = !vanish(&s2, &centre)?;
    // F4 forced in the block order (y) ≫ (w, x, z): S' is homogeneous, and
    // F4 takes 0.3 s here where Buchberger, the route's choice for block
    // orders, takes 1.9 s (20 s on the num backend).
    let el = eliminate(r, &s2, &["y"], &opts.clone().with_algorithm(Algorithm::F4))?;
    let r3 = el.ring();
    let (mut eliminant_degree, mut factors_irreducible, mut factors) = (0, false, Vec::new());
    if let [f] = el.basis() {
        eliminant_degree = r3.degree(f).unwrap_or(0);
        let fz = factor(r3, f)?;
        factors_irreducible = fz.irreducible;
        let bp3 = [k.one(), k.zero(), k.zero()];
        for (p, e) in &fz.factors {
            factors.push(EliminantFactor {
                degree: r3.degree(p).unwrap_or(0),
                multiplicity: *e,
                at_bp: k.is_zero(&r3.eval(p, &bp3)?),
            });
        }
    }
    Ok(CurveAtBp {
        shape: shape.clone(),
        common_factor: to_text(r, &g),
        common_factor_off_bp,
        saturation_at_bp,
        saturation,
        curve,
        centre_off,
        eliminant_generators: el.basis().len(),
        eliminant_degree,
        factors_irreducible,
        factors,
    })
}
