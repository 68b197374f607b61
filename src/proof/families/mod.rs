//! The proof families: each decides a group of claims by exact
//! computation and returns its obligations. Verdicts are computed here from
//! what the computations found (see [`super::verdict::decide`]).
//!
//! Each family has `run()` (what `verify` runs) and `run_with(&Input)`,
//! where `Input::paper()` holds the inputs `run` uses — the geometry's
//! labels, the claim's expected counts, a coefficient of a closed form — so
//! a mutation test can perturb one and see an obligation fail and the
//! verdict change (`tests/mutation.rs`).

pub mod actuation;
pub mod boxed;
pub mod closed_forms;
pub mod constraints;
pub mod convexity;
pub mod limit;
pub mod manifold;
pub mod mobility;
pub mod parallelepiped;
pub mod poses;
pub mod topology;

use super::verdict::{ClaimResult, Decision, Exactness, Obligation, Witness};
use crate::field::RationalField;
use crate::mechanism::{Identity, Witness as MechWitness};
use std::time::Instant;

/// Run `f`, returning its value and its wall time in seconds.
pub(crate) fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let v = f();
    (v, t.elapsed().as_secs_f64())
}

/// A report witness from a mechanism witness.
pub(crate) fn witness(what: &str, w: &MechWitness) -> Witness {
    Witness {
        point: w.point.iter().map(|(n, v)| (n.clone(), v.to_string())).collect(),
        what: what.to_string(),
        value: w.value().to_string(),
    }
}

/// The obligation "identity `id` holds" (checked iff it does).
pub(crate) fn holds<Q: RationalField>(id: &Identity<Q::Elem>) -> Obligation {
    Obligation::check(format!("{} holds identically", id.name), id.holds())
}

/// The obligation "identity `id` fails, with an exact witness" — a
/// negative control or a refutation of a printed form. It checks only when
/// the identity fails *and* a witness was found.
pub(crate) fn refuted<Q: RationalField>(statement: String, id: &Identity<Q::Elem>) -> Obligation {
    let ok = !id.holds() && id.witness.is_some();
    let o = Obligation::check(statement, ok);
    match &id.witness {
        Some(w) => o.with_witness(witness(&id.name, w)),
        None => o,
    }
}

/// An exact claim result timed from `start`.
pub(crate) fn exact_claim(
    id: &str,
    decision: Decision,
    method: &str,
    start: Instant,
    finding: String,
    obligations: Vec<Obligation>,
) -> ClaimResult {
    ClaimResult::new(id, decision, method, Exactness::Exact, start.elapsed().as_secs_f64(), finding, obligations)
}
