//! Bounds for the searches: [`OutagesToGo`], the outages still to come near a goal, and
//! [`ColumnCostToGo`], the penalties still to come over the columns.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::lattice::{Lattice, metric_length_m};
use crate::neighbourhood::Neighbourhood;

/// A lower bound on the blocked nodes that a path from each node to a goal still enters, for
/// the fallback run of [`Searcher::search_with_outage_bound`]: exact near the goal, and a
/// constant cap beyond.
///
/// [`OutagesToGo::run`] runs a 0-1 BFS backwards from the goal (moves are symmetric, and
/// entering `v` costs `[v blocked]`), settling nodes in order of their count. It stops when
/// it has settled `max_nodes` nodes, or `max_level0` nodes at count 0 (the goal lies in a
/// large open region, where the bound would be 0 anyway). So a leg that ends in a small dead
/// zone gets the exact count near its end for the price of that zone. With `L` the smallest
/// count among the nodes not settled, the bound is `min(d(v), L)`, where `d(v)` is the BFS
/// distance so far (`u32::MAX` for a node not reached). It is admissible, because every node
/// not settled has a true count of at least `L`, and consistent, because the exact count is,
/// and capping it at `L` keeps it so.
///
/// ```
/// use hdnf_astar::{Lattice, Neighbourhood, OutagesToGo};
///
/// // A 5 × 1 × 1 strip, horizontal moves allowed; cells 1 and 2 are blocked.
/// let lattice = Lattice::new(5, 1, 1, [10.0, 10.0, 10.0], 0)?;
/// let hood = Neighbourhood::new(&lattice)?;
/// let mut field = OutagesToGo::default();
/// field.run(&hood, 4, |v| v == 1 || v == 2, usize::MAX, usize::MAX);
/// assert_eq!((0..5).map(|v| field.at(v)).collect::<Vec<_>>(), [2, 1, 0, 0, 0]);
/// // Settling at most three nodes (4, 3 and 2, all at count 0): 1 beyond them.
/// field.run(&hood, 4, |v| v == 1 || v == 2, 3, usize::MAX);
/// assert_eq!((0..5).map(|v| field.at(v)).collect::<Vec<_>>(), [1, 1, 0, 0, 0]);
/// # Ok::<(), hdnf_astar::LatticeError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct OutagesToGo {
    dist: Vec<u32>,
    settled: Vec<bool>,
    /// The nodes whose `dist` is set, to reset them for the next run.
    reached: Vec<u32>,
    deque: std::collections::VecDeque<u32>,
    cap: u32,
}

impl OutagesToGo {
    /// The backwards 0-1 BFS from `goal` over the classes `blocked(v)`, stopped after
    /// `max_nodes` settled nodes, or `max_level0` settled at count 0. `blocked` is asked at most
    /// once per node, only for the nodes the BFS settles. The buffers of the last run are
    /// reused.
    pub fn run(
        &mut self,
        hood: &Neighbourhood,
        goal: usize,
        mut blocked: impl FnMut(usize) -> bool,
        max_nodes: usize,
        max_level0: usize,
    ) {
        let len = hood.lattice().len();
        reset_marked(
            &mut self.dist,
            &mut self.settled,
            &mut self.reached,
            len,
            u32::MAX,
        );
        self.deque.clear();
        self.cap = 0;
        if goal >= len {
            return;
        }
        let (dist, settled, reached, deque) = (
            &mut self.dist,
            &mut self.settled,
            &mut self.reached,
            &mut self.deque,
        );
        dist[goal] = 0;
        reached.push(goal as u32);
        deque.push_back(goal as u32);
        let mut count = 0usize;
        while let Some(v) = deque.pop_front() {
            let v = v as usize;
            if settled[v] {
                continue;
            }
            let d = dist[v];
            if count >= max_nodes || (d == 0 && count >= max_level0) {
                // Every node with a count below `d` is settled (0-1 BFS order).
                self.cap = d;
                return;
            }
            settled[v] = true;
            count += 1;
            let w = u32::from(blocked(v));
            let next = d + w;
            hood.for_each(v, |u, _| {
                if !settled[u] && next < dist[u] {
                    if dist[u] == u32::MAX {
                        reached.push(u as u32);
                    }
                    dist[u] = next;
                    if w == 0 {
                        deque.push_front(u as u32);
                    } else {
                        deque.push_back(u as u32);
                    }
                }
            });
        }
        self.cap = u32::MAX;
    }

