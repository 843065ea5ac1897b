//! HydraulicCylinder against the oracles of physics.md section 1; tolerances stated per test.

mod common;

use common::Fmu;
use exosim::fmi2::abi::fmi2Status::*;
use exosim::fmi2::export as x;
use exosim::model::{jacobian_fd, Model, ModelInterface};
use hydraulic_cylinder::{
    bulk_modulus, end_stop, exp_small, friction, orifice_flow, regularized_root,
    HydraulicCylinder as Cyl,
};

const IN: f64 = 0.0254;
const BAR: f64 = 1e5;

fn rel(actual: f64, expected: f64, tol: f64, what: &str) {
    let e = (actual - expected).abs() / expected.abs();
    assert!(
        e <= tol,
        "{what}: {actual} vs {expected}, {e:.3e} relative (allowed {tol:e})"
    );
}

#[test]
fn statics_force_is_pressure_times_area_minus_friction() {
    // Valve closed (spool at 0), p_A = 50 bar, p_B = 30 bar, v = 0.05 m/s: 1e-9 relative.
    let v = 0.05;
    let f = Fmu::<Cyl>::initialized(
        true,
        &[
            ("p_A_start", 50.0 * BAR),
            ("p_B_start", 30.0 * BAR),
            ("x", 0.02),
            ("v", v),
        ],
        &[],
    );
    let (d, r) = (0.025, 0.012);
    let (aa, ab) = (
        std::f64::consts::PI / 4.0 * d * d,
        std::f64::consts::PI / 4.0 * (d * d - r * r),
    );
    // Simscape friction written out again here: F_brk 25, F_C 20, v_brk 0.1, f 100.
    let (vst, vc) = (0.1 * 2f64.sqrt(), 0.01);
    let ff = (2.0 * std::f64::consts::E).sqrt() * 5.0 * (-(v / vst).powi(2)).exp() * (v / vst)
        + 20.0 * (v / vc).tanh()
        + 100.0 * v;
    let expected = 50.0 * BAR * aa - 30.0 * BAR * ab - ff;
    rel(f.get("F"), expected, 1e-9, "F");
    assert_eq!(f.get("x_v"), 0.0);
    assert_eq!(f.get("Q_A"), 0.0, "closed valve passes no flow");
}

fn published_case() -> Vec<(&'static str, f64)> {
    // 4 in bore, 2.5 in rod, 12 in stroke, no dead volume (1e-12 m^3), 180 000 psi, no friction,
    // no leakage, no air; pressures at equilibrium p_A A_A = p_B A_B.
    let (aa, ab) = (8.107320e-3, 4.940398e-3);
    vec![
        ("D_bore", 4.0 * IN),
        ("d_rod", 2.5 * IN),
        ("stroke", 12.0 * IN),
        ("V_A0", 1e-12),
        ("V_B0", 1e-12),
        ("beta_L", 1.24106e9),
        ("airFraction", 0.0),
        ("F_brk", 0.0),
        ("F_C", 0.0),
        ("f_visc", 0.0),
        ("C_Li", 0.0),
        ("p_A_start", 40.0 * BAR),
        ("p_B_start", 40.0 * BAR * aa / ab),
        ("x", 6.0 * IN),
    ]
}

#[test]
fn published_natural_frequency_77_hz_with_a_1000_lb_mass() {
    // Monolithic: mass m x'' = F(x, v, p), the cylinder's own derivatives for p, RK4 with dt = 1 us.
    let mass = 453.592;
    let f = Fmu::<Cyl>::initialized(true, &published_case(), &[]);
    let k_h = f.get("k_h");
    let f_formula = (k_h / mass).sqrt() / (2.0 * std::f64::consts::PI);
    rel(f_formula, 77.03, 0.001, "f_h from the k_h output");
    let mut m = Cyl::default();
    for (n, v) in published_case() {
        let vr = exosim::model::variable_by_name::<Cyl>(n)
            .unwrap()
            .value_reference;
        assert!(m.set_real(vr, v));
    }
    m.initialize(0.0).unwrap();
    let x_eq = 6.0 * IN;
    let rhs = |m: &mut Cyl, s: &[f64; 4]| -> [f64; 4] {
        m.x = s[0];
        m.v = s[1];
        m.p_a = s[2];
        m.p_b = s[3];
        m.calculate(0.0);
        let mut d = [0.0; 4];
        m.derivatives(0.0, &mut d);
        [s[1], m.force / mass, d[0], d[1]]
    };
    let mut s = [x_eq, 1e-3, m.p_a, m.p_b];
    let dt = 1e-6;
    let mut crossings = Vec::new();
    let mut t = 0.0;
    for _ in 0..100_000 {
        let k1 = rhs(&mut m, &s);
        let add = |a: &[f64; 4], b: &[f64; 4], h: f64| {
            std::array::from_fn::<f64, 4, _>(|i| a[i] + h * b[i])
        };
        let k2 = rhs(&mut m, &add(&s, &k1, dt / 2.0));
        let k3 = rhs(&mut m, &add(&s, &k2, dt / 2.0));
        let k4 = rhs(&mut m, &add(&s, &k3, dt));
        let next: [f64; 4] =
            std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if (s[0] - x_eq) > 0.0 && (next[0] - x_eq) <= 0.0 {
            let frac = (s[0] - x_eq) / (s[0] - next[0]);
            crossings.push(t + frac * dt);
        }
        s = next;
        t += dt;
    }
    assert!(crossings.len() >= 6, "too few periods: {crossings:?}");
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    println!(
        "oscillation at {:.3} Hz over {} periods",
        1.0 / period,
        crossings.len() - 1
    );
    // Amplitude 2 um on a 152 mm oil column: the linear theory's frequency holds to far better
    // than the 0.1 % allowed (and than physics.md's 4 digits).
    rel(
        1.0 / period,
        77.03,
        0.001,
        "oscillation frequency (within 0.1 %)",
    );
}

#[test]
fn hydraulic_stiffness_matches_the_formula_at_three_positions() {
    // TEST CASE 2: D 25 mm, d 12 mm, S 50 mm, V0 2e-6 m^3, beta 1.4 GPa, m = 20 kg.
    let (aa, ab) = (
        std::f64::consts::PI / 4.0 * 0.025f64.powi(2),
        std::f64::consts::PI / 4.0 * (0.025f64.powi(2) - 0.012f64.powi(2)),
    );
    for (x_mm, k_ref, f_ref) in [
        (5.0, 8.62e7, 330.5),
        (25.0, 4.11e7, 228.1),
        (45.0, 6.54e7, 287.8),
    ] {
        let xm = x_mm * 1e-3;
        let f = Fmu::<Cyl>::initialized(
            true,
            &[("beta_L", 1.4e9), ("airFraction", 0.0), ("x", xm)],
            &[],
        );
        let exact = 1.4e9 * (aa * aa / (2e-6 + aa * xm) + ab * ab / (2e-6 + ab * (0.05 - xm)));
        rel(f.get("k_h"), exact, 1e-12, "k_h formula");
        rel(f.get("k_h"), k_ref, 0.005, "k_h of physics.md (3 digits)");
        rel(
            (f.get("k_h") / 20.0).sqrt() / (2.0 * std::f64::consts::PI),
            f_ref,
            0.002,
            "f_h",
        );
    }
}

