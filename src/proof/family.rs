//! Proof families: groups of claims decided by one computation (one
//! verification binary in `proofs/` each), and the driver that runs them
//! all into a [`VerifyReport`].
//!
//! **Invariant:** the report lists every claim of `data/CLAIMS.md`, once; a
//! claim no family decides appears as `open` with the reason "not yet
//! implemented".
//!
//! **Invariant:** every key of the structured data ([`FamilyData`]) comes
//! from one family; a second producer is
//! [`Error::DuplicateData`](crate::error::Error::DuplicateData).

use super::claims::all_claims;
use super::data::FamilyData;
use super::registry::Backend;
use super::verdict::{ClaimResult, Obligation, Verdict};
use crate::error::Result;
use crate::mechanism::rotation::RotationModel;
use serde::Serialize;
use std::time::Instant;

/// A derived formula, in canonical text and LaTeX.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Formula {
    /// A stable name (`coplanarity P1P2|Q3Q4`, `b type I xy`, …).
    pub name: String,
    /// Canonical plain text.
    pub text: String,
    /// LaTeX.
    pub latex: String,
}

/// What one family produced.
#[derive(Clone, Debug, Serialize)]
pub struct FamilyOutcome {
    /// The family's name.
    pub family: String,
    /// The claims it decided.
    pub claims: Vec<ClaimResult>,
    /// The formulas it derived.
    pub formulas: Vec<Formula>,
    /// Wall time of the whole family.
    pub seconds: f64,
    /// Obligations of the family that belong to no single claim (for
    /// example the exact check of each edge of the topology graph). They
    /// count like claim obligations: one that fails fails the family.
    pub checks: Vec<Obligation>,
    /// Structured results other than verdicts (components, sampling,
    /// topology); `verify --format json` writes each present field as a
    /// top-level key. Keys are unique across families (see
    /// [`FamilyData::merge`]).
    pub data: FamilyData,
}

impl FamilyOutcome {
    /// An outcome with no family-level checks and no data (the time is
    /// filled in by [`run_family`]).
    pub fn new(family: &str, claims: Vec<ClaimResult>, formulas: Vec<Formula>) -> Self {
        FamilyOutcome {
            family: family.to_string(),
            claims,
            formulas,
            seconds: 0.0,
            checks: Vec::new(),
            data: FamilyData::default(),
        }
    }
    /// Whether every obligation of every claim, and every family-level
    /// check, checked.
    pub fn all_checked(&self) -> bool {
        self.claims.iter().all(|c| c.all_checked()) && self.checks.iter().all(|o| o.checked())
    }
    /// Number of obligations (claims' and family-level) and number that
    /// failed. Facts are not obligations and are not counted.
    pub fn obligation_counts(&self) -> (usize, usize) {
        counts(&self.claims, &self.checks)
    }
}

/// A proof family.
#[derive(Clone, Copy)]
pub struct Family {
    /// Name, also the name of its binary in `proofs/`.
    pub name: &'static str,
    /// One line on what it proves.
    pub description: &'static str,
    /// The claims it decides.
    pub claims: &'static [&'static str],
    /// The computation, over the rational backend given, with the rotation
    /// model given (the Euler–Rodrigues matrix in `verify`; a faulty model
    /// only in the mutation tests, the seam of issue #24 section 1). It
    /// returns the claims' results; an `Err` means the computation itself
    /// broke, and its claims' obligations fail.
    pub run: fn(Backend, RotationModel) -> Result<FamilyOutcome>,
}

/// Run one family over malachite (see [`run_family_on`]).
pub fn run_family(f: &Family) -> FamilyOutcome {
    run_family_on(f, Backend::Malachite)
}

/// Run one family over `backend` on the paper's model (see
/// [`run_family_in`]).
pub fn run_family_on(f: &Family, backend: Backend) -> FamilyOutcome {
    run_family_in(f, backend, RotationModel::EULER_RODRIGUES)
}

