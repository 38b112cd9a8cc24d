//! PNG plots of time histories, laid out like the paper's figures: one panel per quantity, the
//! required output against the achieved one, the actuators with their limits. Text is drawn with
//! an embedded font, so no system fonts or C libraries are needed.

use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("DejaVuSans.ttf");
static REGISTER: Once = Once::new();

pub use super::panel::{Line, Panel};

/// Width of the legend column right of each panel's plot [px].
const LEGEND_W: u32 = 150;

/// A tick label on an axis spanning `span`: as many decimals as a tenth of the span needs (so
/// neighbouring ticks differ), trailing zeros dropped: whole numbers print without decimals.
fn tick(v: f64, span: f64) -> String {
    let decimals = if span > 0.0 && span.is_finite() {
        (-(span / 10.0).log10()).ceil().clamp(0.0, 12.0) as usize
    } else {
        3
    };
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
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

/// `text` in lines of at most about `width` characters, broken at spaces.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match out.last_mut() {
            Some(l) if l.len() + 1 + word.len() <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => out.push(word.to_string()),
        }
    }
    out
}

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
    let (w, h) = ((560 + LEGEND_W) * columns as u32, 60 + 300 * rows as u32);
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
        let layout = panel.layout();
        let (styles, shade) =
            draw_panel(area, panel, &layout, t, (t0, t1), x_label).map_err(|e| err(&e))?;
        draw_off_scale(area, panel, &layout).map_err(|e| err(&e))?;
        draw_legend(area, panel, &layout, &styles, shade).map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// One panel's drawing area.
type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

fn fail(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// One panel: its axes, the shaded stretches at a limit, and its lines (the limits the layout
/// puts off scale left out). Returns each line's style and the shade, for the legend.
fn draw_panel(
    area: &Area,
    panel: &Panel,
    layout: &super::panel::Layout,
    t: &[f64],
    (t0, t1): (f64, f64),
    x_label: &str,
) -> Result<(Vec<ShapeStyle>, ShapeStyle), String> {
    // (The layout's range is padded already.)
    let (lo, hi) = (layout.lo, layout.hi);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 16))
        .margin(8)
        .margin_right(8 + LEGEND_W)
        .x_label_area_size(32)
        .y_label_area_size(64)
        .build_cartesian_2d(t0..t1.max(t0 + 1e-9), lo..hi)
        .map_err(fail)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label.as_str())
        .x_label_formatter(&|v| tick(*v, t1 - t0))
        .y_label_formatter(&|v| tick(*v, hi - lo))
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(fail)?;
    let shade = RGBColor(255, 160, 0).mix(0.18).filled();
    for &(a, b) in &panel.shaded {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(a.max(t0), lo), (b.min(t1), hi)],
                shade,
            )))
            .map_err(fail)?;
    }
    // Colours in the order the lines are given; the thick traces first, the thin
    // (requirements, limits) over them, so a requirement stays visible under its trace.
    let mut styles = Vec::new();
    let mut color_i = 0;
    for l in &panel.lines {
        styles.push(if l.secondary {
            RGBColor(60, 60, 60).stroke_width(1)
        } else {
            let c = COLORS[color_i % COLORS.len()];
            color_i += 1;
            c.stroke_width(2)
        });
    }
    let order = (0..panel.lines.len())
        .filter(|&i| !panel.lines[i].secondary)
        .chain((0..panel.lines.len()).filter(|&i| panel.lines[i].secondary));
    for i in order.filter(|i| !layout.off_scale.contains(i)) {
        let (l, style) = (&panel.lines[i], styles[i]);
        let pts: Vec<(f64, f64)> = t
            .iter()
            .zip(&l.values)
            .filter(|(_, v)| v.is_finite())
            .map(|(a, b)| (*a, *b))
            .collect();
        if l.is_markers() {
            let mark = RGBColor(214, 39, 40).stroke_width(2);
            chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 5, mark)))
                .map_err(fail)?;
        } else if l.is_crosses() {
            let mark = RGBColor(0, 0, 0).stroke_width(2);
            chart
                .draw_series(pts.into_iter().map(|p| Cross::new(p, 5, mark)))
                .map_err(fail)?;
        } else if layout.overlaps[i].is_some() {
            // Over an earlier line it runs on: dashed, so the one beneath shows through.
            chart
                .draw_series(DashedLineSeries::new(pts, 10, 8, style))
                .map_err(fail)?;
        } else {
            chart
                .draw_series(LineSeries::new(pts, style))
                .map_err(fail)?;
        }
    }
    Ok((styles, shade))
}

