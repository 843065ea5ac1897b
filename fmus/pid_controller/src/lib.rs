//! PidController: the behaviour of Modelica.Blocks.Continuous.LimPID (MSL 4.x).
//!
//! P, PI, PD or PID in the standard (ISA) form with the gain outside, setpoint weights for the
//! proportional and derivative paths, a first-order filtered derivative, back-calculation
//! anti-windup with tracking time constant `Ni*Ti`, output limits and optional feed-forward:
//!
//! ```text
//! v_P = wp*u_s - u_m                      v_D = (Td/T_f)*((wd*u_s - u_m) - x_d),  T_f = max(Td/Nd, 1e-14)
//! v   = k*(v_P + x_i + v_D) + kFF*u_ff    y   = min(max(v, yMin), yMax)
//! dx_i/dt = ((u_s - u_m) + (y - v)/(k*Ni))/Ti
//! dx_d/dt = ((wd*u_s - u_m) - x_d)/T_f
//! ```
//! Signal causality: inputs setpoint `u_s`, measurement `u_m`, feed-forward `u_ff`; output `y`
//! (direct feedthrough from all three). The integrator state `x_i` and the unlimited output
//! `y_unlimited` are exposed for diagnosis.

#![warn(missing_docs)]

use exosim::model::solver::Method;
use exosim::model::{Jacobian, Model, ModelInfo};
use exosim::ModelInterface;
use serde::{Deserialize, Serialize};

/// `controllerType` values (Modelica.Blocks.Types.SimpleController).
pub mod controller_type {
    /// Proportional only.
    pub const P: i32 = 1;
    /// Proportional + integral.
    pub const PI: i32 = 2;
    /// Proportional + derivative.
    pub const PD: i32 = 3;
    /// Proportional + integral + derivative.
    pub const PID: i32 = 4;
}

/// `initType` values (Modelica.Blocks.Types.Init, without NoInit's solver freedom).
pub mod init_type {
    /// Start from `xi_start`, `xd_start` (the guesses are used as they are).
    pub const NO_INIT: i32 = 1;
    /// Integrator and derivative filter at steady state for the initial inputs.
    pub const STEADY_STATE: i32 = 2;
    /// `x_i = xi_start`, `x_d = xd_start`.
    pub const INITIAL_STATE: i32 = 3;
    /// Controller output before the limiter (without feed-forward) equals `y_start`; derivative
    /// filter at steady state.
    pub const INITIAL_OUTPUT: i32 = 4;
}

