//! The mission on the simulation's timeline: every UAV's flight, its C2 SINR and outages,
//! and the tasks' outcomes.

use super::*;

pub(super) fn outcome_text(o: Outcome, task: Option<&Task>) -> (&'static str, String) {
    let window = task
        .map(|t| format!(" (window [{:.0}, {:.0}] s)", t.window_s[0], t.window_s[1]))
        .unwrap_or_default();
    match o {
        Outcome::Completed => (TextLogLevel::INFO, format!("delivered{window}")),
        Outcome::FailedOutage => (
            TextLogLevel::ERROR,
            format!("FAILED: C2 was lost before the drop{window}"),
        ),
        Outcome::FailedLate => (
            TextLogLevel::ERROR,
            format!("FAILED: arrived after the window closed{window}"),
        ),
        Outcome::FailedEnergy => (
            TextLogLevel::ERROR,
            format!("FAILED: battery spent on arrival{window}"),
        ),
    }
}

/// One UAV's flight on `sim_time`; returns its last time, s.
pub(super) fn log_uav(
    rec: &RecordingStream,
    c: &Ctx<'_>,
    u: &UavOut,
    trail_budget: usize,
) -> Result<f64, RrdError> {
    let pos = track::slot_positions(&u.trajectory);
    let mut sinr = Vec::with_capacity(pos.len());
    let mut last: Option<([f64; 3], f64)> = None;
    for &p in &pos {
        let db = match last {
            Some((q, v)) if q == p => v,
            _ => c.sinr_db(p),
        };
        last = Some((p, db));
        sinr.push(db);
    }
    let corners = track::corners(&u.trajectory);
    let logged: Vec<usize> = (0..pos.len())
        .filter(|&k| !track::interior_of_stay(&pos, k))
        .collect();
    // The trail: corners passed so far, then the current position; thinned to the budget.
    let trail_len = |k: usize| corners.partition_point(|q| q[3] <= k as f64) + 1;
    let moving: Vec<usize> = logged
        .iter()
        .copied()
        .filter(|&k| k == 0 || pos[k] != pos[k - 1])
        .collect();
    let cost: usize = moving.iter().map(|&k| trail_len(k)).sum();
    let stride = cost.div_ceil(trail_budget.max(1)).max(1);
    let mut trail_at = vec![false; pos.len()];
    for (j, &k) in moving.iter().enumerate() {
        if j % stride == 0 || j + 1 == moving.len() {
            trail_at[k] = true;
        }
    }
    if let Some(&k) = logged.last() {
        trail_at[k] = true;
    }
    for &k in &logged {
        rec.set_duration_secs(SIM_TIME, k as f64);
        rec.log(paths::uav_position(u.id), &Points3D::new([pos[k]]))?;
        rec.log(
            paths::uav_sinr(u.id),
            &Scalars::single(sinr[k].max(SINR_FLOOR_DB)),
        )?;
        if trail_at[k] {
            let n = trail_len(k) - 1;
            let mut strip: Vec<[f64; 3]> =
                corners[..n].iter().map(|q| [q[0], q[1], q[2]]).collect();
            if strip.last() != Some(&pos[k]) {
                strip.push(pos[k]);
            }
            rec.log(paths::uav_trail(u.id), &LineStrips3D::new([strip]))?;
        }
    }
    let events = paths::uav_events(u.id);
    let start = u
        .trajectory
        .first()
        .map(|p| [p[0], p[1], p[2]])
        .unwrap_or(c.s.depot_m);
    rec.set_duration_secs(SIM_TIME, 0.0);
    if pos.is_empty() {
        rec.log(paths::uav_position(u.id), &Points3D::new([start]))?;
    }
    rec.log(
        &*events,
        &info(if u.tasks.is_empty() {
            format!("UAV {}: no task, stays at the depot", u.id)
        } else {
            format!(
                "UAV {}: departs with tasks {:?}, {:.2} kg",
                u.id, u.tasks, u.payload_kg
            )
        }),
    )?;
    let mut outage = 0;
    for run in track::outage_runs(&sinr, c.gamma_db) {
        outage += run.slots;
        rec.set_duration_secs(SIM_TIME, run.start_s as f64);
        rec.log(
            &*events,
            &TextLog::new(format!(
                "UAV {}: C2 outage for {} slot(s) from t = {} s, S down to {:.1} dB < Γ_ctrl = {} dB",
                u.id,
                run.slots,
                run.start_s,
                run.min_db.max(SINR_FLOOR_DB),
                c.gamma_db
            ))
            .with_level(TextLogLevel::WARN),
        )?;
    }
    for d in &u.deliveries {
        rec.set_duration_secs(SIM_TIME, d.arrival_s);
        let (level, what) = outcome_text(d.outcome, c.tasks.get(&d.id).copied());
        rec.log(
            &*events,
            &TextLog::new(format!(
                "UAV {}: task {} {what}; arrived {:.1} s, dropped {:.1} s",
                u.id, d.id, d.arrival_s, d.drop_s
            ))
            .with_level(level),
        )?;
    }
    let t_end = u.trajectory.last().map(|p| p[3]).unwrap_or(0.0);
    if !u.tasks.is_empty() {
        rec.set_duration_secs(SIM_TIME, t_end);
        rec.log(
            &*events,
            &info(format!(
                "UAV {}: back at the depot, {:.2} km, {:.0} kJ, {} outage slot(s) (plan: {})",
                u.id,
                u.distance_m / 1000.0,
                u.energy_kj,
                outage,
                u.outage_slots
            )),
        )?;
    }
    Ok(t_end)
}

