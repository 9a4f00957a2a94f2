"""The result classes: small frozen dataclasses over the library's JSON.

One shape of data everywhere: one row per mode (or per FRF, per Campbell line), frequencies
in Hz as float64 arrays, mode shapes as complex128 arrays (modes × points) with the point
names beside them. ``to_dict()`` gives the command line's ``--format json`` dict as it was;
``to_dataframe()`` needs pandas and ``plot()`` matplotlib (imported only when called).
"""

from __future__ import annotations

import copy
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

_F = npt.NDArray[np.float64]
_C = npt.NDArray[np.complex128]


def _pandas() -> Any:
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("to_dataframe() needs pandas: pip install pandas") from e
    return pandas


def _axes(ax: Any) -> Any:
    if ax is not None:
        return ax
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("plot() needs matplotlib: pip install matplotlib") from e
    return plt.subplots()[1]


def _short(points: Tuple[str, ...]) -> List[str]:
    """Point names for a plot's axis: ``recording:channel`` without the recording's folder
    (``hit-A.csv:acceleration``), unless two points would then read the same."""
    short = [os.path.basename(p.rsplit(":", 1)[0]) + (":" + p.rsplit(":", 1)[1] if ":" in p else "") for p in points]
    return short if len(set(short)) == len(short) else list(points)


def _floats(values: Any) -> _F:
    """A JSON list of numbers (null: NaN) as a float64 array."""
    return np.array([np.nan if v is None else v for v in values], dtype=np.float64)


def _frozen(a: Any) -> Any:
    """An array that cannot be written to (a result stays what the library computed)."""
    if isinstance(a, np.ndarray):
        a.flags.writeable = False
    return a


@dataclass(frozen=True)
class _Result:
    _raw: Dict[str, Any] = field(repr=False, compare=False)

    def __post_init__(self) -> None:
        # Frozen all the way down: the dataclass refuses new attributes, and its arrays
        # refuse writes (a view or a copy of one is the caller's to change).
        for name in self.__dataclass_fields__:
            _frozen(getattr(self, name))

    def to_dict(self) -> Dict[str, Any]:
        """The command line's JSON of this result (a copy)."""
        return copy.deepcopy(self._raw)


@dataclass(frozen=True)
class Modes(_Result):
    """Measured modes: ``frequencies_hz`` and ``damping_ratios`` (one per mode), ``shapes``
    (complex, modes × points, largest component 1 at phase 0; no columns for the peak
    picker, which fits no shapes), ``points`` (each column's name: ``recording:channel`` or
    the names ``estimate_modes`` was given), ``method`` ("lscf" or "peak")."""

    frequencies_hz: _F
    damping_ratios: _F
    shapes: _C
    points: Tuple[str, ...]
    method: str

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Modes":
        # The estimator's modes carry shapes; the peak picker's (method "peak") do not.
        modes: List[Dict[str, Any]] = [m for m in d.get("modes") or [] if "shape" in m]
        if "frequencies_hz" in d:  # peaks: the modes of the method the dict names
            f, z = _floats(d["frequencies_hz"]), _floats(d["damping_ratios"])
        else:  # estimate_modes: the estimator's modes
            f = _floats([m["frequency_hz"] for m in modes])
            z = _floats([m["damping_ratio"] for m in modes])
        if modes and len(modes) == len(f):
            points = tuple(f"{c['recording']}:{c['channel']}" for c in modes[0]["shape"])
            shapes = np.array(
                [[complex(c["re"], c["im"]) for c in m["shape"]] for m in modes], dtype=np.complex128
            ).reshape(len(modes), len(points))
        else:
            points, shapes = (), np.zeros((len(f), 0), dtype=np.complex128)
        return cls(d, f, z, shapes, points, str(d.get("method", "lscf" if modes else "peak")))

    def to_dataframe(self) -> Any:
        """One row per mode: frequency_hz, damping_ratio and a complex column per point."""
        pd = _pandas()
        df = pd.DataFrame({"frequency_hz": self.frequencies_hz, "damping_ratio": self.damping_ratios})
        for k, p in enumerate(self.points):
            df[p] = self.shapes[:, k]
        df.index = pd.RangeIndex(1, len(df) + 1, name="mode")
        return df

    def plot(self, ax: Any = None) -> Any:
        """The real part of each mode's shape over the points (or the frequencies without
        shapes); returns the axes."""
        ax = _axes(ax)
        if self.points:
            for k, f in enumerate(self.frequencies_hz):
                ax.plot(range(len(self.points)), self.shapes[k].real, "o-", label=f"{f:.1f} Hz")
            ax.set_xticks(range(len(self.points)), _short(self.points), rotation=30, ha="right")
            ax.set_ylabel("Re φ")
            ax.legend()
        else:
            ax.stem(self.frequencies_hz, self.damping_ratios)
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel("damping ratio")
        return ax


