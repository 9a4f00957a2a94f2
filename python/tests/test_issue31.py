"""Arrays as users pass them, the estimator on FRFs in memory, typed results, a picklable
rotor and the rest of the tool from Python (issue 31)."""

import copy
import dataclasses
import json
import os
import pathlib
import pickle
import subprocess
import sys

import numpy as np
import pytest

import rotormodal

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("ROTORMODAL_BIN", str(ROOT / "target" / "release" / "rotormodal"))
REC = ROOT / "recordings" / "exciter"
LOOSE = ROOT / "recordings" / "exciter-loosened"
FILES = [REC / "hit-A.csv", REC / "hit-B.wav", REC / "hit-C.wav"]
MODELS = sorted((ROOT / "models").glob("*.toml"))


def cli_json(*args):
    out = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


@pytest.fixture(scope="module")
def hit_c():
    return rotormodal.read_recording(REC / "hit-C.wav")


def same_modes(a, b):
    assert a.frequencies_hz.tolist() == b.frequencies_hz.tolist()
    assert a.damping_ratios.tolist() == b.damping_ratios.tolist()


# --- Arrays -------------------------------------------------------------------------------


def test_a_float32_array_gives_the_modes_of_the_same_numbers_as_float64(hit_c):
    # float32 → float64 is exact: the same numbers, the same modes to the bit.
    a32 = hit_c.data.astype(np.float32)
    mine = rotormodal.peaks(a32, sample_rate=hit_c.sample_rate, fmax=1000)
    same_modes(mine, rotormodal.peaks(a32.astype(np.float64), sample_rate=hit_c.sample_rate, fmax=1000))


def test_integer_counts_times_their_scale_are_the_volts(hit_c):
    q = np.abs(hit_c.data).max(axis=1) / 30000  # a 16-bit converter's step per channel
    counts = np.round(hit_c.data / q[:, None]).astype(np.int16)
    mine = rotormodal.peaks(counts, sample_rate=hit_c.sample_rate, scale=q, fmax=1000)
    volts = counts.astype(np.float64) * q[:, None]
    same_modes(mine, rotormodal.peaks(volts, sample_rate=hit_c.sample_rate, fmax=1000))
    # Quantised to 16 bits, the modes stay those of the file.
    wav = rotormodal.peaks(REC / "hit-C.wav", fmax=1000)
    assert np.allclose(mine.frequencies_hz, wav.frequencies_hz, rtol=1e-4)


def test_a_1d_array_is_one_response_channel(hit_c):
    one = rotormodal.peaks(hit_c.data[1], sample_rate=hit_c.sample_rate, fmax=1000)
    two_d = rotormodal.peaks(hit_c.data[1:2], sample_rate=hit_c.sample_rate, force="none", fmax=1000)
    same_modes(one, two_d)
    assert len(one.frequencies_hz) >= 4


def test_fortran_ordered_and_strided_views_give_the_same_modes(hit_c):
    base = rotormodal.peaks(hit_c.data, sample_rate=hit_c.sample_rate, fmax=1000)
    wide = np.zeros((2, 2 * hit_c.data.shape[1]))
    wide[:, ::2] = hit_c.data
    for a in (np.asfortranarray(hit_c.data), wide[:, ::2], hit_c.data.tolist()):
        same_modes(rotormodal.peaks(a, sample_rate=hit_c.sample_rate, fmax=1000), base)


def test_a_tuple_of_paths_is_a_list_of_paths():
    same_modes(rotormodal.peaks(tuple(FILES), fmax=1000), rotormodal.peaks(list(FILES), fmax=1000))


def test_a_samples_by_channels_array_is_refused_with_a_hint_to_transpose(hit_c):
    with pytest.raises(rotormodal.InputError, match="transpose"):
        rotormodal.peaks(hit_c.data.T, sample_rate=hit_c.sample_rate)
    with pytest.raises(rotormodal.InputError, match="transpose"):
        rotormodal.frf(hit_c.data.T, sample_rate=hit_c.sample_rate)


