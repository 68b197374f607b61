//! The catalog of singular poses of a box (issue #12 §4), exact: BP, the
//! half-turn poses (the components whose rotations are a single
//! half-turn, the CBP of the cube, taken at b = 0 of their translation
//! family), and the ends of the physical range from BP
//! ([`super::range`]) along the principal directions of every 1- or
//! 2-dimensional component through BP whose rotations are about fixed
//! axes (a linear rotation ideal in x, y, z): the directions with entries
//! in {−1, 0, 1}, the box's face and body diagonals (±a_i, ±a_j),
//! (±a1, ±a2, ±a3), and a line's own direction, each kept when it lies in
//! the component's set of axes. For a mechanism that is not a box (issue
//! #23 item 5) the directions are those of {−1, 0, 1}³, then those of P's
//! edges (both ways), of the midpoints of P's edges and of P's vertices
//! about P's centroid, and of Q's vertices about Q's centroid, as primitive
//! integer vectors: at a box these are its face diagonals, face normals and
//! body diagonals.
//!
//! Every pose with coordinates in K = Q(√m, √n) is built exactly and
//! analysed with the box's own vertices: the twelve derived conditions,
//! vertex coincidences and the meeting of each paired edge
//! ([`crate::mechanism::poses::geometry::meet`]); a range end whose τ lies
//! in no such field keeps the coincidences and contacts found on the
//! rational functions of τ.
//!
//! Canonical form: poses in the order BP, half-turns (component order),
//! range ends (component order, then direction order as listed above);
//! one pose per direction up to positive scaling.

use super::range::{end_kind, present, tau_in_field, AxisMotion, AxisRange};
use super::BoxAnalysis;
use crate::error::Result;
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, RationalField, Ring};
use crate::mechanism::constraints::ConstraintSystem;
use crate::mechanism::dot3;
use crate::mechanism::poses::geometry::{analyse, moved_of, rotation_matrix, Meet, Point};
use crate::poly::Poly;
use serde::Serialize;

/// One pose of a box's catalog.
#[derive(Clone, Debug, Serialize)]
pub struct BoxPose {
    /// Its name: `BP`, `half-turn z`, or the end's kind and direction
    /// (`CP (0,0,1)`, `vertex coincidence (1,2,0)`).
    pub name: String,
    /// `BP`, `half-turn` or `range end`.
    pub class: &'static str,
    /// What meets there (a range end's kind, [`end_kind`]), else empty.
    pub kind: String,
    /// The component(s) it lies on.
    pub component: String,
    /// Their indices in the analysis (not serialised: `component` says the
    /// same in words; names of components may contain ` = `).
    #[serde(skip)]
    pub on: Vec<usize>,
    /// The rotation axis of a range end.
    pub axis: Option<Vec<String>>,
    /// tan(θ/2) of a range end, exact.
    pub tan_half: Option<String>,
    /// θ of a range end in degrees (display only).
    pub theta_deg: Option<f64>,
    /// The quaternion (1, τ·a) of a range end, (w, x, y, z) of a
    /// half-turn; `None` when τ lies in no field Q(√m, √n).
    pub quaternion: Option<Vec<String>>,
    /// The translation b (exact), when the pose is built in K.
    pub b: Option<Vec<String>>,
    /// The vertex coincidences (`Q2=P1`).
    pub coincident: Vec<String>,
    /// The paired edges meeting at a segment end (`P1P3|Q2Q4`).
    pub at_endpoint: Vec<String>,
    /// Whether all twelve derived conditions vanish (exact, in K).
    pub constraints_satisfied: Option<bool>,
    /// Whether every paired edge touches its partner inside both closed
    /// segments (exact, in K).
    pub physical: Option<bool>,
    /// The dimension of the admissible translations at this rotation on
    /// its component (2 at a CBP-like half-turn).
    pub translation_dimension: usize,
}