@dataclass(frozen=True)
class Frfs(_Result):
    """The FRFs the estimator fits (what ``peaks`` gathers): ``frequencies_hz`` (lines),
    ``frf`` (complex, FRFs × lines: H1, or free-decay spectra without a force), ``h2`` and
    ``coherence`` (FRFs × lines, None where there is none), ``points`` (``recording:channel``
    of each FRF), ``band_top_hz`` (where every force still excites), ``decay_rate`` (1/s the
    exponential window added to every pole; give it to ``estimate_modes``)."""

    frequencies_hz: _F
    frf: _C
    h2: Optional[_C]
    coherence: Optional[_F]
    points: Tuple[str, ...]
    band_top_hz: float
    decay_rate: float

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Frfs":
        f = _floats(d["frequencies_hz"])
        n = len(f)

        def cplx(re: Any, im: Any) -> _C:
            return (np.array(re, dtype=np.float64) + 1j * np.array(im, dtype=np.float64)).reshape(-1, n)

        h2 = None if d.get("h2") is None else cplx(d["h2"]["re"], d["h2"]["im"])
        g = None if d.get("coherence") is None else np.array(d["coherence"], dtype=np.float64).reshape(-1, n)
        points = tuple(f"{r}:{c}" for r, c in d["labels"])
        return cls(d, f, cplx(d["re"], d["im"]), h2, g, points, float(d["band_top_hz"]), float(d["added_decay_rate"]))

    def to_dataframe(self) -> Any:
        """One row per line, a complex column per FRF."""
        pd = _pandas()
        return pd.DataFrame(self.frf.T, index=pd.Index(self.frequencies_hz, name="frequency_hz"), columns=list(self.points))

    def plot(self, ax: Any = None) -> Any:
        """|FRF| in dB against frequency; returns the axes."""
        ax = _axes(ax)
        for h, p in zip(self.frf, self.points):
            ax.plot(self.frequencies_hz, 20 * np.log10(np.abs(h) + 1e-300), label=p)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("|H| (dB)")
        ax.legend()
        return ax


@dataclass(frozen=True)
class Campbell(_Result):
    """Whirl frequencies against running speed: ``speeds_rpm``, ``labels`` (one per line),
    ``frequencies_hz`` and ``damping_ratios`` (lines × speeds, NaN where a line is absent)
    and ``critical_speeds`` (as the JSON lists them)."""

    speeds_rpm: _F
    labels: Tuple[str, ...]
    frequencies_hz: _F
    damping_ratios: _F
    critical_speeds: Tuple[Dict[str, Any], ...]

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Campbell":
        s = _floats(d["speeds_rpm"])
        lines = d["lines"]
        f = np.array([_floats(x["frequencies_hz"]) for x in lines]).reshape(len(lines), len(s))
        z = np.array([_floats(x.get("damping_ratios", [None] * len(s))) for x in lines]).reshape(len(lines), len(s))
        return cls(d, s, tuple(x["label"] for x in lines), f, z, tuple(d.get("critical_speeds") or ()))

    def to_dataframe(self) -> Any:
        """One row per (line, speed): label, speed_rpm, frequency_hz, damping_ratio."""
        pd = _pandas()
        n = len(self.speeds_rpm)
        return pd.DataFrame(
            {
                "label": np.repeat(self.labels, n),
                "speed_rpm": np.tile(self.speeds_rpm, len(self.labels)),
                "frequency_hz": self.frequencies_hz.ravel(),
                "damping_ratio": self.damping_ratios.ravel(),
            }
        )

    def plot(self, ax: Any = None) -> Any:
        """The Campbell diagram; returns the axes."""
        ax = _axes(ax)
        for label, f in zip(self.labels, self.frequencies_hz):
            ax.plot(self.speeds_rpm, f, label=label)
        ax.set_xlabel("speed (rpm)")
        ax.set_ylabel("frequency (Hz)")
        ax.legend()
        return ax


