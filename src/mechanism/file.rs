//! Mechanism files (issue #12): a user's mechanism as data, JSON or TOML,
//! read into the same [`Mechanism`] value the box constructor builds, so
//! that it goes through the same pipeline (`tetrapair components
//! --mechanism FILE`).
//!
//! The format (JSON; TOML the same keys):
//!
//! ```json
//! { "vertices": { "P1": ["1", "-1", "-1"], …, "Q4": ["-1", "-1", "-1"] },
//!   "pairs": ["P1P2|Q3Q4", "P1P3|Q2Q4", …] }
//! ```
//!
//! Coordinates are exact expressions of the engine's syntax (`"1/2"`,
//! `"3*2^-1"`) or integers; names and function calls (`"sqrt(2)"`) are
//! refused with a message: the pipeline is over Q. The file is validated,
//! each failure a typed [`MechanismFileError`] (exit status 2 in the
//! command line): eight vertices P1..P4, Q1..Q4; P not degenerate; the
//! tetrahedra congruent (|QiQj| = |PiPj|, so Pi ↦ Qi is an isometry); six
//! pairs using each edge of P and of Q once; paired edges coplanar in the
//! basic position. The pipeline's [`Mechanism`] is the box value, so a
//! valid file must finally be a box centred at the origin, Pi = (±a1, ±a2,
//! ±a3) with the sign pattern of [`Mechanism::boxed`], Qi = −Pi and the
//! complement pairing ([`MechanismFileError::NotABox`] otherwise).
//!
//! Canonical form: the [`MechanismFile`] keeps the vertices in the order
//! P1..P4, Q1..Q4 and the pairs sorted by (r, s).

use super::frames::EdgePair;
use super::Mechanism;
use crate::field::{Field, QMal};
use crate::poly::parse::Expr;
use crate::poly::{Order, PolyRing};
use malachite_q::Rational;

/// Why a mechanism file was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum MechanismFileError {
    /// The file could not be read.
    #[error("cannot read {path}: {error}")]
    Io {
        /// The path.
        path: String,
        /// The system's message.
        error: String,
    },
    /// Not valid JSON or TOML (by the file's extension: `.toml` is TOML,
    /// anything else JSON).
    #[error("{format} syntax: {error}")]
    Syntax {
        /// `JSON` or `TOML`.
        format: &'static str,
        /// The parser's message.
        error: String,
    },
    /// A key or value of the wrong shape.
    #[error("{what}")]
    Shape {
        /// What is wrong.
        what: String,
    },
    /// A vertex is missing.
    #[error("vertex {name} is missing (a mechanism has P1..P4 and Q1..Q4)")]
    MissingVertex {
        /// The vertex name.
        name: String,
    },
    /// A coordinate that is not an exact rational expression.
    #[error("{vertex} coordinate {index} (`{text}`): {error}")]
    Coordinate {
        /// The vertex.
        vertex: String,
        /// 1-based coordinate number.
        index: usize,
        /// The text given.
        text: String,
        /// Why.
        error: String,
    },
    /// The four vertices of P are coplanar.
    #[error("the tetrahedron P is degenerate: P1..P4 are coplanar")]
    Degenerate,
    /// Edge lengths differ: the tetrahedra are not congruent under Pi ↦ Qi.
    #[error("the tetrahedra are not congruent: |P{i}P{j}|² = {p} but |Q{i}Q{j}|² = {q}")]
    NotCongruent {
        /// First vertex index.
        i: usize,
        /// Second vertex index.
        j: usize,
        /// |PiPj|².
        p: String,
        /// |QiQj|².
        q: String,
    },
    /// A pair text that is not `PrPs|QtQu`, or a pairing that is not a
    /// bijection between the edges of P and of Q.
    #[error("pairing: {what}")]
    Pairing {
        /// What is wrong.
        what: String,
    },
    /// Paired edges that are not coplanar in the basic position.
    #[error("the paired edges {pair} are not coplanar in the basic position (det = {det})")]
    NotCoplanar {
        /// The pair `PrPs|QtQu`.
        pair: String,
        /// det[Ps − Pr, Qt − Pr, Qu − Pr].
        det: String,
    },
    /// A valid mechanism that is not a box of [`Mechanism::boxed`].
    #[error("not a box mechanism: {why}; the pipeline's mechanism is the box of Makai and Tarnai (Pi = (±a1, ±a2, ±a3) with P1 = (a1, -a2, -a3), P2 = (-a1, a2, -a3), P3 = (-a1, -a2, a3), P4 = (a1, a2, a3), Qi = -Pi, PrPs paired with the complementary QtQu)")]
    NotABox {
        /// What differs.
        why: String,
    },
}