/// The PID controller model. Field docs give units; the `#[var]` declarations are the interface.
#[derive(ModelInterface, Clone, Debug, Serialize, Deserialize)]
pub struct PidController {
    /// Controller structure: 1 = P, 2 = PI, 3 = PD, 4 = PID.
    #[var(
        name = "controllerType",
        causality = "parameter",
        enumeration = "SimpleController",
        items = "P PI PD PID",
        start = 4,
        description = "Type of controller: 1 = P, 2 = PI, 3 = PD, 4 = PID"
    )]
    pub controller_type: i32,
    /// Gain (unit: output per unit of the control error).
    #[var(
        name = "k",
        causality = "parameter",
        start = 1.0,
        description = "Gain of controller, must be non-zero"
    )]
    pub k: f64,
    /// Integrator time constant \[s\].
    #[var(
        name = "Ti",
        causality = "parameter",
        unit = "s",
        start = 0.5,
        min = 1e-12,
        description = "Time constant of the integrator"
    )]
    pub ti: f64,
    /// Derivative time constant \[s\].
    #[var(
        name = "Td",
        causality = "parameter",
        unit = "s",
        start = 0.1,
        min = 0.0,
        description = "Time constant of the derivative block"
    )]
    pub td: f64,
    /// Upper output limit.
    #[var(
        name = "yMax",
        causality = "parameter",
        start = 1.0,
        description = "Upper limit of output"
    )]
    pub y_max: f64,
    /// Whether the limits are symmetric: `yMin = -yMax` and the `yMin` parameter is ignored.
    #[var(
        name = "symmetricLimits",
        causality = "parameter",
        start = true,
        description = "true: yMin = -yMax (the yMin parameter is ignored); false: yMin as given"
    )]
    pub symmetric_limits: bool,
    /// Lower output limit, used only when `symmetricLimits = false`.
    #[var(
        name = "yMin",
        causality = "parameter",
        start = -1.0,
        description = "Lower limit of output (used only when symmetricLimits = false)"
    )]
    pub y_min: f64,
    /// Setpoint weight of the proportional path.
    #[var(
        name = "wp",
        causality = "parameter",
        unit = "1",
        start = 1.0,
        min = 0.0,
        description = "Set-point weight for the proportional block (0..1)"
    )]
    pub wp: f64,
    /// Setpoint weight of the derivative path.
    #[var(
        name = "wd",
        causality = "parameter",
        unit = "1",
        start = 0.0,
        min = 0.0,
        description = "Set-point weight for the derivative block (0..1)"
    )]
    pub wd: f64,
    /// Anti-windup factor: tracking time constant is `Ni*Ti`.
    #[var(
        name = "Ni",
        causality = "parameter",
        unit = "1",
        start = 0.9,
        min = 1e-12,
        description = "Ni*Ti is the time constant of the anti-windup compensation"
    )]
    pub ni: f64,
    /// Derivative filter factor: filter time constant is `Td/Nd`.
    #[var(
        name = "Nd",
        causality = "parameter",
        unit = "1",
        start = 10.0,
        min = 1e-12,
        description = "The higher Nd, the more ideal the derivative block"
    )]
    pub nd: f64,
    /// Whether `u_ff` is added.
    #[var(
        name = "withFeedForward",
        causality = "parameter",
        start = false,
        description = "Use the feed-forward input u_ff"
    )]
    pub with_feed_forward: bool,
    /// Feed-forward gain.
    #[var(
        name = "kFF",
        causality = "parameter",
        start = 1.0,
        description = "Gain of the feed-forward input"
    )]
    pub k_ff: f64,
    /// Initialization: 1 = NoInit, 2 = SteadyState, 3 = InitialState, 4 = InitialOutput.
    #[var(
        name = "initType",
        causality = "parameter",
        enumeration = "Init",
        items = "NoInit SteadyState InitialState InitialOutput",
        start = 3,
        description = "Initialization: 1 = NoInit, 2 = SteadyState, 3 = InitialState, 4 = InitialOutput"
    )]
    pub init_type: i32,
    /// Initial integrator state.
    #[var(
        name = "xi_start",
        causality = "parameter",
        start = 0.0,
        description = "Initial or guess value of the integrator state x_i"
    )]
    pub xi_start: f64,
    /// Initial derivative filter state.
    #[var(
        name = "xd_start",
        causality = "parameter",
        start = 0.0,
        description = "Initial or guess value of the derivative filter state x_d"
    )]
    pub xd_start: f64,
    /// Initial output for initType = InitialOutput.
    #[var(
        name = "y_start",
        causality = "parameter",
        start = 0.0,
        description = "Initial value of the output (initType = InitialOutput)"
    )]
    pub y_start: f64,
    /// Setpoint.
    #[var(
        name = "u_s",
        causality = "input",
        start = 0.0,
        description = "Connector of setpoint input signal"
    )]
    pub u_s: f64,
    /// Measurement.
    #[var(
        name = "u_m",
        causality = "input",
        start = 0.0,
        description = "Connector of measurement input signal"
    )]
    pub u_m: f64,
    /// Feed-forward input.
    #[var(
        name = "u_ff",
        causality = "input",
        start = 0.0,
        description = "Optional connector of feed-forward input signal"
    )]
    pub u_ff: f64,
    /// Controller output (limited).
    #[var(
        name = "y",
        causality = "output",
        depends = "u_s u_m u_ff x_i x_d",
        description = "Connector of actuator output signal"
    )]
    pub y: f64,
    /// Controller output before the limiter.
    #[var(
        name = "y_unlimited",
        causality = "output",
        depends = "u_s u_m u_ff x_i x_d",
        description = "Controller output before the limiter (includes feed-forward)"
    )]
    pub y_unlimited: f64,
    /// Integrator state.
    #[var(
        name = "x_i",
        state,
        unit = "1",
        initial = "calculated",
        description = "State of the integrator (output of the I block before the gain k)"
    )]
    pub x_i: f64,
    /// Derivative filter state.
    #[var(
        name = "x_d",
        state,
        unit = "1",
        initial = "calculated",
        description = "State of the derivative filter"
    )]
    pub x_d: f64,
}

