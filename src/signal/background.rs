//! What a recording's response channels hold that the hammer did not put there: the quiet
//! stretch before its first hit and the end of each hit's record, one segment length for
//! both. Lines present before the hit at the level they keep in the decay tails are not the
//! structure's (mains hum, machinery); the noise before the hit is what every FRF carries,
//! common to the channels or not. The modal estimator's screens read them
//! ([`mod@crate::modal::set_aside`]).

use super::hits::Hits;
use super::recording::{Recording, Role};

/// Shortest quiet stretch before the first hit that is kept, s: below it a segment resolves
/// nothing under 10 Hz.
pub const MIN_SEGMENT_S: f64 = 0.1;

/// Longest segment kept, s (the stretch's end, next to the first hit).
pub const MAX_SEGMENT_S: f64 = 2.0;

/// One response channel's quiet segments.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelBackground {
    /// The channel's name (as in [`ChannelSpectrum::name`](super::spectrum::ChannelSpectrum)).
    pub name: String,
    /// The segment before the first hit, its mean removed.
    pub before: Vec<f64>,
    /// The last segment of each accepted hit's record, its mean removed.
    pub tails: Vec<Vec<f64>>,
}

/// The quiet segments of a recording's response channels.
#[derive(Debug, Clone, PartialEq)]
pub struct Background {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Samples per segment.
    pub segment_len: usize,
    /// Σ w² of the response window over a hit's record (the energy that scales a stationary
    /// noise's share of each hit's spectrum).
    pub window_energy: f64,
    /// Per response channel.
    pub channels: Vec<ChannelBackground>,
}

impl Background {
    /// The segments of `rec` around its `hits`, with the response window `window` (its
    /// values over a hit's record); `None` where the stretch before the first hit is shorter
    /// than [`MIN_SEGMENT_S`] or there is no accepted hit.
    pub fn of(rec: &Recording, hits: &Hits, window: &[f64]) -> Option<Background> {
        let fs = rec.sample_rate_hz;
        let first = hits.hits.first()?;
        let accepted: Vec<_> = hits.accepted().collect();
        if accepted.is_empty() {
            return None;
        }
        let len = first
            .start
            .min((MAX_SEGMENT_S * fs) as usize)
            .min(hits.record_len / 2);
        if (len as f64) < MIN_SEGMENT_S * fs {
            return None;
        }
        let centred = |x: &[f64]| {
            let m = x.iter().sum::<f64>() / x.len() as f64;
            x.iter().map(|v| v - m).collect::<Vec<f64>>()
        };
        let channels = rec
            .channels
            .iter()
            .filter(|c| c.role == Role::Response)
            .map(|c| ChannelBackground {
                name: c.name.clone(),
                before: centred(&c.samples[first.start - len..first.start]),
                tails: accepted
                    .iter()
                    .filter_map(|h| {
                        let end = h.start + hits.record_len;
                        (end <= c.samples.len()).then(|| centred(&c.samples[end - len..end]))
                    })
                    .collect(),
            })
            .collect();
        Some(Background {
            sample_rate_hz: fs,
            segment_len: len,
            window_energy: window.iter().map(|w| w * w).sum(),
            channels,
        })
    }
}
