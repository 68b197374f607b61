//! Proof family `rotational-manifold`: claim C03 (Tarnai's statement that
//! the admissible rotations are exactly those about an axis in a principal
//! plane or along a body diagonal), decided by the exact case analysis of
//! [`crate::mechanism::manifold`]: the factored 4×4 minors of [A|c], the
//! rank-stratified prime decomposition, exact ranks at real sample points,
//! the components of {(R, b)} and where they meet; plus a numeric sampling
//! cross-check (family-level, labelled numeric).
//!
//! C03 is reported under its two natural readings (CLAIMS.md: "where two
//! natural definitions give different answers, it reports both"), each
//! with its own verdict, finding and witness:
//!
//! - *as printed* (the converse): every valid displacement has its axis in
//!   a principal plane or along a body diagonal, and no other rotation
//!   admits a translation. `proved` when no admissible component's
//!   rotations lie outside the claimed families (principal planes,
//!   body-diagonal lines), else `refuted`.
//! - *as an exact description* of the valid set: the admissible set is
//!   exactly the claimed families with their closed forms. `proved` if
//!   moreover every claimed rotation admits a translation (no hole without
//!   one) and every component of {(R, b)} is a closed-form family;
//!   `corrected` when only that fails (the correction lists the holes and
//!   the extra components); `refuted` when a rotation lies outside.
//!
//! The headline verdict uses the reading as printed (the converse): the
//! verdicts are defined on the printed statement (`corrected` means false
//! as printed), and as printed C03 holds. The exact-description reading,
//! with its correction (holes, CBP translation planes), is reported beside
//! it with its own verdict.

use crate::error::{Error, Result};
use crate::field::{QMal, RationalField, Ring};
use crate::matrix::{rank, Matrix};
use crate::mechanism::constraints::{self, check_point};
use crate::mechanism::frames::{vertex, Frame};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::manifold::components::{self, Component};
use crate::mechanism::manifold::strata::{CaseAnalysis, Reality};
use crate::mechanism::manifold::{self, sampling, LinearModel, ManifoldBudget};
use crate::mechanism::mobility::{generic_mobility, mobility_of_points};
use crate::mechanism::motions;
use crate::mechanism::rotation::{self, RotationModel};
use crate::poly::groebner::decompose::contains_all;
use crate::proof::family::FamilyOutcome;
use crate::proof::verdict::{decide, Block, Obligation, Reading, Witness};
use std::time::Instant;

/// The sampling seed (fixed: the run is reproducible).
pub const SEED: u64 = 0x7E7A_9A12;
/// Poses tried by the sampling cross-check.
pub const SAMPLES: usize = 10_000;
/// Classification tolerance of the sampling cross-check.
pub const TOLERANCE: f64 = 1e-6;

/// Exact ranks (A, [A|c]) of the model at a rational quaternion.
pub fn ranks_at<Q: RationalField>(model: &LinearModel<Q>, q: &[i64; 4]) -> Result<(usize, usize)> {
    let r = &model.ring;
    let k = r.coeff();
    let pt: Vec<Q::Elem> = q.iter().map(|&v| k.from_i64(v)).collect();
    let ev = |m: Matrix<crate::poly::Poly<Q::Elem>>| -> Result<Matrix<Q::Elem>> {
        Matrix::from_rows(
            m.rows()
                .map(|row| row.iter().map(|p| r.eval(p, &pt)).collect::<Result<Vec<_>>>())
                .collect::<Result<Vec<_>>>()?,
        )
    };
    Ok((rank(k, &ev(model.a())?), rank(k, &ev(model.ac())?)))
}

fn q_witness(q: &[i64; 4], what: &str, value: String) -> Witness {
    Witness {
        point: ["w", "x", "y", "z"].iter().zip(q).map(|(n, v)| (n.to_string(), v.to_string())).collect(),
        what: what.into(),
        value,
    }
}

/// The exact pose R = half-turn about z, b = (1, 0, 0): Q'i = R·Qi + b.
/// All twelve conditions are evaluated there (the correction's witness:
/// a displacement outside every closed form).
fn cbp_translated_pose<Q: RationalField>(k: Q) -> Result<(bool, usize)> {
    let sys = constraints::derive(k.clone())?;
    let mut point = Vec::new();
    let mut pts: Vec<[Q::Elem; 3]> = Vec::new();
    for i in 1..=4 {
        let v = vertex(Frame::Q, i);
        let p = [k.from_i64(-v[0] + 1), k.from_i64(-v[1]), k.from_i64(v[2])];
        point.extend(p.iter().cloned());
        pts.push(p);
    }
    let holds = check_point(&sys, &point)?.holds();
    let pts: [[Q::Elem; 3]; 4] = pts.try_into().expect("four vertices");
    Ok((holds, mobility_of_points(&k, &pts)?))
}

