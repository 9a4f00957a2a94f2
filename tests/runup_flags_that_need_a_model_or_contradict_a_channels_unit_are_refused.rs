//! `runup` flags that would do nothing, or something wrong, are refused with exit 2 naming
//! the flag and what it needs (the run-up trial found them accepted silently): `--set`
//! without `--rotor`, `--at` without the model's unbalance response (`--rotor R --against
//! --unbalance M`), and a `--quantity` that contradicts a channel's unit (a channel in m read
//! as an acceleration would fit the model differentiated twice to a displacement).
mod common;
use common::cli;

const FILE: &str = "recordings/exciter-runup/coastdown.wav";
const ROTOR: &str = common::EXCITER_BEARINGS;

fn refused(args: &[&str], words: &[&str]) {
    let (code, _, err) = cli(args);
    assert_eq!(code, Some(2), "{args:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{args:?}: `{w}` not in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn set_without_a_rotor_is_refused_naming_rotor() {
    refused(
        &["runup", FILE, "--set", "stations.0.c_w=3e6"],
        &["--set stations.0.c_w=3e6", "--rotor ROTOR"],
    );
}

#[test]
fn at_without_the_models_unbalance_response_is_refused_naming_what_it_needs() {
    let need = ["--at x@2.95=2.95", "--against --unbalance M"];
    refused(&["runup", FILE, "--at", "x@2.95=2.95"], &need);
    refused(
        &["runup", FILE, "--rotor", ROTOR, "--at", "x@2.95=2.95"],
        &need,
    );
}

#[test]
fn a_quantity_against_a_channels_unit_is_refused_and_one_that_agrees_is_taken() {
    refused(
        &["runup", FILE, "--quantity", "acceleration"],
        &["--quantity acceleration", "x@0.377", "`m`", "displacement"],
    );
    let (code, _, err) = cli(&["runup", FILE, "--quantity", "displacement"]);
    assert_eq!(code, Some(0), "{err}");
}
