"""A system co-simulation with a component built by a third-party tool: a zig-zag heading guidance
FMU made by PythonFMU (examples/guidance/zigzag.py) drives NpsAuvInverse (case
paper-5.2a-guided, heading reference from outside), whose actuators drive NpsAuv, under
`invsim cosim`. The master exchanges in direct-feedthrough order (the inverse's rudder depends on
its reference input, ModelStructure says so), so the forward model gets the rudder of this
step's reference; the result must stay near the CLI's own replay of the same manoeuvre and equal
a Gauss-Seidel loop written here in fmpy. An algebraic loop of two PythonFMU gains is refused by
name and runs with --jacobi."""

import json
import math
import os
import subprocess
import sysconfig
from pathlib import Path

import numpy as np
import pytest

from conftest import BIN, ROOT, Slave, read_csv, surge_trim

ACTUATORS = ["delta_r", "delta_s", "delta_bp", "delta_bs", "n", "B"]
GUIDANCE = ROOT / "examples" / "guidance"
VENV_BIN = Path(os.sys.executable).parent
LIBPYTHON = Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("LDLIBRARY")
# A PythonFMU binary needs libpython in the host process (its own message says so otherwise).
HOST_ENV = dict(os.environ, LD_PRELOAD=str(LIBPYTHON))


def build_pythonfmu(script, out, *project, tool="pythonfmu"):
    subprocess.run([str(VENV_BIN / tool), "build", "-f", str(script), *map(str, project),
                    "-d", str(out)], check=True, capture_output=True, cwd=out)


@pytest.fixture(scope="module")
def system(fmus, tmp_path_factory):
    """The guided system file, beside the FMUs it names (absolute paths)."""
    d = tmp_path_factory.mktemp("guided")
    build_pythonfmu(GUIDANCE / "zigzag.py", d, GUIDANCE / "zigzag_reference.py")
    sysj = json.loads((GUIDANCE / "guided.json").read_text())
    paths = {"guidance": d / "ZigZag.fmu", "inverse": Path(fmus["paper-5.2a-guided"]),
             "forward": Path(fmus["forward"])}
    for c in sysj["components"]:
        c["fmu"] = str(paths[c["name"]])
    path = d / "guided.json"
    path.write_text(json.dumps(sysj))
    return path, sysj


def cosim(path, out, *flags, env=HOST_ENV):
    return subprocess.run([str(BIN), "cosim", str(path), "--out", str(out),
                           "--outputs", "inverse.psi,forward.psi,inverse.delta_r,guidance.psi",
                           *flags], check=True, capture_output=True, text=True, env=env)


def cli_replay_deviation(h, folder):
    """The CLI's own inverse run of the same zig-zag, replayed with inputs held over h [rad]."""
    summary = folder / f"zigzag-{h}.json"
    subprocess.run([str(BIN), "inverse", str(GUIDANCE / "zigzag-case.json"), "--interval",
                    str(h), "--summary", str(summary), "-q"], check=True)
    s = json.loads(summary.read_text())
    return s["replay_interval"]["loop2"]["max_vs_inverse"]


@pytest.mark.parametrize("h", [0.01, 0.1])
def test_guided_chain_follows_the_inverse_as_closely_as_the_cli_replay(system, tmp_path, h):
    path, _ = system
    deg = 180 / math.pi
    errors = {}
    for label, flags in [("feedthrough order", []), ("feedthrough order, held", ["--hold"]),
                         ("jacobi", ["--jacobi"]), ("jacobi, held", ["--jacobi", "--hold"]),
                         ("feedthrough order, no extrapolation", ["--no-extrapolate"])]:
        out = tmp_path / "o.csv"
        cosim(path, out, "--step", str(h), *flags)
        r = read_csv(out)
        errors[label] = np.max(np.abs(r["forward.psi"] - r["inverse.psi"])) * deg
        if label == "feedthrough order":
            # The zig-zag drives the rudder to its 20 deg limit.
            assert np.max(np.abs(r["inverse.delta_r"])) * deg == pytest.approx(20.0, abs=1e-6)
            assert np.max(r["guidance.psi"]) * deg == pytest.approx(20.0, abs=1e-6)
    replay = cli_replay_deviation(h, tmp_path) * deg
    print(f"\nh = {h} s: " + ", ".join(f"{k} {v:.4f} deg" for k, v in errors.items())
          + f"; CLI replay {replay:.4f} deg")
    assert errors["feedthrough order"] <= 1.5 * replay, (errors, replay)
    # Held by the master (no derivatives), the reference is ramped by the FMU itself at the slope
    # from its last sample: either exchange then stays as close as the CLI's held replay. (Before
    # the FMU did so, the held staircase made the Jacobi exchange 1.3 times worse.)
    assert errors["jacobi, held"] <= 1.5 * replay and errors["feedthrough order, held"] <= 1.5 * replay, errors


