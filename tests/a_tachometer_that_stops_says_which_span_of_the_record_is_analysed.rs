//! A tachometer that stops part-way (a keyphasor whose pulses end, an rpm channel that drops
//! to 0) leaves the rest of the record without a speed: `runup` says which span it analysed
//! and how much it left out, in a warning, the heading and the JSON (`tach.analysed_s`,
//! `tach.left_out_s`), never silently (the trial: 60 % of a record, with its critical,
//! ignored with exit 0 and no note).
mod common;
use num_complex::Complex64;
use rotormodal::synth::{simulate_runup, Runup};
use std::io::Write;

fn write(path: &std::path::Path, tach_name: &str, tach: &[f64], x: &[f64], fs: f64) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    writeln!(f, "time,{tach_name},x@0.5 [um]").unwrap();
    for i in 0..tach.len() {
        writeln!(f, "{:.7},{:.4},{:.6e}", i as f64 / fs, tach[i], 1e6 * x[i]).unwrap();
    }
}

#[test]
fn a_keyphasor_that_stops_and_an_rpm_channel_that_drops_to_zero_are_said_to_leave_the_rest_out() {
    let r = Runup {
        start_rpm: 3600.0,
        end_rpm: 600.0,
        duration_s: 20.0,
        sample_rate_hz: 2560.0,
        pulses_per_rev: 1,
        missing_pulses: vec![],
        doubled_pulses: vec![],
        noise_db: Some(40.0),
        seed: common::seed(80),
    };
    let h = |w: f64| {
        let q = w * 30.0 / std::f64::consts::PI / 2000.0;
        1e-4 * Complex64::new(q * q, 0.0) / Complex64::new(1.0 - q * q, 0.04 * q)
    };
    let s = simulate_runup(&r, &[&h]);
    let fs = r.sample_rate_hz;
    let stop = |t_stop: f64, v: &[f64]| -> Vec<f64> {
        v.iter()
            .enumerate()
            .map(|(i, &x)| if i as f64 / fs > t_stop { 0.0 } else { x })
            .collect()
    };
    let rpm: Vec<f64> = (0..r.len())
        .map(|i| r.speed_rad_s(i as f64 / fs) * 30.0 / std::f64::consts::PI)
        .collect();
    let d = tempfile::tempdir().unwrap();
    for (name, tach, t_stop) in [
        ("keyphasor", stop(8.0, &s.keyphasor), 8.0),
        ("rpm", stop(15.0, &rpm), 15.0),
    ] {
        let path = d.path().join(format!("{name}.csv"));
        write(&path, name, &tach, &s.channels[0], fs);
        let (code, out, stderr) =
            common::cli(&["runup", path.to_str().unwrap(), "--format", "json"]);
        assert_eq!(code, Some(0), "{stderr}");
        assert!(stderr.contains("not analysed"), "{name}: {stderr}");
        let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
        let tach = &v["runups"][0]["tach"];
        let left = tach["left_out_s"][1].as_f64().unwrap();
        // Left out: from the last edge (within a revolution, 0.03 s at 2000+ rpm) to the end.
        assert!((left - (20.0 - t_stop)).abs() < 0.1, "{name}: {tach}");
        assert!(tach["left_out_s"][0].as_f64().unwrap() == 0.0, "{tach}");
        let (_, text, _) = common::cli(&["runup", path.to_str().unwrap()]);
        assert!(
            String::from_utf8_lossy(&text).contains("not analysed"),
            "{name}"
        );
    }
}
