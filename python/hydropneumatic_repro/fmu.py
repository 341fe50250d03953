"""Thin, fast access to our co-simulation FMUs through fmpy.

An :class:`FmuModel` is the extracted FMU and its parsed modelDescription, made once per process
and path (:func:`load`) and deleted when the process exits. An :class:`Instance` is one
``fmpy.fmi2.FMU2Slave``, instantiated once and reused for any number of runs: each
:meth:`Instance.start` after the first calls ``fmi2Reset``.
Parameters are set by FMU variable name; enumerations accept their item names
(``spring="linear"``). Log messages are collected per run instead of printed, and a failed FMI
call raises :class:`SimulationError` carrying them.
"""

from __future__ import annotations

import atexit
import hashlib
import multiprocessing.util
import os
import shutil
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .fmpy_internals import FMICallException, RealReader, RealWriter, Stepper, callbacks

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


class SimulationError(RuntimeError):
    """An FMI call failed; ``messages`` holds what the FMU logged during the run."""

    def __init__(self, what: str, messages: Sequence[str]):
        text = what + ("\n  " + "\n  ".join(messages) if messages else "")
        super().__init__(text)
        self.messages = list(messages)


DIST_ENV = "HYDROPNEUMATIC_DIST"
"""Environment variable naming the directory of the ``.fmu`` files."""

PACKAGE_FMUS = Path(__file__).resolve().parent / "fmus"
"""FMUs shipped inside the installed package (a wheel built with them copied here)."""


def repo_root() -> Path | None:
    """The repository root when the package is a source checkout (``python/`` inside it), else None."""
    here = Path(__file__).resolve()
    for parent in here.parents:
        if (parent / "Cargo.toml").is_file() and (parent / "modelDescription").is_dir():
            return parent
    return None


def fmu_dirs() -> list[Path]:
    """Where :func:`default_fmu` looks, in order: ``$HYDROPNEUMATIC_DIST`` (when set, only there),
    else the package's own ``fmus/`` and the source checkout's ``dist/`` (never the working directory)."""
    env = os.environ.get(DIST_ENV)
    if env:
        return [Path(env)]
    root = repo_root()
    return [PACKAGE_FMUS] + ([root / "dist"] if root is not None else [])


def default_fmu(identifier: str) -> Path:
    """Path of ``<identifier>.fmu`` in the first of :func:`fmu_dirs` that has it.

    When none has it, the path in the first directory (loading it then fails with a message that
    names every place searched). Every runner also takes an explicit ``fmu=`` path.
    """
    dirs = fmu_dirs()
    for d in dirs:
        if (d / f"{identifier}.fmu").is_file():
            return d / f"{identifier}.fmu"
    return dirs[0] / f"{identifier}.fmu"


@dataclass
class Variable:
    name: str
    vr: int
    type: str  # Real | Integer | Boolean | Enumeration | String
    causality: str
    variability: str
    start: object
    declared_type: str | None


def mode_selector_types(model_description: Path) -> dict[str, str]:
    """Mode selector name -> its enumeration type: the Integer parameters whose codes are the items
    of an Enumeration of TypeDefinitions, tied to it by our vendor annotation
    ``<Tool name="hydropneumatic"><Items enumeration="..."/></Tool>`` (fmpy does not read it)."""
    import xml.etree.ElementTree as ET

    out = {}
    for sv in ET.parse(model_description).getroot().iter("ScalarVariable"):
        for tool in sv.iterfind("Annotations/Tool[@name='hydropneumatic']"):
            items = tool.find("Items")
            if items is not None:
                out[sv.get("name")] = items.get("enumeration")
    return out


