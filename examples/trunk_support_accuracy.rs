//! Co-simulation error of the trunk-support system (seed 004) against its monolithic reference,
//! versus the communication step, for the Jacobi, Gauss-Seidel and iterative algorithms:
//! `cargo run --release --example trunk_support_accuracy` (after `exosim pack`). Prints, per
//! algorithm and step, the largest error of the exoskeleton torque, the muscle torque and a
//! unit's output torque, relative to each signal's range.

#[path = "../tests/common/trunk_support.rs"]
mod monolithic;

use std::path::Path;

use exosim::master::{self, Algorithm, Recorder, SystemOptions};
use monolithic::{TrunkSupport, SIGNALS};

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let ssp = root.join("dist/trunk_support.ssp");
    assert!(
        ssp.is_file(),
        "run `cargo run --release -p exosim-cli -- pack` first"
    );
    let stop = 8.0;
    let (_, rows) = TrunkSupport::new(&root.join("systems/trunk_support.ssd")).run(stop, 1e-5, 1);
    let reference: Vec<Vec<f64>> = (0..7)
        .map(|k| rows.iter().map(|r| r[k]).collect())
        .collect();
    let range: Vec<f64> = reference
        .iter()
        .map(|c| {
            c.iter().cloned().fold(f64::MIN, f64::max) - c.iter().cloned().fold(f64::MAX, f64::min)
        })
        .collect();
    println!("| algorithm | H [s] | exoskeleton torque | muscle torque | unit torque (left) |");
    println!("|---|---|---:|---:|---:|");
    for algorithm in ["jacobi", "gauss-seidel", "iterative"] {
        for h in [1e-4, 1e-3, 1e-2] {
            let mut system = master::load(&ssp, &SystemOptions::default()).unwrap();
            system.settings.algorithm = Algorithm::parse(algorithm).unwrap();
            system.settings.step_size = h;
            system.settings.stop_time = stop;
            let names: Vec<String> = SIGNALS.iter().map(|s| s.to_string()).collect();
            system.record(&names).unwrap();
            let mut rec = Recorder::default();
            let cells = match system.run(&mut [&mut rec]) {
                Ok(_) => {
                    let every = (h / 1e-5).round() as usize;
                    [1usize, 2, 3]
                        .iter()
                        .map(|&k| {
                            let col = rec.column(&names[k]).unwrap();
                            let e = col.iter().enumerate().fold(0.0f64, |m, (i, v)| {
                                m.max((v - reference[k][i * every]).abs())
                            });
                            format!("{:.3} %", 100.0 * e / range[k])
                        })
                        .collect::<Vec<_>>()
                        .join(" | ")
                }
                Err(e) => format!("failed: {e} | | "),
            };
            println!("| {algorithm} | {h:e} | {cells} |");
        }
    }
}
