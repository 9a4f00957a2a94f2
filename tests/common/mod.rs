#![allow(dead_code)]
pub mod campaign;
pub mod random;
use rotormodal::model::{ExactSolver, Rotor, SearchLimit};
use std::path::PathBuf;

/// The exciter's four identified unknowns (paper Table 5), as dotted paths.
pub const EXCITER_FREE: [&str; 4] = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
];

pub fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

pub fn load(path: &str, sets: &[(&str, f64)]) -> Rotor {
    let sets: Vec<(String, String)> = sets
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    Rotor::from_file(&repo(path), &sets).expect("shipped model loads")
}

pub fn first_modes(rotor: &Rotor, n: usize) -> Vec<f64> {
    let f = ExactSolver::new(rotor)
        .natural_frequencies(SearchLimit::Count {
            count: n,
            fmax_hz: None,
        })
        .expect("solve");
    assert_eq!(f.frequencies_hz.len(), n, "found fewer modes than asked");
    f.frequencies_hz
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A uniform steel beam as a rotor file.
pub fn uniform_beam(length_m: f64, d_m: f64, left: &str, right: &str, theory: &str) -> Rotor {
    Rotor::from_toml_str(&format!(
        r#"
name = "uniform"
{theory}
[materials.steel]
youngs_modulus = 210e9
density = 7800
poisson_ratio = 0.3
[shaft]
material = "steel"
sections = [ {{ length = {length_m}, outer_diameter = {d_m} }} ]
left = "{left}"
right = "{right}"
"#
    ))
    .expect("valid uniform beam")
}

/// A disk (mass `m`, inertias `id`, `ip`) at mid-span of a pinned-pinned, nearly massless
/// (density 1e-9 of steel), Euler–Bernoulli steel shaft 1 m long and 50 mm across, the
/// Jeffcott-like case: returns the rotor and the shaft's stiffnesses at mid-span against
/// deflection k_t = 48EI/L³ and against rotation k_θ = 12EI/L.
pub fn disk_on_massless_shaft(m: f64, id: f64, ip: f64) -> (Rotor, f64, f64) {
    let (l, d): (f64, f64) = (1.0, 0.05);
    let rotor = Rotor::from_toml_str(&format!(
        r#"
name = "jeffcott"
[theory]
shear_deformation = false
rotary_inertia = false
[materials.steel]
youngs_modulus = 210e9
density = 7.8e-6
poisson_ratio = 0.3
[shaft]
material = "steel"
sections = [ {{ length = {l}, outer_diameter = {d} }} ]
left = "pinned"
right = "pinned"
[[stations]]
position = 0.5
mass = {m}
diametral_inertia = {id}
polar_inertia = {ip}
"#
    ))
    .expect("valid Jeffcott rotor");
    let ei = 210e9 * std::f64::consts::PI * d.powi(4) / 64.0;
    (rotor, 48.0 * ei / l.powi(3), 12.0 * ei / l)
}

/// Runs the binary from the repository root; (exit code, stdout, stderr).
pub fn cli(args: &[&str]) -> (Option<i32>, Vec<u8>, String) {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .args(args)
        .current_dir(repo(""))
        .output()
        .unwrap();
    (
        out.status.code(),
        out.stdout,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs the binary, expects success and parses its stdout as JSON.
pub fn cli_json(args: &[&str]) -> serde_json::Value {
    let (code, stdout, stderr) = cli(args);
    assert_eq!(code, Some(0), "{stderr}");
    serde_json::from_slice(&stdout).unwrap()
}

/// `rotor` with its parts edited by `f` and validated again.
#[allow(dead_code)]
pub fn edited(rotor: &Rotor, f: impl FnOnce(&mut rotormodal::model::RotorParts)) -> Rotor {
    let mut parts = rotor.clone().into_parts();
    f(&mut parts);
    Rotor::from_parts(parts).expect("the edited rotor is valid")
}

/// Seeded standard-normal samples (xorshift64 and Box–Muller): reproducible noise for tests.
/// `state` must not be 0.
#[allow(dead_code)]
pub fn gaussian(mut state: u64) -> impl FnMut() -> f64 {
    move || {
        let mut u = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (a, b) = (u().max(1e-300), u());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

/// The suite's seed `n` shifted by `ROTORMODAL_SEED_OFFSET` (0 when unset), so anyone can
/// rerun every stochastic test on fresh draws: `ROTORMODAL_SEED_OFFSET=1000 cargo test`.
/// Never 0 (the xorshift generators need a non-zero state).
#[allow(dead_code)]
pub fn seed(n: u64) -> u64 {
    let offset = match std::env::var("ROTORMODAL_SEED_OFFSET") {
        Ok(v) => v
            .trim()
            .parse::<u64>()
            .unwrap_or_else(|_| panic!("ROTORMODAL_SEED_OFFSET: expected an integer, found `{v}`")),
        Err(_) => 0,
    };
    match n.wrapping_add(offset) {
        0 => 1,
        s => s,
    }
}

/// A file of `../shared/data/realworld/`. Where it is absent the test fails (CI always has
/// `../shared`), unless `ROTORMODAL_SKIP_REAL_DATA=1` says explicitly that real-data checks
/// may be skipped: then `None`, with a notice that nothing was checked.
#[allow(dead_code)]
pub fn realworld(rel: &str) -> Option<PathBuf> {
    let p = repo("../shared/data/realworld").join(rel);
    if p.exists() {
        return Some(p);
    }
    if std::env::var("ROTORMODAL_SKIP_REAL_DATA").is_ok_and(|v| v == "1") {
        eprintln!(
            "notice: {} is absent and ROTORMODAL_SKIP_REAL_DATA=1: this test checked nothing",
            p.display()
        );
        None
    } else {
        panic!(
            "{} is absent: real-data tests need ../shared/data/realworld \
             (set ROTORMODAL_SKIP_REAL_DATA=1 to skip them explicitly)",
            p.display()
        )
    }
}

/// Whether one of `found` lies within `tol` of `f`.
pub fn near(found: &[f64], f: f64, tol: f64) -> bool {
    found.iter().any(|g| (g - f).abs() <= tol)
}

/// A JSON array of numbers.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .expect("a JSON array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// A simulated hammer test: `hits` hits `spacing_s` apart from 0.5 s, half-sine pulses of
/// `pulse_s` and 500 N, no noise of its own (the tests add theirs per channel).
pub fn hammer_test(
    sample_rate_hz: f64,
    hits: usize,
    spacing_s: f64,
    pulse_s: f64,
    seed: u64,
) -> rotormodal::synth::HammerTest {
    rotormodal::synth::HammerTest {
        sample_rate_hz,
        duration_s: 0.5 + spacing_s * hits as f64,
        hit_times_s: (0..hits).map(|k| 0.5 + spacing_s * k as f64).collect(),
        pulse_s,
        peak_force_n: 500.0,
        double_hit: None,
        clip_fraction: None,
        noise_db: None,
        seed,
    }
}

/// Gaussian noise `db` below the peak of `x` added to it (none for `None`), as
/// `synth --noise-db`.
pub fn add_noise(x: &mut [f64], db: Option<f64>, gauss: &mut impl FnMut() -> f64) {
    if let Some(db) = db {
        let peak = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let s = peak * 10f64.powf(-db / 20.0);
        x.iter_mut().for_each(|v| *v += s * gauss());
    }
}

/// The text of `recordings/{folder}/test.toml` with its recordings and rotor file as absolute
/// paths, so that a copy written anywhere runs.
pub fn shipped_campaign_text(folder: &str) -> String {
    let rec = repo(&format!("recordings/{folder}"));
    std::fs::read_to_string(rec.join("test.toml"))
        .expect("shipped campaign")
        .replace(
            "\"../../models/",
            &format!("\"{}/", repo("models").display()),
        )
        .replace("file = \"", &format!("file = \"{}/", rec.display()))
}
pub mod complex;
pub mod roving;

/// The exciter on damped bearings the run-up identification tests use.
pub const EXCITER_BEARINGS: &str = "models/exciter-bearings.toml";

/// Bearing damping for [`EXCITER_BEARINGS`] (its file has none: an undamped critical has no
/// finite peak).
pub const BEARING_DAMPING: [&str; 4] =
    ["--set", "stations.0.c_w=3e6", "--set", "stations.1.c_w=3e6"];

/// `synth` arguments of the exciter's 3600 → 600 rpm coast-down over 24 s at 5 120 Hz, the
/// unbalance 0.002 kg m at the armature's middle, probes at both bearings, 40 dB, noise seed
/// `seed`, written to `out` (no damping: add [`BEARING_DAMPING`]).
pub fn exciter_coastdown<'a>(seed: &'a str, out: &'a str) -> Vec<&'a str> {
    vec![
        "synth",
        EXCITER_BEARINGS,
        "--runup",
        "--rpm",
        "3600:600",
        "--duration",
        "24",
        "--fs",
        "5120",
        "--unbalance",
        "2.2105:0.002:30",
        "--probe-at",
        "0.377,2.95",
        "--noise-db",
        "40",
        "--seed",
        seed,
        "--out",
        out,
    ]
}

/// `runup FILE --rotor EXCITER_BEARINGS --against --unbalance 2.2105 --format json` (the
/// coast-down's unbalance station) with its bearings damped ([`BEARING_DAMPING`]) and
/// `extra`, as JSON.
pub fn exciter_runup_against(file: &str, extra: &[&str]) -> serde_json::Value {
    let mut a = vec![
        "runup",
        file,
        "--rotor",
        EXCITER_BEARINGS,
        "--against",
        "--unbalance",
        "2.2105",
        "--format",
        "json",
    ];
    a.extend(BEARING_DAMPING);
    a.extend(extra);
    cli_json(&a)
}

/// Two WAV recordings the same but for the last digits of the full-scale factors in their
/// `rotormodal-channels:` comment: the same bytes outside the numbers of that comment, and
/// each number within 1e-12 relative. The samples are rounded to 16 bits, the scale factor
/// (the model's peak response) is a float whose last digits follow the order of the model's
/// floating-point operations (the coupled zone's closed form moved it by 5e-14).
#[allow(dead_code)]
pub fn assert_same_wav(made: &[u8], shipped: &[u8]) {
    fn split(b: &[u8]) -> (Vec<u8>, Vec<f64>) {
        // Every `*NUMBER` in the comment replaced by `*`, the numbers listed.
        let tag = b"rotormodal-channels:";
        let Some(at) = b.windows(tag.len()).position(|w| w == tag) else {
            return (b.to_vec(), Vec::new());
        };
        let (mut rest, mut numbers) = (b[..at].to_vec(), Vec::new());
        let mut i = at;
        while i < b.len() {
            rest.push(b[i]);
            if b[i] == b'*' {
                let j = (i + 1..b.len())
                    .find(|&j| !(b[j].is_ascii_digit() || b"+-.eE".contains(&b[j])))
                    .unwrap_or(b.len());
                let s = std::str::from_utf8(&b[i + 1..j]).expect("ASCII");
                numbers.push(s.parse::<f64>().expect("a scale factor"));
                i = j;
                continue;
            }
            i += 1;
        }
        (rest, numbers)
    }
    assert_eq!(made.len(), shipped.len(), "lengths differ");
    let (a, x) = split(made);
    let (b, y) = split(shipped);
    // Equal lengths and equal bytes outside the numbers: the chunk sizes agree too.
    assert!(a == b, "the recordings differ outside their scale factors");
    assert_eq!(x.len(), y.len(), "scale factors: {x:?} against {y:?}");
    for (p, q) in x.iter().zip(&y) {
        assert!((p / q - 1.0).abs() < 1e-12, "scale factor {p} against {q}");
    }
}

/// Run-up options for a once-per-revolution keyphasor's pulses, order 1 tracked, the
/// critical-speed defaults, no probe pair.
pub fn once_per_rev_order_1() -> rotormodal::order::RunupOptions {
    use rotormodal::order::{CriticalOptions, TachKind, TachOptions, TrackOptions};
    rotormodal::order::RunupOptions {
        tach: TachOptions {
            pulses_per_rev: 1,
            kind: TachKind::Pulses,
        },
        track: TrackOptions {
            orders: vec![1.0],
            ..TrackOptions::default()
        },
        critical: CriticalOptions::default(),
        probes: None,
    }
}

/// A smooth (raised-cosine) 0–5 V keyphasor thresholded at half height: vertical edges on
/// samples, as a square-pulse tachometer records them.
pub fn squared(keyphasor: &[f64]) -> Vec<f64> {
    keyphasor
        .iter()
        .map(|&v| if v > 2.5 { 5.0 } else { 0.0 })
        .collect()
}
