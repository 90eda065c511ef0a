"""What the catching environments share: the scenario, hand and plan, the spaces and the reward.

The observation vector's layout is the C++ one (ndacatch/trial/observation_vector.hpp):
t, found, ball estimate (3), prediction_valid, t_cross, y and z at line 3, vx there, then q, qd
(and arm_q, arm_qd in arm mode). The action is the joint targets (rad), then the arm targets
in arm mode (m, m, rad).

The reward is paid once, at the end of a trial, by its outcome (DEFAULT_REWARDS): +1 for a
catch; -0.5 when the ball touched the hand between two fingers or was dropped from it (closer to
a catch than a miss); -1 for every other failure. There is no shaped term; pass
`outcome_rewards` to change the table, or wrap the env to add one.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from ndacatch import _core
from ndacatch.catching import load_scenario
from ndacatch.catching.scenario import scenario_hand, scenario_plan
from ndacatch.catching.trial import OUTCOMES

DEFAULT_REWARDS = {"caught": 1.0, "bounced_off": -0.5, "dropped": -0.5, "slipped": -0.5, "missed": -1.0,
                   "late": -1.0, "lost_track": -1.0, "out_of_reach": -1.0}
OBSERVATIONS = ("state", "image")
# When the cameras run, as (skip_hold_vision, skip_unread_vision) of _core.Trial: on every tick; on
# every tick until the built-in controller's hold (the ball's planned arrival); only where that
# controller reads them (run_trial's cameras: paper mode not after line 2, the predictive modes not
# once the closing starts). Ticks without cameras observe no ball (found 0).
VISIONS = {"always": (False, False), "until_hold": (True, False), "controller": (True, True)}


def vision_flags(vision: str, images: bool) -> tuple[bool, bool]:
    """(skip_hold_vision, skip_unread_vision) of a vision setting; None: 'always' with images, else 'until_hold'."""
    if vision is None:
        vision = "always" if images else "until_hold"
    if vision not in VISIONS:
        raise ValueError(f"vision must be None or one of {tuple(VISIONS)}, got {vision!r}")
    return VISIONS[vision]


class CatchTask:
    """The scenario of a catching environment with its hand, plan, spaces and reward table.

    scenario: an ndacatch.Scenario, a TOML path, or None (the realistic paper.toml); mode: None
    (the scenario's) or 'paper', 'predictive', 'arm'; outcome_rewards: overrides of
    DEFAULT_REWARDS, by outcome name.
    """

    def __init__(self, scenario=None, mode=None, outcome_rewards=None):
        """Resolve the scenario and mode and build the spaces and the reward table."""
        if scenario is None or isinstance(scenario, (str, bytes)) or hasattr(scenario, "__fspath__"):
            scenario = load_scenario(scenario)
        if not isinstance(scenario, _core.Scenario):
            raise TypeError(f"scenario must be an ndacatch.Scenario, a TOML path or None, got {type(scenario).__name__}")
        if mode is not None:
            scenario = scenario.with_mode(mode.name if isinstance(mode, _core.Mode) else mode)
        self.scenario = scenario
        self.hand = scenario_hand(scenario)
        self.plan = scenario_plan(scenario)
        self.n_joints = self.hand.n_joints
        self.n_arm = self.hand.n_arm_joints
        self.rewards = self._reward_table(outcome_rewards or {})
        self.action_space = self._action_space()
        self.state_space = self._state_space()

    def _reward_table(self, overrides: dict) -> np.ndarray:
        """The reward of each outcome, indexed by the int of its ndacatch.Outcome."""
        unknown = set(overrides) - set(OUTCOMES)
        if unknown:
            raise ValueError(f"outcome_rewards: unknown outcome(s) {sorted(unknown)} (known: {', '.join(OUTCOMES)})")
        table = {**DEFAULT_REWARDS, **overrides}
        values = np.array([float(table[o.name]) for o in _core.Outcome])
        if not np.all(np.isfinite(values)):
            raise ValueError("outcome_rewards must be finite numbers")
        return values

    def _action_space(self) -> spaces.Box:
        """Joint targets within the joint limits (then the arm's within its limits)."""
        limits = np.asarray(self.hand.joint_limits, dtype=np.float64)
        if self.n_arm:
            limits = np.vstack([limits, np.asarray(self.hand.arm_joint_limits, dtype=np.float64)])
        return spaces.Box(low=limits[:, 0], high=limits[:, 1], dtype=np.float64)

    def _state_space(self) -> spaces.Box:
        """The observation vector: unbounded but for the two 0/1 flags."""
        size = _core.observation_size(self.n_joints, self.n_arm)
        low = np.full(size, -np.inf)
        high = np.full(size, np.inf)
        low[[1, 5]], high[[1, 5]] = 0.0, 1.0
        return spaces.Box(low=low, high=high, dtype=np.float64)

    def joint_space(self) -> spaces.Box:
        """The joint part of the observation vector (q, qd, arm_q, arm_qd)."""
        k = _core.OBSERVATION_BALL_SIZE
        return spaces.Box(low=self.state_space.low[k:], high=self.state_space.high[k:], dtype=np.float64)

    def split_action(self, action) -> tuple[np.ndarray, np.ndarray]:
        """(joint targets, arm targets) of an action, checked for shape and finiteness."""
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ValueError(f"action must have shape {self.action_space.shape}, got {a.shape}")
        if not np.isfinite(a).all():  # the method, not np.all: 1 us less a step
            raise ValueError("action must be finite")
        return a[: self.n_joints], a[self.n_joints:]
