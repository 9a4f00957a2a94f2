//! `import rotormodal`: the library's entry points with numpy arrays in and out. Conversion
//! only: every number is computed by the `rotormodal` crate, exactly as the command line does.
//!
//! The package's Python layer (`rotormodal/__init__.py`) wraps the module-level functions:
//! it converts arrays and arguments, and turns the JSON these return into its result classes
//! (`rotormodal/_results.py`); its docstrings carry the examples.
//!
//! The GIL is released while the library computes; `modes_many` spreads its rotors over the
//! machine's cores. Errors of the input raise `rotormodal.InputError` (a `ValueError`) with
//! the library's message; internal failures raise `RuntimeError`.

use numpy::{PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyList;
use rotormodal::identify::{identify as fit, IdentifyOptions, Objective, Pairing, Parameter};
use rotormodal::modal::{analyze_inputs, estimate_files};
use rotormodal::model::campbell::{campbell as campbell_diagram, CampbellOptions, RAD_S_PER_RPM};
use rotormodal::model::fe::{fe_natural_frequencies, FeOptions};
use rotormodal::model::{ExactSolver, Rotor as RustRotor, RotorPoint, RotorSpec, SearchLimit};
use rotormodal::report::{self, Format};
use rotormodal::signal::analysis::{
    analyze_file, analyze_recording, combine_files, ChainOptions, FileResult,
};
use rotormodal::signal::io::{
    read, recording_from_arrays, ForceChannel, Input, ReadOptions, Selector, TimeUnit,
};
use rotormodal::signal::spectrum::Analyzer;
use rotormodal::signal::{Recording as RustRecording, Role};
use std::path::PathBuf;

mod args;
mod fork;
mod more;
mod recording_state;
mod rename;

create_exception!(
    rotormodal,
    InputError,
    PyValueError,
    "Bad input: a rotor file, recording, path or value that is wrong (the message says which)."
);

/// The library's error as a Python exception: `InputError` when the input is at fault.
fn err<E: std::error::Error + 'static>(e: E) -> PyErr {
    let message = e.to_string();
    match rotormodal::error::is_input_error(&e) {
        Some(false) => PyRuntimeError::new_err(message),
        _ => InputError::new_err(message),
    }
}

fn input(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}

/// A serialisable result as JSON text, for `from_json` or the result classes.
fn json_text<T: serde::Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// `rotormodal._results.NAME.from_dict(d)`: a frozen result class over the dict of the JSON.
fn result<'py>(py: Python<'py>, name: &str, d: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    py.import("rotormodal._results")?
        .getattr(name)?
        .call_method1("from_dict", (d,))
}

/// A JSON text as Python objects (dicts, lists, floats), through the standard `json` module.
fn from_json<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

/// A rotor: the rotor file as written (for `with_values`) and the validated model.
#[pyclass(module = "rotormodal", frozen)]
struct Rotor {
    spec: RotorSpec,
    rotor: RustRotor,
}

fn build(spec: RotorSpec) -> PyResult<Rotor> {
    let rotor = spec.build().map_err(err)?;
    Ok(Rotor { spec, rotor })
}

/// Where `Rotor.modes` looks: the band [fmin, fmax] Hz when `fmax` is given, else the first
/// `count`; refused in the parameters' names (both solvers take the band as it is given).
fn limit(count: usize, fmin: Option<f64>, fmax: Option<f64>) -> PyResult<SearchLimit> {
    Ok(match (fmin, fmax) {
        (_, Some(fmax_hz)) => {
            let fmin_hz = fmin.unwrap_or(0.0);
            if !(fmin_hz >= 0.0 && fmin_hz < fmax_hz) {
                return Err(input(format!(
                    "fmin, fmax: expected a band 0 <= fmin < fmax (Hz), found fmin {fmin_hz} Hz, fmax {fmax_hz} Hz"
                )));
            }
            SearchLimit::Band { fmin_hz, fmax_hz }
        }
        (Some(f), None) => {
            return Err(input(format!(
                "fmax: expected the band's upper end (Hz) with fmin {f} Hz, found None (for the first modes, pass count and no fmin)"
            )))
        }
        (None, None) => SearchLimit::Count {
            count: rename::mode_count("count", count, " (for more, a band: fmin=, fmax=)")?,
            fmax_hz: None,
        },
    })
}

