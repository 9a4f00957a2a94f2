"""The Python package gives the command line's numbers, to the last bit, and its errors."""

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import rotormodal

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("ROTORMODAL_BIN", str(ROOT / "target" / "release" / "rotormodal"))
MODELS = sorted((ROOT / "models").glob("*.toml"))
REC = ROOT / "recordings" / "exciter"
FREE = [
    "materials.armature.youngs_modulus",
    "materials.armature.density",
    "sleeves.armature.contact.k_w",
    "sleeves.armature.contact.k_theta",
]
BOUNDS = {FREE[0]: (10e9, 130e9), FREE[1]: (3000.0, 9000.0)}


def cli(*args, check=True):
    out = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    if check:
        assert out.returncode == 0, out.stderr
    return out


def cli_json(*args):
    return json.loads(cli(*args).stdout)


@pytest.mark.parametrize("model", MODELS, ids=lambda p: p.stem)
def test_frequencies_equal_the_command_line_to_the_last_bit(model):
    mine = rotormodal.load_rotor(model).modes(count=8)
    theirs = cli_json("modes", model, "--count", 8, "--format", "json")["frequencies_hz"]
    assert mine.tolist() == theirs


@pytest.mark.parametrize("model", MODELS[:2], ids=lambda p: p.stem)
def test_fe_frequencies_equal_the_command_line_to_the_last_bit(model):
    mine = rotormodal.load_rotor(model).modes(count=5, method="fe")
    theirs = cli_json("modes", model, "--count", 5, "--method", "fe", "--format", "json")
    assert mine.tolist() == theirs["frequencies_hz"]


def test_a_band_search_equals_the_command_line():
    mine = rotormodal.load_rotor(ROOT / "models/stepped-rotor.toml").modes(fmin=100, fmax=3000)
    theirs = cli_json("modes", "models/stepped-rotor.toml", "--fmin", 100, "--fmax", 3000, "--format", "json")
    assert mine.tolist() == theirs["frequencies_hz"]


def test_with_values_equals_set_on_the_command_line():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    heavy = r.with_values({"materials.armature.density": 7000, "shaft.left": "pinned"})
    theirs = cli_json("modes", "models/exciter.toml", "--count", 5, "--format", "json",
                      "--set", "materials.armature.density=7000", "--set", "shaft.left=pinned")
    assert heavy.modes(count=5).tolist() == theirs["frequencies_hz"]
    assert heavy.get("materials.armature.density") == 7000
    assert r.get("materials.armature.density") != 7000, "the original is unchanged"
    dense = cli_json("modes", "models/exciter.toml", "--count", 5, "--format", "json",
                     "--set", "materials.armature.density=7000")
    loaded = rotormodal.load_rotor(ROOT / "models/exciter.toml", set={"materials.armature.density": 7000})
    assert loaded.modes(count=5).tolist() == dense["frequencies_hz"]


def test_modes_many_equals_one_at_a_time():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    rotors = [r.with_values({"materials.armature.density": d}) for d in (4000, 5000, 6000, 7000)]
    many = rotormodal.modes_many(rotors, count=5)
    assert many.shape == (4, 5)
    for row, rotor in zip(many, rotors):
        assert row.tolist() == rotor.modes(count=5).tolist()


def test_shapes_are_one_row_per_mode_and_equal_the_sampled_shape_at_its_points(tmp_path):
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    w = r.shapes([0.0, 1.57, r.length_m], modes=4)
    assert w.shape == (4, 3)
    csv = tmp_path / "shapes.csv"
    cli("modes", "models/exciter.toml", "--count", 4, "--shapes", csv)
    rows = [l.split(",") for l in csv.read_text().splitlines()[1:]]
    for k in range(4):
        shaft = [float(x[4]) for x in rows if x[0] == str(k + 1) and x[2] == "shaft"]
        assert abs(w[k, 0] - shaft[0]) < 1e-9 and abs(w[k, 2] - shaft[-1]) < 1e-9


def test_peaks_on_an_array_equal_peaks_on_the_same_data_as_a_wav():
    wav = REC / "hit-C.wav"
    rec = rotormodal.read_recording(wav)
    assert rec.roles == ["force", "response"] and rec.sample_rate == 2560
    from_file = rotormodal.peaks(wav, fmax=1000).to_dict()
    from_array = rotormodal.peaks(rec.data, sample_rate=rec.sample_rate, fmax=1000).to_dict()
    assert from_array["frequencies_hz"] == from_file["frequencies_hz"]
    assert from_array["damping_ratios"] == from_file["damping_ratios"]
    assert from_array["recordings"][0]["channels"][0]["peaks"] == from_file["recordings"][0]["channels"][0]["peaks"]


def test_peaks_of_the_campaign_equal_the_command_line():
    files = [REC / "hit-A.csv", REC / "hit-B.wav", REC / "hit-C.wav"]
    mine = rotormodal.peaks(files, fmax=1000).to_dict()
    theirs = cli_json("peaks", *files, "--fmax", 1000, "--format", "json")
    assert mine == theirs


