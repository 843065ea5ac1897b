//! HydraulicCylinder: a double-acting cylinder with compressible oil, driven by a critically
//! lapped 4/3 proportional valve; a force element (inputs rod position and velocity, output rod
//! force). Equations from physics.md section 1 (Merritt chamber dynamics in mass-conservation
//! form, Simscape isothermal-liquid bulk modulus with entrained air, regularised orifice law,
//! Simscape translational friction, ElastoGap-style push-only end stops):
//!
//! ```text
//! A_A = pi/4 D^2,  A_B = pi/4 (D^2 - d^2),  V_A = V_A0 + A_A x_c,  V_B = V_B0 + A_B (S - x_c),  x_c = clamp(x, 0, S)
//! dp_A/dt = beta(p_A)/V_A (Q_A - A_A v - C_Li (p_A - p_B) - C_Le p_A)
//! dp_B/dt = beta(p_B)/V_B (-Q_B + A_B v + C_Li (p_A - p_B) - C_Le p_B)
//! x_v >= 0: Q_A = K x_v q(p_S - p_A),  Q_B = K x_v q(p_B - p_T);   x_v < 0: Q_A = K x_v q(p_A - p_T),  Q_B = K x_v q(p_S - p_B)
//! q(dp) = dp / (dp^2 + p_cr^2)^(1/4)            (sqrt law with finite slope at dp = 0)
//! F = p_A A_A - p_B A_B - F_f(v) + F_stop(x, v)
//! ```
//! Pressures are gauge (relative to `p_atm`); the bulk modulus uses absolute pressure. The
//! piston term `A v` is dropped only while the rod presses beyond a stroke end, and the
//! second-order spool stops at its stroke `|x_v| = 1`.

#![warn(missing_docs)]

use exosim::model::{
    relative_error_magnitude, Causality, Jacobian, Model, ModelInfo, ModelInterface as _,
    VariableType,
};
use exosim::ModelInterface;
use serde::{Deserialize, Serialize};

/// How much faster than the spool's own rate w a stroke stop absorbs the spool velocity
/// (second-order valve): 50 makes the stop nearly inelastic while its eigenvalue, -50 w, stays
/// well within the stiff integrator's reach.
pub const SPOOL_STOP_ABSORPTION: f64 = 50.0;

/// Width of the smooth cavitation clamp above the vapour pressure \[Pa\].
pub const CAVITATION_BAND: f64 = 5e3;

/// Effective bulk modulus \[Pa\] of oil with entrained air at absolute pressure `p_abs` \[Pa\], and
/// its derivative d(beta)/dp \[1\]: the isothermal-liquid "constant entrained air" mixture
/// (physics.md 1.4 c). `alpha0` is the air volume fraction at `p0`, `n` the polytropic index.
pub fn bulk_modulus(p_abs: f64, beta_l: f64, alpha0: f64, n: f64, p0: f64) -> (f64, f64) {
    AirMixture::new(beta_l, alpha0, n, p0).bulk_modulus(p_abs)
}

/// The entrained-air mixture of [`bulk_modulus`] with its parameter-only factors worked out
/// once, so that repeated evaluations (two chambers, many stages) share them.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct AirMixture {
    beta_l: f64,
    inv_beta_l: f64,
    /// Air-to-liquid volume ratio at `p0`, alpha0 / (1 - alpha0); 0 without air.
    r: f64,
    /// beta_L / n.
    c: f64,
    inv_n: f64,
    p0: f64,
}

impl AirMixture {
    /// Liquid bulk modulus `beta_l` \[Pa\], air fraction `alpha0` \[1\] at absolute pressure `p0`
    /// \[Pa\], polytropic index `n` \[1\].
    pub fn new(beta_l: f64, alpha0: f64, n: f64, p0: f64) -> Self {
        Self {
            beta_l,
            inv_beta_l: 1.0 / beta_l,
            r: if alpha0 > 0.0 {
                alpha0 / (1.0 - alpha0)
            } else {
                0.0
            },
            c: beta_l / n,
            inv_n: 1.0 / n,
            p0,
        }
    }

    /// beta = beta_L (e + r g) / (e + r (beta_L / n) g / p), e = exp(-(p - p0) / beta_L),
    /// g = (p0 / p)^(1/n), at absolute pressure `p_abs` \[Pa\]; and d(beta)/dp.
    #[inline]
    pub fn bulk_modulus(&self, p_abs: f64) -> (f64, f64) {
        if self.r == 0.0 {
            return (self.beta_l, 0.0);
        }
        let inv_p = 1.0 / p_abs;
        let e = exp_small(-(p_abs - self.p0) * self.inv_beta_l);
        let g = if self.inv_n == 1.0 {
            self.p0 * inv_p
        } else {
            (self.p0 * inv_p).powf(self.inv_n)
        };
        let rg = self.r * g;
        let rcg_p = self.c * rg * inv_p;
        let num = e + rg;
        let den = e + rcg_p;
        let inv_den = 1.0 / den;
        let e_l = e * self.inv_beta_l;
        let d_num = -e_l - rg * self.inv_n * inv_p;
        let d_den = -e_l - rcg_p * (self.inv_n + 1.0) * inv_p;
        (
            self.beta_l * num * inv_den,
            self.beta_l * (d_num * den - num * d_den) * inv_den * inv_den,
        )
    }
}

/// `exp(x)`, by its Taylor series to `x^10` (Horner) for `|x| <= 1/16`, where the truncation is
/// below 1e-19 and the result within two ulps of libm's, at about a fifth of its cost; libm
/// beyond. The liquid's compression factor `exp(-(p - p0)/beta_L)` lives there (|x| < 0.05 up
/// to 800 bar at the default beta_L of 1.6 GPa) and is evaluated twice per derivative call.
#[inline]
pub fn exp_small(x: f64) -> f64 {
    if x.abs() > 0.0625 {
        return x.exp();
    }
    // 1/k! for k = 10 down to 1.
    const INVERSE_FACTORIALS: [f64; 10] = [
        1.0 / 3_628_800.0,
        1.0 / 362_880.0,
        1.0 / 40_320.0,
        1.0 / 5_040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
        1.0,
    ];
    let mut sum = INVERSE_FACTORIALS[0];
    for c in &INVERSE_FACTORIALS[1..] {
        sum = sum * x + c;
    }
    sum * x + 1.0
}

