"""The Dask sweep's throughput with 1 and 2 workers on the same 200-manoeuvre grid, and the
per-manoeuvre overhead of the Dask path (fmpy, fmi2Reset and set-up, chunking, scheduling)
against the manoeuvre's own compute (its trim in fmi2ExitInitializationMode and its single
fmi2DoStep), both measured on the workers in the same sweep.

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


def dask_rate(workers, repeats=3):
    """Best of `repeats` timed sweeps on one LocalCluster (every worker warmed first): the
    manoeuvres per second, and the overhead of the Dask path in that sweep, the workers' wall
    time (workers x sweep time) over the manoeuvres' own compute measured on the workers."""
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    client = Client(cluster)
    client.wait_for_workers(workers)
    dask_sweep.sweep(client, FMU, CASE, AXES, STOP)  # warm every worker (load, first use)
    best = None
    for _ in range(repeats):
        stats = {}
        t0 = time.perf_counter()
        rows = dask_sweep.sweep(client, FMU, CASE, AXES, STOP, stats=stats)
        wall = time.perf_counter() - t0
        assert len(rows) == len(GRID)
        if best is None or wall < best[0]:
            best = (wall, stats["compute_seconds"])
    client.close()
    cluster.close()
    wall, compute = best
    return len(GRID) / wall, (workers * wall - compute) / compute, compute / len(GRID)


def main():
    compute, step, run = compute_only()
    r1, over1, c1 = dask_rate(1)
    r2, over2, c2 = dask_rate(2)
    print(f"{len(GRID)} manoeuvres of {CASE} ({STOP:.0f} s each), {FMU}")
    print("  in this process:")
    print(f"    one fmi2DoStep over the manoeuvre                    {step * 1e3:7.2f} ms")
    print(f"    its trim and that step (the manoeuvre's own compute) {compute * 1e3:7.2f} ms")
    print(f"    Runner.run (reset, set-up, trim, step, read)         {run * 1e3:7.2f} ms")
    print("  Dask (best of 3 sweeps each; compute and overhead measured on the workers):")
    for n, r, c, over in [(1, r1, c1, over1), (2, r2, c2, over2)]:
        print(f"    {n} worker{'s' if n > 1 else ' '}: {r:6.1f} manoeuvres/s, compute {c * 1e3:5.2f} ms "
              f"per manoeuvre, overhead {over * 100:5.1f} %")
    print(f"    ratio 2 workers / 1 worker: {r2 / r1:.2f}")


if __name__ == "__main__":
    main()
