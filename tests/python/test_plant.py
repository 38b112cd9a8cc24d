"""Inverse simulation of a plant FMU (`"plant": {"fmu": ...}` in a case file): NpsAuv.fmu as a
Model Exchange plant gives the built-in inverse simulation, and a tank written in C by the tests
(tests/c_fmu/tank.c) gives its exact inverse to within the error the loop gain predicts."""

import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import BIN, ROOT, read_csv, run_cli
from test_import import c_fmus


def write_case(path, case):
    path.write_text(json.dumps(case, indent=1))
    return str(path)


def test_npsauv_as_a_plant_gives_the_built_in_inverse_simulation(fmus, tmp_path):
    case = json.loads((ROOT / "examples" / "cases" / "paper-5.2a.json").read_text())
    case["name"] = "npsauv-plant-5.2a"
    case["plant"] = {"fmu": str(Path(fmus["forward"]).resolve()),
                     "limits": {"n": "1500rpm", "delta_r": "20deg", "delta_s": "20deg"}}
    plant_csv, builtin_csv = tmp_path / "plant.csv", tmp_path / "builtin.csv"
    out = run_cli("inverse", write_case(tmp_path / "plant.json", case), "--out", str(plant_csv))
    assert "on plant NpsAuv (model-exchange, 12 states, 6 inputs)" in out, out
    assert "Jacobians by fmi2GetDirectionalDerivative" in out, out
    run_cli("inverse", "paper-5.2a", "-q", "--out", str(builtin_csv))
    plant, builtin = read_csv(plant_csv), read_csv(builtin_csv)
    np.testing.assert_array_equal(plant["time"], builtin["time"])
    compared = 0
    for name, values in plant.items():
        if name == "time":
            continue
        ref = builtin[name]
        span = max(np.ptp(ref), 1e-300)
        assert np.max(np.abs(values - ref)) <= 1e-9 * span, name
        compared += 1
    # The 12 states, the 6 inputs and each loop's reference and error.
    assert compared == 12 + 6 + 2 * 3


def tank_case(tank, gain):
    return {
        "name": f"tank-fill-{gain}",
        "plant": {"fmu": tank},
        "stop_time": 60,
        "loops": [{"output": "h", "actuator": "q_in", "gain": gain,
                   "reference": [{"kind": "constant", "value": 1},
                                 {"kind": "smooth_step", "start": 5, "size": 1,
                                  "duration": 40}]}],
    }


def test_a_foreign_tank_gives_its_exact_inverse_to_the_error_the_gain_predicts(tmp_path):
    tank = c_fmus()["Tank"]
    a, c = 2.0, 0.5  # the tank's A and c (their start values)

    def h_ref(t):
        s = np.clip((t - 5) / 40, 0, 1)
        return 1 + 6 * s**5 - 15 * s**4 + 10 * s**3

    def exact(t):  # q_in = A h_ref' + c sqrt(h_ref)
        s = np.clip((t - 5) / 40, 0, 1)
        return a * (30 * s**4 - 60 * s**3 + 30 * s**2) / 40 + c * np.sqrt(h_ref(t))

    worst = {}
    for gain in [100, 400]:
        out = tmp_path / f"tank{gain}.csv"
        run_cli("inverse", write_case(tmp_path / f"tank{gain}.json", tank_case(tank, gain)),
                "-q", "--out", str(out))
        r = read_csv(out)
        t, q = r["time"], r["q_in"]
        q_star = exact(t)
        # To first order in 1/K: e = h_ref - h = q*/K, and A h' + c sqrt(h) = q gives
        # q - q* = -A e' - c e / (2 sqrt(h_ref)) = -(A q*' + c q* / (2 sqrt(h_ref))) / K.
        dq = np.gradient(q_star, t)
        predicted = -(a * dq + c * q_star / (2 * np.sqrt(h_ref(t)))) / gain
        err = q - q_star
        late = t > 0.5  # after the start's transient (the loop's time constant A/K <= 0.02 s)
        assert np.max(np.abs(err - predicted)[late]) < 0.05 * np.max(np.abs(predicted)), gain
        worst[gain] = np.max(np.abs(err))
    # First order in 1/K: four times the gain, a quarter of the error.
    assert 3.6 < worst[100] / worst[400] < 4.4, worst
    assert 1.5e-3 < worst[100] < 1.9e-3, worst


