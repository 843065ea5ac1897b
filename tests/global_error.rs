//! Honest error control: with the user's tolerance `tol` (the FMU's `solver.relativeTolerance`),
//! every state at every communication point stays within `tol` times the state's range (over
//! the run) of a tight reference, for the PID analytic cases of physics.md, the cylinder's
//! valve-driven motion of `benches/cs_step.rs` (and the pneumatic motor's, see its test), at
//! H = 1e-4, 1e-3, 1e-2 s and tol = 1e-6, 1e-9 (the issue's) and 1e-4 (a looser one users
//! pick for parameter studies), each motion over a whole period, held and (the cylinder) with
//! input slopes, the cylinder also over its first half period and without entrained air.
//! The steps run exactly as `fmi2DoStep` runs them: the model's method at
//! `instance_tolerance::<M>(method, tol)`, the workspace and the proposed step kept between
//! steps, each step from t to t + h (`the_measured_loop_is_the_fmus_own_stepping` checks this
//! loop's states against the FMU's through the C ABI, to the last bit, for the cylinder and the
//! PID).
//!
//! The reference is RODAS4 at local tolerance 1e-14. That it has converged is checked against
//! itself at 1e-13 (within 5 % of the smallest error a check allows), that it is not RODAS4
//! agreeing with itself against diffsol's BDF at 1e-14 (an independent multistep method): within
//! 2e-9 of the range (measured worst 8.5e-10, the cylinder with input slopes over its first half
//! period at H = 1e-2 s; the
//! PID and the motor within 1.8e-11). BDF converges onto the reference as its tolerance tightens
//! (the cylinder at H = 1e-2 s with slopes, before the cylinder's own error magnitudes: 3.2e-8 at
//! 1e-12, 4.6e-9 at 1e-13, 8.3e-10 at 1e-14, no plateau), so
//! the disagreement left is BDF's own error, and the 1e-9 checks below compare against a
//! reference that two methods agree on to within 8.5e-10 of a range (measured; asserted within
//! 2e-9). Run with `-- --nocapture` to see the
//! measured error-to-tolerance ratios behind `Method::tolerance_factor`
//! (`GLOBAL_ERROR_METHOD=esdirk34|bdf|rodas4|ros4` measures another method, `GLOBAL_ERROR_DETAIL=1`
//! prints every state's error, `GLOBAL_ERROR_REPORT_ONLY=1` reports without failing).

use exosim::fmi2::instance_tolerance;
use exosim::model::solver::{
    integrate_in, integrate_with, InputPolynomial, Interval, Method, Workspace,
};
use exosim::model::{Model, ModelInterface};
use hydraulic_cylinder::HydraulicCylinder as Cyl;
use pid_controller::PidController as Pid;
use pneumatic_motor::PneumaticMotor as Pm;

mod common;
#[path = "common/motions.rs"]
#[allow(dead_code)]
mod motions;
use motions::{motion, motion_rates, pneumatic_motion, ramps, setpoint};

const STEPS: [f64; 3] = [1e-4, 1e-3, 1e-2];
/// The FMU tolerances checked, each with the error allowed as a multiple of it.
const TOLERANCES: [(f64, f64); 3] = [(1e-4, 1.0), (1e-6, 1.0), (1e-9, 1.0)];
/// Local relative tolerance of the RODAS4 reference.
const REFERENCE_RTOL: f64 = 1e-14;
/// Local relative tolerance of the independent check of the reference (diffsol's BDF).
const INDEPENDENT_RTOL: f64 = 1e-14;
/// How far (fraction of each state's range) the reference may be from the independent check:
/// measured worst 8.5e-10 (the cylinder with input slopes over its first half period at
/// H = 1e-2 s; over the whole period 3.3e-10), allowed 2e-9 for another platform's libm.
const REFERENCE_AGREEMENT: f64 = 2e-9;
/// How far the reference may move when its local tolerance is 10 times looser, as a fraction of
/// the smallest error a check allows (5e-11 for the checks within 1e-9): it has converged far
/// below what the FMU's path is held to (measured worst 1.7e-11, the held-input cylinder over its
/// motion's whole period at H = 1e-3 s; with input slopes 3.3e-12, where it was 1.3e-10 before
/// the cylinder's own error magnitudes).
const REFERENCE_CONVERGED: f64 = 0.05;

