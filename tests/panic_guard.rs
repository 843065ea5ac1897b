//! A panic inside model code never unwinds into the host: the call returns fmi2Fatal with a
//! logged reason, and the instance refuses everything after it but fmi2FreeInstance.

mod common;

use common::Fmu;
use exosim::fmi2::abi::fmi2Status::*;
use fragile_fmu::Fragile;

#[test]
fn dahlquist_decays_to_the_exact_value() {
    // x(1) = exp(-1) within the FMU tolerance 1e-6 relative, h = 0.1 (Reference FMUs' Dahlquist).
    let f = Fmu::<Fragile>::initialized(true, &[], &[]);
    f.run(0.0, 0.1, 1.0);
    let x = f.get("x");
    assert!((x - (-1.0f64).exp()).abs() <= 1e-6 * x, "x(1) = {x}");
}

#[test]
fn a_panic_becomes_fmi2_fatal() {
    let f = Fmu::<Fragile>::initialized(true, &[], &[]);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    let m = f.step_into_panic("trigger", 20.0, 0.1);
    assert!(
        m.contains("panic") && m.contains("trigger = 20 went above 10"),
        "{m}"
    );
    assert_eq!(
        f.set("trigger", 0.0),
        fmi2Fatal,
        "a fatal instance refuses further calls"
    );
    assert!(f.last_message().contains("only fmi2FreeInstance"));
}

/// The panic hook records every panic inside an FMI call, also one the model catches itself: that
/// record must not become the message of a later panic that skips the hook (`resume_unwind`),
/// neither in a later call nor in the same call.
#[test]
fn a_panic_the_model_caught_itself_is_not_reported_as_another() {
    let fragile = || Fmu::<Fragile>::initialized(true, &[], &[]);
    let f = fragile();
    assert_eq!(f.set("trigger", 500.0), fmi2OK);
    assert_eq!(
        f.step(0.0, 0.1),
        fmi2OK,
        "a panic the model caught itself fails nothing"
    );
    let later_call = f.step_into_panic("trigger", 75.0, 0.1);
    let same_call = fragile().step_into_panic("trigger", 5000.0, 0.0);
    for m in [later_call, same_call] {
        assert!(
            m.contains("internal error (panic): resumed past the hook") && !m.contains("caught by"),
            "{m}"
        );
    }

    // A panic through the hook keeps its location.
    let m = fragile().step_into_panic("trigger", 20.0, 0.0);
    assert!(
        m.contains("trigger = 20 went above 10 (at tests/fmus/fragile/src/lib.rs:"),
        "{m}"
    );
}

#[test]
fn a_failed_step_is_discarded_and_can_be_rolled_back() {
    use exosim::fmi2::export as x;
    let f = Fmu::<Fragile>::initialized(true, &[], &[]);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    let mut state = std::ptr::null_mut();
    assert_eq!(
        unsafe { x::get_fmu_state::<Fragile>(f.c, &mut state) },
        fmi2OK
    );
    let x_before = f.get("x");
    assert_eq!(f.set("trigger", -20.0), fmi2OK);
    assert_eq!(f.step(0.1, 0.1), fmi2Discard);
    assert!(f.last_message().contains("discarded"));
    assert_eq!(f.get("x"), x_before, "the state stays at the step's start");
    let mut last = 0.0;
    assert_eq!(
        unsafe { x::get_real_status::<Fragile>(f.c, 2, &mut last) },
        fmi2OK
    );
    assert_eq!(last, 0.1, "fmi2LastSuccessfulTime");
    assert_eq!(
        f.step(0.1, 0.1),
        fmi2Error,
        "no doStep after a discard without a rollback"
    );
    assert_eq!(unsafe { x::set_fmu_state::<Fragile>(f.c, state) }, fmi2OK);
    assert_eq!(f.set("trigger", 0.0), fmi2OK);
    assert_eq!(f.step(0.1, 0.1), fmi2OK, "{:?}", f.messages());
    assert!((f.get("x") - (-0.2f64).exp()).abs() < 1e-6);
    unsafe { x::free_fmu_state::<Fragile>(f.c, &mut state) };
}

#[test]
fn directional_derivatives_fall_back_to_finite_differences() {
    use exosim::fmi2::export as x;
    let f = Fmu::<Fragile>::initialized(false, &[("k", 3.0)], &[]);
    let (dx, xs) = (common::vr::<Fragile>("der(x)"), common::vr::<Fragile>("x"));
    let mut out = 0.0;
    assert_eq!(
        unsafe { x::get_directional_derivative::<Fragile>(f.c, &dx, 1, &xs, 1, &1.0, &mut out) },
        fmi2OK
    );
    assert!(
        (out + 3.0).abs() < 1e-7,
        "d der(x)/dx = {out}, expected -k = -3"
    );
}

#[test]
fn the_step_status_travels_with_the_state() {
    use exosim::fmi2::export as x;
    let f = Fmu::<Fragile>::initialized(true, &[], &[]);
    let status = |f: &Fmu<Fragile>| {
        let mut st = fmi2Fatal;
        assert_eq!(unsafe { x::get_status::<Fragile>(f.c, 0, &mut st) }, fmi2OK);
        st
    };
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    let mut state = std::ptr::null_mut();
    assert_eq!(
        unsafe { x::get_fmu_state::<Fragile>(f.c, &mut state) },
        fmi2OK
    );
    assert_eq!(f.set("trigger", -20.0), fmi2OK);
    assert_eq!(f.step(0.1, 0.1), fmi2Discard);
    assert_eq!(status(&f), fmi2Discard);
    let m = f.messages();
    let last = m.last().expect("the discard is logged");
    assert_eq!(
        last.status, fmi2Warning as i32,
        "a discard is a warning, not an error"
    );
    assert_eq!(last.category, "logStatusWarning");
    assert_eq!(unsafe { x::set_fmu_state::<Fragile>(f.c, state) }, fmi2OK);
    assert_eq!(
        status(&f),
        fmi2OK,
        "the restored state's status, not the discard"
    );
    unsafe { x::free_fmu_state::<Fragile>(f.c, &mut state) };
}

#[test]
fn non_finite_derivatives_are_discarded_not_errors() {
    use exosim::fmi2::export as x;
    let f = Fmu::<Fragile>::initialized(false, &[], &[]);
    assert_eq!(
        unsafe { x::enter_continuous_time_mode::<Fragile>(f.c) },
        fmi2OK
    );
    let mut dx = [0.0];
    assert_eq!(
        unsafe { x::get_derivatives::<Fragile>(f.c, dx.as_mut_ptr(), 1) },
        fmi2OK
    );
    assert_eq!(f.set("trigger", -20.0), fmi2OK);
    assert_eq!(
        unsafe { x::get_derivatives::<Fragile>(f.c, dx.as_mut_ptr(), 1) },
        fmi2Discard
    );
    let m = f.last_message();
    assert!(m.contains("der(x) = NaN"), "{m}");
    assert_eq!(f.set("trigger", 0.0), fmi2OK);
    assert_eq!(
        unsafe { x::get_derivatives::<Fragile>(f.c, dx.as_mut_ptr(), 1) },
        fmi2OK,
        "the solver can go on with a smaller step"
    );
}
