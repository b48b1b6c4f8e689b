//! The recording's parts that a whole `.rrd` would not show one by one: the ensemble envelope,
//! row ids as Rerun counts them, blueprint ids and value ranges, the vehicle's attitude.

use auv_harness::recording::blueprint::{id_bytes, id_string, padded, view_id};
use auv_harness::recording::columns::row_ids;
use auv_harness::recording::ensemble::{envelope, group};
use auv_harness::recording::euler_to_quat;
use auv_harness::sweep::Trace;
use rerun::log::{ChunkId, RowId};

#[test]
fn envelope_over_the_samples_that_reach_a_point() {
    let t = |v: &[f64]| Trace {
        times: (0..v.len()).map(|i| i as f64).collect(),
        values: vec![v.to_vec()],
    };
    let (a, b, c) = (t(&[1.0, 2.0, 3.0]), t(&[3.0, 4.0, 5.0]), t(&[5.0]));
    let (times, [lo, mean, hi]) = envelope(&[&a, &b, &c], 0);
    assert_eq!(times, [0.0, 1.0, 2.0]);
    assert_eq!(lo, [1.0, 2.0, 3.0]);
    assert_eq!(mean, [3.0, 3.0, 4.0]);
    assert_eq!(hi, [5.0, 4.0, 5.0]);
    assert_eq!(group("plant.z"), "/ensemble/plant/z");
    assert_eq!(group("depth_error"), "/ensemble/depth_error");
}

#[test]
fn row_ids_are_those_rerun_counts() {
    let first = RowId::from_tuid((*ChunkId::new()).next());
    let ours = row_ids(first, 5);
    let theirs: Vec<RowId> = std::iter::successors(Some(first), |r| Some(r.next()))
        .take(5)
        .collect();
    assert_eq!(ours, RowId::arrow_from_slice(&theirs));
    let wrapping = RowId::from_u128(7 << 64 | u128::from(u64::MAX));
    assert_eq!(
        row_ids(wrapping, 2),
        RowId::arrow_from_slice(&[wrapping, wrapping.next()])
    );
}

#[test]
fn ids_are_distinct_and_hyphenated() {
    let a = view_id(0);
    assert_ne!(a, view_id(1));
    assert_ne!(id_string(id_bytes(1, 3)), id_string(id_bytes(2, 3)));
    let hex = a.trim_start_matches("view/");
    assert_eq!(hex.len(), 36);
    assert_eq!(
        hex.split('-').map(str::len).collect::<Vec<_>>(),
        [8, 4, 4, 4, 12]
    );
}

#[test]
fn ranges_have_room() {
    assert_eq!(padded(0.0, 10.0), (-0.5, 10.5));
    let (lo, hi) = padded(2.0, 2.0);
    assert!(lo < 2.0 && hi > 2.0);
    let (lo, hi) = padded(0.0, 0.0);
    assert!(lo < 0.0 && hi > 0.0);
}

#[test]
fn quaternion_of_pure_yaw() {
    let q = euler_to_quat(0.0, 0.0, std::f64::consts::FRAC_PI_2);
    let s = std::f32::consts::FRAC_1_SQRT_2;
    assert!((q[2] - s).abs() < 1e-6 && (q[3] - s).abs() < 1e-6, "{q:?}");
}
