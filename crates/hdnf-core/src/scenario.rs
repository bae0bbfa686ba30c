//! The scenario model (SPEC §2): serde types with the paper's Table I defaults, parsing that
//! names the offending field, and range validation with hard size limits.
//!
//! ```
//! let s = hdnf_core::scenario::Scenario::from_json(r#"{
//!     "area_m": [3000, 3000], "depot_m": [200, 100, 0],
//!     "tasks": [{"id": 0, "pos_m": [1520.5, 830.0], "payload_kg": 1.2, "window_s": [120, 2400]}]
//! }"#).unwrap();
//! assert_eq!(s.fleet.uavs, 7);
//! assert_eq!(s.radio.ctrl_sinr_db, 14.0);
//!
//! let err = hdnf_core::scenario::Scenario::from_json(r#"{
//!     "area_m": [3000, 3000], "depot_m": [200, 100, 0],
//!     "tasks": [{"id": 0, "pos_m": [1520.5, 830.0], "payload_kg": 1.2, "window_s": [2400, 120]}]
//! }"#).unwrap_err();
//! assert_eq!(err.errors[0].path, "tasks[0].window_s");
//! ```

use serde::{Deserialize, Serialize};

pub mod bounds;
#[cfg(feature = "openapi")]
mod schema;
mod validate;

/// Upper bounds that keep every plan bounded in time and memory. Documented in ARCHITECTURE.md.
pub mod limits {
    /// Largest side of the area, m.
    pub const MAX_AREA_M: f64 = 20_000.0;
    /// Most delivery tasks in one scenario.
    pub const MAX_TASKS: usize = 200;
    /// Most vertices of a drawn area or of a no-fly zone's outline (the simplicity check is
    /// quadratic in them).
    pub const MAX_POLYGON_VERTICES: usize = 256;
    /// Most no-fly zones.
    pub const MAX_NO_FLY: usize = 64;
    /// Most delivery UAVs.
    pub const MAX_UAVS: usize = 50;
    /// Most UAV base stations.
    pub const MAX_BS: usize = 64;
    /// Largest horizontal grid resolution K (K×K cells).
    pub const MAX_GRID_K: usize = 200;
    /// Smallest horizontal grid resolution K.
    pub const MIN_GRID_K: usize = 4;
    /// Most vertical sampling intervals M_v.
    pub const MAX_MV: usize = 100;
    /// Most corridor sampling intervals I_t.
    pub const MAX_CORRIDOR_DENSITY: usize = 200;
    /// Most altitude layers of the A* lattice (h_max / Δh + 1).
    pub const MAX_LAYERS: usize = 101;
    /// Most nodes of the A* lattice (K² × layers).
    pub const MAX_LATTICE_NODES: usize = 2_000_000;
    /// Highest UAV-BS altitude, m.
    pub const MAX_ALT_M: f64 = 2_000.0;
    /// Largest time-window bound, s (one week).
    pub const MAX_TIME_S: f64 = 604_800.0;
    /// Largest accepted body of a scenario document, bytes.
    pub const MAX_JSON_BYTES: usize = 1 << 20;
    /// Largest seed or task id: the largest signed 64-bit integer, what the OpenAPI
    /// document's `int64` promises.
    pub const MAX_INTEGER: u64 = i64::MAX as u64;
}

