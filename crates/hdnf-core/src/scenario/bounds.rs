//! The range of every number that a rule bounds on its own, without another field: one table,
//! which the validator checks and the OpenAPI document states (`minimum`, `maximum`), so that
//! a request the document allows is refused only by a rule across fields (SPEC §2).

use super::limits::{MAX_ALT_M, MAX_BS, MAX_CORRIDOR_DENSITY, MAX_GRID_K, MAX_MV, MAX_TIME_S};
use super::limits::{MAX_UAVS, MIN_GRID_K};

/// The interval of one field of one schema; for an array field, of each of its items.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// The schema's name in the OpenAPI document (`Fleet`).
    pub schema: &'static str,
    /// The field's name (`speed_mps`).
    pub field: &'static str,
    /// The smallest value, included unless `min_exclusive`.
    pub min: f64,
    /// The largest value, included.
    pub max: f64,
    /// Whether `min` itself is refused (a value that must be positive).
    pub min_exclusive: bool,
}

impl Bound {
    /// Whether `x` lies in the interval (a NaN does not).
    pub fn contains(&self, x: f64) -> bool {
        let above = if self.min_exclusive {
            x > self.min
        } else {
            x >= self.min
        };
        above && x <= self.max
    }

    /// The interval as the error messages write it: `[0.1, 1000]` or `(0, 1000000]`.
    pub fn interval(&self) -> String {
        let open = if self.min_exclusive { '(' } else { '[' };
        format!("{open}{}, {}]", self.min, self.max)
    }
}

/// `[min, max]` for `schema.field`.
pub const fn closed(schema: &'static str, field: &'static str, min: f64, max: f64) -> Bound {
    Bound {
        schema,
        field,
        min,
        max,
        min_exclusive: false,
    }
}

const fn positive(schema: &'static str, field: &'static str, max: f64) -> Bound {
    Bound {
        schema,
        field,
        min: 0.0,
        max,
        min_exclusive: true,
    }
}

pub const TASK_PAYLOAD_KG: Bound = positive("Task", "payload_kg", 1e6);

pub const FLEET_UAVS: Bound = closed("Fleet", "uavs", 1.0, MAX_UAVS as f64);
pub const FLEET_SPEED_MPS: Bound = closed("Fleet", "speed_mps", 0.1, 1000.0);
pub const FLEET_CRUISE_ALT_M: Bound = closed("Fleet", "cruise_alt_m", 0.0, MAX_ALT_M);
pub const FLEET_MIN_FLIGHT_ALT_M: Bound = closed("Fleet", "min_flight_alt_m", 0.0, MAX_ALT_M);
pub const FLEET_MAX_PAYLOAD_KG: Bound = positive("Fleet", "max_payload_kg", 1e6);
pub const FLEET_BATTERY_KJ: Bound = positive("Fleet", "battery_kj", 1e9);
pub const FLEET_ENERGY_J_PER_M_KG: Bound = closed("Fleet", "energy_j_per_m_kg", 0.0, 1e9);
pub const FLEET_SERVICE_S: Bound = closed("Fleet", "service_s", 0.0, MAX_TIME_S);

pub const ECSN_MAX_BS: Bound = closed("Ecsn", "max_bs", 0.0, MAX_BS as f64);
pub const ECSN_TX_POWER_DBM: Bound = closed("Ecsn", "tx_power_dbm", -50.0, 60.0);

pub const RADIO_CARRIER_GHZ: Bound = closed("Radio", "carrier_ghz", 0.01, 300.0);
pub const RADIO_NOISE_DBM_PER_HZ: Bound = closed("Radio", "noise_dbm_per_hz", -250.0, 0.0);
pub const RADIO_BANDWIDTH_MHZ: Bound = closed("Radio", "bandwidth_mhz", 1e-6, 1e5);
pub const RADIO_CTRL_SINR_DB: Bound = closed("Radio", "ctrl_sinr_db", -100.0, 100.0);
pub const RADIO_BACKHAUL_SINR_DB: Bound = closed("Radio", "backhaul_sinr_db", -100.0, 100.0);
pub const RADIO_C_MAX_BPS_PER_HZ: Bound = closed("Radio", "c_max_bps_per_hz", 1e-6, 1e3);
pub const RADIO_ETA_LOS_DB: Bound = closed("Radio", "eta_los_db", 0.0, 200.0);
pub const RADIO_ETA_NLOS_DB: Bound = closed("Radio", "eta_nlos_db", 0.0, 200.0);
pub const RADIO_ENV_ALPHA: Bound = closed("Radio", "env_alpha", 0.0, 100.0);
pub const RADIO_ENV_BETA: Bound = closed("Radio", "env_beta", 0.0, 100.0);

