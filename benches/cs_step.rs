//! Cost of one co-simulation step (H = 1 ms, inputs changed every step):
//! - PidController through the FMI 2.0 C ABI (fmi2SetReal + fmi2DoStep + fmi2GetReal, called by
//!   function pointer as a host calls them) next to the same work on the Rust model directly: the
//!   ratio is the adapter's overhead; and the same steps on the PID's equations written inline
//!   ([`InlinePid`]), the cost of the fast path's scheme itself;
//! - HydraulicCylinder through the C ABI during a valve-driven motion, next to the PID;
//! - both again with the inputs' slopes handed over before each step
//!   (`fmi2SetRealInputDerivatives`, order 1, as the master does for an FMU that can interpolate
//!   its inputs), so that the FMU integrates ramps instead of held values;
//! - PneumaticMotor through the C ABI while both valves modulate and the body moves the output
//!   shaft (a trunk flexion-like motion of seed 004), and diffsol's three stiff schemes on it.
//! - HumanBody through the C ABI: the trunk configuration of seed 004 (all joints driven, hip
//!   flexion by a cycloid, hip actuator force changed every step) and the leg configuration
//!   (ankle driven, knee and hip free, held by PD torques computed from the outputs every step).
//!
//! - per model, each integrator on the Rust model, and diffsol's ESDIRK34 with its problem and
//!   solver built once and kept across communication steps (the FMU's diffsol path rebuilds
//!   them at every step).
//!
//! Before the timings it prints the internal integrator steps per communication step.
//! Run: `cargo bench --bench cs_step`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use exosim::fmi2::abi::*;
use exosim::fmi2::export as x;
use exosim::fmi2::{instance_tolerance, DEFAULT_TOLERANCE};
use exosim::import::logger::LogSink;
use exosim::model::solver::{self, Method};
use exosim::model::{Jacobian, Model, ModelInfo, ModelInterface};
use human_body::HumanBody as Body;
use hydraulic_cylinder::HydraulicCylinder as Cyl;
use pid_controller::PidController as Pid;
use pneumatic_motor::PneumaticMotor as Pm;
use serde::{Deserialize, Serialize};

#[path = "../tests/common/cs_instance.rs"]
mod cs_instance;
#[path = "../tests/common/motions.rs"]
mod motions;
use cs_instance::{instance, instance_with_ints};
use motions::{
    input_table, motion, motion_rates, next_row, pneumatic_motion, ramps, setpoint, setpoint_rate,
};

const H: f64 = 1e-3;

/// PD torques that hold the free knee and hip of the leg configuration near 0.3 / 0.2 rad:
/// outputs knee.q, knee.w, hip.q, hip.w in, inputs knee.tau_in, hip.tau_in out.
fn leg_torques(y: &[f64; 4]) -> [f64; 2] {
    [
        -1500.0 * (y[0] - 0.3) - 100.0 * y[1],
        -800.0 * (y[2] - 0.2) - 60.0 * y[3],
    ]
}

/// Integer parameters of the leg configuration: knee and hip free.
const LEG_INTS: [(u32, i32); 2] = [(Body::VR_KNEE_MODE, 2), (Body::VR_HIP_MODE, 2)];
/// Real parameters of the leg configuration: start pose, joint damping.
const LEG_REALS: [(u32, f64); 4] = [
    (Body::VR_KNEE_Q0, 0.3),
    (Body::VR_HIP_Q0, 0.2),
    (Body::VR_KNEE_DAMPING, 5.0),
    (Body::VR_HIP_DAMPING, 5.0),
];

