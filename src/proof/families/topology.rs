//! Proof family `topology`: the graph of singular poses and the motions
//! between them (issue #6 §3), every edge checked exactly, the complete
//! real motions with their poles, branches and components, and claim C21
//! (the actuation of Section 3, Fig. 8; see
//! [`crate::mechanism::actuation`]).
//!
//! Family-level obligations (in [`FamilyOutcome::checks`]): one per edge
//! (the closed-form family at the edge's parameter has the target pose's
//! labelled vertices), and a negative control (a deliberately wrong edge
//! rejected with the differing vertex as witness). The graph goes to
//! [`FamilyData::topology`](crate::proof::FamilyData::topology).

use crate::error::Result;
use crate::field::{QMal, RationalField};
use crate::mechanism::constraints;
use crate::mechanism::labels::{PoseId, Target};
use crate::mechanism::poses::catalog::{self, Catalog};
use crate::mechanism::topology::TopologyData;
use crate::mechanism::topology::{self, edge_label, full, EdgeMotion, EdgeSpec, Graph};
use crate::proof::family::FamilyOutcome;
use crate::proof::verdict::{Obligation, Witness};

pub use super::actuation::Input;

/// The topology graph with its circles and components (the typed value of
/// key `topology`), and the family-level obligations.
pub fn topology_data<Q: RationalField>(cat: &Catalog<Q>) -> Result<(Graph<Q>, TopologyData, Vec<Obligation>)> {
    let mechanism = crate::mechanism::linkage::Mechanism::cube().with_rotation(cat.model);
    let sys = constraints::derive_for(&mechanism, cat.field.q().clone())?;
    let (graph, fams) = topology::graph(&sys, cat)?;
    let mut checks = Vec::new();
    for e in &graph.edges {
        let statement = if e.motion == EdgeMotion::Translation {
            format!(
                "edge {} -> {} ({}): {} translated by beta*b satisfies all twelve constraints identically in beta (beta = 1 is {})",
                e.from,
                e.to,
                edge_label(e),
                e.from,
                e.to
            )
        } else {
            format!(
                "edge {} -> {} ({}): the closed-form motion has exactly the vertices of {} at its start and of {} at tan(theta/2) = {}",
                e.from,
                e.to,
                edge_label(e),
                e.from,
                e.to,
                e.tan_half
            )
        };
        let mut o = Obligation::check(statement, e.checked);
        if let Some((what, got, want)) = &e.mismatch {
            o = o.with_witness(Witness {
                point: vec![("edge".into(), format!("{} -> {}", e.from, e.to))],
                what: what.clone(),
                value: format!("{got} (target {want})"),
            });
        }
        checks.push(o);
    }
    // Negative control: type 3 about (1,1,1) at 45 deg (s = (sqrt(6) - sqrt(3))/3) claimed to reach TF (1,1,1).
    let f = &cat.field;
    let k = f.k();
    use crate::field::Ring;
    let root = |n: u64| {
        f.sqrt_int(n).ok_or_else(|| crate::error::Error::Unsupported { what: format!("sqrt({n}) is not in K") })
    };
    let s45 = k.sub(&root(6)?, &root(3)?);
    let s45 = k.mul(&s45, &f.ratio(1, 3));
    let type3 = fams.type3.first().ok_or_else(|| crate::error::Error::Unsupported {
        what: "the topology graph has no type 3 family for the negative control".into(),
    })?;
    let wrong = EdgeSpec {
        family: type3,
        from: PoseId::BP,
        from_param: (f.int(1), f.int(0)),
        to: PoseId::from_bp(Target::Tf([1, 1, 1])),
        param: (f.int(1), s45),
    };
    let bad = topology::check_edge(cat, &graph.extra, &wrong)?;
    let mut neg = Obligation::check(
        "negative control: the wrong edge BP -> TF (1,1,1) by type 3 at 45 deg is rejected, with the differing vertex",
        !bad.checked && bad.mismatch.is_some(),
    );
    if let Some((what, got, want)) = &bad.mismatch {
        neg = neg.with_witness(Witness {
            point: vec![("edge".into(), "BP -> TF (1,1,1) at 45 deg".into())],
            what: what.clone(),
            value: format!("{got} (target {want})"),
        });
    }
    checks.push(neg);
    let circles = full::circles(cat, &graph.extra, &fams)?;
    let data = graph.data(circles);
    Ok((graph, data, checks))
}

/// Run the family on the paper's inputs.
pub fn run() -> Result<FamilyOutcome> {
    run_with(&Input::paper())
}

/// Run the family on the inputs `input` (those of C21), over malachite.
pub fn run_with(input: &Input) -> Result<FamilyOutcome> {
    run_on(QMal, input)
}

/// Run the family on the inputs `input`, with coefficients in `q` (either
/// backend; the report is the same text on both).
pub fn run_on<Q: RationalField + 'static>(q: Q, input: &Input) -> Result<FamilyOutcome> {
    let cat = catalog::cube_catalog_model(q.clone(), input.rotation)?;
    let (_graph, data, checks) = topology_data(cat)?;
    let claims = vec![super::actuation::c21_on(q, input)?];
    let mut out = FamilyOutcome::new("topology", claims, Vec::new());
    out.checks = checks;
    out.data.set_topology(data)?;
    Ok(out)
}
