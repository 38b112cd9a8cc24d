"""The FMUs through fmpy: validation, every paper case equal to `invsim inverse`, the forward
model equal to `invsim forward`, FMU state, reset, threads, illegal calls."""

import ctypes
import math
import threading
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import CASES, cli_inverse, kept_logger, read_csv, run_cli

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]


def assert_close(a, b, rel, what):
    scale = max(np.max(np.abs(b)), 1e-12)
    err = np.max(np.abs(a - b))
    assert err <= rel * scale, f"{what}: max difference {err:.3e} (scale {scale:.3e})"


def capture():
    """Callbacks whose logger records (status, category, message), alive for the process."""
    return kept_logger()


@pytest.mark.parametrize("kind", ["forward", "inverse"])
def test_fmpy_validate_reports_no_problems(fmus, kind):
    assert validate_fmu(fmus[kind]) == []


@pytest.mark.parametrize("case", CASES)
def test_every_paper_case_through_fmpy_equals_the_cli(fmus, case):
    stop = 100.0 if case.startswith("paper-4") else 60.0
    res = simulate_fmu(fmus["inverse"], stop_time=stop, output_interval=0.1,
                       start_values={"case": case})
    cli = cli_inverse(case)
    assert len(res) == len(cli["time"])
    np.testing.assert_allclose(res["time"], cli["time"], atol=1e-9)
    for name in ACTUATORS + STATES:
        assert_close(res[name], cli[name], 1e-9, f"{case} {name}")


def test_explicit_start_values_override_the_case(fmus):
    # The default case is 5.1a (u, psi, theta loops); explicit values turn it into 5.2a.
    res = simulate_fmu(fmus["inverse"], stop_time=60, output_interval=0.1, start_values={
        "loop1_value": 3.0,
        "loop2_kind": 4, "loop2_start": 0.0, "loop2_peak": math.radians(-30), "loop2_duration": 40.0,
        "loop3_kind": 1, "loop3_peak": 0.0,
    })
    cli = cli_inverse("paper-5.2a")
    for name in ["delta_r", "n", "psi", "y"]:
        assert_close(res[name], cli[name], 1e-9, name)


def test_forward_fmu_with_an_input_signal_equals_the_cli(fmus, tmp_path):
    # Zero-order-hold inputs: steps written as repeated times for fmpy, as rows for invsim.
    rows = [(0.0, 0.0, 0.0, 140.3), (10.0, 0.0872665, 0.0, 140.3),
            (30.0, 0.0, 0.0523599, 120.0), (50.0, 0.0, 0.0, 120.0)]
    csv = tmp_path / "in.csv"
    csv.write_text("time,delta_r,delta_s,n\n" + "\n".join(",".join(map(str, r)) for r in rows) + "\n")
    out = tmp_path / "out.csv"
    run_cli("forward", "--input", str(csv), "--out", str(out), "--set", "u=4.999", "--quiet")
    cli = read_csv(out)
    sig = []
    for i, r in enumerate(rows):
        if i > 0:
            sig.append((r[0],) + rows[i - 1][1:])
        sig.append(r)
    signal = np.array(sig, dtype=[("time", float), ("delta_r", float), ("delta_s", float), ("n", float)])
    res = simulate_fmu(fmus["forward"], stop_time=50, output_interval=0.1, input=signal,
                       start_values={"u": 4.999})
    for name in STATES:
        assert_close(res[name], cli[name], 1e-9, name)
    # Shaft torque and thrust depend on n: at an input step the CLI row already shows the new n
    # (the input applied from that instant), while an FMI master reads the outputs before it sets
    # the new input. Everywhere else they agree.
    steps = np.isin(np.round(cli["time"], 6), [10.0, 30.0])
    for name in ["shaft_torque", "thrust"]:
        assert_close(res[name][~steps], cli[name][~steps], 1e-9, name)


def run_inverse(slave, t0, t1, h=0.1):
    out = []
    t = t0
    while t < t1 - 1e-9:
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(slave.get(ACTUATORS + STATES))
    return np.array(out)


