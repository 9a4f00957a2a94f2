//! The entries beyond the first ones: FRFs in memory to the estimator, the FRFs the estimator
//! fits, diagnosis, cross-MAC of campaigns, measuring points and synthetic hammer tests.
//! Conversion only, as the rest: each is one call into the library; results are JSON texts
//! that `rotormodal/_results.py` turns into its frozen result classes.

use crate::{err, input, json_text, Recording, Rotor};
use numpy::Complex64;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use rotormodal::modal::{FrfMatrix, TestFrfs};
use rotormodal::model::{ModelError, RotorPoint};
use rotormodal::signal::analysis::ChainData;
use std::path::PathBuf;

/// `FrfMatrix::estimate` on a complex (outputs·inputs) × lines array: the estimate as JSON.
#[pyfunction]
#[pyo3(signature = (frf, frequency_hz, inputs, labels, fmin, fmax, count, decay_rate))]
#[allow(clippy::too_many_arguments)]
pub fn _estimate_matrix(
    py: Python<'_>,
    frf: PyReadonlyArray2<'_, Complex64>,
    frequency_hz: PyReadonlyArray1<'_, f64>,
    inputs: usize,
    labels: Vec<(String, String)>,
    fmin: Option<f64>,
    fmax: Option<f64>,
    count: Option<usize>,
    decay_rate: f64,
) -> PyResult<String> {
    let m = FrfMatrix {
        frequencies_hz: frequency_hz.as_array().to_vec(),
        frfs: frf
            .as_array()
            .rows()
            .into_iter()
            .map(|r| r.to_vec())
            .collect(),
        inputs,
        labels,
        added_decay_rate: decay_rate,
    };
    crate::fork::detach(py, || {
        let (_, e) = m.estimate(fmin, fmax, count).map_err(err)?;
        json_text(&e)
    })
}

/// The FRFs the estimator fits for these recordings (as `peaks` gathers them), as JSON of
/// numbers and the complex values split into `re` and `im` rows.
pub fn test_frfs_json(
    test: &TestFrfs,
    files: &[rotormodal::signal::analysis::FileResult],
) -> PyResult<String> {
    let split = |rows: &[Vec<Complex64>]| -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        (
            rows.iter()
                .map(|r| r.iter().map(|c| c.re).collect())
                .collect(),
            rows.iter()
                .map(|r| r.iter().map(|c| c.im).collect())
                .collect(),
        )
    };
    // H2 beside H1 where every FRF is an H1 (the order is the one `gather` follows).
    let h2: Option<Vec<Vec<Complex64>>> = files
        .iter()
        .map(|f| match &f.data {
            ChainData::Spectra(s) => s
                .responses
                .iter()
                .filter(|c| c.h1.is_some() || c.free_decay.is_some())
                .map(|c| c.h2.clone())
                .collect::<Option<Vec<_>>>(),
            ChainData::Frf(_) => None,
        })
        .collect::<Option<Vec<Vec<_>>>>()
        .map(|v| v.into_iter().flatten().collect());
    let (re, im) = split(&test.frfs);
    let h2 = h2.filter(|h| h.len() == test.frfs.len()).map(|h| split(&h));
    let coherence: Option<Vec<Vec<f64>>> = test.coherence.iter().cloned().collect();
    json_text(&serde_json::json!({
        "frequencies_hz": test.frequencies_hz,
        "re": re, "im": im,
        "h2": h2.map(|(re, im)| serde_json::json!({"re": re, "im": im})),
        "coherence": coherence,
        "labels": test.labels,
        "rows": test.rows,
        "band_top_hz": test.band_top_hz,
        "added_decay_rate": test.added_decay_rate,
        "response_only": test.response_only,
        "notes": files.iter().flat_map(|f| f.notes.clone()).collect::<Vec<_>>(),
    }))
}

/// Later campaigns against a baseline, as `diagnose --format json`.
#[pyfunction]
#[pyo3(signature = (baseline, campaigns, confidence, repeatability, locate, zones, separate, shape_noise))]
#[allow(clippy::too_many_arguments)]
pub fn _diagnose(
    py: Python<'_>,
    baseline: PathBuf,
    campaigns: Vec<PathBuf>,
    confidence: f64,
    repeatability: f64,
    locate: Option<String>,
    zones: usize,
    separate: bool,
    shape_noise: Option<f64>,
) -> PyResult<String> {
    let o = rotormodal::diagnose::DiagnoseOptions {
        confidence,
        repeatability,
        locate: locate.map(|name| (name, zones, separate)),
        shape_noise,
    };
    let sleeve = o
        .locate
        .as_ref()
        .map(|(name, _, _)| format!("sleeves.{name}.contact"));
    crate::fork::detach(py, || {
        let (_, _, d) =
            rotormodal::diagnose::diagnose(&baseline, &campaigns, &o, &mut |_: &str| {}).map_err(
                |e| match e {
                    // `locate` and `zones` reach the library as an override of the sleeve's
                    // contact (the command line's `--locate`): named here as the parameters.
                    rotormodal::campaign::CampaignError::Model(ModelError::BadSet {
                        path,
                        message,
                    }) if Some(&path) == sleeve.as_ref() => {
                        let name = if message.contains(" zones") {
                            "zones"
                        } else {
                            "locate"
                        };
                        input(format!("{name}: {message}"))
                    }
                    // A sleeve the baseline's rotor has not, led by the parameter as the caller
                    // wrote it.
                    rotormodal::campaign::CampaignError::NoSuchSleeve {
                        sleeve,
                        sleeves,
                        suggestion,
                        ..
                    } => input(format!(
                        "locate: {}",
                        rotormodal::campaign::no_such_sleeve(&sleeve, &sleeves, &suggestion)
                    )),
                    e => err(e),
                },
            )?;
        let v = rotormodal::report::diagnosis::json(&d)
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        json_text(&v)
    })
}

