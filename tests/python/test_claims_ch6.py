"""The thesis's Chapter 6 claims (C6.1-C6.18, listed in docs/reproduction.md) asserted on the packaged vehicle FMU.

Scenarios of N17-N19 (docs/thesis-misprints.md): the conventional vehicle (2, 1, 1, 1, 2) against the
hydropneumatic one (3, 1, 1, 1, 3) with both strut sizings (``equilibrium``, the consistent static
force; ``thesis_A5``, the thesis's printed A.5); harmonic terrain in phase under all wheels with
Y = 0.025 m and 0.05 m (transmissibility = half peak-to-peak / Y after an amplitude ramp, runs up
to 200 s; where the response never becomes periodic, because the arms of the undamped stations
ride on their stops near the wheel resonances, the envelope of the last 50 s); semicircular bumps
r_B = 0.2032 / 0.3048 m at 4.17 / 6.94 m/s, x_o = 2.5 m, 6 s records. Qualifiers: the fixed table
of hydropneumatic_repro.qualifiers, the same as Chapter 5.

Each test asserts every statement of its claim for every reading (``expect``: Y = reproduced,
N = our model departs) and the measured numbers (1 % unless stated; values from aperiodic runs
to 15 %, since they are the envelope of a response on its stops; settling times to SETTLING,
since the last crossing of a slowly decaying ringing is ill-conditioned). Most of Chapter 6 is not
reproduced by the physically consistent model (N13: the printed equations of motion
have misprints the thesis's own simulation may have carried; N17: neither sizing gives the
thesis's strut; N19: the thesis gives no harmonic amplitude). Every test with an N names the claim
it departs from; docs/reproduction.md gives the numbers and the most likely reason.

Readings, in order: frequency claims (sizing equilibrium, Y = 0.025), (equilibrium, 0.05),
(thesis_A5, 0.025), (thesis_A5, 0.05); bump claims (equilibrium), (thesis_A5).
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))

import pytest

from hydropneumatic_repro import claims6 as C6
from hydropneumatic_repro import testing as T
from hydropneumatic_repro.testing import expect

APERIODIC = 0.15
"""Relative tolerance of values taken from runs without a periodic steady state: their envelope
moves by up to 11 % with the position of its 50 s window (runs ending at 150, 200, 250 s)."""
HZ = 1e-6  # grid frequencies are exact
S = 0.02  # s: peak times (the time of a maximum is well conditioned)
SETTLING = 0.5
"""Absolute tolerance (s) of settling times (the last time a response exceeds 5 % of r_B). They are
ill-conditioned: the almost undamped middle stations ring with a slowly decaying envelope, so the
last threshold crossing moves by whole ringing periods, up to about a second, when the amplitude
changes by a few per cent. Making the vehicle integrator 3-10 times more accurate moved them by
0.04-1.3 s; 0.5 s bounds what remains of that integrator contribution. A settling time is asserted
to tell a response that settles early from one that rings through the 6 s record, not to 0.02 s."""


@pytest.fixture(scope="module", autouse=True)
def _fmu_present():
    if not pathlib.Path(T.vehicle_path()).is_file():
        pytest.fail(f"{T.vehicle_path()} is missing: run `cargo xtask dist` first")


def freq(fn):
    return C6._freq_readings(T.vehicle_sweeps(), fn)


def bump(fn):
    return C6._bump_readings(T.bumps(), fn)


# ---- frequency response (Ch. 6.3) ---------------------------------------------------------------
def test_C6_1_hull_bounce_transmissibility_lower_in_1_2_Hz_except_small_amplitude_equilibrium_not_lower_above_7_5_Hz():
    """C6.1 "considerably lower in 1-2 Hz" reproduced in three readings (-29 %, -23 %, -48 %);
    departs from C6.1 with the equilibrium sizing at Y = 0.025 m (4.75 vs 4.84 at 1.8 Hz, -2 %: the
    exactly sized strut is stiffer than the bar it replaces). With the equilibrium sizing at
    0.05 m the HP resonance moves out of the band, to 2.4 Hz (5.79 vs 6.32 at 2.1 Hz, both on the
    stops). "Lower above 7.5 Hz" departs from C6.1 in every reading: near the road-wheel resonances
    the HP vehicle is lower at only 13-52 % of the grid points (0-64 % of the periodic ones)."""
    v = freq(C6.C6_1)
    expect(v[0], "NN", {"peak_1_2Hz_HP": 4.7451, "peak_1_2Hz_conv": 4.8426, "f_1_2Hz_HP": (1.8, HZ)})
    expect(v[1], "YN", {"peak_1_2Hz_HP": 4.058, "peak_1_2Hz_conv": 5.737, "peak_hull_HP": 5.785, "peak_hull_conv": 6.086}, rel=APERIODIC)
    expect(v[2], "YN", {"peak_1_2Hz_HP": 3.7453, "f_1_2Hz_HP": (1.6, HZ), "peak_1_2Hz_conv": 4.8426, "frac_lower_above_7p5_periodic": (0.643, 0.01)})
    expect(v[3], "YN", {"peak_1_2Hz_HP": 3.0056, "f_1_2Hz_HP": (1.7, HZ), "frac_lower_above_7p5_periodic": (0.0, 1e-9)})


def test_C6_2_bounce_acceleration_resonant_peak_lower_except_small_amplitude_equilibrium_response_above_not_slightly_larger():
    """C6.2 "considerably lower resonant peak" reproduced with the thesis_A5 sizing (-27 %, -73 %)
    and with the equilibrium sizing at 0.05 m (8.70 at 2.3 Hz vs 11.03 at 2.1 Hz, -21 %, aperiodic
    envelopes on the stops); departs from C6.2 with the equilibrium sizing at 0.025 m (-3 %). "Slightly larger in 2.5-10 Hz" departs from C6.2 in every reading,
    at the periodic points alone too: at 0.025 m the HP vehicle is lower at half the points (down
    to -20 % / -31 %), at 0.05 m up to +44 % / +39 % larger."""
    v = freq(C6.C6_2)
    expect(v[0], "NN", {"peak_HP": 4.7947, "peak_conv": 4.9570, "min_d_2p5_10_periodic": (-0.2025, 0.01)})
    expect(v[1], "YN", {"peak_HP": 8.704, "peak_conv": 11.031, "max_d_2p5_10_periodic": (0.443, 0.05)}, rel=APERIODIC)
    expect(v[2], "YN", {"peak_HP": 3.6402, "peak_conv": 4.9570, "min_d_2p5_10_periodic": (-0.3055, 0.01)})
    expect(v[3], "YN", {"peak_HP": 2.9885, "max_d_2p5_10_periodic": (0.387, 0.05)})
    expect(v[3], "YN", {"peak_conv": 11.031}, rel=APERIODIC)


def test_C6_3_peak_pitch_transmissibility_0_3_to_1_4_rad_per_m_not_0_2_and_1_9():
    """Departs from C6.3: the in-phase excitation of N19 excites pitch only through the vehicle's
    fore-aft asymmetry. Conventional peaks 0.337 rad/m (Y = 0.025 m) and 1.45 rad/m (0.05 m: an
    aperiodic envelope on the stops, within 25 % of the thesis's 1.9, so "reproduced" there,
    marginally); HP 0.293 / 1.40 (equilibrium) and 0.589 / 0.346 (thesis_A5), never near 0.2.
    The HP peak is lower than the conventional one in two readings (reproduced there, -13 % and
    -76 %); HP is lower at higher frequency at only 35-58 % of the periodic points from 2.5 Hz."""
    v = freq(C6.C6_3)
    expect(v[0], "NNYN", {"peak_HP": 0.29332, "f_HP": (1.9, HZ), "peak_conv": 0.33672, "f_conv": (1.7, HZ)})
    expect(v[1], "NYNN", {"peak_HP": 1.398, "peak_conv": 1.448}, rel=APERIODIC)
    expect(v[2], "NNNN", {"peak_HP": 0.58941, "f_HP": (1.4, HZ), "peak_conv": 0.33672})
    expect(v[3], "NYYN", {"peak_HP": 0.34558, "f_HP": (1.4, HZ)})
    expect(v[3], "NYYN", {"peak_conv": 1.448}, rel=APERIODIC)


def test_C6_4_pitch_acceleration_near_wheel_resonance_HP_equal_to_conventional_within_the_aperiodic_margin():
    """Departs from C6.4 in all four readings: the HP peak in 9-14 Hz is 948 / 655 (equilibrium) and
    941 / 598 (thesis_A5) rad/s^2/m against the conventional's 937 / 602 (Y = 0.025 / 0.05 m),
    -1 % to +9 %: the peaks are envelopes of aperiodic responses with the middle stations' arms on
    their stops (N20), equal within their 10 % uncertainty, not larger."""
    v = freq(C6.C6_4)
    expect(v[0], "N", {"peak_HP": 947.8, "peak_conv": 936.9}, rel=APERIODIC)
    expect(v[1], "N", {"peak_HP": 654.7, "peak_conv": 601.7}, rel=APERIODIC)
    expect(v[2], "N", {"peak_HP": 940.5}, rel=APERIODIC)
    expect(v[3], "N", {"peak_HP": 598.4, "peak_conv": 601.7}, rel=APERIODIC)


def test_C6_5_wheel_resonances_in_9_14_Hz_eliminated_at_wheels_1_and_5_wheel_3_hull_peak_stays():
    """C6.5 reproduced for the wheel resonances in 9-14 Hz (conventional wheels 1 / 3 / 5 peak at
    11.25 / 12.25 / 11.25 Hz), for HP removing the wheel 1 and 5 peaks (0.51-0.78 against
    1.73-1.82) and for wheel 3 keeping its wheel-resonance peak (4.9-8.1 against 4.7-9.1).
    "HP nearly removes the wheel 3 hull-resonance peak" is reproduced only with the thesis_A5
    sizing at 0.05 m (1.36 vs 5.41); departs from C6.5 in the other readings (1.68 vs 1.44,
    4.57 vs 5.41, 1.48 vs 1.44)."""
    v = freq(C6.C6_5)
    expect(v[0], "YYYN", {"wheel3_hull_HP": 1.6790, "wheel3_hull_conv": 1.4355})
    expect(v[0], "YYYN", {"HP_wheel1_peak": 0.691, "conv_wheel1_peak": 1.819, "HP_wheel5_peak": 0.779, "HP_wheel3_peak": 8.10, "conv_wheel3_peak": 9.07}, rel=APERIODIC)
    expect(v[1], "YYYN", {"wheel3_hull_HP": 4.566, "wheel3_hull_conv": 5.412, "HP_wheel1_peak": 0.529, "conv_wheel1_peak": 1.783}, rel=APERIODIC)
    expect(v[2], "YYYN", {"wheel3_hull_HP": 1.4844, "wheel3_hull_conv": 1.4355})
    expect(v[3], "YYYY", {"wheel3_hull_HP": 1.3562})
    expect(v[3], "YYYY", {"wheel3_hull_conv": 5.412, "HP_wheel3_peak": 4.90}, rel=APERIODIC)


# ---- bumps at 4.17 m/s (Ch. 6.4) -----------------------------------------------------------------
def test_C6_6_bump_4_17_HP_bounce_peaks_higher_not_identical_at_first_departs():
    """Departs from C6.6 in both sizings. 0.2032 m: the HP peak bounce is 52 % (equilibrium) /
    39 % (thesis_A5) above the conventional 0.0517 m, not slightly lower; 0.3048 m: the first peaks
    differ by +33 % / +13 %, and the HP bounce does not decay much faster (3.29 / 3.04 s vs 3.13 s).
    The thesis contradicts itself here: C6.6 (its text on Fig. 6.8) has the HP peaks slightly
    lower for 0.2032 m, C6.7 (on Fig. 6.10) slightly higher; our model has them considerably
    higher."""
    v = bump(C6.C6_6)
    expect(v[0], "NNN", {"peak_HP_0p2032": 0.07844, "peak_conv_0p2032": 0.05168, "first_peak_HP_0p3048": 0.14221, "first_peak_conv_0p3048": 0.10727, "settling_HP_0p3048": (3.288, SETTLING), "settling_conv_0p3048": (3.132, SETTLING)})
    expect(v[1], "NNN", {"peak_HP_0p2032": 0.07184, "first_peak_HP_0p3048": 0.12116, "settling_HP_0p3048": (3.040, SETTLING)})


def test_C6_7_bump_4_17_HP_peak_bounce_considerably_higher_for_both_bumps_departs():
    """Departs from C6.7 in both sizings: HP +52 % / +32 % (equilibrium), +39 % / +12 % (thesis_A5)
    for 0.2032 / 0.3048 m, neither slightly higher nor considerably smaller. C6.7 contradicts C6.6
    for the 0.2032 m bump (see test_C6_6); our model is on C6.7's side of the sign, not its size."""
    v = bump(C6.C6_7)
    expect(v[0], "NN", {"dpeak_0p2032": (0.5177, 0.01), "dpeak_0p3048": (0.3202, 0.01), "conv_0.3048": 0.10772})
    expect(v[1], "NN", {"dpeak_0p2032": (0.3899, 0.01), "dpeak_0p3048": (0.1247, 0.01)})


