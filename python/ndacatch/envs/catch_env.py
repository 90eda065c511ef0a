"""`ndacatch/Catch-v0`: one catching trial as a Gymnasium environment, a step per 1 kHz tick.

reset(seed=s) starts the throw run_trial(scenario, s) runs and returns the first tick's
observation; step(action) sends the joint targets (they reach the servos after the scenario's
latency, as the phase controller's do), runs the next tick and returns its observation. The
episode ends when the referee decides the outcome or the scenario's duration runs out:
terminated is True then (the outcome is final either way; truncated is always False), the reward
is the outcome's (catch_task.DEFAULT_REWARDS) and info["outcome"] its name ('caught', ...).
"""

from __future__ import annotations

import gymnasium
import numpy as np
from gymnasium import spaces

from ndacatch import _core
from ndacatch.envs.catch_task import OBSERVATIONS, CatchTask, vision_flags


class CatchEnv(gymnasium.Env):
    """One throw of a scenario (default: the realistic paper.toml in its paper mode), caught by the policy.

    observation='state' (default): the controller's view of the ball and the joint state as one
    float64 vector (catch_task's docstring); 'image': {'image': (cameras, height, width) uint8,
    'joints': q, qd (and arm_q, arm_qd)}. mode: 'paper', 'predictive' or 'arm' (None: the
    scenario's). outcome_rewards overrides the reward table. render_mode 'rgb_array' renders
    the first camera's image. vision: when the cameras run (catch_task.VISIONS; None: 'always'
    with images, else 'until_hold': no ball is seen from the built-in controller's hold on).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1000}

    def __init__(self, scenario=None, mode=None, observation: str = "state", outcome_rewards=None,
                 render_mode: str | None = None, vision: str | None = None):
        """Build the task's spaces; the first trial starts at reset()."""
        if observation not in OBSERVATIONS:
            raise ValueError(f"observation must be one of {OBSERVATIONS}, got {observation!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        if observation == "image" and vision not in (None, "always"):
            raise ValueError(f"observation='image' needs vision='always' (an image on every tick), got {vision!r}")
        self._vision = vision_flags(vision, images=observation == "image" or render_mode is not None)
        self.task = CatchTask(scenario, mode, outcome_rewards)
        self.observation_kind = observation
        self.render_mode = render_mode
        self.action_space = self.task.action_space
        self.observation_space = self.task.state_space if observation == "state" else self._image_space()
        self._state = np.zeros(self.task.state_space.shape)
        self._trial = None
        self._ended = False
        self._seed = None

    @property
    def trial(self):
        """The running ndacatch._core.Trial (None before the first reset)."""
        return self._trial

    def _image_space(self) -> spaces.Dict:
        """The cameras' images and the joint state."""
        c = self.task.scenario.camera
        cameras = 2 if self.task.scenario.mode != _core.Mode.paper else 1
        image = spaces.Box(0, 255, shape=(cameras, c["height"], c["width"]), dtype=np.uint8)
        return spaces.Dict({"image": image, "joints": self.task.joint_space()})

    def _observe(self):
        """This tick's observation, in the chosen kind."""
        state = self._trial.observation_vector(self._state)
        if self.observation_kind == "state":
            return state.copy()
        images = np.stack([self._trial.image(i) for i in range(self._trial.cameras)])
        return {"image": images, "joints": state[_core.OBSERVATION_BALL_SIZE:].copy()}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start trial `seed` (None: a seed drawn from the env's generator) and return its first observation."""
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0):
            raise ValueError(f"seed must be a non-negative integer or None, got {seed!r}")
        super().reset(seed=None if seed is None else int(seed))
        self._seed = int(seed) if seed is not None else int(self.np_random.integers(0, 2**63))
        t = self.task
        skip_hold, skip_unread = self._vision
        self._trial = _core.Trial(t.scenario, t.hand, t.plan, self._seed, log=False, skip_hold_vision=skip_hold,
                                  skip_unread_vision=skip_unread)
        self._trial.begin_tick()
        self._ended = False
        return self._observe(), {"seed": self._seed}

    def step(self, action):
        """Send the targets, run the next tick; (observation, reward, terminated, truncated, info)."""
        if self._trial is None:
            raise RuntimeError("step() before reset()")
        if self._ended:
            raise RuntimeError("the trial has ended: call reset()")
        q, arm = self.task.split_action(action)
        running = self._trial.end_tick(q, arm)
        if running:
            self._trial.begin_tick()
            return self._observe(), 0.0, False, False, {}
        self._ended = True
        outcome = self._trial.result().outcome
        info = {"outcome": outcome.name, "seed": self._seed}
        return self._observe(), float(self.task.rewards[int(outcome.value)]), True, False, info

    def render(self):
        """The first camera's image as RGB (height, width, 3), or None without render_mode."""
        if self.render_mode is None or self._trial is None:
            return None
        return np.repeat(self._trial.image(0)[:, :, None], 3, axis=2)
