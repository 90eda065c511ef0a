"""The catching trial as a Gymnasium environment: the built-in controller as a policy, a random
policy, and the batched vector env (needs the `gym` extra: pip install 'ndacatch[gym]').

    .venv/bin/python examples/gym_catch.py
"""

import gymnasium

import ndacatch  # noqa: F401  (registers ndacatch/Catch-v0)
from ndacatch.envs import ScriptedCatcher


def episode(env, policy, seed):
    """(outcome, return, steps) of one episode of `policy` from reset(seed)."""
    obs, _ = env.reset(seed=seed)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total, steps = total + reward, steps + 1
        if terminated or truncated:
            return info["outcome"], total, steps


def main():
    """Three throws each way, then 200 steps of 8 throws at once."""
    env = gymnasium.make("ndacatch/Catch-v0", mode="predictive")
    scripted = ScriptedCatcher(env)
    for seed in (1, 2, 3):
        outcome, ret, steps = episode(env, scripted, seed)
        print(f"scripted catcher, seed {seed}: {outcome} after {steps} ms, return {ret:+.1f}")
    env.action_space.seed(0)
    for seed in (1, 2, 3):
        outcome, ret, steps = episode(env, lambda obs: env.action_space.sample(), seed)
        print(f"random targets,   seed {seed}: {outcome} after {steps} ms, return {ret:+.1f}")

    envs = gymnasium.make_vec("ndacatch/Catch-v0", num_envs=8, vectorization_mode="vector_entry_point",
                              mode="predictive")
    policy = ScriptedCatcher(envs)
    obs, _ = envs.reset(seed=100)
    outcomes = []
    for _ in range(1200):  # long enough for every first throw to end
        obs, rewards, terminated, truncated, info = envs.step(policy(obs))
        if terminated.any():
            outcomes += list(info["outcome"][terminated])
    print(f"vector env, 8 sub-envs for 1200 steps: {len(outcomes)} throws ended, {outcomes.count('caught')} caught")


if __name__ == "__main__":
    main()
