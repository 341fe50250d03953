"""The thesis's Chapter 5 claims (C5.1-C5.26, listed in docs/reproduction.md) asserted on the packaged isolator FMU.

Scenarios of N9/N10 (docs/thesis-misprints.md): shocks |Z| = 0.10 m, nu = 15, omega_o = 7.9159 rad/s, with the
base moving down (the thesis's convention) and up; harmonic Z = 0.05 m from rest to the N10 steady
state on the report's frequency grid. The prose's qualifiers have the fixed meanings of
hydropneumatic_repro.qualifiers (docs/reproduction.md), the same for every claim.

Each test asserts every statement of its claim (``expect``: Y = reproduced, N = our model departs)
and the measured numbers (1 % unless stated), so a test fails both when a reproduced statement
breaks and when a departure changes. A test that contains an N names the claim it departs from in
its docstring; docs/reproduction.md gives the numbers and the most likely reason.
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))

import pytest

from hydropneumatic_repro import claims as C
from hydropneumatic_repro import testing as T
from hydropneumatic_repro.linearization import Linearization
from hydropneumatic_repro.testing import expect


@pytest.fixture(scope="module", autouse=True)
def _fmu_present():
    if not pathlib.Path(T.isolator_path()).is_file():
        pytest.fail(f"{T.isolator_path()} is missing: run `cargo xtask dist` first")


def sw():
    return T.all_sweeps()


HZ = 0.01  # Hz: resonance frequencies (parabola through the grid's peak)
S = 0.01  # s: settling times


# ---- shock (Ch. 5.2) ---------------------------------------------------------------------------
def test_C5_1_step_peak_SDR_hydropneumatic_below_comparator_base_down_departs_base_up():
    """C5.1 reproduced with the base moving down (the thesis's convention): HP 1.608 < 1.654.
    Departs from C5.1 with the base up (N9): the gas spring is then first stretched, where it is
    softer than the comparator, and the HP peak SDR is 2.8 % higher."""
    expect(C.C5_1(T.shocks(), "down"), "Y", {"peak_SDR_HP": 1.6082, "peak_SDR_linear": 1.6543})
    expect(C.C5_1(T.shocks(), "up"), "N", {"peak_SDR_HP": 1.7007, "peak_SDR_linear": 1.6543})


def test_C5_2_step_hydropneumatic_settles_first_base_down_departs_base_up():
    """C5.2 reproduced with the base down (1.542 s vs 1.575 s); departs from C5.2 with the base up
    (1.615 s vs 1.575 s)."""
    expect(C.C5_2(T.shocks(), "down"), "Y", {"settling_HP": (1.5423, S), "settling_linear": (1.5751, S)})
    expect(C.C5_2(T.shocks(), "up"), "N", {"settling_HP": (1.6151, S), "settling_linear": (1.5751, S)})


def test_C5_3_step_peak_SAR_of_hydropneumatic_and_comparator_quite_similar():
    """C5.3 reproduced both ways: the peak SARs differ by 0.16 % (down) and 0.10 % (up)."""
    expect(C.C5_3(T.shocks(), "down"), "Y", {"peak_SAR_HP": 31.892, "peak_SAR_linear": 31.943})
    expect(C.C5_3(T.shocks(), "up"), "Y", {"peak_SAR_HP": 31.910, "peak_SAR_linear": 31.943})


def test_C5_4_pulse_SDR_and_SAR_of_hydropneumatic_and_comparator_virtually_identical():
    """C5.4 reproduced both ways on the peaks (< 0.2 %); the rebound after the peak differs by up
    to 10 % of the peak SDR (reported, not part of the peak comparison)."""
    expect(C.C5_4(T.shocks(), "down"), "YY", {"peak_SDR_HP": 0.87122, "peak_SDR_linear": 0.87211, "peak_SAR_HP": 152.73, "peak_SAR_linear": 152.93, "SDR_history_max_diff": 0.1062})
    expect(C.C5_4(T.shocks(), "up"), "YY", {"peak_SDR_HP": 0.87266, "peak_SAR_HP": 152.76, "SDR_history_max_diff": 0.1004})


def test_C5_5_step_compressible_almost_identical_base_down_SAR_departs_base_up():
    """C5.5 reproduced with the base down (SDR +0.50 %, SAR +0.64 %, settling unchanged).
    With the base up it departs from C5.5's "almost identical" SAR: +3.1 % (still "slightly
    higher")."""
    expect(C.C5_5(T.shocks(), "down"), "YYYYY", {"dSDR": (0.00502, 5e-4), "dSAR": (0.00642, 5e-4), "settling_comp": (1.5428, S)})
    expect(C.C5_5(T.shocks(), "up"), "YNYYY", {"dSDR": (0.00309, 5e-4), "dSAR": (0.0310, 1e-3), "peak_SAR_comp": 32.898})


def test_C5_6_pulse_compressible_raises_displacement_and_lowers_peak_SAR():
    """C5.6 reproduced both ways: SDR +1.35 % / +0.88 %, SAR -14.3 % / -5.4 % (down / up). With the
    base down the SAR drop is considerable, more than the thesis's "slightly better SAR"."""
    expect(C.C5_6(T.shocks(), "down"), "YY", {"dSDR": (0.0135, 1e-3), "dSAR": (-0.1427, 3e-3)})
    expect(C.C5_6(T.shocks(), "up"), "YY", {"dSDR": (0.0088, 1e-3), "dSAR": (-0.0539, 3e-3)})


# ---- frequency response (Ch. 5.3) --------------------------------------------------------------
def test_C5_7_compression_below_expansion_from_resonance_up_departs_below_resonance():
    """C5.7 reproduced at and above the resonance (at 1 Hz 1.697 vs 1.868). Departs from C5.7
    below resonance: between 0.24 and 0.75 Hz the compression DTR exceeds the expansion DTR by up
    to 0.031 (friction and the rising-rate spring near lock-up)."""
    expect(C.C5_7(sw()["HP"]), "YN", {"DTR_c_1Hz": 1.6969, "DTR_e_1Hz": 1.8679, "fraction_all": (0.80, 0.01), "max_excess_below": (0.0306, 2e-3)})


def test_C5_8_DTR_resonance_near_0_9_Hz_in_compression_and_1_0_Hz_in_expansion():
    """C5.8 reproduced: compression 0.939 Hz, expansion 1.007 Hz."""
    expect(C.C5_8(sw()["HP"]), "YYY", {"f_res_compression": (0.9387, HZ), "f_res_expansion": (1.0068, HZ)})


def test_C5_9_peak_DTR_higher_in_expansion_than_in_compression():
    """C5.9 reproduced: 1.868 vs 1.724."""
    expect(C.C5_9(sw()["HP"]), "Y", {"peak_DTR_expansion": 1.8682, "peak_DTR_compression": 1.7236})


def test_C5_10_comparator_DTR_between_the_modes_but_not_approaching_them_at_high_frequency():
    """C5.10 reproduced for "between over a wide range" (82 % of the grid). Departs from C5.10's
    "approaches the HP response at higher frequencies": the comparator stays at the mean of the
    two HP curves, which separate; its distance to them grows from 4.7 % at resonance to 17.7 %
    at 10 Hz."""
    expect(C.C5_10(sw()["HP"], sw()["linear"]), "YN", {"fraction_between": (0.822, 0.01), "gap_resonance": (0.0466, 2e-3), "gap_10Hz": (0.1766, 2e-3)})


def test_C5_11_compression_ACTR_peak_higher_the_modes_converge_only_from_2_4_Hz():
    """C5.11 reproduced for the peaks (compression 2.041, expansion 1.534). Departs from C5.11's
    "converge just above the resonance": the curves cross at about 1.4 Hz but separate again by
    up to 5.2 % (at 2 Hz), within 5 % for good only from 2.37 Hz, 2.5 times the resonance
    frequency."""
    expect(C.C5_11(sw()["HP"]), "YN", {"peak_ACTR_compression": 2.0409, "peak_ACTR_expansion": 1.5339, "f_converge": (2.3714, 1e-3)})


def test_C5_12_comparator_ACTR_below_compression_above_expansion_around_resonance():
    """C5.12: the comparator's ACTR lies below the HP compression ACTR around resonance
    (reproduced) but above the HP expansion ACTR at every point of 0.8-1.2 Hz (departs from
    C5.12: its peak 1.747 against 1.534), and it is not identical to the HP curves over the whole
    isolation range: 3.9 % apart at 2 Hz, within 2 % only from about 3.6 Hz (departs)."""
    expect(C.C5_12(sw()["HP"], sw()["linear"]), "YNN", {"peak_ACTR_linear": 1.7470, "peak_ACTR_e": 1.5339, "isolation_max_diff": (0.0391, 2e-3), "isolation_from": (2.0535, 1e-3)})


def test_C5_13_compressible_DTR_unaffected_at_resonance_diverging_at_high_frequency():
    """C5.13 reproduced: at most 0.09 % apart at 0.8-1.2 Hz; at 10 Hz compression +0.054,
    expansion -0.026."""
    expect(C.C5_13(sw()["compressible"], sw()["HP"]), "YYY", {"max_rel_diff_resonance": (0.0009, 5e-4), "dDTR_c_10Hz": (0.0542, 2e-3), "dDTR_e_10Hz": (-0.0259, 2e-3)})


def test_C5_14_compressible_ACTR_diverges_at_high_frequency_and_by_2_0_percent_at_lock_up():
    """C5.14: the divergence at the top of the band is reproduced (4.2 % at 10 Hz). Below 5 Hz the
    two are within 1.1 % except at 0.56 Hz, where friction lock-up ends and they differ by 2.01 %:
    departs from C5.14's "almost identical" (< 2 %) by 0.01 percentage point."""
    expect(C.C5_14(sw()["compressible"], sw()["HP"]), "NY", {"max_rel_diff_below_5Hz": (0.0201, 5e-4), "f_max_diff_below_5Hz": (0.5623, 1e-3), "rel_diff_10Hz": (0.0424, 1e-3)})


# ---- equivalent linearization (Ch. 5.3.1) ------------------------------------------------------
def test_C5_15_linearized_spring_force_error_grows_to_9_percent_on_compression_31_percent_on_expansion():
    """C5.15 reproduced at small amplitude (0.8 %), growing with amplitude, about 10 % at the
    operating amplitude on the compression side (9.4 %). Departs from C5.15 over the whole stroke:
    on the soft expansion side the error reaches 31 %."""
    expect(C.C5_15(Linearization(), T.linearized()), "YYYN", {"f_operating": (1.10, 1e-9), "K_eq": 37712, "err_small": (0.0085, 5e-4), "err_compression": (0.0935, 1e-3), "err_full_stroke": (0.3059, 2e-3)})


def test_C5_16_linearized_damping_force_peak_error_exceeds_10_percent():
    """C5.16 reproduced at low velocity (3.6 % of the peak force, the friction step). Departs from
    C5.16's "peak error under 10 %": the energy-balance coefficient 8/(3 pi) C_v omega Z (N11) is
    15 % short of C_v v_max^2 at peak velocity; 13.2 % with the friction, 15.2 % over the range."""
    expect(C.C5_16(Linearization(), T.linearized()), "YN", {"C_eq": 2707.8, "err_low_velocity": (0.0365, 1e-3), "err_peak_velocity": (0.1321, 1e-3), "err_peak": (0.1522, 1e-3)})


def test_C5_17_linearized_DTR_follows_expansion_near_resonance_and_the_mean_above():
    """C5.17 reproduced: at the expansion resonance 4.1 % from the expansion DTR (6.0 % from
    compression); at 10 Hz 0.2 % from the mean of the two (6.4 % at 3 Hz)."""
    expect(C.C5_17(sw()["HP"], T.linearized()), "YYY", {"lin_at_res": 1.7900, "rel_to_expansion": (0.0409, 1e-3), "rel_to_average_10Hz": (0.0024, 1e-3), "rel_to_average_3Hz": (0.0640, 2e-3)})


def test_C5_18_linearized_ACTR_differs_near_resonance_and_also_at_high_frequency():
    """C5.18 reproduced near resonance (13.4 % off). Departs from C5.18's "good correlation at
    higher frequencies": the nonlinear ACTR stays at 0.60 up to 10 Hz (velocity-squared damping),
    the linear one follows its DTR down to 0.53 (12 % off)."""
    expect(C.C5_18(sw()["HP"], T.linearized()), "YN", {"rel_diff_resonance": (0.1343, 2e-3), "rel_diff_10Hz": (0.1198, 2e-3), "lin_ACTR_10Hz": 0.5302, "ACTR_c_10Hz": 0.6024})


# ---- parametric sensitivity (Ch. 5.4) ----------------------------------------------------------
def test_C5_19_bulk_modulus_leaves_the_resonance_and_splits_the_high_frequency_DTR():
    """C5.19 reproduced: resonance within 3.9 %; at 10 Hz compression DTR 0.491 / 0.762 / 1.058,
    expansion 0.596 / 0.481 / -0.561 for beta = 100 / 10 / 1 % (at 1 % the mass rides below its
    static position: chamber I far below zero absolute pressure, N21)."""
    expect(C.C5_19(sw()), "YYY", {"f_res_compressible": (1.0064, HZ), "f_res_beta_0.01": (0.9670, HZ), "DTR_c_10Hz_beta_0.1": 0.7615, "DTR_c_10Hz_beta_0.01": 1.0578, "DTR_e_10Hz_beta_0.1": 0.4812, "DTR_e_10Hz_beta_0.01": (-0.5612, 0.01)})


def test_C5_20_ACTR_much_less_sensitive_to_bulk_modulus_than_DTR():
    """C5.20 reproduced: largest change 63 % (ACTR) against 194 % (DTR)."""
    expect(C.C5_20(sw()), "Y", {"max_rel_change_DTR": 1.942, "max_rel_change_ACTR": 0.6314})


def test_C5_21_step_peak_SDR_unchanged_to_20_percent_of_beta_falls_3_percent_at_10_percent():
    """C5.21: the SAR's sensitivity is reproduced (up to -84 %). Departs from C5.21's "SDR almost
    unchanged until beta < 10 %": it is within 2 % down to 20 % of beta_0 and already 3.1 % (down)
    / 3.3 % (up) lower at 10 %; the thesis's spectrum probably had no point between 10 % and
    100 %."""
    expect(C.C5_21(T.beta_spectra(), "down"), "NY", {"SDR_0.2": 1.6044, "SDR_0.1": 1.5657, "max_SDR_change_to_10pc": (0.0313, 1e-3), "max_SAR_change": 0.837, "unchanged_down_to": (0.2, 1e-9)})
    expect(C.C5_21(T.beta_spectra(), "up"), "NY", {"SDR_0.1": 1.6504, "max_SDR_change_to_10pc": (0.0325, 1e-3), "max_SAR_change": 0.783})


def test_C5_22_pulse_peaks_fall_with_bulk_modulus():
    """C5.22 reproduced both ways: SDR -3.0 % / -8.2 % at 50 / 20 % (down), SAR -19 % / -47 %,
    SDR -55 % at 1 %."""
    expect(C.C5_22(T.beta_spectra(), "down"), "YYY", {"SDR_1": 0.8830, "SDR_0.2": 0.8110, "SDR_0.01": 0.3950, "SAR_1": 130.94, "SAR_0.2": 70.06})
    expect(C.C5_22(T.beta_spectra(), "up"), "YYY", {"SDR_1": 0.8804, "SDR_0.2": 0.7928, "SAR_0.2": 88.50})


def test_C5_23_piston_area_ratio_slight_everywhere_ACTR_changes_2_2_percent():
    """C5.23 reproduced for the slight effect on the expansion DTR (0.58 %), the negligible effect
    on the compression DTR (0.68 %) and on the step's peaks (0.67 %). Departs from C5.23 in two
    statements: the expansion DTR above resonance is not affected more than the compression DTR
    (0.58 % vs 0.68 %), and the ACTR changes by 2.2 %, more than "negligible" (the thesis's own
    word, "insignificant", < 10 %, holds)."""
    for d in ("down", "up"):
        expect(C.C5_23(sw(), T.parameter_shocks(), d), "YNYNY", {"DTR_e_above_res": (0.0058, 3e-4), "DTR_c_above_res": (0.0068, 3e-4), "ACTR": (0.0216, 5e-4), "shock_peaks": (0.0067, 3e-4)})


def test_C5_24_polytropic_exponent_raises_resonance_not_every_peak():
    """C5.24 reproduced: the resonance rises with gamma (expansion 0.854 / 1.007 / 1.201 Hz) and
    the 10 Hz ACTR is unaffected (0.8 %). Departs from C5.24 in four statements: the peak
    compression DTR does not rise (1.720 / 1.724 / 1.717), the compression DTR decreases with
    gamma only from 4.2 Hz (the isolation range starts at 2.7 Hz), the expansion DTR rises with
    gamma only above 1.05 Hz (below, the resonance shift dominates), and the peak expansion ACTR
    falls (1.570 / 1.534 / 1.471)."""
    expect(C.C5_24(sw()), "YNNNNY", {"gamma_1.0.f_e": (0.8537, HZ), "HP.f_e": (1.0068, HZ), "gamma_2.0.f_e": (1.2011, HZ), "gamma_1.0.DTR_e": 1.8402, "gamma_2.0.DTR_e": 1.8971,
                                    "gamma_1.0.DTR_c": 1.7203, "gamma_2.0.DTR_c": 1.7168, "gamma_1.0.ACTR_e": 1.5702, "gamma_2.0.ACTR_e": 1.4709, "compression_decreasing_from": (4.217, 1e-3), "expansion_increasing_from": (1.05, 1e-3)})


def test_C5_25_gas_volume_trends_reproduced_step_peak_SDR_changes_8_percent():
    """C5.25 reproduced for every frequency-response statement: resonance 1.437 / 1.007 / 0.708 Hz
    (50 / 100 / 200 %), peak DTR_c 1.672 < 1.724, peak DTR_e 1.954 > 1.868, resonant ACTR +19 %,
    lock-up at 200 % (1.41 vs 1.16 below 0.3 Hz). Departs from C5.25's "almost no effect on the
    shock peaks": the step's peak SDR changes by 8.2 % (down) / 5.6 % (up) — the softer 200 %
    spring lets the mass overshoot further."""
    expect(C.C5_25(sw(), T.parameter_shocks(), "down"), "YYYYYN", {"V_0.5.f_e": (1.4366, HZ), "V_2.f_e": (0.7077, HZ), "V_0.5.DTR_c": 1.6717, "V_0.5.DTR_e": 1.9538, "dACTR_res_V05": (0.1884, 3e-3), "lowfreq_ACTR_V2": 1.4104, "shock_peaks": (0.0817, 1e-3)})
    expect(C.C5_25(sw(), T.parameter_shocks(), "up"), "YYYYYN", {"shock_peaks": (0.0557, 1e-3)})


def test_C5_26_precharge_lowers_the_resonance_and_the_expansion_peak():
    """C5.26 reproduced both ways: resonance 1.299 / 1.007 / 0.782 Hz (50 / 100 / 200 %), peak
    DTR_e 1.927 / 1.868 / 1.813, DTR_c +0.18 % at 200 %, lock-up at 200 %, shock peaks within
    5.8 %."""
    expect(C.C5_26(sw(), T.parameter_shocks(), "down"), "YYYYYY", {"P_0.5.f_e": (1.2991, HZ), "P_2.f_e": (0.7821, HZ), "P_2.DTR_e": 1.8129, "dDTR_c_P2": (0.0018, 5e-4), "lowfreq_ACTR_P2": 1.3130, "shock_peaks": (0.0580, 1e-3)})
    expect(C.C5_26(sw(), T.parameter_shocks(), "up"), "YYYYYY", {"shock_peaks": (0.0384, 1e-3)})
