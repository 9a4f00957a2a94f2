//! Every output flag of every command, pointed at a path that cannot be made (inside a plain
//! file, so not even root can write it): exit 2, the operating system's cause said once, the
//! path named; nothing is printed as a result.
mod common;

/// The commands and their output flags; `{}` is replaced by the unwritable path.
const CASES: &[&[&str]] = &[
    &["run", "recordings/exciter/test.toml", "--out", "{}"],
    &[
        "run",
        "recordings/exciter/test.toml",
        "--out",
        "{}",
        "--uff-binary",
    ],
    &[
        "diagnose",
        "recordings/exciter/test.toml",
        "recordings/exciter-loosened/test.toml",
        "--out",
        "{}",
    ],
    &[
        "mac",
        "recordings/exciter/test.toml",
        "recordings/exciter-loosened/test.toml",
        "--plot",
        "{}",
    ],
    &[
        "modes",
        "models/exciter.toml",
        "--count",
        "2",
        "--shapes",
        "{}",
    ],
    &[
        "modes",
        "models/exciter.toml",
        "--count",
        "2",
        "--plot",
        "{}",
    ],
    &[
        "campbell",
        "models/exciter.toml",
        "--speeds",
        "0:3000:3",
        "--plot",
        "{}",
    ],
    &[
        "scan",
        "models/exciter.toml",
        "--fmax",
        "300",
        "--out",
        "{}",
    ],
    &[
        "scan",
        "models/exciter.toml",
        "--fmax",
        "300",
        "--plot",
        "{}",
    ],
    &["spectrum", "recordings/exciter/hit-A.csv", "--out", "{}"],
    &["spectrum", "recordings/exciter/hit-A.csv", "--plot", "{}"],
    &[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--plot",
        "{}",
    ],
    &[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--uff",
        "{}",
    ],
    &[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--uff",
        "{}",
        "--uff-binary",
    ],
    &[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--resynthesis",
        "{}",
    ],
    &[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--stabilization",
        "{}",
    ],
    &[
        "synth",
        "models/exciter.toml",
        "--hit",
        "0.02",
        "--response",
        "3.12",
        "--duration",
        "1",
        "--out",
        "{}",
    ],
    &["man", "--out", "{}"],
];

#[test]
fn every_output_flag_pointed_at_an_unwritable_path_exits_2_with_the_cause_once() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("a-file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let mut failures = Vec::new();
    for case in CASES {
        // A name each writer accepts (synth wants .wav or .csv; folders take any).
        let name = if case[0] == "synth" {
            "out.wav"
        } else {
            "out.svg"
        };
        let target = blocker.join(name);
        let target = target.to_str().unwrap();
        let args: Vec<&str> = case
            .iter()
            .map(|a| if *a == "{}" { target } else { a })
            .collect();
        let (code, _, err) = common::cli(&args);
        let cause = "Not a directory";
        if code != Some(2) || err.matches(cause).count() != 1 || !err.contains("a-file") {
            failures.push(format!("{}: exit {code:?}: {err}", case.join(" ")));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
