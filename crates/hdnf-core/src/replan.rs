//! Interactive re-planning: the A* routes, the mission simulation and the metrics of fixed
//! Stage One routes, kept up to date while the stations move one at a time.
//!
//! [`Replanner::move_station`] gives exactly what planning from scratch on the moved deployment
//! gives ([`Replanner::new`] with the same routes), but re-plans only the legs the move can
//! change. With orthogonal interference a station reaches no further than
//! [`crate::channel::cover_radius_m`]: beyond it, it lifts no node and no point to `Γ_ctrl`,
//! and changes no class or penalty of the A*. So each leg's searches record the lattice nodes
//! they asked for and expanded ([`RoutePlanner::track_nodes`]) and the edge checks they ran. A
//! move (with `radio.c2_end_to_end` it can also change which stations the backhaul joins to the
//! depot) computes `S` again at the memoised nodes within that radius of every C2 source that
//! moved, appeared or disappeared, and re-plans a leg only if one of its searches expanded a
//! node whose `S` changed or asked for one whose `S` rose, or one of its edge checks now
//! answers differently; or its search used the penalty bound of long legs and the bound on `S`
//! rose in the bound's shadow ([`hdnf_astar::ColumnCostToGo::shadow`]); or it has no
//! C2-feasible path and the outage bounds its searches read at the nodes they asked for
//! changed, or the way they branched (the bounds read nodes it never asked for:
//! [`RoutePlanner::bound_digest`] computes them again). Otherwise its searches would return the same paths
//! ([`hdnf_astar::Searcher::search_spec`] says why). Co-channel interference re-plans every
//! leg (a station's interference reaches everywhere). A move that changes `S_max` of eq. 33
//! changes the penalty of every open node, and re-plans every leg whose searches asked for
//! one; a leg that crossed only blocked nodes (a region cut off from the depot) keeps its path.
//!
//! The simulation and the coverage metrics are recomputed in full after every move; they are
//! cheap next to the A*.
//!
//! ```
//! use hdnf_core::generator::{generate, GenSpec};
//! use hdnf_core::replan::Replanner;
//! let mut s = generate(&GenSpec { area_m: 1500.0, tasks: 4, max_bs: 4, seed: 1 });
//! s.sampling.grid_k = 30;
//! let bs = vec![[400.0, 400.0, 100.0], [1000.0, 800.0, 100.0]];
//! let routes: Vec<Vec<u64>> = vec![s.tasks.iter().map(|t| t.id).collect()];
//! let mut r = Replanner::new(&s, &bs, &routes).unwrap();
//! let moved = r.move_station(1, [1100.0, 900.0, 120.0]).unwrap();
//! assert_eq!(moved.deployment.bs[1], [1100.0, 900.0, 120.0]);
//! assert_eq!(moved.uavs.len(), 1);
//! ```

use serde::{Deserialize, Serialize};

use crate::backhaul;
use crate::c2::C2Field;
use crate::channel::Channel;
use crate::deploy;
use crate::plan::{self, Metrics, UavOut};
use crate::route::{RoutePlanner, SourceChange, TrackedLeg};
use crate::scenario::{Scenario, limits};
use crate::sim::PlannedUav;

mod session;
pub use session::{RecordedSession, RecordedStep, SLICE_CELLS, StepTime};

/// Why a re-planner could not be built or moved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReplanError {
    /// A route names a task the scenario lacks.
    #[error("routes[{uav}]: no task has id {id}")]
    UnknownTask {
        /// The route.
        uav: usize,
        /// The id.
        id: u64,
    },
    /// A task appears twice in the routes.
    #[error("routes[{uav}]: task {id} is already in a route")]
    DuplicateTask {
        /// The route.
        uav: usize,
        /// The id.
        id: u64,
    },
    /// More routes than UAVs.
    #[error("routes: {got} routes for {uavs} UAVs")]
    TooManyRoutes {
        /// Routes given.
        got: usize,
        /// `fleet.uavs`.
        uavs: usize,
    },
    /// Too many stations.
    #[error("bs: at most {max} stations, got {got}")]
    TooManyStations {
        /// The limit.
        max: usize,
        /// Given.
        got: usize,
    },
    /// A station index out of range.
    #[error("station {index} does not exist ({count} stations)")]
    NoSuchStation {
        /// The index.
        index: usize,
        /// Stations.
        count: usize,
    },
    /// A position that is not finite.
    #[error("bs[{index}]: the position must be finite")]
    NotFinite {
        /// The station.
        index: usize,
    },
}