fn exact_modes(
    rotor: &RustRotor,
    limit: SearchLimit,
) -> Result<Vec<f64>, rotormodal::model::ModelError> {
    Ok(ExactSolver::new(rotor)
        .natural_frequencies(limit)?
        .frequencies_hz)
}

impl Rotor {
    /// A new rotor with the numbers of `values` set, refused as the parameter `name`
    /// (`with_values`'s `values`, `load_rotor`'s `set`).
    fn set_values(&self, name: &str, values: &Bound<'_, PyAny>) -> PyResult<Rotor> {
        let mut spec = self.spec.clone();
        for (path, text) in args::values(name, values)? {
            spec.set(&path, &text).map_err(|e| bad_set(e, name))?;
        }
        build(spec)
    }
}

/// A dotted path that names no number of the file, as the parameter `name` that gave it (the
/// library names the command line's `--set`).
fn bad_set(e: rotormodal::model::ModelError, name: &str) -> PyErr {
    match e {
        rotormodal::model::ModelError::BadSet { path, message } => {
            input(format!("{name}[{path:?}]: {message}"))
        }
        e => err(e),
    }
}

#[pymethods]
impl Rotor {
    /// A rotor from the text of a rotor file (TOML), as `Rotor.from_toml`; what `pickle`
    /// and `copy` call with `to_toml()`.
    #[new]
    fn new(text: &Bound<'_, PyAny>) -> PyResult<Rotor> {
        Rotor::from_toml(text)
    }

