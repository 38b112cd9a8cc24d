"""Remus100Inverse.fmu, REMUS 100's inverse FMU, in fmpy: valid, equal to `invsim inverse` for
its default case and an exported one (the commands, the actuators' own positions and the states,
bit for bit), unchanged by a master that writes every start value, changed by one start value as
`--set` changes the CLI run, its sensitivity outputs equal to the CLI's, its state saved and
restored bit for bit, and the directional derivatives of a case with an external heading
reference equal to finite differences."""
import json
import math

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu
from conftest import ROOT, Slave, cli_inverse, read_csv, run_cli, start_values

COMMANDS = ["delta_r", "delta_s", "n"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi",
          "delta_r_actual", "delta_s_actual", "n_actual"]
SHOWN = COMMANDS + STATES + ["loop1_error", "loop2_error", "loop3_error"]


def same(res, cli, names, what):
    assert len(res) == len(cli["time"]), what
    for n in names:
        assert np.array_equal(res[n], cli[n]), f"{what} {n}: max difference " \
            f"{np.max(np.abs(res[n] - cli[n])):.3e}"


def test_the_fmu_is_valid_and_is_the_remus_case(fmus):
    path = fmus["remus-inverse"]
    assert validate_fmu(path) == []
    md = read_model_description(path)
    assert md.modelName == "Remus100Inverse"
    assert "remus100-turn" in md.description
    names = [v.name for v in md.modelVariables]
    for n in SHOWN + ["delta_r_at_limit", "n_at_limit", "L", "T_delta", "current_speed",
                      "initial_n_actual", "d_n_actual_d_parameter", "sensitivity_parameter"]:
        assert n in names, n
    # NPS AUV II's settings and actuators are not REMUS 100's.
    for n in ["propulsion", "Zw", "delta_bp", "B"]:
        assert n not in names, n


def test_the_default_case_and_an_exported_one_equal_the_cli(fmus):
    res = simulate_fmu(fmus["remus-inverse"], output_interval=0.1)
    same(res, cli_inverse("remus100-turn"), SHOWN, "remus100-turn")
    res = simulate_fmu(fmus["remus100-popup"], output_interval=0.1)
    same(res, cli_inverse("remus100-popup"), SHOWN, "remus100-popup")
    assert not res["delta_s_at_limit"].any()
    # The pop-up to 30 deg holds the stern plane at its limit for 13.9 s (docs/remus100.md): the
    # flag says so while the applied stern plane sits at its 15 deg.
    res = simulate_fmu(fmus["remus100-popup"], output_interval=0.1,
                       start_values={"loop3_peak": math.radians(30)})
    cli = cli_inverse("remus100-popup", "--set", "loop3_peak=30deg")
    same(res, cli, SHOWN, "remus100-popup, 30 deg")
    at = res["delta_s_at_limit"].astype(bool)
    assert abs(np.count_nonzero(at) * 0.1 - 13.9) <= 0.2, np.count_nonzero(at)
    # (The applied position's state may pass its limit by the last step's travel, 0.4 deg at
    # most here; the force takes it at the limit.)
    held = np.abs(res["delta_s_actual"][at])
    assert np.all(held >= math.radians(15) - 1e-9) and np.all(held <= math.radians(15.5)), held


def test_every_start_value_written_changes_nothing_and_one_changes_the_run(fmus):
    path = fmus["remus100-turn-current"]
    md = read_model_description(path)
    base = simulate_fmu(path, output_interval=0.1)
    for reverse in (False, True):
        every = start_values(md, reverse)
        assert len(every) > 60, len(every)
        res = simulate_fmu(path, output_interval=0.1, start_values=every)
        for n in SHOWN:
            assert np.array_equal(res[n], base[n]), f"writing every start value changed {n}"
    # A stronger current, as --set does in the CLI.
    res = simulate_fmu(path, output_interval=0.1, start_values={"current_speed": 0.7})
    same(res, cli_inverse("remus100-turn-current", "--set", "current_speed=0.7"), SHOWN,
         "current_speed=0.7")
    assert np.max(np.abs(res["delta_r"])) > np.max(np.abs(base["delta_r"]))


