//! fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives of the adapter, on the
//! HydraulicCylinder CS FMU: a valve ramp u = 2 t given as (u, du/dt) at each communication
//! point of H = 1e-2 s agrees with the model integrated under the continuous ramp, where held
//! inputs are visibly worse; a cubic given by orders 1 to 3 likewise; output derivatives against
//! difference quotients (states, an input's rate, explicit time: a driven HumanBody joint), the
//! input rates after a driven and after a held step (PID); a
//! polynomial leaving the input's range is clamped with a warning; bad orders and non-inputs are
//! refused.

mod common;

use common::{close, vr, Fmu};
use exosim::fmi2::abi::fmi2Status::*;
use exosim::fmi2::export as x;
use exosim::model::solver::{integrate_with, InputPolynomial, Interval, Method};
use exosim::model::{Model, ModelInterface};
use hydraulic_cylinder::HydraulicCylinder as Cyl;

const H: f64 = 1e-2;
const N: usize = 40;

/// The valve command over the run and its derivatives of orders 1 to 3 at `t`.
type Law = fn(f64) -> (f64, [f64; 3]);

fn ramp(t: f64) -> (f64, [f64; 3]) {
    (2.0 * t, [2.0, 0.0, 0.0])
}

/// u = 0.3 + 4 t - 20 t^2 + 30 t^3 (inside the valve's -1..1 over 0.4 s).
fn cubic(t: f64) -> (f64, [f64; 3]) {
    (
        0.3 + t * (4.0 + t * (-20.0 + 30.0 * t)),
        [4.0 + t * (-40.0 + 90.0 * t), -40.0 + 180.0 * t, 180.0],
    )
}

/// F at the communication points with the input following `law` continuously (diffsol's BDF at
/// rtol 1e-12: another method than the FMU's RODAS4, so the check is not the path against itself).
fn reference(law: Law) -> Vec<f64> {
    let mut m = Cyl {
        x: 0.025,
        ..Cyl::default()
    };
    m.initialize(0.0).unwrap();
    let u = vr::<Cyl>("u");
    let (mut first, mut out) = (0.0, vec![]);
    for i in 0..N {
        let t = i as f64 * H;
        let (value, derivatives) = law(t);
        let p = [InputPolynomial {
            vr: u,
            value,
            derivatives,
        }];
        let interval = Interval::new(t, t + H, 1e-12).first_step(first).driven(&p);
        let r = integrate_with(Method::Bdf, &mut m, interval).unwrap();
        first = r.last_step;
        m.calculate(t + H);
        out.push(m.get_real(vr::<Cyl>("F")).unwrap());
    }
    out
}

/// F at the communication points of the CS FMU given (u, derivatives up to `order`) per step.
fn run_fmu(law: Law, order: usize) -> Vec<f64> {
    let f = Fmu::<Cyl>::initialized(true, &[("x", 0.025)], &[]);
    let u = vr::<Cyl>("u");
    let mut out = vec![];
    for i in 0..N {
        let t = i as f64 * H;
        let (value, d) = law(t);
        assert_eq!(f.set("u", value), fmi2OK);
        for (k, dk) in d.iter().enumerate().take(order) {
            let ord = k as i32 + 1;
            let st = unsafe { x::set_real_input_derivatives::<Cyl>(f.c, &u, 1, &ord, dk) };
            assert_eq!(st, fmi2OK, "{:?}", f.messages());
        }
        assert_eq!(f.step(t, H), fmi2OK, "{:?}", f.messages());
        out.push(f.get("F"));
    }
    out
}

fn error_of_peak(f: &[f64], reference: &[f64]) -> (f64, f64) {
    let peak = reference.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let err = f
        .iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    (err / peak, peak)
}

