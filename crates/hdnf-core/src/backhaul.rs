//! The backhaul graph (SPEC §4, paper eqs. 9–13): node 0 is the depot, then the stations.
//!
//! ```
//! // λ2 of the path graph on 3 nodes is 1.
//! let adj = vec![vec![false, true, false], vec![true, false, true], vec![false, true, false]];
//! assert!((hdnf_core::backhaul::lambda2(&adj) - 1.0).abs() < 1e-12);
//! ```

use crate::channel::{Channel, db_to_lin};
use crate::scenario::{Interference, Scenario};
use nalgebra::DMatrix;

/// The backhaul graph of a deployment.
#[derive(Debug, Clone, PartialEq)]
pub struct Backhaul {
    /// Symmetric adjacency over `[depot, bs...]`.
    pub adjacency: Vec<Vec<bool>>,
    /// Algebraic connectivity λ2 of the Laplacian.
    pub lambda2: f64,
    /// `min(1, max(λ2, 0) / λ_req)`.
    pub c_conn: f64,
    /// For each node, whether a backhaul path joins it to the depot (node 0).
    pub reaches_depot: Vec<bool>,
}

/// The nodes of the graph: the depot first, then the stations.
pub fn nodes(s: &Scenario, bs: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let mut v = Vec::with_capacity(bs.len() + 1);
    v.push(s.depot_m);
    v.extend_from_slice(bs);
    v
}

/// Received power between every pair of nodes, W (symmetric; zero diagonal).
pub fn pair_powers(ch: &Channel, nodes: &[[f64; 3]]) -> Vec<Vec<f64>> {
    let n = nodes.len();
    let mut p = vec![vec![0.0f64; n]; n];
    for j in 0..n {
        for k in (j + 1)..n {
            let w = ch.rx_power_w(nodes[j], nodes[k]);
            p[j][k] = w;
            p[k][j] = w;
        }
    }
    p
}

/// Adjacency of eq. 10 for `nodes` (node 0 is the depot) with threshold `gamma_bh_db`.
pub fn adjacency(ch: &Channel, nodes: &[[f64; 3]], gamma_bh_db: f64) -> Vec<Vec<bool>> {
    let idx: Vec<usize> = (0..nodes.len()).collect();
    adjacency_from_powers(ch, &pair_powers(ch, nodes), &idx, gamma_bh_db)
}

/// Adjacency among the nodes `subset` (indices into the pairwise power matrix `p`).
pub fn adjacency_from_powers(
    ch: &Channel,
    p: &[Vec<f64>],
    subset: &[usize],
    gamma_bh_db: f64,
) -> Vec<Vec<bool>> {
    let n = subset.len();
    let gamma = db_to_lin(gamma_bh_db);
    // Under co-channel interference, I_k is the power at k from every node other than j and k,
    // summed directly (no subtraction, so no cancellation).
    let sinr = |j: usize, k: usize| -> f64 {
        let (gj, gk) = (subset[j], subset[k]);
        match ch.interference {
            Interference::Orthogonal => p[gj][gk] / ch.noise_w,
            Interference::CoChannel => {
                let interf: f64 = subset
                    .iter()
                    .filter(|&&m| m != gj && m != gk)
                    .map(|&m| p[m][gk])
                    .sum();
                p[gj][gk] / (ch.noise_w + interf)
            }
        }
    };
    let mut a = vec![vec![false; n]; n];
    for (j, k) in (0..n).flat_map(|j| ((j + 1)..n).map(move |k| (j, k))) {
        let ok = sinr(j, k).min(sinr(k, j)) >= gamma;
        a[j][k] = ok;
        a[k][j] = ok;
    }
    a
}

/// The second-smallest eigenvalue of the Laplacian `L = D − A`, by nalgebra's symmetric
/// eigen-solver. A graph of fewer than two nodes has λ2 = 0.
pub fn lambda2(adj: &[Vec<bool>]) -> f64 {
    let n = adj.len();
    if n < 2 {
        return 0.0;
    }
    let l = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            adj[i].iter().filter(|&&x| x).count() as f64
        } else if adj[i][j] {
            -1.0
        } else {
            0.0
        }
    });
    let mut ev: Vec<f64> = l.symmetric_eigen().eigenvalues.iter().copied().collect();
    ev.sort_by(f64::total_cmp);
    ev[1]
}

