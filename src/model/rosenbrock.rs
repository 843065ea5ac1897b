//! The fast path of co-simulation stepping for small models with an analytic Jacobian: two
//! L-stable Rosenbrock methods of order 4 with embedded order-3 error estimates, on
//! stack-allocated nalgebra vectors and matrices sized by the model's state count.
//!
//! Both are from E. Hairer and G. Wanner, "Solving Ordinary Differential Equations II", 2nd ed.,
//! Springer 1996, in the transformed variables of their section IV.7: with `W = I/(h gamma) - J`,
//! stage `i` solves
//!
//! ```text
//! W k_i = f(t + alpha_i h, x + sum_j a_ij k_j) + sum_j (c_ij / h) k_j + h d_i df/dt
//! ```
//!
//! - RODAS4 (section VI.4, the construction of RODAS, and their code `rodas.f`), stiffly
//!   accurate:
//!   `x_new = x + sum_j a_6j k_j + k_6` with the error estimate `k_6`. One accepted step costs 6
//!   derivative evaluations (the first together with the Jacobian,
//!   [`super::Model::derivatives_and_state_jacobian`]) and one LU factorization; a rejected one
//!   5 evaluations and one LU (the derivatives and Jacobian at the step's start are kept).
//! - ROS4 with the L-stable coefficient set of Table 7.2 in section IV.7 (`gamma = 0.57282`;
//!   an L-stable embedded method too): 4 stages, the fourth evaluated where the third is, so a
//!   step costs 3 evaluations (a rejected one 2) and one LU; `x_new = x + sum_j m_j k_j`, error
//!   estimate `sum_j e_j k_j`. Not stiffly accurate: its error estimate is the less faithful of
//!   the two on the cylinder and the motor (global errors up to 97 x its local tolerance at
//!   0.01 x the user's, 55 x at 0.005, `tests/global_error.rs`), so it runs at a tighter local
//!   tolerance
//!   ([`super::solver::Method::tolerance_factor`]) and pays for its cheaper steps only where the
//!   communication step, not the accuracy, sets the step size (the PID).
//!
//! The step size follows the standard proposal `0.9 h / err^(1/4)` after an interval's first
//! accepted step and for the retry after a step rejected by its error (after a singular matrix or
//! non-finite stages the retry is 0.2 h). After the second and later accepted steps it follows
//! Gustafsson's predictive controller (K. Gustafsson, "Control-theoretic techniques for stepsize
//! selection in implicit Runge-Kutta methods", ACM TOMS 20, 1994; Hairer and Wanner section
//! IV.8), which extrapolates the error's trend over the last two accepted steps; `err^(1/4)` is
//! taken as two square roots, and not at all where the standard proposal's clamp is certain to
//! bind (`standard_proposal`). Hairer's codes take the smaller of the two proposals; here the
//! predictive one is taken alone, so the steps grow as fast as the transient that held inputs
//! start at every communication point dies out, except when the earlier of the two accepted
//! errors it extrapolates from was below the floor of 1e-2 (the floored error would overstate the
//! fall: the smaller of the two then). On the bench's held-input cylinder: 5.24 -> 4.75
//! internal steps per 1 ms step (rejections 0.10 both ways), the motor and the inputs with
//! slopes within 1 %; every global error of `tests/global_error.rs` as it then was (half the
//! cylinder's period, a quarter of the motor's) within 0.75 x the tolerance (0.64 x with the
//! smaller always). Errors are measured in the RMS norm of the estimate over
//! `rtol * magnitude_i`, the magnitude from [`super::Model::error_magnitude`]: by default
//! `nominal_i + max(|x_i|, |x_new_i|)`, the rule of the diffsol path.
//!
//! Inputs that follow polynomials (`fmi2SetRealInputDerivatives`) make the derivatives depend on
//! time: the stages see the inputs at their own times, and `df/dt = df/du du/dt` comes from the
//! model's input columns of the Jacobian (zero where an input is clamped to its range).
//!
//! The stages' linear systems are solved by substitution through the LU factors of the iteration
//! matrix; for 3 and 4 states by the explicit inverse computed from those factors
//! (`INVERSE_STATES`).
//!
//! The model is evaluated in place (no copy, nothing on the heap); on failure its states and
//! inputs are put back. Models whose derivatives depend on time explicitly (not through inputs)
//! have no exact `df/dt` here and use the diffsol path (see [`super::Model::jacobian`]).

use nalgebra::SMatrix;

use super::solver::{
    set_driven_inputs, InputPolynomial, Interval, Method, StepReport, MAX_INTERNAL_STEPS,
};
use super::{clamp_to, Jacobian, Model};

/// Largest state count the fast path takes (larger models use diffsol).
pub const MAX_STATES: usize = 12;

/// Derivative evaluations per accepted internal step of RODAS4 (its stages).
pub const STAGES: usize = 6;

