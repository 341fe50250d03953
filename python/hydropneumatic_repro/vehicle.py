"""Scenario runners of the 7-DOF tracked vehicle (Ch. 4, Ch. 6) on ``TrackedVehicle.fmu``.

Station configurations (``station[i].kind``: torsion_bar = 1, torsion_bar_damper = 2,
hydropneumatic = 3): the thesis's conventional vehicle is (2, 1, 1, 1, 2), its hydropneumatic
vehicle (3, 1, 1, 1, 3) (Ch. 6.1). ``sizing`` selects the static sizing of the struts
(N17 of docs/thesis-misprints.md: ``equilibrium`` or ``thesis_A5``); it has no effect without a strut.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from . import fmu as _fmu
from . import metrics
from .parallel import pmap

IDENTIFIER = "TrackedVehicle"
CONFIGURATIONS = {
    "conventional": (2, 1, 1, 1, 2),
    "hydropneumatic": (3, 1, 1, 1, 3),
}
WHEELS = (1, 2, 3, 4, 5)
BUMP_OUTPUTS = (
    ("y_h", "a_h", "phi_h", "alpha_h", "x")
    + tuple(f"wheel[{i}].y" for i in WHEELS)
    + tuple(f"wheel[{i}].y_R" for i in WHEELS)
    + tuple(f"station[{i}].theta" for i in WHEELS)
)
HARMONIC_OUTPUTS = ("y_h", "a_h", "phi_h", "alpha_h", "wheel[1].y", "wheel[3].y", "wheel[5].y")
TRANSMISSIBILITIES = {
    # output -> (name, normaliser exponent of omega): value / (omega^k Y)  (Ch. 6.2, N19)
    "y_h": ("bounce", 0),
    "a_h": ("bounce_acceleration", 2),
    "phi_h": ("pitch", 0),
    "alpha_h": ("pitch_acceleration", 0),
    "wheel[1].y": ("wheel1", 0),
    "wheel[3].y": ("wheel3", 0),
    "wheel[5].y": ("wheel5", 0),
}


def vehicle_fmu() -> str:
    """Default vehicle FMU path (``dist/TrackedVehicle.fmu`` or ``$HYDROPNEUMATIC_DIST``)."""
    return str(_fmu.default_fmu(IDENTIFIER))


def available(fmu: str | None = None) -> bool:
    from pathlib import Path

    return Path(fmu or vehicle_fmu()).is_file()


def parameters(
    stations: str | Sequence[int] = "hydropneumatic", sizing: str = "equilibrium", overrides: Mapping | None = None
) -> dict:
    kinds = CONFIGURATIONS[stations] if isinstance(stations, str) else tuple(stations)
    if len(kinds) != 5:
        raise ValueError("stations: five station kinds expected")
    p: dict = {f"station[{i}].kind": int(k) for i, k in zip(WHEELS, kinds)}
    p["strut.sizing"] = sizing
    if overrides:
        p.update(overrides)
    return p


@dataclass
class BumpResult:
    """Transient response to a semicircular bump of radius r_B at speed v_x (Ch. 6.4)."""

    r_B: float
    v_x: float
    t: np.ndarray
    data: dict[str, np.ndarray]
    messages: list[str] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def peak(self, name: str) -> tuple[float, float]:
        """(time, |value|) of the largest |output|."""
        tp, v = metrics.peak_abs(self.t, self.data[name])
        return tp, abs(v)

    def settling_time(self, name: str, fraction: float = 0.05) -> float:
        """Last time |output| exceeds ``fraction`` of its peak |output| (the vehicle returns to its
        static equilibrium after the bump, so the final value is 0)."""
        return metrics.settling_time(self.t, self.data[name], fraction * self.peak(name)[1], y_final=0.0)

    def ratios(self) -> dict[str, float]:
        """Peak response ratios of Ch. 6.4 (peak / r_B), absolute peaks, peak times, settling times."""
        out: dict[str, float] = {}
        for name, key in (
            ("y_h", "bounce"),
            ("a_h", "bounce_acceleration"),
            ("phi_h", "pitch"),
            ("alpha_h", "pitch_acceleration"),
            ("wheel[1].y", "wheel1"),
            ("wheel[3].y", "wheel3"),
            ("wheel[5].y", "wheel5"),
        ):
            tp, v = self.peak(name)
            out[f"{key}_peak"] = v
            out[f"{key}_ratio"] = v / self.r_B
            out[f"{key}_t_peak"] = tp
            out[f"{key}_settling"] = self.settling_time(name)
        out["max_arm_rotation"] = max(float(np.max(np.abs(self.data[f"station[{i}].theta"]))) for i in WHEELS)
        return out


def _bump_task(fmu_path: str, r_B: float, v_x: float, x_o: float, params: dict, t_end: float, h: float) -> dict:
    inst = _fmu.instance(fmu_path)
    inst.start({**params, "terrain.kind": "bump", "terrain.r_B": r_B, "terrain.x_o": x_o, "v_x": v_x}, stop_time=t_end)
    names = [n for n in BUMP_OUTPUTS if n in inst.model.variables]
    t, Y = inst.run(t_end, h, names)
    out = {n: Y[:, j].copy() for j, n in enumerate(names)}
    out["t"] = t
    out["messages"] = inst.warnings()
    return out


def run_bumps(
    cases: Sequence[Mapping],
    x_o: float = 2.5,
    t_end: float = 6.0,
    h: float = 1e-3,
    fmu: str | None = None,
    cache: object = None,
    progress: bool | str = True,
    n_jobs: int | None = None,
) -> list[BumpResult]:
    """Several bump runs in parallel; each case holds r_B, v_x and optionally stations, sizing, overrides."""
    path = fmu or vehicle_fmu()
    tasks = [
        dict(
            fmu_path=path,
            r_B=float(c["r_B"]),
            v_x=float(c["v_x"]),
            x_o=x_o,
            params=parameters(c.get("stations", "hydropneumatic"), c.get("sizing", "equilibrium"), c.get("overrides")),
            t_end=t_end,
            h=h,
        )
        for c in cases
    ]
    raw = pmap(
        _bump_task,
        tasks,
        fmu_path=path,
        cache=cache,
        desc=progress if isinstance(progress, str) else "bump",
        progress=bool(progress),
        n_jobs=n_jobs,
    )
    return [
        BumpResult(
            r_B=t["r_B"],
            v_x=t["v_x"],
            t=np.asarray(r["t"]),
            data={k: np.asarray(v) for k, v in r.items() if k not in ("t", "messages")},
            messages=list(r["messages"]),
        )
        for t, r in zip(tasks, raw)
    ]


def run_bump(
    r_B: float = 0.2032,
    v_x: float = 4.17,
    stations: str | Sequence[int] = "hydropneumatic",
    sizing: str = "equilibrium",
    overrides: Mapping | None = None,
    x_o: float = 2.5,
    t_end: float = 6.0,
    h: float = 1e-3,
    fmu: str | None = None,
    cache: object = None,
) -> BumpResult:
    """One semicircular-bump run (N18: wheel 1 is x_o from the bump centre at t = 0)."""
    return run_bumps(
        [dict(r_B=r_B, v_x=v_x, stations=stations, sizing=sizing, overrides=overrides)],
        x_o=x_o,
        t_end=t_end,
        h=h,
        fmu=fmu,
        cache=cache,
        progress=False,
    )[0]


def harmonic_task(
    fmu_path: str,
    f: float,
    Y: float,
    params: dict,
    samples_per_period: int,
    ramp_time: float,
    tol: float,
    settle_periods: int,
    max_time: float,
    window: float = 50.0,
) -> dict:
    """Steady state under in-phase harmonic terrain y_R = Y w(t) sin(2 pi f t) at all wheels.

    The amplitude envelope w rises from 0 to 1 as a raised cosine over ``ramp_time`` (at least
    three periods, rounded up to whole periods): the FMU's own harmonic terrain
    (``terrain.kind = harmonic`` with ``terrain.Y``, ``terrain.f`` and the rise ``terrain.t_ramp``),
    exact between the communication points; the loop only steps and reads the outputs, ``samples_per_period``
    points per period (they give the half peak-to-peak). Starting the full harmonic from rest would ring
    the almost undamped wheel modes of stations 2-4 (N19) for tens of seconds; the slow envelope
    leaves them nearly unexcited. After the ramp, periods are run until every transmissibility
    changes by less than ``tol`` (relative) over ``settle_periods`` consecutive periods, or until
    ``max_time``. A run that reaches ``max_time`` without a periodic steady state (near the
    road-wheel and hull resonances the arms ride on their stops, beyond theta_b, and the response
    stays aperiodic) reports, instead of its last period, the largest value of each
    transmissibility over the last ``window`` seconds: the envelope of the aperiodic response,
    with ``converged`` False. With 50 s (100-600 periods) the envelope moves by up to about 10 %
    with the window's position (measured with runs ending at 150, 200 and 250 s), hence the
    comparison margin qualifiers.APERIODIC_MARGIN.
    """
    T = 1.0 / f
    n = samples_per_period
    h = T / n
    w = 2 * math.pi * f
    t_ramp = max(ramp_time, 3 * T)
    n_ramp = int(math.ceil(t_ramp / T))
    t_ramp = n_ramp * T
    inst = _fmu.instance(fmu_path)
    inst.start({**params, "terrain.kind": "harmonic", "terrain.Y": Y, "terrain.f": f, "terrain.t_ramp": t_ramp})
    rec = inst.recorder(HARMONIC_OUTPUTS)

    max_periods = max(n_ramp + settle_periods + 1, int(math.ceil(max_time / T)))
    block = np.empty((n + 1, len(HARMONIC_OUTPUTS)))
    block[0] = rec.read()
    prev = None
    stable = 0
    converged = False
    m = {}
    change = float("inf")
    p = 0
    recent: list[dict] = []
    n_window = max(settle_periods, int(math.ceil(window / T)))
    for p in range(max_periods):
        base = p * n
        for k in range(n):
            inst.step((base + k) * h, h)
            block[k + 1] = rec.read()
        if p >= n_ramp:
            tt = (base + np.arange(n + 1)) * h
            m = {}
            for j, name in enumerate(HARMONIC_OUTPUTS):
                key, k_w = TRANSMISSIBILITIES[name]
                m[key] = metrics.half_peak_to_peak(tt, block[:, j]) / (w**k_w * Y)
            change = metrics.metrics_change(prev, m) if prev is not None else float("inf")
            prev = m
            recent.append(m)
            if len(recent) > n_window:
                recent.pop(0)
            stable = stable + 1 if change < tol else 0
            if stable >= settle_periods:
                converged = True
                break
        block[0] = block[n]
    out = dict(m) if converged or not recent else {k: max(r[k] for r in recent) for k in m}
    out.update(
        f=f, Y=Y, periods=p + 1, t_end=(p + 1) * T, converged=converged, change=change, n_warnings=len(inst.warnings())
    )
    return out


def vehicle_frequency_response(
    freqs: Sequence[float],
    Y: float = 0.025,
    stations: str | Sequence[int] = "hydropneumatic",
    sizing: str = "equilibrium",
    overrides: Mapping | None = None,
    fmu: str | None = None,
    samples_per_period: int = 100,
    ramp_time: float = 4.0,
    tol: float = 1e-3,
    settle_periods: int = 3,
    max_time: float = 200.0,
    cache: object = None,
    progress: bool | str = True,
    n_jobs: int | None = None,
) -> pd.DataFrame:
    """Transmissibilities of Ch. 6.2 (N19: half peak-to-peak / Y; bounce acceleration / (omega^2 Y),
    pitch in rad/m, pitch acceleration in rad/s2/m) at each frequency (Hz), in parallel."""
    path = fmu or vehicle_fmu()
    params = parameters(stations, sizing, overrides)
    tasks = [
        dict(
            fmu_path=path,
            f=float(f),
            Y=float(Y),
            params=params,
            samples_per_period=samples_per_period,
            ramp_time=ramp_time,
            tol=tol,
            settle_periods=settle_periods,
            max_time=max_time,
        )
        for f in freqs
    ]
    raw = pmap(
        harmonic_task,
        tasks,
        fmu_path=path,
        cache=cache,
        desc=progress if isinstance(progress, str) else "vehicle sweep",
        progress=bool(progress),
        n_jobs=n_jobs,
    )
    return pd.DataFrame(raw)
