"""Parallel map over FMU runs on a Dask cluster, with a progress bar and an on-disk result cache.

:func:`pmap` runs ``fn(**task)`` for every task on a ``dask.distributed`` cluster:

- the cluster at a scheduler address, given as ``scheduler=`` (e.g. ``"tcp://10.0.0.5:8786"``) or
  by the environment variable ``HYDROPNEUMATIC_SCHEDULER`` (or Dask's own ``scheduler-address``
  setting, ``DASK_SCHEDULER_ADDRESS``), in that order;
- otherwise a :class:`distributed.LocalCluster` of worker processes (one thread each, ``n_jobs``
  workers, by default ``HYDROPNEUMATIC_JOBS`` or the number of usable cores), started on first use
  and kept for the life of the process, so a report made of many sweeps pays the start-up once
  (:func:`shutdown` stops it; it also runs at interpreter exit).

``n_jobs=1`` (or a single task to run) runs the tasks in this process, without a cluster.

Scheduling: :func:`pmap` keeps :data:`IN_FLIGHT_PER_WORKER` chunks of tasks per worker thread on
the cluster and submits the next chunk whenever one finishes, so the work goes to whichever
worker is free (no static assignment of the whole batch, whose tail imbalance with runs of very
different cost left one worker idle for minutes). The first chunks hold one task each; then a
chunk holds about :data:`CHUNK_SECONDS` of work at the mean cost measured so far (short runs
travel in groups, long runs alone), and never more than the remaining tasks over
:data:`TAIL_CHUNKS_PER_WORKER` chunks per worker. Chunking changes only which process runs a
task, never its result.

Each worker process extracts and instantiates its own FMU once
(:func:`hydropneumatic_repro.fmu.instance`, one instance per worker thread) and reuses it for every
task it is given. The task functions and their arguments travel by pickle: on a remote cluster the
workers need this package installed and the FMU at the same path (``fmu_path``, a shared or copied
file). Dask reschedules the tasks of a worker that dies on the other workers.

Failures: a task that raises does not stop the others. Once every task has finished, :func:`pmap`
raises one :class:`SweepError` listing each failed task's index, arguments and error; the results
of the others are in ``SweepError.results`` (``None`` at the failed positions) and, with a cache,
are stored, so a rerun only repeats the failed tasks.

The cache (``cache=`` a directory, or a :class:`Cache`) stores each task's result under a hash of
the FMU's GUID and file digest, the task function and its arguments: a rerun with the same FMU is
instant, and rebuilding the FMU (a new binary) invalidates its entries.
"""

from __future__ import annotations

import atexit
import hashlib
import json
import logging
import os
import pickle
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Sequence

from tqdm.auto import tqdm

from . import fmu as _fmu

if TYPE_CHECKING:
    from distributed import Client

CACHE_VERSION = 4
"""Bump when a runner's output format or metric definition changes."""

SCHEDULER_ENV = "HYDROPNEUMATIC_SCHEDULER"
"""Environment variable naming the scheduler address of an existing Dask cluster."""


def _jsonable(x: object) -> object:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in sorted(x.items())}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, float):
        return repr(x)
    return x


class Cache:
    """A directory of pickled task results keyed by FMU identity + task."""

    def __init__(self, directory: str | os.PathLike):
        self.dir = Path(directory)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.hits = 0
        self.misses = 0

    def key(self, fn: Callable, fmu_key: str, task: dict) -> str:
        blob = json.dumps(
            {
                "v": CACHE_VERSION,
                "fn": f"{fn.__module__}.{fn.__qualname__}",
                "fmu": fmu_key,
                "task": _jsonable({k: v for k, v in task.items() if k != "fmu_path"}),
            },
            sort_keys=True,
        )
        return hashlib.sha256(blob.encode()).hexdigest()[:32]

    def get(self, key: str) -> object:
        p = self.dir / f"{key}.pkl"
        if p.is_file():
            try:
                with p.open("rb") as fh:
                    self.hits += 1
                    return pickle.load(fh)
            except Exception:
                pass
        self.misses += 1
        return None

    def put(self, key: str, value: object) -> None:
        p = self.dir / f"{key}.pkl"
        tmp = p.with_suffix(f".{os.getpid()}.tmp")
        with tmp.open("wb") as fh:
            pickle.dump(value, fh, protocol=pickle.HIGHEST_PROTOCOL)
        tmp.replace(p)


@dataclass
class Failure:
    """One failed task of a sweep."""

    index: int
    task: dict
    error: BaseException
    traceback: str

    def __str__(self) -> str:
        args = {k: v for k, v in self.task.items() if k != "fmu_path"}
        return f"task {self.index} {args}: {type(self.error).__name__}: {self.error}"


