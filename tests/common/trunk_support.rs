//! The monolithic reference of `systems/trunk_support.ssd`: the same Rust models (HumanBody, two
//! PneumaticMotors, two PidControllers) through the model core, no FMI in between, with the
//! parameters, the two linear transformations and the connection list read from (and checked
//! against) the .ssd, integrated as one ODE by classical RK4 with a fixed step (1e-5 s resolves
//! the fastest mode, the 92 Hz flexspline, with 1000 steps per period; tests/trunk_support.rs
//! checks the convergence against 2e-5 s). Couplings are algebraic: at each stage the PIDs see
//! the current body torque and sensor states, the motors the current valve voltages and shaft
//! motion, the body the current unit torques.
#![allow(dead_code)]

use std::path::Path;

use exosim::master::ssp::{ParameterValue, SystemStructure};
use exosim::model::{Model, ModelInterface};
use human_body::HumanBody;
use pid_controller::PidController;
use pneumatic_motor::PneumaticMotor;

fn vr<M: Model>(name: &str) -> u32 {
    M::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{}: no variable {name}", M::INFO.name))
        .value_reference
}

fn apply<M: Model>(m: &mut M, decl: &SystemStructure, component: &str) {
    let c = decl
        .components
        .iter()
        .find(|c| c.name == component)
        .unwrap_or_else(|| panic!("no component {component} in the .ssd"));
    for p in &c.parameters {
        let r = vr::<M>(&p.name);
        let ok = match &p.value {
            ParameterValue::Real(x) => m.set_real(r, *x),
            ParameterValue::Integer(x) => m.set_integer(r, *x as i32),
            ParameterValue::Boolean(x) => m.set_boolean(r, *x),
            other => panic!("{component}.{}: unexpected value {other:?}", p.name),
        };
        assert!(ok, "{component}.{} not settable", p.name);
    }
}

/// Factor of the linear transformation on the connection into `to`.`var` (1 without one).
fn factor(decl: &SystemStructure, to: &str, var: &str) -> f64 {
    let c = decl
        .connections
        .iter()
        .find(|c| c.end_element.as_deref() == Some(to) && c.end_connector == var)
        .unwrap_or_else(|| panic!("no connection into {to}.{var}"));
    c.transformation.as_ref().map_or(1.0, |t| {
        assert_eq!(t.offset, 0.0);
        t.factor
    })
}

/// The coupled system.
#[derive(Clone)]
pub struct TrunkSupport {
    body: HumanBody,
    motors: [PneumaticMotor; 2],
    pids: [PidController; 2],
    set_factor: f64,
    fb_factor: f64,
}

/// Signals recorded at each output point.
pub const SIGNALS: [&str; 7] = [
    "body.hip.tau",
    "body.hip.tau_act",
    "body.hip.tau_muscle",
    "motorL.tau",
    "motorR.tau",
    "pidL.y",
    "pidR.y",
];

impl TrunkSupport {
    /// The system of the .ssd at `ssd`, initialised at t = 0.
    pub fn new(ssd: &Path) -> Self {
        let text = std::fs::read_to_string(ssd).expect("read the .ssd");
        let decl =
            SystemStructure::parse(&text, ssd, ssd.parent().unwrap()).expect("parse the .ssd");
        let mut body = HumanBody::default();
        apply(&mut body, &decl, "body");
        let mut motors = [PneumaticMotor::default(), PneumaticMotor::default()];
        apply(&mut motors[0], &decl, "motorL");
        apply(&mut motors[1], &decl, "motorR");
        let mut pids = [PidController::default(), PidController::default()];
        apply(&mut pids[0], &decl, "pidL");
        apply(&mut pids[1], &decl, "pidR");
        let mut wiring: Vec<String> = decl
            .connections
            .iter()
            .map(|c| {
                format!(
                    "{}.{}->{}.{}",
                    c.start_element.as_deref().unwrap_or(""),
                    c.start_connector,
                    c.end_element.as_deref().unwrap_or(""),
                    c.end_connector
                )
            })
            .collect();
        wiring.sort();
        let mut expected: Vec<String> = Vec::new();
        for (s, input) in [("L", "hip.tau_in"), ("R", "hip.tau_in2")] {
            expected.extend([
                format!("motor{s}.tau->body.{input}"),
                format!("body.hip.q->motor{s}.theta_out"),
                format!("body.hip.w->motor{s}.omega_out"),
                format!("body.hip.tau->pid{s}.u_s"),
                format!("motor{s}.tau_FB->pid{s}.u_m"),
                format!("pid{s}.y->motor{s}.u_A"),
            ]);
        }
        expected.sort();
        assert_eq!(
            wiring, expected,
            "the .ssd's connections are not the ones modelled here"
        );
        let set_factor = factor(&decl, "pidL", "u_s");
        let fb_factor = factor(&decl, "pidL", "u_m");
        assert_eq!(set_factor, factor(&decl, "pidR", "u_s"));
        assert_eq!(fb_factor, factor(&decl, "pidR", "u_m"));
        let mut s = Self {
            body,
            motors,
            pids,
            set_factor,
            fb_factor,
        };
        s.body.validate().unwrap();
        s.body.initialize(0.0).unwrap();
        s.body.calculate(0.0);
        for m in &mut s.motors {
            m.validate().unwrap();
            m.theta_out = s.body.hip_q;
            m.omega_out = s.body.hip_w;
            m.initialize(0.0).unwrap();
        }
        for p in &mut s.pids {
            p.validate().unwrap();
            p.initialize(0.0).unwrap();
        }
        s.couple(0.0);
        s
    }