@dataclass(frozen=True)
class Identification(_Result):
    """Identified rotor-file numbers: ``free`` (dotted paths), ``values`` and
    ``standard_errors`` (one per path, NaN where undetermined), ``measured_hz`` and
    ``model_hz`` of the pairs, ``rms_error_pct``."""

    free: Tuple[str, ...]
    values: _F
    standard_errors: _F
    measured_hz: _F
    model_hz: _F
    rms_error_pct: float

    @property
    def parameters(self) -> Dict[str, float]:
        """{path: value}."""
        return dict(zip(self.free, self.values.tolist()))

    @classmethod
    def from_dict(cls, d: Dict[str, Any], order: Optional[List[str]] = None) -> "Identification":
        free = tuple(order if order is not None else d["parameters"])
        se = d.get("standard_errors") or {}
        pairs = d.get("pairs") or []
        return cls(
            d,
            free,
            _floats([d["parameters"][p] for p in free]),
            _floats([se.get(p) for p in free]),
            _floats([p.get("measured_hz") for p in pairs]),
            _floats([p.get("model_hz") for p in pairs]),
            float(d["rms_error_pct"]),
        )

    def to_dataframe(self) -> Any:
        """One row per free parameter: value, standard_error."""
        pd = _pandas()
        return pd.DataFrame(
            {"value": self.values, "standard_error": self.standard_errors}, index=pd.Index(self.free, name="parameter")
        )

    def plot(self, ax: Any = None) -> Any:
        """Model against measured frequencies of the pairs; returns the axes."""
        ax = _axes(ax)
        ax.plot(self.measured_hz, self.model_hz, "o")
        top = float(np.nanmax(np.r_[self.measured_hz, self.model_hz, 1.0]))
        ax.plot([0, top], [0, top], "k--")
        ax.set_xlabel("measured (Hz)")
        ax.set_ylabel("model (Hz)")
        return ax


@dataclass(frozen=True)
class Campaign(_Result):
    """A campaign end to end: ``modes`` (Table 2, with the shapes at the campaign's points
    where the estimator gave them: columns named by the points), ``identification`` (None
    where the campaign identifies nothing), ``verdict`` and ``warnings``."""

    modes: Modes
    identification: Optional[Identification]
    verdict: Any
    warnings: Tuple[str, ...]

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Campaign":
        ident = d.get("identification")
        fit = None
        if isinstance(ident, dict) and "parameters" in ident and "rms_error_pct" in ident:
            fit = Identification.from_dict(ident)
        table2 = Modes.from_dict(d["table2"])
        # The shapes at the campaign's points (`modal.shapes`, components as [re, im]), in the
        # one layout of `Modes`: modes × points, named by the points.
        at = (d.get("modal") or {}).get("shapes") or {}
        rows = at.get("modes") or []
        if len(rows) == len(table2.frequencies_hz) and rows:
            shapes = np.array([[complex(re, im) for re, im in m["shape"]] for m in rows], dtype=np.complex128)
            table2 = Modes(d["table2"], table2.frequencies_hz, table2.damping_ratios, shapes, tuple(at["points"]), table2.method)
        return cls(
            d,
            table2,
            fit,
            d.get("verdict"),
            tuple(str(w) for w in d.get("warnings") or ()),
        )

    def to_dataframe(self) -> Any:
        """Table 2: one row per mode."""
        return self.modes.to_dataframe()

    def plot(self, ax: Any = None) -> Any:
        """Table 2's modes (``Modes.plot``)."""
        return self.modes.plot(ax)


