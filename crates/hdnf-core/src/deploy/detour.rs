//! `mincover`'s legs as needed ([`super::MinCover::detour`], the built-in `mincover_detour`):
//! how far a UAV must detour when it keeps to the covered airspace, and the cover that makes a
//! leg demand only when that detour is too long.

use super::flights::Flights;
use super::mincover::{CandidateGraph, CoverProblem, FlownDemand, MinCover, solve_cover};
use super::{DeployContext, DeployError, Deployed, FlownLegs, SnapshotFn};
use crate::channel::{Channel, db_to_lin};
use crate::route::RoutePlanner;
use crate::scenario::Scenario;

/// The flight layer's airspace on a grid of about 50 × 50 cells, to tell how far a UAV must
/// detour when it keeps to the covered airspace: the A* refuses an outage where it can, so a
/// leg whose straight line is not covered bends round the gap.
pub(super) struct CoveredGrid<'a> {
    s: &'a Scenario,
    ch: &'a Channel,
    pitch_m: f64,
    nx: usize,
    ny: usize,
    z_m: f64,
    need_w: f64,
    r_cull_m: f64,
    /// Cells no UAV may enter (inside a no-fly zone at the flight layer).
    closed: Vec<bool>,
}

/// The grid's cost of a straight move and of a diagonal one (octile distance, in tenths of a
/// cell).
const STRAIGHT: u32 = 10;
const DIAGONAL: u32 = 14;

impl<'a> CoveredGrid<'a> {
    pub(super) fn new(s: &'a Scenario, ch: &'a Channel, margin_db: f64) -> Self {
        let [w, h] = s.area_m;
        let pitch_m = (w.max(h) / 50.0).max(1.0);
        let (nx, ny) = (
            ((w / pitch_m).ceil() as usize).max(1),
            ((h / pitch_m).ceil() as usize).max(1),
        );
        let z_m = super::demand::flight_layer_m(s);
        let airspace = crate::airspace::Airspace::of(s);
        let mut closed = vec![false; nx * ny];
        if !airspace.is_empty() {
            for (c, x) in closed.iter_mut().enumerate() {
                let (ix, iy) = (c % nx, c / nx);
                let q = [
                    (ix as f64 + 0.5) * pitch_m,
                    (iy as f64 + 0.5) * pitch_m,
                    z_m,
                ];
                *x = airspace.zone_at(q).is_some();
            }
        }
        CoveredGrid {
            s,
            ch,
            pitch_m,
            nx,
            ny,
            z_m,
            need_w: db_to_lin(s.radio.ctrl_sinr_db + margin_db) * ch.noise_w,
            r_cull_m: crate::channel::cover_radius_m(s, ch),
            closed,
        }
    }

    fn cell(&self, xy: [f64; 2]) -> usize {
        let ix = ((xy[0] / self.pitch_m).floor().max(0.0) as usize).min(self.nx - 1);
        let iy = ((xy[1] / self.pitch_m).floor().max(0.0) as usize).min(self.ny - 1);
        iy * self.nx + ix
    }

    /// Per cell, whether the depot or one of `bs` gives its centre `Γ_ctrl` plus the margin.
    fn covered(&self, bs: &[[f64; 3]]) -> Vec<bool> {
        let mut cov = vec![false; self.nx * self.ny];
        for &q in std::iter::once(&self.s.depot_m).chain(bs) {
            let r = self.r_cull_m;
            let lo = |v: f64| ((v - r) / self.pitch_m).floor().max(0.0) as usize;
            let hi = |v: f64, n: usize| (((v + r) / self.pitch_m).ceil().max(0.0) as usize).min(n);
            for iy in lo(q[1])..hi(q[1], self.ny) {
                for ix in lo(q[0])..hi(q[0], self.nx) {
                    let c = iy * self.nx + ix;
                    if cov[c] {
                        continue;
                    }
                    let p = [
                        (ix as f64 + 0.5) * self.pitch_m,
                        (iy as f64 + 0.5) * self.pitch_m,
                        self.z_m,
                    ];
                    cov[c] = self.ch.rx_power_w(q, p) >= self.need_w;
                }
            }
        }
        cov
    }