def test_C6_8_bump_4_17_HP_peak_bounce_acceleration_higher_departs():
    """Departs from C6.8 in both sizings: the HP peak hull acceleration is +2.0 % / +39 %
    (equilibrium) and +0.7 % / +16 % (thesis_A5) against the conventional 23.1 / 40.8 m/s^2."""
    v = bump(C6.C6_8)
    expect(v[0], "NN", {"HP_0.2032": 23.533, "HP_0.3048": 56.703, "conv_0.2032": 23.072, "conv_0.3048": 40.828})
    expect(v[1], "NN", {"HP_0.2032": 23.239, "HP_0.3048": 47.465})


def test_C6_9_bump_4_17_pitch_conventional_settles_faster_HP_pitch_not_lower():
    """C6.9 reproduced for "the conventional settles faster" on the 0.2032 m bump (3.31 s vs 5.91 /
    4.60 s). Departs from C6.9 in the rest: 0.2032 m HP pitch +11 % / +24 % (not similar);
    0.3048 m HP +14 % / -3 % (not considerably lower), HP settling 3.70 / 3.33 s (not about 2.5 s),
    conventional 3.53 s (not beyond 4 s)."""
    v = bump(C6.C6_9)
    expect(v[0], "NYNNN", {"HP_0.2032": 0.04764, "conv_0.2032": 0.04275, "HP_0.3048": 0.10771, "conv_0.3048": 0.09455, "settling_HP_0p2032": (5.909, SETTLING), "settling_conv_0p2032": (3.314, SETTLING), "settling_HP_0p3048": (3.704, SETTLING), "settling_conv_0p3048": (3.530, SETTLING)})
    expect(v[1], "NYNNN", {"HP_0.2032": 0.05321, "HP_0.3048": 0.09185, "settling_HP_0p2032": (4.598, SETTLING), "settling_HP_0p3048": (3.327, SETTLING)})


