"""Sweeps on Dask (hydropneumatic_repro.parallel): the same results as a serial loop, bit for bit, on
a LocalCluster and on a scheduler and workers started as separate processes; a worker killed in
the middle of a sweep changes nothing; a failing run is reported with its parameters while the
others complete. The tasks are real isolator FMU runs (harmonic excitation, a fixed number of
periods)."""

import contextlib
import math
import os
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from distributed import Client
from hydropneumatic_repro import isolator, parallel
from hydropneumatic_repro.parallel import Cache, SweepError, pmap

#: The `dask` command of this interpreter's environment.
DASK = str(Path(sys.executable).with_name("dask"))
PYTHON_DIR = str(Path(__file__).resolve().parents[2] / "python")


def identical(a: object, b: object) -> bool:
    """Equal structure, and every number and array bit for bit."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(identical(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(identical(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    if isinstance(a, float):
        return isinstance(b, float) and struct.pack("d", a) == struct.pack("d", b)
    return a == b


def harmonic_tasks(n: int, seconds: float) -> tuple[str, list[dict]]:
    """n isolator runs at frequencies 0.5-3 Hz, each ``seconds`` of simulated time (whole periods)."""
    freqs = [0.5 + 2.5 * k / max(n - 1, 1) for k in range(n)]
    path, tasks = isolator.harmonic_tasks(freqs)
    for t in tasks:
        periods = max(3, math.ceil(seconds * t["f"]))
        t.update(min_periods=periods, max_periods=periods)
    return path, tasks


@pytest.fixture(scope="module")
def serial():
    path, tasks = harmonic_tasks(12, 30.0)
    return (
        path,
        tasks,
        pmap(isolator.harmonic_task, tasks, fmu_path=path, n_jobs=1, progress=False),
    )


def test_local_cluster_of_two_workers_equals_the_serial_loop(serial):
    path, tasks, expected = serial
    got = pmap(isolator.harmonic_task, tasks, fmu_path=path, n_jobs=2, progress=False)
    c = parallel.client(2)
    assert len(c.scheduler_info()["workers"]) == 2
    assert identical(got, expected)


def test_the_local_cluster_keeps_its_housekeeping_slow_in_every_process():
    """The LocalCluster's idle settings (parallel.client) are in force in the scheduler and in
    every worker process, including those the nanny restarts: a 1 s event-loop tick, a 5 s
    system monitor (Dask's defaults: 20 ms and 500 ms) and no stack sampling."""
    c = parallel.client(2)

    def periods(dask_scheduler=None, dask_worker=None) -> dict:
        server = dask_scheduler or dask_worker
        return {k: pc.callback_time for k, pc in server.periodic_callbacks.items()}

    def check(p: dict) -> None:
        assert p["tick"] == 1000 and p["monitor"] == 5000, p
        assert not any(k.startswith("profile") for k in p), p

    check(c.run_on_scheduler(lambda dask_scheduler: periods(dask_scheduler=dask_scheduler)))
    for restarted in (False, True):
        if restarted:
            c.restart()
        workers = c.run(lambda dask_worker: periods(dask_worker=dask_worker))
        assert len(workers) == 2
        for p in workers.values():
            check(p)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stop_cluster(address: str, procs: list[subprocess.Popen], grace: float = 10.0) -> None:
    """Stop a cluster of `dask scheduler` and `dask worker --no-nanny` processes as Dask's client
    does (``Client.shutdown``: the scheduler closes every worker, then itself) and wait for the
    processes to end; one still running after ``grace`` seconds is terminated, then killed.

    Not SIGTERM to every process at once: the `dask worker` command closes only nannies on a
    signal, and without one it leaves its worker to the cancellation of the event loop's tasks.
    When the scheduler, signalled too, tells the worker to close at the same moment, that close is
    cancelled half-way and a task of it never ends: the process hung until killed after the
    wait (10 s, in one teardown out of three or so)."""
    if procs and procs[0].poll() is None:  # the scheduler is the first process
        with contextlib.suppress(OSError, TimeoutError):
            with Client(address, timeout=grace) as c:
                c.shutdown()
    deadline = time.monotonic() + grace
    for p in procs:
        try:
            p.wait(timeout=max(deadline - time.monotonic(), 0.1))
        except subprocess.TimeoutExpired:
            p.terminate()
            try:
                p.wait(timeout=grace)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


@contextlib.contextmanager
def dask_cluster(tmp_path: Path):
    """A `dask scheduler` and two `dask worker` processes (no nanny: killing a worker's process
    kills the worker) on loopback, their scratch space under ``tmp_path``; yields (address,
    {worker pid: process}); all stopped after (:func:`stop_cluster`)."""
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    # Temporary files under tmp_path too: a worker killed by the test leaves its extracted FMU.
    (tmp_path / "tmp").mkdir(exist_ok=True)
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([PYTHON_DIR, os.environ.get("PYTHONPATH", "")]),
        "TMPDIR": str(tmp_path / "tmp"),
    }
    procs = []
    logs = []

    def start(args: list[str], name: str) -> subprocess.Popen:
        log = (tmp_path / f"{name}.log").open("w")
        logs.append(log)
        p = subprocess.Popen(args, env=env, stdout=log, stderr=subprocess.STDOUT)
        procs.append(p)
        return p

    try:
        start(
            [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port)] + ["--no-dashboard"],
            "scheduler",
        )
        workers = {}
        for k in range(2):
            w = start(
                [DASK, "worker", address, "--nthreads", "1", "--no-nanny"]
                + ["--host", "127.0.0.1", "--name", f"w{k}", "--no-dashboard"]
                + ["--local-directory", str(tmp_path / f"worker{k}")],
                f"worker{k}",
            )
            workers[w.pid] = w
        with Client(address, timeout=60) as c:
            c.wait_for_workers(2, timeout=60)
        yield address, workers
    finally:
        parallel.disconnect(address)  # the package's client of this scheduler
        stop_cluster(address, procs)
        for log in logs:
            log.close()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    with dask_cluster(tmp_path_factory.mktemp("dask")) as c:
        yield c


