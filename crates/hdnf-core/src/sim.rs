//! The mission simulation (SPEC §11): each UAV flies its planned path at `speed_mps`, waits at
//! a task until its window opens, spends `service_s` there, and is sampled every second.

use serde::{Deserialize, Serialize};

use crate::channel::{Channel, lin_to_db};
use crate::scenario::{EnergyModel, Scenario};

/// One stop of a UAV's plan: a task, and the path flown to reach it (or, for the last leg, the
/// path back to the depot).
#[derive(Debug, Clone)]
pub struct PlannedUav {
    /// Task indices (into `scenario.tasks`) in visit order.
    pub tasks: Vec<usize>,
    /// `legs[i]` ends at `tasks[i]`; the last leg ends at the depot. Points in m.
    pub legs: Vec<Vec<[f64; 3]>>,
}

/// What happened to one task.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Delivered.
    Completed,
    /// The UAV had lost C2 before the drop (strict failure policy).
    FailedOutage,
    /// Reached after the window closed.
    FailedLate,
    /// Reached with the battery spent.
    FailedEnergy,
}

/// One delivery.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Delivery {
    /// Task id.
    pub id: u64,
    /// Arrival time, s.
    pub arrival_s: f64,
    /// Drop time (after waiting for the window), s.
    pub drop_s: f64,
    /// Outcome.
    pub outcome: Outcome,
}

/// The simulated flight of one UAV.
#[derive(Debug, Clone, PartialEq)]
pub struct Flight {
    /// `[x, y, z, t]` (m, s), from the depot back to the depot.
    pub trajectory: Vec<[f64; 4]>,
    /// One per task, in visit order.
    pub deliveries: Vec<Delivery>,
    /// Energy spent over the whole path, J.
    pub energy_j: f64,
    /// 3D length flown, m.
    pub length_m: f64,
    /// Slots with `S < Γ_ctrl`.
    pub outage_slots: usize,
    /// `S` at every slot (t = 0, 1, 2, … s), dB. With orthogonal interference only the sources
    /// within [`crate::channel::cover_radius_m`] are counted: that changes no value at or above
    /// `Γ_ctrl` (a farther source cannot reach it), only how far below it an outage slot reads.
    pub slot_sinr_db: Vec<f64>,
    /// Time of the first outage slot, s.
    pub first_outage_s: Option<f64>,
    /// Slots inside a no-fly zone (SPEC §2: violations).
    pub no_fly_slots: usize,
}

/// The position at time `t_s` on a flown trajectory `[x, y, z, t]` (m, s): linear on the first
/// segment that ends at or after `t_s` (the last one when none does), held at its ends; `None`
/// for an empty trajectory. The simulation samples it at every slot ([`slot_positions`]), and
/// the recording and the figures read positions from it.
///
/// ```
/// use hdnf_core::sim::position_at;
/// let traj = [[0.0, 0.0, 0.0, 0.0], [10.0, 0.0, 0.0, 1.0], [10.0, 0.0, 0.0, 3.0], [10.0, 20.0, 0.0, 5.0]];
/// assert_eq!(position_at(&traj, 0.5), Some([5.0, 0.0, 0.0]));
/// assert_eq!(position_at(&traj, 2.0), Some([10.0, 0.0, 0.0])); // waiting
/// assert_eq!(position_at(&traj, 4.0), Some([10.0, 10.0, 0.0]));
/// assert_eq!(position_at(&traj, 9.0), Some([10.0, 20.0, 0.0])); // after the end
/// assert_eq!(position_at(&[], 1.0), None);
/// ```
pub fn position_at(traj: &[[f64; 4]], t_s: f64) -> Option<[f64; 3]> {
    match traj {
        [] => None,
        [p] => Some([p[0], p[1], p[2]]),
        _ => {
            let seg = traj[1..traj.len() - 1].partition_point(|p| p[3] < t_s);
            let (a, b) = (traj[seg], traj[seg + 1]);
            let span = b[3] - a[3];
            let u = if span > 0.0 {
                ((t_s - a[3]) / span).clamp(0.0, 1.0)
            } else {
                1.0
            };
            Some([
                a[0] + u * (b[0] - a[0]),
                a[1] + u * (b[1] - a[1]),
                a[2] + u * (b[2] - a[2]),
            ])
        }
    }
}

/// The position at every 1 s slot `t = 0, 1, …, floor(t_end)` ([`position_at`]); a trajectory
/// of fewer than two points has no slot.
pub fn slot_positions(traj: &[[f64; 4]]) -> Vec<[f64; 3]> {
    if traj.len() < 2 {
        return Vec::new();
    }
    let n_slots = traj[traj.len() - 1][3].floor() as usize + 1;
    (0..n_slots)
        .filter_map(|k| position_at(traj, k as f64))
        .collect()
}

