//! Algorithm 1 of the paper: sequential cheapest insertion in order of urgency.

use crate::Reason;
use crate::problem::{Check, DEPOT, Problem, Route, leq};

/// Customer nodes sorted by urgency: the earliest due time first, ties by index.
pub(crate) fn urgency_order(pb: &Problem) -> Vec<usize> {
    let mut order: Vec<usize> = (1..pb.nn).collect();
    order.sort_by(|&a, &b| pb.due[a].total_cmp(&pb.due[b]).then(a.cmp(&b)));
    order
}

/// The cheapest feasible insertion of `c` over every route and position, by Algorithm 1's
/// marginal cost (first minimum wins), or the reason why there is none (see [`crate::Reason`]).
///
/// The fleet has `vehicles >= routes.len()` vehicles; those without an entry in `routes` are
/// empty. All empty vehicles offer the same single candidate, so only the first is evaluated and
/// the others add the same failure counts.
pub(crate) fn best_insertion(
    pb: &Problem,
    routes: &[Route],
    vehicles: usize,
    c: usize,
) -> Result<(usize, usize), Reason> {
    if !leq(pb.demand[c], pb.capacity) {
        return Err(Reason::Payload);
    }
    let mut best: Option<(f64, usize, usize)> = None;
    // Failure counts in the order payload, time window, energy.
    let mut counts = [0usize; 3];
    let mut empty_counts: Option<[usize; 3]> = None;
    for (r, route) in routes.iter().enumerate() {
        if route.is_empty()
            && let Some(e) = empty_counts
        {
            add(&mut counts, e, 1);
            continue;
        }
        let mut local = [0usize; 3];
        for p in 0..=route.len() {
            match route.check(pb, p, c) {
                Check::Ok => {
                    let cost = route.insertion_cost(pb, p, c, false);
                    if best.is_none_or(|(b, _, _)| cost < b) {
                        best = Some((cost, r, p));
                    }
                }
                Check::Fail(reason) => local[reason_rank(reason)] += 1,
            }
        }
        if route.is_empty() {
            empty_counts = Some(local);
        }
        add(&mut counts, local, 1);
    }
    if let Some((_, r, p)) = best {
        return Ok((r, p));
    }
    let virtual_empty = vehicles.saturating_sub(routes.len());
    if virtual_empty > 0 {
        let e = empty_counts.unwrap_or_else(|| {
            let mut e = [0usize; 3];
            if let Check::Fail(reason) = Route::new(pb).check(pb, 0, c) {
                e[reason_rank(reason)] += 1;
            }
            e
        });
        add(&mut counts, e, virtual_empty);
    }
    Err(most_frequent(counts))
}

fn add(counts: &mut [usize; 3], more: [usize; 3], times: usize) {
    for (c, m) in counts.iter_mut().zip(more) {
        *c = c.saturating_add(m.saturating_mul(times));
    }
}

fn reason_rank(reason: Reason) -> usize {
    match reason {
        Reason::Payload => 0,
        Reason::TimeWindow => 1,
        Reason::Energy => 2,
    }
}

/// The most frequent reason; ties go to the earlier one in the order payload, time window,
/// energy. With no candidate at all (no vehicle), the answer is payload: nothing can carry it.
fn most_frequent(counts: [usize; 3]) -> Reason {
    let reasons = [Reason::Payload, Reason::TimeWindow, Reason::Energy];
    let mut best = 0;
    for k in 1..3 {
        if counts[k] > counts[best] {
            best = k;
        }
    }
    reasons[best]
}

/// Inserts `c` at position `p` of `route` (between positions `p` and `p + 1`) and refreshes the
/// cache. Should rounding make the forward simulation disagree with the O(1) check, the insertion
/// is undone and the failing check is returned.
pub(crate) fn insert(pb: &Problem, route: &mut Route, p: usize, c: usize) -> Result<(), Reason> {
    route.nodes.insert(p, c);
    route.update(pb);
    if route.feasible() {
        return Ok(());
    }
    let reason = if !route.payload_ok {
        Reason::Payload
    } else if !route.time_ok || !route.return_ok {
        Reason::TimeWindow
    } else {
        Reason::Energy
    };
    route.nodes.remove(p);
    route.update(pb);
    Err(reason)
}

/// Result of the construction: routes plus unassigned customer nodes with reasons.
pub(crate) struct Built {
    pub routes: Vec<Route>,
    pub unassigned: Vec<(usize, Reason)>,
}

/// Runs Algorithm 1 for a fleet of `vehicles`. Since `n` customers use at most `n` routes, only
/// `min(vehicles, n)` routes are materialised (the rest are empty). In `strict` mode, stops at
/// the first customer that fits nowhere and returns its node and reason.
pub(crate) fn sequential_insertion(
    pb: &Problem,
    vehicles: usize,
    strict: bool,
) -> Result<Built, (usize, Reason)> {
    let mut routes = vec![Route::new(pb); vehicles.min(pb.nn - 1)];
    let mut unassigned = Vec::new();
    for c in urgency_order(pb) {
        debug_assert_ne!(c, DEPOT);
        let placed = best_insertion(pb, &routes, vehicles, c)
            .and_then(|(r, p)| insert(pb, &mut routes[r], p, c));
        if let Err(reason) = placed {
            if strict {
                return Err((c, reason));
            }
            unassigned.push((c, reason));
        }
    }
    Ok(Built { routes, unassigned })
}