def test_C6_10_bump_4_17_pitch_acceleration_HP_higher_for_both_bumps():
    """C6.10: with the equilibrium sizing the 0.3048 m HP peak is significantly higher (+44 %,
    reproduced) but it does not settle faster (6.00 vs 5.93 s: neither settles in the 6 s record);
    with thesis_A5 it settles faster (5.58 s, reproduced) but is only +6.7 % higher. Departs from
    C6.10's "similar for 0.2032 m" in both (+15 % / +18 %)."""
    v = bump(C6.C6_10)
    expect(v[0], "NYN", {"HP_0.2032": 11.090, "conv_0.2032": 9.619, "HP_0.3048": 28.659, "conv_0.3048": 19.872, "settling_HP": (6.000, SETTLING), "settling_conv": (5.934, SETTLING)})
    expect(v[1], "NNY", {"HP_0.2032": 11.327, "HP_0.3048": 21.203, "settling_HP": (5.577, SETTLING)})


def test_C6_11_bump_4_17_wheel_peak_times_reproduced_HP_wheel_peaks_not_lower_for_the_large_bump():
    """C6.11 reproduced for the peak times: wheel 1 at 0.60-0.67 s, wheel 5 at 1.23-1.29 s. Departs
    from C6.11 in the rest: on the 0.3048 m bump the HP wheel 1 peak is higher (+11 % / +14 %),
    on the 0.2032 m bump thesis_A5 is only 6 % lower; 0.3048 m HP wheels settle at 5.39 / 3.61 s
    (not about 2 s), the conventional at 2.42 s (not beyond 4 s)."""
    v = bump(C6.C6_11)
    expect(v[0], "YYNNN", {"t1_min": (0.601, S), "t1_max": (0.673, S), "t5_min": (1.228, S), "t5_max": (1.279, S), "HP_0.3048_w1_peak": 0.24575, "conv_0.3048_w1_peak": 0.22187, "HP_0.2032_w1_peak": 0.11383, "settling_HP": (5.394, SETTLING), "settling_conv": (2.420, SETTLING)})
    expect(v[1], "YYNNN", {"HP_0.2032_w1_peak": 0.14188, "conv_0.2032_w1_peak": 0.15131, "HP_0.3048_w1_peak": 0.25354, "settling_HP": (3.609, SETTLING)})


