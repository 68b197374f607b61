//! Proof family `closed-forms`: Chen's closed-form motions (Section 4.5)
//! substituted into the twelve derived constraints and proved to vanish
//! identically, the lost Eq. (13) derived, Eq. (18) checked per direction,
//! and the motion properties of Section 3. Claims C04–C12.

use super::{exact_claim as claim, holds, refuted, witness};
use crate::error::Result;
use crate::field::{QMal, QNum, RationalField, Ring};
use crate::mechanism::constraints::{self, ConstraintSystem};
use crate::mechanism::labels::{Axis, Plane};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::motions::{self, Motion, MotionKind, MotionProof};
use crate::mechanism::paper::{self, eq13_readings, RatVec};
use crate::mechanism::properties::properties;
use crate::mechanism::rotation::RotationModel;
use crate::mechanism::translation::Translation;
use crate::mechanism::{rotation, translation};
use crate::poly::{Poly, PolyRing};
use crate::proof::family::{FamilyOutcome, Formula};
use crate::proof::verdict::{decide, Block, ClaimResult, EquationVerdict, Fact, Obligation};
use std::time::Instant;

/// The perturbable inputs of the family (see [`run_with`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// The coefficient c of C11's correction b = −e1e2e3 · c·L e/cos θ of
    /// Eq. (18), as a fraction: 2/3 (the printed coefficient; the correction
    /// changes only the sign).
    pub c11_coefficient: (i64, i64),
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests).
    pub rotation: RotationModel,
}

impl Input {
    /// The closed forms of the paper.
    pub fn paper() -> Self {
        Input { c11_coefficient: (2, 3), rotation: RotationModel::EULER_RODRIGUES }
    }
    /// The paper's inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        Input { rotation, ..self }
    }
}

/// "All twelve residuals of `proof` vanish identically."
fn proves<E>(proof: &MotionProof<E>) -> Obligation {
    Obligation::check(
        format!("{}: all {} residual numerators are the zero polynomial", proof.motion, proof.checks.len()),
        proof.holds() && proof.checks.len() == 12,
    )
}

/// "`proof` fails, with an exact witness" (a negative control).
fn rejects<E>(what: &str, proof: &MotionProof<E>) -> Obligation {
    let fail = proof.failures().next();
    let ok = fail.is_some_and(|f| f.witness.is_some());
    let o = Obligation::check(format!("{what} is rejected with an exact witness"), ok);
    match fail.and_then(|f| f.witness.as_ref().map(|w| (f, w))) {
        Some((f, w)) => o.with_witness(witness(&f.name, w)),
        None => o,
    }
}

fn vec_text<Q: RationalField>(r: &PolyRing<Q>, num: &[Poly<Q::Elem>; 3], den: &Poly<Q::Elem>) -> (String, String) {
    let t =
        format!("({}, {}, {}) / ({})", r.fmt_elem(&num[0]), r.fmt_elem(&num[1]), r.fmt_elem(&num[2]), r.fmt_elem(den));
    let l = format!(
        "\\frac{{1}}{{{}}}\\left({},\\; {},\\; {}\\right)",
        r.fmt_latex(den),
        r.fmt_latex(&num[0]),
        r.fmt_latex(&num[1]),
        r.fmt_latex(&num[2])
    );
    (t, l)
}

/// The derived translations (type I per plane, type 3 per direction) in
/// canonical text, for the backend-agreement obligation.
fn translation_texts<Q: RationalField>(k: Q) -> Result<Vec<String>> {
    let sys = constraints::derive(k)?;
    let mut out = Vec::new();
    for plane in motions::PLANES {
        let (m, t) = motions::type_i(&sys, plane)?;
        out.push(format!("{}: {}", m.name, vec_text(&m.ring, &t.num, &t.den).0));
    }
    for e in motions::body_diagonals() {
        let (m, t) = motions::type_3(&sys, e)?;
        out.push(format!("{}: {}", m.name, vec_text(&m.ring, &t.num, &t.den).0));
    }
    Ok(out)
}

/// `q = (w, x, y, 0)`: the quaternion of a motion family, for formula names.
fn quaternion_text<Q: RationalField>(m: &Motion<Q>) -> String {
    match &m.quaternion {
        Some(q) => format!("q = ({})", q.iter().map(|c| m.ring.fmt_elem(c)).collect::<Vec<_>>().join(", ")),
        None => "q = (none)".into(),
    }
}