/// A validated mechanism file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MechanismFile {
    /// P1..P4.
    pub p: [[Rational; 3]; 4],
    /// Q1..Q4.
    pub q: [[Rational; 3]; 4],
    /// The six pairs.
    pub pairs: Vec<EdgePair>,
    /// The box edge lengths (A, B, C) = 2·(a1, a2, a3).
    pub sizes: [Rational; 3],
}

impl MechanismFile {
    /// The pipeline's mechanism ([`Mechanism::boxed`] at [`Self::sizes`]),
    /// equal to the file's vertices and pairing (checked by [`parse`]).
    pub fn mechanism(&self) -> Mechanism {
        let [a, b, c] = self.sizes.clone();
        Mechanism::boxed(a, b, c).expect("validated: positive sizes")
    }
}

/// A mechanism file's contents as plain data, independent of the file
/// format: the front end reads JSON or TOML (`tetrapair components
/// --mechanism FILE`, in [`crate::cli`]) into this tree, and [`validate`]
/// checks it, so the mechanism layer holds no JSON.
#[derive(Clone, Debug, PartialEq)]
pub enum Datum {
    /// A string.
    Str(String),
    /// An integer.
    Int(i64),
    /// A floating-point number, as the file wrote it (refused: inexact).
    Float(String),
    /// A list.
    List(Vec<Datum>),
    /// A table of keys, in the file's order.
    Table(Vec<(String, Datum)>),
    /// Anything else (a boolean, a date), as text.
    Other(String),
}

impl Datum {
    fn table(&self) -> Option<&[(String, Datum)]> {
        match self {
            Datum::Table(t) => Some(t),
            _ => None,
        }
    }
    fn list(&self) -> Option<&[Datum]> {
        match self {
            Datum::List(l) => Some(l),
            _ => None,
        }
    }
    fn get<'a>(t: &'a [(String, Datum)], key: &str) -> Option<&'a Datum> {
        t.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }
    /// The value as the file wrote it (for messages).
    pub fn text(&self) -> String {
        match self {
            Datum::Str(s) => format!("{s:?}"),
            Datum::Int(i) => i.to_string(),
            Datum::Float(f) | Datum::Other(f) => f.clone(),
            Datum::List(l) => format!("[{}]", l.iter().map(Datum::text).collect::<Vec<_>>().join(", ")),
            Datum::Table(t) => {
                format!("{{{}}}", t.iter().map(|(k, v)| format!("{k}: {}", v.text())).collect::<Vec<_>>().join(", "))
            }
        }
    }
}

fn shape(what: impl Into<String>) -> MechanismFileError {
    MechanismFileError::Shape { what: what.into() }
}

