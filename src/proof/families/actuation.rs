//! Claim C21 (Section 3, Fig. 8): actuation, decided from the exact rates
//! of the twelve actuator parameters ([`crate::mechanism::actuation`]).
//!
//! Definitions (stated in the claim's method and finding): an actuator is
//! the ball on one edge at its pair's meeting point, its parameter λ (P
//! edge) or μ (Q edge). *Locked along a motion*: the parameter is constant
//! identically (as a rational function of the motion's parameters).
//! *Driven*: it is not. At BP the mechanism's tangent space T is the
//! kernel of the 6×6 coplanarity Jacobian (C20); prescribing the rates of
//! a set S of actuators singles out one tangent direction iff the rate
//! matrix restricted to S and T has rank dim T. Clauses: (a) from BP three
//! actuators are needed and the three on the edges of one face (coplanar)
//! suffice to initiate type 3; (b) two locked actuators on non-intersecting
//! edges plus one driven one initiate (at BP) and maintain (at every point
//! of the motion) type 1; (c) along type 2 a locked actuator's edge is
//! parallel to the rotation axis.

use super::exact_claim;
use crate::error::Result;
use crate::field::{QMal, RationalField, Ring};
use crate::matrix::{kernel, rank, rank_domain, Matrix};
use crate::mechanism::actuation::{
    actuators, edge_direction, edges_meet_at_bp, parallel, parameters, rate_matrix, Actuator,
};
use crate::mechanism::constraints::{self, ConstraintSystem};
use crate::mechanism::frames::{vertex, Frame};
use crate::mechanism::linkage::Mechanism;
use crate::mechanism::mobility::jacobian;
use crate::mechanism::motions::{self, Motion};
use crate::mechanism::rotation::RotationModel;
use crate::mechanism::topology::MotionFamily;
use crate::poly::Poly;
use crate::proof::verdict::{decide, ClaimResult, Obligation, Witness};
use std::time::Instant;

/// The rate matrix at BP restricted to the tangent space: (T basis as
/// twists, L·T as a 12 × dim T matrix, L).
struct AtBp<E> {
    basis: Vec<Vec<E>>,
    lt: Matrix<E>,
    l: Matrix<E>,
    bden: Vec<E>,
}

fn at_bp<Q: RationalField>(q: &Q) -> Result<AtBp<Q::Elem>> {
    let pts: [[Q::Elem; 3]; 4] = std::array::from_fn(|i| vertex(Frame::Q, i + 1).map(|c| q.from_i64(c)));
    let one = q.one();
    let jc = jacobian(q, &pts, &one)?;
    let basis = kernel(q, &jc);
    let l = rate_matrix(q, &pts, &one)?;
    let lt = Matrix::from_fn(12, basis.len(), |i, j| {
        (0..6).fold(q.zero(), |acc, k| q.add(&acc, &q.mul(l.get(i, k).expect("12x6"), &basis[j][k])))
    });
    let bden = parameters(q, &pts, &one).into_iter().map(|(_, b)| b).collect();
    Ok(AtBp { basis, lt, l, bden })
}

/// The first-order rate of actuator `a` along the twist `tw` at BP.
fn rate<Q: RationalField>(q: &Q, bp: &AtBp<Q::Elem>, a: usize, tw: &[Q::Elem; 6]) -> Result<Q::Elem> {
    let num = (0..6).fold(q.zero(), |acc, k| q.add(&acc, &q.mul(bp.l.get(a, k).expect("12x6"), &tw[k])));
    q.div(&num, &q.mul(&bp.bden[a], &bp.bden[a]))
}

/// The rank of the rows `rows` of L·T.
fn rank_rows<Q: RationalField>(q: &Q, bp: &AtBp<Q::Elem>, rows: &[usize]) -> usize {
    let m = Matrix::from_fn(rows.len(), bp.lt.ncols(), |i, j| bp.lt.get(rows[i], j).expect("in range").clone());
    rank(q, &m)
}

