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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_and_axes_agree() {
        for p in Plane::ALL {
            let (i, j) = p.axes();
            let k = p.normal();
            assert!(i != j && j != k && k != i, "{p}");
            assert_eq!(Plane::with_normal(k), p);
            assert_eq!(Plane::parse(p.name()), Some(p));
        }
        assert_eq!(Plane::parse("xx"), None);
        assert_eq!(Origin::Cbp(Axis::Y).to_string(), "CBP y");
        assert_eq!(serde_json::to_string(&Origin::Bp).unwrap(), "\"BP\"");
    }
}
