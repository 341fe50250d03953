"""Ride-limited speed of the tracked vehicle: the speed at which a ride metric reaches a criterion.

For a station configuration and a terrain, :func:`ride_limited_speed` finds the speed v at which
the metric m(v) (by default the ISO 2631-1 Wk-weighted overall r.m.s. vertical acceleration at the
driver, m/s^2) reaches the criterion, by a root search over speed, for each terrain seed, and
averages over the seeds; :func:`ride_map` does it over roughness for several configurations (the
thesis's conventional and hydropneumatic vehicles) as a DataFrame, :func:`plot_ride_map` draws
ride-limited speed against r.m.s. roughness. Every run goes through :func:`parallel.pmap`
(a Dask cluster, the result cache, the progress bar).

Search (all problems of a map in lockstep, so that each round is one parallel batch):

1. scan: m at ``n_scan`` speeds evenly spaced over [v_min, v_max];
2. the ride-limited speed is the *first* crossing: the lowest scanned speed v_k with
   m(v_k) >= criterion brackets it with v_(k-1) below. The metric need not be monotone in speed
   (on harmonic terrain it peaks where v/wavelength meets a resonance, and falls beyond), so only
   the lowest crossing is sought; a crossing and recrossing between two scanned speeds is missed:
   choose ``n_scan`` so the scan resolves the metric's peaks;
3. Illinois false position (regula falsi with halving of the retained end's weight) inside the
   bracket until it is narrower than ``v_tol`` or the metric is within ``m_rtol`` of the
   criterion; the answer is the false-position estimate within the final bracket, whose ends
   (speeds and metrics, one below and one at or above the criterion) are reported with it.

Where the criterion is already reached at v_min the status is ``"above_at_v_min"`` and v is NaN
(the ride-limited speed is below the scanned range); where it is never reached up to v_max the
status is ``"not_reached"`` and v is NaN (the vehicle is not ride-limited in the range).

Terrain (a dict):

- ``{"kind": "harmonic", "Y": m, "wavelength": m}``: the FMU's harmonic terrain (terrain.kind = 3,
  in phase at all wheels) at frequency v / wavelength; r.m.s. roughness Y/sqrt(2); one seed;
- ``{"kind": "random", "iso_class": 1..8}`` or ``{"kind": "random", "Gd_n0": m^3, "w": 2}``:
  ISO 8608 random terrain (terrain.kind = 4, with terrain.iso_class, terrain.Gd_n0, terrain.w,
  terrain.seed), for a vehicle FMU that has it; r.m.s. roughness from the PSD over the band
  [n_min, n_max] (default 0.011-2.83 cycles/m).

Metric: the Wk-weighted r.m.s. of the driver's vertical acceleration over t_from <= t <= t_end.
On random terrain a fixed time window covers a different stretch of road at every speed (4v to
12v m for the defaults), so that m(v) of one seed is as rough in v as the road is in distance;
``distance`` (m) instead measures every speed over the same stretch, profile distances
[0, distance] under the first wheel (``terrain.x_start`` = -v t_from, t_end = t_from +
distance / v): m(v) is then the ride over one test course at speed v.
With the FMU's own ``ride.a_wz_overall`` output (overall r.m.s. since the start of the run,
A(t)) the run steps in few large communication steps and reads A at ``t_from`` and ``t_end``
(the fast way: no output loop in Python); the r.m.s. over the window is
sqrt((A(t_end)^2 t_end - A(t_from)^2 t_from) / (t_end - t_from)), the definition of A. Without
that output the hull's a_h and alpha_h are sampled every ``h_out`` and weighted in Python
(:func:`ride.weighted_rms`) over the same window, the driver's vertical acceleration being
a_z = a_h + x_d alpha_h, x_d (``driver_x``) the driver's distance ahead of the hull's c.g. (small
angles, pitch positive raising the front). Both ways use the same driver: ``driver_x`` sets the
FMU's ``driver.L`` = -x_d; None (default) takes the FMU's default seat (``driver.L`` = -1.5 m,
x_d = 1.5 m), or the c.g. for an FMU without one.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from . import fmu as _fmu
from . import ride, vehicle
from .parallel import pmap

ISO8608_GD_N0 = {k: 16e-6 * 4 ** (k - 1) for k in range(1, 9)}
"""ISO 8608 classes A-H (1-8): geometric-mean G_d(n0), m^3 (n0 = 0.1 cycles/m)."""
N0 = 0.1
TERRAIN_CODES = {"harmonic": 3, "random": 4}
FAST_OUTPUT = "ride.a_wz_overall"


def rms_roughness(terrain: Mapping, n_min: float = 0.011, n_max: float = 2.83) -> float:
    """R.m.s. elevation (m) of a terrain: Y/sqrt(2) for harmonic; sqrt(int G_d dn) over the band
    for ISO 8608 random, G_d(n) = G_d(n0) (n/n0)^-w (ISO 8608 eq. 4)."""
    kind = terrain["kind"]
    if kind == "harmonic":
        return float(terrain["Y"]) / math.sqrt(2.0)
    if kind == "random":
        gd = float(terrain.get("Gd_n0") or ISO8608_GD_N0[int(terrain["iso_class"])])
        w = float(terrain.get("w", 2.0))
        lo, hi = float(terrain.get("n_min", n_min)), float(terrain.get("n_max", n_max))
        if abs(w - 1.0) < 1e-12:
            var = gd * N0 * math.log(hi / lo)
        else:
            var = gd * N0**w * (hi ** (1 - w) - lo ** (1 - w)) / (1 - w)
        return math.sqrt(var)
    raise ValueError(f"terrain kind {kind!r}: expected 'harmonic' or 'random'")


def _terrain_parameters(terrain: Mapping, v_x: float, seed: int) -> dict:
    kind = terrain["kind"]
    if kind == "harmonic":
        return {"terrain.kind": TERRAIN_CODES[kind], "terrain.Y": float(terrain["Y"]),
                "terrain.f": v_x / float(terrain["wavelength"])}  # fmt: skip
    p: dict = {"terrain.kind": TERRAIN_CODES[kind], "terrain.seed": int(seed)}
    if terrain.get("Gd_n0"):
        p.update({"terrain.iso_class": 0, "terrain.Gd_n0": float(terrain["Gd_n0"])})
    else:
        p["terrain.iso_class"] = int(terrain["iso_class"])
    for k in ("w", "n_min", "n_max"):
        if k in terrain:
            p[f"terrain.{k}"] = float(terrain[k])
    return p


def ride_task(
    fmu_path: str,
    params: dict,
    terrain: dict,
    v_x: float,
    seed: int,
    t_end: float,
    t_from: float,
    h_out: float,
    comm_step: float,
    driver_x: float | None,
    fast: bool | None,
    distance: float | None = None,
) -> dict:
    """One run at speed ``v_x``: the Wk-weighted overall r.m.s. at the driver (m/s^2). ``fast``:
    read the FMU's ``ride.a_wz_overall`` after stepping in ``comm_step`` steps (None: when the FMU
    has that output), else sample a_h, alpha_h every ``h_out`` and weight them in Python.
    ``distance`` (m, random terrain only): measure over the same stretch of road at every speed,
    profile distances [0, distance] under the first wheel: ``terrain.x_start`` = -v_x t_from and
    t_end = t_from + distance / v_x (``t_end`` is then ignored)."""
    extra = {}
    if distance is not None:
        if terrain["kind"] != "random":
            raise ValueError(f"distance: only for random terrain, not {terrain['kind']!r}")
        t_end = t_from + float(distance) / v_x
        extra["terrain.x_start"] = -v_x * t_from
    inst = _fmu.instance(fmu_path)
    has_fast = FAST_OUTPUT in inst.model.variables
    use_fast = has_fast if fast is None else fast
    if use_fast and not has_fast:
        raise ValueError(f"{inst.model.model_name} has no output {FAST_OUTPUT}: use fast=None or False")
    has_seat = "driver.L" in inst.model.variables
    if driver_x is None:
        driver_x = -inst.model.start_value("driver.L") if has_seat else 0.0
    seat = {"driver.L": -float(driver_x)} if has_seat else {}
    inst.start({**params, **seat, **_terrain_parameters(terrain, v_x, seed), **extra, "v_x": v_x}, stop_time=t_end)
    if use_fast:
        a_from = 0.0
        if t_from > 0.0:
            _step_to(inst, t_from, comm_step)
            a_from = inst.get([FAST_OUTPUT])[FAST_OUTPUT]
        _step_to(inst, t_end, comm_step)
        a_end = inst.get([FAST_OUTPUT])[FAST_OUTPUT]
        metric = math.sqrt(max(a_end**2 * t_end - a_from**2 * t_from, 0.0) / (t_end - t_from))
    else:
        t, Y = inst.run(t_end, h_out, ["a_h", "alpha_h"])
        metric = ride.weighted_rms(t, Y[:, 0] + float(driver_x) * Y[:, 1], "Wk", t_from=t_from)
    return {"v_x": v_x, "seed": seed, "metric": float(metric), "n_warnings": len(inst.warnings())}


def _step_to(inst: _fmu.Instance, t_end: float, h: float) -> None:
    """Step from the instance's time to ``t_end`` in equal steps of at most ``h``."""
    t0 = inst.time
    n = max(1, math.ceil((t_end - t0) / h - 1e-9))
    for k in range(n):
        inst.step(t0 + k * (t_end - t0) / n, (t_end - t0) / n)


