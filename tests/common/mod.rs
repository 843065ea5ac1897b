//! An in-process FMU for tests: the generic adapter functions of `exosim::fmi2::export` called
//! through their C signatures, exactly as the exported `fmi2*` symbols call them.
#![allow(dead_code)]

use std::ffi::CString;

use exosim::fmi2::abi::*;
use exosim::fmi2::export as x;
use exosim::fmi2::{guid, variables};
use exosim::import::logger::{LogRecord, LogSink};
use exosim::model::Model;

pub struct Fmu<M: Model> {
    pub c: fmi2Component,
    pub log: Box<LogSink>,
    _m: std::marker::PhantomData<M>,
}

/// Asserts `actual` within `rel` of `expected`, relative (to at least 1e-12 in magnitude).
pub fn close(actual: f64, expected: f64, rel: f64, what: &str) {
    let err = (actual - expected).abs();
    assert!(
        err <= rel * expected.abs().max(1e-12),
        "{what}: got {actual}, expected {expected} (error {err:e}, allowed {rel:e} relative)"
    );
}

pub fn vr<M: Model>(name: &str) -> u32 {
    variables::<M>()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

impl<M: Model> Fmu<M> {
    pub fn new(name: &str, co_simulation: bool) -> Self {
        let log = LogSink::new(false);
        let callbacks = log.callbacks();
        let name = CString::new(name).unwrap();
        let g = CString::new(guid::<M>()).unwrap();
        let c = unsafe {
            x::instantiate::<M>(
                name.as_ptr(),
                co_simulation as i32,
                g.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.take());
        Self {
            c,
            log,
            _m: Default::default(),
        }
    }

    /// Instantiate, setup (start 0, no stop time), parameters, initialize.
    pub fn initialized(co_simulation: bool, params: &[(&str, f64)], ints: &[(&str, i32)]) -> Self {
        let f = Self::new("test", co_simulation);
        assert_eq!(f.setup(0.0, None), fmi2Status::fmi2OK);
        assert_eq!(
            unsafe { x::enter_initialization_mode::<M>(f.c) },
            fmi2Status::fmi2OK
        );
        for (n, v) in params {
            assert_eq!(f.set(n, *v), fmi2Status::fmi2OK, "{n}: {:?}", f.log.take());
        }
        for (n, v) in ints {
            assert_eq!(
                f.set_int(n, *v),
                fmi2Status::fmi2OK,
                "{n}: {:?}",
                f.log.take()
            );
        }
        assert_eq!(f.exit_init(), fmi2Status::fmi2OK, "{:?}", f.log.take());
        f
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            x::setup_experiment::<M>(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn exit_init(&self) -> fmi2Status {
        unsafe { x::exit_initialization_mode::<M>(self.c) }
    }

    pub fn set(&self, name: &str, value: f64) -> fmi2Status {
        let r = vr::<M>(name);
        unsafe { x::set_real::<M>(self.c, &r, 1, &value) }
    }

    pub fn set_int(&self, name: &str, value: i32) -> fmi2Status {
        let r = vr::<M>(name);
        unsafe { x::set_integer::<M>(self.c, &r, 1, &value) }
    }

    pub fn set_bool(&self, name: &str, value: bool) -> fmi2Status {
        let r = vr::<M>(name);
        let v = value as fmi2Boolean;
        unsafe { x::set_boolean::<M>(self.c, &r, 1, &v) }
    }

    /// Instantiate, setup and enter initialization mode (parameters still settable).
    pub fn in_initialization(co_simulation: bool) -> Self {
        let f = Self::new("test", co_simulation);
        assert_eq!(f.setup(0.0, None), fmi2Status::fmi2OK);
        assert_eq!(
            unsafe { x::enter_initialization_mode::<M>(f.c) },
            fmi2Status::fmi2OK
        );
        f
    }

    pub fn get(&self, name: &str) -> f64 {
        let r = vr::<M>(name);
        let mut v = f64::NAN;
        let s = unsafe { x::get_real::<M>(self.c, &r, 1, &mut v) };
        assert_eq!(s, fmi2Status::fmi2OK, "get {name}: {:?}", self.log.take());
        v
    }

    /// Reads a Real in state Instantiated, where fmi2GetReal is not allowed, from a serialized
    /// FMU state.
    pub fn get_start(&self, name: &str) -> f64 {
        let mut state = std::ptr::null_mut();
        assert_eq!(
            unsafe { x::get_fmu_state::<M>(self.c, &mut state) },
            fmi2Status::fmi2OK
        );
        let mut size = 0;
        unsafe { x::serialized_fmu_state_size::<M>(self.c, state, &mut size) };
        let mut bytes = vec![0 as std::ffi::c_char; size];
        unsafe { x::serialize_fmu_state::<M>(self.c, state, bytes.as_mut_ptr(), size) };
        unsafe { x::free_fmu_state::<M>(self.c, &mut state) };
        let bytes: Vec<u8> = bytes.iter().map(|&b| b as u8).collect();
        let var = variables::<M>()
            .into_iter()
            .find(|v| v.name == name)
            .unwrap();
        let model: M = x::model_of_serialized_state::<M>(&bytes).unwrap();
        model.get_real(var.value_reference).unwrap()
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { x::do_step::<M>(self.c, t, h, 0) }
    }

    /// Steps from t0 with step h until t_end (n = round((t_end - t0)/h) steps); returns t.
    pub fn run(&self, t0: f64, h: f64, t_end: f64) -> f64 {
        let n = ((t_end - t0) / h).round() as usize;
        let mut t = t0;
        for _ in 0..n {
            assert_eq!(self.step(t, h), fmi2Status::fmi2OK, "{:?}", self.log.take());
            t += h;
        }
        t
    }

    pub fn messages(&self) -> Vec<LogRecord> {
        self.log.take()
    }

    /// The text of the last message logged (panics when none was).
    pub fn last_message(&self) -> String {
        self.log
            .take()
            .pop()
            .map(|r| r.message)
            .expect("a logged message")
    }

    /// Sets the input `name` to `value` (`fmi2OK`), steps 0.1 s from `t`, asserts that the step
    /// ended the instance (`fmi2Fatal`, a panic in the model) and returns the message logged.
    pub fn step_into_panic(&self, name: &str, value: f64, t: f64) -> String {
        assert_eq!(self.set(name, value), fmi2Status::fmi2OK);
        assert_eq!(self.step(t, 0.1), fmi2Status::fmi2Fatal);
        self.last_message()
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        unsafe { x::free_instance::<M>(self.c) }
    }
}