/// A whole scenario: the area, the depot (command centre), the tasks and the model settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// `[W, H]`: the area is `[0, W] × [0, H]`, m.
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::area_schema))]
    pub area_m: [f64; 2],
    /// Depot and command centre `[x, y, z]`, m; or give `depot_deg`.
    #[serde(default = "unset3")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::depot_schema))]
    pub depot_m: [f64; 3],
    /// The depot in WGS 84, `[lat, lon]` in degrees, on the ground (needs `geo_origin`):
    /// instead of `depot_m`, or beside it (then the two must agree within 1 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::deg_schema))]
    pub depot_deg: Option<[f64; 2]>,
    /// Delivery tasks.
    #[cfg_attr(feature = "openapi", schema(min_items = 1, max_items = 200))]
    pub tasks: Vec<Task>,
    /// Delivery UAVs.
    #[serde(default)]
    pub fleet: Fleet,
    /// UAV base stations.
    #[serde(default)]
    pub ecsn: Ecsn,
    /// Radio and channel model.
    #[serde(default)]
    pub radio: Radio,
    /// Sampling of the multi-layer C2 model and of the A* lattice.
    #[serde(default)]
    pub sampling: Sampling,
    /// Objective and reward weights.
    #[serde(default)]
    pub weights: Weights,
    /// Seed for every randomised step of the pipeline.
    #[serde(default)]
    #[cfg_attr(feature = "openapi", schema(maximum = 9_223_372_036_854_775_807_u64))]
    #[serde(deserialize_with = "crate::whole::u64")]
    pub seed: u64,
    /// Where the local frame sits on the Earth (SPEC §2): x east, y north, z up from this
    /// point. Without it, positions are metres only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geo_origin: Option<GeoOrigin>,
    /// A drawn disaster area inside `area_m` (SPEC §2), `[[x, y], ...]` in m: a simple polygon,
    /// closed or not. Tasks lie inside it and stations are placed inside it; flight outside it
    /// is allowed. Without it (and without `area_polygon_deg`) the area is the whole rectangle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::area_polygon_m_schema))]
    pub area_polygon_m: Option<Vec<[f64; 2]>>,
    /// The drawn area in WGS 84, `[[lat, lon], ...]` in degrees (needs `geo_origin`); instead
    /// of `area_polygon_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::polygon_deg_schema))]
    pub area_polygon_deg: Option<Vec<[f64; 2]>>,
    /// Closed airspaces (SPEC §2): no route enters one, no station is placed in one, no task
    /// lies in one.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    #[cfg_attr(feature = "openapi", schema(max_items = 64))]
    pub no_fly: Vec<NoFlyZone>,
}

/// One closed airspace: a prism over a simple polygon, from `floor_m` to `ceiling_m` (SPEC §2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct NoFlyZone {
    /// A name, unique among the zones (1 to 64 characters).
    #[cfg_attr(feature = "openapi", schema(min_length = 1, max_length = 64))]
    pub id: String,
    /// The outline `[[x, y], ...]`, m; or give `polygon_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::polygon_m_schema))]
    pub polygon_m: Option<Vec<[f64; 2]>>,
    /// The outline `[[lat, lon], ...]` in degrees (needs `geo_origin`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::polygon_deg_schema))]
    pub polygon_deg: Option<Vec<[f64; 2]>>,
    /// Bottom of the closed airspace, m above the ground.
    #[serde(default)]
    pub floor_m: f64,
    /// Top of the closed airspace, m above the ground (default: 2000 m, above any lattice).
    #[serde(default = "default_ceiling_m")]
    pub ceiling_m: f64,
}

/// A position not given in metres (filled from degrees by [`Scenario::resolve_degrees`]).
fn unset2() -> [f64; 2] {
    [f64::NAN; 2]
}

fn unset3() -> [f64; 3] {
    [f64::NAN, f64::NAN, 0.0]
}

/// How far a position given both ways may differ between its metres and its degrees, m.
pub const DEG_AGREEMENT_M: f64 = 1.0;

fn default_ceiling_m() -> f64 {
    limits::MAX_ALT_M
}

impl NoFlyZone {
    /// The outline in local metres: `polygon_m`, or `polygon_deg` through the scenario's
    /// `geo_origin` (`None` when neither can be had).
    pub fn outline_m(&self, s: &Scenario) -> Option<Vec<[f64; 2]>> {
        outline_m(s, self.polygon_m.as_deref(), self.polygon_deg.as_deref())
    }
}

fn outline_m(
    s: &Scenario,
    m: Option<&[[f64; 2]]>,
    deg: Option<&[[f64; 2]]>,
) -> Option<Vec<[f64; 2]>> {
    match (m, deg) {
        (Some(m), _) => Some(m.to_vec()),
        (None, Some(deg)) => {
            let g = crate::georef::Georef::of_scenario(s)?;
            Some(deg.iter().map(|&p| g.ground_xy(p)).collect())
        }
        (None, None) => None,
    }
}

/// The origin of the local ENU frame in WGS 84 (SPEC §2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct GeoOrigin {
    /// Latitude, degrees north.
    pub lat_deg: f64,
    /// Longitude, degrees east.
    pub lon_deg: f64,
    /// Height of `z = 0` above the WGS 84 ellipsoid, m.
    #[serde(default)]
    pub alt_m: f64,
}

