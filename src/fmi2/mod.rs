//! FMI 2.0: the C ABI ([`abi`]), the export adapter that turns any [`Model`] into a Model Exchange
//! and Co-Simulation shared library ([`export`], [`export_fmi2!`](crate::export_fmi2)), and the facts
//! about the FMU interface that the packer needs (variables, GUID, log categories).

pub mod abi;
pub mod export;
mod instance;

use crate::model::solver::{self, Method};
use crate::model::{Causality, Initial, Model, Variability, Variable, VariableType};

/// Log categories every exosim FMU declares, in `<LogCategories>` order.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Refused calls and failures (always logged, whatever loggingOn says)",
    ),
    ("logStatusWarning", "Warnings"),
    (
        "logStatusFatal",
        "Fatal errors, e.g. a caught panic (always logged)",
    ),
    ("logCalls", "The name of every FMI function called"),
    (
        "logSolver",
        "Internal integrator statistics of every co-simulation step",
    ),
];

/// Index of log category `name` in [`LOG_CATEGORIES`] (a `const fn`, so that the check of a
/// literal category costs one load).
pub const fn category_index(name: &str) -> Option<usize> {
    let mut i = 0;
    while i < LOG_CATEGORIES.len() {
        let (a, b) = (LOG_CATEGORIES[i].0.as_bytes(), name.as_bytes());
        if a.len() == b.len() {
            let mut k = 0;
            while k < a.len() && a[k] == b[k] {
                k += 1;
            }
            if k == a.len() {
                return Some(i);
            }
        }
        i += 1;
    }
    None
}

/// Index of `logCalls` in [`LOG_CATEGORIES`].
pub const LOG_CALLS: usize = category_index("logCalls").unwrap();
/// Index of `logSolver` in [`LOG_CATEGORIES`].
pub const LOG_SOLVER: usize = category_index("logSolver").unwrap();

/// Name of the relative-tolerance parameter of the internal co-simulation integrator.
pub const TOLERANCE_NAME: &str = "solver.relativeTolerance";
/// Default relative tolerance of the internal integrator.
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// Local relative tolerance of the integrator `method` for a requested FMU tolerance of model
/// `M`: the requested one bounds the global error of the states at the communication points,
/// and each method's local error control needs its own margin for that
/// ([`solver::local_tolerance_factor`]: the model's own or [`Method::tolerance_factor`],
/// measured by `tests/global_error.rs`).
pub fn instance_tolerance<M: Model>(method: Method, requested: f64) -> f64 {
    requested * solver::local_tolerance_factor::<M>(method)
}

/// Every variable of the FMU of model `M`: the model's own, then (for models with continuous
/// states) the co-simulation integrator's relative tolerance, whose value reference follows the
/// model's last one.
pub fn variables<M: Model>() -> Vec<Variable> {
    let mut vars = M::VARIABLES.to_vec();
    if M::N_STATES > 0 {
        vars.push(Variable {
            name: TOLERANCE_NAME,
            value_reference: M::VARIABLES.len() as u32,
            kind: VariableType::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            unit: Some("1"),
            display_unit: None,
            start: Some(DEFAULT_TOLERANCE),
            min: Some(1e-12),
            max: Some(1e-2),
            nominal: None,
            description: "Relative tolerance of the internal integrator (Co-Simulation only); \
                          a tighter tolerance from fmi2SetupExperiment takes precedence",
            state_index: None,
            derivative_of: None,
            depends_on: None,
            enumeration: None,
        });
    }
    vars
}

/// Version of the interface hash below; bump it when the hashed facts change.
const INTERFACE_HASH_VERSION: u8 = 2;

/// 128-bit FNV-1a, usable in `const` context.
#[derive(Clone, Copy)]
struct Fnv(u128);

impl Fnv {
    const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013B;
    const OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;

    const fn new() -> Self {
        Self(Self::OFFSET)
    }

