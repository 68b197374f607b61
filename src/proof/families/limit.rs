//! Proof family `limit`: claim C18, the physical limit of the type I
//! continuum around BP (Eq. (5)), by exact computation
//! (see [`crate::mechanism::limit`]).

use crate::error::Result;
use crate::field::{Field, NumberField, QMal, RationalField, Ring};
use crate::mechanism::constraints;
use crate::mechanism::labels::Plane;
use crate::mechanism::limit::{eq5_conic, eq5_squared_is_conic, quadrant_limit};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::motions;
use crate::mechanism::rotation::RotationModel;
use crate::proof::family::{FamilyOutcome, Formula};
use crate::proof::verdict::{decide, Block, ClaimResult, Exactness, Obligation};
use std::time::Instant;

/// The perturbable inputs of the family (see [`run_with`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// tan²θ where the limit conic meets θi = θj: 2 (tan θ = √2, the TV).
    pub diagonal_tan2: i64,
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests).
    pub rotation: RotationModel,
}

impl Input {
    /// The values of C18 (Eq. (5) as read).
    pub fn paper() -> Self {
        Input { diagonal_tan2: 2, rotation: RotationModel::EULER_RODRIGUES }
    }
    /// These inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        Input { rotation, ..self }
    }
}

fn c18<Q: RationalField>(q0: Q, input: &Input, formulas: &mut Vec<Formula>) -> Result<ClaimResult> {
    let start = Instant::now();
    let sys = constraints::derive_for(&Mechanism::cube().with_rotation(input.rotation), q0.clone())?;
    let mut obligations = Vec::new();
    let (xy, _) = motions::type_i(&sys, Plane::Xy)?;
    let ring = &xy.ring;
    let squared = eq5_squared_is_conic(ring);
    obligations.push(Obligation::check(
        "Eq. (5) as read, squared in quaternion terms (tan(θ/2) = r/w, θi/θ = x/r): w²(r² + 10xy) − (w(x + y) + 4xy)² = −8xy·(2xy + w(x + y) − w²)",
        squared,
    ));
    let conic = eq5_conic(ring, (1, 1));
    formulas.push(Formula {
        name: "Eq. (5) as a conic in q = (w, x, y, 0), first quadrant".into(),
        text: format!("{} = 0", ring.fmt_elem(&conic)),
        latex: format!("{} = 0", ring.fmt_latex(&conic)),
    });
    let (mut coincide_all, mut rays_all) = (true, true);
    let mut found = Vec::new();
    for plane in motions::PLANES {
        for signs in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
            let q = quadrant_limit(&sys, plane, signs)?;
            let coin = q.coincidence.map(|(a, b)| format!("Q{a}=P{b}"));
            let rays_ok = q.rays_checked.iter().all(|(_, inside, outside)| *inside && !*outside);
            coincide_all &= coin.is_some();
            rays_all &= rays_ok;
            obligations.push(Obligation::check(
                format!(
                    "{plane} quadrant {signs:?}: every coordinate of Qk − Pl is divisible by the Eq. (5) conic: {}",
                    coin.clone().unwrap_or("none".into())
                ),
                coin.is_some(),
            ));
            obligations.push(Obligation::check(
                format!("{plane} quadrant {signs:?}: physical just inside the conic and not just outside, on {} rays from BP (exact rational points)", q.rays_checked.len()),
                rays_ok,
            ));
            found.push(vec![
                plane.to_string(),
                format!("$({}, {})$", signs.0, signs.1),
                coin.map_or("none".into(), |c| c.replace('=', " = ")),
            ]);
        }
    }
    // Special values. θi = θj: on the conic 2x² + 2x − 1 = 0 (w = 1), so
    // x = (√3 − 1)/2 in Q(√3); tan²(θ/2) = 2x², tan²θ = 4T²/(1 − T²)².
    let f = NumberField::sqrt(q0.clone(), 3)?;
    let x = f.div(&f.sub(&f.gen(), &f.one()), &f.from_i64(2))?;
    let on = f.sub(&f.add(&f.mul(&f.from_i64(2), &f.mul(&x, &x)), &f.mul(&f.from_i64(2), &x)), &f.one());
    let t2 = f.mul(&f.from_i64(2), &f.mul(&x, &x));
    let one_m = f.sub(&f.one(), &t2);
    let tan2 = f.div(&f.mul(&f.from_i64(4), &t2), &f.mul(&one_m, &one_m))?;
    let diag = f.is_zero(&on) && tan2 == f.from_i64(input.diagonal_tan2);
    obligations.push(Obligation::check(
        format!(
            "θi = θj: x = (√3 − 1)/2 lies on the conic and tan²θ = {} exactly (tan θ = √{})",
            f.fmt_elem(&tan2),
            input.diagonal_tan2
        ),
        diag,
    ));
    // θi = 0: the conic is w·y − w² = 0, y = w, tan(θ/2) = 1, θ = π/2.
    let k = q0;
    let axis = ring.eval(&conic, &[k.one(), k.zero(), k.one()])? == k.zero();
    obligations.push(Obligation::check("θi = 0: the conic meets the axis at y = w, tan(θ/2) = 1, θ = π/2", axis));
    // Negative control: a perturbed conic (w² → 2w²) is no vertex coincidence.
    let bad = ring.sub(&conic, &ring.mul(&ring.gen(0), &ring.gen(0)));
    let (pts, den) = xy.moved();
    let coincides = pts.iter().any(|p| {
        (1..=4).any(|pj| {
            let v = crate::mechanism::frames::vertex(crate::mechanism::frames::Frame::P, pj);
            (0..3).all(|c| ring.exact_div(&ring.sub(&p[c], &ring.scale(&den, &k.from_i64(v[c]))), &bad).is_some())
        })
    });
    obligations.push(Obligation::check(
        "negative control: the perturbed conic 2xy + w(x + y) − 2w² makes no vertex coincide",
        !coincides,
    ));
    // Proved exactly: Eq. (5) is the conic on which a vertex of Q meets a
    // vertex of P (the frames stop there), with its special values. That
    // it is the physical limit — every pose inside it physical, no other
    // boundary met earlier — is checked at exact points on rays only: a
    // failing point refutes it exactly, passing points prove it for no
    // region, so the claim stays open (issue #24 section 5).
    let exact = squared && coincide_all && diag && axis;
    let verdict = decide(if exact && rays_all { None } else { Some(false) }, false);
    let status = match (exact, rays_all) {
        (true, true) => "Open: what is proved exactly is the conic and what happens on it; that the region inside it is the physical one is checked at exact points on rays from BP only, not proved over the whole plane.",
        (false, _) => "Refuted: an exact identity of the conic or of its special values fails (see the obligations).",
        (true, false) => "Refuted: an exact point on a ray from BP inside the conic is not physical, or one outside is (see the obligations).",
    };
    let finding = format!(
        "{status} Eq. (5) as read is, in quaternion terms q = (w, x, y, 0), the conic 2|x||y| + w(|x| + |y|) − w² = 0. On it a vertex of Q meets a vertex of P exactly (every coordinate of Qk − Pl is a multiple of the conic), so the two edge pairs through those vertices cross at the common vertex — the frames stop there. Inside the conic every edge pair meets inside both segments, outside some does not: checked exactly at points on rays from BP, not for every point. For θi = θj the conic gives tan θ = √2 (the TV), for θi = 0 it gives θ = π/2 (the CP). Coincidences per plane and quadrant: see the table."
    );
    Ok(ClaimResult::new(
        "C18",
        verdict,
        "exact identities on the conic; the interior at exact points on rays only (not proved for every point)",
        Exactness::Exact,
        start.elapsed().as_secs_f64(),
        finding,
        obligations,
    )
    .with_details([Block::table(
        "The vertices that meet on the Eq. (5) conic, per plane and quadrant (signs of the two components)",
        &["plane", "quadrant", "coincidence"],
        found,
    )]))
}

/// The family: C18, on the paper's values.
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
    let mut formulas = Vec::new();
    let claims = vec![c18(q, input, &mut formulas)?];
    Ok(FamilyOutcome::new("limit", claims, formulas))
}
