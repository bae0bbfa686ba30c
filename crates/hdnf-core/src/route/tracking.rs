//! What the re-planner needs to know which legs a move can change: the nodes the searches
//! asked for and expanded, the bounds they read, and the change of the sources themselves.

use super::*;

/// What [`RoutePlanner::set_sources`] changed.
#[derive(Debug, Clone, PartialEq)]
pub struct SourceChange {
    /// The memoised nodes whose `S` changed.
    pub nodes: NodeSet,
    /// Those whose `S` rose (a lower penalty, or open where they were blocked).
    pub better: NodeSet,
    /// The sources removed, added or moved (old and new positions).
    pub moved: Vec<[f64; 3]>,
    /// Whether `S_max` changed (then every penalty changed).
    pub s_max_changed: bool,
    /// One bit per column: the columns whose bound on `S` may have risen (every column within
    /// the cover radius of a moved source whose bound rose, or was not known).
    pub columns_up: Vec<u64>,
}

/// One search of [`RoutePlanner::search_nodes`], as [`RoutePlanner::bound_digest`] needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundCall {
    pub(super) start: usize,
    pub(super) goal: usize,
    pub(super) margin_db: f64,
    pub(super) blocked: bool,
}

/// A leg planned with what its searches read ([`RoutePlanner::plan_leg_tracked`]): after the
/// sources change ([`RoutePlanner::set_sources`]), [`RoutePlanner::leg_may_change`] tells
/// whether planning it again could give another path. The re-planner keeps one per leg, and so
/// does `mincover_detour`'s check of the legs it leaves out of the demand.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackedLeg {
    /// The leg.
    pub leg: Leg,
    /// The nodes its searches asked for, and those they expanded.
    touched: NodeSet,
    expanded: NodeSet,
    /// Its searches, in order, with their edge checks.
    pub attempts: Vec<Attempt>,
    /// Its ground nodes, and whether its first search was [`RoutePlanner::provably_blocked`]
    /// (and so skipped the A*'s first run).
    ends: (usize, usize),
    pub(crate) provably_blocked: bool,
    /// The columns where a higher `S` could lower the penalty bound its searches used (one bit
    /// per column, [`RoutePlanner::take_shadow`]).
    shadow: Vec<u64>,
    /// Without a C2-feasible path: its searches, and what their outage bounds read
    /// ([`RoutePlanner::bound_digest`] over `touched`); empty otherwise.
    bound_calls: Vec<BoundCall>,
    bounds: Vec<u32>,
}

impl TrackedLeg {
    /// How many nodes its searches expanded: what planning it again is expected to cost.
    pub fn expanded_count(&self) -> usize {
        self.expanded.iter().map(|w| w.count_ones() as usize).sum()
    }
}

impl RoutePlanner {
    /// [`Self::plan_leg`], with what [`Self::leg_may_change`] reads of its searches (the
    /// recording of nodes and bounds starts here if it was off).
    pub fn plan_leg_tracked(&mut self, from: [f64; 2], to: [f64; 2], w: f64) -> TrackedLeg {
        if self.tracking.touched.is_none() {
            self.track_nodes();
        }
        if self.tracking.bound_calls.is_none() {
            self.track_bounds();
        }
        self.take_touched();
        self.take_shadow();
        self.take_bound_calls();
        let ends = (self.ground_node(from), self.ground_node(to));
        let provably_blocked = self.provably_blocked(ends.0, ends.1);
        let mut attempts = Vec::new();
        let leg = self.plan_leg_traced(from, to, w, &mut |a| attempts.push(a));
        let (touched, expanded) = self.take_touched();
        let shadow = self.take_shadow();
        let (bound_calls, bounds) = if leg.feasible {
            (Vec::new(), Vec::new())
        } else {
            let calls = self.take_bound_calls();
            let bounds = self.bound_digest(&calls, &touched);
            (calls, bounds)
        };
        TrackedLeg {
            leg,
            touched,
            expanded,
            attempts,
            ends,
            provably_blocked,
            shadow,
            bound_calls,
            bounds,
        }
    }

