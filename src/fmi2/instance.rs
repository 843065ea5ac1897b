//! One FMU instance: the model, the FMI 2.0 call-sequence state machine, the host's logger and
//! the co-simulation stepping. Safe Rust; [`super::export`] converts the C arguments.

use std::ffi::{CStr, CString};

use serde::{Deserialize, Serialize};

use super::abi::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2FMUstate, fmi2Status};
use super::{
    category_index, interface_hash, variables, DEFAULT_TOLERANCE, LOG_CATEGORIES, LOG_SOLVER,
};
use crate::model::{
    clamp_to, fmt_num, jacobian_fd, real_inputs, real_outputs, solver, Causality, Initial,
    Jacobian, Model, Variability, Variable, VariableType,
};

/// States of the FMI 2.0 state machine (one bit each, so a function's allowed set is a mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated = 1 << 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1 << 1,
    /// Model Exchange event mode.
    EventMode = 1 << 2,
    /// Model Exchange continuous-time mode.
    ContinuousTimeMode = 1 << 3,
    /// Co-Simulation: ready for the next `fmi2DoStep`.
    StepComplete = 1 << 4,
    /// Co-Simulation: the last step was discarded.
    StepFailed = 1 << 5,
    /// After `fmi2Terminate`.
    Terminated = 1 << 6,
    /// After a panic: only `fmi2FreeInstance` is allowed.
    Fatal = 1 << 7,
}

/// Allowed-state masks of the FMI 2.0 functions (spec tables of sections 3.2.3 and 4.2.4).
pub mod mask {
    use super::Mode::*;
    /// Any state but Fatal.
    pub const ANY: u32 = Instantiated as u32
        | InitializationMode as u32
        | EventMode as u32
        | ContinuousTimeMode as u32
        | StepComplete as u32
        | StepFailed as u32
        | Terminated as u32;
    /// Where values may be read.
    pub const GET: u32 = ANY & !(Instantiated as u32);
    /// Where some value may be set (which ones is checked per variable).
    pub const SET: u32 = Instantiated as u32
        | InitializationMode as u32
        | EventMode as u32
        | ContinuousTimeMode as u32
        | StepComplete as u32;
    /// `fmi2SetupExperiment`, `fmi2EnterInitializationMode`.
    pub const INSTANTIATED: u32 = Instantiated as u32;
    /// `fmi2ExitInitializationMode`.
    pub const INIT: u32 = InitializationMode as u32;
    /// `fmi2Terminate`.
    pub const TERMINATE: u32 =
        EventMode as u32 | ContinuousTimeMode as u32 | StepComplete as u32 | StepFailed as u32;
    /// `fmi2EnterEventMode`, `fmi2SetTime`.
    pub const EVENT_OR_CT: u32 = EventMode as u32 | ContinuousTimeMode as u32;
    /// `fmi2NewDiscreteStates`, `fmi2EnterContinuousTimeMode`.
    pub const EVENT: u32 = EventMode as u32;
    /// `fmi2CompletedIntegratorStep`, `fmi2SetContinuousStates`.
    pub const CT: u32 = ContinuousTimeMode as u32;
    /// `fmi2GetDerivatives`, `fmi2GetEventIndicators`, `fmi2GetContinuousStates`.
    pub const ME_GET: u32 = InitializationMode as u32
        | EventMode as u32
        | ContinuousTimeMode as u32
        | Terminated as u32;
    /// `fmi2GetNominalsOfContinuousStates`.
    pub const NOMINALS: u32 = ME_GET | Instantiated as u32;
    /// `fmi2DoStep`.
    pub const DO_STEP: u32 = StepComplete as u32;
    /// `fmi2Get*Status`.
    pub const STATUS: u32 = StepComplete as u32 | StepFailed as u32 | Terminated as u32;
}

/// Everything an `fmi2FMUstate` saves: restoring it restores the continuation exactly.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Snapshot<M: Model> {
    /// The model (parameters, inputs, states, outputs, internal data).
    pub model: M,
    /// Current time [s].
    pub time: f64,
    /// State-machine state.
    pub mode: Mode,
    /// Stop time from `fmi2SetupExperiment`, if defined.
    pub stop_time: Option<f64>,
    /// Tolerance from `fmi2SetupExperiment`, if defined.
    pub setup_tolerance: Option<f64>,
    /// Value of the `solver.relativeTolerance` parameter.
    pub tolerance: f64,
    /// First internal step the integrator tries in the next communication step [s].
    pub next_first_step: f64,
    /// End time of the last successful communication step [s].
    pub last_successful_time: f64,
    /// Whether the last `fmi2DoStep` was discarded (what `fmi2GetStatus(fmi2DoStepStatus)`
    /// reports travels with the state).
    pub last_step_discarded: bool,
    /// Per Real input (declaration order): the derivatives of orders 1 to 3 set by
    /// `fmi2SetRealInputDerivatives` for the next `fmi2DoStep` (zero: the input is held).
    pub input_derivatives: Vec<[f64; 3]>,
    /// Per Real input: its rate of change now (what `fmi2GetRealOutputDerivatives` uses): the
    /// order-1 derivative set, or the polynomial's slope at the end of the last step; zero once
    /// `fmi2SetReal` gives the input a value without derivatives at this communication point.
    pub input_rates: Vec<f64>,
}

impl<M: Model> Snapshot<M> {
    fn fresh() -> Self {
        Self {
            model: M::default(),
            time: 0.0,
            mode: Mode::Instantiated,
            stop_time: None,
            setup_tolerance: None,
            tolerance: DEFAULT_TOLERANCE,
            next_first_step: 0.0,
            last_successful_time: 0.0,
            last_step_discarded: false,
            input_derivatives: vec![[0.0; 3]; real_inputs::<M>().len()],
            input_rates: vec![0.0; real_inputs::<M>().len()],
        }
    }
}

