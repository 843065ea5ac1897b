//! Co-simulation error of the squat system (seed 000) against its monolithic reference, versus
//! the communication step, for the Jacobi, Gauss-Seidel and iterative algorithms (the last also
//! with Hermite coupling):
//! `cargo run --release --example squat_hydraulic_accuracy` (after `exosim pack`). Prints, per
//! algorithm and step, the largest error of the three actuator forces over the first 2 s,
//! relative to each force's range (the largest of the three), and of the knee angle.

#[path = "../tests/common/squat_hydraulic.rs"]
mod monolithic;

use std::path::Path;

use exosim::master::{self, Algorithm, Recorder, SystemOptions};
use monolithic::{Squat, SIGNALS};

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ssp = root.join("dist/squat_hydraulic.ssp");
    assert!(
        ssp.is_file(),
        "run `cargo run --release -p exosim-cli -- pack` first"
    );
    let stop = 2.0;
    let dt = 1e-4;
    let (_, rows) = Squat::new(&root.join("systems/squat_hydraulic.ssd")).run_stiff(stop, dt, 1e-9);
    let reference: Vec<Vec<f64>> = (0..9)
        .map(|k| rows.iter().map(|r| r[k]).collect())
        .collect();
    let range = |c: &[f64]| {
        c.iter().cloned().fold(f64::MIN, f64::max) - c.iter().cloned().fold(f64::MAX, f64::min)
    };
    println!("| algorithm | H [s] | forces F1-F3 (largest) | knee angle |");
    println!("|---|---|---:|---:|");
    for algorithm in ["jacobi", "gauss-seidel", "iterative", "iterative+hermite"] {
        for h in [1e-4, 1e-3, 1e-2] {
            let mut system = master::load(&ssp, &SystemOptions::default()).unwrap();
            let (name, hermite) = match algorithm.split_once('+') {
                Some((name, _)) => (name, true),
                None => (algorithm, false),
            };
            system.settings.algorithm = Algorithm::parse(name).unwrap();
            system.settings.hermite_coupling = hermite;
            system.settings.step_size = h;
            system.settings.stop_time = stop;
            let names: Vec<String> = SIGNALS.iter().map(|s| s.to_string()).collect();
            system.record(&names).unwrap();
            let mut rec = Recorder::default();
            let cells = match system.run(&mut [&mut rec]) {
                Ok(_) => {
                    let every = (h / dt).round() as usize;
                    let err = |k: usize| {
                        let col = rec.column(&names[k]).unwrap();
                        let e = col.iter().enumerate().fold(0.0f64, |m, (i, v)| {
                            m.max((v - reference[k][i * every]).abs())
                        });
                        e / range(&reference[k])
                    };
                    let forces = (0..3).map(err).fold(0.0f64, f64::max);
                    format!("{:.3} % | {:.3} %", 100.0 * forces, 100.0 * err(7))
                }
                Err(e) => format!("failed: {e} |"),
            };
            println!("| {algorithm} | {h:e} | {cells} |");
        }
    }
}