/// The twists of T on which the rows `rows` of L·T vanish.
fn locked_kernel<Q: RationalField>(q: &Q, bp: &AtBp<Q::Elem>, rows: &[usize]) -> Vec<[Q::Elem; 6]> {
    let m = Matrix::from_fn(rows.len(), bp.lt.ncols(), |i, j| bp.lt.get(rows[i], j).expect("in range").clone());
    kernel(q, &m)
        .into_iter()
        .map(|x| {
            std::array::from_fn(|k| (0..x.len()).fold(q.zero(), |acc, j| q.add(&acc, &q.mul(&x[j], &bp.basis[j][k]))))
        })
        .collect()
}

/// Whether twist `tw` is a nonzero multiple of the pure rotation (ω, 0).
fn is_rotation_about<Q: RationalField>(q: &Q, tw: &[Q::Elem; 6], omega: [i64; 3]) -> bool {
    let Some(i) = (0..3).find(|&i| omega[i] != 0) else { return false };
    if q.is_zero(&tw[i]) {
        return false;
    }
    let s = q.div(&tw[i], &q.from_i64(omega[i])).expect("nonzero");
    (0..3).all(|k| tw[k] == q.mul(&s, &q.from_i64(omega[k]))) && (3..6).all(|k| q.is_zero(&tw[k]))
}

/// The actuators locked identically along a motion (parameter constant as
/// a rational function), with each parameter's (numerator, denominator).
/// The actuator parameters along a motion, (numerator, denominator).
type Params<E> = Vec<(Poly<E>, Poly<E>)>;

fn locked_along<Q: RationalField>(m: &Motion<Q>, bp_point: &[Q::Elem]) -> Result<(Vec<usize>, Params<Q::Elem>)> {
    let r = &m.ring;
    let (pts, den) = m.moved();
    let params = parameters(r, &pts, &den);
    let mut locked = Vec::new();
    for (i, (a, b)) in params.iter().enumerate() {
        let (a0, b0) = (r.eval(a, bp_point)?, r.eval(b, bp_point)?);
        let diff = r.sub(&r.scale(a, &b0), &r.scale(b, &a0));
        if diff.is_zero() {
            locked.push(i);
        }
    }
    Ok((locked, params))
}

/// The value of actuator `i`'s parameter at `point` (a witness that it moves).
fn value_at<Q: RationalField>(m: &Motion<Q>, params: &Params<Q::Elem>, i: usize, point: &[Q::Elem]) -> Result<Q::Elem> {
    let r = &m.ring;
    r.coeff().div(&r.eval(&params[i].0, point)?, &r.eval(&params[i].1, point)?)
}

fn names(acts: &[Actuator], idx: &[usize]) -> String {
    idx.iter().map(|&i| acts[i].name()).collect::<Vec<_>>().join(", ")
}

fn point_names<Q: RationalField>(m: &Motion<Q>, p: &[Q::Elem]) -> Vec<(String, String)> {
    m.ring.vars().iter().cloned().zip(p.iter().map(|x| m.ring.coeff().fmt_elem(x))).collect()
}

