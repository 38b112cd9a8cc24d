//! The panels of a figure as data: a title, a y-axis label, lines over a shared abscissa and
//! intervals to shade. plot.rs draws them to PNG; the browser explorer draws the same panels
//! from their JSON.

use serde::{Serialize, Serializer};

/// One line of a panel.
#[derive(Clone, Debug, Serialize)]
pub struct Line {
    pub label: String,
    pub values: Vec<f64>,
    /// Drawn dashed-looking (thin, grey) when true: for limits and requirements.
    pub secondary: bool,
    /// An actuator's limit: drawn where it lies near the curves, marked at the panel's edge
    /// where drawing it would flatten them (see [`Panel::layout`]).
    pub limit: bool,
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
#[derive(Clone, Debug, Default)]
pub struct Panel {
    pub title: String,
    pub y_label: String,
    pub lines: Vec<Line>,
    pub shaded: Vec<(f64, f64)>,
    /// The narrowest span the vertical axis takes [the panel's unit] (see [`axis_floor`]): a
    /// loop error of 1e-4 m/s must not fill a speed panel as if the vehicle swung.
    pub min_span: f64,
}

/// How a panel is drawn, the same for the PNG and the browser: the vertical range, the limit
/// lines left off it (marked at the edge instead), and the lines drawn dashed because they run
/// on top of an earlier one.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Layout {
    pub lo: f64,
    pub hi: f64,
    /// Indices of limit lines too far from the curves to draw: marked at the top or bottom edge.
    pub off_scale: Vec<usize>,
    /// For each line: the earlier line it overlaps (drawn dashed over it, and said so in the
    /// legend), if any.
    pub overlaps: Vec<Option<usize>>,
}

/// The narrowest sensible axis span in display unit `unit`: about what a reader calls "no
/// change" (0.1 m/s, 1 deg, 10 rpm, 1 m); 0 (none) for other units.
pub fn axis_floor(unit: &str) -> f64 {
    match unit {
        "m/s" => 0.1,
        "deg" | "deg/s" => 1.0,
        "rpm" => 10.0,
        "m" => 1.0,
        "rad" | "rad/s" => 0.02,
        _ => 0.0,
    }
}

impl Panel {
    /// The panel's [`Layout`]. The range covers every line but the limits; a limit within one
    /// span of the curves (or of the axis floor) beyond them widens it and is drawn, a farther
    /// one is left off scale. Then the floor, then 8 % padding either side.
    pub fn layout(&self) -> Layout {
        let finite = |l: &Line| {
            l.values
                .iter()
                .copied()
                .filter(|v| v.is_finite())
                .collect::<Vec<_>>()
        };
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for l in self.lines.iter().filter(|l| !l.limit) {
            for v in finite(l) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        let mut off_scale = Vec::new();
        if lo.is_finite() {
            let reach = (hi - lo).max(self.min_span);
            let (dlo, dhi) = (lo, hi);
            for (i, l) in self.lines.iter().enumerate().filter(|(_, l)| l.limit) {
                let vals = finite(l);
                if vals.iter().all(|v| *v >= dlo - reach && *v <= dhi + reach) {
                    for v in vals {
                        lo = lo.min(v);
                        hi = hi.max(v);
                    }
                } else {
                    off_scale.push(i);
                }
            }
        } else {
            for l in &self.lines {
                for v in finite(l) {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        if hi - lo < self.min_span {
            let mid = 0.5 * (lo + hi);
            (lo, hi) = (mid - 0.5 * self.min_span, mid + 0.5 * self.min_span);
        }
        let pad = ((hi - lo) * 0.08).max(1e-9 * hi.abs().max(1.0)).max(1e-12);
        let (lo, hi) = (lo - pad, hi + pad);
        // A primary line overlaps an earlier one where two neighbouring points of both lie
        // within half a percent of the axis apart: drawn solid, the later would hide it.
        let near = 0.005 * (hi - lo);
        let overlaps = self
            .lines
            .iter()
            .enumerate()
            .map(|(j, lj)| {
                if lj.secondary {
                    return None;
                }
                (0..j).find(|&i| {
                    let li = &self.lines[i];
                    !li.secondary
                        && li
                            .values
                            .windows(2)
                            .zip(lj.values.windows(2))
                            .any(|(a, b)| (0..2).all(|k| (a[k] - b[k]).abs() <= near))
                })
            })
            .collect();
        Layout {
            lo,
            hi,
            off_scale,
            overlaps,
        }
    }
}

/// A panel as the browser gets it: its fields and its [`Layout`].
impl Serialize for Panel {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Out<'a> {
            title: &'a str,
            y_label: &'a str,
            lines: &'a [Line],
            shaded: &'a [(f64, f64)],
            layout: Layout,
        }
        Out {
            title: &self.title,
            y_label: &self.y_label,
            lines: &self.lines,
            shaded: &self.shaded,
            layout: self.layout(),
        }
        .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(label: &str, values: Vec<f64>, secondary: bool, limit: bool) -> Line {
        Line {
            label: label.into(),
            values,
            secondary,
            limit,
        }
    }

    #[test]
    fn an_axis_is_never_narrower_than_its_unit_s_floor() {
        // 1e-4 m/s of loop error on a 2 m/s run: the panel spans 0.1 m/s, not 8e-4.
        let p = Panel {
            lines: vec![line("u", vec![1.9992, 1.9996, 2.0], false, false)],
            min_span: axis_floor("m/s"),
            ..Panel::default()
        };
        let l = p.layout();
        assert!(l.hi - l.lo >= 0.1, "{l:?}");
        assert!(l.lo < 1.9992 && l.hi > 2.0);
    }

    #[test]
    fn far_limits_are_marked_not_drawn_and_near_ones_drawn() {
        let n = |v: f64| line("limit", vec![v; 3], true, true);
        let p = Panel {
            lines: vec![
                line("n", vec![800.0, 830.0, 815.0], false, false),
                n(1500.0),
                n(-1500.0),
            ],
            min_span: axis_floor("rpm"),
            ..Panel::default()
        };
        let l = p.layout();
        assert_eq!(l.off_scale, vec![1, 2]);
        assert!(l.hi - l.lo < 40.0, "the curve fills the panel: {l:?}");
        // A rudder at 18 deg: +20 is drawn, -20 (38 deg away, two spans) is not.
        let p = Panel {
            lines: vec![
                line("delta_r", vec![0.0, 18.0, 9.0], false, false),
                n(20.0),
                n(-20.0),
            ],
            min_span: axis_floor("deg"),
            ..Panel::default()
        };
        let l = p.layout();
        assert_eq!(l.off_scale, vec![2]);
        assert!(l.hi > 20.0 && l.lo > -5.0, "{l:?}");
    }

    #[test]
    fn a_line_on_top_of_an_earlier_one_is_flagged() {
        let p = Panel {
            lines: vec![
                line("u = 1", vec![11.0, 20.0, 20.0, 20.0], false, false),
                line("o", vec![f64::NAN, 20.0, 20.0, 20.0], true, false),
                line("u = 2", vec![4.0, 8.0, 20.0, 20.0], false, false),
                line("u = 3", vec![1.0, 2.0, 3.0, 4.0], false, false),
            ],
            ..Panel::default()
        };
        assert_eq!(p.layout().overlaps, vec![None, None, Some(0), None]);
    }
}
