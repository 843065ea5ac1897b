//! PneumaticMotor: the actuation unit of seed 004 (trunk-support exoskeleton, DIMEAS) from valve
//! voltage to output-shaft torque: two electro-pneumatic proportional pressure valves (0-10 V ->
//! 0-6 bar) feeding the two ports of a reversible vane air motor, which drives the output shaft
//! through a harmonic drive (ratio 100) with the catalogue three-segment torsional stiffness.
//! Force-element causality (physics.md 5.1): inputs valve voltages and output-shaft angle and
//! speed from the body, output torque on the shaft. Equations from physics.md section 2:
//!
//! ```text
//! valve i (A, B):   p_set = p_max clamp(u/10 V, 0, 1), 0 below u_zero (zero-point suppression)
//!                   der(p) = (p_set - p)/tau_valve            (valveOrder = 1)
//!                   der(p) = r, der(r) = w^2 (p_set - p) - 2 zeta w r, w = 2 pi f_valve  (valveOrder = 2)
//!                   hysteresis band h > 0: u replaced by a play state, der(u_h) = dz(u - u_h, h/2)/tau_hyst,
//!                   rescaled u_eff = (u_h - h/2) 10 V/(10 V - h) so both branches meet at 0 and 10 V
//! air motor:        x_A = w_m/(w_free f_n(p_A)), x_B = -w_m/(w_free f_n(p_B))  (speed along each port's direction)
//!                   T_m = T_stall [f_T(p_A) (1 - sat(x_A)) - f_T(p_B) (1 - sat(x_B))],
//!                   sat(x) = clamp(x, -1, 2), rounded over +-0.05 ([`line_speed`])
//!                   Q_i = f_Q(p_i) (Q_stall + (Q_free - Q_stall) clamp(x_i, 0, 1))   [free air]
//!                   P_pn = p_atm sum_i Q_i ln(1 + p_i/p_atm)   (isothermal power of the consumed air)
//! harmonic drive:   w_g = s w_m/N (s = -1 with reverseDirection), der(phi) = w_g - w_out + k_corr (s theta_m/N - theta_out - phi)
//!                   tau = K(phi) + c der(phi)  (three-segment stiffness, kinks smoothed)
//!                   T_load = s tau/N (g/eta_forward + (1 - g) eta_back), g = 1 when tau w_g >= 0 (forward)
//! rotor:            der(theta_m) = w_m, J der(w_m) = T_m - b w_m - T_load
//! ```
//! Pressures are gauge. The analytic Jacobian is the forward-mode derivative of the same
//! equations ([`Dual`]), exact to round-off.

#![warn(missing_docs)]

use std::ops::{Add, Div, Mul, Neg, Sub};

use exosim::model::{real_outputs, Jacobian, Model, ModelInfo};
use exosim::ModelInterface;
use serde::{Deserialize, Serialize};

/// Full-scale valve voltage \[V\]: 10 V gives `p_max` (physics.md 2.2, Festo VPPM 0-10 V type).
pub const U_FS: f64 = 10.0;

/// Pressure correction factors of a vane air motor relative to 6.3 bar, by inlet gauge pressure:
/// columns pressure \[bar\], output (power), speed, torque, air consumption.
///
/// Source: physics.md 2.1, Atlas Copco air-motor guide, "methods of modifying" page \[V\]:
/// 7 bar 1.13/1.01/1.09/1.11, 6 bar 0.94/0.99/0.95/0.96, 5 bar 0.71/0.93/0.79/0.77, 4 bar
/// 0.51/0.85/0.63/0.61, 3 bar 0.33/0.73/0.48/0.44. Added here: the reference point 6.3 bar (all
/// factors 1 by definition) and a 0 bar row that is not catalogue data: no pressure gives no
/// torque, power, flow and no free speed (a motor whose stall torque vanishes cannot run free, as
/// with any friction). Between 0 and 3 bar torque, speed and air factors are thus proportional to
/// the gauge pressure, so the shaft power (torque x speed) falls like p^2 and so does the
/// isothermal power of the air (flow x p): P_pn >= T w holds down to 0 bar, with a margin of at
/// least 2.4 at the defaults (tests/pneumatic_motor.rs). The line's slope T_stall f_T/(omega_free
/// f_n) keeps its 3 bar value (0.48/0.73 of the reference slope) down to 0 bar. Between rows the
/// factors are interpolated linearly; above 7 bar the 6.3-7 bar segment is extended, below 0 bar
/// the 0 bar row holds.
pub const CATALOGUE_FACTORS: [[f64; 5]; 7] = [
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0, 0.33, 0.73, 0.48, 0.44],
    [4.0, 0.51, 0.85, 0.63, 0.61],
    [5.0, 0.71, 0.93, 0.79, 0.77],
    [6.0, 0.94, 0.99, 0.95, 0.96],
    [6.3, 1.0, 1.0, 1.0, 1.0],
    [7.0, 1.13, 1.01, 1.09, 1.11],
];

/// Column of [`CATALOGUE_FACTORS`] with the speed factor.
pub const SPEED: usize = 2;
/// Column of [`CATALOGUE_FACTORS`] with the torque factor.
pub const TORQUE: usize = 3;
/// Column of [`CATALOGUE_FACTORS`] with the air-consumption factor.
pub const AIR: usize = 4;

/// The catalogue factor of column `col` at gauge pressure `p_bar` \[bar\], interpolated, and its
/// slope [1/bar].
pub fn catalogue_factor(col: usize, p_bar: f64) -> (f64, f64) {
    catalogue_row(p_bar)[col]
}

/// Every column of [`CATALOGUE_FACTORS`] at gauge pressure `p_bar` \[bar\] as
/// [`catalogue_factor`] gives it, the table's segment found once for all of them (beyond the
/// last row the last segment extended, at or below 0 bar the first row).
pub fn catalogue_row(p_bar: f64) -> [(f64, f64); 5] {
    let t = &CATALOGUE_FACTORS;
    if p_bar <= 0.0 {
        return t[0].map(|y| (y, 0.0));
    }
    let last = t.len() - 1;
    let i = (1..=last).find(|&i| p_bar <= t[i][0]).unwrap_or(last);
    let (x0, x1) = (t[i - 1][0], t[i][0]);
    std::array::from_fn(|col| {
        let (y0, y1) = (t[i - 1][col], t[i][col]);
        let k = (y1 - y0) / (x1 - x0);
        (y0 + k * (p_bar - x0), k)
    })
}

/// C1 ramp: 0 below `-d`, `x` above `d`, a parabola in between (`d = 0`: `max(x, 0)`); value and
/// slope.
fn soft_ramp(x: f64, d: f64) -> (f64, f64) {
    if x <= -d {
        (0.0, 0.0)
    } else if x >= d {
        (x, 1.0)
    } else {
        ((x + d) * (x + d) / (4.0 * d), (x + d) / (2.0 * d))
    }
}