    /// Whether `leg`, planned on this planner's sources before `change` (`None`: the sources
    /// did not change), could come out differently now: one of its searches expanded a node
    /// whose `S` changed or asked for one whose `S` rose, or used the penalty bound of long
    /// legs where the bound on `S` rose in its shadow; or one of its edge checks can now answer
    /// differently; or its search skipped the A*'s first run and the proof that allowed it no
    /// longer holds; or it has no C2-feasible path and the outage bounds it read changed, or
    /// the way it branched. `open` ([`Self::open_nodes`]) when `S_max` changed: it enters the
    /// penalty of every open node (eq. 33), so a leg whose searches asked for one may change
    /// too (a blocked node costs its motion term whatever `S_max` is).
    ///
    /// ```
    /// use hdnf_core::channel::Channel;
    /// use hdnf_core::generator::{GenSpec, generate};
    /// use hdnf_core::route::RoutePlanner;
    /// let s = generate(&GenSpec { area_m: 5000.0, tasks: 4, max_bs: 4, seed: 1 });
    /// // The depot is at (200, 100); a station beside it relays C2 along the leg.
    /// let near = [600.0, 100.0, 100.0];
    /// let mut p = RoutePlanner::with_sources(&s, Channel::new(&s), vec![s.depot_m, near]);
    /// let leg = p.plan_leg_tracked([200.0, 100.0], [900.0, 100.0], 1.0);
    /// let mut may_change = |p: &mut RoutePlanner, sources: Vec<[f64; 3]>| {
    ///     let change = p.set_sources(sources, false).unwrap();
    ///     let open = change.s_max_changed.then(|| p.open_nodes());
    ///     p.leg_may_change(&leg, Some(&change), open.as_ref())
    /// };
    /// // A station far away changes nothing the leg's searches read; moving the near one may.
    /// assert!(!may_change(&mut p, vec![s.depot_m, near, [4500.0, 4500.0, 100.0]]));
    /// assert!(may_change(&mut p, vec![s.depot_m, [650.0, 150.0, 100.0], [4500.0, 4500.0, 100.0]]));
    /// ```
    pub fn leg_may_change(
        &mut self,
        leg: &TrackedLeg,
        change: Option<&SourceChange>,
        open: Option<&NodeSet>,
    ) -> bool {
        if open.is_some_and(|o| sets_intersect(&leg.touched, o)) {
            return true;
        }
        let Some(change) = change else {
            return false;
        };
        if sets_intersect(&leg.expanded, &change.nodes)
            || sets_intersect(&leg.touched, &change.better)
            || sets_intersect(&leg.shadow, &change.columns_up)
        {
            return true;
        }
        // A fallback search's outage bounds (SPEC §10's fewest-outage path) read the classes
        // of nodes it never asked for: which columns lie within reach of a source, which have
        // an open node at a horizontal layer, and the backwards count from the goal. Any
        // moved source can change them anywhere around it (a lower bound reorders the search,
        // a higher one too, and between paths of equal outages and cost the order decides),
        // and can change which way the search goes. So the leg is planned again unless it
        // would branch the same way and every bound it read is what it was.
        let (ends, skipped) = (leg.ends, leg.provably_blocked);
        if !leg.leg.feasible && !change.moved.is_empty() {
            if self.provably_blocked(ends.0, ends.1) != skipped {
                return true;
            }
            if !self.bound_digest_is(&leg.bound_calls, &leg.touched, &leg.bounds) {
                return true;
            }
        }
        if skipped && !self.provably_blocked(ends.0, ends.1) {
            return true;
        }
        leg.attempts.iter().any(|a| match a.edges_covered {
            Some(before) => {
                self.edges_affected(&a.points_m, &change.moved)
                    && self.edges_covered(&a.points_m) != before
            }
            None => false,
        })
    }
}

impl RoutePlanner {
    /// A copy that plans legs on another worker: the same sources, `S_max` and memo, and
    /// counters from zero. Its legs' paths are the ones this planner would give (a leg's path
    /// does not depend on what its planner ran before); [`Self::absorb`] takes back what it
    /// learned.
    ///
    /// `searcher` is the fork's search state (what an earlier fork's [`Self::absorb`] gave
    /// back, or `None` for a new one): it holds nothing a search reads before it writes.
    pub fn fork(&self, searcher: Option<Searcher>) -> RoutePlanner {
        let mut sinr = self.sinr.clone();
        sinr.evaluations = 0;
        let mut tracking = self.tracking.clone();
        tracking.expansions = 0;
        RoutePlanner {
            lattice: self.lattice,
            closed: self.closed.clone(),
            searcher: searcher.unwrap_or_else(|| Searcher::new(&self.lattice)),
            sinr,
            bounds: self.bounds.clone(),
            strategy: self.strategy.clone(),
            tracking,
        }
    }

