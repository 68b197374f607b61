//! Proof family `convexity`: claim C22 (Conclusions, Section 5) — at the end
//! of a type 3 rotation the assembly is an "octahedral" TF configuration,
//! "absolutely convex, hence face stable", with the mass centres "at extreme
//! displacement".
//!
//! Each part is decided from the exact TF poses of the catalog
//! ([`crate::mechanism::poses::catalog`]), in K = Q(√2, √3):
//!
//! * the convex hull of the eight vertices P1..P4, Q'1..Q'4: the distinct
//!   points, the facets (supporting planes through three non-collinear
//!   points with every other point on one closed side), the hull vertices
//!   (points on at least three facets), the edges (vertex pairs on two common
//!   facets), and the polyhedron named by its face sizes and vertex degrees
//!   — every predicate an exact orientation determinant
//!   det(b − a, c − a, d − a) signed in K, no floating point;
//! * convexity: every distinct point is a hull vertex, and the solid union of
//!   the two tetrahedra is the hull (a face plane separates them and the
//!   hull volume is the sum of their volumes); face stability: the common
//!   mass centre (b/2, equal frame masses) projects strictly inside every
//!   facet;
//! * extremality: |b|² along the type 3 closed form b = B(s)/D(s) has the
//!   derivative numerator h = (B·B)'·D − 2(B·B)·D' (over D³); by Sturm's
//!   theorem h has no root in (−1/3, 0) or (0, 1/3) and D none in
//!   [−1/3, 1/3], so |b| is monotone on each half of the physical range
//!   and its maximum is at s = ±1/3, the TF.
//!
//! Canonical form of the data: points in the order P1..P4, Q'1..Q'4 (the
//! first label of a distinct point names it), facets as sorted index sets
//! in lexicographic order.

use super::exact_claim as result;
use crate::error::{Error, Result};
use crate::field::biquad::{Biquad, Elem};
use crate::field::{Field, QMal, RationalField, Ring};
use crate::mechanism::frames::Frame;
use crate::mechanism::labels::{PoseId, Target};
use crate::mechanism::poses::catalog::{self, Catalog, Entry};
use crate::mechanism::poses::geometry::{corner, Point};
use crate::mechanism::poses::PoseClass;
use crate::mechanism::rotation::RotationModel;
use crate::mechanism::{cross3, dot3, sub3};
use crate::poly::{dense, Poly, PolyRing};
use crate::proof::family::{FamilyOutcome, Formula};
use crate::proof::verdict::{decide, ClaimResult, Obligation};
use serde::Serialize;
use std::cmp::Ordering;
use std::time::Instant;

/// The exact convex hull of a finite point set of K³.
#[derive(Clone, Debug)]
pub struct Hull<Q: RationalField> {
    /// The distinct points, in first-occurrence order.
    pub points: Vec<Point<Q>>,
    /// For each distinct point, the labels of the input points at it.
    pub labels: Vec<Vec<String>>,
    /// The facets: the sorted indices of the points on each supporting plane.
    pub facets: Vec<Vec<usize>>,
    /// The facets' vertices in cyclic order (hull vertices only).
    pub polygons: Vec<Vec<usize>>,
    /// The hull vertices (points on at least three facets), sorted.
    pub vertices: Vec<usize>,
    /// The edges: pairs of hull vertices on two common facets, sorted.
    pub edges: Vec<(usize, usize)>,
}

/// The sign of det(b − a, c − a, d − a) (positive: d on the side of the
/// normal (b − a) × (c − a)).
pub fn orient<Q: RationalField>(f: &Biquad<Q>, a: &Point<Q>, b: &Point<Q>, c: &Point<Q>, d: &Point<Q>) -> Ordering {
    let k = f.k();
    let n = cross3(k, &sub3(k, b, a), &sub3(k, c, a));
    f.sign(&dot3(k, &n, &sub3(k, d, a)))
}

/// det(b − a, c − a, d − a) itself (six times a signed tetrahedron volume).
fn det<Q: RationalField>(f: &Biquad<Q>, a: &Point<Q>, b: &Point<Q>, c: &Point<Q>, d: &Point<Q>) -> Elem<Q> {
    let k = f.k();
    dot3(k, &cross3(k, &sub3(k, b, a), &sub3(k, c, a)), &sub3(k, d, a))
}

fn abs<Q: RationalField>(f: &Biquad<Q>, x: &Elem<Q>) -> Elem<Q> {
    if f.sign(x) == Ordering::Less {
        f.k().neg(x)
    } else {
        x.clone()
    }
}