/// Harmonic-drive torque [N m] at twist `phi` \[rad\] and its slope [N m/rad]: the catalogue
/// three-segment characteristic (physics.md 2.3, Harmonic Drive CSD-2A engineering data): slope
/// `k1` up to `t1`, `k2` up to `t2`, `k3` above, odd in `phi`. Each kink is rounded by a parabola
/// over `+-smoothing * min(phi1, phi2 - phi1)` of twist around it (`phi1 = t1/k1`, `phi2 = phi1 +
/// (t2 - t1)/k2`), so the slope is continuous; outside those bands the value is the catalogue one.
pub fn twist_torque(phi: f64, t: [f64; 5], smoothing: f64) -> (f64, f64) {
    let [t1, t2, k1, k2, k3] = t;
    let phi1 = t1 / k1;
    let phi2 = phi1 + (t2 - t1) / k2;
    let d = smoothing * phi1.min(phi2 - phi1);
    let a = phi.abs();
    let (r1, dr1) = soft_ramp(a - phi1, d);
    let (r2, dr2) = soft_ramp(a - phi2, d);
    let torque = k1 * a + (k2 - k1) * r1 + (k3 - k2) * r2;
    (
        phi.signum() * torque,
        k1 + (k2 - k1) * dr1 + (k3 - k2) * dr2,
    )
}

/// Number of Jacobian columns: 10 states and 4 inputs.
pub const NC: usize = 14;

/// The arithmetic the equations are written in: `f64` to evaluate, [`Dual`] to differentiate.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// The value.
    fn val(self) -> f64;
    /// `f(self)` from `f` and `f'` at `self.val()` (chain rule).
    fn chain(self, f: f64, df: f64) -> Self;
}

impl Scalar for f64 {
    fn cst(x: f64) -> Self {
        x
    }
    fn val(self) -> f64 {
        self
    }
    fn chain(self, f: f64, _df: f64) -> Self {
        f
    }
}

/// A value with its gradient over the [`NC`] Jacobian columns (forward-mode differentiation).
#[derive(Clone, Copy, Debug)]
pub struct Dual {
    /// Value.
    pub v: f64,
    /// Partial derivatives.
    pub g: [f64; NC],
}

impl Dual {
    /// The independent variable of column `i`.
    pub fn var(v: f64, i: usize) -> Self {
        let mut g = [0.0; NC];
        g[i] = 1.0;
        Self { v, g }
    }
    fn map(self, v: f64, f: impl Fn(f64) -> f64) -> Self {
        Self {
            v,
            g: self.g.map(f),
        }
    }
}

impl Add for Dual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            v: self.v + o.v,
            g: std::array::from_fn(|i| self.g[i] + o.g[i]),
        }
    }
}
impl Sub for Dual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self {
            v: self.v - o.v,
            g: std::array::from_fn(|i| self.g[i] - o.g[i]),
        }
    }
}
impl Mul for Dual {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // the product rule
    fn mul(self, o: Self) -> Self {
        Self {
            v: self.v * o.v,
            g: std::array::from_fn(|i| self.g[i] * o.v + o.g[i] * self.v),
        }
    }
}
impl Div for Dual {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // the quotient rule
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.v;
        // The value as the plain evaluation divides (not times `inv`): a dual evaluation's
        // values are then the plain one's, bit for bit.
        let v = self.v / o.v;
        Self {
            v,
            g: std::array::from_fn(|i| (self.g[i] - v * o.g[i]) * inv),
        }
    }
}
impl Neg for Dual {
    type Output = Self;
    fn neg(self) -> Self {
        self.map(-self.v, |g| -g)
    }
}
impl Add<f64> for Dual {
    type Output = Self;
    fn add(self, o: f64) -> Self {
        Self {
            v: self.v + o,
            g: self.g,
        }
    }
}
impl Sub<f64> for Dual {
    type Output = Self;
    fn sub(self, o: f64) -> Self {
        Self {
            v: self.v - o,
            g: self.g,
        }
    }
}
impl Mul<f64> for Dual {
    type Output = Self;
    fn mul(self, o: f64) -> Self {
        self.map(self.v * o, |g| g * o)
    }
}
impl Div<f64> for Dual {
    type Output = Self;
    fn div(self, o: f64) -> Self {
        self.map(self.v / o, |g| g / o)
    }
}
impl Scalar for Dual {
    fn cst(x: f64) -> Self {
        Self { v: x, g: [0.0; NC] }
    }
    fn val(self) -> f64 {
        self.v
    }
    fn chain(self, f: f64, df: f64) -> Self {
        self.map(f, |g| g * df)
    }
}

fn max0<S: Scalar>(x: S) -> S {
    if x.val() > 0.0 {
        x
    } else {
        S::cst(0.0)
    }
}

fn at_least<S: Scalar>(x: S, lo: f64) -> S {
    if x.val() > lo {
        x
    } else {
        S::cst(lo)
    }
}

fn clamp01<S: Scalar>(x: S) -> S {
    if x.val() <= 0.0 {
        S::cst(0.0)
    } else if x.val() >= 1.0 {
        S::cst(1.0)
    } else {
        x
    }
}

/// Lower end of the speed range `x = w/w_f(p)` over which a port's torque follows its line:
/// driven backward faster than its free speed, the port's torque saturates at `(1 - X_BACK) = 2`
/// stall torques.
pub const X_BACK: f64 = -1.0;
/// Upper end of that range: driven forward beyond twice its free speed, the port brakes with at
/// most `(X_OVERRUN - 1) = 1` stall torque.
pub const X_OVERRUN: f64 = 2.0;
/// Half-width (in `x`) of the parabolic rounding at `X_BACK` and `X_OVERRUN` (C1, so the
/// Jacobian stays continuous); the line is exact on `[X_BACK + X_ROUND, X_OVERRUN - X_ROUND]`.
pub const X_ROUND: f64 = 0.05;
/// Floor of the speed factor in `x = w/(omega_free f_n)`: at 0 bar the catalogue speed factor is 0
/// (and so is the torque factor, so the port gives no torque there at any speed).
pub const FN_MIN: f64 = 1e-9;

