//! A box as the user gives it (issue #12): three edge lengths `A, B, C`,
//! each a positive rational (an exact expression such as `3`, `1/2`,
//! `0.25`) or a name for a symbolic size (`a`, `c`).
//!
//! Canonical form: the three sizes in the order given; a number in lowest
//! terms; a name as written. The paper's cube is `2, 2, 2`.

use crate::field::{Field, QMal};
use crate::mechanism::Mechanism;
use crate::poly::parse::Expr;
use crate::poly::PolyRing;
use malachite_q::Rational;
use std::fmt;

/// One edge length of the box.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Size {
    /// A positive rational length.
    Number(Rational),
    /// A symbolic length (a name, a positive parameter).
    Name(String),
}

impl fmt::Display for Size {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Size::Number(r) => write!(f, "{r}"),
            Size::Name(n) => write!(f, "{n}"),
        }
    }
}

/// Why a box text was refused (exit status 2 in the command line).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum BoxError {
    /// Not three comma-separated entries.
    #[error("a box needs three comma-separated edge lengths \"A, B, C\", got {got}")]
    Count {
        /// How many entries were given.
        got: usize,
    },
    /// An entry that is not an expression of the engine's syntax.
    #[error("edge length {entry} (`{text}`): {error}")]
    Parse {
        /// 1-based entry number.
        entry: usize,
        /// The entry as given.
        text: String,
        /// The parser's message.
        error: String,
    },
    /// A numeric entry that is not positive.
    #[error("edge length {entry} (`{text}`) is {value}: the edge lengths of a box must be positive")]
    NotPositive {
        /// 1-based entry number.
        entry: usize,
        /// The entry as given.
        text: String,
        /// Its exact value.
        value: String,
    },
    /// A symbolic size named like one of the analysis's own variables: its
    /// formulas would be ambiguous (`w` is the quaternion's, `a1` a
    /// half-size's).
    #[error("edge length {entry} (`{name}`): the name is reserved (the analysis prints {}); choose another name for a symbolic size", RESERVED.join(", "))]
    Reserved {
        /// 1-based entry number.
        entry: usize,
        /// The name as given.
        name: String,
    },
    /// A size whose numerator or denominator has more than
    /// [`MAX_SIZE_BITS`] bits: the exact analysis grows with the sizes'
    /// bit length (a box of 64-bit sizes took 35 s at load 12), so the
    /// input is refused at once, naming the budget.
    #[error("edge length {entry} (`{text}`): budget exceeded: the bit length of an input number reached the limit {MAX_SIZE_BITS} (a size's numerator and denominator must be below 2^100)")]
    TooLarge {
        /// 1-based entry number.
        entry: usize,
        /// The entry as given (or the size's value).
        text: String,
    },
    /// An entry with names that is not a single name.
    #[error("edge length {entry} (`{text}`) is neither a positive rational nor a single name (a symbolic size)")]
    NotASize {
        /// 1-based entry number.
        entry: usize,
        /// The entry as given.
        text: String,
    },
}

/// A box A × B × C.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoxSpec {
    sizes: [Size; 3],
}

impl BoxSpec {
    /// The paper's cube, 2 × 2 × 2.
    pub fn cube() -> BoxSpec {
        BoxSpec { sizes: std::array::from_fn(|_| Size::Number(Rational::from(2))) }
    }

    /// Check the sizes of a box built from data (a mechanism file) against
    /// [`MAX_SIZE_BITS`], as [`BoxSpec::parse`] does.
    pub fn check_bits(&self) -> Result<(), BoxError> {
        for (i, s) in self.sizes.iter().enumerate() {
            if let Size::Number(r) = s {
                if !size_fits(r) {
                    return Err(BoxError::TooLarge { entry: i + 1, text: r.to_string() });
                }
            }
        }
        Ok(())
    }

    /// A numeric box; `None` unless all three are positive.
    pub fn numeric(sizes: [Rational; 3]) -> Option<BoxSpec> {
        if sizes.iter().any(|s| *s <= 0) {
            return None;
        }
        Some(BoxSpec { sizes: sizes.map(Size::Number) })
    }

