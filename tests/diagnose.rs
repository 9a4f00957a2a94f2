//! `rotormodal diagnose`: synthetic campaigns at 40 dB made by `synth` from the exciter model
//! with Table 2's frequencies, three hits at A, B, C each, the first mode moved by a known
//! amount; their shifts, significance and angle trends; parameters identified in each.
mod common;
use std::path::{Path, PathBuf};

const TABLE2: [f64; 5] = [103.1, 173.4, 232.8, 389.1, 610.9];

/// A campaign in `dir`: mode 1 at `TABLE2[0] · (1 + shift)`, `extra` lines after `[signal]`
/// (a condition, an `[identify]`), `sets` on the model the recordings come from.
fn campaign(dir: &Path, shift: f64, seed: u64, extra: &str, sets: &[&str]) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let rotor = common::repo("models/exciter.toml").display().to_string();
    let mut f = TABLE2;
    f[0] *= 1.0 + shift;
    let freqs: Vec<String> = f.iter().map(|x| format!("{x:.6}")).collect();
    let mut text = format!(
        "rotor = \"{rotor}\"\n{extra}\n[points]\nA = 0.02\nB = 1.57\nC = 3.12\n[signal]\nfmax = 1000.0\n"
    );
    for (k, (n, x)) in [("A", "0.02"), ("B", "1.57"), ("C", "3.12")]
        .iter()
        .enumerate()
    {
        let out = dir.join(format!("hit-{n}.wav"));
        let mut args: Vec<String> = [
            "synth",
            &rotor,
            "--hit",
            x,
            "--response",
            "3.12",
            "--noise-db",
            "40",
            "--seed",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        args.push((seed + k as u64).to_string());
        args.extend(["--out".into(), out.display().to_string()]);
        if sets.is_empty() {
            args.extend(["--frequencies".into(), freqs.join(",")]);
        } else {
            args.extend(["--modes".into(), "5".into()]);
        }
        for s in sets {
            args.extend(["--set".into(), s.to_string()]);
        }
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, _, err) = common::cli(&refs);
        assert_eq!(code, Some(0), "{err}");
        text.push_str(&format!(
            "[[recordings]]\nfile = \"hit-{n}.wav\"\nhit = \"{n}\"\nresponse = \"C\"\n"
        ));
    }
    // `extra` may hold a table ([identify]): keep it last.
    let (head, table) = text.split_once("\n[points]").unwrap();
    let (cond, ident) = match head.split_once("[identify]") {
        Some((a, b)) => (a.to_string(), format!("[identify]{b}")),
        None => (head.to_string(), String::new()),
    };
    let text = format!("{cond}\n[points]{table}\n{ident}\n");
    let p = dir.join("test.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn diagnose(args: &[&Path]) -> serde_json::Value {
    let mut a: Vec<String> = vec!["diagnose".into()];
    a.extend(args.iter().map(|p| p.display().to_string()));
    a.extend(["--format".into(), "json".into(), "--quiet".into()]);
    let refs: Vec<&str> = a.iter().map(String::as_str).collect();
    common::cli_json(&refs)
}

