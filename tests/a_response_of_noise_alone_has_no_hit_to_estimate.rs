//! A response-only recording of noise alone (`--force none`: no hammer channel) holds no hit:
//! `peaks` says so of the response, with what it measured, and exits 2 (nothing to estimate);
//! on main it blamed a force channel there is none of ("the force channel shows no distinct
//! hit"). Rule (every seed of five, white Gaussian noise at 2 560 Hz, 8 s): exit 2, the message
//! names the response and says there is nothing to estimate, never a force channel.
mod common;

fn noise_csv(dir: &std::path::Path, seed: u64) -> std::path::PathBuf {
    let mut gauss = common::gaussian(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let fs = 2560.0;
    let mut text = String::from("time_s,acceleration [m/s^2]\n");
    for i in 0..(8.0 * fs) as usize {
        text.push_str(&format!("{:.9e},{:.9e}\n", i as f64 / fs, 0.3 * gauss()));
    }
    let path = dir.join(format!("noise-{seed}.csv"));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn white_noise_without_a_force_channel_is_refused_as_holding_no_hit() {
    let dir = tempfile::tempdir().unwrap();
    for n in 1..=5 {
        let seed = common::seed(n);
        let path = noise_csv(dir.path(), seed);
        let (code, _, err) = common::cli(&["peaks", path.to_str().unwrap(), "--force", "none"]);
        assert_eq!(code, Some(2), "seed {seed}: {err}");
        assert!(
            err.contains("no hit in the response `acceleration`")
                && err.contains("nothing to estimate")
                && err.contains("noise-"),
            "seed {seed}: {err}"
        );
        assert!(!err.contains("force channel"), "seed {seed}: {err}");
    }
}
