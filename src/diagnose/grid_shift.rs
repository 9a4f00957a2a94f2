//! Whether a localisation's calls are the rotor's or the zone grid's: the same data fitted
//! again on zones offset by half a zone, and each called zone's factor compared with what
//! the offset grid says of the same stretch of contact.
//!
//! N equal zones describe a change only where it follows their boundaries. A loose patch
//! that straddles a boundary, or a truth in finer zones, is fitted by the nearest N-zone
//! profile in the data's metric, which may give a neighbour a gain it never had or put most
//! of a loss in the zone that holds least of it, at standard errors that cover the noise but
//! not this bias (the χ² need not see it: the profile explains the data, only not where it
//! says). The offset grid (a half zone at each end, N − 1 whole ones between, its inner
//! boundaries at the N zones' midpoints) has its boundaries where the first has its middles,
//! so a call that depends on where the boundaries fall comes out differently on it. Both
//! grids are read over the same stretch: the span of the two offset zones that overlap
//! called zone i (zone i and half of each neighbour), each grid's factors averaged over it
//! by length (the stiffness per metre averaged, to first order the equivalent uniform one),
//! their standard errors combined as if independent; a called zone whose stretch differs
//! between the grids by more than Bonferroni's two-sided level over the called zones (at
//! the localisation's family-wise rate) is not called: the data do not resolve the change
//! at the zones' length.
//! Where any called zone is contradicted, no zone stays called: the others are terms of the
//! same grid-dependent division (a zone 1 loss at 30 dB read as zones 2 and 3 at 0.09 and
//! 1.92, contradicted, and zone 5 "gained 25 ± 7 %" beside them). The uniform factor on the moduli is
//! compared the same way (the shipped loosened pair read in four zones, its loose zone cut
//! in two, called "every modulus 100.59 ± 0.13 %"). The offset fit runs only where a zone or
//! the uniform factor is called.

use super::locate::{locate, Localisation, LocateInput, ZoneChange};
use crate::model::{ContactSpec, ContactZoneSpec, ModelError, RotorSpec};

/// A called zone the offset grid does not confirm.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct GridDisagreement {
    /// 0-based zone of the localisation's grid; `None`: the uniform factor on the moduli.
    pub zone: Option<usize>,
    /// Its grid's factor averaged over the zone and half of each neighbour (k_w, or with
    /// `separate` the spring that disagrees more; for the uniform factor, that factor).
    pub ratio: f64,
    /// Its standard error.
    pub ratio_se: f64,
    /// The offset grid's factor over the same stretch.
    pub offset_ratio: f64,
    /// Its standard error.
    pub offset_ratio_se: f64,
    /// The difference over the two combined.
    pub z: f64,
}

/// The model with the sleeve's contact in N + 1 zones offset by half a zone (the module's
/// doc), where the contact is N equal zones of one law; `None` otherwise (zones of their own
/// springs or lengths: no offset grid of the same law exists).
fn offset_model(model: &RotorSpec, sleeve: &str, zones: usize) -> Option<RotorSpec> {
    let mut m = model.clone();
    let s = m.sleeves.iter_mut().find(|s| s.name == sleeve)?;
    let length: f64 = s.sections.iter().map(|x| x.length).sum();
    let z = s.contact.zones(length);
    let (l, kw, kt) = *z.first()?;
    let same = z.len() == zones
        && z.iter()
            .all(|&(a, b, c)| (a - l).abs() <= 1e-9 * l && b == kw && c == kt);
    if !same || zones < 2 {
        return None;
    }
    let zone = |length: f64| ContactZoneSpec {
        length,
        k_w: kw,
        k_theta: kt,
    };
    let mut v = vec![zone(l / 2.0)];
    v.extend((1..zones).map(|_| zone(l)));
    v.push(zone(l / 2.0));
    s.contact = ContactSpec::Zones(v);
    Some(m)
}

