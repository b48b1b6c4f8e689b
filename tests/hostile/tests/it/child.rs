//! Running a case in a child process: its text comes back, a crash and a hang are named.

use auv_hostile::child::*;
use std::time::Duration;

// Tests run on threads of the test harness; these children only
// compute and write, so the lock caveat does not bite them.
#[test]
fn returns_text_catches_a_crash_and_a_hang() {
    // Far longer than the cases that end take on a loaded machine: only the hang waits it out.
    let t = Duration::from_secs(60);
    assert_eq!(run(t, || "fine".into()), Outcome::Done("fine".into()));
    let crash = run(t, || unsafe {
        libc::abort();
    });
    assert_eq!(
        crash,
        Outcome::Crashed(format!("killed by signal {}", libc::SIGABRT))
    );
    let blocked = run(Duration::from_millis(200), || loop {
        std::thread::sleep(Duration::from_millis(10));
    });
    assert_eq!(blocked, Outcome::Hung, "past the wall-clock limit");
    let busy = run(Duration::from_secs(1), || {
        let mut x = 0u64;
        loop {
            x = std::hint::black_box(x.wrapping_add(1));
        }
    });
    assert_eq!(busy, Outcome::Hung, "past the CPU limit");
}