/// The catalog of a box, or of any mechanism.
#[derive(Clone, Debug, Serialize)]
pub struct BoxCatalog {
    /// The box's edge lengths (empty, and not serialised, for a mechanism
    /// that is not a box).
    #[serde(rename = "box", skip_serializing_if = "Vec::is_empty")]
    pub box_: Vec<String>,
    /// The poses.
    pub poses: Vec<BoxPose>,
    /// Components through BP without fixed-axis directions (their
    /// rotations are not about fixed axes), by name.
    pub not_fixed_axis: Vec<String>,
}

/// The exact analysis of a pose (q, b) of the box: the twelve conditions,
/// coincidences, and each pair's meeting. Returns (satisfied,
/// coincidences, pairs at a segment end, physical).
pub fn analyse_pose<Q: RationalField>(
    f: &Biquad<Q>,
    sys: &ConstraintSystem<Q>,
    q: &[Elem<Q>; 4],
    b: &Point<Q>,
) -> Result<(bool, Vec<String>, Vec<String>, bool)> {
    let r = rotation_matrix(f, q)?;
    let a = analyse(f, sys, &moved_of(f, &sys.mechanism, &r, b));
    let at_end = a.pairs.iter().filter(|p| p.meet == Meet::Endpoint).map(|p| p.pair.name()).collect();
    Ok((a.satisfied(|v| f.is_zero(v)), a.coincident_names(), at_end, a.physical()))
}

/// The value of a rational function of τ at τ ∈ K (Horner).
fn eval_in<Q: RationalField>(f: &Biquad<Q>, p: &[Q::Elem], t: &Elem<Q>) -> Elem<Q> {
    p.iter().rev().fold(f.zero(), |acc, c| f.add(&f.mul(&acc, t), &f.from_base(c.clone())))
}

/// The candidate directions of a component's set of axes (see the module
/// documentation), for half-sizes `h`.
fn candidates<Q: RationalField>(q: &Q, h: &[Q::Elem; 3]) -> Vec<[Q::Elem; 3]> {
    let mut out = Vec::new();
    for x in [1i64, -1, 0] {
        for y in [1i64, -1, 0] {
            for z in [1i64, -1, 0] {
                if (x, y, z) != (0, 0, 0) {
                    out.push([q.from_i64(x), q.from_i64(y), q.from_i64(z)]);
                }
            }
        }
    }
    let signs = [1i64, -1];
    for (i, j) in [(0usize, 1usize), (1, 2), (2, 0)] {
        for si in signs {
            for sj in signs {
                let mut v = [q.zero(), q.zero(), q.zero()];
                v[i] = q.mul(&q.from_i64(si), &h[i]);
                v[j] = q.mul(&q.from_i64(sj), &h[j]);
                out.push(v);
            }
        }
    }
    for s in 0..8 {
        out.push(std::array::from_fn(|c| {
            let sg = if s & (1 << c) == 0 { 1 } else { -1 };
            q.mul(&q.from_i64(sg), &h[c])
        }));
    }
    out
}

