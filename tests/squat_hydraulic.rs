//! Seed 000's squat-to-stand system (systems/squat_hydraulic.ssd) co-simulated by exosim from the
//! packed FMUs (dist/squat_hydraulic.ssp, written by `exosim pack`, which ci/test.sh runs first):
//! the seed's consistency check (actuator forces equal the quasi-static forces of inverse
//! dynamics where the motion is at rest), the statics against a hand formula, the strokes, and
//! the peak forces and pressures.

use std::path::{Path, PathBuf};

use exosim::master::ssp::{ParameterValue, SystemStructure};
use exosim::master::{self, Recorder, SystemOptions};
use exosim::model::{Model, ModelInterface};
use human_body::{joint_mode, motion_law, HumanBody};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn packed_system() -> PathBuf {
    let p = root().join("dist/squat_hydraulic.ssp");
    assert!(
        p.is_file(),
        "{} is missing: run `cargo run --release -p exosim-cli -- pack` first (ci/test.sh does)",
        p.display()
    );
    p
}

fn decl() -> SystemStructure {
    let ssd = root().join("systems/squat_hydraulic.ssd");
    let text = std::fs::read_to_string(&ssd).unwrap();
    SystemStructure::parse(&text, &ssd, ssd.parent().unwrap()).unwrap()
}

fn param(decl: &SystemStructure, component: &str, name: &str) -> ParameterValue {
    let c = decl
        .components
        .iter()
        .find(|c| c.name == component)
        .unwrap();
    c.parameters
        .iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| panic!("{component}.{name} not bound"))
        .value
        .clone()
}

/// A HumanBody with the .ssd's `body` parameters, every joint driven by the Input law at `q`
/// (ankle, knee, hip) and at rest, evaluated.
fn body_at(decl: &SystemStructure, q: [f64; 3]) -> HumanBody {
    let mut b = HumanBody::default();
    let c = decl.components.iter().find(|c| c.name == "body").unwrap();
    for p in &c.parameters {
        let vr = HumanBody::VARIABLES
            .iter()
            .find(|v| v.name == p.name)
            .unwrap()
            .value_reference;
        match &p.value {
            ParameterValue::Real(x) => assert!(b.set_real(vr, *x)),
            ParameterValue::Integer(x) => assert!(b.set_integer(vr, *x as i32)),
            ParameterValue::Boolean(x) => assert!(b.set_boolean(vr, *x)),
            other => panic!("{other:?}"),
        }
    }
    let driven = joint_mode::DRIVEN;
    (b.ankle_mode, b.knee_mode, b.hip_mode) = (driven, driven, driven);
    let input = motion_law::INPUT;
    (b.ankle_law, b.knee_law, b.hip_law) = (input, input, input);
    b.validate().unwrap();
    b.initialize(0.0).unwrap();
    (b.ankle_q_in, b.knee_q_in, b.hip_q_in) = (q[0], q[1], q[2]);
    b.calculate(0.0);
    b
}

/// The quasi-static torques G(q) divided by the moment arms: the actuator forces (hip, knee,
/// ankle) that hold pose `q` (ankle, knee, hip).
fn quasi_static_forces(decl: &SystemStructure, q: [f64; 3]) -> [f64; 3] {
    let b = body_at(decl, q);
    [
        b.hip_tau / b.hip_act_arm,
        b.knee_tau / b.knee_act_arm,
        b.ankle_tau / b.ankle_act_arm,
    ]
}

