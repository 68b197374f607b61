//! The case analysis of claim C03: q-space stratified by the rank of A.
//!
//! A translation exists at q iff rank [A|c](q) = rank A(q). Writing I_k(M)
//! for the ideal of the k×k minors, the admissible set is the union over
//! r = 3, 2, 1, 0 of V(I_{r+1}([A|c])) \ V(I_r(A)) (I_0 = (1)): at such q the
//! translations B form an affine space of dimension 3 − r. For each r the
//! minimal primes P of I_{r+1}([A|c]) ([`minimal_primes_over`]) with I_r(A) ⊄ P
//! are the stratum's components (rank A = r on a dense open subset); the
//! *holes* of P are the components of P + I_r(A), where the rank drops.
//! Real points: n2 = w² + x² + y² + z² vanishes at no real q ≠ 0, so a
//! component containing n2 has no rotation and is discarded; so is one
//! with another checkable certificate of that ([`super::reality`]). Every
//! other component is kept: with an exact real sample point (rational, or
//! algebraic in a [`NumberField`] or a [`Biquad`]) at which both ranks are
//! recomputed exactly, or, when none is found, as *reality not decided*
//! ([`Reality::Undecided`]; the list is then not proved complete). No
//! prime leaves the list on a failed search.
//!
//! Canonical form: strata listed by rank descending, components within a
//! stratum in the order of [`Decomposition`].

use super::minors::minor_ideal;
use super::reality::Certificate;
use super::{eval_in, LinearModel};
use crate::error::Result;
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, NumberField, RationalField, Ring};
use crate::matrix::{rank, Matrix};
use crate::poly::dense;
use crate::poly::groebner::decompose::{
    contains_all_over, minimal_primes_over, CoefficientDomain, Factorer, Prime, Rationals,
};
use crate::poly::groebner::{normal_form, Options};
use crate::poly::{Poly, PolyRing};
use std::cmp::Ordering;

/// An exact real point of a component, with the ranks there.
#[derive(Clone, Debug, PartialEq)]
pub struct RealPoint<E> {
    /// The exact coordinates, when all are rational.
    pub rational: Option<Vec<E>>,
    /// Coordinates (w, x, y, z) as canonical text (an algebraic one as
    /// `a` with `a` named by its minimal polynomial in `field`).
    pub coords: Vec<String>,
    /// The number field of an algebraic coordinate (`a: t^2 - 3, a ≈ 1.732`).
    pub field: Option<String>,
    /// The coordinates in floating point (for display and sampling only).
    pub approx: Vec<f64>,
    /// rank A at the point, exactly.
    pub rank_a: usize,
    /// rank [A|c] at the point, exactly.
    pub rank_ac: usize,
}

impl<E> RealPoint<E> {
    /// Whether a translation exists at the point.
    pub fn admissible(&self) -> bool {
        self.rank_a == self.rank_ac
    }
}

/// What is known about the real points of a component.
#[derive(Clone, Debug, PartialEq)]
pub enum Reality<E> {
    /// An exact real point with q ≠ 0.
    Point(RealPoint<E>),
    /// n2 lies in the prime: its only real point is q = 0 (no rotation).
    OnlyOrigin,
    /// No real point but q = 0, by a checkable [`Certificate`] other than
    /// n2 ([`Certificate::check`] recomputes it).
    Absent(Certificate<E>),
    /// Neither an exact real point nor a certificate of absence was found:
    /// the component stays in the list, its reality not decided (the
    /// verdict is then `open`).
    Undecided,
}

impl<E> Reality<E> {
    /// Whether the prime is proved to have no real point but q = 0 (n2
    /// in it, or a certificate): only such a prime leaves the list.
    pub fn absent(&self) -> bool {
        matches!(self, Reality::OnlyOrigin | Reality::Absent(_))
    }
}

/// A component of one stratum, or a hole of one. `R` is what is known of
/// its real points: over Q a [`Reality`]; over Q(a) whether n2 lies in the
/// prime (`bool`, only q = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Piece<E, R = Reality<E>> {
    /// The prime.
    pub prime: Prime<E>,
    /// Its real points.
    pub reality: R,
}

impl<E> Piece<E> {
    /// Its real points as canonical text: `q = (…) [field], rank A = …,
    /// rank [A|c] = …`, `only q = 0` (with the certificate's kind when it
    /// is not n2) or `reality not decided`.
    pub fn reality_text(&self) -> String {
        match &self.reality {
            Reality::Point(p) => format!(
                "q = ({}){}, rank A = {}, rank [A|c] = {}",
                p.coords.join(", "),
                p.field.as_ref().map(|f| format!(" ({f})")).unwrap_or_default(),
                p.rank_a,
                p.rank_ac
            ),
            Reality::OnlyOrigin => "only q = 0".into(),
            Reality::Absent(c) => format!("only q = 0 ({})", c.kind()),
            Reality::Undecided => "reality not decided".into(),
        }
    }
}

/// A component of the admissible set: rank A = r generically on it.
#[derive(Clone, Debug, PartialEq)]
pub struct StratumComponent<E, R = Reality<E>> {
    /// The generic rank r of A (and of [A|c]).
    pub rank: usize,
    /// The component.
    pub piece: Piece<E, R>,
    /// Where the rank of A drops (components of P + I_r(A)).
    pub holes: Vec<Piece<E, R>>,
}

