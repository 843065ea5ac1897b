//! PneumaticMotor against the oracles of physics.md section 2 (and the acceptance list of issue
//! 7); every tolerance is stated where it is checked. Most cases run the FMU through the C-ABI
//! adapter functions in Co-Simulation (tests/common).

mod common;

use common::Fmu;
use exosim::fmi2::abi::fmi2Status::*;
use exosim::model::{Model, ModelInterface};
use pneumatic_motor::{twist_torque, PneumaticMotor as Pm, NC};

const BAR: f64 = 1e5;
const N: f64 = 100.0;
const ETA_F: f64 = 0.8;
const ETA_B: f64 = 0.7;
const T_STALL: f64 = 0.764;
const W_FREE: f64 = 1047.1975511965977;

/// The Atlas Copco correction factors of physics.md 2.1 relative to 6.3 bar, written out again
/// here: pressure [bar], speed, torque.
const TABLE: [(f64, f64, f64); 5] = [
    (7.0, 1.01, 1.09),
    (6.0, 0.99, 0.95),
    (5.0, 0.93, 0.79),
    (4.0, 0.85, 0.63),
    (3.0, 0.73, 0.48),
];

fn rel(actual: f64, expected: f64, tol: f64, what: &str) {
    let e = (actual - expected).abs() / expected.abs();
    assert!(
        e <= tol,
        "{what}: {actual} vs {expected}, {e:.3e} relative (allowed {tol:e})"
    );
}

/// A CS instance after initialization with `params`, port A held at `p` [Pa] by valve A.
fn at_pressure(p: f64, params: &[(&str, f64)]) -> Fmu<Pm> {
    let mut all = vec![
        ("p_max", 7.0 * BAR),
        ("u_A", 10.0 * p / (7.0 * BAR)),
        ("p_A_start", p),
    ];
    all.extend_from_slice(params);
    Fmu::<Pm>::initialized(true, &all, &[])
}

/// Runs with the output shaft at constant speed `w_out` (theta_out following it) for `t_end`
/// seconds in steps of 1 ms and returns the output torque at the end.
fn steady(f: &Fmu<Pm>, w_out: f64, t_end: f64) -> f64 {
    let h = 1e-3;
    assert_eq!(f.set("omega_out", w_out), fmi2OK);
    let mut t = 0.0;
    for _ in 0..(t_end / h).round() as usize {
        assert_eq!(f.set("theta_out", w_out * t), fmi2OK);
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
        t += h;
    }
    f.get("tau")
}

/// Steady stall torque at the output, and the free speed (motor side) from a second steady point
/// at half the reference free speed: the steady torque is linear in the speed, so the line
/// through the two points crosses zero at the free speed.
fn stall_and_free_speed(p: f64) -> (f64, f64) {
    let stall = steady(&at_pressure(p, &[]), 0.0, 0.5);
    let w2 = 0.5 * W_FREE / N;
    let t2 = steady(&at_pressure(p, &[]), w2, 0.5);
    (stall, N * w2 * stall / (stall - t2))
}

#[test]
fn correction_factors_reproduce_the_catalogue_table() {
    // Steady stall torque and free speed at 3..7 bar relative to 6.3 bar: the table within 1 %.
    let (stall_ref, free_ref) = stall_and_free_speed(6.3 * BAR);
    rel(
        stall_ref,
        ETA_F * N * T_STALL,
        1e-6,
        "output stall torque at 6.3 bar",
    );
    rel(free_ref, W_FREE, 1e-6, "free speed at 6.3 bar");
    for (p_bar, f_n, f_t) in TABLE {
        let (stall, free) = stall_and_free_speed(p_bar * BAR);
        println!(
            "{p_bar} bar: torque factor {:.4} (table {f_t}), speed factor {:.4} (table {f_n})",
            stall / stall_ref,
            free / free_ref
        );
        rel(
            stall / stall_ref,
            f_t,
            0.01,
            &format!("torque factor at {p_bar} bar"),
        );
        rel(
            free / free_ref,
            f_n,
            0.01,
            &format!("speed factor at {p_bar} bar"),
        );
    }
    // The gauge-ratio option: torque p/p_ref, free speed unchanged (1e-6).
    let ratio = |p: f64| {
        let f = Fmu::<Pm>::initialized(
            true,
            &[
                ("p_max", 7.0 * BAR),
                ("u_A", 10.0 * p / (7.0 * BAR)),
                ("p_A_start", p),
            ],
            &[("correction", 2)],
        );
        steady(&f, 0.0, 0.5)
    };
    rel(
        ratio(3.15 * BAR) / stall_ref,
        0.5,
        1e-6,
        "gauge-ratio torque factor at 3.15 bar",
    );
}

