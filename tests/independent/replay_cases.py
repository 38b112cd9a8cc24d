#!/usr/bin/env python3
"""Every built-in case's inverse solution, replayed through the independent models.

    python3 tests/independent/replay_cases.py [--invsim PATH] [CASE ...]

For each built-in case (`invsim inverse --list`; a sweep: each of its values) this runs `invsim
inverse` twice, once with rows at every internal step and once at the case's output interval, and
feeds the actuator histories it wrote (NPS AUV II's applied inputs, REMUS 100's commands) to the
NumPy models beside this file (npsauv_reference.py, remus100/remus100_reference.py: written from
the specifications alone, not from the crate's code), from the run's first row, with fixed-step
RK4 at the case's step. The inputs are held over each internal step (the step replay) and over
each output interval (the interval replay), as the crate's two replays hold them. A case passes
when:

1. the step replay tracks the requirement, computed here from the profile formulas of
   docs/method.md, outside actuator-limit periods and the 5 s after them, within the a-priori
   bound of a proportional loop, the actuator's range over the loop gain (the steady error
   |actuator| / K), plus what holding the inputs over a step adds (0.05 deg, 0.05 deg/s, 4e-4 m/s);
2. both replays deviate from the inverse run by what invsim's summary says its own replays do
   (`replay_step`, `replay_interval`), to 1e-9 of the output's scale;
3. the figures the README and the guide quote, recomputed here from the independent replay and
   the input histories (rise, largest |y|, time at each limit, the range of each actuator in deg
   or rpm), equal invsim's summary to the precision they are printed with.

One line per case with its verdict; the exit code is 1 if any case fails. NumPy only.

The check of the check: `--invsim-set Zw=-0.36` gives every invsim run a coefficient the
independent models do not have, and `--requirement-delay 0.5` makes every requirement 0.5 s late;
either fails the cases it touches, naming the output (tests/python/test_replay_cases.py).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE / "remus100"))
import npsauv_reference as nps  # noqa: E402
import remus100_reference as remus  # noqa: E402

DEG = math.pi / 180.0
RPM = math.pi / 30.0
NPS_STATES = nps.NAMES
NPS_INPUTS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
REMUS_STATES = remus.NAMES
REMUS_INPUTS = ["delta_r", "delta_s", "n"]
# What holding the inputs over an internal step adds to a loop's error (docs/method.md).
HOLD = {"u": 4e-4, "q": 0.05 * DEG, "r": 0.05 * DEG, "theta": 0.05 * DEG, "psi": 0.05 * DEG,
        "phi": 0.05 * DEG}
# The position figures the README and the guide quote, by case.
QUOTED = {"paper-5.1a": ("rise",), "paper-5.1-sweep": ("rise",), "paper-5.2a": ("max |y|",),
          "remus100-popup": ("rise",)}
# A loop's output scale floor, for comparing deviations (an output held at 0 has no range).
FLOOR = {"u": 0.1, "q": 0.01 * DEG, "r": 0.01 * DEG}


def number(v):
    """A case-file value: SI, or a string ending in deg, rpm, deg/s."""
    if isinstance(v, (int, float)):
        return float(v)
    s = v.strip()
    for suffix, f in (("deg/s", DEG), ("deg", DEG), ("rpm", RPM)):
        if s.endswith(suffix):
            return float(s[: -len(suffix)]) * f
    return float(s)


def term_value(term, t):
    """One reference term at time t, from the formulas of docs/method.md."""
    k = term["kind"]
    if k == "constant":
        return number(term["value"])
    start = number(term.get("start", 0.0))
    if k == "ramp":
        return number(term["rate"]) * (t - start) if t > start else 0.0
    if k == "step":
        return number(term["size"]) if t >= start else 0.0
    if k == "bell":
        tm, peak = number(term["duration"]), number(term["peak"])
        s = (t - start) / tm
        h = peak * tm / 1.875
        return h / tm * (30 * s**4 - 60 * s**3 + 30 * s**2) if 0.0 <= s <= 1.0 else 0.0
    if k == "smooth_step":
        s = min(max((t - start) / number(term["duration"]), 0.0), 1.0)
        return number(term["size"]) * (6 * s**5 - 15 * s**4 + 10 * s**3)
    if k == "table":
        return float(np.interp(t, [number(x) for x in term["times"]],
                               [number(x) for x in term["values"]]))
    raise ValueError(f"reference term kind {k!r} unknown to this script")


# The check of the check (--requirement-delay): every requirement this many seconds late.
DELAY = 0.0


def required(loop, t):
    return sum(term_value(term, t - DELAY) for term in loop["reference"])


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


class Vehicle:
    """The independent model of a case's vehicle, its state and input names and limits."""

    def __init__(self, case):
        self.remus = case.get("vehicle") == "remus100"
        params = {k: v for k, v in case.get("parameters", {}).items()}
        if self.remus:
            settings = {}
            if "current_speed" in params:
                settings["V_c"] = number(params.pop("current_speed"))
            if "current_direction" in params:
                settings["beta_c"] = number(params.pop("current_direction"))
            for k in list(params):
                if k in remus.DEFAULTS:
                    settings[k] = number(params.pop(k))
            self.model = remus.Remus100(**settings)
            self.states, self.inputs = REMUS_STATES, REMUS_INPUTS
            fin = self.model.p.get("delta_max", 15 * DEG)
            # The applied positions' limits (the actuator states'), and the commands' range,
            # twice the limits.
            self.limit = {"delta_r": fin, "delta_s": fin, "n": self.model.n_max}
            self.applied = {a: a + "_actual" for a in self.inputs}
            self.command_range = {a: 2 * v for a, v in self.limit.items()}
        else:
            options = {k: params.pop(k) for k in ("propulsion", "mass_matrix") if k in params}
            coefficients = {k: number(params.pop(k)) for k in list(params) if k in nps.C}
            self.model = nps.Model(coefficients, options.get("propulsion", "bilinear"),
                                   options.get("mass_matrix", "exact"))
            self.states, self.inputs = NPS_STATES, NPS_INPUTS
            self.limit = {"delta_r": nps.DELTA_MAX, "delta_s": nps.DELTA_MAX,
                          "delta_bp": nps.DELTA_MAX, "delta_bs": nps.DELTA_MAX, "n": nps.N_MAX}
            self.applied = {a: a for a in self.inputs}
            self.command_range = dict(self.limit)
        if params:
            raise ValueError(f"settings {sorted(params)} are not in the independent model")

    def replay(self, x0, times, inputs, h):
        """RK4 at step h from x0, the input row k held from times[k] to times[k+1]; the states
        at each row time."""
        x = np.array(x0, dtype=float)
        out = [x.copy()]
        for k in range(len(times) - 1):
            u = tuple(inputs[k])
            n = max(1, round((times[k + 1] - times[k]) / h))
            hk = (times[k + 1] - times[k]) / n
            for _ in range(n):
                k1 = self.model.derivative(x, u)
                k2 = self.model.derivative(x + hk / 2 * k1, u)
                k3 = self.model.derivative(x + hk / 2 * k2, u)
                k4 = self.model.derivative(x + hk * k3, u)
                x = x + hk / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            out.append(x.copy())
        return np.array(out)


