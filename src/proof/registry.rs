//! The registry of proof families, in the order `verify` runs them.

use super::family::Family;

/// Every proof family, in run order. Each has a binary of the same name in
/// `proofs/`.
pub fn families() -> Vec<Family> {
    Vec::new()
}

/// The family called `name`.
pub fn family(name: &str) -> Option<Family> {
    families().into_iter().find(|f| f.name == name)
}
