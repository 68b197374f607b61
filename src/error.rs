//! Typed errors of the library.
//!
//! Every fallible operation of tetrapair returns [`Error`]; the binaries turn
//! these into messages and exit codes. No variant carries a bare message
//! string where data will do.

use thiserror::Error as ThisError;

/// The error type of the whole library.
#[derive(Debug, Clone, PartialEq, Eq, ThisError)]
pub enum Error {
    /// A formula could not be parsed: `at` is the 1-based column of the
    /// offending character, `expected` says what the parser wanted there.
    #[error("parse error at column {at}: expected {expected}")]
    Parse {
        /// 1-based column (in characters) where parsing failed.
        at: usize,
        /// What the parser expected at that column.
        expected: String,
    },
    /// A variable name that the polynomial ring does not have.
    #[error("unknown variable `{name}`")]
    UnknownVariable {
        /// The name as written.
        name: String,
    },
    /// Division by zero (in a field, or by the zero polynomial).
    #[error("division by zero")]
    DivisionByZero,
    /// An exact division whose divisor does not divide the dividend.
    #[error("not divisible")]
    NotDivisible,
    /// A polynomial ring was asked for more variables than the packed
    /// monomial representation holds.
    #[error("too many variables: {requested} (at most {max})")]
    TooManyVariables {
        /// How many variables were asked for.
        requested: usize,
        /// The maximum supported.
        max: usize,
    },
    /// Two variables of one ring with the same name.
    #[error("duplicate variable `{name}`")]
    DuplicateVariable {
        /// The repeated name.
        name: String,
    },
    /// An exponent beyond what the packed monomials of this ring can hold.
    #[error("exponent overflow: variable `{var}` would reach degree {} (at most {max})", degree_text(.degree))]
    ExponentOverflow {
        /// The variable whose degree overflows.
        var: String,
        /// The degree that was required.
        degree: u64,
        /// The largest degree the ring supports.
        max: u64,
    },
    /// A minimal polynomial that is not irreducible over Q, so Q[t]/(f) is
    /// not a field. `factor` shows a factor found.
    #[error("the polynomial {poly} is reducible over Q (factor {factor}); Q[t]/(f) is not a field")]
    Reducible {
        /// The polynomial, in canonical text.
        poly: String,
        /// A proper factor, in canonical text.
        factor: String,
    },
    /// A number-field construction that needs something it did not get
    /// (degree 0, a root interval that isolates nothing, ...).
    #[error("invalid number field: {reason}")]
    InvalidNumberField {
        /// What is wrong.
        reason: NumberFieldProblem,
    },
    /// Matrix dimensions that do not fit the operation.
    #[error("dimension mismatch: {op} needs {expected}, got {got}")]
    Dimension {
        /// The operation.
        op: &'static str,
        /// What the operation needs.
        expected: String,
        /// What it got.
        got: String,
    },
    /// An operation that the input does not support (for example an
    /// irreducibility test beyond the supported degree).
    #[error("unsupported: {what}")]
    Unsupported {
        /// What is unsupported.
        what: String,
    },
    /// A claim identifier that CLAIMS.md does not have.
    #[error("unknown claim `{id}` (claims are {first} to {last})")]
    UnknownClaim {
        /// The identifier as given.
        id: String,
        /// The first identifier of CLAIMS.md.
        first: String,
        /// The last identifier of CLAIMS.md.
        last: String,
    },
    /// A computation (a Gröbner basis, say) stopped because it reached a
    /// limit the caller set, instead of running on for hours.
    #[error("budget exceeded: {what} reached the limit {limit}")]
    BudgetExceeded {
        /// Which resource ran out.
        what: BudgetKind,
        /// The limit that was reached (a count, or milliseconds for time).
        limit: u64,
    },
    /// A linear system none of whose maximal square subsystems has a
    /// nonzero determinant (for example a translation that the rotation
    /// does not determine).
    #[error("singular system: {equations} equations in {unknowns} unknowns have no nonzero maximal minor")]
    SingularSystem {
        /// Number of equations.
        equations: usize,
        /// Number of unknowns.
        unknowns: usize,
    },
    /// An error inside one named entry of a compound input (for example
    /// the `quaternion W` of `tetrapair check`).
    #[error("in {entry}: {error}")]
    Entry {
        /// Which entry.
        entry: String,
        /// The error there.
        error: Box<Error>,
    },
    /// A candidate rotation that is not a proper rotation identically.
    #[error("improper rotation: {what}")]
    ImproperRotation {
        /// Which identity fails.
        what: String,
    },
    /// Two proof families (or one family twice) produced the same key of
    /// structured data ([`crate::proof::FamilyData`]); keys are unique, a
    /// second value never overwrites the first.
    #[error("duplicate data key `{key}`: structured data keys must be unique across proof families")]
    DuplicateData {
        /// The key produced twice (`components`, `sampling`, `topology`).
        key: &'static str,
    },
    /// A nonzero polynomial for which the witness search found no point
    /// (all sampled points were zeros of a denominator).
    #[error("no witness point found among the sampled parameter values")]
    NoWitness,
    /// Writing a report file failed.
    #[error("cannot write {path}: {kind}")]
    Io {
        /// The file or directory.
        path: String,
        /// The operating system's kind of failure.
        kind: std::io::ErrorKind,
    },
    /// A step of a longer computation failed (for example a budget ran
    /// out in the case analysis of the rotational manifold): which step,
    /// and the error there.
    #[error("{step} failed: {error}")]
    Step {
        /// The step, by name (`factored minors`, `case analysis`, …).
        step: &'static str,
        /// The error there.
        error: Box<Error>,
    },
    /// A factorisation whose product did not reproduce its input (an
    /// internal consistency check of `poly::factor`; never expected).
    #[error("factorisation check failed for {poly}")]
    FactorCheck {
        /// The input polynomial, in canonical text.
        poly: String,
    },
}

