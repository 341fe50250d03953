"""Reproduction report: every experiment of Chapters 5 and 6 through the FMUs, as one HTML page.

    python -m hydropneumatic_repro.report --out target/reproduction [--dist dist] [--jobs N] [--scheduler ADDR]

writes ``<out>/index.html`` with one section per thesis figure (number and caption of the thesis,
the regenerated plot, the claims it supports, our numbers, a verdict per claim and reading), a
summary table at the top and the numbers the reproduction reports. Results are cached in
``<out>/cache`` keyed by FMU GUID + file digest and scenario, so a rerun is instant.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping, Sequence

if TYPE_CHECKING:
    from .parallel import Cache
    from .plots import Figures

import argparse
import datetime as _dt
import html
import json
import math
import os
import re
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from . import claims as C
from . import experiments as X
from . import isolator, report_ride, vehicle
from .figures import CAPTIONS
from .linearization import Linearization
from .params import static_state
from .qualifiers import RULES, VEH_HULL, VEH_WHEEL

FIG_CLAIMS_5 = {
    "5.1": ["C5.1", "C5.2"],
    "5.2": ["C5.3"],
    "5.3": ["C5.4"],
    "5.4": ["C5.4"],
    "5.5": ["C5.5"],
    "5.6": ["C5.5"],
    "5.7": ["C5.6"],
    "5.8": ["C5.6"],
    "5.9": ["C5.7"],
    "5.10": ["C5.7", "C5.8", "C5.9", "C5.10"],
    "5.11": ["C5.11", "C5.12"],
    "5.12": ["C5.13"],
    "5.13": ["C5.14"],
    "5.14": ["C5.15"],
    "5.15": ["C5.16"],
    "5.16": ["C5.17"],
    "5.17": ["C5.18"],
    "5.18": ["C5.19"],
    "5.19": ["C5.20"],
    "5.20": ["C5.21"],
    "5.21": ["C5.22"],
    "5.22": ["C5.23"],
    "5.23": ["C5.23"],
    "5.24": ["C5.24"],
    "5.25": ["C5.24"],
    "5.26": ["C5.25"],
    "5.27": ["C5.25"],
    "5.28": ["C5.26"],
    "5.29": ["C5.26"],
}


class Timer:
    def __init__(self) -> None:
        self.t0 = time.perf_counter()
        self.steps: list[tuple[str, float]] = []
        self._last = self.t0

    def mark(self, what: str) -> None:
        now = time.perf_counter()
        self.steps.append((what, now - self._last))
        self._last = now
        print(f"[reproduce] {what}: {now - self.t0:.1f} s", file=sys.stderr, flush=True)

    @property
    def total(self) -> float:
        return time.perf_counter() - self.t0


# ---- Chapter 5 -------------------------------------------------------------------------------
def run_chapter5(fmu: str, cache: Cache, grid: np.ndarray, timer: Timer) -> dict:
    d: dict = {}
    st = static_state()
    d["static_analytic"] = st
    d["static_fmu"] = isolator.static_outputs(fmu)
    d["shocks"] = X.shocks(("HP", "linear", "compressible"), fmu=fmu, cache=cache)
    timer.mark("shocks (Figs 5.1-5.8)")
    d["sweeps"] = X.sweeps(list(X.VARIANTS), grid, fmu=fmu, cache=cache)
    timer.mark(f"frequency sweeps: {len(X.VARIANTS)} variants x {len(grid)} frequencies")
    d["typical"] = isolator.run_harmonic(1.0, history=True, fmu=fmu, cache=cache)
    d["linz"] = Linearization()
    d["lin"] = X.linearized(grid)
    timer.mark("linearization (Figs 5.14-5.17)")
    d["beta"] = X.beta_spectra(fmu=fmu, cache=cache)
    timer.mark("bulk-modulus shock spectra (Figs 5.20, 5.21)")
    d["pshocks"] = X.parameter_shocks(fmu=fmu, cache=cache)
    timer.mark("shock peaks of the parametric studies")
    return d


verdicts_chapter5 = C.verdicts_chapter5


DTR_LABEL = "DTR (dimensionless)"
ACTR_LABEL = "ACTR (dimensionless)"


def shock_table_html(sh: Mapping[tuple[str, str, str], isolator.ShockResult], kind: str) -> str:
    """The shock peaks of one excitation kind, with the chamber pressure that explains the
    cavitation column (glossary: why every shock run cavitates)."""
    tab = X.shock_table(sh)
    p_min, t_neg, v_ext = [], [], []
    for r in sh.values():
        p1 = r.extra.get("strut.p_1")
        if p1 is None:
            p_min.append(float("nan"))
            t_neg.append(float("nan"))
        else:
            p_min.append(float(np.min(p1)) / 1e6)
            t_neg.append(float(np.sum(p1 < 0)) * float(np.mean(np.diff(r.t))) * 1000)
        v_b = r.extra.get("v_base")
        v_ext.append(float(np.max(r.v_p - v_b)) if v_b is not None else float("nan"))
    tab["p1_min"] = p_min
    tab["t_cavitation"] = t_neg
    tab["v_extension"] = v_ext
    # Two tables, the peaks and the cavitation, so that neither is wider than a 1024 px page.
    rows = tab[tab["kind"] == kind]
    peaks = ["direction", "variant", "peak_SDR", "t_peak_SDR", "peak_SAR", "t_peak_SAR", "peak_SVR", "settling_time"]
    chamber = ["direction", "variant", "v_extension", "p1_min", "t_cavitation", "cavitation"]
    return table_html(rows[peaks]) + table_html(rows[chamber]) + CAVITATION_NOTE


def figures_chapter5(d: dict, figs: Figures) -> dict[str, str]:
    """Plots; returns extra HTML per figure (tables) keyed by figure number."""
    from . import plots as P

    sh, sw = d["shocks"], d["sweeps"]
    extra: dict[str, str] = {}
    figs.save("5.1", P.shock_pair(sh, "step", "SDR", ("HP", "linear"), 4.0, "rounded step"))
    figs.save("5.2", P.shock_pair(sh, "step", "SAR", ("HP", "linear"), 1.0, "rounded step"))
    figs.save("5.3", P.shock_pair(sh, "pulse", "SDR", ("HP", "linear"), 4.0, "rounded pulse"))
    figs.save("5.4", P.shock_pair(sh, "pulse", "SAR", ("HP", "linear"), 0.5, "rounded pulse"))
    figs.save("5.5", P.shock_pair(sh, "step", "SDR", ("HP", "compressible"), 4.0, "rounded step"))
    figs.save("5.6", P.shock_pair(sh, "step", "SAR", ("HP", "compressible"), 1.0, "rounded step"))
    figs.save("5.7", P.shock_pair(sh, "pulse", "SDR", ("HP", "compressible"), 4.0, "rounded pulse"))
    figs.save("5.8", P.shock_pair(sh, "pulse", "SAR", ("HP", "compressible"), 0.5, "rounded pulse"))
    for n in ("5.1", "5.3", "5.5", "5.7"):
        extra[n] = shock_table_html(sh, "step" if n in ("5.1", "5.5") else "pulse")
    figs.save("5.9", P.steady_state_history(d["typical"], 0.05))
    lab = lambda k: X.VARIANTS[k][0]
    lin_df = sw["linear"]
    comparator = lambda col: [
        ("linear-spring comparator (compression = expansion)", lin_df["f"], lin_df[col], "-.", "linear")
    ]
    figs.save(
        "5.10",
        P.sweep_plot(
            [(lab("HP"), sw["HP"], "HP")],
            "DTR_compression",
            "DTR_expansion",
            DTR_LABEL,
            extra=comparator("DTR_expansion"),
        ),
    )
    figs.save(
        "5.11",
        P.sweep_plot(
            [(lab("HP"), sw["HP"], "HP")],
            "ACTR_compression",
            "ACTR_expansion",
            ACTR_LABEL,
            extra=comparator("ACTR_expansion"),
        ),
    )
    inc_comp = [
        ("incompressible", sw["HP"], "HP"),
        ("compressible (β = 1.374e9 Pa)", sw["compressible"], "compressible"),
    ]
    figs.save("5.12", P.sweep_plot(inc_comp, "DTR_compression", "DTR_expansion", DTR_LABEL))
    figs.save("5.13", P.sweep_plot(inc_comp, "ACTR_compression", "ACTR_expansion", ACTR_LABEL))
    linz, lin = d["linz"], d["lin"]
    f_r = float(lin.loc[lin["DTR"].idxmax(), "f"])
    lp = linz.point(f_r)
    s, Fn, Fl = linz.spring_forces(lp.Z_rel)
    figs.save(
        "5.14",
        P.force_plot(
            s * 1000, Fn, Fl, "strut compression s (mm)", f"gas spring at {f_r:.2f} Hz, K_eq = {lp.K_eq:.0f} N/m"
        ),
    )
    v, Dn, Dl = linz.damper_forces(f_r, lp.Z_rel)
    figs.save(
        "5.15",
        P.force_plot(
            v, Dn, Dl, "compression rate v (m/s)", f"orifice + friction at {f_r:.2f} Hz, C_eq = {lp.C_eq:.0f} N s/m"
        ),
    )
    linear_eq = [("local equivalent linear (DTR = ACTR)", lin["f"], lin["DTR"], "-.")]
    figs.save(
        "5.16",
        P.sweep_plot([(lab("HP"), sw["HP"], "HP")], "DTR_compression", "DTR_expansion", DTR_LABEL, extra=linear_eq),
    )
    figs.save(
        "5.17",
        P.sweep_plot(
            [(lab("HP"), sw["HP"], "HP")],
            "ACTR_compression",
            "ACTR_expansion",
            ACTR_LABEL,
            extra=[("local equivalent linear (DTR = ACTR)", lin["f"], lin["ACTR"], "-.")],
        ),
    )
    extra["5.16"] = table_html(
        lin[["f", "DTR", "K_eq", "C_eq", "Z_rel", "iterations", "converged"]].iloc[:: max(1, len(lin) // 12)]
    )
    beta_curves = [
        ("β = β₀", sw["compressible"], "compressible"),
        ("β = 10 % β₀", sw["beta_0.1"], "beta_0.1"),
        ("β = 1 % β₀", sw["beta_0.01"], "beta_0.01"),
    ]
    figs.save("5.18", P.sweep_plot(beta_curves, "DTR_compression", "DTR_expansion", DTR_LABEL))
    figs.save("5.19", P.sweep_plot(beta_curves, "ACTR_compression", "ACTR_expansion", ACTR_LABEL))
    figs.save("5.20", P.spectrum_plot(d["beta"], "step"))
    figs.save("5.21", P.spectrum_plot(d["beta"], "pulse"))
    for n, kind in (("5.20", "step"), ("5.21", "pulse")):
        b = d["beta"]
        extra[n] = (
            table_html(
                b[b["kind"] == kind][["direction", "beta_ratio", "peak_SDR", "peak_SAR", "settling_time", "cavitation"]]
            )
            + CAVITATION_NOTE
        )
    for (n_dtr, n_actr), study in zip(
        (("5.22", "5.23"), ("5.24", "5.25"), ("5.26", "5.27"), ("5.28", "5.29")), ("alpha", "gamma", "V_g1", "P_g1")
    ):
        vs = X.PARAMETER_STUDIES[study][1]
        curves = [(X.VARIANTS[v][0] if v != "HP" else "nominal (Table 2.1)", sw[v], v) for v in vs]
        # the nominal strut first: drawn wide and light under the variants
        curves = sorted(curves, key=lambda c: c[2] != "HP")
        figs.save(n_dtr, P.sweep_plot(curves, "DTR_compression", "DTR_expansion", DTR_LABEL))
        figs.save(n_actr, P.sweep_plot(curves, "ACTR_compression", "ACTR_expansion", ACTR_LABEL))
        ps = d["pshocks"]
        rows = ps[ps["variant"].isin(vs)][["kind", "direction", "variant", "peak_SDR", "peak_SAR", "settling_time"]]
        extra[n_dtr] = (
            "<p>Resonances of the sweeps:</p>"
            + resonance_tables(sw, vs)
            + "<p>Shock peaks (|Z| = 0.10 m):</p>"
            + table_html(rows)
        )
    extra["5.10"] = resonance_tables(sw, ["HP", "linear", "compressible"])
    extra["5.18"] = resonance_tables(sw, ["compressible", "beta_0.1", "beta_0.01"])
    return extra


def resonance_tables(sw: Mapping[str, pd.DataFrame], variants: Sequence[str]) -> str:
    """The resonance table as two narrow tables (DTR | ACTR and the 10 Hz values)."""
    rt = resonance_table(sw, variants)
    return table_html(
        rt[
            [
                "variant",
                "f_DTR_compression",
                "peak_DTR_compression",
                "f_DTR_expansion",
                "peak_DTR_expansion",
                "DTR_c_10Hz",
                "DTR_e_10Hz",
            ]
        ]
    ) + table_html(
        rt[
            [
                "variant",
                "f_ACTR_compression",
                "peak_ACTR_compression",
                "f_ACTR_expansion",
                "peak_ACTR_expansion",
                "unconverged",
            ]
        ]
    )


def resonance_table(sw: Mapping[str, pd.DataFrame], variants: Sequence[str]) -> pd.DataFrame:
    rows = []
    for v in variants:
        df = sw[v]
        r = {"variant": X.VARIANTS[v][0]}
        for col in ("DTR_compression", "DTR_expansion", "ACTR_compression", "ACTR_expansion"):
            f, p = isolator.resonance(df, col)
            r[f"f_{col}"] = f
            r[f"peak_{col}"] = p
        r["DTR_c_10Hz"] = C.at(df, "DTR_compression", 10.0)
        r["DTR_e_10Hz"] = C.at(df, "DTR_expansion", 10.0)
        r["unconverged"] = int((~df["converged"].astype(bool)).sum())
        rows.append(r)
    return pd.DataFrame(rows)


# ---- Chapter 6 -------------------------------------------------------------------------------
def run_chapter6(fmu: str, cache: Cache, grid: np.ndarray, timer: Timer) -> dict:
    d: dict = {}
    d["sweeps"] = X.vehicle_sweeps(freqs=grid, fmu=fmu, cache=cache)
    timer.mark(
        f"vehicle frequency response: {len(X.VEHICLE_CONFIGS)} configurations x {len(X.HARMONIC_Y)} "
        f"amplitudes x {len(grid)} frequencies"
    )
    d["bumps"] = X.bump_matrix(fmu=fmu, cache=cache)
    timer.mark("bump matrix")
    return d


VEH_LABELS = {
    "conventional": "conventional",
    "HP_equilibrium": "HP, sizing = equilibrium (N17)",
    "HP_thesis_A5": "HP, sizing = thesis_A5 (N17)",
}
VEH_SHORT = {"conventional": "conventional", "HP_equilibrium": "HP equilibrium", "HP_thesis_A5": "HP thesis_A5"}
VEH_SWEEP_FIGS = {
    "6.1": ("bounce", "hull bounce transmissibility y_h / Y (dimensionless)"),
    "6.2": ("bounce_acceleration", "bounce acceleration transmissibility a_h / (ω² Y) (dimensionless)"),
    "6.3": ("pitch", "pitch transmissibility φ_h / Y (rad/m)"),
    "6.4": ("pitch_acceleration", "pitch acceleration transmissibility α_h / Y (rad/s² per m)"),
    "6.5": ("wheel1", "road wheel 1 transmissibility y_1 / Y (dimensionless)"),
    "6.6": ("wheel3", "road wheel 3 transmissibility y_3 / Y (dimensionless)"),
    "6.7": ("wheel5", "road wheel 5 transmissibility y_5 / Y (dimensionless)"),
}
TRANSMISSIBILITY_UNIT = {
    "bounce": "dimensionless",
    "bounce_acceleration": "dimensionless",
    "pitch": "rad/m",
    "pitch_acceleration": "rad/s² per m",
    "wheel1": "dimensionless",
    "wheel3": "dimensionless",
    "wheel5": "dimensionless",
}
CHANNELS = {
    "bounce": ("y_h", "hull bounce y_h (m)"),
    "bounce_acceleration": ("a_h", "hull bounce acceleration a_h (m/s²)"),
    "pitch": ("phi_h", "pitch φ_h (rad)"),
    "pitch_acceleration": ("alpha_h", "pitch acceleration α_h (rad/s²)"),
    "wheel1": ("wheel[1].y", "wheel 1 bounce y_1 (m)"),
    "wheel3": ("wheel[3].y", "wheel 3 bounce y_3 (m)"),
    "wheel5": ("wheel[5].y", "wheel 5 bounce y_5 (m)"),
}
PEAK_UNIT = {
    "bounce": "m",
    "bounce_acceleration": "m/s²",
    "pitch": "rad",
    "pitch_acceleration": "rad/s²",
    "wheel1": "m",
    "wheel3": "m",
    "wheel5": "m",
}
RATIO_UNIT = {
    "bounce": "dimensionless",
    "bounce_acceleration": "1/s²",
    "pitch": "rad/m",
    "pitch_acceleration": "rad/s² per m",
    "wheel1": "dimensionless",
    "wheel3": "dimensionless",
    "wheel5": "dimensionless",
}
CHANNEL_NAME = {
    "bounce": "hull bounce",
    "bounce_acceleration": "hull bounce acceleration",
    "pitch": "pitch",
    "pitch_acceleration": "pitch acceleration",
    "wheel1": "wheel 1 bounce",
    "wheel3": "wheel 3 bounce",
    "wheel5": "wheel 5 bounce",
}


#: The bump figures of one speed in the thesis's order: (kind, channel key, r_B or None for the
#: peak chart). Ch. 6.4 shows the same 21 figures at 4.17 m/s (Figs 6.8-6.28) and at 6.94 m/s
#: (Figs 6.29-6.49).
BUMP_FIGURES_PER_SPEED = [
    ("t", "bounce", 0.2032),
    ("t", "bounce", 0.3048),
    ("p", "bounce", None),
    ("t", "bounce_acceleration", 0.2032),
    ("t", "bounce_acceleration", 0.3048),
    ("p", "bounce_acceleration", None),
    ("t", "pitch", 0.2032),
    ("t", "pitch", 0.3048),
    ("p", "pitch", None),
    ("t", "pitch_acceleration", 0.2032),
    ("t", "pitch_acceleration", 0.3048),
    ("p", "pitch_acceleration", None),
    ("t", "wheel1", 0.2032),
    ("t", "wheel5", 0.2032),
    ("t", "wheel1", 0.3048),
    ("t", "wheel5", 0.3048),
    ("p", "wheel1", None),
    ("p", "wheel5", None),
    ("t", "wheel3", 0.2032),
    ("t", "wheel3", 0.3048),
    ("p", "wheel3", None),
]
#: (v_x, number of its first figure in Ch. 6).
BUMP_SPEEDS = [(4.17, 8), (6.94, 29)]


def bump_figure_plan() -> list[tuple[str, str, str, float | None, float]]:
    """(figure number, kind, channel key, r_B or None for the peak chart, v_x) for Figs 6.8-6.49."""
    return [
        (f"6.{first + k}", kind, ch, r, v)
        for v, first in BUMP_SPEEDS
        for k, (kind, ch, r) in enumerate(BUMP_FIGURES_PER_SPEED)
    ]


def figures_chapter6(d: dict, figs: Figures) -> dict[str, str]:
    from . import plots as P

    extra: dict[str, str] = {}
    sw = d["sweeps"]
    for n, (key, ylabel) in VEH_SWEEP_FIGS.items():
        panels = [
            (f"harmonic amplitude Y = {Y} m (N19)", [(VEH_LABELS[c], sw[(c, Y)], c) for c in X.VEHICLE_CONFIGS])
            for Y in X.HARMONIC_Y
        ]
        figs.save(n, P.vehicle_sweep_plot(panels, key, ylabel))
        extra[n] = table_html(vehicle_peak_table(sw, key))
    bumps = d["bumps"]
    for n, kind, ch, r, v in bump_figure_plan():
        if kind == "t":
            runs = [(VEH_LABELS[c], bumps[(c, r, v)], c) for c in X.VEHICLE_CONFIGS]
            figs.save(n, P.vehicle_history(runs, CHANNELS[ch][0], CHANNELS[ch][1], stacked=ch.endswith("acceleration")))
        else:
            groups = [
                (f"r_B = {rb} m", [bumps[(c, rb, v)].ratios()[f"{ch}_ratio"] for c in X.VEHICLE_CONFIGS])
                for rb in X.BUMP_RADII
            ]
            figs.save(
                n,
                P.peak_bars(
                    groups,
                    [VEH_LABELS[c] for c in X.VEHICLE_CONFIGS],
                    f"peak {CHANNEL_NAME[ch]} / r_B ({RATIO_UNIT[ch]})",
                    keys=list(X.VEHICLE_CONFIGS),
                ),
            )
            rows = []
            for rb in X.BUMP_RADII:
                for c in X.VEHICLE_CONFIGS:
                    q = bumps[(c, rb, v)].ratios()
                    rows.append(
                        {
                            "r_B (m)": rb,
                            "configuration": VEH_LABELS[c],
                            f"peak ({PEAK_UNIT[ch]})": q[f"{ch}_peak"],
                            f"peak / r_B ({RATIO_UNIT[ch]})": q[f"{ch}_ratio"],
                            "t at peak (s)": q[f"{ch}_t_peak"],
                            "settling time (s)": q[f"{ch}_settling"],
                        }
                    )
            extra[n] = table_html(pd.DataFrame(rows))
    return extra


def vehicle_peak_table(sw: Mapping[tuple[str, float], pd.DataFrame], key: str) -> pd.DataFrame:
    rows = []
    unit = TRANSMISSIBILITY_UNIT[key]
    for (c, Y), df in sw.items():
        for lo, hi, band in (
            (*VEH_HULL, f"hull ({VEH_HULL[0]}-{VEH_HULL[1]} Hz)"),
            (*VEH_WHEEL, f"wheel ({VEH_WHEEL[0]:g}-{VEH_WHEEL[1]:g} Hz)"),
        ):
            b = df[(df["f"] >= lo) & (df["f"] <= hi)]
            if len(b):
                i = b[key].idxmax()
                rows.append(
                    {
                        "configuration": VEH_LABELS[c],
                        "Y (m)": Y,
                        "band": band,
                        "f_peak (Hz)": df.loc[i, "f"],
                        f"peak transmissibility ({unit})": df.loc[i, key],
                    }
                )
    return pd.DataFrame(rows)


# ---- HTML -------------------------------------------------------------------------------------
CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;\
color:#222;line-height:1.4}
h1{font-size:1.6em} h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em} h3{font-size:1.05em}
a{color:#0b5cad}
table{border-collapse:collapse;font-size:.82em;margin:.5em 0;max-width:100%} \
td,th{border:1px solid #ccc;padding:.2em .45em;text-align:right;vertical-align:top}
th{background:#f3f3f3;font-weight:600;text-align:center} td.l{text-align:left} th.l{text-align:left}
.ok{background:#e3f6e3} .part{background:#fff4d6} .no{background:#fbe1e1}
figure{margin:1em 0} figcaption{font-style:italic;margin-bottom:.4em} img{max-width:100%;border:1px solid #eee}
.claim{margin:.3em 0 .8em 0} .small{font-size:.85em;color:#555} \
.note{font-size:.88em;background:#f7f7fb;border-left:3px solid #99c;padding:.3em .7em;margin:.5em 0}
nav.toc{background:#fafafa;border:1px solid #ddd;padding:.5em 1em;margin:1em 0} \
nav.toc ol{margin:.2em 0 .2em 1.2em;padding:0} nav.toc li{margin:.1em 0}
nav.toc .figs a{display:inline-block;min-width:3.2em;font-size:.9em}
dl.glossary dt{font-weight:600;margin-top:.6em} dl.glossary dd{margin-left:1.5em}
section{margin-bottom:1.5em} .top{font-size:.8em;float:right}
"""

