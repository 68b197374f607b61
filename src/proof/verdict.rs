//! Verdicts on the paper's claims, and the obligations behind them.
//!
//! A verdict (`proved`, `corrected`, `refuted`, `open`) is a finding about
//! the paper. The *obligations* behind it — each identity, each witness,
//! each comparison — are what must check: a run succeeds when every
//! obligation checked, whatever the verdicts say about the paper.
//!
//! What is *checked* is kept apart from what is *reported*: an
//! [`Obligation`] holds a predicate computed at run time and counts in
//! "N obligations, M failed"; a [`Fact`] (a count, a description) is shown
//! in the reports but never counted as checked.
//!
//! **Invariant:** a verdict other than `open` is only ever produced by
//! [`decide`], from predicates computed at run time; [`ClaimResult`],
//! [`Obligation`] and [`Decision`] keep private fields, so no proof family
//! can write a verdict, or a check that cannot fail, by hand.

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
/// witness, a comparison. Its outcome is a predicate computed at run time;
/// counts and descriptions that establish nothing are [`Fact`]s.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Obligation {
    statement: String,
    checked: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    witness: Option<Witness>,
}

impl Obligation {
    /// The obligation `statement`, checked iff `holds` — the value of a
    /// comparison or identity computed at run time, never a literal (a test
    /// reads the sources and fails on `Obligation::check(…, true)`).
    pub fn check(statement: impl Into<String>, holds: bool) -> Self {
        Obligation { statement: statement.into(), checked: holds, witness: None }
    }
    /// The comparison of a count the verdict rests on: checked iff
    /// `counted == expected`. The statement records both numbers
    /// (`what: expected 6, counted 6`).
    pub fn count(what: impl std::fmt::Display, expected: usize, counted: usize) -> Self {
        Obligation::check(format!("{what}: expected {expected}, counted {counted}"), expected == counted)
    }
    /// The same obligation with a witness (of a refutation or a failure).
    pub fn with_witness(mut self, w: Witness) -> Self {
        self.witness = Some(w);
        self
    }
    /// What is established, in one sentence.
    pub fn statement(&self) -> &str {
        &self.statement
    }
    /// Whether the computation established it.
    pub fn checked(&self) -> bool {
        self.checked
    }
    /// The witness, where the obligation is a refutation (or a failure).
    pub fn witness(&self) -> Option<&Witness> {
        self.witness.as_ref()
    }
}

/// Something a computation found and the report shows — a count, a list, a
/// description — that checks nothing by itself and is never counted among
/// the obligations.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Fact {
    statement: String,
    value: String,
}

impl Fact {
    /// The fact `statement` with its computed `value` (canonical text).
    pub fn new(statement: impl Into<String>, value: impl std::fmt::Display) -> Self {
        Fact { statement: statement.into(), value: value.to_string() }
    }
    /// What is reported.
    pub fn statement(&self) -> &str {
        &self.statement
    }
    /// Its value, in canonical text.
    pub fn value(&self) -> &str {
        &self.value
    }
}

/// A structured part of a finding, shown after its paragraph: a list or a
/// table (issue #14: findings as mathematics, not debug-formatted
/// vectors). In every text — the finding itself, list items, table cells —
/// `$…$` marks a formula in the engine's plain text (`$w^2 - 3*z^2$`),
/// which the reports render as MathML (HTML) or Unicode (Markdown).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Block {
    /// A titled list.
    List {
        /// What the items are.
        title: String,
        /// The items.
        items: Vec<String>,
    },
    /// A titled table.
    Table {
        /// What the table shows.
        title: String,
        /// The column heads.
        head: Vec<String>,
        /// The rows (each as long as `head`).
        rows: Vec<Vec<String>>,
    },
}

impl Block {
    /// A list.
    pub fn list(title: impl Into<String>, items: Vec<String>) -> Self {
        Block::List { title: title.into(), items }
    }
    /// A table; a row of another length than `head` is a caller bug (panics).
    pub fn table(title: impl Into<String>, head: &[&str], rows: Vec<Vec<String>>) -> Self {
        assert!(rows.iter().all(|r| r.len() == head.len()), "every row has one cell per column");
        Block::Table { title: title.into(), head: head.iter().map(|h| h.to_string()).collect(), rows }
    }
}

