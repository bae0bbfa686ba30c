//! Multi-panel figures of the experiments: boxplots per scheme, coverage heatmaps with their
//! threshold iso-lines, and isometric 3D trajectories.

use std::path::Path;

use plotters::coord::Shift;
use plotters::coord::ranged1d::SegmentValue;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::{PALETTE, PlotError, both_sized, range, viridis};

/// Splits `root` into `rows × cols` cells, row-major, and returns the first `n`.
fn cells<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    n: usize,
    cols: usize,
) -> Vec<DrawingArea<DB, Shift>> {
    let cols = cols.clamp(1, n.max(1));
    let rows = n.div_ceil(cols).max(1);
    root.split_evenly((rows, cols))
        .into_iter()
        .take(n)
        .collect()
}

fn e(x: impl std::fmt::Display) -> String {
    x.to_string()
}

/// One panel of [`box_panels`]: a caption, the y axis (with unit) and one group of values
/// per box.
pub struct BoxPanel {
    /// Caption.
    pub title: String,
    /// y axis, with unit.
    pub y_label: String,
    /// `(name, values)` per box, left to right.
    pub groups: Vec<(String, Vec<f64>)>,
}

/// Tukey's box of `xs`: the quartiles (linear interpolation, as `plotters::data::Quartiles`),
/// and the whiskers at the most extreme values within 1.5 IQR of the box.
fn tukey(xs: &[f64]) -> Option<[f64; 5]> {
    let xs: Vec<f64> = xs.iter().copied().filter(|x| x.is_finite()).collect();
    if xs.is_empty() {
        return None;
    }
    let q = plotters::data::Quartiles::new(&xs);
    let [lo_fence, q1, med, q3, hi_fence] = q.values().map(f64::from);
    let lo = xs
        .iter()
        .copied()
        .filter(|&x| x >= lo_fence - 1e-9)
        .fold(f64::INFINITY, f64::min);
    let hi = xs
        .iter()
        .copied()
        .filter(|&x| x <= hi_fence + 1e-9)
        .fold(f64::NEG_INFINITY, f64::max);
    Some([lo.min(q1), q1, med, q3, hi.max(q3)])
}