/// Clause (a): type 3 from BP.
fn clause_a<Q: RationalField>(
    q: &Q,
    bp: &AtBp<Q::Elem>,
    dim: usize,
    acts: &[Actuator],
    ob: &mut Vec<Obligation>,
) -> Result<(bool, String)> {
    let mut all = true;
    let mut any_vertex_triple = 0;
    for e in motions::body_diagonals().into_iter().filter(|e| e[0] == 1) {
        let tw: [Q::Elem; 6] = std::array::from_fn(|k| if k < 3 { q.from_i64(e[k]) } else { q.zero() });
        // The vertex i with P_i = ±e: the faces opposite P_i and Q_i are perpendicular to e.
        let i = (1..=4).find(|&i| parallel(vertex(Frame::P, i), e)).expect("a body diagonal is a vertex direction");
        for frame in [Frame::P, Frame::Q] {
            let face: Vec<usize> =
                (0..12).filter(|&a| acts[a].frame == frame && acts[a].ends().0 != i && acts[a].ends().1 != i).collect();
            let r = rank_rows(q, bp, &face);
            let rates: Vec<Q::Elem> = face.iter().map(|&a| rate(q, bp, a, &tw)).collect::<Result<_>>()?;
            let driven = rates.iter().all(|x| !q.is_zero(x));
            all &= r == dim && driven;
            ob.push(Obligation::check(
                format!(
                    "(a) type 3 about ({},{},{}): the actuators on the edges {} of the {:?} face perpendicular to the axis (coplanar) have rank {} on T and all move (rates {})",
                    e[0], e[1], e[2], names(acts, &face), frame, r,
                    rates.iter().map(|x| q.fmt_elem(x)).collect::<Vec<_>>().join(", ")
                ),
                r == dim && driven,
            ));
            // Contrast: the three edges of that frame through vertex i (not coplanar).
            let star: Vec<usize> = (0..12)
                .filter(|&a| acts[a].frame == frame && (acts[a].ends().0 == i || acts[a].ends().1 == i))
                .collect();
            if rank_rows(q, bp, &star) == 3 {
                any_vertex_triple += 1;
            }
        }
    }
    // Negative control: the claim "the first face actuator is locked along type 3" is rejected.
    let tw: [Q::Elem; 6] = std::array::from_fn(|k| if k < 3 { q.one() } else { q.zero() });
    let r0 = rate(q, bp, 0, &tw)?;
    ob.push(
        Obligation::check(
            format!(
                "(a) negative control: `{} is locked along type 3 about (1,1,1) at BP` is rejected (nonzero rate)",
                acts[0].name()
            ),
            !q.is_zero(&r0),
        )
        .with_witness(Witness {
            point: vec![("twist".into(), "omega = (1,1,1), v = 0".into())],
            what: format!("rate of {}", acts[0].name()),
            value: q.fmt_elem(&r0),
        }),
    );
    let contrast = if any_vertex_triple == 0 {
        "Coplanarity matters: none of the 8 triples of edges through one vertex (not coplanar) has rank 3.".to_string()
    } else {
        format!("Coplanarity is typical, not necessary: {any_vertex_triple} of 8 triples of edges through one vertex (not coplanar) also have rank 3.")
    };
    let verb = if all { "holds" } else { "fails" };
    let finding = format!(
        "(a) {verb}: T is 3-dimensional, so fewer than three prescribed actuator rates leave a line or plane of tangent directions; the three actuators on the edges of a face perpendicular to the type 3 axis determine it (rank 3) and all move. {contrast}"
    );
    Ok((all, finding))
}

