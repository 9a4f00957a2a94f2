"""A campaign's test.uff read by pyuff: the report's modes, the true damping (0.8 %, what the
exciter's recordings were made with), the campaign's point names and the channels' units."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

pyuff = pytest.importorskip("pyuff", reason="pyuff is not installed (pip install pyuff)")

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("ROTORMODAL_BIN", str(ROOT / "target" / "release" / "rotormodal"))
REC = ROOT / "recordings" / "exciter"


@pytest.mark.parametrize("binary", [False, True], ids=["ascii", "binary-58b"])
def test_pyuff_reads_the_campaigns_modes_points_and_units(tmp_path, binary):
    campaign = tmp_path / "test.toml"
    campaign.write_text(
        f'rotor = "{ROOT / "models" / "exciter.toml"}"\n'
        "[points]\nA = 0.02\nB = 1.57\nC = 3.12\n"
        + "".join(
            f'[[recordings]]\nfile = "{REC / f}"\nhit = "{h}"\nresponse = "C"\n'
            for f, h in [("hit-A.csv", "A"), ("hit-B.wav", "B"), ("hit-C.wav", "C")]
        )
        + "[signal]\nfmax = 1000.0\n"
    )
    out = tmp_path / "report"
    run = subprocess.run(
        [BIN, "run", str(campaign), "--out", str(out), "--format", "json", "--quiet"]
        + (["--uff-binary"] if binary else []),
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout)
    sets = pyuff.UFF(str(out / "test.uff")).read_sets()
    by_type = {}
    for s in sets:
        by_type.setdefault(s["type"], []).append(s)
    # Geometry: the three points along the shaft, m (dataset 164: SI).
    assert by_type[164][0]["length"] == 1.0
    geo = by_type[15][0]
    assert list(geo["node_nums"]) == [1, 2, 3]
    assert np.allclose(geo["x"], [0.02, 1.57, 3.12])
    # FRFs: response C (node 3), reference the hit point; the driving point findable.
    frfs = by_type[58]
    assert len(frfs) == 3
    assert all(f["binary"] == int(binary) for f in frfs), [f["binary"] for f in frfs]
    names = [(f["rsp_ent_name"].strip(), f["ref_ent_name"].strip()) for f in frfs]
    assert names == [("C", "A"), ("C", "B"), ("C", "C")]
    driving = [f for f in frfs if f["rsp_node"] == f["ref_node"]]
    assert len(driving) == 1 and driving[0]["ref_ent_name"].strip() == "C"
    for f in frfs:
        assert f["ordinate_axis_units_lab"].strip() == "m/s^2"
        assert f["orddenom_axis_units_lab"].strip() == "N"
    # Modes: the report's frequencies, the true damping within 0.5 %.
    modes = by_type[55]
    freqs = [m["freq"] for m in modes]
    assert np.allclose(freqs, report["table2"]["frequencies_hz"], rtol=1e-5)
    for m in modes:
        assert abs(m["modal_damp_vis"] - 0.008) / 0.008 < 0.005, m["modal_damp_vis"]
        assert list(m["node_nums"]) == [1, 2, 3]


@pytest.mark.parametrize("spacing", ["even", "uneven"])
def test_rotormodal_reads_the_complex_frfs_pyuff_writes_as_binary_58b(tmp_path, spacing):
    # pyuff writes a 58b's byte count as points x 8 for complex ordinates too (half their
    # length) and ignores it on reading; rotormodal reads the length from record 7 where the
    # count's does not end at the dataset's closing -1. An FRF of one mode at 100 Hz, ζ 1 %.
    f = np.linspace(1.0, 400.0, 800)
    w, wn = 2 * np.pi * f, 2 * np.pi * 100.0
    h = -(w**2) / (wn**2 - w**2 + 2j * 0.01 * wn * w)
    data = pyuff.prepare_58(
        binary=1,
        func_type=4,
        rsp_node=1,
        rsp_dir=1,
        ref_node=1,
        ref_dir=1,
        abscissa_spacing=1 if spacing == "even" else 0,
        data=h,
        x=f,
        ordinate_axis_units_lab="m/s^2",
        orddenom_axis_units_lab="N",
        abscissa_axis_units_lab="Hz",
        abscissa_spec_data_type=18,
        ordinate_spec_data_type=12,
        orddenom_spec_data_type=13,
        rsp_ent_name="acc",
        ref_ent_name="hammer",
        id1="pyuff binary FRF",
    )
    path = tmp_path / "frf.uff"
    pyuff.UFF(str(path)).write_sets([data], mode="add")
    run = subprocess.run(
        [BIN, "peaks", str(path), "--fmax", "400", "--format", "json", "--quiet"],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    modes = json.loads(run.stdout)["modes"]
    assert len(modes) == 1, modes
    assert abs(modes[0]["frequency_hz"] - 100.0) < 0.05, modes
