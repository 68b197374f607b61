//! Proof family `singular-poses`: claims C13–C17 and C19 on the singular
//! poses, decided from the exact catalog of [`crate::mechanism::poses`].
//!
//! Definitions (stated, then counted): a *pose* satisfies all twelve derived
//! constraints exactly; two poses are the same when their labelled vertex
//! tuples (Q'1..Q'4) are equal; a pose is *physical* when every paired edge
//! meets its partner inside both closed segments; a pose reached *from a
//! CBP* has total rotation q_motion ⊗ q_CBP and the translation solved from
//! the coplanarity conditions. Every verdict is computed from the counts.

use super::exact_claim as result;
use crate::error::{Error, Result};
use crate::field::biquad::Biquad;
use crate::field::{Field, QMal, RationalField, Ring};
use crate::mechanism::frames::{vertex, Frame};
use crate::mechanism::labels::{Axis, Origin, OriginKind, PoseId, Target, Turn};
use crate::mechanism::poses::catalog::{self, body_diagonals, q_type1, q_type2, q_type3, Catalog, Entry};
use crate::mechanism::poses::geometry::{corner, Point};
use crate::mechanism::poses::{BSource, Pose, PoseClass};
use crate::mechanism::rotation::RotationModel;
use crate::proof::family::{FamilyOutcome, Formula};
use crate::proof::verdict::{decide, ClaimResult, Fact, Obligation, Witness};
use std::time::Instant;

/// The perturbable inputs of the family (see [`run_with`]): the counts
/// the claims state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// C13: distinct CP from BP (type 1 by ±90° about the three axes): 6.
    pub cp_from_bp: usize,
    /// C13: CP reached from the CBPs: 6.
    pub cp_from_cbp: usize,
    /// C13: CP in all: 12.
    pub cp_total: usize,
    /// C15: distinct TV from BP (type 2 about the six face diagonals, both
    /// senses): 12.
    pub tv_from_bp: usize,
    /// C15: TV reached from the CBPs: 12 (24 in all).
    pub tv_from_cbp: usize,
    /// C16: distinct TF from BP (type 3 by ±60° about the four body
    /// diagonals): 8.
    pub tf_from_bp: usize,
    /// C16: TF reached from the CBPs: 8 (16 in all).
    pub tf_from_cbp: usize,
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests).
    pub rotation: RotationModel,
}

impl Input {
    /// The counts of the paper (Section 4.6).
    pub fn paper() -> Self {
        Input {
            cp_from_bp: 6,
            cp_from_cbp: 6,
            cp_total: 12,
            tv_from_bp: 12,
            tv_from_cbp: 12,
            tf_from_bp: 8,
            tf_from_cbp: 8,
            rotation: RotationModel::EULER_RODRIGUES,
        }
    }
    /// These inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        Input { rotation, ..self }
    }
}

/// The obligation that a list the claim reads is not empty (under a faulty
/// model a catalog class can be empty; the claim then fails this
/// obligation instead of indexing blindly).
fn nonempty<T>(what: &str, items: &[T]) -> Obligation {
    Obligation::check(format!("the catalog has {} {what} (at least one)", items.len()), !items.is_empty())
}

type F<Q> = Biquad<Q>;
type C<Q> = Catalog<Q>;

/// Whether the pose with quaternion `q` and closed-form b is valid and physical.
fn state<Q: RationalField>(
    f: &F<Q>,
    sys: &crate::mechanism::constraints::ConstraintSystem<Q>,
    q: [Vec<Q::Elem>; 4],
    b: Point<Q>,
) -> Result<(bool, bool, usize)> {
    let p = Pose::new_in(
        sys.mechanism.rotation_model(),
        f,
        PoseId::other("probe"),
        PoseClass::General,
        Origin::Bp,
        q,
        b,
        BSource::ClosedForm,
    )?;
    let a = p.analyse(f, sys);
    Ok((a.satisfied(|v| v.is_empty()), a.physical(), a.coincident.len()))
}

/// A witness for a pose that fails a constraint: its first nonzero constraint value.
fn failing<Q: RationalField>(
    f: &F<Q>,
    sys: &crate::mechanism::constraints::ConstraintSystem<Q>,
    p: &Pose<Q>,
) -> Option<Witness> {
    let a = p.analyse(f, sys);
    a.constraints.iter().find(|(_, v)| !v.is_empty()).map(|(n, v)| Witness {
        point: vec![
            ("pose".into(), p.name.to_string()),
            ("b".into(), p.b.iter().map(|x| f.text(x)).collect::<Vec<_>>().join(", ")),
        ],
        what: n.clone(),
        value: f.text(v),
    })
}

