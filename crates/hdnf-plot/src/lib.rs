//! # hdnf-plot: figures as PNG and SVG
//!
//! Plain functions over numbers, drawn with plotters. Text uses the bundled DejaVu Sans
//! (`assets/`, its licence beside it) through ab_glyph, so a figure looks the same on every
//! machine and no system font is looked up.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

mod panels;
pub use panels::{
    BoxPanel, HeatPanel, HeatScale, IsoPanel, box_panels, heatmap_panels, isometric_panels,
};

/// Why a figure could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// plotters failed (a backend or a layout error).
    #[error("drawing {path}: {message}")]
    Draw {
        /// The file.
        path: String,
        /// What happened.
        message: String,
    },
    /// Nothing to draw.
    #[error("no data for {0}")]
    Empty(String),
}

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// A colour per series, distinguishable in print (Okabe–Ito).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 120, 120),
    RGBColor(0, 0, 0),
];

/// One line of a [`line_chart`]: its name, its points, and optionally a faint raw trace drawn
/// under it.
pub struct Series {
    /// Legend text.
    pub name: String,
    /// `(x, y)`.
    pub points: Vec<(f64, f64)>,
    /// Drawn first, thin and light.
    pub raw: Vec<(f64, f64)>,
}

/// Labels of a chart.
pub struct Labels<'a> {
    /// Caption.
    pub title: &'a str,
    /// x axis, with unit.
    pub x: &'a str,
    /// y axis, with unit.
    pub y: &'a str,
}

fn draw_err(path: &Path, e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// Writes `base.svg` and `base.png` (1000 × 600 px), drawn by `svg_f` and `png_f` (the same
/// drawing, once per backend).
pub fn both(
    base: &Path,
    svg_f: impl Fn(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), String>,
    png_f: impl Fn(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String>,
) -> Result<(), PlotError> {
    both_sized(base, (1000, 600), svg_f, png_f)
}

/// [`both`], at `size_px` (width, height).
pub fn both_sized(
    base: &Path,
    size_px: (u32, u32),
    svg_f: impl Fn(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), String>,
    png_f: impl Fn(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String>,
) -> Result<(), PlotError> {
    register_font();
    if let Some(dir) = base.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| draw_err(base, e))?;
    }
    let svg = base.with_extension("svg");
    {
        let root = SVGBackend::new(&svg, size_px).into_drawing_area();
        svg_f(&root).map_err(|e| draw_err(&svg, e))?;
        root.present().map_err(|e| draw_err(&svg, e))?;
    }
    let png = base.with_extension("png");
    {
        let root = BitMapBackend::new(&png, size_px).into_drawing_area();
        png_f(&root).map_err(|e| draw_err(&png, e))?;
        root.present().map_err(|e| draw_err(&png, e))?;
    }
    Ok(())
}

pub(crate) fn range(vals: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return None;
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    Some((lo - pad, hi + pad))
}

/// Lines over a shared x axis, with a legend. Writes `base.png` and `base.svg`.
///
/// ```no_run
/// use hdnf_plot::{Labels, Series, line_chart};
/// let s = Series { name: "a".into(), points: vec![(0.0, 1.0), (1.0, 2.0)], raw: vec![] };
/// line_chart(std::path::Path::new("/tmp/fig"), &[s], &Labels { title: "t", x: "x", y: "y" }).unwrap();
/// ```
pub fn line_chart(base: &Path, series: &[Series], labels: &Labels<'_>) -> Result<(), PlotError> {
    // The y range follows the lines, not the raw traces (whose spikes are clipped).
    let xs = range(
        series
            .iter()
            .flat_map(|s| s.points.iter().chain(&s.raw).map(|p| p.0)),
    );
    let ys = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let (Some(xr), Some(yr)) = (xs, ys) else {
        return Err(PlotError::Empty(base.display().to_string()));
    };
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        series: &[Series],
        labels: &Labels<'_>,
        xr: (f64, f64),
        yr: (f64, f64),
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root
            .titled(labels.title, ("sans-serif", 26))
            .map_err(|e| e.to_string())?;
        // The legend sits right of the plot, so that it covers no point: as wide as the
        // longest name (about 9 px a character at 16 px).
        let longest = series
            .iter()
            .map(|s| s.name.chars().count())
            .max()
            .unwrap_or(0) as u32;
        let legend_w = (longest * 9 + 60).min(root.dim_in_pixel().0 / 3);
        let (plot, legend) = root.split_horizontally(root.dim_in_pixel().0 - legend_w);
        let mut chart = ChartBuilder::on(&plot)
            .margin(16)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(|e| e.to_string())?;
        // Whole numbers on a wide axis (episodes, metres) need no decimals.
        let whole = xr.1 - xr.0 > 50.0;
        chart
            .configure_mesh()
            .x_desc(labels.x)
            .y_desc(labels.y)
            .x_label_formatter(&|x| {
                if whole {
                    format!("{x:.0}")
                } else {
                    format!("{x}")
                }
            })
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .light_line_style(RGBColor(245, 245, 245))
            .draw()
            .map_err(|e| e.to_string())?;
        for (k, s) in series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            // A few points each (one per configuration, say): mark them.
            if s.points.len() <= 30 {
                chart
                    .draw_series(s.points.iter().map(|&p| Circle::new(p, 4, c.filled())))
                    .map_err(|e| e.to_string())?;
            }
            if !s.raw.is_empty() {
                chart
                    .draw_series(LineSeries::new(
                        s.raw.iter().copied(),
                        c.mix(0.18).stroke_width(1),
                    ))
                    .map_err(|e| e.to_string())?;
            }
        }
        for (k, s) in series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            chart
                .draw_series(LineSeries::new(s.points.iter().copied(), c.stroke_width(3)))
                .map_err(|e| e.to_string())?;
        }
        for (k, s) in series.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            let y = 40 + 26 * k as i32;
            legend
                .draw(&PathElement::new(vec![(4, y), (30, y)], c.stroke_width(3)))
                .map_err(|e| e.to_string())?;
            legend
                .draw(&Text::new(s.name.clone(), (36, y - 9), ("sans-serif", 16)))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
    both(
        base,
        |r| draw(r, series, labels, xr, yr),
        |r| draw(r, series, labels, xr, yr),
    )
}