fn equal<Q: RationalField>(r: &PolyRing<Q>, a: &RatVec<Q::Elem>, t: &Translation<Q::Elem>) -> bool {
    paper::difference(r, a, &t.num, &t.den).iter().all(|d| d.is_zero())
}

fn c08<Q: RationalField>(q: Q, model: RotationModel) -> Result<ClaimResult> {
    let start = Instant::now();
    let (k, t, rot) = rotation::xy_trig_in(q.clone(), model)?;
    let ok = rotation::compare_matrix(&k, "Eq. (10)", &rotation::eq10(&k, &t), &rot)?;
    let mut obligations: Vec<Obligation> =
        ok.iter().map(|i| Obligation::check(format!("{} equals the quaternion rotation", i.name), i.holds())).collect();
    let general = rotation::quaternion_identities_in(q, model)?;
    obligations.extend(general.iter().map(holds::<Q>));
    let bad = rotation::compare_matrix(&k, "Eq. (10) transposed", &rotation::eq10_transposed(&k, &t), &rot)?;
    let bad_ok = bad.iter().any(|i| !i.holds() && i.witness.is_some());
    obligations.push(Obligation::check(
        "negative control: the transpose of Eq. (10) (rotation by -θ) is refuted with a witness",
        bad_ok,
    ));
    let printed = ok.iter().all(|i| i.holds());
    Ok(claim(
        "C08",
        decide(Some(printed), false),
        "entrywise identity in Q(r), r^2 = x^2 + y^2",
        start,
        "All nine entries of Eq. (10) with L = 1 - cos θ equal the right-handed Euler–Rodrigues rotation about (θi, θj, 0)/θ, written with the quaternion (w, x, y, 0): cos θ = (w² − x² − y²)/n2, sin θ·θi/θ = 2wx/n2.".into(),
        obligations,
    ))
}

fn c09<Q: RationalField>(sys: &ConstraintSystem<Q>, xy: &Motion<Q>) -> Result<ClaimResult> {
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut planes = Vec::new();
    for k in 1..=3 {
        let m = motions::conjugate(xy, k);
        obligations.push(proves(&motions::prove(sys, &m)?));
        planes.push(motions::plane_of(&m.ring, &m.rotation).map_or("none", Plane::name));
    }
    // Printed assignment (Eq. (12), Section 4.5): T1 = T for yz(1),
    // T2 = Tᵀ for zx(2), T3 = I for xy(3).
    let printed = planes == ["yz", "zx", "xy"];
    let mut distinct = planes.clone();
    distinct.sort();
    distinct.dedup();
    obligations.push(Obligation::check(
        format!("the axes of T_k R T_kᵀ, k = 1, 2, 3, lie in three distinct principal planes: {planes:?}"),
        distinct.len() == 3 && !planes.contains(&"none"),
    ));
    let facts = vec![Fact::new("the plane of the axis of T_k R T_kᵀ for k = 1, 2, 3", planes.join(", "))];
    let m = motions::conjugate(xy, 1);
    let bad = m.with_translation("T1 R T1ᵀ with b not transformed", xy.b_num.clone(), xy.b_den.clone());
    obligations.push(rejects("negative control: T1 R T1ᵀ with the untransformed b", &motions::prove(sys, &bad)?));
    Ok(claim(
        "C09",
        decide(Some(printed), false),
        "substitution of T_k(R T_kᵀ q + b)",
        start,
        format!("q_ij = T_k(R T_kᵀ q + b) satisfies all twelve constraints for k = 1, 2, 3, carrying the xy-plane solution to the planes {} — the printed assignment T1 = T (yz), T2 = Tᵀ (zx), T3 = I (xy).", planes.join(", ")),
        obligations,
    )
    .with_facts(facts))
}

