"""Helpers of the SSP system tests: one child process per engine (``masters.py``), the
engines started together (each keeps a core busy)."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

MASTERS = pathlib.Path(__file__).with_name("masters.py")
ENGINES = ("libcosim", "ecos", "fmpy")


def child_tmpdir(engine: str, tmp_path: pathlib.Path, tag: str = "") -> pathlib.Path:
    """The ``TMPDIR`` of the child process :func:`start` runs ``engine`` in: under pytest's
    temporary directory, so that whatever a master leaves there (``masters.py`` removes what a
    run creates) does not accumulate in the system's."""
    return tmp_path / f"{engine}{tag}.tmp"


def start(engine: str, spec: dict, tmp_path: pathlib.Path, tag: str = "") -> tuple[subprocess.Popen, pathlib.Path]:
    """Start ``masters.py`` on ``spec`` in a child process; its result file."""
    spec_file, result_file = tmp_path / f"{engine}{tag}.json", tmp_path / f"{engine}{tag}.result.json"
    spec_file.write_text(json.dumps(spec))
    tmp = child_tmpdir(engine, tmp_path, tag)
    tmp.mkdir(exist_ok=True)
    env = dict(os.environ, TMPDIR=str(tmp))
    cmd = [sys.executable, str(MASTERS), engine, str(spec_file), str(result_file)]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env), result_file


def finish(engine: str, started: tuple[subprocess.Popen, pathlib.Path], timeout: float = 900) -> dict:
    """The result of a run :func:`start` began; the test fails with the master's output if it
    failed."""
    p, result_file = started
    stdout, stderr = p.communicate(timeout=timeout)
    if p.returncode != 0 or not result_file.is_file():
        pytest.fail(f"{engine} run failed (exit {p.returncode}):\n{stdout[-3000:]}\n{stderr[-3000:]}")
    return json.loads(result_file.read_text())


def run_master(engine: str, spec: dict, tmp_path: pathlib.Path) -> dict:
    """One spec (or ``{"runs": [...]}``) in ``engine``, in a child process."""
    return finish(engine, start(engine, spec, tmp_path))


def run_engines(runs: dict[str, list[dict]], tmp_path: pathlib.Path) -> dict[str, list[dict]]:
    """``{engine: [spec, ...]}`` → ``{engine: [result, ...]}`` (results as numpy arrays), the
    engines started together."""
    started = {engine: start(engine, {"runs": specs}, tmp_path) for engine, specs in runs.items()}
    out = {}
    for engine, job in started.items():
        results = finish(engine, job)["runs"]
        for r in results:
            assert "error" not in r, (engine, r)
        out[engine] = [{k: np.asarray(v) for k, v in r.items()} for r in results]
    return out
