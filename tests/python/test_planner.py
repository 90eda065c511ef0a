"""The catching-grasp planner of seed 000, IV-B, checked against its own definitions."""

import json
import math

import numpy as np
import pytest

import ndacatch as nc


@pytest.fixture(scope="module")
def hand():
    return nc.Hand.nda()


@pytest.fixture(scope="module")
def plan(hand):
    return nc.plan_catch_grasps(hand)


def test_21_candidates_on_line_3(plan):
    z = [c.z_c for c in plan.candidates]
    np.testing.assert_allclose(z, np.linspace(-0.02, 0.02, 21), atol=1e-15)
    for c in plan.candidates:
        np.testing.assert_allclose(c.ball_center, [0.07, 0.0, c.z_c])
    assert len(plan.feasible) >= 15  # the hand was sized for this range (docs/nda_hand.md)


def test_every_candidate_against_its_constraints(hand, plan):
    lim = hand.joint_limits
    for c in plan.feasible:
        np.testing.assert_allclose(np.linalg.norm(c.contact_points - c.ball_center, axis=1), 0.031, atol=1e-12)
        np.testing.assert_allclose(c.contact_normals, -(c.contact_points - c.ball_center) / 0.031, atol=1e-12)
        assert np.all(np.abs(c.offsets_deg) <= 15 + 1e-9)
        assert np.all(c.q_goal >= lim[:, 0]) and np.all(c.q_goal <= lim[:, 1])
        gap, pair = hand.clearance(c.q_goal, c.ball_center, 0.031)
        assert gap >= -1e-9, pair
        if c.primary_feasible:
            assert c.sigma >= c.sigma_primary
        # sigma recomputed from the reported contacts and the hand Jacobian at theta_goal
        G = nc.grasp_matrix(c.contact_points, c.contact_normals, "hard_finger", c.ball_center)
        J = hand.hand_jacobian(c.q_goal, [0, 1, 2], c.contact_points, c.contact_normals)
        assert nc.manipulability(G, J).sigma == pytest.approx(c.sigma, rel=1e-10)
        # the fingertips touch the contacts
        for f in range(3):
            tip = hand.fingertip_center(c.q_goal, f)
            assert np.linalg.norm(tip - (c.contact_points[f] - hand.fingertip_radii[f] * c.contact_normals[f])) < 1e-9


def test_primary_grasp_is_120_degrees_apart_on_the_equator(hand):
    p = nc.plan_catch_grasps(hand, z_c=[0.0], offset_limit_deg=0.0)
    c = p.candidates[0]
    assert c.feasible and np.all(c.offsets_deg == 0) and c.sigma == c.sigma_primary
    d = (c.contact_points - c.ball_center) / 0.031
    np.testing.assert_allclose(d[:, 0], 0, atol=1e-15)  # the ring perpendicular to the flight (x)
    for i in range(3):
        assert math.degrees(math.acos(d[i] @ d[(i + 1) % 3])) == pytest.approx(120)


def test_standby_rule_and_eq_6_exactly(hand, plan):
    goals = np.array([c.q_goal for c in plan.feasible])
    expect = goals.mean(axis=0)
    for f in hand.finger_joints:
        expect[f[1]] -= math.radians(30)  # joint 2 opened (positive closes)
    np.testing.assert_allclose(plan.q_standby, expect, atol=1e-12)
    tt = np.abs(goals - plan.q_standby) / hand.velocity_limits
    assert plan.dt_max == pytest.approx(tt.max(), rel=1e-12)
    assert plan.lines[0] == pytest.approx(-(-3.0) * plan.dt_max + 0.07, rel=1e-12)
    assert plan.lines[1:] == (0.15, 0.07)
    assert nc.line1_position(-2.0, 0.13, 0.07) == pytest.approx(0.33)  # the seed's x1 at 2 m/s, 130 ms


def test_same_inputs_same_table(hand, plan):
    again = nc.plan_catch_grasps(hand)
    assert again.table() == plan.table()
    np.testing.assert_array_equal([c.q_goal for c in again.feasible], [c.q_goal for c in plan.feasible])


def test_save_load_round_trip_and_csv(tmp_path, plan):
    plan.save(tmp_path / "plan.json")
    back = nc.Plan.load(tmp_path / "plan.json")
    assert back.table() == plan.table()
    for a, b in zip(back.candidates, plan.candidates):
        np.testing.assert_array_equal(a.q_goal, b.q_goal)
        np.testing.assert_array_equal(a.contact_points, b.contact_points)
    json.loads((tmp_path / "plan.json").read_text())  # strict JSON (no NaN)
    plan.to_csv(tmp_path / "plan.csv")
    lines = (tmp_path / "plan.csv").read_text().splitlines()
    assert len(lines) == 22 and lines[0].startswith("z_c,feasible")
    (tmp_path / "broken.json").write_text("{")
    with pytest.raises(ValueError, match="cannot read a plan"):
        nc.Plan.load(tmp_path / "broken.json")


def test_unreachable_candidate_stays_in_the_table(hand):
    p = nc.plan_catch_grasps(hand, z_c=[0.0, 0.25])
    assert [c.feasible for c in p.candidates] == [True, False]
    assert "unreachable" in p.candidates[1].reason
    assert "NO" in p.table().splitlines()[2]


@pytest.mark.parametrize("kwargs,err", [
    (dict(z_c=[np.nan]), ValueError), (dict(x_c=float("nan")), ValueError), (dict(ball_speed_x=2.0), ValueError),
    (dict(ball_radius=-0.01), ValueError), (dict(offset_limit_deg=95), ValueError), (dict(z_c=[]), ValueError),
    (dict(primary_angles_deg=[0, 1]), ValueError), (dict(model="sticky"), ValueError),
    (dict(x2="far"), TypeError), (dict(max_evaluations=0), ValueError),
])
def test_bad_parameters(hand, kwargs, err):
    with pytest.raises(err):
        nc.plan_catch_grasps(hand, **kwargs)


def test_cli_plan_writes_table_json_csv_and_pictures(tmp_path, capsys):
    from ndacatch import cli

    assert cli.main(["plan", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "line 1 (eq. 6" in out and "the seed: 0.33 m" in out
    for name in ("plan.json", "plan.csv", "sigma.png", "hand.png"):
        assert (tmp_path / name).stat().st_size > 0
    assert (tmp_path / "sigma.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
