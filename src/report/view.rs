//! The data of the interactive 3D view in report.html (issue #14): every
//! motion of the paper sampled along its exact closed form, and every
//! distinct pose of the catalog, as JSON the page only draws.
//!
//! Each motion runs from its origin (BP, or a CBP) to the end of its range
//! — type I in each principal plane along q = (1, 2k, k) (in the plane's
//! coordinates) up to the Eq. (5) conic 2|x||y| + w(|x| + |y|) − w² = 0,
//! here 4k² + 3k − 1 = 0, k = 1/4; type 1 to CP; type 2 to TV; type 3 to
//! TF; type 1 from a CBP back to its CP; type 2 from a translated CBP to
//! the tan θ = √2 pose. A motion is sampled at [`SAMPLES`] + 1 parameter
//! values, equally spaced from the start to the exact end; at each the
//! moved vertices, the coincidences Q'i = Pj and the meeting points of the
//! six paired edges are computed exactly in K = Q(√2, √3) and only then
//! rounded for display; a sample whose vertices equal a pose of the
//! catalog (or a translated CBP) exactly carries that pose's name.
//!
//! Canonical form: motions and poses in a fixed order, coordinates rounded
//! to 1e-4, keys in declaration order: the JSON is deterministic.

use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{QMal, Ring};
use crate::mechanism::constraints::{derive, ConstraintSystem};
use crate::mechanism::frames::{vertex, Frame};
use crate::mechanism::labels::{Axis, Plane};
use crate::mechanism::motions::{type_i, Motion};
use crate::mechanism::poses::catalog::{cube_catalog, tv_scale, Catalog};
use crate::mechanism::poses::geometry::{analyse, Point};
use crate::mechanism::topology::{eval, graph, node_name, Extra};
use serde::Serialize;

/// Samples per motion (plus the exact end).
pub const SAMPLES: usize = 60;

/// A pose as drawn: Q's vertices, the coincidences, the meeting points.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Drawn {
    /// The moved vertices Q'1..Q'm (display, rounded to 1e-4; m = 4 for
    /// the cube and the box).
    pub q: Vec<[f64; 3]>,
    /// The coincidences Q'i = Pj as [i, j] (exact).
    pub coincident: Vec<[usize; 2]>,
    /// The meeting points of the paired edges whose lines meet in one
    /// point (display).
    pub meets: Vec<[f64; 3]>,
    /// The pose's name, where the vertices equal a named pose exactly.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Lines to draw with the pose (display): a single rotation's lines
    /// of translations, each as two points.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub lines: Vec<[[f64; 3]; 2]>,
}

/// One sample of a motion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// The parameter value, exact text (`1/4`, `(√3 − 1)/2`).
    pub p: String,
    /// The rotation angle θ in degrees (display).
    pub theta: f64,
    /// The pose.
    #[serde(flatten)]
    pub pose: Drawn,
}

/// One motion with its samples.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewMotion {
    /// A short id (`typeI-xy`, `type1-z`, …).
    pub id: String,
    /// What it is: `type 2 about (1,1,0) from BP`.
    pub label: String,
    /// The quaternion in terms of the parameter, and the parameter's name.
    pub quaternion: String,
    /// The parameter's name.
    pub param: String,
    /// The samples from the start to the exact end.
    pub samples: Vec<Sample>,
}

/// One pose of the catalog (a button of the page).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewPose {
    /// Its class (`BP`, `CP`, …).
    pub class: String,
    /// The pose.
    #[serde(flatten)]
    pub pose: Drawn,
    /// The slider (motion id) and sample that show this pose, where one
    /// does: its button sets that slider there.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub at: Option<(String, usize)>,
}

/// Everything the page draws.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViewData {
    /// P's vertices (fixed).
    pub p: Vec<[f64; 3]>,
    /// The edges as vertex index pairs (1-based), P's, and Q's too unless
    /// `q_edges` is given.
    pub edges: Vec<[usize; 2]>,
    /// Q's edges where Q has another number of vertices than P (a
    /// mechanism of issue #23; absent for the cube and the box).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q_edges: Option<Vec<[usize; 2]>>,
    /// The six paired edges `[r, s, t, u]` (PrPs with QtQu).
    pub pairs: Vec<[usize; 4]>,
    /// The motions.
    pub motions: Vec<ViewMotion>,
    /// The distinct poses of the catalog and the translated CBPs.
    pub poses: Vec<ViewPose>,
    /// A box's half-sizes (its faint outline); `None` for the cube, whose
    /// outline is the cube [−1, 1]³.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub half: Option<[f64; 3]>,
    /// No outline at all: a mechanism that is not a box (issue #23).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub no_outline: bool,
}

/// The first motion and sample showing the pose named `name`.
fn shown_at(motions: &[ViewMotion], name: &str) -> Option<(String, usize)> {
    motions
        .iter()
        .find_map(|m| m.samples.iter().position(|s| s.pose.name.as_deref() == Some(name)).map(|i| (m.id.clone(), i)))
}

fn round(x: f64) -> f64 {
    let r = (x * 1e4).round() / 1e4;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

struct Named<'a> {
    cat: &'a Catalog<QMal>,
    extra: &'a [Extra<QMal>],
}

