//! Mechanism files (issue #12, generalised by issue #23): a user's
//! mechanism as data, JSON or TOML, read into the same [`Mechanism`] value
//! the constructors build, so that it goes through the same pipeline
//! (`tetrapair components --mechanism FILE`).
//!
//! The format (JSON; TOML the same keys):
//!
//! ```json
//! { "vertices": { "P1": ["1", "-1", "-1"], …, "Pn": […],
//!                 "Q1": ["-1", "1", "1"], …, "Qm": […] },
//!   "pairs": ["P1P2|Q3Q4", "P1P3|Q2Q4", …] }
//! ```
//!
//! or, for the parallelepiped of issue #23 item 4 (P the corners
//! (u − v − t)/2, (−u + v − t)/2, (−u − v + t)/2, (u + v + t)/2, Q = −P, the
//! complement pairing; [`Mechanism::parallelepiped`]):
//!
//! ```json
//! { "parallelepiped": { "u": ["2", "0", "0"], "v": [0, 2, 0], "t": [1, 0, 2] } }
//! ```
//!
//! Frame P (fixed) has the vertices P1..Pn, frame Q (moving) Q1..Qm, each
//! numbered from 1 without gaps (n, m ≥ 2); `pairs` lists k ≥ 1 edge pairs
//! `PrPs|QtQu` whose lines must stay coplanar. Coordinates are exact
//! expressions of the engine's syntax (`"1/2"`, `"3*2^-1"`) or integers;
//! names and functions other than `sqrt` are refused with a message. A
//! file whose coordinates call `sqrt(n)` (`"sqrt(2)"`, `"1/2*sqrt(8)"`,
//! `"1 + sqrt(2)"`, `"sqrt(1/2)"`; n a positive integer or a fraction p/q,
//! `sqrt(4)` = 2, `sqrt(1/2)` = √2/2) is a mechanism
//! over one real quadratic field Q(√d) ([`validate_over_field`], a
//! [`FieldMechanism`] validated exactly in K; two different square roots
//! in one file are a defect), analysed by `components` and `check` only; [`validate`]
//! refuses it with a message saying so. The file is validated at the start pose (q = (1, 0,
//! 0, 0), b = 0) by [`Mechanism::new`]: every pair coplanar, no paired edge
//! degenerate, no pair twice, every named vertex present; **every** defect
//! of the file is reported at once ([`MechanismFileError::Defects`], exit
//! status 2 in the command line). The frames need not be congruent,
//! centred or a box: a file that is a box is recognised as one
//! ([`Mechanism::box_half_sizes`]).
//!
//! Canonical form: the [`MechanismFile`] holds the validated
//! [`Mechanism`] (vertices in index order, pairs sorted).

use super::field_mechanism::{FieldCoord, FieldMechanism, FieldPoint};
use super::frames::EdgePair;
use super::linkage::{Defect, RatPoint};
use super::Mechanism;
use crate::field::biquad::square_split;
use crate::field::{Field, NumberField, QMal, Ring};
use crate::poly::parse::Expr;
use crate::poly::{Order, PolyRing};
use malachite_q::Rational;

/// One defect of a mechanism file; a file's defects are all reported
/// together ([`MechanismFileError::Defects`]).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FileDefect {
    /// A vertex name that is not `P<i>` or `Q<i>` (i ≥ 1).
    #[error("unknown vertex `{name}` (expected P1..Pn and Q1..Qm)")]
    UnknownVertex {
        /// The name given.
        name: String,
    },
    /// A gap in the numbering: Pi is missing though a later P is given.
    #[error("vertex {name} is missing (vertices are numbered from 1 without gaps)")]
    MissingVertex {
        /// The vertex name.
        name: String,
    },
    /// A vertex value that is not a list of three coordinates.
    #[error("{name}: {what}")]
    VertexShape {
        /// The vertex name.
        name: String,
        /// What is wrong.
        what: String,
    },
    /// A coordinate that is not an exact rational expression.
    #[error("{vertex} coordinate {index} (`{text}`): {error}")]
    Coordinate {
        /// The vertex (or edge vector).
        vertex: String,
        /// 1-based coordinate number.
        index: usize,
        /// The text given.
        text: String,
        /// Why.
        error: String,
    },
    /// A pair text that is not `PrPs|QtQu`.
    #[error("pairing: `{text}` is not of the form PrPs|QtQu (r, s, t, u positive integers)")]
    PairText {
        /// The text given.
        text: String,
    },
    /// A defect of the mechanism at its start pose.
    #[error("{0}")]
    Mechanism(Defect),
}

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
    /// A key or value of the wrong shape at the top level.
    #[error("{what}")]
    Shape {
        /// What is wrong.
        what: String,
    },
    /// Every defect found in the vertices, the coordinates and the pairs.
    #[error("{}", file_defects_text(.0))]
    Defects(Vec<FileDefect>),
}

