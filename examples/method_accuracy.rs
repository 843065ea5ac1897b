//! Accuracy and cost of the fast path's RODAS4 and ROS4 and diffsol's stiff schemes inside 1 ms /
//! 10 ms communication steps, on the
//! two FMU models, at the same local tolerances (the fast path's schemes measuring the cylinder's
//! pressure errors with its own magnitudes, diffsol's with the default ones; the global-error side
//! is `tests/global_error.rs`).
//! Run: `cargo run --release --example method_accuracy`.
//!
//! HydraulicCylinder: valve and velocity steps on a 1e-2 s grid for 0.3 s; F at the grid points
//! against ESDIRK34 at rtol 1e-13 (error as a fraction of the peak force). PidController: the
//! derivative-kick case B, y(1) against the exact value.

use std::time::Instant;

use exosim::model::solver::{integrate_with, Interval, Method};
use exosim::model::{Model, ModelInterface};
use hydraulic_cylinder::HydraulicCylinder as Cyl;
use pid_controller::PidController as Pid;

fn grid(k: usize) -> (f64, f64) {
    let u = [0.3, -0.5, 0.8, 0.0, -0.2, 0.6, -0.9, 0.4, 0.1, -0.3][k % 10];
    let v = [0.0, 0.02, -0.01, 0.03, -0.02, 0.0, 0.01, -0.03, 0.02, 0.0][k % 10];
    (u, v)
}

/// F at the grid points, internal steps, wall time [s].
fn run_cylinder(method: Method, rtol: f64, h: f64) -> (Vec<f64>, usize, f64) {
    let mut m = Cyl {
        x: 0.025,
        p_a_start: 20e5,
        p_b_start: 30e5,
        ..Cyl::default()
    };
    m.initialize(0.0).unwrap();
    let (mut t, mut first, mut steps) = (0.0, 0.0, 0);
    let mut out = vec![];
    let clock = Instant::now();
    for k in 0..30 {
        (m.u, m.v) = grid(k);
        for _ in 0..((1e-2 / h).round() as usize) {
            let interval = Interval::new(t, t + h, rtol).first_step(first);
            let r = integrate_with(method, &mut m, interval).unwrap();
            first = r.last_step;
            steps += r.steps;
            t += h;
        }
        m.calculate(t);
        out.push(m.force);
    }
    (out, steps, clock.elapsed().as_secs_f64())
}

/// y(1) and internal steps for case B with 1 ms steps.
fn run_pid(method: Method, rtol: f64) -> (f64, usize) {
    let mut m = Pid::default();
    m.set_real(Pid::VR_U_M, 1.0);
    m.set_real(Pid::VR_K, 2.0);
    m.set_real(Pid::VR_Y_MAX, 1e6);
    m.initialize(0.0).unwrap();
    let (mut t, mut first, mut steps) = (0.0, 0.0, 0);
    for _ in 0..1000 {
        let interval = Interval::new(t, t + 1e-3, rtol).first_step(first);
        let r = integrate_with(method, &mut m, interval).unwrap();
        first = r.last_step;
        steps += r.steps;
        t += 1e-3;
    }
    m.calculate(t);
    (m.y, steps)
}

fn main() {
    let (reference, _, _) = run_cylinder(Method::Esdirk34, 1e-13, 1e-3);
    let peak = reference.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    for method in [
        Method::Rodas4,
        Method::Ros4,
        Method::Esdirk34,
        Method::TrBdf2,
        Method::Bdf,
    ] {
        for h in [1e-3, 1e-2] {
            for rtol in [1e-7, 1e-8, 1e-9] {
                let (f, steps, secs) = run_cylinder(method, rtol, h);
                let err = f
                    .iter()
                    .zip(&reference)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max)
                    / peak;
                println!(
                    "HydraulicCylinder {method:?} H {h:e} rtol {rtol:e}: error {err:.2e} of peak, \
                     {steps} internal steps, {:.1} ms",
                    secs * 1e3
                );
            }
        }
    }
    let exact = 2.0 * (-1.0 - 2.0 - 10.0 * (-100.0f64).exp());
    for method in [
        Method::Rodas4,
        Method::Ros4,
        Method::Esdirk34,
        Method::TrBdf2,
        Method::Bdf,
    ] {
        let (y, steps) = run_pid(method, 1e-9);
        println!(
            "PidController {method:?} rtol 1e-9: y(1) relative error {:.2e}, {steps} internal steps",
            (y - exact).abs() / exact.abs()
        );
    }
}