#[test]
fn a_valve_ramp_given_as_value_and_slope_matches_the_continuous_ramp() {
    let reference = reference(ramp);
    let (ramped, peak) = error_of_peak(&run_fmu(ramp, 1), &reference);
    let (held, _) = error_of_peak(&run_fmu(ramp, 0), &reference);
    println!(
        "peak force {peak:.1} N; error of the peak: (u, du/dt) {ramped:.2e}, held u {held:.2e}"
    );
    assert!(
        ramped <= 1e-6,
        "ramped inputs: {ramped:e} of the peak force off"
    );
    assert!(
        held > 1e3 * ramped,
        "held inputs should be visibly worse: {held:e}"
    );
}

#[test]
fn a_cubic_given_by_orders_one_to_three_matches_the_continuous_cubic() {
    let reference = reference(cubic);
    let (cubic3, peak) = error_of_peak(&run_fmu(cubic, 3), &reference);
    let (linear, _) = error_of_peak(&run_fmu(cubic, 1), &reference);
    println!(
        "peak force {peak:.1} N; error of the peak: orders 1-3 {cubic3:.2e}, order 1 {linear:.2e}"
    );
    assert!(
        cubic3 <= 1e-6,
        "cubic inputs: {cubic3:e} of the peak force off"
    );
    assert!(
        linear > 10.0 * cubic3,
        "order 1 alone should be worse: {linear:e}"
    );
}

#[test]
fn output_derivatives_are_the_jacobian_times_the_state_and_input_rates() {
    let (u, force) = (vr::<Cyl>("u"), vr::<Cyl>("F"));
    let slope = 2.0;
    let make = || {
        let f = Fmu::<Cyl>::initialized(true, &[("x", 0.025), ("u", 0.3)], &[]);
        let t = f.run(0.0, 1e-3, 0.02);
        assert_eq!(
            unsafe { x::set_real_input_derivatives::<Cyl>(f.c, &u, 1, &1, &slope) },
            fmi2OK
        );
        (f, t)
    };
    let (f, _) = make();
    let mut d = 0.0;
    assert_eq!(
        unsafe { x::get_real_output_derivatives::<Cyl>(f.c, &force, 1, &1, &mut d) },
        fmi2OK,
        "{:?}",
        f.messages()
    );
    // Against a difference quotient of F over 1e-6 s of the same ramp, from the same point.
    let (g, t) = make();
    let before = g.get("F");
    let eps = 1e-6;
    assert_eq!(g.step(t, eps), fmi2OK);
    let fd = (g.get("F") - before) / eps;
    println!("dF/dt = {d:.6e} N/s, difference quotient {fd:.6e}");
    assert!(
        (d - fd).abs() <= 1e-3 * fd.abs(),
        "dF/dt = {d} against the difference quotient {fd}"
    );
    // After the step the rate is the ramp's end slope (checked exactly on the PID in
    // an_input_rate_is_the_end_slope_after_a_driven_step_and_zero_after_a_held_one).
    let mut after = 0.0;
    assert_eq!(
        unsafe { x::get_real_output_derivatives::<Cyl>(g.c, &force, 1, &1, &mut after) },
        fmi2OK
    );
    assert!(after.is_finite());
    // Order 2 of an output, order 4 or 0 of an input, and an output as input are refused.
    assert_eq!(
        unsafe { x::get_real_output_derivatives::<Cyl>(f.c, &force, 1, &2, &mut d) },
        fmi2Error
    );
    assert!(
        f.last_message().contains("maxOutputDerivativeOrder"),
        "{}",
        f.last_message()
    );
    for bad in [0, 4] {
        assert_eq!(
            unsafe { x::set_real_input_derivatives::<Cyl>(f.c, &u, 1, &bad, &slope) },
            fmi2Error
        );
        assert!(
            f.last_message().contains("orders 1 to 3"),
            "{}",
            f.last_message()
        );
    }
    for not_an_input in [force, vr::<Cyl>("solver.relativeTolerance")] {
        assert_eq!(
            unsafe { x::set_real_input_derivatives::<Cyl>(f.c, &not_an_input, 1, &1, &slope) },
            fmi2Error
        );
        assert!(
            f.last_message().contains("not a Real input"),
            "{}",
            f.last_message()
        );
    }
}

