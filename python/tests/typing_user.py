# pyright: strict
"""A user's script that calls every function of rotormodal: CI checks it with mypy --strict
and pyright (the stubs and annotations), and test_issue31 runs it (from the repository root)."""

import copy
import pickle

import numpy as np
import numpy.typing as npt

import rotormodal
from rotormodal import InputError

REC = "recordings/exciter"

rotor: rotormodal.Rotor = rotormodal.load_rotor("models/exciter.toml", set={"materials.armature.density": 6035})
same = rotormodal.Rotor(rotor.to_toml())
again: rotormodal.Rotor = pickle.loads(pickle.dumps(rotor))
deep = copy.deepcopy(rotor)
stamp: str = rotormodal.build
print(rotormodal.__version__, stamp, rotor.name, rotor.length_m, rotor.rigid_body_modes, rotor.get("materials.armature.density"))
f: npt.NDArray[np.float64] = rotor.modes(count=3, method="exact")
band = same.modes(fmin=100.0, fmax=700.0, method="fe")
w = again.shapes(np.array([0.02, 1.57]), modes=2)
w_sleeve = deep.shapes(["armature@1.57", 1.57], modes=2)
w_one = deep.shapes("armature@1.57", modes=1)
heavy = rotor.with_values({"materials.armature.density": 7000.0, "shaft.left": "free"})
many = rotormodal.modes_many([rotor, heavy], count=2)
c: rotormodal.Campbell = rotormodal.load_rotor("models/exciter-bearings.toml").campbell(np.linspace(0, 3600, 3), fmax=150.0)
speeds: npt.NDArray[np.float64] = c.speeds_rpm

rec: rotormodal.Recording = rotormodal.read_recording(f"{REC}/hit-C.wav", time_unit="s")
data: npt.NDArray[np.float64] = rec.data
modes: rotormodal.Modes = rotormodal.peaks((f"{REC}/hit-A.csv", f"{REC}/hit-C.wav"), fmax=1000.0, method="lscf", window="exp")
from_array = rotormodal.peaks(data.astype(np.float32), sample_rate=rec.sample_rate, fmax=1000.0, zero_pad=1)
counts = rotormodal.peaks(np.round(data * 1000).astype(np.int32), sample_rate=rec.sample_rate, scale=[1e-3, 1e-3], method="peak")
shapes: npt.NDArray[np.complex128] = modes.shapes
frfs: rotormodal.Frfs = rotormodal.frf([f"{REC}/hit-A.csv", f"{REC}/hit-C.wav"])
fitted = rotormodal.estimate_modes(frfs.frf, frfs.frequencies_hz, fmin=20.0, fmax=700.0, decay_rate=frfs.decay_rate, count=5)
ident: rotormodal.Identification = rotormodal.identify(rotor, [103.1, 173.4, 232.8], ["materials.armature.density"], starts=1, objective="frequency", pairing="order")
camp: rotormodal.Campaign = rotormodal.run_campaign(f"{REC}/test.toml")
mac: rotormodal.Mac = rotormodal.mac(f"{REC}/test.toml", "recordings/exciter-loosened/test.toml")
places: rotormodal.Points = rotormodal.points(rotor, count=3, modes=3, against=[0.02, 1.57, 3.12])
diag: rotormodal.Diagnosis = rotormodal.diagnose(f"{REC}/test.toml", ["recordings/exciter-loosened/test.toml"], confidence=0.95)
synthetic: rotormodal.Recording = rotormodal.synth(rotor, "armature@1.0", 3.12, modes=3, duration=3.0, noise_db=60.0)
try:
    rotor.modes(count=-1)
except InputError as e:
    print("refused:", e)
print(f[0], band[0], w.shape, w_sleeve.shape, many.shape, speeds.shape, shapes.shape, from_array.frequencies_hz[0])
print(counts.frequencies_hz[0], fitted.frequencies_hz[0], ident.parameters, camp.modes.frequencies_hz[0], mac.matrix.shape)
print(len(diag.shifts), places.positions_m, synthetic.sample_rate, modes.to_dict()["method"], c.to_dict()["lines"][0]["label"])