/// Diagonal `gamma` of RODAS4.
const GAMMA: f64 = 0.25;
/// Stage times `alpha_i` (stages 2 to 4; stages 5 and 6 are at `t + h`).
const C2: f64 = 0.386;
const C3: f64 = 0.21;
const C4: f64 = 0.63;
/// Row sums `d_i = sum_j gamma_ij` (stages 1 to 4; zero for stages 5 and 6).
const D1: f64 = 0.25;
const D2: f64 = -0.1043;
const D3: f64 = 0.1035;
const D4: f64 = -0.362_000_000_000_002_3e-1;
/// Stage arguments `a_ij` in the transformed variables.
const A21: f64 = 1.544;
const A31: f64 = 0.946_678_528_081_582_6;
const A32: f64 = 0.255_701_169_898_328_4;
const A41: f64 = 0.331_482_518_706_852_1e1;
const A42: f64 = 0.289_612_401_597_220_1e1;
const A43: f64 = 0.998_641_913_997_781_7;
const A51: f64 = 0.122_122_450_922_664_1e1;
const A52: f64 = 0.601_913_448_128_862_9e1;
const A53: f64 = 0.125_370_833_293_208_7e2;
const A54: f64 = -0.687_886_036_105_895;
/// Stage couplings `c_ij` in the transformed variables.
const C21: f64 = -5.6688;
const C31: f64 = -0.243_009_335_683_387_5e1;
const C32: f64 = -0.206_359_915_709_191_5;
const C41: f64 = -0.107_352_905_815_137_5;
const C42: f64 = -0.959_456_225_102_335_5e1;
const C43: f64 = -0.204_702_861_480_961_6e2;
const C51: f64 = 0.749_644_331_396_764_7e1;
const C52: f64 = -0.102_468_043_146_435_2e2;
const C53: f64 = -0.339_999_035_281_990_5e2;
const C54: f64 = 0.117_089_089_320_616e2;
const C61: f64 = 0.808_324_679_592_152_2e1;
const C62: f64 = -0.798_113_298_806_489_3e1;
const C63: f64 = -0.315_215_943_287_437_1e2;
const C64: f64 = 0.163_193_054_312_313_6e2;
const C65: f64 = -0.605_881_823_883_405_4e1;

// ROS4, the L-stable coefficient set of Hairer and Wanner (Table 7.2, "L-stable"), in the same
// transformed variables: the fourth stage is evaluated where the third is (a_4j = a_3j), so a
// step costs three derivative evaluations.
const R_GAMMA: f64 = 0.572_82;
const R_C2: f64 = 1.145_64;
const R_C3: f64 = 0.655_216_863_815_59;
const R_D1: f64 = 0.572_82;
const R_D2: f64 = -0.176_919_389_131_923_3e1;
const R_D3: f64 = 0.759_263_343_792_048_2;
const R_D4: f64 = -0.104_902_108_710_045;
const R_A21: f64 = 2.0;
const R_A31: f64 = 0.186_794_363_780_392_2e1;
const R_A32: f64 = 0.234_444_971_139_915_6;
const R_C21: f64 = -0.713_761_503_641_231e1;
const R_C31: f64 = 0.258_070_808_795_145_7e1;
const R_C32: f64 = 0.651_595_007_644_797_5;
const R_C41: f64 = -0.213_714_899_438_253_4e1;
const R_C42: f64 = -0.321_466_969_123_762_6;
const R_C43: f64 = -0.694_974_250_178_177_9;
const R_M1: f64 = 0.225_557_007_341_873_5e1;
const R_M2: f64 = 0.287_049_326_218_679_2;
const R_M3: f64 = 0.435_317_943_184_018;
const R_M4: f64 = 0.109_350_225_240_916_3e1;
const R_E1: f64 = -0.281_543_193_214_115_5;
const R_E2: f64 = -0.727_619_912_493_892e-1;
const R_E3: f64 = -0.108_219_620_149_531_1;
const R_E4: f64 = -0.109_350_225_240_916_3e1;

/// Step-size controller: safety factor and the bounds of `h_new / h`.
const SAFETY: f64 = 0.9;
const MAX_GROWTH: f64 = 6.0;
const MAX_SHRINK: f64 = 0.2;
/// A step `h` with `t + LAST_STEP_STRETCH h >= t1`, one that would leave at most a fifth of
/// itself before the interval's end, is stretched to the end (and a longer one cut to it), so
/// that no sliver step follows; its error is checked as any step's. Not right after a rejection:
/// a stretched step rejected with an error up to (1.2 x 0.9)^4 = 1.36 (the safety factor 0.9)
/// would be proposed again within the stretch, retried as the same step and rejected the same
/// way until the rejections in a row run out (and a retry is shorter than the time left anyway,
/// err > 1 giving h_new < 0.9 h). MATLAB's ode45 stretches by up to 1.1 with the same exception;
/// Hairer's RODAS cuts only within 1.0001. Chosen with the smaller of the two step proposals
/// (see the module's doc): 1.2 measured best over the bench's motions (`step_probe`:
/// PneumaticMotor 13 % and the held-input cylinder 2 % fewer instructions than with 1.0001, the
/// PID unchanged; 1.1 and 1.3 between), global errors within 0.64 x the tolerance (0.54 x with
/// 1.0001). Measured again with the predictive proposal: 1.1 / 1.2 / 1.3 give 19 165 / 18 987 /
/// 18 881 instructions per 1 ms step on the held-input cylinder, 12 109 / 12 152 / 12 361 with
/// slopes and 68 458 / 68 568 / 68 851 on the motor: 1.1 best with slopes and on the motor, 1.3
/// on the held-input cylinder, 1.2 in the sum (by 0.03 %), so it stays.
const LAST_STEP_STRETCH: f64 = 1.2;
/// Floor of the last accepted error in the predictive controller (Hairer's codes): without it
/// an error rising from near zero would shrink the next step for a rise that is only relative.
/// When the previous accepted error was below it, the predictive proposal is not taken alone
/// but only where it is the smaller one (the floored error would overstate the error's fall).
const ERROR_FLOOR: f64 = 1e-2;
/// Rejections in a row (error test, singular iteration matrix or non-finite stages) after which
/// the step fails.
const MAX_REJECTIONS_IN_A_ROW: usize = 50;