#[test]
fn orifice_flow_numbers_and_regularisation_ratios() {
    // 0.1 % on the flows (p_cr = 1 Pa, negligible there); ratios to the 3-4 digits given.
    rel(
        orifice_flow(0.61, 1e-5, 870.0, 70.0 * BAR, 1.0),
        7.738e-4,
        1e-3,
        "70 bar",
    );
    rel(
        orifice_flow(0.61, 1e-5, 870.0, 35.0 * BAR, 1.0) * 6e4,
        32.8,
        1e-3,
        "35 bar [L/min]",
    );
    rel(
        orifice_flow(0.61, 2e-6, 870.0, 10.0 * BAR, 1.0) * 6e4,
        3.51,
        1e-3,
        "10 bar, 2 mm^2 [L/min]",
    );
    let p_cr = 1e4;
    for (ratio, expected) in [(0.1, 0.315), (1.0, 0.841), (10.0, 0.9975)] {
        let dp = ratio * p_cr;
        let r = regularized_root(dp, p_cr).0 / dp.sqrt();
        let digits = if expected == 0.9975 { 5e-5 } else { 5e-4 };
        assert!(
            (r - expected).abs() <= digits,
            "q/q_turb at dp/p_cr = {ratio}: {r}"
        );
    }
    // Finite slope at 0: 1/sqrt(p_cr); antisymmetric.
    rel(
        regularized_root(0.0, p_cr).1,
        1.0 / p_cr.sqrt(),
        1e-12,
        "slope at 0",
    );
    assert_eq!(
        regularized_root(-500.0, p_cr).0,
        -regularized_root(500.0, p_cr).0
    );
    // p_cr from Re_cr (nu 46 cSt, A 1e-5 m^2, Cd 0.7): 21.2 Pa at Re_cr 12, 3.32 kPa at 150.
    for (re, expected) in [(12.0, 21.2), (150.0, 3320.0)] {
        let mut m = Cyl::default();
        m.valve_sizing = 2;
        m.cd = 0.7;
        m.area_gradient = 1e-5 / m.x_v_max;
        m.re_cr = re;
        rel(m.p_cr(), expected, 0.003, "p_cr");
    }
}

#[test]
fn bulk_modulus_table_with_half_a_percent_of_air() {
    // beta_L 1.6 GPa, 0.5 % air, n = 1: within 0.5 % (or half a unit of the last digit given).
    let table = [
        (1.013, 0.020),
        (2.0, 0.075),
        (5.0, 0.376),
        (10.0, 0.882),
        (20.0, 1.329),
        (50.0, 1.550),
        (100.0, 1.587),
        (200.0, 1.597),
        (300.0, 1.599),
    ];
    for (p_bar, gpa) in table {
        let (b, db) = bulk_modulus(p_bar * BAR, 1.6e9, 0.005, 1.0, 101325.0);
        let tol = 0.005f64.max(0.0005 / gpa);
        rel(b / 1e9, gpa, tol, &format!("beta at {p_bar} bar"));
        let h = 1.0;
        let fd = (bulk_modulus(p_bar * BAR + h, 1.6e9, 0.005, 1.0, 101325.0).0
            - bulk_modulus(p_bar * BAR - h, 1.6e9, 0.005, 1.0, 101325.0).0)
            / (2.0 * h);
        assert!(
            (db - fd).abs() <= 1e-5 * fd.abs().max(1.0),
            "d beta/dp at {p_bar} bar: {db} vs {fd}"
        );
    }
    assert_eq!(
        bulk_modulus(1e5, 1.6e9, 0.0, 1.0, 101325.0).0,
        1.6e9,
        "no air: the liquid modulus"
    );
}