/// Vertical bars, one per `(name, value)`, with the value printed above each. Writes
/// `base.png` and `base.svg`.
pub fn bar_chart(
    base: &Path,
    bars: &[(String, f64)],
    labels: &Labels<'_>,
) -> Result<(), PlotError> {
    if bars.is_empty() {
        return Err(PlotError::Empty(base.display().to_string()));
    }
    let top = bars.iter().map(|b| b.1).fold(0.0f64, f64::max).max(1e-9) * 1.15;
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        bars: &[(String, f64)],
        labels: &Labels<'_>,
        top: f64,
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let n = bars.len();
        let names: Vec<String> = bars.iter().map(|b| b.0.clone()).collect();
        let mut chart = ChartBuilder::on(root)
            .caption(labels.title, ("sans-serif", 26))
            .margin(16)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), 0.0..top)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n)
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 {
                    names.get(i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .x_desc(labels.x)
            .y_desc(labels.y)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|e| e.to_string())?;
        for (k, (_, v)) in bars.iter().enumerate() {
            let c = PALETTE[k % PALETTE.len()];
            let x = k as f64;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.35, 0.0), (x + 0.35, *v)],
                    c.filled(),
                )))
                .map_err(|e| e.to_string())?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{v:.0}"),
                    (x - 0.12, *v + top * 0.02),
                    ("sans-serif", 16),
                )))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
    both(
        base,
        |r| draw(r, bars, labels, top),
        |r| draw(r, bars, labels, top),
    )
}

/// The trailing moving average of `ys` over `window` points.
///
/// ```
/// assert_eq!(hdnf_plot::moving_average(&[1.0, 3.0, 5.0], 2), vec![1.0, 2.0, 4.0]);
/// ```
pub fn moving_average(ys: &[f64], window: usize) -> Vec<f64> {
    let w = window.max(1);
    let mut out = Vec::with_capacity(ys.len());
    let mut sum = 0.0;
    for (i, y) in ys.iter().enumerate() {
        sum += y;
        if i >= w {
            sum -= ys[i - w];
        }
        out.push(sum / (i + 1).min(w) as f64);
    }
    out
}

/// One panel of [`graph_panels`]: a caption, node positions (any units; each panel is scaled
/// to fit) and edges as index pairs.
pub struct GraphPanel {
    /// Caption of the panel.
    pub title: String,
    /// `(x, y)` per node.
    pub nodes: Vec<(f64, f64)>,
    /// `(i, j)` per edge.
    pub edges: Vec<(usize, usize)>,
}

/// Graphs side by side, one panel each, with node 0 drawn as a square (the depot). Writes
/// `base.png` and `base.svg`.
///
/// ```no_run
/// use hdnf_plot::{GraphPanel, graph_panels};
/// let p = GraphPanel { title: "chain".into(), nodes: vec![(0.0, 0.0), (1.0, 0.0)], edges: vec![(0, 1)] };
/// graph_panels(std::path::Path::new("/tmp/graphs"), "topologies", &[p]).unwrap();
/// ```
pub fn graph_panels(base: &Path, title: &str, panels: &[GraphPanel]) -> Result<(), PlotError> {
    if panels.is_empty() || panels.iter().any(|p| p.nodes.is_empty()) {
        return Err(PlotError::Empty(base.display().to_string()));
    }
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        title: &str,
        panels: &[GraphPanel],
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root
            .titled(title, ("sans-serif", 26))
            .map_err(|e| e.to_string())?;
        for (area, p) in root.split_evenly((1, panels.len())).iter().zip(panels) {
            let xr = range(p.nodes.iter().map(|n| n.0)).unwrap_or((0.0, 1.0));
            let yr = range(p.nodes.iter().map(|n| n.1)).unwrap_or((0.0, 1.0));
            let pad = |r: (f64, f64)| {
                let w = (r.1 - r.0).max(1.0) * 0.15;
                (r.0 - w)..(r.1 + w)
            };
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 20))
                .margin(20)
                .build_cartesian_2d(pad(xr), pad(yr))
                .map_err(|e| e.to_string())?;
            for &(i, j) in &p.edges {
                if let (Some(a), Some(b)) = (p.nodes.get(i), p.nodes.get(j)) {
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![*a, *b],
                            RGBColor(60, 60, 60).stroke_width(2),
                        )))
                        .map_err(|e| e.to_string())?;
                }
            }
            for (k, n) in p.nodes.iter().enumerate() {
                if k == 0 {
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(*n)
                                + Rectangle::new([(-9, -9), (9, 9)], BLACK.filled()),
                        ))
                        .map_err(|e| e.to_string())?;
                } else {
                    chart
                        .draw_series(std::iter::once(Circle::new(*n, 9, PALETTE[0].filled())))
                        .map_err(|e| e.to_string())?;
                }
            }
        }
        Ok(())
    }
    both(base, |r| draw(r, title, panels), |r| draw(r, title, panels))
}