def test_a_held_reference_staircase_is_not_taken_for_an_instability(system, tmp_path):
    # Held over 0.02 s (two internal steps), the reference steps at every point and the rudder
    # jumps and eases back: a sign flip of its change every internal step, which the
    # divergence watch once took for a numerical oscillation (the step was discarded at 5.86 s).
    path, _ = system
    r = cosim(path, tmp_path / "o.csv", "--step", "0.02", "--hold", "--stop-time", "10")
    assert "10 rows" not in r.stdout and "501 rows" in r.stdout, r.stdout


def test_guided_chain_equals_a_gauss_seidel_loop_in_fmpy(system, tmp_path):
    path, sysj = system
    h, stop = 0.1, 60.0
    out = tmp_path / "o.csv"
    cosim(path, out, "--step", str(h))
    mine = read_csv(out)
    paths = {c["name"]: c["fmu"] for c in sysj["components"]}
    g = Slave(paths["guidance"], "guidance")
    inv = Slave(paths["inverse"], "inverse")
    fwd = Slave(paths["forward"], "forward")
    try:
        for s in (g, inv, fwd):
            s.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        fwd.set({"u": surge_trim(3.0)})
        for s in (g, inv, fwd):
            s.fmu.enterInitializationMode()
        ref_vr = inv.vr["loop2_reference_input"]
        avr = [inv.vr[a] for a in ACTUATORS]
        fvr = [fwd.vr[a] for a in ACTUATORS]

        def exchange(t, derivatives, last):
            # guidance -> inverse first (the rudder depends on the reference), then
            # inverse -> forward: Gauss-Seidel over the feedthrough.
            ref = g.get(["psi"])[0]
            inv.fmu.setReal([ref_vr], [ref])
            if derivatives and last is not None:
                inv.fmu.setRealInputDerivatives([ref_vr], [1], [(ref - last[1]) / (t - last[0])])
            u = inv.fmu.getReal(avr)
            fwd.fmu.setReal(fvr, u)
            if derivatives:
                fwd.fmu.setRealInputDerivatives(fvr, [1] * 6,
                                                inv.fmu.getRealOutputDerivatives(avr, [1] * 6))
            return (t, ref)

        last = exchange(0.0, False, None)
        for s in (g, inv, fwd):
            s.fmu.exitInitializationMode()
        rows = []
        n = int(round(stop / h))
        for k in range(n):
            t = k * h
            last = exchange(t, True, last if k > 0 else None)
            rows.append(inv.get(["psi", "delta_r"]) + fwd.get(["psi"]))
            for s in (g, inv, fwd):
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        exchange(stop, False, None)
        rows.append(inv.get(["psi", "delta_r"]) + fwd.get(["psi"]))
        ref = np.array(rows)
    finally:
        for s in (g, inv, fwd):
            s.free()
    for i, name in enumerate(["inverse.psi", "inverse.delta_r", "forward.psi"]):
        err = np.max(np.abs(mine[name] - ref[:, i]))
        assert err <= 1e-9 * max(np.max(np.abs(ref[:, i])), 1e-3), (name, err)