impl Named<'_> {
    fn name(&self, pts: &[Point<QMal>; 4]) -> Option<String> {
        if let Some(e) = self.cat.distinct().find(|e| &e.pose.vertices == pts) {
            return Some(node_name(e));
        }
        self.extra.iter().find(|x| &x.2 == pts).map(|x| x.0.to_string())
    }
}

fn drawn(f: &Biquad<QMal>, sys: &ConstraintSystem<QMal>, pts: &[Point<QMal>; 4], names: &Named<'_>) -> Drawn {
    let a = analyse(f, sys, pts);
    let meets = a
        .pairs
        .iter()
        .filter_map(|m| {
            let (lambda, _) = m.params.as_ref()?;
            let (r, s) = (vertex(Frame::P, m.pair.r), vertex(Frame::P, m.pair.s));
            let l = f.to_f64(lambda);
            Some(std::array::from_fn(|c| round(r[c] as f64 + l * (s[c] - r[c]) as f64)))
        })
        .collect();
    Drawn {
        q: pts.iter().map(|v| std::array::from_fn(|c| round(f.to_f64(&v[c])))).collect(),
        coincident: a.coincident.iter().map(|&(i, j)| [i, j]).collect(),
        meets,
        name: names.name(pts),
        lines: Vec::new(),
    }
}

/// The motion's parameter point at λ ∈ [0, 1].
type PointAt<'a> = &'a dyn Fn(&Elem<QMal>) -> Result<Vec<Elem<QMal>>>;

/// Sample `m` at the points `point(λ)` for λ = i/SAMPLES, i = 0..=SAMPLES;
/// `param(λ)` is the displayed parameter, `theta(λ)` the angle.
#[allow(clippy::too_many_arguments)]
fn sample(
    f: &Biquad<QMal>,
    sys: &ConstraintSystem<QMal>,
    names: &Named<'_>,
    m: &Motion<QMal>,
    point: PointAt<'_>,
    param: &dyn Fn(&Elem<QMal>) -> Result<Elem<QMal>>,
    theta: &dyn Fn(&Elem<QMal>) -> Result<f64>,
) -> Result<Vec<Sample>> {
    let mut out = Vec::new();
    for i in 0..=SAMPLES {
        let lambda = f.ratio(i as i64, SAMPLES as i64);
        let pts = eval::vertices_at(f, m, &point(&lambda)?)?
            .ok_or_else(|| Error::Unsupported { what: format!("{} has a pole inside its range", m.name) })?;
        out.push(Sample {
            p: super::math::unicode(&f.text(&param(&lambda)?)),
            theta: round(theta(&lambda)?),
            pose: drawn(f, sys, &pts, names),
        });
    }
    Ok(out)
}

