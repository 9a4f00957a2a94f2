//! `run --out DIR --runup 'ARGS'`: the report gets a run-up section with the critical-speed
//! table and the figures (Bode, polar, order map, whirl, Campbell with the measured critical
//! speeds), in report.html (inline SVG) and report.md (files under DIR/runup/).
mod common;
use common::cli;

#[test]
fn the_run_report_has_a_runup_section_with_its_figures_and_critical_speed_table() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let o = out.display().to_string();
    let runup = "recordings/exciter-runup/coastdown.wav --probes x@2.95,y@2.95 --operating-rpm 3000 --rotor models/exciter-bearings.toml --set stations.0.c_w=3e6 --set stations.1.c_w=3e6 --against --unbalance 2.2105";
    let (code, _, err) = cli(&[
        "run",
        "recordings/exciter/test.toml",
        "--out",
        &o,
        "--runup",
        runup,
    ]);
    assert_eq!(code, Some(0), "{err}");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let section = &html[html
        .find("<section id=\"run-up\">")
        .expect("a run-up section")..];
    let section = &section[..section.find("</section>").unwrap()];
    for stem in ["bode", "polar", "order-map", "whirl", "campbell"] {
        let f = out.join("runup").join(format!("coastdown-{stem}.svg"));
        assert!(f.exists(), "{} missing", f.display());
        assert!(
            section.contains(&format!("coastdown-{stem}.svg")),
            "{stem} not in the section"
        );
    }
    assert_eq!(section.matches("<figure id=\"runup-fig-").count(), 5);
    assert!(section.matches("<svg").count() >= 5);
    // The critical-speed table: its columns, and the four probes' critical near the model's
    // 2207.6 rpm (the figures themselves are tested by tests/runup_command.rs).
    for col in [
        "speed_rpm",
        "AF_se",
        "N1_rpm",
        "N2_rpm",
        "margin_pct",
        "model_rpm",
    ] {
        assert!(
            section.contains(&format!("<code>{col}</code>")),
            "column {col}"
        );
    }
    let rows: Vec<&str> = section
        .split("<tr>")
        .filter(|r| {
            r.contains(">2206.")
                || r.contains(">2207.")
                || r.contains(">2208.")
                || r.contains(">2209.")
        })
        .collect();
    assert_eq!(rows.len(), 4, "{section}");
    // The Campbell figure marks the measured critical speeds.
    let campbell = std::fs::read_to_string(out.join("runup/coastdown-campbell.svg")).unwrap();
    // One mark and label for the four probes' one critical.
    assert!(
        campbell.contains("measured 2207–2209 rpm (4 channels)"),
        "no measured mark on the Campbell diagram"
    );
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("\n## Run-up\n"));
    assert!(md.contains("](runup/coastdown-campbell.svg)"));
    // Bad run-up arguments are a usage error naming the flag.
    let (code, _, err) = cli(&[
        "run",
        "recordings/exciter/test.toml",
        "--out",
        &o,
        "--runup",
        "nothing.wav --no-such-flag",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--runup"), "{err}");
}
