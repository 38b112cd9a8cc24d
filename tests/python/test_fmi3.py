"""The FMI 3.0 FMUs (`invsim export --fmi 3`): fmpy validate, every paper case through fmpy's
FMI 3 master bit for bit equal to the FMI 2 FMU, the chain inverse -> forward with intermediate
update, NpsAuv FMI 3 Model Exchange under CVode against FMI 2, the arrays, early return, FMU
state and adjoint derivatives; invsim's importer on FMI 3 FMUs, ours and one built by
pythonfmu3."""

import json
import math
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

from conftest import BIN, CASES, FMU_DIR, ROOT, read_csv, run_cli

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
STATES = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]


class Fmu3Paths(dict):
    """FMI 3 FMU paths by kind or case (exported into `folder` when first asked for)."""

    def __init__(self, folder, paths):
        super().__init__(paths)
        self.folder = folder

    def __missing__(self, case):
        path = self.folder / f"NpsAuvInverse-{case}.fmu"
        if not path.exists():
            subprocess.run([str(BIN), "export", "--fmi", "3", "--host-only", "--case", case,
                            "--out", str(self.folder)], check=True, capture_output=True)
        self[case] = str(path)
        return self[case]


@pytest.fixture(scope="module")
def fmus3(tmp_path_factory):
    # Fresh, in a folder of this run's own: an FMU holds a copy of the library it was exported with.
    folder = tmp_path_factory.mktemp("fmu3")
    subprocess.run([str(BIN), "export", "--fmi", "3", "--host-only", "--out", str(folder)],
                   check=True, capture_output=True)
    return Fmu3Paths(folder, {"inverse": str(folder / "NpsAuvInverse.fmu"),
                              "forward": str(folder / "NpsAuv.fmu"),
                              "remus-inverse": str(folder / "Remus100Inverse.fmu")})


class Slave3:
    """An fmpy FMU3Slave by name, with an optional intermediate-update callback."""

    def __init__(self, path, name, intermediate=None, early_return=False):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(intermediateUpdate=intermediate, earlyReturnAllowed=early_return)

    def start(self, values=None):
        self.fmu.enterInitializationMode(startTime=0.0)
        for name, v in (values or {}).items():
            self.fmu.setFloat64([self.vr[name]], [float(v)])
        self.fmu.exitInitializationMode()

    def get(self, names):
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def test_fmpy_validate_finds_no_problem(fmus3):
    paths = [fmus3["forward"], fmus3["inverse"], fmus3["paper-5.2a"]]
    for p in paths:
        assert validate_fmu(p) == [], p
        md = read_model_description(p)
        assert md.fmiVersion == "3.0"
    # The instantiation token is the FMI 2 GUID: one content hash for both descriptions.
    for kind in ["NpsAuv.fmu", "NpsAuvInverse.fmu"]:
        assert (read_model_description(fmus3.folder / kind).instantiationToken
                == read_model_description(FMU_DIR / kind).guid)


@pytest.mark.parametrize("case", CASES)
def test_paper_case_through_fmi3_equals_fmi2_bit_for_bit(fmus, fmus3, case):
    r2 = simulate_fmu(fmus[case], output_interval=0.1)
    r3 = simulate_fmu(fmus3[case], output_interval=0.1,
                      output=list(r2.dtype.names[1:]) + ["actuators", "states"])
    assert len(r2) == len(r3) > 100
    for n in r2.dtype.names:
        a, b = r2[n].astype(float), r3[n].astype(float)
        assert np.array_equal(a, b), (case, n, np.max(np.abs(a - b)))
    # The arrays hold the scalars.
    assert np.array_equal(r3["actuators"], np.column_stack([r3[a] for a in ACTUATORS]))
    assert np.array_equal(r3["states"], np.column_stack([r3[s] for s in STATES]))


def test_remus100_inverse_through_fmi3_equals_fmi2_bit_for_bit(fmus, fmus3):
    assert validate_fmu(fmus3["remus-inverse"]) == []
    r2 = simulate_fmu(fmus["remus-inverse"], output_interval=0.1)
    r3 = simulate_fmu(fmus3["remus-inverse"], output_interval=0.1,
                      output=list(r2.dtype.names[1:]))
    assert len(r2) == len(r3) == 501
    for n in r2.dtype.names:
        a, b = r2[n].astype(float), r3[n].astype(float)
        assert np.array_equal(a, b), (n, np.max(np.abs(a - b)))