/// The deployment part of a re-plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplanDeployment {
    /// Stations `[x, y, h]`, m.
    pub bs: Vec<[f64; 3]>,
    /// For each station, whether the backhaul joins it to the depot.
    pub reaches_depot: Vec<bool>,
    /// Backhaul links `[i, j]` (0 is the depot, station k is k + 1).
    pub links: Vec<[usize; 2]>,
}

/// What the last update did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ReplanStats {
    /// Legs of all routes.
    pub legs_total: usize,
    /// Legs whose A* ran again.
    pub legs_replanned: usize,
    /// Every leg was re-planned (see [`ReplanStats::reason`]).
    pub full_rebuild: bool,
    /// Why: `first` (the first plan) and `co_channel` (interference reaches everywhere)
    /// re-plan every leg; `s_max` (the update changed `S_max` of eq. 33, and so the penalty
    /// of every open node) re-plans the legs whose searches asked for an open node, with the
    /// affected ones; empty when only the affected legs were re-planned.
    pub reason: &'static str,
}

/// The state after an update: the same members as a plan result's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Replanned {
    /// Stations and backhaul.
    pub deployment: ReplanDeployment,
    /// One per route, as in a plan result.
    pub uavs: Vec<UavOut>,
    /// SPEC §11's metrics.
    pub metrics: Metrics,
    /// What the update did.
    pub stats: ReplanStats,
}

/// Fixed Stage One routes on a deployment that moves.
pub struct Replanner {
    s: Scenario,
    ch: Channel,
    bs: Vec<[f64; 3]>,
    /// The C2 field of `bs` (its backhaul, C2 sources and the samples' powers), kept up to
    /// date as the stations move.
    field: C2Field,
    routes: Vec<Vec<usize>>,
    /// The drawn area and the no-fly zones: a station dragged into a zone, or out of the
    /// area, lands at the nearest allowed point, as a plan's stations do.
    airspace: crate::airspace::Airspace,
    planner: RoutePlanner,
    legs: Vec<Vec<TrackedLeg>>,
    current: Replanned,
    slice: SliceCache,
    /// See [`Replanner::set_parallel_legs`].
    parallel_min_work: Option<usize>,
    /// The search states of the forks of the last parallel update, for the next.
    spare_searchers: Vec<hdnf_astar::Searcher>,
}

/// The heatmap slice's received power from each source on its grid, by the source's position,
/// so that after a move [`Replanner::sinr_slice_db`] computes only the grids of the sources at
/// new positions (orthogonal interference, where the best SINR is a maximum over them).
#[derive(Default)]
struct SliceCache {
    /// The slice the grids are for: altitude (its bits) and side.
    key: Option<(u64, usize)>,
    grids: Vec<([u64; 3], Vec<f64>)>,
}

/// Largest slice side [`SliceCache`] keeps grids for (65 grids of 128² powers: 8.5 MB).
const SLICE_CACHE_MAX_N: usize = 128;