/// The PidController's equations inside its limits at the bench's parameters (k = 2, Ti = 0.5 s,
/// Td = 0.1 s, Nd = 10, wp = 1, wd = 0), written out in a few operations: the same states and
/// steps as the PID's row, so that its row is the cost of the fast path's own machinery (ROS4's
/// stages, LU, error control and step loop) on a 2-state model whose evaluations cost almost
/// nothing.
#[derive(exosim::ModelInterface, Clone, Serialize, Deserialize)]
struct InlinePid {
    #[var(causality = "input", start = 0.0, description = "setpoint")]
    u_s: f64,
    #[var(causality = "input", start = 0.0, description = "measurement")]
    u_m: f64,
    #[var(causality = "output", description = "controller output")]
    y: f64,
    #[var(
        state,
        unit = "1",
        start = 0.0,
        initial = "exact",
        description = "integrator state"
    )]
    x_i: f64,
    #[var(
        state,
        unit = "1",
        start = 0.0,
        initial = "exact",
        description = "derivative filter state"
    )]
    x_d: f64,
}

impl Model for InlinePid {
    const INFO: ModelInfo = ModelInfo {
        name: "InlinePid",
        description: "the PID's equations inside its limits at the bench's parameters",
        equations: &[
            "der(x_i) = (u_s - u_m)/Ti",
            "der(x_d) = (-u_m - x_d)/T_f",
            "y = k*(u_s - u_m + x_i + (Td/T_f)*(-u_m - x_d))",
        ],
        default_experiment: (0.0, 1.0, 1e-3),
    };
    const INTEGRATOR: Method = Pid::INTEGRATOR;
    fn derivatives(&self, _t: f64, dx: &mut [f64]) {
        dx[0] = (self.u_s - self.u_m) * 2.0;
        dx[1] = (-self.u_m - self.x_d) * 100.0;
    }
    fn calculate(&mut self, _t: f64) {
        self.y = 2.0 * (self.u_s - self.u_m + self.x_i + 10.0 * (-self.u_m - self.x_d));
    }
    fn jacobian(&self, t: f64, jac: &mut Jacobian) -> bool {
        self.state_jacobian(t, jac);
        jac.set_row(2, &[2.0, -20.0, 2.0, -22.0]);
        true
    }
    // The state rows alone, as the PID's own override gives them.
    fn state_jacobian(&self, _t: f64, jac: &mut Jacobian) -> bool {
        jac.set_row(0, &[0.0, 0.0, 2.0, -2.0]);
        jac.set_row(1, &[0.0, -100.0, 0.0, -100.0]);
        true
    }
}

/// Times one communication step of `model`, a PID (or [`InlinePid`]), on the Rust model: the
/// setpoint from the bench's table handed over by `inputs(model, u_s)`, the output `output(model)`
/// evaluated after the step.
fn bench_pid_direct<M: Model>(
    group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
    name: &str,
    mut model: M,
    inputs: impl Fn(&mut M, f64),
    output: impl Fn(&M) -> f64,
) {
    let (mut t, mut first, mut k) = (0.0, 0.0, 0);
    let mut ws = solver::Workspace::new::<M>();
    let setpoints = input_table(|t| [setpoint(t)]);
    group.bench_function(name, |b| {
        b.iter(|| {
            inputs(&mut model, setpoints[next_row(&mut k)][0]);
            first = step_model(&mut model, t, first, &mut ws).last_step;
            t += H;
            model.calculate(t);
            black_box(output(&model))
        })
    });
}

