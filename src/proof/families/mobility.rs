//! Proof family `mobility`: claim C20, the three-degree-of-freedom region
//! where two planes of the rotational manifold meet, decided by the exact
//! rank of the twist Jacobian (see [`crate::mechanism::mobility`]).
//!
//! Definition used: the infinitesimal mobility of a pose is 6 minus the
//! rank of the Jacobian of the six coplanarity conditions with respect to a
//! twist of Q. C20 holds when (a) at BP, at CBP and along every type 1 motion
//! (the lines where two planes meet) the mobility is 3, and (b) at a generic
//! point of each plane (type I), and along type 2 motions, it is 2 — so the
//! third freedom lives only on the intersection lines, which have no extent
//! within the planes.

use crate::error::Result;
use crate::field::{QMal, RationalField};
use crate::mechanism::constraints;
use crate::mechanism::labels::{Axis, Plane};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::mobility::{generic_mobility, mobility_at, mobility_of_points};
use crate::mechanism::motions;
use crate::mechanism::rotation::RotationModel;
use crate::proof::family::FamilyOutcome;
use crate::proof::verdict::{decide, Block, ClaimResult, Exactness, Fact, Obligation};
use std::time::Instant;

/// The perturbable inputs of the family (see [`run_with`]): the
/// mobilities C20 states.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// The mobility where two planes meet (type 1 lines, BP, CBP): 3.
    pub on_lines: usize,
    /// The mobility at a generic point of a plane (type I, type 2): 2.
    pub in_planes: usize,
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests).
    pub rotation: RotationModel,
}

impl Input {
    /// The mobilities of C20.
    pub fn paper() -> Self {
        Input { on_lines: 3, in_planes: 2, rotation: RotationModel::EULER_RODRIGUES }
    }
    /// These inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        Input { rotation, ..self }
    }
}

fn c20<Q: RationalField>(k: Q, input: &Input) -> Result<ClaimResult> {
    let start = Instant::now();
    let sys = constraints::derive_for(&Mechanism::cube().with_rotation(input.rotation), k.clone())?;
    let mut obligations = Vec::new();
    let mut on_lines = true;
    let mut found = Vec::new();
    let mut facts = Vec::new();
    // The mobilities computed on the lines and in the planes: the finding
    // states these values, not the expected ones.
    let (mut line_values, mut plane_values): (Vec<usize>, Vec<usize>) = (Vec::new(), Vec::new());
    for axis in Axis::ALL {
        let (m, _) = motions::type_1(&sys, axis)?;
        let g = generic_mobility(&m)?;
        // (w, t): BP at (1, 0), CP at (1, 1) (θ = π/2), CBP at (0, 1) (θ = π).
        let bp = mobility_at(&m, &[k.one(), k.zero()])?;
        let cp = mobility_at(&m, &[k.one(), k.one()])?;
        let cbp = mobility_at(&m, &[k.zero(), k.one()])?;
        let want = input.on_lines;
        on_lines &= g == want && bp == want && cbp == want;
        line_values.extend([g, bp, cbp]);
        obligations.push(Obligation::count(
            format!("{}: generic infinitesimal mobility (rank over Q(w, t))", m.name),
            want,
            g,
        ));
        obligations.push(Obligation::count(format!("{}: mobility at BP", m.name), want, bp));
        obligations.push(Obligation::count(format!("{}: mobility at CBP", m.name), want, cbp));
        facts.push(Fact::new(format!("{}: mobility at CP", m.name), cp));
        found.push(vec![m.name.clone(), g.to_string(), bp.to_string(), cp.to_string(), cbp.to_string()]);
    }
    let mut in_planes = true;
    for plane in motions::PLANES {
        let (m, _) = motions::type_i(&sys, plane)?;
        let g = generic_mobility(&m)?;
        in_planes &= g == input.in_planes;
        plane_values.push(g);
        obligations.push(Obligation::count(
            format!("{}: generic infinitesimal mobility (rank over Q(w, x, y))", m.name),
            input.in_planes,
            g,
        ));
        found.push(vec![m.name.clone(), g.to_string(), "—".into(), "—".into(), "—".into()]);
        for sign in [1, -1] {
            let (m2, _) = motions::type_2(&sys, plane, sign)?;
            let g2 = generic_mobility(&m2)?;
            in_planes &= g2 == input.in_planes;
            plane_values.push(g2);
            obligations.push(Obligation::count(
                format!("{}: generic infinitesimal mobility", m2.name),
                input.in_planes,
                g2,
            ));
        }
    }
    let mut t3 = Vec::new();
    for e in motions::body_diagonals() {
        let (m, _) = motions::type_3(&sys, e)?;
        let g = generic_mobility(&m)?;
        obligations.push(Obligation::check(
            format!("{}: generic infinitesimal mobility {g} (at least the 1 of the motion itself)", m.name),
            g >= 1,
        ));
        t3.push(g);
    }
    let t3: Vec<String> = t3.iter().map(|g| g.to_string()).collect();
    found.push(vec!["type 3 (8 directions)".into(), t3.join(", "), "—".into(), "—".into(), "—".into()]);
    // Negative control: the claim of three freedoms must fail off the
    // lines — at the type I point (w, x, y) = (2, 1, 3), in the xy plane but
    // on no axis, the rank computation must report 2, not 3.
    let (xy, _) = motions::type_i(&sys, Plane::Xy)?;
    let off = mobility_at(&xy, &[k.from_i64(2), k.from_i64(1), k.from_i64(3)])?;
    obligations.push(Obligation::check(
        format!("negative control: at (w, x, y) = (2, 1, 3) of type I xy (on no axis) the mobility is {off}, not 3"),
        off == 2,
    ));
    let pts: [[Q::Elem; 3]; 4] = std::array::from_fn(|i| {
        let v = crate::mechanism::frames::vertex(crate::mechanism::frames::Frame::Q, i + 1);
        std::array::from_fn(|c| k.from_i64(v[c]))
    });
    let bp_direct = mobility_of_points(&k, &pts)?;
    obligations.push(Obligation::check(
        format!("BP from its vertex coordinates directly: mobility {bp_direct} (agrees with the families)"),
        bp_direct == input.on_lines,
    ));
    let values = |v: &mut Vec<usize>| {
        v.sort_unstable();
        v.dedup();
        v.iter().map(|g| g.to_string()).collect::<Vec<_>>().join(" or ")
    };
    let conclusion = if on_lines && in_planes {
        "the three-freedom region has no extent within the planes (table)".to_string()
    } else {
        format!(
            "not the mobilities expected ({} on the lines, {} in the planes; table)",
            input.on_lines, input.in_planes
        )
    };
    let finding = format!(
        "Definition: infinitesimal mobility = 6 − rank of the Jacobian of the six coplanarity conditions with respect to a twist of Q. Along the type 1 lines (where two planes meet), at BP and at CBP it is {}; at generic points of each plane (type I) and along type 2 it is {} — {conclusion}.",
        values(&mut line_values),
        values(&mut plane_values),
    );
    Ok(ClaimResult::new(
        "C20",
        decide(Some(on_lines && in_planes), false),
        "exact rank of the twist Jacobian",
        Exactness::Exact,
        start.elapsed().as_secs_f64(),
        finding,
        obligations,
    )
    .with_facts(facts)
    .with_details([Block::table(
        "Infinitesimal mobility along each motion",
        &["motion", "generic", "BP", "CP", "CBP"],
        found,
    )]))
}

/// The family: C20, on the paper's mobilities.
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
    Ok(FamilyOutcome::new("mobility", vec![c20(q, input)?], Vec::new()))
}