    /// Per leg `(from, to)`, the length of its shortest way through covered, open cells (its own
    /// two end cells always allowed) over the straight way on the same grid: 1 for a straight
    /// way, infinite for none. The search gives up beyond `1 + detour`.
    pub(super) fn detours(
        &self,
        bs: &[[f64; 3]],
        legs: &[super::demand::RouteLeg],
        detour: f64,
    ) -> Vec<f64> {
        use std::cmp::Reverse;
        use std::collections::BinaryHeap;
        let cov0 = self.covered(bs);
        let n = self.nx * self.ny;
        // Eroded by a cell: a way through keeps a cell's width from the edge of the coverage
        // (without it, a leg judged short flew an outage in 3 of 50 held-out plans).
        let cov: Vec<bool> = (0..n)
            .map(|c| {
                let (x, y) = ((c % self.nx) as i64, (c / self.nx) as i64);
                (-1..=1).all(|dy| {
                    (-1..=1).all(|dx| {
                        let (u, v) = (x + dx, y + dy);
                        u < 0
                            || v < 0
                            || u >= self.nx as i64
                            || v >= self.ny as i64
                            || cov0[v as usize * self.nx + u as usize]
                    })
                })
            })
            .collect();
        let mut dist = vec![u32::MAX; n];
        let mut touched: Vec<usize> = Vec::new();
        // Octile distance between two cells: the straight way, and a lower bound on any way.
        let octile = |a: usize, b: usize| {
            let (dx, dy) = (
                (a % self.nx).abs_diff(b % self.nx) as u32,
                (a / self.nx).abs_diff(b / self.nx) as u32,
            );
            STRAIGHT * dx.max(dy) + (DIAGONAL - STRAIGHT) * dx.min(dy)
        };
        legs.iter()
            .map(|leg| {
                let (ca, cb) = (self.cell(leg.from), self.cell(leg.to));
                let straight = octile(ca, cb);
                if straight == 0 {
                    return 1.0;
                }
                // Cells farther than `limit` from the start are not passed through, so the way
                // found is the shortest whose last cell before the goal lies within `limit`:
                // at most `limit + DIAGONAL`, the bound on any cell worth a look. An A* on the
                // octile distance (consistent, so a cell leaves the heap at its distance) finds
                // it looking at fewer cells than a search from the start in every direction.
                let limit = (straight as f64 * (1.0 + detour)).floor() as u32;
                for &c in &touched {
                    dist[c] = u32::MAX;
                }
                touched.clear();
                let mut heap = BinaryHeap::new();
                dist[ca] = 0;
                touched.push(ca);
                heap.push(Reverse((straight, ca)));
                while let Some(Reverse((f, c))) = heap.pop() {
                    let d = dist[c];
                    if f != d + octile(c, cb) {
                        continue;
                    }
                    if c == cb {
                        return d as f64 / straight as f64;
                    }
                    if d > limit {
                        continue;
                    }
                    let (x, y) = ((c % self.nx) as i64, (c / self.nx) as i64);
                    for (ddx, ddy) in [
                        (1, 0),
                        (-1, 0),
                        (0, 1),
                        (0, -1),
                        (1, 1),
                        (1, -1),
                        (-1, 1),
                        (-1, -1),
                    ] {
                        let (u, v) = (x + ddx, y + ddy);
                        if u < 0 || v < 0 || u >= self.nx as i64 || v >= self.ny as i64 {
                            continue;
                        }
                        let e = v as usize * self.nx + u as usize;
                        if e != cb && (!cov[e] || self.closed[e]) {
                            continue;
                        }
                        let step = if ddx != 0 && ddy != 0 {
                            DIAGONAL
                        } else {
                            STRAIGHT
                        };
                        let nd = d + step;
                        let nf = nd + octile(e, cb);
                        if nd < dist[e] && nf <= limit + DIAGONAL {
                            if dist[e] == u32::MAX {
                                touched.push(e);
                            }
                            dist[e] = nd;
                            heap.push(Reverse((nf, e)));
                        }
                    }
                }
                f64::INFINITY
            })
            .collect()
    }
}

