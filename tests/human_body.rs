//! HumanBody against the oracles of physics.md section 3 and seeds.md 000 / 004; tolerances
//! stated per test.

mod common;

use common::Fmu;
use exosim::fmi2::abi::fmi2Status::*;
use exosim::model::Model;
use human_body::{cycloidal, joint_mode, motion_law, segment_table, HumanBody as Body};

type F = Fmu<Body>;

fn rel(actual: f64, expected: f64, tol: f64, what: &str) {
    let e = (actual - expected).abs() / expected.abs();
    assert!(
        e <= tol,
        "{what}: {actual} vs {expected}, {e:.3e} relative (allowed {tol:e})"
    );
}

fn body(params: &[(&str, f64)], ints: &[(&str, i32)]) -> F {
    F::initialized(true, params, ints)
}

#[test]
fn de_leva_80_kg_1_75_m_male_matches_the_check_numbers() {
    // physics.md 3.4 (transverse radius of gyration for flexion): 1e-3 relative; the check
    // numbers have 4-5 significant digits.
    let f = body(&[("bodyMass", 80.0), ("height", 1.75)], &[]);
    for (name, expected) in [
        ("thigh.m", 11.328),
        ("thigh.L", 0.4244),
        ("thigh.c", 0.1738),
        ("thigh.I", 0.2208),
        ("shank.m", 3.464),
        ("shank.L", 0.4362),
        ("shank.c", 0.1945),
        ("shank.I", 0.0409),
        ("HAT.m", 48.22),
        ("HAT.c", 0.335),
    ] {
        rel(f.get(name), expected, 1e-3, name);
    }
    // Thigh about the hip 0.563, shank about the knee 0.172 (parallel axis), 1e-3.
    let about = |p: &str| {
        f.get(&format!("{p}.I")) + f.get(&format!("{p}.m")) * f.get(&format!("{p}.c")).powi(2)
    };
    rel(about("thigh"), 0.563, 1e-3, "thigh about the hip");
    rel(about("shank"), 0.172, 1e-3, "shank about the knee");
    // HAT composite inertia: 5 % (it depends on where the arms hang: here straight down from
    // shoulder joint centres at suprasternale height, head on C7); about the hip 7.89.
    rel(f.get("HAT.I"), 2.48, 0.05, "HAT I_COM");
    rel(about("HAT"), 7.89, 0.05, "HAT about the hip");
    println!(
        "de Leva HAT: m {:.4} kg, COM {:.4} m, I_COM {:.4} kg m^2, about hip {:.4}",
        f.get("HAT.m"),
        f.get("HAT.c"),
        f.get("HAT.I"),
        about("HAT")
    );
}

#[test]
fn winter_80_kg_1_75_m_matches_the_check_numbers() {
    // physics.md 3.4, Winter rows: 1e-3 relative (HAT I 3.39: 2e-3, printed to 3 digits).
    let f = body(&[], &[("segmentTable", segment_table::WINTER)]);
    for (name, expected, tol) in [
        ("thigh.m", 8.00, 1e-3),
        ("thigh.L", 0.4288, 1e-3),
        ("thigh.I", 0.1534, 1e-3),
        ("shank.m", 3.72, 1e-3),
        ("shank.I", 0.0629, 1e-3),
        ("HAT.m", 54.24, 1e-3),
        ("HAT.L", 0.504, 1e-3),
        ("HAT.I", 3.39, 2e-3),
    ] {
        rel(f.get(name), expected, tol, name);
    }
}

#[test]
fn female_de_leva_uses_the_female_columns() {
    // de Leva female thigh: 14.78 %, 368.5 mm at 1.735 m, CM 36.12 %, r_trans 36.4 %: 1e-12.
    let f = body(&[("bodyMass", 60.0), ("height", 1.65)], &[("sex", 2)]);
    let l = 0.3685 * 1.65 / 1.735;
    let m = 0.1478 * 60.0;
    rel(f.get("thigh.m"), m, 1e-12, "thigh.m");
    rel(f.get("thigh.L"), l, 1e-12, "thigh.L");
    rel(f.get("thigh.c"), 0.3612 * l, 1e-12, "thigh.c");
    rel(f.get("thigh.I"), m * (0.364 * l).powi(2), 1e-12, "thigh.I");
}

#[test]
fn slender_rods_reproduce_seed_000_thigh_and_shank() {
    // seeds.md 000: I_t = 0.166, I_l = 0.0787 kg m^2 for 80 kg, 1.75 m: 1 %.
    let f = body(&[], &[("segmentTable", segment_table::SLENDER_ROD)]);
    println!(
        "slender rods: thigh {:.5}, shank {:.5} kg m^2",
        f.get("thigh.I"),
        f.get("shank.I")
    );
    rel(f.get("thigh.I"), 0.166, 0.01, "thigh I (seed 000)");
    rel(f.get("shank.I"), 0.0787, 0.01, "shank I (seed 000)");
    for s in ["thigh", "shank", "HAT"] {
        let (m, l) = (f.get(&format!("{s}.m")), f.get(&format!("{s}.L")));
        rel(
            f.get(&format!("{s}.I")),
            m * l * l / 12.0,
            1e-12,
            "I = m L^2/12",
        );
        rel(
            f.get(&format!("{s}.c")),
            l / 2.0,
            1e-12,
            "COM at the middle",
        );
    }
}

