//! `mincover`: few stations that give end-to-end C2 (SPEC §11) to what a plan flies.
//!
//! The demand is what the UAVs fly through ([`flown_demand`]): each task's column (the terminal
//! sample and the vertical samples up to two layers above the lowest flight layer) and the legs
//! of Stage One's routes at that layer. The nominal depot→task corridors of §5 are not flown, so
//! they are not demand here. A point counts as covered when one C2 source gives it
//! `S ≥ Γ_ctrl + margin`: the A* flies its lattice, up to half a pitch off a straight leg, and the
//! simulation samples between lattice nodes, so a point exactly at `Γ_ctrl` is not enough
//! (measured on the paper's five configurations, seeds 0–9: 1 dB gives no outage slot, 0.5 dB
//! gives 0.2 a mission at 5000 m).
//!
//! 1. **Connected greedy cover** (the greedy for connected set cover). Candidates are
//!    `greedy3d`'s: a horizontal lattice plus the points above every task, at several altitudes.
//!    Each step looks, by breadth-first search over the candidates' backhaul links, at every
//!    candidate with the number of stations `h` it takes to join it to the tree (itself and the
//!    relays on the way; of the shortest ways, the one whose relays cover most), and adds the
//!    path with the most newly covered points per station. Every station is joined to the depot
//!    by construction.
//! 2. **Removal.** Stations whose removal uncovers no point and cuts no other station off the
//!    depot are dropped, least unique coverage first, until none can be.
//! 3. **Swap.** A station moves to a candidate within two links when the move frees another
//!    station to be dropped (two for one).
//! 4. Growth, removal and swaps repeat while they cover more: a swap frees budget.
//!
//! With [`MinCover::detour`] set (the built-in `mincover_detour`), the legs become demand only
//! where they must: the cover starts from the task columns alone, and a leg joins the demand
//! when its way through the covered airspace (a grid of the flight layer, eroded by a cell) is
//! more than `detour` longer than its straight line, round by round; then when the A* flies it
//! with an outage, a longer bend, or less than [`MinCover::path_margin_db`] somewhere; and with
//! [`MinCover::route_budget`], route by route, when the bends would take more of its battery
//! and windows than the budget allows. With [`MinCover::restarts`], the best of several such
//! covers, their greedy ties broken at random; the covers that can no longer beat the best are
//! dropped at the A*'s checks. Not the default: the built-in (`detour = 0.5`, budget 4, 7
//! restarts) deploys 9–17 % fewer stations on the paper's five configurations, at most 80 % of
//! `max_bs` at each, with the same success and no outage in 100 plans, but takes 1.8 to 3.6
//! times as long (docs/RESULTS.md, "Legs as needed" and "Restarts").
//!
//! When `max_bs` runs out before every task's column is covered, the cover starts again with the
//! columns first (a task whose column has no C2 fails; the A* can fly around an uncovered leg),
//! and if even that leaves a column uncovered, `mincover` deploys as `greedy3d` does. Under
//! co-channel interference coverage depends on every station at once, so a cover cannot be
//! counted point by point; `mincover` then deploys as `greedy3d` does too.

use super::demand::{Demand, DemandSet};
use super::greedy::candidates;
pub use super::problem::{CandidateGraph, CoverProblem, link_radius_m};
use super::swap::swap_two_for_one;
use super::{DeployContext, DeployError, Deployed, Deployer, Greedy3d, Prepared, SnapshotFn};
use crate::channel::Channel;
use crate::scenario::{Interference, Scenario};

/// The minimum-station deployer's settings.
#[derive(Debug, Clone)]
pub struct MinCover {
    /// Candidate lattice: `side × side` horizontal positions.
    pub side: usize,
    /// Number of candidate altitudes, evenly spread over `ecsn.alt_m`.
    pub altitudes: usize,
    /// Rounds of the two-for-one swap search.
    pub swap_rounds: usize,
    /// Most rounds of growth, removal and swaps while they cover more.
    pub cover_rounds: usize,
    /// Margin over `Γ_ctrl` a demand point needs to count as covered, dB.
    pub margin_db: f64,
    /// The longest detour, as a share of its length, that a leg of Stage One's routes may take
    /// through the covered airspace before its straight line becomes demand too. `None` (the
    /// default): every leg is demand from the start. See the module's last paragraph.
    pub detour: Option<f64>,
    /// Most covers of the legs as needed (each adds the legs found too long); when the demand
    /// has not settled by then, every leg is demand.
    pub detour_rounds: usize,
    /// Margin over `Γ_ctrl` that the A*'s path of a leg left out of the demand must keep all
    /// along, dB (checked every [`crate::route::EDGE_CHECK_STEP_M`]).
    pub path_margin_db: f64,
    /// With `detour`: a route keeps its bends, from the shortest up, while Stage One's schedule
    /// of it, with each kept bend at `1 / route_budget` of its length, stays within the battery
    /// (less the reserve Stage One kept, [`DeployContext::energy_reserve`]) and every window;
    /// the other bent legs become demand. `None`: no such limit.
    pub route_budget: Option<f64>,
    /// More covers after the first, each with the greedy's ties between equally good paths
    /// broken at random ([`MinCover::tie_seed`] `1..=restarts`); the fewest stations are kept,
    /// the first of equals. Without `detour` the covers run one after another. With `detour`,
    /// each is the whole cover of the legs as needed, one counts only if its bends, at their
    /// full length, break no more of Stage One's schedules than the first cover's do, and they
    /// run on every core, the others dropped at an A* check once they cannot beat the best
    /// finished cover. 0 (the default): the first cover alone. At 7, `mincover_detour`'s
    /// settings deploy 80 % of `max_bs` or fewer at all five of the paper's configurations,
    /// with the same success, in 1.8–3.6 times `mincover`'s time (docs/RESULTS.md, "Restarts").
    pub restarts: usize,
    /// The greedy's tie-break between paths of equal gain per station and equal length: `None`
    /// (the default), the lower candidate index; `Some(seed)`, a hash of the seed and the index.
    pub tie_seed: Option<u64>,
}

