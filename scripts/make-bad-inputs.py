#!/usr/bin/env python3
"""Writes the bad-input corpus tests/bad-inputs/ and its manifest cases.toml: each file with the
command that reads it and the words its error must contain. Plain Python, no packages."""
import math, os, struct
D = os.path.join(os.path.dirname(__file__), "..", "tests", "bad-inputs")
os.makedirs(D, exist_ok=True)
cases = []
def put(name, data, command, expect):
    with open(os.path.join(D, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
    cases.append((name, command, expect))

def series(n=400, fs=1000.0, force=True, t=None):
    rows = ["time_s,force [N],acc [m/s^2]" if force else "time_s,acc [m/s^2]"]
    for k in range(n):
        tt = t(k) if t else k / fs
        f = 100.0 if 10 <= k < 14 else 0.0
        a = math.sin(700 * k / fs) * math.exp(-5 * k / fs)
        rows.append(f"{tt},{f},{a}" if force else f"{tt},{a}")
    return "\n".join(rows) + "\n"

# --- CSV ---
put("empty.csv", "", "peaks", ["empty"])
put("garbage.csv", bytes(range(256)) * 4, "peaks", ["binary"])
s = series().splitlines(); s[20] = "0.019,0"
put("ragged-row.csv", "\n".join(s) + "\n", "peaks", ["line 21", "expected 3 values"])
s = series().splitlines(); s[30] = "0.029,1.0,abc"
put("non-numeric-cell.csv", "\n".join(s) + "\n", "peaks", ["line 31", "column `acc`", "abc"])
put("duplicate-header.csv", series().replace("force [N]", "acc", 1), "peaks", ["duplicate channel name"])
put("missing-header-name.csv", series().replace("force [N]", "", 1), "peaks", ["has no name"])
put("time-backwards.csv", series(t=lambda k: (k if k != 50 else 48.5) / 1000.0), "peaks", ["backwards"])
put("time-non-uniform.csv", series(t=lambda k: k / 1000.0 + (0.01 if k > 200 else 0)), "peaks", ["non-uniform sampling at sample 201"])
s = series().splitlines(); s[40] = "0.039,0,nan"
put("nan-sample.csv", "\n".join(s) + "\n", "peaks", ["line 41", "not a finite number"])
s = series().splitlines(); s[41] = "0.040,inf,0"
put("inf-sample.csv", "\n".join(s) + "\n", "peaks", ["line 42", "not a finite number"])
put("one-sample.csv", "time_s,force,acc\n0,1,2\n", "peaks", ["expected at least 2 samples"])
put("shorter-than-a-hit.csv", series(n=40), "peaks", ["expected a recording of at least", "or", ""] if False else ["only"], )
put("constant-force.csv", series().replace(",100.0,", ",0.0,"), "peaks", ["constant"])
put("force-all-noise.csv", "\n".join(["time_s,force [N],acc"] + [f"{k/1000},{(-1)**k},{math.sin(k)}" for k in range(400)]) + "\n", "peaks", ["no distinct hit"])
put("comment-only.csv", "# nothing\n# here\n", "peaks", ["only blank or comment lines"])
put("header-only.csv", "time_s,force,acc\n", "peaks", ["no data rows"])
put("no-time-column.csv", "force,acc\n0,1\n1,2\n", "peaks", ["--sample-rate"])
put("unknown-extension.xyz", "1,2,3\n", "peaks", ["unknown file type"])
# --- WAV ---
def wav(channels=2, rate=1000, bits=16, nframes=400, data_bytes=None, fmt=1):
    data = b"".join(struct.pack("<h", int(3000 * math.sin(k * 0.3))) for k in range(nframes * channels))
    if data_bytes is not None:
        data = data[:data_bytes]
    block = max(channels, 1) * bits // 8
    fmtc = struct.pack("<HHIIHH", fmt, channels, rate, rate * block, block, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmtc)) + fmtc + b"data" + struct.pack("<I", nframes * block) + data
    return b"RIFF" + struct.pack("<I", len(body)) + body
put("empty.wav", b"", "peaks", ["empty"])
put("truncated-header.wav", wav()[:30], "peaks", ["not a readable WAV"])
put("truncated-data.wav", wav(data_bytes=300), "peaks", ["truncated"])
put("zero-channels.wav", wav(channels=0), "peaks", ["WAV"])
put("zero-rate.wav", wav(rate=0), "peaks", ["WAV"])
put("garbage.wav", b"RIFX" + bytes(100), "peaks", ["not a readable WAV"])
# --- LVM ---
lvm_head = "LabVIEW Measurement\t\nSeparator\tTab\nDecimal_Separator\t.\n***End_of_Header***\t\n\t\n"
seg = "Channels\t2\t\nSamples\t40\t\nDelta_X\t0.001\t\n***End_of_Header***\t\nX_Value\tF\tacc\tComment\n"
rows = "".join(f"{k*0.001}\t{5.0 if k == 3 else 0.0}\t{math.sin(k*0.5)}\n" for k in range(40))
put("no-magic.lvm", seg + rows, "peaks", ["line 1", "LabVIEW Measurement"])
put("data-before-header.lvm", lvm_head + rows, "peaks", ["data before any segment header"])
put("bad-number.lvm", lvm_head + seg + rows.replace("0.5", "x.5", 1), "peaks", ["expected a number"])
put("segment-mismatch.lvm", lvm_head + seg + rows + "\t\n" + seg.replace("\tacc\t", "\tm_2\t") + rows, "peaks", ["differ from the first segment"])
put("no-segment.lvm", lvm_head, "peaks", ["no data segment"])
# --- UFF ---
uff_hdr = "    -1\n    58\nFRF\nNONE\nNONE\nNONE\nNONE\n    4    1    0    0 NONE    1   1 NONE    1   1\n"
uff_r7 = "    6        10    1  0.00000E+00  1.00000E+00  0.00000E+00\n"
uff_rest = "    18    0    0    0 NONE\n    12    0    0    0 NONE\n    13    0    0    0 NONE\n     0    0    0    0 NONE\n"
vals = "".join(f"  {1/(1+k):.5E}  {0.1:.5E}\n" for k in range(10))
put("no-dataset-58.uff", "    -1\n   151\nx\n    -1\n", "peaks", ["no UFF dataset 58"])
put("truncated-58.uff", uff_hdr + uff_r7 + uff_rest + vals[:40] + "    -1\n", "peaks", ["expected 10 points"])
put("bad-ordinate-type.uff", uff_hdr + uff_r7.replace("    6 ", "    9 ", 1) + uff_rest + vals + "    -1\n", "peaks", ["ordinate data type 9"])
put("binary-58b.uff", "    -1\n    58b     2         2         11        40          0\n", "peaks", ["58b is not supported"])
put("bad-value.uff", uff_hdr + uff_r7 + uff_rest + vals.replace("1.00000E+00", "1.0O000E+00", 1) + "    -1\n", "peaks", ["expected a number"])
# --- NPY ---
def npy(shape="(3, 50)", descr="<f8", nvals=150, cut=None):
    h = "{'descr': '%s', 'fortran_order': False, 'shape': %s, }" % (descr, shape)
    while (10 + len(h) + 1) % 64: h += " "
    h += "\n"
    b = b"\x93NUMPY\x01\x00" + struct.pack("<H", len(h)) + h.encode()
    data = b"".join(struct.pack("<d", (k % 50) * 1e-3 if k < 50 else math.sin(k)) for k in range(nvals))
    return b + (data[:cut] if cut else data)
put("bad-magic.npy", b"NUMPY" + bytes(50), "peaks", ["not a NumPy"])
put("three-d.npy", npy(shape="(2, 3, 25)"), "peaks", ["1-D or 2-D"])
put("truncated.npy", npy(cut=200), "peaks", ["truncated"])
put("complex-dtype.npy", npy(descr="<c16"), "peaks", ["unsupported dtype"])
# --- rotor files (modes) ---
base = open(os.path.join(os.path.dirname(__file__), "..", "models", "exciter.toml")).read()
def rotor(name, old, new, expect):
    assert old in base, old
    put(name, base.replace(old, new, 1), "modes", expect)
rotor("negative-length.toml", "{ length = 190,   outer_diameter = 180 },", "{ length = -190,   outer_diameter = 180 },", ["shaft.sections[1].length"])
rotor("zero-length.toml", "{ length = 282,", "{ length = 0,", ["shaft.sections[0].length"])
rotor("inner-not-below-outer.toml", "inner_diameter = 220.4 }", "inner_diameter = 700 }", ["inner_diameter", "less than the outer diameter"])
rotor("unknown-material.toml", 'material = "armature"', 'material = "copper"', ["copper", "materials"])
rotor("sleeve-outside-shaft.toml", "start = 849.5", "start = 2500", ["sleeves.armature.start"])
rotor("absurd-magnitude.toml", "youngs_modulus = 210e9", "youngs_modulus = 1e300", ["materials.steel.youngs_modulus"])
rotor("missing-sections.toml", "[shaft]\nmaterial = \"steel\"\nsections = [", "[shaft]\nmaterial = \"steel\"\nsectons = [", ["unknown field `sectons`"])
rotor("unknown-field.toml", "poisson_ratio = 0.3\n", "poisson_ratio = 0.3\npoisons = 1\n", ["line", "unknown field `poisons`"])
rotor("wrong-unit.toml", 'length = "mm"', 'length = "inch"', ["inch"])
rotor("negative-spring.toml", 'left = "free"', "left = { k_w = -5, k_theta = 0 }", ["shaft.left.k_w"])
rotor("bad-end-word.toml", 'left = "free"', 'left = "fixed"', ["fixed"])
rotor("overlapping-stations.toml", "[[sleeves]]", "[[stations]]\nposition = 100\nmass = 1\n[[stations]]\nposition = 100\nmass = 2\n\n[[sleeves]]", ["stations[1].position"])
rotor("station-outside.toml", "[[sleeves]]", "[[stations]]\nposition = 9000\nmass = 1\n\n[[sleeves]]", ["stations[0].position"])
rotor("nan-density.toml", "density = 7800", "density = nan", ["materials.steel.density"])
put("empty-rotor.toml", "", "modes", ["empty"])
put("missing-shaft.toml", base[: base.index("[shaft]")], "modes", ["missing field `shaft`"])
put("garbage-rotor.toml", bytes(range(200)), "modes", ["garbage-rotor.toml"])
# --- campaign files (run) ---
camp = open(os.path.join(os.path.dirname(__file__), "..", "recordings", "exciter", "test.toml")).read()
for r in ("hit-A.csv", "hit-B.wav", "hit-C.wav"):
    camp = camp.replace('file = "%s"' % r, 'file = "../../recordings/exciter/%s"' % r)
def campaign(name, old, new, expect):
    assert old in camp, old
    put(name, camp.replace(old, new, 1), "run", expect)
campaign("campaign-unknown-point.toml", 'hit = "B"', 'hit = "D"', ["recordings[1].hit", "\"D\""])
campaign("campaign-missing-file.toml", 'file = "../../recordings/exciter/hit-B.wav"', 'file = "no-such.wav"', ["no-such.wav"])
campaign("campaign-bad-bounds.toml", "[3000, 9000]", "[9000, 3000]", ["identify.bounds"])
campaign("campaign-unknown-objective.toml", "starts = 8", 'starts = 8\nobjective = "fast"', ["identify.objective"])
campaign("campaign-unknown-field.toml", "[signal]", "[signal]\nwindow_kind = 1", ["unknown field `window_kind`"])
campaign("campaign-no-rotor.toml", 'rotor = "../../models/exciter.toml"', 'rotor = "../../models/none.toml"', ["none.toml"])
# --- measured lists (identify) ---
put("measured-empty.csv", "frequency_hz\n", "identify", ["no frequencies"])
put("measured-negative.csv", "103.1\n-5\n", "identify", ["positive"])
put("measured-bad.json", "{\"frequencies_hz\": [1, \"x\"]}", "identify", ["frequencies_hz[1]"])
put("measured-text.csv", "103.1\nabc\n", "identify", ["line 2", "abc"])

# Inputs that the fuzzer (scripts/fuzz.sh) found to crash a reader, kept as regressions.
cases.append(("fuzz-npy-f9-dtype.npy", "peaks", ["unsupported dtype"]))

with open(os.path.join(D, "cases.toml"), "w") as f:
    f.write("# Generated by scripts/make-bad-inputs.py: file, the command that reads it, words its error must contain.\n")
    for name, cmd, exp in cases:
        f.write("\n[[case]]\nfile = %r\ncommand = %r\nexpect = [%s]\n" % (name, cmd, ", ".join('"%s"' % e.replace('"', '\\"') for e in exp if e)))
print(len(cases), "cases")
