//! A first-order Gauss–Markov process (Ornstein–Uhlenbeck): `ẋ = −x/τ + σ √(2/τ) w(t)`, `w`
//! white noise of unit intensity, so that `x` is stationary with standard deviation `σ` and
//! autocorrelation `σ² e^(−|Δt|/τ)`.
//!
//! It is discretized exactly: over a step `h`, `x ← a x + σ √(1 − a²) n` with `a = e^(−h/τ)`
//! and `n` standard normal. This is the process's own transition law, not an approximation of
//! the differential equation, so the values at the communication points have the same joint
//! distribution whatever the steps: a run at 0.01 s and one at 1 s sample one process. The
//! generator is `auv_numerics::random::chacha` on stream 0 (the seed as a signed 64-bit
//! integer), and each step takes one Box–Muller pair: the cosine branch for the first process,
//! the sine branch for the second, two independent standard normals.

use auv_numerics::random::{chacha, normal_pair, unit};
use fmi2::{Reader, Writer};
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;

/// Time constant and stationary standard deviation of one process.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Process {
    pub tau: f64,
    pub sigma: f64,
}

impl Process {
    /// `x` after a step of `h`, with the standard normal draw `n`.
    pub fn advance(&self, x: f64, h: f64, n: f64) -> f64 {
        let a = (-h / self.tau).exp();
        // 1 − a² as −expm1(−2h/τ): exact for steps far below τ, where 1 − a² cancels.
        let spread = (-(-2.0 * h / self.tau).exp_m1()).sqrt();
        a * x + self.sigma * spread * n
    }
}

/// The seeded source of pairs of independent standard normals.
#[derive(Clone, Debug)]
pub struct Normals {
    rng: ChaCha20Rng,
}

impl Normals {
    pub fn new(seed: i32) -> Self {
        Normals {
            rng: chacha(i64::from(seed) as u64, 0),
        }
    }

    /// Two independent standard normals (both branches of one Box–Muller transform).
    pub fn pair(&mut self) -> [f64; 2] {
        // 1 − u is in (0, 1]: its logarithm is finite.
        let v = 1.0 - unit(self.rng.next_u64());
        normal_pair(v, unit(self.rng.next_u64()))
    }

    /// The generator's key and position.
    pub fn save(&self, out: &mut Writer) {
        out.bytes(&self.rng.get_seed());
        let pos = self.rng.get_word_pos();
        out.u64(pos as u64);
        out.u64((pos >> 64) as u64);
    }

    pub fn restore(input: &mut Reader) -> Result<Self, String> {
        let key: [u8; 32] = input
            .bytes()?
            .try_into()
            .map_err(|_| "FMU state: the generator key is not 32 bytes".to_string())?;
        let pos = u128::from(input.u64()?) | (u128::from(input.u64()?) << 64);
        let mut rng = ChaCha20Rng::from_seed(key);
        rng.set_word_pos(pos);
        Ok(Normals { rng })
    }
}