#[test]
fn the_input_polynomial_is_the_taylor_cubic() {
    // Against the law itself at several points of a step (1e-12 relative).
    let (t0, (value, derivatives)) = (0.1, cubic(0.1));
    let p = InputPolynomial {
        vr: 0,
        value,
        derivatives,
    };
    for s in [0.0, 2.5e-3, 7e-3, 1e-2] {
        let (expected, d) = cubic(t0 + s);
        assert!(
            (p.at(s) - expected).abs() <= 1e-12 * expected.abs(),
            "u at {s}"
        );
        assert!(
            (p.rate_at(s) - d[0]).abs() <= 1e-12 * d[0].abs().max(1.0),
            "du/dt at {s}"
        );
    }
}

#[test]
fn output_derivatives_include_the_input_rates_and_explicit_time() {
    use human_body::HumanBody;
    use pid_controller::PidController as Pid;
    // PID (P part feeds u_s through): dy/dt against a difference quotient over 1e-7 s of the
    // same ramp of u_s, from the same point.
    let (us, y) = (vr::<Pid>("u_s"), vr::<Pid>("y"));
    let slope = 3.0;
    let make = || {
        let f = Fmu::<Pid>::initialized(true, &[("k", 2.0), ("Ti", 0.5), ("yMax", 1e6)], &[]);
        assert_eq!(f.set("u_s", 0.5), fmi2OK);
        let t = f.run(0.0, 1e-3, 0.01);
        assert_eq!(
            unsafe { x::set_real_input_derivatives::<Pid>(f.c, &us, 1, &1, &slope) },
            fmi2OK
        );
        (f, t)
    };
    let (f, _) = make();
    let mut d = 0.0;
    assert_eq!(
        unsafe { x::get_real_output_derivatives::<Pid>(f.c, &y, 1, &1, &mut d) },
        fmi2OK
    );
    let (g, t) = make();
    let before = g.get("y");
    assert_eq!(g.step(t, 1e-7), fmi2OK);
    let fd = (g.get("y") - before) / 1e-7;
    println!("PID dy/dt = {d:.6e}, difference quotient {fd:.6e}");
    // The input's share alone is k * du_s/dt = 6: dropping it would miss by far more.
    assert!((d - fd).abs() <= 1e-4 * fd.abs(), "dy/dt = {d} vs {fd}");
    assert!(d > 5.0, "{d}");

    // HumanBody with the hip driven by its law: the angle's derivative is the angular speed.
    let b = Fmu::<HumanBody>::initialized(true, &[], &[]);
    let t = b.run(0.0, 1e-3, 1.2);
    let q = vr::<HumanBody>("hip.q");
    let mut dq = 0.0;
    assert_eq!(
        unsafe { x::get_real_output_derivatives::<HumanBody>(b.c, &q, 1, &1, &mut dq) },
        fmi2OK
    );
    let speed = b.get("hip.w");
    println!("t = {t}: d(hip.q)/dt = {dq:.9}, hip.w = {speed:.9} rad/s");
    assert!(speed.abs() > 0.1, "the hip moves at t = {t}: {speed}");
    assert!((dq - speed).abs() <= 1e-7 * speed.abs(), "{dq} vs {speed}");
}

