//! The panels of a figure as data: a title, a y-axis label, lines over a shared abscissa and
//! intervals to shade. plot.rs draws them to PNG; the browser explorer draws the same panels
//! from their JSON.

use serde::Serialize;

/// One line of a panel.
#[derive(Clone, Debug, Serialize)]
pub struct Line {
    pub label: String,
    pub values: Vec<f64>,
    /// Drawn dashed-looking (thin, grey) when true: for limits and requirements.
    pub secondary: bool,
}

impl Line {
    /// Points marked by circles rather than joined (a label starting "o ", or just "o").
    pub fn is_markers(&self) -> bool {
        self.label == "o" || self.label.starts_with("o ")
    }
    /// Points marked by crosses (a label starting "x ", or just "x").
    pub fn is_crosses(&self) -> bool {
        self.label == "x" || self.label.starts_with("x ")
    }
}

/// One panel: a title, a y-axis label and its lines over a shared time axis, with intervals of
/// the abscissa to shade (an actuator's time at its limit).
#[derive(Clone, Debug, Default, Serialize)]
pub struct Panel {
    pub title: String,
    pub y_label: String,
    pub lines: Vec<Line>,
    pub shaded: Vec<(f64, f64)>,
}