@pytest.mark.parametrize(
    "call",
    [
        lambda r: r.modes(count=-1),
        lambda r: r.modes(count=0),
        lambda r: r.shapes([1.0], modes=-1),
        lambda r: r.shapes(["armature@x"]),
        lambda r: rotormodal.modes_many([r], count=-1),
        lambda r: rotormodal.peaks(FILES, count=-1),
        lambda r: rotormodal.peaks(FILES, fmin="low"),
        lambda r: rotormodal.peaks(FILES, window="kaiser"),
        lambda r: rotormodal.peaks(FILES, exp_end=2.0),
        lambda r: rotormodal.peaks(np.zeros((2, 100), dtype=bool), sample_rate=1000),
        lambda r: rotormodal.peaks(np.zeros((2, 100), dtype=complex), sample_rate=1000),
        lambda r: rotormodal.peaks(np.zeros((2, 2, 100)), sample_rate=1000),
        lambda r: rotormodal.identify(r, [100.0], ["materials.armature.density"], starts=-2),
        lambda r: rotormodal.points(r, count=-1),
        lambda r: rotormodal.synth(r, 0.02, 3.12, hits=-1),
        lambda r: rotormodal.estimate_modes(np.zeros((2, 10), complex), np.arange(10.0), fmin=0, fmax=5, count=-1),
    ],
    ids=lambda c: "",
)
def test_every_bad_argument_raises_input_error(call):
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    with pytest.raises(rotormodal.InputError):
        call(r)


# --- The estimator on FRFs in memory --------------------------------------------------------


def test_frf_returns_the_frfs_the_estimator_fits():
    f = rotormodal.frf(FILES)
    p = rotormodal.peaks(FILES, fmax=1000).to_dict()
    # The estimator's band starts at its first line above 0: the FRFs' line spacing.
    assert f.frequencies_hz[1] == p["lscf"]["band_hz"][0]
    assert f.frf.shape == (3, len(f.frequencies_hz)) and f.frf.dtype == np.complex128
    assert f.points == tuple(f"{r}:acceleration" for r in map(str, FILES))
    assert f.decay_rate > 0 and f.band_top_hz >= 1000


def test_estimate_modes_on_the_shipped_tests_frfs_equals_peaks():
    f = rotormodal.frf(FILES)
    mine = rotormodal.estimate_modes(f.frf, f.frequencies_hz, fmin=0, fmax=1000, decay_rate=f.decay_rate)
    theirs = rotormodal.peaks(FILES, fmax=1000)
    assert len(mine.frequencies_hz) == len(theirs.frequencies_hz) == 5
    assert np.allclose(mine.frequencies_hz, theirs.frequencies_hz, rtol=1e-9, atol=0)
    assert np.allclose(mine.damping_ratios, theirs.damping_ratios, rtol=1e-9, atol=0)
    assert np.allclose(mine.shapes, theirs.shapes, rtol=0, atol=1e-9)


def ema_example(outputs=6, inputs=1):
    """An FRF matrix as sdypy-EMA's examples build one: receptance of three modes of a
    free-free beam (sine shapes), lines every 0.5 Hz to 1 kHz, complex, outputs × inputs ×
    lines; the modes it holds are the truth."""
    f = np.arange(0, 1000.5, 0.5)
    w = 2 * np.pi * f
    fn = np.array([120.0, 310.0, 560.0])
    zeta = np.array([0.01, 0.015, 0.008])
    x = np.linspace(0.05, 0.95, outputs)
    phi = np.array([np.sin((k + 1) * np.pi * x + 0.3) for k in range(3)])  # modes × outputs
    ref = phi[:, [0, outputs - 1][:inputs]]  # modes × inputs
    wn = 2 * np.pi * fn
    h = np.zeros((outputs, inputs, len(f)), complex)
    for r in range(3):
        h += (phi[r][:, None, None] * ref[r][None, :, None]) / (wn[r] ** 2 - w**2 + 2j * zeta[r] * wn[r] * w)
    return h, f, fn, zeta, phi


def test_estimate_modes_finds_the_modes_of_an_sdypy_ema_style_frf_matrix():
    h, f, fn, zeta, phi = ema_example()
    m = rotormodal.estimate_modes(h, f, fmin=20, fmax=900)
    assert m.frequencies_hz.shape == (3,) and m.shapes.shape == (3, 6)
    assert np.allclose(m.frequencies_hz, fn, rtol=1e-6)
    assert np.allclose(m.damping_ratios, zeta, rtol=1e-4)
    for k in range(3):
        mac = abs(np.vdot(m.shapes[k], phi[k])) ** 2 / (np.vdot(m.shapes[k], m.shapes[k]).real * phi[k] @ phi[k])
        assert mac > 0.9999, (k, mac)
    assert m.points[0] == "o0:i0"
    # FRFs × lines is the same one-reference matrix.
    same_modes(rotormodal.estimate_modes(h[:, 0, :], f, fmin=20, fmax=900), m)


