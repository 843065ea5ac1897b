//! The fast path (`src/model/rosenbrock.rs`), RODAS4 and ROS4, on a model with a closed-form
//! solution and on the ways a step fails: `der(x) = x^2 + u` blows up at a finite time, and its
//! derivative is NaN while `u < -10`. A failed integration must say why and leave the model's
//! states and driven inputs as they were at the start.

use exosim::model::solver::{integrate_with, InputPolynomial, Interval, Method};
use exosim::model::{Jacobian, Model, ModelInfo};
use exosim::ModelInterface;
use serde::{Deserialize, Serialize};

/// `der(x) = x^2 + u`: from x(0) = x0 < 0 with u = 0, x(t) = x0 / (1 - x0 t); from x0 > 0 it
/// reaches infinity at t = 1/x0.
#[derive(ModelInterface, Clone, Serialize, Deserialize)]
struct Riccati {
    #[var(
        causality = "input",
        unit = "1",
        start = 0.0,
        description = "added to the rate; NaN rate below -10"
    )]
    u: f64,
    #[var(
        state,
        unit = "1",
        start = 1.0,
        initial = "exact",
        description = "the state"
    )]
    x: f64,
    /// Multiplies the default error magnitude (0 stands for 1, the default).
    magnitude_scale: f64,
}

impl Model for Riccati {
    const INFO: ModelInfo = ModelInfo {
        name: "Riccati",
        description: "test model: der(x) = x^2 + u",
        equations: &["der(x) = x^2 + u"],
        default_experiment: (0.0, 1.0, 0.1),
    };
    fn derivatives(&self, _t: f64, dx: &mut [f64]) {
        dx[0] = if self.u < -10.0 {
            f64::NAN
        } else {
            self.x * self.x + self.u
        };
    }
    fn calculate(&mut self, _t: f64) {}
    fn jacobian(&self, _t: f64, jac: &mut Jacobian) -> bool {
        jac.set(0, 0, 2.0 * self.x);
        jac.set(0, 1, 1.0);
        true
    }
    fn error_magnitude(&self, _state: usize, nominal: f64, before: f64, after: f64) -> f64 {
        let scale = if self.magnitude_scale == 0.0 {
            1.0
        } else {
            self.magnitude_scale
        };
        scale * exosim::model::relative_error_magnitude(nominal, before, after)
    }
}

fn model(x0: f64, u: f64) -> Riccati {
    Riccati {
        u,
        x: x0,
        magnitude_scale: 0.0,
    }
}

/// The closed-form solution `x(t) = x0 / (1 - x0 t)` with u = 0, x0 < 0.
fn closed_form(x0: f64, t: f64) -> f64 {
    x0 / (1.0 - x0 * t)
}

/// The relative error of `x` against `exact`.
fn relative_error(x: f64, exact: f64) -> f64 {
    ((x - exact) / exact).abs()
}

/// The fast path's schemes.
const METHODS: [Method; 2] = [Method::Rodas4, Method::Ros4];

#[test]
fn the_fast_path_follows_the_closed_form_solution() {
    // x0 = -2 over [0, 1]: x(1) = -2/3 at a local tolerance of 1e-10, checked to 2e-9 relative
    // (measured 7e-12 with RODAS4, 6e-11 with ROS4).
    for method in METHODS {
        let mut m = model(-2.0, 0.0);
        let r = integrate_with(method, &mut m, Interval::new(0.0, 1.0, 1e-10)).unwrap();
        let exact = closed_form(-2.0, 1.0);
        let error = relative_error(m.x, exact);
        println!(
            "{method:?}: x(1) = {}, relative error {error:.1e}, {r:?}",
            m.x
        );
        assert!(
            error < 2e-9,
            "{method:?}: x(1) = {}, exact {exact} ({r:?})",
            m.x
        );
        assert!(r.steps > 1, "{r:?}");
        assert!(r.last_step > 0.0 && r.last_step.is_finite(), "{r:?}");
        // Each accepted step of ROS4 costs 3 evaluations (the fourth stage reuses the third's),
        // of RODAS4 6; a rejected one 2 and 5.
        let per_step = if method == Method::Ros4 {
            (3, 2)
        } else {
            (6, 5)
        };
        assert_eq!(
            r.f_evals,
            per_step.0 * r.steps + per_step.1 * r.rejected,
            "{method:?}: {r:?}"
        );
    }
}

