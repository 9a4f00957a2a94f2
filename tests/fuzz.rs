//! A mutation fuzzer for every reader and the rotor and campaign parsers, on the stable
//! toolchain (cargo-fuzz needs nightly, which this project's machines do not have). Valid seed
//! inputs are mutated (byte flips, inserts, deletes, truncation, duplicated runs, hostile tokens)
//! and fed to the parser; any panic fails the test and saves the input under
//! target/fuzz-crashes/. The regular suite runs each target briefly; `scripts/fuzz.sh` runs
//! them for a fixed budget (FUZZ_SECONDS per target) and prints the execution counts.
mod common;
use rotormodal::model::RotorSpec;
use rotormodal::signal::io::{read, write_wav, ReadOptions, WavFormat};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const TOKENS: [&[u8]; 12] = [
    b"nan",
    b"inf",
    b"-1e309",
    b"1e300",
    b"0",
    b"-0",
    b"\n",
    b",",
    b"\t",
    b"\"",
    b"***End_of_Header***",
    b"    -1\n",
];

fn mutate(seed: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut v = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let n = v.len().max(1);
        match rng.below(7) {
            0 if !v.is_empty() => {
                let i = rng.below(n);
                v[i] ^= 1 << rng.below(8);
            }
            1 => {
                let i = rng.below(n + 1).min(v.len());
                v.insert(i, rng.next() as u8);
            }
            2 if !v.is_empty() => {
                let i = rng.below(n);
                let j = (i + 1 + rng.below(64)).min(v.len());
                v.drain(i..j);
            }
            3 => v.truncate(rng.below(n + 1)),
            4 if !v.is_empty() => {
                let i = rng.below(n);
                let j = (i + 1 + rng.below(256)).min(v.len());
                let chunk = v[i..j].to_vec();
                let at = rng.below(v.len() + 1).min(v.len());
                v.splice(at..at, chunk);
            }
            5 => {
                let t = TOKENS[rng.below(TOKENS.len())];
                let at = rng.below(n + 1).min(v.len());
                v.splice(at..at, t.iter().copied());
            }
            _ => {
                let i = rng.below(n + 1).min(v.len());
                let b = rng.next().to_le_bytes();
                v.splice(i..i, b.iter().copied());
            }
        }
    }
    v
}

fn seeds(dir: &std::path::Path) -> Vec<(&'static str, Vec<u8>)> {
    let mut csv = String::from("time_s,force [N],acc [m/s^2]\n");
    for k in 0..400 {
        let t = k as f64 / 1000.0;
        let f = if (10..14).contains(&k) { 100.0 } else { 0.0 };
        csv.push_str(&format!(
            "{t},{f},{}\n",
            (t * 700.0).sin() * (-t * 5.0).exp()
        ));
    }
    let wav = dir.join("seed.wav");
    let x: Vec<f64> = (0..400).map(|k| ((k as f64) * 0.3).sin()).collect();
    let f: Vec<f64> = (0..400)
        .map(|k| if (10..14).contains(&k) { 1.0 } else { 0.0 })
        .collect();
    write_wav(
        &wav,
        1000,
        &[("force", "N", &f), ("acc", "g", &x)],
        &[1.1, 1.1],
        WavFormat::Int16,
    )
    .unwrap();
    let lvm = "LabVIEW Measurement\t\nSeparator\tTab\nDecimal_Separator\t.\n***End_of_Header***\t\n\t\nChannels\t2\t\nSamples\t40\t\nY_Unit_Label\tN\tg\t\nDelta_X\t0.001\t\n***End_of_Header***\t\nX_Value\tF\tacc\tComment\n"
        .to_string()
        + &(0..40).map(|k| format!("{}\t{}\t{}\n", k as f64 * 0.001, if k == 3 { 5.0 } else { 0.0 }, (k as f64 * 0.5).sin())).collect::<String>();
    let uff = format!("    -1\n    58\nFRF\nNONE\nNONE\nNONE\nNONE\n    4    1    0    0 NONE    1   1 NONE    1   1\n    6        10    1  0.00000E+00  1.00000E+00  0.00000E+00\n    18    0    0    0 NONE\n    12    0    0    0 NONE\n    13    0    0    0 NONE\n     0    0    0    0 NONE\n{}    -1\n", (0..10).map(|k| format!("  {:.5E}  {:.5E}\n", 1.0 / (1.0 + k as f64), 0.1)).collect::<String>());
    let mut npy = b"\x93NUMPY\x01\x00".to_vec();
    let header = "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 50), }";
    let mut h = header.to_string();
    while (10 + h.len() + 1) % 64 != 0 {
        h.push(' ');
    }
    h.push('\n');
    npy.extend((h.len() as u16).to_le_bytes());
    npy.extend(h.as_bytes());
    for r in 0..3 {
        for k in 0..50 {
            let v = match r {
                0 => k as f64 * 1e-3,
                1 => {
                    if k == 5 {
                        10.0
                    } else {
                        0.0
                    }
                }
                _ => (k as f64).sin(),
            };
            npy.extend(v.to_le_bytes());
        }
    }
    // UFF 58 time responses (function type 1): a force (record 9 type 13) and a response.
    let uff_time = [(13, "Force"), (12, "Acc")]
        .iter()
        .map(|(t, label)| {
            format!("    -1\n    58\n{label}\nNONE\nNONE\nNONE\nNONE\n    1         0    0         0 NONE            1   3 NONE            1   3\n    4        40    1  0.00000E+00  1.00000E-03  0.00000E+00\n   17    0    0    0 Time                 s\n{t:5}    0    0    0 {label}                 NONE\n    0    0    0    0 NONE                 NONE\n    0    0    0    0 NONE                 NONE\n{}    -1\n",
                (0..40).map(|k| format!("{:20.11E}\n", if *t == 13 { if k == 3 { 5.0 } else { 0.0 } } else { (k as f64 * 0.5).sin() })).collect::<String>())
        })
        .collect::<String>();
    // A 64-bit IEEE float WAV (read from its fmt chunk, not by hound).
    let mut wav64 = Vec::new();
    let frames: Vec<[f64; 2]> = (0..200)
        .map(|k| {
            [
                if (10..14).contains(&k) { 1.0 } else { 0.0 },
                (k as f64 * 0.3).sin(),
            ]
        })
        .collect();
    let data_len = (frames.len() * 16) as u32;
    wav64.extend(b"RIFF");
    wav64.extend((36 + data_len).to_le_bytes());
    wav64.extend(b"WAVEfmt ");
    wav64.extend(16u32.to_le_bytes());
    wav64.extend(3u16.to_le_bytes());
    wav64.extend(2u16.to_le_bytes());
    wav64.extend(1000u32.to_le_bytes());
    wav64.extend(16000u32.to_le_bytes());
    wav64.extend(16u16.to_le_bytes());
    wav64.extend(64u16.to_le_bytes());
    wav64.extend(b"data");
    wav64.extend(data_len.to_le_bytes());
    for f in &frames {
        wav64.extend(f[0].to_le_bytes());
        wav64.extend(f[1].to_le_bytes());
    }
    let rotor = std::fs::read(common::repo("models/exciter.toml")).unwrap();
    let campaign = std::fs::read(common::repo("recordings/exciter/test.toml")).unwrap();
    vec![
        ("csv", csv.into_bytes()),
        ("wav", std::fs::read(&wav).unwrap()),
        ("lvm", lvm.into_bytes()),
        ("uff", uff.into_bytes()),
        ("uff-time", uff_time.into_bytes()),
        ("wav-f64", wav64),
        ("npy", npy),
        ("rotor.toml", rotor),
        ("campaign.toml", campaign),
    ]
}

