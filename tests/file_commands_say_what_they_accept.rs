//! What a new user trying the file commands ran into: standard input for every command that
//! reads a recording, a malformed or doubled `response` entry said as such, a band past the
//! Nyquist frequency said, one file under two paths refused, point names kept through the
//! campaign's test.uff.
mod common;
use rotormodal::campaign::CampaignSpec;

fn stdin_cli(args: &[&str], stdin: Vec<u8>) -> (Option<i32>, Vec<u8>, String) {
    let out = assert_cmd::Command::cargo_bin("rotormodal")
        .unwrap()
        .args(args)
        .current_dir(common::repo(""))
        .write_stdin(stdin)
        .output()
        .unwrap();
    (
        out.status.code(),
        out.stdout,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn spectrum_reads_standard_input_as_peaks_does() {
    let file = "recordings/exciter/hit-A.csv";
    let (code, from_file, err) = common::cli(&["spectrum", file]);
    assert_eq!(code, Some(0), "{err}");
    let bytes = std::fs::read(common::repo(file)).unwrap();
    let (code, from_stdin, err) =
        stdin_cli(&["spectrum", "-", "--input-format", "csv"], bytes.clone());
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(from_file, from_stdin);
    let (code, _, err) = stdin_cli(&["spectrum", "-"], bytes);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--input-format"), "{err}");
    // A file's type is its extension: the flag without `-` is a mistake, said.
    let (code, _, err) = common::cli(&["spectrum", file, "--input-format", "wav"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("standard input"), "{err}");
}

fn spec_with(response: &str) -> Result<CampaignSpec, String> {
    let dir = tempfile::tempdir().unwrap();
    let text = common::shipped_campaign_text("exciter")
        .replacen("response = \"C\"", &format!("response = {response}"), 1)
        .replacen("[points]", "[points]\nD = 2.5", 1);
    let p = dir.path().join("test.toml");
    std::fs::write(&p, text).unwrap();
    CampaignSpec::from_file(&p).map_err(|e| e.to_string())
}

#[test]
fn a_malformed_response_says_the_forms_accepted_what_was_found_and_where() {
    let line = common::shipped_campaign_text("exciter")
        .lines()
        .position(|l| l.starts_with("response = "))
        .unwrap()
        + 2; // the D point added above it, 1-based
    for (bad, found) in [
        ("3", "integer"),
        ("[\"C\", 4]", "integer"),
        ("{ channel = \"acc\", point = \"C\" }", "map"),
        ("[{ chanel = \"acc\", point = \"C\" }]", "chanel"),
    ] {
        let e = spec_with(bad).unwrap_err();
        assert!(!e.contains("untagged"), "{bad}: {e}");
        assert!(e.contains("test.toml"), "{bad}: {e}");
        assert!(e.contains(&format!("line {line}")), "{bad}: {e}");
        assert!(e.contains(found), "{bad}: `{found}` not in {e}");
        if found != "chanel" {
            for form in [
                "response = \"C\"",
                "[\"C\", \"D\"]",
                "{ channel = \"acc_y\", point = \"D\" }",
            ] {
                assert!(e.contains(form), "{bad}: `{form}` not in {e}");
            }
        }
    }
    assert!(spec_with("[{ channel = \"acceleration\", point = \"C\" }]").is_ok());
}

#[test]
fn a_channel_named_twice_in_a_response_list_is_refused_naming_it() {
    for list in [
        "[{ channel = \"acc\", point = \"C\" }, { channel = \"acc\", point = \"D\" }]",
        "[{ channel = \"acc\", point = \"C\" }, { channel = \"ACC\", point = \"D\" }]",
    ] {
        let e = spec_with(list).unwrap_err();
        assert!(
            e.contains("recordings[0].response") && e.contains("\"acc\"") && e.contains("twice"),
            "{e}"
        );
    }
}

#[test]
fn an_fmax_above_the_nyquist_frequency_is_said() {
    // hit-A.csv is sampled at 2560 Hz: Nyquist 1280 Hz.
    let (code, _, err) = common::cli(&[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "5000",
        "--method",
        "peak",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("--fmax 5000") && err.contains("Nyquist frequency 1280"),
        "{err}"
    );
    let (_, _, err) = common::cli(&[
        "peaks",
        "recordings/exciter/hit-A.csv",
        "--fmax",
        "1000",
        "--method",
        "peak",
    ]);
    assert!(!err.contains("Nyquist"), "{err}");
}

#[test]
fn one_file_under_two_paths_is_refused() {
    for second in [
        "./recordings/exciter/hit-A.csv",
        "recordings/../recordings/exciter/hit-A.csv",
    ] {
        let (code, _, err) = common::cli(&["peaks", "recordings/exciter/hit-A.csv", second]);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("given twice"), "{err}");
    }
}

/// The campaign's test.uff read back: its FRFs are named by the points the shapes are at
/// (the hit points of the roving hammer, against the fixed accelerometer at C), and the
/// shapes come back at A, B and C as the campaign measured them.
#[test]
fn the_point_names_of_a_campaigns_test_uff_survive_reading_it_back() {
    let dir = tempfile::tempdir().unwrap();
    let toml = common::shipped_campaign_text("exciter");
    let toml = toml.split("[identify]").next().unwrap();
    let spec = dir.path().join("test.toml");
    std::fs::write(&spec, toml).unwrap();
    let out = dir.path().join("out");
    let (code, _, err) = common::cli(&[
        "run",
        spec.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let uff = out.join("test.uff");
    let rotormodal::signal::io::Input::Frf(frfs) =
        rotormodal::signal::io::read(&uff, &Default::default()).unwrap()
    else {
        panic!("FRFs expected")
    };
    let names: Vec<&str> = frfs.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["A", "B", "C"]);
    let v = common::cli_json(&["peaks", uff.to_str().unwrap(), "--format", "json"]);
    let text = v.to_string();
    assert!(!text.contains("hit-A.csv"), "{text}");
}