def test_a_co_simulation_tank_lags_by_the_hold_and_the_predictor_corrector_removes_most(tmp_path):
    # A Co-Simulation plant integrates itself: the loop law u = u0 + K e is sampled at each
    # step H and held. Continuous-loop error (u0 = 0.5, the inflow the tank starts steady at):
    # e = (q* - u0)/K, q - q* = -(A q*' + c e / (2 sqrt(h_ref))) = `loop` below. The hold makes
    # u_k the step's average requirement, that of t_k + H/2: q_k - q*(t_k) = loop + s q*' with
    # s = H/2. The predictor-corrector applies (u_k + u_pred)/2; u_pred comes from a step under
    # u_k alone, too early by (lambda H/2) of the step's change (lambda = K/A + c/(2 A sqrt h)),
    # which leaves s = H/2 - H/(2 (1 - lambda H/2)): -H/6 at lambda H = 0.5.
    tank = c_fmus()["Tank"]
    a, c, gain, u0, step = 2.0, 0.5, 100.0, 0.5, 0.01

    def h_ref(t):
        s = np.clip((t - 5) / 40, 0, 1)
        return 1 + 6 * s**5 - 15 * s**4 + 10 * s**3

    def exact(t):
        s = np.clip((t - 5) / 40, 0, 1)
        return a * (30 * s**4 - 60 * s**3 + 30 * s**2) / 40 + c * np.sqrt(h_ref(t))

    lam_h = (gain / a + c / (2 * a * 1.5**0.5)) * step  # at mid-manoeuvre
    shifts = {"sampled": step / 2, "predictor-corrector": step / 2 - step / (2 * (1 - lam_h / 2))}
    for scheme, shift in shifts.items():
        case = tank_case(tank, gain)
        case["plant"].update(kind="co-simulation", scheme=scheme)
        out = tmp_path / f"{scheme}.csv"
        text = run_cli("inverse", write_case(tmp_path / f"{scheme}.json", case), "--out", str(out))
        assert "on plant Tank (co-simulation, 1 outputs, 1 inputs)" in text, text
        assert f"({scheme} scheme)" in text, text
        r = read_csv(out)
        t, q = r["time"], r["q_in"]
        q_star = exact(t)
        dq = np.gradient(q_star, t)
        loop = -(a * dq + c * (q_star - u0) / (2 * np.sqrt(h_ref(t)))) / gain
        late = t > 0.5
        res, d = (q - q_star - loop)[late], dq[late]
        fitted = (res @ d) / (d @ d)
        assert abs(fitted - shift) < 0.15 * step, (scheme, fitted / step, shift / step)
        # What is left is a tenth of the hold's lag or less (second order in H).
        assert np.max(np.abs(res - shift * d)) < 0.1 * np.max(np.abs(step / 2 * d)), scheme
        # The replay on a fresh instance with the applied inputs gives the run again.
        assert "replay held over 0.1 s" in text
    # Without fmi2GetFMUstate there is no predictor-corrector (nor a loop sign without "sign").
    osc = c_fmus()["Oscillator"]
    case = tank_case(osc, 1.0)
    case["loops"][0].update(output="x", actuator="u")
    case["plant"].update(kind="co-simulation", scheme="predictor-corrector")
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "osc.json", case)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "needs canGetAndSetFMUstate" in r.stderr, (r.returncode, r.stderr)
    case["plant"]["scheme"] = "sampled"
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "osc2.json", case)],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "give the loop's \"sign\"" in r.stderr, (r.returncode, r.stderr)


def test_plant_case_errors_name_the_plant_s_variables(fmus, tmp_path):
    tank = c_fmus()["Tank"]
    case = tank_case(tank, 100)
    case["loops"][0]["output"] = "level"
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "a.json", case)],
                       capture_output=True, text=True)
    assert r.returncode == 2, r.returncode
    assert "plant Tank: no state 'level'; its states: h" in r.stderr, r.stderr
    case = tank_case(tank, 100)
    case["plant"]["kind"] = "cosim"
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "b.json", case)],
                       capture_output=True, text=True)
    assert r.returncode == 2, r.returncode
    assert "plant kind 'cosim': expected model-exchange or co-simulation" in r.stderr, r.stderr
    case = tank_case(str(Path(fmus["inverse"]).resolve()), 100)
    case["plant"]["kind"] = "model-exchange"
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "c.json", case)],
                       capture_output=True, text=True)
    assert r.returncode == 2, r.returncode
    assert "NpsAuvInverse offers no Model Exchange" in r.stderr, r.stderr


