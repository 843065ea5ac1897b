//! The monolithic reference of `systems/squat_hydraulic.ssd`: the same Rust models (the free
//! HumanBody, the driven reference HumanBody, three HydraulicCylinders, three PidControllers)
//! through the model core, no FMI in between, with the parameters, the linear transformations and
//! the connection list read from (and checked against) the .ssd, integrated as one ODE by the
//! core's stiff ESDIRK34 ([`Squat::run_stiff`]). Couplings are algebraic: at each stage the PIDs see the
//! current angles and reference rates, the cylinders the current valve commands and rod motion,
//! the body the current cylinder forces.
#![allow(dead_code)]

use std::path::Path;

use exosim::master::ssp::{ParameterValue, SystemStructure};
use exosim::model::solver::{solve, Method, OdeProblem};
use exosim::model::{Model, ModelInterface};
use human_body::HumanBody;
use hydraulic_cylinder::HydraulicCylinder;
use pid_controller::PidController;

fn apply<M: Model>(m: &mut M, decl: &SystemStructure, component: &str) {
    let c = decl
        .components
        .iter()
        .find(|c| c.name == component)
        .unwrap_or_else(|| panic!("no component {component} in the .ssd"));
    for p in &c.parameters {
        let vr = M::VARIABLES
            .iter()
            .find(|v| v.name == p.name)
            .unwrap_or_else(|| panic!("{component}: no variable {}", p.name))
            .value_reference;
        let ok = match &p.value {
            ParameterValue::Real(x) => m.set_real(vr, *x),
            ParameterValue::Integer(x) => m.set_integer(vr, *x as i32),
            ParameterValue::Boolean(x) => m.set_boolean(vr, *x),
            other => panic!("{component}.{}: unexpected value {other:?}", p.name),
        };
        assert!(ok, "{component}.{} not settable", p.name);
    }
}

/// Signals recorded at each output point.
pub const SIGNALS: [&str; 9] = [
    "cyl1.F",
    "cyl2.F",
    "cyl3.F",
    "cyl1.p_A",
    "cyl2.p_A",
    "cyl3.p_A",
    "body.ankle.q",
    "body.knee.q",
    "body.hip.q",
];

/// The coupled system.
pub struct Squat {
    body: HumanBody,
    reference: HumanBody,
    cylinders: [HydraulicCylinder; 3],
    pids: [PidController; 3],
    /// Rod position offsets: x = length + offset, per cylinder (hip, knee, ankle).
    offsets: [f64; 3],
}

impl Squat {
    /// The system of the .ssd at `ssd`, initialised at t = 0.
    pub fn new(ssd: &Path) -> Self {
        let text = std::fs::read_to_string(ssd).expect("read the .ssd");
        let decl =
            SystemStructure::parse(&text, ssd, ssd.parent().unwrap()).expect("parse the .ssd");
        let acts = ["hipAct", "kneeAct", "ankleAct"];
        let joints = ["hip", "knee", "ankle"];
        let mut expected: Vec<String> = Vec::new();
        for n in 0..3 {
            let (a, j, c, p) = (
                acts[n],
                joints[n],
                format!("cyl{}", n + 1),
                format!("pid{}", n + 1),
            );
            expected.extend([
                format!("body.{a}.length->{c}.x"),
                format!("body.{a}.rate->{c}.v"),
                format!("{c}.F->body.{a}.F"),
                format!("reference.{j}.q->{p}.u_s"),
                format!("body.{j}.q->{p}.u_m"),
                format!("reference.{a}.rate->{p}.u_ff"),
                format!("{p}.y->{c}.u"),
            ]);
        }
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
        expected.sort();
        assert_eq!(
            wiring, expected,
            "the .ssd's connections are not the ones modelled here"
        );
        let mut offsets = [0.0; 3];
        for (n, o) in offsets.iter_mut().enumerate() {
            let c = decl
                .connections
                .iter()
                .find(|c| {
                    c.end_element.as_deref() == Some(&format!("cyl{}", n + 1))
                        && c.end_connector == "x"
                })
                .unwrap();
            let t = c.transformation.as_ref().expect("x = length + offset");
            assert_eq!(t.factor, 1.0);
            *o = t.offset;
        }
        for c in &decl.connections {
            if c.end_connector != "x" {
                assert!(c.transformation.is_none(), "{c:?}");
            }
        }
        let mut body = HumanBody::default();
        apply(&mut body, &decl, "body");
        let mut reference = HumanBody::default();
        apply(&mut reference, &decl, "reference");
        let mut cylinders = std::array::from_fn(|_| HydraulicCylinder::default());
        let mut pids = std::array::from_fn(|_| PidController::default());
        for n in 0..3 {
            apply(&mut cylinders[n], &decl, &format!("cyl{}", n + 1));
            apply(&mut pids[n], &decl, &format!("pid{}", n + 1));
        }
        let mut s = Self {
            body,
            reference,
            cylinders,
            pids,
            offsets,
        };
        for b in [&mut s.body, &mut s.reference] {
            b.validate().unwrap();
            b.initialize(0.0).unwrap();
        }
        s.body.calculate(0.0);
        s.reference.calculate(0.0);
        let (len, rate) = s.motion();
        for n in 0..3 {
            let c = &mut s.cylinders[n];
            c.validate().unwrap();
            (c.x, c.v) = (len[n] + s.offsets[n], rate[n]);
            c.initialize(0.0).unwrap();
            s.pids[n].validate().unwrap();
            s.pids[n].initialize(0.0).unwrap();
        }
        s.couple(0.0);
        s
    }