/// Scratch of the fast path, kept by the caller between calls so that no call allocates: the
/// model's Jacobian and the value references of its Real inputs (the Jacobian's input columns).
#[derive(Clone, Debug)]
pub struct Workspace {
    jacobian: Jacobian,
    inputs: Vec<u32>,
    /// Whether the model has an analytic Jacobian (asked once, at the first call).
    analytic: Option<bool>,
    /// The driven inputs of the current call (kept so that its capacity is reused).
    driven: Vec<Driven>,
}

/// A driven input as the stages set it.
#[derive(Clone, Copy, Debug)]
struct Driven {
    /// Its polynomial over the interval.
    input: InputPolynomial,
    /// Its column in the Jacobian, if it is one of the model's Real inputs.
    column: Option<usize>,
    /// Its declared range `(min, max)`; `None` for an input without bounds (nothing to clamp).
    range: Option<(f64, f64)>,
}

impl Driven {
    /// The input `s` seconds after the interval's start, clamped to its range as the FMU clamps
    /// a value set from outside, and whether it was inside.
    #[inline]
    fn at(&self, s: f64) -> (f64, bool) {
        let u = self.input.at(s);
        match self.range {
            None => (u, true),
            Some(bounds) => {
                let clamped = clamp_to(u, bounds);
                (clamped, clamped == u)
            }
        }
    }
}

impl Workspace {
    /// Scratch sized for model `M`.
    pub fn new<M: Model>() -> Self {
        let (rows, cols) = super::solver::jacobian_shape::<M>();
        Self {
            jacobian: Jacobian::zeros(rows, cols),
            inputs: super::real_inputs::<M>(),
            analytic: None,
            driven: Vec::new(),
        }
    }
}

/// Integrates the model over `interval` with `method`, [`Method::Rodas4`] or [`Method::Ros4`]
/// (the interval's `first_step` 0: 1 % of the interval; its `inputs` clamped to their ranges at
/// every stage), writing what it did into `report`, whose `last_step` is the step the controller
/// proposed after the interval's first internal step (the next interval's first step takes a
/// like kick of its new inputs).
///
/// Returns `None`, with the model and `report` untouched, when the fast path does not apply: a
/// diffsol `method`, more than [`MAX_STATES`] states, or no analytic Jacobian. On error the states
/// are put back, each driven input is set to its polynomial's start value and `report` holds the
/// counts of the failed attempt.
pub fn integrate<M: Model>(
    method: Method,
    model: &mut M,
    interval: &Interval,
    ws: &mut Workspace,
    report: &mut StepReport,
) -> Option<Result<(), String>> {
    macro_rules! sized {
        ($($n:literal),*) => {
            match M::N_STATES {
                $($n => run::<M, $n>(method, model, interval, ws, report),)*
                _ => None,
            }
        };
    }
    sized!(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12)
}

type Vector<const N: usize> = SMatrix<f64, N, 1>;

/// The model seen as `dx/dt = f(t, x)`, with the driven inputs set at every evaluation.
struct System<'a, M: Model> {
    model: &'a mut M,
    t0: f64,
    driven: &'a [Driven],
    f_evals: usize,
}

impl<M: Model> System<'_, M> {
    /// Puts the state `x` and the inputs at time `t` into the model.
    #[inline]
    fn set<const N: usize>(&mut self, t: f64, x: &Vector<N>) {
        for d in self.driven {
            self.model.set_real(d.input.vr, d.at(t - self.t0).0);
        }
        self.model.set_states(x.as_slice());
    }

    fn derivatives<const N: usize>(&mut self, t: f64, x: &Vector<N>) -> Vector<N> {
        self.set(t, x);
        let mut dx = Vector::<N>::zeros();
        self.model.derivatives(t, dx.as_mut_slice());
        self.f_evals += 1;
        dx
    }

    /// The derivatives at `(t, x)`, with the state rows of the Jacobian written into `jac`.
    fn derivatives_and_jacobian<const N: usize>(
        &mut self,
        t: f64,
        x: &Vector<N>,
        jac: &mut Jacobian,
    ) -> Vector<N> {
        self.set(t, x);
        let mut dx = Vector::<N>::zeros();
        let analytic = self
            .model
            .derivatives_and_state_jacobian(t, dx.as_mut_slice(), jac);
        // The fast path runs only for models whose `state_jacobian` said yes at the first call,
        // and the answer may not change (`Model::jacobian`).
        debug_assert!(analytic, "derivatives_and_state_jacobian gave no Jacobian");
        self.f_evals += 1;
        dx
    }
}