    const fn byte(self, b: u8) -> Self {
        Self((self.0 ^ b as u128).wrapping_mul(Self::PRIME))
    }

    const fn bytes(mut self, b: &[u8]) -> Self {
        let mut i = 0;
        while i < b.len() {
            self = self.byte(b[i]);
            i += 1;
        }
        self
    }

    const fn u64(self, x: u64) -> Self {
        self.bytes(&x.to_le_bytes())
    }

    /// A string with its length, so that consecutive strings cannot run into each other.
    const fn str(self, s: &str) -> Self {
        self.u64(s.len() as u64).bytes(s.as_bytes())
    }

    const fn opt_str(self, s: Option<&str>) -> Self {
        match s {
            Some(s) => self.byte(1).str(s),
            None => self.byte(0),
        }
    }

    const fn opt_f64(self, x: Option<f64>) -> Self {
        match x {
            Some(x) => self.byte(1).u64(x.to_bits()),
            None => self.byte(0),
        }
    }

    const fn opt_u64(self, x: Option<u64>) -> Self {
        match x {
            Some(x) => self.byte(1).u64(x),
            None => self.byte(0),
        }
    }

    const fn strs(mut self, list: &[&str]) -> Self {
        self = self.u64(list.len() as u64);
        let mut i = 0;
        while i < list.len() {
            self = self.str(list[i]);
            i += 1;
        }
        self
    }

    const fn variable(mut self, v: &Variable) -> Self {
        self = self
            .str(v.name)
            .u64(v.value_reference as u64)
            .byte(v.kind as u8)
            .byte(v.causality as u8)
            .byte(v.variability as u8)
            .byte(match v.initial {
                None => 0,
                Some(i) => 1 + i as u8,
            })
            .opt_str(v.unit)
            .opt_str(v.display_unit)
            .opt_f64(v.start)
            .opt_f64(v.min)
            .opt_f64(v.max)
            .opt_f64(v.nominal)
            .str(v.description)
            .opt_u64(match v.state_index {
                Some(i) => Some(i as u64),
                None => None,
            })
            .opt_u64(match v.derivative_of {
                Some(i) => Some(i as u64),
                None => None,
            });
        self = match v.depends_on {
            Some(d) => self.byte(1).strs(d),
            None => self.byte(0),
        };
        match v.enumeration {
            Some(e) => self.byte(1).str(e.name).strs(e.items),
            None => self.byte(0),
        }
    }
}

/// The hash of one variable declaration's every field, as [`interface_hash`] folds it in.
pub const fn variable_hash(v: &Variable) -> u128 {
    Fnv::new().variable(v).0
}

/// A 128-bit hash of the whole interface of model `M`, computed at compile time: the exosim
/// version, the model name, description and default experiment, every field of every variable
/// declaration (name, value reference, type, causality, variability, initial, units, start, min,
/// max, nominal, description, state and derivative links, dependencies, enumeration items), the
/// integrator tolerance parameter and the log categories. It identifies the FMU: [`guid`] is its
/// text form, and FMU instances and states carry it as their tag. Evaluated once, at compile
/// time (it sits on every FMI call's path: the tag check).
pub fn interface_hash<M: Model>() -> u128 {
    const { compute_interface_hash::<M>() }
}

/// The computation behind [`interface_hash`]; only ever evaluated in a const context.
const fn compute_interface_hash<M: Model>() -> u128 {
    let info = M::INFO;
    let mut h = Fnv::new()
        .byte(INTERFACE_HASH_VERSION)
        .str(env!("CARGO_PKG_VERSION"))
        .str(info.name)
        .str(info.description)
        .strs(info.equations)
        .u64(info.default_experiment.0.to_bits())
        .u64(info.default_experiment.1.to_bits())
        .u64(info.default_experiment.2.to_bits())
        .u64(M::N_STATES as u64);
    let vars = M::VARIABLES;
    let mut i = 0;
    while i < vars.len() {
        h = h.variable(&vars[i]);
        i += 1;
    }
    if M::N_STATES > 0 {
        h = h.str(TOLERANCE_NAME).u64(DEFAULT_TOLERANCE.to_bits());
    }
    let mut i = 0;
    while i < LOG_CATEGORIES.len() {
        h = h.str(LOG_CATEGORIES[i].0).str(LOG_CATEGORIES[i].1);
        i += 1;
    }
    h.0
}

