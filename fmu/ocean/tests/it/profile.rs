//! The depth profile alone: linear between its points, held beyond its ends, depths refused
//! unless they increase.

use auv_ocean::profile::Profile;

#[test]
fn linear_between_points_held_beyond_the_ends() {
    let p = Profile::new(&[0.0, 10.0, 30.0], &[0.5, 0.3, 0.1], &[0.0, 1.0, 3.0]).unwrap();
    assert_eq!(p.at(-5.0), (0.5, 0.0));
    assert_eq!(p.at(0.0), (0.5, 0.0));
    let (s, d) = p.at(5.0);
    assert!((s - 0.4).abs() < 1e-15 && (d - 0.5).abs() < 1e-15);
    assert_eq!(p.at(10.0), (0.3, 1.0));
    let (s, d) = p.at(20.0);
    assert!((s - 0.2).abs() < 1e-15 && (d - 2.0).abs() < 1e-15);
    assert_eq!(p.at(30.0), (0.1, 3.0));
    assert_eq!(p.at(1e6), (0.1, 3.0));
    let one = Profile::new(&[4.0], &[0.2], &[1.5]).unwrap();
    assert_eq!(one.at(-1.0), (0.2, 1.5));
    assert_eq!(one.at(100.0), (0.2, 1.5));
}

#[test]
fn depths_must_increase() {
    let e = Profile::new(&[0.0, 20.0, 20.0], &[0.0; 3], &[0.0; 3]).unwrap_err();
    assert!(
        e.contains("depth[3] = 20 is not below depth[2] = 20"),
        "{e}"
    );
    let e = Profile::new(&[5.0, 1.0], &[0.0; 2], &[0.0; 2]).unwrap_err();
    assert!(e.starts_with("parameter depth[2] = 1"), "{e}");
    assert!(Profile::new(&[], &[], &[]).is_err());
}