pub const SAMPLING_DH_M: Bound = closed("Sampling", "dh_m", 0.1, 1000.0);
pub const SAMPLING_GRID_K: Bound =
    closed("Sampling", "grid_k", MIN_GRID_K as f64, MAX_GRID_K as f64);
pub const SAMPLING_MV: Bound = closed("Sampling", "mv", 0.0, MAX_MV as f64);
pub const SAMPLING_CORRIDOR_DENSITY: Bound = closed(
    "Sampling",
    "corridor_density",
    1.0,
    MAX_CORRIDOR_DENSITY as f64,
);

pub const WEIGHTS_PHASE: Bound = closed("Weights", "phase", 0.0, 1.0);
pub const WEIGHTS_COVERAGE_REWARD: Bound = closed("Weights", "coverage_reward", 0.0, 1e6);
pub const WEIGHTS_LAMBDA_REQ: Bound = closed("Weights", "lambda_req", 1e-9, 1e6);
pub const WEIGHTS_OMEGA_E: Bound = closed("Weights", "omega_e", 0.0, 1e6);
pub const WEIGHTS_OMEGA_WAIT: Bound = closed("Weights", "omega_wait", 0.0, 1e6);
pub const WEIGHTS_OMEGA_D: Bound = closed("Weights", "omega_d", 0.0, 1e6);
pub const WEIGHTS_LAMBDA_OUT: Bound = closed("Weights", "lambda_out", 0.0, 1e12);
pub const WEIGHTS_PRUNE_EPSILON: Bound = closed("Weights", "prune_epsilon", 0.0, 1.0);

pub const GEO_ORIGIN_LAT_DEG: Bound = closed("GeoOrigin", "lat_deg", -90.0, 90.0);
pub const GEO_ORIGIN_LON_DEG: Bound = closed("GeoOrigin", "lon_deg", -180.0, 180.0);
pub const GEO_ORIGIN_ALT_M: Bound = closed("GeoOrigin", "alt_m", -500.0, 9000.0);

pub const NO_FLY_FLOOR_M: Bound = closed("NoFlyZone", "floor_m", 0.0, MAX_ALT_M);
pub const NO_FLY_CEILING_M: Bound = closed("NoFlyZone", "ceiling_m", 0.0, MAX_ALT_M);

/// Every bound of a scenario, as the OpenAPI document states them.
pub const ALL: &[Bound] = &[
    TASK_PAYLOAD_KG,
    FLEET_UAVS,
    FLEET_SPEED_MPS,
    FLEET_CRUISE_ALT_M,
    FLEET_MIN_FLIGHT_ALT_M,
    FLEET_MAX_PAYLOAD_KG,
    FLEET_BATTERY_KJ,
    FLEET_ENERGY_J_PER_M_KG,
    FLEET_SERVICE_S,
    ECSN_MAX_BS,
    ECSN_TX_POWER_DBM,
    RADIO_CARRIER_GHZ,
    RADIO_NOISE_DBM_PER_HZ,
    RADIO_BANDWIDTH_MHZ,
    RADIO_CTRL_SINR_DB,
    RADIO_BACKHAUL_SINR_DB,
    RADIO_C_MAX_BPS_PER_HZ,
    RADIO_ETA_LOS_DB,
    RADIO_ETA_NLOS_DB,
    RADIO_ENV_ALPHA,
    RADIO_ENV_BETA,
    SAMPLING_DH_M,
    SAMPLING_GRID_K,
    SAMPLING_MV,
    SAMPLING_CORRIDOR_DENSITY,
    WEIGHTS_PHASE,
    WEIGHTS_COVERAGE_REWARD,
    WEIGHTS_LAMBDA_REQ,
    WEIGHTS_OMEGA_E,
    WEIGHTS_OMEGA_WAIT,
    WEIGHTS_OMEGA_D,
    WEIGHTS_LAMBDA_OUT,
    WEIGHTS_PRUNE_EPSILON,
    GEO_ORIGIN_LAT_DEG,
    GEO_ORIGIN_LON_DEG,
    GEO_ORIGIN_ALT_M,
    NO_FLY_FLOOR_M,
    NO_FLY_CEILING_M,
];
