//! `tetrapair limit`: the physical angle range of the motion from BP about
//! a given axis a (claim C18, Eq. (5); Section 3). The axis fixes the
//! family (as in [`super::poses::axis`]): on a cube axis type 1, ending at
//! a CP at 90°; in a principal plane type I (type 2 on a face diagonal),
//! ending on the conic 2xy + w(x + y) − w² = 0 of [`super::limit`] in the
//! axis' quadrant — along q = (1, τ·a) with |x| = τ|aᵢ|, |y| = τ|aⱼ|:
//! 2|aᵢaⱼ|τ² + (|aᵢ| + |aⱼ|)τ − 1 = 0, so tan(θ/2) = τ|a| with
//! τ = (√(aᵢ² + aⱼ² + 10|aᵢaⱼ|) − |aᵢ| − |aⱼ|)/(4|aᵢaⱼ|) (Eq. (5)); on a
//! body diagonal type 3, ending at a TF at 60°. Any other axis is an error
//! naming the nearest family.
//!
//! Canonical form: tan(θ/2) as canonical text of K = Q(√m, √n) when it
//! lies there, else an exact expression built from the components' canonical
//! texts; θ in degrees as `f64` (display only). Where K holds the end
//! pose, it is built exactly and its coincidences listed; just inside the
//! end the pose is checked physical and just outside not.

use super::constraints::ConstraintSystem;
use super::limit::quadrant_limit;
use super::poses::axis::{constant, parse_constant};
use super::poses::catalog::{type_3_b, type_i_b};
use super::poses::{BSource, Pose, PoseClass};
use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{BigInteger, Field, RationalField, Ring};
use crate::mechanism::labels::PoseId;
use crate::mechanism::motions::MotionKind;
use serde::Serialize;
use std::cmp::Ordering;

/// Parse three axis components (exact expressions or decimals) into the
/// smallest field K holding their square roots and `sqrt(n)` for each
/// `extra` radicand n.
pub fn parse_axis<Q: RationalField>(q: &Q, axis: &[String; 3], extra: &[u64]) -> Result<(Biquad<Q>, [Elem<Q>; 3])> {
    let what = |i: usize| format!("axis component {}", i + 1);
    let mut rads = extra.to_vec();
    let mut exprs = Vec::new();
    for (i, a) in axis.iter().enumerate() {
        let (e, r) = parse_constant(&what(i), a)?;
        rads.extend(r);
        exprs.push(e);
    }
    let f = Biquad::for_radicands(q.clone(), &rads)?;
    let out: Vec<Elem<Q>> = exprs.iter().enumerate().map(|(i, e)| constant(&f, &what(i), e)).collect::<Result<_>>()?;
    Ok((f, out.try_into().expect("three components")))
}

/// The physical range from BP about one axis (the answer of `tetrapair
/// limit`; the front end renders it as text or JSON). `F` names what
/// moves: the cube's motion family ([`MotionKind`], the default), or for
/// a box the component(s) carrying the motion (the box's answer
/// [`crate::mechanism::boxed::range::BoxRange`] adds what meets at the
/// end).
#[derive(Clone, Debug, Serialize)]
#[serde(bound(serialize = "F: std::fmt::Display"))]
pub struct Range<F = MotionKind> {
    /// The motion family of the axis (serialized as its text: `type 1`,
    /// `type I`, …, or the box component's name).
    #[serde(serialize_with = "serialize_display")]
    pub family: F,
    /// The axis components, canonical text.
    pub axis: Vec<String>,
    /// The largest physical angle (degrees, display only: computed in
    /// `f64` from the exact tan(θ/2) or a cancellation-free form of it).
    pub theta_max_deg: f64,
    /// tan(θ_max/2), exact.
    pub tan_half: String,
    /// What ends the range.
    pub ends_at: RangeEnd,
    /// Whether the end pose was built exactly in K (else the coincidence
    /// comes from the conic's divisibility, [`quadrant_limit`]).
    pub end_pose_exact: bool,
    /// Physical just inside the end (exact, when the end pose is in K).
    pub physical_just_inside: Option<bool>,
    /// Not physical just outside the end (exact, when the end pose is in K).
    pub not_physical_just_outside: Option<bool>,
}