class SweepError(RuntimeError):
    """Some tasks of a sweep failed; the others finished. ``failures`` lists the failed tasks
    (index, arguments, error), ``results`` holds every result in task order (``None`` where failed)."""

    def __init__(self, failures: list[Failure], results: list):
        self.failures = failures
        self.results = results
        lines = "\n".join(f"  {f}" for f in failures)
        super().__init__(f"{len(failures)} of {len(results)} runs failed:\n{lines}")


def n_jobs_default() -> int:
    env = os.environ.get("HYDROPNEUMATIC_JOBS")
    if env:
        return max(1, int(env))
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return os.cpu_count() or 1


def scheduler_address(scheduler: str | None = None) -> str | None:
    """The scheduler to use: ``scheduler``, else ``$HYDROPNEUMATIC_SCHEDULER``, else Dask's
    ``scheduler-address`` setting, else ``None`` (a LocalCluster)."""
    if scheduler:
        return scheduler
    env = os.environ.get(SCHEDULER_ENV)
    if env:
        return env
    import dask

    return dask.config.get("scheduler-address", None) or None


_CLIENTS: dict[str, Client] = {}
_LOCAL = None  # (LocalCluster, Client, n_workers)


def client(n_jobs: int | None = None, scheduler: str | None = None) -> Client:
    """The process-wide Dask client: connected to ``scheduler`` (see :func:`scheduler_address`),
    or to a LocalCluster of ``n_jobs`` single-threaded worker processes started on first use
    (restarted when another size is asked for)."""
    global _LOCAL
    import dask
    from distributed import Client, LocalCluster

    address = scheduler_address(scheduler)
    if address:
        c = _CLIENTS.get(address)
        if c is None or c.status != "running":
            c = Client(address, set_as_default=False)
            _CLIENTS[address] = c
        return c
    n = n_jobs or n_jobs_default()
    if _LOCAL is not None and (_LOCAL[2] != n or _LOCAL[1].status != "running"):
        _close_local()
    if _LOCAL is None:
        # One thread per worker: an FMU run is CPU-bound Python + native code, and the workers'
        # FMU instances are per thread anyway. The HTTP (dashboard) server on a free port.
        # worker-saturation inf: every task is assigned to a worker at submission, so a worker
        # starts its next run without waiting for a scheduler round trip (Dask's default
        # queuing hands out one task at a time, which costs tens of ms per task on busy cores).
        # The periodic housekeeping of an idle cluster (each process's 20 ms event-loop tick,
        # the workers' 10 ms stack sampling for the dashboard's profile page, the 0.5 s system
        # monitor) cost 17 % of a core between sweeps; at 1 s ticks, no sampling and a 5 s
        # monitor it is 4 %. The workers get it as their own configuration too (``config``, in
        # dask.config.set's dotted keys, which each worker process applies on start):
        # a restarted worker is a new one, made from the cluster's specification, after this
        # block has ended.
        quiet = {
            "distributed.admin.tick.interval": "1s",
            "distributed.worker.profile.enabled": False,
            "distributed.admin.system-monitor.interval": "5s",
        }
        with dask.config.set({**quiet, "distributed.scheduler.worker-saturation": "inf"}):
            cluster = LocalCluster(
                n_workers=n,
                threads_per_worker=1,
                processes=True,
                dashboard_address=":0",
                silence_logs=logging.ERROR,
                config=quiet,
            )
        _LOCAL = (cluster, Client(cluster, set_as_default=False), n)
    return _LOCAL[1]


def _close_local() -> None:
    global _LOCAL
    if _LOCAL is not None:
        cluster, c, _ = _LOCAL
        _LOCAL = None
        try:
            c.close()
        finally:
            cluster.close()


def disconnect(scheduler: str) -> None:
    """Close the package's client of the cluster at ``scheduler`` (the cluster keeps running)."""
    c = _CLIENTS.pop(scheduler, None)
    if c is not None:
        c.close()


@atexit.register
def shutdown() -> None:
    """Stop the LocalCluster and close the clients of remote clusters (also run at exit)."""
    _close_local()
    while _CLIENTS:
        _, c = _CLIENTS.popitem()
        c.close()


def _portable(e: BaseException) -> BaseException:
    """``e`` if it survives pickling (to travel from a worker), else a RuntimeError with its text."""
    try:
        pickle.loads(pickle.dumps(e))
        return e
    except Exception:
        return RuntimeError(f"{type(e).__name__}: {e}")


def _run_chunk(fn: Callable, chunk: list[dict]) -> list[tuple[bool, object, str, float]]:
    """Run a chunk of tasks on a worker: (True, result, "", seconds) or (False, error, traceback,
    seconds) each, seconds the task's wall time on the worker (for the chunk sizing)."""
    out = []
    for task in chunk:
        t0 = time.perf_counter()
        try:
            out.append((True, fn(**task), "", time.perf_counter() - t0))
        except Exception as e:
            out.append((False, _portable(e), traceback.format_exc(), time.perf_counter() - t0))
    return out


