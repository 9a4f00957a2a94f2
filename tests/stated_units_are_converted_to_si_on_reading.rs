//! A unit a recording states is applied on reading, whatever reader states it (a text file's
//! units row or brackets, an LVM's `Y_Unit_Label`, a WAV's channel comment, a UFF 58's units
//! labels): the samples come out in N, m/s², m/s, m (or V), so H1, mass-normalised shapes and a
//! campaign combining files of different units are right. A unit it cannot convert is refused
//! naming the file, the channel and the units it can. The expected values are the stated
//! numbers times the units' definitions (1 kN = 1000 N, g = 9.806 65 m/s², 1 lbf =
//! 4.448 221 615 260 5 N, 1 in = 0.0254 m).
mod common;
use rotormodal::signal::io::{read, write_wav, Input, ReadOptions, WavFormat};
use rotormodal::signal::{Recording, Role};
use std::path::Path;

const G: f64 = 9.806_65;
const LBF: f64 = 4.448_221_615_260_5;

fn force(k: usize) -> f64 {
    ((0.3 * k as f64).sin() * 1e4).round() / 1e4
}
fn accel(k: usize) -> f64 {
    ((0.1 * k as f64).cos() * 2.0 * 1e4).round() / 1e4
}

fn recording(path: &Path) -> Recording {
    match read(path, &ReadOptions::default()).unwrap_or_else(|e| panic!("{e}")) {
        Input::Time(r) => r,
        Input::Frf(_) => panic!("a recording expected"),
    }
}

/// The force and the response channel of `path`: units and samples as `f_si` and `a_si` of
/// the printed numbers.
fn assert_si(path: &Path, f_si: f64, a_unit: &str, a_si: f64) {
    let rec = recording(path);
    let f = rec.force().expect("a force channel");
    let a = rec.responses().next().expect("a response");
    assert_eq!((f.unit.as_str(), a.unit.as_str()), ("N", a_unit), "{rec:?}");
    for k in 0..64 {
        assert!(
            (f.samples[k] - force(k) * f_si).abs() < 1e-9 * f_si.max(1.0),
            "force {k}"
        );
        assert!(
            (a.samples[k] - accel(k) * a_si).abs() < 1e-9 * a_si.max(1.0),
            "response {k}"
        );
    }
}

fn text(dir: &Path, file: &str, head: &str, delim: &str, decimal: char) -> std::path::PathBuf {
    let mut s = head.to_string();
    for k in 0..64 {
        let row = [k as f64 * 1e-3, force(k), accel(k)]
            .map(|v| format!("{v}").replace('.', &decimal.to_string()));
        s.push_str(&row.join(delim));
        s.push('\n');
    }
    let p = dir.join(file);
    std::fs::write(&p, s).unwrap();
    p
}

#[test]
fn a_units_row_of_kilonewtons_and_g_reads_as_newtons_and_metres_per_second_squared() {
    let d = tempfile::tempdir().unwrap();
    let p = text(
        d.path(),
        "testlab.csv",
        "Time,Force,Acceleration\ns,kN,g\n",
        ",",
        '.',
    );
    assert_si(&p, 1e3, "m/s^2", G);
}

#[test]
fn a_catman_units_row_with_decimal_commas_and_tabs_is_converted_too() {
    let d = tempfile::tempdir().unwrap();
    let p = text(
        d.path(),
        "catman.txt",
        "catman export\nZeit\tKraft\tBeschleunigung\ns\tlbf\tmm/s^2\n",
        "\t",
        ',',
    );
    assert_si(&p, LBF, "m/s^2", 1e-3);
}

#[test]
fn units_in_a_names_brackets_are_converted_velocity_and_displacement_alike() {
    let d = tempfile::tempdir().unwrap();
    let p = text(
        d.path(),
        "b.csv",
        "Time [s];Force [kN];Velocity [in/s]\n",
        ";",
        ',',
    );
    assert_si(&p, 1e3, "m/s", 0.0254);
    let p = text(
        d.path(),
        "c.csv",
        "time (ms),hammer (N),disp (µm)\n",
        ",",
        '.',
    );
    // The printed times k·0.001 are in ms here: steps of 1 µs, a 1 MHz rate.
    let rec = recording(&p);
    assert!(
        (rec.sample_rate_hz - 1e6).abs() < 1.0,
        "{}",
        rec.sample_rate_hz
    );
    let a = rec.responses().next().unwrap();
    assert_eq!(a.unit, "m");
    assert!((a.samples[3] - accel(3) * 1e-6).abs() < 1e-15);
}

