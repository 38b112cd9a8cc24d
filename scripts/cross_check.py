#!/usr/bin/env python3
"""Run every FMU of a folder in the FMI Cross-Check layout through `invsim simulate --cross-check`
and judge each result by the cross-check's validation rule; print PASS or FAIL per FMU.

The layout (as in the fmi-cross-check repository): <Model>.fmu beside <Model>_ref.opt (StartTime,
StopTime, StepSize, RelTol), <Model>_ref.csv (the reference result) and, optionally,
<Model>_in.csv (inputs). An FMU under a folder named `me` is run as Model Exchange, under `cs` as
Co-Simulation, elsewhere by invsim's default.

The rule (the one fmpy.cross_check applies): the result must start at the start time and reach the
stop time and contain every reference variable; each reference signal is resampled to 1000 points
over [start, stop], widened by a moving minimum/maximum over 21 samples and by 10 % of its range (of
its magnitude for a constant, 0.5 for zero); a result with more than 10 % of its samples of any
variable outside that band fails.

Usage: .venv/bin/python scripts/cross_check.py FOLDER [--invsim target/debug/invsim]
       [--solver rk4|dopri45] [--keep DIR]
Exit status: 0 when every FMU passed, 1 when one failed, 2 on bad usage.
"""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np


def read_csv(path):
    """A cross-check CSV: the names (quotes stripped) and a float array, one row per line."""
    lines = Path(path).read_text().splitlines()
    names = [n.strip().strip('"') for n in lines[0].split(",")]
    rows = [[float(x) for x in line.split(",")] for line in lines[1:] if line.strip()]
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return names, data


def read_opt(path):
    opt = {}
    for line in Path(path).read_text().splitlines():
        if "," in line:
            key, value = line.split(",", 1)
            opt[key.strip()] = float(value)
    return opt


def moving(values, size, pick):
    """Moving minimum or maximum over `size` samples, centred, edges repeated."""
    half = size // 2
    padded = np.concatenate((np.repeat(values[0], half), values, np.repeat(values[-1], half)))
    windows = np.lib.stride_tricks.sliding_window_view(padded, size)
    return pick(windows, axis=1)


def outliers(t, y, t_ref, y_ref, t_start, t_stop, num=1000, dx=21, dy=0.1):
    """The fraction of the samples of y(t) outside the band around y_ref(t_ref)."""
    t_band = np.linspace(t_start, t_stop, num)
    keep = np.concatenate(([True], np.diff(t_ref) > 0))
    y_band = np.interp(t_band, t_ref[keep], y_ref[keep])
    lo, hi = np.min(y_band), np.max(y_band)
    w = (0.5 if lo == 0 else abs(lo) * dy) if lo == hi else (hi - lo) * dy
    y_min = moving(y_band, dx, np.min) - w
    y_max = moving(y_band, dx, np.max) + w
    out = (y < np.interp(t, t_band, y_min)) | (y > np.interp(t, t_band, y_max))
    out &= (t >= t_ref[0]) & (t <= t_ref[-1])
    return float(np.sum(out)) / max(len(out), 1)


def validate(result, reference, t_start, t_stop):
    """None when the result passes, else the reason."""
    (names, res), (ref_names, ref) = result, reference
    if len(res) < 2:
        return "the result must have at least two samples"
    t, t_ref = res[:, 0], ref[:, 0]
    if t[0] > t_start:
        return f"the result starts at {t[0]:g} s, after the start time ({t_start:g} s)"
    if t[-1] < t_stop:
        return f"the result ends at {t[-1]:g} s, before the stop time ({t_stop:g} s)"
    for name in ref_names[1:]:
        if name not in names:
            return f'variable "{name}" is missing'
    for j, name in enumerate(ref_names[1:], 1):
        frac = outliers(t, res[:, names.index(name)], t_ref, ref[:, j], t_start, t_stop)
        if frac > 0.1:
            return f'{frac:.0%} of the samples of "{name}" outside the band (at most 10 %)'
    return None


def interface_of(fmu):
    parts = {p.lower() for p in fmu.parts[:-1]}
    if "me" in parts:
        return "model-exchange"
    if "cs" in parts:
        return "co-simulation"
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folder", type=Path)
    p.add_argument("--invsim", default="target/debug/invsim", help="the invsim executable")
    p.add_argument("--solver", choices=["rk4", "dopri45"], help="Model Exchange solver")
    p.add_argument("--keep", type=Path, help="write each result CSV into this folder")
    a = p.parse_args()
    if not a.folder.is_dir():
        print(f"cross_check: {a.folder}: not a folder", file=sys.stderr)
        return 2
    fmus = sorted(f for f in a.folder.rglob("*.fmu") if f.with_name(f.stem + "_ref.opt").exists())
    if not fmus:
        print(f"cross_check: no <Model>.fmu with a <Model>_ref.opt beside it under {a.folder}",
              file=sys.stderr)
        return 2
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        out_dir = a.keep or Path(tmp)
        out_dir.mkdir(parents=True, exist_ok=True)
        for k, fmu in enumerate(fmus):
            label = str(fmu.relative_to(a.folder))
            out = out_dir / f"{k:03d}-{fmu.stem}_out.csv"
            cmd = [a.invsim, "simulate", str(fmu), "--cross-check", "--out", str(out)]
            if interface_of(fmu):
                cmd += ["--interface", interface_of(fmu)]
            if a.solver:
                cmd += ["--solver", a.solver]
            run = subprocess.run(cmd, capture_output=True, text=True)
            opt = read_opt(fmu.with_name(fmu.stem + "_ref.opt"))
            ref_csv = fmu.with_name(fmu.stem + "_ref.csv")
            if run.returncode != 0:
                last = (run.stderr.strip().splitlines() or ["(no message)"])[-1]
                problem = f"invsim simulate failed: {last}"
            elif not ref_csv.exists():
                problem = "no reference result (<Model>_ref.csv)"
            else:
                problem = validate(read_csv(out), read_csv(ref_csv),
                                   opt.get("StartTime", 0.0), opt.get("StopTime", 1.0))
            print(f"{'PASS' if problem is None else 'FAIL'} {label}" + ("" if problem is None else f": {problem}"))
            failed += problem is not None
    print(f"{len(fmus) - failed} of {len(fmus)} passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
