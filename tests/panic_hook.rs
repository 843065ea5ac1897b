//! The adapter's panic hook: a panic inside an FMI call is kept for the instance's logger (with
//! its location) and printed nowhere; a panic outside any FMI call still reaches the hook the
//! host had before. One test per binary: the hook is process-wide.

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use common::Fmu;
use exosim::fmi2::abi::fmi2Status::*;
use fragile_fmu::Fragile;

static HOST_HOOK_CALLS: AtomicUsize = AtomicUsize::new(0);

#[test]
fn panics_inside_fmi_calls_go_to_the_logger_and_others_to_the_host_hook() {
    std::panic::set_hook(Box::new(|_| {
        HOST_HOOK_CALLS.fetch_add(1, Ordering::SeqCst);
    }));
    let f = Fmu::<Fragile>::initialized(true, &[], &[]);
    assert_eq!(f.set("trigger", 20.0), fmi2OK);
    assert_eq!(f.step(0.0, 0.1), fmi2Fatal);
    let m = f.last_message();
    assert!(
        m.contains("trigger = 20 went above 10 (at tests/fmus/fragile/src/lib.rs:"),
        "{m}"
    );
    assert_eq!(
        HOST_HOOK_CALLS.load(Ordering::SeqCst),
        0,
        "the host's hook saw a panic inside an FMI call"
    );
    let outside = std::panic::catch_unwind(|| panic!("a host panic"));
    assert!(outside.is_err());
    assert_eq!(
        HOST_HOOK_CALLS.load(Ordering::SeqCst),
        1,
        "a panic outside FMI calls must reach the host's hook"
    );
    let _ = std::panic::take_hook();
}
