//! The SI units a vehicle file may name, with their base-unit exponents
//! (what modelDescription.xml declares under `UnitDefinitions`).

/// Exponents of kg, m, s, rad.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BaseUnit {
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

const fn u(kg: i32, m: i32, s: i32, rad: i32) -> BaseUnit {
    BaseUnit { kg, m, s, rad }
}

/// Every unit name allowed, with its base units. The empty name is "dimensionless".
pub const UNITS: &[(&str, BaseUnit)] = &[
    ("m", u(0, 1, 0, 0)),
    ("rad", u(0, 0, 0, 1)),
    ("s", u(0, 0, 1, 0)),
    ("kg", u(1, 0, 0, 0)),
    ("N", u(1, 1, -2, 0)),
    ("N.m", u(1, 2, -2, 0)),
    ("N.m2", u(1, 3, -2, 0)),
    ("kg.m2", u(1, 2, 0, 0)),
    ("N/m", u(1, 0, -2, 0)),
    ("N.s/m", u(1, 0, -1, 0)),
    ("N.m/rad", u(1, 2, -2, -1)),
    ("N.m.s/rad", u(1, 2, -1, -1)),
    ("m/s", u(0, 1, -1, 0)),
    ("m/s2", u(0, 1, -2, 0)),
    ("rad/s", u(0, 0, -1, 1)),
    ("1/m", u(0, -1, 0, 0)),
    ("1/s", u(0, 0, -1, 0)),
    ("W", u(1, 2, -3, 0)),
    ("Hz", u(0, 0, -1, 0)),
    ("Pa", u(1, -1, -2, 0)),
    ("N/m2", u(1, -1, -2, 0)),
    ("m2", u(0, 2, 0, 0)),
    ("kg/m3", u(1, -3, 0, 0)),
    ("N/rad", u(1, 1, -2, -1)),
    ("J", u(1, 2, -2, 0)),
];

/// The named units a unit expression is built from, in base units.
const ATOMS: &[(&str, BaseUnit)] = &[
    ("kg", u(1, 0, 0, 0)),
    ("m", u(0, 1, 0, 0)),
    ("s", u(0, 0, 1, 0)),
    ("rad", u(0, 0, 0, 1)),
    ("N", u(1, 1, -2, 0)),
    ("Pa", u(1, -1, -2, 0)),
    ("J", u(1, 2, -2, 0)),
    ("W", u(1, 2, -3, 0)),
    ("Hz", u(0, 0, -1, 0)),
];

impl BaseUnit {
    fn times(self, o: BaseUnit, power: i32) -> BaseUnit {
        u(self.kg + power * o.kg, self.m + power * o.m, self.s + power * o.s, self.rad + power * o.rad)
    }

    /// True when both have the same dimension (the same base-unit exponents).
    pub fn same_dimension(self, o: BaseUnit) -> bool {
        self == o
    }
}

/// The base units of a unit expression in the spelling of the table:
/// factors joined by `.`, each a named unit (kg, m, s, rad, N, Pa, J, W,
/// Hz) with an optional integer power (`m2`), and at most one `/` before
/// the denominator (`N.m.s/rad`, `kg/m3`, `1/s`). It derives the dimension
/// of a name independently of [`UNITS`]; the error names the bad part.
pub fn parse(text: &str) -> Result<BaseUnit, String> {
    let mut parts = text.split('/');
    let num = parts.next().unwrap_or_default();
    let den = parts.next();
    if parts.next().is_some() {
        return Err(format!("'{text}': at most one '/' (write N.s/m, kg/m3)"));
    }
    let mut out = u(0, 0, 0, 0);
    for (side, sign) in [(Some(num), 1), (den, -1)] {
        let Some(side) = side else { continue };
        if side == "1" && sign == 1 {
            continue;
        }
        for factor in side.split('.') {
            let split = factor.find(|c: char| !c.is_ascii_alphabetic()).unwrap_or(factor.len());
            let (name, power) = factor.split_at(split);
            let atom = ATOMS.iter().find(|(n, _)| *n == name).map(|(_, b)| *b).ok_or_else(|| {
                format!(
                    "'{text}': unknown unit '{name}' in '{factor}'; known: {}",
                    ATOMS.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
                )
            })?;
            let power: i32 = if power.is_empty() {
                1
            } else {
                match power.parse() {
                    Ok(p) if (1..=9).contains(&p) && !power.starts_with('+') => p,
                    _ => return Err(format!("'{text}': the power '{power}' of '{name}' must be a digit 1 … 9")),
                }
            };
            out = out.times(atom, sign * power);
        }
    }
    Ok(out)
}

/// The base units of `name`, if it is allowed.
pub fn base(name: &str) -> Option<BaseUnit> {
    UNITS.iter().find(|(n, _)| *n == name).map(|(_, b)| *b)
}

/// The allowed names, for error messages.
pub fn allowed() -> String {
    let mut s: Vec<&str> = UNITS.iter().map(|(n, _)| *n).collect();
    s.push("\"\" (dimensionless)");
    s.join(", ")
}