def test_sensitivity_outputs_equal_the_cli(fmus, tmp_path):
    res = simulate_fmu(fmus["remus100-turn-current"], output_interval=0.1,
                       start_values={"sensitivity_parameter": "current_speed"})
    out = tmp_path / "s.csv"
    run_cli("inverse", "remus100-turn-current", "-q", "--sensitivity", "current_speed",
            "--out", str(out))
    cli = read_csv(out)
    for n in ["delta_r", "n", "delta_r_actual", "psi", "y"]:
        a, b = res[f"d_{n}_d_parameter"], cli[f"d_{n}_d_current_speed"]
        scale = max(np.max(np.abs(b)), 1e-12)
        assert np.max(np.abs(a - b)) <= 1e-9 * scale, n
    assert np.max(np.abs(res["d_delta_r_d_parameter"])) > 0.05


def steps(slave, t0, t1, h=0.1):
    out, t = [], t0
    while t < t1 - 1e-9:
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(slave.get(COMMANDS + STATES))
    return np.array(out)


def test_fmu_state_save_and_restore_is_bit_identical(fmus):
    a = Slave(fmus["remus-inverse"], "a")
    b = Slave(fmus["remus-inverse"], "b")
    try:
        a.start(stop=50.0)
        steps(a, 0.0, 10.0)
        state = a.fmu.getFMUstate()
        data = a.fmu.serializeFMUstate(state)
        first = steps(a, 10.0, 20.0)
        a.fmu.setFMUstate(state)
        a.fmu.freeFMUstate(state)
        again = steps(a, 10.0, 20.0)
        assert np.array_equal(first, again)
        b.start(stop=50.0)
        restored = b.fmu.deSerializeFMUstate(data)
        b.fmu.setFMUstate(restored)
        b.fmu.freeFMUstate(restored)
        assert np.array_equal(steps(b, 10.0, 20.0), first)
        assert not np.array_equal(first[0], first[-1]), "the stretch moves"
    finally:
        a.free()
        b.free()


def test_directional_derivatives_of_an_external_heading_equal_finite_differences(tmp_path):
    # remus100-turn with its heading reference from outside (a guidance component would give it).
    case = json.loads((ROOT / "examples/cases/remus100-turn.json").read_text())
    case["name"] = "remus100-turn-guided"
    case["loops"][1]["external"] = True
    file = tmp_path / "guided.json"
    file.write_text(json.dumps(case))
    run_cli("export", "--case", str(file), "--out", str(tmp_path), "--host-only")
    path = tmp_path / "Remus100Inverse-remus100-turn-guided.fmu"
    md = read_model_description(str(path))
    assert [v.name for v in md.modelVariables if v.causality == "input"] == ["loop2_reference_input"]
    s = Slave(str(path), "dd")
    try:
        s.start(stop=50.0)
        ref = s.vr["loop2_reference_input"]
        t = 0.0
        for k in range(80):
            s.fmu.setReal([ref], [math.radians(20) * min(1.0, t / 6)])
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.1)
            t += 0.1
        names = ["delta_r", "loop2_reference", "loop2_error", "delta_r_actual", "psi",
                 "shaft_torque", "n"]
        vrs = [s.vr[n] for n in names]
        y0 = np.array(s.fmu.getReal(vrs))
        dd = np.array(s.fmu.getDirectionalDerivative(vrs, [ref], [1.0]))
        r0 = s.fmu.getReal([ref])[0]
        h = 1e-6
        s.fmu.setReal([ref], [r0 + h])
        fd = (np.array(s.fmu.getReal(vrs)) - y0) / h
        np.testing.assert_allclose(dd, fd, rtol=1e-6, atol=1e-6)
        # The rudder command follows the heading reference at once: the loop's gain, 100, and
        # its rate gain, 10, times the reference's rate, the slope from the last sample 0.1 s
        # before (100 + 10/0.1); its applied position, the heading and the propeller's load
        # follow only through the dynamics.
        assert abs(dd[0] - 200.0) < 1e-6 and dd[1] == 1.0 and dd[2] == 1.0, dd
        assert dd[3] == 0.0 and dd[4] == 0.0 and dd[5] == 0.0 and dd[6] == 0.0, dd
    finally:
        s.free()
