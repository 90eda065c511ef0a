"""nc.hand_eye_correction: the stereo rig's hand-eye calibration seen from Python (the C++ tests,
tests/cpp/trial/test_hand_eye.cpp, check it against the true ball)."""

import numpy as np
import pytest

import ndacatch as nc


def test_the_default_rigs_bias_is_found_and_removed():
    c = nc.hand_eye_correction(nc.load_scenario().with_mode("arm"))
    assert c["points"] >= 12
    assert c["rms_before"] > 2e-3 and c["rms_after"] < 0.5e-3
    assert np.linalg.norm(c["b"]) > 2e-3
    assert np.abs(c["A"] - np.eye(3)).max() < 0.05


def test_the_correction_is_the_same_map_in_both_predictive_modes():
    a = nc.hand_eye_correction(nc.load_scenario().with_mode("arm"))
    b = nc.hand_eye_correction(nc.load_scenario().with_mode("predictive"))
    np.testing.assert_array_equal(a["A"], b["A"])
    np.testing.assert_array_equal(a["b"], b["b"])


def test_paper_mode_has_no_stereo_pair():
    c = nc.hand_eye_correction(nc.load_scenario())
    assert c["points"] == 0
    np.testing.assert_array_equal(c["A"], np.eye(3))


def test_not_a_scenario_is_a_type_error():
    with pytest.raises(TypeError):
        nc.hand_eye_correction("paper.toml")
