//! Proof family `parallelepiped`: the claims P01–P06 of
//! `data/PARALLELEPIPED_CLAIMS.md` about the parallelepiped mechanism of
//! issue #23 item 4 ([`Mechanism::parallelepiped`]: P the corners
//! (u − v − t)/2, (−u + v − t)/2, (−u − v + t)/2, (u + v + t)/2, Q = −P,
//! each PrPs paired with the complementary QtQu).
//!
//! The claims are the computed findings of the case analysis over Q
//! ([`boxed::analyse_mechanism`]) at the shapes it finishes within budget
//! (the rhombohedron, a right prism, boxes), and of a first-order analysis
//! at BP ([`first_order`]) that is cheap at every shape: the initial forms
//! at q = (1, 0, 0, 0) of the fifteen 4×4 minors of [A|c]. Every rotation
//! with a translation has rank [A|c] ≤ 3, so the rotations of every motion
//! through BP lie in the zero set of those minors, and their tangent cone
//! at BP in the zero set of the initial forms; where that set is one line,
//! every motion through BP is tangent to it (and, two initial forms being
//! linear and independent, the rotations near BP lie on one smooth curve
//! germ: at most one branch). The generic shape's curve through BP is
//! decided without the case analysis (whose decomposition exceeds the
//! budget) by [`curve`]: its existence by a saturation, its degree (13) by
//! a Hilbert polynomial and a factored projection (P05).
//!
//! Generic over the rational field ([`run_in`]); [`run`] uses malachite.
//! The JSON is the same on both backends.

use crate::error::{Error, Result};
use crate::field::{QMal, RationalField, Ring};
use crate::matrix::echelon;
use crate::matrix::minors::minors;
use crate::matrix::Matrix;
use crate::mechanism::boxed::{self, BoxAnalysis, BoxSpec};
use crate::mechanism::linkage::{Mechanism, RatPoint};
use crate::mechanism::manifold::{self, ManifoldBudget};
use crate::poly::groebner::{decompose, groebner, normal_form};
use crate::poly::{Poly, PolyRing};
use crate::proof::family::FamilyOutcome;
use crate::proof::side::SideClaims;
use crate::proof::verdict::{decide, ClaimResult, Exactness, Fact, Obligation};
use malachite_q::Rational;
use std::str::FromStr;
use std::time::Instant;

pub mod curve;

/// The edge vectors u, v, t of a parallelepiped, as text
/// `"u1,u2,u3; v1,v2,v3; t1,t2,t3"` (exact rationals), the form of
/// `tetrapair components --parallelepiped`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Shape(pub String);

impl Shape {
    /// The shape of the text `uvt` (not parsed yet).
    pub fn new(uvt: &str) -> Self {
        Shape(uvt.to_string())
    }
    /// The edge vectors u, v, t.
    pub fn edges(&self) -> Result<[RatPoint; 3]> {
        let bad = |why: String| Error::Unsupported { what: format!("the parallelepiped \"{}\": {why}", self.0) };
        let vecs: Vec<&str> = self.0.split(';').collect();
        if vecs.len() != 3 {
            return Err(bad("expected three edge vectors separated by `;`".into()));
        }
        let mut out = Vec::new();
        for v in vecs {
            let cs: Vec<&str> = v.split(',').map(str::trim).collect();
            if cs.len() != 3 {
                return Err(bad(format!("expected three coordinates in `{v}`")));
            }
            let mut p = Vec::new();
            for c in cs {
                p.push(Rational::from_str(c).map_err(|_| bad(format!("`{c}` is not an exact rational")))?);
            }
            out.push([p[0].clone(), p[1].clone(), p[2].clone()]);
        }
        Ok([out[0].clone(), out[1].clone(), out[2].clone()])
    }
    /// Its mechanism ([`Mechanism::parallelepiped`]).
    pub fn mechanism(&self) -> Result<Mechanism> {
        let [u, v, t] = self.edges()?;
        Mechanism::parallelepiped(&u, &v, &t).map_err(|d| Error::Unsupported {
            what: format!(
                "the parallelepiped \"{}\": {}",
                self.0,
                d.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("; ")
            ),
        })
    }
}

/// A one-parameter family of shapes swept at rational values of s (P06):
/// `template` with every `s` replaced by the value (so
/// `"2,0,0; 0,2,0; s,0,2"` at s = 1/2 is `"2,0,0; 0,2,0; 1/2,0,2"`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sweep {
    /// What the family is (for the report).
    pub name: String,
    /// The edge vectors with the parameter `s`.
    pub template: String,
    /// The values of s, exact rationals as text.
    pub values: Vec<String>,
}

impl Sweep {
    /// The shape at the value `s`.
    pub fn at(&self, s: &str) -> Shape {
        Shape(self.template.replace('s', s))
    }
}

/// The perturbable inputs of the family (for the mutation tests).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// P01's rhombohedron.
    pub rhombohedron: Shape,
    /// P01's claimed screw axis (the three-fold axis).
    pub screw_axis: [i64; 3],
    /// P02's right prism.
    pub prism: Shape,
    /// P02's claimed normal of the plane of axes through BP; `None`: the
    /// edge vector orthogonal to the other two (computed from the shape).
    pub prism_normal: Option<[i64; 3]>,
    /// P03's orthogonal parallelepiped (along the axes).
    pub orthogonal: Shape,
    /// P03's box compared with it, "A, B, C" (full sizes).
    pub box_sizes: String,
    /// P03's cube as a parallelepiped, compared with C03's ten components.
    pub cube: Shape,
    /// The signs (or weights) of the three terms of the tangent formula
    /// (u·v)(u·t) v×t + (v·u)(v·t) t×u + (t·u)(t·v) u×v: `[1, 1, 1]`.
    pub formula: [i64; 3],
    /// P04's named shapes (the rhombohedron, the generic parallelepiped of
    /// `data/mechanisms/parallelepiped_generic.json`).
    pub tangent_shapes: Vec<Shape>,
    /// P04's number of seeded pseudo-random integer shapes (entries in
    /// −3..=3, not flat, the formula nonzero).
    pub seeded: usize,
    /// P05's generic shape.
    pub generic: Shape,
    /// P05's claimed degree of the curve of rotations through BP (13).
    pub curve_degree: u64,
    /// P05: the generic shape's linear model with the sign of c flipped
    /// in this row for the curve's existence and degree (a deliberately
    /// wrong model, for the mutation tests; `None`: the shape's own).
    pub generic_flipped_c: Option<usize>,
    /// P06's sweeps.
    pub sweeps: Vec<Sweep>,
    /// The claims to decide (`P01` …); empty: all.
    pub only: Vec<String>,
}

