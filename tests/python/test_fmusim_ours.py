"""invsim's FMI 3 FMUs in a third master: fmusim 0.0.39 (the Reference FMUs' own, neither fmpy nor
invsim) ran them by scripts/fmusim-ours into tests/fmusim_ours/ (committed: the tests need no
fmusim), every 0.5 s. Its Co-Simulation runs equal the CLI's (the inverse FMUs' commands and
states, and the forward FMUs' states, to 1e-9 of each column's scale), and its Model Exchange runs
of the forward FMUs under CVODE (relative tolerance 1e-9) stay within 1e-4 of each state's range
of the CLI's RK4 run (the worst, 8.9e-6, is REMUS 100's roll rate: RK4's own error at 0.01 s).
A change of the models or the FMUs' defaults needs `scripts/fmusim-ours PATH_TO_FMUSIM` rerun
(fmusim: ../shared/tools beside the checkout, or the Reference FMUs' v0.0.39).

The same runs in a fourth master, rust-fmi's fmi-sim 0.7.0, by scripts/fmisim-ours into
tests/fmisim_ours/ (the FMUs exported with --no-arrays, which fmi-sim needs): its Co-Simulation
runs equal the CLI to the same 1e-9, and its Model Exchange runs, under forward Euler at 0.002 s,
stay within 5e-2 of each state's range: Euler's first-order error, worst (3.1e-2) on REMUS 100's
fast roll transient in the first second, 1.6e-3 or less on every other state."""
import csv

import numpy as np
import pytest

from conftest import ROOT, cli_inverse, read_csv, run_cli

FOLDERS = {"fmusim": ROOT / "tests" / "fmusim_ours", "fmi-sim": ROOT / "tests" / "fmisim_ours"}
# The Model Exchange runs' tolerance against each state's range: fmusim's CVODE at 1e-9, fmi-sim's
# forward Euler at 0.01 s.
ME_TOLERANCE = {"fmusim": 1e-4, "fmi-sim": 5e-2}
NPS = ["u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"]
REMUS = NPS + ["delta_r_actual", "delta_s_actual", "n_actual"]


def fmusim_result(name, master="fmusim"):
    """The master's CSV: the numeric columns (an FMI 3 array column is space-separated: left
    out)."""
    with open(FOLDERS[master] / f"{name}.csv") as f:
        rows = list(csv.reader(f))
    names, data = rows[0], rows[1:]
    out = {}
    for i, n in enumerate(names):
        try:
            out[n] = np.array([float(r[i]) for r in data])
        except ValueError:
            continue
    return out


def at_times(cli, times):
    """The CLI's rows at the given times."""
    rows = [int(np.argmin(np.abs(cli["time"] - t))) for t in times]
    assert np.allclose(cli["time"][rows], times, atol=1e-9)
    return {n: v[rows] for n, v in cli.items()}


def close(a, b, rel, what):
    scale = max(np.max(np.abs(b)), 1e-9)
    err = np.max(np.abs(a - b))
    assert err <= rel * scale, f"{what}: {err:.3e} of scale {scale:.3e}"


@pytest.mark.parametrize("master", list(FOLDERS))
@pytest.mark.parametrize("fmu,case,names", [
    ("NpsAuvInverse", "paper-5.1a", ["delta_r", "delta_s", "n"] + NPS),
    ("Remus100Inverse", "remus100-turn", ["delta_r", "delta_s", "n"] + REMUS),
])
def test_fmusim_runs_the_inverse_fmus_as_the_cli(fmu, case, names, master):
    ours = fmusim_result(f"fmi3-{fmu}-cs", master)
    assert len(ours["time"]) > 100 and ours["time"][-1] >= 50.0
    cli = at_times(cli_inverse(case), ours["time"])
    for n in names:
        close(ours[n], cli[n], 1e-9, f"{master} {fmu} {n}")


@pytest.mark.parametrize("fmu,vehicle,inputs,start,states", [
    ("NpsAuv", "nps-auv-ii", {"delta_r": 0.0873, "n": 140.32}, {"u": 5.0}, NPS),
    ("Remus100", "remus100", {"delta_r": 0.1, "delta_s": 0.0, "n": 104.72},
     {"u": 1.5, "n_actual": 104.72}, REMUS),
])
@pytest.mark.parametrize("master", list(FOLDERS))
def test_fmusim_runs_the_forward_fmus_as_the_cli(fmu, vehicle, inputs, start, states, master,
                                                 tmp_path):
    csv_in = tmp_path / "in.csv"
    cols = list(inputs)
    csv_in.write_text("time," + ",".join(cols) + "\n"
                      + "\n".join("{}," .format(t) + ",".join(repr(inputs[c]) for c in cols)
                                  for t in (0.0, 30.0)) + "\n")
    out = tmp_path / "out.csv"
    args = ["forward", "--vehicle", vehicle, "--input", str(csv_in), "--out", str(out), "--quiet"]
    for k, v in start.items():
        args += ["--set", f"{k}={v!r}"]
    run_cli(*args)
    cli = read_csv(out)
    for kind, rel in (("cs", 1e-9), ("me", ME_TOLERANCE[master])):
        ours = fmusim_result(f"fmi3-{fmu}-{kind}", master)
        assert ours["time"][-1] == 30.0 and len(ours["time"]) == 61
        at = at_times(cli, ours["time"])
        moved = 0
        for n in states:
            if kind == "me":
                # (Against the state's range: CVODE's error is relative to the motion.)
                scale = max(np.ptp(at[n]), 1e-9)
                err = np.max(np.abs(ours[n] - at[n]))
                print(f"\n{master} {fmu} ME {n}: {err / scale:.2e} of its range")
                assert err <= rel * scale + 1e-9, \
                    f"{master} {fmu} {kind} {n}: {err:.3e} of range {scale:.3e}"
            else:
                close(ours[n], at[n], rel, f"{master} {fmu} {kind} {n}")
            moved += np.ptp(at[n]) > 1e-3
        assert moved >= 6, f"{fmu}: the run hardly moves"
