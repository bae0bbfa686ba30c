//! The two-for-one swaps of `mincover`'s local search, and the cut nodes they keep joined.

use super::mincover::{CoverProblem, remove_redundant};

/// The most stations a set may have for [`cut_nodes`]'s masks (one bit per station and one for
/// the root); `limits::MAX_BS` is far below it.
const MASK_NODES: usize = 127;

/// For a graph over `adj` (bit `v` of `adj[u]` set when `u` and `v` link) whose nodes
/// `root_link` links to a root (the depot; bit `u` set when `u` does): whether every node is
/// joined to the root, and per node whether removing it cuts another node off (an articulation
/// point of the graph with the root). Tarjan's low links, from the root, visiting each node's
/// neighbours in increasing order.
fn cut_nodes(adj: &[u128], root_link: u128) -> (bool, Vec<bool>) {
    let n = adj.len();
    debug_assert!(n <= MASK_NODES);
    // Node n is the root.
    let neighbours = |u: usize| -> u128 {
        if u == n {
            root_link
        } else {
            (adj[u] & !(1u128 << u)) | (((root_link >> u) & 1) << n)
        }
    };
    let mut disc = vec![0usize; n + 1];
    let mut low = vec![0usize; n + 1];
    let mut cut = vec![false; n + 1];
    let mut time = 1;
    // Iterative depth-first search: (node, parent, next neighbour to try).
    let mut stack: Vec<(usize, usize, usize)> = vec![(n, usize::MAX, 0)];
    disc[n] = time;
    low[n] = time;
    let mut root_children = 0;
    while let Some(&mut (u, parent, ref mut next)) = stack.last_mut() {
        let rest = if *next <= n {
            neighbours(u) & (!0u128 << *next)
        } else {
            0
        };
        if rest != 0 {
            let v = rest.trailing_zeros() as usize;
            *next = v + 1;
            if disc[v] == 0 {
                time += 1;
                disc[v] = time;
                low[v] = time;
                if u == n {
                    root_children += 1;
                }
                stack.push((v, u, 0));
            } else if v != parent {
                low[u] = low[u].min(disc[v]);
            }
        } else {
            stack.pop();
            if parent != usize::MAX {
                low[parent] = low[parent].min(low[u]);
                if parent != n && low[u] >= disc[parent] {
                    cut[parent] = true;
                }
            }
        }
    }
    let _ = root_children;
    let all = disc[..n].iter().all(|&d| d > 0);
    cut.truncate(n);
    (all, cut)
}

/// Sets or clears bit `i` of `mask`.
fn set_bit(mask: &mut u128, i: usize, on: bool) {
    if on {
        *mask |= 1 << i;
    } else {
        *mask &= !(1 << i);
    }
}

/// One round of two-for-one moves: for each station `a`, a candidate `c` within two links of it
/// that takes over what `a` alone covers and lets another station `b` go. Returns true when a
/// station went.
///
/// The stations are tried in order, and a move is made at the first that has one; the search
/// for it runs on every worker ([`crate::par::find_map_first`]), which finds the move that the
/// loop over the stations, one after another, would find first.
pub(super) fn swap_two_for_one(p: &CoverProblem, set: &mut Vec<usize>, count: &mut [u32]) -> bool {
    if set.len() > MASK_NODES {
        return false;
    }
    let mut any = false;
    let mut pos = 0;
    while pos < set.len() {
        let (set_now, count_now) = (&*set, &*count);
        let links = SetLinks::new(p, set_now);
        let found = crate::par::find_map_first(pos..set_now.len(), |at| {
            move_at(p, set_now, count_now, &links, at).map(|(bpos, c)| (at, bpos, c))
        });
        let Some((at, bpos, c)) = found else {
            break;
        };
        let (a, b) = (set[at], set[bpos]);
        for &i in &p.covers[a] {
            count[i as usize] -= 1;
        }
        for &i in &p.covers[b] {
            count[i as usize] -= 1;
        }
        for &i in &p.covers[c] {
            count[i as usize] += 1;
        }
        set[at] = c;
        set.remove(bpos);
        any = true;
        remove_redundant(p, set, count);
        pos = at;
    }
    any
}

/// A set's own links, as [`cut_nodes`] reads them.
struct SetLinks {
    in_set: Vec<bool>,
    adj: Vec<u128>,
    root_link: u128,
}

impl SetLinks {
    fn new(p: &CoverProblem, set: &[usize]) -> Self {
        let m = set.len();
        let mut in_set = vec![false; p.cands.len()];
        for &k in set {
            in_set[k] = true;
        }
        let adj = (0..m)
            .map(|i| {
                (0..m)
                    .filter(|&j| i != j && linked(p, set[i], set[j]))
                    .fold(0u128, |mask, j| mask | 1 << j)
            })
            .collect();
        let root_link = (0..m)
            .filter(|&i| p.depot_link[set[i]])
            .fold(0u128, |mask, i| mask | 1 << i);
        SetLinks {
            in_set,
            adj,
            root_link,
        }
    }
}

