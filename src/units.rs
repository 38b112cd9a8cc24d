//! Numbers as users type them: SI by default, or with a display-unit suffix (`5deg`, `1340rpm`),
//! converted to SI.

use crate::error::ParamError;
/// Message times are formatted where messages are (error.rs); re-exported for the callers here.
pub use crate::error::time_text;
use std::f64::consts::PI;

/// Display units accepted as suffixes, with their factor to SI (value_SI = value * factor); a
/// rate's (per second) has the same factor as its quantity's.
pub const DISPLAY_UNITS: &[(&str, f64)] = &[
    ("deg", PI / 180.0),
    ("rpm", 2.0 * PI / 60.0),
    ("deg/s", PI / 180.0),
    ("rpm/s", 2.0 * PI / 60.0),
];

/// Parse `text` as the value of `name`: a finite number, optionally followed by a display unit.
pub fn parse_value(name: &str, text: &str) -> Result<f64, ParamError> {
    let t = text.trim();
    let (num, factor) = DISPLAY_UNITS
        .iter()
        .find_map(|(u, f)| t.strip_suffix(u).map(|n| (n.trim(), *f)))
        .unwrap_or((t, 1.0));
    let v: f64 = num.parse().map_err(|_| ParamError::BadText {
        name: name.to_string(),
        text: text.to_string(),
        expected: "a number in SI units, or with a unit suffix deg or rpm, per second for a \
                   rate (e.g. 5deg, 1340rpm, 30deg/s, 100rpm/s)"
            .to_string(),
    })?;
    if !v.is_finite() {
        return Err(ParamError::BadValue {
            name: name.to_string(),
            value: v,
            expected: "a finite number".to_string(),
        });
    }
    Ok(v * factor)
}

/// Exponents of the SI base units kg, m, s and rad (FMI's BaseUnit).
pub type Dims = [i8; 4];

const BASE: [&str; 4] = ["kg", "m", "s", "rad"];

/// The units with names of their own (the first name of given dimensions is the one
/// generated for them).
const NAMED: &[(&str, Dims)] = &[
    ("1", [0, 0, 0, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
    ("N", [1, 1, -2, 0]),
    ("N/s", [1, 1, -3, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("J", [1, 2, -2, 0]),
    ("W", [1, 2, -3, 0]),
    ("kg", [1, 0, 0, 0]),
    ("kg/m3", [1, -3, 0, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("m/rad", [0, 1, 0, -1]),
    ("s", [0, 0, 1, 0]),
    ("1/s", [0, 0, -1, 0]),
];

/// The dimensions of a unit name: a named unit, or one [`unit_name`] generated
/// (`rad.s/m`: factors of kg, m, s, rad with optional exponents, `/` before each divisor).
pub fn dims(name: &str) -> Option<Dims> {
    if let Some((_, d)) = NAMED.iter().find(|(n, _)| *n == name) {
        return Some(*d);
    }
    let mut d = [0i8; 4];
    for (j, part) in name.split('/').enumerate() {
        let sign = if j == 0 { 1 } else { -1 };
        for f in part.split('.') {
            if f == "1" && j == 0 {
                continue;
            }
            let sym = f.trim_end_matches(|c: char| c.is_ascii_digit());
            let exp: i8 = match &f[sym.len()..] {
                "" => 1,
                e => e.parse().ok()?,
            };
            let i = BASE.iter().position(|b| *b == sym)?;
            d[i] += sign * exp;
        }
    }
    Some(d)
}

/// The name of a unit of dimensions `d`: its own name if it has one, else e.g. `rad.s/m`.
pub fn unit_name(d: Dims) -> String {
    if let Some((n, _)) = NAMED.iter().find(|(_, x)| *x == d) {
        return n.to_string();
    }
    let factor = |i: usize, e: i8| {
        if e.abs() == 1 {
            BASE[i].to_string()
        } else {
            format!("{}{}", BASE[i], e.abs())
        }
    };
    // rad first: rad.s/m reads better than s.rad/m.
    const ORDER: [usize; 4] = [3, 0, 1, 2];
    let num: Vec<String> = ORDER
        .into_iter()
        .filter(|&i| d[i] > 0)
        .map(|i| factor(i, d[i]))
        .collect();
    let mut s = if num.is_empty() {
        "1".to_string()
    } else {
        num.join(".")
    };
    for i in ORDER.into_iter().filter(|&i| d[i] < 0) {
        s.push('/');
        s.push_str(&factor(i, d[i]));
    }
    s
}

/// The unit of `num / den` (both unit names this module knows).
pub fn ratio(num: &str, den: &str) -> String {
    let (a, b) = (dims(num).unwrap_or_default(), dims(den).unwrap_or_default());
    unit_name(std::array::from_fn(|i| a[i] - b[i]))
}

/// The display units of a unit (name, factor: display value = factor * SI value).
pub fn display_units(unit: &str) -> &'static [(&'static str, f64)] {
    const DEG: f64 = 180.0 / PI;
    const RPM: f64 = 60.0 / (2.0 * PI);
    match unit {
        "rad" => &[("deg", DEG)],
        "rad/s" => &[("deg/s", DEG), ("rpm", RPM)],
        "rad/s2" => &[("deg/s2", DEG), ("rpm/s", RPM)],
        _ => &[],
    }
}

#[cfg(test)]
mod unit_tests {
    use super::*;

    #[test]
    fn generated_unit_names_parse_back_to_their_dimensions() {
        assert_eq!(ratio("rad", "m/s"), "rad.s/m");
        assert_eq!(ratio("rad/s", "m/s"), "rad/m");
        assert_eq!(ratio("rad", "rad"), "1");
        assert_eq!(ratio("rad", "rad/s"), "s");
        assert_eq!(ratio("N", "m/s"), "kg/s");
        assert_eq!(ratio("rad/m", "s"), "rad/m/s");
        for n in ["rad.s/m", "rad/m", "kg/s", "rad/m/s", "kg.m2/s", "1/s2"] {
            assert_eq!(unit_name(dims(n).unwrap()), n);
        }
        assert_eq!(dims("W"), Some([1, 2, -3, 0]));
        assert_eq!(dims("furlong"), None);
    }
}
