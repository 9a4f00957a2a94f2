"""The ROSS exciter model and its bending frequencies, as scripts/bench-identify-ross.py uses
them, importable (the script's name has dashes)."""
import runpy, os
_ns = runpy.run_path(os.path.join(os.path.dirname(__file__), "bench-identify-ross.py"), run_name="bench_identify_ross")
model, bending = _ns["model"], _ns["bending"]