/// Marks as `long` the bends (`extra_m`, how much longer than its straight line a leg is flown,
/// m) that a route's schedule cannot take, route by route (`legs_of[u]`: the legs of
/// `routes[u]`, in order). From the shortest up, a bend is kept when Stage One's schedule of the
/// route ([`hdnf_vrp::route_schedule_with_extra`] on `inst`), with every bend kept so far and
/// this one at `1 / budget` of its length, stays within the battery and every window; the others
/// become `long`. A leg already `long` is not counted.
fn over_budget(
    inst: &hdnf_vrp::Instance,
    routes: &[Vec<usize>],
    legs_of: &[std::ops::Range<usize>],
    extra_m: &[f64],
    budget: f64,
    long: &mut [bool],
) {
    for (route, legs) in routes.iter().zip(legs_of) {
        let mut bends: Vec<usize> = legs
            .clone()
            .filter(|&g| !long[g] && extra_m[g] > 0.0)
            .collect();
        bends.sort_by(|&a, &b| extra_m[a].total_cmp(&extra_m[b]).then(a.cmp(&b)));
        let mut kept = vec![0.0; legs.len()];
        for g in bends {
            kept[g - legs.start] = extra_m[g] / budget;
            if !hdnf_vrp::route_schedule_with_extra(inst, route, &kept).feasible {
                kept[g - legs.start] = 0.0;
                long[g] = true;
            }
        }
    }
}

/// A cover of the legs as needed: its stations, and how many of its bends Stage One's
/// schedules could not take at their full length.
pub(super) type CoverWithRisk = (Vec<[f64; 3]>, usize);

/// What every cover of the legs as needed reads, built once per deployment
/// ([`MinCover::as_needed_setup`]): Stage One's legs, the covered grid, each route's legs,
/// their straight lengths, the schedule they are judged by, and the covering problem.
pub(super) struct AsNeeded<'a> {
    legs: Vec<super::demand::RouteLeg>,
    grid: CoveredGrid<'a>,
    legs_of: Vec<std::ops::Range<usize>>,
    straight_m: Vec<f64>,
    inst: hdnf_vrp::Instance,
    p: CoverProblem,
    coverable: Vec<bool>,
    /// What is to be covered, and the longest detour a leg may take.
    demand: FlownDemand,
    detour: f64,
    /// The route planners of the covers that have finished, for the next to fly its legs on
    /// (moved to its sources: a planner gives the same paths whatever it planned before).
    planners: std::sync::Mutex<Vec<RoutePlanner>>,
}

impl MinCover {
    /// [`AsNeeded`] for `ctx`'s routes and `demand`, on the candidates of `graph`.
    pub(super) fn as_needed_setup<'a>(
        &self,
        ctx: &DeployContext<'a>,
        graph: CandidateGraph,
        demand: &FlownDemand,
        detour: f64,
    ) -> AsNeeded<'a> {
        let (s, ch) = (ctx.scenario, ctx.channel);
        let legs = super::demand::route_legs(s, ctx.routes);
        let grid = CoveredGrid::new(s, ch, self.margin_db);
        // Each route's legs, and the schedule that says which bends it can take.
        let mut legs_of: Vec<std::ops::Range<usize>> = Vec::with_capacity(ctx.routes.len());
        for r in ctx.routes {
            let first = legs_of.last().map_or(0, |l| l.end);
            let stops = crate::plan::route_stops(s, r).0.len();
            legs_of.push(first..first + stops.saturating_sub(1));
        }
        let straight_m: Vec<f64> = legs
            .iter()
            .map(|l| (l.to[0] - l.from[0]).hypot(l.to[1] - l.from[1]))
            .collect();
        let inst = crate::plan::stage_one_instance(s, ctx.energy_reserve);
        let n = demand.points.len();
        let p = CoverProblem::over(
            s,
            ch,
            graph,
            demand.points.clone(),
            &vec![self.margin_db; n],
        );
        let coverable = p.coverable();
        AsNeeded {
            legs,
            grid,
            legs_of,
            straight_m,
            inst,
            p,
            coverable,
            planners: std::sync::Mutex::new(Vec::new()),
            demand: demand.clone(),
            detour,
        }
    }
}

/// One cover of the legs as needed, resumable at each of its checks by the A*
/// ([`CoverRun::advance`]): it starts from the task columns alone and makes a leg demand only
/// when the covered airspace would make its UAV detour by more than `detour` of its length
/// ([`CoveredGrid::detours`]), round by round, then when the A* flies it badly. Its outcome:
/// the stations, with the number of bends that Stage One's schedules could not take at their
/// full length (the route budget counts them at `1 / route_budget`), what
/// [`MinCover::restarts`] compares; `None` when a coverable column is left uncovered, or the
/// demand does not settle within the rounds.
pub(super) struct CoverRun {
    mc: MinCover,
    flights: Flights,
    full: bool,
    active: Vec<bool>,
    set: Vec<usize>,
    round: usize,
    /// The legs the A* is to fly before the cover is known to hold: `Some` while the run waits
    /// at a check.
    bent: Option<Vec<bool>>,
    outcome: Option<Option<CoverWithRisk>>,
    /// The A*'s flights on the stations of a cover that holds, at its end.
    flown: Option<FlownLegs>,
}