#[test]
fn a_unit_that_cannot_be_converted_is_refused_naming_the_file_the_channel_and_the_units_read() {
    let d = tempfile::tempdir().unwrap();
    let p = text(
        d.path(),
        "odd.csv",
        "Time [s],Force [N],Acceleration [furlong/fortnight]\n",
        ",",
        '.',
    );
    let e = read(&p, &ReadOptions::default()).unwrap_err().to_string();
    for part in [
        "odd.csv",
        "Acceleration",
        "furlong/fortnight",
        "kN",
        "m/s^2",
        " g",
    ] {
        assert!(e.contains(part), "`{part}` missing from: {e}");
    }
    let (code, _, stderr) = common::cli(&["peaks", p.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("furlong/fortnight"), "{stderr}");
}

#[test]
fn an_unused_column_may_have_any_unit() {
    let d = tempfile::tempdir().unwrap();
    let mut s = String::from("Time [s],Force [kN],Acceleration [g],Temperature [degC]\n");
    for k in 0..64 {
        s.push_str(&format!(
            "{},{},{},21.5\n",
            k as f64 * 1e-3,
            force(k),
            accel(k)
        ));
    }
    let p = d.path().join("t.csv");
    std::fs::write(&p, s).unwrap();
    let o = ReadOptions {
        response: vec![rotormodal::signal::io::Selector::Name(
            "Acceleration".into(),
        )],
        ..Default::default()
    };
    let Input::Time(rec) = read(&p, &o).unwrap() else {
        panic!()
    };
    assert_eq!(rec.force().unwrap().unit, "N");
    assert_eq!(rec.responses().next().unwrap().unit, "m/s^2");
}

#[test]
fn an_lvm_y_unit_label_in_g_is_applied() {
    let d = tempfile::tempdir().unwrap();
    let mut s = String::from("LabVIEW Measurement\t\nWriter_Version\t0.92\nSeparator\tTab\nMulti_Headings\tNo\nX_Columns\tNo\n***End_of_Header***\t\n\nChannels\t2\t\nSamples\t64\t64\t\nY_Unit_Label\tkN\tg\t\nDelta_X\t0.001\t0.001\t\n***End_of_Header***\t\t\nX_Value\tForce\tAcc\tComment\n");
    for k in 0..64 {
        s.push_str(&format!("\t{}\t{}\n", force(k), accel(k)));
    }
    let p = d.path().join("r.lvm");
    std::fs::write(&p, s).unwrap();
    assert_si(&p, 1e3, "m/s^2", G);
}

#[test]
fn a_wav_channel_comment_in_g_is_applied() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("r.wav");
    let f: Vec<f64> = (0..64).map(force).collect();
    let a: Vec<f64> = (0..64).map(accel).collect();
    write_wav(
        &p,
        1000,
        &[("force", "kN", &f), ("acc", "g", &a)],
        &[2.0, 4.0],
        WavFormat::Int16,
    )
    .unwrap();
    let rec = recording(&p);
    let (fc, ac) = (rec.force().unwrap(), rec.responses().next().unwrap());
    assert_eq!((fc.unit.as_str(), ac.unit.as_str()), ("N", "m/s^2"));
    // 16-bit over full scales of 2 kN and 4 g: steps of 0.061 N and 0.0012 m/s².
    for k in 0..64 {
        assert!((fc.samples[k] - force(k) * 1e3).abs() < 0.061, "{k}");
        assert!((ac.samples[k] - accel(k) * G).abs() < 1.2e-3, "{k}");
    }
    // The clipping check's full scale is converted with the samples: the largest code,
    // 32767/32768 of 2 kN.
    assert!(
        (fc.full_scale.unwrap() - 2e3 * 32767.0 / 32768.0).abs() < 1e-6,
        "{:?}",
        fc.full_scale
    );
}

/// A dataset 58 of 64 evenly spaced points: time data (type 1) or an FRF (type 4, real
/// values stored as complex with Im 0), with the numerator's and denominator's units labels.
fn dataset58(function: u8, node: u32, data_type: u32, num: &str, den: &str, v: &[f64]) -> String {
    let mut s = String::from("    -1\n    58\nid\nNONE\nNONE\nNONE\nNONE\n");
    s.push_str(&format!(
        "{function:>5}{:>10}{:>5}{:>10} {:<10}{node:>10}{:>4} {:<10}{:>10}{:>4}\n",
        1, 0, 0, "NONE", 3, "NONE", 1, 3
    ));
    let ord = if function == 1 { 4 } else { 6 };
    s.push_str(&format!(
        "{ord:>10}{:>10}{:>10}{:>13.5E}{:>13.5E}{:>13.5E}\n",
        v.len(),
        1,
        0.0,
        1e-3,
        0.0
    ));
    let abscissa = if function == 1 { 17 } else { 18 };
    for (t, unit) in [(abscissa, "NONE"), (data_type, num), (13, den), (0, "NONE")] {
        s.push_str(&format!(
            "{t:>10}{:>5}{:>5}{:>5} {:<20} {:<20}\n",
            0, 0, 0, "NONE", unit
        ));
    }
    for x in v {
        if function == 1 {
            s.push_str(&format!("{x:>20.11E}\n"));
        } else {
            s.push_str(&format!("{x:>20.11E}{:>20.11E}\n", 0.0));
        }
    }
    s.push_str("    -1\n");
    s
}

