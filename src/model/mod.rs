//! The model core: a model is variables + parameters + continuous states + derivatives + outputs.
//!
//! Nothing here knows about FMI. A model author writes a struct whose fields are the variables,
//! declares each one once with `#[var(...)]` (read by [`exosim_derive::ModelInterface`], which
//! implements [`ModelInterface`]), and implements the physics in [`Model`]. The FMI adapter in
//! [`crate::fmi2`], the packer in [`crate::pack`] and the documentation tables all read the same
//! declaration.

pub mod rosenbrock;
pub mod solver;
pub mod units;

use serde::{de::DeserializeOwned, Serialize};

/// FMI-independent causality of a variable (the FMI 2.0 vocabulary, which every tool knows).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before the simulation (fixed) or between steps (tunable).
    Parameter,
    /// Computed from parameters during initialization.
    CalculatedParameter,
    /// Set by the environment at every communication point.
    Input,
    /// Read by the environment.
    Output,
    /// Internal value, readable for diagnosis (states, derivatives, intermediate values).
    Local,
}

/// How a variable changes in time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// Changes only at event instants (between communication steps) by the user.
    Tunable,
    /// Changes only at events.
    Discrete,
    /// Changes continuously (Real only).
    Continuous,
}

/// How a variable's initial value is found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess that initialization may change.
    Approx,
    /// Computed during initialization; no start value.
    Calculated,
}

/// Value type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VariableType {
    /// `f64`
    Real,
    /// `i32`
    Integer,
    /// `bool`
    Boolean,
}

/// The one declaration of a model variable. Value references are indices into
/// [`ModelInterface::VARIABLES`].
#[derive(Clone, Copy, Debug)]
pub struct Variable {
    /// Name as users see it (structured FMI names, e.g. `der(x_i)`).
    pub name: &'static str,
    /// Value reference: the position of the variable in [`ModelInterface::VARIABLES`].
    pub value_reference: u32,
    /// Value type.
    pub kind: VariableType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Initial kind; `None` means the FMI default for the causality/variability pair.
    pub initial: Option<Initial>,
    /// SI unit (a name from [`units::UNITS`]).
    pub unit: Option<&'static str>,
    /// Unit tools should show by default (a display unit of `unit`).
    pub display_unit: Option<&'static str>,
    /// Start value (Integer and Boolean stored as f64: 0/1 for Boolean).
    pub start: Option<f64>,
    /// Smallest allowed value (in `unit`).
    pub min: Option<f64>,
    /// Largest allowed value (in `unit`).
    pub max: Option<f64>,
    /// Typical magnitude; scales solver tolerances and finite-difference increments.
    pub nominal: Option<f64>,
    /// One line for users.
    pub description: &'static str,
    /// Index of this variable among the continuous states, if it is one.
    pub state_index: Option<usize>,
    /// Value reference of the state whose time derivative this variable is.
    pub derivative_of: Option<u32>,
    /// For outputs: names of the inputs and states it depends on (`None`: on all of them).
    pub depends_on: Option<&'static [&'static str]>,
    /// For Integer variables that take named values: the enumeration type (values 1, 2, ...).
    pub enumeration: Option<&'static Enumeration>,
}

/// A named set of Integer values 1, 2, ... (an FMI `Enumeration` type, a Modelica enumeration).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enumeration {
    /// Type name, e.g. `SimpleController`.
    pub name: &'static str,
    /// Item names in value order: item `i` has value `i + 1`.
    pub items: &'static [&'static str],
}

