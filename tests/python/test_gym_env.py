"""The Gymnasium environment: its checker, the same throws as run_trial, the scripted catcher
reaching run_trial's outcomes tick for tick, the vector env against the single one, bad input."""

from __future__ import annotations

import subprocess
import sys

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import ndacatch as nc
from ndacatch import _core
from ndacatch.catching.scenario import SCENARIO_DIR
from ndacatch.envs import ENV_ID, CatchEnv, CatchVectorEnv, ScriptedCatcher
from ndacatch.envs.catch_task import DEFAULT_REWARDS

IDEAL = SCENARIO_DIR / "ideal.toml"
K = _core.OBSERVATION_BALL_SIZE


def run_episode(env, policy, seed):
    """(observations, final info, rewards) of one episode of `policy` from reset(seed)."""
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        assert not truncated
        rewards.append(reward)
        if terminated:
            return np.array(observations), info, rewards
        observations.append(obs)


@pytest.mark.parametrize("kwargs", [{}, {"mode": "predictive"}, {"mode": "arm"}, {"observation": "image"}])
def test_make_gives_an_env_the_checker_passes(kwargs):
    env = gymnasium.make(ENV_ID, **kwargs)
    assert isinstance(env.unwrapped, CatchEnv)
    check_env(env.unwrapped, skip_render_check=True)


def test_the_default_is_the_realistic_paper_scenario_in_paper_mode():
    env = gymnasium.make(ENV_ID).unwrapped
    assert env.task.scenario.name == "paper" and env.task.scenario.mode == nc.Mode.paper
    n = nc.Hand.from_urdf(str(nc.NDA_HAND_URDF)).n_joints
    assert env.task.n_joints == n and env.action_space.shape == (n,)
    assert env.observation_space.shape == (_core.observation_size(n, 0),)


@pytest.mark.parametrize("scenario, mode, seeds", [
    (None, "paper", [0, 1, 2, 3]),
    (None, "predictive", [0, 1, 2, 3]),
    (IDEAL, "paper", [0, 1]),
    (IDEAL, "predictive", [0]),
    (None, "arm", [0, 1]),
])
def test_the_scripted_catcher_reaches_run_trials_outcome_tick_for_tick(scenario, mode, seeds):
    env = CatchEnv(scenario, mode=mode)
    catcher = ScriptedCatcher(env)
    for seed in seeds:
        observations, info, rewards = run_episode(env, catcher, seed)
        r = nc.run_trial(env.task.scenario, seed)
        assert info["outcome"] == r.outcome.name, f"seed {seed}"
        assert len(observations) == len(r.t)  # one observation per tick the trial ran
        np.testing.assert_array_equal(observations[:, 0], r.t)
        n = env.task.n_joints
        np.testing.assert_array_equal(observations[:, K:K + n], r.q)  # the same joint trajectory, bit for bit
        assert rewards[:-1] == [0.0] * (len(rewards) - 1)
        assert rewards[-1] == DEFAULT_REWARDS[r.outcome.name]


def test_reset_seed_is_the_throw_of_run_trial():
    env = CatchEnv()
    for seed in (4, 5):
        obs, info = env.reset(seed=seed)
        r = nc.run_trial(env.task.scenario, seed)
        assert info["seed"] == seed
        np.testing.assert_array_equal(env.trial.world.ball_position, r.ball_true[0])
        assert obs[0] == r.t[0]
    obs_a, _ = env.reset(seed=7)
    obs_b, _ = env.reset(seed=7)
    np.testing.assert_array_equal(obs_a, obs_b)


def run_with_phases(env, policy, seed):
    """(observations, phases) of an episode: phases[k] is the built-in controller's phase when
    observation k was sensed (the cameras stop from its hold, 3, on)."""
    obs, _ = env.reset(seed=seed)
    observations, phases = [obs], [env.trial.phase]
    while True:
        obs, _, terminated, _, _ = env.step(policy(obs))
        if terminated:
            return np.array(observations), np.array(phases)
        observations.append(obs)
        phases.append(env.trial.phase)


