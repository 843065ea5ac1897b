//! Cost of one co-simulation step of the PidController (H = 1 ms, inputs changed every step):
//! through the FMI 2.0 C ABI (fmi2SetReal + fmi2DoStep + fmi2GetReal, by function pointer, as a
//! host calls them) next to the same work done on the Rust model directly. The ratio is the
//! adapter's overhead. Run: `cargo bench --bench pid_step`.

use std::ffi::CString;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use exosim::fmi2::abi::*;
use exosim::fmi2::export as x;
use exosim::fmi2::{guid, DEFAULT_TOLERANCE};
use exosim::import::logger::LogSink;
use exosim::model::{solver, Model, ModelInterface};
use pid_controller::PidController as Pid;

const H: f64 = 1e-3;

fn setpoint(t: f64) -> f64 {
    (2.0 * std::f64::consts::PI * t).sin()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("pid_step_1ms");

    let mut model = Pid::default();
    model.set_real(Pid::VR_Y_MAX, 1e6);
    model.set_real(Pid::VR_K, 2.0);
    model.initialize(0.0).unwrap();
    let (mut t, mut first) = (0.0, 0.0);
    let rtol = DEFAULT_TOLERANCE * 1e-3;
    group.bench_function("rust_model_direct", |b| {
        b.iter(|| {
            model.u_s = setpoint(t);
            model.u_m = 0.1;
            let r = solver::integrate(&mut model, t, t + H, rtol, first).unwrap();
            first = r.last_step;
            t += H;
            model.calculate(t);
            black_box(model.y)
        })
    });

    let log = LogSink::new(false);
    let callbacks = log.callbacks();
    let g = CString::new(guid::<Pid>()).unwrap();
    let set_real: fmi2SetRealTYPE = x::set_real::<Pid>;
    let get_real: fmi2GetRealTYPE = x::get_real::<Pid>;
    let do_step: fmi2DoStepTYPE = x::do_step::<Pid>;
    unsafe {
        let comp = x::instantiate::<Pid>(c"bench".as_ptr(), 1, g.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
        assert!(!comp.is_null());
        x::setup_experiment::<Pid>(comp, 0, 0.0, 0.0, 0, 0.0);
        x::enter_initialization_mode::<Pid>(comp);
        set_real(comp, [Pid::VR_Y_MAX, Pid::VR_K].as_ptr(), 2, [1e6, 2.0].as_ptr());
        x::exit_initialization_mode::<Pid>(comp);
        let inputs = [Pid::VR_U_S, Pid::VR_U_M];
        let mut t = 0.0;
        let mut y = 0.0;
        group.bench_function("fmi2_c_abi", |b| {
            b.iter(|| {
                set_real(comp, inputs.as_ptr(), 2, [setpoint(t), 0.1].as_ptr());
                assert_eq!(do_step(comp, t, H, 1), fmi2Status::fmi2OK);
                t += H;
                get_real(comp, &Pid::VR_Y, 1, &mut y);
                black_box(y)
            })
        });
        x::free_instance::<Pid>(comp);
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