@pytest.fixture
def fresh_cluster(tmp_path):
    with dask_cluster(tmp_path) as c:
        yield c


def test_scheduler_and_worker_processes_give_the_serial_result(serial, cluster):
    path, tasks, expected = serial
    address, workers = cluster
    got = pmap(isolator.harmonic_task, tasks, fmu_path=path, scheduler=address, progress=False)
    assert identical(got, expected)
    with Client(address) as c:
        pids = set(c.run(os.getpid).values())
    assert pids == set(workers)


def test_the_environment_variable_selects_the_scheduler(serial, cluster, monkeypatch):
    path, tasks, expected = serial
    address, _ = cluster
    monkeypatch.setenv(parallel.SCHEDULER_ENV, address)
    assert parallel.scheduler_address() == address
    got = pmap(isolator.harmonic_task, tasks[:3], fmu_path=path, progress=False)
    assert identical(got, expected[:3])
    assert address in parallel._CLIENTS


def test_a_worker_killed_mid_sweep_does_not_change_the_result(serial, fresh_cluster, tmp_path):
    path, tasks, expected = serial
    address, workers = fresh_cluster
    cache = Cache(tmp_path / "cache")  # each finished task lands here: the sweep's progress
    out: dict = {}

    def sweep() -> None:
        try:
            out["result"] = pmap(
                isolator.harmonic_task,
                tasks,
                fmu_path=path,
                cache=cache,
                scheduler=address,
            )
        except BaseException as e:  # noqa: BLE001 - reported by the main thread
            out["error"] = e

    th = threading.Thread(target=sweep)
    th.start()
    with Client(address) as c:
        deadline = time.monotonic() + 120
        while len(list(cache.dir.glob("*.pkl"))) < 2 and time.monotonic() < deadline:
            time.sleep(0.05)
        # kill the worker that is running a task now
        victim = None
        while victim is None and time.monotonic() < deadline:
            pids = c.run(os.getpid)
            busy = [pids[a] for a, keys in c.processing().items() if keys and a in pids]
            victim = busy[0] if busy else None
            if victim is None:
                time.sleep(0.02)
        assert victim is not None, "no worker was running a task"
        done_at_kill = len(list(cache.dir.glob("*.pkl")))
        os.kill(victim, signal.SIGKILL)
        workers[victim].wait(timeout=30)
        th.join(timeout=300)
        assert not th.is_alive()
        assert len(c.scheduler_info()["workers"]) == 1
    assert "error" not in out, out.get("error")
    assert 2 <= done_at_kill < len(tasks), "the kill did not land in the middle of the sweep"
    assert identical(out["result"], expected)


