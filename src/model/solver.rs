//! Error-controlled stiff integration of a model over one communication step.
//!
//! Two paths, chosen by [`Model::INTEGRATOR`]:
//! - [`Method::Rodas4`] (the default) and [`Method::Ros4`]: the fast path of
//!   [`super::rosenbrock`], Rosenbrock methods on fixed-size stack vectors with the model's
//!   analytic Jacobian, for models of up to
//!   [`super::rosenbrock::MAX_STATES`] states. The step size its controller proposes after an
//!   interval's first internal step is carried to the next communication step (it is part of
//!   the FMU state, so save/restore stays bit for bit).
//! - diffsol's L-stable schemes on nalgebra dense matrices with LU, started afresh at every
//!   communication point, for larger models and models without a Jacobian (a fast-path model
//!   without one falls back to [`Method::Esdirk34`]); their Jacobian-vector products come from
//!   the analytic Jacobian when there is one, else from a directional finite difference.
//!
//! Why L-stable one-step schemes restarted at every communication point: the hydraulic models
//! have eigenvalues near -1e4 1/s, so an explicit method would need steps below 0.1 ms whatever
//! the accuracy asks; the inputs jump at every communication point, so history from before it is
//! stale; and the FMU state stays exactly the model state plus the suggested first step.
//!
//! Tolerances: the user's tolerance bounds the *global* error of the states at the
//! communication points; [`Method::tolerance_factor`] is the local tolerance each method needs
//! for that, measured by `tests/global_error.rs` against tight references.

use std::cell::{Cell, RefCell};

use diffsol::{
    NalgebraLU, NalgebraMat, NalgebraVec, OdeBuilder, OdeEquations, OdeSolverConfig,
    OdeSolverMethod, OdeSolverStopReason, Vector,
};

use super::{Jacobian, Model};

/// What one call of [`integrate`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepReport {
    /// Accepted internal steps.
    pub steps: usize,
    /// Rejected internal steps (error test or Newton failures).
    pub rejected: usize,
    /// A good first internal step for the next call \[s\]: diffsol, the size of the last
    /// accepted internal step; the fast path (RODAS4, ROS4), the step its controller proposed
    /// after the interval's first step (which, like the next interval's first, takes the kick of
    /// the inputs set at the communication point).
    pub last_step: f64,
    /// Evaluations of the model's derivatives.
    pub f_evals: usize,
    /// Evaluations of the model's Jacobian.
    pub jacobian_evals: usize,
    /// LU factorizations of the iteration matrix.
    pub lu_factorizations: usize,
}

/// Largest number of internal steps one communication step may take.
pub const MAX_INTERNAL_STEPS: usize = 200_000;

/// The stiff schemes: the fixed-size fast path and diffsol's one-step and multistep schemes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// RODAS4 (Hairer and Wanner): 6 stages, order 4 with an embedded order-3 estimate,
    /// L-stable, stiffly accurate; needs the model's analytic Jacobian (on the stack, see
    /// [`super::rosenbrock`]).
    Rodas4,
    /// ROS4 (Hairer and Wanner, the L-stable coefficients): 4 stages, 3 derivative
    /// evaluations, order 4 with an embedded order-3 estimate, L-stable; fast path as RODAS4.
    Ros4,
    /// ESDIRK34: 4 stages, order 3 with an embedded order-4 estimate, L-stable.
    Esdirk34,
    /// TR-BDF2: order 2, L-stable.
    TrBdf2,
    /// Variable-order BDF (NDF) 1-5.
    Bdf,
}

