//! What a long computation reports while it runs, for a front end to show.
//!
//! The library only calls these methods; how (if at all) they are shown is the front end's
//! business: the command line draws a bar on a terminal and plain step lines elsewhere, the
//! Python package and the tests pass a closure that ignores them. No terminal logic lives
//! here.

/// Receives the steps of a long computation and the progress within a step.
pub trait Progress {
    /// A new step begins; `message` says what it does, for a person to read.
    fn stage(&mut self, message: &str);

    /// Within the current step, `done` of `total` units (starts of an identification, fits of
    /// a localisation) are finished. Called from the thread that called the library.
    fn advance(&mut self, done: usize, total: usize) {
        let _ = (done, total);
    }
}

/// A closure of the step messages is a [`Progress`] that ignores the units within a step.
impl<F: FnMut(&str)> Progress for F {
    fn stage(&mut self, message: &str) {
        self(message)
    }
}