/// One coordinate: an integer, or a string with an exact rational
/// expression.
fn coordinate(vertex: &str, index: usize, v: &Datum) -> Result<Rational, MechanismFileError> {
    let err =
        |text: String, error: String| MechanismFileError::Coordinate { vertex: vertex.into(), index, text, error };
    let text = match v {
        Datum::Str(s) => s.clone(),
        Datum::Int(n) => n.to_string(),
        Datum::Float(f) => {
            return Err(err(
                f.clone(),
                format!(
                "a float is inexact; write the number as a string: \"{f}\" (a decimal string is exact) or a fraction"
            ),
            ))
        }
        other => return Err(err(other.text(), "expected a string or an integer".into())),
    };
    let expr = Expr::parse(&text).map_err(|e| err(text.clone(), e.to_string()))?;
    if let Some(c) = expr.calls().first() {
        return Err(err(
            text.clone(),
            format!("`{}(…)` is not supported: coordinates must be rational (the pipeline works over Q)", c.name),
        ));
    }
    if let Some(n) = expr.names().first() {
        return Err(err(text.clone(), format!("the name `{n}`: coordinates must be numbers")));
    }
    let ring = PolyRing::new(QMal, &["t"], Order::Grevlex).map_err(|e| err(text.clone(), e.to_string()))?;
    let frac = expr.eval_fraction_with(&ring, &|_, _| None).map_err(|e| err(text.clone(), e.to_string()))?;
    let (Some(n), Some(d)) = (ring.as_constant(&frac.num), ring.as_constant(&frac.den)) else {
        return Err(err(text.clone(), "not a number".into()));
    };
    QMal.div(&n, &d).map_err(|e| err(text.clone(), e.to_string()))
}

type Point = [Rational; 3];

fn sub(a: &Point, b: &Point) -> Point {
    std::array::from_fn(|i| &a[i] - &b[i])
}

fn det(a: &Point, b: &Point, c: &Point) -> Rational {
    &a[0] * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
        + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0])
}

fn norm2(a: &Point) -> Rational {
    a.iter().map(|x| x * x).sum()
}

/// Parse `PrPs|QtQu` (r ≠ s, t ≠ u in 1..=4) into an edge pair with r < s,
/// t < u.
fn pair(text: &str) -> Result<EdgePair, MechanismFileError> {
    let bad =
        || MechanismFileError::Pairing { what: format!("`{text}` is not of the form PrPs|QtQu (r, s, t, u in 1..4)") };
    let compact: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    let (l, r) = compact.split_once('|').ok_or_else(bad)?;
    let edge = |s: &str, frame: char| -> Option<(usize, usize)> {
        let c: Vec<char> = s.chars().collect();
        if c.len() != 4 || c[0] != frame || c[2] != frame {
            return None;
        }
        let (i, j) = (c[1].to_digit(10)? as usize, c[3].to_digit(10)? as usize);
        ((1..=4).contains(&i) && (1..=4).contains(&j) && i != j).then_some((i.min(j), i.max(j)))
    };
    let (r_, s_) = edge(l, 'P').ok_or_else(bad)?;
    let (t_, u_) = edge(r, 'Q').ok_or_else(bad)?;
    Ok(EdgePair { r: r_, s: s_, t: t_, u: u_ })
}