/// The steps follow the model's `error_magnitude`: a magnitude 1e-4 times the default is the
/// same as a local tolerance 1e-4 times tighter, to the last bit where the products round
/// alike, and it shrinks the error as that tolerance does.
#[test]
fn the_error_control_measures_each_state_against_the_models_magnitude() {
    for method in METHODS {
        let run = |scale: f64, rtol: f64| {
            let mut m = Riccati {
                magnitude_scale: scale,
                ..model(-2.0, 0.0)
            };
            let r = integrate_with(method, &mut m, Interval::new(0.0, 1.0, rtol)).unwrap();
            (relative_error(m.x, closed_form(-2.0, 1.0)), r)
        };
        let (loose, r_loose) = run(0.0, 1e-6);
        let (tight, r_tight) = run(1e-4, 1e-6);
        let (tighter_tolerance, r_tol) = run(0.0, 1e-10);
        println!(
            "{method:?}: default {loose:.1e} ({} steps), magnitude 1e-4 {tight:.1e} ({} steps), \
             rtol 1e-10 {tighter_tolerance:.1e} ({} steps)",
            r_loose.steps, r_tight.steps, r_tol.steps
        );
        assert!(r_tight.steps > 2 * r_loose.steps, "{r_loose:?} {r_tight:?}");
        assert!(
            tight < 1e-2 * loose,
            "{method:?}: {tight:e} against {loose:e}"
        );
        // The same steps as at the tolerance 1e-4 times tighter, within a step.
        assert!(
            r_tight.steps.abs_diff(r_tol.steps) <= 1,
            "{r_tight:?} {r_tol:?}"
        );
        assert!(
            relative_error(tight, tighter_tolerance) < 0.5,
            "{tight:e} {tighter_tolerance:e}"
        );
    }
}

/// Two states, `der(a) = 0`, `der(b) = -b`, with one state's magnitude shrunk by `tight`: the
/// magnitude reaches the state it is given for (the decaying one second, so that an index
/// stuck at 0 does not pass).
#[derive(ModelInterface, Clone, Serialize, Deserialize)]
struct ConstantAndDecay {
    #[var(
        state,
        unit = "1",
        start = 1.0,
        initial = "exact",
        description = "constant"
    )]
    a: f64,
    #[var(
        state,
        unit = "1",
        start = 1.0,
        initial = "exact",
        description = "decays"
    )]
    b: f64,
    /// The state whose magnitude is 1e-6 of the default (2: none).
    tight: usize,
}

impl Model for ConstantAndDecay {
    const INFO: ModelInfo = ModelInfo {
        name: "ConstantAndDecay",
        description: "test model: der(a) = 0, der(b) = -b",
        equations: &["der(a) = 0", "der(b) = -b"],
        default_experiment: (0.0, 1.0, 0.1),
    };
    fn derivatives(&self, _t: f64, dx: &mut [f64]) {
        dx[0] = 0.0;
        dx[1] = -self.b;
    }
    fn calculate(&mut self, _t: f64) {}
    fn jacobian(&self, _t: f64, jac: &mut Jacobian) -> bool {
        jac.set(0, 0, 0.0);
        jac.set(0, 1, 0.0);
        jac.set(1, 0, 0.0);
        jac.set(1, 1, -1.0);
        true
    }
    fn error_magnitude(&self, state: usize, nominal: f64, before: f64, after: f64) -> f64 {
        let m = exosim::model::relative_error_magnitude(nominal, before, after);
        if state == self.tight {
            1e-6 * m
        } else {
            m
        }
    }
}

