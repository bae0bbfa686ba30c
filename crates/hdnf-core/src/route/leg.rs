//! How a leg is searched: the direction, the bounds, the check between nodes and its margins.

use super::*;

/// One search of [`RoutePlanner::plan_leg_traced`]: its path and, when it was checked, what
/// the edge check said.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// Node positions, m.
    pub points_m: Vec<[f64; 3]>,
    /// `Some(covered)` when [`RoutePlanner::edges_covered`] ran on it.
    pub edges_covered: Option<bool>,
}

impl RoutePlanner {
    /// Plans one leg from the ground node under `from` to the ground node under `to`.
    /// `move_weight_per_m` is `ω_e·η·W_u`.
    ///
    /// The A* of SPEC §10 guarantees `S ≥ Γ_ctrl` at every node of a feasible path, but a UAV
    /// also flies between nodes, where the SINR can dip (between the discs of two stations, say).
    /// So a feasible leg is checked every [`EDGE_CHECK_STEP_M`] along its edges; if it dips
    /// below Γ_ctrl, the leg is planned again with nodes within [`EDGE_MARGINS_DB`] of Γ_ctrl
    /// treated as outage too, and the first re-plan that passes the check replaces it.
    pub fn plan_leg(&mut self, from: [f64; 2], to: [f64; 2], move_weight_per_m: f64) -> Leg {
        self.plan_leg_traced(from, to, move_weight_per_m, &mut |_| {})
    }

    /// [`Self::plan_leg`], reporting each search it ran, in order.
    pub fn plan_leg_traced(
        &mut self,
        from: [f64; 2],
        to: [f64; 2],
        move_weight_per_m: f64,
        trace: &mut dyn FnMut(Attempt),
    ) -> Leg {
        let leg = self.plan_leg_with_margin(from, to, move_weight_per_m, 0.0);
        if !leg.feasible {
            trace(Attempt {
                points_m: leg.points_m.clone(),
                edges_covered: None,
            });
            return leg;
        }
        let covered = self.edges_covered(&leg.points_m);
        trace(Attempt {
            points_m: leg.points_m.clone(),
            edges_covered: Some(covered),
        });
        if covered {
            return leg;
        }
        for margin in EDGE_MARGINS_DB {
            let again = self.plan_leg_with_margin(from, to, move_weight_per_m, margin);
            let covered = again.feasible && self.edges_covered(&again.points_m);
            trace(Attempt {
                points_m: again.points_m.clone(),
                edges_covered: again.feasible.then_some(covered),
            });
            if covered {
                return again;
            }
        }
        leg
    }

    /// True when `S ≥ Γ_ctrl` all along the polyline (sampled every [`EDGE_CHECK_STEP_M`]).
    pub fn edges_covered(&self, points_m: &[[f64; 3]]) -> bool {
        self.edges_above(points_m, crate::channel::db_to_lin(self.sinr.gamma_db))
    }

    /// True when `S ≥ Γ_ctrl + margin_db` at every node of the polyline and all along its edges
    /// (sampled as [`Self::edges_covered`] samples them).
    pub fn keeps_margin(&self, points_m: &[[f64; 3]], margin_db: f64) -> bool {
        let need = crate::channel::db_to_lin(self.sinr.gamma_db + margin_db);
        points_m.iter().all(|&x| self.sinr_lin(x) >= need) && self.edges_above(points_m, need)
    }

    /// The SINR at `x`, linear. Only a source within the cover radius can lift a point to
    /// Γ_ctrl (orthogonal mode), so the others are skipped before their power is computed.
    fn sinr_lin(&self, x: [f64; 3]) -> f64 {
        self.sinr
            .channel
            .sinr_within(&self.sinr.sources, x, self.sinr.cover_r_m)
    }

