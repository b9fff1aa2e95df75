//! A small SVG writer for the experiment's figures: line charts with confidence bands, and panels
//! of outlines seen from above. Plain SVG 1.1 with inline attributes (no scripts, no CSS), so that
//! any viewer or converter shows the same picture.

use std::fmt::Write as _;

/// Colour-blind-safe palette (Okabe-Ito), in series order.
pub const PALETTE: [&str; 10] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#882255", "#999933", "#332288", "#777777",
];

pub fn colour(k: usize) -> &'static str {
    PALETTE[k % PALETTE.len()]
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// About five round tick values covering `[lo, hi]` (whole numbers only, with `integer`).
pub fn ticks(lo: f64, hi: f64, integer: bool) -> Vec<f64> {
    let span = (hi - lo).abs().max(1e-12);
    let raw = span / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    let mut step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * magnitude);
    if integer {
        step = step.max(1.0).round();
    }
    let mut out = Vec::new();
    let mut v = (lo / step).ceil() * step;
    while v <= hi + step * 1e-9 {
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        v += step;
    }
    out
}

fn label(v: f64) -> String {
    let text = format!("{v:.4}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" { "0".into() } else { text.into() }
}

/// A plotting area with axes: maps data to pixels.
struct Frame {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    x: (f64, f64),
    y: (f64, f64),
    x_integer: bool,
}

impl Frame {
    fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x.0) / (self.x.1 - self.x.0) * self.width
    }

    fn py(&self, y: f64) -> f64 {
        self.top + self.height - (y - self.y.0) / (self.y.1 - self.y.0) * self.height
    }

    fn axes(&self, s: &mut String, x_label: &str, y_label: &str) {
        let _ = writeln!(
            s,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#444" stroke-width="1"/>"##,
            self.left, self.top, self.width, self.height
        );
        for t in ticks(self.x.0, self.x.1, self.x_integer) {
            let x = self.px(t);
            let bottom = self.top + self.height;
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{bottom:.1}" stroke="#ddd" stroke-width="0.6"/><text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle" fill="#222">{}</text>"##,
                self.top,
                bottom + 15.0,
                label(t)
            );
        }
        for t in ticks(self.y.0, self.y.1, false) {
            let y = self.py(t);
            let right = self.left + self.width;
            let _ = writeln!(
                s,
                r##"<line x1="{:.1}" y1="{y:.1}" x2="{right:.1}" y2="{y:.1}" stroke="#ddd" stroke-width="0.6"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end" fill="#222">{}</text>"##,
                self.left,
                self.left - 6.0,
                y + 4.0,
                label(t)
            );
        }
        let _ = writeln!(
            s,
            r##"<text x="{:.1}" y="{:.1}" font-size="13" text-anchor="middle" fill="#222">{}</text>"##,
            self.left + self.width / 2.0,
            self.top + self.height + 36.0,
            escape(x_label)
        );
        let (cx, cy) = (self.left - 48.0, self.top + self.height / 2.0);
        let _ = writeln!(
            s,
            r##"<text x="{cx:.1}" y="{cy:.1}" font-size="13" text-anchor="middle" fill="#222" transform="rotate(-90 {cx:.1} {cy:.1})">{}</text>"##,
            escape(y_label)
        );
    }

    fn polyline(&self, s: &mut String, points: &[(f64, f64)], colour: &str, width: f64, dashed: bool, opacity: f64) {
        if points.is_empty() {
            return;
        }
        let mut d = String::new();
        for (k, (x, y)) in points.iter().enumerate() {
            let _ = write!(
                d,
                "{}{:.2},{:.2} ",
                if k == 0 { "M" } else { "L" },
                self.px(*x),
                self.py(*y)
            );
        }
        let dash = if dashed { r#" stroke-dasharray="6 4""# } else { "" };
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{colour}" stroke-width="{width}" stroke-opacity="{opacity}"{dash}/>"#,
            d.trim_end()
        );
    }
}

fn header(s: &mut String, width: f64, height: f64, title: &str) {
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="Helvetica, Arial, sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="{width}" height="{height}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r##"<text x="{:.1}" y="24" font-size="16" font-weight="bold" text-anchor="middle" fill="#111">{}</text>"##,
        width / 2.0,
        escape(title)
    );
}

/// The width a legend of these entries takes.
fn legend_width(entries: &[(String, String, bool)]) -> f64 {
    if entries.is_empty() {
        return 0.0;
    }
    let longest = entries.iter().map(|e| e.0.chars().count()).max().unwrap_or(0) as f64;
    40.0 + 6.8 * longest
}