# one run per Dask task; after the first runs, chunks of two (the failing run shares its chunk)
@pytest.mark.parametrize("chunk_seconds,tail_chunks", [(0.0, 4), (1e9, 1)], ids=["chunks of 1", "chunks of 2"])
def test_a_failing_run_is_reported_with_its_parameters_and_the_others_complete(
    serial, tmp_path, monkeypatch, chunk_seconds, tail_chunks
):
    monkeypatch.setattr(parallel, "CHUNK_SECONDS", chunk_seconds)
    monkeypatch.setattr(parallel, "TAIL_CHUNKS_PER_WORKER", tail_chunks)
    path, tasks, expected = serial
    bad = dict(tasks[4], params={**tasks[4]["params"], "strut.A_p": float("nan")})
    mixed = tasks[:4] + [bad] + tasks[5:8]
    cache = Cache(tmp_path / "cache")
    with pytest.raises(SweepError) as info:
        pmap(
            isolator.harmonic_task,
            mixed,
            fmu_path=path,
            cache=cache,
            n_jobs=2,
            progress=False,
        )
    err = info.value
    assert [f.index for f in err.failures] == [4]
    assert "strut.A_p" in str(err) and "nan" in str(err)
    assert identical(err.results[:4], expected[:4]) and identical(err.results[5:], expected[5:8])
    assert err.results[4] is None
    assert cache.misses == len(mixed) and len(list(cache.dir.glob("*.pkl"))) == len(mixed) - 1


def test_chunk_size_follows_the_measured_cost_and_shrinks_at_the_tail():
    # before a cost is known: one task per chunk
    assert parallel.chunk_size(1000, 2, None) == 1
    # short tasks: about CHUNK_SECONDS of work per chunk
    assert parallel.chunk_size(1000, 2, parallel.CHUNK_SECONDS / 10) == 10
    # long tasks: alone
    assert parallel.chunk_size(1000, 2, 30.0) == 1
    # near the end: at most remaining / (TAIL_CHUNKS_PER_WORKER x workers), at least 1
    tail = parallel.TAIL_CHUNKS_PER_WORKER
    assert parallel.chunk_size(8 * tail, 2, 1e-6) == 4
    assert parallel.chunk_size(1, 2, 1e-6) == 1


def test_the_schedule_is_dynamic_a_long_task_does_not_hold_back_the_others():
    # One long task (sleep 3 s) first and 30 short ones (20 ms): the worker that runs the long
    # one must not also be handed a share of the short ones in advance (a static assignment of
    # the batch makes the others wait behind it); the other worker runs (nearly) all of them.
    # Each task reports the pid of the process that ran it (the shell's parent: the worker).
    def task(seconds: float) -> dict:
        return dict(args=["sh", "-c", f"sleep {seconds}; echo $PPID"], capture_output=True, text=True, check=True)

    tasks = [task(3.0)] + [task(0.02) for _ in range(30)]
    out = pmap(subprocess.run, tasks, fmu_path="", n_jobs=2, progress=False)
    pids = [int(r.stdout) for r in out]
    long_worker = pids[0]
    assert len(set(pids)) == 2, "both workers ran tasks"
    assert pids.count(long_worker) <= 3, pids
