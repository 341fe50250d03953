"""Reduced-grid data sets of the Chapter 5 experiments, computed once per process.

The claim tests (tests/python/test_claims_*.py) share these: each data set runs the FMU once per
pytest process, in parallel, without the disk cache (a test must exercise the FMU it tests).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import experiments as X
from .fmu import default_fmu

TEST_GRID = np.array([0.15, 0.25, 0.4, 0.6, 0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0])
"""Frequencies (Hz) of the claim tests: the resonance at 0.05 Hz spacing, a few points below
(lock-up) and above (isolation range) and the top of the thesis's band."""
TEST_BETA_RATIOS = (1.0, 0.5, 0.2, 0.1, 0.05, 0.01)


def isolator_path() -> str:
    return str(default_fmu("HydropneumaticIsolator"))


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