/// Checks that [`InlinePid`] is the PidController `pid` (initialized here) over 1 s of the
/// bench's inputs: at every communication point the same internal steps, states, output and
/// Jacobian (rows der(x_i), der(x_d), y over columns x_i, x_d, u_s, u_m) to the last bit (both
/// evaluate the same operations in the same order at these parameters), so that the two rows do
/// the same integration work.
fn check_inline_pid(pid: &Pid) {
    let (mut a, mut b) = (pid.clone(), InlinePid::default());
    a.initialize(0.0).unwrap();
    let (mut wa, mut wb) = (
        solver::Workspace::new::<Pid>(),
        solver::Workspace::new::<InlinePid>(),
    );
    let (shape_a, shape_b) = (
        solver::jacobian_shape::<Pid>(),
        solver::jacobian_shape::<InlinePid>(),
    );
    let mut ja = Jacobian::zeros(shape_a.0, shape_a.1);
    let mut jb = Jacobian::zeros(shape_b.0, shape_b.1);
    let (mut t, mut first_a, mut first_b) = (0.0, 0.0, 0.0);
    for _ in 0..1000 {
        (a.u_s, a.u_m, b.u_s, b.u_m) = (setpoint(t), 0.1, setpoint(t), 0.1);
        let (ra, rb) = (
            step_model(&mut a, t, first_a, &mut wa),
            step_model(&mut b, t, first_b, &mut wb),
        );
        (first_a, first_b) = (ra.last_step, rb.last_step);
        t += H;
        a.calculate(t);
        b.calculate(t);
        assert_eq!(ra.steps, rb.steps, "internal steps before t = {t}");
        assert_eq!(
            (b.x_i, b.x_d, b.y),
            (a.x_i, a.x_d, a.y),
            "x_i, x_d, y at t = {t}"
        );
        assert!(a.jacobian(t, &mut ja) && b.jacobian(t, &mut jb));
        for r in 0..3 {
            for c in 0..4 {
                let (ours, theirs) = (jb.data[r * jb.cols + c], ja.data[r * ja.cols + c]);
                assert_eq!(ours, theirs, "Jacobian entry ({r}, {c}) at t = {t}");
            }
        }
    }
}

/// One communication step of the model itself, with the adapter's method and tolerance.
fn step_model<M: Model>(
    model: &mut M,
    t: f64,
    first: f64,
    ws: &mut solver::Workspace,
) -> solver::StepReport {
    step_with(M::INTEGRATOR, model, t, first, ws)
}

/// One communication step with a chosen method, at that method's local tolerance for the
/// default FMU tolerance.
fn step_with<M: Model>(
    method: Method,
    model: &mut M,
    t: f64,
    first: f64,
    ws: &mut solver::Workspace,
) -> solver::StepReport {
    let rtol = instance_tolerance::<M>(method, DEFAULT_TOLERANCE);
    let interval = solver::Interval::new(t, t + H, rtol).first_step(first);
    solver::integrate_in(method, model, interval, ws).unwrap()
}

/// Integrator work per communication step, averaged over 1 s of the motion.
#[derive(Clone, Copy, Debug, Default)]
struct Work {
    steps: f64,
    f_evals: f64,
    jacobians: f64,
    lus: f64,
}

impl std::fmt::Display for Work {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{:.2} internal steps, {:.1} derivative evaluations, {:.2} Jacobians, {:.2} LU \
             factorizations per 1 ms step",
            self.steps, self.f_evals, self.jacobians, self.lus
        )
    }
}

/// What the integrator does per communication step over 1 s, as `fmi2DoStep` runs it.
fn work<M: Model>(method: Method, model: M, inputs: impl FnMut(&mut M, f64)) -> Work {
    work_driven(method, model, inputs, |_| Vec::new())
}

/// [`work`] with the inputs `slopes(t)` returns following their first-order polynomials over
/// each step (as after `fmi2SetRealInputDerivatives`).
fn work_driven<M: Model>(
    method: Method,
    mut model: M,
    mut inputs: impl FnMut(&mut M, f64),
    slopes: impl Fn(f64) -> Vec<solver::InputPolynomial>,
) -> Work {
    model.initialize(0.0).unwrap();
    let mut ws = solver::Workspace::new::<M>();
    let rtol = instance_tolerance::<M>(method, DEFAULT_TOLERANCE);
    let (mut t, mut first, mut sum) = (0.0, 0.0, [0usize; 4]);
    for _ in 0..1000 {
        inputs(&mut model, t);
        let driven = slopes(t);
        let interval = solver::Interval::new(t, t + H, rtol)
            .first_step(first)
            .driven(&driven);
        let r = solver::integrate_in(method, &mut model, interval, &mut ws).unwrap();
        first = r.last_step;
        sum[0] += r.steps;
        sum[1] += r.f_evals;
        sum[2] += r.jacobian_evals;
        sum[3] += r.lu_factorizations;
        t += H;
    }
    let [steps, f_evals, jacobians, lus] = sum.map(|k| k as f64 / 1000.0);
    Work {
        steps,
        f_evals,
        jacobians,
        lus,
    }
}

