//! The units a setting or variable is shown in: deg for angles, rpm for the propeller, their
//! rates per second, SI otherwise. Tables, plots, sweeps and the explorer's controls use them.

use super::Case;
use crate::model::auv::{INPUT_NAMES, STATE_NAMES};

/// Factor and unit to show a state or input in (deg, deg/s, rpm: the model's catalogue,
/// [`crate::model::vectors::units_of`]); any other name in SI with no unit.
pub fn display(name: &str) -> (f64, &'static str) {
    let Some((si, shown)) = crate::model::vectors::units_of(name) else {
        return (1.0, "");
    };
    let factor = crate::units::display_units(si)
        .iter()
        .find(|(n, _)| *n == shown)
        .map_or(1.0, |(_, f)| *f);
    (factor, shown)
}

/// The display factor and unit of a setting as `--set` names it (`loop3_peak` of a pitch loop:
/// deg; `loop1_start`: s; `delta_s_max`: deg; `n`: rpm), for sweep columns, tables and axes; a
/// setting without one (gains, coefficients) is shown in SI with no unit.
pub fn setting_display(case: &Case, name: &str) -> (f64, String) {
    let plain = |n: &str| {
        let (f, u) = display(n);
        (f, u.to_string())
    };
    let per_second = |(f, u): (f64, String)| {
        let u = if u.is_empty() { u } else { format!("{u}/s") };
        (f, u)
    };
    let name = name.strip_prefix("initial_").unwrap_or(name);
    if STATE_NAMES.contains(&name) || INPUT_NAMES.contains(&name) {
        return plain(name);
    }
    if super::TIME_SETTINGS.contains(&name) {
        return (1.0, "s".into());
    }
    if let Some((lp, field)) = name.split_once('_')
        && let Some(k) = lp
            .strip_prefix("loop")
            .and_then(|k| k.parse::<usize>().ok())
        && let Some(l) = case.file.loops.get(k.wrapping_sub(1))
    {
        return match field {
            "value" | "size" | "peak" => plain(&l.output),
            "rate" => per_second(plain(&l.output)),
            "start" | "duration" => (1.0, "s".into()),
            _ => (1.0, String::new()),
        };
    }
    for act in INPUT_NAMES {
        match name.strip_prefix(act) {
            Some("_max") | Some("_dead_zone") => return plain(act),
            Some("_rate_max") => return per_second(plain(act)),
            _ => {}
        }
    }
    (1.0, String::new())
}

/// A word of a shell command as people type it: as it is when it is plain
/// (`loop3_peak=45deg`, `my-case.json`), else in single quotes (`'my case.json'`).
pub fn shell_word(s: &str) -> String {
    if s.chars()
        .all(|c| c.is_ascii_alphanumeric() || "-_./=+:,".contains(c))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// A table's columns in display units (`--units display`): each column `display` knows (a state,
/// an input, an actuator's own position) and each loop's `loopK_reference` and `loopK_error` (by
/// the loop's output, `loop_outputs[K-1]`) converted to deg, deg/s or rpm and named with its unit
/// (`psi [deg]`); time and the rest (shaft loads, sensitivities) stay SI under their own names.
/// Returns the new names; `rows` are converted in place.
pub fn to_display_units(
    names: &[String],
    rows: &mut [Vec<f64>],
    loop_outputs: &[String],
) -> Vec<String> {
    let of = |name: &str| -> (f64, &'static str) {
        let looped = name
            .strip_prefix("loop")
            .and_then(|r| r.split_once('_'))
            .filter(|(_, f)| *f == "reference" || *f == "error")
            .and_then(|(k, _)| k.parse::<usize>().ok())
            .and_then(|k| loop_outputs.get(k.wrapping_sub(1)));
        display(looped.map_or(name, |o| o.as_str()))
    };
    let conv: Vec<(f64, &str)> = names.iter().map(|n| of(n)).collect();
    for r in rows.iter_mut() {
        for (v, (f, _)) in r.iter_mut().zip(&conv) {
            *v *= *f;
        }
    }
    names
        .iter()
        .zip(&conv)
        .map(|(n, (f, u))| {
            if *f != 1.0 && !u.is_empty() {
                format!("{n} [{u}]")
            } else {
                n.clone()
            }
        })
        .collect()
}
