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
use super::field::{Biquad, Elem};
use super::{BSource, Pose, PoseClass};
use crate::error::{Error, Result};
use crate::field::{Field, QMal, RationalField, Ring};
use crate::poly::{parse_with, Order, PolyRing};
use serde_json::{json, Value};
use std::cmp::Ordering;

/// The angle of a pose request.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AngleInput {
    /// Degrees; exact for 0, ±30, ±45, ±60, ±90, ±120, ±135, ±150, ±180.
    Degrees(String),
    /// tan(θ/2) as an expression (rationals, + − * / ^, sqrt(n)).
    TanHalf(String),
}

/// The admissible motion family of an axis.
pub fn family_of(a: &[malachite_q::Rational; 3]) -> Result<&'static str> {
    use malachite_q::Rational;
    let zero = Rational::from(0);
    let abs: Vec<Rational> = a.iter().map(|x| if *x < zero { -x.clone() } else { x.clone() }).collect();
    let nz: Vec<&Rational> = abs.iter().filter(|x| **x != zero).collect();
    match nz.len() {
        0 => Err(Error::Unsupported { what: "the zero axis has no direction".into() }),
        1 => Ok("type 1"),
        2 if nz[0] == nz[1] => Ok("type 2"),
        2 => Ok("type I"),
        _ if nz[0] == nz[1] && nz[1] == nz[2] => Ok("type 3"),
        _ => {
            // Name the nearest admissible family (by angle; f64 for the message only).
            let v: Vec<f64> = a.iter().map(|x| f64::try_from(x).unwrap_or(0.0)).collect();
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

/// The integers n of every `sqrt(n)` in `text` (for choosing the field).
fn radicands(text: &str) -> Result<Vec<u64>> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("sqrt(") {
        let after = &rest[i + 5..];
        let close = after.find(')').ok_or(Error::Parse { at: i + 6, expected: "`)` closing sqrt(".into() })?;
        let n: u64 = after[..close]
            .trim()
            .parse()
            .map_err(|_| Error::Parse { at: i + 6, expected: "a positive integer inside sqrt(...)".into() })?;
        out.push(n);
        rest = &after[close..];
    }
    Ok(out)
}

/// Parse a constant expression of K.
fn constant(f: &Biquad<QMal>, what: &str, text: &str) -> Result<Elem<QMal>> {
    let ring = PolyRing::new(f.k().clone(), &[], Order::Grevlex)?;
    let hook = |name: &str, arg: Option<&str>| -> Option<Result<Elem<QMal>>> {
        if name != "sqrt" {
            return None;
        }
        let n: u64 = arg?.trim().parse().ok()?;
        Some(f.sqrt_int(n).ok_or(Error::Unsupported { what: format!("sqrt({n}) outside the field") }))
    };
    let p = parse_with(&ring, text, &hook).map_err(|e| Error::Entry { entry: what.into(), error: Box::new(e) })?;
    ring.eval(&p, &[])
}

/// tan(θ/2) for an exact angle in degrees; `None` for 180° (w = 0).
fn tan_half_degrees(f: &Biquad<QMal>, deg: &str) -> Result<Option<Elem<QMal>>> {
    let d: i64 = deg.trim().parse().map_err(|_| Error::Entry {
        entry: "--angle".into(),
        error: Box::new(Error::Parse { at: 1, expected: "an integer number of degrees".into() }),
    })?;
    let k = f.k();
    let s2 = f.sqrt_int(2);
    let s3 = f.sqrt_int(3);
    let unsupported = || {
        Error::Unsupported {
        what: format!("{d} deg has no exact tangent here; exact angles are 0, 30, 45, 60, 90, 120, 135, 150, 180 (and negatives); use --tan-half"),
    }
    };
    let need = |e: Option<Elem<QMal>>| e.ok_or_else(unsupported);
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

/// The exact pose for `axis` (three expressions) and `angle`.
pub fn pose_for(axis: &[String; 3], angle: &AngleInput) -> Result<(Biquad<QMal>, Pose<QMal>, &'static str)> {
    let q = QMal;
    // The axis must be rational (it fixes the family); its norm may be irrational.
    let mut rads = Vec::new();
    for a in axis {
        if !radicands(a)?.is_empty() {
            return Err(Error::Unsupported { what: "axis components must be rational".into() });
        }
    }
    let plain = Biquad::standard(q)?;
    let ax: Vec<Elem<QMal>> = axis
        .iter()
        .enumerate()
        .map(|(i, a)| constant(&plain, &format!("axis component {}", i + 1), a))
        .collect::<Result<_>>()?;
    let axr: [malachite_q::Rational; 3] = std::array::from_fn(|i| plain.k().as_rational(&ax[i]).expect("rational"));
    let family = family_of(&axr)?;
    let n2 = &axr[0] * &axr[0] + &axr[1] * &axr[1] + &axr[2] * &axr[2];
    let (num, den) = (QMal.numer_denom(&n2).0, QMal.numer_denom(&n2).1);
    let nd = u64::try_from(&(num * &den).into_numerator())
        .map_err(|_| Error::Unsupported { what: "axis too large".into() })?;
    rads.push(nd);
    if let AngleInput::TanHalf(t) = angle {
        rads.extend(radicands(t)?);
    } else {
        rads.extend([2, 3]);
    }
    let f = Biquad::for_radicands(q, &rads)?;
    let k = f.k().clone();
    let a: [Elem<QMal>; 3] = std::array::from_fn(|i| k.from_base(axr[i].clone()));
    let den_e = k.from_base(QMal.numer_denom(&n2).1);
    let norm = k.mul(&f.sqrt_int(nd).expect("field chosen for it"), &k.inv(&den_e)?);
    let tau = match angle {
        AngleInput::Degrees(d) => tan_half_degrees(&f, d)?,
        AngleInput::TanHalf(t) => Some(constant(&f, "--tan-half", t)?),
    };
    let quaternion = match &tau {
        Some(t) => [norm.clone(), k.mul(t, &a[0]), k.mul(t, &a[1]), k.mul(t, &a[2])],
        None => [k.zero(), a[0].clone(), a[1].clone(), a[2].clone()],
    };
    let b = match family {
        "type 3" => {
            let e: [i64; 3] = std::array::from_fn(|i| if f.sign(&a[i]) == Ordering::Less { -1 } else { 1 });
            match &tau {
                // s = τ/√3 (q ∝ (1, (τ/√3)·e)).
                Some(t) => type_3_b(&f, e, &k.div(t, &f.sqrt_int(3).expect("norm of a body diagonal"))?)
                    .map_err(pole(family))?,
                // θ = π: the limit s → ∞ of 4s²/(3s² − 1) is 4/3.
                None => [e[1] * e[2], e[2] * e[0], e[0] * e[1]].map(|c| f.ratio(4 * c, 3)),
            }
        }
        _ if tau.is_none() && family == "type 1" => std::array::from_fn(|_| k.zero()),
        _ => type_i_b(&f, &quaternion).map_err(pole(family))?,
    };
    let pose = Pose::new(
        &f,
        "pose",
        PoseClass::General,
        crate::mechanism::labels::Origin::Bp,
        quaternion,
        b,
        BSource::ClosedForm,
    )?;
    Ok((f, pose, family))
}

/// Report a division by zero in a closed-form translation as its pole.
fn pole(family: &'static str) -> impl Fn(Error) -> Error {
    move |e| match e {
        Error::DivisionByZero => Error::Unsupported {
            what: format!(
                "the {family} closed-form translation has a pole at this angle (no pose of the family there)"
            ),
        },
        e => e,
    }
}

fn texts(f: &Biquad<QMal>, v: &[Elem<QMal>]) -> Vec<String> {
    v.iter().map(|x| f.text(x)).collect()
}

/// The JSON report of a pose.
pub fn pose_json(f: &Biquad<QMal>, pose: &Pose<QMal>, family: &str) -> Result<Value> {
    let sys = crate::mechanism::constraints::derive(QMal)?;
    let a = pose.analyse(f, &sys);
    let vertices: Vec<Value> = pose
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| {
            json!({
                "name": format!("Q{}", i + 1),
                "exact": texts(f, v),
                "decimal": v.iter().map(|x| format!("{:.6}", f.to_f64(x))).collect::<Vec<_>>(),
            })
        })
        .collect();
    let pairs: Vec<Value> = a
        .pairs
        .iter()
        .map(|p| {
            json!({
                "pair": p.pair.name(),
                "meet": p.meet.name(),
                "lambda": p.params.as_ref().map(|(l, _)| f.text(l)),
                "mu": p.params.as_ref().map(|(_, m)| f.text(m)),
            })
        })
        .collect();
    let failing: Vec<String> = a.constraints.iter().filter(|(_, v)| !v.is_empty()).map(|(n, _)| n.clone()).collect();
    Ok(json!({
        "family": family,
        "field": format!("Q(sqrt({}), sqrt({}))", f.radicands().0, f.radicands().1),
        "quaternion": texts(f, &pose.quaternion),
        "b": texts(f, &pose.b),
        "vertices": vertices,
        "pairs": pairs,
        "coincident": a.coincident_names(),
        "constraints_satisfied": failing.is_empty(),
        "failing_constraints": failing,
        "physical": a.physical(),
    }))
}

/// The JSON catalog: the distinct poses with name, class (as found:
/// `pose` when a candidate lacks its class's coincidences), the class it
/// was built as a candidate for, quaternion, b, coincidences and
/// physicality; then the rejected candidates.
pub fn catalog_json<Q: RationalField>(cat: &super::catalog::Catalog<Q>) -> Value {
    let f = &cat.field;
    let t = |v: &[Elem<Q>]| v.iter().map(|x| f.text(x)).collect::<Vec<_>>();
    let poses: Vec<Value> = cat
        .distinct()
        .map(|e| {
            let also: Vec<&str> = cat
                .entries
                .iter()
                .enumerate()
                .filter(|(_, d)| d.duplicate_of.is_some_and(|i| std::ptr::eq(&cat.entries[i], e)))
                .map(|(_, d)| d.pose.name.as_str())
                .collect();
            json!({
                "name": e.pose.name,
                "class": e.singular_class().name(),
                "candidate_for": e.pose.class.name(),
                "origin": e.pose.origin,
                "quaternion": t(&e.pose.quaternion),
                "b": t(&e.pose.b),
                "coincident": e.analysis.coincident_names(),
                "physical": e.analysis.physical(),
                "also_reached_as": also,
            })
        })
        .collect();
    let rejected: Vec<Value> =
        cat.rejected.iter().map(|r| json!({"name": r.name, "class": r.class.name(), "reason": r.reason})).collect();
    json!({ "poses": poses, "rejected": rejected })
}
