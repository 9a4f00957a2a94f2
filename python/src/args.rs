//! Arguments of the native methods as users pass them, checked before the library sees them:
//! every refusal is an `InputError` that names the argument and says what was expected and
//! what was found (not pyo3's `TypeError` or `OverflowError` of the conversion).

use crate::input;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyComplex, PyDict, PyFloat, PyInt, PyString};

/// What `v` is, for a message: its type and a short repr.
fn found(v: &Bound<'_, PyAny>) -> String {
    let kind = v
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "object".into());
    let mut text = v.repr().map(|r| r.to_string()).unwrap_or_default();
    if text.chars().count() > 60 {
        text = text.chars().take(57).collect::<String>() + "...";
    }
    format!("{kind} {text}")
}

/// Whether `v` is an integer (a Python or numpy one), not a bool.
fn is_integer(v: &Bound<'_, PyAny>) -> bool {
    !v.is_instance_of::<PyBool>()
        && (v.is_instance_of::<PyInt>() || v.hasattr("__index__").unwrap_or(false))
        && !v.is_instance_of::<PyFloat>()
}

/// A count: an integer of at least 1 (at most `usize`).
pub fn count(name: &str, v: &Bound<'_, PyAny>) -> PyResult<usize> {
    if !is_integer(v) {
        return Err(input(format!(
            "{name}: expected an integer of at least 1, found {}",
            found(v)
        )));
    }
    match v.extract::<i64>() {
        Ok(n) if n >= 1 => usize::try_from(n).map_err(|_| {
            input(format!(
                "{name}: expected an integer of at least 1, found {n}"
            ))
        }),
        Ok(n) => Err(input(format!(
            "{name}: expected an integer of at least 1, found {n}"
        ))),
        Err(_) => Err(input(format!(
            "{name}: expected an integer of at least 1 that fits 64 bits, found {}",
            found(v)
        ))),
    }
}

/// Whether `v` is a complex number (Python's or numpy's, whose `__float__` would drop the
/// imaginary part with a mere warning).
fn is_complex(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyComplex>()
        || v.getattr("dtype")
            .and_then(|d| d.getattr("kind"))
            .and_then(|k| k.extract::<String>())
            .is_ok_and(|k| k == "c")
}

/// A finite real number (a Python or numpy int or float, not a bool, a complex number or a
/// string).
pub fn number(name: &str, v: &Bound<'_, PyAny>) -> PyResult<f64> {
    if is_complex(v) {
        return Err(input(format!(
            "{name}: expected a real number, found {}",
            found(v)
        )));
    }
    let numeric = !v.is_instance_of::<PyBool>()
        && !v.is_instance_of::<PyString>()
        && (v.is_instance_of::<PyFloat>() || is_integer(v) || v.hasattr("__float__")?);
    let x = if numeric {
        v.extract::<f64>().ok()
    } else {
        None
    };
    match x {
        Some(x) if x.is_finite() => Ok(x),
        Some(x) => Err(input(format!(
            "{name}: expected a finite number, found {x}"
        ))),
        None => Err(input(format!(
            "{name}: expected a number, found {}",
            found(v)
        ))),
    }
}

/// An optional finite number (None stays None).
pub fn optional_number(name: &str, v: Option<&Bound<'_, PyAny>>) -> PyResult<Option<f64>> {
    match v {
        Some(v) if !v.is_none() => number(name, v).map(Some),
        _ => Ok(None),
    }
}

/// A string argument.
pub fn text(name: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    v.extract::<String>()
        .map_err(|_| input(format!("{name}: expected a string, found {}", found(v))))
}

/// Numbers: a list, tuple or 1-D array of finite numbers, or one number (one item).
pub fn numbers(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if v.is_instance_of::<PyString>() {
        return Err(input(format!(
            "{name}: expected a list or array of numbers, found {}",
            found(v)
        )));
    }
    if number(name, v).is_ok() {
        return Ok(vec![number(name, v)?]);
    }
    items(name, v)?
        .iter()
        .enumerate()
        .map(|(k, x)| number(&format!("{name}[{k}]"), x))
        .collect()
}

/// The items of a list, tuple, array or other iterable (not a string or a dict).
pub fn items<'py>(name: &str, v: &Bound<'py, PyAny>) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let refuse = || {
        input(format!(
            "{name}: expected a list, tuple or array, found {}",
            found(v)
        ))
    };
    if v.is_instance_of::<PyString>() || v.is_instance_of::<PyDict>() {
        return Err(refuse());
    }
    let iter = v.try_iter().map_err(|_| refuse())?;
    iter.collect::<PyResult<Vec<_>>>().map_err(|_| refuse())
}

/// A dict of dotted paths to numbers or strings (`with_values`, `set`).
pub fn values(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<(String, String)>> {
    let d = v.cast::<PyDict>().map_err(|_| {
        input(format!(
            "{name}: expected a dict of dotted paths to numbers, e.g. {{\"materials.armature.density\": 6035}}, found {}",
            found(v)
        ))
    })?;
    d.iter()
        .map(|(k, x)| {
            let path = k.extract::<String>().map_err(|_| {
                input(format!(
                    "{name}: expected dotted paths (strings) as keys, found {}",
                    found(&k)
                ))
            })?;
            let value = if x.is_instance_of::<PyString>() {
                x.extract::<String>()?
            } else {
                format!("{:?}", number(&format!("{name}[{path:?}]"), &x)?)
            };
            Ok((path, value))
        })
        .collect()
}
