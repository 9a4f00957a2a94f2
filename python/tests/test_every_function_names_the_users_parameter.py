"""Every public function, called with empty, NaN, negative, reversed-band, wrong-shape and
wrong-dtype arguments, raises InputError whose message starts with the parameter the user
passed (not the library's or the command line's name for it: `count` for `frequencies`,
`band` for fmin/fmax, `speeds` for speeds_rpm, `at` for `against`, `set` for `locate`), blames
what is wrong (an empty array is called empty, not mistyped) and gives the unit where the
value has one. Found by a new-user trial of the package (issue 31's third pass)."""

import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import rotormodal
from test_every_argument_is_checked import F, H, rotor  # noqa: F401 (the module fixture)

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("ROTORMODAL_BIN", str(ROOT / "target" / "release" / "rotormodal"))
EXCITER = str(ROOT / "models" / "exciter.toml")
HIT_C = str(ROOT / "recordings" / "exciter" / "hit-C.wav")
CAMPAIGN = str(ROOT / "recordings" / "exciter" / "test.toml")
NAN = float("nan")


X = np.vstack([np.r_[np.zeros(100), 1.0, np.zeros(3000)], np.sin(np.arange(3101) * 0.3)])
DENSITY = "materials.armature.density"


def _message(call, r):
    with pytest.raises(rotormodal.InputError) as e:
        call(r)
    return str(e.value)


# --- The defects the trial found -------------------------------------------------------------


def test_synth_with_no_frequencies_names_frequencies_not_count(rotor):
    text = _message(lambda r: rotormodal.synth(r, 0.02, 3.12, frequencies=[]), rotor)
    assert text.startswith("frequencies: expected one or more natural frequencies"), text
    assert "empty" in text and "count" not in text, text


def test_a_reversed_band_of_modes_names_fmin_and_fmax_with_their_values(rotor):
    for method in ("exact", "fe"):
        text = _message(lambda r: r.modes(fmin=500, fmax=100, method=method), rotor)
        assert text.startswith("fmin, fmax: expected"), text
        assert "fmin 500 Hz" in text and "fmax 100 Hz" in text and "band" not in text.split(":")[0], text


def test_campbell_of_no_speeds_names_speeds_rpm(rotor):
    for speeds, found in (([], "found 0"), ([1000.0], "found 1")):
        text = _message(lambda r: r.campbell(speeds, fmax=150), rotor)
        assert text.startswith("speeds_rpm: expected at least 2 speeds"), text
        assert found in text and "`speeds`" not in text, text
    text = _message(lambda r: r.campbell([3000, 100], fmax=150), rotor)
    assert text.startswith("speeds_rpm[1]: expected speeds in strictly ascending order"), text
    assert "rpm" in text.split(":", 1)[1], text


def test_estimate_modes_of_empty_arrays_says_empty_not_dtype():
    for frf, f in (([], []), (np.array([], complex), F), (np.zeros((2, 0)), [])):
        text = _message(lambda _: rotormodal.estimate_modes(frf, f, fmin=10, fmax=400), None)
        assert text.startswith("frf: expected FRFs, found an empty array"), text
        assert "dtype" not in text, text
    text = _message(lambda _: rotormodal.estimate_modes(H[:, :0], [], fmin=10, fmax=400), None)
    assert "empty" in text, text


# --- The build stamp ----------------------------------------------------------------------------