impl Replanner {
    /// Plans every route (task ids per UAV, in visit order) on the stations `bs`. The scenario
    /// must be valid ([`Scenario::validate`]); stations are clamped into the area and
    /// `ecsn.alt_m` as a plan's are.
    pub fn new(
        s: &Scenario,
        bs: &[[f64; 3]],
        routes: &[Vec<u64>],
    ) -> Result<Replanner, ReplanError> {
        if routes.len() > s.fleet.uavs.max(1) {
            return Err(ReplanError::TooManyRoutes {
                got: routes.len(),
                uavs: s.fleet.uavs,
            });
        }
        if bs.len() > limits::MAX_BS {
            return Err(ReplanError::TooManyStations {
                max: limits::MAX_BS,
                got: bs.len(),
            });
        }
        let mut seen = vec![false; s.tasks.len()];
        let mut idx = Vec::with_capacity(routes.len());
        for (uav, r) in routes.iter().enumerate() {
            let mut out = Vec::with_capacity(r.len());
            for &id in r {
                let i = s
                    .tasks
                    .iter()
                    .position(|t| t.id == id)
                    .ok_or(ReplanError::UnknownTask { uav, id })?;
                if std::mem::replace(&mut seen[i], true) {
                    return Err(ReplanError::DuplicateTask { uav, id });
                }
                out.push(i);
            }
            idx.push(out);
        }
        let airspace = crate::airspace::Airspace::of(s);
        let mut clamped = Vec::with_capacity(bs.len());
        for (index, q) in bs.iter().enumerate() {
            if !q.iter().all(|x| x.is_finite()) {
                return Err(ReplanError::NotFinite { index });
            }
            clamped.push(airspace.admit(s, deploy::clamp(s, *q)));
        }
        let field = C2Field::new(s, &clamped);
        let ch = field.channel().clone();
        let planner = RoutePlanner::with_sources(s, ch.clone(), field.sources().to_vec());
        let mut r = Replanner {
            s: s.clone(),
            ch,
            field,
            bs: clamped,
            routes: idx,
            airspace,
            planner,
            legs: Vec::new(),
            current: Replanned {
                deployment: ReplanDeployment {
                    bs: Vec::new(),
                    reaches_depot: Vec::new(),
                    links: Vec::new(),
                },
                uavs: Vec::new(),
                metrics: empty_metrics(),
                stats: ReplanStats {
                    legs_total: 0,
                    legs_replanned: 0,
                    full_rebuild: true,
                    reason: "first",
                },
            },
            slice: SliceCache::default(),
            parallel_min_work: Some(PARALLEL_MIN_WORK),
            spare_searchers: Vec::new(),
        };
        r.plan_all("first");
        Ok(r)
    }

    /// The current state.
    pub fn result(&self) -> &Replanned {
        &self.current
    }

    /// The stations, clamped.
    pub fn stations(&self) -> &[[f64; 3]] {
        &self.bs
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.s
    }

    /// The C2 sources the routes are planned on (the depot first).
    pub fn sources(&self) -> &[[f64; 3]] {
        self.planner.sources()
    }

    /// [`sinr_slice_db`] of the current C2 sources, the same values; with orthogonal
    /// interference each source's grid is kept by its position, so a move recomputes only the
    /// grids of the sources that moved or joined at a new position.
    pub fn sinr_slice_db(&mut self, alt_m: f64, n: usize) -> Vec<f32> {
        let n = n.clamp(1, 512);
        if self.ch.interference != crate::scenario::Interference::Orthogonal
            || n > SLICE_CACHE_MAX_N
        {
            return sinr_slice_db(&self.s, &self.ch, self.planner.sources(), alt_m, n);
        }
        let key = (alt_m.to_bits(), n);
        if self.slice.key != Some(key) {
            self.slice = SliceCache {
                key: Some(key),
                grids: Vec::new(),
            };
        }
        // Keep the grids of every node a source can come from: the depot and the stations.
        let keep: Vec<[u64; 3]> = backhaul::nodes(&self.s, &self.bs)
            .iter()
            .map(|q| q.map(f64::to_bits))
            .collect();
        self.slice.grids.retain(|(k, _)| keep.contains(k));
        let (cw, chh) = (self.s.area_m[0] / n as f64, self.s.area_m[1] / n as f64);
        let cell = |k: usize| {
            [
                ((k % n) as f64 + 0.5) * cw,
                ((k / n) as f64 + 0.5) * chh,
                alt_m,
            ]
        };
        let mut best = vec![0.0f64; n * n];
        for q in self.planner.sources() {
            let bits = q.map(f64::to_bits);
            let i = match self.slice.grids.iter().position(|(k, _)| *k == bits) {
                Some(i) => i,
                None => {
                    let ch = &self.ch;
                    let grid = crate::par::map_range(n * n, |k| ch.rx_power_w(*q, cell(k)));
                    self.slice.grids.push((bits, grid));
                    self.slice.grids.len() - 1
                }
            };
            for (b, &p) in best.iter_mut().zip(&self.slice.grids[i].1) {
                if p > *b {
                    *b = p;
                }
            }
        }
        best.iter()
            .map(|&p| slice_value(p / self.ch.noise_w))
            .collect()
    }

