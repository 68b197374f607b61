//! `tetrapair pose`: the exact pose for an axis and an angle. The axis
//! decides the motion family (Section 4.4): along a cube axis type 1, in a
//! principal plane type I (type 2 on a face diagonal), along a body
//! diagonal type 3; any other axis is no admissible family. The quaternion
//! is (|a|, τ·a) with τ = tan(θ/2) (θ = 180° gives (0, a)), the translation
//! the family's closed form.
//!
//! Canonical form of the report: exact entries as canonical text of
//! [`Biquad`], decimals with 6 digits.

use super::catalog::{type_3_b, type_i_b};
use super::{BSource, Pose, PoseClass};
use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, QMal, RationalField, Ring};
use crate::mechanism::labels::PoseId;
use crate::mechanism::motions::MotionKind;
use crate::poly::parse::Expr;
use crate::poly::{Order, PolyRing};
use serde::Serialize;
use std::cmp::Ordering;

/// The angle of a pose request.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AngleInput {
    /// Degrees; exact for 0, ±30, ±45, ±60, ±90, ±120, ±135, ±150, ±180.
    Degrees(String),
    /// tan(θ/2) as an expression (rationals, + − * / ^, sqrt(n)).
    TanHalf(String),
}

/// A parsed angle.
enum Angle {
    Degrees(i64),
    TanHalf(Expr),
}

/// The admissible motion family of an axis (malachite rationals; see
/// [`family_of_in`]).
pub fn family_of(a: &[malachite_q::Rational; 3]) -> Result<MotionKind> {
    family_of_in(&QMal, a)
}

/// The admissible motion family of an axis with components in `q`.
pub fn family_of_in<Q: RationalField>(q: &Q, a: &[Q::Elem; 3]) -> Result<MotionKind> {
    let abs: Vec<Q::Elem> = a.iter().map(|x| if q.sign(x) == Ordering::Less { q.neg(x) } else { x.clone() }).collect();
    let nz: Vec<&Q::Elem> = abs.iter().filter(|x| !q.is_zero(x)).collect();
    match nz.len() {
        0 => Err(Error::Unsupported { what: "the zero axis has no direction".into() }),
        1 => Ok(MotionKind::Type1),
        2 if nz[0] == nz[1] => Ok(MotionKind::Type2),
        2 => Ok(MotionKind::TypeI),
        _ if nz[0] == nz[1] && nz[1] == nz[2] => Ok(MotionKind::Type3),
        _ => {
            // Name the nearest admissible family (by angle; f64 for the message only).
            let v: Vec<f64> = a.iter().map(|x| q.to_f64(x)).collect();
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            let (imin, min) =
                (0..3).map(|i| (i, v[i].abs() / n)).fold((0, f64::MAX), |b, c| if c.1 < b.1 { c } else { b });
            let diag = (v[0].abs() + v[1].abs() + v[2].abs()) / (n * 3f64.sqrt());
            let to_plane = min.asin();
            let to_diag = diag.min(1.0).acos();
            let nearest = if to_plane <= to_diag {
                format!(
                    "the principal plane {} = 0 (type I), {:.2} deg away",
                    ["x", "y", "z"][imin],
                    to_plane.to_degrees()
                )
            } else {
                let e: Vec<i64> = v.iter().map(|c| if *c < 0.0 { -1 } else { 1 }).collect();
                format!("the body diagonal ({},{},{}) (type 3), {:.2} deg away", e[0], e[1], e[2], to_diag.to_degrees())
            };
            Err(Error::Unsupported {
                what: format!("the axis is in no principal plane and on no body diagonal, so no motion family admits it; nearest: {nearest}"),
            })
        }
    }
}

/// Parse `text` once; its `sqrt(n)` radicands (one rule for every
/// command, [`Expr::sqrt_radicands`]). A name is an error: these inputs
/// are constants.
pub(crate) fn parse_constant(what: &str, text: &str) -> Result<(Expr, Vec<u64>)> {
    let entry = |e: Error| Error::Entry { entry: what.into(), error: Box::new(e) };
    let e = Expr::parse(text).map_err(entry)?;
    if let Some(name) = e.names().into_iter().next() {
        return Err(entry(Error::UnknownVariable { name }));
    }
    let rads = e.sqrt_radicands().map_err(entry)?;
    Ok((e, rads))
}