    /// The rotor file as validated, as TOML text (every number as the file gave it or
    /// `with_values` set it): `Rotor(r.to_toml())` is the same rotor, bit for bit.
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&self.spec).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// Pickling ships the rotor file's text: workers of multiprocessing, joblib, Dask or Ray
    /// validate it again into the same rotor.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((slf.get_type().into_any(), (slf.get().to_toml()?,)))
    }

    fn __copy__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        // Frozen: a copy may be the rotor itself.
        slf
    }

    fn __deepcopy__<'py>(slf: PyRef<'py, Self>, _memo: &Bound<'py, PyAny>) -> PyResult<Rotor> {
        build(slf.spec.clone())
    }
    /// A rotor from the text of a rotor file (TOML).
    ///
    /// >>> text = open("models/exciter.toml").read()
    /// >>> rotormodal.Rotor.from_toml(text).rigid_body_modes
    /// 2
    #[staticmethod]
    fn from_toml(text: &Bound<'_, PyAny>) -> PyResult<Rotor> {
        let text = args::text("text", text)?;
        build(RotorSpec::from_toml_str(&text, "<rotor>").map_err(err)?)
    }

    /// The rotor's name.
    #[getter]
    fn name(&self) -> String {
        self.rotor.name().to_string()
    }

    /// Shaft length, m.
    #[getter]
    fn length_m(&self) -> f64 {
        self.rotor.length_m()
    }

    /// Zero-frequency (rigid-body) modes.
    #[getter]
    fn rigid_body_modes(&self) -> usize {
        ExactSolver::new(&self.rotor).rigid_body_modes()
    }

    /// Flexible natural frequencies, Hz: the first `count`, or all in [fmin, fmax] when
    /// `fmax` is given; `method` "exact" (the exact solver) or "fe" (the FE cross-check).
    ///
    /// >>> r = rotormodal.load_rotor("models/exciter.toml")
    /// >>> r.modes(count=3).round(2).tolist()
    /// [111.68, 168.5, 216.36]
    /// >>> r.modes(fmin=300, fmax=700).round(1).tolist()
    /// [387.3, 601.5]
    #[pyo3(signature = (count=None, fmin=None, fmax=None, method=None))]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        count: Option<&Bound<'py, PyAny>>,
        fmin: Option<&Bound<'py, PyAny>>,
        fmax: Option<&Bound<'py, PyAny>>,
        method: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let count = count.map_or(Ok(10), |c| args::count("count", c))?;
        let fmin = args::optional_number("fmin", fmin)?;
        let fmax = args::optional_number("fmax", fmax)?;
        let method = method.map_or(Ok("exact".to_string()), |m| args::text("method", m))?;
        let limit = limit(count, fmin, fmax)?;
        let f = match method.as_str() {
            "exact" => crate::fork::detach(py, || exact_modes(&self.rotor, limit))
                .map_err(|e| rename::renamed(e, &[("band", "fmin, fmax")]))?,
            "fe" => {
                crate::fork::detach(py, || {
                    fe_natural_frequencies(&self.rotor, FeOptions::default(), limit)
                })
                .map_err(err)?
                .frequencies_hz
            }
            other => {
                return Err(input(format!(
                    "method: expected \"exact\" or \"fe\", found \"{other}\""
                )))
            }
        };
        Ok(PyArray1::from_vec(py, f))
    }

    /// The deflection W at `points` for each of the first `modes` flexible modes: an array
    /// (modes × points), each mode normalised so that its largest |W| along all bodies is 1.
    /// A point is a position on the shaft (m from its left end, a number) or on a sleeve,
    /// `"armature@1.57"` (the sleeve's own W, x also from the shaft's left end), as `--at`.
    ///
    /// >>> r = rotormodal.load_rotor("models/exciter.toml")
    /// >>> r.shapes([0.02, 1.57, 3.12], modes=2).round(3).tolist()
    /// [[0.923, 0.077, 0.98], [0.972, 0.062, -0.871]]
    /// >>> r.shapes(["armature@1.57", 1.57], modes=1).shape
    /// (1, 2)
    #[pyo3(signature = (points, modes=None))]
    fn shapes<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        modes: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let modes = rename::mode_count(
            "modes",
            modes.map_or(Ok(5), |m| args::count("modes", m))?,
            "",
        )?;
        // One point alone (a number or "SLEEVE@M") is a list of one, as `--at` takes one.
        let points = if points.is_instance_of::<pyo3::types::PyString>()
            || args::number("points", points).is_ok()
        {
            vec![points.clone()]
        } else {
            args::items("points", points)?
        };
        if points.is_empty() {
            return Err(input(
                "points: expected at least one point (m from the shaft's left end, or \"SLEEVE@M\"), found none",
            ));
        }
        let at = points
            .iter()
            .enumerate()
            .map(|(k, p)| match args::number(&format!("points[{k}]"), p) {
                Ok(x) => Ok(RotorPoint::shaft(x)),
                Err(_) => p
                    .extract::<String>()
                    .map_err(|_| {
                        input(format!(
                            "points[{k}]: expected a number (m) or \"SLEEVE@M\", found {p}"
                        ))
                    })?
                    .parse::<RotorPoint>()
                    .map_err(|e| input(format!("points[{k}]: {e}"))),
            })
            .collect::<PyResult<Vec<_>>>()?;
        rename::locate_all(&self.rotor, "points", &at)?;
        let rows = py
            .detach(|| {
                let solver = ExactSolver::new(&self.rotor);
                exact_modes(
                    &self.rotor,
                    SearchLimit::Count {
                        count: modes,
                        fmax_hz: None,
                    },
                )?
                .iter()
                .map(|f| Ok(solver.mode_shape_at_points(*f, 300, &at)?.1))
                .collect::<Result<Vec<_>, rotormodal::model::ModelError>>()
            })
            .map_err(err)?;
        PyArray2::from_vec2(py, &rows).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// A new rotor with numbers of the file replaced: `{"materials.armature.density": 6035,
    /// ...}` (dotted paths as `--set`, lengths in the file's units).
    ///
    /// >>> r = rotormodal.load_rotor("models/exciter.toml")
    /// >>> r.with_values({"materials.armature.density": 7000}).modes(count=1).round(2).tolist()
    /// [110.09]
    fn with_values(&self, values: &Bound<'_, PyAny>) -> PyResult<Rotor> {
        self.set_values("values", values)
    }

    /// The number at a dotted path of the rotor file (None for an optional number not set).
    ///
    /// >>> rotormodal.load_rotor("models/exciter.toml").get("materials.armature.density")
    /// 6035.0
    fn get(&self, path: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
        self.spec
            .clone()
            .get(&args::text("path", path)?)
            .map_err(|e| match e {
                rotormodal::model::ModelError::BadSet { path, message } => {
                    input(format!("path: {path}: {message}"))
                }
                e => err(e),
            })
    }

    /// Whirl frequencies against running speed (rpm, any sequence or array): a `Campbell`
    /// with `speeds_rpm`, `labels` and `frequencies_hz` and `damping_ratios` as arrays (lines ×
    /// speeds, NaN where a line is absent); `to_dict()` is `campbell --format json`.
    ///
    /// >>> r = rotormodal.load_rotor("models/exciter-bearings.toml")
    /// >>> c = r.campbell([0, 1800, 3600], fmax=150)
    /// >>> c.labels[0], c.speeds_rpm.tolist(), c.frequencies_hz.shape[1]
    /// ('F1', [0.0, 1800.0, 3600.0], 3)
    #[pyo3(signature = (speeds_rpm, fmax=None, orders=None))]
    fn campbell<'py>(
        &self,
        py: Python<'py>,
        speeds_rpm: &Bound<'py, PyAny>,
        fmax: Option<&Bound<'py, PyAny>>,
        orders: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let speeds_rpm = args::numbers("speeds_rpm", speeds_rpm)?;
        if let Some(s) = speeds_rpm.iter().find(|s| **s < 0.0) {
            return Err(input(format!(
                "speeds_rpm: expected speeds of at least 0 rpm, found {s}"
            )));
        }
        let fmax = args::optional_number("fmax", fmax)?;
        if let Some(f) = fmax.filter(|f| *f <= 0.0) {
            return Err(input(format!(
                "fmax: expected a frequency above 0 Hz, found {f}"
            )));
        }
        let orders = match orders {
            Some(o) if !o.is_none() => Some(args::numbers("orders", o)?),
            _ => None,
        };
        let speeds: Vec<f64> = speeds_rpm.iter().map(|s| s * RAD_S_PER_RPM).collect();
        let text = py
            .detach(|| {
                let fmax_hz = match fmax {
                    Some(f) => f,
                    None => {
                        let f = exact_modes(
                            &self.rotor,
                            SearchLimit::Count {
                                count: 6,
                                fmax_hz: None,
                            },
                        )?;
                        1.2 * f.last().copied().unwrap_or(1000.0)
                    }
                };
                let options = CampbellOptions {
                    fmax_hz,
                    orders: orders.unwrap_or_else(|| vec![1.0]),
                };
                let c = campbell_diagram(&self.rotor, &speeds, &options, &|_, _| {})?;
                Ok::<_, rotormodal::model::ModelError>(
                    report::campbell::render(self.rotor.name(), &c, None, Format::Json)
                        .map_err(|e| rotormodal::model::ModelError::Numerical(e.to_string())),
                )
            })
            // The diagram's own refusals (too few speeds, an order of 0) in the Python names.
            .map_err(|e| rename::renamed(e, &[("speeds", "speeds_rpm"), ("orders", "orders")]))?
            .map_err(err)?;
        result(py, "Campbell", from_json(py, &text)?)
    }

    fn __repr__(&self) -> String {
        format!(
            "Rotor({:?}, {:.4} m, {} sleeve(s), {} station(s))",
            self.rotor.name(),
            self.rotor.length_m(),
            self.rotor.sleeves().len(),
            self.rotor.stations().len()
        )
    }
}