#[test]
fn torque_speed_line_and_maximum_power_at_half_free_speed() {
    // 6.3 bar: output torque = N eta_forward T_stall (1 - w/w_free) at 0, 25, 50, 75 % of the free
    // speed (1e-6 of the stall torque); maximum power at half free speed.
    let w_free_out = W_FREE / N;
    let stall_out = N * ETA_F * T_STALL;
    let run = |fraction: f64| {
        let f = at_pressure(6.3 * BAR, &[]);
        let tau = steady(&f, fraction * w_free_out, 0.5);
        (tau, f.get("tau_m"), f.get("P_mech"), f.get("omega_m"))
    };
    for fraction in [0.0, 0.25, 0.5, 0.75] {
        let (tau, tau_m, _, w_m) = run(fraction);
        let line = stall_out * (1.0 - fraction);
        assert!(
            (tau - line).abs() <= 1e-6 * stall_out,
            "{}% of free speed: tau {tau} vs the line {line}",
            fraction * 100.0
        );
        assert!(
            (w_m - fraction * W_FREE).abs() <= 1e-6 * W_FREE,
            "motor speed {w_m} = N omega_out"
        );
        // Forward power flow: output = motor torque * N * eta_forward (1e-9).
        assert!((tau - tau_m * N * ETA_F).abs() <= 1e-9 * stall_out);
    }
    // Power over 0..100 % in 5 % steps: the largest at 50 %; the parabola through 45/50/55 % has
    // its vertex at 0.5 w_free (1e-6) and the value eta T_stall w_free/4 (1e-6).
    let p: Vec<f64> = (0..=20).map(|k| run(k as f64 * 0.05).2).collect();
    let best = (0..p.len()).max_by(|&a, &b| p[a].total_cmp(&p[b])).unwrap();
    assert_eq!(best, 10, "maximum power at 50 %: {p:?}");
    let (a, b, c) = (p[9], p[10], p[11]);
    let vertex = 0.5 + 0.05 * 0.5 * (a - c) / (a - 2.0 * b + c);
    assert!((vertex - 0.5).abs() <= 1e-6, "vertex at {vertex}");
    rel(b, ETA_F * T_STALL * W_FREE / 4.0, 1e-6, "maximum power [W]");
    // Back-driven: overrunning at 125 % (the load drives, the motor brakes) and pushed backward
    // at -25 % against the motor: output = motor torque * N / eta_back (1e-6: steady state).
    for fraction in [1.25, -0.25] {
        let (tau, tau_m, _, _) = run(fraction);
        rel(tau, tau_m * N / ETA_B, 1e-6, "back-driven torque ratio");
        rel(
            tau_m,
            T_STALL * (1.0 - fraction),
            1e-6,
            "motor torque on the line",
        );
    }
}

/// The catalogue formula of physics.md 2.3 for the twist at torque `t` (the oracle).
fn catalogue_twist(t: f64, t1: f64, t2: f64, k1: f64, k2: f64, k3: f64) -> f64 {
    if t <= t1 {
        t / k1
    } else if t <= t2 {
        t1 / k1 + (t - t1) / k2
    } else {
        t1 / k1 + (t2 - t1) / k2 + (t - t2) / k3
    }
}

