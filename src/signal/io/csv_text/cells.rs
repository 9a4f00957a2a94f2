//! One cell of delimited text as the DAQ and spreadsheet exports of day one write it: a plain
//! number (`-1.5e-3`), a number in quotes (Excel: `"0,125"`), with a decimal comma (every
//! European Excel and DAQ export, with `;` or tab between the cells), or an absolute
//! timestamp (`2026-03-01 10:15:02.125`) in the time column; and whether a row is a row of
//! units (`s,N,m/s^2`, under the names in Testlab- and catman-like exports).

/// How the cells of one file are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) struct CellRules {
    /// A comma inside a number is its decimal separator (files whose cells are separated by
    /// `;`, tabs or blanks, where a comma cannot separate cells).
    pub decimal_comma: bool,
}

/// `cell` without surrounding blanks and one pair of double quotes.
pub(super) fn unquote(cell: &[u8]) -> (&[u8], bool) {
    let t = super::trim(cell);
    match t {
        [b'"', inner @ .., b'"'] => (super::trim(inner), true),
        _ => (t, false),
    }
}

/// The number in `cell`, by `rules`; timestamps as seconds since 2000-01-01 00:00:00.
pub(super) fn parse_cell(cell: &[u8], rules: CellRules) -> Option<f64> {
    let (c, quoted) = unquote(cell);
    if let Ok(v) = fast_float2::parse::<f64, _>(c) {
        return Some(v);
    }
    let text = std::str::from_utf8(c).ok()?;
    if text.contains(',') && (rules.decimal_comma || quoted) {
        let fixed = if text.contains('.') {
            // Both separators: the later one is the decimal point (`1,234.5`, `1.234,5`).
            if text.rfind('.') > text.rfind(',') {
                text.replace(',', "")
            } else {
                text.replace('.', "").replace(',', ".")
            }
        } else {
            text.replace(',', ".")
        };
        if let Ok(v) = fast_float2::parse::<f64, _>(fixed.as_bytes()) {
            return Some(v);
        }
    }
    timestamp_s(text)
}

/// Whether `cell` holds a timestamp rather than a number.
pub(super) fn is_timestamp(cell: &[u8]) -> bool {
    let (c, _) = unquote(cell);
    fast_float2::parse::<f64, _>(c).is_err()
        && std::str::from_utf8(c).is_ok_and(|t| timestamp_s(t).is_some())
}

/// `YYYY-MM-DD hh:mm:ss(.fff)` (or with `T`, or `/` in the date), or `hh:mm:ss(.fff)` alone,
/// as seconds since 2000-01-01 00:00:00 (a decimal comma in the seconds allowed); ISO 8601's
/// zone suffix (`Z`, `+01:00`, `-0530`, `+02`) is taken off, the time then counting in UTC.
pub(super) fn timestamp_s(text: &str) -> Option<f64> {
    let t = text.trim();
    let (date, time) = match t.split_once([' ', 'T']) {
        Some((d, tm)) => (Some(d.trim()), tm.trim()),
        None => (None, t),
    };
    let (time, offset_s) = zone(time)?;
    let days = match date {
        Some(d) => {
            let p: Vec<&str> = d.split(['-', '/']).collect();
            let [y, m, dd] = p[..] else { return None };
            let (y, m, dd): (i64, i64, i64) = (y.parse().ok()?, m.parse().ok()?, dd.parse().ok()?);
            if !(1..=12).contains(&m) || !(1..=31).contains(&dd) || y < 1900 {
                return None;
            }
            days_from_civil(y, m, dd) - days_from_civil(2000, 1, 1)
        }
        None => 0,
    };
    let p: Vec<&str> = time.split(':').collect();
    let [h, mi, s] = p[..] else { return None };
    let (h, mi): (i64, i64) = (h.parse().ok()?, mi.parse().ok()?);
    let s: f64 = s.replace(',', ".").parse().ok()?;
    if !(0..24).contains(&h) || !(0..60).contains(&mi) || !(0.0..61.0).contains(&s) {
        return None;
    }
    Some(days as f64 * 86400.0 + (h * 3600 + mi * 60) as f64 + s - offset_s)
}