#[test]
fn forces_equal_the_quasi_static_forces_at_rest_and_strokes_stay_inside() {
    let decl = decl();
    let mut system = master::load(&packed_system(), &SystemOptions::default()).unwrap();
    let names: Vec<String> = [
        "body.ankle.q",
        "body.knee.q",
        "body.hip.q",
        "body.ankle.w",
        "body.knee.w",
        "body.hip.w",
        "cyl1.F",
        "cyl2.F",
        "cyl3.F",
        "cyl1.x",
        "cyl2.x",
        "cyl3.x",
        "cyl1.p_A",
        "cyl2.p_A",
        "cyl3.p_A",
        "cyl1.p_B",
        "cyl2.p_B",
        "cyl3.p_B",
        "reference.ankle.q",
        "reference.knee.q",
        "reference.hip.q",
        "reference.ankle.tau",
        "reference.knee.tau",
        "reference.hip.tau",
        "reference.hipAct.arm",
        "reference.kneeAct.arm",
        "reference.ankleAct.arm",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    system.record(&names).unwrap();
    let mut rec = Recorder::default();
    system.run(&mut [&mut rec]).unwrap();
    let col = |n: &str| rec.column(n).unwrap();
    let last = rec.time.len() - 1;
    let pose = |prefix: &str, k: usize| {
        ["ankle", "knee", "hip"].map(|j| col(&format!("{prefix}.{j}.q"))[k])
    };
    let forces = |k: usize| [1, 2, 3].map(|n| col(&format!("cyl{n}.F"))[k]);
    // The seed's consistency check: at the start (squat, at rest) and at the end (standing, 4 s
    // after the rise, at rest: every joint slower than 1e-4 rad/s) the actuator forces equal the
    // quasi-static forces at the same pose within 1 % (measured: start 1e-9, the start pressures
    // being computed from the same statics; end 1.1e-5 at most).
    for j in ["ankle", "knee", "hip"] {
        let w = col(&format!("body.{j}.w"))[last];
        assert!(w.abs() < 1e-4, "{j} still moves at {w} rad/s");
    }
    for (label, k) in [("start", 0), ("end", last)] {
        let (f, qs) = (forces(k), quasi_static_forces(&decl, pose("body", k)));
        for (i, name) in ["F1 (hip)", "F2 (knee)", "F3 (ankle)"].iter().enumerate() {
            let rel = (f[i] - qs[i]).abs() / qs[i].abs();
            println!(
                "{label} {name}: {:.2} N, quasi-static {:.2} N ({:.2e})",
                f[i], qs[i], rel
            );
            assert!(
                rel <= 0.01,
                "{label} {name}: {} vs quasi-static {}",
                f[i],
                qs[i]
            );
        }
    }
    // The reference body's inverse dynamics (driven by the law) equals the statics where the law
    // is at rest, at t = 0 and from t = 1 s on (1e-9): the dynamic and the static analysis agree
    // at both ends of the motion, as the seed checks its model.
    let f_ref = |k: usize| {
        [
            ("hip", "hipAct"),
            ("knee", "kneeAct"),
            ("ankle", "ankleAct"),
        ]
        .map(|(j, a)| col(&format!("reference.{j}.tau"))[k] / col(&format!("reference.{a}.arm"))[k])
    };
    let k_end = ((1.0 - rec.time[0]) / (rec.time[1] - rec.time[0])).round() as usize;
    for k in [0, k_end, last] {
        let (dynamic, statics) = (f_ref(k), quasi_static_forces(&decl, pose("reference", k)));
        for i in 0..3 {
            assert!(
                (dynamic[i] - statics[i]).abs() <= 1e-9 * statics[i].abs(),
                "t = {}: inverse dynamics {dynamic:?} vs statics {statics:?}",
                rec.time[k]
            );
        }
    }
    // The statics against a hand formula at the end pose: the hip holds the HAT alone,
    // tau_hip = -(m c)_HAT g sin(HAT angle from vertical), HAT angle = ankle - knee + hip.
    let q = pose("body", last);
    let b = body_at(&decl, q);
    let moment = b.hat_m * b.hat_c + b.hat_m_exo * b.hat_c_exo;
    let hand = -moment * b.g * (q[0] - q[1] + q[2]).sin();
    println!(
        "hip static torque at the end: {:.4} N m, hand formula {hand:.4} N m",
        b.hip_tau
    );
    assert!((b.hip_tau - hand).abs() <= 1e-9 * hand.abs());
    // The intended motion's peak forces (the reference's inverse dynamics) beside the run's.
    for (i, name) in ["F1 (hip)", "F2 (knee)", "F3 (ankle)"].iter().enumerate() {
        let intended = (0..=last).map(|k| f_ref(k)[i].abs()).fold(0.0f64, f64::max);
        let run = (0..=last)
            .map(|k| forces(k)[i].abs())
            .fold(0.0f64, f64::max);
        println!(
            "{name}: peak force of the intended motion {intended:.0} N, of the run {run:.0} N"
        );
    }
    // The end pose is the standing pose within 1 deg (the P loops hold the leakage with a small
    // offset), and the motion followed the reference within 10 deg (measured 9.2, the knee).
    for j in ["ankle", "knee", "hip"] {
        let (q, r) = (
            col(&format!("body.{j}.q")),
            col(&format!("reference.{j}.q")),
        );
        let worst = q
            .iter()
            .zip(&r)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        println!(
            "{j}: largest tracking error {:.2} deg, final {:.3} deg",
            worst.to_degrees(),
            (q[last] - r[last]).to_degrees()
        );
        assert!((q[last] - r[last]).abs() < 1f64.to_radians());
        assert!(worst < 10f64.to_radians());
    }
    // Strokes: every rod stays at least 5 mm from both stops; pressures reported.
    for n in 1..=3 {
        let ParameterValue::Real(stroke) = param(&decl, &format!("cyl{n}"), "stroke") else {
            panic!()
        };
        let x = col(&format!("cyl{n}.x"));
        let (lo, hi) = x
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        let peak_f = (0..=last)
            .map(|k| forces(k)[n - 1].abs())
            .fold(0.0f64, f64::max);
        let p: Vec<f64> = col(&format!("cyl{n}.p_A"))
            .into_iter()
            .chain(col(&format!("cyl{n}.p_B")))
            .collect();
        let (p_lo, p_hi) = p
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        println!(
            "cyl{n}: rod {:.1}..{:.1} mm of {:.0} mm, peak |F| {:.0} N, chamber pressures {:.2}..{:.1} bar",
            lo * 1e3,
            hi * 1e3,
            stroke * 1e3,
            peak_f,
            p_lo / 1e5,
            p_hi / 1e5
        );
        assert!(
            lo >= 0.005 && hi <= stroke - 0.005,
            "cyl{n}: {lo}..{hi} of {stroke}"
        );
    }
}

#[path = "common/squat_hydraulic.rs"]
mod monolithic;

/// Largest |a - b| over the common grid relative to b's range, per signal.
fn errors(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<f64> {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let (lo, hi) = y
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
            x.iter()
                .zip(y)
                .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
                / (hi - lo)
        })
        .collect()
}