#[test]
fn each_states_magnitude_reaches_that_state() {
    for method in METHODS {
        let steps = |tight: usize| {
            let mut m = ConstantAndDecay {
                a: 1.0,
                b: 1.0,
                tight,
            };
            integrate_with(method, &mut m, Interval::new(0.0, 1.0, 1e-6))
                .unwrap()
                .steps
        };
        let (none, constant, decaying) = (steps(2), steps(0), steps(1));
        println!("{method:?}: steps {none} (default), {constant} (a tight), {decaying} (b tight)");
        // a has no error to measure, so its magnitude changes nothing; b's takes more steps.
        assert_eq!(constant, none, "{method:?}");
        assert!(decaying > 3 * none, "{method:?}: {decaying} against {none}");
    }
}

#[test]
fn a_rejected_stretched_last_step_is_not_retried_as_it_was() {
    // A first step of 0.9 of the interval is stretched to the whole interval (within 1.2). Over
    // tolerances 1.26 x apart the error of that one step passes through (1, 1.36], where its
    // rejection proposes a step that is again within the stretch: retried as the same step it
    // would be rejected until the rejections in a row (50) ran out. Every case must succeed with
    // at most 10 (measured 4: a first step far too long at the tight tolerances shrinks a few
    // times).
    for method in METHODS {
        let mut worst = 0;
        for k in 0..60 {
            let rtol = 1e-3 * 10f64.powf(-6.0 * k as f64 / 59.0);
            let mut m = model(-2.0, 0.0);
            let interval = Interval::new(0.0, 0.5, rtol).first_step(0.45);
            let r = integrate_with(method, &mut m, interval)
                .unwrap_or_else(|e| panic!("{method:?} at rtol {rtol:e}: {e}"));
            worst = worst.max(r.rejected);
            let exact = closed_form(-2.0, 0.5);
            assert!(
                relative_error(m.x, exact) < 1e3 * rtol,
                "{method:?} at rtol {rtol:e}: x = {}",
                m.x
            );
        }
        println!("{method:?}: at most {worst} rejections");
        assert!(
            worst <= 10,
            "{method:?}: {worst} rejections in one interval"
        );
    }
}

#[test]
fn a_blow_up_fails_the_step_and_puts_the_state_back() {
    // x0 = 1 reaches infinity at t = 1; the interval [0, 2] cannot be integrated.
    for method in METHODS {
        let mut m = model(1.0, 0.0);
        let e = integrate_with(method, &mut m, Interval::new(0.0, 2.0, 1e-6)).unwrap_err();
        println!("{method:?} blow-up: {e}");
        assert!(e.contains("change too fast"), "{method:?}: {e}");
        assert_eq!((m.x, m.u), (1.0, 0.0), "{method:?}: {e}");
    }
}

#[test]
fn non_finite_derivatives_fail_the_step_and_put_the_driven_input_back() {
    // u falls from 0 at 20 per second and passes -10 at t = 0.5: the derivative turns NaN there.
    let ramp = InputPolynomial {
        vr: 0,
        value: 0.0,
        derivatives: [-20.0, 0.0, 0.0],
    };
    for method in METHODS {
        let mut m = model(-1.0, 0.0);
        let e = integrate_with(
            method,
            &mut m,
            Interval::new(0.0, 1.0, 1e-6).driven(&[ramp]),
        )
        .unwrap_err();
        println!("{method:?} NaN rate: {e}");
        assert!(e.contains("not finite"), "{method:?}: {e}");
        assert_eq!((m.x, m.u), (-1.0, 0.0), "{method:?}: {e}");
        // The same ramp over [0, 0.4] stays finite and ends with the input at its end value.
        let r = integrate_with(
            method,
            &mut m,
            Interval::new(0.0, 0.4, 1e-6).driven(&[ramp]),
        );
        assert!(r.is_ok(), "{method:?}: {r:?}");
        assert_eq!(m.u, -8.0, "{method:?}");
    }
}

