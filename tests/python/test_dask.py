"""The envelope on Dask (examples/python/dask_sweep.py) equals `invsim sweep`, and survives a
worker lost mid-sweep."""

import math
import os
import signal
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, read_csv, run_cli

sys.path.insert(0, str(ROOT / "examples" / "python"))
import dask_sweep  # noqa: E402

AXES = ["loop3_peak=20deg:60deg:3", "loop1_value=2:3:2"]


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_sweep_equals_invsim_sweep(fmus, client, tmp_path):
    axes = [dask_sweep.parse_axis(s) for s in AXES]
    rows = dask_sweep.sweep(client, fmus["inverse"], "paper-5.1a", axes, 60.0, chunk_size=2)
    out = tmp_path / "s.csv"
    run_cli("sweep", "paper-5.1a", "--vary", AXES[0], "--vary", AXES[1], "--out", str(out))
    cli = read_csv(out)
    assert len(rows) == len(cli["rise_m"]) == 6
    # `invsim sweep` writes display units (deg) and names its columns with them; the FMU gives SI.
    deg = 180 / math.pi
    for k, (values, r) in enumerate(rows):
        assert values[0] * deg == pytest.approx(cli["loop3_peak_deg"][k], rel=1e-12)
        assert values[1] == cli["loop1_value_m_per_s"][k]
        for name, col, factor in [("rise_m", "rise_m", 1.0), ("max_abs_y_m", "max_abs_y_m", 1.0),
                                  ("loop1_max_error", "loop1_max_error_m_per_s", 1.0),
                                  ("loop3_max_error", "loop3_max_error_deg", deg)]:
            assert r[name] * factor == cli[col][k], (k, name, r[name], cli[col][k])


def test_a_worker_lost_mid_sweep_loses_no_result(fmus, client):
    axes = [dask_sweep.parse_axis("loop3_peak=10deg:45deg:8")]
    names = [n for n, _ in axes]
    points = list(enumerate(dask_sweep.grid_of(axes)))
    futures = [client.submit(dask_sweep.run_chunk, fmus["inverse"], "paper-5.1a", names, 20.0, [p],
                             pure=False, retries=3) for p in points]
    # Kill one worker process while it holds a task that has not finished: its task is lost with
    # it and must run again elsewhere.
    victim = list(client.scheduler_info()["workers"])[0]
    deadline = time.monotonic() + 120
    while True:
        on_victim = set(client.processing(workers=[victim]).get(victim, []))
        in_flight = [f for f in futures if f.key in on_victim and not f.done()]
        if in_flight:
            break
        assert time.monotonic() < deadline, "no task ever in flight on the victim"
        assert not all(f.done() for f in futures), "the sweep ended before a worker was lost"
        time.sleep(0.01)
    pid = client.run(os.getpid, workers=[victim])[victim]
    os.kill(pid, signal.SIGKILL)
    got = {}
    for f in futures:
        for i, r, _ in f.result(timeout=300):
            assert i not in got, f"grid point {i} twice"
            got[i] = r
    assert sorted(got) == list(range(len(points)))
    assert all(r["diverged"] == 0.0 for r in got.values())
    # The tasks in flight on the lost worker were run again, by a worker that is alive.
    holders = client.who_has(in_flight)
    alive = set(client.scheduler_info()["workers"])
    for f in in_flight:
        assert f.status == "finished", (f.key, f.status)
        assert holders[f.key] and set(holders[f.key]) <= alive, (victim, holders[f.key])