#[test]
fn the_iterative_scheme_at_1ms_matches_the_monolithic_reference_within_1_percent() {
    // The .ssd's algorithm, iterative at H = 1 ms, against the monolithic model (ESDIRK34 at
    // rtol 1e-9, converged to 1e-4 of each range against rtol 1e-7) over the rise and the first
    // second of standing: each actuator force within 1 % of its range (measured 0.92 % at most;
    // Gauss-Seidel gives 1.9 %, Jacobi is unstable at 1 ms: examples/squat_hydraulic_accuracy.rs).
    use monolithic::{Squat, SIGNALS};
    let ssd = root().join("systems/squat_hydraulic.ssd");
    let stop = 2.0;
    let columns = |rows: &[[f64; 9]]| -> Vec<Vec<f64>> {
        (0..9)
            .map(|k| rows.iter().map(|r| r[k]).collect())
            .collect()
    };
    let (t_ref, fine) = Squat::new(&ssd).run_stiff(stop, 1e-3, 1e-9);
    let (_, coarse) = Squat::new(&ssd).run_stiff(stop, 1e-3, 1e-7);
    let (fine, coarse) = (columns(&fine), columns(&coarse));
    let conv = errors(&coarse, &fine);
    println!("reference ESDIRK34 rtol 1e-7 vs 1e-9: {conv:?}");
    assert!(conv.iter().all(|&e| e <= 1e-4), "{conv:?}");
    let mut system = master::load(&packed_system(), &SystemOptions::default()).unwrap();
    assert_eq!(system.settings.algorithm.name(), "iterative");
    system.settings.stop_time = stop;
    let names: Vec<String> = SIGNALS.iter().map(|s| s.to_string()).collect();
    system.record(&names).unwrap();
    let mut rec = Recorder::default();
    system.run(&mut [&mut rec]).unwrap();
    assert_eq!(rec.time.len(), t_ref.len());
    let cosim: Vec<Vec<f64>> = names.iter().map(|n| rec.column(n).unwrap()).collect();
    let err = errors(&cosim, &fine);
    for (name, e) in SIGNALS.iter().zip(&err) {
        println!(
            "iterative H = 1 ms vs monolithic, {name}: {:.3} % of its range",
            100.0 * e
        );
    }
    assert!(err[..3].iter().all(|&e| e <= 0.01), "forces: {err:?}");
}