/// The candidate directions for a mechanism that is not a box (see the
/// module documentation): {−1, 0, 1}³ ∖ 0 in the box's order, then P's
/// edges Ps − Pr and Pr − Ps, the midpoints of P's edges, the vertices of P
/// (both about P's centroid) and the vertices of Q (about Q's centroid),
/// each as its primitive integer vector; zero vectors skipped. All but the
/// first set move with the frames, so a mechanism placed by a rotation R
/// has the directions R·a of its first placement's.
fn mechanism_candidates<Q: RationalField>(q: &Q, mech: &crate::mechanism::Mechanism) -> Vec<[Q::Elem; 3]> {
    let zero = [q.zero(), q.zero(), q.zero()];
    let mut out: Vec<[Q::Elem; 3]> =
        candidates(q, &zero).into_iter().filter(|v| v.iter().any(|x| !q.is_zero(x))).collect();
    let pt =
        |v: &crate::mechanism::linkage::RatPoint| -> [Q::Elem; 3] { std::array::from_fn(|c| q.from_rational(&v[c])) };
    let sub = |a: &[Q::Elem; 3], b: &[Q::Elem; 3]| -> [Q::Elem; 3] { std::array::from_fn(|c| q.sub(&a[c], &b[c])) };
    let centroid = |pts: &[[Q::Elem; 3]]| -> [Q::Elem; 3] {
        let n = q.from_i64(pts.len() as i64);
        std::array::from_fn(|c| {
            let s = pts.iter().fold(q.zero(), |acc, p| q.add(&acc, &p[c]));
            q.div(&s, &n).expect("a frame has vertices")
        })
    };
    let ps: Vec<[Q::Elem; 3]> = (1..=mech.p_count()).map(|i| pt(mech.p(i))).collect();
    let qs: Vec<[Q::Elem; 3]> = (1..=mech.q_count()).map(|i| pt(mech.q(i))).collect();
    let (cp, cq) = (centroid(&ps), centroid(&qs));
    let half = q.from_ratio(1, 2).expect("2 is nonzero");
    let mut more: Vec<[Q::Elem; 3]> = Vec::new();
    let n = ps.len();
    let edges: Vec<(usize, usize)> = (0..n).flat_map(|r| (r + 1..n).map(move |s| (r, s))).collect();
    for &(r, s) in &edges {
        let d = sub(&ps[s], &ps[r]);
        more.push(d.clone());
        more.push(d.map(|x| q.neg(&x)));
    }
    for &(r, s) in &edges {
        let mid: [Q::Elem; 3] = std::array::from_fn(|c| q.mul(&q.add(&ps[r][c], &ps[s][c]), &half));
        more.push(sub(&mid, &cp));
    }
    more.extend(ps.iter().map(|p| sub(p, &cp)));
    more.extend(qs.iter().map(|p| sub(p, &cq)));
    out.extend(
        more.into_iter().filter(|v| v.iter().any(|x| !q.is_zero(x))).map(|v| super::range::primitive_axis(q, &v)),
    );
    out
}

/// Whether two nonzero vectors point the same way (positive multiples).
fn same_direction<Q: RationalField>(q: &Q, a: &[Q::Elem; 3], b: &[Q::Elem; 3]) -> bool {
    let c = crate::mechanism::cross3(q, a, b);
    c.iter().all(|x| q.is_zero(x)) && q.sign(&dot3(q, a, b)) == std::cmp::Ordering::Greater
}

/// The (x, y, z) coefficient rows of a linear rotation ideal without w
/// (the fixed-axis components through BP), else `None`.
fn axis_rows<Q: RationalField>(an: &BoxAnalysis<Q>, index: usize) -> Option<Vec<[Q::Elem; 3]>> {
    let r = &an.model.ring;
    let k = r.coeff();
    let basis: &[Poly<Q::Elem>] = &an.analysis.cases.components[index].piece.prime.basis;
    let mut rows = Vec::new();
    for g in basis {
        if r.degree(g) != Some(1) {
            return None;
        }
        let mut row = [k.zero(), k.zero(), k.zero()];
        for (m, c) in g.terms() {
            let e = r.exps(*m);
            let i = e.iter().position(|&x| x == 1)?;
            if i == 0 || i > 3 {
                return None;
            }
            row[i - 1] = c.clone();
        }
        rows.push(row);
    }
    Some(rows)
}

/// A line's own direction (the null space of two independent rows).
fn line_direction<Q: RationalField>(q: &Q, rows: &[[Q::Elem; 3]]) -> Option<[Q::Elem; 3]> {
    for i in 0..rows.len() {
        for j in i + 1..rows.len() {
            let c = crate::mechanism::cross3(q, &rows[i], &rows[j]);
            if c.iter().any(|x| !q.is_zero(x)) {
                return Some(c);
            }
        }
    }
    None
}

fn direction_text<Q: RationalField>(q: &Q, a: &[Q::Elem; 3]) -> String {
    format!("({})", a.iter().map(|x| q.fmt_elem(x)).collect::<Vec<_>>().join(","))
}