/// Serialize a value by its text (`Display`).
fn serialize_display<T: std::fmt::Display, S: serde::Serializer>(t: &T, s: S) -> std::result::Result<S::Ok, S::Error> {
    s.collect_str(t)
}

/// What kind of pose ends a range (C18 and the pose catalog; the box's
/// range adds the ends a non-cubic box has). Serialised, and printed, as
/// the catalog's names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum EndKind {
    /// Four vertex coincidences: a cube pose (CP).
    #[serde(rename = "CP")]
    Cp,
    /// The cube's type 2 end: a tetrahedron vertex meets a vertex (TV).
    #[serde(rename = "TV")]
    Tv,
    /// Three vertex coincidences: a tetrahedron face (TF).
    #[serde(rename = "TF")]
    Tf,
    /// One or two vertex coincidences that are not the cube's TV.
    #[serde(rename = "vertex coincidence")]
    VertexCoincidence,
    /// A pair of paired edges becomes parallel (a box's end).
    #[serde(rename = "parallel edges")]
    ParallelEdges,
    /// An edge contact leaves its segment at an end point (a box's end).
    #[serde(rename = "edge contact at a segment end")]
    EdgeContact,
    /// No end before the half-turn: the whole range is physical.
    #[serde(rename = "half-turn")]
    HalfTurn,
}

impl EndKind {
    /// The name printed and serialised (`CP`, `vertex coincidence`, …).
    pub fn name(self) -> &'static str {
        match self {
            EndKind::Cp => "CP",
            EndKind::Tv => "TV",
            EndKind::Tf => "TF",
            EndKind::VertexCoincidence => "vertex coincidence",
            EndKind::ParallelEdges => "parallel edges",
            EndKind::EdgeContact => "edge contact at a segment end",
            EndKind::HalfTurn => "half-turn",
        }
    }
}

impl std::fmt::Display for EndKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The pose that ends a range.
#[derive(Clone, Debug, Serialize)]
pub struct RangeEnd {
    /// What kind of pose it is.
    pub kind: EndKind,
    /// The vertex coincidences at the end (`Q2=P1`).
    pub coincident: Vec<String>,
}

impl Range {
    #[allow(clippy::too_many_arguments)]
    fn new(
        family: MotionKind,
        axis: Vec<String>,
        theta_max_deg: f64,
        tan_half: String,
        kind: EndKind,
        coincident: Vec<String>,
        end_pose_exact: bool,
        inside_outside: Option<(bool, bool)>,
    ) -> Self {
        Range {
            family,
            axis,
            theta_max_deg,
            tan_half,
            ends_at: RangeEnd { kind, coincident },
            end_pose_exact,
            physical_just_inside: inside_outside.map(|x| x.0),
            not_physical_just_outside: inside_outside.map(|x| x.1),
        }
    }
}

/// The integer `z` as a `u64`, if it is one (a nonnegative integer below
/// 2^64).
pub(crate) fn to_u64<Q: RationalField>(q: &Q, z: &Q::Elem) -> Option<u64> {
    let n = q.to_int(z)?;
    if n.is_negative() || n.bits() > 64 {
        return None;
    }
    let (hi, lo) = (n.shr(32), n.mod_u64(1 << 32));
    Some((u64::try_from(hi.to_i64()?).ok()? << 32) | lo)
}

/// The integer n·d for a positive rational n/d (√(n/d) = √(nd)/d).
fn radicand_of<Q: RationalField>(q: &Q, r: Q::Elem) -> Option<u64> {
    let (num, den) = q.numer_denom(&r);
    to_u64(q, &q.mul(&num, &den))
}