def test_a_sweep_of_a_plant_case_finds_the_tank_s_gain_limit(tmp_path):
    # Gains either side of the largest stable gain for RK4 at 0.01 s, K_max = A (278.53 -
    # c / (2 A sqrt h0)) ~ A 278.4, for two cross-sections A (a plant parameter by name): the
    # points beyond it diverge, the others give the single runs' figures.
    case = write_case(tmp_path / "t.json", tank_case(c_fmus()["Tank"], 100))
    out = tmp_path / "sweep.csv"
    text = run_cli("sweep", case, "--vary", "loop1_gain=250:310:2", "--vary", "A=1:1.1:2",
                   "--out", str(out))
    assert "4 manoeuvres" in text, text
    r = read_csv(out)
    for gain, a, diverged in zip(r["loop1_gain"], r["A"], r["diverged"]):
        assert diverged == (1.0 if gain > a * 278.4 else 0.0), (gain, a, diverged)
    single = tmp_path / "single.json"
    run_cli("inverse", case, "-q", "--set", "loop1_gain=250", "--set", "A=1.1",
            "--summary", str(single))
    s = json.loads(single.read_text())
    row = [i for i, (g, a) in enumerate(zip(r["loop1_gain"], r["A"])) if g == 250 and a == 1.1][0]
    assert r["q_in_max_abs"][row] == pytest.approx(s["actuators"]["q_in"]["max"], rel=1e-12)
    assert r["loop1_max_error"][row] == pytest.approx(s["loops"]["loop1"]["max_error"], rel=1e-12)


def test_commands_that_do_not_run_plants_yet_say_so(tmp_path):
    cs = tank_case(c_fmus()["Tank"], 100)
    cs["plant"]["kind"] = "co-simulation"
    r = subprocess.run([str(BIN), "export", "--case", write_case(tmp_path / "cs.json", cs),
                        "--out", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 2, r.returncode
    assert "inverse FMUs of co-simulation plants are not exported" in r.stderr, r.stderr


def test_the_plant_inverse_fmu_as_fmi3_is_valid_and_equals_the_fmi2_one(tmp_path):
    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu

    case = write_case(tmp_path / "tank.json", tank_case(c_fmus()["Tank"], 100))
    res = {}
    for version in ["2", "3"]:
        out = tmp_path / f"fmu{version}"
        run_cli("export", "--fmi", version, "--host-only", "--case", case, "--out", str(out))
        fmu = str(out / "TankInverse-tank-fill-100.fmu")
        assert validate_fmu(fmu) == [], version
        res[version] = simulate_fmu(fmu, output_interval=0.1)
    for name in ["q_in", "h", "loop1_reference", "loop1_error"]:
        assert np.array_equal(res["2"][name], res["3"][name]), name


def test_the_inverse_fmu_of_the_tank_is_valid_and_equals_the_cli(tmp_path):
    # `invsim export --case` on a plant case: TankInverse.fmu carries Tank.fmu and the case in
    # its resources and runs the same inverse simulation in any master.
    from fmpy import read_model_description, simulate_fmu
    from fmpy.validation import validate_fmu
    from conftest import start_values
    from conftest import CHECKER, CHECKER_RUNS

    case = write_case(tmp_path / "tank.json", tank_case(c_fmus()["Tank"], 100))
    out = run_cli("export", "--case", case, "--out", str(tmp_path / "fmu"))
    fmu = str(tmp_path / "fmu" / "TankInverse-tank-fill-100.fmu")
    assert "TankInverse for case tank-fill-100" in out, out
    assert validate_fmu(fmu) == []
    md = read_model_description(fmu)
    names = [v.name for v in md.modelVariables]
    assert names[:6] == ["q_in", "h", "loop1_reference", "loop1_error", "loop1_max_error",
                         "q_in_at_limit"], names
    refs = {}
    for gain, starts in [(100, {}), (100, start_values(md)), (400, {"loop1_gain": 400.0})]:
        cli = tmp_path / f"cli{gain}.csv"
        run_cli("inverse", case, "-q", "--set", f"loop1_gain={gain}", "--out", str(cli))
        ref = refs[gain] = read_csv(cli)
        res = simulate_fmu(fmu, output_interval=0.1, start_values=starts)
        np.testing.assert_allclose(res["time"], ref["time"], rtol=0, atol=1e-12)
        for name in ["q_in", "h", "loop1_reference", "loop1_error"]:
            span = np.ptp(ref[name])
            assert np.max(np.abs(res[name] - ref[name])) <= 1e-9 * span, (gain, name)
    # FMU state: serialised at 30 s, the second half run twice gives the same bits (the plant
    # instance inside holds no state of its own between evaluations).
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, str(tmp_path / "x")),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="t")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    vq = next(v.valueReference for v in md.modelVariables if v.name == "q_in")
    t = 0.0
    while t < 30.0 - 1e-9:
        slave.doStep(t, 0.5)
        t += 0.5
    state = slave.getFMUstate()
    blob = slave.serializeFMUstate(state)
    slave.freeFMUstate(state)
    runs = []
    for _ in range(2):
        # A state holds the plant instance too: each is freed, or its unpacked plant FMU
        # outlives the run.
        restored = slave.deSerializeFMUstate(blob)
        slave.setFMUstate(restored)
        slave.freeFMUstate(restored)
        tt = 30.0
        while tt < 60.0 - 1e-9:
            slave.doStep(tt, 0.5)
            tt += 0.5
        runs.append(slave.getReal([vq])[0])
    slave.terminate()
    slave.freeInstance()
    assert runs[0] == runs[1], runs
    assert abs(runs[0] - refs[100]["q_in"][-1]) < 1e-9 * np.ptp(refs[100]["q_in"]), runs
    if not CHECKER_RUNS:
        pytest.skip(f"the vendored FMU Compliance Checker runs on x86_64 Linux only ({CHECKER})")
    log = tmp_path / "check.txt"
    r = subprocess.run([str(CHECKER), "-k", "cs", "-l", "3", "-e", str(log),
                        "-o", str(tmp_path / "check.csv"), fmu],
                       capture_output=True, text=True, cwd=tmp_path, timeout=600)
    text = log.read_text()
    assert r.returncode == 0, text[-3000:]
    assert "0 warning(s) and error(s)" in text and "0 Error(s)" in text, text[-3000:]


