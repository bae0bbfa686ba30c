//! # hdnf-rrd: a planned HDNF mission as a Rerun recording
//!
//! [`record`] turns a scenario, its [`PlanResult`] and the deployer's intermediate deployments
//! (the `bs` of every [`PlanEvent::DeploySnapshot`], in order) into the bytes of a Rerun `.rrd`
//! file; [`save`] writes them to a file. Open one with the Rerun viewer (`rerun mission.rrd`, or
//! drag it onto the web viewer); `docs/RECORDING.md` describes what a reviewer sees.
//!
//! [`PlanEvent::DeploySnapshot`]: hdnf_core::plan::PlanEvent::DeploySnapshot
//!
//! ## Frames, units and timelines
//!
//! The world is the plan's: local ENU metres, x east, y north, z up, ground at z = 0, logged
//! under `/world` with `ViewCoordinates::RIGHT_HAND_Z_UP` (static). Two timelines:
//!
//! - [`DEPLOY_STEP`] (a sequence): step `i` < `n` shows `deploy_snapshots[i]`, step `n` (with
//!   `n = deploy_snapshots.len()`) the final, pruned deployment of the result;
//! - [`SIM_TIME`] (a duration, seconds from mission start): the flight of every delivery UAV,
//!   sampled at the simulation's 1 s slots, and the mission's events.
//!
//! Rerun's default timelines (`log_time`, `log_tick`) are not recorded in the mission data.
//!
//! The file also carries a blueprint (the default viewer layout): the 3D world on the left, the
//! SINR series over `/sinr`, and tabs with the event log (`/events`) and the summary on the
//! right; the time panel opens on `sim_time`, playing at [`PLAYBACK_SPEED`]× (`deploy_step` at 2
//! steps per second once selected).
//!
//! ## Entities
//!
//! The paths are in [`paths`]; `{id}` is `uavs[].id`.
//!
//! | entity | archetype | when | what |
//! |---|---|---|---|
//! | `/world` | `ViewCoordinates` | static | right-handed, Z up |
//! | `/world/area` | `LineStrips3D` | static | outline of `[0, W] × [0, H]` at z = 0 |
//! | `/world/depot` | `Points3D` | static | the depot, labelled `depot` |
//! | `/world/tasks` | `Points3D` | static | the tasks at z = 0, labelled `task {id}` |
//! | `/world/stations` | `Points3D` | `deploy_step` 0…n; final also `sim_time` 0 | UAV-BSs, labelled `BS {k}`; grey: no backhaul path to the depot |
//! | `/world/backhaul` | `LineStrips3D` | as `/world/stations` | backhaul links, one segment each (final: `deployment.links`) |
//! | `/world/stations_pruned` | `Points3D` | `deploy_step` n | stations removed by pruning |
//! | `/world/coverage` | `Mesh3D` | `deploy_step` n and `sim_time` 0 | ground SINR of the final deployment, K×K flat cells at z = 0 |
//! | `/world/deliveries` | `Points3D` | `sim_time` | tasks done so far: green delivered, magenta failed, grey unassigned |
//! | `/world/uavs/uav_{id}/path` | `LineStrips3D` | static | the whole flown path |
//! | `/world/uavs/uav_{id}/position` | `Points3D` | `sim_time`, every 1 s slot | the UAV, labelled `UAV {id}` |
//! | `/world/uavs/uav_{id}/trail` | `LineStrips3D` | `sim_time` | the path flown so far |
//! | `/sinr/uav_{id}` | `Scalars` | `sim_time`, every 1 s slot | C2 SINR `S`, dB |
//! | `/sinr/threshold` | `Scalars` | `sim_time` 0 and end | Γ_ctrl (`radio.ctrl_sinr_db`), dB |
//! | `/events/deploy` | `TextLog` | `deploy_step` | one line per step |
//! | `/events/plan` | `TextLog` | `sim_time` 0 | tasks Stage One left unassigned |
//! | `/events/uav_{id}` | `TextLog` | `sim_time` | departure, outage runs (`WARN`), deliveries (`INFO`, failures `ERROR`), return |
//! | `/summary` | `TextDocument` | static | `hdnf_core::plan::summary` |
//!
//! The SINR is recomputed here exactly as the simulation does: the best SINR over the C2
//! sources of the final deployment (`hdnf_core::backhaul::c2_sources`), at the trajectory
//! interpolated at t = 0, 1, …, ⌊t_end⌋ s; the outage entries of a UAV therefore add up to its
//! `outage_slots`. Slots strictly inside a stay (waiting for a window, serving) are not logged
//! again, since the viewer holds the last value. The coverage mesh uses the same sources, at
//! z = 0, with `K = min(sampling.grid_k, `[`COVERAGE_MAX_K`]`)`. The trail is the path's corners
//! passed so far plus the current position; past [`TRAIL_POINT_BUDGET`] vertices in all it is
//! logged every few slots instead of every slot. Delivery events are logged at `arrival_s`.
//!
//! ## Example
//!
//! ```no_run
//! use hdnf_core::plan::{self, PlanEvent};
//! let s = plan::example_scenario();
//! let deployer = hdnf_core::deploy::builtin("greedy3d").expect("built in");
//! let mut snapshots = Vec::new();
//! let r = plan::plan(&s, deployer.as_ref(), &Default::default(), &mut |e| {
//!     if let PlanEvent::DeploySnapshot { bs, .. } = e {
//!         snapshots.push(bs);
//!     }
//!     true
//! })?;
//! hdnf_rrd::save(std::path::Path::new("mission.rrd"), &s, &r, &snapshots)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use hdnf_core::backhaul;
use hdnf_core::channel::{Channel, lin_to_db};
use hdnf_core::plan::{PlanResult, UavOut};
use hdnf_core::scenario::{InputError, Scenario, Task, limits};
use hdnf_core::sim::Outcome;
/// The Rerun SDK (=0.36.3) under the paths of the `rerun` umbrella crate: `re_sdk`, with the
/// archetypes and components of `re_sdk_types` (see the workspace Cargo.toml for why not the
/// umbrella itself).
mod rerun {
    pub use re_sdk::*;
    pub use re_sdk_types::archetypes::*;
    pub use re_sdk_types::components;
    pub use re_sdk_types::components::{Color, Radius, TextLogLevel};
}