    /// Parse `"A, B, C"` (see the module documentation).
    pub fn parse(text: &str) -> Result<BoxSpec, BoxError> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() != 3 {
            return Err(BoxError::Count { got: parts.len() });
        }
        let mut sizes = Vec::new();
        for (i, part) in parts.iter().enumerate() {
            sizes.push(parse_size(i + 1, part.trim())?);
        }
        let sizes: [Size; 3] = sizes.try_into().expect("three entries");
        Ok(BoxSpec { sizes })
    }

    /// The three sizes.
    pub fn sizes(&self) -> &[Size; 3] {
        &self.sizes
    }

    /// The sizes as text, in order (the JSON `box` field).
    pub fn texts(&self) -> Vec<String> {
        self.sizes.iter().map(|s| s.to_string()).collect()
    }

    /// The distinct names of a symbolic box, in order of appearance.
    pub fn names(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for s in &self.sizes {
            if let Size::Name(n) = s {
                if !out.contains(n) {
                    out.push(n.clone());
                }
            }
        }
        out
    }

    /// Whether every size is a number.
    pub fn is_numeric(&self) -> bool {
        self.names().is_empty()
    }

    /// The mechanism of a numeric box ([`Mechanism::boxed`]); `None` for
    /// a symbolic one.
    pub fn mechanism(&self) -> Option<Mechanism> {
        let nums: Vec<Rational> = self
            .sizes
            .iter()
            .filter_map(|s| match s {
                Size::Number(r) => Some(r.clone()),
                Size::Name(_) => None,
            })
            .collect();
        let [a, b, c]: [Rational; 3] = nums.try_into().ok()?;
        Mechanism::boxed(a, b, c)
    }

    /// The numeric box with each name replaced by its value in `values`
    /// (in the order of [`BoxSpec::names`]). Panics if `values` is shorter
    /// than the names (a caller bug); `None` if a value is not positive.
    pub fn specialise(&self, values: &[Rational]) -> Option<BoxSpec> {
        let names = self.names();
        let sizes: Vec<Rational> = self
            .sizes
            .iter()
            .map(|s| match s {
                Size::Number(r) => r.clone(),
                Size::Name(n) => values[names.iter().position(|m| m == n).expect("a name of the box")].clone(),
            })
            .collect();
        BoxSpec::numeric(sizes.try_into().expect("three sizes"))
    }
}

/// Names the box analysis uses itself: the quaternion (w, x, y, z), the
/// half-sizes (a1, a2, a3), the free translation parameters (s1, s2) and a
/// conic's parameter (t). A symbolic size may not take one of them.
pub const RESERVED: [&str; 10] = ["w", "x", "y", "z", "a1", "a2", "a3", "s1", "s2", "t"];

/// The most bits of the numerator and of the denominator of a numeric
/// size (see [`BoxError::TooLarge`]): 100, so that the box 2^64 × 3 × 4 of
/// issue #23 (7 components, proved) is accepted and 10^1000 × 2 × 3 is
/// refused at once. Within the bound the analysis is not bounded in time:
/// measured at load 10 on two cores, three 32-bit fractions took 53 s of
/// `components`, 2^64 × 3 × 4 69 s, 2 × 3 × 4 3.5 s.
pub const MAX_SIZE_BITS: u64 = 100;

/// Whether a size's numerator and denominator fit [`MAX_SIZE_BITS`].
pub fn size_fits(r: &Rational) -> bool {
    use malachite_base::num::logic::traits::SignificantBits;
    r.numerator_ref().significant_bits() <= MAX_SIZE_BITS && r.denominator_ref().significant_bits() <= MAX_SIZE_BITS
}

fn parse_size(entry: usize, text: &str) -> Result<Size, BoxError> {
    let perr = |e: String| BoxError::Parse { entry, text: text.to_string(), error: e };
    let expr = Expr::parse(text).map_err(|e| perr(e.to_string()))?;
    let names = expr.names();
    if !expr.calls().is_empty() {
        return Err(BoxError::NotASize { entry, text: text.to_string() });
    }
    // Refuse a size that cannot fit before evaluating it (`(1+1)^100000`,
    // `(10^1000)^100000`): the bound on the parse tree is generous, the
    // exact check follows on the value.
    let (nb, db) = expr.bit_bound();
    if names.is_empty() && nb.max(db) > 64 * MAX_SIZE_BITS {
        return Err(BoxError::TooLarge { entry, text: text.to_string() });
    }
    if names.is_empty() {
        let ring = PolyRing::new(QMal, &["t"], crate::poly::Order::Grevlex).map_err(|e| perr(e.to_string()))?;
        let frac = expr.eval_fraction_with(&ring, &|_, _| None).map_err(|e| perr(e.to_string()))?;
        let (num, den) = (frac.num, frac.den);
        let (Some(n), Some(d)) = (ring.as_constant(&num), ring.as_constant(&den)) else {
            return Err(BoxError::NotASize { entry, text: text.to_string() });
        };
        let k = QMal;
        let value = k.div(&n, &d).map_err(|e| perr(e.to_string()))?;
        if value <= 0 {
            return Err(BoxError::NotPositive { entry, text: text.to_string(), value: value.to_string() });
        }
        if !size_fits(&value) {
            return Err(BoxError::TooLarge { entry, text: text.to_string() });
        }
        return Ok(Size::Number(value));
    }
    match &expr {
        Expr::Name { name, .. } if RESERVED.contains(&name.as_str()) => {
            Err(BoxError::Reserved { entry, name: name.clone() })
        }
        Expr::Name { name, .. } => Ok(Size::Name(name.clone())),
        _ => Err(BoxError::NotASize { entry, text: text.to_string() }),
    }
}
