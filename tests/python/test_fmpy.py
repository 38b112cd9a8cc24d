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

from conftest import CASES, Slave, cli_inverse, kept_logger, read_csv, run_cli, start_values

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]


def assert_close(a, b, rel, what):
    scale = max(np.max(np.abs(b)), 1e-12)
    err = np.max(np.abs(a - b))
    assert err <= rel * scale, f"{what}: max difference {err:.3e} (scale {scale:.3e})"


def capture():
    """Callbacks whose logger records (status, category, message), alive for the process."""
    return kept_logger()


@pytest.mark.parametrize("kind", ["forward", "inverse", "paper-5.2a-guided"])
def test_fmpy_validate_reports_no_problems(fmus, kind):
    assert validate_fmu(fmus[kind]) == []


@pytest.mark.parametrize("case", CASES)
def test_every_paper_case_through_fmpy_equals_the_cli(fmus, case):
    # Each case's own FMU, its default experiment, no start values: the case itself.
    res = simulate_fmu(fmus[case], output_interval=0.1)
    cli = cli_inverse(case)
    assert len(res) == len(cli["time"])
    np.testing.assert_allclose(res["time"], cli["time"], atol=1e-9)
    for name in ACTUATORS + STATES:
        assert_close(res[name], cli[name], 1e-9, f"{case} {name}")


def run_with(path, values, stop, h=0.1, before_and_inside=True):
    """A bare FMU2Slave master: `values` written before initialisation and again inside it (as
    fmpy and OMSimulator do), then fixed 0.1 s steps; the actuators and states at each step."""
    s = Slave(path, "all-starts")
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        s.set(values)
        s.fmu.enterInitializationMode()
        if before_and_inside:
            s.set(values)
        s.fmu.exitInitializationMode()
        rows, t = [s.get(ACTUATORS + STATES)], 0.0
        for k in range(1, int(round(stop / h)) + 1):
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=k * h - t)
            t = k * h
            rows.append(s.get(ACTUATORS + STATES))
        s.fmu.terminate()
        return np.array(rows)
    finally:
        s.close()


@pytest.mark.parametrize("kind,case", [("inverse", "paper-5.1a"), ("paper-5.2a", "paper-5.2a"),
                                       ("paper-4.2", "paper-4.2")])
def test_writing_every_start_value_changes_nothing(fmus, kind, case):
    from fmpy import read_model_description
    md = read_model_description(fmus[kind])
    stop = 100.0 if case.startswith("paper-4") else 60.0
    none = run_with(fmus[kind], {}, stop)
    for reverse in (False, True):
        every = start_values(md, reverse)
        assert len(every) > 100, len(every)
        got = run_with(fmus[kind], every, stop)
        assert np.array_equal(got, none), f"{case}: writing every start value changed the run"
    cli = cli_inverse(case)
    for j, name in enumerate(ACTUATORS + STATES):
        assert_close(none[:, j], cli[name], 1e-9, f"{case} {name}")


def test_a_start_value_changed_changes_the_manoeuvre(fmus):
    # The pop-up to 40 deg instead of 30 (5.1a's loop 3 is the pitch bell): the same as the CLI
    # run with --set loop3_peak=40deg.
    peak = math.radians(40)
    res = simulate_fmu(fmus["inverse"], output_interval=0.1, start_values={"loop3_peak": peak})
    cli = cli_inverse("paper-5.1a", "--set", "loop3_peak=40deg")
    for name in ["delta_s", "theta", "z"]:
        assert_close(res[name], cli[name], 1e-9, name)
    # start_at_trim = false with the trim's own initial states (the start values) is the same run.
    same = simulate_fmu(fmus["inverse"], output_interval=0.1, start_values={"start_at_trim": False})
    base = simulate_fmu(fmus["inverse"], output_interval=0.1)
    for name in ["delta_s", "theta", "z"]:
        assert_close(same[name], base[name], 1e-12, name)


def step_sequence(path, kind, steps, stop=60.0):
    """Outputs at every communication point of one step sequence: {t: outputs}, and the names."""
    s = Slave(path, f"steps-{steps}")
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        if kind == "forward":
            s.set({"u": 3.0, "n": 100.0})
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        names = [v.name for v in s.md.modelVariables
                 if v.causality == "output" and v.type == "Real"]
        t, k, out = 0.0, 0, {}
        while t < stop - 1e-9:
            if steps == "ragged":   # 0.1 s steps ragged by round-off, as fmuCheck makes them
                h = 0.1 + (1e-13 if k % 2 else -1e-13)
            elif steps == "accumulated":
                h = 0.12
            elif steps == "off-grid":
                h = 0.07
            else:
                h = 0.1
            h = min(h, stop - t)
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            k += 1
            y = np.array(s.get(names))
            assert np.all(np.isfinite(y)), f"{kind}: a non-finite output at t = {t}"
            out[t] = y
        assert abs(t - stop) < 1e-9
        return out, names
    finally:
        s.free()


