"""Every bad argument of every function and method raises rotormodal.InputError naming the
argument (never pyo3's TypeError or OverflowError, nor a RuntimeError of the library);
results are frozen down to their arrays; empty inputs are called empty (found by a new-user
trial of the package after issue 31's first pass)."""

import pathlib

import numpy as np
import pytest

import rotormodal

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXCITER = str(ROOT / "models" / "exciter.toml")
HIT_A = str(ROOT / "recordings" / "exciter" / "hit-A.csv")
HIT_C = str(ROOT / "recordings" / "exciter" / "hit-C.wav")
CAMPAIGN = str(ROOT / "recordings" / "exciter" / "test.toml")


@pytest.fixture(scope="module")
def rotor():
    return rotormodal.load_rotor(EXCITER)


def _one_mode_frf():
    f = np.linspace(0.0, 500.0, 2001)
    s = 2j * np.pi * f
    lam = -2 * np.pi * 62 * 0.01 + 2j * np.pi * 62
    return (1 / (s - lam) + 1 / (s - np.conj(lam)))[None, :], f


H, F = _one_mode_frf()

# (call, the argument the message must name, a word of what it expected)
BAD = [
    (lambda r: r.modes(count=1.5), "count", "integer"),
    (lambda r: r.modes(count=10**30), "count", "64 bits"),
    (lambda r: r.modes(count=10**6), "count", "1 to 1000 modes"),
    (lambda r: r.modes(count=-1), "count", "at least 1"),
    (lambda r: r.modes(count=True), "count", "integer"),
    (lambda r: r.modes(count="3"), "count", "integer"),
    (lambda r: r.modes(fmax="a"), "fmax", "number"),
    (lambda r: r.modes(fmin=float("nan"), fmax=300), "fmin", "finite"),
    (lambda r: r.modes(method=3), "method", "string"),
    (lambda r: r.shapes(None), "points", "list"),
    (lambda r: r.shapes([None]), "points[0]", "number"),
    (lambda r: r.shapes([]), "points", "at least one"),
    (lambda r: r.shapes([0.1], modes=2.5), "modes", "integer"),
    (lambda r: r.shapes({"a": 1}), "points", "list"),
    (lambda r: r.with_values([1]), "values", "dict"),
    (lambda r: r.with_values({"materials.armature.density": None}), "values", "number"),
    (lambda r: r.with_values({1: 2}), "values", "keys"),
    (lambda r: r.get(1), "path", "string"),
    (lambda r: r.campbell("abc"), "speeds_rpm", "list"),
    (lambda r: r.campbell([0, "x"], fmax=150), "speeds_rpm[1]", "number"),
    (lambda r: r.campbell([0, float("nan")], fmax=150), "speeds_rpm[1]", "finite"),
    (lambda r: r.campbell([0, -10], fmax=150), "speeds_rpm", "at least 0"),
    (lambda r: r.campbell([0, 100], fmax=-1), "fmax", "above 0"),
    (lambda r: r.campbell([0, 100], fmax=150, orders="x"), "orders", "list"),
    (lambda r: rotormodal.Rotor(1), "text", "string"),
    (lambda r: rotormodal.Rotor.from_toml(None), "text", "string"),
    (lambda r: rotormodal.load_rotor(1), "path", "path"),
    (lambda r: rotormodal.load_rotor(EXCITER, set=[1]), "set", "dict"),
    (lambda r: rotormodal.modes_many([1]), "rotors[0]", "Rotor"),
    (lambda r: rotormodal.modes_many(r), "rotors", "list"),
    (lambda r: rotormodal.modes_many([r], count=0), "count", "at least 1"),
    (lambda r: rotormodal.read_recording(HIT_C, sample_rate="x"), "sample_rate", "number"),
    (lambda r: rotormodal.read_recording(HIT_C, sample_rate=-1), "sample_rate", "above 0"),
    (lambda r: rotormodal.read_recording(HIT_C, time_unit="h"), "time_unit", "one of"),
    (lambda r: rotormodal.read_recording(HIT_C, force=1.5), "force", "channel"),
    (lambda r: rotormodal.peaks([]), "recordings", "empty"),
    (lambda r: rotormodal.peaks(None), "recordings", "path"),
    (lambda r: rotormodal.peaks(np.zeros((2, 0)), sample_rate=2560), "recordings", "empty"),
    (lambda r: rotormodal.peaks(np.array([]), sample_rate=2560), "recordings", "empty"),
    (lambda r: rotormodal.peaks(np.array([0.0, np.nan, 1.0] * 100), sample_rate=2560), "recordings", "finite"),
    (lambda r: rotormodal.peaks(HIT_C, window="x"), "window", "one of"),
    (lambda r: rotormodal.peaks(HIT_C, exp_end="x"), "exp_end", "number"),
    (lambda r: rotormodal.peaks(HIT_C, record="x"), "record", "number"),
    (lambda r: rotormodal.peaks(HIT_C, method="x"), "method", "one of"),
    (lambda r: rotormodal.peaks(HIT_C, count=2.5), "count", "integer"),
    (lambda r: rotormodal.frf([]), "recordings", "empty"),
    (lambda r: rotormodal.estimate_modes(np.zeros((2, len(F)), complex), F, fmin=10, fmax=400), "frf", "zero"),
    (lambda r: rotormodal.estimate_modes(np.r_[H, 0 * H], F, fmin=10, fmax=400), "frf", "FRF 1"),
    (lambda r: rotormodal.estimate_modes(H, F, fmin=600, fmax=900), "fmin, fmax", "inside the lines"),
    (lambda r: rotormodal.estimate_modes(H, F + 1000, fmin=10, fmax=400), "fmin, fmax", "inside the lines"),
    (lambda r: rotormodal.estimate_modes(H, F, fmin=400, fmax=400), "fmin", "below fmax"),
    (lambda r: rotormodal.estimate_modes(H, F, fmin="a", fmax=400), "fmin", "number"),
    (lambda r: rotormodal.estimate_modes(H[:, :0], F[:0], fmin=10, fmax=400), "frf", "empty"),
    (lambda r: rotormodal.estimate_modes(H * np.nan, F, fmin=10, fmax=400), "frf", "finite"),
    (lambda r: rotormodal.estimate_modes(H, F, fmin=10, fmax=400, count=0), "count", "at least 1"),
    (lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], seed=-1), "seed", "integer"),
    (lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], starts=1.5), "starts", "integer"),
    (lambda r: rotormodal.identify(r, [100.0], []), "free", "at least one"),
    (lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], bounds={"materials.armature.density": (1,)}), "bounds", "lower, upper"),
    (lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], bounds={"materials.armature.density": (5, 1)}), "bounds", "lower < upper"),
    (lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], objective="x"), "objective", "one of"),
    (lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], pairing="x"), "pairing", "one of"),
    (lambda r: rotormodal.identify("r", [100.0], ["materials.armature.density"]), "rotor", "Rotor"),
    (lambda r: rotormodal.run_campaign(1), "path", "path"),
    (lambda r: rotormodal.run_campaign(CAMPAIGN, keep_going="yes"), "keep_going", "True or False"),
    (lambda r: rotormodal.diagnose(CAMPAIGN, []), "campaigns", "later campaign"),
    (lambda r: rotormodal.diagnose(CAMPAIGN, [1]), "campaigns[0]", "path"),
    (lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, confidence="x"), "confidence", "number"),
    (lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, zones=0), "zones", "at least 1"),
    (lambda r: rotormodal.diagnose(1, CAMPAIGN), "baseline", "path"),
    (lambda r: rotormodal.mac(1, CAMPAIGN), "first", "path"),
    (lambda r: rotormodal.points(r, count=1.5), "count", "integer"),
    (lambda r: rotormodal.points(r, count=1), "count", "at least 2"),
    (lambda r: rotormodal.points(r, shape_noise="x"), "shape_noise", "number"),
    (lambda r: rotormodal.synth(r, None, 3.0), "hit", "position"),
    (lambda r: rotormodal.synth(r, 0.02, 3.0, seed=-1), "seed", "integer"),
    (lambda r: rotormodal.synth(r, 0.02, 3.0, sample_rate="x"), "sample_rate", "number"),
    (lambda r: rotormodal.synth(r, 0.02, 3.0, duration=0.1), "duration", "expected"),
]