/// One delivery task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// Unique id.
    #[cfg_attr(feature = "openapi", schema(maximum = 9_223_372_036_854_775_807_u64))]
    #[serde(deserialize_with = "crate::whole::u64")]
    pub id: u64,
    /// Ground position `[x, y]`, m; or give `pos_deg`.
    #[serde(default = "unset2")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::pos_schema))]
    pub pos_m: [f64; 2],
    /// The position in WGS 84, `[lat, lon]` in degrees (SPEC §2; needs `geo_origin`): instead
    /// of `pos_m`, or beside it (then the two must agree within 1 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::deg_schema))]
    pub pos_deg: Option<[f64; 2]>,
    /// Payload, kg.
    pub payload_kg: f64,
    /// Service window `[a, b]`: earliest and latest arrival, s from mission start.
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::window_schema))]
    pub window_s: [f64; 2],
}

/// How delivery energy is counted (SPEC §6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum EnergyModel {
    /// `E = η·Σ_legs len·(payload on board)`: the UAV drops each payload at its task.
    #[default]
    CarriedPayload,
    /// The paper's eq. 15 literally: `E = η·L·Σ w`.
    PaperLinear,
}

crate::names::named_enum!(EnergyModel { CarriedPayload => "carried_payload", PaperLinear => "paper_linear" });

/// How C2 sources interfere (SPEC §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum Interference {
    /// Every source on its own channel: SINR = P_rx / (N0·B).
    #[default]
    Orthogonal,
    /// The paper's eq. 7: every other source interferes.
    CoChannel,
}

crate::names::named_enum!(Interference { Orthogonal => "orthogonal", CoChannel => "co_channel" });

/// Delivery UAVs (the DPN).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(default, deny_unknown_fields)]
pub struct Fleet {
    /// Number of delivery UAVs.
    #[serde(deserialize_with = "crate::whole::usize")]
    pub uavs: usize,
    /// Flight speed, m/s.
    pub speed_mps: f64,
    /// Nominal cruise altitude of the corridor samples, m.
    pub cruise_alt_m: f64,
    /// Lowest altitude of horizontal flight, m.
    pub min_flight_alt_m: f64,
    /// Payload capacity per UAV, kg.
    pub max_payload_kg: f64,
    /// Battery budget per UAV, kJ.
    pub battery_kj: f64,
    /// Energy coefficient η, J/(m·kg).
    pub energy_j_per_m_kg: f64,
    /// Energy model.
    pub energy_model: EnergyModel,
    /// Service time at each task, s.
    pub service_s: f64,
}

impl Default for Fleet {
    fn default() -> Self {
        Fleet {
            uavs: 7,
            speed_mps: 20.0,
            cruise_alt_m: 100.0,
            min_flight_alt_m: 30.0,
            max_payload_kg: 15.0,
            battery_kj: 10_000.0,
            energy_j_per_m_kg: 500.0,
            energy_model: EnergyModel::CarriedPayload,
            service_s: 0.0,
        }
    }
}

/// UAV base stations (the ECSN).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(default, deny_unknown_fields)]
pub struct Ecsn {
    /// Most UAV-BSs a deployer may place.
    #[serde(deserialize_with = "crate::whole::usize")]
    pub max_bs: usize,
    /// `[h_min, h_max]`, m.
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::alt_schema))]
    pub alt_m: [f64; 2],
    /// Transmit power of every C2 source (stations and depot), dBm.
    pub tx_power_dbm: f64,
}

impl Default for Ecsn {
    fn default() -> Self {
        Ecsn {
            max_bs: 15,
            alt_m: [30.0, 200.0],
            tx_power_dbm: 23.0,
        }
    }
}

/// Radio and channel parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(default, deny_unknown_fields)]
pub struct Radio {
    /// Carrier, GHz.
    pub carrier_ghz: f64,
    /// Noise power spectral density, dBm/Hz.
    pub noise_dbm_per_hz: f64,
    /// Bandwidth, MHz.
    pub bandwidth_mhz: f64,
    /// C2 threshold Γ_ctrl, dB.
    pub ctrl_sinr_db: f64,
    /// Backhaul threshold Γ_bh, dB.
    pub backhaul_sinr_db: f64,
    /// Spectral-efficiency normalisation C_max, bit/s/Hz.
    pub c_max_bps_per_hz: f64,
    /// Mean excess loss of LoS links, dB.
    pub eta_los_db: f64,
    /// Mean excess loss of NLoS links, dB.
    pub eta_nlos_db: f64,
    /// Environment constant α of the LoS sigmoid.
    pub env_alpha: f64,
    /// Environment constant β of the LoS sigmoid.
    pub env_beta: f64,
    /// Interference model.
    pub interference: Interference,
    /// Count a station as a C2 source in A* and the simulation only if it reaches the depot.
    pub c2_end_to_end: bool,
}