impl<Q: RationalField> Hull<Q> {
    /// The hull of labelled points. Errors ([`Error::Unsupported`]) when
    /// the points are coplanar (no three-dimensional hull).
    pub fn new(f: &Biquad<Q>, input: &[(String, Point<Q>)]) -> Result<Self> {
        let k = f.k();
        let mut points: Vec<Point<Q>> = Vec::new();
        let mut labels: Vec<Vec<String>> = Vec::new();
        for (name, p) in input {
            match points.iter().position(|x| x == p) {
                Some(i) => labels[i].push(name.clone()),
                None => {
                    points.push(p.clone());
                    labels.push(vec![name.clone()]);
                }
            }
        }
        let n = points.len();
        let mut facets: Vec<Vec<usize>> = Vec::new();
        let mut normals: Vec<(usize, usize, usize, Ordering)> = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                for l in j + 1..n {
                    let nrm = cross3(k, &sub3(k, &points[j], &points[i]), &sub3(k, &points[l], &points[i]));
                    if nrm.iter().all(|c| k.is_zero(c)) {
                        continue;
                    }
                    let signs: Vec<Ordering> =
                        (0..n).map(|m| orient(f, &points[i], &points[j], &points[l], &points[m])).collect();
                    let pos = signs.contains(&Ordering::Greater);
                    let neg = signs.contains(&Ordering::Less);
                    if pos && neg || !pos && !neg {
                        continue;
                    }
                    let on: Vec<usize> = (0..n).filter(|&m| signs[m] == Ordering::Equal).collect();
                    if !facets.contains(&on) {
                        facets.push(on);
                        // The interior side: the sign of the points off the plane.
                        normals.push((i, j, l, if pos { Ordering::Greater } else { Ordering::Less }));
                    }
                }
            }
        }
        if facets.is_empty() {
            return Err(Error::Unsupported { what: "the convex hull of coplanar points".into() });
        }
        let mut order: Vec<usize> = (0..facets.len()).collect();
        order.sort_by(|a, b| facets[*a].cmp(&facets[*b]));
        let facets: Vec<Vec<usize>> = order.iter().map(|&i| facets[i].clone()).collect();
        let normals: Vec<_> = order.iter().map(|&i| normals[i]).collect();
        let vertices: Vec<usize> = (0..n).filter(|v| facets.iter().filter(|fc| fc.contains(v)).count() >= 3).collect();
        let mut edges = Vec::new();
        for (a, &u) in vertices.iter().enumerate() {
            for &v in &vertices[a + 1..] {
                if facets.iter().filter(|fc| fc.contains(&u) && fc.contains(&v)).count() >= 2 {
                    edges.push((u, v));
                }
            }
        }
        // Cyclic order of each facet's vertices: a fan from the first,
        // sorted by the exact in-plane orientation about the outward normal.
        let polygons = facets
            .iter()
            .zip(&normals)
            .map(|(fc, &(i, j, l, inside))| {
                let vs: Vec<usize> = fc.iter().copied().filter(|v| vertices.contains(v)).collect();
                let nrm = cross3(k, &sub3(k, &points[j], &points[i]), &sub3(k, &points[l], &points[i]));
                // Outward normal: away from the interior side.
                let out = if inside == Ordering::Greater { nrm.map(|c| k.neg(&c)) } else { nrm };
                let v0 = vs[0];
                let tip: Point<Q> = std::array::from_fn(|c| k.add(&points[v0][c], &out[c]));
                let mut rest = vs[1..].to_vec();
                rest.sort_by(|a, b| orient(f, &points[v0], &points[*a], &points[*b], &tip).reverse());
                let mut poly = vec![v0];
                poly.extend(rest);
                poly
            })
            .collect();
        Ok(Hull { points, labels, facets, polygons, vertices, edges })
    }

    /// The name of a distinct point (its labels joined by `=`).
    pub fn name(&self, i: usize) -> String {
        self.labels[i].join("=")
    }

    /// Face sizes (sorted) and vertex degrees (sorted).
    pub fn signature(&self) -> (Vec<usize>, Vec<usize>) {
        let mut sizes: Vec<usize> = self.polygons.iter().map(|p| p.len()).collect();
        sizes.sort_unstable();
        let mut degrees: Vec<usize> =
            self.vertices.iter().map(|v| self.edges.iter().filter(|(a, b)| a == v || b == v).count()).collect();
        degrees.sort_unstable();
        (sizes, degrees)
    }

    /// The polyhedron, by its combinatorial type (face sizes and vertex
    /// degrees).
    pub fn polyhedron(&self) -> Polyhedron {
        let (sizes, degrees) = self.signature();
        let tri = sizes.iter().all(|&s| s == 3);
        match (self.vertices.len(), self.facets.len(), tri) {
            (4, 4, true) => Polyhedron::Tetrahedron,
            (5, 6, true) if degrees == [3, 3, 4, 4, 4] => Polyhedron::TriangularBipyramid,
            (6, 8, true) if degrees.iter().all(|&d| d == 4) => Polyhedron::Octahedron,
            (8, 6, false) if sizes.iter().all(|&s| s == 4) && degrees.iter().all(|&d| d == 3) => {
                Polyhedron::QuadrilateralHexahedron
            }
            (v, fc, _) => Polyhedron::Other { vertices: v, edges: self.edges.len(), faces: fc },
        }
    }

    /// Six times the hull volume: the facets' fans coned from the mean of
    /// the hull vertices (an interior point).
    pub fn volume6(&self, f: &Biquad<Q>) -> Result<Elem<Q>> {
        let k = f.k();
        let nv = f.int(self.vertices.len() as i64);
        let c: Point<Q> = std::array::from_fn(|i| {
            let s = self.vertices.iter().fold(k.zero(), |acc, &v| k.add(&acc, &self.points[v][i]));
            k.div(&s, &nv).unwrap_or_else(|_| k.zero())
        });
        let mut vol = k.zero();
        for poly in &self.polygons {
            for w in poly[1..].windows(2) {
                let d = det(f, &c, &self.points[poly[0]], &self.points[w[0]], &self.points[w[1]]);
                vol = k.add(&vol, &abs(f, &d));
            }
        }
        Ok(vol)
    }

    /// The facets on which a body of mass centre `g` rests stably: `g`
    /// projects strictly inside the facet polygon.
    pub fn stable_facets(&self, f: &Biquad<Q>, g: &Point<Q>) -> Vec<usize> {
        let k = f.k();
        (0..self.polygons.len())
            .filter(|&fi| {
                let poly = &self.polygons[fi];
                let p = |i: usize| &self.points[poly[i % poly.len()]];
                // In-plane normal direction: from the first three polygon vertices.
                let nrm = cross3(k, &sub3(k, p(1), p(0)), &sub3(k, p(2), p(0)));
                let signs: Vec<Ordering> = (0..poly.len())
                    .map(|i| {
                        let tip: Point<Q> = std::array::from_fn(|c| k.add(&p(i)[c], &nrm[c]));
                        orient(f, p(i), p(i + 1), &tip, g)
                    })
                    .collect();
                signs.iter().all(|s| *s == signs[0]) && signs[0] != Ordering::Equal
            })
            .collect()
    }
}

