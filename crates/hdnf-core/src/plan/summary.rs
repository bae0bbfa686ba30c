//! The readable summary of `hdnf plan --summary`.

use super::*;

/// A readable summary of a result.
pub fn summary(s: &Scenario, r: &PlanResult) -> String {
    use std::fmt::Write;
    let m = &r.metrics;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "HDNF plan: {:.0} m × {:.0} m, {} tasks, {} UAVs, max {} UAV-BSs ({} interference, {} energy, deployer {})",
        s.area_m[0],
        s.area_m[1],
        s.tasks.len(),
        s.fleet.uavs,
        s.ecsn.max_bs,
        r.models.interference,
        r.models.energy_model,
        r.models.deployer
    );
    let _ = writeln!(
        o,
        "  stations: {} deployed ({} placed, {} pruned), λ2 = {:.3}, C_conn = {:.2}",
        m.bs_count,
        r.deployment.initial_bs.len(),
        r.deployment.pruned_bs.len(),
        m.lambda2,
        m.c_conn
    );
    let _ = writeln!(
        o,
        "  coverage: C_term = {:.3}, C_vert = {:.3}, C_corr = {:.3}, c_syn = {:.3}",
        m.c_term, m.c_vert, m.c_corr, m.c_syn
    );
    let _ = writeln!(
        o,
        "  success: {}/{} tasks ({:.1} %), {} outage slots, mean delivery {} s, {} kJ per success",
        m.completed,
        s.tasks.len(),
        100.0 * m.success_rate,
        m.outage_slots,
        m.mean_delivery_s
            .map(|x| format!("{x:.0}"))
            .unwrap_or_else(|| "-".into()),
        m.energy_per_success_kj
            .map(|x| format!("{x:.0}"))
            .unwrap_or_else(|| "-".into()),
    );
    if !s.no_fly.is_empty() {
        let _ = writeln!(
            o,
            "  no-fly zones: {} ({}), {} slots inside them",
            s.no_fly.len(),
            s.no_fly
                .iter()
                .map(|z| z.id.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            m.no_fly_slots
        );
    }
    for u in &r.uavs {
        let _ = writeln!(
            o,
            "  UAV {}: tasks {:?}, {:.1} km, {:.0} kJ, {} outage slots, {} done, {} failed{}",
            u.id,
            u.tasks,
            u.distance_m / 1000.0,
            u.energy_kj,
            u.outage_slots,
            u.completed.len(),
            u.failed.len(),
            if u.c2_feasible {
                ""
            } else {
                " (no C2-feasible route)"
            }
        );
    }
    if !r.unassigned.is_empty() {
        let list: Vec<String> = r
            .unassigned
            .iter()
            .map(|u| format!("{} ({})", u.id, u.reason))
            .collect();
        let _ = writeln!(o, "  unassigned: {}", list.join(", "));
    }
    let t = &r.timings_ms;
    let _ = writeln!(
        o,
        "  time: {:.0} ms (stage one {:.0}, deploy {:.0}, prune {:.0}, A* {:.0}, simulate {:.0}, evaluate {:.0})",
        t.total, t.stage_one, t.deploy, t.prune, t.astar, t.simulate, t.evaluate
    );
    o
}
