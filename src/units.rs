//! Numbers as users type them: SI by default, or with a display-unit suffix (`5deg`, `1340rpm`),
//! converted to SI.

use crate::error::ParamError;
use std::f64::consts::PI;

/// Display units accepted as suffixes, with their factor to SI (value_SI = value * factor).
pub const DISPLAY_UNITS: &[(&str, f64)] = &[("deg", PI / 180.0), ("rpm", 2.0 * PI / 60.0)];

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
        expected: "a number in SI units, or with a unit suffix deg or rpm (e.g. 5deg, 1340rpm)"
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
