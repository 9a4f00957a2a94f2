//! A whole run-up: the speed profile, every channel's order track and criticals, and the
//! whirl of an X/Y pair.

use super::critical::{critical_speeds, end_rise, phasor_noise, CriticalOptions, MeasuredCritical};
use super::error::OrderError;
use super::leakage;
use super::profile::SpeedProfile;
use super::tach::{speed_profile, TachOptions};
use super::track::{track_orders, OrderTrack, TrackOptions};
use super::whirl::{whirl_track, WhirlSummary};
use num_complex::Complex64;
use rayon::prelude::*;

/// What to do with a run-up.
#[derive(Debug, Clone, PartialEq)]
pub struct RunupOptions {
    /// The tachometer.
    pub tach: TachOptions,
    /// The tracking.
    pub track: TrackOptions,
    /// The critical-speed search.
    pub critical: CriticalOptions,
    /// Indices (into the response channels) of an X/Y probe pair, Y 90° from X in the
    /// direction of rotation.
    pub probes: Option<(usize, usize)>,
}

/// One response channel analysed.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelRunup {
    /// Its name.
    pub name: String,
    /// Its order track.
    pub track: OrderTrack,
    /// Per tracked order, the phasors' noise standard deviation (per component).
    pub noise: Vec<f64>,
    /// Criticals of every tracked order, by speed.
    pub criticals: Vec<MeasuredCritical>,
    /// What could not be decided on this channel (a record that ends on a rising amplitude).
    pub notes: Vec<String>,
}

/// A run-up analysed.
#[derive(Debug, Clone, PartialEq)]
pub struct RunupAnalysis {
    /// The speed profile.
    pub profile: SpeedProfile,
    /// The response channels.
    pub channels: Vec<ChannelRunup>,
    /// The whirl of the probe pair at 1×, when a pair is given.
    pub whirl: Option<WhirlSummary>,
}

/// Analyses the response channels `channels` (name, samples) against the tachometer
/// `tach` (name, samples), all sampled at `sample_rate_hz`.
///
/// # Errors
/// [`OrderError`] from the tachometer, the tracking or the critical search, or a probe
/// index out of range.
pub fn analyze_runup(
    tach: (&str, &[f64]),
    channels: &[(&str, &[f64])],
    sample_rate_hz: f64,
    options: &RunupOptions,
) -> Result<RunupAnalysis, OrderError> {
    let profile = speed_profile(tach.0, tach.1, sample_rate_hz, &options.tach)?;
    let results: Result<Vec<ChannelRunup>, OrderError> = channels
        .par_iter()
        .map(|(name, x)| channel(name, x, sample_rate_hz, &profile, options))
        .collect();
    let channels_out = results?;
    let whirl = match options.probes {
        None => None,
        Some((ix, iy)) => {
            let (Some(cx), Some(cy)) = (channels_out.get(ix), channels_out.get(iy)) else {
                return Err(OrderError::invalid(
                    "probes",
                    format!("two of the {} response channels", channels_out.len()),
                    format!("channels {ix} and {iy}"),
                ));
            };
            let k = first_order(&cx.track)?;
            let pick = |c: &ChannelRunup| -> Vec<Complex64> {
                c.track.points.iter().map(|p| p.phasors[k]).collect()
            };
            let speeds: Vec<f64> = cx.track.points.iter().map(|p| p.speed_rpm).collect();
            let sigma = cx.noise[k].max(cy.noise[k]);
            Some(whirl_track(&speeds, &pick(cx), &pick(cy), sigma))
        }
    };
    Ok(RunupAnalysis {
        profile,
        channels: channels_out,
        whirl,
    })
}

fn first_order(track: &OrderTrack) -> Result<usize, OrderError> {
    track
        .orders
        .iter()
        .position(|&n| (n - 1.0).abs() < 1e-12)
        .ok_or_else(|| {
            OrderError::invalid(
                "orders",
                "1 among the orders for the whirl of a probe pair",
                format!("{:?}", track.orders),
            )
        })
}

