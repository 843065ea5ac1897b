//! Seed 004's trunk-support system (systems/trunk_support.ssd) co-simulated by exosim from the
//! packed FMUs (dist/trunk_support.ssp, written by `exosim pack`, which ci/test.sh runs first)
//! against the monolithic reference of the same Rust models (tests/common/trunk_support.rs).

#[path = "common/trunk_support.rs"]
mod monolithic;

use std::path::{Path, PathBuf};

use exosim::master::{self, Algorithm, Recorder, SystemOptions};
use monolithic::{TrunkSupport, SIGNALS};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn packed_system() -> PathBuf {
    let p = root().join("dist/trunk_support.ssp");
    assert!(
        p.is_file(),
        "{} is missing: run `cargo run --release -p exosim-cli -- pack` first (ci/test.sh does)",
        p.display()
    );
    p
}

/// exosim's run of the packed system: (times, one column per signal of `SIGNALS`).
pub fn cosimulate(algorithm: Algorithm, h: f64, stop: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut system = master::load(&packed_system(), &SystemOptions::default()).unwrap();
    system.settings.algorithm = algorithm;
    system.settings.step_size = h;
    system.settings.stop_time = stop;
    let names: Vec<String> = SIGNALS.iter().map(|s| s.to_string()).collect();
    system.record(&names).unwrap();
    let mut rec = Recorder::default();
    system.run(&mut [&mut rec]).unwrap();
    let cols = names.iter().map(|n| rec.column(n).unwrap()).collect();
    (rec.time, cols)
}

/// Largest |a - b| over the common 1 ms grid, relative to b's range, per signal.
fn errors(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<f64> {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let (lo, hi) = y
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
            let d = x
                .iter()
                .zip(y)
                .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
            d / (hi - lo)
        })
        .collect()
}

fn columns(rows: &[[f64; 7]]) -> Vec<Vec<f64>> {
    (0..7)
        .map(|k| rows.iter().map(|r| r[k]).collect())
        .collect()
}

#[test]
fn gauss_seidel_at_1ms_matches_the_monolithic_reference_within_1_percent() {
    // The reference is converged: RK4 at 2e-5 s and 1e-5 s agree within 1e-6 of each range
    // (measured 5e-9).
    let ssd = root().join("systems/trunk_support.ssd");
    let stop = 8.0;
    let (t_ref, fine) = TrunkSupport::new(&ssd).run(stop, 1e-5, 100);
    let (_, coarse) = TrunkSupport::new(&ssd).run(stop, 2e-5, 50);
    let (fine, coarse) = (columns(&fine), columns(&coarse));
    let conv = errors(&coarse, &fine);
    println!("reference RK4 2e-5 vs 1e-5 s: {conv:?}");
    assert!(conv.iter().all(|&e| e <= 1e-6), "{conv:?}");

    let (t, cosim) = cosimulate(Algorithm::GaussSeidel, 1e-3, stop);
    assert_eq!(t.len(), t_ref.len());
    assert!(t.iter().zip(&t_ref).all(|(a, b)| (a - b).abs() < 1e-9));
    let err = errors(&cosim, &fine);
    for (name, e) in SIGNALS.iter().zip(&err) {
        println!(
            "Gauss-Seidel H = 1 ms vs monolithic, {name}: {:.3} % of its range",
            100.0 * e
        );
    }
    // The exoskeleton, muscle and unit torques and the valve voltages within 1 % of their range
    // (measured 0.17 %, 0.07 %, 0.08 %, 0.19 %; the required torque is the driven body's own, a
    // function of time only).
    assert!(err[1..].iter().all(|&e| e <= 0.01), "{err:?}");
}
