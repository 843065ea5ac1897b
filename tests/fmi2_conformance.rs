//! The FMI 2.0 conformance gaps of issue 9, each through the C ABI of the generic adapter: the
//! call that misbehaved before is answered correctly.

mod common;

use std::ffi::c_char;
use std::ptr;

use common::{vr, Fmu};
use exosim::fmi2::abi::fmi2Status::*;
use exosim::fmi2::abi::*;
use exosim::fmi2::export as x;
use exosim::model::{Model, ModelInfo};
use exosim::ModelInterface;
use hydraulic_cylinder::HydraulicCylinder as Cyl;
use pid_controller::init_type;
use pid_controller::PidController as Pid;
use serde::{Deserialize, Serialize};

fn get_state<M: Model>(f: &Fmu<M>) -> fmi2FMUstate {
    let mut s = ptr::null_mut();
    assert_eq!(unsafe { x::get_fmu_state::<M>(f.c, &mut s) }, fmi2OK);
    assert!(!s.is_null());
    s
}

fn serialize<M: Model>(f: &Fmu<M>, s: fmi2FMUstate) -> Vec<c_char> {
    let mut size = 0;
    assert_eq!(
        unsafe { x::serialized_fmu_state_size::<M>(f.c, s, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(
        unsafe { x::serialize_fmu_state::<M>(f.c, s, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    bytes
}

fn dd<M: Model>(f: &Fmu<M>, unknown: &str, known: &str) -> (fmi2Status, f64) {
    let (u, k) = (vr::<M>(unknown), vr::<M>(known));
    let mut out = f64::NAN;
    let s = unsafe { x::get_directional_derivative::<M>(f.c, &u, 1, &k, 1, &1.0, &mut out) };
    (s, out)
}

/// PID in initialization mode with initType = InitialOutput, PID with yMax large.
fn pid_in_initialization() -> Fmu<Pid> {
    let f = Fmu::<Pid>::new("init", false);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(unsafe { x::enter_initialization_mode::<Pid>(f.c) }, fmi2OK);
    assert_eq!(f.set_int("initType", init_type::INITIAL_OUTPUT), fmi2OK);
    for (n, v) in [("k", 2.0), ("yMax", 100.0), ("y_start", 0.5), ("u_s", 1.0)] {
        assert_eq!(f.set(n, v), fmi2OK, "{n}");
    }
    f
}

// ---- item 1 ----

#[test]
fn directional_derivatives_in_initialization_follow_the_initialization_equations() {
    let f = pid_in_initialization();
    // y = y_start whatever u_m: the initial output does not depend on the measurement.
    let (s, dy_dum) = dd(&f, "y", "u_m");
    assert_eq!(s, fmi2OK, "{:?}", f.messages());
    assert!(
        dy_dum.abs() < 1e-6,
        "dy/du_m at initialization = {dy_dum}, expected 0"
    );
    let (s, dy_dys) = dd(&f, "y", "y_start");
    assert_eq!(s, fmi2OK);
    assert!((dy_dys - 1.0).abs() < 1e-6, "dy/dy_start = {dy_dys}");
    // x_i = y_start/k - (wp u_s - u_m): dx_i/du_m = 1, dx_i/dk = -y_start/k^2.
    let (s, dxi_dum) = dd(&f, "x_i", "u_m");
    assert_eq!(s, fmi2OK);
    assert!((dxi_dum - 1.0).abs() < 1e-6, "dx_i/du_m = {dxi_dum}");
    let (_, dxi_dk) = dd(&f, "x_i", "k");
    assert!((dxi_dk + 0.125).abs() < 1e-6, "dx_i/dk = {dxi_dk}");
    // An Integer or an output is no known of the initialization.
    let (s, _) = dd(&f, "y", "y_unlimited");
    assert_eq!(s, fmi2Error);
    // After initialization the continuous-time Jacobian applies: dy/du_m = -k (1 + c_d).
    assert_eq!(f.exit_init(), fmi2OK);
    let (s, dy_dum) = dd(&f, "y", "u_m");
    assert_eq!(s, fmi2OK);
    assert!((dy_dum + 2.0 * 11.0).abs() < 1e-9, "dy/du_m = {dy_dum}");
}

// ---- item 2 ----

#[test]
fn deserialize_never_reads_the_output_argument() {
    let f = Fmu::<Pid>::initialized(true, &[("u_s", 0.5)], &[]);
    let s = get_state(&f);
    let bytes = serialize(&f, s);
    // What an uninitialised `fmi2FMUstate s;` may hold: reading through it would crash.
    let mut out = 0x1usize as fmi2FMUstate;
    assert_eq!(
        unsafe { x::deserialize_fmu_state::<Pid>(f.c, bytes.as_ptr(), bytes.len(), &mut out) },
        fmi2OK
    );
    assert!(!out.is_null() && out as usize != 1 && out != s);
    assert_eq!(unsafe { x::set_fmu_state::<Pid>(f.c, out) }, fmi2OK);
    for mut p in [s, out] {
        assert_eq!(unsafe { x::free_fmu_state::<Pid>(f.c, &mut p) }, fmi2OK);
    }
}

// ---- item 3 ----

#[test]
fn a_state_of_another_fmu_is_refused() {
    let pid = Fmu::<Pid>::initialized(true, &[], &[]);
    let cyl = Fmu::<Cyl>::initialized(true, &[], &[]);
    let mut s = get_state(&pid);
    assert_eq!(unsafe { x::set_fmu_state::<Cyl>(cyl.c, s) }, fmi2Error);
    let m = cyl.last_message();
    assert!(
        m.contains("state of another FMU") && m.contains("HydraulicCylinder"),
        "{m}"
    );
    let mut size = 0;
    assert_eq!(
        unsafe { x::serialized_fmu_state_size::<Cyl>(cyl.c, s, &mut size) },
        fmi2Error
    );
    assert_eq!(
        unsafe { x::free_fmu_state::<Cyl>(cyl.c, &mut s) },
        fmi2Error
    );
    assert!(!s.is_null(), "a refused free leaves the state alone");
    // A serialized state of the PID is refused by the cylinder, naming the GUID.
    let bytes = serialize(&pid, s);
    let mut out = ptr::null_mut();
    assert_eq!(
        unsafe { x::deserialize_fmu_state::<Cyl>(cyl.c, bytes.as_ptr(), bytes.len(), &mut out) },
        fmi2Error
    );
    assert!(cyl.last_message().contains(&exosim::fmi2::guid::<Pid>()));
    assert_eq!(unsafe { x::free_fmu_state::<Pid>(pid.c, &mut s) }, fmi2OK);
    assert!(s.is_null());
}

#[test]
fn a_component_of_another_fmu_is_refused() {
    let pid = Fmu::<Pid>::initialized(true, &[], &[]);
    assert_eq!(unsafe { x::do_step::<Cyl>(pid.c, 0.0, 1e-3, 0) }, fmi2Error);
    let m = pid.last_message();
    assert!(m.contains("instance of another FMU"), "{m}");
    let r = vr::<Cyl>("u");
    assert_eq!(unsafe { x::set_real::<Cyl>(pid.c, &r, 1, &0.5) }, fmi2Error);
    unsafe { x::free_instance::<Cyl>(pid.c) };
    // Still alive: the wrong FMU's fmi2FreeInstance did not free it.
    assert_eq!(pid.step(0.0, 1e-3), fmi2OK);
}

// ---- item 4 ----

#[test]
fn serialized_states_round_trip_nan_and_infinities_bit_for_bit() {
    // k = 0 with InitialOutput: x_i = y_start/k - ... is inf (y_start > 0) or NaN (y_start = 0).
    for y_start in [0.5, 0.0] {
        let f = pid_in_initialization();
        assert_eq!(f.set("y_start", y_start), fmi2OK);
        assert_eq!(f.set("k", 0.0), fmi2OK);
        let xi = f.get("x_i");
        assert!(!xi.is_finite(), "x_i = {xi}");
        let s = get_state(&f);
        let bytes = serialize(&f, s);
        let raw: Vec<u8> = bytes.iter().map(|&b| b as u8).collect();
        assert_eq!(&raw[..8], x::SERIALIZED_MAGIC);
        assert_eq!(u16::from_le_bytes([raw[8], raw[9]]), x::SERIALIZED_VERSION);
        assert_eq!(f.set("k", 3.0), fmi2OK);
        let mut back = ptr::null_mut();
        assert_eq!(
            unsafe { x::deserialize_fmu_state::<Pid>(f.c, bytes.as_ptr(), bytes.len(), &mut back) },
            fmi2OK,
            "{:?}",
            f.messages()
        );
        assert_eq!(unsafe { x::set_fmu_state::<Pid>(f.c, back) }, fmi2OK);
        assert_eq!(f.get("k"), 0.0);
        assert_eq!(f.get("x_i").to_bits(), xi.to_bits());
        // Another format version is refused, naming both versions.
        let mut other = bytes.clone();
        other[8] = 9;
        let mut out = ptr::null_mut();
        assert_eq!(
            unsafe { x::deserialize_fmu_state::<Pid>(f.c, other.as_ptr(), other.len(), &mut out) },
            fmi2Error
        );
        assert!(f.last_message().contains("format version 9"));
        // A truncated state is refused.
        assert_eq!(
            unsafe {
                x::deserialize_fmu_state::<Pid>(f.c, bytes.as_ptr(), bytes.len() - 3, &mut out)
            },
            fmi2Error
        );
    }
}

// ---- item 8 ----

#[test]
fn inputs_outside_their_range_are_clamped_with_one_warning_per_excursion() {
    let f = Fmu::<Cyl>::initialized(true, &[], &[]);
    f.messages();
    assert_eq!(f.set("u", 1.5), fmi2Warning);
    let m = f.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].status, fmi2Warning as i32);
    assert_eq!(m[0].category, "logStatusWarning");
    assert!(m[0].message.contains("u = 1.5") && m[0].message.contains("clamped to 1"));
    assert_eq!(f.get("u"), 1.0);
    assert_eq!(f.set("u", 1.7), fmi2Warning);
    assert!(f.messages().is_empty(), "reported once until back in range");
    assert_eq!(f.set("u", -3.0), fmi2Warning);
    assert!(f.messages().is_empty());
    assert_eq!(f.get("u"), -1.0);
    assert_eq!(f.set("u", 0.5), fmi2OK);
    assert_eq!(f.set("u", 2.0), fmi2Warning);
    assert_eq!(f.messages().len(), 1, "a new excursion is reported again");
    assert_eq!(f.step(0.0, 1e-3), fmi2OK, "the run goes on");
    // NaN stays refused, and so do parameters outside their range.
    assert_eq!(f.set("u", f64::NAN), fmi2Error);
    // An input set together with a parameter takes the general path: clamped the same way.
    let h = Fmu::<Cyl>::new("init", true);
    assert_eq!(h.setup(0.0, None), fmi2OK);
    assert_eq!(unsafe { x::enter_initialization_mode::<Cyl>(h.c) }, fmi2OK);
    h.messages();
    let (vrs, values) = ([vr::<Cyl>("u"), vr::<Cyl>("beta_L")], [1.5, 1.5e9]);
    assert_eq!(
        unsafe { x::set_real::<Cyl>(h.c, vrs.as_ptr(), 2, values.as_ptr()) },
        fmi2Warning
    );
    let m = h.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert!(m[0].message.contains("u = 1.5") && m[0].message.contains("clamped to 1"));
    assert_eq!((h.get("u"), h.get("beta_L")), (1.0, 1.5e9));
    let g = Fmu::<Cyl>::new("p", true);
    assert_eq!(g.set("beta_L", 0.0), fmi2Error);
}

// ---- items 9 and 12: small models ----

/// A model with a discrete input and a calculated parameter with initial = approx.
#[derive(ModelInterface, Clone, Serialize, Deserialize)]
struct Settable {
    #[var(
        causality = "input",
        unit = "1",
        start = 0.0,
        max = 1.0,
        description = "continuous input"
    )]
    u: f64,
    #[var(
        causality = "input",
        variability = "discrete",
        unit = "1",
        start = 0.0,
        description = "discrete input"
    )]
    d: f64,
    #[var(
        causality = "calculatedParameter",
        initial = "approx",
        unit = "1",
        start = 2.0,
        description = "guessed by the user, computed at initialization"
    )]
    c: f64,
    #[var(
        state,
        unit = "1",
        start = 1.0,
        initial = "exact",
        description = "the state"
    )]
    x: f64,
}