impl MechanismFileError {
    /// The defects, for [`MechanismFileError::Defects`] (empty otherwise).
    pub fn defects(&self) -> &[FileDefect] {
        match self {
            MechanismFileError::Defects(d) => d,
            _ => &[],
        }
    }
}

fn file_defects_text(d: &[FileDefect]) -> String {
    let n = d.len();
    let list: Vec<String> = d.iter().map(|x| format!("  - {x}")).collect();
    format!("{n} defect{}:\n{}", if n == 1 { "" } else { "s" }, list.join("\n"))
}

/// A validated mechanism file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MechanismFile {
    /// The file's `name`, if it has one.
    pub name: Option<String>,
    /// The mechanism.
    pub mechanism: Mechanism,
}

impl MechanismFile {
    /// The pipeline's mechanism.
    pub fn mechanism(&self) -> Mechanism {
        self.mechanism.clone()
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

/// A parameter name bound to a rational value, for the coordinates of a
/// one-parameter family evaluated at one value (`s = 1/2`).
pub type Binding<'a> = Option<(&'a str, &'a Rational)>;

/// One coordinate: an integer, or a string with an exact rational
/// expression (in which the name of `binding`, if any, stands for its
/// value).
fn coordinate(vertex: &str, index: usize, v: &Datum, binding: Binding<'_>) -> Result<Rational, FileDefect> {
    let err = |text: String, error: String| FileDefect::Coordinate { vertex: vertex.into(), index, text, error };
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
            if c.name == "sqrt" {
                "`sqrt(…)` makes this a mechanism over a number field Q(sqrt(d)); only `tetrapair components --mechanism` and `tetrapair check --mechanism` take one".to_string()
            } else {
                format!("`{}(…)` is not supported: coordinates are rational or in one field Q(sqrt(d))", c.name)
            },
        ));
    }
    if let Some(n) = expr.names().iter().find(|n| binding.is_none_or(|(b, _)| b != n.as_str())) {
        return Err(err(text.clone(), format!("the name `{n}`: coordinates must be numbers")));
    }
    let ring = PolyRing::new(QMal, &["t"], Order::Grevlex).map_err(|e| err(text.clone(), e.to_string()))?;
    let value = |name: &str, arg: Option<&str>| match (binding, arg) {
        (Some((b, v)), None) if b == name => Some(Ok(v.clone())),
        _ => None,
    };
    let frac = expr.eval_fraction_with(&ring, &value).map_err(|e| err(text.clone(), e.to_string()))?;
    let (Some(n), Some(d)) = (ring.as_constant(&frac.num), ring.as_constant(&frac.den)) else {
        return Err(err(text.clone(), "not a number".into()));
    };
    QMal.div(&n, &d).map_err(|e| err(text.clone(), e.to_string()))
}

/// An exact rational from text as a coordinate is written (`1/2`, `0.25`,
/// `-3`, `2^-4`); the error says why not (a name, a call, a parse error).
pub fn exact_rational(text: &str) -> Result<Rational, String> {
    coordinate("", 0, &Datum::Str(text.trim().to_string()), None).map_err(|e| match e {
        FileDefect::Coordinate { error, .. } => error,
        other => other.to_string(),
    })
}