class FmuModel:
    """An extracted FMU with its variables; shared by every instance of the process."""

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path).resolve()
        if not self.path.is_file():
            searched = ", ".join(str(d) for d in fmu_dirs())
            raise FileNotFoundError(
                f"FMU not found: {self.path} (pass fmu=, set ${DIST_ENV}, or build the FMUs with `cargo xtask dist`;"
                f" default search: {searched})"
            )
        self.md = read_model_description(str(self.path))
        self.guid: str = self.md.guid
        self.identifier: str = self.md.coSimulation.modelIdentifier
        self.model_name: str = self.md.modelName
        self.digest = hashlib.sha256(self.path.read_bytes()).hexdigest()
        #: The process that extracted the FMU: the one to delete it (a forked child inherits
        #: the parent's models and must leave them).
        self.owner = os.getpid()
        self.unzipdir = extract(str(self.path))
        self.enums: dict[str, dict[str, int]] = {}
        for td in self.md.typeDefinitions:
            if getattr(td, "type", None) == "Enumeration":
                self.enums[td.name] = {it.name: int(it.value) for it in td.items}
        self.log_categories: list[str] = [c.name for c in getattr(self.md, "logCategories", [])]
        self.variables: dict[str, Variable] = {}
        items_of = mode_selector_types(Path(self.unzipdir) / "modelDescription.xml")
        for v in self.md.modelVariables:
            self.variables[v.name] = Variable(
                name=v.name,
                vr=int(v.valueReference),
                type=v.type,
                causality=v.causality,
                variability=v.variability,
                start=v.start,
                declared_type=v.declaredType.name if v.declaredType is not None else items_of.get(v.name),
            )

    def var(self, name: str) -> Variable:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.model_name} has no variable '{name}'") from None

    def encode(self, name: str, value: object) -> tuple[Variable, object]:
        """The variable and the FMI value for ``value`` (enumeration item names are translated)."""
        v = self.var(name)
        if v.type == "Enumeration" or (v.type == "Integer" and v.declared_type in self.enums):
            if isinstance(value, str):
                items = self.enums.get(v.declared_type or "", {})
                if value not in items:
                    raise ValueError(f"{name}: '{value}' is not one of {sorted(items)}")
                return v, items[value]
            return v, int(value)
        if v.type == "Integer":
            return v, int(value)
        if v.type == "Boolean":
            return v, bool(value)
        if v.type == "String":
            return v, str(value)
        return v, float(value)

    def start_value(self, name: str) -> float:
        v = self.var(name)
        return float(v.start) if v.start is not None else float("nan")

    def cache_key(self) -> str:
        """GUID (the interface) and the digest of the packaged file (the physics inside)."""
        return f"{self.guid}:{self.digest[:16]}"

    def cleanup(self) -> None:
        shutil.rmtree(self.unzipdir, ignore_errors=True)


_MODELS: dict[Path, FmuModel] = {}
_LOAD_LOCK = threading.Lock()


_EXIT_HOOK_PID: int | None = None


def remove_extracted() -> None:
    """Delete the extracted copy of every FMU this process loaded (run when it exits)."""
    with _LOAD_LOCK:
        mine = [k for k, m in _MODELS.items() if m.owner == os.getpid()]
        models = [_MODELS.pop(k) for k in mine]
    for m in models:
        m.cleanup()


def _remove_at_exit() -> None:
    """Have :func:`remove_extracted` run when this process exits: through ``atexit`` in a main
    process, and through multiprocessing's own exit function in its children (a Dask
    LocalCluster's workers), which leave by ``os._exit`` and skip ``atexit``. Without it every
    process that runs an FMU leaves a copy (2 MB for the isolator) in the temporary directory."""
    global _EXIT_HOOK_PID
    if _EXIT_HOOK_PID != os.getpid():
        _EXIT_HOOK_PID = os.getpid()
        atexit.register(remove_extracted)
        multiprocessing.util.Finalize(None, remove_extracted, exitpriority=0)


def load(path: str | os.PathLike) -> FmuModel:
    """The process-wide :class:`FmuModel` for ``path`` (extracted on first use, deleted when the
    process exits)."""
    key = Path(path).resolve()
    with _LOAD_LOCK:  # worker threads must not extract the same FMU twice
        m = _MODELS.get(key)
        if m is None:
            _remove_at_exit()
            m = FmuModel(key)
            _MODELS[key] = m
    return m


