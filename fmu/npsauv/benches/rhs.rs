//! Cost of one evaluation of the right-hand side in `f64`, the floor under every plant step:
//! AuvPlant's 0.01 s step is one RK4 step, four evaluations. And, in the same rounds, the
//! part of it no rewrite of the equations' arithmetic can touch without moving bits: the three
//! `sin_cos` calls on φ, θ, ψ that each evaluation makes.
//!
//! The states are those of a maneuvering vehicle (rudder 0.1 rad, stern planes 0.05 rad,
//! 1500 rpm, from 1.885 m/s: AuvPlant's starts), one per 0.01 s over 200 s, so that the
//! arguments vary as in a run. Rounds alternate the two measurements; medians are printed.
//!
//! Run: cargo bench -p npsauv --bench rhs
//! (`-- 1`: one round; under `valgrind --tool=callgrind --toggle-collect='*derivatives_f64*'`
//! the instructions per evaluation count without the machine's load.)

use npsauv::{ix, Actuators, Inputs, Plant, Vehicle, N_STATES};
use std::hint::black_box;
use std::time::Instant;

const H: f64 = 0.01;
const STEPS: usize = 20_000;
/// Rounds unless the command line gives a number (`-- 1` under callgrind).
const ROUNDS: usize = 21;

/// The states along the maneuver, one per step, integrated with RK4 as AuvPlant does.
fn trajectory(plant: &Plant, u: &Inputs<f64>) -> Vec<[f64; N_STATES]> {
    let mut x = [0.0; N_STATES];
    x[ix::U] = 1.885;
    x[ix::N] = 1500.0;
    let add = |x: &[f64; N_STATES], k: &[f64; N_STATES], s: f64| -> [f64; N_STATES] {
        std::array::from_fn(|i| x[i] + s * k[i])
    };
    (0..STEPS)
        .map(|_| {
            let f = |x: &[f64; N_STATES]| plant.derivatives_f64(x, u);
            let k1 = f(&x);
            let k2 = f(&add(&x, &k1, H / 2.0));
            let k3 = f(&add(&x, &k2, H / 2.0));
            let k4 = f(&add(&x, &k3, H));
            x = std::array::from_fn(|i| {
                x[i] + H / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            x
        })
        .collect()
}

/// Seconds per item of `f` over every state.
fn per_state(states: &[[f64; N_STATES]], f: impl Fn(&[f64; N_STATES]) -> f64) -> f64 {
    let start = Instant::now();
    let sum: f64 = states.iter().map(|x| f(black_box(x))).sum();
    black_box(sum);
    start.elapsed().as_secs_f64() / states.len() as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let plant = Plant::new(Vehicle::nps_auv_ii(), Actuators::default()).expect("NPS AUV II");
    let u = Inputs::commands([0.1, 0.05, 0.0, 0.0, 1500.0]);
    let states = trajectory(&plant, &u);
    let rounds = std::env::args()
        .nth(1)
        .map_or(ROUNDS, |n| n.parse().expect("ROUNDS is a number"));
    let (mut rhs, mut trig) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        rhs.push(per_state(&states, |x| {
            plant.derivatives_f64(x, black_box(&u)).iter().sum()
        }));
        trig.push(per_state(&states, |x| {
            [ix::PHI, ix::THETA, ix::PSI]
                .iter()
                .map(|&i| {
                    let (s, c) = x[i].sin_cos();
                    s + c
                })
                .sum()
        }));
    }
    let (rhs, trig) = (median(rhs), median(trig));
    println!(
        "npsauv right-hand side in f64: {:.1} ns per evaluation, {:.3} µs per 0.01 s RK4 step (4 evaluations); \
         its three sin_cos calls {:.1} ns ({:.0} %) (medians of {rounds} alternating rounds over {STEPS} states)",
        rhs * 1e9,
        4.0 * rhs * 1e6,
        trig * 1e9,
        100.0 * trig / rhs
    );
}