    fn sizes() -> [usize; 5] {
        [
            HumanBody::N_STATES,
            PneumaticMotor::N_STATES,
            PneumaticMotor::N_STATES,
            PidController::N_STATES,
            PidController::N_STATES,
        ]
    }

    /// Number of states.
    pub fn n() -> usize {
        Self::sizes().iter().sum()
    }

    fn states(&self) -> Vec<f64> {
        let mut x = vec![0.0; Self::n()];
        let s = Self::sizes();
        let (a, rest) = x.split_at_mut(s[0]);
        self.body.get_states(a);
        let (b, rest) = rest.split_at_mut(s[1]);
        self.motors[0].get_states(b);
        let (c, rest) = rest.split_at_mut(s[2]);
        self.motors[1].get_states(c);
        let (d, e) = rest.split_at_mut(s[3]);
        self.pids[0].get_states(d);
        self.pids[1].get_states(e);
        x
    }

    fn set(&mut self, x: &[f64]) {
        let s = Self::sizes();
        let (a, rest) = x.split_at(s[0]);
        self.body.set_states(a);
        let (b, rest) = rest.split_at(s[1]);
        self.motors[0].set_states(b);
        let (c, rest) = rest.split_at(s[2]);
        self.motors[1].set_states(c);
        let (d, e) = rest.split_at(s[3]);
        self.pids[0].set_states(d);
        self.pids[1].set_states(e);
    }

    /// Evaluates every output at time `t` from the states (the algebraic couplings in order).
    fn couple(&mut self, t: f64) {
        self.body.calculate(t);
        for k in 0..2 {
            let p = &mut self.pids[k];
            p.u_s = self.set_factor * self.body.hip_tau;
            p.u_m = self.fb_factor * self.motors[k].tau_fb;
            p.calculate(t);
            let m = &mut self.motors[k];
            m.u_a = self.pids[k].y;
            m.theta_out = self.body.hip_q;
            m.omega_out = self.body.hip_w;
            m.calculate(t);
        }
        self.body.hip_tau_in = self.motors[0].tau;
        self.body.hip_tau_in2 = self.motors[1].tau;
        self.body.calculate(t);
    }

    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.set(x);
        self.couple(t);
        let s = Self::sizes();
        let (a, rest) = dx.split_at_mut(s[0]);
        self.body.derivatives(t, a);
        let (b, rest) = rest.split_at_mut(s[1]);
        self.motors[0].derivatives(t, b);
        let (c, rest) = rest.split_at_mut(s[2]);
        self.motors[1].derivatives(t, c);
        let (d, e) = rest.split_at_mut(s[3]);
        self.pids[0].derivatives(t, d);
        self.pids[1].derivatives(t, e);
    }

    /// The recorded signals at the current state.
    pub fn signals(&self) -> [f64; 7] {
        [
            self.body.hip_tau,
            self.body.hip_tau_act,
            self.body.hip_tau_muscle,
            self.motors[0].tau,
            self.motors[1].tau,
            self.pids[0].y,
            self.pids[1].y,
        ]
    }

    /// Integrates to `stop` with RK4 step `h`, recording [`SIGNALS`] every `every` steps
    /// (at t = 0 first). Returns (times, rows).
    pub fn run(mut self, stop: f64, h: f64, every: usize) -> (Vec<f64>, Vec<[f64; 7]>) {
        let steps = (stop / h).round() as usize;
        let n = Self::n();
        let mut x = self.states();
        let (mut k1, mut k2, mut k3, mut k4, mut y) = (
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
        );
        let mut times = vec![0.0];
        let mut rows = vec![self.signals()];
        for i in 0..steps {
            let t = i as f64 * h;
            self.rhs(t, &x, &mut k1);
            for j in 0..n {
                y[j] = x[j] + 0.5 * h * k1[j];
            }
            self.rhs(t + 0.5 * h, &y, &mut k2);
            for j in 0..n {
                y[j] = x[j] + 0.5 * h * k2[j];
            }
            self.rhs(t + 0.5 * h, &y, &mut k3);
            for j in 0..n {
                y[j] = x[j] + h * k3[j];
            }
            self.rhs(t + h, &y, &mut k4);
            for j in 0..n {
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            if (i + 1) % every == 0 {
                self.set(&x);
                self.couple(t + h);
                times.push((i + 1) as f64 * h);
                rows.push(self.signals());
            }
        }
        (times, rows)
    }
}