impl Model for Settable {
    const INFO: ModelInfo = ModelInfo {
        name: "Settable",
        description: "test model",
        equations: &["der(x) = u + d - x"],
        default_experiment: (0.0, 1.0, 0.1),
    };
    fn initialize(&mut self, _t: f64) -> Result<(), String> {
        self.c = self.c.max(1.0);
        Ok(())
    }
    fn derivatives(&self, _t: f64, dx: &mut [f64]) {
        dx[0] = self.u + self.d - self.x;
    }
    fn calculate(&mut self, _t: f64) {}
}

/// `Settable` with another max on `u`: nothing else differs.
#[derive(ModelInterface, Clone, Serialize, Deserialize)]
struct SettableWiderInput {
    #[var(
        causality = "input",
        unit = "1",
        start = 0.0,
        max = 2.0,
        description = "continuous input"
    )]
    u: f64,
    #[var(
        causality = "input",
        variability = "discrete",
        unit = "1",
        start = 0.0,
        description = "discrete input"
    )]
    d: f64,
    #[var(
        causality = "calculatedParameter",
        initial = "approx",
        unit = "1",
        start = 2.0,
        description = "guessed by the user, computed at initialization"
    )]
    c: f64,
    #[var(
        state,
        unit = "1",
        start = 1.0,
        initial = "exact",
        description = "the state"
    )]
    x: f64,
}

