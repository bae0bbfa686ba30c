//! The plan's parallel loops, in one place: on rayon's pool natively (as many workers as
//! `RAYON_NUM_THREADS` or the cores allow), a plain loop in WASM. Each returns exactly what its
//! sequential loop returns, in the same order, whatever the number of workers: the work of an
//! item may not depend on which worker ran it, or on what that worker ran before.

/// The number of workers a loop may use.
pub(crate) fn workers() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    {
        rayon::current_num_threads().max(1)
    }
    #[cfg(target_arch = "wasm32")]
    {
        1
    }
}

/// `f(state, item)` for every item, in the items' order. Each worker has a state: the first is
/// `first`, the others `fork(first)`, made before any item runs. Items go to whichever worker is
/// free, so a state must change only what an item's answer does not depend on (a memo).
pub(crate) fn map_with<S: Send, T: Sync, R: Send>(
    first: &mut S,
    fork: impl Fn(&S) -> S,
    items: &[T],
    f: impl Fn(&mut S, &T) -> R + Sync,
) -> Vec<R> {
    map_with_merge(first, fork, items, f, |_, _| {})
}

/// [`map_with`], then `merge(first, other)` for every other worker's state, in the order they
/// were made: what a memo learned on another worker comes back to `first`.
pub(crate) fn map_with_merge<S: Send, T: Sync, R: Send>(
    first: &mut S,
    fork: impl FnMut(&S) -> S,
    items: &[T],
    f: impl Fn(&mut S, &T) -> R + Sync,
    merge: impl FnMut(&mut S, S),
) -> Vec<R> {
    let n = workers().min(items.len());
    if n <= 1 {
        return items.iter().map(|t| f(first, t)).collect();
    }
    #[cfg(target_arch = "wasm32")]
    {
        let _ = (fork, merge);
        unreachable!("one worker in WASM")
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::Mutex;
        use std::sync::atomic::{AtomicUsize, Ordering};
        let mut fork = fork;
        let mut others: Vec<S> = (1..n).map(|_| fork(first)).collect();
        let next = AtomicUsize::new(0);
        let slots: Vec<Mutex<Option<R>>> = items.iter().map(|_| Mutex::new(None)).collect();
        let work = |state: &mut S| {
            loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(item) = items.get(i) else { return };
                let r = f(state, item);
                *slots[i].lock().unwrap_or_else(|p| p.into_inner()) = Some(r);
            }
        };
        rayon::scope(|scope| {
            for state in others.iter_mut() {
                scope.spawn(|_| work(state));
            }
            work(first);
        });
        let mut merge = merge;
        for state in others {
            merge(first, state);
        }
        // Every slot is filled: a worker that panicked has panicked the scope.
        slots
            .into_iter()
            .filter_map(|m| m.into_inner().unwrap_or_else(|p| p.into_inner()))
            .collect()
    }
}

/// What an item of [`map_reporting`] sees of its listener.
pub(crate) trait Report<M> {
    /// Hands `m` to the listener; false once the listener has said stop.
    fn report(&self, m: M) -> bool;
    /// False once the listener has said stop.
    fn going(&self) -> bool;
}

