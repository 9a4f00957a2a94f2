"""rotormodal: experimental modal testing of rotors, from Python.

The exact Timoshenko rotor model (natural frequencies, mode shapes, Campbell diagrams), the
hammer-test signal chain (recordings to measured modes), the modal estimator on FRFs in
memory, parameter identification, diagnosis of later tests, with numpy arrays in and frozen
result classes out (``to_dict()`` the command line's JSON, ``to_dataframe()`` with pandas,
``plot()`` with matplotlib). Every number is computed by the Rust library, exactly as the
``rotormodal`` command line computes it; the GIL is released while it works.

>>> import rotormodal
>>> rotor = rotormodal.load_rotor("models/exciter.toml")
>>> rotor.modes(count=5).round(2).tolist()
[111.68, 168.5, 216.36, 387.32, 601.49]

Units are SI (Hz, m, s, kg, Pa) except where the rotor file states its own length unit.
Bad input raises :class:`InputError` (a ``ValueError``) with the library's message. Arrays
follow the rule in ``rotormodal._arrays`` (any real dtype, 1-D one channel, channels ×
samples). A :class:`Rotor` pickles (its validated rotor file travels), so multiprocessing,
joblib, Dask and Ray can ship it to workers.
"""

from __future__ import annotations

import json as _json
import os as _os
from typing import Any, Dict, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as _np
import numpy.typing as _npt

from . import _rotormodal as _native
from ._arrays import channels as _channels
from ._arrays import band as _band
from ._arrays import checked as _checked
from ._arrays import finite as _finite
from ._arrays import names as _names
from ._arrays import choice as _choice
from ._arrays import count as _count
from ._arrays import flag as _flag
from ._arrays import path as _path
from ._arrays import seed as _seed
from ._arrays import one_d as _one_d
from ._arrays import optional_count as _optional_count
from ._arrays import rate as _rate
from ._arrays import real as _real
from ._arrays import sources as _sources
from ._results import Campaign, Campbell, Diagnosis, Frfs, Identification, Mac, Modes, Points
from ._rotormodal import InputError, Recording, Rotor

__version__: str = _native.__version__
#: The build stamp: the version, a hash of the library's source and the git commit
#: (``0.1.0+src.3f9a1b2c4d5e (git bf42a97d1)``), exactly what ``rotormodal --version`` prints
#: after the program's name. A wheel and a binary give the same numbers when their ``+src.``
#: hashes are equal; the same version alone does not say so.
build: str = _native.build

#: A path, a ``Recording`` or an array of samples (channels × samples, or 1-D one channel).
Source = Union[str, "_os.PathLike[str]", Recording, _npt.ArrayLike]
#: A path of a file.
PathLike = Union[str, "_os.PathLike[str]"]
#: The response windows (``--window``).
Window = Literal["exp", "hann", "flattop", "rect"]

_WINDOWS = ("exp", "hann", "flattop", "rect")


def _signal(window: str, exp_end: float, zero_pad: int, record: Optional[float]) -> Dict[str, Any]:
    return {
        "window": _choice("window", window, _WINDOWS),
        "exp_end": _finite("exp_end", exp_end),
        "zero_pad": _count("zero_pad", zero_pad),
        "record": _finite("record", record),
    }


def _optional_name(name: str, value: Any) -> Optional[str]:
    """A channel given by name or 0-based index (or "none"), as text for the library."""
    if value is None:
        return None
    if isinstance(value, (int, _np.integer)) and not isinstance(value, bool) and value >= 0:
        return str(int(value))
    if not isinstance(value, str):
        raise InputError(f"{name}: expected a channel name, a 0-based index or \"none\", found {value!r}")
    return value


def _arrays_rated(recordings: Any, scale: Any, sample_rate: Optional[float]) -> Tuple[list, bool]:
    """The sources of ``peaks`` and ``frf``; arrays need ``sample_rate`` (they do not state it)."""
    items, single = _sources("recordings", recordings, scale)
    if sample_rate is None and any(isinstance(i, _np.ndarray) for i in items):
        raise InputError("sample_rate: expected the rate (Hz) of the array's samples (an array does not state it), found None")
    return items, single