/// The exact rational value of a finite `f64` (m·2^e), `None` for NaN and
/// infinities.
fn from_f64<Q: RationalField>(q: &Q, x: f64) -> Option<Q::Elem> {
    if !x.is_finite() {
        return None;
    }
    if x == 0.0 {
        return Some(q.zero());
    }
    let bits = x.to_bits();
    let sign = if bits >> 63 == 1 { -1 } else { 1 };
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = (bits & ((1 << 52) - 1)) as i64;
    // Normal: (2^52 + frac)·2^(exp − 1075); subnormal: frac·2^(−1074).
    let (m, e) = if exp == 0 { (frac, -1074) } else { (frac | (1 << 52), exp - 1075) };
    let two = q.pow(&q.from_i64(2), e.unsigned_abs());
    let m = q.from_i64(sign * m);
    if e >= 0 {
        Some(q.mul(&m, &two))
    } else {
        q.div(&m, &two).ok()
    }
}

fn abs<Q: RationalField>(f: &Biquad<Q>, x: &Elem<Q>) -> Elem<Q> {
    if f.sign(x) == Ordering::Less {
        f.k().neg(x)
    } else {
        x.clone()
    }
}

/// The nearest-family error for an axis off every family (message from
/// the rational approximations of its components).
fn off_family<Q: RationalField>(f: &Biquad<Q>, a: &[Elem<Q>; 3]) -> Error {
    let q = f.q();
    let approx: [Q::Elem; 3] = std::array::from_fn(|i| {
        let x = f.to_f64(&a[i]);
        from_f64(q, (x * 1e9).round() / 1e9).unwrap_or_else(|| q.zero())
    });
    match super::poses::axis::family_of_in(q, &approx) {
        Err(e) => e,
        Ok(_) => Error::Unsupported { what: "the axis is in no principal plane and on no body diagonal".into() },
    }
}

/// Whether the pose (q, b) at a parameter is physical (and satisfies the constraints).
fn physical_at<Q: RationalField>(
    f: &Biquad<Q>,
    sys: &ConstraintSystem<Q>,
    q: [Elem<Q>; 4],
    b: [Elem<Q>; 3],
) -> Result<bool> {
    let p = Pose::new(
        f,
        PoseId::other("probe"),
        PoseClass::General,
        crate::mechanism::labels::Origin::Bp,
        q,
        b,
        BSource::ClosedForm,
    )?;
    let a = p.analyse(f, sys);
    Ok(a.satisfied(|v| v.is_empty()) && a.physical())
}

