"""The thesis's Chapter 6 claims (C6.1-C6.18, listed in docs/reproduction.md) asserted on the packaged vehicle FMU.

Scenarios of N17-N19 (docs/thesis-misprints.md): the conventional vehicle (2, 1, 1, 1, 2) against the
hydropneumatic one (3, 1, 1, 1, 3) with both strut sizings (``equilibrium``, the consistent static
force; ``thesis_A5``, the thesis's printed A.5); harmonic terrain in phase under all wheels with
Y = 0.025 m and 0.05 m (transmissibility = half peak-to-peak / Y after an amplitude ramp, runs up
to 200 s; where the response never becomes periodic, because the arms of the undamped stations
ride on their stops near the wheel resonances, the envelope of the last 50 s); semicircular bumps
r_B = 0.2032 / 0.3048 m at 4.17 / 6.94 m/s, x_o = 2.5 m, 6 s records. Qualifiers: the fixed table
of hydropneumatic_repro.qualifiers, the same as Chapter 5.

Each test asserts the thesis's statements our model reproduces, for every reading (``thesis``:
the Y letters), and the model's own physics where it departs (N): quasi-static limits of the
frequency response, the harmonic relation between displacement and acceleration
transmissibilities, the static equilibrium before a bump, the wheels meeting the bump in turn, the
larger bump giving the larger response. No test pins a number copied from a run; test_snapshots.py
keeps those, and every statement's Y/N, as a regression record. Most of Chapter 6 is not
reproduced by the physically consistent model (N13: the printed equations of motion have misprints
the thesis's own simulation may have carried; N17: neither sizing gives the thesis's strut; N19:
the thesis gives no harmonic amplitude); docs/reproduction.md gives the numbers and the most likely
reason of each departure, and the docstrings quote them.

Readings, in order: frequency claims (sizing equilibrium, Y = 0.025), (equilibrium, 0.05),
(thesis_A5, 0.025), (thesis_A5, 0.05); bump claims (equilibrium), (thesis_A5).
"""

import numpy as np
import pytest
from hydropneumatic_repro import claims6 as C6
from hydropneumatic_repro.testing import thesis

L = (0.362, 1.028, 1.695, 2.362, 3.029)
"""m: trailing-arm pivot stations 1-5 (Table 4.1)."""
QUASI_STATIC = 0.10
"""Bound on |transmissibility - 1| of the hull heave and the wheels far below the hull resonances
(0.3 Hz, a fifth of the 1.3-2.3 Hz hull resonances: an undamped 1-DOF would give 1/(1 - 0.2^2) = 1.04)."""
PITCH_QUASI_STATIC = 0.05
"""rad/m: bound on the pitch transmissibility at 0.3 Hz under in-phase terrain."""
AT_REST = 1e-6
"""m, rad: largest hull motion allowed before the first wheel meets the bump."""


def assert_quasi_static_heave(ch6: dict) -> None:
    for key, df in ch6["sweeps"].items():
        first = df.iloc[0]
        assert first["bounce"] == pytest.approx(1.0, abs=QUASI_STATIC), key
        assert first["pitch"] < PITCH_QUASI_STATIC, key


def runs(ch6: dict, v_x: float) -> dict:
    """The bump runs at ``v_x``, keyed (configuration, r_B)."""
    return {(c, r): b for (c, r, v), b in ch6["bumps"].items() if v == v_x}


def assert_at_rest_before_the_bump(ch6: dict, v_x: float) -> None:
    """Wheel 1 meets the bump's leading edge at (x_o - r_B) / v_x (N18); before that every vehicle
    sits at its static equilibrium (the sizing of the struts and bars holds the hull still)."""
    for (c, r), b in runs(ch6, v_x).items():
        before = b.t < (2.5 - r) / v_x
        for name in ("y_h", "phi_h"):
            assert np.max(np.abs(b[name][before])) < AT_REST, (c, r, name)


def assert_wheels_meet_the_bump_in_turn(ch6: dict, v_x: float) -> None:
    """Wheel 5's peak comes (L_5 - L_1) / v_x after wheel 1's, within NEAR_S."""
    for (c, r), b in runs(ch6, v_x).items():
        q = b.ratios()
        assert q["wheel5_t_peak"] - q["wheel1_t_peak"] == pytest.approx((L[4] - L[0]) / v_x, abs=0.1), (c, r)


