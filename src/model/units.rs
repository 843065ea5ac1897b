//! The units models may use, with their SI base-unit exponents and the display units users
//! expect (deg, bar, rpm, L/min, mm ...). The packer writes `UnitDefinitions` from this table for
//! every unit a model uses; a model that names a unit missing here fails the packer's check.

/// A display unit: `value_display = factor * value_unit + offset` (the FMI 2.0 convention).
#[derive(Clone, Copy, Debug)]
pub struct DisplayUnit {
    /// Name, e.g. `bar`.
    pub name: &'static str,
    /// Factor from the unit to the display unit.
    pub factor: f64,
    /// Offset (non-zero only for temperatures).
    pub offset: f64,
}

/// A unit with its exponents of the SI base units.
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    /// Name as written in `unit=` attributes, e.g. `m3/s`.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i32; 8],
    /// Display units offered for this unit.
    pub display: &'static [DisplayUnit],
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

/// Names of the exponents in [`Unit::base`], as FMI spells the `BaseUnit` attributes.
pub const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// Every unit known to exosim.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "1",
        base: [0; 8],
        display: &[],
    },
    Unit {
        name: "s",
        base: [0, 0, 1, 0, 0, 0, 0, 0],
        display: &[du("ms", 1e3)],
    },
    Unit {
        name: "Hz",
        base: [0, 0, -1, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "1/s",
        base: [0, 0, -1, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "m",
        base: [0, 1, 0, 0, 0, 0, 0, 0],
        display: &[du("mm", 1e3)],
    },
    Unit {
        name: "m/s",
        base: [0, 1, -1, 0, 0, 0, 0, 0],
        display: &[du("mm/s", 1e3)],
    },
    Unit {
        name: "m/s2",
        base: [0, 1, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "1/s2",
        base: [0, 0, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "m2",
        base: [0, 2, 0, 0, 0, 0, 0, 0],
        display: &[du("mm2", 1e6)],
    },
    Unit {
        name: "m3",
        base: [0, 3, 0, 0, 0, 0, 0, 0],
        display: &[du("cm3", 1e6), du("L", 1e3)],
    },
    Unit {
        name: "m3/rad",
        base: [0, 3, 0, 0, 0, 0, 0, -1],
        display: &[],
    },
    Unit {
        name: "m3/s",
        base: [0, 3, -1, 0, 0, 0, 0, 0],
        display: &[du("L/min", 6e4)],
    },
    Unit {
        name: "m3/(s.Pa)",
        base: [-1, 4, 1, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "kg",
        base: [1, 0, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "kg/m3",
        base: [1, -3, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "m2/s",
        base: [0, 2, -1, 0, 0, 0, 0, 0],
        display: &[du("cSt", 1e6)],
    },
    Unit {
        name: "Pa",
        base: [1, -1, -2, 0, 0, 0, 0, 0],
        display: &[du("bar", 1e-5), du("MPa", 1e-6), du("GPa", 1e-9)],
    },
    Unit {
        name: "Pa/s",
        base: [1, -1, -3, 0, 0, 0, 0, 0],
        display: &[du("bar/s", 1e-5)],
    },
    Unit {
        name: "N",
        base: [1, 1, -2, 0, 0, 0, 0, 0],
        display: &[du("kN", 1e-3)],
    },
    Unit {
        name: "N/m",
        base: [1, 0, -2, 0, 0, 0, 0, 0],
        display: &[du("N/mm", 1e-3)],
    },
    Unit {
        name: "N.s/m",
        base: [1, 0, -1, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "W",
        base: [1, 2, -3, 0, 0, 0, 0, 0],
        display: &[du("kW", 1e-3)],
    },
    Unit {
        name: "rad",
        base: [0, 0, 0, 0, 0, 0, 0, 1],
        display: &[du("deg", 180.0 / std::f64::consts::PI)],
    },
    Unit {
        name: "rad/s",
        base: [0, 0, -1, 0, 0, 0, 0, 1],
        display: &[
            du("rpm", 30.0 / std::f64::consts::PI),
            du("deg/s", 180.0 / std::f64::consts::PI),
        ],
    },
    Unit {
        name: "rad/s2",
        base: [0, 0, -2, 0, 0, 0, 0, 1],
        display: &[du("deg/s2", 180.0 / std::f64::consts::PI)],
    },
    Unit {
        name: "N.m.s/rad",
        base: [1, 2, -1, 0, 0, 0, 0, -1],
        display: &[],
    },
    Unit {
        name: "N.m",
        base: [1, 2, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "N.m/s",
        base: [1, 2, -3, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "kg.m2",
        base: [1, 2, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "N.m/rad",
        base: [1, 2, -2, 0, 0, 0, 0, -1],
        display: &[],
    },
    Unit {
        name: "Pa/s2",
        base: [1, -1, -4, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "V",
        base: [1, 2, -3, -1, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "V/s",
        base: [1, 2, -4, -1, 0, 0, 0, 0],
        display: &[],
    },
];

/// Looks a unit up by name.
pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
