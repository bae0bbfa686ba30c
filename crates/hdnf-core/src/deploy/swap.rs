//! The two-for-one swaps of `mincover`'s local search, and the cut nodes they keep joined.

use super::mincover::{CoverProblem, remove_redundant};

/// The most stations a set may have for [`cut_nodes`]'s masks (one bit per station and one for
/// the root); `limits::MAX_BS` is far below it.
const MASK_NODES: usize = 127;

/// For a graph over `adj` (bit `v` of `adj[u]` set when `u` and `v` link) whose nodes
/// `root_link` links to a root (the depot; bit `u` set when `u` does): whether every node is
/// joined to the root, and the nodes whose removal cuts another node off (bit `u` set: the
/// articulation points of the graph with the root). Tarjan's low links, from the root, visiting
/// each node's neighbours in increasing order.
fn cut_nodes(adj: &[u128], root_link: u128) -> (bool, u128) {
    let n = adj.len();
    debug_assert!(n <= MASK_NODES);
    // Node n is the root. Each node's neighbours once, the root among them.
    let mut nb = [0u128; MASK_NODES + 1];
    for (u, row) in adj.iter().enumerate() {
        nb[u] = (row & !(1u128 << u)) | (((root_link >> u) & 1) << n);
    }
    nb[n] = root_link;
    // Discovery times start at 1 (0: not yet discovered); at most n + 1 of them.
    let mut disc = [0u8; MASK_NODES + 1];
    let mut low = [0u8; MASK_NODES + 1];
    // Per node on the depth-first path, its neighbours not yet tried.
    let mut rest = [0u128; MASK_NODES + 1];
    let mut path = [0u8; MASK_NODES + 1];
    let mut cut = 0u128;
    let mut time = 1u8;
    disc[n] = time;
    low[n] = time;
    rest[n] = nb[n];
    path[0] = n as u8;
    let mut depth = 1;
    while depth > 0 {
        let u = path[depth - 1] as usize;
        if rest[u] != 0 {
            let v = rest[u].trailing_zeros() as usize;
            rest[u] &= rest[u] - 1;
            if disc[v] == 0 {
                time += 1;
                disc[v] = time;
                low[v] = time;
                rest[v] = nb[v];
                path[depth] = v as u8;
                depth += 1;
            } else if depth < 2 || v != path[depth - 2] as usize {
                low[u] = low[u].min(disc[v]);
            }
        } else {
            depth -= 1;
            if depth > 0 {
                let parent = path[depth - 1] as usize;
                low[parent] = low[parent].min(low[u]);
                if parent != n && low[u] >= disc[parent] {
                    cut |= 1 << parent;
                }
            }
        }
    }
    let all = disc[..n].iter().all(|&d| d > 0);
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
    /// Per candidate, the positions in the set of the stations it links to (bit `j`).
    reach: Vec<u128>,
    adj: Vec<u128>,
    root_link: u128,
}

impl SetLinks {
    fn new(p: &CoverProblem, set: &[usize]) -> Self {
        let mut in_set = vec![false; p.cands.len()];
        let mut reach = vec![0u128; p.cands.len()];
        for (j, &k) in set.iter().enumerate() {
            in_set[k] = true;
            // Links are symmetric: `l` links to `k` when `k` links to `l`.
            for &l in &p.links[k] {
                reach[l as usize] |= 1 << j;
            }
        }
        let adj = set.iter().map(|&k| reach[k]).collect();
        let root_link = (0..set.len())
            .filter(|&i| p.depot_link[set[i]])
            .fold(0u128, |mask, i| mask | 1 << i);
        SetLinks {
            in_set,
            reach,
            adj,
            root_link,
        }
    }
}