fn run<M: Model, const N: usize>(
    method: Method,
    model: &mut M,
    interval: &Interval,
    ws: &mut Workspace,
    report: &mut StepReport,
) -> Option<Result<(), String>> {
    let Interval {
        t0,
        t1,
        rtol,
        first_step,
        inputs,
    } = *interval;
    debug_assert_eq!(N, M::N_STATES);
    let ros4 = match method {
        Method::Rodas4 => false,
        Method::Ros4 => true,
        Method::Esdirk34 | Method::TrBdf2 | Method::Bdf => return None,
    };
    if ws.analytic.is_none() {
        ws.analytic = Some(model.state_jacobian(t0, &mut ws.jacobian));
    }
    if ws.analytic != Some(true) {
        return None;
    }
    let mut driven = std::mem::take(&mut ws.driven);
    driven.clear();
    for p in inputs {
        driven.push(Driven {
            input: *p,
            column: ws.inputs.iter().position(|&vr| vr == p.vr).map(|c| N + c),
            range: M::VARIABLES[p.vr as usize].bounds(),
        });
    }
    let nominal =
        Vector::<N>::from_fn(|i, _| M::VARIABLES[M::STATE_VRS[i] as usize].nominal_or_one());
    let mut x = Vector::<N>::zeros();
    model.get_states(x.as_mut_slice());
    let x_start = x;
    let mut sys = System {
        model,
        t0,
        driven: &driven,
        f_evals: 0,
    };
    *report = StepReport::default();
    let result = if ros4 {
        steps::<M, N, true>(&mut sys, &mut x, t1, rtol, &nominal, first_step, ws, report)
    } else {
        steps::<M, N, false>(&mut sys, &mut x, t1, rtol, &nominal, first_step, ws, report)
    };
    let (model, f_evals) = (sys.model, sys.f_evals);
    report.f_evals = f_evals;
    let outcome = match result {
        Ok(()) => {
            model.set_states(x.as_slice());
            set_driven_inputs(model, inputs, t1 - t0);
            Ok(())
        }
        Err(reason) => {
            model.set_states(x_start.as_slice());
            for p in inputs {
                model.set_real(p.vr, p.value);
            }
            Err(reason)
        }
    };
    ws.driven = driven;
    Some(outcome)
}

/// The step loop from `sys.t0` to `t1` with ROS4 (`ROS4`) or RODAS4; `x` holds the states
/// reached.
#[allow(clippy::too_many_arguments)]
fn steps<M: Model, const N: usize, const ROS4: bool>(
    sys: &mut System<M>,
    x: &mut Vector<N>,
    t1: f64,
    rtol: f64,
    nominal: &Vector<N>,
    first_step: f64,
    ws: &mut Workspace,
    report: &mut StepReport,
) -> Result<(), String> {
    let t0 = sys.t0;
    let span = t1 - t0;
    let mut t = t0;
    let mut h = if first_step > 0.0 && first_step.is_finite() {
        first_step
    } else {
        1e-2 * span
    };
    // State of the controller: whether the last attempt was rejected, the last accepted step and
    // its error (for the predictive controller, floored at ERROR_FLOOR, and whether it was below
    // the floor), rejections in a row.
    let (mut rejected_last, mut h_accepted, mut err_accepted) = (false, 0.0, 0.0);
    let mut err_accepted_floored = false;
    let mut in_a_row = 0;
    // Whether the last attempt failed on a singular matrix or non-finite stages.
    let mut not_finite = false;
    let mut start: Option<(Vector<N>, SMatrix<f64, N, N>, Vector<N>)> = None;
    loop {
        if report.steps + report.rejected >= MAX_INTERNAL_STEPS {
            return Err(format!(
                "the integrator failed between t = {t0} and t = {t1}: more than \
                 {MAX_INTERNAL_STEPS} internal steps were needed"
            ));
        }
        // Derivatives, Jacobian and df/dt at the step's start (kept through rejections).
        let (f0, jac, dfdt) = match start {
            Some(s) => s,
            None => {
                let f0 = sys.derivatives_and_jacobian(t, x, &mut ws.jacobian);
                report.jacobian_evals += 1;
                // Row-major, `cols` wide: the state block is the first N columns of the first
                // N rows.
                let (entries, cols) = (&ws.jacobian.data[..N * ws.jacobian.cols], ws.jacobian.cols);
                let jac = SMatrix::<f64, N, N>::from_fn(|r, c| entries[r * cols + c]);
                let mut dfdt = Vector::<N>::zeros();
                for d in sys.driven {
                    if let (Some(col), (_, true)) = (d.column, d.at(t - t0)) {
                        let rate = d.input.rate_at(t - t0);
                        for r in 0..N {
                            dfdt[r] += entries[r * cols + col] * rate;
                        }
                    }
                }
                *start.insert((f0, jac, dfdt))
            }
        };
        if h <= 4.0 * f64::EPSILON * t.abs().max(span) {
            let why = if not_finite {
                "the derivatives are not finite just after it"
            } else {
                "the derivatives change too fast"
            };
            return Err(format!(
                "the integrator failed at t = {t}: the step size fell to {h:e} s, below the \
                 resolution of time there ({why})"
            ));
        }
        let last = !rejected_last && t + LAST_STEP_STRETCH * h >= t1;
        if last {
            h = t1 - t;
        }
        let attempt = if ROS4 {
            attempt_ros4(sys, t, x, h, &f0, &jac, &dfdt, rtol, nominal)
        } else {
            attempt(sys, t, x, h, &f0, &jac, &dfdt, rtol, nominal)
        };
        report.lu_factorizations += 1;
        not_finite = attempt.is_none();
        let Some((x_new, err)) = attempt else {
            // Singular iteration matrix or non-finite stages: retry with a much smaller step.
            report.rejected += 1;
            in_a_row += 1;
            if in_a_row > MAX_REJECTIONS_IN_A_ROW {
                return Err(format!(
                    "the integrator failed at t = {t}: the stages stayed singular or non-finite \
                     down to a step of {h:e} s (the derivatives are not finite near the states \
                     reached)"
                ));
            }
            rejected_last = true;
            h *= MAX_SHRINK;
            continue;
        };
        let mut h_new = standard_proposal(h, err);
        if err <= 1.0 {
            if report.steps > 0 {
                // Gustafsson's predictive controller: the error's trend over the last two
                // accepted steps, which lets the steps grow as fast as a decaying transient
                // allows (the standard proposal above assumes the error's factor constant).
                // When the previous accepted error was below ERROR_FLOOR the trend is not known
                // (the floored error would overstate the fall), so the smaller of the two.
                let predictive = proposal(
                    h,
                    (h_accepted / h) * (err * err / err_accepted).sqrt().sqrt() / SAFETY,
                );
                h_new = if err_accepted_floored {
                    h_new.min(predictive)
                } else {
                    predictive
                };
            }
            if rejected_last {
                h_new = h_new.min(h);
            }
            if report.steps == 0 {
                // The first step takes the kick of the inputs set at the communication point;
                // the next interval's first step will take a like one, so its size follows this
                // step's error rather than the smooth steps' after it.
                report.last_step = h_new;
            }
            h_accepted = h;
            err_accepted = err.max(ERROR_FLOOR);
            err_accepted_floored = err < ERROR_FLOOR;
            rejected_last = false;
            in_a_row = 0;
            report.steps += 1;
            *x = x_new;
            start = None;
            if last {
                return Ok(());
            }
            t += h;
            h = h_new;
        } else {
            report.rejected += 1;
            in_a_row += 1;
            if in_a_row > MAX_REJECTIONS_IN_A_ROW {
                return Err(format!(
                    "the integrator failed at t = {t}: the step size kept being rejected down to \
                     {h:e} s (the derivatives change too fast)"
                ));
            }
            rejected_last = true;
            h = h_new;
        }
    }
}