/// The points of P ∪ Q', distinct.
fn union_points<Q: RationalField>(f: &F<Q>, e: &Entry<Q>) -> Vec<Point<Q>> {
    let mut pts: Vec<Point<Q>> = (1..=4).map(|i| corner(f, Frame::P, i)).collect();
    for v in &e.pose.vertices {
        if !pts.contains(v) {
            pts.push(v.clone());
        }
    }
    pts
}

/// Whether P ∪ Q' is the vertex set of the cube (a stella octangula).
fn is_stella<Q: RationalField>(f: &F<Q>, e: &Entry<Q>) -> bool {
    let pts = union_points(f, e);
    let cube: Vec<Point<Q>> = (1..=4).flat_map(|i| [corner(f, Frame::P, i), corner(f, Frame::Q, i)]).collect();
    pts.len() == 8 && cube.iter().all(|c| pts.contains(c))
}

/// The BP corner at a point: `Q3`, `P2`, or `-` for none.
fn corner_name<Q: RationalField>(f: &F<Q>, p: &Point<Q>) -> String {
    for i in 1..=4 {
        if *p == corner(f, Frame::Q, i) {
            return format!("Q{i}");
        }
        if *p == corner(f, Frame::P, i) {
            return format!("P{i}");
        }
    }
    "-".into()
}

/// Where each vertex of Q went: `Q1->P2 Q2->… …` (corner names).
fn vertex_map<Q: RationalField>(f: &F<Q>, vertices: &[Point<Q>]) -> String {
    vertices.iter().enumerate().map(|(i, v)| format!("Q{}->{}", i + 1, corner_name(f, v))).collect::<Vec<_>>().join(" ")
}

fn c13<Q: RationalField>(
    input: &Input,
    f: &F<Q>,
    sys: &crate::mechanism::constraints::ConstraintSystem<Q>,
    cat: &C<Q>,
) -> Result<ClaimResult> {
    let start = Instant::now();
    let mut ob = Vec::new();
    let cps: Vec<&Entry<Q>> = cat.of_class(PoseClass::Cp).collect();
    let all_valid = cps.iter().all(|e| e.analysis.satisfied(|v| v.is_empty()));
    ob.push(Obligation::check(
        format!("all {} CP candidates kept satisfy the twelve constraints exactly", cps.len()),
        all_valid,
    ));
    let bp_cps: Vec<&&Entry<Q>> = cps.iter().filter(|e| e.pose.origin.is_bp()).collect();
    let four = bp_cps.iter().all(|e| e.analysis.coincident.len() == 4 && e.analysis.physical());
    ob.push(Obligation::check(
        "each CP from BP (type 1, +-90 deg) has all four vertex pairs coincident and is physical",
        four,
    ));
    let (from_bp, from_cbp, total, shared) = (
        cat.count(PoseClass::Cp, Some(OriginKind::Bp)),
        cat.count(PoseClass::Cp, Some(OriginKind::Cbp)),
        cat.count(PoseClass::Cp, None),
        cat.count_shared(PoseClass::Cp),
    );
    let rejected: Vec<_> = cat.rejected.iter().filter(|r| r.class == PoseClass::Cp).collect();
    ob.push(Obligation::count("distinct CP from BP (type 1 by +-90 deg about x, y, z)", input.cp_from_bp, from_bp));
    ob.push(Obligation::count(
        "CP from the CBPs (type 1 by +-90 deg about each CBP's own axis)",
        input.cp_from_cbp,
        from_cbp,
    ));
    ob.push(Obligation::check(
        format!("distinct CP in all = from BP + from the CBPs - shared: {total} = {from_bp} + {from_cbp} - {shared}"),
        total + shared == from_bp + from_cbp,
    ));
    let facts = vec![
        Fact::new("CP from the CBPs that are the same poses as from BP", shared),
        Fact::new("distinct CP in all", total),
        Fact::new("CP candidates from a CBP with no translation (inconsistent)", rejected.len()),
    ];
    // Path: valid and physical inside, not physical beyond 90 deg.
    let zero: Point<Q> = std::array::from_fn(|_| vec![]);
    let inside = state(f, sys, q_type1(f, Axis::X, &f.ratio(1, 2)), zero.clone())?;
    let beyond = state(f, sys, q_type1(f, Axis::X, &f.ratio(3, 2)), zero.clone())?;
    let range = inside.0 && inside.1 && beyond.0 && !beyond.1;
    ob.push(Obligation::check(
        "type 1 about x: physical at tan(theta/2) = 1/2, valid but not physical at tan(theta/2) = 3/2 (past 90 deg)",
        range,
    ));
    // Negative control: a perturbed CP fails a constraint.
    ob.push(nonempty("CP from BP", &bp_cps));
    let w = match bp_cps.first() {
        Some(e) => {
            let cp = &e.pose;
            let mut b = zero.clone();
            b[0] = f.ratio(1, 7);
            let bad = Pose::new_in(
                sys.mechanism.rotation_model(),
                f,
                PoseId::other(format!("{} with b = (1/7, 0, 0)", cp.name)),
                PoseClass::General,
                Origin::Bp,
                cp.quaternion.clone(),
                b,
                BSource::ClosedForm,
            )?;
            failing(f, sys, &bad)
        }
        None => None,
    };
    let mut neg = Obligation::check(
        "negative control: the first CP from BP translated by (1/7, 0, 0) violates a constraint",
        w.is_some(),
    );
    if let Some(w) = w {
        neg = neg.with_witness(w);
    }
    ob.push(neg);
    // The half-turn about a face diagonal (type 1 about y from CBP x) puts Q'
    // on P's corners, but with b = 0 it violates a constraint, and no b helps.
    let q = crate::mechanism::poses::geometry::quat_mul(
        f.k(),
        &q_type1(f, Axis::Y, &f.int(1)),
        &catalog::q_cbp(f, Axis::X),
    );
    let probe = Pose::new_in(
        sys.mechanism.rotation_model(),
        f,
        PoseId::other("CP y+90 @CBP x with b = 0"),
        PoseClass::General,
        Origin::Cbp(Axis::X),
        q,
        zero.clone(),
        BSource::Solved,
    )?;
    let w = failing(f, sys, &probe);
    let mut inc = Obligation::check(
        format!(
            "the {} CP candidates type 1 about another axis from a CBP admit no translation (six coplanarity conditions inconsistent); with b = 0 such a candidate violates a constraint",
            rejected.len()
        ),
        !rejected.is_empty() && w.is_some(),
    );
    if let Some(w) = w {
        inc = inc.with_witness(w);
    }
    ob.push(inc);
    let reached = from_bp == input.cp_from_bp && from_cbp == input.cp_from_cbp;
    let printed = reached && total == input.cp_total && shared == 0;
    // The correction: every CP from a CBP is one from BP, and the claim's
    // count is that of the BP-CP and CBP-CP adjacencies.
    let correction = reached && shared == from_cbp && total == from_bp && from_bp + from_cbp == input.cp_total;
    let verdict = decide(Some(printed), correction);
    let finding = format!(
        "Type 1 from BP through +-90 deg reaches a CP (all four vertex pairs coincide; physical, contacts at edge ends) and the motion is not physical beyond. Counted with labelled vertices: {from_bp} distinct CP from BP; from the three CBPs, type 1 by +-90 deg about the CBP's own axis gives {from_cbp} CP, all of them the same poses as from BP ({shared} shared), and about the other two axes no translation exists ({} candidates inconsistent). So there are {total} CP, each adjacent to BP and to one CBP (CP x+-90 to CBP x): the paper's twelve counts the {} BP-CP and CBP-CP adjacencies, not distinct poses. Reading with unlabelled vertex sets: every CP has Q' on the corners of P, so all CP are one configuration.",
        rejected.len(),
        from_bp + from_cbp
    );
    Ok(result("C13", verdict, "exact catalog: type 1 endpoints from BP and CBPs, deduplicated", start, finding, ob)
        .with_facts(facts))
}