/// The factors of an evaluation that depend on parameters only (and the feed-forward input).
struct Factors {
    with_i: bool,
    with_d: bool,
    /// `1/T_f` [1/s].
    inverse_t_f: f64,
    /// `Td/T_f` [1].
    c_d: f64,
    /// The lower output limit in effect.
    lo: f64,
    /// `kFF*u_ff` with feed-forward, else 0.
    ff: f64,
}

/// Intermediate values of one evaluation.
#[derive(Clone, Copy)]
struct Eval {
    v: f64,
    y: f64,
    saturated: bool,
}

impl PidController {
    fn with_i(&self) -> bool {
        matches!(
            self.controller_type,
            controller_type::PI | controller_type::PID
        )
    }

    fn with_d(&self) -> bool {
        matches!(
            self.controller_type,
            controller_type::PD | controller_type::PID
        ) && self.td > 0.0
    }

    fn t_filter(&self) -> f64 {
        (self.td / self.nd).max(1e-14)
    }

    /// Lower output limit in effect: `-yMax` with `symmetricLimits`, else `yMin`.
    pub fn y_min_effective(&self) -> f64 {
        if self.symmetric_limits {
            -self.y_max
        } else {
            self.y_min
        }
    }

    fn ff(&self) -> f64 {
        if self.with_feed_forward {
            self.k_ff * self.u_ff
        } else {
            0.0
        }
    }

    /// `1/T_f` [1/s]: parameters only, so its division stays off the states' dependency chain
    /// through the integrator's stages.
    fn inverse_t_filter(&self) -> f64 {
        1.0 / self.t_filter()
    }

    /// The parameters' factors of one evaluation, each worked out once.
    fn factors(&self) -> Factors {
        let inverse_t_f = self.inverse_t_filter();
        Factors {
            with_i: self.with_i(),
            with_d: self.with_d(),
            inverse_t_f,
            c_d: self.td * inverse_t_f,
            lo: self.y_min_effective(),
            ff: self.ff(),
        }
    }

    /// The derivative filter's input error `(wd*u_s - u_m) - x_d` [1].
    fn e_d(&self) -> f64 {
        (self.wd * self.u_s - self.u_m) - self.x_d
    }

    fn v_d(&self) -> f64 {
        if self.with_d() {
            self.td * self.inverse_t_filter() * self.e_d()
        } else {
            0.0
        }
    }

    fn eval(&self, f: &Factors) -> Eval {
        let v_p = self.wp * self.u_s - self.u_m;
        let x_i = if f.with_i { self.x_i } else { 0.0 };
        let v_d = if f.with_d { f.c_d * self.e_d() } else { 0.0 };
        let v = self.k * (v_p + x_i + v_d) + f.ff;
        let (lo, hi) = (f.lo, self.y_max);
        // min(max(v, yMin), yMax) as written (no panic at a point with yMin > yMax, which
        // validate refuses but the structure sampler may evaluate).
        let y = v.max(lo).min(hi);
        Eval {
            v,
            y,
            saturated: v > hi || v < lo,
        }
    }

    /// The Jacobian's rows (der(x_i), der(x_d), then with `outputs` y and y_unlimited) over
    /// its columns x_i, x_d, u_s, u_m, u_ff.
    fn jacobian_rows(&self, jac: &mut Jacobian, outputs: bool) {
        let f = self.factors();
        self.jacobian_rows_at(&f, &self.eval(&f), jac, outputs);
    }