/// Errors below which the standard proposal's factor `err^(1/4) / SAFETY` is certain to be
/// clamped to `1 / MAX_GROWTH`, and above which to `1 / MAX_SHRINK` (1 % inside the exact bounds
/// `(SAFETY / MAX_GROWTH)^4` and `(SAFETY / MAX_SHRINK)^4`, far more than the roots' rounding).
const GROWTH_CLAMPED_BELOW: f64 = 0.99 * fourth_power(SAFETY / MAX_GROWTH);
/// See [`GROWTH_CLAMPED_BELOW`].
const SHRINK_CLAMPED_ABOVE: f64 = 1.01 * fourth_power(SAFETY / MAX_SHRINK);

/// `x^4`, in a constant.
const fn fourth_power(x: f64) -> f64 {
    x * x * x * x
}

/// The standard step-size proposal after a step of size `h` with error `err`:
/// `h / clamp(err^(1/4) / SAFETY, 1 / MAX_GROWTH, 1 / MAX_SHRINK)`. Where the clamp is certain to
/// bind, it is taken without the root: the same value without two square roots and a division
/// in series at the end of the step. That is most steps of a model whose steps the communication
/// step sets rather than the accuracy, such as the PID, whose errors are tiny (README,
/// Benchmarks).
#[inline(always)]
fn standard_proposal(h: f64, err: f64) -> f64 {
    if err < GROWTH_CLAMPED_BELOW {
        h / (1.0 / MAX_GROWTH)
    } else if err > SHRINK_CLAMPED_ABOVE {
        h / (1.0 / MAX_SHRINK)
    } else {
        proposal(h, err.sqrt().sqrt() / SAFETY)
    }
}

/// The step `h / factor` proposed after a step of size `h`, `factor` clamped to
/// `[1 / MAX_GROWTH, 1 / MAX_SHRINK]`.
#[inline(always)]
fn proposal(h: f64, factor: f64) -> f64 {
    h / factor.clamp(1.0 / MAX_GROWTH, 1.0 / MAX_SHRINK)
}

