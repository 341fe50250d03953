"""Matplotlib (Agg) plots of the regenerated thesis figures.

Conventions every figure follows, so that a reader learns them once:

- one colour per configuration, everywhere (``PALETTE``): the same configuration has the same
  colour in a time history, a frequency response and a bar chart;
- compression mode solid, expansion mode dashed; single curves that stand for both modes dash-dot
  (the linear-spring comparator in its colour, the local equivalent linear system black);
- legends sit below the axes, never on the data;
- curves that nearly coincide get their own panel or a difference panel instead of hiding each
  other; rapidly oscillating accelerations get one panel per configuration.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Mapping, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from .isolator import HarmonicResult, ShockResult
    from .vehicle import BumpResult

# Okabe-Ito colours (distinguishable with the common colour-vision deficiencies).
BLUE, VERMILLION, GREEN, ORANGE, SKY, PURPLE, YELLOW = (
    "#0072B2",
    "#D55E00",
    "#009E73",
    "#E69F00",
    "#56B4E9",
    "#CC79A7",
    "#F0E442",
)
REFERENCE = "black"
"""Colour of reference curves that are not a configuration (local equivalent linear system)."""

PALETTE: dict[str, str] = {
    # Chapter 5, isolator: the nominal hydropneumatic strut is blue, the conventional (linear-spring)
    # comparator vermillion, the compressible fluid green; in a parametric study the lower
    # parameter value is orange and the higher sky blue, with the nominal strut blue between them.
    "HP": BLUE,
    "linear": VERMILLION,
    "compressible": GREEN,
    "beta_0.1": ORANGE,
    "beta_0.01": PURPLE,
    "alpha_0.5": ORANGE,
    "alpha_2": SKY,
    "gamma_1.0": ORANGE,
    "gamma_2.0": SKY,
    "V_0.5": ORANGE,
    "V_2": SKY,
    "P_0.5": ORANGE,
    "P_2": SKY,
    # Chapter 6, vehicle: conventional (torsion bars and dampers) vermillion like the isolator's
    # conventional comparator; hydropneumatic stations blue (equilibrium sizing) and purple
    # (thesis_A5 sizing, N17).
    "conventional": VERMILLION,
    "HP_equilibrium": BLUE,
    "HP_thesis_A5": PURPLE,
}
MODE = {"compression": "-", "expansion": "--"}
LABEL = {
    "HP": "hydropneumatic",
    "linear": "linear-spring comparator",
    "compressible": "compressible (β = 1.374e9 Pa)",
}
STYLE = {k: dict(color=PALETTE[k], label=LABEL[k]) for k in LABEL}
DIMENSIONLESS = "dimensionless"


def color(key: str) -> str:
    """The colour of a configuration (``PALETTE``); grey for an unknown key."""
    return PALETTE.get(key, "0.4")


class Figures:
    """Writes PNGs into ``<out>/img`` and remembers their relative paths."""

    def __init__(self, out: Path):
        self.dir = Path(out) / "img"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.paths: dict[str, str] = {}

    def save(self, number: str, fig: Figure) -> str:
        name = f"fig{number.replace('.', '_')}.png"
        fig.savefig(self.dir / name, dpi=110, bbox_inches="tight")
        plt.close(fig)
        self.paths[number] = f"img/{name}"
        return self.paths[number]


def legend_below(fig: Figure, axes: Axes | np.ndarray, ncol: int | None = None, fontsize: float = 8.5) -> None:
    """One legend for the whole figure, centred under the axes (never on the data)."""
    handles, labels, seen = [], [], set()
    for ax in np.atleast_1d(axes).ravel():
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab and not lab.startswith("_") and lab not in seen:
                seen.add(lab)
                handles.append(h)
                labels.append(lab)
    if not handles:
        return
    fig.tight_layout()
    n = ncol or min(len(labels), 3)
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=n, fontsize=fontsize, frameon=False)


def _freq_axes(ax: Axes, ylabel: str) -> None:
    ax.set_xscale("log")
    ax.set_xlabel("excitation frequency f (Hz)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)


RATIO_LABEL = {
    "SDR": "SDR = z_p / Z (dimensionless)",
    "SAR": "SAR = a_p / (ω_o² Z) (dimensionless)",
    "SVR": "SVR = v_p / (ω_o Z) (dimensionless)",
}


def shock_pair(
    results: Mapping[tuple[str, str, str], ShockResult],
    kind: str,
    ratio: str,
    variants: Sequence[str],
    t_max: float,
    title: str,
) -> Figure:
    """Shock ratio time histories, base down | base up (columns): the overlay of the variants on
    top and, below it, each variant's difference to the first one, on its own scale (the curves
    nearly coincide; the difference shows where and by how much they part)."""
    fig, axes = plt.subplots(2, 2, figsize=(11, 5.6), sharex=True, gridspec_kw=dict(height_ratios=(3, 1.6)))
    ref = variants[0]
    for j, d in enumerate(("down", "up")):
        top, bottom = axes[0, j], axes[1, j]
        r0 = results[(kind, d, ref)]
        k0 = r0.t <= t_max
        y0 = getattr(r0, ratio)
        for i, v in enumerate(variants):
            r = results[(kind, d, v)]
            k = r.t <= t_max
            y = getattr(r, ratio)
            # the first (reference) curve wide and light, the others narrow on top: both stay visible
            top.plot(
                r.t[k],
                y[k],
                color=color(v),
                label=LABEL.get(v, v),
                lw=3.2 if i == 0 else 1.3,
                alpha=0.85 if i == 0 else 1.0,
                ls="-" if i == 0 else "--",
            )
            if i > 0:
                diff = np.interp(r0.t[k0], r.t, y) - y0[k0]
                bottom.plot(
                    r0.t[k0],
                    diff,
                    color=color(v),
                    lw=1.2,
                    label=f"difference: {LABEL.get(v, v)} − {LABEL.get(ref, ref)}",
                )
        top.set_title(f"{title}, base {d} (Z = {'−' if d == 'down' else '+'}0.10 m)", fontsize=10)
        top.set_ylabel(RATIO_LABEL[ratio], fontsize=9)
        top.grid(alpha=0.3)
        bottom.axhline(0.0, color="0.5", lw=0.6)
        bottom.set_ylabel(f"Δ{ratio} (dimensionless)", fontsize=9)
        bottom.set_xlabel("time t (s)")
        bottom.grid(alpha=0.3)
    legend_below(fig, axes, ncol=len(variants) + 1)
    return fig


def sweep_plot(
    curves: Sequence[tuple],
    column_c: str,
    column_e: str | None,
    ylabel: str,
    extra: Sequence[tuple] | None = None,
    title: str | None = None,
    split: bool | None = None,
) -> Figure:
    """Compression (solid) and expansion (dashed) curves of one or several sweeps on log f.

    ``curves``: (label, DataFrame) or (label, DataFrame, configuration key for ``PALETTE``).
    ``extra``: reference curves (label, f, y, matplotlib style[, configuration key]), drawn in every
    panel, black unless they are a configuration (the linear-spring comparator).
    With several configurations (``split`` None) compression and expansion go into two panels
    side by side, so that six curves do not hide each other; the reference configuration (first)
    is drawn wide and light under the others.
    """
    split = len(curves) > 1 if split is None else split
    if split and column_e is not None:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.0), sharey=True)
        panels = ((axes[0], column_c, "compression"), (axes[1], column_e, "expansion"))
    else:
        fig, ax = plt.subplots(figsize=(7.5, 4.2))
        axes = np.array([ax])
        panels = ((ax, None, None),)
    for ax, only, mode_name in panels:
        for i, cur in enumerate(curves):
            label, df = cur[0], cur[1]
            c = color(cur[2]) if len(cur) > 2 else f"C{i}"
            wide = dict(lw=3.2, alpha=0.85, zorder=1) if (split and i == 0 and len(curves) > 1) else dict(lw=1.5)
            cols = [(column_c, "compression"), (column_e, "expansion")] if only is None else [(only, mode_name)]
            for col, mode in cols:
                if col is None:
                    continue
                name = f"{label}, {mode}" if only is None else label
                ax.plot(df["f"], df[col], MODE[mode], color=c, label=name, **wide)
        if extra:
            for label, f, y, style, *key in extra:
                ax.plot(f, y, style, color=color(key[0]) if key else REFERENCE, label=label, lw=1.4)
        if only is not None and len(curves) > 1:
            _note_coincident(ax, curves, only)
        _freq_axes(ax, ylabel if ax is panels[0][0] else "")
        if mode_name:
            ax.set_title(f"{mode_name} mode", fontsize=10)
    if title:
        fig.suptitle(title, fontsize=10)
    legend_below(fig, axes, ncol=3 if split else 2)
    return fig


def _note_coincident(ax: Axes, curves: Sequence[tuple], column: str) -> None:
    """Say so in the panel when the variants lie on the reference curve (the first one): they hide
    under it at any line width, so the reader is told their largest distance instead."""
    ref = curves[0][1]
    spread = float(np.nanmax(ref[column]) - np.nanmin(ref[column]))
    dev = 0.0
    for cur in curves[1:]:
        df = cur[1]
        y = np.interp(ref["f"], df["f"], df[column])
        dev = max(dev, float(np.nanmax(np.abs(y - ref[column]))))
    if spread > 0 and dev < 0.01 * spread:
        # Lower left: under a transmissibility that starts at 1, above its high-frequency tail.
        ax.text(
            0.02,
            0.04,
            f"all curves coincide: largest distance {dev:.2g}",
            transform=ax.transAxes,
            ha="left",
            va="bottom",
            fontsize=8,
            bbox=dict(facecolor="white", edgecolor="0.7", alpha=0.9),
        )


def steady_state_history(res: HarmonicResult, Z: float) -> Figure:
    fig, ax = plt.subplots(figsize=(8, 3.8))
    ax.plot(res.t, res.z_p / Z, lw=1.0, color=color("HP"), label="z_p / Z, from rest")
    T = 1.0 / res.f
    k = res.t >= res.t[-1] - T
    ax.axhline(
        res.DTR_expansion,
        color=color("HP"),
        ls="--",
        lw=0.9,
        label=f"expansion DTR = max z_p / Z = {res.DTR_expansion:.3f}",
    )
    ax.axhline(
        -res.DTR_compression,
        color=color("HP"),
        ls="-",
        lw=0.9,
        label=f"compression DTR = −min z_p / Z = {res.DTR_compression:.3f}",
    )
    ax.plot(res.t[k], res.z_p[k] / Z, color="k", lw=1.8, label="last period (steady state)")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("z_p / Z (dimensionless)")
    ax.set_title(f"{res.f:g} Hz, Z = {Z:g} m, steady after {res.periods} periods", fontsize=10)
    ax.grid(alpha=0.3)
    legend_below(fig, ax, ncol=2)
    return fig


def force_plot(x: np.ndarray, F_nl: np.ndarray, F_lin: np.ndarray, xlabel: str, title: str) -> Figure:
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    ax.plot(x, F_nl / 1000, color=color("HP"), label="hydropneumatic (nonlinear)", lw=1.8)
    ax.plot(x, F_lin / 1000, "-.", color=REFERENCE, label="local equivalent linear", lw=1.4)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("force (kN)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    legend_below(fig, ax, ncol=2)
    return fig


def spectrum_plot(df: pd.DataFrame, kind: str) -> Figure:
    """Peak SDR and SAR against β/β₀ for both base directions; the incompressible values as
    horizontal lines (β = ∞ has no place on the axis). Colour is the configuration, as in every
    figure (compressible green, incompressible blue); the base direction is the line style and
    marker (down solid, circles; up dashed, squares)."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    dir_style = {"down": ("-o", ":"), "up": ("--s", "-.")}
    for ax, col in zip(axes, ("peak_SDR", "peak_SAR")):
        for d, (st, inc_ls) in dir_style.items():
            s = df[(df["kind"] == kind) & (df["direction"] == d)]
            fin = s[np.isfinite(s["beta_ratio"])].sort_values("beta_ratio")
            ax.plot(
                fin["beta_ratio"], fin[col], st, color=PALETTE["compressible"], label=f"compressible, base {d}", ms=4
            )
            inc = s[~np.isfinite(s["beta_ratio"])]
            if len(inc):
                ax.axhline(
                    float(inc[col].iloc[0]),
                    color=PALETTE["HP"],
                    lw=1.1,
                    ls=inc_ls,
                    label=f"incompressible (β = ∞), base {d}",
                )
        ax.set_xscale("log")
        ax.set_xlabel("bulk modulus β / β₀ (dimensionless; β₀ = 1.374e9 Pa)")
        ax.set_ylabel(f"peak |{col.split('_')[1]}| (dimensionless)")
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"rounded {kind}, |Z| = 0.10 m, ν = 15", fontsize=10)
    legend_below(fig, axes, ncol=2)
    return fig