/// Which nodes a path joins to node 0 (breadth-first search).
pub fn reaches_node0(adj: &[Vec<bool>]) -> Vec<bool> {
    let n = adj.len();
    let mut seen = vec![false; n];
    if n == 0 {
        return seen;
    }
    seen[0] = true;
    let mut stack = vec![0usize];
    while let Some(j) = stack.pop() {
        for k in 0..n {
            if adj[j][k] && !seen[k] {
                seen[k] = true;
                stack.push(k);
            }
        }
    }
    seen
}

/// The whole backhaul analysis of a deployment.
pub fn analyse(s: &Scenario, ch: &Channel, bs: &[[f64; 3]]) -> Backhaul {
    from_adjacency(s, adjacency(ch, &nodes(s, bs), s.radio.backhaul_sinr_db))
}

/// `C_conn = min(1, max(λ2, 0)/λ_req)` (SPEC §4).
///
/// ```
/// assert_eq!(hdnf_core::backhaul::c_conn(0.25, 0.5), 0.5);
/// assert_eq!(hdnf_core::backhaul::c_conn(2.0, 0.5), 1.0);
/// assert_eq!(hdnf_core::backhaul::c_conn(-1e-12, 0.5), 0.0);
/// ```
pub fn c_conn(lambda2: f64, lambda_req: f64) -> f64 {
    (lambda2.max(0.0) / lambda_req).min(1.0)
}

/// λ2, C_conn and reachability of an adjacency matrix.
pub fn from_adjacency(s: &Scenario, adjacency: Vec<Vec<bool>>) -> Backhaul {
    let l2 = lambda2(&adjacency);
    Backhaul {
        c_conn: c_conn(l2, s.weights.lambda_req),
        lambda2: l2,
        reaches_depot: reaches_node0(&adjacency),
        adjacency,
    }
}

/// The C2 sources a delivery UAV can use: the depot, plus every station (or, with
/// `radio.c2_end_to_end`, every station that the backhaul joins to the depot).
pub fn c2_sources(s: &Scenario, ch: &Channel, bs: &[[f64; 3]]) -> Vec<[f64; 3]> {
    if !s.radio.c2_end_to_end {
        return nodes(s, bs);
    }
    c2_sources_of(s, bs, &analyse(s, ch, bs))
}

/// [`c2_sources`] of `bs` from its backhaul analysis `bh` (of the same stations).
pub fn c2_sources_of(s: &Scenario, bs: &[[f64; 3]], bh: &Backhaul) -> Vec<[f64; 3]> {
    let all = nodes(s, bs);
    if !s.radio.c2_end_to_end {
        return all;
    }
    all.into_iter()
        .zip(&bh.reaches_depot)
        .filter(|(_, r)| **r)
        .map(|(q, _)| q)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn graph(n: usize, edges: impl Iterator<Item = (usize, usize)>) -> Vec<Vec<bool>> {
        let mut a = vec![vec![false; n]; n];
        for (i, j) in edges {
            a[i][j] = true;
            a[j][i] = true;
        }
        a
    }

    /// λ2 of the classic families against their closed forms.
    #[test]
    fn lambda2_closed_forms() {
        for n in 2..=30usize {
            let nf = n as f64;
            let path = graph(n, (0..n - 1).map(|i| (i, i + 1)));
            let star = graph(n, (1..n).map(|i| (0, i)));
            let complete = graph(n, (0..n).flat_map(|i| ((i + 1)..n).map(move |j| (i, j))));
            let cases = [
                ("path", path, 2.0 * (1.0 - (PI / nf).cos())),
                ("star", star, if n == 2 { 2.0 } else { 1.0 }),
                ("complete", complete, nf),
            ];
            for (name, adj, expect) in cases {
                let got = lambda2(&adj);
                assert!(
                    (got - expect).abs() < 1e-9,
                    "{name} graph, n = {n}: λ2 = {got}, closed form {expect}"
                );
            }
            if n >= 3 {
                let cycle = graph(n, (0..n).map(|i| (i, (i + 1) % n)));
                let expect = 2.0 * (1.0 - (2.0 * PI / nf).cos());
                let got = lambda2(&cycle);
                assert!(
                    (got - expect).abs() < 1e-9,
                    "cycle graph, n = {n}: λ2 = {got}, closed form {expect}"
                );
            }
        }
        // Disconnected: λ2 = 0.
        assert!(lambda2(&graph(4, [(0, 1), (2, 3)].into_iter())).abs() < 1e-12);
        assert_eq!(lambda2(&graph(1, std::iter::empty())), 0.0);
    }

    #[test]
    fn reachability() {
        let a = graph(5, [(0, 1), (1, 2), (3, 4)].into_iter());
        assert_eq!(reaches_node0(&a), vec![true, true, true, false, false]);
    }
}