def _force(force: Optional[str], single: bool) -> Optional[str]:
    # A one-channel array is a response without a force, unless the caller names one.
    return "none" if force is None and single else force


@_checked
def load_rotor(path: PathLike, set: Optional[Mapping[str, Union[float, str]]] = None) -> Rotor:
    """Reads and validates a rotor file; ``set`` overrides numbers by dotted path (as ``--set``).

    >>> rotormodal.load_rotor("models/exciter.toml", set={"shaft.left": "clamped"}).rigid_body_modes
    0
    """
    if set is not None and not isinstance(set, Mapping):
        raise InputError(f"set: expected a dict of dotted paths to numbers, found {type(set).__name__} {set!r}")
    return _native.load_rotor(_path("path", path), None if set is None else dict(set))


@_checked
def modes_many(rotors: Sequence[Rotor], count: int = 5) -> _npt.NDArray[_np.float64]:
    """The first ``count`` natural frequencies (Hz) of every rotor, on all cores: an array
    (rotors × count).

    >>> r = rotormodal.load_rotor("models/exciter.toml")
    >>> rotormodal.modes_many([r, r.with_values({"materials.armature.density": 7000})], count=2).round(2).tolist()
    [[111.68, 168.5], [110.09, 162.28]]
    """
    n = _count("count", count)
    if n > _native._MAX_MODE_COUNT:
        raise InputError(f"count: expected 1 to {_native._MAX_MODE_COUNT} modes, found {n}")
    if isinstance(rotors, (str, Rotor)) or not isinstance(rotors, Sequence):
        raise InputError(f"rotors: expected a list of Rotor, found {type(rotors).__name__}")
    for k, r in enumerate(rotors):
        if not isinstance(r, Rotor):
            raise InputError(f"rotors[{k}]: expected a Rotor, found {type(r).__name__} {r!r}")
    if not rotors:
        # No rotors, no rows: still `count` columns, as for any other number of rotors.
        return _np.empty((0, n), dtype=_np.float64)
    return _native.modes_many(list(rotors), n)


@_checked
def read_recording(
    path: PathLike,
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[Sequence[str]] = None,
    time_unit: Optional[Literal["s", "ms", "us"]] = None,
) -> Recording:
    """Reads a recording (.csv .tsv .txt .dat .wav .lvm .npy .uff): ``sample_rate`` (Hz) for
    files that do not state it, ``force`` a channel name or index or "none", ``response``
    channel names or indices, ``time_unit`` "s", "ms" or "us" for a bare time column.

    >>> rec = rotormodal.read_recording("recordings/exciter/hit-C.wav")
    >>> rec.sample_rate, rec.channel_names, rec.roles, rec.data.shape
    (2560.0, ['force', 'acceleration'], ['force', 'response'], (2, 30720))
    """
    rate = _rate("sample_rate", sample_rate)
    unit = None if time_unit is None else _choice("time_unit", time_unit, ("s", "ms", "us"))
    return _native.read_recording(
        _path("path", path), rate, _optional_name("force", force), _names("response", response, indices=True), unit
    )