#[test]
fn harmonic_drive_hfuc_32_100_twist_at_60_nm() {
    // Published case: HFUC-32-100, 60 Nm -> 7.15e-4 rad = 2.46 arcmin (1 %); reproduced by the
    // formula 7.1465e-4 rad. The FMU holds 60 Nm at stall: T_stall = 60/(N eta) at 6.3 bar.
    let oracle = catalogue_twist(60.0, 29.0, 108.0, 6.7e4, 1.1e5, 1.2e5);
    rel(oracle, 7.1465e-4, 1e-4, "catalogue formula");
    let f = at_pressure(6.3 * BAR, &[("T_stall", 60.0 / (N * ETA_F))]);
    let tau = steady(&f, 0.0, 0.5);
    rel(tau, 60.0, 1e-6, "held torque");
    let phi = f.get("phi");
    println!(
        "twist at 60 Nm: {phi:.5e} rad = {:.4} arcmin",
        phi * 180.0 * 60.0 / std::f64::consts::PI
    );
    rel(phi, 7.15e-4, 0.01, "published twist [rad]");
    rel(
        phi * 180.0 * 60.0 / std::f64::consts::PI,
        2.46,
        0.01,
        "published twist [arcmin]",
    );
    rel(phi, oracle, 1e-6, "catalogue formula");
    // The smoothed characteristic is the catalogue one outside the rounding bands, odd, and its
    // slope is continuous through the kinks (within 1e-3 of K2 - K1 across 1e-9 rad).
    let t = [29.0, 108.0, 6.7e4, 1.1e5, 1.2e5];
    for torque in [10.0, 50.0, 100.0, 150.0] {
        let phi = catalogue_twist(torque, 29.0, 108.0, 6.7e4, 1.1e5, 1.2e5);
        rel(twist_torque(phi, t, 0.05).0, torque, 1e-12, "K(phi)");
        assert_eq!(twist_torque(-phi, t, 0.05).0, -twist_torque(phi, t, 0.05).0);
    }
    let phi1 = 29.0 / 6.7e4;
    let (s_lo, s_hi) = (
        twist_torque(phi1 - 1e-9, t, 0.05).1,
        twist_torque(phi1 + 1e-9, t, 0.05).1,
    );
    assert!(
        (s_hi - s_lo).abs() <= 1e-3 * (1.1e5 - 6.7e4),
        "{s_lo} {s_hi}"
    );
    // Without smoothing the kink is sharp: the slope jumps by K2 - K1.
    assert_eq!(twist_torque(phi1 + 1e-9, t, 0.0).1, 1.1e5);
}

/// Frequency [Hz] of the twist oscillation about `center` from its downward zero crossings.
fn oscillation_frequency(f: &Fmu<Pm>, center: f64, h: f64, t_end: f64) -> f64 {
    let mut t = 0.0;
    let mut last = f.get("phi") - center;
    let mut crossings = Vec::new();
    for _ in 0..(t_end / h).round() as usize {
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
        t += h;
        let now = f.get("phi") - center;
        if last > 0.0 && now <= 0.0 {
            crossings.push(t - h + h * last / (last - now));
        }
        last = now;
    }
    assert!(crossings.len() >= 10, "{crossings:?}");
    (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0])
}

#[test]
fn locked_output_natural_frequency_is_sqrt_k_over_reflected_inertia() {
    // Output locked (omega_out = 0), lossless gear, no damping: f = sqrt(K/(J N^2))/(2 pi) with the
    // local slope K (1 %). K1: free oscillation with no pressure from a twist of 1e-4 rad; K2:
    // about the stall equilibrium of 70 Nm (T_stall 0.7 Nm at 6.3 bar), 5e-5 rad off it.
    let j = 2e-5;
    let lossless = [
        ("eta_forward", 1.0),
        ("eta_back", 1.0),
        ("c_twist", 0.0),
        ("J_rotor", j),
    ];
    let mut params = lossless.to_vec();
    params.push(("phi_start", 1e-4));
    let f = Fmu::<Pm>::initialized(true, &params, &[]);
    let measured = oscillation_frequency(&f, 0.0, 2e-5, 0.15);
    let expected = (6.7e4 / (j * N * N)).sqrt() / (2.0 * std::f64::consts::PI);
    println!("K1: {measured:.3} Hz, sqrt(K1/(J N^2))/(2 pi) = {expected:.3} Hz");
    rel(
        measured,
        expected,
        0.01,
        "locked-output frequency, K1 segment",
    );

    let phi_eq = catalogue_twist(70.0, 29.0, 108.0, 6.7e4, 1.1e5, 1.2e5);
    let mut params = lossless.to_vec();
    params.extend([("T_stall", 0.7), ("phi_start", phi_eq + 5e-5)]);
    let f = at_pressure(6.3 * BAR, &params);
    let measured = oscillation_frequency(&f, phi_eq, 2e-5, 0.15);
    let expected = (1.1e5 / (j * N * N)).sqrt() / (2.0 * std::f64::consts::PI);
    println!("K2: {measured:.3} Hz, sqrt(K2/(J N^2))/(2 pi) = {expected:.3} Hz");
    rel(
        measured,
        expected,
        0.01,
        "locked-output frequency, K2 segment",
    );
}