/// The whole case analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseAnalysis<E, R = Reality<E>> {
    /// Admissible components not proved free of real rotations, by rank
    /// descending: each with an exact real point, or (reality not
    /// decided) with none found and none shown absent.
    pub components: Vec<StratumComponent<E, R>>,
    /// Components discarded because their only real point is q = 0, proved
    /// (n2 in the prime, or a [`Certificate`]), with their stratum rank.
    pub discarded: Vec<(usize, Piece<E, R>)>,
    /// Every minimal prime found at each level r (of L + I_{r+1}([A|c])
    /// over the pieces L), before filtering: what the certificates compare
    /// with an independent primary decomposition.
    pub levels: Vec<(usize, Vec<Prime<E>>)>,
    /// Whether every kept component and hole is certified prime (the
    /// discarded ones need not be: their real points are q = 0 in any case).
    pub certified: bool,
}

impl<E: PartialEq> CaseAnalysis<E> {
    /// Whether every discarded component contains n2, so its only real
    /// point is q = 0 (a piece set aside by another [`Certificate`] is
    /// not counted here: see [`Self::reality_decided`]).
    pub fn discarded_only_origin(&self) -> bool {
        self.discarded.iter().all(|(_, p)| p.reality == Reality::OnlyOrigin)
    }
    /// The kept components whose reality is not decided
    /// ([`Reality::Undecided`]: no exact real point found, none shown
    /// absent): where there is one the list is not proved to be the list
    /// of components with real rotations.
    pub fn reality_unknown(&self) -> Vec<&Piece<E>> {
        self.components.iter().map(|c| &c.piece).filter(|p| p.reality == Reality::Undecided).collect()
    }
}

impl<E: PartialEq + Clone> CaseAnalysis<E> {
    /// Whether reality is decided everywhere: every kept component has an
    /// exact real point, and every discarded one n2 in it or a certificate
    /// that [`Certificate::check`] accepts against its prime (recomputed
    /// here, so a tampered certificate is rejected).
    pub fn reality_decided<Q: RationalField<Elem = E>>(&self, model: &LinearModel<Q>) -> Result<bool> {
        if !self.reality_unknown().is_empty() {
            return Ok(false);
        }
        for (_, p) in &self.discarded {
            let ok = match &p.reality {
                Reality::OnlyOrigin => normal_form(&model.ring, &model.n2, &p.prime.basis)?.is_zero(),
                Reality::Absent(c) => c.check(&model.ring, &p.prime.basis)?,
                _ => false,
            };
            if !ok {
                return Ok(false);
            }
        }
        Ok(true)
    }
}

/// What the case analysis by rank ([`by_rank`]) asks of its caller besides
/// the coefficient domain: what is known of a prime's real points, whether
/// that proves it has no real rotation, and what to record of each
/// decomposition. Over Q: [`reality`] ([`RealPoints`]); over Q(a): n2 in
/// the prime, and a completeness proof of every decomposition
/// ([`crate::mechanism::boxed::function_field`]).
pub trait RankCases<Q: RationalField> {
    /// What is known of a prime's real points.
    type Reality: Clone;
    /// The real points of the prime `p` (conditions met over Q(a) pushed
    /// to `conditions`).
    fn reality(&mut self, p: &Prime<Q::Elem>, conditions: &mut Vec<Poly<Q::Elem>>) -> Result<Self::Reality>;
    /// Whether `r` proves the prime free of real rotations (it leaves the
    /// list; so do the real points of its subvarieties).
    fn absent(&self, r: &Self::Reality) -> bool;
    /// Called after each decomposition of the case analysis.
    fn decomposed(&mut self, step: Step<Q::Elem>, conditions: &mut Vec<Poly<Q::Elem>>) -> Result<()> {
        let _ = (step, conditions);
        Ok(())
    }
}

/// A matrix of the linear model (A or [A|c]) over the polynomials of Q.
pub type Model<Q> = Matrix<Poly<<Q as Ring>::Elem>>;

/// One decomposition of the case analysis ([`RankCases::decomposed`]).
pub struct Step<E> {
    /// The rank level r.
    pub level: usize,
    /// Whether the generators are P + I_r(A) of a component P (a hole),
    /// else L + I_{r+1}([A|c]) of a piece L of the level above.
    pub hole: bool,
    /// The generators.
    pub gens: Vec<Poly<E>>,
    /// Their minimal primes.
    pub primes: Vec<Prime<E>>,
    /// Wall-clock seconds of the decomposition.
    pub seconds: f64,
}

/// The real points over Q of the linear model's primes ([`reality`]).
pub struct RealPoints<'a, Q: RationalField> {
    /// The linear model.
    pub model: &'a LinearModel<Q>,
}

impl<Q: RationalField> RankCases<Q> for RealPoints<'_, Q> {
    type Reality = Reality<Q::Elem>;
    fn reality(&mut self, p: &Prime<Q::Elem>, _conditions: &mut Vec<Poly<Q::Elem>>) -> Result<Reality<Q::Elem>> {
        reality(self.model, p)
    }
    fn absent(&self, r: &Reality<Q::Elem>) -> bool {
        r.absent()
    }
}