/// The FMU's GUID: [`interface_hash`] in GUID form, so it changes whenever any declared fact of
/// the interface does, and a `modelDescription.xml` from another build is refused by
/// `fmi2Instantiate`.
pub fn guid<M: Model>() -> String {
    guid_text(interface_hash::<M>())
}

/// The GUID text of an interface hash.
pub fn guid_text(hash: u128) -> String {
    let hex = format!("{hash:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Writes every `fmi2*` function of the standard (Model Exchange and Co-Simulation) as an
/// exported C symbol that forwards to the generic adapter in [`export`] for the model type.
///
/// Use it once in an FMU crate, behind a cargo feature so that the rlib can be linked beside other
/// FMUs: `#[cfg(feature = "fmu")] exosim::export_fmi2!(MyModel);`
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __exosim_fmi2_exports {
            use super::*;
            use ::std::ffi::{c_char, c_int};
            use $crate::fmi2::abi::*;
            use $crate::fmi2::export as x;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                x::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                x::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                x::set_debug_logging::<M>(c, on, n, cats)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                kind: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                x::instantiate::<M>(name, kind, guid, resources, functions, visible, logging_on)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                x::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                x::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                x::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                x::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                x::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                x::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                x::get_real::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                x::get_integer::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                x::get_boolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                x::get_string::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                x::set_real::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                x::set_integer::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                x::set_boolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                x::set_string::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::get_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                x::set_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::free_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                x::serialized_fmu_state_size::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                x::serialize_fmu_state::<M>(c, s, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                x::deserialize_fmu_state::<M>(c, bytes, size, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                unknown: *const fmi2ValueReference,
                n_unknown: usize,
                known: *const fmi2ValueReference,
                n_known: usize,
                dv_known: *const fmi2Real,
                dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                x::get_directional_derivative::<M>(
                    c, unknown, n_unknown, known, n_known, dv_known, dv_unknown,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                x::enter_event_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                x::new_discrete_states::<M>(c, info)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                x::enter_continuous_time_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                no_prior: fmi2Boolean,
                enter_event: *mut fmi2Boolean,
                terminate: *mut fmi2Boolean,
            ) -> fmi2Status {
                x::completed_integrator_step::<M>(c, no_prior, enter_event, terminate)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status {
                x::set_time::<M>(c, t)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                xs: *const fmi2Real,
                n: usize,
            ) -> fmi2Status {
                x::set_continuous_states::<M>(c, xs, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                n: usize,
            ) -> fmi2Status {
                x::get_derivatives::<M>(c, dx, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                z: *mut fmi2Real,
                n: usize,
            ) -> fmi2Status {
                x::get_event_indicators::<M>(c, z, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                xs: *mut fmi2Real,
                n: usize,
            ) -> fmi2Status {
                x::get_continuous_states::<M>(c, xs, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                xs: *mut fmi2Real,
                n: usize,
            ) -> fmi2Status {
                x::get_nominals_of_continuous_states::<M>(c, xs, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                x::set_real_input_derivatives::<M>(c, vr, n, order, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                x::get_real_output_derivatives::<M>(c, vr, n, order, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                x::do_step::<M>(c, t, h, no_prior)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                x::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                x::get_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                x::get_real_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                x::get_integer_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                x::get_boolean_status::<M>(c, kind, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                kind: c_int,
                v: *mut fmi2String,
            ) -> fmi2Status {
                x::get_string_status::<M>(c, kind, v)
            }
        }
    };
}
