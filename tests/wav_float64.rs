//! A valid 64-bit IEEE float WAV (hound refuses it: "bits per sample is not 32") is read, and
//! gives the modes of the same samples as CSV.
mod common;

fn wav64(channels: &[Vec<f64>], rate: u32) -> Vec<u8> {
    let n = channels.len() as u16;
    let frames = channels[0].len();
    let data_len = (frames * channels.len() * 8) as u32;
    let mut b = Vec::new();
    b.extend(b"RIFF");
    b.extend((36 + data_len).to_le_bytes());
    b.extend(b"WAVEfmt ");
    b.extend(16u32.to_le_bytes());
    b.extend(3u16.to_le_bytes()); // IEEE float
    b.extend(n.to_le_bytes());
    b.extend(rate.to_le_bytes());
    b.extend((rate * 8 * n as u32).to_le_bytes());
    b.extend((8 * n).to_le_bytes());
    b.extend(64u16.to_le_bytes());
    b.extend(b"data");
    b.extend(data_len.to_le_bytes());
    for k in 0..frames {
        for c in channels {
            b.extend(c[k].to_le_bytes());
        }
    }
    b
}

fn frequencies(path: &std::path::Path) -> Vec<f64> {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(path)
        .args(["--fmax", "1000", "--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn a_64_bit_float_wav_is_read_and_gives_the_csv_modes() {
    let csv = common::repo("recordings/exciter/hit-A.csv");
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let force: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    let accel: Vec<f64> = rows.iter().map(|r| r[2]).collect();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hit-A-f64.wav");
    std::fs::write(&path, wav64(&[force, accel], 2560)).unwrap();
    // An unnamed WAV: the first channel is the force (as for every WAV without our comment).
    let a = frequencies(&path);
    let b = frequencies(&csv);
    assert_eq!(a.len(), 5);
    for (x, y) in a.iter().zip(&b) {
        // Same samples; the CSV's rate comes from its 10-digit time column.
        assert!(common::rel(*x, *y) < 1e-8, "{x} vs {y}");
    }
}