/// Parse `PrPs|QtQu` (positive indices) into an edge pair; the order of
/// the indices is kept ([`Mechanism::new`] sorts them and reports a
/// degenerate edge).
fn pair(text: &str) -> Result<EdgePair, FileDefect> {
    let bad = || FileDefect::PairText { text: text.into() };
    let compact: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    let (l, r) = compact.split_once('|').ok_or_else(bad)?;
    let edge = |s: &str, frame: char| -> Option<(usize, usize)> {
        let rest = s.strip_prefix(frame)?;
        let (i, j) = rest.split_once(frame)?;
        let num = |x: &str| -> Option<usize> {
            (!x.is_empty() && x.chars().all(|c| c.is_ascii_digit())).then(|| x.parse().ok()).flatten()
        };
        let (i, j) = (num(i)?, num(j)?);
        (i >= 1 && j >= 1).then_some((i, j))
    };
    let (r_, s_) = edge(l, 'P').ok_or_else(bad)?;
    let (t_, u_) = edge(r, 'Q').ok_or_else(bad)?;
    Ok(EdgePair { r: r_, s: s_, t: t_, u: u_ })
}

/// A vertex name `P<i>` / `Q<i>` as (frame letter, i ≥ 1).
fn vertex_name(k: &str) -> Option<(char, usize)> {
    let mut c = k.chars();
    let f = c.next().filter(|f| *f == 'P' || *f == 'Q')?;
    let rest = c.as_str();
    if rest.is_empty() || !rest.chars().all(|d| d.is_ascii_digit()) || rest.starts_with('0') {
        return None;
    }
    Some((f, rest.parse().ok()?))
}

/// A point: a list of three coordinates; its defects pushed to `defects`.
fn point(name: &str, v: &Datum, binding: Binding<'_>, defects: &mut Vec<FileDefect>) -> Option<RatPoint> {
    let Some(arr) = v.list() else {
        defects.push(FileDefect::VertexShape { name: name.into(), what: "must be a list of three coordinates".into() });
        return None;
    };
    if arr.len() != 3 {
        defects
            .push(FileDefect::VertexShape { name: name.into(), what: format!("has {} coordinates, not 3", arr.len()) });
        return None;
    }
    let mut out = Vec::new();
    for (i, x) in arr.iter().enumerate() {
        match coordinate(name, i + 1, x, binding) {
            Ok(c) => out.push(c),
            Err(e) => defects.push(e),
        }
    }
    out.try_into().ok()
}

/// The vertices of one frame by index (1-based, from `(i, point)` in any
/// order), a [`FileDefect::MissingVertex`] pushed for every gap.
fn numbered<T: Clone>(letter: char, mut v: Vec<(usize, Option<T>)>, defects: &mut Vec<FileDefect>) -> Vec<Option<T>> {
    v.sort_by_key(|(i, _)| *i);
    let n = v.last().map_or(0, |(i, _)| *i);
    let mut out: Vec<Option<T>> = vec![None; n];
    let mut given = vec![false; n];
    for (i, pt) in v {
        given[i - 1] = true;
        out[i - 1] = pt;
    }
    for (i, g) in given.iter().enumerate() {
        if !g {
            defects.push(FileDefect::MissingVertex { name: format!("{letter}{}", i + 1) });
        }
    }
    out
}

/// The edge pairs of a `pairs` list, a defect pushed for every entry that
/// is not `PrPs|QtQu`.
fn pairs_of(list: &[Datum], defects: &mut Vec<FileDefect>) -> Vec<EdgePair> {
    let mut pairs = Vec::new();
    for x in list {
        match x {
            Datum::Str(t) => match pair(t) {
                Ok(e) => pairs.push(e),
                Err(e) => defects.push(e),
            },
            other => defects.push(FileDefect::PairText { text: other.text() }),
        }
    }
    pairs
}