@pytest.mark.parametrize("mode", ["paper", "predictive"])
def test_the_cameras_stop_for_the_hold_and_nothing_else_changes(mode):
    always, until_hold = CatchEnv(mode=mode, vision="always"), CatchEnv(mode=mode)
    mid = (always.action_space.low + always.action_space.high) / 2
    policies = [(ScriptedCatcher(always), ScriptedCatcher(until_hold)), (lambda o: mid, lambda o: mid)]
    seen_in_hold = []  # ticks of the hold where the cameras left on saw the ball
    for seed, (policy_a, policy_b) in zip((2, 3), policies):
        ref, _ = run_with_phases(always, policy_a, seed)
        obs, phases = run_with_phases(until_hold, policy_b, seed)
        hold = phases == 3
        assert hold.sum() > 50, f"seed {seed}"  # every episode here reaches the hold
        np.testing.assert_array_equal(obs[~hold], ref[~hold])
        np.testing.assert_array_equal(obs[:, K:], ref[:, K:])  # the same joint trajectory throughout
        np.testing.assert_array_equal(obs[hold, 1:K], 0.0)  # no ball seen, no prediction
        seen_in_hold.append(ref[hold, 1].sum())
    # The cameras left on see the ball in the hold (24 ticks in predictive mode): the choice is a real one.
    assert sum(seen_in_hold) > 10
    with pytest.raises(ValueError, match="vision must be"):
        CatchEnv(vision="sometimes")
    with pytest.raises(ValueError, match="needs vision='always'"):
        CatchEnv(observation="image", vision="until_hold")


def test_controller_vision_is_what_run_trials_controller_sees():
    env, always = CatchEnv(vision="controller"), CatchEnv(vision="always")
    for seed in (0, 1):
        ref, _, _ = run_episode(always, ScriptedCatcher(always), seed)
        observations, info, _ = run_episode(env, ScriptedCatcher(env), seed)
        r = nc.run_trial(env.task.scenario, seed, log=False)
        assert info["outcome"] == r.outcome.name
        seen = observations[:, 0] <= r.t_line2 + 0.5e-3  # paper mode: the controller reads nothing after line 2
        np.testing.assert_array_equal(observations[seen], ref[seen])
        np.testing.assert_array_equal(observations[~seen, 1:K], 0.0)
        assert (~seen).sum() > 100


def test_image_observations_are_the_cameras_and_the_joints():
    env = CatchEnv(mode="predictive", observation="image")
    state = CatchEnv(mode="predictive")
    obs, _ = env.reset(seed=1)
    s, _ = state.reset(seed=1)
    c = env.task.scenario.camera
    assert obs["image"].shape == (2, c["height"], c["width"]) and obs["image"].dtype == np.uint8
    action = (env.action_space.low + env.action_space.high) / 2
    while s[1] < 0.5:  # until the camera estimate has the ball (it starts outside the view)
        obs, *_ = env.step(action)
        s, *_ = state.step(action)
    np.testing.assert_array_equal(obs["joints"], s[K:])
    assert obs["image"][0].max() > 200  # the bright ball in the first camera's image
    assert env.observation_space.contains(obs)


def test_rewards_can_be_set_per_outcome_and_unknown_ones_are_errors():
    env = CatchEnv(IDEAL, outcome_rewards={"caught": 10.0})
    _, info, rewards = run_episode(env, ScriptedCatcher(env), 0)
    assert info["outcome"] == "caught" and rewards[-1] == 10.0
    with pytest.raises(ValueError, match="unknown outcome"):
        CatchEnv(outcome_rewards={"catched": 1.0})


def test_bad_input_is_a_clear_error():
    env = CatchEnv()
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(env.action_space.sample())
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must have shape"):
        env.step(np.zeros(2))
    bad = env.action_space.sample()
    bad[0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        env.step(bad)
    env.step(env.action_space.sample())  # the errors did not break the trial
    with pytest.raises(ValueError, match="observation must be one of"):
        CatchEnv(observation="pixels")
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="needs the state observation"):
        ScriptedCatcher(CatchEnv(observation="image"))
    with pytest.raises(ValueError, match="mode"):
        CatchEnv(mode="juggle")


def test_an_ended_trial_needs_a_reset():
    env = CatchEnv(IDEAL)
    run_episode(env, ScriptedCatcher(env), 0)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(env.action_space.sample())