/// The parallelepiped claims' identifiers, in order.
pub const CLAIM_IDS: [&str; 6] = ["P01", "P02", "P03", "P04", "P05", "P06"];

impl Input {
    /// The inputs of PARALLELEPIPED_CLAIMS.md.
    pub fn paper() -> Self {
        Input {
            rhombohedron: Shape::new("2,1,1; 1,2,1; 1,1,2"),
            screw_axis: [1, 1, 1],
            prism: Shape::new("2,0,0; 1,2,0; 0,0,2"),
            prism_normal: None,
            orthogonal: Shape::new("2,0,0; 0,4,0; 0,0,6"),
            box_sizes: "2, 4, 6".into(),
            cube: Shape::new("2,0,0; 0,2,0; 0,0,2"),
            formula: [1, 1, 1],
            tangent_shapes: vec![Shape::new("2,1,1; 1,2,1; 1,1,2"), Shape::new("2,0,0; 1,3,0; 1,1,4")],
            seeded: 24,
            generic: Shape::new("2,0,0; 1,3,0; 1,1,4"),
            curve_degree: 13,
            generic_flipped_c: None,
            sweeps: vec![
                Sweep {
                    name: "the shear of the cube t = (s, 0, 2)".into(),
                    template: "2,0,0; 0,2,0; s,0,2".into(),
                    values: ["0", "1/2", "1", "2", "-3"].iter().map(|s| s.to_string()).collect(),
                },
                Sweep {
                    name: "the generic shape with v = (s, 3, 0)".into(),
                    template: "2,0,0; s,3,0; 1,1,4".into(),
                    values: ["-2", "0", "1/2", "1", "3"].iter().map(|s| s.to_string()).collect(),
                },
            ],
            only: Vec::new(),
        }
    }
    /// Whether the claim `id` is to be decided.
    pub fn wants(&self, id: &str) -> bool {
        self.only.is_empty() || self.only.iter().any(|c| c == id)
    }
}

/// What the initial forms at BP of the 4×4 minors of [A|c] cut out, as a
/// set of directions (x : y : z) of the rotation axis (projectively).
#[derive(Clone, Debug, PartialEq)]
pub enum Cone<E> {
    /// Exactly one direction: two linear initial forms are independent and
    /// every initial form vanishes on their line.
    Line([E; 3]),
    /// Exactly the plane of directions orthogonal to the normal: every
    /// initial form is divisible by the one linear form.
    Plane([E; 3]),
    /// No direction: BP is an isolated rotation (no motion through BP
    /// with a rotation).
    Isolated,
    /// Not decided at first order (no linear initial form, or a plane cut
    /// by higher forms): the reason.
    Undecided(String),
}

/// The first-order analysis at BP of one shape (P04–P06).
#[derive(Clone, Debug)]
pub struct FirstOrder<Q: RationalField> {
    /// The shape.
    pub shape: Shape,
    /// Whether every nonzero minor vanishes at BP (it must: BP is a pose).
    pub vanish_at_bp: bool,
    /// The number of nonzero minors.
    pub minors: usize,
    /// The rank of the linear initial forms.
    pub linear_rank: usize,
    /// What the initial forms cut out.
    pub cone: Cone<Q::Elem>,
    /// rank A at BP (3: a motion through BP has a unique translation near
    /// BP).
    pub rank_a_at_bp: usize,
    /// The tangent formula's axis at the shape (with the input's weights).
    pub formula: [Q::Elem; 3],
}

fn dot<Q: RationalField>(k: &Q, a: &[Q::Elem; 3], b: &[Q::Elem; 3]) -> Q::Elem {
    let mut s = k.zero();
    for i in 0..3 {
        s = k.add(&s, &k.mul(&a[i], &b[i]));
    }
    s
}

fn cross<Q: RationalField>(k: &Q, a: &[Q::Elem; 3], b: &[Q::Elem; 3]) -> [Q::Elem; 3] {
    std::array::from_fn(|i| {
        let (j, l) = ((i + 1) % 3, (i + 2) % 3);
        k.sub(&k.mul(&a[j], &b[l]), &k.mul(&a[l], &b[j]))
    })
}

/// Whether `a` and `b` are parallel (cross product zero) and both nonzero.
pub fn parallel<Q: RationalField>(k: &Q, a: &[Q::Elem; 3], b: &[Q::Elem; 3]) -> bool {
    a.iter().any(|c| !k.is_zero(c)) && b.iter().any(|c| !k.is_zero(c)) && cross(k, a, b).iter().all(|c| k.is_zero(c))
}

/// The vector `v` scaled to a primitive integer vector with its first
/// nonzero entry positive (the zero vector unchanged), as text `(2, 2, 1)`.
pub fn vector_text<Q: RationalField>(k: &Q, v: &[Q::Elem; 3]) -> String {
    let mut lcm = k.one();
    for c in v {
        lcm = k.lcm_int(&lcm, &k.numer_denom(c).1);
    }
    let ints: Vec<Q::Elem> = v.iter().map(|c| k.mul(c, &lcm)).collect();
    let mut g = k.zero();
    for c in &ints {
        g = k.gcd_int(&g, c);
    }
    let sign_neg = ints.iter().find(|c| !k.is_zero(c)).is_some_and(|c| k.sign(c) == std::cmp::Ordering::Less);
    let out: Vec<String> = ints
        .iter()
        .map(|c| {
            let c = if k.is_zero(&g) { c.clone() } else { k.div(c, &g).expect("g nonzero") };
            k.fmt_elem(&if sign_neg { k.neg(&c) } else { c })
        })
        .collect();
    format!("({})", out.join(", "))
}