    /// The bound at node `v` (0 before a run, and out of range).
    #[inline]
    pub fn at(&self, v: usize) -> u32 {
        self.dist.get(v).map_or(0, |&d| d.min(self.cap))
    }
}

/// Makes per-node scratch arrays of `len` entries ready for a new run: resized (and filled with
/// `init` / `false`) when the length differs, else reset only where the last run `reached`.
fn reset_marked<T: Copy>(
    dist: &mut Vec<T>,
    settled: &mut Vec<bool>,
    reached: &mut Vec<u32>,
    len: usize,
    init: T,
) {
    if dist.len() != len {
        *dist = vec![init; len];
        *settled = vec![false; len];
        reached.clear();
    }
    for &v in reached.iter() {
        dist[v as usize] = init;
        settled[v as usize] = false;
    }
    reached.clear();
}

// ---------------------------------------------------------------------------------------------
// Cost to go over the columns
// ---------------------------------------------------------------------------------------------

/// A lower bound on the cost still to come (motion and penalties) from each node to a goal, for
/// the feasible run of [`Searcher::search_spec`]: a search backwards from the goal's
/// column over the lattice's columns, where entering a column costs the horizontal move's
/// motion term plus a lower bound on the penalty of any node of that column at a horizontal
/// layer.
///
/// The distance heuristic alone knows nothing of the penalties. With penalties far smaller
/// than a move's motion term, that leaves every node whose detour costs less than the penalties
/// still to come below the goal's key, and the search fills a band of columns and most layers
/// around long legs. This bound adds the penalties (by column) and the climb and descent that a
/// change of column needs, so the layers above the best ones fall out.
///
/// [`ColumnCostToGo::run`] is an A* over the columns, from the goal's towards the start's: it
/// settles columns in order of their cost `D(c)` plus `h(c)`, the motion term of the octile
/// distance to the start's column, until the smallest key `F` not settled passes the start's
/// cost by a margin. A column not settled gets `max(0, F − h(c))`. That is admissible, because
/// a cheapest way to such a column passes a column not settled, whose key is at least `F`,
/// and `h` is consistent; and the bound is consistent, as `h` is, and a settled column's
/// key is at most `F`. Towards one start the search settles an ellipse of columns around the
/// leg rather than the disk of every column as cheap as the start's, and near the leg the bound
/// is the same. A column whose `penalty` is `None` (no node at a horizontal layer can be
/// entered) is never entered, so with no such path the bound is infinite, and the feasible run
/// ends at once.
///
/// For a node `v` in column `c` at layer `z`, the bound is
/// `D(c) + w·(Δz·(a − z) + e·|a − b| + Δz·(b − z_goal))` with `a = max(z, m)`,
/// `b = max(z_goal, m)` (in the goal's column, `D` = 0 and at most `w·Δz·|z − z_goal|`): the column cost, the pure vertical
/// climb to the horizontal layer `m`, at least `e` (the smallest extra length of a move that
/// changes layer as it changes column, never more than `Δz`) for each layer between `a` and
/// `b`, and the pure vertical descent to the goal. It is consistent: a horizontal move changes
/// `D` by at most its horizontal motion and the penalty of the node it enters, and the
/// vertical term by at most what the move's length adds to its horizontal length.
///
/// ```
/// use hdnf_astar::{ColumnCostToGo, Lattice, NodeClass, Searcher};
///
/// // 6 × 1 columns, 3 layers, horizontal moves from layer 1; every node costs 1 to enter.
/// let lattice = Lattice::new(6, 1, 3, [10.0, 10.0, 5.0], 1)?;
/// let (start, goal) = (lattice.index(0, 0, 0).ok_or("s")?, lattice.index(5, 0, 0).ok_or("g")?);
/// let mut to_go = ColumnCostToGo::default();
/// to_go.run(&lattice, start, goal, 2.0, |_column| Some(1.0));
/// // Five moves of 10 m at weight 2, four penalties (the goal's column counts none), the
/// // climb and the descent of 5 m each.
/// assert!((to_go.bound(&lattice, start) - (100.0 + 4.0 + 20.0)).abs() < 1e-6);
/// let exact = Searcher::new(&lattice).search(&lattice, start, goal, 2.0, |_| NodeClass::Open { penalty: 1.0 })?;
/// assert!(to_go.bound(&lattice, start) <= exact.cost);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct ColumnCostToGo {
    dist: Vec<f64>,
    settled: Vec<bool>,
    /// The columns whose `dist` is set, to reset them for the next run.
    reached: Vec<u32>,
    heap: BinaryHeap<Reverse<(u64, u32)>>,
    /// The smallest key not settled (`INFINITY` when every reachable column was).
    cap: f64,
    goal: usize,
    /// The start's column, and the weight of the octile distance to it (`h`), a little under
    /// `move_weight_per_m`.
    start_col: usize,
    toward_w: f64,
    /// The last run's lattice: columns per row and cell sizes.
    nx: usize,
    cell_m: [f64; 3],
    move_weight_per_m: f64,
    /// Per layer (below, at and above the horizontal layer) the vertical term, and the same
    /// for the goal's layer; see the type's documentation.
    vertical: Vec<f64>,
    /// The same in the goal's column, where a path may also just climb or come down.
    vertical_goal: Vec<f64>,
    /// Scratch space of [`Self::shadow`].
    shadow_b: Vec<f64>,
    shadow_done: Vec<bool>,
    shadow_touched: Vec<u32>,
}

