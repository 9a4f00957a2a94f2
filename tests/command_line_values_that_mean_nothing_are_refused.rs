//! Command-line values that cannot mean anything are refused with exit 2 and a message naming
//! the flag, instead of running into an empty or silently wrong result: NaN and infinities on
//! number flags, a band above the Nyquist frequency, standard input named as a temporary file
//! or read twice, `--out` naming a file.
mod common;

/// The number flags of the commands that read recordings.
const SIGNAL_FLAGS: &[&str] = &[
    "--fmin",
    "--fmax",
    "--exp-end",
    "--min-prominence",
    "--min-height",
    "--record",
    "--sample-rate",
];

/// Every number flag of every command, with the arguments the command needs to parse.
const NUMBER_FLAGS: &[(&[&str], &[&str])] = &[
    (&["peaks", "x.csv"], SIGNAL_FLAGS),
    (&["spectrum", "x.csv"], SIGNAL_FLAGS),
    (
        &["modes", "models/exciter.toml"],
        &["--fmin", "--fmax", "--element-length"],
    ),
    (
        &["scan", "models/exciter.toml", "--fmax", "100"],
        &["--fmin"],
    ),
    (&["scan", "models/exciter.toml", "--fmin", "1"], &["--fmax"]),
    (
        &["campbell", "models/exciter.toml", "--speeds", "0:1000:3"],
        &["--fmax", "--orders", "--element-length"],
    ),
    (&["compare", "models/exciter.toml"], &["--element-length"]),
    (
        &["diagnose", "a.toml", "b.toml"],
        &["--confidence", "--repeatability", "--shape-noise"],
    ),
    (
        &[
            "identify",
            "models/exciter.toml",
            "--measured",
            "m.csv",
            "--free",
            "x",
        ],
        &["--shape-weight"],
    ),
    (
        &["points", "models/exciter.toml"],
        &["--against", "--frequency-noise", "--shape-noise"],
    ),
    (
        &[
            "synth",
            "models/exciter.toml",
            "--out",
            "x.csv",
            "--hit",
            "1",
            "--response",
            "2",
        ],
        &[
            "--frequencies",
            "--damping",
            "--fs",
            "--duration",
            "--pulse-ms",
            "--force",
            "--noise-db",
            "--clip",
        ],
    ),
    (
        &["runup", "x.csv"],
        &["--orders", "--operating-rpm", "--sample-rate"],
    ),
    (
        &[
            "runup",
            "x.csv",
            "--rotor",
            "models/exciter.toml",
            "--against",
        ],
        &["--unbalance"],
    ),
];

#[test]
fn every_number_flag_refuses_nan_and_infinities_naming_the_flag() {
    let mut accepted = Vec::new();
    for (command, flags) in NUMBER_FLAGS {
        for flag in *flags {
            for value in ["nan", "inf", "-inf"] {
                // `--flag=-inf`: as a separate word, a flag that takes no negative numbers
                // would refuse `-inf` for another reason.
                let given = format!("{flag}={value}");
                let mut args = command.to_vec();
                args.push(&given);
                let (code, _, err) = common::cli(&args);
                if code != Some(2) || !err.contains(flag) || !err.contains("finite") {
                    accepted.push(format!(
                        "{} {flag} {value}: exit {code:?}, {err}",
                        command[0]
                    ));
                }
            }
        }
    }
    assert!(accepted.is_empty(), "{}", accepted.join("\n"));
}

#[test]
fn a_band_wholly_above_the_nyquist_frequency_is_refused_naming_flag_band_and_nyquist() {
    // hit-A.csv is sampled at 2 560 Hz: nothing lies above 1 280 Hz.
    let (code, _, err) = common::cli(&["peaks", "recordings/exciter/hit-A.csv", "--fmin", "2000"]);
    assert_eq!(code, Some(2), "{err}");
    for word in ["--fmin", "2000", "Nyquist", "1280 Hz"] {
        assert!(err.contains(word), "`{word}` missing: {err}");
    }
    // A band that reaches below the Nyquist frequency is still analysed.
    let (code, _, err) = common::cli(&[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmin",
        "1000",
        "--method",
        "peak",
    ]);
    assert_eq!(code, Some(0), "{err}");
}

fn peaks_on_stdin(args: &[&str], stdin: &str) -> (Option<i32>, String, String) {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .args(args)
        .current_dir(common::repo(""))
        .pipe_stdin(common::repo(stdin))
        .unwrap()
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn standard_input_is_named_standard_input_in_outputs_and_errors() {
    let (code, out, err) = peaks_on_stdin(
        &["-", "--input-format", "csv", "--fmax", "1000"],
        "recordings/exciter/hit-A.csv",
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("standard input"), "{out}");
    assert!(
        !out.contains("stdin.csv") && !err.contains("stdin.csv"),
        "{out}\n{err}"
    );
    // A WAV file said to be CSV: the error names standard input, not the copy.
    let (code, _, err) = peaks_on_stdin(
        &["-", "--input-format", "csv"],
        "recordings/exciter/hit-B.wav",
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.starts_with("error: standard input"), "{err}");
    assert!(!err.contains("stdin.csv") && !err.contains("/tmp"), "{err}");
}

#[test]
fn standard_input_or_a_file_given_twice_is_refused_naming_it() {
    let (code, _, err) = peaks_on_stdin(
        &["-", "-", "--input-format", "csv"],
        "recordings/exciter/hit-A.csv",
    );
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("`-`") && err.contains("twice"), "{err}");
    let (code, _, err) = common::cli(&[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "recordings/exciter/hit-A.csv",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("hit-A.csv is given twice"), "{err}");
}

#[test]
fn run_out_naming_a_file_is_refused_before_the_campaign_runs() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("report");
    std::fs::write(&file, "not a folder").unwrap();
    let (code, _, err) = common::cli(&[
        "run",
        "recordings/exciter/test.toml",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains(&format!(
            "--out must be a directory, found a file: {}",
            file.display()
        )),
        "{err}"
    );
}