impl Default for MinCover {
    fn default() -> Self {
        MinCover {
            side: 24,
            altitudes: 5,
            swap_rounds: 4,
            cover_rounds: 4,
            margin_db: 1.0,
            detour: None,
            detour_rounds: 8,
            path_margin_db: 0.25,
            route_budget: None,
            restarts: 0,
            tie_seed: None,
        }
    }
}

/// The demand `mincover` serves: the task columns and Stage One's legs.
#[derive(Debug, Clone, Default)]
pub struct FlownDemand {
    /// Positions, m.
    pub points: Vec<[f64; 3]>,
    /// True for a point of a task's column (terminal or vertical), false for a leg sample.
    pub column: Vec<bool>,
    /// The leg a leg sample lies on (index into [`super::route_legs`]).
    pub leg: Vec<Option<usize>>,
}

/// The task columns (the terminal and vertical samples of SPEC §5) up to two lattice layers
/// above the lowest flight layer, where the A* descends to a task, and the legs of `routes` (task
/// indices in visit order, one per UAV) at that layer ([`DemandSet`]).
pub fn flown_demand(s: &Scenario, routes: &[Vec<usize>]) -> FlownDemand {
    let d = DemandSet::build(s, routes);
    let top_m = super::demand::flight_layer_m(s) + 2.0 * s.sampling.dh_m;
    let mut out = FlownDemand::default();
    for ((p, k), leg) in d.points.iter().zip(&d.kind).zip(&d.leg) {
        let column = match k {
            Some(Demand::Terminal) => true,
            Some(Demand::Vertical) if p[2] <= top_m + 1e-9 => true,
            Some(Demand::Route) => false,
            _ => continue,
        };
        out.points.push(*p);
        out.column.push(column);
        out.leg.push(*leg);
    }
    out
}

/// A count that stands for "not demand" in [`solve_cover`].
const NOT_DEMAND: u32 = 1 << 24;

/// The connected greedy cover, then removal and swaps: candidate indices of `p`, at most
/// `max_bs`, every one joined to the depot. The search grows from `start` (candidates joined to
/// the depot; empty for a fresh cover), serves only the points of `only` when given, and, with
/// `first`, covers those points before the rest.
/// `snapshot` sees each intermediate deployment and may stop the search (then `None`).
///
/// ```
/// use hdnf_core::channel::Channel;
/// use hdnf_core::deploy::{CoverProblem, MinCover};
/// use hdnf_core::plan::example_scenario;
/// let s = example_scenario();
/// let ch = Channel::new(&s);
/// // The depot is at (200, 100, 0). A relay high up near it, one low over the point, and one
/// // too far to link.
/// let cands = vec![[700.0, 100.0, 200.0], [1400.0, 100.0, 30.0], [2200.0, 100.0, 200.0]];
/// let points = vec![[1500.0, 100.0, 30.0]];
/// let p = CoverProblem::new(&s, &ch, cands, points, &[0.0]);
/// let set = MinCover::default().solve(&p, 15, &mut |_| true).unwrap();
/// assert_eq!(set, vec![0, 1]);
/// assert_eq!(p.counts(&set), vec![1]);
/// ```
pub fn solve_cover(
    mc: &MinCover,
    p: &CoverProblem,
    max_bs: usize,
    start: &[usize],
    only: Option<&[bool]>,
    first: Option<&[bool]>,
    snapshot: &mut dyn FnMut(&[usize]) -> bool,
) -> Option<Vec<usize>> {
    let mut coverable = p.coverable();
    let mut set: Vec<usize> = start.to_vec();
    let mut count = p.counts(&set);
    if let Some(only) = only {
        // A point outside the demand counts as covered many times over: no growth seeks it,
        // and no removal or swap keeps a station for it.
        for ((c, n), &o) in coverable.iter_mut().zip(count.iter_mut()).zip(only) {
            if !o {
                *c = false;
                *n += NOT_DEMAND;
            }
        }
    }
    if let Some(first) = first {
        // The points that must be covered first, alone.
        let active: Vec<bool> = coverable.iter().zip(first).map(|(c, f)| *c && *f).collect();
        grow(
            p,
            &active,
            &mut set,
            &mut count,
            max_bs,
            mc.tie_seed,
            snapshot,
        )?;
        remove_redundant(p, &mut set, &mut count);
    }
    // Grow, then drop and swap what the growth left redundant, and grow again into the budget
    // that frees, while that covers more.
    let uncovered = |count: &[u32]| {
        coverable
            .iter()
            .zip(count)
            .filter(|(c, n)| **c && **n == 0)
            .count()
    };
    let mut last = usize::MAX;
    for _ in 0..mc.cover_rounds.max(1) {
        grow(
            p,
            &coverable,
            &mut set,
            &mut count,
            max_bs,
            mc.tie_seed,
            snapshot,
        )?;
        remove_redundant(p, &mut set, &mut count);
        for _ in 0..mc.swap_rounds {
            if !swap_two_for_one(p, &mut set, &mut count) {
                break;
            }
        }
        if !snapshot(&set) {
            return None;
        }
        let left = uncovered(&count);
        if left == 0 || left >= last {
            break;
        }
        last = left;
    }
    Some(set)
}