#[test]
fn uff_58_time_data_labelled_kn_and_g_are_converted() {
    let d = tempfile::tempdir().unwrap();
    let f: Vec<f64> = (0..64).map(force).collect();
    let a: Vec<f64> = (0..64).map(accel).collect();
    let p = d.path().join("t.uff");
    std::fs::write(
        &p,
        dataset58(1, 1, 13, "kN", "NONE", &f) + &dataset58(1, 2, 12, "g", "NONE", &a),
    )
    .unwrap();
    assert_si(&p, 1e3, "m/s^2", G);
}

#[test]
fn uff_58_frfs_in_g_per_kilonewton_or_in_a_mm_unit_system_are_read_in_si() {
    let d = tempfile::tempdir().unwrap();
    let h: Vec<f64> = (0..64).map(accel).collect();
    let frf = |file: &str, text: String| {
        let p = d.path().join(file);
        std::fs::write(&p, text).unwrap();
        match read(&p, &ReadOptions::default()).unwrap() {
            Input::Frf(f) => f[0].values.iter().map(|v| v.re).collect::<Vec<f64>>(),
            Input::Time(_) => panic!("FRFs expected"),
        }
    };
    let g_per_kn = frf("g.uff", dataset58(4, 2, 12, "g", "kN", &h));
    // A mm-N unit system (dataset 164: length factor 1000), the labels `NONE`: the
    // acceleration (length exponent 1) is divided by 1000.
    let mm = format!(
        "    -1\n   164\n         5mm (milli newton)          2\n    1.00000000000000000D+03    1.00000000000000000D+00    1.00000000000000000D+00\n    2.73150000000000000D+02\n    -1\n{}",
        dataset58(4, 2, 12, "NONE", "NONE", &h).replacen("   12    0    0", "   12    1    0", 1)
    );
    let mm = frf("mm.uff", mm);
    for k in 0..64 {
        assert!((g_per_kn[k] - h[k] * G / 1e3).abs() < 1e-12, "{k}");
        assert!((mm[k] - h[k] / 1e3).abs() < 1e-12, "{k}");
    }
    let e = read(
        &{
            let p = d.path().join("odd.uff");
            std::fs::write(&p, dataset58(4, 2, 12, "furlong/s^2", "N", &h)).unwrap();
            p
        },
        &ReadOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("odd.uff") && e.contains("furlong/s^2") && e.contains("m/s^2"),
        "{e}"
    );
}

/// The shipped campaign with its CSV recording rewritten in kN and g (the same hit, the
/// numbers divided by 1000 and by g): the campaign's mass-normalised shapes are the model's
/// as with the SI file (within the 1 % of tests/campaign_shapes.rs), so files of different
/// units are combined in one unit.
#[test]
fn a_campaign_mixing_files_in_kilonewtons_and_g_with_si_files_gives_the_models_shapes() {
    let d = tempfile::tempdir().unwrap();
    let rec = common::repo("recordings/exciter");
    let csv = std::fs::read_to_string(rec.join("hit-A.csv")).unwrap();
    let mut out = String::from("Time,Force,Acceleration\ns,kN,g\n");
    for line in csv.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        out.push_str(&format!(
            "{:.9e},{:.12e},{:.12e}\n",
            v[0],
            v[1] / 1e3,
            v[2] / G
        ));
    }
    std::fs::write(d.path().join("hit-A.csv"), out).unwrap();
    let toml = common::shipped_campaign_text("exciter").replace(
        &format!("{}/hit-A.csv", rec.display()),
        &d.path().join("hit-A.csv").display().to_string(),
    );
    let toml = toml.split("[identify]").next().unwrap().to_string();
    let spec = d.path().join("test.toml");
    std::fs::write(&spec, toml).unwrap();
    let r = rotormodal::campaign::run(&spec, false, &mut |_| {}).unwrap();
    let s = r.modal.as_ref().unwrap().shapes.as_ref().unwrap();
    let rotor = common::load("models/exciter.toml", &[]);
    let solver = rotormodal::model::ExactSolver::new(&rotor);
    for (m, f) in s.modes.iter().zip(common::first_modes(&rotor, 5)) {
        let (shape, w) = solver.mode_shape_at_points(f, 600, &s.locations).unwrap();
        let w: Vec<f64> = w.iter().map(|v| v / shape.modal_mass_kg.sqrt()).collect();
        let phi = m
            .mass_normalised
            .as_ref()
            .expect("SI units and a driving point");
        let sign = phi.iter().zip(&w).map(|(a, b)| a * b).sum::<f64>().signum();
        let big = w.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for (a, b) in phi.iter().zip(&w) {
            assert!((sign * a - b).abs() <= 0.01 * big, "{f} Hz: {a} vs {b}");
        }
    }
    let _ = Role::Force;
}

