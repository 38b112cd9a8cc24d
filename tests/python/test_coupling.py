"""NpsAuvInverse driving NpsAuv: the chained verification with held inputs and with the input
derivatives passed on (first-order hold), and the same systems under libcosim."""

import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import CASES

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


REPORT = {}


@pytest.fixture(scope="module", autouse=True)
def write_report():
    """The largest differences per case, for the README and the closing note."""
    yield
    if REPORT:
        out = Path(__file__).resolve().parents[2] / "target" / "chained-report.txt"
        out.parent.mkdir(exist_ok=True)
        lines = ["case, state: largest |forward - inverse| with held inputs / with input derivatives"]
        for case, (held, ramp) in REPORT.items():
            for s in STATES:
                lines.append(f"{case} {s}: {held[s]:.3e} / {ramp[s]:.3e}")
        out.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("case", CASES)
def test_chained_inverse_drives_forward(slave_factory, case):
    held = chained(slave_factory, case, False)
    ramp = chained(slave_factory, case, True)
    REPORT[case] = (held, ramp)
    deg = 180 / math.pi
    print(f"\n{case}: largest |forward - inverse|, held / first-order hold: "
          + ", ".join(f"{s} {held[s] * (deg if s in ('phi', 'theta', 'psi') else 1):.2e} / "
                      f"{ramp[s] * (deg if s in ('phi', 'theta', 'psi') else 1):.2e}"
                      for s in ["u", "theta", "psi", "y", "z"]))
    # The forward model follows the inverse solution.
    assert held["u"] < 0.05 and ramp["u"] < 0.05
    if case == "paper-5.1a":
        assert held["theta"] >= 10 * ramp["theta"], (held["theta"], ramp["theta"])
    if case == "paper-5.2a":
        assert held["psi"] >= 10 * ramp["psi"], (held["psi"], ramp["psi"])
        # mission: held inputs put the heading about 0.12 deg off.
        assert 0.05 < held["psi"] * 180 / math.pi < 0.3


def test_libcosim_runs_the_inverse_alone_like_fmpy(fmus):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(0.1e9))
    inv = ex.add_local_slave(CosimLocalSlave(fmu_path=fmus["paper-5.1b"], instance_name="alone"))
    vrs = {v.name.decode(): v.reference for v in ex.slave_variables(inv)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(30e9))
    ref = simulate_fmu(fmus["paper-5.1b"], stop_time=30, output_interval=0.1)
    got = obs.last_real_values(inv, [vrs[n] for n in ACTUATORS + STATES])
    np.testing.assert_allclose(got, [ref[n][-1] for n in ACTUATORS + STATES], rtol=1e-9, atol=1e-12)


def test_libcosim_runs_the_inverse_alone_and_driving_the_forward_model(fmus):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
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
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(60e9))
    got = obs.last_real_values(inv, [vars_inv[n] for n in ACTUATORS + STATES])
    want = [ref[n][-1] for n in ACTUATORS + STATES]
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12)
    f = obs.last_real_values(fwd, [vars_fwd[n] for n in ["psi", "y"]])
    assert abs(f[0] - ref["psi"][-1]) < math.radians(0.3)
    assert abs(f[1] - ref["y"][-1]) < 0.5