/// The regularised square root `dp / (dp^2 + p_cr^2)^(1/4)` [sqrt(Pa)] and its slope: equal to
/// `sign(dp) sqrt(|dp|)` for `|dp| >> p_cr`, linear near 0 with slope `1/sqrt(p_cr)`.
#[inline]
pub fn regularized_root(dp: f64, p_cr: f64) -> (f64, f64) {
    let s = dp * dp + p_cr * p_cr;
    let quarter = s.sqrt().sqrt();
    (dp / quarter, (0.5 * dp * dp + p_cr * p_cr) / (s * quarter))
}

/// Turbulent orifice flow [m^3/s] through area `area` [m^2] with discharge coefficient `cd` at
/// pressure drop `dp` \[Pa\], regularised below `p_cr` \[Pa\].
pub fn orifice_flow(cd: f64, area: f64, rho: f64, dp: f64, p_cr: f64) -> f64 {
    cd * area * (2.0 / rho).sqrt() * regularized_root(dp, p_cr).0
}

/// Seal friction \[N\] opposing velocity `v` [m/s], and dF/dv: Stribeck + Coulomb + viscous in the
/// smooth form of Simscape's Translational Friction (physics.md 1.7).
pub fn friction(v: f64, f_brk: f64, f_c: f64, v_brk: f64, f_visc: f64) -> (f64, f64) {
    let v_st = v_brk * std::f64::consts::SQRT_2;
    let v_coul = v_brk / 10.0;
    let a = (2.0 * std::f64::consts::E).sqrt() * (f_brk - f_c);
    let z = v / v_st;
    let ez = (-z * z).exp();
    let th = (v / v_coul).tanh();
    let f = a * ez * z + f_c * th + f_visc * v;
    let df = a * ez * (1.0 - 2.0 * z * z) / v_st + f_c * (1.0 - th * th) / v_coul + f_visc;
    (f, df)
}

/// End-stop force \[N\] on the rod (positive = extending) and its derivatives with respect to x
/// and v: stiff damped contacts at x < 0 and x > stroke in the form of Modelica's ElastoGap
/// (physics.md 1.8), `f = f_c + clamp(f_d, -|f_c|, |f_c|)` with the spring part `f_c = -k x`
/// (or `-k (x - stroke)`) and the damping part `f_d = -d v`: the damping is limited by the spring
/// force, so the force is continuous at contact (0 at zero penetration) and never pulls.
pub fn end_stop(x: f64, v: f64, stroke: f64, k: f64, d: f64) -> (f64, f64, f64) {
    // At a stroke end exactly, moving into the stop counts as contact (force 0, derivatives
    // one-sided in the direction of motion, as for the chamber volumes).
    let (penetration, lower) = if x < 0.0 || (x == 0.0 && v < 0.0) {
        (x, true)
    } else if x > stroke || (x == stroke && v > 0.0) {
        (x - stroke, false)
    } else {
        return (0.0, 0.0, 0.0);
    };
    let f_c = -k * penetration;
    let f_d = -d * v;
    let limit = f_c.abs();
    if f_d > limit {
        // Damping limited to +|f_c|: 2 f_c at the lower stop, 0 (no pull) at the upper.
        (f_c + limit, if lower { -2.0 * k } else { 0.0 }, 0.0)
    } else if f_d < -limit {
        (f_c - limit, if lower { 0.0 } else { -2.0 * k }, 0.0)
    } else {
        (f_c + f_d, -k, -d)
    }
}

/// Smooth factor in [0, 1] that stops a falling pressure at the vapour pressure, and its slope.
#[inline]
fn cavitation_factor(p: f64, p_floor: f64) -> (f64, f64) {
    let s = (p - p_floor) / CAVITATION_BAND;
    if s <= 0.0 {
        (0.0, 0.0)
    } else if s >= 1.0 {
        (1.0, 0.0)
    } else {
        (
            s * s * (3.0 - 2.0 * s),
            6.0 * s * (1.0 - s) / CAVITATION_BAND,
        )
    }
}