def test_analyse_predicts_the_tank_s_gain_limit_on_both_sides(tmp_path):
    # The closed loop A h' = K (h_ref - h) - c sqrt(h) has one eigenvalue,
    # -(K/A + c / (2 A sqrt(h0))) at the trim level h0 (K (1 - h0) = c sqrt(h0)); RK4 at
    # h = 0.01 s is stable up to |lambda h| = 2.7853: K_max = A (278.53 - c / (2 A sqrt(h0))).
    tank = c_fmus()["Tank"]
    a, c, k = 2.0, 0.5, 100.0
    case = write_case(tmp_path / "t.json", tank_case(tank, k))
    an = json.loads(run_cli("analyse", case, "--json"))
    h0 = 1.0
    for _ in range(50):
        h0 = 1 - c * math.sqrt(h0) / k
    lam = -(k / a + c / (2 * a * math.sqrt(h0)))
    fastest = min(an["eigenvalues"], key=lambda e: e[0])
    assert abs(fastest[0] - lam) < 1e-6 * abs(lam) and fastest[1] == 0.0, (fastest, lam)
    k_max = an["max_stable_gain"]["loop1"]
    assert abs(k_max - a * (2.785293563405282 / 0.01 - c / (2 * a * math.sqrt(h0)))) < 0.5, k_max
    # And the nonlinear runs agree: 0.97 K_max runs, 1.04 K_max diverges.
    for gain, ok in [(0.97 * k_max, True), (1.04 * k_max, False)]:
        r = subprocess.run([str(BIN), "inverse", case, "-q", "--set", f"loop1_gain={gain}"],
                           capture_output=True, text=True)
        assert r.returncode == (0 if ok else 2), (gain, r.returncode, r.stderr)
        if not ok:
            assert "the closed loop became unstable" in r.stderr, r.stderr


def recharge_case(fmu, gain=40):
    """y = 2 x of tests/c_fmu/recharge.c (an output, not its state) brought from 2 to 1 by the
    inflow u, through the plant's time event at 2.5 s (its discharge rate doubles there)."""
    return {
        "name": "recharge-down",
        "plant": {"fmu": fmu},
        "stop_time": 5, "step": 0.01, "interval": 0.01,
        "loops": [{"output": "y", "actuator": "u", "gain": gain,
                   "reference": [{"kind": "constant", "value": 2},
                                 {"kind": "smooth_step", "start": 0.5, "size": -1,
                                  "duration": 1.5}]}],
    }


