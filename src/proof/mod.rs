//! Proofs: the paper's claims, obligations and verdicts, the proof
//! families and the driver that runs them.

pub mod claims;
pub mod data;
pub mod families;
pub mod family;
pub mod registry;
pub mod side;
pub mod verdict;

pub use claims::{all_claims, claim, Claim};
pub use data::{FamilyData, TopologyData};
pub use family::{
    run_family, run_family_in, run_family_on, verify, verify_in, verify_on, Family, FamilyOutcome, Formula,
    VerifyReport,
};
pub use registry::Backend;
pub use verdict::{
    decide, Block, ClaimResult, Decision, EquationVerdict, Exactness, Fact, Obligation, Reading, Verdict, Witness,
};
