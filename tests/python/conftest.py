"""Shared fixtures: the FMUs built by `invsim export` and the invsim command line.

scripts/test builds the crate and exports the FMUs into target/fmu before pytest runs; the
environment variables INVSIM_BIN and INVSIM_FMU_DIR point elsewhere if needed. An inverse FMU
is exported for one case: `fmus["paper-5.2a"]` exports the case's FMU on first use
(`invsim export --case paper-5.2a`), `fmus["inverse"]` is the default one (case 5.1a)."""

import csv
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("INVSIM_BIN", ROOT / "target" / "debug" / "invsim")).resolve()
FMU_DIR = Path(os.environ.get("INVSIM_FMU_DIR", ROOT / "target" / "fmu")).resolve()
# The FMU Compliance Checker, vendored with its licence (an x86_64 Linux binary).
CHECKER = ROOT / "tests" / "tools" / "fmuCheck" / "fmuCheck.linux64"
CHECKER_RUNS = sys.platform.startswith("linux") and platform.machine() == "x86_64"
needs_checker = pytest.mark.skipif(
    not CHECKER_RUNS, reason=f"the vendored FMU Compliance Checker runs on x86_64 Linux only ({CHECKER})")
CASES = ["paper-4.1", "paper-4.2", "paper-4.3", "paper-5.1a", "paper-5.1b",
         "paper-5.2a", "paper-5.2b", "paper-5.3"]


class FmuPaths(dict):
    """FMU paths by kind ("inverse", "forward", "remus", "remus-inverse") or case name (exported
    when first asked for: NpsAuvInverse-CASE.fmu, Remus100Inverse-CASE.fmu for a REMUS case)."""

    def __missing__(self, case):
        model = "Remus100Inverse" if case.startswith("remus100-") else "NpsAuvInverse"
        path = FMU_DIR / f"{model}-{case}.fmu"
        if not path.exists():
            subprocess.run([str(BIN), "export", "--case", case, "--out", str(FMU_DIR)],
                           check=True, capture_output=True)
        self[case] = str(path)
        return self[case]


@pytest.fixture(scope="session")
def fmus():
    inv, fwd = FMU_DIR / "NpsAuvInverse.fmu", FMU_DIR / "NpsAuv.fmu"
    remus, remus_inv = FMU_DIR / "Remus100.fmu", FMU_DIR / "Remus100Inverse.fmu"
    if not all(p.exists() for p in (inv, fwd, remus, remus_inv)):
        subprocess.run([str(BIN), "export", "--out", str(FMU_DIR)], check=True)
    return FmuPaths({"inverse": str(inv), "forward": str(fwd), "remus": str(remus),
                     "remus-inverse": str(remus_inv)})


def start_values(md, reverse=False):
    """Every declared start value of the parameters and inputs, as a master that writes them all
    would (OMSimulator, Simulink, Dymola), in value-reference order or reversed."""
    out = {}
    for v in md.modelVariables:
        if v.causality not in ("parameter", "input") or v.start is None:
            continue
        if v.type == "Real":
            x = float(v.start)
        elif v.type in ("Integer", "Enumeration"):
            x = int(v.start)
        elif v.type == "Boolean":
            x = v.start in (True, "true", "1", 1)
        else:
            x = str(v.start)
        out[v.name] = x
    return dict(reversed(list(out.items()))) if reverse else out


def surge_trim(u_ref, gain=1e5, d=0.30, alpha1=0.019, alpha2=-0.16):
    """The surge loop's closed-loop trim speed for a speed requirement u_ref [m/s] with the bilinear
    propeller: u0 = K u_ref / (K + |alpha2| / (D alpha1)) (docs/method.md, the closed-loop trim)."""
    return gain * u_ref / (gain + abs(alpha2) / (d * alpha1))


def run_cli(*args):
    """Run invsim; return its stdout."""
    return subprocess.run([str(BIN), *args], check=True, capture_output=True, text=True).stdout


def read_csv(path):
    """A CSV as a dict of numpy columns (an empty cell, no value, is NaN)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [n.strip('"') for n in rows[0]]
    data = np.array([[float(c) if c else math.nan for c in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


def cli_inverse(case, *extra):
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "out.csv"
        run_cli("inverse", case, "--out", str(out), "-q", *extra)
        return read_csv(out)


_KEEP_ALIVE = []


def kept_logger():
    """fmi2 callbacks whose logger records (status, category, message).

    fmpy's logger proxy (fmpy 0.3.32) has one process-wide slot that points at the last logger
    registered with it: a logger freed while the slot still points at it crashes the process at
    the next message of any FMU instance using fmpy's default logger (as after
    `simulate_fmu(logger=...)` returns). Loggers made here therefore live as long as the process.
    """
    import ctypes
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    messages = []

    def logger(env, name, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    cb = fmi2CallbackFunctions()
    f = fmi2CallbackLoggerTYPE(logger)
    cb.logger = f
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(cb))
    _KEEP_ALIVE.append((cb, f, logger))
    return cb, messages


class Slave:
    """An fmpy FMU2Slave with name-based access."""

    def __init__(self, path, name, logger=None):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        kw = {}
        if logger is not None:
            kw["fmiCallLogger"] = None
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(loggingOn=False, callbacks=logger)

    def start(self, start_values=None, t0=0.0, stop=None):
        self.fmu.setupExperiment(startTime=t0, stopTime=stop)
        self.set(start_values or {})
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, values):
        for name, v in values.items():
            var = self.var[name]
            if var.type == "Real":
                self.fmu.setReal([var.valueReference], [float(v)])
            elif var.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([var.valueReference], [int(v)])
            elif var.type == "Boolean":
                self.fmu.setBoolean([var.valueReference], [bool(v)])
            else:
                self.fmu.setString([var.valueReference], [str(v)])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def close(self):
        """Free the instance and remove the folder the FMU was unpacked into (each holds a copy
        of the binary: left behind, they fill the disk over a few test runs)."""
        try:
            self.fmu.freeInstance()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.close()


@pytest.fixture
def slave_factory(fmus):
    made = []

    def make(kind, name="instance", logger=None):
        s = Slave(fmus[kind], name, logger)
        made.append(s)
        return s

    yield make
    for s in made:
        try:
            s.free()
        except Exception:
            pass


# The test command (scripts/test, as CI runs it) sets INVSIM_NO_SKIP=1: there a skipped test is a
# failure, because every tool and platform a test needs is installed or built by the command
# itself. Run by hand, a skip stays a skip with its reason printed (-rs).
NO_SKIP = os.environ.get("INVSIM_NO_SKIP") == "1"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if NO_SKIP and report.skipped and not hasattr(report, "wasxfail"):
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"skipped under INVSIM_NO_SKIP=1 (the test command allows no skip): {reason}"


def libcosim_time_series(execution, observed):
    """Observe Real variables over the whole run under libcosim: `observed` maps a key to
    (slave index, value reference); returns a function that, after the run, gives each key's
    {time [s, rounded to 1e-9]: value}."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver
    obs = CosimObserver.create_time_series()
    execution.add_observer(obs)
    for slave, vr in observed.values():
        assert obs.start_time_series(slave, vr, CosimVariableType.REAL)

    def series(max_samples=100000):
        out = {}
        for key, (slave, vr) in observed.items():
            times, _, values = obs.time_series_real_samples(slave, vr, from_step=0,
                                                             sample_count=max_samples)
            out[key] = {round(t / 1e9, 9): v for t, v in zip(times, values)}
        return out

    series.observer = obs
    return series