/// Clause (b): type 1 about each cube axis.
fn clause_b<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    bp: &AtBp<Q::Elem>,
    acts: &[Actuator],
    ob: &mut Vec<Obligation>,
) -> Result<(bool, String)> {
    let q = sys.ring.coeff();
    let mut all = true;
    let mut found = Vec::new();
    for c in 0..3 {
        let fam = MotionFamily::type_1(sys, crate::mechanism::labels::Axis::from_index(c))?;
        let m = &fam.motion;
        let bp_point = [q.one(), q.zero()];
        let (locked, params) = locked_along(m, &bp_point)?;
        // Two locked actuators on non-intersecting edges (P edges first).
        let choice = locked
            .iter()
            .flat_map(|&a| locked.iter().map(move |&b| (a, b)))
            .find(|&(a, b)| a < b && !edges_meet_at_bp(&acts[a], &acts[b]));
        let Some((a1, a2)) = choice else {
            all = false;
            ob.push(Obligation::check(
                format!("(b) type 1 about {}: two locked actuators on non-intersecting edges", ["x", "y", "z"][c]),
                false,
            ));
            continue;
        };
        let mut omega = [0; 3];
        omega[c] = 1;
        let ker = locked_kernel(q, bp, &[a1, a2]);
        let initiate = ker.len() == 1 && is_rotation_about(q, &ker[0], omega);
        // Maintain: along the motion, coplanarity Jacobian and the two locked rates leave exactly the type 1 twist.
        let (pts, den) = m.moved();
        let r = &m.ring;
        let jc = jacobian(r, &pts, &den)?;
        let l = rate_matrix(r, &pts, &den)?;
        let mut rows: Vec<Vec<Poly<Q::Elem>>> = jc.rows().map(|x| x.to_vec()).collect();
        rows.push(l.row(a1).expect("row").to_vec());
        rows.push(l.row(a2).expect("row").to_vec());
        let stacked = Matrix::from_rows(rows)?;
        let rk = rank_domain(r, &stacked)?;
        let in_kernel = stacked.rows().all(|row| row[c].is_zero());
        let driven: Vec<usize> = (0..12).filter(|&a| !l.get(a, c).expect("12x6").is_zero()).collect();
        let ok = initiate && rk == 5 && in_kernel && !driven.is_empty();
        all &= ok;
        ob.push(Obligation::check(
            format!(
                "(b) type 1 about {}: locked identically along it: {}; with {} and {} locked (edges do not meet), the tangent directions at BP reduce to the type 1 rotation ({}), and at every point of the motion the coplanarity Jacobian with the two locked rates has rank {} over Q(w,t) with the type 1 twist in its kernel; driven: {}",
                ["x", "y", "z"][c], names(acts, &locked), acts[a1].name(), acts[a2].name(), initiate, rk, names(acts, &driven)
            ),
            ok,
        ));
        found.push(format!("type 1 about {}: locked {}", ["x", "y", "z"][c], names(acts, &locked)));
        // Negative control: an actuator on an edge meeting a1's edge is not locked.
        if let Some(bad) = (0..12).find(|&b| b != a1 && edges_meet_at_bp(&acts[a1], &acts[b]) && !locked.contains(&b)) {
            let pt = [q.one(), q.from_ratio(1, 2)?];
            let v = value_at(m, &params, bad, &pt)?;
            let half = q.from_ratio(1, 2)?;
            ob.push(
                Obligation::check(
                    format!(
                        "(b) negative control: `{} (its edge meets {}) is locked along type 1 about {}` is rejected",
                        acts[bad].name(),
                        acts[a1].name(),
                        ["x", "y", "z"][c]
                    ),
                    v != half,
                )
                .with_witness(Witness {
                    point: point_names(m, &pt),
                    what: format!("parameter on {}", acts[bad].name()),
                    value: q.fmt_elem(&v),
                }),
            );
        }
    }
    let verb = if all { "holds" } else { "fails" };
    Ok((all, format!("(b) {verb}: {}.", found.join("; "))))
}

/// Clause (c): type 2 about each face diagonal line.
fn clause_c<Q: RationalField>(
    sys: &ConstraintSystem<Q>,
    acts: &[Actuator],
    ob: &mut Vec<Obligation>,
) -> Result<(bool, String)> {
    let q = sys.ring.coeff();
    let mut all = true;
    let mut found = Vec::new();
    let mut negative_done = false;
    for v in crate::mechanism::poses::catalog::face_diagonals() {
        let fam = MotionFamily::type_2(sys, v)?;
        if fam.axis != v {
            continue; // one per axis line
        }
        let m = &fam.motion;
        let (locked, params) = locked_along(m, &[q.one(), q.zero()])?;
        let along: Vec<usize> = locked.iter().copied().filter(|&a| parallel(edge_direction(&acts[a]), v)).collect();
        let ok = !along.is_empty();
        all &= ok;
        ob.push(Obligation::check(
            format!(
                "(c) type 2 about ({},{},{}): locked identically along it: {}; of these, parallel to the axis: {}",
                v[0],
                v[1],
                v[2],
                names(acts, &locked),
                names(acts, &along)
            ),
            ok,
        ));
        found.push(format!(
            "about ({},{},{}) locked {} (parallel to the axis: {})",
            v[0],
            v[1],
            v[2],
            names(acts, &locked),
            names(acts, &along)
        ));
        if !negative_done {
            if let Some(bad) = (0..12).find(|&a| !parallel(edge_direction(&acts[a]), v) && !locked.contains(&a)) {
                let pt = [q.one(), q.from_ratio(1, 2)?];
                let val = value_at(m, &params, bad, &pt)?;
                ob.push(
                    Obligation::check(
                        format!("(c) negative control: `{} (not parallel to the axis) is locked along type 2 about ({},{},{})` is rejected", acts[bad].name(), v[0], v[1], v[2]),
                        val != q.from_ratio(1, 2)?,
                    )
                    .with_witness(Witness { point: point_names(m, &pt), what: format!("parameter on {}", acts[bad].name()), value: q.fmt_elem(&val) }),
                );
                negative_done = true;
            }
        }
    }
    let verb = if all { "holds" } else { "fails" };
    Ok((all, format!("(c) {verb}: along type 2 {}.", found.join("; "))))
}