/// Times one derivative evaluation, one Jacobian evaluation and one evaluation of the
/// Jacobian's state rows (what the integrator asks for) of `model`: the floor of a step's cost.
fn bench_floor<M: Model>(
    group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
    name: &str,
    model: &M,
) {
    let mut dx = vec![0.0; M::N_STATES];
    group.bench_function(format!("{name}_derivatives"), |b| {
        b.iter(|| {
            black_box(model).derivatives(black_box(0.1), &mut dx);
            black_box(dx[0])
        })
    });
    let (rows, cols) = solver::jacobian_shape::<M>();
    let mut jac = Jacobian::zeros(rows, cols);
    group.bench_function(format!("{name}_jacobian"), |b| {
        b.iter(|| {
            black_box(model).jacobian(black_box(0.1), &mut jac);
            black_box(jac.data[0])
        })
    });
    group.bench_function(format!("{name}_state_jacobian"), |b| {
        b.iter(|| {
            black_box(model).state_jacobian(black_box(0.1), &mut jac);
            black_box(jac.data[0])
        })
    });
}

/// Times set inputs + `fmi2DoStep` + get one output through the C function pointers of M; with
/// `rates`, the inputs' first derivatives `rates(t)` are set too (`fmi2SetRealInputDerivatives`,
/// order 1) before each step. Both come from an [`input_table`].
#[allow(clippy::too_many_arguments)]
fn bench_c_abi<M: Model, const N: usize>(
    group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
    name: &str,
    log: &LogSink,
    params: &[(u32, f64)],
    inputs: [u32; N],
    values: impl Fn(f64) -> [f64; N],
    rates: Option<&dyn Fn(f64) -> [f64; N]>,
    output: u32,
) {
    let set_real = x::set_real::<M>;
    let set_rates = x::set_real_input_derivatives::<M>;
    let get_real = x::get_real::<M>;
    let do_step = x::do_step::<M>;
    let orders = [1; N];
    let values = input_table(values);
    let rates = rates.map(input_table);
    unsafe {
        let comp = instance::<M>(log, params);
        let (mut t, mut y, mut k) = (0.0, 0.0, 0);
        group.bench_function(name, |b| {
            b.iter(|| {
                let row = next_row(&mut k);
                set_real(comp, inputs.as_ptr(), N, values[row].as_ptr());
                if let Some(rates) = &rates {
                    let r = &rates[row];
                    let status = set_rates(comp, inputs.as_ptr(), N, orders.as_ptr(), r.as_ptr());
                    assert_eq!(status, fmi2Status::fmi2OK);
                }
                assert_eq!(do_step(comp, t, H, 1), fmi2Status::fmi2OK);
                t += H;
                get_real(comp, &output, 1, &mut y);
                black_box(y)
            })
        });
        x::free_instance::<M>(comp);
    }
}

