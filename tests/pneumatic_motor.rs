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

const Q_STALL: f64 = 1.5e-3;
const Q_FREE: f64 = 4.5e-3;
const P_ATM: f64 = 101325.0;

/// The Atlas Copco correction factors of physics.md 2.1 relative to 6.3 bar, written out again
/// here: pressure [bar], speed, torque, air consumption.
const TABLE: [(f64, f64, f64, f64); 5] = [
    (7.0, 1.01, 1.09, 1.11),
    (6.0, 0.99, 0.95, 0.96),
    (5.0, 0.93, 0.79, 0.77),
    (4.0, 0.85, 0.63, 0.61),
    (3.0, 0.73, 0.48, 0.44),
];

/// The model's stated factor law (README, PneumaticMotor; the oracle of the sweeps): the rows of
/// `TABLE`, the reference row 6.3 bar (all 1) and the documented 0 bar row (all 0), interpolated
/// linearly, the 6.3-7 bar segment extended above 7 bar. Returns (speed, torque, air).
fn law(p_bar: f64) -> (f64, f64, f64) {
    let mut rows = vec![(0.0, 0.0, 0.0, 0.0), (6.3, 1.0, 1.0, 1.0)];
    rows.extend(TABLE);
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let i = (1..rows.len())
        .find(|&i| p_bar <= rows[i].0)
        .unwrap_or(rows.len() - 1);
    let (a, b) = (rows[i - 1], rows[i]);
    let s = (p_bar - a.0) / (b.0 - a.0);
    (
        a.1 + s * (b.1 - a.1),
        a.2 + s * (b.2 - a.2),
        a.3 + s * (b.3 - a.3),
    )
}

/// Free-air flow of one port [m^3/s] by the stated law: f_Q (Q_stall + (Q_free - Q_stall)
/// clamp(x, 0, 1)), x the speed along the port's direction over its free speed; `correction` 1
/// (catalogue, `law`) or 2 (gauge ratio: f_Q = (p_atm + p)/(p_atm + 6.3 bar), f_n = 1).
fn port_flow(correction: i32, p: f64, w_dir: f64) -> f64 {
    let (f_n, _, f_q) = if correction == 2 {
        (1.0, 0.0, (P_ATM + p) / (P_ATM + 6.3 * BAR))
    } else {
        law(p / BAR)
    };
    if f_q == 0.0 {
        return 0.0;
    }
    let x = (w_dir / (W_FREE * f_n)).clamp(0.0, 1.0);
    f_q * (Q_STALL + (Q_FREE - Q_STALL) * x)
}

fn rel(actual: f64, expected: f64, tol: f64, what: &str) {
    let e = (actual - expected).abs() / expected.abs();
    assert!(
        e <= tol,
        "{what}: {actual} vs {expected}, {e:.3e} relative (allowed {tol:e})"
    );
}

/// A CS instance after initialization with `params`, port A held at `p` [Pa] by valve A.
fn at_pressure(p: f64, params: &[(&str, f64)]) -> Fmu<Pm> {
    at_pressure_ints(p, params, &[])
}

/// `at_pressure` with Integer parameters too.
fn at_pressure_ints(p: f64, params: &[(&str, f64)], ints: &[(&str, i32)]) -> Fmu<Pm> {
    let mut all = vec![
        ("p_max", 7.0 * BAR),
        ("u_A", 10.0 * p / (7.0 * BAR)),
        ("p_A_start", p),
    ];
    all.extend_from_slice(params);
    Fmu::<Pm>::initialized(true, &all, ints)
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
    stall_and_free_speed_ints(p, &[])
}