/// The speed ratio `x` as the torque line uses it: `x` on `[X_BACK, X_OVERRUN]`, held at the ends
/// beyond, each end rounded by a parabola over `+-X_ROUND`. A port's torque is
/// `T_stall f_T(p) (1 - line_speed(x))`: the catalogue line from stall (`x = 0`) to free speed
/// (`x = 1`), extended with the same slope as a brake up to `x = 2` and as a rising resistance
/// down to `x = -1`, saturated beyond (see the README, PneumaticMotor).
pub fn line_speed<S: Scalar>(x: S) -> S {
    let (r1, d1) = soft_ramp(x.val() - X_BACK, X_ROUND);
    let (r2, d2) = soft_ramp(x.val() - X_OVERRUN, X_ROUND);
    x.chain(X_BACK + r1 - r2, d1 - d2)
}

/// The pneumatic motor model. Field docs give units; the `#[var]` declarations are the interface.
#[derive(ModelInterface, Clone, Debug, Serialize, Deserialize)]
pub struct PneumaticMotor {
    // ---- air motor ----
    /// Motor stall torque at `p_ref` [N m].
    #[var(
        name = "T_stall",
        causality = "parameter",
        unit = "N.m",
        start = 0.764,
        min = 0.0,
        description = "Motor stall torque at the reference pressure p_ref (default: 200 W at 5000 rpm, physics.md 2.1 illustrative set)"
    )]
    pub t_stall: f64,
    /// Motor free speed at `p_ref` [rad/s].
    #[var(
        name = "omega_free",
        causality = "parameter",
        unit = "rad/s",
        display_unit = "rpm",
        start = 1047.1975511965977,
        min = 1e-3,
        description = "Motor free (no-load) speed at the reference pressure p_ref (default 10000 rpm)"
    )]
    pub omega_free: f64,
    /// Reference pressure of `T_stall`, `omega_free`, `Q_stall`, `Q_free` [Pa, gauge].
    #[var(
        name = "p_ref",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 6.3e5,
        min = 1e3,
        description = "Gauge pressure at which T_stall, omega_free, Q_stall and Q_free are given (catalogue: 6.3 bar)"
    )]
    pub p_ref: f64,
    /// Pressure correction: 1 = catalogue table, 2 = gauge-pressure ratio.
    #[var(
        name = "correction",
        causality = "parameter",
        enumeration = "PressureCorrection",
        items = "Catalogue GaugeRatio",
        start = 1,
        description = "Pressure correction factors: 1 = Atlas Copco table (interpolated; torque, speed and air proportional to p below 3 bar), 2 = torque p/p_ref, speed 1, air (p_atm + p)/(p_atm + p_ref)"
    )]
    pub correction: i32,
    /// Free-air consumption at stall and `p_ref` [m^3/s].
    #[var(
        name = "Q_stall",
        causality = "parameter",
        unit = "m3/s",
        display_unit = "L/min",
        start = 1.5e-3,
        min = 0.0,
        description = "Air consumption (free air) at stall and p_ref (leakage; assumed 90 NL/min)"
    )]
    pub q_stall: f64,
    /// Free-air consumption at free speed and `p_ref` [m^3/s].
    #[var(
        name = "Q_free",
        causality = "parameter",
        unit = "m3/s",
        display_unit = "L/min",
        start = 4.5e-3,
        min = 0.0,
        description = "Air consumption (free air) at free speed and p_ref (assumed 270 NL/min, about 30 % isothermal efficiency at maximum power)"
    )]
    pub q_free: f64,
    /// Rotor inertia incl. wave generator [kg m^2].
    #[var(
        name = "J_rotor",
        causality = "parameter",
        unit = "kg.m2",
        start = 2e-5,
        min = 0.0,
        description = "Rotor inertia incl. the wave generator, motor side (assumed; must be > 0)"
    )]
    pub j_rotor: f64,
    /// Viscous loss on the rotor [N m s/rad].
    #[var(
        name = "b_rotor",
        causality = "parameter",
        unit = "N.m.s/rad",
        start = 0.0,
        min = 0.0,
        description = "Viscous loss on the rotor beyond the catalogue line (which is net of the motor's own friction)"
    )]
    pub b_rotor: f64,
    /// Atmospheric pressure [Pa, absolute].
    #[var(
        name = "p_atm",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 101325.0,
        min = 1e3,
        description = "Atmospheric pressure (absolute); all other pressures are gauge"
    )]
    pub p_atm: f64,
    // ---- valves ----
    /// Set pressure at 10 V [Pa, gauge].
    #[var(
        name = "p_max",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 6e5,
        min = 0.0,
        description = "Valve set pressure at 10 V (0-10 V gives 0-p_max, Festo VPPM 6-bar type)"
    )]
    pub p_max: f64,
    /// Zero-point suppression threshold \[V\].
    #[var(
        name = "u_zero",
        causality = "parameter",
        unit = "V",
        start = 0.1,
        min = 0.0,
        max = 10.0,
        description = "Zero-point suppression: below this voltage the valve exhausts (set pressure 0)"
    )]
    pub u_zero: f64,
    /// Hysteresis band \[V\].
    #[var(
        name = "hysteresis",
        causality = "parameter",
        unit = "V",
        start = 0.0,
        min = 0.0,
        max = 5.0,
        description = "Width of the valve's hysteresis band (play operator on the voltage, rescaled so both branches meet at 0 and 10 V); 0 = none"
    )]
    pub hysteresis: f64,
    /// Tracking time of the play operator \[s\].
    #[var(
        name = "tau_hyst",
        causality = "parameter",
        unit = "s",
        start = 1e-3,
        min = 1e-6,
        description = "Time constant with which the play state follows outside the hysteresis band"
    )]
    pub tau_hyst: f64,
    /// Pressure dynamics order (1 or 2).
    #[var(
        name = "valveOrder",
        causality = "parameter",
        start = 1,
        min = 1,
        max = 2,
        description = "Pressure dynamics: 1 = first order (tau_valve), 2 = second order (f_valve, zeta_valve)"
    )]
    pub valve_order: i32,
    /// First-order time constant \[s\].
    #[var(
        name = "tau_valve",
        causality = "parameter",
        unit = "s",
        start = 0.03,
        min = 1e-6,
        description = "Time constant of the first-order pressure response (no catalogue value: 10-100 ms by downstream volume)"
    )]
    pub tau_valve: f64,
    /// Second-order bandwidth \[Hz\].
    #[var(
        name = "f_valve",
        causality = "parameter",
        unit = "Hz",
        start = 5.0,
        min = 1e-3,
        description = "Natural frequency of the second-order pressure response"
    )]
    pub f_valve: f64,
    /// Second-order damping ratio.
    #[var(
        name = "zeta_valve",
        causality = "parameter",
        unit = "1",
        start = 1.0,
        min = 1e-3,
        description = "Damping ratio of the second-order pressure response"
    )]
    pub zeta_valve: f64,
    // ---- harmonic drive ----
    /// Gear ratio.
    #[var(
        name = "N",
        causality = "parameter",
        unit = "1",
        start = 100.0,
        min = 1.0,
        description = "Harmonic-drive ratio (wave generator to output), z_F/(z_C - z_F)"
    )]
    pub ratio: f64,
    /// Output turns against the motor, as the usual arrangement (circular spline fixed, wave
    /// generator in, flexspline out) does. Off by default so that with a port-A torque and
    /// positive speeds the output's signs are the motor's; a system sets it for its mounting (seed
    /// 004's units use it so that port A gives extension).
    #[var(
        name = "reverseDirection",
        causality = "parameter",
        start = false,
        description = "Output turns opposite to the motor (circular spline fixed, flexspline output)"
    )]
    pub reverse_direction: bool,
    /// Efficiency with power flowing from motor to output.
    #[var(
        name = "eta_forward",
        causality = "parameter",
        unit = "1",
        start = 0.8,
        min = 0.0,
        max = 1.0,
        description = "Gear efficiency for forward power flow (motor drives), in (0, 1]"
    )]
    pub eta_forward: f64,
    /// Efficiency with power flowing from output to motor.
    #[var(
        name = "eta_back",
        causality = "parameter",
        unit = "1",
        start = 0.7,
        min = 0.0,
        max = 1.0,
        description = "Gear efficiency when back-driven (load drives the motor), in (0, 1]"
    )]
    pub eta_back: f64,
    /// Width of the forward/back efficiency switch, as output-side gear speed [rad/s]. The mode
    /// follows the direction of the power flow: forward while the gear turns along the torque it
    /// passes, back-driven against it, blended over `omega_eps` of speed against the torque (stall
    /// counts as forward). Inside the band the gear damps the rotor with up to
    /// `|tau| (1/eta_forward - eta_back) 1.5/(omega_eps N^2)` (a regularised friction lock), and
    /// its loss may fall below 0 by at most `0.042 |tau| omega_eps` (any continuous blend that
    /// counts stall as forward is somewhere not passive). The blend depends on the speed alone,
    /// so the stiffness the rotor sees stays K e/N^2 (blended by the gear power, as before, it
    /// fell by up to half inside the band and pulled the flexspline mode into a torque loop).
    #[var(
        name = "omega_eps",
        causality = "parameter",
        unit = "rad/s",
        start = 0.05,
        min = 1e-9,
        description = "Output-side gear speed against the torque over which the efficiency switches smoothly from forward to back-driven (stall counts as forward)"
    )]
    pub omega_eps: f64,
    /// End of the first stiffness segment [N m].
    #[var(
        name = "T1",
        causality = "parameter",
        unit = "N.m",
        start = 29.0,
        min = 1e-6,
        description = "Torque at the end of the K1 segment (HFUC-32-100 catalogue)"
    )]
    pub t1: f64,
    /// End of the second stiffness segment [N m].
    #[var(
        name = "T2",
        causality = "parameter",
        unit = "N.m",
        start = 108.0,
        min = 1e-6,
        description = "Torque at the end of the K2 segment (> T1)"
    )]
    pub t2: f64,
    /// Stiffness below T1 [N m/rad].
    #[var(
        name = "K1",
        causality = "parameter",
        unit = "N.m/rad",
        start = 6.7e4,
        min = 1.0,
        description = "Torsional stiffness for |tau| < T1 (output side)"
    )]
    pub k1: f64,
    /// Stiffness between T1 and T2 [N m/rad].
    #[var(
        name = "K2",
        causality = "parameter",
        unit = "N.m/rad",
        start = 1.1e5,
        min = 1.0,
        description = "Torsional stiffness for T1 < |tau| < T2"
    )]
    pub k2: f64,
    /// Stiffness above T2 [N m/rad].
    #[var(
        name = "K3",
        causality = "parameter",
        unit = "N.m/rad",
        start = 1.2e5,
        min = 1.0,
        description = "Torsional stiffness for |tau| > T2"
    )]
    pub k3: f64,
    /// Kink rounding, fraction of the shorter segment.
    #[var(
        name = "kinkSmoothing",
        causality = "parameter",
        unit = "1",
        start = 0.05,
        min = 0.0,
        max = 0.5,
        description = "Half-width of the rounding at each stiffness kink, as a fraction of the shorter of the first two twist segments"
    )]
    pub kink_smoothing: f64,
    /// Torsional damping [N m s/rad].
    #[var(
        name = "c_twist",
        causality = "parameter",
        unit = "N.m.s/rad",
        start = 12.0,
        min = 0.0,
        description = "Torsional damping of the flexspline (assumed: damping ratio about 0.05 at the defaults)"
    )]
    pub c_twist: f64,
    /// Drift correction of the twist toward the angle inputs [1/s].
    #[var(
        name = "k_correction",
        causality = "parameter",
        unit = "1/s",
        start = 0.0,
        min = 0.0,
        description = "Rate pulling the twist toward s theta_m/N - theta_out (0 = off: twist from the speeds, as held inputs need)"
    )]
    pub k_correction: f64,
    /// Volume the vanes sweep per radian of the rotor [m^3/rad].
    #[var(
        name = "displacement",
        causality = "parameter",
        unit = "m3/rad",
        start = 1.2127e-6,
        min = 0.0,
        description = "Volume the vanes sweep per radian (default T_stall/p_ref of the default motor: an ideal motor's stall torque per pressure); used with hold"
    )]
    pub displacement: f64,
    /// Air volume trapped on each side of the vanes when the exhaust is blocked [m^3].
    #[var(
        name = "V_port",
        causality = "parameter",
        unit = "m3",
        display_unit = "cm3",
        start = 2e-5,
        min = 1e-9,
        description = "Air volume trapped per port (motor chamber and hose to the blocked valve) when hold is on (assumed 20 cm3)"
    )]
    pub v_port: f64,
    /// Bandwidth of the output-torque sensor \[Hz\].
    #[var(
        name = "f_sensor",
        causality = "parameter",
        unit = "Hz",
        start = 10.0,
        min = 1e-3,
        description = "Bandwidth of the torque feedback tau_FB (first-order sensor and filter; assumed: 10 Hz keeps a torque loop clear of the 92 Hz flexspline mode)"
    )]
    pub f_sensor: f64,
    // ---- start values ----
    /// Initial pressure of port A [Pa, gauge].
    #[var(
        name = "p_A_start",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 0.0,
        description = "Initial pressure at port A"
    )]
    pub p_a_start: f64,
    /// Initial pressure of port B [Pa, gauge].
    #[var(
        name = "p_B_start",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 0.0,
        description = "Initial pressure at port B"
    )]
    pub p_b_start: f64,
    /// Initial twist \[rad\].
    #[var(
        name = "phi_start",
        causality = "parameter",
        unit = "rad",
        display_unit = "deg",
        start = 0.0,
        description = "Initial flexspline twist; the rotor starts at s N (theta_out + phi_start)"
    )]
    pub phi_start: f64,
    // ---- inputs ----
    /// Valve A voltage \[V\].
    #[var(
        name = "u_A",
        causality = "input",
        unit = "V",
        start = 0.0,
        min = 0.0,
        max = 10.0,
        description = "Voltage of valve A (port A: drives the motor forward)"
    )]
    pub u_a: f64,
    /// Valve B voltage \[V\].
    #[var(
        name = "u_B",
        causality = "input",
        unit = "V",
        start = 0.0,
        min = 0.0,
        max = 10.0,
        description = "Voltage of valve B (port B: drives the motor backward; both ports equally pressurised: no torque at rest, only a damper when moved; with hold they lock)"
    )]
    pub u_b: f64,
    /// Exhaust blocked: the air in both ports is trapped (seed 004's hold).
    #[var(
        name = "hold",
        causality = "input",
        variability = "discrete",
        start = false,
        description = "Both ports shut off from their valves: the air is trapped and compressed or expanded isothermally by the vanes, so the motor holds against a load like an ideal, leak-free air spring (seed 004 holds the trunk by stopping the discharge); no air is consumed. A discrete input: Model Exchange hosts change it in event mode"
    )]
    pub hold: bool,
    /// Output-shaft angle \[rad\].
    #[var(
        name = "theta_out",
        causality = "input",
        unit = "rad",
        display_unit = "deg",
        start = 0.0,
        description = "Output-shaft angle from the body (sets the initial twist; used further only with k_correction)"
    )]
    pub theta_out: f64,
    /// Output-shaft speed [rad/s].
    #[var(
        name = "omega_out",
        causality = "input",
        unit = "rad/s",
        display_unit = "rpm",
        start = 0.0,
        description = "Output-shaft speed from the body (must be der(theta_out))"
    )]
    pub omega_out: f64,
    // ---- states (in this order) and outputs ----
    /// Pressure at port A [Pa, gauge] (state).
    #[var(
        name = "p_A",
        causality = "output",
        state,
        unit = "Pa",
        display_unit = "bar",
        nominal = 1e5,
        initial = "calculated",
        depends = "p_A",
        description = "Pressure at motor port A (valve A output, gauge)"
    )]
    pub p_a: f64,
    /// Pressure at port B [Pa, gauge] (state).
    #[var(
        name = "p_B",
        causality = "output",
        state,
        unit = "Pa",
        display_unit = "bar",
        nominal = 1e5,
        initial = "calculated",
        depends = "p_B",
        description = "Pressure at motor port B (valve B output, gauge)"
    )]
    pub p_b: f64,
    /// Rate of p_A [Pa/s] (state, second-order valve).
    #[var(
        name = "r_A",
        state,
        unit = "Pa/s",
        nominal = 1e6,
        initial = "calculated",
        description = "Rate of p_A (second-order valve)"
    )]
    pub r_a: f64,
    /// Rate of p_B [Pa/s] (state, second-order valve).
    #[var(
        name = "r_B",
        state,
        unit = "Pa/s",
        nominal = 1e6,
        initial = "calculated",
        description = "Rate of p_B (second-order valve)"
    )]
    pub r_b: f64,
    /// Play state of valve A \[V\].
    #[var(
        name = "uh_A",
        state,
        unit = "V",
        nominal = 1.0,
        initial = "calculated",
        description = "Voltage after the hysteresis play of valve A"
    )]
    pub uh_a: f64,
    /// Play state of valve B \[V\].
    #[var(
        name = "uh_B",
        state,
        unit = "V",
        nominal = 1.0,
        initial = "calculated",
        description = "Voltage after the hysteresis play of valve B"
    )]
    pub uh_b: f64,
    /// Rotor angle \[rad\] (state).
    #[var(
        name = "theta_m",
        state,
        unit = "rad",
        nominal = 100.0,
        initial = "calculated",
        description = "Rotor (wave generator) angle"
    )]
    pub theta_m: f64,
    /// Rotor speed [rad/s] (state).
    #[var(
        name = "omega_m",
        causality = "output",
        state,
        unit = "rad/s",
        display_unit = "rpm",
        nominal = 100.0,
        initial = "calculated",
        depends = "omega_m",
        description = "Motor (rotor) speed"
    )]
    pub omega_m: f64,
    /// Flexspline twist \[rad\] (state).
    #[var(
        name = "phi",
        causality = "output",
        state,
        unit = "rad",
        display_unit = "deg",
        nominal = 1e-3,
        initial = "calculated",
        depends = "phi",
        description = "Flexspline twist s theta_m/N - theta_out, output side"
    )]
    pub phi: f64,
    /// Torque-sensor signal [N m] (state).
    #[var(
        name = "tau_FB",
        causality = "output",
        state,
        unit = "N.m",
        nominal = 10.0,
        initial = "calculated",
        depends = "tau_FB",
        description = "Torque feedback: tau through the first-order torque sensor of bandwidth f_sensor (starts at tau)"
    )]
    pub tau_fb: f64,
    /// Output torque [N m].
    #[var(
        name = "tau",
        causality = "output",
        unit = "N.m",
        depends = "theta_m omega_m phi theta_out omega_out",
        description = "Torque on the output shaft, positive along theta_out: K(phi) + c der(phi)"
    )]
    pub tau: f64,
    /// Motor torque [N m].
    #[var(
        name = "tau_m",
        causality = "output",
        unit = "N.m",
        depends = "p_A p_B omega_m",
        description = "Air-motor torque on the rotor: torque-speed line of port A minus that of port B, each saturating beyond -1 and 2 free speeds"
    )]
    pub tau_m: f64,
    /// Free-air consumption [m^3/s].
    #[var(
        name = "Q_air",
        causality = "output",
        unit = "m3/s",
        display_unit = "L/min",
        depends = "p_A p_B omega_m hold",
        description = "Air consumption of both ports, free air (NL/min at atmospheric pressure): f_Q(p) Q_stall at stall up to f_Q(p) Q_free at and beyond free speed, per port"
    )]
    pub q_air: f64,
    /// Mechanical power to the body \[W\].
    #[var(
        name = "P_mech",
        causality = "output",
        unit = "W",
        depends = "theta_m omega_m phi theta_out omega_out",
        description = "Mechanical power delivered to the output shaft, tau omega_out"
    )]
    pub p_mech: f64,
    /// Pneumatic power in \[W\].
    #[var(
        name = "P_pn",
        causality = "output",
        unit = "W",
        depends = "p_A p_B omega_m hold",
        description = "Pneumatic power in: isothermal power of the consumed air, p_atm Q ln(1 + p/p_atm) per port"
    )]
    pub p_pn: f64,
}