/// States at every communication point up to `t_end`, with `inputs` applied before each step
/// (returning the inputs that follow polynomials over it, if any); `step` integrates one step
/// given the proposed first internal step and returns the next one.
fn run<M: Model>(
    mut m: M,
    h: f64,
    t_end: f64,
    inputs: &impl Fn(&mut M, f64) -> Vec<InputPolynomial>,
    mut step: impl FnMut(&mut M, f64, f64, f64, &[InputPolynomial]) -> f64,
) -> Vec<Vec<f64>> {
    m.initialize(0.0).unwrap();
    let n = (t_end / h).round() as usize;
    let mut first = 0.0;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let t = i as f64 * h;
        let driven = inputs(&mut m, t);
        // To t + h, as fmi2DoStep(t, h) integrates (not (i + 1) h, which may differ in the last
        // bit).
        first = step(&mut m, t, t + h, first, &driven);
        let mut x = vec![0.0; M::N_STATES];
        m.get_states(&mut x);
        out.push(x);
    }
    out
}

/// Largest error of any state at any point as a fraction of that state's range in `reference`.
/// A state that the reference keeps constant must stay exactly that constant.
fn worst(got: &[Vec<f64>], reference: &[Vec<f64>], what: &str) -> f64 {
    let mut worst = 0.0f64;
    for i in 0..reference[0].len() {
        let (lo, hi) = reference
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                (l.min(x[i]), h.max(x[i]))
            });
        if hi == lo {
            assert!(
                got.iter().all(|x| x[i] == lo),
                "{what}: state {i} should stay {lo}"
            );
            continue;
        }
        let w = got
            .iter()
            .zip(reference)
            .map(|(x, r)| (x[i] - r[i]).abs() / (hi - lo))
            .fold(0.0, f64::max);
        if std::env::var_os("GLOBAL_ERROR_DETAIL").is_some() {
            println!("  {what} state {i}: range [{lo:e}, {hi:e}], worst {w:.2e} of it");
        }
        worst = worst.max(w);
    }
    worst
}

/// The check of the module doc for one model and input history.
fn check<M: Model>(name: &str, model: M, t_end: f64, inputs: impl Fn(&mut M, f64)) {
    let held = move |m: &mut M, t: f64| {
        inputs(m, t);
        Vec::new()
    };
    check_within(name, model, t_end, held, &TOLERANCES);
}

/// The check with `(tolerance, allowed error as a multiple of it)` pairs.
fn check_within<M: Model>(
    name: &str,
    model: M,
    t_end: f64,
    inputs: impl Fn(&mut M, f64) -> Vec<InputPolynomial>,
    tolerances: &[(f64, f64)],
) {
    let name = &format!("{name} over [0, {t_end}] s");
    for h in STEPS {
        let reference = run(model.clone(), h, t_end, &inputs, |m, t0, t1, first, d| {
            let interval = Interval::new(t0, t1, REFERENCE_RTOL);
            integrate_with(Method::Rodas4, m, interval.first_step(first).driven(d))
                .unwrap()
                .last_step
        });
        let looser = run(model.clone(), h, t_end, &inputs, |m, t0, t1, first, d| {
            let interval = Interval::new(t0, t1, 10.0 * REFERENCE_RTOL);
            integrate_with(Method::Rodas4, m, interval.first_step(first).driven(d))
                .unwrap()
                .last_step
        });
        let converged = worst(&looser, &reference, name);
        let bdf = run(model.clone(), h, t_end, &inputs, |m, t0, t1, _, d| {
            integrate_with(
                Method::Bdf,
                m,
                Interval::new(t0, t1, INDEPENDENT_RTOL).driven(d),
            )
            .unwrap()
            .last_step
        });
        let agreement = worst(&bdf, &reference, name);
        println!(
            "{name} H {h:e}: reference vs BDF {INDEPENDENT_RTOL:e} {agreement:.1e}, vs itself at 10x the \
             tolerance {converged:.1e} of range"
        );
        assert!(
            agreement <= REFERENCE_AGREEMENT,
            "{name} at H = {h}: the RODAS4 reference is {agreement:e} of a range off BDF"
        );
        let tightest = tolerances
            .iter()
            .map(|&(tol, allowed)| tol * allowed)
            .fold(f64::INFINITY, f64::min);
        assert!(
            converged <= REFERENCE_CONVERGED * tightest,
            "{name} at H = {h}: the RODAS4 reference moves {converged:e} of a range at 10x rtol"
        );
        for &(tol, allowed) in tolerances {
            let method = match std::env::var("GLOBAL_ERROR_METHOD").as_deref() {
                Ok("esdirk34") => Method::Esdirk34,
                Ok("bdf") => Method::Bdf,
                Ok("rodas4") => Method::Rodas4,
                Ok("ros4") => Method::Ros4,
                _ => M::INTEGRATOR,
            };
            let rtol = instance_tolerance::<M>(method, tol);
            let mut ws = Workspace::new::<M>();
            let mut steps = 0;
            let got = run(model.clone(), h, t_end, &inputs, |m, t0, t1, first, d| {
                let interval = Interval::new(t0, t1, rtol).first_step(first).driven(d);
                let r = integrate_in(method, m, interval, &mut ws).unwrap();
                steps += r.steps;
                r.last_step
            });
            let err = worst(&got, &reference, name);
            println!(
                "{name} H {h:e} tol {tol:e} ({method:?}): worst error {err:.2e} of range = \
                 {:.2} x tol = {:.2} x local tol; {:.2} internal steps per communication step",
                err / tol,
                err / rtol,
                steps as f64 / reference.len() as f64
            );
            assert!(
                err <= allowed * tol || std::env::var_os("GLOBAL_ERROR_REPORT_ONLY").is_some(),
                "{name} at H = {h}, tol = {tol}: a state is {err:e} of its range off the reference \
                 (allowed {allowed} x tol)"
            );
        }
    }
}