COLUMN_LABELS: dict[str, str] = {
    "kind": "shock",
    "direction": "base",
    "variant": "variant",
    "peak_SDR": "peak |SDR| (dimensionless)",
    "t_peak_SDR": "t at peak SDR (s)",
    "peak_SAR": "peak |SAR| (dimensionless)",
    "t_peak_SAR": "t at peak SAR (s)",
    "peak_SVR": "peak |SVR| (dimensionless)",
    "settling_time": "settling time (s)",
    "cavitation": "cavitation (p_1 < 0)",
    "v_extension": "peak extension speed v_p − v_o (m/s)",
    "p1_min": "lowest chamber I pressure p_1 (MPa, absolute)",
    "t_cavitation": "time with p_1 < 0 (ms)",
    "beta_ratio": "β / β₀ (dimensionless; ∞ = incompressible)",
    "f": "f (Hz)",
    "DTR": "DTR = ACTR, linearized (dimensionless)",
    "K_eq": "K_eq (N/m)",
    "C_eq": "C_eq (N s/m)",
    "Z_rel": "relative amplitude (m)",
    "iterations": "iterations (count)",
    "converged": "converged",
    "f_DTR_compression": "resonance, DTR compression (Hz)",
    "peak_DTR_compression": "peak DTR compression (dimensionless)",
    "f_DTR_expansion": "resonance, DTR expansion (Hz)",
    "peak_DTR_expansion": "peak DTR expansion (dimensionless)",
    "f_ACTR_compression": "resonance, ACTR compression (Hz)",
    "peak_ACTR_compression": "peak ACTR compression (dimensionless)",
    "f_ACTR_expansion": "resonance, ACTR expansion (Hz)",
    "peak_ACTR_expansion": "peak ACTR expansion (dimensionless)",
    "DTR_c_10Hz": "DTR compression at 10 Hz (dimensionless)",
    "DTR_e_10Hz": "DTR expansion at 10 Hz (dimensionless)",
    "unconverged": "frequencies without steady state (count)",
}
"""Column headers of the report's tables: every quantity with its unit (the DataFrames keep
their short column names, which the tests and verdicts.json use)."""


