//! The registry of proof families, in the order `verify` runs them.

use super::families;
use super::family::Family;
use crate::field::{QMal, QNum};
pub use crate::mechanism::check::Backend;
use crate::mechanism::rotation::RotationModel;

/// The `run` of a family module: its `run_on` on the paper's inputs with
/// the rotation model given, over the backend asked for (monomorphised once
/// per backend, so num runs every algorithm on num's own integers). A
/// family that computes no rotation (`no_rotation`) runs on the paper's
/// inputs whatever the model.
macro_rules! on_backend {
    ($m:ident) => {
        |b: Backend, r: RotationModel| match b {
            Backend::Malachite => families::$m::run_on(QMal, &families::$m::Input::paper().with_rotation(r)),
            Backend::Num => families::$m::run_on(QNum, &families::$m::Input::paper().with_rotation(r)),
        }
    };
    ($m:ident, no_rotation) => {
        |b: Backend, _: RotationModel| match b {
            Backend::Malachite => families::$m::run_on(QMal, &families::$m::Input::paper()),
            Backend::Num => families::$m::run_on(QNum, &families::$m::Input::paper()),
        }
    };
}

/// Every proof family, in run order. Each has a binary of the same name in
/// `proofs/`.
pub fn families() -> Vec<Family> {
    vec![
        Family {
            name: "constraints",
            description: "derive the twelve constraints from the geometry; compare with Eqs. (1a)-(1f); BP",
            claims: &["C01", "C02"],
            // The constraints are derived from the geometry alone: no rotation.
            run: on_backend!(constraints, no_rotation),
        },
        Family {
            name: "closed-forms",
            description:
                "Chen's closed forms proved identically; Eq. (13) derived; Eq. (18) per direction; motion properties",
            claims: &["C04", "C05", "C06", "C07", "C08", "C09", "C10", "C11", "C12"],
            run: on_backend!(closed_forms),
        },
        Family {
            name: "rotational-manifold",
            description:
                "C03: rank-stratified prime decomposition of the minors of [A|c]; components of {(R, b)}; sampling",
            claims: &["C03"],
            run: on_backend!(manifold),
        },
        Family {
            name: "mobility",
            description: "exact rank of the twist Jacobian at BP, CBP and along each motion type",
            claims: &["C20"],
            run: on_backend!(mobility),
        },
        Family {
            name: "limit",
            description: "the physical limit of the type I continuum (Eq. (5)) and what happens on it",
            claims: &["C18"],
            run: on_backend!(limit),
        },
        Family {
            name: "singular-poses",
            description: "exact catalog of BP, CBP, CP, TV, TF, RBP: constraints, coincidences, edge contacts, counts",
            claims: &["C13", "C14", "C15", "C16", "C17", "C19"],
            run: on_backend!(poses),
        },
        Family {
            name: "topology",
            description: "graph of singular poses and checked motions; complete real motions; actuation (C21)",
            claims: &["C21"],
            run: on_backend!(topology),
        },
        Family {
            name: "convexity",
            description: "C22: exact convex hull of the TF configuration; face stability; |b| extreme at TF",
            claims: &["C22"],
            run: on_backend!(convexity),
        },
    ]
}

/// The family called `name`.
pub fn family(name: &str) -> Option<Family> {
    families().into_iter().find(|f| f.name == name)
}