fn pid(params: &[(u32, f64)]) -> Pid {
    let mut m = Pid::default();
    for &(vr, v) in params {
        m.set_real(vr, v);
    }
    m
}

/// Case A of physics.md: k = 2, Ti = 0.5, Td = 0.1, Nd = 10, no setpoint weight in D.
const CASE_A: [(u32, f64); 6] = [
    (Pid::VR_K, 2.0),
    (Pid::VR_TI, 0.5),
    (Pid::VR_TD, 0.1),
    (Pid::VR_ND, 10.0),
    (Pid::VR_WD, 0.0),
    (Pid::VR_Y_MAX, 1e6),
];

#[test]
fn pid_case_a_setpoint_step() {
    let mut m = pid(&CASE_A);
    m.u_s = 1.0;
    check("PID case A", m, 1.0, |_, _| {});
}

#[test]
fn pid_case_b_derivative_kick() {
    let mut m = pid(&CASE_A);
    m.u_m = 1.0;
    check("PID case B", m, 1.0, |_, _| {});
}

#[test]
fn pid_case_c_saturated_pi() {
    let mut m = pid(&[
        (Pid::VR_K, 2.0),
        (Pid::VR_TI, 0.5),
        (Pid::VR_NI, 0.9),
        (Pid::VR_Y_MAX, 1.0),
    ]);
    m.u_s = 1.0;
    m.controller_type = 2;
    check("PID case C", m, 3.0, |_, _| {});
}

#[test]
fn pid_bench_setpoint_sine() {
    let m = pid(&[(Pid::VR_Y_MAX, 1e6), (Pid::VR_K, 2.0)]);
    check("PID sine", m, 1.0, |m, t| {
        m.u_s = setpoint(t);
        m.u_m = 0.1;
    });
}

/// Over one whole period of the motion (1 s): the valve with the rod's motion (0-0.5 s) and
/// against it (0.5-1 s), where each chamber in turn is drawn down towards vacuum and its cavity
/// collapses; and over the first half alone, whose smaller ranges make it the stricter check
/// there.
#[test]
fn cylinder_valve_driven_motion() {
    for t_end in [0.5, 1.0] {
        check("Cylinder motion", Cyl::default(), t_end, |m, t| {
            [m.u, m.x, m.v] = motion(t);
        });
    }
}