/// The hydraulic cylinder model. Field docs give units; the `#[var]` declarations are the interface.
#[derive(ModelInterface, Clone, Debug, Serialize, Deserialize)]
pub struct HydraulicCylinder {
    // ---- geometry ----
    /// Bore \[m\].
    #[var(
        name = "D_bore",
        causality = "parameter",
        unit = "m",
        display_unit = "mm",
        start = 0.025,
        min = 1e-4,
        description = "Piston (bore) diameter"
    )]
    pub d_bore: f64,
    /// Rod diameter \[m\].
    #[var(
        name = "d_rod",
        causality = "parameter",
        unit = "m",
        display_unit = "mm",
        start = 0.012,
        min = 0.0,
        description = "Rod diameter (must be smaller than D_bore)"
    )]
    pub d_rod: f64,
    /// Stroke \[m\].
    #[var(
        name = "stroke",
        causality = "parameter",
        unit = "m",
        display_unit = "mm",
        start = 0.05,
        min = 1e-4,
        description = "Stroke; x = 0 fully retracted"
    )]
    pub stroke: f64,
    /// Dead volume of chamber A [m^3].
    #[var(
        name = "V_A0",
        causality = "parameter",
        unit = "m3",
        display_unit = "cm3",
        start = 2e-6,
        min = 1e-12,
        description = "Dead volume of chamber A (cap side) incl. line to the valve"
    )]
    pub v_a0: f64,
    /// Dead volume of chamber B [m^3].
    #[var(
        name = "V_B0",
        causality = "parameter",
        unit = "m3",
        display_unit = "cm3",
        start = 2e-6,
        min = 1e-12,
        description = "Dead volume of chamber B (rod side) incl. line to the valve"
    )]
    pub v_b0: f64,
    // ---- oil (HLP46) ----
    /// Pure-liquid bulk modulus \[Pa\].
    #[var(
        name = "beta_L",
        causality = "parameter",
        unit = "Pa",
        display_unit = "GPa",
        start = 1.6e9,
        min = 1e6,
        description = "Bulk modulus of the air-free oil"
    )]
    pub beta_l: f64,
    /// Entrained air volume fraction at p_atm.
    #[var(
        name = "airFraction",
        causality = "parameter",
        unit = "1",
        start = 0.005,
        min = 0.0,
        max = 0.5,
        description = "Volume fraction of entrained air at atmospheric pressure (0 allowed)"
    )]
    pub air_fraction: f64,
    /// Polytropic index of the air.
    #[var(
        name = "polytropicIndex",
        causality = "parameter",
        unit = "1",
        start = 1.0,
        min = 1.0,
        max = 1.4,
        description = "Polytropic index of the entrained air (1 isothermal, 1.4 adiabatic)"
    )]
    pub polytropic_index: f64,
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
    /// Vapour pressure [Pa, absolute].
    #[var(
        name = "p_vapour",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 2000.0,
        min = 1.0,
        description = "Vapour pressure of the oil (absolute): chamber pressures never fall below it"
    )]
    pub p_vapour: f64,
    /// Density [kg/m^3].
    #[var(
        name = "rho",
        causality = "parameter",
        unit = "kg/m3",
        start = 870.0,
        min = 100.0,
        description = "Oil density (HLP46)"
    )]
    pub rho: f64,
    /// Kinematic viscosity [m^2/s].
    #[var(
        name = "nu",
        causality = "parameter",
        unit = "m2/s",
        display_unit = "cSt",
        start = 46e-6,
        min = 1e-7,
        description = "Kinematic viscosity of the oil (ISO VG 46 at 40 C); sets p_cr with Re_cr"
    )]
    pub nu: f64,
    // ---- valve ----
    /// Valve sizing: 1 = rated flow, 2 = orifice coefficient and area gradient.
    #[var(
        name = "valveSizing",
        causality = "parameter",
        enumeration = "ValveSizing",
        items = "RatedFlow OrificeArea",
        start = 1,
        description = "Valve flow law: 1 = rated flow Q_N at dp_N per land, 2 = Cd, area gradient and spool stroke"
    )]
    pub valve_sizing: i32,
    /// Rated flow per land [m^3/s].
    #[var(
        name = "Q_N",
        causality = "parameter",
        unit = "m3/s",
        display_unit = "L/min",
        start = 1.6666666666666666e-4,
        min = 1e-9,
        description = "Rated flow of one land at full opening and pressure drop dp_N (valveSizing = 1)"
    )]
    pub q_n: f64,
    /// Rated pressure drop per land \[Pa\].
    #[var(
        name = "dp_N",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 3.5e6,
        min = 1.0,
        description = "Pressure drop per land at which Q_N is rated (valveSizing = 1)"
    )]
    pub dp_n: f64,
    /// Discharge coefficient.
    #[var(
        name = "Cd",
        causality = "parameter",
        unit = "1",
        start = 0.61,
        min = 0.01,
        max = 1.0,
        description = "Discharge coefficient of the valve orifices"
    )]
    pub cd: f64,
    /// Area gradient \[m\].
    #[var(
        name = "areaGradient",
        causality = "parameter",
        unit = "m",
        display_unit = "mm",
        start = 0.004,
        min = 1e-6,
        description = "Orifice area per spool displacement, w (valveSizing = 2)"
    )]
    pub area_gradient: f64,
    /// Spool stroke \[m\].
    #[var(
        name = "x_v_max",
        causality = "parameter",
        unit = "m",
        display_unit = "mm",
        start = 2.5e-4,
        min = 1e-7,
        description = "Spool displacement at full opening (valveSizing = 2)"
    )]
    pub x_v_max: f64,
    /// Critical Reynolds number of the laminar-turbulent transition.
    #[var(
        name = "Re_cr",
        causality = "parameter",
        unit = "1",
        start = 150.0,
        min = 1.0,
        description = "Critical Reynolds number: p_cr = rho/2 (Re_cr nu/(Cd D_H))^2 at full opening"
    )]
    pub re_cr: f64,
    /// Spool dynamics order (1 or 2).
    #[var(
        name = "valveOrder",
        causality = "parameter",
        start = 2,
        min = 1,
        max = 2,
        description = "Spool dynamics: 1 = first order (time constant 1/(2 pi f_valve)), 2 = second order"
    )]
    pub valve_order: i32,
    /// Valve bandwidth \[Hz\].
    #[var(
        name = "f_valve",
        causality = "parameter",
        unit = "Hz",
        start = 10.0,
        min = 1e-3,
        description = "Bandwidth of the spool dynamics"
    )]
    pub f_valve: f64,
    /// Valve damping ratio.
    #[var(
        name = "zeta_valve",
        causality = "parameter",
        unit = "1",
        start = 1.0,
        min = 1e-3,
        description = "Damping ratio of the second-order spool dynamics"
    )]
    pub zeta_valve: f64,
    /// Supply pressure [Pa, gauge].
    #[var(
        name = "p_supply",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 1e7,
        description = "Supply pressure (used unless useSupplyInput)"
    )]
    pub p_supply: f64,
    /// Tank pressure [Pa, gauge].
    #[var(
        name = "p_tank",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 0.0,
        description = "Tank (return) pressure"
    )]
    pub p_tank: f64,
    /// Whether the supply pressure comes from the input `p_S`.
    #[var(
        name = "useSupplyInput",
        causality = "parameter",
        start = false,
        description = "Take the supply pressure from the input p_S instead of p_supply"
    )]
    pub use_supply_input: bool,
    // ---- leakage, friction, stops ----
    /// Internal leakage conductance [m^3/(s Pa)].
    #[var(
        name = "C_Li",
        causality = "parameter",
        unit = "m3/(s.Pa)",
        start = 1e-13,
        min = 0.0,
        description = "Internal (A to B, across the piston) laminar leakage conductance"
    )]
    pub c_li: f64,
    /// External leakage conductance [m^3/(s Pa)].
    #[var(
        name = "C_Le",
        causality = "parameter",
        unit = "m3/(s.Pa)",
        start = 0.0,
        min = 0.0,
        description = "External (chamber to environment) laminar leakage conductance, each chamber"
    )]
    pub c_le: f64,
    /// Breakaway friction \[N\].
    #[var(
        name = "F_brk",
        causality = "parameter",
        unit = "N",
        start = 25.0,
        min = 0.0,
        description = "Breakaway friction force (>= F_C)"
    )]
    pub f_brk: f64,
    /// Coulomb friction \[N\].
    #[var(
        name = "F_C",
        causality = "parameter",
        unit = "N",
        start = 20.0,
        min = 0.0,
        description = "Coulomb friction force"
    )]
    pub f_c: f64,
    /// Breakaway velocity [m/s].
    #[var(
        name = "v_brk",
        causality = "parameter",
        unit = "m/s",
        start = 0.1,
        min = 1e-6,
        description = "Breakaway friction velocity (Stribeck v_St = sqrt(2) v_brk, Coulomb v_brk/10)"
    )]
    pub v_brk: f64,
    /// Viscous friction coefficient [N s/m].
    #[var(
        name = "f_visc",
        causality = "parameter",
        unit = "N.s/m",
        start = 100.0,
        min = 0.0,
        description = "Viscous friction coefficient"
    )]
    pub f_visc: f64,
    /// End-stop stiffness [N/m].
    #[var(
        name = "k_stop",
        causality = "parameter",
        unit = "N/m",
        start = 1e8,
        min = 0.0,
        description = "Stiffness of the end stops at x = 0 and x = stroke"
    )]
    pub k_stop: f64,
    /// End-stop damping [N s/m].
    #[var(
        name = "d_stop",
        causality = "parameter",
        unit = "N.s/m",
        start = 1e5,
        min = 0.0,
        description = "Damping of the end stops, limited by the spring force (continuous at contact, only pushes)"
    )]
    pub d_stop: f64,
    /// Initial pressure in A [Pa, gauge].
    #[var(
        name = "p_A_start",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 1e6,
        description = "Initial pressure in chamber A"
    )]
    pub p_a_start: f64,
    /// Initial pressure in B [Pa, gauge].
    #[var(
        name = "p_B_start",
        causality = "parameter",
        unit = "Pa",
        display_unit = "bar",
        start = 1e6,
        description = "Initial pressure in chamber B"
    )]
    pub p_b_start: f64,
    // ---- inputs ----
    /// Valve command in [-1, 1].
    #[var(name = "u", causality = "input", unit = "1", start = 0.0, min = -1.0, max = 1.0,
          description = "Valve command, normalised: +1 opens P to A and B to T fully")]
    pub u: f64,
    /// Rod position \[m\].
    #[var(
        name = "x",
        causality = "input",
        unit = "m",
        display_unit = "mm",
        start = 0.025,
        description = "Rod position from the body (0 = fully retracted)"
    )]
    pub x: f64,
    /// Rod velocity [m/s].
    #[var(
        name = "v",
        causality = "input",
        unit = "m/s",
        start = 0.0,
        description = "Rod velocity from the body (must be der(x))"
    )]
    pub v: f64,
    /// Supply pressure input [Pa, gauge].
    #[var(
        name = "p_S",
        causality = "input",
        unit = "Pa",
        display_unit = "bar",
        start = 1e7,
        description = "Supply pressure (used when useSupplyInput)"
    )]
    pub p_s_in: f64,
    // ---- outputs and states ----
    /// Rod force \[N\].
    #[var(
        name = "F",
        causality = "output",
        unit = "N",
        depends = "p_A p_B x v",
        description = "Force on the rod, positive extending: p_A A_A - p_B A_B - friction + end stops"
    )]
    pub force: f64,
    /// Pressure in A [Pa, gauge] (state).
    #[var(
        name = "p_A",
        causality = "output",
        state,
        unit = "Pa",
        display_unit = "bar",
        nominal = 1e7,
        initial = "calculated",
        depends = "p_A",
        description = "Pressure in chamber A (gauge)"
    )]
    pub p_a: f64,
    /// Pressure in B [Pa, gauge] (state).
    #[var(
        name = "p_B",
        causality = "output",
        state,
        unit = "Pa",
        display_unit = "bar",
        nominal = 1e7,
        initial = "calculated",
        depends = "p_B",
        description = "Pressure in chamber B (gauge)"
    )]
    pub p_b: f64,
    /// Valve flow into A [m^3/s].
    #[var(
        name = "Q_A",
        causality = "output",
        unit = "m3/s",
        display_unit = "L/min",
        depends = "p_A x_v p_S",
        description = "Valve flow into chamber A"
    )]
    pub q_a: f64,
    /// Valve flow out of B [m^3/s].
    #[var(
        name = "Q_B",
        causality = "output",
        unit = "m3/s",
        display_unit = "L/min",
        depends = "p_B x_v p_S",
        description = "Valve flow out of chamber B"
    )]
    pub q_b: f64,
    /// Normalised spool position (state).
    #[var(
        name = "x_v",
        causality = "output",
        state,
        unit = "1",
        nominal = 1.0,
        initial = "calculated",
        depends = "x_v",
        description = "Spool position, normalised to [-1, 1]"
    )]
    pub x_v: f64,
    /// Hydraulic power into the cylinder \[W\].
    #[var(
        name = "P_hyd",
        causality = "output",
        unit = "W",
        depends = "p_A p_B x_v p_S",
        description = "Hydraulic power into the cylinder ports, p_A Q_A - p_B Q_B"
    )]
    pub p_hyd: f64,
    /// Hydraulic stiffness [N/m].
    #[var(
        name = "k_h",
        causality = "output",
        unit = "N/m",
        display_unit = "N/mm",
        depends = "p_A p_B x",
        description = "Hydraulic stiffness beta_A A_A^2/V_A + beta_B A_B^2/V_B of the oil columns"
    )]
    pub k_h: f64,
    /// Spool velocity [1/s] (state).
    #[var(
        name = "v_v",
        state,
        unit = "1/s",
        nominal = 10.0,
        initial = "calculated",
        description = "Spool velocity (second-order valve)"
    )]
    pub v_v: f64,
    /// What the evaluations take from the parameters alone, worked out by
    /// [`Model::initialize`] (until then every evaluation works it out itself) and again when a
    /// parameter is set through the FMI API afterwards. A parameter field changed directly after
    /// `initialize` needs `initialize` again, as the start states do; so does a struct literal
    /// `..initialized.clone()` that changes a parameter (it copies the factors along). Debug
    /// builds check at every evaluation that the factors are current.
    pub parameter_factors: Option<ParameterFactors>,
}