def test_intermediate_update_gives_the_forward_model_the_exact_actuator_history(fmus3):
    """5.2a at a 0.1 s communication step: within each step the inverse publishes the actuators
    of every RK4 stage of every internal step, the forward model asks for its inputs at every
    stage, and the master hands them over in order. The forward heading then follows the
    inverse's to rounding (held inputs put it about 0.12 deg off, test_coupling.py)."""
    queue = []
    flags = set()
    finished_times = []
    stage_gap, stage_states = [], []
    # (An exception inside a ctypes callback is printed, not raised: the callbacks record, the
    # test asserts afterwards.)

    def on_inverse(env, t, set_requested, get_allowed, finished, can_return, early, early_t):
        flags.add(("inverse", set_requested, get_allowed, can_return))
        if finished:
            finished_times.append(t)
        queue.append((t, inv.fmu.getFloat64([inv.vr["actuators"]], nValues=6),
                      inv.fmu.getFloat64([inv.vr["states"]], nValues=12)))

    def on_forward(env, t, set_requested, get_allowed, finished, can_return, early, early_t):
        flags.add(("forward", set_requested, get_allowed, can_return))
        t_inv, u, x_inv = queue.pop(0)
        if t_inv != t:
            flags.add(("out of step", t_inv, t))
        # The states each publishes are those of the stage (the forward integrates, the inverse
        # reports its closed loops' stage): they agree stage by stage.
        x_fwd = fwd.fmu.getFloat64([fwd.vr["states"]], nValues=12)
        stage_gap.append(max(abs(a - b) for a, b in zip(x_inv, x_fwd)))
        stage_states.append(x_inv)
        fwd.fmu.setFloat64([fwd.vr["actuators"]], u)

    inv = Slave3(fmus3["paper-5.2a"], "inv", intermediate=on_inverse)
    fwd = Slave3(fmus3["forward"], "fwd", intermediate=on_forward)
    try:
        inv.start()
        fwd.start(dict(zip(STATES, inv.get(STATES))))
        h, t, worst = 0.1, 0.0, 0.0
        for _ in range(600):
            inv.fmu.doStep(t, h)
            fwd.fmu.doStep(t, h)
            assert not queue
            t += h
            a, b = inv.get(["psi"])[0], fwd.get(["psi"])[0]
            worst = max(worst, abs(a - b))
        deg = worst * 180 / math.pi
        print(f"\n5.2a, FMI 3 with intermediate update, 0.1 s steps: largest heading difference "
              f"{deg:.3e} deg over 60 s ({len(finished_times)} internal steps, 4 stages each)")
        assert flags == {("inverse", False, True, False), ("forward", True, True, False)}
        assert len(finished_times) == 6000
        assert deg < 1e-6, deg
        # Stage by stage, the inverse's states are the forward's (to rounding), and within an
        # internal step they move (they are the stage's, not the step's start held).
        assert len(stage_gap) == 4 * 6000
        assert max(stage_gap) < 1e-9, max(stage_gap)
        moved = [max(abs(a - b) for a, b in zip(stage_states[4 * k], stage_states[4 * k + 3]))
                 for k in range(6000)]
        assert min(moved) > 0.0
    finally:
        inv.close()
        fwd.close()


def test_model_exchange_under_cvode_equals_fmi2(fmus, fmus3):
    sig = np.array([(0.0, 140.3, 0.05), (60.0, 140.3, 0.05)],
                   dtype=[("time", float), ("n", float), ("delta_r", float)])
    kw = dict(fmi_type="ModelExchange", stop_time=60.0, input=sig, start_values={"u": 5.0},
              relative_tolerance=1e-8, output_interval=0.5, output=["u", "psi", "y"])
    r2 = simulate_fmu(fmus["forward"], **kw)
    r3 = simulate_fmu(fmus3["forward"], **kw)
    assert len(r2) == len(r3)
    for n in ["u", "psi", "y"]:
        scale = max(1.0, float(np.max(np.abs(r2[n]))))
        d = float(np.max(np.abs(r2[n] - r3[n])))
        print(f"\nME FMI 3 vs FMI 2 under CVode: {n} differs by {d:.2e} (scale {scale:.1f})")
        assert d <= 1e-6 * scale, (n, d)
    assert abs(r3["psi"][-1]) > 0.1  # it turned