/// The tangent formula w1·(u·v)(u·t) v×t + w2·(v·u)(v·t) t×u +
/// w3·(t·u)(t·v) u×v of issue #23 (weights `[1, 1, 1]`; others only in the
/// mutation tests).
pub fn formula_axis<Q: RationalField>(k: &Q, edges: &[RatPoint; 3], weights: [i64; 3]) -> [Q::Elem; 3] {
    let e: Vec<[Q::Elem; 3]> = edges.iter().map(|p| std::array::from_fn(|i| k.from_rational(&p[i]))).collect();
    let (u, v, t) = (&e[0], &e[1], &e[2]);
    let terms = [
        (k.mul(&dot(k, u, v), &dot(k, u, t)), cross(k, v, t)),
        (k.mul(&dot(k, v, u), &dot(k, v, t)), cross(k, t, u)),
        (k.mul(&dot(k, t, u), &dot(k, t, v)), cross(k, u, v)),
    ];
    let mut out = [k.zero(), k.zero(), k.zero()];
    for (wt, (c, axis)) in weights.iter().zip(&terms) {
        let c = k.mul(c, &k.from_i64(*wt));
        for i in 0..3 {
            out[i] = k.add(&out[i], &k.mul(&c, &axis[i]));
        }
    }
    out
}

/// The first-order analysis at BP of `shape` over `coeff`: the fifteen
/// 4×4 minors of [A|c] of its linear model, their initial forms at
/// q = (1, 0, 0, 0) in (x, y, z) (lowest total degree in x, y, z of the
/// minor with w = 1), and what those cut out ([`Cone`]); rank A at BP; the
/// formula's axis with `weights`.
pub fn first_order<Q: RationalField>(coeff: Q, shape: &Shape, weights: [i64; 3]) -> Result<FirstOrder<Q>> {
    let edges = shape.edges()?;
    let m = shape.mechanism()?;
    let model = manifold::linear_model_for(&m, coeff.clone())?;
    let r = &model.ring;
    let k = r.coeff().clone();
    let bp = [k.one(), k.zero(), k.zero(), k.zero()];
    let mut vanish_at_bp = true;
    let mut initial = Vec::new();
    let mut linear: Vec<Vec<Q::Elem>> = Vec::new();
    let mut count = 0;
    for mi in minors(r, &model.ac(), 4)? {
        let p = mi.value();
        if p.is_zero() {
            continue;
        }
        count += 1;
        vanish_at_bp &= k.is_zero(&r.eval(p, &bp)?);
        // The minor in the chart w = 1 (terms that differ only in w's
        // exponent summed), then its terms of least degree in x, y, z.
        let p = &r.substitute(p, r, &[r.one(), r.gen(1), r.gen(2), r.gen(3)])?;
        let order = |e: &[u32]| e[1] + e[2] + e[3];
        let low = p.terms().iter().map(|(mo, _)| order(&r.exps(*mo))).min().unwrap_or(0);
        let terms: Vec<(Vec<u32>, Q::Elem)> = p
            .terms()
            .iter()
            .filter_map(|(mo, c)| {
                let e = r.exps(*mo);
                (order(&e) == low).then(|| (vec![0, e[1], e[2], e[3]], c.clone()))
            })
            .collect();
        let f = r.from_terms(terms)?;
        if low == 1 {
            let x: Vec<Q::Elem> = (1..4)
                .map(|i| {
                    let mut pt = vec![k.zero(); 4];
                    pt[i] = k.one();
                    r.eval(&f, &pt)
                })
                .collect::<Result<_>>()?;
            linear.push(x);
        }
        initial.push(f);
    }
    let lin = Matrix::from_fn(linear.len(), 3, |i, j| linear[i][j].clone());
    let linear_rank = if linear.is_empty() { 0 } else { echelon::rank(&k, &lin) };
    let cone = match linear_rank {
        3 => Cone::Isolated,
        2 => {
            let ker = echelon::kernel(&k, &lin);
            let d: [Q::Elem; 3] = std::array::from_fn(|i| ker[0][i].clone());
            let pt = [k.zero(), d[0].clone(), d[1].clone(), d[2].clone()];
            let mut on = true;
            for f in &initial {
                on &= k.is_zero(&r.eval(f, &pt)?);
            }
            if on {
                Cone::Line(d)
            } else {
                Cone::Isolated
            }
        }
        1 => {
            let n: [Q::Elem; 3] = std::array::from_fn(|j| linear[0][j].clone());
            let l = linear_form(r, &n);
            let mut all = true;
            for f in &initial {
                all &= normal_form(r, f, std::slice::from_ref(&l))?.is_zero();
            }
            if all {
                Cone::Plane(n)
            } else {
                Cone::Undecided("one linear initial form; the higher ones cut its plane (not analysed)".into())
            }
        }
        _ => Cone::Undecided(
            "no minor has a linear initial form at BP (the tangent cone needs the higher-order terms)".into(),
        ),
    };
    let mut a_bp = Vec::new();
    for row in &model.rows {
        for p in &row.a {
            a_bp.push(r.eval(p, &bp)?);
        }
    }
    let a_bp = Matrix::from_fn(model.rows.len(), 3, |i, j| a_bp[3 * i + j].clone());
    let rank_a_at_bp = echelon::rank(&k, &a_bp);
    Ok(FirstOrder {
        shape: shape.clone(),
        vanish_at_bp,
        minors: count,
        linear_rank,
        cone,
        rank_a_at_bp,
        formula: formula_axis(&k, &edges, weights),
    })
}

impl<Q: RationalField> FirstOrder<Q> {
    /// The cone as text.
    pub fn cone_text(&self, k: &Q) -> String {
        match &self.cone {
            Cone::Line(d) => format!("the line of the axis {}", vector_text(k, d)),
            Cone::Plane(n) => format!("the plane of axes orthogonal to {}", vector_text(k, n)),
            Cone::Isolated => "no direction (BP isolated among the rotations)".into(),
            Cone::Undecided(why) => format!("not decided at first order: {why}"),
        }
    }
    /// The kind of the cone (`line`, `plane`, `isolated`, `undecided`).
    pub fn cone_kind(&self) -> &'static str {
        match &self.cone {
            Cone::Line(_) => "line",
            Cone::Plane(_) => "plane",
            Cone::Isolated => "isolated",
            Cone::Undecided(_) => "undecided",
        }
    }
    /// Whether the cone is one line parallel to the (nonzero) formula.
    pub fn tangent_is_formula(&self, k: &Q) -> bool {
        self.vanish_at_bp && matches!(&self.cone, Cone::Line(d) if parallel(k, d, &self.formula))
    }
}

