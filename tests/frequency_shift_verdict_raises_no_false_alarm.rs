//! The shift verdict ("has a frequency really moved") on repeats of an unchanged rotor: the
//! exciter, hits at A, B, C, response at C, only the noise drawn anew: five pairs of
//! campaigns, each later one diagnosed against its own baseline, at 40 and at 20 dB (seeds
//! through `common::seed`). Each frequency's uncertainty is its least-squares pole's
//! standard error (0.94–1.35 of the repeats' scatter,
//! `tests/uncertainties_match_the_scatter.rs`), not the spread across model orders (8 times
//! it).
//!
//! Rule: each of the 25 comparisons (5 modes × 5 pairs) is a test at 5 %, and with a
//! baseline of its own each is independent of the others, so an honest uncertainty calls
//! about 1.25 of them significant and 5 or more with P ≈ 0.007 (binomial). (Ten repeats
//! against one shared baseline, as before, are not independent: a baseline drawn 2σ off
//! makes every repeat of that mode significant, and 6 or more of 50 then come up with
//! P ≈ 0.11 for honest uncertainties: offset 7 gave 6, modes 2 and 4 of the one baseline
//! high in every repeat.) The shifts' intervals also hold the 0.03 % test-to-test
//! repeatability, which a synthetic repeat does not have. At most 4 of 25 are allowed; the
//! count and the largest shift over its half-width are printed. And the uncertainty is not
//! the order spread's: at 40 dB the median half-width is below 0.1 % of the frequency. No
//! shift exceeds 3 half-widths (a normal draw does so with P ≈ 3e-9: such a shift is a
//! mode paired with another one).
mod common;

/// Pairs of unchanged campaigns, each later one diagnosed against its own baseline.
const PAIRS: u64 = 5;

fn false_alarms(noise_db: f64) -> (usize, f64, f64) {
    let dir = tempfile::tempdir().unwrap();
    let rotor = common::repo("models/exciter.toml");
    let (mut n, mut worst, mut halves) = (0, 0.0f64, Vec::new());
    for k in 0..PAIRS {
        let base = common::campaign::abc(
            &dir.path().join(format!("b{k}")),
            &rotor,
            noise_db,
            8000 + 10 * k,
        );
        let later = common::campaign::abc(
            &dir.path().join(format!("r{k}")),
            &rotor,
            noise_db,
            8100 + 10 * k,
        );
        let v = common::cli_json(&[
            "diagnose",
            base.to_str().unwrap(),
            later.to_str().unwrap(),
            "--format",
            "json",
            "--quiet",
        ]);
        for c in v["campaigns"].as_array().unwrap() {
            for s in c["shifts"].as_array().unwrap() {
                let (shift, half) = (
                    s["shift_pct"].as_f64().unwrap(),
                    s["uncertainty_pct"].as_f64().unwrap(),
                );
                if s["significant"] == true {
                    n += 1;
                    println!("{noise_db} dB, pair {k}: significant {s}");
                }
                worst = worst.max(shift.abs() / half);
                halves.push(half);
            }
        }
    }
    // At 20 dB a later test now and then misses a mode (offset 1000: one of 50): its
    // comparison is not made, which the count says; at most two of 25 may be missing.
    assert!(
        halves.len() >= 23,
        "{} of 25 comparisons made",
        halves.len()
    );
    halves.sort_by(f64::total_cmp);
    let median = halves[halves.len() / 2];
    println!(
        "{noise_db} dB: {n} of {} shifts significant; largest |shift| / half-width {worst:.2}; half-width median {median:.4} % ({:.4}–{:.4} %)",
        halves.len(),
        halves[0],
        halves[halves.len() - 1]
    );
    assert!(n <= 4, "{n} of 25 shifts of an unchanged rotor significant");
    // A shift of several half-widths is not noise: a mode paired with another (the exciter's
    // modes 2 and 4 look alike at A, B, C and once traded MACs at 20 dB: "+130 %").
    assert!(worst < 3.0, "a shift {worst:.1} times its half-width");
    (n, worst, median)
}

#[test]
fn five_unchanged_pairs_at_40_db_raise_no_more_false_shifts_than_the_level_allows() {
    let (_, _, median) = false_alarms(40.0);
    assert!(median < 0.1, "half-width median {median:.4} %");
}

#[test]
fn five_unchanged_pairs_at_20_db_raise_no_more_false_shifts_than_the_level_allows() {
    false_alarms(20.0);
}