    /// The state derivatives with the factors `f`; `eval` gives the evaluation (taken only with
    /// an integrator, whose windup term needs it).
    #[inline(always)]
    fn derivatives_at(&self, f: &Factors, eval: impl FnOnce() -> Eval, dx: &mut [f64]) {
        dx[0] = if f.with_i {
            let ev = eval();
            // The windup term vanishes unless the output is limited.
            let windup = if ev.saturated {
                (ev.y - ev.v) * (1.0 / (self.k * self.ni))
            } else {
                0.0
            };
            ((self.u_s - self.u_m) + windup) * (1.0 / self.ti)
        } else {
            0.0
        };
        dx[1] = if f.with_d {
            self.e_d() * f.inverse_t_f
        } else {
            0.0
        };
    }

    /// [`Self::jacobian_rows`] from the evaluation `ev` with the factors `f`.
    #[inline(always)]
    fn jacobian_rows_at(&self, f: &Factors, ev: &Eval, jac: &mut Jacobian, outputs: bool) {
        let i = if f.with_i { 1.0 } else { 0.0 };
        let d = if f.with_d { 1.0 } else { 0.0 };
        let inverse_t_f = f.inverse_t_f;
        let c_d = d * f.c_d;
        let ff = if self.with_feed_forward {
            self.k_ff
        } else {
            0.0
        };
        let dv = [
            self.k * i,
            -self.k * c_d,
            self.k * (self.wp + c_d * self.wd),
            -self.k * (1.0 + c_d),
            ff,
        ];
        let s = if ev.saturated { 0.0 } else { 1.0 };
        let de = [0.0, 0.0, 1.0, -1.0, 0.0];
        let dxd = [0.0, -1.0, self.wd, -1.0, 0.0];
        let (track_gain, i_rate, d_rate) = ((s - 1.0) / self.ni, i / self.ti, d * inverse_t_f);
        // The tracking term (s - 1) dv/(k Ni), from dv/k where dv is proportional to k (no 1/k
        // that overflows for a tiny gain), and zero unless the output is limited.
        let track = [
            track_gain * i,
            track_gain * -c_d,
            track_gain * (self.wp + c_d * self.wd),
            track_gain * -(1.0 + c_d),
            track_gain * ff / self.k,
        ];
        jac.set_row(
            0,
            &std::array::from_fn::<f64, 5, _>(|c| i_rate * (de[c] + track[c])),
        );
        jac.set_row(1, &dxd.map(|v| d_rate * v));
        if outputs {
            jac.set_row(2, &dv.map(|v| s * v));
            jac.set_row(3, &dv);
        }
    }
}

impl Model for PidController {
    const INFO: ModelInfo = ModelInfo {
        name: "PidController",
        description: "PID controller with limited output, anti-windup compensation, setpoint \
                      weighting and optional feed-forward: the behaviour of \
                      Modelica.Blocks.Continuous.LimPID.",
        equations: &[
            "v_P = wp*u_s - u_m",
            "v_D = (Td/T_f)*((wd*u_s - u_m) - x_d),   T_f = max(Td/Nd, 1e-14)",
            "y_unlimited = v = k*(v_P + x_i + v_D) + kFF*u_ff",
            "y = min(max(v, yMin), yMax)",
            "der(x_i) = ((u_s - u_m) + (y - v)/(k*Ni))/Ti     (PI, PID; else x_i = 0)",
            "der(x_d) = ((wd*u_s - u_m) - x_d)/T_f              (PD, PID with Td > 0)",
        ],
        default_experiment: (0.0, 1.0, 1e-3),
    };

    // Three derivative evaluations per internal step instead of RODAS4's six; the communication
    // step, not the accuracy, sets the PID's steps (1.06 per 1 ms step of the bench, 1.01 with
    // RODAS4, at ROS4's tighter local tolerance; tests/global_error.rs).
    const INTEGRATOR: Method = Method::Ros4;

