//! Motion frames (after Figs. 9–12 of the paper): the wireframes of P
//! (fixed) and Q (moved) projected along one fixed oblique view, at several
//! angles of a type 1, a type 2, a type 3 and a type I motion.
//!
//! The poses come from the exact closed forms of
//! [`crate::mechanism::motions`]: the moved vertices Q'i = Vi/den are
//! evaluated exactly over Q at rational parameter values (tan(θ/2) up to the
//! factor of the family) and only then converted to f64 for the projection
//! (nalgebra), which is numeric. Each motion also gets an animated SVG
//! (SMIL `<animate>` on the points of Q's faces), deterministic.

use super::{points, Doc, Figure};
use crate::error::{Error, Result};
use crate::field::{Field, QMal, RationalField, Ring};
use crate::mechanism::constraints::{derive, ConstraintSystem};
use crate::mechanism::frames::{edges, vertex, Frame};
use crate::mechanism::labels::{Axis, Plane};
use crate::mechanism::motions::{type_1, type_2, type_3, type_i, Motion};
use nalgebra::{Rotation3, Vector3};

/// One sampled motion: a label, the parameter points (exact rationals as
/// (numerator, denominator) pairs) and the angle θ of each (numeric).
struct Sampled {
    file: &'static str,
    title: String,
    /// Q's four vertices per pose, numeric.
    poses: Vec<[[f64; 3]; 4]>,
    /// θ in degrees per pose, numeric.
    angles: Vec<f64>,
    /// The exact parameter values per pose, as text.
    params: Vec<String>,
}

/// Evaluate the moved vertices of `m` exactly at `point`, then convert.
fn pose(m: &Motion<QMal>, point: &[<QMal as Ring>::Elem]) -> Result<[[f64; 3]; 4]> {
    let (pts, den) = m.moved();
    let r = &m.ring;
    let d = r.eval(&den, point)?;
    let mut out = [[0.0; 3]; 4];
    for (i, p) in pts.iter().enumerate() {
        for c in 0..3 {
            let v = QMal.div(&r.eval(&p[c], point)?, &d)?;
            out[i][c] = QMal.to_f64(&v);
        }
    }
    Ok(out)
}

fn ratio(n: i64, d: i64) -> Result<<QMal as Ring>::Elem> {
    QMal.from_ratio(n, d)
}

fn sample(
    m: &Motion<QMal>,
    file: &'static str,
    title: String,
    steps: &[(i64, i64)],
    point: impl Fn(<QMal as Ring>::Elem) -> Result<Vec<<QMal as Ring>::Elem>>,
    angle: impl Fn(f64) -> f64,
) -> Result<Sampled> {
    let mut s = Sampled { file, title, poses: Vec::new(), angles: Vec::new(), params: Vec::new() };
    for &(n, d) in steps {
        let p = ratio(n, d)?;
        let f = QMal.to_f64(&p);
        let pt = point(p.clone())?;
        s.poses.push(pose(m, &pt)?);
        s.angles.push(angle(f).to_degrees());
        s.params.push(QMal.fmt_elem(&p));
    }
    Ok(s)
}

fn motions(sys: &ConstraintSystem<QMal>, steps: usize) -> Result<Vec<Sampled>> {
    // Parameter ramps ending at (or just before) each singular endpoint:
    // type 1 CP at t = 1; type 2 TV at t = (√3 − 1)/2 ≈ 0.366; type 3 TF at
    // s = 1/3; type I along (x, y) = (2k, k) up to k = 1/5.
    let ramp = |end_n: i64, end_d: i64| -> Vec<(i64, i64)> {
        let k = steps as i64;
        (0..=k).map(|i| (i * end_n, k * end_d)).collect()
    };
    let one = QMal.one();
    let (m1, _) = type_1(sys, Axis::Z)?;
    let (m2, _) = type_2(sys, Plane::Xy, 1)?;
    let (m3, _) = type_3(sys, [1, 1, 1])?;
    let (mi, _) = type_i(sys, Plane::Xy)?;
    Ok(vec![
        sample(
            &m1,
            "frames-type1.svg",
            "type 1 about z: q = (1, 0, 0, t), tan(θ/2) = t, t = 0 … 1 (CP)".into(),
            &ramp(1, 1),
            |t| Ok(vec![one.clone(), t]),
            |t| 2.0 * t.atan(),
        )?,
        sample(
            &m2,
            "frames-type2.svg",
            "type 2 about (1, 1, 0): q = (1, t, t, 0), tan(θ/2) = √2·t, t = 0 … 9/25 (near TV)".into(),
            &ramp(9, 25),
            |t| Ok(vec![one.clone(), t]),
            |t| 2.0 * (2.0f64.sqrt() * t).atan(),
        )?,
        sample(
            &m3,
            "frames-type3.svg",
            "type 3 about (1, 1, 1): q = (1, s, s, s), tan(θ/2) = √3·s, s = 0 … 1/3 (TF)".into(),
            &ramp(1, 3),
            |s| Ok(vec![s]),
            |s| 2.0 * (3.0f64.sqrt() * s).atan(),
        )?,
        sample(
            &mi,
            "frames-typeI.svg",
            "type I in the xy plane: q = (1, 2k, k, 0), tan(θ/2) = √5·k, k = 0 … 1/5".into(),
            &ramp(1, 5),
            |k| Ok(vec![one.clone(), QMal.add(&k, &k), k]),
            |k| 2.0 * (5.0f64.sqrt() * k).atan(),
        )?,
    ])
}