impl Method {
    /// What the method is, for documentation.
    pub fn description(self) -> &'static str {
        match self {
            Method::Rodas4 => {
                "RODAS4, a Rosenbrock method of order 4 (Hairer and Wanner), on fixed-size matrices"
            }
            Method::Ros4 => {
                "ROS4, a Rosenbrock method of order 4 (Hairer and Wanner), on fixed-size matrices"
            }
            Method::Esdirk34 => "ESDIRK34 of the diffsol crate",
            Method::TrBdf2 => "TR-BDF2 of the diffsol crate",
            Method::Bdf => "variable-order BDF of the diffsol crate",
        }
    }

    /// Local relative tolerance per unit of the requested global tolerance, for a model that
    /// measures its errors by the default [`super::Model::error_magnitude`]: with
    /// `rtol = tolerance * tolerance_factor()` every state at every communication point stays
    /// within `tolerance` times its range of a tight reference (`tests/global_error.rs`: the PID
    /// analytic cases and the pneumatic motor with its valves modulating, at H = 1e-4, 1e-3, 1e-2
    /// s). RODAS4's global error there reaches 9.5 x its local tolerance (measured worst: the motor
    /// with second-order valves and hysteresis over its motion's whole period at H = 1e-4 s and
    /// 1e-9, 0.48 x the tolerance; 0.57 x at H = 1e-2 s before a change in the error norm's
    /// rounding), hence 0.05. The HydraulicCylinder on the default magnitudes did not stay within
    /// it at 0.05: held inputs within 0.46 x, but with input slopes, where a chamber drawn down
    /// near vacuum refills within 2 ms, up to 1.7 x the tolerance off at 1e-6 and 4-17 x at 1e-9
    /// (diffsol's BDF and ESDIRK34 3-48 x); it measures its pressures' errors its own way and
    /// declares its own factor ([`super::Model::TOLERANCE_FACTOR`], [`local_tolerance_factor`]:
    /// 0.3). Diffsol's schemes end up to 25 times their local tolerance off on the PID's derivative
    /// kick and hundreds of times on the pneumatic motor, hence their blanket 1e-3 (with which
    /// ESDIRK34 still ends 4-6 x the tolerance off on the motor at 1e-9:
    /// `GLOBAL_ERROR_METHOD=esdirk34 GLOBAL_ERROR_REPORT_ONLY=1 cargo test --release --test
    /// global_error pneumatic`, over the test's former quarter period of the motor). ROS4, not
    /// stiffly accurate, ends up to 55 x its local tolerance off at 0.005 (the cylinder with
    /// input slopes, H = 1e-3 s, 1e-9), all three models within 0.28 x the tolerance
    /// (`GLOBAL_ERROR_METHOD=ros4`, over the former windows: half the cylinder's period, a
    /// quarter of the motor's, the cylinder with the default magnitudes); at 0.01 the motor at
    /// H = 1e-2 s and 1e-9 ends 0.97 x off (97 x), too close to the bound, so 0.005 (the PID,
    /// the model on ROS4, then takes 1.06 internal steps per 1 ms step of the bench instead of
    /// 1.05, within 0.06 x the tolerance).
    pub fn tolerance_factor(self) -> f64 {
        match self {
            Method::Rodas4 => RODAS4_TOLERANCE_FACTOR,
            Method::Ros4 => ROS4_TOLERANCE_FACTOR,
            Method::Esdirk34 | Method::TrBdf2 | Method::Bdf => 1e-3,
        }
    }
}

/// The local relative tolerance per unit of the FMU's tolerance for model `M` stepped by
/// `method`: the model's own [`Model::TOLERANCE_FACTOR`] for its [`Model::INTEGRATOR`] when it
/// declares one, else the method's [`Method::tolerance_factor`].
pub fn local_tolerance_factor<M: Model>(method: Method) -> f64 {
    match M::TOLERANCE_FACTOR {
        Some(factor) if method == M::INTEGRATOR => {
            const {
                if let Some(f) = M::TOLERANCE_FACTOR {
                    assert!(
                        f > 0.0 && f <= 1.0,
                        "Model::TOLERANCE_FACTOR must be in (0, 1]"
                    );
                }
            }
            factor
        }
        _ => method.tolerance_factor(),
    }
}

/// See [`Method::tolerance_factor`].
const RODAS4_TOLERANCE_FACTOR: f64 = 0.05;
/// See [`Method::tolerance_factor`].
const ROS4_TOLERANCE_FACTOR: f64 = 0.005;

/// One interval of integration: from `t0` to `t1` \[s\] at the local relative tolerance `rtol`
/// (absolute `rtol * nominal` per state), starting with the internal step `first_step`, with
/// `inputs` following their polynomials over it (set on the model at every evaluation, clamped
/// to each input's declared range as the FMU clamps a value set from outside) and the other
/// inputs held at their current values.
#[derive(Clone, Copy, Debug)]
pub struct Interval<'a> {
    /// Start \[s\].
    pub t0: f64,
    /// End \[s\].
    pub t1: f64,
    /// Local relative tolerance.
    pub rtol: f64,
    /// First internal step to try \[s\]; 0: the method chooses from `t1 - t0`.
    pub first_step: f64,
    /// The inputs that follow polynomials over the interval.
    pub inputs: &'a [InputPolynomial],
}

