//! Seed 000's squat-to-stand system (systems/squat_hydraulic.ssd) co-simulated by exosim from the
//! packed FMUs (dist/squat_hydraulic.ssp, written by `exosim pack`, which ci/test.sh runs first):
//! the seed's consistency check (actuator forces equal the quasi-static forces of inverse
//! dynamics where the motion is at rest), the strokes, and the peak forces and pressures.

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

/// The body of the .ssd with every joint driven by the Input law at `q` and at rest: its
/// torques are the quasi-static torques G(q), divided by the moment arms the actuator forces
/// that hold the pose (hip, knee, ankle).
fn quasi_static_forces(decl: &SystemStructure, q: [f64; 3]) -> [f64; 3] {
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
    (b.ankle_mode, b.knee_mode, b.hip_mode) =
        (joint_mode::DRIVEN, joint_mode::DRIVEN, joint_mode::DRIVEN);
    (b.ankle_law, b.knee_law, b.hip_law) =
        (motion_law::INPUT, motion_law::INPUT, motion_law::INPUT);
    b.validate().unwrap();
    b.initialize(0.0).unwrap();
    (b.ankle_q_in, b.knee_q_in, b.hip_q_in) = (q[0], q[1], q[2]);
    b.calculate(0.0);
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
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    system.record(&names).unwrap();
    let mut rec = Recorder::default();
    system.run(&mut [&mut rec]).unwrap();
    let col = |n: &str| rec.column(n).unwrap();
    let last = rec.time.len() - 1;
    let at = |k: usize| {
        (
            [
                col("body.ankle.q")[k],
                col("body.knee.q")[k],
                col("body.hip.q")[k],
            ],
            [col("cyl1.F")[k], col("cyl2.F")[k], col("cyl3.F")[k]],
        )
    };
    // The seed's consistency check: at the start (squat, at rest) and at the end (standing, 2 s
    // after the rise, at rest: every joint slower than 1e-4 rad/s) the actuator forces equal the
    // quasi-static forces at the same pose within 1 % (measured: start 1e-9, the start pressures
    // being computed from the same statics; end 1.3e-4 at most).
    for j in ["ankle", "knee", "hip"] {
        let w = col(&format!("body.{j}.w"))[last];
        assert!(w.abs() < 1e-4, "{j} still moves at {w} rad/s");
    }
    for (label, k) in [("start", 0), ("end", last)] {
        let (q, f) = at(k);
        let qs = quasi_static_forces(&decl, q);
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
    // The end pose is the standing pose within 1 deg (the P loops hold the leakage with a small
    // offset), and the motion followed the reference within 10 deg.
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
    // Strokes: every rod stays at least 5 mm from both stops.
    for n in 1..=3 {
        let ParameterValue::Real(stroke) = param(&decl, &format!("cyl{n}"), "stroke") else {
            panic!()
        };
        let x = col(&format!("cyl{n}.x"));
        let (lo, hi) = x
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        let f = col(&format!("cyl{n}.F"));
        let peak_f = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let peak_p = col(&format!("cyl{n}.p_A"))
            .iter()
            .chain(col(&format!("cyl{n}.p_B")).iter())
            .fold(0.0f64, |m, v| m.max(*v));
        println!(
            "cyl{n}: rod {:.1}..{:.1} mm of {:.0} mm, peak |F| {:.0} N, peak pressure {:.1} bar",
            lo * 1e3,
            hi * 1e3,
            stroke * 1e3,
            peak_f,
            peak_p / 1e5
        );
        assert!(
            lo >= 0.005 && hi <= stroke - 0.005,
            "cyl{n}: {lo}..{hi} of {stroke}"
        );
    }
}
