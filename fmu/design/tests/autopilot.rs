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

    let hm = heading::Model {
        a: [
            [-1.18119, 0.275_056_396_8],
            [-0.808_202_099_737_532_8, -1.36119],
        ],
        b: [0.190_030_608, -0.7709],
    };
    let hs = heading::Spec {
        sample_time: 0.2,
        q: [0.0, 1.0, 1.0],
        r: 1.0,
        w: heading::DEFAULT_W,
        v: [heading::DEFAULT_V[0], 0.0],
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
