//! Per FMU-step overhead of the exosim master: a system of 1 and of 4 unconnected instances of the
//! C Dahlquist FMU (tests/fmus/Dahlquist, built by `tests/common/foreign.rs`), H = 1e-3, Jacobi.
//! One iteration is one `System::step()`: `fmi2DoStep` on every instance, then `fmi2GetReal` of
//! every recorded output (x of each instance) into the master's slots. The instances are
//! unconnected, as in the peers of `tests/crosscheck/bench_peers.py` (fmpy's FMU2Slave loop,
//! libcosimpy, the bare C loop of `tests/fmus/bench/bare_loop.c`), so every master does the same
//! FMI calls and the difference is the master's own bookkeeping.
//!
//! Before the criterion groups it prints, per instance count, one line in the peers' format from
//! a plain timed loop of 1e5 steps on fresh systems (best of 7):
//! `exosim instances=N steps=S ns_per_fmu_step=X`. With `--summary` it prints only those.
//! The criterion times are per macro step; divide by the instance count for ns per FMU-step
//! (the group's throughput is set to the instance count, so criterion also reports FMU-steps/s).
//!
//! Run: `cargo bench --bench master` (criterion and summary) or
//! `cargo bench --bench master -- --summary`; `ci/bench_master.sh` tabulates it with the peers.

#[path = "../tests/common/foreign.rs"]
mod foreign;

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

use criterion::{Criterion, Throughput};
use exosim::master::ssp::write_ssp;
use exosim::master::{Algorithm, System, SystemOptions};

const H: f64 = 1e-3;
const SUMMARY_STEPS: usize = 100_000;
const REPETITIONS: usize = 7;

/// An `.ssp` of `n` unconnected Dahlquist components `d0..d{n-1}` in `dir`.
fn system_file(dir: &Path, fmu: &Path, n: usize) -> PathBuf {
    let components: String = (0..n)
        .map(|i| {
            format!(
                r#"      <ssd:Component name="d{i}" source="resources/Dahlquist.fmu">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
"#
            )
        })
        .collect();
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="bench{n}"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon">
  <ssd:System name="bench">
    <ssd:Elements>
{components}    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"#
    );
    let out = dir.join(format!("dahlquist{n}.ssp"));
    write_ssp(&ssd, &[("resources/Dahlquist.fmu", fmu)], &out)
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
    out
}

/// The system of `ssp`, Jacobi with H = 1e-3, stop time far enough for `steps` steps, rate
/// constant `k` on every instance, initialised.
fn load(ssp: &Path, n: usize, steps: f64, k: f64) -> System {
    let mut system = System::from_ssp(ssp, &SystemOptions::default())
        .unwrap_or_else(|e| panic!("cannot load {}: {e}", ssp.display()));
    assert_eq!(system.components.len(), n);
    system.settings.algorithm = Algorithm::Jacobi;
    system.settings.step_size = H;
    system.settings.start_time = 0.0;
    system.settings.stop_time = (steps + 1.0) * H;
    for i in 0..n {
        system
            .set_start(&format!("d{i}.k"), &k.to_string())
            .unwrap();
    }
    system.initialize().unwrap();
    assert_eq!(
        system.recorded_names().len(),
        n,
        "one recorded x per instance"
    );
    system
}

/// Best of 7 plain loops of [`SUMMARY_STEPS`] steps on fresh systems (k = 1, as the peers).
fn summary(ssp: &Path, n: usize) {
    let mut best = f64::INFINITY;
    for _ in 0..REPETITIONS {
        let mut system = load(ssp, n, SUMMARY_STEPS as f64, 1.0);
        let t0 = Instant::now();
        for _ in 0..SUMMARY_STEPS {
            black_box(system.step().unwrap());
        }
        best = best.min(t0.elapsed().as_secs_f64());
        // x = (1 - 1e-3)^1e5 of every instance: the steps were done.
        let x = system.value("d0.x").unwrap();
        let expected = (1.0 - H).powi(SUMMARY_STEPS as i32);
        assert!(
            (x - expected).abs() <= 1e-9 * expected,
            "x = {x}, expected {expected}"
        );
    }
    println!(
        "exosim instances={n} steps={SUMMARY_STEPS} ns_per_fmu_step={:.1}",
        best * 1e9 / (SUMMARY_STEPS as f64 * n as f64)
    );
}

fn main() {
    let fmu = foreign::c_fmu("Dahlquist");
    let dir = tempfile::tempdir().unwrap();
    let systems: Vec<(usize, PathBuf)> = [1, 4]
        .into_iter()
        .map(|n| (n, system_file(dir.path(), &fmu, n)))
        .collect();
    for (n, ssp) in &systems {
        summary(ssp, *n);
    }
    if std::env::args().any(|a| a == "--summary") {
        return;
    }

    let mut criterion = Criterion::default().configure_from_args();
    let mut group = criterion.benchmark_group("master_jacobi_dahlquist_1ms");
    for (n, ssp) in &systems {
        // k = 0 keeps x = 1: criterion may take many millions of steps, and a decaying x would
        // reach subnormal numbers, whose arithmetic is slow (the FMI calls are the same).
        let mut system = load(ssp, *n, 1e12, 0.0);
        group.throughput(Throughput::Elements(*n as u64));
        group.bench_function(format!("{n}_instances"), |b| {
            b.iter(|| black_box(system.step().unwrap()))
        });
    }
    group.finish();
    criterion.final_summary();
}