@_checked
def peaks(
    recordings: Union[Source, Sequence[Source]],
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[Sequence[str]] = None,
    fmin: Optional[float] = None,
    fmax: Optional[float] = None,
    count: Optional[int] = None,
    min_prominence: Optional[float] = None,
    min_height: Optional[float] = None,
    method: Literal["lscf", "peak"] = "lscf",
    *,
    scale: Optional[_npt.ArrayLike] = None,
    window: Window = "exp",
    exp_end: float = 0.05,
    zero_pad: int = 1,
    record: Optional[float] = None,
) -> Modes:
    """Measured natural frequencies, damping and shapes from hammer recordings (paper Table
    2): a :class:`Modes`; ``to_dict()`` is ``peaks --format json``. ``recordings`` is a path,
    a ``Recording``, an array (channels × samples with ``sample_rate``; 1-D one response
    channel; any real dtype, integers times ``scale``; unnamed channels: the first is the
    force unless ``force`` says otherwise) or a list or tuple of them. ``method="lscf"`` (the
    default, as on the command line) the estimator's modes of all FRFs together with their
    shapes; ``"peak"`` the peak picker's. ``window`` ("exp", "hann", "flattop", "rect"),
    ``exp_end``, ``zero_pad`` and ``record`` (s) are ``--window``, ``--exp-end``,
    ``--zero-pad`` and ``--record``.

    >>> p = rotormodal.peaks("recordings/exciter/hit-C.wav", fmax=1000)
    >>> p.frequencies_hz.round(1).tolist(), p.shapes.shape
    ([103.1, 173.4, 232.8, 389.1, 610.9], (5, 1))
    """
    sample_rate = _rate("sample_rate", sample_rate)
    method = _choice("method", method, ("lscf", "peak"))
    items, single = _arrays_rated(recordings, scale, sample_rate)
    text = _native.peaks(
        items,
        _signal(window, exp_end, zero_pad, record),
        sample_rate,
        _force(_optional_name("force", force), single),
        _names("response", response, indices=True),
        *_band(fmin, fmax),
        _optional_count("count", count),
        _finite("min_prominence", min_prominence),
        _finite("min_height", min_height),
        method,
    )
    return Modes.from_dict(text if isinstance(text, dict) else _json.loads(text))


@_checked
def frf(
    recordings: Union[Source, Sequence[Source]],
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[Sequence[str]] = None,
    *,
    scale: Optional[_npt.ArrayLike] = None,
    window: Window = "exp",
    exp_end: float = 0.05,
    zero_pad: int = 1,
    record: Optional[float] = None,
) -> Frfs:
    """The FRFs the estimator fits for these recordings (one or a list, as ``peaks`` takes
    them): one record length for all hits, H1 of every response channel. A :class:`Frfs`;
    ``estimate_modes(r.frf, r.frequencies_hz, fmin=..., fmax=..., decay_rate=r.decay_rate)``
    gives the modes ``peaks`` gives.

    >>> r = rotormodal.frf("recordings/exciter/hit-C.wav")
    >>> r.frf.shape == (1, len(r.frequencies_hz)), r.frf.dtype
    (True, dtype('complex128'))
    """
    sample_rate = _rate("sample_rate", sample_rate)
    items, single = _arrays_rated(recordings, scale, sample_rate)
    text = _native.frf(
        items,
        _signal(window, exp_end, zero_pad, record),
        sample_rate,
        _force(_optional_name("force", force), single),
        _names("response", response, indices=True),
    )
    return Frfs.from_dict(_json.loads(text))


