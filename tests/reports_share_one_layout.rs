//! The HTML reports of `run` and `diagnose` on the shipped recordings (issue 32): one layout
//! (the same stylesheet, a header with date, version, every input with its sha256 and the
//! settings), the verdict before any table, units and machine names in the table headers,
//! Table 5 with unit, start and bounds, every figure inline and scaling with the page, the
//! animated shapes; `report.json` with its versions, point names, and the shipped JSON
//! Schema; integer mode columns in the CSV files.

use assert_cmd::Command;
use std::path::PathBuf;
use std::sync::OnceLock;

fn repo(p: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// The run's and the diagnosis' report folders, made once.
fn folders() -> &'static (tempfile::TempDir, PathBuf, PathBuf) {
    static F: OnceLock<(tempfile::TempDir, PathBuf, PathBuf)> = OnceLock::new();
    F.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let (run, diag) = (dir.path().join("run"), dir.path().join("diagnose"));
        Command::cargo_bin("rotormodal")
            .unwrap()
            .current_dir(repo(""))
            .args(["run", "recordings/exciter/test.toml", "--quiet", "--out"])
            .arg(&run)
            .assert()
            .success();
        Command::cargo_bin("rotormodal")
            .unwrap()
            .current_dir(repo(""))
            .args([
                "diagnose",
                "recordings/exciter/test.toml",
                "recordings/exciter-loosened/test.toml",
                "--locate",
                "sleeves.armature.contact",
                "--quiet",
                "--out",
            ])
            .arg(&diag)
            .assert()
            .success();
        (dir, run, diag)
    })
}