impl Model for SettableWiderInput {
    const INFO: ModelInfo = Settable::INFO;
    fn derivatives(&self, _t: f64, dx: &mut [f64]) {
        dx[0] = self.u + self.d - self.x;
    }
    fn calculate(&mut self, _t: f64) {}
}

#[test]
fn the_guid_covers_every_declared_field() {
    use exosim::fmi2::guid;
    assert_ne!(
        guid::<Settable>(),
        guid::<SettableWiderInput>(),
        "max of u differs"
    );
    assert_eq!(guid::<Settable>(), guid::<Settable>());
    // An XML of the other build is refused at instantiation.
    let log = exosim::import::logger::LogSink::new(false);
    let cb = log.callbacks();
    let stale = std::ffi::CString::new(guid::<SettableWiderInput>()).unwrap();
    let c = unsafe {
        x::instantiate::<Settable>(c"s".as_ptr(), 1, stale.as_ptr(), ptr::null(), &cb, 0, 0)
    };
    assert!(c.is_null());
    assert!(log.take().last().unwrap().message.contains("GUID"));
}

#[test]
fn continuous_time_mode_accepts_only_continuous_real_inputs() {
    let f = Fmu::<Settable>::new("me", false);
    // Footnote 1: a calculated parameter with initial = approx may be set in Instantiated.
    assert_eq!(f.set("c", 3.0), fmi2OK, "{:?}", f.messages());
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(
        unsafe { x::enter_initialization_mode::<Settable>(f.c) },
        fmi2OK
    );
    assert_eq!(f.set("c", 4.0), fmi2Error, "but not in initialization mode");
    assert_eq!(f.exit_init(), fmi2OK);
    assert_eq!(f.get("c"), 3.0);
    assert_eq!(
        f.set("d", 1.0),
        fmi2OK,
        "discrete inputs change in event mode"
    );
    assert_eq!(
        unsafe { x::enter_continuous_time_mode::<Settable>(f.c) },
        fmi2OK
    );
    assert_eq!(f.set("u", 0.5), fmi2OK);
    // A call that mixes a continuous input with one it may not set, or with a value it refuses,
    // changes nothing (only calls of finite continuous inputs alone skip the checks).
    let (u, d) = (vr::<Settable>("u"), vr::<Settable>("d"));
    let set_both = |vrs: [u32; 2], values: [f64; 2]| unsafe {
        x::set_real::<Settable>(f.c, vrs.as_ptr(), 2, values.as_ptr())
    };
    assert_eq!(set_both([u, d], [0.25, 0.0]), fmi2Error);
    assert_eq!(set_both([u, u], [0.25, f64::NAN]), fmi2Error);
    assert_eq!(set_both([u, u], [0.25, f64::INFINITY]), fmi2Error);
    assert_eq!(f.get("u"), 0.5, "a refused call changes nothing");
    assert_eq!(
        set_both([u, u], [0.25, 2.0]),
        fmi2Warning,
        "the last value, clamped"
    );
    assert_eq!(f.get("u"), 1.0);
    assert_eq!(f.set("d", 0.0), fmi2Error);
    let m = f.last_message();
    assert!(m.contains("only continuous Real inputs"), "{m}");
    assert_eq!(f.get("d"), 1.0, "a refused call changes nothing");
    assert_eq!(unsafe { x::enter_event_mode::<Settable>(f.c) }, fmi2OK);
    assert_eq!(f.set("d", 0.0), fmi2OK);
}