/// A hammer labelled in g (as `ladisk-lvm-impact-3ch` is) is more likely mislabelled than
/// measured in g: its numbers are kept, said, and its FRFs do not count as SI.
#[test]
fn a_force_channel_stated_in_an_acceleration_unit_is_kept_as_it_is_and_said() {
    let d = tempfile::tempdir().unwrap();
    let p = text(
        d.path(),
        "f.csv",
        "Time [s],Force [g],Acceleration [g]\n",
        ",",
        '.',
    );
    let rec = recording(&p);
    let f = rec.force().unwrap();
    assert_eq!(f.unit, "g");
    assert!((f.samples[5] - force(5)).abs() < 1e-12);
    assert!(
        rec.notes
            .iter()
            .any(|n| n.contains("`Force` is stated in g")),
        "{:?}",
        rec.notes
    );
    assert_eq!(rec.responses().next().unwrap().unit, "m/s^2");
}

/// A recording under `header`: 64 samples at 1024 Hz, a force pulse of `peak` at sample 2, a
/// response ramp 0.01 per sample.
fn pulse_and_ramp(header: &str, peak: f64) -> Recording {
    let d = tempfile::tempdir().unwrap();
    let mut s = format!("{header}\n");
    for k in 0..64 {
        let f = if k == 2 { peak } else { 0.0 };
        s.push_str(&format!("{},{f},{}\n", k as f64 / 1024.0, 0.01 * k as f64));
    }
    let p = d.path().join("pulse.csv");
    std::fs::write(&p, s).unwrap();
    recording(&p)
}

#[test]
fn words_in_a_names_brackets_are_part_of_its_name_not_a_unit() {
    let rec = pulse_and_ramp("Time [s],Force [N],Accel (Point 3)", 100.0);
    let a = rec.responses().next().unwrap();
    assert_eq!(a.unit, "", "no unit taken from `(Point 3)`");
    assert_eq!(a.name, "Accel (Point 3)");
    assert!((a.samples[3] - 0.03).abs() < 1e-15, "numbers as they are");
}

#[test]
fn the_last_bracket_group_of_a_name_is_its_unit() {
    let rec = pulse_and_ramp("X-axis (s),Force (Point 1) (kN),Accel (Point 3) (g)", 0.1);
    let a = rec.responses().next().unwrap();
    assert_eq!(a.unit, "m/s^2");
    assert_eq!(a.name, "Accel (Point 3)");
    assert!((a.samples[3] - 0.03 * 9.806_65).abs() < 1e-12);
    let f = rec.force().unwrap();
    assert_eq!(f.unit, "N");
    assert!((f.samples[2] - 100.0).abs() < 1e-9);
}

/// A name's brackets and a units row under it that state different units for one column
/// (`Disp [m]` above `um`: a factor 1e6) are refused naming the column and both units, since
/// either could be the one the numbers are in; two spellings of one unit (`[m/s^2]` above
/// `m/s²`, `[s]` above `sec`) read as that unit.
#[test]
fn a_names_unit_and_a_units_row_that_disagree_are_refused_naming_both() {
    let d = tempfile::tempdir().unwrap();
    let p = text(
        d.path(),
        "clash.csv",
        "Time [s],Force [kN],Accel [g]\ns,N,g\n",
        ",",
        '.',
    );
    let e = read(&p, &ReadOptions::default()).expect_err("two units for one column");
    let m = e.to_string();
    for part in ["clash.csv", "line 2", "`Force`", "`kN`", "`N`"] {
        assert!(m.contains(part), "{part} missing from: {m}");
    }
    let p = text(
        d.path(),
        "same.csv",
        "Time [s],Force [kN],Accel [m/s^2]\nsec,kN,m/s²\n",
        ",",
        '.',
    );
    assert_si(&p, 1e3, "m/s^2", 1.0);
}
