//! SI units known to the variable tables, with their base-unit exponents for
//! `<UnitDefinitions>` (FMI 2.0 §2.2.2) and a degree display unit for angles.

/// One unit: its name as written in `unit="…"`, SI base-unit exponents, and optional display
/// units (name, factor) with value_display = factor · value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    /// Exponents of kg, m, s, rad (the only base units our models use).
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: &'static [(&'static str, f64)],
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

const fn u(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> UnitDef {
    UnitDef { name, kg, m, s, rad, display: &[] }
}

/// Every unit a variable may carry.
pub const KNOWN_UNITS: &[UnitDef] = &[
    u("s", 0, 0, 1, 0),
    u("1/s", 0, 0, -1, 0),
    u("1/s2", 0, 0, -2, 0),
    u("Hz", 0, 0, -1, 0),
    u("m", 0, 1, 0, 0),
    u("m/s", 0, 1, -1, 0),
    u("m/s2", 0, 1, -2, 0),
    UnitDef { name: "rad", kg: 0, m: 0, s: 0, rad: 1, display: &[("deg", DEG)] },
    UnitDef { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1, display: &[("deg/s", DEG)] },
    UnitDef { name: "rad/s2", kg: 0, m: 0, s: -2, rad: 1, display: &[("deg/s2", DEG)] },
    u("kg", 1, 0, 0, 0),
    u("kg.m2", 1, 2, 0, 0),
    u("kg.m/s", 1, 1, -1, 0),
    u("kg.m2/s", 1, 2, -1, 0),
    u("N", 1, 1, -2, 0),
    u("N.m", 1, 2, -2, 0),
    u("N/m", 1, 0, -2, 0),
    u("N.s/m", 1, 0, -1, 0),
    u("N.m/rad", 1, 2, -2, -1),
    u("N.m.s/rad", 1, 2, -1, -1),
];

/// The definition of `name`, if known.
pub fn lookup(name: &str) -> Option<&'static UnitDef> {
    KNOWN_UNITS.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_names_are_unique_and_found() {
        for (i, a) in KNOWN_UNITS.iter().enumerate() {
            assert!(KNOWN_UNITS[i + 1..].iter().all(|b| b.name != a.name), "duplicate unit {}", a.name);
            assert_eq!(lookup(a.name), Some(a));
        }
        assert_eq!(lookup("furlong"), None);
        // N.m = kg m2 s-2
        let nm = lookup("N.m").unwrap();
        assert_eq!((nm.kg, nm.m, nm.s, nm.rad), (1, 2, -2, 0));
    }
}