/// The parameter-only factors of an evaluation: the piston areas, the valve's gain and
/// transition pressure (two square roots and two divisions) and the oil's air mixture (four
/// divisions), worked out once instead of at every evaluation (about 29 in a 1 ms step of the
/// bench's motion).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct ParameterFactors {
    /// Piston area A_A [m^2].
    area_a: f64,
    /// Annulus area A_B [m^2].
    area_b: f64,
    /// Valve flow gain K [m^3/(s sqrt(Pa))].
    valve_gain: f64,
    /// Transition pressure p_cr of the regularised orifice law \[Pa\].
    p_cr: f64,
    /// The oil's air mixture.
    air: AirMixture,
}

impl ParameterFactors {
    /// Whether `self` and `other` hold the same bits (a NaN from odd parameters equals itself).
    fn same_as(&self, other: &ParameterFactors) -> bool {
        // Destructured in full, so that a field added to either struct must be added here.
        let bits = |f: &ParameterFactors| {
            let ParameterFactors {
                area_a,
                area_b,
                valve_gain,
                p_cr,
                air:
                    AirMixture {
                        beta_l,
                        inv_beta_l,
                        r,
                        c,
                        inv_n,
                        p0,
                    },
            } = *f;
            [
                area_a, area_b, valve_gain, p_cr, beta_l, inv_beta_l, r, c, inv_n, p0,
            ]
            .map(f64::to_bits)
        };
        bits(self) == bits(other)
    }
}

