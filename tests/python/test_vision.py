"""The camera, renderer and tracker through Python (the C++ suite checks the accuracy figures)."""

import numpy as np
import pytest

import ndacatch as nc


def test_project_and_ray_round_trip():
    cam = nc.Camera()
    assert (cam.width, cam.height) == (256, 256)
    pts = np.array([[0.07, 0.0, 0.0], [0.33, 0.0, -0.08], [0.5, 0.02, -0.2]])
    uv = cam.project(pts)
    assert uv.shape == (3, 2)
    for p, (u, v) in zip(pts, uv):
        o, d = cam.ray(u, v)
        # the point lies on its pixel's ray
        assert np.linalg.norm(np.cross(p - o, d)) < 1e-9
    # +x to the right, +z up in the image
    assert uv[1, 0] > uv[0, 0] and uv[0, 1] < uv[1, 1]


def test_render_and_track_a_world():
    w = nc.World()
    w.step(330)  # the ball near line 1, in view
    cam = nc.Camera()
    img = cam.render(w)
    assert img.shape == (256, 256) and img.dtype == np.uint8
    assert img.base is not None and not img.flags.owndata  # a view on the C++ buffer, not a copy
    tracker = nc.BlobTracker(cam)
    m = tracker.update(img)
    assert m.found and m.confidence > 0.5
    assert np.linalg.norm(np.asarray(m.world) - w.ball_position) < 1e-3  # on y = 0 within 1 mm


def test_occluded_ball_is_lost_not_wrong():
    cam = nc.Camera()
    scene = nc.Scene(background=20)
    scene.add_sphere([0.2, 0.0, -0.05], 0.031, color=235)
    tracker = nc.BlobTracker(cam)
    assert tracker.update(nc.render(cam, scene)).found
    scene.add_box(np.eye(4) @ np.diag([1, 1, 1, 1]) + np.pad(np.array([[0.2], [-0.1], [-0.05]]), ((0, 1), (3, 0))),
                  [0.1, 0.01, 0.1], color=40)  # a wall in front of the ball
    m = tracker.update(nc.render(cam, scene))
    assert not m.found and m.world is None


def test_same_seed_same_noisy_image():
    cam = nc.Camera()
    w = nc.World()
    a = nc.render(cam, nc.world_scene(w), noise_std=2.0, seed=7)
    b = nc.render(cam, nc.world_scene(w), noise_std=2.0, seed=7)
    c = nc.render(cam, nc.world_scene(w), noise_std=2.0, seed=8)
    np.testing.assert_array_equal(a, b)
    assert np.any(a != c)
    noise = a.astype(float) - nc.render(cam, nc.world_scene(w)).astype(float)
    assert 1.7 < noise[50:200, 50:200].std() < 2.3


def test_triangulation_of_two_cameras():
    a = nc.Camera()
    b = nc.Camera.look_at([0.6, -0.8, 0.3], [0.2, 0.0, -0.05], [0, 0, 1], 256, 256, np.radians(40))
    p = np.array([0.15, 0.03, -0.02])
    uva, uvb = a.project(p[None])[0], b.project(p[None])[0]
    np.testing.assert_allclose(nc.triangulate(a, uva, b, uvb), p, atol=1e-9)
    with pytest.raises(ValueError):
        nc.triangulate(a, uva, a, uva)  # the same ray twice


def test_bad_input():
    cam = nc.Camera()
    with pytest.raises(ValueError):
        cam.project(np.full((2, 3), np.nan))
    tracker = nc.BlobTracker(cam)
    with pytest.raises((ValueError, TypeError)):
        tracker.update(np.zeros((0, 0), np.uint8))
    with pytest.raises((ValueError, TypeError)):
        tracker.update(np.zeros((256, 256), np.float64))
