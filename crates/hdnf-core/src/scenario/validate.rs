//! Range validation with hard size limits: every offending field of a scenario or a
//! deployment, each with its path.

use super::*;
use crate::scenario::bounds;

impl Scenario {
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
            v.within("geo_origin.lat_deg", o.lat_deg, &bounds::GEO_ORIGIN_LAT_DEG);
            v.within("geo_origin.lon_deg", o.lon_deg, &bounds::GEO_ORIGIN_LON_DEG);
            v.within("geo_origin.alt_m", o.alt_m, &bounds::GEO_ORIGIN_ALT_M);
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
            if v.within(&p("payload_kg"), t.payload_kg, &bounds::TASK_PAYLOAD_KG)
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
        v.count_within("fleet.uavs", f.uavs, &bounds::FLEET_UAVS);
        v.within("fleet.speed_mps", f.speed_mps, &bounds::FLEET_SPEED_MPS);
        v.within(
            "fleet.cruise_alt_m",
            f.cruise_alt_m,
            &bounds::FLEET_CRUISE_ALT_M,
        );
        v.within(
            "fleet.min_flight_alt_m",
            f.min_flight_alt_m,
            &bounds::FLEET_MIN_FLIGHT_ALT_M,
        );
        if f.min_flight_alt_m > self.ecsn.alt_m[1] {
            v.err(
                "fleet.min_flight_alt_m",
                "must not exceed ecsn.alt_m[1], the top of the lattice",
            );
        }
        v.within(
            "fleet.max_payload_kg",
            f.max_payload_kg,
            &bounds::FLEET_MAX_PAYLOAD_KG,
        );
        v.within("fleet.battery_kj", f.battery_kj, &bounds::FLEET_BATTERY_KJ);
        v.within(
            "fleet.energy_j_per_m_kg",
            f.energy_j_per_m_kg,
            &bounds::FLEET_ENERGY_J_PER_M_KG,
        );
        v.within("fleet.service_s", f.service_s, &bounds::FLEET_SERVICE_S);
        let e = &self.ecsn;
        v.count_within("ecsn.max_bs", e.max_bs, &bounds::ECSN_MAX_BS);
        if v.range("ecsn.alt_m", &e.alt_m, 0.0, limits::MAX_ALT_M) && e.alt_m[0] > e.alt_m[1] {
            v.err("ecsn.alt_m", "h_min must not exceed h_max");
        }
        v.within(
            "ecsn.tx_power_dbm",
            e.tx_power_dbm,
            &bounds::ECSN_TX_POWER_DBM,
        );
        let r = &self.radio;
        v.within(
            "radio.carrier_ghz",
            r.carrier_ghz,
            &bounds::RADIO_CARRIER_GHZ,
        );
        v.within(
            "radio.noise_dbm_per_hz",
            r.noise_dbm_per_hz,
            &bounds::RADIO_NOISE_DBM_PER_HZ,
        );
        v.within(
            "radio.bandwidth_mhz",
            r.bandwidth_mhz,
            &bounds::RADIO_BANDWIDTH_MHZ,
        );
        v.within(
            "radio.ctrl_sinr_db",
            r.ctrl_sinr_db,
            &bounds::RADIO_CTRL_SINR_DB,
        );
        v.within(
            "radio.backhaul_sinr_db",
            r.backhaul_sinr_db,
            &bounds::RADIO_BACKHAUL_SINR_DB,
        );
        v.within(
            "radio.c_max_bps_per_hz",
            r.c_max_bps_per_hz,
            &bounds::RADIO_C_MAX_BPS_PER_HZ,
        );
        v.within("radio.eta_los_db", r.eta_los_db, &bounds::RADIO_ETA_LOS_DB);
        v.within(
            "radio.eta_nlos_db",
            r.eta_nlos_db,
            &bounds::RADIO_ETA_NLOS_DB,
        );
        v.within("radio.env_alpha", r.env_alpha, &bounds::RADIO_ENV_ALPHA);
        v.within("radio.env_beta", r.env_beta, &bounds::RADIO_ENV_BETA);
        let s = &self.sampling;
        if v.within("sampling.dh_m", s.dh_m, &bounds::SAMPLING_DH_M) {
            let layers = (e.alt_m[1] / s.dh_m).floor() + 1.0;
            if layers > limits::MAX_LAYERS as f64 {
                v.err(
                    "sampling.dh_m",
                    format!(
                        "ecsn.alt_m[1] / dh_m gives {layers} layers; at most {} are accepted",
                        limits::MAX_LAYERS
                    ),
                );
            } else if v.count_within("sampling.grid_k", s.grid_k, &bounds::SAMPLING_GRID_K) {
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
        v.count_within("sampling.mv", s.mv, &bounds::SAMPLING_MV);
        v.count_within(
            "sampling.corridor_density",
            s.corridor_density,
            &bounds::SAMPLING_CORRIDOR_DENSITY,
        );
        let wt = &self.weights;
        if v.all_within("weights.phase", &wt.phase, &bounds::WEIGHTS_PHASE)
            && ((wt.phase.iter().sum::<f64>()) - 1.0).abs() > 1e-6
        {
            v.err("weights.phase", "ω_t + ω_v + ω_c must equal 1");
        }
        v.all_within(
            "weights.coverage_reward",
            &wt.coverage_reward,
            &bounds::WEIGHTS_COVERAGE_REWARD,
        );
        v.within(
            "weights.lambda_req",
            wt.lambda_req,
            &bounds::WEIGHTS_LAMBDA_REQ,
        );
        v.within("weights.omega_e", wt.omega_e, &bounds::WEIGHTS_OMEGA_E);
        v.within(
            "weights.omega_wait",
            wt.omega_wait,
            &bounds::WEIGHTS_OMEGA_WAIT,
        );
        v.within("weights.omega_d", wt.omega_d, &bounds::WEIGHTS_OMEGA_D);
        v.within(
            "weights.lambda_out",
            wt.lambda_out,
            &bounds::WEIGHTS_LAMBDA_OUT,
        );
        v.within(
            "weights.prune_epsilon",
            wt.prune_epsilon,
            &bounds::WEIGHTS_PRUNE_EPSILON,
        );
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
            let floor_ok = v.within(&p("floor_m"), z.floor_m, &bounds::NO_FLY_FLOOR_M);
            let ceiling_ok = v.within(&p("ceiling_m"), z.ceiling_m, &bounds::NO_FLY_CEILING_M);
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
    /// A number in `[lo, hi]` (both finite), for a range that depends on the call.
    fn scalar(&mut self, path: &str, x: f64, lo: f64, hi: f64) -> bool {
        self.within(path, x, &bounds::closed("", "", lo, hi))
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
    /// A number of [`bounds`]: finite and in its interval.
    fn within(&mut self, path: &str, x: f64, b: &bounds::Bound) -> bool {
        if !x.is_finite() {
            self.err(path, "must be a finite number");
            false
        } else if !b.contains(x) {
            self.err(path, format!("{x} is outside {}", b.interval()));
            false
        } else {
            true
        }
    }
    /// The items of an array field of [`bounds`].
    fn all_within(&mut self, path: &str, xs: &[f64], b: &bounds::Bound) -> bool {
        if xs.iter().any(|x| !x.is_finite()) {
            self.err(path, "every component must be a finite number");
            false
        } else if !xs.iter().all(|&x| b.contains(x)) {
            let within = b.interval();
            self.err(path, format!("components must lie in {within}, got {xs:?}"));
            false
        } else {
            true
        }
    }
    /// A count of [`bounds`].
    fn count_within(&mut self, path: &str, n: usize, b: &bounds::Bound) -> bool {
        if !b.contains(n as f64) {
            self.err(path, format!("{n} is outside {}", b.interval()));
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
