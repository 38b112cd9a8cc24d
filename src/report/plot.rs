//! PNG plots of time histories, laid out like the paper's figures: one panel per quantity, the
//! required output against the achieved one, the actuators with their limits. Text is drawn with
//! an embedded font, so no system fonts or C libraries are needed.

use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// One line of a panel.
pub struct Line {
    pub label: String,
    pub values: Vec<f64>,
    /// Drawn dashed-looking (thin, grey) when true: for limits and requirements.
    pub secondary: bool,
}

impl Line {
    /// Points marked by circles rather than joined (`markers` in the label's legend too).
    pub fn is_markers(&self) -> bool {
        self.label.starts_with('o')
    }
}

/// One panel: a title, a y-axis label and its lines over a shared time axis.
pub struct Panel {
    pub title: String,
    pub y_label: String,
    pub lines: Vec<Line>,
}

const COLORS: [RGBColor; 7] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

/// Render `panels` over the shared abscissa `t` (labelled `x_label`) into a PNG at `path`, in
/// `columns` columns.
pub fn render(
    path: &Path,
    title: &str,
    x_label: &str,
    t: &[f64],
    panels: &[Panel],
    columns: usize,
) -> Result<(), String> {
    REGISTER.call_once(|| {
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let (w, h) = (560 * columns as u32, 60 + 300 * rows as u32);
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let root = BitMapBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root
        .titled(title, ("sans-serif", 22))
        .map_err(|e| err(&e))?;
    let areas = root.split_evenly((rows, columns));
    let t0 = t.iter().copied().fold(f64::INFINITY, f64::min);
    let t1 = t.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (t0, t1) = if t0.is_finite() { (t0, t1) } else { (0.0, 1.0) };
    for (panel, area) in panels.iter().zip(areas.iter()) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for l in &panel.lines {
            for v in l.values.iter().filter(|v| v.is_finite()) {
                lo = lo.min(*v);
                hi = hi.max(*v);
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        let pad = ((hi - lo) * 0.08).max(1e-9 * hi.abs().max(1.0)).max(1e-12);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(64)
            .build_cartesian_2d(t0..t1.max(t0 + 1e-9), (lo - pad)..(hi + pad))
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(panel.y_label.as_str())
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(|e| err(&e))?;
        let mut color_i = 0;
        for l in &panel.lines {
            let style: ShapeStyle = if l.secondary {
                RGBColor(120, 120, 120).stroke_width(1)
            } else {
                let c = COLORS[color_i % COLORS.len()];
                color_i += 1;
                c.stroke_width(2)
            };
            let pts: Vec<(f64, f64)> = t
                .iter()
                .zip(&l.values)
                .filter(|(_, v)| v.is_finite())
                .map(|(a, b)| (*a, *b))
                .collect();
            let series = if l.is_markers() {
                let mark = RGBColor(214, 39, 40).stroke_width(2);
                chart
                    .draw_series(pts.into_iter().map(|p| Circle::new(p, 5, mark)))
                    .map_err(|e| err(&e))?
            } else {
                chart
                    .draw_series(LineSeries::new(pts, style))
                    .map_err(|e| err(&e))?
            };
            if !l.label.is_empty() && l.label != "o" {
                let text = l.label.strip_prefix("o ").unwrap_or(&l.label).to_string();
                series
                    .label(text)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 12))
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
