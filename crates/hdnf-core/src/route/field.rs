//! The memoised SINR of the nodes, and the class the A* gives each.

use super::*;

impl RoutePlanner {
    /// Whether `S ≥ Γ_ctrl` at node `n` (memoised).
    pub(super) fn open(&mut self, n: usize) -> bool {
        let mut v = self.sinr.memo_db[n];
        if v.is_nan() {
            // As the search's `Field::class` fills it.
            v = self.near_sinr_db(n);
            self.sinr.memo_db[n] = v;
        }
        v as f64 >= self.sinr.gamma_db
    }

    /// How many of the nodes of column `c` at layers `lo..hi` are below `Γ_ctrl`.
    pub(super) fn blocked_in(&mut self, c: usize, lo: usize, hi: usize) -> u32 {
        let columns = self.lattice.nx * self.lattice.ny;
        (lo..hi.min(self.lattice.nz))
            .filter(|&z| !self.open(c + columns * z))
            .count() as u32
    }

    /// Per column, the sources within the cover radius of its centre, in source order: each
    /// source visits the columns of its bounding square (a cell wider on each side, so that no
    /// column within the radius is missed) and is listed at those within it.
    pub(super) fn near_lists(&self) -> Vec<Vec<u16>> {
        let l = &self.lattice;
        let r = self.sinr.cover_r_m;
        let mut near = vec![Vec::new(); l.nx * l.ny];
        let span = |q: f64, cell: f64, n: usize| {
            let lo = ((q - r) / cell - 1.0).floor().max(0.0) as usize;
            let hi = (((q + r) / cell + 1.0).ceil().max(0.0) as usize).min(n);
            lo.min(n)..hi
        };
        for (i, q) in self.sinr.sources.iter().enumerate() {
            for iy in span(q[1], l.cell_m[1], l.ny) {
                for ix in span(q[0], l.cell_m[0], l.nx) {
                    let c = ix + l.nx * iy;
                    let x = node_pos(l, c);
                    if (q[0] - x[0]).powi(2) + (q[1] - x[1]).powi(2) <= r * r {
                        near[c].push(i as u16);
                    }
                }
            }
        }
        near
    }

    /// `S` at node `n` from the sources near its column (orthogonal mode), dB, as memoised.
    pub(super) fn near_sinr_db(&mut self, n: usize) -> f32 {
        self.sinr.evaluations += 1;
        let near = self
            .sinr
            .near
            .as_deref()
            .map(|near| near[n % (self.lattice.nx * self.lattice.ny)].as_slice());
        memo_value(near_sinr(
            &self.sinr.channel,
            &self.sinr.sources,
            near,
            node_pos(&self.lattice, n),
        ))
    }

    /// `S` at a node, dB, memoised.
    pub fn node_sinr_db(&mut self, n: usize) -> f64 {
        let m = self.sinr.memo_db[n];
        if !m.is_nan() {
            return m as f64;
        }
        self.sinr.evaluations += 1;
        self.sinr.memo_db[n] = memo_value(
            self.sinr
                .channel
                .best_sinr(&self.sinr.sources, node_pos(&self.lattice, n)),
        );
        self.sinr.memo_db[n] as f64
    }

    /// The memoised nodes with `S ≥ Γ_ctrl`, one bit each.
    pub fn open_nodes(&self) -> NodeSet {
        let mut set = vec![0u64; self.sinr.memo_db.len().div_ceil(64)];
        for (n, &v) in self.sinr.memo_db.iter().enumerate() {
            if v as f64 >= self.sinr.gamma_db {
                set[n / 64] |= 1 << (n % 64);
            }
        }
        set
    }

    /// Computes `S_max` again from the current sources; true when it changed.
    pub fn refresh_s_max(&mut self) -> bool {
        let before = self.sinr.s_max_db;
        self.sinr.s_max_db = self.compute_s_max_db();
        self.sinr.s_max_db.to_bits() != before.to_bits()
    }