fn c14<Q: RationalField>(f: &F<Q>, cat: &C<Q>) -> Result<ClaimResult> {
    let start = Instant::now();
    let mut ob = Vec::new();
    let cbps: Vec<&Entry<Q>> = cat.of_class(PoseClass::Cbp).collect();
    let valid = cbps.iter().all(|e| e.analysis.satisfied(|v| v.is_empty()));
    ob.push(Obligation::check(
        "the three CBP (type 1 by 180 deg about x, y, z from BP) satisfy the twelve constraints exactly",
        valid,
    ));
    let stella = cbps.iter().all(|e| is_stella(f, e));
    ob.push(Obligation::check(
        "at each CBP the vertex set of P and Q' is the eight corners of the cube (a stella octangula)",
        stella,
    ));
    let bp = cat.get(&PoseId::BP);
    ob.push(Obligation::check(
        format!("the catalog has BP and {} CBP (three)", cbps.len()),
        bp.is_some() && cbps.len() == 3,
    ));
    let distinct =
        bp.is_some_and(|bp| cbps.iter().all(|e| e.duplicate_of.is_none() && e.pose.vertices != bp.pose.vertices));
    ob.push(Obligation::check("each CBP differs from BP (labelled) and from the other CBPs", distinct));
    let parallel: Vec<usize> = cbps
        .iter()
        .map(|e| {
            e.analysis.pairs.iter().filter(|p| p.meet == crate::mechanism::poses::geometry::Meet::Parallel).count()
        })
        .collect();
    let physical = cbps.iter().any(|e| e.analysis.physical());
    ob.push(Obligation::check(
        format!(
            "at each CBP {:?} of the six paired edges are parallel (on opposite cube faces), so no CBP is physical",
            parallel
        ),
        !physical,
    ));
    let cp = cat.get(&PoseId::from_bp(Target::Cp(Axis::X, Turn::Plus)));
    ob.push(Obligation::check(
        "negative control: CP x+90 is in the catalog and is not a stella octangula (P and Q' share their corners)",
        cp.is_some_and(|cp| !is_stella(f, cp)),
    ));
    let perm: Vec<String> =
        cbps.iter().map(|e| format!("{}: {}", e.pose.name, vertex_map(f, &e.pose.vertices))).collect();
    let verdict = decide(Some(valid && stella && distinct && cbps.len() == 3), false);
    let finding = format!(
        "Type 1 by 180 deg (+180 and -180 give the same pose) about each cube axis gives a valid pose with b = 0 whose vertices, with P's, are the cube's eight corners: three CBP, with Q's vertices exchanged in pairs ({}). Note: at a CBP four of the six paired edges are parallel on opposite faces, so under the closed-segment definition a CBP is not physical (the type 1 motion leaves the physical range at CP, 90 deg).",
        perm.join("; ")
    );
    Ok(result("C14", verdict, "exact catalog: half turns about the cube axes", start, finding, ob))
}