#[test]
fn user_values_override_the_table() {
    // Given mass only: the radius of gyration is kept, so I scales with the mass (1e-12).
    let base = body(&[], &[]);
    let f = body(&[("HAT.m_given", 59.43), ("thigh.I_given", 0.3)], &[]);
    rel(f.get("HAT.m"), 59.43, 1e-15, "HAT.m");
    rel(
        f.get("HAT.I"),
        base.get("HAT.I") * 59.43 / base.get("HAT.m"),
        1e-12,
        "HAT.I",
    );
    rel(f.get("thigh.I"), 0.3, 1e-15, "thigh.I");
}

/// Absolute segment angles from vertical.
fn absolute(q: [f64; 3]) -> [f64; 3] {
    [q[0], q[0] - q[1], q[0] - q[1] + q[2]]
}

/// (mass, length, COM from the chain-proximal joint, inertia) of shank, thigh, HAT as read
/// from the FMU's calculated parameters, for two legs.
fn chain_of(f: &F) -> [(f64, f64, f64, f64); 3] {
    let seg = |s: &str, n: f64, flip: bool| {
        let (m, l, c, i) = (
            f.get(&format!("{s}.m")),
            f.get(&format!("{s}.L")),
            f.get(&format!("{s}.c")),
            f.get(&format!("{s}.I")),
        );
        (n * m, l, if flip { l - c } else { c }, n * i)
    };
    [
        seg("shank", 2.0, true),
        seg("thigh", 2.0, true),
        seg("HAT", 1.0, false),
    ]
}

#[test]
fn statics_torques_are_weight_moments_and_com_is_the_weighted_sum() {
    // Held pose, all joints driven constant: each joint torque is minus the moment of the weights
    // above it about that joint, written here as m g d sin(phi) sums: 1e-9 N m. COM: 1e-12 m.
    let q = [0.2, 0.9, 1.1];
    let f = body(
        &[("ankle.q0", q[0]), ("knee.q0", q[1]), ("hip.q0", q[2])],
        &[("hip.law", motion_law::CONSTANT)],
    );
    let g = 9.81;
    let ch = chain_of(&f);
    let phi = absolute(q);
    // horizontal positions of the COMs relative to ankle, knee, hip
    let (s1, s2, s3) = (phi[0].sin(), phi[1].sin(), phi[2].sin());
    let (m1, m2, m3) = (ch[0].0, ch[1].0, ch[2].0);
    let (l1, l2) = (ch[0].1, ch[1].1);
    let (c1, c2, c3) = (ch[0].2, ch[1].2, ch[2].2);
    let hip = -m3 * g * c3 * s3;
    let knee = m2 * g * c2 * s2 + m3 * g * (l2 * s2 + c3 * s3);
    let ankle =
        -(m1 * g * c1 * s1 + m2 * g * (l1 * s1 + c2 * s2) + m3 * g * (l1 * s1 + l2 * s2 + c3 * s3));
    for (name, expected) in [("hip.tau", hip), ("knee.tau", knee), ("ankle.tau", ankle)] {
        let got = f.get(name);
        println!("{name} = {got:.6} N m (weights: {expected:.6})");
        assert!(
            (got - expected).abs() <= 1e-9,
            "{name}: {got} vs {expected}"
        );
        let muscle = f.get(&name.replace("tau", "tau_muscle"));
        assert!(
            (muscle - expected).abs() <= 1e-9,
            "no actuator: the muscles carry it all"
        );
    }
    // COM: segment-weighted sum with the feet (2 x 1.37 % at 0.05 m forward, 0.04 m down).
    let m_feet = 2.0 * 0.0137 * 80.0;
    let xs = [c1 * s1, l1 * s1 + c2 * s2, l1 * s1 + l2 * s2 + c3 * s3];
    let (cs1, cs2, cs3) = (phi[0].cos(), phi[1].cos(), phi[2].cos());
    let ys = [
        c1 * cs1,
        l1 * cs1 + c2 * cs2,
        l1 * cs1 + l2 * cs2 + c3 * cs3,
    ];
    let total = m1 + m2 + m3 + m_feet;
    rel(total, 80.0, 1e-12, "segments sum to the body mass");
    let com_x = (m1 * xs[0] + m2 * xs[1] + m3 * xs[2] + m_feet * 0.05) / total;
    let com_y = (m1 * ys[0] + m2 * ys[1] + m3 * ys[2] - m_feet * 0.04) / total;
    assert!(
        (f.get("COM_x") - com_x).abs() < 1e-12,
        "COM_x {} vs {com_x}",
        f.get("COM_x")
    );
    assert!(
        (f.get("COM_y") - com_y).abs() < 1e-12,
        "COM_y {} vs {com_y}",
        f.get("COM_y")
    );
    // Ground reaction at rest: the body weight, no horizontal force (1e-9 N).
    assert!((f.get("GRF_y") - 80.0 * g).abs() < 1e-9);
    assert!(f.get("GRF_x").abs() < 1e-9);
}

