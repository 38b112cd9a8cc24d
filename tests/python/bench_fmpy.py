"""fmpy's cost per communication step for NpsAuvInverse against Trivial (an FMU of this project
that does nothing but integrate one input) under the same fmpy loop.

    .venv/bin/python tests/python/bench_fmpy.py [FMU_DIR]   (FMUs from `invsim export --trivial`)
"""

import sys
import time
from pathlib import Path

from fmpy import simulate_fmu

fmu_dir = Path(sys.argv[1] if len(sys.argv) > 1 else "fmu")


def per_step(fmu, repeats=5, **kw):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        simulate_fmu(str(fmu), stop_time=60, output_interval=0.1, **kw)
        best = min(best, time.perf_counter() - t0)
    return best / 600


trivial = per_step(fmu_dir / "Trivial.fmu")
inverse = per_step(fmu_dir / "NpsAuvInverse.fmu", start_values={"case": "paper-5.1a"})
print(f"fmpy simulate_fmu, 600 communication steps of 0.1 s, best of 5:")
print(f"  Trivial.fmu        {trivial * 1e6:8.1f} us per step (fmpy's own loop)")
print(f"  NpsAuvInverse.fmu  {inverse * 1e6:8.1f} us per step (10 internal RK4 steps, 3 loops)")
print(f"  ratio              {inverse / trivial:8.2f}")
