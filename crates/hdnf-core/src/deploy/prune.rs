//! Pruning after deployment (SPEC §9): drop the stations the plan does not need. Two rules, the
//! plan option `prune`:
//! - [`PruneRule::EndToEnd`] (the default): a station goes when, without it, every station that
//!   reached the depot over the backhaul still does, every demand point (the §5 samples and the
//!   samples of Stage One's legs) that had end-to-end C2 (`S ≥ Γ_ctrl` from the C2 sources,
//!   SPEC §11) keeps it, and `c_syn ≥ c_syn(Q_init) − ε`;
//! - [`PruneRule::Paper`]: Algorithm 3 literally, a station goes when, without it, `C_conn = 1`
//!   and `c_syn ≥ c_syn(Q_init) − ε`. A relay tree's λ2 is 0.03–0.10, so this rule keeps every
//!   station of the deployments that end-to-end C2 needs.
//!
//! Both visit the stations in ascending coverage contribution (the drop in `c_syn` without
//! each), and neither moves a station.
//!
//! ```
//! use hdnf_core::deploy::{PruneRule, leg_samples, prune};
//! use hdnf_core::{channel::Channel, coverage, plan::example_scenario};
//! let s = example_scenario();
//! let ch = Channel::new(&s);
//! // Two stations on top of each other beside the depot: one of them is not needed.
//! let d = s.depot_m;
//! let q = [[d[0] + 50.0, d[1], 100.0], [d[0] + 50.0, d[1], 101.0]];
//! let legs = leg_samples(&s, &[vec![0, 1]]);
//! let p = prune(&s, &ch, &coverage::samples(&s), &q, PruneRule::EndToEnd, &legs);
//! assert_eq!(p.kept.len(), 1);
//! assert_eq!(p.kept.len() + p.removed.len(), 2);
//! ```

use serde::{Deserialize, Serialize};

use crate::backhaul;
use crate::channel::{Channel, db_to_lin};
use crate::coverage::{PowerTable, Samples};
use crate::scenario::Scenario;

/// Which rule pruning follows (SPEC §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum PruneRule {
    /// Keep the backhaul of every joined station and the end-to-end C2 of every demand point.
    #[default]
    EndToEnd,
    /// Algorithm 3 literally: keep `C_conn = 1`.
    Paper,
}

crate::names::named_enum!(PruneRule { EndToEnd => "end_to_end", Paper => "paper" });

/// The outcome of pruning.
#[derive(Debug, Clone, PartialEq)]
pub struct Pruned {
    /// The stations kept, in their original order.
    pub kept: Vec<[f64; 3]>,
    /// The stations dropped, in the order they were dropped.
    pub removed: Vec<[f64; 3]>,
}

/// The samples of Stage One's legs: for every route (task indices in visit order) the legs
/// depot → first task → … → last task → depot at the cruise altitude, each at `I_t + 1` evenly
/// spaced points (`sampling.corridor_density`, as the §5 corridors). Indices out of range are
/// skipped.
pub fn leg_samples(s: &Scenario, routes: &[Vec<usize>]) -> Vec<[f64; 3]> {
    let it = s.sampling.corridor_density.max(1);
    let z = s.fleet.cruise_alt_m;
    let depot = [s.depot_m[0], s.depot_m[1]];
    let mut out = Vec::new();
    for route in routes {
        let stops: Vec<[f64; 2]> = std::iter::once(depot)
            .chain(
                route
                    .iter()
                    .filter_map(|&k| s.tasks.get(k).map(|t| t.pos_m)),
            )
            .chain(std::iter::once(depot))
            .collect();
        if stops.len() < 3 {
            continue;
        }
        for w in stops.windows(2) {
            let ([x0, y0], [x1, y1]) = (w[0], w[1]);
            for i in 0..=it {
                let f = i as f64 / it as f64;
                out.push([x0 + f * (x1 - x0), y0 + f * (y1 - y0), z]);
            }
        }
    }
    out
}

