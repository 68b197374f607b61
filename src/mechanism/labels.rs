//! Typed labels of the mechanism: the cube axes, the principal planes of
//! Section 4.5, and the origin of a motion (BP or a CBP). They replace
//! strings compared at run time (`"xy"`, `"BP"`): a misspelt label is a
//! compile error, not a silent default.
//!
//! Canonical form: axes in the order x, y, z; planes in the order xy, yz,
//! zx (the order of Section 4.5); the text of every label (its `Display`
//! and its `Serialize`) is the paper's short name, the one the reports
//! printed before these types existed.

use serde::{Serialize, Serializer};
use std::fmt;

/// A cube axis (the axis of a type 1 motion, Section 4.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// The three axes in the order x, y, z.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The coordinate index (x = 0, y = 1, z = 2).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The axis of coordinate `i`. Panics if `i > 2` (a caller bug).
    pub fn from_index(i: usize) -> Axis {
        Axis::ALL[i]
    }

    /// The name `x`, `y` or `z`.
    pub fn name(self) -> &'static str {
        ["x", "y", "z"][self.index()]
    }

    /// The unit vector e_axis with integer entries.
    pub fn unit(self) -> [i64; 3] {
        let mut v = [0; 3];
        v[self.index()] = 1;
        v
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for Axis {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// A principal plane ij(k) of Section 4.5: the plane spanned by the axes
/// i and j, with normal k.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Plane {
    /// The xy plane (normal z).
    Xy,
    /// The yz plane (normal x).
    Yz,
    /// The zx plane (normal y).
    Zx,
}

impl Plane {
    /// The three planes in the order of Section 4.5: xy, yz, zx.
    pub const ALL: [Plane; 3] = [Plane::Xy, Plane::Yz, Plane::Zx];

    /// The name `xy`, `yz` or `zx`.
    pub fn name(self) -> &'static str {
        match self {
            Plane::Xy => "xy",
            Plane::Yz => "yz",
            Plane::Zx => "zx",
        }
    }

    /// The two in-plane axes (i, j), in the plane's order.
    pub fn axes(self) -> (Axis, Axis) {
        match self {
            Plane::Xy => (Axis::X, Axis::Y),
            Plane::Yz => (Axis::Y, Axis::Z),
            Plane::Zx => (Axis::Z, Axis::X),
        }
    }

    /// The normal axis k.
    pub fn normal(self) -> Axis {
        match self {
            Plane::Xy => Axis::Z,
            Plane::Yz => Axis::X,
            Plane::Zx => Axis::Y,
        }
    }

    /// The plane with normal `k`.
    pub fn with_normal(k: Axis) -> Plane {
        match k {
            Axis::Z => Plane::Xy,
            Axis::X => Plane::Yz,
            Axis::Y => Plane::Zx,
        }
    }

    /// The plane named `name` (`xy`, `yz`, `zx`, and the reversed spellings
    /// `yx`, `zy`, `xz`), or `None`.
    pub fn parse(name: &str) -> Option<Plane> {
        match name {
            "xy" | "yx" => Some(Plane::Xy),
            "yz" | "zy" => Some(Plane::Yz),
            "zx" | "xz" => Some(Plane::Zx),
            _ => None,
        }
    }
}

impl fmt::Display for Plane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for Plane {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// Where a motion or a pose starts: BP or the CBP about a cube axis
/// (claim C14: the half-turn about that axis).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Origin {
    /// The basic position.
    Bp,
    /// The counter-basic position about a cube axis.
    Cbp(Axis),
}

impl Origin {
    /// The catalog name of the origin pose (`BP`, `CBP x`, …).
    pub fn name(&self) -> String {
        self.to_string()
    }

    /// Whether this is BP.
    pub fn is_bp(&self) -> bool {
        matches!(self, Origin::Bp)
    }

    /// BP, or a CBP about any axis.
    pub fn kind(&self) -> OriginKind {
        match self {
            Origin::Bp => OriginKind::Bp,
            Origin::Cbp(_) => OriginKind::Cbp,
        }
    }
}

/// The kind of an [`Origin`], for counting poses by where they are
/// reached from (claims C13–C16 count "from BP" and "from a CBP").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum OriginKind {
    /// From BP.
    Bp,
    /// From any CBP.
    Cbp,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::Bp => f.write_str("BP"),
            Origin::Cbp(c) => write!(f, "CBP {c}"),
        }
    }
}

impl Serialize for Origin {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// Which way a type 1 quarter turn goes (the CP of claim C13).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Turn {
    /// +90°.
    Plus,
    /// −90°.
    Minus,
}