    /// Actuator lengths and rates of the body (hip, knee, ankle).
    fn motion(&self) -> ([f64; 3], [f64; 3]) {
        let b = &self.body;
        (
            [b.hip_act_length, b.knee_act_length, b.ankle_act_length],
            [b.hip_act_rate, b.knee_act_rate, b.ankle_act_rate],
        )
    }

    fn sizes() -> [usize; 8] {
        let (h, c, p) = (
            HumanBody::N_STATES,
            HydraulicCylinder::N_STATES,
            PidController::N_STATES,
        );
        [h, h, c, c, c, p, p, p]
    }

    /// Number of states.
    pub fn n() -> usize {
        Self::sizes().iter().sum()
    }

    fn for_each_state(&mut self, mut f: impl FnMut(&mut dyn StateAccess, usize)) {
        let mut at = 0;
        let s = Self::sizes();
        f(&mut self.body, at);
        at += s[0];
        f(&mut self.reference, at);
        at += s[1];
        for c in &mut self.cylinders {
            f(c, at);
            at += s[2];
        }
        for p in &mut self.pids {
            f(p, at);
            at += s[5];
        }
    }

    fn states(&mut self) -> Vec<f64> {
        let mut x = vec![0.0; Self::n()];
        self.for_each_state(|m, at| m.get(&mut x[at..at + m.len()]));
        x
    }

    fn set(&mut self, x: &[f64]) {
        self.for_each_state(|m, at| m.put(&x[at..at + m.len()]));
    }

    /// Evaluates every output at time `t` from the states (the algebraic couplings in order).
    fn couple(&mut self, t: f64) {
        self.body.calculate(t);
        self.reference.calculate(t);
        let r = &self.reference;
        let q_ref = [r.hip_q, r.knee_q, r.ankle_q];
        let rate_ref = [r.hip_act_rate, r.knee_act_rate, r.ankle_act_rate];
        let b = &self.body;
        let q = [b.hip_q, b.knee_q, b.ankle_q];
        let (len, rate) = self.motion();
        let mut force = [0.0; 3];
        for n in 0..3 {
            let p = &mut self.pids[n];
            (p.u_s, p.u_m, p.u_ff) = (q_ref[n], q[n], rate_ref[n]);
            p.calculate(t);
            let c = &mut self.cylinders[n];
            (c.u, c.x, c.v) = (self.pids[n].y, len[n] + self.offsets[n], rate[n]);
            c.calculate(t);
            force[n] = c.force;
        }
        let b = &mut self.body;
        (b.hip_act_force, b.knee_act_force, b.ankle_act_force) = (force[0], force[1], force[2]);
        b.calculate(t);
    }

    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.set(x);
        self.couple(t);
        let mut parts: Vec<(usize, Vec<f64>)> = Vec::new();
        self.for_each_state(|m, at| {
            let mut d = vec![0.0; m.len()];
            m.der(t, &mut d);
            parts.push((at, d));
        });
        for (at, d) in parts {
            dx[at..at + d.len()].copy_from_slice(&d);
        }
    }

    /// The recorded signals at the current state.
    pub fn signals(&self) -> [f64; 9] {
        let (c, b) = (&self.cylinders, &self.body);
        [
            c[0].force, c[1].force, c[2].force, c[0].p_a, c[1].p_a, c[2].p_a, b.ankle_q, b.knee_q,
            b.hip_q,
        ]
    }
}

impl Squat {
    /// Integrates to `stop` with the stiff ESDIRK34 of the model core at relative tolerance
    /// `rtol` (absolute `rtol` times each state's start magnitude, at least 1), restarted at every
    /// output point `dt`, recording [`SIGNALS`] there (at t = 0 first).
    pub fn run_stiff(mut self, stop: f64, dt: f64, rtol: f64) -> (Vec<f64>, Vec<[f64; 9]>) {
        let mut x = self.states();
        let atol: Vec<f64> = x.iter().map(|v| rtol * v.abs().max(1.0)).collect();
        let steps = (stop / dt).round() as usize;
        let mut times = vec![0.0];
        let mut rows = vec![self.signals()];
        let cell = std::cell::RefCell::new(self);
        let mut first = dt * 1e-3;
        for i in 0..steps {
            let (t0, t1) = (i as f64 * dt, (i + 1) as f64 * dt);
            let rhs = |t: f64, x: &[f64], dx: &mut [f64]| cell.borrow_mut().rhs(t, x, dx);
            let problem = OdeProblem {
                x0: &x,
                atol: &atol,
                rtol,
                t0,
                t1,
                first_step: first,
                rhs: &rhs,
                jac_v: None,
            };
            let (_, y, report) = solve(Method::Esdirk34, &problem, &mut |_, _, _| Ok(None))
                .unwrap_or_else(|e| panic!("monolithic squat at t = {t0}: {e}"));
            first = report.last_step.min(dt);
            x = y;
            let mut s = cell.borrow_mut();
            s.set(&x);
            s.couple(t1);
            times.push(t1);
            rows.push(s.signals());
        }
        (times, rows)
    }
}

/// State access over the three model types, for the loops above.
trait StateAccess {
    fn len(&self) -> usize;
    fn get(&self, x: &mut [f64]);
    fn put(&mut self, x: &[f64]);
    fn der(&self, t: f64, dx: &mut [f64]);
}

impl<M: Model> StateAccess for M {
    fn len(&self) -> usize {
        M::N_STATES
    }
    fn get(&self, x: &mut [f64]) {
        self.get_states(x)
    }
    fn put(&mut self, x: &[f64]) {
        self.set_states(x)
    }
    fn der(&self, t: f64, dx: &mut [f64]) {
        self.derivatives(t, dx)
    }
}