/// A spring's (ratio, se) of zone `z`: k_w (`theta` false) or k_θ.
fn spring(z: &ZoneChange, theta: bool) -> (f64, f64) {
    if theta {
        (z.k_theta_ratio, z.k_theta_ratio_se)
    } else {
        (z.k_w_ratio, z.k_w_ratio_se)
    }
}

/// The length-weighted mean of (ratio, se) pairs with weights `w`, the se combined as if
/// independent.
fn weighted(v: &[((f64, f64), f64)]) -> (f64, f64) {
    let total: f64 = v.iter().map(|x| x.1).sum();
    let mean = v.iter().map(|((r, _), w)| r * w).sum::<f64>() / total;
    let var = v.iter().map(|((_, s), w)| (s * w).powi(2)).sum::<f64>();
    (mean, var.sqrt() / total)
}

/// Main zone `i`'s stretch as both grids read it: the span of the offset zones `i` and
/// `i + 1` (which together hold main zone `i` and half of each neighbour), the offset grid's
/// two zones and the main grid's three (the neighbours' halves) each averaged over it by
/// length: ((main's ratio, se), (offset's ratio, se)). Comparing main zone `i` alone with the
/// two offset halves would compare 1 zone's length with 2: a loss exactly on zone `i` at 0.6
/// reads 0.8 on the offset span (offset 0, zone 1 at 60 %, 30 dB: 0.64 ± 0.04 against
/// 0.92 ± 0.06 "disagreed" where both grids fitted the truth).
fn same_stretch(
    main: &[ZoneChange],
    offset: &[ZoneChange],
    i: usize,
    theta: bool,
) -> Option<((f64, f64), (f64, f64))> {
    let (a, b) = (offset.get(i)?, offset.get(i + 1)?);
    let n = main.len();
    // Offset zone 0 and N are half zones.
    let len = |k: usize| if k == 0 || k == n { 0.5 } else { 1.0 };
    let o = weighted(&[(spring(a, theta), len(i)), (spring(b, theta), len(i + 1))]);
    let mut m = vec![(spring(main.get(i)?, theta), 1.0)];
    if i > 0 {
        m.push((spring(&main[i - 1], theta), 0.5));
    }
    if i + 1 < n {
        m.push((spring(&main[i + 1], theta), 0.5));
    }
    Some((weighted(&m), o))
}

/// The called zones of `l` (fitted to `inp`) that the offset grid does not confirm, and
/// whether the offset grid could be fitted at all (`None`: a contact of zones of their own,
/// or nothing called).
///
/// # Errors
/// [`ModelError`] when the offset model cannot be solved.
fn disagreements(
    inp: &LocateInput,
    l: &Localisation,
) -> Result<Option<Vec<GridDisagreement>>, ModelError> {
    let called: Vec<&ZoneChange> = l.zones.iter().filter(|z| z.changed).collect();
    if called.is_empty() && !l.global.changed {
        return Ok(None);
    }
    let Some(model) = offset_model(inp.model, inp.sleeve, inp.zones) else {
        return Ok(None);
    };
    let offset_inp = LocateInput {
        model: &model,
        zones: inp.zones + 1,
        ..inp.clone()
    };
    let offset = locate(&offset_inp)?;
    let level = inp.family_level / (called.len() + usize::from(l.global.changed)) as f64;
    let mut out = Vec::new();
    let (g, o) = (&l.global, &offset.global);
    let d = (g.modulus_ratio - o.modulus_ratio)
        / (g.modulus_ratio_se.powi(2) + o.modulus_ratio_se.powi(2))
            .sqrt()
            .max(1e-300);
    if g.changed && super::family::two_sided(d) < level {
        out.push(GridDisagreement {
            zone: None,
            ratio: g.modulus_ratio,
            ratio_se: g.modulus_ratio_se,
            offset_ratio: o.modulus_ratio,
            offset_ratio_se: o.modulus_ratio_se,
            z: d,
        });
    }
    for z in called {
        let springs: &[bool] = if inp.separate {
            &[false, true]
        } else {
            &[false]
        };
        let worst = springs
            .iter()
            .filter_map(|&theta| {
                let ((r, se), (o, ose)) = same_stretch(&l.zones, &offset.zones, z.zone, theta)?;
                let d = (r - o) / (se * se + ose * ose).sqrt().max(1e-300);
                Some(GridDisagreement {
                    zone: Some(z.zone),
                    ratio: r,
                    ratio_se: se,
                    offset_ratio: o,
                    offset_ratio_se: ose,
                    z: d,
                })
            })
            .max_by(|a, b| a.z.abs().total_cmp(&b.z.abs()));
        if let Some(w) = worst.filter(|w| super::family::two_sided(w.z) < level) {
            out.push(w);
        }
    }
    Ok(Some(out))
}

