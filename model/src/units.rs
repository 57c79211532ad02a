//! Units, in one place: the conversions of the configuration's non-SI units (named in its keys:
//! `_n_per_mm`, `_nmm_per_deg`, `_deg`) to SI, which the model applies once when it reads a
//! configuration; every unit a key or a recording channel carries, with its SI base-unit exponents
//! and factor (what an FMU's `<UnitDefinitions>` states); and the unit of a key or channel from its
//! name's suffix.

/// N/mm to N/m.
pub const fn n_per_mm(v: f64) -> f64 {
    v * 1e3
}

/// N mm/deg to N m/rad.
pub const fn nmm_per_deg(v: f64) -> f64 {
    v * 1e-3 * 180.0 / std::f64::consts::PI
}

/// deg to rad (`f64::to_radians`, the same product).
pub const fn deg(v: f64) -> f64 {
    v.to_radians()
}

/// A unit: name as written in the description, exponents of kg, m, s, A, rad, and the factor to SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub rad: i32,
    pub factor: f64,
}

const fn u(name: &'static str, kg: i32, m: i32, s: i32, a: i32, rad: i32, factor: f64) -> Unit {
    Unit { name, kg, m, s, a, rad, factor }
}

/// Every unit any variable uses.
pub const UNITS: &[Unit] = &[
    u("kg", 1, 0, 0, 0, 0, 1.0),
    u("m", 0, 1, 0, 0, 0, 1.0),
    u("s", 0, 0, 1, 0, 0, 1.0),
    u("A", 0, 0, 0, 1, 0, 1.0),
    u("rad", 0, 0, 0, 0, 1, 1.0),
    u("deg", 0, 0, 0, 0, 1, deg(1.0)),
    u("m/s", 0, 1, -1, 0, 0, 1.0),
    u("m/s2", 0, 1, -2, 0, 0, 1.0),
    u("rad/s", 0, 0, -1, 0, 1, 1.0),
    u("Hz", 0, 0, -1, 0, 0, 1.0),
    u("1/s", 0, 0, -1, 0, 0, 1.0),
    u("N", 1, 1, -2, 0, 0, 1.0),
    u("N.m", 1, 2, -2, 0, 0, 1.0),
    u("J", 1, 2, -2, 0, 0, 1.0),
    u("W", 1, 2, -3, 0, 0, 1.0),
    u("V", 1, 2, -3, -1, 0, 1.0),
    u("Ohm", 1, 2, -3, -2, 0, 1.0),
    u("kg.m2", 1, 2, 0, 0, 0, 1.0),
    u("N/m", 1, 0, -2, 0, 0, 1.0),
    u("N/mm", 1, 0, -2, 0, 0, n_per_mm(1.0)),
    u("N.s/m", 1, 0, -1, 0, 0, 1.0),
    u("N.m/rad", 1, 2, -2, 0, -1, 1.0),
    u("N.m.s/rad", 1, 2, -1, 0, -1, 1.0),
    u("N.mm/deg", 1, 2, -2, 0, -1, nmm_per_deg(1.0)),
    u("N.m/A", 1, 2, -2, -1, 0, 1.0),
    u("A/rad", 0, 0, 0, 1, -1, 1.0),
    u("A.s/rad", 0, 0, 1, 1, -1, 1.0),
];

/// The unit of a configuration key, read from its name's suffix (`_n_per_mm` → N/mm); `None` for
/// dimensionless values (fractions, ratios, counts, cycles, switches).
pub fn of_config_key(key: &str) -> Option<&'static str> {
    // Longest suffixes first: `_nm_per_rad` must win over `_rad`.
    const SUFFIXES: &[(&str, &str)] = &[
        ("_nmm_per_deg", "N.mm/deg"),
        ("_nms_per_rad", "N.m.s/rad"),
        ("_nm_per_rad", "N.m/rad"),
        ("_as_per_rad", "A.s/rad"),
        ("_a_per_rad", "A/rad"),
        ("_nm_per_a", "N.m/A"),
        ("_ns_per_m", "N.s/m"),
        ("_n_per_mm", "N/mm"),
        ("_n_per_m", "N/m"),
        ("_per_s", "1/s"),
        ("_kgm2", "kg.m2"),
        ("_mps2", "m/s2"),
        ("_mps", "m/s"),
        ("_ohm", "Ohm"),
        ("_deg", "deg"),
        ("_rad", "rad"),
        ("_kg", "kg"),
        ("_hz", "Hz"),
        ("_m", "m"),
        ("_s", "s"),
        ("_a", "A"),
        ("_v", "V"),
        ("_w", "W"),
    ];
    SUFFIXES.iter().find(|(suffix, _)| key.ends_with(suffix)).map(|&(_, unit)| unit)
}

/// The unit of a recording channel name (`left_knee_angle_rad` → rad).
pub fn of_channel(name: &str) -> Option<&'static str> {
    const SUFFIXES: &[(&str, &str)] = &[
        ("_radps", "rad/s"),
        ("_mps", "m/s"),
        ("_rad", "rad"),
        ("_nm", "N.m"),
        ("_m", "m"),
        ("_n", "N"),
        ("_a", "A"),
        ("_w", "W"),
        ("_j", "J"),
    ];
    SUFFIXES.iter().find(|(suffix, _)| name.ends_with(suffix)).map(|&(_, unit)| unit)
}

/// The definition of a unit by name.
pub fn lookup(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