def test_estimate_modes_fits_two_references_together_and_one_alone():
    h, f, fn, zeta, _ = ema_example(inputs=2)
    both = rotormodal.estimate_modes(h, f, fmin=20, fmax=900, outputs=list("abcdef"), inputs=["hit1", "hit2"])
    assert np.allclose(both.frequencies_hz, fn, rtol=1e-6) and both.shapes.shape == (3, 12)
    assert both.points[:2] == ("a:hit1", "a:hit2")
    alone = rotormodal.estimate_modes(h, f, fmin=20, fmax=900, reference=1)
    assert np.allclose(alone.frequencies_hz, fn, rtol=1e-6) and alone.shapes.shape == (3, 6)
    with pytest.raises(rotormodal.InputError, match="transpose"):
        rotormodal.estimate_modes(h[:, 0, :].T, f, fmin=20, fmax=900)
    with pytest.raises(rotormodal.InputError, match="ascending"):
        rotormodal.estimate_modes(h, f[::-1], fmin=20, fmax=900)


# --- Typed results --------------------------------------------------------------------------


def test_results_are_frozen_classes_of_numpy_arrays_with_one_shape_of_data():
    p = rotormodal.peaks(FILES, fmax=1000)
    assert isinstance(p, rotormodal.Modes) and p.method == "lscf"
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.method = "peak"
    assert p.frequencies_hz.dtype == np.float64 and p.shapes.dtype == np.complex128
    assert p.shapes.shape == (len(p.frequencies_hz), len(p.points)) == (5, 3)
    # Shapes as the JSON gives them, complex; largest component 1.
    d = p.to_dict()
    assert p.shapes[0, 2] == complex(d["modes"][0]["shape"][2]["re"], d["modes"][0]["shape"][2]["im"])
    assert np.allclose(np.abs(p.shapes).max(axis=1), 1.0)
    peak = rotormodal.peaks(FILES, fmax=1000, method="peak")
    assert peak.method == "peak" and peak.shapes.shape == (len(peak.frequencies_hz), 0)
    # The campaign's Table 2 is the same class, the same numbers; its shapes are the same
    # modes at the campaign's points A, B, C (hit-A, hit-B, hit-C), the same layout.
    campaign = rotormodal.run_campaign(REC / "test.toml")
    same_modes(campaign.modes, p)
    assert campaign.modes.points == ("A", "B", "C") and campaign.modes.shapes.shape == (5, 3)
    rows = campaign.to_dict()["modal"]["shapes"]["modes"]
    assert campaign.modes.shapes[1, 0] == complex(*rows[1]["shape"][0])
    assert np.allclose(campaign.modes.shapes, p.shapes, atol=1e-9)


def test_to_dataframe_and_plot_where_pandas_and_matplotlib_are_installed():
    pd = pytest.importorskip("pandas")
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    p = rotormodal.peaks(FILES, fmax=1000)
    df = p.to_dataframe()
    assert isinstance(df, pd.DataFrame) and list(df["frequency_hz"]) == p.frequencies_hz.tolist()
    assert df.shape == (5, 2 + 3)
    c = rotormodal.load_rotor(ROOT / "models/exciter-bearings.toml").campbell(np.linspace(0, 3600, 4), fmax=300)
    assert len(c.to_dataframe()) == len(c.labels) * 4
    for result in (p, c, rotormodal.frf(REC / "hit-C.wav")):
        ax = result.plot()
        assert len(ax.lines) + len(ax.collections) >= 1


# --- Rotor, points on sleeves, version ------------------------------------------------------


@pytest.mark.parametrize("model", MODELS, ids=lambda p: p.stem)
def test_a_rotor_pickles_and_deep_copies_to_the_same_rotor(model):
    r = rotormodal.load_rotor(model)
    for other in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r), copy.copy(r)):
        assert other.modes(count=6).tolist() == r.modes(count=6).tolist()
        assert other.name == r.name


def test_a_rotor_with_values_pickles_with_its_values():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml").with_values({"materials.armature.density": 7123.5})
    back = pickle.loads(pickle.dumps(r))
    assert back.get("materials.armature.density") == 7123.5
    assert back.modes(count=5).tolist() == r.modes(count=5).tolist()


