"""N catching trials stepped in one C++ call: a Gymnasium vector environment.

Each step() is one tick of every trial, run by a pool of C++ threads (_core.TrialBatch) with the
GIL released. Sub-environment i is the CatchEnv of seed seeds[i] (reset(seed=s): s + i), with the
same spaces, reward and termination. Autoreset is Gymnasium's next-step mode
(metadata['autoreset_mode']): the step that ends a trial returns its last observation, reward
and terminated=True with info['outcome'] (and the mask info['_outcome']); the next step ignores
that sub-environment's action and starts its next trial, on its previous seed + num_envs (so
sub-environment i runs seeds s + i, s + i + N, s + i + 2N, ...), returning its first
observation with reward 0 and terminated False.
"""

from __future__ import annotations

import os

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ndacatch import _core
from ndacatch.envs.catch_task import CatchTask, vision_flags

_OUTCOME_NAMES = np.array([o.name for o in _core.Outcome], dtype=object)


class CatchVectorEnv(VectorEnv):
    """num_envs trials of a scenario (see CatchEnv for scenario, mode, outcome_rewards, vision), state observations.

    threads: C++ threads stepping them (None: the machine's cores, at most num_envs).
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int, scenario=None, mode=None, outcome_rewards=None, threads: int | None = None,
                 vision: str | None = None, **kwargs):
        """Build the batch; the first trials start at reset()."""
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
        if kwargs.pop("observation", "state") != "state":
            raise ValueError("CatchVectorEnv has the state observation only")
        if kwargs:
            raise TypeError(f"CatchVectorEnv got unknown argument(s) {sorted(kwargs)}")
        threads = min(os.cpu_count() or 1, num_envs) if threads is None else threads
        if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
            raise ValueError(f"threads must be a positive integer or None, got {threads!r}")
        skip_hold, skip_unread = vision_flags(vision, images=False)
        self.task = CatchTask(scenario, mode, outcome_rewards)
        self.observation_kind = "state"
        self.num_envs = int(num_envs)
        self.single_observation_space = self.task.state_space
        self.single_action_space = self.task.action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        t = self.task
        self._batch = _core.TrialBatch(t.scenario, t.hand, t.plan, self.num_envs, int(threads),
                                       skip_hold_vision=skip_hold, skip_unread_vision=skip_unread)
        self._obs = np.zeros((self.num_envs, self._batch.observation_size))
        self._outcomes = np.full(self.num_envs, -1, dtype=np.int32)
        self._seeds = np.zeros(self.num_envs, dtype=np.uint64)
        self._ended = np.zeros(self.num_envs, dtype=bool)
        self._started = False

    @property
    def threads(self) -> int:
        """The C++ threads stepping the batch."""
        return self._batch.threads

    def _seeds_for(self, seed) -> np.ndarray:
        """The trials' seeds: s + i for an int, a list of num_envs as given, None: drawn from the generator."""
        if seed is None:
            return self.np_random.integers(0, 2**62, size=self.num_envs).astype(np.uint64)
        if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
        if len(seeds) != self.num_envs or any(isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0
                                              for s in seeds):
            raise ValueError(f"seed must be a non-negative integer, {self.num_envs} of them, or None, got {seed!r}")
        return np.array(seeds, dtype=np.uint64)

    def reset(self, *, seed=None, options: dict | None = None):
        """Start every trial anew; (observations, {'seed': the trials' seeds})."""
        seeds = self._seeds_for(seed)
        super().reset(seed=int(seeds[0]) if seed is not None else None)  # the generator of unseeded resets
        self._seeds = seeds
        restart = np.ones(self.num_envs, dtype=bool)
        actions = np.zeros((self.num_envs, self._batch.action_size))
        self._batch.step(actions, restart, self._seeds, self._obs, self._outcomes)
        self._ended[:] = False
        self._started = True
        return self._obs.copy(), {"seed": self._seeds.copy()}

    def step(self, actions):
        """One tick of every trial (next-step autoreset: see the module docstring)."""
        if not self._started:
            raise RuntimeError("step() before reset()")
        a = np.array(actions, dtype=np.float64)  # a copy: the restarted rows are zeroed
        if a.shape != self.action_space.shape:
            raise ValueError(f"actions must have shape {self.action_space.shape}, got {a.shape}")
        restart = self._ended.copy()
        self._seeds[restart] += np.uint64(self.num_envs)
        a[restart] = 0.0  # ignored; keeps a NaN there from being an error
        if not np.isfinite(a).all():  # the method, not np.all: 1 us less a step
            raise ValueError("actions must be finite")
        self._batch.step(a, restart, self._seeds, self._obs, self._outcomes)
        terminated = self._outcomes >= 0
        self._ended = terminated.copy()
        rewards = np.where(terminated, self.task.rewards[np.maximum(self._outcomes, 0)], 0.0)
        info = {}
        if terminated.any():
            info = {"outcome": np.where(terminated, _OUTCOME_NAMES[np.maximum(self._outcomes, 0)], None),
                    "_outcome": terminated.copy(), "seed": self._seeds.copy(), "_seed": terminated.copy()}
        return self._obs.copy(), rewards, terminated, np.zeros(self.num_envs, dtype=bool), info
