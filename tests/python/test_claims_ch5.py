"""The thesis's Chapter 5 claims (THESIS-CLAIMS.md C5.1-C5.26) asserted on the packaged isolator FMU.

Scenarios of MODEL-NOTES N9/N10: shocks |Z| = 0.10 m, nu = 15, omega_o = 7.9159 rad/s, with the
base moving down (the thesis's convention) and up; harmonic Z = 0.05 m from rest to the N10 steady
state, on the reduced grid hydropneumatic_repro.testing.TEST_GRID. The qualifiers of the prose
have the fixed meanings of hydropneumatic_repro.claims. Where our model departs from a claim, the
test asserts what the model does show and says which claim it departs from
(docs/reproduction.md gives the numbers and the likely reason).
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "python"))

import pytest

from hydropneumatic_repro import claims as C
from hydropneumatic_repro import testing as T


@pytest.fixture(scope="module", autouse=True)
def _fmu_present():
    if not pathlib.Path(T.isolator_path()).is_file():
        pytest.fail(f"{T.isolator_path()} is missing: run `cargo xtask dist` first")


def sw():
    return T.all_sweeps()


# ---- shock (Ch. 5.2) ---------------------------------------------------------------------------
def test_C5_1_step_peak_SDR_hydropneumatic_below_comparator_when_the_base_moves_down():
    down = C.C5_1(T.shocks(), "down")
    assert down.numbers["peak_SDR_HP"] < down.numbers["peak_SDR_linear"], down.detail
    # base up (N9): the rising-rate spring is then stretched first and the order reverses
    up = C.C5_1(T.shocks(), "up")
    assert up.numbers["peak_SDR_HP"] > up.numbers["peak_SDR_linear"], up.detail


def test_C5_2_step_hydropneumatic_settles_before_comparator_when_the_base_moves_down():
    down = C.C5_2(T.shocks(), "down")
    assert down.numbers["settling_HP"] < down.numbers["settling_linear"], down.detail
    up = C.C5_2(T.shocks(), "up")
    assert up.numbers["settling_HP"] > up.numbers["settling_linear"], up.detail  # reverses with the base up


def test_C5_3_step_peak_SAR_of_hydropneumatic_and_comparator_quite_similar():
    for d in ("down", "up"):
        v = C.C5_3(T.shocks(), d)
        assert v.numbers["rel_diff"] < C.SIMILAR, v.detail


def test_C5_4_pulse_SDR_and_SAR_of_hydropneumatic_and_comparator_virtually_identical():
    for d in ("down", "up"):
        v = C.C5_4(T.shocks(), d)
        assert v.parts["peak SDR within 2 %"] and v.parts["peak SAR within 2 %"], v.detail


def test_C5_5_step_compressible_and_incompressible_almost_identical():
    for d in ("down", "up"):
        v = C.C5_5(T.shocks(), d)
        assert v.parts["SDR almost identical"], v.detail
        assert v.parts["settling virtually unchanged"], v.detail


def test_C5_6_pulse_compressible_raises_displacement_and_lowers_peak_SAR():
    for d in ("down", "up"):
        v = C.C5_6(T.shocks(), d)
        assert v.parts["compressible SDR slightly higher"], v.detail
        assert v.parts["compressible SAR lower"], v.detail


# ---- frequency response (Ch. 5.3) --------------------------------------------------------------
def test_C5_7_compression_amplitude_below_expansion_amplitude_from_resonance_up():
    v = C.C5_7(sw()["HP"])
    assert v.numbers["fraction_above_resonance"] == 1.0, v.detail
    assert v.numbers["DTR_c_1Hz"] < v.numbers["DTR_e_1Hz"], v.detail


def test_C5_8_DTR_resonance_near_0_9_Hz_in_compression_and_1_0_Hz_in_expansion():
    v = C.C5_8(sw()["HP"])
    assert abs(v.numbers["f_res_compression"] - 0.9) <= C.NEAR_HZ, v.detail
    assert abs(v.numbers["f_res_expansion"] - 1.0) <= C.NEAR_HZ, v.detail
    assert v.numbers["f_res_compression"] < v.numbers["f_res_expansion"], v.detail


def test_C5_9_peak_DTR_higher_in_expansion_than_in_compression():
    v = C.C5_9(sw()["HP"])
    assert v.numbers["peak_DTR_expansion"] > v.numbers["peak_DTR_compression"], v.detail


def test_C5_10_comparator_DTR_between_compression_and_expansion():
    v = C.C5_10(sw()["HP"], sw()["linear"])
    assert v.numbers["fraction_between"] >= 0.7, v.detail
    # departs from C5.10's "approaches the HP response at high frequency": the gap grows
    assert v.numbers["gap_10Hz"] > v.numbers["gap_resonance"], v.detail


def test_C5_11_compression_ACTR_peak_above_expansion_peak():
    v = C.C5_11(sw()["HP"])
    assert v.numbers["peak_ACTR_compression"] > v.numbers["peak_ACTR_expansion"], v.detail
    assert v.numbers["f_converge"] <= 2.0, v.detail  # within 5 % of each other by 2 Hz


def test_C5_12_comparator_ACTR_around_resonance_and_in_the_isolation_range():
    v = C.C5_12(sw()["HP"], sw()["linear"])
    assert v.numbers["peak_ACTR_linear"] < v.numbers["peak_ACTR_c"], v.detail
    assert v.numbers["isolation_max_diff"] < C.SIMILAR, v.detail
    # departs from C5.12 ("below the HP responses"): the comparator's peak is above the HP expansion peak
    assert v.numbers["peak_ACTR_linear"] > v.numbers["peak_ACTR_e"], v.detail


def test_C5_13_compressible_DTR_unaffected_at_resonance_diverging_at_high_frequency():
    v = C.C5_13(sw()["compressible"], sw()["HP"])
    assert v.numbers["max_rel_diff_resonance"] < C.SIMILAR, v.detail
    assert v.numbers["dDTR_c_10Hz"] > 0 and v.numbers["dDTR_e_10Hz"] < 0, v.detail


def test_C5_14_compressible_ACTR_almost_identical():
    v = C.C5_14(sw()["compressible"], sw()["HP"])
    assert v.numbers["max_rel_diff_to_5Hz"] < C.IDENTICAL, v.detail
    assert v.numbers["rel_diff_10Hz"] > v.numbers["max_rel_diff_to_5Hz"], v.detail


# ---- equivalent linearization (Ch. 5.3.1) ------------------------------------------------------
def test_C5_15_linearized_spring_force_error_small_at_small_displacement_growing_with_amplitude():
    from hydropneumatic_repro.linearization import Linearization

    v = C.C5_15(Linearization(), T.linearized())
    assert v.numbers["err_5mm"] < 0.01, v.detail
    assert v.parts["error grows with amplitude"], v.detail
    assert 0.05 <= v.numbers["err_compression"] <= 0.20, v.detail  # "on the order of 10 %" on compression
    # over the whole stroke the soft expansion side is far off: departs from C5.15 there
    assert v.numbers["err_full_stroke"] > 0.20, v.detail


def test_C5_16_linearized_damping_force_peak_error_exceeds_10_percent():
    from hydropneumatic_repro.linearization import Linearization

    v = C.C5_16(Linearization(), T.linearized())
    # departs from C5.16 ("peak error under 10 %"): energy balance with 8/(3 pi) (N11) gives
    # C_eq v = 0.849 C_v v_max v, 15 % short of C_v v_max^2 at peak velocity
    assert 0.10 < v.numbers["err_peak_velocity"] < 0.16, v.detail
    assert v.numbers["err_peak"] > 0.10, v.detail


def test_C5_17_linearized_DTR_follows_expansion_near_resonance_and_the_mean_above():
    v = C.C5_17(sw()["HP"], T.linearized())
    assert v.numbers["rel_to_expansion"] < v.numbers["rel_to_compression"], v.detail
    assert v.numbers["rel_to_expansion"] < C.SIMILAR, v.detail
    assert v.numbers["max_rel_to_average_5_10Hz"] < C.SIMILAR, v.detail
    # at 3 Hz the linearized DTR is still 6 % above the mean: the "average" holds from about 4 Hz
    assert v.numbers["max_rel_to_average_3_10Hz"] < 0.08, v.detail


def test_C5_18_linearized_ACTR_differs_near_resonance_and_also_at_high_frequency():
    v = C.C5_18(sw()["HP"], T.linearized())
    assert v.numbers["rel_diff_resonance"] > C.SIMILAR, v.detail
    # departs from C5.18 ("agrees at higher frequency"): the nonlinear ACTR stays ~0.60 up to
    # 10 Hz (velocity-squared damping), the linear one follows its DTR down to ~0.53
    assert v.numbers["rel_diff_10Hz"] > C.SIMILAR, v.detail
    assert v.numbers["ACTR_c_10Hz"] > v.numbers["lin_ACTR_10Hz"], v.detail


# ---- parametric sensitivity (Ch. 5.4) ----------------------------------------------------------
def test_C5_19_bulk_modulus_leaves_the_resonance_and_splits_the_high_frequency_DTR():
    v = C.C5_19(sw())
    assert v.parts["resonance frequency unaffected (within 0.05 Hz)"], v.detail
    assert v.parts["high-frequency compression DTR rises as beta falls"], v.detail
    assert v.parts["high-frequency expansion DTR falls as beta falls"], v.detail


def test_C5_20_ACTR_less_sensitive_to_bulk_modulus_than_DTR():
    v = C.C5_20(sw())
    assert v.numbers["max_rel_change_ACTR"] < v.numbers["max_rel_change_DTR"], v.detail


def test_C5_21_step_peak_SDR_insensitive_to_moderate_bulk_modulus_reduction():
    for d in ("down", "up"):
        v = C.C5_21(T.beta_spectra(), d)
        assert v.numbers["max_SDR_change_to_10pc"] < C.IDENTICAL, v.detail
        assert v.numbers["max_SAR_change"] > C.CONSIDERABLE, v.detail


def test_C5_22_pulse_peaks_fall_with_bulk_modulus():
    for d in ("down", "up"):
        v = C.C5_22(T.beta_spectra(), d)
        assert v.parts["SAR decreases considerably with moderate reduction (< -10 %)"], v.detail
        assert v.parts["SDR drops significantly below 10 % (< -10 %)"], v.detail


def test_C5_23_piston_area_ratio_has_negligible_effect():
    for d in ("down", "up"):
        v = C.C5_23(sw(), T.parameter_shocks(), d)
        assert v.numbers["DTR_c"] < C.IDENTICAL and v.numbers["ACTR"] < C.IDENTICAL, v.detail
        assert v.numbers["shock_peaks"] < C.IDENTICAL, v.detail
        assert v.numbers["DTR_e_above_res"] < C.SLIGHT, v.detail


def test_C5_24_polytropic_exponent_raises_resonance_and_expansion_DTR():
    v = C.C5_24(sw())
    assert v.parts["resonant frequency increases with gamma"], v.detail
    assert v.parts["high-frequency ACTR unaffected (< 5 % at 10 Hz)"], v.detail
    n = v.numbers
    assert n["gamma_1.0.DTR_e"] < n["HP.DTR_e"] < n["gamma_2.0.DTR_e"], v.detail
    assert v.parts["compression DTR decreases slightly in the isolation range"], v.detail


def test_C5_25_gas_volume_shifts_the_resonance():
    for d in ("down", "up"):
        v = C.C5_25(sw(), T.parameter_shocks(), d)
        assert v.parts["larger volume, lower resonant frequency"], v.detail
        assert v.parts["peak compression DTR decreases with lower volume"], v.detail
        assert v.parts["expansion DTR higher with lower volume (above 1.5 Hz)"], v.detail
        assert v.parts["lower volume raises resonant ACTR considerably (> 10 %)"], v.detail


def test_C5_26_precharge_lowers_the_resonance_and_the_expansion_peak():
    for d in ("down", "up"):
        v = C.C5_26(sw(), T.parameter_shocks(), d)
        assert v.parts["higher precharge, lower resonant frequency"], v.detail
        assert v.parts["higher precharge, lower peak expansion DTR"], v.detail
        assert v.parts["compression peak DTR increases very slightly (0-5 %)"], v.detail
        assert v.parts["resonant ACTR increases as precharge decreases"], v.detail
        assert v.parts["shock peaks not significantly affected (< 10 %)"], v.detail
