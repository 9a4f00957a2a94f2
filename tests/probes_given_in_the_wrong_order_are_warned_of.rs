//! An X/Y probe pair named in the wrong order (`--probes Y,X`) turns the forward whirl an
//! unbalance drives into backward whirl over the whole record: `runup` warns and asks about
//! the order; in the right order it says nothing of it (the exciter's coast-down on isotropic
//! bearings, forward through both criticals).
mod common;

#[test]
fn a_probe_pair_given_as_y_then_x_is_warned_of_and_the_right_order_is_not() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("coastdown.csv");
    let file = file.to_str().unwrap();
    let mut synth = common::exciter_coastdown("3", file);
    synth.extend(common::BEARING_DAMPING);
    let (code, _, err) = common::cli(&synth);
    assert_eq!(code, Some(0), "{err}");
    let warned = |probes: &str| {
        let (code, _, err) = common::cli(&["runup", file, "--probes", probes]);
        assert_eq!(code, Some(0), "{err}");
        err.contains("whirls backward over") && err.contains("right order")
    };
    assert!(!warned("x@0.377,y@0.377"), "warned in the right order");
    assert!(warned("y@0.377,x@0.377"), "not warned in the wrong order");
}
