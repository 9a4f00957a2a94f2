"""Defects a new user's trial found (issue 31): every bad argument raises InputError naming the
Python parameter with what was expected and found, and the recordings and results a user
sends between processes pickle."""

import multiprocessing as mp
import pathlib
import pickle

import numpy as np
import pytest

import rotormodal
from test_issue31 import ema_example

ROOT = pathlib.Path(__file__).resolve().parents[2]
REC = ROOT / "recordings" / "exciter"
EXCITER = ROOT / "models" / "exciter.toml"


def test_linearly_dependent_references_are_an_input_error_naming_frf():
    h, f, *_ = ema_example(inputs=2)
    h = h.copy()
    h[:, 1, :] = 2.0 * h[:, 0, :]  # the second hit is the first one, twice as hard
    with pytest.raises(rotormodal.InputError, match=r"^frf: expected linearly independent inputs.*rank 1"):
        rotormodal.estimate_modes(h, f, fmin=20, fmax=900)
    # Either reference alone is a good fit.
    assert len(rotormodal.estimate_modes(h, f, fmin=20, fmax=900, reference=1).frequencies_hz) == 3


def test_a_band_too_narrow_for_a_mode_names_fmin_and_fmax():
    h, f, *_ = ema_example()
    with pytest.raises(rotormodal.InputError, match=r"`fmin`.*`fmax`"):
        rotormodal.estimate_modes(h, f, fmin=300, fmax=301)


@pytest.fixture(scope="module")
def counts():
    """hit-C.wav's samples as int16 counts of 1/1000 of a unit."""
    rec = rotormodal.read_recording(REC / "hit-C.wav")
    return rec, np.round(rec.data * 1000).astype(np.int16)


@pytest.mark.parametrize("scale, found", [(float("nan"), "nan"), (0, "0"), ([1e-3, float("inf")], "inf")])
def test_a_bad_scale_is_named_as_scale_not_as_the_data(counts, scale, found):
    rec, x = counts
    with pytest.raises(rotormodal.InputError, match=rf"^scale: expected finite non-zero factors.*found {found}"):
        rotormodal.peaks(x, sample_rate=rec.sample_rate, force=0, scale=scale)


def test_a_scale_for_a_file_is_refused_not_ignored():
    for given in (REC / "hit-C.wav", [REC / "hit-A.csv", REC / "hit-C.wav"]):
        with pytest.raises(rotormodal.InputError, match=r"^scale: multiplies arrays of samples.*hit-"):
            rotormodal.peaks(given, scale=9.81, fmax=1000)


def test_an_empty_response_list_is_refused_not_taken_as_every_channel():
    for call in (rotormodal.peaks, rotormodal.frf, rotormodal.read_recording):
        with pytest.raises(rotormodal.InputError, match=r"^response: expected one or more names.*empty list"):
            call(REC / "hit-C.wav", response=[])


@pytest.mark.parametrize("points, index", [(-1.0, 0), ([0.5, 9.0], 1), (["nosuchsleeve@1.0"], 0), (["armature@0.1"], 0)])
def test_a_point_off_the_rotor_names_points(points, index):
    r = rotormodal.load_rotor(EXCITER)
    with pytest.raises(rotormodal.InputError, match=rf"^points\[{index}\]: expected") as e:
        r.shapes(points)
    assert "`at`" not in str(e.value)


def _frequencies(rec):
    return rotormodal.peaks(rec, fmax=1000).frequencies_hz.tolist()


def test_a_recording_pickles_and_travels_to_worker_processes():
    rec = rotormodal.read_recording(REC / "hit-A.csv")
    back = pickle.loads(pickle.dumps(rec))
    for attr in ("source", "sample_rate", "channel_names", "units", "roles", "notes"):
        assert getattr(back, attr) == getattr(rec, attr), attr
    assert np.array_equal(back.data, rec.data)
    here = _frequencies(rec)
    assert _frequencies(back) == here
    for method in ("fork", "spawn"):
        with mp.get_context(method).Pool(2) as pool:
            got = pool.map_async(_frequencies, [rec, rec]).get(timeout=300)
        assert got == [here, here], method


def _identity(x):
    return x


def test_the_result_classes_pickle_and_travel_to_worker_processes():
    h, f, *_ = ema_example()
    results = [
        rotormodal.estimate_modes(h, f, fmin=20, fmax=900),
        rotormodal.frf(REC / "hit-C.wav"),
        rotormodal.load_rotor(EXCITER).campbell([0, 1000, 2000]),
    ]
    with mp.get_context("spawn").Pool(2) as pool:
        travelled = pool.map_async(_identity, results).get(timeout=300)
    for r, back, again in zip(results, travelled, [pickle.loads(pickle.dumps(r)) for r in results]):
        for other in (back, again):
            assert type(other) is type(r)
            assert other.to_dict() == r.to_dict()
            arrays = [v for v in vars(other).values() if isinstance(v, np.ndarray)]
            assert arrays and not any(a.flags.writeable for a in arrays)