impl Interval<'static> {
    /// From `t0` to `t1` at `rtol`, the method choosing the first step, every input held.
    pub fn new(t0: f64, t1: f64, rtol: f64) -> Self {
        Self {
            t0,
            t1,
            rtol,
            first_step: 0.0,
            inputs: &[],
        }
    }
}

impl Interval<'_> {
    /// The same interval, its first internal step `h` \[s\] (0: the method's choice).
    pub fn first_step(self, h: f64) -> Self {
        Self {
            first_step: h,
            ..self
        }
    }

    /// The same interval with `inputs` following their polynomials over it.
    pub fn driven(self, inputs: &[InputPolynomial]) -> Interval<'_> {
        Interval {
            t0: self.t0,
            t1: self.t1,
            rtol: self.rtol,
            first_step: self.first_step,
            inputs,
        }
    }
}

/// Integrates the model's continuous states over `interval` with the model's method
/// ([`Model::INTEGRATOR`]).
///
/// On success the model holds the states at `t1` (and the driven inputs their values there); on
/// failure it is unchanged and the error says why.
pub fn integrate<M: Model>(model: &mut M, interval: Interval) -> Result<StepReport, String> {
    integrate_with(M::INTEGRATOR, model, interval)
}

/// [`integrate`] with a chosen method.
pub fn integrate_with<M: Model>(
    method: Method,
    model: &mut M,
    interval: Interval,
) -> Result<StepReport, String> {
    let mut ws = Workspace::new::<M>();
    integrate_in(method, model, interval, &mut ws)
}

/// `value` limited to the declared range of variable `vr` of `M`.
pub fn clamp_to_range<M: Model>(vr: u32, value: f64) -> f64 {
    M::VARIABLES[vr as usize].clamp(value)
}

/// A Real input given over a step as a cubic in the time `s` since the step's start:
/// `value + d1 s + d2 s^2/2 + d3 s^3/6` (the derivatives of orders 1 to 3 at the start, as
/// `fmi2SetRealInputDerivatives` gives them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputPolynomial {
    /// Value reference of the input.
    pub vr: u32,
    /// Value at the step's start.
    pub value: f64,
    /// Derivatives of orders 1, 2, 3 at the step's start.
    pub derivatives: [f64; 3],
}

impl InputPolynomial {
    /// The input `s` seconds after the step's start.
    #[inline]
    pub fn at(&self, s: f64) -> f64 {
        let [d1, d2, d3] = self.derivatives;
        self.value + s * (d1 + s * (0.5 * d2 + s * d3 * (1.0 / 6.0)))
    }

    /// Its rate of change `s` seconds after the step's start.
    #[inline]
    pub fn rate_at(&self, s: f64) -> f64 {
        let [d1, d2, d3] = self.derivatives;
        d1 + s * (d2 + 0.5 * s * d3)
    }

    /// Its smallest and largest value over `0 <= s <= span`: at the ends or where its slope
    /// `d1 + d2 s + d3 s^2 / 2` vanishes.
    pub fn extremes(&self, span: f64) -> (f64, f64) {
        let [d1, d2, d3] = self.derivatives;
        let (a, b, c) = (d3 / 2.0, d2, d1);
        let mut at = [0.0, span, 0.0, 0.0];
        let disc = b * b - 4.0 * a * c;
        if a != 0.0 && disc >= 0.0 {
            // The roots without cancellation: q = -(b + sign(b) sqrt(disc)) / 2, roots q/a and
            // c/q (the textbook form loses the small root when a is tiny).
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            at[2] = q / a;
            if q != 0.0 {
                at[3] = c / q;
            }
        } else if a == 0.0 && b != 0.0 {
            at[2] = -c / b;
        }
        at.iter()
            .filter(|s| (0.0..=span).contains(*s))
            .map(|&s| self.at(s))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), u| {
                (lo.min(u), hi.max(u))
            })
    }
}