/// Fig. 9's 1.5 % drop over ten noise draws (seeds through `common::seed`), against one
/// baseline; an unchanged repeat and a 0.05 % drop beside them.
///
/// Rules: a 1.5 % drop against an uncertainty below 0.3 % is more than 10 of its standard
/// uncertainties, so it is significant in every draw; the 95 % interval covers the truth in
/// at least 8 of 10 draws (P(≤ 7 of 10) ≈ 0.012 for a correct interval).
///
/// A 0.05 % drop lies about 1.6 of its standard uncertainties (0.03 %, mostly the default
/// test-to-test repeatability) from zero, so whether it is called significant is a coin
/// weighted about 1 : 2 (called in one draw at seed offset 2718: −0.069 ± 0.060 %, a right
/// call). What must hold is that its interval tells the truth: it covers −0.05 % in at least
/// 2 of 3 draws (P(≤ 1 of 3) ≈ 0.007 for a correct 95 % interval); the calls are printed.
#[test]
fn a_one_and_a_half_percent_drop_is_significant_and_a_twentieth_of_a_percent_within_its_interval() {
    let dir = tempfile::tempdir().unwrap();
    let base = campaign(&dir.path().join("base"), 0.0, common::seed(10), "", &[]);
    let same = campaign(&dir.path().join("same"), 0.0, common::seed(20), "", &[]);
    let smalls: Vec<PathBuf> = (0..3)
        .map(|n| {
            let d = dir.path().join(format!("small-{n}"));
            campaign(&d, -0.0005, common::seed(40 + n), "", &[])
        })
        .collect();
    let drops: Vec<PathBuf> = (0..10)
        .map(|n| {
            let d = dir.path().join(format!("drop-{n}"));
            campaign(&d, -0.015, common::seed(100 + 10 * n), "", &[])
        })
        .collect();
    let mut args: Vec<&Path> = vec![&base, &same];
    args.extend(smalls.iter().map(PathBuf::as_path));
    args.extend(drops.iter().map(PathBuf::as_path));
    let v = diagnose(&args);
    let c = v["campaigns"].as_array().unwrap();
    // New noise only: no mode moves significantly.
    assert!(c[0]["shifts"]
        .as_array()
        .unwrap()
        .iter()
        .all(|s| s["significant"] == false));
    // 0.05 %: at the edge of what three hits at 40 dB and the repeatability resolve.
    let small: Vec<(f64, f64, bool)> = c[1..4]
        .iter()
        .map(|d| {
            let s = &d["shifts"][0];
            let shift = s["shift_pct"].as_f64().unwrap();
            let u = s["uncertainty_pct"].as_f64().unwrap();
            (shift, u, s["significant"] == true)
        })
        .collect();
    let small_covered = small
        .iter()
        .filter(|(shift, u, _)| (shift + 0.05).abs() < *u)
        .count();
    println!(
        "0.05 % drop over 3 seeds: covered in {small_covered}, called significant in {} (shift, 95 % half-width, called): {small:?}",
        small.iter().filter(|x| x.2).count()
    );
    assert!(
        small_covered >= 2,
        "0.05 % covered in {small_covered} of 3: {small:?}"
    );
    let mut covered = 0;
    let mut figures = Vec::new();
    for d in &c[4..] {
        let s = &d["shifts"][0];
        assert_eq!(s["significant"], true, "{s}");
        let shift = s["shift_pct"].as_f64().unwrap();
        let u = s["uncertainty_pct"].as_f64().unwrap();
        covered += usize::from((shift + 1.5).abs() < u);
        figures.push((shift, u));
        // The other modes unchanged in every draw.
        assert!(d["shifts"].as_array().unwrap()[1..]
            .iter()
            .all(|s| s["significant"] == false));
        for key in [
            "baseline_hz",
            "hz",
            "shift_pct",
            "uncertainty_pct",
            "significant",
        ] {
            assert!(!s[key].is_null(), "{key}");
        }
    }
    figures.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!(
        "1.5 % drop over 10 seeds: shift median {:.3} % (range {:.3} to {:.3}), interval half-width median {:.3} %; covered in {covered} of 10",
        figures[5].0, figures[0].0, figures[9].0, {
            let mut u: Vec<f64> = figures.iter().map(|x| x.1).collect();
            u.sort_by(f64::total_cmp);
            u[5]
        }
    );
    assert!(covered >= 8, "covered in {covered} of 10: {figures:?}");
    // The interval is tight in most draws (median 0.07 %); a draw whose estimator spread
    // across orders is large widens it (0.39 % seen once in ten), so the rule is a rate.
    let tight = figures.iter().filter(|x| x.1 < 0.3).count();
    assert!(
        tight >= 8,
        "intervals below 0.3 % in {tight} of 10: {figures:?}"
    );
    // The top level is the first campaign's; the verdict comes first in the text.
    assert_eq!(v["shifts"], c[0]["shifts"]);
    let verdict = v["verdict"].to_string();
    assert!(verdict.contains("mode 1 dropped 1."), "{verdict}");
}