def test_the_package_and_the_binary_under_test_share_one_build_stamp():
    # The stamp is the version, a hash of the library's source and the commit: a wheel built
    # from an older tree than the binary has another hash although both are 0.1.0.
    stamp = r"\d+\.\d+\.\d+\+src\.[0-9a-f]{12} \(git ([0-9a-f]+(\+changes)?|unknown)\)"
    assert re.fullmatch(stamp, rotormodal.build), rotormodal.build
    assert rotormodal.build.startswith(rotormodal.__version__ + "+src."), rotormodal.build
    out = subprocess.run([BIN, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    assert out.startswith("rotormodal "), out
    binary = out[len("rotormodal ") :]
    # The source hash decides the numbers; the commit is where to find that source.
    assert binary.split(" ")[0] == rotormodal.build.split(" ")[0], (
        f"the binary {BIN} is build {binary}, the package {rotormodal.__file__} is build {rotormodal.build}: "
        "they were compiled from different sources (rebuild the one that is stale)"
    )


# --- Every function, every kind of bad argument --------------------------------------------------

# (label, call, the parameter the message must start with, words it must hold)
AUDIT = [
    # Rotor.modes
    ("modes count negative", lambda r: r.modes(count=-2), "count", ["at least 1", "-2"]),
    ("modes count too many", lambda r: r.modes(count=5000), "count", ["1 to 1000 modes", "fmax="]),
    ("modes fmin negative", lambda r: r.modes(fmin=-5, fmax=100), "fmin, fmax", ["fmin -5 Hz"]),
    ("modes fmax zero", lambda r: r.modes(fmax=0), "fmin, fmax", ["fmax 0 Hz"]),
    ("modes band of millions", lambda r: r.modes(fmax=1e9), "fmin, fmax", ["at most 1000 modes"]),
    ("modes fmin alone", lambda r: r.modes(fmin=5), "fmax", ["fmin 5 Hz", "None"]),
    ("modes fmax NaN", lambda r: r.modes(fmax=NAN), "fmax", ["finite"]),
    ("modes count dtype", lambda r: r.modes(count=2.5), "count", ["integer"]),
    # Rotor.shapes
    ("shapes empty", lambda r: r.shapes([]), "points", ["at least one", "none"]),
    ("shapes NaN", lambda r: r.shapes([0.5, NAN]), "points[1]", ["number"]),
    ("shapes negative", lambda r: r.shapes([-1.0]), "points[0]", ["0 to 3.14", "m"]),
    ("shapes wrong shape", lambda r: r.shapes(np.zeros((2, 2))), "points[0]", ["number"]),
    ("shapes complex", lambda r: r.shapes(np.array([1 + 1j])), "points[0]", ["number", "1+1j"]),
    ("shapes modes too many", lambda r: r.shapes([1.0], modes=5000), "modes", ["1 to 1000 modes"]),
    # Rotor.with_values, get, from_toml
    ("with_values NaN", lambda r: r.with_values({DENSITY: NAN}), "values", ["finite"]),
    ("with_values wrong type", lambda r: r.with_values([DENSITY]), "values", ["dict"]),
    ("get wrong type", lambda r: r.get(3), "path", ["string"]),
    ("from_toml wrong type", lambda r: rotormodal.Rotor.from_toml(b"x"), "text", ["string"]),
    # Rotor.campbell
    ("campbell negative", lambda r: r.campbell([0, -10], fmax=150), "speeds_rpm", ["at least 0 rpm"]),
    ("campbell NaN", lambda r: r.campbell([0, NAN], fmax=150), "speeds_rpm[1]", ["finite"]),
    ("campbell wrong shape", lambda r: r.campbell(np.zeros((2, 2)), fmax=150), "speeds_rpm[0]", ["number"]),
    ("campbell complex", lambda r: r.campbell(np.array([1j, 2j]), fmax=150), "speeds_rpm[0]", ["real number"]),
    ("campbell fmax negative", lambda r: r.campbell([0, 100], fmax=-1), "fmax", ["above 0 Hz"]),
    ("campbell order zero", lambda r: r.campbell([0, 100], fmax=150, orders=[0]), "orders[0]", ["order"]),
    # load_rotor, modes_many
    ("load_rotor set NaN", lambda r: rotormodal.load_rotor(EXCITER, set={DENSITY: NAN}), "set", ["finite", DENSITY]),
    ("load_rotor path dtype", lambda r: rotormodal.load_rotor(3.0), "path", ["path"]),
    ("modes_many count too many", lambda r: rotormodal.modes_many([r], count=5000), "count", ["1 to 1000 modes"]),
    ("modes_many count negative", lambda r: rotormodal.modes_many([r], count=-1), "count", ["at least 1"]),
    ("modes_many wrong item", lambda r: rotormodal.modes_many([r, EXCITER]), "rotors[1]", ["Rotor"]),
    # read_recording
    ("read sample_rate negative", lambda r: rotormodal.read_recording(HIT_C, sample_rate=-1), "sample_rate", ["above 0 Hz"]),
    ("read sample_rate NaN", lambda r: rotormodal.read_recording(HIT_C, sample_rate=NAN), "sample_rate", ["finite"]),
    ("read response empty", lambda r: rotormodal.read_recording(HIT_C, response=[]), "response", ["empty"]),
    ("read response wrong type", lambda r: rotormodal.read_recording(HIT_C, response=[1.5]), "response[0]", ["indices"]),
    ("read time_unit", lambda r: rotormodal.read_recording(HIT_C, time_unit="min"), "time_unit", ["one of"]),
    # peaks
    ("peaks empty", lambda r: rotormodal.peaks([]), "recordings", ["empty"]),
    ("peaks empty array", lambda r: rotormodal.peaks(np.zeros((2, 0)), sample_rate=2560), "recordings", ["empty"]),
    ("peaks NaN samples", lambda r: rotormodal.peaks(X * NAN, sample_rate=2560), "recordings", ["finite"]),
    ("peaks wrong shape", lambda r: rotormodal.peaks(np.zeros((2, 2, 100)), sample_rate=2560), "recordings", ["3-D"]),
    ("peaks transposed", lambda r: rotormodal.peaks(X.T, sample_rate=2560), "recordings", ["transpose"]),
    ("peaks wrong dtype", lambda r: rotormodal.peaks(X.astype(complex), sample_rate=2560), "recordings", ["dtype complex128"]),
    ("peaks wrong item", lambda r: rotormodal.peaks([HIT_C, 3]), "recordings[1]", ["path"]),
    ("peaks array without rate", lambda r: rotormodal.peaks(X), "sample_rate", ["Hz", "None"]),
    ("peaks sample_rate zero", lambda r: rotormodal.peaks(X, sample_rate=0), "sample_rate", ["above 0 Hz"]),
    ("peaks sample_rate of a file", lambda r: rotormodal.peaks(HIT_C, sample_rate=-1), "sample_rate", ["above 0 Hz"]),
    ("peaks reversed band", lambda r: rotormodal.peaks(HIT_C, fmin=500, fmax=100), "fmin, fmax", ["fmin 500 Hz", "fmax 100 Hz"]),
    ("peaks fmin negative", lambda r: rotormodal.peaks(HIT_C, fmin=-5, fmax=100), "fmin", ["0 Hz", "-5 Hz"]),
    ("peaks fmax NaN", lambda r: rotormodal.peaks(HIT_C, fmax=NAN), "fmax", ["finite"]),
    ("peaks count negative", lambda r: rotormodal.peaks(HIT_C, count=-1), "count", ["at least 1"]),
    ("peaks exp_end negative", lambda r: rotormodal.peaks(HIT_C, exp_end=-0.1), "exp_end", ["(0, 1]"]),
    ("peaks zero_pad zero", lambda r: rotormodal.peaks(HIT_C, zero_pad=0), "zero_pad", ["at least 1"]),
    ("peaks record negative", lambda r: rotormodal.peaks(HIT_C, record=-1), "record", [" s"]),
    ("peaks min_height NaN", lambda r: rotormodal.peaks(HIT_C, min_height=NAN), "min_height", ["finite"]),
    ("peaks scale NaN", lambda r: rotormodal.peaks(X.astype(np.int16), sample_rate=2560, scale=NAN), "scale", ["finite"]),
    # frf
    ("frf empty", lambda r: rotormodal.frf(()), "recordings", ["empty"]),
    ("frf array without rate", lambda r: rotormodal.frf(X), "sample_rate", ["None"]),
    ("frf sample_rate of a file", lambda r: rotormodal.frf(HIT_C, sample_rate=-1), "sample_rate", ["above 0 Hz"]),
    ("frf window", lambda r: rotormodal.frf(HIT_C, window="hanning"), "window", ["one of"]),
    # estimate_modes
    ("estimate real", lambda r: rotormodal.estimate_modes(H.real, F, fmin=10, fmax=400), "frf", ["complex"]),
    ("estimate NaN", lambda r: rotormodal.estimate_modes(H * NAN, F, fmin=10, fmax=400), "frf", ["finite"]),
    ("estimate wrong shape", lambda r: rotormodal.estimate_modes(H[0], F, fmin=10, fmax=400), "frf", ["1-D"]),
    ("estimate transposed", lambda r: rotormodal.estimate_modes(H.T, F, fmin=10, fmax=400), "frf", ["transpose"]),
    ("estimate lines empty", lambda r: rotormodal.estimate_modes(H, [], fmin=10, fmax=400), "frequency_hz", ["empty"]),
    ("estimate lines NaN", lambda r: rotormodal.estimate_modes(H, np.where(F > 100, NAN, F), fmin=10, fmax=400), "frequency_hz", ["finite"]),
    ("estimate lines negative", lambda r: rotormodal.estimate_modes(H, F - 100, fmin=10, fmax=300), "frequency_hz[0]", ["0 Hz"]),
    ("estimate lines reversed", lambda r: rotormodal.estimate_modes(H[:, ::-1], F[::-1], fmin=10, fmax=400), "frequency_hz", ["ascending"]),
    ("estimate lines complex", lambda r: rotormodal.estimate_modes(H, F + 0j, fmin=10, fmax=400), "frequency_hz", ["dtype complex128"]),
    ("estimate reversed band", lambda r: rotormodal.estimate_modes(H, F, fmin=400, fmax=10), "fmin, fmax", ["fmin 400 Hz", "fmax 10 Hz"]),
    ("estimate fmin negative", lambda r: rotormodal.estimate_modes(H, F, fmin=-10, fmax=400), "fmin", ["0 Hz", "-10 Hz"]),
    ("estimate decay negative", lambda r: rotormodal.estimate_modes(H, F, fmin=10, fmax=400, decay_rate=-1), "decay_rate", ["1/s"]),
    ("estimate outputs too many", lambda r: rotormodal.estimate_modes(H, F, fmin=10, fmax=400, outputs=["a", "b"]), "outputs", ["1 names", "found 2"]),
    ("estimate inputs too many", lambda r: rotormodal.estimate_modes(H[:, None, :], F, fmin=10, fmax=400, inputs=["a", "b"], reference=0), "inputs", ["1 names", "found 2"]),
    ("estimate reference", lambda r: rotormodal.estimate_modes(H[:, None, :], F, fmin=10, fmax=400, reference=-1), "reference", ["0 to 0"]),
    # identify
    ("identify empty", lambda r: rotormodal.identify(r, [], [DENSITY]), "measured_hz", ["empty"]),
    ("identify NaN", lambda r: rotormodal.identify(r, [100.0, NAN], [DENSITY]), "measured_hz", ["finite"]),
    ("identify negative", lambda r: rotormodal.identify(r, [100.0, -5.0], [DENSITY]), "measured_hz[1]", ["above 0 Hz", "-5 Hz"]),
    ("identify wrong shape", lambda r: rotormodal.identify(r, [[100.0, 200.0]], [DENSITY]), "measured_hz", ["1-D", "(1, 2)"]),
    ("identify wrong dtype", lambda r: rotormodal.identify(r, [100j], [DENSITY]), "measured_hz", ["dtype complex128"]),
    ("identify free twice", lambda r: rotormodal.identify(r, [100.0], [DENSITY, DENSITY]), "free", ["twice"]),
    ("identify bounds reversed", lambda r: rotormodal.identify(r, [100.0], [DENSITY], bounds={DENSITY: (9000, 5000)}), "bounds", ["lower < upper"]),
    ("identify bounds NaN", lambda r: rotormodal.identify(r, [100.0], [DENSITY], bounds={DENSITY: (NAN, 5000)}), "bounds", ["finite"]),
    ("identify starts negative", lambda r: rotormodal.identify(r, [100.0], [DENSITY], starts=-1), "starts", ["at least 1"]),
    ("identify starts past the limit", lambda r: rotormodal.identify(r, [100.0], [DENSITY], starts=10**9), "starts", ["1 to 1000", "1000000000"]),
    # run_campaign, diagnose, mac
    ("run_campaign path dtype", lambda r: rotormodal.run_campaign(None), "path", ["path"]),
    ("diagnose empty", lambda r: rotormodal.diagnose(CAMPAIGN, []), "campaigns", ["later campaign"]),
    ("diagnose confidence NaN", lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, confidence=NAN), "confidence", ["finite"]),
    ("diagnose repeatability negative", lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, repeatability_pct=-1), "repeatability_pct", ["percentage"]),
    ("diagnose shape_noise negative", lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, shape_noise=-1), "shape_noise", ["positive"]),
    ("diagnose locate dtype", lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, locate=3), "locate", ["sleeves.NAME.contact"]),
    ("diagnose locate no sleeve", lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, locate="sleeves.rotor.contact"), "locate", ["no sleeve named `rotor`"]),
    ("diagnose zones too many", lambda r: rotormodal.diagnose(CAMPAIGN, CAMPAIGN, locate="sleeves.armature.contact", zones=5000), "zones", ["1 to 1000 zones"]),
    ("mac path dtype", lambda r: rotormodal.mac(CAMPAIGN, 2), "second", ["path"]),
    # points
    ("points count too many", lambda r: rotormodal.points(r, count=500), "count", ["at most 21", "found 500 points"]),
    ("points modes too many", lambda r: rotormodal.points(r, modes=5000), "modes", ["1 to 1000 modes"]),
    ("points against empty", lambda r: rotormodal.points(r, against=[]), "against", ["empty"]),
    ("points against NaN", lambda r: rotormodal.points(r, against=[0.5, NAN]), "against", ["finite"]),
    ("points against negative", lambda r: rotormodal.points(r, against=[0.5, -1.0]), "against[1]", ["0 to 3.14", "-1 m"]),
    ("points against wrong shape", lambda r: rotormodal.points(r, against=[[0.5, 1.0]]), "against", ["1-D"]),
    ("points against wrong dtype", lambda r: rotormodal.points(r, against=["0.5", "1.0"]), "against", ["dtype"]),
    ("points noise zero", lambda r: rotormodal.points(r, frequency_noise=0), "frequency_noise", ["above 0"]),
    # synth
    ("synth frequencies NaN", lambda r: rotormodal.synth(r, 0.02, 3.12, frequencies=[100.0, NAN]), "frequencies", ["finite"]),
    ("synth frequencies negative", lambda r: rotormodal.synth(r, 0.02, 3.12, frequencies=[100.0, -5.0]), "frequencies[1]", ["above 0 Hz", "-5 Hz"]),
    ("synth frequencies wrong shape", lambda r: rotormodal.synth(r, 0.02, 3.12, frequencies=[[100.0, 200.0]]), "frequencies", ["1-D"]),
    ("synth frequencies wrong dtype", lambda r: rotormodal.synth(r, 0.02, 3.12, frequencies=["100"]), "frequencies", ["dtype"]),
    ("synth damping empty", lambda r: rotormodal.synth(r, 0.02, 3.12, damping=[]), "damping", ["(0, 1)"]),
    ("synth damping negative", lambda r: rotormodal.synth(r, 0.02, 3.12, damping=-0.01), "damping", ["(0, 1)"]),
    ("synth hit negative", lambda r: rotormodal.synth(r, -1.0, 3.12), "hit", ["0 to 3.14", "m"]),
    ("synth response sleeve", lambda r: rotormodal.synth(r, 0.02, "rotor@1.0"), "response", ["sleeve"]),
    ("synth modes too many", lambda r: rotormodal.synth(r, 0.02, 3.12, modes=5000), "modes", ["1 to 1000 modes"]),
    ("synth force zero", lambda r: rotormodal.synth(r, 0.02, 3.12, force=0), "force", ["above 0 N"]),
    ("synth force negative", lambda r: rotormodal.synth(r, 0.02, 3.12, force=-5), "force", ["above 0 N"]),
    ("synth sample_rate NaN", lambda r: rotormodal.synth(r, 0.02, 3.12, sample_rate=NAN), "sample_rate", ["finite"]),
    ("synth noise negative", lambda r: rotormodal.synth(r, 0.02, 3.12, noise_db=-1), "noise_db", ["dB"]),
]

