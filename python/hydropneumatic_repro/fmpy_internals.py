"""The two uses of fmpy below its public API, in one place.

fmpy's public API (``read_model_description``, ``extract``, ``fmpy.fmi2.FMU2Slave`` and its
``instantiate``/``setReal``/``doStep``/... methods) covers everything else the package does. Two
things it does not offer, and this module does them with fmpy's ctypes layer, checked against
FMPy 0.3.32 (pinned in tests/python/requirements.txt; pyproject.toml bounds fmpy below 0.4):

- a logger per instance: ``FMU2Slave.instantiate(callbacks=...)`` accepts a callback structure,
  but fmpy builds it only with its own logger, a native formatting proxy that keeps ONE
  process-wide pointer to the Python logger registered last (every instance's messages would
  reach the newest instance, and a freed instance's logger would be called). :func:`callbacks`
  builds the structure with our logger and fmpy's ``calloc``/``free`` (``fmpy.fmi2``'s names);
- reading and writing a fixed set of Reals through pre-allocated buffers, and stepping, at the
  cost of the C call: ``FMU2Slave.getReal``, ``setReal`` and ``setRealInputDerivatives`` allocate
  their ctypes arrays on every call, and every call of fmpy's goes through two Python wrappers and
  a logging hook, which together cost more than the step itself in the sweeps.
  :class:`RealReader`, :class:`RealWriter` and :class:`Stepper` call the ctypes functions fmpy
  loaded (``FMU2Slave._functions``, with the argument types fmpy set) with buffers allocated once,
  and check the status as fmpy does (above ``fmi2Warning``: :class:`FMICallException`).
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Integer,
    fmi2Real,
    fmi2ValueReference,
    free,
)

__all__ = ["FMICallException", "Callbacks", "callbacks", "RealReader", "RealWriter", "Stepper"]

#: fmi2Status values above this are errors (fmi2Warning = 1).
_WARNING = 1


def _raw(fmu: FMU2Slave, name: str) -> Callable[..., int]:
    """The ctypes function ``name`` as fmpy loaded it (argument and result types set)."""
    return fmu._functions[name]


def _check(name: str, status: int) -> None:
    if status > _WARNING:
        raise FMICallException(function=name, status=status)


Logger = Callable[[object, bytes, int, bytes, bytes], None]
"""(environment, instance name, status, category, message) as the FMU calls it."""


class Callbacks:
    """An ``fmi2CallbackFunctions`` and the ctypes thunks it points to (kept alive together)."""

    def __init__(self, logger: Logger):
        self.logger = fmi2CallbackLoggerTYPE(logger)
        self.structure = fmi2CallbackFunctions()
        self.structure.logger = self.logger
        self.structure.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.structure.freeMemory = fmi2CallbackFreeMemoryTYPE(free)


def callbacks(logger: Logger) -> Callbacks:
    """The callback structure for ``FMU2Slave.instantiate(callbacks=c.structure)``, with ``logger``."""
    return Callbacks(logger)


class RealReader:
    """``fmi2GetReal`` of fixed value references into a buffer allocated once."""

    def __init__(self, fmu: FMU2Slave, vrs: Sequence[int]):
        self._fmu = fmu
        self._get = _raw(fmu, "fmi2GetReal")
        self._n = len(vrs)
        self._vr = (fmi2ValueReference * self._n)(*vrs)
        self._val = (fmi2Real * self._n)()
        self._view = np.ctypeslib.as_array(self._val)

    def read(self) -> np.ndarray:
        """The current values (a view of the buffer: copy it to keep it past the next read)."""
        _check("fmi2GetReal", self._get(self._fmu.component, self._vr, self._n, self._val))
        return self._view


class RealWriter:
    """``fmi2SetReal`` and first-order ``fmi2SetRealInputDerivatives`` of fixed value references,
    through buffers allocated once."""

    def __init__(self, fmu: FMU2Slave, vrs: Sequence[int]):
        self._fmu = fmu
        self._set = _raw(fmu, "fmi2SetReal")
        self._set_der = _raw(fmu, "fmi2SetRealInputDerivatives")
        self._n = len(vrs)
        self._vr = (fmi2ValueReference * self._n)(*vrs)
        self._order = (fmi2Integer * self._n)(*([1] * self._n))
        self._val = (fmi2Real * self._n)()
        self._der = (fmi2Real * self._n)()
        self._val_view = np.ctypeslib.as_array(self._val)
        self._der_view = np.ctypeslib.as_array(self._der)

    def set_all(self, value: float, derivative: float) -> None:
        """Every input to ``value`` with the time derivative ``derivative``."""
        self._val_view.fill(value)
        self._der_view.fill(derivative)
        c = self._fmu.component
        _check("fmi2SetReal", self._set(c, self._vr, self._n, self._val))
        _check("fmi2SetRealInputDerivatives", self._set_der(c, self._vr, self._n, self._order, self._der))


class Stepper:
    """``fmi2DoStep`` (no set of prior state: ``noSetFMUStatePriorToCurrentPoint`` true)."""

    def __init__(self, fmu: FMU2Slave):
        self._fmu = fmu
        self._step = _raw(fmu, "fmi2DoStep")

    def step(self, t: float, h: float) -> None:
        _check("fmi2DoStep", self._step(self._fmu.component, t, h, 1))