/// A perceptually ordered colour for `t` in [0, 1] (dark blue → green → yellow, close to
/// viridis, by linear interpolation between five of its stops).
pub fn viridis(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    } * (STOPS.len() - 1) as f64;
    let i = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A ternary plot: one coloured dot per point `(a, b, c, value)` with `a + b + c = 1`, the
/// corners named by `corners` (`a = 1`, `b = 1`, `c = 1`), and a colour bar for `value`. Writes
/// `base.png` and `base.svg`.
///
/// ```no_run
/// hdnf_plot::ternary(std::path::Path::new("/tmp/t"), "t", ["a", "b", "c"], "v", &[(1.0, 0.0, 0.0, 0.5)]).unwrap();
/// ```
pub fn ternary(
    base: &Path,
    title: &str,
    corners: [&str; 3],
    value: &str,
    points: &[(f64, f64, f64, f64)],
) -> Result<(), PlotError> {
    let Some((lo, hi)) = range(points.iter().map(|p| p.3)) else {
        return Err(PlotError::Empty(base.display().to_string()));
    };
    // Corner a at the lower left, b at the lower right, c at the top: a point sits at
    // (b + c/2, c·√3/2).
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        title: &str,
        corners: [&str; 3],
        value: &str,
        points: &[(f64, f64, f64, f64)],
        lo: f64,
        hi: f64,
    ) -> Result<(), String> {
        let h = 3f64.sqrt() / 2.0;
        let xy = |b: f64, c: f64| (b + c / 2.0, c * h);
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = root
            .titled(title, ("sans-serif", 26))
            .map_err(|e| e.to_string())?;
        let (left, right) = root.split_horizontally(820);
        let mut chart = ChartBuilder::on(&left)
            .margin(40)
            .build_cartesian_2d(-0.15f64..1.15, -0.12f64..1.0)
            .map_err(|e| e.to_string())?;
        let tri = vec![xy(0.0, 0.0), xy(1.0, 0.0), xy(0.0, 1.0), xy(0.0, 0.0)];
        chart
            .draw_series(std::iter::once(PathElement::new(
                tri,
                BLACK.stroke_width(2),
            )))
            .map_err(|e| e.to_string())?;
        let span = (hi - lo).max(1e-12);
        chart
            .draw_series(
                points.iter().map(|&(_, b, c, v)| {
                    Circle::new(xy(b, c), 11, viridis((v - lo) / span).filled())
                }),
            )
            .map_err(|e| e.to_string())?;
        let font = ("sans-serif", 18);
        for (pos, name) in [
            (xy(0.0, 0.0), corners[0]),
            (xy(1.0, 0.0), corners[1]),
            (xy(0.0, 1.0), corners[2]),
        ] {
            let (dx, dy) = if pos.1 > 0.5 {
                (-0.05, 0.06)
            } else if pos.0 < 0.5 {
                (-0.13, -0.05)
            } else {
                (0.0, -0.05)
            };
            chart
                .draw_series(std::iter::once(Text::new(
                    name.to_string(),
                    (pos.0 + dx, pos.1 + dy),
                    font,
                )))
                .map_err(|e| e.to_string())?;
        }
        // The colour bar.
        let mut bar = ChartBuilder::on(&right)
            .margin(40)
            .margin_left(10)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0f64..1.0, lo..hi)
            .map_err(|e| e.to_string())?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(value)
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()
            .map_err(|e| e.to_string())?;
        let n = 60;
        bar.draw_series((0..n).map(|k| {
            let (y0, y1) = (
                lo + span * k as f64 / n as f64,
                lo + span * (k + 1) as f64 / n as f64,
            );
            Rectangle::new(
                [(0.0, y0), (1.0, y1)],
                viridis((k as f64 + 0.5) / n as f64).filled(),
            )
        }))
        .map_err(|e| e.to_string())?;
        Ok(())
    }
    both(
        base,
        |r| draw(r, title, corners, value, points, lo, hi),
        |r| draw(r, title, corners, value, points, lo, hi),
    )
}