/// Counters of the internal integrator since instantiation (not part of the saved state).
#[derive(Clone, Copy, Debug, Default)]
pub struct SolverTotals {
    /// Communication steps taken.
    pub communication_steps: u64,
    /// Accepted internal steps.
    pub internal_steps: u64,
    /// Rejected internal steps.
    pub rejected_steps: u64,
    /// Evaluations of the model's derivatives by the integrator.
    pub f_evals: u64,
    /// Evaluations of the model's Jacobian by the integrator.
    pub jacobian_evals: u64,
    /// LU factorizations of the integrator's iteration matrix.
    pub lu_factorizations: u64,
}

/// Magic number at the start of every exosim FMU instance ("exosimIN").
pub const INSTANCE_MAGIC: u64 = 0x6578_6f73_696d_494e;
/// Magic number at the start of every exosim FMU state ("exosimST").
pub const STATE_MAGIC: u64 = 0x6578_6f73_696d_5354;

/// The tag every exosim instance and FMU state starts with: what it is, and which FMU (the
/// [`interface_hash`] behind the GUID) made it. Two exosim FMUs in one process tell their
/// instances and states apart by it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tag {
    /// [`INSTANCE_MAGIC`] or [`STATE_MAGIC`]; 0 once freed.
    pub magic: u64,
    /// Interface hash of the FMU that made it.
    pub interface: u128,
}

impl Tag {
    /// The tag of an instance (`magic` = [`INSTANCE_MAGIC`]) or state of model `M`.
    pub fn of<M: Model>(magic: u64) -> Self {
        Self {
            magic,
            interface: interface_hash::<M>(),
        }
    }
}

/// The part of an instance that does not depend on the model type: an instance of any exosim
/// FMU starts with it (`#[repr(C)]`), so that a component handed to the wrong FMU can be
/// recognised and the refusal logged through the host's own logger.
#[repr(C)]
pub struct Head {
    /// Identifies the FMU.
    pub tag: Tag,
    /// Instance name given by the host.
    pub name: CString,
    /// The host's logger.
    pub logger: fmi2CallbackLogger,
    /// The host's environment pointer.
    pub environment: fmi2ComponentEnvironment,
}

impl Head {
    /// Sends a message to the host's logger (`"%s"` with the text as the single argument).
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let cat = CString::new(category).unwrap_or_default();
        // SAFETY: the logger is the host's variadic callback; "%s" consumes exactly one C string.
        unsafe {
            logger(
                self.environment,
                self.name.as_ptr(),
                status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }
}

/// One FMU instance.
#[repr(C)]
pub struct Instance<M: Model> {
    /// Tag, name and logger; first, see [`Head`].
    pub head: Head,
    /// Co-Simulation (true) or Model Exchange instance.
    pub co_simulation: bool,
    categories: Vec<bool>,
    /// Every variable of the FMU (the model's and the adapter's).
    pub vars: Vec<Variable>,
    /// The state that `fmi2GetFMUstate` saves.
    pub data: Snapshot<M>,
    outputs_valid: bool,
    /// Integrator counters.
    pub totals: SolverTotals,
    /// FMU states allocated by this instance and not freed yet (`fmi2FreeInstance` frees them).
    pub states: Vec<fmi2FMUstate>,
    /// Per variable: whether a clamped input value was reported and the input has not been back
    /// in range since (one warning per excursion).
    clamped: Vec<bool>,
    /// Value references of the model's Real inputs.
    real_inputs: Vec<u32>,
    /// Per variable: its index among `real_inputs`, or `NOT_A_REAL_INPUT`.
    real_input_index: Vec<u32>,
    /// Per variable: whether it is a continuous Real input, which `fmi2SetReal` takes in every
    /// state it may be called in (`check_settable`), clamped to its range when finite.
    continuous_input: Vec<bool>,
    /// The driven inputs of the current step (kept so that its capacity is reused).
    driven: Vec<solver::InputPolynomial>,
    /// The integrator's scratch (not part of the saved state).
    workspace: solver::Workspace,
}

/// `Instance::real_input_index` of a variable that is not a Real input.
const NOT_A_REAL_INPUT: u32 = u32::MAX;

// SAFETY: the logger callback and the environment pointer belong to the host, which the FMI
// standard obliges to use an instance from one thread at a time; nothing else is shared.
unsafe impl<M: Model> Send for Instance<M> {}

/// Result of a function body: Ok(status) or a refusal with its reason.
pub type Outcome = Result<fmi2Status, String>;

impl<M: Model> Instance<M> {
    /// A new instance in state Instantiated.
    pub fn new(
        name: CString,
        co_simulation: bool,
        logger: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        let vars = variables::<M>();
        let real_inputs = real_inputs::<M>();
        // Over every variable the FMU declares, the solver tolerance included.
        let mut real_input_index = vec![NOT_A_REAL_INPUT; vars.len()];
        for (k, &vr) in real_inputs.iter().enumerate() {
            real_input_index[vr as usize] = k as u32;
        }
        let continuous_input = vars
            .iter()
            .map(|v| {
                v.kind == VariableType::Real
                    && v.causality == Causality::Input
                    && v.variability == Variability::Continuous
            })
            .collect();
        Self {
            head: Head {
                tag: Tag::of::<M>(INSTANCE_MAGIC),
                name,
                logger,
                environment,
            },
            co_simulation,
            categories: vec![logging_on; LOG_CATEGORIES.len()],
            clamped: vec![false; vars.len()],
            vars,
            data: Snapshot::fresh(),
            outputs_valid: false,
            totals: SolverTotals::default(),
            states: Vec::new(),
            real_input_index,
            continuous_input,
            real_inputs,
            driven: Vec::new(),
            workspace: solver::Workspace::new::<M>(),
        }
    }

