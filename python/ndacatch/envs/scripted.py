"""The built-in phase controller as a policy of the state observation.

`ScriptedCatcher(env)` is a callable from observation to action that makes the decisions
run_trial's controller makes from the same values (the seed's three phases, or the predictive
and arm modes' aiming), so that `env.reset(seed=s)` followed by its actions reaches the outcome
run_trial(scenario, s) reaches. It reads only the observation: a new episode is recognised by its
time not increasing. Works on a CatchEnv (observation (d,)) and on a CatchVectorEnv ((N, d),
one controller per sub-environment).
"""

from __future__ import annotations

import numpy as np

from ndacatch import _core


class ScriptedCatcher:
    """The phase controller of env's scenario, mode, hand and plan, deciding from observations."""

    def __init__(self, env):
        """One controller for a CatchEnv (state observation), one per sub-environment for a CatchVectorEnv."""
        base = getattr(env, "unwrapped", env)
        if getattr(base, "observation_kind", "state") != "state":
            raise ValueError("ScriptedCatcher needs the state observation (observation='state')")
        task = base.task
        self.num_envs = getattr(base, "num_envs", None)
        count = 1 if self.num_envs is None else self.num_envs
        self._controllers = [_core.PhaseController(task.scenario, task.hand, task.plan) for _ in range(count)]
        self._last_t = np.full(count, np.inf)

    def reset(self):
        """Forget the episodes under way (the next observation starts new ones)."""
        self._last_t[:] = np.inf

    def __call__(self, observation) -> np.ndarray:
        """The action for an observation (a row per sub-environment for a vector env)."""
        obs = np.asarray(observation, dtype=np.float64)
        rows = obs[None, :] if self.num_envs is None else obs
        if rows.ndim != 2 or rows.shape[0] != len(self._controllers):
            raise ValueError(f"observation must have {len(self._controllers)} row(s), got shape {obs.shape}")
        actions = []
        for i, (controller, row) in enumerate(zip(self._controllers, rows)):
            if not row[0] > self._last_t[i]:  # time did not advance: a new episode
                controller.reset()
            self._last_t[i] = row[0]
            actions.append(controller.act(row))
        return actions[0] if self.num_envs is None else np.stack(actions)
