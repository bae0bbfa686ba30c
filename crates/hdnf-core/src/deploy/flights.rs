//! The A*'s flights of the legs that `mincover_detour` leaves out of the demand
//! ([`Flights`]): a leg counts only when the A* flies it without an outage, within its detour
//! and with a margin all along, and a flight is kept from one cover round to the next while the
//! change of the stations cannot affect it.

use crate::channel::Channel;
use crate::route::{RoutePlanner, TrackedLeg};
use crate::scenario::Scenario;

/// The A*'s flights of the legs left out of the demand, from one cover of the legs as needed to
/// the next: a leg whose searches the change of the stations cannot affect keeps its path (the
/// re-planner's rule, [`RoutePlanner::leg_may_change`]), so each round flies again only the legs
/// near the stations that came, went or moved, and gives what flying every leg from scratch
/// gives.
pub(super) struct Flights {
    planner: Option<RoutePlanner>,
    /// Per leg, its last flight, while it is known to hold on the planner's sources.
    memo: Vec<Option<TrackedLeg>>,
}

impl Flights {
    /// No flight yet, for `legs` legs.
    pub(super) fn new(legs: usize) -> Self {
        Flights {
            planner: None,
            memo: (0..legs).map(|_| None).collect(),
        }
    }

    /// The flights kept, on the planner's sources: what flying those legs there from scratch
    /// gives (`None` before the first check).
    pub(super) fn flown(&self) -> Option<super::FlownLegs> {
        let planner = self.planner.as_ref()?;
        Some(super::FlownLegs {
            sources: planner.sources().to_vec(),
            legs: self
                .memo
                .iter()
                .map(|m| m.as_ref().map(|t| t.leg.clone()))
                .collect(),
        })
    }

    /// Hands the planner to `planners`, for another cover; the flights are forgotten.
    pub(super) fn release(&mut self, planners: &std::sync::Mutex<Vec<RoutePlanner>>) {
        if let Some(p) = self.planner.take() {
            planners.lock().unwrap_or_else(|p| p.into_inner()).push(p);
        }
        self.memo.iter_mut().for_each(|m| *m = None);
    }

    /// Per leg, whether it is `open` (not all of it demand) and the A* on the stations `bs`
    /// flies it with an outage, with less than `margin_db` over `Γ_ctrl` somewhere, or with a
    /// horizontal detour of more than `detour` of its straight length (and a grid cell); and
    /// how much longer than its straight line the A* flies it horizontally, m (0 for a leg not
    /// flown).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn flown_long(
        &mut self,
        planners: &std::sync::Mutex<Vec<RoutePlanner>>,
        s: &Scenario,
        ch: &Channel,
        bs: &[[f64; 3]],
        legs: &[super::demand::RouteLeg],
        open: &[bool],
        detour: f64,
        margin_db: f64,
    ) -> Vec<(bool, f64)> {
        let bh = crate::backhaul::analyse(s, ch, bs);
        let sources = crate::backhaul::c2_sources_of(s, bs, &bh);
        if self.planner.is_none() {
            self.planner = planners.lock().unwrap_or_else(|p| p.into_inner()).pop();
            self.memo.iter_mut().for_each(|m| *m = None);
        }
        let planner = planner_on(&mut self.planner, &mut self.memo, s, ch, sources);
        // The A* keeps `Γ_ctrl` along its path; a bent path may keep no more, so a dip between
        // the simulation's samples could be an outage. A path counts only with `margin_db` all
        // along.
        let pitch_m = s.area_m[0].max(s.area_m[1]) / 50.0;
        legs.iter()
            .zip(open)
            .zip(self.memo.iter_mut())
            .map(|((leg, &open), memo)| {
                if !open {
                    return (false, 0.0);
                }
                let flown = &memo
                    .get_or_insert_with(|| {
                        planner.plan_leg_tracked(leg.from, leg.to, leg.move_weight_per_m)
                    })
                    .leg;
                let flat = |p: [f64; 2]| [p[0], p[1], 0.0];
                let straight = dist_m(flat(leg.from), flat(leg.to));
                let length: f64 = flown
                    .points_m
                    .windows(2)
                    .map(|w| dist_m([w[0][0], w[0][1], 0.0], [w[1][0], w[1][1], 0.0]))
                    .sum();
                let bad = !flown.feasible
                    || length > (1.0 + detour) * straight + pitch_m
                    || !planner.keeps_margin(&flown.points_m, margin_db);
                (bad, (length - straight).max(0.0))
            })
            .collect()
    }
}

/// The planner on `sources`: the last one moved to them, with the flights in `memo` they may
/// change forgotten, or a new one.
fn planner_on<'p>(
    slot: &'p mut Option<RoutePlanner>,
    memo: &mut [Option<TrackedLeg>],
    s: &Scenario,
    ch: &Channel,
    sources: Vec<[f64; 3]>,
) -> &'p mut RoutePlanner {
    let kept = slot.as_mut().is_some_and(|p| {
        let Some(change) = p.set_sources(sources.clone(), false) else {
            return false;
        };
        let open = change.s_max_changed.then(|| p.open_nodes());
        for m in memo.iter_mut() {
            if m.as_ref()
                .is_some_and(|t| p.leg_may_change(t, Some(&change), open.as_ref()))
            {
                *m = None;
            }
        }
        true
    });
    if !kept {
        memo.iter_mut().for_each(|m| *m = None);
        *slot = None;
    }
    slot.get_or_insert_with(|| RoutePlanner::with_sources(s, ch.clone(), sources))
}

/// The distance between two points, m.
pub(super) fn dist_m(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt()
}
