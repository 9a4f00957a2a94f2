#!/usr/bin/env bash
# Times rotormodal's `peaks` against the obvious numpy/scipy/pandas pipeline on the same 60 s,
# 3-channel, 51.2 kHz hammer recording (CSV ~190 MB and 16-bit WAV ~18 MB, made by
# `cargo bench --bench signal`), alternating, every side pinned to one core, and prints the
# medians, CPU times and ratios; the table also goes to target/bench-signal.md. Not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-5}
cargo build --release --quiet
[ -f target/bench-data/hammer-60s-3ch.wav ] || cargo bench --bench signal -- --test >/dev/null
VENV=target/bench-venv
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet numpy scipy pandas
fi
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
cat > target/bench-signal.py <<'PY'
import sys, time, numpy as np, pandas as pd
from scipy.io import wavfile
from scipy.signal import find_peaks
path = sys.argv[1]
t0 = time.perf_counter()
if path.endswith(".csv"):
    d = pd.read_csv(path, engine="c").to_numpy()
    fs = 1.0 / np.mean(np.diff(d[:, 0])); force, resp = d[:, 1], d[:, 2:]
else:
    fs, d = wavfile.read(path); d = d.astype(np.float64) / 32768.0; force, resp = d[:, 0], d[:, 1:]
t_read = time.perf_counter() - t0
f = np.abs(force - np.median(force)); lvl = 0.2 * f.max()
trig = []; i = 0; sep = int(0.25 * fs)
idx = np.flatnonzero(f >= lvl)
for k in idx:
    if not trig or k - trig[-1] >= sep: trig.append(k)
pre = int(0.005 * fs); starts = [max(t - pre, 0) for t in trig]
n = min(b - a for a, b in zip(starts, starts[1:] + [len(force)]))
w = np.exp(-np.arange(n) / fs / (n / fs / np.log(20)))
H = 0
for s in starts:
    F = np.fft.rfft(force[s:s+n] - np.median(force[s:s+n]))
    X = np.fft.rfft((resp[s:s+n] - resp[s:s+n].mean(axis=0)) * w[:, None], axis=0)
    H = H + np.conj(F)[:, None] * X / (np.abs(F)**2)[:, None]
mag = 20 * np.log10(np.abs(H[:, 0]) + 1e-300)
pk, _ = find_peaks(mag, prominence=10)
print(f"{t_read:.4f} {time.perf_counter() - t0:.4f} {len(pk)}")
PY
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
rows=()
for f in target/bench-data/hammer-60s-3ch.wav target/bench-data/hammer-60s-3ch.csv; do
  ours=(); theirs=(); ours_cpu=(); theirs_cpu=()
  for r in $(seq "$RUNS"); do
    /usr/bin/time -o target/bench-time.txt -f "%e %U %S" taskset -c 0 ./target/release/rotormodal peaks "$f" --format json >/dev/null 2>&1
    s=$(tail -1 target/bench-time.txt)
    ours+=("$(echo "$s" | awk '{print $1}')"); ours_cpu+=("$(echo "$s" | awk '{print $2+$3}')")
    /usr/bin/time -o target/bench-time.txt -f "%e %U %S" taskset -c 0 "$VENV/bin/python" target/bench-signal.py "$f" >/dev/null 2>&1
    s=$(tail -1 target/bench-time.txt)
    theirs+=("$(echo "$s" | awk '{print $1}')"); theirs_cpu+=("$(echo "$s" | awk '{print $2+$3}')")
  done
  mo=$(printf '%s\n' "${ours[@]}" | median); mt=$(printf '%s\n' "${theirs[@]}" | median)
  co=$(printf '%s\n' "${ours_cpu[@]}" | median); ct=$(printf '%s\n' "${theirs_cpu[@]}" | median)
  rows+=("| $(basename "$f") | $mo s ($co s CPU) | $mt s ($ct s CPU) | $(awk -v a="$mt" -v b="$mo" 'BEGIN{printf "%.1f", a/b}')× |")
done
{
  echo "| whole process, one core | rotormodal peaks | numpy/scipy/pandas | ratio |"
  echo "|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "$(nproc --all) cores, $(uname -m), $(date -u +%Y-%m-%d), median of $RUNS alternating runs"
} | tee target/bench-signal.md
