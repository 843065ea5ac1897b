//! The co-simulation step of the `cs_step` bench's C ABI rows as a plain loop, for counting
//! instructions (criterion's timing loop would be counted too): set the inputs, `fmi2DoStep`
//! (H = 1 ms), read one output, `steps` times, through the FMU's exported C functions.
//!
//! ```text
//! cargo build --release --example step_probe
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/step_probe cylinder 20000
//! ```
//!
//! The instruction total over `steps` is the cost of one step (the instantiation, the input
//! tables of one period and the first steps' start-up amount to well under 1 % at 20 000
//! steps; about 1 % of `--calls-only`'s). Models: `pid`, `cylinder`,
//! `pneumatic`; `--slopes` hands the inputs' first derivatives over before each step
//! (`fmi2SetRealInputDerivatives`, PID and cylinder); `--calls-only` leaves `fmi2DoStep` out, so
//! what remains is the cost of the calls around the step (the inputs set, the output evaluated
//! and read). It also prints the wall time per step, which on a shared machine is only a rough
//! figure (the bench gives the timings).

use std::hint::black_box;
use std::time::Instant;

use exosim::fmi2::abi::*;
use exosim::fmi2::export as x;
use exosim::import::logger::LogSink;
use exosim::model::Model;
use hydraulic_cylinder::HydraulicCylinder as Cyl;
use pid_controller::PidController as Pid;
use pneumatic_motor::PneumaticMotor as Pm;

#[path = "../tests/common/motions.rs"]
#[allow(dead_code)]
mod motions;
use motions::{
    input_table, motion, motion_rates, next_row, pneumatic_motion, setpoint, setpoint_rate,
};
#[path = "../tests/common/cs_instance.rs"]
#[allow(dead_code)]
mod cs_instance;
use cs_instance::instance;

const H: f64 = 1e-3;

/// `steps` communication steps of `M` with the inputs `values(t)` (and their slopes `rates(t)`
/// when given); the last value of `output`.
fn run<M: Model, const N: usize>(
    params: &[(u32, f64)],
    inputs: [u32; N],
    values: impl Fn(f64) -> [f64; N],
    rates: Option<&dyn Fn(f64) -> [f64; N]>,
    output: u32,
    steps: usize,
    calls_only: bool,
) -> f64 {
    let log = LogSink::new(false);
    let orders = [1; N];
    let mut y = 0.0;
    // The inputs over one period of the motion, read from tables as in the bench.
    let values = input_table(values);
    let rates = rates.map(input_table);
    let mut k = 0;
    // SAFETY: the component comes from `instance` and is freed once, at the end; every pointer
    // handed over points at `N` (or 1) live values.
    unsafe {
        let c = instance::<M>(&log, params);
        let mut t = 0.0;
        for _ in 0..steps {
            let row = next_row(&mut k);
            x::set_real::<M>(c, inputs.as_ptr(), N, values[row].as_ptr());
            if let Some(rates) = &rates {
                let r = &rates[row];
                let status = x::set_real_input_derivatives::<M>(
                    c,
                    inputs.as_ptr(),
                    N,
                    orders.as_ptr(),
                    r.as_ptr(),
                );
                assert_eq!(status, fmi2Status::fmi2OK);
            }
            if !calls_only {
                assert_eq!(x::do_step::<M>(c, t, H, 1), fmi2Status::fmi2OK);
            }
            t += H;
            x::get_real::<M>(c, &output, 1, &mut y);
            black_box(y);
        }
        x::free_instance::<M>(c);
    }
    y
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let slopes = args.iter().any(|a| a == "--slopes");
    let calls_only = args.iter().any(|a| a == "--calls-only");
    let positional: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let usage = "usage: step_probe pid|cylinder|pneumatic [steps] [--slopes] [--calls-only]";
    let model = positional.first().map(|s| s.as_str()).expect(usage);
    let steps: usize = positional
        .get(1)
        .map(|s| s.parse().expect(usage))
        .unwrap_or(20_000);
    let clock = Instant::now();
    let y = match (model, slopes) {
        ("pid", _) => {
            let pid_rates = |t: f64| [setpoint_rate(t), 0.0];
            run::<Pid, 2>(
                &[(Pid::VR_Y_MAX, 1e6), (Pid::VR_K, 2.0)],
                [Pid::VR_U_S, Pid::VR_U_M],
                |t| [setpoint(t), 0.1],
                slopes.then_some(&pid_rates as &dyn Fn(f64) -> [f64; 2]),
                Pid::VR_Y,
                steps,
                calls_only,
            )
        }
        ("cylinder", _) => run::<Cyl, 3>(
            &[],
            [Cyl::VR_U, Cyl::VR_X, Cyl::VR_V],
            motion,
            slopes.then_some(&motion_rates as &dyn Fn(f64) -> [f64; 3]),
            Cyl::VR_FORCE,
            steps,
            calls_only,
        ),
        ("pneumatic", false) => run::<Pm, 4>(
            &[],
            [Pm::VR_U_A, Pm::VR_U_B, Pm::VR_THETA_OUT, Pm::VR_OMEGA_OUT],
            pneumatic_motion,
            None,
            Pm::VR_TAU,
            steps,
            calls_only,
        ),
        ("pneumatic", true) => panic!("--slopes is for pid and cylinder"),
        _ => panic!("{usage}"),
    };
    let per_step = clock.elapsed().as_secs_f64() / steps as f64;
    println!(
        "{model}{}{}: {steps} steps of 1 ms, last output {y:e}, {:.3} us per step (wall time)",
        if slopes { " with input slopes" } else { "" },
        if calls_only {
            ", the calls around fmi2DoStep only"
        } else {
            ""
        },
        per_step * 1e6
    );
}