    /// Moves station `index` to `to` (clamped into the area and `ecsn.alt_m`) and brings the
    /// routes, the simulation and the metrics up to date: the result equals planning from
    /// scratch on the moved stations.
    pub fn move_station(&mut self, index: usize, to: [f64; 3]) -> Result<&Replanned, ReplanError> {
        self.update(index, to, false)
    }

    /// One step of a drag: [`Self::move_station`], except that `S_max` of eq. 33 keeps its
    /// value from before the drag. `S_max` sits at the node closest to a source, so a
    /// dragged station that passes within a metre of a node, or that held the maximum,
    /// changes it slightly, and that changes every penalty and so every leg. Holding it keeps
    /// each step to the legs near the station; [`Self::end_drag`] then computes it again
    /// (re-planning every leg if it changed), which makes the result exact again.
    pub fn drag_station(&mut self, index: usize, to: [f64; 3]) -> Result<&Replanned, ReplanError> {
        self.update(index, to, true)
    }

    /// Ends a drag: computes `S_max` again; if it changed, re-plans every leg whose searches
    /// asked for an open node (`reason` `s_max`), else changes nothing (`legs_replanned` 0).
    pub fn end_drag(&mut self) -> &Replanned {
        let s_max = self.planner.refresh_s_max();
        self.plan_dirty(None, s_max);
        &self.current
    }

    fn update(
        &mut self,
        index: usize,
        to: [f64; 3],
        hold_s_max: bool,
    ) -> Result<&Replanned, ReplanError> {
        if index >= self.bs.len() {
            return Err(ReplanError::NoSuchStation {
                index,
                count: self.bs.len(),
            });
        }
        if !to.iter().all(|x| x.is_finite()) {
            return Err(ReplanError::NotFinite { index });
        }
        let to = self.airspace.admit(&self.s, deploy::clamp(&self.s, to));
        let mut bs = self.bs.clone();
        bs[index] = to;
        self.field.move_station(&self.s, index, to);
        let sources = self.field.sources().to_vec();
        self.bs = bs;
        if sources.as_slice() == self.planner.sources() {
            // The station relays no C2, before or after: no leg can change.
            self.plan_dirty(None, false);
            return Ok(&self.current);
        }
        match self.planner.set_sources(sources, hold_s_max) {
            None => {
                let sources = self.field.sources().to_vec();
                self.planner = RoutePlanner::with_sources(&self.s, self.ch.clone(), sources);
                self.plan_all("co_channel");
            }
            Some(c) => self.plan_dirty(Some(&c), c.s_max_changed),
        }
        Ok(&self.current)
    }

    fn plan_all(&mut self, reason: &'static str) {
        self.planner.track_nodes();
        self.planner.track_bounds();
        let mut jobs = Vec::new();
        for u in 0..self.routes.len() {
            let (stops, w) = plan::route_stops(&self.s, &self.routes[u]);
            for (l, pair) in stops.windows(2).enumerate() {
                // No search ran yet: ten nodes per lattice step of the straight line stand for
                // its work.
                let d = (pair[0][0] - pair[1][0]).hypot(pair[0][1] - pair[1][1]);
                let work = (10.0 * d / self.planner.lattice().cell_m[0]) as usize;
                jobs.push(LegJob {
                    u,
                    l,
                    from: pair[0],
                    to: pair[1],
                    w,
                    work,
                });
            }
        }
        self.legs = self.routes.iter().map(|_| Vec::new()).collect();
        for (job, state) in jobs.iter().zip(self.plan_legs(&jobs)) {
            debug_assert_eq!(self.legs[job.u].len(), job.l);
            self.legs[job.u].push(state);
        }
        let total = self.legs.iter().map(Vec::len).sum();
        self.finish(
            ReplanStats {
                legs_total: total,
                legs_replanned: total,
                full_rebuild: true,
                reason,
            },
            None,
        );
    }

