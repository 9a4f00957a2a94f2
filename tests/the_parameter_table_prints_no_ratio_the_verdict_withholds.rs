//! The shipped loosened pair (`recordings/exciter` against `recordings/exciter-loosened`,
//! contact zone 3 of 5 at half its springs): the later identification explains its shapes
//! 2.5 times worse than their noise (a local change the uniform parameters cannot describe),
//! so the verdict withholds every parameter's change. The sentence must show the difference
//! it tests (session 12 printed "residual scatter 0.002 against 0.002"), and the parameter
//! table must not print a ratio the verdict withholds (it printed "E ratio 1.685 ± 0.979").
mod common;

#[test]
fn the_shipped_pair_shows_the_scatters_it_compares_and_prints_no_withheld_ratio() {
    let base = common::repo("recordings/exciter/test.toml");
    let later = common::repo("recordings/exciter-loosened/test.toml");
    let (code, out, err) = common::cli(&[
        "diagnose",
        base.to_str().unwrap(),
        later.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let text = String::from_utf8(out).unwrap();
    let line = text
        .lines()
        .find(|l| l.contains("residual scatter"))
        .expect("the parameters are withheld on the shipped pair");
    let after = line.split("residual scatter ").nth(1).unwrap();
    let mut words = after.split([' ', ',']);
    let (a, _, b) = (words.next().unwrap(), words.next(), words.next().unwrap());
    assert_ne!(a, b, "{line}");
    let (x, y): (f64, f64) = (a.parse().unwrap(), b.parse().unwrap());
    assert!(x > y, "the later scatter first: {line}");
    let table: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.contains("identified parameters against the baseline's"))
        .collect();
    let e = table
        .iter()
        .find(|l| l.contains("materials.armature.youngs_modulus"))
        .expect("the parameter table lists E");
    assert!(e.trim_end().ends_with("artefact"), "{e}");
    assert!(
        !e.contains("1.685") && e.contains('–'),
        "a withheld ratio is printed: {e}"
    );
    let v = common::cli_json(&[
        "diagnose",
        base.to_str().unwrap(),
        later.to_str().unwrap(),
        "--quiet",
        "--format",
        "json",
    ]);
    for p in v["parameters"].as_array().unwrap() {
        assert_eq!(p["status"], "artefact", "{p}");
    }
}