CHUNK_SECONDS = 0.5
"""Target wall time of one chunk (s). A Dask task costs ~10-25 ms of scheduler and worker time on
a busy 2-core machine (measured), as much as a short isolator run, so short runs travel in
groups of about this duration; long runs (a vehicle's harmonic run near a wheel resonance takes
tens of seconds) travel one by one."""
IN_FLIGHT_PER_WORKER = 2
"""Chunks submitted per worker thread at a time: the one it runs and the next, so that a worker
never waits for a scheduler round trip, and no more, so that the chunks go to whichever worker
is free (a dynamic schedule: the load balances whatever the tasks' costs and order)."""
TAIL_CHUNKS_PER_WORKER = 4
"""A chunk holds at most the remaining tasks / (this x workers): the last chunks are small, so
the workers finish together."""


def chunk_size(n_remaining: int, n_workers: int, seconds_per_task: float | None) -> int:
    """Tasks in the next chunk: 1 until a task's cost has been measured (``seconds_per_task``
    None), then about :data:`CHUNK_SECONDS` of work, at most the remaining tasks over
    :data:`TAIL_CHUNKS_PER_WORKER` chunks per worker, at least 1."""
    if seconds_per_task is None:
        return 1
    by_cost = int(CHUNK_SECONDS / max(seconds_per_task, 1e-6))
    by_tail = n_remaining // (TAIL_CHUNKS_PER_WORKER * max(1, n_workers))
    return max(1, min(by_cost, by_tail))


def pmap(
    fn: Callable,
    tasks: Sequence[dict],
    fmu_path: str,
    cache: "Cache | str | os.PathLike | None" = None,
    desc: str = "runs",
    progress: bool = True,
    n_jobs: int | None = None,
    scheduler: str | None = None,
) -> list:
    """``[fn(**t) for t in tasks]`` on the Dask cluster (see the module), cached; results in task
    order. Raises :class:`SweepError` after all tasks finished if any failed."""
    if cache is not None and not isinstance(cache, Cache):
        cache = Cache(cache)
    results: list = [None] * len(tasks)
    todo = list(range(len(tasks)))
    keys: list[str | None] = [None] * len(tasks)
    if cache is not None:
        fkey = _fmu.load(fmu_path).cache_key()
        todo = []
        for i, t in enumerate(tasks):
            keys[i] = cache.key(fn, fkey, t)
            r = cache.get(keys[i])
            if r is None:
                todo.append(i)
            else:
                results[i] = r
    failures: list[Failure] = []

    def done(i: int, value: object) -> None:
        results[i] = value
        if cache is not None:
            cache.put(keys[i], value)
        bar.update()

    remote = scheduler_address(scheduler) is not None
    serial = not todo or (not remote and (n_jobs == 1 or len(todo) == 1))
    bar = tqdm(total=len(todo), desc=desc, disable=not progress or not todo, leave=False, mininterval=2.0)
    try:
        if serial:
            for i in todo:
                try:
                    value = fn(**tasks[i])
                except Exception as e:
                    failures.append(Failure(i, tasks[i], e, traceback.format_exc()))
                    bar.update()
                    continue
                done(i, value)
        else:
            from distributed import as_completed

            c = client(n_jobs, scheduler)
            workers = sum(c.nthreads().values()) or 1
            pending = list(todo)  # in task order; chunks are taken from the front
            futures: dict = {}
            measured = [0.0, 0]  # seconds, tasks finished

            def submit(ac: object) -> None:
                while pending and len(futures) < IN_FLIGHT_PER_WORKER * workers:
                    per_task = measured[0] / measured[1] if measured[1] else None
                    size = chunk_size(len(pending), workers, per_task)
                    idx, pending[:size] = pending[:size], []
                    fut = c.submit(_run_chunk, fn, [tasks[i] for i in idx], pure=False)
                    futures[fut] = idx
                    ac.add(fut)

            ac = as_completed([], loop=c.loop, with_results=True, raise_errors=False)
            try:
                submit(ac)
                # results are fetched in the background as chunks finish (with_results)
                for fut, value in ac:
                    idx = futures.pop(fut)
                    if fut.status == "error":  # the chunk itself failed (e.g. KilledWorker)
                        tb = "".join(traceback.format_tb(fut.traceback()))
                        for i in idx:
                            failures.append(Failure(i, tasks[i], fut.exception(), tb))
                            bar.update()
                    else:
                        for i, (ok, v, tb, dt) in zip(idx, value):
                            measured[0] += dt
                            measured[1] += 1
                            if ok:
                                done(i, v)
                            else:
                                failures.append(Failure(i, tasks[i], v, tb))
                                bar.update()
                    fut.release()
                    submit(ac)
            finally:
                for fut in futures:
                    if not fut.done():
                        fut.cancel()
    finally:
        bar.close()
    if failures:
        failures.sort(key=lambda f: f.index)
        raise SweepError(failures, results) from failures[0].error
    return results