/// Validate the contents of a mechanism file (see the module
/// documentation for the checks and their order).
pub fn validate(v: &Datum) -> Result<MechanismFile, MechanismFileError> {
    let obj = v.table().ok_or_else(|| shape("the file must be an object with `vertices` and `pairs`"))?;
    for (k, _) in obj {
        if !["vertices", "pairs", "name", "description"].contains(&k.as_str()) {
            return Err(shape(format!(
                "unknown key `{k}` (expected vertices, pairs, and optionally name, description)"
            )));
        }
    }
    let verts = Datum::get(obj, "vertices")
        .and_then(Datum::table)
        .ok_or_else(|| shape("`vertices` must be a table of P1..P4, Q1..Q4"))?;
    for (k, _) in verts {
        let ok = k.len() == 2 && (k.starts_with('P') || k.starts_with('Q')) && ("1"..="4").contains(&&k[1..]);
        if !ok {
            return Err(shape(format!("unknown vertex `{k}` (expected P1..P4, Q1..Q4)")));
        }
    }
    let point = |name: String| -> Result<Point, MechanismFileError> {
        let arr = Datum::get(verts, &name)
            .ok_or_else(|| MechanismFileError::MissingVertex { name: name.clone() })?
            .list()
            .ok_or_else(|| shape(format!("{name} must be a list of three coordinates")))?;
        if arr.len() != 3 {
            return Err(shape(format!("{name} has {} coordinates, not 3", arr.len())));
        }
        Ok([coordinate(&name, 1, &arr[0])?, coordinate(&name, 2, &arr[1])?, coordinate(&name, 3, &arr[2])?])
    };
    let mut p = Vec::new();
    let mut q = Vec::new();
    for i in 1..=4 {
        p.push(point(format!("P{i}"))?);
    }
    for i in 1..=4 {
        q.push(point(format!("Q{i}"))?);
    }
    let p: [Point; 4] = p.try_into().expect("four");
    let q: [Point; 4] = q.try_into().expect("four");
    if det(&sub(&p[1], &p[0]), &sub(&p[2], &p[0]), &sub(&p[3], &p[0])) == 0 {
        return Err(MechanismFileError::Degenerate);
    }
    for i in 0..4 {
        for j in i + 1..4 {
            let (lp, lq) = (norm2(&sub(&p[i], &p[j])), norm2(&sub(&q[i], &q[j])));
            if lp != lq {
                return Err(MechanismFileError::NotCongruent {
                    i: i + 1,
                    j: j + 1,
                    p: lp.to_string(),
                    q: lq.to_string(),
                });
            }
        }
    }
    let list = Datum::get(obj, "pairs")
        .and_then(Datum::list)
        .ok_or_else(|| shape("`pairs` must be a list of six \"PrPs|QtQu\""))?;
    let mut pairs = Vec::new();
    for x in list {
        let Datum::Str(t) = x else {
            return Err(MechanismFileError::Pairing { what: format!("{} is not a string \"PrPs|QtQu\"", x.text()) });
        };
        pairs.push(pair(t)?);
    }
    if pairs.len() != 6 {
        return Err(MechanismFileError::Pairing { what: format!("{} pairs, not 6", pairs.len()) });
    }
    for (a, e) in pairs.iter().enumerate() {
        for f in &pairs[a + 1..] {
            if (e.r, e.s) == (f.r, f.s) {
                return Err(MechanismFileError::Pairing { what: format!("the edge P{}P{} is paired twice", e.r, e.s) });
            }
            if (e.t, e.u) == (f.t, f.u) {
                return Err(MechanismFileError::Pairing { what: format!("the edge Q{}Q{} is paired twice", e.t, e.u) });
            }
        }
    }
    pairs.sort_by_key(|e| (e.r, e.s));
    for e in &pairs {
        let pr = &p[e.r - 1];
        let d = det(&sub(&p[e.s - 1], pr), &sub(&q[e.t - 1], pr), &sub(&q[e.u - 1], pr));
        if d != 0 {
            return Err(MechanismFileError::NotCoplanar { pair: e.name(), det: d.to_string() });
        }
    }
    // The box form.
    let half: Point = std::array::from_fn(|c| p[3][c].clone());
    if half.iter().any(|h| *h <= 0) {
        return Err(MechanismFileError::NotABox { why: "P4 does not have three positive coordinates".into() });
    }
    let two = Rational::from(2);
    let sizes: [Rational; 3] = std::array::from_fn(|c| &half[c] * &two);
    let [a, b, c] = sizes.clone();
    let m = Mechanism::boxed(a, b, c).expect("positive");
    for i in 1..=4 {
        if p[i - 1] != *m.p(i) {
            return Err(MechanismFileError::NotABox { why: format!("P{i} is not the box vertex of P4's half-sizes") });
        }
        if q[i - 1] != *m.q(i) {
            return Err(MechanismFileError::NotABox { why: format!("Q{i} is not -P{i}") });
        }
    }
    if pairs.as_slice() != m.edge_pairs() {
        return Err(MechanismFileError::NotABox { why: "the pairing is not the complement pairing".into() });
    }
    Ok(MechanismFile { p, q, pairs, sizes })
}