/// The connected greedy: adds, while demand is left uncovered and the budget allows, the path
/// of stations (a candidate and the relays that join it to `set`) with the most newly covered
/// points per station. `None` when `snapshot` says stop.
fn grow(
    p: &CoverProblem,
    coverable: &[bool],
    set: &mut Vec<usize>,
    count: &mut [u32],
    max_bs: usize,
    tie_seed: Option<u64>,
    snapshot: &mut dyn FnMut(&[usize]) -> bool,
) -> Option<()> {
    let n = p.cands.len();
    let key = |k: usize| match tie_seed {
        None => k as u64,
        Some(seed) => {
            // splitmix64 of the seed and the index.
            let mut z = seed
                .wrapping_mul(0x9E37_79B9_7F4A_7C15)
                .wrapping_add(k as u64);
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
    };
    let mut in_set = vec![false; n];
    for &k in set.iter() {
        in_set[k] = true;
    }
    let mut gain = vec![0u32; n];
    let mut depth = vec![0u32; n];
    let mut parent = vec![u32::MAX; n];
    let mut path_gain = vec![0u64; n];
    // The uncovered points each candidate covers, kept up to date as points are covered.
    for k in 0..n {
        gain[k] = if in_set[k] {
            0
        } else {
            p.covers[k]
                .iter()
                .filter(|&&i| count[i as usize] == 0 && coverable[i as usize])
                .count() as u32
        };
    }
    // Per candidate, whether it links to the depot or a station (kept up to date as stations
    // join).
    let mut linked: Vec<bool> = (0..n)
        .map(|k| p.depot_link[k] || p.links[k].iter().any(|&j| in_set[j as usize]))
        .collect();
    loop {
        let left = max_bs.saturating_sub(set.len());
        if left == 0 {
            return Some(());
        }
        if gain.iter().all(|&g| g == 0) {
            return Some(());
        }
        // Breadth-first from the tree: depth 1 links to the depot or a station. A station's
        // depth is `IN_SET`, which no level reaches, so the search never enters it.
        const IN_SET: u32 = u32::MAX;
        let mut frontier: Vec<usize> = Vec::new();
        for k in 0..n {
            parent[k] = u32::MAX;
            depth[k] = if in_set[k] {
                IN_SET
            } else if linked[k] {
                path_gain[k] = gain[k] as u64;
                frontier.push(k);
                1
            } else {
                0
            };
        }
        let mut best: Option<(u64, u32, usize)> = None;
        let mut d = 1u32;
        while !frontier.is_empty() && d as usize <= left {
            for &k in &frontier {
                if gain[k] > 0 {
                    let better = match best {
                        None => true,
                        // Most gain per station: a/da > b/db, compared without division.
                        Some((bg, bd, bk)) => {
                            let (l, r) = (path_gain[k] * bd as u64, bg * d as u64);
                            l > r || (l == r && (d < bd || (d == bd && key(k) < key(bk))))
                        }
                    };
                    if better {
                        best = Some((path_gain[k], d, k));
                    }
                }
            }
            // A path deeper than `d` gains at most the frontier's most, plus, per station
            // more, the most that a station not yet reached gains: when even that cannot beat
            // the best's gain per station, no deeper path can.
            if let Some((bg, bd, _)) = best {
                let most_here = frontier.iter().map(|&k| path_gain[k]).max().unwrap_or(0);
                let most_new = (0..n)
                    .filter(|&j| depth[j] == 0)
                    .map(|j| gain[j] as u64)
                    .max()
                    .unwrap_or(0);
                let bd = bd as u64;
                if (most_here + most_new) * bd <= bg * (d as u64 + 1) && most_new * bd <= bg {
                    break;
                }
            }
            let mut next = Vec::new();
            for &k in &frontier {
                let here = path_gain[k];
                for &j in &p.links[k] {
                    let j = j as usize;
                    let dj = depth[j];
                    if dj != 0 && dj != d + 1 {
                        continue;
                    }
                    let via = here + gain[j] as u64;
                    if dj == 0 {
                        depth[j] = d + 1;
                        parent[j] = k as u32;
                        path_gain[j] = via;
                        next.push(j);
                    } else if via > path_gain[j] {
                        // Of the shortest ways there, the one that covers the most.
                        parent[j] = k as u32;
                        path_gain[j] = via;
                    }
                }
            }
            frontier = next;
            d += 1;
        }
        let Some((_, _, k)) = best else {
            return Some(());
        };
        let mut path = vec![k];
        let mut at = k;
        while parent[at] != u32::MAX {
            at = parent[at] as usize;
            path.push(at);
        }
        for &j in path.iter().rev() {
            in_set[j] = true;
            gain[j] = 0;
            set.push(j);
            for &l in &p.links[j] {
                linked[l as usize] = true;
            }
            for &i in &p.covers[j] {
                let i = i as usize;
                count[i] += 1;
                if count[i] == 1 && coverable[i] {
                    for &k in &p.covered_by[i] {
                        if !in_set[k as usize] {
                            gain[k as usize] -= 1;
                        }
                    }
                }
            }
        }
        if !snapshot(set) {
            return None;
        }
    }
}

/// Drops the stations that cover no point alone and whose removal keeps the rest joined, least
/// unique coverage first, until none can go. Returns true when one went.
pub(super) fn remove_redundant(p: &CoverProblem, set: &mut Vec<usize>, count: &mut [u32]) -> bool {
    let mut any = false;
    loop {
        let mut order: Vec<(usize, usize)> = set
            .iter()
            .enumerate()
            .map(|(pos, &k)| {
                let unique = p.covers[k]
                    .iter()
                    .filter(|&&i| count[i as usize] == 1)
                    .count();
                (unique, pos)
            })
            .filter(|&(u, _)| u == 0)
            .collect();
        order.sort();
        let mut removed = false;
        for (_, pos) in order {
            let k = set[pos];
            if p.covers[k].iter().any(|&i| count[i as usize] == 1) {
                continue;
            }
            let rest: Vec<usize> = set.iter().copied().filter(|&j| j != k).collect();
            if p.joined(&rest) {
                for &i in &p.covers[k] {
                    count[i as usize] -= 1;
                }
                *set = rest;
                removed = true;
                any = true;
                break;
            }
        }
        if !removed {
            return any;
        }
    }
}

/// The detour of the built-in `mincover_detour` ([`MinCover::legs_as_needed`]), as a share of a
/// leg's length: the setting measured on the paper's five configurations (docs/RESULTS.md).
pub const DEFAULT_DETOUR: f64 = 0.5;

/// The route budget of the built-in `mincover_detour` ([`MinCover::route_budget`]): a route's
/// schedule counts each bend at a quarter of its length. Chosen on the paper's five configurations, seeds 0–9,
/// and checked on seeds 10–19 (docs/RESULTS.md, "Legs as needed").
pub const DEFAULT_ROUTE_BUDGET: f64 = 4.0;

/// The restarts of the built-in `mincover_detour` ([`MinCover::restarts`]): eight covers in
/// all, the fewest stations kept. Chosen on the paper's five configurations, seeds 0–9, where it
/// is the fewest that bring every configuration to 80 % of `max_bs` or below, and checked on
/// seeds 10–19 (docs/RESULTS.md, "Restarts").
pub const DEFAULT_RESTARTS: usize = 7;

impl MinCover {
    /// The built-in `mincover_detour`: the legs of Stage One's routes become demand only where
    /// they must ([`MinCover::detour`] = [`DEFAULT_DETOUR`]), and where the bends would take
    /// more of a route's battery and windows than [`DEFAULT_ROUTE_BUDGET`] allows; the best of
    /// [`DEFAULT_RESTARTS`] + 1 covers. 9–17 % fewer stations than `mincover` on the paper's five
    /// configurations (seeds 0–19), at most 80 % of `max_bs` at each on average, with the same
    /// success and no outage in 100 plans, in 1.8 to 3.6 times the time (medians of 180–320 ms).
    ///
    /// ```
    /// use hdnf_core::deploy::{Deployer, MinCover, builtin};
    /// let d = MinCover::legs_as_needed();
    /// assert_eq!((d.detour, d.route_budget, d.restarts), (Some(0.5), Some(4.0), 7));
    /// assert_eq!(d.name(), "mincover_detour");
    /// assert_eq!(builtin("mincover_detour").unwrap().name(), "mincover_detour");
    /// ```
    pub fn legs_as_needed() -> Self {
        MinCover {
            detour: Some(DEFAULT_DETOUR),
            route_budget: Some(DEFAULT_ROUTE_BUDGET),
            restarts: DEFAULT_RESTARTS,
            ..MinCover::default()
        }
    }

    /// `greedy3d` on the same candidates, where `mincover` cannot count a cover.
    fn greedy(&self) -> Greedy3d {
        Greedy3d {
            side: self.side,
            altitudes: self.altitudes,
            ..Greedy3d::default()
        }
    }

    /// [`solve_cover`] with these settings.
    pub fn solve(
        &self,
        p: &CoverProblem,
        max_bs: usize,
        snapshot: &mut dyn FnMut(&[usize]) -> bool,
    ) -> Option<Vec<usize>> {
        let mut best = solve_cover(self, p, max_bs, &[], None, None, snapshot)?;
        for seed in 1..=self.restarts as u64 {
            let mc = MinCover {
                tie_seed: Some(seed),
                ..self.clone()
            };
            let set = solve_cover(&mc, p, max_bs, &[], None, None, snapshot)?;
            let left = |set: &[usize]| {
                let (c, n) = (p.coverable(), p.counts(set));
                (0..c.len()).filter(|&i| c[i] && n[i] == 0).count()
            };
            if (left(&set), set.len()) < (left(&best), best.len()) {
                best = set;
            }
        }
        Some(best)
    }
}

impl Deployer for MinCover {
    fn name(&self) -> &str {
        if self.detour.is_some() {
            "mincover_detour"
        } else {
            "mincover"
        }
    }

    fn summary(&self) -> &str {
        if self.detour.is_some() {
            "fewer stations than mincover (9-17 %, the best of 8 covers; 2-4 times its time): a \
             leg is covered only where its route cannot bend round a gap within its battery and \
             windows, and a bent leg keeps only 0.25 dB over the C2 threshold"
        } else {
            "few stations that give every task column and every leg of the routes C2 relayed to \
             the depot, 1 dB over the threshold"
        }
    }

    fn deploy(
        &self,
        ctx: &DeployContext<'_>,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        let prepared = self.prepare(ctx.scenario, ctx.channel);
        self.deploy_prepared(ctx, prepared, snapshot)
    }

    /// The candidates and their links ([`CandidateGraph`]), which need no routes.
    fn prepare(&self, s: &Scenario, ch: &Channel) -> Prepared {
        if ch.interference == Interference::CoChannel {
            return None;
        }
        let cands = candidates(s, self.side, self.altitudes);
        Some(Box::new(CandidateGraph::new(s, ch, cands)))
    }

    fn deploy_prepared(
        &self,
        ctx: &DeployContext<'_>,
        prepared: Prepared,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        Ok(self.deploy_flown(ctx, prepared, snapshot)?.bs)
    }

    fn deploy_flown(
        &self,
        ctx: &DeployContext<'_>,
        prepared: Prepared,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Deployed, DeployError> {
        let (s, ch) = (ctx.scenario, ctx.channel);
        let only = |bs| Deployed { bs, flown: None };
        if ch.interference == Interference::CoChannel {
            return self.greedy().deploy(ctx, snapshot).map(only);
        }
        let graph = match prepared.and_then(|p| p.downcast::<CandidateGraph>().ok()) {
            Some(graph) => *graph,
            None => CandidateGraph::new(s, ch, candidates(s, self.side, self.altitudes)),
        };
        let demand = flown_demand(s, ctx.routes);
        if let Some(detour) = self.detour {
            let setup = self.as_needed_setup(ctx, graph.clone(), &demand, detour);
            if let Some(d) = self.best_cover_as_needed(ctx, &setup, snapshot)? {
                return Ok(d);
            }
        }
        self.cover_every_leg(ctx, graph, &demand, snapshot)
            .map(only)
    }
}

impl MinCover {
    /// The cover of every column and every leg of Stage One's routes; the columns first when
    /// `max_bs` cannot cover both, and `greedy3d` when it cannot cover even the columns.
    fn cover_every_leg(
        &self,
        ctx: &DeployContext<'_>,
        graph: CandidateGraph,
        demand: &FlownDemand,
        snapshot: &mut SnapshotFn<'_>,
    ) -> Result<Vec<[f64; 3]>, DeployError> {
        let (s, ch) = (ctx.scenario, ctx.channel);
        let n = demand.points.len();
        let p = CoverProblem::over(
            s,
            ch,
            graph,
            demand.points.clone(),
            &vec![self.margin_db; n],
        );
        let pos = |set: &[usize]| set.iter().map(|&k| p.cands[k]).collect::<Vec<_>>();
        let set = self
            .solve(&p, s.ecsn.max_bs, &mut |set| snapshot(&pos(set)))
            .ok_or(DeployError::Cancelled)?;
        let coverable = p.coverable();
        let column_left = |set: &[usize]| {
            let count = p.counts(set);
            (0..coverable.len()).any(|i| demand.column[i] && coverable[i] && count[i] == 0)
        };
        if !column_left(&set) {
            return Ok(pos(&set));
        }
        // `max_bs` ran out before every task's column was covered: a task whose column has no
        // C2 fails, while the A* can fly around an uncovered leg. Cover the columns first.
        let set = solve_cover(
            self,
            &p,
            s.ecsn.max_bs,
            &[],
            None,
            Some(&demand.column),
            &mut |set| snapshot(&pos(set)),
        )
        .ok_or(DeployError::Cancelled)?;
        if !column_left(&set) {
            return Ok(pos(&set));
        }
        // Not even then: `greedy3d`, which spends the whole budget on the weighted demand.
        self.greedy().deploy(ctx, snapshot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::channel::db_to_lin;
    use crate::deploy::builtin;
    use crate::deploy::detour::CoveredGrid;
    use crate::plan::{PlanOptions, example_scenario, plan, stage_one_routes};

    type Deployed = (Scenario, Channel, Vec<Vec<usize>>, Vec<[f64; 3]>);

    /// The built-in `mincover_detour` plans the example with a station fewer than `mincover`
    /// (13 against 14), the same task success, and no outage slot.
    #[test]
    fn the_detour_builtin_saves_a_station_on_the_example_at_the_same_success() {
        let s = example_scenario();
        let opts = PlanOptions::default();
        let run = |name: &str| {
            let d = builtin(name).unwrap();
            assert_eq!(d.name(), name);
            plan(&s, d.as_ref(), &opts, &mut |_| true).unwrap()
        };
        let (every, needed) = (run("mincover"), run("mincover_detour"));
        assert_eq!(needed.metrics.outage_slots, 0);
        assert!(needed.metrics.success_rate >= every.metrics.success_rate);
        assert!(
            needed.metrics.bs_count < every.metrics.bs_count,
            "{} stations with legs as needed, {} with every leg",
            needed.metrics.bs_count,
            every.metrics.bs_count
        );
    }

    /// The example scenario, its channel and Stage One's routes.
    fn example() -> (Scenario, Channel, Vec<Vec<usize>>) {
        let s = example_scenario();
        let ch = Channel::new(&s);
        let routes = stage_one_routes(&s, &PlanOptions::default()).unwrap();
        (s, ch, routes)
    }

    /// What a deployer is given for `routes`, with the default reserve.
    fn context<'a>(
        s: &'a Scenario,
        ch: &'a Channel,
        routes: &'a [Vec<usize>],
    ) -> DeployContext<'a> {
        DeployContext {
            scenario: s,
            channel: ch,
            routes,
            energy_reserve: crate::plan::DEFAULT_ENERGY_RESERVE,
        }
    }

    /// The example scenario, its channel, Stage One's routes and `mc`'s deployment.
    fn deployed(mc: &MinCover) -> Deployed {
        let (s, ch, routes) = example();
        let bs = mc
            .deploy(&context(&s, &ch, &routes), &mut |_| true)
            .unwrap();
        (s, ch, routes, bs)
    }

    /// The coverable points of `routes`' flown demand (its columns alone with `columns`) that
    /// the depot and `bs` leave below `Γ_ctrl` + `mc.margin_db`.
    fn uncovered(
        s: &Scenario,
        ch: &Channel,
        routes: &[Vec<usize>],
        mc: &MinCover,
        bs: &[[f64; 3]],
        columns: bool,
    ) -> Vec<usize> {
        let demand = flown_demand(s, routes);
        let n = demand.points.len();
        let p = CoverProblem::new(
            s,
            ch,
            candidates(s, mc.side, mc.altitudes),
            demand.points.clone(),
            &vec![mc.margin_db; n],
        );
        let need = db_to_lin(s.radio.ctrl_sinr_db + mc.margin_db) * ch.noise_w;
        let coverable = p.coverable();
        (0..n)
            .filter(|&i| coverable[i] && (demand.column[i] || !columns))
            .filter(|&i| {
                let best = std::iter::once(s.depot_m)
                    .chain(bs.iter().copied())
                    .map(|b| ch.rx_power_w(b, demand.points[i]))
                    .fold(0.0, f64::max);
                best < need
            })
            .collect()
    }

    /// The legs the built-in flew on its stations are what the A* flies there from scratch, on
    /// the C2 sources of those stations: the plan takes them instead of flying them again.
    #[test]
    fn the_flights_handed_to_the_plan_are_the_a_star_s_legs() {
        let (s, ch, routes) = example();
        let ctx = context(&s, &ch, &routes);
        let d = MinCover::legs_as_needed()
            .deploy_flown(&ctx, None, &mut |_| true)
            .unwrap();
        let bh = crate::backhaul::analyse(&s, &ch, &d.bs);
        let sources = crate::backhaul::c2_sources_of(&s, &d.bs, &bh);
        let f = d.flown.expect("the built-in flies some legs");
        assert_eq!(f.sources, sources);
        let legs = super::super::route_legs(&s, &routes);
        assert_eq!(f.legs.len(), legs.len());
        let mut p = crate::route::RoutePlanner::with_sources(&s, ch.clone(), sources);
        let mut flown = 0;
        for (l, known) in legs.iter().zip(&f.legs) {
            if let Some(known) = known {
                assert_eq!(&p.plan_leg(l.from, l.to, l.move_weight_per_m), known);
                flown += 1;
            }
        }
        assert!(flown > 0, "no leg flown");
        // The deployment is the one `deploy` gives.
        assert_eq!(
            MinCover::legs_as_needed()
                .deploy(&ctx, &mut |_| true)
                .unwrap(),
            d.bs
        );
    }

    #[test]
    fn the_route_budget_reads_the_reserve_that_stage_one_kept() {
        // The same routes, their bends judged against 90 % and against 20 % of the battery
        // (`DeployContext::energy_reserve`): with less of it a route takes fewer bends, other
        // legs become demand, and the cover changes. (Not always to more stations: the greedy
        // cover of a larger demand can need fewer.)
        let mc = MinCover::legs_as_needed();
        let (s, ch, routes) = example();
        let with = |energy_reserve| {
            let ctx = DeployContext {
                energy_reserve,
                ..context(&s, &ch, &routes)
            };
            mc.deploy(&ctx, &mut |_| true).unwrap()
        };
        let (roomy, tight) = (with(crate::plan::DEFAULT_ENERGY_RESERVE), with(0.8));
        assert_ne!(roomy, tight, "the reserve changed nothing");
        for bs in [&roomy, &tight] {
            let bh = crate::backhaul::analyse(&s, &ch, bs);
            assert!(bh.reaches_depot.iter().all(|&r| r));
        }
    }

    /// A stop from the snapshot ends the built-in's covers, the restarts among them: the
    /// deployment is cancelled, however far the covers on the pool had gone.
    #[test]
    fn a_stop_from_the_snapshot_cancels_every_cover() {
        let (s, ch, routes) = example();
        let mc = MinCover::legs_as_needed();
        let ctx = context(&s, &ch, &routes);
        let mut shown = 0;
        mc.deploy(&ctx, &mut |_| {
            shown += 1;
            true
        })
        .unwrap();
        assert!(
            shown > 2,
            "{shown} snapshots: too few to stop in the middle"
        );
        for stop_at in [1, 2, shown / 2, shown] {
            let mut k = 0;
            let r = mc.deploy(&ctx, &mut |_| {
                k += 1;
                k < stop_at
            });
            assert!(
                matches!(r, Err(DeployError::Cancelled)),
                "stopped at snapshot {stop_at} of {shown}: {r:?}"
            );
        }
    }

    #[test]
    fn restarts_keep_the_fewest_stations_and_every_column_and_link() {
        let (s, ch, routes) = example();
        let ctx = context(&s, &ch, &routes);
        let one_cover = MinCover {
            restarts: 0,
            ..MinCover::legs_as_needed()
        };
        for base in [MinCover::default(), one_cover] {
            let first = base.deploy(&ctx, &mut |_| true).unwrap();
            let tied: Vec<Vec<[f64; 3]>> = (1..=3)
                .map(|seed| {
                    let mc = MinCover {
                        tie_seed: Some(seed),
                        ..base.clone()
                    };
                    mc.deploy(&ctx, &mut |_| true).unwrap()
                })
                .collect();
            assert!(
                tied.iter().any(|t| *t != first),
                "{}: the tie seeds change nothing",
                base.name()
            );
            let mc = MinCover {
                restarts: 3,
                ..base.clone()
            };
            let best = mc.deploy(&ctx, &mut |_| true).unwrap();
            let fewest = tied.iter().map(Vec::len).min().unwrap().min(first.len());
            if base.detour.is_none() {
                assert_eq!(best.len(), fewest, "{}", base.name());
            } else {
                // On the example a tie seed saves a station (12 against 13), and its bends
                // pass the check.
                assert!(best.len() < first.len(), "the restarts saved nothing");
                assert_eq!(best.len(), fewest);
            }
            assert!(
                best == first || tied.contains(&best),
                "{}: the restarts keep one of their covers",
                base.name()
            );
            let bh = crate::backhaul::analyse(&s, &ch, &best);
            assert!(bh.reaches_depot.iter().all(|&r| r));
            let left = uncovered(&s, &ch, &routes, &mc, &best, true);
            assert!(left.is_empty(), "{}: column points {left:?}", base.name());
        }
    }

    #[test]
    fn every_station_is_joined_and_every_coverable_point_is_covered() {
        let mc = MinCover::default();
        let (s, ch, routes, bs) = deployed(&mc);
        let bh = crate::backhaul::analyse(&s, &ch, &bs);
        assert!(
            bh.reaches_depot.iter().all(|&r| r),
            "{:?}",
            bh.reaches_depot
        );
        assert!(bs.len() <= s.ecsn.max_bs);
        let left = uncovered(&s, &ch, &routes, &mc, &bs, false);
        assert!(left.is_empty(), "points {left:?}");
        // And with fewer stations than the greedy that serves the weighted demand.
        let g = Greedy3d::default()
            .deploy(&context(&s, &ch, &routes), &mut |_| true)
            .unwrap();
        assert!(
            bs.len() < g.len(),
            "mincover {} vs greedy3d {}",
            bs.len(),
            g.len()
        );
    }

    #[test]
    fn legs_as_needed_keep_every_column_and_every_station_joined_with_fewer_stations() {
        let every = deployed(&MinCover::default()).3;
        let mc = MinCover {
            detour: Some(0.2),
            ..MinCover::default()
        };
        let (s, ch, routes, bs) = deployed(&mc);
        assert!(bs.len() < every.len(), "{} vs {}", bs.len(), every.len());
        let bh = crate::backhaul::analyse(&s, &ch, &bs);
        assert!(bh.reaches_depot.iter().all(|&r| r));
        let left = uncovered(&s, &ch, &routes, &mc, &bs, true);
        assert!(left.is_empty(), "column points {left:?}");
        // Every leg has a way through the coverage within the detour, or is covered itself.
        let grid = CoveredGrid::new(&s, &ch, mc.margin_db);
        let legs = crate::deploy::demand::route_legs(&s, &routes);
        let ratio = grid.detours(&bs, &legs, 0.2);
        assert_eq!(ratio.len(), legs.len());
        assert!(ratio.iter().all(|&r| r >= 1.0));
        let long: Vec<usize> = (0..legs.len()).filter(|&g| ratio[g] > 1.2).collect();
        assert!(long.len() < legs.len() / 2, "{long:?} of {}", legs.len());
        // And the plan flies it without an outage.
        let r = plan(&s, &mc, &PlanOptions::default(), &mut |_| true).unwrap();
        assert_eq!(r.metrics.outage_slots, 0);
    }

    #[test]
    fn the_covered_grid_detour_is_one_in_the_open_and_infinite_behind_a_gap() {
        let mut s = example_scenario();
        s.area_m = [3000.0, 3000.0];
        let ch = Channel::new(&s);
        let grid = CoveredGrid::new(&s, &ch, 1.0);
        let d = [s.depot_m[0], s.depot_m[1]];
        // Near the depot everything is covered: straight. Far off with no station: no way.
        let near = [d[0] + 150.0, d[1] + 60.0];
        let far = [2900.0, 2900.0];
        let leg = |to| crate::deploy::demand::RouteLeg {
            from: d,
            to,
            move_weight_per_m: 0.0,
        };
        let r = grid.detours(&[], &[leg(near), leg(far)], 0.2);
        assert_eq!(r[0], 1.0);
        assert!(r[1].is_infinite());
    }

    #[test]
    fn a_plan_with_mincover_has_no_outage_and_loses_no_task() {
        let s = example_scenario();
        let opts = PlanOptions::default();
        let mc = plan(
            &s,
            builtin("mincover").unwrap().as_ref(),
            &opts,
            &mut |_| true,
        )
        .unwrap();
        let g = plan(
            &s,
            builtin("greedy3d").unwrap().as_ref(),
            &opts,
            &mut |_| true,
        )
        .unwrap();
        assert_eq!(mc.metrics.outage_slots, 0);
        assert!(mc.metrics.success_rate >= g.metrics.success_rate);
        assert!(mc.metrics.bs_count < g.metrics.bs_count);
    }

    #[test]
    fn the_links_and_covers_are_those_of_the_channel() {
        let s = example_scenario();
        let ch = Channel::new(&s);
        let cands = candidates(&s, 8, 3);
        let pts: Vec<[f64; 3]> = s
            .tasks
            .iter()
            .map(|t| [t.pos_m[0], t.pos_m[1], 30.0])
            .collect();
        let p = CoverProblem::new(&s, &ch, cands.clone(), pts.clone(), &[]);
        let need = db_to_lin(s.radio.ctrl_sinr_db) * ch.noise_w;
        let g_bh = db_to_lin(s.radio.backhaul_sinr_db) * ch.noise_w;
        for (k, &q) in cands.iter().enumerate() {
            let want: Vec<u32> = (0..pts.len() as u32)
                .filter(|&i| ch.rx_power_w(q, pts[i as usize]) >= need)
                .collect();
            assert_eq!(p.covers[k], want, "candidate {k}");
            let links: Vec<u32> = (0..cands.len() as u32)
                .filter(|&j| j as usize != k && ch.rx_power_w(q, cands[j as usize]) >= g_bh)
                .collect();
            assert_eq!(p.links[k], links, "candidate {k}");
        }
    }
}
