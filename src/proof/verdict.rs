//! Verdicts on the paper's claims, and the obligations behind them.
//!
//! A verdict (`proved`, `corrected`, `refuted`, `open`) is a finding about
//! the paper. The *obligations* behind it — each identity, each witness,
//! each comparison — are what must check: a run succeeds when every
//! obligation checked, whatever the verdicts say about the paper.
//!
//! **Invariant:** a verdict other than `open` is only ever produced by
//! [`decide`] (or by a proof family's own computation) from obligations that
//! checked; it is never written down by hand.

use serde::Serialize;
use std::fmt;

/// The verdict on one claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// Shown exactly, as stated (or as read).
    Proved,
    /// False as printed (or as read) but true after a correction the
    /// toolkit derives; the report gives the correction and a witness.
    Corrected,
    /// False, with an exact counterexample.
    Refuted,
    /// Not decided; the report says what is missing.
    Open,
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Verdict::Proved => "proved",
            Verdict::Corrected => "corrected",
            Verdict::Refuted => "refuted",
            Verdict::Open => "open",
        })
    }
}

/// Whether a result rests on exact arithmetic or only on floating point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Exactness {
    /// Exact arithmetic (Q, number fields, polynomial identities).
    Exact,
    /// Floating point (a cross-check, never a proof).
    Numeric,
    /// Nothing was computed (an `open` claim).
    None,
}

impl fmt::Display for Exactness {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Exactness::Exact => "exact",
            Exactness::Numeric => "numeric",
            Exactness::None => "-",
        })
    }
}

/// An exact witness: a point where a formula takes a stated value.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Witness {
    /// Parameter name → exact value (canonical text), in a stable order.
    pub point: Vec<(String, String)>,
    /// What is evaluated there (a constraint name such as `P1P2|Q3Q4`).
    pub what: String,
    /// Its exact value there (canonical text).
    pub value: String,
}

/// One thing the toolkit must establish for a verdict: an identity, a
/// witness, a comparison.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Obligation {
    /// What is established, in one sentence.
    pub statement: String,
    /// Whether the computation established it.
    pub checked: bool,
    /// A witness, where the obligation is a refutation (or a failure).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub witness: Option<Witness>,
}

impl Obligation {
    /// An obligation with its outcome.
    pub fn new(statement: impl Into<String>, checked: bool) -> Self {
        Obligation { statement: statement.into(), checked, witness: None }
    }
    /// The same with a witness.
    pub fn with_witness(mut self, w: Witness) -> Self {
        self.witness = Some(w);
        self
    }
}

/// The outcome of one claim.
#[derive(Clone, Debug, Serialize)]
pub struct ClaimResult {
    /// `C01` … `C21`.
    pub id: String,
    /// The verdict.
    pub verdict: Verdict,
    /// How it was decided, in a few words.
    pub method: String,
    /// Exact or numeric.
    pub exactness: Exactness,
    /// Wall time of the computations behind the claim.
    pub seconds: f64,
    /// Finding, correction or reason (for `open`), in sentences.
    pub finding: String,
    /// The obligations behind the verdict.
    pub obligations: Vec<Obligation>,
}

impl ClaimResult {
    /// Whether every obligation checked.
    pub fn all_checked(&self) -> bool {
        self.obligations.iter().all(|o| o.checked)
    }
    /// An `open` result with its reason.
    pub fn open(id: &str, reason: impl Into<String>) -> Self {
        ClaimResult {
            id: id.to_string(),
            verdict: Verdict::Open,
            method: "-".into(),
            exactness: Exactness::None,
            seconds: 0.0,
            finding: reason.into(),
            obligations: Vec::new(),
        }
    }
}

/// The usual decision rule: if the printed form holds, `proved`; else, if
/// a derived correction holds, `corrected`; else `refuted`. `None` for a
/// question left undecided means `open`.
pub fn decide(printed_holds: Option<bool>, correction_holds: bool) -> Verdict {
    match printed_holds {
        None => Verdict::Open,
        Some(true) => Verdict::Proved,
        Some(false) if correction_holds => Verdict::Corrected,
        Some(false) => Verdict::Refuted,
    }
}