fn linked(p: &CoverProblem, u: usize, v: usize) -> bool {
    p.links[u].binary_search(&(v as u32)).is_ok()
}

/// The move that replaces the station at `pos` (`a`): the first candidate `c` near `a`, in
/// index order, with a station `b` (the first by position) that can go once `c` takes `a`'s
/// slot. `(b's position, c)`.
fn move_at(
    p: &CoverProblem,
    set: &[usize],
    count: &[u32],
    links: &SetLinks,
    pos: usize,
) -> Option<(usize, usize)> {
    let a = set[pos];
    let m = set.len();
    let n_pts = p.points.len();
    // `a`'s slot is taken by each `c` in turn.
    let mut adj = links.adj.clone();
    let mut root_link = links.root_link;
    // What only `a` covers: `c` must cover it.
    let unique_a: Vec<u32> = p.covers[a]
        .iter()
        .copied()
        .filter(|&i| count[i as usize] == 1)
        .collect();
    let mut near: Vec<usize> = Vec::new();
    let mut mark = vec![false; p.cands.len()];
    for &j in &p.links[a] {
        for &c in std::iter::once(&j).chain(p.links[j as usize].iter()) {
            let c = c as usize;
            if !mark[c] && !links.in_set[c] {
                mark[c] = true;
                near.push(c);
            }
        }
    }
    near.sort_unstable();
    near.retain(|&c| {
        unique_a
            .iter()
            .all(|i| p.covers[c].binary_search(i).is_ok())
    });
    if near.is_empty() {
        return None;
    }
    let mut in_a = vec![false; n_pts];
    let mut in_c = vec![false; n_pts];
    for &i in &p.covers[a] {
        in_a[i as usize] = true;
    }
    for &c in &near {
        for j in 0..m {
            let l = j != pos && linked(p, c, set[j]);
            set_bit(&mut adj[pos], j, l);
            set_bit(&mut adj[j], pos, l);
        }
        set_bit(&mut root_link, pos, p.depot_link[c]);
        let (all, cut) = cut_nodes(&adj, root_link);
        if !all {
            continue;
        }
        for &i in &p.covers[c] {
            in_c[i as usize] = true;
        }
        for (bpos, &b) in set.iter().enumerate() {
            if bpos == pos || cut[bpos] {
                continue;
            }
            // Every point of `b` keeps a source without `a` and `b`, with `c`.
            let keeps = p.covers[b].iter().all(|&i| {
                let i = i as usize;
                count[i] - in_a[i] as u32 - 1 + in_c[i] as u32 > 0
            });
            if keeps {
                return Some((bpos, c));
            }
        }
        for &i in &p.covers[c] {
            in_c[i as usize] = false;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// Whether every node reaches the root, by a plain search without one node.
    fn joined_without(adj: &[Vec<bool>], root: &[bool], gone: Option<usize>) -> bool {
        let n = adj.len();
        let mut seen = vec![false; n];
        let mut stack: Vec<usize> = (0..n).filter(|&i| root[i] && Some(i) != gone).collect();
        for &i in &stack {
            seen[i] = true;
        }
        while let Some(i) = stack.pop() {
            for j in 0..n {
                if adj[i][j] && !seen[j] && Some(j) != gone {
                    seen[j] = true;
                    stack.push(j);
                }
            }
        }
        (0..n).all(|i| seen[i] || Some(i) == gone)
    }

    #[test]
    fn cut_nodes_agree_with_a_search_without_each_node() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for case in 0..400 {
            let n = rng.random_range(1..9);
            let density: f64 = rng.random_range(0.1..0.7);
            let mut adj = vec![vec![false; n]; n];
            let pairs: Vec<(usize, usize)> = (0..n)
                .flat_map(|i| ((i + 1)..n).map(move |j| (i, j)))
                .collect();
            for (i, j) in pairs {
                let e = rng.random_bool(density);
                adj[i][j] = e;
                adj[j][i] = e;
            }
            let root: Vec<bool> = (0..n).map(|_| rng.random_bool(0.3)).collect();
            let masks: Vec<u128> = adj
                .iter()
                .map(|row| (0..n).filter(|&j| row[j]).fold(0u128, |m, j| m | 1 << j))
                .collect();
            let root_mask = (0..n).filter(|&i| root[i]).fold(0u128, |m, i| m | 1 << i);
            let (all, cut) = cut_nodes(&masks, root_mask);
            assert_eq!(all, joined_without(&adj, &root, None), "case {case}");
            if all {
                for (b, &is_cut) in cut.iter().enumerate() {
                    assert_eq!(
                        !is_cut,
                        joined_without(&adj, &root, Some(b)),
                        "case {case}, node {b}: {adj:?} {root:?}"
                    );
                }
            }
        }
    }
}