    fn warnings(&self) -> Vec<String> {
        // yMin changed from its start value while symmetricLimits makes it ignored: earlier
        // versions honoured an explicitly set yMin, so say what happens now.
        if self.symmetric_limits && self.y_min != -1.0 && self.y_min != -self.y_max {
            vec![format!(
                "yMin = {} is ignored because symmetricLimits = true (the lower limit is -yMax = \
                 {}); set symmetricLimits = false to use yMin",
                self.y_min, -self.y_max
            )]
        } else {
            Vec::new()
        }
    }

    fn validate(&self) -> Result<(), String> {
        if self.k == 0.0 {
            return Err("k = 0 is not allowed: the gain of the controller must be non-zero".into());
        }
        let lo = self.y_min_effective();
        if lo > self.y_max {
            return Err(format!(
                "yMin = {lo} is above yMax = {}: the limits need yMin <= yMax",
                self.y_max
            ));
        }
        if self.init_type == init_type::INITIAL_OUTPUT && !(lo..=self.y_max).contains(&self.y_start)
        {
            return Err(format!(
                "initType = 4 (InitialOutput) needs y_start within the limits, but y_start = {} is \
                 outside [yMin, yMax] = [{lo}, {}]",
                self.y_start, self.y_max
            ));
        }
        if self.init_type == init_type::INITIAL_OUTPUT && !self.with_i() {
            return Err(format!(
                "initType = 4 (InitialOutput) needs an integrator, but controllerType = {} has none \
                 (use 2 = PI or 4 = PID)",
                self.controller_type
            ));
        }
        Ok(())
    }

    fn initialize(&mut self, _time: f64) -> Result<(), String> {
        let ud = self.wd * self.u_s - self.u_m;
        match self.init_type {
            init_type::STEADY_STATE => {
                self.x_d = if self.with_d() { ud } else { self.xd_start };
                self.x_i = self.xi_start;
                if self.with_i() {
                    // der(x_i) = 0 needs e = 0 (any x_i) or a saturated output with
                    // v = y_limit + k*Ni*e.
                    let e = self.u_s - self.u_m;
                    if e != 0.0 {
                        let limit = if self.k * e > 0.0 {
                            self.y_max
                        } else {
                            self.y_min_effective()
                        };
                        let v = limit + self.k * self.ni * e;
                        self.x_i =
                            (v - self.ff()) / self.k - (self.wp * self.u_s - self.u_m) - self.v_d();
                    }
                }
            }
            init_type::INITIAL_OUTPUT => {
                self.x_d = if self.with_d() { ud } else { self.xd_start };
                self.x_i = self.y_start / self.k - (self.wp * self.u_s - self.u_m) - self.v_d();
            }
            _ => {
                self.x_i = self.xi_start;
                self.x_d = self.xd_start;
            }
        }
        if !self.with_i() {
            self.x_i = 0.0;
        }
        Ok(())
    }

    fn derivatives(&self, _time: f64, dx: &mut [f64]) {
        let f = self.factors();
        self.derivatives_at(&f, || self.eval(&f), dx);
    }

    fn state_jacobian(&self, _time: f64, jac: &mut Jacobian) -> bool {
        self.jacobian_rows(jac, false);
        true
    }

    // One set of factors and one evaluation for both, at the start of every internal step.
    fn derivatives_and_state_jacobian(
        &self,
        _time: f64,
        dx: &mut [f64],
        jac: &mut Jacobian,
    ) -> bool {
        let f = self.factors();
        let ev = self.eval(&f);
        self.derivatives_at(&f, || ev, dx);
        self.jacobian_rows_at(&f, &ev, jac, false);
        true
    }

    fn calculate(&mut self, _time: f64) {
        let ev = self.eval(&self.factors());
        self.y = ev.y;
        self.y_unlimited = ev.v;
    }

    fn jacobian(&self, _time: f64, jac: &mut Jacobian) -> bool {
        self.jacobian_rows(jac, true);
        true
    }
}

#[cfg(feature = "fmu")]
exosim::export_fmi2!(PidController);