/// Column (state and input) indices of the Jacobian, and the order of [`Eval::der`].
const P_A: usize = 0;
const P_B: usize = 1;
const R_A: usize = 2;
const R_B: usize = 3;
const H_A: usize = 4;
const H_B: usize = 5;
const TH: usize = 6;
const W: usize = 7;
const PHI: usize = 8;
const FB: usize = 9;
const U_A: usize = 10;
const U_B: usize = 11;
const TH_O: usize = 12;
const W_O: usize = 13;

/// Everything one evaluation computes.
#[derive(Clone, Copy, Debug)]
pub struct Eval<S> {
    /// Time derivatives of the states, in state order.
    pub der: [S; 10],
    /// Output torque [N m].
    pub tau: S,
    /// Motor torque [N m].
    pub tau_m: S,
    /// Free-air flow of both ports [m^3/s].
    pub q_air: S,
    /// Pneumatic power in \[W\].
    pub p_pn: S,
    /// Power to the output shaft \[W\].
    pub p_mech: S,
    /// Gear loss: motor-side minus output-side power of the ideal gear \[W\].
    pub p_gear_loss: S,
    /// Spring torque K(phi) alone [N m].
    pub tau_spring: S,
}

impl PneumaticMotor {
    /// Direction of the output relative to the motor: +1, or -1 with `reverseDirection`.
    pub fn direction(&self) -> f64 {
        if self.reverse_direction {
            -1.0
        } else {
            1.0
        }
    }