@dataclass(frozen=True)
class Mac(_Result):
    """The cross-MAC of two campaigns at their shared ``points``: ``matrix`` (first's modes
    × second's), ``first_hz`` and ``second_hz``, ``pairs`` (as the JSON lists them)."""

    matrix: _F
    first_hz: _F
    second_hz: _F
    points: Tuple[str, ...]
    pairs: Tuple[Dict[str, Any], ...]

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Mac":
        a, b = _floats(d["a_hz"]), _floats(d["b_hz"])
        m = np.array(d["matrix"], dtype=np.float64).reshape(len(a), len(b))
        return cls(d, m, a, b, tuple(d["points"]), tuple(d.get("pairs") or ()))

    def to_dataframe(self) -> Any:
        """The matrix, rows and columns labelled by frequency."""
        pd = _pandas()
        return pd.DataFrame(self.matrix, index=pd.Index(self.first_hz, name="first_hz"), columns=pd.Index(self.second_hz, name="second_hz"))

    def plot(self, ax: Any = None) -> Any:
        """The matrix as an image; returns the axes."""
        ax = _axes(ax)
        ax.imshow(self.matrix, vmin=0, vmax=1, cmap="Greys")
        ax.set_xlabel("second (mode)")
        ax.set_ylabel("first (mode)")
        return ax


@dataclass(frozen=True)
class Points(_Result):
    """Proposed measuring points: ``positions_m``, ``frequencies_hz`` of the modes and their
    ``auto_mac`` there (modes × modes); ``against_m`` and ``against_auto_mac`` for the
    current points (None without them); ``standard_errors`` as the JSON gives them."""

    positions_m: _F
    frequencies_hz: _F
    auto_mac: _F
    against_m: Optional[_F]
    against_auto_mac: Optional[_F]
    standard_errors: Optional[Dict[str, Any]]

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Points":
        p, a = d["proposed"], d.get("against")
        return cls(
            d,
            _floats(p["positions_m"]),
            _floats(p["frequencies_hz"]),
            np.array(p["auto_mac"], dtype=np.float64),
            None if a is None else _floats(a["positions_m"]),
            None if a is None else np.array(a["auto_mac"], dtype=np.float64),
            d.get("standard_errors"),
        )

    def to_dataframe(self) -> Any:
        """The AutoMAC at the proposed points, rows and columns labelled by mode."""
        pd = _pandas()
        idx = pd.RangeIndex(1, len(self.frequencies_hz) + 1, name="mode")
        return pd.DataFrame(self.auto_mac, index=idx, columns=idx)

    def plot(self, ax: Any = None) -> Any:
        """The AutoMAC at the proposed points as an image; returns the axes."""
        ax = _axes(ax)
        ax.imshow(self.auto_mac, vmin=0, vmax=1, cmap="Greys")
        ax.set_title("AutoMAC at " + ", ".join(f"{x:.3f} m" for x in self.positions_m))
        return ax


@dataclass(frozen=True)
class Diagnosis(_Result):
    """Later campaigns against a baseline, as ``diagnose --format json`` (``to_dict()``):
    ``shifts`` (the first comparison's paired modes, as the JSON lists them)."""

    shifts: Tuple[Dict[str, Any], ...]

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Diagnosis":
        return cls(d, tuple(d.get("shifts") or ()))

    def to_dataframe(self) -> Any:
        """The first comparison's shifts, one row per paired mode."""
        return _pandas().DataFrame(list(self.shifts))

    def plot(self, ax: Any = None) -> Any:
        """Each shift's numbers as the JSON gives them, against the mode; returns the axes."""
        ax = _axes(ax)
        df = self.to_dataframe().select_dtypes("number")
        for c in df.columns:
            ax.plot(range(1, len(df) + 1), df[c], "o-", label=c)
        ax.set_xlabel("paired mode")
        ax.legend()
        return ax