#[test]
fn an_input_rate_is_the_end_slope_after_a_driven_step_and_zero_once_held() {
    use pid_controller::PidController as Pid;
    // PI controller, unlimited: y = k (wp u_s - u_m + x_i), der(x_i) = (u_s - u_m)/Ti, so
    // dy/dt = k (wp du_s/dt + (u_s - u_m)/Ti) with du_s/dt the rate fmi2GetRealOutputDerivatives
    // uses. A quadratic u_s = u + d1 s + d2 s^2/2 over the step ends with the slope d1 + d2 h;
    // the next step, given no derivatives, holds u_s and its rate is zero.
    let (us, y) = (vr::<Pid>("u_s"), vr::<Pid>("y"));
    let (k, ti, h) = (2.0, 0.5, 1e-3);
    let f = Fmu::<Pid>::initialized(
        true,
        &[("k", k), ("Ti", ti), ("yMax", 1e6)],
        &[("controllerType", pid_controller::controller_type::PI)],
    );
    assert_eq!(f.set("u_s", 0.5), fmi2OK);
    let (d1, d2) = (3.0, 100.0);
    for (order, d) in [(1, d1), (2, d2)] {
        assert_eq!(
            unsafe { x::set_real_input_derivatives::<Pid>(f.c, &us, 1, &order, &d) },
            fmi2OK
        );
    }
    let dy_dt = || {
        let mut d = f64::NAN;
        assert_eq!(
            unsafe { x::get_real_output_derivatives::<Pid>(f.c, &y, 1, &1, &mut d) },
            fmi2OK
        );
        d
    };
    let expected = |rate: f64| k * (f.get("wp") * rate + (f.get("u_s") - f.get("u_m")) / ti);
    close(dy_dt(), expected(d1), 1e-12, "before the step (rate d1)");
    assert_eq!(f.step(0.0, h), fmi2OK);
    let end = 0.5 + d1 * h + d2 * h * h / 2.0;
    close(
        f.get("u_s"),
        end,
        1e-12,
        "u_s at the end of the driven step",
    );
    close(
        dy_dt(),
        expected(d1 + d2 * h),
        1e-12,
        "after the driven step (end slope)",
    );
    // A new value set without derivatives: the next step holds it, so its rate is zero at once;
    // derivatives set at this point, after or before the value, give the rate again.
    assert_eq!(f.set("u_s", end), fmi2OK);
    close(
        dy_dt(),
        expected(0.0),
        1e-12,
        "the value set again (rate 0)",
    );
    let set_d1 = |d: f64| {
        assert_eq!(
            unsafe { x::set_real_input_derivatives::<Pid>(f.c, &us, 1, &1, &d) },
            fmi2OK
        );
    };
    set_d1(d1);
    close(
        dy_dt(),
        expected(d1),
        1e-12,
        "the value, then derivatives (rate d1)",
    );
    assert_eq!(f.set("u_s", end), fmi2OK);
    close(
        dy_dt(),
        expected(d1),
        1e-12,
        "derivatives, then the value (rate d1)",
    );
    set_d1(0.0);
    close(
        dy_dt(),
        expected(0.0),
        1e-12,
        "the derivative set back to 0 (rate 0)",
    );
    assert_eq!(f.step(h, h), fmi2OK);
    close(f.get("u_s"), end, 1e-12, "u_s held over the next step");
    close(
        dy_dt(),
        expected(0.0),
        1e-12,
        "after the held step (rate 0)",
    );
}

#[test]
fn an_input_polynomial_leaving_the_range_is_clamped_with_a_warning() {
    // u = 0.9 + 50 s reaches 1.4 at the end of a 1e-2 s step; the valve command's range is
    // -1..1: the input ends at 1, with a rate of 0 and a warning naming it.
    let f = Fmu::<Cyl>::initialized(true, &[("x", 0.025)], &[]);
    let u = vr::<Cyl>("u");
    assert_eq!(f.set("u", 0.9), fmi2OK);
    assert_eq!(
        unsafe { x::set_real_input_derivatives::<Cyl>(f.c, &u, 1, &1, &50.0) },
        fmi2OK
    );
    assert_eq!(f.step(0.0, 1e-2), fmi2OK, "{:?}", f.messages());
    assert_eq!(f.get("u"), 1.0);
    let m = f.last_message();
    assert!(
        m.contains("input u") && m.contains("outside its range [-1, 1]"),
        "{m}"
    );
}

