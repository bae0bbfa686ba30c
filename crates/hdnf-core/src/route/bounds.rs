//! What geometry proves about a leg before its search: which columns any source reaches, the
//! legs provably without a C2-feasible path, and the lower bounds on the outages and the
//! penalties still to come.

use super::*;

impl RoutePlanner {
    /// [`RoutePlanner::band`] for the current sources: per column, the fewest horizontal moves
    /// (8-connected, so a Chebyshev distance on the column grid) to a column within the cover
    /// radius of a source. Every column on the way is beyond that radius, so each node a path
    /// enters before it gets there is blocked. `u16::MAX` where no column is within reach.
    pub(super) fn compute_band(&self) -> Vec<u16> {
        let l = self.lattice;
        let r = self.sinr.cover_r_m;
        let mut dist = vec![u16::MAX; l.nx * l.ny];
        let mut queue = std::collections::VecDeque::new();
        // The near lists, where there are, say which columns a source reaches.
        let near = self.sinr.near.as_deref();
        for (c, d) in dist.iter_mut().enumerate() {
            let x = node_pos(&l, c);
            let reached = match near {
                Some(near) => !near[c].is_empty(),
                None => self
                    .sinr
                    .sources
                    .iter()
                    .any(|q| (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r),
            };
            if reached {
                *d = 0;
                queue.push_back(c);
            }
        }
        while let Some(c) = queue.pop_front() {
            let (x, y) = ((c % l.nx) as i64, (c / l.nx) as i64);
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let (u, v) = (x + dx, y + dy);
                    if u < 0 || v < 0 || u >= l.nx as i64 || v >= l.ny as i64 {
                        continue;
                    }
                    let n = u as usize + l.nx * v as usize;
                    if dist[n] == u16::MAX {
                        dist[n] = dist[c].saturating_add(1);
                        queue.push_back(n);
                    }
                }
            }
        }
        dist
    }

    /// Fills `flight` where unknown, and its components.
    pub(super) fn ensure_flight(&mut self) {
        if !self.bounds.flight_comp.is_empty() {
            return;
        }
        let l = self.lattice;
        let columns = l.nx * l.ny;
        for c in 0..columns {
            if self.bounds.flight[c] != COLUMN_UNKNOWN {
                continue;
            }
            // Beyond the cover radius every node is blocked, and below `Γ_ctrl` the column's
            // bound on `S`; else look from the top down.
            let open = self.bounds.band[c] == 0
                && self.col_up_db(c) >= self.sinr.gamma_db
                && (l.min_horizontal_layer..l.nz)
                    .rev()
                    .any(|z| self.open(c + columns * z));
            self.bounds.flight[c] = if open { COLUMN_OPEN } else { COLUMN_BLOCKED };
        }
        let mut comp = vec![u32::MAX; columns];
        let mut next = 0;
        let mut stack = Vec::new();
        for c0 in 0..columns {
            if self.bounds.flight[c0] != COLUMN_OPEN || comp[c0] != u32::MAX {
                continue;
            }
            comp[c0] = next;
            stack.push(c0);
            while let Some(c) = stack.pop() {
                let flight = &self.bounds.flight;
                for_each_column_neighbour(&l, c, |n| {
                    if flight[n] == COLUMN_OPEN && comp[n] == u32::MAX {
                        comp[n] = next;
                        stack.push(n);
                    }
                });
            }
            next += 1;
        }
        self.bounds.flight_comp = comp;
    }

    /// The blocked nodes that every path between the ground nodes `start` and `goal` (in
    /// different columns) enters at its ends: climbing in the start's column to the horizontal
    /// layer (layers `1..=m`), and coming down in the goal's column (layers `0..=m`), with `m`
    /// the lattice's `min_horizontal_layer`. A horizontal move needs both ends at layer `m` or
    /// above, so a path enters the goal's column at layer `m` or above and comes down through
    /// every layer below.
    pub(super) fn end_outages(&mut self, start: usize, goal: usize) -> (u32, u32) {
        let columns = self.lattice.nx * self.lattice.ny;
        let m = self.lattice.min_horizontal_layer;
        (
            self.blocked_in(start % columns, start / columns + 1, m + 1),
            self.blocked_in(goal % columns, 0, m + 1),
        )
    }

    /// True when every path between the ground nodes `start` and `goal` provably enters a node
    /// below `Γ_ctrl`: it must climb or come down through one at its ends, or the goal's column
    /// has no open node at a horizontal layer, or no column next to the start's lies in the
    /// goal's component of such columns (a path moves between columns only at the horizontal
    /// layers, so between components it crosses a column where each of those nodes is
    /// blocked). Then the A*'s first run, which would search every open node reachable from
    /// the start before it gave up, is skipped
    /// ([`hdnf_astar::Searcher::search_spec`]).
    pub fn provably_blocked(&mut self, start: usize, goal: usize) -> bool {
        let columns = self.lattice.nx * self.lattice.ny;
        let (sc, gc) = (start % columns, goal % columns);
        if sc == gc {
            return false;
        }
        self.ensure_flight();
        let target = self.bounds.flight_comp[gc];
        if target == u32::MAX {
            return true;
        }
        let l = self.lattice;
        let mut joined = false;
        for_each_column_neighbour(&l, sc, |n| joined |= self.bounds.flight_comp[n] == target);
        if !joined {
            return true;
        }
        self.end_outages(start, goal) != (0, 0)
    }

    /// [`OutagesToGo`] from `goal`, with nodes below `Γ_ctrl + margin_db` blocked, into
    /// `self.bounds.to_go`; reused while the sources and the goal stay the same.
    pub(super) fn outages_to_go(&mut self, goal: usize, margin_db: f64) {
        let key = (goal, margin_db.to_bits());
        if self.bounds.to_go_key == Some(key) {
            return;
        }
        let threshold = self.sinr.gamma_db + margin_db;
        let Some(hood) = self.bounds.hood.clone() else {
            return;
        };
        let mut field = std::mem::take(&mut self.bounds.to_go);
        field.run(
            &hood,
            goal,
            |v| {
                self.open(v);
                (self.sinr.memo_db[v] as f64) < threshold
            },
            OUTAGE_BFS_NODES,
            OUTAGE_BFS_LEVEL0_NODES,
        );
        self.bounds.to_go = field;
        self.bounds.to_go_key = Some(key);
    }

    /// A lower bound on the blocked nodes still to come from each node to `goal`, for a leg
    /// from `start` ([`Self::provably_blocked`] computed `flight`). Per column, the fewest
    /// columns without an open node at a horizontal layer that a path from it to the goal's
    /// column enters (a 0-1 BFS from the goal's column), plus the blocked nodes of the climb at
    /// the start and the descent at the goal. Consistent: a horizontal move changes the column
    /// term by at most the entered column's weight, and a weight of 1 means the node entered is
    /// blocked; a vertical move in the start's or the goal's column changes the end terms by
    /// exactly the node entered.
    pub(super) fn column_outage_bound(&mut self, start: usize, goal: usize) -> ColumnBound {
        let l = self.lattice;
        let columns = l.nx * l.ny;
        let m = l.min_horizontal_layer;
        let (sc, gc) = (start % columns, goal % columns);
        let dist = match self.bounds.col_dist.iter().find(|(g, _)| *g == gc) {
            Some((_, d)) => d.clone(),
            None => {
                let d = std::sync::Arc::new(self.column_distances(gc));
                if self.bounds.col_dist.len() >= COL_DIST_KEPT {
                    self.bounds.col_dist.clear();
                }
                self.bounds.col_dist.push((gc, d.clone()));
                d
            }
        };
        // `climb[z]`: blocked nodes among layers z+1..=m of the start's column;
        // `descent[z]`: among layers 0..z of the goal's column (z ≤ m).
        let mut climb = vec![0u32; m + 1];
        for z in (0..m).rev() {
            climb[z] = climb[z + 1] + u32::from(!self.open(sc + columns * (z + 1)));
        }
        let mut descent = vec![0u32; m + 1];
        for z in 1..=m {
            descent[z] = descent[z - 1] + u32::from(!self.open(gc + columns * (z - 1)));
        }
        ColumnBound {
            start_column: sc,
            goal_column: gc,
            dist,
            climb,
            descent,
        }
    }

    /// The 0-1 BFS of [`Self::column_outage_bound`] from the goal's column `gc`: per column, the
    /// fewest columns without an open node at a horizontal layer entered on the way to `gc`.
    /// It runs on the column grid with a border of one cell whose distance is 0, so that no
    /// move leaves the grid and none needs a test for the grid's edge; level by level, each
    /// level's columns on a stack (moves out of an open column stay on the level).
    pub(super) fn column_distances(&self, gc: usize) -> Vec<u32> {
        let (nx, ny) = (self.lattice.nx, self.lattice.ny);
        let w = nx + 2;
        let len = w * (ny + 2);
        let mut dist = vec![0u32; len];
        let mut weight = vec![0u8; len];
        for y in 0..ny {
            let row = (y + 1) * w + 1;
            dist[row..row + nx].fill(u32::MAX);
            for (x, wt) in weight[row..row + nx].iter_mut().enumerate() {
                *wt = u8::from(self.bounds.flight[y * nx + x] != COLUMN_OPEN);
            }
        }
        let mut done = vec![false; len];
        let start = (gc / nx + 1) * w + gc % nx + 1;
        dist[start] = 0;
        let (mut level, mut next) = (vec![start], Vec::new());
        loop {
            while let Some(c) = level.pop() {
                // A column may be stacked again at a lower distance; the first pop is final.
                if std::mem::replace(&mut done[c], true) {
                    continue;
                }
                // Entering `c` from a neighbour costs its weight.
                let wc = weight[c];
                let d = dist[c] + u32::from(wc);
                for n in [
                    c - w - 1,
                    c - w,
                    c - w + 1,
                    c - 1,
                    c + 1,
                    c + w - 1,
                    c + w,
                    c + w + 1,
                ] {
                    if d < dist[n] {
                        dist[n] = d;
                        if wc == 0 {
                            level.push(n);
                        } else {
                            next.push(n);
                        }
                    }
                }
            }
            if next.is_empty() {
                break;
            }
            std::mem::swap(&mut level, &mut next);
        }
        let mut out = Vec::with_capacity(nx * ny);
        for y in 0..ny {
            let row = (y + 1) * w + 1;
            out.extend_from_slice(&dist[row..row + nx]);
        }
        out
    }

    /// [`Self::col_up`] at column `c`, computed when unknown (`INFINITY` with no bound).
    pub(super) fn col_up_db(&mut self, c: usize) -> f64 {
        let Some(&v) = self.bounds.col_up.get(c) else {
            return f64::INFINITY;
        };
        if !v.is_nan() {
            return v;
        }
        let x = node_pos(&self.lattice, c);
        // The sources that `S` at the column's nodes counts: its near list (orthogonal mode), or
        // those within the cover radius, chosen by the same test (co-channel).
        let r2 = self.sinr.cover_r_m * self.sinr.cover_r_m;
        let chosen: Vec<usize> = match self.sinr.near.as_deref() {
            Some(near) => near[c].iter().map(|&i| i as usize).collect(),
            None => (0..self.sinr.sources.len())
                .filter(|&i| {
                    (self.sinr.sources[i][0] - x[0]).powi(2)
                        + (self.sinr.sources[i][1] - x[1]).powi(2)
                        <= r2
                })
                .collect(),
        };
        let mut best = 0.0f64;
        for i in chosen {
            let q = self.sinr.sources[i];
            let d = ((q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2)).sqrt();
            let k = (d / UP_BIN_M).floor() as usize;
            if let Some(&p) = self.up_table(q[2]).get(k) {
                best = best.max(p);
            }
        }
        // Interference only lowers the SINR, so this bounds both modes. The 1e-3 dB covers
        // the memo's rounding of `S` to `f32`.
        let db = lin_to_db(best / self.sinr.channel.noise_w);
        let db = if db.is_finite() { db + 1e-3 } else { -1e30 };
        self.bounds.col_up[c] = db;
        db
    }

    /// The table of `up_tables` for a source at `alt_m`, built when first needed.
    pub(super) fn up_table(&mut self, alt_m: f64) -> std::sync::Arc<Vec<f64>> {
        if let Some((_, t)) = self
            .bounds
            .up_tables
            .iter()
            .find(|(a, _)| *a == alt_m.to_bits())
        {
            return t.clone();
        }
        let l = self.lattice;
        let bins = (self.sinr.cover_r_m / UP_BIN_M).ceil() as usize + 2;
        let t: Vec<f64> = (0..bins)
            .map(|k| {
                let d = k as f64 * UP_BIN_M;
                (l.min_horizontal_layer..l.nz)
                    .map(|z| {
                        self.sinr
                            .channel
                            .rx_power_w([0.0, 0.0, alt_m], [d, 0.0, z as f64 * l.cell_m[2]])
                    })
                    .fold(0.0, f64::max)
            })
            .collect();
        let t = std::sync::Arc::new(t);
        if self.bounds.up_tables.len() >= UP_TABLES_MAX {
            // Altitudes come and go as stations are lifted; keep the memory bounded.
            self.bounds.up_tables.clear();
        }
        self.bounds.up_tables.push((alt_m.to_bits(), t.clone()));
        t
    }

    /// The lower bound on a column's penalty for [`ColumnCostToGo::run`]: `λ_out·Ψ` of the
    /// column's bound on `S`, `None` where that bound is below `Γ_ctrl + margin_db`.
    pub(super) fn column_penalty(&mut self, c: usize, margin_db: f64) -> Option<f64> {
        let up = self.col_up_db(c);
        if up < self.sinr.gamma_db + margin_db {
            return None;
        }
        Some(self.sinr.lambda_out * psi(up, self.sinr.s_max_db, self.sinr.gamma_db).unwrap_or(0.0))
    }

    /// The fallback run's outage bound for a search from `start` to `goal` (it takes
    /// `self.bounds.to_go` when it uses it; [`OutageBound::to_go`] gives it back).
    pub(super) fn outage_bound(
        &mut self,
        start: usize,
        goal: usize,
        margin_db: f64,
        blocked: bool,
    ) -> OutageBound {
        let lattice = self.lattice;
        let columns = lattice.nx * lattice.ny;
        let column_bound = if blocked {
            Some(self.column_outage_bound(start, goal))
        } else {
            None
        };
        // The backwards BFS pays off when the start lies in a covered region, which the
        // fallback would otherwise search through before it leaves (a start in a dead zone
        // gets a tight bound from the columns already).
        let want_bfs = blocked && self.bounds.flight[start % columns] == COLUMN_OPEN;
        if want_bfs {
            self.outages_to_go(goal, margin_db);
        }
        let to_go = want_bfs.then(|| std::mem::take(&mut self.bounds.to_go));
        let min_layer = lattice.min_horizontal_layer;
        let gz = goal / columns;
        let climb = min_layer.saturating_sub(gz) as u32;
        let d_goal = u32::from(self.bounds.band.get(goal % columns).copied().unwrap_or(0));
        let exit = if d_goal == 0 {
            0
        } else {
            d_goal.saturating_add(climb)
        };
        let g = goal as u32;
        let (layer, nx) = ((lattice.nx * lattice.ny) as u32, lattice.nx as u32);
        let goal_xyz = [g % layer % nx, g % layer / nx, g / layer];
        OutageBound {
            lattice,
            goal_xyz,
            exit,
            column_bound,
            to_go,
        }
    }
}