def test_C6_12_bump_4_17_wheel_3_peaks_lower_with_HP_for_the_small_bump_and_rings_through_the_record():
    """C6.12 reproduced for "keeps oscillating" on the 0.3048 m bump. Departs from C6.12 in the
    rest: the HP wheel 3 peak is lower than the conventional on the 0.2032 m bump (0.167 / 0.175 vs
    0.187 m; on 0.3048 m higher with equilibrium 0.248 vs 0.225, lower with thesis_A5 0.207), and it
    does not settle fast on the 0.2032 m bump: the undamped station rings through the 6 s record
    with either suspension (5.99 / 5.70 s vs 5.98 s)."""
    v = bump(C6.C6_12)
    expect(v[0], "NNY", {"HP_0.2032_w3": 0.16711, "conv_0.2032_w3": 0.18728, "HP_0.3048_w3": 0.2484, "conv_0.3048_w3": 0.22502, "settling_HP_0p2032": (5.985, SETTLING), "settling_HP_0p3048": (5.989, SETTLING)})
    expect(v[1], "NNY", {"HP_0.2032_w3": 0.17477, "HP_0.3048_w3": 0.20698, "settling_HP_0p2032": (5.699, SETTLING)})


# ---- bumps at 6.94 m/s (Ch. 6.4.1) ---------------------------------------------------------------
def test_C6_13_bump_6_94_peak_bounce_similar_with_equilibrium_sizing_HP_not_faster_on_the_large_bump():
    """C6.13 "peak bounce similar" reproduced with the equilibrium sizing (-4.3 % / +0.9 %); departs
    from C6.13 with thesis_A5 (-21 % / -18 %). "HP decays faster" departs in both: on the 0.3048 m
    bump HP settles at 3.71 / 3.43 s against the conventional 3.03 s (on 0.2032 m it is not faster
    either, 4.91 / 5.33 vs 4.62 s; with the equilibrium sizing the two are within SETTLING)."""
    v = bump(C6.C6_13)
    expect(v[0], "YN", {"HP_0.2032": 0.05118, "conv_0.2032": 0.05349, "HP_0.3048": 0.11707, "conv_0.3048": 0.11607, "settling_0.3048_HP": (3.706, SETTLING), "settling_0.3048_conv": (3.026, SETTLING), "settling_0.2032_HP": (4.911, SETTLING), "settling_0.2032_conv": (4.618, SETTLING)})
    expect(v[1], "NN", {"HP_0.2032": 0.04216, "HP_0.3048": 0.09463, "settling_0.3048_HP": (3.429, SETTLING)})