/// Reads and validates a rotor file; `set` overrides numbers by dotted path (as `--set`).
#[pyfunction]
#[pyo3(signature = (path, set=None))]
fn load_rotor(path: PathBuf, set: Option<&Bound<'_, PyAny>>) -> PyResult<Rotor> {
    let spec = RotorSpec::from_file(&path).map_err(err)?;
    let r = build(spec)?;
    match set {
        Some(values) if !values.is_none() => r.set_values("set", values),
        _ => Ok(r),
    }
}

/// The first `count` natural frequencies (Hz) of every rotor, on all cores: an array
/// (rotors × count).
#[pyfunction]
#[pyo3(signature = (rotors, count=5))]
fn modes_many<'py>(
    py: Python<'py>,
    rotors: Vec<PyRef<'py, Rotor>>,
    count: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    use rayon::prelude::*;
    let models: Vec<&RustRotor> = rotors.iter().map(|r| &r.rotor).collect();
    let count = rename::mode_count("count", count, "")?;
    let limit = limit(count, None, None)?;
    let rows = crate::fork::detach(py, || {
        models
            .par_iter()
            .map(|r| {
                let mut f = exact_modes(r, limit)?;
                f.resize(count, f64::NAN);
                Ok(f)
            })
            .collect::<Result<Vec<Vec<f64>>, rotormodal::model::ModelError>>()
    })
    .map_err(err)?;
    PyArray2::from_vec2(py, &rows).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// A recording: its channels (the time column removed) and their roles.
