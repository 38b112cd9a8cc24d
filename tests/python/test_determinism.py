"""Determinism and numerical faults in real masters. The same case gives bit-identical actuator
and state histories from the CLI (twice), fmpy, libcosimpy and invsim's own master; a step that
fails numerically ends an fmpy run cleanly at the last good time, with no NaN and the cause
logged."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import Slave, cli_inverse, kept_logger, read_csv, run_cli

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]
NAMES = ACTUATORS + STATES
CASE = "paper-5.2a"


def same_bits(a, b, what):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, f"{what}: {a.shape} vs {b.shape}"
    differ = np.flatnonzero(a.view(np.uint64) != b.view(np.uint64))
    assert differ.size == 0, f"{what}: {differ.size} values differ, first at row {differ[0]}: " \
                             f"{a[differ[0]]!r} vs {b[differ[0]]!r}"


@pytest.fixture(scope="module")
def fmpy_run(fmus):
    return simulate_fmu(fmus[CASE], stop_time=60, output_interval=0.1)


def test_cli_twice_and_fmpy_are_bit_identical(fmpy_run):
    a, b = cli_inverse(CASE), cli_inverse(CASE)
    for n in NAMES:
        same_bits(a[n], b[n], f"CLI run 1 vs run 2: {n}")
        same_bits(fmpy_run[n], a[n], f"fmpy vs CLI: {n}")


def test_own_master_is_bit_identical_to_fmpy(fmus, fmpy_run, tmp_path):
    out = tmp_path / "own.csv"
    run_cli("simulate", fmus[CASE], "--stop-time", "60",
            "--step", "0.1", "--out", str(out))
    own = read_csv(out)
    for n in NAMES:
        same_bits(own[n], fmpy_run[n], f"invsim simulate vs fmpy: {n}")


def test_libcosim_is_bit_identical_to_fmpy(fmus, fmpy_run):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(0.1e9))
    inv = ex.add_local_slave(CosimLocalSlave(fmu_path=fmus[CASE], instance_name="det"))
    vrs = {v.name.decode(): v.reference for v in ex.slave_variables(inv)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    for k, t in enumerate([5, 17.5, 30, 60]):
        assert ex.simulate_until(target_time=int(t * 1e9))
        got = obs.last_real_values(inv, [vrs[n] for n in NAMES])
        row = int(round(t / 0.1))
        same_bits(got, [fmpy_run[n][row] for n in NAMES], f"libcosim vs fmpy at t = {t} s")


def run_logged(fmus, start_values):
    """simulate_fmu on an instance whose logger outlives it (see conftest.kept_logger)."""
    cb, messages = kept_logger()
    slave = Slave(fmus["inverse"], "fault", cb)
    res = simulate_fmu(fmus["inverse"], stop_time=60, output_interval=0.1,
                       start_values=start_values, fmu_instance=slave.fmu)
    slave.close()
    return res, " ".join(m for _, _, m in messages)


def test_a_diverging_run_ends_at_the_last_good_time_without_nan(fmus):
    res, text = run_logged(fmus, {"loop1_gain": 1e9})
    t_end = res["time"][-1]
    assert 1.0 < t_end < 2.5, t_end
    for n in NAMES:
        assert np.all(np.isfinite(res[n])), n
    assert "discarded" in text and "loop 1 (u -> n)" in text, text[:2000]


def test_an_impossible_pitch_names_the_euler_singularity(fmus):
    res, text = run_logged(fmus, {"loop1_value": 5.0,
                                  "loop3_peak": math.radians(120),
                                  "delta_s_max": math.radians(80)})
    assert res["time"][-1] < 20
    assert np.max(np.abs(res["theta"])) < math.radians(89.5)
    assert np.all(np.isfinite(res["n"]))
    assert "Euler-angle kinematics are singular" in text, text[:2000]