impl Default for Radio {
    fn default() -> Self {
        Radio {
            carrier_ghz: 2.4,
            noise_dbm_per_hz: -174.0,
            bandwidth_mhz: 10.0,
            ctrl_sinr_db: 14.0,
            backhaul_sinr_db: 12.0,
            c_max_bps_per_hz: 8.0,
            eta_los_db: 1.0,
            eta_nlos_db: 20.0,
            env_alpha: 9.61,
            env_beta: 0.16,
            interference: Interference::Orthogonal,
            c2_end_to_end: true,
        }
    }
}

/// Sampling of the multi-layer C2 model (SPEC §5) and of the lattice (SPEC §10).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(default, deny_unknown_fields)]
pub struct Sampling {
    /// Vertical sampling interval Δh, also the lattice layer spacing, m.
    pub dh_m: f64,
    /// Number of vertical sampling intervals M_v.
    #[serde(deserialize_with = "crate::whole::usize")]
    pub mv: usize,
    /// Corridor sampling intervals I_t.
    #[serde(deserialize_with = "crate::whole::usize")]
    pub corridor_density: usize,
    /// Horizontal resolution K of the K×K grid.
    #[serde(deserialize_with = "crate::whole::usize")]
    pub grid_k: usize,
}

impl Default for Sampling {
    fn default() -> Self {
        Sampling {
            dh_m: 10.0,
            mv: 15,
            corridor_density: 20,
            grid_k: 100,
        }
    }
}

/// Objective, reward and pruning weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(default, deny_unknown_fields)]
pub struct Weights {
    /// `(ω_t, ω_v, ω_c)` of c_syn; they sum to 1.
    #[cfg_attr(feature = "openapi", schema(min_items = 3, max_items = 3))]
    pub phase: [f64; 3],
    /// `(γ_t, γ_v, γ_c)` of the coverage reward.
    #[cfg_attr(feature = "openapi", schema(min_items = 3, max_items = 3))]
    pub coverage_reward: [f64; 3],
    /// Target robustness λ_req of C_conn.
    pub lambda_req: f64,
    /// Flight-energy weight ω_e.
    pub omega_e: f64,
    /// Waiting-penalty weight ω_wait of Stage One.
    pub omega_wait: f64,
    /// Deployment-cost weight ω_d.
    pub omega_d: f64,
    /// Outage-penalty weight λ_out of A*.
    pub lambda_out: f64,
    /// Pruning tolerance ε on c_syn.
    pub prune_epsilon: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Weights {
            phase: [0.3, 0.3, 0.4],
            coverage_reward: [2.0, 2.0, 4.0],
            lambda_req: 0.5,
            omega_e: 1.0,
            omega_wait: 0.5,
            omega_d: 0.5,
            lambda_out: 1000.0,
            prune_epsilon: 0.01,
        }
    }
}

/// A deployment: UAV-BS positions `[x, y, h]`, m.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Deployment {
    /// Station positions `[x, y, h]`, m.
    #[cfg_attr(feature = "openapi", schema(schema_with = schema::positions_schema))]
    pub bs: Vec<[f64; 3]>,
}

/// One offending field.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct FieldError {
    /// The field path, as `tasks[3].window_s`.
    pub path: String,
    /// What is wrong with it.
    pub message: String,
}

impl FieldError {
    fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        FieldError {
            path: path.into(),
            message: message.into(),
        }
    }

    /// The path as an RFC 6901 JSON pointer (`/tasks/3/window_s`).
    pub fn pointer(&self) -> String {
        path_to_pointer(&self.path)
    }
}

impl std::fmt::Display for FieldError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

/// Converts `tasks[3].window_s` to `/tasks/3/window_s`.
pub fn path_to_pointer(path: &str) -> String {
    let mut out = String::new();
    for part in path.split('.').filter(|p| !p.is_empty()) {
        let mut rest = part;
        if let Some(i) = rest.find('[') {
            let (name, idx) = rest.split_at(i);
            if !name.is_empty() {
                out.push('/');
                out.push_str(&name.replace('~', "~0").replace('/', "~1"));
            }
            rest = idx;
            for ix in rest.split('[').filter(|s| !s.is_empty()) {
                out.push('/');
                out.push_str(ix.trim_end_matches(']'));
            }
        } else {
            out.push('/');
            out.push_str(&rest.replace('~', "~0").replace('/', "~1"));
        }
    }
    out
}

/// Why a document was refused: one or more offending fields.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}{}", errors.first().map(|e| e.to_string()).unwrap_or_default(), more(errors.len()))]
pub struct InputError {
    /// True when the document is not well-formed JSON (as opposed to invalid values).
    pub syntax: bool,
    /// Every offending field found, the first one first.
    pub errors: Vec<FieldError>,
}