/// Feeds one input to the parser for its kind; errors are fine, panics are not.
fn exercise(kind: &str, input: &[u8], dir: &std::path::Path) {
    match kind {
        "rotor.toml" => {
            if let Ok(text) = std::str::from_utf8(input) {
                if let Ok(spec) = RotorSpec::from_toml_str(text, "fuzz") {
                    let _ = spec.build();
                }
            }
        }
        "campaign.toml" => {
            let p = dir.join("campaign.toml");
            std::fs::write(&p, input).unwrap();
            let _ = rotormodal::campaign::CampaignSpec::from_file(&p);
        }
        kind => {
            // `uff-time`, `wav-f64`: other seeds of the same reader.
            let ext = kind.split('-').next().unwrap_or(kind);
            let p = dir.join(format!("input.{ext}"));
            std::fs::write(&p, input).unwrap();
            if let Ok(rotormodal::signal::io::Input::Time(rec)) = read(&p, &ReadOptions::default())
            {
                let _ = rotormodal::signal::hits::find_hits(&rec, &Default::default());
            }
        }
    }
}

/// Runs every target for `per_target`; returns (target, executions) and fails on a panic.
fn fuzz(per_target: Duration, seed: u64) -> Vec<(&'static str, u64)> {
    let dir = tempfile::tempdir().unwrap();
    let crashes = common::repo("target/fuzz-crashes");
    let mut out = Vec::new();
    std::panic::set_hook(Box::new(|_| {}));
    for (kind, s) in seeds(dir.path()) {
        let mut rng = Rng(seed ^ (kind.len() as u64 * 0x9E37_79B9));
        let start = Instant::now();
        let mut execs = 0u64;
        while start.elapsed() < per_target {
            let input = if execs == 0 {
                s.clone()
            } else {
                mutate(&s, &mut rng)
            };
            let ok = catch_unwind(AssertUnwindSafe(|| exercise(kind, &input, dir.path()))).is_ok();
            execs += 1;
            if !ok {
                let _ = std::panic::take_hook();
                std::fs::create_dir_all(&crashes).unwrap();
                let p = crashes.join(format!("{}-{execs}", kind.replace('.', "-")));
                std::fs::write(&p, &input).unwrap();
                panic!("{kind}: a mutated input panicked; saved to {}", p.display());
            }
        }
        out.push((kind, execs));
    }
    let _ = std::panic::take_hook();
    out
}

#[test]
fn readers_and_parsers_survive_mutated_inputs() {
    for (k, n) in fuzz(Duration::from_millis(400), 1) {
        assert!(n > 10, "{k}: only {n} executions");
    }
}

/// The long run of scripts/fuzz.sh: FUZZ_SECONDS per target.
#[test]
#[ignore]
fn fuzz_for_a_fixed_budget() {
    let secs: u64 = std::env::var("FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(60);
    let seed: u64 = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2026);
    for (k, n) in fuzz(Duration::from_secs(secs), seed) {
        println!("fuzz target {k:14} {n:9} executions in {secs} s, no panic");
    }
}
