//! The values of sample `i`: a function of `(seed, i)` and the table alone.
//!
//! The algorithm, so that a sample can be reproduced by anyone, anywhere:
//! - The generator of sample `i` is ChaCha20 (`auv_numerics::random::chacha`, on
//!   `rand_chacha::ChaCha20Rng`: the original 64-bit-counter / 64-bit-stream layout) with the
//!   32-byte key `seed` as 8 little-endian bytes followed by 24 zero bytes, on stream `i`.
//!   ChaCha20 is a fixed, published function, so the stream of words does not depend on the
//!   crate version, the platform, the thread that runs the sample, or which other samples run.
//! - The random variables draw from it in file order (grid variables draw nothing):
//!   `u = (next_u64 >> 11) · 2⁻⁵³` is uniform on [0, 1);
//!   `uniform`: `low + (high − low) · u`;
//!   `normal`: Box-Muller on two draws, `mean + std · √(−2 ln(1 − u₁)) · cos(2π u₂)`, then
//!   set to the nearer end of `clip` when outside it;
//!   `integer`: `low + r mod n` with `n = high − low + 1` and `r = next_u64` redrawn while it is
//!   in the incomplete last block (`r ≥ 2⁶⁴ − 2⁶⁴ mod n`), so every integer is equally likely;
//!   `choice`: the list entry at an `integer` index in `0..len`.
//! - Grid variables take the point `i mod G` of the full factorial (`G` = product of the list
//!   lengths), the first grid variable slowest, the last fastest, like nested loops in file
//!   order: samples `0..G` run the whole grid once, `G..2G` run it again with new random draws.

use super::spec::{Dispersion, Spec};
use crate::scenario::Value;
use auv_numerics::random::{chacha, normal_pair, unit};
use rand_chacha::rand_core::RngCore;
use rand_chacha::ChaCha20Rng;

/// Uniform on `0..n` (`n` ≥ 1; 0 stands for 2⁶⁴), without modulo bias.
fn below(g: &mut ChaCha20Rng, n: u64) -> u64 {
    if n == 0 {
        return g.next_u64();
    }
    let zone = u64::MAX - (u64::MAX - n + 1) % n;
    loop {
        let r = g.next_u64();
        if r <= zone {
            return r % n;
        }
    }
}

