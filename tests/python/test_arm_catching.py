"""Catching with the hand on the arm (mode "arm"), the arm within its limits in every
trial, and a ball beyond the arm's reach named "out_of_reach" before the catch."""

import json
from pathlib import Path

import numpy as np
import pytest

import ndacatch as nc
from ndacatch import _core, campaign
from ndacatch.catching import SCENARIO_DIR

SWEEP = (SCENARIO_DIR / "sweep.toml").read_text()


def _scenario(mode="arm", extra=""):
    text = SWEEP.replace('mode = "arm"', f'mode = "{mode}"', 1)
    return _core._load_scenario_string(extra + text)


def _far_seeds(sc, lo, n):
    """Seeds whose drawn sideways velocity puts the ball > lo m off the plane (about 0.21 s
    from the bounce to line 3)."""
    out = [s for s in range(400) if abs(_core.draw_perturbations(sc, s).lateral_velocity) * 0.21 > lo]
    return out[:n]


def test_arm_catches_where_the_fixed_hand_misses_within_its_limits():
    arm, fixed = _scenario("arm"), _scenario("predictive")
    seeds = _far_seeds(arm, 0.08, 4)
    assert len(seeds) == 4
    ah = nc.catching.scenario_hand(arm)
    lim, vmax = ah.arm_joint_limits, ah.arm_velocity_limits
    for seed in seeds:
        r = nc.run_trial(arm, seed)
        assert abs(r.lateral_deviation) > 0.07
        assert r.outcome == nc.Outcome.caught, (seed, r.outcome, r.detail)
        assert nc.run_trial(fixed, seed, log=False).outcome != nc.Outcome.caught
        # The stage went to the ball's side, and stayed within position and speed limits.
        assert np.sign(r.arm_q[-1, 0]) == np.sign(r.lateral_deviation)
        assert np.all(r.arm_q >= lim[:, 0]) and np.all(r.arm_q <= lim[:, 1])
        assert r.arm_limit_excess == 0.0
        assert r.arm_speed_ratio <= 1.02
        assert np.max(np.abs(np.diff(r.arm_q, axis=0)) / 1e-3 / vmax) <= 1.02


def test_ball_beyond_the_arms_reach_is_out_of_reach_before_the_catch(tmp_path):
    # The same stage with 20 mm of travel.
    urdf = nc.NDA_ARM_URDF.read_text().replace('lower="-0.15" upper="0.15"', 'lower="-0.02" upper="0.02"')
    short = tmp_path / "short_arm.urdf"
    short.write_text(urdf)
    sc = _scenario("arm", f'arm_urdf = "{short}"\n')
    seed = _far_seeds(sc, 0.12, 1)[0]
    r = nc.run_trial(sc, seed)
    assert r.outcome == nc.Outcome.out_of_reach, (r.outcome, r.detail)
    assert "mm from the nearest grasp" in r.detail and r.reach_error > sc.control["reach_tolerance"]
    assert np.isnan(r.t_contact) and not np.isnan(r.t_line2)  # decided at line 2, no contact
    assert r.duration == pytest.approx(r.t_line2, abs=2e-3)
    assert np.all(np.abs(r.arm_q[:, 0]) <= 0.02)


def test_arm_mode_needs_an_arm():
    sc = _scenario("arm")
    with pytest.raises(ValueError, match="needs a hand on an arm"):
        _core._run_trial(sc, nc.Hand.nda(), nc.catching.scenario_plan(sc), 0)
    with pytest.raises(ValueError, match="arm"):
        _scenario("wings")


def test_world_carries_the_hand_with_the_arm():
    ah = nc.ArmHand.default()
    w = nc.World(ah, release_position=(1.0, 0.0, 0.2))
    q = w.q.copy()
    tip0 = w.hand.fingertip_center(q, 0)
    w.set_arm_targets([0.08, -0.03, 0.0])
    w.step(300)
    np.testing.assert_allclose(w.arm_q, [0.08, -0.03, 0.0], atol=1e-3)
    # The world's own model follows the simulated arm: the fingertip moved with the palm.
    np.testing.assert_allclose(w.hand.fingertip_center(w.q, 0) - tip0, [0, 0.08, -0.03], atol=2e-3)
    with pytest.raises(ValueError, match="arm_q"):
        w.set_arm_targets([0.0, 0.0])
    with pytest.raises(ValueError, match="outside its limits"):
        w.set_arm_state([0.0, 0.5, 0.0])


def test_cli_catch_in_arm_mode_reports_the_arm(tmp_path):
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "ndacatch", "catch", "--scenario", str(SCENARIO_DIR / "arm.toml"),
                          "--seed", "21", "--out", str(tmp_path), "--no-plots"],
                         capture_output=True, text=True, check=True).stdout
    assert "arm at the end: arm_y" in out
    d = json.loads((tmp_path / "trial.json").read_text())
    assert d["outcome"] == "caught" and d["arm_limit_excess"] == 0.0
    assert abs(d["arm_q_final"][0] - d["catch_point"][1]) < 0.02  # the stage went where the ball was


def test_campaign_records_of_the_arm_carry_its_limits(tmp_path):
    # Campaign trials run without their 1 kHz logs; the arm's figures must still be recorded.
    campaign.run_campaign(None, trials=1, seed=1, out_dir=tmp_path, mode="arm", progress=False)
    rec = json.loads((tmp_path / "trials.jsonl").read_text().splitlines()[0])
    for key in ("arm_limit_excess", "arm_speed_ratio", "arm_peak_acceleration", "arm_acceleration_ratio"):
        assert key in rec, key
    assert 0 < rec["arm_acceleration_ratio"] <= 1.0  # the stage's 10 ms acceleration within its limit


def _paper_arm(control_extra: str):
    text = (SCENARIO_DIR / "paper.toml").read_text().replace("[control]\n", "[control]\n" + control_extra, 1)
    return _core._load_scenario_string(text).with_mode("arm")


def _ball_in_hand_at_contact(r) -> np.ndarray:
    """The ball's y and z relative to the arm's stage at the first contact (the arm at home: 0)."""
    i = int(np.argmin(np.abs(r.t - r.t_contact)))
    return r.ball_true[i, 1:] - r.arm_q[i, :2]


def test_the_arm_aim_offset_moves_where_the_ball_meets_the_grasp():
    centred = nc.run_trial(_paper_arm(""), 100003)
    off = nc.run_trial(_paper_arm("arm_aim_offset_y = 0.004\narm_aim_offset_z = -0.0025\n"), 100003)
    assert centred.outcome == off.outcome == nc.Outcome.caught
    moved = _ball_in_hand_at_contact(off) - _ball_in_hand_at_contact(centred)
    np.testing.assert_allclose(moved, [0.004, -0.0025], atol=0.5e-3)
    with pytest.raises(ValueError, match="control.arm_aim_offset_y"):
        _paper_arm("arm_aim_offset_y = 0.05\n")


def test_a_posed_shared_hand_does_not_move_the_next_trial():
    sc = nc.load_scenario().with_mode("arm")
    before = nc.run_trial(sc, 100003, log=False)
    hand = nc.catching.scenario_hand(sc)
    hand.arm_q = hand.arm_joint_limits[:, 1] * 0.5  # a caller poses the cached model
    after = nc.run_trial(sc, 100003, log=False)
    assert after.outcome == before.outcome == nc.Outcome.caught
    assert after.t_contact == before.t_contact and after.sigma_achieved == before.sigma_achieved
