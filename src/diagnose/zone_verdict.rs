//! What a localisation says, in sentences: first whether zone-wise looseness explains the
//! data at all (the χ² test), then the uniform change, the changed zones, those the data
//! cannot determine or tell apart, what the regularisation holds, and where more points
//! would help.

use super::locate::{Localisation, ZoneChange, SEPARABLE_SE};
use super::quality::{COHERENCE_LIMIT, MPC_LIMIT};

/// "lost 48 ± 6 % of its k_w" for a ratio and its standard error.
fn change(what: &str, ratio: f64, se: f64) -> String {
    let lost = 100.0 * (1.0 - ratio);
    format!(
        "{} {:.0} ± {:.0} % of its {what} (ratio {ratio:.2} ± {se:.2})",
        if lost >= 0.0 { "lost" } else { "gained" },
        lost.abs(),
        100.0 * se
    )
}

fn zone_sentence(name: &str, n: usize, z: &ZoneChange) -> String {
    let springs = if (z.k_w_ratio - z.k_theta_ratio).abs() < 1e-12 {
        let lost = 100.0 * (1.0 - z.k_w_ratio);
        format!(
            "{} {:.0} ± {:.0} % of its stiffness (k_w ratio {:.2} ± {:.2})",
            if lost >= 0.0 { "lost" } else { "gained" },
            lost.abs(),
            100.0 * z.k_w_ratio_se,
            z.k_w_ratio,
            z.k_w_ratio_se
        )
    } else {
        format!(
            "{}; {}",
            change("k_w", z.k_w_ratio, z.k_w_ratio_se),
            change("k_θ", z.k_theta_ratio, z.k_theta_ratio_se)
        )
    };
    format!(
        "{name}: contact zone {} of {n} (contact.{}, {:.2} to {:.2} m) {springs}.",
        z.zone + 1,
        z.zone,
        z.from_m,
        z.to_m
    )
}

/// Where no zone is called changed: that none changed where the zones' errors could have
/// shown it, or that the change the frequencies show cannot be placed (`cannot tell`).
fn none_changed(name: &str, l: &Localisation) -> String {
    if !l.grid_disagreements.is_empty() {
        return format!(
            "{name}: cannot tell which contact zone changed: the zones' calls depend on where their boundaries fall (above), so the data do not resolve the change at the zones' length of {:.2} m.",
            zone_length(l)
        );
    }
    if let Some(m) = l.other_minima.first() {
        return other_minimum(name, l, m);
    }
    let t = &l.nested;
    if zones_needed(l) {
        return format!(
            "{name}: cannot tell which contact zone changed: the zones together explain the data better than a uniform change of the moduli alone ({}), but no zone's factor is called changed ({}); the zones' factors are known to ± {} here, too wide to place the change with these points (more points would tell).",
            zones_test(l),
            family(l),
            factor_spread(l)
        );
    }
    if l.frequencies_changed && !l.global.changed {
        return format!(
            "{name}: cannot tell whether the moduli changed uniformly (a temperature difference) or a contact zone changed: the frequencies moved significantly, and a uniform change alone explains the data as well as with the zones beside it ({}), the zones alone as well as with the uniform factor beside them (χ² = {:.1} against {:.1}, p = {:.2} for 1 degree of freedom); no zone's factor is called changed ({}).",
            zones_test(l),
            t.chi2_zones_only,
            t.chi2_both,
            t.uniform_p,
            family(l)
        );
    }
    if l.global.changed {
        return format!(
            "{name}: no contact zone changed: the uniform change alone explains the data as well as with the zones beside it ({}).",
            zones_test(l)
        );
    }
    if l.zones.iter().all(|z| z.separable) {
        format!("{name}: no contact zone changed ({}).", family(l))
    } else {
        format!(
            "{name}: no determinable contact zone changed ({}); the data cannot locate a change in the zones they do not determine (below).",
            family(l)
        )
    }
}