impl Variable {
    /// The initial kind that applies (explicit or the FMI 2.0 default).
    pub fn effective_initial(&self) -> Option<Initial> {
        if self.initial.is_some() {
            return self.initial;
        }
        match (self.causality, self.variability) {
            (_, Variability::Constant) => Some(Initial::Exact),
            (Causality::Parameter, _) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _) => Some(Initial::Calculated),
            (Causality::Input, _) => None,
            (Causality::Output | Causality::Local, _) => Some(Initial::Calculated),
        }
    }

    /// Nominal magnitude, 1 when none is declared.
    pub fn nominal_or_one(&self) -> f64 {
        self.nominal.unwrap_or(1.0).abs().max(f64::MIN_POSITIVE)
    }

    /// Checks a new value against the declared range; the error names variable, value and range.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!(
                "{} = {} is not a finite number{}",
                self.name,
                fmt_num(value),
                self.range_text()
            ));
        }
        let below = self.min.is_some_and(|m| value < m);
        let above = self.max.is_some_and(|m| value > m);
        if below || above {
            return Err(format!(
                "{} = {} is outside its allowed range{}",
                self.name,
                fmt_num(value),
                self.range_text()
            ));
        }
        Ok(())
    }

    fn range_text(&self) -> String {
        let unit = self.unit.map(|u| format!(" {u}")).unwrap_or_default();
        match self.range() {
            Some(r) => format!(" {r}{unit}"),
            None => String::new(),
        }
    }

    /// The declared range as `(min, max)`, a bound not declared being infinite; `None` when
    /// neither is declared.
    pub fn bounds(&self) -> Option<(f64, f64)> {
        (self.min.is_some() || self.max.is_some()).then(|| {
            (
                self.min.unwrap_or(f64::NEG_INFINITY),
                self.max.unwrap_or(f64::INFINITY),
            )
        })
    }

    /// `value` limited to the declared range (the one rule for clamping inputs, see
    /// [`clamp_to`]); unchanged when the variable has no bounds.
    #[inline]
    pub fn clamp(&self, value: f64) -> f64 {
        self.bounds()
            .map_or(value, |bounds| clamp_to(value, bounds))
    }

    /// The allowed range as text, e.g. `[0, inf)`; `None` when unbounded.
    pub fn range(&self) -> Option<String> {
        match (self.min, self.max) {
            (Some(a), Some(b)) => Some(format!("[{}, {}]", fmt_num(a), fmt_num(b))),
            (Some(a), None) => Some(format!("[{}, inf)", fmt_num(a))),
            (None, Some(b)) => Some(format!("(-inf, {}]", fmt_num(b))),
            (None, None) => None,
        }
    }
}

/// `value` limited to `[lo, hi]` (`lo <= hi`), the way an FMU clamps an input set out of its
/// range: a value set from outside, and the stages' values of an input following a polynomial.
/// A NaN `value` gives `lo` (`f64::max` ignores NaN); the adapter refuses values that are not
/// finite before it clamps.
#[inline]
pub fn clamp_to(value: f64, (lo, hi): (f64, f64)) -> f64 {
    value.max(lo).min(hi)
}

/// Formats a number the short way users read it: `4`, `0.5`, `1e-12`, `NaN`, `inf`.
pub fn fmt_num(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{}", x as i64)
    } else {
        format!("{x:?}")
    }
}

/// Model-wide facts the packer writes into the FMU.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// Model name and FMU model identifier (file name of the shared library).
    pub name: &'static str,
    /// One paragraph for users.
    pub description: &'static str,
    /// Equations in short, shown in the FMU's documentation (plain text, one per line).
    pub equations: &'static [&'static str],
    /// Default experiment: start, stop, step size \[s\].
    pub default_experiment: (f64, f64, f64),
}

/// The part of a model that is derived from its variable declarations.
///
/// Implemented by `#[derive(ModelInterface)]`; write it by hand only for tests.
pub trait ModelInterface {
    /// Every variable, in value-reference order: first the declared fields, then one derivative
    /// variable `der(<state>)` per continuous state.
    const VARIABLES: &'static [Variable];
    /// Number of continuous states.
    const N_STATES: usize;
    /// Value references of the continuous states, in state order.
    const STATE_VRS: &'static [u32];
    /// Reads a Real field; `None` for a value reference that is not a Real field.
    fn get_real(&self, vr: u32) -> Option<f64>;
    /// Writes a Real field; `false` for a value reference that is not a Real field.
    fn set_real(&mut self, vr: u32, value: f64) -> bool;
    /// Reads an Integer field.
    fn get_integer(&self, vr: u32) -> Option<i32>;
    /// Writes an Integer field.
    fn set_integer(&mut self, vr: u32, value: i32) -> bool;
    /// Reads a Boolean field.
    fn get_boolean(&self, vr: u32) -> Option<bool>;
    /// Writes a Boolean field.
    fn set_boolean(&mut self, vr: u32, value: bool) -> bool;
    /// Copies the continuous states into `x` (length [`Self::N_STATES`]).
    fn get_states(&self, x: &mut [f64]);
    /// Sets the continuous states from `x`.
    fn set_states(&mut self, x: &[f64]);
}