/// The catalog of a box, or of any mechanism (see the module
/// documentation).
pub fn box_catalog<Q: RationalField>(an: &BoxAnalysis<Q>) -> Result<BoxCatalog> {
    let q = an.system.ring.coeff();
    let sys = &an.system;
    let f = Biquad::standard(q.clone())?;
    let mut poses = Vec::new();
    // BP.
    let one: [Elem<Q>; 4] = [f.one(), f.zero(), f.zero(), f.zero()];
    let zero: Point<Q> = std::array::from_fn(|_| f.zero());
    let (sat, coin, at_end, phys) = analyse_pose(&f, sys, &one, &zero)?;
    let through: Vec<String> = an.components.iter().filter(|c| c.through_bp).map(|c| c.name.clone()).collect();
    poses.push(BoxPose {
        name: "BP".into(),
        class: "BP",
        kind: String::new(),
        component: through.join(", "),
        on: (0..an.components.len()).filter(|&i| an.components[i].through_bp).collect(),
        axis: None,
        tan_half: None,
        theta_deg: None,
        quaternion: Some(one.iter().map(|x| f.text(x)).collect()),
        b: Some(zero.iter().map(|x| f.text(x)).collect()),
        coincident: coin,
        at_endpoint: at_end,
        constraints_satisfied: Some(sat),
        physical: Some(phys),
        translation_dimension: 0,
    });
    // Half-turns: a single rotation on a rational chart, b at s = 0.
    for (ci, c) in an.components.iter().enumerate() {
        let chart = &c.proof.chart;
        if c.rotation_dimension != 0 || !chart.ideal.is_empty() {
            continue;
        }
        let cr = &chart.ring;
        let pt: Vec<Q::Elem> =
            (0..cr.nvars()).map(|i| if chart.free.contains(&i) { q.zero() } else { q.one() }).collect();
        let qv: Vec<Q::Elem> = chart.q.iter().map(|p| cr.eval(p, &pt)).collect::<Result<_>>()?;
        let den = cr.eval(&c.proof.den, &pt)?;
        if q.is_zero(&den) {
            continue;
        }
        let b: Vec<Q::Elem> = c.proof.num.iter().map(|p| q.div(&cr.eval(p, &pt)?, &den)).collect::<Result<_>>()?;
        let qk: [Elem<Q>; 4] = std::array::from_fn(|i| f.from_base(qv[i].clone()));
        let bk: Point<Q> = std::array::from_fn(|i| f.from_base(b[i].clone()));
        let (sat, coin, at_end, phys) = analyse_pose(&f, sys, &qk, &bk)?;
        let axis = ["x", "y", "z"].iter().zip(&qv[1..]).filter(|(_, v)| !q.is_zero(v)).map(|(n, _)| *n);
        let axis: Vec<&str> = axis.collect();
        let name = if axis.len() == 1 {
            format!("half-turn {}", axis[0])
        } else {
            format!("half-turn ({})", qv[1..].iter().map(|x| q.fmt_elem(x)).collect::<Vec<_>>().join(","))
        };
        poses.push(BoxPose {
            name,
            class: "half-turn",
            kind: String::new(),
            component: c.name.clone(),
            on: vec![ci],
            axis: None,
            tan_half: None,
            theta_deg: Some(180.0),
            quaternion: Some(qk.iter().map(|x| f.text(x)).collect()),
            b: Some(bk.iter().map(|x| f.text(x)).collect()),
            coincident: coin,
            at_endpoint: at_end,
            constraints_satisfied: Some(sat),
            physical: Some(phys),
            translation_dimension: c.translation_dimension,
        });
    }
    // Range ends along the principal directions.
    let principal = match an.mechanism.box_half_sizes() {
        Some(half) => candidates(q, &std::array::from_fn(|i| q.from_rational(&half[i]))),
        None => mechanism_candidates(q, &an.mechanism),
    };
    let mut seen: Vec<[Q::Elem; 3]> = Vec::new();
    let mut not_fixed_axis = Vec::new();
    for (i, c) in an.components.iter().enumerate() {
        if !c.through_bp || c.translation_dimension > 0 || !(1..=2).contains(&c.rotation_dimension) {
            continue;
        }
        let Some(rows) = axis_rows(an, i) else {
            not_fixed_axis.push(c.name.clone());
            continue;
        };
        let mut dirs = principal.clone();
        if let Some(d) = line_direction(q, &rows) {
            dirs.push(d.clone());
            dirs.push(d.map(|x| q.neg(&x)));
        }
        for d in dirs {
            if rows.iter().any(|r| !q.is_zero(&dot3(q, r, &d))) || seen.iter().any(|s| same_direction(q, s, &d)) {
                continue;
            }
            seen.push(d.clone());
            for (names, m, r) in super::range::motions_about(an, &d)? {
                let on = an.components.iter().enumerate().filter(|(_, c)| names.contains(&c.name)).map(|(i, _)| i);
                poses.push(end_pose(&f, sys, (&names.join(" = "), on.collect()), &m, &r)?);
            }
        }
    }
    let box_ = an.spec.as_ref().map(|s| s.texts()).unwrap_or_default();
    Ok(BoxCatalog { box_, poses, not_fixed_axis })
}