# Names the library or the command line gives these values, which a Python caller never wrote.
FOREIGN = re.compile(r"field `|`set`|`at`|`speeds`|`band`|--[a-z]")


@pytest.mark.parametrize("label, call, name, words", AUDIT, ids=[a[0] for a in AUDIT])
def test_every_function_names_the_users_parameter(rotor, label, call, name, words):
    text = _message(call, rotor)
    # `name:`, `name[key]…:` (an item of it) or the library's quoting of it, "`name`:".
    assert re.match(rf"({re.escape(name)}|`{re.escape(name)}`)(\[[^]]*\][^:]*)?:", text), f"{label}: {text}"
    for w in words:
        assert w in text, f"{label}: {w!r} not in {text!r}"
    assert not FOREIGN.search(text), f"{label}: {text}"


def test_the_audit_calls_every_public_function():
    # A function added later without a row here is a function nobody audited.
    public = {n for n in rotormodal.__all__ if callable(getattr(rotormodal, n)) and n[0].islower()}
    methods = {"modes", "shapes", "with_values", "get", "campbell", "from_toml"}
    called = set()
    for _, call, _, _ in AUDIT:
        code = call.__code__
        called |= set(code.co_names)
    assert public <= called, sorted(public - called)
    assert methods <= called, sorted(methods - called)