/// A degree for a message: `u64::MAX` stands for a saturated product, so
/// it reads "2^64 or more" rather than a 20-digit number.
fn degree_text(degree: &u64) -> String {
    if *degree == u64::MAX {
        "2^64 or more".to_string()
    } else {
        degree.to_string()
    }
}

/// The resource a [`Error::BudgetExceeded`] ran out of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BudgetKind {
    /// Critical pairs processed.
    Pairs,
    /// Polynomials in the basis under construction.
    BasisSize,
    /// Terms of one intermediate polynomial.
    Terms,
    /// Wall-clock time, in milliseconds.
    Time,
    /// Total degree of an input polynomial.
    Degree,
    /// Subsets of modular factors tried in a factor recombination.
    Subsets,
    /// Bits of an input number (a box's size, an axis component, a
    /// mechanism file's coordinate).
    Bits,
}

impl std::fmt::Display for BudgetKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            BudgetKind::Pairs => "the number of critical pairs",
            BudgetKind::BasisSize => "the basis size",
            BudgetKind::Terms => "the number of terms of a polynomial",
            BudgetKind::Time => "the wall-clock time (ms)",
            BudgetKind::Degree => "the total degree of the input",
            BudgetKind::Subsets => "the number of recombination subsets",
            BudgetKind::Bits => "the bit length of an input number",
        };
        f.write_str(s)
    }
}

/// Why a number field could not be built.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NumberFieldProblem {
    /// The defining polynomial has degree < 1.
    DegreeTooSmall,
    /// The given interval contains no real root of the defining polynomial.
    NoRootInInterval,
    /// The given interval contains more than one real root.
    RootNotIsolated,
    /// The polynomial has no real root, so no real embedding exists.
    NoRealRoot,
    /// A real root was requested by its index in increasing order, but the
    /// polynomial has only `count` real roots.
    RootIndex {
        /// The requested index (0-based, increasing order).
        index: usize,
        /// How many distinct real roots the polynomial has.
        count: usize,
    },
}

impl std::fmt::Display for NumberFieldProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            NumberFieldProblem::DegreeTooSmall => "the defining polynomial must have degree at least 1",
            NumberFieldProblem::NoRootInInterval => "the interval contains no real root",
            NumberFieldProblem::RootNotIsolated => "the interval contains more than one real root",
            NumberFieldProblem::NoRealRoot => "the polynomial has no real root",
            NumberFieldProblem::RootIndex { index, count } => {
                return write!(f, "real root number {index} requested, but there are only {count}");
            }
        };
        f.write_str(s)
    }
}

/// Shorthand for results of the library.
pub type Result<T> = std::result::Result<T, Error>;
