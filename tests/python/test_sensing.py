"""Realistic sensing through Python: independent noise, pixel area, and the [camera] keys."""

from importlib.resources import files

import numpy as np
import pytest

import ndacatch as nc
from ndacatch import _core

REALISTIC = """
[camera]
noise_std = 2.0
noise_model = "independent"
exposure = 1.0e-3
subframes = 8
pixel_area = true

[camera.calibration]
seed = 1
focal_std = 0.003
principal_point_std = 1.0
rotation_std = 1.0e-3
translation_std = 1.0e-3
k1_std = 0.005
hand_eye = true
"""


def _flat_frames(noise_model, seed, n=20):
    """n frames of a flat gray scene from one Renderer (the noise stream continues)."""
    r = nc.Renderer(nc.Camera(), seed=seed)
    scene = nc.Scene(background=100)
    return np.array([r.render(scene, noise_std=2.0, noise_model=noise_model).astype(float) for _ in range(n)])


def test_independent_noise_is_uncorrelated_between_frames():
    f = _flat_frames("independent", 3) - 100
    np.testing.assert_array_equal(f, _flat_frames("independent", 3) - 100)  # same seed, same frames
    corr = np.mean(f[1:] * f[:-1]) / np.mean(f * f)
    assert abs(corr) < 0.01
    assert abs(f.mean()) < 0.01
    assert abs(f.std() - np.sqrt(4 + 1 / 12)) < 0.02


def test_bad_noise_model_is_a_value_error():
    with pytest.raises(ValueError, match="noise_model"):
        nc.render(nc.Camera(), nc.Scene(), noise_std=2.0, noise_model="gaussian")


def test_pixel_area_gives_partial_edge_pixels():
    scene = nc.Scene(background=0, ambient=1.0)
    scene.add_sphere([0.3, 0.0, -0.05], 0.031, color=255, dynamic=True)
    sharp = nc.render(nc.Camera(), scene, subframes=16)
    area = nc.render(nc.Camera(), scene, subframes=16, pixel_area=True)
    assert not np.any((sharp > 0) & (sharp < 255))
    assert np.count_nonzero((area > 0) & (area < 255)) > 50


def test_scenario_reports_the_sensing_keys():
    s = _core._load_scenario_string(REALISTIC)
    c = s.camera
    assert c["noise_model"] == "independent" and c["subframes"] == 8 and c["pixel_area"] is True
    assert c["exposure"] == pytest.approx(1e-3)
    assert c["calibration"] == {"seed": 1, "focal_std": 0.003, "principal_point_std": 1.0, "rotation_std": 1e-3,
                                "translation_std": 1e-3, "k1_std": 0.005, "hand_eye": True}
    d = _core._load_scenario_string("").camera
    assert d["noise_model"] == "fixed_field" and d["pixel_area"] is False and d["calibration"]["rotation_std"] == 0
    assert d["calibration"]["hand_eye"] is False
    with pytest.raises(ValueError, match="camera.calibration.k1_std"):
        _core._load_scenario_string("[camera.calibration]\nk1_std = -1")


def test_realistic_sensing_changes_the_paper_trial_from_seed_to_seed():
    """In the ideal world every seed of paper mode gives one z2; realistic sensing alone changes that."""
    paper = (files("ndacatch") / "data/scenarios/ideal.toml").read_text()
    camera = "[camera]\nwidth = 256\nheight = 256\nrate_hz = 1000\nnoise_std = 2.0\n"
    assert camera in paper
    base = nc.load_scenario(nc.catching.SCENARIO_DIR / "ideal.toml")
    real = _core._load_scenario_string(paper.replace(camera, "") + REALISTIC)
    ideal_z2 = {nc.run_trial(base, seed, log=False).z2 for seed in range(6)}
    real_z2 = {nc.run_trial(real, seed, log=False).z2 for seed in range(6)}
    assert len(ideal_z2) == 1
    assert len(real_z2) > 1