    /// The stiffness parameters `[T1, T2, K1, K2, K3]`.
    pub fn stiffness(&self) -> [f64; 5] {
        [self.t1, self.t2, self.k1, self.k2, self.k3]
    }

    /// Correction factors (torque, speed, air) at gauge pressure `p` \[Pa\], relative to `p_ref`.
    /// Catalogue: the interpolated table ([`CATALOGUE_FACTORS`]). Gauge ratio: torque
    /// `p/p_ref`, speed 1 and air `(p_atm + p)/(p_atm + p_ref)`: the free air of a flow whose
    /// volume at the inlet does not change with pressure (the free speed does not) scales with
    /// the absolute pressure (physics.md 2.1: the catalogue consumption is about
    /// `p_abs/7.313 bar x f_n`). Negative gauge pressures count as 0.
    pub fn factors<S: Scalar>(&self, p: S) -> (S, S, S) {
        if self.correction == 2 {
            let r = max0(p) / self.p_ref;
            let a = (max0(p) + self.p_atm) / (self.p_atm + self.p_ref);
            return (r, S::cst(1.0), a);
        }
        let here = catalogue_row(p.val() / 1e5);
        let reference = catalogue_row(self.p_ref / 1e5);
        let f = |col: usize| {
            let ((y, dy), y_ref) = (here[col], reference[col].0);
            p.chain(y / y_ref, dy / (1e5 * y_ref))
        };
        (f(TORQUE), f(SPEED), f(AIR))
    }

