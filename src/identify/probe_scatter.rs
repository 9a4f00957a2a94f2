//! The scatter between probes that see the same critical (the X and Y probes of a bearing)
//! as a measured uncertainty of each: the phasor noise's standard error leaves it out.

use super::criticals::MeasuredCriticalSpeed;

/// Probes of one position (X and Y of a bearing) whose criticals of one order and whirl lie
/// within this share of each other see the same peak.
const SAME_PEAK: f64 = 0.01;

/// The scatter between probes beyond what their own noise explains: √max(0, s² − mean SE²).
/// Independent noise alone gives a sample variance s² whose mean is the SEs' mean square, so
/// widening by the whole s counted the noise twice (√2 × the SE on average).
fn excess(s: f64, ses: impl Iterator<Item = f64>) -> f64 {
    let (n, sum) = ses.fold((0.0, 0.0), |(n, t), e| (n + 1.0, t + e * e));
    let noise = if n > 0.0 { sum / n } else { 0.0 };
    (s * s - noise).max(0.0).sqrt()
}

/// `measured` with each critical's standard errors widened by the scatter between the probes
/// that see the same peak (same position, order and whirl, within [`SAME_PEAK`]) beyond their
/// own noise: that excess s is a measured uncertainty of any one of them (the noise's standard
/// error leaves out what differs between probes: their alignment, their runout, the other
/// modes' shares), so SE' = √(SE² + s²); the same for the AF. A note when any widened,
/// and one for the criticals whose probe quantity is not known (the model's order-line
/// crossing is then set beside them).
pub(crate) fn with_probe_scatter(
    measured: &[MeasuredCriticalSpeed],
) -> (Vec<MeasuredCriticalSpeed>, Vec<String>) {
    let mut out = measured.to_vec();
    let mut widest: f64 = 0.0;
    let mut widened = 0;
    for (i, m) in measured.iter().enumerate() {
        let Some(x) = m.position_m else { continue };
        let group: Vec<&MeasuredCriticalSpeed> = measured
            .iter()
            .filter(|o| {
                o.position_m.is_some_and(|p| (p - x).abs() < 1e-9)
                    && (o.order - m.order).abs() < 1e-12
                    && o.whirl == m.whirl
                    && (o.speed_rpm / m.speed_rpm - 1.0).abs() < SAME_PEAK
            })
            .collect();
        if group.len() < 2 {
            continue;
        }
        let sd = |v: Vec<f64>| -> f64 {
            let n = v.len() as f64;
            let mean = v.iter().sum::<f64>() / n;
            (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        };
        let s = excess(
            sd(group.iter().map(|o| o.speed_rpm).collect()),
            group.iter().map(|o| o.speed_se_rpm),
        );
        let o = &mut out[i];
        let se = o.speed_se_rpm.hypot(s);
        if se > 1.5 * o.speed_se_rpm {
            widened += 1;
        }
        widest = widest.max(se);
        o.speed_se_rpm = se;
        let afs: Vec<f64> = group
            .iter()
            .filter_map(|o| o.amplification_factor)
            .collect();
        if afs.len() == group.len() {
            let s_af = excess(
                sd(afs),
                group
                    .iter()
                    .map(|o| o.amplification_factor_se.unwrap_or(0.0)),
            );
            o.amplification_factor_se = o.amplification_factor_se.map(|e| e.hypot(s_af));
        }
    }
    let mut notes: Vec<String> = (widened > 0)
        .then(|| {
            format!(
                "the probes at one position disagree by more than their noise: {widened} critical speed(s)' standard errors widened by the scatter between them, to up to {widest:.2} rpm (SE' = √(SE² + s²), s the probes' scatter beyond their noise)"
            )
        })
        .into_iter()
        .collect();
    let unknown: Vec<String> = measured
        .iter()
        .filter(|m| m.derivatives.is_none() && m.position_m.is_some() && m.unbalance_m.is_some())
        .map(|m| format!("{:.1} rpm", m.speed_rpm))
        .collect();
    if !unknown.is_empty() {
        notes.push(format!(
            "what the probe measured (displacement, velocity or acceleration: no `quantity`, and no unit that says) is not known for the critical(s) at {}: the model's order-line crossing was set beside them, not its response peak at the probe (run `runup --quantity ...`)",
            unknown.join(", ")
        ));
    }
    (out, notes)
}
