//! Recordings exported as the DAQ and spreadsheet tools of day one write them (files under
//! tests/exports/, 64 samples at 1 kHz of force sin(0.3 k) and acceleration 2 cos(0.1 k),
//! printed to 4 decimals): each read as the same two channels, units and sample rate.
mod common;
use rotormodal::signal::io::{read, Input};
use rotormodal::signal::Role;

fn check(file: &str) {
    let path = common::repo(&format!("tests/exports/{file}"));
    let Input::Time(rec) =
        read(&path, &Default::default()).unwrap_or_else(|e| panic!("{file}: {e}"))
    else {
        panic!("{file}: a recording expected")
    };
    // Timestamps are seconds since 2000 in an f64 (0.1 µs resolution): over 63 ms that is
    // 2e-6 of the rate at most.
    assert!(
        (rec.sample_rate_hz - 1000.0).abs() < 2e-3,
        "{file}: {} Hz",
        rec.sample_rate_hz
    );
    assert_eq!(rec.channels.len(), 2, "{file}: {:?}", rec.channels);
    let (force, acc) = (&rec.channels[0], &rec.channels[1]);
    assert_eq!(force.role, Role::Force, "{file}");
    assert_eq!(acc.role, Role::Response, "{file}");
    assert_eq!(force.unit, "N", "{file}");
    assert_eq!(acc.unit, "m/s^2", "{file}");
    assert_eq!(force.samples.len(), 64, "{file}");
    for k in 0..64 {
        let f = ((0.3 * k as f64).sin() * 1e4).round() / 1e4;
        let a = ((0.1 * k as f64).cos() * 2.0 * 1e4).round() / 1e4;
        assert!((force.samples[k] - f).abs() < 1e-9, "{file} sample {k}");
        assert!((acc.samples[k] - a).abs() < 1e-9, "{file} sample {k}");
    }
}

#[test]
fn a_units_row_under_the_names_gives_the_units_testlab_style() {
    check("testlab-units-row.csv");
}

#[test]
fn decimal_commas_with_semicolons_read_as_european_excel_writes_them() {
    check("excel-decimal-comma.csv");
}

#[test]
fn decimal_commas_with_tabs_and_a_units_row_read_as_catman_writes_them() {
    check("catman-tab-decimal-comma.txt");
}

#[test]
fn excel_quoted_numbers_are_numbers() {
    check("excel-quoted.csv");
}

#[test]
fn absolute_timestamps_are_the_time_column() {
    check("daq-timestamps.csv");
}

#[test]
fn a_bk_x_axis_column_is_the_time_column() {
    check("bk-x-axis.txt");
}