/// The cylinder's local tolerance factor (0.3 x the FMU's, `Model::TOLERANCE_FACTOR`) was
/// measured with its pressures' volume-error magnitudes, which are what tighten the control near
/// vacuum; without entrained air they are the default magnitudes everywhere (`beta = beta_L`),
/// so the same factor must hold there too, held and with input slopes, over the whole period
/// and its first half (each window's ranges its own).
#[test]
fn cylinder_without_entrained_air() {
    let oil = Cyl {
        air_fraction: 0.0,
        ..Cyl::default()
    };
    for t_end in [0.5, 1.0] {
        check("Cylinder motion, no air", oil.clone(), t_end, |m, t| {
            [m.u, m.x, m.v] = motion(t);
        });
        check_within(
            "Cylinder motion, no air, input slopes",
            oil.clone(),
            t_end,
            slopes_of_the_motion,
            &TOLERANCES,
        );
    }
}

/// Beyond the cases: the pneumatic motor, whose efficiency blend switches with the sign
/// of the power and whose harmonic drive is stiff, at the same bound as the others, over one
/// whole period of its motion (2 s: the valves at 1 Hz, the shaft at 0.5 Hz). RODAS4 (its
/// integrator) measured worst 0.26 x the tolerance (H = 1e-2 s, 1e-9), with second-order valves
/// and hysteresis 0.48 x (H = 1e-4 s, 1e-9; 0.57 x at H = 1e-2 s before the error norm's scale
/// was computed as `rtol * (nominal + |x|)` instead of `rtol * nominal + rtol * |x|`, now 0.32 x
/// there: so much do the last bits move it); over the first quarter period, 0.43 x and 0.75 x.
/// Diffsol's ESDIRK34, its integrator before, ended 1.04 x off at 1e-6 and 4-6 x at 1e-9 over
/// that quarter (`GLOBAL_ERROR_METHOD=esdirk34 GLOBAL_ERROR_REPORT_ONLY=1`).
#[test]
fn pneumatic_motor_valves_modulating() {
    let inputs = |m: &mut Pm, t: f64| {
        [m.u_a, m.u_b, m.theta_out, m.omega_out] = pneumatic_motion(t);
        Vec::new()
    };
    check_within("PneumaticMotor", Pm::default(), 2.0, inputs, &TOLERANCES);
    // The second-order valves with hysteresis (more states moving, a rounded switch).
    check_within(
        "PneumaticMotor, second-order valves with hysteresis",
        Pm {
            valve_order: 2,
            hysteresis: 0.5,
            ..Pm::default()
        },
        2.0,
        inputs,
        &TOLERANCES,
    );
}

/// The same motion with the inputs given as (value, slope) at each communication point, as a
/// master with `fmi2SetRealInputDerivatives` gives them: the fast path then integrates with the
/// stages' `h d_i df/dt` term (df/du du/dt), which this checks against the reference driven the
/// same way, over the whole period. In its second half chamber B is drawn down to 3 kPa above
/// the vapour pressure (5 kPa absolute) and then refills, its pressure rising 8 MPa in 2 ms at
/// t = 0.81 s: with the error of a pressure measured against `nominal + |p|` (the default
/// magnitude) RODAS4 ended up to 1.7 x the tolerance off there at 1e-6 and 4-17 x at 1e-9,
/// because the refill carries a relative error of the absolute pressure forward grown about
/// 2e4 times; the cylinder's `error_magnitude` (the oil volume error, `dp/beta(p)`) is what
/// keeps it within the bound (docs/benchmark-history.md, "After bf92ffe").
/// Over the first half period too, whose smaller ranges make it the stricter check there.
#[test]
fn cylinder_valve_driven_motion_with_input_slopes() {
    for t_end in [0.5, 1.0] {
        check_within(
            "Cylinder motion, input slopes",
            Cyl::default(),
            t_end,
            slopes_of_the_motion,
            &TOLERANCES,
        );
    }
}

/// The cylinder's inputs as (value, slope) at each communication point.
fn slopes_of_the_motion(m: &mut Cyl, t: f64) -> Vec<InputPolynomial> {
    let (values, rates) = (motion(t), motion_rates(t));
    [m.u, m.x, m.v] = values;
    ramps(&[Cyl::VR_U, Cyl::VR_X, Cyl::VR_V], &values, &rates)
}