/// The eight labelled vertices P1..P4, Q'1..Q'4 of a pose.
pub fn labelled_vertices<Q: RationalField>(f: &Biquad<Q>, q: &[Point<Q>; 4]) -> Vec<(String, Point<Q>)> {
    let mut v: Vec<(String, Point<Q>)> = (1..=4).map(|i| (format!("P{i}"), corner(f, Frame::P, i))).collect();
    v.extend(q.iter().enumerate().map(|(i, p)| (format!("Q{}", i + 1), p.clone())));
    v
}

/// The combinatorial type of a convex hull (C22 asks whether the TF
/// configuration is "octahedral"). Displayed by name: `tetrahedron`,
/// `triangular bipyramid`, `octahedron`, `quadrilateral hexahedron`, or
/// `polyhedron with V vertices, E edges, F faces`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Polyhedron {
    /// Four triangles.
    Tetrahedron,
    /// Six triangles, vertex degrees 3, 3, 4, 4, 4.
    TriangularBipyramid,
    /// Eight triangles, every vertex of degree 4.
    Octahedron,
    /// Six quadrilaterals, every vertex of degree 3 (a cube's type).
    QuadrilateralHexahedron,
    /// Any other hull, by its counts.
    Other {
        /// V.
        vertices: usize,
        /// E.
        edges: usize,
        /// F.
        faces: usize,
    },
}

impl std::fmt::Display for Polyhedron {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Polyhedron::Tetrahedron => f.write_str("tetrahedron"),
            Polyhedron::TriangularBipyramid => f.write_str("triangular bipyramid"),
            Polyhedron::Octahedron => f.write_str("octahedron"),
            Polyhedron::QuadrilateralHexahedron => f.write_str("quadrilateral hexahedron"),
            Polyhedron::Other { vertices, edges, faces } => {
                write!(f, "polyhedron with {vertices} vertices, {edges} edges, {faces} faces")
            }
        }
    }
}

