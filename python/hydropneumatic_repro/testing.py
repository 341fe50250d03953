"""The data sets of the claim tests, computed once per pytest process.

The claim tests (tests/python/test_claims_ch5.py, test_claims_ch6.py) share these. Each data set
runs the packaged FMUs once per process, in parallel, without the disk cache: a test must
exercise the FMU it tests, never a stored result of an older one.

Grids: the tests use the report's grids and run settings, so the tests' numbers are the report's
numbers. The isolator's sweeps are cheap (about 10 s for all 13 variants on 2 cores); the vehicle's
take about 2 minutes, most of it in the runs near the almost undamped wheel resonances (up to 200
simulated seconds each), where the sharp, aperiodic peaks make any coarser grid change verdicts.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import experiments as X
from .fmu import default_fmu

TEST_GRID = X.FULL_GRID
"""Isolator frequencies (Hz) of the claim tests: the report's grid."""
TEST_BETA_RATIOS = X.BETA_RATIOS


TEST_VEHICLE_GRID = X.VEHICLE_GRID
"""Vehicle frequencies (Hz) of the claim tests: the report's grid."""


def isolator_path() -> str:
    return str(default_fmu("HydropneumaticIsolator"))


def vehicle_path() -> str:
    return str(default_fmu("TrackedVehicle"))


@lru_cache(maxsize=None)
def shocks():
    return X.shocks(("HP", "linear", "compressible"), fmu=isolator_path(), progress=False)


@lru_cache(maxsize=None)
def sweeps(variants: tuple[str, ...]):
    return X.sweeps(variants, TEST_GRID, fmu=isolator_path(), progress=False)


ALL_SWEEPS = tuple(X.VARIANTS)


@lru_cache(maxsize=None)
def all_sweeps():
    return sweeps(ALL_SWEEPS)


@lru_cache(maxsize=None)
def beta_spectra():
    return X.beta_spectra(ratios=TEST_BETA_RATIOS, fmu=isolator_path(), progress=False)


@lru_cache(maxsize=None)
def parameter_shocks():
    return X.parameter_shocks(fmu=isolator_path(), progress=False)


@lru_cache(maxsize=None)
def linearized():
    return X.linearized(TEST_GRID)


@lru_cache(maxsize=None)
def vehicle_sweeps():
    """Transmissibilities keyed (configuration, Y) for both sizings and both amplitudes (N17, N19)."""
    return X.vehicle_sweeps(freqs=TEST_VEHICLE_GRID, fmu=vehicle_path(), progress=False)


@lru_cache(maxsize=None)
def bumps():
    """The 2 x 2 bump matrix for the conventional vehicle and both HP sizings (N17, N18)."""
    return X.bump_matrix(fmu=vehicle_path(), progress=False)


def expect(v, holds: str, numbers: dict | None = None, rel: float = 0.01) -> None:
    """Assert a verdict statement by statement and its numbers.

    ``holds`` has one letter per statement of the claim, in the order of ``v.parts``: ``Y`` where
    our model reproduces the statement, ``N`` where it departs (the test then pins what the model
    does show through ``numbers``). ``numbers`` maps a key of ``v.numbers`` to its measured value,
    checked to ``rel`` (relative), or to ``(value, abs_tol)``.
    """
    got = "".join("Y" if ok else "N" for ok in v.parts.values())
    listing = "\n".join(f"  {'Y' if ok else 'N'}  {k}" for k, ok in v.parts.items())
    assert got == holds, f"{v.claim} [{v.reading}]: expected {holds}, measured {got}\n{listing}\n{v.detail}"
    bad = []
    for key, want in (numbers or {}).items():
        have = v.numbers[key]
        value, tol = want if isinstance(want, tuple) else (want, rel * abs(want))
        if not abs(have - value) <= tol:
            bad.append(f"  {key} = {have:.6g}, expected {value:.6g} +- {tol:.3g}")
    assert not bad, f"{v.claim} [{v.reading}]:\n" + "\n".join(bad) + f"\n{v.detail}"
