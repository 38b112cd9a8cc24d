"""scripts/cross_check.py on a folder in the FMI Cross-Check layout built from the Reference FMUs
(tests/reference_fmus, their fmusim results as references): every FMU passes in both interfaces
through `invsim simulate --cross-check`, inputs from <Model>_in.csv reach the FMU, and a wrong
reference or a result that stops early fails by the rule."""

import csv
import subprocess
import sys
from pathlib import Path

from conftest import BIN, ROOT

REF = ROOT / "tests" / "reference_fmus"
MODELS = ["BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol"]


def numeric(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def lay_out(folder, kind, model, stop=None, scale=1.0):
    """<folder>/2.0/<kind>/linux64/RefFMUs/0.0.39/<model>/ with the FMU, _ref.opt and _ref.csv
    (fmusim's result, numeric columns only, each value times `scale`)."""
    d = folder / "2.0" / kind / "linux64" / "RefFMUs" / "0.0.39" / model
    d.mkdir(parents=True)
    (d / f"{model}.fmu").write_bytes((REF / "fmi2" / f"{model}.fmu").read_bytes())
    rows = list(csv.reader((REF / "fmusim" / f"fmi2-{model}-{kind}.csv").open()))
    keep = [j for j in range(len(rows[0])) if all(numeric(r[j]) for r in rows[1:])]
    with (d / f"{model}_ref.csv").open("w") as f:
        f.write(",".join(rows[0][j] for j in keep) + "\n")
        for r in rows[1:]:
            f.write(",".join(r[0] if j == 0 else repr(float(r[j]) * scale) for j in keep) + "\n")
    stop = float(rows[-1][0]) if stop is None else stop
    (d / f"{model}_ref.opt").write_text(f"StartTime, 0.0\nStopTime, {stop}\nStepSize, 0\nRelTol, 1e-4\n")
    return d


def run(folder, *extra):
    return subprocess.run([sys.executable, str(ROOT / "scripts" / "cross_check.py"), str(folder),
                           "--invsim", str(BIN), *extra], capture_output=True, text=True)


def test_every_reference_fmu_passes_the_cross_check_rule(tmp_path):
    for kind in ["cs", "me"]:
        for m in MODELS:
            lay_out(tmp_path, kind, m)
    r = run(tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "12 of 12 passed" in r.stdout, r.stdout
    assert r.stdout.count("PASS ") == 12


def test_inputs_come_from_the_in_file_and_a_wrong_result_fails(tmp_path):
    # Feedthrough passes its continuous input through: the reference is the input itself.
    d = tmp_path / "2.0" / "cs" / "linux64" / "T" / "1" / "Feedthrough"
    d.mkdir(parents=True)
    (d / "Feedthrough.fmu").write_bytes((REF / "fmi2" / "Feedthrough.fmu").read_bytes())
    (d / "Feedthrough_ref.opt").write_text("StartTime, 0\nStopTime, 2\nStepSize, 0.01\nRelTol, 0\n")
    (d / "Feedthrough_in.csv").write_text('"time","Float64_continuous_input"\n0,0\n1,3\n2,-1\n')
    ref = ['"time","Float64_continuous_output"']
    for k in range(201):
        t = k * 0.01
        ref.append(f"{t},{3 * t if t <= 1 else 3 - 4 * (t - 1)}")
    (d / "Feedthrough_ref.csv").write_text("\n".join(ref) + "\n")
    r = run(tmp_path)
    assert r.returncode == 0 and "PASS" in r.stdout, r.stdout + r.stderr

    # The same with the reference scaled by 1.5: outside the band.
    (d / "Feedthrough_ref.csv").write_text(
        "\n".join([ref[0]] + [f"{line.split(',')[0]},{1.5 * float(line.split(',')[1])}" for line in ref[1:]]) + "\n")
    r = run(tmp_path)
    assert r.returncode == 1, r.stdout
    assert 'FAIL' in r.stdout and 'outside the band' in r.stdout, r.stdout


def test_a_result_that_stops_before_the_stop_time_fails(tmp_path):
    # Stair ends the simulation itself at 9 s: against a 10 s reference run, the rule fails it.
    lay_out(tmp_path, "cs", "Stair", stop=10.0)
    r = run(tmp_path)
    assert r.returncode == 1
    assert "ends at 9 s, before the stop time (10 s)" in r.stdout, r.stdout
