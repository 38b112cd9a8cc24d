"""NpsAuvInverse driving NpsAuv: the chained verification with held inputs and with the input
derivatives passed on (first-order hold), and the same systems under libcosim."""

import json
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import CASES, libcosim_time_series, run_cli

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]


def chained(slave_factory, case, derivatives, h=0.1):
    inv = slave_factory(case, f"inv-{case}")
    inv.start()
    fwd = slave_factory("forward", f"fwd-{case}")
    x0 = dict(zip(STATES, inv.get(STATES)))
    fwd.start(x0)
    stop = 100.0 if case.startswith("paper-4") else 60.0
    avr = [inv.vr[a] for a in ACTUATORS]
    fvr = [fwd.vr[a] for a in ACTUATORS]
    worst = {s: 0.0 for s in STATES}
    t = 0.0
    for _ in range(int(round(stop / h))):
        u = inv.fmu.getReal(avr)
        fwd.fmu.setReal(fvr, u)
        if derivatives:
            du = inv.fmu.getRealOutputDerivatives(avr, [1] * 6)
            fwd.fmu.setRealInputDerivatives(fvr, [1] * 6, du)
        inv.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fwd.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        for s, a, b in zip(STATES, inv.get(STATES), fwd.get(STATES)):
            worst[s] = max(worst[s], abs(a - b))
    return worst


# A bound on each loop output's deviation with the first-order hold (SI units: m/s, rad, rad/s):
# for u and the angles the loop's a priori error bound (actuator limit / gain) with room for the
# coupling; for the rates five times the 0.01 rad/s step of the section 4 cases, which no hold
# follows within an interval (the derivative of the clipped transient is extrapolated: 0.028
# rad/s measured in 4.1).
RAMP_BOUND = {"u": 0.01, "q": 0.05, "r": 0.05,
              "theta": math.radians(1.0), "psi": math.radians(1.0)}


@pytest.mark.parametrize("case", CASES)
def test_chained_inverse_drives_forward(slave_factory, case, tmp_path):
    held = chained(slave_factory, case, False)
    ramp = chained(slave_factory, case, True)
    deg = 180 / math.pi
    print(f"\n{case}: largest |forward - inverse|, held / first-order hold: "
          + ", ".join(f"{s} {held[s] * (deg if s in ('phi', 'theta', 'psi') else 1):.2e} / "
                      f"{ramp[s] * (deg if s in ('phi', 'theta', 'psi') else 1):.2e}"
                      for s in ["u", "theta", "psi", "y", "z"]))
    # With held inputs the forward FMU is the CLI's replay with the inputs held over the 0.1 s
    # interval: each loop output's largest deviation from the inverse solution is the summary's
    # replay_interval max_vs_inverse (computed by other code: the crate's replay, not an FMU).
    summary = tmp_path / "summary.json"
    run_cli("inverse", case, "--out", str(tmp_path / "run.csv"), "--summary", str(summary), "-q")
    s = json.loads(summary.read_text())
    for key, loop in s["loops"].items():
        out = loop["output"]
        want = s["replay_interval"][key]["max_vs_inverse"]
        assert abs(held[out] - want) <= 1e-6 * want + 1e-12, (case, out, held[out], want)
        # The first-order hold keeps every loop output within its a priori bound.
        assert ramp[out] < RAMP_BOUND[out], (case, out, ramp[out])
    # Passing the derivatives on removes most of the manoeuvre's coupling error where the
    # requirement moves smoothly (the section 5 angle loops; 5.1b saturates, so only 5x).
    better = {"paper-5.1a": ("theta", 10), "paper-5.1b": ("theta", 4), "paper-5.2a": ("psi", 10),
              "paper-5.2b": ("psi", 10)}
    if case in better:
        out, factor = better[case]
        assert held[out] >= factor * ramp[out], (held[out], ramp[out])
    if case == "paper-5.2a":
        # Held inputs put the heading about 0.12 deg off (the README's coupling table).
        assert 0.05 < held["psi"] * deg < 0.3


def assert_same_run(series, ref, names, rows):
    """Each variable observed under libcosim equals fmpy's result at every 0.1 s row."""
    for n in names:
        s = series[n]
        assert len(s) >= rows, (n, len(s))
        scale = max(np.max(np.abs(ref[n])), 1e-12)
        for t, v in s.items():
            k = round(t * 10)
            assert abs(t - k / 10) < 1e-9 and k < len(ref), (n, t)
            assert abs(v - ref[n][k]) <= 1e-9 * scale + 1e-12, (n, t, v, ref[n][k])


def test_libcosim_runs_the_inverse_alone_like_fmpy(fmus):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(0.1e9))
    inv = ex.add_local_slave(CosimLocalSlave(fmu_path=fmus["paper-5.1b"], instance_name="alone"))
    vrs = {v.name.decode(): v.reference for v in ex.slave_variables(inv)}
    series = libcosim_time_series(ex, {n: (inv, vrs[n]) for n in ACTUATORS + STATES})
    assert ex.simulate_until(target_time=int(30e9))
    ref = simulate_fmu(fmus["paper-5.1b"], stop_time=30, output_interval=0.1)
    # The whole run, every 0.1 s, not only its end.
    assert_same_run(series(), ref, ACTUATORS + STATES, 300)


def test_libcosim_runs_the_inverse_alone_and_driving_the_forward_model(fmus):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)

    ex = CosimExecution.from_step_size(step_size=int(0.1e9))
    inv = ex.add_local_slave(CosimLocalSlave(fmu_path=fmus["paper-5.2a"], instance_name="inverse"))
    fwd = ex.add_local_slave(CosimLocalSlave(fmu_path=fmus["forward"], instance_name="forward"))
    vars_inv = {v.name.decode(): v.reference for v in ex.slave_variables(inv)}
    vars_fwd = {v.name.decode(): v.reference for v in ex.slave_variables(fwd)}
    # The forward model starts where the inverse starts (its trim at 3 m/s).
    ref = simulate_fmu(fmus["paper-5.2a"], stop_time=60, output_interval=0.1)
    for s in STATES:
        ex.real_initial_value(fwd, vars_fwd[s], float(ref[s][0]))
    for a in ACTUATORS:
        ex.connect_real_variables(inv, vars_inv[a], fwd, vars_fwd[a])
    observed = {n: (inv, vars_inv[n]) for n in ACTUATORS + STATES}
    observed.update({"forward." + n: (fwd, vars_fwd[n]) for n in ["psi", "y"]})
    series = libcosim_time_series(ex, observed)
    assert ex.simulate_until(target_time=int(60e9))
    got = series()
    assert_same_run(got, ref, ACTUATORS + STATES, 600)
    # The forward model, fed the held actuators, stays on the inverse run's track all along.
    for n, tol in (("psi", math.radians(0.3)), ("y", 0.5)):
        worst = max(abs(v - ref[n][round(t * 10)]) for t, v in got["forward." + n].items())
        assert worst < tol, (n, worst)