/// A legend to the right of a frame.
fn legend(s: &mut String, f: &Frame, entries: &[(String, String, bool)]) {
    if entries.is_empty() {
        return;
    }
    let w = legend_width(entries);
    let h = 8.0 + 17.0 * entries.len() as f64;
    let x = f.left + f.width + 12.0;
    let y = f.top;
    let _ = writeln!(
        s,
        r##"<rect x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}" fill="white" fill-opacity="0.9" stroke="#999"/>"##
    );
    for (k, (name, colour, dashed)) in entries.iter().enumerate() {
        let ly = y + 14.0 + 17.0 * k as f64;
        let dash = if *dashed { r#" stroke-dasharray="6 4""# } else { "" };
        let _ = writeln!(
            s,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{colour}" stroke-width="2.5"{dash}/><text x="{:.1}" y="{:.1}" font-size="12" fill="#222">{}</text>"##,
            x + 6.0,
            ly - 4.0,
            x + 28.0,
            ly - 4.0,
            x + 34.0,
            ly,
            escape(name)
        );
    }
}

/// One line of a chart, with an optional band `(x, low, high)` drawn under it.
pub struct Series {
    pub name: String,
    pub colour: String,
    pub points: Vec<(f64, f64)>,
    pub band: Vec<(f64, f64, f64)>,
    pub dashed: bool,
    pub width: f64,
    /// Leave this series out of the legend.
    pub unlisted: bool,
}

impl Series {
    pub fn line(name: &str, colour: &str, points: Vec<(f64, f64)>) -> Series {
        Series {
            name: name.to_string(),
            colour: colour.to_string(),
            points,
            band: Vec::new(),
            dashed: false,
            width: 2.0,
            unlisted: false,
        }
    }
}

pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Fixed ranges; otherwise the data's, padded.
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    /// Ticks of the x axis at whole numbers (steps).
    pub x_integer: bool,
}

fn range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    let p = (hi - lo) * pad;
    (lo - p, hi + p)
}

impl Chart {
    pub fn render(&self, width: f64, height: f64) -> String {
        let mut s = String::new();
        header(&mut s, width, height, &self.title);
        let xs = self.series.iter().flat_map(|r| r.points.iter().map(|p| p.0));
        let ys = self.series.iter().flat_map(|r| {
            r.points
                .iter()
                .map(|p| p.1)
                .chain(r.band.iter().flat_map(|b| [b.1, b.2]))
        });
        let entries: Vec<(String, String, bool)> = self
            .series
            .iter()
            .filter(|r| !r.unlisted)
            .map(|r| (r.name.clone(), r.colour.clone(), r.dashed))
            .collect();
        let f = Frame {
            left: 72.0,
            top: 40.0,
            width: width - 72.0 - 24.0 - legend_width(&entries),
            height: height - 40.0 - 56.0,
            x: self.x_range.unwrap_or_else(|| range(xs, 0.0)),
            y: self.y_range.unwrap_or_else(|| range(ys, 0.05)),
            x_integer: self.x_integer,
        };
        f.axes(&mut s, &self.x_label, &self.y_label);
        for r in &self.series {
            if r.band.is_empty() {
                continue;
            }
            let mut d = String::new();
            for (k, (x, _, hi)) in r.band.iter().enumerate() {
                let _ = write!(d, "{}{:.2},{:.2} ", if k == 0 { "M" } else { "L" }, f.px(*x), f.py(*hi));
            }
            for (x, lo, _) in r.band.iter().rev() {
                let _ = write!(d, "L{:.2},{:.2} ", f.px(*x), f.py(*lo));
            }
            let _ = writeln!(
                s,
                r#"<path d="{}Z" fill="{}" fill-opacity="0.18" stroke="none"/>"#,
                d, r.colour
            );
        }
        for r in &self.series {
            f.polyline(&mut s, &r.points, &r.colour, r.width, r.dashed, 1.0);
        }
        legend(&mut s, &f, &entries);
        s.push_str("</svg>\n");
        s
    }
}

/// A closed outline or an open path in a panel.
pub struct Shape {
    pub points: Vec<(f64, f64)>,
    pub closed: bool,
    pub colour: String,
    pub width: f64,
    pub opacity: f64,
    pub dashed: bool,
    /// Mark every point with a dot.
    pub markers: bool,
}

