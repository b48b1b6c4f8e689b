//! The right-hand side against MSS `npsauv.m`, and its exact derivatives.

use npsauv::*;

const X0: [f64; 17] = [
    1.5, 0.05, -0.02, 0.01, -0.02, 0.02, 0.0, 0.0, 10.0, 0.02, -0.05, 0.2, 0.1, -0.1, 0.05, 0.05,
    1200.0,
];
const UI: [f64; 5] = [0.1, -0.1, 0.05, 0.05, 1200.0];

fn plant(crossflow: Crossflow, rigid_body: RigidBodySigns) -> Plant {
    let mut v = Vehicle::nps_auv_ii();
    v.crossflow = crossflow;
    v.rigid_body = rigid_body;
    Plant::new(v, Actuators::default()).unwrap()
}

/// `shared/reference/npsauv2.md`: ẋ(1:12) of MSS at one state.
#[test]
fn reproduces_the_mss_test_point() {
    let d = plant(Crossflow::Mss, RigidBodySigns::Mss).derivatives(&X0, &Inputs::commands(UI));
    #[rustfmt::skip]
    let want = [
        -1.1732209035e-03, -1.4761742787e-02, 3.0748686718e-02, -2.8362165603e-02, 2.8973553720e-02, -2.1989112445e-02,
        1.4591821651, 3.4720571603e-01, 5.5996427244e-02, 9.0193813416e-03, -2.0395973467e-02, 1.9620547375e-02,
    ];
    for i in 0..12 {
        let rel = (d[i] - want[i]).abs() / want[i].abs();
        // The reference has 11 significant digits: 1e-9 relative is its resolution.
        assert!(
            rel < 1e-9,
            "state {i}: got {:.12e}, want {:.12e} (rel {rel:.1e})",
            d[i],
            want[i]
        );
    }
    // Actuators: (command - position) / T.
    for k in 0..5 {
        assert!((d[12 + k] - (UI[k] - X0[12 + k]) / 0.1).abs() < 1e-12);
    }
}

/// The alternative formulations differ from MSS only in the terms they name.
#[test]
fn alternatives_change_only_their_terms() {
    let mss = plant(Crossflow::Mss, RigidBodySigns::Mss).derivatives(&X0, &Inputs::commands(UI));
    let gauss =
        plant(Crossflow::Gauss, RigidBodySigns::Mss).derivatives(&X0, &Inputs::commands(UI));
    let dtn =
        plant(Crossflow::Mss, RigidBodySigns::Dtnsrdc).derivatives(&X0, &Inputs::commands(UI));
    for i in 6..17 {
        assert_eq!(mss[i], gauss[i]);
        assert_eq!(mss[i], dtn[i]);
    }
    assert!(
        (mss[4] - gauss[4]).abs() > 1e-6,
        "pitch crossflow term must change"
    );
    assert!(
        (mss[2] - dtn[2]).abs() > 1e-3,
        "heave Coriolis sign must change"
    );
    // Gauss quadrature of a smooth integrand is close to the rectangle rule.
    for i in 0..6 {
        assert!(
            (mss[i] - gauss[i]).abs() < 0.2 * mss[i].abs() + 1e-3,
            "state {i}"
        );
    }
}

/// Straight, level flight at 1.83 m/s and its steady rpm: where the control
/// design linearizes, and where the crossflow speed is exactly zero.
const STRAIGHT: [f64; 17] = [
    1.83,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    1456.2677292908425,
];
const STRAIGHT_UI: [f64; 5] = [0.0, 0.0, 0.0, 0.0, 1456.2677292908425];

