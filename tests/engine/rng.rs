//! The seeded generator of the randomised algorithms and tests.

use tetrapair::rng::SplitMix64;

/// The reference outputs of splitmix64 for seed 0 (from the published C
/// implementation).
#[test]
fn splitmix64_known_answers() {
    let mut r = SplitMix64::new(0);
    assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
    assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
}