/// The fixed oblique view: a rotation about z then about x (numeric).
fn project(p: [f64; 3]) -> (f64, f64) {
    let r =
        Rotation3::from_axis_angle(&Vector3::x_axis(), -1.05) * Rotation3::from_axis_angle(&Vector3::z_axis(), -0.6);
    let v = r * Vector3::new(p[0], p[1], p[2]);
    (v.x, -v.y)
}

const CELL: f64 = 190.0;
const SCALE: f64 = 36.0;

fn p_frame() -> [[f64; 3]; 4] {
    std::array::from_fn(|i| vertex(Frame::P, i + 1).map(|c| c as f64))
}

fn to_screen(p: [f64; 3], origin: (f64, f64)) -> (f64, f64) {
    let (u, v) = project(p);
    (origin.0 + SCALE * u, origin.1 + SCALE * v)
}

fn wire(d: &mut Doc, frame: &[[f64; 3]; 4], origin: (f64, f64), style: &str) {
    for (a, b) in edges() {
        d.line(to_screen(frame[a - 1], origin), to_screen(frame[b - 1], origin), style);
    }
}

const P_STYLE: &str = "stroke=\"#777777\" stroke-width=\"1.5\"";
const Q_STYLE: &str = "stroke=\"#c0392b\" stroke-width=\"2\"";

/// The four faces of Q as triangles (vertex indices).
const FACES: [[usize; 3]; 4] = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];

fn face_points(q: &[[f64; 3]; 4], f: [usize; 3], origin: (f64, f64)) -> String {
    points(&f.map(|i| to_screen(q[i], origin)))
}

/// The still frames of all four motions in one figure, and one animated
/// figure per motion.
pub fn frame_figures() -> Result<Vec<Figure>> {
    let sys = derive(QMal)?;
    let still = motions(&sys, 4)?;
    let mut d = Doc::new(5.0 * CELL + 20.0, 4.0 * (CELL + 40.0) + 20.0);
    for (row, s) in still.iter().enumerate() {
        let y0 = 20.0 + row as f64 * (CELL + 40.0);
        d.text((10.0, y0 + 4.0), &s.title, "font-weight=\"bold\"");
        for (col, q) in s.poses.iter().enumerate() {
            let origin = (10.0 + CELL * (col as f64 + 0.5), y0 + 20.0 + CELL / 2.0);
            wire(&mut d, &p_frame(), origin, P_STYLE);
            wire(&mut d, q, origin, Q_STYLE);
            let label = format!("{} = {}, θ ≈ {}°", param_name(s.file), s.params[col], deg(s.angles[col]));
            d.text((origin.0, origin.1 + CELL / 2.0 + 6.0), &label, "text-anchor=\"middle\" font-size=\"11\"");
        }
    }
    let mut figs = vec![Figure {
        name: "frames.svg".into(),
        caption: "Motion frames (after Figs. 9–12): P (grey, fixed) and Q (red, moved) at five parameter values of a \
                  type 1, type 2, type 3 and type I motion. Poses evaluated exactly from the closed forms at rational \
                  parameters; the projection and the angles θ are numeric."
            .into(),
        svg: d.finish("Motion frames of types 1, 2, 3 and I"),
    }];
    for s in motions(&sys, 16)? {
        figs.push(animated(&s)?);
    }
    Ok(figs)
}

fn param_name(file: &str) -> &'static str {
    match file {
        "frames-type3.svg" => "s",
        "frames-typeI.svg" => "k",
        _ => "t",
    }
}

fn deg(x: f64) -> String {
    format!("{x:.1}")
}

/// One motion as an animated SVG: P fixed, Q's faces animated through the
/// poses and back (SMIL, 6 s, repeating).
fn animated(s: &Sampled) -> Result<Figure> {
    let first = s.poses.first().ok_or_else(|| Error::Dimension {
        op: "animated figure",
        expected: "one pose".into(),
        got: "none".into(),
    })?;
    let mut d = Doc::new(2.0 * CELL, CELL + 60.0);
    let origin = (CELL, CELL / 2.0 + 30.0);
    d.text((10.0, 18.0), &s.title, "font-size=\"11\" font-weight=\"bold\"");
    wire(&mut d, &p_frame(), origin, P_STYLE);
    let cycle: Vec<&[[f64; 3]; 4]> = s.poses.iter().chain(s.poses.iter().rev().skip(1)).collect();
    for f in FACES {
        let values: Vec<String> = cycle.iter().map(|q| face_points(q, f, origin)).collect();
        d.raw(&format!(
            "<polygon points=\"{}\" fill=\"#c0392b\" fill-opacity=\"0.08\" {Q_STYLE} stroke-linejoin=\"round\">\
             <animate attributeName=\"points\" dur=\"6s\" repeatCount=\"indefinite\" values=\"{}\"/></polygon>",
            face_points(first, f, origin),
            values.join(";")
        ));
    }
    let last = s.angles.last().copied().unwrap_or(0.0);
    d.text(
        (10.0, CELL + 52.0),
        &format!(
            "{} from 0 to {} (θ from 0° to ≈ {}°) and back",
            param_name(s.file),
            s.params.last().map_or("0", |p| p),
            deg(last)
        ),
        "font-size=\"11\"",
    );
    Ok(Figure {
        name: format!("anim-{}", s.file.trim_start_matches("frames-")),
        caption: format!(
            "Animated ({}): Q (red) moving against P (grey); poses exact at rational parameters, projection numeric.",
            s.title
        ),
        svg: d.finish(&format!("Animation: {}", s.title)),
    })
}