#[test]
fn a_shift_that_moves_with_the_angle_is_told_apart_from_a_uniform_one() {
    let dir = tempfile::tempdir().unwrap();
    let base = campaign(&dir.path().join("base"), 0.0, 10, "", &[]);
    let at = |name: &str, angle: u32, shift: f64, seed: u64| {
        campaign(
            &dir.path().join(name),
            shift,
            seed,
            &format!("condition = {{ angle_deg = {angle} }}"),
            &[],
        )
    };
    // A crack that opens with the angle: 0.5, 1.5, 2.5 %; a loose joint: 1.5 % at each.
    let crack = [
        at("c0", 0, -0.005, 50),
        at("c90", 90, -0.015, 60),
        at("c180", 180, -0.025, 70),
    ];
    let v = diagnose(&[&base, &crack[0], &crack[1], &crack[2]]);
    let t = &v["angle_trends"][0];
    assert_eq!(t["mode"], 1);
    assert_eq!(t["direction_dependent"], true, "{t}");
    let loose = [
        at("l0", 0, -0.015, 80),
        at("l90", 90, -0.015, 90),
        at("l180", 180, -0.015, 100),
    ];
    let v = diagnose(&[&base, &loose[0], &loose[1], &loose[2]]);
    let t = &v["angle_trends"][0];
    assert_eq!(t["direction_dependent"], false, "{t}");
    assert!(
        (t["mean_shift_pct"].as_f64().unwrap() + 1.5).abs() < 0.1,
        "{t}"
    );
}

#[test]
fn an_identified_parameter_change_is_reported_as_a_ratio_with_its_standard_error() {
    let dir = tempfile::tempdir().unwrap();
    let ident = "[identify]\nfree = [\"sleeves.armature.contact.k_w\"]\nstarts = 1";
    let base = campaign(&dir.path().join("base"), 0.0, 10, ident, &["name=x"]);
    let after = campaign(
        &dir.path().join("after"),
        0.0,
        20,
        ident,
        &["sleeves.armature.contact.k_w=289378554.5"],
    );
    let v = diagnose(&[&base, &after]);
    let p = &v["parameters"][0];
    assert_eq!(p["path"], "sleeves.armature.contact.k_w");
    let ratio = p["ratio"].as_f64().unwrap();
    let se = p["ratio_se"].as_f64().unwrap();
    // The recordings' model had k_w at 70 % of the file's.
    assert!(
        (ratio - 0.7).abs() < 3.0 * se.max(0.002) && se < 0.05,
        "{ratio} ± {se}"
    );
}

#[test]
fn diagnose_refuses_a_bad_confidence_and_a_missing_campaign_with_exit_2() {
    let base = common::repo("recordings/exciter/test.toml");
    let b = base.to_str().unwrap();
    let (code, _, err) = common::cli(&["diagnose", b, b, "--confidence", "1.5"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--confidence"), "{err}");
    let (code, _, err) = common::cli(&["diagnose", b, "/nonexistent/test.toml"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("/nonexistent/test.toml"), "{err}");
    // A misspelt sleeve: the path named, the nearest sleeve suggested (was a message that
    // began "`set`").
    let (code, _, err) = common::cli(&["diagnose", b, b, "--locate", "sleeves.armatur.contact"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("sleeves.armatur.contact")
            && err.contains("did you mean `armature`")
            && !err.contains("`set`"),
        "{err}"
    );
}

#[test]
fn the_shipped_pair_writes_a_report_folder_with_the_verdict_first() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let (code, _, err) = common::cli(&[
        "diagnose",
        common::repo("recordings/exciter/test.toml")
            .to_str()
            .unwrap(),
        common::repo("recordings/exciter-loosened/test.toml")
            .to_str()
            .unwrap(),
        "--locate",
        "sleeves.armature.contact",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    for f in [
        "report.html",
        "report.md",
        "report.json",
        "frfs.svg",
        "shifts.svg",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let verdict = html.find("Verdict").unwrap();
    assert!(verdict < html.find("shifts (paired by").unwrap());
    assert!(html.contains("contact zone 3 of 5 (contact.2"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(v["zones"][2]["changed"], true);
}