/// Prunes `q_init` by `rule`; `legs` are the samples of Stage One's legs ([`leg_samples`]),
/// which only [`PruneRule::EndToEnd`] reads.
pub fn prune(
    s: &Scenario,
    ch: &Channel,
    smp: &Samples,
    q_init: &[[f64; 3]],
    rule: PruneRule,
    legs: &[[f64; 3]],
) -> Pruned {
    let n = q_init.len();
    let table = PowerTable::new(s, ch, smp, q_init);
    let pairs = backhaul::pair_powers(ch, &backhaul::nodes(s, q_init));
    let eps = s.weights.prune_epsilon;
    let mut alive = vec![true; n];
    let base = table.c_syn(s, ch, &alive);
    let stations: Vec<usize> = (0..n).collect();
    let mut order: Vec<(f64, usize)> = crate::par::map_init(
        &stations,
        || alive.clone(),
        |alive, &i| {
            alive[i] = false;
            let c = table.c_syn(s, ch, alive);
            alive[i] = true;
            (base - c, i)
        },
    );
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));

    // The backhaul of the stations `alive`: over [depot, alive stations...].
    let backhaul_of = |alive: &[bool]| {
        let subset: Vec<usize> = std::iter::once(0)
            .chain((0..n).filter(|&j| alive[j]).map(|j| j + 1))
            .collect();
        let adj = backhaul::adjacency_from_powers(ch, &pairs, &subset, s.radio.backhaul_sinr_db);
        (subset, backhaul::from_adjacency(s, adj))
    };
    // Per station, whether the backhaul of `alive` joins it to the depot.
    let joined_of = |alive: &[bool]| {
        let (subset, bh) = backhaul_of(alive);
        let mut joined = vec![false; n];
        for (k, &node) in subset.iter().enumerate().skip(1) {
            joined[node - 1] = bh.reaches_depot[k];
        }
        joined
    };
    // Per station, whether it is a C2 source (SPEC §11): alive, and joined with end-to-end C2.
    let sources_of = |alive: &[bool], joined: &[bool]| -> Vec<bool> {
        (0..n)
            .map(|i| alive[i] && (joined[i] || !s.radio.c2_end_to_end))
            .collect()
    };

    let gamma = db_to_lin(s.radio.ctrl_sinr_db);
    // Only the end-to-end rule reads the legs' powers.
    let legs: &[[f64; 3]] = if rule == PruneRule::EndToEnd {
        legs
    } else {
        &[]
    };
    let legs_table = PowerTable::new(
        s,
        ch,
        &Samples {
            terminal: legs.to_vec(),
            vertical: Vec::new(),
            corridor: Vec::new(),
        },
        q_init,
    );
    let (mut joined, mut covered) = (Vec::new(), Vec::new());
    if rule == PruneRule::EndToEnd {
        joined = joined_of(&alive);
        let sources = sources_of(&alive, &joined);
        covered = covered_points(&table, &legs_table, ch, &sources, gamma);
    }

    // Whether station `i` may go from the stations `alive` (it among them).
    let may_go = |alive: &mut [bool], i: usize| -> bool {
        alive[i] = false;
        let keep = match rule {
            PruneRule::Paper => backhaul_of(alive).1.c_conn >= 1.0,
            PruneRule::EndToEnd => {
                let now = joined_of(alive);
                let backhaul_kept = (0..n).all(|k| !alive[k] || !joined[k] || now[k]);
                backhaul_kept && {
                    let sources = sources_of(alive, &now);
                    let still = covered_points(&table, &legs_table, ch, &sources, gamma);
                    covered.iter().zip(&still).all(|(&was, &is)| !was || is)
                }
            }
        };
        let go = keep && table.c_syn(s, ch, alive) >= base - eps;
        alive[i] = true;
        go
    };
    // The stations in `order`, one after another, each dropped when it may go. Until one goes
    // the others are asked of the same stations, so the next to go is the first in order that
    // may, whichever worker finds it.
    let mut removed = Vec::new();
    let mut next = 0;
    while next < order.len() {
        let found = crate::par::find_map_first(next..order.len(), |k| {
            let mut trial = alive.clone();
            may_go(&mut trial, order[k].1).then_some(k)
        });
        let Some(k) = found else { break };
        let i = order[k].1;
        alive[i] = false;
        removed.push(q_init[i]);
        next = k + 1;
    }
    Pruned {
        kept: q_init
            .iter()
            .zip(&alive)
            .filter(|(_, a)| **a)
            .map(|(q, _)| *q)
            .collect(),
        removed,
    }
}