def test_lscf_peaks_equal_the_command_line():
    files = [REC / "hit-A.csv", REC / "hit-B.wav", REC / "hit-C.wav"]
    mine = rotormodal.peaks(files, fmax=1000, method="lscf").to_dict()
    theirs = cli_json("peaks", *files, "--fmax", 1000, "--method", "lscf", "--format", "json")
    assert mine == theirs
    assert len(mine["modes"]) == 5 and mine["method"] == "lscf"


def test_frf_gives_h1_h2_and_coherence():
    r = rotormodal.frf(REC / "hit-C.wav")
    f, h1, h2, g = r.frequencies_hz, r.frf[0], r.h2[0], r.coherence[0]
    assert f.shape == h1.shape == h2.shape == g.shape
    assert np.iscomplexobj(h1) and np.all((g >= 0) & (g <= 1 + 1e-12))
    # Coherence is |H1| / |H2| by definition.
    k = np.argmax(np.abs(h1[1:])) + 1
    assert abs(abs(h1[k]) / abs(h2[k]) - g[k]) < 1e-9


def test_identify_equals_the_command_line():
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    mine = rotormodal.identify(r, [103.1, 173.4, 232.8, 389.1, 610.9], FREE, bounds=BOUNDS).to_dict()
    args = ["identify", "models/exciter.toml", "--measured", REC / "table2.csv", "--free", ",".join(FREE),
            "--bounds", f"{FREE[0]}=10e9:130e9", "--bounds", f"{FREE[1]}=3000:9000", "--format", "json"]
    theirs = cli_json(*args)
    assert mine["parameters"] == theirs["parameters"]
    assert mine["standard_errors"] == theirs["standard_errors"]
    assert mine["pairs"] == theirs["pairs"]


def test_run_campaign_equals_report_json(tmp_path):
    mine = rotormodal.run_campaign(REC / "test.toml", out=tmp_path / "report").to_dict()
    theirs = cli_json("run", REC / "test.toml", "--quiet", "--format", "json")
    mine.pop("rotor"), theirs.pop("rotor")
    assert mine == theirs
    assert (tmp_path / "report" / "report.html").exists()


def test_campbell_equals_the_command_line():
    r = rotormodal.load_rotor(ROOT / "models/exciter-bearings.toml")
    c = r.campbell(np.linspace(0, 3600, 4), fmax=300)
    theirs = cli_json("campbell", "models/exciter-bearings.toml", "--speeds", "0:3600:4", "--fmax", 300, "--format", "json")
    assert c.to_dict() == theirs
    assert isinstance(c.speeds_rpm, np.ndarray) and c.frequencies_hz.shape == (len(c.labels), 4)
    for k, line in enumerate(theirs["lines"]):
        assert [None if np.isnan(x) else x for x in c.frequencies_hz[k]] == line["frequencies_hz"]


def test_every_docstring_example_runs(monkeypatch):
    import doctest

    monkeypatch.chdir(ROOT)
    # doctest's finder does not look inside native classes: collect the docstrings by hand.
    objects = {name: getattr(rotormodal, name) for name in rotormodal.__all__}
    objects["rotormodal"] = rotormodal
    for cls in (rotormodal.Rotor, rotormodal.Recording):
        objects.update({f"{cls.__name__}.{k}": getattr(cls, k) for k in dir(cls) if not k.startswith("_")})
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    tests = [
        parser.get_doctest(o.__doc__, {"rotormodal": rotormodal}, name, None, 0)
        for name, o in sorted(objects.items())
        if isinstance(getattr(o, "__doc__", None), str) and ">>>" in o.__doc__
    ]
    assert len(tests) >= 12, [t.name for t in tests]
    for t in tests:
        runner.run(t)
    assert runner.summarize(verbose=False).failed == 0


def test_bad_inputs_raise_input_error_with_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[shaft]\nsections = [ { length = -1, outer_diameter = 0.1 } ]\n")
    with pytest.raises(rotormodal.InputError) as e:
        rotormodal.load_rotor(bad)
    out = cli("modes", bad, check=False)
    assert out.returncode == 2
    assert out.stderr.strip().endswith(str(e.value)), (out.stderr, str(e.value))
    assert isinstance(e.value, ValueError)
    r = rotormodal.load_rotor(ROOT / "models/exciter.toml")
    with pytest.raises(rotormodal.InputError, match="no material named"):
        r.with_values({"materials.armatur.density": 1})
    with pytest.raises(rotormodal.InputError, match="sample_rate"):
        rotormodal.peaks(np.zeros((2, 100)))
    with pytest.raises(rotormodal.InputError, match="method"):
        r.modes(method="magic")
    with pytest.raises(rotormodal.InputError, match="empty array"):
        rotormodal.peaks(np.zeros((0, 10)), sample_rate=1000)
    with pytest.raises(rotormodal.InputError):
        rotormodal.read_recording(ROOT / "tests/bad-inputs/truncated.npy")
    with pytest.raises(rotormodal.InputError, match="positions on the shaft"):
        r.shapes([-1.0])


def test_the_monte_carlo_example_runs():
    sys.path.insert(0, str(ROOT / "python" / "examples"))
    import monte_carlo

    f = monte_carlo.main(n=64, plot=False)
    assert f.shape == (64, 5) and np.all(np.isfinite(f))
    # The spread of the first mode covers the model at the identified values.
    assert f[:, 0].min() < 112.93 < f[:, 0].max()