/// One RODAS4 step of size `h` from `(t, x)`: the new states and the error's norm, or `None`
/// when the iteration matrix is singular or a stage is not finite (which carries into the new
/// states and the error).
#[allow(clippy::too_many_arguments)]
#[inline]
fn attempt<M: Model, const N: usize>(
    sys: &mut System<M>,
    t: f64,
    x: &Vector<N>,
    h: f64,
    f0: &Vector<N>,
    jac: &SMatrix<f64, N, N>,
    dfdt: &Vector<N>,
    rtol: f64,
    nominal: &Vector<N>,
) -> Option<(Vector<N>, f64)> {
    let stages = StageSolver::new(iteration_matrix_lu(jac, h, GAMMA)?);
    let solve = |b: Vector<N>| stages.solve(b);
    let inv_h = 1.0 / h;
    let k1 = solve(f0 + dfdt * (h * D1));
    let f = sys.derivatives(t + C2 * h, &(x + k1 * A21));
    let k2 = solve(f + k1 * (C21 * inv_h) + dfdt * (h * D2));
    let f = sys.derivatives(t + C3 * h, &(x + k1 * A31 + k2 * A32));
    let k3 = solve(f + (k1 * C31 + k2 * C32) * inv_h + dfdt * (h * D3));
    let f = sys.derivatives(t + C4 * h, &(x + k1 * A41 + k2 * A42 + k3 * A43));
    let k4 = solve(f + (k1 * C41 + k2 * C42 + k3 * C43) * inv_h + dfdt * (h * D4));
    let x5 = x + k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54;
    let f = sys.derivatives(t + h, &x5);
    let k5 = solve(f + (k1 * C51 + k2 * C52 + k3 * C53 + k4 * C54) * inv_h);
    let x6 = x5 + k5;
    let f = sys.derivatives(t + h, &x6);
    let k6 = solve(f + (k1 * C61 + k2 * C62 + k3 * C63 + k4 * C64 + k5 * C65) * inv_h);
    let x_new = x6 + k6;
    outcome(sys.model, x, &x_new, &k6, rtol, nominal)
}

/// One ROS4 step: as [`attempt`], the fourth stage's derivatives those of the third.
#[allow(clippy::too_many_arguments)]
#[inline]
fn attempt_ros4<M: Model, const N: usize>(
    sys: &mut System<M>,
    t: f64,
    x: &Vector<N>,
    h: f64,
    f0: &Vector<N>,
    jac: &SMatrix<f64, N, N>,
    dfdt: &Vector<N>,
    rtol: f64,
    nominal: &Vector<N>,
) -> Option<(Vector<N>, f64)> {
    let stages = StageSolver::new(iteration_matrix_lu(jac, h, R_GAMMA)?);
    let solve = |b: Vector<N>| stages.solve(b);
    let inv_h = 1.0 / h;
    let k1 = solve(f0 + dfdt * (h * R_D1));
    let f = sys.derivatives(t + R_C2 * h, &(x + k1 * R_A21));
    let k2 = solve(f + k1 * (R_C21 * inv_h) + dfdt * (h * R_D2));
    let f = sys.derivatives(t + R_C3 * h, &(x + k1 * R_A31 + k2 * R_A32));
    let k3 = solve(f + (k1 * R_C31 + k2 * R_C32) * inv_h + dfdt * (h * R_D3));
    let k4 = solve(f + (k1 * R_C41 + k2 * R_C42 + k3 * R_C43) * inv_h + dfdt * (h * R_D4));
    let x_new = x + k1 * R_M1 + k2 * R_M2 + k3 * R_M3 + k4 * R_M4;
    let error = k1 * R_E1 + k2 * R_E2 + k3 * R_E3 + k4 * R_E4;
    outcome(sys.model, x, &x_new, &error, rtol, nominal)
}

/// The LU factors of the iteration matrix `W = I/(h gamma) - J`, or `None` when it is singular.
#[inline(always)]
fn iteration_matrix_lu<const N: usize>(
    jac: &SMatrix<f64, N, N>,
    h: f64,
    gamma: f64,
) -> Option<SmallLu<N>> {
    let mut w = -*jac;
    let diagonal = 1.0 / (h * gamma);
    for i in 0..N {
        w[(i, i)] += diagonal;
    }
    SmallLu::new(&w)
}

/// The new states and the RMS norm of the error estimate `error` over
/// `rtol * magnitude_i` ([`Model::error_magnitude`]), or `None` when either is not finite.
#[inline(always)]
fn outcome<M: Model, const N: usize>(
    model: &M,
    x: &Vector<N>,
    x_new: &Vector<N>,
    error: &Vector<N>,
    rtol: f64,
    nominal: &Vector<N>,
) -> Option<(Vector<N>, f64)> {
    let mut sum = 0.0;
    for i in 0..N {
        let scale = rtol * model.error_magnitude(i, nominal[i], x[i], x_new[i]);
        sum += (error[i] / scale).powi(2);
    }
    let err = (sum / N as f64).sqrt();
    (err.is_finite() && x_new.iter().all(|v| v.is_finite())).then_some((*x_new, err))
}

/// State counts for which the stages are solved with the explicit inverse of the iteration
/// matrix (a matrix-vector product per stage) rather than by substitution through its LU factors:
/// substitution is a chain of about `2 N` dependent multiply-subtracts per stage, the product is
/// `N` independent dot products, and the inverse costs `N` substitutions once per LU. Measured
/// (`step_probe`, alternating rounds, docs/benchmark-history.md): 4 states (HydraulicCylinder)
/// 13 % faster held, 10 % with input slopes, for 4 % and 3 % more instructions; 2 states
/// (PidController) 2 % slower for 3.6 % fewer instructions; 10 states (PneumaticMotor) 18 %
/// slower (measured with the same inverse written into the steps, before this solver). 3 states,
/// untried, go with 4.
const INVERSE_STATES: std::ops::RangeInclusive<usize> = 3..=4;

/// Solves the stages of a step: by the explicit inverse of the iteration matrix for the state
/// counts of [`INVERSE_STATES`], by substitution through its LU factors for the others.
enum StageSolver<const N: usize> {
    Inverse(SMatrix<f64, N, N>),
    Lu(SmallLu<N>),
}