/// Run one family over `backend` with the rotation model `model`, timing
/// it and turning an error into failed obligations. A panic inside the
/// family (a bug: the families check what they index) is caught and
/// reported the same way, as a failed obligation that says so, so that
/// `verify` still reports every family.
pub fn run_family_in(f: &Family, backend: Backend, model: RotationModel) -> FamilyOutcome {
    let start = Instant::now();
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| (f.run)(backend, model)));
    let outcome = caught.unwrap_or_else(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "no message".into());
        Err(crate::error::Error::Unsupported { what: format!("the family panicked: {msg}") })
    });
    let seconds = start.elapsed().as_secs_f64();
    let completed = outcome.is_ok();
    match outcome {
        Ok(mut o) => {
            o.seconds = seconds;
            o
        }
        Err(e) => {
            let ran = Obligation::check(format!("family `{}` runs to completion ({e})", f.name), completed);
            FamilyOutcome {
                family: f.name.to_string(),
                claims: f
                    .claims
                    .iter()
                    .map(|id| {
                        ClaimResult::open(id, format!("the computation failed: {e}")).with_obligations([ran.clone()])
                    })
                    .collect(),
                formulas: Vec::new(),
                seconds,
                checks: Vec::new(),
                data: FamilyData::default(),
            }
        }
    }
}

/// Number of obligations of `claims` and `checks`, and number that failed.
fn counts(claims: &[ClaimResult], checks: &[Obligation]) -> (usize, usize) {
    let all = claims.iter().map(|c| c.obligations().len()).sum::<usize>() + checks.len();
    let failed = claims.iter().flat_map(|c| c.obligations()).chain(checks).filter(|o| !o.checked()).count();
    (all, failed)
}

/// Timing of one family in a report.
#[derive(Clone, Debug, Serialize)]
pub struct FamilySummary {
    /// Family name.
    pub name: String,
    /// Wall time.
    pub seconds: f64,
    /// Number of obligations.
    pub obligations: usize,
    /// Number of obligations that failed.
    pub failed: usize,
}

/// The reason of an `open` claim whose family was not run (outside the
/// selection of `verify --claim`); `--strict` does not judge such claims.
pub const NOT_RUN: &str = "not run (outside --claim)";

/// The result of running proof families: every claim, every formula.
#[derive(Clone, Debug, Serialize)]
pub struct VerifyReport {
    /// One result per claim of CLAIMS.md, in identifier order.
    pub claims: Vec<ClaimResult>,
    /// Every derived formula, in family order.
    pub formulas: Vec<Formula>,
    /// Per-family timings.
    pub families: Vec<FamilySummary>,
    /// Family-level checks (see [`FamilyOutcome::checks`]), in family
    /// order.
    pub checks: Vec<Obligation>,
    /// Structured results of the families (see [`FamilyOutcome::data`]),
    /// serialized as top-level keys.
    #[serde(flatten)]
    pub data: FamilyData,
}

impl VerifyReport {
    /// Assemble a report from family outcomes: every claim of CLAIMS.md
    /// appears once; undecided ones are `open`. Two families producing the
    /// same data key is
    /// [`Error::DuplicateData`](crate::error::Error::DuplicateData).
    pub fn assemble(outcomes: &[FamilyOutcome]) -> Result<Self> {
        let mut claims = Vec::new();
        for c in all_claims() {
            let found = outcomes.iter().flat_map(|o| &o.claims).find(|r| r.id() == c.id);
            claims.push(match found {
                Some(r) => r.clone(),
                // A claim some registered family decides was left out by
                // the caller's selection (`verify --claim`).
                None if super::registry::families().iter().any(|f| f.claims.contains(&c.id.as_str())) => {
                    ClaimResult::open(&c.id, NOT_RUN)
                }
                None => ClaimResult::open(&c.id, "not yet implemented"),
            });
        }
        let mut data = FamilyData::default();
        for o in outcomes {
            data.merge(o.data.clone())?;
        }
        Ok(VerifyReport {
            claims,
            formulas: outcomes.iter().flat_map(|o| o.formulas.clone()).collect(),
            families: outcomes
                .iter()
                .map(|o| {
                    let (n, failed) = o.obligation_counts();
                    FamilySummary { name: o.family.clone(), seconds: o.seconds, obligations: n, failed }
                })
                .collect(),
            checks: outcomes.iter().flat_map(|o| o.checks.clone()).collect(),
            data,
        })
    }
    /// Whether every obligation of every claim, and every family-level
    /// check, checked.
    pub fn all_checked(&self) -> bool {
        self.claims.iter().all(|c| c.all_checked()) && self.checks.iter().all(|o| o.checked())
    }
    /// Number of obligations (claims' and family-level checks) and number
    /// that failed. Facts are not obligations and are not counted.
    pub fn obligation_totals(&self) -> (usize, usize) {
        counts(&self.claims, &self.checks)
    }
    /// Number of claims still `open`.
    pub fn open_count(&self) -> usize {
        self.claims.iter().filter(|c| c.verdict() == Verdict::Open).count()
    }
    /// Number of claims still `open` among those that ran (a claim outside
    /// the selection of `verify --claim`, reason [`NOT_RUN`], is not
    /// counted).
    pub fn open_ran_count(&self) -> usize {
        self.claims.iter().filter(|c| c.verdict() == Verdict::Open && c.finding() != NOT_RUN).count()
    }
    /// The process exit status: 0 when every obligation checked (and, with
    /// `strict`, no claim is open, run or not), 1 otherwise.
    pub fn exit_code(&self, strict: bool) -> i32 {
        i32::from(!(self.all_checked() && (!strict || self.open_count() == 0)))
    }
    /// The exit status of a run of selected families (`verify --claim`):
    /// as [`exit_code`](Self::exit_code), but `strict` judges only the
    /// claims that ran. For a run of every family the two agree.
    pub fn exit_code_of_run(&self, strict: bool) -> i32 {
        i32::from(!(self.all_checked() && (!strict || self.open_ran_count() == 0)))
    }
}