fn c10<Q: RationalField>(sys: &ConstraintSystem<Q>, formulas: &mut Vec<Formula>) -> Result<ClaimResult> {
    let start = Instant::now();
    let q = sys.ring.coeff();
    let mut obligations = Vec::new();
    let mut xy = None;
    for plane in motions::PLANES {
        let (m, t) = motions::type_i(sys, plane)?;
        obligations.push(Obligation::check(
            format!("{}: b solved exactly from the linear coplanarity system, consistent and in lowest terms", m.name),
            t.consistent() && t.lowest_terms,
        ));
        obligations.push(proves(&motions::prove(sys, &m)?));
        let (text, latex) = vec_text(&m.ring, &t.num, &t.den);
        formulas.push(Formula {
            name: format!("b {} (derived Eq. (13)), {}", m.name, quaternion_text(&m)),
            text,
            latex,
        });
        if plane == Plane::Xy {
            xy = Some((m, t));
        }
    }
    let (m, t) = xy.expect("the xy plane is in PLANES");
    // Readings of the lost Eq. (13) built from the printed M (14), N (15).
    let p = paper::eq14_15(q.clone())?;
    let mut matching = Vec::new();
    for reading in eq13_readings() {
        let b = p.reading(&reading);
        let same = equal(&p.ring, &b, &t);
        let proof = motions::prove(sys, &m.with_translation(reading.name(), b.num.clone(), b.den.clone()))?;
        if same {
            obligations.push(proves(&proof));
            matching.push(reading.name());
        } else {
            obligations.push(rejects(&format!("reading {}", reading.name()), &proof));
        }
    }
    let fragment = matching.iter().any(|n| n.contains("-N*thj"));
    obligations.push(Obligation::check(
        format!("exactly one reading of Eq. (13) from M, N of Eqs. (14)–(15) equals the derived b, and it carries the surviving fragment −Nθj: {matching:?}"),
        matching.len() == 1 && fragment,
    ));
    for axis in Axis::ALL {
        let (m1, t1) = motions::type_1(sys, axis)?;
        obligations.push(Obligation::check(
            format!("{}: b vanishes (θi = 0 or θj = 0)", m1.name),
            t1.num.iter().all(|b| b.is_zero()),
        ));
    }
    for plane in motions::PLANES {
        for sign in [1, -1] {
            let (m2, _) = motions::type_2(sys, plane, sign)?;
            obligations.push(proves(&motions::prove(sys, &m2)?));
        }
    }
    for i in 0..3 {
        let mut b = m.b_num.clone();
        b[i] = m.ring.neg(&b[i]);
        let v = m.with_translation(format!("b{} flipped", i + 1), b, m.b_den.clone());
        obligations.push(rejects(
            &format!("negative control: type I xy with the sign of b{} flipped", i + 1),
            &motions::prove(sys, &v)?,
        ));
    }
    let mut b = m.b_num.clone();
    b[2] = m.ring.scale(&b[2], &q.from_ratio(5, 4)?);
    obligations.push(rejects(
        "negative control: type I xy with b3 scaled by 5/4",
        &motions::prove(sys, &m.with_translation("b3 perturbed", b, m.b_den.clone()))?,
    ));
    // The backend-agreement check runs both libraries whichever backend
    // carries the family (a differential cross-check, not a conversion).
    let (texts, mal, num) = (translation_texts(q.clone())?, translation_texts(QMal)?, translation_texts(QNum)?);
    obligations
        .push(Obligation::check("malachite and num derive byte-identical translations", mal == num && texts == mal));
    let (bt, _) = vec_text(&m.ring, &t.num, &t.den);
    let derived_ok = obligations.iter().all(|o| o.checked());
    let verdict = decide(Some(matching.len() == 1 && fragment), derived_ok);
    Ok(claim(
        "C10",
        verdict,
        "symbolic solve of A b = c; substitution",
        start,
        format!(
            "Eq. (13) is lost in the scan; derived here (xy plane, quaternion (w, x, y, 0), n2 = w² + x² + y²): b = ${bt}$, i.e. b = (−Nθj, Nθi, −M) with M = 2Lθiθj/θ² (14) = 4xy/n2 and N = M sin θ/[θ(1 + cos θ)] (15), Nθi = 4x²y/(w·n2). Of the 16 sign/order readings only this one holds; b vanishes for θi = 0 or θj = 0; defined for w ≠ 0 (θ ≠ π). All three planes, types 1 and 2 satisfy all twelve constraints identically."
        ),
        obligations,
    ))
}