/// The move that replaces the station at `pos` (`a`): the first candidate `c` near `a`, in
/// index order, with a station `b` (the first by position) that can go once `c` takes `a`'s
/// slot. `(b's position, c)`.
///
/// A station `b` can go with `c` when `c` covers every point of `b` that no station other than
/// `a` and `b` covers (`b`'s critical points, listed once per `a`), and the set stays joined
/// without `b`. The cover test is the cheap one, so the joining (a depth-first search) is
/// asked only for a `c` that some `b` passes it with: the same first move as asking both of
/// every pair.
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
    // What only `a` covers: `c` must cover it.
    let unique_a: Vec<u32> = p.covers[a]
        .iter()
        .copied()
        .filter(|&i| count[i as usize] == 1)
        .collect();
    // The candidates within two links of `a`, not in the set, in index order.
    let mut mark = vec![false; p.cands.len()];
    let mut near: Vec<usize> = Vec::new();
    if let Some(&first) = unique_a.first() {
        // Only those that cover `a`'s first unique point: `c` is within two links when it
        // is one of `a`'s partners or shares one with `a` (links are symmetric).
        for &j in &p.links[a] {
            mark[j as usize] = true;
        }
        near.extend(
            p.covered_by[first as usize]
                .iter()
                .map(|&c| c as usize)
                .filter(|&c| {
                    !links.in_set[c] && (mark[c] || p.links[c].iter().any(|&j| mark[j as usize]))
                }),
        );
    } else {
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
    }
    near.retain(|&c| {
        unique_a
            .iter()
            .all(|i| p.covers[c].binary_search(i).is_ok())
    });
    if near.is_empty() {
        return None;
    }
    let mut in_a = vec![false; n_pts];
    for &i in &p.covers[a] {
        in_a[i as usize] = true;
    }
    // Per station `b` (by position; none for `a`), the points that lose their last source
    // when `a` and `b` go: `count == 1 + in_a`.
    let mut crit_at = Vec::with_capacity(m + 1);
    let mut crit: Vec<u32> = Vec::new();
    crit_at.push(0);
    for (bpos, &b) in set.iter().enumerate() {
        if bpos != pos {
            crit.extend(
                p.covers[b]
                    .iter()
                    .copied()
                    .filter(|&i| count[i as usize] == 1 + in_a[i as usize] as u32),
            );
        }
        crit_at.push(crit.len());
    }
    let mut in_c = vec![false; n_pts];
    // `a`'s slot is taken by each `c` in turn.
    let mut adj = links.adj.clone();
    let mut root_link = links.root_link;
    let mut keeps = vec![false; m];
    let mut joins: Vec<((u128, bool), (bool, u128))> = Vec::new();
    for &c in &near {
        for &i in &p.covers[c] {
            in_c[i as usize] = true;
        }
        let mut any = false;
        for (bpos, k) in keeps.iter_mut().enumerate() {
            *k = bpos != pos
                && crit[crit_at[bpos]..crit_at[bpos + 1]]
                    .iter()
                    .all(|&i| in_c[i as usize]);
            any |= *k;
        }
        for &i in &p.covers[c] {
            in_c[i as usize] = false;
        }
        if !any {
            continue;
        }
        // The joining depends on `c` only through its links to the set and to the depot,
        // which neighbouring candidates often share.
        let row = links.reach[c] & !(1 << pos);
        let key = (row, p.depot_link[c]);
        let (all, cut) = match joins.iter().find(|(k, _)| *k == key) {
            Some(&(_, found)) => found,
            None => {
                for j in 0..m {
                    let l = (row >> j) & 1 == 1;
                    set_bit(&mut adj[pos], j, l);
                    set_bit(&mut adj[j], pos, l);
                }
                set_bit(&mut root_link, pos, key.1);
                let found = cut_nodes(&adj, root_link);
                joins.push((key, found));
                found
            }
        };
        if !all {
            continue;
        }
        if let Some(bpos) = (0..m).find(|&bpos| keeps[bpos] && (cut >> bpos) & 1 == 0) {
            return Some((bpos, c));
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

    fn linked(p: &CoverProblem, u: usize, v: usize) -> bool {
        p.links[u].binary_search(&(v as u32)).is_ok()
    }

    /// The move as the search was first written: for every `c` in order, the joining first,
    /// then every `b` by position against all of its points.
    fn move_at_reference(
        p: &CoverProblem,
        set: &[usize],
        count: &[u32],
        links: &SetLinks,
        pos: usize,
    ) -> Option<(usize, usize)> {
        let a = set[pos];
        let m = set.len();
        let mut adj = links.adj.clone();
        let mut root_link = links.root_link;
        let only_a: Vec<u32> = p.covers[a]
            .iter()
            .copied()
            .filter(|&i| count[i as usize] == 1)
            .collect();
        let mut near: Vec<usize> = p.links[a]
            .iter()
            .flat_map(|&j| std::iter::once(j).chain(p.links[j as usize].iter().copied()))
            .map(|c| c as usize)
            .filter(|&c| !links.in_set[c])
            .filter(|&c| only_a.iter().all(|i| p.covers[c].contains(i)))
            .collect();
        near.sort_unstable();
        near.dedup();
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
            for (bpos, &b) in set.iter().enumerate() {
                if bpos == pos || (cut >> bpos) & 1 == 1 {
                    continue;
                }
                let keeps = p.covers[b].iter().all(|&i| {
                    let i = i as usize;
                    count[i] - u32::from(p.covers[a].contains(&(i as u32))) - 1
                        + u32::from(p.covers[c].contains(&(i as u32)))
                        > 0
                });
                if keeps {
                    return Some((bpos, c));
                }
            }
        }
        None
    }

    /// On the example's covering problem, the cover test before the joining finds the same
    /// first move as the search that asks both of every pair: at every station of the greedy's
    /// set, of the set after each swap, and of sets with stations added from its neighbours.
    #[test]
    fn the_move_is_the_first_the_plain_search_finds() {
        use crate::channel::Channel;
        use crate::deploy::greedy::candidates;
        use crate::deploy::mincover::{MinCover, flown_demand, solve_cover};
        use crate::plan::{PlanOptions, example_scenario, stage_one_routes};
        let s = example_scenario();
        let ch = Channel::new(&s);
        let routes = stage_one_routes(&s, &PlanOptions::default()).unwrap();
        let mc = MinCover {
            swap_rounds: 0,
            ..MinCover::default()
        };
        let demand = flown_demand(&s, &routes);
        let n = demand.points.len();
        let p = CoverProblem::new(
            &s,
            &ch,
            candidates(&s, mc.side, mc.altitudes),
            demand.points,
            &vec![mc.margin_db; n],
        );
        let mut set = solve_cover(&mc, &p, s.ecsn.max_bs, &[], None, None, &mut |_| true).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let (mut moves, mut asked) = (0, 0);
        for round in 0..12 {
            let mut trial = set.clone();
            if round % 3 == 2 {
                // Two stations more, each a neighbour of one in the set: other redundancies.
                for _ in 0..2 {
                    let k = trial[rng.random_range(0..trial.len())];
                    let near = &p.links[k];
                    let c = near[rng.random_range(0..near.len())] as usize;
                    if !trial.contains(&c) {
                        trial.push(c);
                    }
                }
            }
            let count = p.counts(&trial);
            let links = SetLinks::new(&p, &trial);
            for pos in 0..trial.len() {
                let got = move_at(&p, &trial, &count, &links, pos);
                assert_eq!(
                    got,
                    move_at_reference(&p, &trial, &count, &links, pos),
                    "round {round}, station {pos}"
                );
                asked += 1;
                moves += usize::from(got.is_some());
            }
            if round % 3 == 0 {
                let mut count = p.counts(&set);
                swap_two_for_one(&p, &mut set, &mut count);
            }
        }
        assert!(asked > 100 && moves > 0, "{moves} moves of {asked}");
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
                for b in 0..n {
                    assert_eq!(
                        (cut >> b) & 1 == 0,
                        joined_without(&adj, &root, Some(b)),
                        "case {case}, node {b}: {adj:?} {root:?}"
                    );
                }
            }
        }
    }
}
