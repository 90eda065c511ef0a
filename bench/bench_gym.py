"""Environment steps per second of ndacatch/Catch-v0: a Python loop over one env, and the batch.

    .venv/bin/python bench/bench_gym.py                 # ~1 min on 2 idle cores
    .venv/bin/python bench/bench_gym.py --steps 2000 --envs 16

Prints, for the realistic paper.toml in paper mode (one camera) and predictive mode (the stereo
pair): the C++ trial alone (run_trial's ticks per second over seeds 100-102: the ceiling), CatchEnv
driven by ScriptedCatcher over the same seeds (the same ticks, plus the env's and the policy's
Python), CatchEnv stepped from a Python loop with a fixed action (its own trajectories; and
through gymnasium.make's wrappers), and CatchVectorEnv stepped
with 1 and 2 threads (env steps per second = num_envs x steps per second). Episodes restart as
they end, so every figure includes the resets. Each figure is given per wall second and per CPU
second of the process (`time.process_time`, all its threads): on a machine shared with other
jobs the wall figure counts the time the process waited for a core, the CPU figure does not
(for 2 threads, 2 x the CPU figure is what 2 idle cores would give without serial parts). The
median per-tick stage times of run_trial(time_stages=True) say where a tick's time goes. The
machine's load (`os.getloadavg`) is printed beside the figures. Figures, not pass/fail.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np


class Rate:
    """Counts per wall second and per CPU second of this process between start and stop."""

    def __init__(self):
        """Start the clocks."""
        self.wall, self.cpu = time.perf_counter(), time.process_time()

    def stop(self, count: int) -> tuple[float, float]:
        """(count per wall second, count per CPU second) since the start."""
        return count / (time.perf_counter() - self.wall), count / (time.process_time() - self.cpu)


def cpp_ticks_per_s(scenario, seeds) -> tuple[float, float]:
    """run_trial's ticks per second over whole trials (no logs): the C++ loop alone."""
    import ndacatch as nc  # noqa: PLC0415

    ticks, rate = 0, Rate()
    for s in seeds:
        ticks += round(nc.run_trial(scenario, s, log=False).duration * 1e3)
    return rate.stop(ticks)


def stage_medians(scenario, seed: int) -> dict:
    """Median microseconds per tick of each stage of one trial."""
    import ndacatch as nc  # noqa: PLC0415

    times = nc.run_trial(scenario, seed, log=False, time_stages=True).stage_times_us
    return {k: float(np.median(v)) for k, v in times.items()}


def env_steps_per_s(env, steps: int) -> tuple[float, float]:
    """Steps per second of a Python loop over `env` with a fixed action (resets included)."""
    action = env.action_space.low * 0.5 + env.action_space.high * 0.5
    env.reset(seed=0)
    seed, rate = 1, Rate()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset(seed=seed)
            seed += 1
    return rate.stop(steps)


def scripted_steps_per_s(env, seeds) -> tuple[float, float]:
    """Steps per second of whole episodes driven by ScriptedCatcher: run_trial's own ticks (the
    same trajectories as cpp_ticks_per_s on the same seeds), plus the policy's Python."""
    from ndacatch.envs import ScriptedCatcher  # noqa: PLC0415

    policy, steps, rate = ScriptedCatcher(env), 0, Rate()
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        terminated = False
        while not terminated:
            obs, _, terminated, _, _ = env.step(policy(obs))
            steps += 1
    return rate.stop(steps)


class _NoTick:
    """A stand-in for a running Trial whose ticks cost nothing: what remains of env.step is Python."""

    def __init__(self, trial):
        """Keep the real trial for its observation vector."""
        self.trial = trial

    def end_tick(self, q, arm) -> bool:
        """No tick: still running."""
        return True

    def begin_tick(self) -> None:
        """No tick."""

    def observation_vector(self, out):
        """The real trial's observation (a C++ call, as in a real step)."""
        return self.trial.observation_vector(out)


