//! Progress and colour go to a person at a terminal, never into a pipe: the same command is
//! run with stderr on a pseudo-terminal (openpty) and on a pipe, and what each received is
//! compared. The bar's delay is set to 0 ms (`ROTORMODAL_PROGRESS_AFTER_MS`) so that a short
//! identification shows it; the default waits a second.
mod common;

use std::io::Read;
use std::os::fd::{FromRawFd, OwnedFd};
use std::process::{Command, Stdio};

/// The identification of the paper's four unknowns from Table 2: 8 starts, and warnings
/// (poorly determined parameters) to colour.
const IDENTIFY: &[&str] = &[
    "identify",
    "models/exciter.toml",
    "--measured",
    "recordings/exciter/table2.csv",
    "--free",
    "materials.armature.youngs_modulus,materials.armature.density,sleeves.armature.contact.k_w,sleeves.armature.contact.k_theta",
    "--bounds",
    "materials.armature.youngs_modulus=10e9:130e9",
    "--bounds",
    "materials.armature.density=3000:9000",
    "--objective",
    "frequency",
];

fn command(args: &[&str], env: &[(&str, &str)]) -> Command {
    let mut c = Command::new(assert_cmd::cargo::cargo_bin("rotormodal"));
    c.args(args)
        .current_dir(common::repo(""))
        .env("ROTORMODAL_PROGRESS_AFTER_MS", "0")
        .env_remove("NO_COLOR")
        .stdout(Stdio::null())
        .stdin(Stdio::null());
    for (k, v) in env {
        c.env(k, v);
    }
    c
}

/// Runs `args` with stderr on a new pseudo-terminal (100 columns); returns what the terminal
/// received and whether the program succeeded.
fn on_terminal(args: &[&str], env: &[(&str, &str)]) -> (bool, String) {
    let (mut master, mut slave) = (-1, -1);
    let size = libc::winsize {
        ws_row: 40,
        ws_col: 100,
        ws_xpixel: 0,
        ws_ypixel: 0,
    };
    // SAFETY: openpty writes two fresh descriptors into the integers given; the name buffer
    // and termios are optional (null).
    let rc = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            &size,
        )
    };
    assert_eq!(rc, 0, "openpty: {}", std::io::Error::last_os_error());
    // SAFETY: both descriptors were just opened by openpty and are owned by nothing else.
    let (master, slave) = unsafe { (OwnedFd::from_raw_fd(master), OwnedFd::from_raw_fd(slave)) };
    let mut child = command(args, env)
        .stderr(Stdio::from(slave))
        .spawn()
        .expect("the binary starts");
    // The parent's copy of the slave went into the Command and was closed at spawn, so the
    // master reads until the child exits (then EIO on Linux).
    let mut reader = std::fs::File::from(master);
    let mut bytes = Vec::new();
    let mut buf = [0u8; 4096];
    loop {
        match reader.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => bytes.extend_from_slice(&buf[..n]),
        }
    }
    let ok = child.wait().expect("the child ends").success();
    (ok, String::from_utf8_lossy(&bytes).into_owned())
}

