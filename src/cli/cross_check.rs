//! The FMI Cross-Check layout beside an FMU (`<Model>.fmu`, `<Model>_ref.opt`, `<Model>_in.csv`,
//! `<Model>_ref.csv`): what `invsim simulate --cross-check` takes from it.

use std::path::{Path, PathBuf};

/// The run settings a cross-check folder gives for one FMU.
#[derive(Debug, Default, PartialEq)]
pub struct CrossCheck {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    pub tolerance: Option<f64>,
    pub input: Option<PathBuf>,
    pub outputs: Option<Vec<String>>,
}

impl CrossCheck {
    /// Read the files beside `fmu` (the options file is required, the others are optional).
    pub fn beside(fmu: &Path) -> Result<CrossCheck, String> {
        let stem = fmu
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let dir = fmu.parent().unwrap_or(Path::new("."));
        let opt = dir.join(format!("{stem}_ref.opt"));
        let text = std::fs::read_to_string(&opt).map_err(|e| {
            format!(
                "--cross-check: cannot read {} ({e}): expected the cross-check options file \
                 beside the FMU (lines 'StartTime, 0', 'StopTime, 10', 'StepSize, 0.01', \
                 'RelTol, 1e-4')",
                opt.display()
            )
        })?;
        let mut c = Self::parse_opt(&text).map_err(|m| format!("{}: {m}", opt.display()))?;
        let input = dir.join(format!("{stem}_in.csv"));
        if input.exists() {
            c.input = Some(input);
        }
        let reference = dir.join(format!("{stem}_ref.csv"));
        if let Ok(text) = std::fs::read_to_string(&reference) {
            let header = text.lines().next().unwrap_or_default();
            let names: Vec<String> = header
                .split(',')
                .skip(1)
                .map(|n| n.trim().trim_matches('"').to_string())
                .filter(|n| !n.is_empty())
                .collect();
            if !names.is_empty() {
                c.outputs = Some(names);
            }
        }
        Ok(c)
    }

    /// The options file: `Key, value` lines (StartTime, StopTime, StepSize, RelTol); a step of
    /// 0 means "the FMU's default".
    pub fn parse_opt(text: &str) -> Result<CrossCheck, String> {
        let mut c = CrossCheck::default();
        for (i, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            let (key, value) = line
                .split_once(',')
                .ok_or_else(|| format!("line {}: '{line}': expected 'Key, value'", i + 1))?;
            let v: f64 = value.trim().parse().map_err(|_| {
                format!(
                    "line {}: {} = '{}': expected a number",
                    i + 1,
                    key.trim(),
                    value.trim()
                )
            })?;
            if !v.is_finite() {
                return Err(format!(
                    "line {}: {} = {v}: expected a finite number",
                    i + 1,
                    key.trim()
                ));
            }
            match key.trim() {
                "StartTime" => c.start = Some(v),
                "StopTime" => c.stop = Some(v),
                "StepSize" => c.step = (v > 0.0).then_some(v),
                "RelTol" => c.tolerance = (v > 0.0).then_some(v),
                _ => {}
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_file_is_read_and_bad_lines_are_named() {
        let c = CrossCheck::parse_opt("StartTime, 0.0\nStopTime, 10\nStepSize, 0\nRelTol, 1e-4\n")
            .unwrap();
        assert_eq!(c.start, Some(0.0));
        assert_eq!(c.stop, Some(10.0));
        assert_eq!(c.step, None, "a step of 0 leaves the FMU's default");
        assert_eq!(c.tolerance, Some(1e-4));
        let e = CrossCheck::parse_opt("StartTime, 0\nStopTime, ten\n").unwrap_err();
        assert!(e.contains("line 2") && e.contains("'ten'"), "{e}");
        let e = CrossCheck::parse_opt("StopTime 10\n").unwrap_err();
        assert!(e.contains("expected 'Key, value'"), "{e}");
    }
}
