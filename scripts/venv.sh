# Sourced by the comparison scripts: the virtual environment under target/ with numpy, scipy,
# pandas and ROSS (ROSS 3.x needs Python >= 3.13: use one if there is one; otherwise pip picks
# the newest ROSS that installs), and one thread per BLAS/OpenMP pool.
VENV=target/bench-venv
# A pyenv shim answers `command -v` for versions it cannot run: take the first that runs.
PY=python3
for c in python3.13 python3.12; do
  if "$c" -c pass >/dev/null 2>&1; then PY=$c; break; fi
done
if [ ! -x "$VENV/bin/python" ]; then "$PY" -m venv "$VENV"; fi
"$VENV/bin/python" -c "import ross" >/dev/null 2>&1 || "$VENV/bin/pip" install --quiet ross-rotordynamics "plotly<6" numpy scipy pandas
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