/// p_A sampled every `h` seconds for the next `duration` seconds from time `t` (advanced).
fn trace(f: &Fmu<Pm>, t: &mut f64, h: f64, duration: f64) -> Vec<f64> {
    let mut out = vec![f.get("p_A")];
    for _ in 0..(duration / h).round() as usize {
        assert_eq!(f.step(*t, h), fmi2OK, "{:?}", f.messages());
        *t += h;
        out.push(f.get("p_A"));
    }
    out
}

#[test]
fn valve_step_time_constant_zero_and_clamping() {
    // 0 -> 10 V step with tau_valve = 30 ms: 0 -> 6 bar, the 63.2 % point at tau (2 %), 6 bar at
    // the end (1e-6).
    let f = Fmu::<Pm>::initialized(true, &[], &[]);
    let mut t = 0.0;
    assert_eq!(f.get("p_A"), 0.0, "0 V gives 0 bar");
    assert_eq!(f.set("u_A", 10.0), fmi2OK);
    let h = 1e-4;
    let tr = trace(&f, &mut t, h, 0.5);
    let target = (1.0 - (-1.0f64).exp()) * 6.0 * BAR;
    let k = tr.iter().position(|&p| p >= target).unwrap();
    let t63 = h * ((k - 1) as f64 + (target - tr[k - 1]) / (tr[k] - tr[k - 1]));
    println!("63.2 % point at {:.4} ms (tau_valve 30 ms)", t63 * 1e3);
    rel(t63, 0.03, 0.02, "63.2 % time");
    rel(*tr.last().unwrap(), 6.0 * BAR, 1e-6, "final pressure");
    // Outside 0..10 V: clamped with one warning per excursion, the call returns fmi2Warning.
    assert_eq!(f.set("u_A", 12.0), fmi2Warning);
    let m = f.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert!(
        m[0].message
            .contains("u_A = 12 is outside its allowed range [0, 10] V")
            && m[0].message.contains("clamped to 10"),
        "{}",
        m[0].message
    );
    assert_eq!(f.set("u_A", 13.0), fmi2Warning);
    assert!(f.messages().is_empty(), "logged once");
    trace(&f, &mut t, 1e-3, 0.2);
    rel(f.get("p_A"), 6.0 * BAR, 1e-6, "clamped at 10 V: 6 bar");
    assert_eq!(f.set("u_A", 5.0), fmi2OK, "back in range");
    assert_eq!(f.set("u_A", -1.0), fmi2Warning);
    assert!(f.last_message().contains("clamped to 0"));
    trace(&f, &mut t, 1e-3, 1.0);
    assert!(f.get("p_A").abs() <= 1e-6 * 6.0 * BAR, "0 V: 0 bar");
    // Zero-point suppression: 0.05 V < u_zero = 0.1 V exhausts; 0.2 V gives 0.12 bar (1e-6).
    assert_eq!(f.set("u_A", 0.05), fmi2OK);
    trace(&f, &mut t, 1e-3, 1.0);
    assert!(f.get("p_A").abs() <= 1e-6 * 6.0 * BAR);
    assert_eq!(f.set("u_A", 0.2), fmi2OK);
    trace(&f, &mut t, 1e-3, 1.0);
    rel(f.get("p_A"), 0.12 * BAR, 1e-6, "0.2 V");
}