def unload(path: str | os.PathLike) -> None:
    """Forget the :class:`FmuModel` of ``path`` and delete its extracted files (its instances
    freed first): for FMUs of a temporary directory, such as an SSP file's."""
    m = _MODELS.pop(Path(path).resolve(), None)
    if m is not None:
        m.cleanup()


class Recorder:
    """Pre-allocated ``fmi2GetReal`` of a fixed set of outputs (no per-call allocation)."""

    def __init__(self, inst: Instance, names: Sequence[str]):
        self.names = list(names)
        self._reader = RealReader(inst.fmu, [inst.model.var(n).vr for n in self.names])

    def read(self) -> np.ndarray:
        """The outputs now, in the order of ``names`` (a reused buffer: copy to keep)."""
        return self._reader.read()


class Driver:
    """Pre-allocated ``fmi2SetReal`` + ``fmi2SetRealInputDerivatives`` of a fixed set of inputs."""

    def __init__(self, inst: Instance, names: Sequence[str]):
        self.names = list(names)
        self._writer = RealWriter(inst.fmu, [inst.model.var(n).vr for n in self.names])

    def set_all(self, value: float, derivative: float) -> None:
        """Every input of ``names`` to ``value``, with the time derivative ``derivative``."""
        self._writer.set_all(value, derivative)