/// `stall_and_free_speed` with Integer parameters (`correction`). The free speed extrapolates
/// from two torques (it amplifies their errors about threefold) and is checked to 1e-6: the
/// integration runs at 1e-8, and for 1 s (after 0.5 s the speed factor at 0.5 bar is still
/// 1.4e-6 off, the same at tolerances 1e-6, 1e-8 and 1e-10: the motor is not yet steady).
fn stall_and_free_speed_ints(p: f64, ints: &[(&str, i32)]) -> (f64, f64) {
    let tight = [("solver.relativeTolerance", 1e-8)];
    let stall = steady(&at_pressure_ints(p, &tight, ints), 0.0, 1.0);
    let w2 = 0.5 * W_FREE / N;
    let t2 = steady(&at_pressure_ints(p, &tight, ints), w2, 1.0);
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
    for (p_bar, f_n, f_t, _) in TABLE {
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
    // The gauge-ratio option: torque p/p_ref and free speed unchanged (speed factor 1) at 0.5,
    // 3.15, 5 and 7 bar (1e-6).
    for p_bar in [0.5, 3.15, 5.0, 7.0] {
        let (stall, free) = stall_and_free_speed_ints(p_bar * BAR, &[("correction", 2)]);
        println!(
            "gauge ratio, {p_bar} bar: torque factor {:.6}, speed factor {:.6}",
            stall / stall_ref,
            free / free_ref
        );
        rel(
            stall / stall_ref,
            p_bar / 6.3,
            1e-6,
            &format!("gauge-ratio torque factor at {p_bar} bar"),
        );
        rel(
            free / free_ref,
            1.0,
            1e-6,
            &format!("gauge-ratio speed factor at {p_bar} bar"),
        );
    }
}

#[test]
fn air_consumption_follows_the_stated_law() {
    // Steady Q_air at stall and at 50 % of the port's free speed (the speed from the table, so
    // x = 0.5) at 3, 4, 5, 6, 6.3, 7 bar: f_Q (Q_stall + (Q_free - Q_stall) x) with f_Q the
    // table's air factor (1e-6 relative; at 6.3 bar Q_stall = 90 and 0.5 (90 + 270) = 180 NL/min).
    // Beyond the free speed it stays at f_Q Q_free (x = 1.5). The vented port B adds f_Q(0) Q_stall:
    // 0 with the catalogue. The gauge-ratio option: f_Q = (p_atm + p)/(p_atm + p_ref) with speed
    // factor 1 (1e-6), which leaves p_atm/(p_atm + p_ref) Q_stall = 12.5 NL/min at a vented port
    // (its air carries no power: P_pn = 0 with both ports vented, exactly).
    let mut rows: Vec<(f64, f64, f64)> = TABLE.iter().map(|r| (r.0, r.1, r.3)).collect();
    rows.push((6.3, 1.0, 1.0));
    for (p_bar, f_n, f_q) in rows {
        for x in [0.0, 0.5, 1.5] {
            let f = at_pressure(p_bar * BAR, &[]);
            steady(&f, x * W_FREE * f_n / N, 0.5);
            let q = f.get("Q_air");
            let expected = f_q * (Q_STALL + (Q_FREE - Q_STALL) * x.min(1.0));
            println!(
                "{p_bar} bar, x = {x}: Q_air {:.4} NL/min (law {:.4})",
                q * 6e4,
                expected * 6e4
            );
            rel(q, expected, 1e-6, &format!("Q_air at {p_bar} bar, x = {x}"));
        }
    }
    for p_bar in [0.5, 3.0, 6.3] {
        for x in [0.0, 0.5] {
            let f = at_pressure_ints(p_bar * BAR, &[], &[("correction", 2)]);
            steady(&f, x * W_FREE / N, 0.5);
            let expected = (P_ATM + p_bar * BAR) / (P_ATM + 6.3 * BAR)
                * (Q_STALL + (Q_FREE - Q_STALL) * x)
                + P_ATM / (P_ATM + 6.3 * BAR) * Q_STALL;
            rel(
                f.get("Q_air"),
                expected,
                1e-6,
                &format!("gauge-ratio Q_air at {p_bar} bar, x = {x}"),
            );
        }
    }
    let f = Fmu::<Pm>::initialized(true, &[], &[("correction", 2)]);
    f.run(0.0, 1e-3, 0.1);
    rel(
        f.get("Q_air"),
        2.0 * P_ATM / (P_ATM + 6.3 * BAR) * Q_STALL,
        1e-12,
        "gauge ratio, both ports vented",
    );
    assert_eq!(f.get("P_pn"), 0.0);
}

#[test]
fn isothermal_power_of_the_air_bounds_the_shaft_power() {
    // A motor cannot deliver more than the isothermal work of its air: P_pn >= tau_m omega_m at
    // every gauge pressure 0.01..7 bar (0.01-0.5 bar in 14 points, then 0.6..7 in 0.1 bar) and
    // 401 speeds from stall to the free speed of the stated law, port A driving forward and port
    // B backward, both corrections; read from the model's outputs (an inequality, no tolerance).
    // The sweep's end is the model's free speed: tau_m = 0 there (1e-12 N.m). Printed: the
    // smallest ratio P_pn/(tau_m omega_m) and where. The model refuses parameters for which the
    // ratio would fall below 1 (checked on both sides of the measured minimum, +-0.1 %).
    let mut pressures = vec![
        0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5,
    ];
    pressures.extend((6..=70).map(|k| k as f64 * 0.1));
    for correction in [1, 2] {
        let mut worst = (f64::INFINITY, 0.0, 0.0, "");
        for &p_bar in &pressures {
            let w_free = if correction == 1 {
                W_FREE * law(p_bar).0
            } else {
                W_FREE
            };
            for port in ["A", "B"] {
                for k in 0..=400 {
                    let w = w_free * k as f64 / 400.0;
                    let mut m = Pm {
                        correction,
                        p_max: 7.0 * BAR,
                        ..Pm::default()
                    };
                    if port == "A" {
                        (m.p_a, m.omega_m) = (p_bar * BAR, w);
                    } else {
                        (m.p_b, m.omega_m) = (p_bar * BAR, -w);
                    }
                    m.calculate(0.0);
                    let shaft = m.tau_m * m.omega_m;
                    assert!(
                        m.p_pn >= shaft,
                        "correction {correction}, port {port}, {p_bar} bar, {w} rad/s: P_pn {} W < shaft {shaft} W",
                        m.p_pn
                    );
                    if k == 400 {
                        assert!(m.tau_m.abs() <= 1e-12, "free speed: tau_m {}", m.tau_m);
                    }
                    if shaft > 0.0 && m.p_pn / shaft < worst.0 {
                        worst = (m.p_pn / shaft, p_bar, w, port);
                    }
                }
            }
        }
        let (ratio, p_bar, w, port) = worst;
        println!(
            "correction {correction}: smallest P_pn/(tau_m omega_m) = {ratio:.4} at {p_bar} bar, \
             {w:.2} rad/s, port {port}"
        );
        assert!(ratio >= 1.0);
        if correction == 1 {
            // The minimum lies on the 3 bar row, which the model's own check also visits.
            for (factor, ok) in [(0.999, true), (1.001, false)] {
                let m = Pm {
                    t_stall: T_STALL * ratio * factor,
                    p_max: 7.0 * BAR,
                    ..Pm::default()
                };
                let r = m.validate();
                assert_eq!(r.is_ok(), ok, "T_stall x {}: {r:?}", ratio * factor);
                if let Err(e) = r {
                    println!("{e}");
                    assert!(
                        e.contains("T_stall = ") && e.contains("must not exceed 1"),
                        "{e}"
                    );
                }
            }
        }
    }
}

#[test]
fn overrun_brakes_on_the_line_then_saturates() {
    // Driven beyond its free speed a port brakes with the line's slope down to -T_stall f_T at
    // twice its free speed and holds that beyond; driven backward it resists on the line up to
    // 2 T_stall f_T at minus the free speed and holds that beyond: tau_m = T_stall f_T (1 -
    // clamp(x, -1, 2)) (1e-6 of T_stall f_T; the rounding at the ends is +-0.05 in x, not
    // sampled). The gear is back-driven in all cases: tau = tau_m N/eta_back (1e-6). Q_air is
    // f_Q Q_free beyond the free speed and f_Q Q_stall backward (1e-6), and the motor's loss
    // P_pn - tau_m omega_m is positive. At 6.3 bar and at 0.3 bar (free speed 76.4 rad/s, where a
    // moving body overruns the motor at 0.76 rad/s of the output). 2 s to settle: where the torque
    // saturates the line no longer damps the rotor, only c_twist does (0.5 s leaves 5e-4).
    for p_bar in [6.3, 0.3] {
        let (f_n, f_t, f_q) = law(p_bar);
        let t_st = T_STALL * f_t;
        for x in [1.25, 1.5, 1.9, 2.5, 4.0, -0.25, -0.5, -0.9, -1.5, -3.0] {
            let f = at_pressure(p_bar * BAR, &[]);
            let tau = steady(&f, x * W_FREE * f_n / N, 2.0);
            let tau_m = f.get("tau_m");
            let expected = t_st * (1.0 - x.clamp(-1.0, 2.0));
            assert!(
                (tau_m - expected).abs() <= 1e-6 * t_st,
                "{p_bar} bar, x = {x}: tau_m {tau_m} vs {expected}"
            );
            rel(tau, tau_m * N / ETA_B, 1e-6, "back-driven torque ratio");
            let q = if x > 0.0 { Q_FREE } else { Q_STALL } * f_q;
            rel(f.get("Q_air"), q, 1e-6, &format!("Q_air at x = {x}"));
            let loss = f.get("P_pn") - tau_m * f.get("omega_m");
            assert!(loss > 0.0, "motor loss {loss} W");
        }
    }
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
fn two_chambers_reverse_and_damper() {
    // Port B alone drives backward: locked stall torque -N eta T_stall f_T(6 bar) (1e-6); so does
    // port A with reverseDirection. Both ports at 6 bar: no torque at rest, and moving the shaft
    // meets a damper -2 T_stall f_T/(omega_free f_n) N^2 omega_out / eta_back (1e-6). The motor's
    // torque is linear in the speed down to 0 (tau_m = -2 T_stall f_T/(omega_free f_n) omega_m at
    // 1, 0.1 and 0.01 rad/s of the output, 1e-6): no holding torque, a steady load is not held, the
    // shaft creeps at load/damping. (At the output, below omega_eps = 0.05 rad/s the gear blends
    // toward eta_forward, so the output torque is checked at 1 rad/s only.)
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
    let slope = -2.0 * T_STALL * 0.95 / (W_FREE * 0.99);
    for w_out in [1.0, 0.1, 0.01] {
        let f = Fmu::<Pm>::initialized(true, &both, &[]);
        let tau = steady(&f, w_out, 1.0);
        rel(
            f.get("tau_m"),
            slope * N * w_out,
            1e-6,
            &format!("both ports pressurised: motor damper at {w_out} rad/s"),
        );
        if w_out == 1.0 {
            rel(tau, slope * N * N * w_out / ETA_B, 1e-6, "output damper");
        }
    }
}

#[test]
fn k_correction_pulls_the_twist_toward_the_angles() {
    // Output shaft at rest (omega_out = 0), valve A at 6 bar so the rotor is loaded; after
    // initialization theta_out is moved by delta = 1e-4 rad and held. The mismatch e = theta_m/N -
    // theta_out - phi obeys de/dt = (omega_out - der(theta_out)) - k e = -k e whatever the rotor
    // does, so with k_correction = 20/s e(t) = -delta exp(-k t) (1e-6 of delta; integrator
    // tolerance 1e-10), and the torque settles at the stall torque again: the twist stays where the
    // motor holds it and the rotor follows the angle. With k_correction = 0 the twist ignores the
    // angle: e stays -delta (1e-9 of delta).
    let delta = 1e-4;
    for k in [20.0, 0.0] {
        let f = Fmu::<Pm>::initialized(
            true,
            &[
                ("k_correction", k),
                ("u_A", 10.0),
                ("p_A_start", 6.0 * BAR),
                ("solver.relativeTolerance", 1e-10),
            ],
            &[],
        );
        f.run(0.0, 1e-3, 0.3);
        assert_eq!(f.set("theta_out", delta), fmi2OK);
        let mismatch = |f: &Fmu<Pm>| f.get("theta_m") / N - delta - f.get("phi");
        rel(mismatch(&f), -delta, 1e-9, "mismatch at the start");
        let mut t = 0.3;
        for _ in 0..4 {
            t = f.run(t, 1e-3, t + 0.05);
            let expected = -delta * (-k * (t - 0.3)).exp();
            let e = mismatch(&f);
            println!(
                "k_correction {k}: t - t0 = {:.2} s, e = {e:.6e} (expected {expected:.6e})",
                t - 0.3
            );
            let tol = if k > 0.0 { 1e-6 } else { 1e-9 };
            assert!(
                (e - expected).abs() <= tol * delta,
                "k_correction {k}, t = {t}: e {e} vs {expected}"
            );
        }
        rel(
            f.get("tau"),
            N * ETA_F * T_STALL * 0.95,
            1e-4,
            "stall torque held",
        );
    }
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

/// Gear loss [W] by the stated law (README): the motor side takes T_load = tau/N (g/eta_forward +
/// (1 - g) eta_back) from the rotor, g the smoothstep of z = clamp((sign(tau) w_g + omega_eps)/
/// omega_eps, 0, 1) (forward g = 1, back-driven g = 0, omega_eps = 0.05 rad/s), while the output
/// side passes tau w_g (w_g = omega_m/N, no reversal).
fn gear_loss(tau: f64, w_m: f64) -> f64 {
    let w_g = w_m / N;
    let along = if tau >= 0.0 { w_g } else { -w_g };
    let z = ((along + 0.05) / 0.05).clamp(0.0, 1.0);
    let g = z * z * (3.0 - 2.0 * z);
    tau / N * (g / ETA_F + (1.0 - g) * ETA_B) * w_m - tau * w_g
}

#[test]
fn energy_balance_pneumatic_work_in_is_work_out_plus_losses() {
    // Co-Simulation through the C ABI, H = 2e-5 s for 1.5 s, solver tolerance 1e-10; inputs set
    // at each communication point and held over the step: theta_out = 0.5 sin(2 pi t), omega_out
    // its derivative, valves u_A = 5 + 4.9 sin(3 t), u_B = 4 + 3.9 cos(5 t) (both down to 0.1 V,
    // at the zero-point suppression), so the gear runs forward and back-driven and the ports run
    // on their lines, overrun and pushed backward. Every power is computed here from the outputs
    // (p_A, p_B, Q_air, tau, tau_m, omega_m, phi) and the inputs, by the trapezoid rule over each
    // step (outputs read just after setting the inputs and at the end of the step):
    //   pneumatic  P_pn = p_atm sum_i Q_i ln(1 + p_i/p_atm), Q_i by the stated per-port law (their
    //              sum must equal the output Q_air, 1e-12 of Q_free; the output P_pn must equal
    //              this, 1e-12 relative plus 1e-12 W)
    //   motor      T_m omega_m (tau_m, omega_m);   output  tau omega_out
    //   viscous    b_rotor omega_m^2;   damping  c_twist (omega_m/N - omega_out)^2
    //   gear       `gear_loss` (its own definition);   stored  J omega_m^2/2 + int K(phi) dphi
    // The isothermal power bounds the shaft power, it does not equal it: the motor's loss
    // P_pn - T_m omega_m must be >= 0 at every sample (no tolerance), and the work the motor
    // turns over must balance the rest,
    //   W_motor = W_out + dE + L_visc + L_gear + L_damp   within 1e-6 of int |T_m omega_m| dt
    // (measured -8.2e-7, -2.5e-7, -6.3e-8 at H = 4e-5, 2e-5, 1e-5 s before the speed-based
    // efficiency blend, -2.4e-7 at 2e-5 s with it: the trapezoid rule's error,
    // falling like H^1.8-H^2, so the balance itself holds beyond it; integrator tolerance 1e-10),
    // so that W_pn = W_out + dE + L_motor + L_visc + L_gear + L_damp with L_motor = W_pn - W_motor
    // >= 0. The ways to reach those regions are counted (each must be visited).
    let h = 2e-5;
    let steps = 75_000;
    let b_rotor = 2e-6;
    let f = Fmu::<Pm>::initialized(
        true,
        &[
            ("b_rotor", b_rotor),
            ("u_A", 5.0),
            ("u_B", 7.9),
            ("p_A_start", 5.0 * 0.6 * BAR),
            ("p_B_start", 7.9 * 0.6 * BAR),
            ("solver.relativeTolerance", 1e-10),
        ],
        &[],
    );
    let m = Pm::default();
    let (j, c) = (m.j_rotor, m.c_twist);
    let wv = 2.0 * std::f64::consts::PI;
    let inputs = |t: f64| {
        [
            5.0 + 4.9 * (3.0 * t).sin(),
            4.0 + 3.9 * (5.0 * t).cos(),
            0.5 * (wv * t).sin(),
            0.5 * wv * (wv * t).cos(),
        ]
    };
    #[derive(Clone, Copy)]
    struct Sample {
        pn: f64,
        pn_out: f64,
        motor: f64,
        out: f64,
        visc: f64,
        damp: f64,
        gear: f64,
    }
    let (mut overrun, mut brake, mut backward) = (0usize, 0usize, 0usize);
    let (mut fwd, mut back) = (0usize, 0usize);
    let mut sample = |w_out: f64| {
        let (p_a, p_b, w_m, tau) = (f.get("p_A"), f.get("p_B"), f.get("omega_m"), f.get("tau"));
        let (q_a, q_b) = (port_flow(1, p_a, w_m), port_flow(1, p_b, -w_m));
        let q_air = f.get("Q_air");
        assert!(
            (q_a + q_b - q_air).abs() <= 1e-12 * Q_FREE,
            "Q_air {q_air} vs the law {}",
            q_a + q_b
        );
        let pn = P_ATM * (q_a * (p_a / P_ATM).ln_1p() + q_b * (p_b / P_ATM).ln_1p());
        let pn_out = f.get("P_pn");
        assert!(
            (pn_out - pn).abs() <= 1e-12 * pn + 1e-12,
            "P_pn {pn_out} vs {pn}"
        );
        let motor = f.get("tau_m") * w_m;
        assert!(pn - motor >= 0.0, "motor loss {} W", pn - motor);
        for (p, w) in [(p_a, w_m), (p_b, -w_m)] {
            let x = w / (W_FREE * law(p / BAR).0);
            if p > 0.01 * BAR && x > 1.0 && x < 1.95 {
                overrun += 1;
            } else if p > 0.01 * BAR && x > 2.05 {
                brake += 1;
            } else if p > 0.01 * BAR && x < -1.05 {
                backward += 1;
            }
        }
        let p_g = tau * w_m / N;
        if p_g > 1.0 {
            fwd += 1;
        } else if p_g < -1.0 {
            back += 1;
        }
        Sample {
            pn,
            pn_out,
            motor,
            out: tau * w_out,
            visc: b_rotor * w_m * w_m,
            damp: c * (w_m / N - w_out).powi(2),
            gear: gear_loss(tau, w_m),
        }
    };
    let stored = |f: &Fmu<Pm>| 0.5 * j * f.get("omega_m").powi(2) + spring_energy(&m, f.get("phi"));
    let e0 = stored(&f);
    // Work: pn, pn (output), motor, |motor|, out, visc, damp, gear.
    let mut w = [0.0f64; 8];
    let mut t = 0.0;
    for _ in 0..steps {
        let [u_a, u_b, th, w_out] = inputs(t);
        for (name, v) in [
            ("u_A", u_a),
            ("u_B", u_b),
            ("theta_out", th),
            ("omega_out", w_out),
        ] {
            assert_eq!(f.set(name, v), fmi2OK);
        }
        let s0 = sample(w_out);
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
        t += h;
        let s1 = sample(w_out);
        let add = [
            (s0.pn, s1.pn),
            (s0.pn_out, s1.pn_out),
            (s0.motor, s1.motor),
            (s0.motor.abs(), s1.motor.abs()),
            (s0.out, s1.out),
            (s0.visc, s1.visc),
            (s0.damp, s1.damp),
            (s0.gear, s1.gear),
        ];
        for (k, (a, b)) in add.iter().enumerate() {
            w[k] += 0.5 * h * (a + b);
        }
    }
    let de = stored(&f) - e0;
    let [w_pn, w_pn_out, w_motor, w_abs, w_out, l_visc, l_damp, l_gear] = w;
    let l_motor = w_pn - w_motor;
    let residual = w_motor - (w_out + de + l_visc + l_gear + l_damp);
    println!(
        "W_pn {w_pn:.4} J (output P_pn integrated: {w_pn_out:.4} J) = W_out {w_out:.4} + dE {de:.3e} \
         + L_motor {l_motor:.4} + L_visc {l_visc:.4} + L_gear {l_gear:.4} + L_damp {l_damp:.4}; \
         residual {residual:.3e} J of {w_abs:.4} J ({:.2e}); samples: gear forward {fwd} / back-driven \
         {back}, a port above 0.01 bar overrun on its line {overrun} / braking saturated {brake} / pushed backward \
         saturated {backward}",
        residual / w_abs
    );
    assert!(
        fwd > 10_000 && back > 10_000,
        "both power flows: {fwd} {back}"
    );
    assert!(
        overrun > 1_000 && brake > 1_000 && backward > 1_000,
        "{overrun} {brake} {backward}"
    );
    assert!(l_motor > 0.0 && l_visc > 0.0 && l_gear > 0.0 && l_damp > 0.0);
    assert!(
        residual.abs() <= 1e-6 * w_abs,
        "energy residual {residual:e} J of {w_abs} J"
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
    // The last point puts port A inside the rounding at twice its free speed (x = 1.99).
    let points: [[f64; NC]; 6] = [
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
        [
            6.5e5, 0.8e5, 0.0, 0.0, 6.2, 1.3, 3.0, 2090.0, 1e-4, 7.0, 6.5, 0.8, 0.0, 20.0,
        ],
        // inside the efficiency blend: w_g = -0.02 rad/s against a positive torque
        [
            4.3e5, 1.2e5, 0.0, 0.0, 6.1, 2.1, 1.0, -2.0, 3e-4, 20.0, 6.0, 2.0, 0.1, -0.01,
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

#[test]
fn torque_feedback_is_a_first_order_sensor_of_the_output_torque() {
    // tau_FB starts at the output torque (a twist phi_start of 2e-4 rad: tau = K1 phi = 13.4 N m),
    // and der(tau_FB) = 2 pi f_sensor (tau - tau_FB) (1e-12) with tau_FB away from tau, at the
    // default 10 Hz and at 35 Hz.
    for f in [10.0, 35.0] {
        let mut m = Pm {
            phi_start: 2e-4,
            f_sensor: f,
            ..Pm::default()
        };
        m.initialize(0.0).unwrap();
        let e = m.evaluate();
        assert!(
            (m.tau_fb - e.tau).abs() <= 1e-12 * e.tau.abs(),
            "start {} vs {}",
            m.tau_fb,
            e.tau
        );
        assert!(e.tau > 13.0, "{}", e.tau);
        let mut x = vec![0.0; Pm::N_STATES];
        m.get_states(&mut x);
        let fb = Pm::STATE_VRS
            .iter()
            .position(|&vr| Pm::VARIABLES[vr as usize].name == "tau_FB")
            .unwrap();
        x[fb] = 0.25 * e.tau;
        m.set_states(&x);
        let d = m.evaluate().der[fb];
        let expected = 2.0 * std::f64::consts::PI * f * (e.tau - 0.25 * e.tau);
        assert!(
            (d - expected).abs() <= 1e-12 * expected.abs(),
            "{d} vs {expected}"
        );
    }
}

#[test]
fn gear_loss_inside_the_efficiency_blend_stays_above_its_bound() {
    // Inside the blend (gear speed against the torque in [-omega_eps, 0]) the loss
    // tau w_g (e - 1) can be negative; it stays above -0.042 |tau| omega_eps (the bound the
    // README states), and is >= 0 outside the band. 2001 speeds across and beyond the band, both
    // torque signs, both directions, omega_eps 0.05 and 0.2 rad/s; measured minimum printed.
    for omega_eps in [0.05, 0.2] {
        for reverse in [false, true] {
            let mut m = Pm {
                omega_eps,
                reverse_direction: reverse,
                ..Pm::default()
            };
            m.initialize(0.0).unwrap();
            let mut worst = 0.0f64;
            for phi in [3e-4, -3e-4] {
                for i in 0..=2000 {
                    let w_g = -0.3 + 0.6 * i as f64 / 2000.0;
                    let mut x = m.point();
                    x[8] = phi;
                    x[7] = w_g * N * m.direction();
                    x[13] = 0.0; // omega_out: the twist rate is w_g
                    let e = m.eval(x);
                    let bound = -0.042 * e.tau.abs() * omega_eps;
                    assert!(
                        e.p_gear_loss >= bound,
                        "loss {} W below {bound} at w_g {w_g}, tau {}",
                        e.p_gear_loss,
                        e.tau
                    );
                    let along = w_g * e.tau.signum();
                    if along >= 0.0 || along <= -omega_eps {
                        assert!(
                            e.p_gear_loss >= -1e-12 * e.tau.abs(),
                            "{} at {w_g}",
                            e.p_gear_loss
                        );
                    }
                    worst = worst.min(e.p_gear_loss / (e.tau.abs() * omega_eps));
                }
            }
            println!("omega_eps {omega_eps}, reverse {reverse}: min loss / (|tau| omega_eps) = {worst:.4}");
            assert!(worst < -0.03, "the bound is near-tight: {worst}");
        }
    }
}

#[test]
fn hold_traps_the_air_and_locks_the_output() {
    // Both valves at 10 V, both ports at 6 bar; with `hold` on, the output shaft is turned by
    // 0.02 rad (0.2 rad/s for 0.1 s) and then held still for 0.9 s (RK4, 2e-6 s). Checks:
    // - no air flows (Q_air = 0, P_pn = 0) and the trapped air follows its isothermal law exactly,
    //   (p_A + p_atm) exp(D theta_m/V) and (p_B + p_atm) exp(-D theta_m/V) constant (1e-9);
    // - at rest the output torque is the static equilibrium of that air spring: tau = N eta_f
    //   T_stall (f_T(p_A) - f_T(p_B)) with theta_m = N (theta_out + phi), tau = K1 phi, solved by
    //   fixed-point iteration (1e-3 of tau; measured below): about -15 N m, the air spring holding
    //   about 770 N m/rad at the output;
    // - without hold the same motion leaves almost no torque at rest (the valves refill the
    //   ports): below 2 % of the held torque.
    let run = |hold: bool| {
        let mut m = Pm {
            hold,
            u_a: 10.0,
            u_b: 10.0,
            p_a_start: 6.0 * BAR,
            p_b_start: 6.0 * BAR,
            ..Pm::default()
        };
        m.initialize(0.0).unwrap();
        let n = Pm::N_STATES;
        let mut x = vec![0.0; n];
        m.get_states(&mut x);
        let th0 = x[6];
        let inv0 = [
            (x[0] + P_ATM) * (m.displacement * th0 / m.v_port).exp(),
            (x[1] + P_ATM) * (-m.displacement * th0 / m.v_port).exp(),
        ];
        let input = |t: f64| if t < 0.1 { (0.2 * t, 0.2) } else { (0.02, 0.0) };
        let dt = 2e-6;
        let rhs = |m: &mut Pm, t: f64, x: &[f64]| {
            (m.theta_out, m.omega_out) = input(t);
            m.set_states(x);
            let mut d = vec![0.0; n];
            m.derivatives(t, &mut d);
            d
        };
        let mut t = 0.0;
        for _ in 0..500_000 {
            let k1 = rhs(&mut m, t, &x);
            let y: Vec<f64> = x.iter().zip(&k1).map(|(a, b)| a + 0.5 * dt * b).collect();
            let k2 = rhs(&mut m, t + 0.5 * dt, &y);
            let y: Vec<f64> = x.iter().zip(&k2).map(|(a, b)| a + 0.5 * dt * b).collect();
            let k3 = rhs(&mut m, t + 0.5 * dt, &y);
            let y: Vec<f64> = x.iter().zip(&k3).map(|(a, b)| a + dt * b).collect();
            let k4 = rhs(&mut m, t + dt, &y);
            for i in 0..n {
                x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            t += dt;
        }
        (m.theta_out, m.omega_out) = input(t);
        m.set_states(&x);
        m.calculate(t);
        (m, inv0, x[6])
    };
    let (held, inv0, th) = run(true);
    assert_eq!((held.q_air, held.p_pn), (0.0, 0.0));
    let k = held.displacement / held.v_port;
    let inv = [
        (held.p_a + P_ATM) * (k * th).exp(),
        (held.p_b + P_ATM) * (-k * th).exp(),
    ];
    for i in 0..2 {
        assert!(
            (inv[i] - inv0[i]).abs() <= 1e-9 * inv0[i],
            "port {i}: {} vs {}",
            inv[i],
            inv0[i]
        );
    }
    // the static equilibrium by fixed-point iteration
    let f_t = |p: f64| held.factors(p).0;
    let (p0, th_out) = (6.0 * BAR + P_ATM, 0.02);
    let mut tau = 0.0;
    for _ in 0..50 {
        let dth = N * (th_out + tau / 67000.0);
        let (pa, pb) = (p0 * (-k * dth).exp() - P_ATM, p0 * (k * dth).exp() - P_ATM);
        tau = N * ETA_F * T_STALL * (f_t(pa) - f_t(pb));
    }
    println!(
        "held torque {} N m, static air-spring equilibrium {tau} N m ({:.0} N m/rad)",
        held.tau,
        tau / th_out
    );
    assert!(tau < -10.0, "{tau}");
    assert!(
        (held.tau - tau).abs() <= 1e-3 * tau.abs(),
        "{} vs {tau}",
        held.tau
    );
    let (free, _, _) = run(false);
    println!("without hold: {} N m", free.tau);
    assert!(free.tau.abs() < 0.02 * tau.abs(), "{}", free.tau);
}
