//! # hdnf-wasm: the browser's bindings over `hdnf-core`
//!
//! Built with `cargo build --target wasm32-unknown-unknown` and `wasm-bindgen --target web`
//! (`scripts/build-web.sh`). Every function takes and returns JSON text and only converts
//! types: the model is `hdnf-core`'s, the same code the server and the CLI run.
//!
//! - [`evaluate`]: the CLI's `hdnf evaluate` (SPEC §12).
//! - [`validate_scenario`]: the server's validation, as `[{pointer, detail}]`.
//! - [`sinr_slice`]: the best C2 SINR on a grid at one altitude, for the heatmap.
//! - [`Replanner`]: fixed Stage One routes on stations that move
//!   (`hdnf_core::replan::Replanner`).
//! - [`Playback`]: the UAVs' positions and C2 SINR at a time, for the mission playback.
//! - [`resolve_degrees`]: positions given in degrees, in metres; [`outlines_m`]: the outlines
//!   in metres; [`crop_to_area`]: the
//!   rectangle cut down to the drawn area.
//! - [`to_wgs84`]: a local point in WGS 84, for the pointer's latitude and longitude. (The
//!   GeoJSON and QGroundControl files come from the service, which links `hdnf-geo`: in the
//!   page it would double the WASM.)

use hdnf_core::channel::Channel;
use hdnf_core::coverage;
use hdnf_core::replan::{self, ReplanError};
use hdnf_core::scenario::{Deployment, InputError, Scenario, parse_json};
use wasm_bindgen::prelude::*;

/// What a mission playback reads: `{"bs": [[x, y, h], ...], "trajectories": [[[x, y, z, t],
/// ...], ...]}` (m, s), the stations and each UAV's flown trajectory of the plan shown.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Flown {
    bs: Vec<[f64; 3]>,
    trajectories: Vec<Vec<[f64; 4]>>,
}

/// The mission played back: each UAV's position at a time on its flown trajectory (the
/// simulation's own interpolation, `hdnf_core::sim::position_at`) and its best C2 SINR there
/// (over the depot and the stations the backhaul joins to it, as the simulation counts them).
#[wasm_bindgen]
pub struct Playback {
    field: hdnf_core::c2::C2Field,
    trajectories: Vec<Vec<[f64; 4]>>,
}

#[wasm_bindgen]
impl Playback {
    /// A playback of `flown_json` (see [`Flown`]) on a scenario.
    #[wasm_bindgen(constructor)]
    pub fn new(scenario_json: &str, flown_json: &str) -> Result<Playback, JsError> {
        let s = scenario(scenario_json)?;
        let f: Flown = parse_json(flown_json).map_err(|e| input_error("flown", e))?;
        Ok(Playback {
            field: hdnf_core::c2::C2Field::new(&s, &f.bs),
            trajectories: f.trajectories,
        })
    }

    /// The time the last UAV lands, s.
    pub fn end_s(&self) -> f64 {
        self.trajectories
            .iter()
            .filter_map(|t| t.last().map(|p| p[3]))
            .fold(0.0, f64::max)
    }

    /// Per UAV, `x, y, z` (m) and the SINR (dB) at `t_s` (`hdnf_core::sim::snapshot_at`);
    /// four NaNs for a UAV that does not fly.
    pub fn at(&self, t_s: f64) -> Vec<f64> {
        hdnf_core::sim::snapshot_at(
            self.field.channel(),
            self.field.sources(),
            &self.trajectories,
            t_s,
        )
        .into_iter()
        .flat_map(|u| match u {
            Some((p, db)) => [p[0], p[1], p[2], db],
            None => [f64::NAN; 4],
        })
        .collect()
    }
}

/// The scenario with `pos_m` and `depot_m` filled in where only degrees were given
/// (`Scenario::resolve_degrees`), for the page to draw; unchanged without a `geo_origin`.
#[wasm_bindgen]
pub fn resolve_degrees(scenario_json: &str) -> Result<String, JsError> {
    let mut s = unvalidated(scenario_json)?;
    s.resolve_degrees();
    to_json(&s)
}