/// Sets each input of `inputs` to its polynomial `since_start` seconds after the step's start,
/// clamped to the input's declared range.
pub fn set_driven_inputs<M: Model>(model: &mut M, inputs: &[InputPolynomial], since_start: f64) {
    for p in inputs {
        model.set_real(p.vr, clamp_to_range::<M>(p.vr, p.at(since_start)));
    }
}

/// [`integrate_with`] with the caller's scratch (kept between calls, so that the fast path
/// allocates nothing). A [`Method::Rodas4`] or [`Method::Ros4`] model that the fast path cannot
/// take (too many states, no analytic Jacobian) runs [`Method::Esdirk34`] at `rtol` scaled by
/// ESDIRK34's [`Method::tolerance_factor`] over [`local_tolerance_factor`] (so `rtol` is taken
/// to be [`crate::fmi2::instance_tolerance`]'s), with the default error magnitudes (diffsol's
/// absolute tolerances are fixed per problem: `rtol * nominal`).
pub fn integrate_in<M: Model>(
    method: Method,
    model: &mut M,
    interval: Interval,
    ws: &mut Workspace,
) -> Result<StepReport, String> {
    let mut report = StepReport::default();
    integrate_into(method, model, interval, ws, &mut report)?;
    Ok(report)
}

/// [`integrate_in`] with the report written into `report` on success (on failure it is
/// unspecified: the fast path leaves the counts of the failed attempt, diffsol the report as it
/// was). The FMU's `fmi2DoStep` reads it in place, where a report handed back through the
/// callers' frames, 16 bytes at a time from its 8-byte fields, held up the read after the
/// return (the PID's step, `perf annotate`; docs/benchmark-history.md, "After ec6fb9c").
pub fn integrate_into<M: Model>(
    method: Method,
    model: &mut M,
    interval: Interval,
    ws: &mut Workspace,
    report: &mut StepReport,
) -> Result<(), String> {
    let Interval { t0, t1, rtol, .. } = interval;
    if M::N_STATES == 0 || t1 <= t0 {
        if t1 > t0 {
            set_driven_inputs(model, interval.inputs, t1 - t0);
        }
        *report = StepReport::default();
        return Ok(());
    }
    if matches!(method, Method::Rodas4 | Method::Ros4) {
        if let Some(result) = super::rosenbrock::integrate(method, model, &interval, ws, report) {
            return result;
        }
        let fallback = Method::Esdirk34;
        let rtol = rtol * fallback.tolerance_factor() / local_tolerance_factor::<M>(method);
        *report = integrate_diffsol(fallback, model, &Interval { rtol, ..interval })?;
        return Ok(());
    }
    *report = integrate_diffsol(method, model, &interval)?;
    Ok(())
}

/// The scratch of [`integrate_in`].
pub use super::rosenbrock::Workspace;

fn integrate_diffsol<M: Model>(
    method: Method,
    model: &mut M,
    interval: &Interval,
) -> Result<StepReport, String> {
    let Interval {
        t0,
        t1,
        rtol,
        first_step,
        inputs,
    } = *interval;
    let drive = |m: &mut M, t: f64| set_driven_inputs(m, inputs, t - t0);
    let n = M::N_STATES;
    drive(model, t0);
    let mut x0 = vec![0.0; n];
    model.get_states(&mut x0);
    let atol: Vec<f64> = M::STATE_VRS
        .iter()
        .map(|&vr| rtol * M::VARIABLES[vr as usize].nominal_or_one())
        .collect();

    let (rows, cols) = jacobian_shape::<M>();
    let mut probe = Jacobian::zeros(rows, cols);
    let analytic = model.state_jacobian(t0, &mut probe);
    // Scratch shared by the closures: a model copy to evaluate at trial states and the Jacobian
    // with the (t, x) it was evaluated at (diffsol asks for J*v once per column, so one
    // evaluation serves them all; the probe above already holds it at (t0, x0)).
    let work = RefCell::new((model.clone(), probe, (t0, x0.clone())));
    let jacobian_evals = Cell::new(usize::from(analytic));
    let rhs = |t: f64, x: &[f64], y: &mut [f64]| {
        let mut w = work.borrow_mut();
        drive(&mut w.0, t);
        w.0.set_states(x);
        w.0.derivatives(t, y);
    };
    let jac_v = |t: f64, x: &[f64], v: &[f64], y: &mut [f64]| {
        let mut guard = work.borrow_mut();
        let (m, jac, at) = &mut *guard;
        if at.0 != t || at.1 != x {
            drive(m, t);
            m.set_states(x);
            m.state_jacobian(t, jac);
            at.0 = t;
            at.1.copy_from_slice(x);
            jacobian_evals.set(jacobian_evals.get() + 1);
        }
        jac.state_block_times(v, y);
    };
    let problem = OdeProblem {
        x0: &x0,
        atol: &atol,
        rtol,
        t0,
        t1,
        first_step,
        rhs: &rhs,
        jac_v: if analytic { Some(&jac_v) } else { None },
    };
    let (_, y, mut report) = solve(method, &problem, &mut |_, _, _| Ok(None))?;
    model.set_states(&y);
    drive(model, t1);
    if analytic {
        report.jacobian_evals = jacobian_evals.get();
    }
    Ok(report)
}