/// Evaluate a parsed constant in K (`sqrt(n)` for the radicands K holds);
/// errors are [`Error::Entry`] naming `what`.
pub(crate) fn constant<Q: RationalField>(f: &Biquad<Q>, what: &str, e: &Expr) -> Result<Elem<Q>> {
    let ring = PolyRing::new(f.clone(), &[], Order::Grevlex)?;
    let hook = |name: &str, arg: Option<&str>| -> Option<Result<Elem<Q>>> {
        if name != "sqrt" {
            return None;
        }
        // sqrt(p/q) = sqrt(p·q)/q (the radicands were checked by `Expr::sqrt_radicands`).
        let arg = arg?;
        let (p, q) = crate::poly::parse::sqrt_argument(arg)?;
        let outside = || Error::Unsupported { what: format!("sqrt({}) outside the field", arg.trim()) };
        Some(f.sqrt_int(p * q).ok_or_else(outside).and_then(|r| f.div(&r, &f.from_i64(q as i64))))
    };
    let p = e.eval_with(&ring, &hook).map_err(|e| Error::Entry { entry: what.into(), error: Box::new(e) })?;
    ring.eval(&p, &[])
}

/// An angle in whole degrees, reduced to (−180, 180] (θ and θ − 360° are
/// the same rotation).
fn degrees(deg: &str) -> Result<i64> {
    let d: i64 = deg.trim().parse().map_err(|_| Error::Entry {
        entry: "--angle".into(),
        error: Box::new(Error::Parse { at: 1, expected: "an integer number of degrees".into() }),
    })?;
    let r = d.rem_euclid(360);
    Ok(if r > 180 { r - 360 } else { r })
}

/// The square roots tan(θ/2) needs for an exact angle (reduced by
/// [`degrees`]): √3 for multiples of 30°, √2 for 45° and 135°.
fn degree_radicands(d: i64) -> Vec<u64> {
    match d.abs() {
        30 | 60 | 120 | 150 => vec![3],
        45 | 135 => vec![2],
        _ => vec![],
    }
}

/// tan(θ/2) for an exact angle in degrees (reduced by [`degrees`]);
/// `None` for 180° (w = 0).
fn tan_half_degrees<Q: RationalField>(f: &Biquad<Q>, d: i64) -> Result<Option<Elem<Q>>> {
    let k = f.k();
    let s2 = f.sqrt_int(2);
    let s3 = f.sqrt_int(3);
    let unsupported = || {
        Error::Unsupported {
        what: format!("{d} deg has no exact tangent built in; exact angles are the multiples of 30 and 45 degrees (0, 30, 45, 60, 90, 120, 135, 150, 180, negatives, and these plus multiples of 360); give any other angle as --tan-half EXPR"),
    }
    };
    let need = |e: Option<Elem<Q>>| e.ok_or_else(unsupported);
    let t = match d.abs() {
        0 => f.int(0),
        30 => k.sub(&f.int(2), &need(s3)?),
        45 => k.sub(&need(s2)?, &f.int(1)),
        60 => k.mul(&need(s3)?, &f.ratio(1, 3)),
        90 => f.int(1),
        120 => need(s3)?,
        135 => k.add(&need(s2)?, &f.int(1)),
        150 => k.add(&f.int(2), &need(s3)?),
        180 => return Ok(None),
        _ => return Err(unsupported()),
    };
    Ok(Some(if d < 0 { k.neg(&t) } else { t }))
}

/// The exact pose for `axis` (three expressions) and `angle`, over
/// malachite (the front end's choice; see [`pose_for_in`]).
pub fn pose_for(axis: &[String; 3], angle: &AngleInput) -> Result<(Biquad<QMal>, Pose<QMal>, MotionKind)> {
    pose_for_in(QMal, axis, angle)
}