    /// Plans `jobs`, on as many workers as the work is worth ([`Self::set_parallel_legs`]):
    /// each on a [`RoutePlanner::fork`], the longest first, whose memo comes back after. A
    /// leg's path, and what its searches asked for, do not depend on the planner that ran it,
    /// so the states are those of the sequential loop (the tests hold both to a plan from
    /// scratch, and to each other).
    fn plan_legs(&mut self, jobs: &[LegJob]) -> Vec<TrackedLeg> {
        let work: usize = jobs.iter().map(|j| j.work).sum();
        let parallel = self
            .parallel_min_work
            .is_some_and(|min| jobs.len() > 1 && work >= min && crate::par::workers() > 1);
        if !parallel {
            return jobs
                .iter()
                .map(|j| self.planner.plan_leg_tracked(j.from, j.to, j.w))
                .collect();
        }
        let mut order: Vec<usize> = (0..jobs.len()).collect();
        order.sort_by(|&a, &b| jobs[b].work.cmp(&jobs[a].work).then(a.cmp(&b)));
        let spare = &mut self.spare_searchers;
        let mut given = Vec::new();
        let by_work = crate::par::map_with_merge(
            &mut self.planner,
            |p| p.fork(spare.pop()),
            &order,
            |planner, &k| {
                let j = &jobs[k];
                planner.plan_leg_tracked(j.from, j.to, j.w)
            },
            |p, fork| given.push(p.absorb(fork)),
        );
        self.spare_searchers.append(&mut given);
        let mut states: Vec<Option<TrackedLeg>> = jobs.iter().map(|_| None).collect();
        for (&k, state) in order.iter().zip(by_work) {
            states[k] = Some(state);
        }
        states.into_iter().flatten().collect()
    }

    /// Whether legs are planned on several workers, natively: `Some(min)` (the default
    /// [`PARALLEL_MIN_WORK`]) when the legs of an update are worth `min` expanded nodes or
    /// more, `None` for one worker always. The results are the same either way (benchmarks
    /// compare the two). WASM has one worker.
    pub fn set_parallel_legs(&mut self, min_work: Option<usize>) {
        self.parallel_min_work = min_work;
    }

    /// Re-plans the legs `change` can affect (`None`: no leg), and with `s_max_changed` also
    /// those whose searches asked for an open node. `S_max` enters only the penalties of open
    /// nodes (eq. 33): a blocked node costs its motion term whatever `S_max` is, and the
    /// classes, the bounds and the edge checks depend on `S` against `Γ_ctrl` only. So a leg
    /// that asked for no open node, as one that crosses a region cut off from the depot, comes
    /// out the same.
    fn plan_dirty(&mut self, change: Option<&SourceChange>, s_max_changed: bool) {
        let mut replanned = 0;
        let mut total = 0;
        let mut refly = vec![false; self.routes.len()];
        let open = s_max_changed.then(|| self.planner.open_nodes());
        // Which legs to plan first (what `affected` reads does not depend on the legs planned
        // before it), then all of them at once.
        let mut jobs = Vec::new();
        for (u, again) in refly.iter_mut().enumerate() {
            let (stops, w) = plan::route_stops(&self.s, &self.routes[u]);
            for (l, pair) in stops.windows(2).enumerate() {
                total += 1;
                if self
                    .planner
                    .leg_may_change(&self.legs[u][l], change, open.as_ref())
                {
                    // What the leg's searches expanded last time stands for its work.
                    let work = self.legs[u][l].expanded_count().max(1);
                    jobs.push(LegJob {
                        u,
                        l,
                        from: pair[0],
                        to: pair[1],
                        w,
                        work,
                    });
                    replanned += 1;
                    *again = true;
                }
            }
            // The simulation reads S at 1 s slots along the flown path: fly again when a leg
            // changed or the path comes within reach of a moved source.
            if let (Some(c), Some(flown)) = (change, self.current.uavs.get(u)) {
                let points: Vec<[f64; 3]> = flown
                    .trajectory
                    .iter()
                    .map(|p| [p[0], p[1], p[2]])
                    .collect();
                *again |= self.planner.edges_affected(&points, &c.moved);
            }
        }
        for (job, state) in jobs.iter().zip(self.plan_legs(&jobs)) {
            self.legs[job.u][job.l] = state;
        }
        let reason = if s_max_changed { "s_max" } else { "" };
        self.finish(
            ReplanStats {
                legs_total: total,
                legs_replanned: replanned,
                full_rebuild: false,
                reason,
            },
            Some(&refly),
        );
    }