/// The drawn area's and each no-fly zone's outline in metres (those given in degrees through
/// `geo_origin`), for the page to draw: `{"area": [[x, y], ...] | null, "zones": [[[x, y], ...]
/// | null, ...]}`, the zones in their order.
#[wasm_bindgen]
pub fn outlines_m(scenario_json: &str) -> Result<String, JsError> {
    let s = unvalidated(scenario_json)?;
    let zones: Vec<Option<Vec<[f64; 2]>>> = s.no_fly.iter().map(|z| z.outline_m(&s)).collect();
    to_json(&serde_json::json!({ "area": s.area_outline_m(), "zones": zones }))
}

/// The scenario cut down to its drawn area's bounding box (`hdnf_core::airspace::crop_to_area`),
/// or unchanged when there is nothing to cut.
#[wasm_bindgen]
pub fn crop_to_area(scenario_json: &str) -> Result<String, JsError> {
    let s = unvalidated(scenario_json)?;
    to_json(&hdnf_core::airspace::crop_to_area(&s).unwrap_or(s))
}

/// `[lon_deg, lat_deg, height_m]` of the local point `(x, y, z)` (m) of a scenario with a
/// `geo_origin` (SPEC §2).
#[wasm_bindgen]
pub fn to_wgs84(scenario_json: &str, x: f64, y: f64, z: f64) -> Result<Vec<f64>, JsError> {
    let s = unvalidated(scenario_json)?;
    let g = hdnf_core::georef::Georef::of_scenario(&s)
        .ok_or_else(|| JsError::new("geo_origin: the scenario has no geo_origin"))?;
    Ok(g.to_wgs84([x, y, z]).to_vec())
}

fn input_error(what: &str, e: InputError) -> JsError {
    let first = e
        .errors
        .first()
        .map(|f| format!("{what}{}: {}", f.pointer(), f.message))
        .unwrap_or_else(|| format!("{what}: {e}"));
    JsError::new(&first)
}

fn replan_error(e: ReplanError) -> JsError {
    JsError::new(&e.to_string())
}

fn to_json<T: serde::Serialize>(v: &T) -> Result<String, JsError> {
    serde_json::to_string(v).map_err(|e| JsError::new(&format!("cannot encode the result: {e}")))
}

fn scenario(text: &str) -> Result<Scenario, JsError> {
    Scenario::from_json(text).map_err(|e| input_error("scenario", e))
}

/// A scenario as parsed, not yet validated (for conversions the page needs while it edits).
fn unvalidated(text: &str) -> Result<Scenario, JsError> {
    parse_json(text).map_err(|e| input_error("scenario", e))
}

fn stations(text: &str, s: &Scenario) -> Result<Vec<[f64; 3]>, JsError> {
    let d = Deployment {
        bs: parse_json(text).map_err(|e| input_error("bs", e))?,
    };
    d.validate(s).map_err(|e| input_error("", e))?;
    Ok(d.bs)
}

/// SPEC §12's coverage evaluation of `{"bs": [[x, y, h], ...]}` on a scenario: the same JSON
/// object as `hdnf evaluate`.
#[wasm_bindgen]
pub fn evaluate(scenario_json: &str, deployment_json: &str) -> Result<String, JsError> {
    let s = scenario(scenario_json)?;
    let d = Deployment::from_json(deployment_json, &s).map_err(|e| input_error("deployment", e))?;
    to_json(&coverage::evaluate(&s, &d.bs))
}

/// Validates a scenario as the server does: `[]`, or `[{"pointer", "detail"}, ...]` with RFC
/// 6901 pointers relative to the scenario.
#[wasm_bindgen]
pub fn validate_scenario(scenario_json: &str) -> String {
    #[derive(serde::Serialize)]
    struct Problem {
        pointer: String,
        detail: String,
    }
    let errors: Vec<Problem> = match Scenario::from_json(scenario_json) {
        Ok(_) => Vec::new(),
        Err(e) => e
            .errors
            .iter()
            .map(|f| Problem {
                pointer: f.pointer(),
                detail: f.message.clone(),
            })
            .collect(),
    };
    serde_json::to_string(&errors).unwrap_or_else(|_| "[]".into())
}

/// The best C2 SINR (dB) on an `n × n` grid at `alt_m` over the depot and the stations
/// (`[[x, y, h], ...]`) the backhaul joins to it: `value[iy·n + ix]` at the cell centres.
#[wasm_bindgen]
pub fn sinr_slice(
    scenario_json: &str,
    bs_json: &str,
    alt_m: f64,
    n: usize,
) -> Result<Vec<f32>, JsError> {
    let s = scenario(scenario_json)?;
    let bs = stations(bs_json, &s)?;
    let ch = Channel::new(&s);
    let sources = hdnf_core::backhaul::c2_sources(&s, &ch, &bs);
    Ok(replan::sinr_slice_db(&s, &ch, &sources, alt_m, n))
}