/// `f(item, report)` for every item, in the items' order, and whether `listen` said stop, while
/// this thread hands what the items report to `listen` (which need not be `Send`: a caller's
/// callback), each item's messages in the order it sent them. Once `listen` answers false,
/// every `report` and `going` answers false. On the pool the items do not wait for `listen`: a
/// stop reaches them a message or so late. This thread meanwhile runs the pool's jobs when it
/// is a worker (an item it runs is heard when it ends, so no item may wait for `listen`), and
/// sleeps otherwise.
pub(crate) fn map_reporting<T: Sync, M: Send, R: Send>(
    items: &[T],
    f: impl Fn(&T, &dyn Report<M>) -> R + Sync,
    listen: impl FnMut(M) -> bool,
) -> (Vec<R>, bool) {
    #[cfg(not(target_arch = "wasm32"))]
    if workers() > 1 && items.len() > 1 {
        let mut listen = listen;
        use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
        use std::sync::{Mutex, mpsc};
        struct ToChannel<'a, M> {
            tx: mpsc::Sender<M>,
            stop: &'a AtomicBool,
        }
        impl<M> Report<M> for ToChannel<'_, M> {
            fn report(&self, m: M) -> bool {
                if self.stop.load(Ordering::Relaxed) {
                    return false;
                }
                // The receiver outlives every job.
                let _ = self.tx.send(m);
                self.going()
            }
            fn going(&self) -> bool {
                !self.stop.load(Ordering::Relaxed)
            }
        }
        let stop = AtomicBool::new(false);
        let done = AtomicUsize::new(0);
        let slots: Vec<Mutex<Option<R>>> = items.iter().map(|_| Mutex::new(None)).collect();
        let (tx, rx) = mpsc::channel();
        let (f, stop_ref, done_ref) = (&f, &stop, &done);
        rayon::in_place_scope(|scope| {
            for (item, slot) in items.iter().zip(&slots) {
                let tx = tx.clone();
                scope.spawn(move |_| {
                    let r = f(item, &ToChannel { tx, stop: stop_ref });
                    *slot.lock().unwrap_or_else(|p| p.into_inner()) = Some(r);
                    done_ref.fetch_add(1, Ordering::Release);
                });
            }
            drop(tx);
            let mut hear = |m: M| {
                if !stop.load(Ordering::Relaxed) && !listen(m) {
                    stop.store(true, Ordering::Relaxed);
                }
            };
            while done.load(Ordering::Acquire) < items.len() {
                while let Ok(m) = rx.try_recv() {
                    hear(m);
                }
                if !matches!(rayon::yield_now(), Some(rayon::Yield::Executed))
                    && let Ok(m) = rx.recv_timeout(std::time::Duration::from_micros(200))
                {
                    hear(m);
                }
            }
            while let Ok(m) = rx.try_recv() {
                hear(m);
            }
        });
        // Every slot is filled: a job that panicked has panicked the scope.
        let rs = slots
            .into_iter()
            .filter_map(|m| m.into_inner().unwrap_or_else(|p| p.into_inner()))
            .collect();
        return (rs, stop.into_inner());
    }
    struct Direct<L> {
        listen: std::cell::RefCell<L>,
        stop: std::cell::Cell<bool>,
    }
    impl<M, L: FnMut(M) -> bool> Report<M> for Direct<L> {
        fn report(&self, m: M) -> bool {
            if self.stop.get() {
                return false;
            }
            let go = (self.listen.borrow_mut())(m);
            self.stop.set(!go);
            go
        }
        fn going(&self) -> bool {
            !self.stop.get()
        }
    }
    let direct = Direct {
        listen: std::cell::RefCell::new(listen),
        stop: std::cell::Cell::new(false),
    };
    let rs = items.iter().map(|t| f(t, &direct)).collect();
    (rs, direct.stop.get())
}

/// `(a(), b())`, the two on two workers when there are.
pub(crate) fn join<A: Send, B: Send>(
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    #[cfg(not(target_arch = "wasm32"))]
    if workers() > 1 {
        return rayon::join(a, b);
    }
    (a(), b())
}

/// `f` of every item, in the items' order.
pub(crate) fn map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    map_range(items.len(), |k| f(&items[k]))
}

/// `f(k)` for every `k` in `0..n`, in order.
pub(crate) fn map_range<R: Send>(n: usize, f: impl Fn(usize) -> R + Sync + Send) -> Vec<R> {
    #[cfg(not(target_arch = "wasm32"))]
    if workers() > 1 {
        use rayon::prelude::*;
        return (0..n).into_par_iter().map(f).collect();
    }
    (0..n).map(f).collect()
}

