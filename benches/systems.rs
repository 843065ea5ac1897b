//! Real-time factor of the exoskeleton systems at H = 1 ms, beside the monolithic reference of
//! the same run (the same Rust models as one ODE, tests/common/trunk_support.rs, RK4 at 1e-5 s,
//! the step its convergence check uses), so the cost of FMI plus the master is visible. Plain
//! timed runs, best of 3, on the packed system (`exosim pack` first): load, initialise and run
//! 8 s of trunk_support with Gauss-Seidel, recording the seven compared signals.
//!
//! The same for squat_hydraulic (5 s, the .ssd's iterative scheme and Gauss-Seidel at 1 ms)
//! beside its monolithic reference (ESDIRK34 at rtol 1e-9, restarted every 1 ms).
//!
//! Run: `cargo bench --bench systems`.

#[path = "../tests/common/trunk_support.rs"]
mod monolithic;
#[path = "../tests/common/squat_hydraulic.rs"]
mod squat;

use std::path::Path;
use std::time::Instant;

use exosim::master::{self, Algorithm, Recorder, SystemOptions};
use monolithic::{TrunkSupport, SIGNALS};

const REPETITIONS: usize = 3;
const STOP: f64 = 8.0;

fn best(mut f: impl FnMut()) -> f64 {
    (0..REPETITIONS)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::MAX, f64::min)
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ssp = root.join("dist/trunk_support.ssp");
    assert!(
        ssp.is_file(),
        "run `cargo run --release -p exosim-cli -- pack` first"
    );
    let names: Vec<String> = SIGNALS.iter().map(|s| s.to_string()).collect();
    let cosim = |algorithm: Algorithm| {
        best(|| {
            let mut system = master::load(&ssp, &SystemOptions::default()).unwrap();
            system.settings.algorithm = algorithm;
            system.settings.step_size = 1e-3;
            system.settings.stop_time = STOP;
            system.record(&names).unwrap();
            let mut rec = Recorder::default();
            system.run(&mut [&mut rec]).unwrap();
            assert_eq!(rec.time.len(), 8001);
        })
    };
    let gs = cosim(Algorithm::GaussSeidel);
    let jacobi = cosim(Algorithm::Jacobi);
    let ssd = root.join("systems/trunk_support.ssd");
    let reference = best(|| {
        let (t, _) = TrunkSupport::new(&ssd).run(STOP, 1e-5, 100);
        assert_eq!(t.len(), 8001);
    });
    let coarse = best(|| {
        let (t, _) = TrunkSupport::new(&ssd).run(STOP, 1e-4, 10);
        assert_eq!(t.len(), 8001);
    });
    // How far the coarse monolithic run is from the reference (largest error of the exoskeleton
    // torque relative to its range), so its time is read with its accuracy.
    let (_, fine) = TrunkSupport::new(&ssd).run(STOP, 1e-5, 100);
    let (_, rough) = TrunkSupport::new(&ssd).run(STOP, 1e-4, 10);
    let col = |rows: &[[f64; 7]]| rows.iter().map(|r| r[1]).collect::<Vec<f64>>();
    let (a, b) = (col(&fine), col(&rough));
    let range =
        a.iter().cloned().fold(f64::MIN, f64::max) - a.iter().cloned().fold(f64::MAX, f64::min);
    let err = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / range;
    println!("monolithic RK4 1e-4 s: exoskeleton torque within {:.2e} of its range of the 1e-5 s reference", err);
    println!("| trunk_support, 8 s simulated | wall time | real-time factor (wall/simulated) | ratio to Gauss-Seidel |");
    println!("|---|---:|---:|---:|");
    for (label, t) in [
        ("exosim, Gauss-Seidel, H = 1 ms (5 FMUs)", gs),
        ("exosim, Jacobi, H = 1 ms", jacobi),
        ("monolithic reference, RK4 1e-5 s", reference),
        ("monolithic, RK4 1e-4 s", coarse),
    ] {
        println!("| {label} | {:.3} s | {:.4} | {:.2} |", t, t / STOP, t / gs);
    }

    let ssp = root.join("dist/squat_hydraulic.ssp");
    let stop = 5.0;
    let names: Vec<String> = squat::SIGNALS.iter().map(|s| s.to_string()).collect();
    let cosim = |algorithm: Algorithm| {
        best(|| {
            let mut system = master::load(&ssp, &SystemOptions::default()).unwrap();
            system.settings.algorithm = algorithm;
            system.settings.stop_time = stop;
            system.record(&names).unwrap();
            let mut rec = Recorder::default();
            system.run(&mut [&mut rec]).unwrap();
            assert_eq!(rec.time.len(), 5001);
        })
    };
    let iterative = cosim(Algorithm::parse("iterative").unwrap());
    let gs = cosim(Algorithm::GaussSeidel);
    let ssd = root.join("systems/squat_hydraulic.ssd");
    let reference = best(|| {
        let (t, _) = squat::Squat::new(&ssd).run_stiff(stop, 1e-3, 1e-9);
        assert_eq!(t.len(), 5001);
    });
    println!();
    println!("| squat_hydraulic, 5 s simulated | wall time | real-time factor (wall/simulated) | ratio to iterative |");
    println!("|---|---:|---:|---:|");
    for (label, t) in [
        ("exosim, iterative, H = 1 ms (8 FMUs)", iterative),
        ("exosim, Gauss-Seidel, H = 1 ms", gs),
        ("monolithic reference, ESDIRK34 rtol 1e-9", reference),
    ] {
        println!(
            "| {label} | {:.3} s | {:.4} | {:.2} |",
            t,
            t / stop,
            t / iterative
        );
    }
}
