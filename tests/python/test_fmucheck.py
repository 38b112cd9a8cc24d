"""The FMU Compliance Checker (modelica-tools' fmuCheck, vendored in tests/tools/fmuCheck) on
the three FMUs (NpsAuv, NpsAuvInverse, Remus100) and on per-case exports: with its default options (500 output points, time accumulated
by the checker: ragged steps) and with -h 0.1 -s 60, no warning, no error, and the run reaches
its stop time."""

import re
from pathlib import Path

import pytest
from fmpy import read_model_description

from conftest import CHECKER, needs_checker


@needs_checker
@pytest.mark.parametrize("kind", ["forward", "inverse", "remus", "remus-inverse", "paper-5.2a-guided", "paper-4.2"])
@pytest.mark.parametrize("options", [[], ["-h", "0.1", "-s", "60"]], ids=["defaults", "h0.1"])
def test_fmucheck_finds_nothing_and_reaches_the_stop_time(fmus, kind, options, tmp_path):
    import subprocess
    out, log = tmp_path / "out.csv", tmp_path / "log.txt"
    unpack = tmp_path / "unpack"
    unpack.mkdir()
    r = subprocess.run([str(CHECKER), "-k", "cs", "-l", "3", "-t", str(unpack), "-o", str(out),
                        "-e", str(log), *options, fmus[kind]],
                       capture_output=True, text=True, cwd=tmp_path, timeout=600)
    text = log.read_text()
    assert r.returncode == 0, text[-3000:]
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", text), text[-3000:]
    assert re.search(r"Checker reported:\s+0 Warning\(s\)\s+0 Error\(s\)", text), text[-3000:]
    md = read_model_description(fmus[kind])
    stop = 60.0 if options else float(md.defaultExperiment.stopTime)
    last = out.read_text().strip().splitlines()[-1]
    assert abs(float(last.split(",")[0]) - stop) < 1e-9, last[:80]