def test_C6_14_bump_6_94_bounce_acceleration_HP_higher_for_both_bumps():
    """C6.14 reproduced for the 0.2032 m bump (HP higher, +14 % / +0.9 %). Departs from C6.14 for the
    0.3048 m bump: HP +12 % / +10 % above the conventional 35.9 m/s^2, not significantly lower, and
    settling at 3.67 / 3.97 s, not about 2 s (conventional 3.18 s)."""
    v = bump(C6.C6_14)
    expect(v[0], "YNN", {"HP_0.2032": 58.058, "conv_0.2032": 51.080, "HP_0.3048": 40.307, "conv_0.3048": 35.948, "settling_HP_0p3048": (3.668, SETTLING), "settling_conv_0p3048": (3.182, SETTLING)})
    expect(v[1], "YNN", {"HP_0.2032": 51.540, "HP_0.3048": 39.683, "settling_HP_0p3048": (3.967, SETTLING)})


def test_C6_15_bump_6_94_pitch_first_half_cycle_close_HP_peak_lower_only_with_thesis_sizing():
    """C6.15 "HP peak pitch considerably lower" reproduced with thesis_A5 (-10.2 % / -11.8 %),
    departs from C6.15 with the equilibrium sizing (-1.6 % / -3.8 %). The first half cycle differs
    by 2.1 % / 3.3 % (equilibrium; just outside "nearly identical") and 19 % / 15 % (thesis_A5);
    HP settles at 4.37 / 5.34 s and 3.07 / 3.33 s, not in 1.5-2 s: departs from C6.15."""
    v = bump(C6.C6_15)
    expect(v[0], "NNN", {"HP_0.2032": 0.0637, "conv_0.2032": 0.06471, "HP_0.3048": 0.13205, "conv_0.3048": 0.13726, "first_diff_0p2032": (0.0207, 1e-3), "first_diff_0p3048": (0.0334, 1e-3), "settling_0p2032": (4.370, SETTLING), "settling_0p3048": (5.340, SETTLING)})
    expect(v[1], "NNY", {"HP_0.2032": 0.0581, "HP_0.3048": 0.12102, "first_diff_0p2032": (0.1878, 2e-3), "settling_0p2032": (3.070, SETTLING), "settling_0p3048": (3.331, SETTLING)})