use rerun::components::MeshFaceRendering;
use rerun::{
    Color, LineStrips3D, Mesh3D, Points3D, Radius, RecordingStream, Scalars, SeriesLines,
    TextDocument, TextLog, TextLogLevel, ViewCoordinates,
};

mod mission;
mod style;
mod track;

use mission::log_mission;

use style::Rgb;

/// The Rerun application id of every recording.
pub const APPLICATION_ID: &str = "hdnf";

/// The sequence timeline of the deployment: one step per deployer snapshot, then the final set.
pub const DEPLOY_STEP: &str = "deploy_step";

/// The duration timeline of the mission, seconds from mission start.
pub const SIM_TIME: &str = "sim_time";

/// The first four bytes of every `.rrd` file (Rerun's `RRF2` FourCC).
pub const RRD_MAGIC: [u8; 4] = *b"RRF2";

/// Largest side K of the K×K ground coverage mesh.
pub const COVERAGE_MAX_K: usize = 100;

/// Latest trajectory time accepted, s (twice the scenario's time-window bound).
pub const MAX_SIM_TIME_S: f64 = 2.0 * limits::MAX_TIME_S;

/// Most trail vertices logged over all UAVs together; a UAV's trail is then logged every few
/// slots instead of every slot.
pub const TRAIL_POINT_BUDGET: usize = 400_000;

/// Playback speed of `sim_time` in the default layout (simulated seconds per second).
pub const PLAYBACK_SPEED: f64 = 20.0;

/// Lowest SINR written to a scalar series, dB (a point with no source at all is −∞).
pub const SINR_FLOOR_DB: f64 = -100.0;