    pub(super) fn compute_s_max_db(&mut self) -> f64 {
        let l = self.lattice;
        let mut best = f64::NEG_INFINITY;
        for q in self.sinr.sources.clone() {
            let (ix, iy, iz) = self.nearest(q);
            for dz in -1i64..=1 {
                for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let (x, y, z) = (ix as i64 + dx, iy as i64 + dy, iz as i64 + dz);
                        if x < 0
                            || y < 0
                            || z < 0
                            || x >= l.nx as i64
                            || y >= l.ny as i64
                            || z >= l.nz as i64
                        {
                            continue;
                        }
                        if let Some(n) = l.index(x as usize, y as usize, z as usize) {
                            best = best.max(self.node_sinr_db(n));
                        }
                    }
                }
            }
        }
        best
    }

    /// Whether a no-fly zone closes node `n` ([`super::closed_nodes`]).
    pub fn is_closed(&self, n: usize) -> bool {
        self.closed
            .as_deref()
            .is_some_and(|c| c.get(n / 64).is_some_and(|w| w >> (n % 64) & 1 == 1))
    }

    /// The class A* gives node `n`: outage below `Γ_ctrl + margin_db`, else `λ_out·Ψ(S)`.
    pub fn node_class(&mut self, n: usize, margin_db: f64) -> NodeClass {
        self.split(margin_db).1.class(n)
    }

    pub(super) fn split(&mut self, margin_db: f64) -> (&mut Searcher, Field<'_>) {
        (
            &mut self.searcher,
            Field {
                lattice: self.lattice,
                closed: self.closed.as_deref().map(Vec::as_slice),
                memo: &mut self.sinr.memo_db,
                channel: &self.sinr.channel,
                sources: &self.sinr.sources,
                near: self.sinr.near.as_deref().map(Vec::as_slice),
                touched: self.tracking.touched.as_deref_mut(),
                evaluations: &mut self.sinr.evaluations,
                gamma_db: self.sinr.gamma_db,
                margin_db,
                s_max_db: self.sinr.s_max_db,
                lambda_out: self.sinr.lambda_out,
            },
        )
    }
}

/// The memoised SINR field the search reads, borrowed from a [`RoutePlanner`].
pub(super) struct Field<'a> {
    lattice: Lattice,
    closed: Option<&'a [u64]>,
    memo: &'a mut [f32],
    channel: &'a Channel,
    sources: &'a [[f64; 3]],
    near: Option<&'a [Vec<u16>]>,
    touched: Option<&'a mut [u64]>,
    evaluations: &'a mut usize,
    gamma_db: f64,
    margin_db: f64,
    s_max_db: f64,
    lambda_out: f64,
}

impl Field<'_> {
    pub(super) fn class(&mut self, n: usize) -> NodeClass {
        if let Some(closed) = self.closed
            && closed[n / 64] >> (n % 64) & 1 == 1
        {
            return NodeClass::Closed;
        }
        if let Some(t) = self.touched.as_deref_mut() {
            t[n / 64] |= 1 << (n % 64);
        }
        let mut v = self.memo[n];
        if v.is_nan() {
            let near = self
                .near
                .map(|near| near[n % (self.lattice.nx * self.lattice.ny)].as_slice());
            *self.evaluations += 1;
            v = memo_value(near_sinr(
                self.channel,
                self.sources,
                near,
                node_pos(&self.lattice, n),
            ));
            self.memo[n] = v;
        }
        if (v as f64) < self.gamma_db + self.margin_db {
            return NodeClass::Blocked;
        }
        match psi(v as f64, self.s_max_db, self.gamma_db) {
            None => NodeClass::Blocked,
            Some(p) => NodeClass::Open {
                penalty: self.lambda_out * p,
            },
        }
    }
}

/// `S` (linear) at `x`: over the sources of a column's near list (orthogonal mode), or over
/// every source (`None`: co-channel).
pub(super) fn near_sinr(
    channel: &Channel,
    sources: &[[f64; 3]],
    near: Option<&[u16]>,
    x: [f64; 3],
) -> f64 {
    match near {
        Some(list) => {
            channel.best_rx_power_w(list.iter().map(|&i| sources[i as usize]), x) / channel.noise_w
        }
        None => channel.best_sinr(sources, x),
    }
}

/// A SINR as the memo stores it: dB in `f32`, with `-inf` (no source at all) as a very low value.
pub(super) fn memo_value(sinr_lin: f64) -> f32 {
    let db = lin_to_db(sinr_lin);
    if db.is_finite() { db as f32 } else { -1e30 }
}