def vehicle_sweep_plot(
    panels: Sequence[tuple[str, Sequence[tuple[str, pd.DataFrame, str]]]], column: str, ylabel: str
) -> Figure:
    """Vehicle transmissibilities, one panel per harmonic amplitude Y (N19).

    ``panels``: [(title, [(label, DataFrame, configuration key), ...]), ...]. Points without a
    periodic steady state (the envelope of their last 50 s, see vehicle.harmonic_task) are
    marked with an x."""
    fig, axes = plt.subplots(1, len(panels), figsize=(11, 4.0), sharey=True, squeeze=False)
    axes = axes[0]
    marked = False
    for ax, (title, curves) in zip(axes, panels):
        for label, df, key in curves:
            ax.plot(df["f"], df[column], "-", color=color(key), label=label, lw=1.4)
            if "converged" in df:
                u = ~df["converged"].astype(bool)
                if u.any():
                    ax.plot(df["f"][u], df[column][u], "x", color=color(key), ms=5, mew=1.3)
                    if not marked:
                        ax.plot([], [], "x", color="0.3", label="no periodic steady state (envelope of the last 50 s)")
                        marked = True
        _freq_axes(ax, ylabel if ax is axes[0] else "")
        ax.set_yscale("log")
        ax.set_title(title, fontsize=10)
    legend_below(fig, axes, ncol=2)
    return fig