fn c11<Q: RationalField>(input: &Input, sys: &ConstraintSystem<Q>, formulas: &mut Vec<Formula>) -> Result<ClaimResult> {
    let start = Instant::now();
    let q = sys.ring.coeff();
    // The correction's coefficient relative to the printed 2/3.
    let (cn, cd) = input.c11_coefficient;
    let relative = q.div(&q.from_ratio(cn, cd)?, &q.from_ratio(2, 3)?)?;
    let mut obligations = Vec::new();
    let (mut holds_dirs, mut fails_dirs) = (Vec::new(), Vec::new());
    let mut corrected_all = true;
    let (mut eq17_all, mut derived_all) = (true, true);
    let (mut eq17_count, mut derived_count) = (0usize, 0usize);
    for e in motions::body_diagonals() {
        let (k, tr, rot) = rotation::type3_trig_in(q.clone(), e, sys.mechanism.rotation_model())?;
        let ids = rotation::compare_matrix(&k, "Eq. (17)", &rotation::eq17(&k, &tr), &rot)?;
        eq17_all &= ids.iter().all(|i| i.holds());
        eq17_count += usize::from(ids.iter().all(|i| i.holds()));
        obligations.push(Obligation::check(
            format!("e = {e:?}: Eq. (17) equals the quaternion rotation (1, s e), tan(θ/2) = √3 s"),
            ids.iter().all(|i| i.holds()),
        ));
        let (m, t) = motions::type_3(sys, e)?;
        let derived = proves(&motions::prove(sys, &m)?);
        derived_all &= derived.checked();
        derived_count += usize::from(derived.checked());
        obligations.push(derived);
        let (text, latex) = vec_text(&m.ring, &t.num, &t.den);
        formulas.push(Formula { name: format!("b {} (derived), {}", m.name, quaternion_text(&m)), text, latex });
        let (ring, b18) = paper::eq18(q.clone(), e)?;
        let printed = equal(&ring, &b18, &t);
        let literal = motions::prove(sys, &m.with_translation("Eq. (18) as read", b18.num.clone(), b18.den.clone()))?;
        let sign = q.mul(&q.from_i64(-e.iter().product::<i64>()), &relative);
        let corrected = RatVec { num: b18.num.clone().map(|p| ring.scale(&p, &sign)), den: b18.den.clone() };
        let corr_ok = equal(&ring, &corrected, &t);
        corrected_all &= corr_ok;
        obligations.push(Obligation::check(
            format!("e = {e:?}: the correction −e1e2e3 · {cn}Le/({cd} cos θ) equals the derived b"),
            corr_ok,
        ));
        if printed {
            obligations.push(proves(&literal));
            holds_dirs.push(e);
        } else {
            obligations.push(rejects(&format!("e = {e:?}: Eq. (18) as read"), &literal));
            fails_dirs.push(e);
        }
    }
    let printed_all = fails_dirs.is_empty();
    Ok(claim(
        "C11",
        decide(Some(printed_all), corrected_all),
        "substitution per body diagonal, s = tan(θ/2)/√3",
        start,
        format!(
            "Eq. (17) is right for all eight directions. Eq. (18) as read holds for {} of them and fails (wrong sign) for {} (table); the derived translation is b = −e1e2e3 · 2L e/(3 cos θ) = 4s²/(3s² − 1)·(ey ez, ez ex, ex ey) with s = tan(θ/2)/√3, valid for every direction.",
            holds_dirs.len(),
            fails_dirs.len()
        ),
        obligations,
    )
    .with_details([Block::table(
        "Eq. (18) as read, per body diagonal e",
        &["e", "Eq. (18) as read"],
        holds_dirs
            .iter()
            .map(|e| (e, "holds"))
            .chain(fails_dirs.iter().map(|e| (e, "fails (wrong sign)")))
            .map(|(e, v)| vec![format!("$({}, {}, {})$", e[0], e[1], e[2]), v.to_string()])
            .collect(),
    )])
    .with_equations([
        EquationVerdict::new(
            "16",
            decide(Some(derived_all), false),
            if derived_all {
                "the form q' = R q + b of the eight type 3 motions, each derived and proved".to_string()
            } else {
                format!("the form q' = R q + b of the type 3 motions: derived and proved for {derived_count} of the eight only")
            },
        ),
        EquationVerdict::new(
            "17",
            decide(Some(eq17_all), false),
            format!("Eq. (17) equals the quaternion rotation for {}", directions(eq17_count)),
        ),
        EquationVerdict::new(
            "18",
            decide(Some(printed_all), corrected_all),
            format!(
                "Eq. (18) as read holds for {} directions and fails (wrong sign) for {}; the correction −e1e2e3 · {cn}Le/({cd} cos θ) equals the derived b for all eight: {}",
                holds_dirs.len(),
                fails_dirs.len(),
                if corrected_all { "yes" } else { "no" }
            ),
        ),
        EquationVerdict::new(
            "19",
            decide(Some(eq17_all), false),
            format!("the axis f = e/√3 of the check of Eq. (17), right for {}", directions(eq17_count)),
        ),
    ]))
}