    /// The smallest ratio of a port's pneumatic power (isothermal power of its consumed air) to
    /// its shaft power on the catalogue range of its line (speed 0 to free speed), over gauge
    /// pressures in `(0, max(p_max, p_ref)]` (2000 points and the table rows), with the pressure
    /// \[Pa\] and the speed [rad/s] where it occurs. With `P_pn = a (Q_stall + dQ x)` and
    /// `T w = b x (1 - x)` (`x = w/w_f(p)`), the ratio is smallest at
    /// `x* = Q_stall/(Q_stall + sqrt(Q_stall^2 + dQ Q_stall))` at every pressure, so the search is
    /// over the pressure only. A ratio below 1 would be a motor delivering more than the
    /// isothermal work of its air; [`Model::validate`] refuses it.
    pub fn isothermal_margin(&self) -> (f64, f64, f64) {
        let p_hi = self.p_max.max(self.p_ref);
        let (qs, dq) = (self.q_stall, self.q_free - self.q_stall);
        let x = if qs > 0.0 {
            qs / (qs + (qs * qs + dq * qs).sqrt())
        } else {
            0.0
        };
        // (Q_stall + dQ x)/(x (1 - x)); with Q_stall = 0 its infimum Q_free, as x -> 0.
        let c = if qs > 0.0 {
            (qs + dq * x) / (x * (1.0 - x))
        } else {
            self.q_free
        };
        let rows = CATALOGUE_FACTORS.iter().map(|r| r[0] * 1e5);
        let mut worst = (f64::INFINITY, 0.0, 0.0);
        for p in (1..=2000)
            .map(|k| p_hi * k as f64 / 2000.0)
            .chain(rows)
            .filter(|&p| p > 0.0 && p <= p_hi)
        {
            let (ft, fnn, fq) = self.factors(p);
            let a = self.p_atm * fq * (p / self.p_atm).ln_1p();
            let b = self.t_stall * self.omega_free * ft * fnn;
            if b > 0.0 && a * c / b < worst.0 {
                worst = (a * c / b, p, x * self.omega_free * fnn);
            }
        }
        worst
    }

    /// Pressure derivative, rate derivative and play-state derivative of one valve.
    fn valve<S: Scalar>(&self, p: S, r: S, h: S, u: S) -> (S, S, S) {
        // The play output spans [h/2, 10 V - h/2] when u spans [0, 10 V]: rescaled so that 0 V
        // still vents the port and 10 V still gives p_max.
        let u_eff = if self.hysteresis > 0.0 {
            (h - 0.5 * self.hysteresis) * (U_FS / (U_FS - self.hysteresis))
        } else {
            u
        };
        let uv = u_eff.val();
        let p_set = if uv < self.u_zero || uv <= 0.0 {
            S::cst(0.0)
        } else if uv >= U_FS {
            S::cst(self.p_max)
        } else {
            u_eff * (self.p_max / U_FS)
        };
        let e = u - h;
        let half = 0.5 * self.hysteresis;
        let dh = if e.val() > half {
            (e - half) / self.tau_hyst
        } else if e.val() < -half {
            (e + half) / self.tau_hyst
        } else {
            S::cst(0.0)
        };
        if self.valve_order == 2 {
            let w = 2.0 * std::f64::consts::PI * self.f_valve;
            (
                r,
                (p_set - p) * (w * w) - r * (2.0 * self.zeta_valve * w),
                dh,
            )
        } else {
            ((p_set - p) / self.tau_valve, S::cst(0.0), dh)
        }
    }

    /// The equations at `x` = states (state order) then inputs `u_A, u_B, theta_out, omega_out`.
    pub fn eval<S: Scalar>(&self, x: [S; NC]) -> Eval<S> {
        self.eval_parts(x, true)
    }