class Instance:
    """One FMU instance reused across runs (``fmi2Reset`` between them)."""

    def __init__(self, model: FmuModel | str | os.PathLike, name: str = "repro"):
        self.model = model if isinstance(model, FmuModel) else load(model)
        self.messages: list[str] = []
        self._callbacks = callbacks(self.log)
        # Our own logger, called directly: not fmpy's native formatting proxy, which keeps ONE
        # process-wide pointer to the Python logger last registered (every instance's messages
        # would reach the newest instance, and a freed instance's logger would be called, crashing
        # the process). Our FMUs send fully formatted messages (only `%%` escapes, see log).
        self.fmu = FMU2Slave(
            guid=self.model.guid,
            unzipDirectory=self.model.unzipdir,
            modelIdentifier=self.model.identifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self._callbacks.structure, loggingOn=False)
        self._enable_warnings()
        self._fresh = True
        self._stepper = Stepper(self.fmu)
        self.time = 0.0

    WARNING_CATEGORIES = ("logStatusError", "logStatusWarning")
    """Categories collected in :attr:`messages`: errors and the model's validity warnings
    (cavitation, arm rotation beyond the small-angle range), not the verbose ones."""

    def _enable_warnings(self) -> None:
        # loggingOn = false at instantiation passes errors only; fmi2Reset restores that filter
        cats = [c for c in self.WARNING_CATEGORIES if c in self.model.log_categories]
        if cats:
            self.fmu.setDebugLogging(True, cats)

    def log(self, env: object, instance_name: bytes, status: int, category: bytes, message: bytes) -> None:
        """The FMU's logger callback: the message, decoded, appended to :attr:`messages`."""
        cat = category.decode("utf-8", "replace") if category else ""
        # The message is a printf format without conversions: `%` arrives escaped as `%%`.
        msg = message.decode("utf-8", "replace").replace("%%", "%") if message else ""
        self.messages.append(f"[{STATUS[status] if 0 <= status < 6 else status}] {cat}: {msg}")

    def warnings(self) -> list[str]:
        return [m for m in self.messages if not m.startswith("[OK]")]

    def set(self, values: Mapping[str, object]) -> None:
        """Set variables by name (Real, Integer, Enumeration by value or item name, Boolean,
        String)."""
        reals, ints, bools, strings = ([], []), ([], []), ([], []), ([], [])
        for name, value in values.items():
            v, x = self.model.encode(name, value)
            target = {"Real": reals, "Integer": ints, "Enumeration": ints, "Boolean": bools, "String": strings}[v.type]
            target[0].append(v.vr)
            target[1].append(x)
        try:
            if reals[0]:
                self.fmu.setReal(*reals)
            if ints[0]:
                self.fmu.setInteger(*ints)
            if bools[0]:
                self.fmu.setBoolean(*bools)
            if strings[0]:
                self.fmu.setString(*strings)
        except FMICallException as e:
            raise SimulationError(f"setting {dict(values)} failed: {e}", self.messages) from None

    def get(self, names: Iterable[str]) -> dict[str, float]:
        out = {}
        for n in names:
            v = self.model.var(n)
            if v.type == "Real":
                out[n] = self.fmu.getReal([v.vr])[0]
            elif v.type == "Boolean":
                out[n] = bool(self.fmu.getBoolean([v.vr])[0])
            else:
                out[n] = self.fmu.getInteger([v.vr])[0]
        return out

    def start(
        self,
        parameters: Mapping[str, object] | None = None,
        start_time: float = 0.0,
        stop_time: float | None = None,
        tolerance: float | None = None,
    ) -> None:
        """Reset (unless fresh), set ``parameters``, set up the experiment and initialize."""
        self.enter_initialization(parameters, start_time, stop_time, tolerance)
        self.exit_initialization()

    def enter_initialization(
        self,
        parameters: Mapping[str, object] | None = None,
        start_time: float = 0.0,
        stop_time: float | None = None,
        tolerance: float | None = None,
    ) -> None:
        """The first half of :meth:`start`, up to initialization mode, where a master sets the
        connected inputs before :meth:`exit_initialization`."""
        if not self._fresh:
            self.fmu.reset()
            self._enable_warnings()
        self._fresh = False
        self.messages = []
        try:
            if parameters:
                self.set(parameters)
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
            self.fmu.enterInitializationMode()
        except FMICallException as e:
            raise SimulationError(f"initialization of {self.model.model_name} failed: {e}", self.messages) from None
        self.time = start_time

    def exit_initialization(self) -> None:
        try:
            self.fmu.exitInitializationMode()
        except FMICallException as e:
            raise SimulationError(f"initialization of {self.model.model_name} failed: {e}", self.messages) from None

    def recorder(self, names: Sequence[str]) -> Recorder:
        return Recorder(self, names)

    def driver(self, names: Sequence[str]) -> Driver:
        return Driver(self, names)

    def step(self, t: float, h: float) -> None:
        try:
            self._stepper.step(t, h)
        except FMICallException as e:
            raise SimulationError(f"doStep at t = {t:.6g} s, h = {h:.3g} s failed: {e}", self.messages) from None
        self.time = t + h

    def run(
        self, t_end: float, h: float, names: Sequence[str], t0: float | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Step with a fixed communication step from the current time to ``t_end``.

        Returns (t, Y) with Y[k, j] the output ``names[j]`` at t[k]; the first row is the state at
        the start. Times are t0 + k h (integer count, no drift).
        """
        t0 = self.time if t0 is None else t0
        n = int(round((t_end - t0) / h))
        rec = self.recorder(names)
        Y = np.empty((n + 1, len(names)))
        Y[0] = rec.read()
        for k in range(n):
            self.step(t0 + k * h, h)
            Y[k + 1] = rec.read()
        self.time = t0 + n * h
        return t0 + h * np.arange(n + 1), Y

    def free(self) -> None:
        if not self._fresh:  # never started: nothing to terminate (the FMU would log an error)
            try:
                self.fmu.terminate()
            except Exception:
                pass
        self.fmu.freeInstance()


_INSTANCES: dict[tuple[Path, str, int], Instance] = {}


def instance(path: str | os.PathLike, name: str = "repro") -> Instance:
    """The reusable :class:`Instance` of the FMU at ``path`` of this thread (one per worker
    thread: a Dask worker may run several tasks at once, each needs its own instance)."""
    key = (Path(path).resolve(), name, threading.get_ident())
    inst = _INSTANCES.get(key)
    if inst is None:
        inst = Instance(load(path), name)
        _INSTANCES[key] = inst
    return inst


@dataclass
class RunRecord:
    """Raw time histories of one run plus what the FMU logged."""

    t: np.ndarray
    data: dict[str, np.ndarray]
    messages: list[str] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]