fn bench(c: &mut Criterion) {
    let mut pid = Pid::default();
    pid.set_real(Pid::VR_Y_MAX, 1e6);
    pid.set_real(Pid::VR_K, 2.0);
    let pid_inputs = |m: &mut Pid, t: f64| {
        m.u_s = setpoint(t);
        m.u_m = 0.1;
    };
    let cyl_inputs = |m: &mut Cyl, t: f64| [m.u, m.x, m.v] = motion(t);
    let pm_inputs =
        |m: &mut Pm, t: f64| [m.u_a, m.u_b, m.theta_out, m.omega_out] = pneumatic_motion(t);
    println!(
        "PidController ({:?}): {}",
        Pid::INTEGRATOR,
        work(Pid::INTEGRATOR, pid.clone(), pid_inputs)
    );
    let inline_inputs = |m: &mut InlinePid, t: f64| {
        m.u_s = setpoint(t);
        m.u_m = 0.1;
    };
    check_inline_pid(&pid);
    println!(
        "The PID's equations inline ({:?}): {}",
        InlinePid::INTEGRATOR,
        work(InlinePid::INTEGRATOR, InlinePid::default(), inline_inputs)
    );
    println!(
        "HydraulicCylinder ({:?}): {}",
        Cyl::INTEGRATOR,
        work(Cyl::INTEGRATOR, Cyl::default(), cyl_inputs)
    );
    let cyl_slopes = |t: f64| {
        ramps(
            &[Cyl::VR_U, Cyl::VR_X, Cyl::VR_V],
            &motion(t),
            &motion_rates(t),
        )
    };
    println!(
        "HydraulicCylinder with input slopes ({:?}): {}",
        Cyl::INTEGRATOR,
        work_driven(Cyl::INTEGRATOR, Cyl::default(), cyl_inputs, cyl_slopes)
    );
    let pid_slopes = |t: f64| ramps(&[Pid::VR_U_S], &[setpoint(t)], &[setpoint_rate(t)]);
    println!(
        "PidController with input slopes ({:?}): {}",
        Pid::INTEGRATOR,
        work_driven(Pid::INTEGRATOR, pid.clone(), pid_inputs, pid_slopes)
    );
    println!(
        "PneumaticMotor ({:?}): {}",
        Pm::INTEGRATOR,
        work(Pm::INTEGRATOR, Pm::default(), pm_inputs)
    );
    let n_trunk = work(Body::INTEGRATOR, Body::default(), |m, t| {
        m.hip_act_force = 100.0 * t.sin();
    });
    println!("HumanBody trunk ({:?}): {n_trunk}", Body::INTEGRATOR);
    let mut leg = Body::default();
    for (vr, v) in LEG_INTS {
        leg.set_integer(vr, v);
    }
    for (vr, v) in LEG_REALS {
        leg.set_real(vr, v);
    }
    let n_leg = work(Body::INTEGRATOR, leg, |m, t| {
        m.calculate(t);
        [m.knee_tau_in, m.hip_tau_in] = leg_torques(&[m.knee_q, m.knee_w, m.hip_q, m.hip_w]);
    });
    println!("HumanBody leg ({:?}): {n_leg}", Body::INTEGRATOR);

    // The floor: one derivative and one Jacobian evaluation, at a state of the bench's motions.
    let mut group = c.benchmark_group("floor");
    let mut m = pid.clone();
    m.initialize(0.0).unwrap();
    pid_inputs(&mut m, 0.1);
    bench_floor(&mut group, "pid", &m);
    let mut m = Cyl::default();
    m.initialize(0.0).unwrap();
    run_for(&mut m, 0.1, cyl_inputs);
    bench_floor(&mut group, "hydraulic", &m);
    let mut m = Pm::default();
    m.initialize(0.0).unwrap();
    run_for(&mut m, 0.1, pm_inputs);
    bench_floor(&mut group, "pneumatic", &m);
    group.finish();

    let mut group = c.benchmark_group("cs_step_1ms");
    let pid_proto = pid.clone();
    let mut model = pid;
    model.initialize(0.0).unwrap();
    bench_pid_direct(
        &mut group,
        "pid_rust_model_direct",
        model,
        |m, u_s| {
            (m.u_s, m.u_m) = (u_s, 0.1);
        },
        |m| m.y,
    );
    // The same steps on the PID's equations written inline: the fast path's own cost.
    bench_pid_direct(
        &mut group,
        "pid_inline_equations_direct",
        InlinePid::default(),
        |m, u_s| {
            (m.u_s, m.u_m) = (u_s, 0.1);
        },
        |m| m.y,
    );

    let log = LogSink::new(false);
    bench_c_abi::<Pid, 2>(
        &mut group,
        "pid_fmi2_c_abi",
        &log,
        &[(Pid::VR_Y_MAX, 1e6), (Pid::VR_K, 2.0)],
        [Pid::VR_U_S, Pid::VR_U_M],
        |t| [setpoint(t), 0.1],
        None,
        Pid::VR_Y,
    );
    bench_c_abi::<Cyl, 3>(
        &mut group,
        "hydraulic_fmi2_c_abi",
        &log,
        &[],
        [Cyl::VR_U, Cyl::VR_X, Cyl::VR_V],
        motion,
        None,
        Cyl::VR_FORCE,
    );
    let pid_rates = |t: f64| [setpoint_rate(t), 0.0];
    bench_c_abi::<Pid, 2>(
        &mut group,
        "pid_fmi2_c_abi_input_slopes",
        &log,
        &[(Pid::VR_Y_MAX, 1e6), (Pid::VR_K, 2.0)],
        [Pid::VR_U_S, Pid::VR_U_M],
        |t| [setpoint(t), 0.1],
        Some(&pid_rates),
        Pid::VR_Y,
    );
    bench_c_abi::<Cyl, 3>(
        &mut group,
        "hydraulic_fmi2_c_abi_input_slopes",
        &log,
        &[],
        [Cyl::VR_U, Cyl::VR_X, Cyl::VR_V],
        motion,
        Some(&motion_rates),
        Cyl::VR_FORCE,
    );
    bench_c_abi::<Pm, 4>(
        &mut group,
        "pneumatic_fmi2_c_abi",
        &log,
        &[],
        [Pm::VR_U_A, Pm::VR_U_B, Pm::VR_THETA_OUT, Pm::VR_OMEGA_OUT],
        pneumatic_motion,
        None,
        Pm::VR_TAU,
    );
    group.finish();

    // The integrator choice of the pneumatic motor (stiff through the harmonic drive and the
    // efficiency switch), as for the cylinder below.
    method_group(
        c,
        "pneumatic_method_1ms",
        "PneumaticMotor",
        &Pm::default(),
        pm_inputs,
        |m| m.phi,
    );

    // HumanBody: seed 004's trunk configuration and the free-leg configuration, through the ABI.
    let mut group = c.benchmark_group("human_body_1ms");
    unsafe {
        let (set_real, get_real, do_step) =
            (x::set_real::<Body>, x::get_real::<Body>, x::do_step::<Body>);
        let comp = instance_with_ints::<Body>(&log, &[], &[]);
        let (mut t, mut y) = (0.0f64, 0.0);
        group.bench_function("trunk_seed004_fmi2_c_abi", |b| {
            b.iter(|| {
                let f = 100.0 * t.sin();
                set_real(comp, &Body::VR_HIP_ACT_FORCE, 1, &f);
                assert_eq!(do_step(comp, t, H, 1), fmi2Status::fmi2OK);
                t += H;
                get_real(comp, &Body::VR_HIP_TAU_MUSCLE, 1, &mut y);
                black_box(y)
            })
        });
        x::free_instance::<Body>(comp);
        let comp = instance_with_ints::<Body>(&log, &LEG_INTS, &LEG_REALS);
        let outs = [
            Body::VR_KNEE_Q,
            Body::VR_KNEE_W,
            Body::VR_HIP_Q,
            Body::VR_HIP_W,
        ];
        let ins = [Body::VR_KNEE_TAU_IN, Body::VR_HIP_TAU_IN];
        let mut y = [0.0; 4];
        let mut t = 0.0;
        get_real(comp, outs.as_ptr(), 4, y.as_mut_ptr());
        group.bench_function("leg_free_knee_hip_fmi2_c_abi", |b| {
            b.iter(|| {
                set_real(comp, ins.as_ptr(), 2, leg_torques(&y).as_ptr());
                assert_eq!(do_step(comp, t, H, 1), fmi2Status::fmi2OK);
                t += H;
                get_real(comp, outs.as_ptr(), 4, y.as_mut_ptr());
                black_box(y[0])
            })
        });
        x::free_instance::<Body>(comp);
    }
    group.finish();

    // The method choice of src/model/solver.rs, on the stiff model: the fast path's RODAS4 and
    // ROS4 and diffsol's three stiff schemes restarted per communication step, each at its local
    // tolerance for the default FMU tolerance, same motion.
    method_group(
        c,
        "hydraulic_method_1ms",
        "HydraulicCylinder",
        &Cyl::default(),
        cyl_inputs,
        |m| m.p_a,
    );
    method_group(
        c,
        "pid_method_1ms",
        "PidController",
        &pid_proto,
        pid_inputs,
        |m| m.x_i,
    );
}