    /// True when the SINR reaches `need` (linear) between the nodes of the polyline, every
    /// [`EDGE_CHECK_STEP_M`].
    fn edges_above(&self, points_m: &[[f64; 3]], need: f64) -> bool {
        for w in points_m.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len =
                ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            let n = (len / EDGE_CHECK_STEP_M).ceil() as usize;
            for i in 1..n {
                let f = i as f64 / n as f64;
                let x = [
                    a[0] + f * (b[0] - a[0]),
                    a[1] + f * (b[1] - a[1]),
                    a[2] + f * (b[2] - a[2]),
                ];
                if self.sinr_lin(x) < need {
                    return false;
                }
            }
        }
        true
    }

    pub(super) fn plan_leg_with_margin(
        &mut self,
        from: [f64; 2],
        to: [f64; 2],
        move_weight_per_m: f64,
        margin_db: f64,
    ) -> Leg {
        let (start, goal) = (self.ground_node(from), self.ground_node(to));
        let lattice = self.lattice;
        match self.search_nodes(start, goal, move_weight_per_m, margin_db) {
            Ok(p) => Leg {
                points_m: p.nodes.iter().map(|&n| node_pos(&lattice, n)).collect(),
                feasible: p.feasible,
                outage_nodes: p.outage_nodes,
                cost: p.cost,
                length_m: p.length_m,
            },
            // Start and goal come from `ground_node`, so they are always in range; keep the
            // planner total anyway with a straight, unplanned leg.
            Err(_) => {
                let (a, b) = (node_pos(&lattice, start), node_pos(&lattice, goal));
                let len = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
                Leg {
                    points_m: vec![a, b],
                    feasible: false,
                    outage_nodes: 1,
                    cost: move_weight_per_m * len,
                    length_m: len,
                }
            }
        }
    }

    /// The A* of SPEC §10 between two lattice nodes, with nodes below `Γ_ctrl + margin_db`
    /// treated as outage (no check between nodes).
    pub fn search_nodes(
        &mut self,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        margin_db: f64,
    ) -> Result<hdnf_astar::Path, hdnf_astar::SearchError> {
        // A closed end is never entered, in either direction (a backwards search starts at the
        // goal), so a leg with one has no path.
        if start != goal && (self.is_closed(start) || self.is_closed(goal)) {
            return Err(hdnf_astar::SearchError::Unreachable { start, goal });
        }
        let lattice = self.lattice;
        let columns = lattice.nx * lattice.ny;
        // When the geometry proves the leg infeasible, the first run is skipped, and the
        // lexicographic run gets a second bound: the columns beyond reach it must still cross.
        let blocked = self.provably_blocked(start, goal);
        // A fallback leg from a dead zone into a covered region is searched the other way
        // when the dead zone spans most of the way. Forwards, the extra cost that the covered
        // end asks for (climbing to where its open nodes are) comes last, where the heuristic
        // cannot see it, and the search fills every layer of the dead zone first; backwards it
        // comes first, and the dead zone, where the heuristic is exact, is crossed along one
        // path. But where the dead zone is short and a large covered region lies between it
        // and the goal, the backwards search fills that region first, and forwards is the
        // cheaper way ([`REVERSE_MIN_DEAD_SHARE`]). Path costs differ between the directions
        // only by the two end nodes' terms, the same for every path, so the optimum is the
        // same path set.
        let reverse = blocked
            && self.bounds.flight[start % columns] != COLUMN_OPEN
            && self.bounds.flight[goal % columns] == COLUMN_OPEN
            && self.dead_zone_spans_the_way(start, goal);
        if reverse {
            let mut p = self.search_one_way(
                goal,
                start,
                move_weight_per_m,
                margin_db,
                true,
                0,
                usize::MAX,
            )?;
            p.nodes.reverse();
            let (outages, cost) =
                self.forward_terms(start, goal, p.outage_nodes, p.cost, margin_db);
            p.outage_nodes = outages;
            p.cost = cost;
            p.feasible = p.outage_nodes == 0;
            return Ok(p);
        }
        if self.strategy.floor_on
            && blocked
            && self.bounds.flight[start % columns] == COLUMN_OPEN
            && self.bounds.flight[goal % columns] != COLUMN_OPEN
        {
            return self.search_from_region(start, goal, move_weight_per_m, margin_db);
        }
        self.search_one_way(
            start,
            goal,
            move_weight_per_m,
            margin_db,
            blocked,
            0,
            usize::MAX,
        )
    }

    /// Whether the dead zone around the start column spans at least [`REVERSE_MIN_DEAD_SHARE`]
    /// of the columns between the ends (Chebyshev), measured by `band`: the fewest columns from
    /// the start's to one within a source's reach.
    pub(super) fn dead_zone_spans_the_way(&self, start: usize, goal: usize) -> bool {
        let l = self.lattice;
        let xy = |n: usize| (n % l.nx, (n / l.nx) % l.ny);
        let ((sx, sy), (gx, gy)) = (xy(start), xy(goal));
        let way = sx.abs_diff(gx).max(sy.abs_diff(gy));
        let dead = self
            .bounds
            .band
            .get(start % (l.nx * l.ny))
            .copied()
            .unwrap_or(u16::MAX);
        f64::from(dead) >= REVERSE_MIN_DEAD_SHARE * way as f64
    }

    /// The search of a provably blocked leg from a covered region (a column with an open node
    /// at a horizontal layer) into a dead zone.
    ///
    /// Every node of the region has the same fewest outages to the goal, and where the outage
    /// bound undershoots it, the search fills the whole region, every layer of it, before it
    /// looks further. So a search that runs long is stopped, a search the other way (from the
    /// dead zone, where the bound is tight, so usually short) tells the optimum's outages, and
    /// the search starts again with them as a floor ([`FallbackHint`]). The result is the same
    /// optimum as without (the replan benchmark checks that the paths are the same, too).
    pub(super) fn search_from_region(
        &mut self,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        margin_db: f64,
    ) -> Result<hdnf_astar::Path, hdnf_astar::SearchError> {
        match self.search_one_way(
            start,
            goal,
            move_weight_per_m,
            margin_db,
            true,
            0,
            FLOOR_TRY_EXPANSIONS,
        ) {
            Err(hdnf_astar::SearchError::BudgetExhausted) => {}
            out => return out,
        }
        let mut floor = 0;
        if let Ok(p) = self.search_one_way(
            goal,
            start,
            move_weight_per_m,
            margin_db,
            true,
            0,
            FLOOR_PROBE_EXPANSIONS,
        ) {
            floor = self
                .forward_terms(start, goal, p.outage_nodes, p.cost, margin_db)
                .0 as u32;
        }
        self.search_one_way(
            start,
            goal,
            move_weight_per_m,
            margin_db,
            true,
            floor,
            usize::MAX,
        )
    }

    /// The outages and cost from `start` to `goal` of a path searched from `goal` to `start`
    /// with these: forwards the leg enters `goal` and not `start`, backwards the other way
    /// round.
    pub(super) fn forward_terms(
        &mut self,
        start: usize,
        goal: usize,
        outages: usize,
        cost: f64,
        margin_db: f64,
    ) -> (usize, f64) {
        let (_, mut field) = self.split(margin_db);
        let term = |c: NodeClass| match c {
            NodeClass::Blocked => (1, 0.0),
            // A leg's ends are open ([`super::reachable_tasks`]); a closed one adds nothing.
            NodeClass::Closed => (0, 0.0),
            NodeClass::Open { penalty } => (0, penalty),
        };
        let (o_in, pen_in) = term(field.class(goal));
        let (o_out, pen_out) = term(field.class(start));
        (
            (outages + o_in).saturating_sub(o_out),
            cost + pen_in - pen_out,
        )
    }

    /// [`Self::search_nodes`] in the given direction; `blocked`: the leg is provably blocked;
    /// `floor`: a floor on the optimum's outages (used where it exceeds the outage bound at
    /// `start`); the search gives up after `max_expansions`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn search_one_way(
        &mut self,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        margin_db: f64,
        blocked: bool,
        floor: u32,
        max_expansions: usize,
    ) -> Result<hdnf_astar::Path, hdnf_astar::SearchError> {
        let lattice = self.lattice;
        let columns = lattice.nx * lattice.ny;
        let (gx, gy) = (goal % lattice.nx, (goal / lattice.nx) % lattice.ny);
        if let Some(calls) = self.tracking.bound_calls.as_mut() {
            let call = BoundCall {
                start,
                goal,
                margin_db,
                blocked,
            };
            // The outage floor's searches repeat the first one's bound.
            if !calls.contains(&call) {
                calls.push(call);
            }
        }
        let outage_bound = self.outage_bound(start, goal, margin_db, blocked);
        let band = std::mem::take(&mut self.bounds.band);
        let bound = |n: usize| outage_bound.at(&band, n);
        // The feasible run of a long leg gets the penalties still to come as a bound
        // ([`ColumnCostToGo`]).
        let (sx, sy) = (start % lattice.nx, (start / lattice.nx) % lattice.ny);
        let with_cost = self.strategy.cost_bound_on
            && !blocked
            && !self.bounds.col_up.is_empty()
            && sx.abs_diff(gx).max(sy.abs_diff(gy)) >= COST_BOUND_MIN_COLUMNS;
        let mut to_go_cost = std::mem::take(&mut self.bounds.cost_to_go);
        if with_cost {
            to_go_cost.run(&lattice, start, goal, move_weight_per_m, |c| {
                self.column_penalty(c, margin_db)
            });
        }
        let cost_bound = |n: usize| {
            if with_cost {
                to_go_cost.bound(&lattice, n)
            } else {
                0.0
            }
        };
        let mut expanded = self.tracking.expanded.take();
        let mut expansions = 0usize;
        let (searcher, mut field) = self.split(margin_db);
        let on_expand = |n: usize| {
            expansions += 1;
            if let Some(e) = expanded.as_deref_mut() {
                e[n / 64] |= 1 << (n % 64);
            }
        };
        let hint = FallbackHint {
            outage_floor: if floor > bound(start) { floor } else { 0 },
            max_expansions,
        };
        let spec = SearchSpec {
            feasible_run: !blocked,
            hint,
            ..SearchSpec::new(start, goal, move_weight_per_m)
        }
        .with_outage_bound(bound)
        .with_cost_bound(cost_bound);
        let out = searcher.search_spec(&lattice, spec, |n| field.class(n), on_expand);
        self.tracking.expanded = expanded;
        self.tracking.expansions += expansions;
        if with_cost
            && let (Some(t), Some(sh)) = (
                self.tracking.touched.as_deref(),
                self.tracking.shadow.as_deref_mut(),
            )
        {
            // The columns asked for: every column the leg's searches asked for so far, a
            // superset of this search's (a retry with a margin asks again for nodes the first
            // search asked for, and `touched` keeps only one bit).
            let mut asked = vec![false; columns];
            for n in set_nodes(t) {
                asked[n % columns] = true;
            }
            to_go_cost.shadow(&lattice, (0..columns).filter(|&c| asked[c]), sh);
        }
        self.bounds.cost_to_go = to_go_cost;
        self.bounds.band = band;
        if let Some(t) = outage_bound.to_go {
            self.bounds.to_go = t;
        }
        out
    }
}
