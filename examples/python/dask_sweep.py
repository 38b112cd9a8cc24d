"""A manoeuvre envelope on Dask: an NpsAuvInverse FMU run by fmpy on every worker.

The FMU is the one exported for the case (`invsim export --case CASE`; fmu/NpsAuvInverse.fmu is
case paper-5.1a's); the grid varies its parameters.

Each worker keeps one FMU instance and resets it (fmi2Reset) between manoeuvres; the grid goes
out in chunks. Each manoeuvre is one fmi2DoStep; its figures are the FMU's running figures (rise, largest |y|,
each loop's largest error), sampled every 0.1 s exactly as `invsim sweep` samples them.

    python examples/python/dask_sweep.py fmu/NpsAuvInverse.fmu paper-5.1a \\
        --vary loop3_peak=10deg:60deg:6 --vary loop1_value=1:3:3 --out dask.csv
    # on a cluster: --scheduler tcp://host:8786 (the FMU path must exist on every worker)
"""

import argparse
import csv
import itertools
import math
import os
import shutil
import time

UNITS = {"deg": math.pi / 180, "rpm": 2 * math.pi / 60}


def parse_value(text):
    t = text.strip()
    for suffix, factor in UNITS.items():
        if t.endswith(suffix):
            return float(t[: -len(suffix)]) * factor
    return float(t)


def parse_axis(spec):
    name, rng = spec.split("=", 1)
    a, b, n = rng.split(":")
    a, b, n = parse_value(a), parse_value(b), int(n)
    return name, [a if n == 1 else a + (b - a) * i / (n - 1) for i in range(n)]


def grid_of(axes):
    return [list(p) for p in itertools.product(*[v for _, v in axes])]


class Runner:
    """One FMU instance on a worker, reset between manoeuvres."""

    def __init__(self, fmu_path, unzipdir=None):
        """Unpacks the FMU into unzipdir (a worker's own scratch folder: Dask removes it with the
        worker, or at the next worker's start if the worker was killed) or into a temporary
        folder that close() removes."""
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        self.md = read_model_description(fmu_path)
        self.var = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(fmu_path, unzipdir=unzipdir)
        self.own_dir = unzipdir is None
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName="sweep")
        self.fmu.instantiate()
        self.fresh = True

    def check_case(self, case):
        """The FMU must be the one exported for `case` (its description names it)."""
        if f"Exported for case {case}:" not in (self.md.description or ""):
            raise SystemExit(f"{case}: this FMU is not exported for it ({self.md.description!r}); "
                             f"run `invsim export --case {case}` and pass that FMU")

    def close(self):
        try:
            self.fmu.freeInstance()
        finally:
            if self.own_dir:
                shutil.rmtree(self.dir, ignore_errors=True)

    def set(self, name, value):
        v = self.var[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        else:
            self.fmu.setString([v.valueReference], [str(value)])

    def run(self, case, names, values, stop, step=0.1):
        if not self.fresh:
            self.fmu.reset()
        self.fresh = False
        self.fmu.setupExperiment(startTime=0.0)
        for n, v in zip(names, values):
            self.set(n, v)
        t_init = time.perf_counter()
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()  # the closed-loop trim runs here
        init_seconds = time.perf_counter() - t_init
        nl = sum(1 for n in self.var if n.startswith("loop") and n.endswith("_max_error"))
        names = ["rise", "max_abs_y"] + [f"loop{k}_max_error" for k in range(1, nl + 1)]
        vrs = [self.var[n].valueReference for n in names]
        # The whole manoeuvre in one fmi2DoStep: the FMU keeps the running figures, sampled
        # every summary_interval (0.1 s) as `invsim inverse` samples its rows, so one call in and
        # one out replace a call pair per output interval.
        from fmpy.fmi1 import FMICallException
        t0 = time.perf_counter()
        try:
            self.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=stop)
        except FMICallException:
            # A discarded step (the closed loop diverged): the instance is reset next time.
            return {"diverged": 1.0}
        finally:
            self.last_step_seconds = time.perf_counter() - t0
            # The manoeuvre's own compute: its trim and its run.
            self.last_compute_seconds = init_seconds + self.last_step_seconds
        got = self.fmu.getReal(vrs)
        out = {"diverged": 0.0, "rise_m": got[0], "max_abs_y_m": got[1]}
        for k in range(nl):
            out[f"loop{k + 1}_max_error"] = got[2 + k]
        return out


def run_chunk(fmu_path, case, names, stop, chunk):
    """Run (index, values) pairs on this worker's cached instance; returns (index, figures,
    seconds of the manoeuvre's own compute: its trim and its fmi2DoStep) triples."""
    from distributed import get_worker
    w = get_worker()
    runner = getattr(w, "_invsim_runner", None)
    if runner is None:
        runner = Runner(fmu_path, unzipdir=os.path.join(w.local_directory, "invsim-fmu"))
        runner.fmu_path = fmu_path
        w._invsim_runner = runner
    out = []
    for i, values in chunk:
        figures = runner.run(case, names, values, stop)
        out.append((i, figures, runner.last_compute_seconds))
    return out


def sweep(client, fmu_path, case, axes, stop, chunk_size=None, stats=None):
    """The grid on the cluster. Chunks default to a quarter of the grid's share per worker: few
    enough that the scheduler's per-task cost stays small against the manoeuvres (a few ms
    each), enough that the workers stay balanced and a lost worker loses little. A dict passed
    as stats gets "compute_seconds": the manoeuvres' own compute summed over the workers."""
    names = [n for n, _ in axes]
    points = list(enumerate(grid_of(axes)))
    if chunk_size is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        chunk_size = max(1, -(-len(points) // (4 * workers)))
    chunks = [points[i:i + chunk_size] for i in range(0, len(points), chunk_size)]
    futures = [client.submit(run_chunk, fmu_path, case, names, stop, c, pure=False, retries=3)
               for c in chunks]
    results = {}
    compute = 0.0
    for f in futures:
        for i, r, seconds in f.result():
            results[i] = r
            compute += seconds
    if stats is not None:
        stats["compute_seconds"] = compute
    return [(points[i][1], results[i]) for i in range(len(points))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu", help="NpsAuvInverse FMU exported for CASE (invsim export --case CASE)")
    ap.add_argument("case")
    ap.add_argument("--vary", action="append", required=True, help="NAME=START:STOP:COUNT")
    ap.add_argument("--stop-time", type=float, default=None)
    ap.add_argument("--scheduler", default=None, help="tcp://host:port of a running scheduler")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    ap.add_argument("--chunk", type=int, default=None,
                    help="manoeuvres per task (default: a quarter of each worker's share)")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    from distributed import Client, LocalCluster
    axes = [parse_axis(s) for s in a.vary]
    probe = Runner(a.fmu)
    probe.check_case(a.case)
    probe.close()
    stop = a.stop_time or (100.0 if a.case.startswith("paper-4") else 60.0)
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True))
    t0 = time.perf_counter()
    rows = sweep(client, a.fmu, a.case, axes, stop, a.chunk)
    wall = time.perf_counter() - t0
    print(f"{a.case}: {len(rows)} manoeuvres in {wall:.2f} s ({len(rows) / wall:.1f} per second)")
    if a.out:
        keys = sorted({k for _, r in rows for k in r})
        with open(a.out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow([n for n, _ in axes] + keys)
            for values, r in rows:
                w.writerow([repr(v) for v in values] + [repr(r.get(k, float("nan"))) for k in keys])
    client.close()


if __name__ == "__main__":
    main()