/// The linear form n·(x, y, z) in Q[w, x, y, z].
fn linear_form<Q: RationalField>(r: &PolyRing<Q>, n: &[Q::Elem; 3]) -> Poly<Q::Elem> {
    let mut l = r.zero();
    for (i, c) in n.iter().enumerate() {
        l = r.add(&l, &r.scale(&r.gen(i + 1), c));
    }
    l
}

/// The seeded shapes of P04: integer entries in −3..=3 (SplitMix64 from a
/// fixed seed), kept when not flat and the formula is nonzero.
pub fn seeded_shapes<Q: RationalField>(k: &Q, n: usize) -> Vec<Shape> {
    let mut rng = crate::rng::SplitMix64::new(0x7A11_E1E9);
    let mut out = Vec::new();
    while out.len() < n {
        let e: Vec<i64> = (0..9).map(|_| (rng.next_u64() % 7) as i64 - 3).collect();
        let text = format!("{},{},{}; {},{},{}; {},{},{}", e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8]);
        let shape = Shape(text);
        let (Ok(edges), Ok(_)) = (shape.edges(), shape.mechanism()) else { continue };
        if formula_axis(k, &edges, [1, 1, 1]).iter().all(|c| k.is_zero(c)) {
            continue;
        }
        out.push(shape);
    }
    out
}

/// The family on the inputs of PARALLELEPIPED_CLAIMS.md, over malachite.
pub fn run() -> Result<FamilyOutcome> {
    run_in(QMal, &Input::paper())
}

/// The integer vector `a` in the field.
fn ivec<Q: RationalField>(k: &Q, a: [i64; 3]) -> [Q::Elem; 3] {
    std::array::from_fn(|i| k.from_i64(a[i]))
}

/// The rational vector `a` in the field.
fn rvec<Q: RationalField>(k: &Q, a: &RatPoint) -> [Q::Elem; 3] {
    std::array::from_fn(|i| k.from_rational(&a[i]))
}

/// Whether the prime with reduced basis `basis` (in Q[w, x, y, z]) is the
/// ideal generated by `gens`: each contains the other's generators.
fn same_ideal<Q: RationalField>(r: &PolyRing<Q>, basis: &[Poly<Q::Elem>], gens: &[Poly<Q::Elem>]) -> Result<bool> {
    let g = groebner(r, gens)?;
    Ok(decompose::contains_all(r, basis, gens)? && decompose::contains_all(r, &g, basis)?)
}

/// The edge vectors orthogonal to the other two (one at a right prism,
/// three at a box, none otherwise).
fn lateral_edges<Q: RationalField>(k: &Q, edges: &[RatPoint; 3]) -> Vec<[Q::Elem; 3]> {
    let e: Vec<[Q::Elem; 3]> = edges.iter().map(|p| rvec(k, p)).collect();
    (0..3).filter(|&i| (0..3).all(|j| j == i || k.is_zero(&dot(k, &e[i], &e[j])))).map(|i| e[i].clone()).collect()
}

/// The components through BP of an analysis.
fn through_bp<Q: RationalField>(an: &BoxAnalysis<Q>) -> Vec<usize> {
    (0..an.components.len()).filter(|&i| an.components[i].through_bp).collect()
}