# --invsim-set: settings given to every invsim run and not to the independent models.
INVSIM_SETS = []


def invsim_inverse(binary, case_arg, sets, folder, tag, interval=None):
    out, summary = folder / f"{tag}.csv", folder / f"{tag}.json"
    cmd = [binary, "inverse", case_arg, "--out", str(out), "--summary", str(summary), "-q"]
    for s in sets + INVSIM_SETS:
        cmd += ["--set", s]
    if interval is not None:
        cmd += ["--interval", repr(interval)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {r.stderr.strip()}")
    return read_csv(out), json.loads(summary.read_text())


def check(binary, case, case_arg, sets, folder):
    """The problems found with one case's run (an empty list: it passes), and a short note."""
    problems = []
    step = number(case.get("step", 0.01))
    for s in sets:
        name, v = s.split("=", 1)
        if name == "step":
            step = number(v)
    vehicle = Vehicle(case)
    fine, _ = invsim_inverse(binary, case_arg, sets, folder, "fine", interval=step)
    coarse, summary = invsim_inverse(binary, case_arg, sets, folder, "coarse")
    x0 = [fine[s][0] for s in vehicle.states]
    step_rep = vehicle.replay(x0, fine["time"], np.column_stack([fine[a] for a in vehicle.inputs]),
                              step)
    interval_rep = vehicle.replay(x0, coarse["time"],
                                  np.column_stack([coarse[a] for a in vehicle.inputs]), step)
    idx = {s: i for i, s in enumerate(vehicle.states)}
    # The step replay at the output rows (the fine rows at the coarse times).
    rows = np.searchsorted(fine["time"], coarse["time"] - 1e-9)
    step_at_rows = step_rep[rows]

    # Actuator-limit periods (the applied positions at their limits), from the fine rows.
    at_limit = np.zeros(len(fine["time"]), dtype=bool)
    limit_seconds = {}
    for a in vehicle.inputs:
        if a not in vehicle.limit:
            continue
        lim = vehicle.limit[a]
        applied = fine[vehicle.applied[a]]
        at = np.abs(applied) >= lim * (1 - 1e-12)
        at_limit |= at
        limit_seconds[vehicle.applied[a]] = float(np.count_nonzero(at[:-1]) * step)
    limit_times = fine["time"][at_limit]

    def excluded(t):
        return bool(np.any((limit_times <= t + 1e-9) & (t < limit_times + 5.0 + step)))

    overrides = {}
    for s in sets:
        name, v = s.split("=", 1)
        overrides[name] = v
    worst = []
    for k, loop in enumerate(case["loops"], start=1):
        loop = json.loads(json.dumps(loop))
        for field in ("value", "start", "rate", "size", "peak", "duration"):
            key = f"loop{k}_{field}"
            if key in overrides:
                # --set changes the first term that has the field (a value: the constant).
                for term in loop["reference"]:
                    if field in term:
                        term[field] = overrides[key]
                        break
        y, a = loop["output"], loop["actuator"]
        gain = number(overrides.get(f"loop{k}_gain", loop["gain"]))
        bound = vehicle.command_range.get(a, 0.0) / gain + HOLD.get(y, 0.05 * DEG)
        # (1) the step replay against the requirement.
        dev = 0.0
        for j, t in enumerate(coarse["time"]):
            if excluded(t):
                continue
            dev = max(dev, abs(step_at_rows[j][idx[y]] - required(loop, t)))
        worst.append(f"{y} {dev:.2e}/{bound:.2e}")
        if not dev <= bound:
            problems.append(f"{y} off its requirement by {dev:.3e} on replay (a-priori bound {bound:.3e})")
        # (2) both replays against the inverse run, as invsim's summary reports its own.
        scale = max(np.ptp(coarse[y]), FLOOR.get(y, 1.0 * DEG))
        for rep, key in ((step_at_rows, "replay_step"), (interval_rep, "replay_interval")):
            ours = float(np.max(np.abs(rep[:, idx[y]] - coarse[y])))
            theirs = summary[key][f"loop{k}"]["max_vs_inverse"]
            if abs(ours - theirs) > 1e-9 * scale:
                problems.append(f"{key} of {y}: {ours:.6e} here, {theirs:.6e} by invsim")

    # (3) the quoted figures, from the independent replay and the input histories.
    z, yy = step_at_rows[:, idx["z"]], step_at_rows[:, idx["y"]]
    figures = summary["figures"]
    for what, ours, theirs in (
            ("rise", z[0] - z.min(), figures["rise_m"]),
            ("max |y|", np.max(np.abs(yy)), figures["max_abs_y_m"])):
        # (To the 0.1 m they are quoted with, where the guide quotes them.)
        if what in QUOTED.get(case["name"], ()) and abs(ours - theirs) > 0.05:
            problems.append(f"{what}: {ours:.3f} m from the replay, {theirs:.3f} m by invsim")
    for a, seconds in limit_seconds.items():
        if a not in summary["actuators"]:
            continue  # (an actuator no loop drives: held at its command)
        theirs = summary["actuators"][a]["seconds_at_limit"]
        if abs(seconds - theirs) > 0.005 + 1e-9:
            problems.append(f"{a} at its limit {seconds:.2f} s here, {theirs:.2f} s by invsim")
    # Each actuator's range over every internal step (in deg or rpm, to the 0.01 printed): the
    # inverse solution's from its rows; REMUS 100's applied positions from the replay.
    for a in vehicle.inputs:
        for name in {a, vehicle.applied[a]}:
            if name not in summary["actuators"]:
                continue
            f = 1 / RPM if a == "n" else 1 / DEG
            series = step_rep[:, idx[name]] if name in idx else fine[name]
            for what in ("min", "max"):
                ours = float(getattr(np, what)(series))
                theirs = summary["actuators"][name][what]
                if abs(ours - theirs) * f > 0.005:
                    problems.append(f"{name} {what}: {ours * f:.3f} here, {theirs * f:.3f} by invsim")
    note = ", ".join(worst)
    return problems, note


def builtin_cases(binary):
    r = subprocess.run([binary, "inverse", "--list"], capture_output=True, text=True, check=True)
    return [line.split()[0] for line in r.stdout.splitlines() if line and not line[0].isspace()]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--invsim", default=os.environ.get("INVSIM_BIN", str(ROOT / "target" / "debug" / "invsim")),
                    help="the invsim binary (default: $INVSIM_BIN, else target/debug/invsim)")
    ap.add_argument("cases", nargs="*", help="built-in cases (default: all)")
    ap.add_argument("--invsim-set", action="append", default=[], metavar="NAME=VALUE",
                    help="a --set for every invsim run only, not for the independent models (to "
                         "show that an inverse solution of another model fails the replay)")
    ap.add_argument("--requirement-delay", type=float, default=0.0, metavar="S",
                    help="every requirement S seconds late (to show that the check fails)")
    args = ap.parse_args()
    global DELAY
    DELAY = args.requirement_delay
    INVSIM_SETS.extend(args.invsim_set)
    names = args.cases or builtin_cases(args.invsim)
    failed = 0
    with tempfile.TemporaryDirectory(prefix="invsim-replay-") as tmp:
        folder = Path(tmp)
        for name in names:
            path = ROOT / "examples" / "cases" / f"{name}.json"
            case = json.loads(path.read_text())
            runs = [(name, [])]
            sweep = case.pop("sweep", None)
            if sweep is not None:
                # Each swept value as its own run of the base case.
                base = folder / f"{name}-base.json"
                base.write_text(json.dumps(case))
                runs = [(str(base), [f"{sweep['set']}={v}"]) for v in sweep["values"]]
            verdicts = []
            try:
                for arg, sets in runs:
                    problems, note = check(args.invsim, case, arg, sets, folder)
                    if problems:
                        verdicts.append(("FAIL", f"{' '.join(sets)} {'; '.join(problems)}".strip()))
                    else:
                        verdicts.append(("ok", f"{' '.join(sets)} {note}".strip()))
            except (RuntimeError, ValueError) as e:
                verdicts.append(("FAIL", str(e)))
            bad = [v for v in verdicts if v[0] == "FAIL"]
            failed += bool(bad)
            shown = bad or verdicts
            print(f"{name}: {'FAIL' if bad else 'ok'} ({' | '.join(v[1] for v in shown)})", flush=True)
    print(f"{len(names) - failed} of {len(names)} cases pass")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
