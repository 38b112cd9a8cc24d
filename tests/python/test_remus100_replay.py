"""REMUS 100's inverse solutions fly their manoeuvres in a model that is not invsim's.

For each built-in REMUS 100 case, the commands `invsim inverse CASE --out` writes (delta_r,
delta_s, n, one row per 0.1 s output interval) are held over each interval and fed to the
independent NumPy REMUS 100 (tests/independent/remus100/remus100_reference.py, written from the
specification alone), actuator lags and limits included, from the run's first row. Each looped
output of that replay must stay within 1 % of the output's scale of the inverse run's: the
scale is the larger of the output's range over the run and its reference's largest magnitude,
and at least 1 deg for an angle or 0.1 m/s for a speed (a loop that holds an output at 0
would otherwise have no scale at all).
"""
import importlib.util
import json
import math

import numpy as np
import pytest
from conftest import ROOT, cli_inverse

SPEC = importlib.util.spec_from_file_location(
    "remus100_reference", ROOT / "tests" / "independent" / "remus100" / "remus100_reference.py")
REF = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(REF)

CASES = ["remus100-turn", "remus100-turn-current", "remus100-popup"]
FLOOR = {"u": 0.1, "psi": math.radians(1.0), "theta": math.radians(1.0)}


def value(v):
    """A case-file number: SI, or a string with deg."""
    if isinstance(v, str) and v.endswith("deg"):
        return math.radians(float(v[:-3]))
    return float(v)


def replay(case, run):
    """The NumPy REMUS 100 on the run's commands, held over each output row."""
    settings = {}
    params = case.get("parameters", {})
    if "current_speed" in params:
        settings["V_c"] = value(params["current_speed"])
        settings["beta_c"] = value(params.get("current_direction", 0.0))
    model = REF.Remus100(**settings)
    names = REF.NAMES
    x = np.array([run[n][0] for n in names])
    t, h = run["time"], 0.01
    out = [x.copy()]
    for k in range(len(t) - 1):
        cmd = (run["delta_r"][k], run["delta_s"][k], run["n"][k])
        for _ in range(round((t[k + 1] - t[k]) / h)):
            k1 = model.derivative(x, cmd)
            k2 = model.derivative(x + h / 2 * k1, cmd)
            k3 = model.derivative(x + h / 2 * k2, cmd)
            k4 = model.derivative(x + h * k3, cmd)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(x.copy())
    return {n: np.array([o[i] for o in out]) for i, n in enumerate(names)}


@pytest.mark.parametrize("name", CASES)
def test_the_commands_fly_the_manoeuvre_in_the_independent_model(name):
    case = json.loads((ROOT / "examples" / "cases" / f"{name}.json").read_text())
    run = cli_inverse(name)
    ours = replay(case, run)
    for k, loop in enumerate(case["loops"], start=1):
        y = loop["output"]
        ref = run[f"loop{k}_reference"]
        scale = max(np.ptp(run[y]), np.max(np.abs(ref)), FLOOR[y])
        dev = np.max(np.abs(ours[y] - run[y]))
        assert dev < 0.01 * scale, f"{name} {y}: {dev:.3e} of scale {scale:.3e}"
    # The applied positions too: the lags and the limits agree (to 5 % of the limit: the
    # commands held over 0.1 s, one fin time constant, move the fins differently within it).
    for a, lim in [("delta_r_actual", math.radians(15)), ("delta_s_actual", math.radians(15))]:
        dev = np.max(np.abs(np.clip(ours[a], -lim, lim) - np.clip(run[a], -lim, lim)))
        assert dev < 0.05 * lim, f"{name} {a}: {dev}"