/// Integrates `model` over `t_end` in 1 ms steps with its own method.
fn run_for<M: Model>(model: &mut M, t_end: f64, inputs: impl Fn(&mut M, f64)) {
    let mut ws = solver::Workspace::new::<M>();
    let (mut t, mut first) = (0.0, 0.0);
    while t < t_end {
        inputs(model, t);
        first = step_model(model, t, first, &mut ws).last_step;
        t += H;
    }
}

/// Times one 1 ms step of `M` on the Rust model with each method, printing the work of each.
fn method_group<M: Model>(
    c: &mut Criterion,
    group_name: &str,
    name: &str,
    proto: &M,
    inputs: impl Fn(&mut M, f64) + Copy,
    probe: impl Fn(&M) -> f64,
) {
    let mut group = c.benchmark_group(group_name);
    for method in [
        Method::Rodas4,
        Method::Ros4,
        Method::Esdirk34,
        Method::TrBdf2,
        Method::Bdf,
    ] {
        println!(
            "{name} with {method:?}: {}",
            work(method, proto.clone(), inputs)
        );
        let mut model = proto.clone();
        model.initialize(0.0).unwrap();
        let mut ws = solver::Workspace::new::<M>();
        let (mut t, mut first) = (0.0, 0.0);
        group.bench_function(format!("{method:?}"), |b| {
            b.iter(|| {
                inputs(&mut model, t);
                first = step_with(method, &mut model, t, first, &mut ws).last_step;
                t += H;
                black_box(probe(&model))
            })
        });
    }
    diffsol_kept(&mut group, name, proto, inputs, probe);
    group.finish();
}

