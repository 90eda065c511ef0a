"""Scenarios of the catching trial: the TOML reader and the hand and plan each one needs.

`load_scenario(path=None)` reads a scenario TOML (None: the built-in paper.toml, the seed's
set-up); `scenario_hand` and `scenario_plan` give its hand and its catching-grasp plan,
computed once (the plan takes about 0.4 s) and cached per setting.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ndacatch import _core
from ndacatch.data import DATA_DIR

SCENARIO_DIR = DATA_DIR / "scenarios"
DEFAULT_SCENARIO = SCENARIO_DIR / "paper.toml"

_plans: dict = {}
_hands: dict = {}


def load_scenario(path=None):
    """A Scenario from a TOML file (None: the built-in paper.toml). Unknown keys, wrong types
    and impossible values raise ValueError naming the key."""
    p = DEFAULT_SCENARIO if path is None else Path(path)
    if not p.is_file():
        raise ValueError(f"no scenario file {p}")
    return _core._load_scenario_file(str(p))


def _hand_key(scenario) -> tuple:
    """What identifies a scenario's hand: its URDF, and in arm mode its arm's."""
    return (scenario.hand_urdf or "", (scenario.arm_urdf or "<default>") if scenario.mode == _core.Mode.arm else None)


def scenario_hand(scenario):
    """The hand of a scenario (its hand_urdf, or the NDA Hand), loaded once; in arm mode the
    ArmHand of its arm_urdf (default: the built-in catching stage) carrying that hand, its arm
    put back at home (the URDF's zero, within the limits) on every call."""
    from ndacatch import ArmHand, Hand  # noqa: PLC0415
    from ndacatch.data import NDA_ARM_URDF, NDA_HAND_URDF  # noqa: PLC0415

    key = _hand_key(scenario)
    if key not in _hands:
        hand_path = scenario.hand_urdf or str(NDA_HAND_URDF)
        if key[1] is None:
            _hands[key] = Hand.from_urdf(hand_path)
        else:
            _hands[key] = ArmHand.from_urdf(scenario.arm_urdf or str(NDA_ARM_URDF), hand_path)
    hand = _hands[key]
    if hand.n_arm_joints:
        # A trial starts its arm where the model stands, and the plan was made at home: a
        # caller that posed the shared model (hand.arm_q = ...) must not move later trials.
        lim = hand.arm_joint_limits
        hand.arm_q = np.clip(0.0, lim[:, 0], lim[:, 1])
    return hand


def _planner_key(scenario) -> tuple:
    """What identifies a scenario's plan: its hand and every planner setting."""
    o = scenario.planner
    return (_hand_key(scenario), o.ball_radius, o.x_c, o.y_c, tuple(o.z_c), tuple(o.y_extra), tuple(o.primary_angles_deg),
            o.offset_limit_deg, o.model, o.min_clearance, o.standby_open_deg, o.ball_speed_x, o.x2,
            o.max_evaluations, o.objective, o.poorest)


def scenario_plan(scenario):
    """The C++ catching-grasp plan of a scenario, computed once per planner setting."""
    key = _planner_key(scenario)
    if key not in _plans:
        _plans[key] = _core._plan_catch_grasps(scenario_hand(scenario), scenario.planner)
    return _plans[key]