/// A dense Jacobian of the model's derivatives and outputs, row-major.
///
/// Rows: the derivatives of the states (state order), then the Real outputs (declaration order).
/// Columns: the states (state order), then the Real inputs (declaration order).
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobian {
    /// Number of rows = states + Real outputs.
    pub rows: usize,
    /// Number of columns = states + Real inputs.
    pub cols: usize,
    /// Row-major entries.
    pub data: Vec<f64>,
}

impl Jacobian {
    /// A zero Jacobian of the given shape.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self {
            rows,
            cols,
            data: vec![0.0; rows * cols],
        }
    }

    /// Entry (row, col).
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.data[row * self.cols + col]
    }

    /// Sets entry (row, col).
    pub fn set(&mut self, row: usize, col: usize, value: f64) {
        self.data[row * self.cols + col] = value;
    }

    /// Sets the entries of row `row` from column 0 on to `values` (one bounds check for the
    /// row, where [`Self::set`] checks every entry).
    ///
    /// # Panics
    /// When `row` is not a row or `values` is longer than a row.
    #[inline]
    pub fn set_row(&mut self, row: usize, values: &[f64]) {
        assert!(
            row < self.rows && values.len() <= self.cols,
            "row {row} of {} values outside the {} x {} Jacobian",
            values.len(),
            self.rows,
            self.cols
        );
        let start = row * self.cols;
        self.data[start..start + values.len()].copy_from_slice(values);
    }

    /// Sets rows `first`, `first + 1`, ... to `rows`, each as [`Self::set_row`] does.
    ///
    /// # Panics
    /// When a row is outside the Jacobian or longer than a row.
    #[inline]
    pub fn set_rows<const C: usize>(&mut self, first: usize, rows: &[[f64; C]]) {
        for (r, row) in rows.iter().enumerate() {
            self.set_row(first + r, row);
        }
    }

    /// `out = (df/dx) v`: the square state block (the first `v.len()` rows and columns, the
    /// states') times `v`, as an implicit integrator asks for it; `out[v.len()..]` is left as
    /// it is.
    ///
    /// # Panics
    ///
    /// When `out` is shorter than `v`, or the Jacobian has no columns or fewer than `v` has
    /// entries.
    ///
    /// ```
    /// # use exosim::model::Jacobian;
    /// // Two states, one output row, one input column: only the 2 x 2 block is used.
    /// let jac = Jacobian { rows: 3, cols: 3, data: vec![1.0, 2.0, 9.0, 3.0, 4.0, 9.0, 9.0, 9.0, 9.0] };
    /// let mut out = [0.0; 2];
    /// jac.state_block_times(&[1.0, -1.0], &mut out);
    /// assert_eq!(out, [-1.0, -1.0]);
    /// ```
    pub fn state_block_times(&self, v: &[f64], out: &mut [f64]) {
        let n = v.len();
        for (row, o) in self.data.chunks_exact(self.cols).zip(&mut out[..n]) {
            *o = row[..n].iter().zip(v).map(|(a, b)| a * b).sum();
        }
    }
}

