//! The one seeded pseudo-random generator of tetrapair: splitmix64
//! (Steele, Lea, Flood 2014). Every randomised step (evaluation points of
//! the factoriser, random polynomials of Cantor–Zassenhaus, numeric
//! sampling starts) draws from it with a fixed seed, so every run takes
//! the same steps and prints the same bytes.

/// A splitmix64 generator: the state advances by the golden-ratio
/// increment and each output is a bijective mix of the state.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator with this seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A uniform float in [−1, 1) (for numeric sampling only).
    pub fn signed_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}