impl CoverRun {
    /// A run of `mc`'s cover (its tie seed and settings) on `setup`, before its first round.
    pub(super) fn new(mc: MinCover, setup: &AsNeeded<'_>) -> Self {
        CoverRun {
            mc,
            flights: Flights::new(setup.legs.len()),
            full: false,
            active: setup.demand.column.clone(),
            set: Vec::new(),
            round: 0,
            bent: None,
            outcome: None,
            flown: None,
        }
    }

    /// Its stations so far.
    pub(super) fn stations(&self) -> usize {
        self.set.len()
    }

    /// `Some` once it has finished.
    pub(super) fn outcome(&self) -> Option<&Option<CoverWithRisk>> {
        self.outcome.as_ref()
    }

    /// The stations of a cover that held, with the A*'s flights on them.
    fn held(&self) -> Option<Deployed> {
        let (bs, _) = self.outcome.as_ref()?.as_ref()?;
        Some(Deployed {
            bs: bs.clone(),
            flown: self.flown.clone(),
        })
    }

    /// Runs to the end.
    pub(super) fn finish(
        &mut self,
        ctx: &DeployContext<'_>,
        setup: &AsNeeded<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<(), DeployError> {
        while self.outcome.is_none() {
            self.advance(ctx, setup, snapshot)?;
        }
        Ok(())
    }

    /// Runs the A*'s check it waits at, if any, and then its rounds up to the next check or
    /// its end. The rounds before the demand settles run one round of swaps; the full swaps run
    /// once it has, and the legs are looked at again after them, since a swap moves a station.
    pub(super) fn advance(
        &mut self,
        ctx: &DeployContext<'_>,
        setup: &AsNeeded<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<(), DeployError> {
        let (s, ch) = (ctx.scenario, ctx.channel);
        let AsNeeded {
            legs,
            grid,
            legs_of,
            straight_m,
            inst,
            p,
            coverable,
            planners,
            demand,
            detour,
        } = setup;
        let detour = *detour;
        let mc = &self.mc;
        let quick = MinCover {
            swap_rounds: 1,
            cover_rounds: 1,
            ..mc.clone()
        };
        let budget = |extra: &[f64], long: &mut [bool]| {
            if let Some(b) = mc.route_budget {
                over_budget(inst, ctx.routes, legs_of, extra, b, long);
            }
        };
        let n = demand.points.len();
        let pos = |set: &[usize]| set.iter().map(|&k| p.cands[k]).collect::<Vec<_>>();
        if let Some(bent) = self.bent.take() {
            // The grid is a proxy: the A* itself flies every leg that is left out of the
            // demand and bends on the grid, and one it cannot fly without an outage, or only
            // with a longer detour, becomes demand. (A leg straight on the eroded grid keeps a
            // cell's width inside the coverage.)
            let flown = self.flights.flown_long(
                planners,
                s,
                ch,
                &pos(&self.set),
                legs,
                &bent,
                detour,
                mc.path_margin_db,
            );
            let mut long: Vec<bool> = flown.iter().map(|f| f.0).collect();
            // Legs straight on the grid are flown about straight.
            let extra: Vec<f64> = (0..legs.len())
                .map(|g| if bent[g] { flown[g].1 } else { 0.0 })
                .collect();
            budget(&extra, &mut long);
            if !long.contains(&true) {
                // The bends a schedule could not take at their full length: the risk that the
                // plan loses a task to them.
                let mut strict = vec![false; legs.len()];
                over_budget(inst, ctx.routes, legs_of, &extra, 1.0, &mut strict);
                let risk = strict.iter().filter(|&&l| l).count();
                self.outcome = Some(Some((pos(&self.set), risk)));
                self.flown = self.flights.flown();
                self.flights.release(planners);
                return Ok(());
            }
            self.demand_long(demand, &long);
        }
        while self.round < self.mc.detour_rounds {
            self.round += 1;
            let set = solve_cover(
                if self.full { &self.mc } else { &quick },
                p,
                s.ecsn.max_bs,
                &self.set,
                Some(&self.active),
                None,
                &mut |set| snapshot(&pos(set)),
            )
            .ok_or(DeployError::Cancelled)?;
            self.set = set;
            let count = p.counts(&self.set);
            if (0..n).any(|i| demand.column[i] && coverable[i] && count[i] == 0) {
                self.outcome = Some(None);
                self.flights.release(planners);
                return Ok(());
            }
            let mut open_leg = vec![false; legs.len()];
            for (i, a) in self.active.iter().enumerate() {
                if let Some(g) = demand.leg[i]
                    && !*a
                {
                    open_leg[g] = true;
                }
            }
            let ratio = grid.detours(&pos(&self.set), legs, detour);
            let mut long: Vec<bool> = (0..legs.len())
                .map(|g| open_leg[g] && ratio[g] > 1.0 + detour)
                .collect();
            let extra: Vec<f64> = (0..legs.len())
                .map(|g| {
                    if open_leg[g] {
                        (ratio[g] - 1.0) * straight_m[g]
                    } else {
                        0.0
                    }
                })
                .collect();
            let mc = &self.mc;
            if let Some(b) = mc.route_budget {
                over_budget(inst, ctx.routes, legs_of, &extra, b, &mut long);
            }
            if !long.contains(&true) {
                if !self.full {
                    self.full = true;
                    continue;
                }
                self.bent = Some(
                    (0..legs.len())
                        .map(|g| open_leg[g] && ratio[g] > 1.0)
                        .collect(),
                );
                return Ok(());
            }
            self.demand_long(demand, &long);
        }
        // Not settled within the rounds: every leg is demand.
        self.outcome = Some(None);
        self.flights.release(planners);
        Ok(())
    }

    /// Every sample of the legs marked `long` becomes demand.
    fn demand_long(&mut self, demand: &FlownDemand, long: &[bool]) {
        for (i, a) in self.active.iter_mut().enumerate() {
            if demand.leg[i].is_some_and(|g| long[g]) {
                *a = true;
            }
        }
    }
}

impl MinCover {
    /// The best of the covers of the legs as needed ([`CoverRun`]): the first (tie seed
    /// [`MinCover::tie_seed`]), then [`MinCover::restarts`] more with the greedy's ties broken
    /// at random (tie seeds `1..=restarts`). Of those whose bends, at their full length, break
    /// no more of Stage One's schedules than the first's do, the fewest stations, the first of
    /// equals, with the A*'s flights on its stations; `None` when no cover holds.
    ///
    /// On the pool, the first runs to its end (its deployments reach `snapshot` on this thread
    /// as they come, and `snapshot` may stop them all), while the others run to their first
    /// check by the A*. Then the others go on check by check, the two with the fewest stations
    /// (the first of equals) at a time, while they could still beat the best finished cover
    /// (each new best is shown to `snapshot`, which may stop them): a check only adds demand,
    /// so a cover rarely ends with fewer stations than it has at a check, and most covers are
    /// dropped before the A* flies their legs. When the first cover does not hold, every cover
    /// runs to its end, and the first that holds sets the bar.
    pub(super) fn best_cover_as_needed(
        &self,
        ctx: &DeployContext<'_>,
        setup: &AsNeeded<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Option<Deployed>, DeployError> {
        let covers: Vec<usize> = (0..=self.restarts).collect();
        let (runs, stopped) = crate::par::map_reporting(
            &covers,
            |&k, report| {
                let mc = match k {
                    0 => self.clone(),
                    k => MinCover {
                        tie_seed: Some(k as u64),
                        ..self.clone()
                    },
                };
                let mut run = CoverRun::new(mc, setup);
                if k == 0 {
                    run.finish(ctx, setup, &mut |bs| report.report(bs.to_vec()))
                } else {
                    run.advance(ctx, setup, &mut |_| report.going())
                }
                .map(|_| run)
            },
            |bs: Vec<[f64; 3]>| snapshot(&bs),
        );
        // A stop that came too late for the covers to hear (the first cover had sent its last
        // snapshot) still stops the deployment.
        if stopped {
            return Err(DeployError::Cancelled);
        }
        let mut runs = runs.into_iter();
        let first = runs.next().ok_or(DeployError::Cancelled)?;
        let go_on = |_: &[[f64; 3]]| true;
        let first = first?;
        let mut others = runs.collect::<Result<Vec<_>, _>>()?;
        let Some(Some((bs0, r0))) = first.outcome().cloned() else {
            // The first does not hold: the first cover that does sets the bar.
            for run in others.iter_mut() {
                run.finish(ctx, setup, &mut go_on.clone())?;
            }
            let mut best: Option<&CoverRun> = None;
            let mut bar = None;
            for run in &others {
                let Some(Some((bs, risk))) = run.outcome() else {
                    continue;
                };
                let r0 = *bar.get_or_insert(*risk);
                if *risk <= r0 && best.is_none_or(|b| b.stations() > bs.len()) {
                    best = Some(run);
                }
            }
            return Ok(best.and_then(CoverRun::held));
        };
        // (stations, index): the best finished cover, and what a cover must stay under.
        let mut best = ((bs0.len(), 0), bs0);
        loop {
            let mut open: Vec<((usize, usize), usize)> = others
                .iter()
                .enumerate()
                .filter(|(_, r)| r.outcome().is_none())
                .map(|(i, r)| ((r.stations(), i + 1), i))
                .filter(|(key, _)| *key < best.0)
                .collect();
            if open.is_empty() {
                break;
            }
            open.sort_unstable();
            let picks: Vec<usize> = open.iter().take(2).map(|o| o.1).collect();
            if let [i, j] = picks[..] {
                let (lo, hi) = (i.min(j), i.max(j));
                let (a, b) = others.split_at_mut(hi);
                let (ra, rb) = crate::par::join(
                    || a[lo].advance(ctx, setup, &mut go_on.clone()),
                    || b[0].advance(ctx, setup, &mut go_on.clone()),
                );
                ra?;
                rb?;
            } else {
                others[picks[0]].advance(ctx, setup, &mut go_on.clone())?;
            }
            let was = best.0;
            for &i in &picks {
                if let Some(Some((bs, risk))) = others[i].outcome()
                    && *risk <= r0
                    && (bs.len(), i + 1) < best.0
                {
                    best = ((bs.len(), i + 1), bs.clone());
                }
            }
            if best.0 != was && !snapshot(&best.1) {
                return Err(DeployError::Cancelled);
            }
        }
        let winner = match best.0.1 {
            0 => &first,
            i => &others[i - 1],
        };
        Ok(winner.held())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_route_keeps_the_bends_its_schedule_can_take_shortest_first() {
        // One UAV, 10 m/s, two tasks 1 km apart whose windows close at 200 s and 400 s; no
        // energy limit. Legs: depot → A, A → B, B → depot.
        let c = |id, x: f64, due_s| hdnf_vrp::Customer {
            id,
            pos: [x, 0.0],
            demand: 1.0,
            ready_s: 0.0,
            due_s,
            service_s: 0.0,
        };
        let inst = hdnf_vrp::Instance {
            depot_pos: [0.0, 0.0],
            depot_due_s: None,
            customers: vec![c(1, 1000.0, 200.0), c(2, 2000.0, 400.0)],
            vehicles: 1,
            capacity: 10.0,
            speed: 10.0,
            energy: None,
            objective: hdnf_vrp::Objective::Distance,
        };
        let routes = vec![vec![0, 1]];
        let legs_of: Vec<std::ops::Range<usize>> = std::iter::once(0..3).collect();
        // A is reached at 100 s and B at 200 s: room for 1 000 m of bends before A, 2 000 m
        // before B in all, and any after B.
        let check = |extra: &[f64], budget: f64| {
            let mut long = vec![false; 3];
            over_budget(&inst, &routes, &legs_of, extra, budget, &mut long);
            long
        };
        assert_eq!(check(&[900.0, 900.0, 5000.0], 1.0), [false, false, false]);
        // 1 200 m before A is too late for A; the rest fits.
        assert_eq!(check(&[1200.0, 900.0, 5000.0], 1.0), [true, false, false]);
        // 900 + 1 500 before B: the shorter bend is kept, the longer one goes.
        assert_eq!(check(&[900.0, 1500.0, 0.0], 1.0), [false, true, false]);
        // At a budget of 2 each bend counts half, and both fit.
        assert_eq!(check(&[900.0, 1500.0, 0.0], 2.0), [false, false, false]);
    }
}
