"""rotormodal: experimental modal testing of rotors, from Python.

The exact Timoshenko rotor model (natural frequencies, mode shapes, Campbell diagrams), the
hammer-test signal chain (recordings to measured modes) and parameter identification, with
numpy arrays in and out. Every number is computed by the Rust library, exactly as the
``rotormodal`` command line computes it; the GIL is released while it works.

>>> import rotormodal
>>> rotor = rotormodal.load_rotor("models/exciter.toml")
>>> rotor.modes(count=5).round(2).tolist()
[111.68, 168.5, 216.36, 387.32, 601.49]

Units are SI (Hz, m, s, kg, Pa) except where the rotor file states its own length unit.
Bad input raises :class:`InputError` (a ``ValueError``) with the library's message.
"""

from ._rotormodal import (
    InputError,
    Recording,
    Rotor,
    frf,
    identify,
    load_rotor,
    modes_many,
    peaks,
    read_recording,
    run_campaign,
)

__all__ = [
    "InputError",
    "Recording",
    "Rotor",
    "frf",
    "identify",
    "load_rotor",
    "modes_many",
    "peaks",
    "read_recording",
    "run_campaign",
]