#[test]
fn second_order_valve_and_hysteresis_band() {
    // Critically damped second order, f 5 Hz: p = p_max (1 - (1 + w t) e^(-w t)) (1e-5 of p_max).
    let f = Fmu::<Pm>::initialized(
        true,
        &[("f_valve", 5.0), ("zeta_valve", 1.0)],
        &[("valveOrder", 2)],
    );
    let mut t = 0.0;
    assert_eq!(f.set("u_A", 10.0), fmi2OK);
    let h = 1e-3;
    let tr = trace(&f, &mut t, h, 0.6);
    let w = 2.0 * std::f64::consts::PI * 5.0;
    for (k, p) in tr.iter().enumerate() {
        let t = k as f64 * h;
        let exact = 6.0 * BAR * (1.0 - (1.0 + w * t) * (-w * t).exp());
        assert!(
            (p - exact).abs() <= 1e-5 * 6.0 * BAR,
            "t = {t}: {p} vs {exact}"
        );
    }
    // Hysteresis band 1 V: the play output settles at u - 0.5 V rising and u + 0.5 V falling,
    // rescaled by (u_h - 0.5) 10/9 so both branches meet at the ends: at 5 V rising
    // 4.0 x 10/9 V, falling 5.0 x 10/9 V (x 0.6 bar/V, 1e-6); 10 V gives 6 bar and 0 V vents the
    // port to 0 bar (1e-6 of 6 bar).
    let f = Fmu::<Pm>::initialized(true, &[("hysteresis", 1.0)], &[]);
    let mut t = 0.0;
    assert_eq!(f.set("u_A", 5.0), fmi2OK);
    trace(&f, &mut t, 1e-3, 1.0);
    rel(
        f.get("p_A"),
        4.0 * 10.0 / 9.0 * 0.6 * BAR,
        1e-6,
        "rising branch at 5 V",
    );
    assert_eq!(f.set("u_A", 10.0), fmi2OK);
    trace(&f, &mut t, 1e-3, 1.0);
    rel(f.get("p_A"), 6.0 * BAR, 1e-6, "10 V with hysteresis");
    assert_eq!(f.set("u_A", 5.0), fmi2OK);
    trace(&f, &mut t, 1e-3, 1.0);
    rel(
        f.get("p_A"),
        5.0 * 10.0 / 9.0 * 0.6 * BAR,
        1e-6,
        "falling branch at 5 V",
    );
    assert_eq!(f.set("u_A", 0.0), fmi2OK);
    trace(&f, &mut t, 1e-3, 1.0);
    assert!(
        f.get("p_A").abs() <= 1e-6 * 6.0 * BAR,
        "0 V with hysteresis: {}",
        f.get("p_A")
    );
}

#[test]
fn two_chambers_reverse_and_lock() {
    // Port B alone drives backward: locked stall torque -N eta T_stall f_T(6 bar) (1e-6); so does
    // port A with reverseDirection. Both ports at 6 bar: no torque at rest, and moving the shaft
    // meets a damper -2 T_stall f_T/(omega_free f_n) N^2 omega_out / eta_back (1e-6).
    let stall_6 = N * ETA_F * T_STALL * 0.95;
    let f = Fmu::<Pm>::initialized(true, &[("u_B", 10.0), ("p_B_start", 6.0 * BAR)], &[]);
    rel(steady(&f, 0.0, 1.0), -stall_6, 1e-6, "port B");
    let f = Fmu::<Pm>::new("rev", true);
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(
        unsafe { exosim::fmi2::export::enter_initialization_mode::<Pm>(f.c) },
        fmi2OK
    );
    let vr = common::vr::<Pm>("reverseDirection");
    assert_eq!(
        unsafe { exosim::fmi2::export::set_boolean::<Pm>(f.c, &vr, 1, &1) },
        fmi2OK
    );
    assert_eq!(f.set("u_A", 10.0), fmi2OK);
    assert_eq!(f.set("p_A_start", 6.0 * BAR), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
    rel(
        steady(&f, 0.0, 1.0),
        -stall_6,
        1e-6,
        "port A, reversed output",
    );
    assert!(f.get("omega_m").abs() <= 1e-6, "at rest");
    let both = [
        ("u_A", 10.0),
        ("u_B", 10.0),
        ("p_A_start", 6.0 * BAR),
        ("p_B_start", 6.0 * BAR),
    ];
    let f = Fmu::<Pm>::initialized(true, &both, &[]);
    assert!(steady(&f, 0.0, 0.5).abs() <= 1e-9 * stall_6, "held at rest");
    let f = Fmu::<Pm>::initialized(true, &both, &[]);
    let w_out = 1.0;
    let damper = -2.0 * T_STALL * 0.95 / (W_FREE * 0.99) * N * N * w_out / ETA_B;
    rel(
        steady(&f, w_out, 1.0),
        damper,
        1e-6,
        "locked motor as a damper",
    );
}

/// Spring energy [J] stored at twist `phi`: Simpson's rule over the stiffness characteristic
/// (2000 intervals; the parabolic roundings are integrated exactly, the kinks to ~1e-10).
fn spring_energy(m: &Pm, phi: f64) -> f64 {
    let n = 2000;
    let h = phi / n as f64;
    let k = |x: f64| twist_torque(x, m.stiffness(), m.kink_smoothing).0;
    let mut s = k(0.0) + k(phi);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * k(i as f64 * h);
    }
    s * h / 3.0
}