/// A model with the given joint modes and the motion of `driven_motion`.
fn model(free: [bool; 3]) -> Body {
    let mut m = Body::default();
    m.ankle_law = motion_law::HARMONIC;
    m.ankle_q0 = 0.1;
    m.ankle_amplitude = 0.15;
    m.ankle_omega = 2.0;
    m.knee_law = motion_law::CYCLOIDAL;
    m.knee_amplitude = 1.2;
    [m.knee_t_rise, m.knee_t_hold, m.knee_t_return] = [0.6, 0.2, 0.7];
    m.hip_law = motion_law::CYCLOIDAL;
    m.hip_q0 = 0.1;
    m.hip_amplitude = 0.9;
    [m.hip_t_rise, m.hip_t_hold, m.hip_t_return] = [0.5, 0.3, 0.6];
    m.ankle_damping = 3.0;
    m.knee_damping = 2.0;
    m.hip_damping = 1.0;
    let mode = |f: bool| {
        if f {
            joint_mode::FREE
        } else {
            joint_mode::DRIVEN
        }
    };
    [m.ankle_mode, m.knee_mode, m.hip_mode] = [mode(free[0]), mode(free[1]), mode(free[2])];
    m.validate().unwrap();
    m.initialize(0.0).unwrap();
    m
}

fn set_free_state(m: &mut Body, q: [f64; 3], w: [f64; 3]) {
    [m.ankle_q_free, m.knee_q_free, m.hip_q_free] = q;
    [m.ankle_w_free, m.knee_w_free, m.hip_w_free] = w;
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    // Pointwise: the driven motion's torques fed into free joints give back the accelerations,
    // 1e-9 relative to the largest acceleration; for every mix of free joints.
    let driven = model([false; 3]);
    for free in [
        [true; 3],
        [false, true, true],
        [false, false, true],
        [true, false, true],
    ] {
        let mut m = model(free);
        for k in 0..60 {
            let t = k as f64 * 0.03;
            let e = driven.eval(t);
            set_free_state(&mut m, e.q, e.w);
            [m.ankle_tau_in, m.knee_tau_in, m.hip_tau_in] = e.tau;
            let back = m.eval(t);
            let scale = e.a.iter().fold(1.0f64, |a, b| a.max(b.abs()));
            for j in 0..3 {
                assert!(
                    (back.a[j] - e.a[j]).abs() <= 1e-9 * scale,
                    "free {free:?}, t = {t}, joint {j}: a {} vs {}",
                    back.a[j],
                    e.a[j]
                );
                assert!((back.tau[j] - e.tau[j]).abs() <= 1e-9 * e.tau[j].abs().max(1.0));
            }
        }
    }
}

#[test]
fn free_joints_driven_by_the_inverse_torques_reproduce_the_motion() {
    // Integrated: knee and hip free, torques from inverse dynamics at every stage, classical RK4
    // with dt = 1e-4 s over 1.6 s (the motion's rise, hold and return). The standing chain is
    // open-loop unstable, so errors grow; within 1e-7 rad of the cycloids.
    let driven = model([false; 3]);
    let mut m = model([false, true, true]);
    let rhs = |m: &mut Body, t: f64, s: [f64; 4]| -> [f64; 4] {
        let e = driven.eval(t);
        [m.ankle_tau_in, m.knee_tau_in, m.hip_tau_in] = e.tau;
        set_free_state(m, [0.0, s[0], s[1]], [0.0, s[2], s[3]]);
        let mut dx = [0.0; 6];
        m.derivatives(t, &mut dx);
        [dx[2], dx[4], dx[3], dx[5]]
    };
    let e0 = driven.eval(0.0);
    let mut s = [e0.q[1], e0.q[2], e0.w[1], e0.w[2]];
    let (dt, n) = (1e-4, 16_000);
    let mut worst = 0.0f64;
    for k in 0..n {
        let t = k as f64 * dt;
        let add = |a: [f64; 4], b: [f64; 4], h: f64| {
            std::array::from_fn::<f64, 4, _>(|i| a[i] + h * b[i])
        };
        let k1 = rhs(&mut m, t, s);
        let k2 = rhs(&mut m, t + dt / 2.0, add(s, k1, dt / 2.0));
        let k3 = rhs(&mut m, t + dt / 2.0, add(s, k2, dt / 2.0));
        let k4 = rhs(&mut m, t + dt, add(s, k3, dt));
        s = std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        let e = driven.eval(t + dt);
        worst = worst.max((s[0] - e.q[1]).abs()).max((s[1] - e.q[2]).abs());
    }
    println!("largest angle error over 1.6 s: {worst:.2e} rad");
    assert!(worst < 1e-7, "{worst:e}");
}

