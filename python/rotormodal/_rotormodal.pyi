"""Type stubs of the native module rotormodal._rotormodal (the public API is rotormodal)."""

from os import PathLike
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._results import Campbell

_Path = Union[str, "PathLike[str]"]
_Point = Union[float, str]

__version__: str
build: str
_MAX_MODE_COUNT: int

class InputError(ValueError):
    """Bad input: a rotor file, recording, path or value that is wrong (the message says which)."""

class Rotor:
    """A validated rotor: the rotor file as written and the model built from it. Pickles and
    deep-copies (its validated rotor file travels)."""

    def __init__(self, text: str) -> None: ...
    @staticmethod
    def from_toml(text: str) -> "Rotor":
        """A rotor from the text of a rotor file (TOML)."""
    def to_toml(self) -> str:
        """The validated rotor file as TOML text."""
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
        method: Literal["exact", "fe"] = "exact",
    ) -> npt.NDArray[np.float64]:
        """Flexible natural frequencies, Hz (the first `count`, or all in [fmin, fmax])."""
    def shapes(
        self,
        points: Union[float, str, Sequence[Union[float, str]], npt.NDArray[np.floating[Any]]],
        modes: int = 5,
    ) -> npt.NDArray[np.float64]:
        """W at `points` (m from the shaft's left end, or "SLEEVE@M"; one alone is a list of
        one) of the first `modes` modes: modes × points."""
    def with_values(self, values: Mapping[str, Union[float, str]]) -> "Rotor":
        """A new rotor with numbers replaced by dotted path (lengths in the file's units)."""
    def get(self, path: str) -> Optional[float]:
        """The number at a dotted path of the rotor file."""
    def campbell(
        self,
        speeds_rpm: npt.ArrayLike,
        fmax: Optional[float] = None,
        orders: Optional[npt.ArrayLike] = None,
    ) -> Campbell:
        """Whirl frequencies against running speed (rpm)."""
    def __copy__(self) -> "Rotor": ...
    def __deepcopy__(self, memo: Any) -> "Rotor": ...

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

def load_rotor(path: _Path, set: Optional[Mapping[str, Union[float, str]]] = None) -> Rotor: ...
def modes_many(rotors: List[Rotor], count: int = 5) -> npt.NDArray[np.float64]: ...
def read_recording(
    path: _Path,
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[List[str]] = None,
    time_unit: Optional[str] = None,
) -> Recording: ...
def peaks(
    recordings: List[Any],
    signal: Dict[str, Any],
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[List[str]] = None,
    fmin: Optional[float] = None,
    fmax: Optional[float] = None,
    count: Optional[int] = None,
    min_prominence: Optional[float] = None,
    min_height: Optional[float] = None,
    method: str = "lscf",
) -> Dict[str, Any]: ...
def frf(
    recordings: List[Any],
    signal: Dict[str, Any],
    sample_rate: Optional[float] = None,
    force: Optional[str] = None,
    response: Optional[List[str]] = None,
) -> str: ...
def identify(
    rotor: Rotor,
    measured_hz: List[float],
    free: List[str],
    bounds: Optional[Dict[str, Tuple[float, float]]] = None,
    starts: int = 8,
    seed: int = 2026,
    objective: str = "frequency",
    pairing: str = "order",
) -> Dict[str, Any]: ...
def run_campaign(path: _Path, out: Optional[_Path] = None, keep_going: bool = False) -> Dict[str, Any]: ...
def _estimate_matrix(
    frf: npt.NDArray[np.complex128],
    frequency_hz: npt.NDArray[np.float64],
    inputs: int,
    labels: List[Tuple[str, str]],
    fmin: Optional[float],
    fmax: Optional[float],
    count: Optional[int],
    decay_rate: float,
) -> str: ...
def _diagnose(
    baseline: _Path,
    campaigns: List[Any],
    confidence: float,
    repeatability: float,
    locate: Optional[str],
    zones: int,
    separate: bool,
    shape_noise: Optional[float],
) -> str: ...
def _mac(first: _Path, second: _Path) -> str: ...
def _points(
    rotor: Rotor,
    count: int,
    modes: int,
    against: Optional[List[float]],
    free: List[str],
    frequency_noise: float,
    shape_noise: float,
) -> str: ...
def _synth(
    rotor: Rotor,
    hit: str,
    response: str,
    modes: int,
    frequencies: Optional[List[float]],
    damping: List[float],
    sample_rate: float,
    duration: float,
    hits: int,
    pulse_ms: float,
    force: float,
    noise_db: Optional[float],
    clip: Optional[float],
    seed: int,
) -> Recording: ...