/// "cannot tell" where the zones-only fit has two minima the data allow (`reduced.rs`).
fn other_minimum(name: &str, l: &Localisation, m: &super::reduced::OtherMinimum) -> String {
    let list = |z: &[usize]| {
        if z.is_empty() {
            "none".to_string()
        } else {
            z.iter().map(|&i| ordinal(i)).collect::<Vec<_>>().join(", ")
        }
    };
    let at = |r: &[f64]| {
        r.iter()
            .map(|x| format!("{x:.2}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "{name}: cannot tell which contact zone changed: the zones' fit (the moduli held) has two minima the data allow alike, χ² = {:.1} and {:.1} (within the joint {:.0} % region's Δχ² ≤ {:.1}), calling zone(s) {} at the one and {} at the other (factors {} against {}): a standard error at either describes its own basin only.",
        m.best_chi2,
        m.chi2,
        100.0 * (1.0 - l.family_level),
        m.region,
        list(&m.best_called),
        list(&m.called),
        at(&l.zones.iter().map(|z| z.k_w_ratio).collect::<Vec<_>>()),
        at(&m.ratios[..l.zones.len()])
    )
}

/// The sentence that the zones were read with the moduli held (`reduced.rs`).
fn held_sentence(name: &str, l: &Localisation) -> String {
    let t = &l.nested;
    format!(
        "{name}: the moduli are held at the baseline's: the zones alone fit to χ² = {:.1} against {:.1} with a uniform factor beside them (p = {:.2} for 1 degree of freedom), so the zones are read without it.",
        t.chi2_zones_only, t.chi2_both, t.uniform_p
    )
}

/// The zones together explain the data better than a uniform change alone (`nested.rs`).
fn zones_needed(l: &Localisation) -> bool {
    l.nested.zones_needed(l.family_level)
}

/// The zones' likelihood-ratio test, for the sentences.
fn zones_test(l: &Localisation) -> String {
    let t = &l.nested;
    format!(
        "χ² = {:.1} with the zones, {:.1} without; Δχ² = {:.1} for {:.1} degrees of freedom, p {}",
        t.chi2_both,
        t.chi2_uniform_only,
        t.chi2_uniform_only - t.chi2_both,
        t.zone_dof,
        p_text(t.zones_p)
    )
}

/// "= 3.2e-3", or "< 1e-15" below what a double's tail resolves.
fn p_text(p: f64) -> String {
    if p < 1e-15 {
        "< 1e-15".into()
    } else {
        format!("= {p:.1e}")
    }
}

/// "2 to 46 %": the range of the zones' relative standard errors.
fn factor_spread(l: &Localisation) -> String {
    let (lo, hi) = l
        .zones
        .iter()
        .map(|z| z.k_w_ratio_se.max(z.k_theta_ratio_se) / z.k_w_ratio.min(z.k_theta_ratio))
        .fold((f64::INFINITY, 0f64), |(a, b), x| (a.min(x), b.max(x)));
    format!("{:.0} to {:.0} %", 100.0 * lo, 100.0 * hi)
}

/// The uniform change's sentence, with the nested models' evidence for it (`nested.rs`).
fn uniform_sentence(name: &str, l: &Localisation) -> String {
    let t = &l.nested;
    let (ratio, se) = (
        100.0 * l.global.modulus_ratio,
        100.0 * l.global.modulus_ratio_se,
    );
    if zones_needed(l) {
        format!(
            "{name}: every modulus changed uniformly to {ratio:.2} ± {se:.2} % of the baseline's beside the zones' change (with the moduli held at the baseline's the zones alone fit to χ² = {:.1} against {:.1}, p {} for 1 degree of freedom).",
            t.chi2_zones_only,
            t.chi2_both,
            p_text(t.uniform_p)
        )
    } else {
        format!(
            "{name}: every modulus changed uniformly to {ratio:.2} ± {se:.2} % of the baseline's (a temperature difference, not a zone: a uniform change alone fits to χ² = {:.1} against {:.1} unchanged, p {} for 1 degree of freedom; the zones alone fit to χ² = {:.1} with {} factors for its one and add nothing to it, so the simpler explanation is taken).",
            t.chi2_uniform_only,
            t.chi2_none,
            p_text(t.none_p),
            t.chi2_zones_only,
            l.zones.len() * if l.zones.iter().any(|z| (z.k_w_ratio - z.k_theta_ratio).abs() > 1e-12) { 2 } else { 1 }
        )
    }
}

/// The zones' length, m.
fn zone_length(l: &Localisation) -> f64 {
    l.zones.first().map_or(f64::NAN, |z| z.to_m - z.from_m)
}

/// The sentence on called zones a grid offset by half a zone does not confirm.
fn grid_sentence(name: &str, l: &Localisation) -> Option<String> {
    let d = &l.grid_disagreements;
    (!d.is_empty()).then(|| {
        let each: Vec<String> = d
            .iter()
            .map(|g| {
                format!(
                    "{} reads {:.4} ± {:.4} here and {:.4} ± {:.4} on the offset zones (z = {:+.1})",
                    g.zone.map_or("the uniform factor on the moduli".into(), |z| format!("zone {} with half of each neighbour", ordinal(z))),
                    g.ratio,
                    g.ratio_se,
                    g.offset_ratio,
                    g.offset_ratio_se,
                    g.z
                )
            })
            .collect();
        format!(
            "{name}: no zone is called where, fitted again on zones offset by half a zone, the same stretch of contact reads otherwise beyond Bonferroni's level ({}): the change does not follow these zones' boundaries, and how it divides between neighbouring zones (and the uniform factor fitted beside them) is the grid's, not the data's (resolution no finer than the zones' {:.2} m; --zones with other counts would tell).",
            each.join("; "),
            zone_length(l)
        )
    })
}

/// The family-wise rule the calls were made by, for the sentences.
fn family(l: &Localisation) -> String {
    format!(
        "Holm's rule over {} determined factor(s) and the uniform one, {:.0} % family-wise",
        l.family_size.saturating_sub(1),
        100.0 * l.family_level
    )
}

/// The adequacy sentence where the fit does not explain the data.
fn not_explained(name: &str, l: &Localisation) -> String {
    let a = &l.adequacy;
    format!(
        "{name}: the change is not explained by zone-wise looseness{} and a uniform change of the moduli (χ² = {:.1} for {:.1} degrees of freedom, p = {:.1e}): no contact zone is called changed. The change may be of another kind, or the data noisier than assumed (--shape-noise); {}more points would tell.",
        if l.zones.iter().any(|z| (z.k_w_ratio - z.k_theta_ratio).abs() > 1e-12) {
            " of k_w and k_θ apart"
        } else {
            " of both springs together"
        },
        a.chi2,
        a.dof,
        a.p_value,
        if l.zones.iter().any(|z| (z.k_w_ratio - z.k_theta_ratio).abs() > 1e-12) {
            ""
        } else {
            "--separate or "
        }
    )
}

/// The data-quality gate's sentence (`quality.rs`).
fn cannot_tell(name: &str, l: &Localisation) -> String {
    format!(
        "{name}: cannot tell which contact zone changed: the recordings' shapes are below the quality a located change needs ({}; below MPC {MPC_LIMIT:.2} a shape's phase is mostly noise, below coherence {COHERENCE_LIMIT:.2} its H1s' random error exceeds what their linearised uncertainty describes): no contact zone is called changed.",
        l.quality_doubts.join(", ")
    )
}

/// What the localisation says (see the module's doc).
pub(super) fn zone_sentences(name: &str, l: &Localisation) -> Vec<String> {
    let n = l.zones.len();
    let mut v: Vec<String> = left_out(name, l).into_iter().collect();
    if !l.adequacy.explained {
        v.push(not_explained(name, l));
    } else {
        if l.global.changed {
            v.push(uniform_sentence(name, l));
        }
        if l.moduli_held && l.zones.iter().any(|z| z.changed) {
            v.push(held_sentence(name, l));
        }
        v.extend(
            l.zones
                .iter()
                .filter(|z| z.changed)
                .map(|z| zone_sentence(name, n, z)),
        );
        v.extend(grid_sentence(name, l));
        if !l.quality_doubts.is_empty() {
            v.push(cannot_tell(name, l));
        } else if !l.zones.iter().any(|z| z.changed) {
            v.push(none_changed(name, l));
        }
    }
    v.push(format!(
        "{name}: λ = {:.3} holds {:.0} % of the misfit (χ² = {:.1} of the data for {:.1} degrees of freedom{}): {}.",
        l.lambda,
        100.0 * l.lambda_share,
        l.adequacy.chi2,
        l.adequacy.dof,
        if l.adequacy.testable { format!(", p = {:.2}", l.adequacy.p_value) } else { String::new() },
        if l.lambda_share > 0.5 {
            "the zones' values are mostly the regularisation's, not the data's"
        } else {
            "the zones' values are mostly the data's"
        }
    ));
    let loose: Vec<String> = l
        .zones
        .iter()
        .filter(|z| !z.separable)
        .map(|z| ordinal(z.zone))
        .collect();
    if !loose.is_empty() {
        v.push(format!(
            "{name}: zone(s) {} cannot be determined with these points (standard error of ln k above {SEPARABLE_SE}, or their estimates correlate beyond 0.9 with another zone's): their values are the regularisation's.",
            loose.join(", ")
        ));
    }
    v.extend(l.confused.iter().map(|&(a, b)| format!(
        "{name}: zones {} and {} cannot be told apart with these points (their estimates correlate beyond 0.9).",
        ordinal(a),
        ordinal(b)
    )));
    if let (Some(first), Some(last)) = (l.proposed_points.first(), l.proposed_points.last()) {
        let at: Vec<String> = l
            .proposed_points
            .iter()
            .map(|p| p.point.to_string())
            .collect();
        v.push(format!(
            "{name}: shapes also at {} would bring the worst zone's standard error of ln k from {:.2} to {:.2}.",
            at.join(" and "),
            first.worst_se_before,
            last.worst_se_after
        ));
    }
    v
}

/// A zone as a sentence names it: counted from 1 along the sleeve, with its rotor-file path
/// index (`contact.I`, counted from 0) beside it.
fn ordinal(zone: usize) -> String {
    format!("{} (contact.{zone})", zone + 1)
}

/// The sentence on baseline modes left out of the localisation, if any.
fn left_out(name: &str, l: &Localisation) -> Option<String> {
    (!l.left_out.is_empty()).then(|| {
        format!(
            "{name}: baseline mode(s) {} left out of the localisation: no model mode has their shape (MAC).",
            l.left_out.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
        )
    })
}
