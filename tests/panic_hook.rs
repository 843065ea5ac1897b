//! The adapter's panic hook: a panic inside an FMI call is kept for the instance's logger (with
//! its location) and printed nowhere; a panic outside any FMI call still reaches the hook the
//! host had before. One test per binary: the hook is process-wide.

mod common;

use std::cell::RefCell;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::Sender;

use common::Fmu;
use exosim::fmi2::abi::fmi2Status::{self, *};
use fragile_fmu::Fragile;

static HOST_HOOK_CALLS: AtomicUsize = AtomicUsize::new(0);

#[test]
fn panics_inside_fmi_calls_go_to_the_logger_and_others_to_the_host_hook() {
    std::panic::set_hook(Box::new(|info| {
        HOST_HOOK_CALLS.fetch_add(1, Ordering::SeqCst);
        // Shown with a failure (the test's output is captured): the assertions' own panics
        // come here too.
        eprintln!("the host's hook: {info}");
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

    // An FMI call from a thread-local's destructor, after the adapter's own thread-locals of the
    // thread may be gone: the panic is still caught, logged and kept from the host's hook.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        LATE.with(|late| *late.0.borrow_mut() = Some((Fmu::initialized(true, &[], &[]), tx)));
        // A panic inside an FMI call after `LATE` was set up: the adapter's thread-local for
        // the panic's message is first used now, so its destructor runs before `LATE`'s.
        let f = Fmu::<Fragile>::initialized(true, &[], &[]);
        assert_eq!(f.set("trigger", 20.0), fmi2OK);
        assert_eq!(f.step(0.0, 0.1), fmi2Fatal);
    })
    .join()
    .expect("the thread ran");
    let (status, message) = rx.recv().expect("the destructor's report");
    assert_eq!(status, fmi2Fatal, "{message}");
    assert!(message.contains("trigger = 20 went above 10"), "{message}");
    assert_eq!(
        HOST_HOOK_CALLS.load(Ordering::SeqCst),
        1,
        "the host's hook saw a panic inside an FMI call made from a thread-local's destructor"
    );
    let _ = std::panic::take_hook();
}

/// A `Fragile` instance stepped into its panic by the destructor of a thread-local, with the
/// channel that reports the step's status and last message.
struct Late(RefCell<Option<LateStep>>);

type LateStep = (Fmu<Fragile>, Sender<(fmi2Status, String)>);

thread_local! {
    static LATE: Late = const { Late(RefCell::new(None)) };
}

impl Drop for Late {
    fn drop(&mut self) {
        if let Some((f, tx)) = self.0.borrow_mut().take() {
            assert_eq!(f.set("trigger", 20.0), fmi2OK);
            let status = f.step(0.0, 0.1);
            let _ = tx.send((status, f.last_message()));
        }
    }
}