def fmt(x: object) -> str:
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        if not math.isfinite(x):
            return "∞" if x > 0 else ("−∞" if x < 0 else "–")
        a = abs(x)
        if a != 0 and (a < 1e-3 or a >= 1e6):
            return f"{x:.4g}"
        return f"{x:.4g}" if a < 1000 else f"{x:.0f}"
    return html.escape(str(x))


def table_html(df: pd.DataFrame, labels: dict[str, str] | None = None) -> str:
    labels = COLUMN_LABELS | (labels or {})
    head = "".join(f"<th>{html.escape(labels.get(str(c), str(c)))}</th>" for c in df.columns)
    body = []
    for _, row in df.iterrows():
        cells = "".join(f"<td class='l'>{fmt(v)}</td>" if isinstance(v, str) else f"<td>{fmt(v)}</td>" for v in row)
        body.append(f"<tr>{cells}</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


class Links:
    """Links from the report to the documents it cites (relative to the output directory, so that
    the page and the repository can move together)."""

    def __init__(self, out: Path):
        from . import fmu as _fmu

        docs = _fmu.repo_root() / "docs"
        self.docs = os.path.relpath(docs, Path(out).resolve()).replace(os.sep, "/") if docs.is_dir() else None
        self.claim_figure: dict[str, str] = {}

    def doc(self, name: str, text: str | None = None) -> str:
        t = html.escape(text or f"docs/{name}")
        return f"<a href='{self.docs}/{name}'>{t}</a>" if self.docs else t

    def linkify(self, escaped: str) -> str:
        """Notes N1-N21 to the misprint table, claim numbers to their first figure section."""
        if self.docs:
            escaped = re.sub(
                r"docs/([a-z-]+\.md)", lambda m: f"<a href='{self.docs}/{m.group(1)}'>docs/{m.group(1)}</a>", escaped
            )
            escaped = re.sub(
                r"\b(N(?:[1-9]|1[0-9]|2[0-1]))\b",
                lambda m: f"<a href='{self.docs}/thesis-misprints.md'>{m.group(1)}</a>",
                escaped,
            )
        return re.sub(
            r"\b(C[56]\.\d+)\b",
            lambda m: (
                f"<a href='#fig{self.claim_figure[m.group(1)]}'>{m.group(1)}</a>"
                if m.group(1) in self.claim_figure
                else m.group(1)
            ),
            escaped,
        )


LINKS: Links | None = None


def _link(text: str) -> str:
    e = html.escape(text)
    return LINKS.linkify(e) if LINKS else e


def status_class(s: str) -> str:
    return {C.REPRODUCED: "ok", C.PARTLY: "part"}.get(s, "no")


def verdict_html(v: C.Verdict) -> str:
    parts = "; ".join(f"{html.escape(k)}: {'yes' if ok else 'no'}" for k, ok in v.parts.items())
    return (
        f"<div class='claim'><b>{v.claim}</b> [{html.escape(v.reading)}] <span "
        f"class='{status_class(v.status)}'>&nbsp;{v.status}&nbsp;</span><br>"
        f"{_link(v.detail)}<br><span class='small'>{parts}</span></div>"
    )


def summary_html(verdicts: dict[str, list[C.Verdict]], claim_texts: dict[str, str]) -> str:
    rows = []
    for cid, vs in verdicts.items():
        for i, v in enumerate(vs):
            first = (
                f"<td class='l' rowspan='{len(vs)}'><b>{_link(cid)}</b></td><td class='l' "
                f"rowspan='{len(vs)}'>{_link(claim_texts.get(cid, ''))}</td>"
                if i == 0
                else ""
            )
            rows.append(
                f"<tr>{first}<td class='l'>{html.escape(v.reading)}</td><td class='l "
                f"{status_class(v.status)}'>{v.status}</td><td class='l'>{_link(v.detail)}</td></tr>"
            )
    return (
        "<table><tr><th>claim</th><th>thesis says</th><th>reading</th><th>verdict</th><th>our numbers</th></tr>"
        + "".join(rows)
        + "</table>"
    )


def verdicts_markdown(verdicts: dict[str, list[C.Verdict]]) -> str:
    """The verdict table as Markdown: claim, reading, verdict, statements (Y/N), numbers."""
    rows = ["| claim | reading | verdict | statements | our numbers |", "| --- | --- | --- | --- | --- |"]
    for cid, vs in verdicts.items():
        for v in vs:
            st = "; ".join(f"{'✔' if ok else '✘'} {k}" for k, ok in v.parts.items())
            rows.append(f"| {cid} | {v.reading} | {v.status} | {st} | {v.detail} |".replace("\n", " "))
    return "\n".join(rows) + "\n"


def section_html(number: str, fig_path: str | None, verdicts: list[C.Verdict], extra: str = "", note: str = "") -> str:
    img = (
        f"<img src='{fig_path}' alt='Figure {number}'>"
        if fig_path
        else "<p><i>not regenerated: " + html.escape(note) + "</i></p>"
    )
    return (
        f"<section id='fig{number}'><h3>Figure {number} <a class='top' href='#toc'>contents "
        f"↑</a></h3><figure><figcaption>{html.escape(CAPTIONS.get(number, ''))}</figcaption>{img}</figure>"
        + "".join(verdict_html(v) for v in verdicts)
        + extra
        + "</section>"
    )


def bump_matrix_html(bumps: Mapping[tuple[str, float, float], vehicle.BumpResult]) -> str:
    """The bump matrix transposed (one row per quantity, one column per configuration and bump)
    and split by speed, so that it fits the page."""
    out = []
    q = {key: b.ratios() for key, b in bumps.items()}
    configs = list(dict.fromkeys(c for c, _, _ in bumps))
    radii = sorted({r for _, r, _ in bumps})
    speeds = sorted({v for _, _, v in bumps})
    rows = []
    for ch in ("bounce", "bounce_acceleration", "pitch", "pitch_acceleration", "wheel1", "wheel3", "wheel5"):
        rows.append((f"peak {CHANNEL_NAME[ch]} ({PEAK_UNIT[ch]})", f"{ch}_peak"))
        rows.append((f"peak {CHANNEL_NAME[ch]} / r_B ({RATIO_UNIT[ch]})", f"{ch}_ratio"))
    rows += [("t at peak wheel 1 bounce (s)", "wheel1_t_peak"), ("t at peak wheel 5 bounce (s)", "wheel5_t_peak")]
    rows += [
        (f"settling time, {CHANNEL_NAME[ch]} (s)", f"{ch}_settling") for ch in ("bounce", "pitch", "wheel1", "wheel5")
    ]
    rows += [("largest arm rotation |θ_i| (rad)", "max_arm_rotation")]
    for v in speeds:
        head1 = (
            "<tr><th class='l' rowspan='2'>quantity</th>"
            + "".join(f"<th colspan='{len(configs)}'>r_B = {r} m</th>" for r in radii)
            + "</tr>"
        )
        head2 = (
            "<tr>" + "".join(f"<th>{html.escape(VEH_SHORT.get(c, c))}</th>" for _ in radii for c in configs) + "</tr>"
        )
        body = "".join(
            f"<tr><td class='l'>{html.escape(label)}</td>"
            + "".join(f"<td>{fmt(q[(c, r, v)][k])}</td>" for r in radii for c in configs if (c, r, v) in q)
            + "</tr>"
            for label, k in rows
        )
        out.append(f"<h4>v_x = {v} m/s</h4><table>{head1}{head2}{body}</table>")
    return "".join(out)


def numbers_html(d5: dict, d6: dict | None) -> str:
    st, sf = d5["static_analytic"], d5["static_fmu"]
    rows = [
        (
            "static gas pressure P3φ (eq. 2.5)",
            f"{st.P3 / 1e6:.4f} MPa",
            f"{sf.get('strut.p_gas', float('nan')) / 1e6:.4f} MPa",
        ),
        (
            "static gas volume V3φ (eq. 2.7)",
            f"{st.V3 * 1e3:.4f} l",
            f"{sf.get('strut.V_gas', float('nan')) * 1e3:.4f} l",
        ),
        ("static deflection z_s1 (eqs 2.9, 2.10)", f"{st.z_s1 * 1000:.3f} mm", "(displacements are measured from it)"),
        ("comparator rate K_lin (eq. 3.25)", f"{st.K_lin:.1f} N/m ({st.f_n:.3f} Hz)", ""),
        ("orifice coefficient C_v (eq. 3.9)", f"{st.C_v:.2f} N s²/m²", ""),
    ]
    out = (
        "<h3 id='num-static'>Static state (Table 2.1)</h3><table><tr><th>quantity</th><th>closed "
        "form</th><th>FMU at rest</th></tr>"
        + "".join(f"<tr><td class='l'>{a}</td><td>{b}</td><td>{c}</td></tr>" for a, b, c in rows)
        + "</table>"
    )
    out += "<h3 id='num-sweeps'>Frequency response (Z = 0.05 m): resonances and peaks</h3>" + resonance_tables(
        d5["sweeps"], list(X.VARIANTS)
    )
    lin = d5["lin"]
    i = lin["DTR"].idxmax()
    out += (
        f"<p>Linearized (Ch. 3.4): peak DTR = ACTR {lin.loc[i, 'DTR']:.3f} at {lin.loc[i, 'f']:.3f} Hz (K_eq "
        f"{lin.loc[i, 'K_eq']:.0f} N/m, C_eq {lin.loc[i, 'C_eq']:.0f} N s/m).</p>"
    )
    out += (
        "<h3 id='num-shocks'>Shock peaks (|Z| = 0.10 m, ν = 15)</h3>"
        + table_html(
            X.shock_table(d5["shocks"])[
                ["kind", "direction", "variant", "peak_SDR", "peak_SAR", "peak_SVR", "settling_time", "cavitation"]
            ]
        )
        + CAVITATION_NOTE
    )
    if d6:
        out += "<h3 id='num-vehicle'>Vehicle: resonances and peak transmissibilities</h3>"
        for key in ("bounce", "bounce_acceleration", "pitch", "pitch_acceleration", "wheel1", "wheel3", "wheel5"):
            out += f"<p><b>{CHANNEL_NAME[key]}</b></p>" + table_html(vehicle_peak_table(d6["sweeps"], key))
        out += "<h3 id='num-bumps'>Bump matrix (x_o = 2.5 m, 6 s)</h3>" + bump_matrix_html(d6["bumps"])
    return out


def _md(df: pd.DataFrame) -> str:
    head = "| " + " | ".join(str(c) for c in df.columns) + " |"
    sep = "| " + " | ".join("---" for _ in df.columns) + " |"
    body = ["| " + " | ".join(fmt(v) for v in row) + " |" for _, row in df.iterrows()]
    return "\n".join([head, sep, *body]) + "\n"


def numbers_markdown(d5: dict, d6: dict | None) -> str:
    """The numbers issue 4 asks for, as Markdown tables (docs/reproduction.md quotes them)."""
    st, sf = d5["static_analytic"], d5["static_fmu"]
    out = [
        "### Isolator: static state (Table 2.1)\n",
        f"P3φ = {st.P3 / 1e6:.4f} MPa (FMU at rest {sf.get('strut.p_gas', float('nan')) / 1e6:.4f} MPa), V3φ = "
        f"{st.V3 * 1e3:.4f} l (FMU {sf.get('strut.V_gas', float('nan')) * 1e3:.4f} l), static deflection z_s1 = "
        f"{st.z_s1 * 1000:.3f} mm, K_lin = {st.K_lin:.1f} N/m ({st.f_n:.3f} Hz), C_v = {st.C_v:.2f} N s²/m².\n",
    ]
    rt = resonance_table(d5["sweeps"], list(X.VARIANTS))
    out.append("### Isolator: resonances and peak transmissibilities (Z = 0.05 m)\n")
    out.append(
        _md(
            rt[
                [
                    "variant",
                    "f_DTR_compression",
                    "peak_DTR_compression",
                    "f_DTR_expansion",
                    "peak_DTR_expansion",
                    "peak_ACTR_compression",
                    "peak_ACTR_expansion",
                    "DTR_c_10Hz",
                    "DTR_e_10Hz",
                    "unconverged",
                ]
            ]
        )
    )
    lin = d5["lin"]
    i = lin["DTR"].idxmax()
    out.append(
        f"\nLinearized (Ch. 3.4): peak DTR = ACTR {lin.loc[i, 'DTR']:.3f} at {lin.loc[i, 'f']:.3f} Hz (K_eq "
        f"{lin.loc[i, 'K_eq']:.0f} N/m, C_eq {lin.loc[i, 'C_eq']:.0f} N s/m).\n"
    )
    out.append("### Isolator: shock peaks (|Z| = 0.10 m, ν = 15)\n")
    out.append(
        _md(X.shock_table(d5["shocks"])[["kind", "direction", "variant", "peak_SDR", "peak_SAR", "settling_time"]])
    )
    ps = d5["pshocks"]
    out.append("\nParametric variants (shock peaks):\n")
    out.append(_md(ps[["kind", "direction", "variant", "peak_SDR", "peak_SAR", "settling_time"]]))
    b = d5["beta"]
    out.append("\nBulk-modulus spectra (β/β₀; ∞ = incompressible):\n")
    out.append(_md(b[["kind", "direction", "beta_ratio", "peak_SDR", "peak_SAR", "settling_time"]]))
    if d6:
        rows = []
        for (c, Y), df in d6["sweeps"].items():
            r = {"configuration": VEH_LABELS[c], "Y (m)": Y}
            for key, band, name in (
                ("bounce", VEH_HULL, "bounce"),
                ("bounce_acceleration", VEH_HULL, "bounce acc."),
                ("pitch", VEH_HULL, "pitch (rad/m)"),
                ("pitch_acceleration", VEH_WHEEL, "pitch acc. (rad/s²/m)"),
                ("wheel1", VEH_WHEEL, "wheel 1"),
                ("wheel3", VEH_WHEEL, "wheel 3"),
                ("wheel5", VEH_WHEEL, "wheel 5"),
            ):
                bb = df[(df["f"] >= band[0]) & (df["f"] <= band[1])]
                k = bb[key].idxmax()
                r[name] = f"{df.loc[k, key]:.3g} @ {df.loc[k, 'f']:.3g} Hz"
            r["aperiodic points"] = int((~df["converged"].astype(bool)).sum())
            rows.append(r)
        out.append("\n### Vehicle: resonances and peak transmissibilities (hull band 0.5-3 Hz, wheel band 9-14 Hz)\n")
        out.append(_md(pd.DataFrame(rows)))
        rows = []
        for (c, r_B, v), bump in d6["bumps"].items():
            q = bump.ratios()
            rows.append(
                {
                    "configuration": VEH_LABELS[c],
                    "v_x": v,
                    "r_B": r_B,
                    "bounce (m)": q["bounce_peak"],
                    "bounce / r_B": q["bounce_ratio"],
                    "bounce acc. (m/s²)": q["bounce_acceleration_peak"],
                    "pitch (rad)": q["pitch_peak"],
                    "pitch / r_B (rad/m)": q["pitch_ratio"],
                    "pitch acc. (rad/s²)": q["pitch_acceleration_peak"],
                    "wheel 1 / r_B": q["wheel1_ratio"],
                    "wheel 3 / r_B": q["wheel3_ratio"],
                    "wheel 5 / r_B": q["wheel5_ratio"],
                    "t_peak wheel 1 (s)": q["wheel1_t_peak"],
                    "t_peak wheel 5 (s)": q["wheel5_t_peak"],
                    "settling bounce / pitch / wheel 1 / wheel 5 (s)": " / ".join(
                        f"{q[f'{k}_settling']:.2f}" for k in ("bounce", "pitch", "wheel1", "wheel5")
                    ),
                    "max arm rotation (rad)": q["max_arm_rotation"],
                }
            )
        out.append("\n### Vehicle: bump matrix (x_o = 2.5 m, 6 s)\n")
        out.append(_md(pd.DataFrame(rows)))
    return "\n".join(out)


CAVITATION_NOTE = (
    "<p class='note'><b>cavitation</b>: yes means that chamber I's absolute pressure p_1 fell below zero during the "
    "run. The model (the thesis's, and ours, N21) does not limit chamber pressures, so the run goes on through that "
    "unphysical state; every shock run does it, because the ν = 15 shock drives the strut apart faster than 0.81 "
    "m/s. <a href='#gl-cavitation'>Glossary: cavitation</a>.</p>"
)


def _shock_speeds(nu: float = 15.0, omega_o: float | None = None) -> tuple[float, float]:
    """Peak base speed per metre of amplitude of the rounded step (3.5) and pulse (3.6, N9), 1/s."""
    from .params import OMEGA_O

    w = nu * (omega_o or OMEGA_O)
    tau = np.linspace(0.0, 10.0 / w, 20001)
    step = w**2 * tau * np.exp(-w * tau)
    pulse = (math.e * w) ** 2 / 4 * tau * np.exp(-w * tau) * np.abs(2 - w * tau)
    return float(step.max()), float(pulse.max())


def glossary_html(d5: dict) -> str:
    from .params import ISOLATOR_DEFAULTS, OMEGA_O

    st = d5["static_analytic"]
    A_p = ISOLATOR_DEFAULTS["strut.A_p"]
    v_cav = math.sqrt(st.P3 * A_p / st.C_v)
    dp1 = st.C_v / A_p / 1e6
    v_step, v_pulse = (x * 0.10 for x in _shock_speeds())
    L = LINKS or Links(Path("."))
    items = [
        (
            "SDR, SVR, SAR",
            "Shock displacement, velocity and acceleration ratios (thesis Ch. 5.2): SDR = z_p(t) / Z, SVR = v_p(t) / "
            "(ω_o Z), SAR = a_p(t) / (ω_o² Z), with z_p, v_p, a_p the isolator mass's displacement (from static "
            "equilibrium), velocity and acceleration, Z the signed shock amplitude (|Z| = 0.10 m) and ω_o = "
            f"{OMEGA_O} rad/s, the same for every variant (" + L.linkify("N9") + "). Dimensionless. "
            "The tables give the peaks of their absolute values.",
        ),
        (
            "DTR, ACTR",
            "Displacement and acceleration transmissibility ratios (eq. 5.1, "
            + L.linkify("N10")
            + ") of the periodic steady state under a harmonic "
            "base motion z_o = Z sin ωt, Z = 0.05 m. The hydropneumatic strut responds asymmetrically, so "
            "each comes in two modes: "
            "<i>compression</i> DTR = −min z_p / Z (the mass below its static position, the strut shortened) "
            "and <i>expansion</i> DTR = max z_p / Z; "
            "compression ACTR = max a_p / (ω² Z), expansion ACTR = −min a_p / (ω² Z). Dimensionless. "
            "Compression is drawn solid, expansion dashed.",
        ),
        (
            "ν, rounded step, rounded pulse",
            "The shock excitations of eqs. 3.5 and 3.6; ν = 15 is the shock severity: the base moves within about 2 "
            f"/ (ν ω_o) = {2 / (15 * OMEGA_O) * 1000:.0f} ms, with a peak speed of {v_step:.2f} m/s (step) and "
            f"{v_pulse:.2f} m/s (pulse) for |Z| = 0.10 m.",
        ),
        (
            "settling time",
            "Isolator: the last time |z_p − z_final| exceeds 5 % of |Z| within the 10 s record. Vehicle: the "
            "last time a channel exceeds 5 % of its own "
            "peak within the 6 s record (the vehicle returns to rest, final value 0). Vehicle settling times "
            "are uncertain by about ±0.5 s (" + L.doc("reproduction.md", "docs/reproduction.md") + ").",
        ),
        (
            "HP, comparator, conventional",
            "HP: the hydropneumatic strut (gas spring, orifice damper, seal friction, bump stops; "
            + L.doc("strut-model.md", "docs/strut-model.md")
            + '). Isolator comparator ("conventional suspension" of Chapter 5): a linear spring of the gas spring\'s '
            f"static rate K_lin = {st.K_lin:.0f} N/m with the same orifice, friction and stops (N8). Vehicle "
            '"conventional": torsion bars with dampers at stations 1 and 5 '
            'and torsion bars only at 2–4, the (2,1,1,1,2) layout; "HP": hydropneumatic struts at 1 and 5, '
            "the (3,1,1,1,3) layout (" + L.doc("vehicle-model.md", "docs/vehicle-model.md") + ").",
        ),
        (
            "readings",
            "Where the thesis leaves open an interpretation that decides a verdict, the report evaluates "
            "both and each verdict names its reading. "
            "Shocks: <i>down</i> (the thesis's convention: its positive step and pulse lower the base, "
            + L.linkify("N9")
            + ") and <i>up</i> (the base rises). "
            "Vehicle: strut sizing <i>equilibrium</i> or <i>thesis_A5</i> ("
            + L.linkify("N17")
            + "; equilibrium from exact virtual work, stiffer than the torsion bar; thesis_A5 the "
            "thesis's own static force, much softer), and for the frequency response the harmonic amplitude "
            "Y = 0.025 m or 0.05 m (" + L.linkify("N19") + ", "
            "the thesis does not give it). A verdict is reproduced, partly reproduced (some of its "
            "statements hold) or not reproduced in each reading.",
        ),
        (
            "aperiodic point (x in the vehicle's frequency responses)",
            "Near the wheel resonances and, at 0.05 m, the hull resonances the vehicle's response "
            "never becomes periodic (the arms swing onto their stops, "
            + L.linkify("N20")
            + "); the package then reports the envelope of the last 50 s, uncertain by about 10 %.",
        ),
        (
            "r_B, v_x, x_o",
            "Bump radius (0.2032 m, 0.3048 m), vehicle speed (4.17 m/s, 6.94 m/s), distance of the bump "
            "ahead of wheel 1 at t = 0 (2.5 m, " + L.linkify("N18") + "). "
            "peak / r_B is the peak response over the bump radius: dimensionless for displacements, 1/s² for "
            "the bounce acceleration, rad/m for pitch, rad/s² per m for the pitch acceleration.",
        ),
        (
            "cavitation",
            "An absolute chamber pressure below zero. In the incompressible strut, chamber I's pressure is the gas "
            "pressure minus the orifice's pressure drop while the strut extends: p_1 = p_gas − C_v v² / A_p, where "
            f"C_v / A_p = {dp1:.2f} MPa per (m/s)². At rest p_gas = P3φ = {st.P3 / 1e6:.3f} MPa, so p_1 falls below "
            f"zero as soon as the strut extends faster than √(P3φ A_p / C_v) = {v_cav:.2f} m/s (sooner, as the gas "
            "expands with the extension). The thesis's model has no limit on chamber pressures and neither has ours ("
            + L.linkify("N21")
            + "): the computation goes on through the unphysical negative "
            "pressure, the FMU raises <code>strut.cavitation</code> / <code>station[i].cavitation</code> "
            "while it lasts and warns once per run. A real strut would cavitate "
            "there (the oil boils or releases dissolved gas, the pressure stays near zero) and give less "
            "rebound damping than the model.",
        ),
        (
            "why every shock run cavitates",
            f"The ν = 15 shocks move the base by 0.10 m in a few tens of milliseconds, at up to {v_step:.1f} m/s "
            f"(step) or {v_pulse:.1f} m/s (pulse), far faster than the mass on its 1 Hz suspension can follow, so "
            "almost all of the base's speed appears across the strut. With the base moving down the strut is pulled "
            "apart at once; with the base up it is first compressed, then rebounds. Either way its extension speed "
            f"passes {v_cav:.2f} m/s and p_1 stays negative for tens of milliseconds (columns <i>peak extension "
            "speed</i>, <i>lowest chamber I pressure</i> and <i>time with p_1 &lt; 0</i> of the shock tables under "
            "Figs. 5.1, 5.3, 5.5 and 5.7). The thesis does not mention it; its shock figures evidently come from the "
            "same unlimited model, so the reproduction keeps the model as printed and the 'cavitation: yes' column "
            "records that its shock numbers rest on this state.",
        ),
        (
            "N1–N21, C5.x, C6.x",
            "N-numbers are the misprint and interpretation notes of "
            + L.doc("thesis-misprints.md", "docs/thesis-misprints.md")
            + "; C-numbers the claims of the thesis's prose, listed in the summary table, each linked to the "
            "figure it is read from.",
        ),
    ]
    return (
        "<dl class='glossary'>"
        + "".join(
            f"<dt id='gl-{html.escape(k.split(',')[0].split(' ')[0].lower())}'>{html.escape(k)}</dt><dd>{v}</dd>"
            for k, v in items
        )
        + "</dl>"
    )


def toc_html(fig5: list[str], fig6: list[str], has6: bool) -> str:
    figs = lambda ns: "<div class='figs'>" + " ".join(f"<a href='#fig{n}'>{n}</a>" for n in ns) + "</div>"
    items = [
        ("summary", "Summary of the verdicts", ""),
        ("glossary", "Glossary: ratios, readings, cavitation", ""),
        ("qualifiers", "Meaning of the prose's qualifiers", ""),
        (
            "numbers",
            "Numbers",
            "<ol><li><a href='#num-static'>static state</a></li><li><a href='#num-sweeps'>isolator "
            "resonances</a></li><li><a href='#num-shocks'>shock peaks</a></li>"
            + (
                "<li><a href='#num-vehicle'>vehicle resonances</a></li><li><a href='#num-bumps'>bump matrix</a></li>"
                if has6
                else ""
            )
            + "</ol>",
        ),
        ("ch5", "Chapter 5: single-DOF isolator", figs(fig5)),
        ("ch6", "Chapter 6: tracked vehicle", figs(fig6)),
        (report_ride.SECTION_ID, report_ride.TITLE, ""),
        ("runtime", "Runtime", ""),
    ]
    return (
        "<nav class='toc' id='toc'><b>Contents</b><ol>"
        + "".join(f"<li><a href='#{a}'>{t}</a>{sub}</li>" for a, t, sub in items)
        + "</ol></nav>"
    )


def write_html(
    out: Path,
    d5: dict,
    v5: Mapping[str, list[C.Verdict]],
    extra5: Mapping[str, str],
    figs: Figures,
    d6: dict | None,
    v6: Mapping[str, list[C.Verdict]] | None,
    extra6: Mapping[str, str] | None,
    note6: str,
    timer: Timer,
    meta: dict,
    ride_html: str = "",
) -> Path:
    from .claims6 import CLAIMS as CLAIMS6
    from .claims6 import FIG_CLAIMS as FIG_CLAIMS_6

    global LINKS
    LINKS = Links(out)
    fig5 = sorted(FIG_CLAIMS_5, key=lambda k: int(k.split(".")[1]))
    fig6 = sorted(FIG_CLAIMS_6, key=lambda k: int(k.split(".")[1]))
    for n in fig5:
        for cid in FIG_CLAIMS_5[n]:
            LINKS.claim_figure.setdefault(cid, n)
    for n in fig6:
        for cid in FIG_CLAIMS_6[n]:
            LINKS.claim_figure.setdefault(cid, n)
    texts = dict(C.CLAIMS) | dict(CLAIMS6)
    allv = dict(v5) | dict(v6 or {})
    counts = {}
    for vs in allv.values():
        for v in vs:
            counts[v.status] = counts.get(v.status, 0) + 1
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>Reproduction of the thesis through the "
        f"FMUs</title><style>{CSS}</style></head><body>"
    ]
    parts.append("<h1>Hydropneumatic suspension: the thesis's Chapters 5 and 6 reproduced through the FMUs</h1>")
    parts.append(
        "<p class='small'>"
        + html.escape(
            f"Generated {meta['date']} by hydropneumatic_repro; isolator FMU GUID {meta['guid5']}"
            + (f", vehicle FMU GUID {meta['guid6']}" if meta.get("guid6") else "")
            + f"; wall time {timer.total:.0f} s ({meta['cache']})."
        )
        + "</p>"
    )
    parts.append(
        "<p>Each section is one figure of F. R. Joo's thesis (its number and caption), regenerated from our "
        "FMUs, with the claims of the prose that it supports, our numbers, and a verdict per claim. "
        "Where an interpretation decides a verdict both readings are shown: shocks with the base moving down "
        "(the thesis's convention) and up ("
        + _link("N9")
        + "); the vehicle with both strut sizings ("
        + _link("N17")
        + ") and both harmonic amplitudes ("
        + _link("N19")
        + "). The qualifiers of the prose have one fixed meaning each, the same for every claim. "
        "Terms and abbreviations are in the <a href='#glossary'>glossary</a>; the method, scenarios and the "
        "discussion of every departure are in "
        + LINKS.doc("reproduction.md", "docs/reproduction.md")
        + ", the misprints and interpretation notes N1–N21 in "
        + LINKS.doc("thesis-misprints.md", "docs/thesis-misprints.md")
        + ".</p>"
    )
    parts.append(
        "<p>Colours: one per configuration in every figure; isolator: hydropneumatic blue, linear-spring "
        "comparator vermillion, compressible fluid green, the lower value of a "
        "parameter orange and the higher sky blue; vehicle: conventional vermillion, HP equilibrium sizing "
        "blue, HP thesis_A5 sizing purple. Compression mode solid, expansion dashed, "
        "the comparator's single curve and the local equivalent linear system (black) dash-dot.</p>"
    )
    parts.append("<p>Verdicts: " + ", ".join(f"{k}: {n}" for k, n in sorted(counts.items())) + ".</p>")
    parts.append(toc_html(fig5, fig6, d6 is not None))
    parts.append("<h2 id='summary'>Summary</h2>" + summary_html(allv, texts))
    parts.append("<h2 id='glossary'>Glossary</h2>" + glossary_html(d5))
    parts.append(
        "<h2 id='qualifiers'>Meaning of the prose's qualifiers</h2>"
        + table_html(pd.DataFrame(RULES, columns=["the prose says", "it means here"]))
    )
    parts.append("<h2 id='numbers'>Numbers</h2>" + numbers_html(d5, d6))
    parts.append("<h2 id='ch5'>Chapter 5: single-DOF isolator</h2>")
    for n in fig5:
        vs = [v for cid in FIG_CLAIMS_5[n] for v in v5.get(cid, [])]
        parts.append(section_html(n, figs.paths.get(n), vs, extra5.get(n, "")))
    parts.append("<h2 id='ch6'>Chapter 6: tracked vehicle</h2>")
    for n in fig6:
        vs = [v for cid in FIG_CLAIMS_6[n] for v in (v6 or {}).get(cid, [])]
        parts.append(section_html(n, figs.paths.get(n), vs, (extra6 or {}).get(n, ""), note6))
    parts.append(ride_html or report_ride.section_html(None, None, LINKS.doc, table_html))
    parts.append(
        "<h2 id='runtime'>Runtime</h2>"
        + table_html(
            pd.DataFrame([{"step": s, "wall seconds": t} for s, t in timer.steps]), {"wall seconds": "wall time (s)"}
        )
    )
    parts.append("</body></html>")
    path = out / "index.html"
    path.write_text("\n".join(parts), encoding="utf-8")
    return path


