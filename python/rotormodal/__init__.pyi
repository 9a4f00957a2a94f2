"""Type stubs of rotormodal (the native module rotormodal._rotormodal)."""

from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, "PathLike[str]"]
_Json = Dict[str, Any]

class InputError(ValueError):
    """Bad input: a rotor file, recording, path or value that is wrong (the message says which)."""

class Rotor:
    """A validated rotor: the rotor file as written and the model built from it."""

    @staticmethod
    def from_toml(text: str) -> "Rotor":
        """A rotor from the text of a rotor file (TOML)."""
    @property
    def name(self) -> str: ...
    @property
    def length_m(self) -> float:
        """Shaft length, m."""
    @property
    def rigid_body_modes(self) -> int:
        """Zero-frequency (rigid-body) modes."""
    def modes(
        self,
        count: int = 10,
        fmin: Optional[float] = None,
        fmax: Optional[float] = None,
        method: str = "exact",
    ) -> npt.NDArray[np.float64]:
        """Flexible natural frequencies, Hz (the first `count`, or all in [fmin, fmax]);
        method "exact" or "fe"."""
    def shapes(self, x_m: Sequence[float], modes: int = 5) -> npt.NDArray[np.float64]:
        """W at `x_m` (m from the shaft's left end) of the first `modes` modes: modes × points."""
    def with_values(self, values: Mapping[str, Union[float, str]]) -> "Rotor":
        """A new rotor with numbers replaced by dotted path (lengths in the file's units)."""
    def get(self, path: str) -> Optional[float]:
        """The number at a dotted path of the rotor file."""
    def campbell(
        self,
        speeds_rpm: Sequence[float],
        fmax: Optional[float] = None,
        orders: Optional[Sequence[float]] = None,
    ) -> _Json:
        """Whirl frequencies against running speed, as `campbell --format json`."""

class Recording:
    """A recording: channels (time column removed) and their roles."""

    @property
    def source(self) -> str: ...
    @property
    def sample_rate(self) -> float:
        """Hz."""
    @property
    def channel_names(self) -> List[str]: ...
    @property
    def units(self) -> List[str]: ...
    @property
    def roles(self) -> List[str]:
        """"force", "response" or "ignored" per channel."""
    @property
    def data(self) -> npt.NDArray[np.float64]:
        """Samples, channels × samples."""
    @property
    def notes(self) -> List[str]: ...

def load_rotor(path: _Path, set: Optional[Mapping[str, Union[float, str]]] = None) -> Rotor:
    """Reads and validates a rotor file; `set` overrides numbers by dotted path."""

def modes_many(rotors: Sequence[Rotor], count: int = 5) -> npt.NDArray[np.float64]:
    """The first `count` natural frequencies (Hz) of every rotor, on all cores: rotors × count."""

def read_recording(
    path: _Path,
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[Sequence[str]] = None,
    time_unit: Optional[str] = None,
) -> Recording:
    """Reads a recording (.csv .tsv .txt .dat .wav .lvm .npy .uff)."""

_Source = Union[_Path, Recording, npt.NDArray[np.float64]]

def peaks(
    recordings: Union[_Source, Sequence[_Source]],
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[Sequence[str]] = None,
    fmin: Optional[float] = None,
    fmax: Optional[float] = None,
    count: Optional[int] = None,
    min_prominence: Optional[float] = None,
    min_height: Optional[float] = None,
    method: str = "lscf",
) -> _Json:
    """Measured natural frequencies, damping and mode shapes, as `peaks --format json`: method
    "lscf" (the default) the modes of all FRFs together with their shapes (`modes`) and the
    stabilization diagram (`lscf`); "peak" the peak picker's."""

def frf(
    recording: _Source,
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[Sequence[str]] = None,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[Any], Optional[npt.NDArray[np.complex128]], Optional[npt.NDArray[np.float64]]]:
    """(frequencies_hz, H1, H2, coherence), or (frequencies_hz, autospectrum, None, None)."""

def identify(
    rotor: Rotor,
    measured_hz: Sequence[float],
    free: Sequence[str],
    bounds: Optional[Mapping[str, Tuple[float, float]]] = None,
    starts: int = 8,
    seed: int = 2026,
    objective: str = "frequency",
    pairing: str = "order",
) -> _Json:
    """Identified parameters, as `identify --format json`."""

def run_campaign(path: _Path, out: Optional[_Path] = None, keep_going: bool = False) -> _Json:
    """A campaign end to end, as `report.json`."""
