//! `auv-numerics`: the angle wrap, the hash and the generators that the FMUs and the master
//! share. A changed stream would change every noisy result, so the streams' first values are
//! pinned here.

use auv_numerics::angle::wrap;
use auv_numerics::hash::{fnv1a, FNV_OFFSET};
use auv_numerics::random::{chacha, normal_pair, open_unit, splitmix64, unit};
use rand_chacha::rand_core::RngCore;
use std::f64::consts::PI;

#[test]
fn wrap_is_into_minus_pi_pi_and_leaves_an_angle_in_it_unchanged() {
    for (x, w) in [
        (PI, PI),
        (-PI, PI),
        (3.0 * PI, PI),
        (7.0, 7.0 - 2.0 * PI),
        (-7.0, -7.0 + 2.0 * PI),
        (6.2, 6.2 - 2.0 * PI),
    ] {
        assert!((wrap(x) - w).abs() < 1e-15, "{x}: {}", wrap(x));
    }
    for x in [0.0, -0.0, 0.1, -0.1, 1e-300, -3.1, 3.1, PI, -PI + 1e-15] {
        assert_eq!(wrap(x).to_bits(), x.to_bits(), "{x}");
    }
    assert!(wrap(f64::NAN).is_nan());
}

#[test]
fn fnv1a_is_the_published_hash() {
    // The FNV test vectors: the empty string is the basis, "a" and "foobar" as published.
    assert_eq!(fnv1a(b"", FNV_OFFSET), FNV_OFFSET);
    assert_eq!(fnv1a(b"a", FNV_OFFSET), 0xaf63_dc4c_8601_ec8c);
    assert_eq!(fnv1a(b"foobar", FNV_OFFSET), 0x8594_4171_f739_67e8);
}

#[test]
fn splitmix64_is_the_published_generator() {
    // The reference implementation's first outputs from state 1234567.
    let mut s = 1_234_567u64;
    let first: Vec<u64> = (0..3).map(|_| splitmix64(&mut s)).collect();
    assert_eq!(
        first,
        [
            6_457_827_717_110_365_317,
            3_203_168_211_198_807_973,
            9_817_491_932_198_370_423
        ]
    );
}

#[test]
fn uniforms_stay_in_their_intervals_at_the_ends() {
    assert_eq!(unit(0), 0.0);
    assert!(unit(u64::MAX) < 1.0);
    assert!(open_unit(0) > 0.0);
    assert_eq!(open_unit(u64::MAX), 1.0);
    assert_eq!(open_unit(1 << 11), 1.5 / (1u64 << 53) as f64);
    assert!(normal_pair(1.0, 0.0) == [0.0, 0.0]);
    assert!(normal_pair(open_unit(0), 0.25)
        .iter()
        .all(|z| z.is_finite()));
}

#[test]
fn chacha_streams_differ_and_stream_zero_is_the_plain_key() {
    use rand_chacha::rand_core::SeedableRng;
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&42u64.to_le_bytes());
    let mut plain = rand_chacha::ChaCha20Rng::from_seed(key);
    let mut zero = chacha(42, 0);
    let mut one = chacha(42, 1);
    let (a, b, c) = (plain.next_u64(), zero.next_u64(), one.next_u64());
    assert_eq!(a, b);
    assert_ne!(b, c);
}

#[test]
fn normals_have_unit_variance() {
    let mut g = chacha(7, 3);
    let n = 200_000;
    let (mut s, mut ss) = (0.0, 0.0);
    for _ in 0..n / 2 {
        let (v, w) = (1.0 - unit(g.next_u64()), unit(g.next_u64()));
        for z in normal_pair(v, w) {
            s += z;
            ss += z * z;
        }
    }
    let mean = s / n as f64;
    let var = ss / n as f64 - mean * mean;
    assert!(
        mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
        "mean {mean}, var {var}"
    );
}