/// Dual-number derivatives against central differences, every state and
/// input, at a maneuvering state and in straight flight.
#[test]
fn dual_derivatives_match_central_differences() {
    let cases = [
        (Crossflow::Mss, RigidBodySigns::Mss, X0, UI),
        (Crossflow::Gauss, RigidBodySigns::Dtnsrdc, X0, UI),
        (Crossflow::Mss, RigidBodySigns::Mss, STRAIGHT, STRAIGHT_UI),
        (Crossflow::Gauss, RigidBodySigns::Mss, STRAIGHT, STRAIGHT_UI),
    ];
    for (cf, rb, x0, u0) in cases {
        let p = plant(cf, rb);
        let f = |x: &[f64; 17], u: &[f64; 5]| p.derivatives(x, &Inputs::commands(*u));
        let base = f(&x0, &u0);
        for k in 0..22 {
            let mut xd = x0.map(|v| Dual::new(v, 0.0));
            let mut ud = u0.map(|v| Dual::new(v, 0.0));
            let (mut xp, mut xm, mut up, mut um) = (x0, x0, u0, u0);
            let h = if k == 16 || k == 21 { 1e-2 } else { 1e-6 };
            if k < 17 {
                xd[k].d = 1.0;
                xp[k] += h;
                xm[k] -= h;
            } else {
                ud[k - 17].d = 1.0;
                up[k - 17] += h;
                um[k - 17] -= h;
            }
            let exact = p.derivatives(&xd, &Inputs::commands(ud));
            let (fp, fm) = (f(&xp, &up), f(&xm, &um));
            for i in 0..17 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let scale = 1e-6 * (1.0 + fd.abs());
                assert!(
                    (exact[i].d - fd).abs() < scale,
                    "∂f{i}/∂{k} at {x0:?}: dual {} vs fd {fd}",
                    exact[i].d
                );
                assert_eq!(
                    exact[i].v, base[i],
                    "dual value part must equal the f64 value"
                );
            }
        }
    }
}

/// Steady straight flight: at n rpm the surge settles where thrust = drag,
/// u = 0.012 · n · 2π/60 (η = 1), and everything else stays still.
#[test]
fn steady_speed_is_0_012_n() {
    let p = plant(Crossflow::Mss, RigidBodySigns::Mss);
    for rpm in [500.0, 1000.0, 1500.0] {
        let u = 0.012 * rpm * 2.0 * std::f64::consts::PI / 60.0;
        let mut x = [0.0; 17];
        x[ix::U] = u;
        x[ix::N] = rpm;
        let d = p.derivatives(&x, &Inputs::commands([0.0, 0.0, 0.0, 0.0, rpm]));
        // η = 1 up to MSS's 1e-10 guard on u.
        assert!(d[ix::U].abs() < 1e-8, "u̇ = {} at {rpm} rpm", d[ix::U]);
    }
}

/// The integrator's `derivatives_f64` (AVX2 where the CPU has it) gives the generic `f64`
/// evaluation's bits, over random states and inputs, both crossflow forms, with and without a
/// current. On a CPU without AVX2 both are the same code.
#[test]
fn the_cpu_specific_evaluation_has_the_generic_bits() {
    use auv_numerics::random::{splitmix64, unit};
    let mut seed = 7u64;
    let mut draw = |scale: f64| (2.0 * unit(splitmix64(&mut seed)) - 1.0) * scale;
    for crossflow in [Crossflow::Mss, Crossflow::Gauss] {
        let p = plant(crossflow, RigidBodySigns::Mss);
        for k in 0..2000 {
            let x: [f64; 17] = std::array::from_fn(|i| X0[i] * (1.0 + draw(0.5)) + draw(0.1));
            let mut inp = Inputs::commands(std::array::from_fn(|i| UI[i] * (1.0 + draw(1.0))));
            if k % 2 == 1 {
                inp.current_speed = draw(1.0);
                inp.current_direction = draw(3.0);
                inp.current_w = draw(0.1);
            }
            let generic = p.derivatives(&x, &inp);
            let specific = p.derivatives_f64(&x, &inp);
            assert_eq!(
                generic.map(f64::to_bits),
                specific.map(f64::to_bits),
                "{crossflow:?}, draw {k}"
            );
        }
    }
}