fn more(n: usize) -> String {
    if n > 1 {
        format!(" (and {} more)", n - 1)
    } else {
        String::new()
    }
}

impl InputError {
    fn one(syntax: bool, e: FieldError) -> Self {
        InputError {
            syntax,
            errors: vec![e],
        }
    }
}

/// Parses any JSON document into `T`, naming the field path of the first error.
pub fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, InputError> {
    if text.len() > limits::MAX_JSON_BYTES {
        return Err(InputError::one(
            false,
            FieldError::new(
                "",
                format!("document is larger than {} bytes", limits::MAX_JSON_BYTES),
            ),
        ));
    }
    // Well-formedness first, so that malformed JSON is reported as such even where a typed
    // parse would stop earlier at a type mismatch.
    if let Err(e) = serde_json::from_str::<serde::de::IgnoredAny>(text) {
        return Err(InputError::one(true, FieldError::new("", e.to_string())));
    }
    let de = &mut serde_json::Deserializer::from_str(text);
    match serde_path_to_error::deserialize::<_, T>(de) {
        Ok(v) => Ok(v),
        Err(e) => {
            let path = e.path().to_string();
            let path = if path == "." { String::new() } else { path };
            // The document is well-formed (checked above): whatever the typed parse refuses
            // is a value's fault. A fixed-length array with too many items reads to serde as
            // "trailing characters".
            let inner = e.into_inner();
            let mut msg = strip_position(&inner.to_string());
            if msg == "trailing characters" {
                msg = "too many items: this array has a fixed length".into();
            }
            Err(InputError::one(false, FieldError::new(path, msg)))
        }
    }
}

/// `[lo, hi]` as a message writes it, `…, ∞]` for no upper bound.
fn interval(lo: f64, hi: f64) -> String {
    let lo = format!("[{lo}");
    let hi = if hi == f64::MAX {
        "∞]".to_string()
    } else {
        format!("{hi}]")
    };
    format!("{lo}, {hi}")
}

fn strip_position(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) if !msg.contains("EOF") => msg[..i].to_string(),
        _ => msg.to_string(),
    }
}

impl Scenario {
    /// Parses and validates a scenario document (positions in degrees resolved first).
    pub fn from_json(text: &str) -> Result<Scenario, InputError> {
        let mut s: Scenario = parse_json(text)?;
        s.resolve_degrees();
        s.validate()?;
        Ok(s)
    }

    /// Fills in `pos_m` and `depot_m` where only `pos_deg` or `depot_deg` was given, through
    /// `geo_origin` (SPEC §2); the degrees are kept. Without an origin nothing changes, and the
    /// validation names the field. Call it after deserialising and before validating.
    pub fn resolve_degrees(&mut self) {
        let Some(g) = crate::georef::Georef::of_scenario(self) else {
            return;
        };
        let ok = |d: &[f64; 2]| (-90.0..=90.0).contains(&d[0]) && (-180.0..=180.0).contains(&d[1]);
        if let Some(d) = self.depot_deg
            && ok(&d)
            && self.depot_m[..2].iter().all(|x| x.is_nan())
        {
            let [x, y] = g.ground_xy(d);
            self.depot_m = [x, y, self.depot_m[2]];
        }
        for t in &mut self.tasks {
            if let Some(d) = t.pos_deg
                && ok(&d)
                && t.pos_m.iter().all(|x| x.is_nan())
            {
                t.pos_m = g.ground_xy(d);
            }
        }
    }

    /// The drawn area in local metres (`area_polygon_m`, or `area_polygon_deg` through
    /// `geo_origin`); `None` for the whole rectangle.
    pub fn area_outline_m(&self) -> Option<Vec<[f64; 2]>> {
        let [w, h] = self.area_m;
        let ring = outline_m(
            self,
            self.area_polygon_m.as_deref(),
            self.area_polygon_deg.as_deref(),
        )?;
        // Into the rectangle (a vertex in degrees may miss it by a round trip's error).
        Some(
            ring.into_iter()
                .map(|p| [p[0].clamp(0.0, w.max(0.0)), p[1].clamp(0.0, h.max(0.0))])
                .collect(),
        )
    }

    /// h_max, the top of the A* lattice, m.
    pub fn h_max_m(&self) -> f64 {
        self.ecsn.alt_m[1]
    }
}

#[cfg(test)]
mod tests;