/// What the first two parts of C22 find at one configuration.
#[derive(Clone, Debug)]
pub struct Shape<Q: RationalField> {
    /// The number of distinct points among the eight vertices.
    pub distinct: usize,
    /// The polyhedron of the hull.
    pub polyhedron: Polyhedron,
    /// (V, E, F) of the hull.
    pub counts: (usize, usize, usize),
    /// Every distinct point is a hull vertex.
    pub strictly_convex: bool,
    /// A face plane of one tetrahedron separates the two (closed sides).
    pub separated: bool,
    /// 6·vol(hull) and 6·vol(P) + 6·vol(Q').
    pub volumes: (Elem<Q>, Elem<Q>),
    /// The union of the two solid tetrahedra is the hull.
    pub union_is_hull: bool,
    /// The facets on which the assembly rests stably.
    pub stable: Vec<usize>,
    /// Squared lengths of the hull edges, distinct values.
    pub edge_lengths2: Vec<Elem<Q>>,
    /// The hull itself.
    pub hull: Hull<Q>,
}

/// Decide the hull-based parts at the configuration P ∪ Q' with moved
/// vertices `q` and common mass centre `g`.
pub fn shape<Q: RationalField>(f: &Biquad<Q>, q: &[Point<Q>; 4], g: &Point<Q>) -> Result<Shape<Q>> {
    let k = f.k();
    let pts = labelled_vertices(f, q);
    let hull = Hull::new(f, &pts)?;
    let p: Vec<Point<Q>> = (1..=4).map(|i| corner(f, Frame::P, i)).collect();
    let tet6 = |t: &[Point<Q>]| abs(f, &det(f, &t[0], &t[1], &t[2], &t[3]));
    let sum = k.add(&tet6(&p), &tet6(q));
    let vol = hull.volume6(f)?;
    // A face plane of P (or of Q') with P on one closed side and Q' on the other.
    let faces = [[0, 1, 2, 3], [0, 1, 3, 2], [0, 2, 3, 1], [1, 2, 3, 0]];
    let separates = |a: &[Point<Q>], b: &[Point<Q>]| {
        faces.iter().any(|fc| {
            let s = |x: &Point<Q>| orient(f, &a[fc[0]], &a[fc[1]], &a[fc[2]], x);
            let own = s(&a[fc[3]]);
            own != Ordering::Equal && b.iter().all(|x| s(x) != own)
        })
    };
    let separated = separates(&p, q) || separates(q, &p);
    let mut lengths: Vec<Elem<Q>> = Vec::new();
    for (u, v) in &hull.edges {
        let d = sub3(k, &hull.points[*u], &hull.points[*v]);
        let l = dot3(k, &d, &d);
        if !lengths.contains(&l) {
            lengths.push(l);
        }
    }
    lengths.sort_by(|a, b| f.cmp(a, b));
    Ok(Shape {
        distinct: hull.points.len(),
        polyhedron: hull.polyhedron(),
        counts: (hull.vertices.len(), hull.edges.len(), hull.facets.len()),
        strictly_convex: hull.vertices.len() == hull.points.len(),
        separated,
        union_is_hull: separated && vol == sum,
        volumes: (vol, sum),
        stable: hull.stable_facets(f, g),
        edge_lengths2: lengths,
        hull,
    })
}

/// A univariate polynomial of a one-variable ring as dense coefficients.
fn to_dense<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Vec<Q::Elem> {
    let q = ring.coeff();
    let mut out: Vec<Q::Elem> = Vec::new();
    for (m, c) in p.terms() {
        let e = ring.exps(*m)[0] as usize;
        if out.len() <= e {
            out.resize(e + 1, q.zero());
        }
        out[e] = q.add(&out[e], c);
    }
    dense::trim(q, &mut out);
    out
}

/// The monotonicity of |b|² = B·B/D² along a one-parameter closed form on
/// [−end, end], by Sturm sequences of h = (B·B)'·D − 2(B·B)·D'.
#[derive(Clone, Debug)]
pub struct Extremality<Q: RationalField> {
    /// B·B, D and h as dense polynomials in s.
    pub bb: Vec<Q::Elem>,
    /// The denominator D.
    pub den: Vec<Q::Elem>,
    /// The derivative numerator h.
    pub h: Vec<Q::Elem>,
    /// Roots of h in (−end, 0) and in (0, end).
    pub critical: (usize, usize),
    /// Roots of D in [−end, end].
    pub poles: usize,
    /// The sign of d|b|²/ds at −end/2 and at end/2.
    pub slopes: (Ordering, Ordering),
    /// |b|² at s = end.
    pub at_end: Q::Elem,
}

