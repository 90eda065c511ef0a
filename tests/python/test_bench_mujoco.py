"""MuJoCo beside pybullet in the sim suite: the scene is the URDF hand and the ball, contacts
between the ball and the hand only, servos that follow the targets, the ballistic flight of the
other engines, and a missing mujoco reported rather than raised.

The scene's tests skip without mujoco (the `bench` extra, not the `test` one)."""

import sys

import numpy as np
import pytest

import bench_compare
import bench_mujoco
import bench_pybullet
import ndacatch as nc
from ndacatch.data import NDA_HAND_URDF


@pytest.fixture
def scene():
    pytest.importorskip("mujoco")
    return bench_mujoco.MujocoScene(bench_pybullet.scene_params(nc.load_scenario()), NDA_HAND_URDF)


def test_the_scene_is_the_urdf_hand_and_the_ball(scene):
    hand = nc.Hand.from_urdf(str(NDA_HAND_URDF))
    assert scene.joints == list(hand.joint_names)
    np.testing.assert_allclose(scene.model.actuator_forcerange[:, 1], hand.effort_limits)
    m = scene.model
    params = bench_pybullet.scene_params(nc.load_scenario())
    assert m.geom_size[scene.ball_geom][0] == pytest.approx(params["ball"]["radius"])
    assert m.body_mass[m.body("ball").id] == pytest.approx(params["ball"]["mass"])
    assert m.opt.timestep == 1e-3


def test_free_flight_is_the_semi_implicit_ballistic_path(scene):
    scene.set_ball([0.5, 0.0, 0.1], [-1.0, 0.0, 1.0], [0, 0, 0])
    for _ in range(100):
        scene.physics()
    # As ndacatch's and pybullet's Bullet: z_n = z0 + vz n dt - g dt^2 n (n + 1) / 2.
    np.testing.assert_allclose(scene.ball_position(), [0.4, 0.0, 0.1 + 0.1 - 9.81e-6 * 100 * 101 / 2], atol=1e-9)


def test_contacts_are_between_the_ball_and_the_hand_only(scene):
    hand = nc.Hand.from_urdf(str(NDA_HAND_URDF))
    scene.control(hand.joint_limits[:, 1])  # every joint closed: the fingers touch each other
    scene.set_ball([0.5, 0.0, 0.3], [0, 0, 0], [0, 0, 0])
    for _ in range(400):
        scene.physics()
    assert scene.data.ncon == 0  # no self-contacts, and the falling ball meets no table
    # ndacatch's own kinematics of the same URDF says where MuJoCo's fingertip is.
    tip = hand.fingertip_center(scene.data.qpos[scene.qpos], 0)
    scene.set_ball(tip + [0.0, 0.0, 0.031 + hand.fingertip_radii[0] + 0.002], [0, 0, -0.5], [0, 0, 0])
    for _ in range(20):
        scene.physics()
    assert scene.hand_contacts() > 0 and scene.hand_contacts() == scene.data.ncon


def test_the_servos_follow_the_targets(scene):
    hand = nc.Hand.from_urdf(str(NDA_HAND_URDF))
    target = hand.mid_range()
    scene.control(target)
    for _ in range(300):  # 0.3 s: 12 time constants of a 40 Hz servo
        scene.physics()
    np.testing.assert_allclose(scene.data.qpos[scene.qpos], target, atol=0.01)


def test_sim_compare_has_mujoco_beside_pybullet():
    pytest.importorskip("mujoco")
    r = bench_compare.sim_compare(trials=1, ticks=30, progress=False)
    assert r["mujoco"]["physics"]["n"] == 30 and r["mujoco"]["unstable_steps"] == 0
    md = bench_compare.to_markdown({"machine": bench_compare.machine(), "load_before": [], "load_after": [],
                                    "sim": r}, "python bench/run.py --suite sim")
    assert "### Physics per step: ndacatch's Bullet world, pybullet and MuJoCo" in md and "`mj_step`" in md


def test_missing_mujoco_is_reported_not_raised(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)
    assert "pip install mujoco" in bench_mujoco.missing()
    r = bench_compare.sim_compare(trials=1, ticks=20, progress=False)
    assert r["mujoco"] == {"not_run": bench_mujoco.missing()}
    md = bench_compare.to_markdown({"machine": bench_compare.machine(), "load_before": [], "load_after": [],
                                    "sim": r}, "python bench/run.py --suite sim")
    assert "MuJoCo: **not run**" in md