/// Boxplots, one panel per [`BoxPanel`], `cols` panels a row: each box spans the quartiles,
/// with the median drawn thick and Tukey's whiskers; every value is drawn over it as a dot
/// (spread sideways so that equal values stay visible). Writes `base.png` and `base.svg`.
///
/// ```no_run
/// use hdnf_plot::{BoxPanel, box_panels};
/// let p = BoxPanel { title: "success".into(), y_label: "rate".into(), groups: vec![("a".into(), vec![0.9, 1.0, 0.95])] };
/// box_panels(std::path::Path::new("/tmp/boxes"), "distributions", &[p], 2).unwrap();
/// ```
pub fn box_panels(
    base: &Path,
    title: &str,
    panels: &[BoxPanel],
    cols: usize,
) -> Result<(), PlotError> {
    if panels.is_empty() || panels.iter().any(|p| p.groups.is_empty()) {
        return Err(PlotError::Empty(base.display().to_string()));
    }
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        title: &str,
        panels: &[BoxPanel],
        cols: usize,
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(e)?;
        let root = root.titled(title, ("sans-serif", 26)).map_err(e)?;
        for (area, p) in cells(&root, panels.len(), cols).iter().zip(panels) {
            let k = p.groups.len();
            let (lo, hi) = match range(p.groups.iter().flat_map(|g| g.1.iter().copied())) {
                Some((lo, hi)) if hi - lo > 1e-6 => (lo, hi),
                Some((lo, hi)) => (lo - 0.5, hi + 0.5),
                None => (0.0, 1.0),
            };
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 20))
                .margin(14)
                .x_label_area_size(34)
                .y_label_area_size(70)
                .build_cartesian_2d((0..k.saturating_sub(1)).into_segmented(), lo..hi)
                .map_err(e)?;
            let names: Vec<String> = p.groups.iter().map(|g| g.0.clone()).collect();
            chart
                .configure_mesh()
                .disable_x_mesh()
                .y_desc(&p.y_label)
                .x_labels(k)
                .x_label_formatter(&|v| match v {
                    SegmentValue::CenterOf(i) => names.get(*i).cloned().unwrap_or_default(),
                    _ => String::new(),
                })
                .label_style(("sans-serif", 14))
                .axis_desc_style(("sans-serif", 16))
                .light_line_style(RGBColor(240, 240, 240))
                .draw()
                .map_err(e)?;
            if p.groups.iter().all(|g| g.1.iter().all(|x| !x.is_finite())) {
                let (w, h) = area.dim_in_pixel();
                area.draw(&Text::new(
                    "no values",
                    (w as i32 / 2 - 30, h as i32 / 2),
                    ("sans-serif", 18),
                ))
                .map_err(e)?;
            }
            for (i, (_, xs)) in p.groups.iter().enumerate() {
                let c = PALETTE[i % PALETTE.len()];
                let Some([w_lo, q1, med, q3, w_hi]) = tukey(xs) else {
                    continue;
                };
                let (l, r) = (|| SegmentValue::Exact(i), || SegmentValue::Exact(i + 1));
                let mut body = Rectangle::new([(l(), q3), (r(), q1)], c.mix(0.25).filled());
                body.set_margin(0, 0, 14, 14);
                let mut edge = Rectangle::new([(l(), q3), (r(), q1)], c.stroke_width(2));
                edge.set_margin(0, 0, 14, 14);
                let mut median = Rectangle::new([(l(), med), (r(), med)], BLACK.stroke_width(3));
                median.set_margin(0, 0, 14, 14);
                chart.draw_series([body, edge, median]).map_err(e)?;
                let mid = || SegmentValue::CenterOf(i);
                chart
                    .draw_series([(w_lo, q1), (q3, w_hi)].map(|(a, b)| {
                        PathElement::new(vec![(mid(), a), (mid(), b)], c.stroke_width(2))
                    }))
                    .map_err(e)?;
                for w in [w_lo, w_hi] {
                    let mut cap = Rectangle::new([(l(), w), (r(), w)], c.stroke_width(2));
                    cap.set_margin(0, 0, 30, 30);
                    chart.draw_series([cap]).map_err(e)?;
                }
                // The dots, spread over ±10 px by their rank (a deterministic jitter).
                let n = xs.len().max(2) as f64;
                chart
                    .draw_series(xs.iter().enumerate().filter(|(_, x)| x.is_finite()).map(
                        |(j, &x)| {
                            let dx = ((j as f64 * 0.618_034).fract() * 2.0 - 1.0)
                                * 10.0
                                * (1.0 - 1.0 / n);
                            EmptyElement::at((mid(), x))
                                + Circle::new((dx.round() as i32, 0), 3, BLACK.mix(0.55).filled())
                        },
                    ))
                    .map_err(e)?;
            }
        }
        Ok(())
    }
    let cols = cols.clamp(1, panels.len());
    let size = (
        (cols as u32) * 900,
        (panels.len().div_ceil(cols) as u32) * 440 + 50,
    );
    both_sized(
        base,
        size,
        |r| draw(r, title, panels, cols),
        |r| draw(r, title, panels, cols),
    )
}

/// One panel of [`heatmap_panels`]: a SINR slice over the area, with what flies in it.
pub struct HeatPanel {
    /// Caption.
    pub title: String,
    /// The area `[W, H]`, m.
    pub extent_m: [f64; 2],
    /// The slice is `n × n` cells.
    pub n: usize,
    /// dB per cell, `[iy·n + ix]` at `((ix + ½)·W/n, (iy + ½)·H/n)`.
    pub values_db: Vec<f32>,
    /// The depot `[x, y]`, m.
    pub depot_m: [f64; 2],
    /// The stations `[x, y]`, m.
    pub stations_m: Vec<[f64; 2]>,
    /// The tasks `[x, y]`, m.
    pub tasks_m: Vec<[f64; 2]>,
    /// The routes (ground track), drawn thin, one colour each.
    pub routes_m: Vec<Vec<[f64; 2]>>,
    /// The stretches flown in outage, drawn thick in red.
    pub outage_paths_m: Vec<Vec<[f64; 2]>>,
}

/// The colour scale and the iso-lines of [`heatmap_panels`].
pub struct HeatScale {
    /// The colour bar spans `[lo_db, hi_db]` (values outside are clamped).
    pub lo_db: f64,
    /// See `lo_db`.
    pub hi_db: f64,
    /// Drawn as a solid red iso-line (the coverage threshold Γ_ctrl).
    pub boundary_db: f64,
    /// Drawn as a dashed blue iso-line (the backhaul threshold Γ_bh).
    pub dashed_db: f64,
    /// The colour bar's caption.
    pub label: String,
    /// The iso-lines' names in the key.
    pub boundary_name: String,
    /// See `boundary_name`.
    pub dashed_name: String,
}

