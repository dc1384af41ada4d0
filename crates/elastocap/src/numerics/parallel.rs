//! Independent computations on optional scoped threads, with results in input order: the
//! output does not depend on the number of threads (each item is computed by the same code on
//! the same inputs, whichever thread runs it).

use std::sync::atomic::{AtomicUsize, Ordering};

/// `f` applied to every item, on `threads` scoped threads (contiguous chunks), the results in
/// the order of `items`. `progress` is called after each item with the number done so far.
pub fn map_in_order<T, R, F>(
    items: &[T],
    threads: usize,
    f: F,
    progress: &(dyn Fn(usize) + Sync),
) -> Vec<R>
where
    T: Sync,
    R: Send,
    F: Fn(&T) -> R + Sync,
{
    let done = AtomicUsize::new(0);
    let run = |item: &T| {
        let r = f(item);
        progress(done.fetch_add(1, Ordering::Relaxed) + 1);
        r
    };
    let threads = threads.clamp(1, items.len().max(1));
    if threads == 1 {
        return items.iter().map(run).collect();
    }
    let chunk = items.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let handles: Vec<_> = items
            .chunks(chunk)
            .map(|c| scope.spawn(|| c.iter().map(&run).collect::<Vec<R>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_in_order_for_any_thread_count() {
        let items: Vec<u64> = (0..37).collect();
        let serial = map_in_order(&items, 1, |x| x * x + 1, &|_| {});
        for threads in [2, 3, 8, 100] {
            let count = AtomicUsize::new(0);
            let parallel = map_in_order(&items, threads, |x| x * x + 1, &|_| {
                count.fetch_add(1, Ordering::Relaxed);
            });
            assert_eq!(parallel, serial);
            assert_eq!(count.load(Ordering::Relaxed), items.len());
        }
        assert!(map_in_order(&[] as &[u64], 4, |x| *x, &|_| {}).is_empty());
    }
}