impl<Q: RationalField> Extremality<Q> {
    /// Whether |b| is largest exactly at s = ±end and smallest at s = 0.
    pub fn maximal_at_ends(&self) -> bool {
        self.critical == (0, 0) && self.poles == 0 && self.slopes == (Ordering::Less, Ordering::Greater)
    }
}

/// |b|² along the translation B/D of a one-parameter motion, over [−end, end].
pub fn extremality<Q: RationalField>(
    ring: &PolyRing<Q>,
    b_num: &[Poly<Q::Elem>; 3],
    b_den: &Poly<Q::Elem>,
    end: &Q::Elem,
) -> Result<Extremality<Q>> {
    let q = ring.coeff();
    let b: Vec<Vec<Q::Elem>> = b_num.iter().map(|p| to_dense(ring, p)).collect();
    let bb = b.iter().fold(Vec::new(), |acc, p| dense::add(q, &acc, &dense::mul(q, p, p)));
    let den = to_dense(ring, b_den);
    let two = q.from_i64(2);
    let h = dense::sub(
        q,
        &dense::mul(q, &dense::derivative(q, &bb), &den),
        &dense::scale(q, &dense::mul(q, &bb, &dense::derivative(q, &den)), &two),
    );
    let zero = q.zero();
    let neg_end = q.neg(end);
    let half = q.div(end, &two)?;
    let neg_half = q.neg(&half);
    let sturm = dense::sturm_sequence(q, &h);
    // Roots in the open intervals: (a, b] minus a root at b itself.
    let open = |a: &Q::Elem, b: &Q::Elem| {
        let n = dense::count_roots(q, &sturm, a, b);
        n - usize::from(dense::sign_at(q, &h, b) == Ordering::Equal && n > 0)
    };
    let critical = (open(&neg_end, &zero), open(&zero, end));
    let poles = dense::count_real_roots(q, &den, &neg_end, end)
        + usize::from(dense::sign_at(q, &den, &neg_end) == Ordering::Equal);
    // d|b|²/ds = h/D³ has the sign of h·D.
    let slope = |x: &Q::Elem| {
        let s = dense::sign_at(q, &h, x);
        match dense::sign_at(q, &den, x) {
            Ordering::Less => s.reverse(),
            _ => s,
        }
    };
    let slopes = (slope(&neg_half), slope(&half));
    let d_end = dense::eval(q, &den, end);
    let at_end = q.div(&dense::eval(q, &bb, end), &q.mul(&d_end, &d_end))?;
    Ok(Extremality { bb, den, h, critical, poles, slopes, at_end })
}

/// The TF entries reached from BP (the catalog's poses at s = ±1/3).
fn tf_entries<Q: RationalField>(cat: &Catalog<Q>) -> Vec<&Entry<Q>> {
    cat.of_class(PoseClass::Tf).filter(|e| e.pose.origin == crate::mechanism::labels::Origin::Bp).collect()
}

/// The mass centre of the assembly: the mean of the two frame centroids
/// (0 for P, b for Q'), equal masses.
fn mass_centre<Q: RationalField>(f: &Biquad<Q>, b: &Point<Q>) -> Point<Q> {
    let half = f.ratio(1, 2);
    std::array::from_fn(|c| f.k().mul(&b[c], &half))
}

/// The perturbable inputs of the family (see [`run_with`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// How a quaternion gives a rotation (the Euler–Rodrigues matrix; a
    /// flipped sign only in the mutation tests): the catalog's TF poses and
    /// the type 3 closed forms are computed with it.
    pub rotation: RotationModel,
}

impl Input {
    /// The paper's inputs.
    pub fn paper() -> Self {
        Input { rotation: RotationModel::EULER_RODRIGUES }
    }
    /// These inputs with the rotation model `rotation`.
    pub fn with_rotation(self, rotation: RotationModel) -> Self {
        let _ = self;
        Input { rotation }
    }
}