/// The entity paths of a recording (see the crate docs for what each holds).
pub mod paths {
    /// `ViewCoordinates::RIGHT_HAND_Z_UP`, static.
    pub const WORLD: &str = "/world";
    /// Outline of the area at z = 0, static.
    pub const AREA: &str = "/world/area";
    /// The depot, static.
    pub const DEPOT: &str = "/world/depot";
    /// The tasks, labelled by id, static.
    pub const TASKS: &str = "/world/tasks";
    /// The UAV-BSs on `deploy_step` (the final set also at `sim_time` 0).
    pub const STATIONS: &str = "/world/stations";
    /// The backhaul links, as [`STATIONS`].
    pub const BACKHAUL: &str = "/world/backhaul";
    /// The stations removed by pruning, at the last `deploy_step`.
    pub const STATIONS_PRUNED: &str = "/world/stations_pruned";
    /// The ground coverage mesh of the final deployment.
    pub const COVERAGE: &str = "/world/coverage";
    /// Tasks delivered or failed so far, on `sim_time`.
    pub const DELIVERIES: &str = "/world/deliveries";
    /// Γ_ctrl as a scalar series, dB.
    pub const SINR_THRESHOLD: &str = "/sinr/threshold";
    /// One text line per deployment step.
    pub const DEPLOY_LOG: &str = "/events/deploy";
    /// Unassigned tasks, at `sim_time` 0.
    pub const PLAN_LOG: &str = "/events/plan";
    /// The plan's text summary, static.
    pub const SUMMARY: &str = "/summary";

    /// The whole flown path of UAV `id`, static.
    pub fn uav_path(id: usize) -> String {
        format!("/world/uavs/uav_{id}/path")
    }
    /// The position of UAV `id` on `sim_time`.
    pub fn uav_position(id: usize) -> String {
        format!("/world/uavs/uav_{id}/position")
    }
    /// The path UAV `id` has flown so far, on `sim_time`.
    pub fn uav_trail(id: usize) -> String {
        format!("/world/uavs/uav_{id}/trail")
    }
    /// The C2 SINR of UAV `id`, dB, on `sim_time`.
    pub fn uav_sinr(id: usize) -> String {
        format!("/sinr/uav_{id}")
    }
    /// The events of UAV `id`, on `sim_time`.
    pub fn uav_events(id: usize) -> String {
        format!("/events/uav_{id}")
    }
}