#[test]
fn exp_small_agrees_with_libm() {
    // Within 2 ulps of libm's exp over its series range (counted in units in the last place,
    // the compression side x < 0 included), equal to it beyond: a million points across
    // [-0.1, 0.1] and the series range's edges.
    let ulps = |a: f64, b: f64| (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs();
    let edge = 0.0625f64;
    let below_edge = f64::from_bits(edge.to_bits() - 1);
    let n = 1_000_000;
    let points = (0..=n).map(|i| -0.1 + 0.2 * i as f64 / n as f64).chain([
        edge,
        -edge,
        below_edge,
        -below_edge,
        0.0,
    ]);
    let mut worst = 0;
    for x in points {
        let (ours, libm) = (exp_small(x), x.exp());
        if x.abs() > edge {
            assert_eq!(ours, libm, "beyond the series at x = {x}");
        }
        worst = worst.max(ulps(ours, libm));
    }
    assert!(worst <= 2, "worst {worst} ulps off libm");
}

#[test]
fn friction_identity_of_simscape() {
    for (v, expected) in [(0.1, 35.000), (0.01, 17.052), (0.5, 70.000)] {
        let (f, _) = friction(v, 25.0, 20.0, 0.1, 100.0);
        assert!((f - expected).abs() <= 1e-4 * expected, "F_f({v}) = {f}");
        assert_eq!(friction(-v, 25.0, 20.0, 0.1, 100.0).0, -f, "odd in v");
    }
}

#[test]
fn end_stops_only_push() {
    assert_eq!(end_stop(0.01, 0.0, 0.05, 1e8, 1e5).0, 0.0, "free stroke");
    let (f, dx, dv) = end_stop(-1e-4, 0.0, 0.05, 1e8, 1e5);
    assert_eq!((f, dx, dv), (1e4, -1e8, -1e5));
    assert_eq!(
        end_stop(-1e-4, 1.0, 0.05, 1e8, 1e5).0,
        0.0,
        "leaving fast: damping may not pull"
    );
    assert!(end_stop(0.0501, 0.0, 0.05, 1e8, 1e5).0 < 0.0);
}

#[test]
fn mass_is_conserved_over_2_s_with_an_arbitrary_valve_signal() {
    // Monolithic RK4 (dt = 10 us) with exact rod motion x(t) = 25 mm + 10 mm sin(3t) and a valve
    // signal; quadratures of the net flows and of V/beta dp. Per chamber:
    // int(Q_net) dt = V(t_end) - V(0) + int(V/beta dp), to 1e-6 of int |Q_net| dt.
    let mut m = Cyl {
        c_li: 2e-13,
        c_le: 1e-14,
        p_a_start: 30.0 * BAR,
        p_b_start: 30.0 * BAR,
        valve_order: 1,
        ..Cyl::default()
    };
    m.initialize(0.0).unwrap();
    let xt = |t: f64| (0.025 + 0.01 * (3.0 * t).sin(), 0.03 * (3.0 * t).cos());
    let ut = |t: f64| 0.6 * (7.0 * t).sin() + 0.3 * (23.0 * t).cos();
    // State: p_A, p_B, x_v, qA_net, qB_net, compA, compB, |qA|, |qB|
    let rhs = |m: &mut Cyl, t: f64, s: &[f64; 9]| -> [f64; 9] {
        let (x, v) = xt(t);
        m.x = x;
        m.v = v;
        m.u = ut(t);
        m.p_a = s[0];
        m.p_b = s[1];
        m.x_v = s[2];
        m.calculate(t);
        let mut d = [0.0; 4];
        m.derivatives(t, &mut d);
        let q_li = m.c_li * (s[0] - s[1]);
        let na = m.q_a - q_li - m.c_le * s[0];
        let nb = -m.q_b + q_li - m.c_le * s[1];
        let (va, _, vb, _) = m.volumes(x, v);
        [
            d[0],
            d[1],
            d[2],
            na,
            nb,
            va / m.beta(s[0]).0 * d[0],
            vb / m.beta(s[1]).0 * d[1],
            na.abs(),
            nb.abs(),
        ]
    };
    let mut s = [m.p_a, m.p_b, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let dt = 1e-5;
    let mut t = 0.0;
    for _ in 0..200_000 {
        let k1 = rhs(&mut m, t, &s);
        let add = |a: &[f64; 9], b: &[f64; 9], h: f64| {
            std::array::from_fn::<f64, 9, _>(|i| a[i] + h * b[i])
        };
        let k2 = rhs(&mut m, t + dt / 2.0, &add(&s, &k1, dt / 2.0));
        let k3 = rhs(&mut m, t + dt / 2.0, &add(&s, &k2, dt / 2.0));
        let k4 = rhs(&mut m, t + dt, &add(&s, &k3, dt));
        s = std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        t += dt;
        assert!(s[0].is_finite() && s[1].is_finite());
    }
    let (va0, _, vb0, _) = m.volumes(xt(0.0).0, xt(0.0).1);
    let (va1, _, vb1, _) = m.volumes(xt(t).0, xt(t).1);
    let balance_a = s[3] - ((va1 - va0) + s[5]);
    let balance_b = s[4] - ((vb1 - vb0) + s[6]);
    assert!(s[7] > 1e-6, "the valve moved oil: {} m^3", s[7]);
    assert!(
        balance_a.abs() <= 1e-6 * s[7],
        "chamber A: {balance_a:e} of {:e} m^3",
        s[7]
    );
    assert!(
        balance_b.abs() <= 1e-6 * s[8],
        "chamber B: {balance_b:e} of {:e} m^3",
        s[8]
    );
}

#[test]
fn analytic_jacobian_matches_finite_differences() {
    // Several operating points incl. valve reversed, cavitating region, and beyond the stroke.
    let points = [
        (0.4, 0.02, 0.01, 60.0, 20.0, 0.3),
        (-0.7, 0.03, -0.02, 5.0, 80.0, -0.5),
        (0.2, 0.01, 0.0, -0.98, 1.0, 0.1),
        (0.0, -0.0005, -0.05, 10.0, 10.0, 0.0),
    ];
    for (u, x, v, pa, pb, xv) in points {
        let m = Cyl {
            u,
            x,
            v,
            p_a: pa * BAR,
            p_b: pb * BAR,
            x_v: xv,
            v_v: 0.3,
            ..Cyl::default()
        };
        // Forward differences from the model core: they stay on one side of the kinks
        // (spool centre, stroke ends) as the analytic Jacobian does.
        let fd = jacobian_fd(&m, 0.0);
        if let Err(e) = compare_jacobian(&m, &fd) {
            panic!("{e} at {:?}", (u, x, v, pa, pb, xv));
        }
    }
}

#[test]
fn directional_derivatives_of_the_force_are_exact() {
    let f = Fmu::<Cyl>::initialized(
        false,
        &[("x", 0.02), ("v", 0.03), ("p_A_start", 40.0 * BAR)],
        &[],
    );
    let vr = |n: &str| common::vr::<Cyl>(n);
    let unknown = [vr("F")];
    let cyl = Cyl::default();
    let (_, dff) = friction(0.03, 25.0, 20.0, 0.1, 100.0);
    for (known, expected) in [
        ("p_A", cyl.area_a()),
        ("p_B", -cyl.area_b()),
        ("x", 0.0),
        ("v", -dff),
        ("u", 0.0),
    ] {
        let k = vr(known);
        let mut out = 0.0;
        let s = unsafe {
            x::get_directional_derivative::<Cyl>(f.c, unknown.as_ptr(), 1, &k, 1, &1.0, &mut out)
        };
        assert_eq!(s, fmi2OK, "{:?}", f.messages());
        assert!(
            (out - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "dF/d{known} = {out}, expected {expected}"
        );
    }
}

#[test]
fn bad_parameters_are_refused_naming_the_parameter() {
    let f = Fmu::<Cyl>::new("bad", true);
    assert_eq!(f.set("beta_L", 0.0), fmi2Error);
    let m = f.last_message();
    assert!(
        m.contains("beta_L = 0") && m.contains("[1000000, inf) Pa"),
        "{m}"
    );
    assert_eq!(f.set("V_A0", -1e-6), fmi2Error);
    assert!(f.last_message().contains("V_A0 = -1e-6"));
    assert_eq!(
        f.set("u", 1.5),
        fmi2Warning,
        "an input is clamped, not refused"
    );
    let m = f.last_message();
    assert!(
        m.contains("u = 1.5 is outside its allowed range [-1, 1]") && m.contains("clamped to 1"),
        "{m}"
    );
    assert_eq!(f.setup(0.0, None), fmi2OK);
    assert_eq!(unsafe { x::enter_initialization_mode::<Cyl>(f.c) }, fmi2OK);
    assert_eq!(f.set("d_rod", 0.03), fmi2OK);
    assert_eq!(f.exit_init(), fmi2Error);
    let m = f.last_message();
    assert!(
        m.contains("d_rod = 0.03 m must be smaller than D_bore = 0.025 m"),
        "{m}"
    );
    assert_eq!(f.set("d_rod", 0.012), fmi2OK);
    assert_eq!(f.exit_init(), fmi2OK);
}

#[test]
fn pressures_never_fall_below_the_vapour_pressure() {
    // Valve fully open (P to A, B to T) with the rod extending at 0.2 m/s and 0.5 % air: both
    // pressures stay at or above p_vapour and finite. The clamp itself is exercised with
    // airFraction = 0 in cavitation_with_no_air_stops_the_pressure_at_p_vapour.
    let f = Fmu::<Cyl>::initialized(
        true,
        &[
            ("x", 0.025),
            ("v", 0.2),
            ("p_B_start", 2.0 * BAR),
            ("p_A_start", 2.0 * BAR),
        ],
        &[],
    );
    assert_eq!(f.set("u", 1.0), fmi2OK);
    let floor = 2000.0 - 101325.0;
    let mut t = 0.0;
    for _ in 0..200 {
        assert_eq!(f.step(t, 1e-3), fmi2OK, "{:?}", f.messages());
        t += 1e-3;
        let (pa, pb) = (f.get("p_A"), f.get("p_B"));
        assert!(pa.is_finite() && pb.is_finite());
        assert!(
            pb >= floor - 1.0 && pa >= floor - 1.0,
            "p_A {pa}, p_B {pb} below {floor}"
        );
    }
}

/// Inputs piecewise constant on a 1e-2 s grid (valve steps, velocity steps).
fn grid_inputs(k: usize) -> (f64, f64) {
    let u = [0.3, -0.5, 0.8, 0.0, -0.2, 0.6, -0.9, 0.4, 0.1, -0.3][k % 10];
    let v = [0.0, 0.02, -0.01, 0.03, -0.02, 0.0, 0.01, -0.03, 0.02, 0.0][k % 10];
    (u, v)
}

fn grid_run(h: f64) -> Vec<f64> {
    let f = Fmu::<Cyl>::initialized(
        true,
        &[
            ("x", 0.025),
            ("p_A_start", 20.0 * BAR),
            ("p_B_start", 30.0 * BAR),
        ],
        &[],
    );
    let per = (1e-2 / h).round() as usize;
    let mut t = 0.0;
    let mut out = Vec::new();
    for k in 0..30 {
        let (u, v) = grid_inputs(k);
        assert_eq!(f.set("u", u), fmi2OK);
        assert_eq!(f.set("v", v), fmi2OK);
        for _ in 0..per {
            assert_eq!(f.step(t, h), fmi2OK, "h = {h}: {:?}", f.messages());
            t += h;
        }
        let force = f.get("F");
        assert!(force.is_finite());
        out.push(force);
    }
    out
}

#[test]
fn co_simulation_agrees_across_step_sizes_1e5_to_1e2() {
    // The same grid inputs with H = 1e-5, 1e-3, 1e-2: F within 1e-4 of the peak force.
    let reference = grid_run(1e-3);
    let peak = reference.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    for h in [1e-2, 1e-5] {
        let run = grid_run(h);
        for (i, (a, b)) in run.iter().zip(&reference).enumerate() {
            assert!(
                (a - b).abs() <= 1e-4 * peak,
                "F at grid point {i}, h = {h}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn one_long_step_and_tiny_steps_agree_with_the_reference() {
    // Constant valve command and rod velocity: F(0.3) with H = 0.3 s (one step) and F(0.01) with
    // H = 1e-6 s against H = 1e-3 s, within 1e-4 of the force's magnitude.
    let run = |h: f64, t_end: f64| {
        let f = Fmu::<Cyl>::initialized(true, &[("u", 0.3), ("v", 0.01), ("x", 0.025)], &[]);
        f.run(0.0, h, t_end);
        f.get("F")
    };
    for (h, t_end) in [(0.3, 0.3), (1e-6, 0.01)] {
        let (a, b) = (run(h, t_end), run(1e-3, t_end));
        assert!(
            (a - b).abs() <= 1e-4 * b.abs(),
            "H = {h}: F({t_end}) = {a}, reference {b}"
        );
    }
}

/// The Jacobian by central differences with Richardson extrapolation (increments h and h/2,
/// h = eps^(1/3) * max(|value|, nominal)): error O(h^4) where the model is smooth. Forward
/// differences reach only ~1e-5 on dk_h/dx, whose two chamber terms nearly cancel.
fn jacobian_central(m: &Cyl) -> exosim::model::Jacobian {
    use exosim::model::{real_inputs, real_outputs, variable_by_name};
    let inputs = real_inputs::<Cyl>();
    let outputs = real_outputs::<Cyl>();
    let n = Cyl::N_STATES;
    let cols: Vec<u32> = Cyl::STATE_VRS.iter().copied().chain(inputs).collect();
    let mut jac = exosim::model::Jacobian::zeros(n + outputs.len(), cols.len());
    let eval = |m: &Cyl| {
        let mut m = m.clone();
        m.calculate(0.0);
        let mut f = vec![0.0; n];
        m.derivatives(0.0, &mut f);
        f.extend(outputs.iter().map(|&vr| m.get_real(vr).unwrap()));
        f
    };
    for (c, &vr) in cols.iter().enumerate() {
        let var = Cyl::VARIABLES[vr as usize];
        assert!(variable_by_name::<Cyl>(var.name).is_some());
        let value = m.get_real(vr).unwrap();
        let h = f64::EPSILON.cbrt() * value.abs().max(var.nominal_or_one());
        let central = |h: f64| {
            let (mut up, mut down) = (m.clone(), m.clone());
            up.set_real(vr, value + h);
            down.set_real(vr, value - h);
            let (fu, fdn) = (eval(&up), eval(&down));
            (0..fu.len())
                .map(|r| (fu[r] - fdn[r]) / (2.0 * h))
                .collect::<Vec<_>>()
        };
        let (d1, d2) = (central(h), central(h / 2.0));
        for r in 0..jac.rows {
            jac.set(r, c, (4.0 * d2[r] - d1[r]) / 3.0);
        }
    }
    jac
}

/// The analytic Jacobian of `m` against `reference`: 1e-5 relative, plus 1e-7 of the row's
/// largest entry (round-off of the differences).
fn compare_jacobian(m: &Cyl, fd: &exosim::model::Jacobian) -> Result<(), String> {
    let mut an = exosim::model::Jacobian::zeros(fd.rows, fd.cols);
    assert!(m.jacobian(0.0, &mut an));
    for r in 0..fd.rows {
        let scale = (0..fd.cols).map(|c| fd.get(r, c).abs()).fold(0.0, f64::max);
        for c in 0..fd.cols {
            let (a, b) = (an.get(r, c), fd.get(r, c));
            if (a - b).abs() > 1e-5 * b.abs() + 1e-7 * scale {
                return Err(format!("J[{r}][{c}] analytic {a} vs finite difference {b}"));
            }
        }
    }
    Ok(())
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(120))]
    /// The branch regions, sampled away from their kinks: the cavitation band with net outflow,
    /// pressures below p_vapour, both end stops (linear and damping-limited), the spool beyond
    /// its stroke, first-order spool, p_S input and valveSizing 2. Same tolerance as below.
    #[test]
    fn analytic_jacobian_holds_in_every_branch_region(
        region in 0usize..8, a in 0.05f64..0.95, b in 0.05f64..0.95, sign in proptest::bool::ANY,
        u in -1.0f64..1.0, xv in 0.05f64..0.99, pa in 1.0f64..200.0, pb in 1.0f64..200.0,
    ) {
        let floor = 2000.0 - 101325.0;
        let s = if sign { 1.0 } else { -1.0 };
        let mut m = Cyl {
            u, x: 0.005 + 0.04 * a, v: 0.02 * s, p_a: pa * BAR, p_b: pb * BAR, x_v: s * xv,
            v_v: 3.0 * (b - 0.5), ..Cyl::default()
        };
        match region {
            0 => {
                // chamber A in the cavitation band, expanding with little inflow
                m.p_a = floor + hydraulic_cylinder::CAVITATION_BAND * (0.1 + 0.8 * b);
                m.x_v = s * (0.01 + 0.02 * xv);
                m.v = 0.1 + 0.3 * a;
            }
            1 => {
                m.p_b = floor - 1e3 - 5e4 * b;
                m.x_v = -(0.1 + 0.8 * xv);
            }
            2 => {
                // a stop, 0.1 to 1 mm deep; |d v| at most 0.8 or at least 1.25 times k depth
                let depth = 1e-4 + 9e-4 * a;
                let ratio = if b < 0.5 { 1.6 * b } else { 1.25 + 4.0 * (b - 0.5) };
                let v = ratio * 1e8 * depth / 1e5;
                let upper = xv > 0.5;
                m.x = if upper { 0.05 + depth } else { -depth };
                m.v = if sign { v } else { -v };
            }
            3 => {
                m.x_v = s * (1.0 + 0.01 * xv);
                m.v_v = if b < 0.5 { -(0.2 + 2.0 * b) } else { 0.2 + 2.0 * (b - 0.5) };
            }
            4 => m.valve_order = 1,
            5 => {
                m.use_supply_input = true;
                m.p_s_in = (50.0 + 150.0 * b) * BAR;
            }
            6 => m.valve_sizing = 2,
            _ => m.polytropic_index = 1.0 + 0.4 * b,
        }
        let result = compare_jacobian(&m, &jacobian_central(&m));
        proptest::prop_assert!(result.is_ok(), "region {}: {:?}", region, result);
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]
    /// Anywhere in the smooth regions (spool away from its centre switch and its stroke stop,
    /// rod inside the stroke, pressures above the cavitation band), the analytic Jacobian is the
    /// finite-difference one by central differences (1e-5 relative, plus 1e-7 of the row's
    /// largest entry). |x_v| stays 0.01 below the stop at 1: the x_v increment is 6e-6, and a
    /// difference across the stop halves dQ/dx_v (a CI run drew x_v = 1 - 1.5e-7).
    #[test]
    fn analytic_jacobian_holds_at_random_operating_points(
        u in -1.0f64..1.0, x in 0.001f64..0.049, v in -0.5f64..0.5,
        pa in 1.0f64..200.0, pb in 1.0f64..200.0, xv in 0.05f64..0.99, sign in proptest::bool::ANY,
        vv in -20.0f64..20.0, air in 0.0f64..0.02,
    ) {
        let m = Cyl {
            u, x, v, p_a: pa * BAR, p_b: pb * BAR, x_v: if sign { xv } else { -xv }, v_v: vv,
            air_fraction: air, ..Cyl::default()
        };
        let result = compare_jacobian(&m, &jacobian_central(&m));
        proptest::prop_assert!(result.is_ok(), "{:?}", result);
    }
}

#[test]
fn end_stop_force_has_no_jump_when_the_rod_hits_a_stop_at_0_05_m_s() {
    // CS, valve closed, the rod driven at 0.05 m/s from 20 um before a stop to 20 um into it in
    // steps of 1e-5 s (0.5 um). Between samples F may change by at most (2 k_stop + k_h) |dx|
    // (the ElastoGap force is at most twice its spring part, the oil columns add k_h dx), with a
    // 20 % margin; a damping force acting from first contact jumps by d_stop |v| = 5 kN.
    let h = 1e-5;
    for (x0, v) in [(2e-5, -0.05), (0.05 - 2e-5, 0.05)] {
        let f = Fmu::<Cyl>::initialized(true, &[("x", x0), ("v", v)], &[]);
        let bound = (2.0 * 1e8 + 1.2 * f.get("k_h")) * (v * h).abs();
        let mut prev = f.get("F");
        let mut t = 0.0;
        for i in 1..=80 {
            assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
            t += h;
            let x = x0 + v * t;
            assert_eq!(f.set("x", x), fmi2OK);
            let force = f.get("F");
            assert!(
                (force - prev).abs() <= bound,
                "F jumps by {} N (allowed {bound} N) at x = {x} (step {i}, v = {v})",
                force - prev
            );
            prev = force;
        }
    }
}

#[test]
fn end_stop_damping_is_limited_by_the_spring_part_and_never_pulls() {
    // 0.1 mm into the lower stop: spring part f_c = k 1e-4 = 1e4 N; damping f_d = -d v.
    let (k, d) = (1e8, 1e5);
    for (v, f_expected, df_dx, df_dv) in [
        (0.0, 1e4, -k, -d),
        (-0.05, 1.5e4, -k, -d),
        (0.05, 5e3, -k, -d),
        (-0.5, 2e4, -2.0 * k, 0.0), // damping limited to +f_c
        (0.5, 0.0, 0.0, 0.0),       // damping limited to -f_c: no pull
    ] {
        assert_eq!(
            end_stop(-1e-4, v, 0.05, k, d),
            (f_expected, df_dx, df_dv),
            "lower stop, v = {v}"
        );
        // 0.05 + 1e-4 - 0.05 is 1e-4 to 3e-14 relative.
        let (f, dx, dv) = end_stop(0.05 + 1e-4, -v, 0.05, k, d);
        assert!(
            (f + f_expected).abs() <= 1e-9 * f_expected && (dx, dv) == (df_dx, df_dv),
            "upper stop, v = {}: {:?}",
            -v,
            (f, dx, dv)
        );
    }
}

#[test]
fn piston_displacement_counts_when_the_rod_leaves_a_stroke_end() {
    // Valve closed, no leakage: dp_A/dt = -beta_A/V_A A_A v', dp_B/dt = beta_B/V_B A_B v' with
    // v' = v when the rod is free to move that way, 0 when it moves further into the stop. 1e-12.
    for (x, v, moves) in [
        (0.0, 0.05, true),
        (0.0, -0.05, false),
        (0.05, -0.05, true),
        (0.05, 0.05, false),
    ] {
        let m = Cyl {
            x,
            v,
            c_li: 0.0,
            p_a: 10.0 * BAR,
            p_b: 10.0 * BAR,
            ..Cyl::default()
        };
        let (va, vb) = (m.v_a0 + m.area_a() * x, m.v_b0 + m.area_b() * (0.05 - x));
        let beta = bulk_modulus(10.0 * BAR + 101325.0, 1.6e9, 0.005, 1.0, 101325.0).0;
        let vm = if moves { v } else { 0.0 };
        let mut d = [0.0; 4];
        m.derivatives(0.0, &mut d);
        let (ea, eb) = (-beta / va * m.area_a() * vm, beta / vb * m.area_b() * vm);
        let ok = |a: f64, e: f64| (a - e).abs() <= 1e-12 * e.abs().max(1.0);
        assert!(
            ok(d[0], ea) && ok(d[1], eb),
            "x = {x}, v = {v}: dp/dt = ({}, {}), expected ({ea}, {eb})",
            d[0],
            d[1]
        );
    }
}

#[test]
fn second_order_spool_stays_within_its_stroke() {
    // zeta = 0.3 overshoots by exp(-zeta pi/sqrt(1 - zeta^2)) = 37 % without a stop. Full steps
    // 0 -> 1 -> -1: |x_v| <= 1 + 1e-6 (integrator tolerance at the contact), Q_A never above the
    // full-opening flow K q(p_S - p_A), and the spool leaves the stop when the command reverses.
    let f = Fmu::<Cyl>::initialized(true, &[("zeta_valve", 0.3), ("u", 1.0), ("v", 0.05)], &[]);
    let m = Cyl::default();
    let (k, p_cr) = (m.valve_gain(), m.p_cr());
    let mut t = 0.0;
    let (mut hi, mut lo) = (0.0f64, 0.0f64);
    for i in 0..400 {
        if i == 200 {
            assert_eq!(f.set("u", -1.0), fmi2OK);
        }
        assert_eq!(f.step(t, 1e-3), fmi2OK, "{:?}", f.messages());
        t += 1e-3;
        let xv = f.get("x_v");
        hi = hi.max(xv);
        lo = lo.min(xv);
        let full = k * regularized_root(1e7 - f.get("p_A"), p_cr).0;
        if xv > 0.0 {
            assert!(
                f.get("Q_A") <= full * (1.0 + 1e-9) + 1e-12,
                "Q_A = {} above the full opening's {full} at t = {t}",
                f.get("Q_A")
            );
        }
        if i == 199 {
            assert!(
                (xv - 1.0).abs() <= 1e-6,
                "x_v({t}) = {xv}: held at the stop"
            );
        }
    }
    assert!(hi <= 1.0 + 1e-6, "x_v reached {hi}");
    assert!(lo >= -1.0 - 1e-6, "x_v reached {lo}");
    assert!(
        lo <= -1.0 + 1e-6,
        "the spool left the upper stop: x_v min {lo}"
    );
}

/// The default cylinder with a negligible laminar transition (Re_cr = 1: p_cr below 1 Pa), so the
/// valve follows the square-root law of physics.md 1.5 to 1e-9 at bar-size pressure drops.
fn turbulent_valve() -> Cyl {
    Cyl {
        re_cr: 1.0,
        ..Cyl::default()
    }
}

#[test]
fn valve_flow_law_through_the_model_in_the_four_sign_cases() {
    // Q = Q_N x_v sqrt(dp/dp_N) sign(dp) per land (physics.md 1.5): x_v > 0 connects P->A and
    // B->T, x_v < 0 A->T and P->B. p_S 100 bar, p_T 2 bar, p_A 60 bar, p_B 30 bar, 1e-9.
    let (q_n, dp_n) = (10e-3 / 60.0, 35.0 * BAR);
    let law = |xv: f64, dp: f64| q_n * xv * (dp.abs() / dp_n).sqrt() * dp.signum();
    for (xv, pa, pb, qa, qb) in [
        (0.5, 60.0, 30.0, law(0.5, 40.0 * BAR), law(0.5, 28.0 * BAR)),
        (
            -0.5,
            60.0,
            30.0,
            law(-0.5, 58.0 * BAR),
            law(-0.5, 70.0 * BAR),
        ),
        // reverse flow: p_A above supply, p_B below tank
        (0.8, 120.0, 1.0, law(0.8, -20.0 * BAR), law(0.8, -BAR)),
        (-0.8, 1.0, 120.0, law(-0.8, -BAR), law(-0.8, -20.0 * BAR)),
    ] {
        let mut m = Cyl {
            x_v: xv,
            p_a: pa * BAR,
            p_b: pb * BAR,
            p_supply: 100.0 * BAR,
            p_tank: 2.0 * BAR,
            ..turbulent_valve()
        };
        m.calculate(0.0);
        rel(m.q_a, qa, 1e-9, &format!("Q_A at x_v = {xv}"));
        rel(m.q_b, qb, 1e-9, &format!("Q_B at x_v = {xv}"));
        rel(
            m.p_hyd,
            pa * BAR * qa - pb * BAR * qb,
            1e-9,
            "P_hyd = p_A Q_A - p_B Q_B",
        );
    }
    // Rated point: Q_A = Q_N at x_v = 1 and p_S - p_A = dp_N.
    let mut m = Cyl {
        x_v: 1.0,
        p_a: 1e7 - 35.0 * BAR,
        ..turbulent_valve()
    };
    m.calculate(0.0);
    rel(m.q_a, q_n, 1e-9, "Q_A = Q_N at the rated point");
}

#[test]
fn both_valve_sizings_give_the_orifice_law() {
    // valveSizing 2: Q = Cd w x_v_max x_v sqrt(2 dp/rho); with Cd 0.61, w x_v_max = 1e-5 m^2,
    // rho 870, dp 70 bar: 7.738e-4 m^3/s (physics.md 1.5, 4 digits). Sizing 1 with the equivalent
    // Q_N = Cd w x_v_max sqrt(2 dp_N/rho) gives the same flows (1e-12) and the same p_cr.
    let mut two = Cyl {
        valve_sizing: 2,
        cd: 0.61,
        area_gradient: 1e-5 / 2.5e-4,
        x_v: 1.0,
        p_a: 30.0 * BAR,
        p_b: 45.0 * BAR,
        ..turbulent_valve()
    };
    two.calculate(0.0);
    rel(two.q_a, 7.738e-4, 1e-4, "Q_A, 70 bar across 10 mm^2");
    let q_n = 0.61 * 1e-5 * (2.0 * 35.0 * BAR / 870.0).sqrt();
    let mut one = Cyl {
        valve_sizing: 1,
        q_n,
        dp_n: 35.0 * BAR,
        ..two.clone()
    };
    one.calculate(0.0);
    for xv in [1.0, 0.3, -0.6] {
        two.x_v = xv;
        one.x_v = xv;
        two.calculate(0.0);
        one.calculate(0.0);
        rel(one.q_a, two.q_a, 1e-12, &format!("Q_A, x_v = {xv}"));
        rel(one.q_b, two.q_b, 1e-12, &format!("Q_B, x_v = {xv}"));
    }
    rel(one.p_cr(), two.p_cr(), 1e-12, "p_cr");
}

/// x_v over `t_end` after a step of the command to `u` at t = 0, sampled every `h`.
fn spool_step(order: i32, zeta: f64, u: f64, h: f64, t_end: f64) -> Vec<f64> {
    let f = Fmu::<Cyl>::initialized(
        true,
        &[("zeta_valve", zeta), ("u", u), ("f_valve", 10.0)],
        &[("valveOrder", order)],
    );
    let mut t = 0.0;
    let mut out = vec![f.get("x_v")];
    while t < t_end - h / 2.0 {
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
        t += h;
        out.push(f.get("x_v"));
    }
    out
}

#[test]
fn spool_step_responses_have_the_bandwidth_and_damping_set() {
    let w = 2.0 * std::f64::consts::PI * 10.0;
    // First order: x_v = u (1 - exp(-w t)); 63.2 % at t = 1/(2 pi f_valve). 1e-5 relative.
    let tau = 1.0 / w;
    let x = spool_step(1, 1.0, 0.5, tau / 10.0, 3.0 * tau);
    rel(
        x[10],
        0.5 * (1.0 - (-1.0f64).exp()),
        1e-5,
        "first order at tau",
    );
    rel(
        x[30],
        0.5 * (1.0 - (-3.0f64).exp()),
        1e-5,
        "first order at 3 tau",
    );
    // Second order, zeta = 0.3: the exact underdamped response at 10 ms intervals (1e-5 of u),
    // and w_n, zeta recovered from the overshoot and the peak time (sampled every 0.1 ms:
    // 0.2 % on the peak time, 1e-4 on zeta).
    let zeta: f64 = 0.3;
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let exact = |t: f64| {
        0.5 * (1.0
            - (-zeta * w * t).exp()
                * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin()))
    };
    let h = 1e-4;
    let x = spool_step(2, zeta, 0.5, h, 0.15);
    for i in (0..x.len()).step_by(100) {
        let t = i as f64 * h;
        assert!(
            (x[i] - exact(t)).abs() <= 1e-5 * 0.5,
            "x_v({t}) = {} vs {}",
            x[i],
            exact(t)
        );
    }
    let (i_peak, peak) = x
        .iter()
        .enumerate()
        .fold((0, 0.0f64), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
    let ln_m = ((peak - 0.5) / 0.5).ln();
    let zeta_est = -ln_m / (std::f64::consts::PI.powi(2) + ln_m * ln_m).sqrt();
    rel(zeta_est, zeta, 1e-4, "zeta from the overshoot");
    let t_peak = i_peak as f64 * h;
    let w_est = std::f64::consts::PI / (t_peak * (1.0 - zeta_est * zeta_est).sqrt());
    rel(w_est, w, 2e-3, "w_n from the peak time");
    // Critically damped (the default): x_v = u (1 - (1 + w t) exp(-w t)), no overshoot.
    let x = spool_step(2, 1.0, 0.5, 1e-3, 0.1);
    for (i, &xv) in x.iter().enumerate() {
        let t = i as f64 * 1e-3;
        let e = 0.5 * (1.0 - (1.0 + w * t) * (-w * t).exp());
        assert!((xv - e).abs() <= 1e-5 * 0.5, "x_v({t}) = {xv} vs {e}");
    }
}

#[test]
fn cavitation_with_no_air_stops_the_pressure_at_p_vapour() {
    // airFraction = 0 (beta = 1.6 GPa at any pressure), valve closed, rod extending at 0.2 m/s:
    // chamber A expands at A_A v with no inflow, and dp_A/dt = -beta A_A v/V_A = -1.1e10 Pa/s
    // would take p_A from 2 bar to about -600 bar gauge in 5 ms. With the clamp p_A stays at or
    // above p_vapour (1 Pa for the integrator's tolerance) and everything is finite.
    let f = Fmu::<Cyl>::initialized(
        true,
        &[
            ("airFraction", 0.0),
            ("x", 0.025),
            ("v", 0.2),
            ("p_A_start", 2.0 * BAR),
            ("p_B_start", 2.0 * BAR),
        ],
        &[],
    );
    let m = Cyl::default();
    let v_a = m.v_a0 + m.area_a() * 0.025;
    let unclamped = 2.0 * BAR - 1.6e9 * m.area_a() * 0.2 / v_a * 5e-3;
    assert!(
        unclamped < -500.0 * BAR,
        "the test drives far below: {unclamped}"
    );
    let floor = 2000.0 - 101325.0;
    let mut t = 0.0;
    for _ in 0..50 {
        assert_eq!(f.step(t, 1e-4), fmi2OK, "{:?}", f.messages());
        t += 1e-4;
        let (pa, force) = (f.get("p_A"), f.get("F"));
        assert!(pa.is_finite() && force.is_finite() && f.get("k_h").is_finite());
        assert!(pa >= floor - 1.0, "p_A = {pa} below p_vapour at t = {t}");
    }
    let pa = f.get("p_A");
    assert!(
        pa <= floor + hydraulic_cylinder::CAVITATION_BAND,
        "the clamp acted: p_A = {pa}"
    );
}

#[test]
fn bulk_modulus_table_with_adiabatic_air() {
    // physics.md 1.4 table, IL n = 1.4 row (beta_L 1.6 GPa, 0.5 % air): 0.5 % or half a unit of
    // the last digit; d beta/dp against central differences; and the model's polytropicIndex
    // reaches it.
    let table = [
        (1.013, 0.028),
        (2.0, 0.086),
        (5.0, 0.343),
        (10.0, 0.756),
        (20.0, 1.193),
        (50.0, 1.494),
        (100.0, 1.566),
        (200.0, 1.590),
        (300.0, 1.595),
    ];
    let m = Cyl {
        polytropic_index: 1.4,
        ..Cyl::default()
    };
    for (p_bar, gpa) in table {
        let (b, db) = bulk_modulus(p_bar * BAR, 1.6e9, 0.005, 1.4, 101325.0);
        let tol = 0.005f64.max(0.0005 / gpa);
        rel(b / 1e9, gpa, tol, &format!("beta(n = 1.4) at {p_bar} bar"));
        let h = 1.0;
        let fd = (bulk_modulus(p_bar * BAR + h, 1.6e9, 0.005, 1.4, 101325.0).0
            - bulk_modulus(p_bar * BAR - h, 1.6e9, 0.005, 1.4, 101325.0).0)
            / (2.0 * h);
        assert!(
            (db - fd).abs() <= 1e-5 * fd.abs().max(1.0),
            "d beta/dp at {p_bar} bar: {db} vs {fd}"
        );
        rel(
            m.beta(p_bar * BAR - 101325.0).0,
            b,
            1e-12,
            "the model's beta",
        );
    }
}

/// The Jacobian by one-sided differences in direction `s` (+1 or -1) with Richardson
/// extrapolation (increments h, h/2): O(h^2), for points on a kink (stroke ends) where the
/// analytic Jacobian is the one-sided derivative.
fn jacobian_one_sided(m: &Cyl, s: f64) -> exosim::model::Jacobian {
    use exosim::model::{real_inputs, real_outputs};
    let inputs = real_inputs::<Cyl>();
    let outputs = real_outputs::<Cyl>();
    let n = Cyl::N_STATES;
    let cols: Vec<u32> = Cyl::STATE_VRS.iter().copied().chain(inputs).collect();
    let mut jac = exosim::model::Jacobian::zeros(n + outputs.len(), cols.len());
    let eval = |m: &Cyl| {
        let mut m = m.clone();
        m.calculate(0.0);
        let mut f = vec![0.0; n];
        m.derivatives(0.0, &mut f);
        f.extend(outputs.iter().map(|&vr| m.get_real(vr).unwrap()));
        f
    };
    let f0 = eval(m);
    for (c, &vr) in cols.iter().enumerate() {
        let var = Cyl::VARIABLES[vr as usize];
        let value = m.get_real(vr).unwrap();
        let h = s * 1e-6 * value.abs().max(var.nominal_or_one());
        let diff = |h: f64| {
            let mut up = m.clone();
            up.set_real(vr, value + h);
            let fu = eval(&up);
            (0..fu.len())
                .map(|r| (fu[r] - f0[r]) / h)
                .collect::<Vec<_>>()
        };
        let (d1, d2) = (diff(h), diff(h / 2.0));
        for r in 0..jac.rows {
            jac.set(r, c, 2.0 * d2[r] - d1[r]);
        }
    }
    jac
}

#[test]
fn analytic_jacobian_holds_at_every_branch() {
    let floor = 2000.0 - 101325.0;
    let base = Cyl {
        u: 0.3,
        x: 0.02,
        v: 0.01,
        p_a: 40.0 * BAR,
        p_b: 20.0 * BAR,
        x_v: 0.4,
        v_v: 0.3,
        ..Cyl::default()
    };
    let cases: Vec<(&str, Cyl, f64)> = vec![
        // Cavitation band with net outflow (rod extending, valve closed): clamp slope active.
        (
            "A cavitating",
            Cyl {
                p_a: floor + 2500.0,
                x_v: 0.02,
                v: 0.2,
                ..base.clone()
            },
            0.0,
        ),
        (
            "B cavitating",
            Cyl {
                p_b: floor + 1000.0,
                x_v: -0.05,
                v: -0.2,
                ..base.clone()
            },
            0.0,
        ),
        // Below p_vapour with inflow: beta held at its p_vapour value.
        (
            "A below p_vapour",
            Cyl {
                p_a: floor - 2e3,
                x_v: 0.6,
                v: 0.0,
                ..base.clone()
            },
            0.0,
        ),
        (
            "first-order spool",
            Cyl {
                valve_order: 1,
                ..base.clone()
            },
            0.0,
        ),
        (
            "p_S input, x_v > 0",
            Cyl {
                use_supply_input: true,
                p_s_in: 150.0 * BAR,
                ..base.clone()
            },
            0.0,
        ),
        (
            "p_S input, x_v < 0",
            Cyl {
                use_supply_input: true,
                p_s_in: 150.0 * BAR,
                x_v: -0.4,
                ..base.clone()
            },
            0.0,
        ),
        (
            "valveSizing 2",
            Cyl {
                valve_sizing: 2,
                x_v: -0.7,
                ..base.clone()
            },
            0.0,
        ),
        (
            "air-free oil",
            Cyl {
                air_fraction: 0.0,
                ..base.clone()
            },
            0.0,
        ),
        (
            "adiabatic air",
            Cyl {
                polytropic_index: 1.4,
                p_a: 3.0 * BAR,
                ..base.clone()
            },
            0.0,
        ),
        // Upper stop: linear, damping limited at +|f_c| (pressing fast), at -|f_c| (leaving fast).
        (
            "upper stop",
            Cyl {
                x: 0.0502,
                v: 0.1,
                ..base.clone()
            },
            0.0,
        ),
        (
            "upper stop, pressing fast",
            Cyl {
                x: 0.0502,
                v: 0.5,
                ..base.clone()
            },
            0.0,
        ),
        (
            "upper stop, leaving fast",
            Cyl {
                x: 0.0502,
                v: -0.5,
                ..base.clone()
            },
            0.0,
        ),
        (
            "lower stop, pressing fast",
            Cyl {
                x: -2e-4,
                v: -0.5,
                ..base.clone()
            },
            0.0,
        ),
        // Spool at its stroke stops (held: der(x_v) = 0), and beyond them (full opening).
        (
            "spool at the upper stop",
            Cyl {
                x_v: 1.001,
                v_v: 2.0,
                u: 0.5,
                ..base.clone()
            },
            0.0,
        ),
        (
            "spool at the lower stop",
            Cyl {
                x_v: -1.001,
                v_v: -2.0,
                ..base.clone()
            },
            0.0,
        ),
        (
            "spool beyond, returning",
            Cyl {
                x_v: 1.001,
                v_v: -2.0,
                ..base.clone()
            },
            0.0,
        ),
        // Exactly at the stroke ends: one-sided in the direction of motion.
        (
            "x = 0 leaving",
            Cyl {
                x: 0.0,
                v: 0.05,
                ..base.clone()
            },
            1.0,
        ),
        (
            "x = 0 at rest",
            Cyl {
                x: 0.0,
                v: 0.0,
                ..base.clone()
            },
            1.0,
        ),
        (
            "x = 0 pressing",
            Cyl {
                x: 0.0,
                v: -0.05,
                ..base.clone()
            },
            -1.0,
        ),
        (
            "x = stroke leaving",
            Cyl {
                x: 0.05,
                v: -0.05,
                ..base.clone()
            },
            -1.0,
        ),
        (
            "x = stroke at rest",
            Cyl {
                x: 0.05,
                v: 0.0,
                ..base.clone()
            },
            -1.0,
        ),
        (
            "x = stroke pressing",
            Cyl {
                x: 0.05,
                v: 0.05,
                ..base.clone()
            },
            1.0,
        ),
    ];
    for (what, m, side) in cases {
        let reference = if side == 0.0 {
            jacobian_central(&m)
        } else {
            jacobian_one_sided(&m, side)
        };
        if let Err(e) = compare_jacobian(&m, &reference) {
            panic!("{what}: {e}");
        }
    }
}

/// The spool stroke stop is nearly inelastic: with zeta = 0.3 the spool hits the upper stop,
/// the command reverses 1 ms later, and the spool must leave the stop within 0.5 ms (the stop
/// absorbs v_v at 50 w: about 0.13 ms here; a stop that only damps at w dwells 3-4 ms). Sampled
/// at 10 us communication steps.
#[test]
fn the_spool_leaves_its_stop_promptly_when_the_command_reverses() {
    let f = Fmu::<Cyl>::initialized(true, &[("zeta_valve", 0.3), ("u", 1.0), ("v", 0.0)], &[]);
    let h = 1e-5;
    let mut t = 0.0;
    let mut impact = None;
    let mut left = None;
    for _ in 0..20_000 {
        assert_eq!(f.step(t, h), fmi2OK, "{:?}", f.messages());
        t += h;
        let xv = f.get("x_v");
        match (impact, left) {
            (None, _) if xv >= 1.0 - 1e-9 => {
                impact = Some(t);
            }
            (Some(ti), None) if t >= ti + 1e-3 - 1e-12 && f.get("u") > 0.0 => {
                assert_eq!(f.set("u", -1.0), fmi2OK);
            }
            (Some(_), None) if f.get("u") < 0.0 && xv < 1.0 - 1e-6 => {
                left = Some(t);
                break;
            }
            _ => {}
        }
    }
    let ti = impact.expect("the spool never reached its stop");
    let tl = left.expect("the spool never left its stop");
    let dwell = tl - (ti + 1e-3);
    println!(
        "spool at the stop at t = {ti:.5} s, left {:.3} ms after the command reversed",
        dwell * 1e3
    );
    assert!(dwell <= 0.5e-3, "the spool dwelt {dwell} s at the stop");
}

/// A parameter field changed after `initialize` without `initialize` again is caught by debug
/// builds at the next evaluation (the tests' builds), instead of giving the old factors.
#[cfg(debug_assertions)]
#[test]
#[should_panic(expected = "a parameter changed after initialize without initialize again")]
fn a_parameter_changed_after_initialize_is_caught_in_debug_builds() {
    let mut m = Cyl::default();
    m.initialize(0.0).expect("valid parameters");
    m.d_bore = 0.04;
    let mut dx = [0.0; 4];
    m.derivatives(0.0, &mut dx);
}

/// A bore and rod set through the FMI API reach the force: p_A A_A - p_B A_B with the new areas
/// (valve closed, rod at rest: no friction, no end stop; 1e-12 relative).
#[test]
fn geometry_set_through_the_fmu_reaches_the_force() {
    let (d, r) = (0.04, 0.018);
    let f = Fmu::<Cyl>::initialized(
        true,
        &[
            ("D_bore", d),
            ("d_rod", r),
            ("p_A_start", 40.0 * BAR),
            ("p_B_start", 10.0 * BAR),
            ("x", 0.025),
            ("v", 0.0),
        ],
        &[],
    );
    let aa = std::f64::consts::FRAC_PI_4 * d * d;
    let ab = std::f64::consts::FRAC_PI_4 * (d * d - r * r);
    rel(f.get("F"), 40.0 * BAR * aa - 10.0 * BAR * ab, 1e-12, "F");
}

/// The valve's parameters set through the FMI API reach its flow: after the spool has opened
/// (u = 0.7, 50 ms of 1 ms steps), Q_A read from the FMU is K x_v q(p_S - p_A) with
/// K = Q_N / sqrt(dp_N) and p_cr from Re_cr, nu and rho at the FMU's own states (1e-12
/// relative), with every one of those parameters away from its default.
#[test]
fn valve_parameters_set_through_the_fmu_reach_the_flow() {
    let (q_n, dp_n, re_cr, nu, rho, p_s) =
        (25e-3 / 60.0, 50.0 * BAR, 60.0, 30e-6, 850.0, 120.0 * BAR);
    let f = Fmu::<Cyl>::initialized(
        true,
        &[
            ("Q_N", q_n),
            ("dp_N", dp_n),
            ("Re_cr", re_cr),
            ("nu", nu),
            ("rho", rho),
            ("p_supply", p_s),
            ("u", 0.7),
            ("x", 0.025),
            ("v", 0.01),
        ],
        &[],
    );
    let mut t = 0.0;
    for _ in 0..50 {
        assert_eq!(f.step(t, 1e-3), fmi2OK, "{:?}", f.messages());
        t += 1e-3;
    }
    let (x_v, p_a) = (f.get("x_v"), f.get("p_A"));
    assert!(x_v > 0.5, "the spool did not open: x_v = {x_v}");
    let model = Cyl {
        q_n,
        dp_n,
        re_cr,
        nu,
        rho,
        ..Cyl::default()
    };
    let k = q_n / dp_n.sqrt();
    rel(model.valve_gain(), k, 1e-15, "K");
    let expected = k * x_v * regularized_root(p_s - p_a, model.p_cr()).0;
    rel(f.get("Q_A"), expected, 1e-12, "Q_A");
}

/// A parameter set through the model's setter after `initialize`, with the `on_set` the FMI
/// API calls after every set (the path of a tunable parameter between steps), refreshes the
/// stored factors: the derivatives are those of a model initialized with the new value.
#[test]
fn a_parameter_set_after_initialize_with_on_set_refreshes_the_factors() {
    let mut m = Cyl::default();
    m.initialize(0.0).expect("valid parameters");
    assert!(m.set_real(Cyl::VR_D_BORE, 0.04));
    m.on_set(Cyl::VR_D_BORE);
    let mut fresh = Cyl::default();
    assert!(fresh.set_real(Cyl::VR_D_BORE, 0.04));
    fresh.initialize(0.0).expect("valid parameters");
    for c in [&mut m, &mut fresh] {
        [c.u, c.x, c.v] = [0.5, 0.03, 0.05];
        c.set_states(&[40.0 * BAR, 20.0 * BAR, 0.5, 0.0]);
    }
    let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
    m.derivatives(0.0, &mut a);
    fresh.derivatives(0.0, &mut b);
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{a:?} vs {b:?}");
}

/// The integrator measures a chamber pressure's error as the oil volume error it stands for:
/// the default magnitude `nominal + |p|` scaled by `beta(p)/beta_L` at the lower of the step's
/// two pressures (the spool's states keep the default). Checked against the mixture's own
/// modulus (exactly) and, for what it means, near vacuum and at 100 bar.
#[test]
fn pressure_errors_are_measured_as_oil_volume_errors() {
    let mut m = Cyl::default();
    m.initialize(0.0).unwrap();
    let nominal = |i: usize| Cyl::VARIABLES[Cyl::STATE_VRS[i] as usize].nominal_or_one();
    let default = |i: usize, a: f64, b: f64| nominal(i) + a.abs().max(b.abs());
    let beta = |p: f64| {
        bulk_modulus(
            p + m.p_atm,
            m.beta_l,
            m.air_fraction,
            m.polytropic_index,
            m.p_atm,
        )
        .0
    };
    for state in [0, 1] {
        for (lo, hi) in [
            (-96e3, -95e3),
            (-50e3, 2e5),
            (0.0, 1e6),
            (5e6, 1e7),
            (2e7, 1e7),
        ] {
            let got = m.error_magnitude(state, nominal(state), lo, hi);
            let expected = default(state, lo, hi) * beta(f64::min(lo, hi)) / m.beta_l;
            rel(
                got,
                expected,
                1e-15,
                &format!("state {state} over [{lo}, {hi}] Pa"),
            );
        }
    }
    // 5 kPa absolute (3 kPa above the vapour pressure, as chamber B reaches in the bench's
    // motion): thousands of times tighter than the default; at 100 bar within 1 % of it.
    let p_vacuum = 5e3 - m.p_atm;
    let ratio = m.error_magnitude(1, nominal(1), p_vacuum, p_vacuum) / default(1, p_vacuum, 0.0);
    assert!(ratio < 1e-3, "near vacuum: {ratio:e} of the default");
    let ratio = m.error_magnitude(0, nominal(0), 1e7, 1e7) / default(0, 1e7, 1e7);
    rel(ratio, 1.0, 0.01, "at 100 bar");
    for state in [2, 3] {
        assert_eq!(
            m.error_magnitude(state, nominal(state), -0.3, 0.2),
            default(state, -0.3, 0.2),
            "spool state {state}"
        );
    }
    // The states the rule scales are the chamber pressures, in this order.
    let names: Vec<&str> = Cyl::STATE_VRS
        .iter()
        .map(|&vr| Cyl::VARIABLES[vr as usize].name)
        .collect();
    assert_eq!(names[..2], ["p_A", "p_B"], "{names:?}");
    // Below the vapour pressure the modulus stays at its value there, so does the magnitude.
    let below = m.p_vapour - m.p_atm - 500.0;
    let at_vapour = m.p_vapour - m.p_atm;
    rel(
        m.error_magnitude(1, nominal(1), below, below),
        default(1, below, below) * beta(at_vapour) / m.beta_l,
        1e-15,
        "below the vapour pressure",
    );
    // Without air the oil is as stiff at every pressure: the default magnitude.
    let mut oil = Cyl {
        air_fraction: 0.0,
        ..Cyl::default()
    };
    oil.initialize(0.0).unwrap();
    assert_eq!(
        oil.error_magnitude(1, nominal(1), p_vacuum, 2e5),
        default(1, p_vacuum, 2e5),
        "no air"
    );
    // A parameter set after initialize through the model's interface (as fmi2SetReal does)
    // counts at once: half the liquid's modulus leaves the mixture's near vacuum about as it
    // was (the air sets it there), so the magnitude about doubles.
    let before = m.error_magnitude(1, nominal(1), p_vacuum, p_vacuum);
    let (b_old, beta_l_old) = (beta(p_vacuum), m.beta_l);
    let vr = Cyl::VARIABLES
        .iter()
        .find(|v| v.name == "beta_L")
        .unwrap()
        .value_reference;
    assert!(m.set_real(vr, 0.8e9));
    m.on_set(vr);
    let after = m.error_magnitude(1, nominal(1), p_vacuum, p_vacuum);
    let b_new = bulk_modulus(
        p_vacuum + m.p_atm,
        0.8e9,
        m.air_fraction,
        m.polytropic_index,
        m.p_atm,
    )
    .0;
    rel(
        after / before,
        (b_new / 0.8e9) / (b_old / beta_l_old),
        1e-12,
        "beta_L set after initialize",
    );
    assert!(after > 1.9 * before, "{after} against {before}");
    // A liquid modulus of 10 MPa (its range starts at 1 MPa) with 50 % air: at 50 bar the air,
    // n p = 5 MPa, is as stiff as the liquid, and the mixture's modulus exceeds beta_L above
    // about 90 bar, where the ratio is capped at 1 (the default magnitude).
    let mut soft = Cyl {
        beta_l: 1e7,
        air_fraction: 0.5,
        ..Cyl::default()
    };
    soft.initialize(0.0).unwrap();
    let p_high = 2e7;
    let soft_beta = bulk_modulus(
        p_high + soft.p_atm,
        soft.beta_l,
        soft.air_fraction,
        soft.polytropic_index,
        soft.p_atm,
    )
    .0;
    assert!(soft_beta > soft.beta_l, "{soft_beta}");
    assert_eq!(
        soft.error_magnitude(0, nominal(0), p_high, p_high),
        default(0, p_high, p_high),
        "capped at the default"
    );
}
