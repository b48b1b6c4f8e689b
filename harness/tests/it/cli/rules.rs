//! The command line's own rules: the times it accepts, the line its signal handler prints.

use auv_harness::cli::interrupt::{signal_name, BURST, HANDLED};
use auv_harness::cli::times::{parse_step, parse_time};
use std::time::Duration;

#[test]
fn infinite_times_are_refused() {
    assert!(parse_time("inf").is_err());
    assert!(parse_time("NaN").is_err());
    assert!(parse_step("0").is_err());
    assert_eq!(parse_time("12.5"), Ok(12.5));
}

#[test]
fn the_handlers_line_names_the_burst_interval() {
    assert_eq!(BURST, Duration::from_secs(1));
    for (signal, line) in HANDLED {
        let text = std::str::from_utf8(line).unwrap();
        assert!(text.starts_with(&format!("auv-cosim: {}: ", signal_name(signal))));
        assert!(
            text.contains("1 s or more later") && text.ends_with(")\n"),
            "{text}"
        );
    }
}