/// Run the given families in order over malachite (see [`verify_on`]).
pub fn verify(families: &[Family], progress: &mut dyn FnMut(&FamilyOutcome)) -> Result<VerifyReport> {
    verify_on(families, Backend::Malachite, progress)
}

/// Run the given families in order over `backend`, calling `progress`
/// after each; an `Err` only when two families produce the same data key
/// ([`Error::DuplicateData`](crate::error::Error::DuplicateData)). The
/// report does not name the backend: it is the same text on both (the
/// front ends say which one ran).
pub fn verify_on(
    families: &[Family],
    backend: Backend,
    progress: &mut dyn FnMut(&FamilyOutcome),
) -> Result<VerifyReport> {
    verify_in(families, backend, RotationModel::EULER_RODRIGUES, progress)
}

/// [`verify_on`] with the rotation model `model` (the seam through which
/// the mutation tests run every family on a faulty model; `verify` runs
/// the Euler–Rodrigues matrix).
pub fn verify_in(
    families: &[Family],
    backend: Backend,
    model: RotationModel,
    progress: &mut dyn FnMut(&FamilyOutcome),
) -> Result<VerifyReport> {
    let outcomes = run_concurrently(families, backend, model, progress);
    VerifyReport::assemble(&outcomes)
}

/// Run the independent work of this process (the families of `verify`,
/// the analyses of a symbolic box) on `threads` threads: rayon's global
/// pool, built once before any work starts. Without a call the pool has
/// rayon's default size (`RAYON_NUM_THREADS`, else one thread per core).
/// Every result is the same for any number of threads (only the timings
/// differ). Errors when the pool was already built (a second call).
pub fn use_threads(threads: usize) -> std::result::Result<(), rayon::ThreadPoolBuildError> {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build_global()
}

/// Run `families` side by side on rayon's pool (they are independent: each
/// computes from the paper's inputs, and the one shared value, the pose
/// catalog, is built once and read by all), started in registry order
/// (first in, first out), and return their outcomes in registry order.
/// `progress` is called on the calling thread, in registry order, as soon
/// as a family and all before it have finished, so the progress lines and
/// the report are those of a sequential run; only the timings differ
/// (issue #13 goal 5: the whole `verify` on both cores).
fn run_concurrently(
    families: &[Family],
    backend: Backend,
    model: RotationModel,
    progress: &mut dyn FnMut(&FamilyOutcome),
) -> Vec<FamilyOutcome> {
    let (tx, rx) = std::sync::mpsc::channel::<(usize, FamilyOutcome)>();
    std::thread::scope(|s| {
        s.spawn(move || {
            rayon::scope_fifo(|sc| {
                for (i, f) in families.iter().enumerate() {
                    let tx = tx.clone();
                    sc.spawn_fifo(move |_| {
                        // The receiver lives until every family reported.
                        let _ = tx.send((i, run_family_in(f, backend, model)));
                    });
                }
            });
        });
        let mut slots: Vec<Option<FamilyOutcome>> = families.iter().map(|_| None).collect();
        let mut next = 0;
        for (i, o) in rx {
            slots[i] = Some(o);
            while let Some(Some(done)) = slots.get(next) {
                progress(done);
                next += 1;
            }
        }
        // A family that panicked sent nothing: the scope re-raises its
        // panic when it joins the thread, as a sequential run would.
        slots.into_iter().flatten().collect()
    })
}