#[test]
fn the_fast_path_schemes_converge_at_order_4() {
    // One step per interval (a tolerance that accepts every step, the first step the whole
    // interval) from x0 = -2 over [0, 1] with n and 2n steps: the error of an order-4 scheme
    // falls 16-fold when the step halves (a wrong coefficient of the tableau shows as a lower
    // order).
    let error = |method: Method, n: usize| {
        let mut m = model(-2.0, 0.0);
        let h = 1.0 / n as f64;
        for i in 0..n {
            let t = i as f64 * h;
            let interval = Interval::new(t, t + h, 1e6).first_step(h);
            let r = integrate_with(method, &mut m, interval).unwrap();
            assert_eq!((r.steps, r.rejected), (1, 0), "{method:?}: {r:?}");
        }
        (m.x - closed_form(-2.0, 1.0)).abs()
    };
    for method in METHODS {
        let (coarse, fine) = (error(method, 20), error(method, 40));
        let order = (coarse / fine).log2();
        println!(
            "{method:?}: error {coarse:.2e} with 20 steps, {fine:.2e} with 40: order {order:.2}"
        );
        assert!(
            (3.8..4.3).contains(&order),
            "{method:?}: observed order {order}"
        );
    }
}

/// `der(x) = x^2 + u(t)` from x(0) = -2 over [0, 1] with the cubic input
/// u(t) = 1 + 2 t - 3 t^2 + 4 t^3 handed to each interval as a polynomial (value and three
/// derivatives at the interval's start), `n` intervals of one step each (the tolerance accepts
/// every step): x(1).
fn driven_cubic(method: Method, n: usize) -> f64 {
    let mut m = model(-2.0, 0.0);
    let h = 1.0 / n as f64;
    for i in 0..n {
        let t = i as f64 * h;
        let input = InputPolynomial {
            vr: 0,
            value: 1.0 + t * (2.0 + t * (-3.0 + 4.0 * t)),
            derivatives: [2.0 + t * (-6.0 + 12.0 * t), -6.0 + 24.0 * t, 24.0],
        };
        let inputs = [input];
        let interval = Interval::new(t, t + h, 1e6).first_step(h).driven(&inputs);
        let r = integrate_with(method, &mut m, interval).unwrap();
        assert_eq!((r.steps, r.rejected), (1, 0), "{method:?}: {r:?}");
    }
    m.x
}

#[test]
fn the_fast_path_schemes_converge_at_order_4_with_a_driven_input() {
    // The stages' times and their h d_i df/dt terms (df/du du/dt from the Jacobian's input
    // column) enter here; a wrong stage time or d_i breaks an order-2 condition and shows as a
    // lower order (generically 1). Richardson ratio of
    // the differences between 40, 80 and 160 steps: 2^order (fewer steps are not yet
    // asymptotic: 10, 20, 40 give 4.46 for RODAS4, 20, 40, 80 3.67 for ROS4).
    for method in METHODS {
        let [coarse, mid, fine] = [40, 80, 160].map(|n| driven_cubic(method, n));
        let order = ((coarse - mid) / (mid - fine)).abs().log2();
        println!("{method:?}: x(1) = {fine:.12} with 160 steps, observed order {order:.2}");
        assert!(
            (3.7..4.4).contains(&order),
            "{method:?}: observed order {order}"
        );
    }
}

#[test]
fn the_error_estimates_are_of_order_4() {
    // An estimate of the local error that is O(h^4) makes the number of steps grow as
    // rtol^(-1/4): 10 x from rtol 1e-5 to 1e-9 (an O(h^3) estimate would give 22 x, O(h^2)
    // 100 x). Same driven problem as above, adaptive steps.
    for method in METHODS {
        let steps = |rtol: f64| {
            let mut m = model(-2.0, 0.0);
            let input = InputPolynomial {
                vr: 0,
                value: 1.0,
                derivatives: [2.0, -6.0, 24.0],
            };
            let inputs = [input];
            let interval = Interval::new(0.0, 1.0, rtol).driven(&inputs);
            integrate_with(method, &mut m, interval).unwrap().steps as f64
        };
        let (loose, tight) = (steps(1e-5), steps(1e-9));
        let ratio = tight / loose;
        println!("{method:?}: {loose} steps at 1e-5, {tight} at 1e-9: ratio {ratio:.1}");
        assert!(
            (7.0..15.0).contains(&ratio),
            "{method:?}: step ratio {ratio}"
        );
    }
}

