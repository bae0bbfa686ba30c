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
    #[cfg_attr(feature = "openapi", schema(schema_with = area_schema))]
    pub area_m: [f64; 2],
    /// Depot and command centre `[x, y, z]`, m; or give `depot_deg`.
    #[serde(default = "unset3")]
    #[cfg_attr(feature = "openapi", schema(schema_with = depot_schema))]
    pub depot_m: [f64; 3],
    /// The depot in WGS 84, `[lat, lon]` in degrees, on the ground (needs `geo_origin`):
    /// instead of `depot_m`, or beside it (then the two must agree within 1 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = deg_schema))]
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
    pub seed: u64,
    /// Where the local frame sits on the Earth (SPEC §2): x east, y north, z up from this
    /// point. Without it, positions are metres only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geo_origin: Option<GeoOrigin>,
    /// A drawn disaster area inside `area_m` (SPEC §2), `[[x, y], ...]` in m: a simple polygon,
    /// closed or not. Tasks lie inside it and stations are placed inside it; flight outside it
    /// is allowed. Without it (and without `area_polygon_deg`) the area is the whole rectangle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = polygon_m_schema))]
    pub area_polygon_m: Option<Vec<[f64; 2]>>,
    /// The drawn area in WGS 84, `[[lat, lon], ...]` in degrees (needs `geo_origin`); instead
    /// of `area_polygon_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = polygon_deg_schema))]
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
    #[cfg_attr(feature = "openapi", schema(schema_with = polygon_m_schema))]
    pub polygon_m: Option<Vec<[f64; 2]>>,
    /// The outline `[[lat, lon], ...]` in degrees (needs `geo_origin`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = polygon_deg_schema))]
    pub polygon_deg: Option<Vec<[f64; 2]>>,
    /// Bottom of the closed airspace, m above the ground.
    #[serde(default)]
    #[cfg_attr(feature = "openapi", schema(minimum = 0.0, maximum = 2000.0))]
    pub floor_m: f64,
    /// Top of the closed airspace, m above the ground (default: 2000 m, above any lattice).
    #[serde(default = "default_ceiling_m")]
    #[cfg_attr(feature = "openapi", schema(minimum = 0.0, maximum = 2000.0))]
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
    #[cfg_attr(feature = "openapi", schema(minimum = -90.0, maximum = 90.0))]
    pub lat_deg: f64,
    /// Longitude, degrees east.
    #[cfg_attr(feature = "openapi", schema(minimum = -180.0, maximum = 180.0))]
    pub lon_deg: f64,
    /// Height of `z = 0` above the WGS 84 ellipsoid, m.
    #[serde(default)]
    #[cfg_attr(feature = "openapi", schema(minimum = -500.0, maximum = 9000.0))]
    pub alt_m: f64,
}

/// One delivery task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Task {
    /// Unique id.
    #[cfg_attr(feature = "openapi", schema(maximum = 9_223_372_036_854_775_807_u64))]
    pub id: u64,
    /// Ground position `[x, y]`, m; or give `pos_deg`.
    #[serde(default = "unset2")]
    #[cfg_attr(feature = "openapi", schema(schema_with = pos_schema))]
    pub pos_m: [f64; 2],
    /// The position in WGS 84, `[lat, lon]` in degrees (SPEC §2; needs `geo_origin`): instead
    /// of `pos_m`, or beside it (then the two must agree within 1 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(schema_with = deg_schema))]
    pub pos_deg: Option<[f64; 2]>,
    /// Payload, kg.
    pub payload_kg: f64,
    /// Service window `[a, b]`: earliest and latest arrival, s from mission start.
    #[cfg_attr(feature = "openapi", schema(schema_with = window_schema))]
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
    pub max_bs: usize,
    /// `[h_min, h_max]`, m.
    #[cfg_attr(feature = "openapi", schema(schema_with = alt_schema))]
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
    pub mv: usize,
    /// Corridor sampling intervals I_t.
    pub corridor_density: usize,
    /// Horizontal resolution K of the K×K grid.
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
    #[cfg_attr(feature = "openapi", schema(schema_with = positions_schema))]
    pub bs: Vec<[f64; 3]>,
}

