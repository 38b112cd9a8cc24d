"""fmpy's cost per communication step for NpsAuvInverse against Trivial (an FMU of this project
that does nothing but integrate one input), two ways: simulate_fmu as a whole (unpacking,
loading, initialisation and recording every output, spread over its 600 steps) and a bare
FMU2Slave loop of fmi2DoStep calls, without and with reading every Real output after each step.
The bare loop is the FMU's own cost per step; the rest is the master's.

    .venv/bin/python tests/python/bench_fmpy.py [FMU_DIR]   (FMUs from `invsim export --trivial`)
"""

import shutil
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

fmu_dir = Path(sys.argv[1] if len(sys.argv) > 1 else "fmu")
STEPS, H = 600, 0.1


def simulate(fmu, repeats=5, **kw):
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        simulate_fmu(str(fmu), stop_time=STEPS * H, output_interval=H, **kw)
        best = min(best, time.perf_counter() - t0)
    return best / STEPS


def bare(fmu, strings, read, repeats=5, six=False):
    """Best of `repeats` runs of STEPS fmi2DoStep calls on one instance (reset between runs);
    `read`: each followed by fmi2GetReal of every Real output, or of six (`six`: what a master
    passing the six actuators on reads; Trivial's one output six times)."""
    md = read_model_description(str(fmu))
    unzipped = extract(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outs = [v.valueReference for v in md.modelVariables
            if v.causality == "output" and v.type == "Real"]
    if six:
        outs = (outs * 6)[:6]
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    try:
        f.instantiate()
        best = float("inf")
        for rep in range(repeats):
            if rep:
                f.reset()
            f.setupExperiment(startTime=0.0)
            for name, value in strings.items():
                f.setString([vr[name]], [value])
            f.enterInitializationMode()
            f.exitInitializationMode()
            t0 = time.perf_counter()
            for k in range(STEPS):
                f.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
                if read:
                    f.getReal(outs)
            best = min(best, time.perf_counter() - t0)
        f.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    return best / STEPS, len(outs)


case = {}  # NpsAuvInverse.fmu is exported for case 5.1a
rows = [
    ("simulate_fmu (all in)", simulate(fmu_dir / "Trivial.fmu"),
     simulate(fmu_dir / "NpsAuvInverse.fmu", start_values=case)),
    ("fmi2DoStep alone", bare(fmu_dir / "Trivial.fmu", {}, False)[0],
     bare(fmu_dir / "NpsAuvInverse.fmu", case, False)[0]),
]
t_read, n_trivial = bare(fmu_dir / "Trivial.fmu", {}, True)
i_read, n_inverse = bare(fmu_dir / "NpsAuvInverse.fmu", case, True)
rows.append(("fmi2DoStep + fmi2GetReal of the outputs", t_read, i_read))
rows.append(("fmi2DoStep + fmi2GetReal of 6 outputs", bare(fmu_dir / "Trivial.fmu", {}, True, six=True)[0],
             bare(fmu_dir / "NpsAuvInverse.fmu", case, True, six=True)[0]))
print(f"fmpy, {STEPS} communication steps of {H} s (case 5.1a: 10 internal RK4 steps per "
      f"communication step), best of 5, us per step:")
print(f"  {'':42s} {'Trivial':>9s} {'NpsAuvInverse':>14s} {'ratio':>6s}")
for name, t, i in rows:
    print(f"  {name:42s} {t * 1e6:9.1f} {i * 1e6:14.1f} {i / t:6.2f}")
print(f"  (Real outputs: Trivial {n_trivial}, NpsAuvInverse {n_inverse})")
