//! What a long computation reports while it runs, for a front end to show.
//!
//! The library only calls these methods; how (if at all) they are shown is the front end's
//! business: the command line draws a bar on a terminal and plain step lines elsewhere, the
//! Python package and the tests pass a closure that ignores them. No terminal logic lives
//! here.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

/// Receives the steps of a long computation and the progress within a step.
pub trait Progress {
    /// A new step begins; `message` says what it does, for a person to read.
    fn stage(&mut self, message: &str);

    /// Within the current step, `done` of `total` units are finished; `unit` names them
    /// ("starts" of an identification, "fits" of a localisation, "orders" of an estimator
    /// sweep). Called from the thread that called the library.
    fn advance(&mut self, done: usize, total: usize, unit: &str) {
        let _ = (done, total, unit);
    }

    /// Within the current step, a running count of finer work whose total is not known
    /// beforehand (the Levenberg–Marquardt iterations over all starts): `count` so far, of
    /// `unit`. Called from the thread that called the library.
    fn tally(&mut self, count: usize, unit: &str) {
        let _ = (count, unit);
    }
}

/// A closure of the step messages is a [`Progress`] that ignores the units within a step.
impl<F: FnMut(&str)> Progress for F {
    fn stage(&mut self, message: &str) {
        self(message)
    }
}

/// A counter that parallel work ticks and the calling thread reads ([`watch`]).
#[derive(Debug, Default)]
pub struct Counter(AtomicUsize);

impl Counter {
    /// One more unit done.
    pub fn tick(&self) {
        self.0.fetch_add(1, Ordering::Relaxed);
    }

    /// `n` more units (a total that grows as the work learns its size).
    pub fn add(&self, n: usize) {
        self.0.fetch_add(n, Ordering::Relaxed);
    }

    /// Units done so far.
    pub fn get(&self) -> usize {
        self.0.load(Ordering::Relaxed)
    }
}

/// How often [`watch`] reports while the work runs.
const REPORT_EVERY: Duration = Duration::from_millis(100);

/// Runs `work` and, while it runs, calls `report` on this thread every 100 ms (and once when
/// it ends), so that a [`Progress`] (which is not `Send`) can show the [`Counter`]s the work
/// ticks from rayon's threads. Inside a rayon pool already (a caller's own pool) the work runs
/// inline and `report` is called once at the end: a thread spawned from there would leave
/// that pool for the global one.
pub fn watch<T: Send>(work: impl FnOnce() -> T + Send, mut report: impl FnMut()) -> T {
    if rayon::current_thread_index().is_some() {
        let out = work();
        report();
        return out;
    }
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    std::thread::scope(|scope| {
        let worker = scope.spawn(move || {
            let out = work();
            drop(tx);
            out
        });
        while let Err(std::sync::mpsc::RecvTimeoutError::Timeout) = rx.recv_timeout(REPORT_EVERY) {
            report();
        }
        report();
        worker
            .join()
            .unwrap_or_else(|e| std::panic::resume_unwind(e))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn watch_reports_the_final_count_and_returns_the_work() {
        use rayon::prelude::*;
        let c = Counter::default();
        let mut seen = Vec::new();
        let sum = watch(
            || {
                (0..1000u64)
                    .into_par_iter()
                    .map(|k| {
                        c.tick();
                        k
                    })
                    .sum::<u64>()
            },
            || seen.push(c.get()),
        );
        assert_eq!(sum, 499_500);
        assert_eq!(seen.last(), Some(&1000));
        assert!(seen.windows(2).all(|w| w[0] <= w[1]), "{seen:?}");
    }
}