/// The `sim_time` timeline: every UAV, the threshold, the deliveries, the unassigned tasks.
pub(super) fn log_mission(rec: &RecordingStream, c: &Ctx<'_>) -> Result<(), RrdError> {
    let r = c.r;
    let uavs = r.uavs.len().max(1);
    let trail_budget = (TRAIL_POINT_BUDGET / uavs).max(10_000);
    let mut t_max = 0.0f64;
    for u in &r.uavs {
        t_max = t_max.max(log_uav(rec, c, u, trail_budget)?);
    }
    for t in [0.0, t_max.max(1.0)] {
        rec.set_duration_secs(SIM_TIME, t);
        rec.log(paths::SINR_THRESHOLD, &Scalars::single(c.gamma_db))?;
    }
    // Deliveries so far, cumulative; unassigned tasks from t = 0.
    let at = |id: u64| c.tasks.get(&id).map(|t| [t.pos_m[0], t.pos_m[1], 0.0]);
    let mut events: Vec<(f64, [f64; 3], Rgb)> = r
        .unassigned
        .iter()
        .filter_map(|x| Some((0.0, at(x.id)?, style::UNASSIGNED)))
        .collect();
    for d in r.uavs.iter().flat_map(|u| &u.deliveries) {
        if let Some(p) = at(d.id) {
            events.push((
                d.arrival_s,
                p,
                if d.outcome == Outcome::Completed {
                    style::DELIVERED
                } else {
                    style::FAILED
                },
            ));
        }
    }
    events.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut i = 0;
    while i < events.len() {
        let t = events[i].0;
        while i < events.len() && events[i].0 == t {
            i += 1;
        }
        rec.set_duration_secs(SIM_TIME, t);
        let done = &events[..i];
        rec.log(
            paths::DELIVERIES,
            &Points3D::new(done.iter().map(|e| e.1))
                .with_colors(done.iter().map(|e| color(e.2)))
                .with_radii([ui(style::R_DELIVERY)]),
        )?;
    }
    rec.set_duration_secs(SIM_TIME, 0.0);
    for x in &r.unassigned {
        rec.log(
            paths::PLAN_LOG,
            &TextLog::new(format!(
                "task {} unassigned by Stage One ({})",
                x.id, x.reason
            ))
            .with_level(TextLogLevel::WARN),
        )?;
    }
    Ok(())
}