/// Everything one evaluation computes, with the partial derivatives the Jacobian needs.
/// Index order of the gradient arrays: p_A, p_B, x_v, v_v, u, x, v, p_S.
struct Eval {
    der: [f64; 4],
    d_der: [[f64; 8]; 4],
    force: f64,
    d_force: [f64; 8],
    q_a: f64,
    d_q_a: [f64; 8],
    q_b: f64,
    d_q_b: [f64; 8],
    k_h: f64,
    d_k_h: [f64; 8],
}

const PA: usize = 0;
const PB: usize = 1;
const XV: usize = 2;
const VV: usize = 3;
const U: usize = 4;
const X: usize = 5;
const V: usize = 6;
const PS: usize = 7;

impl HydraulicCylinder {
    /// Piston area on the cap side [m^2].
    pub fn area_a(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * self.d_bore * self.d_bore
    }

    /// Annulus area on the rod side [m^2].
    pub fn area_b(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.d_bore * self.d_bore - self.d_rod * self.d_rod)
    }

    /// Valve flow gain K [m^3/(s sqrt(Pa))] at full opening: Q = K x_v q(dp).
    pub fn valve_gain(&self) -> f64 {
        match self.valve_sizing {
            2 => self.cd * self.area_gradient * self.x_v_max * (2.0 / self.rho).sqrt(),
            _ => self.q_n / self.dp_n.sqrt(),
        }
    }

    /// Transition pressure of the regularised orifice law \[Pa\], from Re_cr at full opening.
    pub fn p_cr(&self) -> f64 {
        self.p_cr_at_gain(self.valve_gain())
    }

    /// [`Self::p_cr`] for the valve gain `k` (= [`Self::valve_gain`]): with the opening
    /// `A = k / (Cd sqrt(2/rho))` and its hydraulic diameter `D_H^2 = 4 A / pi`,
    /// `p_cr = rho/2 (Re_cr nu / (Cd D_H))^2 = pi/8 sqrt(2 rho) (Re_cr nu)^2 / (Cd k)`.
    #[inline]
    fn p_cr_at_gain(&self, k: f64) -> f64 {
        let re_nu = self.re_cr * self.nu;
        std::f64::consts::FRAC_PI_8 * (2.0 * self.rho).sqrt() * re_nu * re_nu / (self.cd * k)
    }

    /// The oil's entrained-air mixture (bulk modulus law with its parameters).
    #[inline]
    pub fn air(&self) -> AirMixture {
        AirMixture::new(
            self.beta_l,
            self.air_fraction,
            self.polytropic_index,
            self.p_atm,
        )
    }

    /// Supply pressure in use [Pa, gauge].
    pub fn supply(&self) -> f64 {
        if self.use_supply_input {
            self.p_s_in
        } else {
            self.p_supply
        }
    }

    /// Effective bulk modulus at gauge pressure `p` and d(beta)/dp.
    pub fn beta(&self, p: f64) -> (f64, f64) {
        self.beta_of(&self.air(), p)
    }

    /// [`Self::beta`] with the mixture `air` (= [`Self::air`]) given; below the vapour pressure
    /// it stays at its value there.
    #[inline]
    fn beta_of(&self, air: &AirMixture, p: f64) -> (f64, f64) {
        let p_abs = p + self.p_atm;
        if p_abs <= self.p_vapour {
            return (air.bulk_modulus(self.p_vapour).0, 0.0);
        }
        air.bulk_modulus(p_abs)
    }

    /// Chamber volumes [m^3] and dV/dx at rod position `x` moving at velocity `v`. The volumes
    /// follow the rod clamped to the stroke, so dV/dx is zero beyond either end; at an end exactly
    /// it is the one-sided derivative in the direction of motion (the free stroke when leaving
    /// the stop or at rest, zero when pressing further into it).
    #[inline]
    pub fn volumes(&self, x: f64, v: f64) -> (f64, f64, f64, f64) {
        self.volumes_with(x, v, self.area_a(), self.area_b())
    }

    /// [`Self::volumes`] with the areas `aa` and `ab` given.
    #[inline]
    fn volumes_with(&self, x: f64, v: f64, aa: f64, ab: f64) -> (f64, f64, f64, f64) {
        let inside = (x > 0.0 && x < self.stroke)
            || (x == 0.0 && v >= 0.0)
            || (x == self.stroke && v <= 0.0);
        let xc = x.clamp(0.0, self.stroke);
        (
            self.v_a0 + aa * xc,
            if inside { aa } else { 0.0 },
            self.v_b0 + ab * (self.stroke - xc),
            if inside { -ab } else { 0.0 },
        )
    }

    /// The parameter-only factors, worked out afresh.
    fn fresh_parameter_factors(&self) -> ParameterFactors {
        let valve_gain = self.valve_gain();
        ParameterFactors {
            area_a: self.area_a(),
            area_b: self.area_b(),
            valve_gain,
            p_cr: self.p_cr_at_gain(valve_gain),
            air: self.air(),
        }
    }

    /// The parameter-only factors: those [`Model::initialize`] worked out, or afresh before it.
    #[inline(always)]
    fn current_parameter_factors(&self) -> ParameterFactors {
        match self.parameter_factors {
            Some(f) => {
                debug_assert!(
                    f.same_as(&self.fresh_parameter_factors()),
                    "HydraulicCylinder: a parameter changed after initialize without initialize \
                     again"
                );
                f
            }
            None => self.fresh_parameter_factors(),
        }
    }

    /// One evaluation at the current states and inputs; with `OUTPUTS = false` the rod force
    /// and k_h are left at 0 (the state derivatives do not need them). Inlined, so that a caller
    /// that reads only some results does not pay for the others.
    #[inline(always)]
    fn eval<const OUTPUTS: bool>(&self) -> Eval {
        let ParameterFactors {
            area_a: aa,
            area_b: ab,
            valve_gain: k,
            p_cr,
            air,
        } = self.current_parameter_factors();
        let ps = self.supply();
        let dps = if self.use_supply_input { 1.0 } else { 0.0 };
        // The spool stops at its stroke (|x_v| <= 1); a state beyond it passes the full opening.
        let (p_a, p_b, a) = (self.p_a, self.p_b, self.x_v.clamp(-1.0, 1.0));
        let d_a = if self.x_v.abs() > 1.0 { 0.0 } else { 1.0 };
        let mut d_q_a = [0.0; 8];
        let mut d_q_b = [0.0; 8];
        let (q_a, q_b);
        if a >= 0.0 {
            let (qa, dqa) = regularized_root(ps - p_a, p_cr);
            let (qb, dqb) = regularized_root(p_b - self.p_tank, p_cr);
            q_a = k * a * qa;
            q_b = k * a * qb;
            d_q_a[XV] = k * qa * d_a;
            d_q_a[PA] = -k * a * dqa;
            d_q_a[PS] = k * a * dqa * dps;
            d_q_b[XV] = k * qb * d_a;
            d_q_b[PB] = k * a * dqb;
        } else {
            let (qa, dqa) = regularized_root(p_a - self.p_tank, p_cr);
            let (qb, dqb) = regularized_root(ps - p_b, p_cr);
            q_a = k * a * qa;
            q_b = k * a * qb;
            d_q_a[XV] = k * qa * d_a;
            d_q_a[PA] = k * a * dqa;
            d_q_b[XV] = k * qb * d_a;
            d_q_b[PB] = -k * a * dqb;
            d_q_b[PS] = k * a * dqb * dps;
        }
        let (v_a, dv_a, v_b, dv_b) = self.volumes_with(self.x, self.v, aa, ab);
        let (beta_a, dbeta_a) = self.beta_of(&air, p_a);
        let (beta_b, dbeta_b) = self.beta_of(&air, p_b);
        let q_li = self.c_li * (p_a - p_b);
        // Net volume flows into each chamber, less the piston's displacement.
        let n_a = q_a - dv_a * self.v - q_li - self.c_le * p_a;
        let n_b = -q_b - dv_b * self.v + q_li - self.c_le * p_b;
        let mut dn_a = d_q_a;
        dn_a[V] -= dv_a;
        dn_a[PA] -= self.c_li + self.c_le;
        dn_a[PB] += self.c_li;
        let mut dn_b = d_q_b.map(|d| -d);
        dn_b[V] -= dv_b;
        dn_b[PA] += self.c_li;
        dn_b[PB] -= self.c_li + self.c_le;
        let floor = self.p_vapour - self.p_atm;
        let chamber = |p: f64,
                       n: f64,
                       dn: [f64; 8],
                       beta: f64,
                       dbeta: f64,
                       vol: f64,
                       dvol: f64,
                       ip: usize| {
            let (s, ds) = if n < 0.0 {
                cavitation_factor(p, floor)
            } else {
                (1.0, 0.0)
            };
            let inv_vol = 1.0 / vol;
            let stiffness = beta * inv_vol;
            let rate = stiffness * n * s;
            let mut d = [0.0; 8];
            for (i, di) in d.iter_mut().enumerate() {
                *di = stiffness * dn[i] * s;
            }
            d[ip] += dbeta * inv_vol * n * s + stiffness * n * ds;
            d[X] += -rate * inv_vol * dvol;
            (rate, d)
        };
        let (dp_a, d_dp_a) = chamber(p_a, n_a, dn_a, beta_a, dbeta_a, v_a, dv_a, PA);
        let (dp_b, d_dp_b) = chamber(p_b, n_b, dn_b, beta_b, dbeta_b, v_b, dv_b, PB);

        let w = 2.0 * std::f64::consts::PI * self.f_valve;
        let mut d_xv = [0.0; 8];
        let mut d_vv = [0.0; 8];
        let (der_xv, der_vv);
        if self.valve_order == 1 {
            // |u| <= 1, so the first-order spool never leaves its stroke.
            der_xv = w * (self.u - self.x_v);
            der_vv = 0.0;
            d_xv[U] = w;
            d_xv[XV] = -w;
        } else {
            let accel = w * w * (self.u - self.x_v) - 2.0 * self.zeta_valve * w * self.v_v;
            d_vv[U] = w * w;
            d_vv[XV] = -w * w;
            d_vv[VV] = -2.0 * self.zeta_valve * w;
            let at_stop =
                (self.x_v >= 1.0 && self.v_v > 0.0) || (self.x_v <= -1.0 && self.v_v < 0.0);
            if at_stop {
                // Spool stroke stop, nearly inelastic: x_v is held and the stop absorbs the
                // spool's velocity at SPOOL_STOP_ABSORPTION x w on top of the command's pull
                // (which at a stop never points further out: |u| <= 1 and zeta > 0), so the
                // spool leaves within about 1/(50 w) (0.2 ms at 10 Hz) once the command reverses.
                der_xv = 0.0;
                let c = SPOOL_STOP_ABSORPTION * w;
                der_vv = accel - c * self.v_v;
                d_vv[VV] -= c;
            } else {
                der_xv = self.v_v;
                d_xv[VV] = 1.0;
                der_vv = accel;
            }
        }

        let (mut force, mut d_force, mut k_h, mut d_k_h) = (0.0, [0.0; 8], 0.0, [0.0; 8]);
        if OUTPUTS {
            let (ff, dff) = friction(self.v, self.f_brk, self.f_c, self.v_brk, self.f_visc);
            let (fs, dfs_x, dfs_v) =
                end_stop(self.x, self.v, self.stroke, self.k_stop, self.d_stop);
            force = p_a * aa - p_b * ab - ff + fs;
            d_force[PA] = aa;
            d_force[PB] = -ab;
            d_force[X] = dfs_x;
            d_force[V] = -dff + dfs_v;

            k_h = beta_a * aa * aa / v_a + beta_b * ab * ab / v_b;
            d_k_h[PA] = dbeta_a * aa * aa / v_a;
            d_k_h[PB] = dbeta_b * ab * ab / v_b;
            d_k_h[X] =
                -beta_a * aa * aa / (v_a * v_a) * dv_a - beta_b * ab * ab / (v_b * v_b) * dv_b;
        }

        Eval {
            der: [dp_a, dp_b, der_xv, der_vv],
            d_der: [d_dp_a, d_dp_b, d_xv, d_vv],
            force,
            d_force,
            q_a,
            d_q_a,
            q_b,
            d_q_b,
            k_h,
            d_k_h,
        }
    }
}