/// Kinetic + potential energy of the chain from the FMU's outputs [J].
fn energy(f: &F, ch: &[(f64, f64, f64, f64); 3]) -> f64 {
    let q = [f.get("ankle.q"), f.get("knee.q"), f.get("hip.q")];
    let w = [f.get("ankle.w"), f.get("knee.w"), f.get("hip.w")];
    let (phi, dphi) = (absolute(q), absolute(w));
    let (mut x, mut v) = ([0.0f64; 2], [0.0f64; 2]);
    let mut e = 0.0;
    for s in 0..3 {
        let (m, l, c, i) = ch[s];
        let (sn, cs) = phi[s].sin_cos();
        let g = [x[0] + c * sn, x[1] + c * cs];
        let vg = [v[0] + c * cs * dphi[s], v[1] - c * sn * dphi[s]];
        e += 0.5 * m * (vg[0] * vg[0] + vg[1] * vg[1])
            + 0.5 * i * dphi[s] * dphi[s]
            + m * 9.81 * g[1];
        x = [x[0] + l * sn, x[1] + l * cs];
        v = [v[0] + l * cs * dphi[s], v[1] - l * sn * dphi[s]];
    }
    e
}

fn falling(free: [i32; 3], q0: [f64; 3], h: f64) -> f64 {
    let f = body(
        &[
            ("ankle.q0", q0[0]),
            ("knee.q0", q0[1]),
            ("hip.q0", q0[2]),
            ("solver.relativeTolerance", 1e-10),
        ],
        &[
            ("ankle.mode", free[0]),
            ("knee.mode", free[1]),
            ("hip.mode", free[2]),
            ("ankle.law", motion_law::CONSTANT),
            ("knee.law", motion_law::CONSTANT),
            ("hip.law", motion_law::CONSTANT),
        ],
    );
    let ch = chain_of(&f);
    let scale = ch[2].0 * 9.81 * (ch[0].1 + ch[1].1 + ch[2].2); // m g h of the HAT: the energy scale
    let e0 = energy(&f, &ch);
    let mut t = 0.0;
    let mut worst = 0.0f64;
    let mut swing = 0.0f64;
    for _ in 0..(10.0 / h).round() as usize {
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
        t += h;
        worst = worst.max((energy(&f, &ch) - e0).abs() / scale);
        swing = swing.max(f.get("hip.q").abs());
    }
    println!(
        "free {free:?}: energy drift {worst:.2e} of m g h over 10 s (hip swung to {swing:.2} rad)"
    );
    assert!(swing > 1.0, "the chain fell");
    worst
}

#[test]
fn energy_is_conserved_in_a_free_fall_without_torque_or_damping() {
    // Zero torque, no damping, CS with H = 10 ms at rtol 1e-10: 1e-6 relative to m g h of the HAT.
    let (d, f) = (joint_mode::DRIVEN, joint_mode::FREE);
    assert!(
        falling([d, d, f], [0.0, 0.0, 0.1], 1e-2) < 1e-6,
        "trunk about the hip"
    );
    assert!(
        falling([f, f, f], [0.05, 0.3, 0.2], 1e-2) < 1e-6,
        "whole chain"
    );
}