def assert_larger_bump_larger_peak(ch6: dict, key: str, v_x: float) -> None:
    """For every vehicle, the 0.3048 m bump gives a larger peak of ``key`` than the 0.2032 m one."""
    rs = runs(ch6, v_x)
    for c in {c for c, _ in rs}:
        small, large = rs[(c, C6.R1)].ratios()[f"{key}_peak"], rs[(c, C6.R2)].ratios()[f"{key}_peak"]
        assert large > small, (c, key, small, large)


# ---- frequency response (Ch. 6.3) ---------------------------------------------------------------
def test_C6_1_hull_bounce_transmissibility_lower_in_1_2_Hz_except_small_amplitude_equilibrium_not_lower_above_7_5_Hz(
    ch6,
):
    """C6.1 "considerably lower in 1-2 Hz" reproduced in three readings (-28 %, -23 %, -48 %);
    departs from C6.1 with the equilibrium sizing at Y = 0.025 m (4.74 vs 4.84 at 1.8 Hz, -2 %: the
    exactly sized strut is stiffer than the bar it replaces). With the equilibrium sizing at
    0.05 m the HP resonance moves out of the band, to 2.4 Hz (5.99 vs 6.04 at 2.1 Hz, both on the
    stops). "Lower above 7.5 Hz" departs from C6.1 in every reading: near the road-wheel resonances
    the HP vehicle is lower at only 18-59 % of the grid points (0-67 % of the periodic ones)."""
    v = C6.freq_readings(ch6["sweeps"], C6.C6_1)
    thesis(v[0], "NN")
    thesis(v[1], "YN")
    thesis(v[2], "YN")
    thesis(v[3], "YN")
    # Physics of the departures: far below the hull resonances the hull follows the in-phase terrain
    # (quasi-static heave: bounce transmissibility -> 1, no pitch), for every vehicle and amplitude.
    assert_quasi_static_heave(ch6)


def test_C6_2_bounce_acceleration_resonant_peak_lower_except_small_amplitude_equilibrium_not_slightly_larger_above(
    ch6,
):
    """C6.2 "considerably lower resonant peak" reproduced with the thesis_A5 sizing (-26 %, -71 %);
    departs from C6.2 with the equilibrium sizing at 0.025 m (-3 %) and at 0.05 m (9.27 at 2.4 Hz
    vs 10.16 at 2.1 Hz, -9 %: aperiodic envelopes on the stops, within their 10 % uncertainty of
    the 10 % that "considerably" needs; -21 % while the sweeps fed the terrain through the inputs).
    "Slightly larger in 2.5-10 Hz" departs from C6.2 in every reading, at the periodic points alone
    too: at 0.025 m the HP vehicle is lower at half the points (down to -20 % / -31 %), at 0.05 m up
    to +44 % / +39 % larger."""
    v = C6.freq_readings(ch6["sweeps"], C6.C6_2)
    thesis(v[0], "NN")
    thesis(v[1], "NN")
    thesis(v[2], "YN")
    thesis(v[3], "YN")
    # Physics of the departures: far below the hull resonances the hull follows the in-phase terrain
    # (quasi-static heave, no pitch), whatever the stations.
    assert_quasi_static_heave(ch6)


def test_C6_3_peak_pitch_transmissibility_0_3_to_1_4_rad_per_m_not_0_2_and_1_9(ch6):
    """Departs from C6.3: the in-phase excitation of N19 excites pitch only through the vehicle's
    fore-aft asymmetry. Conventional peaks 0.336 rad/m (Y = 0.025 m) and 1.54 rad/m (0.05 m: an
    aperiodic envelope on the stops, within 25 % of the thesis's 1.9, so "reproduced" there,
    marginally); HP 0.293 / 1.33 (equilibrium) and 0.589 / 0.346 (thesis_A5), never near 0.2.
    The HP peak is lower than the conventional one in three readings (reproduced there, -13 %,
    -14 % and -78 %); HP is lower at higher frequency at only 32-67 % of the periodic points from 2.5 Hz."""
    v = C6.freq_readings(ch6["sweeps"], C6.C6_3)
    thesis(v[0], "NNYN")
    thesis(v[1], "NYYN")
    thesis(v[2], "NNNN")
    thesis(v[3], "NYYN")
    # Physics of the departures: in-phase terrain excites pitch only through the vehicle's fore-aft
    # asymmetry, so quasi-statically the hull does not pitch (the thesis's 1.9 rad/m needs another input).
    assert_quasi_static_heave(ch6)