/// The iso-lines of `values` (an `n × n` slice over `extent`) at `threshold`, as polylines
/// in metres. The marching squares come from the `contour` crate, whose rings close along the
/// edge of the grid; those closing stretches are no boundary and are dropped.
pub fn iso_lines(
    values: &[f32],
    n: usize,
    extent_m: [f64; 2],
    threshold: f64,
) -> Vec<Vec<(f64, f64)>> {
    if n < 2 || values.len() != n * n {
        return vec![];
    }
    let vals: Vec<f64> = values
        .iter()
        .map(|&v| if v.is_finite() { f64::from(v) } else { -1e9 })
        .collect();
    let (sx, sy) = (extent_m[0] / n as f64, extent_m[1] / n as f64);
    let Ok(lines) = contour::ContourBuilder::new(n, n, true)
        .x_step(sx)
        .y_step(sy)
        .lines(&vals, &[threshold])
    else {
        return vec![];
    };
    // The rings close through points on the area's border (the grid's outer edge), where no
    // genuine crossing lies: those lie between cell centres, half a cell inside at least.
    let outside = |x: f64, y: f64| {
        x <= 1e-6 || y <= 1e-6 || x >= extent_m[0] - 1e-6 || y >= extent_m[1] - 1e-6
    };
    let mut out = Vec::new();
    for line in &lines {
        for ls in &line.geometry().0 {
            let mut cur: Vec<(f64, f64)> = Vec::new();
            for w in ls.0.windows(2) {
                let (a, b) = (w[0], w[1]);
                if outside(a.x, a.y) && outside(b.x, b.y) {
                    if cur.len() > 1 {
                        out.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    continue;
                }
                if cur.is_empty() {
                    cur.push((a.x, a.y));
                }
                cur.push((b.x, b.y));
            }
            if cur.len() > 1 {
                out.push(cur);
            }
        }
    }
    out
}

/// Coverage heatmaps side by side, `cols` a row, on one colour scale, with a colour bar and a
/// key at the right: the slice, the coverage boundary (solid red) and the backhaul-threshold
/// line (dashed blue), the routes, the stretches flown in outage (thick red), the stations
/// (black triangles), the depot (square) and the tasks (crosses). Writes `base.png` and
/// `base.svg`. The raster is drawn as runs of equal colour (21 levels; the SVG's raster at half the slice's resolution), so the SVG stays small.
///
/// ```no_run
/// use hdnf_plot::{HeatPanel, HeatScale, heatmap_panels};
/// let p = HeatPanel { title: "a".into(), extent_m: [100.0, 100.0], n: 2, values_db: vec![0.0, 10.0, 20.0, 30.0],
///     depot_m: [0.0, 0.0], stations_m: vec![], tasks_m: vec![], routes_m: vec![], outage_paths_m: vec![] };
/// let s = HeatScale { lo_db: 0.0, hi_db: 30.0, boundary_db: 14.0, dashed_db: 12.0, label: "SINR (dB)".into(),
///     boundary_name: "14 dB".into(), dashed_name: "12 dB".into() };
/// heatmap_panels(std::path::Path::new("/tmp/heat"), "coverage", &[p], &s, 4).unwrap();
/// ```
pub fn heatmap_panels(
    base: &Path,
    title: &str,
    panels: &[HeatPanel],
    scale: &HeatScale,
    cols: usize,
) -> Result<(), PlotError> {
    if panels.is_empty()
        || panels
            .iter()
            .any(|p| p.n == 0 || p.values_db.len() != p.n * p.n)
    {
        return Err(PlotError::Empty(base.display().to_string()));
    }
    const LEVELS: f64 = 20.0;
    // `step`: the raster's cells are blocks of step × step slice cells (their mean).
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        title: &str,
        panels: &[HeatPanel],
        sc: &HeatScale,
        cols: usize,
        step: usize,
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(e)?;
        let root = root.titled(title, ("sans-serif", 26)).map_err(e)?;
        let (w, _) = root.dim_in_pixel();
        let (maps, side) = root.split_horizontally(w.saturating_sub(260));
        let span = (sc.hi_db - sc.lo_db).max(1e-9);
        let level = |v: f32| {
            ((f64::from(v) - sc.lo_db) / span * LEVELS)
                .round()
                .clamp(0.0, LEVELS)
        };
        for (area, p) in cells(&maps, panels.len(), cols).iter().zip(panels) {
            let [wm, hm] = p.extent_m;
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 18))
                .margin(8)
                .x_label_area_size(26)
                .y_label_area_size(46)
                .build_cartesian_2d(0.0..wm, 0.0..hm)
                .map_err(e)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(4)
                .y_labels(4)
                .x_label_formatter(&|x| format!("{:.0}", x))
                .y_label_formatter(&|y| format!("{:.0}", y))
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(e)?;
            let n = p.n;
            let step = step.max(1);
            let nb = n.div_ceil(step);
            let block = |bx: usize, by: usize| -> f32 {
                let (mut sum, mut k) = (0.0f32, 0.0f32);
                for iy in (by * step)..((by + 1) * step).min(n) {
                    for ix in (bx * step)..((bx + 1) * step).min(n) {
                        sum += p.values_db[iy * n + ix];
                        k += 1.0;
                    }
                }
                sum / k.max(1.0)
            };
            let (cw, ch) = (wm * step as f64 / n as f64, hm * step as f64 / n as f64);
            let mut rects = Vec::new();
            for by in 0..nb {
                let mut bx = 0;
                while bx < nb {
                    let lv = level(block(bx, by));
                    let start = bx;
                    while bx < nb && level(block(bx, by)) == lv {
                        bx += 1;
                    }
                    let (x1, y1) = ((bx as f64 * cw).min(wm), ((by + 1) as f64 * ch).min(hm));
                    rects.push(Rectangle::new(
                        [(start as f64 * cw, by as f64 * ch), (x1, y1)],
                        viridis(lv / LEVELS).filled(),
                    ));
                }
            }
            chart.draw_series(rects).map_err(e)?;
            for (k, r) in p.routes_m.iter().enumerate() {
                let c = PALETTE[k % PALETTE.len()];
                chart
                    .draw_series([PathElement::new(
                        r.iter().map(|q| (q[0], q[1])).collect::<Vec<_>>(),
                        WHITE.mix(0.8).stroke_width(3),
                    )])
                    .map_err(e)?;
                chart
                    .draw_series([PathElement::new(
                        r.iter().map(|q| (q[0], q[1])).collect::<Vec<_>>(),
                        c.stroke_width(1),
                    )])
                    .map_err(e)?;
            }
            for l in iso_lines(&p.values_db, n, p.extent_m, sc.dashed_db) {
                chart
                    .draw_series([DashedPathElement::new(
                        l,
                        6,
                        4,
                        RGBColor(30, 90, 255).stroke_width(2),
                    )])
                    .map_err(e)?;
            }
            for l in iso_lines(&p.values_db, n, p.extent_m, sc.boundary_db) {
                chart
                    .draw_series([PathElement::new(l, RED.stroke_width(2))])
                    .map_err(e)?;
            }
            for o in &p.outage_paths_m {
                let pts: Vec<(f64, f64)> = o.iter().map(|q| (q[0], q[1])).collect();
                chart
                    .draw_series([PathElement::new(pts.clone(), RED.stroke_width(4))])
                    .map_err(e)?;
                chart
                    .draw_series(pts.first().map(|&q| Circle::new(q, 3, RED.filled())))
                    .map_err(e)?;
            }
            chart
                .draw_series(
                    p.tasks_m
                        .iter()
                        .map(|q| Cross::new((q[0], q[1]), 4, WHITE.stroke_width(2))),
                )
                .map_err(e)?;
            chart
                .draw_series(
                    p.stations_m
                        .iter()
                        .map(|q| TriangleMarker::new((q[0], q[1]), 6, BLACK.filled())),
                )
                .map_err(e)?;
            chart
                .draw_series([EmptyElement::at((p.depot_m[0], p.depot_m[1]))
                    + Rectangle::new([(-6, -6), (6, 6)], WHITE.filled())
                    + Rectangle::new([(-6, -6), (6, 6)], BLACK.stroke_width(2))])
                .map_err(e)?;
        }
        // The colour bar, then the key.
        let (bar_area, key) = side.split_vertically(side.dim_in_pixel().1 / 2);
        let mut bar = ChartBuilder::on(&bar_area)
            .margin(20)
            .margin_left(10)
            .margin_right(150)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0f64..1.0, sc.lo_db..sc.hi_db)
            .map_err(e)?;
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(&sc.label)
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(e)?;
        let nb = 64;
        bar.draw_series((0..nb).map(|k| {
            let (y0, y1) = (
                sc.lo_db + span * k as f64 / nb as f64,
                sc.lo_db + span * (k + 1) as f64 / nb as f64,
            );
            Rectangle::new(
                [(0.0, y0), (1.0, y1)],
                viridis((k as f64 + 0.5) / nb as f64).filled(),
            )
        }))
        .map_err(e)?;
        let font = ("sans-serif", 14).into_font();
        let items: [(&str, u8); 6] = [
            (&sc.boundary_name, 0),
            (&sc.dashed_name, 1),
            ("flown in outage", 2),
            ("UAV-BS", 3),
            ("depot", 4),
            ("task", 5),
        ];
        for (row, (name, kind)) in items.iter().enumerate() {
            let y = 20 + 30 * row as i32;
            let (x0, x1) = (10, 44);
            match kind {
                0 => key
                    .draw(&PathElement::new(
                        vec![(x0, y), (x1, y)],
                        RED.stroke_width(2),
                    ))
                    .map_err(e)?,
                1 => key
                    .draw(&DashedPathElement::new(
                        vec![(x0, y), (x1, y)],
                        6,
                        4,
                        RGBColor(30, 90, 255).stroke_width(2),
                    ))
                    .map_err(e)?,
                2 => key
                    .draw(&PathElement::new(
                        vec![(x0, y), (x1, y)],
                        RED.stroke_width(4),
                    ))
                    .map_err(e)?,
                3 => key
                    .draw(&TriangleMarker::new((27, y), 6, BLACK.filled()))
                    .map_err(e)?,
                4 => key
                    .draw(&Rectangle::new(
                        [(21, y - 6), (33, y + 6)],
                        BLACK.stroke_width(2),
                    ))
                    .map_err(e)?,
                _ => key
                    .draw(&Cross::new((27, y), 4, BLACK.stroke_width(2)))
                    .map_err(e)?,
            }
            key.draw(&Text::new(name.to_string(), (52, y - 8), font.clone()))
                .map_err(e)?;
        }
        Ok(())
    }
    let cols = cols.clamp(1, panels.len());
    let size = (
        (cols as u32) * 440 + 260,
        (panels.len().div_ceil(cols) as u32) * 450 + 50,
    );
    // The SVG's raster is half the resolution of the PNG's, which keeps it near a megabyte.
    both_sized(
        base,
        size,
        |r| draw(r, title, panels, scale, cols, 2),
        |r| draw(r, title, panels, scale, cols, 1),
    )
}