@_checked
def estimate_modes(
    frf: _npt.ArrayLike,
    frequency_hz: _npt.ArrayLike,
    *,
    fmin: float,
    fmax: float,
    reference: Optional[int] = None,
    count: Optional[int] = None,
    decay_rate: float = 0.0,
    outputs: Optional[Sequence[str]] = None,
    inputs: Optional[Sequence[str]] = None,
) -> Modes:
    """The modal estimator (LSCF, stabilization, maximum-likelihood refinement, LSFD: what
    ``peaks`` runs) on FRFs in memory, as sdypy-EMA's ``Model(frf, freq)`` or pyFRF give
    them: ``frf`` complex, FRFs × lines (each FRF its own output of one reference: a roving
    hammer or one accelerometer) or outputs × inputs × lines (a poly-reference fit over the
    inputs; ``reference=k`` fits input k alone); ``frequency_hz`` the lines (ascending Hz);
    the band [fmin, fmax] Hz; ``count`` keeps the strongest; ``decay_rate`` (1/s) a response
    window added to every pole (``Frfs.decay_rate``; 0 for FRFs not windowed). Shape columns
    are named ``output:input`` (``outputs`` and ``inputs`` name them; default o0…, i0…).

    >>> r = rotormodal.frf(["recordings/exciter/hit-A.csv", "recordings/exciter/hit-C.wav"])
    >>> m = rotormodal.estimate_modes(r.frf, r.frequencies_hz, fmin=20, fmax=700, decay_rate=r.decay_rate)
    >>> m.frequencies_hz.round(1).tolist()
    [103.1, 173.4, 232.8, 389.1, 610.9]
    """
    h = _np.asarray(frf)
    if h.size == 0:
        # Before the dtype: an empty list has no complex dtype, and it is empty, not real.
        raise InputError(f"frf: expected FRFs, found an empty array of shape {h.shape}")
    if h.dtype.kind != "c":
        # A real array is at best the real part or the magnitude of an FRF: the poles cannot
        # be had from it, and fitting it as complex gives a confident wrong answer.
        raise InputError(
            f"frf: expected complex FRFs, found dtype {h.dtype} (pass the complex FRF, not its real part or magnitude)"
        )
    lo, hi = _band(fmin, fmax)
    if lo is None or hi is None:
        raise InputError("fmin, fmax: expected the band in Hz, found None")
    f = _real("frequency_hz", frequency_hz)
    if f.ndim != 1:
        raise InputError(f"frequency_hz: expected a 1-D array of lines, found {f.ndim}-D")
    if f.size == 0:
        raise InputError("frequency_hz: expected the lines (Hz) of the FRFs, found an empty array")
    names_given = {"outputs": _names("outputs", outputs), "inputs": _names("inputs", inputs)}
    for name, n in (("outputs", h.shape[0]), ("inputs", h.shape[1] if h.ndim == 3 else 1)):
        given = names_given[name]
        if given is not None and len(given) != n:
            raise InputError(f"{name}: expected {n} names (one per {name[:-1]} of frf), found {len(given)}")
    outputs, inputs = names_given["outputs"], names_given["inputs"]
    if h.ndim == 3 and reference is not None:
        if not (isinstance(reference, (int, _np.integer)) and 0 <= reference < h.shape[1]):
            raise InputError(f"reference: expected an input index 0 to {h.shape[1] - 1}, found {reference!r}")
        h = h[:, reference : reference + 1, :]
        inputs = None if inputs is None else [list(inputs)[reference]]
    elif reference is not None:
        raise InputError("reference: only for an outputs × inputs × lines array (this one is FRFs × lines)")
    if h.ndim == 2:
        h = h[:, None, :]
    if h.ndim != 3:
        raise InputError(f"frf: expected FRFs × lines or outputs × inputs × lines, found {h.ndim}-D")
    if h.shape[-1] != len(f):
        hint = " (lines × FRFs: transpose it, pass frf.T)" if h.shape[0] == len(f) else ""
        raise InputError(f"frf: expected {len(f)} lines (as frequency_hz) on the last axis, found {h.shape[-1]}{hint}")
    o, i = h.shape[0], h.shape[1]
    if h.size == 0:
        raise InputError(f"frf: expected FRFs, found an empty array of shape {h.shape}")
    if not _np.all(_np.isfinite(h)):
        at = tuple(int(k) for k in _np.argwhere(~_np.isfinite(h))[0])
        raise InputError(f"frf: expected finite values, found {h[at]} at index {at}")
    silent = [k for k in range(o * i) if not _np.any(h.reshape(o * i, -1)[k])]
    if silent:
        which = "every FRF is" if len(silent) == o * i else f"FRF {silent[0]} (row {silent[0]} of outputs·inputs) is"
        raise InputError(f"frf: {which} zero at every line; expected a measured FRF (nothing to fit in a zero)")
    if i > 1:
        # A poly-reference fit solves for the inputs together: inputs whose FRFs are
        # proportional (the same hit twice, a column copied) leave it singular.
        sv = _np.linalg.svd(h.transpose(1, 0, 2).reshape(i, -1), compute_uv=False)
        if sv[-1] <= 1e-9 * sv[0]:
            rank = int(_np.sum(sv > 1e-9 * sv[0]))
            raise InputError(
                f"frf: expected linearly independent inputs (references) for a poly-reference fit, found {i} inputs of rank {rank} "
                f"(one input's FRFs are a combination of the others'); drop the repeated input or fit one with reference=k"
            )
    # (min and max: a descending axis is the library's to name, line by line.)
    if not _np.any((f >= lo) & (f <= hi)) or hi <= f.min() or lo >= f.max():
        raise InputError(
            f"fmin, fmax: expected a band inside the lines of frequency_hz ({f.min():g} to {f.max():g} Hz), found {lo:g} to {hi:g} Hz"
        )
    names_o = [f"o{k}" for k in range(o)] if outputs is None else outputs
    names_i = [f"i{k}" for k in range(i)] if inputs is None else inputs
    labels = [(a, b) for a in names_o for b in names_i]
    matrix = _np.ascontiguousarray(h.reshape(o * i, len(f)), dtype=_np.complex128)
    text = _native._estimate_matrix(
        matrix, _np.ascontiguousarray(f), i, labels, lo, hi, _optional_count("count", count), _finite("decay_rate", decay_rate, minimum=0.0, unit="1/s")
    )
    return Modes.from_dict(_json.loads(text))


