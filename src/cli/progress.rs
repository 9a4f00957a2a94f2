//! How the command line shows a long computation: on a terminal, a bar (or a spinner) below
//! the step lines once a step has taken longer than a second; elsewhere (a pipe, a log file)
//! plain step lines with the time since the start; nothing with `-q`; with `-qq` not even
//! warnings and notes (errors are always printed).
//!
//! The library reports through [`rotormodal::progress::Progress`]; the terminal logic is
//! here, in the binary.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rotormodal::progress::Progress;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU8, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How many `-q` were given, set once from the command line.
static QUIET: AtomicU8 = AtomicU8::new(0);

/// The bar on screen, if any, so that warnings printed meanwhile go above it.
static LIVE: Mutex<Option<ProgressBar>> = Mutex::new(None);

/// Sets the number of `-q` for the whole run.
pub fn set_quiet(level: u8) {
    QUIET.store(level, Ordering::Relaxed);
}

/// Whether `-q` was given: no bars, no step lines.
pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed) >= 1
}

/// Whether `-qq` was given: no warnings and notes either (errors are always printed).
pub fn silent() -> bool {
    QUIET.load(Ordering::Relaxed) >= 2
}

/// Runs `f` (which prints to stderr) with the live bar, if any, cleared meanwhile.
pub fn above_bar(f: impl FnOnce()) {
    let live = LIVE.lock().ok().and_then(|l| l.clone());
    match live {
        Some(bar) => bar.suspend(f),
        None => f(),
    }
}

/// How long a step runs before its bar appears: `ROTORMODAL_PROGRESS_AFTER_MS` (default
/// 1000 ms; the terminal test sets 0 so that a short step shows its bar).
fn reveal_after() -> Duration {
    let ms = std::env::var("ROTORMODAL_PROGRESS_AFTER_MS")
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
        .unwrap_or(1000);
    Duration::from_millis(ms)
}

/// Whether a bar is drawn at all: stderr is a terminal and `-q` was not given.
fn on_terminal() -> bool {
    !quiet() && std::io::stderr().is_terminal()
}

/// The bar of one command: its step lines, and the bar that follows each step.
pub struct Steps {
    t0: Instant,
    /// Print a line per step where there is no bar (a pipe, a log); single-step commands
    /// (`identify`, `campbell`) say nothing there.
    lines: bool,
    /// The current step's message, to which a running count ([`Progress::tally`]) is added.
    message: String,
    /// What the bar counts now (`starts`, `fits`, `orders`), and of how many.
    counting: Option<(String, usize)>,
    live: Option<Live>,
}

/// The bar of the current step (a fresh one per step, so that the last step's is cleared
/// from the screen) and the thread that reveals it once the step has lasted and ticks it.
struct Live {
    bar: Arc<Mutex<ProgressBar>>,
    /// When the current step began; cleared once its bar is revealed.
    step_start: Arc<Mutex<Option<Instant>>>,
    stop: Arc<AtomicBool>,
    ticker: Option<std::thread::JoinHandle<()>>,
    /// How long a step runs before its bar appears (zero: at once).
    after: Duration,
}

/// The step's name last, cut to the terminal's width.
const SPINNER: &str = "{spinner} ({elapsed}) {wide_msg}";

fn spinner() -> ProgressBar {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template(SPINNER).unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    bar
}

fn bar_style(unit: &str) -> ProgressStyle {
    ProgressStyle::with_template(&format!(
        "{{bar:30}} {{pos}}/{{len}} {unit} ({{elapsed}}) {{wide_msg}}"
    ))
    .unwrap_or_else(|_| ProgressStyle::default_bar())
}

impl Steps {
    /// Steps of a command with several (`run`, `diagnose`): step lines off a terminal.
    pub fn with_lines() -> Steps {
        Steps::new(true)
    }

    /// A command whose steps (first `message`) are shown on a terminal only, as a spinner or
    /// a bar of what the library counts (`identify`'s starts, `campbell`'s speeds, `peaks`'
    /// model orders).
    pub fn single(message: &str) -> Steps {
        let mut s = Steps::new(false);
        s.stage(message);
        s
    }

