"""Arrays as users pass them, converted for the library (conversion only, no computation).

The rule, stated once:

* Any real dtype. Floating arrays (float16, float32, float64, longdouble) are cast to float64
  (exact for float16 and float32); integer arrays (ADC counts: int8 … uint64) are cast to
  float64 and multiplied by ``scale`` (default 1: the counts as they are). Booleans, complex
  numbers, strings and objects are refused.
* ``scale`` multiplies the channels after the cast: one factor, or one per channel.
* 1-D: one channel. 2-D: channels × samples. Lists and tuples of numbers are arrays too.
  C- or Fortran-ordered arrays and strided views are all taken (copied where needed).
* A 2-D array with more rows than columns cannot be channels × samples (a recording has more
  samples than channels): it is refused with a message that says to transpose it.
"""

from __future__ import annotations

import functools
import os
from typing import Any, Callable, List, Optional, TypeVar, cast

import numpy as np
import numpy.typing as npt

from ._rotormodal import InputError, Recording

_F = TypeVar("_F", bound=Callable[..., Any])


def checked(fn: _F) -> _F:
    """Raises ``InputError`` for an argument the native function cannot take (a negative
    count, a string for a number), not the ``OverflowError`` or ``TypeError`` of the
    conversion; the message names the argument."""

    @functools.wraps(fn)
    def call(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except (OverflowError, TypeError) as e:
            raise InputError(f"{fn.__name__}: {e}") from e

    # The signature stays the function's, for type checkers.
    return cast(_F, call)


def optional_count(name: str, value: Any) -> Optional[int]:
    """A count or None."""
    return None if value is None else count(name, value)


def count(name: str, value: Any, minimum: int = 1) -> int:
    """A count: an int of at least ``minimum`` (1) that fits 64 bits."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise InputError(f"{name}: expected an integer of at least {minimum}, found {type(value).__name__} {value!r}")
    if value < minimum:
        raise InputError(f"{name}: expected an integer of at least {minimum}, found {value}")
    if value >= 2**63:
        raise InputError(f"{name}: expected an integer of at least {minimum} that fits 64 bits, found {value}")
    return int(value)


def seed(name: str, value: Any) -> int:
    """A random seed: an int from 0 that fits 64 bits."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 0 <= value < 2**64:
        raise InputError(f"{name}: expected an integer from 0 to 2**64 - 1, found {value!r}")
    return int(value)


def path(name: str, value: Any) -> Any:
    """A path: a str or an os.PathLike."""
    if not isinstance(value, (str, os.PathLike)):
        raise InputError(f"{name}: expected a path (str or os.PathLike), found {type(value).__name__} {value!r}")
    return value


def choice(name: str, value: Any, options: "tuple[str, ...]") -> str:
    """One of ``options``."""
    if value not in options:
        listed = ", ".join(f'"{o}"' for o in options)
        raise InputError(f"{name}: expected one of {listed}, found {value!r}")
    return str(value)


def flag(name: str, value: Any) -> bool:
    """A bool."""
    if not isinstance(value, (bool, np.bool_)):
        raise InputError(f"{name}: expected True or False, found {value!r}")
    return bool(value)


def real(name: str, a: Any, scale: Any = None) -> npt.NDArray[np.float64]:
    """``a`` as a float64 array by the rule of this module (any number of dimensions)."""
    try:
        x = np.asarray(a)
    except (ValueError, TypeError) as e:
        raise InputError(f"{name}: expected an array of numbers, found {type(a).__name__} ({e})") from e
    if x.dtype.kind not in "fiu":
        raise InputError(f"{name}: expected real numbers (float or integer), found dtype {x.dtype}")
    s = None if scale is None else factors(scale)
    if x.dtype.kind == "f" and not np.all(np.isfinite(x)):
        at = tuple(int(i) for i in np.argwhere(~np.isfinite(x))[0])
        where = f" at index {at[0] if len(at) == 1 else at}" if at else ""
        raise InputError(f"{name}: expected finite numbers, found {x[at] if at else x}{where}")
    y = x.astype(np.float64)
    if s is not None:
        if s.ndim == 1 and y.ndim == 2:
            if len(s) != y.shape[0]:
                raise InputError(f"scale: expected one factor or one per channel ({y.shape[0]}), found {len(s)}")
            s = s[:, None]
        elif s.ndim != 0:
            raise InputError(f"scale: expected one factor or one per channel, found shape {s.shape}")
        y = y * s
    return y


def factors(scale: Any) -> npt.NDArray[np.float64]:
    """``scale`` as finite non-zero factors (one, or one per channel), checked before the
    samples so that a bad factor is named as ``scale``, not as the data it would spoil."""
    try:
        s = np.asarray(scale, dtype=np.float64)
    except (ValueError, TypeError):
        raise InputError(f"scale: expected a number or one number per channel, found {scale!r}") from None
    if s.ndim > 1:
        raise InputError(f"scale: expected one factor or one per channel, found shape {s.shape}")
    bad = [float(v) for v in np.atleast_1d(s) if not (np.isfinite(v) and v != 0.0)]
    if bad:
        raise InputError(f"scale: expected finite non-zero factors (units per count), found {bad[0]}")
    return s


def channels(name: str, a: Any, scale: Any = None) -> npt.NDArray[np.float64]:
    """A recording's samples as a C-ordered float64 array, channels × samples."""
    x = real(name, a, scale)
    if x.ndim == 1:
        x = x[None, :]
    if x.ndim != 2:
        raise InputError(f"{name}: expected a 1-D (one channel) or 2-D (channels × samples) array, found {x.ndim}-D")
    rows, cols = x.shape
    if x.size == 0:
        raise InputError(f"{name}: expected samples, found an empty array of shape {x.shape}")
    if rows > cols:
        raise InputError(
            f"{name}: {rows} channels of {cols} samples; expected channels × samples. "
            f"A samples × channels array: transpose it (pass a.T)"
        )
    return np.ascontiguousarray(x)


def _is_source(x: Any) -> bool:
    return isinstance(x, (str, os.PathLike, Recording, np.ndarray))


def rate(name: str, value: Any) -> Optional[float]:
    """A sample rate in Hz above 0, or None."""
    r = finite(name, value)
    if r is not None and r <= 0:
        raise InputError(f"{name}: expected a rate above 0 Hz, found {r:g} Hz")
    return r


def sources(name: str, items: Any, scale: Any = None) -> tuple[List[Any], bool]:
    """``items`` as the list the native functions take (paths, Recordings, float64 arrays),
    and whether some array has a single channel (response-only unless a force is named)."""
    if isinstance(items, (list, tuple)) and not items:
        raise InputError(f"{name}: expected a path, a Recording or an array (or a list of them), found an empty {type(items).__name__}")
    # A list with a path, a Recording or an array in it is a list of sources (its other items
    # are refused by index); a list of numbers alone is one channel of samples.
    if isinstance(items, (list, tuple)) and any(_is_source(i) for i in items):
        listed = list(items)
    else:
        listed = [items]
    out: List[Any] = []
    single = False
    for k, item in enumerate(listed):
        if isinstance(item, (str, os.PathLike, Recording)) and scale is not None:
            what = f"{name}[{k}]" if len(listed) > 1 else name
            kind = "a Recording" if isinstance(item, Recording) else f"the file {os.fspath(item)!r}"
            raise InputError(
                f"scale: multiplies arrays of samples (integer counts to units); {what} is {kind}, "
                f"whose channels are read in the units it states (scale its samples: read_recording(...).data * factor)"
            )
        if isinstance(item, (str, os.PathLike, Recording)):
            out.append(item)
        elif item is None or isinstance(item, (bool, dict)) or (
            len(listed) > 1 and not isinstance(item, (list, tuple)) and not _is_source(item)
        ):
            what = f"{name}[{k}]" if len(listed) > 1 else name
            raise InputError(f"{what}: expected a path, a Recording or an array of samples, found {item!r}")
        else:
            a = channels(f"{name}[{k}]" if len(listed) > 1 else name, item, scale)
            single = single or a.shape[0] == 1
            out.append(a)
    return out, single


def names(name: str, value: Any, allow_empty: bool = False, indices: bool = False) -> Optional[List[str]]:
    """Channel or parameter names: one string is one name (not its characters), a list or
    tuple of strings several; None stays None; an empty list is refused unless it means
    something (``allow_empty``); with ``indices`` (channels), 0-based integers too, as text."""
    if value is None:
        return None
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    if indices and isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        value = [value]
    try:
        items = list(value)
    except TypeError:
        raise InputError(f"{name}: expected a name or a list of names, found {value!r}") from None
    if not items and not allow_empty:
        # An empty list would silently mean the default (every channel): say so instead.
        raise InputError(f"{name}: expected one or more names (or None for the default), found an empty {type(value).__name__}")
    out: List[str] = []
    for k, v in enumerate(items):
        if indices and isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= 0:
            out.append(str(int(v)))
        elif isinstance(v, str):
            out.append(v)
        else:
            what = "channel names or 0-based indices" if indices else "names (strings)"
            raise InputError(f"{name}[{k}]: expected {what}, found {v!r}")
    return out


def finite(name: str, value: Any, *, minimum: Optional[float] = None, unit: str = "") -> Optional[float]:
    """A finite real number (at least ``minimum``, in ``unit`` for the message), or None."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"{name}: expected a number, found {value!r}")
    v = float(value)
    if not np.isfinite(v):
        raise InputError(f"{name}: expected a finite number, found {v}")
    if minimum is not None and v < minimum:
        u = f" {unit}" if unit else ""
        raise InputError(f"{name}: expected at least {minimum:g}{u}, found {v:g}{u}")
    return v


def band(fmin: Any, fmax: Any) -> "tuple[Optional[float], Optional[float]]":
    """A frequency band in Hz, either end open (None), as the command line's --fmin/--fmax."""
    lo, hi = finite("fmin", fmin, minimum=0.0, unit="Hz"), finite("fmax", fmax, minimum=0.0, unit="Hz")
    if hi is not None and hi <= 0.0:
        raise InputError(f"fmax: expected a frequency above 0 Hz, found {hi:g} Hz")
    if lo is not None and hi is not None and lo >= hi:
        raise InputError(f"fmin, fmax: expected fmin below fmax, found fmin {lo:g} Hz, fmax {hi:g} Hz")
    return lo, hi


def one_d(name: str, a: Any, what: str, unit: str, *, above: Optional[float] = None) -> List[float]:
    """A 1-D list of ``what`` (finite, above ``above`` in ``unit`` if given), at least one:
    empty, 2-D and out-of-range arrays refused by name and index."""
    x = real(name, a)
    if x.ndim > 1:
        raise InputError(f"{name}: expected a 1-D list of {what}, found a {x.ndim}-D array of shape {x.shape}")
    x = np.atleast_1d(x)
    if x.size == 0:
        raise InputError(f"{name}: expected one or more {what}, found an empty {type(a).__name__}")
    if above is not None:
        bad = np.flatnonzero(~(x > above))
        if bad.size:
            raise InputError(f"{name}[{bad[0]}]: expected {what} above {above:g} {unit}, found {x[bad[0]]:g} {unit}")
    return [float(v) for v in x]