    /// [`Self::eval`]; with `outputs` false the pneumatic power `p_pn` (an output only, two
    /// logarithms) is not worked out (NaN; 0 with the ports shut, as always): the integrator's
    /// evaluations need the derivatives.
    fn eval_parts<S: Scalar>(&self, x: [S; NC], outputs: bool) -> Eval<S> {
        let one = S::cst(1.0);
        let (dp_a, dr_a, dh_a) = self.valve(x[P_A], x[R_A], x[H_A], x[U_A]);
        let (dp_b, dr_b, dh_b) = self.valve(x[P_B], x[R_B], x[H_B], x[U_B]);
        let w = x[W];
        // Air motor: port A drives forward, port B backward, each on its line in its own
        // direction, x = speed along that direction over the port's free speed.
        let dq = self.q_free - self.q_stall;
        let port = |p: S, w_dir: S| -> (S, S) {
            let (ft, fnn, fq) = self.factors(p);
            let x = w_dir / (at_least(fnn, FN_MIN) * self.omega_free);
            let t = ft * (one - line_speed(x)) * self.t_stall;
            let q = fq * (one * self.q_stall + clamp01(x) * dq);
            (t, q)
        };
        let (t_a, q_a) = port(x[P_A], w);
        let (t_b, q_b) = port(x[P_B], -w);
        let tau_m = t_a - t_b;
        let ln1p = |p: S| {
            let z = max0(p) / self.p_atm;
            let zv = z.val();
            z.chain(zv.ln_1p(), 1.0 / (1.0 + zv))
        };
        let p_pn = if outputs {
            (q_a * ln1p(x[P_A]) + q_b * ln1p(x[P_B])) * self.p_atm
        } else {
            S::cst(f64::NAN)
        };
        // Ports shut: no flow; each port's trapped air follows the vanes isothermally with the
        // volume change linearised, d(p + p_atm)/(p + p_atm) = -+ D dtheta/V_port (a modelling
        // choice: its integral is exponential in the angle; leakage past the vanes, which would
        // bleed the spring, is left out; the second-order valves' rates stay frozen): port A's
        // side grows with forward rotation, port B's shrinks.
        let (dp_a, dp_b, dr_a, dr_b, q_a, q_b, p_pn) = if self.hold {
            let k = self.displacement / self.v_port;
            let zero = S::cst(0.0);
            (
                -(x[P_A] + self.p_atm) * w * k,
                (x[P_B] + self.p_atm) * w * k,
                zero,
                zero,
                zero,
                zero,
                zero,
            )
        } else {
            (dp_a, dp_b, dr_a, dr_b, q_a, q_b, p_pn)
        };
        // Harmonic drive.
        let s_n = self.direction() / self.ratio;
        let w_g = w * s_n;
        let dphi = w_g - x[W_O] + (x[TH] * s_n - x[TH_O] - x[PHI]) * self.k_correction;
        let (k, dk) = twist_torque(x[PHI].val(), self.stiffness(), self.kink_smoothing);
        let tau_spring = x[PHI].chain(k, dk);
        let tau = tau_spring + dphi * self.c_twist;
        // Gear speed along the torque it passes: > 0 forward (the motor drives), < 0 back-driven.
        let along = w_g * if tau.val() >= 0.0 { 1.0 } else { -1.0 };
        let z = ((along.val() + self.omega_eps) / self.omega_eps).clamp(0.0, 1.0);
        let g = along.chain(
            z * z * (3.0 - 2.0 * z),
            6.0 * z * (1.0 - z) / self.omega_eps,
        );
        let e = g * (1.0 / self.eta_forward - self.eta_back) + self.eta_back;
        let t_load = tau * e * s_n;
        let dw = (tau_m - w * self.b_rotor - t_load) / self.j_rotor;
        let dfb = (tau - x[FB]) * (2.0 * std::f64::consts::PI * self.f_sensor);
        Eval {
            der: [dp_a, dp_b, dr_a, dr_b, dh_a, dh_b, w, dw, dphi, dfb],
            tau,
            tau_m,
            q_air: q_a + q_b,
            p_pn,
            p_mech: tau * x[W_O],
            p_gear_loss: t_load * w - tau * w_g,
            tau_spring,
        }
    }

    /// States and inputs in Jacobian column order.
    pub fn point(&self) -> [f64; NC] {
        [
            self.p_a,
            self.p_b,
            self.r_a,
            self.r_b,
            self.uh_a,
            self.uh_b,
            self.theta_m,
            self.omega_m,
            self.phi,
            self.tau_fb,
            self.u_a,
            self.u_b,
            self.theta_out,
            self.omega_out,
        ]
    }

    /// The equations at the current states and inputs.
    pub fn evaluate(&self) -> Eval<f64> {
        self.eval(self.point())
    }
}

impl Model for PneumaticMotor {
    const INFO: ModelInfo = ModelInfo {
        name: "PneumaticMotor",
        description: "Actuation unit of seed 004: two proportional pressure valves (0-10 V -> 0-6 bar, first- or \
                      second-order pressure response, zero-point suppression, optional hysteresis) feeding a \
                      reversible vane air motor (linear torque-speed line scaled by catalogue pressure correction \
                      factors, air consumption, rotor inertia), driving the output shaft through a harmonic drive \
                      (ratio, forward/back-driven efficiency, three-segment stiffness with damping). Force-element \
                      causality: inputs valve voltages and output-shaft angle and speed; output shaft torque.",
        equations: &[
            "p_set = p_max clamp(u/10 V, 0, 1), 0 below u_zero; with hysteresis > 0, u is replaced by the play state u_h",
            "der(u_h) = dz(u - u_h, hysteresis/2)/tau_hyst (dead zone)",
            "valveOrder 1: der(p) = (p_set - p)/tau_valve; 2: der(p) = r, der(r) = w^2 (p_set - p) - 2 zeta w r, w = 2 pi f_valve",
            "x_A = w_m/(omega_free f_n(p_A)), x_B = -w_m/(omega_free f_n(p_B)): speed along each port's driving direction over its free speed",
            "T_m = T_stall [f_T(p_A) (1 - sat(x_A)) - f_T(p_B) (1 - sat(x_B))], sat(x) = clamp(x, -1, 2) rounded over +-0.05",
            "f_T, f_n, f_Q: Atlas Copco factors vs 6.3 bar (interpolated, renormalised to p_ref; 0 at 0 bar), or f_T = p/p_ref, f_n = 1, f_Q = (p_atm + p)/(p_atm + p_ref)",
            "Q_air = sum_i f_Q(p_i) (Q_stall + (Q_free - Q_stall) clamp(x_i, 0, 1)) (free air)",
            "P_pn = p_atm sum_i Q_i ln(1 + p_i/p_atm)",
            "w_g = s w_m/N; der(phi) = w_g - omega_out + k_correction (s theta_m/N - theta_out - phi)",
            "tau = K(phi) + c_twist der(phi); K: slopes K1, K2, K3 with breakpoints T1, T2, kinks rounded",
            "T_load = s tau/N (g/eta_forward + (1 - g) eta_back), g = smoothstep over sign(tau) w_g in [-omega_eps, 0]",
            "der(theta_m) = w_m; J_rotor der(w_m) = T_m - b_rotor w_m - T_load; P_mech = tau omega_out",
            "der(tau_FB) = 2 pi f_sensor (tau - tau_FB), tau_FB = tau at the start",
            "hold: der(p_A) = -(p_A + p_atm) D w_m/V_port, der(p_B) = +(p_B + p_atm) D w_m/V_port, no air flow",
        ],
        default_experiment: (0.0, 1.0, 1e-3),
    };