/// Run the case analysis over Q (see the module documentation):
/// [`by_rank`] over [`Rationals`] with the real points of [`reality`].
pub fn case_analysis<Q: RationalField>(
    model: &LinearModel<Q>,
    factor: Factorer<'_, Q>,
    opts: &Options,
) -> Result<CaseAnalysis<Q::Elem>> {
    let (a, ac) = (model.a(), model.ac());
    by_rank(&Rationals, &model.ring, (&a, &ac), factor, opts, &mut RealPoints { model }, &mut Vec::new())
}

/// The case analysis by rank of the linear model A·B = c, `a` = A and `ac`
/// = [A|c], over `domain` (Q, or Q(a) with its conditions pushed to
/// `conditions`). Level by level: V(I_{r+1}([A|c])) lies in
/// V(I_{r+1}(A)), which is covered by the pieces of the level above where
/// rank A ≤ r (its holes and its primes that contain I_{r+1}(A)); so each
/// level decomposes L + I_{r+1}([A|c]) for those pieces L only (pieces
/// with no real rotation by [`RankCases::absent`] are dropped: so are all
/// their subvarieties' real points). The primes at a level are the
/// minimal ones among all found there, sorted by dimension descending
/// then text.
pub fn by_rank<Q: RationalField, D: CoefficientDomain<Q>, S: RankCases<Q>>(
    domain: &D,
    ring: &PolyRing<Q>,
    (a, ac): (&Model<Q>, &Model<Q>),
    factor: Factorer<'_, Q>,
    opts: &Options,
    cases: &mut S,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<CaseAnalysis<Q::Elem, S::Reality>> {
    let mut components = Vec::new();
    let mut discarded = Vec::new();
    let mut certified = true;
    // Pieces (bases) where rank A ≤ the current level; at first all of q-space.
    let mut low: Vec<Vec<Poly<Q::Elem>>> = vec![Vec::new()];
    let mut levels = Vec::new();
    for rank_r in (0..=3usize).rev() {
        let gens = minor_ideal(domain, ring, ac, rank_r + 1, conditions)?;
        let ia = minor_ideal(domain, ring, a, rank_r, conditions)?;
        let mut found: Vec<Prime<Q::Elem>> = Vec::new();
        for l in &low {
            let mut g = l.clone();
            g.extend(gens.iter().cloned());
            let t = std::time::Instant::now();
            let dec = minimal_primes_over(domain, ring, &g, factor, opts, conditions)?;
            let seconds = t.elapsed().as_secs_f64();
            for p in &dec.primes {
                if !found.iter().any(|q| q.basis == p.basis) {
                    found.push(p.clone());
                }
            }
            cases.decomposed(Step { level: rank_r, hole: false, gens: g, primes: dec.primes, seconds }, conditions)?;
        }
        // Keep the minimal ones.
        let mut primes = Vec::new();
        for (i, p) in found.iter().enumerate() {
            let mut redundant = false;
            for (j, q) in found.iter().enumerate() {
                if i != j && contains_all_over(domain, ring, &p.basis, &q.basis, conditions)? {
                    redundant = true;
                }
            }
            if !redundant {
                primes.push(p.clone());
            }
        }
        primes.sort_by_cached_key(|p| (std::cmp::Reverse(p.dimension), p.to_text(ring)));
        levels.push((rank_r, primes.clone()));
        let mut next_low = Vec::new();
        for p in primes {
            let real = cases.reality(&p, conditions)?;
            if rank_r > 0 && contains_all_over(domain, ring, &p.basis, &ia, conditions)? {
                if !cases.absent(&real) {
                    next_low.push(p.basis.clone());
                }
                continue;
            }
            // Only a proved absence leaves the list; a piece whose reality
            // is not decided stays, as a component.
            if cases.absent(&real) {
                discarded.push((rank_r, Piece { prime: p, reality: real }));
                continue;
            }
            let mut holes = Vec::new();
            if rank_r > 0 {
                let mut g = p.basis.clone();
                g.extend(ia.iter().cloned());
                let t = std::time::Instant::now();
                let hd = minimal_primes_over(domain, ring, &g, factor, opts, conditions)?;
                let seconds = t.elapsed().as_secs_f64();
                let step = Step { level: rank_r, hole: true, gens: g, primes: hd.primes.clone(), seconds };
                cases.decomposed(step, conditions)?;
                for h in hd.primes {
                    let re = cases.reality(&h, conditions)?;
                    if !cases.absent(&re) {
                        certified &= h.certified;
                        next_low.push(h.basis.clone());
                        holes.push(Piece { prime: h, reality: re });
                    }
                }
            }
            certified &= p.certified;
            components.push(StratumComponent { rank: rank_r, piece: Piece { prime: p, reality: real }, holes });
        }
        low = next_low;
    }
    Ok(CaseAnalysis { components, discarded, levels, certified })
}

/// Small values tried for the free coordinates of a sample point.
const TRIES: [[i64; 4]; 4] = [[1, 2, 3, 5], [2, 1, 5, 3], [3, 5, 1, 2], [1, 1, 1, 1]];

/// What is known of the real points of the prime (see [`Reality`]): n2
/// in it ([`Reality::OnlyOrigin`]); else an exact real point by the small
/// tries and the separated band search below; where they find none, a
/// certificate of absence ([`reality::certificate`]) or an exact point by
/// the cell decomposition of [`reality::exact_point`] (curves of any
/// genus); else [`Reality::Undecided`]. The searches run first so that
/// the points they find, and every text built on them, are as before.
pub fn reality<Q: RationalField>(model: &LinearModel<Q>, p: &Prime<Q::Elem>) -> Result<Reality<Q::Elem>> {
    let found = search(model, p)?;
    if found != Reality::Undecided {
        return Ok(found);
    }
    if let Some(c) = super::reality::certificate(&model.ring, &p.basis)? {
        return Ok(Reality::Absent(c));
    }
    match super::reality::exact_point(model, &p.basis, p.dimension)? {
        Some(pt) => Ok(Reality::Point(pt)),
        None => Ok(Reality::Undecided),
    }
}

/// The small tries and the separated band search: n2 in the prime, an
/// exact real point, or [`Reality::Undecided`] when they find none.
fn search<Q: RationalField>(model: &LinearModel<Q>, p: &Prime<Q::Elem>) -> Result<Reality<Q::Elem>> {
    let r = &model.ring;
    let k = r.coeff();
    if normal_form(r, &model.n2, &p.basis)?.is_zero() {
        return Ok(Reality::OnlyOrigin);
    }
    let n = r.nvars();
    let lead_var = |g: &Poly<Q::Elem>| (0..n).find(|&i| r.exp(g.terms()[0].0, i) > 0);
    let linear: Vec<&Poly<Q::Elem>> = p.basis.iter().filter(|g| r.degree(g) == Some(1)).collect();
    let nonlinear: Vec<&Poly<Q::Elem>> = p.basis.iter().filter(|g| r.degree(g).unwrap_or(0) > 1).collect();
    let led: Vec<usize> = linear.iter().filter_map(|g| lead_var(g)).collect();
    let free: Vec<usize> = (0..n).filter(|i| !led.contains(i)).collect();
    if nonlinear.len() > 1 {
        return separated_point(model, &linear, &nonlinear, &free);
    }
    for tries in TRIES {
        let mut vals: Vec<Option<Q::Elem>> = vec![None; n];
        // The variable left for the nonlinear element (its highest-degree one).
        let solve_var =
            nonlinear.first().and_then(|f| free.iter().copied().max_by_key(|&i| r.degree_in(f, i).unwrap_or(0)));
        for (j, &i) in free.iter().enumerate() {
            if Some(i) != solve_var {
                vals[i] = Some(k.from_i64(tries[j % 4]));
            }
        }
        let Some(u) = solve_var else {
            let point = complete(model, &linear, &vals, &[])?;
            return Ok(Reality::Point(point_rational(model, &point)?));
        };
        // f restricted: univariate in u (every other variable of f has a
        // value: the basis is reduced).
        let Some(dense_f) = restrict(r, nonlinear[0], &vals, u) else { return Ok(Reality::Undecided) };
        if dense::degree(&dense_f).unwrap_or(0) == 0 {
            continue;
        }
        if let Some(root) = dense::rational_roots(k, &dense_f).into_iter().next() {
            vals[u] = Some(root);
            let point = complete(model, &linear, &vals, &[])?;
            return Ok(Reality::Point(point_rational(model, &point)?));
        }
        let sf = dense::squarefree_part(k, &dense_f);
        if dense::degree(&sf).unwrap_or(0) > 4 {
            continue;
        }
        let nf = match NumberField::real_root(
            k.clone(),
            &sf,
            dense::count_real_roots(k, &sf, &k.neg(&dense::cauchy_bound(k, &sf)), &dense::cauchy_bound(k, &sf))
                .saturating_sub(1),
            "a",
        ) {
            Ok(nf) => nf,
            Err(_) => continue,
        };
        return Ok(Reality::Point(point_algebraic(model, &linear, &vals, u, &nf)?));
    }
    // The small tries give no real value (a conic whose real points need
    // a larger ratio of the other coordinates, as at the box
    // 30/7 × 30/7 × 1): the wider search of the separated case, for which
    // one nonlinear element always separates.
    if nonlinear.len() == 1 {
        return separated_point(model, &linear, &nonlinear, &free);
    }
    Ok(Reality::Undecided)
}

/// Fill the led variables of the linear elements from the assigned ones.
fn complete<Q: RationalField>(
    model: &LinearModel<Q>,
    linear: &[&Poly<Q::Elem>],
    vals: &[Option<Q::Elem>],
    _skip: &[usize],
) -> Result<Vec<Q::Elem>> {
    let r = &model.ring;
    let k = r.coeff();
    let n = r.nvars();
    let mut out: Vec<Q::Elem> = vals.iter().map(|v| v.clone().unwrap_or_else(|| k.zero())).collect();
    for g in linear {
        let lead = (0..n).find(|&i| r.exp(g.terms()[0].0, i) > 0).expect("linear");
        // g = lc·x_lead + rest (rest free of x_lead: the basis is reduced).
        let mut rest = k.zero();
        for (m, c) in g.terms().iter().skip(1) {
            let v = (0..n).find(|&i| r.exp(*m, i) > 0);
            if let Some(v) = v {
                rest = k.add(&rest, &k.mul(c, &out[v]));
            } else {
                rest = k.add(&rest, c);
            }
        }
        out[lead] = k.neg(&k.div(&rest, &g.terms()[0].1)?);
    }
    Ok(out)
}

/// A rational point with its exact ranks.
pub(super) fn point_rational<Q: RationalField>(model: &LinearModel<Q>, pt: &[Q::Elem]) -> Result<RealPoint<Q::Elem>> {
    let r = &model.ring;
    let k = r.coeff();
    let ev = |p: &Poly<Q::Elem>| r.eval(p, pt);
    let a = model.a();
    let ac = model.ac();
    let am = Matrix::from_rows(
        a.rows().map(|row| row.iter().map(ev).collect::<Result<Vec<_>>>()).collect::<Result<Vec<_>>>()?,
    )?;
    let acm = Matrix::from_rows(
        ac.rows().map(|row| row.iter().map(ev).collect::<Result<Vec<_>>>()).collect::<Result<Vec<_>>>()?,
    )?;
    Ok(RealPoint {
        rational: Some(pt.to_vec()),
        coords: pt.iter().map(|v| k.fmt_elem(v)).collect(),
        field: None,
        approx: pt.iter().map(|v| k.to_f64(v)).collect(),
        rank_a: rank(k, &am),
        rank_ac: rank(k, &acm),
    })
}

/// A point whose coordinate `u` is the number-field generator (the other
/// assigned coordinates rational, the led ones linear in the generator).
fn point_algebraic<Q: RationalField>(
    model: &LinearModel<Q>,
    linear: &[&Poly<Q::Elem>],
    vals: &[Option<Q::Elem>],
    u: usize,
    nf: &NumberField<Q>,
) -> Result<RealPoint<Q::Elem>> {
    let r = &model.ring;
    let k = r.coeff();
    let n = r.nvars();
    let mut pt: Vec<Vec<Q::Elem>> = (0..n)
        .map(|i| if i == u { nf.gen() } else { nf.from_base(vals[i].clone().unwrap_or_else(|| k.zero())) })
        .collect();
    for g in linear {
        let lead = (0..n).find(|&i| r.exp(g.terms()[0].0, i) > 0).expect("linear");
        let mut rest = nf.zero();
        for (m, c) in g.terms().iter().skip(1) {
            let term = match (0..n).find(|&i| r.exp(*m, i) > 0) {
                Some(v) => nf.mul(&nf.from_base(c.clone()), &pt[v]),
                None => nf.from_base(c.clone()),
            };
            rest = nf.add(&rest, &term);
        }
        let inv = k.inv(&g.terms()[0].1)?;
        pt[lead] = nf.neg(&nf.mul(&rest, &nf.from_base(inv)));
    }
    let poly = dense::to_text(k, nf.minimal_polynomial(), "t");
    let field = format!("a: {poly} = 0, a ≈ {:.6}", nf.to_f64(&nf.gen()));
    point_in(model, nf, |c| nf.from_base(c.clone()), |v| nf.to_f64(v), &pt, field)
}

/// The point `pt` of K⁴ (K a real field holding Q) with its exact ranks;
/// `field` names K for the report.
pub(crate) fn point_in<Q: RationalField, K: Field>(
    model: &LinearModel<Q>,
    kf: &K,
    lift: impl Fn(&Q::Elem) -> K::Elem,
    approx: impl Fn(&K::Elem) -> f64,
    pt: &[K::Elem],
    field: String,
) -> Result<RealPoint<Q::Elem>> {
    let r = &model.ring;
    let ev = |p: &Poly<Q::Elem>| eval_in(r, kf, &lift, p, pt);
    let a = model.a();
    let ac = model.ac();
    let am = Matrix::from_rows(a.rows().map(|row| row.iter().map(ev).collect()).collect())?;
    let acm = Matrix::from_rows(ac.rows().map(|row| row.iter().map(ev).collect()).collect())?;
    Ok(RealPoint {
        rational: None,
        coords: pt.iter().map(|v| kf.fmt_elem(v)).collect(),
        field: Some(field),
        approx: pt.iter().map(approx).collect(),
        rank_a: rank(kf, &am),
        rank_ac: rank(kf, &acm),
    })
}

/// `f` with every variable but `u` set to its value in `vals`, as a dense
/// polynomial in `u`; `None` when `f` involves a variable without a value.
fn restrict<Q: RationalField>(
    r: &crate::poly::PolyRing<Q>,
    f: &Poly<Q::Elem>,
    vals: &[Option<Q::Elem>],
    u: usize,
) -> Option<Vec<Q::Elem>> {
    let k = r.coeff();
    let mut dense_f = vec![k.zero(); r.degree_in(f, u).unwrap_or(0) as usize + 1];
    for (m, c) in f.terms() {
        let mut t = c.clone();
        for (i, v) in vals.iter().enumerate() {
            let e = r.exp(*m, i);
            if e > 0 && i != u {
                t = k.mul(&t, &k.pow(v.as_ref()?, e as u64));
            }
        }
        let e = r.exp(*m, u) as usize;
        dense_f[e] = k.add(&dense_f[e], &t);
    }
    dense::trim(k, &mut dense_f);
    Some(dense_f)
}

/// At most this many bisections while separating the real roots of the
/// critical polynomial of [`band_tries`] (a safeguard: distinct roots of
/// a squarefree polynomial always separate).
const BAND_MAX_STEPS: usize = 4000;

/// More values for two free coordinates (v0, v1), exact and complete for
/// the chart v0 = 1: every nonlinear element g, quadratic in its own
/// variable u, restricted to (1, t) is c2(t)·u² + c1(t)·u + c0(t), and it
/// has a real root u exactly where its discriminant c1² − 4·c0·c2 is ≥ 0.
/// The real roots of the discriminants and leading coefficients are
/// isolated by Sturm sequences; between two consecutive ones (and beyond
/// the extreme ones) every discriminant has one sign, so one rational t
/// per gap (the simplest in it) decides that whole gap: the candidates
/// returned are those gaps' rationals where every discriminant is
/// positive, each to be solved exactly by [`separated_point`]. So a band
/// of real points of any width is found (the generic box's curve at half
/// sizes 1, 5, 4 has (z/y)² in [125/128, 416/425]); the float scan this
/// replaces missed it. Empty when an element is not of that shape.
fn band_tries<Q: RationalField>(
    r: &crate::poly::PolyRing<Q>,
    nonlinear: &[&Poly<Q::Elem>],
    own: &[usize],
    others: &[usize],
) -> Vec<Vec<Q::Elem>> {
    let k = r.coeff();
    let [v0, v1] = [others[0], others[1]];
    // Per element: (discriminant, leading coefficient) in t.
    let mut conds: Vec<[Vec<Q::Elem>; 2]> = Vec::new();
    for (g, &u) in nonlinear.iter().zip(own) {
        let mut c: Vec<Vec<Q::Elem>> = vec![Vec::new(); 3];
        for (m, coef) in g.terms() {
            let e = r.exp(*m, u) as usize;
            if e > 2 || (0..r.nvars()).any(|i| i != u && i != v0 && i != v1 && r.exp(*m, i) > 0) {
                return Vec::new();
            }
            let d = r.exp(*m, v1) as usize;
            if c[e].len() <= d {
                c[e].resize(d + 1, k.zero());
            }
            c[e][d] = k.add(&c[e][d], coef);
        }
        for ce in &mut c {
            dense::trim(k, ce);
        }
        if c[2].is_empty() {
            return Vec::new();
        }
        let disc =
            dense::sub(k, &dense::mul(k, &c[1], &c[1]), &dense::scale(k, &dense::mul(k, &c[0], &c[2]), &k.from_i64(4)));
        if disc.is_empty() {
            return Vec::new();
        }
        conds.push([disc, c[2].clone()]);
    }
    let critical = conds.iter().fold(vec![k.one()], |acc, [d, c2]| dense::mul(k, &dense::mul(k, &acc, d), c2));
    let critical = dense::squarefree_part(k, &critical);
    let mut samples: Vec<Q::Elem> = Vec::new();
    if dense::degree(&critical).unwrap_or(0) == 0 {
        samples.push(k.zero());
    } else {
        let seq = dense::sturm_sequence(k, &critical);
        let bound = dense::cauchy_bound(k, &critical);
        let half = |a: &Q::Elem, b: &Q::Elem| k.div(&k.add(a, b), &k.from_i64(2)).expect("2 is nonzero");
        // Cells (lo, hi] with exactly one root each, endpoints not roots.
        let mut stack = vec![(k.neg(&bound), bound.clone())];
        let mut cells: Vec<(Q::Elem, Q::Elem)> = Vec::new();
        let mut steps = 0;
        while let Some((lo, hi)) = stack.pop() {
            match dense::count_roots(k, &seq, &lo, &hi) {
                0 => {}
                1 => cells.push((lo, hi)),
                _ => {
                    steps += 1;
                    if steps > BAND_MAX_STEPS {
                        return Vec::new();
                    }
                    let mut mid = half(&lo, &hi);
                    if dense::sign_at(k, &critical, &mid) == Ordering::Equal {
                        mid = half(&mid, &hi);
                    }
                    stack.push((mid.clone(), hi));
                    stack.push((lo, mid));
                }
            }
        }
        cells.sort_by(|a, b| k.cmp(&a.0, &b.0));
        // Shrink adjacent cells until consecutive roots have a gap.
        let mut i = 0;
        while i + 1 < cells.len() {
            if k.cmp(&cells[i].1, &cells[i + 1].0) == Ordering::Less {
                i += 1;
                continue;
            }
            steps += 1;
            if steps > BAND_MAX_STEPS {
                return Vec::new();
            }
            for j in [i, i + 1] {
                let (lo, hi) = cells[j].clone();
                let mut mid = half(&lo, &hi);
                if dense::sign_at(k, &critical, &mid) == Ordering::Equal {
                    mid = half(&mid, &hi);
                }
                cells[j] = if dense::count_roots(k, &seq, &lo, &mid) == 1 { (lo, mid) } else { (mid, hi) };
            }
        }
        samples.push(k.sub(&cells[0].0, &k.one()));
        for w in cells.windows(2) {
            samples.push(simplest_between(k, &w[0].1, &w[1].0));
        }
        samples.push(k.add(&cells[cells.len() - 1].1, &k.one()));
    }
    let mut out: Vec<(usize, Vec<Q::Elem>)> = samples
        .into_iter()
        .filter(|t| {
            conds.iter().all(|[d, c2]| {
                dense::sign_at(k, d, t) == Ordering::Greater && dense::sign_at(k, c2, t) != Ordering::Equal
            })
        })
        .map(|t| (k.fmt_elem(&t).len(), vec![k.one(), t]))
        .collect();
    out.sort_by_key(|(h, _)| *h);
    out.into_iter().map(|(_, v)| v).collect()
}

/// The rational of least denominator (then least absolute numerator) in
/// the closed interval [lo, hi] (lo ≤ hi), by the continued fractions of
/// the Stern–Brocot tree; `lo` itself after 64 steps (never reached for
/// the intervals of [`band_tries`]).
pub(super) fn simplest_between<Q: RationalField>(k: &Q, lo: &Q::Elem, hi: &Q::Elem) -> Q::Elem {
    let floor = |x: &Q::Elem| -> Option<Q::Elem> {
        let (n, d) = k.numer_denom(x);
        let (n, d) = (k.to_small_int(&n)?, k.to_small_int(&d)?);
        Some(k.from_i64(n.div_euclid(d)))
    };
    // lo + (1 / simplest(1/(hi − f), 1/(lo − f))) recursively, with f = ⌊lo⌋.
    fn go<Q: RationalField>(
        k: &Q,
        lo: &Q::Elem,
        hi: &Q::Elem,
        depth: usize,
        floor: &dyn Fn(&Q::Elem) -> Option<Q::Elem>,
    ) -> Option<Q::Elem> {
        if depth > 64 {
            return None;
        }
        let f = floor(lo)?;
        if k.is_zero(&k.sub(&f, lo)) {
            return Some(f);
        }
        let f1 = k.add(&f, &k.one());
        if k.cmp(&f1, hi) != Ordering::Greater {
            return Some(f1);
        }
        // lo, hi in (f, f + 1): f + 1/x with x in [1/(hi − f), 1/(lo − f)].
        let a = k.inv(&k.sub(hi, &f)).ok()?;
        let b = k.inv(&k.sub(lo, &f)).ok()?;
        let x = go(k, &a, &b, depth + 1, floor)?;
        Some(k.add(&f, &k.inv(&x).ok()?))
    }
    go(k, lo, hi, 0, &floor).unwrap_or_else(|| lo.clone())
}

/// The values tried for the `m` free coordinates that are no element's own
/// variable (the primes are homogeneous in q, so one coordinate may be 1):
/// with two, (1, p/q) and (p/q, 1) for every fraction of height ≤
/// [`SEPARATED_HEIGHT`] by increasing height — the real locus of the
/// generic box's curve is a narrow band of such ratios; else [`TRIES`].
fn separated_tries<Q: RationalField>(k: &Q, m: usize) -> Vec<Vec<Q::Elem>> {
    match m {
        0 => vec![Vec::new()],
        1 => vec![vec![k.one()]],
        2 => {
            let mut ratios: Vec<(i64, i64)> = Vec::new();
            for h in 1..=SEPARATED_HEIGHT {
                for q in 1..=h {
                    for p in [h, -h] {
                        if num_integer::gcd(p, q) == 1 {
                            ratios.push((p, q));
                        }
                    }
                    if q < h {
                        for p in [q, -q] {
                            if num_integer::gcd(p, h) == 1 {
                                ratios.push((p, h));
                            }
                        }
                    }
                }
            }
            let mut out = vec![vec![k.one(), k.zero()], vec![k.zero(), k.one()]];
            for (p, q) in ratios {
                let v = k.from_ratio(p, q).expect("q > 0");
                out.push(vec![k.one(), v.clone()]);
                out.push(vec![v, k.one()]);
            }
            out
        }
        _ => TRIES.iter().map(|t| (0..m).map(|j| k.from_i64(t[j % 4])).collect()).collect(),
    }
}

/// The largest height max(|p|, q) of the ratios [`separated_tries`] tries.
pub const SEPARATED_HEIGHT: i64 = 24;

/// A root of one restricted element: rational, or the larger real root
/// (−b + √d)/(2a) of a quadratic a·u² + b·u + c with d = b² − 4ac > 0.
enum Root<E> {
    Rational(E),
    Quadratic { a: E, b: E, d: E },
}

/// A real point of a prime whose several nonlinear basis elements
/// *separate*: each has a variable of its own (free of the linear
/// elements' leading variables, absent from the other nonlinear elements).
/// The other free coordinates take the small values of [`TRIES`]; each
/// element is then univariate in its own variable and is solved exactly
/// (a rational root, else a real root of a quadratic), the point lying in
/// Q, or in Q(√m) or Q(√m, √n) ([`Biquad`]). [`Reality::Undecided`] when
/// the elements do not separate or no try gives a real point (the
/// generic box's genus-1 curve, two quadrics in (w, y, z) and (x, y, z),
/// is found here).
fn separated_point<Q: RationalField>(
    model: &LinearModel<Q>,
    linear: &[&Poly<Q::Elem>],
    nonlinear: &[&Poly<Q::Elem>],
    free: &[usize],
) -> Result<Reality<Q::Elem>> {
    let r = &model.ring;
    let k = r.coeff();
    let n = r.nvars();
    let involves = |g: &Poly<Q::Elem>, i: usize| r.degree_in(g, i).unwrap_or(0) > 0;
    let mut own: Vec<usize> = Vec::new();
    for (j, g) in nonlinear.iter().enumerate() {
        let u = free
            .iter()
            .copied()
            .filter(|&i| {
                involves(g, i)
                    && !own.contains(&i)
                    && nonlinear.iter().enumerate().all(|(l, h)| l == j || !involves(h, i))
            })
            .max_by_key(|&i| r.degree_in(g, i).unwrap_or(0));
        match u {
            Some(u) => own.push(u),
            None => return Ok(Reality::Undecided),
        }
    }
    let others: Vec<usize> = free.iter().copied().filter(|i| !own.contains(i)).collect();
    // The exact band values are computed only when the small ratios fail.
    let band =
        std::iter::once_with(|| if others.len() == 2 { band_tries(r, nonlinear, &own, &others) } else { Vec::new() })
            .flatten();
    'tries: for values in separated_tries(k, others.len()).into_iter().chain(band) {
        let mut vals: Vec<Option<Q::Elem>> = vec![None; n];
        for (&i, v) in others.iter().zip(values) {
            vals[i] = Some(v);
        }
        let mut roots = Vec::new();
        for (g, &u) in nonlinear.iter().zip(&own) {
            let Some(f) = restrict(r, g, &vals, u) else { return Ok(Reality::Undecided) };
            if dense::degree(&f).unwrap_or(0) == 0 {
                continue 'tries;
            }
            if let Some(root) = dense::rational_roots(k, &f).into_iter().next() {
                roots.push(Root::Rational(root));
                continue;
            }
            let sf = dense::squarefree_part(k, &f);
            if dense::degree(&sf) != Some(2) {
                continue 'tries;
            }
            let (c, b, a) = (sf[0].clone(), sf[1].clone(), sf[2].clone());
            let d = k.sub(&k.mul(&b, &b), &k.mul(&k.from_i64(4), &k.mul(&a, &c)));
            if k.sign(&d) != Ordering::Greater {
                continue 'tries;
            }
            roots.push(Root::Quadratic { a, b, d });
        }
        // √(p/q) = √(p·q)/q: the integer radicands p·q.
        let mut radicands = Vec::new();
        for root in &roots {
            if let Root::Quadratic { d, .. } = root {
                let (p, q) = k.numer_denom(d);
                match k.to_small_int(&k.mul(&p, &q)).and_then(|v| u64::try_from(v).ok()) {
                    Some(v) => radicands.push(v),
                    None => continue 'tries,
                }
            }
        }
        if radicands.is_empty() {
            for (root, &u) in roots.iter().zip(&own) {
                if let Root::Rational(v) = root {
                    vals[u] = Some(v.clone());
                }
            }
            let point = complete(model, linear, &vals, &[])?;
            return Ok(Reality::Point(point_rational(model, &point)?));
        }
        let Ok(bq) = Biquad::for_radicands(k.clone(), &radicands) else { continue 'tries };
        let lift = |c: &Q::Elem| bq.from_base(c.clone());
        let mut pt: Vec<Elem<Q>> = (0..n).map(|i| lift(vals[i].as_ref().unwrap_or(&k.zero()))).collect();
        for (root, &u) in roots.iter().zip(&own) {
            pt[u] = match root {
                Root::Rational(v) => lift(v),
                Root::Quadratic { a, b, d } => {
                    let (p, q) = k.numer_denom(d);
                    let pq = k.to_small_int(&k.mul(&p, &q)).and_then(|v| u64::try_from(v).ok());
                    let Some(s) = pq.and_then(|v| bq.sqrt_int(v)) else { continue 'tries };
                    let sqrt_d = bq.mul(&s, &lift(&k.inv(&q)?));
                    let two_a = lift(&k.mul(&k.from_i64(2), a));
                    bq.div(&bq.sub(&sqrt_d, &lift(b)), &two_a)?
                }
            };
        }
        for g in linear {
            let lead = (0..n).find(|&i| r.exp(g.terms()[0].0, i) > 0).expect("linear");
            let mut rest = bq.zero();
            for (m, c) in g.terms().iter().skip(1) {
                let term = match (0..n).find(|&i| r.exp(*m, i) > 0) {
                    Some(v) => bq.mul(&lift(c), &pt[v]),
                    None => lift(c),
                };
                rest = bq.add(&rest, &term);
            }
            pt[lead] = bq.neg(&bq.div(&rest, &lift(&g.terms()[0].1))?);
        }
        let (m1, m2) = bq.radicands();
        let field = format!("Q(sqrt({m1}), sqrt({m2}))");
        return Ok(Reality::Point(point_in(model, &bq, lift, |v| bq.to_f64(v), &pt, field)?));
    }
    Ok(Reality::Undecided)
}
