"""invsim's own importer and master against fmpy and libcosim: `invsim simulate` on both FMUs
and on a C FMU built here, `invsim cosim` of the verification system."""

import math
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import BIN, FMU_DIR, ROOT, libcosim_time_series, read_csv, run_cli, surge_trim

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]


def c_fmus():
    """The C test FMUs (tests/c_fmu/build.sh), by model name."""
    out = subprocess.run([str(ROOT / "tests" / "c_fmu" / "build.sh"), str(FMU_DIR)],
                         check=True, capture_output=True, text=True).stdout.split()
    return {Path(p).stem: p for p in out}


def close(a, b, rel, what):
    scale = max(np.max(np.abs(b)), 1e-300)
    err = np.max(np.abs(np.asarray(a) - np.asarray(b)))
    assert err <= rel * scale, f"{what}: {err:.3e} vs scale {scale:.3e}"


@pytest.fixture(scope="module")
def oscillator():
    return c_fmus()["Oscillator"]


def test_simulate_inverse_equals_fmpy(fmus, tmp_path):
    out = tmp_path / "o.csv"
    run_cli("simulate", fmus["paper-5.1b"], "--stop-time", "60",
            "--step", "0.1", "--out", str(out))
    mine = read_csv(out)
    ref = simulate_fmu(fmus["paper-5.1b"], stop_time=60, output_interval=0.1)
    np.testing.assert_array_equal(mine["time"], ref["time"])
    for n in ACTUATORS + STATES + ["loop3_error", "shaft_energy"]:
        close(mine[n], ref[n], 1e-12, n)


def test_simulate_forward_with_inputs_and_display_units_equals_fmpy(fmus, tmp_path):
    csv = tmp_path / "in.csv"
    csv.write_text("time,delta_r,n\n0,0,130\n10,0.1,140\n10,0.05,140\n20,0.05,100\n")
    out = tmp_path / "o.csv"
    run_cli("simulate", fmus["forward"], "--input", str(csv), "--set", "u=4.5",
            "--set", "delta_s_max=15deg", "--stop-time", "20", "--step", "0.1", "--out", str(out))
    mine = read_csv(out)
    sig = np.array([(0, 0, 130), (10, 0.1, 140), (10, 0.05, 140), (20, 0.05, 100)],
                   dtype=[("time", float), ("delta_r", float), ("n", float)])
    ref = simulate_fmu(fmus["forward"], stop_time=20, output_interval=0.1, input=sig,
                       start_values={"u": 4.5, "delta_s_max": math.radians(15)})
    for n in STATES + ["thrust", "shaft_torque"]:
        close(mine[n], ref[n], 1e-12, n)


def test_the_importer_runs_an_fmu_it_did_not_build(oscillator, tmp_path):
    out = tmp_path / "o.csv"
    run_cli("simulate", oscillator, "--set", "omega=0.5Hz", "--set", "zeta=0.05", "--out", str(out))
    mine = read_csv(out)
    ref = simulate_fmu(oscillator, start_values={"omega": math.pi, "zeta": 0.05})
    np.testing.assert_array_equal(mine["time"], ref["time"])
    close(mine["x"], ref["x"], 1e-12, "x")
    close(mine["v"], ref["v"], 1e-12, "v")
    assert abs(mine["x"][-1]) < 1.0 and len(mine["x"]) == 201


def test_model_exchange_by_invsim_s_rk4_matches_the_fmus_own_and_fmpy_s_cvode(oscillator, fmus,
                                                                            tmp_path):
    # The C oscillator integrates itself by RK4 at h/10 in Co-Simulation; invsim's RK4 over its
    # Model Exchange derivatives at the same step gives the same numbers (to the last bits of
    # the step lengths: invsim's substeps are grid differences), and fmpy's CVode agrees.
    cs, me = tmp_path / "cs.csv", tmp_path / "me.csv"
    run_cli("simulate", oscillator, "--set", "u=0.3", "--out", str(cs))
    run_cli("simulate", oscillator, "--interface", "model-exchange", "--solver", "rk4",
            "--solver-step", "0.005", "--set", "u=0.3", "--out", str(me))
    a, b = read_csv(cs), read_csv(me)
    np.testing.assert_array_equal(a["time"], b["time"])
    for n in ["x", "v"]:
        close(b[n], a[n], 1e-13, n)
    ref = simulate_fmu(oscillator, fmi_type="ModelExchange", start_values={"u": 0.3},
                       relative_tolerance=1e-10, output_interval=0.05)
    for n in ["x", "v"]:
        close(b[n], ref[n], 1e-7, n)
    # NpsAuv's Model Exchange under invsim's RK4 at its own step is its Co-Simulation, bit for
    # bit: the same kernel, the same RK4, the same grid.
    sets = ["--set", "u=4.99", "--set", "n=1340rpm", "--set", "delta_r=5deg",
            "--set", "delta_s=3deg", "--stop-time", "20"]
    run_cli("simulate", fmus["forward"], *sets, "--out", str(cs))
    run_cli("simulate", fmus["forward"], "--interface", "model-exchange", "--solver-step", "0.01",
            *sets, "--out", str(me))
    assert cs.read_bytes() == me.read_bytes()


