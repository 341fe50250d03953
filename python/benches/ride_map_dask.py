"""Benchmark: a 200-run ride map on 1 and 2 Dask workers, and the per-run cost of a 1 ms output
loop against a few large communication steps.

    HYDROPNEUMATIC_DIST=dist python python/benches/ride_map_dask.py [--runs 200] [--workers 1 2] [--repeat 2]

The map is the scan of the report's ride-limited-speed map (hydropneumatic_repro.report_ride):
both thesis vehicles x 5 ISO 8608 roughnesses x 4 seeds x 5 speeds 2-20 m/s on random terrain,
each run over the same 100 m course through the fast path (1 s communication steps, the FMU's
ride.a_wz_overall read at the ends), as hydropneumatic_repro.ride_speed.ride_task runs it. Each
worker count gets its own LocalCluster (single-threaded worker processes), warmed up (FMU
extracted and instantiated on every worker, and one run each) before the clock starts, so the
wall time is the map's alone. The worker counts alternate for ``--repeat`` rounds (1, 2, 1, 2,
...: a change of the machine's load between rounds shows as a spread, not as a bias of one
count), and the load average is printed around every map. Parallel efficiency = T_1 / (n T_n)
from the best time of each count. Results are not cached.
"""

from __future__ import annotations

import argparse
import logging
import os
import statistics
import time

from distributed import Client, LocalCluster
from hydropneumatic_repro import fmu as F
from hydropneumatic_repro import report_ride, ride_speed, vehicle
from hydropneumatic_repro.parallel import pmap


def map_tasks(n_runs: int) -> list[dict]:
    path = vehicle.vehicle_fmu()
    st = report_ride.SETTINGS
    tasks = []
    for conf in report_ride.CONFIGURATIONS:
        params = vehicle.parameters(conf)
        for terrain in report_ride.terrains():
            for seed in report_ride.SEEDS:
                for k in range(5):
                    tasks.append(
                        dict(fmu_path=path, params=params, terrain=terrain, v_x=2.0 + 18.0 * k / 4, seed=seed,
                             t_end=st["t_end"], t_from=st["t_from"], h_out=2e-3, comm_step=st["comm_step"],
                             driver_x=None, fast=True, distance=st["distance"])
                    )  # fmt: skip
    return (tasks * (n_runs // len(tasks) + 1))[:n_runs]


def _warm(task: dict) -> int:
    F.instance(task["fmu_path"])
    ride_speed.ride_task(**task)
    return os.getpid()


def time_map(tasks: list[dict], n_workers: int) -> float:
    with LocalCluster(
        n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=logging.ERROR
    ) as cluster, Client(cluster) as client:  # fmt: skip
        client.run(_warm, tasks[0])
        t0 = time.perf_counter()
        pmap(ride_speed.ride_task, tasks, fmu_path=tasks[0]["fmu_path"], scheduler=cluster.scheduler_address,
             progress=False)  # fmt: skip
        wall = time.perf_counter() - t0
        from hydropneumatic_repro import parallel

        parallel.disconnect(cluster.scheduler_address)
    return wall


def per_run(n: int = 10) -> dict:
    """Seconds per 8 s run (hydropneumatic vehicle, harmonic terrain 2 Hz) stepped every 1 ms and
    recording two outputs, against 1 s communication steps reading the final state only."""
    path = vehicle.vehicle_fmu()
    inst = F.instance(path)
    p = {**vehicle.parameters("hydropneumatic"), "terrain.kind": 3, "terrain.Y": 0.01, "terrain.f": 2.0, "v_x": 8.0}
    out = {}
    for label, h, names in (("1 ms loop", 1e-3, ["a_h", "alpha_h"]), ("1 s steps", 1.0, [])):
        ts = []
        for _ in range(n):
            t0 = time.perf_counter()
            inst.start(p, stop_time=8.0)
            inst.run(8.0, h, names)
            ts.append(time.perf_counter() - t0)
        out[label] = statistics.median(ts)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    print(f"load average before: {os.getloadavg()}")
    for label, t in per_run().items():
        print(f"per run, {label}: {1e3 * t:.0f} ms (median of 10)")
    tasks = map_tasks(args.runs)
    walls: dict[int, list[float]] = {n: [] for n in args.workers}
    for r in range(args.repeat):
        for n in args.workers:
            before = os.getloadavg()[0]
            w = time_map(tasks, n)
            walls[n].append(w)
            print(
                f"round {r + 1}: {args.runs} runs on {n} worker(s): {w:.1f} s ({1e3 * w / args.runs:.0f} ms per run); "
                f"1-min load average {before:.1f} -> {os.getloadavg()[0]:.1f}",
                flush=True,
            )
    best = {n: min(w) for n, w in walls.items()}
    if 1 in best:
        for n, w in best.items():
            if n > 1:
                print(f"parallel efficiency on {n} workers (best times): {100 * best[1] / (n * w):.0f} %")
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