def test_fmu_state_serialize_and_restore_is_bit_identical(slave_factory):
    a = slave_factory("inverse", "a")
    a.start({"case": "paper-5.1b"})
    run_inverse(a, 0.0, 20.0)
    state = a.fmu.getFMUstate()
    data = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    first = run_inverse(a, 20.0, 40.0)
    b = slave_factory("inverse", "b")
    b.start({"case": "paper-5.1b"})
    restored = b.fmu.deSerializeFMUstate(data)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    second = run_inverse(b, 20.0, 40.0)
    assert np.array_equal(first, second)
    # In-memory state: rewind the first instance and repeat.
    for bad in [data[: len(data) // 2], b"\x00" * len(data), data[:8] + b"\xff" * (len(data) - 8)]:
        with pytest.raises(FMICallException):
            b.fmu.deSerializeFMUstate(bad)


def test_reset_then_another_case_equals_a_fresh_instance(slave_factory):
    a = slave_factory("inverse", "a")
    a.start({"case": "paper-5.1a"})
    run_inverse(a, 0.0, 10.0)
    a.fmu.reset()
    a.start({"case": "paper-5.3"})
    after_reset = run_inverse(a, 0.0, 20.0)
    b = slave_factory("inverse", "b")
    b.start({"case": "paper-5.3"})
    fresh = run_inverse(b, 0.0, 20.0)
    assert np.array_equal(after_reset, fresh)


def test_two_instances_and_other_threads_do_not_interfere(slave_factory):
    ref = {}
    for case in ["paper-5.1a", "paper-5.2a"]:
        s = slave_factory("inverse", case)
        s.start({"case": case})
        ref[case] = run_inverse(s, 0.0, 30.0)
    a = slave_factory("inverse", "ta")
    b = slave_factory("inverse", "tb")
    a.start({"case": "paper-5.1a"})
    b.start({"case": "paper-5.2a"})
    got = {}

    def work(slave, case):
        got[case] = run_inverse(slave, 0.0, 30.0)

    threads = [threading.Thread(target=work, args=(a, "paper-5.1a")),
               threading.Thread(target=work, args=(b, "paper-5.2a"))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for case in ref:
        assert np.array_equal(got[case], ref[case]), case


def test_illegal_calls_return_errors_and_name_the_problem(fmus, slave_factory):
    cb, messages = capture()
    s = slave_factory("inverse", "illegal", logger=cb)
    with pytest.raises(FMICallException):
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert any("illegal call sequence: fmi2DoStep" in m for _, _, m in messages)
    s.fmu.setupExperiment(startTime=0.0, stopTime=1.0)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["loop1_gain"]], [2e5])
    assert any("loop1_gain" in m and "cannot be set" in m for _, _, m in messages)
    with pytest.raises(FMICallException):
        s.fmu.setReal([s.vr["loop1_reference"]], [float("nan")])
    assert any("nan" in m.lower() and "loop1_reference" in m for _, _, m in messages)
    with pytest.raises(FMICallException):
        s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=-0.1)
    assert any("communicationStepSize -0.1" in m for _, _, m in messages)
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
    with pytest.raises(FMICallException):
        s.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=1.0)
    assert any("past the stop time" in m for _, _, m in messages)
    # Wrong GUID and a bad resource URI: fmi2Instantiate returns NULL with a message.
    from fmpy.fmi2 import FMU2Slave
    bad = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=s.dir,
                    modelIdentifier="NpsAuvInverse", instanceName="wrong-guid")
    with pytest.raises(Exception):
        bad.instantiate(callbacks=cb)
    assert any("matches neither" in m for _, _, m in messages)
    comp = bad.fmi2Instantiate(b"bad-uri", 1, s.md.guid.encode(), b"http://example.com/res",
                               ctypes.byref(cb), 0, 0)
    assert not comp
    assert any("not a file URI" in m for _, _, m in messages)
    bad.freeLibrary()


def test_saturation_events_are_logged_when_asked(slave_factory):
    cb, messages = capture()
    s = slave_factory("inverse", "sat", logger=cb)
    s.fmu.setDebugLogging(True, ["logSaturation"])
    s.start({"case": "paper-5.1b"})
    run_inverse(s, 0.0, 20.0)
    sat = [m for _, c, m in messages if c == "logSaturation"]
    assert any("delta_s reached its limit" in m for m in sat), messages[:5]
    assert not any(c == "logAll" for _, c, _ in messages)


def test_get_and_set_in_initialization_mode_like_libcosim(slave_factory):
    s = slave_factory("inverse", "init")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set({"case": "paper-4.1"})
    n0 = s.get(["n"])[0]
    assert abs(n0 * 60 / (2 * math.pi) - 1339.9) < 0.05
    s.fmu.exitInitializationMode()
    assert s.get(["n"])[0] == n0


def test_sensitivity_outputs_equal_the_cli(fmus, tmp_path):
    res = simulate_fmu(fmus["inverse"], stop_time=60, output_interval=0.1,
                       start_values={"case": "paper-5.1a", "sensitivity_parameter": "Mds"})
    out = tmp_path / "s.csv"
    run_cli("inverse", "paper-5.1a", "-q", "--sensitivity", "Mds", "--out", str(out))
    cli = read_csv(out)
    for n in ["delta_s", "n", "theta", "z"]:
        assert_close(res[f"d_{n}_d_parameter"], cli[f"d_{n}_d_Mds"], 1e-9, n)
    assert np.max(np.abs(res["d_delta_s_d_parameter"])) > 1.0


def test_directional_derivatives_equal_finite_differences(slave_factory):
    s = slave_factory("inverse", "dd")
    # Case 5.2a with its heading reference fed from outside (a guidance FMU would).
    s.start({"case": "paper-5.2a", "loop2_kind": 6})
    t = 0.0
    ref = s.vr["loop2_reference"]
    for k in range(50):
        s.fmu.setReal([ref], [math.radians(-10) * min(1.0, t / 4)])
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.1)
        t += 0.1
    names = ["delta_r", "loop2_target", "loop2_error", "n", "psi"]
    vrs = [s.vr[n] for n in names]
    y0 = np.array(s.fmu.getReal(vrs))
    dd = np.array(s.fmu.getDirectionalDerivative(vrs, [ref], [1.0]))
    r0 = s.fmu.getReal([ref])[0]
    h = 1e-6
    s.fmu.setReal([ref], [r0 + h])
    y1 = np.array(s.fmu.getReal(vrs))
    fd = (y1 - y0) / h
    np.testing.assert_allclose(dd, fd, rtol=1e-6, atol=1e-6)
    assert dd[0] != 0.0 and dd[1] == 1.0 and dd[4] == 0.0, dd