/// The fallback run's lower bound on the blocked nodes still to come, from two facts: beyond
/// the cover radius every node is blocked, and a change of column needs the horizontal layer.
/// - A path that reaches a column within some source's reach first climbs to the horizontal
///   layer in its own column, then crosses at least `d − 1` more columns out of reach (`d`: its
///   column's `band`); and from that reach to the goal it crosses `d_goal` columns out of reach
///   and comes down to the goal (`exit`).
/// - A path that never does makes every move left to the goal through blocked nodes.
///
/// The smaller of the two is admissible and consistent: each move changes either by at most
/// one, and only entering a blocked node can lower it. With a provably blocked leg, the larger
/// of that and [`ColumnBound`] (and of [`OutagesToGo`] from a covered start).
pub(super) struct OutageBound {
    lattice: Lattice,
    /// The goal's coordinates on the lattice.
    goal_xyz: [u32; 3],
    exit: u32,
    column_bound: Option<ColumnBound>,
    pub(super) to_go: Option<OutagesToGo>,
}

impl OutageBound {
    /// The bound at node `n`. Called for every node the fallback run labels, so the node's
    /// coordinates come from one pair of `u32` divisions (node indices fit in `u32`).
    pub(super) fn at(&self, band: &[u16], n: usize) -> u32 {
        let l = &self.lattice;
        let (nx, columns) = (l.nx as u32, (l.nx * l.ny) as u32);
        let min_layer = l.min_horizontal_layer as u32;
        let split = |n: u32| {
            let z = n / columns;
            let c = n - z * columns;
            let y = c / nx;
            (c - y * nx, y, z, c)
        };
        let [gx, gy, gz] = self.goal_xyz;
        let (x, y, z, c) = split(n as u32);
        let climb = |z: u32| min_layer.saturating_sub(z);
        let across_xy = x.abs_diff(gx).max(y.abs_diff(gy));
        let moves = if across_xy == 0 {
            z.abs_diff(gz)
        } else {
            across_xy
                .max(z.abs_diff(gz))
                .max(climb(z) + across_xy + climb(gz))
        };
        let d = u32::from(band.get(c as usize).copied().unwrap_or(0));
        let via_reach = if d == 0 {
            0
        } else {
            (d - 1).saturating_add(climb(z))
        }
        .saturating_add(self.exit);
        let across = self
            .column_bound
            .as_ref()
            .map_or(0, |b| b.at_column(c as usize, z as usize));
        let near_goal = self.to_go.as_ref().map_or(0, |t| t.at(n));
        via_reach.min(moves).max(across).max(near_goal)
    }
}

/// [`RoutePlanner::column_outage_bound`], evaluated per node.
pub(super) struct ColumnBound {
    start_column: usize,
    goal_column: usize,
    dist: std::sync::Arc<Vec<u32>>,
    climb: Vec<u32>,
    descent: Vec<u32>,
}

impl ColumnBound {
    /// The bound at the node of column `c` and layer `z`.
    pub(super) fn at_column(&self, c: usize, z: usize) -> u32 {
        let m = self.descent.len() - 1;
        if c == self.goal_column {
            return self.descent[z.min(m)];
        }
        let climb = if c == self.start_column {
            self.climb.get(z).copied().unwrap_or(0)
        } else {
            0
        };
        self.dist[c]
            .saturating_add(self.descent[m])
            .saturating_add(climb)
    }
}