#[test]
fn energy_balance_pneumatic_work_in_is_work_out_plus_losses() {
    // Monolithic RK4 (dt = 2 us, 1.5 s) of the model with exact output-shaft motion theta_out =
    // 0.3 sin(2 pi t) and both valves varying, so the gear runs forward and back-driven and the
    // motor motors and brakes. Quadratures of every power; the balance
    //   W_pn = W_out + dE_kin + dE_spring + L_motor + L_viscous + L_gear + L_damping
    // holds to 1e-6 of the work the motor turns over (int |T_m w_m| dt); L_motor = W_pn - int T_m
    // w_m is >= 0 at every step with the port pressures above 1 bar (the catalogue line below
    // 3 bar is extrapolated), and the gear loss is >= -0.1 W (its switching band, P_eps = 1 W).
    let mut m = Pm {
        b_rotor: 2e-6,
        ..Pm::default()
    };
    let w = 2.0 * std::f64::consts::PI;
    let motion = |t: f64| (0.3 * (w * t).sin(), 0.3 * w * (w * t).cos());
    let valves = |t: f64| (6.0 + 4.0 * (3.0 * t).sin(), 4.0 + 2.0 * (5.0 * t).cos());
    (m.u_a, m.u_b) = valves(0.0);
    m.p_a_start = m.u_a * 0.6 * BAR;
    m.p_b_start = m.u_b * 0.6 * BAR;
    m.initialize(0.0).unwrap();
    const NS: usize = 10;
    // Augmented state: the model's states, then W_pn, W_motor, |W_motor|, W_out, L_visc, L_gear,
    // L_damp.
    let rhs = |m: &mut Pm, t: f64, s: &[f64; NS + 7]| -> ([f64; NS + 7], f64, f64) {
        (m.u_a, m.u_b) = valves(t);
        (m.theta_out, m.omega_out) = motion(t);
        m.set_states(&s[..NS]);
        let e = m.evaluate();
        let mut d = [0.0; NS + 7];
        d[..NS].copy_from_slice(&e.der);
        let pm = e.tau_m * m.omega_m;
        d[NS] = e.p_pn;
        d[NS + 1] = pm;
        d[NS + 2] = pm.abs();
        d[NS + 3] = e.p_mech;
        d[NS + 4] = m.b_rotor * m.omega_m * m.omega_m;
        d[NS + 5] = e.p_gear_loss;
        d[NS + 6] = m.c_twist * e.der[8] * e.der[8];
        (d, e.p_pn - pm, e.p_gear_loss)
    };
    let mut s = [0.0; NS + 7];
    m.get_states(&mut s[..NS]);
    let e0 = 0.5 * m.j_rotor * m.omega_m.powi(2) + spring_energy(&m, m.phi);
    let dt = 2e-6;
    let mut t = 0.0;
    let (mut back, mut fwd) = (0usize, 0usize);
    for _ in 0..750_000 {
        let (k1, l_motor, l_gear) = rhs(&mut m, t, &s);
        if m.p_a > 1.0 * BAR && m.p_b > 1.0 * BAR {
            assert!(l_motor >= 0.0, "motor loss {l_motor} W at t = {t}");
        }
        assert!(l_gear >= -0.1, "gear loss {l_gear} W at t = {t}");
        let p_g = m.evaluate().tau * m.omega_m / N;
        if p_g < -1.0 {
            back += 1;
        } else if p_g > 1.0 {
            fwd += 1;
        }
        let add = |a: &[f64; NS + 7], b: &[f64; NS + 7], h: f64| {
            std::array::from_fn::<f64, { NS + 7 }, _>(|i| a[i] + h * b[i])
        };
        let k2 = rhs(&mut m, t + dt / 2.0, &add(&s, &k1, dt / 2.0)).0;
        let k3 = rhs(&mut m, t + dt / 2.0, &add(&s, &k2, dt / 2.0)).0;
        let k4 = rhs(&mut m, t + dt, &add(&s, &k3, dt)).0;
        s = std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        t += dt;
    }
    m.set_states(&s[..NS]);
    let e1 = 0.5 * m.j_rotor * m.omega_m.powi(2) + spring_energy(&m, m.phi);
    let [w_pn, w_motor, w_abs, w_out, l_visc, l_gear, l_damp] = std::array::from_fn(|i| s[NS + i]);
    let l_motor = w_pn - w_motor;
    let balance = w_pn - (w_out + (e1 - e0) + l_motor + l_visc + l_gear + l_damp);
    println!(
        "W_pn {w_pn:.3} J = W_out {w_out:.3} + dE {:.3e} + L_motor {l_motor:.3} + L_visc {l_visc:.4} \
         + L_gear {l_gear:.3} + L_damp {l_damp:.4}; residual {balance:.3e} J of {w_abs:.3} J; \
         forward {fwd} / back-driven {back} steps",
        e1 - e0
    );
    assert!(
        fwd > 10_000 && back > 10_000,
        "both power flows: {fwd} {back}"
    );
    assert!(l_visc > 0.0 && l_gear > 0.0 && l_damp > 0.0);
    assert!(
        balance.abs() <= 1e-6 * w_abs,
        "energy residual {balance:e} J of {w_abs} J"
    );
}