/// One panel of [`isometric_panels`].
pub struct IsoPanel {
    /// Caption.
    pub title: String,
    /// The box `[W, H, z_max]`, m.
    pub extent_m: [f64; 3],
    /// The depot, m.
    pub depot_m: [f64; 3],
    /// The stations, m.
    pub stations_m: Vec<[f64; 3]>,
    /// The tasks (on the ground), m.
    pub tasks_m: Vec<[f64; 3]>,
    /// One 3D path per UAV, m.
    pub paths_m: Vec<Vec<[f64; 3]>>,
    /// The stretches flown in outage, m.
    pub outage_paths_m: Vec<Vec<[f64; 3]>>,
}

/// 3D trajectories in an isometric view (yaw 45°, pitch 35.3°), `cols` panels a row. Each
/// axis is scaled to the panel's cube, so altitude is exaggerated against the ground. Paths
/// are coloured per UAV, outage stretches thick red, stations black dots on a stem to the
/// ground, tasks crosses on the ground. Writes `base.png` and `base.svg`.
///
/// ```no_run
/// use hdnf_plot::{IsoPanel, isometric_panels};
/// let p = IsoPanel { title: "a".into(), extent_m: [100.0, 100.0, 50.0], depot_m: [0.0; 3], stations_m: vec![],
///     tasks_m: vec![], paths_m: vec![vec![[0.0, 0.0, 0.0], [0.0, 0.0, 30.0], [90.0, 90.0, 30.0]]], outage_paths_m: vec![] };
/// isometric_panels(std::path::Path::new("/tmp/iso"), "trajectories", &[p], 4).unwrap();
/// ```
pub fn isometric_panels(
    base: &Path,
    title: &str,
    panels: &[IsoPanel],
    cols: usize,
) -> Result<(), PlotError> {
    if panels.is_empty() {
        return Err(PlotError::Empty(base.display().to_string()));
    }
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        title: &str,
        panels: &[IsoPanel],
        cols: usize,
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(e)?;
        let root = root.titled(title, ("sans-serif", 26)).map_err(e)?;
        for (area, p) in cells(&root, panels.len(), cols).iter().zip(panels) {
            let [wm, hm, zm] = p.extent_m;
            // plotters' 3D frame: x to the right, y up, z into the page; ours (x, y, z) goes
            // to (x, z, y).
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 18))
                .margin(8)
                .build_cartesian_3d(0.0..wm, 0.0..zm, 0.0..hm)
                .map_err(e)?;
            chart.with_projection(|mut pb| {
                pb.yaw = -std::f64::consts::FRAC_PI_4;
                pb.pitch = (1.0f64 / 2f64.sqrt()).atan();
                pb.scale = 0.72;
                pb.into_matrix()
            });
            chart
                .configure_axes()
                .light_grid_style(RGBColor(235, 235, 235))
                .max_light_lines(2)
                .x_labels(3)
                .y_labels(3)
                .z_labels(3)
                .x_formatter(&|x| format!("{x:.0}"))
                .y_formatter(&|y| format!("{y:.0}"))
                .z_formatter(&|z| format!("{z:.0}"))
                .label_style(("sans-serif", 11))
                .draw()
                .map_err(e)?;
            let to3 = |q: &[f64; 3]| (q[0], q[2], q[1]);
            for q in &p.stations_m {
                chart
                    .draw_series([PathElement::new(
                        vec![(q[0], 0.0, q[1]), to3(q)],
                        RGBColor(150, 150, 150).stroke_width(1),
                    )])
                    .map_err(e)?;
            }
            for (k, path) in p.paths_m.iter().enumerate() {
                let c = PALETTE[k % PALETTE.len()];
                chart
                    .draw_series([PathElement::new(
                        path.iter().map(to3).collect::<Vec<_>>(),
                        c.stroke_width(2),
                    )])
                    .map_err(e)?;
            }
            for o in &p.outage_paths_m {
                chart
                    .draw_series([PathElement::new(
                        o.iter().map(to3).collect::<Vec<_>>(),
                        RED.stroke_width(4),
                    )])
                    .map_err(e)?;
            }
            chart
                .draw_series(
                    p.tasks_m
                        .iter()
                        .map(|q| Cross::new(to3(q), 3, BLACK.stroke_width(1))),
                )
                .map_err(e)?;
            chart
                .draw_series(
                    p.stations_m
                        .iter()
                        .map(|q| Circle::new(to3(q), 4, BLACK.filled())),
                )
                .map_err(e)?;
            chart
                .draw_series([EmptyElement::at(to3(&p.depot_m))
                    + Rectangle::new([(-5, -5), (5, 5)], BLACK.filled())])
                .map_err(e)?;
        }
        Ok(())
    }
    let cols = cols.clamp(1, panels.len());
    let size = (
        (cols as u32) * 460,
        (panels.len().div_ceil(cols) as u32) * 430 + 50,
    );
    both_sized(
        base,
        size,
        |r| draw(r, title, panels, cols),
        |r| draw(r, title, panels, cols),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tukey_whiskers_stop_at_the_data() {
        // Quartiles 2 and 4 (IQR 2): the fences are −1 and 7, so 100 is an outlier and the
        // upper whisker ends at 5, a value of the data.
        let b = tukey(&[1.0, 2.0, 3.0, 4.0, 5.0, 100.0, 3.0]).unwrap();
        assert_eq!(b[0], 1.0);
        assert_eq!(b[2], 3.0);
        assert_eq!(b[4], 5.0);
        assert!(tukey(&[f64::NAN]).is_none());
    }

    /// A cone of SINR around the centre: its iso-line at 10 dB is a circle of radius 40 m,
    /// and no stretch of it runs along the grid's edge.
    #[test]
    fn iso_lines_follow_the_threshold() {
        let n = 50;
        let v: Vec<f32> = (0..n * n)
            .map(|i| {
                let (x, y) = ((i % n) as f64 * 2.0 + 1.0, (i / n) as f64 * 2.0 + 1.0);
                (50.0 - ((x - 50.0).powi(2) + (y - 50.0).powi(2)).sqrt()) as f32
            })
            .collect();
        let lines = iso_lines(&v, n, [100.0, 100.0], 10.0);
        assert!(!lines.is_empty());
        for l in &lines {
            for &(x, y) in l {
                let r = ((x - 50.0).powi(2) + (y - 50.0).powi(2)).sqrt();
                assert!((r - 40.0).abs() < 1.5, "point ({x}, {y}) at r = {r}");
            }
        }
        // A field over the threshold everywhere has no boundary at all (the contour crate's
        // ring along the grid's edge is dropped).
        assert!(iso_lines(&vec![20.0; n * n], n, [100.0, 100.0], 10.0).is_empty());
    }
}