/// Validate the contents of a mechanism file (see the module
/// documentation): every defect is collected, and the file is refused
/// with all of them.
pub fn validate(v: &Datum) -> Result<MechanismFile, MechanismFileError> {
    let obj = v.table().ok_or_else(|| shape("the file must be an object with `vertices` and `pairs`"))?;
    for (k, _) in obj {
        if !["vertices", "pairs", "parallelepiped", "name", "description"].contains(&k.as_str()) {
            return Err(shape(format!(
                "unknown key `{k}` (expected vertices and pairs, or parallelepiped; and optionally name, description)"
            )));
        }
    }
    let name = match Datum::get(obj, "name") {
        Some(Datum::Str(s)) => Some(s.clone()),
        Some(other) => return Err(shape(format!("`name` must be a string, not {}", other.text()))),
        None => None,
    };
    if let Some(par) = Datum::get(obj, "parallelepiped") {
        if Datum::get(obj, "vertices").is_some() || Datum::get(obj, "pairs").is_some() {
            return Err(shape("a file gives either `parallelepiped` or `vertices` and `pairs`, not both"));
        }
        let t = par.table().ok_or_else(|| shape("`parallelepiped` must be a table of the edge vectors u, v, t"))?;
        for (k, _) in t {
            if !["u", "v", "t"].contains(&k.as_str()) {
                return Err(shape(format!("unknown edge vector `{k}` (expected u, v, t)")));
            }
        }
        let mut defects = Vec::new();
        let mut vecs = Vec::new();
        for key in ["u", "v", "t"] {
            match Datum::get(t, key) {
                Some(x) => vecs.push(point(key, x, None, &mut defects)),
                None => {
                    defects.push(FileDefect::MissingVertex { name: key.into() });
                    vecs.push(None);
                }
            }
        }
        if !defects.is_empty() {
            return Err(MechanismFileError::Defects(defects));
        }
        let [Some(u), Some(v), Some(t)] = <[Option<RatPoint>; 3]>::try_from(vecs).expect("three") else {
            unreachable!("no defect: every vector parsed")
        };
        let mechanism = Mechanism::parallelepiped(&u, &v, &t)
            .map_err(|d| MechanismFileError::Defects(d.into_iter().map(FileDefect::Mechanism).collect()))?;
        return Ok(MechanismFile { name, mechanism });
    }
    let verts = Datum::get(obj, "vertices")
        .and_then(Datum::table)
        .ok_or_else(|| shape("`vertices` must be a table of P1..Pn, Q1..Qm"))?;
    let list = Datum::get(obj, "pairs")
        .and_then(Datum::list)
        .ok_or_else(|| shape("`pairs` must be a list of \"PrPs|QtQu\""))?;
    let mut defects = Vec::new();
    let mut p: Vec<(usize, Option<RatPoint>)> = Vec::new();
    let mut q: Vec<(usize, Option<RatPoint>)> = Vec::new();
    for (k, x) in verts {
        match vertex_name(k) {
            Some((f, i)) => {
                let pt = point(k, x, None, &mut defects);
                if f == 'P' {
                    p.push((i, pt))
                } else {
                    q.push((i, pt))
                }
            }
            None => defects.push(FileDefect::UnknownVertex { name: k.clone() }),
        }
    }
    let p = numbered('P', p, &mut defects);
    let q = numbered('Q', q, &mut defects);
    let pairs = pairs_of(list, &mut defects);
    let all = |v: Vec<Option<RatPoint>>| -> Option<Vec<RatPoint>> { v.into_iter().collect() };
    match (all(p), all(q)) {
        (Some(p), Some(q)) if defects.is_empty() => match Mechanism::new(p, q, pairs) {
            Ok(mechanism) => Ok(MechanismFile { name, mechanism }),
            Err(d) => Err(MechanismFileError::Defects(d.into_iter().map(FileDefect::Mechanism).collect())),
        },
        (Some(p), Some(q)) => {
            // Report the geometric defects too, where the vertices parsed.
            if let Err(d) = Mechanism::new(p, q, pairs) {
                defects.extend(d.into_iter().map(FileDefect::Mechanism));
            }
            Err(MechanismFileError::Defects(defects))
        }
        _ => Err(MechanismFileError::Defects(defects)),
    }
}

/// The edge vectors "u1,u2,u3; v1,v2,v3; t1,t2,t3" of a parallelepiped
/// (the `--parallelepiped` flag of the command line), each coordinate an
/// exact expression as in a file, into [`Mechanism::parallelepiped`]; every
/// defect reported at once.
pub fn parallelepiped_from_text(text: &str) -> Result<Mechanism, MechanismFileError> {
    parallelepiped_at(text, None)
}