impl<const N: usize> StageSolver<N> {
    /// Inverts the factors for the state counts of [`INVERSE_STATES`], keeps them otherwise.
    #[inline(always)]
    fn new(lu: SmallLu<N>) -> Self {
        if INVERSE_STATES.contains(&N) {
            Self::Inverse(lu.inverse())
        } else {
            Self::Lu(lu)
        }
    }

    /// The solution `x` of `w x = b`.
    #[inline(always)]
    fn solve(&self, b: Vector<N>) -> Vector<N> {
        match self {
            Self::Inverse(inverse) => inverse * b,
            Self::Lu(lu) => lu.solve(b),
        }
    }
}

/// LU factors (partial pivoting) of a small matrix, with the pivots' reciprocals kept so that
/// the solves of a step (six for RODAS4, four for ROS4) have no division in their dependency
/// chains. Written out rather
/// than nalgebra's `LU` because that took about 800 instructions to factor and invert a 4 x 4
/// matrix (callgrind, the cylinder's bench motion), a fifth of the step; this is about 100.
struct SmallLu<const N: usize> {
    /// Row-major: L below the diagonal (unit diagonal implied), U on and above it.
    factors: [[f64; N]; N],
    /// Row `i` of the factors is row `rows[i]` of the matrix.
    rows: [usize; N],
    inverse_pivots: [f64; N],
}

impl<const N: usize> SmallLu<N> {
    /// The factors of `a`, or `None` when a pivot is zero or not finite (singular matrix).
    #[inline(always)]
    fn new(a: &SMatrix<f64, N, N>) -> Option<Self> {
        let mut factors: [[f64; N]; N] =
            std::array::from_fn(|r| std::array::from_fn(|c| a[(r, c)]));
        let mut rows: [usize; N] = std::array::from_fn(|i| i);
        let mut inverse_pivots = [0.0; N];
        for k in 0..N {
            let mut p = k;
            for i in k + 1..N {
                if factors[i][k].abs() > factors[p][k].abs() {
                    p = i;
                }
            }
            // A branch rather than a swap at a computed address: the rows' stores and the pivot's
            // load through memory stalled the pivot's division (store forwarding across rows),
            // and a model's pivoting repeats from step to step, so the branch is predicted.
            if p != k {
                factors.swap(k, p);
                rows.swap(k, p);
            }
            let pivot = factors[k][k];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            let inverse = 1.0 / pivot;
            inverse_pivots[k] = inverse;
            let (upper, lower) = factors.split_at_mut(k + 1);
            let pivot_row = &upper[k];
            for row in lower {
                let l = row[k] * inverse;
                row[k] = l;
                for (a, &b) in row[k + 1..].iter_mut().zip(&pivot_row[k + 1..]) {
                    *a -= l * b;
                }
            }
        }
        Some(Self {
            factors,
            rows,
            inverse_pivots,
        })
    }