def build(
    out: Path,
    dist: Path | None = None,
    cache_dir: Path | None = None,
    quick: bool = False,
    vehicle_enabled: bool = True,
) -> Path:
    from . import fmu as _fmu
    from .claims6 import verdicts_chapter6
    from .parallel import Cache, shutdown
    from .plots import Figures

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    iso = str(Path(dist) / f"{isolator.IDENTIFIER}.fmu" if dist else _fmu.default_fmu(isolator.IDENTIFIER))
    veh = str(Path(dist) / f"{vehicle.IDENTIFIER}.fmu" if dist else _fmu.default_fmu(vehicle.IDENTIFIER))
    cache = Cache(cache_dir or out / "cache")
    timer = Timer()
    grid = X.FULL_GRID if not quick else np.array([0.2, 0.5, 0.8, 0.9, 1.0, 1.1, 1.3, 2.0, 4.0, 10.0])
    figs = Figures(out)
    d5 = run_chapter5(iso, cache, grid, timer)
    v5 = verdicts_chapter5(d5)
    extra5 = figures_chapter5(d5, figs)
    timer.mark("Chapter 5 figures")
    d6 = v6 = extra6 = None
    note6 = ""
    if vehicle_enabled and Path(veh).is_file():
        vgrid = X.VEHICLE_GRID if not quick else np.array([0.8, 1.2, 1.8, 5.0, 10.0, 12.0])
        d6 = run_chapter6(veh, cache, vgrid, timer)
        v6 = verdicts_chapter6(d6)
        extra6 = figures_chapter6(d6, figs)
        timer.mark("Chapter 6 figures")
        ride = report_ride.run_ride_map(veh, cache, quick)
        ride_fig = report_ride.figure(ride["summary"], figs)
        timer.mark("ride on random terrain")
    else:
        note6 = (
            f"{veh} is missing (the vehicle FMU has not been built), so the Chapter 6 experiments did not run"
            if vehicle_enabled
            else "vehicle experiments disabled (--no-vehicle)"
        )
    meta = {
        "date": _dt.datetime.now().strftime("%Y-%m-%d %H:%M"),
        "guid5": _fmu.load(iso).guid,
        "guid6": _fmu.load(veh).guid if d6 else None,
        "cache": f"cache: {cache.hits} hits, {cache.misses} misses",
    }
    ride_html = ""
    if d6 is not None:
        ride_html = report_ride.section_html(ride, ride_fig, Links(out).doc, table_html)
    path = write_html(out, d5, v5, extra5, figs, d6, v6, extra6, note6, timer, meta, ride_html)
    allv = dict(v5) | dict(v6 or {})
    summary = {
        cid: [dict(reading=v.reading, status=v.status, detail=v.detail, parts=v.parts, numbers=v.numbers) for v in vs]
        for cid, vs in allv.items()
    }
    (out / "verdicts.json").write_text(json.dumps(summary, indent=1))
    (out / "verdicts.md").write_text(verdicts_markdown(allv), encoding="utf-8")
    (out / "numbers.md").write_text(numbers_markdown(d5, d6), encoding="utf-8")
    shutdown()
    print(f"[reproduce] wrote {path} in {timer.total:.1f} s ({meta['cache']})", file=sys.stderr)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m hydropneumatic_repro.report", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default="target/reproduction", help="output directory (index.html, img/, cache/)")
    ap.add_argument("--dist", default=None, help="directory holding the .fmu files (default: the repository's dist/)")
    ap.add_argument("--cache", default=None, help="cache directory (default: <out>/cache)")
    ap.add_argument("--jobs", type=int, default=None, help="local worker processes (default: all cores)")
    ap.add_argument(
        "--scheduler", default=None, help="address of a Dask scheduler to run on (default: $HYDROPNEUMATIC_SCHEDULER)"
    )
    ap.add_argument("--quick", action="store_true", help="small frequency grids (a smoke run, not the reproduction)")
    ap.add_argument("--no-vehicle", action="store_true", help="skip Chapter 6")
    a = ap.parse_args(argv)
    if a.jobs:
        import os

        os.environ["HYDROPNEUMATIC_JOBS"] = str(a.jobs)
    if a.scheduler:
        import os

        from .parallel import SCHEDULER_ENV

        os.environ[SCHEDULER_ENV] = a.scheduler
    build(Path(a.out), Path(a.dist) if a.dist else None, Path(a.cache) if a.cache else None, a.quick, not a.no_vehicle)
    return 0


if __name__ == "__main__":
    sys.exit(main())