GAIN = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class {name}(Fmi2Slave):
    """y = k u, an output that depends directly on the input (no dependencies declared)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.k = 0.5
        self.u = 1.0
        self.y = 0.5
        self.register_variable(Real("k", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable))
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.y = self.k * self.u + 0.1
        return True
'''


def test_an_algebraic_loop_is_refused_by_name_and_runs_with_jacobi(tmp_path):
    for name in ["GainA", "GainB"]:
        script = tmp_path / f"{name.lower()}.py"
        script.write_text(GAIN.format(name=name))
        build_pythonfmu(script, tmp_path)
    sysj = {"components": [{"name": "a", "fmu": "GainA.fmu"}, {"name": "b", "fmu": "GainB.fmu"}],
            "connections": ["a.y -> b.u", "b.y -> a.u"], "stop": 1.0, "step": 0.1}
    path = tmp_path / "loop.json"
    path.write_text(json.dumps(sysj))
    out = tmp_path / "o.csv"
    bad = subprocess.run([str(BIN), "cosim", str(path), "--out", str(out)],
                         capture_output=True, text=True, env=HOST_ENV)
    assert bad.returncode != 0
    assert "algebraic loop" in bad.stderr and "--jacobi" in bad.stderr, bad.stderr
    # The loop, named variable by variable, from wherever it starts.
    loop = bad.stderr.split("algebraic loop: ")[1].split(":")[0].split(" -> ")
    assert loop[0] == loop[-1], bad.stderr
    expected = ["a.y", "b.u", "b.y", "a.u"]
    k = expected.index(loop[0])
    assert loop[:-1] == expected[k:] + expected[:k], bad.stderr
    assert not out.exists()
    cosim_ok = subprocess.run([str(BIN), "cosim", str(path), "--jacobi", "--out", str(out)],
                              capture_output=True, text=True, env=HOST_ENV)
    assert cosim_ok.returncode == 0, cosim_ok.stderr
    r = read_csv(out)
    # y = 0.5 u + 0.1 around the loop converges to the fixed point 0.2.
    assert abs(r["a.y"][-1] - 0.2) < 1e-3 and abs(r["b.y"][-1] - 0.2) < 1e-3
    # A declared delay on one connection breaks the loop too.
    sysj["connections"] = ["a.y -> b.u", {"from": "b.y", "to": "a.u", "delay": True}]
    path.write_text(json.dumps(sysj))
    delayed = subprocess.run([str(BIN), "cosim", str(path), "--out", str(out)],
                             capture_output=True, text=True, env=HOST_ENV)
    assert delayed.returncode == 0, delayed.stderr


def test_a_pythonfmu_binary_without_libpython_says_why(system, tmp_path):
    path, _ = system
    env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    r = subprocess.run([str(BIN), "cosim", str(path), "--out", str(tmp_path / "o.csv")],
                       capture_output=True, text=True, env=env)
    assert r.returncode != 0
    assert "component 'guidance'" in r.stderr and "undefined symbol" in r.stderr, r.stderr
    assert "LD_PRELOAD" in r.stderr, r.stderr


SOURCE = '''
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Integer, Real, String


class Source(Fmi2Slave):
    """Counts steps: an Integer, a Boolean (odd step), a String and a Real."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.count = 0
        self.odd = False
        self.label = "step 0"
        self.x = 0.0
        self.register_variable(Integer("count", causality=Fmi2Causality.output))
        self.register_variable(Boolean("odd", causality=Fmi2Causality.output))
        self.register_variable(String("label", causality=Fmi2Causality.output))
        self.register_variable(Real("x", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.count += 1
        self.odd = self.count % 2 == 1
        self.label = f"step {self.count}"
        self.x = 0.5 * self.count
        return True
'''

SINK = '''
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Integer, Real, String


class Sink(Fmi2Slave):
    """Echoes what it receives, so the master's record shows what arrived."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.n = 0
        self.flag = False
        self.text = ""
        self.v = 0.0
        self.n_seen = 0
        self.flag_seen = False
        self.text_length = 0
        self.v_seen = 0.0
        for cls, name in [(Integer, "n"), (Boolean, "flag"), (String, "text"), (Real, "v")]:
            self.register_variable(cls(name, causality=Fmi2Causality.input))
        for cls, name in [(Integer, "n_seen"), (Boolean, "flag_seen"), (Integer, "text_length"),
                          (Real, "v_seen")]:
            self.register_variable(cls(name, causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.n_seen, self.flag_seen, self.v_seen = self.n, self.flag, self.v
        self.text_length = len(self.text)
        return True
'''


def test_connections_of_every_type(tmp_path):
    for name, text in [("source", SOURCE), ("sink", SINK)]:
        script = tmp_path / f"{name}.py"
        script.write_text(text)
        build_pythonfmu(script, tmp_path)
    sysj = {"components": [{"name": "a", "fmu": "Source.fmu"}, {"name": "b", "fmu": "Sink.fmu"}],
            "connections": ["a.count -> b.n", "a.odd -> b.flag", "a.label -> b.text",
                            "a.x -> b.v"], "stop": 1.0, "step": 0.1}
    path = tmp_path / "types.json"
    path.write_text(json.dumps(sysj))
    out = tmp_path / "o.csv"
    r = subprocess.run([str(BIN), "cosim", str(path), "--out", str(out), "--outputs",
                        "a.count,b.n_seen,b.flag_seen,b.text_length,b.v_seen"],
                       capture_output=True, text=True, env=HOST_ENV)
    assert r.returncode == 0, r.stderr
    got = read_csv(out)
    # At the end of step k the sink has seen what the source gave at its start: k - 1.
    k = np.arange(len(got["time"]))
    seen = np.maximum(k - 1, 0)
    np.testing.assert_array_equal(got["a.count"], k)
    np.testing.assert_array_equal(got["b.n_seen"], seen)
    np.testing.assert_array_equal(got["b.flag_seen"], seen % 2)
    np.testing.assert_array_equal(got["b.text_length"],
                                  [0] + [len(f"step {s}") for s in seen[1:]])
    np.testing.assert_array_equal(got["b.v_seen"], 0.5 * seen)
    # A type mismatch is refused before the run, naming the connection.
    sysj["connections"] = ["a.count -> b.v"]
    path.write_text(json.dumps(sysj))
    r = subprocess.run([str(BIN), "cosim", str(path)], capture_output=True, text=True,
                       env=HOST_ENV)
    assert r.returncode != 0
    assert "a.count -> b.v: the output is Integer, the input Real" in r.stderr, r.stderr


@pytest.mark.parametrize("h", [0.01, 0.02, 0.05, 0.1])
def test_guided_fmu_fed_a_smooth_heading_by_fmpy_gives_the_cli_rudder(fmus, tmp_path, h):
    # fmpy gives no input derivatives: the FMU ramps the reference over each step at the slope
    # from the last sample, so that a smooth heading is not a staircase. Held, the loops chased
    # the staircase's steps and the divergence watch fired at 0.01 s (2.74 s) and 0.02 s
    # (5.9 s), and at 0.1 s the rudder was 14 % of its range off the CLI's.
    from fmpy import simulate_fmu
    cli = tmp_path / "cli.csv"
    subprocess.run([str(BIN), "inverse", "paper-5.2a", "--out", str(cli), "-q"], check=True)
    c = read_csv(cli)
    sig = np.array(list(zip(c["time"], c["loop2_reference"])),
                   dtype=[("time", float), ("loop2_reference_input", float)])
    r = simulate_fmu(fmus["paper-5.2a-guided"], stop_time=float(c["time"][-1]), output_interval=h,
                     input=sig, output=["delta_r"])
    assert r["time"][-1] == pytest.approx(c["time"][-1]), "the whole manoeuvre"
    dev = np.max(np.abs(r["delta_r"] - np.interp(r["time"], c["time"], c["delta_r"])))
    rng = np.ptp(c["delta_r"])
    assert dev <= 0.01 * rng, f"rudder {dev / rng:.3%} of its range off the CLI's"