/// Two campaigns' modes paired by the cross-MAC of their shapes, as `mac --format json`.
#[pyfunction]
pub fn _mac(py: Python<'_>, first: PathBuf, second: PathBuf) -> PyResult<String> {
    crate::fork::detach(py, || {
        let shapes = |p: &PathBuf| -> PyResult<(String, rotormodal::campaign::MeasuredShapes)> {
            let m = rotormodal::campaign::measure(p, false, &mut |_| {}).map_err(err)?;
            let name = if m.spec.name.is_empty() {
                p.display().to_string()
            } else {
                m.spec.name.clone()
            };
            match m.modal.map(|x| x.shapes) {
                Some(Ok(s)) => Ok((name, s)),
                Some(Err(why)) => Err(input(format!(
                    "{}: no mode shapes at the points: {why}",
                    p.display()
                ))),
                None => Err(input(format!(
                    "{}: no mode shapes at the points: the modal estimator did not run",
                    p.display()
                ))),
            }
        };
        let (name_a, a) = shapes(&first)?;
        let (name_b, b) = shapes(&second)?;
        let c = rotormodal::campaign::CrossMac::new(&a, &b).map_err(input)?;
        let mut v = serde_json::to_value(&c).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        v["first"] = serde_json::json!(name_a);
        v["second"] = serde_json::json!(name_b);
        json_text(&v)
    })
}

/// Measuring points that tell the modes apart, as `points --format json`.
#[pyfunction]
#[pyo3(signature = (rotor, count, modes, against, free, frequency_noise, shape_noise))]
#[allow(clippy::too_many_arguments)]
pub fn _points(
    py: Python<'_>,
    rotor: &Rotor,
    count: usize,
    modes: usize,
    against: Option<Vec<f64>>,
    free: Vec<String>,
    frequency_noise: f64,
    shape_noise: f64,
) -> PyResult<String> {
    use rotormodal::correlate::{evaluate_points, place_points, standard_errors};
    let modes = crate::rename::mode_count("modes", modes, "")?;
    if let Some(x) = &against {
        let at: Vec<RotorPoint> = x.iter().map(|x| RotorPoint::shaft(*x)).collect();
        crate::rename::locate_all(&rotor.rotor, "against", &at)?;
    }
    crate::fork::detach(py, || {
        // The library's `points` is this function's `count` (how many to place).
        let proposed = place_points(&rotor.rotor, modes, count)
            .map_err(|e| crate::rename::renamed(e, &[("points", "count")]))?;
        let current = match &against {
            Some(x) => Some(evaluate_points(&rotor.rotor, modes, x).map_err(err)?),
            None => None,
        };
        let se = if free.is_empty() {
            None
        } else {
            let noise = (frequency_noise, shape_noise);
            let at = |p: Option<&[f64]>| {
                standard_errors(&rotor.spec, &free, modes, p, noise).map_err(err)
            };
            Some(serde_json::json!({
                "free": free,
                "frequencies_only": at(None)?,
                "proposed": at(Some(&proposed.positions_m))?,
                "against": current.as_ref().map(|c| at(Some(&c.positions_m))).transpose()?,
                "frequency_noise": frequency_noise, "shape_noise": shape_noise,
            }))
        };
        json_text(
            &serde_json::json!({ "proposed": proposed, "against": current, "standard_errors": se }),
        )
    })
}

/// A synthetic hammer test of the rotor, as `synth`: the recording (force, acceleration).
#[pyfunction]
#[pyo3(signature = (rotor, hit, response, modes, frequencies, damping, sample_rate, duration, hits, pulse_ms, force, noise_db, clip, seed))]
#[allow(clippy::too_many_arguments)]
pub fn _synth(
    py: Python<'_>,
    rotor: &Rotor,
    hit: &str,
    response: &str,
    modes: usize,
    frequencies: Option<Vec<f64>>,
    damping: Vec<f64>,
    sample_rate: f64,
    duration: f64,
    hits: usize,
    pulse_ms: f64,
    force: f64,
    noise_db: Option<f64>,
    clip: Option<f64>,
    seed: u64,
) -> PyResult<Recording> {
    use rotormodal::synth::{modal_terms, simulate, HammerTest};
    let point = |name: &str, s: &str| {
        s.parse::<RotorPoint>()
            .map_err(|e| input(format!("{name}: {e}")))
    };
    let (hit, response) = (point("hit", hit)?, point("response", response)?);
    let modes = crate::rename::mode_count("modes", modes, "")?;
    let spacing = (duration - 0.5) / hits.max(1) as f64;
    let test = HammerTest {
        sample_rate_hz: sample_rate,
        duration_s: duration,
        hit_times_s: (0..hits).map(|k| 0.5 + k as f64 * spacing).collect(),
        pulse_s: pulse_ms / 1000.0,
        peak_force_n: force,
        double_hit: None,
        clip_fraction: clip,
        noise_db,
        seed,
    };
    let rec = crate::fork::detach(py, || {
        let terms = modal_terms(
            &rotor.rotor,
            &hit,
            &response,
            modes,
            frequencies.as_deref(),
            &damping,
        )
        .map_err(err)?;
        let s = simulate(&terms, &test);
        let channels = vec![
            ("force".to_string(), "N".to_string(), s.force_n),
            (
                "acceleration".to_string(),
                "m/s^2".to_string(),
                s.acceleration_m_s2,
            ),
        ];
        rotormodal::signal::io::recording_from_arrays(
            "<synth>",
            sample_rate,
            channels,
            &rotormodal::signal::io::ReadOptions::default(),
        )
        .map_err(err)
    })?;
    Ok(Recording { rec })
}