def test_C6_16_bump_6_94_pitch_acceleration_conventional_lower_for_both_bumps():
    """C6.16 reproduced for the 0.2032 m bump (the conventional is lower: HP +2.1 % / +0.9 %).
    Departs from C6.16 for the 0.3048 m bump: HP +11 % in both sizings, not significantly lower."""
    v = bump(C6.C6_16)
    expect(v[0], "YN", {"HP_0.2032": 32.991, "conv_0.2032": 32.315, "HP_0.3048": 28.899, "conv_0.3048": 25.967})
    expect(v[1], "YN", {"HP_0.2032": 32.592, "HP_0.3048": 28.842})


def test_C6_17_bump_6_94_HP_wheel_peaks_lower_but_settling_not_faster():
    """C6.17 reproduced for "HP lower peaks" (wheels 1 and 5, both bumps, both sizings). Departs from
    C6.17's settling times: wheels 1 and 5 of the HP vehicle ring with the almost undamped middle
    stations through the track (up to 6 s on the 0.2032 m bump), the conventional ones settle at
    2.5-5.3 s, not 3.5 s; only thesis_A5's wheel 5 on the 0.3048 m bump settles early (1.88 s)."""
    v = bump(C6.C6_17)
    expect(v[0], "YNNN", {"HP_0.2032_w1_peak": 0.08271, "conv_0.2032_w1_peak": 0.15573, "HP_0.3048_w5_peak": 0.25005, "conv_0.3048_w5_peak": 0.28883,
                          "settling_HP_w1_0.3048": (5.576, SETTLING), "settling_HP_w5_0.3048": (3.724, SETTLING), "settling_conv_w1_0.3048": (2.806, SETTLING), "settling_conv_w5_0.2032": (4.286, SETTLING)})
    expect(v[1], "YNNN", {"HP_0.2032_w1_peak": 0.10193, "HP_0.3048_w1_peak": 0.18762, "settling_HP_w5_0.3048": (1.878, SETTLING), "settling_HP_w1_0.3048": (2.808, SETTLING)})


def test_C6_18_bump_6_94_wheel_3_peak_within_2_to_8_percent_not_virtually_identical():
    """Departs from C6.18: the wheel 3 peaks differ by 3.4 % / 1.6 % (equilibrium) and 5.7 % /
    7.8 % (thesis_A5) for 0.2032 / 0.3048 m: similar, not virtually identical."""
    v = bump(C6.C6_18)
    expect(v[0], "N", {"HP_0.2032_w3": 0.24702, "conv_0.2032_w3": 0.25573, "HP_0.3048_w3": 0.32131, "conv_0.3048_w3": 0.32648})
    expect(v[1], "N", {"HP_0.2032_w3": 0.24116, "HP_0.3048_w3": 0.30096})