/// Every field of a variable declaration goes into the GUID: changing any one of them (name,
/// value reference, type, causality, variability, initial, unit, display unit, start, min, max,
/// nominal, description, state index, derivative link, dependencies, enumeration) changes the
/// variable's hash, which the interface hash folds in.
#[test]
fn every_field_of_a_declaration_changes_its_hash() {
    use exosim::fmi2::variable_hash;
    use exosim::model::{Causality, Enumeration, Initial, Variability, Variable, VariableType};
    static ITEMS: Enumeration = Enumeration {
        name: "E",
        items: &["a"],
    };
    let base = Variable {
        name: "v",
        value_reference: 3,
        kind: VariableType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        unit: Some("m"),
        display_unit: Some("mm"),
        start: Some(1.0),
        min: Some(0.0),
        max: Some(2.0),
        nominal: Some(1.0),
        description: "d",
        state_index: Some(0),
        derivative_of: None,
        depends_on: Some(&["u"]),
        enumeration: None,
    };
    let h = variable_hash(&base);
    let variants: Vec<(&str, Variable)> = vec![
        ("name", Variable { name: "w", ..base }),
        (
            "value_reference",
            Variable {
                value_reference: 4,
                ..base
            },
        ),
        (
            "kind",
            Variable {
                kind: VariableType::Integer,
                ..base
            },
        ),
        (
            "causality",
            Variable {
                causality: Causality::Local,
                ..base
            },
        ),
        (
            "variability",
            Variable {
                variability: Variability::Discrete,
                ..base
            },
        ),
        (
            "initial",
            Variable {
                initial: Some(Initial::Approx),
                ..base
            },
        ),
        (
            "unit",
            Variable {
                unit: Some("s"),
                ..base
            },
        ),
        (
            "display_unit",
            Variable {
                display_unit: None,
                ..base
            },
        ),
        (
            "start",
            Variable {
                start: Some(1.5),
                ..base
            },
        ),
        (
            "min",
            Variable {
                min: Some(-1.0),
                ..base
            },
        ),
        ("max", Variable { max: None, ..base }),
        (
            "nominal",
            Variable {
                nominal: Some(2.0),
                ..base
            },
        ),
        (
            "description",
            Variable {
                description: "e",
                ..base
            },
        ),
        (
            "state_index",
            Variable {
                state_index: Some(1),
                ..base
            },
        ),
        (
            "derivative_of",
            Variable {
                derivative_of: Some(0),
                ..base
            },
        ),
        (
            "depends_on",
            Variable {
                depends_on: None,
                ..base
            },
        ),
        (
            "enumeration",
            Variable {
                enumeration: Some(&ITEMS),
                ..base
            },
        ),
    ];
    for (field, v) in &variants {
        assert_ne!(
            variable_hash(v),
            h,
            "changing {field} leaves the hash unchanged"
        );
    }
    assert_eq!(variable_hash(&base), h);
}