@pytest.mark.parametrize("kind", ["forward", "inverse", "paper-5.2a-guided"])
@pytest.mark.parametrize("steps", ["ragged", "accumulated", "off-grid"])
def test_any_legal_step_sequence_runs_to_the_end(fmus, kind, steps):
    # ... and gives the run of 0.1 s steps wherever the two meet (every step when ragged, every
    # 0.6 s at 0.12 s, every 0.7 s at 0.07 s): the internal grid is start + k step whatever the
    # communication steps are.
    ours, names = step_sequence(fmus[kind], kind, steps)
    grid, _ = step_sequence(fmus[kind], kind, "on-grid")
    on_grid = {round(t * 10): y for t, y in grid.items()}
    scale = np.maximum(np.max(np.abs(np.array(list(on_grid.values()))), axis=0), 1e-6)
    met = 0
    for t, y in ours.items():
        k = round(t * 10)
        if abs(t - k / 10) > 1e-9 or k not in on_grid:
            continue
        met += 1
        bad = np.abs(y - on_grid[k]) > 1e-9 * scale
        assert not bad.any(), f"{kind} {steps} at t = {t}: " + ", ".join(
            f"{n} {a!r} against {b!r}" for n, a, b in zip(np.array(names)[bad], y[bad], on_grid[k][bad]))
    assert met >= 80, (steps, met)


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
    a = slave_factory("paper-5.1b", "a")
    a.start()
    run_inverse(a, 0.0, 20.0)
    state = a.fmu.getFMUstate()
    data = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    first = run_inverse(a, 20.0, 40.0)
    b = slave_factory("paper-5.1b", "b")
    b.start()
    restored = b.fmu.deSerializeFMUstate(data)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    second = run_inverse(b, 20.0, 40.0)
    assert np.array_equal(first, second)
    # In-memory state: the first instance saves its state at 40 s, runs on, rewinds to it and
    # runs the same 40-50 s again, bit for bit.
    saved = a.fmu.getFMUstate()
    ahead = run_inverse(a, 40.0, 50.0)
    a.fmu.setFMUstate(saved)
    again = run_inverse(a, 40.0, 50.0)
    a.fmu.freeFMUstate(saved)
    assert np.array_equal(ahead, again)
    assert not np.array_equal(ahead[0], ahead[-1]), "the stretch moves"
    # A damaged serialized state is refused.
    for bad in [data[: len(data) // 2], b"\x00" * len(data), data[:8] + b"\xff" * (len(data) - 8)]:
        with pytest.raises(FMICallException):
            b.fmu.deSerializeFMUstate(bad)


def test_reset_then_other_parameters_equals_a_fresh_instance(slave_factory):
    a = slave_factory("inverse", "a")
    a.start()
    run_inverse(a, 0.0, 10.0)
    a.fmu.reset()
    other = {"loop3_peak": math.radians(45), "loop1_value": 2.5}
    a.start(other)
    after_reset = run_inverse(a, 0.0, 20.0)
    b = slave_factory("inverse", "b")
    b.start(other)
    fresh = run_inverse(b, 0.0, 20.0)
    assert np.array_equal(after_reset, fresh)


def test_two_instances_and_other_threads_do_not_interfere(slave_factory):
    ref = {}
    for case in ["paper-5.1a", "paper-5.2a"]:
        s = slave_factory(case, case)
        s.start()
        ref[case] = run_inverse(s, 0.0, 30.0)
    a = slave_factory("paper-5.1a", "ta")
    b = slave_factory("paper-5.2a", "tb")
    a.start()
    b.start()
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
    s = slave_factory("paper-5.2a-guided", "illegal", logger=cb)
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
        s.fmu.setReal([s.vr["loop2_reference_input"]], [float("nan")])
    assert any("nan" in m.lower() and "loop2_reference_input" in m for _, _, m in messages)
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
    s = slave_factory("paper-5.1b", "sat", logger=cb)
    s.fmu.setDebugLogging(True, ["logSaturation"])
    s.start()
    run_inverse(s, 0.0, 20.0)
    sat = [m for _, c, m in messages if c == "logSaturation"]
    assert any("delta_s reached its limit" in m for m in sat), messages[:5]
    assert not any(c == "logAll" for _, c, _ in messages)


@pytest.mark.parametrize("case, swings", [("paper-5.1b", True), ("paper-5.1b-rate", False)])
def test_a_limit_to_limit_swing_is_a_logged_warning(slave_factory, case, swings):
    cb, messages = capture()
    s = slave_factory(case, "swing", logger=cb)
    s.fmu.setDebugLogging(True, ["logStatusWarning"])
    s.start()
    run_inverse(s, 0.0, 21.0)
    warned = [(st, m) for st, c, m in messages if "swings from its" in m]
    if swings:
        # fmi2Warning = 1; the CLI warns about the same swing (18.87-19.10 s).
        assert warned and all(st == 1 for st, _ in warned), messages[:5]
        assert "delta_s swings from its lower limit (t = 18.87 s)" in warned[0][1], warned
        assert "rate_gain" in warned[0][1]
    else:
        assert not warned, warned


def test_get_and_set_in_initialization_mode_like_libcosim(slave_factory):
    s = slave_factory("paper-4.1", "init")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set({"loop1_gain": 1e5})
    n0 = s.get(["n"])[0]
    assert abs(n0 * 60 / (2 * math.pi) - 1339.9) < 0.05
    s.fmu.exitInitializationMode()
    assert s.get(["n"])[0] == n0


def test_sensitivity_outputs_equal_the_cli(fmus, tmp_path):
    res = simulate_fmu(fmus["inverse"], stop_time=60, output_interval=0.1,
                       start_values={"sensitivity_parameter": "Mds"})
    out = tmp_path / "s.csv"
    run_cli("inverse", "paper-5.1a", "-q", "--sensitivity", "Mds", "--out", str(out))
    cli = read_csv(out)
    for n in ["delta_s", "n", "theta", "z"]:
        assert_close(res[f"d_{n}_d_parameter"], cli[f"d_{n}_d_Mds"], 1e-9, n)
    assert np.max(np.abs(res["d_delta_s_d_parameter"])) > 1.0


def test_directional_derivatives_equal_finite_differences(slave_factory):
    s = slave_factory("paper-5.2a-guided", "dd")
    # Case 5.2a with its heading reference fed from outside (a guidance FMU would).
    s.start()
    t = 0.0
    ref = s.vr["loop2_reference_input"]
    for k in range(50):
        s.fmu.setReal([ref], [math.radians(-10) * min(1.0, t / 4)])
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.1)
        t += 0.1
    names = ["delta_r", "loop2_reference", "loop2_error", "n", "psi"]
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


@pytest.mark.parametrize("kind", ["forward", "paper-5.2a-guided", "paper-5.2b"])
def test_declared_dependencies_match_a_finite_difference_probe(fmus, kind):
    """Each output changes with an input set after a step exactly when ModelStructure says it
    depends on it (probed at three times, each input nudged by a small step)."""
    from fmpy import read_model_description
    md = read_model_description(fmus[kind])
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    outputs = [u.variable for u in md.outputs if u.variable.type == "Real"]
    declared = {u.variable.name: {d.name for d in (u.dependencies or [])} for u in md.outputs}
    if kind == "paper-5.2b":
        # No external reference: no inputs, so nothing may depend on one.
        assert not inputs and all(not d for d in declared.values())
        return
    s = Slave(fmus[kind], "deps")
    try:
        s.fmu.setupExperiment(startTime=0.0, stopTime=30.0)
        if kind == "forward":
            s.set({"u": 3.0, "n": 100.0, "delta_r": 0.05})
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        seen = {o.name: set() for o in outputs}
        t = 0.0
        for stop in (2.0, 7.0, 15.0):
            while t < stop - 1e-9:
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.1)
                t += 0.1
            y0 = np.array(s.get([o.name for o in outputs]))
            for inp in inputs:
                x0 = s.fmu.getReal([inp.valueReference])[0]
                dx = 1e-4 * max(1.0, abs(x0))
                s.fmu.setReal([inp.valueReference], [x0 + dx])
                y1 = np.array(s.get([o.name for o in outputs]))
                s.fmu.setReal([inp.valueReference], [x0])
                for o, a, b in zip(outputs, y0, y1):
                    if a != b:
                        seen[o.name].add(inp.name)
            assert np.array_equal(np.array(s.get([o.name for o in outputs])), y0)
        for o in outputs:
            assert seen[o.name] <= declared[o.name], \
                f"{o.name} changes with {seen[o.name] - declared[o.name]} but does not declare it"
            assert seen[o.name] == declared[o.name], \
                f"{o.name} declares {declared[o.name]} but moved only with {seen[o.name]}"
        assert any(declared.values()), "some output has direct feedthrough"
    finally:
        s.free()


@pytest.mark.parametrize("case", ["paper-5.2b", "paper-5.2b-rate"])
def test_actuator_output_derivatives_match_the_history(slave_factory, case):
    # The rudder of the slow side-step, unsaturated with the rate term: its reported derivative
    # (with the rate term's d/dt: the reference's and the heading's second derivatives) against
    # a central difference of its history at the internal step.
    s = slave_factory(case, "deriv")
    s.start()
    h, vr = 0.01, s.vr["delta_r"]
    t, values, derivatives = 0.0, [], []
    while t < 30.0 - 1e-9:
        values.append(s.fmu.getReal([vr])[0])
        derivatives.append(s.fmu.getRealOutputDerivatives([vr], [1])[0])
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
    values, derivatives = np.array(values), np.array(derivatives)
    k = np.arange(1500, 2900)  # 15 .. 29 s: the rudder away from its limits
    central = (values[k + 1] - values[k - 1]) / (2 * h)
    scale = np.max(np.abs(central))
    assert np.max(np.abs(derivatives[k] - central)) < 0.02 * scale, \
        (np.max(np.abs(derivatives[k] - central)), scale)