@_checked
def identify(
    rotor: Rotor,
    measured_hz: _npt.ArrayLike,
    free: Sequence[str],
    bounds: Optional[Mapping[str, Tuple[float, float]]] = None,
    starts: int = 8,
    seed: int = 2026,
    objective: Literal["frequency", "condition"] = "frequency",
    pairing: Literal["order", "auto"] = "order",
) -> Identification:
    """Identifies rotor-file numbers from measured frequencies (paper section 5): an
    :class:`Identification`; ``to_dict()`` is ``identify --format json``. ``free`` are dotted
    paths; ``bounds`` maps a path to (lower, upper) in the file's units.

    >>> r = rotormodal.load_rotor("models/exciter.toml")
    >>> fit = rotormodal.identify(r, [103.1, 173.4, 232.8, 389.1, 610.9],
    ...     ["materials.armature.density", "sleeves.armature.contact.k_w"], starts=2)
    >>> fit.rms_error_pct < 10, fit.free
    (True, ('materials.armature.density', 'sleeves.armature.contact.k_w'))
    """
    measured = _one_d("measured_hz", measured_hz, "measured frequencies", "Hz", above=0.0)
    free_paths = _names("free", free, allow_empty=True) or []
    if not free_paths:
        raise InputError("free: expected at least one dotted path to identify, found none")
    twice = [p for k, p in enumerate(free_paths) if p in free_paths[:k]]
    if twice:
        raise InputError(f"free: expected each dotted path once, found {twice[0]!r} twice")
    if not isinstance(rotor, Rotor):
        raise InputError(f"rotor: expected a Rotor, found {type(rotor).__name__}")
    d = _native.identify(
        rotor,
        measured,
        free_paths,
        _bounds(bounds),
        _count("starts", starts),
        _seed("seed", seed),
        _choice("objective", objective, ("frequency", "condition")),
        _choice("pairing", pairing, ("order", "auto")),
    )
    return Identification.from_dict(d, free_paths)


def _bounds(bounds: Any) -> Optional[Dict[str, Tuple[float, float]]]:
    """``{path: (lower, upper)}``, each a pair of finite numbers with lower < upper."""
    if bounds is None:
        return None
    if not isinstance(bounds, Mapping):
        raise InputError(f"bounds: expected a dict of dotted paths to (lower, upper), found {type(bounds).__name__}")
    out: Dict[str, Tuple[float, float]] = {}
    for k, v in bounds.items():
        if not isinstance(v, (tuple, list, _np.ndarray)) or len(v) != 2:
            raise InputError(f"bounds[{k!r}]: expected (lower, upper), found {v!r}")
        lo, hi = _finite(f"bounds[{k!r}] lower", v[0]), _finite(f"bounds[{k!r}] upper", v[1])
        assert lo is not None and hi is not None
        if not 0 < lo < hi:
            raise InputError(f"bounds[{k!r}]: expected 0 < lower < upper, found ({lo:g}, {hi:g})")
        out[str(k)] = (lo, hi)
    return out


@_checked
def run_campaign(path: PathLike, out: Optional[PathLike] = None, keep_going: bool = False) -> Campaign:
    """Runs a campaign file end to end (recordings → Table 2 → identification → Table 6): a
    :class:`Campaign`; ``to_dict()`` is ``report.json``; with ``out``, writes the report
    folder there too.

    >>> report = rotormodal.run_campaign("recordings/exciter/test.toml")
    >>> report.modes.frequencies_hz.round(1).tolist()
    [103.1, 173.4, 232.8, 389.1, 610.9]
    """
    return Campaign.from_dict(
        _native.run_campaign(_path("path", path), None if out is None else _path("out", out), _flag("keep_going", keep_going))
    )