/// Derivatives and outputs at a point, in Jacobian row order.
fn rows(m: &Pm, x: [f64; NC]) -> Vec<f64> {
    let e = m.eval(x);
    let mut r = e.der.to_vec();
    r.extend([
        x[0], x[1], x[7], x[8], x[9], e.tau, e.tau_m, e.q_air, e.p_mech, e.p_pn,
    ]);
    r
}

#[test]
fn analytic_jacobian_matches_central_differences() {
    // Operating points away from the kinks (table rows, stiffness roundings, efficiency band,
    // zero speed): forward and back-driven, both valve orders, hysteresis, reversed output,
    // catalogue and gauge-ratio factors. Central differences (increment 1e-6 of the magnitude,
    // at least 1e-6 of the nominal): 1e-6 relative plus 1e-8 of the row's largest entry.
    let points: [[f64; NC]; 4] = [
        [
            4.5e5, 1.2e5, 3e5, -2e5, 7.5, 2.2, 31.0, 350.0, 4.6e-4, 25.0, 8.0, 2.0, 0.3, 2.0,
        ],
        [
            2.2e5, 5.5e5, -1e5, 4e4, 3.1, 9.2, -12.0, -600.0, -9.1e-4, -40.0, 3.0, 9.0, -0.1, -4.0,
        ],
        [
            6.6e5, 0.5e5, 0.0, 0.0, 9.9, 0.3, 5.0, 1200.0, -1.4e-3, 0.0, 9.7, 0.5, 0.0, 13.0,
        ],
        [
            3.5e5, 3.5e5, 0.0, 0.0, 5.0, 5.0, 0.0, -200.0, 2e-4, 12.0, 6.0, 6.0, 0.5, 1.0,
        ],
    ];
    let variants = [
        Pm::default(),
        Pm {
            valve_order: 2,
            hysteresis: 0.5,
            k_correction: 3.0,
            b_rotor: 1e-5,
            ..Pm::default()
        },
        Pm {
            reverse_direction: true,
            correction: 2,
            ..Pm::default()
        },
    ];
    let names: Vec<&str> = exosim::model::real_outputs::<Pm>()
        .iter()
        .map(|&vr| Pm::VARIABLES[vr as usize].name)
        .collect();
    assert_eq!(
        names,
        ["p_A", "p_B", "omega_m", "phi", "tau_FB", "tau", "tau_m", "Q_air", "P_mech", "P_pn"],
        "the output rows of `rows`"
    );
    let state_names: Vec<&str> = Pm::STATE_VRS
        .iter()
        .map(|&vr| Pm::VARIABLES[vr as usize].name)
        .collect();
    assert_eq!(
        state_names,
        ["p_A", "p_B", "r_A", "r_B", "uh_A", "uh_B", "theta_m", "omega_m", "phi", "tau_FB"]
    );
    let nominal = [
        1e5, 1e5, 1e6, 1e6, 1.0, 1.0, 100.0, 100.0, 1e-3, 10.0, 1.0, 1.0, 1.0, 1.0,
    ];
    for base in &variants {
        for x in points {
            let mut m = base.clone();
            m.set_states(&x[..10]);
            (m.u_a, m.u_b, m.theta_out, m.omega_out) = (x[10], x[11], x[12], x[13]);
            let mut an = exosim::model::Jacobian::zeros(20, NC);
            assert!(m.jacobian(0.0, &mut an));
            for c in 0..NC {
                let h = 1e-6 * x[c].abs().max(nominal[c]);
                let (mut up, mut down) = (x, x);
                up[c] += h;
                down[c] -= h;
                let (fu, fd) = (rows(&m, up), rows(&m, down));
                for r in 0..20 {
                    let num = (fu[r] - fd[r]) / (2.0 * h);
                    let scale = (0..NC).map(|k| an.get(r, k).abs()).fold(0.0, f64::max);
                    let a = an.get(r, c);
                    assert!(
                        (a - num).abs() <= 1e-6 * num.abs() + 1e-8 * scale,
                        "J[{r}][{c}] analytic {a} vs {num} at {x:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn bad_parameters_are_refused_naming_parameter_value_and_limit() {
    let f = Fmu::<Pm>::new("bad", true);
    assert_eq!(f.set("N", -100.0), fmi2Error);
    let m = f.last_message();
    assert!(
        m.contains("N = -100 is outside its allowed range [1, inf)"),
        "{m}"
    );
    assert_eq!(f.set("eta_forward", 1.2), fmi2Error);
    let m = f.last_message();
    assert!(
        m.contains("eta_forward = 1.2 is outside its allowed range [0, 1]"),
        "{m}"
    );
    assert_eq!(f.set("J_rotor", -1e-5), fmi2Error);
    assert!(f.last_message().contains("J_rotor = -1e-5"));
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(
        unsafe { exosim::fmi2::export::enter_initialization_mode::<Pm>(f.c) },
        fmi2OK
    );
    for (name, value, good, expected) in [
        (
            "J_rotor",
            0.0,
            2e-5,
            "J_rotor = 0 kg.m2 must be positive (> 0)",
        ),
        ("eta_forward", 0.0, 0.8, "eta_forward = 0 must be in (0, 1]"),
        ("eta_back", 0.0, 0.7, "eta_back = 0 must be in (0, 1]"),
        (
            "T1",
            120.0,
            29.0,
            "T1 = 120 N.m must be smaller than T2 = 108 N.m",
        ),
        (
            "Q_stall",
            0.01,
            1.5e-3,
            "Q_stall = 0.01 m3/s must not exceed Q_free = 0.0045 m3/s",
        ),
    ] {
        assert_eq!(f.set(name, value), fmi2OK);
        assert_eq!(f.exit_init(), fmi2Error, "{name} = {value}");
        let m = f.last_message();
        assert!(m.contains(expected), "{m}");
        assert_eq!(f.set(name, good), fmi2OK);
    }
    assert_eq!(f.exit_init(), fmi2OK);
}