/// The fast path's df/dt (the stages' `h d_i df/dt` term, df/du du/dt from the Jacobian's input
/// columns, which a model's `state_jacobian` must fill too): RODAS4 and ROS4 (the PID's scheme)
/// have order 4, so they integrate the PID's integrator state under a setpoint ramp,
/// der(x_i) = (u_s(t) - u_m)/Ti with u_s = a t, to the exact x_i = a t^2/(2 Ti) in any steps,
/// whatever the tolerance; with the df/dt term missing or wrong the stages would be off at
/// O(h^2). Loose tolerance (1e-3, a few large internal steps), checked to 1e-12 relative.
#[test]
fn the_fast_path_integrates_a_ramp_driven_quadrature_exactly() {
    use pid_controller::PidController as Pid;
    let (a, ti, t1) = (3.0, 0.5, 0.2);
    for method in [Method::Rodas4, Method::Ros4] {
        let mut m = Pid::default();
        m.set_real(Pid::VR_Y_MAX, 1e6);
        m.set_real(Pid::VR_TI, ti);
        m.initialize(0.0).unwrap();
        assert_eq!(m.x_i, 0.0);
        let ramp = InputPolynomial {
            vr: Pid::VR_U_S,
            value: 0.0,
            derivatives: [a, 0.0, 0.0],
        };
        let ramp = [ramp];
        let interval = Interval::new(0.0, t1, 1e-3).first_step(t1).driven(&ramp);
        let r = integrate_with(method, &mut m, interval).unwrap();
        let exact = a * t1 * t1 / (2.0 * ti);
        let err = (m.x_i - exact).abs() / exact;
        println!(
            "{method:?}: x_i({t1}) = {} (exact {exact}), {} internal steps, relative error \
             {err:.1e}",
            m.x_i, r.steps
        );
        assert!(r.steps >= 1 && r.jacobian_evals >= 1, "{r:?}");
        assert!(
            err <= 1e-12,
            "{method:?}: x_i = {}, exact {exact}: error {err:e}",
            m.x_i
        );
        assert_eq!(m.u_s, a * t1, "the input holds its end value");
    }
}

/// `InputPolynomial::extremes` (behind the adapter's warning that a driven input left its
/// range) against a dense scan of the cubic: a cubic with both turning points inside, one with
/// a turning point beyond the span, a ramp, a parabola, a constant and two near-degenerate
/// cubics (tiny d3); exact to 1e-12 of the values' scale.
#[test]
fn input_polynomial_extremes_match_a_dense_scan() {
    let span = 1e-2;
    let cases = [
        // u = s^3/6 d3 + s^2/2 d2 + d1 s: turning points where d1 + d2 s + d3 s^2/2 = 0.
        (0.3, [-1.5, 600.0, -1e5]),
        (0.3, [-1.5, 100.0, 0.0]),
        (-0.2, [40.0, 0.0, 0.0]),
        (0.0, [2.0, -800.0, 0.0]),
        (0.7, [0.0, 0.0, 0.0]),
        (0.1, [0.0, 0.0, 3e4]),
        // A tiny d3 next to d1, d2: the turning point at s = 1e-3 (a dip of 5e-7) is lost to
        // cancellation in the textbook root formula.
        (1e-7, [-1e-3, 1.0, 2e-20]),
        (1e-7, [1e-3, -1.0, -2e-20]),
    ];
    for (value, derivatives) in cases {
        let p = InputPolynomial {
            vr: 0,
            value,
            derivatives,
        };
        let (lo, hi) = p.extremes(span);
        let n = 100_000;
        let (mut scan_lo, mut scan_hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for i in 0..=n {
            let u = p.at(span * i as f64 / n as f64);
            scan_lo = scan_lo.min(u);
            scan_hi = scan_hi.max(u);
        }
        let scale = 1.0 + scan_lo.abs().max(scan_hi.abs());
        // The scan can only miss a turning point by its spacing: (span/n)^2 curvature.
        assert!(
            lo <= scan_lo + 1e-12 * scale,
            "{derivatives:?}: {lo} vs scan {scan_lo}"
        );
        assert!(
            hi >= scan_hi - 1e-12 * scale,
            "{derivatives:?}: {hi} vs scan {scan_hi}"
        );
        assert!(
            scan_lo - lo <= 1e-9 * scale,
            "{derivatives:?}: {lo} vs scan {scan_lo}"
        );
        assert!(
            hi - scan_hi <= 1e-9 * scale,
            "{derivatives:?}: {hi} vs scan {scan_hi}"
        );
    }
}
