"""NpsAuv as a Model Exchange FMU: fmpy integrates it with its own solver (CVode) and gets the
Co-Simulation FMU's results (fixed-step RK4) to the solver's tolerance; the FMU Compliance
Checker runs it as Model Exchange; the derivatives are the model's, and a Model Exchange call on
an instance made for Co-Simulation (or a rate limit in Model Exchange) is an error that says why."""

import ctypes
import math
import re
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi1 import FMICallException
from fmpy import extract

from conftest import ROOT, kept_logger

from conftest import CHECKER, needs_checker

RPM = 2 * math.pi / 60
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]
# A turning dive at 1340 rpm from 4.99 m/s: rudder 5 deg, stern plane 3 deg (all couplings act).
START = {"u": 4.99, "n": 1340 * RPM, "delta_r": math.radians(5), "delta_s": math.radians(3)}


def test_model_exchange_under_cvode_equals_co_simulation_to_the_solver_tolerance(fmus):
    fmu = fmus["forward"]
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", start_values=START, stop_time=30.0,
                      output_interval=0.1, output=STATES)
    me = simulate_fmu(fmu, fmi_type="ModelExchange", start_values=START, stop_time=30.0,
                      output_interval=0.1, output=STATES, solver="CVode",
                      relative_tolerance=1e-9)
    assert len(me) == len(cs) == 301
    worst = 0.0
    for s in STATES:
        span = max(np.ptp(cs[s]), 1e-3)
        worst = max(worst, float(np.max(np.abs(me[s] - cs[s]))) / span)
    # RK4 at h = 0.01 s is converged to ~1e-13; CVode at rtol 1e-9 to ~1e-7 of each range.
    assert worst < 1e-6, worst
    # The manoeuvre really moves every plane: yaw and pitch change by degrees.
    assert np.ptp(cs["psi"]) > math.radians(10) and np.ptp(cs["theta"]) > math.radians(1)


def _instance(fmu, tmp_path, cls, name):
    md = read_model_description(fmu)
    d = extract(fmu, unzipdir=str(tmp_path / name))
    kind = md.modelExchange if cls is FMU2Model else md.coSimulation
    f = cls(guid=md.guid, unzipDirectory=d, modelIdentifier=kind.modelIdentifier,
            instanceName=name)
    callbacks, messages = kept_logger()
    f.instantiate(callbacks=callbacks)
    return md, f, messages


def test_the_derivatives_are_the_model_s_and_readable_as_der_variables(fmus, tmp_path):
    md, f, _ = _instance(fmus["forward"], tmp_path, FMU2Model, "me")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.setReal([vr["u"], vr["n"]], [3.0, 1000 * RPM])
    f.exitInitializationMode()
    f.newDiscreteStates()
    f.enterContinuousTimeMode()
    x = (ctypes.c_double * 12)()
    f.getContinuousStates(x, 12)
    assert x[0] == 3.0 and all(v == 0.0 for v in x[1:])
    dx = (ctypes.c_double * 12)()
    f.getDerivatives(dx, 12)
    der = np.array(f.getReal([vr[f"der({s})"] for s in STATES]))
    # fmi2GetDerivatives and the der() variables agree; below the 1000 rpm trim speed (3.7306
    # m/s) the vehicle accelerates; x' = u.
    assert list(dx) == list(der)
    assert der[0] > 0 and der[6] == 3.0
    # At the trim speed the surge acceleration vanishes (model.md: u* = D alpha1 n / |alpha2|).
    trim = (ctypes.c_double * 12)(0.30 * 0.019 * 1000 * RPM / 0.16)
    f.setContinuousStates(trim, 12)
    der = np.array(f.getReal([vr[f"der({s})"] for s in STATES]))
    assert abs(der[0]) < 1e-12, der[0]
    f.terminate()
    f.freeInstance()