/// The physical range about `axis` (three expressions). Errors: a parse
/// error, the zero axis, or an axis on no admissible family (naming the
/// nearest).
pub fn range<Q: RationalField>(sys: &ConstraintSystem<Q>, axis: &[String; 3]) -> Result<Range> {
    let q0 = sys.ring.coeff();
    let (f0, a0) = parse_axis(q0, axis, &[])?;
    // A rational axis as the primitive integer vector of its direction (the
    // range depends on the direction only): `0, 0, 10^30` is printed, and
    // computed, as `(0, 0, 1)`.
    let rational: Option<Vec<Q::Elem>> = a0.iter().map(|x| f0.as_rational(x)).collect();
    if let Some(r) = rational {
        let r: [Q::Elem; 3] = r.try_into().expect("three components");
        let p = super::boxed::range::primitive_axis(q0, &r);
        if p != r {
            let texts: [String; 3] = std::array::from_fn(|i| q0.fmt_elem(&p[i]));
            return range(sys, &texts);
        }
    }
    // |a|² and the discriminant of Eq. (5) in the axis' plane: when both
    // are rational, choose K to hold their square roots too.
    let k0 = f0.k();
    let sq = |x: &Elem<Q>| k0.mul(x, x);
    let n2 = k0.add(&k0.add(&sq(&a0[0]), &sq(&a0[1])), &sq(&a0[2]));
    let prod = (0..3).filter(|&i| !k0.is_zero(&a0[i])).fold(k0.one(), |acc, i| k0.mul(&acc, &abs(&f0, &a0[i])));
    let sum = (0..3).fold(k0.zero(), |acc, i| k0.add(&acc, &abs(&f0, &a0[i])));
    let disc = k0.add(&sq(&sum), &k0.mul(&f0.int(8), &prod));
    let extra: Vec<u64> = [n2, disc].iter().filter_map(|x| radicand_of(q0, k0.as_rational(x)?)).collect();
    let (f, a) = parse_axis(q0, axis, &extra).unwrap_or((f0, a0));
    let k = f.k().clone();
    let nz: Vec<usize> = (0..3).filter(|&i| !k.is_zero(&a[i])).collect();
    let abs_a: Vec<Elem<Q>> = a.iter().map(|x| abs(&f, x)).collect();
    let texts: Vec<String> = a.iter().map(|x| f.text(x)).collect();
    let n2 = (0..3).fold(k.zero(), |acc, i| k.add(&acc, &k.mul(&a[i], &a[i])));
    let quat = |tau: &Elem<Q>| -> [Elem<Q>; 4] { [k.one(), k.mul(tau, &a[0]), k.mul(tau, &a[1]), k.mul(tau, &a[2])] };
    let norm = k.as_rational(&n2).and_then(|r| {
        let (num, den) = q0.numer_denom(&r);
        let nd = to_u64(q0, &q0.mul(&num, &den))?;
        Some(k.mul(&f.sqrt_int(nd)?, &k.inv(&k.from_base(den)).ok()?))
    });
    match nz.len() {
        0 => Err(Error::Unsupported { what: "the zero axis has no direction".into() }),
        1 => {
            // Type 1 ends at the CP, q = (1, ±e_c) (90 deg), b = 0 (claim C13).
            let c = nz[0];
            let mut q = [k.one(), k.zero(), k.zero(), k.zero()];
            q[c + 1] = if f.sign(&a[c]) == Ordering::Less { f.int(-1) } else { f.int(1) };
            let zero: [Elem<Q>; 3] = std::array::from_fn(|_| k.zero());
            let end = Pose::new(
                &f,
                PoseId::other("end"),
                PoseClass::General,
                crate::mechanism::labels::Origin::Bp,
                q.clone(),
                zero.clone(),
                BSource::ClosedForm,
            )?;
            let coincident = end.analyse(&f, sys).coincident_names();
            let scaled = |s: (i64, i64)| {
                let mut p = q.clone();
                p[c + 1] = k.mul(&p[c + 1], &f.ratio(s.0, s.1));
                p
            };
            let inside = physical_at(&f, sys, scaled((9, 10)), zero.clone())?;
            let outside = physical_at(&f, sys, scaled((11, 10)), zero)?;
            // tan(θ/2) = |q_c|/w at the CP.
            let t = abs(&f, &q[c + 1]);
            Ok(Range::new(
                MotionKind::Type1,
                texts,
                2.0 * f.to_f64(&t).atan().to_degrees(),
                f.text(&t),
                EndKind::Cp,
                coincident,
                true,
                Some((inside, !outside)),
            ))
        }
        2 => {
            let (i, j) = (nz[0], nz[1]);
            let (plane, ii, jj) = match (i, j) {
                (0, 1) => (crate::mechanism::labels::Plane::Xy, 0, 1),
                (1, 2) => (crate::mechanism::labels::Plane::Yz, 1, 2),
                _ => (crate::mechanism::labels::Plane::Zx, 2, 0),
            };
            let is_type2 = abs_a[ii] == abs_a[jj];
            let (p, s) = (k.mul(&abs_a[ii], &abs_a[jj]), k.add(&abs_a[ii], &abs_a[jj]));
            let disc = k.add(&k.mul(&s, &s), &k.mul(&f.int(8), &p));
            let signs = (
                if f.sign(&a[ii]) == Ordering::Less { -1 } else { 1 },
                if f.sign(&a[jj]) == Ordering::Less { -1 } else { 1 },
            );
            let lim = quadrant_limit(sys, plane, signs)?;
            let conic_coincidence: Vec<String> = lim.coincidence.iter().map(|(q, p)| format!("Q{q}=P{p}")).collect();
            let root = k.as_rational(&disc).and_then(|d| {
                let (num, den) = q0.numer_denom(&d);
                let nd = to_u64(q0, &q0.mul(&num, &den))?;
                let r = f.sqrt_int(nd)?;
                k.div(&r, &k.from_base(den)).ok()
            });
            let family = if is_type2 { MotionKind::Type2 } else { MotionKind::TypeI };
            let kind = if is_type2 { EndKind::Tv } else { EndKind::VertexCoincidence };
            // θ for display, free of cancellation: τ = (√disc − s)/(4p) =
            // 2/(√disc + s), and tan(θ/2) = τ|a| is invariant under scaling
            // the axis, so divide by its largest component first (exactly).
            let m = if f.sign(&k.sub(&abs_a[ii], &abs_a[jj])) == Ordering::Less { &abs_a[jj] } else { &abs_a[ii] };
            let fl = |x: &Elem<Q>, pow: i64| -> Result<f64> {
                let mut d = k.one();
                for _ in 0..pow {
                    d = k.mul(&d, m);
                }
                Ok(f.to_f64(&k.div(x, &d)?))
            };
            let tan_f = 2.0 * fl(&n2, 2)?.sqrt() / (fl(&disc, 2)?.sqrt() + fl(&s, 1)?);
            let theta = 2.0 * tan_f.atan().to_degrees();
            match (root, norm) {
                (Some(r), Some(nrm)) => {
                    let tau = k.div(&k.sub(&r, &s), &k.mul(&f.int(4), &p))?;
                    let tan_half = f.text(&k.mul(&tau, &nrm));
                    let q = quat(&tau);
                    let b = type_i_b(&f, &q)?;
                    let end = Pose::new(
                        &f,
                        PoseId::other("end"),
                        PoseClass::General,
                        crate::mechanism::labels::Origin::Bp,
                        q,
                        b,
                        BSource::ClosedForm,
                    )?;
                    let coincident = end.analyse(&f, sys).coincident_names();
                    let at = |num: i64, den: i64| -> Result<bool> {
                        let t = k.mul(&tau, &f.ratio(num, den));
                        let q = quat(&t);
                        let b = type_i_b(&f, &q)?;
                        physical_at(&f, sys, q, b)
                    };
                    let io = (at(99, 100)?, !at(101, 100)?);
                    Ok(Range::new(family, texts, theta, tan_half, kind, coincident, true, Some(io)))
                }
                _ => {
                    let t = |x: &Elem<Q>| format!("({})", f.text(x));
                    let tan_half = format!("sqrt{}*(sqrt{} - {})/(4*{})", t(&n2), t(&disc), t(&s), t(&p));
                    Ok(Range::new(family, texts, theta, tan_half, kind, conic_coincidence, false, None))
                }
            }
        }
        _ if abs_a[0] == abs_a[1] && abs_a[1] == abs_a[2] => {
            let e: [i64; 3] = std::array::from_fn(|i| if f.sign(&a[i]) == Ordering::Less { -1 } else { 1 });
            let three = f.sqrt_int(3).ok_or(Error::Unsupported { what: "sqrt(3) outside the field".into() });
            let f3 = if three.is_ok() { f.clone() } else { Biquad::standard(q0.clone())? };
            let k3 = f3.k().clone();
            let q_at =
                |s: &Elem<Q>| [k3.one(), k3.mul(s, &f3.int(e[0])), k3.mul(s, &f3.int(e[1])), k3.mul(s, &f3.int(e[2]))];
            let third = f3.ratio(1, 3);
            let end = Pose::new(
                &f3,
                PoseId::other("end"),
                PoseClass::General,
                crate::mechanism::labels::Origin::Bp,
                q_at(&third),
                type_3_b(&f3, e, &third)?,
                BSource::ClosedForm,
            )?;
            let coincident = end.analyse(&f3, sys).coincident_names();
            let at = |num: i64, den: i64| -> Result<bool> {
                let s = f3.ratio(num, den);
                physical_at(&f3, sys, q_at(&s), type_3_b(&f3, e, &s)?)
            };
            let io = (at(99, 300)?, !at(101, 300)?);
            // tan(θ/2) = √3·s at s = 1/3.
            let t = k3.mul(&f3.sqrt_int(3).expect("sqrt(3) in Q(sqrt(2), sqrt(3))"), &third);
            Ok(Range::new(
                MotionKind::Type3,
                texts,
                2.0 * f3.to_f64(&t).atan().to_degrees(),
                f3.text(&t),
                EndKind::Tf,
                coincident,
                true,
                Some(io),
            ))
        }
        _ => Err(off_family(&f, &a)),
    }
}
