//! A co-simulation instance of an exosim model through its exported C functions, as a host
//! makes one, for the benches and examples that time or count a step (`#[path]`-included).

use std::ffi::CString;

use exosim::fmi2::abi::*;
use exosim::fmi2::export as x;
use exosim::fmi2::guid;
use exosim::import::logger::LogSink;
use exosim::model::Model;

/// A CS instance of `M` after initialization, with the Integer `ints` and then the Real
/// `params` set in initialization mode; panics when a call is refused.
///
/// # Safety
///
/// `log` must outlive the instance (its callbacks are handed over); the caller frees the
/// instance with `fmi2FreeInstance`.
pub unsafe fn instance_with_ints<M: Model>(
    log: &LogSink,
    ints: &[(u32, i32)],
    params: &[(u32, f64)],
) -> fmi2Component {
    let callbacks = log.callbacks();
    let g = CString::new(guid::<M>()).unwrap();
    // SAFETY: the pointers are valid C strings and callbacks for the duration of the calls,
    // and the component is used only after a non-null check.
    unsafe {
        let c = x::instantiate::<M>(
            c"bench".as_ptr(),
            1,
            g.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null(), "fmi2Instantiate failed");
        assert_eq!(
            x::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(x::enter_initialization_mode::<M>(c), fmi2Status::fmi2OK);
        for (vr, v) in ints {
            assert_eq!(x::set_integer::<M>(c, vr, 1, v), fmi2Status::fmi2OK);
        }
        for (vr, v) in params {
            assert_eq!(x::set_real::<M>(c, vr, 1, v), fmi2Status::fmi2OK);
        }
        assert_eq!(x::exit_initialization_mode::<M>(c), fmi2Status::fmi2OK);
        c
    }
}

/// [`instance_with_ints`] with Real parameters only.
///
/// # Safety
///
/// As for [`instance_with_ints`].
pub unsafe fn instance<M: Model>(log: &LogSink, params: &[(u32, f64)]) -> fmi2Component {
    // SAFETY: the caller's promise, passed on.
    unsafe { instance_with_ints::<M>(log, &[], params) }
}
