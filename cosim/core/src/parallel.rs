//! Independent runs on a few threads: the items are taken in order by the
//! next free thread, the results come back in the items' order, so the
//! output does not depend on the number of threads.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `f` of every item on `threads` threads (at least one); `done(n, item,
/// result)` on the worker's thread after each, with n the number finished
/// so far (a journal or a progress bar: it sees results as they come). A panic in `f` is
/// raised again here once every thread has stopped.
pub fn map<T: Sync, R: Send>(items: &[T], threads: usize, f: &(dyn Fn(&T) -> R + Sync), done: &(dyn Fn(usize, &T, &R) + Sync)) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let finished = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<R>>> = items.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..threads.clamp(1, items.len().max(1)) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(item) = items.get(i) else { break };
                    let r = f(item);
                    done(finished.fetch_add(1, Ordering::Relaxed) + 1, item, &r);
                    *slots[i].lock().unwrap_or_else(|p| p.into_inner()) = Some(r);
                }
            });
        }
    });
    slots.into_iter().map(|m| m.into_inner().unwrap_or_else(|p| p.into_inner()).expect("every item ran")).collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn results_keep_the_items_order_on_any_number_of_threads() {
        let items: Vec<u64> = (0..100).collect();
        let square = |x: &u64| x * x;
        let one = super::map(&items, 1, &square, &|_, _, _| {});
        for threads in [2, 3, 8] {
            assert_eq!(super::map(&items, threads, &square, &|_, _, _| {}), one);
        }
        assert_eq!(one[7], 49);
        let count = std::sync::atomic::AtomicUsize::new(0);
        super::map(&items, 2, &square, &|_, x, r| {
            assert_eq!(*r, x * x);
            count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        });
        assert_eq!(count.into_inner(), 100);
    }
}