/// The physics of a model. The author implements this next to the derived [`ModelInterface`].
///
/// The adapter guarantees the order: parameters and start values are set, then
/// [`Model::initialize`] runs once (at the end of initialization), then [`Model::derivatives`]
/// and [`Model::calculate`] are called as often as needed, always after any change of time,
/// states or inputs.
pub trait Model:
    ModelInterface + Default + Clone + Serialize + DeserializeOwned + Send + 'static
{
    /// Name, description, equations and default experiment.
    const INFO: ModelInfo;

    /// The stiff method that integrates this model inside co-simulation steps (chosen per model
    /// by measurement: `cargo bench --bench cs_step`).
    const INTEGRATOR: solver::Method = solver::Method::Rodas4;

    /// The local relative tolerance of [`Self::INTEGRATOR`] per unit of the FMU's tolerance when
    /// this model's own global-error measurement sets it (`tests/global_error.rs`, with the model's
    /// [`Self::error_magnitude`]); `None` takes the method's [`solver::Method::tolerance_factor`].
    /// See [`solver::local_tolerance_factor`]. Must be in (0, 1] (checked when the model is built);
    /// it applies to [`Self::INTEGRATOR`] only (another method, or the diffsol fallback of a
    /// fast-path method, takes its own factor).
    const TOLERANCE_FACTOR: Option<f64> = None;

    /// Checks parameters that depend on each other (single-variable ranges are checked from the
    /// declaration already). The error text names the parameter, its value and what is allowed.
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }

    /// Parameter values that are allowed but probably not what the user meant (e.g. a value
    /// that another parameter makes ignored). Each is logged as a warning, naming the
    /// parameters, at `fmi2ExitInitializationMode`, which then returns `fmi2Warning`.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// Called after a variable was set by the user (value reference of the variable).
    fn on_set(&mut self, _vr: u32) {}

    /// Computes the initial states (and calculated parameters) from parameters and inputs at
    /// the start time.
    fn initialize(&mut self, _time: f64) -> Result<(), String> {
        Ok(())
    }

    /// Time derivatives of the continuous states at the current time, states and inputs.
    fn derivatives(&self, time: f64, dx: &mut [f64]);

    /// Updates outputs and local variables from the current time, states and inputs.
    fn calculate(&mut self, time: f64);

    /// Analytic Jacobian (see [`Jacobian`] for the layout); returns `false` when the model has
    /// none, in which case finite differences are used (and co-simulation steps run on diffsol).
    /// The answer must not change over the model's life, and every entry of the rows the model
    /// fills must be written at every call (the buffer is reused between calls, so an entry
    /// left out would keep an earlier value). With a Jacobian the fast path (the default
    /// [`solver::Method::Rodas4`], or [`solver::Method::Ros4`]) assumes the derivatives depend
    /// on time only through the inputs; a model whose derivatives depend on time explicitly
    /// picks a diffsol method.
    fn jacobian(&self, _time: f64, _jac: &mut Jacobian) -> bool {
        false
    }

    /// The rows of [`Model::jacobian`] that belong to the state derivatives, over all their
    /// columns (states and inputs: with driven inputs the integrator reads `df/du`), which is
    /// all the integrators read (the fast path once per internal step, through
    /// [`Model::derivatives_and_state_jacobian`]; the diffsol path directly, at each new point
    /// where it wants a Jacobian); the output rows of `jac` may be left as they were. Its answer
    /// at the first call decides whether a co-simulation step runs on the fast path (and
    /// on the diffsol path, analytic Jacobian or finite differences). A model whose output rows
    /// cost much overrides this; by default the whole Jacobian.
    fn state_jacobian(&self, time: f64, jac: &mut Jacobian) -> bool {
        self.jacobian(time, jac)
    }

    /// [`Model::derivatives`] into `dx` and [`Model::state_jacobian`] into `jac` at once, as the
    /// integrator needs them at the start of every internal step; returns what
    /// `state_jacobian` returns. A model that gets both from one evaluation overrides this (the
    /// results must equal the two separate calls, `tests/state_jacobian.rs`); it is called only
    /// for models whose `state_jacobian` returns `true`, so an override alone does not give a
    /// model the fast path.
    fn derivatives_and_state_jacobian(
        &self,
        time: f64,
        dx: &mut [f64],
        jac: &mut Jacobian,
    ) -> bool {
        self.derivatives(time, dx);
        self.state_jacobian(time, jac)
    }

    /// The magnitude \[the state's unit\] that the fast path's error control measures state
    /// `state`'s error against, over a step from `before` to `after`: the step is accepted when
    /// the RMS over the states of `error_i / (rtol * magnitude_i)` is at most 1. By default
    /// `nominal + max(|before|, |after|)` (`nominal`: the state's declared nominal value), a
    /// relative error with the absolute tolerance `rtol * nominal`, the rule of the diffsol path
    /// (which takes no override: its absolute tolerances are fixed per problem). A model
    /// overrides it for a state whose error its solution carries forward grown, e.g. a chamber
    /// pressure near vacuum (HydraulicCylinder). The result must be finite and > 0 for finite
    /// states (0 makes every step's error infinite, and the step fails as if its stages were
    /// not finite); it may depend on parameters but not on time. Called once per state and
    /// internal step, on the model as the step's last stage left it (parameters unchanged).
    #[inline(always)]
    fn error_magnitude(&self, state: usize, nominal: f64, before: f64, after: f64) -> f64 {
        let _ = state;
        relative_error_magnitude(nominal, before, after)
    }
}

/// The default of [`Model::error_magnitude`]: `nominal + max(|before|, |after|)`.
#[inline(always)]
pub fn relative_error_magnitude(nominal: f64, before: f64, after: f64) -> f64 {
    nominal + before.abs().max(after.abs())
}

