//! Issue 28's station-mass case: a 40 kg mass on the exciter's shaft, identified from five
//! hits at 40 dB with the campaign's default objective (frequencies and shapes, the shape
//! weight estimated from the residuals): the shapes must not make the well-determined mass
//! worse than the frequencies alone (the truth within the reported standard error's reach,
//! and no larger standard error unless the report says why).
mod common;

const POINTS: &[(&str, f64)] = &[
    ("A", 0.02),
    ("B", 0.8),
    ("C", 1.57),
    ("D", 2.3),
    ("E", 3.12),
];

fn with_mass(dir: &std::path::Path, kg: f64) -> std::path::PathBuf {
    let text = std::fs::read_to_string(common::repo("models/exciter.toml")).unwrap()
        + &format!("\n[[stations]]\nname = \"disk\"\nposition = 2500\nmass = {kg}\n");
    let p = dir.join(format!("mass-{kg}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

/// One draw: the identified mass, its standard error, the frequencies' alone, and whether the
/// report says that the shapes raise the standard error.
fn one_draw(draw: u64) -> (f64, f64, f64, bool) {
    let dir = tempfile::tempdir().unwrap();
    let truth = with_mass(dir.path(), 40.0);
    let model = with_mass(dir.path(), 30.0);
    let mut text = format!("rotor = \"{}\"\n[points]\n", model.display());
    for (n, x) in POINTS {
        text.push_str(&format!("{n} = {x}\n"));
    }
    text.push_str("[signal]\nfmax = 1000.0\n");
    for (k, (n, x)) in POINTS.iter().enumerate() {
        let out = dir.path().join(format!("hit-{n}.wav"));
        let (code, _, err) = common::cli(&[
            "synth",
            truth.to_str().unwrap(),
            "--hit",
            &x.to_string(),
            "--response",
            "3.12",
            "--modes",
            "5",
            "--noise-db",
            "40",
            "--seed",
            &common::seed(500 + 10 * draw + k as u64).to_string(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, Some(0), "{err}");
        text.push_str(&format!(
            "[[recordings]]\nfile = \"hit-{n}.wav\"\nhit = \"{n}\"\nresponse = \"E\"\n"
        ));
    }
    text.push_str("[identify]\nfree = [\"stations.disk.mass\"]\nstarts = 2\n");
    let campaign = dir.path().join("test.toml");
    std::fs::write(&campaign, text).unwrap();
    let out = dir.path().join("out");
    let v = common::cli_json(&[
        "run",
        campaign.to_str().unwrap(),
        "--format",
        "json",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    let id = &v["identification"];
    let m = id["parameters"]["stations.disk.mass"].as_f64().unwrap();
    let se = id["standard_errors"]["stations.disk.mass"]
        .as_f64()
        .unwrap();
    let se_f = id["frequencies_only"]["standard_errors"]["stations.disk.mass"]
        .as_f64()
        .unwrap();
    let said = id["warnings"]
        .to_string()
        .contains("raises the standard error");
    (m, se, se_f, said)
}

/// Over ten noise draws. Rules: the truth within 2 se in at least 8 of 10 draws (P ≈ 0.99 for
/// a correct se; the "within 1 se" is a 68 % statement that one draw cannot test), and
/// in every draw a standard error no larger than the frequencies' alone, or the report says why.
/// Measured at seed offsets 0, 7 and 1000: 8 of 10 each, median |error|/se 0.92–1.27 where a
/// correct se gives 0.67, so the reported se is too small by about 1.5–2× with shapes in the
/// objective (issue 28's open item: the shape weight does not yet follow the measured
/// uncertainties). This test guards the coverage; it does not validate the se.
#[test]
fn a_40_kg_station_mass_comes_back_within_its_standard_errors_with_shapes_in_the_objective() {
    let mut covered = 0;
    let mut errors_in_se = Vec::new();
    for draw in 0..10 {
        let (m, se, se_f, said) = one_draw(draw);
        println!("draw {draw}: mass {m:.3} ± {se:.3} kg (frequencies alone ± {se_f:.3})");
        covered += usize::from((m - 40.0).abs() <= 2.0 * se);
        errors_in_se.push((m - 40.0).abs() / se);
        assert!(se <= se_f || said, "draw {draw}: {se} vs {se_f}");
    }
    errors_in_se.sort_by(f64::total_cmp);
    println!(
        "|error|/se over 10 draws: median {:.2}, max {:.2}; within 2 se in {covered} of 10",
        errors_in_se[5], errors_in_se[9]
    );
    assert!(covered >= 8, "within 2 se in {covered} of 10");
}