def test_C6_4_pitch_acceleration_near_wheel_resonance_HP_equal_to_conventional_within_the_aperiodic_margin(ch6):
    """Departs from C6.4 in all four readings: the HP peak in 9-14 Hz is 791 / 606 (equilibrium) and
    926 / 610 (thesis_A5) rad/s^2/m against the conventional's 937 / 602 (Y = 0.025 / 0.05 m),
    -16 % to +1 %: the peaks are envelopes of aperiodic responses with the middle stations' arms on
    their stops (N20), equal within their 10 % uncertainty in three readings and lower with the
    equilibrium sizing at 0.025 m; larger in none."""
    v = C6.freq_readings(ch6["sweeps"], C6.C6_4)
    thesis(v[0], "N")
    thesis(v[1], "N")
    thesis(v[2], "N")
    thesis(v[3], "N")
    # Physics of the departure: in-phase terrain pitches the hull only through the vehicle's fore-aft
    # asymmetry; quasi-statically it does not pitch at all.
    assert_quasi_static_heave(ch6)


def test_C6_5_wheel_resonances_in_9_14_Hz_eliminated_at_wheels_1_and_5_wheel_3_hull_peak_stays(ch6):
    """C6.5 reproduced for the wheel resonances in 9-14 Hz (conventional wheels 1 / 3 / 5 peak at
    11.25 / 12.25 (12.00 at 0.05 m) / 11.25 Hz), for HP removing the wheel 1 and 5 peaks
    (0.52-0.79 against 1.73-1.82) and for wheel 3 keeping its wheel-resonance peak (4.9-8.1 against
    4.2-9.0). "HP nearly removes the wheel 3 hull-resonance peak" is reproduced only with the
    thesis_A5 sizing at 0.05 m (1.36 vs 5.54); departs from C6.5 in the other readings (1.68 vs
    1.43, 5.98 vs 5.54, 1.48 vs 1.43)."""
    v = C6.freq_readings(ch6["sweeps"], C6.C6_5)
    thesis(v[0], "YYYN")
    thesis(v[1], "YYYN")
    thesis(v[2], "YYYN")
    thesis(v[3], "YYYY")
    # Physics of the departure: far below their resonances the road wheels follow the terrain.
    for key, df in ch6["sweeps"].items():
        for w in ("wheel1", "wheel3", "wheel5"):
            assert df[w].iloc[0] == pytest.approx(1.0, abs=QUASI_STATIC), (key, w)


# ---- bumps at 4.17 m/s (Ch. 6.4) -----------------------------------------------------------------
def test_C6_6_bump_4_17_HP_bounce_peaks_higher_not_identical_at_first_departs(ch6):
    """Departs from C6.6 in both sizings. 0.2032 m: the HP peak bounce is 52 % (equilibrium) /
    39 % (thesis_A5) above the conventional 0.0517 m, not slightly lower; 0.3048 m: the first peaks
    differ by +33 % / +13 %, and the HP bounce does not decay much faster (3.29 / 3.04 s vs 3.13 s).
    The thesis contradicts itself here: C6.6 (its text on Fig. 6.8) has the HP peaks slightly
    lower for 0.2032 m, C6.7 (on Fig. 6.10) slightly higher; our model has them considerably
    higher."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_6)
    thesis(v[0], "NNN")
    thesis(v[1], "NNN")
    # Physics of the departures: every vehicle is at its static equilibrium until its first wheel meets
    # the bump, and the larger bump gives the larger hull bounce.
    assert_at_rest_before_the_bump(ch6, 4.17)
    assert_larger_bump_larger_peak(ch6, "bounce", 4.17)


def test_C6_7_bump_4_17_HP_peak_bounce_considerably_higher_for_both_bumps_departs(ch6):
    """Departs from C6.7 in both sizings: HP +52 % / +32 % (equilibrium), +39 % / +12 % (thesis_A5)
    for 0.2032 / 0.3048 m, neither slightly higher nor considerably smaller. C6.7 contradicts C6.6
    for the 0.2032 m bump (see test_C6_6); our model is on C6.7's side of the sign, not its size."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_7)
    thesis(v[0], "NN")
    thesis(v[1], "NN")
    assert_larger_bump_larger_peak(ch6, "bounce", 4.17)