/// Whether each point of `a`, then of `b`, has `S ≥ gamma` (linear) from the depot and the
/// stations `sources`.
fn covered_points(
    a: &PowerTable,
    b: &PowerTable,
    ch: &Channel,
    sources: &[bool],
    gamma: f64,
) -> Vec<bool> {
    let mut out = a.sinr_lin_from(ch, sources);
    out.extend(b.sinr_lin_from(ch, sources));
    out.into_iter().map(|x| x >= gamma).collect::<Vec<bool>>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage;
    use crate::generator::{GenSpec, generate};

    fn scenario() -> Scenario {
        generate(&GenSpec {
            area_m: 3000.0,
            tasks: 10,
            max_bs: 15,
            seed: 3,
        })
    }

    // A dense cluster around the depot: a complete backhaul graph, many redundant stations.
    fn cluster() -> Vec<[f64; 3]> {
        (0..8)
            .map(|i| [200.0 + 60.0 * i as f64, 150.0, 60.0 + 10.0 * i as f64])
            .collect()
    }

    #[test]
    fn the_paper_rule_keeps_c_conn_and_c_syn() {
        let s = scenario();
        let ch = Channel::new(&s);
        let smp = coverage::samples(&s);
        let q = cluster();
        let p = prune(&s, &ch, &smp, &q, PruneRule::Paper, &[]);
        assert_eq!(p.kept.len() + p.removed.len(), q.len());
        assert!(!p.removed.is_empty(), "redundant stations must be pruned");
        assert!(backhaul::analyse(&s, &ch, &p.kept).c_conn >= 1.0);
        let base = coverage::c_syn(&s, &ch, &smp, &q);
        assert!(coverage::c_syn(&s, &ch, &smp, &p.kept) >= base - s.weights.prune_epsilon);
    }

    /// The end-to-end C2 of every point, from the backhaul of `bs` (SPEC §11), as a check that
    /// shares no code with the pruning's power tables.
    fn e2e_covered(s: &Scenario, ch: &Channel, bs: &[[f64; 3]], pts: &[[f64; 3]]) -> Vec<bool> {
        let sources = backhaul::c2_sources(s, ch, bs);
        coverage::sinr_db_at(ch, &sources, pts)
            .into_iter()
            .map(|d| d >= s.radio.ctrl_sinr_db)
            .collect()
    }

    #[test]
    fn the_end_to_end_rule_keeps_every_joined_station_and_every_covered_point() {
        let s = scenario();
        let ch = Channel::new(&s);
        let smp = coverage::samples(&s);
        let routes: Vec<Vec<usize>> = vec![(0..5).collect(), (5..10).collect()];
        let legs = leg_samples(&s, &routes);
        assert_eq!(legs.len(), 2 * 6 * (s.sampling.corridor_density + 1));
        // A relay chain out of the depot and the cluster: the chain's λ2 is far below λ_req.
        let mut q = cluster();
        q.extend((1..6).map(|i| [200.0 + 550.0 * i as f64, 700.0, 120.0]));
        let pts: Vec<[f64; 3]> = smp
            .terminal
            .iter()
            .chain(&smp.vertical)
            .chain(&smp.corridor)
            .chain(&legs)
            .copied()
            .collect();
        let before = e2e_covered(&s, &ch, &q, &pts);
        let joined_before = backhaul::analyse(&s, &ch, &q).reaches_depot;

        let p = prune(&s, &ch, &smp, &q, PruneRule::EndToEnd, &legs);
        assert_eq!(p.kept.len() + p.removed.len(), q.len());
        assert!(!p.removed.is_empty(), "redundant stations must be pruned");
        // The literal rule drops none of them: the chain keeps C_conn below 1.
        assert!(backhaul::analyse(&s, &ch, &q).c_conn < 1.0);
        assert!(
            prune(&s, &ch, &smp, &q, PruneRule::Paper, &legs)
                .removed
                .is_empty()
        );

        let after = e2e_covered(&s, &ch, &p.kept, &pts);
        let lost = before
            .iter()
            .zip(&after)
            .filter(|(b, a)| **b && !**a)
            .count();
        assert_eq!(lost, 0, "{lost} points lost end-to-end C2");
        let joined_after = backhaul::analyse(&s, &ch, &p.kept).reaches_depot;
        let kept_joined = q
            .iter()
            .zip(&joined_before[1..])
            .filter(|(x, j)| **j && p.kept.contains(x))
            .count();
        assert_eq!(
            joined_after[1..].iter().filter(|j| **j).count(),
            kept_joined
        );
        let base = coverage::c_syn(&s, &ch, &smp, &q);
        assert!(coverage::c_syn(&s, &ch, &smp, &p.kept) >= base - s.weights.prune_epsilon);
    }

    #[test]
    fn rule_names() {
        assert_eq!("end_to_end".parse::<PruneRule>(), Ok(PruneRule::EndToEnd));
        assert_eq!(PruneRule::default(), PruneRule::EndToEnd);
        assert_eq!(PruneRule::Paper.to_string(), "paper");
    }
}
