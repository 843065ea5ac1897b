//! `Model::state_jacobian` and `Model::derivatives_and_state_jacobian` overrides (what the
//! integrator reads) against the state rows of the full analytic `Model::jacobian` (itself checked against finite differences in each model's
//! tests), at operating points that reach every branch: PID limited and free, each controller
//! type; cylinder spool on either side, beyond its stroke, at a stop, chambers cavitating;
//! pneumatic motor driving and back-driven, both valve orders, with and without hysteresis.

use exosim::model::solver::jacobian_shape;
use exosim::model::{Jacobian, Model, ModelInterface};
use hydraulic_cylinder::HydraulicCylinder as Cyl;
use pid_controller::{controller_type, PidController as Pid};
use pneumatic_motor::PneumaticMotor as Pm;

/// Every entry of the state rows of `state_jacobian` equals the full Jacobian's within 1e-12 of
/// the row's largest entry (the two may sum the same terms in another order).
fn assert_state_block_matches<M: Model>(model: &M, case: &str) {
    let (rows, cols) = jacobian_shape::<M>();
    let mut full = Jacobian::zeros(rows, cols);
    assert!(
        model.jacobian(0.0, &mut full),
        "{case}: no analytic Jacobian"
    );
    // Filled with NaN first: an entry the override leaves out shows.
    let mut states = Jacobian::zeros(rows, cols);
    states.data.fill(f64::NAN);
    assert!(model.state_jacobian(0.0, &mut states), "{case}");
    // The state rows over every column: the integrator reads the input columns too (df/du
    // du/dt with driven inputs).
    let n = M::N_STATES;
    for r in 0..n {
        let scale = (0..cols).map(|c| full.get(r, c).abs()).fold(0.0, f64::max);
        for c in 0..cols {
            let (a, b) = (states.get(r, c), full.get(r, c));
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "{case}: entry ({r}, {c}) is {a} in state_jacobian, {b} in jacobian"
            );
        }
    }
    // The combined call the integrator makes at each step's start gives exactly what the two
    // separate calls give.
    let mut dx = vec![0.0; n];
    model.derivatives(0.0, &mut dx);
    let mut both_dx = vec![f64::NAN; n];
    let mut both = Jacobian::zeros(rows, cols);
    both.data.fill(f64::NAN);
    assert!(
        model.derivatives_and_state_jacobian(0.0, &mut both_dx, &mut both),
        "{case}"
    );
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&both_dx),
        bits(&dx),
        "{case}: derivatives_and_state_jacobian's derivatives {both_dx:?} vs {dx:?}"
    );
    for r in 0..n {
        for c in 0..cols {
            assert_eq!(
                both.get(r, c).to_bits(),
                states.get(r, c).to_bits(),
                "{case}: entry ({r}, {c}) of derivatives_and_state_jacobian"
            );
        }
    }
}

#[test]
fn pid_state_jacobian_is_the_state_rows_of_its_jacobian() {
    for kind in [
        controller_type::P,
        controller_type::PI,
        controller_type::PD,
        controller_type::PID,
    ] {
        for (y_max, error) in [(1e6, 0.3), (0.5, 3.0), (0.5, -3.0)] {
            let mut m = Pid {
                controller_type: kind,
                y_max,
                k: 2.0,
                td: 0.1,
                ..Pid::default()
            };
            m.initialize(0.0).unwrap();
            (m.u_s, m.u_m) = (error, 0.0);
            (m.x_i, m.x_d) = (0.4, -0.2);
            assert_state_block_matches(
                &m,
                &format!("PID type {kind}, yMax {y_max}, error {error}"),
            );
            // With feed-forward (its gain enters the output's row and the tracking term).
            (m.with_feed_forward, m.k_ff, m.u_ff) = (true, 0.7, 0.3);
            assert_state_block_matches(
                &m,
                &format!("PID type {kind}, yMax {y_max}, error {error}, feed-forward"),
            );
        }
    }
}

#[test]
fn cylinder_state_jacobian_is_the_state_rows_of_its_jacobian() {
    let mut points = Vec::new();
    for x_v in [0.4, -0.4, 1.2, -1.0] {
        for (p_a, p_b) in [(5e6, 2e6), (-0.1e6, 3e6), (1e5, -0.0995e6)] {
            for (x, v, v_v) in [(0.05, 0.1, 0.0), (0.0, -0.01, 2.0), (0.1, 0.02, -3.0)] {
                points.push((x_v, p_a, p_b, x, v, v_v));
            }
        }
    }
    for order in [1, 2] {
        for &(x_v, p_a, p_b, x, v, v_v) in &points {
            let mut m = Cyl {
                valve_order: order,
                ..Cyl::default()
            };
            m.initialize(0.0).unwrap();
            (m.x_v, m.p_a, m.p_b, m.x, m.v, m.u) = (x_v, p_a, p_b, x, v, 0.3);
            if order == 2 {
                m.v_v = v_v;
            }
            assert_state_block_matches(
                &m,
                &format!("cylinder order {order}, x_v {x_v}, p_A {p_a}, p_B {p_b}, x {x}, v {v}"),
            );
        }
    }
}

#[test]
fn pneumatic_motor_state_jacobian_is_the_state_rows_of_its_jacobian() {
    // States p_A, p_B, r_A, r_B, uh_A, uh_B, theta_m, omega_m, phi, tau_FB; inputs u_A, u_B,
    // theta_out, omega_out (points of tests/pneumatic_motor.rs's Jacobian check).
    let points: [[f64; 14]; 4] = [
        [
            4.5e5, 1.2e5, 3e5, -2e5, 7.5, 2.2, 31.0, 350.0, 4.6e-4, 25.0, 8.0, 2.0, 0.3, 2.0,
        ],
        [
            2.2e5, 5.5e5, -1e5, 4e4, 3.1, 9.2, -12.0, -600.0, -9.1e-4, -40.0, 3.0, 9.0, -0.1, -4.0,
        ],
        [
            4.3e5, 1.2e5, 0.0, 0.0, 6.1, 2.1, 1.0, -2.0, 3e-4, 20.0, 6.0, 2.0, 0.1, -0.01,
        ],
        // The play state of valve A above its voltage by more than the band's half-width.
        [
            4.5e5, 1.2e5, 3e5, -2e5, 8.4, 2.2, 31.0, 350.0, 4.6e-4, 25.0, 8.0, 2.0, 0.3, 2.0,
        ],
    ];
    // Without hysteresis and with a band of 0.5 V, the play on the voltage with a dead zone of
    // +-0.25 V: at the first point valve A's voltage 0.5 V above its play state (outside the
    // band), valve B's 0.2 V below (inside); at the last valve A's 0.4 V below (outside).
    for hysteresis in [0.0, 0.5] {
        for order in [1, 2] {
            for x in points {
                let mut m = Pm {
                    valve_order: order,
                    hysteresis,
                    ..Pm::default()
                };
                m.set_states(&x[..10]);
                (m.u_a, m.u_b, m.theta_out, m.omega_out) = (x[10], x[11], x[12], x[13]);
                assert_state_block_matches(
                    &m,
                    &format!("motor order {order}, hysteresis {hysteresis} at {x:?}"),
                );
            }
        }
    }
}