def test_C6_8_bump_4_17_HP_peak_bounce_acceleration_higher_departs(ch6):
    """Departs from C6.8 in both sizings: the HP peak hull acceleration is +2.0 % / +39 %
    (equilibrium) and +0.7 % / +16 % (thesis_A5) against the conventional 23.1 / 40.8 m/s^2."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_8)
    thesis(v[0], "NN")
    thesis(v[1], "NN")
    assert_larger_bump_larger_peak(ch6, "bounce_acceleration", 4.17)


def test_C6_9_bump_4_17_pitch_conventional_settles_faster_HP_pitch_not_lower(ch6):
    """C6.9 reproduced for "the conventional settles faster" on the 0.2032 m bump (3.31 s vs 5.91 /
    4.60 s). Departs from C6.9 in the rest: 0.2032 m HP pitch +11 % / +24 % (not similar);
    0.3048 m HP +14 % / -3 % (not considerably lower), HP settling 3.70 / 3.33 s (not about 2.5 s),
    conventional 3.53 s (not beyond 4 s)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_9)
    thesis(v[0], "NYNNN")
    thesis(v[1], "NYNNN")
    assert_larger_bump_larger_peak(ch6, "pitch", 4.17)


def test_C6_10_bump_4_17_pitch_acceleration_HP_higher_for_both_bumps(ch6):
    """C6.10: with the equilibrium sizing the 0.3048 m HP peak is significantly higher (+44 %,
    reproduced) but it does not settle faster (6.00 vs 5.93 s: neither settles in the 6 s record);
    with thesis_A5 it settles faster (5.58 s, reproduced) but is only +6.7 % higher. Departs from
    C6.10's "similar for 0.2032 m" in both (+15 % / +18 %)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_10)
    thesis(v[0], "NYN")
    thesis(v[1], "NNY")
    assert_larger_bump_larger_peak(ch6, "pitch_acceleration", 4.17)


def test_C6_11_bump_4_17_wheel_peak_times_reproduced_HP_wheel_peaks_not_lower_for_the_large_bump(ch6):
    """C6.11 reproduced for the peak times: wheel 1 at 0.60-0.67 s, wheel 5 at 1.23-1.29 s. Departs
    from C6.11 in the rest: on the 0.3048 m bump the HP wheel 1 peak is higher (+11 % / +14 %),
    on the 0.2032 m bump thesis_A5 is only 6 % lower; 0.3048 m HP wheels settle at 5.39 / 3.61 s
    (not about 2 s), the conventional at 2.42 s (not beyond 4 s)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_11)
    thesis(v[0], "YYNNN")
    thesis(v[1], "YYNNN")
    # Physics of the departures: the wheels meet the bump in turn, wheel 5 (L_5 - L_1) / v_x after
    # wheel 1 (Table 4.1), whatever their suspension; and the larger bump lifts them further.
    assert_wheels_meet_the_bump_in_turn(ch6, 4.17)
    assert_larger_bump_larger_peak(ch6, "wheel1", 4.17)


def test_C6_12_bump_4_17_wheel_3_peaks_lower_with_HP_for_the_small_bump_and_rings_through_the_record(ch6):
    """C6.12 reproduced for "keeps oscillating" on the 0.3048 m bump. Departs from C6.12 in the
    rest: the HP wheel 3 peak is lower than the conventional on the 0.2032 m bump (0.167 / 0.175 vs
    0.187 m; on 0.3048 m higher with equilibrium 0.248 vs 0.225, lower with thesis_A5 0.207), and it
    does not settle fast on the 0.2032 m bump: the undamped station rings through the 6 s record
    with either suspension (5.99 / 5.70 s vs 5.98 s)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_12)
    thesis(v[0], "NNY")
    thesis(v[1], "NNY")
    assert_larger_bump_larger_peak(ch6, "wheel3", 4.17)


# ---- bumps at 6.94 m/s (Ch. 6.4.1) ---------------------------------------------------------------
def test_C6_13_bump_6_94_peak_bounce_similar_with_equilibrium_sizing_HP_not_faster_on_the_large_bump(ch6):
    """C6.13 "peak bounce similar" reproduced with the equilibrium sizing (-4.3 % / +0.9 %); departs
    from C6.13 with thesis_A5 (-21 % / -18 %). "HP decays faster" departs in both: on the 0.3048 m
    bump HP settles at 3.71 / 3.43 s against the conventional 3.03 s (on 0.2032 m it is not faster
    either, 4.91 / 5.33 vs 4.62 s; with the equilibrium sizing the two are within SETTLING)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_13)
    thesis(v[0], "YN")
    thesis(v[1], "NN")
    assert_at_rest_before_the_bump(ch6, 6.94)
    assert_larger_bump_larger_peak(ch6, "bounce", 6.94)