#[pyclass(module = "rotormodal", frozen)]
struct Recording {
    rec: RustRecording,
}

#[pymethods]
impl Recording {
    /// The file (or `<array>`).
    #[getter]
    fn source(&self) -> String {
        self.rec.source.clone()
    }

    /// Sample rate, Hz.
    #[getter]
    fn sample_rate(&self) -> f64 {
        self.rec.sample_rate_hz
    }

    /// Channel names, as the file gives them.
    #[getter]
    fn channel_names(&self) -> Vec<String> {
        self.rec.channels.iter().map(|c| c.name.clone()).collect()
    }

    /// Channel units, as the file states them ("" when it does not).
    #[getter]
    fn units(&self) -> Vec<String> {
        self.rec.channels.iter().map(|c| c.unit.clone()).collect()
    }

    /// "force", "response" or "ignored" per channel.
    #[getter]
    fn roles(&self) -> Vec<&'static str> {
        self.rec
            .channels
            .iter()
            .map(|c| match c.role {
                Role::Force => "force",
                Role::Response => "response",
                Role::Ignored => "ignored",
            })
            .collect()
    }

    /// The samples, channels × samples.
    #[getter]
    fn data<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let rows: Vec<Vec<f64>> = self
            .rec
            .channels
            .iter()
            .map(|c| c.samples.clone())
            .collect();
        PyArray2::from_vec2(py, &rows).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// Notes the reader made (channels guessed, metadata skipped).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.rec.notes.clone()
    }

    /// Pickling ships the samples and what the reader found (names, units, roles, notes), so
    /// that workers of multiprocessing, Dask or Ray get the recording as read.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, recording_state::RecordingState)> {
        let rec = &slf.get().rec;
        let channels = rec
            .channels
            .iter()
            .map(|c| {
                let role = match c.role {
                    Role::Force => "force",
                    Role::Response => "response",
                    Role::Ignored => "ignored",
                };
                let bytes: Vec<u8> = c.samples.iter().flat_map(|x| x.to_le_bytes()).collect();
                (
                    c.name.clone(),
                    c.unit.clone(),
                    role.to_string(),
                    bytes,
                    c.full_scale,
                )
            })
            .collect();
        let rebuild = slf
            .py()
            .import("rotormodal._rotormodal")?
            .getattr("_recording")?;
        Ok((
            rebuild,
            (
                rec.source.clone(),
                rec.sample_rate_hz,
                channels,
                rec.notes.clone(),
            ),
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "Recording({:?}, {} Hz, channels {:?})",
            self.rec.source,
            self.rec.sample_rate_hz,
            self.channel_names()
        )
    }
}

fn read_options(
    sample_rate: Option<f64>,
    force: Option<&str>,
    response: Option<Vec<String>>,
    time_unit: Option<&str>,
) -> PyResult<ReadOptions> {
    let time_unit = match time_unit {
        None => None,
        Some("s") => Some(TimeUnit::Seconds),
        Some("ms") => Some(TimeUnit::Milliseconds),
        Some("us") => Some(TimeUnit::Microseconds),
        Some(other) => {
            return Err(input(format!(
                "time_unit: expected \"s\", \"ms\" or \"us\", found \"{other}\""
            )))
        }
    };
    Ok(ReadOptions {
        time_unit,
        sample_rate_hz: sample_rate,
        force: force.map_or(ForceChannel::Auto, ForceChannel::parse),
        response: response
            .unwrap_or_default()
            .iter()
            .map(|s| Selector::parse(s))
            .collect(),
        scale: Vec::new(),
    })
}

/// Reads a recording (.csv .tsv .txt .dat .wav .lvm .npy .uff): `sample_rate` (Hz) for files
/// that do not state it, `force` a channel name or index or "none", `response` channel names
/// or indices, `time_unit` "s", "ms" or "us" for a text file's bare time column.
#[pyfunction]
#[pyo3(signature = (path, sample_rate=None, force=None, response=None, time_unit=None))]
fn read_recording(
    py: Python<'_>,
    path: PathBuf,
    sample_rate: Option<f64>,
    force: Option<&str>,
    response: Option<Vec<String>>,
    time_unit: Option<&str>,
) -> PyResult<Recording> {
    let o = read_options(sample_rate, force, response, time_unit)?;
    match crate::fork::detach(py, || read(&path, &o)).map_err(err)? {
        Input::Time(rec) => Ok(Recording { rec }),
        Input::Frf(_) => Err(input(format!(
            "{}: holds measured FRFs, not time histories; give it to peaks()",
            path.display()
        ))),
    }
}