    /// Sends a message to the host's logger. Messages that explain a status other than
    /// `fmi2OK` (warnings, discards, errors, fatal errors) are always sent; other categories only
    /// when enabled (all by `loggingOn` at instantiation, or one by one with
    /// `fmi2SetDebugLogging`, which sets the listed categories, or all when none is listed).
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if status == fmi2Status::fmi2OK && !self.category_enabled(category) {
            return;
        }
        self.head.log(status, category, message);
    }

    /// Whether messages of `category` are currently sent.
    #[inline]
    pub fn category_enabled(&self, category: &str) -> bool {
        category_index(category).is_some_and(|i| self.categories[i])
    }

    /// Whether the category at `index` of [`LOG_CATEGORIES`] is sent (for calls made at every
    /// step: `category_index` of a literal is evaluated at compile time).
    #[inline]
    pub fn category_at_enabled(&self, index: usize) -> bool {
        self.categories[index]
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&CStr]) -> Outcome {
        let mut wanted = Vec::new();
        for c in categories {
            let name = c.to_string_lossy();
            match LOG_CATEGORIES.iter().position(|(n, _)| *n == name) {
                Some(i) => wanted.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    return Err(format!(
                        "fmi2SetDebugLogging: unknown log category \"{name}\" (known: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        if wanted.is_empty() {
            self.categories.fill(on);
        } else {
            for i in wanted {
                self.categories[i] = on;
            }
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Checks that `function` may be called in the current state.
    pub fn check_mode(&self, function: &str, allowed: u32) -> Result<(), String> {
        if self.data.mode as u32 & allowed == 0 {
            return Err(format!(
                "{function}: Illegal call sequence (the instance is in state {:?}).",
                self.data.mode
            ));
        }
        Ok(())
    }

    /// Checks that a function of one interface type is called on an instance of that type.
    pub fn check_kind(&self, function: &str, co_simulation: bool) -> Result<(), String> {
        if self.co_simulation != co_simulation {
            let (is, wants) = if self.co_simulation {
                ("Co-Simulation", "Model Exchange")
            } else {
                ("Model Exchange", "Co-Simulation")
            };
            return Err(format!(
                "{function} is a {wants} function but this instance was instantiated for {is}"
            ));
        }
        Ok(())
    }

    /// `fmi2Reset`: back to Instantiated with start values, keeping logger and name.
    pub fn reset(&mut self) {
        self.data = Snapshot::fresh();
        self.outputs_valid = false;
        self.clamped.fill(false);
    }

    /// Marks outputs as stale after time, states, inputs or parameters changed.
    pub fn invalidate(&mut self) {
        self.outputs_valid = false;
    }

    /// After a parameter, start value or input changed: outputs are stale, and in
    /// initialization mode the initial states follow at once, so that values read before
    /// `fmi2ExitInitializationMode` are those of the initialized model. Errors surface at exit.
    fn changed(&mut self) {
        self.invalidate();
        if self.data.mode == Mode::InitializationMode {
            let _ = self.data.model.initialize(self.data.time);
        }
    }

    /// `fmi2Terminate`: logs the integrator totals (category logSolver).
    pub fn terminate(&mut self) -> Outcome {
        self.data.mode = Mode::Terminated;
        let t = self.totals;
        if self.co_simulation && self.category_enabled("logSolver") {
            let per_step = t.internal_steps as f64 / (t.communication_steps.max(1) as f64);
            self.log(
                fmi2Status::fmi2OK,
                "logSolver",
                &format!(
                    "fmi2Terminate at t = {}: {} communication steps, {} internal steps \
                     ({per_step:.2} per communication step), {} rejected; {} derivative \
                     evaluations, {} Jacobians, {} LU factorizations",
                    self.data.time,
                    t.communication_steps,
                    t.internal_steps,
                    t.rejected_steps,
                    t.f_evals,
                    t.jacobian_evals,
                    t.lu_factorizations
                ),
            );
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Outcome {
        self.data.mode = Mode::InitializationMode;
        self.changed();
        Ok(fmi2Status::fmi2OK)
    }

    /// Restores a snapshot (`fmi2SetFMUstate`, deserialization).
    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Outcome {
        use Mode::*;
        let cs_only = matches!(snapshot.mode, StepComplete | StepFailed);
        let me_only = matches!(snapshot.mode, EventMode | ContinuousTimeMode);
        if (cs_only && !self.co_simulation) || (me_only && self.co_simulation) {
            return Err(format!(
                "fmi2SetFMUstate: the state was saved in {:?} by a {} instance and cannot be restored \
                 into a {} instance",
                snapshot.mode,
                if self.co_simulation { "Model Exchange" } else { "Co-Simulation" },
                if self.co_simulation { "Co-Simulation" } else { "Model Exchange" }
            ));
        }
        self.data = snapshot.clone();
        self.outputs_valid = false;
        Ok(fmi2Status::fmi2OK)
    }

    fn ensure_outputs(&mut self) {
        if !self.outputs_valid {
            let t = self.data.time;
            self.data.model.calculate(t);
            self.outputs_valid = true;
        }
    }

    #[inline]
    fn variable(&self, function: &str, vr: u32) -> Result<&Variable, String> {
        self.vars.get(vr as usize).ok_or_else(|| {
            format!(
                "{function}: unknown value reference {vr} (this FMU has value references 0 to {})",
                self.vars.len() - 1
            )
        })
    }

    #[inline]
    fn expect_kind(
        &self,
        function: &str,
        vr: u32,
        kind: VariableType,
    ) -> Result<&Variable, String> {
        let v = self.variable(function, vr)?;
        if v.kind != kind {
            return Err(format!(
                "{function}: value reference {vr} is {} of type {:?}, not {kind:?}",
                v.name, v.kind
            ));
        }
        Ok(v)
    }

    fn is_tolerance(&self, vr: u32) -> bool {
        M::N_STATES > 0 && vr as usize == M::VARIABLES.len()
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Outcome {
        for &vr in vrs {
            self.expect_kind("fmi2GetReal", vr, VariableType::Real)?;
        }
        self.ensure_outputs();
        let mut dx: Option<Vec<f64>> = None;
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let v = &self.vars[vr as usize];
            *out = if self.is_tolerance(vr) {
                self.data.tolerance
            } else if let Some(state_vr) = v.derivative_of {
                let dx = dx.get_or_insert_with(|| {
                    let mut d = vec![0.0; M::N_STATES];
                    self.data.model.derivatives(self.data.time, &mut d);
                    d
                });
                let i = self.vars[state_vr as usize].state_index.unwrap_or(0);
                dx[i]
            } else {
                self.data.model.get_real(vr).unwrap_or(f64::NAN)
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Outcome {
        for &vr in vrs {
            self.expect_kind("fmi2GetInteger", vr, VariableType::Integer)?;
        }
        self.ensure_outputs();
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = self.data.model.get_integer(vr).unwrap_or(0);
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Outcome {
        for &vr in vrs {
            self.expect_kind("fmi2GetBoolean", vr, VariableType::Boolean)?;
        }
        self.ensure_outputs();
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            *out = self.data.model.get_boolean(vr).unwrap_or(false);
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// Whether variable `v` may be set in the current state; the error says why not.
    #[inline]
    fn check_settable(&self, function: &str, v: &Variable) -> Result<(), String> {
        use Mode::*;
        let mode = self.data.mode;
        let before_init = matches!(mode, Instantiated | InitializationMode);
        let ok = match (v.causality, v.variability) {
            (_, Variability::Constant) => false,
            // Footnote 4 of the FMI 2.0 settability table: in continuous-time mode only the
            // continuous Real inputs may change.
            (Causality::Input, Variability::Continuous) => true,
            (Causality::Input, _) => mode != ContinuousTimeMode,
            (Causality::Parameter, Variability::Tunable) => {
                before_init || matches!(mode, EventMode | StepComplete)
            }
            (Causality::Parameter, _) => before_init,
            (Causality::Output | Causality::Local, _) => {
                matches!(
                    v.effective_initial(),
                    Some(Initial::Exact | Initial::Approx)
                ) && (mode == Instantiated
                    || (mode == InitializationMode
                        && v.effective_initial() == Some(Initial::Exact)))
            }
            // Footnote 1: a calculated parameter with initial = approx has a start value that
            // may be set before initialization (a guess for the initialization).
            (Causality::CalculatedParameter, _) => {
                mode == Instantiated && v.effective_initial() == Some(Initial::Approx)
            }
        };
        if ok {
            return Ok(());
        }
        let why = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed) => {
                "it is a fixed parameter, settable only before fmi2ExitInitializationMode"
            }
            (Causality::Output | Causality::Local | Causality::CalculatedParameter, _) => {
                "it is computed by the model (only start values may be set before initialization)"
            }
            (_, Variability::Constant) => "it is a constant",
            (Causality::Input, _) => {
                "in continuous-time mode only continuous Real inputs may be set (discrete \
                 inputs change in event mode)"
            }
            _ => "it is not settable now",
        };
        Err(format!(
            "{function}: cannot set {} in state {mode:?}: {why}",
            v.name
        ))
    }

    /// The value to store for a new value of `v`: inputs outside their range are clamped to it
    /// (`Some(original)` is returned beside the clamped value), everything else outside its
    /// range, and anything not finite, is refused.
    #[inline(always)]
    fn admit(
        &self,
        function: &str,
        v: &Variable,
        value: f64,
    ) -> Result<(f64, Option<f64>), String> {
        if v.causality == Causality::Input && value.is_finite() {
            let clamped = v.clamp(value);
            return Ok((clamped, (clamped != value).then_some(value)));
        }
        v.check_range(value)
            .map_err(|e| format!("{function}: {e}"))?;
        Ok((value, None))
    }

    /// Records that input `vr` was (or was not) clamped; returns the status of the set call and
    /// warns once per excursion out of range.
    #[inline]
    fn note_clamp(
        &mut self,
        function: &str,
        vr: u32,
        stored: f64,
        original: Option<f64>,
    ) -> fmi2Status {
        let i = vr as usize;
        let Some(original) = original else {
            self.clamped[i] = false;
            return fmi2Status::fmi2OK;
        };
        if !self.clamped[i] {
            self.clamped[i] = true;
            let v = self.vars[i];
            let range = v.range().unwrap_or_default();
            let unit = v.unit.map(|u| format!(" {u}")).unwrap_or_default();
            self.log(
                fmi2Status::fmi2Warning,
                "logStatusWarning",
                &format!(
                    "{function}: input {} = {} is outside its allowed range {range}{unit}; clamped \
                     to {} (reported once until {} is back in range)",
                    v.name,
                    fmt_num(original),
                    fmt_num(stored),
                    v.name
                ),
            );
        }
        fmi2Status::fmi2Warning
    }

    /// `fmi2SetReal`: all values are checked first; on a refusal nothing is changed. Inputs
    /// outside their range are clamped to it (`fmi2Warning`).
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        if self.only_continuous_inputs(vrs, values) {
            return Ok(self.set_continuous_inputs(vrs, values));
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.expect_kind("fmi2SetReal", vr, VariableType::Real)?;
            self.check_settable("fmi2SetReal", v)?;
            self.admit("fmi2SetReal", v, value)?;
        }
        // All admitted: `admit` again gives the same (it only reads), without a list to keep.
        let mut status = fmi2Status::fmi2OK;
        for (&vr, &value) in vrs.iter().zip(values) {
            let (value, original) = self.admit("fmi2SetReal", &self.vars[vr as usize], value)?;
            status = status.max(self.note_clamp("fmi2SetReal", vr, value, original));
            if self.is_tolerance(vr) {
                self.data.tolerance = value;
            } else {
                self.data.model.set_real(vr, value);
                self.data.model.on_set(vr);
                self.rate_from_this_point(vr);
            }
        }
        self.changed();
        Ok(status)
    }

    /// Whether every value is finite and for a continuous Real input: a set that no check can
    /// refuse (`check_settable` allows those inputs in every state `fmi2SetReal` may be called
    /// in, and `admit` clamps finite values), the master's call at every communication point.
    #[inline]
    fn only_continuous_inputs(&self, vrs: &[u32], values: &[f64]) -> bool {
        vrs.iter().zip(values).all(|(&vr, &value)| {
            value.is_finite() && self.continuous_input.get(vr as usize) == Some(&true)
        })
    }

    /// [`Self::set_real`] of values that [`Self::only_continuous_inputs`] admitted: what the
    /// general path does for them, without its checks.
    #[inline]
    fn set_continuous_inputs(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        let mut status = fmi2Status::fmi2OK;
        for (&vr, &value) in vrs.iter().zip(values) {
            debug_assert!(
                self.check_settable("fmi2SetReal", &self.vars[vr as usize])
                    .is_ok()
                    && self
                        .admit("fmi2SetReal", &self.vars[vr as usize], value)
                        .is_ok(),
                "fmi2SetReal's checks refuse what its fast path admits"
            );
            let stored = self.vars[vr as usize].clamp(value);
            let original = (stored != value).then_some(value);
            status = status.max(self.note_clamp("fmi2SetReal", vr, stored, original));
            self.data.model.set_real(vr, stored);
            self.data.model.on_set(vr);
            self.rate_from_this_point(vr);
        }
        self.changed();
        status
    }

    /// A Real input given a value takes, as its rate (what `fmi2GetRealOutputDerivatives` uses),
    /// the order-1 derivative set at this communication point: zero when none was set (the next
    /// step holds the value), not the end slope of the polynomial it followed over the last step.
    #[inline]
    fn rate_from_this_point(&mut self, vr: u32) {
        // `vr` is one of the FMU's (checked by the caller).
        let k = self.real_input_index[vr as usize];
        if k != NOT_A_REAL_INPUT {
            self.data.input_rates[k as usize] = self.data.input_derivatives[k as usize][0];
        }
    }

    /// `fmi2SetInteger`: as [`Self::set_real`].
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        let mut admitted = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.expect_kind("fmi2SetInteger", vr, VariableType::Integer)?;
            self.check_settable("fmi2SetInteger", v)?;
            admitted.push(self.admit("fmi2SetInteger", v, value as f64)?);
        }
        let mut status = fmi2Status::fmi2OK;
        for (&vr, (value, original)) in vrs.iter().zip(admitted) {
            status = status.max(self.note_clamp("fmi2SetInteger", vr, value, original));
            self.data.model.set_integer(vr, value as i32);
            self.data.model.on_set(vr);
        }
        self.changed();
        Ok(status)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Outcome {
        for &vr in vrs {
            let v = self.expect_kind("fmi2SetBoolean", vr, VariableType::Boolean)?;
            self.check_settable("fmi2SetBoolean", v)?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.data.model.set_boolean(vr, value);
            self.data.model.on_set(vr);
        }
        self.changed();
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Outcome {
        if !start.is_finite() {
            return Err(format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            ));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return Err(format!(
                    "fmi2SetupExperiment: stopTime = {stop} is before startTime = {start}"
                ));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol > 0.0 && tol.is_finite()) {
                return Err(format!(
                    "fmi2SetupExperiment: tolerance = {tol} must be a positive number"
                ));
            }
        }
        self.data.time = start;
        self.data.last_successful_time = start;
        self.data.stop_time = stop;
        self.data.setup_tolerance = tolerance;
        self.invalidate();
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2ExitInitializationMode`: checks the parameters, computes the initial state.
    pub fn exit_initialization(&mut self) -> Outcome {
        self.data
            .model
            .validate()
            .map_err(|e| format!("fmi2ExitInitializationMode: invalid parameters: {e}"))?;
        let mut model = self.data.model.clone();
        model
            .initialize(self.data.time)
            .map_err(|e| format!("fmi2ExitInitializationMode: initialization failed: {e}"))?;
        let mut x = vec![0.0; M::N_STATES];
        model.get_states(&mut x);
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = self.vars[M::STATE_VRS[i] as usize].name;
            return Err(format!(
                "fmi2ExitInitializationMode: the initial value of state {name} is {}",
                x[i]
            ));
        }
        let warnings = self.data.model.warnings();
        self.data.model = model;
        self.data.mode = if self.co_simulation {
            Mode::StepComplete
        } else {
            Mode::EventMode
        };
        self.invalidate();
        for w in &warnings {
            self.log(
                fmi2Status::fmi2Warning,
                "logStatusWarning",
                &format!("fmi2ExitInitializationMode: {w}"),
            );
        }
        Ok(if warnings.is_empty() {
            fmi2Status::fmi2OK
        } else {
            fmi2Status::fmi2Warning
        })
    }

    /// Relative tolerance of the internal integrator in use.
    pub fn effective_tolerance(&self) -> f64 {
        match self.data.setup_tolerance {
            Some(t) => t.min(self.data.tolerance),
            None => self.data.tolerance,
        }
    }

    /// `fmi2DoStep`: integrates from `t` to `t + h`, the inputs held or, where
    /// `fmi2SetRealInputDerivatives` gave their derivatives, following their polynomials.
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!(
                "fmi2DoStep: communicationStepSize = {h} must be a finite number > 0"
            ));
        }
        let now = self.data.time;
        let window = (1e-5 * h).max(1e-9 * (1.0 + now.abs()));
        if !t.is_finite() || (t - now).abs() > window {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} does not continue the previous step, \
                 which ended at t = {now}"
            ));
        }
        let end = t + h;
        if let Some(stop) = self.data.stop_time {
            if end > stop + window {
                return Err(format!(
                    "fmi2DoStep: the step [{t}, {end}] goes past the stop time {stop} set in \
                     fmi2SetupExperiment"
                ));
            }
        }
        let rtol = self.effective_tolerance();
        let inputs = std::mem::take(&mut self.real_inputs);
        let mut driven = std::mem::take(&mut self.driven);
        driven.clear();
        for (&vr, &derivatives) in inputs.iter().zip(&self.data.input_derivatives) {
            if derivatives.iter().any(|&d| d != 0.0) {
                driven.push(solver::InputPolynomial {
                    vr,
                    value: self.data.model.get_real(vr).unwrap_or(0.0),
                    derivatives,
                });
            }
        }
        let interval =
            solver::Interval::new(t, end, super::instance_tolerance::<M>(M::INTEGRATOR, rtol))
                .first_step(self.data.next_first_step)
                .driven(&driven);
        let mut report = solver::StepReport::default();
        let result = solver::integrate_into(
            M::INTEGRATOR,
            &mut self.data.model,
            interval,
            &mut self.workspace,
            &mut report,
        );
        let outcome = self.finish_step(t, end, h, result.map(|()| &report), &driven, &inputs);
        self.real_inputs = inputs;
        self.driven = driven;
        outcome
    }

    /// The bookkeeping of `fmi2DoStep` after the integration of `[t, end]` (`inputs`: the
    /// model's Real inputs, `driven`: those that followed polynomials).
    fn finish_step(
        &mut self,
        t: f64,
        end: f64,
        h: f64,
        result: Result<&solver::StepReport, String>,
        driven: &[solver::InputPolynomial],
        inputs: &[u32],
    ) -> Outcome {
        match result {
            Ok(report) => {
                // The inputs now hold their polynomials' end values; their rates are the end
                // slopes (zero where the range clamps), and the derivatives are used up (the next
                // step holds the inputs unless new ones are set). With none driven, every
                // derivative is +0.0 already (`set_real_input_derivatives` stores no -0.0).
                if driven.is_empty() {
                    self.data.input_rates.fill(0.0);
                } else {
                    for (k, &vr) in inputs.iter().enumerate() {
                        self.data.input_rates[k] = match driven.iter().find(|p| p.vr == vr) {
                            Some(p) if solver::clamp_to_range::<M>(vr, p.at(h)) == p.at(h) => {
                                p.rate_at(h)
                            }
                            _ => 0.0,
                        };
                        self.data.input_derivatives[k] = [0.0; 3];
                    }
                }
                for p in driven {
                    let v = &M::VARIABLES[p.vr as usize];
                    let Some((lo, hi)) = v.bounds() else {
                        continue;
                    };
                    let (lowest, highest) = p.extremes(h);
                    let outside = [lowest, highest]
                        .into_iter()
                        .find(|&u| clamp_to(u, (lo, hi)) != u);
                    if let Some(u) = outside {
                        self.log(
                            fmi2Status::fmi2Warning,
                            "logStatusWarning",
                            &format!(
                                "fmi2DoStep [{t}, {end}]: the input {} given by \
                                 fmi2SetRealInputDerivatives reaches {u}, outside its range \
                                 [{}, {}]; it was clamped to the range",
                                v.name,
                                fmt_num(lo),
                                fmt_num(hi)
                            ),
                        );
                    }
                }
                self.data.time = end;
                self.data.last_successful_time = end;
                if report.last_step > 0.0 {
                    self.data.next_first_step = report.last_step;
                }
                self.totals.communication_steps += 1;
                self.totals.internal_steps += report.steps as u64;
                self.totals.rejected_steps += report.rejected as u64;
                self.totals.f_evals += report.f_evals as u64;
                self.totals.jacobian_evals += report.jacobian_evals as u64;
                self.totals.lu_factorizations += report.lu_factorizations as u64;
                self.invalidate();
                if self.category_at_enabled(LOG_SOLVER) {
                    self.log(
                        fmi2Status::fmi2OK,
                        "logSolver",
                        &format!(
                            "fmi2DoStep [{t}, {end}]: {} internal steps, {} rejected, last step \
                             {:e} s; {} derivative evaluations, {} Jacobians, {} LU factorizations",
                            report.steps,
                            report.rejected,
                            report.last_step,
                            report.f_evals,
                            report.jacobian_evals,
                            report.lu_factorizations
                        ),
                    );
                }
                self.data.last_step_discarded = false;
                Ok(fmi2Status::fmi2OK)
            }
            Err(reason) => {
                self.data.mode = Mode::StepFailed;
                self.data.last_successful_time = t;
                self.data.last_step_discarded = true;
                self.log(
                    fmi2Status::fmi2Warning,
                    "logStatusWarning",
                    &format!(
                        "fmi2DoStep: step [{t}, {end}] discarded, the state stays at t = {t}: {reason}"
                    ),
                );
                Ok(fmi2Status::fmi2Discard)
            }
        }
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Outcome {
        if !t.is_finite() {
            return Err(format!("fmi2SetTime: time = {t} is not finite"));
        }
        self.data.time = t;
        self.invalidate();
        Ok(fmi2Status::fmi2OK)
    }

    fn check_nx(&self, function: &str, nx: usize) -> Result<(), String> {
        if nx != M::N_STATES {
            return Err(format!(
                "{function}: nx = {nx}, but the model has {} continuous states",
                M::N_STATES
            ));
        }
        Ok(())
    }

    /// `fmi2SetContinuousStates`.
    pub fn set_states(&mut self, x: &[f64]) -> Outcome {
        self.check_nx("fmi2SetContinuousStates", x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "fmi2SetContinuousStates: {} = {} is not finite",
                self.vars[M::STATE_VRS[i] as usize].name,
                x[i]
            ));
        }
        self.data.model.set_states(x);
        self.invalidate();
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetContinuousStates`.
    pub fn get_states(&self, x: &mut [f64]) -> Outcome {
        self.check_nx("fmi2GetContinuousStates", x.len())?;
        self.data.model.get_states(x);
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    pub fn get_nominals(&self, x: &mut [f64]) -> Outcome {
        self.check_nx("fmi2GetNominalsOfContinuousStates", x.len())?;
        for (xi, &vr) in x.iter_mut().zip(M::STATE_VRS) {
            *xi = self.vars[vr as usize].nominal_or_one();
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDerivatives`: a derivative that is not finite gives `fmi2Discard` (the solver
    /// may retry with a smaller step) and a warning naming it.
    pub fn get_derivatives(&self, dx: &mut [f64]) -> Outcome {
        self.check_nx("fmi2GetDerivatives", dx.len())?;
        self.data.model.derivatives(self.data.time, dx);
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            self.log(
                fmi2Status::fmi2Warning,
                "logStatusWarning",
                &format!(
                    "fmi2GetDerivatives: der({}) = {} at t = {}; discarded (reduce the step)",
                    self.vars[M::STATE_VRS[i] as usize].name,
                    dx[i],
                    self.data.time
                ),
            );
            return Ok(fmi2Status::fmi2Discard);
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// The model's Jacobian at the current point, analytic when the model has one.
    pub fn jacobian(&self) -> Jacobian {
        let (rows, cols) = solver::jacobian_shape::<M>();
        let mut jac = Jacobian::zeros(rows, cols);
        let mut model = self.data.model.clone();
        model.calculate(self.data.time);
        if model.jacobian(self.data.time, &mut jac) {
            jac
        } else {
            jacobian_fd(&model, self.data.time)
        }
    }

    /// `fmi2SetRealInputDerivatives`: derivatives of orders 1 to 3 of continuous Real inputs at
    /// the current communication point. Over the next `fmi2DoStep` each such input follows
    /// `u + d1 s + d2 s^2/2 + d3 s^3/6` (`s` the time since the step's start; FMI 2.0 section
    /// 4.2.1), and holds its end value afterwards; the derivatives are used up by that step.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Outcome {
        const F: &str = "fmi2SetRealInputDerivatives";
        let input_index = |vr: u32| {
            let k = self.real_input_index[vr as usize];
            (k != NOT_A_REAL_INPUT).then_some(k as usize)
        };
        // All checked before any is applied (a refused call changes nothing).
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = self.expect_kind(F, vr, VariableType::Real)?;
            if input_index(vr).is_none() {
                return Err(format!("{F}: {} is not a Real input", v.name));
            }
            if v.variability != crate::model::Variability::Continuous {
                return Err(format!(
                    "{F}: {} is a discrete input; only continuous inputs are interpolated",
                    v.name
                ));
            }
            if !(1..=3).contains(&order) {
                return Err(format!(
                    "{F}: order {order} for {} is not supported (orders 1 to 3)",
                    v.name
                ));
            }
            if !value.is_finite() {
                return Err(format!(
                    "{F}: derivative of order {order} of {} = {value} is not finite",
                    v.name
                ));
            }
        }
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let k = input_index(vr).expect("checked above");
            // `+ 0.0` stores -0.0 as 0.0: a zero derivative is +0.0 wherever it is kept.
            self.data.input_derivatives[k][order as usize - 1] = value + 0.0;
            self.data.input_rates[k] = self.data.input_derivatives[k][0];
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetRealOutputDerivatives` (order 1): `dy/dt = dy/dx dx/dt + dy/du du/dt + dy/dt|x,u`
    /// from the model's Jacobian at the current time, states and inputs, with the inputs'
    /// current rates (after a step: the slopes of their polynomials at its end; zero for held
    /// inputs and for an input given a new value without derivatives since), and the explicit
    /// time dependence by a central difference.
    pub fn get_real_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Outcome {
        const F: &str = "fmi2GetRealOutputDerivatives";
        let outputs = real_outputs::<M>();
        let n = M::N_STATES;
        let mut rows = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let v = self.expect_kind(F, vr, VariableType::Real)?;
            let Some(r) = outputs.iter().position(|&o| o == vr) else {
                return Err(format!("{F}: {} is not a Real output", v.name));
            };
            if order != 1 {
                return Err(format!(
                    "{F}: order {order} for {} is not supported (maxOutputDerivativeOrder=\"1\")",
                    v.name
                ));
            }
            rows.push(n + r);
        }
        let jac = self.jacobian();
        let mut model = self.data.model.clone();
        model.calculate(self.data.time);
        let mut dx = vec![0.0; n];
        model.derivatives(self.data.time, &mut dx);
        // Outputs that depend on time itself (a driven joint's angle) change at fixed states
        // and inputs too: their partial derivative in t by a central difference.
        let t = self.data.time;
        let dt = 1e-5 * t.abs().max(1.0);
        let at_time = |time: f64| -> Vec<f64> {
            let mut m = self.data.model.clone();
            m.calculate(time);
            vrs.iter()
                .map(|&vr| m.get_real(vr).unwrap_or(f64::NAN))
                .collect()
        };
        let (ahead, behind) = (at_time(t + dt), at_time(t - dt));
        for (i, (out, &row)) in values.iter_mut().zip(&rows).enumerate() {
            let from_states: f64 = (0..n).map(|j| jac.get(row, j) * dx[j]).sum();
            let from_inputs: f64 = self
                .data
                .input_rates
                .iter()
                .enumerate()
                .map(|(k, rate)| jac.get(row, n + k) * rate)
                .sum();
            let from_time = (ahead[i] - behind[i]) / (2.0 * dt);
            *out = from_states + from_inputs + from_time;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J[unknown, known] * dv_known`.
    pub fn directional_derivative(
        &self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        const F: &str = "fmi2GetDirectionalDerivative";
        if self.data.mode == Mode::InitializationMode {
            return self.initial_directional_derivative(unknown, known, dv_known, dv_unknown);
        }
        let n = M::N_STATES;
        let inputs = real_inputs::<M>();
        let outputs = real_outputs::<M>();
        let mut rows = Vec::with_capacity(unknown.len());
        for &vr in unknown {
            let v = self.variable(F, vr)?;
            let row = if let Some(s) = v.derivative_of {
                self.vars[s as usize].state_index
            } else {
                outputs.iter().position(|&o| o == vr).map(|i| n + i)
            };
            rows.push(row.ok_or_else(|| {
                format!("{F}: unknown {} (value reference {vr}) is neither a derivative nor a Real output", v.name)
            })?);
        }
        let mut cols = Vec::with_capacity(known.len());
        for &vr in known {
            let v = self.variable(F, vr)?;
            let col = v
                .state_index
                .or_else(|| inputs.iter().position(|&i| i == vr).map(|i| n + i));
            cols.push(col.ok_or_else(|| {
                format!(
                    "{F}: known {} (value reference {vr}) is neither a state nor a Real input",
                    v.name
                )
            })?);
        }
        if let Some(bad) = dv_known.iter().find(|v| !v.is_finite()) {
            return Err(format!("{F}: seed value {bad} is not finite"));
        }
        let jac = self.jacobian();
        for (out, &row) in dv_unknown.iter_mut().zip(&rows) {
            *out = cols
                .iter()
                .zip(dv_known)
                .map(|(&col, dv)| jac.get(row, col) * dv)
                .sum();
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// The values of Real variables `unknown` after initialization of `model` at the current
    /// time (states and calculated values from [`Model::initialize`], outputs and locals from
    /// [`Model::calculate`], derivatives from [`Model::derivatives`]).
    fn initial_values(&self, mut model: M, unknown: &[u32]) -> Result<Vec<f64>, String> {
        let t = self.data.time;
        model.initialize(t)?;
        model.calculate(t);
        let mut dx = vec![0.0; M::N_STATES];
        if unknown
            .iter()
            .any(|&vr| self.vars[vr as usize].derivative_of.is_some())
        {
            model.derivatives(t, &mut dx);
        }
        Ok(unknown
            .iter()
            .map(|&vr| {
                let v = &self.vars[vr as usize];
                if self.is_tolerance(vr) {
                    self.data.tolerance
                } else if let Some(s) = v.derivative_of {
                    dx[self.vars[s as usize].state_index.unwrap_or(0)]
                } else {
                    model.get_real(vr).unwrap_or(f64::NAN)
                }
            })
            .collect())
    }

    /// `fmi2GetDirectionalDerivative` in initialization mode: the unknowns are the initial
    /// unknowns (any Real variable the initialization computes) and the knowns their
    /// dependencies (Real parameters, inputs and variables with `initial = exact`), so the
    /// derivative is that of the initialization equations, taken by forward differences through
    /// [`Model::initialize`] and [`Model::calculate`] on copies of the model.
    fn initial_directional_derivative(
        &self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        const F: &str = "fmi2GetDirectionalDerivative";
        for &vr in unknown {
            self.expect_kind(F, vr, VariableType::Real)?;
        }
        for &vr in known {
            let v = self.expect_kind(F, vr, VariableType::Real)?;
            let ok = matches!(v.causality, Causality::Parameter | Causality::Input)
                || v.effective_initial() == Some(Initial::Exact);
            if !ok || v.variability == Variability::Constant {
                return Err(format!(
                    "{F}: known {} (value reference {vr}) is not a parameter, an input or a \
                     variable with initial = exact, so it is no known of the initialization",
                    v.name
                ));
            }
        }
        if let Some(bad) = dv_known.iter().find(|v| !v.is_finite()) {
            return Err(format!("{F}: seed value {bad} is not finite"));
        }
        let base = self
            .initial_values(self.data.model.clone(), unknown)
            .map_err(|e| format!("{F}: initialization failed: {e}"))?;
        dv_unknown.fill(0.0);
        for (&vr, &seed) in known.iter().zip(dv_known) {
            if seed == 0.0 || self.is_tolerance(vr) {
                continue;
            }
            let v = &self.vars[vr as usize];
            let value = self.data.model.get_real(vr).unwrap_or(0.0);
            let mut h = f64::EPSILON.sqrt() * value.abs().max(v.nominal_or_one());
            if v.max.is_some_and(|m| value + h > m) {
                h = -h;
            }
            let mut model = self.data.model.clone();
            model.set_real(vr, value + h);
            model.on_set(vr);
            let moved = self
                .initial_values(model, unknown)
                .map_err(|e| format!("{F}: initialization failed: {e}"))?;
            for ((out, m), b) in dv_unknown.iter_mut().zip(&moved).zip(&base) {
                *out += (m - b) / h * seed;
            }
        }
        Ok(fmi2Status::fmi2OK)
    }
}