#[test]
fn linear_actuator_length_and_moment_arm_follow_the_law_of_cosines() {
    // At 20 angles per joint: length = sqrt(CB^2 + CP^2 - 2 CB CP cos(alpha)) and
    // |arm| = CB CP sin(alpha)/length (seeds.md 000) to 1e-12 m, the sign of the arm from a
    // central difference of that length (1e-7 m), rate = arm*w and tau_act = tau_in + F*arm to
    // 1e-9. Body 1.9 m: attachments scaled by 1.9/1.75.
    let height = 1.9;
    let s = height / 1.75;
    let f = body(
        &[("height", height), ("bodyMass", 90.0)],
        &[
            ("ankle.law", motion_law::INPUT),
            ("knee.law", motion_law::INPUT),
            ("hip.law", motion_law::INPUT),
        ],
    );
    // name, joint, upper point, lower point (start values, for 1.75 m), sign of the joint angle
    // in the rotation of the upper segment relative to the lower
    let acts = [
        ("hipAct", "hip", [0.1, 0.15], [0.08, -0.25], 1.0),
        ("kneeAct", "knee", [0.07, 0.2], [0.05, -0.1], -1.0),
        ("ankleAct", "ankle", [0.06, 0.25], [0.12, -0.05], 1.0),
    ];
    let law_length = |up: [f64; 2], low: [f64; 2], delta: f64| {
        // angles of the two points, clockwise from the upper/lower segment axes
        let cb = up[0].hypot(up[1]) * s;
        let cp = low[0].hypot(low[1]) * s;
        let alpha = (delta + up[0].atan2(up[1])) - low[0].atan2(low[1]);
        let length = (cb * cb + cp * cp - 2.0 * cb * cp * alpha.cos()).sqrt();
        (length, cb * cp * alpha.sin().abs() / length)
    };
    let (force, w, tau_in) = (1500.0, 0.8, 7.0);
    for (act, joint, up, low, sign) in acts {
        assert_eq!(f.set(&format!("{act}.F"), force), fmi2OK);
        assert_eq!(f.set(&format!("{joint}.tau_in"), tau_in), fmi2OK);
        assert_eq!(f.set(&format!("{joint}.w_in"), w), fmi2OK);
        for k in 0..20 {
            let q = -1.2 + 0.13 * k as f64;
            assert_eq!(f.set(&format!("{joint}.q_in"), q), fmi2OK);
            let (length, arm_abs) = law_length(up, low, sign * q);
            let dq = 1e-6;
            let slope = (law_length(up, low, sign * (q + dq)).0
                - law_length(up, low, sign * (q - dq)).0)
                / (2.0 * dq);
            let got = f.get(&format!("{act}.length"));
            let arm = f.get(&format!("{act}.arm"));
            assert!(
                (got - length).abs() < 1e-12,
                "{act} at {q}: length {got} vs {length}"
            );
            assert!(
                (arm.abs() - arm_abs).abs() < 1e-12,
                "{act} at {q}: |arm| {arm} vs {arm_abs}"
            );
            assert!(
                (arm - slope).abs() < 1e-7,
                "{act} at {q}: arm {arm} vs dL/dq {slope}"
            );
            let rate = f.get(&format!("{act}.rate"));
            assert!((rate - arm * w).abs() < 1e-9);
            let tau_act = f.get(&format!("{joint}.tau_act"));
            assert!(
                (tau_act - (tau_in + force * arm)).abs() < 1e-9,
                "{joint}.tau_act {tau_act}"
            );
        }
        assert_eq!(f.set(&format!("{act}.F"), 0.0), fmi2OK);
        assert_eq!(f.set(&format!("{joint}.tau_in"), 0.0), fmi2OK);
    }
}

#[test]
fn seed_004_trunk_flexion_peak_hip_torque() {
    // seeds.md 004: 95th-percentile male (trunk 59.43 kg + legs 35.61 kg = 95.04 kg; segment
    // lengths 0.52 + 0.45 + 0.53 + 0.09 + 0.24 m = 1.83 m), trunk flexion 0 -> 70 deg in 3 s
    // (cycloidal), hold 1 s, return in 3 s, legs standing (ankle, knee driven constant 0).
    // Peak total hip torque (both hips) within 25 % of the seed's 240 N m (model A).
    let f = body(
        &[
            ("bodyMass", 95.04),
            ("height", 1.83),
            ("HAT.m_given", 59.43),
            ("hip.amplitude", 70f64.to_radians()),
            ("hip.tRise", 3.0),
            ("hip.tHold", 1.0),
            ("hip.tReturn", 3.0),
        ],
        &[("hip.law", motion_law::CYCLOIDAL)],
    );
    let h = 1e-3;
    let (mut t, mut peak, mut t_peak) = (0.0, 0.0f64, 0.0);
    let mut curve = Vec::new();
    for k in 1..=7000 {
        assert_eq!(f.step(t, h), fmi2OK);
        t = k as f64 * h;
        let tau = f.get("hip.tau");
        if tau.abs() > peak.abs() {
            (peak, t_peak) = (tau, t);
        }
        if k % 500 == 0 {
            curve.push((t, f.get("hip.q").to_degrees(), tau, f.get("hip.P")));
        }
    }
    // the cycloid's inflection: 35 deg at 1.5 s, peak speed 7.8 rpm (seeds.md 004)
    let [q, w, _] = cycloidal(1.5, 0.0, 70f64.to_radians(), 3.0, 1.0, 3.0);
    assert!((q.to_degrees() - 35.0).abs() < 1e-9);
    rel(
        w * 30.0 / std::f64::consts::PI,
        7.8,
        0.01,
        "peak speed [rpm]",
    );
    println!(
        "HAT: m {:.2} kg, c {:.4} m, I {:.4} kg m^2",
        f.get("HAT.m"),
        f.get("HAT.c"),
        f.get("HAT.I")
    );
    println!("t [s] | hip angle [deg] | hip torque [N m] | hip power [W]");
    for (t, q, tau, p) in &curve {
        println!("{t:.1} | {q:.1} | {tau:.1} | {p:.1}");
    }
    println!("peak total hip torque {peak:.1} N m at t = {t_peak:.3} s (seed 004: 240 N m)");
    rel(peak.abs(), 240.0, 0.25, "peak hip torque vs seed 004");
}