/// The value of every varied variable for sample `i`, in table order.
pub fn sample(spec: &Spec, i: u64) -> Vec<Value> {
    let mut g = chacha(spec.seed, i);
    let sizes = spec.grid_sizes();
    // Mixed-radix digits of i mod G, last grid variable fastest.
    let mut digits = vec![0u64; sizes.len()];
    let mut rest = i % spec.grid_points();
    for (d, n) in digits.iter_mut().zip(&sizes).rev() {
        *d = rest % n;
        rest /= n;
    }
    let mut digits = digits.into_iter();
    spec.varied
        .iter()
        .map(|v| match &v.dispersion {
            Dispersion::Normal { mean, std, clip } => {
                let (u1, u2) = (unit(g.next_u64()), unit(g.next_u64()));
                let z = normal_pair(1.0 - u1, u2)[0];
                let x = mean + std * z;
                Value::Float(clip.map_or(x, |(lo, hi)| x.clamp(lo, hi)))
            }
            Dispersion::Uniform { low, high } => {
                Value::Float(low + (high - low) * unit(g.next_u64()))
            }
            Dispersion::Integer { low, high } => {
                let n = high.wrapping_sub(*low).wrapping_add(1) as u64;
                Value::Int(low.wrapping_add(below(&mut g, n) as i64))
            }
            Dispersion::Choice(list) => list[below(&mut g, list.len() as u64) as usize].clone(),
            Dispersion::Grid(list) => {
                let d = digits.next().expect("one digit per grid variable");
                list[d as usize].clone()
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::VarRef;
    use crate::sweep::spec::Varied;

    fn spec(dispersions: Vec<Dispersion>) -> Spec {
        Spec {
            samples: 1,
            seed: 7,
            varied: dispersions
                .into_iter()
                .enumerate()
                .map(|(k, dispersion)| Varied {
                    name: format!("a.v{k}"),
                    target: VarRef::parse(&format!("a.v{k}")).unwrap(),
                    dispersion,
                    span: 0..0,
                })
                .collect(),
            outputs: Vec::new(),
            record: Vec::new(),
        }
    }

    fn float(v: &Value) -> f64 {
        v.as_f64().unwrap()
    }

    #[test]
    fn a_sample_depends_on_seed_and_index_only() {
        let s = spec(vec![Dispersion::Uniform {
            low: 0.0,
            high: 1.0,
        }]);
        assert_eq!(sample(&s, 3), sample(&s, 3));
        assert_ne!(sample(&s, 3), sample(&s, 4));
        let mut t = s.clone();
        t.seed = 8;
        assert_ne!(sample(&s, 3), sample(&t, 3));
    }

    #[test]
    fn normal_moments_and_clip() {
        let s = spec(vec![Dispersion::Normal {
            mean: 2.0,
            std: 0.5,
            clip: None,
        }]);
        let x: Vec<f64> = (0..20_000).map(|i| float(&sample(&s, i)[0])).collect();
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (x.len() - 1) as f64;
        // Standard errors: 0.5/√20000 = 0.0035 for the mean, ~0.5 % for the std.
        assert!((mean - 2.0).abs() < 0.015, "mean {mean}");
        assert!((var.sqrt() - 0.5).abs() < 0.015, "std {}", var.sqrt());
        let c = spec(vec![Dispersion::Normal {
            mean: 0.0,
            std: 1.0,
            clip: Some((-0.5, 0.5)),
        }]);
        let y: Vec<f64> = (0..2000).map(|i| float(&sample(&c, i)[0])).collect();
        assert!(y.iter().all(|v| (-0.5..=0.5).contains(v)));
        assert!(
            y.contains(&0.5) && y.contains(&-0.5),
            "clipped draws sit at the ends"
        );
    }

    #[test]
    fn integers_and_choices_cover_their_range() {
        let s = spec(vec![
            Dispersion::Integer { low: -2, high: 2 },
            Dispersion::Choice(vec![Value::Bool(true), Value::Bool(false)]),
        ]);
        let mut seen = [0u32; 5];
        let mut trues = 0;
        for i in 0..5000 {
            let v = sample(&s, i);
            let Value::Int(k) = v[0] else { panic!("{v:?}") };
            seen[(k + 2) as usize] += 1;
            trues += (v[1] == Value::Bool(true)) as u32;
        }
        assert!(seen.iter().all(|&n| (900..1100).contains(&n)), "{seen:?}");
        assert!((2350..2650).contains(&trues), "{trues}");
        let full = spec(vec![Dispersion::Integer {
            low: i64::MIN,
            high: i64::MAX,
        }]);
        assert_ne!(sample(&full, 0), sample(&full, 1));
    }

    #[test]
    fn grid_is_a_full_factorial_in_file_order() {
        let ints = |v: &[i64]| Dispersion::Grid(v.iter().map(|&x| Value::Int(x)).collect());
        let mut s = spec(vec![
            ints(&[1, 2]),
            Dispersion::Uniform {
                low: 0.0,
                high: 1.0,
            },
            ints(&[10, 20, 30]),
        ]);
        s.samples = 12;
        let points: Vec<(f64, f64)> = (0..12)
            .map(|i| {
                let v = sample(&s, i);
                (float(&v[0]), float(&v[2]))
            })
            .collect();
        assert_eq!(
            &points[..6],
            [
                (1., 10.),
                (1., 20.),
                (1., 30.),
                (2., 10.),
                (2., 20.),
                (2., 30.)
            ]
        );
        assert_eq!(
            &points[6..],
            &points[..6],
            "the second round repeats the grid"
        );
        assert_ne!(sample(&s, 0)[1], sample(&s, 6)[1], "with new random draws");
    }
}
