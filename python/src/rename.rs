//! The library's errors with its names of values replaced by the Python parameters': the
//! library names what it was given as the command line and campaign files do (`speeds`,
//! `band`, `count`, `at`); a Python caller passed `speeds_rpm`, `fmin` and `fmax`, `modes`,
//! `against`. The mapping is by the error's typed field or setting, per call, never by its text.

use crate::{err, input};
use pyo3::PyErr;
use rotormodal::model::{ModelError, Rotor, RotorPoint};

/// `name` is `from` or `from[k]`: the rest after `from` (`""` or `"[k]"`).
fn rest<'a>(name: &'a str, from: &str) -> Option<&'a str> {
    let tail = name.strip_prefix(from)?;
    (tail.is_empty() || tail.starts_with('[')).then_some(tail)
}

/// `e` as the Python exception, an `Invalid` field or a `BadSetting` whose library name is a
/// `from` of `names` (or `from[k]`) named as its `to` (`to[k]`); any other error as it is.
pub fn renamed(e: ModelError, names: &[(&str, &str)]) -> PyErr {
    let (name, expected, found) = match &e {
        ModelError::Invalid {
            field,
            expected,
            found,
        } => (field.as_str(), expected, found),
        ModelError::BadSetting {
            setting,
            subject,
            expected,
            found,
        } if subject.is_empty() => (setting.key(), expected, found),
        _ => return err(e),
    };
    for (from, to) in names {
        if let Some(tail) = rest(name, from) {
            return input(format!("{to}{tail}: expected {expected}, found {found}"));
        }
    }
    err(e)
}

/// A count of modes of the parameter `name`: 1 to the library's
/// [`MAX_MODE_COUNT`](rotormodal::model::MAX_MODE_COUNT), refused with the Python words
/// (`hint` says what to pass for more).
pub fn mode_count(name: &str, count: usize, hint: &str) -> Result<usize, PyErr> {
    let most = rotormodal::model::MAX_MODE_COUNT;
    if (1..=most).contains(&count) {
        Ok(count)
    } else {
        Err(input(format!(
            "{name}: expected 1 to {most} modes{hint}, found {count}"
        )))
    }
}

/// Every point located on the rotor, a point off it refused as the parameter `name[k]` (the
/// library names the command line's `at`).
pub fn locate_all(rotor: &Rotor, name: &str, at: &[RotorPoint]) -> Result<(), PyErr> {
    for (k, p) in at.iter().enumerate() {
        match rotor.locate(p) {
            Err(ModelError::BadSetting {
                expected, found, ..
            }) => {
                return Err(input(format!(
                    "{name}[{k}]: expected {expected}, found {found}"
                )))
            }
            Err(e) => return Err(err(e)),
            Ok(_) => {}
        }
    }
    Ok(())
}