def _run(batch: list[tuple[dict, float]], settings: dict, cache: object, progress: bool | str) -> list[float]:
    """The metric of each (problem, speed) in one parallel batch."""
    tasks = [
        dict(fmu_path=settings["fmu_path"], params=p["params"], terrain=p["terrain"], v_x=float(v), seed=p["seed"],
             **{k: settings[k] for k in ("t_end", "t_from", "h_out", "comm_step", "driver_x", "fast")})
        for p, v in batch
    ]  # fmt: skip
    if settings.get("distance") is not None:
        for t in tasks:
            t["distance"] = settings["distance"]
    raw = pmap(
        ride_task,
        tasks,
        fmu_path=settings["fmu_path"],
        cache=cache,
        desc=progress if isinstance(progress, str) else "ride speed",
        progress=bool(progress),
        scheduler=settings["scheduler"],
    )
    return [r["metric"] for r in raw]


def _search(problems: list[dict], criterion: float, settings: dict, cache: object, progress: bool | str) -> None:
    """Scan, bracket and Illinois false position for every problem in lockstep (see the module);
    fills each problem's result fields in place."""
    v_min, v_max, n_scan = settings["v_min"], settings["v_max"], settings["n_scan"]
    grid = np.linspace(v_min, v_max, n_scan)
    ms = _run([(p, v) for p in problems for v in grid], settings, cache, progress)
    active = []
    for i, p in enumerate(problems):
        m = np.asarray(ms[i * n_scan : (i + 1) * n_scan])
        p["runs"] = n_scan
        p["scan_v"], p["scan_metric"] = grid.tolist(), m.tolist()
        above = np.nonzero(m >= criterion)[0]
        if above.size == 0:
            p.update(status="not_reached", v=math.nan, v_lo=grid[-1], m_lo=m[-1], v_hi=math.nan, m_hi=math.nan)
        elif above[0] == 0:
            p.update(status="above_at_v_min", v=math.nan, v_lo=math.nan, m_lo=math.nan, v_hi=grid[0], m_hi=m[0])
        else:
            k = above[0]
            p.update(status="bracketed", v_lo=grid[k - 1], m_lo=m[k - 1], v_hi=grid[k], m_hi=m[k])
            active.append(p)
    for p in active:
        p["_f_lo"], p["_f_hi"], p["_last"] = p["m_lo"] - criterion, p["m_hi"] - criterion, None
    for _ in range(settings["max_iter"]):
        todo = []
        for p in active:
            # false position on the (weighted) end values
            p["v"] = float((p["v_lo"] * p["_f_hi"] - p["v_hi"] * p["_f_lo"]) / (p["_f_hi"] - p["_f_lo"]))
            gap = min(criterion - p["m_lo"], p["m_hi"] - criterion)
            if p["v_hi"] - p["v_lo"] >= settings["v_tol"] and gap >= settings["m_rtol"] * criterion:
                todo.append(p)
        if not todo:
            break
        ms = _run([(p, p["v"]) for p in todo], settings, cache, progress)
        for p, m in zip(todo, ms):
            p["runs"] += 1
            # Illinois: an end kept twice in a row has its value halved, so the estimate moves past it
            if m >= criterion:
                if p["_last"] == "hi":
                    p["_f_lo"] *= 0.5
                p.update(v_hi=p["v"], m_hi=m, _f_hi=m - criterion, _last="hi")
            else:
                if p["_last"] == "lo":
                    p["_f_hi"] *= 0.5
                p.update(v_lo=p["v"], m_lo=m, _f_lo=m - criterion, _last="lo")
        active = todo
    for p in problems:
        for k in ("_f_lo", "_f_hi", "_last"):
            p.pop(k, None)