fn c22<Q: RationalField + 'static>(
    q: Q,
    input: &Input,
    formulas: &mut Vec<Formula>,
    data: &mut Option<ConvexityData>,
) -> Result<ClaimResult> {
    let start = Instant::now();
    let cat = catalog::cube_catalog_model(q.clone(), input.rotation)?;
    let f = cat.field.clone();
    let k = f.k();
    let sys = crate::mechanism::constraints::derive_for(
        &crate::mechanism::linkage::Mechanism::cube().with_rotation(input.rotation),
        q.clone(),
    )?;
    let tfs = tf_entries(cat);
    let mut ob = Vec::new();
    ob.push(Obligation::check(
        format!("the catalog holds {} TF poses from BP, every one satisfying the twelve constraints", tfs.len()),
        tfs.len() == 8 && tfs.iter().all(|e| e.analysis.satisfied(|v| v.is_empty())),
    ));
    let shapes: Vec<Shape<Q>> =
        tfs.iter().map(|e| shape(&f, &e.pose.vertices, &mass_centre(&f, &e.pose.b))).collect::<Result<_>>()?;
    let first = shapes.first().ok_or_else(|| Error::Unsupported { what: "C22 needs the TF poses".into() })?;
    let same = shapes
        .iter()
        .all(|s| s.polyhedron == first.polyhedron && s.counts == first.counts && s.distinct == first.distinct);
    ob.push(Obligation::check(
        format!(
            "at every TF the eight vertices are {} distinct points whose hull is a {} (V, E, F) = {:?}, V − E + F = 2",
            first.distinct, first.polyhedron, first.counts
        ),
        same && first.counts.0 + first.counts.2 == first.counts.1 + 2,
    ));
    // Part 1: octahedral?
    let octahedral = shapes.iter().all(|s| s.polyhedron == Polyhedron::Octahedron);
    let bipyramid = shapes.iter().all(|s| s.polyhedron == Polyhedron::TriangularBipyramid);
    let equilateral = shapes.iter().all(|s| s.edge_lengths2.len() == 1);
    ob.push(Obligation::check(
        format!(
            "part 1 (octahedral): the hull has {} faces, not the 8 of an octahedron; it is a {} with all {} edges of squared length {}",
            first.counts.2,
            first.polyhedron,
            first.counts.1,
            first.edge_lengths2.iter().map(|l| f.text(l)).collect::<Vec<_>>().join(", ")
        ),
        !octahedral && bipyramid && equilateral,
    ));
    // Part 2: absolutely convex, hence face stable.
    let convex = shapes.iter().all(|s| s.strictly_convex && s.union_is_hull);
    ob.push(Obligation::check(
        format!(
            "part 2 (absolutely convex): every one of the {} distinct points is a hull vertex, a face plane separates the two tetrahedra, and 6·vol(hull) = {} = 6·vol(P) + 6·vol(Q'), so the solid assembly is its own convex hull",
            first.distinct,
            f.text(&first.volumes.0)
        ),
        convex,
    ));
    let stable = shapes.iter().all(|s| s.stable.len() == s.counts.2);
    ob.push(Obligation::check(
        format!(
            "part 2 (face stable): the mass centre b/2 projects strictly inside {} of the {} faces (resting on any face the assembly does not tip)",
            first.stable.len(),
            first.counts.2
        ),
        stable,
    ));
    // Part 3: |b| extreme at TF over the physical range s ∈ [−1/3, 1/3].
    let third = q.from_ratio(1, 3)?;
    let mut extreme = true;
    let mut agree = true;
    let mut example = None;
    for e in catalog::body_diagonals() {
        let (m, _) = crate::mechanism::motions::type_3(&sys, e)?;
        let x = extremality(&m.ring, &m.b_num, &m.b_den, &third)?;
        extreme &= x.maximal_at_ends();
        let tf = tfs.iter().find(|t| t.pose.name == PoseId::from_bp(Target::Tf(e)));
        agree &= tf.is_some_and(|t| t.pose.centroid_distance_squared(&f) == k.from_base(x.at_end.clone()));
        if example.is_none() {
            example = Some((m, x));
        }
    }
    let (m, x) = example.ok_or_else(|| Error::Unsupported { what: "no body diagonal".into() })?;
    let r = &m.ring;
    let from_dense = |p: &[Q::Elem]| -> Poly<Q::Elem> {
        p.iter().enumerate().fold(r.zero(), |acc, (i, c)| r.add(&acc, &r.scale(&r.pow(&r.gen(0), i as u64), c)))
    };
    let (h, den) = (from_dense(&x.h), from_dense(&x.den));
    formulas.push(Formula {
        name: format!("C22: d|b|²/ds along {} = h/D³", m.name),
        text: format!("h = {}, D = {}", r.fmt_elem(&h), r.fmt_elem(&den)),
        latex: format!("h = {}, \\quad D = {}", r.fmt_latex(&h), r.fmt_latex(&den)),
    });
    ob.push(Obligation::check(
        format!(
            "part 3 (extreme displacement): for all 8 body diagonals d|b|²/ds = h/D³ with h = {}, D = {}; h has no root in (−1/3, 0) or (0, 1/3) and D none in [−1/3, 1/3] (Sturm), |b|² decreases then increases, so it is largest exactly at s = ±1/3 (TF) and zero at BP",
            r.fmt_elem(&h),
            r.fmt_elem(&den)
        ),
        extreme,
    ));
    ob.push(Obligation::check(
        format!("|b|² of the closed form at s = 1/3 equals |b|² = {} of every catalog TF", q.fmt_elem(&x.at_end)),
        agree,
    ));
    // Negative controls: each part flips on a perturbed input.
    let tf = tfs[0];
    let mut moved = tf.pose.vertices.clone();
    let lone = (0..4).find(|i| !tf.analysis.coincident.iter().any(|(a, _)| *a == i + 1)).unwrap_or(0);
    // Q'(lone) pulled to the centre of the shared face: no longer a hull vertex, no bipyramid.
    let shared: Vec<usize> = (0..4).filter(|&i| i != lone).collect();
    let third_k = f.ratio(1, 3);
    let centre: Point<Q> = std::array::from_fn(|c| {
        let s = shared.iter().fold(k.zero(), |acc, &i| k.add(&acc, &moved[i][c]));
        k.mul(&s, &third_k)
    });
    let g = mass_centre(&f, &tf.pose.b);
    let outward: Point<Q> = std::array::from_fn(|c| k.sub(&moved[lone][c], &centre[c]));
    moved[lone] = std::array::from_fn(|c| k.add(&centre[c], &k.mul(&outward[c], &f.ratio(-1, 10))));
    let dented = shape(&f, &moved, &g)?;
    ob.push(Obligation::check(
        format!(
            "negative control: with Q{} moved just inside P (1/10 of the way past the shared face) the points are no longer in convex position ({} of {} on the hull) and the hull is a {}",
            lone + 1,
            dented.counts.0,
            dented.distinct,
            dented.polyhedron
        ),
        !dented.strictly_convex && dented.polyhedron != first.polyhedron,
    ));
    // A wrong translation B·(1 − 8s²) peaks inside the range.
    let s2 = r.mul(&r.gen(0), &r.gen(0));
    let damp = r.sub(&r.one(), &r.scale(&s2, &q.from_i64(8)));
    let wrong: [Poly<Q::Elem>; 3] = std::array::from_fn(|c| r.mul(&m.b_num[c], &damp));
    let w = extremality(r, &wrong, &m.b_den, &third)?;
    ob.push(Obligation::check(
        format!(
            "negative control: the wrong translation B·(1 − 8s²)/D has {} critical points in (0, 1/3), so its |b| is not extreme at TF",
            w.critical.1
        ),
        !w.maximal_at_ends(),
    ));
    let printed = octahedral && convex && stable && extreme;
    let correction = bipyramid && equilateral && convex && stable && extreme;
    let verdict = decide(Some(printed), correction);
    let hull = &first.hull;
    let faces: Vec<String> = hull
        .polygons
        .iter()
        .map(|p| format!("{{{}}}", p.iter().map(|&i| hull.name(i)).collect::<Vec<_>>().join(", ")))
        .collect();
    let hull_text = format!(
        "At each of the {} TF poses the eight vertices of P and Q' are {} distinct points ({}), and their exact convex hull is a {}: {} vertices, {} edges, {} faces ({}), edges of squared length {}.",
        tfs.len(),
        first.distinct,
        (0..hull.points.len()).map(|i| hull.name(i)).collect::<Vec<_>>().join(", "),
        first.polyhedron,
        first.counts.0,
        first.counts.1,
        first.counts.2,
        faces.join("; "),
        first.edge_lengths2.iter().map(|l| f.text(l)).collect::<Vec<_>>().join(", ")
    );
    let octa_text = if octahedral {
        "So the TF configuration is octahedral, as printed.".to_string()
    } else {
        format!(
            "So the TF configuration is not octahedral (an octahedron has 6 vertices and 8 faces) but a hexahedron with {} faces{}.",
            first.counts.2,
            if equilateral { ", all edges equal (the \"equilateral hexahedron\" of C16)" } else { "" }
        )
    };
    let convex_text = if convex {
        "It is absolutely convex: every point is a hull vertex, and the two solid tetrahedra, separated by a common face plane, fill the hull exactly (equal volumes).".to_string()
    } else {
        format!(
            "It is not absolutely convex: {} of {} points are hull vertices, union of the solids = hull: {}.",
            first.counts.0, first.distinct, first.union_is_hull
        )
    };
    let stable_text = format!(
        "The common mass centre b/2 projects strictly inside {} of the {} faces, so the assembly is {}face stable.",
        first.stable.len(),
        first.counts.2,
        if stable { "" } else { "not " }
    );
    let extreme_text = if extreme {
        format!("Along the type 3 closed form d|b|²/ds has no zero in the physical range s ∈ [−1/3, 1/3] other than s = 0 (BP), so |b|² is largest, {}, exactly at s = ±1/3 (TF): the mass centres are at extreme displacement.", q.fmt_elem(&x.at_end))
    } else {
        format!(
            "Along the type 3 closed form |b|² is not largest at TF ({} critical points inside the range).",
            x.critical.0 + x.critical.1
        )
    };
    let finding = format!("{hull_text} {octa_text} {convex_text} {stable_text} {extreme_text}");
    *data = Some(ConvexityData {
        pose: tf.pose.name.to_string(),
        polyhedron: first.polyhedron.to_string(),
        distinct_points: first.distinct,
        vertices: first.counts.0,
        edges: first.counts.1,
        faces: first.counts.2,
        points: (0..hull.points.len())
            .map(|i| HullPoint {
                name: hull.name(i),
                coordinates: hull.points[i].iter().map(|c| f.text(c)).collect(),
                on_hull: hull.vertices.contains(&i),
            })
            .collect(),
        facets: hull
            .polygons
            .iter()
            .enumerate()
            .map(|(fi, p)| Facet {
                vertices: p.iter().map(|&i| hull.name(i)).collect(),
                stable: first.stable.contains(&fi),
            })
            .collect(),
        parts: vec![
            Part { part: "octahedral", printed_holds: octahedral, found: first.polyhedron.to_string() },
            Part {
                part: "absolutely convex",
                printed_holds: convex,
                found: format!(
                    "{} of {} points on the hull; union of the solids = hull: {}",
                    first.counts.0, first.distinct, first.union_is_hull
                ),
            },
            Part {
                part: "face stable",
                printed_holds: stable,
                found: format!("stable on {} of {} faces", first.stable.len(), first.counts.2),
            },
            Part {
                part: "extreme displacement",
                printed_holds: extreme,
                found: format!("|b|^2 = {} at s = 1/3, the maximum over s in [-1/3, 1/3]", q.fmt_elem(&x.at_end)),
            },
        ],
    });
    Ok(result("C22", verdict, "exact hull in Q(√2, √3); Sturm count", start, finding, ob))
}