/// `n` numbers in `[min, max]`, for the fixed-length arrays (utoipa states neither the length
/// nor the items' range of `[f64; N]`).
#[cfg(feature = "openapi")]
fn numbers_schema(n: usize, min: f64, max: f64, what: &str) -> utoipa::openapi::schema::Array {
    use utoipa::openapi::schema::{ArrayBuilder, KnownFormat, ObjectBuilder, SchemaFormat, Type};
    let number = ObjectBuilder::new()
        .schema_type(Type::Number)
        .format(Some(SchemaFormat::KnownFormat(KnownFormat::Double)))
        .minimum(Some(min))
        .maximum(Some(max));
    ArrayBuilder::new()
        .items(number)
        .min_items(Some(n))
        .max_items(Some(n))
        .description(Some(what))
        .build()
}

#[cfg(feature = "openapi")]
fn area_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        1.0,
        limits::MAX_AREA_M,
        "`[W, H]`: the area is `[0, W] × [0, H]`, m.",
    )
}

#[cfg(feature = "openapi")]
fn polygon_m_schema() -> utoipa::openapi::schema::Array {
    utoipa::openapi::schema::ArrayBuilder::new()
        .items(utoipa::openapi::RefOr::T(
            utoipa::openapi::schema::Schema::Array(numbers_schema(
                2,
                -limits::MAX_AREA_M,
                2.0 * limits::MAX_AREA_M,
                "`[x, y]`, m.",
            )),
        ))
        .min_items(Some(3))
        .max_items(Some(limits::MAX_POLYGON_VERTICES))
        .description(Some("A simple polygon `[[x, y], ...]`, m (closed or not)."))
        .build()
}

#[cfg(feature = "openapi")]
fn polygon_deg_schema() -> utoipa::openapi::schema::Array {
    utoipa::openapi::schema::ArrayBuilder::new()
        .items(utoipa::openapi::RefOr::T(utoipa::openapi::schema::Schema::Array(numbers_schema(
            2,
            -180.0,
            180.0,
            "`[lat, lon]`, degrees.",
        ))))
        .min_items(Some(3))
        .max_items(Some(limits::MAX_POLYGON_VERTICES))
        .description(Some(
            "A simple polygon `[[lat, lon], ...]` in WGS 84 degrees (closed or not); needs `geo_origin`.",
        ))
        .build()
}

#[cfg(feature = "openapi")]
fn deg_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        -180.0,
        180.0,
        "`[lat, lon]` in WGS 84 degrees; needs `geo_origin`.",
    )
}

#[cfg(feature = "openapi")]
fn depot_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        3,
        0.0,
        limits::MAX_AREA_M,
        "Depot and command centre `[x, y, z]`, m (inside the area, z at most `ecsn.alt_m[1]`).",
    )
}

#[cfg(feature = "openapi")]
fn pos_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        0.0,
        limits::MAX_AREA_M,
        "Ground position `[x, y]`, m, inside the area.",
    )
}

#[cfg(feature = "openapi")]
fn window_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        0.0,
        limits::MAX_TIME_S,
        "Service window `[a, b]`, `a ≤ b`: earliest and latest arrival, s from mission start.",
    )
}

#[cfg(feature = "openapi")]
fn alt_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(2, 0.0, limits::MAX_ALT_M, "`[h_min, h_max]`, m.")
}