def python_overhead_us(env, steps: int = 20000) -> float:
    """CPU microseconds of one env.step beyond the tick's two C++ calls (a trial whose ticks are no-ops)."""
    action = env.action_space.low * 0.5 + env.action_space.high * 0.5
    env.reset(seed=0)
    base = env.unwrapped
    base._trial = _NoTick(base.trial)
    t0 = time.process_time()
    for _ in range(steps):
        env.step(action)
    return (time.process_time() - t0) / steps * 1e6


def vector_steps_per_s(vec, steps: int) -> tuple[float, float]:
    """Env steps per second of `vec` (num_envs per call) with a fixed action (autoreset included)."""
    single = vec.single_action_space
    actions = np.tile(single.low * 0.5 + single.high * 0.5, (vec.num_envs, 1))
    vec.reset(seed=0)
    rate = Rate()
    for _ in range(steps):
        vec.step(actions)
    return rate.stop(steps * vec.num_envs)


def main(argv=None) -> int:
    """Measure and print the table."""
    import gymnasium  # noqa: PLC0415

    import ndacatch as nc  # noqa: PLC0415
    from ndacatch.envs import ENV_ID, CatchEnv, CatchVectorEnv  # noqa: PLC0415

    p = argparse.ArgumentParser(prog="python bench/bench_gym.py", description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=3000, help="steps per single-env figure (default 3000)")
    p.add_argument("--envs", type=int, default=16, help="num_envs of the batch (default 16)")
    p.add_argument("--modes", nargs="+", default=["paper", "predictive"], choices=["paper", "predictive", "arm"])
    args = p.parse_args(argv)
    print(f"load before: {' '.join(f'{x:.2f}' for x in os.getloadavg())} (1, 5, 15 min) on {os.cpu_count()} cores")
    rows, stages = [], []
    for mode in args.modes:
        scenario = nc.load_scenario().with_mode(mode)
        nc.run_trial(scenario, 0, log=False)  # the plan and first-call costs out of the figures
        cpp = cpp_ticks_per_s(scenario, range(100, 103))
        scripted = scripted_steps_per_s(CatchEnv(scenario), range(100, 103))
        raw = env_steps_per_s(CatchEnv(scenario), args.steps)
        made = env_steps_per_s(gymnasium.make(ENV_ID, scenario=scenario), args.steps)
        vec = [vector_steps_per_s(CatchVectorEnv(args.envs, scenario, threads=t), max(args.steps // args.envs, 50))
               for t in (1, 2)]
        rows.append((mode, cpp, scripted, raw, made, *vec))
        stages.append((mode, stage_medians(scenario, 100), python_overhead_us(CatchEnv(scenario)),
                       python_overhead_us(gymnasium.make(ENV_ID, scenario=scenario))))
    print(f"load after:  {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("steps per second, wall / CPU (process time of all threads):\n")
    print(f"| mode | C++ run_trial ticks/s | CatchEnv + ScriptedCatcher, same seeds | CatchEnv, fixed action | "
          f"via gymnasium.make | CatchVectorEnv({args.envs}), fixed action, 1 thread | 2 threads |")
    print("|---|---|---|---|---|---|---|")
    for mode, *figures in rows:
        print(f"| {mode} | " + " | ".join(f"{w:,.0f} / {c:,.0f}" for w, c in figures) + " |")
    print("\nwhere a step's time goes, us: the median stages of run_trial(time_stages=True, seed 100) and the "
          "CPU time env.step adds in Python (a trial whose ticks are no-ops):\n")
    print("| mode | physics | render | track | control | CatchEnv.step in Python | via gymnasium.make |")
    print("|---|---|---|---|---|---|---|")
    for mode, m, raw, made in stages:
        print(f"| {mode} | {m['physics']:.1f} | {m['render']:.1f} | {m['track']:.1f} | {m['control']:.1f} | "
              f"{raw:.1f} | {made:.1f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