/// The perturbable inputs of C21 (see [`super::topology::run_with`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// The dimension of the tangent space at BP, the number of actuator
    /// rates that determine a motion there: 3 (three freedoms at BP).
    pub tangent_dim: usize,
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests).
    pub rotation: RotationModel,
}

impl Input {
    /// The value of the paper.
    pub fn paper() -> Self {
        Input { tangent_dim: 3, rotation: RotationModel::EULER_RODRIGUES }
    }
    /// These inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        Input { rotation, ..self }
    }
}

/// Decide C21 on the inputs `input` ([`Input::paper`] in `verify`), over
/// malachite.
pub fn c21(input: &Input) -> Result<ClaimResult> {
    c21_on(QMal, input)
}

/// Decide C21 on the inputs `input`, with coefficients in `q` (either
/// backend; the same text on both).
pub fn c21_on<Q: RationalField>(q: Q, input: &Input) -> Result<ClaimResult> {
    let start = Instant::now();
    let sys = constraints::derive_for(&Mechanism::cube().with_rotation(input.rotation), q.clone())?;
    let acts = actuators();
    let bp = at_bp(&q)?;
    let mut ob = Vec::new();
    let pure = bp.basis.iter().all(|b| b[3..].iter().all(|x| q.is_zero(x)));
    let dim = input.tangent_dim;
    let t_ok = bp.basis.len() == dim && pure;
    ob.push(Obligation::check(
        format!("at BP the tangent space T (kernel of the coplanarity Jacobian) has dimension {} and consists of pure rotations (v = 0): {}", bp.basis.len(), pure),
        t_ok,
    ));
    let full_rank = rank(&q, &bp.lt);
    ob.push(Obligation::check(
        format!(
            "at BP the twelve actuator rates on T have rank {full_rank} (every tangent direction moves some actuator)"
        ),
        full_rank == dim,
    ));
    let (a, fa) = clause_a(&q, &bp, dim, &acts, &mut ob)?;
    let (b, fb) = clause_b(&sys, &bp, &acts, &mut ob)?;
    let (c, fc) = clause_c(&sys, &acts, &mut ob)?;
    let printed = t_ok && full_rank == dim && a && b && c;
    let verdict = decide(Some(printed), false);
    let finding = format!(
        "Definitions: an actuator is the ball on one edge at its pair's meeting point (parameter lambda on a P edge, mu on a Q edge); locked along a motion = the parameter is constant identically (rational function of the motion parameters), driven = it moves; at BP, prescribing the rates of a set S of actuators initiates a unique motion iff their rate matrix on the tangent space T has rank dim T = 3. {fa} {fb} {fc}"
    );
    Ok(exact_claim(
        "C21",
        verdict,
        "exact rates of the 12 actuator parameters: on the tangent space at BP (kernel of the twist Jacobian) and identically along the type 1, 2, 3 closed forms",
        start,
        finding,
        ob,
    ))
}