#[test]
fn the_steps_grow_as_fast_as_a_decaying_transient_allows() {
    // From x0 = -1000, x = x0 / (1 - x0 t) falls off fast and then ever slower (der(x) = x^2,
    // eigenvalue 2x from -2000 to -2), from a small first step as after a held input's jump: the
    // error's factor shrinks from step to step, which the predictive controller follows and the
    // standard proposal does not. Attempts over [0, 1] at rtol 1e-4 with the predictive
    // controller: RODAS4 35, ROS4 40, none rejected at any of the three tolerances (one
    // allowed); with the smaller of it and the standard
    // proposal always (Hairer's codes) 43 and 46. End values within 10 x rtol of the closed form
    // at every tolerance (measured: RODAS4 1.6e-5, 1.1e-7, 9.0e-10; ROS4 9.5e-5, 8.0e-7, 7.3e-9
    // at 1e-4, 1e-6, 1e-8).
    for (method, most) in [(Method::Rodas4, 39), (Method::Ros4, 43)] {
        for rtol in [1e-4, 1e-6, 1e-8] {
            let mut m = model(-1000.0, 0.0);
            let interval = Interval::new(0.0, 1.0, rtol).first_step(1e-5);
            let r = integrate_with(method, &mut m, interval)
                .unwrap_or_else(|e| panic!("{method:?} at rtol {rtol:e}: {e}"));
            let exact = closed_form(-1000.0, 1.0);
            let attempts = r.steps + r.rejected;
            assert!(
                r.rejected <= 1,
                "{method:?} at rtol {rtol:e}: {} rejections",
                r.rejected
            );
            println!(
                "{method:?} at rtol {rtol:e}: {attempts} attempts, x(1) = {}",
                m.x
            );
            assert!(
                relative_error(m.x, exact) < 10.0 * rtol,
                "{method:?} at rtol {rtol:e}: x(1) = {} against {exact}",
                m.x
            );
            if rtol == 1e-4 {
                assert!(
                    attempts <= most,
                    "{method:?}: {attempts} attempts at rtol 1e-4 (at most {most})"
                );
            }
        }
    }
}

#[test]
fn steps_grown_from_a_tiny_first_step_are_not_rejected_when_the_error_arrives() {
    // x = x0 / (1 - x0 t) (x0 = -1, -10) over [0, 10] from a first step of 1e-9 s: the steps grow
    // at the cap (6 x) while the error is far below the tolerance, so the last accepted errors lie
    // below the controller's floor (1e-2); taking the predictive proposal alone there would
    // overstate the error's fall and overshoot into a rejection (measured: one per case at 1e-6
    // and 1e-8), hence the smaller of the two proposals after a floored error. Measured: no
    // rejection, end values within 5e-7 / 4e-9 (RODAS4) and 4e-6 / 3e-8 (ROS4) relative of the
    // closed form.
    for method in METHODS {
        for rtol in [1e-6, 1e-8] {
            for x0 in [-1.0, -10.0] {
                let mut m = model(x0, 0.0);
                let interval = Interval::new(0.0, 10.0, rtol).first_step(1e-9);
                let r = integrate_with(method, &mut m, interval)
                    .unwrap_or_else(|e| panic!("{method:?} from x0 = {x0} at rtol {rtol:e}: {e}"));
                let exact = closed_form(x0, 10.0);
                assert_eq!(
                    r.rejected, 0,
                    "{method:?} from x0 = {x0} at rtol {rtol:e}: {} rejections in {} steps",
                    r.rejected, r.steps
                );
                assert!(
                    relative_error(m.x, exact) < 10.0 * rtol,
                    "{method:?} from x0 = {x0} at rtol {rtol:e}: x(10) = {} against {exact}",
                    m.x
                );
            }
        }
    }
}