/// Indices of the Real inputs and Real outputs of a model (the columns and rows of [`Jacobian`]).
pub fn real_inputs<M: ModelInterface>() -> Vec<u32> {
    M::VARIABLES
        .iter()
        .filter(|v| v.kind == VariableType::Real && v.causality == Causality::Input)
        .map(|v| v.value_reference)
        .collect()
}

/// Value references of the Real outputs, in declaration order.
pub fn real_outputs<M: ModelInterface>() -> Vec<u32> {
    M::VARIABLES
        .iter()
        .filter(|v| v.kind == VariableType::Real && v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .collect()
}

/// Jacobian by forward finite differences, increment `sqrt(eps) * max(|x|, nominal)`.
pub fn jacobian_fd<M: Model>(model: &M, time: f64) -> Jacobian {
    let inputs = real_inputs::<M>();
    let outputs = real_outputs::<M>();
    let n = M::N_STATES;
    let mut jac = Jacobian::zeros(n + outputs.len(), n + inputs.len());
    let eval = |m: &mut M, row: &mut Vec<f64>| {
        row.resize(n + outputs.len(), 0.0);
        m.derivatives(time, &mut row[..n]);
        m.calculate(time);
        for (i, &vr) in outputs.iter().enumerate() {
            row[n + i] = m.get_real(vr).unwrap_or(0.0);
        }
    };
    let mut base = model.clone();
    let mut f0 = Vec::new();
    eval(&mut base, &mut f0);
    let mut x = vec![0.0; n];
    model.get_states(&mut x);
    let mut f1 = Vec::new();
    for col in 0..n + inputs.len() {
        let mut m = model.clone();
        let (value, nominal) = if col < n {
            (
                x[col],
                M::VARIABLES[M::STATE_VRS[col] as usize].nominal_or_one(),
            )
        } else {
            let vr = inputs[col - n];
            (
                m.get_real(vr).unwrap_or(0.0),
                M::VARIABLES[vr as usize].nominal_or_one(),
            )
        };
        let dv = f64::EPSILON.sqrt() * value.abs().max(nominal);
        if col < n {
            let mut xp = x.clone();
            xp[col] += dv;
            m.set_states(&xp);
        } else {
            m.set_real(inputs[col - n], value + dv);
        }
        eval(&mut m, &mut f1);
        for row in 0..jac.rows {
            jac.set(row, col, (f1[row] - f0[row]) / dv);
        }
    }
    jac
}

/// Looks a variable up by name.
pub fn variable_by_name<M: ModelInterface>(name: &str) -> Option<&'static Variable> {
    M::VARIABLES.iter().find(|v| v.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(min: Option<f64>, max: Option<f64>) -> Variable {
        Variable {
            name: "u",
            value_reference: 0,
            kind: VariableType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            unit: None,
            display_unit: None,
            start: Some(0.0),
            min,
            max,
            nominal: None,
            description: "",
            state_index: None,
            derivative_of: None,
            depends_on: None,
            enumeration: None,
        }
    }

    /// Both bounds, one of them, none: the bounds with the missing side infinite, and values
    /// clamped to them (unchanged inside and without bounds; NaN to the lower bound).
    #[test]
    fn bounds_and_clamp() {
        let both = input(Some(-1.0), Some(2.0));
        assert_eq!(both.bounds(), Some((-1.0, 2.0)));
        assert_eq!(
            [-3.0, -1.0, 0.5, 2.0, 7.0].map(|u| both.clamp(u)),
            [-1.0, -1.0, 0.5, 2.0, 2.0]
        );
        let above = input(Some(0.0), None);
        assert_eq!(above.bounds(), Some((0.0, f64::INFINITY)));
        assert_eq!([-1.0, 1e300].map(|u| above.clamp(u)), [0.0, 1e300]);
        let below = input(None, Some(0.0));
        assert_eq!(below.bounds(), Some((f64::NEG_INFINITY, 0.0)));
        assert_eq!([-1e300, 1.0].map(|u| below.clamp(u)), [-1e300, 0.0]);
        let free = input(None, None);
        assert_eq!(free.bounds(), None);
        assert_eq!(free.clamp(-1e300), -1e300);
        assert!(free.clamp(f64::NAN).is_nan());
        assert_eq!(both.clamp(f64::NAN), -1.0);
    }
}