/// A verdict as computed by [`decide`]: the only way to give a
/// [`ClaimResult`] or a [`Reading`] a verdict other than `open`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Decision {
    verdict: Verdict,
}

impl Decision {
    /// The verdict decided.
    pub fn verdict(self) -> Verdict {
        self.verdict
    }
}

/// The usual decision rule: if the printed form holds, `proved`; else, if
/// a derived correction holds, `corrected`; else `refuted`. `None` for a
/// question left undecided means `open`.
pub fn decide(printed_holds: Option<bool>, correction_holds: bool) -> Decision {
    let verdict = match printed_holds {
        None => Verdict::Open,
        Some(true) => Verdict::Proved,
        Some(false) if correction_holds => Verdict::Corrected,
        Some(false) => Verdict::Refuted,
    };
    Decision { verdict }
}

/// One of two natural readings of a claim (CLAIMS.md: "where two natural
/// definitions give different answers, it reports both"), with its own
/// verdict, finding and witness.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Reading {
    name: String,
    verdict: Verdict,
    headline: bool,
    finding: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    witness: Option<Witness>,
}

impl Reading {
    /// The reading `name` (`as printed`, `exact description`, …) with its
    /// decided verdict, finding and witness; `headline` marks the reading
    /// whose verdict is the claim's.
    pub fn new(
        name: impl Into<String>,
        decision: Decision,
        headline: bool,
        finding: impl Into<String>,
        witness: Option<Witness>,
    ) -> Self {
        Reading { name: name.into(), verdict: decision.verdict, headline, finding: finding.into(), witness }
    }
    /// The reading's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Its verdict.
    pub fn verdict(&self) -> Verdict {
        self.verdict
    }
    /// Whether the claim's verdict is this reading's.
    pub fn headline(&self) -> bool {
        self.headline
    }
    /// What was found under this reading.
    pub fn finding(&self) -> &str {
        &self.finding
    }
    /// An exact witness for this reading's verdict.
    pub fn witness(&self) -> Option<&Witness> {
        self.witness.as_ref()
    }
}

/// The verdict of one equation of the paper that a claim rules on by
/// itself (C11: Eq. (17) right, Eq. (18) corrected), with the reason; a
/// claim that rules on its equations only as a whole has none.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct EquationVerdict {
    label: String,
    verdict: Verdict,
    reason: String,
}

impl EquationVerdict {
    /// The equation `label` (`17`) decided by `decision`, for `reason`.
    pub fn new(label: &str, decision: Decision, reason: impl Into<String>) -> Self {
        EquationVerdict { label: label.to_string(), verdict: decision.verdict, reason: reason.into() }
    }
    /// The equation's label (`17`, `1a`).
    pub fn label(&self) -> &str {
        &self.label
    }
    /// Its verdict.
    pub fn verdict(&self) -> Verdict {
        self.verdict
    }
    /// Why (a sentence).
    pub fn reason(&self) -> &str {
        &self.reason
    }
}

/// The outcome of one claim, built only from a [`Decision`] and its
/// obligations ([`ClaimResult::new`]) or as `open` ([`ClaimResult::open`]).
#[derive(Clone, Debug, Serialize)]
pub struct ClaimResult {
    id: String,
    verdict: Verdict,
    method: String,
    exactness: Exactness,
    seconds: f64,
    finding: String,
    obligations: Vec<Obligation>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    facts: Vec<Fact>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    readings: Vec<Reading>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    details: Vec<Block>,
    /// The equations it rules on one by one (in the errata table, not in
    /// the verify JSON).
    #[serde(skip)]
    equations: Vec<EquationVerdict>,
}