/// Withdraws every call of `l` where the offset grid contradicts any (the module's doc) and
/// records them in `l.grid_disagreements`.
///
/// # Errors
/// As [`disagreements`].
pub(super) fn withdraw_unconfirmed(
    inp: &LocateInput,
    l: &mut Localisation,
) -> Result<(), ModelError> {
    let Some(d) = disagreements(inp, l)? else {
        return Ok(());
    };
    // Where the offset grid reads any stretch otherwise, the fit's division of the change
    // among the zones is the grid's: a zone the offset grid did not contradict is still one
    // term of that division (offset 31 337, zone 1 at 60 %: zones 2 and 3 contradicted, and
    // zone 5 "gained 25 ± 7 %" to balance them), so no zone is called.
    if !d.is_empty() {
        for z in &mut l.zones {
            z.changed = false;
        }
    }
    // The uniform factor fitted beside zones that do not describe the change takes up part
    // of it (the five-zone truth read in three: "moduli 99.00 ± 0.08 %").
    l.global.changed &= d.is_empty();
    l.grid_disagreements = d;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::offset_model;
    use crate::model::RotorSpec;

    #[test]
    fn the_offset_grid_has_half_zones_at_the_ends_and_the_same_springs_and_length() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/exciter.toml");
        let text = std::fs::read_to_string(path).unwrap();
        let mut s = RotorSpec::from_toml_str(&text, path).unwrap();
        s.split_contact("armature", 5).unwrap();
        let o = offset_model(&s, "armature", 5).unwrap();
        let sleeve = |m: &RotorSpec| {
            m.sleeves
                .iter()
                .find(|s| s.name == "armature")
                .cloned()
                .unwrap()
        };
        let length: f64 = sleeve(&s).sections.iter().map(|x| x.length).sum();
        let a = sleeve(&s).contact.zones(length);
        let b = sleeve(&o).contact.zones(length);
        assert_eq!(b.len(), 6);
        let l = a[0].0;
        let lengths: Vec<f64> = b.iter().map(|z| z.0 / l).collect();
        assert_eq!(lengths, vec![0.5, 1.0, 1.0, 1.0, 1.0, 0.5]);
        assert!(b.iter().all(|z| z.1 == a[0].1 && z.2 == a[0].2));
        // The same rotor: its frequencies agree.
        let f = |m: &RotorSpec| {
            let r = m.build().unwrap();
            crate::model::ExactSolver::new(&r)
                .natural_frequencies(crate::model::SearchLimit::Count {
                    count: 5,
                    fmax_hz: None,
                })
                .unwrap()
                .frequencies_hz
        };
        for (x, y) in f(&s).iter().zip(f(&o)) {
            assert!((x / y - 1.0).abs() < 1e-9, "{x} vs {y}");
        }
        // Zones of their own springs have no offset grid of the same law.
        let mut z = o.clone();
        assert!(offset_model(&z, "armature", 6).is_none());
        z.set_number("sleeves.armature.contact.1.k_w", 1.0).unwrap();
        assert!(offset_model(&z, "armature", 6).is_none());
    }
}