/// Why a recording could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RrdError {
    /// The scenario fails its own validation.
    #[error("invalid scenario: {0}")]
    Scenario(#[from] InputError),
    /// The result or the snapshots hold values that cannot be drawn (not finite, out of range).
    #[error("invalid plan result: {0}")]
    InvalidResult(String),
    /// The Rerun SDK refused to create the stream or to log a value.
    #[error("rerun: {0}")]
    Recording(#[from] rerun::RecordingStreamError),
    /// The recording could not be flushed.
    #[error("rerun flush: {0}")]
    Flush(#[from] rerun::sink::SinkFlushError),
    /// The recording could not be encoded as `.rrd`.
    #[error("rrd encoding: {0}")]
    Encode(#[from] rerun::external::re_log_encoding::EncodeError),
    /// The file could not be written.
    #[error("writing {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
}

/// Records a planned mission as the bytes of a Rerun `.rrd` file (they start with
/// [`RRD_MAGIC`]).
///
/// `s` is the scenario that was planned, `r` its result, and `deploy_snapshots` the stations
/// `[x, y, h]` (m) of every deployer snapshot in order (may be empty). Positions are in m, times
/// in s; see the crate docs for the entities and timelines. Fails when the scenario does not
/// validate, when a position or time is not finite, a time is negative, decreasing or past
/// [`MAX_SIM_TIME_S`], a backhaul link names a missing node, or two UAVs share an id.
pub fn record(
    s: &Scenario,
    r: &PlanResult,
    deploy_snapshots: &[Vec<[f64; 3]>],
) -> Result<Vec<u8>, RrdError> {
    check(s, r, deploy_snapshots)?;
    let (rec, storage) = rerun::RecordingStreamBuilder::new(APPLICATION_ID)
        .recording_name(format!(
            "HDNF mission: {:.0} m × {:.0} m, {} tasks, {} UAVs, deployer {}",
            s.area_m[0],
            s.area_m[1],
            s.tasks.len(),
            r.uavs.len(),
            r.models.deployer
        ))
        .enabled(true)
        .memory()?;
    rec.set_log_time_enabled(false);
    rec.set_log_tick_enabled(false);
    layout().send(&rec, rerun::blueprint::BlueprintActivation::default())?;
    let ctx = Ctx::new(s, r);
    log_world(&rec, &ctx)?;
    log_deployment(&rec, &ctx, deploy_snapshots)?;
    log_mission(&rec, &ctx)?;
    rec.reset_time();
    rec.flush_blocking()?;
    Ok(storage.drain_as_bytes()?)
}

/// [`record`]s the mission and writes the `.rrd` to `path` (replacing any file there).
pub fn save(
    path: &Path,
    s: &Scenario,
    r: &PlanResult,
    deploy_snapshots: &[Vec<[f64; 3]>],
) -> Result<(), RrdError> {
    let bytes = record(s, r, deploy_snapshots)?;
    std::fs::write(path, bytes).map_err(|source| RrdError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The default viewer layout: the 3D world on the left; the SINR series, the event log and the
/// summary on the right; the time panel on `sim_time`, played at [`PLAYBACK_SPEED`]× (and
/// `deploy_step` at 2 steps per second).
fn layout() -> rerun::blueprint::Blueprint {
    use rerun::blueprint::{
        Blueprint, Horizontal, Spatial3DView, Tabs, TextDocumentView, TextLogView, TimePanel,
        TimeSeriesView, Vertical,
    };
    Blueprint::new(
        Horizontal::new([
            Spatial3DView::new("mission (m, z up)")
                .with_origin(paths::WORLD)
                .into(),
            Vertical::new([
                TimeSeriesView::new("C2 SINR (dB)")
                    .with_origin("/sinr")
                    .into(),
                Tabs::new([
                    TextLogView::new("events").with_origin("/events").into(),
                    TextDocumentView::new("summary")
                        .with_origin(paths::SUMMARY)
                        .into(),
                ])
                .into(),
            ])
            .with_row_shares([0.55, 0.45])
            .into(),
        ])
        .with_column_shares([0.62, 0.38]),
    )
    .with_time_panel(
        TimePanel::new()
            .with_timeline(SIM_TIME)
            .with_playback_speed(PLAYBACK_SPEED)
            .with_fps(2.0),
    )
}

fn finite<const N: usize>(p: &[f64; N]) -> bool {
    p.iter().all(|v| v.is_finite())
}

fn check(s: &Scenario, r: &PlanResult, snaps: &[Vec<[f64; 3]>]) -> Result<(), RrdError> {
    s.validate()?;
    let bad = |what: String| Err(RrdError::InvalidResult(what));
    let d = &r.deployment;
    for (name, list) in [
        ("deployment.bs", &d.bs),
        ("deployment.pruned_bs", &d.pruned_bs),
    ] {
        if let Some(k) = list.iter().position(|q| !finite(q)) {
            return bad(format!("{name}[{k}] is not finite"));
        }
    }
    for (i, snap) in snaps.iter().enumerate() {
        if let Some(k) = snap.iter().position(|q| !finite(q)) {
            return bad(format!("deploy_snapshots[{i}][{k}] is not finite"));
        }
    }
    let nodes = d.bs.len() + 1;
    if let Some(k) = d.links.iter().position(|l| l[0] >= nodes || l[1] >= nodes) {
        return bad(format!(
            "deployment.links[{k}] names a node past the {nodes} of depot and stations"
        ));
    }
    let mut ids = std::collections::HashSet::new();
    for (u, uav) in r.uavs.iter().enumerate() {
        if !ids.insert(uav.id) {
            return bad(format!("uavs[{u}].id {} is used twice", uav.id));
        }
        let mut last_t = 0.0;
        for (k, p) in uav.trajectory.iter().enumerate() {
            if !finite(p) {
                return bad(format!("uavs[{u}].trajectory[{k}] is not finite"));
            }
            if p[3] < last_t || p[3] > MAX_SIM_TIME_S {
                return bad(format!(
                    "uavs[{u}].trajectory[{k}]: t = {} s is negative, decreasing or past {MAX_SIM_TIME_S} s",
                    p[3]
                ));
            }
            last_t = p[3];
        }
        for (k, dl) in uav.deliveries.iter().enumerate() {
            if !(dl.arrival_s.is_finite() && dl.drop_s.is_finite())
                || dl.arrival_s < 0.0
                || dl.arrival_s > MAX_SIM_TIME_S
            {
                return bad(format!(
                    "uavs[{u}].deliveries[{k}] has an arrival time out of [0, {MAX_SIM_TIME_S}] s"
                ));
            }
        }
    }
    Ok(())
}

/// What every logging step needs.
struct Ctx<'a> {
    s: &'a Scenario,
    r: &'a PlanResult,
    ch: Channel,
    /// C2 sources of the final deployment (what A* and the simulation used).
    sources: Vec<[f64; 3]>,
    gamma_db: f64,
    tasks: HashMap<u64, &'a Task>,
}

impl<'a> Ctx<'a> {
    fn new(s: &'a Scenario, r: &'a PlanResult) -> Ctx<'a> {
        let ch = Channel::new(s);
        let sources = backhaul::c2_sources(s, &ch, &r.deployment.bs);
        Ctx {
            s,
            r,
            ch,
            sources,
            gamma_db: s.radio.ctrl_sinr_db,
            tasks: s.tasks.iter().map(|t| (t.id, t)).collect(),
        }
    }

    /// `S` at `x` over the final C2 sources, dB.
    fn sinr_db(&self, x: [f64; 3]) -> f64 {
        lin_to_db(self.ch.best_sinr(&self.sources, x))
    }
}

fn color(c: Rgb) -> Color {
    Color::from_rgb(c[0], c[1], c[2])
}

fn ui(r: f32) -> Radius {
    Radius::new_ui_points(r)
}

fn info(text: String) -> TextLog {
    TextLog::new(text).with_level(TextLogLevel::INFO)
}

/// The static part: frame, area, depot, tasks, summary, every UAV's path and series styles.
fn log_world(rec: &RecordingStream, c: &Ctx<'_>) -> Result<(), RrdError> {
    let s = c.s;
    let [w, h] = s.area_m;
    rec.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP())?;
    rec.log_static(
        paths::AREA,
        &LineStrips3D::new([[
            [0.0, 0.0, 0.0],
            [w, 0.0, 0.0],
            [w, h, 0.0],
            [0.0, h, 0.0],
            [0.0, 0.0, 0.0],
        ]])
        .with_colors([color(style::AREA)])
        .with_radii([ui(style::R_LINE)]),
    )?;
    rec.log_static(
        paths::DEPOT,
        &Points3D::new([s.depot_m])
            .with_colors([color(style::DEPOT)])
            .with_radii([ui(style::R_DEPOT)])
            .with_labels(["depot"])
            .with_show_labels(true),
    )?;
    rec.log_static(
        paths::TASKS,
        &Points3D::new(s.tasks.iter().map(|t| [t.pos_m[0], t.pos_m[1], 0.0]))
            .with_colors([color(style::TASK)])
            .with_radii([ui(style::R_TASK)])
            .with_labels(s.tasks.iter().map(|t| format!("task {}", t.id)))
            .with_show_labels(true),
    )?;
    rec.log_static(
        paths::SUMMARY,
        &TextDocument::new(hdnf_core::plan::summary(s, c.r)),
    )?;
    for u in &c.r.uavs {
        let col = color(style::uav(u.id));
        let path: Vec<[f64; 3]> = track::corners(&u.trajectory)
            .iter()
            .map(|p| [p[0], p[1], p[2]])
            .collect();
        rec.log_static(
            paths::uav_path(u.id),
            &LineStrips3D::new([path])
                .with_colors([color(style::dim(style::uav(u.id)))])
                .with_radii([ui(style::R_PATH)]),
        )?;
        rec.log_static(
            paths::uav_position(u.id),
            &Points3D::update_fields()
                .with_colors([col])
                .with_radii([ui(style::R_UAV)])
                .with_labels([format!("UAV {}", u.id)])
                .with_show_labels(true),
        )?;
        rec.log_static(
            paths::uav_trail(u.id),
            &LineStrips3D::update_fields()
                .with_colors([col])
                .with_radii([ui(style::R_TRAIL)]),
        )?;
        rec.log_static(
            paths::uav_sinr(u.id),
            &SeriesLines::new()
                .with_names([format!("UAV {} S (dB)", u.id)])
                .with_colors([col])
                .with_widths([1.5]),
        )?;
    }
    rec.log_static(
        paths::SINR_THRESHOLD,
        &SeriesLines::new()
            .with_names([format!("Γ_ctrl = {} dB", c.gamma_db)])
            .with_colors([color(style::THRESHOLD)])
            .with_widths([1.0]),
    )?;
    Ok(())
}

/// Links `[i, j]` (0 = depot, k + 1 = station k) and per-station depot reachability.
fn backhaul_of(c: &Ctx<'_>, bs: &[[f64; 3]]) -> (Vec<[usize; 2]>, Vec<bool>) {
    let bh = backhaul::analyse(c.s, &c.ch, bs);
    let mut links = Vec::new();
    for i in 0..bh.adjacency.len() {
        for j in (i + 1)..bh.adjacency.len() {
            if bh.adjacency[i][j] {
                links.push([i, j]);
            }
        }
    }
    (links, bh.reaches_depot.into_iter().skip(1).collect())
}

/// Logs one deployment (stations and links) at the current time.
fn log_stations(
    rec: &RecordingStream,
    c: &Ctx<'_>,
    bs: &[[f64; 3]],
    links: &[[usize; 2]],
    reaches: &[bool],
) -> Result<(), RrdError> {
    let node = |i: usize| {
        if i == 0 {
            Some(c.s.depot_m)
        } else {
            bs.get(i - 1).copied()
        }
    };
    rec.log(
        paths::STATIONS,
        &Points3D::new(bs.iter().copied())
            .with_colors((0..bs.len()).map(|k| {
                color(if reaches.get(k).copied().unwrap_or(true) {
                    style::STATION
                } else {
                    style::STATION_CUT
                })
            }))
            .with_radii([ui(style::R_STATION)])
            .with_labels((0..bs.len()).map(|k| format!("BS {k}")))
            .with_show_labels(true),
    )?;
    let segments: Vec<[[f64; 3]; 2]> = links
        .iter()
        .filter_map(|l| Some([node(l[0])?, node(l[1])?]))
        .collect();
    rec.log(
        paths::BACKHAUL,
        &LineStrips3D::new(segments)
            .with_colors([color(style::BACKHAUL)])
            .with_radii([ui(style::R_LINE)]),
    )?;
    Ok(())
}

/// The ground coverage of the final deployment: K×K flat cells at z = 0 coloured by `S`.
fn coverage_mesh(c: &Ctx<'_>) -> (Mesh3D, usize) {
    let [w, h] = c.s.area_m;
    let k = c.s.sampling.grid_k.clamp(1, COVERAGE_MAX_K);
    let (dx, dy) = (w / k as f64, h / k as f64);
    let mut positions = Vec::with_capacity(4 * k * k);
    let mut colors = Vec::with_capacity(4 * k * k);
    let mut triangles = Vec::with_capacity(2 * k * k);
    let mut outage = 0;
    for j in 0..k {
        for i in 0..k {
            let (x0, y0) = (i as f64 * dx, j as f64 * dy);
            let db = c.sinr_db([x0 + 0.5 * dx, y0 + 0.5 * dy, 0.0]);
            if db.is_nan() || db < c.gamma_db {
                outage += 1;
            }
            let col = color(style::coverage(db, c.gamma_db));
            let v = positions.len() as u32;
            positions.extend([
                [x0, y0, 0.0],
                [x0 + dx, y0, 0.0],
                [x0 + dx, y0 + dy, 0.0],
                [x0, y0 + dy, 0.0],
            ]);
            colors.extend([col; 4]);
            triangles.extend([[v, v + 1, v + 2], [v, v + 2, v + 3]]);
        }
    }
    let n = positions.len();
    let mesh = Mesh3D::new(positions)
        .with_triangle_indices(triangles)
        .with_vertex_normals(std::iter::repeat_n([0.0f32, 0.0, 1.0], n))
        .with_vertex_colors(colors)
        .with_face_rendering(MeshFaceRendering::DoubleSided);
    (mesh, outage)
}

/// The `deploy_step` timeline, and the final deployment on `sim_time` 0.
fn log_deployment(
    rec: &RecordingStream,
    c: &Ctx<'_>,
    snaps: &[Vec<[f64; 3]>],
) -> Result<(), RrdError> {
    for (i, bs) in snaps.iter().enumerate() {
        rec.set_time_sequence(DEPLOY_STEP, i as i64);
        let (links, reaches) = backhaul_of(c, bs);
        log_stations(rec, c, bs, &links, &reaches)?;
        rec.log(
            paths::DEPLOY_LOG,
            &TextLog::new(format!(
                "step {i}: deployer snapshot, {} stations, {} backhaul links",
                bs.len(),
                links.len()
            ))
            .with_level(TextLogLevel::DEBUG),
        )?;
    }
    let d = &c.r.deployment;
    rec.set_time_sequence(DEPLOY_STEP, snaps.len() as i64);
    rec.set_duration_secs(SIM_TIME, 0.0);
    log_stations(rec, c, &d.bs, &d.links, &d.reaches_depot)?;
    let (mesh, outage_cells) = coverage_mesh(c);
    rec.log(paths::COVERAGE, &mesh)?;
    rec.disable_timeline(SIM_TIME);
    if !d.pruned_bs.is_empty() {
        rec.log(
            paths::STATIONS_PRUNED,
            &Points3D::new(d.pruned_bs.iter().copied())
                .with_colors([color(style::PRUNED)])
                .with_radii([ui(style::R_STATION)])
                .with_labels((0..d.pruned_bs.len()).map(|k| format!("pruned {k}"))),
        )?;
    }
    let k = c.s.sampling.grid_k.clamp(1, COVERAGE_MAX_K);
    rec.log(
        paths::DEPLOY_LOG,
        &info(format!(
            "step {}: final deployment, {} stations ({} placed, {} pruned), {} backhaul links; \
             ground coverage {:.1} % of {k}×{k} cells at S ≥ Γ_ctrl = {} dB",
            snaps.len(),
            d.bs.len(),
            d.initial_bs.len(),
            d.pruned_bs.len(),
            d.links.len(),
            100.0 * (1.0 - outage_cells as f64 / (k * k) as f64),
            c.gamma_db
        )),
    )?;
    rec.reset_time();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use hdnf_core::generator::{GenSpec, generate};

    fn small(ctrl_sinr_db: f64) -> (Scenario, PlanResult, Vec<Vec<[f64; 3]>>) {
        let mut s = generate(&GenSpec {
            area_m: 1500.0,
            tasks: 4,
            max_bs: 4,
            seed: 2,
        });
        s.sampling.grid_k = 30;
        s.radio.ctrl_sinr_db = ctrl_sinr_db;
        let d = hdnf_core::deploy::builtin("greedy3d").expect("greedy3d is built in");
        let mut snaps = Vec::new();
        let r = hdnf_core::plan::plan(&s, d.as_ref(), &Default::default(), &mut |e| {
            if let hdnf_core::plan::PlanEvent::DeploySnapshot { bs, .. } = e {
                snaps.push(bs);
            }
            true
        })
        .expect("the small scenario plans");
        (s, r, snaps)
    }

    /// The SINR recomputed here counts the simulation's outage slots, also when there are many.
    #[test]
    fn recomputed_outage_matches_the_plan() {
        for gamma in [14.0, 45.0] {
            let (s, r, _) = small(gamma);
            let c = Ctx::new(&s, &r);
            let mut total = 0;
            for u in &r.uavs {
                let sinr: Vec<f64> = track::slot_positions(&u.trajectory)
                    .into_iter()
                    .map(|p| c.sinr_db(p))
                    .collect();
                let n: usize = track::outage_runs(&sinr, c.gamma_db)
                    .iter()
                    .map(|x| x.slots)
                    .sum();
                assert_eq!(n, u.outage_slots, "UAV {} at Γ = {gamma} dB", u.id);
                total += n;
            }
            if gamma > 40.0 {
                assert!(total > 0, "a 45 dB threshold leaves some outage");
            }
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let (s, mut r, snaps) = small(14.0);
        let mut bad = r.clone();
        bad.deployment.links.push([0, r.deployment.bs.len() + 1]);
        assert!(matches!(
            record(&s, &bad, &snaps),
            Err(RrdError::InvalidResult(_))
        ));
        let mut bad_snaps = snaps.clone();
        bad_snaps.push(vec![[f64::NAN, 0.0, 100.0]]);
        assert!(matches!(
            record(&s, &r, &bad_snaps),
            Err(RrdError::InvalidResult(_))
        ));
        if let Some(u) = r.uavs.iter_mut().find(|u| u.trajectory.len() > 2) {
            u.trajectory[1][3] = -1.0;
            assert!(matches!(
                record(&s, &r, &snaps),
                Err(RrdError::InvalidResult(_))
            ));
        }
        let mut s2 = s.clone();
        s2.area_m = [-1.0, 10.0];
        assert!(matches!(
            record(&s2, &bad, &snaps),
            Err(RrdError::Scenario(_))
        ));
    }
}
