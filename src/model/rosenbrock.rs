//! The fast path of co-simulation stepping for small models with an analytic Jacobian: RODAS4,
//! an L-stable, stiffly accurate Rosenbrock method of order 4 with an embedded order-3 error
//! estimate (Hairer and Wanner, "Solving Ordinary Differential Equations II", 2nd ed., section
//! IV.7, Table 7.2), as implemented on stack-allocated fixed-size vectors by the `numeris` crate.
//!
//! One internal step costs 6 derivative evaluations, one Jacobian evaluation and one LU
//! factorization of an `S x S` matrix, nothing on the heap. What this module adds around it:
//! - **per-state absolute tolerances**: numeris takes one absolute tolerance, so the method runs
//!   on the states divided by their nominal values; `rtol` on those is `rtol * |x| + rtol * nominal`
//!   on the states themselves, the rule of the diffsol path;
//! - **inputs that follow polynomials** (`fmi2SetRealInputDerivatives`) make the derivatives
//!   depend on time, and a Rosenbrock method needs `df/dt` then; time is appended as a state
//!   (`dtau/dt = 1`), whose Jacobian column is `df/du du/dt` from the model's input columns;
//! - the model is evaluated in place (no copy); on failure its states and inputs are put back.
//!
//! Models whose derivatives depend on time explicitly (not through inputs) have no exact
//! `df/dt` here and use the diffsol path (see [`super::Model::jacobian`]).

use std::cell::RefCell;

use numeris::ode::{AdaptiveSettings, OdeError, Rosenbrock, RODAS4};
use numeris::{Matrix, Vector};

use super::solver::{
    clamp_to_range, set_driven_inputs, InputPolynomial, StepReport, MAX_INTERNAL_STEPS,
};
use super::{Jacobian, Model};

/// Largest state count the fast path takes (larger models use diffsol).
pub const MAX_STATES: usize = 12;

/// Derivative evaluations per internal step of RODAS4 (its stages).
pub const STAGES: usize = 6;