@_checked
def diagnose(
    baseline: PathLike,
    campaigns: Union[PathLike, Sequence[PathLike]],
    *,
    confidence: float = 0.95,
    repeatability_pct: float = 0.03,
    locate: Optional[str] = None,
    zones: int = 5,
    separate: bool = False,
    shape_noise: Optional[float] = None,
) -> Diagnosis:
    """Later campaigns of a rotor against its baseline campaign, as ``rotormodal diagnose``
    (``to_dict()`` its JSON): ``campaigns`` a path or a list of them; ``locate`` a sleeve's
    contact (``"sleeves.armature.contact"``) to locate the change along in ``zones``."""
    confidence = _finite("confidence", confidence) or 0.0
    repeatability_pct = _finite("repeatability_pct", repeatability_pct) or 0.0
    if shape_noise is not None:
        shape_noise = _finite("shape_noise", shape_noise)
    if not 0.5 < confidence < 1.0:
        raise InputError(f"confidence: expected a probability between 0.5 and 1 (e.g. 0.95), found {confidence}")
    if not 0.0 <= repeatability_pct < 100.0:
        raise InputError(f"repeatability_pct: expected a percentage from 0 (e.g. 0.03), found {repeatability_pct}")
    if shape_noise is not None and not (shape_noise > 0 and _np.isfinite(shape_noise)):
        raise InputError(f"shape_noise: expected a positive number (e.g. 0.01), found {shape_noise}")
    name = None
    if locate is not None:
        if not isinstance(locate, str):
            raise InputError(f"locate: expected sleeves.NAME.contact (e.g. sleeves.armature.contact), found {locate!r}")
        parts = locate.split(".")
        if len(parts) != 3 or parts[0] != "sleeves" or parts[2] != "contact":
            raise InputError(f"locate: expected sleeves.NAME.contact (e.g. sleeves.armature.contact), found {locate}")
        name = parts[1]
    later = [campaigns] if isinstance(campaigns, (str, _os.PathLike)) else campaigns
    if not isinstance(later, (list, tuple)) or not later:
        raise InputError(f"campaigns: expected a later campaign's path or a list of them, found {campaigns!r}")
    later = [_path(f"campaigns[{k}]", c) for k, c in enumerate(later)]
    text = _native._diagnose(
        _path("baseline", baseline), later, confidence, repeatability_pct / 100.0, name,
        _count("zones", zones), _flag("separate", separate), shape_noise,
    )
    return Diagnosis.from_dict(_json.loads(text))


@_checked
def mac(first: PathLike, second: PathLike) -> Mac:
    """Two campaigns' modes paired by the cross-MAC of their estimated shapes at their shared
    points, as ``rotormodal mac`` (``to_dict()`` its JSON)."""
    return Mac.from_dict(_json.loads(_native._mac(_path("first", first), _path("second", second))))


@_checked
def points(
    rotor: Rotor,
    count: int = 3,
    modes: int = 5,
    against: Optional[_npt.ArrayLike] = None,
    free: Sequence[str] = (),
    frequency_noise: float = 0.05,
    shape_noise: float = 0.01,
) -> Points:
    """Measuring points that tell the first ``modes`` modes apart, as ``rotormodal points``
    (``to_dict()`` its JSON): ``against`` the current points (m) to compare; ``free`` dotted
    paths for the standard errors each set of points could give them.

    >>> r = rotormodal.load_rotor("models/exciter.toml")
    >>> len(rotormodal.points(r, count=3, modes=3).positions_m)
    3
    """
    count = _count("count", count, minimum=2)
    for name, v in (("frequency_noise", frequency_noise), ("shape_noise", shape_noise)):
        x = _finite(name, v)
        if x is None or x <= 0:
            raise InputError(f"{name}: expected a number above 0, found {v!r}")
    if not isinstance(rotor, Rotor):
        raise InputError(f"rotor: expected a Rotor, found {type(rotor).__name__}")
    at = None if against is None else _one_d("against", against, "positions (m from the shaft's left end)", "m", above=None)
    text = _native._points(rotor, _count("count", count), _count("modes", modes), at, _names("free", free, allow_empty=True) or [], frequency_noise, shape_noise)
    return Points.from_dict(_json.loads(text))