/// diffsol's ESDIRK34 with its problem and solver built once and kept across communication
/// steps (what the fast-stepping issue asked to measure before writing RODAS4; the FMU path
/// builds them afresh at every step): between steps the inputs change on the shared model, the
/// derivative the solver keeps for its explicit first stage is refreshed and the stop time set
/// at the next communication point. Same local tolerance as the ESDIRK34 row; after 1 s its
/// probe must be within 1e-6 (relative) of RODAS4's at 1e-12.
fn diffsol_kept<M: Model>(
    group: &mut criterion::BenchmarkGroup<criterion::measurement::WallTime>,
    name: &str,
    proto: &M,
    inputs: impl Fn(&mut M, f64) + Copy,
    probe: impl Fn(&M) -> f64,
) {
    use diffsol::{
        NalgebraLU, NalgebraMat, OdeBuilder, OdeSolverConfig, OdeSolverMethod, OdeSolverStopReason,
        Vector as _,
    };
    use std::cell::{Cell, RefCell};
    let n = M::N_STATES;
    let mut start = proto.clone();
    start.initialize(0.0).unwrap();
    let mut x0 = vec![0.0; n];
    start.get_states(&mut x0);
    let rtol = instance_tolerance::<M>(Method::Esdirk34, DEFAULT_TOLERANCE);
    let atol: Vec<f64> = M::STATE_VRS
        .iter()
        .map(|&vr| rtol * M::VARIABLES[vr as usize].nominal_or_one())
        .collect();
    let (rows, cols) = solver::jacobian_shape::<M>();
    // The model (inputs set on it between steps), its Jacobian and the point it was taken at.
    let shared = RefCell::new((start, Jacobian::zeros(rows, cols), f64::NAN, vec![0.0; n]));
    let f_evals = Cell::new(0usize);
    let rhs = |x: &[f64], _p: &[f64], t: f64, y: &mut [f64]| {
        let mut s = shared.borrow_mut();
        s.0.set_states(x);
        s.0.derivatives(t, y);
        f_evals.set(f_evals.get() + 1);
    };
    let jac_v = |x: &[f64], _p: &[f64], t: f64, v: &[f64], y: &mut [f64]| {
        let mut guard = shared.borrow_mut();
        let (m, jac, at_t, at_x) = &mut *guard;
        if *at_t != t || at_x.as_slice() != x {
            m.set_states(x);
            m.state_jacobian(t, jac);
            at_x.copy_from_slice(x);
            *at_t = t;
        }
        jac.state_block_times(v, y);
    };
    let init = x0.clone();
    let problem = OdeBuilder::<NalgebraMat<f64>>::new()
        .t0(0.0)
        .h0(1e-5)
        .rtol(rtol)
        .atol(atol)
        .rhs_implicit(rhs, jac_v)
        .init(move |_p, _t, y| y.copy_from_slice(&init), n)
        .build()
        .unwrap();
    let mut ode = problem.esdirk34::<NalgebraLU<f64>>().unwrap();
    // The step limit counts over the solver's life, which here is the whole run.
    *ode.config_mut().as_base_mut().maximum_number_timesteps = usize::MAX;
    let mut dy = vec![0.0; n];
    let internal_steps = Cell::new(0usize);
    let mut step = |t: f64| -> f64 {
        {
            let mut s = shared.borrow_mut();
            inputs(&mut s.0, t);
            // The inputs jumped: the kept derivative at the step's start is stale.
            let y = ode.state().y.clone_as_vec();
            s.0.set_states(&y);
            s.0.derivatives(t, &mut dy);
            f_evals.set(f_evals.get() + 1);
            s.2 = f64::NAN;
        }
        let state = ode.state_mut();
        for (i, d) in dy.iter().enumerate() {
            state.dy[i] = *d;
        }
        ode.set_stop_time(t + H).unwrap();
        loop {
            internal_steps.set(internal_steps.get() + 1);
            if matches!(ode.step().unwrap(), OdeSolverStopReason::TstopReached) {
                break;
            }
        }
        let mut s = shared.borrow_mut();
        let y = ode.state().y.clone_as_vec();
        s.0.set_states(&y);
        probe(&s.0)
    };
    let steps_before = 1000;
    let mut kept_probe = 0.0;
    for i in 0..steps_before {
        kept_probe = step(i as f64 * H);
    }
    // The same 1 s by the FMU's own path at a tight tolerance, to show the kept solver is right.
    let mut reference = proto.clone();
    reference.initialize(0.0).unwrap();
    let (mut ws, mut first) = (solver::Workspace::new::<M>(), 0.0);
    for i in 0..steps_before {
        let t = i as f64 * H;
        inputs(&mut reference, t);
        let interval = solver::Interval::new(t, t + H, 1e-12).first_step(first);
        let r = solver::integrate_in(Method::Rodas4, &mut reference, interval, &mut ws).unwrap();
        first = r.last_step;
    }
    let taken = internal_steps.get();
    let (kept, tight) = (kept_probe, probe(&reference));
    assert!(
        (kept - tight).abs() <= 1e-6 * tight.abs().max(1e-300),
        "{name}: diffsol kept ends at {kept}, RODAS4 at 1e-12 at {tight}"
    );
    println!(
        "{name} with Esdirk34, problem and solver kept: {:.2} internal steps, {:.1} derivative \
         evaluations per 1 ms step (first 1 s); probe at 1 s {kept_probe:.9e} (RODAS4 at 1e-12: \
         {tight:.9e})",
        taken as f64 / steps_before as f64,
        f_evals.get() as f64 / steps_before as f64,
    );
    let mut t = steps_before as f64 * H;
    group.bench_function("Esdirk34_kept", |b| {
        b.iter(|| {
            let y = step(t);
            t += H;
            black_box(y)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