impl Turn {
    /// Both turns, `+90` first.
    pub const ALL: [Turn; 2] = [Turn::Plus, Turn::Minus];

    /// The sign of the turn, ±1.
    pub fn sign(self) -> i64 {
        match self {
            Turn::Plus => 1,
            Turn::Minus => -1,
        }
    }
}

impl fmt::Display for Turn {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Turn::Plus => "+90",
            Turn::Minus => "-90",
        })
    }
}

/// An integer direction as text, `(1,1,0)`.
fn direction(v: &[i64; 3]) -> String {
    format!("({},{},{})", v[0], v[1], v[2])
}

/// What a pose is, apart from where its motion starts: the paper's
/// singular poses (Section 3) by their parameters, a CBP moved by a pure
/// translation (a node of the topology graph), or a pose outside the
/// catalog under a fixed label.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    /// The basic position.
    Bp,
    /// The counter-basic position about a cube axis (claim C14).
    Cbp(Axis),
    /// The coincident position of the quarter turn about a cube axis (C13).
    Cp(Axis, Turn),
    /// The terminal vertex singularity of the type 2 motion about a face
    /// diagonal (C15).
    Tv([i64; 3]),
    /// The terminal face singularity of the type 3 motion about a body
    /// diagonal (C16).
    Tf([i64; 3]),
    /// The rotated basic position of the type 3 motion about a body
    /// diagonal (C19).
    Rbp([i64; 3]),
    /// The CBP about an axis translated by b (canonical text of its
    /// coordinates, `0,0,-4`): where a type 2 motion from the CBP starts.
    Translated(Axis, String),
    /// A pose outside the catalog, by a label (`pose` of `tetrapair pose`,
    /// the probes of `tetrapair limit`, the negative controls).
    Other(String),
}

impl Target {
    /// Where in its class the pose lies, after the class name: `x+90`,
    /// `(1,1,0)`; empty for BP and [`Target::Other`].
    pub fn place(&self) -> String {
        match self {
            Target::Bp | Target::Other(_) => String::new(),
            Target::Cbp(a) => a.to_string(),
            Target::Cp(a, t) => format!("{a}{t}"),
            Target::Tv(v) | Target::Tf(v) | Target::Rbp(v) => direction(v),
            Target::Translated(a, b) => format!("{a} +({b})"),
        }
    }
}

impl fmt::Display for Target {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let class = match self {
            Target::Bp => return f.write_str("BP"),
            Target::Other(name) => return f.write_str(name),
            Target::Cbp(_) | Target::Translated(..) => "CBP",
            Target::Cp(..) => "CP",
            Target::Tv(_) => "TV",
            Target::Tf(_) => "TF",
            Target::Rbp(_) => "RBP",
        };
        write!(f, "{class} {}", self.place())
    }
}

/// The identity of a pose: its [`Target`] and the origin of the motion
/// that reaches it. Its text (`Display`, `Serialize`) is the catalog name:
/// `BP`, `CBP x`, `CP x+90`, `TV (1,1,0)`, `TF (1,1,1) @CBP x`,
/// `RBP (1,1,1)`, `CBP x +(0,0,-4)` (the origin is written only when it is
/// a CBP).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PoseId {
    /// What the pose is.
    pub target: Target,
    /// Where its motion starts.
    pub origin: Origin,
}

impl PoseId {
    /// BP itself.
    pub const BP: PoseId = PoseId { target: Target::Bp, origin: Origin::Bp };

    /// `target` reached from `origin`.
    pub fn new(target: Target, origin: Origin) -> Self {
        PoseId { target, origin }
    }

    /// A pose outside the catalog, by its label ([`Target::Other`]).
    pub fn other(label: impl Into<String>) -> Self {
        PoseId::from_bp(Target::Other(label.into()))
    }

    /// `target` reached from BP.
    pub fn from_bp(target: Target) -> Self {
        PoseId { target, origin: Origin::Bp }
    }

    /// The name with the class replaced by a motion's name (`type2 (1,1,0)
    /// @CBP x`), for a pose that a motion reaches but that is not of the
    /// class it was a candidate for.
    pub fn reached_by(&self, motion: &str) -> String {
        match self.origin {
            Origin::Bp => format!("{motion} {}", self.target.place()),
            o => format!("{motion} {} @{o}", self.target.place()),
        }
    }
}

impl fmt::Display for PoseId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.origin {
            Origin::Bp => write!(f, "{}", self.target),
            o => write!(f, "{} @{o}", self.target),
        }
    }
}

impl Serialize for PoseId {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}