/// The sampling targets: each component's rotation prime as f64 polynomials.
fn targets<Q: RationalField>(
    model: &LinearModel<Q>,
    ca: &CaseAnalysis<Q::Elem>,
    comps: &[Component],
) -> Vec<sampling::Target> {
    let r = &model.ring;
    let mut out: Vec<sampling::Target> = ca
        .components
        .iter()
        .zip(comps)
        .map(|(c, comp)| sampling::Target {
            name: comp.name.clone(),
            generators: c.piece.prime.basis.iter().map(|g| sampling::float_terms(r, g)).collect(),
        })
        .collect();
    // Lower-dimensional (more special) components first.
    out.sort_by_key(|t| std::cmp::Reverse(t.generators.len()));
    out
}

/// The family-level checks of the generic infinitesimal mobility of each
/// closed-form component (type I in the three planes, type 3 along the
/// four body diagonals with e_z = 1), in that order.
fn component_mobilities<Q: RationalField>(sys: &constraints::ConstraintSystem<Q>) -> Result<Vec<Obligation>> {
    let mut checks = Vec::new();
    for plane in motions::PLANES {
        let (m, _) = motions::type_i(sys, plane)?;
        let g = generic_mobility(&m)?;
        checks.push(Obligation::check(
            format!("component {}: generic infinitesimal mobility {g} (≥ its dimension 2)", m.name),
            g >= 2,
        ));
    }
    for e in motions::body_diagonals().into_iter().filter(|e| e[2] == 1) {
        let (m, _) = motions::type_3(sys, e)?;
        let g = generic_mobility(&m)?;
        checks.push(Obligation::check(
            format!("component {}: generic infinitesimal mobility {g} (≥ its dimension 1)", m.name),
            g >= 1,
        ));
    }
    Ok(checks)
}

/// The perturbable inputs of the family (see [`run_with`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// The number of claimed families: 3 principal planes and 4
    /// body-diagonal lines, 7.
    pub claimed_families: usize,
    /// Whether the body-diagonal lines (type 3) are among the claimed
    /// families; the paper's claim names them.
    pub body_diagonals: bool,
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests).
    pub rotation: RotationModel,
}

impl Input {
    /// The families of C03.
    pub fn paper() -> Self {
        Input { claimed_families: 7, body_diagonals: true, rotation: RotationModel::EULER_RODRIGUES }
    }
    /// These inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        Input { rotation, ..self }
    }
}

/// The family: C03, on the paper's inputs.
pub fn run() -> Result<FamilyOutcome> {
    run_with(&Input::paper())
}

/// The family on the inputs `input`, over malachite.
pub fn run_with(input: &Input) -> Result<FamilyOutcome> {
    run_on(QMal, input)
}