    /// Takes back what a [`Self::fork`] made on the same sources computed: the memoised `S`
    /// of the nodes its searches asked for, the column classes and bounds on `S`, and its
    /// counters. The re-planner finds the legs a move changes from the memo
    /// ([`Self::set_sources`]), so a node a fork's leg asked for must be in it.
    /// Gives back the fork's search state, for the next fork.
    pub fn absorb(&mut self, fork: RoutePlanner) -> Searcher {
        debug_assert!(fork.sinr.sources == self.sinr.sources);
        for (m, f) in self.sinr.memo_db.iter_mut().zip(&fork.sinr.memo_db) {
            if m.is_nan() {
                *m = *f;
            }
        }
        for (m, f) in self.bounds.flight.iter_mut().zip(&fork.bounds.flight) {
            if *m == COLUMN_UNKNOWN {
                *m = *f;
            }
        }
        for (m, f) in self.bounds.col_up.iter_mut().zip(&fork.bounds.col_up) {
            if m.is_nan() {
                *m = *f;
            }
        }
        self.sinr.evaluations += fork.sinr.evaluations;
        self.tracking.expansions += fork.tracking.expansions;
        fork.searcher
    }

    /// Starts (or restarts) recording which lattice nodes the searches ask for and expand.
    pub fn track_nodes(&mut self) {
        self.tracking.shadow = Some(vec![0; (self.lattice.nx * self.lattice.ny).div_ceil(64)]);
        self.tracking.touched = Some(vec![0; self.lattice.len().div_ceil(64)]);
        self.tracking.expanded = Some(vec![0; self.lattice.len().div_ceil(64)]);
    }

    /// The nodes asked for, and the nodes expanded, since [`Self::track_nodes`] or the last
    /// call; recording goes on from empty.
    pub fn take_touched(&mut self) -> (NodeSet, NodeSet) {
        let words = self.lattice.len().div_ceil(64);
        let take = |s: &mut Option<NodeSet>| match s {
            Some(t) => std::mem::replace(t, vec![0; words]),
            None => vec![0; words],
        };
        (
            take(&mut self.tracking.touched),
            take(&mut self.tracking.expanded),
        )
    }

    /// The columns where a higher `S` could lower a penalty bound that the searches used, since
    /// [`Self::track_nodes`] or the last call (one bit per column); recording goes on from empty.
    pub fn take_shadow(&mut self) -> Vec<u64> {
        let words = (self.lattice.nx * self.lattice.ny).div_ceil(64);
        match &mut self.tracking.shadow {
            Some(t) => std::mem::replace(t, vec![0; words]),
            None => vec![0; words],
        }
    }

    /// Replaces the C2 sources (orthogonal interference only: `None` otherwise, and nothing
    /// changes). Every memoised node within the cover radius of a source that was removed,
    /// added or moved gets its `S` computed again; the ones whose value changed are returned.
    /// `S_max` is computed again unless `hold_s_max`.
    ///
    /// A search that expanded none of the changed nodes, and asked for none that got better,
    /// returns the same path on the new sources if `S_max` is unchanged
    /// ([`hdnf_astar::Searcher::search_spec`]). An edge check can change only at points within the cover
    /// radius of a moved source: beyond it a source cannot lift any point to `Γ_ctrl`
    /// ([`Self::edges_affected`]).
    pub fn set_sources(
        &mut self,
        sources: Vec<[f64; 3]>,
        hold_s_max: bool,
    ) -> Option<SourceChange> {
        self.sinr.near.as_ref()?;
        let l = self.lattice;
        let moved: Vec<[f64; 3]> = self
            .sinr
            .sources
            .iter()
            .filter(|q| !sources.contains(q))
            .chain(sources.iter().filter(|q| !self.sinr.sources.contains(q)))
            .copied()
            .collect();
        self.sinr.sources = sources;
        let r = self.sinr.cover_r_m;
        let columns = l.nx * l.ny;
        let mut changed = vec![0u64; l.len().div_ceil(64)];
        let mut better = vec![0u64; l.len().div_ceil(64)];
        // Source indices shift when sources come and go, so every list is rebuilt.
        self.sinr.near = Some(std::sync::Arc::new(self.near_lists()));
        self.bounds.band = self.compute_band();
        self.bounds.flight_comp.clear();
        self.bounds.to_go_key = None;
        self.bounds.col_dist.clear();
        let mut columns_up = vec![0u64; columns.div_ceil(64)];
        for c in 0..columns {
            let x = node_pos(&l, c);
            if !moved
                .iter()
                .any(|q| (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r)
            {
                continue;
            }
            self.bounds.flight[c] = COLUMN_UNKNOWN;
            if let Some(&old) = self.bounds.col_up.get(c) {
                self.bounds.col_up[c] = f64::NAN;
                if old.is_nan() || self.col_up_db(c) > old {
                    columns_up[c / 64] |= 1 << (c % 64);
                }
            }
            for iz in 0..l.nz {
                let n = c + columns * iz;
                let old = self.sinr.memo_db[n];
                if old.is_nan() {
                    continue;
                }
                if moved.len() > MANY_MOVED_SOURCES {
                    // A large change (the backhaul cut or joined again): recomputing every node
                    // to find which ones changed costs more than the searches that follow. Drop
                    // the memo entry and count the node as changed and better, which can only
                    // re-plan more legs, never fewer.
                    self.sinr.memo_db[n] = f32::NAN;
                    changed[n / 64] |= 1 << (n % 64);
                    better[n / 64] |= 1 << (n % 64);
                    continue;
                }
                let new = self.near_sinr_db(n);
                if new.to_bits() != old.to_bits() {
                    self.sinr.memo_db[n] = new;
                    changed[n / 64] |= 1 << (n % 64);
                    if new > old {
                        better[n / 64] |= 1 << (n % 64);
                    }
                }
            }
        }
        let s_max_changed = !hold_s_max && self.refresh_s_max();
        Some(SourceChange {
            nodes: changed,
            better,
            moved,
            s_max_changed,
            columns_up,
        })
    }

    /// Whether anything measured along a polyline of lattice nodes (its edge check, or the
    /// simulation's slots between its points) can differ after the sources `moved`: some node
    /// of it lies within the cover radius plus one horizontal cell diagonal of one of them. A
    /// point between two consecutive nodes lies within that diagonal of one of them, and a
    /// source beyond the cover radius cannot lift a point to `Γ_ctrl` or be its best source
    /// where another reaches it.
    pub fn edges_affected(&self, points_m: &[[f64; 3]], moved: &[[f64; 3]]) -> bool {
        if self.sinr.near.is_none() {
            return true;
        }
        let l = &self.lattice;
        let reach = self.sinr.cover_r_m + (l.cell_m[0].powi(2) + l.cell_m[1].powi(2)).sqrt();
        points_m.iter().any(|p| {
            moved
                .iter()
                .any(|q| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) <= reach * reach)
        })
    }

