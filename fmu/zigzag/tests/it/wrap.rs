//! The angle change's wrap into (−π, π].

use auv_zigzag::wrap;
use std::f64::consts::PI;

#[test]
fn wrap_is_into_minus_pi_pi() {
    for (x, w) in [
        (0.1, 0.1),
        (-0.1, -0.1),
        (PI, PI),
        (-PI, PI),
        (3.0 * PI, PI),
        (7.0, 7.0 - 2.0 * PI),
    ] {
        assert!((wrap(x) - w).abs() < 1e-15, "{x}: {}", wrap(x));
    }
}
