"""The Dask sweep's throughput with 1 and 2 workers on the same 200-manoeuvre grid, and the
per-manoeuvre overhead of the Dask path (fmpy, fmi2Reset and set-up, chunking, scheduling)
against the manoeuvre's own compute (its trim in fmi2ExitInitializationMode and its single
fmi2DoStep).

    .venv/bin/python tests/python/bench_dask.py [fmu/NpsAuvInverse.fmu]   (a release FMU)
"""

import sys
import time

sys.path.insert(0, "examples/python")
import dask_sweep  # noqa: E402

FMU = sys.argv[1] if len(sys.argv) > 1 else "fmu/NpsAuvInverse.fmu"
CASE, STOP = "paper-5.1a", 60.0
AXES = [dask_sweep.parse_axis(s) for s in ["loop3_peak=10deg:60deg:20", "loop1_value=1.5:3:10"]]
NAMES = [n for n, _ in AXES]
GRID = dask_sweep.grid_of(AXES)


def compute_only():
    """Seconds per manoeuvre in its own compute (trim and fmi2DoStep), in its fmi2DoStep alone,
    and through Runner.run, in this process."""
    r = dask_sweep.Runner(FMU)
    compute = step = run = 0.0
    for values in GRID:
        t0 = time.perf_counter()
        r.run(CASE, NAMES, values, STOP)
        run += time.perf_counter() - t0
        step += r.last_step_seconds
        compute += r.last_compute_seconds
    r.close()
    n = len(GRID)
    return compute / n, step / n, run / n


def dask_rate(workers):
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    client = Client(cluster)
    client.wait_for_workers(workers)
    dask_sweep.sweep(client, FMU, CASE, AXES, STOP)  # warm every worker (load, first use)
    t0 = time.perf_counter()
    rows = dask_sweep.sweep(client, FMU, CASE, AXES, STOP)
    wall = time.perf_counter() - t0
    client.close()
    cluster.close()
    assert len(rows) == len(GRID)
    return len(rows) / wall


def main():
    compute, step, run = compute_only()
    r1 = dask_rate(1)
    r2 = dask_rate(2)
    per_manoeuvre_1 = 1.0 / r1
    print(f"{len(GRID)} manoeuvres of {CASE} ({STOP:.0f} s each), {FMU}")
    print(f"  one fmi2DoStep over the manoeuvre     {step * 1e3:7.2f} ms")
    print(f"  its trim and that step (the manoeuvre's own compute)  {compute * 1e3:7.2f} ms")
    print(f"  Runner.run in-process (reset, set-up, trim, step, read)  {run * 1e3:7.2f} ms")
    print(f"  Dask, 1 worker: {r1:6.1f} manoeuvres/s = {per_manoeuvre_1 * 1e3:6.2f} ms each")
    print(f"  Dask, 2 workers: {r2:6.1f} manoeuvres/s, ratio {r2 / r1:.2f}")
    print(f"  overhead of the Dask path (1 worker) over the compute: "
          f"{(per_manoeuvre_1 - compute) / compute * 100:5.1f} %")


if __name__ == "__main__":
    main()