pub struct Panel {
    pub title: String,
    pub shapes: Vec<Shape>,
}

/// Panels side by side with shared, equal-aspect axes; `legend` entries as (name, colour, dashed).
/// The axes span every point, or only `focus` (x range, y range) when given, the shapes clipped
/// to each panel.
pub fn panels(
    title: &str,
    x_label: &str,
    y_label: &str,
    panels: &[Panel],
    legend_entries: &[(String, String, bool)],
    focus: Option<((f64, f64), (f64, f64))>,
) -> String {
    let xs = panels
        .iter()
        .flat_map(|p| p.shapes.iter().flat_map(|s| s.points.iter().map(|q| q.0)));
    let ys = panels
        .iter()
        .flat_map(|p| p.shapes.iter().flat_map(|s| s.points.iter().map(|q| q.1)));
    let (mut x, mut y) = focus.unwrap_or_else(|| (range(xs, 0.05), range(ys, 0.05)));
    // Equal aspect: widen the narrower range.
    let (w, h) = (x.1 - x.0, y.1 - y.0);
    if w > h {
        let c = (y.0 + y.1) / 2.0;
        y = (c - w / 2.0, c + w / 2.0);
    } else {
        let c = (x.0 + x.1) / 2.0;
        x = (c - h / 2.0, c + h / 2.0);
    }
    let side = 230.0;
    let columns = panels.len().clamp(1, 4);
    let rows = panels.len().div_ceil(columns).max(1);
    let width = 80.0 + columns as f64 * (side + 30.0);
    let height = 50.0 + rows as f64 * (side + 80.0) + 30.0;
    let mut s = String::new();
    header(&mut s, width, height, title);
    for (k, p) in panels.iter().enumerate() {
        let (col, row) = (k % columns, k / columns);
        let f = Frame {
            left: 70.0 + col as f64 * (side + 30.0),
            top: 60.0 + row as f64 * (side + 80.0),
            width: side,
            height: side,
            x,
            y,
            x_integer: false,
        };
        f.axes(&mut s, x_label, if col == 0 { y_label } else { "" });
        let _ = writeln!(
            s,
            r##"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle" fill="#222">{}</text>"##,
            f.left + side / 2.0,
            f.top - 6.0,
            escape(&p.title)
        );
        let _ = writeln!(
            s,
            r#"<clipPath id="panel{k}"><rect x="{:.1}" y="{:.1}" width="{side:.1}" height="{side:.1}"/></clipPath><g clip-path="url(#panel{k})">"#,
            f.left, f.top
        );
        for shape in &p.shapes {
            let mut points = shape.points.clone();
            if shape.closed && !points.is_empty() {
                points.push(points[0]);
            }
            f.polyline(&mut s, &points, &shape.colour, shape.width, shape.dashed, shape.opacity);
            if shape.markers {
                for (px, py) in &shape.points {
                    let _ = writeln!(
                        s,
                        r#"<circle cx="{:.2}" cy="{:.2}" r="3.5" fill="{}"/>"#,
                        f.px(*px),
                        f.py(*py),
                        shape.colour
                    );
                }
            }
        }
        s.push_str("</g>\n");
    }
    if !legend_entries.is_empty() {
        let y0 = height - 16.0;
        let mut x0 = 70.0;
        for (name, colour, dashed) in legend_entries {
            let dash = if *dashed { r#" stroke-dasharray="6 4""# } else { "" };
            let _ = writeln!(
                s,
                r##"<line x1="{x0:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{colour}" stroke-width="2.5"{dash}/><text x="{:.1}" y="{y0:.1}" font-size="12" fill="#222">{}</text>"##,
                y0 - 4.0,
                x0 + 22.0,
                y0 - 4.0,
                x0 + 28.0,
                escape(name)
            );
            x0 += 40.0 + 7.0 * name.chars().count() as f64;
        }
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        let labels: Vec<String> = ticks(0.0, 1.0, false).into_iter().map(label).collect();
        assert_eq!(labels, ["0", "0.2", "0.4", "0.6", "0.8", "1"]);
        assert_eq!(ticks(0.0, 3.0, true), vec![0.0, 1.0, 2.0, 3.0]);
        let t = ticks(0.62, 0.83, false);
        assert!(t.len() >= 3 && t.len() <= 7, "{t:?}");
        assert!(t.iter().all(|v| *v >= 0.62 && *v <= 0.83));
    }
}
