//! The lattice nodes that no-fly zones close (SPEC §2), and the tasks that stay reachable.

use super::*;
use crate::airspace::Airspace;

/// The nodes of the scenario's lattice that the A* never enters, one bit each (`None` when the
/// scenario has no no-fly zone): every node within half the longest lattice move of a zone
/// (3D distance to the prism). Any point of a move lies within half the move's length of one
/// of its two ends, so no move between two open nodes touches a zone.
///
/// ```
/// use hdnf_core::route::{closed_nodes, lattice};
/// let mut s = hdnf_core::plan::example_scenario();
/// assert!(closed_nodes(&s).is_none());
/// s.no_fly = serde_json::from_str(r#"[{"id": "fire", "polygon_m": [[1000, 1000], [1500, 1000], [1500, 1500]]}]"#).unwrap();
/// let closed = closed_nodes(&s).unwrap();
/// let l = lattice(&s);
/// let n = l.index(45, 40, 5).unwrap(); // (1365 m, 1215 m, 50 m): inside the triangle
/// assert!(closed[n / 64] >> (n % 64) & 1 == 1);
/// ```
pub fn closed_nodes(s: &Scenario) -> Option<NodeSet> {
    if s.no_fly.is_empty() {
        return None;
    }
    let air = Airspace::of(s);
    if air.zones().is_empty() {
        return None;
    }
    let l = lattice(s);
    let half = 0.5 * (l.cell_m[0].powi(2) + l.cell_m[1].powi(2) + l.cell_m[2].powi(2)).sqrt();
    // A little more than half, so that rounding never opens a node at exactly that distance.
    let reach = half * (1.0 + 1e-9) + 1e-9;
    let columns = l.nx * l.ny;
    let mut set = vec![0u64; l.len().div_ceil(64)];
    for c in 0..columns {
        let p = node_pos(&l, c);
        let d_xy = air.zone_distances_xy([p[0], p[1]], reach);
        if d_xy.iter().all(|&d| d > reach) {
            continue;
        }
        for iz in 0..l.nz {
            let z = iz as f64 * l.cell_m[2];
            let near = air.zones().iter().zip(&d_xy).any(|(zone, &d)| {
                let d_z = (zone.floor_m - z).max(z - zone.ceiling_m).max(0.0);
                d.hypot(d_z) <= reach
            });
            if near {
                let n = c + columns * iz;
                set[n / 64] |= 1 << (n % 64);
            }
        }
    }
    Some(set)
}

/// Per task of `s`, whether a path of open nodes joins the depot's ground node to the task's
/// (`None` when the scenario has no no-fly zone: then every task is reachable).
pub fn reachable_tasks(s: &Scenario) -> Option<Vec<bool>> {
    let closed = closed_nodes(s)?;
    let l = lattice(s);
    let hood = Neighbourhood::new(&l).ok()?;
    let is_closed = |n: usize| closed[n / 64] >> (n % 64) & 1 == 1;
    let ground = |xy: [f64; 2]| {
        let ix = ((xy[0] / l.cell_m[0]).floor().max(0.0) as usize).min(l.nx - 1);
        let iy = ((xy[1] / l.cell_m[1]).floor().max(0.0) as usize).min(l.ny - 1);
        ix + l.nx * iy
    };
    let mut seen = vec![0u64; l.len().div_ceil(64)];
    let depot = ground([s.depot_m[0], s.depot_m[1]]);
    let mut queue = Vec::new();
    if !is_closed(depot) {
        seen[depot / 64] |= 1 << (depot % 64);
        queue.push(depot);
    }
    while let Some(u) = queue.pop() {
        hood.for_each(u, |v, _| {
            if !is_closed(v) && seen[v / 64] >> (v % 64) & 1 == 0 {
                seen[v / 64] |= 1 << (v % 64);
                queue.push(v);
            }
        });
    }
    Some(
        s.tasks
            .iter()
            .map(|t| {
                let n = ground(t.pos_m);
                seen[n / 64] >> (n % 64) & 1 == 1
            })
            .collect(),
    )
}

/// The shortest path on the scenario's lattice from the ground node under `from` to `to` (m)
/// through open nodes only, C2 aside: how a station UAV reaches its hover point round the
/// no-fly zones. Straight runs of one move are merged into one segment (each of its moves is
/// clear, so the segment is), and the path ends at `to` itself, joined from the open node
/// nearest it whose straight segment to `to` stays out of every zone (checked every metre).
/// `None` when the scenario has no zone (the straight flight is clear) or no such path exists.
pub fn clear_path(s: &Scenario, from: [f64; 2], to: [f64; 3]) -> Option<Vec<[f64; 3]>> {
    let closed = closed_nodes(s)?;
    let l = lattice(s);
    let air = Airspace::of(s);
    let is_closed = |n: usize| closed[n / 64] >> (n % 64) & 1 == 1;
    let cell = |q: [f64; 3]| {
        let ix = ((q[0] / l.cell_m[0]).floor().max(0.0) as usize).min(l.nx - 1);
        let iy = ((q[1] / l.cell_m[1]).floor().max(0.0) as usize).min(l.ny - 1);
        let iz = ((q[2] / l.cell_m[2]).round().max(0.0) as usize).min(l.nz - 1);
        (ix, iy, iz)
    };
    let (sx, sy, _) = cell([from[0], from[1], 0.0]);
    let start = l.index(sx, sy, 0)?;
    // The end node: the nearest open node of the 3×3×3 around `to` whose segment is clear.
    let (tx, ty, tz) = cell(to);
    let mut ends: Vec<(f64, usize)> = Vec::new();
    for dz in -1i64..=1 {
        for dy in -1i64..=1 {
            for dx in -1i64..=1 {
                let (x, y, z) = (tx as i64 + dx, ty as i64 + dy, tz as i64 + dz);
                if x < 0 || y < 0 || z < 0 {
                    continue;
                }
                if let Some(n) = l.index(x as usize, y as usize, z as usize)
                    && !is_closed(n)
                {
                    let p = node_pos(&l, n);
                    let d =
                        (p[0] - to[0]).powi(2) + (p[1] - to[1]).powi(2) + (p[2] - to[2]).powi(2);
                    ends.push((d, n));
                }
            }
        }
    }
    ends.sort_by(|a, b| a.0.total_cmp(&b.0));
    let clear = |a: [f64; 3], b: [f64; 3]| air.segment_entry(a, b).is_none();
    let goal = ends
        .into_iter()
        .map(|(_, n)| n)
        .find(|&n| clear(node_pos(&l, n), to))?;
    let class = |n: usize| {
        if is_closed(n) {
            hdnf_astar::NodeClass::Closed
        } else {
            hdnf_astar::NodeClass::Open { penalty: 0.0 }
        }
    };
    let path = hdnf_astar::astar(&l, start, goal, 1.0, class).ok()?;
    let pts: Vec<[f64; 3]> = path.nodes.iter().map(|&n| node_pos(&l, n)).collect();
    let mut out: Vec<[f64; 3]> = Vec::with_capacity(pts.len() + 1);
    for (i, &p) in pts.iter().enumerate() {
        // Keep a node where the move changes (and the two ends).
        let keep = i == 0 || i + 1 == pts.len() || {
            let (a, b) = (pts[i - 1], pts[i + 1]);
            let d1 = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
            let d2 = [b[0] - p[0], b[1] - p[1], b[2] - p[2]];
            d1 != d2
        };
        if keep {
            out.push(p);
        }
    }
    if out.last() != Some(&to) {
        out.push(to);
    }
    Some(out)
}
