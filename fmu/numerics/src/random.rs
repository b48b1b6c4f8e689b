//! Seeded random numbers. Two generators, because two kinds of stream exist and each must stay
//! what it is (a changed stream changes every noisy result and every campaign's table):
//!
//! - [`chacha`]: ChaCha20 keyed by a 64-bit seed (its 8 little-endian bytes, then zeros) on a
//!   chosen stream. The sweep draws sample `i` on stream `i`; the sea FMU draws on stream 0.
//!   ChaCha20 is a published function, so the numbers are the same on every machine.
//! - [`splitmix64`]: SplitMix64 on one `u64` of state, for the plant's sensor noise (its state
//!   is one word of the FMU state) and for test points.
//!
//! Uniforms come from the top 53 bits of a 64-bit draw ([`unit`](fn@unit) on [0, 1),
//! [`open_unit`] on (0, 1]); normals from the Box–Muller transform ([`normal_pair`]).

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha20Rng;
use std::f64::consts::TAU;

/// ChaCha20 keyed by `seed` (little-endian, then 24 zero bytes), on stream `stream`.
pub fn chacha(seed: u64, stream: u64) -> ChaCha20Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    let mut g = ChaCha20Rng::from_seed(key);
    g.set_stream(stream);
    g
}

/// The next SplitMix64 output; `state` advances by the golden-ratio increment.
pub fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

const TWO_TO_53: f64 = (1u64 << 53) as f64;

/// Uniform on [0, 1) from the top 53 bits of `bits`.
pub fn unit(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / TWO_TO_53)
}

/// Uniform on (0, 1] from the top 53 bits `k` of `bits`: `(k + ½)·2⁻⁵³` rounded to the nearest
/// double. Below one half that is the midpoint of [`unit`](fn@unit)'s grid; above, the half
/// rounds to even, and the top draw gives 1. Never 0, so its logarithm is finite. (The plant's
/// sensor noise draws from it, and its stream stays as it is.)
pub fn open_unit(bits: u64) -> f64 {
    ((bits >> 11) as f64 + 0.5) / TWO_TO_53
}

/// Two independent standard normals by Box–Muller: radius `√(−2 ln v)`, angle `2π w`, the
/// cosine branch first. `v` in (0, 1] (so `1 − unit(..)` or `open_unit(..)`), `w` in [0, 1).
pub fn normal_pair(v: f64, w: f64) -> [f64; 2] {
    let radius = (-2.0 * v.ln()).sqrt();
    let (sin, cos) = (TAU * w).sin_cos();
    [radius * cos, radius * sin]
}
