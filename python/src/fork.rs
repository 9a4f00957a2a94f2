//! Computing in a process forked after the library ran.
//!
//! The library computes on rayon's global thread pool. `fork` copies a process with only the
//! thread that called it, so a child forked after the pool started has the pool's state but
//! none of its threads, and its first parallel call waits for them forever. Python's default
//! start method on Linux is `fork` (a `multiprocessing.Pool` after the parent computed hung).
//! A `pthread_atfork` child handler marks such a child, and every computation there runs
//! inside a fresh pool of its own (`ThreadPool::install` sends the library's nested parallel
//! calls to it), so the child computes exactly as the parent would.

use std::sync::atomic::{AtomicBool, Ordering};

/// Whether this process has computed (and so may have started the global pool).
static USED: AtomicBool = AtomicBool::new(false);
/// Whether this process was forked after its parent computed.
static FORKED_AFTER_USE: AtomicBool = AtomicBool::new(false);

extern "C" fn in_child() {
    if USED.load(Ordering::SeqCst) {
        FORKED_AFTER_USE.store(true, Ordering::SeqCst);
    }
}

/// Registers the child handler (once, at module initialisation).
pub(crate) fn register() {
    // SAFETY: `in_child` only touches atomics, which is what a child handler may do.
    unsafe {
        libc::pthread_atfork(None, None, Some(in_child));
    }
}

/// Runs `f`, in a pool of its own where the global pool's threads were lost to a fork.
pub(crate) fn run<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    USED.store(true, Ordering::SeqCst);
    if FORKED_AFTER_USE.load(Ordering::SeqCst) {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        if let Ok(pool) = rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
            return pool.install(f);
        }
    }
    f()
}

/// `py.detach(f)` (the GIL released while the library computes) through [`run`].
pub(crate) fn detach<T: Send>(py: pyo3::Python<'_>, f: impl FnOnce() -> T + Send) -> T {
    py.detach(|| run(f))
}
