//! The modal estimator on a campaign: every FRF of every recording fitted together
//! ([`crate::modal`]), the modes' shapes placed at the campaign's points.

use super::shapes::{shapes_at_points, FrfPoints, MeasuredShapes};
use super::RecordingOutcome;
use crate::modal::{FrfKind, ModalEstimate, StabilityOptions, TestFrfs};
use crate::signal::analysis::{ChainData, FileResult};
use std::collections::BTreeMap;

/// The estimator's result on a campaign.
#[derive(Debug, Clone)]
pub struct CampaignModal {
    /// The FRFs fitted.
    pub test: TestFrfs,
    /// Poles, diagram, modes with their shapes over the FRFs, the fit.
    pub estimate: ModalEstimate,
    /// The modes at the campaign's points, or why the FRFs give none.
    pub shapes: Result<MeasuredShapes, String>,
    /// Where each FRF of `test` was hit and measured (`None`: not at the campaign's points).
    pub frf_points: Vec<Option<FrfPoints>>,
    /// The campaign's `[points]`.
    pub points: BTreeMap<String, crate::model::RotorPoint>,
}

impl CampaignModal {
    /// The measured natural frequencies, ascending, Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.estimate.modes.iter().map(|m| m.frequency_hz).collect()
    }
}

/// The estimator on the recordings that were analysed; `None` with a warning where it cannot
/// take the test (the peak picker's list is then the measured one).
pub(super) fn estimate_step(
    outcomes: &[RecordingOutcome],
    points: &BTreeMap<String, crate::model::RotorPoint>,
    signal: &super::SignalSpec,
    warnings: &mut Vec<String>,
    progress: &mut dyn crate::progress::Progress,
) -> Option<CampaignModal> {
    let good: Vec<(&RecordingOutcome, &FileResult)> = outcomes
        .iter()
        .filter_map(|o| o.result.as_ref().ok().map(|f| (o, f)))
        .collect();
    let files: Vec<FileResult> = good.iter().map(|(_, f)| (*f).clone()).collect();
    let gathered = TestFrfs::gather(&files).map(|mut test| {
        let frfs = frf_points(&test, &good, &mut Vec::new());
        if !channels_stay_put(&test, &frfs) {
            test.rows = (0..test.labels.len()).map(|k| vec![k]).collect();
        }
        test
    });
    let estimated = gathered.and_then(|test| {
        let mut e = test.estimate_with_progress(
            signal.fmin,
            signal.fmax,
            &StabilityOptions::default(),
            progress,
        )?;
        if let Some(n) = signal.count {
            e.keep_strongest(n);
        }
        Ok((test, e))
    });
    let (test, estimate) = match estimated {
        Ok(x) => x,
        Err(e) => {
            warnings.push(format!(
                "the modal estimator cannot run ({e}); the measured modes are the peak picker's"
            ));
            return None;
        }
    };
    if estimate.modes.is_empty() {
        warnings.push(
            "the modal estimator found no stable mode; the measured modes are the peak picker's (check [signal] fmin/fmax)"
                .into(),
        );
        return None;
    }
    let frfs = frf_points(&test, &good, warnings);
    let shapes = if points.is_empty() {
        Err("the campaign names no [points]".into())
    } else {
        shapes_at_points(&test, &estimate, &frfs, points)
    };
    match &shapes {
        Ok(s) => {
            warnings.extend(s.notes.iter().cloned());
            warn_nodes(s, warnings);
        }
        Err(why) => warnings.push(format!("no mode shapes at the points: {why}")),
    }
    Some(CampaignModal {
        test,
        estimate,
        shapes,
        frf_points: frfs,
        points: points.clone(),
    })
}

/// True unless the campaign's points say a response channel moved between recordings. The
/// estimator's FRF matrix takes a channel name for one accelerometer that stays put (a roving
/// hammer read by fixed accelerometers: they are the references); beside a roving
/// accelerometer (the hammer and one accelerometer fixed, a second moved from point to point)
/// that matrix would mix outputs, and each FRF is then its own row.
fn channels_stay_put(test: &TestFrfs, frfs: &[Option<FrfPoints>]) -> bool {
    let mut at: BTreeMap<&str, &str> = BTreeMap::new();
    test.labels.iter().zip(frfs).all(|((_, channel), p)| {
        p.as_ref()
            .is_none_or(|p| *at.entry(channel).or_insert(&p.response) == p.response)
    })
}

/// Where each FRF of `test` was hit and measured: each response channel at the point the
/// recording's `response` gives it (one point: the first channel's; a list: by order or by
/// channel name).
fn frf_points(
    test: &TestFrfs,
    good: &[(&RecordingOutcome, &FileResult)],
    warnings: &mut Vec<String>,
) -> Vec<Option<FrfPoints>> {
    for (o, f) in good {
        let named = o.spec.response.points();
        if named.len() > f.channels.len() {
            warnings.push(format!(
                "{}: `response` names {} points ({}) for {} response channel(s); {} measured nothing and left out",
                o.spec.file,
                named.len(),
                named.join(", "),
                f.channels.len(),
                named[f.channels.len()..].join(", ")
            ));
        }
    }
    test.labels
        .iter()
        .map(|(source, channel)| {
            let (o, f) = good.iter().find(|(_, f)| &f.source == source)?;
            let index = f.channels.iter().position(|c| &c.channel == channel)?;
            let Some(point) = o.spec.response.point_of(index, channel) else {
                warnings.push(format!(
                    "{}: channel {channel} is left out of the shapes (`response` gives it no point: name one per response channel, response = [\"{}\", …])",
                    o.spec.file, o.spec.response
                ));
                return None;
            };
            let (kind, averages) = match &f.data {
                ChainData::Spectra(s) => (
                    s.responses
                        .iter()
                        .find(|c| &c.name == channel)
                        .zip(s.force_unit.as_deref())
                        .and_then(|(c, fu)| FrfKind::from_si_units(&c.unit, fu)),
                    s.averages,
                ),
                ChainData::Frf(_) => (None, 1),
            };
            Some(FrfPoints {
                hit: o.spec.hit.clone(),
                response: point.to_string(),
                kind,
                averages,
            })
        })
        .collect()
}

/// A mode with a point at (or near) its node: there its residue, and so its frequency and
/// shape, rest on the other points.
fn warn_nodes(s: &MeasuredShapes, warnings: &mut Vec<String>) {
    for (i, m) in s.modes.iter().enumerate() {
        let near: Vec<String> = s
            .points
            .iter()
            .zip(m.complex())
            .map(|(p, c)| (p, c.norm()))
            .filter(|(_, a)| *a < 0.05)
            .map(|(p, a)| format!("{p} (|φ| = {a:.3})"))
            .collect();
        if !near.is_empty() {
            warnings.push(format!(
                "mode {} ({:.2} Hz) has a node at point {}: measured from the other points",
                i + 1,
                m.frequency_hz,
                near.join(", ")
            ));
        }
    }
}