/// "all eight directions" when `n` is 8, else "n of the eight directions
/// only" (the reasons of the equation verdicts state what was counted).
fn directions(n: usize) -> String {
    if n == 8 {
        "all eight directions".to_string()
    } else {
        format!("{n} of the eight directions only")
    }
}

fn c12<Q: RationalField>(q: Q, mechanism: &Mechanism) -> Result<ClaimResult> {
    let start = Instant::now();
    let sys = constraints::derive_scaled_for(mechanism, q.clone())?;
    let unscaled = constraints::derive_for(mechanism, q.clone())?;
    let (xy, t) = motions::type_i(&unscaled, Plane::Xy)?;
    let ring = motions::param_ring(q, &["w", "x", "y", "sc"])?;
    let emb = |p: &Poly<Q::Elem>| xy.ring.substitute(p, &ring, &[ring.gen(0), ring.gen(1), ring.gen(2)]);
    let sc = ring.gen(3);
    let rot = mechanism.rotation_model().rotation(&ring, &[ring.gen(0), ring.gen(1), ring.gen(2), ring.zero()]);
    let derived = translation::derive(&sys, &ring, &rot, Some(&sc))?;
    let num = t.num.iter().map(|p| Ok(ring.mul(&sc, &emb(p)?))).collect::<Result<Vec<_>>>()?;
    let bstar = RatVec { num: num.try_into().expect("three"), den: emb(&t.den)? };
    let scales = equal(&ring, &bstar, &derived);
    let b_num: Vec<_> = t.num.iter().map(&emb).collect::<Result<_>>()?;
    let motion = Motion {
        name: "type I xy, frames scaled by sc".into(),
        kind: MotionKind::TypeI,
        ring: ring.clone(),
        quaternion: None,
        rotation: rot,
        b_num: b_num.try_into().expect("three"),
        b_den: emb(&t.den)?,
        scale: Some(sc.clone()),
    };
    let mut obligations = vec![
        Obligation::check(
            "with frames scaled by sc (edge a = 2√2·sc), the derived b equals sc·b*(θ)",
            scales && derived.consistent(),
        ),
        proves(&motions::prove(&sys, &motion)?),
    ];
    let wrong = Motion { name: "scaled frames, b not scaled".into(), b_den: ring.mul(&sc, &emb(&t.den)?), ..motion };
    obligations.push(rejects("negative control: scaled frames with the unscaled b*", &motions::prove(&sys, &wrong)?));
    Ok(claim(
        "C12",
        decide(Some(scales), false),
        "symbolic scale sc; solve and substitute",
        start,
        "With P and Q scaled by sc = a/(2√2), the translation solved from the coplanarity conditions is exactly sc·b*(θ), and the scaled motion satisfies all twelve scaled constraints (Eq. (4)).".into(),
        obligations,
    ))
}