/// The family on the inputs `input`, with coefficients in `q` (either
/// backend; the report is the same text on both).
pub fn run_on<Q: RationalField>(q: Q, input: &Input) -> Result<FamilyOutcome> {
    let start = Instant::now();
    // The analysis presumes that the model's M(q) is n2 times a rotation
    // (MᵀM = n2²·I, det M = n2³, proved as polynomial identities in
    // w, x, y, z). A model that fails them is refused here, naming the
    // identity, before the case analysis would spend its budgets on a
    // system that describes no motion (a flipped sign took 80 s).
    let (qring, _, qrot) = rotation::general_in(q.clone(), input.rotation)?;
    if let Some(bad) = rotation::orthogonality(&qring, &qrot).into_iter().find(|i| !i.holds()) {
        return Err(Error::Step {
            step: "rotation model",
            error: Box::new(Error::ImproperRotation { what: format!("{} fails identically", bad.name) }),
        });
    }
    let mechanism = Mechanism::cube().with_rotation(input.rotation);
    let model = manifold::linear_model_for(&mechanism, q.clone())?;
    let sys = constraints::derive_for(&mechanism, q.clone())?;
    let r = &model.ring;
    // Four independent computations side by side (issue #13 goal 5): the
    // exact analysis, the negative control's analysis of a flipped model,
    // the generic mobilities of the closed-form components, and the
    // numeric projections of the sampling (classified below, once the
    // components are known). Each result is used as a sequential run
    // would use it, so the report is the same.
    let budget = ManifoldBudget::default();
    let bad = model.with_flipped_c(0);
    let ((analysis, bad_analysis), (mobilities, projected)) = rayon::join(
        || {
            rayon::join(
                || manifold::analyse(&model, &sys, &budget),
                || -> Result<_> { Ok((budget.minors(&bad)?, budget.cases(&bad)?)) },
            )
        },
        || rayon::join(|| component_mobilities(&sys), || sampling::project_all(SAMPLES, SEED)),
    );
    let manifold::Analysis { minors: fm, cases: ca, components: comps } = analysis?;
    let mut obligations = Vec::new();
    obligations.push(Obligation::check(
        format!(
            "the 15 4×4 minors of [A|c] factor into certified irreducibles (each product checked to expand to its minor); gcd = {}",
            fm.gcd_factors.to_text(r)
        ),
        fm.certified(),
    ));
    obligations.push(Obligation::check(
        format!(
            "every prime of the case analysis is certified prime ({} components, {} discarded with no real rotation since n2 = w² + x² + y² + z² lies in them)",
            ca.components.len(),
            ca.discarded.len()
        ),
        ca.certified,
    ));
    obligations.push(Obligation::check(
        format!(
            "every discarded piece of the case analysis contains n2 (so its only real point is q = 0); {} of {} discarded with no real point found and n2 not in them",
            ca.reality_unknown().len(),
            ca.discarded.len()
        ),
        ca.discarded_only_origin() && ca.reality_unknown().is_empty(),
    ));
    // Claimed families: principal planes and body-diagonal lines.
    let families = components::known_families(q.clone())?;
    let claimed: Vec<&components::Family<Q>> = families
        .iter()
        .filter(|f| match f.id {
            components::FamilyId::TypeI(_) => true,
            components::FamilyId::Type3(_) => input.body_diagonals,
            _ => false,
        })
        .collect();
    let claimed_ideal = |f: &components::Family<Q>| -> Result<Option<Vec<crate::poly::Poly<Q::Elem>>>> {
        Ok(ca.components.iter().find_map(|c| {
            components::identify(&model, &c.piece.prime.basis, c.piece.prime.dimension, &families)
                .ok()
                .flatten()
                .filter(|g| g.name == f.name)
                .map(|_| c.piece.prime.basis.clone())
        }))
    };
    let mut outside = Vec::new();
    let mut extra = Vec::new();
    for (c, comp) in ca.components.iter().zip(&comps) {
        let Reality::Point(pt) = &c.piece.reality else { continue };
        obligations.push(Obligation::check(
            format!(
                "{}: at q = ({}) rank A = {} = rank [A|c] = {} (exact), the generic rank of the component",
                comp.name,
                pt.coords.join(", "),
                pt.rank_a,
                pt.rank_ac
            ),
            pt.rank_a == c.rank && pt.rank_ac == c.rank,
        ));
        // Inside some claimed family's rotations?
        let mut inside = false;
        for f in &claimed {
            if let Some(b) = claimed_ideal(f)? {
                inside |= contains_all(r, &c.piece.prime.basis, &b)?;
            }
        }
        if !inside {
            outside.push(comp.name.clone());
        }
        if !comp.closed_form {
            extra.push(comp.clone());
        }
    }
    let present = claimed.iter().filter(|f| comps.iter().any(|c| c.name == f.name)).count();
    obligations.push(Obligation::count(
        "claimed families (3 principal planes, 4 body-diagonal lines) found as components of the admissible set",
        input.claimed_families,
        present,
    ));
    // Holes: claimed rotations with no translation.
    let mut holes_without = Vec::new();
    for (c, comp) in ca.components.iter().zip(&comps) {
        for h in &c.holes {
            if let Reality::Point(pt) = &h.reality {
                let covered = ca
                    .components
                    .iter()
                    .any(|d| d.rank < c.rank && contains_all(r, &h.prime.basis, &d.piece.prime.basis).unwrap_or(false));
                if !pt.admissible() && !covered {
                    let gens: Vec<String> = h.prime.basis.iter().map(|g| format!("${}$", r.fmt_elem(g))).collect();
                    holes_without.push((comp.name.clone(), gens.join(", ")));
                    obligations.push(Obligation::check(
                        format!(
                            "hole {} of {}: at q = ({}){} rank A = {} < rank [A|c] = {}: no translation (exact)",
                            h.prime.to_text(r),
                            comp.name,
                            pt.coords.join(", "),
                            pt.field.as_ref().map(|f| format!(" ({f})")).unwrap_or_default(),
                            pt.rank_a,
                            pt.rank_ac
                        ),
                        pt.rank_a < pt.rank_ac,
                    ));
                }
            }
        }
    }
    // Witnesses of the correction.
    let (cbp_holds, cbp_mob) = cbp_translated_pose(q.clone())?;
    let w_cbp = Witness {
        point: vec![("R".into(), "half-turn about z".into()), ("b".into(), "(1, 0, 0)".into())],
        what: "all twelve conditions (1a)-(1l)".into(),
        value: if cbp_holds { "0".into() } else { "nonzero".into() },
    };
    obligations.push(
        Obligation::check(
            format!("the pose R = half-turn about z, b = (1, 0, 0) (not Chen's b = 0 of type 1) satisfies all twelve conditions exactly; its infinitesimal mobility is {cbp_mob}"),
            cbp_holds,
        )
        .with_witness(w_cbp.clone()),
    );
    let hole_q = [0, 0, 1, 2];
    let (ha, hac) = ranks_at(&model, &hole_q)?;
    let w_hole = q_witness(&hole_q, "rank A, rank [A|c]", format!("{ha}, {hac}"));
    obligations.push(
        Obligation::check(
            format!("the half-turn q = (0, 0, 1, 2) (axis in the yz plane, on no cube axis) admits no translation: rank A = {ha} < rank [A|c] = {hac}"),
            ha < hac,
        )
        .with_witness(w_hole.clone()),
    );
    // Negative control 1: a rotation off the manifold, axis (1, 2, 3).
    let off = [1, 1, 2, 3];
    let (oa, oac) = ranks_at(&model, &off)?;
    let w_off = q_witness(&off, "rank A, rank [A|c]", format!("{oa}, {oac}"));
    obligations.push(
        Obligation::check(
            format!("negative control: q = (1, 1, 2, 3) (axis (1, 2, 3)) admits no translation: rank A = {oa}, rank [A|c] = {oac}"),
            oa == 3 && oac == 4,
        )
        .with_witness(w_off.clone()),
    );
    // Negative control 2: a flipped sign in one c entry.
    let (bad_fm, bad_ca) = bad_analysis?;
    let plane_pt = [1, 2, 3, 0];
    let (ba, bac) = ranks_at(&bad, &plane_pt)?;
    let changed = bad_fm.to_text(&bad) != fm.to_text(&model) && bad_ca != ca;
    obligations.push(
        Obligation::check(
            format!(
                "negative control: with the sign of c flipped in row 1 the minors' factorisation and the case analysis change ({} components instead of {}), and the type I xy point q = (1, 2, 3, 0) is rejected: rank A = {ba} < rank [A|c] = {bac}",
                bad_ca.components.len(),
                ca.components.len()
            ),
            changed && ba < bac,
        )
        .with_witness(q_witness(&plane_pt, "rank A, rank [A|c] of the flipped system", format!("{ba}, {bac}"))),
    );
    // Reading 1, as printed (the converse): no admissible rotation lies
    // outside the principal planes and body diagonals.
    let converse = decide(Some(outside.is_empty()), false);
    // Reading 2, an exact description: every claimed family is a
    // component, nothing else is admissible, no claimed rotation lacks a
    // translation. The correction (the computed component list) holds when
    // no admissible rotation lies outside and every claimed family is there.
    let all_present = present == input.claimed_families && present == claimed.len();
    let exact_holds = outside.is_empty() && holes_without.is_empty() && extra.is_empty() && all_present;
    let exact = decide(Some(exact_holds), outside.is_empty() && all_present);
    let outside_text = if outside.is_empty() { "none".to_string() } else { outside.join(", ") };
    let converse_finding = format!(
        "Every admissible rotation has its axis in a principal plane or along a body diagonal: each of the {} components with real rotations lies in a claimed family (outside: {outside_text}); a rotation off them, such as q = (1, 1, 2, 3), admits no translation. The holes and the CBP translation planes lie inside the claimed families and do not contradict this reading.",
        comps.len()
    );
    let exact_finding = format!(
        "The claimed families are {present} of the {} components, but {} claimed rotations admit no translation ({}) and {} component(s) of {{(R, b)}} are not closed-form families ({}): the valid set is the computed component list, not the claimed families with their closed forms.",
        comps.len(),
        if holes_without.is_empty() { "no" } else { "some" },
        if holes_without.is_empty() { "none" } else { "table" },
        extra.len(),
        extra.iter().map(|c| c.name.clone()).collect::<Vec<_>>().join(", ")
    );
    let verdict = converse;
    let gcd_text = {
        let content = r.coeff().fmt_elem(&fm.gcd_factors.content);
        let mut fs: Vec<String> = if content == "1" { Vec::new() } else { vec![content] };
        for (g, e) in &fm.gcd_factors.factors {
            let t = r.fmt_elem(g);
            let t = if t.contains(' ') { format!("({t})") } else { t };
            fs.push(if *e == 1 { t } else { format!("{t}^{e}") });
        }
        format!("${}$", fs.join("*"))
    };
    let mut details = vec![Block::table(
        "The admissible components with real rotations",
        &["component", "dimension", "closed-form family"],
        comps
            .iter()
            .map(|c| {
                vec![c.name.clone(), c.dimension.to_string(), if c.closed_form { "yes" } else { "no" }.to_string()]
            })
            .collect(),
    )];
    if !holes_without.is_empty() {
        details.push(Block::table(
            "Claimed rotations that admit no translation (generators of the prime ideal)",
            &["family", "rotations without a translation"],
            holes_without.iter().map(|(c, g)| vec![c.clone(), g.clone()]).collect(),
        ));
    }
    let finding = format!(
        "Line model (six coplanarity conditions, b from A(q)·B = c(q)). The 15 4×4 minors of [A|c] have gcd {}; the rank-stratified decomposition gives {} admissible components with real rotations (table). Every admissible rotation has its axis in a principal plane or along a body diagonal (no component outside: {}). As an exact description of the valid set the claim needs a correction: {} claimed rotations admit no translation ({}); and {} component(s) of {{(R, b)}} are not closed-form families: {}.",
        gcd_text,
        comps.len(),
        if outside.is_empty() { "none".to_string() } else { outside.join(", ") },
        if holes_without.is_empty() { "no" } else { "some" },
        if holes_without.is_empty() { "none" } else { "table" },
        extra.len(),
        extra.iter().map(|c| format!("{} — {}", c.name, c.parameterization)).collect::<Vec<_>>().join("; ")
    ) + &format!(
        " Two readings (CLAIMS.md): as printed, the converse, {}; as an exact description of the valid set, {}. The headline verdict uses the reading as printed (verdicts are defined on the printed statement); the exact-description reading and its correction are reported beside it.",
        converse.verdict(),
        exact.verdict()
    );
    let readings = vec![
        Reading::new("as printed (the converse)", converse, true, converse_finding, Some(w_off)),
        Reading::new(
            "as an exact description of the valid set",
            exact,
            false,
            exact_finding,
            Some(if holes_without.is_empty() { w_cbp } else { w_hole }),
        ),
    ];
    let claim = super::exact_claim(
        "C03",
        verdict,
        "rank-stratified prime decomposition of the minors of [A|c]",
        start,
        finding,
        obligations,
    )
    .with_readings(readings)
    .with_details(details);
    let mut out = FamilyOutcome::new("rotational-manifold", vec![claim], Vec::new());
    // Family-level checks: generic mobility of each component.
    out.checks.extend(mobilities?);
    out.checks.push(Obligation::check(
        format!(
            "component CBP z with translations: infinitesimal mobility {cbp_mob} at b = (1, 0, 0) (≥ its dimension 2)"
        ),
        cbp_mob >= 2,
    ));
    // Sampling cross-check.
    let s = sampling::classify(&targets(&model, &ca, &comps), &projected, TOLERANCE);
    out.checks.push(Obligation::check(
        format!(
            "numeric cross-check: {} of {} random poses converged, {} classified into a listed component, {} unclassified",
            s.converged, s.tried, s.classified, s.unclassified
        ),
        s.unclassified == 0 && s.converged > 0,
    ));
    out.data.set_components(comps)?;
    out.data.set_sampling(s)?;
    Ok(out)
}