def test_C6_14_bump_6_94_bounce_acceleration_HP_higher_for_both_bumps(ch6):
    """C6.14 reproduced for the 0.2032 m bump (HP higher, +14 % / +0.9 %). Departs from C6.14 for the
    0.3048 m bump: HP +12 % / +10 % above the conventional 35.9 m/s^2, not significantly lower, and
    settling at 3.67 / 3.97 s, not about 2 s (conventional 3.18 s)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_14)
    thesis(v[0], "YNN")
    thesis(v[1], "YNN")
    # (the peak accelerations at 6.94 m/s follow the terrain's curvature v_x^2 / r_B, larger on the
    # smaller bump: no order in r_B to assert; the kinematics of the run instead)
    assert_wheels_meet_the_bump_in_turn(ch6, 6.94)


def test_C6_15_bump_6_94_pitch_first_half_cycle_close_HP_peak_lower_only_with_thesis_sizing(ch6):
    """C6.15 "HP peak pitch considerably lower" reproduced with thesis_A5 (-10.2 % / -11.8 %),
    departs from C6.15 with the equilibrium sizing (-1.6 % / -3.8 %). The first half cycle differs
    by 2.1 % / 3.3 % (equilibrium; just outside "nearly identical") and 19 % / 15 % (thesis_A5);
    HP settles at 4.37 / 5.34 s and 3.07 / 3.33 s, not in 1.5-2 s: departs from C6.15."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_15)
    thesis(v[0], "NNN")
    thesis(v[1], "NNY")
    assert_larger_bump_larger_peak(ch6, "pitch", 6.94)


def test_C6_16_bump_6_94_pitch_acceleration_conventional_lower_for_both_bumps(ch6):
    """C6.16 reproduced for the 0.2032 m bump (the conventional is lower: HP +2.1 % / +0.9 %).
    Departs from C6.16 for the 0.3048 m bump: HP +11 % in both sizings, not significantly lower."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_16)
    thesis(v[0], "YN")
    thesis(v[1], "YN")
    assert_at_rest_before_the_bump(ch6, 6.94)


def test_C6_17_bump_6_94_HP_wheel_peaks_lower_but_settling_not_faster(ch6):
    """C6.17 reproduced for "HP lower peaks" (wheels 1 and 5, both bumps, both sizings). Departs from
    C6.17's settling times: wheels 1 and 5 of the HP vehicle ring with the almost undamped middle
    stations through the track (up to 6 s on the 0.2032 m bump), the conventional ones settle at
    2.5-5.3 s, not 3.5 s; only thesis_A5's wheel 5 on the 0.3048 m bump settles early (1.88 s)."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_17)
    thesis(v[0], "YNNN")
    thesis(v[1], "YNNN")
    assert_wheels_meet_the_bump_in_turn(ch6, 6.94)
    assert_larger_bump_larger_peak(ch6, "wheel1", 6.94)


def test_C6_18_bump_6_94_wheel_3_peak_within_2_to_8_percent_not_virtually_identical(ch6):
    """Departs from C6.18: the wheel 3 peaks differ by 3.4 % / 1.6 % (equilibrium) and 5.7 % /
    7.8 % (thesis_A5) for 0.2032 / 0.3048 m: similar, not virtually identical."""
    v = C6.bump_readings(ch6["bumps"], C6.C6_18)
    thesis(v[0], "N")
    thesis(v[1], "N")
    assert_larger_bump_larger_peak(ch6, "wheel3", 6.94)