impl ClaimResult {
    /// A decided claim: its verdict comes from [`decide`].
    pub fn new(
        id: &str,
        decision: Decision,
        method: impl Into<String>,
        exactness: Exactness,
        seconds: f64,
        finding: impl Into<String>,
        obligations: Vec<Obligation>,
    ) -> Self {
        ClaimResult {
            id: id.to_string(),
            verdict: decision.verdict,
            method: method.into(),
            exactness,
            seconds,
            finding: finding.into(),
            obligations,
            facts: Vec::new(),
            readings: Vec::new(),
            details: Vec::new(),
            equations: Vec::new(),
        }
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
            facts: Vec::new(),
            readings: Vec::new(),
            details: Vec::new(),
            equations: Vec::new(),
        }
    }
    /// The same result with more obligations (for example "the family ran
    /// to completion" on an `open` result whose computation failed).
    pub fn with_obligations(mut self, more: impl IntoIterator<Item = Obligation>) -> Self {
        self.obligations.extend(more);
        self
    }
    /// The same result with facts shown beside its finding.
    pub fn with_facts(mut self, facts: impl IntoIterator<Item = Fact>) -> Self {
        self.facts.extend(facts);
        self
    }
    /// The same result with verdicts of single equations it covers.
    pub fn with_equations(mut self, equations: impl IntoIterator<Item = EquationVerdict>) -> Self {
        self.equations.extend(equations);
        self
    }
    /// The verdict of the equation `label` where the claim rules on it by
    /// itself.
    pub fn equation(&self, label: &str) -> Option<&EquationVerdict> {
        self.equations.iter().find(|e| e.label == label)
    }
    /// The same result with lists and tables shown after its finding.
    pub fn with_details(mut self, details: impl IntoIterator<Item = Block>) -> Self {
        self.details.extend(details);
        self
    }
    /// The lists and tables shown after the finding.
    pub fn details(&self) -> &[Block] {
        &self.details
    }
    /// The same result reported under two (or more) readings. Exactly one
    /// reading must be the headline and carry the claim's verdict; a caller
    /// bug otherwise (panics).
    pub fn with_readings(mut self, readings: Vec<Reading>) -> Self {
        let heads: Vec<&Reading> = readings.iter().filter(|r| r.headline).collect();
        assert!(
            heads.len() == 1 && heads[0].verdict == self.verdict,
            "exactly one headline reading, carrying the claim's verdict"
        );
        self.readings = readings;
        self
    }
    /// The same result with its wall time set to zero (for snapshots).
    pub fn untimed(mut self) -> Self {
        self.seconds = 0.0;
        self
    }
    /// `C01` … `C22`.
    pub fn id(&self) -> &str {
        &self.id
    }
    /// The verdict.
    pub fn verdict(&self) -> Verdict {
        self.verdict
    }
    /// How it was decided, in a few words.
    pub fn method(&self) -> &str {
        &self.method
    }
    /// Exact or numeric.
    pub fn exactness(&self) -> Exactness {
        self.exactness
    }
    /// Wall time of the computations behind the claim.
    pub fn seconds(&self) -> f64 {
        self.seconds
    }
    /// Finding, correction or reason (for `open`), in sentences.
    pub fn finding(&self) -> &str {
        &self.finding
    }
    /// The obligations behind the verdict.
    pub fn obligations(&self) -> &[Obligation] {
        &self.obligations
    }
    /// The facts reported beside the finding (never counted as checked).
    pub fn facts(&self) -> &[Fact] {
        &self.facts
    }
    /// The readings, where the claim is reported under more than one (the
    /// headline reading carries [`Self::verdict`]); empty otherwise.
    pub fn readings(&self) -> &[Reading] {
        &self.readings
    }
    /// Which reading the verdict uses, and the others' verdicts, in one
    /// line for tables (`headline reading: as an exact description …; as
    /// printed (the converse): proved`); `None` with a single reading.
    pub fn readings_note(&self) -> Option<String> {
        let head = self.readings.iter().find(|r| r.headline)?;
        let others: Vec<String> =
            self.readings.iter().filter(|r| !r.headline).map(|r| format!("{}: {}", r.name, r.verdict)).collect();
        Some(format!("headline reading: {}; {}", head.name, others.join("; ")))
    }
    /// Whether every obligation checked.
    pub fn all_checked(&self) -> bool {
        self.obligations.iter().all(|o| o.checked)
    }
}
