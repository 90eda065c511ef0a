"""tools/hold_motion.py: its speeds are the logs' finite differences (a synthetic trial whose
joint and ball speeds are known), and a real arm-mode catch is held still (the servo references
stop on their targets; they used to shake a held ball at about 0.1 m/s)."""

import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import ndacatch as nc

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))  # not installed: the source tree's
import hold_motion  # noqa: E402


def test_speeds_are_the_logs_finite_differences():
    t = np.arange(0.0, 0.3, 1e-3)
    q = np.zeros((t.size, 9))
    q[:, 4] = 0.5 * t  # 0.5 rad/s throughout
    q[-50:, 7] = 2.0 * (t[-50:] - t[-50])  # 2 rad/s in the last 50 ms only
    ball = np.column_stack([0.03 * t, np.zeros_like(t), -0.04 * t])  # 0.05 m/s
    result = SimpleNamespace(t=t, q=q, ball_true=ball)
    joint, speed, ball_speed = hold_motion.hold_motion(result, 100)
    assert joint == 7 and speed == pytest.approx(2.0)
    assert ball_speed == pytest.approx(0.05)
    assert hold_motion.hold_motion(result, 40)[0] == 7
    assert hold_motion.hold_motion(SimpleNamespace(t=t[:-60], q=q[:-60], ball_true=ball[:-60]), 100)[:2] == (
        4, pytest.approx(0.5))


def test_an_arm_catch_is_held_still():
    sc = nc.load_scenario(hold_motion.SCENARIO_DIR / "paper.toml").with_mode("arm")
    r = nc.run_trial(sc, 200000)
    assert r.outcome == nc.Outcome.caught
    _, joint_speed, ball_speed = hold_motion.hold_motion(r, 100)
    assert ball_speed < 0.02 and joint_speed < 0.5


def test_bad_arguments_are_refused(capsys):
    with pytest.raises(SystemExit):
        hold_motion.main(["--trials", "0"])
    assert "--trials and --window must be >= 1" in capsys.readouterr().err