/// `f` of every item, in the items' order, with a scratch state per run of `init`.
pub(crate) fn map_init<S, T: Sync, R: Send>(
    items: &[T],
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(&mut S, &T) -> R + Sync + Send,
) -> Vec<R> {
    #[cfg(not(target_arch = "wasm32"))]
    if workers() > 1 {
        use rayon::prelude::*;
        return items.par_iter().map_init(init, f).collect();
    }
    let mut state = init();
    items.iter().map(|t| f(&mut state, t)).collect()
}

/// The first `Some` of `f` over `range`, in order: what the sequential search would find. Items
/// after the first found may not be run.
pub(crate) fn find_map_first<R: Send>(
    range: std::ops::Range<usize>,
    f: impl Fn(usize) -> Option<R> + Sync + Send,
) -> Option<R> {
    #[cfg(not(target_arch = "wasm32"))]
    if workers() > 1 && range.len() > 1 {
        use rayon::prelude::*;
        return range.into_par_iter().find_map_first(f);
    }
    range.into_iter().find_map(f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_loops_answer_as_their_sequential_loops() {
        let items: Vec<u64> = (0..57).collect();
        let mut memo = Vec::new();
        let got = map_with(
            &mut memo,
            |m| m.clone(),
            &items,
            |m: &mut Vec<u64>, &x| {
                m.push(x);
                x * x
            },
        );
        assert_eq!(got, items.iter().map(|x| x * x).collect::<Vec<_>>());
        assert!(!memo.is_empty() && memo.windows(2).all(|w| w[0] < w[1]));
        // Every item lands in the first state once the others are merged into it.
        let mut seen = Vec::new();
        let got = map_with_merge(
            &mut seen,
            |_| Vec::new(),
            &items,
            |m: &mut Vec<u64>, &x| {
                m.push(x);
                x + 1
            },
            |first, other| first.extend(other),
        );
        assert_eq!(got, (1..58).collect::<Vec<u64>>());
        seen.sort_unstable();
        assert_eq!(seen, items);
        let got = map_init(&items, || 3, |k, &x| x + *k);
        assert_eq!(got, items.iter().map(|x| x + 3).collect::<Vec<_>>());
        let first = find_map_first(0..1000, |i| (i % 97 == 50).then_some(i));
        assert_eq!(first, Some(50));
        assert_eq!(find_map_first(0..10, |_| None::<usize>), None);
        assert_eq!(join(|| 2, || "b"), (2, "b"));
        // The listener may hold what cannot cross threads (here a `Rc`), and hears each
        // item's messages in order; once it says stop, the items hear so.
        let heard = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
        let log = heard.clone();
        let (got, stopped) = map_reporting(
            &items,
            |&x, r| {
                if x == 3 {
                    for k in 0..5 {
                        r.report(k);
                    }
                }
                x * 3
            },
            move |k| {
                log.borrow_mut().push(k);
                true
            },
        );
        assert_eq!(got, items.iter().map(|x| x * 3).collect::<Vec<_>>());
        assert_eq!(*heard.borrow(), [0, 1, 2, 3, 4]);
        assert!(!stopped);
        // Once the listener says stop it hears nothing more.
        let mut calls = 0;
        let (_, stopped) = map_reporting(
            &items[..2],
            |&x, r| {
                for _ in 0..5 {
                    r.report(x);
                }
            },
            |_| {
                calls += 1;
                false
            },
        );
        assert_eq!(calls, 1);
        assert!(stopped);
        assert_eq!(map(&items, |x| x + 1), (1..58).collect::<Vec<u64>>());
        assert_eq!(map_range(5, |k| k * 2), [0, 2, 4, 6, 8]);
    }

    #[test]
    fn a_pool_of_two_gives_the_same_answers() {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build();
        let Ok(pool) = pool else { return };
        pool.install(|| {
            assert_eq!(workers(), 2);
            the_loops_answer_as_their_sequential_loops();
        });
    }
}
