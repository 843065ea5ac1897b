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
    let m = f.step_into_panic("trigger", 20.0, 0.0);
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
    // thread may be gone: the panic is still caught and logged and, where the call depth is a
    // native thread-local (Linux), kept from the host's hook.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        LATE.with(|late| *late.0.borrow_mut() = Some((Fmu::initialized(true, &[], &[]), tx)));
        // A panic inside an FMI call after `LATE` was set up: the adapter's thread-local for
        // the panic's message is first used now, so its destructor runs before `LATE`'s.
        Fmu::<Fragile>::initialized(true, &[], &[]).step_into_panic("trigger", 20.0, 0.0);
    })
    .join()
    .expect("the thread ran");
    let (set, status, messages) = rx.recv().expect("the destructor's report");
    let message = messages.last().cloned().unwrap_or_default();
    assert_eq!((set, status), (fmi2OK, fmi2Fatal), "{messages:?}");
    assert!(message.contains("trigger = 20 went above 10"), "{message}");
    // Pins the order the check above relies on: Rust's thread-local destructors run in reverse
    // order of registration on Linux, so the message's thread-local is gone in `LATE`'s
    // destructor and the location is lost. Were it not, the test would pass with the guard of
    // 499ee26 too (whose depth sat in the same destroyed thread-local).
    #[cfg(target_os = "linux")]
    {
        assert!(
            !message.contains("(at "),
            "the panic message's thread-local outlived LATE: {message}"
        );
        assert_eq!(
            HOST_HOOK_CALLS.load(Ordering::SeqCst),
            1,
            "the host's hook saw a panic inside an FMI call made from a thread-local's destructor"
        );
    }
    let _ = std::panic::take_hook();
}

/// A `Fragile` instance stepped into its panic by the destructor of a thread-local, with the
/// channel that reports the status of setting its trigger, the step's status and the log.
struct Late(RefCell<Option<LateStep>>);

/// The instance and the channel for the status of setting `trigger`, of the step and the log.
type LateStep = (Fmu<Fragile>, Sender<(fmi2Status, fmi2Status, Vec<String>)>);

thread_local! {
    static LATE: Late = const { Late(RefCell::new(None)) };
}

// Nothing here may panic: a panic in a thread-local's destructor aborts the test process.
impl Drop for Late {
    fn drop(&mut self) {
        if let Some((f, tx)) = self.0.borrow_mut().take() {
            let set = f.set("trigger", 20.0);
            let status = f.step(0.0, 0.1);
            let messages = f.log.take().into_iter().map(|r| r.message).collect();
            let _ = tx.send((set, status, messages));
        }
    }
}