/// The loop the checks above measure is the FMU's own stepping: the model stepped through the
/// C ABI (`fmi2SetReal`, `fmi2SetRealInputDerivatives`, `fmi2DoStep`, `fmi2GetReal`, the
/// tolerance set as `solver.relativeTolerance`) ends every communication step in the same
/// states, to the last bit, as `run` with `integrate_in` at `instance_tolerance`: the cylinder
/// held and with input slopes over its whole period, and the PID under the bench's setpoint, at
/// the tolerances 1e-6 and 1e-9, H = 1e-3 s.
#[test]
fn the_measured_loop_is_the_fmus_own_stepping() {
    let h = 1e-3;
    for tol in [1e-6, 1e-9] {
        for slopes in [false, true] {
            let rates = |t: f64| slopes.then(|| motion_rates(t));
            same_states_through_the_abi(
                &format!("cylinder, tol {tol:e}, slopes {slopes}"),
                Cyl::default(),
                &[("solver.relativeTolerance", tol)],
                [Cyl::VR_U, Cyl::VR_X, Cyl::VR_V],
                motion,
                rates,
                h,
                1.0,
                tol,
            );
        }
        let params = [(Pid::VR_Y_MAX, 1e6), (Pid::VR_K, 2.0)];
        same_states_through_the_abi(
            &format!("PID, tol {tol:e}"),
            pid(&params),
            &[("yMax", 1e6), ("k", 2.0), ("solver.relativeTolerance", tol)],
            [Pid::VR_U_S, Pid::VR_U_M],
            |t| [setpoint(t), 0.1],
            |_| None,
            h,
            1.0,
            tol,
        );
    }
}

/// `model` stepped by `run` and the same model as an FMU (its parameters `params` by name)
/// through the C ABI, the inputs `vrs` at `values(t)` and, where `rates(t)` gives them, their
/// slopes: the states after every step the same to the last bit.
#[allow(clippy::too_many_arguments)]
fn same_states_through_the_abi<M: Model, const N: usize>(
    what: &str,
    model: M,
    params: &[(&str, f64)],
    vrs: [u32; N],
    values: impl Fn(f64) -> [f64; N],
    rates: impl Fn(f64) -> Option<[f64; N]>,
    h: f64,
    t_end: f64,
    tol: f64,
) {
    use exosim::fmi2::abi::fmi2Status::fmi2OK;
    use exosim::fmi2::export as x;
    let inputs = |m: &mut M, t: f64| {
        let v = values(t);
        for (&vr, &value) in vrs.iter().zip(&v) {
            m.set_real(vr, value);
        }
        rates(t).map_or_else(Vec::new, |r| ramps(&vrs, &v, &r))
    };
    let rtol = instance_tolerance::<M>(M::INTEGRATOR, tol);
    let mut ws = Workspace::new::<M>();
    let expected = run(model, h, t_end, &inputs, |m, t0, t1, first, d| {
        let interval = Interval::new(t0, t1, rtol).first_step(first).driven(d);
        integrate_in(M::INTEGRATOR, m, interval, &mut ws)
            .unwrap()
            .last_step
    });
    let f = common::Fmu::<M>::initialized(true, params, &[]);
    for (k, want) in expected.iter().enumerate() {
        let t = k as f64 * h;
        let v = values(t);
        let status = unsafe { x::set_real::<M>(f.c, vrs.as_ptr(), N, v.as_ptr()) };
        assert_eq!(status, fmi2OK, "{what}");
        if let Some(r) = rates(t) {
            let orders = [1; N];
            let status = unsafe {
                x::set_real_input_derivatives::<M>(
                    f.c,
                    vrs.as_ptr(),
                    N,
                    orders.as_ptr(),
                    r.as_ptr(),
                )
            };
            assert_eq!(status, fmi2OK, "{what}");
        }
        assert_eq!(f.step(t, h), fmi2OK, "{what}: {:?}", f.messages());
        let mut got = vec![0.0; M::N_STATES];
        let status =
            unsafe { x::get_real::<M>(f.c, M::STATE_VRS.as_ptr(), M::N_STATES, got.as_mut_ptr()) };
        assert_eq!(status, fmi2OK, "{what}");
        for (i, (&g, &w)) in got.iter().zip(want).enumerate() {
            assert_eq!(
                g.to_bits(),
                w.to_bits(),
                "{what}, step {k}, state {i}: the FMU {g:e}, the loop {w:e}"
            );
        }
    }
}
