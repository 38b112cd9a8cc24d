"""Remus100.fmu, the REMUS 100's forward FMU, in fmpy: valid, equal to `invsim forward
--vehicle remus100` on an input signal, Model Exchange under CVode close to Co-Simulation, and the
inverse solution of each built-in REMUS 100 case, fed to the FMU, flies its manoeuvre within 1 % of
each looped output's scale (as tests/python/test_remus100_replay.py does through the NumPy model)."""
import json
import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from conftest import ROOT, cli_inverse, read_csv, run_cli

STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi",
          "delta_r_actual", "delta_s_actual", "n_actual"]
RPM = math.pi / 30.0


@pytest.fixture(scope="module")
def remus(fmus):
    return fmus["remus"]


def held(rows, names):
    """A zero-order-hold signal for fmpy: each step written as a repeated time."""
    sig = []
    for i, r in enumerate(rows):
        if i > 0:
            sig.append((r[0],) + tuple(rows[i - 1][1:]))
        sig.append(tuple(r))
    return np.array(sig, dtype=[("time", float)] + [(n, float) for n in names])


def test_the_fmu_is_valid_and_declares_the_vehicle(remus):
    assert validate_fmu(remus) == []
    md = read_model_description(remus)
    names = [v.name for v in md.modelVariables]
    for n in STATES + ["delta_r", "delta_s", "n", "L", "diam", "current_speed", "T_delta"]:
        assert n in names, n
    assert md.modelExchange is not None and md.coSimulation is not None
    assert len(md.modelExchange and md.derivatives) == 15


def test_co_simulation_equals_the_cli(remus, tmp_path):
    rows = [(0.0, 0.0, 0.0, 1200 * RPM), (5.0, 0.15, 0.0, 1200 * RPM),
            (15.0, -0.1, 0.08, 1400 * RPM), (30.0, 0.0, 0.0, 1400 * RPM)]
    csv = tmp_path / "in.csv"
    csv.write_text("time,delta_r,delta_s,n\n" + "\n".join(",".join(map(repr, r)) for r in rows) + "\n")
    out = tmp_path / "out.csv"
    run_cli("forward", "--vehicle", "remus100", "--input", str(csv), "--out", str(out),
            "--set", "u=2", "--set", f"n_actual={1200 * RPM!r}", "--set", "current_speed=0.4",
            "--set", "current_direction=1.2", "--quiet")
    cli = read_csv(out)
    start = {"u": 2.0, "n_actual": 1200 * RPM, "current_speed": 0.4, "current_direction": 1.2}
    res = simulate_fmu(remus, stop_time=30, output_interval=0.1,
                       input=held(rows, ["delta_r", "delta_s", "n"]), start_values=start)
    # (To rounding: fmpy's input signal and the CLI's table reach the RK4 stages by different
    # arithmetic paths; the largest difference seen is 1 ulp.)
    for name in STATES + ["thrust", "shaft_torque"]:
        scale = max(np.max(np.abs(cli[name])), 1.0)
        np.testing.assert_allclose(res[name], cli[name], rtol=0, atol=1e-12 * scale, err_msg=name)
    # Model Exchange under CVode (fmpy's integrator, not invsim's) stays close to it.
    me = simulate_fmu(remus, fmi_type="ModelExchange", solver="CVode", stop_time=30,
                      output_interval=0.1, relative_tolerance=1e-8,
                      input=held(rows, ["delta_r", "delta_s", "n"]), start_values=start)
    for name in ["u", "psi", "z", "delta_r_actual", "n_actual"]:
        scale = max(np.ptp(cli[name]), 1e-3)
        dev = np.max(np.abs(np.interp(cli["time"], me["time"], me[name]) - cli[name]))
        assert dev < 0.01 * scale, f"{name}: {dev} of {scale}"


@pytest.mark.parametrize("name", ["remus100-turn", "remus100-turn-current", "remus100-popup"])
def test_the_inverse_solution_flies_the_manoeuvre_in_the_fmu(remus, name):
    case = json.loads((ROOT / "examples" / "cases" / f"{name}.json").read_text())
    run = cli_inverse(name)
    start = {n: float(run[n][0]) for n in STATES}
    for k, v in case.get("parameters", {}).items():
        start[k] = math.radians(float(v[:-3])) if isinstance(v, str) else float(v)
    rows = list(zip(run["time"], run["delta_r"], run["delta_s"], run["n"]))
    res = simulate_fmu(remus, stop_time=float(run["time"][-1]), output_interval=0.1,
                       input=held(rows, ["delta_r", "delta_s", "n"]), start_values=start)
    floor = {"u": 0.1, "psi": math.radians(1.0), "theta": math.radians(1.0)}
    for k, loop in enumerate(case["loops"], start=1):
        y = loop["output"]
        scale = max(np.ptp(run[y]), np.max(np.abs(run[f"loop{k}_reference"])), floor[y])
        dev = np.max(np.abs(res[y] - run[y]))
        assert dev < 0.01 * scale, f"{name} {y}: {dev:.3e} of scale {scale:.3e}"