def test_a_plant_with_events_and_an_output_loop_replays_through_fmpy(tmp_path):
    from fmpy import simulate_fmu
    fmu = c_fmus()["Recharge"]
    gain = 40
    out = tmp_path / "inv.csv"
    msg = run_cli("inverse", write_case(tmp_path / "r.json", recharge_case(fmu, gain)),
                  "--out", str(out))
    assert "model-exchange, stepped across its events" in msg, msg
    inv = read_csv(out)
    t, u = inv["time"], inv["u"]
    # The time event doubles the discharge rate k: the inflow that holds y at r = 1 goes from
    # k r / 2 = 0.5 to 1, less the proportional law's share (u = K e, y = r - e, so that in the
    # steady state u = (k r / 2) / (1 + k / (2 K))).
    steady = lambda k: (k / 2) / (1 + k / (2 * gain))
    before, after = u[(t > 2.3) & (t < 2.5)], u[(t > 2.8) & (t < 3.0)]
    assert np.all(np.abs(before - steady(1)) < 1e-3), (before, steady(1))
    assert np.all(np.abs(after - steady(2)) < 1e-3), (after, steady(2))
    # Replayed through the plant FMU by fmpy (its own Model Exchange integration and event
    # handling), the inflow held over each step as the inverse applied it:
    times = np.repeat(t, 2)[1:]
    values = np.repeat(u, 2)[:-1]
    sig = np.array(list(zip(times, values)), dtype=[("time", float), ("u", float)])
    r = simulate_fmu(fmu, fmi_type="ModelExchange", stop_time=5.0, output_interval=0.01,
                     input=sig, output=["y", "count"], relative_tolerance=1e-8)
    y = np.interp(t, r["time"], r["y"])
    ref = inv["loop1_reference"]
    # The replay equals the inverse's own output ...
    assert np.max(np.abs(y - inv["y"])) < 2e-4, np.max(np.abs(y - inv["y"]))
    # ... and follows the reference to the error the proportional law allows: |e| <= max|u| / K.
    bound = np.max(np.abs(u)) / gain
    assert np.max(np.abs(y - ref)) <= 1.2 * bound, (np.max(np.abs(y - ref)), bound)
    assert r["count"][-1] == 0, "no recharge on this path (x stays above low = 0.3)"


def test_params_lists_a_plant_case_s_settings(tmp_path):
    # `invsim params --case` on a plant case: its inverse FMU's own table (the plant's loop).
    case = write_case(tmp_path / "tank.json", tank_case(c_fmus()["Tank"], 100))
    out = run_cli("params", "--case", case)
    assert "loop1_gain" in out and "initial_h" in out, out
    assert "not exported yet" not in out


def test_a_plant_that_saturates_its_input_inside_gets_a_no_authority_warning(tmp_path):
    # The tank's valve passes at most q_valve: at 0.6 m3/s the fill needs more from about 17 s,
    # the inflow past it moves nothing (1 and 50 m3/s give the same response) and the command
    # runs away. The run ends with the level off its reference and says why, on the console and
    # in the summary; with the valve wide open (its default) nothing is said.
    case = tank_case(c_fmus()["Tank"], 100)
    case["plant"]["limits"] = {"q_in": 1000}
    quiet = tmp_path / "quiet.json"
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "open.json", case),
                        "--summary", str(quiet)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "authority" not in r.stdout, r.stdout
    assert not json.loads(quiet.read_text())["warnings"]
    case["parameters"] = {"q_valve": 0.6}
    summary = tmp_path / "s.json"
    r = subprocess.run([str(BIN), "inverse", write_case(tmp_path / "valve.json", case),
                        "--summary", str(summary)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    line = [w for w in r.stdout.splitlines() if "authority" in w]
    assert len(line) == 1 and line[0].startswith("  warning: loop 1 (h -> q_in) has no authority from"), r.stdout
    assert "did not move h at all" in line[0], line[0]
    start = float(line[0].split(" from ")[1].split(" s ")[0])
    assert 10.0 < start < 25.0, line[0]
    s = json.loads(summary.read_text())
    assert any("no authority" in w for w in s["warnings"]), s["warnings"]
    assert s["loops"]["loop1"]["max_error"] > 0.3