fn channel(
    name: &str,
    x: &[f64],
    fs: f64,
    profile: &SpeedProfile,
    options: &RunupOptions,
) -> Result<ChannelRunup, OrderError> {
    let keep = options.track.orders.len();
    let wide = TrackOptions {
        orders: leakage::with_neighbours(&options.track.orders, options.track.revs_per_block),
        ..options.track.clone()
    };
    // The neighbours bound the leakage into the requested orders; past the Nyquist they are
    // not there to leak (the requested orders alone are then tracked, as asked).
    let mut track = match track_orders(x, fs, profile, &wide) {
        Ok(t) => t,
        Err(_) => track_orders(x, fs, profile, &options.track)?,
    };
    let mut criticals = Vec::new();
    let mut noise = Vec::new();
    let mut notes = Vec::new();
    let critical_options = CriticalOptions {
        tach_time_error_s: profile
            .edge_fit
            .map_or(0.0, |f| f.edge_time_error_samples / fs),
        ..options.critical.clone()
    };
    for (k, &n) in track.orders.iter().enumerate().take(keep) {
        let pts: Vec<(f64, Complex64)> = track
            .points
            .iter()
            .map(|p| (p.speed_rpm, p.phasors[k]))
            .collect();
        noise.push(if pts.len() >= 3 {
            phasor_noise(&pts)
        } else {
            f64::NAN
        });
        if pts.len() >= 12 {
            criticals.extend(critical_speeds(n, &pts, &critical_options)?);
            notes.extend(end_rise(n, &pts, &critical_options));
        }
    }
    criticals.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    let (mut criticals, leaks) = leakage::above_leakage(criticals, &track);
    notes.extend(leaks);
    if let Some(noise) = &profile.rpm_noise {
        let (kept, dropped) = super::rpm_signal::with_rpm_noise(criticals, &track, noise);
        criticals = kept;
        notes.extend(dropped);
    }
    leakage::keep_orders(&mut track, keep);
    let mut criticals = without_leakage(criticals);
    for c in &mut criticals {
        c.notes.extend(sweep_note(c, &track));
    }
    Ok(ChannelRunup {
        name: name.to_string(),
        track,
        noise,
        criticals,
        notes,
    })
}

/// Ratio of a critical's time constant 1/(ζω) to the time the run crosses its half-power
/// band above which the note of [`sweep_note`] is given.
const SWEEP_RATIO: f64 = 0.1;

/// A note where the run crosses a critical's half-power band in less than ten of its time
/// constants τ = 1/(ζω), ζ = 1/(2 AF): a real rotor's response then lags the sweep — its peak
/// is lower and later in the sweep's direction than the steady response's, so the AF reads
/// low and the critical shifted (Torvik 2011, J. Sound Vib. 330: bandwidths from fast sweeps
/// overestimate damping). The estimate itself reads the Bode data as steady response and is
/// not corrected: the ratio says how far to trust that.
fn sweep_note(c: &MeasuredCritical, track: &OrderTrack) -> Option<String> {
    let (af, [Some(n1), Some(n2)]) = (c.amplification_factor?, c.half_power_rpm) else {
        return None;
    };
    let pts: Vec<&super::track::OrderPoint> = track
        .points
        .iter()
        .filter(|p| (n1..=n2).contains(&p.speed_rpm))
        .collect();
    let (first, last) = (pts.first()?, pts.last()?);
    let rate = ((last.speed_rpm - first.speed_rpm) / (last.time_s - first.time_s)).abs();
    let tau = 2.0 * af / (c.speed_rpm * std::f64::consts::PI / 30.0);
    let crossing = (n2 - n1) / rate;
    (rate.is_finite() && tau / crossing > SWEEP_RATIO).then(|| {
        format!(
            "the run crosses the half-power band in {crossing:.2} s at {rate:.0} rpm/s, {:.1} of the mode's time constants 1/(ζω) = {tau:.2} s: a real rotor's response lags a sweep this fast (its peak lower and moved in the sweep's direction, the AF low); these Bode data are read as steady response (as a synthetic quasi-static record is); a run that takes ten time constants or more to cross it would not be affected",
            crossing / tau
        )
    })
}

/// Largest amplitude, relative to a 1× critical's peak, of another order's peak inside that
/// critical's half-power band that is taken for leakage: a block's DFT of a 1× whose
/// amplitude and speed change within the block spreads a little of it into the neighbouring
/// orders (well under this share at the sweep rates the tracking resolves).
const LEAKAGE_SHARE: f64 = 0.03;

/// The criticals without other orders' peaks that are the leakage of a 1× critical.
fn without_leakage(criticals: Vec<MeasuredCritical>) -> Vec<MeasuredCritical> {
    let ones: Vec<MeasuredCritical> = criticals
        .iter()
        .filter(|c| (c.order - 1.0).abs() < 1e-12)
        .cloned()
        .collect();
    criticals
        .into_iter()
        .filter(|c| {
            (c.order - 1.0).abs() < 1e-12
                || !ones.iter().any(|o| {
                    let [lo, hi] = o.half_power_rpm;
                    let (lo, hi) = (lo.unwrap_or(o.speed_rpm), hi.unwrap_or(o.speed_rpm));
                    (lo..=hi).contains(&c.speed_rpm)
                        && c.peak_amplitude < LEAKAGE_SHARE * o.peak_amplitude
                })
        })
        .collect()
}
