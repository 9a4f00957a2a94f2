//! The crate's seeded random numbers: small, fast and the same on every platform and release,
//! which reproducible identification starts, FE start vectors and shipped recordings need
//! (Marsaglia 2003, "Xorshift RNGs"; Vigna 2016 for the `*` scrambler).

/// Marsaglia's xorshift64 (13, 7, 17): uniform numbers in [0, 1) from the top 53 bits.
#[derive(Debug, Clone)]
pub(crate) struct XorShift64(u64);

impl XorShift64 {
    /// A generator from a non-zero state, as is (the FE start vectors and tests use fixed ones).
    pub fn from_state(state: u64) -> XorShift64 {
        XorShift64(state.max(1))
    }

    /// A generator from any seed: the seed spread by the golden-ratio multiplier, made odd.
    pub fn from_seed(seed: u64) -> XorShift64 {
        XorShift64(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// xorshift64* (12, 25, 27, then Vigna's multiplier): uniform numbers in (0, 1), never 0, for
/// Box–Muller. A separate sequence from [`XorShift64`] because the shipped recordings were made
/// with it and must regenerate byte for byte.
#[derive(Debug, Clone)]
pub(crate) struct XorShift64Star(u64);

impl XorShift64Star {
    pub fn from_seed(seed: u64) -> XorShift64Star {
        XorShift64Star(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn next_open(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        ((x >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
}
