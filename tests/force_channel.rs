//! The hammer channel is found in the names DAQ software writes (`AI 1/Hammer`, `Force [N]`,
//! `Hammer_1`), by its samples where the names say nothing (`Ch1`, `Ch2`), and when there is
//! none the user is told that the responses alone are analysed.
mod common;

/// The shipped CSV hammer test under other column names (and delimiter).
fn renamed(dir: &std::path::Path, header: &str, delimiter: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(common::repo("recordings/exciter/hit-A.csv")).unwrap();
    let mut out = format!("{header}\n");
    for l in text.lines().skip(1) {
        out.push_str(&l.replace(',', delimiter));
        out.push('\n');
    }
    let p = dir.join(format!("{}.csv", header.len()));
    std::fs::write(&p, out).unwrap();
    p
}

fn peaks(path: &std::path::Path) -> (String, String) {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .arg("peaks")
        .arg(path)
        .args(["--fmax", "1000"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn hammer_names_inside_longer_names_are_the_force() {
    let dir = tempfile::tempdir().unwrap();
    for (header, d) in [
        ("Time;AI 1/Hammer;AI 2/Accel", ";"),
        ("t,Force [N],Acc [g]", ","),
        ("time,Hammer_1,Accel_1", ","),
    ] {
        let (out, _) = peaks(&renamed(dir.path(), header, d));
        // An H1 of three hits, and the five modes.
        assert!(out.contains("H1], 3 hit(s)"), "{header}: {out}");
        assert!(
            out.contains("103.10") && out.contains("610.8"),
            "{header}: {out}"
        );
    }
}

#[test]
fn an_unnamed_hammer_is_recognised_by_its_pulses_and_said() {
    let dir = tempfile::tempdir().unwrap();
    let (out, err) = peaks(&renamed(dir.path(), "t,Ch1,Ch2", ","));
    assert!(out.contains("[Ch2 H1], 3 hit(s)"), "{out}");
    assert!(err.contains("`Ch1` looks like a hammer"), "{err}");
}

#[test]
fn without_a_force_channel_the_user_is_told_the_responses_alone_are_analysed() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(common::repo("recordings/exciter/hit-A.csv")).unwrap();
    let mut body = String::from("t,Ch1,Ch2\n");
    for l in text.lines().skip(1) {
        let v: Vec<&str> = l.split(',').collect();
        let a: f64 = v[2].parse().unwrap();
        body.push_str(&format!("{},{},{}\n", v[0], a, 0.5 * a));
    }
    let p = dir.path().join("two-accels.csv");
    std::fs::write(&p, body).unwrap();
    let (_, err) = peaks(&p);
    assert!(
        err.contains("no force channel recognised") && err.contains("--force"),
        "{err}"
    );
}

#[test]
fn force_none_declares_an_unnamed_wav_response_only() {
    // The shipped WAV has no names: by default its first channel is the force (H1 of the
    // second). With `--force none` both channels are responses and no FRF is formed.
    let wav = common::repo("recordings/exciter/hit-C.wav");
    let out = |extra: &[&str]| {
        let o = assert_cmd::Command::cargo_bin("rotormodal")
            .unwrap()
            .arg("peaks")
            .arg(&wav)
            .args(["--fmax", "1000", "--format", "json"])
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let kinds = |v: &serde_json::Value| -> Vec<String> {
        v["recordings"][0]["channels"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["kind"].as_str().unwrap_or_default().to_string())
            .collect()
    };
    let default = out(&[]);
    assert_eq!(kinds(&default).len(), 1, "{default}");
    assert!(kinds(&default)[0].contains("H1"), "{default}");
    for spelling in ["none", "NONE"] {
        let v = out(&["--force", spelling]);
        let k = kinds(&v);
        assert_eq!(k.len(), 2, "two responses: {v}");
        assert!(k.iter().all(|k| !k.contains("H1")), "{k:?}");
    }
}