impl Model for HydraulicCylinder {
    const INFO: ModelInfo = ModelInfo {
        name: "HydraulicCylinder",
        description: "Double-acting hydraulic cylinder with compressible oil (entrained air), a critically \
                      lapped 4/3 proportional valve with spool dynamics, laminar leakage, Stribeck/Coulomb/viscous \
                      seal friction and push-only end stops. Force-element causality: inputs valve command, \
                      rod position and velocity; output rod force.",
        equations: &[
            "A_A = pi/4 D^2, A_B = pi/4 (D^2 - d^2); V_A = V_A0 + A_A x_c, V_B = V_B0 + A_B (S - x_c), x_c = clamp(x, 0, S)",
            "der(p_A) = beta(p_A)/V_A (Q_A - A_A v - C_Li (p_A - p_B) - C_Le p_A)",
            "der(p_B) = beta(p_B)/V_B (-Q_B + A_B v + C_Li (p_A - p_B) - C_Le p_B)",
            "beta(p) = beta_L (e + r g)/(e + r beta_L/(n p) g), r = a0/(1 - a0), e = exp(-(p - p_atm)/beta_L), g = (p_atm/p)^(1/n), p absolute",
            "x_v >= 0: Q_A = K x_v q(p_S - p_A), Q_B = K x_v q(p_B - p_T); x_v < 0: Q_A = K x_v q(p_A - p_T), Q_B = K x_v q(p_S - p_B)",
            "q(dp) = dp/(dp^2 + p_cr^2)^(1/4), K = Q_N/sqrt(dp_N) or Cd w x_v_max sqrt(2/rho), p_cr = rho/2 (Re_cr nu/(Cd D_H))^2",
            "spool: der(x_v) = 2 pi f (u - x_v), or der(x_v) = v_v, der(v_v) = w^2 (u - x_v) - 2 zeta w v_v",
            "spool stop (second order): at x_v >= 1 with v_v > 0 (or x_v <= -1, v_v < 0) der(x_v) = 0, der(v_v) = w^2 (u - x_v) - (2 zeta + 1) w v_v",
            "piston displacement A v counts except when the rod presses beyond a stroke end (x < 0, or x = 0 and v < 0; x > S, or x = S and v > 0)",
            "F = p_A A_A - p_B A_B - F_f(v) + F_stop(x, v)",
            "F_f = sqrt(2e) (F_brk - F_C) exp(-(v/v_St)^2) v/v_St + F_C tanh(v/v_Coul) + f v, v_St = sqrt(2) v_brk, v_Coul = v_brk/10",
            "F_stop = f_c + min(max(-d v, -|f_c|), |f_c|), f_c = -k x at x < 0, -k (x - S) at x > S (ElastoGap: continuous, never pulls)",
            "falling pressures are stopped smoothly at p_vapour (cavitation clamp)",
        ],
        default_experiment: (0.0, 1.0, 1e-3),
    };