fn components_fact<Q: RationalField>(an: &BoxAnalysis<Q>) -> String {
    an.components
        .iter()
        .map(|c| {
            format!(
                "{} (dim {} = {} + {}, rank {}{})",
                c.name,
                c.dimension,
                c.rotation_dimension,
                c.translation_dimension,
                c.rank,
                if c.through_bp { ", through BP" } else { "" }
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// The family on `input` over the rational field `coeff`.
pub fn run_in<Q: RationalField>(coeff: Q, input: &Input) -> Result<FamilyOutcome> {
    let budget = ManifoldBudget::default();
    // The three case analyses over Q side by side on rayon's pool (the
    // rhombohedron alone is about half of the work).
    let want = |id: &str| input.wants(id);
    // Each analysis with its wall time (the claim's time includes it).
    let analyse = |s: &Shape| -> (Result<BoxAnalysis<Q>>, f64) {
        super::timed(|| s.mechanism().and_then(|m| boxed::analyse_mechanism(&m, coeff.clone(), &budget)))
    };
    let (rh, (pr, orth)) = rayon::join(
        || want("P01").then(|| analyse(&input.rhombohedron)),
        || {
            rayon::join(
                || want("P02").then(|| analyse(&input.prism)),
                || {
                    if !want("P03") {
                        return None;
                    }
                    Some((analyse(&input.orthogonal), analyse(&input.cube)))
                },
            )
        },
    );
    let mut claims = Vec::new();

    // P01: the rhombohedron's screw about its three-fold axis.
    if let Some((rh, secs)) = rh {
        claims.push(p01(&rh?, input, secs)?);
    }
    if let Some((pr, secs)) = pr {
        claims.push(p02(&pr?, input, secs)?);
    }
    if let Some(((orth, s1), (cube, s2))) = orth {
        claims.push(p03(&orth?, &cube?, input, s1 + s2)?);
    }
    if want("P04") {
        claims.push(p04(coeff.clone(), input)?);
    }
    if want("P05") {
        claims.push(p05(coeff.clone(), input)?);
    }
    if want("P06") {
        claims.push(p06(coeff.clone(), input)?);
    }
    claims.retain(|c| input.wants(c.id()));
    Ok(FamilyOutcome::new("parallelepiped", claims, Vec::new()))
}

/// P01 on the rhombohedron's analysis `an` (its case analysis over Q took
/// `seconds`): exactly one component through BP, the rotations about
/// `input.screw_axis` with a unique nonzero translation along it.
pub fn p01<Q: RationalField>(an: &BoxAnalysis<Q>, input: &Input, seconds: f64) -> Result<ClaimResult> {
    let k = an.model.ring.coeff().clone();
    let start = Instant::now();
    let a = ivec(&k, input.screw_axis);
    let mut obligations = vec![Obligation::check(
        "the rhombohedron's case analysis over Q: every component proved, minors and primes certified, reality decided",
        an.proved(),
    )];
    let through = through_bp(an);
    obligations.push(Obligation::count("components through BP", 1, through.len()));
    if let Some(&i) = through.first() {
        let c = &an.components[i];
        let r = &an.model.ring;
        let prime = &an.analysis.cases.components[i].piece.prime.basis;
        let xyz: [Poly<Q::Elem>; 3] = std::array::from_fn(|j| r.gen(j + 1));
        let axis_line: Vec<Poly<Q::Elem>> = (0..3)
            .map(|j| {
                let (p, q) = ((j + 1) % 3, (j + 2) % 3);
                r.sub(&r.scale(&xyz[q], &a[p]), &r.scale(&xyz[p], &a[q]))
            })
            .collect();
        obligations.push(Obligation::check(
            format!(
                "its rotations [{}] are exactly the rotations about {} (the prime is the ideal of q = (w, s·{}))",
                c.rotations.join(", "),
                vector_text(&k, &a),
                vector_text(&k, &a)
            ),
            same_ideal(r, prime, &axis_line)?,
        ));
        obligations.push(Obligation::check(
            "its translation is unique (rank A = 3, dimension 1 = 1 + 0)",
            c.rank == 3 && c.rotation_dimension == 1 && c.translation_dimension == 0,
        ));
        // The translation b = num/den on the component's chart is
        // parallel to the axis: num × a reduces to zero modulo the chart's
        // ideal, and num does not (a screw, not a pure rotation).
        let ch = &c.proof.chart;
        let cr = &ch.ring;
        let reduce = |p: &Poly<Q::Elem>| -> Result<Poly<Q::Elem>> {
            if ch.ideal.is_empty() {
                Ok(p.clone())
            } else {
                normal_form(cr, p, &ch.ideal)
            }
        };
        let num = &c.proof.num;
        let mut along = true;
        for j in 0..3 {
            let (p, q) = ((j + 1) % 3, (j + 2) % 3);
            let comp = cr.sub(&cr.scale(&num[p], &a[q]), &cr.scale(&num[q], &a[p]));
            along &= reduce(&comp)?.is_zero();
        }
        let mut nonzero = false;
        for n in num.iter() {
            nonzero |= !reduce(n)?.is_zero();
        }
        obligations.push(Obligation::check(
            format!(
                "its translation {} is along {} (b × a reduces to zero on the component) and not zero (a screw)",
                c.proof.translation_text(),
                vector_text(&k, &a)
            ),
            along && nonzero,
        ));
    }
    let ok = obligations.iter().all(|o| o.checked());
    Ok(
        ClaimResult::new(
            "P01",
            decide(Some(ok), false),
            "the case analysis over Q at the rhombohedron; the component through BP compared with the screw",
            Exactness::Exact,
            seconds + start.elapsed().as_secs_f64(),
            format!(
                "The rhombohedron u, v, t = {} keeps a finite motion through BP, exactly one: a screw about its three-fold axis {}, the rotations q = (w, s·a) with a unique translation along the axis; its other {} components do not pass through BP.",
                input.rhombohedron.0,
                vector_text(&k, &a),
                an.components.len().saturating_sub(through.len())
            ),
            obligations,
        )
        .with_facts(vec![Fact::new("components of the rhombohedron", components_fact(an))]),
    )
}

/// P02 on the right prism's analysis `an` (`seconds` its case analysis):
/// one edge vector orthogonal to the other two, one component through BP,
/// the plane of rotations about the axes orthogonal to it (or to
/// `input.prism_normal`), and one half-turn about it with a plane of
/// translations orthogonal to it.
pub fn p02<Q: RationalField>(an: &BoxAnalysis<Q>, input: &Input, seconds: f64) -> Result<ClaimResult> {
    let k = an.model.ring.coeff().clone();
    let start = Instant::now();
    let edges = input.prism.edges()?;
    let e: Vec<[Q::Elem; 3]> = edges.iter().map(|p| rvec(&k, p)).collect();
    let lateral: Vec<usize> = (0..3).filter(|&i| (0..3).all(|j| j == i || k.is_zero(&dot(&k, &e[i], &e[j])))).collect();
    let mut obligations = vec![
        Obligation::check(
            "the prism's case analysis over Q: every component proved, minors and primes certified, reality decided",
            an.proved(),
        ),
        Obligation::count("edge vectors orthogonal to the other two (a right prism, not a box)", 1, lateral.len()),
    ];
    let names = ["u", "v", "t"];
    let n: Option<[Q::Elem; 3]> = match input.prism_normal {
        Some(v) => Some(ivec(&k, v)),
        None => lateral.first().map(|&i| e[i].clone()),
    };
    let through = through_bp(an);
    obligations.push(Obligation::count("components through BP", 1, through.len()));
    let mut half_turns = 0;
    if let Some(n) = &n {
        if let Some(&i) = through.first() {
            let c = &an.components[i];
            let r = &an.model.ring;
            let prime = &an.analysis.cases.components[i].piece.prime.basis;
            obligations.push(Obligation::check(
                format!(
                    "the component through BP [{}] is the plane of rotations about the axes orthogonal to {} (its prime is the ideal of n·(x, y, z)), with a unique translation (dimension 2 = 2 + 0)",
                    c.rotations.join(", "),
                    vector_text(&k, n)
                ),
                same_ideal(r, prime, &[linear_form(r, n)])?
                    && c.rotation_dimension == 2
                    && c.translation_dimension == 0,
            ));
        }
        for c in &an.components {
            let Some(s) = &c.single else { continue };
            if s.tan_half.is_none()
                && parallel(&k, &s.axis, n)
                && s.span.len() == 2
                && s.span.iter().all(|d| k.is_zero(&dot(&k, d, n)))
                && s.holds
            {
                half_turns += 1;
            }
        }
        obligations.push(Obligation::count(
            format!(
                "half-turns about {} with a plane of translations orthogonal to it (b = p + t1·d1 + t2·d2, proved)",
                vector_text(&k, n)
            ),
            1,
            half_turns,
        ));
    }
    let ok = obligations.iter().all(|o| o.checked());
    let lateral_name = lateral.first().map(|&i| names[i]).unwrap_or("none");
    Ok(
        ClaimResult::new(
            "P02",
            decide(Some(ok), false),
            "the case analysis over Q at a right prism; the plane through BP and the half-turn compared with the lateral edge",
            Exactness::Exact,
            seconds + start.elapsed().as_secs_f64(),
            format!(
                "The right prism u, v, t = {} ({lateral_name} orthogonal to the other two edge vectors) keeps a whole plane of rotations through BP: the rotations about every axis orthogonal to {lateral_name} (in the plane of the other two), each with a unique translation (2 degrees of freedom); besides, the half-turn about {lateral_name} with a plane of translations orthogonal to it.",
                input.prism.0
            ),
            obligations,
        )
        .with_facts(vec![Fact::new("components of the right prism", components_fact(an))]),
    )
}

/// P03 on the analyses of the orthogonal parallelepiped `an` and of the
/// cube `cube` (`seconds` both): `an` is recognised as a box and lists the
/// components of the box pipeline at `input.box_sizes`; the cube has ten.
pub fn p03<Q: RationalField>(
    an: &BoxAnalysis<Q>,
    cube: &BoxAnalysis<Q>,
    input: &Input,
    seconds: f64,
) -> Result<ClaimResult> {
    let coeff = an.model.ring.coeff().clone();
    let budget = ManifoldBudget::default();
    let start = Instant::now();
    let spec = BoxSpec::parse(&input.box_sizes).map_err(|e| Error::Unsupported { what: e.to_string() })?;
    let bx = boxed::analyse(&spec, coeff.clone(), &budget)?;
    let same = an.components.len() == bx.components.len()
        && an.components.iter().zip(&bx.components).all(|(a, b)| {
            a.name == b.name && a.rotations == b.rotations && a.rank == b.rank && a.dimension == b.dimension
        });
    let mech = input.orthogonal.mechanism()?;
    let obligations = vec![
        Obligation::check(
            format!("the parallelepiped {} is recognised as a box", input.orthogonal.0),
            mech.is_box(),
        ),
        Obligation::check(
            format!(
                "its case analysis lists the components of the box {} of the box pipeline: the same names, rotation ideals, ranks and dimensions",
                input.box_sizes
            ),
            same,
        ),
        Obligation::check("both analyses proved", an.proved() && bx.proved()),
        Obligation::count(format!("components of the cube as the parallelepiped {}", input.cube.0), 10, cube.components.len()),
        Obligation::check("the cube's analysis proved", cube.proved()),
    ];
    let ok = obligations.iter().all(|o| o.checked());
    Ok(
        ClaimResult::new(
            "P03",
            decide(Some(ok), false),
            "the case analysis over Q of orthogonal parallelepipeds against the box pipeline",
            Exactness::Exact,
            seconds + start.elapsed().as_secs_f64(),
            format!(
                "A box is the parallelepiped of orthogonal edge vectors: {} is the box {} (the same {} components as the box pipeline, proved), and the cube {} has C03's ten.",
                input.orthogonal.0,
                input.box_sizes,
                an.components.len(),
                input.cube.0
            ),
            obligations,
        )
        .with_facts(vec![Fact::new(format!("components of the box {}", input.box_sizes), components_fact(an))]),
    )
}

/// P04: at `input.tangent_shapes` and `input.seeded` seeded shapes, the
/// first-order cone at BP ([`first_order`]) is one line, parallel to the
/// formula's axis.
pub fn p04<Q: RationalField>(coeff: Q, input: &Input) -> Result<ClaimResult> {
    let k = coeff.clone();
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut facts = Vec::new();
    for s in &input.tangent_shapes {
        let f = first_order(coeff.clone(), s, input.formula)?;
        obligations.push(Obligation::check(
            format!(
                "{}: the initial forms at BP of the {} minors cut out {}, parallel to the formula's axis {}",
                s.0,
                f.minors,
                f.cone_text(&k),
                vector_text(&k, &f.formula)
            ),
            f.tangent_is_formula(&k),
        ));
    }
    let seeded = seeded_shapes(&k, input.seeded);
    let mut agree = 0;
    let mut first_bad = None;
    for s in &seeded {
        let f = first_order(coeff.clone(), s, input.formula)?;
        if f.tangent_is_formula(&k) {
            agree += 1;
        } else if first_bad.is_none() {
            first_bad =
                Some(format!("{}: {} against the formula's {}", s.0, f.cone_text(&k), vector_text(&k, &f.formula)));
        }
    }
    obligations.push(Obligation::count(
        format!(
            "seeded shapes (integer edge vectors in -3..3, formula nonzero) whose first-order cone at BP is the formula's line{}",
            first_bad.map(|b| format!("; counterexample {b}")).unwrap_or_default()
        ),
        seeded.len(),
        agree,
    ));
    facts.push(Fact::new("seeded shapes", seeded.iter().map(|s| s.0.clone()).collect::<Vec<_>>().join(" | ")));
    let formula_zero =
        |s: &Shape| -> Result<bool> { Ok(formula_axis(&k, &s.edges()?, input.formula).iter().all(|c| k.is_zero(c))) };
    facts.push(Fact::new(
        "the formula at the right prism and the box of P02 and P03 (there the motion through BP is a plane, or three)",
        format!(
            "{}: {}; {}: {}",
            input.prism.0,
            if formula_zero(&input.prism)? { "zero" } else { "nonzero" },
            input.orthogonal.0,
            if formula_zero(&input.orthogonal)? { "zero" } else { "nonzero" }
        ),
    ));
    let ok = obligations.iter().all(|o| o.checked());
    Ok(
        ClaimResult::new(
            "P04",
            decide(Some(ok), false),
            "initial forms at BP of the 4×4 minors of [A|c], exactly, at the shapes listed (not a proof over Q(u, v, t))",
            Exactness::Exact,
            start.elapsed().as_secs_f64(),
            format!(
                "At each of the {} shapes analysed (the rhombohedron, the generic parallelepiped and {} seeded integer shapes) every motion through BP is tangent at BP to the axis (u·v)(u·t) v×t + (v·u)(v·t) t×u + (t·u)(t·v) u×v, and its rotations near BP lie on one smooth curve germ (at most one branch). At the rhombohedron the axis is the screw's (1, 1, 1). Where the formula vanishes (right prisms, boxes) it says nothing: there the motion through BP is a plane of rotations (P02, P03).",
                input.tangent_shapes.len() + seeded.len(),
                seeded.len()
            ),
            obligations,
        )
        .with_facts(facts),
    )
}

/// P05 at `input.generic`: the first-order analysis (at most one motion
/// through BP, a smooth germ tangent to the formula's axis; rank A = 3 at
/// BP, a unique translation), then [`curve::curve_at_bp`]: the curve
/// through BP exists (a saturation) and its degree is decided by a Hilbert
/// polynomial and a projection. Proved when the degree is
/// `input.curve_degree`, corrected (with the computed degree) when it is
/// another, open when the bounds do not meet, refuted when a step of the
/// existence fails.
pub fn p05<Q: RationalField>(coeff: Q, input: &Input) -> Result<ClaimResult> {
    let start = Instant::now();
    let mut model = manifold::linear_model_for(&input.generic.mechanism()?, coeff.clone())?;
    if let Some(row) = input.generic_flipped_c {
        if row >= model.rows.len() {
            return Err(Error::Unsupported { what: format!("P05: no row {row} of [A|c] to flip") });
        }
        model = model.with_flipped_c(row);
    }
    let c = curve::curve_of_model(&model, &input.generic)?;
    p05_with(coeff, input, &c, start.elapsed().as_secs_f64())
}

/// P05 on the curve argument `c` already computed at `input.generic`
/// (`seconds` it took; the tests share one): the first-order obligations,
/// then those of `c`, and the verdict of [`p05`].
pub fn p05_with<Q: RationalField>(coeff: Q, input: &Input, c: &curve::CurveAtBp, seconds: f64) -> Result<ClaimResult> {
    let k = coeff.clone();
    let start = Instant::now();
    let shape = &input.generic;
    let f = first_order(coeff.clone(), shape, input.formula)?;
    let hp = |h: &crate::poly::groebner::hilbert::HilbertSeries| {
        h.polynomial_text().unwrap_or_else(|| "none (unit ideal or dimension past 1)".into())
    };
    let mut obligations = vec![
        Obligation::check(
            format!(
                "{}: the rotations near BP lie on one smooth curve germ tangent to {} (two independent linear initial forms, every initial form zero on that line), the formula's axis",
                shape.0,
                f.cone_text(&k)
            ),
            f.tangent_is_formula(&k),
        ),
        Obligation::check(
            format!("{}: rank A = 3 at BP (a motion through BP has a unique translation near BP)", shape.0),
            f.rank_a_at_bp == 3,
        ),
        Obligation::check(
            format!(
                "the minors' common factor {} is nonzero at BP (dividing it out keeps their zero set near BP; J = the minors divided by it)",
                c.common_factor
            ),
            c.common_factor_off_bp,
        ),
        Obligation::check(
            format!(
                "every element of the basis of J : x^∞ (Bayer: grevlex with x last, Hilbert polynomial {}) vanishes at BP, which has x = 0: a component of positive dimension passes through BP; with the germ above, exactly one, a curve C, smooth and real at BP",
                hp(&c.saturation)
            ),
            c.saturation_at_bp,
        ),
    ];
    let support = obligations.iter().all(|o| o.checked());
    let bounds = c.degree_bounds();
    obligations.push(Obligation::check(
        format!(
            "S' = (J : x^∞) : w^∞ (w = 1 at BP, so C lies on V(S')) is a curve of Hilbert polynomial {}; the centre (0 : 0 : 1 : 0) is off V(S'); the elimination ideal S' ∩ Q[w, x, z] has {} generator(s), of degree {}, factored into irreducibles over Q (proved: {}) of degrees {}; exactly one, simple, vanishes at π(BP) = (1 : 0 : 0)",
            hp(&c.curve),
            c.eliminant_generators,
            c.eliminant_degree,
            c.factors_irreducible,
            if c.factors.is_empty() { "none".to_string() } else { c.factors_text() }
        ),
        bounds.is_some(),
    ));
    let degree = c.degree();
    if let Some((lo, hi)) = bounds {
        obligations.push(Obligation::check(
            format!(
                "the bounds on deg C meet: deg C ≥ deg π(C) = {lo} (the factor at π(BP), irreducible, C the only component through BP), deg C ≤ {} − {} = {hi} (the other factors' curves, covered by the other components)",
                c.curve.degree().unwrap_or(0),
                c.factors.iter().filter(|f| !f.at_bp).map(|f| f.degree).sum::<u64>()
            ),
            lo == hi,
        ));
    }
    let decided = support && degree.is_some();
    let printed = if !support { Some(false) } else { degree.map(|d| d == input.curve_degree) };
    let finding = match (support, degree) {
        (false, _) => format!(
            "Refuted at {}: a step of the existence of a single curve of rotations through BP fails (the obligations below).",
            shape.0
        ),
        (true, None) => format!(
            "Open. At the generic parallelepiped {} exactly one curve of rotations C passes through BP, smooth and real there, tangent to the formula's axis {}, with a unique translation near BP (proved below); its degree is not decided (the projection argument does not apply or its bounds do not meet).",
            shape.0,
            vector_text(&k, &f.formula)
        ),
        (true, Some(d)) => format!(
            "{}At the generic parallelepiped {} exactly one curve of rotations passes through BP: smooth and real there, tangent to the formula's axis {}, of degree {d}, with a unique translation near BP.",
            if d == input.curve_degree { String::new() } else { format!("Corrected: the degree is {d}, not {}. ", input.curve_degree) },
            shape.0,
            vector_text(&k, &f.formula)
        ),
    };
    let mut facts = vec![
        Fact::new("Hilbert polynomial of J : x^∞ (all the curves of V(J) not inside x = 0)", hp(&c.saturation)),
        Fact::new("Hilbert polynomial of (J : x^∞) : w^∞", hp(&c.curve)),
        Fact::new("degrees of the irreducible factors of the eliminant", c.factors_text()),
    ];
    if let Some((lo, hi)) = bounds {
        facts.push(Fact::new("bounds on the degree of the curve through BP", format!("{lo} ≤ deg C ≤ {hi}")));
    }
    Ok(ClaimResult::new(
        "P05",
        decide(printed, decided),
        "first-order analysis at BP; exactly over Q: the saturations J : x^∞ and : w^∞ (Bayer), their Hilbert polynomials, and the factored projection to Q[w, x, z]",
        Exactness::Exact,
        seconds + start.elapsed().as_secs_f64(),
        finding,
        obligations,
    )
    .with_facts(facts))
}

/// P06: the exact sweeps of `input.sweeps` (at rational s, not a proof
/// over Q(s)) of the first-order cone at BP.
pub fn p06<Q: RationalField>(coeff: Q, input: &Input) -> Result<ClaimResult> {
    let k = coeff.clone();
    let start = Instant::now();
    let mut obligations = Vec::new();
    let mut facts = Vec::new();
    for sw in &input.sweeps {
        let mut kinds: Vec<(String, &str, String)> = Vec::new();
        let mut consistent = true;
        for s in &sw.values {
            let shape = sw.at(s);
            let f = first_order(coeff.clone(), &shape, input.formula)?;
            let formula_zero = f.formula.iter().all(|c| k.is_zero(c));
            // What the formula predicts: its line where it is nonzero.
            // Where it vanishes: a plane of axes must be orthogonal to
            // the one edge vector orthogonal to the other two (a right
            // prism, P02); otherwise nothing to compare (recorded).
            let lateral = lateral_edges(&k, &shape.edges()?);
            let plane_ok = match &f.cone {
                Cone::Plane(n) => lateral.len() == 1 && parallel(&k, n, &lateral[0]),
                _ => true,
            };
            consistent &= f.vanish_at_bp && (formula_zero || f.tangent_is_formula(&k)) && plane_ok;
            kinds.push((s.clone(), f.cone_kind(), f.cone_text(&k) + if formula_zero { " (formula zero)" } else { "" }));
        }
        let changes: Vec<String> = kinds
            .windows(2)
            .filter(|w| w[0].1 != w[1].1)
            .map(|w| format!("between s = {} ({}) and s = {} ({})", w[0].0, w[0].1, w[1].0, w[1].1))
            .collect();
        obligations.push(Obligation::check(
            format!(
                "sweep at s = {} of {}, not a proof over Q(s): every minor vanishes at BP; where the formula is nonzero the first-order cone is its line, and where the cone is a plane its normal is the edge vector orthogonal to the other two",
                sw.values.join(", "),
                sw.name
            ),
            consistent,
        ));
        facts.push(Fact::new(
            format!("{}: first-order cone at BP", sw.name),
            kinds.iter().map(|(s, _, c)| format!("s = {s}: {c}")).collect::<Vec<_>>().join("; "),
        ));
        facts.push(Fact::new(
            format!("{}: where the kind of the cone changes (between the values swept)", sw.name),
            if changes.is_empty() { "nowhere".to_string() } else { changes.join("; ") },
        ));
    }
    let ok = obligations.iter().all(|o| o.checked());
    Ok(
        ClaimResult::new(
            "P06",
            decide(Some(ok), false),
            "exact sweeps at rational s of the first-order cone at BP (sweep at s = ..., not a proof over Q(s))",
            Exactness::Exact,
            start.elapsed().as_secs_f64(),
            "Along the shear of the cube t = (s, 0, 2) and along v = (s, 3, 0) from the generic shape, at the values of s swept (sweep at s = ..., not a proof over Q(s)): the first-order cone at BP is the formula's line wherever the formula is nonzero, and the plane orthogonal to the lateral edge at the right prisms; the facts list the cone at each s and where its kind changes (on the shear: only at the cube s = 0, where no minor has a linear initial form).",
            obligations,
        )
        .with_facts(facts),
    )
}

/// The statements of P01–P06 (data/PARALLELEPIPED_CLAIMS.md), for the text
/// report.
pub const STATEMENTS: [(&str, &str); 6] = [
    ("P01", "the rhombohedron's motion through BP is a screw about its three-fold axis"),
    ("P02", "a right prism keeps a plane of rotations through BP and a half-turn with a plane of translations"),
    ("P03", "the box is the orthogonal case (the box pipeline's components)"),
    (
        "P04",
        "the motion through BP is tangent to (u.v)(u.t) vxt + (v.u)(v.t) txu + (t.u)(t.v) uxv, at the shapes analysed",
    ),
    ("P05", "the generic parallelepiped has one curve of rotations of degree 13 through BP with a unique translation"),
    ("P06", "sweeps of the first-order cone at BP along two one-parameter families (at rational s)"),
];

/// The binary `parallelepiped-claims`: its command line, text and JSON
/// ([`crate::proof::side`], shared with the other side claims).
pub const CLAIMS: SideClaims = SideClaims {
    binary: "parallelepiped-claims",
    about: "Decide the parallelepiped claims P01-P06 of data/PARALLELEPIPED_CLAIMS.md.",
    heading: "parallelepiped claims (data/PARALLELEPIPED_CLAIMS.md; issue #23 item 4), family parallelepiped",
    family: "parallelepiped",
    noun: "parallelepiped claims",
    statements: &STATEMENTS,
    claim_help: "P01-P03 (case analyses over Q) take most of the time.",
};

/// The whole `main` of the proof binary `parallelepiped-claims` on its arguments
/// ([`SideClaims::main`]): exit status 0 when every obligation checked
/// (open claims included), 1 when one failed, 2 on a bad argument or an
/// internal error.
pub fn main_with_args(args: &[String]) -> i32 {
    CLAIMS.main(args, &|backend, only| {
        let input = Input { only, ..Input::paper() };
        match backend {
            crate::proof::Backend::Malachite => run_in(QMal, &input),
            crate::proof::Backend::Num => run_in(crate::field::QNum, &input),
        }
    })
}