/// The schema of [`Deployment::bs`]: at most [`limits::MAX_BS`] positions of exactly three
/// numbers (utoipa states neither for `Vec<[f64; 3]>`).
#[cfg(feature = "openapi")]
fn positions_schema() -> utoipa::openapi::schema::Array {
    use utoipa::openapi::schema::{ArrayBuilder, KnownFormat, ObjectBuilder, SchemaFormat, Type};
    let number = ObjectBuilder::new()
        .schema_type(Type::Number)
        .format(Some(SchemaFormat::KnownFormat(KnownFormat::Double)));
    let position = ArrayBuilder::new()
        .items(number)
        .min_items(Some(3))
        .max_items(Some(3));
    ArrayBuilder::new()
        .items(position)
        .max_items(Some(limits::MAX_BS))
        .description(Some("Station positions `[x, y, h]`, m."))
        .build()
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

/// `[lo, hi]` as a message writes it: `(0, …` for a bound of "above zero"
/// ([`f64::MIN_POSITIVE`]) and `…, ∞]` for no upper bound.
fn interval(lo: f64, hi: f64) -> String {
    let lo = if lo == f64::MIN_POSITIVE {
        "(0".to_string()
    } else {
        format!("[{lo}")
    };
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

    /// Checks every range and limit; returns all offending fields.
    pub fn validate(&self) -> Result<(), InputError> {
        let mut v = Validator::default();
        let [w, h] = self.area_m;
        v.range("area_m", &self.area_m, 1.0, limits::MAX_AREA_M);
        self.validate_degrees(&mut v);
        let depot_unset = self.depot_m[..2].iter().all(|x| x.is_nan());
        if depot_unset && self.depot_deg.is_none() {
            v.err(
                "depot_m",
                "missing: give depot_m, or depot_deg with geo_origin",
            );
        } else if !depot_unset {
            v.range("depot_m", &self.depot_m, 0.0, f64::MAX);
        }
        if v.ok_since_start() && !depot_unset {
            if self.depot_m[0] > w || self.depot_m[1] > h {
                v.err(
                    "depot_m",
                    format!("depot lies outside the area [0, {w}] × [0, {h}]"),
                );
            }
            if self.depot_m[2] > self.ecsn.alt_m[1].max(0.0) {
                v.err("depot_m", "depot altitude is above ecsn.alt_m[1]");
            }
        }
        if self.tasks.is_empty() {
            v.err("tasks", "at least one task is required");
        }
        if self.seed > limits::MAX_INTEGER {
            v.err("seed", format!("at most {}", limits::MAX_INTEGER));
        }
        if let Some(o) = &self.geo_origin {
            v.scalar("geo_origin.lat_deg", o.lat_deg, -90.0, 90.0);
            v.scalar("geo_origin.lon_deg", o.lon_deg, -180.0, 180.0);
            v.scalar("geo_origin.alt_m", o.alt_m, -500.0, 9000.0);
        }
        if self.tasks.len() > limits::MAX_TASKS {
            v.err(
                "tasks",
                format!(
                    "at most {} tasks are accepted, got {}",
                    limits::MAX_TASKS,
                    self.tasks.len()
                ),
            );
        }
        let mut seen = std::collections::HashMap::new();
        for (i, t) in self.tasks.iter().enumerate().take(limits::MAX_TASKS) {
            let p = |f: &str| format!("tasks[{i}].{f}");
            if let Some(j) = seen.insert(t.id, i) {
                v.err(p("id"), format!("id {} is used by tasks[{j}] too", t.id));
            }
            if t.id > limits::MAX_INTEGER {
                v.err(p("id"), format!("at most {}", limits::MAX_INTEGER));
            }
            if t.pos_m.iter().all(|x| x.is_nan()) {
                // Not given in metres: in degrees (checked above), or not at all.
                if t.pos_deg.is_none() {
                    v.err(
                        p("pos_m"),
                        "missing: give pos_m, or pos_deg with geo_origin",
                    );
                }
            } else if v.range(&p("pos_m"), &t.pos_m, 0.0, f64::MAX)
                && (t.pos_m[0] > w || t.pos_m[1] > h)
            {
                v.err(
                    p("pos_m"),
                    format!("task lies outside the area [0, {w}] × [0, {h}]"),
                );
            }
            if v.scalar(&p("payload_kg"), t.payload_kg, f64::MIN_POSITIVE, f64::MAX)
                && t.payload_kg > self.fleet.max_payload_kg
            {
                v.err(
                    p("payload_kg"),
                    format!(
                        "payload exceeds fleet.max_payload_kg = {}",
                        self.fleet.max_payload_kg
                    ),
                );
            }
            if v.range(&p("window_s"), &t.window_s, 0.0, limits::MAX_TIME_S)
                && t.window_s[0] > t.window_s[1]
            {
                v.err(
                    p("window_s"),
                    format!("window [{}, {}] has a > b", t.window_s[0], t.window_s[1]),
                );
            }
        }
        self.validate_airspace(&mut v);
        let f = &self.fleet;
        v.count("fleet.uavs", f.uavs, 1, limits::MAX_UAVS);
        v.scalar("fleet.speed_mps", f.speed_mps, 0.1, 1000.0);
        v.scalar("fleet.cruise_alt_m", f.cruise_alt_m, 0.0, limits::MAX_ALT_M);
        v.scalar(
            "fleet.min_flight_alt_m",
            f.min_flight_alt_m,
            0.0,
            limits::MAX_ALT_M,
        );
        if f.min_flight_alt_m > self.ecsn.alt_m[1] {
            v.err(
                "fleet.min_flight_alt_m",
                "must not exceed ecsn.alt_m[1], the top of the lattice",
            );
        }
        v.scalar(
            "fleet.max_payload_kg",
            f.max_payload_kg,
            f64::MIN_POSITIVE,
            1e6,
        );
        v.scalar("fleet.battery_kj", f.battery_kj, f64::MIN_POSITIVE, 1e9);
        v.scalar("fleet.energy_j_per_m_kg", f.energy_j_per_m_kg, 0.0, 1e9);
        v.scalar("fleet.service_s", f.service_s, 0.0, limits::MAX_TIME_S);
        let e = &self.ecsn;
        v.count("ecsn.max_bs", e.max_bs, 0, limits::MAX_BS);
        if v.range("ecsn.alt_m", &e.alt_m, 0.0, limits::MAX_ALT_M) && e.alt_m[0] > e.alt_m[1] {
            v.err("ecsn.alt_m", "h_min must not exceed h_max");
        }
        v.scalar("ecsn.tx_power_dbm", e.tx_power_dbm, -50.0, 60.0);
        let r = &self.radio;
        v.scalar("radio.carrier_ghz", r.carrier_ghz, 0.01, 300.0);
        v.scalar("radio.noise_dbm_per_hz", r.noise_dbm_per_hz, -250.0, 0.0);
        v.scalar("radio.bandwidth_mhz", r.bandwidth_mhz, 1e-6, 1e5);
        v.scalar("radio.ctrl_sinr_db", r.ctrl_sinr_db, -100.0, 100.0);
        v.scalar("radio.backhaul_sinr_db", r.backhaul_sinr_db, -100.0, 100.0);
        v.scalar("radio.c_max_bps_per_hz", r.c_max_bps_per_hz, 1e-6, 1e3);
        v.scalar("radio.eta_los_db", r.eta_los_db, 0.0, 200.0);
        v.scalar("radio.eta_nlos_db", r.eta_nlos_db, 0.0, 200.0);
        v.scalar("radio.env_alpha", r.env_alpha, 0.0, 100.0);
        v.scalar("radio.env_beta", r.env_beta, 0.0, 100.0);
        let s = &self.sampling;
        if v.scalar("sampling.dh_m", s.dh_m, 0.1, 1000.0) {
            let layers = (e.alt_m[1] / s.dh_m).floor() + 1.0;
            if layers > limits::MAX_LAYERS as f64 {
                v.err(
                    "sampling.dh_m",
                    format!(
                        "ecsn.alt_m[1] / dh_m gives {layers} layers; at most {} are accepted",
                        limits::MAX_LAYERS
                    ),
                );
            } else if v.count(
                "sampling.grid_k",
                s.grid_k,
                limits::MIN_GRID_K,
                limits::MAX_GRID_K,
            ) {
                let nodes = s.grid_k * s.grid_k * layers as usize;
                if nodes > limits::MAX_LATTICE_NODES {
                    v.err(
                        "sampling.grid_k",
                        format!(
                            "the lattice would have {nodes} nodes; at most {} are accepted",
                            limits::MAX_LATTICE_NODES
                        ),
                    );
                }
            }
        }
        if s.dh_m.is_finite() && s.dh_m > 0.0 {
            let top = (e.alt_m[1] / s.dh_m + 1e-9).floor();
            let fly = (f.min_flight_alt_m / s.dh_m - 1e-9).ceil();
            if fly > top && f.min_flight_alt_m <= e.alt_m[1] {
                v.err(
                    "sampling.dh_m",
                    "no lattice layer lies between fleet.min_flight_alt_m and ecsn.alt_m[1]",
                );
            }
        }
        v.count("sampling.mv", s.mv, 0, limits::MAX_MV);
        v.count(
            "sampling.corridor_density",
            s.corridor_density,
            1,
            limits::MAX_CORRIDOR_DENSITY,
        );
        let wt = &self.weights;
        if v.range("weights.phase", &wt.phase, 0.0, 1.0)
            && ((wt.phase.iter().sum::<f64>()) - 1.0).abs() > 1e-6
        {
            v.err("weights.phase", "ω_t + ω_v + ω_c must equal 1");
        }
        v.range("weights.coverage_reward", &wt.coverage_reward, 0.0, 1e6);
        v.scalar("weights.lambda_req", wt.lambda_req, 1e-9, 1e6);
        v.scalar("weights.omega_e", wt.omega_e, 0.0, 1e6);
        v.scalar("weights.omega_wait", wt.omega_wait, 0.0, 1e6);
        v.scalar("weights.omega_d", wt.omega_d, 0.0, 1e6);
        v.scalar("weights.lambda_out", wt.lambda_out, 0.0, 1e12);
        v.scalar("weights.prune_epsilon", wt.prune_epsilon, 0.0, 1.0);
        v.finish()
    }

    /// Positions in degrees: in range, with a `geo_origin`, and, when metres are given too,
    /// within [`DEG_AGREEMENT_M`] of them.
    fn validate_degrees(&self, v: &mut Validator) {
        let g = crate::georef::Georef::of_scenario(self);
        let one = |v: &mut Validator, path: String, deg: &[f64; 2], m: [f64; 2]| {
            if !(v.scalar(&format!("{path}[0]"), deg[0], -90.0, 90.0)
                & v.scalar(&format!("{path}[1]"), deg[1], -180.0, 180.0))
            {
                return;
            }
            let Some(g) = g else {
                v.err(path, "a position in degrees needs geo_origin");
                return;
            };
            let at = g.ground_xy(*deg);
            let d = (at[0] - m[0]).hypot(at[1] - m[1]);
            if m.iter().all(|x| x.is_finite()) && d > DEG_AGREEMENT_M {
                v.err(
                    path,
                    format!("{d:.1} m from the position in metres; give one, or two that agree"),
                );
            }
        };
        if let Some(d) = &self.depot_deg {
            one(v, "depot_deg".into(), d, [self.depot_m[0], self.depot_m[1]]);
        }
        for (i, t) in self.tasks.iter().enumerate().take(limits::MAX_TASKS) {
            if let Some(d) = &t.pos_deg {
                one(v, format!("tasks[{i}].pos_deg"), d, t.pos_m);
            }
        }
    }

    /// The rules of SPEC §2 on `area_polygon_*` and `no_fly`: well-formed simple outlines,
    /// degrees only with `geo_origin`, the depot and every task out of every zone, and every
    /// task in the drawn area.
    fn validate_airspace(&self, v: &mut Validator) {
        use crate::airspace::outline_problem;
        let [w, h] = self.area_m;
        let origin = self.geo_origin.is_some();
        // `Some(ring)` for a usable outline in metres.
        let outline = |v: &mut Validator,
                       path: &str,
                       m: Option<&[[f64; 2]]>,
                       deg: Option<&[[f64; 2]]>,
                       m_lo: f64,
                       m_hi: [f64; 2]|
         -> Option<Vec<[f64; 2]>> {
            let (field, ring, in_deg) = match (m, deg) {
                (Some(_), Some(_)) => {
                    v.err(
                        format!("{path}_deg"),
                        format!("give {path}_m or {path}_deg, not both"),
                    );
                    return None;
                }
                (Some(m), None) => (format!("{path}_m"), m, false),
                (None, Some(d)) => (format!("{path}_deg"), d, true),
                (None, None) => return None,
            };
            let open = match ring {
                [first, .., last] if first == last => &ring[..ring.len() - 1],
                _ => ring,
            };
            if open.len() < 3 || ring.len() > limits::MAX_POLYGON_VERTICES {
                v.err(
                    field,
                    format!(
                        "an outline has 3 to {} vertices, got {}",
                        limits::MAX_POLYGON_VERTICES,
                        open.len()
                    ),
                );
                return None;
            }
            for (k, p) in ring.iter().enumerate() {
                let path = format!("{field}[{k}]");
                let ok = if in_deg {
                    v.scalar(&format!("{path}[0]"), p[0], -90.0, 90.0)
                        & v.scalar(&format!("{path}[1]"), p[1], -180.0, 180.0)
                } else {
                    v.scalar(&format!("{path}[0]"), p[0], m_lo, m_hi[0])
                        & v.scalar(&format!("{path}[1]"), p[1], m_lo, m_hi[1])
                };
                if !ok {
                    return None;
                }
            }
            if in_deg && !origin {
                v.err(field, "an outline in degrees needs geo_origin");
                return None;
            }
            let local: Vec<[f64; 2]> = if in_deg {
                let g = crate::georef::Georef::of_scenario(self)?;
                open.iter().map(|&p| g.ground_xy(p)).collect()
            } else {
                open.to_vec()
            };
            if in_deg && m_lo == 0.0 {
                // The drawn area, converted: it must still lie in the rectangle, within the
                // centimetre that a round trip through degrees may cost.
                let tol = crate::airspace::DEG_TOLERANCE_M;
                let out = |x: f64, hi: f64| x < -tol || x > hi + tol;
                if let Some(k) = local.iter().position(|p| out(p[0], w) || out(p[1], h)) {
                    v.err(
                        format!("{field}[{k}]"),
                        format!("the vertex lies outside the area [0, {w}] × [0, {h}]"),
                    );
                    return None;
                }
            }
            if let Some(problem) = outline_problem(&local) {
                v.err(field, problem);
                return None;
            }
            Some(local)
        };
        let area = if self.area_m.iter().all(|x| x.is_finite()) {
            outline(
                v,
                "area_polygon",
                self.area_polygon_m.as_deref(),
                self.area_polygon_deg.as_deref(),
                0.0,
                [w, h],
            )
        } else {
            None
        };
        if self.no_fly.len() > limits::MAX_NO_FLY {
            v.err(
                "no_fly",
                format!(
                    "at most {} zones are accepted, got {}",
                    limits::MAX_NO_FLY,
                    self.no_fly.len()
                ),
            );
            return;
        }
        let mut zones = Vec::new();
        let mut ids = std::collections::HashMap::new();
        for (j, z) in self.no_fly.iter().enumerate() {
            let p = |f: &str| format!("no_fly[{j}].{f}");
            if z.id.is_empty() || z.id.chars().count() > 64 {
                v.err(p("id"), "an id has 1 to 64 characters");
            } else if let Some(k) = ids.insert(z.id.as_str(), j) {
                v.err(p("id"), format!("id {:?} is used by no_fly[{k}] too", z.id));
            }
            let floor_ok = v.scalar(&p("floor_m"), z.floor_m, 0.0, limits::MAX_ALT_M);
            let ceiling_ok = v.scalar(&p("ceiling_m"), z.ceiling_m, 0.0, limits::MAX_ALT_M);
            if floor_ok && ceiling_ok && z.floor_m >= z.ceiling_m {
                v.err(p("ceiling_m"), "must be above floor_m");
            }
            if z.polygon_m.is_none() && z.polygon_deg.is_none() {
                v.err(p("polygon_m"), "a zone needs polygon_m or polygon_deg");
            }
            let span = limits::MAX_AREA_M;
            let base = format!("no_fly[{j}].polygon");
            if let Some(ring) = outline(
                v,
                &base,
                z.polygon_m.as_deref(),
                z.polygon_deg.as_deref(),
                -span,
                [2.0 * span, 2.0 * span],
            ) {
                zones.push((j, crate::airspace::ring_polygon(&ring)));
            }
        }
        use geo::Intersects;
        let inside = |xy: [f64; 2]| {
            let q = geo::Point::new(xy[0], xy[1]);
            zones
                .iter()
                .find(|(_, z)| z.intersects(&q))
                .map(|(j, _)| *j)
        };
        if self.depot_m.iter().all(|x| x.is_finite())
            && let Some(j) = inside([self.depot_m[0], self.depot_m[1]])
        {
            v.err(
                "depot_m",
                format!(
                    "the depot lies in no-fly zone no_fly[{j}] ({:?})",
                    self.no_fly[j].id
                ),
            );
        }
        let area = area.map(|r| crate::airspace::ring_polygon(&r));
        for (i, t) in self.tasks.iter().enumerate().take(limits::MAX_TASKS) {
            if !t.pos_m.iter().all(|x| x.is_finite()) {
                continue;
            }
            let path = format!("tasks[{i}].pos_m");
            if let Some(j) = inside(t.pos_m) {
                v.err(
                    path,
                    format!(
                        "the task lies in no-fly zone no_fly[{j}] ({:?})",
                        self.no_fly[j].id
                    ),
                );
            } else if let Some(a) = &area
                && !a.intersects(&geo::Point::new(t.pos_m[0], t.pos_m[1]))
            {
                v.err(path, "the task lies outside area_polygon");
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

impl Deployment {
    /// Parses a deployment and checks it against its scenario (finite, inside the area, at most
    /// `max_bs + 1` stations are never required, so only [`limits::MAX_BS`] is enforced).
    pub fn from_json(text: &str, scenario: &Scenario) -> Result<Deployment, InputError> {
        let d: Deployment = parse_json(text)?;
        d.validate(scenario)?;
        Ok(d)
    }

    /// Checks each station's position.
    pub fn validate(&self, s: &Scenario) -> Result<(), InputError> {
        let mut v = Validator::default();
        if self.bs.len() > limits::MAX_BS {
            v.err(
                "bs",
                format!(
                    "at most {} stations are accepted, got {}",
                    limits::MAX_BS,
                    self.bs.len()
                ),
            );
        }
        let airspace = crate::airspace::Airspace::of(s);
        for (i, q) in self.bs.iter().enumerate().take(limits::MAX_BS) {
            let p = format!("bs[{i}]");
            if v.range(&p, q, 0.0, f64::MAX)
                && (q[0] > s.area_m[0] || q[1] > s.area_m[1] || q[2] > limits::MAX_ALT_M)
            {
                v.err(
                    p,
                    "station lies outside the area or above the altitude limit",
                );
            } else if let Some(j) = airspace.zone_at(*q) {
                v.err(
                    p,
                    format!("station lies in no-fly zone {:?}", airspace.zones()[j].id),
                );
            } else if !airspace.in_area([q[0], q[1]]) {
                v.err(p, "station lies outside area_polygon");
            }
        }
        v.finish()
    }
}

#[derive(Default)]
struct Validator {
    errors: Vec<FieldError>,
    mark: usize,
}

impl Validator {
    fn err(&mut self, path: impl Into<String>, msg: impl Into<String>) {
        self.errors.push(FieldError::new(path, msg));
    }
    fn ok_since_start(&mut self) -> bool {
        let ok = self.errors.len() == self.mark;
        self.mark = self.errors.len();
        ok
    }
    fn scalar(&mut self, path: &str, x: f64, lo: f64, hi: f64) -> bool {
        if !x.is_finite() {
            self.err(path, "must be a finite number");
            false
        } else if x < lo || x > hi {
            self.err(path, format!("{x} is outside {}", interval(lo, hi)));
            false
        } else {
            true
        }
    }
    fn range(&mut self, path: &str, xs: &[f64], lo: f64, hi: f64) -> bool {
        let mut ok = true;
        for &x in xs {
            if !x.is_finite() {
                self.err(path, "every component must be a finite number");
                return false;
            }
            if x < lo || x > hi {
                ok = false;
            }
        }
        if !ok {
            self.err(
                path,
                format!("components must lie in {}, got {xs:?}", interval(lo, hi)),
            );
        }
        ok
    }
    fn count(&mut self, path: &str, n: usize, lo: usize, hi: usize) -> bool {
        if n < lo || n > hi {
            self.err(path, format!("{n} is outside [{lo}, {hi}]"));
            false
        } else {
            true
        }
    }
    fn finish(self) -> Result<(), InputError> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(InputError {
                syntax: false,
                errors: self.errors,
            })
        }
    }
}

#[cfg(test)]
mod tests;