/// The mission at one moment, for a playback: per UAV, its position at `t_s` on its flown
/// trajectory ([`position_at`], as the slots are sampled) and its best C2 SINR there (dB, over
/// `sources`, with every source counted); `None` for a UAV with fewer than two points.
///
/// ```
/// use hdnf_core::channel::Channel;
/// let s = hdnf_core::plan::example_scenario();
/// let ch = Channel::new(&s);
/// let traj = vec![vec![[200.0, 100.0, 0.0, 0.0], [200.0, 100.0, 100.0, 5.0]], vec![]];
/// let at = hdnf_core::sim::snapshot_at(&ch, &[[200.0, 100.0, 0.0]], &traj, 2.5);
/// assert_eq!(at[0].map(|(p, _)| p), Some([200.0, 100.0, 50.0]));
/// assert!(at[0].is_some_and(|(_, db)| db > 14.0)); // 50 m above the depot
/// assert_eq!(at[1], None);
/// ```
pub fn snapshot_at(
    ch: &Channel,
    sources: &[[f64; 3]],
    trajectories: &[Vec<[f64; 4]>],
    t_s: f64,
) -> Vec<Option<([f64; 3], f64)>> {
    trajectories
        .iter()
        .map(|traj| {
            let p = position_at(traj, t_s).filter(|_| traj.len() >= 2)?;
            Some((p, lin_to_db(ch.best_sinr(sources, p))))
        })
        .collect()
}

/// Simulates one UAV over the C2 `sources`.
pub fn fly(s: &Scenario, ch: &Channel, sources: &[[f64; 3]], uav: &PlannedUav) -> Flight {
    let f = &s.fleet;
    let speed = f.speed_mps;
    let eta = f.energy_j_per_m_kg;
    let total_payload: f64 = uav
        .tasks
        .iter()
        .filter_map(|&i| s.tasks.get(i))
        .map(|t| t.payload_kg)
        .sum();
    let mut load = total_payload;
    let mut traj: Vec<[f64; 4]> = Vec::new();
    let mut t = 0.0f64;
    let mut energy = 0.0f64;
    let mut length = 0.0f64;
    // (arrival, drop, energy at arrival) per task.
    let mut arrivals = Vec::with_capacity(uav.tasks.len());
    for (li, leg) in uav.legs.iter().enumerate() {
        for (pi, &p) in leg.iter().enumerate() {
            if let Some(last) = traj.last().copied() {
                let d = ((p[0] - last[0]).powi(2)
                    + (p[1] - last[1]).powi(2)
                    + (p[2] - last[2]).powi(2))
                .sqrt();
                if d == 0.0 && pi == 0 {
                    continue; // legs share their end and start nodes
                }
                t += d / speed;
                length += d;
                energy += eta
                    * d
                    * match f.energy_model {
                        EnergyModel::CarriedPayload => load,
                        EnergyModel::PaperLinear => total_payload,
                    };
            }
            traj.push([p[0], p[1], p[2], t]);
        }
        if let Some(&ti) = uav.tasks.get(li) {
            let task = &s.tasks[ti];
            let arrival = t;
            let drop = arrival.max(task.window_s[0]);
            arrivals.push((arrival, drop, energy));
            let leave = drop + f.service_s;
            if leave > t {
                if let Some(last) = traj.last().copied() {
                    traj.push([last[0], last[1], last[2], leave]);
                }
                t = leave;
            }
            load = (load - task.payload_kg).max(0.0);
        }
    }
    if traj.is_empty() {
        traj.push([s.depot_m[0], s.depot_m[1], s.depot_m[2], 0.0]);
    }
    // Slots: t = 0, 1, ..., floor(T_end).
    let gamma = s.radio.ctrl_sinr_db;
    let slots = slot_positions(&traj);
    let no_fly_slots = if s.no_fly.is_empty() {
        0
    } else {
        let air = crate::airspace::Airspace::of(s);
        slots.iter().filter(|&&p| air.zone_at(p).is_some()).count()
    };
    let mut slot_sinr_db = Vec::with_capacity(slots.len());
    let cover_r_m = crate::channel::cover_radius_m(s, ch);
    let mut outage_slots = 0;
    let mut first_outage_s = None;
    let mut last_pos: Option<([f64; 3], f64)> = None;
    for (k, pos) in slots.into_iter().enumerate() {
        let ts = k as f64;
        let db = match last_pos {
            Some((p, v)) if p == pos => v,
            _ => lin_to_db(ch.sinr_within(sources, pos, cover_r_m)),
        };
        last_pos = Some((pos, db));
        if db < gamma {
            outage_slots += 1;
            first_outage_s.get_or_insert(ts);
        }
        slot_sinr_db.push(db);
    }
    let battery_j = f.battery_kj * 1000.0;
    let deliveries = uav
        .tasks
        .iter()
        .zip(&arrivals)
        .map(|(&ti, &(arrival_s, drop_s, e))| {
            let task = &s.tasks[ti];
            let outcome = if first_outage_s.is_some_and(|o| o <= drop_s) {
                Outcome::FailedOutage
            } else if arrival_s > task.window_s[1] {
                Outcome::FailedLate
            } else if e > battery_j {
                Outcome::FailedEnergy
            } else {
                Outcome::Completed
            };
            Delivery {
                id: task.id,
                arrival_s,
                drop_s,
                outcome,
            }
        })
        .collect();
    Flight {
        trajectory: traj,
        deliveries,
        energy_j: energy,
        length_m: length,
        outage_slots,
        slot_sinr_db,
        first_outage_s,
        no_fly_slots,
    }
}
