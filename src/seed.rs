//! Seeds and streams: everything random in a run derives from its one `--seed` through
//! [`derive_seed`] (splitmix64's finaliser over the seed and a stream number), so that the planner,
//! the drawn truth, the sensor noise of each step and a policy's own choices are independent and
//! reproducible. Below both the interpreter and the backends: the simulator derives its noise per
//! step without knowing the interpreter.

/// Derive an independent seed for one use of the run's seed (splitmix64).
pub fn derive_seed(seed: u64, stream: u64) -> u64 {
    let mut z = seed ^ stream.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The planner's stream: the initial particles, the action sets, resampling.
pub const STREAM_PLANNER: u64 = 1;
/// The simulated truth drawn from the prior (`draw_truth`).
pub const STREAM_TRUTH: u64 = 2;
/// The simulator's sensor noise; step `k`'s noise comes from `derive_seed(noise_seed, k)`.
pub const STREAM_NOISE: u64 = 3;
/// The random choices of the `random` policy and the particles of the `pomdp-qmdp` macro actions.
pub const STREAM_POLICY: u64 = 4;

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny generator, seeded once per particle and sweep
/// for that particle's Metropolis proposal (a few draws each, where seeding ChaCha would cost more
/// than the draws).
pub(crate) struct SplitMix(pub(crate) u64);

impl rand::TryRng for SplitMix {
    type Error = std::convert::Infallible;

    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        Ok(z ^ (z >> 31))
    }

    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        Ok((self.try_next_u64()? >> 32) as u32)
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
        for chunk in dst.chunks_mut(8) {
            let bytes = self.try_next_u64()?.to_le_bytes();
            chunk.copy_from_slice(&bytes[..chunk.len()]);
        }
        Ok(())
    }
}