#[test]
fn bad_parameters_are_refused_naming_parameter_value_and_limit() {
    let f = F::new("bad", true);
    assert_eq!(f.set("bodyMass", -1.0), fmi2Error);
    let m = f.last_message();
    assert!(
        m.contains("bodyMass = -1") && m.contains("[0, inf) kg"),
        "{m}"
    );
    assert_eq!(f.set_int("segmentTable", 4), fmi2Error);
    let m = f.last_message();
    assert!(
        m.contains("segmentTable = 4") && m.contains("[1, 3]"),
        "{m}"
    );
    drop(f);
    let refused = |reals: &[(&str, f64)], ints: &[(&str, i32)]| {
        let f = F::new("bad", true);
        assert_eq!(f.setup(0.0, None), fmi2OK);
        assert_eq!(
            unsafe { exosim::fmi2::export::enter_initialization_mode::<Body>(f.c) },
            fmi2OK
        );
        for (n, v) in reals {
            assert_eq!(f.set(n, *v), fmi2OK);
        }
        for (n, v) in ints {
            assert_eq!(f.set_int(n, *v), fmi2OK);
        }
        assert_eq!(f.exit_init(), fmi2Error);
        f.last_message()
    };
    let m = refused(&[("bodyMass", 0.0)], &[]);
    assert!(
        m.contains("bodyMass = 0 kg must be positive (> 0 kg)"),
        "{m}"
    );
    let m = refused(&[("height", 0.0)], &[]);
    assert!(m.contains("height = 0 m must be positive (> 0 m)"), "{m}");
    let m = refused(&[], &[("knee.law", motion_law::NONE)]);
    assert!(
        m.contains("knee.law = 1 gives the driven knee no motion law")
            && m.contains("2 = Constant"),
        "{m}"
    );
    // a free joint needs no law
    let f = body(
        &[],
        &[
            ("knee.law", motion_law::NONE),
            ("knee.mode", joint_mode::FREE),
        ],
    );
    assert!(f.get("knee.q").is_finite());
}

#[test]
fn singular_poses_give_no_nan() {
    // Knee folded to 180 deg, trunk horizontal, all joints free and swinging through every pose,
    // a linear actuator whose attachment points coincide (length 0): every output finite.
    let f = body(
        &[
            ("knee.q0", std::f64::consts::PI),
            ("hip.q0", std::f64::consts::FRAC_PI_2),
            ("hipAct.upper_x", 0.0),
            ("hipAct.upper_y", 0.1),
            ("hipAct.lower_x", 0.0),
            ("hipAct.lower_y", 0.1),
            ("ankleAct.F", 500.0),
        ],
        &[
            ("ankle.mode", joint_mode::FREE),
            ("knee.mode", joint_mode::FREE),
            ("hip.mode", joint_mode::FREE),
        ],
    );
    let names: Vec<&str> = exosim::fmi2::variables::<Body>()
        .iter()
        .filter(|v| v.kind == exosim::model::VariableType::Real)
        .map(|v| v.name)
        .collect();
    let check = |f: &F| {
        for n in &names {
            assert!(f.get(n).is_finite(), "{n} = {}", f.get(n));
        }
    };
    check(&f);
    let g = body(
        &[
            ("hipAct.upper_x", 0.0),
            ("hipAct.upper_y", 0.1),
            ("hipAct.lower_x", 0.0),
            ("hipAct.lower_y", 0.1),
            ("hipAct.F", 100.0),
        ],
        &[("hip.law", motion_law::CONSTANT)],
    );
    assert_eq!(g.get("hipAct.length"), 0.0);
    assert_eq!(
        g.get("hipAct.arm"),
        0.0,
        "no moment arm when the points coincide"
    );
    check(&g);
    let mut t = 0.0;
    for _ in 0..100 {
        assert_eq!(f.step(t, 1e-2), fmi2OK);
        t += 1e-2;
        check(&f);
    }
}

