"""The Bullet world through Python: the default set-up reproduces the seed's flight."""

import numpy as np
import pytest

import ndacatch as nc


def flight(world, until_x=0.07):
    """Step until the ball crosses x (or 1.2 s); record (t, position, velocity)."""
    rec = []
    while world.time < 1.2 and world.ball_position[0] > until_x:
        world.step()
        rec.append((world.time, world.ball_position.copy(), world.ball_velocity.copy()))
    return rec


def test_default_flight_matches_the_seed():
    w = nc.World(q_initial=nc.Hand.nda().joint_limits[:, 0])  # fingers out of the way
    rec = flight(w, 0.05)
    speeds_after = [np.linalg.norm(v) for t, p, v in rec if v[2] > 0]
    assert max(speeds_after) <= 3.0  # at most about 3 m/s just after the rebound (seed IV-A)
    for line in (0.33, 0.15, 0.07):
        z = next(p[2] for t, p, v in rec if p[0] <= line)
        assert abs(z) < 0.1, (line, z)  # near the hand's height
    assert all(abs(p[1]) < 1e-9 for _, p, _ in rec)  # stays in the vertical plane


def test_free_flight_is_ballistic():
    w = nc.World()
    w.set_ball([1.0, -0.2, 0.5], [-0.5, 0.0, 1.0])
    w.step(200)
    t = w.time
    expect = np.array([1.0 - 0.5 * t, -0.2, 0.5 + t - 0.5 * 9.81 * t * t])
    assert np.linalg.norm(w.ball_position - expect) < 0.5 * 9.81 * t * 1e-3 + 1e-9
    np.testing.assert_allclose(w.ball_velocity, [-0.5, 0.0, 1.0 - 9.81 * t], atol=1e-9)


def test_reset_and_same_setup_give_the_same_run():
    a, b = nc.World(), nc.World()
    a.step(450)
    b.step(450)
    np.testing.assert_array_equal(a.ball_position, b.ball_position)
    np.testing.assert_array_equal(a.q, b.q)
    a.reset()
    assert a.time == 0.0
    a.step(450)
    np.testing.assert_array_equal(a.ball_position, b.ball_position)


def test_joint_targets_are_followed_within_limits():
    w = nc.World()
    w.set_ball([1.0, -0.2, 0.5], [0, 0, 0])
    hand = w.hand
    target = hand.joint_limits[:, 1] + 1.0  # beyond the upper limits: clamped
    w.set_joint_targets(target)
    w.step(400)
    np.testing.assert_allclose(w.joint_targets, hand.joint_limits[:, 1])
    assert np.all(w.q <= hand.joint_limits[:, 1] + 0.02)
    assert np.max(np.abs(w.q - hand.joint_limits[:, 1])) < 0.03


def test_contacts_report_the_table_and_the_hand():
    w = nc.World()
    w.set_ball([0.7, 0.0, -0.235 + 0.031], [0, 0, 0])
    w.step(50)
    cs = w.contacts()
    assert [c.body for c in cs] == ["table"]
    assert cs[0].normal_force == pytest.approx(0.05 * 9.81, rel=1e-6)
    tip = w.hand.fingertip_center(w.q, 1)
    w.set_ball(tip + [0, 0, 0.042], [0, 0, 0])
    touched = False
    for _ in range(40):
        w.step()
        touched |= any(c.finger == 1 for c in w.contacts())
    assert touched


@pytest.mark.parametrize("call,err,match", [
    (lambda w: w.set_ball([np.nan, 0, 0], [0, 0, 0]), ValueError, "position contains NaN"),
    (lambda w: w.set_ball([0, 0], [0, 0, 0]), ValueError, "position must have shape"),
    (lambda w: w.set_joint_targets(np.zeros(3)), ValueError, "q must have shape"),
    (lambda w: w.step(-1), ValueError, "step count"),
    (lambda w: nc.World(ball_mass=-1), ValueError, "ball.mass"),
    (lambda w: nc.World(ball_restitution=1.5), ValueError, "restitution"),
    (lambda w: nc.World(ball_mass="heavy"), TypeError, "ball_mass"),
    (lambda w: nc.World(bogus=1), TypeError, "unknown option 'bogus'"),
    (lambda w: nc.World(hand="nda"), TypeError, "hand must be"),
])
def test_bad_input(call, err, match):
    w = nc.World()
    with pytest.raises(err, match=match):
        call(w)