/// [`parallelepiped_from_text`] with the name of `binding` standing for
/// its value in the coordinates: one member of a one-parameter family
/// (`"2,0,0; 0,2,0; s,0,2"` at s = 1/2, for `components --sweep`).
pub fn parallelepiped_at(text: &str, binding: Binding<'_>) -> Result<Mechanism, MechanismFileError> {
    let parts: Vec<&str> = text.split(';').collect();
    if parts.len() != 3 {
        return Err(shape(format!(
            "`{text}`: expected three edge vectors \"u1,u2,u3; v1,v2,v3; t1,t2,t3\" separated by `;`, found {}",
            parts.len()
        )));
    }
    let mut defects = Vec::new();
    let mut vecs = Vec::new();
    for (name, part) in ["u", "v", "t"].iter().zip(&parts) {
        let coords = Datum::List(part.split(',').map(|c| Datum::Str(c.trim().to_string())).collect());
        vecs.push(point(name, &coords, binding, &mut defects));
    }
    if !defects.is_empty() {
        return Err(MechanismFileError::Defects(defects));
    }
    let [Some(u), Some(v), Some(t)] = <[Option<RatPoint>; 3]>::try_from(vecs).expect("three") else {
        unreachable!("no defect: every vector parsed")
    };
    Mechanism::parallelepiped(&u, &v, &t)
        .map_err(|d| MechanismFileError::Defects(d.into_iter().map(FileDefect::Mechanism).collect()))
}

// ---------------------------------------------------------------------------
// Coordinates in a real quadratic field Q(√d) (issue #23 item 1).
// ---------------------------------------------------------------------------

/// A validated mechanism file whose coordinates lie in Q(√d).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldMechanismFile {
    /// The file's `name`, if it has one.
    pub name: Option<String>,
    /// The mechanism over Q(√d).
    pub mechanism: FieldMechanism,
}

/// One coordinate in Q(√d): `(p + r·√d, d)`, d = 1 when it is rational.
/// `sqrt(n)` takes a positive integer literal n, or a fraction p/q of
/// them (read as √(p·q)/q; [`crate::poly::parse::sqrt_argument`]), below
/// 2^40; n = m²·d
/// with d squarefree gives m·√d (`sqrt(4)` is 2, `sqrt(8)` is 2·√2). Two
/// different square roots in one coordinate are a defect, as are names
/// and other functions.
fn field_coordinate(vertex: &str, index: usize, v: &Datum) -> Result<(FieldCoord, u64), FileDefect> {
    let err = |text: String, error: String| FileDefect::Coordinate { vertex: vertex.into(), index, text, error };
    let text = match v {
        Datum::Str(s) => s.clone(),
        Datum::Int(n) => n.to_string(),
        other => return coordinate(vertex, index, other, None).map(|c| ([c, Rational::from(0)], 1)),
    };
    let expr = Expr::parse(&text).map_err(|e| err(text.clone(), e.to_string()))?;
    if let Some(n) = expr.names().first() {
        return Err(err(text.clone(), format!("the name `{n}`: coordinates must be numbers")));
    }
    let radicands = expr.sqrt_radicands().map_err(|e| err(text.clone(), e.to_string()))?;
    let mut fields: Vec<u64> = radicands.iter().map(|&n| square_split(n).1).filter(|&d| d != 1).collect();
    fields.dedup();
    fields.sort_unstable();
    fields.dedup();
    let d = match fields.as_slice() {
        [] => 1,
        [d] => *d,
        _ => {
            return Err(err(
                text.clone(),
                "two different square roots: a file's coordinates lie in one field Q(sqrt(d))".into(),
            ))
        }
    };
    let radicand =
        i64::try_from(if d == 1 { 2 } else { d }).map_err(|_| err(text.clone(), "radicand too large".into()))?;
    let kf = NumberField::sqrt(QMal, radicand).map_err(|e| err(text.clone(), e.to_string()))?;
    let ring = PolyRing::new(kf.clone(), &["t"], Order::Grevlex).map_err(|e| err(text.clone(), e.to_string()))?;
    let value = |name: &str, arg: Option<&str>| -> Option<crate::error::Result<Vec<Rational>>> {
        // sqrt(p/q) = m·√f / q with p·q = m²·f.
        let (p, q) = crate::poly::parse::sqrt_argument(arg?)?;
        let (m, f) = square_split(p * q);
        (name == "sqrt").then(|| {
            let m = kf.from_base(Rational::from(m) / Rational::from(q));
            Ok(if f == 1 { m } else { kf.mul(&m, &kf.gen()) })
        })
    };
    let frac = expr.eval_fraction_with(&ring, &value).map_err(|e| err(text.clone(), e.to_string()))?;
    let (Some(n), Some(den)) = (ring.as_constant(&frac.num), ring.as_constant(&frac.den)) else {
        return Err(err(text.clone(), "not a number".into()));
    };
    let c = kf.div(&n, &den).map_err(|e| err(text.clone(), e.to_string()))?;
    let part = |i: usize| c.get(i).cloned().unwrap_or_else(|| Rational::from(0));
    Ok(([part(0), part(1)], d))
}