@_checked
def synth(
    rotor: Rotor,
    hit: Union[float, str],
    response: Union[float, str],
    *,
    modes: int = 8,
    frequencies: Optional[_npt.ArrayLike] = None,
    damping: _npt.ArrayLike = 0.008,
    sample_rate: float = 2560.0,
    duration: float = 12.0,
    hits: int = 3,
    pulse_ms: float = 1.0,
    force: float = 2000.0,
    noise_db: Optional[float] = None,
    clip: Optional[float] = None,
    seed: int = 1,
) -> Recording:
    """A synthetic hammer test of the rotor, as ``rotormodal synth`` (without writing a file):
    a ``Recording`` (force in N, acceleration in m/s²) for ``peaks``. ``hit`` and
    ``response`` are positions (m from the shaft's left end) or ``"SLEEVE@M"``.

    >>> r = rotormodal.load_rotor("models/exciter.toml")
    >>> rec = rotormodal.synth(r, 0.02, 3.12, modes=3, duration=6)
    >>> rec.roles, rotormodal.peaks(rec, fmax=300).frequencies_hz.round(1).tolist()
    (['force', 'response'], [111.7, 168.5, 216.4])
    """
    if not isinstance(rotor, Rotor):
        raise InputError(f"rotor: expected a Rotor, found {type(rotor).__name__}")
    for name, v in (("hit", hit), ("response", response)):
        if isinstance(v, bool) or not isinstance(v, (str, int, float, _np.integer, _np.floating)):
            raise InputError(f"{name}: expected a position in m (1.57) or \"SLEEVE@M\", found {v!r}")
    sample_rate, duration, pulse_ms = (_finite(n, v) or 0.0 for n, v in (("sample_rate", sample_rate), ("duration", duration), ("pulse_ms", pulse_ms)))
    force, noise_db, clip = _finite("force", force) or 0.0, _finite("noise_db", noise_db), _finite("clip", clip)
    if not force > 0:
        raise InputError(f"force: expected a peak force above 0 N, found {force:g} N")
    checks = [
        ("sample_rate", sample_rate, 100.0 <= sample_rate <= 1e6),
        ("duration", duration, 0.5 < duration <= 3600.0),
        ("pulse_ms", pulse_ms, 0.0 < pulse_ms < 100.0),
        ("noise_db", noise_db, noise_db is None or (_np.isfinite(noise_db) and noise_db >= 0)),
        ("clip", clip, clip is None or 0.0 < clip <= 1.0),
    ]
    for name, v, ok in checks:
        if not ok:
            ranges = {"sample_rate": "100 to 1e6 Hz", "duration": "above 0.5 to 3600 s", "pulse_ms": "above 0 to below 100 ms", "noise_db": "at least 0 dB", "clip": "above 0 to 1"}
            raise InputError(f"{name}: expected {ranges[name]}, found {v}")
    z = _real("damping", damping).ravel().tolist()
    # Given, the frequencies replace the model's first len(frequencies) (``modes`` is then not used).
    fr = None if frequencies is None else _one_d("frequencies", frequencies, "natural frequencies", "Hz", above=0.0)
    return _native._synth(
        rotor, str(hit), str(response), _count("modes", modes), fr, z, float(sample_rate), float(duration),
        _count("hits", hits), float(pulse_ms), float(force), noise_db, clip, _seed("seed", seed),
    )


__all__ = [
    "Campaign",
    "Campbell",
    "Diagnosis",
    "Frfs",
    "Identification",
    "InputError",
    "Mac",
    "Modes",
    "Points",
    "Recording",
    "Rotor",
    "__version__",
    "diagnose",
    "estimate_modes",
    "frf",
    "identify",
    "load_rotor",
    "mac",
    "modes_many",
    "peaks",
    "points",
    "read_recording",
    "run_campaign",
    "synth",
]
