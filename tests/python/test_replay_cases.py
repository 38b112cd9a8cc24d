"""Every built-in case's inverse solution replayed through the independent NumPy models
(tests/independent/replay_cases.py): each case's line says ok, and the script exits 0; a
deliberately wrong coefficient in the independent model makes it fail."""
import subprocess
import sys

from conftest import BIN, ROOT

SCRIPT = ROOT / "tests" / "independent" / "replay_cases.py"


def builtin_cases():
    out = subprocess.run([str(BIN), "inverse", "--list"], capture_output=True, text=True,
                         check=True).stdout
    return [line.split()[0] for line in out.splitlines() if line and not line[0].isspace()]


def test_every_built_in_case_replays_independently():
    r = subprocess.run([sys.executable, str(SCRIPT), "--invsim", str(BIN)],
                       capture_output=True, text=True, timeout=1200)
    lines = r.stdout.splitlines()
    names = builtin_cases()
    assert r.returncode == 0, r.stdout + r.stderr
    assert len(names) >= 15
    for name in names:
        verdict = [line for line in lines if line.startswith(f"{name}: ")]
        assert len(verdict) == 1 and verdict[0].startswith(f"{name}: ok ("), (name, verdict)
    assert lines[-1] == f"{len(names)} of {len(names)} cases pass"


def test_a_wrong_coefficient_in_the_independent_model_fails_it():
    # The stern plane's lift 10 % off in the NumPy model: the pop-up no longer replays.
    code = (
        "import runpy, sys\n"
        f"sys.path.insert(0, {str(SCRIPT.parent)!r})\n"
        "import npsauv_reference as nps\n"
        "nps.C['Mds'] *= 1.1\n"
        f"sys.argv = ['replay_cases.py', '--invsim', {str(BIN)!r}, 'paper-5.1a']\n"
        f"sys.exit(runpy.run_path({str(SCRIPT)!r}, run_name='lib')['main']())\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout.startswith("paper-5.1a: FAIL (") and "theta off its requirement" in r.stdout, r.stdout


def test_an_inverse_solution_of_another_model_or_a_late_requirement_fails_it():
    # invsim given Zw 20 % off (the independent model keeps the specification's): the pop-up's
    # solution no longer flies the manoeuvre in the independent model.
    r = subprocess.run([sys.executable, str(SCRIPT), "--invsim", str(BIN), "--invsim-set",
                        "Zw=-0.36", "paper-5.1a"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout.startswith("paper-5.1a: FAIL (u off its requirement"), r.stdout
    # The requirement 0.5 s late: the pop-up's pitch and the REMUS turn's heading miss it.
    r = subprocess.run([sys.executable, str(SCRIPT), "--invsim", str(BIN), "--requirement-delay",
                        "0.5", "paper-5.1a", "remus100-turn"], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 1, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("paper-5.1a: FAIL (theta off its requirement"), lines
    assert lines[1].startswith("remus100-turn: FAIL (psi off its requirement"), lines