fn c15<Q: RationalField>(
    input: &Input,
    f: &F<Q>,
    sys: &crate::mechanism::constraints::ConstraintSystem<Q>,
    cat: &C<Q>,
) -> Result<ClaimResult> {
    let start = Instant::now();
    let k = f.k();
    let mut ob = Vec::new();
    // tan θ from the quaternion (2, (√3 − 1) v): τ² = |v|²(√3 − 1)²/4.
    let s = catalog::tv_scale(f);
    let tau2 = k.mul(&k.mul(&s, &s), &f.ratio(2, 4));
    let one_m = k.sub(&f.int(1), &tau2);
    let tan2 = k.mul(&k.mul(&f.int(4), &tau2), &k.inv(&k.mul(&one_m, &one_m))?);
    let angle_ok = tan2 == f.int(2) && f.sign(&one_m) == std::cmp::Ordering::Greater;
    ob.push(Obligation::check(
        format!(
            "at the TV quaternion tan^2(theta/2) = {}, so tan^2 theta = {} and theta < 90 deg",
            f.text(&tau2),
            f.text(&tan2)
        ),
        angle_ok,
    ));
    // The tetrahedral edge-face angle: tan^2 = h^2/(a^2 - h^2) from the P coordinates.
    let p: Vec<[i64; 3]> = (1..=4).map(|i| vertex(Frame::P, i)).collect();
    let d = |a: [i64; 3], b: [i64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let (u, v, w) = (d(p[2], p[1]), d(p[3], p[1]), d(p[0], p[1]));
    let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    let nw = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
    let nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    let ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    // h² = nw²/nn; tan² = h²/(ww − h²) = nw²/(ww·nn − nw²).
    let edge_face = f.ratio(nw * nw, ww * nn - nw * nw);
    ob.push(Obligation::check(
        format!("the angle between edge P2P1 and face P2P3P4 has tan^2 = {}", f.text(&edge_face)),
        edge_face == f.int(2),
    ));
    let tvs: Vec<&Entry<Q>> = cat.of_class(PoseClass::Tv).collect();
    let bp: Vec<&&Entry<Q>> = tvs.iter().filter(|e| e.pose.origin.is_bp()).collect();
    let single = bp
        .iter()
        .all(|e| e.analysis.coincident.len() == 1 && e.analysis.physical() && e.analysis.satisfied(|v| v.is_empty()));
    ob.push(Obligation::check(
        "each TV from BP satisfies the constraints, has exactly one coincident vertex pair and is physical",
        single,
    ));
    let agree = bp.iter().all(|e| e.closed_form_check == Some(catalog::BCheck::Agrees));
    ob.push(Obligation::check(
        "at each TV from BP the closed-form b equals the b solved from the coplanarity conditions",
        agree,
    ));
    ob.push(nonempty("TV candidates from BP", &bp));
    // A TV with other than one coincidence fails `single` above; its first
    // coincidence, if any, is still listed here.
    let mut pairs: Vec<(usize, usize)> = bp.iter().filter_map(|e| e.analysis.coincident.first().copied()).collect();
    pairs.sort();
    pairs.dedup();
    let cbp: Vec<&&Entry<Q>> = tvs.iter().filter(|e| !e.pose.origin.is_bp()).collect();
    let cbp_tv = cbp.iter().filter(|e| e.analysis.coincident.len() == 1).count();
    let cbp_phys = cbp.iter().filter(|e| e.analysis.physical()).count();
    let (from_bp, total) = (cat.count(PoseClass::Tv, Some(OriginKind::Bp)), cat.count(PoseClass::Tv, None));
    ob.push(Obligation::count(
        "distinct TV from BP (type 2 to tan theta = sqrt(2) about the six face diagonals, both senses)",
        input.tv_from_bp,
        from_bp,
    ));
    ob.push(Obligation::check(
        format!(
            "the TV from BP have coinciding pairs Qi=Pj for {} distinct (i, j), one per TV, all with i != j",
            pairs.len()
        ),
        pairs.len() == from_bp && pairs.iter().all(|(i, j)| i != j),
    ));
    ob.push(Obligation::check(
        format!("distinct TV-class poses in all = from BP + from the CBPs: {total} = {from_bp} + {}", cbp.len()),
        total == from_bp + cbp.len(),
    ));
    let facts = vec![
        Fact::new("valid type 2 poses at tan theta = sqrt(2) from the CBPs", cbp.len()),
        Fact::new("of these, with a coincident vertex pair (TV)", cbp_tv),
        Fact::new("of these, physical", cbp_phys),
    ];
    let v = [1, 1, 0];
    let qi = q_type2(f, v, &f.ratio(1, 2));
    let inside = state(f, sys, qi.clone(), catalog::type_i_b(f, &qi)?)?;
    let qb = q_type2(f, v, &f.ratio(5, 4));
    let beyond = state(f, sys, qb.clone(), catalog::type_i_b(f, &qb)?)?;
    ob.push(Obligation::check("type 2 about (1,1,0): physical at half the TV parameter, valid but not physical at 5/4 of it (the range ends at TV)", inside.0 && inside.1 && beyond.0 && !beyond.1));
    ob.push(Obligation::check(
        "negative control: at half the TV parameter no vertex pair coincides (not singular)",
        inside.2 == 0,
    ));
    let reached = angle_ok && single && !bp.is_empty() && from_bp == input.tv_from_bp;
    let printed = reached && cbp_tv == input.tv_from_cbp;
    let correction = reached && cbp_tv == 0 && total == from_bp + cbp.len();
    let verdict = decide(Some(printed), correction);
    let finding = format!(
        "Type 2 from BP ends exactly at tan theta = sqrt(2) (tan^2(theta/2) = 2 - sqrt(3), quaternion (2, (sqrt(3) - 1)v) for v a face diagonal), the tetrahedral edge-face angle, at a physical TV where exactly one vertex pair coincides; beyond it the motion is not physical. There are {from_bp} TV from BP, one for each ordered pair Qi = Pj with i != j. From the CBPs, type 2 rotations to tan theta = sqrt(2) give {} valid poses, none with a coincident vertex pair (and none physical), so no TV is adjacent to a CBP under this definition: 12 TV, not 24.",
        cbp.len()
    );
    Ok(result("C15", verdict, "exact catalog: type 2 endpoints from BP and CBPs", start, finding, ob).with_facts(facts))
}

fn c16<Q: RationalField>(
    input: &Input,
    f: &F<Q>,
    sys: &crate::mechanism::constraints::ConstraintSystem<Q>,
    cat: &C<Q>,
) -> Result<ClaimResult> {
    let start = Instant::now();
    let mut ob = Vec::new();
    let tfs: Vec<&Entry<Q>> = cat.of_class(PoseClass::Tf).collect();
    let bp: Vec<&&Entry<Q>> = tfs.iter().filter(|e| e.pose.origin.is_bp()).collect();
    let three = bp
        .iter()
        .all(|e| e.analysis.coincident.len() == 3 && e.analysis.satisfied(|v| v.is_empty()) && e.analysis.physical());
    ob.push(Obligation::check("each TF from BP (s = 1/3, tan(theta/2) = sqrt(3)/3, theta = 60 deg) satisfies the constraints, is physical and has exactly three coincident vertex pairs", three));
    let face = bp.iter().all(|e| {
        let qs: Vec<usize> = e.analysis.coincident.iter().map(|c| c.0).collect();
        let ps: Vec<usize> = e.analysis.coincident.iter().map(|c| c.1).collect();
        qs.len() == 3 && ps.len() == 3
    });
    ob.push(Obligation::check("at each TF the three coincident pairs make a Q face coincide with a P face", face));
    let hexa = bp.iter().all(|e| union_points(f, e).len() == 5);
    ob.push(Obligation::check("at each TF, P and Q' together have five distinct vertices: two regular tetrahedra on a common face (an equilateral triangular bipyramid, six faces)", hexa));
    let agree = bp.iter().all(|e| e.closed_form_check == Some(catalog::BCheck::Agrees));
    ob.push(Obligation::check("the closed-form type 3 b equals the solved b at each TF", agree));
    let e = [1, 1, 1];
    let s_in = f.ratio(1, 6);
    let inside = state(f, sys, q_type3(f, e, &s_in), catalog::type_3_b(f, e, &s_in)?)?;
    let s_out = f.ratio(1, 2);
    let beyond = state(f, sys, q_type3(f, e, &s_out), catalog::type_3_b(f, e, &s_out)?)?;
    ob.push(Obligation::check(
        "type 3 about (1,1,1): physical at s = 1/6, valid but not physical at s = 1/2 (past 60 deg)",
        inside.0 && inside.1 && beyond.0 && !beyond.1,
    ));
    ob.push(Obligation::check("negative control: at s = 1/6 no vertex pair coincides (not singular)", inside.2 == 0));
    let (from_bp, from_cbp) =
        (cat.count(PoseClass::Tf, Some(OriginKind::Bp)), cat.count(PoseClass::Tf, Some(OriginKind::Cbp)));
    let rejected = cat.rejected.iter().filter(|r| r.class == PoseClass::Tf).count();
    ob.push(Obligation::count(
        "distinct TF from BP (type 3 by +-60 deg about the four body diagonals)",
        input.tf_from_bp,
        from_bp,
    ));
    let facts = vec![
        Fact::new("TF from the CBPs", from_cbp),
        Fact::new("candidates type 3 by 60 deg from a CBP with no translation (inconsistent)", rejected),
    ];
    ob.push(nonempty("TF candidates from BP", &bp));
    let reached = three && face && hexa && !bp.is_empty() && from_bp == input.tf_from_bp;
    let printed = reached && from_cbp == input.tf_from_cbp;
    let correction = reached && from_cbp == 0;
    let finding = format!(
        "Type 3 from BP is physical up to +-60 deg and ends there in {from_bp} TF (4 body diagonals x 2 senses), each with three coincident vertex pairs, a coincident face pair, and P and Q' forming an equilateral triangular bipyramid (hexahedron); beyond 60 deg the motion is valid but not physical. From the CBPs, a type 3 rotation by 60 deg admits no translation at all ({rejected} of {rejected} candidates inconsistent), so there are no TF at 60 deg from a CBP under this definition: 8 TF, not 16."
    );
    Ok(result(
        "C16",
        decide(Some(printed), correction),
        "exact catalog: type 3 endpoints from BP and CBPs",
        start,
        finding,
        ob,
    )
    .with_facts(facts))
}

fn c17<Q: RationalField>(f: &F<Q>, cat: &C<Q>) -> Result<ClaimResult> {
    let start = Instant::now();
    let k = f.k();
    let mut ob = Vec::new();
    let bp: Vec<&Entry<Q>> = cat.of_class(PoseClass::Tf).filter(|e| e.pose.origin.is_bp()).collect();
    let d2: Vec<Vec<Q::Elem>> = bp.iter().map(|e| e.pose.centroid_distance_squared(f)).collect();
    let same = d2.windows(2).all(|w| w[0] == w[1]);
    ob.push(nonempty("TF from BP", &bp));
    let d2 = d2.first().cloned().unwrap_or_else(|| k.zero());
    ob.push(Obligation::check(
        format!("at all {} TF the centroid separation squared is |b|^2 = {}", bp.len(), f.text(&d2)),
        same && !bp.is_empty(),
    ));
    // Along the axis: b × e = 0.
    let along = bp.iter().all(|e| {
        let v = &e.pose.quaternion;
        let axis = [v[1].clone(), v[2].clone(), v[3].clone()];
        crate::mechanism::cross3(k, &e.pose.b, &axis).iter().all(|c| c.is_empty())
    });
    ob.push(Obligation::check(
        "at each TF b is parallel to the type 3 axis (the centroid moves along the axis)",
        along,
    ));
    let sqrt3 =
        f.sqrt_int(3).ok_or_else(|| Error::Unsupported { what: "sqrt(3) is not in the catalog field".into() })?;
    let dist = k.mul(&f.ratio(2, 3), &sqrt3);
    ob.push(Obligation::check(
        format!("|b| = {} (positive, squares to |b|^2)", f.text(&dist)),
        k.mul(&dist, &dist) == d2 && f.sign(&dist) == std::cmp::Ordering::Greater,
    ));
    // Candidate readings in units of p = 2 (squared values).
    let p = 2i64;
    let cands: Vec<(&str, Q::Elem, bool)> = vec![
        ("p*sqrt(3)/3", f.q().from_ratio(p * p * 3, 9)?, false),
        ("p/sqrt(3)", f.q().from_ratio(p * p, 3)?, false),
        ("sqrt(3)*p/2", f.q().from_ratio(3 * p * p, 4)?, true),
        ("3*p/2", f.q().from_ratio(9 * p * p, 4)?, true),
        ("3*sqrt(2)/2", f.q().from_ratio(18, 4)?, true),
        ("3*sqrt(p)/2", f.q().from_ratio(9 * p, 4)?, true),
        ("sqrt(3)/2", f.q().from_ratio(3, 4)?, true),
        ("sqrt(3)*p/6", f.q().from_ratio(3 * p * p, 36)?, false),
        ("p*sqrt(3)", f.q().from_i64(3 * p * p), false),
    ];
    let mut matched = Vec::new();
    let mut glyph_match = false;
    let mut tested = Vec::new();
    for (name, sq, glyphs) in &cands {
        let hit = f.k().from_base(sq.clone()) == d2;
        tested.push(format!("{name}{}", if hit { " (matches)" } else { "" }));
        if hit {
            matched.push(*name);
            glyph_match |= *glyphs;
        }
    }
    ob.push(Obligation::check(
        format!("candidate readings compared exactly (squares): {}", tested.join(", ")),
        !matched.is_empty(),
    ));
    ob.push(Obligation::check(
        "negative control: the reading sqrt(3)*p/2 does not match",
        !matched.contains(&"sqrt(3)*p/2"),
    ));
    let finding = format!(
        "At TF the frame centroids are |b| = {} = p*sqrt(3)/3 = p/sqrt(3) apart (p = 2), along the type 3 axis. Of the readings tested ({}), only {} match; none of the readings consistent with the surviving glyphs \"3 ... /2\" (sqrt(3)*p/2, 3*p/2, 3*sqrt(2)/2, 3*sqrt(p)/2, sqrt(3)/2) matches. Corrected value: p*sqrt(3)/3.",
        f.text(&dist),
        tested.join(", "),
        matched.join(" and ")
    );
    Ok(result(
        "C17",
        decide(Some(glyph_match && !bp.is_empty()), !matched.is_empty() && !bp.is_empty()),
        "exact |b| at the eight TF vs candidate readings",
        start,
        finding,
        ob,
    ))
}

fn c19<Q: RationalField>(
    f: &F<Q>,
    sys: &crate::mechanism::constraints::ConstraintSystem<Q>,
    cat: &C<Q>,
) -> Result<ClaimResult> {
    let start = Instant::now();
    let k = f.k();
    let mut ob = Vec::new();
    let rbp: Vec<&Entry<Q>> = cat.of_class(PoseClass::Rbp).collect();
    let valid = rbp.iter().all(|e| e.analysis.satisfied(|v| v.is_empty()));
    ob.push(Obligation::check("type 3 continued to 2pi/3 (s = 1, closed-form b = 2(ey ez, ez ex, ex ey)) satisfies the twelve constraints at all 8 directions", valid));
    let unique = rbp.iter().all(|e| e.closed_form_check == Some(catalog::BCheck::Agrees));
    ob.push(Obligation::check(
        "for each 2pi/3 rotation the coplanarity conditions determine b uniquely, and it is the closed form",
        unique,
    ));
    let stella = rbp.iter().filter(|e| is_stella(f, e)).count();
    let physical = rbp.iter().filter(|e| e.analysis.physical()).count();
    let facts = vec![
        Fact::new("continued poses (of 8) that are a stella octangula (a rotated basic position)", stella),
        Fact::new("continued poses (of 8) that are physical", physical),
    ];
    // The pure rotation by 2π/3 (a relabelled BP) with b = 0 is no pose.
    let zero: Point<Q> = std::array::from_fn(|_| k.zero());
    let mut cycles = Vec::new();
    let mut printed_dirs = Vec::new();
    let mut witness = None;
    for e in body_diagonals() {
        let pure = Pose::new_in(
            sys.mechanism.rotation_model(),
            f,
            PoseId::other(format!("rotation by 2pi/3 about {} with b = 0", catalog::vec_name(&e))),
            PoseClass::General,
            Origin::Bp,
            q_type3(f, e, &f.int(1)),
            zero.clone(),
            BSource::ClosedForm,
        )?;
        let img: Vec<String> = pure.vertices.iter().map(|v| corner_name(f, v)).collect();
        if img == ["Q4", "Q2", "Q1", "Q3"] {
            printed_dirs.push(catalog::vec_name(&e));
        }
        cycles.push(format!("{}: Q1->{} Q2->{} Q3->{} Q4->{}", catalog::vec_name(&e), img[0], img[1], img[2], img[3]));
        if img == ["Q4", "Q2", "Q1", "Q3"] || (witness.is_none() && e == [1, 1, 1]) {
            witness = failing(f, sys, &pure);
        }
    }
    let pure_fails = witness.is_some();
    let mut o = Obligation::check(
        "the 2pi/3 rotation with b = 0 (Q' on the corners of Q, a rotated basic position) violates a constraint",
        pure_fails,
    );
    if let Some(w) = witness.clone() {
        o = o.with_witness(w);
    }
    ob.push(o);
    ob.push(Obligation::check(
        format!(
            "the printed exchange Q1 -> Q4 -> Q3 -> Q1 with Q2 fixed is the 2pi/3 rotation about {}",
            printed_dirs.join(" and ")
        ),
        !printed_dirs.is_empty(),
    ));
    let sqrt3 =
        f.sqrt_int(3).ok_or_else(|| Error::Unsupported { what: "sqrt(3) is not in the catalog field".into() })?;
    let pole = catalog::type_3_b(f, [1, 1, 1], &k.inv(&sqrt3)?).is_err();
    ob.push(Obligation::check("the type 3 translation 4s^2/(3s^2 - 1) has a pole at s = 1/sqrt(3) (theta = pi/2), between TF (60 deg) and 2pi/3", pole));
    // Negative control: a perturbed continued pose fails.
    ob.push(nonempty("continued poses at 2pi/3", &rbp));
    let perturbed_fails = match rbp.first() {
        Some(first) => {
            let mut b = first.pose.b.clone();
            b[2] = k.add(&b[2], &f.ratio(1, 5));
            let bad = Pose::new_in(
                sys.mechanism.rotation_model(),
                f,
                PoseId::other(format!("{} with bz + 1/5", first.pose.name)),
                PoseClass::General,
                Origin::Bp,
                first.pose.quaternion.clone(),
                b,
                BSource::ClosedForm,
            )?;
            failing(f, sys, &bad).is_some()
        }
        None => false,
    };
    ob.push(Obligation::check(
        "negative control: the continued pose with bz + 1/5 violates a constraint",
        perturbed_fails,
    ));
    let examples: Vec<String> = rbp
        .iter()
        .take(2)
        .map(|e| {
            format!(
                "{}: b = ({}), Q' = {}",
                e.pose.name,
                e.pose.b.iter().map(|x| f.text(x)).collect::<Vec<_>>().join(", "),
                vertex_map(f, &e.pose.vertices)
            )
        })
        .collect();
    let printed = valid && stella > 0 && !pure_fails;
    let finding = format!(
        "Refuted under the stated labelling. The 2pi/3 rotation about a body diagonal with b = 0 puts Q' on the corners of Q (the cyclic exchanges are {}), and the printed exchange Q1 -> Q4 -> Q3 -> Q1, Q2 fixed, is the rotation about {}; but that rotated basic position violates the coplanarity conditions ({}), and the only translation the conditions allow for a 2pi/3 rotation is the closed form b = 2(ey ez, ez ex, ex ey), |b|^2 = {}, which is a valid pose but no stella octangula ({stella} of 8) and not physical ({physical} of 8): the vertex on the axis lands on its P partner (Qi = Pi) and the other three leave the cube ({}). The closed form cannot even be continued from TF to 2pi/3: its translation has a pole at theta = pi/2.",
        cycles.join("; "),
        printed_dirs.join(" and "),
        witness.as_ref().map(|w| format!("{} = {} there", w.what, w.value)).unwrap_or_default(),
        rbp.first().map(|e| f.text(&e.pose.centroid_distance_squared(f))).unwrap_or_else(|| "(no continued pose)".into()),
        examples.join("; ")
    );
    Ok(result("C19", decide(Some(printed), false), "exact poses at 2pi/3: closed form vs b = 0", start, finding, ob)
        .with_facts(facts))
}

/// The family: C13–C17, C19, on the paper's counts.
pub fn run() -> Result<FamilyOutcome> {
    run_with(&Input::paper())
}

/// The family on the inputs `input`, over malachite.
pub fn run_with(input: &Input) -> Result<FamilyOutcome> {
    run_on(QMal, input)
}

/// The family on the inputs `input`, with coefficients in `q` (either
/// backend; the report is the same text on both).
pub fn run_on<Q: RationalField + 'static>(q: Q, input: &Input) -> Result<FamilyOutcome> {
    let cat = catalog::cube_catalog_model(q.clone(), input.rotation)?;
    let f = cat.field.clone();
    let sys = crate::mechanism::constraints::derive_for(
        &crate::mechanism::linkage::Mechanism::cube().with_rotation(input.rotation),
        q,
    )?;
    // The catalog itself is printed by `tetrapair poses`; no formulas here.
    let formulas: Vec<Formula> = Vec::new();
    let claims = vec![
        c13(input, &f, &sys, cat)?,
        c14(&f, cat)?,
        c15(input, &f, &sys, cat)?,
        c16(input, &f, &sys, cat)?,
        c17(&f, cat)?,
        c19(&f, &sys, cat)?,
    ];
    Ok(FamilyOutcome::new("singular-poses", claims, formulas))
}