    // RODAS4 at 0.3 x the FMU's tolerance, measured with the pressures' volume-error magnitudes
    // (`error_magnitude`): every state within 0.38 x the tolerance of the reference over the
    // bench's motion, held or with input slopes, over its first half and its whole period, at
    // H = 1e-4, 1e-3, 1e-2 s and 1e-4, 1e-6, 1e-9, and within 0.78 x without entrained air
    // (where the magnitudes are the default ones; 0.66 x at 1e-6 and 1e-9;
    // tests/global_error.rs); 3.54 internal steps per 1 ms step of the held-input bench
    // against 4.75 at the method's 0.05 with the default magnitudes. At 0.2 (1e-6 and 1e-9):
    // the slopes' worst 0.16 x and without air 0.47 x, 3.81 steps.
    const TOLERANCE_FACTOR: Option<f64> = Some(0.3);

    fn validate(&self) -> Result<(), String> {
        if self.d_rod >= self.d_bore {
            return Err(format!(
                "d_rod = {} m must be smaller than D_bore = {} m",
                self.d_rod, self.d_bore
            ));
        }
        if self.f_c > self.f_brk {
            return Err(format!(
                "F_C = {} N must not exceed F_brk = {} N (breakaway friction is the larger)",
                self.f_c, self.f_brk
            ));
        }
        if self.p_vapour >= self.p_atm {
            return Err(format!(
                "p_vapour = {} Pa must be below p_atm = {} Pa",
                self.p_vapour, self.p_atm
            ));
        }
        let floor = self.p_vapour - self.p_atm;
        for (name, p) in [("p_A_start", self.p_a_start), ("p_B_start", self.p_b_start)] {
            if p < floor {
                return Err(format!(
                    "{name} = {p} Pa is below the vapour pressure ({floor} Pa gauge)"
                ));
            }
        }
        Ok(())
    }