/// The exact pose for `axis` (three expressions) and `angle`, with
/// coefficients in `q`.
pub fn pose_for_in<Q: RationalField>(
    q: Q,
    axis: &[String; 3],
    angle: &AngleInput,
) -> Result<(Biquad<Q>, Pose<Q>, MotionKind)> {
    // The axis must be rational (it fixes the family); its norm may be irrational.
    let mut rads = Vec::new();
    let mut parsed = Vec::new();
    for (i, a) in axis.iter().enumerate() {
        let what = format!("axis component {}", i + 1);
        let (e, r) = parse_constant(&what, a)?;
        if !r.is_empty() {
            return Err(Error::Unsupported { what: "axis components must be rational".into() });
        }
        parsed.push((what, e));
    }
    let plain = Biquad::standard(q.clone())?;
    let ax: Vec<Elem<Q>> = parsed.iter().map(|(what, e)| constant(&plain, what, e)).collect::<Result<_>>()?;
    let axr: [Q::Elem; 3] = std::array::from_fn(|i| plain.k().as_rational(&ax[i]).expect("rational"));
    let family = family_of_in(&q, &axr)?;
    let n2 = (0..3).fold(q.zero(), |acc, i| q.add(&acc, &q.mul(&axr[i], &axr[i])));
    let (num, den) = q.numer_denom(&n2);
    let nd = crate::mechanism::range::to_u64(&q, &q.mul(&num, &den)).ok_or_else(|| Error::Unsupported {
        what: "axis too large: |a|^2 times its denominator must be below 2^64".into(),
    })?;
    rads.push(nd);
    let angle = match angle {
        AngleInput::Degrees(d) => {
            let d = degrees(d)?;
            rads.extend(degree_radicands(d));
            Angle::Degrees(d)
        }
        AngleInput::TanHalf(t) => {
            let (e, r) = parse_constant("--tan-half", t)?;
            rads.extend(r);
            Angle::TanHalf(e)
        }
    };
    let f = Biquad::for_radicands(q, &rads)?;
    let k = f.k().clone();
    let a: [Elem<Q>; 3] = std::array::from_fn(|i| k.from_base(axr[i].clone()));
    let den_e = k.from_base(den);
    let norm = k.mul(&f.sqrt_int(nd).expect("field chosen for it"), &k.inv(&den_e)?);
    let tau = match &angle {
        Angle::Degrees(d) => tan_half_degrees(&f, *d)?,
        Angle::TanHalf(e) => Some(constant(&f, "--tan-half", e)?),
    };
    let quaternion = match &tau {
        Some(t) => [norm.clone(), k.mul(t, &a[0]), k.mul(t, &a[1]), k.mul(t, &a[2])],
        None => [k.zero(), a[0].clone(), a[1].clone(), a[2].clone()],
    };
    let b = match family {
        MotionKind::Type3 => {
            let e: [i64; 3] = std::array::from_fn(|i| if f.sign(&a[i]) == Ordering::Less { -1 } else { 1 });
            match &tau {
                // s = τ/√3 (q ∝ (1, (τ/√3)·e)).
                Some(t) => type_3_b(&f, e, &k.div(t, &f.sqrt_int(3).expect("norm of a body diagonal"))?)
                    .map_err(pole(family))?,
                // θ = π: the limit s → ∞ of 4s²/(3s² − 1) is 4/3.
                None => [e[1] * e[2], e[2] * e[0], e[0] * e[1]].map(|c| f.ratio(4 * c, 3)),
            }
        }
        _ if tau.is_none() && family == MotionKind::Type1 => std::array::from_fn(|_| k.zero()),
        _ => type_i_b(&f, &quaternion).map_err(pole(family))?,
    };
    let pose = Pose::new(
        &f,
        PoseId::other("pose"),
        PoseClass::General,
        crate::mechanism::labels::Origin::Bp,
        quaternion,
        b,
        BSource::ClosedForm,
    )?;
    Ok((f, pose, family))
}

/// Report a division by zero in a closed-form translation as its pole.
fn pole(family: MotionKind) -> impl Fn(Error) -> Error {
    move |e| match e {
        Error::DivisionByZero => Error::Unsupported {
            what: format!(
                "the {family} closed-form translation has a pole at this angle (no pose of the family there)"
            ),
        },
        e => e,
    }
}

fn texts<Q: RationalField>(f: &Biquad<Q>, v: &[Elem<Q>]) -> Vec<String> {
    v.iter().map(|x| f.text(x)).collect()
}

/// A pose as the front end shows it (`tetrapair pose`): exact entries as
/// canonical text, decimals with 6 digits.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PoseView {
    /// The motion family of the axis.
    #[serde(serialize_with = "crate::mechanism::motions::serialize_paper_name")]
    pub family: MotionKind,
    /// The coefficient field K = Q(√m, √n).
    pub field: String,
    /// The quaternion (unnormalised).
    pub quaternion: Vec<String>,
    /// The translation b.
    pub b: Vec<String>,
    /// The moved vertices Q'ᵢ.
    pub vertices: Vec<VertexView>,
    /// How each paired edge meets its partner.
    pub pairs: Vec<PairView>,
    /// The vertex coincidences (`Q2=P1`).
    pub coincident: Vec<String>,
    /// Whether every constraint vanishes.
    pub constraints_satisfied: bool,
    /// The constraints that do not.
    pub failing_constraints: Vec<String>,
    /// Whether every paired edge meets its partner inside both segments.
    pub physical: bool,
}