    /// The inverse of the matrix, column by column from the solves of the unit vectors.
    // Inlined so that the solves see their unit vectors' zeros: 5 % fewer instructions per
    // cylinder step than without (391.2 M -> 372.3 M over the probe's 20 000 steps).
    #[inline(always)]
    fn inverse(&self) -> SMatrix<f64, N, N> {
        let mut inverse = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            let mut unit = Vector::<N>::zeros();
            unit[j] = 1.0;
            inverse.set_column(j, &self.solve(unit));
        }
        inverse
    }

    /// The solution `x` of `a x = b`.
    #[inline]
    fn solve(&self, b: Vector<N>) -> Vector<N> {
        let f = &self.factors;
        let mut y: [f64; N] = std::array::from_fn(|i| b[self.rows[i]]);
        for i in 1..N {
            for j in 0..i {
                y[i] -= f[i][j] * y[j];
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                y[i] -= f[i][j] * y[j];
            }
            y[i] *= self.inverse_pivots[i];
        }
        Vector::from(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A solve by substitution and by the inverse against nalgebra's LU on matrices that need
    /// pivoting, and singular ones refused.
    #[test]
    fn small_lu_and_its_inverse_solve_as_nalgebra_does() {
        // A zero leading entry (pivoting needed), rows of very different scale (the cylinder's
        // pressures against its spool), and a well-conditioned random-looking matrix.
        let cases = [
            SMatrix::<f64, 3, 3>::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0),
            SMatrix::<f64, 3, 3>::new(1e10, -3e9, 2e4, 1e-3, 2.0, -1.0, 0.5, 1e-4, 4e3),
            SMatrix::<f64, 3, 3>::new(0.3, -1.7, 2.2, 4.1, 0.9, -0.6, -2.5, 1.3, 0.8),
        ];
        let b = Vector::<3>::new(1.0, -2.0, 0.5);
        for a in cases {
            let lu = SmallLu::new(&a).expect("regular");
            let by_substitution = lu.solve(b);
            // The explicit inverse the 3- and 4-state models' stages use: the same solutions
            // (forward errors as the LU's; the residuals are small here because these matrices
            // are well conditioned, which an explicit inverse does not guarantee in general).
            let inverse = StageSolver::new(lu);
            assert!(matches!(inverse, StageSolver::Inverse(_)));
            let theirs = a.lu().solve(&b).expect("regular");
            for ours in [by_substitution, inverse.solve(b)] {
                // Backward error (the scale-fair residual of a solve).
                let residual = (a * ours - b).norm() / (a.norm() * ours.norm() + b.norm());
                assert!(residual < 1e-15, "{a}: residual {residual:e}");
                for i in 0..3 {
                    let scale = theirs[i].abs().max(1e-300);
                    assert!(
                        (ours[i] - theirs[i]).abs() <= 1e-10 * scale,
                        "{a}: {ours} vs {theirs}"
                    );
                }
            }
        }
        let singular = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0);
        assert!(SmallLu::new(&singular).is_none());
        let not_finite = SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 1.0);
        assert!(SmallLu::new(&not_finite).is_none());
    }

    /// The standard proposal with its shortcuts gives exactly what the full formula gives, over
    /// errors from 1e-20 to 1e8 and around both clamps' exact bounds.
    #[test]
    fn standard_proposal_is_the_clamped_formula_exactly() {
        let full = |h: f64, err: f64| {
            h / (err.sqrt().sqrt() / SAFETY).clamp(1.0 / MAX_GROWTH, 1.0 / MAX_SHRINK)
        };
        let mut errors: Vec<f64> = (-200..=80).map(|k| 10f64.powf(k as f64 / 10.0)).collect();
        for bound in [
            fourth_power(SAFETY / MAX_GROWTH),
            fourth_power(SAFETY / MAX_SHRINK),
        ] {
            for factor in [0.98, 0.99, 0.995, 1.0, 1.005, 1.01, 1.02] {
                errors.push(bound * factor);
            }
        }
        // Errors that took each branch: the growth shortcut, the shrink shortcut, the root.
        let mut branches = [0, 0, 0];
        for err in errors {
            for h in [1e-3, 3.7e-5, 0.1] {
                let ours = standard_proposal(h, err);
                assert_eq!(ours.to_bits(), full(h, err).to_bits(), "h {h}, err {err:e}");
            }
            let branch = if err < GROWTH_CLAMPED_BELOW {
                0
            } else if err > SHRINK_CLAMPED_ABOVE {
                2
            } else {
                1
            };
            branches[branch] += 1;
        }
        assert!(branches.iter().all(|&n| n > 10), "{branches:?}");
    }

    /// The stage solver on an iteration matrix shaped like the cylinder's (states p_A, p_B, x_v,
    /// v_v: pressure rows of 1e10 Pa/s per unit of spool, the spool a second-order lag of 10 Hz,
    /// h = 0.2 ms): the inverse keeps the matrix's block structure exactly (the spool does not
    /// depend on the pressures), each solution's residual is within a few rounding errors of its
    /// row's terms (componentwise, so the small rows count as much as the large), and it agrees
    /// with substitution through the LU, also for a right-hand side whose pressure rows nearly
    /// cancel. Only 3 and 4 states take the inverse.
    #[test]
    fn stage_solver_on_a_cylinder_like_iteration_matrix() {
        let jac = SMatrix::<f64, 4, 4>::new(
            -3e2, 1.0, 2e10, 0.0, //
            1.0, -4e2, -3e10, 0.0, //
            0.0, 0.0, 0.0, 1.0, //
            0.0, 0.0, -3948.0, -125.7,
        );
        let h = 2e-4;
        let mut w = -jac;
        for i in 0..4 {
            w[(i, i)] += 1.0 / (h * GAMMA);
        }
        let solver = StageSolver::new(iteration_matrix_lu(&jac, h, GAMMA).expect("regular"));
        let StageSolver::Inverse(inverse) = &solver else {
            panic!("4 states take the inverse");
        };
        for (r, c) in [(2, 0), (2, 1), (3, 0), (3, 1)] {
            assert_eq!(inverse[(r, c)], 0.0, "entry ({r}, {c}) of the inverse");
        }
        let lu = iteration_matrix_lu(&jac, h, GAMMA).expect("regular");
        for b in [
            Vector::<4>::new(3e9, -2e9, 1e3, -5e2),
            Vector::<4>::new(-2e10 * 0.05, 3e10 * 0.05, 1e3, 0.0),
        ] {
            let (ours, substituted) = (solver.solve(b), lu.solve(b));
            let residual = w * ours - b;
            for i in 0..4 {
                let terms: f64 =
                    (0..4).map(|j| (w[(i, j)] * ours[j]).abs()).sum::<f64>() + b[i].abs();
                assert!(
                    residual[i].abs() <= 8.0 * f64::EPSILON * terms,
                    "row {i}: residual {:e} of terms {terms:e}",
                    residual[i]
                );
                let scale: f64 = (0..4).map(|j| (inverse[(i, j)] * b[j]).abs()).sum();
                assert!(
                    (ours[i] - substituted[i]).abs() <= 16.0 * f64::EPSILON * scale,
                    "component {i}: {} by the inverse, {} by substitution",
                    ours[i],
                    substituted[i]
                );
            }
        }
        let identity_2 = SmallLu::new(&SMatrix::<f64, 2, 2>::identity()).expect("regular");
        assert!(matches!(StageSolver::new(identity_2), StageSolver::Lu(_)));
        let identity_10 = SmallLu::new(&SMatrix::<f64, 10, 10>::identity()).expect("regular");
        assert!(matches!(StageSolver::new(identity_10), StageSolver::Lu(_)));
    }
}