impl ColumnCostToGo {
    /// The backwards search from `goal`'s column towards `start`'s, with weight
    /// `move_weight_per_m` (`ω_e·η·W_u`) on the horizontal lengths and `penalty(column)` (a
    /// lower bound, ≥ 0, on the penalty of any node of that column at a horizontal layer;
    /// `None` when none of them can be entered). `penalty` is asked at most once per column,
    /// only for the columns the search settles. The buffers of the last run are reused.
    pub fn run(
        &mut self,
        lattice: &Lattice,
        start: usize,
        goal: usize,
        move_weight_per_m: f64,
        mut penalty: impl FnMut(usize) -> Option<f64>,
    ) {
        let columns = lattice.nx * lattice.ny;
        reset_marked(
            &mut self.dist,
            &mut self.settled,
            &mut self.reached,
            columns,
            f64::INFINITY,
        );
        self.heap.clear();
        self.cap = f64::INFINITY;
        self.goal = goal;
        let w = move_weight_per_m + 0.0;
        self.move_weight_per_m = w;
        let (m, cz) = (lattice.min_horizontal_layer, lattice.cell_m[2]);
        let gz = goal / columns.max(1);
        // The smallest extra length that a change of layer adds to a move between columns.
        let extra = [(1, 0), (0, 1), (1, 1)]
            .iter()
            .map(|&(dx, dy)| {
                metric_length_m(lattice.cell_m, dx, dy, 1)
                    - metric_length_m(lattice.cell_m, dx, dy, 0)
            })
            .fold(f64::INFINITY, f64::min)
            .max(0.0);
        // As the distance heuristic: climb to `a = max(z, m)`, change layer to `b = max(z_goal, m)`
        // while crossing (at least `extra` per layer), come down to the goal.
        let b = gz.max(m);
        self.vertical = (0..lattice.nz.max(1))
            .map(|z| {
                let a = z.max(m);
                w * (cz * (a - z) as f64 + extra * a.abs_diff(b) as f64 + cz * (b - gz) as f64)
            })
            .collect();
        // In the goal's column a path may also stay in it.
        self.vertical_goal = self
            .vertical
            .iter()
            .enumerate()
            .map(|(z, &v)| v.min(w * cz * z.abs_diff(gz) as f64))
            .collect();
        if columns == 0 || goal >= lattice.len() || start >= lattice.len() {
            return;
        }
        let (gc, sc) = (goal % columns, start % columns);
        let lens = [
            metric_length_m(lattice.cell_m, 1, 0, 0),
            metric_length_m(lattice.cell_m, 0, 1, 0),
            metric_length_m(lattice.cell_m, 1, 1, 0),
        ];
        let margin = w * (2.0 * lens[2] + 2.0 * cz * m as f64);
        let mut stop = f64::INFINITY;
        self.start_col = sc;
        (self.nx, self.cell_m) = (lattice.nx, lattice.cell_m);
        // Slightly under the weight, so that rounding cannot make the order inconsistent.
        self.toward_w = w * (1.0 - 1e-9);
        self.dist[gc] = 0.0;
        self.reached.push(gc as u32);
        let h0 = self.toward(gc);
        self.heap.push(Reverse((h0.to_bits(), gc as u32)));
        while let Some(Reverse((key, c))) = self.heap.pop() {
            let c = c as usize;
            if self.settled[c] {
                continue;
            }
            let f = f64::from_bits(key);
            if f > stop {
                // Every column with a lower key is settled (A* order).
                self.cap = f;
                return;
            }
            let d = self.dist[c];
            self.settled[c] = true;
            if c == sc {
                stop = d * 1.02 + margin;
            }
            // Entering `c` from a neighbour costs the move and `c`'s penalty (none for the goal's
            // column, which the distance heuristic covers).
            let p = if c == gc {
                0.0
            } else {
                match penalty(c) {
                    Some(p) => p.max(0.0),
                    None => continue,
                }
            };
            let (x, y) = (c % lattice.nx, c / lattice.nx);
            for v in y.saturating_sub(1)..=(y + 1).min(lattice.ny - 1) {
                for u in x.saturating_sub(1)..=(x + 1).min(lattice.nx - 1) {
                    let n = u + lattice.nx * v;
                    if n == c || self.settled[n] {
                        continue;
                    }
                    let len = lens[usize::from(u != x && v != y) * 2 + usize::from(u == x)];
                    // Rounded down, so that summing can never exceed a real path's cost.
                    let nd = (d + w * len + p) * (1.0 - 1e-12);
                    if nd < self.dist[n] {
                        if self.dist[n] == f64::INFINITY {
                            self.reached.push(n as u32);
                        }
                        self.dist[n] = nd;
                        let f = nd + self.toward(n);
                        self.heap.push(Reverse((f.to_bits(), n as u32)));
                    }
                }
            }
        }
    }