/// The exact convex hull of a TF configuration and the verdict on each
/// part of C22, as the reports show it (`verify --format json`, key
/// `convexity`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ConvexityData {
    /// The catalog name of the TF pose the hull is listed for.
    pub pose: String,
    /// The polyhedron the hull is (`triangular bipyramid`, …).
    pub polyhedron: String,
    /// Distinct points among the eight vertices.
    pub distinct_points: usize,
    /// Hull vertices, edges and faces.
    pub vertices: usize,
    /// Hull edges.
    pub edges: usize,
    /// Hull faces.
    pub faces: usize,
    /// The distinct points, exact coordinates, and whether each is a vertex.
    pub points: Vec<HullPoint>,
    /// The faces, by their vertices, and whether the assembly rests stably on each.
    pub facets: Vec<Facet>,
    /// Each part of C22 with whether it holds as printed.
    pub parts: Vec<Part>,
}

/// One distinct point of a TF configuration.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct HullPoint {
    /// Its vertex names (`P1=Q2`, …).
    pub name: String,
    /// Exact coordinates in Q(√2, √3), canonical text.
    pub coordinates: Vec<String>,
    /// Whether it is a vertex of the hull.
    pub on_hull: bool,
}

/// One face of the hull.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Facet {
    /// Its vertices, by name.
    pub vertices: Vec<String>,
    /// Whether the mass centre projects strictly inside it.
    pub stable: bool,
}

/// One part of C22.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Part {
    /// The part's words in the paper.
    pub part: &'static str,
    /// Whether it holds as printed.
    pub printed_holds: bool,
    /// What the computation found.
    pub found: String,
}

/// The family: C22, over malachite.
pub fn run() -> Result<FamilyOutcome> {
    run_with(&Input::paper())
}

/// The family on the inputs `input`, over malachite.
pub fn run_with(input: &Input) -> Result<FamilyOutcome> {
    run_on(QMal, input)
}

/// The family: C22 on the inputs `input`, with coefficients in `q` (either
/// backend; the report is the same text on both).
pub fn run_on<Q: RationalField + 'static>(q: Q, input: &Input) -> Result<FamilyOutcome> {
    let mut formulas = Vec::new();
    let mut data = None;
    let claims = vec![c22(q, input, &mut formulas, &mut data)?];
    let mut o = FamilyOutcome::new("convexity", claims, formulas);
    if let Some(d) = data {
        o.data.set_convexity(d)?;
    }
    Ok(o)
}