/// The view data, computed from the exact catalog and closed forms.
pub fn view_data() -> Result<ViewData> {
    let cat = cube_catalog()?;
    let f = &cat.field;
    let k = f.k();
    let sys = derive(QMal)?;
    let (g, fams) = graph(&sys, cat)?;
    let names = Named { cat, extra: &g.extra };
    let mut motions = Vec::new();
    // Type I: q = (1, 2k, k) in the plane's coordinates, to the conic
    // 2xy + (x + y) − 1 = 0 at (x, y) = (2k, k): 4k² + 3k − 1 = 0.
    let (a, b) = (2i64, 1i64);
    let (qa, qb, qc) = (2 * a * b, a + b, -1i64);
    let disc = qb * qb - 4 * qa * qc;
    let root = (disc as f64).sqrt().round() as i64;
    if root * root != disc {
        return Err(Error::Unsupported { what: "the type I end is irrational for this direction".into() });
    }
    let k_end = f.ratio(-qb + root, 2 * qa);
    let coef = |c: i64| if c == 1 { "k".to_string() } else { format!("{c}k") };
    for plane in [Plane::Xy, Plane::Yz, Plane::Zx] {
        let (m, _) = type_i(&sys, plane)?;
        let n5 = ((a * a + b * b) as f64).sqrt();
        let kk = |l: &Elem<QMal>| k.mul(l, &k_end);
        motions.push(ViewMotion {
            id: format!("typeI-{plane}"),
            label: format!("type I in the {plane} plane from BP, to the Eq. (5) boundary"),
            quaternion: format!(
                "q = (1, {}, {}) in the {plane} plane, tan(θ/2) = √{}·k",
                coef(a),
                coef(b),
                a * a + b * b
            ),
            param: "k".into(),
            samples: sample(
                f,
                &sys,
                &names,
                &m,
                &|l| Ok(vec![f.int(1), k.mul(&f.int(a), &kk(l)), k.mul(&f.int(b), &kk(l))]),
                &|l| Ok(kk(l)),
                &|l| Ok((2.0 * (n5 * f.to_f64(&kk(l))).atan()).to_degrees()),
            )?,
        });
    }
    let one = f.int(1);
    let tv = tv_scale(f);
    // Type 1 about z, t = 0 … 1 (CP z+90).
    let t1 = &fams.type1[2];
    motions.push(ViewMotion {
        id: "type1-z".into(),
        label: "type 1 about z from BP, to CP".into(),
        quaternion: "q = (1, 0, 0, t), tan(θ/2) = t".into(),
        param: "t".into(),
        samples: sample(f, &sys, &names, &t1.motion, &|l| t1.point(f, &one, l), &|l| Ok(l.clone()), &|l| {
            Ok(t1.angle_deg(f, &one, l))
        })?,
    });
    // Type 2 about (1,1,0): q = (2, t, t, 0), t = 0 … √3 − 1 (TV).
    let t2 = &fams.type2[0];
    let two = f.int(2);
    motions.push(ViewMotion {
        id: "type2-110".into(),
        label: "type 2 about (1,1,0) from BP, to TV".into(),
        quaternion: "q = (2, t, t, 0), tan(θ/2) = t/√2, TV at t = √3 − 1".into(),
        param: "t".into(),
        samples: sample(
            f,
            &sys,
            &names,
            &t2.motion,
            &|l| t2.point(f, &two, &k.mul(l, &tv)),
            &|l| Ok(k.mul(l, &tv)),
            &|l| Ok(t2.angle_deg(f, &two, &k.mul(l, &tv))),
        )?,
    });
    // Type 3 about (1,1,1): q = (1, s, s, s), s = 0 … 1/3 (TF).
    let t3 = &fams.type3[0];
    let third = f.ratio(1, 3);
    motions.push(ViewMotion {
        id: "type3-111".into(),
        label: "type 3 about (1,1,1) from BP, to TF".into(),
        quaternion: "q = (1, s, s, s), tan(θ/2) = √3·s, TF at s = 1/3".into(),
        param: "s".into(),
        samples: sample(
            f,
            &sys,
            &names,
            &t3.motion,
            &|l| t3.point(f, &one, &k.mul(l, &third)),
            &|l| Ok(k.mul(l, &third)),
            &|l| Ok(t3.angle_deg(f, &one, &k.mul(l, &third))),
        )?,
    });
    // Type 1 from CBP z back to its CP: q = (w, 0, 0, 1), w = 0 … 1.
    motions.push(ViewMotion {
        id: "type1-cbp-z".into(),
        label: "type 1 about z from CBP z, to CP".into(),
        quaternion: "q = (w, 0, 0, 1), tan(θ/2) = 1/w".into(),
        param: "w".into(),
        samples: sample(f, &sys, &names, &t1.motion, &|l| t1.point(f, l, &one), &|l| Ok(l.clone()), &|l| {
            Ok(t1.angle_deg(f, l, &one))
        })?,
    });
    // Type 2 from the CBPs: the first family about each CBP axis, from its
    // translated CBP to the pose at tan θ = √2.
    for c in Axis::ALL {
        let Some((_, v, fam)) = fams.type2_cbp.iter().find(|x| x.0 == c) else { continue };
        motions.push(ViewMotion {
            id: format!("type2-cbp-{c}"),
            label: format!(
                "type 2 about {} from CBP {c} (translated), to tan θ = √2",
                crate::mechanism::poses::catalog::vec_name(v)
            ),
            quaternion: format!("q = (2, t·{}) ⊗ e_{c}, t = 0 … √3 − 1", crate::mechanism::poses::catalog::vec_name(v)),
            param: "t".into(),
            samples: sample(
                f,
                &sys,
                &names,
                &fam.motion,
                &|l| fam.point(f, &two, &k.mul(l, &tv)),
                &|l| Ok(k.mul(l, &tv)),
                &|l| Ok(fam.angle_deg(f, &two, &k.mul(l, &tv))),
            )?,
        });
    }
    let mut poses: Vec<ViewPose> = cat
        .distinct()
        .map(|e| {
            let mut d = drawn(f, &sys, &e.pose.vertices, &names);
            let name = node_name(e);
            d.name = Some(name.clone());
            ViewPose { class: e.singular_class().name().to_string(), pose: d, at: shown_at(&motions, &name) }
        })
        .collect();
    for x in &g.extra {
        let mut d = drawn(f, &sys, &x.2, &names);
        d.name = Some(x.0.to_string());
        poses.push(ViewPose { class: "CBP".into(), pose: d, at: shown_at(&motions, &x.0.to_string()) });
    }
    let pf = |i: usize| vertex(Frame::P, i).map(|c| c as f64);
    Ok(ViewData {
        p: vec![pf(1), pf(2), pf(3), pf(4)],
        edges: crate::mechanism::frames::edges().into_iter().map(|(a, b)| [a, b]).collect(),
        q_edges: None,
        pairs: crate::mechanism::frames::edge_pairs().into_iter().map(|p| [p.r, p.s, p.t, p.u]).collect(),
        motions,
        poses,
        half: None,
        no_outline: false,
    })
}

/// The view data as compact JSON, safe inside a `<script>` element (`<`
/// is escaped as `\u003c`).
pub fn view_json() -> Result<String> {
    let v = view_data()?;
    let s = serde_json::to_string(&v).map_err(|e| Error::Unsupported { what: format!("view data: {e}") })?;
    Ok(s.replace('<', "\\u003c"))
}