def test_directional_derivatives_are_the_jacobian_of_the_derivatives(fmus, tmp_path):
    # fmi2GetDirectionalDerivative in Model Exchange: d der(x) / d(x, u) along a seed, from dual
    # numbers in the FMU; checked column by column against central differences of
    # fmi2GetDerivatives at a turning dive (every coupling active), and refused for a known that
    # is neither a state nor an input.
    md, f, messages = _instance(fmus["forward"], tmp_path, FMU2Model, "jac")
    assert md.modelExchange.providesDirectionalDerivative
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inputs = ["delta_r", "delta_s", "delta_bs", "delta_bp", "n", "B"]
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    f.newDiscreteStates()
    f.enterContinuousTimeMode()
    x0 = np.array([4.9, 0.1, 0.2, 0.02, -0.03, 0.05, 10.0, 2.0, 5.0, 0.05, 0.08, 0.7])
    u0 = np.array([math.radians(5), math.radians(3), 0.01, -0.02, 1340 * RPM, 0.0])

    def deriv(x, u):
        f.setReal([vr[n] for n in inputs], list(u))
        f.setContinuousStates((ctypes.c_double * 12)(*x), 12)
        d = (ctypes.c_double * 12)()
        f.getDerivatives(d, 12)
        return np.array(d)

    unknowns = [vr[f"der({s})"] for s in STATES]
    knowns = [vr[s] for s in STATES] + [vr[n] for n in inputs]
    worst = 0.0
    for j in range(18):
        seed = np.zeros(18)
        seed[j] = 1.0
        h = 1e-6 * max(1.0, abs(np.concatenate([x0, u0])[j]))
        dx, du = seed[:12] * h, seed[12:] * h
        fd = (deriv(x0 + dx, u0 + du) - deriv(x0 - dx, u0 - du)) / (2 * h)
        deriv(x0, u0)
        dd = np.array(f.getDirectionalDerivative(unknowns, knowns, list(seed)))
        scale = max(np.max(np.abs(fd)), 1e-6)
        worst = max(worst, np.max(np.abs(dd - fd)) / scale)
    # Differences at h = 1e-6 are good to about 1e-6 here (|u| u terms, the cross-flow
    # integral); a wrong entry would be off by its own size.
    assert worst < 2e-5, worst
    with pytest.raises(FMICallException):
        f.getDirectionalDerivative(unknowns, [vr["step"]], [1.0])
    assert any("known step is neither a continuous state nor an input" in m[2]
               for m in messages), messages
    f.terminate()
    f.freeInstance()


def test_model_exchange_refuses_a_rate_limit_and_co_simulation_refuses_me_calls(fmus, tmp_path):
    md, f, messages = _instance(fmus["forward"], tmp_path, FMU2Model, "me")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    f.setupExperiment(startTime=0.0)
    f.setReal([vr["delta_s_rate_max"]], [0.5])
    f.enterInitializationMode()
    f.exitInitializationMode()
    f.newDiscreteStates()
    f.enterContinuousTimeMode()
    with pytest.raises(FMICallException):
        f.getDerivatives((ctypes.c_double * 12)(), 12)
    assert any("delta_s_rate_max = 0.5: a rate limit needs the start of each integrator step"
               in m for _, _, m in messages), messages
    f.freeInstance()
    md, s, messages = _instance(fmus["forward"], tmp_path, FMU2Slave, "cs")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        _call(s, "fmi2SetTime", 1.0)
    assert any("fmi2SetTime: this instance was instantiated for Co-Simulation" in m
               for _, _, m in messages), messages
    s.freeInstance()


def _call(fmu, name, *args):
    """Call an FMI function fmpy's slave class does not wrap, through its library."""
    fn = getattr(fmu.dll, name)
    fn.argtypes = [ctypes.c_void_p] + [ctypes.c_double] * len(args)
    fn.restype = ctypes.c_int
    status = fn(fmu.component, *args)
    if status > 1:
        raise FMICallException(function=name, status=status)
    return status


@needs_checker
@pytest.mark.parametrize("kind", ["forward", "remus"])
def test_fmucheck_runs_npsauv_as_model_exchange(fmus, kind, tmp_path):
    out, log = tmp_path / "out.csv", tmp_path / "log.txt"
    unpack = tmp_path / "unpack"
    unpack.mkdir()
    r = subprocess.run([str(CHECKER), "-k", "me", "-l", "3", "-t", str(unpack), "-o", str(out),
                        "-e", str(log), "-h", "0.01", "-s", "20", fmus[kind]],
                       capture_output=True, text=True, cwd=tmp_path, timeout=600)
    text = log.read_text()
    assert r.returncode == 0, text[-3000:]
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", text), text[-3000:]
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", text), text[-3000:]
    last = out.read_text().strip().splitlines()[-1]
    assert abs(float(last.split(",")[0]) - 20.0) < 1e-9, last[:80]
