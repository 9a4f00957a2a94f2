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
    if x.dtype.kind == "f" and not np.all(np.isfinite(x)):
        at = tuple(int(i) for i in np.argwhere(~np.isfinite(x))[0])
        where = f" at index {at[0] if len(at) == 1 else at}" if at else ""
        raise InputError(f"{name}: expected finite numbers, found {x[at] if at else x}{where}")
    y = x.astype(np.float64)
    if scale is not None:
        s = np.asarray(scale, dtype=np.float64)
        if s.ndim == 1 and y.ndim == 2:
            if len(s) != y.shape[0]:
                raise InputError(f"scale: expected one factor or one per channel ({y.shape[0]}), found {len(s)}")
            s = s[:, None]
        elif s.ndim != 0:
            raise InputError(f"scale: expected one factor or one per channel, found shape {s.shape}")
        y = y * s
    return y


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


def sources(name: str, items: Any, scale: Any = None) -> tuple[List[Any], bool]:
    """``items`` as the list the native functions take (paths, Recordings, float64 arrays),
    and whether some array has a single channel (response-only unless a force is named)."""
    if isinstance(items, (list, tuple)) and not items:
        raise InputError(f"{name}: expected a path, a Recording or an array (or a list of them), found an empty {type(items).__name__}")
    if isinstance(items, (list, tuple)) and all(_is_source(i) for i in items):
        listed = list(items)
    else:
        listed = [items]
    out: List[Any] = []
    single = False
    for k, item in enumerate(listed):
        if isinstance(item, (str, os.PathLike, Recording)):
            out.append(item)
        elif item is None or isinstance(item, (bool, dict)):
            what = f"{name}[{k}]" if len(listed) > 1 else name
            raise InputError(f"{what}: expected a path, a Recording or an array of samples, found {item!r}")
        else:
            a = channels(f"{name}[{k}]" if len(listed) > 1 else name, item, scale)
            single = single or a.shape[0] == 1
            out.append(a)
    return out, single


def names(name: str, value: Any) -> Optional[List[str]]:
    """Channel or parameter names: one string is one name (not its characters), a list or
    tuple of strings several; None stays None."""
    if value is None:
        return None
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    try:
        items = list(value)
    except TypeError:
        raise InputError(f"{name}: expected a name or a list of names, found {value!r}") from None
    for v in items:
        if not isinstance(v, str):
            raise InputError(f"{name}: expected names (strings), found {v!r}")
    return items


def finite(name: str, value: Any, *, minimum: Optional[float] = None) -> Optional[float]:
    """A finite real number (at least ``minimum``), or None."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"{name}: expected a number, found {value!r}")
    v = float(value)
    if not np.isfinite(v):
        raise InputError(f"{name}: expected a finite number, found {v}")
    if minimum is not None and v < minimum:
        raise InputError(f"{name}: expected at least {minimum:g}, found {v:g}")
    return v


def band(fmin: Any, fmax: Any) -> "tuple[Optional[float], Optional[float]]":
    """A frequency band in Hz, either end open (None), as the command line's --fmin/--fmax."""
    lo, hi = finite("fmin", fmin, minimum=0.0), finite("fmax", fmax, minimum=0.0)
    if hi is not None and hi <= 0.0:
        raise InputError(f"fmax: expected a frequency above 0 Hz, found {hi:g} Hz")
    if lo is not None and hi is not None and lo >= hi:
        raise InputError(f"fmin {lo:g} Hz must be below fmax {hi:g} Hz")
    return lo, hi