def test_model_exchange_is_refused_where_the_fmu_has_none(fmus):
    r = subprocess.run([str(BIN), "simulate", fmus["inverse"], "--interface", "model-exchange"],
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "NpsAuvInverse does not offer Model Exchange" in r.stderr, r.stderr


def fmpy_chained(fmus, derivatives, stop=60.0, h=0.1):
    from conftest import Slave
    inv = Slave(fmus["paper-5.2a"], "inv")
    fwd = Slave(fmus["forward"], "fwd")
    inv.start()
    fwd.start({"u": surge_trim(3.0)})
    avr = [inv.vr[a] for a in ACTUATORS]
    fvr = [fwd.vr[a] for a in ACTUATORS]
    rows = [inv.get(["psi"]) + fwd.get(["psi", "y"])]
    for k in range(int(round(stop / h))):
        t = k * h
        u = inv.fmu.getReal(avr)
        du = inv.fmu.getRealOutputDerivatives(avr, [1] * 6) if derivatives else None
        fwd.fmu.setReal(fvr, u)
        if derivatives:
            fwd.fmu.setRealInputDerivatives(fvr, [1] * 6, du)
        inv.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fwd.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(inv.get(["psi"]) + fwd.get(["psi", "y"]))
    inv.free()
    fwd.free()
    return np.array(rows)


@pytest.mark.parametrize("hold", [False, True])
def test_cosim_of_the_verification_system_equals_fmpy_chained(fmus, tmp_path, hold):
    out = tmp_path / "c.csv"
    args = ["cosim", str(FMU_DIR / "verification.ssp"), "--out", str(out),
            "--outputs", "inverse.psi,forward.psi,forward.y"]
    if hold:
        args.append("--hold")
    run_cli(*args)
    mine = read_csv(out)
    ref = fmpy_chained(fmus, derivatives=not hold)
    close(mine["inverse.psi"], ref[:, 0], 1e-9, "inverse.psi")
    close(mine["forward.psi"], ref[:, 1], 1e-9, "forward.psi")
    close(mine["forward.y"], ref[:, 2], 1e-9, "forward.y")


def test_cosim_of_the_osp_system_equals_libcosim(fmus, tmp_path):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    log_output_level(CosimLogLevel.WARNING)
    osp = FMU_DIR / "OspSystemStructure.xml"
    ex = CosimExecution.from_osp_config_file(osp_path=str(osp))
    names = {}
    for i, info in enumerate(ex.slave_infos()):
        names[info.name.decode()] = (info.index,
                                     {v.name.decode(): v.reference for v in ex.slave_variables(info.index)})
    fi, fv = names["forward"]
    ii, iv = names["inverse"]
    keys = ["forward.psi", "forward.y", "inverse.psi"]
    series = libcosim_time_series(ex, {"forward.psi": (fi, fv["psi"]), "forward.y": (fi, fv["y"]),
                                       "inverse.psi": (ii, iv["psi"])})
    assert ex.simulate_until(target_time=int(60e9))
    lib = series()
    out = tmp_path / "o.csv"
    # libcosim holds inputs over each step: compare with the held run, over the whole run.
    run_cli("cosim", str(osp), "--hold", "--stop-time", "60", "--out", str(out),
            "--outputs", ",".join(keys))
    mine = read_csv(out)
    rows = {round(t, 9): i for i, t in enumerate(mine["time"])}
    for key in keys:
        assert len(lib[key]) >= 600, (key, len(lib[key]))
        scale = max(np.max(np.abs(mine[key])), 1e-12)
        for t, v in lib[key].items():
            assert t in rows, (key, t)
            assert abs(mine[key][rows[t]] - v) <= 1e-9 * scale + 1e-12, (key, t, v)


def test_fmpy_ssp_runner_runs_the_verification_ssp(fmus):
    from fmpy.ssp.simulation import simulate_ssp
    res = simulate_ssp(str(FMU_DIR / "verification.ssp"), stop_time=60, step_size=0.1)
    # fmpy's runner ignores parameter bindings (fmi2.md); the SSP's inverse FMU is exported for
    # case 5.2a, so it runs the side-step (rudder about 4 deg) all the same.
    assert len(res) > 500 and np.all(np.isfinite(res["inverse.n"]))
    peak = np.max(np.abs(res["inverse.delta_r"]))
    assert math.radians(3.5) < peak < math.radians(4.5), math.degrees(peak)
    print(f"fmpy simulate_ssp: {len(res)} rows, max |delta_r| {math.degrees(peak):.2f} deg")


def test_an_fmu_without_the_functions_it_need_not_have_runs_and_a_disagreeing_one_is_named(
        tmp_path):
    # TankStateless is tank.c without its FMU-state, serialisation and derivative functions,
    # and declares no such capability; TankFlagged is the same binary with a description that
    # still declares canGetAndSetFMUstate="true". fmpy refuses both at load (it looks up every
    # FMI 2 function: "undefined symbol: fmi2DeSerializeFMUstate"); invsim binds those functions
    # by capability and runs them in both interfaces, equal to the full Tank.
    from fmpy import extract
    fmus = c_fmus()
    for name in ("TankStateless", "TankFlagged"):
        for kind in ("CoSimulation", "ModelExchange"):
            # Unpacked into tmp_path: fmpy leaves its own unpacked copy behind when it refuses.
            unpacked = extract(fmus[name], unzipdir=str(tmp_path / f"{name}-{kind}"))
            with pytest.raises(Exception, match="undefined symbol: fmi2"):
                simulate_fmu(unpacked, fmi_type=kind, stop_time=2.0)
    for kind in ("co-simulation", "model-exchange"):
        runs = {}
        for name in ("Tank", "TankStateless", "TankFlagged"):
            out = tmp_path / f"{name}-{kind}.csv"
            r = subprocess.run([str(BIN), "simulate", fmus[name], "--interface", kind,
                                "--stop-time", "20", "--set", "q_in=0.8", "--out", str(out)],
                               capture_output=True, text=True)
            assert r.returncode == 0, (name, kind, r.stderr)
            runs[name] = read_csv(out)
        assert np.ptp(runs["Tank"]["h"]) > 0.1, "the tank fills"
        for name in ("TankStateless", "TankFlagged"):
            np.testing.assert_array_equal(runs[name]["h"], runs["Tank"]["h"], err_msg=name)
    # A run that needs the FMU state (the predictor-corrector steps twice from one state, and
    # finds the loop sign by stepping either way from a saved state).
    def plant_case(name):
        case = {"name": "pc", "stop_time": 10,
                "plant": {"fmu": fmus[name], "kind": "co-simulation",
                          "scheme": "predictor-corrector"},
                "loops": [{"output": "h", "actuator": "q_in", "gain": 5,
                           "reference": [{"kind": "constant", "value": 1}]}]}
        p = tmp_path / f"pc-{name}.json"
        p.write_text(__import__("json").dumps(case))
        return subprocess.run([str(BIN), "inverse", str(p)], capture_output=True, text=True)
    r = plant_case("TankFlagged")
    assert r.returncode == 2, r.stderr
    assert ("the model description declares canGetAndSetFMUstate, but the binary does not "
            "export fmi2GetFMUstate: the description and the binary disagree") in r.stderr, r.stderr
    r = plant_case("TankStateless")
    assert r.returncode == 2, r.stderr
    assert "needs canGetAndSetFMUstate; this FMU does not declare it" in r.stderr, r.stderr


def test_results_as_a_mat_file_read_by_dymat_equal_the_csv(tmp_path):
    # `--out result.mat`: the layout Modelica tools write (Aclass "Atrajectory 1.1 binTrans",
    # name, description, dataInfo, data_1, data_2), read by DyMat and scipy: the same names and
    # numbers as the CSV, descriptions with their units, a parameter in data_1 and the
    # trajectories in data_2; `--record` chooses the columns.
    import DyMat
    import scipy.io
    tank = c_fmus()["Tank"]
    args = ["simulate", tank, "--stop-time", "20", "--set", "q_in=0.8", "--record", "h,A"]
    run_cli(*args, "--out", str(tmp_path / "r.csv"))
    run_cli(*args, "--out", str(tmp_path / "r.mat"))
    csv = read_csv(tmp_path / "r.csv")
    assert sorted(csv) == ["A", "h", "time"]
    d = DyMat.DyMatFile(str(tmp_path / "r.mat"))
    assert sorted(d.names()) == ["A", "h"]
    assert d.description("h") == "Level [m]"
    assert d.description("A") == "Cross-section [m2]"
    np.testing.assert_array_equal(d.data("h"), csv["h"])
    np.testing.assert_array_equal(d.abscissa("h", valuesOnly=True), csv["time"])
    np.testing.assert_array_equal(d.data("A"), [2.0, 2.0])  # a parameter: first and last
    m = scipy.io.loadmat(str(tmp_path / "r.mat"), chars_as_strings=False)
    assert [''.join(r).rstrip() for r in m["Aclass"]] == ["Atrajectory", "1.1", "", "binTrans"]
    assert m["data_2"].shape == (2, len(csv["time"])) and m["data_1"].shape == (2, 2)