/// The re-plan benchmark: replays a recorded session (`hdnf_core::replan::RecordedSession`,
/// as `crates/hdnf-core/benches/replan_session_5000m.json`) `rounds` times on fresh
/// [`Replanner`]s of the stations `bs_json` and routes `routes_json`, each step timed by `now`
/// (a JS function giving ms, `() => performance.now()`) as the page times a re-plan: the step
/// with its result as JSON, then the heatmap slice. Returns `[{"ms", "legs"}, ...]`, each
/// step's fastest time and the legs it re-planned (`RecordedSession::replay`). Chromium's
/// benchmark (`web/src/replanSession.ts`) and node's (`wasm-core/bench/session.mjs`) both run it.
#[wasm_bindgen]
pub fn replay_session(
    scenario_json: &str,
    bs_json: &str,
    routes_json: &str,
    session_json: &str,
    rounds: usize,
    now: &js_sys::Function,
) -> Result<String, JsError> {
    let s = scenario(scenario_json)?;
    let bs = stations(bs_json, &s)?;
    let routes: Vec<Vec<u64>> = parse_json(routes_json).map_err(|e| input_error("routes", e))?;
    let session: replan::RecordedSession =
        serde_json::from_str(session_json).map_err(|e| JsError::new(&format!("session: {e}")))?;
    let mut clock = || {
        now.call0(&JsValue::NULL)
            .ok()
            .and_then(|v| v.as_f64())
            .unwrap_or(f64::NAN)
    };
    let times = session
        .replay(
            rounds,
            &mut || replan::Replanner::new(&s, &bs, &routes),
            &mut |r| {
                std::hint::black_box(serde_json::to_string(r).ok());
            },
            &mut clock,
        )
        .map_err(replan_error)?;
    to_json(&times)
}

/// Fixed Stage One routes (task ids per UAV) on stations that the planner drags.
#[wasm_bindgen]
pub struct Replanner {
    inner: replan::Replanner,
}

#[wasm_bindgen]
impl Replanner {
    /// Plans every route on the stations `bs_json` (`[[x, y, h], ...]`); `routes_json` is
    /// `[[task id, ...], ...]`, as `result.uavs[i].tasks`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        scenario_json: &str,
        bs_json: &str,
        routes_json: &str,
    ) -> Result<Replanner, JsError> {
        let s = scenario(scenario_json)?;
        let bs = stations(bs_json, &s)?;
        let routes: Vec<Vec<u64>> =
            parse_json(routes_json).map_err(|e| input_error("routes", e))?;
        Ok(Replanner {
            inner: replan::Replanner::new(&s, &bs, &routes).map_err(replan_error)?,
        })
    }

    /// The current state: `{deployment: {bs, reaches_depot, links}, uavs, metrics, stats}`.
    pub fn result(&self) -> Result<String, JsError> {
        to_json(self.inner.result())
    }

    /// Moves station `i` (clamped into the area and `ecsn.alt_m`) and re-plans; returns
    /// [`Replanner::result`].
    pub fn move_station(&mut self, i: usize, x: f64, y: f64, h: f64) -> Result<String, JsError> {
        let r = self
            .inner
            .move_station(i, [x, y, h])
            .map_err(replan_error)?;
        to_json(r)
    }

    /// One step of a drag of station `i`: as [`Replanner::move_station`], with `S_max` of
    /// eq. 33 held from before the drag (`hdnf_core::replan::Replanner::drag_station`).
    pub fn drag_station(&mut self, i: usize, x: f64, y: f64, h: f64) -> Result<String, JsError> {
        let r = self
            .inner
            .drag_station(i, [x, y, h])
            .map_err(replan_error)?;
        to_json(r)
    }

    /// Ends a drag: `S_max` is computed again and, if it changed, every leg that asked for an
    /// open node re-planned, so the result is exact again.
    pub fn end_drag(&mut self) -> Result<String, JsError> {
        to_json(self.inner.end_drag())
    }

    /// [`sinr_slice`] for the current stations (each source's grid kept between calls).
    pub fn sinr_slice(&mut self, alt_m: f64, n: usize) -> Vec<f32> {
        self.inner.sinr_slice_db(alt_m, n)
    }
}