    /// Starts recording the searches' outage bounds (see [`Self::take_bound_calls`]).
    pub fn track_bounds(&mut self) {
        self.tracking.bound_calls = Some(Vec::new());
    }

    /// The searches run since [`Self::track_bounds`] or the last call, for
    /// [`Self::bound_digest`]; recording goes on from empty.
    pub fn take_bound_calls(&mut self) -> Vec<BoundCall> {
        self.tracking
            .bound_calls
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    /// What the outage bounds of `calls` read, on the current sources: for each call, whether
    /// the columns of its ends have an open node at a horizontal layer and which way the leg is
    /// searched ([`Self::search_nodes`]), then its bound at every node of `nodes`. A search whose classes did not change and whose digest did not change
    /// runs the same way: these are all it reads of nodes it never asked for.
    pub fn bound_digest(&mut self, calls: &[BoundCall], nodes: &[u64]) -> Vec<u32> {
        let mut out = Vec::new();
        self.digest_into(calls, nodes, &mut |x| {
            out.push(x);
            true
        });
        out
    }

    /// `self.bound_digest(calls, nodes) == digest`, stopping at the first value that differs.
    pub fn bound_digest_is(&mut self, calls: &[BoundCall], nodes: &[u64], digest: &[u32]) -> bool {
        let mut at = 0;
        let all = self.digest_into(calls, nodes, &mut |x| {
            let same = digest.get(at) == Some(&x);
            at += 1;
            same
        });
        all && at == digest.len()
    }

    /// Gives [`Self::bound_digest`]'s values in order to `put`, until it answers false; true
    /// when every value was given.
    fn digest_into(
        &mut self,
        calls: &[BoundCall],
        nodes: &[u64],
        put: &mut dyn FnMut(u32) -> bool,
    ) -> bool {
        let columns = self.lattice.nx * self.lattice.ny;
        if calls.is_empty() {
            return true;
        }
        self.ensure_flight();
        for c in calls {
            // The ends' classes, and which way `search_nodes` would search the leg (either
            // orientation of the call: a backwards search records its ends swapped).
            let head = u32::from(self.bounds.flight[c.start % columns]) << 8
                | u32::from(self.bounds.flight[c.goal % columns])
                | u32::from(self.dead_zone_spans_the_way(c.start, c.goal)) << 16
                | u32::from(self.dead_zone_spans_the_way(c.goal, c.start)) << 17;
            if !put(head) {
                return false;
            }
            let ob = self.outage_bound(c.start, c.goal, c.margin_db, c.blocked);
            let band = &self.bounds.band;
            let all = set_nodes(nodes).all(|n| put(ob.at(band, n))) && put(ob.at(band, c.start));
            if let Some(t) = ob.to_go {
                self.bounds.to_go = t;
            }
            if !all {
                return false;
            }
        }
        true
    }
}