fn c04_to_c07<Q: RationalField>(sys: &ConstraintSystem<Q>) -> Result<Vec<ClaimResult>> {
    let mut out = Vec::new();
    // C04: type 1, b = 0, centroids coincide.
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut c04 = true;
    for axis in Axis::ALL {
        let (m, t) = motions::type_1(sys, axis)?;
        let zero = t.num.iter().all(|b| b.is_zero());
        let p = properties(&m);
        c04 &= zero && p.centroids_coincide.holds();
        obligations.push(Obligation::check(format!("{}: b vanishes identically", m.name), zero));
        obligations.push(holds::<Q>(&p.centroids_coincide));
        obligations.push(proves(&motions::prove(sys, &m)?));
    }
    out.push(claim("C04", decide(Some(c04), false), "derived b; centroid identity", start, "For a type 1 rotation (θ along a cube axis) the derived translation vanishes identically, so the frame centroids stay coincident.".into(), obligations));

    // C05: type 1, an opposite edge pair of each frame stays bisected, not orthogonal.
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut c05 = true;
    let mut found = Vec::new();
    for axis in Axis::ALL {
        let (m, _) = motions::type_1(sys, axis)?;
        let p = properties(&m);
        let bis = p.bisected_pairs();
        let orth = p.orthogonal_pairs();
        // The bisected pairs must give one pair of opposite edges of each frame.
        let opposite = bis.len() == 2 && {
            let v: Vec<[usize; 4]> = p
                .pairs
                .iter()
                .filter(|pp| pp.bisected())
                .map(|pp| [pp.pair.r, pp.pair.s, pp.pair.t, pp.pair.u])
                .collect();
            let disjoint = |a: [usize; 2], b: [usize; 2]| a.iter().all(|i| !b.contains(i));
            disjoint([v[0][0], v[0][1]], [v[1][0], v[1][1]]) && disjoint([v[0][2], v[0][3]], [v[1][2], v[1][3]])
        };
        c05 &= opposite && orth.is_empty();
        obligations.push(Obligation::check(
            format!("{}: pairs {:?} stay bisected identically (opposite edges of each frame)", m.name, bis),
            opposite,
        ));
        for pp in &p.pairs {
            if pp.bisected() {
                obligations.push(refuted::<Q>(
                    format!("{}: {} is not orthogonal (witness)", m.name, pp.pair.name()),
                    &pp.orthogonal,
                ));
            }
        }
        found.push(vec![m.name.clone(), bis.join(", ")]);
    }
    out.push(
        claim("C05", decide(Some(c05), false), "bisection identities along the motion", start, "During a type 1 rotation exactly one pair of opposite edges of each frame stays bisected (table), and no pair stays orthogonal (exact witnesses).".into(), obligations)
            .with_details([Block::table("The paired edges that stay bisected", &["motion", "bisected pairs"], found)]),
    );

    // C06: type 2.
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut c06 = true;
    let mut found = Vec::new();
    for plane in motions::PLANES {
        for sign in [1, -1] {
            let (m, _) = motions::type_2(sys, plane, sign)?;
            let p = properties(&m);
            let orth = p.orthogonal_pairs();
            let (pb, qb) = (p.p_bisected_pairs(), p.q_bisected_pairs());
            let ok = orth.len() == 2 && pb.len() == 1 && qb.len() == 1 && !p.centroids_coincide.holds();
            c06 &= ok;
            obligations.push(Obligation::check(
                format!("{}: orthogonal {:?}; P edge bisected in {:?}; Q edge bisected in {:?}", m.name, orth, pb, qb),
                ok,
            ));
            obligations
                .push(refuted::<Q>(format!("{}: the centroids separate (witness)", m.name), &p.centroids_coincide));
            found.push(vec![m.name.clone(), orth.join(", "), pb.join(", "), qb.join(", ")]);
        }
    }
    out.push(
        claim("C06", decide(Some(c06), false), "orthogonality/bisection identities", start, "During a type 2 rotation two edge pairs stay orthogonal and one edge of each frame stays bisected (table); the centroids separate.".into(), obligations)
            .with_details([Block::table(
                "Orthogonal pairs and bisected edges along each type 2 motion",
                &["motion", "orthogonal pairs", "P edge bisected in", "Q edge bisected in"],
                found,
            )]),
    );

    // C07: type 3.
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut c07 = true;
    for e in motions::body_diagonals() {
        let (m, _) = motions::type_3(sys, e)?;
        let p = properties(&m);
        let none =
            p.orthogonal_pairs().is_empty() && p.p_bisected_pairs().is_empty() && p.q_bisected_pairs().is_empty();
        c07 &= none && p.b_parallel_axis.holds();
        obligations.push(Obligation::check(format!("{}: no pair stays orthogonal or bisected", m.name), none));
        obligations.push(holds::<Q>(&p.b_parallel_axis));
    }
    out.push(claim("C07", decide(Some(c07), false), "identities and witnesses per direction", start, "During a type 3 rotation no edge pair stays orthogonal or bisected (each refuted by an exact witness), and b × e vanishes identically: the centroid of Q translates along the rotation axis.".into(), obligations));
    Ok(out)
}

/// The family: C04–C12, on the paper's closed forms.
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
    let mechanism = Mechanism::cube().with_rotation(input.rotation);
    let sys = constraints::derive_for(&mechanism, q.clone())?;
    let (xy, _) = motions::type_i(&sys, Plane::Xy)?;
    let mut formulas = Vec::new();
    let mut claims = c04_to_c07(&sys)?;
    claims.push(c08(q.clone(), input.rotation)?);
    claims.push(c09(&sys, &xy)?);
    claims.push(c10(&sys, &mut formulas)?);
    claims.push(c11(input, &sys, &mut formulas)?);
    claims.push(c12(q, &mechanism)?);
    Ok(FamilyOutcome::new("closed-forms", claims, formulas))
}