    fn initialize(&mut self, _time: f64) -> Result<(), String> {
        self.parameter_factors = Some(self.fresh_parameter_factors());
        self.p_a = self.p_a_start;
        self.p_b = self.p_b_start;
        self.x_v = 0.0;
        self.v_v = 0.0;
        Ok(())
    }

    fn on_set(&mut self, vr: u32) {
        // A parameter set after `initialize` (none is tunable today, but `fmi2SetReal` allows
        // tunable ones between steps) must not leave the stored factors behind.
        if self.parameter_factors.is_some()
            && Self::VARIABLES[vr as usize].causality == Causality::Parameter
        {
            self.parameter_factors = Some(self.fresh_parameter_factors());
        }
    }

    fn derivatives(&self, _time: f64, dx: &mut [f64]) {
        dx.copy_from_slice(&self.eval::<false>().der);
    }

    fn calculate(&mut self, _time: f64) {
        let e = self.eval::<true>();
        self.force = e.force;
        self.q_a = e.q_a;
        self.q_b = e.q_b;
        self.k_h = e.k_h;
        self.p_hyd = self.p_a * e.q_a - self.p_b * e.q_b;
    }

    fn state_jacobian(&self, _time: f64, jac: &mut Jacobian) -> bool {
        jac.set_rows(0, &self.eval::<false>().d_der);
        true
    }

    fn derivatives_and_state_jacobian(
        &self,
        _time: f64,
        dx: &mut [f64],
        jac: &mut Jacobian,
    ) -> bool {
        let e = self.eval::<false>();
        dx.copy_from_slice(&e.der);
        jac.set_rows(0, &e.d_der);
        true
    }

    /// A chamber pressure's error is measured as the oil volume error it stands for,
    /// `dV/V = dp/beta(p)`: the default magnitude `nominal + |p|` scaled by `beta(p)/beta_L`
    /// (at the lower of the step's two pressures; at most 1, which only a gas stiffer than the
    /// liquid, `n p > beta_L`, would exceed). Above a few MPa that is about the default;
    /// at atmospheric pressure 80 times tighter and at 5 kPa absolute 3e4 times (0.5 % air),
    /// because there the entrained air makes `beta` grow faster than the pressure: a refilling
    /// chamber carries its volume error forward unchanged but its pressure error grown with
    /// `beta`, by about 2e4 from 5 kPa to 1.3 MPa absolute in the bench's motion
    /// (`tests/global_error.rs`, `cylinder_valve_driven_motion_with_input_slopes`).
    #[inline(always)]
    fn error_magnitude(&self, state: usize, nominal: f64, before: f64, after: f64) -> f64 {
        let default = relative_error_magnitude(nominal, before, after);
        if state == PA || state == PB {
            let air = self.current_parameter_factors().air;
            default * (self.beta_of(&air, before.min(after)).0 / self.beta_l).min(1.0)
        } else {
            default
        }
    }

    fn jacobian(&self, _time: f64, jac: &mut Jacobian) -> bool {
        let e = self.eval::<true>();
        let mut d_p_hyd: [f64; 8] =
            std::array::from_fn(|i| self.p_a * e.d_q_a[i] - self.p_b * e.d_q_b[i]);
        d_p_hyd[PA] += e.q_a;
        d_p_hyd[PB] -= e.q_b;
        let unit = |i: usize| {
            let mut g = [0.0; 8];
            g[i] = 1.0;
            g
        };
        let outputs = Self::VARIABLES
            .iter()
            .filter(|v| v.kind == VariableType::Real && v.causality == Causality::Output);
        jac.set_rows(0, &e.d_der);
        for (k, v) in outputs.enumerate() {
            let row = match v.value_reference {
                Self::VR_FORCE => e.d_force,
                Self::VR_P_A => unit(PA),
                Self::VR_P_B => unit(PB),
                Self::VR_Q_A => e.d_q_a,
                Self::VR_Q_B => e.d_q_b,
                Self::VR_X_V => unit(XV),
                Self::VR_P_HYD => d_p_hyd,
                Self::VR_K_H => e.d_k_h,
                _ => return false,
            };
            jac.set_row(e.d_der.len() + k, &row);
        }
        true
    }
}

#[cfg(feature = "fmu")]
exosim::export_fmi2!(HydraulicCylinder);