/// Whether some coordinate of the file's `vertices` calls `sqrt`.
fn has_sqrt(v: &Datum) -> bool {
    match v {
        Datum::Str(s) => s.contains("sqrt"),
        Datum::List(l) => l.iter().any(has_sqrt),
        Datum::Table(t) => t.iter().any(|(_, x)| has_sqrt(x)),
        _ => false,
    }
}

/// A mechanism file over Q(√d): `None` when no coordinate of its
/// `vertices` calls `sqrt` (then [`validate`] reads it over Q). The
/// format is the one of [`validate`] (`vertices`, `pairs`, `name`,
/// `description`); every defect is collected — a coordinate that is not
/// in Q(√d), square roots of two fields in one file
/// ([`Defect::Field`]), the start-pose checks of [`FieldMechanism::new`]
/// exact in K — and the file refused with all of them.
pub fn validate_over_field(v: &Datum) -> Result<Option<FieldMechanismFile>, MechanismFileError> {
    let Some(obj) = v.table() else { return Ok(None) };
    let Some(verts) = Datum::get(obj, "vertices").and_then(Datum::table) else { return Ok(None) };
    if !verts.iter().any(|(_, x)| has_sqrt(x)) {
        return Ok(None);
    }
    let name = match Datum::get(obj, "name") {
        Some(Datum::Str(s)) => Some(s.clone()),
        _ => None,
    };
    let list = Datum::get(obj, "pairs")
        .and_then(Datum::list)
        .ok_or_else(|| shape("`pairs` must be a list of \"PrPs|QtQu\""))?;
    let mut defects = Vec::new();
    let mut fields: Vec<(u64, String)> = Vec::new();
    let mut p: Vec<(usize, Option<FieldPoint>)> = Vec::new();
    let mut q: Vec<(usize, Option<FieldPoint>)> = Vec::new();
    for (k, x) in verts {
        let Some((f, i)) = vertex_name(k) else {
            defects.push(FileDefect::UnknownVertex { name: k.clone() });
            continue;
        };
        let pt = match x.list() {
            Some(arr) if arr.len() == 3 => {
                let mut out = Vec::new();
                for (j, c) in arr.iter().enumerate() {
                    match field_coordinate(k, j + 1, c) {
                        Ok((v, d)) => {
                            if d != 1 && !fields.iter().any(|(e, _)| *e == d) {
                                fields.push((d, format!("{k} coordinate {}", j + 1)));
                            }
                            out.push(v);
                        }
                        Err(e) => defects.push(e),
                    }
                }
                out.try_into().ok()
            }
            _ => {
                defects.push(FileDefect::VertexShape {
                    name: k.clone(),
                    what: "must be a list of three coordinates".into(),
                });
                None
            }
        };
        if f == 'P' {
            p.push((i, pt))
        } else {
            q.push((i, pt))
        }
    }
    if fields.len() > 1 {
        let list: Vec<String> = fields.iter().map(|(d, at)| format!("sqrt({d}) at {at}")).collect();
        defects.push(FileDefect::Mechanism(Defect::Field {
            what: format!(
                "square roots of two fields in one file ({}): the coordinates must lie in one field Q(sqrt(d))",
                list.join(", ")
            ),
        }));
    }
    let p = numbered('P', p, &mut defects);
    let q = numbered('Q', q, &mut defects);
    let pairs = pairs_of(list, &mut defects);
    let d = i64::try_from(fields.first().map_or(2, |(d, _)| *d)).unwrap_or(2);
    let all = |v: Vec<Option<FieldPoint>>| -> Option<Vec<FieldPoint>> { v.into_iter().collect() };
    if let (Some(p), Some(q)) = (all(p), all(q)) {
        if fields.len() <= 1 {
            match FieldMechanism::new(d, p, q, pairs) {
                Ok(mechanism) if defects.is_empty() => return Ok(Some(FieldMechanismFile { name, mechanism })),
                Ok(_) => {}
                Err(ds) => defects.extend(ds.into_iter().map(FileDefect::Mechanism)),
            }
        }
    }
    Err(MechanismFileError::Defects(defects))
}