/// A moved vertex.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct VertexView {
    /// `Q1` … `Q4`.
    pub name: String,
    /// Exact coordinates.
    pub exact: Vec<String>,
    /// Decimal coordinates (6 digits, display only).
    pub decimal: Vec<String>,
}

/// How one paired edge meets its partner.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PairView {
    /// `P1P2|Q3Q4`.
    pub pair: String,
    /// The kind of meeting.
    pub meet: &'static str,
    /// The parameter on the P edge, when the lines cross in a point.
    pub lambda: Option<String>,
    /// The parameter on the Q edge.
    pub mu: Option<String>,
}

/// The view of a pose (see [`PoseView`]).
pub fn pose_view<Q: RationalField>(f: &Biquad<Q>, pose: &Pose<Q>, family: MotionKind) -> Result<PoseView> {
    let sys = crate::mechanism::constraints::derive(f.q().clone())?;
    let a = pose.analyse(f, &sys);
    let vertices = pose
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| VertexView {
            name: format!("Q{}", i + 1),
            exact: texts(f, v),
            decimal: v.iter().map(|x| format!("{:.6}", f.to_f64(x))).collect(),
        })
        .collect();
    let pairs = a
        .pairs
        .iter()
        .map(|p| PairView {
            pair: p.pair.name(),
            meet: p.meet.name(),
            lambda: p.params.as_ref().map(|(l, _)| f.text(l)),
            mu: p.params.as_ref().map(|(_, m)| f.text(m)),
        })
        .collect();
    let failing: Vec<String> = a.constraints.iter().filter(|(_, v)| !v.is_empty()).map(|(n, _)| n.clone()).collect();
    Ok(PoseView {
        family,
        field: format!("Q(sqrt({}), sqrt({}))", f.radicands().0, f.radicands().1),
        quaternion: texts(f, &pose.quaternion),
        b: texts(f, &pose.b),
        vertices,
        pairs,
        coincident: a.coincident_names(),
        constraints_satisfied: failing.is_empty(),
        failing_constraints: failing,
        physical: a.physical(),
    })
}

/// The catalog as the front end shows it (`tetrapair poses`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CatalogView {
    /// The distinct poses.
    pub poses: Vec<CatalogPose>,
    /// The rejected candidates.
    pub rejected: Vec<RejectedView>,
}

/// One distinct pose of the catalog.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CatalogPose {
    /// Its name.
    pub name: String,
    /// The class as found (`pose` when a candidate lacks its class's
    /// coincidences).
    pub class: String,
    /// The class it was built as a candidate for.
    pub candidate_for: String,
    /// The pose it was reached from.
    pub origin: String,
    /// The quaternion (unnormalised).
    pub quaternion: Vec<String>,
    /// The translation b.
    pub b: Vec<String>,
    /// The vertex coincidences.
    pub coincident: Vec<String>,
    /// Whether it is physical.
    pub physical: bool,
    /// The other candidates that gave the same pose.
    pub also_reached_as: Vec<String>,
}

/// A rejected candidate.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct RejectedView {
    /// Its name.
    pub name: String,
    /// The class it was a candidate for.
    pub class: String,
    /// Why it was rejected.
    pub reason: String,
}

/// The view of the catalog: the distinct poses with name, class (as
/// found), the class it was built as a candidate for, quaternion, b,
/// coincidences and physicality; then the rejected candidates.
pub fn catalog_view<Q: RationalField>(cat: &super::catalog::Catalog<Q>) -> CatalogView {
    let f = &cat.field;
    let t = |v: &[Elem<Q>]| v.iter().map(|x| f.text(x)).collect::<Vec<_>>();
    let poses = cat
        .distinct()
        .map(|e| {
            let also = cat
                .entries
                .iter()
                .filter(|d| d.duplicate_of.is_some_and(|i| std::ptr::eq(&cat.entries[i], e)))
                .map(|d| d.pose.name.to_string())
                .collect();
            CatalogPose {
                name: e.pose.name.to_string(),
                class: e.singular_class().name().to_string(),
                candidate_for: e.pose.class.name().to_string(),
                origin: e.pose.origin.to_string(),
                quaternion: t(&e.pose.quaternion),
                b: t(&e.pose.b),
                coincident: e.analysis.coincident_names(),
                physical: e.analysis.physical(),
                also_reached_as: also,
            }
        })
        .collect();
    let rejected = cat
        .rejected
        .iter()
        .map(|r| RejectedView {
            name: r.name.to_string(),
            class: r.class.name().to_string(),
            reason: r.reason.to_string(),
        })
        .collect();
    CatalogView { poses, rejected }
}
