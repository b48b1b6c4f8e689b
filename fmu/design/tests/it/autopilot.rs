//! The autopilot designs of `auv_design::autopilot`: the seed 001 figures through the function
//! LqgAutopilot calls, and inputs outside their domain refused by name.

use auv_design::autopilot::{heading, lqg, pid, DesignError};

fn seed001_spec() -> lqg::Spec {
    lqg::Spec {
        sample_time: 0.2,
        b_scale: 1.5,
        depth_gain: 3.08,
        q: [1.0, 1.0, 1.0],
        r: 1.0,
        poles: [0.3, 0.31, 0.32, 0.33],
        disturbance_observer: false,
        pitch_rate: None,
    }
}

fn seed001_model() -> lqg::Model {
    lqg::Model::seed001(-0.15, 0.1289, 0.072, 28.0 / 12.0, 2.1)
}

/// HeadingAutopilot's defaults (seed 001 ch. V in SI).
fn heading_model() -> heading::Model {
    heading::Model {
        a: [
            [-1.18119, 0.275_056_396_8],
            [-0.808_202_099_737_532_8, -1.36119],
        ],
        b: [0.190_030_608, -0.7709],
    }
}

fn heading_spec() -> heading::Spec {
    heading::Spec {
        sample_time: 0.2,
        q: [0.0, 1.0, 1.0],
        r: 1.0,
        w: heading::DEFAULT_W,
        v: heading::DEFAULT_V,
    }
}

#[test]
fn lqg_design_gives_seed001_ch6_gains() {
    let d = lqg::design(&seed001_model(), &seed001_spec()).unwrap();
    let close = |x: f64, want: f64, tol: f64| (x - want).abs() <= tol;
    for (k, want) in d.gains.k.iter().zip([1.0429, 2.5733, -0.7562]) {
        assert!(close(*k, want, 5e-5), "K {:?}", d.gains.k);
    }
    assert!(close(d.gains.n, -0.2455, 5e-5), "N {}", d.gains.n);
    for (l, want) in d.gains.l.iter().zip([-0.298, -0.653, 0.571]) {
        assert!(close(l[0], want, 5e-4), "L {:?}", d.gains.l);
    }
}

#[test]
fn inputs_outside_their_domain_are_named() {
    let invalid = |e: DesignError| match e {
        DesignError::Invalid(p) => p.to_string(),
        DesignError::Failed(m) => panic!("expected an invalid parameter, got {m}"),
    };
    let m = seed001_model();
    let mut s = seed001_spec();
    s.poles[1] = -1.0;
    assert_eq!(
        invalid(lqg::design(&m, &s).unwrap_err()),
        "parameter observer_pole_2 = -1 must be inside (-1, 1)"
    );
    let mut s = seed001_spec();
    s.depth_gain = 0.0;
    assert_eq!(
        invalid(lqg::check(&m, &s, lqg::design(&m, &seed001_spec()).unwrap().gains).unwrap_err()),
        "parameter depth_gain = 0 must not be 0"
    );
    let mut bad = m.clone();
    bad.ac[2][1] = f64::INFINITY;
    assert_eq!(
        invalid(lqg::design(&bad, &seed001_spec()).unwrap_err()),
        "parameter Ac[3,2] = inf is not a finite number"
    );

    let hm = heading_model();
    let hs = heading::Spec {
        v: [heading::DEFAULT_V[0], 0.0],
        ..heading_spec()
    };
    assert_eq!(
        invalid(heading::design(&hm, &hs).unwrap_err()),
        "parameter V_2 = 0 must be > 0"
    );
    let ok = heading::Spec {
        v: heading::DEFAULT_V,
        ..hs
    };
    assert!(heading::design(&hm, &ok).is_ok());

    let p = pid::Spec {
        speed: 1.885,
        pitch_bandwidth: 0.8,
        heading_bandwidth: 0.4,
        damping: 0.9,
        integral_ratio: 0.2,
        filter_ratio: 10.0,
        depth_ratio: 4.0,
        sample_time: f64::NAN,
    };
    assert_eq!(
        pid::validate(&p).unwrap_err().to_string(),
        "parameter sample_time = NaN is not a finite number"
    );
}

/// Absurd but finite values a caller may set (fmi2SetReal takes any double).
const EXTREME: [f64; 9] = [
    1.7e308, -1.7e308, 1e300, -1e300, 1e154, 1e-300, 5e-324, -5e-324, 0.0,
];

/// `design` on every spec with one input replaced by an extreme value: a result or an error,
/// never a panic (the FMUs run these designs behind the C ABI).
fn never_panics<M: Clone, S: Clone>(
    what: &str,
    model: &M,
    spec: &S,
    slots: usize,
    set: fn(&mut M, &mut S, usize, f64),
    design: fn(&M, &S) -> Result<(), String>,
) {
    let mut panicked = Vec::new();
    for slot in 0..slots {
        for x in EXTREME {
            let (mut m, mut s) = (model.clone(), spec.clone());
            set(&mut m, &mut s, slot, x);
            let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| design(&m, &s)));
            if run.is_err() {
                panicked.push(format!("input {slot} = {x:e}"));
            }
        }
    }
    assert!(panicked.is_empty(), "{what} panicked: {panicked:?}");
}

#[test]
fn extreme_finite_inputs_give_errors_not_panics() {
    let (hm, hs) = (heading_model(), heading_spec());
    never_panics(
        "heading",
        &hm,
        &hs,
        16,
        |m, s, i, x| match i {
            0..=3 => m.a[i / 2][i % 2] = x,
            4 | 5 => m.b[i - 4] = x,
            6 => s.sample_time = x,
            7..=9 => s.q[i - 7] = x,
            10 => s.r = x,
            11..=13 => s.w[i - 11] = x,
            _ => s.v[i - 14] = x,
        },
        |m, s| heading::design(m, s).map(|_| ()).map_err(|e| e.to_string()),
    );
    // The fuzzer's HeadingAutopilot seed 1519 (W_1) and 1913 (Q_1): an SVD panicked on NaN.
    let mut s = hs.clone();
    s.q[0] = 1.7e308;
    let e = heading::design(&hm, &s).unwrap_err().to_string();
    assert!(e.contains("Q_1..Q_3") && e.contains("1.7e308"), "{e}");
    let mut s = hs.clone();
    s.w[0] = 1.7e308;
    let e = heading::design(&hm, &s).unwrap_err().to_string();
    assert!(e.contains("W_1..W_3") && e.contains("1.7e308"), "{e}");
    let mut spec = seed001_spec();
    spec.disturbance_observer = true;
    spec.pitch_rate = Some(0.5);
    never_panics(
        "lqg",
        &seed001_model(),
        &spec,
        25,
        |m, s, i, x| match i {
            0..=8 => m.ac[i / 3][i % 3] = x,
            9..=11 => m.bc[i - 9] = x,
            12 => s.sample_time = x,
            13 => s.b_scale = x,
            14 => s.depth_gain = x,
            15..=17 => s.q[i - 15] = x,
            18 => s.r = x,
            19..=22 => s.poles[i - 19] = x,
            _ => s.pitch_rate = Some(x),
        },
        |m, s| lqg::design(m, s).map(|_| ()).map_err(|e| e.to_string()),
    );
}