def test_model_exchange_states_and_adjoint(fmus3):
    md = read_model_description(fmus3["forward"])
    d = extract(fmus3["forward"])
    try:
        m = FMU3Model(guid=md.guid, unzipDirectory=d,
                      modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
        m.instantiate()
        m.enterInitializationMode()
        vr = {v.name: v.valueReference for v in md.modelVariables}
        m.setFloat64([vr["u"]], [2.0])
        m.exitInitializationMode()
        m.updateDiscreteStates()
        m.enterContinuousTimeMode()
        assert m.getNumberOfContinuousStates() == 12
        ders = [vr[f"der({s})"] for s in STATES]
        knowns = [vr[s] for s in STATES] + [vr[a] for a in ACTUATORS]
        # The full Jacobian by directional derivatives; the adjoint must be its transpose.
        jac = np.array([m.getDirectionalDerivative(ders, knowns, list(e))
                        for e in np.eye(len(knowns))]).T
        seed = np.linspace(0.5, 1.5, 12)
        # (fmpy 0.3.32 sizes the sensitivity by the unknowns unless told.)
        adj = m.getAdjointDerivative(ders, knowns, list(seed), nSensitivity=len(knowns))
        assert np.allclose(adj, jac.T @ seed, rtol=1e-12, atol=1e-12)
        assert np.abs(jac).max() > 0
        m.terminate()
        m.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


def test_fmu_state_serialised_replays_the_second_half(fmus3):
    s = Slave3(fmus3["paper-5.2a"], "state")
    try:
        s.start()
        t = 0.0
        for _ in range(100):
            s.fmu.doStep(t, 0.1)
            t += 0.1
        state = s.fmu.getFMUState()
        blob = s.fmu.serializeFMUState(state)
        s.fmu.freeFMUState(state)
        first = []
        for k in range(50):
            s.fmu.doStep(t + 0.1 * k, 0.1)
            first.append(s.get(["psi", "delta_r"]))
        state = s.fmu.deserializeFMUState(blob)
        s.fmu.setFMUState(state)
        s.fmu.freeFMUState(state)
        again = []
        for k in range(50):
            s.fmu.doStep(t + 0.1 * k, 0.1)
            again.append(s.get(["psi", "delta_r"]))
        assert first == again
    finally:
        s.close()


def test_early_return_where_the_inverse_diverges(fmus3, tmp_path):
    """A gain far beyond the stable one: the inverse diverges inside a step. With early return
    allowed the step stops at the last good internal step, asking to terminate; without, the
    step is discarded whole."""
    def run(early):
        s = Slave3(fmus3["paper-5.2a"], f"early-{early}", early_return=early)
        try:
            s.fmu.enterInitializationMode(startTime=0.0)
            # The heading loop at 10 000: unstable, the inverse diverges at about 15 s (the
            # CLI says so for `--set loop2_gain=1e4`).
            s.fmu.setFloat64([s.vr["loop2_gain"]], [1e4])
            s.fmu.exitInitializationMode()
            t = 0.0
            for _ in range(600):
                try:
                    _, term, early_ret, last = s.fmu.doStep(t, 1.0)
                except Exception as e:
                    return ("discarded", t, str(e))
                if early_ret:
                    return ("early", last, term)
                t += 1.0
            return ("ran", t, None)
        finally:
            s.close()

    kind, last, term = run(True)
    assert kind == "early" and term is True
    assert last > 0 and abs(last * 100 - round(last * 100)) < 1e-6, last  # on the 0.01 s grid
    kind2, t2, _ = run(False)
    assert kind2 == "discarded"
    # The early return stopped inside the step that the other run discards.
    assert t2 < last < t2 + 1.0, (t2, last)
    print(f"\nloop2_gain 1e4, 1 s steps: early return at {last} s; without, the step from {t2} s "
          "is discarded")


# invsim's own importer on FMI 3 FMUs, and on one a third-party tool built.

GUIDANCE = ROOT / "examples" / "guidance"
VENV_BIN = Path(sys.executable).parent
LIBPYTHON = Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("LDLIBRARY")
HOST_ENV = dict(os.environ, LD_PRELOAD=str(LIBPYTHON))


def build(tool, script, out):
    subprocess.run([str(VENV_BIN / tool), "build", "-f", str(script),
                    str(GUIDANCE / "zigzag_reference.py"), "-d", str(out)],
                   check=True, capture_output=True, cwd=out)


def test_invsim_simulate_runs_the_fmi3_inverse_as_the_fmi2_one(fmus, fmus3, tmp_path):
    out2, out3 = tmp_path / "2.csv", tmp_path / "3.csv"
    for path, out in [(fmus["paper-5.2a"], out2), (fmus3["paper-5.2a"], out3)]:
        subprocess.run([str(BIN), "simulate", path, "--out", str(out), "--set",
                        "propulsion=1"], check=True, capture_output=True)
    # The same text, column for column; the FMI 3 CSV has the arrays' elements besides (invsim
    # imports FMI 3 arrays as one column per element), each the text of the scalar it aliases.
    import csv
    rows2 = list(csv.reader(out2.open()))
    rows3 = list(csv.reader(out3.open()))
    h2, h3 = rows2[0], rows3[0]
    arrays = {f"states[{k + 1}]": n for k, n in enumerate(STATES)}
    arrays.update({f"actuators[{k + 1}]": n for k, n in enumerate(ACTUATORS)})
    assert [n for n in h3 if n not in arrays] == h2
    assert set(h3) - set(h2) == set(arrays)
    assert len(rows2) == len(rows3)
    for r2, r3 in zip(rows2[1:], rows3[1:]):
        by3 = dict(zip(h3, r3))
        assert dict(zip(h2, r2)) == {n: by3[n] for n in h2}
        assert all(by3[a] == by3[n] for a, n in arrays.items())
    # A value that is no item of the enumeration: invsim's importer refuses it, naming the items,
    # before the FMU sees it; and the FMU itself refuses it through fmi3SetInt64 (under fmpy).
    r = subprocess.run([str(BIN), "simulate", fmus3["paper-5.2a"], "--set", "propulsion=7"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "propulsion = '7'" in r.stderr and "bilinear (1)" in r.stderr, r.stderr
    md = read_model_description(fmus3["paper-5.2a"])
    vr = next(v.valueReference for v in md.modelVariables if v.name == "propulsion")
    slave = FMU3Slave(guid=md.instantiationToken, unzipDirectory=extract(fmus3["paper-5.2a"],
                      unzipdir=str(tmp_path / "unzipped")),
                      modelIdentifier=md.coSimulation.modelIdentifier)
    slave.instantiate()
    with pytest.raises(Exception, match="fmi3SetInt64"):
        slave.setInt64([vr], [7])
    slave.freeInstance()


def test_a_pythonfmu3_fmu_in_invsim_simulate_and_cosim(fmus, fmus3, tmp_path):
    """ZigZag3 (pythonfmu3, FMI 3) gives what ZigZag (PythonFMU, FMI 2) gives, and the guided
    system of FMI 3 FMUs under invsim cosim equals the FMI 2 system with held inputs (FMI 3 has
    no input derivatives) byte for byte."""
    build("pythonfmu3", GUIDANCE / "zigzag3.py", tmp_path)
    build("pythonfmu", GUIDANCE / "zigzag.py", tmp_path)
    md = read_model_description(tmp_path / "ZigZag3.fmu")
    assert md.fmiVersion == "3.0" and md.generationTool.startswith("PythonFMU3")
    outs = {}
    for name in ["ZigZag", "ZigZag3"]:
        outs[name] = tmp_path / f"{name}.csv"
        subprocess.run([str(BIN), "simulate", str(tmp_path / f"{name}.fmu"), "--stop-time", "60",
                        "--step", "0.5", "--out", str(outs[name])], check=True,
                       capture_output=True, env=HOST_ENV)
    assert outs["ZigZag"].read_bytes() == outs["ZigZag3"].read_bytes()
    system = json.loads((GUIDANCE / "guided.json").read_text())
    results = {}
    for version, guidance, paths, flags in [
            ("2", "ZigZag.fmu", fmus, ["--hold"]), ("3", "ZigZag3.fmu", fmus3, [])]:
        s = json.loads(json.dumps(system))
        fmu = {"guidance": str(tmp_path / guidance), "inverse": paths["paper-5.2a-guided"],
               "forward": paths["forward"]}
        for c in s["components"]:
            c["fmu"] = fmu[c["name"]]
        path = tmp_path / f"guided{version}.json"
        path.write_text(json.dumps(s))
        results[version] = tmp_path / f"o{version}.csv"
        subprocess.run([str(BIN), "cosim", str(path), "--out", str(results[version]),
                        "--outputs", "inverse.psi,forward.psi,inverse.delta_r,guidance.psi",
                        *flags], check=True, capture_output=True, env=HOST_ENV)
    assert results["2"].read_bytes() == results["3"].read_bytes()
    r = read_csv(results["3"])
    assert np.max(np.abs(r["inverse.delta_r"])) * 180 / math.pi == pytest.approx(20.0, abs=1e-6)
    # --intermediate: invsim's master relays the inverse's actuators of every RK4 stage into
    # the forward model inside each 0.1 s step: the forward heading follows to rounding.
    path3 = tmp_path / "guided3.json"
    relayed = tmp_path / "relayed.csv"
    run = subprocess.run([str(BIN), "cosim", str(path3), "--intermediate", "--out", str(relayed),
                          "--outputs", "inverse.psi,forward.psi"], check=True,
                         capture_output=True, text=True, env=HOST_ENV)
    assert "inverse -> forward: 6 values relayed" in run.stderr, run.stderr
    q = read_csv(relayed)
    deg = 180 / math.pi
    held = np.max(np.abs(r["forward.psi"] - r["inverse.psi"])) * deg
    exact = np.max(np.abs(q["forward.psi"] - q["inverse.psi"])) * deg
    print(f"\nguided zig-zag, 0.1 s steps, FMI 3 under invsim cosim: largest heading difference "
          f"{held:.3f} deg held, {exact:.1e} deg with --intermediate")
    assert exact < 1e-9 and held > 0.1, (exact, held)
    # A forward model on another internal step asks at other times: refused, not mixed up.
    s = json.loads(path3.read_text())
    for c in s["components"]:
        if c["name"] == "forward":
            c.setdefault("parameters", {})["step"] = 0.005
    other = tmp_path / "other.json"
    other.write_text(json.dumps(s))
    bad = subprocess.run([str(BIN), "cosim", str(other), "--intermediate", "--stop-time", "1"],
                         capture_output=True, text=True, env=HOST_ENV)
    assert bad.returncode != 0 and "went out of step" in bad.stderr, bad.stderr


def test_npsauv_fmi3_as_a_model_exchange_plant_gives_the_built_in_inverse(fmus3, tmp_path):
    """The FMI 3 NpsAuv through invsim's FMI 3 Model Exchange import (fmi3InstantiateModelExchange,
    fmi3GetDirectionalDerivative for the Jacobians) gives `invsim inverse paper-5.2a`, as the
    FMI 2 one does (test_plant.py)."""
    case = json.loads((ROOT / "examples" / "cases" / "paper-5.2a.json").read_text())
    case["name"] = "npsauv3-plant-5.2a"
    case["plant"] = {"fmu": str(Path(fmus3["forward"]).resolve()),
                     "limits": {"n": "1500rpm", "delta_r": "20deg", "delta_s": "20deg"}}
    path = tmp_path / "plant3.json"
    path.write_text(json.dumps(case))
    plant_csv, builtin_csv = tmp_path / "plant.csv", tmp_path / "builtin.csv"
    out = run_cli("inverse", str(path), "--out", str(plant_csv))
    assert "on plant NpsAuv (model-exchange, 12 states, 6 inputs)" in out, out
    assert "Jacobians by fmi3GetDirectionalDerivative" in out, out
    run_cli("inverse", "paper-5.2a", "-q", "--out", str(builtin_csv))
    plant, builtin = read_csv(plant_csv), read_csv(builtin_csv)
    np.testing.assert_array_equal(plant["time"], builtin["time"])
    for name, values in plant.items():
        ref = builtin[name]
        span = max(np.ptp(ref), 1e-300)
        assert np.max(np.abs(values - ref)) <= 1e-9 * span, name
    assert len(plant) == 1 + 12 + 6 + 2 * 3


def test_npsauv_fmi3_as_a_co_simulation_plant_equals_the_fmi2_one(fmus, fmus3, tmp_path):
    """The FMI 3 NpsAuv as a Co-Simulation plant (sampled scheme, the speed loop) gives the FMI 2
    one's result byte for byte: the same outputs (its `states` array left out, as it aliases the
    scalar states) and inputs (`actuators` likewise)."""
    case = json.loads((ROOT / "examples" / "cases" / "paper-5.2a.json").read_text())
    case["loops"] = [dict(case["loops"][0], gain=20, sign=1)]
    outs = {}
    for version, fmu in [(2, fmus["forward"]), (3, fmus3["forward"])]:
        case["name"] = "speed-plant"
        case["plant"] = {"fmu": str(Path(fmu).resolve()), "kind": "co-simulation",
                         "limits": {"n": "1500rpm"}}
        path = tmp_path / f"plant{version}.json"
        path.write_text(json.dumps(case))
        outs[version] = tmp_path / f"plant{version}.csv"
        text = run_cli("inverse", str(path), "--out", str(outs[version]))
        assert "on plant NpsAuv (co-simulation, 15 outputs, 6 inputs)" in text, text
    assert outs[2].read_bytes() == outs[3].read_bytes()
