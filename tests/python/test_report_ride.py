"""The reproduction report's section "Beyond the thesis: ride on random terrain"
(hydropneumatic_repro.report_ride), built from the report's own ride map on the vehicle FMU: the
section is there with both thesis vehicles, the criterion and the link to the terrain docs; the
ride-limited speed falls as the r.m.s. roughness rises; every seed's root is bracketed by fresh
runs at the ends of its final bracket."""

import math
import re

import numpy as np
import pytest
from hydropneumatic_repro import report, report_ride, ride_speed, vehicle
from hydropneumatic_repro.parallel import pmap
from hydropneumatic_repro.plots import Figures


@pytest.fixture(scope="module")
def ride_map():
    if not vehicle.available():
        pytest.fail(f"{vehicle.vehicle_fmu()} is missing: run `cargo xtask dist` first")
    return report_ride.run_ride_map(vehicle.vehicle_fmu(), cache=None, progress=False)


def test_the_section_shows_both_vehicles_the_criterion_and_the_plot(ride_map, tmp_path):
    figs = Figures(tmp_path)
    fig = report_ride.figure(ride_map["summary"], figs)
    page = report_ride.section_html(ride_map, fig, report.Links(tmp_path).doc, report.table_html)
    assert f"<h2 id='{report_ride.SECTION_ID}'>Beyond the thesis: ride on random terrain</h2>" in page
    assert (tmp_path / fig).is_file() and f"src='{fig}'" in page
    assert "terrain-and-ride.md" in page
    assert "a_wz = 1 m/s²" in page and "absorbed power" in page
    rows = re.findall(r"<tr>(.*?)</tr>", page, flags=re.S)
    for label in report_ride.LABELS.values():
        # one row per roughness level for each vehicle
        assert sum(label in r for r in rows) == len(report_ride.GD_N0), label
    # the contents of the report link to the section
    assert f"href='#{report_ride.SECTION_ID}'" in report.toc_html(["5.1"], ["6.1"], True)


def test_ride_limited_speed_falls_as_roughness_rises_for_both_vehicles(ride_map):
    s = ride_map["summary"]
    assert set(s["configuration"]) == set(report_ride.CONFIGURATIONS)
    for conf, g in s.groupby("configuration"):
        g = g.sort_values("rms_roughness")
        assert (g["n_bracketed"] == g["n_seeds"]).all(), g[["rms_roughness", "n_bracketed", "n_seeds"]]
        v = g["v_mean"].to_numpy()
        assert np.all(np.diff(v) < 0), (conf, v)
        # the seeds are different terrains: the speeds spread
        assert (g["v_std"] > 0).all() and (g["v_min"] < g["v_max"]).all()
    # the roughness axis is that of the ISO 8608 PSD (independent quadrature in test_ride_speed)
    gd = sorted({t["Gd_n0"] for t in s["terrain"]})
    rms = sorted(set(s["rms_roughness"]))
    assert np.allclose(np.diff(np.log(rms)), 0.5 * np.log(2.0))  # half classes: x sqrt(2) each
    assert np.allclose(np.diff(np.log(gd)), np.log(2.0))


def test_every_seed_root_is_bracketed_by_fresh_runs_either_side(ride_map):
    # Fresh runs at the ends of each seed's final bracket: below the criterion at v_lo, at or
    # above it at v_hi, and the bracket is narrower than the search's tolerance or the metric
    # within its relative tolerance of the criterion. (Not runs a fixed percentage either side:
    # the metric of one terrain is not monotone in speed — the wheel spacing filters the road
    # differently at each speed — and a fresh run 3 % past a root can be below the criterion
    # again; the map reports the first crossing the scan sees.)
    per_seed = ride_map["per_seed"]
    st = report_ride.SETTINGS
    tasks = []
    for row in per_seed.itertuples():
        assert row.status == "bracketed" and row.v_lo <= row.v <= row.v_hi
        for v in (row.v_lo, row.v_hi):
            tasks.append(
                dict(fmu_path=vehicle.vehicle_fmu(), params=vehicle.parameters(row.configuration), terrain=row.terrain,
                     v_x=float(v), seed=row.seed, t_end=st["t_end"], t_from=st["t_from"], h_out=2e-3,
                     comm_step=st["comm_step"], driver_x=None, fast=True, distance=st["distance"])
            )  # fmt: skip
    metrics = [r["metric"] for r in pmap(ride_speed.ride_task, tasks, fmu_path=vehicle.vehicle_fmu(), progress=False)]
    crit = report_ride.CRITERION
    for k, row in enumerate(per_seed.itertuples()):
        below, above = metrics[2 * k], metrics[2 * k + 1]
        assert below < crit <= above, (row.configuration, row.rms_roughness, row.seed, below, above)
        narrow = row.v_hi - row.v_lo < st["v_tol"]
        close = min(crit - below, above - crit) < st["m_rtol"] * crit
        assert narrow or close, (row.configuration, row.rms_roughness, row.seed, row.v_lo, row.v_hi, below, above)
        assert not math.isnan(row.v)
