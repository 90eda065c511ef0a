"""Environment steps per second of ndacatch/Catch-v0: a Python loop over one env, and the batch.

    .venv/bin/python bench/bench_gym.py                 # ~2 min on 2 idle cores
    .venv/bin/python bench/bench_gym.py --steps 3000 --envs 16

Prints, for the realistic paper.toml in paper mode (one camera) and predictive mode (the stereo
pair): the C++ trial alone (run_trial's ticks per second over seeds 100-102: the ceiling, its
cameras off where the controller reads them no more), CatchEnv driven by ScriptedCatcher over
the same seeds (the same ticks, plus the env's and the policy's Python; with the cameras on
every tick, vision='always', and with the default, 'until_hold'), CatchEnv stepped from a Python
loop with a fixed action (its own trajectories: mid-range targets, a pose the hand moves to
first, and the plan's open standby pose, where it rests from the start; the first also
through gymnasium.make's wrappers), and CatchVectorEnv
stepped with 1 and 2 threads (env steps per second = num_envs x steps per second, over
--vector-steps steps: two episodes of every sub-env, as the cost of a tick changes along a
trial). Episodes restart as they end, so every figure includes the resets. Each figure is given
per wall second and per CPU second of the process (`time.process_time`, all its threads): on a
machine shared with other jobs the wall figure counts the time the process waited for a core,
the CPU figure does not (for 2 threads, 2 x the CPU figure is what 2 idle cores would give
without serial parts). The median per-tick stage times of run_trial(time_stages=True) say where
a tick's time goes. The machine's load (`os.getloadavg`) is printed beside the figures.
Figures, not pass/fail.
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


def mid_range(space) -> np.ndarray:
    """The middle of a Box (for the hand: every joint mid-range, away from the plan's poses)."""
    return space.low * 0.5 + space.high * 0.5


def standby(env) -> np.ndarray:
    """The plan's open standby pose (the arm mid-range): the hand the controller holds before line 1."""
    task = env.unwrapped.task
    action = mid_range(env.action_space)
    action[: task.n_joints] = task.plan.q_standby
    return action


def env_steps_per_s(env, steps: int, action=None) -> tuple[float, float]:
    """Steps per second of a Python loop over `env` with a fixed action (default mid-range; resets included)."""
    action = mid_range(env.action_space) if action is None else action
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
    action = mid_range(env.action_space)
    env.reset(seed=0)
    base = env.unwrapped
    base._trial = _NoTick(base.trial)
    t0 = time.process_time()
    for _ in range(steps):
        env.step(action)
    return (time.process_time() - t0) / steps * 1e6


def vector_steps_per_s(vec, steps: int, action=None) -> tuple[float, float]:
    """Env steps per second of `vec` (num_envs per call) with a fixed action (default mid-range; autoreset included)."""
    actions = np.tile(mid_range(vec.single_action_space) if action is None else action, (vec.num_envs, 1))
    vec.reset(seed=0)
    rate = Rate()
    for _ in range(steps):
        vec.step(actions)
    return rate.stop(steps * vec.num_envs)


def single_env_figures(scenario, steps: int) -> tuple:
    """The one-env figures of a scenario (see the module docstring), each (wall, CPU) steps per second."""
    import gymnasium  # noqa: PLC0415

    from ndacatch.envs import ENV_ID, CatchEnv  # noqa: PLC0415

    seeds = range(100, 103)
    always = scripted_steps_per_s(CatchEnv(scenario, vision="always"), seeds)
    scripted = scripted_steps_per_s(CatchEnv(scenario), seeds)
    mid_always = env_steps_per_s(CatchEnv(scenario, vision="always"), steps)
    mid = env_steps_per_s(CatchEnv(scenario), steps)
    env = CatchEnv(scenario)
    rest = env_steps_per_s(env, steps, standby(env))
    made = env_steps_per_s(gymnasium.make(ENV_ID, scenario=scenario), steps)
    return cpp_ticks_per_s(scenario, seeds), always, scripted, mid_always, mid, rest, made


def print_table(header: list[str], rows: list) -> None:
    """A markdown table of (mode, (wall, CPU) figures...) rows."""
    print("| mode | " + " | ".join(header) + " |")
    print("|---" * (len(header) + 1) + "|")
    for mode, *figures in rows:
        print(f"| {mode} | " + " | ".join(f"{w:,.0f} / {c:,.0f}" for w, c in figures) + " |")


def main(argv=None) -> int:
    """Measure and print the tables."""
    import gymnasium  # noqa: PLC0415

    import ndacatch as nc  # noqa: PLC0415
    from ndacatch.envs import ENV_ID, CatchEnv, CatchVectorEnv  # noqa: PLC0415

    p = argparse.ArgumentParser(prog="python bench/bench_gym.py", description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=3000, help="steps per single-env figure (default 3000)")
    p.add_argument("--envs", type=int, default=16, help="num_envs of the batch (default 16)")
    p.add_argument("--vector-steps", type=int, default=1300,
                   help="steps of the batch per figure (default 1300: two episodes of every sub-env)")
    p.add_argument("--modes", nargs="+", default=["paper", "predictive"], choices=["paper", "predictive", "arm"])
    p.add_argument("--scenario", default=None,
                   help="scenario TOML whose modes are measured (default: the realistic paper.toml)")
    args = p.parse_args(argv)
    print(f"load before: {' '.join(f'{x:.2f}' for x in os.getloadavg())} (1, 5, 15 min) on {os.cpu_count()} cores")
    singles, batches, stages = [], [], []
    for mode in args.modes:
        scenario = nc.load_scenario(args.scenario).with_mode(mode)
        nc.run_trial(scenario, 0, log=False)  # the plan and first-call costs out of the figures
        singles.append((mode, *single_env_figures(scenario, args.steps)))
        rest = standby(CatchEnv(scenario))
        batches.append((mode, *[vector_steps_per_s(CatchVectorEnv(args.envs, scenario, threads=t), args.vector_steps, a)
                                for a in (None, rest) for t in (1, 2)]))
        stages.append((mode, stage_medians(scenario, 100), python_overhead_us(CatchEnv(scenario)),
                       python_overhead_us(gymnasium.make(ENV_ID, scenario=scenario))))
    print(f"load after:  {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print("one env from a Python loop, steps per second, wall / CPU (process time):\n")
    print_table(["C++ run_trial ticks/s", "CatchEnv + ScriptedCatcher, same seeds, vision='always'",
                 "CatchEnv + ScriptedCatcher", "fixed mid-range targets, vision='always'", "fixed mid-range targets",
                 "fixed standby targets", "fixed mid-range, via gymnasium.make"], singles)
    print(f"\nCatchVectorEnv({args.envs}), {args.vector_steps} steps: env steps per second, wall / CPU (process time "
          "of all threads):\n")
    print_table(["fixed mid-range targets, 1 thread", "2 threads", "fixed standby targets, 1 thread", "2 threads"],
                batches)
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