/// Derivatives `dx = f(t, x)` of an ODE.
pub type Rhs<'a> = &'a dyn Fn(f64, &[f64], &mut [f64]);
/// Jacobian-vector product `out = (df/dx)(t, x) * v`.
pub type JacobianTimesVector<'a> = &'a dyn Fn(f64, &[f64], &[f64], &mut [f64]);
/// Interpolation of the last internal step: writes the states at a time inside it.
pub type Interpolant<'a> = &'a dyn Fn(f64, &mut [f64]) -> Result<(), String>;
/// Called after every accepted internal step from `t_prev` to `t` with the step's interpolant;
/// returns `Some(t_stop)` (`t_prev < t_stop <= t`) to end the integration there (an event),
/// or an error to abort it.
pub type StepMonitor<'a> = dyn FnMut(f64, f64, Interpolant) -> Result<Option<f64>, String> + 'a;

/// An initial value problem over one interval, given by closures (for systems whose size is
/// known only at run time, such as an imported Model Exchange FMU).
pub struct OdeProblem<'a> {
    /// States at `t0`.
    pub x0: &'a [f64],
    /// Absolute tolerance per state.
    pub atol: &'a [f64],
    /// Relative tolerance.
    pub rtol: f64,
    /// Start time \[s\].
    pub t0: f64,
    /// End time \[s\].
    pub t1: f64,
    /// Suggested first internal step \[s\] (0: 1 % of the interval).
    pub first_step: f64,
    /// Derivatives.
    pub rhs: Rhs<'a>,
    /// Jacobian-vector product; `None`: a directional finite difference of `rhs`.
    pub jac_v: Option<JacobianTimesVector<'a>>,
}

/// Integrates `problem` from `t0` towards `t1` with `method`, calling `monitor` after every
/// accepted internal step. Returns the time reached (`t1`, or where the monitor stopped), the
/// states there and the statistics.
pub fn solve(
    method: Method,
    problem: &OdeProblem,
    monitor: &mut StepMonitor,
) -> Result<(f64, Vec<f64>, StepReport), String> {
    let n = problem.x0.len();
    let (t0, t1) = (problem.t0, problem.t1);
    if n == 0 || t1 <= t0 {
        return Ok((t1.max(t0), problem.x0.to_vec(), StepReport::default()));
    }
    let h = t1 - t0;
    let h0 = if problem.first_step > 0.0 {
        problem.first_step.min(h)
    } else {
        (h * 1e-2).max(1e-12)
    };
    let f0 = RefCell::new(vec![0.0; n]);
    let f_evals = Cell::new(0usize);
    let rhs = |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| {
        f_evals.set(f_evals.get() + 1);
        (problem.rhs)(t, x, y)
    };
    let jac_v = |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| {
        if let Some(jv) = problem.jac_v {
            return jv(t, x, v, y);
        }
        let vnorm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        if vnorm == 0.0 {
            y.fill(0.0);
            return;
        }
        let xnorm = x.iter().map(|a| a * a).sum::<f64>().sqrt();
        let eps = f64::EPSILON.sqrt() * (1.0 + xnorm) / vnorm;
        let mut f0 = f0.borrow_mut();
        (problem.rhs)(t, x, &mut f0);
        let xp: Vec<f64> = x.iter().zip(v).map(|(a, b)| a + eps * b).collect();
        (problem.rhs)(t, &xp, y);
        f_evals.set(f_evals.get() + 2);
        for (yi, fi) in y.iter_mut().zip(f0.iter()) {
            *yi = (*yi - fi) / eps;
        }
    };
    let x_init = problem.x0.to_vec();
    let ode = OdeBuilder::<NalgebraMat<f64>>::new()
        .t0(t0)
        .h0(h0)
        .rtol(problem.rtol)
        .atol(problem.atol.to_vec())
        .rhs_implicit(rhs, jac_v)
        .init(move |_p, _t, y| y.copy_from_slice(&x_init), n)
        .build()
        .map_err(|e| format!("cannot set up the integrator: {e}"))?;
    let start =
        |e: diffsol::error::DiffsolError| format!("cannot start the integrator at t = {t0}: {e}");
    let result = match method {
        // `solve` has no Jacobian matrix to give the fast path's schemes: closures of run-time
        // size take ESDIRK34.
        Method::Esdirk34 | Method::Rodas4 | Method::Ros4 => run(
            ode.esdirk34::<NalgebraLU<f64>>().map_err(start)?,
            t0,
            t1,
            h0,
            monitor,
        ),
        Method::TrBdf2 => run(
            ode.tr_bdf2::<NalgebraLU<f64>>().map_err(start)?,
            t0,
            t1,
            h0,
            monitor,
        ),
        Method::Bdf => run(
            ode.bdf::<NalgebraLU<f64>>().map_err(start)?,
            t0,
            t1,
            h0,
            monitor,
        ),
    };
    result.map(|(t, y, mut report)| {
        report.f_evals = f_evals.get();
        (t, y, report)
    })
}