def test_shapes_on_a_sleeve_equal_the_command_lines_at():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    mine = r.shapes(["armature@1.57", 1.57, "0.02"], modes=3)
    theirs = cli_json("modes", "models/exciter.toml", "--count", 3, "--at", "armature@1.57", "--at", 1.57, "--at", 0.02, "--format", "json")
    assert mine.tolist() == theirs["w_at"]
    with pytest.raises(rotormodal.InputError, match="sleeve"):
        r.shapes(["nosuch@1.57"])


def test_the_version_is_the_packages():
    import tomllib

    meta = tomllib.loads((ROOT / "python" / "pyproject.toml").read_text())
    assert rotormodal.__version__ == meta["project"]["version"]


# --- The rest of the tool -------------------------------------------------------------------


def test_signal_options_equal_the_command_lines():
    mine = rotormodal.peaks(FILES, fmax=1000, window="hann", zero_pad=2, method="peak").to_dict()
    theirs = cli_json("peaks", *FILES, "--fmax", 1000, "--window", "hann", "--zero-pad", 2, "--method", "peak", "--format", "json")
    assert mine == theirs
    mine = rotormodal.peaks(FILES, fmax=1000, exp_end=0.2).to_dict()
    assert mine == cli_json("peaks", *FILES, "--fmax", 1000, "--exp-end", 0.2, "--format", "json")


def test_mac_and_diagnose_equal_the_command_line():
    m = rotormodal.mac(REC / "test.toml", LOOSE / "test.toml")
    assert m.to_dict() == cli_json("mac", REC / "test.toml", LOOSE / "test.toml", "--format", "json")
    assert m.matrix.shape == (len(m.first_hz), len(m.second_hz))
    d = rotormodal.diagnose(REC / "test.toml", [LOOSE / "test.toml"])
    assert d.to_dict() == cli_json("diagnose", REC / "test.toml", LOOSE / "test.toml", "--quiet", "--format", "json")
    assert len(d.shifts) == 5


def test_points_equal_the_command_line():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    p = rotormodal.points(r, count=3, modes=3, against=np.array([0.02, 1.57, 3.12]))
    theirs = cli_json("points", "models/exciter.toml", "--count", 3, "--modes", 3, "--against", "0.02,1.57,3.12", "--format", "json")
    assert p.to_dict() == theirs
    assert p.positions_m.shape == (3,) and p.auto_mac.shape == (3, 3)


def test_synth_gives_a_recording_whose_modes_are_the_models():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    rec = rotormodal.synth(r, "armature@1.0", 3.12, modes=4, duration=6, seed=3)
    assert rec.roles == ["force", "response"] and rec.data.shape == (2, 6 * 2560)
    p = rotormodal.peaks(rec, fmax=500)
    assert np.allclose(p.frequencies_hz, r.modes(count=4), rtol=1e-4)
    assert np.allclose(p.damping_ratios, 0.008, rtol=1e-2)


def test_the_typing_script_runs():
    # The script mypy --strict and pyright check in CI; here it runs, every function in it.
    out = subprocess.run([sys.executable, str(ROOT / "python" / "tests" / "typing_user.py")], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr


def test_the_installed_package_is_the_wheel_ci_built():
    wheel = os.environ.get("ROTORMODAL_WHEEL")
    if wheel is None:
        pytest.skip("ROTORMODAL_WHEEL not set (CI sets it to the wheel it built and installed)")
    from importlib.metadata import distribution

    assert pathlib.Path(wheel).is_file()
    assert pathlib.Path(wheel).name.startswith(f"rotormodal-{rotormodal.__version__}-")
    assert distribution("rotormodal").version == rotormodal.__version__


def test_the_type_checkers_catch_a_wrong_call(tmp_path):
    # The other side of the typing script: the signatures reach mypy (a required keyword
    # missing, a method outside its Literal, an array taken for a string are all flagged).
    pytest.importorskip("mypy")
    bad = tmp_path / "bad.py"
    bad.write_text(
        "import numpy as np\nimport rotormodal\n"
        "r = rotormodal.load_rotor('models/exciter.toml')\n"
        "m = rotormodal.estimate_modes(np.zeros((2, 10), complex), np.arange(10.0), fmax=5)\n"
        "p = rotormodal.peaks('x.wav', method='lsfc')\n"
        "x: str = r.modes(count=3)\n"
    )
    out = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental", str(bad)], capture_output=True, text=True)
    assert out.returncode == 1, out.stdout
    for line in (4, 5, 6):
        assert f"bad.py:{line}: error" in out.stdout, out.stdout