    /// Simulates the UAVs (those `refly` marks, or all), evaluates coverage and sets the state.
    fn finish(&mut self, stats: ReplanStats, refly: Option<&[bool]>) {
        let s = &self.s;
        // The UAVs fly on whichever worker is free (each flight reads only the sources).
        let (routes, legs, current) = (&self.routes, &self.legs, &self.current);
        let (ch, sources) = (&self.ch, self.planner.sources());
        let uavs: Vec<UavOut> =
            crate::par::map_range(routes.len(), |u| match (refly, current.uavs.get(u)) {
                (Some(again), Some(flown)) if !again[u] => flown.clone(),
                _ => {
                    let p = PlannedUav {
                        tasks: routes[u].clone(),
                        legs: legs[u].iter().map(|l| l.leg.points_m.clone()).collect(),
                    };
                    let feasible = legs[u].iter().all(|l| l.leg.feasible);
                    plan::fly_uav(s, ch, sources, u, &p, feasible)
                }
            });
        let bh = self.field.backhaul();
        let ev = self.field.evaluation(s);
        self.current = Replanned {
            deployment: ReplanDeployment {
                bs: self.bs.clone(),
                reaches_depot: bh.reaches_depot.iter().skip(1).copied().collect(),
                links: plan::links(&bh.adjacency),
            },
            metrics: plan::metrics(s, &uavs, self.bs.len(), &ev),
            uavs,
            stats,
        };
    }
}

/// One leg to plan: route `u`'s leg `l`, with the work it is expected to take (expanded nodes).
struct LegJob {
    u: usize,
    l: usize,
    from: [f64; 2],
    to: [f64; 2],
    w: f64,
    work: usize,
}

/// Below this many expected expanded nodes an update's legs run on one worker: a fork copies
/// the planner (its memo and search state, about a millisecond at 5000 m), which a few
/// thousand expansions repay.
pub const PARALLEL_MIN_WORK: usize = 3000;

fn empty_metrics() -> Metrics {
    Metrics {
        outage_slots: 0,
        no_fly_slots: 0,
        bs_count: 0,
        success_rate: 0.0,
        completed: 0,
        mean_delivery_s: None,
        energy_per_success_kj: None,
        energy_kj: 0.0,
        c_term: 0.0,
        c_vert: 0.0,
        c_corr: 0.0,
        c_syn: 0.0,
        lambda2: 0.0,
        c_conn: 0.0,
    }
}

/// Best C2 SINR (dB) over the `sources` on an `n × n` grid at altitude `alt_m`: value
/// `[iy·n + ix]` at `((ix + ½)·W/n, (iy + ½)·H/n, alt_m)`. Where no source is heard at all the
/// value is −200 dB. For the browser's heatmap.
///
/// ```
/// use hdnf_core::{channel::Channel, plan::example_scenario, replan::sinr_slice_db};
/// let s = example_scenario();
/// let ch = Channel::new(&s);
/// let z = sinr_slice_db(&s, &ch, &[[1500.0, 1500.0, 100.0]], 100.0, 10);
/// assert_eq!(z.len(), 100);
/// assert!(z[5 * 10 + 5] > z[0]); // the cell under the station hears it best
/// ```
pub fn sinr_slice_db(
    s: &Scenario,
    ch: &Channel,
    sources: &[[f64; 3]],
    alt_m: f64,
    n: usize,
) -> Vec<f32> {
    let n = n.clamp(1, 512);
    let (cw, chh) = (s.area_m[0] / n as f64, s.area_m[1] / n as f64);
    let mut out = Vec::with_capacity(n * n);
    for iy in 0..n {
        for ix in 0..n {
            let x = [(ix as f64 + 0.5) * cw, (iy as f64 + 0.5) * chh, alt_m];
            out.push(slice_value(ch.best_sinr(sources, x)));
        }
    }
    out
}

/// A linear SINR as the slice holds it: dB, at least −200.
fn slice_value(sinr_lin: f64) -> f32 {
    let db = crate::channel::lin_to_db(sinr_lin);
    if db.is_finite() {
        db.max(-200.0) as f32
    } else {
        -200.0
    }
}

#[cfg(test)]
mod tests;