fn run<'a, Eqn, S>(
    mut solver: S,
    t0: f64,
    t1: f64,
    h0: f64,
    monitor: &mut StepMonitor,
) -> Result<(f64, Vec<f64>, StepReport), String>
where
    Eqn: OdeEquations<T = f64, V = NalgebraVec<f64>> + 'a,
    S: OdeSolverMethod<'a, Eqn>,
{
    *solver.config_mut().as_base_mut().maximum_number_timesteps = MAX_INTERNAL_STEPS;
    solver
        .set_stop_time(t1)
        .map_err(|e| format!("cannot set the stop time {t1}: {e}"))?;
    let mut last_t = t0;
    let mut last_step = h0;
    let mut stopped_at = None;
    loop {
        let reason = solver
            .step()
            .map_err(|e| format!("the integrator failed between t = {last_t} and t = {t1}: {e}"))?;
        let t = solver.state().t;
        let interpolate = |at: f64, y: &mut [f64]| -> Result<(), String> {
            let v = solver
                .interpolate(at)
                .map_err(|e| format!("cannot interpolate at t = {at}: {e}"))?;
            y.copy_from_slice(&v.clone_as_vec());
            Ok(())
        };
        if let Some(stop) = monitor(last_t, t, &interpolate)? {
            stopped_at = Some(stop);
            last_step = stop - last_t;
            break;
        }
        if matches!(reason, OdeSolverStopReason::TstopReached) {
            break;
        }
        last_step = t - last_t;
        last_t = t;
    }
    let (t_end, y) = match stopped_at {
        Some(ts) if ts < solver.state().t => {
            let v = solver
                .interpolate(ts)
                .map_err(|e| format!("cannot interpolate at t = {ts}: {e}"))?;
            (ts, v.clone_as_vec())
        }
        _ => (solver.state().t.min(t1), solver.state().y.clone_as_vec()),
    };
    if y.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "the states became non-finite at t = {t_end}: {y:?}"
        ));
    }
    let stats = solver.get_statistics();
    let report = StepReport {
        steps: stats.number_of_steps,
        rejected: stats.number_of_error_test_failures + stats.number_of_nonlinear_solver_fails,
        last_step,
        f_evals: 0,
        jacobian_evals: 0,
        lu_factorizations: stats.number_of_linear_solver_setups,
    };
    Ok((t_end, y, report))
}

/// Rows and columns of a model's [`Jacobian`].
pub fn jacobian_shape<M: Model>() -> (usize, usize) {
    (
        M::N_STATES + super::real_outputs::<M>().len(),
        M::N_STATES + super::real_inputs::<M>().len(),
    )
}