fn read(p: PathBuf) -> String {
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The page with the template's escapes of `/` and `'` undone, for plain-text checks.
fn page(p: PathBuf) -> String {
    read(p).replace("&#x2f;", "/").replace("&#x27;", "'")
}

fn style(html: &str) -> &str {
    &html[html.find("<style>").unwrap()..html.find("</style>").unwrap()]
}

/// The header: date, version, inputs with a 64-digit sha256 each, the settings line.
fn check_header(html: &str, inputs: usize) {
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains(&format!("rotormodal {}", env!("CARGO_PKG_VERSION"))));
    assert!(html.contains("<dt>Written</dt><dd>20"), "no date");
    let hashes = html
        .match_indices("sha256 ")
        .filter(|(i, _)| {
            html[i + 7..]
                .chars()
                .take(64)
                .all(|c| c.is_ascii_hexdigit())
        })
        .count();
    assert_eq!(hashes, inputs, "inputs with their sha256");
    assert!(html.contains("<dt>Settings</dt>"));
    // Self-contained: no linked image, script or stylesheet, no URL but the SVG namespace.
    assert!(!html.contains("<img") && !html.contains("<link") && !html.contains("src=\""));
    assert_eq!(
        html.matches("http").count(),
        html.matches("http://www.w3.org/2000/svg").count()
    );
    // Figures scale with the page: no fixed-width root SVG.
    assert!(
        !html.contains("<svg width="),
        "a figure keeps its fixed width"
    );
    // The verdict comes before the first table.
    assert!(html.find("<h2>Verdict</h2>").unwrap() < html.find("<table>").unwrap_or(usize::MAX));
}

#[test]
fn run_report_has_the_header_verdict_first_units_table5_and_the_animation() {
    let (_, run, _) = folders();
    let html = page(run.join("report.html"));
    // campaign, rotor, three recordings
    check_header(&html, 5);
    assert!(
        html.contains("signal.fmax = 1000"),
        "the campaign's settings"
    );
    assert!(
        html.contains("measured frequency<span class=\"unit\">(Hz)</span><code>measured_hz</code>")
    );
    assert!(html.contains("mass-normalised shape<span class=\"unit\">(1/√kg)</span>"));
    assert!(!html.contains("<th>mass_normalised_per_sqrt_kg</th>"));
    for h in [
        "<th>unit",
        "<th>start (file's value)",
        "<th>bounds",
        "<th>standard error",
    ] {
        assert!(html.contains(h), "Table 5 lacks {h}");
    }
    assert!(
        html.contains("<td class=\"text\">N/m²</td>")
            && html.contains("<td class=\"text\">Pa</td>")
    );
    // The shipped bounds of the armature's density.
    assert!(html.contains("3.000e3 … 9.000e3"));
    let figures = html.matches("<figure").count();
    assert!(figures >= 8, "{figures} figures");
    assert!(html.contains("dB re 1 (m/s^2)/N"), "the dB reference");
    assert!(
        html.contains("phase (°)") && html.contains("γ²"),
        "FRF panels"
    );
    assert!(
        html.contains("id=\"shape-animation\"")
            && html.contains("<select")
            && html.contains("requestAnimationFrame")
    );
}

#[test]
fn both_reports_share_the_stylesheet_and_the_diagnosis_names_campaigns_once() {
    let (_, run, diag) = folders();
    let (a, b) = (
        page(run.join("report.html")),
        page(diag.join("report.html")),
    );
    assert_eq!(style(&a), style(&b));
    // two campaigns (campaign, rotor, three recordings each)
    check_header(&b, 10);
    assert!(b.contains("--locate sleeves.armature.contact --zones 5"));
    let later = "Exciter rotor, later test";
    let headings: Vec<&str> = b
        .split("<h2>")
        .skip(1)
        .map(|h| &h[..h.find("</h2>").unwrap()])
        .collect();
    assert!(!headings.iter().any(|h| h.contains(later)), "{headings:?}");
    assert!(b.contains("<h2>Campaign 1</h2>"));
    assert!(
        b.matches("<figure").count() >= 3 && !b.contains(".svg\""),
        "figures inline"
    );
}

#[test]
fn the_zone_table_agrees_with_the_verdict_on_zones_not_told_apart() {
    let (_, _, diag) = folders();
    let html = page(diag.join("report.html"));
    let json: serde_json::Value = serde_json::from_str(&read(diag.join("report.json"))).unwrap();
    let confused = json["campaigns"][0]["localisation"]["confused"]
        .as_array()
        .unwrap();
    for pair in confused {
        let (a, b) = (pair[0].as_u64().unwrap(), pair[1].as_u64().unwrap());
        assert!(html.contains(&format!(
            "zones {} (contact.{a}) and {} (contact.{b}) cannot be told apart",
            a + 1,
            b + 1
        )));
        // Zone a's row names b in its "not told apart from" cell.
        let row_start = html.find(&format!("<td>{a} (")).unwrap();
        let row = &html[row_start..row_start + html[row_start..].find("</tr>").unwrap()];
        assert!(
            row.contains(&format!(">{b}<"))
                || row.contains(&format!("{b}, "))
                || row.contains(&format!(", {b}<")),
            "{row}"
        );
    }
    assert!(html.contains("not told apart from zone"));
}

#[test]
fn report_json_has_versions_point_names_and_follows_the_shipped_schema() {
    let (_, run, diag) = folders();
    let text = read(run.join("report.json"));
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["rotormodal_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(
        v["schema_version"],
        rotormodal::report::schema::SCHEMA_VERSION
    );
    let shapes = &v["modal"]["shapes"];
    let names: Vec<&str> = shapes["locations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["point"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["A", "B", "C"]);
    // The typed report (unknown top-level fields refused) reads the file back.
    let typed: rotormodal::report::schema::RunReport =
        serde_json::from_str(&text).expect("report.json follows the schema's types");
    assert_eq!(typed.table2.frequencies_hz.len(), 5);
    // The shipped schema is the one the types give, and names every required key the file has.
    let shipped = repo("docs/schema/report.schema.json");
    let generated = rotormodal::report::schema::run_report_schema();
    if std::env::var_os("ROTORMODAL_UPDATE_SCHEMA").is_some() {
        std::fs::write(&shipped, &generated).unwrap();
    }
    assert_eq!(read(shipped.clone()), generated, "docs/schema/report.schema.json is stale: ROTORMODAL_UPDATE_SCHEMA=1 cargo test --release --test reports_share_one_layout");
    let schema: serde_json::Value = serde_json::from_str(&generated).unwrap();
    for key in schema["required"].as_array().unwrap() {
        assert!(
            v.get(key.as_str().unwrap()).is_some(),
            "report.json lacks required {key}"
        );
    }
    let d: serde_json::Value = serde_json::from_str(&read(diag.join("report.json"))).unwrap();
    assert_eq!(d["rotormodal_version"], env!("CARGO_PKG_VERSION"));
}

#[test]
fn csv_mode_columns_are_integers() {
    let (_, run, _) = folders();
    for f in ["table2.csv", "shapes.csv", "table6.csv"] {
        let text = read(run.join(f));
        let mut lines = text.lines();
        assert!(lines.next().unwrap().starts_with("mode,"), "{f}");
        for l in lines {
            let m = l.split(',').next().unwrap();
            assert!(m.parse::<usize>().is_ok(), "{f}: mode {m:?}");
        }
    }
}