/// Limits too far from the curves to draw without flattening them: a mark at the edge they lie
/// beyond.
fn draw_off_scale(area: &Area, panel: &Panel, layout: &super::panel::Layout) -> Result<(), String> {
    let (lo, hi) = (layout.lo, layout.hi);
    let (_, ah) = area.dim_in_pixel();
    for (n, &i) in layout.off_scale.iter().enumerate() {
        let v = panel.lines[i]
            .values
            .iter()
            .copied()
            .find(|v| v.is_finite());
        let Some(v) = v else { continue };
        let above = v > hi;
        let text = format!(
            "{} limit {} (off scale)",
            if above { "\u{2191}" } else { "\u{2193}" },
            tick(v, (hi - lo).abs())
        );
        let y = if above {
            34 + 14 * n as i32
        } else {
            ah as i32 - 48 - 14 * n as i32
        };
        area.draw(&Text::new(
            text,
            (80, y),
            ("sans-serif", 12).into_font().color(&RGBColor(90, 90, 90)),
        ))
        .map_err(fail)?;
    }
    Ok(())
}

/// The legend in its own column, right of the plot: it covers no trace.
fn draw_legend(
    area: &Area,
    panel: &Panel,
    layout: &super::panel::Layout,
    styles: &[ShapeStyle],
    shade: ShapeStyle,
) -> Result<(), String> {
    let (aw, _) = area.dim_in_pixel();
    let x = aw as i32 - LEGEND_W as i32;
    let mut y = 40;
    // (label, style, 'o' circle / 'x' cross / '-' line)
    let mut entries: Vec<(String, ShapeStyle, char)> = panel
        .lines
        .iter()
        .zip(styles)
        .enumerate()
        .filter(|(i, (l, _))| {
            !l.label.is_empty()
                && l.label != "o"
                && l.label != "x"
                && !(l.limit && layout.off_scale.contains(i))
        })
        .map(|(i, (l, s))| {
            let kind = if l.is_markers() {
                'o'
            } else if l.is_crosses() {
                'x'
            } else {
                '-'
            };
            let mut text = if kind == '-' {
                l.label.clone()
            } else {
                l.label[2..].to_string()
            };
            if let Some(j) = layout.overlaps[i] {
                text = format!("{text} (dashed: on {})", panel.lines[j].label);
            }
            (text, *s, kind)
        })
        .collect();
    if !panel.shaded.is_empty() {
        entries.push(("at its limit".into(), shade, '-'));
    }
    for (text, style, kind) in entries {
        if kind == 'o' {
            area.draw(&Circle::new((x + 9, y), 4, style))
                .map_err(fail)?;
        } else if kind == 'x' {
            area.draw(&Cross::new(
                (x + 9, y),
                4,
                RGBColor(0, 0, 0).stroke_width(2),
            ))
            .map_err(fail)?;
        } else if style.filled {
            area.draw(&Rectangle::new([(x, y - 5), (x + 18, y + 5)], style))
                .map_err(fail)?;
        } else {
            area.draw(&PathElement::new(vec![(x, y), (x + 18, y)], style))
                .map_err(fail)?;
        }
        // Long labels wrap at the column's width (about 18 characters a line).
        for (j, line) in wrap(&text, 18).iter().enumerate() {
            area.draw(&Text::new(
                line.clone(),
                (x + 24, y - 7 + 14 * j as i32),
                ("sans-serif", 12),
            ))
            .map_err(fail)?;
            if j > 0 {
                y += 14;
            }
        }
        y += 20;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::tick;

    #[test]
    fn tick_labels_are_whole_where_they_can_be_and_distinct_where_they_cannot() {
        assert_eq!(tick(10.0, 60.0), "10");
        assert_eq!(tick(-0.0, 60.0), "0");
        assert_eq!(tick(2.5, 5.0), "2.5");
        // A narrow axis (1.999 .. 2.0005 m/s) keeps enough decimals to tell ticks apart.
        assert_eq!(tick(1.9995, 0.0015), "1.9995");
        assert_ne!(tick(1.9995, 0.0015), tick(2.0, 0.0015));
    }
}
