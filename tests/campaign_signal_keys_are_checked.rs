//! A campaign's `[signal]` keys are checked as their command-line flags are: a value outside
//! the flag's range exits 2 naming the key, instead of running to "0 modes measured".
mod common;

/// The shipped campaign with its `[signal]` table replaced by `signal`, paths made absolute.
fn campaign_with(dir: &std::path::Path, signal: &str) -> std::path::PathBuf {
    let text = common::shipped_campaign_text("exciter");
    let mut out = String::new();
    let mut in_signal = false;
    for line in text.lines() {
        if line.starts_with('[') {
            in_signal = line.trim() == "[signal]";
            if in_signal {
                out.push_str(&format!("[signal]\n{signal}\n"));
            }
        }
        if in_signal {
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    let p = dir.join("test.toml");
    std::fs::write(&p, out).unwrap();
    p
}

#[test]
fn every_signal_key_outside_its_range_is_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    for (signal, said) in [
        (
            "fmax = -5.0",
            "signal.fmax: expected a frequency of at least 0 Hz, found -5",
        ),
        (
            "fmin = nan",
            "signal.fmin: expected a frequency of at least 0 Hz, found NaN",
        ),
        (
            "fmax = inf",
            "signal.fmax: expected a frequency of at least 0 Hz, found inf",
        ),
        (
            "fmin = 2000.0\nfmax = 1000.0",
            "signal.fmin: expected below signal.fmax",
        ),
        (
            "count = 0",
            "signal.count: expected at least 1 mode, found 0",
        ),
        (
            "exp_end = 5.0",
            "signal.exp_end: expected a fraction in (0, 1], found 5",
        ),
        (
            "exp_end = 0.0",
            "signal.exp_end: expected a fraction in (0, 1], found 0",
        ),
        (
            "min_height = nan",
            "signal.min_height: expected a finite number of dB",
        ),
    ] {
        let c = campaign_with(dir.path(), signal);
        let (code, _, err) = common::cli(&["run", c.to_str().unwrap(), "--quiet"]);
        assert_eq!(code, Some(2), "{signal}: {err}");
        assert!(err.contains(said), "{signal}: {err}");
    }
    // The same file with usable keys runs.
    let c = campaign_with(dir.path(), "fmax = 1000.0\nexp_end = 0.05");
    let (code, _, err) = common::cli(&["run", c.to_str().unwrap(), "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
}