def test_the_vector_env_steps_as_single_envs_with_next_step_autoreset():
    n, seed = 3, 20
    vec = CatchVectorEnv(n, threads=2)
    assert vec.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    single = CatchEnv()
    # Not the controller alone: its targets plus a sweep, so the trajectories differ from run_trial's.
    catcher = ScriptedCatcher(vec)

    def policy(obs):
        return catcher(obs) + 0.2 * np.sin(40 * obs[:, :1])

    obs, info = vec.reset(seed=seed)
    np.testing.assert_array_equal(info["seed"], [20, 21, 22])
    trajectories, ended = [[o] for o in obs], [None] * n
    while any(e is None for e in ended):
        actions = policy(obs)
        obs, rewards, terminated, truncated, info = vec.step(actions)
        assert not truncated.any()
        for i in range(n):
            if ended[i] is None and terminated[i]:
                ended[i] = (info["outcome"][i], rewards[i])
            elif ended[i] is None:
                trajectories[i].append(obs[i])
        restarted_obs, restarted = obs, terminated
    single_catcher = ScriptedCatcher(single)
    for i in range(n):
        obs_i, _ = single.reset(seed=seed + i)
        mine = [obs_i]
        while True:
            obs_i, reward, term, _, info_i = single.step(single_catcher(obs_i) + 0.2 * np.sin(40 * obs_i[:1]))
            if term:
                break
            mine.append(obs_i)
        np.testing.assert_array_equal(np.array(trajectories[i]), np.array(mine), err_msg=f"sub-env {i}")
        assert ended[i] == (info_i["outcome"], reward)
    # The step after an ending starts that sub-environment's next trial: seed + num_envs.
    obs, rewards, terminated, _, _ = vec.step(policy(restarted_obs))
    for i in np.flatnonzero(restarted):
        first, _ = single.reset(seed=seed + i + n)
        np.testing.assert_array_equal(obs[i], first)
        assert rewards[i] == 0.0 and not terminated[i]


def test_make_vec_uses_the_batched_env():
    envs = gymnasium.make_vec(ENV_ID, num_envs=2, vectorization_mode="vector_entry_point", mode="predictive")
    assert isinstance(envs.unwrapped, CatchVectorEnv)
    obs, _ = envs.reset(seed=0)
    assert obs.shape == (2,) + envs.unwrapped.single_observation_space.shape
    obs, *_ = envs.step(envs.action_space.sample())
    assert envs.observation_space.contains(obs)


def test_vector_env_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="num_envs"):
        CatchVectorEnv(0)
    with pytest.raises(ValueError, match="threads"):
        CatchVectorEnv(2, threads=0)
    with pytest.raises(ValueError, match="vision must be"):
        CatchVectorEnv(2, vision="image")
    vec = CatchVectorEnv(2, threads=1)
    with pytest.raises(RuntimeError, match="before reset"):
        vec.step(vec.action_space.sample())
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="actions must have shape"):
        vec.step(np.zeros((3, vec.single_action_space.shape[0])))
    with pytest.raises(ValueError, match="seed"):
        vec.reset(seed=[1])


def test_import_ndacatch_works_without_gymnasium():
    code = ("import sys; sys.modules['gymnasium'] = None\n"
            "import ndacatch, ndacatch.envs\n"
            "try:\n    ndacatch.envs.CatchEnv\nexcept ImportError as e:\n    print('ImportError', e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.startswith("ImportError ndacatch.envs.CatchEnv needs gymnasium")


def test_the_example_runs_and_the_scripted_catcher_catches_what_run_trial_does():
    from pathlib import Path  # noqa: PLC0415

    example = Path(__file__).resolve().parents[2] / "examples" / "gym_catch.py"
    out = subprocess.run([sys.executable, str(example)], capture_output=True, text=True, check=True,
                         timeout=600).stdout
    scenario = nc.load_scenario().with_mode("predictive")
    for seed in (1, 2, 3):
        assert f"scripted catcher, seed {seed}: {nc.run_trial(scenario, seed, log=False).outcome.name} " in out
    assert "random targets,   seed 3:" in out and "vector env, 8 sub-envs for 1200 steps:" in out


def test_every_outcome_has_a_reward():
    """The reward table names each outcome the referee can give, no more and no fewer."""
    from ndacatch.envs.catch_task import DEFAULT_REWARDS

    assert set(DEFAULT_REWARDS) == {o.name for o in nc.Outcome.__members__.values()}