    // The default RODAS4: within the tolerance of a tight reference at 1e-6 and 1e-9
    // (`tests/global_error.rs` over its motion's whole period, worst 0.26 x, 0.48 x with
    // second-order valves and hysteresis), where diffsol's ESDIRK34 ended 4-6 x off at 1e-9 over
    // a quarter period; 4.37 internal steps per 1 ms step of the bench's motion against
    // ESDIRK34's 18.0 (`cargo bench --bench cs_step`).

    fn validate(&self) -> Result<(), String> {
        if self.j_rotor <= 0.0 {
            return Err(format!(
                "J_rotor = {} kg.m2 must be positive (> 0)",
                self.j_rotor
            ));
        }
        for (name, eta) in [
            ("eta_forward", self.eta_forward),
            ("eta_back", self.eta_back),
        ] {
            if !(eta > 0.0 && eta <= 1.0) {
                return Err(format!("{name} = {eta} must be in (0, 1]"));
            }
        }
        if self.t1 >= self.t2 {
            return Err(format!(
                "T1 = {} N.m must be smaller than T2 = {} N.m",
                self.t1, self.t2
            ));
        }
        if self.q_stall > self.q_free {
            return Err(format!(
                "Q_stall = {} m3/s must not exceed Q_free = {} m3/s",
                self.q_stall, self.q_free
            ));
        }
        let (ratio, p, w) = self.isothermal_margin();
        if ratio < 1.0 {
            return Err(format!(
                "T_stall = {} N.m and omega_free = {} rad/s with Q_stall = {} m3/s and Q_free = {} m3/s: \
                 at {:.4} bar and {:.4} rad/s the shaft power would be {:.4} times the isothermal power of \
                 the consumed air (it must not exceed 1: raise Q_stall or Q_free, or lower T_stall or omega_free)",
                self.t_stall,
                self.omega_free,
                self.q_stall,
                self.q_free,
                p / 1e5,
                w,
                1.0 / ratio
            ));
        }
        Ok(())
    }

    fn initialize(&mut self, _time: f64) -> Result<(), String> {
        let n = self.direction() * self.ratio;
        self.p_a = self.p_a_start;
        self.p_b = self.p_b_start;
        self.r_a = 0.0;
        self.r_b = 0.0;
        self.uh_a = self.u_a;
        self.uh_b = self.u_b;
        self.phi = self.phi_start;
        self.theta_m = n * (self.theta_out + self.phi_start);
        self.omega_m = n * self.omega_out;
        self.tau_fb = 0.0;
        self.tau_fb = self.evaluate().tau;
        Ok(())
    }

    fn derivatives(&self, _time: f64, dx: &mut [f64]) {
        dx.copy_from_slice(&self.eval_parts(self.point(), false).der);
    }

    fn calculate(&mut self, _time: f64) {
        let e = self.evaluate();
        self.tau = e.tau;
        self.tau_m = e.tau_m;
        self.q_air = e.q_air;
        self.p_pn = e.p_pn;
        self.p_mech = e.p_mech;
    }

    fn state_jacobian(&self, _time: f64, jac: &mut Jacobian) -> bool {
        // The state rows of `jacobian` (all the integrator reads), with nothing allocated.
        let (_, e) = self.eval_with_gradients(false);
        write_state_rows(&e, jac);
        true
    }

    fn derivatives_and_state_jacobian(
        &self,
        _time: f64,
        dx: &mut [f64],
        jac: &mut Jacobian,
    ) -> bool {
        // One dual evaluation gives both: its values are the plain evaluation's, bit for bit
        // (tests/state_jacobian.rs), so the integrator's step start needs no second evaluation.
        let (_, e) = self.eval_with_gradients(false);
        dx.copy_from_slice(&e.der.map(|d| d.v));
        write_state_rows(&e, jac);
        true
    }

    fn jacobian(&self, _time: f64, jac: &mut Jacobian) -> bool {
        let (p, e) = self.eval_with_gradients(true);
        let unit = |i: usize| Dual::var(p[i], i).g;
        let mut outputs: Vec<[f64; NC]> = Vec::new();
        for vr in real_outputs::<Self>() {
            outputs.push(match vr {
                Self::VR_P_A => unit(P_A),
                Self::VR_P_B => unit(P_B),
                Self::VR_OMEGA_M => unit(W),
                Self::VR_PHI => unit(PHI),
                Self::VR_TAU_FB => unit(FB),
                Self::VR_TAU => e.tau.g,
                Self::VR_TAU_M => e.tau_m.g,
                Self::VR_Q_AIR => e.q_air.g,
                Self::VR_P_MECH => e.p_mech.g,
                Self::VR_P_PN => e.p_pn.g,
                _ => return false,
            });
        }
        write_state_rows(&e, jac);
        jac.set_rows(e.der.len(), &outputs);
        true
    }
}

impl PneumaticMotor {
    /// The evaluation on dual numbers at the current point: every result with its gradient over
    /// the states and Real inputs (the outputs too when `outputs`, see [`Self::eval_parts`]);
    /// and the point.
    fn eval_with_gradients(&self, outputs: bool) -> ([f64; NC], Eval<Dual>) {
        let p = self.point();
        let x = std::array::from_fn(|i| Dual::var(p[i], i));
        (p, self.eval_parts(x, outputs))
    }
}

/// Writes the state-derivative rows of the Jacobian from a dual evaluation.
fn write_state_rows(e: &Eval<Dual>, jac: &mut Jacobian) {
    for (r, d) in e.der.iter().enumerate() {
        jac.set_row(r, &d.g);
    }
}

#[cfg(feature = "fmu")]
exosim::export_fmi2!(PneumaticMotor);
