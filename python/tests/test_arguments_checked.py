"""Arguments the command line refuses are refused from Python too (InputError naming the
argument), never an empty or wrong result; a process forked after the library ran computes
as its parent does instead of hanging (found by a new-user trial of the package)."""

import multiprocessing as mp
import pathlib

import numpy as np
import pytest

import rotormodal

ROOT = pathlib.Path(__file__).resolve().parents[2]
HIT_C = ROOT / "recordings" / "exciter" / "hit-C.wav"
EXCITER = ROOT / "models" / "exciter.toml"


@pytest.mark.parametrize(
    "kwargs, says",
    [
        ({"fmin": 500.0, "fmax": 100.0}, "fmin, fmax: expected fmin below fmax, found fmin 500 Hz, fmax 100 Hz"),
        ({"fmax": float("nan")}, "fmax: expected a finite number"),
        ({"fmin": float("nan")}, "fmin: expected a finite number"),
        ({"fmin": -3.0}, "fmin: expected at least 0"),
        ({"fmax": 0.0}, "fmax: expected a frequency above 0 Hz"),
        ({"method": "peak", "min_prominence": float("nan")}, "min_prominence"),
        ({"method": "peak", "min_height": float("inf")}, "min_height"),
        ({"sample_rate": "2560"}, "sample_rate: expected a number"),
    ],
)
def test_peaks_refuses_what_the_command_line_refuses(kwargs, says):
    with pytest.raises(rotormodal.InputError, match=says):
        rotormodal.peaks(HIT_C, **kwargs)


def test_one_name_is_one_name_not_its_characters():
    one = rotormodal.peaks(HIT_C, response="acceleration", fmax=1000)
    assert one.frequencies_hz.size >= 5
    r = rotormodal.load_rotor(EXCITER)
    fit = rotormodal.identify(r, [103.1, 173.4, 232.8, 389.1, 610.9], "materials.armature.density", starts=1)
    assert fit.free == ("materials.armature.density",)


def test_identify_refuses_frequencies_that_are_not_numbers():
    r = rotormodal.load_rotor(EXCITER)
    with pytest.raises(rotormodal.InputError, match="measured_hz"):
        rotormodal.identify(r, [float("nan"), 173.4], ["materials.armature.density"])


def test_estimate_modes_refuses_a_real_frf_and_a_band_without_an_end():
    f = np.linspace(0.0, 500.0, 2001)
    s = 2j * np.pi * f
    lam = -2 * np.pi * 62 * 0.01 + 2j * np.pi * 62
    h = (1 / (s - lam) + 1 / (s - np.conj(lam)))[None, :]
    with pytest.raises(rotormodal.InputError, match="expected complex FRFs"):
        rotormodal.estimate_modes(h.real, f, fmin=0, fmax=500)
    with pytest.raises(rotormodal.InputError, match="fmin, fmax"):
        rotormodal.estimate_modes(h, f, fmin=None, fmax=500)
    with pytest.raises(rotormodal.InputError, match="^fmin, fmax: expected fmin below fmax"):
        rotormodal.estimate_modes(h, f, fmin=400, fmax=100)


def _modes_of(rotor):
    return rotor.modes(count=5).tolist()


def _many_of(rotors):
    return rotormodal.modes_many(rotors, count=5).tolist()


def test_a_worker_forked_after_the_library_ran_computes_as_the_parent_does():
    # The library's thread pool does not survive fork; the child gets a pool of its own
    # (python/src/fork.rs). Before, this pool waited forever.
    r = rotormodal.load_rotor(EXCITER)
    here = r.modes(count=5).tolist()
    rotormodal.modes_many([r, r], count=5)  # the parent's pool is running
    for method in ("fork", "spawn"):
        with mp.get_context(method).Pool(2) as pool:
            got = pool.map_async(_modes_of, [r] * 4).get(timeout=120)
            many = pool.apply_async(_many_of, ([r] * 3,)).get(timeout=120)
        assert got == [here] * 4, method
        assert many == [here] * 3, method