/// Runs `args` with stderr on a pipe.
fn on_pipe(args: &[&str], env: &[(&str, &str)]) -> (bool, String) {
    let out = command(args, env)
        .stderr(Stdio::piped())
        .output()
        .expect("the binary runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const ESC: char = '\u{1b}';

/// The estimator on two of the shipped recordings (a second or so).
const PEAKS: [&str; 5] = [
    "peaks",
    "recordings/exciter/hit-A.csv",
    "recordings/exciter/hit-C.wav",
    "--fmax",
    "1000",
];

#[test]
fn a_terminal_gets_the_bar_and_coloured_warnings_and_a_pipe_gets_neither() {
    let (ok, tty) = on_terminal(IDENTIFY, &[]);
    assert!(ok, "{tty}");
    assert!(tty.contains("/8 starts"), "no bar on the terminal: {tty:?}");
    assert!(
        tty.contains(&format!("{ESC}[1m{ESC}[33mwarning:")) || tty.contains("\u{1b}[33m"),
        "warning not coloured on the terminal: {tty:?}"
    );
    let (ok, pipe) = on_pipe(IDENTIFY, &[]);
    assert!(ok, "{pipe}");
    assert!(!pipe.contains(ESC), "escape codes in a pipe: {pipe:?}");
    assert!(!pipe.contains("starts"), "a bar in a pipe: {pipe:?}");
    assert!(pipe.contains("warning: poorly determined"), "{pipe}");
}

#[test]
fn no_color_keeps_the_terminal_plain_but_the_bar_stays() {
    let (ok, tty) = on_terminal(IDENTIFY, &[("NO_COLOR", "1")]);
    assert!(ok, "{tty}");
    assert!(tty.contains("/8 starts"), "{tty:?}");
    assert!(
        tty.contains("\nwarning: poorly determined")
            || tty.contains("\rwarning: poorly determined")
            || tty.contains("Kwarning: poorly determined"),
        "warning not plain with NO_COLOR: {tty:?}"
    );
    assert!(
        !tty.contains("\u{1b}[33m"),
        "colour despite NO_COLOR: {tty:?}"
    );
}

#[test]
fn quiet_leaves_only_the_warnings_on_a_terminal() {
    let mut args = IDENTIFY.to_vec();
    args.push("-q");
    let (ok, tty) = on_terminal(&args, &[("NO_COLOR", "1")]);
    assert!(ok, "{tty}");
    assert!(!tty.contains("starts"), "a bar despite -q: {tty:?}");
    assert!(tty.contains("warning: poorly determined"), "{tty:?}");
}

/// The shipped campaign fitted by frequency and order (a fraction of a second), with absolute
/// paths so that it can live in a scratch folder.
fn fast_campaign(dir: &std::path::Path) -> std::path::PathBuf {
    fast_copy(dir, "exciter", "fast.toml")
}

/// The campaign of `recordings/FOLDER/test.toml` fitted by frequency and order, at `name`.
fn fast_copy(dir: &std::path::Path, folder: &str, name: &str) -> std::path::PathBuf {
    let text = common::shipped_campaign_text(folder).replace(
        "starts = 8",
        "starts = 2\nobjective = \"frequency\"\npairing = \"order\"",
    );
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_pipe_gets_plain_step_lines_of_a_campaign_and_a_terminal_its_bar() {
    let dir = tempfile::tempdir().unwrap();
    let campaign = fast_campaign(dir.path());
    let run = ["run", campaign.to_str().unwrap()];
    let (ok, pipe) = on_pipe(&run, &[]);
    assert!(ok, "{pipe}");
    let steps: Vec<&str> = pipe.lines().filter(|l| l.starts_with('[')).collect();
    for step in [
        "hit-A.csv (hit A, response C)",
        "] modal estimation",
        "] identify: 4 parameter(s)",
        "] done",
    ] {
        assert!(
            steps.iter().any(|l| l.contains(step)),
            "no `{step}` line: {pipe}"
        );
    }
    assert!(!pipe.contains(ESC), "{pipe:?}");
    assert!(!pipe.contains("/2 starts"), "a bar in a pipe: {pipe:?}");
    let (ok, pipe) = on_pipe(&["run", campaign.to_str().unwrap(), "--quiet"], &[]);
    assert!(ok && pipe.is_empty(), "--quiet keeps stderr empty: {pipe}");
    let (ok, tty) = on_terminal(&run, &[]);
    assert!(ok, "{tty}");
    assert!(tty.contains("] identify: 4 parameter(s)"), "{tty:?}");
    assert!(
        tty.contains("/2 starts"),
        "no bar of the starts on the terminal: {tty:?}"
    );
    let orders = counted(&tty, "orders");
    assert!(
        !orders.is_empty() && orders.iter().all(|&(d, t)| d <= t),
        "no bar of the estimator's orders in the campaign: {tty:?}"
    );
}

#[test]
fn peaks_shows_its_steps_on_a_terminal_only() {
    let peaks = PEAKS;
    let (ok, pipe) = on_pipe(&peaks, &[]);
    assert!(ok, "{pipe}");
    assert!(
        !pipe.contains("modal estimation") && !pipe.contains(ESC),
        "{pipe:?}"
    );
    let (ok, tty) = on_terminal(&peaks, &[]);
    assert!(ok, "{tty}");
    assert!(tty.contains("modal estimation: "), "{tty:?}");
    assert!(
        tty.contains(ESC),
        "no spinner drawing on the terminal: {tty:?}"
    );
}

/// The `done/total unit` of a bar, e.g. `3/8 starts`, found in what a terminal received.
fn counted(tty: &str, unit: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (at, _) in tty.match_indices(&format!(" {unit}")) {
        let head = &tty[..at];
        let word = head
            .rsplit(|c: char| !(c.is_ascii_digit() || c == '/'))
            .next();
        if let Some((d, t)) = word.and_then(|w| w.split_once('/')) {
            if let (Ok(d), Ok(t)) = (d.parse(), t.parse()) {
                out.push((d, t));
            }
        }
    }
    out
}

#[test]
fn the_identification_shows_its_starts_and_its_iterations_as_they_run_on_a_terminal() {
    let (ok, tty) = on_terminal(IDENTIFY, &[("NO_COLOR", "1")]);
    assert!(ok, "{tty}");
    let starts = counted(&tty, "starts");
    assert!(
        starts.iter().all(|&(d, t)| t == 8 && d <= 8) && starts.contains(&(0, 8)),
        "the bar counts the 8 starts from 0: {starts:?}"
    );
    // The running count of Levenberg–Marquardt iterations beside the bar, rising.
    let iterations: Vec<usize> = tty
        .match_indices(" LM iterations")
        .filter_map(|(at, _)| tty[..at].rsplit(' ').next()?.parse().ok())
        .collect();
    assert!(!iterations.is_empty(), "no iteration count: {tty:?}");
    assert!(
        iterations.windows(2).all(|w| w[0] <= w[1]),
        "the iteration count went down: {iterations:?}"
    );
    let (ok, pipe) = on_pipe(IDENTIFY, &[]);
    assert!(ok && !pipe.contains("iterations"), "{pipe}");
}

#[test]
fn the_localisation_counts_its_fits_on_a_terminal_and_says_its_step_on_a_pipe() {
    let dir = tempfile::tempdir().unwrap();
    let base = fast_copy(dir.path(), "exciter", "base.toml");
    let later = fast_copy(dir.path(), "exciter-loosened", "later.toml");
    let args = [
        "diagnose",
        base.to_str().unwrap(),
        later.to_str().unwrap(),
        "--locate",
        "sleeves.armature.contact",
    ];
    let (ok, tty) = on_terminal(&args, &[]);
    assert!(ok, "{tty}");
    let fits = counted(&tty, "fits");
    assert!(
        !fits.is_empty() && fits.iter().all(|&(d, t)| t == 13 && d < 13),
        "no bar of the L-curve's 13 fits: {fits:?} in {tty:?}"
    );
    let (ok, pipe) = on_pipe(&args, &[]);
    assert!(ok, "{pipe}");
    assert!(pipe.contains("] locating the change of"), "{pipe}");
    assert!(!pipe.contains(" fits") && !pipe.contains(ESC), "{pipe:?}");
}

#[test]
fn the_estimator_counts_its_model_orders_on_a_terminal() {
    let peaks = PEAKS;
    let (ok, tty) = on_terminal(&peaks, &[]);
    assert!(ok, "{tty}");
    let orders = counted(&tty, "orders");
    // The sweep's orders: 4 to 60 in steps of 2 per sub-band, less what a sub-band's lines
    // allow; the bar never counts past its total.
    assert!(
        !orders.is_empty() && orders.iter().all(|&(d, t)| d <= t && t >= 28),
        "no bar of the sweep's orders: {orders:?} in {tty:?}"
    );
}

#[test]
fn twice_quiet_silences_the_warnings_too_but_not_the_errors() {
    let mut args = IDENTIFY.to_vec();
    args.push("-qq");
    let (ok, pipe) = on_pipe(&args, &[]);
    assert!(ok && pipe.is_empty(), "-qq leaves stderr empty: {pipe}");
    let mut args = IDENTIFY.to_vec();
    args.extend(["-q", "-q"]);
    let (ok, tty) = on_terminal(&args, &[("NO_COLOR", "1")]);
    assert!(ok, "{tty}");
    assert!(
        !tty.contains("warning:") && !tty.contains("starts"),
        "{tty:?}"
    );
    let (ok, pipe) = on_pipe(&["modes", "/nonexistent.toml", "-qq"], &[]);
    assert!(!ok && pipe.contains("error: /nonexistent.toml"), "{pipe}");
}