def _settings(fmu: str | None, v_min: float, v_max: float, **kw: object) -> dict:
    if not 0 < v_min < v_max:
        raise ValueError(f"speed bracket [{v_min}, {v_max}] m/s: expected 0 < v_min < v_max")
    return dict(fmu_path=fmu or vehicle.vehicle_fmu(), v_min=float(v_min), v_max=float(v_max), **kw)


def ride_map(
    configurations: Sequence[str] = ("conventional", "hydropneumatic"),
    terrains: Sequence[Mapping] = (),
    criterion: float = 1.0,
    seeds: Sequence[int] = (1,),
    v_min: float = 1.0,
    v_max: float = 20.0,
    n_scan: int = 8,
    v_tol: float = 0.05,
    m_rtol: float = 1e-3,
    max_iter: int = 20,
    t_end: float = 12.0,
    t_from: float = 4.0,
    h_out: float = 2e-3,
    comm_step: float = 1.0,
    driver_x: float | None = None,
    fast: bool | None = None,
    distance: float | None = None,
    sizing: str = "equilibrium",
    overrides: Mapping | None = None,
    fmu: str | None = None,
    cache: object = None,
    progress: bool | str = True,
    scheduler: str | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Ride-limited speed for every configuration x terrain x seed (see the module).

    Returns (per_seed, summary): ``per_seed`` has one row per configuration, terrain and seed with
    the speed ``v`` (m/s), ``status``, the final bracket (``v_lo``, ``m_lo``, ``v_hi``, ``m_hi``),
    the number of runs and the scan; ``summary`` one row per configuration and terrain with the
    mean, standard deviation (ddof 1; 0 for one seed), min and max of v over the bracketed seeds,
    the r.m.s. roughness (m) and the counts.
    """
    settings = _settings(
        fmu, v_min, v_max, n_scan=int(n_scan), v_tol=float(v_tol), m_rtol=float(m_rtol), max_iter=int(max_iter),
        t_end=float(t_end), t_from=float(t_from), h_out=float(h_out), comm_step=float(comm_step),
        driver_x=None if driver_x is None else float(driver_x), fast=fast, scheduler=scheduler,
        distance=None if distance is None else float(distance),
    )  # fmt: skip
    problems = []
    for conf in configurations:
        params = vehicle.parameters(conf, sizing, overrides)
        for j, terr in enumerate(terrains):
            terr = dict(terr)
            for seed in seeds if terr["kind"] == "random" else seeds[:1]:
                problems.append(
                    dict(configuration=conf, terrain_index=j, terrain=terr, rms_roughness=rms_roughness(terr),
                         seed=int(seed), params=params)
                )  # fmt: skip
    _search(problems, float(criterion), settings, cache, progress)
    per_seed = pd.DataFrame([{k: v for k, v in p.items() if k != "params"} for p in problems])
    per_seed["criterion"] = float(criterion)
    rows = []
    for (conf, j), g in per_seed.groupby(["configuration", "terrain_index"], sort=False):
        ok = g.loc[g["status"] == "bracketed", "v"].to_numpy(dtype=float)
        rows.append(
            dict(configuration=conf, terrain_index=j, terrain=g["terrain"].iloc[0],
                 rms_roughness=g["rms_roughness"].iloc[0], criterion=float(criterion),
                 v_mean=float(ok.mean()) if ok.size else math.nan,
                 v_std=float(ok.std(ddof=1)) if ok.size > 1 else (0.0 if ok.size else math.nan),
                 v_min=float(ok.min()) if ok.size else math.nan, v_max=float(ok.max()) if ok.size else math.nan,
                 n_seeds=len(g), n_bracketed=int(ok.size), runs=int(g["runs"].sum()))
        )  # fmt: skip
    return per_seed, pd.DataFrame(rows)


def ride_limited_speed(
    configuration: str = "hydropneumatic", terrain: Mapping | None = None, criterion: float = 1.0, **kw: object
) -> dict:
    """Ride-limited speed of one configuration on one terrain, averaged over ``seeds``: the
    summary row of :func:`ride_map` as a dict, with the per-seed rows under ``"seeds"``."""
    if terrain is None:
        raise ValueError("terrain: a dict, e.g. {'kind': 'harmonic', 'Y': 0.01, 'wavelength': 4.0}")
    per_seed, summary = ride_map([configuration], [terrain], criterion=criterion, **kw)
    out = summary.iloc[0].to_dict()
    out["seeds"] = per_seed
    return out


def plot_ride_map(
    summary: pd.DataFrame,
    ax: object = None,
    title: str | None = None,
    colors: Mapping[str, str] | None = None,
    labels: Mapping[str, str] | None = None,
) -> object:
    """Ride-limited speed (mean over seeds, error bars min-max) against r.m.s. roughness (mm),
    one line per configuration (``colors``, ``labels``: by configuration name). Returns the
    matplotlib Axes."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4))
    for conf, g in summary.groupby("configuration", sort=False):
        g = g.sort_values("rms_roughness")
        x = 1e3 * g["rms_roughness"].to_numpy()
        y = g["v_mean"].to_numpy()
        err = np.vstack([y - g["v_min"].to_numpy(), g["v_max"].to_numpy() - y])
        style = {"color": colors[conf]} if colors and conf in colors else {}
        label = (labels or {}).get(conf, str(conf))
        ax.errorbar(x, y, yerr=err, marker="o", capsize=3, label=label, **style)
    ax.set_xlabel("r.m.s. roughness (mm)")
    ax.set_ylabel("ride-limited speed (m/s)")
    crit = summary["criterion"].iloc[0] if len(summary) else math.nan
    ax.set_title(title or f"Speed at which a_wz (Wk, r.m.s.) reaches {crit:g} m/s²")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax
