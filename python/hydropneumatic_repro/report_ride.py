"""The reproduction report's section "Beyond the thesis: ride on random terrain".

The ride-limited speed (:mod:`hydropneumatic_repro.ride_speed`) of the thesis's two vehicles
(conventional: torsion bars and dampers at every station; hydropneumatic: struts at stations 1
and 5, equilibrium sizing) on ISO 8608 random terrain of rising r.m.s. roughness, averaged over
terrain seeds with its spread, as a table and a plot. The criterion is the ISO 2631-1
Wk-weighted overall r.m.s. vertical acceleration at the driver's seat, a_wz = 1.0 m/s^2 (the
middle of the standard's "uncomfortable" band, 0.8-1.6 m/s^2, Annex C); the military criterion
of 6 W absorbed power is not used because no primary source of the absorbed-power weighting
could be consulted (docs/terrain-and-ride.md, "Absorbed power: not implemented").

Cost: every run reads the FMU's own ``ride.a_wz_overall`` after a few large communication steps
(the fast path: no output loop in Python), all runs of a search round go through
:func:`parallel.pmap` as one batch, and results are cached with the report's other runs.
"""

from __future__ import annotations

import html
from typing import TYPE_CHECKING, Callable

import numpy as np
import pandas as pd

from . import ride_speed

if TYPE_CHECKING:
    from .parallel import Cache
    from .plots import Figures

SECTION_ID = "ride"
TITLE = "Beyond the thesis: ride on random terrain"
FIGURE = "ride_map"
CONFIGURATIONS = ("conventional", "hydropneumatic")
LABELS = {
    "conventional": "conventional (torsion bars + dampers)",
    "hydropneumatic": "hydropneumatic (equilibrium sizing)",
}
CRITERION = 1.0
"""a_wz (Wk, overall r.m.s. at the driver), m/s^2: ISO 2631-1 Annex C, middle of "uncomfortable"."""
# ISO 8608 G_d(n0) (m^3) in half-class steps from class B/C to D/E: r.m.s. roughness x sqrt(2) per step
GD_N0 = tuple(128e-6 * 2.0**k for k in range(5))
SEEDS = (1, 2, 3, 4)
SETTINGS = dict(
    v_min=1.0, v_max=30.0, n_scan=11, v_tol=0.1, m_rtol=1e-3, t_end=12.0, t_from=4.0, comm_step=1.0, distance=100.0
)
QUICK = dict(gd_n0=GD_N0[::2], seeds=SEEDS[:2])


def iso_class_label(gd: float) -> str:
    """The ISO 8608 class whose geometric mean G_d(n0) is ``gd``, or the two it lies between."""
    letters = "ABCDEFGH"
    k = np.log(gd / 16e-6) / np.log(4.0)
    i = int(round(k))
    if abs(k - i) < 1e-9 and 0 <= i < 8:
        return letters[i]
    lo = int(np.floor(k))
    return f"{letters[lo]}/{letters[lo + 1]}" if 0 <= lo < 7 else f"{gd:.3g} m³"


def terrains(gd_n0: tuple[float, ...] = GD_N0) -> list[dict]:
    return [{"kind": "random", "Gd_n0": float(g), "w": 2.0} for g in gd_n0]


def run_ride_map(fmu: str, cache: Cache | None, quick: bool = False, progress: bool = True) -> dict:
    """The map's data: ``per_seed`` and ``summary`` of :func:`ride_speed.ride_map` on the
    report's terrains, seeds and settings (``quick``: every other roughness, two seeds)."""
    gd = QUICK["gd_n0"] if quick else GD_N0
    seeds = QUICK["seeds"] if quick else SEEDS
    per_seed, summary = ride_speed.ride_map(
        CONFIGURATIONS,
        terrains(gd),
        criterion=CRITERION,
        seeds=seeds,
        fast=True,
        fmu=fmu,
        cache=cache,
        progress="ride map" if progress else False,
        **SETTINGS,
    )
    summary["class"] = [iso_class_label(t["Gd_n0"]) for t in summary["terrain"]]
    summary["Gd_n0"] = [t["Gd_n0"] for t in summary["terrain"]]
    return {"per_seed": per_seed, "summary": summary, "seeds": tuple(seeds)}


def summary_table(summary: pd.DataFrame) -> pd.DataFrame:
    """The table the section prints: one row per configuration and roughness."""
    return pd.DataFrame(
        {
            "vehicle": [LABELS.get(c, c) for c in summary["configuration"]],
            "ISO 8608 class": summary["class"],
            "G_d(n0) (10⁻⁶ m³)": 1e6 * summary["Gd_n0"],
            "r.m.s. roughness (mm)": 1e3 * summary["rms_roughness"],
            "ride-limited speed, mean (m/s)": summary["v_mean"],
            "std. dev. over seeds (m/s)": summary["v_std"],
            "min (m/s)": summary["v_min"],
            "max (m/s)": summary["v_max"],
            "seeds bracketed / run (count)": [f"{b} / {n}" for b, n in zip(summary["n_bracketed"], summary["n_seeds"])],
            "FMU runs (count)": summary["runs"],
        }
    )


def figure(summary: pd.DataFrame, figs: Figures) -> str:
    import matplotlib.pyplot as plt

    from .plots import PALETTE, legend_below

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ride_speed.plot_ride_map(
        summary,
        ax=ax,
        colors={"conventional": PALETTE["conventional"], "hydropneumatic": PALETTE["HP_equilibrium"]},
        labels=LABELS,
        title=f"Speed at which a_wz (Wk, overall r.m.s. at the driver) reaches {CRITERION:g} m/s²",
    )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ticks = 1e3 * np.sort(summary["rms_roughness"].unique())
    ax.set_xticks(ticks, [f"{t:.1f}" for t in ticks], minor=False)
    ax.set_xticks([], minor=True)
    lo, hi = ax.get_ylim()
    yt = [v for v in (1, 1.5, 2, 3, 4, 6, 8, 10, 15, 20, 30, 40) if lo <= v <= hi]
    ax.set_yticks(yt, [f"{v:g}" for v in yt], minor=False)
    ax.set_yticks([], minor=True)
    ax.get_legend().remove()
    legend_below(fig, ax, ncol=2)
    return figs.save(FIGURE, fig)


def section_html(data: dict | None, fig_path: str | None, doc_link: Callable[[str, str], str], table: Callable) -> str:
    """The section: method, criterion and why, the plot and the table. ``doc_link(name, text)``
    and ``table(df)`` are the report's own link and table renderers."""
    head = f"<h2 id='{SECTION_ID}'>{html.escape(TITLE)}</h2>"
    if data is None:
        return head + "<p>Not run: the vehicle FMU is missing or the vehicle experiments are disabled.</p>"
    s = data["summary"]
    t_from = SETTINGS["t_from"]
    intro = (
        "<p>The thesis judges the suspensions on a bump and on harmonic terrain. Ride studies of tracked "
        "vehicles judge them on random terrain: here the <b>ride-limited speed</b> of the thesis's two "
        "vehicles — conventional (torsion bars and dampers at every station) and hydropneumatic (struts at "
        "stations 1 and 5, equilibrium sizing) — on ISO 8608 random profiles (G_d(n) = G_d(n0)·(n/n0)^−2, "
        "n0 = 0.1 cycles/m, band 0.011–2.83 cycles/m) of rising r.m.s. roughness, from between classes B "
        f"and C to between D and E in half-class steps, for {len(data['seeds'])} terrain seeds each.</p>"
        "<p><b>Criterion:</b> the speed at which the ISO 2631-1 Wk-weighted overall r.m.s. vertical "
        "acceleration at the driver's seat (the FMU's <code>ride.a_wz_overall</code>) over a "
        f"{SETTINGS['distance']:g} m course — the same stretch of each terrain at every speed, entered after "
        f"{t_from:g} s at constant speed (the start from rest left out) — "
        f"reaches <b>a_wz = {CRITERION:g} m/s²</b>, the middle of the band that ISO 2631-1 "
        "Annex C calls “uncomfortable” (0.8–1.6 m/s²). The ride-limit criterion of the NATO Reference "
        "Mobility Model, 6 W of absorbed power (Pradko and Lee), is not used: no primary source of the "
        "absorbed-power weighting could be consulted, so it is not implemented rather than implemented "
        "unverified. The search scans "
        f"{SETTINGS['n_scan']} speeds over {SETTINGS['v_min']:g}–{SETTINGS['v_max']:g} m/s, takes the first "
        "crossing the scan sees (the metric of one terrain need not rise monotonically with speed: a "
        "crossing and recrossing between two scanned speeds is not seen) and refines it by false position "
        f"to {SETTINGS['v_tol']:g} m/s; the mean is over the "
        "seeds whose search was bracketed, the spread their standard deviation, min and max (the error "
        "bars). Method, terrain and metrics: " + doc_link("terrain-and-ride.md", "docs/terrain-and-ride.md") + ".</p>"
    )
    not_bracketed = s[s["n_bracketed"] < s["n_seeds"]]
    note = ""
    if len(not_bracketed):
        note = (
            "<p class='small'>Seeds without a bracketed root (criterion already reached at "
            f"{SETTINGS['v_min']:g} m/s, or not reached by {SETTINGS['v_max']:g} m/s) are counted in the table "
            "and left out of the mean.</p>"
        )
    img = f"<p><img src='{html.escape(fig_path)}' alt='{html.escape(TITLE)}'></p>" if fig_path else ""
    return f"<section id='{SECTION_ID}-map'>" + head + intro + img + table(summary_table(s)) + note + "</section>"