/// The signal options of `peaks`, `frf` (`--window`, `--exp-end`, `--zero-pad`, `--record`).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct SignalOptions {
    window: String,
    exp_end: f64,
    zero_pad: usize,
    record: Option<f64>,
}

fn chain_options(
    fmin: Option<f64>,
    fmax: Option<f64>,
    min_prominence: Option<f64>,
    min_height: Option<f64>,
    s: &SignalOptions,
) -> PyResult<ChainOptions> {
    use rotormodal::signal::window::WindowKind;
    let mut o = ChainOptions::default();
    if !(s.exp_end > 0.0 && s.exp_end <= 1.0) {
        return Err(input(format!(
            "exp_end: expected a fraction in (0, 1], found {}",
            s.exp_end
        )));
    }
    if s.zero_pad == 0 || s.zero_pad > 64 {
        return Err(input(format!(
            "zero_pad: expected 1 to 64, found {}",
            s.zero_pad
        )));
    }
    if let Some(r) = s.record.filter(|r| !(r.is_finite() && *r > 0.0)) {
        return Err(input(format!(
            "record: expected a positive number of s, found {r}"
        )));
    }
    o.spectrum.window = match s.window.as_str() {
        "exp" => WindowKind::Exponential {
            end_value: s.exp_end,
        },
        "hann" => WindowKind::Hann,
        "flattop" => WindowKind::FlatTop,
        "rect" => WindowKind::Rectangular,
        w => {
            return Err(input(format!(
                "window: expected \"exp\", \"hann\", \"flattop\" or \"rect\", found \"{w}\""
            )))
        }
    };
    o.spectrum.zero_pad = s.zero_pad;
    o.hits.record_s = s.record;
    o.peaks.fmin_hz = fmin;
    o.peaks.fmax_hz = fmax;
    if let Some(p) = min_prominence {
        o.peaks.min_prominence_db = p;
    }
    if let Some(h) = min_height {
        o.peaks.min_height_db = h;
    }
    Ok(o)
}

/// One item of `peaks`: a path, a `Recording`, or a 2-D array (channels × samples).
enum Source {
    Path(PathBuf),
    Recording(RustRecording),
}

fn sources(
    items: &Bound<'_, PyAny>,
    sample_rate: Option<f64>,
    o: &ReadOptions,
) -> PyResult<Vec<Source>> {
    let list: Vec<Bound<'_, PyAny>> = if items.is_instance_of::<PyList>() {
        items.extract()?
    } else {
        vec![items.clone()]
    };
    let mut out = Vec::new();
    for (k, item) in list.iter().enumerate() {
        if let Ok(r) = item.cast::<Recording>() {
            out.push(Source::Recording(r.get().rec.clone()));
        } else if let Ok(a) = item.extract::<PyReadonlyArray2<'_, f64>>() {
            let rate = sample_rate
                .ok_or_else(|| input("an array needs sample_rate (Hz): arrays do not state it"))?;
            let a = a.as_array();
            let channels = a
                .rows()
                .into_iter()
                .enumerate()
                .map(|(i, row)| (format!("ch{i}"), String::new(), row.to_vec()))
                .collect();
            let rec =
                recording_from_arrays(&format!("<array {k}>"), rate, channels, o).map_err(err)?;
            out.push(Source::Recording(rec));
        } else if let Ok(p) = item.extract::<PathBuf>() {
            out.push(Source::Path(p));
        } else {
            return Err(input(format!(
                "item {k}: expected a path, a Recording or a 2-D float array (channels × samples)"
            )));
        }
    }
    Ok(out)
}

/// The sources analysed as the estimator's test: one frequency axis for all, one record
/// length for every recording ([`analyze_inputs`]).
fn analyze_test(
    sources: Vec<Source>,
    o: &ReadOptions,
    chain: &ChainOptions,
) -> PyResult<Vec<FileResult>> {
    let inputs = sources
        .into_iter()
        .map(|s| match s {
            Source::Path(p) => Ok((p.clone(), read(&p, o).map_err(err)?)),
            Source::Recording(r) => Ok((PathBuf::from(&r.source), Input::Time(r))),
        })
        .collect::<PyResult<Vec<_>>>()?;
    analyze_inputs(inputs, chain).map_err(err)
}

fn analyze(
    sources: Vec<Source>,
    o: &ReadOptions,
    chain: &ChainOptions,
) -> PyResult<Vec<FileResult>> {
    let mut analyzer = Analyzer::new();
    sources
        .into_iter()
        .map(|s| match s {
            Source::Path(p) => analyze_file(&p, o, chain, &mut analyzer).map_err(err),
            Source::Recording(r) => analyze_recording(r, chain, &mut analyzer).map_err(err),
        })
        .collect()
}

/// Measured natural frequencies and damping from hammer recordings (paper Table 2): the same
/// dict as `peaks --format json`. `recordings` is a path, a `Recording`, a 2-D array
/// (channels × samples, with `sample_rate`; unnamed channels: the first is the force unless
/// `force` says otherwise) or a list of them. `method="lscf"` (the default, as on the command
/// line) gives the modes of all FRFs together with their shapes over the recordings, and
/// `lscf` with the stabilization diagram; `method="peak"` the peak picker's.
#[pyfunction]
#[pyo3(signature = (recordings, signal, sample_rate=None, force=None, response=None, fmin=None, fmax=None, count=None, min_prominence=None, min_height=None, method="lscf"))]
#[allow(clippy::too_many_arguments)]
fn peaks<'py>(
    py: Python<'py>,
    recordings: &Bound<'py, PyAny>,
    signal: SignalOptions,
    sample_rate: Option<f64>,
    force: Option<&str>,
    response: Option<Vec<String>>,
    fmin: Option<f64>,
    fmax: Option<f64>,
    count: Option<usize>,
    min_prominence: Option<f64>,
    min_height: Option<f64>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let lscf = match method {
        "peak" => false,
        "lscf" => true,
        m => {
            return Err(input(format!(
                "method: expected \"peak\" or \"lscf\", found \"{m}\""
            )))
        }
    };
    let o = read_options(sample_rate, force, response, None)?;
    let chain = chain_options(fmin, fmax, min_prominence, min_height, &signal)?;
    let items = sources(recordings, sample_rate, &o)?;
    let text = crate::fork::detach(py, || -> PyResult<String> {
        let files = if lscf {
            analyze_test(items, &o, &chain)?
        } else {
            analyze(items, &o, &chain)?
        };
        let combined = combine_files(&files, count);
        let estimate = if lscf {
            match estimate_files(&files, fmin, fmax, count) {
                Ok((_, e)) => Some(e),
                // As the command line: a test the estimator cannot take gets the peak
                // picker's modes (the dict says so: no `lscf`, no "method").
                Err(e) if e.is_input_error() => None,
                Err(e) => return Err(err(e)),
            }
        } else {
            None
        };
        report::peaks::render_with(&files, &combined, estimate.as_ref(), Format::Json)
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))
    })?;
    from_json(py, &text)
}

/// The FRFs the estimator fits for these recordings, as `peaks` gathers them (one record
/// length for all, H1 of every response channel): JSON for `rotormodal._results.Frfs`.
#[pyfunction]
#[pyo3(signature = (recordings, signal, sample_rate=None, force=None, response=None))]
fn frf(
    py: Python<'_>,
    recordings: &Bound<'_, PyAny>,
    signal: SignalOptions,
    sample_rate: Option<f64>,
    force: Option<&str>,
    response: Option<Vec<String>>,
) -> PyResult<String> {
    let o = read_options(sample_rate, force, response, None)?;
    let chain = chain_options(None, None, None, None, &signal)?;
    let items = sources(recordings, sample_rate, &o)?;
    crate::fork::detach(py, || {
        let files = analyze_test(items, &o, &chain)?;
        let test = rotormodal::modal::TestFrfs::gather(&files).map_err(err)?;
        more::test_frfs_json(&test, &files)
    })
}

/// Identifies rotor-file numbers from measured frequencies (paper section 5): the same dict as
/// `identify --format json`. `free` are dotted paths; `bounds` maps a path to (lower, upper)
/// in the file's units.
#[pyfunction]
#[pyo3(signature = (rotor, measured_hz, free, bounds=None, starts=8, seed=2026, objective="frequency", pairing="order"))]
#[allow(clippy::too_many_arguments)]
fn identify<'py>(
    py: Python<'py>,
    rotor: &Rotor,
    measured_hz: Vec<f64>,
    free: Vec<String>,
    bounds: Option<std::collections::HashMap<String, (f64, f64)>>,
    starts: usize,
    seed: u64,
    objective: &str,
    pairing: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let bounds = bounds.unwrap_or_default();
    if let Some(k) = bounds.keys().find(|k| !free.contains(k)) {
        return Err(input(format!(
            "bounds: {k} is not among the free parameters"
        )));
    }
    if starts == 0 {
        return Err(input("starts must be at least 1"));
    }
    let objective = match objective {
        "frequency" => Objective::Frequency,
        "condition" => Objective::Condition,
        o => {
            return Err(input(format!(
                "objective: expected \"frequency\" or \"condition\", found \"{o}\""
            )))
        }
    };
    let pairing = match pairing {
        "order" => Pairing::Order,
        "auto" => Pairing::Auto,
        p => {
            return Err(input(format!(
                "pairing: expected \"order\" or \"auto\", found \"{p}\""
            )))
        }
    };
    let mut spec = rotor.spec.clone();
    let params: Vec<Parameter> = free
        .iter()
        .map(|p| Parameter::new(&mut spec, p, bounds.get(p).copied()))
        .collect::<Result<_, _>>()
        .map_err(err)?;
    let o = IdentifyOptions {
        objective,
        pairing,
        starts,
        seed,
        ..IdentifyOptions::default()
    };
    let base = &rotor.spec;
    let text = crate::fork::detach(py, || -> PyResult<String> {
        let r = fit(base, &params, &measured_hz, &o, &mut |_, _| {}).map_err(err)?;
        serde_json::to_value(&r)
            .and_then(|v| serde_json::to_string(&v))
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))
    })?;
    from_json(py, &text)
}

/// Runs a campaign file end to end (recordings → Table 2 → identification → Table 6): the
/// same dict as `report.json`; with `out`, writes the report folder there too.
#[pyfunction]
#[pyo3(signature = (path, out=None, keep_going=false))]
fn run_campaign<'py>(
    py: Python<'py>,
    path: PathBuf,
    out: Option<PathBuf>,
    keep_going: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let text = crate::fork::detach(py, || -> PyResult<String> {
        let r = rotormodal::campaign::run(&path, keep_going, &mut |_| {}).map_err(err)?;
        if let Some(dir) = &out {
            report::campaign::write_folder(&r, dir).map_err(err)?;
        }
        let v = report::campaign::json(&r).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        serde_json::to_string(&v).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    })?;
    from_json(py, &text)
}

#[pymodule]
fn _rotormodal(m: &Bound<'_, PyModule>) -> PyResult<()> {
    fork::register();
    m.add("InputError", m.py().get_type::<InputError>())?;
    m.add_class::<Rotor>()?;
    m.add_class::<Recording>()?;
    m.add_function(wrap_pyfunction!(recording_state::_recording, m)?)?;
    m.add_function(wrap_pyfunction!(load_rotor, m)?)?;
    m.add_function(wrap_pyfunction!(modes_many, m)?)?;
    m.add_function(wrap_pyfunction!(read_recording, m)?)?;
    m.add_function(wrap_pyfunction!(peaks, m)?)?;
    m.add_function(wrap_pyfunction!(frf, m)?)?;
    m.add_function(wrap_pyfunction!(identify, m)?)?;
    m.add_function(wrap_pyfunction!(run_campaign, m)?)?;
    m.add_function(wrap_pyfunction!(more::_estimate_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(more::_diagnose, m)?)?;
    m.add_function(wrap_pyfunction!(more::_mac, m)?)?;
    m.add_function(wrap_pyfunction!(more::_points, m)?)?;
    m.add_function(wrap_pyfunction!(more::_synth, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The library's build stamp, as `rotormodal --version` prints it: the same for a wheel
    // and a binary built from the same source.
    m.add("build", rotormodal::BUILD_LINE)?;
    m.add("_MAX_MODE_COUNT", rotormodal::model::MAX_MODE_COUNT)?;
    Ok(())
}