/// `time` without its zone suffix, and the zone's offset from UTC in seconds (0 without one).
/// `None` for a suffix that is no zone.
fn zone(time: &str) -> Option<(&str, f64)> {
    if let Some(t) = time.strip_suffix(['Z', 'z']) {
        return Some((t.trim_end(), 0.0));
    }
    // A sign after the seconds (not the first character: `-` there is no zone).
    let Some(at) = time.rfind(['+', '-']).filter(|&i| i > 0) else {
        return Some((time, 0.0));
    };
    let (clock, z) = (time[..at].trim_end(), &time[at + 1..]);
    let sign = if time[at..].starts_with('-') {
        -1.0
    } else {
        1.0
    };
    let digits: String = z.chars().filter(|c| *c != ':').collect();
    if !digits.chars().all(|c| c.is_ascii_digit()) || !matches!(digits.len(), 2 | 4) {
        return None;
    }
    let h: f64 = digits[..2].parse().ok()?;
    let m: f64 = if digits.len() == 4 {
        digits[2..].parse().ok()?
    } else {
        0.0
    };
    if h > 14.0 || m >= 60.0 {
        return None;
    }
    Some((clock, sign * (h * 3600.0 + m * 60.0)))
}

/// Days from 1970-01-01 of a proleptic Gregorian date (Howard Hinnant's `days_from_civil`).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let mp = (m + 9) % 12;
    let doy = (153 * mp + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

/// Whether every cell of a row is a unit (`s`, `N`, `m/s^2`, `[g]`, `mV/N`) or empty, and one
/// at least is not empty: a units row under the channel names.
pub(super) fn units_row(cells: &[String]) -> bool {
    cells.iter().any(|c| !c.trim().is_empty()) && cells.iter().all(|c| is_unit(c))
}

fn is_unit(cell: &str) -> bool {
    const SYMBOLS: &[&str] = &[
        "s", "ms", "us", "µs", "sec", "n", "kn", "m", "mm", "um", "µm", "g", "kg", "v", "mv", "pa",
        "kpa", "hz", "rad", "deg", "°", "lbf", "in", "ft", "pc", "c", "°c", "k",
    ];
    let c = cell.trim().trim_matches('"').trim();
    let c = c
        .strip_prefix(['[', '('])
        .and_then(|x| x.strip_suffix([']', ')']))
        .unwrap_or(c);
    if c.is_empty() || super::super::units::to_si(c).is_some() {
        // Every unit the reader converts (`mil`, `ips`, `in/s^2`, `kgf`) is a unit here too.
        return true;
    }
    c.split(['/', '*', '·', '^', ' '])
        .map(|t| t.trim_end_matches(|ch: char| ch.is_ascii_digit() || "²³-".contains(ch)))
        .filter(|t| !t.is_empty())
        .all(|t| SYMBOLS.contains(&t.to_lowercase().as_str()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Timestamps against dates whose seconds since 2000 are known (2026-03-01 is day 9556:
    /// 26 years of 365 days and 7 leap days, then 59 days of 2026).
    #[test]
    fn timestamps_count_seconds_from_2000() {
        let t = timestamp_s("2026-03-01 10:15:02.125").unwrap();
        let expected = (26.0 * 365.0 + 7.0 + 59.0) * 86400.0 + 36_902.125;
        assert!((t - expected).abs() < 1e-6, "{t} vs {expected}");
        assert_eq!(timestamp_s("2026-03-01T10:15:02,125"), Some(t));
        assert_eq!(timestamp_s("00:00:01.5"), Some(1.5));
        assert_eq!(timestamp_s("1.5"), None);
        assert_eq!(timestamp_s("2026-13-01 00:00:00"), None);
        // ISO 8601 with a zone: Z is UTC, +01:00 an hour ahead of it.
        assert_eq!(timestamp_s("2026-03-01T10:15:02.125Z"), Some(t));
        assert_eq!(timestamp_s("2026-03-01T11:15:02.125+01:00"), Some(t));
        assert_eq!(timestamp_s("2026-03-01T05:45:02.125-0430"), Some(t));
        assert_eq!(timestamp_s("2026-03-01T10:15:02.125+1:00"), None);
    }

    #[test]
    fn cells_read_as_exports_write_them() {
        let r = CellRules {
            decimal_comma: true,
        };
        assert_eq!(parse_cell(b" 0,125 ", r), Some(0.125));
        assert_eq!(
            parse_cell(b"\"1,5E-3\"", CellRules::default()),
            Some(1.5e-3)
        );
        assert_eq!(
            parse_cell(b"\"1,234.5\"", CellRules::default()),
            Some(1234.5)
        );
        assert_eq!(parse_cell(b"0,125", CellRules::default()), None);
        assert!(units_row(&["s".into(), "N".into(), "m/s^2".into()]));
        assert!(units_row(&["[s]".into(), "[N]".into(), "[g]".into()]));
        assert!(!units_row(&["time".into(), "force".into(), "acc".into()]));
        // Every unit the reader converts is a unit of a units row (`mil` was read as names).
        for u in ["mil", "mils", "ips", "kgf", "in/s^2", "mm/s²", "nm"] {
            assert!(
                units_row(&["s".into(), "V".into(), u.into(), u.into()]),
                "{u}"
            );
        }
    }
}