#[test]
fn declared_output_dependencies_hold_for_every_joint_mode_and_law() {
    // Outputs that declare `depends` (q, w, and the actuators' length, rate and arm) must not
    // change when any other input or state changes, whatever the modes and laws (the master
    // builds its algebraic-loop graph from them): each joint Free, Driven by the Input law,
    // or Driven by the cycloid, in every combination; every Real input and every state is moved
    // by 1e-2 relative (plus 1e-2) from a generic point and the outputs compared exactly.
    use exosim::model::{real_inputs, ModelInterface};
    let vars = Body::VARIABLES;
    let name = |vr: u32| vars[vr as usize].name;
    let modes = [
        (joint_mode::FREE, motion_law::CONSTANT),
        (joint_mode::DRIVEN, motion_law::INPUT),
        (joint_mode::DRIVEN, motion_law::CYCLOIDAL),
    ];
    let declared: Vec<(u32, Vec<&str>)> = vars
        .iter()
        .filter_map(|v| v.depends_on.map(|d| (v.value_reference, d.to_vec())))
        .collect();
    assert!(
        declared.len() >= 15,
        "{} outputs declare dependencies",
        declared.len()
    );
    let mut checked = 0;
    for a in modes {
        for k in modes {
            for h in modes {
                let mut m = Body::default();
                (m.ankle_mode, m.ankle_law) = a;
                (m.knee_mode, m.knee_law) = k;
                (m.hip_mode, m.hip_law) = h;
                (m.ankle_amplitude, m.knee_amplitude, m.hip_amplitude) = (0.3, 0.8, 0.9);
                m.validate().unwrap();
                m.initialize(0.0).unwrap();
                let mut x = vec![0.0; Body::N_STATES];
                for (i, xi) in x.iter_mut().enumerate() {
                    *xi = 0.1 + 0.07 * i as f64;
                }
                m.set_states(&x);
                for (i, vr) in real_inputs::<Body>().into_iter().enumerate() {
                    assert!(m.set_real(vr, 0.2 + 0.05 * i as f64));
                }
                let t = 0.7;
                m.calculate(t);
                let base: Vec<f64> = declared
                    .iter()
                    .map(|(vr, _)| m.get_real(*vr).unwrap())
                    .collect();
                let knowns: Vec<(u32, bool)> = real_inputs::<Body>()
                    .into_iter()
                    .map(|vr| (vr, false))
                    .chain(Body::STATE_VRS.iter().map(|&vr| (vr, true)))
                    .collect();
                for &(kvr, is_state) in &knowns {
                    let mut p = m.clone();
                    if is_state {
                        let i = Body::STATE_VRS.iter().position(|&s| s == kvr).unwrap();
                        let mut y = x.clone();
                        y[i] += 1e-2 * (1.0 + y[i].abs());
                        p.set_states(&y);
                    } else {
                        let v = p.get_real(kvr).unwrap();
                        assert!(p.set_real(kvr, v + 1e-2 * (1.0 + v.abs())));
                    }
                    p.calculate(t);
                    for ((vr, deps), b) in declared.iter().zip(&base) {
                        if !deps.contains(&name(kvr)) {
                            let after = p.get_real(*vr).unwrap();
                            assert!(
                                after == *b,
                                "{} changed from {b} to {after} when {} moved (modes {a:?} {k:?} {h:?}); declared {deps:?}",
                                name(*vr),
                                name(kvr)
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 5_000, "{checked} checks");
}

#[test]
fn second_rotary_inputs_add_to_the_first() {
    // tau_act = tau_in + tau_in2 + F arm at every joint (1e-12), seed 004's two hip units.
    let mut m = Body::default();
    m.validate().unwrap();
    m.initialize(0.0).unwrap();
    (m.ankle_tau_in, m.ankle_tau_in2) = (1.5, -4.0);
    (m.knee_tau_in, m.knee_tau_in2) = (2.0, 7.0);
    (m.hip_tau_in, m.hip_tau_in2) = (-30.0, -29.0);
    (m.hip_act_force, m.knee_act_force, m.ankle_act_force) = (100.0, -50.0, 20.0);
    m.calculate(1.2);
    let cases = [
        (
            m.ankle_tau_act,
            -2.5 + 20.0 * m.ankle_act_arm,
            m.ankle_tau - m.ankle_tau_act,
            m.ankle_tau_muscle,
        ),
        (
            m.knee_tau_act,
            9.0 - 50.0 * m.knee_act_arm,
            m.knee_tau - m.knee_tau_act,
            m.knee_tau_muscle,
        ),
        (
            m.hip_tau_act,
            -59.0 + 100.0 * m.hip_act_arm,
            m.hip_tau - m.hip_tau_act,
            m.hip_tau_muscle,
        ),
    ];
    for (act, expected, muscle, out) in cases {
        assert!(
            (act - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "{act} vs {expected}"
        );
        assert!(
            (muscle - out).abs() <= 1e-12 * muscle.abs().max(1.0),
            "{muscle} vs {out}"
        );
    }
}

#[test]
fn actuator_force_components_and_joint_reactions_balance() {
    // A moving body with all joints free and all three actuators pushing or pulling:
    // (1) each actuator's (Fx, Fy) has magnitude |F| and its moment about its joint on the upper
    //     segment, r_y Fx - r_x Fy with r the upper attachment in world coordinates, equals the
    //     joint torque it gives, F arm (times -1 at the knee, whose flexion turns the thigh back);
    // (2) the ground reaction equals the ankle reaction plus the ankle actuator's force plus the
    //     feet's weight (the feet are static): GRF = R_ankle + F_ankle + (0, m_feet g);
    // (3) at rest (all speeds and accelerations 0), R_ankle + F_ankle = the chain's weight.
    // Tolerance 1e-9 relative to the body weight.
    use exosim::model::ModelInterface;
    use human_body::{to_world, Chain};
    let mut m = Body::default();
    (m.ankle_mode, m.knee_mode, m.hip_mode) =
        (joint_mode::FREE, joint_mode::FREE, joint_mode::FREE);
    (m.ankle_q0, m.knee_q0, m.hip_q0) = (0.2, 0.9, 0.7);
    m.validate().unwrap();
    m.initialize(0.0).unwrap();
    let weight = m.body_mass * m.g;
    let mut x = vec![0.0; Body::N_STATES];
    m.get_states(&mut x);
    for (i, v) in [0.3, -1.2, 0.8].iter().enumerate() {
        x[2 * i + 1] = *v; // speeds (state order: q_free, w_free per joint)
    }
    m.set_states(&x);
    (m.hip_act_force, m.knee_act_force, m.ankle_act_force) = (800.0, -1500.0, 600.0);
    m.calculate(0.0);
    let q = [m.ankle_q, m.knee_q, m.hip_q];
    let phi = Chain::absolute(&q);
    let s = m.height / 1.75;
    let acts = [
        (
            [m.hip_act_upper_x, m.hip_act_upper_y],
            [m.hip_act_lower_x, m.hip_act_lower_y],
            2,
            1.0,
            m.hip_act_force,
            m.hip_act_arm,
            [m.hip_act_fx, m.hip_act_fy],
        ),
        (
            [m.knee_act_upper_x, m.knee_act_upper_y],
            [m.knee_act_lower_x, m.knee_act_lower_y],
            1,
            -1.0,
            m.knee_act_force,
            m.knee_act_arm,
            [m.knee_act_fx, m.knee_act_fy],
        ),
        (
            [m.ankle_act_upper_x, m.ankle_act_upper_y],
            [m.ankle_act_lower_x, m.ankle_act_lower_y],
            0,
            1.0,
            m.ankle_act_force,
            m.ankle_act_arm,
            [m.ankle_act_fx, m.ankle_act_fy],
        ),
    ];
    for (up, low, j, sign, force, arm, fxy) in acts {
        let (up, _low) = ([up[0] * s, up[1] * s], [low[0] * s, low[1] * s]);
        assert!((fxy[0].hypot(fxy[1]) - force.abs()).abs() <= 1e-9 * weight);
        let r = to_world(up, phi[j]);
        let moment = r[1] * fxy[0] - r[0] * fxy[1];
        assert!(
            (moment - sign * force * arm).abs() <= 1e-9 * weight,
            "joint {j}: moment {moment} vs F arm {}",
            sign * force * arm
        );
    }
    let feet = m.grf_y - m.ankle_ry - m.ankle_act_fy;
    assert!((m.grf_x - m.ankle_rx - m.ankle_act_fx).abs() <= 1e-9 * weight);
    assert!(feet > 0.0 && feet < 0.05 * weight, "feet weight {feet} N");
    // The feet's weight from the dynamics' own totals: GRF at rest minus the chain's weight.
    let mut r = m.clone();
    let mut y = x.clone();
    for i in 0..3 {
        y[2 * i + 1] = 0.0;
    }
    r.set_states(&y);
    (r.hip_act_force, r.knee_act_force, r.ankle_act_force) = (0.0, 0.0, 0.0);
    // at rest with no actuator the joints accelerate; use driven joints held at q instead
    (r.ankle_mode, r.knee_mode, r.hip_mode) =
        (joint_mode::DRIVEN, joint_mode::DRIVEN, joint_mode::DRIVEN);
    (r.ankle_law, r.knee_law, r.hip_law) =
        (motion_law::INPUT, motion_law::INPUT, motion_law::INPUT);
    (r.ankle_q_in, r.knee_q_in, r.hip_q_in) = (q[0], q[1], q[2]);
    (r.ankle_w_in, r.knee_w_in, r.hip_w_in) = (0.0, 0.0, 0.0);
    (r.ankle_a_in, r.knee_a_in, r.hip_a_in) = (0.0, 0.0, 0.0);
    (r.hip_act_force, r.knee_act_force, r.ankle_act_force) = (300.0, -200.0, 100.0);
    r.calculate(0.0);
    let chain_weight = r.grf_y - feet;
    assert!(
        (r.ankle_ry + r.ankle_act_fy - chain_weight).abs() <= 1e-9 * weight,
        "{} + {} vs {chain_weight}",
        r.ankle_ry,
        r.ankle_act_fy
    );
    assert!((r.ankle_rx + r.ankle_act_fx).abs() <= 1e-9 * weight);
    // and the HAT alone at rest: R_hip + F_hip = its weight, straight up
    let hat = r.hip_ry + r.hip_act_fy;
    let hat_weight = (r.hat_m + r.hat_m_exo) * r.g;
    assert!(
        (hat - hat_weight).abs() <= 1e-9 * weight,
        "{hat} vs {hat_weight}"
    );
    assert!((r.hip_rx + r.hip_act_fx).abs() <= 1e-9 * weight);
}