/// Scratch of the fast path, kept by the caller between calls so that no call allocates: the
/// model's Jacobian and the value references of its Real inputs (the Jacobian's input columns).
#[derive(Clone, Debug)]
pub struct Workspace {
    jacobian: Jacobian,
    inputs: Vec<u32>,
    /// Whether the model has an analytic Jacobian (asked once, at the first call).
    analytic: Option<bool>,
    /// Per driven input of the current call: its index in the caller's list and its column in
    /// the Jacobian (kept so that its capacity is reused).
    driven: Vec<(usize, usize)>,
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

/// Integrates the model from `t0` to `t1` with RODAS4 at local relative tolerance `rtol`
/// (absolute `rtol * nominal` per state), the `inputs` following their polynomials (clamped to
/// their ranges) and the other inputs held. `first_step` is the first internal step to try
/// (0: numeris's starting-step heuristic); the report's `last_step` is the step the controller
/// proposes next.
///
/// Returns `None`, with the model untouched, when the fast path does not apply: more than
/// [`MAX_STATES`] states, or no analytic Jacobian. On error the model is untouched too.
pub fn integrate<M: Model>(
    model: &mut M,
    t0: f64,
    t1: f64,
    rtol: f64,
    first_step: f64,
    inputs: &[InputPolynomial],
    ws: &mut Workspace,
) -> Option<Result<StepReport, String>> {
    let driven = !inputs.is_empty();
    macro_rules! sized {
        ($($n:literal => $s:literal),*) => {
            match (M::N_STATES, driven) {
                $(
                    ($n, false) => run::<M, $n, $n>(model, t0, t1, rtol, first_step, inputs, ws),
                    ($n, true) => run::<M, $n, $s>(model, t0, t1, rtol, first_step, inputs, ws),
                )*
                _ => None,
            }
        };
    }
    // S = N with held inputs, N + 1 (the states and time) with driven ones.
    sized!(1 => 2, 2 => 3, 3 => 4, 4 => 5, 5 => 6, 6 => 7, 7 => 8, 8 => 9, 9 => 10, 10 => 11,
           11 => 12, 12 => 13)
}

/// RODAS4 on `S` unknowns: the `N` scaled states, and with `S = N + 1` the time since `t0`.
fn run<M: Model, const N: usize, const S: usize>(
    model: &mut M,
    t0: f64,
    t1: f64,
    rtol: f64,
    first_step: f64,
    inputs: &[InputPolynomial],
    ws: &mut Workspace,
) -> Option<Result<StepReport, String>> {
    let n = N;
    let with_time = S > N;
    debug_assert!(N == M::N_STATES && (S == N || S == N + 1));
    let nominal: [f64; S] = std::array::from_fn(|i| {
        if i < n {
            M::VARIABLES[M::STATE_VRS[i] as usize].nominal_or_one()
        } else {
            1.0
        }
    });
    let inverse: [f64; S] = nominal.map(|v| 1.0 / v);
    let mut x0 = [0.0; S];
    model.get_states(&mut x0[..n]);
    let drive = |m: &mut M, tau: f64| set_driven_inputs(m, inputs, tau - t0);
    if ws.analytic.is_none() {
        ws.analytic = Some(model.state_jacobian(t0, &mut ws.jacobian));
    }
    if ws.analytic != Some(true) {
        return None;
    }
    drive(model, t0);
    // Columns of the driven inputs in the Jacobian.
    let mut driven = std::mem::take(&mut ws.driven);
    driven.clear();
    for (k, p) in inputs.iter().enumerate() {
        if let Some(col) = ws.inputs.iter().position(|&vr| vr == p.vr) {
            driven.push((k, n + col));
        }
    }

    // y = (x / nominal, tau - t0): the model's time is t0 + y[n] in both closures, so the
    // system is autonomous and the Jacobian's last column is df/dtau. Without driven inputs
    // (S = N) the derivatives do not depend on time and tau is numeris's t.
    let y0 = Vector::<f64, S>::from_array(std::array::from_fn(|i| x0[i] * inverse[i]));
    let cell = RefCell::new((model, ws));
    let jacobian_evals = std::cell::Cell::new(0usize);
    let states_at = |t: f64, y: &Vector<f64, S>| -> ([f64; S], f64) {
        let tau = if with_time { t0 + y[n] } else { t };
        (std::array::from_fn(|i| y[i] * nominal[i]), tau)
    };
    let f = |t: f64, y: &Vector<f64, S>| -> Vector<f64, S> {
        let (x, tau) = states_at(t, y);
        let mut guard = cell.borrow_mut();
        let m = &mut *guard.0;
        drive(m, tau);
        m.set_states(&x[..n]);
        let mut dx = [0.0; S];
        m.derivatives(tau, &mut dx[..n]);
        Vector::from_array(std::array::from_fn(|i| {
            if i < n {
                dx[i] * inverse[i]
            } else {
                1.0
            }
        }))
    };
    let jac = |t: f64, y: &Vector<f64, S>| -> Matrix<f64, S, S> {
        let (x, tau) = states_at(t, y);
        let mut guard = cell.borrow_mut();
        let (m, ws) = &mut *guard;
        drive(m, tau);
        m.set_states(&x[..n]);
        m.state_jacobian(tau, &mut ws.jacobian);
        jacobian_evals.set(jacobian_evals.get() + 1);
        let mut out = Matrix::<f64, S, S>::zeros();
        for r in 0..n {
            for c in 0..n {
                out[(r, c)] = ws.jacobian.get(r, c) * nominal[c] * inverse[r];
            }
            if !with_time {
                continue;
            }
            let mut dfdt = 0.0;
            for &(k, col) in &driven {
                let p = &inputs[k];
                let u = p.at(tau - t0);
                if clamp_to_range::<M>(p.vr, u) == u {
                    dfdt += ws.jacobian.get(r, col) * p.rate_at(tau - t0);
                }
            }
            out[(r, n)] = dfdt * inverse[r];
        }
        out
    };
    // numeris's error norm is the RMS over all S unknowns; the time adds no error, so the
    // tolerance is scaled to make the norm the RMS over the N states, as without time.
    let rtol = rtol * (N as f64 / S as f64).sqrt();
    let settings = AdaptiveSettings {
        rel_tol: rtol,
        abs_tol: rtol,
        min_step: 0.0,
        max_steps: MAX_INTERNAL_STEPS,
        initial_step: (first_step > 0.0 && first_step.is_finite()).then_some(first_step),
        ..AdaptiveSettings::default()
    };
    let result = RODAS4::integrate(t0, t1, &y0, f, jac, &settings);
    let (model, ws) = cell.into_inner();
    ws.driven = driven;
    let solution = match result {
        Ok(s) if (0..S).all(|i| s.y[i].is_finite()) => s,
        Ok(s) => {
            restore(model, &x0[..n], inputs);
            return Some(Err(format!("the states became non-finite at t = {}", s.t)));
        }
        Err(e) => {
            restore(model, &x0[..n], inputs);
            return Some(Err(format!(
                "the integrator failed between t = {t0} and t = {t1}: {}",
                describe(&e)
            )));
        }
    };
    let x1: [f64; S] = std::array::from_fn(|i| solution.y[i] * nominal[i]);
    model.set_states(&x1[..n]);
    drive(model, t1);
    let attempts = solution.accepted + solution.rejected;
    Some(Ok(StepReport {
        steps: solution.accepted,
        rejected: solution.rejected,
        last_step: solution.next_step.abs(),
        f_evals: solution.evals,
        jacobian_evals: jacobian_evals.get(),
        lu_factorizations: attempts,
    }))
}

/// Puts the states and driven inputs back as they were before the call.
fn restore<M: Model>(model: &mut M, x0: &[f64], inputs: &[InputPolynomial]) {
    model.set_states(x0);
    for p in inputs {
        model.set_real(p.vr, p.value);
    }
}

fn describe(e: &OdeError) -> String {
    match e {
        OdeError::MaxStepsExceeded => {
            format!("more than {MAX_INTERNAL_STEPS} internal steps were needed")
        }
        OdeError::StepNotFinite => {
            "the error estimate was not finite (the derivatives are not finite near the states \
             reached)"
                .into()
        }
        OdeError::SingularJacobian => "the iteration matrix I/(h gamma) - J is singular".into(),
        OdeError::TooManyRejections => {
            "the step size kept being rejected (the derivatives change too fast)".into()
        }
        other => format!("{other:?}"),
    }
}
