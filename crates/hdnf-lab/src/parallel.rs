//! The one thread pool of the lab's batches: a scoped map over a slice of jobs.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `f` of every job, on `threads` scoped threads (at least one), in the jobs' order; `done` is
/// called after each job (for a progress bar). A job that panics panics the caller.
///
/// ```
/// let squares = hdnf_lab::parallel::map(&[1, 2, 3, 4], 2, &|| {}, |x| x * x);
/// assert_eq!(squares, [1, 4, 9, 16]);
/// ```
pub fn map<J: Sync, R: Send>(
    jobs: &[J],
    threads: usize,
    done: &(dyn Fn() + Sync),
    f: impl Fn(&J) -> R + Sync,
) -> Vec<R> {
    let slots: Vec<Mutex<Option<R>>> = jobs.iter().map(|_| Mutex::new(None)).collect();
    let next = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, jobs.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(job) = jobs.get(i) else { return };
                    let out = f(job);
                    done();
                    *slots[i].lock().unwrap_or_else(|p| p.into_inner()) = Some(out);
                }
            });
        }
    });
    // Every slot was filled: a worker that panicked would have panicked the scope.
    slots
        .into_iter()
        .filter_map(|m| m.into_inner().unwrap_or_else(|p| p.into_inner()))
        .collect()
}