@pytest.mark.parametrize("k", range(len(BAD)))
def test_every_bad_argument_is_an_input_error_naming_it(rotor, k):
    call, name, expected = BAD[k]
    with pytest.raises(rotormodal.InputError) as e:
        call(rotor)
    text = str(e.value)
    assert text.startswith(name) or f"{name}:" in text, text
    assert expected in text, text


def test_one_point_alone_is_a_list_of_one(rotor):
    # As the command line's --at takes one point.
    assert np.array_equal(rotor.shapes("armature@1.57", modes=2), rotor.shapes(["armature@1.57"], modes=2))
    assert np.array_equal(rotor.shapes(1.57, modes=2), rotor.shapes([1.57], modes=2))
    assert np.array_equal(rotor.shapes(np.float32(1.5), modes=1), rotor.shapes([float(np.float32(1.5))], modes=1))


def test_numpy_numbers_are_numbers(rotor):
    assert rotor.modes(count=np.int64(3)).tolist() == rotor.modes(count=3).tolist()
    assert rotor.modes(fmin=np.float32(300), fmax=np.int32(700)).tolist() == rotor.modes(fmin=300, fmax=700).tolist()


def test_modes_many_of_no_rotor_has_count_columns(rotor):
    assert rotormodal.modes_many([], count=4).shape == (0, 4)
    assert rotormodal.modes_many([rotor], count=4).shape == (1, 4)


def test_results_arrays_cannot_be_written():
    p = rotormodal.peaks(HIT_C, fmax=1000)
    for a in (p.frequencies_hz, p.damping_ratios, p.shapes):
        with pytest.raises(ValueError, match="read-only"):
            a[0] = 1
    r = rotormodal.frf(HIT_C)
    for a in (r.frf, r.frequencies_hz):
        with pytest.raises(ValueError, match="read-only"):
            a[..., 0] = 1
    # A copy is the caller's.
    mine = p.frequencies_hz.copy()
    mine[0] = 1.0
    assert p.frequencies_hz[0] != 1.0


def test_a_modes_plot_names_its_points_without_their_folders():
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    m = rotormodal.peaks([HIT_A, HIT_C], fmax=1000)
    ax = m.plot()
    labels = [t.get_text() for t in ax.get_xticklabels()]
    assert labels == ["hit-A.csv:acceleration", "hit-C.wav:acceleration"], labels
    assert all("/" not in x for x in labels)