def swings(t: np.ndarray, y: np.ndarray, level: float = 0.1) -> int:
    """Half-swings of ``y`` from above ``level`` times its largest |value| to below minus that (a
    hysteresis on the sign, so ripple about zero does not count): an overlay of traces with tens of
    them hides all but the top one."""
    a = float(np.max(np.abs(y))) if len(y) else 0.0
    if a == 0.0:
        return 0
    side = np.where(y > level * a, 1, np.where(y < -level * a, -1, 0))
    side = side[side != 0]
    return int(np.count_nonzero(np.diff(side)))


def vehicle_history(
    runs: Sequence[tuple[str, BumpResult, str]],
    channel: str,
    ylabel: str,
    t_max: float = 6.0,
    stacked: bool = False,
) -> Figure:
    """Bump responses of several configurations. ``runs``: (label, BumpResult, configuration key).

    Displacements overlay in one panel. Accelerations (``stacked``) oscillate with the wheel-hop
    frequencies and would fill an overlay panel; they get one panel per configuration on a
    common scale, each with its peak marked. So does any trace that keeps swinging over the
    window (the undamped middle wheel): see :func:`swings`."""
    stacked = stacked or any(swings(r.t[r.t <= t_max], r[channel][r.t <= t_max]) > 30 for _, r, _ in runs)
    if not stacked:
        fig, ax = plt.subplots(figsize=(8, 3.8))
        for label, r, key in runs:
            k = r.t <= t_max
            ax.plot(r.t[k], r[channel][k], color=color(key), label=label, lw=1.3)
        ax.set_xlabel("time t (s)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        legend_below(fig, ax, ncol=len(runs))
        return fig
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 1.9 * len(runs) + 0.6), sharex=True, sharey=True)
    for ax, (label, r, key) in zip(np.atleast_1d(axes), runs):
        k = r.t <= t_max
        y = r[channel][k]
        ax.plot(r.t[k], y, color=color(key), lw=0.8, label=label)
        i = int(np.argmax(np.abs(y)))
        ax.plot(r.t[k][i], y[i], "o", color="k", ms=4)
        ax.annotate(
            f"largest |value|: {y[i]:.3g} at {r.t[k][i]:.2f} s",
            (r.t[k][i], y[i]),
            xytext=(8, 0),
            textcoords="offset points",
            fontsize=8,
            va="center",
        )
        ax.text(
            0.995,
            0.95,
            label,
            transform=ax.transAxes,
            ha="right",
            va="top",
            fontsize=8.5,
            color=color(key),
            bbox=dict(fc="white", ec="none", alpha=0.8, pad=1),
        )
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[-1].set_xlabel("time t (s)")
    fig.supylabel(ylabel, fontsize=10)
    fig.tight_layout()
    return fig


def peak_bars(
    groups: Sequence[tuple[str, Sequence[float]]],
    labels: Sequence[str],
    ylabel: str,
    keys: Sequence[str] | None = None,
) -> Figure:
    """groups: list of (bump label, [values per configuration]); keys: configuration keys for
    ``PALETTE`` (same order as ``labels``). Each bar carries its value."""
    fig, ax = plt.subplots(figsize=(7.0, 3.8))
    w = 0.8 / len(labels)
    x = np.arange(len(groups))
    for j, lab in enumerate(labels):
        c = color(keys[j]) if keys else f"C{j}"
        vals = [g[1][j] for g in groups]
        bars = ax.bar(x + (j - (len(labels) - 1) / 2) * w, vals, w, label=lab, color=c)
        ax.bar_label(bars, fmt="%.3g", fontsize=7.5, padding=1)
    ax.set_xticks(x, [g[0] for g in groups])
    ax.set_ylabel(ylabel)
    ax.margins(y=0.12)
    ax.grid(axis="y", alpha=0.3)
    legend_below(fig, ax, ncol=len(labels))
    return fig