    /// The bound at the column `c` (`INFINITY` where no path of enterable columns reaches the
    /// goal's; 0 before a run).
    #[inline]
    pub fn column(&self, c: usize) -> f64 {
        match (self.dist.get(c), self.settled.get(c)) {
            (Some(&d), Some(true)) => d.min(self.cap),
            (Some(_), _) if self.cap == f64::INFINITY => f64::INFINITY,
            (Some(_), _) => (self.cap - self.toward(c)).max(0.0),
            _ => 0.0,
        }
    }

    /// `h(c)`: the weighted octile distance from column `c` to the start's.
    #[inline]
    fn toward(&self, c: usize) -> f64 {
        if self.toward_w == 0.0 {
            return 0.0;
        }
        let nx = self.nx.max(1);
        let (sx, sy) = (self.start_col % nx, self.start_col / nx);
        let (a, b) = ((c % nx).abs_diff(sx), (c / nx).abs_diff(sy));
        let k = a.min(b);
        let cm = self.cell_m;
        self.toward_w
            * (metric_length_m(cm, 1, 1, 0) * k as f64
                + cm[0] * (a - k) as f64
                + cm[1] * (b - k) as f64)
    }

    /// The bound at node `v` of `lattice` (the lattice of the last run): see the type's
    /// documentation.
    #[inline]
    pub fn bound(&self, lattice: &Lattice, v: usize) -> f64 {
        let columns = lattice.nx * lattice.ny;
        let c = v % columns.max(1);
        if self.dist.is_empty() {
            return 0.0;
        }
        if c == self.goal % columns.max(1) {
            return self.vertical_goal.get(v / columns).copied().unwrap_or(0.0) * (1.0 - 1e-9);
        }
        let vertical = self.vertical.get(v / columns).copied().unwrap_or(0.0);
        (self.column(c) + vertical) * (1.0 - 1e-9)
    }

    /// Adds to `out` (one bit per column) every column `x` through which a change of the
    /// column penalties could lower the bound at one of `columns` (the columns a search asked
    /// for): a 2D path from `c` through `x` costs at least `w·(o(c, x) + o(x, goal))`, with `o`
    /// the octile length on the columns, so `x` counts when that is below the bound at `c`. If
    /// no penalty falls in any column of `out`, every bound the search used is still below the
    /// new one, and the search's result stands (`hdnf_core::replan` relies on this).
    pub fn shadow(
        &mut self,
        lattice: &Lattice,
        columns_asked: impl IntoIterator<Item = usize>,
        out: &mut [u64],
    ) {
        let columns = lattice.nx * lattice.ny;
        let w = self.move_weight_per_m;
        if self.dist.is_empty() || columns == 0 {
            return;
        }
        let gc = self.goal % columns;
        let (gx, gy) = (gc % lattice.nx, gc / lattice.nx);
        let (cx, cy) = (lattice.cell_m[0], lattice.cell_m[1]);
        let diag = metric_length_m(lattice.cell_m, 1, 1, 0);
        let octile = |c: usize| {
            let (a, b) = (
                (c % lattice.nx).abs_diff(gx) as f64,
                (c / lattice.nx).abs_diff(gy) as f64,
            );
            let k = a.min(b);
            k * diag + (a - k) * cx + (b - k) * cy
        };
        // B(x) = min over asked columns c of o(c, x) − bound(c)/w; x counts when
        // B(x) + o(x, goal) < 0 (with a relative slack, so rounding can only add columns).
        let mut b = std::mem::take(&mut self.shadow_b);
        let mut done = std::mem::take(&mut self.shadow_done);
        let mut touched = std::mem::take(&mut self.shadow_touched);
        reset_marked(&mut b, &mut done, &mut touched, columns, f64::INFINITY);
        let mut heap: BinaryHeap<Reverse<(i64, u32)>> = BinaryHeap::new();
        let scale = 1e6;
        let mut full = false;
        for c in columns_asked {
            if c >= columns || c == gc {
                continue;
            }
            let d = self.column(c);
            if w <= 0.0 || !d.is_finite() {
                // With no motion weight any column may matter; an infinite bound may fall anywhere.
                full = true;
                break;
            }
            let v = -d / w;
            if v < b[c] {
                if b[c] == f64::INFINITY {
                    touched.push(c as u32);
                }
                b[c] = v;
                heap.push(Reverse(((v * scale).floor() as i64, c as u32)));
            }
        }
        if full {
            heap.clear();
            out.iter_mut().for_each(|o| *o = u64::MAX);
        }
        let lens = [cx, cy, diag];
        while let Some(Reverse((_, c))) = heap.pop() {
            let c = c as usize;
            if done[c] {
                continue;
            }
            done[c] = true;
            let bc = b[c];
            let o = octile(c);
            if bc + o >= 1e-9 * o.max(1.0) {
                continue;
            }
            if let Some(word) = out.get_mut(c / 64) {
                *word |= 1 << (c % 64);
            }
            let (x, y) = (c % lattice.nx, c / lattice.nx);
            for v in y.saturating_sub(1)..=(y + 1).min(lattice.ny - 1) {
                for u in x.saturating_sub(1)..=(x + 1).min(lattice.nx - 1) {
                    let n = u + lattice.nx * v;
                    if n == c || done[n] {
                        continue;
                    }
                    let len = lens[usize::from(u != x && v != y) * 2 + usize::from(u == x)];
                    let nv = bc + len;
                    if nv < b[n] {
                        if b[n] == f64::INFINITY {
                            touched.push(n as u32);
                        }
                        b[n] = nv;
                        heap.push(Reverse(((nv * scale).floor() as i64, n as u32)));
                    }
                }
            }
        }
        self.shadow_b = b;
        self.shadow_done = done;
        self.shadow_touched = touched;
    }
}