/// The pose at the end of a range (exact in K when τ lies there).
fn end_pose<Q: RationalField>(
    f0: &Biquad<Q>,
    sys: &ConstraintSystem<Q>,
    (family, on): (&str, Vec<usize>),
    m: &AxisMotion<Q>,
    r: &AxisRange<Q>,
) -> Result<BoxPose> {
    let q = f0.q();
    let view = present(q, family, &m.axis, r);
    let dir = direction_text(q, &m.axis);
    let mut pose = BoxPose {
        name: format!("{} {dir}", view.range.ends_at.kind),
        class: "range end",
        kind: view.range.ends_at.kind.to_string(),
        component: family.to_string(),
        on,
        axis: Some(view.range.axis.clone()),
        tan_half: Some(view.range.tan_half.clone()),
        theta_deg: Some(view.range.theta_max_deg),
        quaternion: None,
        b: None,
        coincident: view.range.ends_at.coincident.clone(),
        at_endpoint: view.contacts_at_end.iter().map(|s| s.split(':').next().unwrap_or(s).to_string()).collect(),
        constraints_satisfied: None,
        physical: None,
        translation_dimension: 0,
    };
    let Some(end) = &r.end else {
        pose.name = format!("half-turn {dir}");
        return Ok(pose);
    };
    pose.kind = end_kind(end).to_string();
    let n2 = m.axis.iter().fold(q.zero(), |acc, x| q.add(&acc, &q.mul(x, x)));
    if let Some((f, tau, _)) = tau_in_field(q, end, &n2) {
        let qk: [Elem<Q>; 4] = [
            f.one(),
            f.mul(&tau, &f.from_base(m.axis[0].clone())),
            f.mul(&tau, &f.from_base(m.axis[1].clone())),
            f.mul(&tau, &f.from_base(m.axis[2].clone())),
        ];
        let mut bk: Vec<Elem<Q>> = Vec::new();
        for (num, den) in &m.b {
            bk.push(f.div(&eval_in(&f, num, &tau), &eval_in(&f, den, &tau))?);
        }
        let bk: Point<Q> = bk.try_into().expect("three coordinates");
        let (sat, coin, at_end, phys) = analyse_pose(&f, sys, &qk, &bk)?;
        pose.quaternion = Some(qk.iter().map(|x| f.text(x)).collect());
        pose.b = Some(bk.iter().map(|x| f.text(x)).collect());
        pose.constraints_satisfied = Some(sat);
        pose.physical = Some(phys);
        // The exact pose must show what the rational functions found.
        if coin != pose.coincident || at_end != pose.at_endpoint {
            return Err(crate::error::Error::Unsupported {
                what: format!(
                    "internal: the end pose {} disagrees with its range ({coin:?} vs {:?}, {at_end:?} vs {:?})",
                    pose.name, pose.coincident, pose.at_endpoint
                ),
            });
        }
    }
    Ok(pose)
}
