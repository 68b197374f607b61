//! The registry of proof families, in the order `verify` runs them.

use super::families;
use super::family::Family;

/// Every proof family, in run order. Each has a binary of the same name in
/// `proofs/`.
pub fn families() -> Vec<Family> {
    vec![
        Family {
            name: "constraints",
            description: "derive the twelve constraints from the geometry; compare with Eqs. (1a)-(1f); BP",
            claims: &["C01", "C02"],
            run: families::constraints::run,
        },
        Family {
            name: "closed-forms",
            description:
                "Chen's closed forms proved identically; Eq. (13) derived; Eq. (18) per direction; motion properties",
            claims: &["C04", "C05", "C06", "C07", "C08", "C09", "C10", "C11", "C12"],
            run: families::closed_forms::run,
        },
        Family {
            name: "rotational-manifold",
            description:
                "C03: rank-stratified prime decomposition of the minors of [A|c]; components of {(R, b)}; sampling",
            claims: &["C03"],
            run: families::manifold::run,
        },
        Family {
            name: "mobility",
            description: "exact rank of the twist Jacobian at BP, CBP and along each motion type",
            claims: &["C20"],
            run: families::mobility::run,
        },
        Family {
            name: "limit",
            description: "the physical limit of the type I continuum (Eq. (5)) and what happens on it",
            claims: &["C18"],
            run: families::limit::run,
        },
        Family {
            name: "singular-poses",
            description: "exact catalog of BP, CBP, CP, TV, TF, RBP: constraints, coincidences, edge contacts, counts",
            claims: &["C13", "C14", "C15", "C16", "C17", "C19"],
            run: families::poses::run,
        },
        Family {
            name: "topology",
            description: "graph of singular poses and checked motions; complete real motions; actuation (C21)",
            claims: &["C21"],
            run: families::topology::run,
        },
        Family {
            name: "convexity",
            description: "C22: exact convex hull of the TF configuration; face stability; |b| extreme at TF",
            claims: &["C22"],
            run: families::convexity::run,
        },
    ]
}

/// The family called `name`.
pub fn family(name: &str) -> Option<Family> {
    families().into_iter().find(|f| f.name == name)
}