    fn new(lines: bool) -> Steps {
        Steps {
            t0: Instant::now(),
            lines,
            message: String::new(),
            counting: None,
            live: on_terminal().then(|| Live::start(reveal_after())),
        }
    }

    /// Runs `f` with these steps shown, and removes the bar when it returns.
    pub fn around<T>(mut self, f: impl FnOnce() -> T) -> T {
        let out = f();
        self.finish();
        out
    }

    /// Removes the bar from the screen; the step lines stay.
    pub fn finish(&mut self) {
        if let Some(mut l) = self.live.take() {
            l.stop();
        }
    }
}

impl Drop for Steps {
    fn drop(&mut self) {
        self.finish();
    }
}

impl Progress for Steps {
    fn stage(&mut self, message: &str) {
        if quiet() {
            return;
        }
        message.clone_into(&mut self.message);
        self.counting = None;
        let line = format!("[{:6.2} s] {message}", self.t0.elapsed().as_secs_f64());
        match &self.live {
            Some(l) => l.new_step(message, self.lines.then_some(&line)),
            None if self.lines => eprintln!("{line}"),
            None => {}
        }
    }

    fn advance(&mut self, done: usize, total: usize, unit: &str) {
        let Some(l) = &self.live else {
            return;
        };
        let Ok(bar) = l.bar.lock() else {
            return;
        };
        if self.counting.as_ref() != Some(&(unit.to_string(), total)) {
            bar.set_style(bar_style(unit));
            bar.set_length(total as u64);
            self.counting = Some((unit.to_string(), total));
        }
        bar.set_position(done as u64);
    }

    fn tally(&mut self, count: usize, unit: &str) {
        if let Some(Ok(bar)) = self.live.as_ref().map(|l| l.bar.lock()) {
            bar.set_message(format!("{}, {count} {unit}", self.message));
        }
    }
}

impl Live {
    fn start(after: Duration) -> Live {
        let bar = Arc::new(Mutex::new(spinner()));
        let step_start = Arc::new(Mutex::new(None::<Instant>));
        let stop = Arc::new(AtomicBool::new(false));
        let ticker = {
            let (bar, step_start, stop) = (bar.clone(), step_start.clone(), stop.clone());
            std::thread::spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    if let (Ok(bar), Ok(mut s)) = (bar.lock(), step_start.lock()) {
                        if s.is_some_and(|t| t.elapsed() >= after) {
                            *s = None;
                            bar.set_draw_target(ProgressDrawTarget::stderr());
                        }
                        bar.tick();
                    }
                    // Woken early by `stop`, so a short command does not wait for a tick.
                    std::thread::park_timeout(Duration::from_millis(100));
                }
            })
        };
        Live {
            bar,
            step_start,
            stop,
            ticker: Some(ticker),
            after,
        }
    }

    /// A new step: the last step's bar cleared, its line printed, and a hidden spinner with
    /// the step's message that the ticker reveals if the step lasts.
    fn new_step(&self, message: &str, line: Option<&str>) {
        let Ok(mut bar) = self.bar.lock() else {
            return;
        };
        bar.finish_and_clear();
        if let Some(line) = line {
            eprintln!("{line}");
        }
        *bar = spinner();
        bar.set_message(message.to_string());
        if let Ok(mut slot) = LIVE.lock() {
            *slot = Some(bar.clone());
        }
        if self.after.is_zero() {
            // Shown at once: the ticker's 100 ms would miss a step shorter than a tick.
            bar.set_draw_target(ProgressDrawTarget::stderr());
            bar.tick();
        } else if let Ok(mut s) = self.step_start.lock() {
            *s = Some(Instant::now());
        }
    }

    fn stop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.ticker.take() {
            t.thread().unpark();
            let _ = t.join();
        }
        if let Ok(bar) = self.bar.lock() {
            bar.finish_and_clear();
        }
        if let Ok(mut slot) = LIVE.lock() {
            *slot = None;
        }
    }
}
